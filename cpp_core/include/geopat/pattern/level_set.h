// Geodesic patterns by the level-set method (Pottmann et al. 2010; thesis sections 4.3, 4.4): one
// scalar phi per vertex whose level sets phi = k are geodesics at surface spacing W, and geodesic
// webs: several such functions whose level sets cross at a prescribed angle.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "geopat/core/progress.h"
#include "geopat/pattern/spacing.h"

namespace geopat {

class HeatDistanceSolver;

enum class LevelSetSolver {
  GaussNewton,  ///< Levenberg-Marquardt steps on the sparse least-squares form (the default)
  LBFGS,        ///< nlopt LD_LBFGS on the energy and its analytic gradient
  BOBYQA,       ///< nlopt LN_BOBYQA, derivative-free: the thesis' choice, kept as a baseline only
};

struct LevelSetOptions {
  double width = 1.0;    ///< W: the spacing of the level sets phi = k (so |grad phi| = 1/W)
  double lambda = 0.01;  ///< weight of the regularity term F_Delta
  double nu = 1.0;       ///< weight of the constant-width term F_w
  LevelSetSolver solver = LevelSetSolver::GaussNewton;
  /// Gauss-Newton: iterations; L-BFGS and BOBYQA: energy evaluations.
  int maxIterations = 100;
  /// Stop when an iteration lowers F by less than this fraction of F.
  double relativeTolerance = 1e-9;
  /// Wall-clock limit in seconds (0: none); the best point so far is kept.
  double timeLimit = 0;
  /// Called after each iteration with iteration / maxIterations; returning false cancels (Cancelled).
  ProgressCallback progress;
};

/// The energy of m scalar fields phi_1..phi_m on a mesh (stacked: phi = [phi_1; ...; phi_m]):
/// F = sum_i (F_k + lambda F_Delta + nu F_w)(phi_i) + mu F_angle, with
/// F_k = sum_v A(v) div(grad phi / |grad phi|)(v)^2 (geodesic curvature of the level sets, the
/// divergence at a vertex being the integrated divergence over A(v)),
/// F_Delta = area(S) sum_v A(v) (Delta phi(v))^2, F_w = sum_f area(f) (|grad phi(f)| - 1/W)^2,
/// F_angle = sum over the family pairs (1,2) [, (2,3), (3,1)] of
/// sum_f area(f)/area(S) <grad phi_i/|grad phi_i|, R_{pi/2 - alpha} grad phi_j/|grad phi_j|>^2
/// (R rotates about the face normal). F_k and F_Delta sum over interior vertices: at the
/// boundary both measure the flux through it, not the curvature of the levels.
/// F is also a sum of squares r.r; residuals() gives r and its sparse Jacobian.
class LevelSetEnergy {
 public:
  LevelSetEnergy(const SurfaceMesh& mesh, const LevelSetOptions& options, int families = 1, double angle = M_PI / 2,
                 double angleWeight = 1.0);
  ~LevelSetEnergy();
  LevelSetEnergy(const LevelSetEnergy&) = delete;
  LevelSetEnergy& operator=(const LevelSetEnergy&) = delete;

  struct Terms {
    double curvature = 0, regularity = 0, width = 0, angle = 0, total = 0;
  };
  int families() const;
  int variables() const;  ///< families x vertices
  /// The energy at phi; fills grad (dF/dphi) when it is not null.
  Terms evaluate(const Eigen::VectorXd& phi, Eigen::VectorXd* grad = nullptr) const;
  /// The residuals r (F = r.r) and, when J is not null, their Jacobian dr/dphi.
  void residuals(const Eigen::VectorXd& phi, Eigen::VectorXd& r, Eigen::SparseMatrix<double>* J = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct LevelSetResult {
  Eigen::VectorXd phi;          ///< the optimised field(s), stacked
  std::vector<double> energy;   ///< the best F so far, after each iteration (GN) or improving evaluation
  std::vector<double> seconds;  ///< when each entry of `energy` was reached, from the start
  LevelSetEnergy::Terms initial, final;
  int iterations = 0;      ///< iterations (GN) or evaluations (nlopt)
  std::string stopReason;  ///< "converged", "iteration limit", "time limit"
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

/// The joined polylines of the level set phi = value (each a MeshCurve in the tracers' convention),
/// ordered along the level: open ones start on the boundary, closed ones repeat their first point.
std::vector<MeshCurve> extractLevelSet(const SurfaceMesh& mesh, const Eigen::VectorXd& phi, double value);

// --- initial fields

/// phi0 = signed geodesic distance to a source curve / W, by the heat method: its levels are
/// already at the spacing W. The sign is + on the left of the curve (n x T). The curve should
/// separate the surface (run from boundary to boundary); where it does not, each region takes
/// the side most of its points next to the curve are on.
Eigen::VectorXd distanceField(const SurfaceMesh& mesh, const HeatDistanceSolver& heat, const MeshCurve& source,
                              double width);
/// phi0 = <x - p, n x d> / W: planes through p across the direction d (d tangent at p, n the normal).
Eigen::VectorXd directionField(const SurfaceMesh& mesh, const SurfacePoint& p, const Eigen::Vector3d& d, double width);
/// phi0 uniform at random in [0, extent / W) (the thesis' start; a fixed seed repeats it).
Eigen::VectorXd randomField(const SurfaceMesh& mesh, double width, unsigned seed = 1);

// --- geodesic webs

struct WebOptions {
  LevelSetOptions levelSet;  ///< width, weights, solver, limits of every family
  int families = 2;          ///< 2 or 3
  double angle = M_PI / 2;   ///< alpha: the crossing angle (90 deg for two families, 60 deg for three)
  double angleWeight = 1.0;  ///< mu, the weight of F_angle
};

/// A node of a web: where a level of one family crosses a level of another (a gridshell joint).
struct WebNode {
  SurfacePoint point;
  int familyA = 0, familyB = 0;  ///< the two families
  int levelA = 0, levelB = 0;    ///< their level values k
  double angle = 0;              ///< crossing angle of the two curves, radians in [0, pi/2]
};

struct WebResult {
  LevelSetResult fields;  ///< phi of every family stacked; levels and spacing per family
  std::vector<WebNode> nodes;
  double meanAngle = 0, minAngle = 0, maxAngle = 0, angleStd = 0;  ///< crossing angles, radians
};

/// Optimises the families together from their initial fields (each with one value per vertex).
WebResult webPattern(const SurfaceMesh& mesh, const std::vector<Eigen::VectorXd>& phi0, const WebOptions& options = {});

/// Every crossing of an integer level of phi_a with one of phi_b (exact on the piecewise-linear levels).
std::vector<WebNode> webNodes(const SurfaceMesh& mesh, const Eigen::VectorXd& phiA, const Eigen::VectorXd& phiB,
                              int familyA = 0, int familyB = 1);

}  // namespace geopat
