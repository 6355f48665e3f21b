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
    const double scale = 1.0 + (r - apex).squaredNorm() + (l - apex).squaredNorm();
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

ShortestPathResult ShortestPathSolver::solve(const SurfacePoint& a0, const SurfacePoint& b0,
                                             const ShortestPathOptions& options) const {
  const SurfaceMesh& mesh = mesh_;
  mesh.checkSurfacePoint(a0, "shortest path start");
  mesh.checkSurfacePoint(b0, "shortest path end");
  SurfacePoint a = a0, b = b0;
  a.bary = a.bary.cwiseMax(0.0) / a.bary.cwiseMax(0.0).sum();
  b.bary = b.bary.cwiseMax(0.0) / b.bary.cwiseMax(0.0).sum();
  const Eigen::Vector3d xa = mesh.position(a), xb = mesh.position(b);
  if ((xa - xb).norm() <= 1e-12 * mesh.boundingBoxDiagonal())
    throw InvalidInput("the two points of the shortest path coincide: give two different points");
  if (mesh.componentOfFace(a.face) != mesh.componentOfFace(b.face))
    throw InvalidInput("the two points lie on different connected components of the mesh: no path joins them");
  ShortestPathResult res;
  std::vector<int> strip;
  if (a.face == b.face) {
    strip = {a.face};
  } else {
    const std::vector<Step> vp = dijkstraPath(mesh, graph_->adj, a, b);
    if (vp.empty()) throw InvalidInput("no path joins the two points");
    std::vector<int> walk;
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
  }
  const auto& ang = mesh.cornerAngles();
  Unfolding u;
  std::vector<Corner> corners;
  auto pathLength = [](const Unfolding& uf, const std::vector<Corner>& cs) {
    double len = 0;
    Eigen::Vector2d prev = uf.portals.front().left;
    for (const Corner& c : cs) {
      const Eigen::Vector2d x = c.left ? uf.portals[c.portal].left : uf.portals[c.portal].right;
      len += (x - prev).norm();
      prev = x;
    }
    return len + (uf.portals.back().left - prev).norm();
  };
  trimEnds(mesh, strip, a, b);
  u = unfold(mesh, strip, a, b);
  corners = funnel(u.portals);
  double length = pathLength(u, corners);
  while (res.iterations < options.maxIterations) {
    // corners whose other side spans less than π, most bent first
    struct Candidate {
      double other;
      int r0, r1, v;
    };
    std::vector<Candidate> cands;
    for (size_t ci = 0; ci < corners.size(); ++ci) {
      const Corner& c = corners[ci];
      const int v = c.left ? u.portals[c.portal].leftV : u.portals[c.portal].rightV;
      if (v < 0 || mesh.isBoundaryVertex(v)) continue;
      auto has = [&](int i) {
        return i >= 1 && i + 1 < static_cast<int>(u.portals.size()) &&
               (c.left ? u.portals[i].leftV : u.portals[i].rightV) == v;
      };
      int r0 = c.portal, r1 = c.portal;
      while (has(r0 - 1)) --r0;
      while (has(r1 + 1)) ++r1;
      const Eigen::Vector2d V = c.left ? u.portals[c.portal].left : u.portals[c.portal].right;
      auto pathPoint = [&](int k) {  // k-th point of the path: start, corners, end
        if (k < 0) return u.portals.front().left;
        if (k >= static_cast<int>(corners.size())) return u.portals.back().left;
        const Corner& cc = corners[k];
        return cc.left ? u.portals[cc.portal].left : u.portals[cc.portal].right;
      };
      const Eigen::Vector2d Pp = pathPoint(static_cast<int>(ci) - 1), Pn = pathPoint(static_cast<int>(ci) + 1);
      const Eigen::Vector2d W0 = c.left ? u.portals[r0].right : u.portals[r0].left;
      const Eigen::Vector2d W1 = c.left ? u.portals[r1].right : u.portals[r1].left;
      double alpha = angleBetween(Pp - V, W0 - V) + angleBetween(W1 - V, Pn - V);
      for (int j = r0; j < r1; ++j) alpha += ang(strip[j], cornerOf(mesh, strip[j], v));
      const double other = mesh.angleSums()[v] - alpha;
      if (other < M_PI - options.angleTolerance) cands.push_back({other, r0, r1, v});
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) { return x.other < y.other; });
    // reroute around the first candidate that shortens the path (each accepted round strictly
    // shortens it, so the loop ends)
    bool improved = false;
    for (const Candidate& cd : cands) {
      // faces strip[r0-1] .. strip[r1] touch v; go around v the other way
      const int fin = strip[cd.r0 - 1], fout = strip[cd.r1];
      const int c = cornerOf(mesh, fin, cd.v);
      const int sense = mesh.neighbor(fin, (c + 2) % 3) == strip[cd.r0] ? -1 : +1;
      const std::vector<int> around = walkAround(mesh, cd.v, fin, fout, sense);
      if (around.empty()) continue;
      std::vector<int> next(strip.begin(), strip.begin() + cd.r0 - 1);
      next.insert(next.end(), around.begin(), around.end());
      next.insert(next.end(), strip.begin() + cd.r1 + 1, strip.end());
      removeLoops(next);
      SurfacePoint na = a, nb = b;
      trimEnds(mesh, next, na, nb);
      Unfolding un = unfold(mesh, next, na, nb);
      std::vector<Corner> cn = funnel(un.portals);
      const double ln = pathLength(un, cn);
      if (ln < length * (1 - 1e-13)) {
        strip.swap(next);
        a = na;
        b = nb;
        u = std::move(un);
        corners = std::move(cn);
        length = ln;
        improved = true;
        break;
      }
    }
    if (!improved) break;
    ++res.iterations;
  }
  // The path: start, crossings of the portals, corners, end.
  const auto& F = mesh.faces();
  const auto& V = mesh.vertices();
  std::vector<std::pair<Eigen::Vector2d, int>> pts;  // unfolded point, portal index (-1: start)
  pts.push_back({u.portals.front().left, 0});
  for (const Corner& c : corners)
    pts.push_back({c.left ? u.portals[c.portal].left : u.portals[c.portal].right, c.portal});
  pts.push_back({u.portals.back().left, static_cast<int>(u.portals.size()) - 1});
  auto add = [&](const Eigen::Vector3d& x, const SurfacePoint& sp, int vertex) {
    if (vertex >= 0 && !res.vertices.empty() && res.vertices.back() == vertex) return;  // same vertex again
    res.points.push_back(x);
    res.surfacePoints.push_back(sp);
    res.vertices.push_back(vertex);
  };
  auto vertexAt = [&](const SurfacePoint& p) {
    for (int c = 0; c < 3; ++c)
      if (p.bary[c] >= 1.0 - 1e-12) return F(p.face, c);
    return -1;
  };
  add(xa, a, vertexAt(a));
  for (size_t s = 0; s + 1 < pts.size(); ++s) {
    const Eigen::Vector2d P = pts[s].first, Q = pts[s + 1].first;
    res.length += (Q - P).norm();
    const int vFrom = res.vertices.back();
    const int vTo = s + 2 < pts.size()
                        ? (corners[s].left ? u.portals[pts[s + 1].second].leftV : u.portals[pts[s + 1].second].rightV)
                        : vertexAt(b);
    for (int i = pts[s].second + 1; i < pts[s + 1].second; ++i) {
      const Portal& po = u.portals[i];  // joins strip[i-1] and strip[i]
      if ((vFrom >= 0 && (po.leftV == vFrom || po.rightV == vFrom)) ||
          (vTo >= 0 && (po.leftV == vTo || po.rightV == vTo)))
        continue;  // the path passes this portal at the corner vertex itself
      const Eigen::Vector2d e = po.left - po.right;
      const double den = cross2(e, Q - P);
      double t = std::abs(den) > 0 ? cross2(P - po.right, Q - P) / den : 0.5;  // along right -> left
      t = std::clamp(t, 0.0, 1.0);
      // the face the path leaves: then consecutive points always share a face, an edge or a vertex
      const int g = strip[i - 1];
      SurfacePoint sp{g, Eigen::Vector3d::Zero()};
      const int cr = cornerOf(mesh, g, po.rightV), cl = cornerOf(mesh, g, po.leftV);
      sp.bary[cr] = 1.0 - t;
      sp.bary[cl] = t;
      const int vtx = t <= 0.0 ? po.rightV : (t >= 1.0 ? po.leftV : -1);
      add((1.0 - t) * V.row(po.rightV).transpose() + t * V.row(po.leftV).transpose(), sp, vtx);
    }
    if (s + 2 < pts.size()) {  // a corner
      const int pi = pts[s + 1].second;
      const Corner& c = corners[s];
      const int v = c.left ? u.portals[pi].leftV : u.portals[pi].rightV;
      int r0 = pi;  // the first face of v's fan on the path: it shares an edge with the point before
      while (r0 - 1 >= 1 && (c.left ? u.portals[r0 - 1].leftV : u.portals[r0 - 1].rightV) == v) --r0;
      const int g = strip[r0 - 1];
      SurfacePoint sp{g, Eigen::Vector3d::Zero()};
      sp.bary[cornerOf(mesh, g, v)] = 1.0;
      add(V.row(v).transpose(), sp, v);
    }
  }
  if (res.vertices.back() >= 0 && res.vertices.back() == vertexAt(b)) {  // ends at the last corner's vertex
    res.points.pop_back();
    res.surfacePoints.pop_back();
    res.vertices.pop_back();
  }
  add(xb, b, vertexAt(b));
  res.faces = strip;
  // Consecutive points must share a face, an edge or a vertex (transportAlong relies on it): a
  // point on a vertex is given in a face of its fan next to the point before, and an edge
  // crossing right after a vertex in the face of that edge that holds the vertex.
  auto& P = res.surfacePoints;
  for (size_t k = 1; k < P.size(); ++k) {
    const int w = vertexAt(P[k]);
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
    const int wp = vertexAt(P[k - 1]);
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
  return res;
}

}  // namespace geopat
