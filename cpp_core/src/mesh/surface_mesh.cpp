#include "geopat/mesh/surface_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "openmesh_types.h"

namespace geopat {
namespace {

std::string faceStr(const Eigen::MatrixX3i& F, int f) {
  std::ostringstream s;
  s << "face " << f << " (" << F(f, 0) << ", " << F(f, 1) << ", " << F(f, 2) << ")";
  return s.str();
}

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

SurfaceMesh::~SurfaceMesh() = default;
SurfaceMesh::SurfaceMesh(SurfaceMesh&&) noexcept = default;
SurfaceMesh& SurfaceMesh::operator=(SurfaceMesh&&) noexcept = default;
SurfaceMesh::SurfaceMesh(const SurfaceMesh& o)
    : V_(o.V_),
      F_(o.F_),
      om_(std::make_unique<OM>(*o.om_)),
      numEdges_(o.numEdges_),
      numComponents_(o.numComponents_),
      meanEdgeLength_(o.meanEdgeLength_),
      boundingBoxDiagonal_(o.boundingBoxDiagonal_),
      adj_(o.adj_),
      adjEdge_(o.adjEdge_),
      faceComponent_(o.faceComponent_),
      vertexFace_(o.vertexFace_),
      boundaryVertex_(o.boundaryVertex_),
      layout_(o.layout_),
      slot_(o.slot_),
      faceNormals_(o.faceNormals_),
      cornerAngles_(o.cornerAngles_),
      angleSums_(o.angleSums_),
      cornerUV_(o.cornerUV_),
      charts_(o.charts_),
      faceChart_(o.faceChart_),
      boxTree_(o.boxTree_),
      boxFaces_(o.boxFaces_) {}
SurfaceMesh& SurfaceMesh::operator=(const SurfaceMesh& o) {
  if (this != &o) *this = SurfaceMesh(o);
  return *this;
}

namespace {

// Finite coordinates, indices in range, three distinct vertices, a positive area per triangle.
void checkVerticesAndTriangles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  const int nv = static_cast<int>(V.rows()), nf = static_cast<int>(F.rows());
  if (nv == 0) throw InvalidInput("empty mesh: no vertices were given; pass an N x 3 array of points");
  if (nf == 0) throw InvalidInput("empty mesh: no triangles were given; pass an M x 3 array of vertex indices");
  for (int v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(V(v, c))) {
        std::ostringstream s;
        s << "vertex " << v << " has a non-finite coordinate (" << V(v, 0) << ", " << V(v, 1) << ", " << V(v, 2)
          << "): fix or remove it";
        throw InvalidInput(s.str());
      }
  // The geometry is computed from lengths, their squares and products of those (areas, cotangents,
  // Gram determinants: up to the sixth power of a length), which stay within the range of doubles
  // for sizes from 1e-50 to 1e50; the tests check that results scale with the mesh at both ends. A
  // mesh outside is refused with its scale instead of being called degenerate or answered wrongly.
  const double extent = V.cwiseAbs().maxCoeff();
  const double size = (V.colwise().maxCoeff() - V.colwise().minCoeff()).maxCoeff();
  if (extent > 1e50 || size < 1e-50) {
    std::ostringstream s;
    s << "the mesh's coordinates reach " << extent << " and its size is " << size
      << ": the core works with sizes and coordinates between 1e-50 and 1e50; "
      << "rescale the mesh (to millimetres or metres) before using it";
    throw InvalidInput(s.str());
  }
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c)
      if (F(f, c) < 0 || F(f, c) >= nv) {
        std::ostringstream s;
        s << faceStr(F, f) << " refers to vertex " << F(f, c) << ", but vertex indices must lie in [0, " << nv - 1
          << "]";
        throw InvalidInput(s.str());
      }
  for (int f = 0; f < nf; ++f)
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2))
      throw InvalidInput(faceStr(F, f) + " repeats a vertex: a triangle needs three distinct vertices; remove it");
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    // scale-free: the edges in units of their largest coordinate difference
    const double unit = std::max((b - a).cwiseAbs().maxCoeff(), (c - a).cwiseAbs().maxCoeff());
    if (unit > 0 && unit < 1e-70) {  // its squared area stays above 1e-280
      std::ostringstream s;
      s << faceStr(F, f) << " is " << unit
        << " across, below the core's smallest face (1e-70): remove it or merge its vertices";
      throw InvalidInput(s.str());
    }
    const Eigen::Vector3d ab = (b - a) / std::max(unit, 1e-300), ac = (c - a) / std::max(unit, 1e-300);
    const double twiceArea = ab.cross(ac).norm();
    const double longest = std::max({ab.squaredNorm(), (ac - ab).squaredNorm(), ac.squaredNorm()});
    if (!(twiceArea > 1e-12 * longest))
      throw InvalidInput(faceStr(F, f) +
                         " has zero area (its vertices are collinear or coincide): remove it or merge its vertices");
  }
}

