#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "geopat/mesh/primitives.h"
#include "geopat/pattern/vector_field.h"

using namespace geopat;

namespace {

// A surface of revolution around z over the angles [0, sweep]: a cylinder of radius 3 for
// 0 <= z <= 4 meeting, at a crease, a cone that narrows to radius 1.5 at z = 8.
SurfaceMesh cylinderMeetingCone(int n, int m) {
  const double sweep = 150 * M_PI / 180;
  Eigen::MatrixX3d V((n + 1) * (2 * m + 1), 3);
  auto radius = [](double z) { return z <= 4 ? 3.0 : 3.0 - 1.5 * (z - 4) / 4; };
  for (int j = 0; j <= 2 * m; ++j)
    for (int i = 0; i <= n; ++i) {
      const double a = sweep * i / n, z = 8.0 * j / (2 * m), r = radius(z);
      V.row(j * (n + 1) + i) << r * std::cos(a), r * std::sin(a), z;
    }
  Eigen::MatrixX3i F(2 * n * 2 * m, 3);
  int k = 0;
  for (int j = 0; j < 2 * m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      F.row(k++) << a, b, d;
      F.row(k++) << a, d, c;
    }
  return SurfaceMesh(V, F);
}

double faceZ(const SurfaceMesh& m, int f) {
  return (m.vertices()(m.faces()(f, 0), 2) + m.vertices()(m.faces()(f, 1), 2) + m.vertices()(m.faces()(f, 2), 2)) / 3;
}

}  // namespace

TEST(GeodesicVectorField, ParallelFieldOnACylinderHasNoResidual) {
  const SurfaceMesh m = makeCylinder(2.0, 4.0, 32, 16);
  // start: the circles' direction disturbed per face (a helix field would not integrate on the
  // closed tube: its phi would have to grow all the way around)
  Eigen::MatrixX3d init(m.numFaces(), 3);
  for (int f = 0; f < m.numFaces(); ++f) {
    const Eigen::Vector3d n = m.faceNormals().row(f);
    const Eigen::Vector3d around = Eigen::Vector3d::UnitZ().cross(n).normalized();
    const double a = 0.2 * std::sin(7.0 * f);
    init.row(f) = std::cos(a) * around + std::sin(a) * Eigen::Vector3d::UnitZ();
  }
  const GeodesicVectorField v = geodesicVectorField(m, init);
  std::printf("cylinder: field residual Q %.3e -> %.3e in %d iterations, max |spread| %.2e\n", v.initialResidual,
              v.finalResidual, v.iterations, v.spread.cwiseAbs().maxCoeff());
  EXPECT_LT(v.finalResidual, 1e-6 * v.initialResidual);
  EXPECT_TRUE(fieldSingularities(m, v).empty());
  // integrated: levels follow the field at spacing W, |grad phi| = 1/W
  const Eigen::VectorXd phi = integrateField(m, v.vectors, 0.5);
  const auto& F = m.faces();
  double worst = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const Eigen::Vector3d n = m.faceNormals().row(f);
    const Eigen::Vector3d P[3] = {m.vertices().row(F(f, 0)), m.vertices().row(F(f, 1)), m.vertices().row(F(f, 2))};
    const double A2 = (P[1] - P[0]).cross(P[2] - P[0]).norm();
    const Eigen::Vector3d g = (phi[F(f, 0)] * n.cross(P[2] - P[1]) + phi[F(f, 1)] * n.cross(P[0] - P[2]) +
                               phi[F(f, 2)] * n.cross(P[1] - P[0])) /
                              A2;
    const Eigen::Vector3d target = n.cross(Eigen::Vector3d(v.vectors.row(f))) / 0.5;
    worst = std::max(worst, (g - target).norm() / target.norm());
  }
  std::printf("integrated field: largest |grad phi - J v / W| / (1/W) = %.2e\n", worst);
  EXPECT_LT(worst, 0.02);
}

