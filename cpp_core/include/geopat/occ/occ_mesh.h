// SurfaceMesh from an OpenCASCADE face (BREP string), with parameters and the exact surface.
#pragma once
#include <string>
#include <vector>

#include "geopat/mesh/surface_mesh.h"
#include "geopat/occ/tessellate.h"

namespace geopat {

/// Tessellates face options.faceIndex of the BREP shape and returns it as a SurfaceMesh whose
/// surface points map back to (u, v) and to the exact surface.
SurfaceMesh meshFromBrep(const std::string& brep, const TessellationOptions& options = {});

/// Tessellates several faces of the BREP shape (0-based indices; empty: all) into one mesh, the
/// faces joined along the edges they share, with one chart per face (SurfaceMesh::chartOf;
/// chart k is faces[k]). Throws InvalidInput when they do not make one connected, consistently
/// oriented surface.
SurfaceMesh meshFromBrepFaces(const std::string& brep, const std::vector<int>& faces,
                              const TessellationOptions& options = {}, const char* name = "faces");

}  // namespace geopat
