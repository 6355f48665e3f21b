#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "geopat/core/error.h"
#include "geopat/geodesic/transport.h"
#include "geopat/mesh/primitives.h"
#include "geopat/pattern/parallel_transport.h"

using namespace geopat;

namespace {
// The faces of a mesh whose centroid passes a test, as a new mesh (same vertices).
template <class Keep>
SurfaceMesh cut(const SurfaceMesh& m, Keep keep) {
  std::vector<Eigen::Vector3i> F;
  for (int f = 0; f < m.numFaces(); ++f) {
    const Eigen::Vector3d c =
        (m.vertices().row(m.faces()(f, 0)) + m.vertices().row(m.faces()(f, 1)) + m.vertices().row(m.faces()(f, 2))) /
        3.0;
    if (keep(c)) F.push_back(m.faces().row(f));
  }
  Eigen::MatrixX3i FM(F.size(), 3);
  for (size_t i = 0; i < F.size(); ++i) FM.row(i) = F[i];
  return SurfaceMesh(m.vertices(), FM);
}
}  // namespace

TEST(Spacing, ParallelLinesOnAPlane) {
  const SurfaceMesh m = makeGrid(40, 40, 10.0, 10.0);
  const MeshCurve a = traceBothWays(m, m.closestPoint({5, 3, 0}), {1, 0, 0}, 1e9);
  const MeshCurve b = traceBothWays(m, m.closestPoint({5, 4.25, 0}), {1, 0.02, 0}, 1e9);
  SpacingOptions o;
  o.step = 0.5;
  const SpacingProfile p = measureSpacing(m, a, b, o);
  ASSERT_GT(p.hits, 10);
  for (size_t i = 0; i < p.s.size(); ++i) {
    if (std::isnan(p.width[i])) continue;
    const double x = m.position(a.points.front()).x() + p.s[i];
    EXPECT_NEAR(p.width[i], 1.25 + 0.02 * (x - 5) / std::sqrt(1.0), 0.02 * 0.02 * 10 + 1e-9);  // nearly parallel
  }
  EXPECT_NO_THROW(transportAlong(m, a.points, {1, 0, 0}));  // the joined curve's points are neighbours
}

TEST(ParallelTransportMethod, SphereCapWidestAtTheSource) {
  const double R = 10, W = 1.0;
  const SurfaceMesh cap = cut(makeIcosphere(R, 5), [&](const Eigen::Vector3d& c) { return c.z() > 0.3 * R; });
  ParallelTransportOptions o;
  o.width = W;
  const Pattern p = parallelTransportPattern(cap, cap.closestPoint({0, 0, R}), {1, 0, 0}, o);
  ASSERT_GE(p.curves.size(), 5u);
  ASSERT_EQ(p.spacing.size(), p.curves.size() - 1);
  for (size_t i = 0; i < p.spacing.size(); ++i) {
    const SpacingProfile& sp = p.spacing[i];
    ASSERT_GT(sp.hits, 3);
    EXPECT_NEAR(sp.max, W, 0.01 * W) << i;                                     // the widest spacing is W
    EXPECT_NEAR(sp.sMax, p.stationOnCurve[i], 2 * cap.meanEdgeLength()) << i;  // found at the source
    EXPECT_LT(sp.min, sp.max);
  }
  EXPECT_GT(p.coverage, 0.5);
}

TEST(ParallelTransportMethod, SaddleNarrowestAtTheSource) {
  const double W = 0.5;
  const SurfaceMesh m = makeSaddle(3.0, 2.0, 120);
  ParallelTransportOptions o;
  o.width = W;
  const Pattern p = parallelTransportPattern(m, m.closestPoint({0, 0, 0}), {1, 0, 0}, o);
  ASSERT_GE(p.curves.size(), 5u);
  for (size_t i = 0; i < p.spacing.size(); ++i) {
    const SpacingProfile& sp = p.spacing[i];
    ASSERT_GT(sp.hits, 3);
    EXPECT_NEAR(sp.min, W, 0.01 * W) << i;
    EXPECT_NEAR(sp.sMin, p.stationOnCurve[i], 2 * m.meanEdgeLength()) << i;
    EXPECT_GT(sp.max, sp.min);
  }
}

