// Reading meshes from OFF, OBJ and STL files (OpenMesh's readers).
#pragma once
#include <string>

#include "geopat/mesh/surface_mesh.h"

namespace geopat {

/// Reads a triangle mesh (.off, .obj, .stl; polygons are fan-triangulated) and validates it.
/// Throws InvalidInput when the file is missing, unreadable, or not a valid surface.
SurfaceMesh readMesh(const std::string& path);

/// Writes a mesh as OFF, OBJ or STL, chosen by extension.
void writeMesh(const SurfaceMesh& mesh, const std::string& path);

}  // namespace geopat
