// The exact (CAD) surface behind a mesh, seen through a plain interface: no OpenCASCADE types
// here, so that any translation unit may include it.
#pragma once
#include <Eigen/Core>

namespace geopat {

/// A parametric surface S(u, v) with derivatives and point projection.
class ExactSurface {
 public:
  virtual ~ExactSurface() = default;
  /// S(u, v).
  virtual Eigen::Vector3d point(double u, double v) const = 0;
  /// S, S_u, S_v at (u, v), returned as columns 0, 1, 2.
  virtual Eigen::Matrix3d firstDerivatives(double u, double v) const = 0;
  /// Gaussian curvature at (u, v) (independent of the orientation).
  virtual double gaussianCurvature(double u, double v) const = 0;
  /// The largest absolute principal curvature at (u, v); 0 where it is undefined (a pole).
  virtual double maxCurvature(double u, double v) const = 0;
  /// The parameters of the surface point closest to p, by Newton iteration started at uv0
  /// (a local projection: uv0 must lie near the answer, as interpolated mesh parameters do).
  virtual Eigen::Vector2d project(const Eigen::Vector3d& p, const Eigen::Vector2d& uv0) const = 0;
  /// The parameter rectangle (u0, u1, v0, v1) of the face.
  virtual Eigen::Vector4d bounds() const = 0;
  /// The point of the face's boundary (its trimming curves in the parameter plane) nearest to
  /// uv, in parameters; uv itself when the face has no boundary curves.
  virtual Eigen::Vector2d projectToBoundary(const Eigen::Vector2d& uv) const = 0;
  /// Whether the face has the point of parameters uv (inside its boundary or on it); by default,
  /// whether uv lies in the parameter rectangle.
  virtual bool contains(const Eigen::Vector2d& uv) const {
    const Eigen::Vector4d b = bounds();
    return uv[0] >= b[0] && uv[0] <= b[1] && uv[1] >= b[2] && uv[1] <= b[3];
  }
};

}  // namespace geopat
