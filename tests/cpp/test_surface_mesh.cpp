#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "geopat/core/error.h"
#include "geopat/core/progress.h"
#include "geopat/core/threads.h"
#include "geopat/geodesic/heat_distance.h"
#include "geopat/mesh/curvature.h"
#include "geopat/mesh/decimate.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"
#include "geopat/mesh/surface_mesh.h"

using namespace geopat;

namespace {
Eigen::MatrixX3d quadV() {
  Eigen::MatrixX3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  return V;
}
std::string errorOf(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  try {
    SurfaceMesh m(V, F);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Validation, EmptyInput) {
  EXPECT_NE(errorOf(Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3)).find("no vertices"), std::string::npos);
  EXPECT_NE(errorOf(quadV(), Eigen::MatrixX3i(0, 3)).find("no triangles"), std::string::npos);
}

TEST(Validation, NonFinite) {
  Eigen::MatrixX3d V = quadV();
  V(2, 1) = NAN;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  EXPECT_NE(errorOf(V, F).find("vertex 2 has a non-finite"), std::string::npos);
  V(2, 1) = INFINITY;
  EXPECT_NE(errorOf(V, F).find("vertex 2"), std::string::npos);
}

TEST(Validation, IndexOutOfRange) {
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 7;
  EXPECT_NE(errorOf(quadV(), F).find("face 1 (0, 2, 7) refers to vertex 7"), std::string::npos);
  F << 0, 1, 2, -1, 2, 3;
  EXPECT_NE(errorOf(quadV(), F).find("face 1"), std::string::npos);
}

TEST(Validation, RepeatedIndex) {
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 3, 3;
  EXPECT_NE(errorOf(quadV(), F).find("face 1 (0, 3, 3) repeats a vertex"), std::string::npos);
}

TEST(Validation, ZeroArea) {
  Eigen::MatrixX3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 3, 0, 1, 2;
  EXPECT_NE(errorOf(V, F).find("face 1 (0, 1, 2) has zero area"), std::string::npos);
}

TEST(Validation, NonManifoldEdge) {
  Eigen::MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  Eigen::MatrixX3i F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_NE(errorOf(V, F).find("edge (0, 1) is shared by more than two faces"), std::string::npos);
}

TEST(Validation, NonManifoldVertex) {
  // Two triangles touching at vertex 0 only (a bow tie).
  Eigen::MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 3, 4;
  EXPECT_NE(errorOf(V, F).find("vertex 0 is non-manifold"), std::string::npos);
}

TEST(Validation, InconsistentOrientation) {
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 3, 2;
  EXPECT_NE(errorOf(quadV(), F).find("orientation is inconsistent"), std::string::npos);
}

TEST(SurfaceMesh, SeveralComponentsAndUnreferencedVertices) {
  Eigen::MatrixX3d V(7, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0, 9, 9, 9;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  SurfaceMesh m(V, F);
  EXPECT_EQ(m.numComponents(), 2);
  EXPECT_EQ(m.boundaryLoops().size(), 2u);
  EXPECT_EQ(m.numEdges(), 6);
}

TEST(SurfaceMesh, GridTopologyAndAreas) {
  SurfaceMesh m = makeGrid(4, 3, 2.0, 1.5);
  EXPECT_EQ(m.numVertices(), 20);
  EXPECT_EQ(m.numFaces(), 24);
  EXPECT_EQ(m.numEdges(), 20 + 24 - 1);  // Euler: V - E + F = 1 for a disk
  auto loops = m.boundaryLoops();
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 14u);
  EXPECT_NEAR(m.totalArea(), 3.0, 1e-12);
  EXPECT_NEAR(m.vertexAreas().sum(), 3.0, 1e-12);
  for (int v = 0; v < m.numVertices(); ++v)
    if (!m.isBoundaryVertex(v)) {
      EXPECT_NEAR(m.angleSums()[v], 2 * M_PI, 1e-12);
    }
  // the loop runs with the surface on its left: counter-clockwise seen from +z
  double signedArea = 0;
  const auto& V = m.vertices();
  for (size_t i = 0; i < loops[0].size(); ++i) {
    const int a = loops[0][i], b = loops[0][(i + 1) % loops[0].size()];
    signedArea += 0.5 * (V(a, 0) * V(b, 1) - V(b, 0) * V(a, 1));
  }
  EXPECT_NEAR(signedArea, 3.0, 1e-12);
}

TEST(Curvature, SphereGaussBonnetAndEstimators) {
  const double R = 2.0;
  SurfaceMesh m = makeIcosphere(R, 4);
  double defect = 0;
  for (int v = 0; v < m.numVertices(); ++v) defect += 2 * M_PI - m.angleSums()[v];
  EXPECT_NEAR(defect, 4 * M_PI, 1e-9);
  const CurvatureResult c = computeCurvature(m);
  const Eigen::MatrixX3d N = m.vertexNormals();
  for (int v = 0; v < m.numVertices(); ++v) {
    EXPECT_NEAR(c.gaussian[v], 1 / (R * R), 0.05 / (R * R));
    EXPECT_NEAR(c.mean[v], 1 / R, 0.02 / R);
    EXPECT_NEAR(c.k1[v], 1 / R, 0.05 / R);
    EXPECT_NEAR(c.k2[v], 1 / R, 0.05 / R);
    EXPECT_GT(N.row(v).dot(m.vertices().row(v)), 0.99 * R);  // outward
  }
}

TEST(Curvature, CylinderPrincipalDirections) {
  const double r = 1.5;
  SurfaceMesh m = makeCylinder(r, 4.0, 96, 40);
  const CurvatureResult c = computeCurvature(m);
  for (int v = 0; v < m.numVertices(); ++v) {
    if (m.isBoundaryVertex(v)) continue;
    EXPECT_NEAR(c.k1[v], 1 / r, 0.01 / r);
    EXPECT_NEAR(c.k2[v], 0.0, 0.01 / r);
    EXPECT_NEAR(c.gaussian[v], 0.0, 1e-9);
    EXPECT_NEAR(std::abs(c.d2(v, 2)), 1.0, 1e-3);  // minimal curvature along the axis
    EXPECT_NEAR(c.d1(v, 2), 0.0, 1e-3);
  }
}

TEST(SurfaceMesh, ClosestPoint) {
  SurfaceMesh m = makeIcosphere(1.0, 3);
  const Eigen::Vector3d q(0.3, -2.0, 0.5);
  const SurfacePoint p = m.closestPoint(q);
  const Eigen::Vector3d x = m.position(p);
  EXPECT_NEAR(x.norm(), 1.0, 0.01);
  EXPECT_GT(x.normalized().dot(q.normalized()), 0.999);
  EXPECT_THROW(m.checkSurfacePoint(SurfacePoint{m.numFaces(), {1, 0, 0}}, "x"), InvalidInput);
  EXPECT_THROW(m.checkSurfacePoint(SurfacePoint{0, {0.5, 0.6, 0}}, "x"), InvalidInput);
}

TEST(MeshIO, CuttyLoadsAsOneDisk) {
  SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/cutty.off");
  EXPECT_EQ(m.numVertices(), 1272);
  EXPECT_EQ(m.numComponents(), 1);
  EXPECT_EQ(m.boundaryLoops().size(), 1u);
  EXPECT_EQ(m.numVertices() - m.numEdges() + m.numFaces(), 1);
}

TEST(MeshIO, RoundTripAndErrors) {
  SurfaceMesh m = makeTorus(3, 1, 12, 8);
  for (const char* ext : {"obj", "off", "stl"}) {
    const std::string path = testing::TempDir() + "/torus." + ext;
    writeMesh(m, path);
    SurfaceMesh r = readMesh(path);
    EXPECT_EQ(r.numFaces(), m.numFaces()) << ext;
    EXPECT_EQ(r.numVertices(), m.numVertices()) << ext;  // STL's loose triangles are welded
    EXPECT_EQ(r.boundaryLoops().size(), 0u) << ext;
    EXPECT_NEAR(r.totalArea(), m.totalArea(), 1e-4 * m.totalArea()) << ext;
  }
  EXPECT_THROW(readMesh("/nonexistent/file.off"), InvalidInput);
  const std::string bad = testing::TempDir() + "/bad.off";
  {
    std::ofstream out(bad);
    out << "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 3 2\n";
  }
  try {
    readMesh(bad);
    FAIL() << "a flipped face must be refused";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("bad.off"), std::string::npos);
  }
}

