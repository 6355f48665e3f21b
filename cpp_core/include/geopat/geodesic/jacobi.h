// Jacobi fields along a geodesic: how neighbouring geodesics spread, w'' + K(s) w = 0.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct JacobiOptions {
  /// Take K from the exact surface when the mesh has one; else the mesh's vertex Gaussian
  /// curvature (angle defect over area), interpolated across faces.
  bool exact = true;
  /// Runge-Kutta substeps per curve segment.
  int substeps = 4;
};

struct JacobiField {
  std::vector<double> s;    ///< arc length at the curve's points
  std::vector<double> K;    ///< Gaussian curvature there
  std::vector<double> w1;   ///< solution with w(0) = 1, w'(0) = 0
  std::vector<double> w2;   ///< solution with w(0) = 0, w'(0) = 1
  double a = 0, b = 0;      ///< least-squares combination a w1 + b w2 of the target width
  std::vector<double> fit;  ///< a w1 + b w2 at the points (empty without a target)
  double rmsError = 0;      ///< root mean square of fit - target, weighted by arc length
};

/// Both fundamental solutions of the Jacobi equation along a geodesic given as surface points
/// (for example a trace), and, if `target` holds one width per point, the combination that best
/// fits it: the first-order prediction of the neighbouring geodesic at that distance.
JacobiField jacobiField(const SurfaceMesh& mesh, const std::vector<SurfacePoint>& geodesic,
                        const std::vector<double>& target = {}, const JacobiOptions& options = {});

}  // namespace geopat
