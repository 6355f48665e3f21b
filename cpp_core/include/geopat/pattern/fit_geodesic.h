// The geodesic nearest to a curve given by points on the surface (a source drawn by the user).
#pragma once
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "geopat/mesh/mesh_curve.h"

namespace geopat {

struct GeodesicFit {
  SurfacePoint start;         ///< a point of the fitted geodesic (near the middle of the points)
  Eigen::Vector3d direction;  ///< its tangent there
  MeshCurve curve;            ///< the geodesic, traced both ways
  double rms = 0;             ///< root mean square distance of the points to it
};

/// The geodesic nearest to a curve given by points on the surface (for example an edge the user
/// drew on the face): fitted by its start, on the perpendicular at the middle point, and its
/// angle there (nlopt BOBYQA), minimising the mean squared distance of the points to it.
GeodesicFit fitGeodesic(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& points,
                        double maxLength = std::numeric_limits<double>::infinity(), int maxEvaluations = 300);

}  // namespace geopat
