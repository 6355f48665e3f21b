#include "geopat/core/least_squares.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <memory>
#include <mutex>
#include <vector>
#include <string>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "geopat/core/sparse_pattern.h"
#include "geopat/core/threads.h"

namespace geopat {

namespace {

// CHOLMOD's supernodal Cholesky factor, which keeps the pattern it was analysed for and whose
// symbolic analysis can be copied from another's (a web's fields' blocks share one pattern:
// METIS's ordering, about 1 s at 100k vertices, once).
class Factor : public Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> {
 public:
  // Whether A (compressed) has the pattern of the last analysis.
  bool analysedFor(const Eigen::SparseMatrix<double>& A) const {
    return !outer_.empty() && hasPattern(A, n_, n_, outer_.data(), inner_.data());
  }
  void analyse(const Eigen::SparseMatrix<double>& A);
  void copyAnalysis(const Factor& from) {
    if (m_cholmodFactor) cholmod_free_factor(&m_cholmodFactor, &cholmod());
    m_cholmodFactor = cholmod_copy_factor(from.m_cholmodFactor, &cholmod());
    if (!m_cholmodFactor) throw Error("CHOLMOD could not copy a factor (out of memory?)");
    m_isInitialized = true;
    m_info = Eigen::Success;
    m_analysisIsOk = true;
    m_factorizationIsOk = false;
    n_ = from.n_, outer_ = from.outer_, inner_ = from.inner_;
  }

 private:
  Eigen::Index n_ = 0;
  std::vector<int> outer_, inner_;  // the analysed pattern (none yet)
};

// A solver of the damped system or of a matrix near it, from Cholesky factors.
struct Solver {
  virtual ~Solver() = default;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) const = 0;
};

// The symbolic analysis: METIS's nested dissection, which on surface meshes leaves less fill than
// CHOLMOD's default choice (AMD): at 100k vertices of the level-set energy 13.1M entries in L and
// 4.6 GFlop a factorisation, against 15.5M and 6.6; CHOLMOD's default where METIS is not built in.
void Factor::analyse(const Eigen::SparseMatrix<double>& A) {
  static std::mutex analysing;  // (one at a time: METIS's orderings, not known to be reentrant)
  const std::lock_guard<std::mutex> lock(analysing);
  n_ = A.rows();
  outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.cols() + 1);
  inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  if (!A.isCompressed()) outer_.clear();  // (its arrays are not its pattern: analysed again next time)
  cholmod_common& c = cholmod();
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_METIS;
  c.postorder = 1;
  // supernodes amalgamated twice as far as CHOLMOD's default (nrelax 4, 16, 48): larger dense
  // blocks for BLAS, a few more explicit zeros (one field's system at 100k vertices: 0.264 s a
  // factorisation on one thread against 0.298, best of 5; 31k: 0.060 against 0.066)
  c.nrelax[0] = 8, c.nrelax[1] = 32, c.nrelax[2] = 96;
  analyzePattern(A);
  if (c.status >= CHOLMOD_OK) return;
  c.nmethods = 0;  // (METIS missing: CHOLMOD_NOT_INSTALLED)
  analyzePattern(A);
  if (c.status < CHOLMOD_OK)
    throw Error("CHOLMOD could not analyse the least-squares system (status " + std::to_string(c.status) + ")");
}

// An inexact solve of A d = rhs by conjugate gradients preconditioned with a Cholesky factor (of
// A at a smaller damping, of an earlier iteration's matrix, or of A's diagonal blocks).
struct Inexact {
  Eigen::VectorXd d;
  bool converged = false;
  int iterations = 0;
};

