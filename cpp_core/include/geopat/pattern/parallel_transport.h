// Geodesic patterns by the parallel transport method (thesis Algorithm 1; Pottmann et al. 2010):
// geodesics leaving a source geodesic at arc-length spacing W under a transported direction.
#pragma once
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "geopat/pattern/pattern.h"

namespace geopat {

struct ParallelTransportOptions {
  double width = 1.0;       ///< W: the arc-length spacing of the stations on the source
  double angle = M_PI / 2;  ///< α, radians: angle of the traced geodesics to the source
  /// Longest stretch of the source and of each traced geodesic, each way from its start.
  double maxLength = std::numeric_limits<double>::infinity();
  int maxCurves = 10000;  ///< refuse patterns with more curves (protects against a tiny W)
  /// Measure the spacing between neighbours (SpacingOptions.step 0: the mean edge length).
  bool measure = true;
};

/// The pattern of geodesics leaving the source geodesic through `start` in `direction`.
Pattern parallelTransportPattern(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                                 const ParallelTransportOptions& options = {});

/// The longest a geodesic of a pattern at spacing `width` is traced, each way: area / width (the
/// length whose strip of that width covers the surface) and at most four bounding-box
/// diagonals. Bounds the curves on closed surfaces, where a geodesic may never end.
double longestCurve(const SurfaceMesh& mesh, double width);

/// A geodesic traced both ways from a point and joined into one curve, in the tracers'
/// convention; `startArc` receives the arc length of the start on it. A geodesic that closes
/// on itself (on a closed surface) is traced once round, from the start.
MeshCurve traceBothWays(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                        double maxLength, double* startArc = nullptr);

}  // namespace geopat
