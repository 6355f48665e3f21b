#include "geopat/geodesic/transport.h"

#include <cmath>
#include <sstream>

#include "geopat/core/error.h"
#include "geopat/geodesic/shortest_path.h"

namespace geopat {
namespace {

inline Eigen::Vector2d compose(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {  // rotations as (cos, sin)
  return {a.x() * b.x() - a.y() * b.y(), a.x() * b.y() + a.y() * b.x()};
}
inline double angleOf(const Eigen::Vector2d& r) { return std::atan2(r.y(), r.x()); }
inline double wrap(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}
int cornerOf(const SurfaceMesh& m, int f, int v) {
  for (int c = 0; c < 3; ++c)
    if (m.faces()(f, c) == v) return c;
  return -1;
}

// Rotation carrying the frame of face f into the frame of face g around the shared vertex v,
// walking in the given sense; false if the boundary is met first.
bool aroundVertex(const SurfaceMesh& m, int v, int f, int g, int sense, Eigen::Vector2d& rot) {
  rot = Eigen::Vector2d(1, 0);
  for (int guard = 0; guard < 10000 && f != g; ++guard) {
    const int c = cornerOf(m, f, v);
    const int e = sense > 0 ? (c + 2) % 3 : c;
    const int h = m.neighbor(f, e);
    if (h < 0) return false;
    rot = compose(m.edgeTransport(f, e), rot);
    f = h;
  }
  return f == g;
}

// Rotation from the frame of face f to the frame of face g for a path stepping from one to the
// other (same face, shared edge, or shared vertex). Throws if they are not neighbours.
Eigen::Vector2d step(const SurfaceMesh& m, int f, int g, size_t index) {
  if (f == g) return {1, 0};
  for (int k = 0; k < 3; ++k)
    if (m.neighbor(f, k) == g) return m.edgeTransport(f, k);
  const auto& F = m.faces();
  for (int c = 0; c < 3; ++c) {
    const int v = F(f, c);
    if (cornerOf(m, g, v) < 0) continue;
    Eigen::Vector2d ccw, cw;
    const bool a = aroundVertex(m, v, f, g, +1, ccw), b = aroundVertex(m, v, f, g, -1, cw);
    if (a && b) {  // halfway between the two sides
      const double mid = angleOf(ccw) + 0.5 * wrap(angleOf(cw) - angleOf(ccw));
      return {std::cos(mid), std::sin(mid)};
    }
    if (a) return ccw;
    if (b) return cw;
  }
  std::ostringstream s;
  s << "path points " << index << " and " << index + 1 << " lie in faces " << f << " and " << g
    << " that share neither an edge nor a vertex: join the points with shortest paths first";
  throw InvalidInput(s.str());
}

}  // namespace

namespace {

int vertexOf(const SurfaceMesh& m, const SurfacePoint& p) {
  for (int c = 0; c < 3; ++c)
    if (p.bary[c] >= 1.0 - 1e-12) return m.faces()(p.face, c);
  return -1;
}

// Rotations from the frame of point 0's face to the frame of each point's face. A passage
// through a vertex (points on the vertex, or a step between faces that share only it) is one
// step from the last face before it to the first face after it, carried halfway between the
// two sides; the points on the vertex get their own face's share of that.
std::vector<Eigen::Vector2d> frameRotations(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& path) {
  const size_t n = path.size();
  std::vector<Eigen::Vector2d> R(n, Eigen::Vector2d(1, 0));
  size_t i = 1;
  while (i < n) {
    const int f = path[i - 1].face, g = path[i].face;
    const int v = vertexOf(mesh, path[i]);
    bool sharesEdge = f == g;
    for (int k = 0; k < 3 && !sharesEdge; ++k) sharesEdge = mesh.neighbor(f, k) == g;
    if (v < 0 && sharesEdge) {
      R[i] = compose(step(mesh, f, g, i - 1), R[i - 1]);
      ++i;
      continue;
    }
    // a passage through a vertex: points i .. j-1 lie on vertex w (maybe none), j is after it
    int w = v;
    if (w < 0) {  // no point on the vertex: the faces share only a vertex
      for (int c = 0; c < 3 && w < 0; ++c)
        if (cornerOf(mesh, g, mesh.faces()(f, c)) >= 0) w = mesh.faces()(f, c);
    }
    size_t j = i;
    while (j < n && vertexOf(mesh, path[j]) == w && v >= 0) ++j;
    const size_t after = std::min(j, n - 1);
    const int fa = path[after].face;
    // the passage starts in the first face that holds the vertex
    int from = f;
    Eigen::Vector2d before = R[i - 1];
    if (cornerOf(mesh, f, w) < 0) {
      before = compose(step(mesh, f, g, i - 1), before);
      from = g;
    }
    const Eigen::Vector2d through = compose(step(mesh, from, fa, i - 1), before);
    for (size_t k = i; k < j; ++k) R[k] = compose(step(mesh, fa, path[k].face, k), through);
    if (j < n) R[j] = through;
    i = j < n ? j + 1 : n;
  }
  return R;
}

}  // namespace

TransportResult transportAlong(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& path,
                               const Eigen::Vector3d& v0) {
  if (path.empty()) throw InvalidInput("transport needs a path of at least one point");
  for (const auto& p : path) mesh.checkSurfacePoint(p, "transport path");
  const FaceLayout& L0 = mesh.layout(path[0].face);
  Eigen::Vector2d v(v0.dot(L0.ex), v0.dot(L0.ey));
  if (!(v.norm() > 1e-12 * v0.norm()))
    throw InvalidInput("the vector to transport must be tangent to the surface (it is normal or zero)");
  TransportResult r;
  const std::vector<Eigen::Vector2d> R = frameRotations(mesh, path);
  r.vectors.reserve(path.size());
  for (size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector2d w = compose(R[i], v);
    const FaceLayout& L = mesh.layout(path[i].face);
    r.vectors.push_back(w.x() * L.ex + w.y() * L.ey);
  }
  const Eigen::Vector3d first = mesh.position(path.front()), last = mesh.position(path.back());
  r.closed = path.size() > 2 && (first - last).norm() <= 1e-9 * mesh.boundingBoxDiagonal();
  if (r.closed) {
    // once around from a point off the vertices, so that no passage is split
    size_t s0 = 0;
    while (s0 + 1 < path.size() && vertexOf(mesh, path[s0]) >= 0) ++s0;
    // path.back() is path.front() again (maybe in another face): keep it, skip path.front()
    std::vector<SurfacePoint> loop(path.begin() + s0, path.end());
    loop.insert(loop.end(), path.begin() + 1, path.begin() + s0 + 1);
    const std::vector<Eigen::Vector2d> RL = frameRotations(mesh, loop);
    r.holonomy = wrap(angleOf(compose(step(mesh, loop.back().face, loop.front().face, loop.size() - 1), RL.back())));
  }
  return r;
}

std::vector<SurfacePoint> joinWithShortestPaths(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& points,
                                                bool closed) {
  if (points.size() < 2) throw InvalidInput("a path needs at least two points");
  std::vector<SurfacePoint> out{points.front()};
  const ShortestPathSolver solver(mesh);
  const size_t n = points.size() + (closed ? 1 : 0);
  for (size_t i = 1; i < n; ++i) {
    const SurfacePoint& a = points[i - 1];
    const SurfacePoint& b = points[i % points.size()];
    const ShortestPathResult sp = solver.solve(a, b);
    out.insert(out.end(), sp.surfacePoints.begin() + 1, sp.surfacePoints.end());
  }
  return out;
}

}  // namespace geopat
