#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "geopat/core/error.h"
#include "geopat/core/least_squares.h"
#include "geopat/geodesic/darboux.h"
#include "geopat/geodesic/heat_distance.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"
#include "geopat/pattern/geodesic_web.h"
#include "geopat/pattern/initial_fields.h"
#include "geopat/pattern/level_set.h"
#include "geopat/pattern/parallel_transport.h"

using namespace geopat;

namespace {

SurfaceMesh cutty() { return readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off"); }

// A start of planes across the mesh, whose sections are not geodesics: levels at spacing W across
// the direction (1, 0.3, 0) through the vertex centroid.
Eigen::VectorXd planesAcross(const SurfaceMesh& m, double W) {
  return directionField(m, m.closestPoint(m.vertices().colwise().mean().transpose()), Eigen::Vector3d(1, 0.3, 0), W);
}

// The monkey saddle of n x n vertices at the width the bench uses (2/15), and planes across it.
struct Saddle {
  SurfaceMesh m;
  double W = 2.0 / 15;
  Eigen::VectorXd phi0;
};
Saddle saddle(int n) {
  Saddle s{makeMonkeySaddle(1.0, n - 1)};
  s.phi0 = planesAcross(s.m, s.W);
  return s;
}

// Worst relative error of the analytic gradient against central differences at a few vertices.
double worstGradientError(const LevelSetEnergy& E, const Eigen::VectorXd& phi, const std::vector<int>& at) {
  Eigen::VectorXd g;
  E.evaluate(phi, &g);
  double worst = 0;
  for (int v : at) {
    const double h = 1e-6;
    Eigen::VectorXd p = phi, q = phi;
    p[v] += h;
    q[v] -= h;
    const double fd = (E.evaluate(p).total - E.evaluate(q).total) / (2 * h);
    worst = std::max(worst, std::abs(fd - g[v]) / std::max(std::abs(fd), 1e-8));
  }
  return worst;
}

Eigen::VectorXd noisyPlanes(const SurfaceMesh& m, const Eigen::Vector3d& dir, double W, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0, 0.05);
  Eigen::VectorXd phi(m.numVertices());
  for (int v = 0; v < m.numVertices(); ++v) phi[v] = Eigen::Vector3d(m.vertices().row(v)).dot(dir) / W + N(rng);
  return phi;
}

// Mean |kappa_g| along the longer polylines of a family of levels.
double meanGeodesicCurvature(const SurfaceMesh& m, const std::vector<std::vector<MeshCurve>>& levels, double spacing) {
  double kg = 0;
  int n = 0;
  for (const auto& level : levels)
    for (const auto& c : level) {
      if (c.points.size() < 10) continue;
      DarbouxOptions d;
      d.spacing = spacing;
      const DarbouxFrame fr = darbouxFrame(m, c.points, d);
      for (size_t k = 2; k + 2 < fr.s.size(); ++k) kg += std::abs(fr.geodesicCurvature[k]), ++n;
    }
  return n ? kg / n : 0.0;
}

}  // namespace

TEST(LevelSet, AnalyticGradientMatchesFiniteDifferences) {
  const SurfaceMesh m = cutty();
  LevelSetOptions o;
  o.width = 2.0;
  o.lambda = 0.1;
  o.nu = 2.0;
  const LevelSetEnergy E(m, o);
  const Eigen::VectorXd phi = noisyPlanes(m, Eigen::Vector3d::UnitX(), o.width, 1);
  EXPECT_LT(worstGradientError(E, phi, {0, 17, 300, 640, 1000, 1271}), 1e-6);
  // the least-squares form Gauss-Newton works on is the same energy
  Eigen::VectorXd r;
  E.residuals(phi, r);
  const auto t = E.evaluate(phi);
  EXPECT_NEAR(r.squaredNorm(), t.total, 1e-12 * t.total);
  EXPECT_NEAR(t.total, t.curvature + o.lambda * t.regularity + o.nu * t.width, 1e-12 * t.total);
}