TEST(GeodesicVectorField, SphereFieldFromOneDirectionHasItsTwoPoles) {
  const SurfaceMesh m = makeIcosphere(5.0, 3);
  const GeodesicVectorField v = geodesicVectorField(m, projectedDirections(m, Eigen::Vector3d::UnitZ()));
  const std::vector<int> s = fieldSingularities(m, v);
  std::printf("sphere: %zu singular vertices\n", s.size());
  ASSERT_GE(s.size(), 2u);
  for (int x : s) EXPECT_GT(std::abs(m.vertices()(x, 2)), 4.0);  // at the poles
}

TEST(Segmentation, SeparatesACylinderFromTheConeAtTheirCrease) {
  const SurfaceMesh m = cylinderMeetingCone(30, 20);
  VectorFieldOptions vo;
  vo.smoothness = 5e-4;
  const GeodesicVectorField v = geodesicVectorField(m, projectedDirections(m, Eigen::Vector3d::UnitZ()), vo);
  SegmentationOptions o;
  o.width = 1.0;
  const Segmentation seg = segmentSurface(m, v, o);
  std::printf(
      "cylinder + cone: Q %.3e -> %.3e, spread on the cylinder %.4f, on the cone %.4f; %d patches, %d cut edges\n",
      v.initialResidual, v.finalResidual, v.spread[0], v.spread[m.numFaces() - 1], seg.count, seg.cutEdges);
  ASSERT_EQ(seg.count, 2);
  // Every face is on its side of the crease except, at most, the corner faces at the crease's two
  // ends: with one edge on the boundary and one on the crease, their spread is an average of the
  // two sides (each edge's residual constrains the sum of its two faces' spreads).
  int wrong = 0;
  const int cylinderPatch = seg.patch[m.numFaces() / 4];
  for (int f = 0; f < m.numFaces(); ++f) {
    if ((seg.patch[f] == cylinderPatch) == (faceZ(m, f) < 4)) continue;
    ++wrong;
    bool onBoundary = false;
    for (int k = 0; k < 3; ++k) onBoundary |= m.neighbor(f, k) < 0;
    EXPECT_TRUE(onBoundary) << f;
    EXPECT_LT(std::abs(faceZ(m, f) - 4), 0.2) << f;
  }
  std::printf("faces on the wrong side of the crease: %d of %d\n", wrong, m.numFaces());
  EXPECT_LE(wrong, 2);
  // the exact field: the cylinder's generators (spread 0) and the cone's, which spread as
  // 1 / rho, rho the distance to the apex (z = 12) along the cone
  double worstCone = 0, worstCylinder = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const double z = faceZ(m, f);
    // (the spread is least determined within a few faces of the straight boundaries: up to 10 %
    // off on the cone, with or without the smoothness and damping terms)
    const auto& F = m.faces();
    const Eigen::Vector3d c = (m.vertices().row(F(f, 0)) + m.vertices().row(F(f, 1)) + m.vertices().row(F(f, 2))) / 3;
    const double around = std::atan2(c.y(), c.x()) * 180 / M_PI;
    if (around < 20 || around > 130) continue;
    if (z > 0.5 && z < 3.5) worstCylinder = std::max(worstCylinder, std::abs(v.spread[f]));
    if (z < 4.5 || z > 7.5) continue;
    const double rho = std::hypot(12 - z, 3.0 - 1.5 * (z - 4) / 4);
    worstCone = std::max(worstCone, std::abs(std::abs(v.spread[f]) * rho - 1));
  }
  std::printf("spread: largest |s| on the cylinder %.2e, largest relative error on the cone %.4f\n", worstCylinder,
              worstCone);
  EXPECT_LT(worstCylinder, 0.01);
  EXPECT_LT(worstCone, 0.03);
  // each patch gets its own level-set pattern; on each developable part it is exact
  LevelSetOptions lo;
  lo.width = 0.5;
  const std::vector<PatchPattern> pats = patchPatterns(m, v, seg, lo);
  ASSERT_EQ(pats.size(), 2u);
  for (const PatchPattern& p : pats) {
    std::printf("patch of %zu faces: F %.3e -> %.3e, %zu levels\n", p.faces.size(), p.pattern.initial.total,
                p.pattern.final.total, p.pattern.levels[0].size());
    EXPECT_LT(p.pattern.final.total, 1e-3 * p.pattern.initial.total + 1e-9);
    EXPECT_GE(p.pattern.levels[0].size(), 5u);
  }
}

