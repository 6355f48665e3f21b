// Small geometry of the plane (a face's unfolding, the parameter plane), named once.
#pragma once
#include <Eigen/Core>

namespace geopat {

/// The z component of the cross product of two plane vectors: positive when b lies
/// counter-clockwise of a (twice the signed area of the triangle 0, a, b).
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace geopat