// After its first evaluation the energy scatters the Jacobian's values into the pattern it made
// then: at another phi that Jacobian is the one a fresh energy sorts its triplets into, for a
// level set and for a web of three families.
TEST(LevelSet, TheJacobiansKeptPatternGivesTheSortedTriplets) {
  const SurfaceMesh m = cutty();
  LevelSetOptions o;
  o.width = 2.0;
  for (int families : {1, 3}) {
    const LevelSetEnergy kept(m, o, families, M_PI / 3), fresh(m, o, families, M_PI / 3);
    Eigen::VectorXd a(families * m.numVertices()), b(a.size());
    for (int i = 0; i < families; ++i) {
      const Eigen::Vector3d dir(std::cos(i), std::sin(i), 0.2);
      a.segment(i * m.numVertices(), m.numVertices()) = noisyPlanes(m, dir, o.width, 1 + i);
      b.segment(i * m.numVertices(), m.numVertices()) = noisyPlanes(m, dir, o.width, 7 + i);
    }
    Eigen::VectorXd r, rFresh;
    Eigen::SparseMatrix<double> J, JFresh;
    kept.residuals(a, r, &J);
    kept.residuals(b, r, &J);
    fresh.residuals(b, rFresh, &JFresh);
    ASSERT_EQ(J.nonZeros(), JFresh.nonZeros());
    // (the kept pattern's evaluations, and those without J, compute the families' and pairs'
    // parts side by side; the first, gathering triplets, one after the other)
    EXPECT_EQ((r - rFresh).norm(), 0.0);
    Eigen::VectorXd rAlone;
    kept.residuals(b, rAlone, nullptr);
    EXPECT_EQ((rAlone - rFresh).norm(), 0.0);
    const Eigen::SparseMatrix<double> D = J - JFresh;
    EXPECT_LE(D.norm(), 1e-14 * JFresh.norm()) << families << " families";
    EXPECT_GT(J.nonZeros(), 0);
  }
}

TEST(LevelSet, WebGradientWithTheAngleTermMatchesFiniteDifferences) {
  const SurfaceMesh m = cutty();
  LevelSetOptions o;
  o.width = 2.0;
  const int nv = m.numVertices();
  for (int families : {2, 3}) {
    const LevelSetEnergy E(m, o, families, families == 2 ? M_PI / 2 : M_PI / 3, 2.0);
    Eigen::VectorXd phi(families * nv);
    for (int i = 0; i < families; ++i) {
      const double a = 0.4 + i * M_PI / 3;
      phi.segment(i * nv, nv) = noisyPlanes(m, Eigen::Vector3d(std::cos(a), std::sin(a), 0), o.width, 2 + i);
    }
    std::vector<int> at;
    for (int i = 0; i < families; ++i)
      for (int v : {5, 400, 999}) at.push_back(i * nv + v);
    EXPECT_LT(worstGradientError(E, phi, at), 1e-6) << families;
    EXPECT_GT(E.evaluate(phi).angle, 0);
  }
}

class CylinderLevels : public ::testing::TestWithParam<LevelSetSolver> {};

