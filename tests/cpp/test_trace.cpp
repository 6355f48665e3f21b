#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geopat/core/error.h"
#include "geopat/geodesic/trace.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"

using namespace geopat;

namespace {
SurfacePoint pointNear(const SurfaceMesh& m, const Eigen::Vector3d& x) { return m.closestPoint(x); }

// The index of the angular sector (of n around the z axis) of each point along a curve that
// starts at x0, with the azimuth unwrapped so that the curve may wind around several times.
std::vector<double> sectors(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& x0, int n) {
  std::vector<double> out;
  double prev = std::atan2(x0.y(), x0.x()), turns = 0;
  for (const auto& p : points) {
    const double phi = std::atan2(p.y(), p.x());
    if (phi - prev < -M_PI) turns += 2 * M_PI;
    if (phi - prev > M_PI) turns -= 2 * M_PI;
    prev = phi;
    out.push_back(std::floor((phi + turns) / (2 * M_PI / n) + 1e-12));
  }
  return out;
}

// Largest distance of the points from the best-fit line through the first and last point.
double lineError(const std::vector<Eigen::Vector2d>& P) {
  const Eigen::Vector2d a = P.front(), d = (P.back() - P.front()).normalized();
  double err = 0;
  for (const auto& p : P) {
    const Eigen::Vector2d r = p - a;
    err = std::max(err, std::abs(r.x() * d.y() - r.y() * d.x()));
  }
  return err;
}
}  // namespace

