// What a face asks of its mesh: its boundary curves, size, curvature, the local edge length, and the budget of vertices it may take.
#include "occ_parts.h"

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <memory>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"

namespace geopat::occ_parts {
double principalCurvature(const Handle(Geom_Surface) & S, double u, double v) {
  if (!(std::isfinite(u) && std::isfinite(v))) return 0;
  GeomLProp_SLProps props(S, u, v, 2, 1e-9);
  if (!props.IsCurvatureDefined()) return 0;
  const double k = std::max(std::abs(props.MaxCurvature()), std::abs(props.MinCurvature()));
  return std::isfinite(k) ? k : 0;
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

}  // namespace geopat::occ_parts