// More than two faces on an undirected edge is non-manifold (named here, found by linkNeighbours).
void checkManifoldEdges(const Eigen::MatrixX3i& F) {
  const int nf = static_cast<int>(F.rows());
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (++uses[edgeKey(std::min(a, b), std::max(a, b))] > 2) {
        std::ostringstream s;
        s << "edge (" << std::min(a, b) << ", " << std::max(a, b) << ") is shared by more than two faces ("
          << faceStr(F, f) << " is the third): the mesh is non-manifold there; split the edge or remove "
          << "the extra faces";
        throw InvalidInput(s.str());
      }
    }
}

// Whether the faces can be oriented consistently by flipping some of them (edge-manifold meshes):
// faces are given signs across each edge so that neighbours agree; a contradiction means the
// surface is one-sided (a Moebius strip).
bool orientable(const Eigen::MatrixX3i& F) {
  const int nf = static_cast<int>(F.rows());
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> byEdge;  // (face, direction)
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      byEdge[edgeKey(std::min(a, b), std::max(a, b))].push_back({f, a < b ? +1 : -1});
    }
  std::vector<std::vector<std::pair<int, int>>> links(nf);  // neighbour, +1: same orientation needed
  for (const auto& [key, uses] : byEdge)
    if (uses.size() == 2) {
      const int same = uses[0].second != uses[1].second ? +1 : -1;  // opposite directions agree
      links[uses[0].first].push_back({uses[1].first, same});
      links[uses[1].first].push_back({uses[0].first, same});
    }
  std::vector<int> sign(nf, 0), stack;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (sign[f0]) continue;
    sign[f0] = 1;
    stack.assign(1, f0);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (const auto& [g, same] : links[f]) {
        const int want = sign[f] * same;
        if (!sign[g]) {
          sign[g] = want;
          stack.push_back(g);
        } else if (sign[g] != want) {
          return false;
        }
      }
    }
  }
  return true;
}

// Two faces running along an edge the same way is refused, with the reason (linkNeighbours finds
// that there is such an edge, this names it).
std::unordered_map<std::uint64_t, int> directedEdges(const Eigen::MatrixX3i& F) {
  const int nf = static_cast<int>(F.rows());
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      auto [it, fresh] = directed.emplace(edgeKey(a, b), f);
      if (!fresh) {
        std::ostringstream s;
        s << "faces " << it->second << " and " << f << " both run along edge (" << a << ", " << b
          << ") in the same direction: ";
        if (orientable(F))
          s << "the orientation is inconsistent; flip one of them (reverse its vertex order) so that neighbours agree";
        else
          s << "the surface is one-sided (like a Moebius strip): no flipping of faces orients it; cut it open "
            << "into a two-sided piece";
        throw InvalidInput(s.str());
      }
    }
  return directed;
}

}  // namespace

SurfaceMesh::SurfaceMesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) : V_(V), F_(F) {
  // (checkCancelled between the steps: each takes up to about 0.3 s at a million triangles; the
  // box tree checks as it goes)
  checkVerticesAndTriangles(V, F);
  checkCancelled();
  linkNeighbours();
  checkCancelled();
  buildFans();
  checkCancelled();
  buildTopology();
  checkCancelled();
  buildGeometry();
  checkCancelled();
  buildBoxTree();
}

