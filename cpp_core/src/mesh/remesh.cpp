#include "geopat/mesh/remesh.h"
#include "geopat/core/plane.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "openmesh_types.h"

namespace geopat {
namespace {

using VH = OMMesh::VertexHandle;
using HH = OMMesh::HalfedgeHandle;

class Remesher {
 public:
  Remesher(const ParameterisedMesh& in, const ExactSurface& S, const EdgeSizing& sizing) : S_(S), sizing_(sizing) {
    m_.request_vertex_status();
    m_.request_edge_status();
    m_.request_face_status();
    m_.add_property(uv_);
    m_.add_property(tag_);
    m_.add_property(target_);
    std::vector<VH> vh(in.V.rows());
    const bool tagged = in.tag.size() == in.V.rows();
    for (Eigen::Index i = 0; i < in.V.rows(); ++i) {
      vh[i] = m_.add_vertex(OMMesh::Point(in.V(i, 0), in.V(i, 1), in.V(i, 2)));
      m_.property(uv_, vh[i]) = in.UV.row(i).transpose();
      m_.property(tag_, vh[i]) = tagged ? in.tag[i] : 0;
      m_.property(target_, vh[i]) = sizing_.at(S_.maxCurvature(in.UV(i, 0), in.UV(i, 1)));
    }
    for (Eigen::Index f = 0; f < in.F.rows(); ++f) {
      if (!m_.add_face(vh[in.F(f, 0)], vh[in.F(f, 1)], vh[in.F(f, 2)]).is_valid())
        throw InvalidInput("the triangles to remesh are not a manifold surface (triangle " + std::to_string(f) + ")");
    }
  }

  void run(int iterations, int maxVertices) {
    removeDegenerate();
    maxVertices_ = maxVertices;
    live_ = static_cast<long long>(m_.n_vertices());
    for (int it = 0; it < iterations; ++it) {
      checkCancelled();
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
    out.tag.resize(m_.n_vertices());
    for (auto v : m_.vertices()) out.tag[v.idx()] = m_.property(tag_, v);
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
    m_.property(target_, v) = sizing_.at(S_.maxCurvature(uv[0], uv[1]));
    const Eigen::Vector3d x = S_.point(uv[0], uv[1]);
    m_.set_point(v, OMMesh::Point(x[0], x[1], x[2]));
  }
  double target(VH a, VH b) const { return std::min(m_.property(target_, a), m_.property(target_, b)); }
  double target(OMMesh::EdgeHandle e) const {
    const HH h = m_.halfedge_handle(e, 0);
    return target(m_.from_vertex_handle(h), m_.to_vertex_handle(h));
  }
  double length(OMMesh::EdgeHandle e) const {
    const HH h = m_.halfedge_handle(e, 0);
    return (P(m_.to_vertex_handle(h)) - P(m_.from_vertex_handle(h))).norm();
  }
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
    const size_t ne = m_.n_edges();
    for (size_t i = 0; i < ne; ++i) {
      const auto e = m_.edge_handle(static_cast<int>(i));
      // the boundary was refined on the trimming curves already and stays as it is
      if (m_.status(e).deleted() || m_.is_boundary(e) || length(e) <= 4.0 / 3.0 * target(e)) continue;
      const HH h = m_.halfedge_handle(e, 0);
      const VH a = m_.from_vertex_handle(h), b = m_.to_vertex_handle(h);
      const Eigen::Vector2d mid = 0.5 * (UV(a) + UV(b));
      if (maxVertices_ > 0 && ++live_ > maxVertices_)
        throw InvalidInput("remeshing this face passed max_vertices = " + std::to_string(maxVertices_) +
                           " vertices: raise max_vertices, or give a larger max_edge_length");
      const VH v = m_.add_vertex(OMMesh::Point(0, 0, 0));
      m_.property(tag_, v) = 0;
      place(v, mid);
      m_.split(e, v);
    }
  }

  // Triangles of (nearly) zero area in the parameter plane, as BRepMesh makes along straight
  // boundaries: flip their longest edge when it is interior, else drop a boundary sliver.
  void removeDegenerate() {
    for (int pass = 0; pass < 3; ++pass) {
      int changed = 0;
      for (auto f : m_.faces()) {
        if (m_.status(f).deleted()) continue;
        HH longest;
        double best = -1;
        for (auto h : m_.fh_range(f)) {
          const double l = (UV(m_.to_vertex_handle(h)) - UV(m_.from_vertex_handle(h))).squaredNorm();
          if (l > best) best = l, longest = h;
        }
        if (!(uvArea(f) <= 1e-12 * best)) continue;
        const auto e = m_.edge_handle(longest);
        const VH opposite = m_.to_vertex_handle(m_.next_halfedge_handle(longest));
        if (!m_.is_boundary(e)) {
          if (!m_.is_flip_ok(e)) continue;
          const HH o = m_.opposite_halfedge_handle(longest);
          const VH a = m_.from_vertex_handle(longest), b = m_.to_vertex_handle(longest);
          const VH d = m_.to_vertex_handle(m_.next_halfedge_handle(o));
          if (!(cross2(UV(d) - UV(opposite), UV(a) - UV(opposite)) > 0 &&
                cross2(UV(b) - UV(opposite), UV(d) - UV(opposite)) > 0))
            continue;
          m_.flip(e);
          ++changed;
        } else if (!m_.is_boundary(opposite)) {
          m_.delete_face(f, false);
          ++changed;
        }
      }
      if (!changed) break;
    }
    m_.garbage_collection();
  }

  void collapseShort() {
    for (auto e : m_.edges()) {
      if (m_.status(e).deleted() || length(e) >= 4.0 / 5.0 * target(e)) continue;
      for (int side = 0; side < 2; ++side) {
        const HH h = m_.halfedge_handle(e, side);
        const VH from = m_.from_vertex_handle(h), to = m_.to_vertex_handle(h);
        if (m_.is_boundary(from) || !m_.is_collapse_ok(h)) continue;
        bool ok = true;
        for (auto w : m_.vv_range(from))
          if ((P(w) - P(to)).norm() > 4.0 / 3.0 * target(w, to)) ok = false;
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
        --live_;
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
  OpenMesh::VPropHandleT<int> tag_;
  OpenMesh::VPropHandleT<double> target_;
  const ExactSurface& S_;
  EdgeSizing sizing_;
  int maxVertices_ = 0;  // 0: no bound
  long long live_ = 0;   // vertices not collapsed away
};

}  // namespace

ParameterisedMesh remeshOnSurface(const ParameterisedMesh& mesh, const ExactSurface& surface,
                                  const RemeshOptions& options) {
  if (!(options.sizing.maxLength > 0) || !(options.sizing.minLength >= 0))
    throw InvalidInput("remeshing needs a positive target edge length");
  if (mesh.UV.rows() != mesh.V.rows()) throw InvalidInput("remeshing needs (u, v) for every vertex");
  Remesher r(mesh, surface, options.sizing);
  r.run(options.iterations, options.maxVertices);
  return r.result();
}

}  // namespace geopat
