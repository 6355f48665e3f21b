#include "geopat/panel/panels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"

#include "strips.h"

namespace geopat {

using namespace strip;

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
  // the parameter of the last point over the surface on a ruling P -> Q (P over it): coarse steps (a
  // ruling may leave the surface and come back), then bisection
  auto lastOver = [&](const V3& P, const V3& Q) {
    double lo = 0, hi = 1;
    for (int k = 1; k <= 8; ++k) {
      const double t = k / 8.0;
      if (over(P + t * (Q - P)))
        lo = t;
      else {
        hi = t;
        break;
      }
    }
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (over(P + mid * (Q - P)) ? lo : hi) = mid;
    }
    return lo;
  };
  // Where the centreline leaves the surface between two stations, a station is put on the border
  // (bisection along the chord between them; its ruling interpolated between theirs, so it lies in
  // their planar quad and the development keeps it): the plank's end reaches the border instead
  // of stopping at the last station inside, up to a ruling spacing short of it.
  const size_t n0 = p.centre.size();
  std::vector<char> inside(n0);
  for (size_t i = 0; i < n0; ++i) inside[i] = over(p.centre[i]);
  struct Station {
    double s;
    V3 C, L, R;
    double angle;
  };
  std::vector<Station> stations;
  auto at = [&](size_t i) {
    return Station{p.s[i], p.centre[i], p.left[i], p.right[i], i < p.rulingAngle.size() ? p.rulingAngle[i] : 0.0};
  };
  for (size_t i = 0; i < n0; ++i) {
    if (inside[i]) stations.push_back(at(i));
    if (i + 1 < n0 && inside[i] != inside[i + 1]) {
      const Station a = at(i), b = at(i + 1);
      double lo = 0, hi = 1;  // lo: on a's side of the border (one crossing between two stations)
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (over(a.C + mid * (b.C - a.C)) == bool(inside[i]) ? lo : hi) = mid;
      }
      const double t = inside[i] ? lo : hi;  // the point just inside
      auto lerp = [t](const V3& x, const V3& y) { return V3(x + t * (y - x)); };
      stations.push_back(Station{a.s + t * (b.s - a.s), lerp(a.C, b.C), lerp(a.L, b.L), lerp(a.R, b.R),
                                 a.angle + t * (b.angle - a.angle)});
    }
  }
  int cut = static_cast<int>(std::count(inside.begin(), inside.end(), 0));
  Panel out;
  out.capped = p.capped;
  out.centreOffset = p.centreOffset;
  for (const Station& st : stations) {
    const V3& C = st.C;
    if (!over(C)) continue;  // (a border station a bisection left a hair outside)
    V3 ends[2] = {st.L, st.R};
    bool any = false;
    for (V3& E : ends) {
      if (over(E)) {
        any = true;
        continue;
      }
      const double lo = lastOver(C, E);
      E = C + lo * (E - C);
      any = any || lo > 0;
      ++cut;
    }
    if (!any && (ends[0] - C).norm() <= tol && (ends[1] - C).norm() <= tol) continue;  // nothing left
    out.s.push_back(st.s);
    out.centre.push_back(C);
    out.left.push_back(ends[0]);
    out.right.push_back(ends[1]);
    out.fullLeft.push_back(st.L);
    out.fullRight.push_back(st.R);
    if (!p.rulingAngle.empty()) out.rulingAngle.push_back(st.angle);
  }
  fillTwist(out);
  if (cut == 0) out.fullLeft.clear(), out.fullRight.clear();
  p = std::move(out);
  return cut;
}

}  // namespace geopat
