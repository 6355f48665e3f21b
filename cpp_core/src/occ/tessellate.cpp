// OpenCASCADE lives here only. This file includes neither OpenMesh nor pybind11 headers.
#include "geopat/occ/tessellate.h"
#include "geopat/core/plane.h"

#include <BRepBndLib.hxx>
#include <Precision.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <GeomConvert.hxx>
#include <GeomLib.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <memory>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Geom2dAPI_ProjectPointOnCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <new>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "geopat/mesh/edge_sizing.h"

namespace geopat {
namespace {

Eigen::Vector3d toEigen(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Eigen::Vector3d toEigen(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }
double principalCurvature(const Handle(Geom_Surface) & S, double u, double v) {
  if (!(std::isfinite(u) && std::isfinite(v))) return 0;
  GeomLProp_SLProps props(S, u, v, 2, 1e-9);
  if (!props.IsCurvatureDefined()) return 0;
  const double k = std::max(std::abs(props.MaxCurvature()), std::abs(props.MinCurvature()));
  return std::isfinite(k) ? k : 0;
}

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
TopoDS_Shape readBrep(const std::string& brep) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  std::istringstream in(brep);
  // OpenCASCADE's reader loops on "read a number until 0" without looking at the stream: on a
  // malformed string (a token that is no number) the failed stream leaves the number as it was and
  // the loop never ends (found by fuzz_brep). With exceptions on, the first failed read ends it.
  in.exceptions(std::ios::failbit | std::ios::badbit);
  try {
    BRepTools::Read(shape, in, builder);
  } catch (const Standard_Failure& e) {
    throw InvalidInput(std::string("cannot read the BREP string: ") + e.GetMessageString());
  } catch (const std::ios_base::failure&) {
    in.exceptions(std::ios::goodbit);
    in.clear();
    const std::streamoff at = in.tellg();
    std::ostringstream s;
    s << "cannot read the BREP string: it is malformed";
    if (at >= 0) {
      const size_t line = 1 + std::count(brep.begin(), brep.begin() + std::min<size_t>(at, brep.size()), '\n');
      s << " (near line " << line << ")";
    }
    s << "; pass the text of shape.exportBrepToString()";
    throw InvalidInput(s.str());
  }
  if (shape.IsNull()) throw InvalidInput("cannot read the BREP string: pass the text of shape.exportBrepToString()");
  return shape;
}
int countFaces(const TopoDS_Shape& shape) {
  int n = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) ++n;
  return n;
}
// `name`: the parameter that gave the index ("face_index", or "faces" for an entry of that list).
TopoDS_Face pickFace(const TopoDS_Shape& shape, int index, const char* name) {
  int i = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next(), ++i)
    if (i == index) return TopoDS::Face(ex.Current());
  std::ostringstream s;
  s << name << " " << (std::string(name) == "faces" ? "lists face " : "") << index
    << ", which is out of range: the shape has " << i << " face(s), numbered from 0";
  throw InvalidInput(s.str());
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

// What a vertex's weld tag says (FaceTessellation::weldable).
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

std::vector<BoundaryCurve> boundaryCurves(const TopoDS_Face& face) {
  std::vector<BoundaryCurve> out;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    BoundaryCurve b;
    b.edge = TopoDS::Edge(ex.Current());
    b.pcurve = BRep_Tool::CurveOnSurface(b.edge, face, b.first, b.last);
    if (b.pcurve.IsNull())
      throw InvalidInput("an edge of the face has no curve on its surface: repair the face (Part > Check geometry)");
    b.weldable = BRep_Tool::Degenerated(b.edge) || BRep_Tool::IsClosed(b.edge, face);
    out.push_back(b);
  }
  return out;
}

// What the face asks of the mesh: its size, how curved it is, and the local edge length.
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

Eigen::Vector3d surfacePoint(const Handle(Geom_Surface) & S, const Eigen::Vector2d& uv) {
  return toEigen(S->Value(uv[0], uv[1]));
}

// The samples of a boundary curve used to size and to split it: parameters, 3D points.
void sampleCurve(const Handle(Geom_Surface) & S, const BoundaryCurve& b, double t0, double t1, int n,
                 std::vector<double>& ts, std::vector<Eigen::Vector3d>& ps) {
  ts.resize(n + 1);
  ps.resize(n + 1);
  for (int i = 0; i <= n; ++i) {
    ts[i] = t0 + (t1 - t0) * i / n;
    const gp_Pnt2d q = b.pcurve->Value(ts[i]);
    ps[i] = toEigen(S->Value(q.X(), q.Y()));
  }
}

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