TEST(Trace, PlaneDiagonalThroughVertices) {
  SurfaceMesh m = makeGrid(20, 20, 20.0, 20.0);
  // From vertex (0, 0) along the diagonal: every crossing is a vertex passage.
  SurfacePoint s = pointNear(m, {0, 0, 0});
  TraceResult r = traceGeodesic(m, s, Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(r.stop, TraceStop::Boundary);
  EXPECT_NEAR(r.length, 20 * std::sqrt(2.0), 1e-9);
  int vertexPasses = 0;
  for (size_t i = 0; i < r.points.size(); ++i) {
    EXPECT_LT(std::abs(r.points[i].x() - r.points[i].y()), 1e-9);
    vertexPasses += r.vertices[i] >= 0;
  }
  EXPECT_GE(vertexPasses, 20);
  // The anti-diagonal direction crosses the split diagonals at vertices too; from an interior
  // point aimed exactly through the vertices (3, 5), (4, 6), ...
  s = pointNear(m, {2.5, 4.5, 0});
  r = traceGeodesic(m, s, Eigen::Vector3d(1, 1, 0));
  for (const auto& p : r.points) EXPECT_LT(std::abs(p.y() - p.x() - 2.0), 1e-9);
  // and a direction through vertices of slope 2
  s = pointNear(m, {1.0, 1.0, 0});
  r = traceGeodesic(m, s, Eigen::Vector3d(1, 2, 0));
  for (const auto& p : r.points) EXPECT_LT(std::abs(p.y() - 1.0 - 2 * (p.x() - 1.0)), 1e-9);
  EXPECT_NEAR(r.points.back().y(), 20.0, 1e-9);
}

TEST(Trace, StartAtAnInteriorVertex) {
  SurfaceMesh m = makeGrid(8, 8, 8.0, 8.0);
  const SurfacePoint s = m.closestPoint({3, 4, 0});
  ASSERT_GT(s.bary.maxCoeff(), 1 - 1e-12);  // exactly at the vertex (3, 4)
  for (double a : {0.0, 0.3, M_PI / 4, 2.0, 3.5, 5.9}) {
    const Eigen::Vector3d d(std::cos(a), std::sin(a), 0);
    const TraceResult r = traceGeodesic(m, s, d);
    ASSERT_EQ(r.stop, TraceStop::Boundary);
    for (const auto& p : r.points) {
      const Eigen::Vector3d q = p - Eigen::Vector3d(3, 4, 0);
      EXPECT_LT(std::abs(q.x() * d.y() - q.y() * d.x()), 1e-9) << a;
      EXPECT_GE(q.dot(d), -1e-9) << a;  // forwards only
    }
  }
}

TEST(Trace, PlaneArbitraryDirectionIsStraight) {
  SurfaceMesh m = makeGrid(37, 23, 10.0, 7.0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d x(1 + 8 * U(rng), 1 + 5 * U(rng), 0);
    const double a = 2 * M_PI * U(rng);
    const TraceResult r = traceGeodesic(m, pointNear(m, x), Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    ASSERT_EQ(r.stop, TraceStop::Boundary);
    for (const auto& p : r.points) {
      const Eigen::Vector3d d = p - x;
      EXPECT_LT(std::abs(d.x() * std::sin(a) - d.y() * std::cos(a)), 1e-9);
    }
  }
}

TEST(Trace, CylinderHelixDevelopsStraight) {
  const double r = 2.0, h = 10.0;
  const int n = 64;
  SurfaceMesh m = makeCylinder(r, h, n, 50);
  const double chord = 2 * r * std::sin(M_PI / n);
  for (double angleDeg : {10.0, 30.0, 45.0, 80.0}) {
    const double a = angleDeg * M_PI / 180;
    const SurfacePoint s = pointNear(m, {r * std::cos(0.01), r * std::sin(0.01), 0.3});
    const Eigen::Vector3d x0 = m.position(s);
    const Eigen::Vector3d tangent(-std::sin(0.01), std::cos(0.01), 0);
    const TraceResult res = traceGeodesic(m, s, std::cos(a) * tangent + std::sin(a) * Eigen::Vector3d(0, 0, 1));
    EXPECT_EQ(res.stop, TraceStop::Boundary);
    // Develop the prism exactly: segment i between angles 2πi/n and 2π(i+1)/n unrolls to
    // [i·chord, (i+1)·chord]; unwrap the angle along the curve.
    std::vector<Eigen::Vector2d> flat;
    const std::vector<double> sector = sectors(res.points, x0, n);
    for (size_t k = 0; k < res.points.size(); ++k) {
      const Eigen::Vector3d& p = res.points[k];
      const double i = sector[k];
      const Eigen::Vector3d A(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), 0);
      const Eigen::Vector3d q(p.x(), p.y(), 0);
      flat.emplace_back(i * chord + (q - A).norm(), p.z());
    }
    EXPECT_LT(lineError(flat), 1e-9) << angleDeg;
    // the helix climbs at the prescribed angle in the development
    const Eigen::Vector2d d = (flat.back() - flat.front()).normalized();
    EXPECT_NEAR(std::atan2(d.y(), d.x()), a, 1e-3) << angleDeg;
    // and stays on the cylinder's radius up to the chord sag
    for (const auto& p : res.points)
      EXPECT_LT(std::abs(std::hypot(p.x(), p.y()) - r), r * (1 - std::cos(M_PI / n)) + 1e-12);
  }
}

TEST(Trace, SphereGreatCircleConverges) {
  // Straightest geodesics on an inscribed polyhedron deviate from the great circle by O(h)
  // (the polyhedral metric concentrates curvature at vertices). Measured over one radian of
  // arc from 20 random starts: level 5 (20,480 faces) 2.6e-3 R, level 6 1.3e-3 R. The test
  // pins these figures and the refinement.
  const double R = 10.0;
  double prevErr = 1e9;
  for (int level : {5, 6}) {
    SurfaceMesh m = makeIcosphere(R, level);
    if (level == 5) EXPECT_EQ(m.numFaces(), 20480);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    double worst = 0, worstShort = 0;
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d x = Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized() * R;
      const SurfacePoint s = m.closestPoint(x);
      const Eigen::Vector3d p0 = m.position(s);
      const Eigen::Vector3d n = m.faceNormals().row(s.face);
      const Eigen::Vector3d dir = n.cross(Eigen::Vector3d(U(rng), U(rng), U(rng))).normalized();
      TraceOptions opt;
      opt.length = R;
      const TraceResult r = traceGeodesic(m, s, dir, opt);
      EXPECT_EQ(r.stop, TraceStop::Length);
      EXPECT_NEAR(r.length, R, 1e-9);
      const Eigen::Vector3d planeN = p0.cross(dir).normalized();
      double arc = 0;
      for (size_t k = 0; k < r.points.size(); ++k) {
        if (k) arc += (r.points[k] - r.points[k - 1]).norm();
        const double e = std::abs(r.points[k].dot(planeN));
        worst = std::max(worst, e);
        if (arc <= 0.5 * R) worstShort = std::max(worstShort, e);
      }
    }
    EXPECT_LT(worst, (level == 5 ? 3e-3 : 1.5e-3) * R) << "level " << level;
    EXPECT_LT(worstShort, 1e-3 * R) << "level " << level;
    EXPECT_LT(worst, 0.6 * prevErr);
    prevErr = worst;
  }
}

