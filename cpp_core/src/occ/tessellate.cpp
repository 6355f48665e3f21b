// OpenCASCADE lives here only. This file includes neither OpenMesh nor pybind11 headers.
#include "geopat/occ/tessellate.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <Geom2dAPI_ProjectPointOnCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <TopoDS_Edge.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "geopat/core/error.h"

namespace geopat {
namespace {

Eigen::Vector3d toEigen(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Eigen::Vector3d toEigen(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }

class OccSurface final : public ExactSurface {
 public:
  OccSurface(Handle(Geom_Surface) s, const TopoDS_Face& face, double u0, double u1, double v0, double v1)
      : s_(std::move(s)), bounds_(u0, u1, v0, v1) {
    s_->Bounds(su0_, su1_, sv0_, sv1_);
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
      double f, l;
      Handle(Geom2d_Curve) c = BRep_Tool::CurveOnSurface(TopoDS::Edge(ex.Current()), face, f, l);
      if (!c.IsNull()) boundary_.push_back({c, f, l});
    }
  }
  Eigen::Vector2d projectToBoundary(const Eigen::Vector2d& uv) const override {
    const gp_Pnt2d q(uv[0], uv[1]);
    Eigen::Vector2d best = uv;
    double bestD = std::numeric_limits<double>::infinity();
    auto consider = [&](const gp_Pnt2d& p) {
      const double d = p.SquareDistance(q);
      if (d < bestD) {
        bestD = d;
        best = Eigen::Vector2d(p.X(), p.Y());
      }
    };
    for (const auto& b : boundary_) {
      consider(b.curve->Value(b.first));
      consider(b.curve->Value(b.last));
      Geom2dAPI_ProjectPointOnCurve proj(q, b.curve, b.first, b.last);
      if (proj.NbPoints() > 0) consider(proj.NearestPoint());
    }
    return best;
  }
  Eigen::Vector3d point(double u, double v) const override { return toEigen(s_->Value(u, v)); }
  Eigen::Matrix3d firstDerivatives(double u, double v) const override {
    gp_Pnt p;
    gp_Vec du, dv;
    s_->D1(u, v, p, du, dv);
    Eigen::Matrix3d m;
    m.col(0) = toEigen(p);
    m.col(1) = toEigen(du);
    m.col(2) = toEigen(dv);
    return m;
  }
  double gaussianCurvature(double u, double v) const override {
    GeomLProp_SLProps props(s_, u, v, 2, 1e-12);
    return props.IsCurvatureDefined() ? props.GaussianCurvature() : 0.0;
  }
  Eigen::Vector2d project(const Eigen::Vector3d& q, const Eigen::Vector2d& uv0) const override {
    Eigen::Vector2d uv = uv0;
    double best = (point(uv[0], uv[1]) - q).squaredNorm();
    for (int it = 0; it < 30; ++it) {
      gp_Pnt p;
      gp_Vec su, sv, suu, svv, suv;
      s_->D2(uv[0], uv[1], p, su, sv, suu, svv, suv);
      const Eigen::Vector3d r = toEigen(p) - q, Su = toEigen(su), Sv = toEigen(sv);
      Eigen::Matrix2d J;
      J << Su.dot(Su) + r.dot(toEigen(suu)), Su.dot(Sv) + r.dot(toEigen(suv)), Su.dot(Sv) + r.dot(toEigen(suv)),
          Sv.dot(Sv) + r.dot(toEigen(svv));
      const Eigen::Vector2d g(r.dot(Su), r.dot(Sv));
      Eigen::Vector2d step = -J.ldlt().solve(g);
      if (!step.allFinite() || J.determinant() <= 0) {
        // Gauss-Newton step with the first fundamental form, always a descent direction.
        Eigen::Matrix2d G;
        G << Su.dot(Su), Su.dot(Sv), Su.dot(Sv), Sv.dot(Sv);
        step = -G.ldlt().solve(g);
      }
      if (!step.allFinite()) break;
      double t = 1.0;
      bool improved = false;
      for (int ls = 0; ls < 20; ++ls, t *= 0.5) {
        Eigen::Vector2d cand = clampUV(uv + t * step);
        const double d = (point(cand[0], cand[1]) - q).squaredNorm();
        if (d <= best) {
          improved = d < best;
          best = d;
          uv = cand;
          break;
        }
      }
      if (!improved || t * step.norm() < 1e-15 * (1.0 + uv.norm())) break;
    }
    return uv;
  }
  Eigen::Vector4d bounds() const override { return bounds_; }

 private:
  Eigen::Vector2d clampUV(Eigen::Vector2d uv) const {
    if (!s_->IsUPeriodic()) uv[0] = std::clamp(uv[0], su0_, su1_);
    if (!s_->IsVPeriodic()) uv[1] = std::clamp(uv[1], sv0_, sv1_);
    return uv;
  }
  struct Trim {
    Handle(Geom2d_Curve) curve;
    double first, last;
  };
  Handle(Geom_Surface) s_;
  Eigen::Vector4d bounds_;
  double su0_, su1_, sv0_, sv1_;
  std::vector<Trim> boundary_;
};

TopoDS_Shape readBrep(const std::string& brep) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  std::istringstream in(brep);
  try {
    BRepTools::Read(shape, in, builder);
  } catch (const Standard_Failure& e) {
    throw InvalidInput(std::string("cannot read the BREP string: ") + e.GetMessageString());
  }
  if (shape.IsNull())
    throw InvalidInput("cannot read the BREP string: pass the text of shape.exportBrepToString()");
  return shape;
}

TopoDS_Face pickFace(const TopoDS_Shape& shape, int index) {
  int i = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next(), ++i)
    if (i == index) return TopoDS::Face(ex.Current());
  std::ostringstream s;
  s << "face index " << index << " is out of range: the shape has " << i << " face(s)";
  throw InvalidInput(s.str());
}

