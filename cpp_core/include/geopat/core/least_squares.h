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
  /// Converged when an iteration lowers F (or the linear model predicts it would) by less than
  /// this fraction of F...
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
  /// system (to 1e-6 in at most 30 steps); the whole system is factorised where they do not
  /// converge (after two such failures, always).
  int blocks = 1;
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
  int evaluations = 0;     ///< evaluations of r (with or without J)
  int cgIterations = 0;    ///< conjugate-gradient iterations of inexact solves
  int reusedFactors = 0;   ///< iterations solved on an earlier iteration's factor
  double initial = 0, final = 0;  ///< F at the start and at the end
  LeastSquaresStop stop = LeastSquaresStop::IterationLimit;
};

/// Levenberg-Marquardt: (J^T J + mu diag(J^T J)) d = -J^T r with a supernodal Cholesky
/// factorisation (CHOLMOD; the ordering, METIS's, is computed once; see reuseFactor), up to three
/// shortened steps along d (parabolic interpolation) before mu is raised, mu adapted to the gain
/// ratio (Nielsen).
/// Converged when an accepted step lowers F by less than relativeTolerance F, or when even the
/// linear model predicts less than that. x is updated in place; F never rises.
/// Inside a CancelScope (geopat/core/progress.h) Cancel reaches it between its steps and during
/// its factorisations and solves, which run on a thread of their own (runCancellably).
LeastSquaresReport levenbergMarquardt(const ResidualFunction& residuals, Eigen::VectorXd& x,
                                      const LeastSquaresOptions& options = {});

}  // namespace geopat
