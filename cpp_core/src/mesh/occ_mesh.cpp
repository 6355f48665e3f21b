#include "geopat/mesh/occ_mesh.h"

#include "geopat/mesh/remesh.h"

namespace geopat {

SurfaceMesh meshFromBrep(const std::string& brep, const TessellationOptions& options) {
  FaceTessellation t = tessellateBrepFace(brep, options);
  if (t.method == "brepmesh" && !t.welded) {
    // BRepMesh honours the trimming curves but makes long, thin triangles and ignores the edge
    // length: remesh its triangulation isotropically on the exact surface.
    ParameterisedMesh pm{t.V, t.F, t.vertexUV};
    double area = 0;  // orient counter-clockwise in (u, v) for the remesher
    for (Eigen::Index f = 0; f < pm.F.rows(); ++f) {
      const Eigen::Vector2d a = pm.UV.row(pm.F(f, 0)), b = pm.UV.row(pm.F(f, 1)), c = pm.UV.row(pm.F(f, 2));
      area += (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    }
    const bool flip = area < 0;
    if (flip) pm.F.col(1).swap(pm.F.col(2));
    RemeshOptions ro;
    ro.targetEdgeLength = t.targetEdgeLength;
    pm = remeshOnSurface(pm, *t.surface, ro);
    if (flip) pm.F.col(1).swap(pm.F.col(2));
    t.V = pm.V;
    t.F = pm.F;
    t.cornerUV.resize(pm.F.rows(), 6);
    for (Eigen::Index f = 0; f < pm.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) t.cornerUV.block<1, 2>(f, 2 * k) = pm.UV.row(pm.F(f, k));
  }
  SurfaceMesh mesh(t.V, t.F);
  mesh.setParameters(t.cornerUV, t.surface);
  return mesh;
}

}  // namespace geopat
