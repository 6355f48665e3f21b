#include "geopat/panel/panels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"

#include "strips.h"

namespace geopat {

using namespace strip;

PanelGap measureGap(const Panel& a, const Panel& b) {
  if (a.centre.size() < 2 || b.centre.size() < 2) throw InvalidInput("a panel needs at least two rulings");
  auto meanDist = [](const std::vector<V3>& from, const std::vector<V3>& to) {
    double s = 0;
    for (const V3& x : from) {
      double best = std::numeric_limits<double>::infinity();
      for (const V3& y : to) best = std::min(best, (x - y).squaredNorm());
      s += std::sqrt(best);
    }
    return s / from.size();
  };
  const bool aLeft = meanDist(a.left, b.centre) < meanDist(a.right, b.centre);
  const bool bLeft = meanDist(b.left, a.centre) < meanDist(b.right, a.centre);
  const std::vector<V3>& A = aLeft ? a.left : a.right;
  const std::vector<V3>& B = bLeft ? b.left : b.right;
  // ruling ends cut at the surface's border face no neighbour there: leave them out
  auto trimmed = [](const Panel& p, bool left, size_t i) {
    const std::vector<V3>& full = left ? p.fullLeft : p.fullRight;
    const std::vector<V3>& end = left ? p.left : p.right;
    return !full.empty() && (full[i] - end[i]).norm() > 1e-9 * (1 + full[i].norm());
  };
  PanelGap g;
  for (size_t i = 0; i < A.size(); ++i) {
    if (trimmed(a, aLeft, i)) continue;
    // closest point of b's facing boundary polyline; none beyond b's ends (no neighbour there)
    V3 best = B[0];
    double bd = std::numeric_limits<double>::infinity();
    bool atEnd = false;
    for (size_t k = 0; k + 1 < B.size(); ++k) {
      const V3 w = B[k + 1] - B[k];
      const double raw = w.squaredNorm() > 0 ? (A[i] - B[k]).dot(w) / w.squaredNorm() : 0.0;
      const double t = std::clamp(raw, 0.0, 1.0);
      const V3 q = B[k] + t * w;
      if ((q - A[i]).norm() < bd) {
        bd = (q - A[i]).norm(), best = q;
        atEnd =
            (k == 0 && raw < 0) || (k + 2 == B.size() && raw > 1) || trimmed(b, bLeft, k) || trimmed(b, bLeft, k + 1);
      }
    }
    if (atEnd) continue;
    ++g.alongside;
    const V3 outward = (A[i] - a.centre[i]).normalized();
    const double signedWidth = (best - A[i]).dot(outward) >= 0 ? bd : -bd;
    const double ds = 0.5 * ((i + 1 < A.size() ? a.s[i + 1] - a.s[i] : 0) + (i > 0 ? a.s[i] - a.s[i - 1] : 0));
    if (signedWidth > 0) {
      g.gapArea += signedWidth * ds;
      if (signedWidth > g.maxGap) g.maxGap = signedWidth, g.where = A[i];
    } else {
      g.overlapArea += -signedWidth * ds;
      g.maxOverlap = std::max(g.maxOverlap, -signedWidth);
    }
  }
  return g;
}

SurfaceDeviation distanceToSurface(const SurfaceMesh& mesh, const Panel& p) {
  SurfaceDeviation d;
  d.perRuling.assign(p.centre.size(), 0.0);
  int n = 0;
  for (size_t i = 0; i < p.centre.size(); ++i)
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const V3 x = p.right[i] + t * (p.left[i] - p.right[i]);  // on the panel (a trimmed centre may lie off it)
      // offset along the surface normal at the closest point: a panel reaching past the
      // surface's border overhangs it, it does not stand off it
      const SurfacePoint q = mesh.closestPoint(x);
      const double dist = std::abs((x - mesh.position(q)).dot(mesh.faceNormals().row(q.face).transpose()));
      d.mean += dist, ++n;
      d.perRuling[i] = std::max(d.perRuling[i], dist);
      if (dist > d.max) d.max = dist, d.where = x;
    }
  if (n) d.mean /= n;
  return d;
}

}  // namespace geopat
