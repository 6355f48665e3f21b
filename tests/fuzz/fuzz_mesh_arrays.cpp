// The array constructor: up to 64 vertices (any doubles) and 64 triangles (any indices). An accepted
// mesh must answer its queries with finite values and closest points on itself.
#include "fuzz_input.h"
#include "geopat/mesh/surface_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace geopat;
  fuzz::Input in(data, size);
  const int nv = in.in(0, 64), nf = in.in(0, 64);
  Eigen::MatrixX3d V(nv, 3);
  for (int i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k) V(i, k) = in.real(-10, 10);
  Eigen::MatrixX3i F(nf, 3);
  for (int i = 0; i < nf; ++i)
    for (int k = 0; k < 3; ++k) F(i, k) = in.byte() < 8 ? in.in(-3, 1 << 30) : in.in(0, std::max(nv - 1, 0));
  fuzz::refusalsAllowed([&] {
    const SurfaceMesh m(V, F);
    fuzz::require(std::isfinite(m.totalArea()) && m.totalArea() > 0, "an accepted mesh has a positive finite area");
    fuzz::require(m.faceNormals().allFinite(), "an accepted mesh has finite normals");
    for (int q = 0; q < 4; ++q) {
      const Eigen::Vector3d x(in.real(-20, 20), in.real(-20, 20), in.real(-20, 20));
      fuzz::refusalsAllowed([&] {
        const SurfacePoint p = m.closestPoint(x);
        fuzz::require(p.face >= 0 && p.face < m.numFaces(), "a closest point lies on a face of the mesh");
        fuzz::require(p.bary.allFinite() && std::abs(p.bary.sum() - 1) < 1e-6, "a closest point has barycentrics");
      });
    }
    (void)m.boundaryLoops();
  });
  return 0;
}
