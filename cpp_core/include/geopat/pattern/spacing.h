// The spacing between two curves on the surface: the length of the geodesic that leaves the
// first curve perpendicularly and meets the second, as a function of arc length.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <vector>

#include "geopat/mesh/surface_mesh.h"
#include "geopat/mesh/mesh_curve.h"

namespace geopat {

struct SpacingOptions {
  /// Arc-length step between the stations on the first curve (0: the mesh's mean edge length).
  double step = 0;
  /// Longest perpendicular geodesic to try (infinity: to the boundary).
  double maxDistance = std::numeric_limits<double>::infinity();
  /// Which side of the first curve to look on: +1 its left (n × T), -1 its right, 0 both (the
  /// nearer hit counts).
  int side = 0;
};

struct SpacingProfile {
  std::vector<double> s;      ///< arc length of the stations along the first curve
  std::vector<double> width;  ///< perpendicular geodesic distance to the second curve (NaN: no hit)
  int hits = 0;               ///< stations whose perpendicular met the second curve
  double min = 0, max = 0, mean = 0;
  double cv = 0;              ///< coefficient of variation: standard deviation / mean
  double sMin = 0, sMax = 0;  ///< where the minimum and the maximum occur
};

/// Recomputes hits, min, max, mean, cv, sMin and sMax of a profile from its stations, keeping
/// those for which keep(station index) holds (all when keep is empty).
void summarize(SpacingProfile& profile, const std::function<bool(size_t)>& keep = {});

/// The area of the strip a profile spans: the sum of its widths times the station step.
double stripArea(const SpacingProfile& profile);

/// Measures the spacing from curve a to curve b at stations along a.
SpacingProfile measureSpacing(const SurfaceMesh& mesh, const MeshCurve& a, const MeshCurve& b,
                              const SpacingOptions& options = {});

/// The same between two rows of pieces (piecewise curves): stations along the pieces of `a` in
/// order (arc length counted on across them), hits on any piece of `b`.
SpacingProfile measureSpacing(const SurfaceMesh& mesh, const std::vector<MeshCurve>& a, const std::vector<MeshCurve>& b,
                              const SpacingOptions& options = {});

}  // namespace geopat
