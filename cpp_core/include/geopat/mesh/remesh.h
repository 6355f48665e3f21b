// Isotropic remeshing of a mesh that lies on a parametric surface (Botsch and Kobbelt 2004,
// with every new or moved vertex placed on the exact surface through its parameters).
#pragma once
#include <Eigen/Core>

#include "geopat/occ/exact_surface.h"

namespace geopat {

struct RemeshOptions {
  double targetEdgeLength = 0;  ///< target length L (> 0): edges end up within [4/5 L, 4/3 L]
  int iterations = 8;           ///< split / collapse / flip / relax rounds
};

struct ParameterisedMesh {
  Eigen::MatrixX3d V;   ///< vertices, on the surface
  Eigen::MatrixX3i F;   ///< triangles, counter-clockwise in the parameter plane
  Eigen::MatrixX2d UV;  ///< parameters per vertex (no seam inside the mesh)
};

/// Remeshes towards equilateral triangles of edge length L: splits long edges, collapses short
/// ones, flips edges to the Delaunay condition and relaxes interior vertices tangentially.
/// Boundary vertices stay on the boundary (new ones are projected onto the trimming curves).
/// No triangle is allowed to fold over in the parameter plane.
ParameterisedMesh remeshOnSurface(const ParameterisedMesh& mesh, const ExactSurface& surface,
                                  const RemeshOptions& options);

}  // namespace geopat
