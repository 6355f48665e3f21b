// Private: the OpenMesh type behind SurfaceMesh. Included only by sources in src/mesh/.
#pragma once
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

struct OMTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OMMesh = OpenMesh::TriMesh_ArrayKernelT<OMTraits>;

struct SurfaceMesh::OM {
  OMMesh mesh;
};

/// Read access to the OpenMesh structure for the sources in src/mesh/.
struct SurfaceMeshAccess {
  static const OMMesh& mesh(const SurfaceMesh& m) { return m.om_->mesh; }
};

}  // namespace geopat