// Refuses a tessellation estimated past options.maxVertices, naming the setting that binds
// (deflection or max_edge_length), the estimate and a value that fits. `what`: "this face",
// "these faces".
void checkBudget(const FaceSizing& z, const TessellationOptions& opt, const std::string& what) {
  if (z.estimate <= opt.maxVertices) return;
  const EdgeSizing& e = z.sizing;
  const double scale = std::sqrt(z.estimate / opt.maxVertices) * 1.1;
  const double hLocal = e.at(z.kmax);
  std::ostringstream s;
  s << "meshing " << what << " would make about " << fmt(z.estimate)
    << " vertices, more than max_vertices = " << opt.maxVertices << ": ";
  if (opt.deflection > 0 && z.kmax > 0 && std::sqrt(8 * opt.deflection / z.kmax) <= hLocal * 1.0001)
    s << "deflection " << fmt(opt.deflection) << " on curvature radii down to " << fmt(1 / z.kmax)
      << " asks for edges of " << fmt(hLocal) << "; use deflection >= " << fmt(opt.deflection * scale * scale)
      << " (model units), or raise max_vertices";
  else if (hLocal >= e.maxLength * 0.9999 || opt.maxEdgeLength > 0)
    s << "max_edge_length " << fmt(e.maxLength) << " is too small for an area of " << fmt(z.area)
      << "; use max_edge_length >= " << fmt(e.maxLength * scale) << " (model units), or raise max_vertices";
  else
    s << "the surface curves down to a radius of " << fmt(1 / z.kmax) << ", which needs edges of " << fmt(hLocal)
      << " there to keep its area; raise max_vertices or mesh a smaller face";
  throw InvalidInput(s.str());
}

FaceSizing sizeFace(const TopoDS_Face& face, const Handle(Geom_Surface) & S, const std::vector<BoundaryCurve>& curves,
                    double u0, double u1, double v0, double v1, bool covers, const TessellationOptions& opt) {
  FaceSizing z;
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  z.area = std::abs(props.Mass());
  Bnd_Box box;
  BRepBndLib::Add(face, box, Standard_False);
  if (!box.IsVoid()) z.diagonal = std::sqrt(box.SquareExtent());
  if (!(z.area > 0) || !std::isfinite(z.area) || !(z.diagonal > 0) || !std::isfinite(z.diagonal))
    throw InvalidInput("the face has no area (OpenCASCADE measures " + fmt(z.area) +
                       "): it is degenerate; pick another face or repair it (Part > Check geometry)");
  EdgeSizing& e = z.sizing;
  e.maxLength = opt.maxEdgeLength > 0 ? opt.maxEdgeLength : std::min(z.diagonal / 50.0, std::sqrt(z.area / 200.0));
  e.maxTurningAngle = opt.maxTurningAngle;
  e.deflection = opt.deflection;
  e.minLength = e.maxLength / 64.0;
  // Vertices of an equilateral mesh of local edge L: dA / (sqrt(3)/4 L^2) triangles, half as
  // many vertices; 20 % for edges shorter than L; the boundary's own.
  const int np = 41;
  std::unique_ptr<BRepTopAdaptor_FClass2d> classifier;
  if (!covers) classifier = std::make_unique<BRepTopAdaptor_FClass2d>(face, 1e-9);
  double sampledArea = 0, sampledCount = 0;
  const double du = (u1 - u0) / (np - 1), dv = (v1 - v0) / (np - 1);
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) {
      const double u = u0 + du * i, v = v0 + dv * j;
      if (classifier && classifier->Perform(gp_Pnt2d(u, v)) == TopAbs_OUT) continue;
      gp_Pnt p;
      gp_Vec su, sv;
      S->D1(u, v, p, su, sv);
      const double w = (i == 0 || i == np - 1 ? 0.5 : 1.0) * (j == 0 || j == np - 1 ? 0.5 : 1.0);
      const double dA = w * su.Crossed(sv).Magnitude() * du * dv;
      const double k = principalCurvature(S, u, v);
      z.kmax = std::max(z.kmax, k);
      const double L = e.at(k);
      sampledArea += dA;
      sampledCount += 0.6 * dA / (0.4330127 * L * L);
    }
  z.estimate =
      sampledArea > 0 ? sampledCount * z.area / sampledArea : 0.6 * z.area / (0.4330127 * e.maxLength * e.maxLength);
  std::vector<double> ts;
  std::vector<Eigen::Vector3d> ps;
  for (const auto& b : curves) {
    sampleCurve(S, b, b.first, b.last, 64, ts, ps);
    for (int i = 1; i <= 64; ++i) {
      const double ds = (ps[i] - ps[i - 1]).norm();
      z.boundaryLength += ds;
      const gp_Pnt2d q = b.pcurve->Value(0.5 * (ts[i] + ts[i - 1]));
      const double k = principalCurvature(S, q.X(), q.Y());
      z.kmax = std::max(z.kmax, k);
      z.estimate += 2.0 * ds / e.at(k);
    }
  }
  // A face narrower than the tolerance of its edges has no shape to mesh: its pcurves and its
  // 3D edges disagree by more than it is wide.
  double tolerance = 0;
  for (const auto& b : curves) tolerance = std::max(tolerance, BRep_Tool::Tolerance(b.edge));
  const double meanWidth = z.boundaryLength > 0 ? 2.0 * z.area / z.boundaryLength : z.diagonal;
  // (not for slivers narrower than a quarter of the edge length: thousands of boundary points
  // along them cost minutes and change their area by less than 0.2 %)
  z.boundaryStep = meanWidth >= 0.25 * e.maxLength ? meanWidth : std::numeric_limits<double>::infinity();
  if (z.boundaryStep < e.maxLength) z.estimate += 2.0 * z.boundaryLength / z.boundaryStep;
  if (tolerance > 0.5 * meanWidth)
    throw InvalidInput("the face is about " + fmt(meanWidth) + " wide, less than twice the tolerance of its edges (" +
                       fmt(tolerance) +
                       "): its shape is not defined to that precision; repair or remove it "
                       "(Part > Check geometry, Part > Refine shape) or pick another face");
  checkBudget(z, opt, "this face");
  return z;
}

