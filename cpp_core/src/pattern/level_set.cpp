#include "geopat/pattern/level_set.h"

#include <Eigen/Sparse>
#include <chrono>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <random>
#include <unordered_set>

#include "geopat/core/error.h"
#include "geopat/core/least_squares.h"
#include "geopat/geodesic/heat_distance.h"

namespace geopat {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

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
};

LevelSetEnergy::LevelSetEnergy(const SurfaceMesh& mesh, const LevelSetOptions& options, int families, double angle,
                               double angleWeight)
    : impl_(std::make_unique<Impl>(mesh, options)) {
  if (!(options.width > 0)) throw InvalidInput("the level-set width W must be positive");
  requireNonNegative(options.lambda, "the regularity weight lambda_");
  requireNonNegative(options.nu, "the width weight nu");
  requireNonNegative(angleWeight, "the angle weight angle_weight");
  if (families < 1 || families > 3) throw InvalidInput("a geodesic web has 2 or 3 families (a pattern 1)");
  if (families > 1 && !(angle > 0 && angle <= M_PI / 2 + 1e-12))
    throw InvalidInput("the web's crossing angle must be in (0, 90] degrees");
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
  const int angleRows = static_cast<int>(I.pairs.size()) * nf;
  r.setZero(m * rpf + angleRows);
  std::vector<Eigen::Triplet<double>> T;
  if (J) T.reserve(static_cast<size_t>(m) * (12 * nf + I.L.nonZeros()) + 6 * angleRows);
  const double sqrtLambda = std::sqrt(I.opt.lambda * I.totalArea), sqrtNu = std::sqrt(I.opt.nu);
  std::vector<Eigen::Vector3d> X(static_cast<size_t>(m) * nf, Eigen::Vector3d::Zero());
  std::vector<double> gnorm(static_cast<size_t>(m) * nf, 0.0);
  for (int i = 0; i < m; ++i) {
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
      for (int b = 0; b < 3; ++b) T.emplace_back(rW + f, i * nv + F(f, b), sw * x.dot(I.gradB[3 * f + b]));
      // (the Jacobian's pattern stays the same at every phi, so that its ordering is reused)
      for (int b = 0; b < 3; ++b) {
        // d x / d phi_b = (I - x x^T) gradB_b / |g|
        const Eigen::Vector3d dx = gn > 1e-300
                                       ? Eigen::Vector3d((I.gradB[3 * f + b] - x.dot(I.gradB[3 * f + b]) * x) / gn)
                                       : Eigen::Vector3d::Zero();
        for (int a = 0; a < 3; ++a) {
          const int row = I.interiorRow[F(f, a)];
          if (row >= 0)
            T.emplace_back(r0 + row, i * nv + F(f, b), I.divC[3 * f + a].dot(dx) / std::sqrt(I.vertexArea[F(f, a)]));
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
            T.emplace_back(rReg + row, i * nv + static_cast<int>(it.col()), s * it.value());
      }
    }
  }
  for (size_t p = 0; p < I.pairs.size(); ++p) {
    const int a = I.pairs[p].first, b = I.pairs[p].second;
    const int r0 = m * rpf + static_cast<int>(p) * nf;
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
        T.emplace_back(r0 + f, a * nv + F(f, c), s * da);
        T.emplace_back(r0 + f, b * nv + F(f, c), s * db);
      }
    }
  }
  if (J) {
    J->resize(r.size(), m * nv);
    J->setFromTriplets(T.begin(), T.end());
  }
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

