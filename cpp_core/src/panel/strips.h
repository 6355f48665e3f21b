// The steps the panel methods share: rulings along a curve (the tangent-plane envelope), the
// straightened centreline, quad twist, closest points on a polyline. Internal to the core.
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "geopat/panel/panels.h"

namespace geopat::strip {

using V3 = Eigen::Vector3d;
using V2 = Eigen::Vector2d;

// Rulings along a curve: centre points, unit directions (towards u), angles to the tangent.
struct Rulings {
  std::vector<double> s;
  std::vector<V3> C, r, u;
  std::vector<double> alpha;
};

/// The tangent-plane envelope along the curve's polyline, as a strip of planar quads (see strips.cpp).
Rulings rulingsAlong(const SurfaceMesh& mesh, const MeshCurve& curve, const PanelOptions& o);

/// Checks the options both panel methods take (width, min_ruling_angle, spacing).
void checkOptions(const PanelOptions& o);

/// Where each ruling meets the strip's geodesic nearest to the curve: the offset t along r and
/// the angle gamma between the ruling and that line.
void straighten(const Rulings& R, std::vector<double>& t, std::vector<double>& gamma);

/// Sets p.maxTwist from its quads.
void fillTwist(Panel& p);

/// A trimmed panel's whole strip: its rulings before the cut (fullLeft, fullRight) as its ends,
/// itself untrimmed; the panel itself when it was not trimmed.
Panel wholeStrip(const Panel& p);

/// Closest parameter t on the line c + t r to a polyline, within [tMin, tMax]; its distance.
std::pair<double, double> closestOnLine(const V3& c, const V3& r, const std::vector<V3>& poly, double tMin,
                                        double tMax);

/// The points of a curve (on the exact surface when o.exact and the mesh has one).
std::vector<V3> curvePoints(const SurfaceMesh& mesh, const MeshCurve& c, const PanelOptions& o);

/// The angle at `at` between the directions to a and to b.
double angleAt(const V3& at, const V3& a, const V3& b);

}  // namespace geopat::strip