// Vertices closer than tol are merged (seams of closed surfaces, poles). Returns the map.
std::vector<int> weld(const Eigen::MatrixX3d& V, double tol) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> rep(n);
  std::unordered_map<long long, std::vector<int>> grid;
  auto key = [&](long long x, long long y, long long z) { return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL); };
  for (int i = 0; i < n; ++i) {
    const long long cx = std::llround(std::floor(V(i, 0) / tol)), cy = std::llround(std::floor(V(i, 1) / tol)),
                    cz = std::llround(std::floor(V(i, 2) / tol));
    rep[i] = i;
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

// Inverts a monotone piecewise-linear map x -> c(x) (c given at xs) at n+1 uniform fractions.
std::vector<double> equalArcLength(const std::vector<double>& xs, const std::vector<double>& c, int n) {
  std::vector<double> out(n + 1);
  const double total = c.back();
  size_t j = 0;
  for (int i = 0; i <= n; ++i) {
    const double target = total * i / n;
    while (j + 2 < c.size() && c[j + 1] < target) ++j;
    const double span = c[j + 1] - c[j];
    const double t = span > 0 ? std::clamp((target - c[j]) / span, 0.0, 1.0) : 0.0;
    out[i] = xs[j] + t * (xs[j + 1] - xs[j]);
  }
  out.front() = xs.front();
  out.back() = xs.back();
  return out;
}

struct RawMesh {
  std::vector<Eigen::Vector3d> P;
  std::vector<Eigen::Vector2d> UV;
  std::vector<Eigen::Vector3i> T;
  double h = 0;  // the edge length aimed at
};

RawMesh gridMesh(const Handle(Geom_Surface)& S, double u0, double u1, double v0, double v1,
                 const TessellationOptions& opt) {
  const int np = 65;
  std::vector<double> us(np), vs(np);
  for (int i = 0; i < np; ++i) {
    us[i] = u0 + (u1 - u0) * i / (np - 1);
    vs[i] = v0 + (v1 - v0) * i / (np - 1);
  }
  std::vector<Eigen::Vector3d> probe(np * np);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  double kmax = 0;
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) {
      probe[j * np + i] = toEigen(S->Value(us[i], vs[j]));
      lo = lo.cwiseMin(probe[j * np + i]);
      hi = hi.cwiseMax(probe[j * np + i]);
      if (opt.deflection > 0) {
        GeomLProp_SLProps props(S, us[i], vs[j], 2, 1e-9);
        if (props.IsCurvatureDefined())
          kmax = std::max({kmax, std::abs(props.MaxCurvature()), std::abs(props.MinCurvature())});
      }
    }
  double h = opt.maxEdgeLength > 0 ? opt.maxEdgeLength : (hi - lo).norm() / 50.0;
  if (opt.deflection > 0 && kmax > 0) h = std::min(h, std::sqrt(8.0 * opt.deflection / kmax));
  // Mean cumulative arc length along each parameter direction.
  std::vector<double> cu(np, 0.0), cv(np, 0.0);
  double maxLu = 0, maxLv = 0;
  for (int j = 0; j < np; ++j) {
    double acc = 0;
    for (int i = 1; i < np; ++i) {
      acc += (probe[j * np + i] - probe[j * np + i - 1]).norm();
      cu[i] += acc / np;
    }
    maxLu = std::max(maxLu, acc);
  }
  for (int i = 0; i < np; ++i) {
    double acc = 0;
    for (int j = 1; j < np; ++j) {
      acc += (probe[j * np + i] - probe[(j - 1) * np + i]).norm();
      cv[j] += acc / np;
    }
    maxLv = std::max(maxLv, acc);
  }
  const double nuD = std::max(2.0, std::ceil(maxLu / h)), nvD = std::max(2.0, std::ceil(maxLv / h));
  if ((nuD + 1) * (nvD + 1) > opt.maxVertices) {
    std::ostringstream s;
    s << "tessellation would need about " << (nuD + 1) * (nvD + 1) << " vertices (more than maxVertices = "
      << opt.maxVertices << "): increase maxEdgeLength or deflection";
    throw InvalidInput(s.str());
  }
  const int nu = static_cast<int>(nuD), nvv = static_cast<int>(nvD);
  const std::vector<double> ug = equalArcLength(us, cu, nu), vg = equalArcLength(vs, cv, nvv);
  RawMesh m;
  m.h = h;
  m.P.reserve((nu + 1) * (nvv + 1));
  for (int j = 0; j <= nvv; ++j)
    for (int i = 0; i <= nu; ++i) {
      m.P.push_back(toEigen(S->Value(ug[i], vg[j])));
      m.UV.emplace_back(ug[i], vg[j]);
    }
  auto id = [&](int i, int j) { return j * (nu + 1) + i; };
  for (int j = 0; j < nvv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((m.P[a] - m.P[c]).squaredNorm() <= (m.P[b] - m.P[d]).squaredNorm()) {
        m.T.emplace_back(a, b, c);
        m.T.emplace_back(a, c, d);
      } else {
        m.T.emplace_back(a, b, d);
        m.T.emplace_back(b, c, d);
      }
    }
  return m;
}

