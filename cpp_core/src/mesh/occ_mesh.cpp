#include "geopat/mesh/occ_mesh.h"

namespace geopat {

SurfaceMesh meshFromBrep(const std::string& brep, const TessellationOptions& options) {
  FaceTessellation t = tessellateBrepFace(brep, options);
  SurfaceMesh mesh(t.V, t.F);
  mesh.setParameters(t.cornerUV, t.surface);
  return mesh;
}

}  // namespace geopat
