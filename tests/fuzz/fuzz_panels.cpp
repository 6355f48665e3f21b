// Panels: any centre, left and right rows (and arc lengths, and full rulings) through makePanel, then
// the development, the gap between two panels, the distance to a mesh and the cut at its border.
// Every figure they give is finite, and nothing crashes.
#include "fuzz_input.h"
#include "geopat/mesh/primitives.h"
#include "geopat/panel/panels.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace geopat;
  static const SurfaceMesh grid = makeGrid(6, 6, 4.0, 4.0);
  fuzz::Input in(data, size);
  auto rows = [&](int n, double lo, double hi) {
    std::vector<Eigen::Vector3d> v(n);
    for (auto& x : v) x = Eigen::Vector3d(in.real(lo, hi), in.real(lo, hi), in.real(-0.5, 0.5));
    return v;
  };
  const int n = in.in(0, 24), n2 = in.byte() < 16 ? in.in(0, 24) : n;
  std::vector<Eigen::Vector3d> centre = rows(n, 0, 4), left = rows(n2, 0, 4), right = rows(n, 0, 4);
  std::vector<double> s;
  if (in.byte() < 64)
    for (int i = 0; i < n; ++i) s.push_back(i == 0 ? in.real(-1, 1) : s.back() + in.real(-0.1, 1));
  std::vector<Eigen::Vector3d> fullLeft, fullRight;
  if (in.byte() < 64) fullLeft = rows(n, 0, 4), fullRight = rows(in.byte() < 16 ? n2 : n, 0, 4);
  fuzz::refusalsAllowed([&] {
    const Panel a = makePanel(centre, left, right, s, fullLeft, fullRight);
    fuzz::refusalsAllowed([&] {
      const FlatPanel f = unroll(a);
      fuzz::require(std::isfinite(f.length), "a development has a finite length");
    });
    fuzz::refusalsAllowed([&] {
      std::vector<Eigen::Vector3d> c2(a.centre), l2(a.left), r2(a.right);
      const Eigen::Vector3d shift(in.real(-2, 2), in.real(-2, 2), 0);
      for (size_t i = 0; i < c2.size(); ++i) c2[i] += shift, l2[i] += shift, r2[i] += shift;
      const PanelGap g = measureGap(a, makePanel(c2, l2, r2));
      fuzz::require(std::isfinite(g.maxGap) && std::isfinite(g.maxOverlap), "a gap is finite");
    });
    fuzz::refusalsAllowed([&] {
      const SurfaceDeviation dev = distanceToSurface(grid, a);
      fuzz::require(std::isfinite(dev.max), "a distance to the surface is finite");
    });
    fuzz::refusalsAllowed([&] {
      for (const Panel& piece : trimToBoundary(grid, a))
        for (const Eigen::Vector3d& x : piece.left) fuzz::require(x.allFinite(), "a cut panel is finite");
    });
  });
  return 0;
}
