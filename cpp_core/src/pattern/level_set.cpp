#include "geopat/pattern/level_set.h"

#include <Eigen/Sparse>
#include <cmath>
#include <nlopt.hpp>
#include <unordered_map>

#include "geopat/core/error.h"

namespace geopat {

struct LevelSetEnergy::Impl {
  const SurfaceMesh& mesh;
  LevelSetOptions opt;
  std::vector<Eigen::Vector3d> gradB;  // 3 per face: gradient of corner k's hat function
  std::vector<Eigen::Vector3d> divC;   // 3 per face: integrated divergence weight of corner k
  Eigen::VectorXd faceArea, vertexArea;
  Eigen::VectorXd interior;            // 1 at interior vertices, 0 on the boundary
  Eigen::SparseMatrix<double> L;       // cotangent Laplacian, positive semi-definite
  double totalArea = 0;
  Impl(const SurfaceMesh& m, const LevelSetOptions& o) : mesh(m), opt(o) {}
};

LevelSetEnergy::LevelSetEnergy(const SurfaceMesh& mesh, const LevelSetOptions& options)
    : impl_(std::make_unique<Impl>(mesh, options)) {
  if (!(options.width > 0)) throw InvalidInput("the level-set width W must be positive");
  if (options.lambda < 0 || options.nu < 0) throw InvalidInput("the level-set weights must be >= 0");
  Impl& I = *impl_;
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
  I.interior.resize(nv);
  for (int v = 0; v < nv; ++v) I.interior[v] = mesh.isBoundaryVertex(v) ? 0.0 : 1.0;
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

LevelSetEnergy::Terms LevelSetEnergy::evaluate(const Eigen::VectorXd& phi, Eigen::VectorXd* grad) const {
  const Impl& I = *impl_;
  const SurfaceMesh& m = I.mesh;
  const int nf = m.numFaces(), nv = m.numVertices();
  if (phi.size() != nv) throw InvalidInput("phi needs one value per vertex");
  const auto& F = m.faces();
  const double target = 1.0 / I.opt.width;
  Terms t;
  std::vector<Eigen::Vector3d> X(nf, Eigen::Vector3d::Zero());
  std::vector<double> gnorm(nf, 0.0);
  Eigen::VectorXd D = Eigen::VectorXd::Zero(nv);
  if (grad) grad->setZero(nv);
  for (int f = 0; f < nf; ++f) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) g += phi[F(f, k)] * I.gradB[3 * f + k];
    const double gn = g.norm();
    gnorm[f] = gn;
    t.width += I.faceArea[f] * (gn - target) * (gn - target);
    if (gn > 1e-300) X[f] = g / gn;
    for (int k = 0; k < 3; ++k) D[F(f, k)] += I.divC[3 * f + k].dot(X[f]);
    if (grad && gn > 1e-300) {
      const double c = 2 * I.faceArea[f] * (gn - target) * I.opt.nu;
      for (int k = 0; k < 3; ++k) (*grad)[F(f, k)] += c * X[f].dot(I.gradB[3 * f + k]);
    }
  }
  D = D.cwiseProduct(I.interior);
  for (int v = 0; v < nv; ++v) t.curvature += D[v] * D[v] / I.vertexArea[v];
  const Eigen::VectorXd Lphi = I.L * phi;
  const Eigen::VectorXd LoverA = Lphi.cwiseQuotient(I.vertexArea).cwiseProduct(I.interior);
  t.regularity = I.totalArea * Lphi.dot(LoverA);
  t.total = t.curvature + I.opt.lambda * t.regularity + I.opt.nu * t.width;
  if (grad) {
    // curvature term: through the unit gradient of each face
    for (int f = 0; f < nf; ++f) {
      if (!(gnorm[f] > 1e-300)) continue;
      Eigen::Vector3d q = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) q += (2 * D[F(f, k)] / I.vertexArea[F(f, k)]) * I.divC[3 * f + k];
      const Eigen::Vector3d h = (q - q.dot(X[f]) * X[f]) / gnorm[f];
      for (int k = 0; k < 3; ++k) (*grad)[F(f, k)] += h.dot(I.gradB[3 * f + k]);
    }
    *grad += (2 * I.totalArea * I.opt.lambda) * (I.L * LoverA);
  }
  return t;
}