TEST(Trace, ConeDevelopsStraight) {
  const double r0 = 3.0, r1 = 1.0, h = 4.0;
  const int n = 48;
  SurfaceMesh m = makeCone(r0, r1, h, n, 30);
  const Eigen::Vector3d apex(0, 0, r0 * h / (r0 - r1));
  // Each face sector spans the angle between two neighbouring generators.
  const Eigen::Vector3d g0 = (Eigen::Vector3d(r0, 0, 0) - apex).normalized();
  const Eigen::Vector3d g1 =
      (Eigen::Vector3d(r0 * std::cos(2 * M_PI / n), r0 * std::sin(2 * M_PI / n), 0) - apex).normalized();
  const double beta = std::acos(g0.dot(g1));
  for (double a : {0.3, 0.9, 1.4}) {
    const SurfacePoint s = pointNear(m, {2.5 * std::cos(0.05), 2.5 * std::sin(0.05), 1.0});
    const Eigen::Vector3d x0 = m.position(s);
    const Eigen::Vector3d n0 = m.faceNormals().row(s.face);
    const Eigen::Vector3d up = (apex - x0).normalized();
    const Eigen::Vector3d side = n0.cross(up).normalized();
    const TraceResult res = traceGeodesic(m, s, std::cos(a) * side + std::sin(a) * up);
    std::vector<Eigen::Vector2d> flat;
    const std::vector<double> sector = sectors(res.points, x0, n);
    for (size_t k = 0; k < res.points.size(); ++k) {
      const Eigen::Vector3d& p = res.points[k];
      const double i = sector[k];
      const Eigen::Vector3d gen =
          (Eigen::Vector3d(r0 * std::cos(2 * M_PI * i / n), r0 * std::sin(2 * M_PI * i / n), 0) - apex).normalized();
      const Eigen::Vector3d q = p - apex;
      const double rho = q.norm();
      const double within = std::atan2(gen.cross(q).norm(), gen.dot(q));
      const double psi = i * beta + within;
      flat.emplace_back(rho * std::cos(psi), rho * std::sin(psi));
    }
    EXPECT_LT(lineError(flat), 1e-9) << a;
  }
}

TEST(Trace, SaddleForwardBackReturnsToStart) {
  SurfaceMesh m = makeSaddle(5.0, 3.0, 60);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 20; ++i) {
    const SurfacePoint s = m.closestPoint(Eigen::Vector3d(2 * U(rng), 2 * U(rng), 0));
    const Eigen::Vector3d n = m.faceNormals().row(s.face);
    const Eigen::Vector3d dir = n.cross(Eigen::Vector3d(U(rng), U(rng), U(rng))).normalized();
    TraceOptions opt;
    opt.length = 2.5;
    const TraceResult f = traceGeodesic(m, s, dir, opt);
    ASSERT_EQ(f.stop, TraceStop::Length);
    const TraceResult b = traceGeodesic(m, f.finalPoint, -f.finalDirection, opt);
    EXPECT_LT((b.points.back() - m.position(s)).norm(), 1e-9);
    EXPECT_LT((b.finalDirection + dir).norm(), 1e-9);
  }
}

