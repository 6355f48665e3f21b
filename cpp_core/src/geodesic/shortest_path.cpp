#include "geopat/geodesic/shortest_path.h"
#include "geopat/core/plane.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "geopat/core/error.h"

namespace geopat {
namespace {

inline double angleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(std::abs(cross2(a, b)), a.dot(b));
}
int cornerOf(const SurfaceMesh& m, int f, int v) {
  for (int c = 0; c < 3; ++c)
    if (m.faces()(f, c) == v) return c;
  return -1;
}
// Local index of the edge of f shared with g, or -1.
int sharedEdge(const SurfaceMesh& m, int f, int g) {
  for (int k = 0; k < 3; ++k)
    if (m.neighbor(f, k) == g) return k;
  return -1;
}

// A step of the initial path: to vertex `to`, along a mesh edge (via = -1) or across the
// diagonal of the two faces (via, next) that share an edge, unfolded into the plane.
struct Step {
  int to;
  int via = -1, next = -1;
};

struct Arc {
  int to;
  double len;
  int via, next;
};

// The search graph: mesh edges plus the diagonals of convex pairs of adjacent faces (measured
// unfolded). The diagonals make the graph metric much closer to the surface's, so that the
// initial path starts on the right side of holes and handles (the homotopy class that the
// shortening keeps).
std::vector<std::vector<Arc>> buildGraph(const SurfaceMesh& m) {
  const auto& V = m.vertices();
  const auto& F = m.faces();
  std::vector<std::vector<Arc>> adj(m.numVertices());
  for (int f = 0; f < m.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int x = F(f, k), y = F(f, (k + 1) % 3);
      const int g = m.neighbor(f, k);
      if (g < 0 || f < g) {  // each edge once
        const double l = (V.row(x) - V.row(y)).norm();
        adj[x].push_back({y, l, -1, -1});
        adj[y].push_back({x, l, -1, -1});
      }
      if (g < 0) continue;
      // diagonal from the corner opposite edge k in f to the corner opposite it in g
      const int kk = m.neighborEdge(f, k);
      const FaceLayout& Lf = m.layout(f);
      const FaceLayout& Lg = m.layout(g);
      const Eigen::Vector2d A = Lf.p[(k + 1) % 3], B = Lf.p[k];
      const Eigen::Vector2d e0 = (Lg.p[(kk + 1) % 3] - Lg.p[kk]).normalized(), e1 = (B - A).normalized();
      const double cs = e0.dot(e1), sn = cross2(e0, e1);
      const Eigen::Vector2d q = Lg.p[(kk + 2) % 3] - Lg.p[kk];
      const Eigen::Vector2d D(A.x() + cs * q.x() - sn * q.y(), A.y() + sn * q.x() + cs * q.y());
      const Eigen::Vector2d C = Lf.p[(k + 2) % 3];
      // convex at both ends of the shared edge: the diagonal crosses it inside
      if (!(cross2(D - C, A - C) * cross2(D - C, B - C) < 0)) continue;
      adj[F(f, (k + 2) % 3)].push_back({F(g, (kk + 2) % 3), (D - C).norm(), f, g});
    }
  return adj;
}

// Dijkstra from the corners of face a to the corners of face b.
std::vector<Step> dijkstraPath(const SurfaceMesh& m, const std::vector<std::vector<Arc>>& adj, const SurfacePoint& a,
                               const SurfacePoint& b) {
  const int nv = m.numVertices();
  const auto& V = m.vertices();
  const auto& F = m.faces();
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<Arc> prev(nv, Arc{-1, 0, -1, -1});
  using QE = std::pair<double, int>;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE>> q;
  const Eigen::Vector3d xa = m.position(a), xb = m.position(b);
  for (int c = 0; c < 3; ++c) {
    const int v = F(a.face, c);
    const double d = (V.row(v).transpose() - xa).norm();
    if (d < dist[v]) dist[v] = d, q.push({d, v});
  }
  double best = std::numeric_limits<double>::infinity();
  int bestV = -1;
  while (!q.empty()) {
    auto [d, v] = q.top();
    q.pop();
    if (d > dist[v] || d >= best) continue;
    for (int c = 0; c < 3; ++c)
      if (F(b.face, c) == v) {
        const double total = d + (V.row(v).transpose() - xb).norm();
        if (total < best) best = total, bestV = v;
      }
    for (const Arc& e : adj[v]) {
      const double nd = d + e.len;
      if (nd < dist[e.to]) dist[e.to] = nd, prev[e.to] = Arc{v, e.len, e.via, e.next}, q.push({nd, e.to});
    }
  }
  std::vector<Step> path;
  for (int v = bestV; v >= 0; v = prev[v].to) path.push_back(Step{v, prev[v].via, prev[v].next});
  std::reverse(path.begin(), path.end());
  // path[i].via/next describe the step from path[i] back to path[i-1]: shift them forward
  for (size_t i = 0; i + 1 < path.size(); ++i) path[i].via = path[i + 1].via, path[i].next = path[i + 1].next;
  if (!path.empty()) path.back().via = path.back().next = -1;
  return path;
}

// Faces around vertex v from face `from` to face `to`, stepping across edges incident to v in
// the given turning sense (+1 counter-clockwise); empty if the boundary is hit first.
std::vector<int> walkAround(const SurfaceMesh& m, int v, int from, int to, int sense) {
  std::vector<int> out{from};
  int f = from;
  for (int guard = 0; guard < 10000 && f != to; ++guard) {
    const int c = cornerOf(m, f, v);
    const int e = sense > 0 ? (c + 2) % 3 : c;
    const int g = m.neighbor(f, e);
    if (g < 0) return {};
    f = g;
    out.push_back(f);
    if (f == from) return {};
  }
  return f == to ? out : std::vector<int>{};
}

std::vector<int> walkAroundEitherWay(const SurfaceMesh& m, int v, int from, int to) {
  if (from == to) return {from};
  std::vector<int> a = walkAround(m, v, from, to, +1), b = walkAround(m, v, from, to, -1);
  if (a.empty()) return b;
  if (b.empty()) return a;
  return a.size() <= b.size() ? a : b;
}

// First face around v (from `from`) that contains the edge (v, w).
int faceWithEdge(const SurfaceMesh& m, int v, int w, int from, std::vector<int>& walk) {
  for (int sense : {+1, -1}) {
    walk.assign(1, from);
    int f = from;
    for (int guard = 0; guard < 10000; ++guard) {
      if (cornerOf(m, f, w) >= 0) return f;
      const int c = cornerOf(m, f, v);
      const int g = m.neighbor(f, sense > 0 ? (c + 2) % 3 : c);
      if (g < 0 || g == from) break;
      f = g;
      walk.push_back(f);
    }
  }
  walk.clear();
  return -1;
}

void removeLoops(std::vector<int>& strip) {
  std::unordered_map<int, size_t> seen;
  std::vector<int> out;
  for (int f : strip) {
    auto it = seen.find(f);
    if (it != seen.end()) {
      for (size_t i = it->second + 1; i < out.size(); ++i) seen.erase(out[i]);
      out.resize(it->second + 1);
      continue;
    }
    seen[f] = out.size();
    out.push_back(f);
  }
  strip.swap(out);
}

// If p lies on the edge that face f shares with face g, p expressed in g; else false.
bool moveAcross(const SurfaceMesh& m, SurfacePoint& p, int g) {
  const int k = sharedEdge(m, p.face, g);
  if (k < 0 || p.bary[(k + 2) % 3] > 1e-12) return false;
  SurfacePoint q{g, Eigen::Vector3d::Zero()};
  for (int c = 0; c < 3; ++c)
    if (c != (k + 2) % 3) q.bary[cornerOf(m, g, m.faces()(p.face, c))] = p.bary[c];
  q.bary /= q.bary.sum();
  p = q;
  return true;
}

// A start or end on the first or last portal makes the funnel degenerate: start the strip
// in the face beyond that portal instead.
void trimEnds(const SurfaceMesh& m, std::vector<int>& strip, SurfacePoint& a, SurfacePoint& b) {
  size_t first = 0;
  while (first + 1 < strip.size() && moveAcross(m, a, strip[first + 1])) ++first;
  strip.erase(strip.begin(), strip.begin() + first);
  while (strip.size() > 1 && moveAcross(m, b, strip[strip.size() - 2])) strip.pop_back();
}

struct Portal {
  Eigen::Vector2d left, right;
  int leftV = -1, rightV = -1;
};

struct Unfolding {
  std::vector<std::array<Eigen::Vector2d, 3>> U;  // unfolded corners of each strip face
  std::vector<Portal> portals;                    // 0: start, 1..n-1: shared edges, n: end
};

Unfolding unfold(const SurfaceMesh& m, const std::vector<int>& strip, const SurfacePoint& a, const SurfacePoint& b) {
  Unfolding u;
  const size_t n = strip.size();
  u.U.resize(n);
  const FaceLayout& L0 = m.layout(strip[0]);
  for (int c = 0; c < 3; ++c) u.U[0][c] = L0.p[c];
  u.portals.resize(n + 1);
  const Eigen::Vector2d pa = a.bary[0] * u.U[0][0] + a.bary[1] * u.U[0][1] + a.bary[2] * u.U[0][2];
  u.portals[0] = Portal{pa, pa, -1, -1};
  for (size_t i = 0; i + 1 < n; ++i) {
    const int f = strip[i], g = strip[i + 1];
    const int k = sharedEdge(m, f, g);
    const int kk = m.neighborEdge(f, k);
    const FaceLayout& Lg = m.layout(g);
    // rigid map of g's layout: corner kk -> U_f[k+1], corner kk+1 -> U_f[k]
    const Eigen::Vector2d A = u.U[i][(k + 1) % 3], B = u.U[i][k];
    const Eigen::Vector2d e0 = (Lg.p[(kk + 1) % 3] - Lg.p[kk]).normalized(), e1 = (B - A).normalized();
    const double cs = e0.dot(e1), sn = cross2(e0, e1);
    auto map = [&](const Eigen::Vector2d& q) {
      const Eigen::Vector2d d = q - Lg.p[kk];
      return Eigen::Vector2d(A.x() + cs * d.x() - sn * d.y(), A.y() + sn * d.x() + cs * d.y());
    };
    u.U[i + 1][kk] = A;
    u.U[i + 1][(kk + 1) % 3] = B;
    u.U[i + 1][(kk + 2) % 3] = map(Lg.p[(kk + 2) % 3]);
    u.portals[i + 1] = Portal{A, B, m.faces()(f, (k + 1) % 3), m.faces()(f, k)};
  }
  const auto& Ul = u.U[n - 1];
  const Eigen::Vector2d pb = b.bary[0] * Ul[0] + b.bary[1] * Ul[1] + b.bary[2] * Ul[2];
  u.portals[n] = Portal{pb, pb, -1, -1};
  return u;
}

struct Corner {
  int portal;  // index of the portal whose endpoint the path bends around
  bool left;
};

// Simple stupid funnel algorithm (after Mononen): the corners of the shortest path.
std::vector<Corner> funnel(const std::vector<Portal>& P) {
  std::vector<Corner> corners;
  Eigen::Vector2d apex = P[0].left, left = P[0].left, right = P[0].right;
  size_t apexI = 0, leftI = 0, rightI = 0;
  const double eps = 1e-15;
  for (size_t i = 1; i < P.size(); ++i) {
    const Eigen::Vector2d& l = P[i].left;
    const Eigen::Vector2d& r = P[i].right;
    const double scale = (r - apex).squaredNorm() + (l - apex).squaredNorm();  // relative: any mesh scale
    // right side: tighten if r is left of (or on) the ray apex -> right
    if (cross2(right - apex, r - apex) >= -eps * scale) {
      if ((apex - right).squaredNorm() == 0 || cross2(left - apex, r - apex) < -eps * scale) {
        right = r;
        rightI = i;
      } else {  // r crosses the left side: the left point is a corner
        if ((left - apex).squaredNorm() > 0) corners.push_back({static_cast<int>(leftI), true});
        apex = left;
        apexI = leftI;
        left = right = apex;
        leftI = rightI = apexI;
        i = apexI;
        continue;
      }
    }
    // left side: tighten if l is right of (or on) the ray apex -> left
    if (cross2(left - apex, l - apex) <= eps * scale) {
      if ((apex - left).squaredNorm() == 0 || cross2(right - apex, l - apex) > eps * scale) {
        left = l;
        leftI = i;
      } else {
        if ((right - apex).squaredNorm() > 0) corners.push_back({static_cast<int>(rightI), false});
        apex = right;
        apexI = rightI;
        left = right = apex;
        leftI = rightI = apexI;
        i = apexI;
        continue;
      }
    }
  }
  // The end portal can close the funnel on itself: that is the end point, not a corner.
  // Corners at the end point itself (an end at a mesh vertex) are no corners either.
  auto at = [&](const Corner& c) { return c.left ? P[c.portal].left : P[c.portal].right; };
  while (!corners.empty() && (corners.back().portal >= static_cast<int>(P.size()) - 1 ||
                              (at(corners.back()) - P.back().left).squaredNorm() == 0))
    corners.pop_back();
  return corners;
}

}  // namespace

