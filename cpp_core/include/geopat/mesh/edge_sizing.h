// The edge length a mesh aims at, from the surface's local curvature. A plain header.
#pragma once
#include <algorithm>
#include <cmath>

namespace geopat {

/// Local target edge length: at most maxLength; where the surface curves (principal curvature
/// k), short enough that an edge turns the normal by at most maxTurningAngle and leaves a
/// chord error of at most deflection; never below minLength.
struct EdgeSizing {
  double maxLength = 0;        ///< the longest edge (model units), > 0
  double maxTurningAngle = 0;  ///< radians an edge may span on a curve of curvature k; 0: no limit
  double deflection = 0;       ///< largest chord error; 0: no limit
  double minLength = 0;        ///< the shortest target, bounding the refinement near poles

  double at(double k) const {
    double L = maxLength;
    if (k > 0 && std::isfinite(k)) {
      if (maxTurningAngle > 0) L = std::min(L, maxTurningAngle / k);
      if (deflection > 0) L = std::min(L, std::sqrt(8.0 * deflection / k));
    }
    return std::max(L, minLength);
  }
};

}  // namespace geopat
