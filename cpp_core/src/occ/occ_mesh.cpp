#include "geopat/occ/occ_mesh.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "geopat/mesh/remesh.h"

namespace geopat {
namespace {

// Merges each weldable vertex into the first weldable vertex within tol of it (the two sides
// of a seam, the vertices of a pole). Returns the representative of every vertex.
std::vector<int> weld(const Eigen::MatrixX3d& V, const Eigen::VectorXi& weldable, double tol) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> rep(n);
  std::unordered_map<long long, std::vector<int>> grid;
  auto key = [](long long x, long long y, long long z) {
    return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL);
  };
  for (int i = 0; i < n; ++i) {
    checkCancelledAt(i);
    rep[i] = i;
    if (!weldable[i]) continue;
    const long long cx = std::llround(std::floor(V(i, 0) / tol)), cy = std::llround(std::floor(V(i, 1) / tol)),
                    cz = std::llround(std::floor(V(i, 2) / tol));
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx)
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dz = -1; dz <= 1 && !found; ++dz) {
          auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((V.row(i) - V.row(j)).norm() <= tol) {
              rep[i] = j;
              found = true;
              break;
            }
        }
    if (!found) grid[key(cx, cy, cz)].push_back(i);
  }
  return rep;
}

// The folded share of the area in triangles (counter-clockwise in (u, v)) whose 3D normal points
// against the surface's: the mesh folds over there, and its area and geodesics would be wrong.
// Returns (folded area, total area).
std::pair<double, double> foldedArea(const FaceTessellation& t) {
  double folded = 0, total = 0;
  for (Eigen::Index f = 0; f < t.F.rows(); ++f) {
    checkCancelledAt(f);
    const Eigen::Vector3d a = t.V.row(t.F(f, 0)), b = t.V.row(t.F(f, 1)), c = t.V.row(t.F(f, 2));
    const Eigen::Vector2d uv = (t.vertexUV.row(t.F(f, 0)) + t.vertexUV.row(t.F(f, 1)) + t.vertexUV.row(t.F(f, 2))) / 3;
    const Eigen::Matrix3d D = t.surface->firstDerivatives(uv[0], uv[1]);
    const Eigen::Vector3d n = D.col(1).cross(D.col(2));
    const Eigen::Vector3d x = (b - a).cross(c - a);
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (x.norm() <= 1e-10 * longest) continue;  // degenerate (a pole's row): dropped by the weld
    total += x.norm();
    if (x.dot(n) < 0) folded += x.norm();  // facing away from the surface
  }
  return {folded, total};
}

double foldedShare(const std::vector<FaceTessellation>& ts) {
  double folded = 0, total = 0;
  for (const auto& t : ts) {
    const auto [f, a] = foldedArea(t);
    folded += f;
    total += a;
  }
  return total > 0 ? folded / total : 0.0;
}

// Welds the seams and poles of the tessellations in their cut-open domains, and the faces to
// each other along their shared edges, and builds the mesh: one chart per tessellation.
SurfaceMesh weldAndBuild(const std::vector<FaceTessellation>& ts) {
  Eigen::Index total = 0;
  double tol = 0;
  for (const auto& t : ts) total += t.V.rows(), tol = std::max(tol, t.weldTolerance);
  Eigen::MatrixX3d allV(total, 3);
  Eigen::VectorXi allTag(total);
  std::vector<Eigen::Index> offset;  // of each tessellation's vertices in allV
  Eigen::Index next = 0;
  for (const auto& t : ts) {
    offset.push_back(next);
    allV.middleRows(next, t.V.rows()) = t.V;
    allTag.segment(next, t.V.rows()) = t.weldable;
    next += t.V.rows();
  }
  // Close the seams and poles, join the faces; drop the triangles that collapse with them.
  const std::vector<int> rep = weld(allV, allTag, tol);
  std::vector<int> newId(total, -1), merged(total, 0);
  int nv = 0;
  for (Eigen::Index i = 0; i < total; ++i) {
    if (rep[i] == i) newId[i] = nv++;
    ++merged[rep[i]];
  }
  for (Eigen::Index i = 0; i < total; ++i)
    if (allTag[i] == 2 && merged[rep[i]] < 2) {
      std::ostringstream s;
      s << "the meshes of the faces do not meet along an edge they share (at " << allV(i, 0) << ", " << allV(i, 1)
        << ", " << allV(i, 2) << "): the faces may not be sewn there (Part > Check geometry, Part > Sew) or their "
        << "edges' tolerance is too large; try another max_edge_length";
      throw InvalidInput(s.str());
    }
  Eigen::MatrixX3d V(nv, 3);
  for (Eigen::Index i = 0; i < total; ++i)
    if (rep[i] == i) V.row(newId[i]) = allV.row(i);
  std::vector<Eigen::Vector3i> tris;
  std::vector<Eigen::Matrix<double, 1, 6>> uvs;
  std::vector<int> charts;
  for (size_t k = 0; k < ts.size(); ++k) {
    const FaceTessellation& t = ts[k];
    for (Eigen::Index f = 0; f < t.F.rows(); ++f) {
      checkCancelledAt(f);
      Eigen::Vector3i c;
      for (int j = 0; j < 3; ++j) c[j] = newId[rep[offset[k] + t.F(f, j)]];
      if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
      Eigen::Matrix<double, 1, 6> uv;
      uv << t.vertexUV.row(t.F(f, 0)), t.vertexUV.row(t.F(f, 1)), t.vertexUV.row(t.F(f, 2));
      if (t.reversed) {  // the face's outward side
        std::swap(c[1], c[2]);
        uv.segment<2>(2).swap(uv.segment<2>(4));
      }
      tris.push_back(c);
      uvs.push_back(uv);
      charts.push_back(static_cast<int>(k));
    }
  }
  if (tris.empty()) throw InvalidInput("the face tessellated to no triangles: it may be degenerate");
  Eigen::MatrixX3i F(tris.size(), 3);
  Eigen::MatrixXd cornerUV(tris.size(), 6);
  Eigen::VectorXi faceChart(tris.size());
  for (size_t i = 0; i < tris.size(); ++i) {
    F.row(i) = tris[i].transpose();
    cornerUV.row(i) = uvs[i];
    faceChart[i] = charts[i];
  }
  checkCancelled();
  SurfaceMesh mesh = [&] {
    try {
      return SurfaceMesh(V, F);
    } catch (const InvalidInput& e) {
      if (ts.size() > 1)
        throw InvalidInput(std::string("the faces do not make one surface (") + e.what() +
                           "): select faces of one shell, each edge shared by at most two of them and all "
                           "oriented alike (Part > Check geometry, Part > Shell from faces)");
      throw InvalidInput(std::string("the tessellation of this face is not a valid surface (") + e.what() +
                         "): this is a defect of the tessellator, please report the face; meanwhile try another "
                         "max_edge_length");
    }
  }();
  if (ts.size() > 1 && mesh.numComponents() > 1)
    throw InvalidInput("the selected faces fall into " + std::to_string(mesh.numComponents()) +
                       " pieces that share no edge: select faces sewn together (Part > Sew), or one piece");
  std::vector<std::shared_ptr<const ExactSurface>> surfaces;
  for (const auto& t : ts) surfaces.push_back(t.surface);
  checkCancelled();
  mesh.setParameters(cornerUV, std::move(surfaces), faceChart);
  checkCancelled();
  return mesh;
}

