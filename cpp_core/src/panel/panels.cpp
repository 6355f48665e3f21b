#include "geopat/panel/panels.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"
#include "geopat/geodesic/darboux.h"

namespace geopat {

namespace {

using V3 = Eigen::Vector3d;
using V2 = Eigen::Vector2d;

// Rulings along a curve: centre points, unit directions (towards u), angles to the tangent.
struct Rulings {
  std::vector<double> s;
  std::vector<V3> C, r, u;
  std::vector<double> alpha;
};

V3 projectOnto(const V3& v, const V3& normal) { return v - v.dot(normal) * normal; }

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
    const V3 a = p.left[i], b = p.right[i], c = p.right[i + 1], d = p.left[i + 1];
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

}  // namespace

std::vector<Panel> binormalPanels(const SurfaceMesh& mesh, const MeshCurve& curve, const PanelOptions& o,
                                  std::vector<Eigen::Vector3d>* splitAt) {
  if (!(o.width > 0)) throw InvalidInput("the panel width must be positive");
  if (!(o.minRulingAngle > 0 && o.minRulingAngle < M_PI / 2))
    throw InvalidInput("the smallest ruling angle must be between 0 and 90 degrees");
  const Rulings all = rulingsAlong(mesh, curve, o);
  const size_t n = all.C.size();
  const double sinMin = std::sin(o.minRulingAngle);
  std::vector<Panel> out;
  // runs of rulings at least minRulingAngle away from the tangent; the panel is split where a
  // ruling turns closer (near an inflection of the normal curvature the plank would have to
  // reach far along the curve, off the surface)
  size_t i = 0;
  while (i < n) {
    if (std::sin(all.alpha[i]) < sinMin) {
      if (splitAt) splitAt->push_back(all.C[i]);
      ++i;
      continue;
    }
    size_t j = i;
    while (j < n && std::sin(all.alpha[j]) >= sinMin) ++j;
    if (j - i >= 3) {
      Rulings R;
      R.s.assign(all.s.begin() + i, all.s.begin() + j);
      R.C.assign(all.C.begin() + i, all.C.begin() + j);
      R.r.assign(all.r.begin() + i, all.r.begin() + j);
      R.u.assign(all.u.begin() + i, all.u.begin() + j);
      R.alpha.assign(all.alpha.begin() + i, all.alpha.begin() + j);
      std::vector<double> t, gamma;
      straighten(R, t, gamma);
      Panel p;
      p.s = R.s;
      p.rulingAngle = gamma;
      for (size_t k = 0; k < R.C.size(); ++k) {
        const double sa = std::sin(gamma[k]);
        if (sa < sinMin) p.capped.push_back(static_cast<int>(k));
        const double half = 0.5 * o.width / std::max(sa, sinMin);  // d/2 across the straight centreline
        const V3 c = R.C[k] + t[k] * R.r[k];
        p.centreOffset = std::max(p.centreOffset, std::abs(t[k]));
        p.centre.push_back(c);
        p.left.push_back(c + half * R.r[k]);
        p.right.push_back(c - half * R.r[k]);
      }
      fillTwist(p);
      if (o.trimToBoundary) trimToBoundary(mesh, p);
      if (p.centre.size() >= 2) out.push_back(std::move(p));
    } else if (splitAt) {
      for (size_t k = i; k < j; ++k) splitAt->push_back(all.C[k]);  // too short for a panel
    }
    i = j;
  }
  return out;
}

std::vector<Panel> tangentDevelopablePanels(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves,
                                            const PanelOptions& o) {
  if (curves.size() < 2)
    throw InvalidInput("the tangent-developable method needs a pattern of at least two curves (traced at W/2)");
  std::vector<std::vector<V3>> pts(curves.size());
  for (size_t k = 0; k < curves.size(); ++k) pts[k] = curvePoints(mesh, curves[k], o);
  const double sinMin = std::sin(o.minRulingAngle);
  std::vector<Panel> out;
  for (size_t k = 0; k < curves.size(); k += 2) {
    const size_t firstPanel = out.size();
    const Rulings R = rulingsAlong(mesh, curves[k], o);
    const size_t n = R.C.size(), mid = n / 2;
    // which neighbour is on the left (u side), which on the right
    const std::vector<V3>* leftN = nullptr;
    const std::vector<V3>* rightN = nullptr;
    for (int j : {static_cast<int>(k) - 1, static_cast<int>(k) + 1}) {
      if (j < 0 || j >= static_cast<int>(curves.size())) continue;
      const auto cp = closestOnLine(R.C[mid], R.u[mid], pts[j], -1e300, 1e300);
      (cp.first > 0 ? leftN : rightN) = &pts[j];
    }
    const double reach = 4 * (o.width > 0 ? o.width : 1.0) / sinMin;  // farthest trim looked for
    // Algorithm 5, step 2: rulings within minRulingAngle of the tangent are dropped; the strip is
    // split there, so that every piece stays a strip of planar quads
    Panel p;
    auto flush = [&]() {
      if (p.centre.size() >= 2) {
        fillTwist(p);
        if (o.trimToBoundary) trimToBoundary(mesh, p);
        if (p.centre.size() >= 2) out.push_back(std::move(p));
      }
      p = Panel();
    };
    for (size_t i = 0; i < n; ++i) {
      if (std::sin(R.alpha[i]) < sinMin) {
        flush();
        continue;
      }
      double tl =
          leftN ? closestOnLine(R.C[i], R.r[i], *leftN, 0, reach).first : std::numeric_limits<double>::quiet_NaN();
      double tr =
          rightN ? -closestOnLine(R.C[i], -R.r[i], *rightN, 0, reach).first : std::numeric_limits<double>::quiet_NaN();
      if (std::isnan(tl)) tl = std::isnan(tr) ? 0.25 * o.width / std::sin(R.alpha[i]) : -tr;  // a border panel: mirror
      if (std::isnan(tr)) tr = -tl;
      p.s.push_back(R.s[i]);
      p.centre.push_back(R.C[i]);
      p.rulingAngle.push_back(R.alpha[i]);
      p.left.push_back(R.C[i] + tl * R.r[i]);
      p.right.push_back(R.C[i] + tr * R.r[i]);
    }
    flush();
    for (size_t i = firstPanel; i < out.size(); ++i) out[i].curve = static_cast<int>(k);
  }
  return out;
}

PanelSet binormalPanels(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves, const PanelOptions& options) {
  PanelSet set;
  for (size_t k = 0; k < curves.size(); ++k)
    for (Panel& p : binormalPanels(mesh, curves[k], options, &set.splits)) {
      p.curve = static_cast<int>(k);
      set.panels.push_back(std::move(p));
    }
  return set;
}

Panel makePanel(std::vector<Eigen::Vector3d> centre, std::vector<Eigen::Vector3d> left,
                std::vector<Eigen::Vector3d> right, std::vector<double> s, std::vector<Eigen::Vector3d> fullLeft,
                std::vector<Eigen::Vector3d> fullRight) {
  const size_t n = centre.size();
  if (n < 2) throw InvalidInput("a panel needs at least two rulings (got " + std::to_string(n) + ")");
  if (left.size() != n || right.size() != n)
    throw InvalidInput("a panel's centre, left and right need the same number of rows (got " + std::to_string(n) +
                       ", " + std::to_string(left.size()) + ", " + std::to_string(right.size()) + ")");
  if (fullLeft.size() != fullRight.size() || (!fullLeft.empty() && fullLeft.size() != n))
    throw InvalidInput("a panel's full_left and full_right need one row per centre point (or none)");
  if (!s.empty() && s.size() != n) throw InvalidInput("a panel's s needs one arc length per centre point");
  for (const auto* v : {&centre, &left, &right, &fullLeft, &fullRight})
    for (const Eigen::Vector3d& x : *v)
      if (!x.allFinite()) throw InvalidInput("a panel's points must be finite");
  for (double x : s)
    if (!std::isfinite(x)) throw InvalidInput("a panel's arc lengths s must be finite");
  Panel p;
  if (s.empty()) {
    s.assign(n, 0.0);
    for (size_t i = 1; i < n; ++i) s[i] = s[i - 1] + (centre[i] - centre[i - 1]).norm();
  }
  p.s = std::move(s);
  p.rulingAngle.resize(n);
  for (size_t i = 0; i < n; ++i) {  // the angle of each ruling to the centreline's chord there
    const Eigen::Vector3d T = centre[std::min(i + 1, n - 1)] - centre[i > 0 ? i - 1 : 0], r = left[i] - right[i];
    const double c = std::abs(T.dot(r)) / std::max(T.norm() * r.norm(), 1e-300);
    p.rulingAngle[i] = std::acos(std::min(1.0, c));
  }
  p.centre = std::move(centre), p.left = std::move(left), p.right = std::move(right);
  p.fullLeft = std::move(fullLeft), p.fullRight = std::move(fullRight);
  return p;
}

int trimToBoundary(const SurfaceMesh& mesh, Panel& p) {
  bool hasBoundary = false;
  for (int v = 0; v < mesh.numVertices() && !hasBoundary; ++v) hasBoundary = mesh.isBoundaryVertex(v);
  if (!hasBoundary || p.centre.empty()) return 0;
  const double tol = 1e-9 * mesh.boundingBoxDiagonal() + 1e-6 * mesh.meanEdgeLength();
  // over the surface unless the closest surface point is on the border and q lies beside it (its
  // offset has a part in the face's plane); inside, the closest point may sit on an edge between
  // two faces and the offset lean between their normals, which says nothing
  const auto& F = mesh.faces();
  auto over = [&](const V3& q) {
    const SurfacePoint c = mesh.closestPoint(q);
    bool onBorder = false;
    for (int k = 0; k < 3; ++k)
      if (c.bary[k] < 1e-9) {
        const int edge = (k + 1) % 3;  // the edge opposite corner k
        onBorder = onBorder || mesh.neighbor(c.face, edge) < 0 || mesh.isBoundaryVertex(F(c.face, (k + 1) % 3)) ||
                   mesh.isBoundaryVertex(F(c.face, (k + 2) % 3));
      }
    if (!onBorder) return true;
    const V3 d = q - mesh.position(c);
    const V3 n = mesh.faceNormals().row(c.face).transpose();
    return (d - d.dot(n) * n).norm() <= tol + 1e-3 * d.norm();
  };
  int cut = 0;
  Panel out;
  out.capped = p.capped;
  out.centreOffset = p.centreOffset;
  for (size_t i = 0; i < p.centre.size(); ++i) {
    const V3& C = p.centre[i];
    if (!over(C)) {  // the centreline has left the surface here: the ruling goes
      ++cut;
      continue;
    }
    V3 ends[2] = {p.left[i], p.right[i]};
    bool any = false;
    for (V3& E : ends) {
      if (over(E)) {
        any = true;
        continue;
      }
      // the last point over the surface between C and E: coarse steps, then bisection
      double lo = 0, hi = 1;
      for (int k = 1; k <= 8; ++k) {
        const double t = k / 8.0;
        if (over(C + t * (E - C)))
          lo = t;
        else {
          hi = t;
          break;
        }
      }
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        (over(C + mid * (E - C)) ? lo : hi) = mid;
      }
      E = C + lo * (E - C);
      any = any || lo > 0;
      ++cut;
    }
    if (!any && (ends[0] - C).norm() <= tol && (ends[1] - C).norm() <= tol) continue;  // nothing left
    out.s.push_back(p.s[i]);
    out.centre.push_back(C);
    out.left.push_back(ends[0]);
    out.right.push_back(ends[1]);
    out.fullLeft.push_back(p.left[i]);
    out.fullRight.push_back(p.right[i]);
    if (i < p.rulingAngle.size()) out.rulingAngle.push_back(p.rulingAngle[i]);
  }
  fillTwist(out);
  if (cut == 0) out.fullLeft.clear(), out.fullRight.clear();
  p = std::move(out);
  return cut;
}

