// Jacobi fields against closed forms and against neighbouring traced geodesics.
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepTools.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "geopat/core/error.h"
#include "helpers_occ.h"
#include "geopat/geodesic/jacobi.h"
#include "geopat/geodesic/trace.h"
#include "geopat/geodesic/transport.h"
#include "geopat/occ/occ_mesh.h"
#include "geopat/mesh/primitives.h"

using namespace geopat;
using geopat::test::toBrep;

namespace {
// z = x y / c over [-a, a]²: a bilinear patch is exactly this hyperbolic paraboloid.
std::string saddleBrep(double a, double c) {
  TColgp_Array2OfPnt poles(1, 2, 1, 2);
  poles(1, 1) = gp_Pnt(-a, -a, a * a / c);
  poles(2, 1) = gp_Pnt(a, -a, -a * a / c);
  poles(1, 2) = gp_Pnt(-a, a, -a * a / c);
  poles(2, 2) = gp_Pnt(a, a, a * a / c);
  TColStd_Array1OfReal knots(1, 2);
  knots(1) = 0;
  knots(2) = 1;
  TColStd_Array1OfInteger mults(1, 2);
  mults(1) = mults(2) = 2;
  Handle(Geom_BSplineSurface) s = new Geom_BSplineSurface(poles, knots, knots, mults, mults, 1, 1);
  return toBrep(BRepBuilderAPI_MakeFace(s, 1e-9).Face());
}
double distanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& P, const std::vector<double>& s,
                          double& sFoot) {
  double best = 1e300;
  for (size_t i = 0; i + 1 < P.size(); ++i) {
    const Eigen::Vector3d e = P[i + 1] - P[i];
    const double t = std::clamp((p - P[i]).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    const double d = (P[i] + t * e - p).norm();
    if (d < best) best = d, sFoot = s[i] + t * (s[i + 1] - s[i]);
  }
  return best;
}
}  // namespace

TEST(Jacobi, SphereIsCosineAndSine) {
  const double R = 10;
  TessellationOptions opt;
  opt.maxEdgeLength = 0.5;
  const SurfaceMesh exact = meshFromBrep(toBrep(BRepPrimAPI_MakeSphere(R).Shape()), opt);
  const SurfaceMesh ico = makeIcosphere(R, 5);
  for (int which = 0; which < 2; ++which) {
    const SurfaceMesh& m = which == 0 ? exact : ico;
    TraceOptions to;
    to.length = 2.5 * R;
    const SurfacePoint s = m.closestPoint(R * Eigen::Vector3d(0.6, 0.0, 0.8));
    const TraceResult t = traceGeodesic(m, s, Eigen::Vector3d(0, 1, 0), to);
    std::vector<double> target;
    const double W = 0.7;
    JacobiField J = jacobiField(m, t.surfacePoints);
    for (double s : J.s) target.push_back(W * std::cos(s / R));
    J = jacobiField(m, t.surfacePoints, target);
    const double tol = which == 0 ? 1e-4 : 0.02;  // exact K, or the mesh's angle defects
    for (size_t i = 0; i < J.s.size(); ++i) {
      EXPECT_NEAR(J.w1[i], std::cos(J.s[i] / R), tol) << which;
      EXPECT_NEAR(J.w2[i], R * std::sin(J.s[i] / R), tol * R) << which;
    }
    EXPECT_NEAR(J.a, W, tol * W);
    EXPECT_NEAR(J.b, 0.0, tol * W);
    EXPECT_LT(J.rmsError, tol * W);
  }
}

TEST(Jacobi, CylinderIsLinear) {
  SurfaceMesh m = makeCylinder(2.0, 10.0, 64, 60);
  TraceOptions to;
  to.length = 8.0;
  const SurfacePoint s = m.closestPoint(Eigen::Vector3d(2, 0, 3));
  const TraceResult t = traceGeodesic(m, s, Eigen::Vector3d(0, 0.8, 0.6), to);
  const JacobiField J = jacobiField(m, t.surfacePoints);
  for (size_t i = 0; i < J.s.size(); ++i) {
    EXPECT_NEAR(J.K[i], 0.0, 1e-9);
    EXPECT_NEAR(J.w1[i], 1.0, 1e-9);
    EXPECT_NEAR(J.w2[i], J.s[i], 1e-9);
  }
}

TEST(Jacobi, PredictsNeighbouringGeodesicsOnASaddleToFirstOrder) {
  TessellationOptions opt;
  opt.maxEdgeLength = 0.015;
  const SurfaceMesh m = meshFromBrep(saddleBrep(2.0, 1.5), opt);
  const SurfacePoint p0 = m.pointWithExactPosition(Eigen::Vector3d(-0.8, -0.3, 0.16));
  const Eigen::Vector3d n0 = m.faceNormals().row(p0.face);
  const Eigen::Vector3d d0 = (Eigen::Vector3d(1, 0.4, 0) - Eigen::Vector3d(1, 0.4, 0).dot(n0) * n0).normalized();
  TraceOptions to;
  to.length = 2.0;
  const TraceResult g0 = traceGeodesic(m, p0, d0, to);
  const JacobiField J = jacobiField(m, g0.surfacePoints);
  std::vector<double> errors;
  for (double eps : {0.32, 0.16, 0.08}) {
    // the neighbour starts at distance eps along the perpendicular geodesic, parallel to g0
    TraceOptions side;
    side.length = eps;
    const TraceResult perp = traceGeodesic(m, p0, n0.cross(d0), side);
    const Eigen::Vector3d d = transportAlong(m, perp.surfacePoints, d0).vectors.back();
    const TraceResult ge = traceGeodesic(m, perp.finalPoint, d, to);
    double worst = 0;
    for (const auto& x : ge.points) {
      double s0 = 0;
      const double dist = distanceToPolyline(x, g0.points, J.s, s0);
      if (s0 <= 0 || s0 >= J.s.back() - 0.05) continue;
      // w1 at s0 by linear interpolation
      const size_t i = std::upper_bound(J.s.begin(), J.s.end(), s0) - J.s.begin() - 1;
      const double w = J.w1[i] + (J.w1[i + 1] - J.w1[i]) * (s0 - J.s[i]) / (J.s[i + 1] - J.s[i]);
      worst = std::max(worst, std::abs(dist - eps * w));
    }
    errors.push_back(worst);
  }
  // second order: halving the offset divides the error by about four
  EXPECT_GT(errors[0] / errors[1], 3.0) << errors[0] << " " << errors[1] << " " << errors[2];
  EXPECT_GT(errors[1] / errors[2], 3.0) << errors[0] << " " << errors[1] << " " << errors[2];
  EXPECT_LT(errors[2], 0.05 * 0.08);  // and small against the offset itself
}

TEST(Jacobi, BadInput) {
  SurfaceMesh m = makeGrid(3, 3, 1, 1);
  EXPECT_THROW(jacobiField(m, {SurfacePoint{0, {0.2, 0.3, 0.5}}}), InvalidInput);
  EXPECT_THROW(jacobiField(m, {SurfacePoint{0, {0.2, 0.3, 0.5}}, SurfacePoint{1, {0.2, 0.3, 0.5}}}, {1.0}),
               InvalidInput);
}
