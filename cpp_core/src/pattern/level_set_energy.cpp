#include "geopat/pattern/level_set_energy.h"

#include <Eigen/Sparse>
#include <cmath>
#include <algorithm>
#include <limits>
#include <mutex>

#include "geopat/core/error.h"
#include "geopat/core/sparse_pattern.h"
#include "geopat/core/threads.h"
#include "geopat/pattern/pattern.h"

namespace geopat {

struct LevelSetEnergy::Impl {
  const SurfaceMesh& mesh;
  LevelSetOptions opt;
  int m = 1;                  // families
  double cosB = 1, sinB = 0;  // the rotation R_{pi/2 - alpha}
  double angleWeight = 1;
  std::vector<std::pair<int, int>> pairs;
  std::vector<Eigen::Vector3d> gradB;  // 3 per face: gradient of corner k's hat function
  std::vector<Eigen::Vector3d> divC;   // 3 per face: integrated divergence weight of corner k
  Eigen::VectorXd faceArea, vertexArea;
  std::vector<int> interiorRow;  // per vertex: its index among the interior vertices, or -1
  int numInterior = 0;
  Eigen::SparseMatrix<double, Eigen::RowMajor> L;  // cotangent Laplacian, positive semi-definite
  double totalArea = 0;
  // rows of one family: [curvature | regularity | width], then the angle rows per pair
  int rowsPerFamily() const { return 2 * numInterior + mesh.numFaces(); }
  Impl(const SurfaceMesh& me, const LevelSetOptions& o) : mesh(me), opt(o) {}
  // The Jacobian's pattern, the same at every phi (its entries come in the same order): the first
  // evaluation sorts its triplets into it and finds each entry's slot among its values; later
  // ones add their values into those slots, without triplets (a web at 31k vertices: 2.27M
  // triplets, 36 MB, for the Jacobian's 1.6M entries). The entries come in parts (each family's,
  // then each pair's angle rows), whose columns or rows no other part writes: later evaluations
  // compute the parts side by side, each from its own first slot.
  mutable std::mutex patternMutex;
  mutable Eigen::SparseMatrix<double> pattern;
  mutable std::vector<Eigen::Index> slot;  // empty until the first evaluation with a Jacobian
  mutable std::vector<size_t> partStart;   // each part's first entry among the slots, and their count
  class JacobianWriter;
};

// Where residuals() puts the Jacobian's entries: triplets the first time (its parts one after the
// other), slots afterwards (parts side by side).
class LevelSetEnergy::Impl::JacobianWriter {
 public:
  // The entries of one part.
  class Part {
   public:
    void operator()(int row, int col, double value) {
      if (values_) {
        if (k_ == end_) throw Error("the level-set Jacobian's pattern changed between evaluations");
        values_[(*slot_)[k_++]] += value;
      } else if (T_) {
        T_->emplace_back(row, col, value);
      }
    }
    // (slots: every entry of the part written)
    void finish() const {
      if (values_ && k_ != end_) throw Error("the level-set Jacobian's pattern changed between evaluations");
    }

   private:
    friend class JacobianWriter;
    std::vector<Eigen::Triplet<double>>* T_ = nullptr;
    double* values_ = nullptr;
    const std::vector<Eigen::Index>* slot_ = nullptr;
    size_t k_ = 0, end_ = 0;
  };