// Work that reports no fraction (a mesh's construction, a tessellation) asks the thread's
// CancelScope whether to go on, and stops with Cancelled when it says no.
TEST(CancelScope, StopsAMeshsConstructionAndNestsAndIsQuietWithoutAScope) {
  const SurfaceMesh grid = makeGrid(300, 300, 1.0, 1.0);  // 180,000 triangles
  const Eigen::MatrixX3d V = grid.vertices();
  const Eigen::MatrixX3i F = grid.faces();
  int asked = 0;
  double told = 0;
  {
    CancelScope goOn([&](double f) { return ++asked, told = f, true; }, "building", std::chrono::milliseconds(0));
    EXPECT_EQ(SurfaceMesh(V, F).numFaces(), F.rows());
  }
  std::printf("building a mesh of %d triangles asked %d times\n", static_cast<int>(F.rows()), asked);
  EXPECT_GE(asked, 5);  // between its steps at least
  EXPECT_EQ(told, -1.0);
  int stopAsked = 0;
  CancelScope stop([&](double) { return ++stopAsked, false; }, "building the mesh", std::chrono::milliseconds(0));
  try {
    SurfaceMesh m(V, F);
    FAIL() << "not cancelled";
  } catch (const Cancelled& c) {
    EXPECT_NE(std::string(c.what()).find("building the mesh cancelled"), std::string::npos) << c.what();
  }
  EXPECT_EQ(stopAsked, 1);
  {  // an inner scope that never cancels hides the outer one while it lives
    CancelScope quiet({}, "inner");
    EXPECT_NO_THROW(SurfaceMesh(V, F));
  }
  EXPECT_THROW(checkCancelled(), Cancelled);  // the outer scope again
}

