// Private to the geopat_occ library: what the parts of a face's tessellation share (BREP input,
// the exact surface over OpenCASCADE, sizing, the parameter grid, the BRepMesh seed, shared edges
// of a shell). Nothing outside src/occ/ includes it.
#pragma once

#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Surface.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec.hxx>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "geopat/mesh/edge_sizing.h"
#include "geopat/mesh/exact_surface.h"
#include "geopat/occ/tessellate.h"

namespace geopat::occ_parts {

inline Eigen::Vector3d toEigen(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
inline Eigen::Vector3d toEigen(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }
inline Eigen::Vector3d surfacePoint(const Handle(Geom_Surface) & S, const Eigen::Vector2d& uv) {
  return toEigen(S->Value(uv[0], uv[1]));
}

// ---- BREP input (brep_input.cpp)
TopoDS_Shape readBrep(const std::string& brep);
// Refuses (InvalidInput) a BREP string whose curve and surface tables would crash OpenCASCADE's
// reader or make it allocate past the text (brep_check.cpp); readBrep calls it first.
void checkBrepGeometry(const std::string& brep);
int countFaces(const TopoDS_Shape& shape);
TopoDS_Face pickFace(const TopoDS_Shape& shape, int index, const char* name);

// ---- the exact surface over OpenCASCADE (occ_surface.cpp)
// The face's surface as the mesh's ExactSurface: points, normals, (u, v) and projections, with the
// face's own in/out test and its trimming curves.
std::shared_ptr<ExactSurface> occSurface(Handle(Geom_Surface) s, const TopoDS_Face& face, double u0, double u1,
                                         double v0, double v1);

// ---- what a face asks of the mesh (face_sizing.cpp)
double principalCurvature(const Handle(Geom_Surface) & S, double u, double v);
std::string fmt(double x);
std::vector<double> equalArcLength(const std::vector<double>& xs, const std::vector<double>& c, int n);

constexpr char kInnerVertex = 0;
constexpr char kSeamVertex = 1;        // a seam side or a pole: welds within the face
constexpr char kSharedEdgeVertex = 2;  // on an edge shared with another face: welds to that face

struct RawMesh {
  std::vector<Eigen::Vector2d> UV;
  std::vector<Eigen::Vector3i> T;  // counter-clockwise in (u, v)
  std::vector<char> weldable;      // a k...Vertex tag per vertex
  double deviation = 0;
};

// A boundary curve of the face in its parameter plane (one occurrence of an edge: a seam edge
// occurs twice, once per side).

struct BoundaryCurve {
  TopoDS_Edge edge;
  Handle(Geom2d_Curve) pcurve;
  double first = 0, last = 0;
  bool weldable = false;  // a seam side or a degenerate edge (pole): no boundary of the surface
};

std::vector<BoundaryCurve> boundaryCurves(const TopoDS_Face& face);

struct FaceSizing {
  double area = 0;            // BRepGProp
  double diagonal = 0;        // of the face's bounding box
  double kmax = 0;            // largest principal curvature found
  double boundaryLength = 0;  // sum of the boundary curves' lengths
  double boundaryStep = 0;    // longest boundary piece: the face's mean width (a thin face's
                              // two sides must not be chords of each other)
  EdgeSizing sizing;          // edge length from the local curvature
  double estimate = 0;        // vertices expected
};

void sampleCurve(const Handle(Geom_Surface) & S, const BoundaryCurve& b, double t0, double t1, int n,
                 std::vector<double>& ts, std::vector<Eigen::Vector3d>& ps);
void checkBudget(const FaceSizing& z, const TessellationOptions& opt, const std::string& what);
FaceSizing sizeFace(const TopoDS_Face& face, const Handle(Geom_Surface) & S, const std::vector<BoundaryCurve>& curves,
                    double u0, double u1, double v0, double v1, bool covers, const TessellationOptions& opt);
bool coversRectangle(const TopoDS_Face& face, const std::vector<BoundaryCurve>& curves, double u0, double u1, double v0,
                     double v1);

// ---- a face that fills its parameter rectangle (parameter_grid.cpp)
RawMesh gridMesh(const Handle(Geom_Surface) & S, double u0, double u1, double v0, double v1, const EdgeSizing& e,
                 const TessellationOptions& opt);

// ---- a trimmed face: BRepMesh's seed refined on its trimming curves (brep_seed.cpp)
inline Eigen::Vector2d onCurve(const BoundaryCurve& b, double t) {
  const gp_Pnt2d q = b.pcurve->Value(t);
  return {q.X(), q.Y()};
}

// The directed edges of a RawMesh, each with the triangle on its left; kept up to date as
// triangles are split.
class DirectedEdges {
 public:
  explicit DirectedEdges(const RawMesh& m) {
    for (int t = 0; t < static_cast<int>(m.T.size()); ++t) index(m, t);
  }
  void index(const RawMesh& m, int t) {
    for (int k = 0; k < 3; ++k) of_[key(m.T[t][k], m.T[t][(k + 1) % 3])] = t;
  }
  /// The triangle with directed edge a -> b, or -1.
  int find(int a, int b) const {
    const auto it = of_.find(key(a, b));
    return it == of_.end() ? -1 : it->second;
  }
  /// True when a -> b is a boundary edge (no triangle runs along b -> a).
  bool boundary(int a, int b) const { return find(a, b) >= 0 && find(b, a) < 0; }

 private:
  static long long key(long long a, long long b) { return a * 0x100000000LL + b; }
  std::unordered_map<long long, int> of_;
};

// Splits the boundary segment a - c of m at the parameter points `inner` (in order from a to c):
// the triangle on the segment becomes a fan. Where the fan would fold, the new points are pulled
// towards the chord (m.deviation records how far from their curve). Returns the new vertices
// in order from a to c; none when no triangle runs along a - c.

std::vector<int> splitBoundarySegment(RawMesh& m, DirectedEdges& edges, const Handle(Geom_Surface) & S, int a, int c,
                                      std::vector<Eigen::Vector2d> inner, char tag);
RawMesh brepMesh(const TopoDS_Face& face, const Handle(Geom_Surface) & S, const std::vector<BoundaryCurve>& curves,
                 const FaceSizing& z, const TessellationOptions& opt);

// ---- several faces of one shape (shared_edges.cpp)
// One face on its way to a tessellation: its geometry, what it asks of the mesh, the mesh.
struct FaceWork {
  TopoDS_Face face;
  Handle(Geom_Surface) S;
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  std::vector<BoundaryCurve> curves;
  bool covers = false;
  FaceSizing z;
  RawMesh m;
  double sharedTolerance = 0;  // largest tolerance of the edges it shares with other faces
};

void conformSharedEdges(std::vector<FaceWork>& works);

}  // namespace geopat::occ_parts
