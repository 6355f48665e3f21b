#include "geopat/pattern/level_curves.h"

#include <cmath>

#include "geopat/core/error.h"

namespace geopat {

std::vector<MeshCurve> extractLevelSet(const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, double value) {
  const int nf = mesh.numFaces();
  const auto& F = mesh.faces();
  if (phi0.size() != mesh.numVertices()) throw InvalidInput("phi needs one value per vertex");
  // nudge values equal to the level so that every crossing is inside an edge
  Eigen::VectorXd phi = phi0;
  const double tiny = 1e-12 * std::max(1.0, phi.cwiseAbs().maxCoeff());
  for (int v = 0; v < phi.size(); ++v)
    if (phi[v] == value) phi[v] += tiny;
  auto crosses = [&](int f, int k) {
    const double a = phi[F(f, k)] - value, b = phi[F(f, (k + 1) % 3)] - value;
    return (a < 0) != (b < 0);
  };
  auto pointOn = [&](int f, int k) {
    const double a = phi[F(f, k)], b = phi[F(f, (k + 1) % 3)];
    const double t = (value - a) / (b - a);
    SurfacePoint p{f, Eigen::Vector3d::Zero()};
    p.bary[k] = 1 - t;
    p.bary[(k + 1) % 3] = t;
    return p;
  };
  std::vector<char> used(nf, 0);
  std::vector<MeshCurve> out;
  auto walk = [&](int f, int kIn) {
    // from the crossing on edge kIn of face f, through faces
    MeshCurve c;
    c.points.push_back(pointOn(f, kIn));
    for (int guard = 0; guard <= nf; ++guard) {
      used[f] = 1;
      int kOut = -1;
      for (int k = 0; k < 3; ++k)
        if (k != kIn && crosses(f, k)) kOut = k;
      if (kOut < 0) break;
      c.points.push_back(pointOn(f, kOut));  // the segment ending here lies in f
      const int g = mesh.neighbor(f, kOut);
      if (g < 0 || used[g]) break;  // the boundary, or back at the start of a closed loop
      kIn = mesh.neighborEdge(f, kOut);
      f = g;
    }
    if (c.points.size() >= 2) out.push_back(std::move(c));
  };
  // open curves start on the boundary
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (!used[f] && mesh.neighbor(f, k) < 0 && crosses(f, k)) walk(f, k);
  // closed curves
  for (int f = 0; f < nf; ++f)
    if (!used[f])
      for (int k = 0; k < 3; ++k)
        if (crosses(f, k)) {
          walk(f, k);
          break;
        }
  return out;
}

}  // namespace geopat
