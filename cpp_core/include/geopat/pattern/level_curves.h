// The level curves of a piecewise-linear scalar field on a mesh.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/mesh/mesh_curve.h"

namespace geopat {

/// The joined polylines of the level set phi = value (each a MeshCurve in the tracers' convention),
/// ordered along the level: open ones start on the boundary, closed ones repeat their first point.
std::vector<MeshCurve> extractLevelSet(const SurfaceMesh& mesh, const Eigen::VectorXd& phi, double value);

}  // namespace geopat