TEST(ParallelTransportMethod, BadInput) {
  const SurfaceMesh m = makeGrid(4, 4, 1, 1);
  ParallelTransportOptions o;
  o.width = 0;
  EXPECT_THROW(parallelTransportPattern(m, SurfacePoint{0, {0.2, 0.3, 0.5}}, {1, 0, 0}, o), InvalidInput);
  o.width = 1e-6;
  EXPECT_THROW(parallelTransportPattern(m, SurfacePoint{0, {0.2, 0.3, 0.5}}, {1, 0, 0}, o), InvalidInput);
}

#include "geopat/mesh/mesh_io.h"
#include "geopat/pattern/evolution.h"
#include "geopat/pattern/fit_geodesic.h"
#include "geopat/pattern/piecewise_evolution.h"

TEST(EvolutionMethod, CylinderKeepsTheWidth) {
  const SurfaceMesh m = makeCylinder(2.0, 8.0, 96, 60);
  EvolutionOptions o;
  o.width = 0.5;
  o.maxCurves = 6;
  const SurfacePoint s = m.closestPoint({2, 0, 4});
  const EvolutionPattern ev = evolutionPattern(m, s, {0, 0.5, 0.866}, o);  // a helix at 60° to the rim
  ASSERT_GE(ev.pattern.curves.size(), 5u) << describeSides(ev.stop);
  for (const auto& sp : ev.pattern.spacing) {
    ASSERT_GT(sp.hits, 5);
    EXPECT_NEAR(sp.mean, 0.5, 0.005 * 0.5);
    EXPECT_NEAR(sp.min, 0.5, 0.005 * 0.5);
    EXPECT_NEAR(sp.max, 0.5, 0.005 * 0.5);
  }
}

TEST(EvolutionMethod, ConesKeepTheWidth) {
  for (double r1 : {0.8, 1.5, 2.5}) {  // apex half-angles of about 29°, 21° and 7° for h = 4
    const SurfaceMesh m = makeCone(3.0, r1, 4.0, 96, 50);
    EvolutionOptions o;
    o.width = 0.4;
    o.maxCurves = 4;
    o.maxLength = 2.5;  // within one turn around the axis
    const SurfacePoint s = m.closestPoint({0.5 * (3.0 + r1), 0, 2});
    const EvolutionPattern ev = evolutionPattern(m, s, {0, 0.8, 0.6}, o);
    ASSERT_GE(ev.pattern.curves.size(), 3u) << describeSides(ev.stop);
    for (const auto& sp : ev.pattern.spacing) {
      ASSERT_GT(sp.hits, 5);
      EXPECT_NEAR(sp.min, 0.4, 0.005 * 0.4) << r1 << " residuals " << ev.residuals[0];
      EXPECT_NEAR(sp.max, 0.4, 0.005 * 0.4) << r1;
    }
  }
}

TEST(EvolutionMethod, CuttyCoversTheRoofAndSaysWhyItStopped) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  EvolutionOptions o;
  o.width = 2.0;
  const SurfacePoint s = m.closestPoint(m.vertices().colwise().mean().transpose());
  const EvolutionPattern ev = evolutionPattern(m, s, {1, 0.2, 0}, o);
  EXPECT_GE(ev.pattern.curves.size(), 10u);
  EXPECT_NE(ev.stop[0], PatternStop::NotRun);
  EXPECT_EQ(describeSides(ev.stop).rfind("left: ", 0), 0u);
  for (const auto& sp : ev.pattern.spacing) {
    if (sp.hits < 5) continue;
    EXPECT_NEAR(sp.mean, 2.0, 0.1 * 2.0);
  }
  EXPECT_GT(ev.pattern.coverage, 0.6);
}