struct ShortestPathSolver::Graph {
  std::vector<std::vector<Arc>> adj;
};

ShortestPathSolver::ShortestPathSolver(const SurfaceMesh& mesh)
    : mesh_(mesh), graph_(std::make_unique<Graph>(Graph{buildGraph(mesh)})) {}
ShortestPathSolver::~ShortestPathSolver() = default;

ShortestPathResult shortestPath(const SurfaceMesh& mesh, const SurfacePoint& a, const SurfacePoint& b,
                                const ShortestPathOptions& options) {
  return ShortestPathSolver(mesh).solve(a, b, options);
}

namespace {

// The faces a path from a to b crosses, from the Dijkstra path on the edge graph (vertices and
// the diagonals of adjacent faces), walked face to face; without loops.
std::vector<int> initialStrip(const SurfaceMesh& mesh, const std::vector<std::vector<Arc>>& adj, const SurfacePoint& a,
                              const SurfacePoint& b) {
  if (a.face == b.face) return {a.face};
  const std::vector<Step> vp = dijkstraPath(mesh, adj, a, b);
  if (vp.empty()) throw InvalidInput("no path joins the two points");
  std::vector<int> strip, walk;
  int f = a.face;
  strip.push_back(f);
  for (size_t i = 0; i + 1 < vp.size(); ++i) {
    if (vp[i].via >= 0) {  // across a diagonal: around the vertex to the first face, then the second
      walk = walkAroundEitherWay(mesh, vp[i].to, f, vp[i].via);
      if (walk.empty()) throw Error("internal: could not reach a diagonal's face around its vertex");
      strip.insert(strip.end(), walk.begin() + 1, walk.end());
      strip.push_back(vp[i].next);
      f = vp[i].next;
      continue;
    }
    f = faceWithEdge(mesh, vp[i].to, vp[i + 1].to, f, walk);
    if (f < 0) throw Error("internal: no face around a Dijkstra vertex holds the next edge");
    strip.insert(strip.end(), walk.begin() + 1, walk.end());
  }
  const std::vector<int> last = walkAroundEitherWay(mesh, vp.back().to, f, b.face);
  if (last.empty()) throw Error("internal: could not reach the end face around its vertex");
  strip.insert(strip.end(), last.begin() + 1, last.end());
  removeLoops(strip);
  return strip;
}

// The shortest path inside a strip of faces: the strip (its ends trimmed), the end points in its
// end faces, the unfolding, the funnel's corners and the length.
struct StripPath {
  std::vector<int> strip;
  SurfacePoint a, b;
  Unfolding u;
  std::vector<Corner> corners;
  double length = 0;

