// Initial fields of the level-set method: the signed distance to a source, planes across a
// direction, random values.
#pragma once
#include <Eigen/Core>

#include "geopat/mesh/mesh_curve.h"

namespace geopat {

class HeatDistanceSolver;

/// phi0 = signed geodesic distance to a source curve / W, by the heat method: its levels are
/// already at the spacing W. The sign is + on the left of the curve (n x T). The curve should
/// separate the surface (run from boundary to boundary); where it does not, each region takes
/// the side most of its points next to the curve are on.
Eigen::VectorXd distanceField(const SurfaceMesh& mesh, const HeatDistanceSolver& heat, const MeshCurve& source,
                              double width);
/// phi0 = <x - p, n x d> / W: planes through p across the direction d (d tangent at p, n the normal).
Eigen::VectorXd directionField(const SurfaceMesh& mesh, const SurfacePoint& p, const Eigen::Vector3d& d, double width);
/// phi0 uniform at random in [0, extent / W) (the thesis' start; a fixed seed repeats it).
Eigen::VectorXd randomField(const SurfaceMesh& mesh, double width, unsigned seed = 1);

}  // namespace geopat