TEST_P(CylinderLevels, BecomeGeodesicsAtTheWidth) {
  const double r = 2.0, W = 0.5;
  const SurfaceMesh m = makeCylinder(r, 6.0, 32, 24);
  Eigen::VectorXd phi0(m.numVertices());
  for (int v = 0; v < m.numVertices(); ++v)  // tilted levels (ellipses, not geodesics), wrong spacing
    phi0[v] = (m.vertices()(v, 2) + 0.1 * m.vertices()(v, 0)) / (1.1 * W);
  LevelSetOptions o;
  o.width = W;
  o.solver = GetParam();
  if (o.solver == LevelSetSolver::LBFGS) o.maxIterations = 3000;  // evaluations: L-BFGS is slow on this mode
  const LevelSetResult res = levelSetPattern(m, phi0, o);
  std::printf("cylinder, %d faces, %s: F %.3e -> %.3e, %d %s, %.3f s\n", m.numFaces(),
              o.solver == LevelSetSolver::GaussNewton ? "Gauss-Newton" : "L-BFGS", res.initial.total, res.final.total,
              res.iterations, o.solver == LevelSetSolver::GaussNewton ? "iterations" : "evaluations",
              res.seconds.back());
  EXPECT_LT(res.final.total, 1e-6 * res.initial.total);
  ASSERT_EQ(res.levels.size(), 1u);
  const auto& levels = res.levels[0];
  ASSERT_GE(levels.size(), 8u);
  // every level is a closed curve around the cylinder: a circle, a geodesic
  EXPECT_LT(meanGeodesicCurvature(m, levels, 0.5), 0.01 / r);
  // spacing W within 1 % between neighbouring levels, as the pattern measures it
  ASSERT_EQ(res.spacing[0].size(), levels.size() - 1);
  for (const SpacingProfile& sp : res.spacing[0]) {
    ASSERT_GE(sp.hits, 5);
    EXPECT_NEAR(sp.mean, W, 0.01 * W);
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, CylinderLevels,
                         ::testing::Values(LevelSetSolver::GaussNewton, LevelSetSolver::LBFGS));

TEST(LevelSet, GaussNewtonConvergesOnAFinerCylinderWhereLbfgsStalls) {
  const double W = 0.5;
  const SurfaceMesh m = makeCylinder(2.0, 6.0, 64, 48);
  Eigen::VectorXd phi0(m.numVertices());
  for (int v = 0; v < m.numVertices(); ++v) phi0[v] = (m.vertices()(v, 2) + 0.1 * m.vertices()(v, 0)) / (1.1 * W);
  LevelSetOptions o;
  o.width = W;
  const LevelSetResult gn = levelSetPattern(m, phi0, o);
  o.solver = LevelSetSolver::LBFGS;
  o.maxIterations = 500;
  const LevelSetResult lb = levelSetPattern(m, phi0, o);
  std::printf(
      "cylinder, %d faces: Gauss-Newton F %.3e in %d iterations (%.3f s); L-BFGS F %.3e after %d evaluations (%.3f "
      "s)\n",
      m.numFaces(), gn.final.total, gn.iterations, gn.seconds.back(), lb.final.total, lb.iterations, lb.seconds.back());
  EXPECT_LT(gn.final.total, 1e-8 * gn.initial.total);
  EXPECT_LT(gn.final.total, 1e-3 * lb.final.total);
}

TEST(LevelSet, CuttyEnergyFallsMonotonicallyAndTheCurvatureTermCollapses) {
  const SurfaceMesh m = cutty();
  const double W = 1.0;
  const Eigen::VectorXd phi0 = planesAcross(m, W);
  LevelSetOptions o;
  o.width = W;
  const LevelSetResult res = levelSetPattern(m, phi0, o);
  std::printf(
      "cutty.off, %d vertices, Gauss-Newton: F %.4e -> %.4e, F_k %.4e -> %.4e, F_w %.4e -> %.4e, %d iterations, %.3f "
      "s, %zu levels, coverage %.3f\n",
      m.numVertices(), res.initial.total, res.final.total, res.initial.curvature, res.final.curvature,
      res.initial.width, res.final.width, res.iterations, res.seconds.back(), res.levels[0].size(), res.coverage[0]);
  for (size_t i = 1; i < res.energy.size(); ++i) EXPECT_LE(res.energy[i], res.energy[i - 1]);
  EXPECT_LT(res.final.total, 0.2 * res.initial.total);
  EXPECT_LT(res.final.curvature, 0.05 * res.initial.curvature);
  EXPECT_GE(res.levels[0].size(), 20u);
}

// The default stop (relative tolerance 1e-4) against the former one (1e-9): the same minimum to
// well within 1 % of F, in fewer iterations. Both on cutty.off, from planes across it.
TEST(LevelSet, DefaultStopLiesWithinAPercentOfTheConvergedEnergy) {
  const SurfaceMesh m = cutty();
  const double W = 1.0;
  const Eigen::VectorXd phi0 = planesAcross(m, W);
  LevelSetOptions o;
  o.width = W;
  LevelSetOptions tight = o;
  tight.relativeTolerance = 1e-9;
  tight.maxIterations = 300;
  const LevelSetResult def = levelSetPattern(m, phi0, o), conv = levelSetPattern(m, phi0, tight);
  std::printf("cutty.off: default stop F %.6e after %d iterations (%d factorisations), tolerance 1e-9: F %.6e after %d\n",
              def.final.total, def.iterations, def.factorizations, conv.final.total, conv.iterations);
  EXPECT_EQ(def.stop, PatternStop::Converged);
  EXPECT_LT(def.final.total, 1.01 * conv.final.total);
  EXPECT_GE(def.final.total, conv.final.total);
  EXPECT_LT(def.iterations, conv.iterations);
}

// On the parabolic cyclide at W = 1.5, from planes across (1, 0.3, 0) through its middle, the
// damping was lowered 3 times after every accepted step, however badly the model had foreseen
// it, down to 6e-12 at the 12th iteration; its 12 tries, each damping 4 times the last, then
// found no lower F, which counted as converged: F = 56.43 (before 2026-12-21), 9 % above the
// minimum the energy still falls to (51.80). The damping now follows the gain ratio (raised after
// a step with less than a quarter of the model's decrease): after the default stop, 40 more
// iterations at tolerance 1e-9 lower F by less than 1 %.
TEST(LevelSet, TheDampingFollowsTheGainSoTheMinimiserDoesNotStopEarly) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/parabolic_cyclide.off");
  const double W = 1.5;
  const Eigen::VectorXd phi0 = planesAcross(m, W);
  LevelSetOptions o;
  o.width = W;
  const LevelSetResult def = levelSetPattern(m, phi0, o);
  LevelSetOptions more = o;
  more.relativeTolerance = 1e-9;
  more.maxIterations = 40;
  const LevelSetResult again = minimiseLevelSetEnergy(LevelSetEnergy(m, more), def.phi, more);
  std::printf("parabolic cyclide, W = 1.5: default stop F %.4f after %d iterations; 40 more: F %.4f\n",
              def.final.total, def.iterations, again.final.total);
  EXPECT_EQ(def.stop, PatternStop::Converged);
  EXPECT_GT(again.final.total, 0.99 * def.final.total);
  EXPECT_LT(def.final.total, 0.95 * 56.43);  // (where it stopped before)
}

