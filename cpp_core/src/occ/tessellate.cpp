// OpenCASCADE lives in src/occ/ only; these files include neither OpenMesh nor pybind11 headers.
// The tessellation of one face or several faces of a shape: its options checked, each face
// prepared and meshed (a grid or a BRepMesh seed), shared edges conformed, the result finished.
#include "occ_parts.h"

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"

namespace geopat::occ_parts {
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
  out.surface = occSurface(w.S, w.face, w.u0, w.u1, w.v0, w.v1);
  return out;
}

// "Face3: " before a message about one face of several (FreeCAD's names count from 1).
std::string faceName(const std::vector<int>& indices, size_t k) {
  return indices.size() > 1 ? "Face" + std::to_string(indices[k] + 1) + ": " : "";
}

}  // namespace


}  // namespace geopat::occ_parts

namespace geopat {

using namespace occ_parts;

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

}  // namespace geopat
