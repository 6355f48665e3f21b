#include "geopat/pattern/border_rows.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"
#include "geopat/geodesic/trace.h"
#include "geopat/pattern/parallel_transport.h"

namespace geopat {
namespace {

using V3 = Eigen::Vector3d;

std::vector<V3> polyline(const SurfaceMesh& m, const MeshCurve& c) {
  std::vector<V3> p;
  p.reserve(c.points.size());
  for (const SurfacePoint& s : c.points) p.push_back(m.position(s));
  return p;
}

double distanceTo(const std::vector<V3>& poly, const V3& q) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < poly.size(); ++i) {
    const V3 d = poly[i + 1] - poly[i];
    const double t = d.squaredNorm() > 0 ? std::clamp((q - poly[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (poly[i] + t * d - q).norm());
  }
  if (poly.size() == 1) best = (poly[0] - q).norm();
  return best;
}

// The next row beyond `outer` (away from `inner`), or none.
std::vector<MeshCurve> rowsBeyond(const SurfaceMesh& mesh, const MeshCurve& outer, const MeshCurve& inner,
                                  double width) {
  const std::vector<V3> P = polyline(mesh, outer), Q = polyline(mesh, inner);
  std::vector<MeshCurve> out;
  if (P.size() < 2) return out;
  double total = 0;
  for (size_t i = 1; i < P.size(); ++i) total += (P[i] - P[i - 1]).norm();
  if (!(total > 0)) return out;
  const double step = 0.25 * width;
  const long n = std::min<long>(100000, static_cast<long>(std::ceil(total / step)) + 1);  // bounded before it starts
  struct Station {
    bool reaches = false;
    SurfacePoint end;
    V3 endPoint, tangent;
  };
  std::vector<Station> st(n);
  size_t seg = 1;
  double acc = 0;
  const double maxLength = std::min(longestCurve(mesh, width), 1.5 * mesh.boundingBoxDiagonal());
  for (long k = 0; k < n; ++k) {
    const double s = std::min(total, k * total / std::max<long>(1, n - 1));
    while (seg + 1 < P.size() && acc + (P[seg] - P[seg - 1]).norm() < s) acc += (P[seg] - P[seg - 1]).norm(), ++seg;
    const double len = (P[seg] - P[seg - 1]).norm();
    if (!(len > 0)) continue;
    const double t = std::clamp((s - acc) / len, 0.0, 1.0);
    const V3 x = P[seg - 1] + t * (P[seg] - P[seg - 1]), T = (P[seg] - P[seg - 1]) / len;
    const SurfacePoint at = mesh.pointInFace(outer.points[seg].face, x);
    const V3 nrm = mesh.faceNormals().row(at.face).transpose();
    V3 u = nrm.cross(T);
    if (!(u.norm() > 1e-12)) continue;
    u.normalize();
    // the outer side: away from the neighbouring curve
    if (distanceTo(Q, x + 0.01 * width * u) < distanceTo(Q, x - 0.01 * width * u)) u = -u;
    TraceOptions o;
    o.length = width;
    const TraceResult r = traceGeodesic(mesh, at, u, o);
    if (r.stop != TraceStop::Length) continue;  // the border within a width: no row centre there
    const V3 ne = mesh.faceNormals().row(r.finalPoint.face).transpose();
    st[k].reaches = true;
    st[k].end = r.finalPoint;
    st[k].endPoint = mesh.position(r.finalPoint);
    st[k].tangent = r.finalDirection.cross(ne);  // T = u x n, carried along the perpendicular
  }
  std::vector<char> covered(n, 0);
  for (long k = 0; k < n;) {
    if (!st[k].reaches || covered[k]) {
      ++k;
      continue;
    }
    long j = k;
    while (j + 1 < n && st[j + 1].reaches && !covered[j + 1]) ++j;
    const Station& mid = st[(k + j) / 2];
    MeshCurve c = traceBothWays(mesh, mid.end, mid.tangent, maxLength);
    const std::vector<V3> C = polyline(mesh, c);
    if (C.size() >= 2) {
      for (long i = 0; i < n; ++i)
        if (st[i].reaches && distanceTo(C, st[i].endPoint) < 0.25 * width) covered[i] = 1;
      out.push_back(std::move(c));
    }
    for (long i = k; i <= j; ++i) covered[i] = 1;
    k = j + 1;
  }
  return out;
}

}  // namespace

BorderRows borderRows(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves, double width, int maxRows) {
  if (!(width > 0) || !std::isfinite(width)) throw InvalidInput("border rows: the width must be positive and finite");
  if (maxRows < 0 || maxRows > 64) throw InvalidInput("border rows: max_rows must be between 0 and 64");
  BorderRows b;
  if (curves.size() < 2) return b;
  for (int side = 0; side < 2; ++side) {
    std::vector<MeshCurve>& rows = side ? b.after : b.before;
    MeshCurve outer = side ? curves.back() : curves.front(), inner = side ? curves[curves.size() - 2] : curves[1];
    for (int r = 0; r < maxRows; ++r) {
      std::vector<MeshCurve> next = rowsBeyond(mesh, outer, inner, width);
      if (next.empty()) break;
      // the longest one goes on outwards (the others stay as rows of their own)
      size_t longest = 0;
      for (size_t i = 1; i < next.size(); ++i)
        if (next[i].points.size() > next[longest].points.size()) longest = i;
      inner = outer, outer = next[longest];
      for (MeshCurve& c : next) rows.push_back(std::move(c));
    }
    if (!side) std::reverse(rows.begin(), rows.end());
  }
  return b;
}

}  // namespace geopat
