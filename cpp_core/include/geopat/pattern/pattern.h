// A pattern as its methods return it: the family of curves, its source, and its measured spacing.
#pragma once
#include <vector>

#include "geopat/pattern/mesh_curve.h"
#include "geopat/pattern/spacing.h"

namespace geopat {

struct Pattern {
  MeshCurve source;                     ///< the source geodesic (joined both ways)
  std::vector<MeshCurve> curves;        ///< the family, ordered along the source
  std::vector<double> stations;         ///< arc length on the source where each curve starts
  std::vector<double> stationOnCurve;   ///< arc length on each curve where it meets the source
  std::vector<SpacingProfile> spacing;  ///< from curve i to curve i + 1
  double coverage = 0;                  ///< strip area (integrated spacing) / surface area, at most 1
};

/// Fills pat.spacing (between consecutive curves, neighbours farther than 3 W ignored: on a
/// closed surface that may be a curve around the back) and pat.coverage.
void measurePattern(const SurfaceMesh& mesh, Pattern& pat, double width);

}  // namespace geopat