TEST(Trace, CuttyTracesStopAtBoundaryInsideMesh) {
  SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<SurfacePoint> starts;
  std::vector<Eigen::Vector3d> dirs;
  for (int i = 0; i < 300; ++i) {
    double a = U(rng), b = U(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const int f = int(U(rng) * m.numFaces());
    starts.push_back(SurfacePoint{f, Eigen::Vector3d(1 - a - b, a, b)});
    const FaceLayout& L = m.layout(f);
    const double t = 2 * M_PI * U(rng);
    dirs.push_back(std::cos(t) * L.ex + std::sin(t) * L.ey);
  }
  const auto results = traceGeodesics(m, starts, dirs);
  for (const auto& r : results) {
    EXPECT_EQ(r.stop, TraceStop::Boundary);
    EXPECT_GT(r.length, 0);
    for (size_t i = 0; i < r.points.size(); ++i) {
      const SurfacePoint& sp = r.surfacePoints[i];
      ASSERT_NO_THROW(m.checkSurfacePoint(sp, "path"));
      EXPECT_LT((m.position(sp) - r.points[i]).norm(), 1e-9);
    }
    // the final point is on a boundary edge or boundary vertex
    const SurfacePoint& e = r.finalPoint;
    bool onBoundary = false;
    for (int k = 0; k < 3; ++k)
      if (e.bary[(k + 2) % 3] < 1e-9 && m.neighbor(e.face, k) < 0) onBoundary = true;
    for (int k = 0; k < 3; ++k)
      if (e.bary[k] > 1 - 1e-9 && m.isBoundaryVertex(m.faces()(e.face, k))) onBoundary = true;
    EXPECT_TRUE(onBoundary);
  }
  // batch on one thread equals batch on several
  const auto serial = traceGeodesics(m, starts, dirs, {}, 1);
  for (size_t i = 0; i < results.size(); ++i) EXPECT_EQ(serial[i].points.size(), results[i].points.size());
}

TEST(Trace, ClosedSurfaceTerminates) {
  SurfaceMesh m = makeTorus(3.0, 1.0, 60, 30);
  TraceOptions opt;
  opt.maxSteps = 5000;
  const TraceResult r = traceGeodesic(m, SurfacePoint{0, {0.2, 0.3, 0.5}}, m.layout(0).ex + 0.3 * m.layout(0).ey, opt);
  EXPECT_EQ(r.stop, TraceStop::StepLimit);
  EXPECT_EQ(r.crossings, 5000);
}

TEST(Trace, VertexPassSplitsAngleInHalves) {
  // A cone-like vertex: the apex region of a pyramid with total angle θ < 2π.
  const int n = 7;
  Eigen::MatrixX3d V(n + 1, 3);
  V.row(0) << 0, 0, 1.0;
  for (int i = 0; i < n; ++i) V.row(i + 1) << std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0;
  Eigen::MatrixX3i F(n, 3);
  for (int i = 0; i < n; ++i) F.row(i) << 0, 1 + i, 1 + (i + 1) % n;
  SurfaceMesh m(V, F);
  const double theta = m.angleSums()[0];
  // Start on the rim edge of face 0, aim at the apex.
  const SurfacePoint s{0, Eigen::Vector3d(0.0, 0.3, 0.7)};
  const Eigen::Vector3d dir = V.row(0).transpose() - m.position(s);
  const TraceResult r = traceGeodesic(m, s, dir);
  ASSERT_GE(r.points.size(), 3u);
  EXPECT_EQ(r.vertices[1], 0);
  // Measure the angle on one side: from the incoming backward direction to the outgoing one,
  // summed through the faces. With n odd the exit is opposite (θ/2 each side); check by
  // developing: the angle between backward and forward in the unfolded fan equals θ/2.
  const Eigen::Vector3d back = (r.points[0] - r.points[1]).normalized();
  const Eigen::Vector3d fwd = (r.points[2] - r.points[1]).normalized();
  // angle from `back` to `fwd` going through faces 0, 1, 2...: sum of full corner angles in
  // between plus the partial angles in the first and last face.
  const Eigen::Vector3d e1 = (V.row(2) - V.row(0)).normalized();  // face 0's far edge
  auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
  };
  double side = angle(back, e1);
  int f = 1;
  Eigen::Vector3d eCur = e1;
  for (;; ++f) {
    const Eigen::Vector3d eNext = (V.row(1 + (f + 1) % n) - V.row(0)).normalized();
    // is fwd inside face f's corner (between eCur and eNext)?
    const double a1 = angle(eCur, fwd), a2 = angle(eNext, fwd), full = angle(eCur, eNext);
    if (std::abs(a1 + a2 - full) < 1e-9) {
      side += a1;
      break;
    }
    side += full;
    eCur = eNext;
    ASSERT_LT(f, n) << "side " << side << " theta " << theta << " a1 " << a1 << " a2 " << a2 << " full " << full;
  }
  EXPECT_NEAR(side, theta / 2, 1e-9);
}

