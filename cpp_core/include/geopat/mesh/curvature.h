// Discrete curvatures of a SurfaceMesh.
#pragma once
#include <vector>
#include <Eigen/Core>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct CurvatureOptions {
  /// Smooth the principal-curvature tensor over this many one-ring averaging passes (0: none).
  int smoothingPasses = 0;
};

struct CurvatureResult {
  /// Gaussian curvature: angle defect over mixed Voronoi area. Boundary vertices, where the
  /// defect is not a curvature, take the mean of their interior neighbours (0 if none).
  Eigen::VectorXd gaussian;
  /// Mean curvature from the cotangent Laplacian, H = -<Δx, n>/2 (positive on a sphere with
  /// outward normals). Boundary vertices as above.
  Eigen::VectorXd mean;
  /// Principal curvatures k1 >= k2 from a least-squares fit of the shape operator to the normal
  /// curvatures along the one-ring edges (Taubin 1995 / Meek-Walton style estimator).
  Eigen::VectorXd k1, k2;
  /// Unit principal directions, tangent to the vertex normal.
  Eigen::MatrixX3d d1, d2;
};

/// All curvatures of the mesh at its vertices.
CurvatureResult computeCurvature(const SurfaceMesh& mesh, const CurvatureOptions& options = {});

/// Gaussian curvature at surface points: of the exact surface when the mesh has one, else the
/// vertex values (angle defect / area) interpolated in each point's face.
std::vector<double> gaussianCurvatureAt(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& points);

}  // namespace geopat