// The monkey saddle's level set (14,400 vertices, W = 2/15) crawls: the levels turn slowly on the
// surface, each Gauss-Newton step lowering F by about 2e-4 of it. Taking each full step again
// while F falls (LevelSetOptions::extrapolate) reaches a lower F in fewer iterations (measured:
// 24 against 38), F never rising.
TEST(LevelSet, ExtrapolatingAlongTheCrawlStopsSoonerAndLower) {
  const auto [m, W, phi0] = saddle(120);
  LevelSetOptions o;
  o.width = W;
  LevelSetOptions plain = o;
  plain.extrapolate = false;
  const LevelSetResult ex = levelSetPattern(m, phi0, o), pl = levelSetPattern(m, phi0, plain);
  std::printf("monkey saddle, %d vertices: extrapolating F %.5f after %d iterations, plain F %.5f after %d\n",
              m.numVertices(), ex.final.total, ex.iterations, pl.final.total, pl.iterations);
  EXPECT_EQ(ex.stop, PatternStop::Converged);
  EXPECT_LE(ex.final.total, pl.final.total);
  EXPECT_LT(ex.iterations, 0.8 * pl.iterations);
  for (size_t i = 1; i < ex.energy.size(); ++i) EXPECT_LE(ex.energy[i], ex.energy[i - 1]);
}

