// Tessellation of an OpenCASCADE face given as a BREP string. A plain header: no OCC types.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "geopat/mesh/edge_sizing.h"
#include "geopat/mesh/exact_surface.h"

namespace geopat {

struct TessellationOptions {
  /// Largest edge length of the triangles, in model units; 0 chooses it from the face's size
  /// (its bounding-box diagonal / 50, at most sqrt(area / 200)). Curved regions get shorter
  /// edges regardless: no edge spans more than `maxTurningAngle` of the surface's curvature.
  double maxEdgeLength = 0;
  /// Largest distance between a triangle and the surface (chord error); 0 means no limit
  /// beyond maxEdgeLength and maxTurningAngle. Curved regions then get shorter edges.
  double deflection = 0;
  /// Which face of the shape to mesh (0-based, in TopExp_Explorer order).
  int faceIndex = 0;
  /// Refuse to make more vertices than this; the size is estimated before anything is allocated.
  int maxVertices = 2'000'000;
  /// Largest angle (radians) the surface normal or a boundary curve's tangent may turn along one
  /// edge: bounds the chord error relative to the curvature radius (0.2 keeps a mesh's area
  /// within about 0.3 % of the face's). Edges get shorter only where the face curves.
  double maxTurningAngle = 0.2;
};

struct FaceTessellation {
  Eigen::MatrixX3d V;  ///< vertices, each on the exact surface at its (u, v)
  /// Triangles, counter-clockwise in the parameter plane; `reversed` tells whether the face's
  /// outward side needs them flipped.
  Eigen::MatrixX3i F;
  Eigen::MatrixXd cornerUV;                     ///< F x 6: (u, v) of each triangle corner
  std::shared_ptr<const ExactSurface> surface;  ///< the face's exact surface
  /// "grid": an arc-length adapted parameter grid (the face covers its parameter rectangle);
  /// "brepmesh": OpenCASCADE's BRepMesh with the boundary refined on the trimming curves.
  std::string method;
  /// (u, v) per vertex. The mesh lies in the face's parameter domain cut open along seams:
  /// a seam's two sides are separate vertices, to be welded after remeshing.
  Eigen::MatrixX2d vertexUV;
  /// 1 for a vertex on a boundary curve of the parameter domain that is no boundary of the
  /// surface (a seam side, a pole): it is merged with the coincident vertex of the other side;
  /// 2 for a vertex on an edge shared with another face meshed with it (tessellateBrepFaces).
  Eigen::VectorXi weldable;
  double weldTolerance = 0;  ///< distance below which weldable vertices are merged
  bool reversed = false;     ///< the face is reversed: flip F for its outward side
  bool remesh = false;       ///< the triangles need isotropic remeshing (boundary kept)
  EdgeSizing sizing;         ///< the edge length aimed at, from the local curvature
  double exactArea = 0;      ///< the face's area by OpenCASCADE (BRepGProp)
  /// Largest distance of a boundary vertex from its trimming curve (0 unless a boundary point
  /// had to be pulled towards its chord to keep the triangles unfolded).
  double boundaryDeviation = 0;
};

/// Number of faces in a BREP string. Throws InvalidInput when the string is not a BREP shape.
int countBrepFaces(const std::string& brep);

/// Meshes several faces of a BREP shape (0-based indices in TopExp_Explorer order; empty: every
/// face) so that they fit together: along every edge two of them share, both meshes have their
/// boundary vertices at the same edge parameters, tagged 2 in `weldable` (welded across faces).
/// With max_edge_length 0 the edge length comes from the whole selection's size. The budget
/// (maxVertices) is for all of them together; a message about one face names it (Face3: ...).
std::vector<FaceTessellation> tessellateBrepFaces(const std::string& brep, std::vector<int> faces,
                                                  const TessellationOptions& options = {},
                                                  const char* name = "faces");

/// Meshes one face of a BREP shape in its parameter domain, every boundary vertex on a trimming
/// curve and no boundary edge longer than the target. Throws InvalidInput (never an OCC
/// exception) when the face cannot be meshed or would need more than options.maxVertices.
FaceTessellation tessellateBrepFace(const std::string& brep, const TessellationOptions& options = {});

/// Face `faceIndex` of a BREP shape with its surface continued `margin` (model units) past its
/// bounds in every direction it does not close in (GeomLib::ExtendSurfByLength, of the given
/// continuity: 1 goes on along the tangents, 2 keeps the curvature too), as an untrimmed face in
/// a BREP string; empty for an analytic surface (plane, cylinder, cone, sphere, torus...), whose
/// own parameters go on past the face. Throws InvalidInput when OpenCASCADE cannot extend it.
std::string continuedFaceBrep(const std::string& brep, double margin, int continuity = 1, int faceIndex = 0);

}  // namespace geopat
