#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <BRepPrimAPI_MakeCone.hxx>

#include "geopat/core/error.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/occ/occ_mesh.h"
#include "geopat/mesh/primitives.h"
#include "geopat/panel/panels.h"
#include "geopat/pattern/border_rows.h"
#include "geopat/pattern/parallel_transport.h"
#include "helpers_occ.h"

using namespace geopat;

namespace {

MeshCurve geodesicThrough(const SurfaceMesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double len) {
  return traceBothWays(m, m.closestPoint(p), d, len);
}

void expectDevelopableAndIsometric(const Panel& p, const FlatPanel& f, const char* what) {
  const double K = stripGaussianCurvature(p);
  std::printf(
      "%s: %zu rulings, |K| max %.2e, twist %.2e, flat: length %.4f, centreline off its chord %.2e of it, "
      "edge lengths within %.2e, width %.6f..%.6f, %zu capped, centreline %.2e from the curve\n",
      what, p.centre.size(), K, p.maxTwist, f.length, f.centrelineDeviation, f.lengthError, f.minWidth, f.maxWidth,
      p.capped.size(), p.centreOffset);
  EXPECT_LT(K, 1e-9) << what;
  EXPECT_LT(f.lengthError, 1e-4) << what;
  EXPECT_TRUE(p.regression.empty()) << what;
}

// A binormal panel of width d along a curve, checked for developability, isometry and (a
// geodesic's panel) a straight development.
std::pair<Panel, FlatPanel> checkedPanel(const SurfaceMesh& m, const MeshCurve& g, double d, const char* what) {
  PanelOptions o;
  o.width = d;
  std::vector<Eigen::Vector3d> splits;
  std::vector<Panel> pieces = binormalPanels(m, g, o, &splits);
  EXPECT_EQ(pieces.size(), 1u) << what;
  EXPECT_TRUE(splits.empty()) << what;
  Panel p = std::move(pieces.front());
  FlatPanel f = unroll(p);
  expectDevelopableAndIsometric(p, f, what);
  EXPECT_LT(f.centrelineDeviation, 1e-6) << what;
  EXPECT_NEAR(f.minWidth, d, 1e-9 * d) << what;
  EXPECT_NEAR(f.maxWidth, d, 1e-9 * d) << what;
  return {std::move(p), std::move(f)};
}

}  // namespace

TEST(BinormalPanel, HelixOnACylinderIsTheCylinderAndUnrollsToARectangle) {
  const double R = 2.0, d = 0.6;
  const SurfaceMesh m = makeCylinder(R, 8.0, 96, 48);
  const double a = 0.6;  // helix angle to the circles
  const MeshCurve g = geodesicThrough(m, Eigen::Vector3d(R, 0, 4), Eigen::Vector3d(0, std::cos(a), std::sin(a)), 6.0);
  const auto [p, f] = checkedPanel(m, g, d, "cylinder helix");
  // rulings along the axis
  double worst = 0;
  for (size_t i = 0; i < p.centre.size(); ++i)
    worst = std::max(worst, 1 - std::abs((p.left[i] - p.right[i]).normalized().z()));
  EXPECT_LT(worst, 1e-3);
  EXPECT_TRUE(p.capped.empty());
  // on the cylinder itself, to the chord error of the mesh
  const SurfaceDeviation dev = distanceToSurface(m, p);
  EXPECT_LT(dev.max, 1.1 * R * (1 - std::cos(M_PI / 96)) + 1e-3);
}

TEST(BinormalPanel, GreatCircleOnASphereGivesTheTangentCylinderBand) {
  const double R = 10.0, d = 2.0;
  const SurfaceMesh m = makeIcosphere(R, 5);
  const MeshCurve g = geodesicThrough(m, Eigen::Vector3d(R, 0, 0), Eigen::Vector3d(0, 1, 0), 0.8 * M_PI * R);
  const auto [p, f] = checkedPanel(m, g, d, "sphere great circle");
  // rulings across the circle (tau_g = 0): the band's edges stand off the sphere by sqrt(R^2 + d^2/4) - R
  const SurfaceDeviation dev = distanceToSurface(m, p);
  const double standOff = std::sqrt(R * R + d * d / 4) - R;
  std::printf("sphere band: largest distance to the sphere %.5f (closed form %.5f)\n", dev.max, standOff);
  EXPECT_NEAR(dev.max, standOff, 0.1 * standOff);
}

