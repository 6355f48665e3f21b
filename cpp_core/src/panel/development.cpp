#include "geopat/panel/panels.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geopat/core/error.h"

#include "strips.h"

namespace geopat {

using namespace strip;

namespace {

// The length below which an edge's change counts against that length instead of its own: a
// millionth of the strip's width (the slivers a border cut leaves at a plank's tip hold no length
// worth a relative error).
double lengthScale(const Panel& p) {
  double scale = 0;
  for (size_t i = 0; i < p.left.size(); ++i) scale = std::max(scale, 1e-6 * (p.left[i] - p.right[i]).norm());
  return scale;
}

// The relative change of an edge's length from 3D (a3 b3) to the plane (a2 b2).
double lengthChange(const V2& a2, const V2& b2, const V3& a3, const V3& b3, double scale) {
  const double l3 = (a3 - b3).norm();
  return l3 > 0 ? std::abs((a2 - b2).norm() - l3) / std::max(l3, scale) : 0.0;
}

// The development of a whole strip (every ruling uncut).
FlatPanel unrollStrip(const Panel& p) {
  const size_t n = p.centre.size();
  FlatPanel f;
  f.centre.resize(n), f.left.resize(n), f.right.resize(n);
  double worstEdge = 0;
  auto d3 = [](const V3& a, const V3& b) { return (a - b).norm(); };
  // the strip's normal on each quad (centreline x ruling: the development's +z)
  std::vector<V3> N(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    const V3 r = (p.left[i] - p.right[i]) + (p.left[i + 1] - p.right[i + 1]);
    N[i] = (p.centre[i + 1] - p.centre[i]).cross(r).normalized();
  }
  // the third corner x of a triangle from its placed corners a, b: at its 3D distances, on the
  // side of a-b that the 3D triangle's orientation about the strip normal gives
  auto place = [&](const V2& a2, const V2& b2, const V3& a3, const V3& b3, const V3& x3, const V3& nrm) {
    const V2 ab = b2 - a2;
    const double L = ab.norm(), da = d3(x3, a3), db = d3(x3, b3);
    if (!(L > 0)) return a2;
    const double x = (da * da - db * db + L * L) / (2 * L);
    const double h = std::sqrt(std::max(0.0, da * da - x * x));
    const V2 ex = ab / L, ey(-ex.y(), ex.x());
    const double side = (b3 - a3).cross(x3 - a3).dot(nrm);
    return V2(a2 + x * ex + (side >= 0 ? h : -h) * ey);
  };
  f.centre[0] = V2(0, 0);
  f.centre[1] = V2(d3(p.centre[1], p.centre[0]), 0);
  f.left[0] = place(f.centre[0], f.centre[1], p.centre[0], p.centre[1], p.left[0], N[0]);
  f.right[0] = place(f.centre[0], f.centre[1], p.centre[0], p.centre[1], p.right[0], N[0]);
  for (size_t i = 0; i + 1 < n; ++i) {
    // left: (C_{i+1}, L_{i+1}, L_i); right: (C_{i+1}, R_i, R_{i+1})
    f.left[i + 1] = place(f.centre[i + 1], f.left[i], p.centre[i + 1], p.left[i], p.left[i + 1], N[i]);
    f.right[i + 1] = place(f.centre[i + 1], f.right[i], p.centre[i + 1], p.right[i], p.right[i + 1], N[i]);
    if (i + 2 < n) {
      // (C_{i+1}, C_{i+2}, L_{i+1}) on the left, or on the right when the left ruling has no
      // length there (a ruling cut at the border)
      if (d3(p.left[i + 1], p.centre[i + 1]) >= d3(p.right[i + 1], p.centre[i + 1]))
        f.centre[i + 2] =
            place(f.centre[i + 1], f.left[i + 1], p.centre[i + 1], p.left[i + 1], p.centre[i + 2], N[i + 1]);
      else
        f.centre[i + 2] =
            place(f.centre[i + 1], f.right[i + 1], p.centre[i + 1], p.right[i + 1], p.centre[i + 2], N[i + 1]);
    }
  }
  // every edge of the triangulation, the closing ones included (flat strips keep them all)
  const double scale = lengthScale(p);
  auto edge = [&](const V2& a2, const V2& b2, const V3& a3, const V3& b3) {
    worstEdge = std::max(worstEdge, lengthChange(a2, b2, a3, b3, scale));
  };
  for (size_t i = 0; i < n; ++i) {
    edge(f.left[i], f.centre[i], p.left[i], p.centre[i]);
    edge(f.right[i], f.centre[i], p.right[i], p.centre[i]);
    if (i + 1 < n) {
      edge(f.centre[i], f.centre[i + 1], p.centre[i], p.centre[i + 1]);
      edge(f.left[i], f.left[i + 1], p.left[i], p.left[i + 1]);
      edge(f.right[i], f.right[i + 1], p.right[i], p.right[i + 1]);
      edge(f.centre[i + 1], f.left[i], p.centre[i + 1], p.left[i]);
      edge(f.centre[i + 1], f.right[i], p.centre[i + 1], p.right[i]);
    }
  }
  f.lengthError = worstEdge;
  for (size_t i = 0; i + 1 < n; ++i) f.length += (f.centre[i + 1] - f.centre[i]).norm();
  const V2 a = f.centre.front(), ch = f.centre.back() - a;
  double dev = 0;
  for (const V2& c : f.centre) dev = std::max(dev, std::abs(ch.x() * (c - a).y() - ch.y() * (c - a).x()) / ch.norm());
  f.centrelineDeviation = f.length > 0 ? dev / f.length : 0;
  f.minWidth = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {  // across the developed centreline
    const V2 dir = (f.centre[std::min(i + 1, n - 1)] - f.centre[i > 0 ? i - 1 : 0]).normalized();
    const V2 lr = f.left[i] - f.right[i];
    const double w = std::abs(dir.x() * lr.y() - dir.y() * lr.x());
    f.minWidth = std::min(f.minWidth, w), f.maxWidth = std::max(f.maxWidth, w);
  }
  f.gaussianCurvature = stripGaussianCurvature(p);
  f.endCorners = {0, 0, static_cast<int>(n) - 1, static_cast<int>(n) - 1};
  return f;
}

// t of the point x on the segment a -> b (x on its line)
double along(const V3& a, const V3& b, const V3& x) {
  const V3 d = b - a;
  return d.squaredNorm() > 0 ? (x - a).dot(d) / d.squaredNorm() : 0.0;
}

}  // namespace

FlatPanel unroll(const Panel& p) {
  const size_t n = p.centre.size();
  if (n < 2 || p.left.size() != n || p.right.size() != n) throw InvalidInput("a panel needs at least two rulings");
  if (p.fullLeft.empty()) return unrollStrip(p);
  if (p.fullLeft.size() != n || p.fullRight.size() != n)
    throw InvalidInput("a trimmed panel needs one full_left and full_right per ruling");
  // A trimmed panel: the whole strip unrolled, then each cut end put at its place on its ruling's
  // flat image (a point of a ruling keeps its parameter along it: the quads are planar).
  const Panel full = wholeStrip(p);
  FlatPanel f = unrollStrip(full);
  const FlatPanel whole = f;
  const double scale = lengthScale(full);
  double worst = f.lengthError, onPlank = 0;
  auto check = [&](const V2& a2, const V2& b2, const V3& a3, const V3& b3) {
    worst = std::max(worst, lengthChange(a2, b2, a3, b3, scale));
  };
  std::vector<double> tl(n), tr(n), tc(n);  // parameters along each whole ruling, right (0) to left (1)
  for (size_t i = 0; i < n; ++i) {
    tl[i] = along(p.fullRight[i], p.fullLeft[i], p.left[i]);
    tr[i] = along(p.fullRight[i], p.fullLeft[i], p.right[i]);
    tc[i] = along(p.fullRight[i], p.fullLeft[i], p.centre[i]);
    f.left[i] = whole.right[i] + tl[i] * (whole.left[i] - whole.right[i]);
    f.right[i] = whole.right[i] + tr[i] * (whole.left[i] - whole.right[i]);
  }
  // the centreline's length on the plank: its segments whose ends both lie on the cut rulings
  auto onRuling = [&](size_t i) { return tc[i] >= tr[i] - 1e-9 && tc[i] <= tl[i] + 1e-9; };
  for (size_t i = 0; i < n; ++i) {  // the outline's edges keep their lengths
    check(f.left[i], f.right[i], p.left[i], p.right[i]);
    if (i + 1 < n) {
      check(f.left[i], f.left[i + 1], p.left[i], p.left[i + 1]);
      check(f.right[i], f.right[i + 1], p.right[i], p.right[i + 1]);
      if (onRuling(i) && onRuling(i + 1)) onPlank += (f.centre[i + 1] - f.centre[i]).norm();
    }
  }
  f.lengthError = worst;
  f.length = onPlank;
  // the end cuts' corners: the first and last points of each edge that the border did not cut
  for (int side = 0; side < 2; ++side) {
    const auto& end = side ? p.right : p.left;
    const auto& before = side ? p.fullRight : p.fullLeft;
    int first = -1, last = -1;
    for (size_t i = 0; i < n; ++i)
      if ((end[i] - before[i]).norm() <= 1e-9 * (1 + before[i].norm())) {
        if (first < 0) first = static_cast<int>(i);
        last = static_cast<int>(i);
      }
    f.endCorners[side] = first < 0 ? 0 : first;
    f.endCorners[2 + side] = last < 0 ? static_cast<int>(n) - 1 : last;
  }
  return f;
}

double stripGaussianCurvature(const Panel& trimmed) {
  if (!trimmed.fullLeft.empty()) return stripGaussianCurvature(wholeStrip(trimmed));  // the whole strip's
  const Panel& p = trimmed;
  double worst = 0;
  for (size_t i = 1; i + 1 < p.centre.size(); ++i) {
    const V3 &C = p.centre[i], &Cp = p.centre[i - 1], &Cn = p.centre[i + 1];
    const double sum = angleAt(C, Cp, p.left[i - 1]) + angleAt(C, p.left[i - 1], p.left[i]) +     // quad i-1, left
                       angleAt(C, Cp, p.right[i - 1]) + angleAt(C, p.right[i - 1], p.right[i]) +  // quad i-1, right
                       angleAt(C, p.left[i], Cn) + angleAt(C, p.right[i], Cn);                    // quad i
    worst = std::max(worst, std::abs(2 * M_PI - sum));
  }
  return worst;
}

}  // namespace geopat
