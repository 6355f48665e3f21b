// A coarser mesh of the same surface, for work that starts coarse and refines (the geodesic
// vector field's coarse start).
#pragma once
#include "geopat/mesh/surface_mesh.h"

namespace geopat {

/// The mesh decimated to about `targetVertices` vertices by OpenMesh's decimater: edge collapses
/// ordered by the quadric error (Garland and Heckbert), refused where a face's normal would turn
/// by more than 45 degrees or a triangle's aspect ratio would pass 10, so that the coarse
/// triangles stay fair. Boundary vertices collapse only along the boundary. The result keeps no
/// parameters or exact surface. Cancellable (checkCancelled, every 1,000 collapses); throws
/// InvalidInput when the decimated triangles are not a valid mesh.
SurfaceMesh decimated(const SurfaceMesh& mesh, int targetVertices);

}  // namespace geopat