TEST(BinormalPanel, GeodesicOnAConeGivesTheConeRulings) {
  TessellationOptions to;
  to.maxEdgeLength = 0.1;
  to.faceIndex = 0;  // the lateral face of an exact cone, apex at z = 6
  const SurfaceMesh m = meshFromBrep(geopat::test::toBrep(BRepPrimAPI_MakeCone(3.0, 1.0, 4.0).Shape()), to);
  const MeshCurve g = geodesicThrough(m, Eigen::Vector3d(2.0, 0, 2.0), Eigen::Vector3d(0, 1, 0.3).normalized(), 3.0);
  const auto [p, f] = checkedPanel(m, g, 0.5, "cone geodesic");
  // the cone is its own rectifying developable: the panel lies on it (to the mesh's chord error),
  // its rulings near the generators (the planes' intersections carry an O(h) angle error)
  const Eigen::Vector3d apex(0, 0, 6);
  double worst = 0;
  for (size_t i = 0; i < p.centre.size(); ++i) {
    const Eigen::Vector3d r = (p.left[i] - p.right[i]).normalized();
    worst = std::max(worst, std::asin(std::min(1.0, (apex - p.centre[i]).normalized().cross(r).norm())));
  }
  const SurfaceDeviation dev = distanceToSurface(m, p);
  std::printf("cone: rulings within %.2f deg of the generators; panel off the cone by %.2e at most (mean %.2e)\n",
              worst * 180 / M_PI, dev.max, dev.mean);
  EXPECT_LT(dev.max, 2e-3);
  EXPECT_LT(worst, 5 * M_PI / 180);
}

TEST(BinormalPanel, SaddleAndCuttyPanelsAreDevelopableAndUnrollStraight) {
  {
    const SurfaceMesh m = makeSaddle(3.0, 4.0, 60);
    const MeshCurve g = geodesicThrough(m, Eigen::Vector3d(0.2, 0.1, 0), Eigen::Vector3d(1, 0.4, 0), 8.0);
    checkedPanel(m, g, 0.5, "saddle geodesic");
  }
  {
    const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
    const Eigen::Vector3d c = m.vertices().colwise().mean();
    const MeshCurve g = geodesicThrough(m, c, Eigen::Vector3d(1, 0.2, 0), 100.0);
    const Panel p = checkedPanel(m, g, 1.0, "cutty.off geodesic").first;
    const SurfaceDeviation dev = distanceToSurface(m, p);
    std::printf("cutty.off panel, d = 1: distance to the surface max %.4f, mean %.4f\n", dev.max, dev.mean);
    EXPECT_LT(dev.max, 0.1);
  }
}

TEST(TangentDevelopablePanels, GapsOnCuttyAgreeWithADirectMeasurement) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  const double W = 2.0;
  ParallelTransportOptions po;
  po.width = W / 2;
  const Eigen::Vector3d c = m.vertices().colwise().mean();
  const Pattern pat = parallelTransportPattern(m, m.closestPoint(c), Eigen::Vector3d(0.2, 1, 0), po);
  ASSERT_GE(pat.curves.size(), 9u);
  PanelOptions o;
  o.width = W;
  const std::vector<Panel> panels = tangentDevelopablePanels(m, pat.curves, o);
  ASSERT_GE(panels.size(), 4u);
  double worstK = 0, worstLen = 0;
  for (const Panel& p : panels) {
    worstK = std::max(worstK, stripGaussianCurvature(p));
    worstLen = std::max(worstLen, unroll(p).lengthError);
  }
  std::printf(
      "cutty.off, tangent-developable panels from %zu curves at W/2 = %.1f: %zu panels, |K| max %.2e, "
      "edge lengths within %.2e\n",
      pat.curves.size(), W / 2, panels.size(), worstK, worstLen);
  EXPECT_LT(worstK, 1e-9);
  EXPECT_LT(worstLen, 1e-4);
  // the gap between neighbours, against a dense direct measurement
  for (size_t k = 0; k + 1 < panels.size(); ++k) {
    const PanelGap g = measureGap(panels[k], panels[k + 1]);
    const Panel &a = panels[k], &b = panels[k + 1];
    auto facing = [](const Panel& x, const Panel& y, bool first) {
      double l = 0, r = 0;
      for (const auto& q : x.left) l += (q - y.centre[y.centre.size() / 2]).norm();
      for (const auto& q : x.right) r += (q - y.centre[y.centre.size() / 2]).norm();
      (void)first;
      return l < r ? x.left : x.right;
    };
    const auto A = facing(a, b, true), B = facing(b, a, false);
    double direct = 0;
    for (size_t i = 0; i < A.size(); ++i) {
      // the nearest of 200 points per segment of b's boundary; stations whose nearest is b's
      // first or last point are beyond b's ends (no neighbour there)
      double best = 1e300;
      bool atEnd = false;
      for (size_t j = 0; j + 1 < B.size(); ++j)
        for (int t = 0; t <= 200; ++t) {
          const double dist = (A[i] - (B[j] + (t / 200.0) * (B[j + 1] - B[j]))).norm();
          if (dist < best) best = dist, atEnd = (j == 0 && t == 0) || (j + 2 == B.size() && t == 200);
        }
      if (!atEnd) direct = std::max(direct, best);
    }
    std::printf(
        "  panels %zu-%zu: largest gap %.4f, largest overlap %.4f, gap area %.3f, overlap area %.3f; direct largest "
        "distance %.4f\n",
        k, k + 1, g.maxGap, g.maxOverlap, g.gapArea, g.overlapArea, direct);
    EXPECT_NEAR(std::max(g.maxGap, g.maxOverlap), direct, 1e-3 * W + 1e-6);
  }
}

