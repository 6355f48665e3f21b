// SurfaceMesh: a validated, consistently oriented, manifold triangle mesh with the flat
// per-face data that geodesic algorithms use, optional surface parameters (u, v) and an
// optional exact surface behind it. OpenMesh lives behind this class; no other layer includes it.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geopat/core/huge_page_allocator.h"
#include "geopat/mesh/exact_surface.h"

namespace geopat {

/// A point on the surface: a face and barycentric coordinates (w0, w1, w2) of its corners.
struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d bary = Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3);
};

/// Per-face data used by the tracers, packed in one record so that a crossing touches one
/// contiguous block of memory. The face's 2D frame has corner 0 at the origin, corner 1 on
/// the x axis, corner 2 in the upper half plane. Edge k runs from corner k to corner k+1.
/// The records are stored in a locality-preserving order (slots: faces near each other on the
/// surface lie near each other in memory); `adj` holds slots, `face` the face's own index.
struct alignas(64) FaceLayout {
  Eigen::Vector2d p[3];          ///< corner positions in the face's 2D frame
  Eigen::Vector3d origin;        ///< 3D position of corner 0
  Eigen::Vector3d ex, ey;        ///< 3D unit axes of the 2D frame (ey = n x ex)
  Eigen::Vector2d transport[3];  ///< see SurfaceMesh::edgeTransport
  int adj[3];                    ///< slot of the face across edge k, -1 on the boundary
  int face;                      ///< index of this face in faces()
  signed char adjEdge[3];        ///< index of that edge in the neighbouring face
  /// 3D position of a point given in the face's 2D frame.
  Eigen::Vector3d toWorld(const Eigen::Vector2d& q) const { return origin + q.x() * ex + q.y() * ey; }
};

/// Throws InvalidInput unless w is finite, non-negative and sums to 1 (to 1e-9): the barycentric
/// coordinates of a surface point, checked without a mesh; `what` names the point.
void checkBarycentric(const Eigen::Vector3d& w, const std::string& what);

class SurfaceMesh {
 public:
  /// Builds and validates a mesh. Throws InvalidInput naming the first offending element:
  /// empty input, non-finite coordinates, indices out of range, repeated indices in a face,
  /// zero-area faces, non-manifold edges or vertices, inconsistent orientation.
  /// Several connected components are allowed; unreferenced vertices are allowed.
  SurfaceMesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
  ~SurfaceMesh();
  SurfaceMesh(const SurfaceMesh&);
  SurfaceMesh& operator=(const SurfaceMesh&);
  SurfaceMesh(SurfaceMesh&&) noexcept;
  SurfaceMesh& operator=(SurfaceMesh&&) noexcept;

  // --- sizes and arrays
  int numVertices() const { return static_cast<int>(V_.rows()); }
  int numFaces() const { return static_cast<int>(F_.rows()); }
  int numEdges() const { return numEdges_; }
  int numComponents() const { return numComponents_; }
  const Eigen::MatrixX3d& vertices() const { return V_; }
  const Eigen::MatrixX3i& faces() const { return F_; }

  // --- topology (flat arrays, O(1))
  /// The face across edge k of face f, or -1 on the boundary.
  int neighbor(int f, int k) const { return adj_[3 * f + k]; }
  /// The local index of the same edge in neighbor(f, k) (that edge runs the other way).
  int neighborEdge(int f, int k) const { return adjEdge_[3 * f + k]; }
  /// Rotation (cos, sin) that carries a tangent vector from the 2D frame of face f to the 2D
  /// frame of neighbor(f, k) when the two faces are unfolded about their shared edge k: the
  /// exact Levi-Civita transport of the piecewise-flat metric across that edge.
  const Eigen::Vector2d& edgeTransport(int f, int k) const { return layout(f).transport[k]; }
  bool isBoundaryVertex(int v) const { return boundaryVertex_[v] != 0; }
  /// Component index of face f, in [0, numComponents()).
  int componentOfFace(int f) const { return faceComponent_[f]; }
  /// One face incident to vertex v and the corner of v in it (-1, -1 if v is unreferenced).
  /// For a boundary vertex it is the first face of its fan in counter-clockwise order.
  std::pair<int, int> vertexFace(int v) const { return {vertexFace_[2 * v], vertexFace_[2 * v + 1]}; }
  /// Boundary loops as vertex indices, each oriented with the surface on its left.
  std::vector<std::vector<int>> boundaryLoops() const;
  /// Boundary vertices where the boundary turns by more than minTurn (radians): a face's corners.
  std::vector<int> boundaryCorners(double minTurn) const;

  // --- geometry
  const FaceLayout& layout(int f) const { return layout_[slot_[f]]; }
  /// The slot of face f, and the record in a slot (for algorithms that walk faces).
  int slotOf(int f) const { return slot_[f]; }
  const FaceLayout& slot(int i) const { return layout_[i]; }
  /// Unit face normals (right-hand rule on the face's vertex order).
  const Eigen::MatrixX3d& faceNormals() const { return faceNormals_; }
  Eigen::VectorXd faceAreas() const;
  /// Corner angles, F x 3, the angle at corner k of face f.
  const Eigen::MatrixX3d& cornerAngles() const { return cornerAngles_; }
  /// Total angle around each vertex (sum of incident corner angles).
  const Eigen::VectorXd& angleSums() const { return angleSums_; }
  /// Area-weighted (by corner angle) vertex normals.
  Eigen::MatrixX3d vertexNormals() const;
  /// Mixed Voronoi vertex areas (Meyer et al. 2003); they sum to the total area.
  Eigen::VectorXd vertexAreas() const;
  double totalArea() const;
  /// Length of the bounding box diagonal.
  double boundingBoxDiagonal() const;
  double meanEdgeLength() const { return meanEdgeLength_; }

