// Straightest geodesics (Polthier and Schmies 1998): the initial value problem on a mesh.
#pragma once
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "geopat/core/progress.h"
#include "geopat/mesh/surface_mesh.h"

namespace geopat {

enum class TraceStop {
  Length,     ///< the requested arc length was reached
  Boundary,   ///< the curve reached the mesh boundary (an edge or a boundary vertex)
  StepLimit,  ///< maxSteps face crossings were made
  Closed,     ///< the curve came back to its start in its start direction (stopWhenClosed)
};

const char* toString(TraceStop s);

struct TraceOptions {
  /// Arc length to trace; infinity traces until the boundary or the step limit.
  double length = std::numeric_limits<double>::infinity();
  /// Largest number of face crossings (edge or vertex passages); guarantees termination. 0:
  /// automatic: 10 million without recording; recorded, 20 per face of the mesh or 8 per mean
  /// edge length of a finite length, between 100,000 and 2 million, so that a trace round a
  /// closed surface records a bounded polyline (StepLimit tells that it stopped there).
  long maxSteps = 0;
  /// A crossing within this fraction of the edge's length from a vertex passes through it.
  double vertexTolerance = 1e-9;
  /// Record the polyline and its surface points (false keeps only the final state).
  bool recordPath = true;
  /// Stop where the curve passes its start again (within closeRadius, 0: the mean edge length)
  /// heading the way it started (within 15 degrees): a closed geodesic on a closed surface.
  bool stopWhenClosed = false;
  double closeRadius = 0;
};

struct TraceResult {
  std::vector<Eigen::Vector3d> points;                       ///< polyline: start, every crossing, end
  std::vector<SurfacePoint> surfacePoints;                   ///< the surface point of every polyline point
  std::vector<int> vertices;                                 ///< mesh vertex passed at each point, or -1
  double length = 0;                                         ///< arc length traced
  SurfacePoint finalPoint;                                   ///< where the trace stopped
  Eigen::Vector3d finalDirection = Eigen::Vector3d::Zero();  ///< unit tangent there
  TraceStop stop = TraceStop::Length;
  long crossings = 0;  ///< edges and vertices crossed
};

/// Traces the straightest geodesic from `start` in the tangent `direction` (a 3D vector,
/// projected onto the surface; it must not be normal to it). Inside a face the curve is
/// straight; across an edge it continues straight in the unfolding; through an interior
/// vertex of total angle θ it leaves so that both sides get θ/2; at the boundary it stops.
TraceResult traceGeodesic(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                          const TraceOptions& options = {});

/// Many traces at once, on `threads` threads (0: all hardware threads). Throws Cancelled when
/// the progress callback returns false; reports progress by traces completed.
std::vector<TraceResult> traceGeodesics(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& starts,
                                        const std::vector<Eigen::Vector3d>& directions,
                                        const TraceOptions& options = {}, int threads = 0,
                                        const ProgressCallback& progress = {});

}  // namespace geopat
