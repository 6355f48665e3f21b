#include "geopat/panel/panels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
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
  // the core's range (as a mesh's): lengths and their squares stay finite (found by fuzz_panels:
  // points near 1e308, a development of infinite length)
  for (const auto* v : {&centre, &left, &right, &fullLeft, &fullRight})
    for (const Eigen::Vector3d& x : *v)
      if (x.cwiseAbs().maxCoeff() > 1e50) {
        std::ostringstream msg;
        msg << "a panel's points must lie within 1e50 of the origin (got " << x.transpose()
            << "): rescale them (to millimetres or metres)";
        throw InvalidInput(msg.str());
      }
  for (size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i])) throw InvalidInput("a panel's arc lengths s must be finite");
    if (i > 0 && !(s[i] >= s[i - 1])) {
      std::ostringstream msg;
      msg << "a panel's arc lengths s must not decrease (s[" << i - 1 << "] = " << s[i - 1] << ", s[" << i
          << "] = " << s[i] << "): give them in the order of the centre points";
      throw InvalidInput(msg.str());
    }
  }
  bool wide = false;
  for (size_t i = 0; i < n && !wide; ++i) wide = (left[i] - right[i]).norm() > 0;
  if (!wide) throw InvalidInput("a panel's left and right coincide at every ruling: a panel needs a width");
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

