// The ExactSurface of an OpenCASCADE face (the one implementation of that interface).
#include "occ_parts.h"

#include <BRepTopAdaptor_FClass2d.hxx>
#include <memory>
#include <BRep_Tool.hxx>
#include <Geom2dAPI_ProjectPointOnCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"

namespace geopat::occ_parts {
namespace {

class OccSurface final : public ExactSurface {
 public:
  OccSurface(Handle(Geom_Surface) s, const TopoDS_Face& face, double u0, double u1, double v0, double v1)
      : s_(std::move(s)), bounds_(u0, u1, v0, v1), classifier_(face, 1e-9) {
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
  double maxCurvature(double u, double v) const override { return principalCurvature(s_, u, v); }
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
  bool contains(const Eigen::Vector2d& uv) const override {
    return classifier_.Perform(gp_Pnt2d(uv[0], uv[1])) != TopAbs_OUT;
  }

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
  BRepTopAdaptor_FClass2d classifier_;  // the face's own in/out test in its parameter plane
  double su0_, su1_, sv0_, sv1_;
  std::vector<Trim> boundary_;
};

}  // namespace

std::shared_ptr<ExactSurface> occSurface(Handle(Geom_Surface) s, const TopoDS_Face& face, double u0, double u1,
                                         double v0, double v1) {
  return std::make_shared<OccSurface>(std::move(s), face, u0, u1, v0, v1);
}

}  // namespace geopat::occ_parts
