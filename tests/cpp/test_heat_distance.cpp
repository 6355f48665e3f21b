#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "helpers.h"
#include "geopat/geodesic/heat_distance.h"
#include "geopat/geodesic/shortest_path.h"
#include "geopat/geodesic/trace.h"
#include "geopat/mesh/intrinsic_triangulation.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"

using namespace geopat;

using geopat::test::meanRelativeError;

namespace {
// The mean relative heat-method error on a sphere of radius R from vertex src.
double sphereError(const SurfaceMesh& m, double R, const Eigen::VectorXd& d, int src) {
  const Eigen::Vector3d p = m.vertices().row(src);
  return meanRelativeError(d, m.numVertices(), 3 * m.meanEdgeLength(), [&](int v) {
    const Eigen::Vector3d q = m.vertices().row(v);
    return R * std::atan2(p.cross(q).norm(), p.dot(q));
  });
}
}  // namespace

TEST(HeatDistance, SphereMeanErrorBelowOnePercent) {
  const double R = 10;
  const SurfaceMesh m = makeIcosphere(R, 5);
  const HeatDistanceSolver solver(m);
  for (int src : {0, 77, 5000}) {
    EXPECT_LT(sphereError(m, R, solver.fromVertices({src}), src), 0.01) << "source " << src;
  }
}

TEST(HeatDistance, CuttyAgainstShortestPaths) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  const ShortestPathSolver paths(m);
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> U(0, m.numVertices() - 1);
  for (bool idt : {false, true}) {
    HeatDistanceOptions o;
    o.intrinsicDelaunay = idt;
    const HeatDistanceSolver solver(m, o);
    const int src = 600;
    const Eigen::VectorXd d = solver.fromVertices({src});
    double sum = 0;
    int n = 0;
    for (int i = 0; i < 150; ++i) {
      const int v = U(rng);
      if (v == src) continue;
      const double ref = paths.solve(m.pointAtVertex(src), m.pointAtVertex(v)).length;
      if (ref < 3 * m.meanEdgeLength()) continue;
      sum += std::abs(d[v] - ref) / ref;
      ++n;
    }
    EXPECT_LT(sum / n, 0.01) << "intrinsic Delaunay " << idt;
  }
}

TEST(HeatDistance, CuttyAgainstExactDistances) {
  const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  const HeatDistanceSolver solver(m);
  std::ifstream in(std::string(GEOPAT_TEST_DATA) + "/cutty_exact_distances.csv");
  std::string line;
  int last = -1, n = 0;
  Eigen::VectorXd d;
  double sum = 0;
  while (std::getline(in, line)) {
    int s, t;
    double exact;
    if (line.empty() || line[0] == '#' || std::sscanf(line.c_str(), "%d,%d,%lf", &s, &t, &exact) != 3) continue;
    if (s != last) d = solver.fromVertices({s}), last = s;
    if (exact < 3 * m.meanEdgeLength()) continue;
    sum += std::abs(d[t] - exact) / exact;
    ++n;
  }
  EXPECT_GT(n, 150);
  EXPECT_LT(sum / n, 0.01);
}

TEST(HeatDistance, DistanceToACurveOnAPlane) {
  const SurfaceMesh m = makeGrid(60, 60, 6.0, 6.0);
  TraceOptions to;
  to.length = 4.0;
  const TraceResult line = traceGeodesic(m, m.closestPoint({1, 3, 0}), Eigen::Vector3d(1, 0, 0), to);
  const HeatDistanceSolver solver(m);
  const Eigen::VectorXd d = solver.fromPoints(line.surfacePoints);
  double sum = 0;
  int n = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    const Eigen::Vector3d q = m.vertices().row(v);
    if (q.x() < 1.5 || q.x() > 4.5) continue;  // beside the segment, not beyond its ends
    const double exact = std::abs(q.y() - 3.0);
    if (exact < 0.3) continue;
    sum += std::abs(d[v] - exact) / exact;
    ++n;
  }
  EXPECT_LT(sum / n, 0.01);
}

namespace {

// A plane grid of n x n squares, two triangles each, its vertex (i, j) at at(i, j).
template <class At>
SurfaceMesh planeGrid(int n, At at) {
  Eigen::MatrixX3d V((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) = at(i, j).transpose();
  Eigen::MatrixX3i F(2 * n * n, 3);
  int t = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      F.row(t++) << a, b, c;
      F.row(t++) << a, c, d;
    }
  return SurfaceMesh(V, F);
}

// Mean relative error of heat distances from vertex src on a plane mesh, beyond `from` of it.
double planeError(const SurfaceMesh& m, int src, const HeatDistanceOptions& o, double from = 0.2) {
  const Eigen::VectorXd d = HeatDistanceSolver(m, o).fromVertices({src});
  double sum = 0;
  int cnt = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    const double exact = (m.vertices().row(v) - m.vertices().row(src)).norm();
    if (exact < from) continue;
    sum += std::abs(d[v] - exact) / exact;
    ++cnt;
  }
  return sum / cnt;
}

}  // namespace

