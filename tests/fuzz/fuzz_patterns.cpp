// Patterns: the parallel-transport and evolution methods with any start, direction, width, angle and
// length on a small open and a small closed mesh. A pattern made has finite curves on its mesh,
// and no more of them than its width allows.
#include "fuzz_input.h"
#include "geopat/mesh/primitives.h"
#include "geopat/pattern/evolution.h"
#include "geopat/pattern/parallel_transport.h"

namespace {

void requireOnMesh(const geopat::SurfaceMesh& m, const geopat::MeshCurve& c) {
  for (const geopat::SurfacePoint& q : c.points) {
    geopat::fuzz::require(q.face >= 0 && q.face < m.numFaces(), "a pattern's curves stay on the mesh");
    geopat::fuzz::require(q.bary.allFinite(), "a pattern's curves are finite");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace geopat;
  static const SurfaceMesh meshes[] = {makeGrid(5, 5, 1.0, 1.0), makeIcosphere(1.0, 1), makeSaddle(1.0, 1.0, 5)};
  fuzz::Input in(data, size);
  const SurfaceMesh& m = meshes[in.byte() % 3];
  const bool evolve = in.byte() & 1;
  SurfacePoint p{in.in(0, m.numFaces() - 1), Eigen::Vector3d(1, 1, 1) / 3};
  const Eigen::Vector3d d(in.real(-1, 1), in.real(-1, 1), in.real(-1, 1));
  const double width = in.real(0.05, 2.0), maxLength = in.byte() & 1 ? in.real(0, 10) : INFINITY;
  fuzz::refusalsAllowed([&] {
    if (evolve) {
      EvolutionOptions o;
      o.width = width;
      o.maxLength = maxLength;
      o.side = in.in(-2, 2);
      o.maxCurves = in.in(-1, 8);
      o.maxResidual = in.real(0, 1);
      o.maxEvaluations = 40;
      const EvolutionPattern e = evolutionPattern(m, p, d, o);
      for (const MeshCurve& c : e.pattern.curves) requireOnMesh(m, c);
    } else {
      ParallelTransportOptions o;
      o.width = width;
      o.angle = in.real(0, 3.2);
      o.maxLength = maxLength;
      const Pattern pat = parallelTransportPattern(m, p, d, o);
      fuzz::require(static_cast<int>(pat.curves.size()) <= o.maxCurves + 1, "a pattern keeps to its curve limit");
      for (const MeshCurve& c : pat.curves) requireOnMesh(m, c);
    }
  });
  return 0;
}
