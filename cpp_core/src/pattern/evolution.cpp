#include "geopat/pattern/evolution.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlopt.hpp>

#include "geopat/core/error.h"
#include "geopat/geodesic/jacobi.h"
#include "geopat/geodesic/trace.h"
#include "geopat/geodesic/transport.h"

namespace geopat {
namespace {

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

// A station on a curve: its surface point, the unit tangent there and the arc length.
struct Station {
  SurfacePoint p;
  Eigen::Vector3d T;
  double s;
};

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

// "left: covered; right: no fit" and the like, for the sides that were evolved.
std::string stopReason(int side, const std::string (&reasons)[2]) {
  std::string s;
  if (side >= 0) s += "left: " + reasons[0];
  if (side == 0) s += "; ";
  if (side <= 0) s += "right: " + reasons[1];
  return s;
}

struct Candidate {
  MeshCurve curve;
  double cost = std::numeric_limits<double>::infinity();
};

// The geodesic through the point at signed distance d along the perpendicular `perp` from p,
// at angle theta (turning by `turn` = ±1) from the tangent T carried along that perpendicular.
MeshCurve offsetGeodesic(const SurfaceMesh& m, const SurfacePoint& p, const Eigen::Vector3d& T,
                         const Eigen::Vector3d& perp, double d, double theta, double turn, double maxLength,
                         SurfacePoint* start = nullptr, Eigen::Vector3d* direction = nullptr) {
  TraceOptions to;
  to.length = std::abs(d) + 1e-12;
  const TraceResult t = traceGeodesic(m, p, d >= 0 ? perp : Eigen::Vector3d(-perp), to);
  const Eigen::Vector3d Tt = transportAlong(m, t.surfacePoints, T).vectors.back().normalized();
  const Eigen::Vector3d n = m.faceNormals().row(t.finalPoint.face);
  const Eigen::Vector3d dir = std::cos(theta) * Tt + std::sin(theta) * turn * n.cross(Tt);
  if (start) *start = t.finalPoint;
  if (direction) *direction = dir;
  return traceBothWays(m, t.finalPoint, dir, maxLength);
}

// Mean squared distance of the points to a curve.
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

// BOBYQA on f(x0, x1) within bounds; nlopt's stops on round-off or limits are not failures
// (the caller keeps the best point it evaluated).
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

}  // namespace

EvolutionPattern evolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                                  const EvolutionOptions& o) {
  if (!(o.width > 0)) throw InvalidInput("the pattern width W must be positive");
  if (o.side < -1 || o.side > 1) throw InvalidInput("side must be -1, 0 or +1");
  mesh.checkSurfacePoint(start, "pattern start");
  const double W = o.width;
  const double step = o.step > 0 ? o.step : 2 * mesh.meanEdgeLength();
  EvolutionPattern ev;
  const MeshCurve source = traceBothWays(mesh, start, direction, std::min(o.maxLength, longestCurve(mesh, o.width)));
  std::vector<MeshCurve> sides[2];
  std::string reasons[2] = {"", ""};
  for (int si = 0; si < 2; ++si) {
    const int side = si == 0 ? +1 : -1;
    if (o.side != 0 && o.side != side) continue;
    MeshCurve g = source;
    double swept = 0;  // strip area of the curves so far
    for (int k = 0;; ++k) {
      if (k >= o.maxCurves) {
        reasons[si] = "max curves";
        break;
      }
      // on a closed surface curves never run out of room: stop once they would cover it
      const std::vector<Eigen::Vector3d> gx = positions(mesh, g);
      for (size_t i = 1; i < gx.size(); ++i) swept += (gx[i] - gx[i - 1]).norm() * W;
      if (swept > 1.05 * mesh.totalArea()) {
        reasons[si] = "covered";
        break;
      }
      // targets: points at distance W along the perpendiculars
      const std::vector<Station> st = stations(mesh, g, step);
      std::vector<Eigen::Vector3d> targets;
      std::vector<size_t> reached;
      TraceOptions perp;
      perp.length = W;
      for (size_t j = 0; j < st.size(); ++j) {
        const Eigen::Vector3d n = mesh.faceNormals().row(st[j].p.face);
        const TraceResult t = traceGeodesic(mesh, st[j].p, side * n.cross(st[j].T), perp);
        if (t.stop == TraceStop::Length) {
          targets.push_back(t.points.back());
          reached.push_back(j);
        }
      }
      if (st.empty() || targets.size() < std::max<size_t>(3, size_t(o.minStations * st.size()))) {
        reasons[si] = "covered";
        break;
      }
      // the middle reached station carries the start of the next geodesic
      const Station& mid = st[reached[reached.size() / 2]];
      // Jacobi prediction of the neighbour at distance W: w = a w1 + b w2 along g
      std::vector<double> target(g.points.size(), W);
      const JacobiField J = jacobiField(mesh, g.points, target);
      size_t im = std::upper_bound(J.s.begin(), J.s.end(), mid.s) - J.s.begin();
      im = std::clamp<size_t>(im, 1, J.s.size() - 1);
      const double ds = std::max(J.s[im] - J.s[im - 1], 1e-12);
      const double w0 = std::clamp(J.fit[im - 1], 0.5 * W, 1.5 * W);
      const double dw = (J.fit[im] - J.fit[im - 1]) / ds;
      const Eigen::Vector3d n = mesh.faceNormals().row(mid.p.face);
      const Eigen::Vector3d perpDir = side * n.cross(mid.T);
      std::vector<const Eigen::Vector3d*> tp;
      for (const auto& t : targets) tp.push_back(&t);
      Candidate best;
      minimize2(
          [&](double d, double theta) {
            Candidate c;
            c.curve = offsetGeodesic(mesh, mid.p, mid.T, perpDir, d, theta, side,
                                     std::min(o.maxLength, longestCurve(mesh, W)));
            c.cost = meanSquaredDistance(mesh, tp, c.curve);
            const double cost = c.cost;
            if (cost < best.cost) best = std::move(c);
            return cost;
          },
          {w0, std::atan(dw)}, {0.3 * W, -0.6}, {2.0 * W, 0.6}, {0.05 * W, 0.02}, {1e-6 * W, 1e-7}, o.maxEvaluations);
      const double rms = std::sqrt(best.cost) / W;
      if (!(rms <= o.maxResidual)) {
        reasons[si] = "no fit";
        break;
      }
      ev.residuals.push_back(rms);
      sides[si].push_back(best.curve);
      g = best.curve;
    }
  }
  // order across the surface: right side (far to near), source, left side
  Pattern& pat = ev.pattern;
  pat.source = source;
  for (auto it = sides[1].rbegin(); it != sides[1].rend(); ++it) pat.curves.push_back(*it);
  pat.curves.push_back(source);
  for (const auto& c : sides[0]) pat.curves.push_back(c);
  measurePattern(mesh, pat, W);
  ev.stopReason = stopReason(o.side, reasons);
  return ev;
}

}  // namespace geopat