// Does the face cover its whole parameter rectangle? Then it has one wire and every boundary
// curve runs along the rectangle's border.
bool coversRectangle(const TopoDS_Face& face, const std::vector<BoundaryCurve>& curves, double u0, double u1, double v0,
                     double v1) {
  int wires = 0;
  for (TopExp_Explorer ex(face, TopAbs_WIRE); ex.More(); ex.Next()) ++wires;
  if (wires != 1) return false;
  const double eu = 1e-7 * (u1 - u0), ev = 1e-7 * (v1 - v0);
  for (const auto& b : curves)
    for (int i = 0; i <= 8; ++i) {
      const gp_Pnt2d q = b.pcurve->Value(b.first + (b.last - b.first) * i / 8.0);
      const bool onBorder = std::abs(q.X() - u0) <= eu || std::abs(q.X() - u1) <= eu || std::abs(q.Y() - v0) <= ev ||
                            std::abs(q.Y() - v1) <= ev;
      if (!onBorder) return false;
    }
  return true;
}

// An arc-length adapted parameter grid: the lines of each family are spaced so that no cell is
// longer, along that family, than the local edge length (from the normal curvature in that
// direction) on any row.
RawMesh gridMesh(const Handle(Geom_Surface) & S, double u0, double u1, double v0, double v1, const EdgeSizing& e,
                 const TessellationOptions& opt) {
  const int np = 97;
  std::vector<double> us(np), vs(np);
  for (int i = 0; i < np; ++i) {
    us[i] = u0 + (u1 - u0) * i / (np - 1);
    vs[i] = v0 + (v1 - v0) * i / (np - 1);
  }
  std::vector<Eigen::Vector3d> probe(np * np);
  std::vector<double> ku(np * np, 0.0), kv(np * np, 0.0);  // normal curvature along u and v
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) {
      gp_Pnt p;
      gp_Vec su, sv, suu, svv, suv;
      S->D2(us[i], vs[j], p, su, sv, suu, svv, suv);
      probe[j * np + i] = toEigen(p);
      const gp_Vec n = su.Crossed(sv);
      const double nn = n.Magnitude();
      if (nn > 0) {
        if (su.SquareMagnitude() > 0) ku[j * np + i] = std::abs(suu.Dot(n) / nn) / su.SquareMagnitude();
        if (sv.SquareMagnitude() > 0) kv[j * np + i] = std::abs(svv.Dot(n) / nn) / sv.SquareMagnitude();
      }
    }
  // cumulative number of cells needed along u (the worst row of each interval) and along v:
  // by the local edge length, and by the turning of the probe polyline (a feature sharper than
  // the probes, whose curvature the samples miss, still turns the chords around it)
  auto turning = [&](int a, int b, int c) {
    const Eigen::Vector3d d0 = probe[b] - probe[a], d1 = probe[c] - probe[b];
    return d0.norm() > 0 && d1.norm() > 0 ? std::atan2(d0.cross(d1).norm(), d0.dot(d1)) : 0.0;
  };
  const double theta = e.maxTurningAngle > 0 ? e.maxTurningAngle : 1.0;
  std::vector<double> cu(np, 0.0), cv(np, 0.0);
  for (int i = 1; i < np; ++i) {
    double need = 0;
    for (int j = 0; j < np; ++j) {
      const int r = j * np;
      const double ds = (probe[r + i] - probe[r + i - 1]).norm();
      const double k = std::max(ku[r + i], ku[r + i - 1]);
      const double turn = 0.5 * ((i >= 2 ? turning(r + i - 2, r + i - 1, r + i) : 0.0) +
                                 (i + 1 < np ? turning(r + i - 1, r + i, r + i + 1) : 0.0));
      need = std::max({need, ds / e.at(k), turn / theta});
    }
    cu[i] = cu[i - 1] + need;
  }
  for (int j = 1; j < np; ++j) {
    double need = 0;
    for (int i = 0; i < np; ++i) {
      const double ds = (probe[j * np + i] - probe[(j - 1) * np + i]).norm();
      const double k = std::max(kv[j * np + i], kv[(j - 1) * np + i]);
      const double turn = 0.5 * ((j >= 2 ? turning((j - 2) * np + i, (j - 1) * np + i, j * np + i) : 0.0) +
                                 (j + 1 < np ? turning((j - 1) * np + i, j * np + i, (j + 1) * np + i) : 0.0));
      need = std::max({need, ds / e.at(k), turn / theta});
    }
    cv[j] = cv[j - 1] + need;
  }
  const double nuD = std::max(2.0, std::ceil(cu.back() - 1e-9)), nvD = std::max(2.0, std::ceil(cv.back() - 1e-9));
  if (!((nuD + 1) * (nvD + 1) <= opt.maxVertices)) {
    std::ostringstream s;
    s << "meshing this face would make about " << fmt((nuD + 1) * (nvD + 1))
      << " vertices, more than max_vertices = " << opt.maxVertices << ": raise max_edge_length (now "
      << fmt(e.maxLength) << ") or deflection, or raise max_vertices";
    throw InvalidInput(s.str());
  }
  const int nu = static_cast<int>(nuD), nvv = static_cast<int>(nvD);
  const std::vector<double> ug = equalArcLength(us, cu, nu), vg = equalArcLength(vs, cv, nvv);
  RawMesh m;
  m.UV.reserve((nu + 1) * (nvv + 1));
  for (int j = 0; j <= nvv; ++j)
    for (int i = 0; i <= nu; ++i) {
      m.UV.emplace_back(ug[i], vg[j]);
      m.weldable.push_back(i == 0 || i == nu || j == 0 || j == nvv);
    }
  auto id = [&](int i, int j) { return j * (nu + 1) + i; };
  auto P = [&](int k) { return surfacePoint(S, m.UV[k]); };
  for (int j = 0; j < nvv; ++j) {
    checkCancelled();
    for (int i = 0; i < nu; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((P(a) - P(c)).squaredNorm() <= (P(b) - P(d)).squaredNorm()) {
        m.T.emplace_back(a, b, c);
        m.T.emplace_back(a, c, d);
      } else {
        m.T.emplace_back(a, b, d);
        m.T.emplace_back(b, c, d);
      }
    }
  }
  return m;
}