namespace {

void checkCancel(const LevelSetOptions& o, int it) {
  if (o.progress && !o.progress(std::min(1.0, static_cast<double>(it) / std::max(1, o.maxIterations))))
    throw Cancelled("level-set optimisation cancelled");
}

// Levenberg-Marquardt on the residuals (geopat/core/least_squares.h), recording the energy
// after each iteration, reporting progress, honouring the time limit.
void gaussNewton(const LevelSetEnergy& E, Eigen::VectorXd& x, const LevelSetOptions& o, LevelSetResult& res,
                 Clock::time_point t0) {
  LeastSquaresOptions lo;
  lo.maxIterations = o.maxIterations;
  lo.relativeTolerance = o.relativeTolerance;
  lo.absoluteTolerance = 1e-20 * res.initial.total;  // round-off of a zero-residual problem
  lo.iterationDone = [&](int it, double F) {
    res.energy.push_back(F);
    res.seconds.push_back(secondsSince(t0));
    checkCancel(o, it);
    return !(o.timeLimit > 0 && res.seconds.back() > o.timeLimit);
  };
  const LeastSquaresReport rep = levenbergMarquardt(
      [&E](const Eigen::VectorXd& phi, Eigen::VectorXd& r, Eigen::SparseMatrix<double>* J) { E.residuals(phi, r, J); },
      x, lo);
  res.iterations = rep.iterations;
  res.stopReason = rep.stopReason == "stopped" ? "time limit" : rep.stopReason;
}

void nloptMinimise(const LevelSetEnergy& E, Eigen::VectorXd& x, const LevelSetOptions& o, LevelSetResult& res,
                   Clock::time_point t0) {
  const int n = E.variables();
  const bool bobyqa = o.solver == LevelSetSolver::BOBYQA;
  nlopt::opt opt(bobyqa ? nlopt::LN_BOBYQA : nlopt::LD_LBFGS, n);
  opt.set_maxeval(o.maxIterations);
  opt.set_ftol_rel(o.relativeTolerance);
  if (o.timeLimit > 0) opt.set_maxtime(o.timeLimit);
  if (bobyqa) opt.set_initial_step(0.1);
  struct Ctx {
    const LevelSetEnergy* E;
    const LevelSetOptions* o;
    LevelSetResult* res;
    Eigen::VectorXd best;
    double bestF;
    Clock::time_point t0;
    int evals = 0;
    bool cancelled = false;
    std::exception_ptr error;  // what the progress callback or the energy threw, rethrown after
  };
  Ctx ctx{&E, &o, &res, x, E.evaluate(x).total, t0, 0, false, nullptr};
  opt.set_min_objective(
      [](const std::vector<double>& v, std::vector<double>& g, void* data) {
        auto* c = static_cast<Ctx*>(data);
        const Eigen::Map<const Eigen::VectorXd> phi(v.data(), v.size());
        Eigen::VectorXd grad;
        const auto t = c->E->evaluate(phi, g.empty() ? nullptr : &grad);
        if (!g.empty()) Eigen::Map<Eigen::VectorXd>(g.data(), g.size()) = grad;
        ++c->evals;
        if (t.total < c->bestF) {
          c->bestF = t.total;
          c->best = phi;
          c->res->energy.push_back(t.total);
          c->res->seconds.push_back(secondsSince(c->t0));
        }
        bool goOn = true;
        try {
          if (c->o->progress) goOn = c->o->progress(std::min(1.0, double(c->evals) / std::max(1, c->o->maxIterations)));
        } catch (...) {  // (nlopt would turn it into a bare "nlopt failure")
          c->error = std::current_exception();
          throw nlopt::forced_stop();
        }
        if (!goOn) {
          c->cancelled = true;
          throw nlopt::forced_stop();
        }
        return t.total;
      },
      &ctx);
  std::vector<double> v(x.data(), x.data() + n);
  double fmin = 0;
  nlopt::result rc = nlopt::FAILURE;
  try {
    rc = opt.optimize(v, fmin);
  } catch (const nlopt::roundoff_limited&) {
    rc = nlopt::ROUNDOFF_LIMITED;  // as far as round-off lets it go: keep the best point
  } catch (const nlopt::forced_stop&) {
    rc = nlopt::FORCED_STOP;  // the callback cancelled or threw: see below
  }
  if (ctx.error) std::rethrow_exception(ctx.error);
  if (ctx.cancelled) throw Cancelled("level-set optimisation cancelled");
  x = ctx.best;  // nlopt may stop (round-off, limits) away from the best point it saw
  res.iterations = ctx.evals;
  res.stopReason = rc == nlopt::MAXTIME_REACHED   ? "time limit"
                   : rc == nlopt::MAXEVAL_REACHED ? "iteration limit"
                                                  : "converged";
}

// Minimises E from x0 and fills the optimisation part of a result.
LevelSetResult minimise(const LevelSetEnergy& E, const Eigen::VectorXd& x0, const LevelSetOptions& o) {
  if (x0.size() != E.variables()) throw InvalidInput("the initial field needs one value per vertex and family");
  if (!x0.allFinite())
    throw InvalidInput("the initial field has non-finite values: give a source that reaches every part of the surface");
  if (o.maxIterations < 1) throw InvalidInput("the level-set iteration limit must be at least 1");
  const auto t0 = Clock::now();
  LevelSetResult res;
  res.initial = E.evaluate(x0);
  Eigen::VectorXd x = x0;
  if (o.solver == LevelSetSolver::GaussNewton)
    gaussNewton(E, x, o, res, t0);
  else
    nloptMinimise(E, x, o, res, t0);
  res.phi = x;
  res.final = E.evaluate(x);
  return res;
}

// The levels of every family of res.phi, with the spacing from each level to the next.
void extractAndMeasure(const SurfaceMesh& mesh, LevelSetResult& res, int families, double width) {
  const int nv = mesh.numVertices();
  const double area = mesh.totalArea();
  SpacingOptions so;
  so.maxDistance = 3 * width;  // as for the other patterns: a level farther away is not a neighbour
  for (int i = 0; i < families; ++i) {
    const Eigen::VectorXd phi = res.phi.segment(i * nv, nv);
    std::vector<std::vector<MeshCurve>> levels;
    std::vector<int> values;
    const double lo = std::ceil(phi.minCoeff()), hi = std::floor(phi.maxCoeff());
    if (hi - lo > 100000) throw InvalidInput("the level-set field has more than 100000 levels: raise the width");
    for (double k = lo; k <= hi; ++k) {
      std::vector<MeshCurve> lv = extractLevelSet(mesh, phi, k);
      if (lv.empty()) continue;
      levels.push_back(std::move(lv));
      values.push_back(static_cast<int>(k));
    }
    std::vector<SpacingProfile> spacing;
    double strip = 0;
    for (size_t l = 0; l + 1 < levels.size(); ++l) {
      spacing.push_back(measureSpacing(mesh, levels[l], levels[l + 1], so));
      strip += stripArea(spacing.back());
    }
    res.levels.push_back(std::move(levels));
    res.levelValues.push_back(std::move(values));
    res.spacing.push_back(std::move(spacing));
    res.coverage.push_back(area > 0 ? std::min(1.0, strip / area) : 0.0);
  }
}

}  // namespace

