#include "geopat/pattern/pattern.h"

#include <algorithm>

namespace geopat {

void measurePattern(const SurfaceMesh& mesh, Pattern& pat, double width) {
  pat.spacing.clear();
  double strip = 0;
  for (size_t i = 0; i + 1 < pat.curves.size(); ++i) {
    SpacingOptions so;
    so.maxDistance = 3 * width;
    pat.spacing.push_back(measureSpacing(mesh, pat.curves[i], pat.curves[i + 1], so));
    strip += stripArea(pat.spacing.back());
  }
  pat.coverage = std::min(1.0, strip / mesh.totalArea());
}

}  // namespace geopat
