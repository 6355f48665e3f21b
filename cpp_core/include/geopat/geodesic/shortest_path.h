// Shortest geodesics (the boundary value problem): the locally shortest path between two
// surface points, straight across every edge once unfolded, bending only at vertices whose
// angle on the other side is at least π (saddle vertices) or at boundary vertices.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct ShortestPathOptions {
  /// Largest number of rerouting rounds (each strictly shortens the path).
  int maxIterations = 100000;
  /// A vertex is bent around only if the angle on the other side is below π - angleTolerance.
  double angleTolerance = 1e-9;
};

struct ShortestPathResult {
  std::vector<Eigen::Vector3d> points;  ///< start, every edge crossing and vertex corner, end
  /// The surface point of every polyline point. Consecutive points share a face, an edge or a
  /// vertex (each crossing is given in the face the path leaves), as transportAlong needs.
  std::vector<SurfacePoint> surfacePoints;
  std::vector<int> vertices;  ///< mesh vertex at each point, or -1
  std::vector<int> faces;     ///< the strip of faces the path runs through, in order
  double length = 0;
  int iterations = 0;  ///< rerouting rounds used
};

/// Prefactored solver for many queries on one mesh: builds the search graph (mesh edges and
/// unfolded diagonals of adjacent faces) once.
class ShortestPathSolver {
 public:
  explicit ShortestPathSolver(const SurfaceMesh& mesh);
  ~ShortestPathSolver();
  ShortestPathSolver(const ShortestPathSolver&) = delete;
  ShortestPathSolver& operator=(const ShortestPathSolver&) = delete;
  /// See shortestPath.
  ShortestPathResult solve(const SurfacePoint& a, const SurfacePoint& b, const ShortestPathOptions& options = {}) const;

 private:
  struct Graph;
  const SurfaceMesh& mesh_;
  std::unique_ptr<Graph> graph_;
};

/// The locally shortest geodesic from a to b: a Dijkstra path on the edges gives a strip of
/// faces; the funnel algorithm finds the shortest path inside the unfolded strip; wherever the
/// path bends around an interior vertex whose other side spans less than π, the strip is
/// rerouted around that side, until no such vertex is left. Throws InvalidInput for points off
/// the mesh, on different components, or coinciding.
ShortestPathResult shortestPath(const SurfaceMesh& mesh, const SurfacePoint& a, const SurfacePoint& b,
                                const ShortestPathOptions& options = {});

}  // namespace geopat
