// Geodesic patterns by the level-set method (Pottmann et al. 2010; thesis section 4.3): one scalar
// phi per vertex whose level sets phi = k are geodesics at surface spacing W.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geopat/pattern/spacing.h"

namespace geopat {

struct LevelSetOptions {
  double width = 1.0;      ///< W: the spacing of the level sets phi = k (so |grad phi| = 1/W)
  double lambda = 0.01;    ///< weight of the regularity term F_Delta
  double nu = 1.0;         ///< weight of the constant-width term F_w
  int maxIterations = 500; ///< L-BFGS iterations
  double relativeTolerance = 1e-10;  ///< stop when F changes by less than this fraction
};

/// The energy F = F_k + lambda F_Delta + nu F_w of a scalar field on a mesh, with its analytic
/// gradient: F_k = sum_v A(v) div(grad phi / |grad phi|)(v)^2 (geodesic curvature of the level
/// sets, the divergence at a vertex being the integrated divergence over A(v)),
/// F_Delta = area(S) sum_v A(v) (Delta phi(v))^2, F_w = sum_f area(f) (|grad phi(f)| - 1/W)^2.
/// F_k and F_Delta sum over interior vertices: at the boundary both measure the flux through it.
class LevelSetEnergy {
 public:
  LevelSetEnergy(const SurfaceMesh& mesh, const LevelSetOptions& options);
  ~LevelSetEnergy();
  LevelSetEnergy(const LevelSetEnergy&) = delete;
  LevelSetEnergy& operator=(const LevelSetEnergy&) = delete;

  struct Terms {
    double curvature = 0, regularity = 0, width = 0, total = 0;
  };
  /// The energy at phi; fills grad (dF/dphi) when it is not null.
  Terms evaluate(const Eigen::VectorXd& phi, Eigen::VectorXd* grad = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct LevelSetResult {
  Eigen::VectorXd phi;                 ///< the optimised field
  std::vector<double> energy;          ///< the best F so far, after each evaluation that improved it
  LevelSetEnergy::Terms initial, final;
  std::vector<std::vector<MeshCurve>> levels;  ///< per level k (ascending), its joined polylines
  std::vector<int> levelValues;        ///< the k of each level
};

/// Minimises the energy from phi0 with nlopt's L-BFGS and extracts the level sets phi = k.
LevelSetResult levelSetPattern(const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, const LevelSetOptions& options = {});

/// The joined polylines of the level set phi = value (each a MeshCurve in the tracers' convention).
std::vector<MeshCurve> extractLevelSet(const SurfaceMesh& mesh, const Eigen::VectorXd& phi, double value);

}  // namespace geopat
