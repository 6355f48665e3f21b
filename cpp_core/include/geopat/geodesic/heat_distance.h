// Geodesic distance by the heat method (Crane, Weischedel and Wardetzky 2013), with the sparse
// Cholesky factorisations computed once and reused for every query.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct HeatDistanceOptions {
  /// The triangle count below which refinements = -1 refines once.
  static constexpr int autoRefineBelow = 50'000;
  /// Diffusion time t = timeFactor · h², h the mean edge length of the mesh as given (the
  /// paper's choice, 1), whatever the refinement below.
  double timeFactor = 1.0;
  /// Build the operators on the intrinsic Delaunay triangulation (edge flips on the same
  /// vertices and metric): robust on meshes with obtuse or thin triangles.
  bool intrinsicDelaunay = false;
  /// On meshes with boundary, average the heat flow with Neumann and with Dirichlet boundary
  /// conditions, which removes most of the error near the boundary.
  bool averageBoundaryConditions = true;
  /// Intrinsic midpoint subdivisions before solving (each multiplies the triangles by 4; the
  /// surface is unchanged); distances are returned at the mesh's own vertices. Solving at half
  /// the edge length for the same t cuts the error (HeatDistance.RefinementReducesTheError).
  /// -1, the default: one below 50,000 triangles, where the mesh's own error is largest and a
  /// refinement costs under a second, none above (there the mesh alone is already as accurate as
  /// geometry-central's heat method, and faster: `make bench`, "heat method" table).
  int refinements = -1;
};

/// Prefactored heat-method solver for one mesh.
class HeatDistanceSolver {
 public:
  explicit HeatDistanceSolver(const SurfaceMesh& mesh, const HeatDistanceOptions& options = {});
  ~HeatDistanceSolver();
  HeatDistanceSolver(const HeatDistanceSolver&) = delete;
  HeatDistanceSolver& operator=(const HeatDistanceSolver&) = delete;

  /// Distance from a set of vertices, per vertex (infinity on components without a source).
  Eigen::VectorXd fromVertices(const std::vector<int>& sources) const;
  /// Distance from surface points (a point set, or the dense points of a curve).
  Eigen::VectorXd fromPoints(const std::vector<SurfacePoint>& sources) const;
  /// Number of edge flips made by the intrinsic Delaunay option.
  int flips() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace geopat