Eigen::Vector2d onCurve(const BoundaryCurve& b, double t) {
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
                                      std::vector<Eigen::Vector2d> inner, char tag) {
  int t = edges.find(a, c);
  const bool forward = t >= 0;
  if (!forward) t = edges.find(c, a);
  if (t < 0 || inner.empty()) return {};  // BRepMesh's polygon runs along no triangle here: keep its chord
  // the triangle as (x, y, z) with x -> y the segment
  Eigen::Vector3i tr = m.T[t];
  const int x = forward ? a : c;
  while (tr[0] != x) tr = Eigen::Vector3i(tr[1], tr[2], tr[0]);
  const int y = tr[1], zc = tr[2];
  if (!forward) std::reverse(inner.begin(), inner.end());
  std::vector<int> chain{x};
  const Eigen::Vector2d ux = m.UV[x], uy = m.UV[y];
  for (const Eigen::Vector2d& q : inner) {
    m.UV.push_back(q);
    m.weldable.push_back(tag);
    chain.push_back(static_cast<int>(m.UV.size()) - 1);
  }
  chain.push_back(y);
  // keep the fan unfolded: pull the new points towards the chord x-y where needed
  auto fanOk = [&]() {
    for (size_t j = 0; j + 1 < chain.size(); ++j)
      if (!(cross2(m.UV[chain[j + 1]] - m.UV[chain[j]], m.UV[zc] - m.UV[chain[j]]) > 0)) return false;
    return true;
  };
  if (!fanOk()) {
    double s = 1.0;
    for (int tries = 0; tries < 40 && !fanOk(); ++tries) {
      s *= 0.5;
      for (size_t j = 1; j + 1 < chain.size(); ++j) {
        const double w = double(j) / (chain.size() - 1);
        m.UV[chain[j]] = s * inner[j - 1] + (1 - s) * ((1 - w) * ux + w * uy);
      }
    }
    for (size_t j = 1; j + 1 < chain.size(); ++j)
      m.deviation = std::max(m.deviation, (surfacePoint(S, m.UV[chain[j]]) - surfacePoint(S, inner[j - 1])).norm());
  }
  m.T[t] = Eigen::Vector3i(chain[0], chain[1], zc);
  edges.index(m, t);
  for (size_t j = 1; j + 1 < chain.size(); ++j) {
    m.T.emplace_back(chain[j], chain[j + 1], zc);
    edges.index(m, static_cast<int>(m.T.size()) - 1);
  }
  std::vector<int> added(chain.begin() + 1, chain.end() - 1);
  if (!forward) std::reverse(added.begin(), added.end());
  return added;
}

