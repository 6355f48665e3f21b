// Geodesic patterns by the evolution method (thesis Algorithms 2 and 3; Pottmann et al. 2010):
// each next geodesic is the one that best fits the points at distance W from the previous one.
#pragma once
#include <Eigen/Core>
#include <limits>
#include <array>
#include <vector>

#include "geopat/pattern/parallel_transport.h"
#include "geopat/pattern/pattern.h"

namespace geopat {

struct EvolutionOptions {
  double width = 1.0;  ///< W: the spacing aimed at
  int side = 0;        ///< 0: evolve to both sides of the source; +1 left only; -1 right only
  /// Longest stretch of each geodesic each way from its start.
  double maxLength = std::numeric_limits<double>::infinity();
  int maxCurves = 1000;  ///< most curves to each side
  /// Stop when fewer than this fraction of the stations reach distance W on the surface (the
  /// rest of the surface is narrower than a strip: covered).
  double minStations = 0.25;
  /// Stop when the best fit's RMS deviation from W exceeds this fraction of W (no fit).
  double maxResidual = 0.1;
  int maxEvaluations = 200;  ///< nlopt evaluations per curve
  double step = 0;           ///< station spacing along each curve (0: 2 x mean edge length)
};

struct EvolutionPattern {
  Pattern pattern;  ///< the curves, ordered across the surface, with their spacing
  /// Why each side (left, right) stopped: Covered, NoFit or MaxCurves (NotRun: not evolved).
  std::array<PatternStop, 2> stop{PatternStop::NotRun, PatternStop::NotRun};
  std::vector<double> residuals;  ///< RMS fit deviation from W of each evolved curve
};

/// Evolves geodesics from the source geodesic through `start` in `direction`.
EvolutionPattern evolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                                  const EvolutionOptions& options = {});

}  // namespace geopat
