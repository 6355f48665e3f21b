// Tessellation of OCC faces and back-projection to the exact surface. OCC headers are used
// here only to build analytic faces; no OpenMesh header is included.
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepTools.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "geopat/core/error.h"
#include "geopat/geodesic/trace.h"
#include "helpers.h"
#include "helpers_occ.h"
#include "geopat/occ/occ_mesh.h"

using namespace geopat;
using geopat::test::readFile;
using geopat::test::toBrep;

namespace {
std::string roofBrep() { return readFile(std::string(GEOPAT_RESOURCES) + "/examples/roof.brep"); }
// Fraction of triangles whose three angles are all at least `deg` degrees.
double fractionWellShaped(const SurfaceMesh& m, double deg) {
  int good = 0;
  for (int f = 0; f < m.numFaces(); ++f) good += m.cornerAngles().row(f).minCoeff() >= deg * M_PI / 180;
  return double(good) / m.numFaces();
}
}  // namespace

TEST(Tessellation, RoofIsWellShapedWithParameters) {
  TessellationOptions opt;
  opt.maxEdgeLength = 500;
  const FaceTessellation t = tessellateBrepFace(roofBrep(), opt);
  EXPECT_EQ(t.method, "grid");
  SurfaceMesh m(t.V, t.F);
  m.setParameters(t.cornerUV, t.surface);
  EXPECT_GE(fractionWellShaped(m, 20), 0.99);
  EXPECT_EQ(m.numComponents(), 1);
  EXPECT_EQ(m.boundaryLoops().size(), 1u);
  // edge lengths close to the request
  EXPECT_LE(m.meanEdgeLength(), 500 * 1.2);
  EXPECT_GE(m.meanEdgeLength(), 500 * 0.6);
  // Surface points map back to the exact surface: the exact point is near the mesh point, the
  // mesh vertices are on the surface, and the projection is the closest point (orthogonal).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  const double h = opt.maxEdgeLength;
  for (int i = 0; i < 200; ++i) {
    SurfacePoint p;
    p.face = int(U(rng) * m.numFaces());
    double a = U(rng), b = U(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    p.bary = Eigen::Vector3d(1 - a - b, a, b);
    const Eigen::Vector3d x = m.position(p), y = m.exactPosition(p);
    EXPECT_LT((x - y).norm(), 0.05 * h);
    const Eigen::Vector2d uv = m.parameters(p);
    const Eigen::Matrix3d D = m.exactSurface()->firstDerivatives(uv[0], uv[1]);
    EXPECT_LT(std::abs((y - x).dot(D.col(1).normalized())), 1e-6 * h);
    EXPECT_LT(std::abs((y - x).dot(D.col(2).normalized())), 1e-6 * h);
  }
  // The inverse map: the surface point whose exact position is a given surface point.
  for (double u : {0.13, 0.5, 0.91})
    for (double v : {0.07, 0.42, 0.8}) {
      const Eigen::Vector3d x = t.surface->point(u, v);
      const SurfacePoint p = m.pointWithExactPosition(x);
      EXPECT_LT((m.exactPosition(p) - x).norm(), 1e-9 * h);
      const Eigen::Vector2d uv = m.parameters(p);
      EXPECT_NEAR(uv[0], u, 1e-9);
      EXPECT_NEAR(uv[1], v, 1e-9);
    }
  for (int f = 0; f < m.numFaces(); f += 37)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d P = m.vertices().row(m.faces()(f, k));
      const Eigen::Vector3d Q = t.surface->point(t.cornerUV(f, 2 * k), t.cornerUV(f, 2 * k + 1));
      EXPECT_LT((P - Q).norm(), 1e-9 * h);
    }
}

TEST(Tessellation, DeflectionRefinesCurvedRegions) {
  TessellationOptions coarse;
  coarse.maxEdgeLength = 2000;
  TessellationOptions fine = coarse;
  fine.deflection = 5;
  const SurfaceMesh a = meshFromBrep(roofBrep(), coarse), b = meshFromBrep(roofBrep(), fine);
  EXPECT_GT(b.numFaces(), a.numFaces());
  EXPECT_GE(fractionWellShaped(b, 20), 0.99);
}

TEST(Tessellation, SphereFaceWeldsSeamAndPoles) {
  const double R = 10;
  const std::string brep = toBrep(BRepPrimAPI_MakeSphere(R).Shape());
  EXPECT_EQ(countBrepFaces(brep), 1);
  TessellationOptions opt;
  opt.maxEdgeLength = 0.5;
  SurfaceMesh m = meshFromBrep(brep, opt);
  EXPECT_EQ(m.boundaryLoops().size(), 0u);  // closed: seam and poles welded
  EXPECT_EQ(m.numVertices() - m.numEdges() + m.numFaces(), 2);
  EXPECT_NEAR(m.totalArea(), 4 * M_PI * R * R, 0.005 * 4 * M_PI * R * R);
  // remeshed in the domain cut open along the seam: no needles at the poles
  EXPECT_GE(fractionWellShaped(m, 20), 0.98);
  for (int f = 0; f < m.numFaces(); f += 11) {
    const Eigen::Vector3d c =
        m.vertices().row(m.faces()(f, 0)) + m.vertices().row(m.faces()(f, 1)) + m.vertices().row(m.faces()(f, 2));
    EXPECT_GT(m.faceNormals().row(f).dot(c), 0);  // oriented outward, like the face
    const Eigen::Vector3d y = m.exactPosition(SurfacePoint{f, Eigen::Vector3d(0.2, 0.3, 0.5)});
    EXPECT_NEAR(y.norm(), R, 1e-9 * R);
  }
}

