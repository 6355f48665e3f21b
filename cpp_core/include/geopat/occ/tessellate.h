// Tessellation of an OpenCASCADE face given as a BREP string. A plain header: no OCC types.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>

#include "geopat/occ/exact_surface.h"

namespace geopat {

struct TessellationOptions {
  /// Largest edge length of the triangles, in model units; 0 chooses the face's bounding-box
  /// diagonal / 50.
  double maxEdgeLength = 0;
  /// Largest distance between a triangle and the surface (chord error); 0 means no limit
  /// beyond maxEdgeLength. Curved regions then get shorter edges.
  double deflection = 0;
  /// Which face of the shape to mesh (0-based, in TopExp_Explorer order).
  int faceIndex = 0;
  /// Refuse to make more vertices than this (protects against a tiny edge length).
  int maxVertices = 4'000'000;
};

struct FaceTessellation {
  Eigen::MatrixX3d V;         ///< vertices
  Eigen::MatrixX3i F;         ///< triangles, oriented with the face (its outward side)
  Eigen::MatrixXd cornerUV;   ///< F x 6: (u, v) of each triangle corner
  std::shared_ptr<const ExactSurface> surface;  ///< the face's exact surface
  /// "grid": an arc-length adapted parameter grid (the face covers its parameter rectangle);
  /// "brepmesh": OpenCASCADE's BRepMesh, used for trimmed faces (meshFromBrep then remeshes it).
  std::string method;
  Eigen::MatrixX2d vertexUV;      ///< (u, v) per vertex (ambiguous on welded seams)
  bool welded = false;            ///< seam or pole vertices were merged
  bool reversed = false;          ///< the face is reversed: F runs clockwise in (u, v)
  double targetEdgeLength = 0;    ///< the edge length aimed at
};

/// Number of faces in a BREP string. Throws InvalidInput when the string is not a BREP shape.
int countBrepFaces(const std::string& brep);

/// Meshes one face of a BREP shape into well-shaped triangles with surface parameters.
FaceTessellation tessellateBrepFace(const std::string& brep, const TessellationOptions& options = {});

}  // namespace geopat
