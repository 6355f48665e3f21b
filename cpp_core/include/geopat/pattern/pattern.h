// A pattern as its methods return it: the family of curves, its source, and its measured spacing.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "geopat/mesh/mesh_curve.h"
#include "geopat/pattern/spacing.h"

namespace geopat {

/// Why a pattern method stopped (the evolution methods: on each side of the source).
enum class PatternStop {
  NotRun,          ///< this side was not evolved (EvolutionOptions::side)
  Covered,         ///< the surface is covered: too few stations reach distance W, or the rows' area exceeds it
  NoFit,           ///< no geodesic keeps the next targets within the allowed residual
  MaxCurves,       ///< the limit of curves (rows) to a side was reached
  Converged,       ///< the optimisation lowered the energy by less than its tolerance
  IterationLimit,  ///< the iterations (evaluations) ran out first
  TimeLimit,       ///< the wall-clock limit was reached first
};

/// "covered", "no fit", "max curves", "converged", "iteration limit", "time limit", "not run".
const char* toString(PatternStop s);

/// The stops of the two sides (left, right) of an evolution: "left: covered; right: no fit",
/// leaving out a side that was not run.
std::string describeSides(const std::array<PatternStop, 2>& sides);

struct Pattern {
  MeshCurve source;                     ///< the source geodesic (joined both ways)
  std::vector<MeshCurve> curves;        ///< the family, ordered along the source
  std::vector<double> stations;         ///< arc length on the source where each curve starts
  std::vector<double> stationOnCurve;   ///< arc length on each curve where it meets the source
  std::vector<SpacingProfile> spacing;  ///< from curve i to curve i + 1
  double coverage = 0;                  ///< strip area (integrated spacing) / surface area, at most 1
};

/// Throws InvalidInput unless 0 < W <= the mesh's bounding-box diagonal: a wider spacing fits no
/// two curves, and measuring it would trace perpendiculars round a closed surface for ever.
void requirePatternWidth(const SurfaceMesh& mesh, double width);

/// Fills pat.spacing (between consecutive curves, neighbours farther than 3 W ignored: on a
/// closed surface that may be a curve around the back) and pat.coverage.
void measurePattern(const SurfaceMesh& mesh, Pattern& pat, double width);

}  // namespace geopat