  Eigen::Vector2d cornerPoint(const Corner& c) const {
    return c.left ? u.portals[c.portal].left : u.portals[c.portal].right;
  }
  int cornerVertex(const Corner& c) const { return c.left ? u.portals[c.portal].leftV : u.portals[c.portal].rightV; }
  // k-th point of the path: start (k < 0), corners, end (k >= corners)
  Eigen::Vector2d point(int k) const {
    if (k < 0) return u.portals.front().left;
    if (k >= static_cast<int>(corners.size())) return u.portals.back().left;
    return cornerPoint(corners[k]);
  }
};

StripPath straighten(const SurfaceMesh& mesh, std::vector<int> strip, SurfacePoint a, SurfacePoint b) {
  StripPath p;
  trimEnds(mesh, strip, a, b);
  p.u = unfold(mesh, strip, a, b);
  p.corners = funnel(p.u.portals);
  p.strip = std::move(strip);
  p.a = a, p.b = b;
  Eigen::Vector2d prev = p.u.portals.front().left;
  for (const Corner& c : p.corners) {
    const Eigen::Vector2d x = p.cornerPoint(c);
    p.length += (x - prev).norm();
    prev = x;
  }
  p.length += (p.u.portals.back().left - prev).norm();
  return p;
}

// A corner of the path at interior vertex v whose other side spans `other` < π: the path passes
// v along faces strip[r0-1] .. strip[r1].
struct Reroute {
  double other;
  int r0, r1, v;
};

// The corners a shorter path may go round the other way, most bent first.
std::vector<Reroute> reroutes(const SurfaceMesh& mesh, const StripPath& p, double angleTolerance) {
  const auto& ang = mesh.cornerAngles();
  const auto& portals = p.u.portals;
  std::vector<Reroute> out;
  for (size_t ci = 0; ci < p.corners.size(); ++ci) {
    const Corner& c = p.corners[ci];
    const int v = p.cornerVertex(c);
    if (v < 0 || mesh.isBoundaryVertex(v)) continue;
    auto has = [&](int i) {
      return i >= 1 && i + 1 < static_cast<int>(portals.size()) && (c.left ? portals[i].leftV : portals[i].rightV) == v;
    };
    int r0 = c.portal, r1 = c.portal;
    while (has(r0 - 1)) --r0;
    while (has(r1 + 1)) ++r1;
    const Eigen::Vector2d V = p.cornerPoint(c);
    const Eigen::Vector2d Pp = p.point(static_cast<int>(ci) - 1), Pn = p.point(static_cast<int>(ci) + 1);
    const Eigen::Vector2d W0 = c.left ? portals[r0].right : portals[r0].left;
    const Eigen::Vector2d W1 = c.left ? portals[r1].right : portals[r1].left;
    double alpha = angleBetween(Pp - V, W0 - V) + angleBetween(W1 - V, Pn - V);
    for (int j = r0; j < r1; ++j) alpha += ang(p.strip[j], cornerOf(mesh, p.strip[j], v));
    const double other = mesh.angleSums()[v] - alpha;
    if (other < M_PI - angleTolerance) out.push_back({other, r0, r1, v});
  }
  std::sort(out.begin(), out.end(), [](const Reroute& x, const Reroute& y) { return x.other < y.other; });
  return out;
}

// The path through the strip that goes round r's vertex the other way; false when there is none.
bool rerouted(const SurfaceMesh& mesh, const StripPath& p, const Reroute& r, StripPath* out) {
  const int fin = p.strip[r.r0 - 1], fout = p.strip[r.r1];
  const int c = cornerOf(mesh, fin, r.v);
  const int sense = mesh.neighbor(fin, (c + 2) % 3) == p.strip[r.r0] ? -1 : +1;
  const std::vector<int> around = walkAround(mesh, r.v, fin, fout, sense);
  if (around.empty()) return false;
  std::vector<int> next(p.strip.begin(), p.strip.begin() + r.r0 - 1);
  next.insert(next.end(), around.begin(), around.end());
  next.insert(next.end(), p.strip.begin() + r.r1 + 1, p.strip.end());
  removeLoops(next);
  *out = straighten(mesh, std::move(next), p.a, p.b);
  return true;
}

// The path through the strip that goes round every vertex of `rs` the other way whose faces do not
// overlap those of one before it (in strip order); false when fewer than two could be taken. One
// round then does the work of many (each single reroute straightens the whole strip again: on a
// long path across a fine mesh that made the cost grow as n^1.5).
bool reroutedAll(const SurfaceMesh& mesh, const StripPath& p, std::vector<Reroute> rs, StripPath* out) {
  std::sort(rs.begin(), rs.end(), [](const Reroute& x, const Reroute& y) { return x.r0 < y.r0; });
  std::vector<int> next;
  int copied = 0, taken = 0;  // strip[0, copied) is in next
  for (const Reroute& r : rs) {
    if (r.r0 - 1 < copied) continue;  // overlaps the one taken before
    const int fin = p.strip[r.r0 - 1], fout = p.strip[r.r1];
    const int c = cornerOf(mesh, fin, r.v);
    const int sense = mesh.neighbor(fin, (c + 2) % 3) == p.strip[r.r0] ? -1 : +1;
    const std::vector<int> around = walkAround(mesh, r.v, fin, fout, sense);
    if (around.empty()) continue;
    next.insert(next.end(), p.strip.begin() + copied, p.strip.begin() + r.r0 - 1);
    next.insert(next.end(), around.begin(), around.end());
    copied = r.r1 + 1;
    ++taken;
  }
  if (taken < 2) return false;
  next.insert(next.end(), p.strip.begin() + copied, p.strip.end());
  removeLoops(next);
  *out = straighten(mesh, std::move(next), p.a, p.b);
  return true;
}

int vertexAt(const SurfaceMesh& mesh, const SurfacePoint& p) {
  for (int c = 0; c < 3; ++c)
    if (p.bary[c] >= 1.0 - 1e-12) return mesh.faces()(p.face, c);
  return -1;
}

// The polyline of a straightened path: start, crossings of the portals, corners, end.
ShortestPathResult polylineOf(const SurfaceMesh& mesh, const StripPath& p) {
  const auto& V = mesh.vertices();
  const auto& portals = p.u.portals;
  ShortestPathResult res;
  std::vector<std::pair<Eigen::Vector2d, int>> pts;  // unfolded point, portal index
  pts.push_back({portals.front().left, 0});
  for (const Corner& c : p.corners) pts.push_back({p.cornerPoint(c), c.portal});
  pts.push_back({portals.back().left, static_cast<int>(portals.size()) - 1});
  auto add = [&](const Eigen::Vector3d& x, const SurfacePoint& sp, int vertex) {
    if (vertex >= 0 && !res.vertices.empty() && res.vertices.back() == vertex) return;  // same vertex again
    res.points.push_back(x);
    res.surfacePoints.push_back(sp);
    res.vertices.push_back(vertex);
  };
  const int vb = vertexAt(mesh, p.b);
  add(mesh.position(p.a), p.a, vertexAt(mesh, p.a));
  for (size_t s = 0; s + 1 < pts.size(); ++s) {
    const Eigen::Vector2d P = pts[s].first, Q = pts[s + 1].first;
    res.length += (Q - P).norm();
    const int vFrom = res.vertices.back();
    const int vTo = s + 2 < pts.size() ? p.cornerVertex(p.corners[s]) : vb;
    for (int i = pts[s].second + 1; i < pts[s + 1].second; ++i) {
      const Portal& po = portals[i];  // joins strip[i-1] and strip[i]
      if ((vFrom >= 0 && (po.leftV == vFrom || po.rightV == vFrom)) ||
          (vTo >= 0 && (po.leftV == vTo || po.rightV == vTo)))
        continue;  // the path passes this portal at the corner vertex itself
      const Eigen::Vector2d e = po.left - po.right;
      const double den = cross2(e, Q - P);
      double t = std::abs(den) > 0 ? cross2(P - po.right, Q - P) / den : 0.5;  // along right -> left
      t = std::clamp(t, 0.0, 1.0);
      // the face the path leaves: then consecutive points always share a face, an edge or a vertex
      const int g = p.strip[i - 1];
      SurfacePoint sp{g, Eigen::Vector3d::Zero()};
      sp.bary[cornerOf(mesh, g, po.rightV)] = 1.0 - t;
      sp.bary[cornerOf(mesh, g, po.leftV)] = t;
      const int vtx = t <= 0.0 ? po.rightV : (t >= 1.0 ? po.leftV : -1);
      add((1.0 - t) * V.row(po.rightV).transpose() + t * V.row(po.leftV).transpose(), sp, vtx);
    }
    if (s + 2 < pts.size()) {  // a corner
      const int pi = pts[s + 1].second;
      const Corner& c = p.corners[s];
      const int v = p.cornerVertex(c);
      int r0 = pi;  // the first face of v's fan on the path: it shares an edge with the point before
      while (r0 - 1 >= 1 && (c.left ? portals[r0 - 1].leftV : portals[r0 - 1].rightV) == v) --r0;
      const int g = p.strip[r0 - 1];
      SurfacePoint sp{g, Eigen::Vector3d::Zero()};
      sp.bary[cornerOf(mesh, g, v)] = 1.0;
      add(V.row(v).transpose(), sp, v);
    }
  }
  if (res.vertices.back() >= 0 && res.vertices.back() == vb) {  // ends at the last corner's vertex
    res.points.pop_back();
    res.surfacePoints.pop_back();
    res.vertices.pop_back();
  }
  add(mesh.position(p.b), p.b, vb);
  res.faces = p.strip;
  return res;
}

// Consecutive points must share a face, an edge or a vertex (transportAlong relies on it): a
// point on a vertex is given in a face of its fan next to the point before, and an edge crossing
// right after a vertex in the face of that edge that holds the vertex.
void joinNeighbours(const SurfaceMesh& mesh, std::vector<SurfacePoint>& P) {
  const auto& F = mesh.faces();
  for (size_t k = 1; k < P.size(); ++k) {
    const int w = vertexAt(mesh, P[k]);
    if (w >= 0 && cornerOf(mesh, P[k - 1].face, w) < 0) {
      auto [f0, c0] = mesh.vertexFace(w);
      for (int f = f0, c = c0, guard = 0; f >= 0 && guard < 10000; ++guard) {
        if (f == P[k - 1].face || sharedEdge(mesh, f, P[k - 1].face) >= 0) {
          P[k] = SurfacePoint{f, Eigen::Vector3d::Zero()};
          P[k].bary[c] = 1.0;
          break;
        }
        const int e = (c + 2) % 3;
        const int g = mesh.neighbor(f, e);
        if (g < 0 || g == f0) break;
        c = mesh.neighborEdge(f, e);
        f = g;
      }
    }
    const int wp = vertexAt(mesh, P[k - 1]);
    if (wp >= 0 && w < 0 && cornerOf(mesh, P[k].face, wp) < 0) {
      for (int z = 0; z < 3; ++z) {
        if (P[k].bary[z] > 1e-15) continue;
        const int e = (z + 1) % 3;  // the edge opposite the zero corner
        const int g = mesh.neighbor(P[k].face, e);
        if (g < 0 || cornerOf(mesh, g, wp) < 0) continue;
        SurfacePoint q{g, Eigen::Vector3d::Zero()};
        for (int c = 0; c < 3; ++c)
          if (P[k].bary[c] > 0) q.bary[cornerOf(mesh, g, F(P[k].face, c))] = P[k].bary[c];
        P[k] = q;
        break;
      }
    }
  }
}

}  // namespace

