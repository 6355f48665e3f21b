// Sparse nonlinear least squares: minimise F(x) = |r(x)|^2 by Levenberg-Marquardt.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>

namespace geopat {

/// r(x), and its Jacobian dr/dx when J is not null. The Jacobian's sparsity pattern should not
/// change with x (the factorisation's ordering is then computed once).
using ResidualFunction =
    std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::SparseMatrix<double>* J)>;

struct LeastSquaresOptions {
  int maxIterations = 100;
  /// Converged when an iteration lowers F by less than this fraction of F on a step that lowered
  /// it by at least a quarter of what the linear model predicted (or when the model predicts less
  /// than that)...
  double relativeTolerance = 1e-9;
  /// ...or F falls to this value (a zero-residual problem at round-off).
  double absoluteTolerance = 0;
  /// Up to this many iterations after a factorisation, the damped system is first solved by
  /// conjugate gradients preconditioned with that factor, to reuseTolerance in at most
  /// reuseIterations (0: a factorisation every iteration). After it fails to converge, not tried
  /// again for 1, 2, 4... iterations.
  int reuseFactor = 3;
  int reuseIterations = 10;
  double reuseTolerance = 1e-2;
  /// When above 1, x is this many equal contiguous blocks (a web's fields): a factorisation is of
  /// the damped system's diagonal blocks, the preconditioner of conjugate gradients on the whole
  /// system (to 1e-4 in at most 30 steps); the whole system is factorised where they do not
  /// converge (after two such failures, always).
  int blocks = 1;
  /// After a full step that lowered F by less than extrapolateBelow F, the same step is tried
  /// again 1, 2, 4... 64 times over while F falls (a predictor along the valley the minimiser
  /// crawls in; the next step corrects). Not before the crawl: at 100k vertices of the monkey
  /// saddle, extrapolating from the start led to a minimum 1.7 % higher.
  bool extrapolate = false;
  double extrapolateBelow = 1e-2;
  /// Called after each iteration with its number (from 1) and F; returning false stops the
  /// minimisation (LeastSquaresStop::Stopped); it may throw (Cancelled) to abandon it.
  std::function<bool(int iteration, double F)> iterationDone;
};

enum class LeastSquaresStop {
  Converged,       ///< an iteration lowered F by less than the tolerance, or no step was accepted
  IterationLimit,  ///< maxIterations were made
  Stopped,         ///< iterationDone returned false
};

struct LeastSquaresReport {
  int iterations = 0;
  int factorizations = 0;  ///< Cholesky factorisations of J^T J + damping (one or more per iteration)
  int blockFactorizations = 0;  ///< of them, of its diagonal blocks only (LeastSquaresOptions::blocks)
  int sharedAnalyses = 0;  ///< blocks whose symbolic analysis was a copy of an earlier block's (same pattern)
  int evaluations = 0;     ///< evaluations of r (with or without J)
  int cgIterations = 0;    ///< conjugate-gradient iterations of inexact solves
  int reusedFactors = 0;   ///< iterations solved on an earlier iteration's factor
  int extrapolations = 0;  ///< steps taken again (LeastSquaresOptions::extrapolate)
  double initial = 0, final = 0;  ///< F at the start and at the end
  LeastSquaresStop stop = LeastSquaresStop::IterationLimit;
};

/// Levenberg-Marquardt: (J^T J + mu diag(J^T J)) d = -J^T r with a supernodal Cholesky
/// factorisation (CHOLMOD; the ordering, METIS's, is computed once; see reuseFactor), up to three
/// halvings of the step along d before mu is raised, mu adapted to the gain ratio: lowered after
/// a step that gave at least a quarter of the model's decrease, raised after one that gave less
/// (or none).
/// Converged when an accepted step the model foresaw (see above) lowers F by less than
/// relativeTolerance F, when even the linear model predicts less than that, or when 12 dampings
/// in a row (each 4 times the last) give no lower F. x is updated in place; F never rises.
/// Inside a CancelScope (geopat/core/progress.h) Cancel reaches it between its steps and during
/// its factorisations and solves, which run on a thread of their own (runCancellably).
LeastSquaresReport levenbergMarquardt(const ResidualFunction& residuals, Eigen::VectorXd& x,
                                      const LeastSquaresOptions& options = {});

}  // namespace geopat