TEST(CancelScope, AThreadWithoutAScopeIsNeverAsked) {
  CancelScope stop([](double) { return false; }, "here", std::chrono::milliseconds(0));
  bool threw = true;
  std::thread other([&] {
    try {
      checkCancelled();
      threw = false;
    } catch (const Cancelled&) {
    }
  });
  other.join();
  EXPECT_FALSE(threw);
}

// The sparse factorisations run CHOLMOD's OpenMP teams on one thread (SerialOpenMP): on the
// guard's thread while it is alive, nested, and the thread's setting from before comes back;
// another thread keeps its own.
TEST(SerialOpenMP, OneThreadOnTheGuardsThreadWhileItIsAliveThenTheSettingFromBefore) {
  const int before = openMPActiveLevels();
  ASSERT_GT(before, 0) << "Debian's CHOLMOD loads libgomp: its max-active-levels should be found";
  {
    const SerialOpenMP a;
    EXPECT_EQ(openMPActiveLevels(), 0);
    {
      const SerialOpenMP b;
      EXPECT_EQ(openMPActiveLevels(), 0);
    }
    EXPECT_EQ(openMPActiveLevels(), 0);  // (a is still alive)
    int other = -2;
    std::thread t([&] { other = openMPActiveLevels(); });
    t.join();
    EXPECT_EQ(other, before);
  }
  EXPECT_EQ(openMPActiveLevels(), before);
  setSerialOpenMP(false);  // (GEOPAT_CHOLMOD_OPENMP=1, and the bench's baseline)
  {
    const SerialOpenMP a;
    EXPECT_EQ(openMPActiveLevels(), before);
  }
  setSerialOpenMP(true);
  // around a factorisation, and after it
  const SurfaceMesh m = makeIcosphere(1.0, 3);
  HeatDistanceSolver heat(m);
  EXPECT_EQ(openMPActiveLevels(), before);
}

// OpenBLAS on one thread while a SerialBlas lives, nested or on another thread; its count from
// before restored after the last; runSideBySide running every item once, on more than one thread
// where the machine has the cores, OpenBLAS then on one thread, and rethrowing what an item threw.
TEST(SerialBlas, OneThreadWhileAnyGuardLivesAndSideBySideWorkRunsEachItemOnce) {
  const int before = blasThreads();
  ASSERT_GE(before, 1) << "Debian's CHOLMOD loads OpenBLAS: its thread count should be found";
  if (before == 1) GTEST_SKIP() << "OpenBLAS runs on one thread already (OPENBLAS_NUM_THREADS=1?): nothing to see";
  {
    const SerialBlas a;
    EXPECT_EQ(blasThreads(), 1);
    std::thread t([] {
      const SerialBlas b;
      EXPECT_EQ(blasThreads(), 1);
    });
    t.join();
    EXPECT_EQ(blasThreads(), 1);  // (a is still alive)
  }
  EXPECT_EQ(blasThreads(), before);
  std::vector<std::atomic<int>> ran(7);
  std::vector<int> blasIn(7, -1);
  std::vector<std::thread::id> on(7);
  runSideBySide(7, [&](int i) {
    ++ran[i];
    blasIn[i] = blasThreads();
    on[i] = std::this_thread::get_id();
  });
  for (int i = 0; i < 7; ++i) EXPECT_EQ(ran[i], 1) << i;
  EXPECT_EQ(on[0], std::this_thread::get_id());
  if (std::thread::hardware_concurrency() > 1) {
    EXPECT_NE(on[1], std::this_thread::get_id());
    for (int i = 0; i < 7; ++i) EXPECT_EQ(blasIn[i], 1) << i;
  }
  EXPECT_EQ(blasThreads(), before);
  EXPECT_THROW(runSideBySide(3, [](int i) {
                 if (i == 1) throw InvalidInput("item 1");
               }),
               InvalidInput);
  EXPECT_EQ(blasThreads(), before);
}

