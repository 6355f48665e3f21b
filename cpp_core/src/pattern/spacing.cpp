#include "geopat/pattern/spacing.h"
#include "geopat/core/plane.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "geopat/core/error.h"
#include "geopat/geodesic/trace.h"

namespace geopat {
namespace {

inline Eigen::Vector2d local(const FaceLayout& L, const Eigen::Vector3d& x) {
  const Eigen::Vector3d d = x - L.origin;
  return {d.dot(L.ex), d.dot(L.ey)};
}

// The segments of a curve, per face, in that face's 2D frame.
struct SegmentIndex {
  std::unordered_map<int, std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>> byFace;
  SegmentIndex(const SurfaceMesh& m, const std::vector<MeshCurve>& cs) {
    for (const MeshCurve& c : cs)
      for (size_t i = 1; i < c.points.size(); ++i) {
        const int f = c.points[i].face;
        const FaceLayout& L = m.layout(f);
        byFace[f].push_back({local(L, m.position(c.points[i - 1])), local(L, m.position(c.points[i]))});
      }
  }
};

// Parameter t in [0, 1] along p->q where it meets segment a->b, or a negative value.
double intersect(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b) {
  const Eigen::Vector2d r = q - p, s = b - a;
  const double den = cross2(r, s);
  if (std::abs(den) < 1e-300) return -1;
  const double t = cross2(a - p, s) / den, u = cross2(a - p, r) / den;
  const double eps = 1e-12;
  return (t >= -eps && t <= 1 + eps && u >= -eps && u <= 1 + eps) ? std::clamp(t, 0.0, 1.0) : -1;
}

}  // namespace

SpacingProfile measureSpacing(const SurfaceMesh& mesh, const MeshCurve& a, const MeshCurve& b,
                              const SpacingOptions& options) {
  return measureSpacing(mesh, std::vector<MeshCurve>{a}, std::vector<MeshCurve>{b}, options);
}

SpacingProfile measureSpacing(const SurfaceMesh& mesh, const std::vector<MeshCurve>& rowA,
                              const std::vector<MeshCurve>& rowB, const SpacingOptions& options) {
  requireNonNegative(options.step, "the spacing step", " (0: the mean edge length)");
  for (const auto* row : {&rowA, &rowB}) {
    bool any = false;
    for (const MeshCurve& c : *row) {
      any |= c.points.size() >= 2;
      for (const auto& p : c.points) mesh.checkSurfacePoint(p, "spacing curve");
    }
    if (!any) throw InvalidInput("spacing needs two curves of at least two points");
  }
  const double step = options.step > 0 ? options.step : mesh.meanEdgeLength();
  const SegmentIndex index(mesh, rowB);
  SpacingProfile prof;
  // walk along a, placing stations every `step`
  double sNext = 0, sAcc = 0;
  TraceOptions to;
  to.length = options.maxDistance;
  for (const MeshCurve& a : rowA)
    for (size_t i = 1; i < a.points.size(); ++i) {
      const int f = a.points[i].face;
      const FaceLayout& L = mesh.layout(f);
      const Eigen::Vector2d p0 = local(L, mesh.position(a.points[i - 1])), p1 = local(L, mesh.position(a.points[i]));
      const double len = (p1 - p0).norm();
      if (len <= 0) continue;
      const Eigen::Vector2d T = (p1 - p0) / len;
      while (sNext <= sAcc + len + 1e-12 * step) {  // tolerances relative to the step: any mesh scale
        const Eigen::Vector2d x = p0 + (sNext - sAcc) * T;
        const SurfacePoint station = mesh.pointInFace(f, L.toWorld(x));
        double best = std::numeric_limits<double>::quiet_NaN();
        for (int side : {+1, -1}) {
          if (options.side != 0 && side != options.side) continue;
          const Eigen::Vector2d d2(-side * T.y(), side * T.x());  // +1: left of the curve
          const Eigen::Vector3d d = d2.x() * L.ex + d2.y() * L.ey;
          const TraceResult tr = traceGeodesic(mesh, station, d, to);
          double arc = 0;
          for (size_t k = 1; k < tr.points.size(); ++k) {
            const double segLen = (tr.points[k] - tr.points[k - 1]).norm();
            if (!(std::isnan(best)) && arc >= best) break;
            auto it = index.byFace.find(tr.surfacePoints[k].face);
            if (it != index.byFace.end()) {
              const FaceLayout& G = mesh.layout(tr.surfacePoints[k].face);
              const Eigen::Vector2d q0 = local(G, tr.points[k - 1]), q1 = local(G, tr.points[k]);
              double tmin = 2;
              for (const auto& [sa, sb] : it->second) {
                const double t = intersect(q0, q1, sa, sb);
                if (t >= 0 && t < tmin) tmin = t;
              }
              if (tmin <= 1) {
                const double dist = arc + tmin * segLen;
                if (dist > 1e-12 * step && (std::isnan(best) || dist < best)) best = dist;
                break;
              }
            }
            arc += segLen;
          }
        }
        prof.s.push_back(sNext);
        prof.width.push_back(best);
        sNext += step;
      }
      sAcc += len;
    }
  summarize(prof);
  return prof;
}

void summarize(SpacingProfile& prof, const std::function<bool(size_t)>& keep) {
  double sum = 0, sum2 = 0;
  prof.hits = 0;
  prof.min = std::numeric_limits<double>::infinity();
  prof.max = -prof.min;
  for (size_t i = 0; i < prof.s.size(); ++i) {
    const double w = prof.width[i];
    if (std::isnan(w) || (keep && !keep(i))) continue;
    ++prof.hits;
    sum += w;
    sum2 += w * w;
    if (w < prof.min) prof.min = w, prof.sMin = prof.s[i];
    if (w > prof.max) prof.max = w, prof.sMax = prof.s[i];
  }
  if (prof.hits) {
    prof.mean = sum / prof.hits;
    prof.cv = prof.mean > 0 ? std::sqrt(std::max(sum2 / prof.hits - prof.mean * prof.mean, 0.0)) / prof.mean : 0.0;
  } else {
    prof.min = prof.max = std::numeric_limits<double>::quiet_NaN();
  }
}

double stripArea(const SpacingProfile& prof) {
  const double ds = prof.s.size() > 1 ? prof.s[1] - prof.s[0] : 0;
  double area = 0;
  for (double w : prof.width)
    if (!std::isnan(w)) area += w * ds;
  return area;
}

}  // namespace geopat
