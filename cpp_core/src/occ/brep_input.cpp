// Reading a BREP string and picking its faces; a face's surface continued past its border.
#include "occ_parts.h"

#include <Precision.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <GeomConvert.hxx>
#include <GeomLib.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"

namespace geopat::occ_parts {
TopoDS_Shape readBrep(const std::string& brep) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  std::istringstream in(brep);
  // OpenCASCADE's reader loops on "read a number until 0" without looking at the stream: on a
  // malformed string (a token that is no number) the failed stream leaves the number as it was and
  // the loop never ends (found by fuzz_brep). With exceptions on, the first failed read ends it.
  in.exceptions(std::ios::failbit | std::ios::badbit);
  checkBrepGeometry(brep);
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

}  // namespace geopat::occ_parts

namespace geopat {

using namespace occ_parts;

int countBrepFaces(const std::string& brep) { return countFaces(readBrep(brep)); }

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