FlatPanel unroll(const Panel& p) {
  const size_t n = p.centre.size();
  if (n < 2 || p.left.size() != n || p.right.size() != n) throw InvalidInput("a panel needs at least two rulings");
  FlatPanel f;
  f.centre.resize(n), f.left.resize(n), f.right.resize(n);
  double worstEdge = 0;
  auto d3 = [](const V3& a, const V3& b) { return (a - b).norm(); };
  // the strip's normal on each quad (centreline x ruling: the development's +z)
  std::vector<V3> N(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    const V3 r = (p.left[i] - p.right[i]) + (p.left[i + 1] - p.right[i + 1]);
    N[i] = (p.centre[i + 1] - p.centre[i]).cross(r).normalized();
  }
  // the third corner x of a triangle from its placed corners a, b: at its 3D distances, on the
  // side of a-b that the 3D triangle's orientation about the strip normal gives
  auto place = [&](const V2& a2, const V2& b2, const V3& a3, const V3& b3, const V3& x3, const V3& nrm) {
    const V2 ab = b2 - a2;
    const double L = ab.norm(), da = d3(x3, a3), db = d3(x3, b3);
    if (!(L > 0)) return a2;
    const double x = (da * da - db * db + L * L) / (2 * L);
    const double h = std::sqrt(std::max(0.0, da * da - x * x));
    const V2 ex = ab / L, ey(-ex.y(), ex.x());
    const double side = (b3 - a3).cross(x3 - a3).dot(nrm);
    return V2(a2 + x * ex + (side >= 0 ? h : -h) * ey);
  };
  f.centre[0] = V2(0, 0);
  f.centre[1] = V2(d3(p.centre[1], p.centre[0]), 0);
  f.left[0] = place(f.centre[0], f.centre[1], p.centre[0], p.centre[1], p.left[0], N[0]);
  f.right[0] = place(f.centre[0], f.centre[1], p.centre[0], p.centre[1], p.right[0], N[0]);
  for (size_t i = 0; i + 1 < n; ++i) {
    // left: (C_{i+1}, L_{i+1}, L_i); right: (C_{i+1}, R_i, R_{i+1})
    f.left[i + 1] = place(f.centre[i + 1], f.left[i], p.centre[i + 1], p.left[i], p.left[i + 1], N[i]);
    f.right[i + 1] = place(f.centre[i + 1], f.right[i], p.centre[i + 1], p.right[i], p.right[i + 1], N[i]);
    if (i + 2 < n) {
      // (C_{i+1}, C_{i+2}, L_{i+1}) on the left, or on the right when the left ruling has no
      // length there (a ruling cut at the border)
      if (d3(p.left[i + 1], p.centre[i + 1]) >= d3(p.right[i + 1], p.centre[i + 1]))
        f.centre[i + 2] =
            place(f.centre[i + 1], f.left[i + 1], p.centre[i + 1], p.left[i + 1], p.centre[i + 2], N[i + 1]);
      else
        f.centre[i + 2] =
            place(f.centre[i + 1], f.right[i + 1], p.centre[i + 1], p.right[i + 1], p.centre[i + 2], N[i + 1]);
    }
  }
  // every edge of the triangulation, the closing ones included (flat strips keep them all)
  auto edge = [&](const V2& a2, const V2& b2, const V3& a3, const V3& b3) {
    const double l3 = d3(a3, b3);
    if (l3 > 0) worstEdge = std::max(worstEdge, std::abs((a2 - b2).norm() - l3) / l3);
  };
  for (size_t i = 0; i < n; ++i) {
    edge(f.left[i], f.centre[i], p.left[i], p.centre[i]);
    edge(f.right[i], f.centre[i], p.right[i], p.centre[i]);
    if (i + 1 < n) {
      edge(f.centre[i], f.centre[i + 1], p.centre[i], p.centre[i + 1]);
      edge(f.left[i], f.left[i + 1], p.left[i], p.left[i + 1]);
      edge(f.right[i], f.right[i + 1], p.right[i], p.right[i + 1]);
      edge(f.centre[i + 1], f.left[i], p.centre[i + 1], p.left[i]);
      edge(f.centre[i + 1], f.right[i], p.centre[i + 1], p.right[i]);
    }
  }
  f.lengthError = worstEdge;
  for (size_t i = 0; i + 1 < n; ++i) f.length += (f.centre[i + 1] - f.centre[i]).norm();
  const V2 a = f.centre.front(), ch = f.centre.back() - a;
  double dev = 0;
  for (const V2& c : f.centre) dev = std::max(dev, std::abs(ch.x() * (c - a).y() - ch.y() * (c - a).x()) / ch.norm());
  f.centrelineDeviation = f.length > 0 ? dev / f.length : 0;
  f.minWidth = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {  // across the developed centreline
    const V2 dir = (f.centre[std::min(i + 1, n - 1)] - f.centre[i > 0 ? i - 1 : 0]).normalized();
    const V2 lr = f.left[i] - f.right[i];
    const double w = std::abs(dir.x() * lr.y() - dir.y() * lr.x());
    f.minWidth = std::min(f.minWidth, w), f.maxWidth = std::max(f.maxWidth, w);
  }
  f.gaussianCurvature = stripGaussianCurvature(p);
  return f;
}

