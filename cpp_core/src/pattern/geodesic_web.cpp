#include "geopat/pattern/geodesic_web.h"

#include <algorithm>
#include <cmath>

#include "geopat/core/error.h"

namespace geopat {

std::vector<WebNode> webNodes(const SurfaceMesh& mesh, const Eigen::VectorXd& phiA, const Eigen::VectorXd& phiB,
                              int familyA, int familyB) {
  const int nv = mesh.numVertices();
  if (phiA.size() != nv || phiB.size() != nv) throw InvalidInput("each web field needs one value per vertex");
  const auto& F = mesh.faces();
  const auto& V = mesh.vertices();
  std::vector<WebNode> nodes;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    Eigen::Vector3d a, b;
    for (int k = 0; k < 3; ++k) a[k] = phiA[F(f, k)], b[k] = phiB[F(f, k)];
    Eigen::Matrix3d M;
    M.row(0).setOnes();
    M.row(1) = a.transpose();
    M.row(2) = b.transpose();
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(M);
    if (!(std::abs(lu.determinant()) > 1e-14 * (a.cwiseAbs().maxCoeff() + 1) * (b.cwiseAbs().maxCoeff() + 1))) continue;
    // the in-face gradients give the crossing angle
    const Eigen::Vector3d P0 = V.row(F(f, 0)), P1 = V.row(F(f, 1)), P2 = V.row(F(f, 2));
    const Eigen::Vector3d n = mesh.faceNormals().row(f);
    const double A2 = (P1 - P0).cross(P2 - P0).norm();
    auto grad = [&](const Eigen::Vector3d& s) {
      return Eigen::Vector3d((s[0] * n.cross(P2 - P1) + s[1] * n.cross(P0 - P2) + s[2] * n.cross(P1 - P0)) / A2);
    };
    const Eigen::Vector3d ga = grad(a).normalized(), gb = grad(b).normalized();
    const double angle = std::acos(std::min(1.0, std::abs(ga.dot(gb))));
    for (double k = std::ceil(a.minCoeff()); k <= a.maxCoeff(); ++k)
      for (double l = std::ceil(b.minCoeff()); l <= b.maxCoeff(); ++l) {
        const Eigen::Vector3d w = lu.solve(Eigen::Vector3d(1, k, l));
        if (w.minCoeff() < 0) continue;
        // on an edge: count it in one of its two faces only
        bool mine = true;
        for (int c = 0; c < 3; ++c)
          if (w[c] == 0) {
            const int g = mesh.neighbor(f, (c + 1) % 3);
            if (g >= 0 && g < f) mine = false;
          }
        if (!mine) continue;
        WebNode nd;
        nd.point = SurfacePoint{f, w};
        nd.familyA = familyA, nd.familyB = familyB;
        nd.levelA = static_cast<int>(k), nd.levelB = static_cast<int>(l);
        nd.angle = angle;
        nodes.push_back(nd);
      }
  }
  return nodes;
}

WebResult webPattern(const SurfaceMesh& mesh, const std::vector<Eigen::VectorXd>& phi0, const WebOptions& options) {
  const int m = static_cast<int>(phi0.size());
  if (m < 2 || m > 3)
    throw InvalidInput("phi0 holds " + std::to_string(m) +
                       " field(s): a geodesic web needs 2 or 3, one initial field per family");
  if (m != options.families) throw InvalidInput("phi0: give one initial field per web family");
  const int nv = mesh.numVertices();
  Eigen::VectorXd x0(m * nv);
  for (int i = 0; i < m; ++i) {
    if (phi0[i].size() != nv)
      throw InvalidInput("phi0[" + std::to_string(i) + "] has " + std::to_string(phi0[i].size()) + " values for " +
                         std::to_string(nv) + " vertices: give one value per vertex");
    x0.segment(i * nv, nv) = phi0[i];
  }
  const LevelSetEnergy E(mesh, options.levelSet, m, options.angle, options.angleWeight);
  WebResult w;
  w.fields = minimiseLevelSetEnergy(E, x0, options.levelSet);
  extractLevels(mesh, w.fields, m, options.levelSet.width);
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      auto nd = webNodes(mesh, w.fields.phi.segment(i * nv, nv), w.fields.phi.segment(j * nv, nv), i, j);
      w.nodes.insert(w.nodes.end(), nd.begin(), nd.end());
    }
  if (!w.nodes.empty()) {
    double s = 0, s2 = 0;
    w.minAngle = M_PI, w.maxAngle = 0;
    for (const WebNode& nd : w.nodes) {
      s += nd.angle, s2 += nd.angle * nd.angle;
      w.minAngle = std::min(w.minAngle, nd.angle);
      w.maxAngle = std::max(w.maxAngle, nd.angle);
    }
    const double n = static_cast<double>(w.nodes.size());
    w.meanAngle = s / n;
    w.angleStd = std::sqrt(std::max(0.0, s2 / n - w.meanAngle * w.meanAngle));
  }
  return w;
}

}  // namespace geopat
