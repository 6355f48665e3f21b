// The Darboux frame of a curve on the surface and its curvatures.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct DarbouxOptions {
  /// Use the exact surface (positions and normals) when the mesh has one; else the mesh with
  /// normals interpolated from the vertex normals.
  bool exact = true;
  /// Resample the curve at this arc-length spacing before differentiating (0: keep the points).
  /// A spacing of a few mesh edges removes the kinks of a curve that crosses edges.
  double spacing = 0;
};

/// Along the curve: T' = κ_g u - κ_n n and n' = κ_n T + τ_g u with u = n × T, the sign of κ_n
/// chosen like the mesh's principal curvatures (positive on a sphere with outward normals).
struct DarbouxFrame {
  std::vector<double> s;                  ///< arc length
  std::vector<Eigen::Vector3d> points;    ///< curve points (on the exact surface if exact)
  std::vector<Eigen::Vector3d> T, n, u;   ///< tangent, surface normal, n × T
  std::vector<double> geodesicCurvature;  ///< κ_g (positive: turning towards u, to the left)
  std::vector<double> normalCurvature;    ///< κ_n
  std::vector<double> geodesicTorsion;    ///< τ_g (zero along lines of curvature)
};

/// The Darboux frame of a curve given as surface points (a trace, a shortest path, or any
/// sequence of surface points along a curve), by finite differences in arc length.
DarbouxFrame darbouxFrame(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& curve,
                          const DarbouxOptions& options = {});

}  // namespace geopat