TEST(Tessellation, CylinderLateralFace) {
  const std::string brep = toBrep(BRepPrimAPI_MakeCylinder(2.0, 5.0).Shape());
  EXPECT_EQ(countBrepFaces(brep), 3);
  TessellationOptions opt;
  opt.maxEdgeLength = 0.2;
  opt.faceIndex = 0;  // the lateral face
  SurfaceMesh m = meshFromBrep(brep, opt);
  EXPECT_EQ(m.boundaryLoops().size(), 2u);  // seam welded, two rims
  EXPECT_GE(fractionWellShaped(m, 20), 0.99);
}

TEST(Tessellation, PlanarDiskIsTrimmedAndUsesBRepMesh) {
  const std::string brep = toBrep(BRepPrimAPI_MakeCylinder(2.0, 5.0).Shape());
  TessellationOptions opt;
  opt.maxEdgeLength = 0.2;
  opt.faceIndex = 1;  // a cap: a plane trimmed by a circle
  const FaceTessellation t = tessellateBrepFace(brep, opt);
  EXPECT_EQ(t.method, "brepmesh");
  SurfaceMesh m(t.V, t.F);
  EXPECT_NEAR(m.totalArea(), M_PI * 4, 0.01 * M_PI * 4);
}

TEST(Tessellation, TrimmedFacesAreRemeshedIsotropically) {
  // BRepMesh alone: about a third to a half of its triangles have an angle below 20°, and its
  // edges ignore the requested length. After remeshing on the exact surface:
  for (const char* file : {"roof_round.brep", "roof_hole.brep"}) {
    const std::string brep = readFile(std::string(GEOPAT_TEST_DATA) + "/" + file);
    TessellationOptions opt;
    opt.maxEdgeLength = 400;
    const FaceTessellation raw = tessellateBrepFace(brep, opt);
    ASSERT_EQ(raw.method, "brepmesh") << file;
    SurfaceMesh before(raw.V, raw.F);
    const SurfaceMesh m = meshFromBrep(brep, opt);
    std::printf(
        "%s at 400 mm: BRepMesh %.1f %% of triangles with all angles >= 20 deg (mean edge %.0f), "
        "remeshed %.1f %% (mean edge %.0f), area change %.1e\n",
        file, 100 * fractionWellShaped(before, 20), before.meanEdgeLength(), 100 * fractionWellShaped(m, 20),
        m.meanEdgeLength(), m.totalArea() / before.totalArea() - 1);
    EXPECT_LT(fractionWellShaped(before, 20), 0.7) << file;
    EXPECT_GE(fractionWellShaped(m, 20), 0.99) << file;
    EXPECT_NEAR(m.meanEdgeLength(), 400, 0.1 * 400) << file;
    EXPECT_EQ(m.boundaryLoops().size(), before.boundaryLoops().size()) << file;
    EXPECT_NEAR(m.totalArea(), raw.exactArea, 2e-3 * raw.exactArea) << file;  // BRepGProp's area
    // every vertex on the exact surface at its parameters, boundary vertices on the trimming curves
    const Eigen::MatrixX2d UV = m.vertexParameters();
    for (int v = 0; v < m.numVertices(); v += 7) {
      const Eigen::Vector3d x = m.exactSurface()->point(UV(v, 0), UV(v, 1));
      EXPECT_LT((x - m.vertices().row(v).transpose()).norm(), 1e-5) << file;  // OCC edge tolerance
      if (m.isBoundaryVertex(v)) {
        const Eigen::Vector2d b = m.exactSurface()->projectToBoundary(UV.row(v).transpose());
        EXPECT_LT((b - UV.row(v).transpose()).norm(), 1e-9) << file;
      }
    }
    // oriented like the face: the example roof's normals point up
    for (int f = 0; f < m.numFaces(); f += 13) EXPECT_GT(m.faceNormals()(f, 2), 0) << file;
  }
}

TEST(Tessellation, BadInput) {
  EXPECT_THROW(countBrepFaces("not a brep"), InvalidInput);
  TessellationOptions opt;
  opt.faceIndex = 5;
  try {
    tessellateBrepFace(roofBrep(), opt);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("the shape has 1 face"), std::string::npos);
  }
  opt.faceIndex = 0;
  opt.maxEdgeLength = 1e-3;
  EXPECT_THROW(tessellateBrepFace(roofBrep(), opt), InvalidInput);  // too many vertices
  opt.maxEdgeLength = -1;
  EXPECT_THROW(tessellateBrepFace(roofBrep(), opt), InvalidInput);
}