RawMesh brepMesh(const TopoDS_Face& face, const Handle(Geom_Surface)& S, double u0, double u1, double v0,
                 double v1, const TessellationOptions& opt) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int j = 0; j <= 16; ++j)
    for (int i = 0; i <= 16; ++i) {
      const Eigen::Vector3d p = toEigen(S->Value(u0 + (u1 - u0) * i / 16, v0 + (v1 - v0) * j / 16));
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double h = opt.maxEdgeLength > 0 ? opt.maxEdgeLength : (hi - lo).norm() / 50.0;
  const double defl = opt.deflection > 0 ? opt.deflection : h / 20.0;
  TopoDS_Face f = face;
  BRepTools::Clean(f);
  BRepMesh_IncrementalMesh mesher(f, defl, Standard_False, 0.2, Standard_False);
  TopLoc_Location loc;
  Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(f, loc);
  if (tri.IsNull() || tri->NbTriangles() == 0)
    throw InvalidInput("OpenCASCADE could not mesh this trimmed face: check that it is valid (Part > Check geometry)");
  RawMesh m;
  m.h = h;
  const gp_Trsf trsf = loc.Transformation();
  for (int i = 1; i <= tri->NbNodes(); ++i) {
    m.P.push_back(toEigen(tri->Node(i).Transformed(trsf)));
    const gp_Pnt2d uv = tri->HasUVNodes() ? tri->UVNode(i) : gp_Pnt2d(0, 0);
    m.UV.emplace_back(uv.X(), uv.Y());
  }
  for (int t = 1; t <= tri->NbTriangles(); ++t) {
    int a, b, c;
    tri->Triangle(t).Get(a, b, c);
    m.T.emplace_back(a - 1, b - 1, c - 1);
  }
  // BRepMesh returns triangles oriented with the face already; undo so that the caller can
  // apply the face orientation uniformly.
  if (face.Orientation() == TopAbs_REVERSED)
    for (auto& t : m.T) std::swap(t[1], t[2]);
  return m;
}

}  // namespace

int countBrepFaces(const std::string& brep) {
  const TopoDS_Shape shape = readBrep(brep);
  int n = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) ++n;
  return n;
}