// Preconditioned conjugate gradients from d = 0 on A (symmetric, its lower triangle stored;
// Eigen's ConjugateGradient has no way to give up early): converged when |A d - rhs| < tolerance
// |rhs|. With giveUp, it gives up when after 3 steps the residual is still no smaller than rhs: a
// stale factor far from A, whose attempts went on to fail their 10 steps (100k web: 5 of 6 such
// attempts; each step costs about a twelfth of the blocks' factorisation).
Inexact conjugateGradients(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& rhs, const Solver& factor,
                           int most, double tolerance, bool giveUp = false) {
  Inexact out;
  out.d = Eigen::VectorXd::Zero(rhs.size());
  const double rhsNorm = rhs.norm(), bound = tolerance * rhsNorm;
  if (!(rhsNorm > 0)) {
    out.converged = rhsNorm == 0;
    return out;
  }
  Eigen::VectorXd r = rhs, z = factor.solve(r), p = z, q;
  double rz = r.dot(z);
  for (int i = 1; i <= most; ++i) {
    q.noalias() = A.selfadjointView<Eigen::Lower>() * p;
    const double pq = p.dot(q);
    if (!(pq > 0)) break;  // (A or the preconditioner not positive definite)
    const double alpha = rz / pq;
    out.d += alpha * p;
    r -= alpha * q;
    out.iterations = i;
    const double rn = r.norm();
    if (rn < bound) {
      out.converged = true;
      break;
    }
    if (giveUp && i == 3 && !(rn < rhsNorm)) break;
    z = factor.solve(r);
    const double rzNew = r.dot(z);
    p = z + (rzNew / rz) * p;
    rz = rzNew;
  }
  return out;
}

// The factorisation of A into llt (its symbolic analysis first when the pattern is new), with
// CHOLMOD's OpenMP teams on one thread beside OpenBLAS's.
void factorInto(Factor& llt, const Eigen::SparseMatrix<double>& A) {
  const SerialOpenMP serial;
  if (!llt.analysedFor(A)) llt.analyse(A);
  llt.factorize(A);
}

// After a full step d that lowered F by little, along d again: x + t d for t = 1, 2, 4, ... 64 while
// F falls, the lowest kept. Where the minimiser crawls along a curved valley (a pattern turning
// slowly on the surface), each step runs along the valley's tangent and the next Gauss-Newton
// step returns to its floor.
void extrapolate(const ResidualFunction& residuals, Eigen::VectorXd& x, const Eigen::VectorXd& d, double& F,
                 Eigen::VectorXd& r, LeastSquaresReport& rep) {
  double best = F, tBest = 0;
  for (double t = 1; t <= 64; t *= 2) {
    residuals(x + t * d, r, nullptr);
    ++rep.evaluations;
    const double Ft = r.squaredNorm();
    if (!(Ft < best)) break;
    best = Ft, tBest = t;
  }
  if (tBest == 0) return;
  x += tBest * d;
  F = best;
  ++rep.extrapolations;
}

// The factor of the whole matrix.
struct WholeFactor : Solver {
  Factor llt;
  bool factorise(const Eigen::SparseMatrix<double>& A) {
    factorInto(llt, A);
    return llt.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override { return llt.solve(b); }
};

// The factors of the matrix's diagonal blocks (equal contiguous ranges of the unknowns: a web's
// fields), each of its own block, factorised and solved side by side (runSideBySide).
struct BlockFactors : Solver {
  std::vector<std::unique_ptr<Factor>> llt;
  Eigen::Index size = 0;
  int copies = 0;  // analyses copied from another block's
  explicit BlockFactors(int blocks) {
    for (int i = 0; i < blocks; ++i) llt.push_back(std::make_unique<Factor>());
  }
  Eigen::Index length(int i, Eigen::Index n) const { return std::min(size, n - i * size); }
  bool factorise(const Eigen::SparseMatrix<double>& A) {
    const int blocks = static_cast<int>(llt.size());
    size = (A.rows() + blocks - 1) / blocks;
    std::vector<Eigen::SparseMatrix<double>> P(blocks);
    runSideBySide(blocks, [&](int i) {
      P[i] = A.block(i * size, i * size, length(i, A.rows()), length(i, A.rows()));
    });
    // a new pattern analysed one block at a time (METIS's orderings), each block of the same
    // pattern as an analysed one (a web's fields on one mesh) taking a copy of its analysis
    for (int i = 0; i < blocks; ++i) {
      if (llt[i]->analysedFor(P[i])) continue;
      int same = 0;
      while (same < i && !llt[same]->analysedFor(P[i])) ++same;
      if (same < i) {
        llt[i]->copyAnalysis(*llt[same]);
        ++copies;
      } else {
        const SerialOpenMP serial;
        llt[i]->analyse(P[i]);
      }
    }
    std::vector<char> ok(blocks, 0);
    runSideBySide(blocks, [&](int i) {
      factorInto(*llt[i], P[i]);
      ok[i] = llt[i]->info() == Eigen::Success;
    });
    return std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; });
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override {
    Eigen::VectorXd x(b.size());
    runSideBySide(static_cast<int>(llt.size()), [&](int i) {
      const Eigen::Index n = length(i, b.size());
      x.segment(i * size, n) = llt[i]->solve(b.segment(i * size, n));
    });
    return x;
  }
};