// The one panel a geodesic through `at` along `dir` carries on m, d wide, cut at the border.
Panel trimmedPanel(const SurfaceMesh& m, const Eigen::Vector3d& at, const Eigen::Vector3d& dir, double d,
                   double length) {
  PanelOptions o;
  o.width = d;
  o.trimToBoundary = true;
  const std::vector<Panel> pieces = binormalPanels(m, geodesicThrough(m, at, dir, length), o);
  EXPECT_EQ(pieces.size(), 1u);
  return pieces.empty() ? Panel() : pieces[0];
}

// The area of a flat panel's outline (left, then right reversed).
double outlineArea(const FlatPanel& f) {
  std::vector<Eigen::Vector2d> ring(f.left.begin(), f.left.end());
  ring.insert(ring.end(), f.right.rbegin(), f.right.rend());
  double area = 0;
  for (size_t k = 0; k < ring.size(); ++k) {
    const auto& u = ring[k];
    const auto& v = ring[(k + 1) % ring.size()];
    area += 0.5 * (u.x() * v.y() - u.y() * v.x());
  }
  return std::abs(area);
}

TEST(BinormalPanel, TrimmedAtTheBorderOfASquare) {
  const SurfaceMesh m = makeGrid(40, 40, 10.0, 10.0);
  const double a = 30 * M_PI / 180, d = 1.0;
  const Panel p = trimmedPanel(m, {5, 5, 0}, {std::cos(a), std::sin(a), 0}, d, 20.0);
  ASSERT_FALSE(p.centre.empty());
  double outside = 0, onBorder = 0;
  for (const auto* side : {&p.left, &p.right})
    for (const Eigen::Vector3d& q : *side) {
      outside = std::max({outside, -q.x(), q.x() - 10, -q.y(), q.y() - 10});
      onBorder = std::max(onBorder, -std::min(q.x(), 10 - q.x()));
    }
  const FlatPanel f = unroll(p);
  const double area = outlineArea(f);
  const double exact = d * 10 / std::cos(a);  // the strip between the square's sides x = 0 and x = 10
  // the end cuts run along the sides (every cut point on one), at 60 degrees to the plank: set
  // back by d tan(a) along it between their corners on the two edges
  double offBorder = 0;
  for (size_t i = 0; i < p.left.size(); ++i)
    for (const auto& [end, full] : {std::pair{p.left[i], p.fullLeft[i]}, std::pair{p.right[i], p.fullRight[i]}})
      if ((end - full).norm() > 1e-9)
        offBorder = std::max(offBorder, std::min(std::abs(end.x()), std::abs(end.x() - 10)));
  const auto& c = f.endCorners;
  const double startSetBack = std::abs(f.left[c[0]].x() - f.right[c[1]].x());
  const double endSetBack = std::abs(f.left[c[2]].x() - f.right[c[3]].x());
  std::printf(
      "square: panel trimmed at the border, ends off the square by %.2e at most, cut points off its sides by %.2e; "
      "flat area %.9f against %.9f (the strip's part inside); end cuts set back %.9f and %.9f against d tan 30 = "
      "%.9f\n",
      outside, offBorder, area, exact, startSetBack, endSetBack, d * std::tan(a));
  EXPECT_LT(outside, 1e-6);
  EXPECT_LT(offBorder, 1e-6);
  EXPECT_NEAR(area, exact, 1e-6 * exact);
  EXPECT_NEAR(startSetBack, d * std::tan(a), 1e-6);
  EXPECT_NEAR(endSetBack, d * std::tan(a), 1e-6);
  EXPECT_LT(stripGaussianCurvature(p), 1e-9);
  EXPECT_LT(f.lengthError, 1e-9);
}