void SurfaceMesh::buildBoxTree() {
  // Top-down: split the triangles at the median of their centroids along the longest side of
  // the centroids' box, down to leaves of at most 8 (depth about log2(n / 8), nodes < 2 n / 4).
  const int nf = numFaces();
  boxFaces_.resize(nf);
  std::vector<Eigen::Vector3d> centroid(nf);
  for (int f = 0; f < nf; ++f) {
    boxFaces_[f] = f;
    centroid[f] = (V_.row(F_(f, 0)) + V_.row(F_(f, 1)) + V_.row(F_(f, 2))).transpose() / 3.0;
  }
  boxTree_.clear();
  boxTree_.reserve(nf / 2 + 2);
  struct Todo {
    int node, begin, end;
  };
  std::vector<Todo> todo;
  boxTree_.emplace_back();
  todo.push_back({0, 0, nf});
  while (!todo.empty()) {
    checkCancelled();
    const Todo t = todo.back();
    todo.pop_back();
    Eigen::AlignedBox3d box, cbox;
    for (int k = t.begin; k < t.end; ++k) {
      const int f = boxFaces_[k];
      for (int c = 0; c < 3; ++c) box.extend(V_.row(F_(f, c)).transpose());
      cbox.extend(centroid[f]);
    }
    boxTree_[t.node].box = box;
    boxTree_[t.node].begin = t.begin, boxTree_[t.node].end = t.end;
    if (t.end - t.begin <= 8) continue;
    int axis = 0;
    cbox.sizes().maxCoeff(&axis);
    const int mid = t.begin + (t.end - t.begin) / 2;
    std::nth_element(boxFaces_.begin() + t.begin, boxFaces_.begin() + mid, boxFaces_.begin() + t.end,
                     [&](int a, int b) { return centroid[a][axis] < centroid[b][axis]; });
    for (int side = 0; side < 2; ++side) {
      boxTree_[t.node].child[side] = static_cast<int>(boxTree_.size());
      boxTree_.emplace_back();
      todo.push_back({boxTree_[t.node].child[side], side ? mid : t.begin, side ? t.end : mid});
    }
  }
}

void SurfaceMesh::linkNeighbours() {
  // The twin of half-edge (f, k), a -> b, is the half-edge b -> a: looked up in the list of b's
  // outgoing half-edges (counting sort by origin: linear time, a vertex's few entries together).
  const int nf = numFaces(), nv = numVertices();
  const auto& F = F_;
  std::vector<int> start(nv + 1, 0), out(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++start[F(f, k) + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) out[fill[F(f, k)]++] = 3 * f + k;
  }
  const auto target = [&F](int h) { return F(h / 3, (h % 3 + 1) % 3); };
  adj_.assign(3 * nf, -1);
  adjEdge_.assign(3 * nf, -1);
  numEdges_ = 0;
  bool consistent = true;  // no edge of more than two faces, no two faces along an edge the same way
  for (int f = 0; f < nf && consistent; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      int same = 0, twins = 0, twin = -1;
      for (int i = start[a]; i < start[a + 1]; ++i) same += target(out[i]) == b;
      for (int i = start[b]; i < start[b + 1]; ++i)
        if (target(out[i]) == a) ++twins, twin = out[i];
      if (same > 1 || twins > 1) {
        consistent = false;
        break;
      }
      if (twin >= 0) {
        adj_[3 * f + k] = twin / 3;
        adjEdge_[3 * f + k] = twin % 3;
        if (a < b) ++numEdges_;
      } else {
        ++numEdges_;
      }
    }
  if (consistent) return;
  // name the first offending edge and face as the scans in face order do
  checkManifoldEdges(F);
  directedEdges(F);
  throw Error("internal: an edge of more than two faces or of one direction twice was not named");
}