double stripGaussianCurvature(const Panel& p) {
  double worst = 0;
  for (size_t i = 1; i + 1 < p.centre.size(); ++i) {
    const V3 &C = p.centre[i], &Cp = p.centre[i - 1], &Cn = p.centre[i + 1];
    const double sum = angleAt(C, Cp, p.left[i - 1]) + angleAt(C, p.left[i - 1], p.left[i]) +     // quad i-1, left
                       angleAt(C, Cp, p.right[i - 1]) + angleAt(C, p.right[i - 1], p.right[i]) +  // quad i-1, right
                       angleAt(C, p.left[i], Cn) + angleAt(C, p.right[i], Cn);                    // quad i
    worst = std::max(worst, std::abs(2 * M_PI - sum));
  }
  return worst;
}

PanelGap measureGap(const Panel& a, const Panel& b) {
  if (a.centre.size() < 2 || b.centre.size() < 2) throw InvalidInput("a panel needs at least two rulings");
  auto meanDist = [](const std::vector<V3>& from, const std::vector<V3>& to) {
    double s = 0;
    for (const V3& x : from) {
      double best = std::numeric_limits<double>::infinity();
      for (const V3& y : to) best = std::min(best, (x - y).squaredNorm());
      s += std::sqrt(best);
    }
    return s / from.size();
  };
  const bool aLeft = meanDist(a.left, b.centre) < meanDist(a.right, b.centre);
  const bool bLeft = meanDist(b.left, a.centre) < meanDist(b.right, a.centre);
  const std::vector<V3>& A = aLeft ? a.left : a.right;
  const std::vector<V3>& B = bLeft ? b.left : b.right;
  // ruling ends cut at the surface's border face no neighbour there: leave them out
  auto trimmed = [](const Panel& p, bool left, size_t i) {
    const std::vector<V3>& full = left ? p.fullLeft : p.fullRight;
    const std::vector<V3>& end = left ? p.left : p.right;
    return !full.empty() && (full[i] - end[i]).norm() > 1e-9 * (1 + full[i].norm());
  };
  PanelGap g;
  for (size_t i = 0; i < A.size(); ++i) {
    if (trimmed(a, aLeft, i)) continue;
    // closest point of b's facing boundary polyline; none beyond b's ends (no neighbour there)
    V3 best = B[0];
    double bd = std::numeric_limits<double>::infinity();
    bool atEnd = false;
    for (size_t k = 0; k + 1 < B.size(); ++k) {
      const V3 w = B[k + 1] - B[k];
      const double raw = w.squaredNorm() > 0 ? (A[i] - B[k]).dot(w) / w.squaredNorm() : 0.0;
      const double t = std::clamp(raw, 0.0, 1.0);
      const V3 q = B[k] + t * w;
      if ((q - A[i]).norm() < bd) {
        bd = (q - A[i]).norm(), best = q;
        atEnd =
            (k == 0 && raw < 0) || (k + 2 == B.size() && raw > 1) || trimmed(b, bLeft, k) || trimmed(b, bLeft, k + 1);
      }
    }
    if (atEnd) continue;
    const V3 outward = (A[i] - a.centre[i]).normalized();
    const double signedWidth = (best - A[i]).dot(outward) >= 0 ? bd : -bd;
    const double ds = 0.5 * ((i + 1 < A.size() ? a.s[i + 1] - a.s[i] : 0) + (i > 0 ? a.s[i] - a.s[i - 1] : 0));
    if (signedWidth > 0) {
      g.gapArea += signedWidth * ds;
      if (signedWidth > g.maxGap) g.maxGap = signedWidth, g.where = A[i];
    } else {
      g.overlapArea += -signedWidth * ds;
      g.maxOverlap = std::max(g.maxOverlap, -signedWidth);
    }
  }
  return g;
}

SurfaceDeviation distanceToSurface(const SurfaceMesh& mesh, const Panel& p) {
  SurfaceDeviation d;
  int n = 0;
  for (size_t i = 0; i < p.centre.size(); ++i)
    for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      const V3 x =
          t < 0 ? V3(p.centre[i] + (-t) * (p.right[i] - p.centre[i])) : V3(p.centre[i] + t * (p.left[i] - p.centre[i]));
      // offset along the surface normal at the closest point: a panel reaching past the
      // surface's border overhangs it, it does not stand off it
      const SurfacePoint q = mesh.closestPoint(x);
      const double dist = std::abs((x - mesh.position(q)).dot(mesh.faceNormals().row(q.face).transpose()));
      d.mean += dist, ++n;
      if (dist > d.max) d.max = dist, d.where = x;
    }
  if (n) d.mean /= n;
  return d;
}

}  // namespace geopat