std::vector<Panel> trimToBoundary(const SurfaceMesh& mesh, const Panel& p) {
  bool hasBoundary = false;
  for (int v = 0; v < mesh.numVertices() && !hasBoundary; ++v) hasBoundary = mesh.isBoundaryVertex(v);
  if (!hasBoundary || p.centre.size() < 2) return {p};
  const double tol = 1e-9 * mesh.boundingBoxDiagonal() + 1e-6 * mesh.meanEdgeLength();
  const auto& F = mesh.faces();
  auto onBorder = [&](const SurfacePoint& c) {
    bool on = false;
    for (int k = 0; k < 3; ++k)
      if (c.bary[k] < 1e-9) {
        const int edge = (k + 1) % 3;  // the edge opposite corner k
        on = on || mesh.neighbor(c.face, edge) < 0 || mesh.isBoundaryVertex(F(c.face, (k + 1) % 3)) ||
             mesh.isBoundaryVertex(F(c.face, (k + 2) % 3));
      }
    return on;
  };
  // beside the mesh's border: the offset from its closest point c has a part in the face's plane
  // (more than the chord's sagitta there: the exact border lies that much further out)
  auto besideMesh = [&](const V3& q, const SurfacePoint& c) {
    const V3 at = mesh.position(c), d = q - at;
    const V3 n = mesh.faceNormals().row(c.face).transpose();
    const V3 beside = d - d.dot(n) * n;
    double reach = 0;
    if (mesh.hasExactSurface() && beside.norm() > 0) {
      const V3 e = mesh.exactPosition(c) - at;
      reach = std::max(0.0, (e - e.dot(n) * n).dot(beside.normalized()));
    }
    return beside.norm() > tol + 1e-3 * d.norm() + reach;
  };
  // Over the surface unless the closest surface point is on the border and q lies beside it; on
  // an exact surface, q's foot along the exact normal decides (a plank standing off a coarse mesh
  // would otherwise be judged along the facets' normals, off the exact ones by degrees). Inside,
  // the closest point may sit on an edge between two faces and the offset lean between their
  // normals, which says nothing.
  auto over = [&](const V3& q) {
    const SurfacePoint c = mesh.closestPoint(q);
    const ExactSurface* S = mesh.exactSurface(c.face);
    if (!S) return !onBorder(c) || !besideMesh(q, c);
    // on an exact surface, every point over a triangle at the border is looked at: the mesh's
    // facets lean off the surface's normals there, and a point past the border by a millimetre
    // may have its closest mesh point inside
    bool near = onBorder(c);
    for (int k = 0; k < 3 && !near; ++k) near = mesh.isBoundaryVertex(F(c.face, k));
    if (!near) return true;
    // the foot of q on the exact surface (Gauss-Newton from the mesh's closest point, not held to
    // the face's parameter range: the surface is continued past it), then whether the face has it
    Eigen::Vector2d uv = mesh.parameters(c);
    V3 foot = S->point(uv[0], uv[1]);
    for (int it = 0; it < 12; ++it) {
      const Eigen::Matrix3d D = S->firstDerivatives(uv[0], uv[1]);
      Eigen::Matrix<double, 3, 2> J;
      J << D.col(1), D.col(2);
      const Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(J.transpose() * (q - D.col(0)));
      if (!step.allFinite()) break;
      uv += step;
      foot = S->point(uv[0], uv[1]);
      if (step.norm() <= 1e-12 * (1 + uv.norm())) break;
    }
    if (!foot.allFinite() || (q - foot).norm() > 10 * (q - mesh.position(c)).norm() + 0.1 * mesh.meanEdgeLength())
      return !besideMesh(q, c);  // no foot found near the mesh's: the mesh decides
    // the face's own classifier in its parameter plane; a foot on the border (to round-off: the
    // classifier may say either there) is over it
    if (S->contains(uv)) return true;
    const Eigen::Vector2d b = S->projectToBoundary(uv);
    return (S->point(b[0], b[1]) - foot).norm() <= 1e-9 * mesh.boundingBoxDiagonal();
  };

  // The strip as stations: a ruling R -> L each (parameter t from 0 at R to 1 at L), its centre
  // point and arc length; `from` is the index of the panel's ruling it is (-1: put in here).
  struct Station {
    double s;
    V3 C, L, R;
    double angle;
    int from;
    double corner = std::numeric_limits<double>::quiet_NaN();  // t of a border corner on it
  };
  const size_t n0 = p.centre.size();
  auto lerp = [](const Station& a, const Station& b, double u) {
    return Station{a.s + u * (b.s - a.s),
                   a.C + u * (b.C - a.C),
                   a.L + u * (b.L - a.L),
                   a.R + u * (b.R - a.R),
                   a.angle + u * (b.angle - a.angle),
                   -1};
  };
  auto X = [](const Station& a, double t) { return V3(a.R + t * (a.L - a.R)); };
  // Where over(at(u)) changes between u = lo and u = hi (their states differ): the parameter
  // next to it on the side over the surface, to 2^-44 of the interval.
  auto crossing = [&](double lo, double hi, const auto& at) {
    const bool atLo = over(at(lo));
    for (int it = 0; it < 44; ++it) {
      const double mid = 0.5 * (lo + hi);
      (over(at(mid)) == atLo ? lo : hi) = mid;
    }
    return atLo ? lo : hi;
  };
  constexpr int M = 8;  // lines along the strip at t = j / M on which the border's crossings are found
  std::vector<Station> st;
  double width = 0;
  for (size_t i = 0; i < n0; ++i) {
    st.push_back({p.s[i], p.centre[i], p.left[i], p.right[i], i < p.rulingAngle.size() ? p.rulingAngle[i] : 0.0,
                  static_cast<int>(i)});
    width = std::max(width, (p.left[i] - p.right[i]).norm());
  }
  auto overAt = [&](const Station& a) {
    std::array<char, M + 1> o{};
    for (int j = 0; j <= M; ++j) o[j] = over(X(a, double(j) / M));
    return o;
  };
  auto anyOf = [](const std::array<char, M + 1>& o) { return std::find(o.begin(), o.end(), 1) != o.end(); };
  auto allOf = [](const std::array<char, M + 1>& o) { return std::find(o.begin(), o.end(), 0) == o.end(); };
  // 1. Where the strip ends at the border (its end ruling crosses it, or the surface ends just
  // beyond its centre), it goes on as the plane of its last quad, the end ruling moved along the
  // centreline's last direction (developable, and straight on in the development), up to two
  // widths: the corner an oblique border leaves beyond the end ruling is covered, then cut.
  const double step = std::min(0.25 * width, (p.s.back() - p.s.front()) / double(n0 - 1));
  std::vector<Station> head, tail;
  for (const bool front : {true, false}) {
    const Station& e = front ? st.front() : st.back();
    const Station& q = front ? st[1] : st[n0 - 2];
    V3 T = e.C - q.C;
    if (!(T.norm() > 0) || !(step > 0)) continue;
    T.normalize();
    const auto o = overAt(e);
    if (!anyOf(o) || (allOf(o) && over(e.C + 0.25 * step * T))) continue;  // off the surface, or ends inside it
    std::vector<Station>& ext = front ? head : tail;
    const int K = static_cast<int>(std::min(64.0, std::ceil(2.0 * width / step)));  // in double: no int overflow
    for (int k = 1; k <= K; ++k) {
      const V3 d = k * step * T;
      ext.push_back({e.s + (front ? -1 : 1) * k * step, e.C + d, e.L + d, e.R + d, e.angle, -1});
      if (!anyOf(overAt(ext.back()))) break;
    }
  }
  std::vector<Station> all(head.rbegin(), head.rend());
  all.insert(all.end(), st.begin(), st.end());
  all.insert(all.end(), tail.begin(), tail.end());
  // The border's corners (boundary vertices where it turns by more than 30 degrees): a station is
  // put through each one a quad covers, or the cut would run a chord past it (a face's corner
  // under a plank's end was cut off by up to an eighth of the width).
  std::vector<V3> corners;
  for (int v : mesh.boundaryCorners(M_PI / 6)) corners.push_back(mesh.vertices().row(v).transpose());
  // The (u, t) of the point of the quad between stations a and b nearest to x (Gauss-Newton on
  // the bilinear patch), and that point's distance to x.
  auto inQuad = [&](const Station& a, const Station& b, const V3& x) {
    Eigen::Vector2d ut(0.5, 0.5);
    for (int it = 0; it < 8; ++it) {
      const double u = ut[0], t = ut[1];
      const V3 R = a.R + u * (b.R - a.R), L = a.L + u * (b.L - a.L);
      const V3 f = R + t * (L - R) - x;
      Eigen::Matrix<double, 3, 2> J;
      J.col(0) = (b.R - a.R) + t * ((b.L - a.L) - (b.R - a.R));
      J.col(1) = L - R;
      const Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(-J.transpose() * f);
      if (!step.allFinite()) break;
      ut += step;
    }
    return std::make_pair(ut, (X(lerp(a, b, ut[0]), ut[1]) - x).norm());
  };
  // 2. Between two stations, a station wherever one of the lines crosses the border (bisection
  // along the quad between them, which is planar: the development keeps it), and through each
  // corner of the border the quad covers (within a quarter of the width of it: the plank stands
  // off the surface).
  std::vector<std::array<char, M + 1>> o(all.size());
  for (size_t i = 0; i < all.size(); ++i) o[i] = overAt(all[i]);
  std::vector<Station> dense;
  std::vector<std::array<char, M + 1>> denseOver;
  for (size_t i = 0; i < all.size(); ++i) {
    dense.push_back(all[i]), denseOver.push_back(o[i]);
    if (i + 1 == all.size()) break;
    std::vector<double> us;  // where the lines cross the border along the quad
    for (int j = 0; j <= M; ++j) {
      if (o[i][j] == o[i + 1][j]) continue;
      const double t = double(j) / M;
      us.push_back(crossing(0.0, 1.0, [&](double u) { return X(lerp(all[i], all[i + 1], u), t); }));
    }
    // the stations to put in: (u along the quad, the t of a corner on its ruling or NaN), the
    // corners first, a crossing next to one left to it
    std::vector<std::pair<double, double>> at;
    for (const V3& c : corners) {
      const V3 mid = 0.25 * (all[i].L + all[i].R + all[i + 1].L + all[i + 1].R);
      if ((c - mid).norm() > (all[i].C - all[i + 1].C).norm() + 2 * width) continue;
      const auto [ut, dist] = inQuad(all[i], all[i + 1], c);
      if (ut.allFinite() && ut[0] >= 1e-3 && ut[0] <= 1 - 1e-3 && ut[1] >= 0 && ut[1] <= 1 && dist <= 0.25 * width)
        at.emplace_back(ut[0], ut[1]);
    }
    std::sort(us.begin(), us.end());
    for (double u : us) {
      // a crossing within 1e-3 of the quad from a station, a corner or another crossing is left to
      // that station's own cut (found on its ruling below): a sliver quad would unroll badly
      bool near = u < 1e-3 || u > 1 - 1e-3;
      for (const auto& a : at) near = near || std::abs(a.first - u) < 1e-3;
      if (!near) at.emplace_back(u, std::numeric_limits<double>::quiet_NaN());
    }
    std::sort(at.begin(), at.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [u, t] : at) {
      dense.push_back(lerp(all[i], all[i + 1], u)), denseOver.push_back(overAt(dense.back()));
      dense.back().corner = t;
    }
  }
  // 3. On each ruling, the longest run of it over the surface, its ends found by bisection.
  struct Cut {
    double a = 1, b = 0;  // t from a to b is kept; empty when a > b
  };
  std::vector<Cut> cuts(dense.size());
  bool trimmed = !head.empty() || !tail.empty() || dense.size() != all.size();
  for (size_t i = 0; i < dense.size(); ++i) {
    const auto& oi = denseOver[i];
    int bestLo = -1, bestHi = -2;
    for (int j = 0; j <= M;) {
      if (!oi[j]) {
        ++j;
        continue;
      }
      int k = j;
      while (k + 1 <= M && oi[k + 1]) ++k;
      if (k - j > bestHi - bestLo) bestLo = j, bestHi = k;
      j = k + 1;
    }
    if (bestLo < 0) {
      trimmed = true;
      // a ruling through a corner the strip covers may touch the face there only: a ruling of
      // no length at the corner keeps the cut from running a chord past it
      if (std::isfinite(dense[i].corner)) cuts[i].a = cuts[i].b = dense[i].corner;
      continue;
    }
    auto edge = [&](int in, int out) {  // the border between sample `in` (over) and `out` (not)
      return crossing(double(in) / M, double(out) / M, [&](double t) { return X(dense[i], t); });
    };
    cuts[i].a = bestLo > 0 ? edge(bestLo, bestLo - 1) : 0.0;
    cuts[i].b = bestHi < M ? edge(bestHi, bestHi + 1) : 1.0;
    trimmed = trimmed || bestLo > 0 || bestHi < M;
  }
  if (!trimmed) return {p};
  // 4. The pieces: runs of stations with something left on their ruling (a strip that crosses a
  // hole in the surface is two pieces).
  std::vector<int> where(n0, -1);  // each ruling of p: its index in the piece it went to
  std::vector<Panel> out;
  Panel cur;
  auto flush = [&]() {
    if (cur.centre.size() >= 2) {
      for (int c : p.capped)
        if (where[c] >= 0) cur.capped.push_back(where[c]);
      cur.centreOffset = p.centreOffset;
      cur.curve = p.curve;
      fillTwist(cur);
      out.push_back(std::move(cur));
    }
    cur = Panel();
    std::fill(where.begin(), where.end(), -1);
  };
  for (size_t i = 0; i < dense.size(); ++i) {
    if (cuts[i].a > cuts[i].b) {
      flush();
      continue;
    }
    const Station& a = dense[i];
    if (a.from >= 0) where[a.from] = static_cast<int>(cur.centre.size());
    cur.s.push_back(a.s);
    cur.centre.push_back(a.C);
    cur.left.push_back(X(a, cuts[i].b));
    cur.right.push_back(X(a, cuts[i].a));
    cur.fullLeft.push_back(a.L);
    cur.fullRight.push_back(a.R);
    cur.rulingAngle.push_back(a.angle);
  }
  flush();
  return out;
}

}  // namespace geopat
