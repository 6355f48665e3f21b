// Rows beyond a pattern's outermost curves, where the surface reaches further than half a width
// past them: the geodesics a plank row there follows, so that the cladding reaches the border.
#pragma once
#include <vector>

#include "geopat/mesh/surface_mesh.h"
#include "geopat/mesh/mesh_curve.h"

namespace geopat {

/// The curves of the rows beyond each end of an ordered family of curves (curves.front() and
/// curves.back() the outermost), `width` apart: from stations every width / 4 along an outermost
/// curve, the geodesic perpendicular to it on its outer side (away from its neighbour) is traced
/// for `width`; where it reaches that far without meeting the border, the row's centre lies on the
/// surface, and a geodesic is traced through its end both ways, along the curve's tangent carried
/// there by parallel transport (the evolution methods' offset geodesic). One
/// such curve per stretch of stations that reach, the stretches the new curve passes near
/// (within width / 4) left out; repeated outwards from each new curve, at most maxRows times a
/// side. Returns (rows before curves.front(), outermost first; rows after curves.back(),
/// innermost first). Where the border lies between half a width and a width past a curve, no row
/// centre is on the surface and nothing is returned for it.
struct BorderRows {
  std::vector<MeshCurve> before, after;
};
BorderRows borderRows(const SurfaceMesh& mesh, const std::vector<MeshCurve>& curves, double width, int maxRows = 4);

}  // namespace geopat
