#include "geopat/mesh/remesh.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "geopat/core/error.h"
#include "openmesh_types.h"

namespace geopat {
namespace {

using VH = OMMesh::VertexHandle;
using HH = OMMesh::HalfedgeHandle;

class Remesher {
 public:
  Remesher(const ParameterisedMesh& in, const ExactSurface& S, double L) : S_(S), L_(L) {
    m_.request_vertex_status();
    m_.request_edge_status();
    m_.request_face_status();
    m_.add_property(uv_);
    std::vector<VH> vh(in.V.rows());
    for (Eigen::Index i = 0; i < in.V.rows(); ++i) {
      vh[i] = m_.add_vertex(OMMesh::Point(in.V(i, 0), in.V(i, 1), in.V(i, 2)));
      m_.property(uv_, vh[i]) = in.UV.row(i).transpose();
    }
    for (Eigen::Index f = 0; f < in.F.rows(); ++f) m_.add_face(vh[in.F(f, 0)], vh[in.F(f, 1)], vh[in.F(f, 2)]);
  }

  void run(int iterations) {
    for (int it = 0; it < iterations; ++it) {
      splitLong();
      collapseShort();
      flipDelaunay();
      relax();
    }
    flipDelaunay();
  }

  ParameterisedMesh result() {
    m_.garbage_collection();
    ParameterisedMesh out;
    out.V.resize(m_.n_vertices(), 3);
    out.UV.resize(m_.n_vertices(), 2);
    for (auto v : m_.vertices()) {
      const auto& p = m_.point(v);
      out.V.row(v.idx()) << p[0], p[1], p[2];
      out.UV.row(v.idx()) = m_.property(uv_, v).transpose();
    }
    out.F.resize(m_.n_faces(), 3);
    for (auto f : m_.faces()) {
      int k = 0;
      for (auto v : m_.fv_range(f)) out.F(f.idx(), k++) = v.idx();
    }
    return out;
  }

 private:
  Eigen::Vector3d P(VH v) const {
    const auto& p = m_.point(v);
    return {p[0], p[1], p[2]};
  }
  Eigen::Vector2d& UV(VH v) { return m_.property(uv_, v); }
  void place(VH v, const Eigen::Vector2d& uv) {
    UV(v) = uv;
    const Eigen::Vector3d x = S_.point(uv[0], uv[1]);
    m_.set_point(v, OMMesh::Point(x[0], x[1], x[2]));
  }
  double length(OMMesh::EdgeHandle e) const {
    const HH h = m_.halfedge_handle(e, 0);
    return (P(m_.to_vertex_handle(h)) - P(m_.from_vertex_handle(h))).norm();
  }
  static double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
  // Signed area in the parameter plane of face f (positive: counter-clockwise, as made).
  double uvArea(OMMesh::FaceHandle f) {
    Eigen::Vector2d q[3];
    int k = 0;
    for (auto v : m_.fv_range(f)) q[k++] = UV(v);
    return cross2(q[1] - q[0], q[2] - q[0]);
  }
  bool facesAroundPositive(VH v) {
    for (auto f : m_.vf_range(v))
      if (!(uvArea(f) > 0)) return false;
    return true;
  }

  void splitLong() {
    const double hi = 4.0 / 3.0 * L_;
    const size_t ne = m_.n_edges();
    for (size_t i = 0; i < ne; ++i) {
      const auto e = m_.edge_handle(static_cast<int>(i));
      if (m_.status(e).deleted() || length(e) <= hi) continue;
      const HH h = m_.halfedge_handle(e, 0);
      const VH a = m_.from_vertex_handle(h), b = m_.to_vertex_handle(h);
      Eigen::Vector2d mid = 0.5 * (UV(a) + UV(b));
      const bool boundary = m_.is_boundary(e);
      if (boundary) mid = S_.projectToBoundary(mid);
      const VH v = m_.add_vertex(OMMesh::Point(0, 0, 0));
      place(v, mid);
      m_.split(e, v);
      if (!facesAroundPositive(v) && !boundary) {
        // a fold (strongly curved parameter lines): keep the plain midpoint instead
        place(v, 0.5 * (UV(a) + UV(b)));
      }
    }
  }