// Work that cannot check for Cancel itself (a sparse factorisation) runs on a thread of its own
// while the caller asks its scope: a Cancel goes on at once, the work runs to its end in the
// background, and the next such work waits for it.
TEST(RunCancellably, RunsOnTheCallersThreadWithoutAScope) {
  std::thread::id ran;
  runCancellably([&] { ran = std::this_thread::get_id(); });
  EXPECT_EQ(ran, std::this_thread::get_id());
  CancelScope quiet({}, "quiet");  // (a scope without a callback cannot cancel)
  EXPECT_THROW(runCancellably([] { throw InvalidInput("from the work"); }), InvalidInput);
}

TEST(RunCancellably, ACancelLeavesTheWorkRunningAndTheNextWaitsForIt) {
  auto release = std::make_shared<std::atomic<bool>>(false);
  auto finished = std::make_shared<std::atomic<bool>>(false);
  auto work = [release, finished] {  // ends only when released
    while (!*release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    *finished = true;
  };
  int asked = 0;
  double told = 0;
  std::thread::id ran;
  {
    CancelScope stop([&](double f) { return told = f, ++asked < 3; }, "the work", std::chrono::milliseconds(0));
    try {
      runCancellably([&ran, work] { ran = std::this_thread::get_id(), work(); });
      FAIL() << "not cancelled";
    } catch (const Cancelled& c) {
      EXPECT_NE(std::string(c.what()).find("the work cancelled"), std::string::npos) << c.what();
    }
  }
  EXPECT_EQ(asked, 3);  // asked while it waited, every 20 ms, with no fraction
  EXPECT_EQ(told, -1.0);
  EXPECT_NE(ran, std::this_thread::get_id());
  EXPECT_FALSE(*finished);  // still running: it is released below
  // the next work waits for the abandoned one, and can be cancelled while it waits
  bool started = false;
  {
    CancelScope stop([](double) { return false; }, "waiting", std::chrono::milliseconds(0));
    EXPECT_THROW(runCancellably([&] { started = true; }), Cancelled);
  }
  EXPECT_FALSE(started);
  std::thread releaser([release] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    *release = true;
  });
  bool sawFinished = false;
  {
    CancelScope goOn([](double) { return true; }, "the next", std::chrono::milliseconds(0));
    runCancellably([&] { sawFinished = *finished; });
    // and what the work throws reaches the caller
    EXPECT_THROW(runCancellably([] { throw InvalidInput("from the work"); }), InvalidInput);
  }
  releaser.join();
  EXPECT_TRUE(sawFinished);
}

// OpenMesh's decimater behind a coarser mesh of the same surface: the vertex count asked for, the
// area and the boundary's length kept to a few per cent, fair triangles; Cancel reaches it.
TEST(Decimate, KeepsTheSurfaceAndCancels) {
  const SurfaceMesh m = makeMonkeySaddle(1.0, 99);  // 10,000 vertices
  const SurfaceMesh c = decimated(m, 625);
  EXPECT_NEAR(c.numVertices(), 625, 5);
  EXPECT_NEAR(c.totalArea() / m.totalArea(), 1.0, 0.02);
  auto boundaryLength = [](const SurfaceMesh& s) {
    double l = 0;
    for (const auto& loop : s.boundaryLoops())
      for (size_t i = 0; i < loop.size(); ++i)
        l += (s.vertices().row(loop[i]) - s.vertices().row(loop[(i + 1) % loop.size()])).norm();
    return l;
  };
  EXPECT_NEAR(boundaryLength(c) / boundaryLength(m), 1.0, 0.02);
  const Eigen::VectorXd area = c.faceAreas();
  double worst = 0;  // longest edge squared over twice the area: the aspect ratio's measure
  for (int f = 0; f < c.numFaces(); ++f) {
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (c.vertices().row(c.faces()(f, k)) - c.vertices().row(c.faces()(f, (k + 1) % 3))).squaredNorm());
    worst = std::max(worst, longest / (2 * area[f]));
  }
  EXPECT_LT(worst, 20.0);
  CancelScope stop([](double) { return false; }, "decimating", std::chrono::milliseconds(0));
  EXPECT_THROW(decimated(m, 625), Cancelled);
  EXPECT_THROW(decimated(m, 2), InvalidInput);
}
