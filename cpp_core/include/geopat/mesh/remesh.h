// Isotropic remeshing of a mesh that lies on a parametric surface (Botsch and Kobbelt 2004,
// with every new or moved vertex placed on the exact surface through its parameters).
#pragma once
#include <Eigen/Core>

#include "geopat/mesh/edge_sizing.h"
#include "geopat/mesh/exact_surface.h"

namespace geopat {

struct RemeshOptions {
  /// Target length L per vertex (maxLength > 0), from the surface's curvature there: an edge
  /// ends up within [4/5 L, 4/3 L] of the smaller of its two ends' targets.
  EdgeSizing sizing;
  int iterations = 8;  ///< split / collapse / flip / relax rounds
  /// Refuse (InvalidInput) as soon as the mesh would have more vertices than this; 0: no bound.
  int maxVertices = 0;
};

struct ParameterisedMesh {
  Eigen::MatrixX3d V;   ///< vertices, on the surface
  Eigen::MatrixX3i F;   ///< triangles, counter-clockwise in the parameter plane
  Eigen::MatrixX2d UV;  ///< parameters per vertex (no seam inside the mesh)
  Eigen::VectorXi tag;  ///< optional per-vertex tag, carried to the result (new vertices: 0)
};

/// Remeshes towards equilateral triangles of edge length L: splits long edges, collapses short
/// ones, flips edges to the Delaunay condition and relaxes interior vertices tangentially.
/// The boundary stays as it is (refine it on the trimming curves first). Degenerate triangles
/// (zero area in the parameter plane) are flipped away or, on the boundary, dropped. No
/// triangle is allowed to fold over in the parameter plane.
ParameterisedMesh remeshOnSurface(const ParameterisedMesh& mesh, const ExactSurface& surface,
                                  const RemeshOptions& options);

}  // namespace geopat