// Levenberg-Marquardt on 200 copies of Rosenbrock's function (r = 10 (y - x^2), 1 - x) from its
// classic start (-1.2, 1), a zero-residual problem whose minimum is (1, 1). From there the
// Gauss-Newton step and its halvings all raise F, so that mu is raised: those damped systems are
// solved by conjugate gradients preconditioned with the iteration's factor.
TEST(LeastSquares, RosenbrockReachesItsMinimumReusingTheFactor) {
  const int blocks = 200, n = 2 * blocks;
  const ResidualFunction rosenbrock = [blocks, n](const Eigen::VectorXd& x, Eigen::VectorXd& r,
                                                  Eigen::SparseMatrix<double>* J) {
    r.resize(n);
    std::vector<Eigen::Triplet<double>> T;
    for (int b = 0; b < blocks; ++b) {
      const int i = 2 * b;
      r[i] = 10 * (x[i + 1] - x[i] * x[i]);
      r[i + 1] = 1 - x[i];
      T.emplace_back(i, i + 1, 10.0);
      T.emplace_back(i, i, -20 * x[i]);
      T.emplace_back(i + 1, i, -1.0);
    }
    if (J) {
      J->resize(n, n);
      J->setFromTriplets(T.begin(), T.end());
    }
  };
  Eigen::VectorXd x(n);
  for (int b = 0; b < blocks; ++b) x.segment<2>(2 * b) << -1.2, 1.0;
  LeastSquaresOptions o;
  o.maxIterations = 200;
  o.relativeTolerance = 1e-14;
  o.absoluteTolerance = 1e-24;
  const LeastSquaresReport rep = levenbergMarquardt(rosenbrock, x, o);
  std::printf("Rosenbrock x %d: F %.3e -> %.3e in %d iterations, %d factorisations, %d CG iterations\n", blocks,
              rep.initial, rep.final, rep.iterations, rep.factorizations, rep.cgIterations);
  EXPECT_EQ(rep.stop, LeastSquaresStop::Converged);
  EXPECT_LT((x - Eigen::VectorXd::Ones(n)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_GT(rep.cgIterations, 0);               // some damped systems were solved on a factor...
  EXPECT_LT(rep.factorizations, rep.iterations + 4);  // ...not refactorised
}

// A linear least-squares problem whose Jacobian's pattern changes between evaluations (an
// explicit zero added at every other one): J^T J is made again for each new pattern, and the
// minimiser reaches the normal equations' solution (a dense QR's) to round-off.
TEST(LeastSquares, AJacobianWhosePatternChangesStillGivesTheLeastSquaresSolution) {
  const int rows = 60, n = 20;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, n);
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k < 3; ++k) A(i, (i + 7 * k) % n) = U(rng);
  Eigen::VectorXd b(rows);
  for (int i = 0; i < rows; ++i) b[i] = U(rng);
  int calls = 0;
  const ResidualFunction linear = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::SparseMatrix<double>* J) {
    r = A * x - b;
    if (!J) return;
    std::vector<Eigen::Triplet<double>> T;
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < n; ++j)
        if (A(i, j) != 0) T.emplace_back(i, j, A(i, j));
    if (calls++ % 2 == 1) T.emplace_back(calls % rows, (calls * 3 + 1) % n, 0.0);  // (a structural zero)
    J->resize(rows, n);
    J->setFromTriplets(T.begin(), T.end());
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  LeastSquaresOptions o;
  o.relativeTolerance = 1e-15;
  o.maxIterations = 20;
  o.reuseFactor = 0;
  const LeastSquaresReport rep = levenbergMarquardt(linear, x, o);
  const Eigen::VectorXd exact = A.colPivHouseholderQr().solve(b);
  EXPECT_GE(calls, 3);
  EXPECT_LT((x - exact).norm(), 1e-8 * exact.norm()) << rep.iterations << " iterations";
}

// An earlier iteration's factor as the preconditioner of conjugate gradients (reuseFactor) on
// the level-set energy of a 10k-vertex monkey saddle at W = 2/15, from planes across a direction:
// the same minimum to 1e-4 of F as with a factorisation every iteration, F never rising, and most
// iterations without a factorisation (28 iterations on 10 factors, measured).
TEST(LeastSquares, ReusingAnEarlierFactorReachesTheSameMinimumWithFewerFactorisations) {
  const auto [m, W, phi0] = saddle(100);
  LevelSetOptions lo;
  lo.width = W;
  const LevelSetEnergy E(m, lo);
  const ResidualFunction residuals = [&E](const Eigen::VectorXd& x, Eigen::VectorXd& r,
                                          Eigen::SparseMatrix<double>* J) { E.residuals(x, r, J); };
  LeastSquaresReport rep[2];
  Eigen::VectorXd x[2] = {phi0, phi0};
  std::vector<double> F[2];
  for (int k = 0; k < 2; ++k) {
    LeastSquaresOptions o;
    o.relativeTolerance = lo.relativeTolerance;
    o.maxIterations = lo.maxIterations;
    o.reuseFactor = k == 0 ? 0 : 3;
    o.iterationDone = [&F, k](int, double f) {
      F[k].push_back(f);
      return true;
    };
    rep[k] = levenbergMarquardt(residuals, x[k], o);
  }
  std::printf(
      "monkey saddle, %d vertices: a factor every iteration F %.6f, %d iterations, %d factorisations; reusing "
      "earlier factors F %.6f, %d iterations, %d factorisations, %d solves on an earlier factor, %d CG iterations\n",
      m.numVertices(), rep[0].final, rep[0].iterations, rep[0].factorizations, rep[1].final, rep[1].iterations,
      rep[1].factorizations, rep[1].reusedFactors, rep[1].cgIterations);
  EXPECT_EQ(rep[0].reusedFactors, 0);
  EXPECT_GE(rep[0].factorizations, rep[0].iterations);
  EXPECT_NEAR(rep[1].final, rep[0].final, 1e-4 * rep[0].final);
  EXPECT_GT(rep[1].reusedFactors, rep[1].iterations / 2);
  EXPECT_LT(rep[1].factorizations, rep[1].iterations / 2);
  for (size_t i = 1; i < F[1].size(); ++i) EXPECT_LE(F[1][i], F[1][i - 1]);
}