// J^T J's lower triangle (all that CHOLMOD and the conjugate gradients read of it) on J's pattern:
// for an unchanged pattern (the residual functions' Jacobians keep theirs) J's rows and the
// pattern are found once, then each product is a numeric pass, its columns shared between the
// cores (runSideBySide); a new pattern is found again.
class NormalMatrix {
 public:
  const Eigen::SparseMatrix<double>& of(const Eigen::SparseMatrix<double>& J0) {
    Eigen::SparseMatrix<double> compressed;  // (the passes below read J's compressed arrays)
    if (!J0.isCompressed()) {
      compressed = J0;
      compressed.makeCompressed();
    }
    const Eigen::SparseMatrix<double>& J = J0.isCompressed() ? J0 : compressed;
    if (!hasPattern(J, rows_, static_cast<Eigen::Index>(outer_.size()) - 1, outer_.data(), inner_.data())) analyse(J);
    const size_t entries = fromColumn_.size();
    runSideBySide(parts, [&](int part) {
      for (size_t k = part * entries / parts; k < (part + 1) * entries / parts; ++k)
        rowValue_[k] = J.valuePtr()[fromColumn_[k]];
    });
    const Eigen::Index n = J.cols();
    runSideBySide(parts, [&](int part) {
      std::vector<double> w(n, 0.0);
      const int* outer = JtJ_.outerIndexPtr();
      const int* inner = JtJ_.innerIndexPtr();
      double* out = JtJ_.valuePtr();
      for (Eigen::Index b = part * n / parts; b < (part + 1) * n / parts; ++b) {
        for (int e = J.outerIndexPtr()[b]; e < J.outerIndexPtr()[b + 1]; ++e) {
          const int r = J.innerIndexPtr()[e];
          const double v = J.valuePtr()[e];
          // (row r's entries from column b on: its columns ascend)
          for (int k = rowPosition_[e]; k < rowStart_[r + 1]; ++k) w[rowColumn_[k]] += v * rowValue_[k];
        }
        for (int k = outer[b]; k < outer[b + 1]; ++k) {
          out[k] = w[inner[k]];
          w[inner[k]] = 0;
        }
      }
    });
    return JtJ_;
  }