LevelSetResult levelSetPattern(const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, const LevelSetOptions& options) {
  const LevelSetEnergy E(mesh, options);
  LevelSetResult res = minimise(E, phi0, options);
  extractAndMeasure(mesh, res, 1, options.width);
  return res;
}

// --- initial fields

Eigen::VectorXd distanceField(const SurfaceMesh& mesh, const HeatDistanceSolver& heat, const MeshCurve& source,
                              double width) {
  if (!(width > 0)) throw InvalidInput("the level-set width W must be positive");
  if (source.points.size() < 2) throw InvalidInput("the source curve needs at least two points");
  const int nv = mesh.numVertices();
  const auto& F = mesh.faces();
  const auto& V = mesh.vertices();
  Eigen::VectorXd d = heat.fromPoints(source.points);
  // The sides of the curve: components of the vertex graph without the edges the curve crosses
  // and without the vertices it passes through.
  auto key = [](int a, int b) {
    return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
  };
  std::unordered_set<uint64_t> cut;
  std::vector<char> onCurve(nv, 0);
  struct Crossing {
    int a, b;
    Eigen::Vector3d p, side;
  };
  std::vector<Crossing> crossings;
  const size_t np = source.points.size();
  for (size_t i = 0; i < np; ++i) {
    const SurfacePoint& sp = source.points[i];
    int zeros = 0, zk = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(sp.bary[k]) < 1e-9) ++zeros, zk = k;
    if (zeros == 2) {
      for (int k = 0; k < 3; ++k)
        if (std::abs(sp.bary[k]) >= 1e-9) onCurve[F(sp.face, k)] = 1;
      continue;
    }
    if (zeros != 1) continue;
    const int a = F(sp.face, (zk + 1) % 3), b = F(sp.face, (zk + 2) % 3);
    cut.insert(key(a, b));
    const Eigen::Vector3d p = mesh.position(sp);
    const Eigen::Vector3d T =
        mesh.position(source.points[std::min(i + 1, np - 1)]) - mesh.position(source.points[i > 0 ? i - 1 : 0]);
    const Eigen::Vector3d n = mesh.faceNormals().row(sp.face);
    crossings.push_back({a, b, p, n.cross(T)});
  }
  std::vector<std::vector<int>> adj(nv);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < b || mesh.neighbor(f, k) < 0) {  // each edge once
        if (cut.count(key(a, b)) || onCurve[a] || onCurve[b]) continue;
        adj[a].push_back(b);
        adj[b].push_back(a);
      }
    }
  std::vector<int> comp(nv, -1);
  int nc = 0;
  for (int s = 0; s < nv; ++s) {
    if (comp[s] >= 0 || onCurve[s]) continue;
    std::vector<int> stack{s};
    comp[s] = nc;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : adj[v])
        if (comp[w] < 0) comp[w] = nc, stack.push_back(w);
    }
    ++nc;
  }
  std::vector<double> vote(nc, 0.0);
  for (const Crossing& c : crossings)
    for (int v : {c.a, c.b})
      if (comp[v] >= 0) vote[comp[v]] += (Eigen::Vector3d(V.row(v)) - c.p).dot(c.side) > 0 ? 1 : -1;
  Eigen::VectorXd phi(nv);
  for (int v = 0; v < nv; ++v) {
    const double sign = comp[v] >= 0 && vote[comp[v]] < 0 ? -1.0 : 1.0;
    phi[v] = sign * d[v] / width;
  }
  return phi;
}

