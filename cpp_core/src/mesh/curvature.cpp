#include "geopat/mesh/curvature.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "geopat/core/error.h"
#include "openmesh_types.h"

namespace geopat {
namespace {

// Boundary vertices take the mean value of their interior neighbours.
template <class Mesh>
void fillBoundary(const SurfaceMesh& sm, const Mesh& m, Eigen::VectorXd& x) {
  for (int v = 0; v < sm.numVertices(); ++v) {
    if (!sm.isBoundaryVertex(v)) continue;
    double sum = 0;
    int n = 0;
    for (auto w : m.vv_range(m.vertex_handle(v)))
      if (!sm.isBoundaryVertex(w.idx())) {
        sum += x[w.idx()];
        ++n;
      }
    x[v] = n ? sum / n : 0.0;
  }
}

}  // namespace

CurvatureResult computeCurvature(const SurfaceMesh& mesh, const CurvatureOptions& options) {
  requireCount(options.smoothingPasses, 0, 1000, "smoothing_passes", ": each pass averages over one ring of neighbours");
  const int nv = mesh.numVertices(), nf = mesh.numFaces();
  const auto& V = mesh.vertices();
  const auto& F = mesh.faces();
  const auto& ang = mesh.cornerAngles();
  const Eigen::VectorXd A = mesh.vertexAreas();
  const Eigen::MatrixX3d N = mesh.vertexNormals();
  CurvatureResult r;

  r.gaussian.resize(nv);
  for (int v = 0; v < nv; ++v) r.gaussian[v] = A[v] > 0 ? (2 * M_PI - mesh.angleSums()[v]) / A[v] : 0.0;

  // Cotangent Laplacian of the positions.
  Eigen::MatrixX3d L = Eigen::MatrixX3d::Zero(nv, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);  // edge opposite corner k
      const double w = 0.5 / std::tan(ang(f, k));
      const Eigen::RowVector3d d = V.row(j) - V.row(i);
      L.row(i) += w * d;
      L.row(j) -= w * d;
    }
  r.mean.resize(nv);
  for (int v = 0; v < nv; ++v) r.mean[v] = A[v] > 0 ? -0.5 * L.row(v).dot(N.row(v)) / A[v] : 0.0;

  const auto& m = SurfaceMeshAccess::mesh(mesh);
  fillBoundary(mesh, m, r.gaussian);
  fillBoundary(mesh, m, r.mean);

  // Shape-operator fit to the normal curvatures along one-ring edges.
  std::vector<Eigen::Matrix2d> II(nv, Eigen::Matrix2d::Zero());
  std::vector<Eigen::Vector3d> T1(nv), T2(nv);
  for (int v = 0; v < nv; ++v) {
    const Eigen::Vector3d n = N.row(v);
    Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    T1[v] = t1;
    T2[v] = t2;
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    int count = 0;
    for (auto w : m.vv_range(m.vertex_handle(v))) {
      const Eigen::Vector3d e = V.row(w.idx()) - V.row(v);
      const double len2 = e.squaredNorm();
      const Eigen::Vector3d t = e - e.dot(n) * n;
      if (t.norm() < 1e-14 * std::sqrt(len2)) continue;
      const double kn = -2.0 * n.dot(e) / len2;  // sign: positive on a sphere, outward n
      const double x = t.dot(t1) / t.norm(), y = t.dot(t2) / t.norm();
      const Eigen::Vector3d row(x * x, 2 * x * y, y * y);
      M += row * row.transpose();
      b += row * kn;
      ++count;
    }
    if (count >= 3) {
      const Eigen::Vector3d abc = M.ldlt().solve(b);
      II[v] << abc[0], abc[1], abc[1], abc[2];
    }
  }
  for (int pass = 0; pass < options.smoothingPasses; ++pass) {
    std::vector<Eigen::Matrix2d> next(II);
    for (int v = 0; v < nv; ++v) {
      // Express neighbours' tensors in v's tangent frame (project their 3D tensors).
      Eigen::Matrix3d S = T1[v] * T1[v].transpose() * II[v](0, 0) +
                          (T1[v] * T2[v].transpose() + T2[v] * T1[v].transpose()) * II[v](0, 1) +
                          T2[v] * T2[v].transpose() * II[v](1, 1);
      int n = 1;
      for (auto w : m.vv_range(m.vertex_handle(v))) {
        const int j = w.idx();
        S += T1[j] * T1[j].transpose() * II[j](0, 0) +
             (T1[j] * T2[j].transpose() + T2[j] * T1[j].transpose()) * II[j](0, 1) +
             T2[j] * T2[j].transpose() * II[j](1, 1);
        ++n;
      }
      S /= n;
      next[v] << T1[v].dot(S * T1[v]), T1[v].dot(S * T2[v]), T2[v].dot(S * T1[v]), T2[v].dot(S * T2[v]);
    }
    II.swap(next);
  }
  r.k1.resize(nv);
  r.k2.resize(nv);
  r.d1.resize(nv, 3);
  r.d2.resize(nv, 3);
  for (int v = 0; v < nv; ++v) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(II[v]);
    // eigenvalues ascending: k2 = smaller, k1 = larger
    r.k2[v] = es.eigenvalues()[0];
    r.k1[v] = es.eigenvalues()[1];
    const Eigen::Vector2d e1 = es.eigenvectors().col(1), e2 = es.eigenvectors().col(0);
    r.d1.row(v) = (e1[0] * T1[v] + e1[1] * T2[v]).normalized();
    r.d2.row(v) = (e2[0] * T1[v] + e2[1] * T2[v]).normalized();
  }
  return r;
}

}  // namespace geopat

namespace geopat {

std::vector<double> gaussianCurvatureAt(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& points) {
  std::vector<double> out;
  out.reserve(points.size());
  if (mesh.hasExactSurface() && mesh.hasParameters()) {
    for (const SurfacePoint& p : points) {
      mesh.checkSurfacePoint(p, "curvature point");
      const Eigen::Vector2d uv = mesh.parameters(p);
      out.push_back(mesh.exactSurface(p.face)->gaussianCurvature(uv.x(), uv.y()));
    }
    return out;
  }
  const Eigen::VectorXd K = computeCurvature(mesh).gaussian;
  const auto& F = mesh.faces();
  for (const SurfacePoint& p : points) {
    mesh.checkSurfacePoint(p, "curvature point");
    double k = 0;
    for (int c = 0; c < 3; ++c) k += p.bary[c] * K[F(p.face, c)];
    out.push_back(k);
  }
  return out;
}

}  // namespace geopat