  void collapseShort() {
    const double lo = 4.0 / 5.0 * L_, hi = 4.0 / 3.0 * L_;
    for (auto e : m_.edges()) {
      if (m_.status(e).deleted() || length(e) >= lo) continue;
      for (int side = 0; side < 2; ++side) {
        const HH h = m_.halfedge_handle(e, side);
        const VH from = m_.from_vertex_handle(h), to = m_.to_vertex_handle(h);
        if (m_.is_boundary(from) || !m_.is_collapse_ok(h)) continue;
        bool ok = true;
        for (auto w : m_.vv_range(from))
          if ((P(w) - P(to)).norm() > hi) ok = false;
        if (!ok) continue;
        // the faces that remain around `from` must not fold in the parameter plane
        const Eigen::Vector2d keep = UV(from);
        UV(from) = UV(to);
        for (auto f : m_.vf_range(from)) {
          bool touchesTo = false;
          for (auto v : m_.fv_range(f)) touchesTo |= v == to;
          if (!touchesTo && !(uvArea(f) > 0)) ok = false;
        }
        UV(from) = keep;
        if (!ok) continue;
        m_.collapse(h);
        break;
      }
    }
  }

  void flipDelaunay() {
    for (int pass = 0; pass < 4; ++pass) {
      int flips = 0;
      for (auto e : m_.edges()) {
        if (m_.status(e).deleted() || m_.is_boundary(e) || !m_.is_flip_ok(e)) continue;
        const HH h0 = m_.halfedge_handle(e, 0), h1 = m_.halfedge_handle(e, 1);
        const VH a = m_.to_vertex_handle(h0), b = m_.to_vertex_handle(h1);
        const VH c = m_.to_vertex_handle(m_.next_halfedge_handle(h0));
        const VH d = m_.to_vertex_handle(m_.next_halfedge_handle(h1));
        auto angleAt = [&](VH o, VH x, VH y) {
          const Eigen::Vector3d u = P(x) - P(o), w = P(y) - P(o);
          return std::atan2(u.cross(w).norm(), u.dot(w));
        };
        if (angleAt(c, a, b) + angleAt(d, a, b) <= M_PI + 1e-12) continue;
        // the new edge c-d must leave both triangles counter-clockwise in the parameter plane
        if (!(cross2(UV(d) - UV(c), UV(a) - UV(c)) > 0 && cross2(UV(b) - UV(c), UV(d) - UV(c)) > 0)) continue;
        m_.flip(e);
        ++flips;
      }
      if (!flips) break;
    }
  }

  void relax() {
    std::vector<Eigen::Vector2d> target(m_.n_vertices());
    std::vector<char> move(m_.n_vertices(), 0);
    for (auto v : m_.vertices()) {
      if (m_.status(v).deleted() || m_.is_boundary(v)) continue;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      int n = 0;
      for (auto w : m_.vv_range(v)) {
        c += P(w);
        ++n;
      }
      if (n < 3) continue;
      c /= n;
      // tangential step from the 3D centroid, in parameters: least squares with [S_u S_v]
      const Eigen::Matrix3d D = S_.firstDerivatives(UV(v)[0], UV(v)[1]);
      Eigen::Matrix<double, 3, 2> J;
      J << D.col(1), D.col(2);
      const Eigen::Vector2d duv = (J.transpose() * J).ldlt().solve(J.transpose() * (c - P(v)));
      if (!duv.allFinite()) continue;
      target[v.idx()] = UV(v) + duv;
      move[v.idx()] = 1;
    }
    for (auto v : m_.vertices()) {
      if (!move[v.idx()]) continue;
      const Eigen::Vector2d old = UV(v);
      const OMMesh::Point oldP = m_.point(v);
      place(v, target[v.idx()]);
      if (!facesAroundPositive(v)) {
        UV(v) = old;
        m_.set_point(v, oldP);
      }
    }
  }

  OMMesh m_;
  OpenMesh::VPropHandleT<Eigen::Vector2d> uv_;
  const ExactSurface& S_;
  double L_;
};

}  // namespace

ParameterisedMesh remeshOnSurface(const ParameterisedMesh& mesh, const ExactSurface& surface,
                                  const RemeshOptions& options) {
  if (!(options.targetEdgeLength > 0)) throw InvalidInput("remeshing needs a positive target edge length");
  if (mesh.UV.rows() != mesh.V.rows()) throw InvalidInput("remeshing needs (u, v) for every vertex");
  Remesher r(mesh, surface, options.targetEdgeLength);
  r.run(options.iterations);
  return r.result();
}

}  // namespace geopat
