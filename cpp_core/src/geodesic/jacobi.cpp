#include "geopat/geodesic/jacobi.h"

#include <Eigen/Dense>
#include <cmath>

#include "geopat/core/error.h"
#include "geopat/mesh/curvature.h"

namespace geopat {

JacobiField jacobiField(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& geodesic,
                        const std::vector<double>& target, const JacobiOptions& options) {
  if (geodesic.size() < 2) throw InvalidInput("a Jacobi field needs a geodesic of at least two points");
  if (!target.empty() && target.size() != geodesic.size())
    throw InvalidInput("the target width needs one value per geodesic point (" + std::to_string(geodesic.size()) +
                       "), got " + std::to_string(target.size()));
  if (options.substeps < 1) throw InvalidInput("substeps must be at least 1");
  for (const auto& p : geodesic) mesh.checkSurfacePoint(p, "Jacobi field geodesic");
  const bool exact = options.exact && mesh.hasExactSurface();
  Eigen::VectorXd vertexK;
  if (!exact) vertexK = computeCurvature(mesh).gaussian;
  JacobiField J;
  const size_t n = geodesic.size();
  J.s.resize(n);
  J.K.resize(n);
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const SurfacePoint& p = geodesic[i];
    Eigen::Vector3d x;
    if (exact) {
      const Eigen::Vector2d uv = mesh.parameters(p);
      x = mesh.exactSurface(p.face)->point(uv[0], uv[1]);
      J.K[i] = mesh.exactSurface(p.face)->gaussianCurvature(uv[0], uv[1]);
    } else {
      x = mesh.position(p);
      double k = 0;
      for (int c = 0; c < 3; ++c) k += p.bary[c] * vertexK[mesh.faces()(p.face, c)];
      J.K[i] = k;
    }
    J.s[i] = i ? J.s[i - 1] + (x - prev).norm() : 0.0;
    prev = x;
  }
  // RK4 on y = (w, w'), K linear between points.
  auto solve = [&](double w0, double dw0) {
    std::vector<double> w(n);
    double y0 = w0, y1 = dw0;
    w[0] = w0;
    for (size_t i = 0; i + 1 < n; ++i) {
      const double L = J.s[i + 1] - J.s[i];
      const double h = L / options.substeps;
      auto K = [&](double t) { return L > 0 ? J.K[i] + (J.K[i + 1] - J.K[i]) * t / L : J.K[i]; };
      for (int k = 0; k < options.substeps; ++k) {
        const double t = k * h;
        const double a0 = y1, b0 = -K(t) * y0;
        const double a1 = y1 + 0.5 * h * b0, b1 = -K(t + 0.5 * h) * (y0 + 0.5 * h * a0);
        const double a2 = y1 + 0.5 * h * b1, b2 = -K(t + 0.5 * h) * (y0 + 0.5 * h * a1);
        const double a3 = y1 + h * b2, b3 = -K(t + h) * (y0 + h * a2);
        y0 += h / 6 * (a0 + 2 * a1 + 2 * a2 + a3);
        y1 += h / 6 * (b0 + 2 * b1 + 2 * b2 + b3);
      }
      w[i + 1] = y0;
    }
    return w;
  };
  J.w1 = solve(1.0, 0.0);
  J.w2 = solve(0.0, 1.0);
  if (!target.empty()) {
    // weights: the arc length each point stands for (trapezoid rule)
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d r = Eigen::Vector2d::Zero();
    std::vector<double> wt(n);
    for (size_t i = 0; i < n; ++i) {
      wt[i] = 0.5 * ((i + 1 < n ? J.s[i + 1] : J.s[i]) - (i ? J.s[i - 1] : J.s[i]));
      if (J.s.back() == 0) wt[i] = 1;
      const Eigen::Vector2d phi(J.w1[i], J.w2[i]);
      A += wt[i] * phi * phi.transpose();
      r += wt[i] * phi * target[i];
    }
    const Eigen::Vector2d ab = A.ldlt().solve(r);
    J.a = ab[0];
    J.b = ab[1];
    J.fit.resize(n);
    double err = 0, total = 0;
    for (size_t i = 0; i < n; ++i) {
      J.fit[i] = J.a * J.w1[i] + J.b * J.w2[i];
      err += wt[i] * (J.fit[i] - target[i]) * (J.fit[i] - target[i]);
      total += wt[i];
    }
    J.rmsError = total > 0 ? std::sqrt(err / total) : 0.0;
  }
  return J;
}

}  // namespace geopat