// A web's two fields as blocks: each factorisation is of the damped system's diagonal blocks
// (each field's own system), the preconditioner of conjugate gradients on the whole, coupled
// one. The same minimum as factorising the whole system, with no whole factorisation needed.
TEST(LeastSquares, AWebsFieldsFactorisedApartReachTheSameMinimum) {
  const SurfaceMesh m = makeMonkeySaddle(1.0, 39);
  const double W = 2.0 / 15;
  const SurfacePoint c = m.closestPoint(m.vertices().colwise().mean());
  Eigen::VectorXd x0(2 * m.numVertices());
  x0 << directionField(m, c, Eigen::Vector3d(1, 0.3, 0), W), directionField(m, c, Eigen::Vector3d(-0.3, 1, 0), W);
  LevelSetOptions lo;
  lo.width = W;
  const LevelSetEnergy E(m, lo, 2);
  const ResidualFunction residuals = [&E](const Eigen::VectorXd& x, Eigen::VectorXd& r,
                                          Eigen::SparseMatrix<double>* J) { E.residuals(x, r, J); };
  LeastSquaresReport rep[2];
  Eigen::VectorXd x[2] = {x0, x0};
  for (int k = 0; k < 2; ++k) {
    LeastSquaresOptions o;
    o.relativeTolerance = 1e-9;
    o.maxIterations = 200;
    o.blocks = k == 0 ? 1 : 2;
    rep[k] = levenbergMarquardt(residuals, x[k], o);
  }
  std::printf("web, %d vertices: whole F %.8f, %d iterations, %d factorisations; blocks F %.8f, %d iterations, "
              "%d factorisations, %d CG iterations (ctest -R AWebsFields -V)\n",
              m.numVertices(), rep[0].final, rep[0].iterations, rep[0].factorizations, rep[1].final,
              rep[1].iterations, rep[1].factorizations, rep[1].cgIterations);
  EXPECT_LT(rep[0].final, 0.3 * rep[0].initial);  // (a real descent)
  EXPECT_NEAR(rep[1].final, rep[0].final, 1e-6 * rep[0].final);
  EXPECT_LT((x[1] - x[0]).lpNorm<Eigen::Infinity>(), 1e-2);  // the same levels to 1 % of W (F is flat along some)
  EXPECT_EQ(rep[0].blockFactorizations, 0);
  EXPECT_EQ(rep[1].blockFactorizations, rep[1].factorizations);  // (never the whole system)
  // the second field's block has the first's pattern: its analysis (METIS's ordering) a copy,
  // whose factors still precondition the whole system so well that it never needs factorising
  EXPECT_EQ(rep[0].sharedAnalyses, 0);
  EXPECT_EQ(rep[1].sharedAnalyses, 1);
}

