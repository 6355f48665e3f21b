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
  vo.smoothness = 0.3;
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

// The monkey saddle cut by its field: a patch narrower than W gets no pattern (stop NotRun, no
// levels) instead of the whole segmented level set being refused ("no two curves fit"), which is
// what a bench ran into on the 10k-vertex saddle at W = 2/15 (here 3,600 vertices: 68 patches, 60 of them narrower than W).
TEST(Segmentation, APatchNarrowerThanTheWidthGetsNoPattern) {
  const SurfaceMesh m = makeMonkeySaddle(1.0, 59);
  VectorFieldOptions fo;
  SegmentationOptions so;
  so.width = 2.0 / 15;
  LevelSetOptions lo;
  lo.width = so.width;
  SegmentedLevelSet s;
  ASSERT_NO_THROW(s = segmentedLevelSet(m, Eigen::Vector3d(1, 0.3, 0), fo, so, lo));
  int narrow = 0, patterned = 0;
  for (const PatchPattern& p : s.patches) {
    if (p.mesh.boundingBoxDiagonal() < lo.width) {
      ++narrow;
      EXPECT_EQ(p.pattern.stop, PatternStop::NotRun);
      EXPECT_TRUE(p.pattern.levels.empty() && levelsInWholeMesh(p).empty());
    } else {
      ++patterned;
      EXPECT_FALSE(p.pattern.levels.empty());
    }
  }
  std::printf("monkey saddle, %d vertices, W = 2/15: %zu patches, %d narrower than W\n", m.numVertices(),
              s.patches.size(), narrow);
  EXPECT_GT(narrow, 0);
  EXPECT_GT(patterned, 0);
}
