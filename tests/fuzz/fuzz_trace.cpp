// Tracing: any start (face, barycentric), direction, length and step budget on an open, a closed and
// a curved mesh. A trace must stay on its mesh, be finite, and keep to its length and budget.
#include <cstdio>
#include <cstdlib>

#include "fuzz_input.h"
#include "geopat/geodesic/trace.h"
#include "geopat/mesh/primitives.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace geopat;
  static const SurfaceMesh meshes[] = {makeGrid(6, 6, 1.0, 1.0), makeIcosphere(1.0, 2), makeSaddle(1.0, 1.0, 8),
                                       makeTorus(2.0, 0.5, 12, 8)};
  fuzz::Input in(data, size);
  const SurfaceMesh& m = meshes[in.byte() % 4];
  SurfacePoint p;
  p.face = in.byte() < 8 ? in.in(-5, 1 << 30) : in.in(0, m.numFaces() - 1);
  p.bary = Eigen::Vector3d(in.real(0, 1), in.real(0, 1), in.real(0, 1));
  if (in.byte() >= 8 && p.bary.allFinite() && p.bary.sum() > 0) p.bary /= p.bary.sum();
  const Eigen::Vector3d d(in.real(-1, 1), in.real(-1, 1), in.real(-1, 1));
  TraceOptions o;
  o.length = in.real(0, 20);
  o.maxSteps = in.in(0, 5000);
  o.vertexTolerance = in.real(0, 0.1);
  o.stopWhenClosed = in.byte() & 1;
  if (std::getenv("GEOPAT_FUZZ_VERBOSE"))
    std::fprintf(stderr, "mesh %d face %d bary %.17g %.17g %.17g dir %.17g %.17g %.17g length %.17g steps %ld tol %.17g closed %d\n",
                 int(&m - meshes), p.face, p.bary[0], p.bary[1], p.bary[2], d[0], d[1], d[2], o.length, o.maxSteps,
                 o.vertexTolerance, int(o.stopWhenClosed));
  fuzz::refusalsAllowed([&] {
    const TraceResult t = traceGeodesic(m, p, d, o);
    fuzz::require(!t.points.empty(), "a trace has its start");
    for (const SurfacePoint& q : t.surfacePoints) {
      fuzz::require(q.face >= 0 && q.face < m.numFaces(), "a trace stays on the mesh's faces");
      fuzz::require(q.bary.allFinite(), "a trace's surface points are finite");
    }
    for (const Eigen::Vector3d& x : t.points) fuzz::require(x.allFinite(), "a trace's points are finite");
    fuzz::require(t.crossings <= o.maxSteps || o.maxSteps == 0, "a trace keeps to its step budget");
    fuzz::require(std::isfinite(t.length) && t.length <= o.length * (1 + 1e-9) + 1e-9, "a trace keeps to its length");
  });
  return 0;
}