TEST(LevelSet, DistanceFieldIsTheSignedDistanceToTheSource) {
  const SurfaceMesh m = makeGrid(80, 60, 8.0, 6.0);
  const HeatDistanceSolver heat(m);
  const SurfacePoint c = m.closestPoint(Eigen::Vector3d(4.1, 3.05, 0));
  const MeshCurve src = traceBothWays(m, c, Eigen::Vector3d(1, 0, 0), 100.0);
  const double W = 0.5;
  const Eigen::VectorXd phi = distanceField(m, heat, src, W);
  // The sign everywhere off the curve; the levels parallel to it at spacing W: phi - y / W is
  // nearly constant on each side (the heat method smooths the distance within about h of the
  // source, which shifts it by a constant; the optimisation removes that).
  int wrongSide = 0;
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (int v = 0; v < m.numVertices(); ++v) {
    const double x = m.vertices()(v, 0), y = m.vertices()(v, 1) - 3.05;  // left of +x (n = +z) is +y
    if (std::abs(y) < 0.3) continue;
    wrongSide += (phi[v] > 0) != (y > 0);
    if (x < 0.5 || x > 7.5) continue;  // the ends of the source, on the boundary
    const int s = y > 0;
    lo[s] = std::min(lo[s], phi[v] - y / W), hi[s] = std::max(hi[s], phi[v] - y / W);
  }
  std::printf(
      "signed heat distance on an 8 x 6 grid (h = 0.1), W = %.1f: phi - y/W in [%.4f, %.4f] (right), [%.4f, %.4f] "
      "(left)\n",
      W, lo[0], hi[0], lo[1], hi[1]);
  EXPECT_EQ(wrongSide, 0);
  EXPECT_LT(hi[0] - lo[0], 0.05);
  EXPECT_LT(hi[1] - lo[1], 0.05);
  EXPECT_LT(std::max({std::abs(lo[0]), std::abs(hi[0]), std::abs(lo[1]), std::abs(hi[1])}), 0.25);
}

TEST(LevelSet, RandomStartStillLowersTheEnergy) {
  const SurfaceMesh m = makeCylinder(2.0, 3.0, 24, 12);
  LevelSetOptions o;
  o.width = 0.5;
  const LevelSetResult res = levelSetPattern(m, randomField(m, o.width, 7), o);
  EXPECT_LT(res.final.total, 0.01 * res.initial.total);
  EXPECT_EQ(randomField(m, 1.0, 3), randomField(m, 1.0, 3));
}

TEST(LevelSet, CancelThrowsAndBadInputIsRefused) {
  const SurfaceMesh m = makeCylinder(2.0, 3.0, 24, 12);
  LevelSetOptions o;
  o.progress = [](double) { return false; };
  EXPECT_THROW(levelSetPattern(m, randomField(m, 1.0), o), Cancelled);
  LevelSetOptions bad;
  bad.width = 0;
  EXPECT_THROW(levelSetPattern(m, randomField(m, 1.0), bad), InvalidInput);
  EXPECT_THROW(levelSetPattern(m, Eigen::VectorXd::Zero(3), {}), InvalidInput);
}

TEST(GeodesicWeb, TwoFamiliesCrossAtRightAnglesOnACylinder) {
  const double r = 2.0, W = 0.5;
  const SurfaceMesh m = makeCylinder(r, 4.0, 48, 32);
  const int nv = m.numVertices();
  // start: two tilted families, 70 degrees apart
  std::vector<Eigen::VectorXd> phi0(2, Eigen::VectorXd(nv));
  for (int v = 0; v < nv; ++v) {
    const double x = m.vertices()(v, 0), y = m.vertices()(v, 1), z = m.vertices()(v, 2);
    const double s = r * std::atan2(y, x);  // arc length around (a seam at -pi/pi)
    phi0[0][v] = (z + 0.1 * x) / W;
    phi0[1][v] = (s * std::cos(0.35) + z * std::sin(0.35)) / W;
  }
  // the second family's seam jump breaks it: use a half cylinder
  WebOptions o;
  o.levelSet.width = W;
  const SurfaceMesh half = [&] {
    std::vector<int> keep;
    for (int f = 0; f < m.numFaces(); ++f) {
      const Eigen::Vector3d c =
          (m.vertices().row(m.faces()(f, 0)) + m.vertices().row(m.faces()(f, 1)) + m.vertices().row(m.faces()(f, 2))) /
          3;
      if (c.y() > 0.1) keep.push_back(f);
    }
    Eigen::MatrixX3i F(keep.size(), 3);
    for (size_t i = 0; i < keep.size(); ++i) F.row(i) = m.faces().row(keep[i]);
    return SurfaceMesh(m.vertices(), F);
  }();
  const WebResult web = webPattern(half, phi0, o);
  std::printf(
      "two-family web on a half cylinder: F %.3e -> %.3e (angle term %.3e -> %.3e), %zu nodes, angle %.3f +- %.3f deg "
      "(%.3f..%.3f)\n",
      web.fields.initial.total, web.fields.final.total, web.fields.initial.angle, web.fields.final.angle,
      web.nodes.size(), web.meanAngle * 180 / M_PI, web.angleStd * 180 / M_PI, web.minAngle * 180 / M_PI,
      web.maxAngle * 180 / M_PI);
  EXPECT_LT(web.fields.final.total, 1e-4 * web.fields.initial.total);
  EXPECT_NEAR(web.meanAngle, M_PI / 2, 0.5 * M_PI / 180);
  EXPECT_GT(web.minAngle, 87 * M_PI / 180);
  ASSERT_EQ(web.fields.levels.size(), 2u);
  // the nodes: every level of one family meets every level of the other once (both are geodesics
  // on the developed half cylinder: straight lines crossing at 90 degrees)
  EXPECT_GT(web.nodes.size(), 50u);
  EXPECT_LT(meanGeodesicCurvature(half, web.fields.levels[0], 0.5), 0.02 / r);
  EXPECT_LT(meanGeodesicCurvature(half, web.fields.levels[1], 0.5), 0.02 / r);
}

