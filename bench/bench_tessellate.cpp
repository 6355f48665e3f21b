// Benchmark of the tessellation of OpenCASCADE faces (no Python): the core's mesher against
// BRepMesh in the same run, on the example roof at four edge lengths (growth) and on real and
// bug-report faces at the default settings. Prints a table: time, size, triangle quality
// (the share of triangles whose every angle is at least 20 degrees) and area error against
// BRepGProp. OCC headers are used here only for the BRepMesh baseline.
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <GProp_GProps.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "geopat/occ/occ_mesh.h"

using namespace geopat;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Quality {
  int triangles = 0;
  double wellShaped = 0, area = 0;
};

Quality quality(const std::vector<Eigen::Vector3d>& P, const std::vector<Eigen::Vector3i>& T) {
  Quality q;
  int good = 0;
  for (const auto& t : T) {
    const Eigen::Vector3d a = P[t[0]], b = P[t[1]], c = P[t[2]];
    q.area += 0.5 * (b - a).cross(c - a).norm();
    double minAngle = M_PI;
    const Eigen::Vector3d x[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d u = x[(k + 1) % 3] - x[k], w = x[(k + 2) % 3] - x[k];
      minAngle = std::min(minAngle, std::atan2(u.cross(w).norm(), u.dot(w)));
    }
    good += minAngle >= 20.0 * M_PI / 180.0;
  }
  q.triangles = static_cast<int>(T.size());
  q.wellShaped = T.empty() ? 0 : double(good) / T.size();
  return q;
}

// One row: the first face of the BREP shape, or (shell) every face of it joined into one mesh.
void row(const char* name, const std::string& brep, double h, bool shell = false) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  std::istringstream in(brep);
  BRepTools::Read(shape, in, builder);
  const TopoDS_Shape face = shell ? shape : TopoDS_Shape(TopExp_Explorer(shape, TopAbs_FACE).Current());
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  const double exact = props.Mass();
  TessellationOptions opt;
  opt.maxEdgeLength = h;
  double best = 1e300;
  Quality ours;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    const SurfaceMesh m = shell ? meshFromBrepFaces(brep, {}, opt) : meshFromBrep(brep, opt);
    best = std::min(best, seconds(t0));
    std::vector<Eigen::Vector3d> P(m.numVertices());
    std::vector<Eigen::Vector3i> T(m.numFaces());
    for (int i = 0; i < m.numVertices(); ++i) P[i] = m.vertices().row(i);
    for (int i = 0; i < m.numFaces(); ++i) T[i] = m.faces().row(i);
    ours = quality(P, T);
  }
  // BRepMesh with OCC's usual relative settings (deflection 0.1 % of the size, angle 0.5)
  double bestB = 1e300;
  Quality theirs;
  for (int rep = 0; rep < 3; ++rep) {
    TopoDS_Shape f = face;
    BRepTools::Clean(f);
    const auto t0 = std::chrono::steady_clock::now();
    BRepMesh_IncrementalMesh mesher(f, 0.001, Standard_True, 0.5, Standard_False);
    bestB = std::min(bestB, seconds(t0));
    std::vector<Eigen::Vector3d> P;
    std::vector<Eigen::Vector3i> T;
    for (TopExp_Explorer ex(f, TopAbs_FACE); ex.More(); ex.Next()) {  // (faces' own nodes: area and shape only)
      TopLoc_Location loc;
      Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(TopoDS::Face(ex.Current()), loc);
      if (tri.IsNull()) continue;
      const int base = static_cast<int>(P.size());
      for (int i = 1; i <= tri->NbNodes(); ++i) {
        const gp_Pnt p = tri->Node(i).Transformed(loc.Transformation());
        P.emplace_back(p.X(), p.Y(), p.Z());
      }
      for (int i = 1; i <= tri->NbTriangles(); ++i) {
        int a, b, c;
        tri->Triangle(i).Get(a, b, c);
        T.emplace_back(base + a - 1, base + b - 1, base + c - 1);
      }
    }
    theirs = quality(P, T);
  }
  std::printf("%-30s %8.4g %9d %8.4f %6.1f %% %9.1e | %9d %8.4f %6.1f %% %9.1e | %6.2f\n", name, h, ours.triangles,
              best, 100 * ours.wellShaped, ours.area / exact - 1, theirs.triangles, bestB, 100 * theirs.wellShaped,
              theirs.area / exact - 1, best / bestB);
}

}  // namespace

int main() {
  std::printf("%-30s %8s %9s %8s %8s %9s | %9s %8s %8s %9s | %6s\n", "face", "h", "triangles", "seconds", ">=20deg",
              "area err", "BRepMesh", "seconds", ">=20deg", "area err", "ratio");
  const std::string roof = readFile(GEOPAT_ROOF_BREP);
  for (double h : {1000.0, 500.0, 250.0, 125.0}) row("example roof (grid)", roof, h);
  const std::string hole = readFile(std::string(GEOPAT_TEST_DATA) + "/roof_hole.brep");
  for (double h : {1000.0, 500.0, 250.0}) row("roof with a hole (trimmed)", hole, h);
  std::ostringstream sphere;
  BRepTools::Write(BRepPrimAPI_MakeSphere(5000).Shape(), sphere);
  row("sphere r 5 m (poles, seam)", sphere.str(), 0);
  for (const char* f : {"1.stp_face691.brep", "OCC26629-face.brep", "bug23709_surfcone.brep", "bug24496_face2.brep",
                        "bug28385_circ_face_hole.brep", "pro5557_bsurf.brep"})
    row(f, readFile(std::string(GEOPAT_TEST_DATA) + "/faces/" + f), 0);
  // a shell: a box with every edge filleted (6 planes, 12 cylinders, 8 spheres, all trimmed)
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1000, 600, 400).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) fillet.Add(40, TopoDS::Edge(ex.Current()));
  std::ostringstream filleted;
  BRepTools::Write(fillet.Shape(), filleted);
  for (double h : {100.0, 50.0, 25.0}) row("filleted box, 26 faces (shell)", filleted.str(), h, true);
  std::printf("h 0: the default (diagonal / 50, shorter where the face curves). ratio: our time / BRepMesh's.\n");
  return 0;
}