namespace geopat {
namespace {

double footArc(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& P, double* dist = nullptr) {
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

// The part of a curve between arc lengths a0 < a1, in the tracers' convention.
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

}  // namespace

PiecewisePattern piecewiseEvolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start,
                                           const Eigen::Vector3d& direction, const PiecewiseEvolutionOptions& po) {
  const EvolutionOptions& o = po.evolution;
  if (!(o.width > 0)) throw InvalidInput("the pattern width W must be positive");
  if (!(po.tolerance > 0)) throw InvalidInput("the piecewise tolerance must be positive");
  requireNonNegative(po.minPieceLength, "min_piece_length", " (0: three widths)");
  requireNonNegative(po.alignment, "alignment", " (in widths)");
  mesh.checkSurfacePoint(start, "pattern start");
  const double W = o.width, eps = po.tolerance * W;
  const double step = o.step > 0 ? o.step : 2 * mesh.meanEdgeLength();
  const double minPiece = po.minPieceLength > 0 ? po.minPieceLength : 3 * W;
  PiecewisePattern out;
  const MeshCurve source = traceBothWays(mesh, start, direction, std::min(o.maxLength, longestCurve(mesh, o.width)));
  std::vector<std::vector<MeshCurve>> sideRows[2];
  std::vector<std::vector<double>> sideBreaks[2], sideDev[2];
  std::vector<std::vector<std::pair<double, double>>> sideSpans[2];
  std::string reasons[2];
  for (int si = 0; si < 2; ++si) {
    const int side = si == 0 ? +1 : -1;
    if (o.side != 0 && o.side != side) continue;
    std::vector<MeshCurve> prev{source};
    std::vector<double> prevBreaks;
    double swept = 0;  // strip area of the rows so far
    for (int k = 0;; ++k) {
      if (k >= o.maxCurves) {
        reasons[si] = "max curves";
        break;
      }
      // stations along the previous row's pieces, arc length counted on across them
      std::vector<Station> st;
      double offset = 0;
      for (const MeshCurve& c : prev) {
        std::vector<Station> sc = stations(mesh, c, step);
        for (auto& x : sc) x.s += offset, st.push_back(x);
        double len = 0;
        for (size_t i = 1; i < c.points.size(); ++i)
          len += (mesh.position(c.points[i]) - mesh.position(c.points[i - 1])).norm();
        offset += len;
      }
      // on a closed surface rows never run out of room: stop once they would cover it
      swept += offset * W;
      if (swept > 1.05 * mesh.totalArea()) {
        reasons[si] = "covered";
        break;
      }
      std::vector<Eigen::Vector3d> target(st.size());
      std::vector<char> ok(st.size(), 0);
      TraceOptions perp;
      perp.length = W;
      size_t nReached = 0;
      for (size_t j = 0; j < st.size(); ++j) {
        const Eigen::Vector3d n = mesh.faceNormals().row(st[j].p.face);
        const TraceResult t = traceGeodesic(mesh, st[j].p, side * n.cross(st[j].T), perp);
        if (t.stop == TraceStop::Length) target[j] = t.points.back(), ok[j] = 1, ++nReached;
      }
      if (st.empty() || nReached < std::max<size_t>(3, size_t(o.minStations * st.size()))) {
        reasons[si] = "covered";
        break;
      }
      // fit a geodesic to targets [j0, j1]: start on the perpendicular at the middle station
      auto fit = [&](size_t j0, size_t j1, MeshCurve& curve) {
        const Station& mid = st[(j0 + j1) / 2];
        const Eigen::Vector3d n = mesh.faceNormals().row(mid.p.face);
        const Eigen::Vector3d perpDir = side * n.cross(mid.T);
        std::vector<const Eigen::Vector3d*> tp;
        for (size_t jj = j0; jj <= j1; ++jj)
          if (ok[jj]) tp.push_back(&target[jj]);
        double bestCost = std::numeric_limits<double>::infinity();
        minimize2(
            [&](double d, double theta) {
              MeshCurve c = offsetGeodesic(mesh, mid.p, mid.T, perpDir, d, theta, side,
                                           std::min(o.maxLength, longestCurve(mesh, W)));
              const double cost = meanSquaredDistance(mesh, tp, c);
              if (cost < bestCost) bestCost = cost, curve = std::move(c);
              return cost;
            },
            {W, 0.0}, {0.3 * W, -0.6}, {2.0 * W, 0.6}, {0.05 * W, 0.02}, {1e-6 * W, 1e-7}, o.maxEvaluations);
      };
      std::vector<MeshCurve> row;
      std::vector<double> breaks, devs;
      std::vector<std::pair<double, double>> spans;
      size_t j = 0;
      while (j < st.size()) {
        while (j < st.size() && !ok[j]) ++j;
        if (j >= st.size()) break;
        size_t jr = j;  // the run of reached stations
        while (jr + 1 < st.size() && ok[jr + 1]) ++jr;
        // the longest prefix [j, e] of the run that `curve` keeps within tolerance
        auto prefix = [&](const std::vector<Eigen::Vector3d>& X, size_t upTo) {
          size_t e = j;
          for (size_t i = j; i <= upTo; ++i) {
            double d = 0;
            footArc(target[i], X, &d);
            if (d > eps) break;
            e = i;
          }
          return e;
        };
        MeshCurve cand;
        std::vector<Eigen::Vector3d> X;
        size_t j1 = jr;
        for (int iter = 0; iter < 4; ++iter) {
          fit(j, j1, cand);
          X = positions(mesh, cand);
          const size_t e = prefix(X, jr);
          if (e >= j1) {
            j1 = e;  // it holds where it was fitted, maybe further
            break;
          }
          if (iter == 3) {
            j1 = e;
            break;
          }
          j1 = e;  // refit on the prefix
        }
        // aim for the minimum piece length if a fit there stays within tolerance
        if (j1 < jr && st[j1].s - st[j].s < minPiece) {
          size_t m = j1;
          while (m < jr && st[m].s - st[j].s < minPiece) ++m;
          MeshCurve c2;
          fit(j, m, c2);
          const std::vector<Eigen::Vector3d> X2 = positions(mesh, c2);
          if (prefix(X2, m) >= m) cand = std::move(c2), X = X2, j1 = prefix(X2, jr);
        }
        // align with the previous row's breakpoints: cut a little earlier (still within tolerance)
        if (po.alignment > 0 && j1 < jr)
          for (double b : prevBreaks)
            if (b > st[j].s && b <= st[j1].s + 1e-12 && st[j1].s - b <= po.alignment * W) {
              while (j1 > j && st[j1].s > b) --j1;
              break;
            }
        double dev = 0;
        for (size_t i = j; i <= j1; ++i) {
          double d = 0;
          footArc(target[i], X, &d);
          dev = std::max(dev, d / W);
        }
        double a0 = footArc(target[j], X), a1 = footArc(target[j1], X);
        if (a0 > a1) std::swap(a0, a1);
        MeshCurve piece = trim(mesh, cand, a0 - 0.5 * step, a1 + 0.5 * step);
        if (piece.points.size() >= 2) {
          row.push_back(std::move(piece));
          devs.push_back(dev);
          spans.emplace_back(st[j].s, st[j1].s);
          if (j1 + 1 < st.size()) breaks.push_back(0.5 * (st[j1].s + st[j1 + 1].s));
        }
        j = j1 + 1;
      }
      if (row.empty()) {
        reasons[si] = "no fit";
        break;
      }
      sideRows[si].push_back(row);
      sideBreaks[si].push_back(breaks);
      sideDev[si].push_back(devs);
      sideSpans[si].push_back(spans);
      prev = std::move(row);
      prevBreaks = breaks;
    }
  }
  std::vector<std::vector<std::pair<double, double>>> spans;  // per row, in its parent's arc length
  for (size_t i = sideRows[1].size(); i-- > 0;) {
    out.rows.push_back(sideRows[1][i]);
    out.breakpoints.push_back(sideBreaks[1][i]);
    out.deviation.push_back(sideDev[1][i]);
    spans.push_back(sideSpans[1][i]);
  }
  out.rows.push_back({source});
  out.breakpoints.push_back({});
  out.deviation.push_back({0.0});
  spans.push_back({});
  for (size_t i = 0; i < sideRows[0].size(); ++i) {
    out.rows.push_back(sideRows[0][i]);
    out.breakpoints.push_back(sideBreaks[0][i]);
    out.deviation.push_back(sideDev[0][i]);
    spans.push_back(sideSpans[0][i]);
  }
  double strip = 0;
  const size_t sourceRow = sideRows[1].size();
  for (size_t i = 0; i + 1 < out.rows.size(); ++i) {
    SpacingOptions so;
    so.maxDistance = 3 * W;
    // measured from the row each was built from, so that the statistics can keep to the
    // stretches of the parent that the child's pieces were fitted to (given in its arc length)
    const size_t parent = i + 1 <= sourceRow ? i + 1 : i, child = parent == i ? i + 1 : i;
    so.side = parent == i ? +1 : -1;  // the side the child was evolved to
    SpacingProfile sp = measureSpacing(mesh, out.rows[parent], out.rows[child], so);
    summarize(sp, [&](size_t k) {  // inside a stretch of the parent a piece of the child was fitted to
      for (const auto& [a0, a1] : spans[child])
        if (sp.s[k] >= a0 && sp.s[k] <= a1) return true;
      return false;
    });
    strip += stripArea(sp);
    out.spacing.push_back(std::move(sp));
  }
  for (const auto& r : out.rows) out.pieces += static_cast<int>(r.size());
  out.coverage = std::min(1.0, strip / mesh.totalArea());
  out.stopReason = stopReason(o.side, reasons);
  return out;
}

}  // namespace geopat

namespace geopat {

GeodesicFit fitGeodesic(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& points, double maxLength,
                        int maxEvaluations) {
  if (points.size() < 2) throw InvalidInput("a geodesic fit needs at least two points");
  for (const auto& p : points)
    if (!p.allFinite()) throw InvalidInput("a geodesic fit needs finite points");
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