FaceTessellation tessellateBrepFace(const std::string& brep, const TessellationOptions& opt) {
  if (opt.maxEdgeLength < 0 || !std::isfinite(opt.maxEdgeLength))
    throw InvalidInput("maxEdgeLength must be >= 0 (0 chooses it from the face's size)");
  if (opt.deflection < 0 || !std::isfinite(opt.deflection))
    throw InvalidInput("deflection must be >= 0 (0: no chord limit)");
  const TopoDS_Shape shape = readBrep(brep);
  const TopoDS_Face face = pickFace(shape, opt.faceIndex);
  try {
    Handle(Geom_Surface) S = BRep_Tool::Surface(face);
    if (S.IsNull()) throw InvalidInput("the face has no surface");
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    if (!(u1 > u0 && v1 > v0)) throw InvalidInput("the face has an empty parameter range");
    // Does the face cover its whole parameter rectangle (untrimmed)?
    BRepTopAdaptor_FClass2d classifier(face, 1e-9);
    bool covers = true;
    for (int j = 0; j <= 20 && covers; ++j)
      for (int i = 0; i <= 20 && covers; ++i) {
        const double u = u0 + (u1 - u0) * (0.001 + 0.998 * i / 20.0), v = v0 + (v1 - v0) * (0.001 + 0.998 * j / 20.0);
        if (classifier.Perform(gp_Pnt2d(u, v)) == TopAbs_OUT) covers = false;
      }
    FaceTessellation out;
    out.method = covers ? "grid" : "brepmesh";
    RawMesh m = covers ? gridMesh(S, u0, u1, v0, v1, opt) : brepMesh(face, S, u0, u1, v0, v1, opt);
    // Weld seams and poles.
    Eigen::MatrixX3d P(m.P.size(), 3);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (size_t i = 0; i < m.P.size(); ++i) {
      P.row(i) = m.P[i];
      lo = lo.cwiseMin(m.P[i]);
      hi = hi.cwiseMax(m.P[i]);
    }
    const double tol = std::max(1e-9 * (hi - lo).norm(), 1e-12);
    const std::vector<int> rep = weld(P, tol);
    std::vector<int> newId(P.rows(), -1);
    int nv = 0;
    for (int i = 0; i < P.rows(); ++i)
      if (rep[i] == i) newId[i] = nv++;
    out.V.resize(nv, 3);
    out.vertexUV.resize(nv, 2);
    out.welded = nv < P.rows();
    for (int i = 0; i < P.rows(); ++i)
      if (rep[i] == i) {
        out.V.row(newId[i]) = P.row(i);
        out.vertexUV.row(newId[i]) = m.UV[i].transpose();
      }
    out.reversed = face.Orientation() == TopAbs_REVERSED;
    out.targetEdgeLength = m.h;
    std::vector<Eigen::Vector3i> tris;
    std::vector<Eigen::Matrix<double, 1, 6>> uvs;
    const bool flip = face.Orientation() == TopAbs_REVERSED;
    for (const auto& t : m.T) {
      Eigen::Vector3i c(newId[rep[t[0]]], newId[rep[t[1]]], newId[rep[t[2]]]);
      if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
      const Eigen::Vector3d a = out.V.row(c[0]), b = out.V.row(c[1]), d = out.V.row(c[2]);
      const double longest = std::max({(b - a).squaredNorm(), (d - b).squaredNorm(), (a - d).squaredNorm()});
      if (!((b - a).cross(d - a).norm() > 1e-12 * longest)) continue;
      Eigen::Matrix<double, 1, 6> uv;
      uv << m.UV[t[0]].transpose(), m.UV[t[1]].transpose(), m.UV[t[2]].transpose();
      if (flip) {
        std::swap(c[1], c[2]);
        uv.segment<2>(2).swap(uv.segment<2>(4));
      }
      tris.push_back(c);
      uvs.push_back(uv);
    }
    out.F.resize(tris.size(), 3);
    out.cornerUV.resize(tris.size(), 6);
    for (size_t i = 0; i < tris.size(); ++i) {
      out.F.row(i) = tris[i];
      out.cornerUV.row(i) = uvs[i];
    }
    if (out.F.rows() == 0) throw InvalidInput("the face tessellated to no triangles: it may be degenerate");
    out.surface = std::make_shared<OccSurface>(S, face, u0, u1, v0, v1);
    return out;
  } catch (const Standard_Failure& e) {
    throw InvalidInput(std::string("OpenCASCADE failed on this face: ") + e.GetMessageString());
  }
}

}  // namespace geopat
