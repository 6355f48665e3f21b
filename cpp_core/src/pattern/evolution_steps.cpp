#include "evolution_steps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "geopat/core/error.h"
#include "geopat/geodesic/trace.h"
#include "geopat/pattern/evolution.h"
#include "geopat/geodesic/transport.h"
#include "geopat/pattern/parallel_transport.h"

namespace geopat::evolution {

void checkOptions(const EvolutionOptions& o, const char* curvesName) {
  if (o.side < -1 || o.side > 1)
    throw InvalidInput("side must be -1 (right only), 0 (both sides) or +1 (left only); got " + std::to_string(o.side));
  requirePositive(o.maxLength, "max_length", " (inf: as long as the surface allows)", true);
  requireCount(o.maxCurves, 1, 100000, curvesName, " to each side of the source");
  requirePositive(o.maxResidual, "max_residual", ": the largest RMS deviation from the width, as a fraction of it");
}


double pointToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& P) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < P.size(); ++i) {
    const Eigen::Vector3d e = P[i + 1] - P[i];
    const double t = std::clamp((p - P[i]).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (P[i] + t * e - p).squaredNorm());
  }
  return std::sqrt(best);
}

std::vector<Eigen::Vector3d> positions(const SurfaceMesh& m, const MeshCurve& c) {
  std::vector<Eigen::Vector3d> X;
  X.reserve(c.points.size());
  for (const auto& p : c.points) X.push_back(m.position(p));
  return X;
}

std::vector<Station> stations(const SurfaceMesh& m, const MeshCurve& c, double step) {
  std::vector<Station> out;
  double acc = 0, next = 0.5 * step;
  for (size_t i = 1; i < c.points.size(); ++i) {
    const Eigen::Vector3d a = m.position(c.points[i - 1]), b = m.position(c.points[i]);
    const double len = (b - a).norm();
    if (len <= 0) continue;
    while (next <= acc + len) {
      const Eigen::Vector3d x = a + (next - acc) / len * (b - a);
      out.push_back(Station{m.pointInFace(c.points[i].face, x), (b - a) / len, next});
      next += step;
    }
    acc += len;
  }
  return out;
}

Targets targetsAtDistance(const SurfaceMesh& m, const std::vector<Station>& st, int side, double W) {
  Targets out;
  out.points.resize(st.size());
  out.reached.assign(st.size(), 0);
  TraceOptions perp;
  perp.length = W;
  for (size_t j = 0; j < st.size(); ++j) {
    const Eigen::Vector3d n = m.faceNormals().row(st[j].p.face);
    const TraceResult t = traceGeodesic(m, st[j].p, side * n.cross(st[j].T), perp);
    if (t.stop == TraceStop::Length) out.points[j] = t.points.back(), out.reached[j] = 1, ++out.count;
  }
  return out;
}

bool tooFewReached(const Targets& t, size_t stations, double minStations) {
  return stations == 0 || t.count < std::max<size_t>(3, size_t(minStations * stations));
}

MeshCurve offsetGeodesic(const SurfaceMesh& m, const SurfacePoint& p, const Eigen::Vector3d& T,
                         const Eigen::Vector3d& perp, double d, double theta, double turn, double maxLength,
                         SurfacePoint* start, Eigen::Vector3d* direction) {
  TraceOptions to;
  to.length = std::max(std::abs(d) * (1 + 1e-12), std::numeric_limits<double>::min());  // any mesh scale
  const TraceResult t = traceGeodesic(m, p, d >= 0 ? perp : Eigen::Vector3d(-perp), to);
  const Eigen::Vector3d Tt = transportAlong(m, t.surfacePoints, T).vectors.back().normalized();
  const Eigen::Vector3d n = m.faceNormals().row(t.finalPoint.face);
  const Eigen::Vector3d dir = std::cos(theta) * Tt + std::sin(theta) * turn * n.cross(Tt);
  if (start) *start = t.finalPoint;
  if (direction) *direction = dir;
  return traceBothWays(m, t.finalPoint, dir, maxLength);
}

