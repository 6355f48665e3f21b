#include "geopat/pattern/parallel_transport.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geopat/core/error.h"
#include "geopat/geodesic/trace.h"

namespace geopat {
namespace {

double curveLength(const SurfaceMesh& m, const MeshCurve& c) {
  double s = 0;
  for (size_t i = 1; i < c.points.size(); ++i) s += (m.position(c.points[i]) - m.position(c.points[i - 1])).norm();
  return s;
}

// Point and unit tangent (3D) at arc length s along a curve.
void pointAt(const SurfaceMesh& m, const MeshCurve& c, double s, SurfacePoint& p, Eigen::Vector3d& T) {
  double acc = 0;
  for (size_t i = 1; i < c.points.size(); ++i) {
    const Eigen::Vector3d a = m.position(c.points[i - 1]), b = m.position(c.points[i]);
    const double len = (b - a).norm();
    if (len <= 0) continue;
    if (acc + len >= s || i + 1 == c.points.size()) {
      const double t = std::clamp((s - acc) / len, 0.0, 1.0);
      p = m.pointInFace(c.points[i].face, a + t * (b - a));
      T = (b - a) / len;
      return;
    }
    acc += len;
  }
  p = c.points.back();
  T = Eigen::Vector3d::Zero();
}

}  // namespace

double longestCurve(const SurfaceMesh& mesh, double width) {
  return std::min(mesh.totalArea() / width, 4.0 * mesh.boundingBoxDiagonal());
}

MeshCurve traceBothWays(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                        double maxLength, double* startArc) {
  TraceOptions o;
  o.length = maxLength;
  o.stopWhenClosed = true;  // a closed geodesic is traced once, not round and round
  const TraceResult fwd = traceGeodesic(mesh, start, direction, o);
  TraceResult back;
  if (fwd.stop == TraceStop::Closed) {
    back.points = {fwd.points.front()};
    back.surfacePoints = {fwd.surfacePoints.front()};
    back.vertices = {-1};
    if (startArc) *startArc = 0;
    MeshCurve c;
    c.points = fwd.surfacePoints;
    return c;
  }
  back = traceGeodesic(mesh, start, -direction, o);
  int v = -1;
  for (int c = 0; c < 3; ++c)
    if (start.bary[c] >= 1.0 - 1e-12) v = mesh.faces()(start.face, c);
  if (v >= 0 && !mesh.isBoundaryVertex(v) && fwd.points.size() >= 2) {
    // From a vertex, -direction in some face of its fan is not the straight continuation: come
    // back along the first segment and let the tracer pass the vertex by the θ/2 rule.
    const double l1 = (fwd.points[1] - fwd.points[0]).norm();
    TraceOptions ob = o;
    ob.length = o.length + l1;
    const TraceResult bt = traceGeodesic(mesh, fwd.surfacePoints[1], (fwd.points[0] - fwd.points[1]) / l1, ob);
    for (size_t k = 1; k < bt.points.size(); ++k)
      if (bt.vertices[k] == v) {
        TraceResult cut;
        cut.points.assign(bt.points.begin() + k, bt.points.end());
        cut.surfacePoints.assign(bt.surfacePoints.begin() + k, bt.surfacePoints.end());
        cut.vertices.assign(bt.vertices.begin() + k, bt.vertices.end());
        double arc = 0;
        for (size_t j = 1; j <= k; ++j) arc += (bt.points[j] - bt.points[j - 1]).norm();
        cut.length = bt.length - arc;
        back = std::move(cut);
        break;
      }
  }
  MeshCurve c;
  // The backward trace reversed. Point j of the reversed part is backward point nb-1-j; the
  // segment ending at it is the backward segment from nb-1-j to nb-j, which lies in the face of
  // backward point nb-j: give the point in that face (the far end in its own).
  const size_t nb = back.points.size();
  for (size_t j = 0; j + 1 < nb; ++j) {
    const int f = back.surfacePoints[j == 0 ? nb - 1 : nb - j].face;
    c.points.push_back(mesh.pointInFace(f, back.points[nb - 1 - j]));
  }
  if (startArc) *startArc = back.length;
  c.points.push_back(nb > 1 ? mesh.pointInFace(back.surfacePoints[1].face, fwd.points.front())
                            : fwd.surfacePoints.front());
  for (size_t k = 1; k < fwd.points.size(); ++k) c.points.push_back(fwd.surfacePoints[k]);
  return c;
}

Pattern parallelTransportPattern(const SurfaceMesh& mesh, const SurfacePoint& start, const Eigen::Vector3d& direction,
                                 const ParallelTransportOptions& options) {
  requirePatternWidth(mesh, options.width);
  requireAngle(options.angle, 0, M_PI, false, "the angle of the curves to the source, angle");
  requirePositive(options.maxLength, "max_length", " (inf: as long as the surface allows)", true);
  mesh.checkSurfacePoint(start, "pattern start");
  Pattern pat;
  double s0 = 0;
  // On a closed surface a geodesic that never closes would run for ever: bound it.
  const double maxLength = std::min(options.maxLength, longestCurve(mesh, options.width));
  pat.source = traceBothWays(mesh, start, direction, maxLength, &s0);
  const double L = curveLength(mesh, pat.source);
  // stations s0 + k W inside [0, L]
  const double kMin = std::ceil(-s0 / options.width - 1e-9), kMax = std::floor((L - s0) / options.width + 1e-9);
  if (kMax - kMin + 1 > options.maxCurves) {
    std::ostringstream s;
    s << "the pattern would have " << kMax - kMin + 1 << " curves (more than maxCurves = " << options.maxCurves
      << "): increase the width";
    throw InvalidInput(s.str());
  }
  for (double k = kMin; k <= kMax; ++k) {
    const double s = std::clamp(s0 + k * options.width, 0.0, L);
    SurfacePoint p;
    Eigen::Vector3d T;
    pointAt(mesh, pat.source, s, p, T);
    if (T.norm() == 0) continue;
    // along a straightest geodesic, parallel transport keeps the angle to the tangent
    const Eigen::Vector3d n = mesh.faceNormals().row(p.face);
    const Eigen::Vector3d d = std::cos(options.angle) * T + std::sin(options.angle) * n.cross(T);
    double sc = 0;
    // the family's curves cross the surface, they need not wind round a closed one
    pat.curves.push_back(traceBothWays(mesh, p, d, std::min(maxLength, 1.5 * mesh.boundingBoxDiagonal()), &sc));
    pat.stations.push_back(s);
    pat.stationOnCurve.push_back(sc);
  }
  if (options.measure) measurePattern(mesh, pat, options.width);
  return pat;
}

}  // namespace geopat