void SurfaceMesh::buildFans() {
  const int nv = numVertices(), nf = numFaces();
  const auto& F = F_;
  // Non-manifold vertices: the faces around a vertex must form one fan.
  std::vector<int> fanCount(nv, 0);
  vertexFace_.assign(2 * nv, -1);
  boundaryVertex_.assign(nv, 0);
  // Walk each fan clockwise to its start (boundary) or around (closed).
  std::vector<char> seenCorner(3 * nf, 0);
  for (int f0 = 0; f0 < nf; ++f0) {
    checkCancelledAt(f0);
    for (int c0 = 0; c0 < 3; ++c0) {
      if (seenCorner[3 * f0 + c0]) continue;
      const int v = F(f0, c0);
      // Rewind clockwise: the previous face (clockwise) is across edge c (v -> v_{c+1}).
      int f = f0, c = c0;
      bool closed = false;
      for (;;) {
        const int g = adj_[3 * f + c];
        if (g < 0) break;
        const int gc = (adjEdge_[3 * f + c] + 1) % 3;  // corner of v in g
        f = g;
        c = gc;
        if (f == f0) {
          closed = true;
          break;
        }
      }
      // Walk counter-clockwise from (f, c), marking the fan.
      const int startF = f, startC = c;
      for (;;) {
        seenCorner[3 * f + c] = 1;
        const int e = (c + 2) % 3;  // edge v_{c+2} -> v
        const int g = adj_[3 * f + e];
        if (g < 0) break;
        const int gc = adjEdge_[3 * f + e];  // in g this edge runs v -> v_{c+2}, so v is its start
        f = g;
        c = gc;
        if (f == startF && c == startC) break;
      }
      if (++fanCount[v] > 1) {
        std::ostringstream s;
        s << "vertex " << v << " is non-manifold: its faces form more than one fan (the surface touches itself "
          << "there); duplicate the vertex for each fan or remove faces";
        throw InvalidInput(s.str());
      }
      vertexFace_[2 * v] = startF;
      vertexFace_[2 * v + 1] = startC;
      if (!closed) boundaryVertex_[v] = 1;
    }
  }
}

