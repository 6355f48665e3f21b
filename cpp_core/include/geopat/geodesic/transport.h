// Discrete parallel transport along curves of surface points: unfolding across each edge, the
// exact Levi-Civita transport of the piecewise-flat metric.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct TransportResult {
  /// The transported vector at every point of the path, in 3D, tangent to that point's face.
  std::vector<Eigen::Vector3d> vectors;
  /// For a closed path (last point equal to the first): the angle (radians, counter-clockwise
  /// about the normal) from the start vector to the vector carried once around, in (-π, π].
  /// For a loop with the surface on its left it equals the enclosed angle defect (mod 2π).
  double holonomy = 0;
  bool closed = false;
};

/// Transports the tangent vector v0 (given at path[0], projected onto its face) along a path
/// of surface points in which consecutive points lie in one face, in two faces that share an
/// edge, or in two faces that share a vertex the path passes through (as traces and shortest
/// paths return them). Through a vertex the vector is carried halfway between the two sides of
/// the vertex, which keeps its angle with a straightest geodesic (Polthier and Schmies).
/// Throws InvalidInput if two consecutive points are further apart: join them with
/// joinWithShortestPaths first.
TransportResult transportAlong(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& path,
                               const Eigen::Vector3d& v0);

/// A path through the given points in which consecutive points are joined by shortest
/// geodesics (closed: back to the first point too), ready for transportAlong.
std::vector<SurfacePoint> joinWithShortestPaths(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& points,
                                                bool closed);

}  // namespace geopat
