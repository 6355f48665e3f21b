#include "geopat/mesh/intrinsic_triangulation.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "openmesh_types.h"

namespace geopat {

IntrinsicTriangulation intrinsicTriangulation(const SurfaceMesh& m) {
  IntrinsicTriangulation tr;
  const auto& V = m.vertices();
  const auto& F = m.faces();
  for (int f = 0; f < m.numFaces(); ++f) {
    tr.T.push_back(F.row(f));
    Eigen::Vector3d l;
    for (int k = 0; k < 3; ++k) l[k] = (V.row(F(f, (k + 1) % 3)) - V.row(F(f, (k + 2) % 3))).norm();
    tr.l.push_back(l);
  }
  return tr;
}

namespace {
// Angle at the corner opposite side a in a triangle with sides a, b, c.
double angleOpposite(double a, double b, double c) {
  return std::acos(std::clamp((b * b + c * c - a * a) / (2 * b * c), -1.0, 1.0));
}
}  // namespace

// Intrinsic Delaunay triangulation by edge flips (Bobenko and Springborn 2007) on a copy of the
// connectivity; lengths of flipped edges come from unfolding the two triangles.
IntrinsicTriangulation intrinsicDelaunay(const SurfaceMesh& sm) {
  OMMesh m = SurfaceMeshAccess::mesh(sm);
  OpenMesh::EPropHandleT<double> len;
  m.add_property(len);
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    m.property(len, e) = (m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h))).norm();
  }
  int flips = 0;
  std::vector<OMMesh::EdgeHandle> stack(m.edges_begin(), m.edges_end());
  std::vector<char> queued(m.n_edges(), 1);
  auto L = [&](OMMesh::HalfedgeHandle h) { return m.property(len, m.edge_handle(h)); };
  while (!stack.empty()) {
    const auto e = stack.back();
    stack.pop_back();
    queued[e.idx()] = 0;
    if (m.is_boundary(e)) continue;
    const auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    const double lab = L(h0);
    const double l0a = L(m.next_halfedge_handle(h0)), l0b = L(m.prev_halfedge_handle(h0));
    const double l1a = L(m.next_halfedge_handle(h1)), l1b = L(m.prev_halfedge_handle(h1));
    const double alpha = angleOpposite(lab, l0a, l0b), beta = angleOpposite(lab, l1a, l1b);
    if (alpha + beta <= M_PI + 1e-12 || !m.is_flip_ok(e)) continue;
    // unfold: a = from(h0), b = to(h0), c opposite in face of h0, d opposite in face of h1
    // place a at 0 and b on the x axis; c above, d below
    const double ca = angleOpposite(l0a, lab, l0b);  // angle at a in triangle (a, b, c)
    const double da = angleOpposite(l1b, lab, l1a);  // angle at a in triangle (b, a, d)
    const Eigen::Vector2d c(l0b * std::cos(ca), l0b * std::sin(ca));
    const Eigen::Vector2d d(l1a * std::cos(da), -l1a * std::sin(da));
    m.flip(e);
    m.property(len, e) = (c - d).norm();
    ++flips;
    for (auto hh : {m.next_halfedge_handle(h0), m.prev_halfedge_handle(h0), m.next_halfedge_handle(h1),
                    m.prev_halfedge_handle(h1)}) {
      const auto ee = m.edge_handle(hh);
      if (!queued[ee.idx()]) queued[ee.idx()] = 1, stack.push_back(ee);
    }
  }
  IntrinsicTriangulation tr;
  tr.flips = flips;
  for (auto f : m.faces()) {
    Eigen::Vector3i t;
    Eigen::Vector3d l;
    int k = 0;
    OMMesh::HalfedgeHandle hs[3];
    for (auto h : m.fh_range(f)) hs[k++] = h;
    // corner k is the from-vertex of halfedge k; the edge opposite it is halfedge k+1
    for (k = 0; k < 3; ++k) {
      t[k] = m.from_vertex_handle(hs[k]).idx();
      l[k] = m.property(len, m.edge_handle(hs[(k + 1) % 3]));
    }
    tr.T.push_back(t);
    tr.l.push_back(l);
  }
  return tr;
}

IntrinsicTriangulation subdivide(const IntrinsicTriangulation& t, int& numVertices) {
  std::unordered_map<std::uint64_t, int> mid;
  auto midpoint = [&](int a, int b) {
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
    auto [it, fresh] = mid.emplace(key, numVertices);
    if (fresh) ++numVertices;
    return it->second;
  };
  IntrinsicTriangulation out;
  out.flips = t.flips;
  out.T.reserve(4 * t.T.size());
  out.l.reserve(4 * t.T.size());
  for (size_t f = 0; f < t.T.size(); ++f) {
    const Eigen::Vector3i& T = t.T[f];
    const Eigen::Vector3d& l = t.l[f];  // l[k]: edge opposite corner k
    // m[k]: midpoint of the edge opposite corner k (between corners k+1 and k+2)
    const int m[3] = {midpoint(T[1], T[2]), midpoint(T[2], T[0]), midpoint(T[0], T[1])};
    for (int k = 0; k < 3; ++k) {
      // corner triangle (T[k], m[k+2], m[k+1]): sides opposite: T[k] -> l[k]/2, m[k+2] -> l[k+2]/2...
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      out.T.emplace_back(T[k], m[k2], m[k1]);
      // opposite T[k]: segment m[k2]-m[k1], half of the side opposite k (midline); opposite m[k2]
      // (on side k,k1): segment T[k]-m[k1], half of side k1; opposite m[k1]: T[k]-m[k2], half of k2
      out.l.emplace_back(0.5 * l[k], 0.5 * l[k1], 0.5 * l[k2]);
    }
    out.T.emplace_back(m[0], m[1], m[2]);
    out.l.emplace_back(0.5 * l[0], 0.5 * l[1], 0.5 * l[2]);
  }
  return out;
}

}  // namespace geopat