void SurfaceMesh::buildTopology() {
  const int nf = numFaces(), nv = numVertices();
  UnionFind uf(nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (adj_[3 * f + k] >= 0) uf.unite(f, adj_[3 * f + k]);
  faceComponent_.assign(nf, -1);
  std::vector<int> id(nf, -1);  // per root face: its component's number, in order of first face
  numComponents_ = 0;
  for (int f = 0; f < nf; ++f) {
    int& c = id[uf.find(f)];
    if (c < 0) c = numComponents_++;
    faceComponent_[f] = c;
  }
  om_ = std::make_unique<OM>();
  auto& m = om_->mesh;
  m.reserve(nv, numEdges_, nf);
  std::vector<OMMesh::VertexHandle> vh(nv);
  for (int v = 0; v < nv; ++v) vh[v] = m.add_vertex(OMMesh::Point(V_(v, 0), V_(v, 1), V_(v, 2)));
  checkCancelled();
  for (int f = 0; f < nf; ++f) {
    checkCancelledAt(f);
    auto fh = m.add_face(vh[F_(f, 0)], vh[F_(f, 1)], vh[F_(f, 2)]);
    if (!fh.is_valid()) throw Error("internal: OpenMesh rejected a validated face " + faceStr(F_, f));
  }
}

namespace {
// Spreads the low 21 bits of x so that two zero bits separate each (for 3D Morton codes).
std::uint64_t spread3(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}
}  // namespace

void SurfaceMesh::buildGeometry() {
  const int nf = numFaces(), nv = numVertices();
  // Slots: faces sorted along a Morton curve of their centroids, so that walking across the
  // surface walks through memory mostly forwards and within few cache lines and pages.
  {
    const Eigen::RowVector3d lo = V_.colwise().minCoeff(), hi = V_.colwise().maxCoeff();
    const double ext = std::max((hi - lo).maxCoeff(), 1e-300);
    std::vector<std::pair<std::uint64_t, int>> keys(nf);
    for (int f = 0; f < nf; ++f) {
      const Eigen::RowVector3d c = (V_.row(F_(f, 0)) + V_.row(F_(f, 1)) + V_.row(F_(f, 2))) / 3.0;
      const Eigen::RowVector3d q = (c - lo) / ext * double((1 << 21) - 1);
      keys[f] = {spread3(std::uint64_t(q[0])) | spread3(std::uint64_t(q[1])) << 1 | spread3(std::uint64_t(q[2])) << 2,
                 f};
    }
    checkCancelled();
    std::sort(keys.begin(), keys.end());
    checkCancelled();
    slot_.resize(nf);
    for (int i = 0; i < nf; ++i) slot_[keys[i].second] = i;
  }
  // in steps that check for Cancel: the first touch of the records' memory (190 bytes a face) took
  // 0.6 s at 700k triangles on a virtual machine, and Cancel waited for it
  layout_.reserve(nf);
  for (int f = 0; f < nf; f += 1 << 16) {
    checkCancelled();
    layout_.resize(std::min(nf, f + (1 << 16)));
  }
  faceNormals_.resize(nf, 3);
  cornerAngles_.resize(nf, 3);
  angleSums_ = Eigen::VectorXd::Zero(nv);
  for (int f = 0; f < nf; ++f) {
    checkCancelledAt(f);
    const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    faceNormals_.row(f) = n;
    FaceLayout& L = layout_[slot_[f]];
    L.face = f;
    L.origin = a;
    L.ex = (b - a).normalized();
    L.ey = n.cross(L.ex);
    L.p[0] = Eigen::Vector2d::Zero();
    L.p[1] = Eigen::Vector2d((b - a).norm(), 0.0);
    L.p[2] = Eigen::Vector2d((c - a).dot(L.ex), (c - a).dot(L.ey));
    const Eigen::Vector3d P[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const double ang = angleBetween(P[(k + 1) % 3] - P[k], P[(k + 2) % 3] - P[k]);
      cornerAngles_(f, k) = ang;
      angleSums_[F_(f, k)] += ang;
    }
  }
  double sum = 0;
  long count = 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      if (adj_[3 * f + k] < f) {  // each interior edge once (from its higher face), boundary edges too
        sum += (V_.row(F_(f, k)) - V_.row(F_(f, (k + 1) % 3))).norm();
        ++count;
      }
    }
  meanEdgeLength_ = count ? sum / count : 0.0;
  // (asked for in inner loops: the trimming asked for it per point, half of its time at 131k triangles)
  boundingBoxDiagonal_ = nv ? (V_.colwise().maxCoeff() - V_.colwise().minCoeff()).norm() : 0.0;
  checkCancelled();
  for (int f = 0; f < nf; ++f) {
    checkCancelledAt(f);
    for (int k = 0; k < 3; ++k) {
      FaceLayout& L = layout_[slot_[f]];
      const int g = adj_[3 * f + k];
      L.adj[k] = g >= 0 ? slot_[g] : -1;
      L.adjEdge[k] = static_cast<signed char>(adjEdge_[3 * f + k]);
      L.transport[k] = Eigen::Vector2d(1.0, 0.0);
      if (g < 0) continue;
      const int kk = adjEdge_[3 * f + k];
      const auto& Lf = L.p;
      const auto& Lg = layout_[slot_[g]].p;
      const Eigen::Vector2d ef = (Lf[(k + 1) % 3] - Lf[k]).normalized();
      const Eigen::Vector2d eg = (Lg[kk] - Lg[(kk + 1) % 3]).normalized();  // same edge, same sense
      L.transport[k] = Eigen::Vector2d(ef.dot(eg), ef.x() * eg.y() - ef.y() * eg.x());
    }
  }
}

Eigen::VectorXd SurfaceMesh::faceAreas() const {
  Eigen::VectorXd A(numFaces());
  for (const FaceLayout& L : layout_) A[L.face] = 0.5 * L.p[1].x() * L.p[2].y();
  return A;
}

double SurfaceMesh::totalArea() const { return faceAreas().sum(); }

Eigen::MatrixX3d SurfaceMesh::vertexNormals() const {
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(numVertices(), 3);
  for (int f = 0; f < numFaces(); ++f)
    for (int k = 0; k < 3; ++k) N.row(F_(f, k)) += cornerAngles_(f, k) * faceNormals_.row(f);
  for (int v = 0; v < numVertices(); ++v) {
    const double n = N.row(v).norm();
    if (n > 0) N.row(v) /= n;
  }
  return N;
}

