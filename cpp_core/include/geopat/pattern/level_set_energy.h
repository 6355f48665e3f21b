// The level-set energy (Pottmann et al. 2010; thesis sections 4.3, 4.4) of one or several scalar
// fields on a mesh, its gradient and its least-squares form, and the options of its minimisation.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cmath>
#include <memory>

#include "geopat/core/progress.h"
#include "geopat/mesh/surface_mesh.h"

namespace geopat {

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
  /// Stop when an iteration lowers F by less than this fraction of F. The default 1e-4: the
  /// level curves' geodesic curvature and spacing terms no longer change to 0.01 % an iteration;
  /// on unseen surfaces F then lies within 0.01 % of F at 1e-12 (make bench, level-set table).
  double relativeTolerance = 1e-4;
  /// Gauss-Newton: once the minimiser crawls (an iteration lowers F by less than 1 %), each full
  /// step is taken again 1, 2, 4... 64 times over while F falls (LeastSquaresOptions::extrapolate):
  /// the 31k-vertex monkey saddle's level set then stops after 42 iterations instead of 75, lower
  /// (make bench, level-set table).
  bool extrapolate = true;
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

}  // namespace geopat