// The monkey saddle (K < 0 but at its centre): one family of geodesics covers it, so its field is
// one patch. Before the field's weights were made independent of the resolution (2026-12-18) its
// anchor bent the field towards the start, with spreads of up to 174 at single faces, and the
// segmentation cut 3,600 vertices into 68 patches.
TEST(Segmentation, OneFamilyCoversTheMonkeySaddle) {
  for (int k : {40, 60}) {
    const SurfaceMesh m = makeMonkeySaddle(1.0, k - 1);
    const GeodesicVectorField v = geodesicVectorField(m, projectedDirections(m, Eigen::Vector3d(1, 0.3, 0)));
    SegmentationOptions so;
    so.width = 2.0 / 15;
    const Segmentation seg = segmentSurface(m, v, so);
    std::printf("monkey saddle, %d vertices: Q %.3e -> %.3e in %d iterations, spread in [%.3f, %.3f], %d patches\n",
                m.numVertices(), v.initialResidual, v.finalResidual, v.iterations, v.spread.minCoeff(),
                v.spread.maxCoeff(), seg.count);
    EXPECT_LT(v.finalResidual, 1e-6 * v.initialResidual);
    EXPECT_LT(v.spread.cwiseAbs().maxCoeff(), 3.0);
    EXPECT_EQ(seg.count, 1);
    EXPECT_LE(v.iterations, 40);
  }
}

// The field does not depend on the mesh's resolution: on the saddle, the coarse field's direction
// at each face centroid and the fine one's there agree, and agree better at a finer pair. Measured:
// 1.68 deg on average (1,600 against 6,400 vertices), 1.42 (3,600 against 14,400), 0.86 (6,400
// against 25,600). With the weights before 2026-12-18: 2.86 and 9.23 deg, the largest 69.5 deg.
double meanAngleBetweenResolutions(int coarseN, int fineN, double* largest) {
  const SurfaceMesh coarse = makeMonkeySaddle(1.0, coarseN - 1), fine = makeMonkeySaddle(1.0, fineN - 1);
  const Eigen::Vector3d dir(1, 0.3, 0);
  const GeodesicVectorField a = geodesicVectorField(coarse, projectedDirections(coarse, dir));
  const GeodesicVectorField b = geodesicVectorField(fine, projectedDirections(fine, dir));
  double sum = 0;
  *largest = 0;
  const auto& F = coarse.faces();
  for (int f = 0; f < coarse.numFaces(); ++f) {
    const Eigen::Vector3d c =
        (coarse.vertices().row(F(f, 0)) + coarse.vertices().row(F(f, 1)) + coarse.vertices().row(F(f, 2))) / 3;
    const SurfacePoint p = fine.closestPoint(c);
    const double angle =
        std::acos(std::min(1.0, std::abs(Eigen::Vector3d(a.vectors.row(f)).dot(b.vectors.row(p.face)))));
    *largest = std::max(*largest, angle);
    sum += angle;
  }
  return sum / coarse.numFaces() * 180 / M_PI;
}

TEST(GeodesicVectorField, IsTheSameFieldAtEveryResolution) {
  double worst1 = 0, worst2 = 0;
  const double m1 = meanAngleBetweenResolutions(40, 80, &worst1), m2 = meanAngleBetweenResolutions(60, 120, &worst2);
  std::printf("the field at 1,600 / 6,400 vertices: mean angle %.3f deg (largest %.2f); at 3,600 / 14,400: %.3f (%.2f)\n",
              m1, worst1 * 180 / M_PI, m2, worst2 * 180 / M_PI);
  EXPECT_LT(m1, 2.0);
  EXPECT_LT(m2, m1);
  EXPECT_LT(worst2 * 180 / M_PI, 8.0);
}