Eigen::VectorXd SurfaceMesh::vertexAreas() const {
  Eigen::VectorXd A = Eigen::VectorXd::Zero(numVertices());
  const Eigen::VectorXd FA = faceAreas();
  for (int f = 0; f < numFaces(); ++f) {
    const double area = FA[f];
    const auto& ang = cornerAngles_.row(f);
    const int obtuse = ang[0] > M_PI / 2 ? 0 : ang[1] > M_PI / 2 ? 1 : ang[2] > M_PI / 2 ? 2 : -1;
    if (obtuse >= 0) {
      for (int k = 0; k < 3; ++k) A[F_(f, k)] += (k == obtuse ? 0.5 : 0.25) * area;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      // Voronoi part at corner k: (|e_k|^2 cot(angle at k+2) + |e_{k+2}|^2 cot(angle at k+1)) / 8
      const Eigen::Vector3d P0 = V_.row(F_(f, k)), P1 = V_.row(F_(f, (k + 1) % 3)), P2 = V_.row(F_(f, (k + 2) % 3));
      A[F_(f, k)] += ((P1 - P0).squaredNorm() / std::tan(ang[(k + 2) % 3]) +
                      (P2 - P0).squaredNorm() / std::tan(ang[(k + 1) % 3])) /
                     8.0;
    }
  }
  return A;
}

double SurfaceMesh::boundingBoxDiagonal() const { return boundingBoxDiagonal_; }

