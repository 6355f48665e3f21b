// Darboux frames on exact OCC surfaces and on meshes. OCC headers only build the test faces.
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepTools.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "geopat/core/error.h"
#include "helpers_occ.h"
#include "geopat/geodesic/darboux.h"
#include "geopat/geodesic/trace.h"
#include "geopat/occ/occ_mesh.h"
#include "geopat/mesh/primitives.h"

using namespace geopat;
using geopat::test::toBrep;

TEST(Darboux, LatitudeCircleOnTheExactSphere) {
  const double R = 10;
  TessellationOptions opt;
  opt.maxEdgeLength = 0.5;
  const SurfaceMesh m = meshFromBrep(toBrep(BRepPrimAPI_MakeSphere(R).Shape()), opt);
  for (double polar : {35.0, 60.0, 100.0}) {
    const double phi = polar * M_PI / 180;
    std::vector<SurfacePoint> curve;
    for (int i = 0; i <= 80; ++i) {
      const double t = 0.5 + 1.5 * i / 80.0;  // part of the circle, counter-clockwise about +z
      curve.push_back(m.pointWithExactPosition(
          R * Eigen::Vector3d(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), std::cos(phi))));
    }
    const DarbouxFrame fr = darbouxFrame(m, curve);
    for (size_t i = 2; i + 2 < fr.s.size(); ++i) {
      EXPECT_NEAR(fr.geodesicCurvature[i], std::cos(phi) / (R * std::sin(phi)), 1e-4 / R) << polar;
      EXPECT_NEAR(fr.normalCurvature[i], 1 / R, 1e-4 / R) << polar;
      EXPECT_NEAR(fr.geodesicTorsion[i], 0.0, 1e-4 / R) << polar;
      EXPECT_NEAR(fr.n[i].dot(fr.points[i].normalized()), 1.0, 1e-9);  // outward, like the face
    }
  }
}

TEST(Darboux, HelixOnTheExactCylinder) {
  const double r = 2.0;
  TessellationOptions opt;
  opt.maxEdgeLength = 0.05;
  const SurfaceMesh m = meshFromBrep(toBrep(BRepPrimAPI_MakeCylinder(r, 8.0).Shape()), opt);
  for (double deg : {20.0, 45.0, 70.0}) {
    const double beta = deg * M_PI / 180;  // angle from the circumferential direction
    const SurfacePoint s = m.pointWithExactPosition(Eigen::Vector3d(r, 0, 1.0));
    const Eigen::Vector3d d = std::cos(beta) * Eigen::Vector3d(0, 1, 0) + std::sin(beta) * Eigen::Vector3d(0, 0, 1);
    TraceOptions to;
    to.length = 6.0;
    const TraceResult t = traceGeodesic(m, s, d, to);
    DarbouxOptions o;
    o.spacing = 0.2;  // a few edges: smooths the kinks at edge crossings
    const DarbouxFrame fr = darbouxFrame(m, t.surfacePoints, o);
    for (size_t i = 2; i + 2 < fr.s.size(); ++i) {
      EXPECT_NEAR(fr.geodesicCurvature[i], 0.0, 0.01 / r) << deg;
      EXPECT_NEAR(fr.normalCurvature[i], std::cos(beta) * std::cos(beta) / r, 0.01 / r) << deg;
      EXPECT_NEAR(std::abs(fr.geodesicTorsion[i]), std::sin(beta) * std::cos(beta) / r, 0.01 / r) << deg;
    }
  }
}

TEST(Darboux, MeshNormalsWithoutExactSurface) {
  const double R = 5;
  const SurfaceMesh m = makeIcosphere(R, 5);
  TraceOptions to;
  to.length = 10.0;
  const SurfacePoint s = m.closestPoint(Eigen::Vector3d(R, 0, 0));
  const TraceResult t = traceGeodesic(m, s, Eigen::Vector3d(0, 0.6, 0.8), to);
  DarbouxOptions o;
  o.spacing = 0.5;
  const DarbouxFrame fr = darbouxFrame(m, t.surfacePoints, o);
  for (size_t i = 2; i + 2 < fr.s.size(); ++i) {
    EXPECT_NEAR(fr.geodesicCurvature[i], 0.0, 0.03 / R);
    EXPECT_NEAR(fr.normalCurvature[i], 1 / R, 0.03 / R);
  }
  EXPECT_THROW(darbouxFrame(m, {s, s}), InvalidInput);
}