// BRepMesh's triangulation of the trimmed face as a seed, then every boundary segment split on
// its trimming curve until no piece is longer than h or turns by more than the angle limit.
RawMesh brepMesh(const TopoDS_Face& face, const Handle(Geom_Surface) & S, const std::vector<BoundaryCurve>& curves,
                 const FaceSizing& z, const TessellationOptions& opt) {
  const double h = z.sizing.at(z.kmax);  // the finest edge the face asks for
  TopoDS_Face f = face;
  BRepTools::Clean(f);
  IMeshTools_Parameters p;
  // Boundary polygons close to their curves (so that refining them cannot fold a triangle);
  // a coarse interior, which the remesher refines. Both bounded by h, hence by the budget.
  p.Deflection = std::max(0.02 * h, 1e-9 * z.diagonal);
  p.Angle = 0.3;
  p.DeflectionInterior = std::max(0.25 * h, 1e-9 * z.diagonal);
  p.AngleInterior = 0.5;
  p.MinSize = std::max(0.01 * h, 1e-9 * z.diagonal);
  p.InParallel = Standard_False;
  BRepMesh_IncrementalMesh mesher(f, p);
  TopLoc_Location loc;
  Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(f, loc);
  if (tri.IsNull() || tri->NbTriangles() == 0 || !tri->HasUVNodes())
    throw InvalidInput("OpenCASCADE could not mesh this trimmed face: check that it is valid (Part > Check geometry)");
  RawMesh m;
  const int n0 = tri->NbNodes();
  for (int i = 1; i <= n0; ++i) {
    const gp_Pnt2d uv = tri->UVNode(i);
    m.UV.emplace_back(uv.X(), uv.Y());
  }
  m.weldable.assign(n0, 0);
  double signedArea = 0;
  for (int t = 1; t <= tri->NbTriangles(); ++t) {
    int a, b, c;
    tri->Triangle(t).Get(a, b, c);
    m.T.emplace_back(a - 1, b - 1, c - 1);
    signedArea += cross2(m.UV[b - 1] - m.UV[a - 1], m.UV[c - 1] - m.UV[a - 1]);
  }
  if (signedArea < 0)
    for (auto& t : m.T) std::swap(t[1], t[2]);
  DirectedEdges edges(m);
  // The splits of a segment depend on the edge and its two parameters only, so that the two
  // sides of a seam are split alike.
  std::map<std::tuple<const void*, double, double>, std::vector<double>> splitsOf;
  std::vector<double> ts;
  std::vector<Eigen::Vector3d> ps;
  for (const auto& b : curves) {
    Handle(Poly_PolygonOnTriangulation) poly = BRep_Tool::PolygonOnTriangulation(b.edge, tri, loc);
    if (!poly.IsNull() && BRep_Tool::IsClosed(b.edge, f) && !BRep_Tool::Degenerated(b.edge)) {
      // A seam has a polygon per side; which one OCC returns depends on orientations that the
      // face's own may flip. Take the one whose nodes lie on this side's curve.
      auto offCurve = [&](const Handle(Poly_PolygonOnTriangulation) & P) {
        if (P.IsNull() || !P->HasParameters()) return std::numeric_limits<double>::infinity();
        double worst = 0;
        for (int i = 1; i <= P->NbNodes(); ++i) {
          const int nd = P->Node(i);
          if (nd < 1 || nd > n0) return std::numeric_limits<double>::infinity();
          const gp_Pnt2d q = b.pcurve->Value(P->Parameter(i));
          worst = std::max(worst, (Eigen::Vector2d(q.X(), q.Y()) - m.UV[nd - 1]).norm());
        }
        return worst;
      };
      const Handle(Poly_PolygonOnTriangulation) other =
          BRep_Tool::PolygonOnTriangulation(TopoDS::Edge(b.edge.Reversed()), tri, loc);
      if (offCurve(other) < offCurve(poly)) poly = other;
    }
    if (poly.IsNull())
      throw InvalidInput(
          "OpenCASCADE meshed the face but not its boundary: check that it is valid (Part > Check geometry)");
    const int nn = poly->NbNodes();
    std::vector<int> nodes(nn);
    std::vector<double> params(nn);
    for (int i = 1; i <= nn; ++i) {
      nodes[i - 1] = poly->Node(i) - 1;
      if (nodes[i - 1] < 0 || nodes[i - 1] >= n0)
        throw InvalidInput("OpenCASCADE returned a broken boundary polygon for this face");
      if (poly->HasParameters()) {
        params[i - 1] = poly->Parameter(i);
      } else {
        Geom2dAPI_ProjectPointOnCurve proj(gp_Pnt2d(m.UV[nodes[i - 1]][0], m.UV[nodes[i - 1]][1]), b.pcurve, b.first,
                                           b.last);
        params[i - 1] = proj.NbPoints() > 0 ? proj.LowerDistanceParameter()
                                            : b.first + (b.last - b.first) * (i - 1) / std::max(1, nn - 1);
      }
      if (b.weldable) m.weldable[nodes[i - 1]] = kSeamVertex;
    }
    if (BRep_Tool::Degenerated(b.edge)) continue;  // a pole: no length to split
    for (int i = 0; i + 1 < nn; ++i) {
      const int a = nodes[i], c = nodes[i + 1];
      const double ta = params[i], tc = params[i + 1];
      const auto k =
          std::make_tuple(static_cast<const void*>(b.edge.TShape().get()), std::min(ta, tc), std::max(ta, tc));
      auto it = splitsOf.find(k);
      if (it == splitsOf.end()) {
        const int ns = 32;
        sampleCurve(S, b, std::get<1>(k), std::get<2>(k), ns, ts, ps);
        std::vector<double> cum(ns + 1, 0.0);  // in units of the local edge length
        double turn = 0;
        for (int j = 1; j <= ns; ++j) {
          const gp_Pnt2d q = b.pcurve->Value(0.5 * (ts[j] + ts[j - 1]));
          cum[j] = cum[j - 1] + (ps[j] - ps[j - 1]).norm() /
                                    std::min(z.boundaryStep, z.sizing.at(principalCurvature(S, q.X(), q.Y())));
          if (j >= 2) {
            const Eigen::Vector3d d0 = ps[j - 1] - ps[j - 2], d1 = ps[j] - ps[j - 1];
            if (d0.norm() > 0 && d1.norm() > 0) turn += std::atan2(d0.cross(d1).norm(), d0.dot(d1));
          }
        }
        const double len = cum[ns];
        int pieces = static_cast<int>(std::ceil(std::max(len, turn / opt.maxTurningAngle) - 1e-9));
        pieces = std::clamp(pieces, 1, 1 << 20);
        std::vector<double> inner;
        if (pieces > 1 && len > 0) {
          const std::vector<double> at = equalArcLength(ts, cum, pieces);
          inner.assign(at.begin() + 1, at.end() - 1);
        }
        it = splitsOf.emplace(k, std::move(inner)).first;
      }
      if (it->second.empty()) continue;
      std::vector<Eigen::Vector2d> inner;
      for (double t : it->second) inner.push_back(onCurve(b, t));
      if (ta > tc) std::reverse(inner.begin(), inner.end());
      splitBoundarySegment(m, edges, S, a, c, inner, b.weldable ? kSeamVertex : kInnerVertex);
    }
  }
  return m;
}

}  // namespace

