// SurfaceMesh from an OpenCASCADE face (BREP string), with parameters and the exact surface.
#pragma once
#include <string>

#include "geopat/mesh/surface_mesh.h"
#include "geopat/occ/tessellate.h"

namespace geopat {

/// Tessellates face options.faceIndex of the BREP shape and returns it as a SurfaceMesh whose
/// surface points map back to (u, v) and to the exact surface.
SurfaceMesh meshFromBrep(const std::string& brep, const TessellationOptions& options = {});

}  // namespace geopat
