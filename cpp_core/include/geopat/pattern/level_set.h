// Geodesic patterns by the level-set method (Pottmann et al. 2010; thesis sections 4.3, 4.4): one
// scalar phi per vertex whose level sets phi = k are geodesics at surface spacing W.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/pattern/level_curves.h"
#include "geopat/pattern/level_set_energy.h"
#include "geopat/pattern/pattern.h"
#include "geopat/pattern/spacing.h"

namespace geopat {

struct LevelSetResult {
  Eigen::VectorXd phi;          ///< the optimised field(s), stacked
  std::vector<double> energy;   ///< the best F so far, after each iteration (GN) or improving evaluation
  std::vector<double> seconds;  ///< when each entry of `energy` was reached, from the start
  LevelSetEnergy::Terms initial, final;
  int iterations = 0;                              ///< iterations (GN) or evaluations (nlopt)
  int factorizations = 0;  ///< Gauss-Newton: Cholesky factorisations (other damped solves reuse one)
  PatternStop stop = PatternStop::IterationLimit;  ///< Converged, IterationLimit or TimeLimit
  // Per family (a single pattern has one): the levels phi_i = k, ascending, as joined polylines.
  std::vector<std::vector<std::vector<MeshCurve>>> levels;
  std::vector<std::vector<int>> levelValues;
  /// Spacing from each level to the next (per family), measured as for the other patterns.
  std::vector<std::vector<SpacingProfile>> spacing;
  std::vector<double> coverage;  ///< per family: strip area / surface area
};

/// Minimises the energy from phi0 with the chosen solver, then extracts and measures the levels.
LevelSetResult levelSetPattern(const SurfaceMesh& mesh, const Eigen::VectorXd& phi0,
                               const LevelSetOptions& options = {});

/// Minimises E from x0 (E.variables() values) with the options' solver: fills phi, energy,
/// seconds, initial, final, iterations and stop of a result (not its levels).
LevelSetResult minimiseLevelSetEnergy(const LevelSetEnergy& E, const Eigen::VectorXd& x0,
                                      const LevelSetOptions& options);

/// The integer levels of each of the `families` fields stacked in res.phi, with the spacing from
/// each level to the next and the coverage (fills levels, levelValues, spacing, coverage).
void extractLevels(const SurfaceMesh& mesh, LevelSetResult& res, int families, double width);

}  // namespace geopat