int countBrepFaces(const std::string& brep) { return countFaces(readBrep(brep)); }

namespace {

void checkOptions(const TessellationOptions& opt) {
  if (!(opt.maxEdgeLength >= 0) || !std::isfinite(opt.maxEdgeLength))
    throw InvalidInput("max_edge_length must be >= 0 (got " + fmt(opt.maxEdgeLength) +
                       "; 0 chooses it from the face's size)");
  if (!(opt.deflection >= 0) || !std::isfinite(opt.deflection))
    throw InvalidInput("deflection must be >= 0 (got " + fmt(opt.deflection) + "; 0: no chord limit)");
  if (opt.maxVertices < 3)
    throw InvalidInput("max_vertices must be at least 3 (got " + std::to_string(opt.maxVertices) + ")");
  if (!(opt.maxTurningAngle > 0 && opt.maxTurningAngle <= 1.0))
    throw InvalidInput("the turning angle per edge must be in (0, 1] radians (got " + fmt(opt.maxTurningAngle) + ")");
}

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

FaceWork prepareFace(const TopoDS_Face& face, const TessellationOptions& opt) {
  FaceWork w;
  w.face = face;
  w.S = BRep_Tool::Surface(face);
  if (w.S.IsNull()) throw InvalidInput("the face has no surface");
  BRepTools::UVBounds(face, w.u0, w.u1, w.v0, w.v1);
  if (!(w.u1 > w.u0 && w.v1 > w.v0)) throw InvalidInput("the face has an empty parameter range");
  w.curves = boundaryCurves(face);
  w.covers = coversRectangle(face, w.curves, w.u0, w.u1, w.v0, w.v1);
  w.z = sizeFace(face, w.S, w.curves, w.u0, w.u1, w.v0, w.v1, w.covers, opt);
  return w;
}

// The boundary vertices of a raw mesh (ends of edges that only one triangle runs along).
std::vector<int> boundaryVertices(const RawMesh& m, const DirectedEdges& edges) {
  std::vector<char> on(m.UV.size(), 0);
  for (const auto& t : m.T)
    for (int k = 0; k < 3; ++k)
      if (edges.boundary(t[k], t[(k + 1) % 3])) on[t[k]] = on[t[(k + 1) % 3]] = 1;
  std::vector<int> out;
  for (size_t i = 0; i < on.size(); ++i)
    if (on[i]) out.push_back(static_cast<int>(i));
  return out;
}

// Makes the faces' meshes agree along the edges they share: each side gets a boundary vertex at
// every edge parameter where either side has one (two within a twentieth of the finest edge
// length become one), so that the sides weld vertex to vertex. Those vertices are tagged
// kSharedEdgeVertex. (Edge parameters are common to all the pcurves of an edge.)
void conformSharedEdges(std::vector<FaceWork>& works) {
  std::map<const void*, std::vector<int>> users;  // edge -> the faces bounded by it
  for (int i = 0; i < static_cast<int>(works.size()); ++i)
    for (const auto& b : works[i].curves) {
      if (BRep_Tool::Degenerated(b.edge)) continue;
      auto& u = users[b.edge.TShape().get()];
      if (std::find(u.begin(), u.end(), i) == u.end()) u.push_back(i);
    }
  double hFine = std::numeric_limits<double>::infinity();
  for (const auto& w : works) hFine = std::min(hFine, w.z.sizing.at(w.z.kmax));
  std::vector<DirectedEdges> edges;
  std::vector<std::vector<int>> onBoundary;
  for (auto& w : works) {
    edges.emplace_back(w.m);
    onBoundary.push_back(boundaryVertices(w.m, edges.back()));
  }
  for (const auto& [edgeKey, faces] : users) {
    if (faces.size() < 2) continue;
    struct Hit {
      int face, vertex;
      double t;
    };
    std::vector<Hit> hits;
    std::vector<const BoundaryCurve*> curveOf(works.size(), nullptr);
    for (int i : faces) {
      FaceWork& w = works[i];
      for (const auto& b : w.curves)
        if (b.edge.TShape().get() == edgeKey) {
          curveOf[i] = &b;
          break;
        }
      const BoundaryCurve& b = *curveOf[i];
      w.sharedTolerance = std::max(w.sharedTolerance, BRep_Tool::Tolerance(b.edge));
      const double tolOn = std::max(1e-7 * w.z.diagonal, 2 * w.m.deviation + 1e-3 * w.z.sizing.minLength);
      for (int v : onBoundary[i]) {
        const gp_Pnt2d q(w.m.UV[v][0], w.m.UV[v][1]);
        double bestT = b.first, bestD = q.SquareDistance(b.pcurve->Value(b.first));
        if (const double d = q.SquareDistance(b.pcurve->Value(b.last)); d < bestD) bestD = d, bestT = b.last;
        Geom2dAPI_ProjectPointOnCurve proj(q, b.pcurve, b.first, b.last);
        if (proj.NbPoints() > 0 && proj.LowerDistance() * proj.LowerDistance() < bestD)
          bestT = proj.LowerDistanceParameter();
        if ((surfacePoint(w.S, w.m.UV[v]) - surfacePoint(w.S, onCurve(b, bestT))).norm() <= tolOn)
          hits.push_back({i, v, bestT});
      }
    }
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
    // clusters of hits at (nearly) one point of the edge, each with one parameter
    const FaceWork& w0 = works[faces[0]];
    const BoundaryCurve& b0 = *curveOf[faces[0]];
    auto edgePoint = [&](double t) { return surfacePoint(w0.S, onCurve(b0, t)); };
    std::vector<std::vector<Hit>> clusters;
    for (const Hit& h : hits) {
      if (clusters.empty() || (edgePoint(h.t) - edgePoint(clusters.back().front().t)).norm() > 0.05 * hFine)
        clusters.emplace_back();
      clusters.back().push_back(h);
    }
    std::vector<double> at(clusters.size());
    for (size_t c = 0; c < clusters.size(); ++c) {
      at[c] = clusters[c].front().t;
      for (const Hit& h : clusters[c])  // the edge's ends stay where they are
        if (h.t == b0.first || h.t == b0.last) at[c] = h.t;
    }
    for (int i : faces) {
      FaceWork& w = works[i];
      const BoundaryCurve& b = *curveOf[i];
      // this face's vertices on the edge, moved to their cluster's parameter; the parameters
      // it lacks, by the segment of its own they fall in
      std::vector<std::pair<double, int>> own;  // (parameter, vertex)
      for (size_t c = 0; c < clusters.size(); ++c) {
        int mine = 0;
        for (const Hit& h : clusters[c])
          if (h.face == i) ++mine;
        for (const Hit& h : clusters[c]) {
          if (h.face != i) continue;
          if (mine == 1) w.m.UV[h.vertex] = onCurve(b, at[c]);
          w.m.weldable[h.vertex] = kSharedEdgeVertex;
          own.emplace_back(mine == 1 ? at[c] : h.t, h.vertex);
        }
      }
      std::sort(own.begin(), own.end());
      std::map<size_t, std::vector<double>> missing;  // segment (index into own) -> parameters
      for (size_t c = 0; c < clusters.size(); ++c) {
        bool has = false;
        for (const Hit& h : clusters[c]) has |= h.face == i;
        if (has) continue;
        const auto next = std::upper_bound(own.begin(), own.end(), std::make_pair(at[c], -1));
        if (next == own.begin() || next == own.end()) continue;  // beyond this side's ends
        missing[static_cast<size_t>(next - own.begin()) - 1].push_back(at[c]);
      }
      for (auto& [seg, params] : missing) {
        std::vector<Eigen::Vector2d> pts;
        for (double t : params) pts.push_back(onCurve(b, t));
        const int a = own[seg].second, c = own[seg + 1].second;
        if (!edges[i].boundary(a, c) && !edges[i].boundary(c, a)) continue;  // not one segment: left to the weld check
        splitBoundarySegment(w.m, edges[i], w.S, a, c, pts, kSharedEdgeVertex);
      }
    }
  }
}

FaceTessellation finishFace(const FaceWork& w) {
  const RawMesh& m = w.m;
  FaceTessellation out;
  out.method = w.covers ? "grid" : "brepmesh";
  const int nv = static_cast<int>(m.UV.size());
  out.V.resize(nv, 3);
  out.vertexUV.resize(nv, 2);
  out.weldable.resize(nv);
  for (int i = 0; i < nv; ++i) {
    checkCancelledAt(i);
    out.V.row(i) = surfacePoint(w.S, m.UV[i]).transpose();  // on the surface, whatever the edge tolerance
    out.vertexUV.row(i) = m.UV[i].transpose();
    out.weldable[i] = m.weldable[i];
  }
  out.F.resize(m.T.size(), 3);
  out.cornerUV.resize(m.T.size(), 6);
  for (size_t t = 0; t < m.T.size(); ++t) {
    out.F.row(t) = m.T[t].transpose();
    for (int k = 0; k < 3; ++k) out.cornerUV.block<1, 2>(t, 2 * k) = m.UV[m.T[t][k]].transpose();
  }
  if (out.F.rows() == 0) throw InvalidInput("the face tessellated to no triangles: it may be degenerate");
  double seamTolerance = w.sharedTolerance + m.deviation;
  for (const auto& b : w.curves)
    if (b.weldable) seamTolerance = std::max(seamTolerance, BRep_Tool::Tolerance(b.edge));
  out.weldTolerance = std::max(1e-9 * w.z.diagonal, std::min(2 * seamTolerance, 0.1 * w.z.sizing.minLength));
  out.reversed = w.face.Orientation() == TopAbs_REVERSED;
  // grids are well shaped unless a row collapses to a point (a pole): then remesh them too
  bool pole = false;
  for (const auto& b : w.curves) pole |= BRep_Tool::Degenerated(b.edge);
  out.remesh = !w.covers || pole;
  out.sizing = w.z.sizing;
  out.exactArea = w.z.area;
  out.boundaryDeviation = m.deviation;
  out.surface = std::make_shared<OccSurface>(w.S, w.face, w.u0, w.u1, w.v0, w.v1);
  return out;
}

// "Face3: " before a message about one face of several (FreeCAD's names count from 1).
std::string faceName(const std::vector<int>& indices, size_t k) {
  return indices.size() > 1 ? "Face" + std::to_string(indices[k] + 1) + ": " : "";
}

}  // namespace

