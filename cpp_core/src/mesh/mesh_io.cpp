#include "geopat/mesh/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <fstream>

#include "geopat/core/error.h"
#include "openmesh_types.h"

namespace geopat {

SurfaceMesh readMesh(const std::string& path) {
  if (!std::ifstream(path).good()) throw InvalidInput("cannot open mesh file '" + path + "': check the path");
  // Read as a polygon mesh so that quads and n-gons are kept, then fan-triangulate.
  OpenMesh::PolyMesh_ArrayKernelT<OMTraits> pm;
  OpenMesh::IO::Options opt;
  if (!OpenMesh::IO::read_mesh(pm, path, opt))
    throw InvalidInput("cannot read mesh file '" + path + "': use a valid .off, .obj or .stl file");
  Eigen::MatrixX3d V(pm.n_vertices(), 3);
  for (auto v : pm.vertices()) {
    const auto& p = pm.point(v);
    V.row(v.idx()) << p[0], p[1], p[2];
  }
  std::vector<Eigen::Vector3i> tris;
  for (auto f : pm.faces()) {
    std::vector<int> ids;
    for (auto v : pm.fv_range(f)) ids.push_back(v.idx());
    for (size_t k = 1; k + 1 < ids.size(); ++k) tris.emplace_back(ids[0], ids[k], ids[k + 1]);
  }
  Eigen::MatrixX3i F(tris.size(), 3);
  for (size_t i = 0; i < tris.size(); ++i) F.row(i) = tris[i];
  try {
    return SurfaceMesh(V, F);
  } catch (const InvalidInput& e) {
    throw InvalidInput("mesh file '" + path + "': " + e.what());
  }
}

void writeMesh(const SurfaceMesh& mesh, const std::string& path) {
  OMMesh m = SurfaceMeshAccess::mesh(mesh);
  if (!OpenMesh::IO::write_mesh(m, path))
    throw InvalidInput("cannot write mesh file '" + path + "': use a writable path ending in .off, .obj or .stl");
}

}  // namespace geopat
