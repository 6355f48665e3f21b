#include "geopat/geodesic/darboux.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"

namespace geopat {
namespace {

// Derivative of samples y at non-uniform s: the derivative of the parabola through three
// neighbours (one-sided at the ends).
std::vector<Eigen::Vector3d> derivative(const std::vector<double>& s, const std::vector<Eigen::Vector3d>& y) {
  const size_t n = y.size();
  std::vector<Eigen::Vector3d> d(n, Eigen::Vector3d::Zero());
  if (n < 2) return d;
  if (n == 2) {
    d[0] = d[1] = (y[1] - y[0]) / (s[1] - s[0]);
    return d;
  }
  auto three = [&](size_t i0, double at) {  // derivative at s=at of the parabola through i0..i0+2
    const double s0 = s[i0], s1 = s[i0 + 1], s2 = s[i0 + 2];
    const double w0 = (2 * at - s1 - s2) / ((s0 - s1) * (s0 - s2));
    const double w1 = (2 * at - s0 - s2) / ((s1 - s0) * (s1 - s2));
    const double w2 = (2 * at - s0 - s1) / ((s2 - s0) * (s2 - s1));
    return Eigen::Vector3d(w0 * y[i0] + w1 * y[i0 + 1] + w2 * y[i0 + 2]);
  };
  d[0] = three(0, s[0]);
  for (size_t i = 1; i + 1 < n; ++i) d[i] = three(i - 1, s[i]);
  d[n - 1] = three(n - 3, s[n - 1]);
  return d;
}

}  // namespace

DarbouxFrame darbouxFrame(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& curve,
                          const DarbouxOptions& options) {
  if (curve.size() < 3) throw InvalidInput("a Darboux frame needs a curve of at least three points");
  requireRange(options.spacing, 0.0, std::numeric_limits<double>::infinity(), "spacing",
               ": the resampling spacing (0: no resampling)");
  for (const auto& p : curve) mesh.checkSurfacePoint(p, "Darboux frame curve");
  const bool exact = options.exact && mesh.hasExactSurface();
  const Eigen::MatrixX3d VN = exact ? Eigen::MatrixX3d() : mesh.vertexNormals();
  const auto& F = mesh.faces();
  // positions, normals and parameters at the given points
  std::vector<Eigen::Vector3d> X, N;
  std::vector<Eigen::Vector2d> UV;
  std::vector<int> pointFace;  // the triangle of each point (its chart of the exact surface)
  for (const auto& p : curve) {
    if (exact) {
      const Eigen::Vector2d uv = mesh.parameters(p);
      const Eigen::Matrix3d D = mesh.exactSurface(p.face)->firstDerivatives(uv[0], uv[1]);
      Eigen::Vector3d n = D.col(1).cross(D.col(2)).normalized();
      if (n.dot(mesh.faceNormals().row(p.face)) < 0) n = -n;
      X.push_back(D.col(0));
      N.push_back(n);
      UV.push_back(uv);
      pointFace.push_back(p.face);
    } else {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) n += p.bary[k] * VN.row(F(p.face, k)).transpose();
      X.push_back(mesh.position(p));
      N.push_back(n.normalized());
    }
  }
  // drop repeated points
  std::vector<size_t> keep{0};
  for (size_t i = 1; i < X.size(); ++i)
    if ((X[i] - X[keep.back()]).norm() > 1e-12 * mesh.boundingBoxDiagonal()) keep.push_back(i);
  std::vector<double> s{0.0};
  for (size_t i = 1; i < keep.size(); ++i) s.push_back(s.back() + (X[keep[i]] - X[keep[i - 1]]).norm());
  DarbouxFrame fr;
  if (options.spacing > 0 && s.back() > 2 * options.spacing) {
    // the resampled curve is bounded before it is made: a million points at most
    const double count = std::ceil(s.back() / options.spacing);
    if (!(count <= 1e6)) {
      std::ostringstream msg;
      msg << "the resampling spacing " << options.spacing << " would put " << count << " points on a curve " << s.back()
          << " long (a million at most): choose a spacing of at least " << s.back() / 1e6;
      throw InvalidInput(msg.str());
    }
    const int m = static_cast<int>(count);
    size_t j = 0;
    for (int k = 0; k <= m; ++k) {
      const double t = s.back() * k / m;
      while (j + 2 < keep.size() && s[j + 1] < t) ++j;
      const double w = std::clamp((t - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0);
      const size_t a = keep[j], b = keep[j + 1];
      if (exact) {  // on the surface: interpolate the parameters, project the chord point
        // (in one chart: the nearer end's when the two ends lie on different faces of a shell)
        const bool sameChart = mesh.chartOf(pointFace[a]) == mesh.chartOf(pointFace[b]);
        const size_t c = sameChart || w < 0.5 ? a : b;
        const Eigen::Vector2d uv0 = sameChart ? Eigen::Vector2d((1 - w) * UV[a] + w * UV[b]) : UV[c];
        const ExactSurface* S = mesh.exactSurface(pointFace[c]);
        const Eigen::Vector2d uv = S->project((1 - w) * X[a] + w * X[b], uv0);
        const Eigen::Matrix3d D = S->firstDerivatives(uv[0], uv[1]);
        Eigen::Vector3d n = D.col(1).cross(D.col(2)).normalized();
        if (n.dot(N[a] + N[b]) < 0) n = -n;
        fr.points.push_back(D.col(0));
        fr.n.push_back(n);
      } else {
        fr.points.push_back((1 - w) * X[a] + w * X[b]);
        fr.n.push_back(((1 - w) * N[a] + w * N[b]).normalized());
      }
    }
  } else {
    for (size_t i : keep) {
      fr.points.push_back(X[i]);
      fr.n.push_back(N[i]);
    }
  }
  if (fr.points.size() < 3) throw InvalidInput("the curve is too short for a Darboux frame");
  fr.s.assign(1, 0.0);
  for (size_t i = 1; i < fr.points.size(); ++i) fr.s.push_back(fr.s.back() + (fr.points[i] - fr.points[i - 1]).norm());
  const size_t n = fr.points.size();
  std::vector<Eigen::Vector3d> dx = derivative(fr.s, fr.points);
  fr.T.resize(n);
  fr.u.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector3d t = dx[i] - dx[i].dot(fr.n[i]) * fr.n[i];  // tangent to the surface
    fr.T[i] = t.normalized();
    fr.u[i] = fr.n[i].cross(fr.T[i]);
  }
  const std::vector<Eigen::Vector3d> dT = derivative(fr.s, fr.T), dN = derivative(fr.s, fr.n);
  fr.geodesicCurvature.resize(n);
  fr.normalCurvature.resize(n);
  fr.geodesicTorsion.resize(n);
  for (size_t i = 0; i < n; ++i) {
    fr.geodesicCurvature[i] = dT[i].dot(fr.u[i]);
    fr.normalCurvature[i] = -dT[i].dot(fr.n[i]);
    fr.geodesicTorsion[i] = dN[i].dot(fr.u[i]);
  }
  return fr;
}

}  // namespace geopat
