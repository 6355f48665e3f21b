#include "strips.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"
#include "geopat/geodesic/darboux.h"

namespace geopat::strip {
namespace {

V3 projectOnto(const V3& v, const V3& normal) { return v - v.dot(normal) * normal; }

}  // namespace

void checkOptions(const PanelOptions& o) {
  requirePositive(o.width, "width", ": the panel width, in the mesh's units");
  requireAngle(o.minRulingAngle, 0, M_PI / 2, false, "the smallest ruling angle min_ruling_angle");
  requireRange(o.spacing, 0.0, std::numeric_limits<double>::infinity(), "spacing",
               ": the rulings' arc-length spacing (0: twice the mean edge length)");
}

// The tangent-plane envelope along the curve's polyline, as a strip of planar quads: the quad of
// segment i lies in the plane through it whose normal is the surface normal at its middle (made
// perpendicular to it), and ruling i is where the planes of segments i-1 and i meet (the discrete
// n x n', the Darboux direction kappa_n u - tau_g T; along a geodesic, tau T + kappa B). The end
// rulings repeat their neighbours.
Rulings rulingsAlong(const SurfaceMesh& mesh, const MeshCurve& curve, const PanelOptions& o) {
  if (curve.points.size() < 2) throw InvalidInput("a panel needs a curve of at least two points");
  DarbouxOptions d;
  d.exact = o.exact;
  d.spacing = o.spacing > 0 ? o.spacing : 2 * mesh.meanEdgeLength();
  const DarbouxFrame fr = darbouxFrame(mesh, curve.points, d);
  const size_t n = fr.points.size();
  if (n < 3) throw InvalidInput("the curve is too short for a panel: it needs at least three ruling stations");
  Rulings R;
  R.s = fr.s;
  R.C = fr.points;
  R.u = fr.u;
  std::vector<V3> e(n - 1), N(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    e[i] = (R.C[i + 1] - R.C[i]).normalized();
    const V3 nm = fr.n[i] + fr.n[i + 1];
    N[i] = projectOnto(nm, e[i]).normalized();
  }
  R.r.resize(n);
  for (size_t i = 0; i < n; ++i) {
    V3 r;
    if (i == 0 || i + 1 == n) {
      continue;  // the end rulings repeat their neighbours (below): their quads stay planar
    } else {
      r = N[i - 1].cross(N[i]);
      // nearly coplanar planes (a flat stretch): the line is ill-defined, take the surface's
      // direction across the curve within the plane before
      if (r.norm() < 1e-9) r = projectOnto(fr.u[i], N[i - 1]);
    }
    if (r.dot(fr.u[i]) < 0) r = -r;
    R.r[i] = r.normalized();
  }
  R.r[0] = R.r[1];
  R.r[n - 1] = R.r[n - 2];
  R.alpha.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const V3& t = e[std::min(i, n - 2)];
    R.alpha[i] = std::acos(std::min(1.0, std::abs(R.r[i].dot(t))));
  }
  return R;
}

// Where a ruling meets the straight line in the development of the quad strip: the strip's
// geodesic nearest to the curve. Returns per ruling the offset t along r (centre = C + t r) and
// the angle between the ruling and that line.
void straighten(const Rulings& R, std::vector<double>& t, std::vector<double>& gamma) {
  const size_t n = R.C.size();
  // unfold the quads: 2D centre points and ruling directions
  std::vector<V2> c(n), rho(n);
  auto ang = [](const V3& a, const V3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); };
  double heading = 0;  // direction of segment i in the plane
  c[0] = V2(0, 0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const V3 e = R.C[i + 1] - R.C[i];
    if (i > 0) {
      // turning at C_i: angle(e_{i-1}, r_i) in quad i-1 minus angle(e_i, r_i) in quad i
      heading += ang(R.C[i] - R.C[i - 1], R.r[i]) - ang(e, R.r[i]);
    }
    c[i + 1] = c[i] + e.norm() * V2(std::cos(heading), std::sin(heading));
    const double b = ang(e, R.r[i]);
    rho[i] = V2(std::cos(heading + b), std::sin(heading + b));
  }
  {
    const double a = ang(R.C[n - 1] - R.C[n - 2], R.r[n - 1]);
    rho[n - 1] = V2(std::cos(heading + a), std::sin(heading + a));
  }
  // the straight line: least squares through the developed centre points
  V2 mean = V2::Zero();
  for (const V2& q : c) mean += q;
  mean /= static_cast<double>(n);
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for (const V2& q : c) S += (q - mean) * (q - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  const V2 dir = es.eigenvectors().col(1);
  t.resize(n), gamma.resize(n);
  for (size_t i = 0; i < n; ++i) {
    // c_i + t rho_i on the line mean + s dir: cross(dir, c_i + t rho_i - mean) = 0
    const double cr = dir.x() * rho[i].y() - dir.y() * rho[i].x();
    const V2 w = c[i] - mean;
    t[i] = std::abs(cr) > 1e-12 ? -(dir.x() * w.y() - dir.y() * w.x()) / cr : 0.0;
    gamma[i] = std::asin(std::min(1.0, std::abs(cr)));
  }
}