 private:
  void analyse(const Eigen::SparseMatrix<double>& J) {  // (compressed)
    rows_ = J.rows();
    const Eigen::Index n = J.cols();
    outer_.assign(J.outerIndexPtr(), J.outerIndexPtr() + n + 1);
    inner_.assign(J.innerIndexPtr(), J.innerIndexPtr() + J.nonZeros());
    // J's rows: for each entry of row r its column and the index of its value in J
    rowStart_.assign(rows_ + 1, 0);
    for (int e : inner_) ++rowStart_[e + 1];
    for (Eigen::Index r = 0; r < rows_; ++r) rowStart_[r + 1] += rowStart_[r];
    rowColumn_.resize(inner_.size());
    fromColumn_.resize(inner_.size());
    rowPosition_.resize(inner_.size());
    rowValue_.resize(inner_.size());
    std::vector<int> next(rowStart_.begin(), rowStart_.end() - 1);
    for (Eigen::Index b = 0; b < n; ++b)  // (each row's columns ascending)
      for (int e = outer_[b]; e < outer_[b + 1]; ++e) {
        const int k = next[inner_[e]]++;
        rowColumn_[k] = static_cast<int>(b);
        fromColumn_[k] = e;
        rowPosition_[e] = k;
      }
    // the lower triangle's pattern: column b holds every column from b on that shares a row with
    // b (the columns shared between the cores, as in the numeric passes)
    std::vector<std::vector<int>> innerOf(parts);
    std::vector<int> outer(n + 1, 0);
    runSideBySide(parts, [&](int part) {
      std::vector<int> mark(n, -1);
      std::vector<int>& inner = innerOf[part];
      for (Eigen::Index b = part * n / parts; b < (part + 1) * n / parts; ++b) {
        const size_t start = inner.size();
        for (int e = outer_[b]; e < outer_[b + 1]; ++e) {
          const int r = inner_[e];
          for (int k = rowPosition_[e]; k < rowStart_[r + 1]; ++k)
            if (mark[rowColumn_[k]] != b) {
              mark[rowColumn_[k]] = static_cast<int>(b);
              inner.push_back(rowColumn_[k]);
            }
        }
        std::sort(inner.begin() + start, inner.end());
        outer[b + 1] = static_cast<int>(inner.size() - start);
      }
    });
    for (Eigen::Index b = 0; b < n; ++b) outer[b + 1] += outer[b];
    JtJ_ = Eigen::SparseMatrix<double>(n, n);
    JtJ_.resizeNonZeros(outer[n]);
    std::copy(outer.begin(), outer.end(), JtJ_.outerIndexPtr());
    int* to = JtJ_.innerIndexPtr();
    for (const std::vector<int>& inner : innerOf) to = std::copy(inner.begin(), inner.end(), to);
  }

  static constexpr int parts = 2;  // (of the columns, for the cores)
  Eigen::Index rows_ = -1;
  std::vector<int> outer_{0}, inner_;                  // J's pattern (none yet: no columns)
  std::vector<int> rowStart_, rowColumn_, fromColumn_;  // J's rows
  std::vector<int> rowPosition_;                        // each entry of J's place among its row's
  std::vector<double> rowValue_;
  Eigen::SparseMatrix<double> JtJ_;
};

}  // namespace

