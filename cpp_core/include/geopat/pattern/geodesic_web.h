// Geodesic webs (thesis section 4.4): several level-set fields optimised together so that their
// levels cross at a prescribed angle; their nodes.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "geopat/pattern/level_set.h"

namespace geopat {

struct WebOptions {
  LevelSetOptions levelSet;  ///< width, weights, solver, limits of every family
  int families = 2;          ///< 2 or 3
  double angle = M_PI / 2;   ///< alpha: the crossing angle (90 deg for two families, 60 deg for three)
  double angleWeight = 1.0;  ///< mu, the weight of F_angle
};

/// A node of a web: where a level of one family crosses a level of another (a gridshell joint).
struct WebNode {
  SurfacePoint point;
  int familyA = 0, familyB = 0;  ///< the two families
  int levelA = 0, levelB = 0;    ///< their level values k
  double angle = 0;              ///< crossing angle of the two curves, radians in [0, pi/2]
};

struct WebResult {
  LevelSetResult fields;  ///< phi of every family stacked; levels and spacing per family
  std::vector<WebNode> nodes;
  double meanAngle = 0, minAngle = 0, maxAngle = 0, angleStd = 0;  ///< crossing angles, radians
};

/// Optimises the families together from their initial fields (each with one value per vertex).
WebResult webPattern(const SurfaceMesh& mesh, const std::vector<Eigen::VectorXd>& phi0, const WebOptions& options = {});

/// Every crossing of an integer level of phi_a with one of phi_b (exact on the piecewise-linear levels).
std::vector<WebNode> webNodes(const SurfaceMesh& mesh, const Eigen::VectorXd& phiA, const Eigen::VectorXd& phiB,
                              int familyA = 0, int familyB = 1);

}  // namespace geopat