ShortestPathResult ShortestPathSolver::solve(const SurfacePoint& a0, const SurfacePoint& b0,
                                             const ShortestPathOptions& options) const {
  const SurfaceMesh& mesh = mesh_;
  mesh.checkSurfacePoint(a0, "shortest path start");
  mesh.checkSurfacePoint(b0, "shortest path end");
  SurfacePoint a = a0, b = b0;
  a.bary = a.bary.cwiseMax(0.0) / a.bary.cwiseMax(0.0).sum();
  b.bary = b.bary.cwiseMax(0.0) / b.bary.cwiseMax(0.0).sum();
  if ((mesh.position(a) - mesh.position(b)).norm() <= 1e-12 * mesh.boundingBoxDiagonal())
    throw InvalidInput("the two points of the shortest path coincide: give two different points");
  if (mesh.componentOfFace(a.face) != mesh.componentOfFace(b.face))
    throw InvalidInput("the two points lie on different connected components of the mesh: no path joins them");
  StripPath path = straighten(mesh, initialStrip(mesh, graph_->adj, a, b), a, b);
  // reroute around every corner that may shorten the path at once, or else around the first one
  // that does (each accepted round strictly shortens the path, so the loop ends), until none does
  int iterations = 0;
  for (; iterations < options.maxIterations; ++iterations) {
    const std::vector<Reroute> candidates = reroutes(mesh, path, options.angleTolerance);
    bool improved = false;
    StripPath next;
    if (candidates.size() > 1 && reroutedAll(mesh, path, candidates, &next) &&
        next.length < path.length * (1 - 1e-13)) {
      path = std::move(next);
      improved = true;
    }
    for (size_t i = 0; i < candidates.size() && !improved; ++i)
      if (rerouted(mesh, path, candidates[i], &next) && next.length < path.length * (1 - 1e-13)) {
        path = std::move(next);
        improved = true;
      }
    if (!improved) break;
  }
  ShortestPathResult res = polylineOf(mesh, path);
  res.iterations = iterations;
  joinNeighbours(mesh, res.surfacePoints);
  return res;
}

}  // namespace geopat