TEST(PiecewiseEvolutionMethod, CuttyPiecesKeepTheTolerance) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  const SurfacePoint s = m.closestPoint(m.vertices().colwise().mean().transpose());
  PiecewiseEvolutionOptions o;
  o.evolution.width = 1.0;
  o.tolerance = 0.05;
  const PiecewisePattern pw = piecewiseEvolutionPattern(m, s, {1, 0.2, 0}, o);
  // where one geodesic per row stopped after 20 rows, pieces cover the roof
  EXPECT_GE(pw.rows.size(), 30u);
  EXPECT_EQ(pw.stop[0], PatternStop::Covered);
  EXPECT_EQ(pw.stop[1], PatternStop::Covered);
  EXPECT_EQ(describeSides(pw.stop), "left: covered; right: covered");
  EXPECT_GT(pw.coverage, 0.8);
  EXPECT_GT(pw.pieces, static_cast<int>(pw.rows.size()));
  for (const auto& row : pw.deviation)
    for (double d : row) EXPECT_LE(d, o.tolerance + 1e-9);
  // measured independently, along perpendiculars from each row to the next
  int n = 0, within = 0;
  for (const auto& sp : pw.spacing)
    for (double w : sp.width)
      if (!std::isnan(w)) ++n, within += std::abs(w - 1.0) <= 1.2 * o.tolerance;
  std::printf("cutty W = 1: %zu rows of %d pieces, %.1f %% of %d stations within 1.2 eps, coverage %.3f\n",
              pw.rows.size(), pw.pieces, 100.0 * within / n, n, pw.coverage);
  EXPECT_GT(within, 0.9 * n);  // the rest lie at breakpoints and row ends
}

TEST(PiecewiseEvolutionMethod, AlignmentLinesUpBreakpoints) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  const SurfacePoint s = m.closestPoint(m.vertices().colwise().mean().transpose());
  auto misalignment = [&](double alignment) {
    PiecewiseEvolutionOptions o;
    o.evolution.width = 1.0;
    o.alignment = alignment;
    const PiecewisePattern pw = piecewiseEvolutionPattern(m, s, {1, 0.2, 0}, o);
    double sum = 0;
    int n = 0;
    for (size_t r = 1; r < pw.breakpoints.size(); ++r)
      for (double b : pw.breakpoints[r]) {
        double best = 1e9;
        for (double q : pw.breakpoints[r - 1]) best = std::min(best, std::abs(b - q));
        for (size_t r2 = r + 1; r2 < std::min(r + 2, pw.breakpoints.size()); ++r2)
          for (double q : pw.breakpoints[r2]) best = std::min(best, std::abs(b - q));
        if (best < 1e9) sum += std::min(best, 5.0), ++n;
      }
    return n ? sum / n : 0.0;
  };
  EXPECT_LT(misalignment(2.0), misalignment(0.0));
}

TEST(PiecewiseEvolutionMethod, DevelopableRowsNeedNoSplit) {
  const SurfaceMesh m = makeCylinder(2.0, 8.0, 96, 60);
  PiecewiseEvolutionOptions o;
  o.evolution.width = 0.5;
  o.evolution.maxCurves = 4;
  const PiecewisePattern pw = piecewiseEvolutionPattern(m, m.closestPoint({2, 0, 4}), {0, 0.5, 0.866}, o);
  ASSERT_GE(pw.rows.size(), 5u);
  for (const auto& row : pw.rows) EXPECT_EQ(row.size(), 1u);
}

TEST(GeodesicFit, SnapsACurveToTheNearestGeodesic) {
  // points of a great circle on a sphere, perturbed off it: the fit recovers the circle
  const double R = 10;
  const SurfaceMesh m = makeIcosphere(R, 5);
  const Eigen::Vector3d a = Eigen::Vector3d(1, 0.2, 0.1).normalized(),
                        b = a.cross(Eigen::Vector3d(0, 0, 1)).normalized();
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 40; ++i) {
    const double t = -0.6 + 1.2 * i / 40;
    const Eigen::Vector3d p = R * (std::cos(t) * a + std::sin(t) * b);
    const Eigen::Vector3d off = (p + 0.1 * std::sin(7 * t) * a.cross(b)).normalized() * R;  // wiggle
    pts.push_back(m.position(m.closestPoint(off)));
  }
  const GeodesicFit fit = fitGeodesic(m, pts, 0.8 * R);
  ASSERT_GE(fit.curve.points.size(), 3u);
  // the fitted geodesic lies near the great circle's plane (within the mesh's own deviation)
  const Eigen::Vector3d planeN = a.cross(b);
  for (const auto& p : fit.curve.points) EXPECT_LT(std::abs(m.position(p).dot(planeN)), 0.03 * R);
  EXPECT_LT(fit.rms, 0.1);
  EXPECT_THROW(fitGeodesic(m, {pts[0]}), InvalidInput);
}
