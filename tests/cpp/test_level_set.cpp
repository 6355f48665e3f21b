#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "geopat/geodesic/darboux.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"
#include "geopat/pattern/level_set.h"

using namespace geopat;

TEST(LevelSet, AnalyticGradientMatchesFiniteDifferences) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  LevelSetOptions o;
  o.width = 2.0;
  o.lambda = 0.1;
  const LevelSetEnergy E(m, o);
  std::mt19937 rng(1);
  std::normal_distribution<double> N(0, 0.05);
  Eigen::VectorXd phi(m.numVertices());
  for (int v = 0; v < m.numVertices(); ++v) phi[v] = m.vertices()(v, 0) / o.width + N(rng);
  Eigen::VectorXd g;
  E.evaluate(phi, &g);
  double worst = 0;
  for (int v : {0, 17, 300, 640, 1000, 1271}) {
    const double h = 1e-6;
    Eigen::VectorXd p = phi, q = phi;
    p[v] += h;
    q[v] -= h;
    const double fd = (E.evaluate(p).total - E.evaluate(q).total) / (2 * h);
    worst = std::max(worst, std::abs(fd - g[v]) / std::max(std::abs(fd), 1e-8));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(LevelSet, CylinderLevelsBecomeGeodesicsAtTheWidth) {
  const double r = 2.0, W = 0.5;
  const SurfaceMesh m = makeCylinder(r, 6.0, 32, 24);
  Eigen::VectorXd phi0(m.numVertices());
  for (int v = 0; v < m.numVertices(); ++v)  // tilted levels (ellipses, not geodesics), wrong spacing
    phi0[v] = (m.vertices()(v, 2) + 0.1 * m.vertices()(v, 0)) / (1.1 * W);
  LevelSetOptions o;
  o.width = W;
  o.maxIterations = 3000;  // L-BFGS is slow on this mode; a Gauss-Newton variant is for issue 5
  const LevelSetResult res = levelSetPattern(m, phi0, o);
  std::printf("cylinder, %d faces: F %.3e -> %.3e, %zu improving evaluations\n", m.numFaces(), res.initial.total,
              res.final.total, res.energy.size());
  EXPECT_LT(res.final.total, 1e-6 * res.initial.total);
  ASSERT_GE(res.levels.size(), 8u);
  // every level is a closed curve around the cylinder: a circle, a geodesic
  double kg = 0;
  int n = 0;
  for (const auto& level : res.levels)
    for (const auto& c : level) {
      if (c.points.size() < 10) continue;
      DarbouxOptions d;
      d.spacing = 0.5;
      const DarbouxFrame fr = darbouxFrame(m, c.points, d);
      for (size_t k = 2; k + 2 < fr.s.size(); ++k) kg += std::abs(fr.geodesicCurvature[k]), ++n;
    }
  EXPECT_LT(kg / n, 0.01 / r);
  // spacing W within 1 % between neighbouring levels
  for (size_t i = 0; i + 1 < res.levels.size(); ++i) {
    const SpacingProfile sp = measureSpacing(m, res.levels[i], res.levels[i + 1]);
    if (sp.hits < 5) continue;
    EXPECT_NEAR(sp.mean, W, 0.01 * W) << i;
  }
}