  JacobianWriter(const Impl& I, Eigen::SparseMatrix<double>* J, Eigen::Index rows, Eigen::Index cols,
                 size_t expected, int parts)
      : I_(I), J_(J), rows_(rows), cols_(cols), parts_(parts) {
    if (!J) return;
    bool first;
    {
      const std::lock_guard<std::mutex> lock(I.patternMutex);
      first = I.slot.empty();
    }
    if (first) {
      T_.reserve(expected);
      return;
    }
    if (I.partStart.size() != static_cast<size_t>(parts) + 1)
      throw Error("the level-set Jacobian's pattern changed between evaluations");
    const auto& P = I.pattern;
    // (the caller's Jacobian of the last evaluation is reused where it has the pattern)
    if (!hasPattern(*J, P.rows(), P.cols(), P.outerIndexPtr(), P.innerIndexPtr())) *J = P;
    values_ = J->valuePtr();
    std::fill(values_, values_ + J->nonZeros(), 0.0);
  }
  // Whether the parts may be computed side by side (the slots known).
  bool parallel() const { return values_ != nullptr; }
  // Part i's writer (in triplets: parts in order, each begun after the last one's entries).
  Part part(int i) {
    Part w;
    if (values_) {
      w.values_ = values_;
      w.slot_ = &I_.slot;
      w.k_ = I_.partStart[i];
      w.end_ = I_.partStart[i + 1];
    } else if (J_) {
      starts_.push_back(T_.size());
      w.T_ = &T_;
    }
    return w;
  }
  void finish() {
    if (!J_ || values_) return;
    starts_.push_back(T_.size());
    if (starts_.size() != static_cast<size_t>(parts_) + 1) throw Error("the level-set Jacobian's parts were not all written");
    J_->resize(rows_, cols_);
    J_->setFromTriplets(T_.begin(), T_.end());
    const std::lock_guard<std::mutex> lock(I_.patternMutex);
    if (!I_.slot.empty()) return;  // (another evaluation made it meanwhile)
    std::vector<Eigen::Index> slot(T_.size());
    const int* outer = J_->outerIndexPtr();
    const int* inner = J_->innerIndexPtr();
    for (size_t t = 0; t < T_.size(); ++t)
      slot[t] = std::lower_bound(inner + outer[T_[t].col()], inner + outer[T_[t].col() + 1], T_[t].row()) - inner;
    I_.pattern = *J_;
    I_.partStart = starts_;
    I_.slot = std::move(slot);
  }