std::vector<FaceTessellation> tessellateBrepFaces(const std::string& brep, std::vector<int> indices,
                                                  const TessellationOptions& opt, const char* name) {
  checkOptions(opt);
  const TopoDS_Shape shape = readBrep(brep);
  const int count = countFaces(shape);
  if (indices.empty())
    for (int i = 0; i < count; ++i) indices.push_back(i);
  std::vector<TopoDS_Face> faces;
  for (int i : indices) {
    faces.push_back(pickFace(shape, i, name));
    for (size_t k = 0; k + 1 < faces.size(); ++k)
      if (faces[k].IsSame(faces.back()))
        throw InvalidInput(std::string(name) + " lists face " + std::to_string(i) + " (Face" + std::to_string(i + 1) +
                           ") twice: list each face once");
  }
  try {
    TessellationOptions o = opt;
    if (faces.size() > 1 && o.maxEdgeLength == 0) {
      // one edge length for the whole selection, from its size (as a single face's is)
      double area = 0;
      Bnd_Box box;
      for (const auto& f : faces) {
        GProp_GProps props;
        BRepGProp::SurfaceProperties(f, props);
        area += std::abs(props.Mass());
        BRepBndLib::Add(f, box, Standard_False);
      }
      if (area > 0 && !box.IsVoid())
        o.maxEdgeLength = std::min(std::sqrt(box.SquareExtent()) / 50.0, std::sqrt(area / 200.0));
    }
    std::vector<FaceWork> works;
    FaceSizing total;  // the selection's size, for the budget
    for (size_t k = 0; k < faces.size(); ++k) {
      try {
        works.push_back(prepareFace(faces[k], o));
      } catch (const InvalidInput& e) {
        throw InvalidInput(faceName(indices, k) + e.what());
      }
      const FaceSizing& z = works.back().z;
      total.estimate += z.estimate;
      total.area += z.area;
      if (z.kmax >= total.kmax) total.kmax = z.kmax, total.sizing = z.sizing;
    }
    if (faces.size() > 1) checkBudget(total, o, "these faces");
    for (size_t k = 0; k < works.size(); ++k) {
      FaceWork& w = works[k];
      try {
        w.m = w.covers ? gridMesh(w.S, w.u0, w.u1, w.v0, w.v1, w.z.sizing, o) : brepMesh(w.face, w.S, w.curves, w.z, o);
      } catch (const InvalidInput& e) {
        throw InvalidInput(faceName(indices, k) + e.what());
      }
    }
    if (works.size() > 1) conformSharedEdges(works);
    std::vector<FaceTessellation> out;
    for (size_t k = 0; k < works.size(); ++k) {
      try {
        out.push_back(finishFace(works[k]));
      } catch (const InvalidInput& e) {
        throw InvalidInput(faceName(indices, k) + e.what());
      }
    }
    return out;
  } catch (const Standard_Failure& e) {
    throw InvalidInput(std::string("OpenCASCADE failed on this face: ") + e.GetMessageString());
  } catch (const std::bad_alloc&) {
    throw InvalidInput("meshing this face ran out of memory: raise max_edge_length or deflection");
  }
}