LeastSquaresReport levenbergMarquardt(const ResidualFunction& residuals, Eigen::VectorXd& x,
                                      const LeastSquaresOptions& o) {
  Eigen::VectorXd r, rNew;
  Eigen::SparseMatrix<double> J;
  residuals(x, r, &J);
  double F = r.squaredNorm(), mu = 1e-6;
  LeastSquaresReport rep;
  rep.initial = F;
  rep.evaluations = 1;
  // shared with the factorisation's thread, which a Cancel leaves running (runCancellably)
  auto llt = std::make_shared<WholeFactor>();
  auto lltBlocks = std::make_shared<BlockFactors>(std::max(1, o.blocks));
  std::shared_ptr<const Solver> last = llt;  // the factor made last (of the whole matrix or its blocks)
  int blockFailures = 0;
  double factoredMu = 0;  // the damping of the matrix llt holds a factor of...
  int factoredIt = -1;    // ...and the iteration whose J^T J it was
  // an earlier iteration's factor as preconditioner: after it fails, not tried again for 1, 2, 4...
  // iterations (on the cyclide it seldom works, on the saddles it saves two factorisations in three)
  int nextStale = 0, backoff = 1;
  NormalMatrix normal;
  for (int it = 0; it < o.maxIterations; ++it) {
    const Eigen::SparseMatrix<double>& JtJ = normal.of(J);
    const Eigen::VectorXd g = J.transpose() * r;
    const auto rhs = std::make_shared<const Eigen::VectorXd>(-g);  // (shared with the solves' threads)
    const Eigen::VectorXd diag = JtJ.diagonal();
    const double floor = 1e-9 * std::max(1e-300, diag.maxCoeff());
    bool accepted = false, stalled = false;
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      checkCancelled();
      // shared with the solve's thread (runCancellably)
      auto A = std::make_shared<Eigen::SparseMatrix<double>>(JtJ);
      for (int k = 0; k < A->rows(); ++k) A->coeffRef(k, k) += mu * std::max(diag[k], floor) + floor;
      A->makeCompressed();  // (a diagonal entry J^T J lacked was inserted; the factors compare patterns)
      Eigen::VectorXd d;
      bool solved = false;
      // an inexact solve by conjugate gradients, preconditioned with the factor of this iteration's
      // matrix at a smaller damping (its condition number is then at most mu / factoredMu), or of
      // one of the last reuseFactor iterations' (J changes little from one step to the next): a
      // looser solve, a few iterations only (one costs about a fifteenth of a factorisation at
      // 100k unknowns); when it does not converge, the matrix is factorised
      const bool fresh = factoredIt == it && mu <= 16 * factoredMu;
      const bool stale = !fresh && factoredIt >= 0 && it - factoredIt <= o.reuseFactor && it >= nextStale;
      if (fresh || stale) {
        auto out = std::make_shared<Inexact>();
        const int most = fresh ? 30 : o.reuseIterations;
        const double tolerance = fresh ? 1e-6 : o.reuseTolerance;
        runCancellably([out, A, rhs, factor = last, most, tolerance, stale] {
          *out = conjugateGradients(*A, *rhs, *factor, most, tolerance, stale);
        });
        d = std::move(out->d);
        solved = out->converged;
        rep.cgIterations += out->iterations;
        if (stale) {  // (a failure is followed by a factorisation right below)
          rep.reusedFactors += solved;
          if (solved) {
            backoff = 1;
          } else {
            nextStale = it + 1 + backoff;
            backoff = std::min(2 * backoff, 1 << 20);
          }
        }
      }
      if (!solved && o.blocks > 1 && blockFailures < 2) {
        auto out = std::make_shared<Inexact>();
        // the blocks' factors (a web's fields apart: each a level set's system), then conjugate
        // gradients on the whole system with them, to 1e-4 (1-2 steps on the saddles' webs; to
        // 1e-6 they took 2-3, and the 100k web 18 factorisations instead of 16 for the same F)
        runCancellably([lltBlocks, A, out, rhs] {
          if (lltBlocks->factorise(*A)) *out = conjugateGradients(*A, *rhs, *lltBlocks, 30, 1e-4);
        });
        ++rep.factorizations;
        ++rep.blockFactorizations;
        if (out->converged) {
          solved = true;
          d = std::move(out->d);
          rep.cgIterations += out->iterations;
          last = lltBlocks;
          factoredIt = it;
          factoredMu = mu;
        } else {
          ++blockFailures;
        }
      }
      if (!solved) {
        // (a sparse factorisation does not check for Cancel)
        auto ok = std::make_shared<bool>(false);
        runCancellably([llt, A, ok] { *ok = llt->factorise(*A); });
        ++rep.factorizations;
        if (!*ok) {
          factoredIt = -1;
          mu *= 10;
          continue;
        }
        factoredIt = it;
        factoredMu = mu;
        last = llt;
        d = llt->solve(*rhs);
      }
      // the linear model's decrease of F along d: -(2 g.d + |J d|^2); a larger mu predicts less still
      const double gd = g.dot(d), jd2 = (J * d).squaredNorm(), predicted = -(2 * gd + jd2);
      if (!(predicted > o.relativeTolerance * F)) break;
      const double Fk = F;
      for (double step = 1; step > 0.1 && !accepted; step *= 0.5) {
        residuals(x + step * d, rNew, nullptr);
        ++rep.evaluations;
        const double FNew = rNew.squaredNorm();
        if (!(FNew < F)) continue;
        accepted = true;
        // the decrease over the model's at this step length: a step the model foresaw badly is no
        // sign of convergence, even when F hardly fell (mu is raised instead of lowered)
        const bool trusted = F - FNew >= -0.25 * (2 * step * gd + step * step * jd2);
        mu = trusted ? std::max(mu / 3, 1e-12) : 2 * mu;
        x += step * d;
        F = FNew;
        if (o.extrapolate && step == 1 && Fk - F < o.extrapolateBelow * F) extrapolate(residuals, x, d, F, rNew, rep);
        stalled = (trusted && Fk - F < o.relativeTolerance * F) || F <= o.absoluteTolerance;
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
    checkCancelled();
    residuals(x, r, &J);
    ++rep.evaluations;
  }
  rep.final = F;
  rep.sharedAnalyses = lltBlocks->copies;
  return rep;
}

}  // namespace geopat