// A patch narrower than W gets no pattern (stop NotRun, no levels) instead of the whole segmented
// level set being refused ("no two curves fit"), which is what a bench ran into on the 10k-vertex
// saddle at W = 2/15 when its field cut it into 68 patches, 60 of them narrower than W. Here the
// segmentation is made by hand: the faces within 0.03 of the centre are a patch of their own.
TEST(Segmentation, APatchNarrowerThanTheWidthGetsNoPattern) {
  const SurfaceMesh m = makeMonkeySaddle(1.0, 59);
  const GeodesicVectorField v = geodesicVectorField(m, projectedDirections(m, Eigen::Vector3d(1, 0.3, 0)));
  Segmentation seg;
  seg.count = 2;
  seg.patch.assign(m.numFaces(), 0);
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto& F = m.faces();
    const Eigen::Vector3d c = (m.vertices().row(F(f, 0)) + m.vertices().row(F(f, 1)) + m.vertices().row(F(f, 2))) / 3;
    if (c.head<2>().norm() < 0.03) seg.patch[f] = 1;
  }
  LevelSetOptions lo;
  lo.width = 0.3;
  std::vector<PatchPattern> pats;
  ASSERT_NO_THROW(pats = patchPatterns(m, v, seg, lo));
  ASSERT_EQ(pats.size(), 2u);
  EXPECT_LT(pats[1].mesh.boundingBoxDiagonal(), lo.width);
  EXPECT_EQ(pats[1].pattern.stop, PatternStop::NotRun);
  EXPECT_TRUE(pats[1].pattern.levels.empty() && levelsInWholeMesh(pats[1]).empty());
  EXPECT_FALSE(pats[0].pattern.levels.empty());
  std::printf("monkey saddle with a hand-cut patch of %zu faces: the rest has %zu levels\n", pats[1].faces.size(),
              pats[0].pattern.levels[0].size());
}

// The coarse start: the field solved on a coarser mesh of the same surface (given, or the mesh
// decimated) and interpolated is a start close to the fine minimum, which the fine solve reaches
// in fewer iterations; the minimum is the same (the weights do not depend on the resolution and
// the anchor holds to the user's directions, not to the start).
TEST(GeodesicVectorField, ACoarseStartReachesTheSameMinimumInFewerIterations) {
  const SurfaceMesh m = makeMonkeySaddle(1.0, 99);  // 10,000 vertices, 19,602 faces
  const SurfaceMesh given = makeMonkeySaddle(1.0, 49);  // 2,500 vertices
  const Eigen::MatrixX3d start = projectedDirections(m, Eigen::Vector3d(1, 0.3, 0));
  VectorFieldOptions o;
  o.coarseStartAbove = 0;
  const GeodesicVectorField direct = geodesicVectorField(m, start, o);
  o.coarseStartAbove = 5'000;
  const GeodesicVectorField fromGiven = geodesicVectorField(m, start, o, &given);
  const GeodesicVectorField decimatedStart = geodesicVectorField(m, start, o);
  std::printf("iterations: direct %d; from the given coarse mesh %d (+%d coarse); from the decimated %d (+%d)\n",
              direct.iterations, fromGiven.iterations, fromGiven.coarseIterations, decimatedStart.iterations,
              decimatedStart.coarseIterations);
  EXPECT_EQ(direct.coarseIterations, 0);
  // (the decimated mesh has 625 vertices here, too coarse to save iterations: the default
  // threshold, 40,000 faces, keeps it above 1,250; at 100k vertices it saves half the time,
  // `make bench`, "vector field" table)
  EXPECT_LT(fromGiven.iterations, direct.iterations);
  for (const GeodesicVectorField* f : {&fromGiven, &decimatedStart}) {
    EXPECT_GT(f->coarseIterations, 0);
    EXPECT_NEAR(f->objective / direct.objective, 1.0, 1e-3);
    double worst = 0;  // the fields themselves agree
    for (int i = 0; i < m.numFaces(); ++i)
      worst = std::max(worst, std::acos(std::min(1.0, f->vectors.row(i).dot(direct.vectors.row(i)))));
    EXPECT_LT(worst, 0.05) << "radians";
  }
}
