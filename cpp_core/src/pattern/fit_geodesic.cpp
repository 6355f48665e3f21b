#include "geopat/pattern/fit_geodesic.h"

#include <cmath>
#include <limits>

#include "evolution_steps.h"
#include "geopat/core/error.h"

namespace geopat {

using namespace evolution;

GeodesicFit fitGeodesic(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& points, double maxLength,
                        int maxEvaluations) {
  if (points.size() < 2)
    throw InvalidInput("points must hold at least two points to fit a geodesic to (got " +
                       std::to_string(points.size()) + ")");
  requirePositive(maxLength, "max_length", " (inf: as long as the surface allows)", true);
  for (const auto& p : points)
    if (!p.allFinite()) throw InvalidInput("points must be finite: a geodesic fit needs finite points");
  double extent = 0;
  for (size_t i = 1; i < points.size(); ++i) extent += (points[i] - points[i - 1]).norm();
  if (!(extent > 0)) throw InvalidInput("the points to fit a geodesic to coincide: give a curve");
  const size_t im = points.size() / 2;
  const SurfacePoint mid = mesh.closestPoint(points[im]);
  const Eigen::Vector3d n = mesh.faceNormals().row(mid.face);
  // the curve's tangent at its middle, in the surface
  Eigen::Vector3d T = points[std::min(im + 1, points.size() - 1)] - points[im > 0 ? im - 1 : 0];
  T = (T - T.dot(n) * n).normalized();
  const Eigen::Vector3d side = n.cross(T);
  GeodesicFit best;
  best.rms = std::numeric_limits<double>::infinity();
  std::vector<const Eigen::Vector3d*> tp;
  for (const auto& p : points) tp.push_back(&p);
  const double span = 0.25 * extent;
  minimize2(
      [&](double d, double theta) {
        SurfacePoint s0;
        Eigen::Vector3d dir;
        MeshCurve c = offsetGeodesic(mesh, mid, T, side, d, theta, +1, maxLength, &s0, &dir);
        const double ms = meanSquaredDistance(mesh, tp, c);
        if (std::sqrt(ms) < best.rms) best = GeodesicFit{s0, dir, std::move(c), std::sqrt(ms)};
        return ms;
      },
      {0.0, 0.0}, {-span, -0.8}, {span, 0.8}, {0.01 * extent, 0.02}, {1e-7 * extent, 1e-8}, maxEvaluations);
  return best;
}

}  // namespace geopat
