// The steps the evolution methods share (evolution.cpp, piecewise_evolution.cpp, fit_geodesic.cpp):
// stations along a curve, the targets at distance W from it, the offset geodesic a fit varies,
// and the two-parameter BOBYQA fit. Internal to the core: not installed, not bound.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "geopat/mesh/mesh_curve.h"

namespace geopat {
struct EvolutionOptions;
}

namespace geopat::evolution {

/// Checks the options both evolution methods share; `curvesName` is the Python name of the curve
/// limit (max_curves, or max_rows for the piecewise method).
void checkOptions(const EvolutionOptions& o, const char* curvesName);

/// The polyline of a curve in space.
std::vector<Eigen::Vector3d> positions(const SurfaceMesh& m, const MeshCurve& c);

/// Distance from p to the polyline P.
double pointToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& P);

/// Arc length on P of the point nearest to p; its distance in *dist when given.
double footArc(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& P, double* dist = nullptr);

/// A station on a curve: its surface point, the unit tangent there and the arc length.
struct Station {
  SurfacePoint p;
  Eigen::Vector3d T;
  double s;
};

/// Stations every `step` of arc length along c, the first at step / 2.
std::vector<Station> stations(const SurfaceMesh& m, const MeshCurve& c, double step);

/// The ends of the geodesics of length W from each station along side * (n x T), side = ±1
/// (left or right of the curve). reached[j] is false where the geodesic met the border first.
struct Targets {
  std::vector<Eigen::Vector3d> points;  ///< one per station (unset where not reached)
  std::vector<char> reached;
  size_t count = 0;  ///< stations reached
};
Targets targetsAtDistance(const SurfaceMesh& m, const std::vector<Station>& st, int side, double W);

/// Whether so few stations reach distance W (fewer than 3 or than minStations of them) that the
/// rest of the surface is narrower than a strip.
bool tooFewReached(const Targets& t, size_t stations, double minStations);

/// The geodesic through the point at signed distance d along the perpendicular `perp` from p,
/// at angle theta (turning by `turn` = ±1) from the tangent T carried along that perpendicular.
/// Its start point and direction in *start and *direction when given.
MeshCurve offsetGeodesic(const SurfaceMesh& m, const SurfacePoint& p, const Eigen::Vector3d& T,
                         const Eigen::Vector3d& perp, double d, double theta, double turn, double maxLength,
                         SurfacePoint* start = nullptr, Eigen::Vector3d* direction = nullptr);

/// Mean squared distance of the points to a curve.
double meanSquaredDistance(const SurfaceMesh& m, const std::vector<const Eigen::Vector3d*>& points, const MeshCurve& c);

/// BOBYQA on f(x0, x1) within bounds; nlopt's stops on round-off or limits are not failures
/// (the caller keeps the best point it evaluated).
void minimize2(const std::function<double(double, double)>& f, std::vector<double> x, const std::vector<double>& lo,
               const std::vector<double>& hi, const std::vector<double>& step, const std::vector<double>& xtol,
               int maxEvaluations);

/// The geodesic best fitting the targets (least mean squared distance) among those leaving the
/// perpendicular to side (±1) at the station `mid` at a distance in [0.3 W, 2 W], at an angle in
/// [-0.6, 0.6] radians to the transported tangent, from (d0, theta0); its cost in *cost.
MeshCurve fitOffsetGeodesic(const SurfaceMesh& m, const Station& mid, int side,
                            const std::vector<const Eigen::Vector3d*>& targets, double W, double d0, double theta0,
                            double maxLength, int maxEvaluations, double* cost = nullptr);

/// The part of a curve between arc lengths a0 < a1, in the tracers' convention.
MeshCurve trim(const SurfaceMesh& m, const MeshCurve& c, double a0, double a1);

}  // namespace geopat::evolution