Eigen::VectorXd directionField(const SurfaceMesh& mesh, const SurfacePoint& p, const Eigen::Vector3d& d, double width) {
  if (!(width > 0)) throw InvalidInput("the level-set width W must be positive");
  if (p.face < 0 || p.face >= mesh.numFaces()) throw InvalidInput("the start point is not on the mesh");
  const Eigen::Vector3d n = mesh.faceNormals().row(p.face);
  Eigen::Vector3d across = n.cross(d);
  if (!(across.norm() > 1e-12)) throw InvalidInput("the direction is normal to the surface: give a tangent direction");
  across.normalize();
  const Eigen::Vector3d x0 = mesh.position(p);
  Eigen::VectorXd phi(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v)
    phi[v] = (Eigen::Vector3d(mesh.vertices().row(v)) - x0).dot(across) / width;
  return phi;
}

Eigen::VectorXd randomField(const SurfaceMesh& mesh, double width, unsigned seed) {
  if (!(width > 0)) throw InvalidInput("the level-set width W must be positive");
  const auto& V = mesh.vertices();
  const double extent = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, extent / width);
  Eigen::VectorXd phi(mesh.numVertices());
  for (int v = 0; v < phi.size(); ++v) phi[v] = U(rng);
  return phi;
}

// --- geodesic webs

