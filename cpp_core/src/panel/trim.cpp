// A panel cut where it leaves the surface over its border (trimToBoundary), in four phases:
// 1. the strip's ends carried on past the border as the planes of their last quads;
// 2. stations put in where the lines along the strip cross the border, and through the border's
//    corners the strip covers;
// 3. on each ruling, the longest run of it over the surface;
// 4. the pieces: runs of stations with something left on their ruling.
// Whether a point is over the surface is judged on the exact CAD surface and its own trimming
// curves where the mesh has one (BorderJudge).
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "geopat/panel/panels.h"
#include "strips.h"

namespace geopat {

using namespace strip;

namespace {

// Whether a point lies over the surface, or beside it past its border.
class BorderJudge {
 public:
  explicit BorderJudge(const SurfaceMesh& mesh)
      : mesh_(mesh), F_(mesh.faces()), tol_(1e-9 * mesh.boundingBoxDiagonal() + 1e-6 * mesh.meanEdgeLength()) {}

  // Over the surface unless the closest surface point is on the border and q lies beside it; on
  // an exact surface, q's foot along the exact normal decides (a plank standing off a coarse mesh
  // would otherwise be judged along the facets' normals, off the exact ones by degrees). Inside,
  // the closest point may sit on an edge between two faces and the offset lean between their
  // normals, which says nothing.
  bool over(const V3& q) const {
    const SurfacePoint c = mesh_.closestPoint(q);
    const ExactSurface* S = mesh_.exactSurface(c.face);
    if (!S) return !onBorder(c) || !besideMesh(q, c);
    // on an exact surface, every point over a triangle at the border is looked at: the mesh's
    // facets lean off the surface's normals there, and a point past the border by a millimetre
    // may have its closest mesh point inside
    bool near = onBorder(c);
    for (int k = 0; k < 3 && !near; ++k) near = mesh_.isBoundaryVertex(F_(c.face, k));
    if (!near) return true;
    // the foot of q on the exact surface (Gauss-Newton from the mesh's closest point, not held to
    // the face's parameter range: the surface is continued past it), then whether the face has it
    Eigen::Vector2d uv = mesh_.parameters(c);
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
    if (!foot.allFinite() || (q - foot).norm() > 10 * (q - mesh_.position(c)).norm() + 0.1 * mesh_.meanEdgeLength())
      return !besideMesh(q, c);  // no foot found near the mesh's: the mesh decides
    // the face's own classifier in its parameter plane; a foot on the border (to round-off: the
    // classifier may say either there) is over it
    if (S->contains(uv)) return true;
    const Eigen::Vector2d b = S->projectToBoundary(uv);
    return (S->point(b[0], b[1]) - foot).norm() <= 1e-9 * mesh_.boundingBoxDiagonal();
  }

 private:
  bool onBorder(const SurfacePoint& c) const {
    bool on = false;
    for (int k = 0; k < 3; ++k)
      if (c.bary[k] < 1e-9) {
        const int edge = (k + 1) % 3;  // the edge opposite corner k
        on = on || mesh_.neighbor(c.face, edge) < 0 || mesh_.isBoundaryVertex(F_(c.face, (k + 1) % 3)) ||
             mesh_.isBoundaryVertex(F_(c.face, (k + 2) % 3));
      }
    return on;
  }

  // beside the mesh's border: the offset from its closest point c has a part in the face's plane
  // (more than the chord's sagitta there: the exact border lies that much further out)
  bool besideMesh(const V3& q, const SurfacePoint& c) const {
    const V3 at = mesh_.position(c), d = q - at;
    const V3 n = mesh_.faceNormals().row(c.face).transpose();
    const V3 beside = d - d.dot(n) * n;
    double reach = 0;
    if (mesh_.hasExactSurface() && beside.norm() > 0) {
      const V3 e = mesh_.exactPosition(c) - at;
      reach = std::max(0.0, (e - e.dot(n) * n).dot(beside.normalized()));
    }
    return beside.norm() > tol_ + 1e-3 * d.norm() + reach;
  }