double meanSquaredDistance(const SurfaceMesh& m, const std::vector<const Eigen::Vector3d*>& points,
                           const MeshCurve& c) {
  const std::vector<Eigen::Vector3d> X = positions(m, c);
  double sum = 0;
  for (const Eigen::Vector3d* p : points) {
    const double e = pointToPolyline(*p, X);
    sum += e * e;
  }
  return points.empty() ? 0.0 : sum / points.size();
}

void minimize2(const std::function<double(double, double)>& f, std::vector<double> x, const std::vector<double>& lo,
               const std::vector<double>& hi, const std::vector<double>& step, const std::vector<double>& xtol,
               int maxEvaluations) {
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_xtol_abs(xtol);
  opt.set_maxeval(maxEvaluations);
  opt.set_initial_step(step);
  std::function<double(double, double)> objective = f;
  opt.set_min_objective(
      [](const std::vector<double>& xx, std::vector<double>&, void* data) {
        return (*static_cast<std::function<double(double, double)>*>(data))(xx[0], xx[1]);
      },
      &objective);
  double fmin = 0;
  try {
    opt.optimize(x, fmin);
  } catch (const nlopt::roundoff_limited&) {
    // as close as round-off allows: the caller keeps the best point it evaluated
  } catch (const nlopt::forced_stop&) {
    // the objective asked to stop (it keeps the best point too)
  }
}

double footArc(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& P, double* dist) {
  double best = std::numeric_limits<double>::infinity(), arc = 0, bestArc = 0;
  for (size_t i = 0; i + 1 < P.size(); ++i) {
    const Eigen::Vector3d e = P[i + 1] - P[i];
    const double len = e.norm();
    const double t = std::clamp((p - P[i]).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    const double d = (P[i] + t * e - p).squaredNorm();
    if (d < best) best = d, bestArc = arc + t * len;
    arc += len;
  }
  if (dist) *dist = std::sqrt(best);
  return bestArc;
}

MeshCurve trim(const SurfaceMesh& m, const MeshCurve& c, double a0, double a1) {
  MeshCurve out;
  double acc = 0;
  auto at = [&](size_t i, double t) {  // point on segment i-1 -> i at fraction t, in the segment's face
    return m.pointInFace(c.points[i].face, (1 - t) * m.position(c.points[i - 1]) + t * m.position(c.points[i]));
  };
  for (size_t i = 1; i < c.points.size(); ++i) {
    const double len = (m.position(c.points[i]) - m.position(c.points[i - 1])).norm();
    const double s0 = acc, s1 = acc + len;
    acc = s1;
    if (len <= 0 || s1 < a0 || s0 > a1) continue;
    if (out.points.empty()) out.points.push_back(at(i, std::clamp((a0 - s0) / len, 0.0, 1.0)));
    if (s1 <= a1) {
      out.points.push_back(c.points[i]);
    } else {
      out.points.push_back(at(i, std::clamp((a1 - s0) / len, 0.0, 1.0)));
      break;
    }
  }
  return out;
}

MeshCurve fitOffsetGeodesic(const SurfaceMesh& m, const Station& mid, int side,
                            const std::vector<const Eigen::Vector3d*>& targets, double W, double d0, double theta0,
                            double maxLength, int maxEvaluations, double* cost) {
  const Eigen::Vector3d n = m.faceNormals().row(mid.p.face);
  const Eigen::Vector3d perpDir = side * n.cross(mid.T);
  MeshCurve best;
  double bestCost = std::numeric_limits<double>::infinity();
  minimize2(
      [&](double d, double theta) {
        MeshCurve c = offsetGeodesic(m, mid.p, mid.T, perpDir, d, theta, side, maxLength);
        const double cst = meanSquaredDistance(m, targets, c);
        if (cst < bestCost) bestCost = cst, best = std::move(c);
        return cst;
      },
      {d0, theta0}, {0.3 * W, -0.6}, {2.0 * W, 0.6}, {0.05 * W, 0.02}, {1e-6 * W, 1e-7}, maxEvaluations);
  if (cost) *cost = bestCost;
  return best;
}

}  // namespace geopat::evolution
