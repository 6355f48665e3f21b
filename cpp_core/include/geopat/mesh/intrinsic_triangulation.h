// Intrinsic triangulations: triangles known by their edge lengths only, on the vertices of a
// SurfaceMesh and with its metric. The intrinsic Delaunay one has no angle sum opposite an
// edge above π, so its cotangent Laplacian has no negative weights.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct IntrinsicTriangulation {
  std::vector<Eigen::Vector3i> T;  ///< triangles (vertex indices of the mesh), counter-clockwise
  std::vector<Eigen::Vector3d> l;  ///< l[t][k]: length of the edge opposite corner k of T[t]
  int flips = 0;                   ///< edge flips made
};

/// The mesh's own triangles with their lengths.
IntrinsicTriangulation intrinsicTriangulation(const SurfaceMesh& mesh);

/// One step of midpoint subdivision, intrinsically: every triangle into four, a new vertex at
/// the middle of each edge (numbered from nv on, in the order edges are met), the lengths halved.
/// The metric is unchanged: the new triangles lie in the old ones. `numVertices` is updated.
IntrinsicTriangulation subdivide(const IntrinsicTriangulation& t, int& numVertices);

/// The intrinsic Delaunay triangulation by edge flips (Bobenko and Springborn 2007). A flip that
/// would need two edges between the same pair of vertices is skipped.
IntrinsicTriangulation intrinsicDelaunay(const SurfaceMesh& mesh);

}  // namespace geopat