TEST(Trace, BadInput) {
  SurfaceMesh m = makeGrid(2, 2, 1, 1);
  EXPECT_THROW(traceGeodesic(m, SurfacePoint{99, {1, 0, 0}}, {1, 0, 0}), InvalidInput);
  EXPECT_THROW(traceGeodesic(m, SurfacePoint{0, {0.2, 0.3, 0.5}}, {0, 0, 1}), InvalidInput);
  EXPECT_THROW(traceGeodesic(m, SurfacePoint{0, {0.2, 0.3, 0.5}}, {0, 0, 0}), InvalidInput);
  TraceOptions opt;
  opt.length = -1;
  EXPECT_THROW(traceGeodesic(m, SurfacePoint{0, {0.2, 0.3, 0.5}}, {1, 0, 0}, opt), InvalidInput);
  EXPECT_THROW(traceGeodesics(m, {SurfacePoint{0, {0.2, 0.3, 0.5}}}, {}, {}), InvalidInput);
  bool called = false;
  EXPECT_THROW(traceGeodesics(m, {SurfacePoint{0, {0.2, 0.3, 0.5}}, SurfacePoint{1, {0.2, 0.3, 0.5}}},
                              {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}, {}, 1,
                              [&](double) {
                                called = true;
                                return false;
                              }),
               Cancelled);
  EXPECT_TRUE(called);
}

TEST(Trace, StopsWhereAClosedGeodesicCloses) {
  const double R = 10;
  const SurfaceMesh m = makeIcosphere(R, 4);
  const SurfacePoint start = m.closestPoint(Eigen::Vector3d(R, 0, 0));
  TraceOptions o;
  o.length = 1e6;
  o.stopWhenClosed = true;
  const TraceResult t = traceGeodesic(m, start, Eigen::Vector3d(0, 1, 0.3), o);
  EXPECT_EQ(t.stop, TraceStop::Closed);
  EXPECT_NEAR(t.length, 2 * M_PI * R, 0.02 * 2 * M_PI * R);
  EXPECT_LT((t.points.back() - t.points.front()).norm(), m.meanEdgeLength());
  o.stopWhenClosed = false;
  o.length = 400;
  EXPECT_EQ(traceGeodesic(m, start, Eigen::Vector3d(0, 1, 0.3), o).stop, TraceStop::Length);
}
