// Geodesic patterns by the evolution method (thesis Algorithms 2 and 3; Pottmann et al. 2010):
// each next geodesic is the one that best fits the points at distance W from the previous one.
#pragma once
#include <Eigen/Core>
#include <limits>
#include <string>

#include "geopat/pattern/parallel_transport.h"

namespace geopat {

struct EvolutionOptions {
  double width = 1.0;  ///< W: the spacing aimed at
  int side = 0;        ///< 0: evolve to both sides of the source; +1 left only; -1 right only
  /// Longest stretch of each geodesic each way from its start.
  double maxLength = std::numeric_limits<double>::infinity();
  int maxCurves = 1000;  ///< most curves to each side
  /// Stop when fewer than this fraction of the stations reach distance W on the surface (the
  /// rest of the surface is narrower than a strip: covered).
  double minStations = 0.25;
  /// Stop when the best fit's RMS deviation from W exceeds this fraction of W (no fit).
  double maxResidual = 0.1;
  int maxEvaluations = 200;  ///< nlopt evaluations per curve
  double step = 0;           ///< station spacing along each curve (0: 2 x mean edge length)
};

struct EvolutionPattern {
  Pattern pattern;                ///< the curves, ordered across the surface, with their spacing
  std::string stopReason;         ///< per side: "covered", "no fit" or "max curves"
  std::vector<double> residuals;  ///< RMS fit deviation from W of each evolved curve
};

/// Evolves geodesics from the source geodesic through `start` in `direction`.
EvolutionPattern evolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                                  const EvolutionOptions& options = {});

}  // namespace geopat

namespace geopat {

struct PiecewiseEvolutionOptions {
  EvolutionOptions evolution;  ///< width, side, lengths, limits (maxCurves counts rows)
  double tolerance = 0.05;     ///< ε: every target of a piece within ε·W of it
  double minPieceLength = 0;   ///< shortest piece (0: 3·W); shorter intervals are stretched to it
  /// Snap a breakpoint to a breakpoint of the previous row within alignment·W before it, so that
  /// the breakpoints of successive rows lie on common transversals (0: no alignment).
  double alignment = 1.0;
};

struct PiecewisePattern {
  std::vector<std::vector<MeshCurve>> rows;      ///< rows[0]: the source; then the pieces of each row
  std::vector<std::vector<double>> breakpoints;  ///< per row: arc lengths of the junctions between its pieces
  std::vector<std::vector<double>> deviation;    ///< per row, per piece: largest target distance / W
  /// Between rows i and i + 1, measured from the one nearer the source; the statistics (hits,
  /// min, max, mean, cv) keep to the stretches that the other row's pieces were fitted to (not
  /// the ends beyond the last target, where a piece may run off).
  std::vector<SpacingProfile> spacing;
  std::string stopReason;
  double coverage = 0;
  int pieces = 0;
};

/// The piecewise evolution method (thesis Algorithm 4): like the evolution method, but where a
/// single geodesic cannot keep every target within ε·W, the row is split at the end of the
/// longest interval that can and continued with a new geodesic from the breakpoint.
PiecewisePattern piecewiseEvolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start,
                                           const Eigen::Vector3d& direction,
                                           const PiecewiseEvolutionOptions& options = {});

}  // namespace geopat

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