TEST(BinormalPanel, TrimmedAtACornerKeepsTheCorner) {
  // a strip d wide along the diagonal of a 10 x 10 square, 0.3 above it: both its ends cover a
  // corner of the square, off its lines t = j / 8, which the cut must follow round (between the
  // crossings of those lines a cut is a chord, which cut the corner off); its part inside is the
  // square less two triangles, the band 0.3 - c <= y - x <= 0.3 + c
  const SurfaceMesh m = makeGrid(40, 40, 10.0, 10.0);
  const double d = 2.0, c = d / std::sqrt(2.0), h = 0.3;
  const Panel p = trimmedPanel(m, {5, 5 + h, 0}, Eigen::Vector3d(1, 1, 0).normalized(), d, 30.0);
  ASSERT_FALSE(p.centre.empty());
  double toCorner[2] = {1e300, 1e300};
  for (const auto* side : {&p.left, &p.right})
    for (const Eigen::Vector3d& q : *side) {
      toCorner[0] = std::min(toCorner[0], (q - Eigen::Vector3d(0, 0, 0)).norm());
      toCorner[1] = std::min(toCorner[1], (q - Eigen::Vector3d(10, 10, 0)).norm());
    }
  const double area = outlineArea(unroll(p));
  const double exact = 100 - 0.5 * (10 - h - c) * (10 - h - c) - 0.5 * (10 + h - c) * (10 + h - c);
  std::printf("square's diagonal: outline points off the corners by %.2e and %.2e; flat area %.9f against %.9f\n",
              toCorner[0], toCorner[1], area, exact);
  EXPECT_LT(std::max(toCorner[0], toCorner[1]), 1e-6);
  EXPECT_NEAR(area, exact, 1e-6 * exact);
}

TEST(BorderRows, OnAPlaneTheyLieAWidthApartUntilTheBorder) {
  // a plane 16 x 7 and two curves along y at x = 5 and 8 (W = 3): the rows beyond are the lines
  // x = 2 before the first, x = 11 and 14 after the last; x = -1 and 17 would have their centres
  // off the plane, and are not made
  const SurfaceMesh m = makeGrid(32, 14, 16.0, 7.0);
  const double W = 3.0;
  const std::vector<MeshCurve> curves = {geodesicThrough(m, {5.0, 3.5, 0}, {0, 1, 0}, 20.0),
                                         geodesicThrough(m, {8.0, 3.5, 0}, {0, 1, 0}, 20.0)};
  const BorderRows rows = borderRows(m, curves, W);
  ASSERT_EQ(rows.before.size(), 1u);
  ASSERT_EQ(rows.after.size(), 2u);
  auto check = [&](const MeshCurve& c, double x) {
    double off = 0, lo = 1e300, hi = -1e300;
    for (const SurfacePoint& p : c.points) {
      const Eigen::Vector3d q = m.position(p);
      off = std::max(off, std::abs(q.x() - x));
      lo = std::min(lo, q.y()), hi = std::max(hi, q.y());
    }
    std::printf("border row at x = %.1f: off the line by %.1e, y from %.3f to %.3f\n", x, off, lo, hi);
    EXPECT_LT(off, 1e-9);
    EXPECT_NEAR(lo, 0.0, 1e-9);
    EXPECT_NEAR(hi, 7.0, 1e-9);
  };
  check(rows.before[0], 2.0);
  check(rows.after[0], 11.0);
  check(rows.after[1], 14.0);
  EXPECT_THROW(borderRows(m, curves, -1.0), InvalidInput);
  EXPECT_THROW(borderRows(m, curves, W, 65), InvalidInput);
}
