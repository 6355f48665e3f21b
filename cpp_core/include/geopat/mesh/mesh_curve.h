// A curve on the mesh, as every tracer and pattern method returns it.
#pragma once
#include <vector>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

/// A curve on the mesh as the tracers return it: consecutive points lie in one face or in
/// faces sharing an edge or a vertex, and the segment ending at a point lies in that point's face.
struct MeshCurve {
  std::vector<SurfacePoint> points;
};

}  // namespace geopat
