#include "geopat/pattern/pattern.h"

#include <algorithm>
#include <sstream>

#include "geopat/core/error.h"

namespace geopat {

const char* toString(PatternStop s) {
  switch (s) {
    case PatternStop::NotRun:
      return "not run";
    case PatternStop::Covered:
      return "covered";
    case PatternStop::NoFit:
      return "no fit";
    case PatternStop::MaxCurves:
      return "max curves";
    case PatternStop::Converged:
      return "converged";
    case PatternStop::IterationLimit:
      return "iteration limit";
    case PatternStop::TimeLimit:
      return "time limit";
  }
  return "unknown";
}

std::string describeSides(const std::array<PatternStop, 2>& sides) {
  std::string s;
  const char* names[2] = {"left: ", "right: "};
  for (int i = 0; i < 2; ++i) {
    if (sides[i] == PatternStop::NotRun) continue;
    if (!s.empty()) s += "; ";
    s += names[i];
    s += toString(sides[i]);
  }
  return s;
}

void requirePatternWidth(const SurfaceMesh& mesh, double width) {
  const double diagonal = mesh.boundingBoxDiagonal();
  if (width > 0 && width <= diagonal) return;
  std::ostringstream s;
  s << "the pattern width W must be positive and at most the surface's size (its bounding-box diagonal, " << diagonal
    << " in the mesh's units); got " << width << (width > diagonal ? ": no two curves fit" : "");
  throw InvalidInput(s.str());
}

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