  const SurfaceMesh& mesh_;
  const Eigen::MatrixX3i& F_;
  double tol_;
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

Station lerp(const Station& a, const Station& b, double u) {
  return Station{a.s + u * (b.s - a.s), a.C + u * (b.C - a.C), a.L + u * (b.L - a.L), a.R + u * (b.R - a.R),
                 a.angle + u * (b.angle - a.angle), -1};
}

V3 X(const Station& a, double t) { return V3(a.R + t * (a.L - a.R)); }

// Where judge.over(at(u)) changes between u = lo and u = hi (their states differ): the parameter
// next to it on the side over the surface, to 2^-44 of the interval.
template <class At>
double crossing(const BorderJudge& judge, double lo, double hi, const At& at) {
  const bool atLo = judge.over(at(lo));
  for (int it = 0; it < 44; ++it) {
    const double mid = 0.5 * (lo + hi);
    (judge.over(at(mid)) == atLo ? lo : hi) = mid;
  }
  return atLo ? lo : hi;
}

constexpr int M = 8;  // lines along the strip at t = j / M on which the border's crossings are found
using Over = std::array<char, M + 1>;

Over overAt(const BorderJudge& judge, const Station& a) {
  Over o{};
  for (int j = 0; j <= M; ++j) o[j] = judge.over(X(a, double(j) / M));
  return o;
}
bool anyOf(const Over& o) { return std::find(o.begin(), o.end(), 1) != o.end(); }
bool allOf(const Over& o) { return std::find(o.begin(), o.end(), 0) == o.end(); }

// The panel's rulings as stations; `width`: the widest ruling.
std::vector<Station> stations(const Panel& p, double& width) {
  std::vector<Station> st;
  width = 0;
  for (size_t i = 0; i < p.centre.size(); ++i) {
    st.push_back({p.s[i], p.centre[i], p.left[i], p.right[i], i < p.rulingAngle.size() ? p.rulingAngle[i] : 0.0,
                  static_cast<int>(i)});
    width = std::max(width, (p.left[i] - p.right[i]).norm());
  }
  return st;
}

// Phase 1. Where the strip ends at the border (its end ruling crosses it, or the surface ends just
// beyond its centre), it goes on as the plane of its last quad, the end ruling moved along the
// centreline's last direction (developable, and straight on in the development), up to two
// widths: the corner an oblique border leaves beyond the end ruling is covered, then cut. The
// stations put on at the front (nearest the strip first) and at the back.
std::pair<std::vector<Station>, std::vector<Station>> carriedOn(const BorderJudge& judge, const Panel& p,
                                                                const std::vector<Station>& st, double width) {
  const size_t n0 = st.size();
  const double step = std::min(0.25 * width, (p.s.back() - p.s.front()) / double(n0 - 1));
  std::vector<Station> head, tail;
  for (const bool front : {true, false}) {
    const Station& e = front ? st.front() : st.back();
    const Station& q = front ? st[1] : st[n0 - 2];
    V3 T = e.C - q.C;
    if (!(T.norm() > 0) || !(step > 0)) continue;
    T.normalize();
    const Over o = overAt(judge, e);
    if (!anyOf(o) || (allOf(o) && judge.over(e.C + 0.25 * step * T))) continue;  // off the surface, or ends inside
    std::vector<Station>& ext = front ? head : tail;
    const int K = static_cast<int>(std::min(64.0, std::ceil(2.0 * width / step)));  // in double: no int overflow
    for (int k = 1; k <= K; ++k) {
      const V3 d = k * step * T;
      ext.push_back({e.s + (front ? -1 : 1) * k * step, e.C + d, e.L + d, e.R + d, e.angle, -1});
      if (!anyOf(overAt(judge, ext.back()))) break;
    }
  }
  return {std::move(head), std::move(tail)};
}

// The (u, t) of the point of the quad between stations a and b nearest to x (Gauss-Newton on the
// bilinear patch), and that point's distance to x.
std::pair<Eigen::Vector2d, double> inQuad(const Station& a, const Station& b, const V3& x) {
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
}

// Phase 2. Between two stations, a station wherever one of the lines crosses the border
// (bisection along the quad between them, which is planar: the development keeps it), and
// through each of the border's corners (boundary vertices where it turns by more than 30 degrees)
// the quad covers, within a quarter of the width of it (the plank stands off the surface):
// without it the cut would run a chord past the corner (a face's corner under a plank's end was
// cut off by up to an eighth of the width). Each station with where its lines are over.
void putInCrossings(const BorderJudge& judge, const SurfaceMesh& mesh, const std::vector<Station>& all, double width,
                    std::vector<Station>& dense, std::vector<Over>& denseOver) {
  std::vector<V3> corners;
  for (int v : mesh.boundaryCorners(M_PI / 6)) corners.push_back(mesh.vertices().row(v).transpose());
  std::vector<Over> o(all.size());
  for (size_t i = 0; i < all.size(); ++i) o[i] = overAt(judge, all[i]);
  for (size_t i = 0; i < all.size(); ++i) {
    dense.push_back(all[i]), denseOver.push_back(o[i]);
    if (i + 1 == all.size()) break;
    std::vector<double> us;  // where the lines cross the border along the quad
    for (int j = 0; j <= M; ++j) {
      if (o[i][j] == o[i + 1][j]) continue;
      const double t = double(j) / M;
      us.push_back(crossing(judge, 0.0, 1.0, [&](double u) { return X(lerp(all[i], all[i + 1], u), t); }));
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
      dense.push_back(lerp(all[i], all[i + 1], u)), denseOver.push_back(overAt(judge, dense.back()));
      dense.back().corner = t;
    }
  }
}

struct Cut {
  double a = 1, b = 0;  // t from a to b is kept; empty when a > b
};

// Phase 3. On each ruling, the longest run of it over the surface, its ends found by bisection.
// `trimmed` is set when a ruling loses anything.
std::vector<Cut> cutRulings(const BorderJudge& judge, const std::vector<Station>& dense,
                            const std::vector<Over>& denseOver, bool& trimmed) {
  std::vector<Cut> cuts(dense.size());
  for (size_t i = 0; i < dense.size(); ++i) {
    const Over& oi = denseOver[i];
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
      return crossing(judge, double(in) / M, double(out) / M, [&](double t) { return X(dense[i], t); });
    };
    cuts[i].a = bestLo > 0 ? edge(bestLo, bestLo - 1) : 0.0;
    cuts[i].b = bestHi < M ? edge(bestHi, bestHi + 1) : 1.0;
    trimmed = trimmed || bestLo > 0 || bestHi < M;
  }
  return cuts;
}

// Phase 4. The pieces: runs of stations with something left on their ruling (a strip that
// crosses a hole in the surface is two pieces), each keeping what p says of its rulings.
std::vector<Panel> pieces(const Panel& p, const std::vector<Station>& dense, const std::vector<Cut>& cuts) {
  std::vector<int> where(p.centre.size(), -1);  // each ruling of p: its index in the piece it went to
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

}  // namespace

std::vector<Panel> trimToBoundary(const SurfaceMesh& mesh, const Panel& p) {
  bool hasBoundary = false;
  for (int v = 0; v < mesh.numVertices() && !hasBoundary; ++v) hasBoundary = mesh.isBoundaryVertex(v);
  if (!hasBoundary || p.centre.size() < 2) return {p};
  const BorderJudge judge(mesh);
  double width = 0;
  const std::vector<Station> st = stations(p, width);
  const auto [head, tail] = carriedOn(judge, p, st, width);
  std::vector<Station> all(head.rbegin(), head.rend());
  all.insert(all.end(), st.begin(), st.end());
  all.insert(all.end(), tail.begin(), tail.end());
  std::vector<Station> dense;
  std::vector<Over> denseOver;
  putInCrossings(judge, mesh, all, width, dense, denseOver);
  bool trimmed = !head.empty() || !tail.empty() || dense.size() != all.size();
  const std::vector<Cut> cuts = cutRulings(judge, dense, denseOver, trimmed);
  if (!trimmed) return {p};
  return pieces(p, dense, cuts);
}

}  // namespace geopat