TEST(Tessellation, SizeIsRefusedBeforeAnyWork) {
  const std::string brep = readFile(std::string(GEOPAT_TEST_DATA) + "/roof_hole.brep");
  TessellationOptions opt;
  opt.maxEdgeLength = 5e-5;  // would be some 1e17 vertices
  try {
    tessellateBrepFace(brep, opt);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("use max_edge_length >= "), std::string::npos) << e.what();
  }
  opt.maxEdgeLength = 0;
  opt.deflection = 1e-6;
  try {
    tessellateBrepFace(brep, opt);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("use deflection >= "), std::string::npos) << e.what();
  }
}

TEST(Tessellation, CylinderFaceOfABugReportIsWeldedAlongItsSeam) {
  // OCCT bug 22968: a whole cylinder face (its seam an edge that occurs twice)
  const std::string brep = readFile(std::string(GEOPAT_TEST_DATA) + "/faces/OCC22968-cylface.brep");
  const FaceTessellation raw = tessellateBrepFace(brep);
  const SurfaceMesh m = meshFromBrep(brep);
  EXPECT_EQ(m.boundaryLoops().size(), 2u);  // the seam closed, two rims
  EXPECT_NEAR(m.totalArea(), raw.exactArea, 5e-3 * raw.exactArea);
  EXPECT_GE(fractionWellShaped(m, 20), 0.95);
}

namespace {
double shapeArea(const TopoDS_Shape& s) {
  GProp_GProps props;
  BRepGProp::SurfaceProperties(s, props);
  return props.Mass();
}
// Largest distance of a vertex from its chart's exact surface at its (u, v) in that chart.
double offChart(const SurfaceMesh& m) {
  double worst = 0;
  for (int f = 0; f < m.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d uv(m.cornerParameters()(f, 2 * k), m.cornerParameters()(f, 2 * k + 1));
      worst = std::max(worst,
                       (m.exactSurface(f)->point(uv[0], uv[1]) - m.vertices().row(m.faces()(f, k)).transpose()).norm());
    }
  return worst;
}
}  // namespace

TEST(Shell, BoxFacesBecomeOneClosedMeshWithAChartPerFace) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(100, 60, 40).Shape();
  TessellationOptions opt;
  opt.maxEdgeLength = 7;
  const SurfaceMesh m = meshFromBrepFaces(toBrep(box), {}, opt);
  EXPECT_EQ(m.numCharts(), 6);
  EXPECT_EQ(m.numComponents(), 1);
  EXPECT_TRUE(m.boundaryLoops().empty());
  EXPECT_EQ(m.numVertices() - m.numEdges() + m.numFaces(), 2);  // a sphere's Euler characteristic
  EXPECT_NEAR(m.totalArea(), shapeArea(box), 1e-9 * shapeArea(box));
  EXPECT_LE(offChart(m), 1e-9);
  // A geodesic from the middle of the top across the edge x = 100 and down the side: straight
  // in the development, so it reaches the bottom edge at y = 30 + 0.3 * 90 after 90 sqrt(1.09).
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0.3, 0).normalized();
  TraceOptions to;
  to.length = 90 * std::sqrt(1.09);
  const TraceResult r = traceGeodesic(m, m.pointWithExactPosition(Eigen::Vector3d(50, 30, 40)), d, to);
  EXPECT_NEAR(r.length, to.length, 1e-9);
  EXPECT_LE((m.exactPosition(r.finalPoint) - Eigen::Vector3d(100, 57, 0)).norm(), 1e-9);
  // its points carry the (u, v) of the face they lie on
  for (const auto& p : r.surfacePoints) {
    const Eigen::Vector2d uv = m.parameters(p);
    EXPECT_LE((m.exactSurface(p.face)->point(uv[0], uv[1]) - m.position(p)).norm(), 1e-9);
  }
}

TEST(Shell, FilletedBoxOfTrimmedAndCurvedFacesKeepsItsArea) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(100, 60, 40).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) fillet.Add(8, TopoDS::Edge(ex.Current()));
  const TopoDS_Shape shape = fillet.Shape();
  const SurfaceMesh m = meshFromBrepFaces(toBrep(shape), {});
  EXPECT_EQ(m.numCharts(), 26);  // 6 planes, 12 cylinders, 8 spheres
  EXPECT_TRUE(m.boundaryLoops().empty());
  EXPECT_EQ(m.numComponents(), 1);
  EXPECT_NEAR(m.totalArea(), shapeArea(shape), 5e-3 * shapeArea(shape));
  EXPECT_LE(offChart(m), 1e-7);
  EXPECT_GE(fractionWellShaped(m, 20), 0.9);
}

TEST(Shell, FacesThatShareNoEdgeOrRepeatAreRefused) {
  const std::string box = toBrep(BRepPrimAPI_MakeBox(100, 60, 40).Shape());
  try {
    meshFromBrepFaces(box, {0, 1});  // two opposite sides
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("share no edge"), std::string::npos) << e.what();
  }
  try {
    meshFromBrepFaces(box, {2, 2});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("lists face 2 (Face3) twice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(meshFromBrepFaces(box, {0, 9}), InvalidInput);
}
