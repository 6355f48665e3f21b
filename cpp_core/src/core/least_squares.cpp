#include "geopat/core/least_squares.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>

namespace geopat {

LeastSquaresReport levenbergMarquardt(const ResidualFunction& residuals, Eigen::VectorXd& x,
                                      const LeastSquaresOptions& o) {
  Eigen::VectorXd r, rNew;
  Eigen::SparseMatrix<double> J;
  residuals(x, r, &J);
  double F = r.squaredNorm(), mu = 1e-6;
  LeastSquaresReport rep;
  rep.initial = F;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt;
  Eigen::Index analysed = -1;
  for (int it = 0; it < o.maxIterations; ++it) {
    const Eigen::SparseMatrix<double> JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    const Eigen::VectorXd diag = JtJ.diagonal();
    const double floor = 1e-9 * std::max(1e-300, diag.maxCoeff());
    bool accepted = false, stalled = false;
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      Eigen::SparseMatrix<double> A = JtJ;
      for (int k = 0; k < A.rows(); ++k) A.coeffRef(k, k) += mu * std::max(diag[k], floor) + floor;
      if (A.nonZeros() != analysed) {
        llt.analyzePattern(A);
        analysed = A.nonZeros();
      }
      llt.factorize(A);
      if (llt.info() != Eigen::Success) {
        mu *= 10;
        continue;
      }
      const Eigen::VectorXd d = llt.solve(-g);
      for (double step = 1; step > 0.1 && !accepted; step *= 0.5) {
        residuals(x + step * d, rNew, nullptr);
        const double FNew = rNew.squaredNorm();
        if (!(FNew < F)) continue;
        accepted = true;
        stalled = F - FNew < o.relativeTolerance * FNew || FNew <= o.absoluteTolerance;
        mu = std::max(mu / 3, 1e-12);
        x += step * d;
        F = FNew;
      }
      if (!accepted) mu *= 4;
    }
    rep.iterations = it + 1;
    const bool goOn = !o.iterationDone || o.iterationDone(it + 1, F);
    if (!accepted || stalled) {
      rep.stop = LeastSquaresStop::Converged;
      break;
    }
    if (!goOn) {
      rep.stop = LeastSquaresStop::Stopped;
      break;
    }
    residuals(x, r, &J);
  }
  rep.final = F;
  return rep;
}

}  // namespace geopat
