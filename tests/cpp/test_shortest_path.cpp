#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "geopat/core/error.h"
#include "geopat/geodesic/shortest_path.h"
#include "geopat/geodesic/transport.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"

using namespace geopat;

namespace {
SurfacePoint randomPoint(const SurfaceMesh& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  double a = U(rng), b = U(rng);
  if (a + b > 1) a = 1 - a, b = 1 - b;
  return SurfacePoint{static_cast<int>(U(rng) * m.numFaces()), Eigen::Vector3d(1 - a - b, a, b)};
}
double polylineLength(const std::vector<Eigen::Vector3d>& P) {
  double s = 0;
  for (size_t i = 1; i < P.size(); ++i) s += (P[i] - P[i - 1]).norm();
  return s;
}
void expectConsistent(const SurfaceMesh& m, const ShortestPathResult& r) {
  ASSERT_EQ(r.points.size(), r.surfacePoints.size());
  EXPECT_NO_THROW(transportAlong(m, r.surfacePoints, m.layout(r.surfacePoints[0].face).ex));  // neighbours
  EXPECT_NEAR(polylineLength(r.points), r.length, 1e-9 * (1 + r.length));
  for (size_t i = 0; i < r.points.size(); ++i) {
    ASSERT_NO_THROW(m.checkSurfacePoint(r.surfacePoints[i], "path"));
    EXPECT_LT((m.position(r.surfacePoints[i]) - r.points[i]).norm(), 1e-9 * (1 + r.length));
  }
}
}  // namespace

TEST(ShortestPath, PlaneIsTheStraightSegment) {
  SurfaceMesh m = makeGrid(20, 15, 10.0, 7.5);
  std::mt19937 rng(1);
  for (int i = 0; i < 50; ++i) {
    const SurfacePoint a = randomPoint(m, rng), b = randomPoint(m, rng);
    const ShortestPathResult r = shortestPath(m, a, b);
    expectConsistent(m, r);
    EXPECT_NEAR(r.length, (m.position(a) - m.position(b)).norm(), 1e-9);
    const Eigen::Vector3d d = (m.position(b) - m.position(a)).normalized();
    for (const auto& p : r.points) EXPECT_LT((p - m.position(a)).cross(d).norm(), 1e-9);
  }
}

TEST(ShortestPath, BendsAtTheCornersOfAHole) {
  // A 10 x 10 grid with the square [4, 6] x [2, 8] removed: from (2, 5) to (8, 5) the path goes
  // around a corner pair of the hole: (2,5) -> (4,8) -> (6,8) -> (8,5) or the mirror image.
  SurfaceMesh full = makeGrid(10, 10, 10.0, 10.0);
  std::vector<Eigen::Vector3i> keep;
  for (int f = 0; f < full.numFaces(); ++f) {
    const Eigen::Vector3d c = (full.vertices().row(full.faces()(f, 0)) + full.vertices().row(full.faces()(f, 1)) +
                               full.vertices().row(full.faces()(f, 2))) /
                              3.0;
    if (c.x() > 4 && c.x() < 6 && c.y() > 2 && c.y() < 8) continue;
    keep.push_back(full.faces().row(f));
  }
  Eigen::MatrixX3i F(keep.size(), 3);
  for (size_t i = 0; i < keep.size(); ++i) F.row(i) = keep[i];
  SurfaceMesh m(full.vertices(), F);
  const ShortestPathResult r = shortestPath(m, m.closestPoint({2, 5, 0}), m.closestPoint({8, 5, 0}));
  expectConsistent(m, r);
  EXPECT_NEAR(r.length, 2 * std::hypot(2.0, 3.0) + 2.0, 1e-9);
}

TEST(ShortestPath, CylinderMatchesItsDevelopment) {
  const double rad = 2.0;
  const int n = 48;
  SurfaceMesh m = makeCylinder(rad, 6.0, n, 30);
  const double chord = 2 * rad * std::sin(M_PI / n), perimeter = n * chord;
  std::mt19937 rng(3);
  for (int i = 0; i < 40; ++i) {
    const SurfacePoint a = randomPoint(m, rng), b = randomPoint(m, rng);
    const ShortestPathResult r = shortestPath(m, a, b);
    expectConsistent(m, r);
    // develop the prism: arc position along the polygon and height
    auto develop = [&](const Eigen::Vector3d& p) {
      double th = std::atan2(p.y(), p.x());
      if (th < 0) th += 2 * M_PI;
      const double k = std::floor(th / (2 * M_PI / n));
      const Eigen::Vector3d A(rad * std::cos(2 * M_PI * k / n), rad * std::sin(2 * M_PI * k / n), p.z());
      return Eigen::Vector2d(k * chord + (p - A).norm(), p.z());
    };
    const Eigen::Vector2d pa = develop(m.position(a)), pb = develop(m.position(b));
    double exact = 1e300;
    for (int w = -1; w <= 1; ++w) exact = std::min(exact, (pb + Eigen::Vector2d(w * perimeter, 0) - pa).norm());
    EXPECT_NEAR(r.length, exact, 1e-9 * exact)
        << (pb - pa).norm() << " " << (pb + Eigen::Vector2d(perimeter, 0) - pa).norm() << " "
        << (pb - Eigen::Vector2d(perimeter, 0) - pa).norm() << " iters " << r.iterations;
  }
}