std::vector<MeshCurve> extractLevelSet(const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, double value) {
  const int nf = mesh.numFaces();
  const auto& F = mesh.faces();
  if (phi0.size() != mesh.numVertices()) throw InvalidInput("phi needs one value per vertex");
  // nudge values equal to the level so that every crossing is inside an edge
  Eigen::VectorXd phi = phi0;
  const double tiny = 1e-12 * std::max(1.0, phi.cwiseAbs().maxCoeff());
  for (int v = 0; v < phi.size(); ++v)
    if (phi[v] == value) phi[v] += tiny;
  auto crosses = [&](int f, int k) {
    const double a = phi[F(f, k)] - value, b = phi[F(f, (k + 1) % 3)] - value;
    return (a < 0) != (b < 0);
  };
  auto pointOn = [&](int f, int k) {
    const double a = phi[F(f, k)], b = phi[F(f, (k + 1) % 3)];
    const double t = (value - a) / (b - a);
    SurfacePoint p{f, Eigen::Vector3d::Zero()};
    p.bary[k] = 1 - t;
    p.bary[(k + 1) % 3] = t;
    return p;
  };
  std::vector<char> used(nf, 0);
  std::vector<MeshCurve> out;
  auto walk = [&](int f, int kIn) {
    // from the crossing on edge kIn of face f, through faces
    MeshCurve c;
    c.points.push_back(pointOn(f, kIn));
    for (int guard = 0; guard <= nf; ++guard) {
      used[f] = 1;
      int kOut = -1;
      for (int k = 0; k < 3; ++k)
        if (k != kIn && crosses(f, k)) kOut = k;
      if (kOut < 0) break;
      c.points.push_back(pointOn(f, kOut));  // the segment ending here lies in f
      const int g = mesh.neighbor(f, kOut);
      if (g < 0 || used[g]) break;  // the boundary, or back at the start of a closed loop
      kIn = mesh.neighborEdge(f, kOut);
      f = g;
    }
    if (c.points.size() >= 2) out.push_back(std::move(c));
  };
  // open curves start on the boundary
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (!used[f] && mesh.neighbor(f, k) < 0 && crosses(f, k)) walk(f, k);
  // closed curves
  for (int f = 0; f < nf; ++f)
    if (!used[f])
      for (int k = 0; k < 3; ++k)
        if (crosses(f, k)) {
          walk(f, k);
          break;
        }
  return out;
}

LevelSetResult levelSetPattern(const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, const LevelSetOptions& options) {
  const LevelSetEnergy E(mesh, options);
  LevelSetResult r;
  r.initial = E.evaluate(phi0);
  const int n = mesh.numVertices();
  nlopt::opt opt(nlopt::LD_LBFGS, n);
  opt.set_maxeval(options.maxIterations);
  opt.set_ftol_rel(options.relativeTolerance);
  struct Ctx {
    const LevelSetEnergy* E;
    std::vector<double>* trace;
    Eigen::VectorXd best;
    double bestF;
  };
  Ctx ctx{&E, &r.energy, phi0, r.initial.total};
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>& g, void* data) {
        auto* c = static_cast<Ctx*>(data);
        const Eigen::Map<const Eigen::VectorXd> phi(x.data(), x.size());
        Eigen::VectorXd grad;
        const auto t = c->E->evaluate(phi, g.empty() ? nullptr : &grad);
        if (!g.empty()) Eigen::Map<Eigen::VectorXd>(g.data(), g.size()) = grad;
        if (t.total < c->bestF) {
          c->bestF = t.total;
          c->best = phi;
          c->trace->push_back(t.total);  // the best energy so far, after each improvement
        }
        return t.total;
      },
      &ctx);
  std::vector<double> x(phi0.data(), phi0.data() + n);
  double fmin = 0;
  try {
    opt.optimize(x, fmin);
  } catch (const std::exception&) {
    // round-off or the iteration limit: keep the best point
  }
  r.phi = ctx.best;  // nlopt may stop (round-off, limits) away from the best point it saw
  r.final = E.evaluate(r.phi);
  for (int k = static_cast<int>(std::ceil(r.phi.minCoeff())); k <= static_cast<int>(std::floor(r.phi.maxCoeff())); ++k) {
    std::vector<MeshCurve> lv = extractLevelSet(mesh, r.phi, k);
    if (lv.empty()) continue;
    r.levels.push_back(std::move(lv));
    r.levelValues.push_back(k);
  }
  return r;
}

}  // namespace geopat
