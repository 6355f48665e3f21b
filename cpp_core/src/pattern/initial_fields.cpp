#include "geopat/pattern/initial_fields.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_set>

#include "geopat/core/error.h"
#include "geopat/geodesic/heat_distance.h"

namespace geopat {

Eigen::VectorXd distanceField(const SurfaceMesh& mesh, const HeatDistanceSolver& heat, const MeshCurve& source,
                              double width) {
  requirePositive(width, "width", ": the spacing W of the level curves, in the mesh's units");
  if (source.points.size() < 2) throw InvalidInput("the source curve needs at least two points");
  const int nv = mesh.numVertices();
  const auto& F = mesh.faces();
  const auto& V = mesh.vertices();
  Eigen::VectorXd d = heat.fromPoints(source.points);
  // The sides of the curve: components of the vertex graph without the edges the curve crosses
  // and without the vertices it passes through.
  auto key = [](int a, int b) {
    return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
  };
  std::unordered_set<uint64_t> cut;
  std::vector<char> onCurve(nv, 0);
  struct Crossing {
    int a, b;
    Eigen::Vector3d p, side;
  };
  std::vector<Crossing> crossings;
  const size_t np = source.points.size();
  for (size_t i = 0; i < np; ++i) {
    const SurfacePoint& sp = source.points[i];
    int zeros = 0, zk = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(sp.bary[k]) < 1e-9) ++zeros, zk = k;
    if (zeros == 2) {
      for (int k = 0; k < 3; ++k)
        if (std::abs(sp.bary[k]) >= 1e-9) onCurve[F(sp.face, k)] = 1;
      continue;
    }
    if (zeros != 1) continue;
    const int a = F(sp.face, (zk + 1) % 3), b = F(sp.face, (zk + 2) % 3);
    cut.insert(key(a, b));
    const Eigen::Vector3d p = mesh.position(sp);
    const Eigen::Vector3d T =
        mesh.position(source.points[std::min(i + 1, np - 1)]) - mesh.position(source.points[i > 0 ? i - 1 : 0]);
    const Eigen::Vector3d n = mesh.faceNormals().row(sp.face);
    crossings.push_back({a, b, p, n.cross(T)});
  }
  std::vector<std::vector<int>> adj(nv);
  for (int f = 0; f < mesh.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < b || mesh.neighbor(f, k) < 0) {  // each edge once
        if (cut.count(key(a, b)) || onCurve[a] || onCurve[b]) continue;
        adj[a].push_back(b);
        adj[b].push_back(a);
      }
    }
  std::vector<int> comp(nv, -1);
  int nc = 0;
  for (int s = 0; s < nv; ++s) {
    if (comp[s] >= 0 || onCurve[s]) continue;
    std::vector<int> stack{s};
    comp[s] = nc;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : adj[v])
        if (comp[w] < 0) comp[w] = nc, stack.push_back(w);
    }
    ++nc;
  }
  std::vector<double> vote(nc, 0.0);
  for (const Crossing& c : crossings)
    for (int v : {c.a, c.b})
      if (comp[v] >= 0) vote[comp[v]] += (Eigen::Vector3d(V.row(v)) - c.p).dot(c.side) > 0 ? 1 : -1;
  Eigen::VectorXd phi(nv);
  for (int v = 0; v < nv; ++v) {
    const double sign = comp[v] >= 0 && vote[comp[v]] < 0 ? -1.0 : 1.0;
    phi[v] = sign * d[v] / width;
  }
  return phi;
}

Eigen::VectorXd directionField(const SurfaceMesh& mesh, const SurfacePoint& p, const Eigen::Vector3d& d, double width) {
  requirePositive(width, "width", ": the spacing W of the level curves, in the mesh's units");
  if (p.face < 0 || p.face >= mesh.numFaces()) throw InvalidInput("the start point is not on the mesh");
  const Eigen::Vector3d n = mesh.faceNormals().row(p.face);
  Eigen::Vector3d across = n.cross(d);
  if (!(across.norm() > 1e-12)) throw InvalidInput("the direction is normal to the surface: give a tangent direction");
  across.normalize();
  const Eigen::Vector3d x0 = mesh.position(p);
  Eigen::VectorXd phi(mesh.numVertices());
  for (int v = 0; v < mesh.numVertices(); ++v)
    phi[v] = (Eigen::Vector3d(mesh.vertices().row(v)) - x0).dot(across) / width;
  return phi;
}

Eigen::VectorXd randomField(const SurfaceMesh& mesh, double width, unsigned seed) {
  requirePositive(width, "width", ": the spacing W of the level curves, in the mesh's units");
  const auto& V = mesh.vertices();
  const double extent = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, extent / width);
  Eigen::VectorXd phi(mesh.numVertices());
  for (int v = 0; v < phi.size(); ++v) phi[v] = U(rng);
  return phi;
}

}  // namespace geopat
