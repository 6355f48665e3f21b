// Geodesic patterns by the piecewise evolution method (thesis Algorithm 4): rows of geodesic pieces.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "geopat/pattern/evolution.h"

namespace geopat {

struct PiecewiseEvolutionOptions {
  EvolutionOptions evolution;  ///< width, side, lengths, limits (maxCurves counts rows)
  double tolerance = 0.05;     ///< ε: every target of a piece within ε·W of it
  double minPieceLength = 0;   ///< shortest piece (0: 3·W); shorter intervals are stretched to it
  /// Snap a breakpoint to a breakpoint of the previous row within alignment·W before it, so that
  /// the breakpoints of successive rows lie on common transversals (0: no alignment).
  double alignment = 1.0;
};

struct PiecewisePattern {
  std::vector<std::vector<MeshCurve>> rows;      ///< rows[0]: the source; then the pieces of each row
  std::vector<std::vector<double>> breakpoints;  ///< per row: arc lengths of the junctions between its pieces
  std::vector<std::vector<double>> deviation;    ///< per row, per piece: largest target distance / W
  /// Between rows i and i + 1, measured from the one nearer the source; the statistics (hits,
  /// min, max, mean, cv) keep to the stretches that the other row's pieces were fitted to (not
  /// the ends beyond the last target, where a piece may run off).
  std::vector<SpacingProfile> spacing;
  std::array<PatternStop, 2> stop{PatternStop::NotRun, PatternStop::NotRun};  ///< per side, as for evolution
  double coverage = 0;
  int pieces = 0;
};

/// The piecewise evolution method (thesis Algorithm 4): like the evolution method, but where a
/// single geodesic cannot keep every target within ε·W, the row is split at the end of the
/// longest interval that can and continued with a new geodesic from the breakpoint.
PiecewisePattern piecewiseEvolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start,
                                           const Eigen::Vector3d& direction,
                                           const PiecewiseEvolutionOptions& options = {});

}  // namespace geopat