TEST(HeatDistance, IntrinsicDelaunayHelpsOnPoorTriangles) {
  // A sheared grid: every triangle obtuse, with negative cotangent weights.
  const int n = 40;
  const SurfaceMesh m = planeGrid(n, [](int i, int j) { return Eigen::Vector3d(i * 0.1 + j * 0.09, j * 0.02, 0); });
  const IntrinsicTriangulation idt = intrinsicDelaunay(m);
  EXPECT_GT(idt.flips, 0);
  for (size_t k = 0; k < idt.T.size(); ++k) EXPECT_EQ(idt.l[k].size(), 3);
  auto meanError = [&](bool useIdt) {
    HeatDistanceOptions o;
    o.intrinsicDelaunay = useIdt;
    return planeError(m, (n / 2) * (n + 1) + n / 2, o);
  };
  const double plain = meanError(false), delaunay = meanError(true);
  EXPECT_LT(delaunay, plain);
  EXPECT_LT(delaunay, 0.03);
}

TEST(HeatDistance, RefinementReducesTheError) {
  const double R = 10;
  const SurfaceMesh m = makeIcosphere(R, 4);
  auto meanError = [&](int refinements) {
    HeatDistanceOptions o;
    o.refinements = refinements;
    return sphereError(m, R, HeatDistanceSolver(m, o).fromVertices({3}), 3);
  };
  const double e0 = meanError(0), e1 = meanError(1), e2 = meanError(2);
  EXPECT_LT(e1, 0.8 * e0);
  EXPECT_LT(e2, e1);
}

TEST(HeatDistance, ComponentsWithoutSourcesAreInfinitelyFar) {
  Eigen::MatrixX3d V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  const SurfaceMesh m(V, F);
  const HeatDistanceSolver solver(m);
  const Eigen::VectorXd d = solver.fromVertices({0});
  EXPECT_NEAR(d[0], 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(d[4]));
  EXPECT_THROW(solver.fromVertices({}), InvalidInput);
  EXPECT_THROW(solver.fromVertices({17}), InvalidInput);
}

TEST(HeatDistance, NeedleTrianglesGiveTheRightDistances) {
  // A plane grid whose odd columns are moved to within a thousandth of a cell of the next even
  // one: half the triangles are needles 1000 times longer than wide (smallest angle about 0.06
  // degrees), which the validator accepts (positive area). The distances must stay those of the
  // plane with the default options.
  const int n = 40;
  const double h = 1.0 / n;
  const SurfaceMesh m =
      planeGrid(n, [h](int i, int j) { return Eigen::Vector3d((i + (i % 2 ? 0.999 : 0.0)) * h, j * h, 0); });
  double smallest = M_PI;
  for (int f = 0; f < m.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) smallest = std::min(smallest, m.cornerAngles()(f, k));
  const int src = (n / 2) * (n + 1) + n / 2;
  auto meanError = [&](const HeatDistanceOptions& o) { return planeError(m, src, o); };
  HeatDistanceOptions plain;
  plain.intrinsicDelaunay = false;
  const double def = meanError(HeatDistanceOptions{}), without = meanError(plain);
  std::printf(
      "needles (smallest angle %.3f deg): mean relative error %.4f with the defaults, %.4f on the mesh's own "
      "triangles\n",
      smallest * 180 / M_PI, def, without);
  EXPECT_LT(smallest * 180 / M_PI, 0.1);
  EXPECT_LT(def, 0.03);
}

// Its factorisations (CHOLMOD's, which never check for Cancel) run on a thread of their own while
// the constructor asks the caller's CancelScope every 20 ms: Cancel reaches it inside them, and a
// cancelled construction leaves nothing behind that harms the next one.
TEST(HeatDistance, CancelReachesItsFactorisations) {
  const SurfaceMesh m = makeGrid(300, 300, 1.0, 1.0);  // 180,000 triangles: no refinement
  // counted twice, the smaller kept: a first build on a busy machine was seen to ask 601 times
  // against 73-85 in the builds after it (Debian testing root), and the stops below must come
  // before a build's end
  int asked = std::numeric_limits<int>::max();
  Eigen::VectorXd before;
  for (int k = 0; k < 2; ++k) {
    int count = 0;
    CancelScope counting([&](double) { return ++count, true; }, "counting", std::chrono::milliseconds(0));
    before = HeatDistanceSolver(m).fromVertices({0});
    asked = std::min(asked, count);
  }
  // between its steps it asks 8 times (before its factorisations 4, between them 4); the rest
  // come from inside its three factorisations (28 in all here on a quiet machine, 2.5 s)
  std::printf("building the heat solver on %d triangles asked %d times\n", m.numFaces(), asked);
  EXPECT_GT(asked, 12);  // more than the 8 between its steps: it asks from inside them (28 here, quiet)
  // The asks from inside the factorisations come every 20 ms, so how many there are depends on
  // the machine's load: a build on a loaded machine asked 259 times, the next on a quieter one
  // ended after 95 (Debian 13 root, make test). The stops are counted from the start instead:
  // the first four asks come before the first factorisation, and that one (about 0.3 s here, 15
  // asks) asks from inside it from the fifth on, loaded or not: 6 and 9 stop inside it.
  for (int stopAt : {1, 6, 9}) {
    int n = 0;
    CancelScope stop([&](double) { return ++n < stopAt; }, "the heat method", std::chrono::milliseconds(0));
    EXPECT_THROW(HeatDistanceSolver{m}, Cancelled) << stopAt;
    EXPECT_EQ(n, stopAt);
  }
  // (a cancelled factorisation may still be running: the next one waits for it)
  CancelScope goOn([](double) { return true; }, "after", std::chrono::milliseconds(0));
  EXPECT_EQ(HeatDistanceSolver(m).fromVertices({0}), before);
}