  // --- surface points
  Eigen::Vector3d position(const SurfacePoint& p) const;
  /// The surface point of face f nearest to x, for x on or next to the face (barycentric
  /// coordinates of x's projection onto the face's plane, clamped into the triangle).
  SurfacePoint pointInFace(int f, const Eigen::Vector3d& x) const;
  /// The surface point at vertex v (in one of its faces). Throws InvalidInput for an index out
  /// of range or a vertex that belongs to no triangle.
  SurfacePoint pointAtVertex(int v) const;
  /// The surface point closest to q (exact closest point over all faces).
  SurfacePoint closestPoint(const Eigen::Vector3d& q) const;
  /// Throws InvalidInput unless p names an existing face with finite barycentric
  /// coordinates that are non-negative (within 1e-9) and sum to 1 (within 1e-9).
  void checkSurfacePoint(const SurfacePoint& p, const char* what) const;

  // --- surface parameters and the exact surface
  bool hasParameters() const { return cornerUV_.rows() == F_.rows() && F_.rows() > 0; }
  bool hasExactSurface() const { return !charts_.empty() && static_cast<bool>(charts_[0]); }
  /// Sets per-corner (u, v) parameters (F x 6: u0 v0 u1 v1 u2 v2), so that seams where a
  /// periodic parameter jumps stay correct, and the exact surface they belong to (may be null).
  void setParameters(const Eigen::MatrixXd& cornerUV, std::shared_ptr<const ExactSurface> exact);
  /// Parameters in several charts (the faces of a shell): triangle f's corners are parameters of
  /// charts[faceChart[f]]. Either every chart has an exact surface or none has.
  void setParameters(const Eigen::MatrixXd& cornerUV, std::vector<std::shared_ptr<const ExactSurface>> charts,
                     const Eigen::VectorXi& faceChart);
  /// Per-vertex (u, v): the parameters of the vertex in the first face that uses it (in that
  /// face's chart).
  Eigen::MatrixX2d vertexParameters() const;
  const Eigen::MatrixXd& cornerParameters() const { return cornerUV_; }
  /// Number of charts (CAD faces) the parameters belong to: 0 without parameters.
  int numCharts() const { return hasParameters() ? static_cast<int>(charts_.size()) : 0; }
  /// The chart of triangle f (0 with a single chart).
  int chartOf(int f) const { return faceChart_.size() ? faceChart_[f] : 0; }
  /// The exact surface of triangle f's chart (null when there is none).
  const ExactSurface* exactSurface(int f = 0) const {
    return charts_.empty() ? nullptr : charts_[static_cast<size_t>(chartOf(f))].get();
  }
  /// The mesh made of the given faces (vertices renumbered in order of first use), with their
  /// parameters and the exact surface; vertexMap (if not null) receives each new vertex's old index.
  SurfaceMesh submesh(const std::vector<int>& faces, std::vector<int>* vertexMap = nullptr) const;
  /// (u, v) of a surface point in its triangle's chart: interpolated, then refined by Newton
  /// projection onto the exact surface when there is one; a point on a boundary edge, or on an
  /// edge between two charts, goes onto the chart's boundary curve. Throws InvalidInput when the mesh has no
  /// parameters.
  Eigen::Vector2d parameters(const SurfacePoint& p) const;
  /// The exact-surface point of a surface point (its position on the mesh when there is no
  /// exact surface).
  Eigen::Vector3d exactPosition(const SurfacePoint& p) const;
  /// The inverse of exactPosition: the surface point whose exact position is x (a point on the
  /// exact surface), by fixed-point iteration from the closest mesh point. Without an exact
  /// surface, the closest point.
  SurfacePoint pointWithExactPosition(const Eigen::Vector3d& x) const;

 private:
  friend struct SurfaceMeshAccess;
  struct OM;  // OpenMesh half-edge structure, hidden
  void linkNeighbours();  ///< adj_, adjEdge_, numEdges_; refuses non-manifold and inconsistently oriented edges
  void buildFans();  ///< vertexFace_, boundaryVertex_; refuses non-manifold vertices
  void buildTopology();
  void buildGeometry();

  Eigen::MatrixX3d V_;
  Eigen::MatrixX3i F_;
  std::unique_ptr<OM> om_;
  int numEdges_ = 0;
  int numComponents_ = 0;
  double meanEdgeLength_ = 0;
  double boundingBoxDiagonal_ = 0;
  std::vector<int> adj_, adjEdge_, faceComponent_, vertexFace_;
  std::vector<char> boundaryVertex_;
  std::vector<FaceLayout, HugePageAllocator<FaceLayout>> layout_;
  std::vector<int> slot_;
  Eigen::MatrixX3d faceNormals_;
  Eigen::MatrixX3d cornerAngles_;
  Eigen::VectorXd angleSums_;
  Eigen::MatrixXd cornerUV_;
  std::vector<std::shared_ptr<const ExactSurface>> charts_;
  Eigen::VectorXi faceChart_;  // per triangle; empty: every triangle in chart 0
  /// Bounding-volume hierarchy over the triangles for closestPoint: nodes with their box, their
  /// two children (-1 at a leaf) and, at a leaf, the range [begin, end) of boxFaces_.
  struct BoxNode {
    Eigen::AlignedBox3d box;
    int child[2] = {-1, -1};
    int begin = 0, end = 0;
  };
  std::vector<BoxNode> boxTree_;
  std::vector<int> boxFaces_;
  void buildBoxTree();
};

}  // namespace geopat
