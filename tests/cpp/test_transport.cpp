#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geopat/core/error.h"
#include "geopat/geodesic/trace.h"
#include "geopat/geodesic/transport.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"

using namespace geopat;

TEST(Transport, AroundAVertexRotatesByTheAngleDefect) {
  for (double height : {0.3, 1.0, 2.5}) {
    const int n = 7;
    Eigen::MatrixX3d V(n + 1, 3);
    V.row(0) << 0, 0, height;
    for (int i = 0; i < n; ++i) V.row(i + 1) << std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0;
    Eigen::MatrixX3i F(n, 3);
    for (int i = 0; i < n; ++i) F.row(i) << 0, 1 + i, 1 + (i + 1) % n;
    SurfaceMesh m(V, F);
    std::vector<SurfacePoint> loop;
    for (int i = 0; i <= n; ++i) loop.push_back(SurfacePoint{i % n, Eigen::Vector3d(0.2, 0.4, 0.4)});
    const TransportResult r = transportAlong(m, loop, m.layout(0).ex);
    ASSERT_TRUE(r.closed);
    const double defect = 2 * M_PI - m.angleSums()[0];
    EXPECT_NEAR(r.holonomy, std::remainder(defect, 2 * M_PI), 1e-12) << height;
  }
}

TEST(Transport, SphereLoopRotatesByEnclosedAreaOverRSquared) {
  const double R = 10.0;
  SurfaceMesh m = makeIcosphere(R, 5);  // 20,480 triangles
  // (smaller caps have larger relative errors: the enclosed curvature is counted in vertices)
  for (double polar : {40.0, 55.0, 75.0}) {
    const double phi = polar * M_PI / 180;
    std::vector<SurfacePoint> pts;
    const int N = 240;
    for (int i = 0; i < N; ++i) {
      const double t = 2 * M_PI * i / N;  // counter-clockwise seen from +z: the cap on the left
      pts.push_back(
          m.closestPoint(R * Eigen::Vector3d(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), std::cos(phi))));
    }
    const std::vector<SurfacePoint> loop = joinWithShortestPaths(m, pts, true);
    const TransportResult r = transportAlong(m, loop, m.layout(loop[0].face).ex);
    ASSERT_TRUE(r.closed);
    // the enclosed curvature, area / R², against the rotation (known mod 2π: unwrap it)
    const double expected = 2 * M_PI * (1 - std::cos(phi));
    const double measured = r.holonomy + 2 * M_PI * std::round((expected - r.holonomy) / (2 * M_PI));
    EXPECT_NEAR(measured, expected, 0.01 * expected) << polar;
  }
}

TEST(Transport, AlongAGeodesicTheAngleToTheTangentStays) {
  for (int which = 0; which < 2; ++which) {
    SurfaceMesh m = which == 0 ? readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off") : makeIcosphere(5.0, 4);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> U(0, 1);
    for (int i = 0; i < 20; ++i) {
      const int f = static_cast<int>(U(rng) * m.numFaces());
      const FaceLayout& L = m.layout(f);
      const double a = 2 * M_PI * U(rng);
      const Eigen::Vector3d d = std::cos(a) * L.ex + std::sin(a) * L.ey;
      TraceOptions opt;
      opt.length = 30.0;
      const TraceResult t = traceGeodesic(m, SurfacePoint{f, Eigen::Vector3d(0.3, 0.3, 0.4)}, d, opt);
      const double beta = 0.5;  // transported vector at 0.5 rad from the tangent
      const Eigen::Vector3d n0 = m.faceNormals().row(f);
      const Eigen::Vector3d v0 = std::cos(beta) * d + std::sin(beta) * n0.cross(d);
      const TransportResult r = transportAlong(m, t.surfacePoints, v0);
      for (size_t k = 1; k < t.points.size(); ++k) {
        const Eigen::Vector3d T = (t.points[k] - t.points[k - 1]).normalized();  // in the face of point k
        const Eigen::Vector3d n = m.faceNormals().row(t.surfacePoints[k].face);
        const Eigen::Vector3d w = r.vectors[k].normalized();
        EXPECT_NEAR(std::atan2(T.cross(w).dot(n), T.dot(w)), beta, 1e-9) << "mesh " << which << " point " << k;
      }
    }
  }
}

TEST(Transport, BadInput) {
  SurfaceMesh m = makeGrid(4, 4, 1, 1);
  EXPECT_THROW(transportAlong(m, {}, {1, 0, 0}), InvalidInput);
  EXPECT_THROW(transportAlong(m, {SurfacePoint{0, {0.2, 0.3, 0.5}}}, {0, 0, 1}), InvalidInput);
  try {
    transportAlong(m, {SurfacePoint{0, {0.2, 0.3, 0.5}}, SurfacePoint{31, {0.2, 0.3, 0.5}}}, {1, 0, 0});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("join the points with shortest paths"), std::string::npos);
  }
}