 private:
  const Impl& I_;
  Eigen::SparseMatrix<double>* J_;
  Eigen::Index rows_, cols_;
  int parts_;
  std::vector<Eigen::Triplet<double>> T_;
  std::vector<size_t> starts_;
  double* values_ = nullptr;
};

LevelSetEnergy::LevelSetEnergy(const SurfaceMesh& mesh, const LevelSetOptions& options, int families, double angle,
                               double angleWeight)
    : impl_(std::make_unique<Impl>(mesh, options)) {
  requirePatternWidth(mesh, options.width);
  constexpr double inf = std::numeric_limits<double>::infinity();
  requireRange(options.lambda, 0.0, inf, "lambda_", ": the regularity weight");
  requireRange(options.nu, 0.0, inf, "nu", ": the width weight");
  requireRange(angleWeight, 0.0, inf, "angle_weight", ": the weight of the crossing-angle term");
  if (families < 1 || families > 3) throw InvalidInput("a geodesic web has 2 or 3 families (a pattern 1)");
  if (families > 1) requireAngle(angle, 0, M_PI / 2 + 1e-12, true, "the web's crossing angle");
  Impl& I = *impl_;
  I.m = families;
  I.cosB = std::cos(M_PI / 2 - angle);
  I.sinB = std::sin(M_PI / 2 - angle);
  I.angleWeight = angleWeight;
  if (families == 2) I.pairs = {{0, 1}};
  if (families == 3) I.pairs = {{0, 1}, {1, 2}, {2, 0}};  // cyclic: consistent orientations at 60 deg
  const int nf = mesh.numFaces(), nv = mesh.numVertices();
  const auto& V = mesh.vertices();
  const auto& F = mesh.faces();
  I.faceArea = mesh.faceAreas();
  I.vertexArea = mesh.vertexAreas();
  for (int v = 0; v < nv; ++v)
    if (!(I.vertexArea[v] > 0)) I.vertexArea[v] = 1.0;  // unreferenced vertices: inert
  I.totalArea = I.faceArea.sum();
  // At boundary vertices the integrated divergence and the Laplacian carry the flux through the
  // boundary, not the curvature of the level sets: F_k and F_Delta sum over interior vertices.
  std::vector<char> referenced(nv, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) referenced[F(f, k)] = 1;
  I.interiorRow.assign(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (referenced[v] && !mesh.isBoundaryVertex(v)) I.interiorRow[v] = I.numInterior++;
  I.gradB.resize(3 * nf);
  I.divC.resize(3 * nf);
  std::vector<Eigen::Triplet<double>> Lt;
  const auto& ang = mesh.cornerAngles();
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d P[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
    const Eigen::Vector3d n = mesh.faceNormals().row(f);
    const double A = I.faceArea[f];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = P[(k + 2) % 3] - P[(k + 1) % 3];  // edge opposite corner k, counter-clockwise
      I.gradB[3 * f + k] = n.cross(e) / (2 * A);
      const Eigen::Vector3d e1 = P[(k + 1) % 3] - P[k], e2 = P[(k + 2) % 3] - P[k];
      I.divC[3 * f + k] = 0.5 * (e1 / std::tan(ang(f, (k + 2) % 3)) + e2 / std::tan(ang(f, (k + 1) % 3)));
      const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
      const double w = 0.5 / std::tan(ang(f, k));
      Lt.emplace_back(i, j, -w);
      Lt.emplace_back(j, i, -w);
      Lt.emplace_back(i, i, w);
      Lt.emplace_back(j, j, w);
    }
  }
  I.L.resize(nv, nv);
  I.L.setFromTriplets(Lt.begin(), Lt.end());
}

LevelSetEnergy::~LevelSetEnergy() = default;
int LevelSetEnergy::families() const { return impl_->m; }
int LevelSetEnergy::variables() const { return impl_->m * impl_->mesh.numVertices(); }

void LevelSetEnergy::residuals(const Eigen::VectorXd& phi, Eigen::VectorXd& r, Eigen::SparseMatrix<double>* J) const {
  const Impl& I = *impl_;
  const SurfaceMesh& me = I.mesh;
  const int nf = me.numFaces(), nv = me.numVertices(), m = I.m;
  if (phi.size() != m * nv) throw InvalidInput("phi needs one value per vertex and family");
  const auto& F = me.faces();
  const auto& N = me.faceNormals();
  const double target = 1.0 / I.opt.width;
  const int rpf = I.rowsPerFamily();
  const int pairs = static_cast<int>(I.pairs.size());
  const int angleRows = pairs * nf;
  r.setZero(m * rpf + angleRows);
  Impl::JacobianWriter T(I, J, m * rpf + angleRows, m * nv,
                         static_cast<size_t>(m) * (12 * nf + I.L.nonZeros()) + 6 * angleRows, m + pairs);
  const double sqrtLambda = std::sqrt(I.opt.lambda * I.totalArea), sqrtNu = std::sqrt(I.opt.nu);
  std::vector<Eigen::Vector3d> X(static_cast<size_t>(m) * nf, Eigen::Vector3d::Zero());
  std::vector<double> gnorm(static_cast<size_t>(m) * nf, 0.0);
  // family i's rows and their entries, all in its own columns
  auto family = [&](int i, Impl::JacobianWriter::Part W) {
    const auto ph = phi.segment(i * nv, nv);
    const int r0 = i * rpf, rReg = r0 + I.numInterior, rW = r0 + 2 * I.numInterior;
    for (int f = 0; f < nf; ++f) {
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) g += ph[F(f, k)] * I.gradB[3 * f + k];
      const double gn = g.norm();
      gnorm[i * nf + f] = gn;
      const Eigen::Vector3d x = gn > 1e-300 ? Eigen::Vector3d(g / gn) : Eigen::Vector3d::Zero();
      X[i * nf + f] = x;
      const double sw = sqrtNu * std::sqrt(I.faceArea[f]);
      r[rW + f] = sw * (gn - target);
      for (int a = 0; a < 3; ++a) {
        const int row = I.interiorRow[F(f, a)];
        if (row >= 0) r[r0 + row] += I.divC[3 * f + a].dot(x) / std::sqrt(I.vertexArea[F(f, a)]);
      }
      if (!J) continue;
      for (int b = 0; b < 3; ++b) W(rW + f, i * nv + F(f, b), sw * x.dot(I.gradB[3 * f + b]));
      // (the Jacobian's pattern stays the same at every phi, so that its ordering is reused)
      for (int b = 0; b < 3; ++b) {
        // d x / d phi_b = (I - x x^T) gradB_b / |g|
        const Eigen::Vector3d dx = gn > 1e-300
                                       ? Eigen::Vector3d((I.gradB[3 * f + b] - x.dot(I.gradB[3 * f + b]) * x) / gn)
                                       : Eigen::Vector3d::Zero();
        for (int a = 0; a < 3; ++a) {
          const int row = I.interiorRow[F(f, a)];
          if (row >= 0)
            W(r0 + row, i * nv + F(f, b), I.divC[3 * f + a].dot(dx) / std::sqrt(I.vertexArea[F(f, a)]));
        }
      }
    }
    if (I.opt.lambda > 0) {
      const Eigen::VectorXd Lphi = I.L * ph;
      for (int v = 0; v < nv; ++v) {
        const int row = I.interiorRow[v];
        if (row < 0) continue;
        const double s = sqrtLambda / std::sqrt(I.vertexArea[v]);
        r[rReg + row] = s * Lphi[v];
        if (J)
          for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(I.L, v); it; ++it)
            W(rReg + row, i * nv + static_cast<int>(it.col()), s * it.value());
      }
    }
    W.finish();
  };
  // pair p's angle rows (its two families' X and gnorm computed)
  auto pair = [&](int p, Impl::JacobianWriter::Part W) {
    const int a = I.pairs[p].first, b = I.pairs[p].second;
    const int r0 = m * rpf + p * nf;
    for (int f = 0; f < nf; ++f) {
      const Eigen::Vector3d n = N.row(f);
      const Eigen::Vector3d xa = X[a * nf + f], xb = X[b * nf + f];
      const Eigen::Vector3d Rxb = I.cosB * xb + I.sinB * n.cross(xb);
      const Eigen::Vector3d RTxa = I.cosB * xa - I.sinB * n.cross(xa);
      const double s = std::sqrt(I.angleWeight * I.faceArea[f] / I.totalArea);
      r[r0 + f] = s * xa.dot(Rxb);
      if (!J) continue;
      const bool defined = gnorm[a * nf + f] > 1e-300 && gnorm[b * nf + f] > 1e-300;
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d& gb = I.gradB[3 * f + c];
        const double da = defined ? (Rxb.dot(gb) - xa.dot(gb) * Rxb.dot(xa)) / gnorm[a * nf + f] : 0.0;
        const double db = defined ? (RTxa.dot(gb) - xb.dot(gb) * RTxa.dot(xb)) / gnorm[b * nf + f] : 0.0;
        W(r0 + f, a * nv + F(f, c), s * da);
        W(r0 + f, b * nv + F(f, c), s * db);
      }
    }
    W.finish();
  };
  // The parts side by side where the slots are known or no Jacobian is wanted (the families' rows
  // and columns are their own; the pairs' rows too), in order while the triplets are gathered.
  if (T.parallel() || !J) {
    runSideBySide(m, [&](int i) { family(i, T.part(i)); });
    runSideBySide(pairs, [&](int p) { pair(p, T.part(m + p)); });
  } else {
    for (int i = 0; i < m; ++i) family(i, T.part(i));
    for (int p = 0; p < pairs; ++p) pair(p, T.part(m + p));
  }
  T.finish();
}

LevelSetEnergy::Terms LevelSetEnergy::evaluate(const Eigen::VectorXd& phi, Eigen::VectorXd* grad) const {
  const Impl& I = *impl_;
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> J;
  residuals(phi, r, grad ? &J : nullptr);
  Terms t;
  const int rpf = I.rowsPerFamily(), ni = I.numInterior;
  for (int i = 0; i < I.m; ++i) {
    t.curvature += r.segment(i * rpf, ni).squaredNorm();
    t.regularity += r.segment(i * rpf + ni, ni).squaredNorm();
    t.width += r.segment(i * rpf + 2 * ni, rpf - 2 * ni).squaredNorm();
  }
  t.angle = r.tail(r.size() - I.m * rpf).squaredNorm();
  // the residuals carry the weights: report the terms unweighted
  if (I.opt.lambda > 0) t.regularity /= I.opt.lambda;
  if (I.opt.nu > 0) t.width /= I.opt.nu;
  if (I.angleWeight > 0) t.angle /= I.angleWeight;
  t.total = r.squaredNorm();
  if (grad) *grad = 2.0 * (J.transpose() * r);
  return t;
}

}  // namespace geopat