Panel wholeStrip(const Panel& p) {
  Panel full = p;
  if (!p.fullLeft.empty()) {
    full.left = p.fullLeft, full.right = p.fullRight;
    full.fullLeft.clear(), full.fullRight.clear();
  }
  return full;
}

void fillTwist(Panel& p) {
  p.maxTwist = 0;
  p.regression.clear();
  for (size_t i = 0; i + 1 < p.centre.size(); ++i) {
    // consecutive rulings that cross inside the panel: its edge of regression runs through it
    {
      const V3 r1 = p.left[i] - p.right[i], r2 = p.left[i + 1] - p.right[i + 1];
      const V3 w = p.right[i] - p.right[i + 1];
      const double A = r1.dot(r1), B = r1.dot(r2), Cc = r2.dot(r2), D = r1.dot(w), E = r2.dot(w);
      const double den = A * Cc - B * B;
      if (den > 1e-12 * A * Cc) {
        const double a = (B * E - Cc * D) / den, b = (A * E - B * D) / den;  // on each ruling, 0..1 from right to left
        const double gapBetween = (w + a * r1 - b * r2).norm();
        if (a > 0 && a < 1 && b > 0 && b < 1 && gapBetween < 1e-6 * std::sqrt(A))
          p.regression.push_back(static_cast<int>(i));
      }
    }
    // the twist of the whole quads (a border cut may leave a ruling a point, spanning no plane)
    const auto& L = p.fullLeft.empty() ? p.left : p.fullLeft;
    const auto& R = p.fullRight.empty() ? p.right : p.fullRight;
    const V3 a = L[i], b = R[i], c = R[i + 1], d = L[i + 1];
    const V3 nrm = (b - a).cross(c - a);
    if (!(nrm.norm() > 0)) continue;
    const double diag = std::max((c - a).norm(), (d - b).norm());
    p.maxTwist = std::max(p.maxTwist, std::abs((d - a).dot(nrm.normalized())) / diag);
  }
}

// Closest parameter t on the line c + t r to a polyline, within [tMin, tMax]; its distance.
std::pair<double, double> closestOnLine(const V3& c, const V3& r, const std::vector<V3>& poly, double tMin,
                                        double tMax) {
  double bestT = std::numeric_limits<double>::quiet_NaN(), bestD = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < poly.size(); ++k) {
    const V3 a = poly[k], b = poly[k + 1], w = b - a;
    // minimise |c + t r - a - s w| over t in [tMin, tMax], s in [0, 1]
    const double A = r.dot(r), B = r.dot(w), Cc = w.dot(w);
    const V3 q = c - a;
    const double Dd = r.dot(q), E = w.dot(q);
    const double den = A * Cc - B * B;
    double s = den > 1e-14 * A * Cc ? (A * E - B * Dd) / den : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    double t = std::clamp((B * s - Dd) / A, tMin, tMax);
    s = Cc > 0 ? std::clamp((t * B + E) / Cc, 0.0, 1.0) : 0.0;
    t = std::clamp((B * s - Dd) / A, tMin, tMax);
    const double dist = (c + t * r - a - s * w).norm();
    if (dist < bestD) bestD = dist, bestT = t;
  }
  return {bestT, bestD};
}

std::vector<V3> curvePoints(const SurfaceMesh& mesh, const MeshCurve& c, const PanelOptions& o) {
  DarbouxOptions d;
  d.exact = o.exact;
  return darbouxFrame(mesh, c.points, d).points;
}

double angleAt(const V3& at, const V3& a, const V3& b) {
  const V3 x = a - at, y = b - at;
  return std::atan2(x.cross(y).norm(), x.dot(y));
}

}  // namespace geopat::strip