std::vector<std::vector<int>> SurfaceMesh::boundaryLoops() const {
  const auto& m = om_->mesh;
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(m.n_halfedges(), 0);
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    // OpenMesh boundary halfedges have the hole on their left; walk them and reverse so that
    // the surface lies on the left of the loop.
    std::vector<int> loop;
    auto cur = h;
    do {
      seen[cur.idx()] = 1;
      loop.push_back(m.from_vertex_handle(cur).idx());
      cur = m.next_halfedge_handle(cur);
    } while (cur != h);
    std::reverse(loop.begin(), loop.end());
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<int> SurfaceMesh::boundaryCorners(double minTurn) const {
  std::vector<int> out;
  for (const auto& loop : boundaryLoops()) {
    const size_t n = loop.size();
    for (size_t k = 0; k < n && n >= 3; ++k) {
      const Eigen::Vector3d d1 = V_.row(loop[k]) - V_.row(loop[(k + n - 1) % n]),
                            d2 = V_.row(loop[(k + 1) % n]) - V_.row(loop[k]);
      if (d1.norm() > 0 && d2.norm() > 0 && d1.dot(d2) < std::cos(minTurn) * d1.norm() * d2.norm())
        out.push_back(loop[k]);
    }
  }
  return out;
}

Eigen::Vector3d SurfaceMesh::position(const SurfacePoint& p) const {
  return p.bary[0] * V_.row(F_(p.face, 0)).transpose() + p.bary[1] * V_.row(F_(p.face, 1)).transpose() +
         p.bary[2] * V_.row(F_(p.face, 2)).transpose();
}

SurfacePoint SurfaceMesh::pointInFace(int f, const Eigen::Vector3d& x) const {
  const FaceLayout& L = layout(f);
  const Eigen::Vector3d d = x - L.origin;
  const Eigen::Vector2d q(d.dot(L.ex), d.dot(L.ey));
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const double twiceA = cross(L.p[1] - L.p[0], L.p[2] - L.p[0]);
  const double w1 = cross(q - L.p[0], L.p[2] - L.p[0]) / twiceA, w2 = cross(L.p[1] - L.p[0], q - L.p[0]) / twiceA;
  Eigen::Vector3d w = Eigen::Vector3d(1 - w1 - w2, w1, w2).cwiseMax(0.0);
  return SurfacePoint{f, w / w.sum()};
}

SurfacePoint SurfaceMesh::pointAtVertex(int v) const {
  if (v < 0 || v >= numVertices())
    throw InvalidInput("vertex " + std::to_string(v) + " is out of range [0, " + std::to_string(numVertices() - 1) +
                       "]");
  const int f = vertexFace_[2 * v], c = vertexFace_[2 * v + 1];
  if (f < 0) throw InvalidInput("vertex " + std::to_string(v) + " belongs to no triangle");
  SurfacePoint p{f, Eigen::Vector3d::Zero()};
  p.bary[c] = 1.0;
  return p;
}

void SurfaceMesh::checkSurfacePoint(const SurfacePoint& p, const char* what) const {
  std::ostringstream s;
  if (p.face < 0 || p.face >= numFaces()) {
    s << what << ": face index " << p.face << " is out of range [0, " << numFaces() - 1 << "]";
    throw InvalidInput(s.str());
  }
  checkBarycentric(p.bary, what);
}

void checkBarycentric(const Eigen::Vector3d& w, const std::string& what) {
  if (w.allFinite() && w.minCoeff() >= -1e-9 && std::abs(w.sum() - 1.0) <= 1e-9) return;
  std::ostringstream s;
  s << what << ": barycentric coordinates (" << w[0] << ", " << w[1] << ", " << w[2]
    << ") must be finite, non-negative and sum to 1";
  throw InvalidInput(s.str());
}

namespace {
// Closest point on triangle (Ericson, Real-Time Collision Detection 5.1.5), as barycentrics.
Eigen::Vector3d closestBary(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}
}  // namespace

SurfacePoint SurfaceMesh::closestPoint(const Eigen::Vector3d& q) const {
  if (!q.allFinite()) throw InvalidInput("closestPoint: the query point has a non-finite coordinate");
  SurfacePoint best;
  double bestD = std::numeric_limits<double>::infinity();
  // Depth first through the box tree, the nearer child first; a box farther than the best so far
  // is skipped (not one as far: on a tie the lowest face index wins, as a scan of every face gives).
  int stack[128], top = 0;  // depth <= log2(n) + 1 < 64 for any mesh that fits in memory
  if (!boxTree_.empty()) stack[top++] = 0;
  while (top > 0) {
    const BoxNode& node = boxTree_[stack[--top]];
    if (node.box.squaredExteriorDistance(q) > bestD) continue;
    if (node.child[0] < 0) {
      for (int k = node.begin; k < node.end; ++k) {
        const int f = boxFaces_[k];
        const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
        const Eigen::Vector3d w = closestBary(q, a, b, c);
        const double d = (w[0] * a + w[1] * b + w[2] * c - q).squaredNorm();
        if (d < bestD || (d == bestD && f < best.face)) {
          bestD = d;
          best.face = f;
          best.bary = w;
        }
      }
      continue;
    }
    const int a = node.child[0], b = node.child[1];
    const bool aFirst = boxTree_[a].box.squaredExteriorDistance(q) <= boxTree_[b].box.squaredExteriorDistance(q);
    stack[top++] = aFirst ? b : a;  // the nearer one on top
    stack[top++] = aFirst ? a : b;
  }
  if (best.face < 0) {  // every squared distance overflowed (past about 1e154): no point near the surface
    std::ostringstream s;
    s << "the point (" << q.x() << ", " << q.y() << ", " << q.z() << ") lies too far from the mesh to be projected "
      << "onto it: give a point near the surface";
    throw InvalidInput(s.str());
  }
  return best;
}

SurfaceMesh SurfaceMesh::submesh(const std::vector<int>& faces, std::vector<int>* vertexMap) const {
  if (faces.empty()) throw InvalidInput("a submesh needs at least one face");
  std::vector<int> newIndex(numVertices(), -1), old;
  Eigen::MatrixX3i F(faces.size(), 3);
  for (size_t i = 0; i < faces.size(); ++i) {
    const int f = faces[i];
    if (f < 0 || f >= numFaces()) throw InvalidInput("submesh: face index out of range");
    for (int k = 0; k < 3; ++k) {
      int& n = newIndex[F_(f, k)];
      if (n < 0) n = static_cast<int>(old.size()), old.push_back(F_(f, k));
      F(i, k) = n;
    }
  }
  Eigen::MatrixX3d V(old.size(), 3);
  for (size_t i = 0; i < old.size(); ++i) V.row(i) = V_.row(old[i]);
  SurfaceMesh sub(V, F);
  if (hasParameters()) {
    Eigen::MatrixXd uv(faces.size(), 6);
    Eigen::VectorXi chart(faces.size());
    for (size_t i = 0; i < faces.size(); ++i) {
      uv.row(i) = cornerUV_.row(faces[i]);
      chart[i] = chartOf(faces[i]);
    }
    sub.setParameters(uv, charts_, chart);
  }
  if (vertexMap) *vertexMap = std::move(old);
  return sub;
}

void SurfaceMesh::setParameters(const Eigen::MatrixXd& cornerUV, std::shared_ptr<const ExactSurface> exact) {
  if (cornerUV.rows() != F_.rows() || cornerUV.cols() != 6) {
    std::ostringstream s;
    s << "surface parameters must be an F x 6 array (u0 v0 u1 v1 u2 v2 per face); got " << cornerUV.rows() << " x "
      << cornerUV.cols() << " for " << F_.rows() << " faces";
    throw InvalidInput(s.str());
  }
  if (!cornerUV.allFinite()) throw InvalidInput("surface parameters contain non-finite values");
  cornerUV_ = cornerUV;
  charts_.assign(1, std::move(exact));
  faceChart_.resize(0);
}

void SurfaceMesh::setParameters(const Eigen::MatrixXd& cornerUV,
                                std::vector<std::shared_ptr<const ExactSurface>> charts,
                                const Eigen::VectorXi& faceChart) {
  if (charts.empty()) throw InvalidInput("surface parameters need at least one chart");
  if (faceChart.size() != F_.rows())
    throw InvalidInput("the chart index must have one entry per face (" + std::to_string(F_.rows()) + "), got " +
                       std::to_string(faceChart.size()));
  for (Eigen::Index f = 0; f < faceChart.size(); ++f)
    if (faceChart[f] < 0 || faceChart[f] >= static_cast<int>(charts.size()))
      throw InvalidInput("face " + std::to_string(f) + " names chart " + std::to_string(faceChart[f]) + " of " +
                         std::to_string(charts.size()));
  const bool exact = static_cast<bool>(charts[0]);
  for (const auto& c : charts)
    if (static_cast<bool>(c) != exact) throw InvalidInput("either every chart has an exact surface or none has");
  setParameters(cornerUV, charts[0]);
  charts_ = std::move(charts);
  if (charts_.size() > 1) faceChart_ = faceChart;
}

Eigen::MatrixX2d SurfaceMesh::vertexParameters() const {
  if (!hasParameters()) throw InvalidInput("this mesh has no surface parameters (it was not made from a CAD face)");
  Eigen::MatrixX2d UV = Eigen::MatrixX2d::Constant(numVertices(), 2, std::numeric_limits<double>::quiet_NaN());
  for (int f = numFaces() - 1; f >= 0; --f)
    for (int k = 0; k < 3; ++k) UV.row(F_(f, k)) << cornerUV_(f, 2 * k), cornerUV_(f, 2 * k + 1);
  return UV;
}

Eigen::Vector2d SurfaceMesh::parameters(const SurfacePoint& p) const {
  if (!hasParameters()) throw InvalidInput("this mesh has no surface parameters (it was not made from a CAD face)");
  checkSurfacePoint(p, "parameters");
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) uv += p.bary[k] * Eigen::Vector2d(cornerUV_(p.face, 2 * k), cornerUV_(p.face, 2 * k + 1));
  const ExactSurface* exact = exactSurface(p.face);
  if (!exact) return uv;
  uv = exact->project(position(p), uv);
  // A point on a boundary edge of the mesh maps onto the face's boundary (its trimming curve),
  // not onto the untrimmed surface beyond a chord; so does a point on an edge between two
  // charts (the curve the two faces share).
  for (int k = 0; k < 3; ++k) {
    if (p.bary[(k + 2) % 3] > 1e-12) continue;
    const int g = neighbor(p.face, k);
    if (g < 0 || chartOf(g) != chartOf(p.face)) return exact->projectToBoundary(uv);
  }
  return uv;
}

Eigen::Vector3d SurfaceMesh::exactPosition(const SurfacePoint& p) const {
  const ExactSurface* exact = exactSurface(p.face);
  if (!exact) return position(p);
  const Eigen::Vector2d uv = parameters(p);
  return exact->point(uv[0], uv[1]);
}

SurfacePoint SurfaceMesh::pointWithExactPosition(const Eigen::Vector3d& x) const {
  SurfacePoint s = closestPoint(x);
  if (!hasExactSurface()) return s;
  const double tol = 1e-13 * boundingBoxDiagonal();
  for (int it = 0; it < 10; ++it) {
    const Eigen::Vector3d d = x - exactPosition(s);
    if (d.norm() <= tol) break;
    s = closestPoint(position(s) + d);
  }
  return s;
}

}  // namespace geopat