std::vector<WebNode> webNodes(const SurfaceMesh& mesh, const Eigen::VectorXd& phiA, const Eigen::VectorXd& phiB,
                              int familyA, int familyB) {
  const int nv = mesh.numVertices();
  if (phiA.size() != nv || phiB.size() != nv) throw InvalidInput("each web field needs one value per vertex");
  const auto& F = mesh.faces();
  const auto& V = mesh.vertices();
  std::vector<WebNode> nodes;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    Eigen::Vector3d a, b;
    for (int k = 0; k < 3; ++k) a[k] = phiA[F(f, k)], b[k] = phiB[F(f, k)];
    Eigen::Matrix3d M;
    M.row(0).setOnes();
    M.row(1) = a.transpose();
    M.row(2) = b.transpose();
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(M);
    if (!(std::abs(lu.determinant()) > 1e-14 * (a.cwiseAbs().maxCoeff() + 1) * (b.cwiseAbs().maxCoeff() + 1))) continue;
    // the in-face gradients give the crossing angle
    const Eigen::Vector3d P0 = V.row(F(f, 0)), P1 = V.row(F(f, 1)), P2 = V.row(F(f, 2));
    const Eigen::Vector3d n = mesh.faceNormals().row(f);
    const double A2 = (P1 - P0).cross(P2 - P0).norm();
    auto grad = [&](const Eigen::Vector3d& s) {
      return Eigen::Vector3d((s[0] * n.cross(P2 - P1) + s[1] * n.cross(P0 - P2) + s[2] * n.cross(P1 - P0)) / A2);
    };
    const Eigen::Vector3d ga = grad(a).normalized(), gb = grad(b).normalized();
    const double angle = std::acos(std::min(1.0, std::abs(ga.dot(gb))));
    for (double k = std::ceil(a.minCoeff()); k <= a.maxCoeff(); ++k)
      for (double l = std::ceil(b.minCoeff()); l <= b.maxCoeff(); ++l) {
        const Eigen::Vector3d w = lu.solve(Eigen::Vector3d(1, k, l));
        if (w.minCoeff() < 0) continue;
        // on an edge: count it in one of its two faces only
        bool mine = true;
        for (int c = 0; c < 3; ++c)
          if (w[c] == 0) {
            const int g = mesh.neighbor(f, (c + 1) % 3);
            if (g >= 0 && g < f) mine = false;
          }
        if (!mine) continue;
        WebNode nd;
        nd.point = SurfacePoint{f, w};
        nd.familyA = familyA, nd.familyB = familyB;
        nd.levelA = static_cast<int>(k), nd.levelB = static_cast<int>(l);
        nd.angle = angle;
        nodes.push_back(nd);
      }
  }
  return nodes;
}

WebResult webPattern(const SurfaceMesh& mesh, const std::vector<Eigen::VectorXd>& phi0, const WebOptions& options) {
  const int m = static_cast<int>(phi0.size());
  if (m != options.families) throw InvalidInput("give one initial field per web family");
  if (m < 2) throw InvalidInput("a geodesic web has 2 or 3 families");
  const int nv = mesh.numVertices();
  Eigen::VectorXd x0(m * nv);
  for (int i = 0; i < m; ++i) {
    if (phi0[i].size() != nv) throw InvalidInput("each web field needs one value per vertex");
    x0.segment(i * nv, nv) = phi0[i];
  }
  const LevelSetEnergy E(mesh, options.levelSet, m, options.angle, options.angleWeight);
  WebResult w;
  w.fields = minimise(E, x0, options.levelSet);
  extractAndMeasure(mesh, w.fields, m, options.levelSet.width);
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      auto nd = webNodes(mesh, w.fields.phi.segment(i * nv, nv), w.fields.phi.segment(j * nv, nv), i, j);
      w.nodes.insert(w.nodes.end(), nd.begin(), nd.end());
    }
  if (!w.nodes.empty()) {
    double s = 0, s2 = 0;
    w.minAngle = M_PI, w.maxAngle = 0;
    for (const WebNode& nd : w.nodes) {
      s += nd.angle, s2 += nd.angle * nd.angle;
      w.minAngle = std::min(w.minAngle, nd.angle);
      w.maxAngle = std::max(w.maxAngle, nd.angle);
    }
    const double n = static_cast<double>(w.nodes.size());
    w.meanAngle = s / n;
    w.angleStd = std::sqrt(std::max(0.0, s2 / n - w.meanAngle * w.meanAngle));
  }
  return w;
}

}  // namespace geopat