// One tessellation, remeshed where it asks for it, welded; with the share of its area that
// folds over.
struct Meshed {
  SurfaceMesh mesh;
  double folded;
};

FaceTessellation remeshed(const FaceTessellation& raw, int maxVertices) {
  // BRepMesh honours the trimming curves but makes long, thin triangles and ignores the edge
  // length; a grid with a pole has needles around it. Remesh isotropically on the exact
  // surface in the parameter domain cut open along its seams (the boundary stays).
  FaceTessellation t = raw;
  RemeshOptions ro;
  ro.sizing = t.sizing;
  ro.maxVertices = maxVertices;
  const ParameterisedMesh pm = remeshOnSurface(ParameterisedMesh{t.V, t.F, t.vertexUV, t.weldable}, *t.surface, ro);
  t.V = pm.V;
  t.F = pm.F;
  t.vertexUV = pm.UV;
  t.weldable = pm.tag;
  return t;
}

Meshed meshOnce(const std::string& brep, const std::vector<int>& faces, const TessellationOptions& options,
                const char* name) {
  const std::vector<FaceTessellation> raw = tessellateBrepFaces(brep, faces, options, name);
  std::vector<FaceTessellation> ts;
  bool any = false;
  for (const auto& t : raw) {
    ts.push_back(t.remesh ? remeshed(t, options.maxVertices) : t);
    any |= t.remesh;
  }
  if (!any) return {weldAndBuild(raw), foldedShare(raw)};
  try {
    return {weldAndBuild(ts), foldedShare(ts)};
  } catch (const InvalidInput&) {
    // The remeshed triangles do not weld into a valid surface (seen near the apex of a cone
    // at fine sizes): the unremeshed grid is valid, if less well shaped.
    if (raw.size() > 1 || raw[0].method != "grid") throw;
    return {weldAndBuild(raw), foldedShare(raw)};
  }
}

}  // namespace

SurfaceMesh meshFromBrep(const std::string& brep, const TessellationOptions& options) {
  return meshFromBrepFaces(brep, {options.faceIndex}, options, "face_index");
}

SurfaceMesh meshFromBrepFaces(const std::string& brep, const std::vector<int>& faces,
                              const TessellationOptions& options, const char* name) {
  // A mesh that folds over is refined (half the edge length) before it is given up on; a
  // defective face (a wire with a gap) may keep a few folded slivers, never 0.5 % of its area.
  TessellationOptions o = options;
  double folded = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    Meshed m = meshOnce(brep, faces, o, name);
    // the budget was checked on an estimate before meshing; the remeshing may add to it
    if (m.mesh.numVertices() > options.maxVertices) {
      std::ostringstream s;
      s << "meshing " << (faces.size() > 1 ? "these faces" : "this face") << " made " << m.mesh.numVertices()
        << " vertices, more than max_vertices = " << options.maxVertices << " (its edges came out "
        << std::setprecision(3) << m.mesh.meanEdgeLength()
        << " long on average): raise max_vertices to at least " << m.mesh.numVertices()
        << ", or give a larger max_edge_length";
      throw InvalidInput(s.str());
    }
    if (m.folded <= 5e-3) return std::move(m.mesh);
    folded = m.folded;
    o.maxEdgeLength = 0.5 * (o.maxEdgeLength > 0 ? o.maxEdgeLength : m.mesh.meanEdgeLength());
  }
  std::ostringstream s;
  s << "the tessellation of this face folds over (" << 100 * folded << " % of its area) even at max_edge_length "
    << o.maxEdgeLength * 2 << ": the face may be narrower than its edges are long; give a smaller max_edge_length";
  throw InvalidInput(s.str());
}

}  // namespace geopat