FaceTessellation tessellateBrepFace(const std::string& brep, const TessellationOptions& opt) {
  return std::move(tessellateBrepFaces(brep, {opt.faceIndex}, opt, "face_index").front());
}

std::string continuedFaceBrep(const std::string& brep, double margin, int continuity, int faceIndex) {
  if (!(margin > 0) || !std::isfinite(margin))
    throw InvalidInput("margin, how far to continue the face, must be positive and finite (got " + fmt(margin) + ")");
  requireCount(continuity, 0, 3, "continuity", " (0: C0, 1: along the tangents, 2: C2, 3: C3)");
  const TopoDS_Face face = pickFace(readBrep(brep), faceIndex, "face_index");
  try {
    Handle(Geom_Surface) s = BRep_Tool::Surface(face);
    while (auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(s)) s = t->BasisSurface();
    Handle(Geom_BSplineSurface) b;
    if (auto z = Handle(Geom_BezierSurface)::DownCast(s))
      b = GeomConvert::SurfaceToBSplineSurface(z);
    else if (auto y = Handle(Geom_BSplineSurface)::DownCast(s))
      b = Handle(Geom_BSplineSurface)::DownCast(y->Copy());
    if (b.IsNull()) return std::string();  // an analytic surface: its own parameters go on
    Handle(Geom_BoundedSurface) e = b;
    for (const bool inU : {true, false})
      if (!(inU ? b->IsUPeriodic() : b->IsVPeriodic()))
        for (const bool after : {true, false}) GeomLib::ExtendSurfByLength(e, margin, continuity, inU, after);
    double u0, u1, v0, v1;
    e->Bounds(u0, u1, v0, v1);
    BRepBuilderAPI_MakeFace make(e, u0, u1, v0, v1, Precision::Confusion());
    if (!make.IsDone()) throw InvalidInput("the face's surface could not be continued past its border");
    std::ostringstream out;
    BRepTools::Write(make.Face(), out);
    return out.str();
  } catch (const Standard_Failure& f) {
    throw InvalidInput(std::string("the face's surface could not be continued past its border: ") +
                       f.GetMessageString());
  }
}

}  // namespace geopat
