#include "geopat/pattern/evolution.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "evolution_steps.h"
#include "geopat/core/error.h"
#include "geopat/geodesic/jacobi.h"

namespace geopat {
namespace {

using namespace evolution;

// The geodesic best fitting the targets at distance W on one side of g (+1 left, -1 right),
// started from the Jacobi-field prediction at the middle reached station; its squared RMS
// deviation in *cost.
MeshCurve nextGeodesic(const SurfaceMesh& mesh, const MeshCurve& g, const std::vector<Station>& st, const Targets& tg,
                       int side, const EvolutionOptions& o, double* cost) {
  const double W = o.width;
  std::vector<size_t> reached;
  std::vector<const Eigen::Vector3d*> tp;
  for (size_t j = 0; j < st.size(); ++j)
    if (tg.reached[j]) reached.push_back(j), tp.push_back(&tg.points[j]);
  const Station& mid = st[reached[reached.size() / 2]];
  // Jacobi prediction of the neighbour at distance W: w = a w1 + b w2 along g
  const std::vector<double> target(g.points.size(), W);
  const JacobiField J = jacobiField(mesh, g.points, target);
  size_t im = std::upper_bound(J.s.begin(), J.s.end(), mid.s) - J.s.begin();
  im = std::clamp<size_t>(im, 1, J.s.size() - 1);
  const double ds = std::max(J.s[im] - J.s[im - 1], 1e-12 * J.s.back() + std::numeric_limits<double>::min());
  const double w0 = std::clamp(J.fit[im - 1], 0.5 * W, 1.5 * W);
  const double dw = (J.fit[im] - J.fit[im - 1]) / ds;
  return fitOffsetGeodesic(mesh, mid, side, tp, W, w0, std::atan(dw), std::min(o.maxLength, longestCurve(mesh, W)),
                           o.maxEvaluations, cost);
}

// Evolves from the source to one side until the surface is covered, no geodesic fits or the
// curve limit is reached; appends the curves (nearest first) and their residuals.
PatternStop evolveSide(const SurfaceMesh& mesh, const MeshCurve& source, int side, const EvolutionOptions& o,
                       double step, std::vector<MeshCurve>& curves, std::vector<double>& residuals) {
  const double W = o.width;
  MeshCurve g = source;
  double swept = 0;  // strip area of the curves so far
  for (int k = 0;; ++k) {
    if (k >= o.maxCurves) return PatternStop::MaxCurves;
    // on a closed surface curves never run out of room: stop once they would cover it
    const std::vector<Eigen::Vector3d> gx = positions(mesh, g);
    for (size_t i = 1; i < gx.size(); ++i) swept += (gx[i] - gx[i - 1]).norm() * W;
    if (swept > 1.05 * mesh.totalArea()) return PatternStop::Covered;
    const std::vector<Station> st = stations(mesh, g, step);
    const Targets tg = targetsAtDistance(mesh, st, side, W);
    if (tooFewReached(tg, st.size(), o.minStations)) return PatternStop::Covered;
    double cost = 0;
    MeshCurve next = nextGeodesic(mesh, g, st, tg, side, o, &cost);
    const double rms = std::sqrt(cost) / W;
    if (!(rms <= o.maxResidual)) return PatternStop::NoFit;
    residuals.push_back(rms);
    curves.push_back(next);
    g = std::move(next);
  }
}

}  // namespace

EvolutionPattern evolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                                  const EvolutionOptions& o) {
  requirePatternWidth(mesh, o.width);
  evolution::checkOptions(o, "max_curves");
  mesh.checkSurfacePoint(start, "pattern start");
  const double W = o.width;
  const double step = o.step > 0 ? o.step : 2 * mesh.meanEdgeLength();
  EvolutionPattern ev;
  const MeshCurve source = traceBothWays(mesh, start, direction, std::min(o.maxLength, longestCurve(mesh, o.width)));
  std::vector<MeshCurve> sides[2];
  for (int si = 0; si < 2; ++si) {
    const int side = si == 0 ? +1 : -1;
    if (o.side != 0 && o.side != side) continue;
    ev.stop[si] = evolveSide(mesh, source, side, o, step, sides[si], ev.residuals);
  }
  // order across the surface: right side (far to near), source, left side
  Pattern& pat = ev.pattern;
  pat.source = source;
  for (auto it = sides[1].rbegin(); it != sides[1].rend(); ++it) pat.curves.push_back(*it);
  pat.curves.push_back(source);
  for (const auto& c : sides[0]) pat.curves.push_back(c);
  measurePattern(mesh, pat, W);
  return ev;
}

}  // namespace geopat