TEST(GeodesicWeb, ThreeFamiliesCrossAtSixtyDegreesOnAPlane) {
  const SurfaceMesh m = makeGrid(30, 30, 6.0, 6.0);
  const int nv = m.numVertices();
  const double W = 0.6;
  std::vector<Eigen::VectorXd> phi0(3, Eigen::VectorXd(nv));
  for (int i = 0; i < 3; ++i) {
    const double a = 0.2 + i * 65 * M_PI / 180;  // directions of the gradients, 65 degrees apart
    for (int v = 0; v < nv; ++v) phi0[i][v] = (m.vertices()(v, 0) * std::cos(a) + m.vertices()(v, 1) * std::sin(a)) / W;
  }
  WebOptions o;
  o.families = 3;
  o.angle = M_PI / 3;
  o.levelSet.width = W;
  const WebResult web = webPattern(m, phi0, o);
  std::printf("three-family web on a plane: angle term %.3e -> %.3e, %zu nodes, angle %.3f +- %.3f deg\n",
              web.fields.initial.angle, web.fields.final.angle, web.nodes.size(), web.meanAngle * 180 / M_PI,
              web.angleStd * 180 / M_PI);
  EXPECT_NEAR(web.meanAngle, M_PI / 3, 0.2 * M_PI / 180);
  EXPECT_LT(web.angleStd, 0.2 * M_PI / 180);
  // on a plane every pair of straight families crosses in a lattice: count per pair ~ area sin(60)/W^2
  EXPECT_GT(web.nodes.size(), 3u * 60);
}

// Inside its iterations (a factorisation, a solve) the level set's callback is asked with -1
// every 50 ms whether to go on, and a no there cancels: without it, Cancel waited for the
// iteration's end (about 6 s at 1M triangles).
TEST(LevelSet, CancelReachesItInsideAnIteration) {
  const SurfaceMesh m = makeMonkeySaddle(1.0, 141);  // 20,164 vertices
  const double W = 2.0 / 15;
  LevelSetOptions o;
  o.width = W;
  o.maxIterations = 3;
  int fractions = 0, asks = 0;
  o.progress = [&](double f) { return (f < 0 ? ++asks : ++fractions), true; };
  const LevelSetResult res = levelSetPattern(m, planesAcross(m, W), o);
  std::printf("3 iterations on %d vertices: %d fractions told, asked %d times in between\n", m.numVertices(),
              fractions, asks);
  EXPECT_EQ(fractions, res.iterations);
  EXPECT_GT(asks, 0);
  int told = 0;
  o.progress = [&](double f) { return f >= 0 && ++told; };  // no on the first ask with -1
  EXPECT_THROW(levelSetPattern(m, planesAcross(m, W), o), Cancelled);
  EXPECT_LT(told, o.maxIterations);
}