TEST(ShortestPath, SphereWithinAThousandth) {
  const double R = 10.0;
  SurfaceMesh m = makeIcosphere(R, 5);
  std::mt19937 rng(5);
  for (int i = 0; i < 30; ++i) {
    const SurfacePoint a = randomPoint(m, rng), b = randomPoint(m, rng);
    const Eigen::Vector3d pa = m.position(a), pb = m.position(b);
    const double exact = R * std::atan2(pa.cross(pb).norm(), pa.dot(pb));
    if (exact > 0.9 * M_PI * R) continue;  // nearly antipodal: many shortest paths
    const ShortestPathResult r = shortestPath(m, a, b);
    expectConsistent(m, r);
    EXPECT_NEAR(r.length, exact, 1e-3 * exact);
    EXPECT_LE(r.length, exact * (1 + 1e-12));  // the inscribed polyhedron is shorter
  }
}

TEST(ShortestPath, GoesAroundConvexVerticesNotThroughThem) {
  // A pyramid apex (total angle < 2π): no shortest path passes through it.
  const int n = 6;
  Eigen::MatrixX3d V(n + 1, 3);
  V.row(0) << 0, 0, 1.0;
  for (int i = 0; i < n; ++i) V.row(i + 1) << 2 * std::cos(2 * M_PI * i / n), 2 * std::sin(2 * M_PI * i / n), 0;
  Eigen::MatrixX3i F(n, 3);
  for (int i = 0; i < n; ++i) F.row(i) << 0, 1 + i, 1 + (i + 1) % n;
  SurfaceMesh m(V, F);
  const SurfacePoint a{0, Eigen::Vector3d(0.2, 0.4, 0.4)}, b{3, Eigen::Vector3d(0.2, 0.4, 0.4)};
  const ShortestPathResult r = shortestPath(m, a, b);
  expectConsistent(m, r);
  for (int v : r.vertices) EXPECT_NE(v, 0);
  // through the apex would be 2 * 0.8 * slant; around it is shorter
  const double slant = std::hypot(2.0, 1.0);
  EXPECT_LT(r.length, 2 * 0.8 * slant);
}

TEST(ShortestPath, CuttyPathsAreLocallyShortest) {
  SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  std::mt19937 rng(9);
  for (int i = 0; i < 40; ++i) {
    const SurfacePoint a = randomPoint(m, rng), b = randomPoint(m, rng);
    const ShortestPathResult r = shortestPath(m, a, b);
    expectConsistent(m, r);
    EXPECT_GE(r.length, (m.position(a) - m.position(b)).norm() - 1e-9);
    // at every interior vertex it passes, both sides span at least π
    for (size_t k = 1; k + 1 < r.points.size(); ++k) {
      const int v = r.vertices[k];
      if (v < 0 || m.isBoundaryVertex(v)) continue;
      const Eigen::Vector3d in = (r.points[k - 1] - r.points[k]).normalized(),
                            out = (r.points[k + 1] - r.points[k]).normalized();
      // the 3D angle between the two segments never exceeds the smaller side's angle
      const double theta = m.angleSums()[v];
      const double bend = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
      EXPECT_GE(theta - bend, M_PI - 1e-6) << "vertex " << v;
    }
  }
}

TEST(ShortestPath, CuttyMatchesExactDistances) {
  // exact distances from an independent implementation of the exact (MMP) algorithm
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  const ShortestPathSolver solver(m);
  std::ifstream in(std::string(GEOPAT_TEST_DATA) + "/cutty_exact_distances.csv");
  std::string line;
  int n = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 's') continue;
    int s, t;
    double exact;
    if (std::sscanf(line.c_str(), "%d,%d,%lf", &s, &t, &exact) != 3) continue;
    const double len = solver.solve(m.pointAtVertex(s), m.pointAtVertex(t)).length;
    worst = std::max(worst, std::abs(len - exact) / exact);
    ++n;
  }
  EXPECT_GT(n, 200);
  EXPECT_LT(worst, 1e-3);  // the bound; measured 2.6e-6 at worst
}

TEST(ShortestPath, BadInput) {
  SurfaceMesh m = makeGrid(3, 3, 1, 1);
  const SurfacePoint a{0, Eigen::Vector3d(0.2, 0.3, 0.5)};
  EXPECT_THROW(shortestPath(m, a, a), InvalidInput);
  EXPECT_THROW(shortestPath(m, a, SurfacePoint{99, Eigen::Vector3d(1, 0, 0)}), InvalidInput);
  Eigen::MatrixX3d V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  SurfaceMesh two(V, F);
  try {
    shortestPath(two, SurfacePoint{0, Eigen::Vector3d(0.2, 0.3, 0.5)}, SurfacePoint{1, Eigen::Vector3d(0.2, 0.3, 0.5)});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("different connected components"), std::string::npos);
  }
}

// On a saddle the path from the Dijkstra strip corner to corner bends at many vertices that the
// shortest path goes round the other way. Those are rerouted in rounds, every corner at once whose
// faces do not overlap: 34 rounds here, where one corner a round took 228 (each straightening the
// whole strip again: on the roof the cost grew as n^1.4 to 1M triangles). Same length to 1e-9.
TEST(ShortestPath, ReroutesManyCornersARound) {
  const SurfaceMesh m = makeMonkeySaddle(1.0, 149);
  const SurfacePoint a{0, Eigen::Vector3d(1, 0, 0)}, b{m.numFaces() - 1, Eigen::Vector3d(0, 1, 0)};
  const ShortestPathResult r = shortestPath(m, a, b);
  int corners = 0;
  for (size_t i = 1; i + 1 < r.vertices.size(); ++i) corners += r.vertices[i] >= 0;
  std::printf("monkey saddle %d faces, corner to corner: length %.9f, %d rerouting rounds, %d corners\n",
              m.numFaces(), r.length, r.iterations, corners);
  expectConsistent(m, r);
  EXPECT_LT(r.iterations, 100);
}
