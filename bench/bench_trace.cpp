// Benchmark of the straightest-geodesic tracer in the core (no Python): face crossings per
// second on tori of three sizes, one thread and all threads. Prints a table.
#include <algorithm>
#include <chrono>
#include <limits>
#include <cstdio>
#include <random>
#include <thread>

#include "geopat/geodesic/heat_distance.h"
#include "geopat/geodesic/shortest_path.h"
#include "geopat/geodesic/trace.h"
#include "geopat/occ/occ_mesh.h"
#include "geopat/mesh/primitives.h"
#include "geopat/pattern/evolution.h"
#include "geopat/pattern/fit_geodesic.h"
#include "geopat/pattern/piecewise_evolution.h"
#include "geopat/pattern/parallel_transport.h"

#include <fstream>
#include <sstream>

using namespace geopat;

namespace {

// Closest points through the mesh's box tree against a scan of every face (the baseline, on
// fewer queries), on tori of three sizes up to about 1M triangles; both must find the same points.
void benchClosestPoint() {
  std::printf("%-10s %9s %9s %8s %12s %12s %9s %10s\n", "mesh", "faces", "build s", "queries", "us/query", "scan us/q",
              "ratio", "agree");
  for (int n : {180, 570, 1000}) {
    const auto t0 = std::chrono::steady_clock::now();
    const SurfaceMesh m = makeTorus(3.0, 1.0, n, n / 2);
    const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-4.5, 4.5);
    std::vector<Eigen::Vector3d> q(1000);
    for (auto& x : q) x = Eigen::Vector3d(U(rng), U(rng), U(rng) / 3);
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<SurfacePoint> found;
    for (const auto& x : q) found.push_back(m.closestPoint(x));
    const double tree = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    const int scanned = 20;
    const auto& V = m.vertices();
    const auto& F = m.faces();
    const auto t2 = std::chrono::steady_clock::now();
    double worst = 0;
    for (int k = 0; k < scanned; ++k) {
      double best = std::numeric_limits<double>::infinity();
      for (int f = 0; f < m.numFaces(); ++f) {
        const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), cc = V.row(F(f, 2));
        // distance to the triangle: the smallest over its plane's projection inside, or its edges
        const Eigen::Vector3d nrm = (b - a).cross(cc - a).normalized();
        const Eigen::Vector3d p = q[k] - (q[k] - a).dot(nrm) * nrm;
        const double A = (b - a).cross(cc - a).dot(nrm), wa = (b - p).cross(cc - p).dot(nrm) / A,
                     wb = (cc - p).cross(a - p).dot(nrm) / A;
        double d;
        if (wa >= 0 && wb >= 0 && wa + wb <= 1)
          d = (q[k] - p).norm();
        else {
          d = std::numeric_limits<double>::infinity();
          for (auto [u, v] : {std::pair{a, b}, std::pair{b, cc}, std::pair{cc, a}}) {
            const double t = std::clamp((q[k] - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
            d = std::min(d, (q[k] - (u + t * (v - u))).norm());
          }
        }
        best = std::min(best, d);
      }
      worst = std::max(worst, std::abs((m.position(found[k]) - q[k]).norm() - best));
    }
    const double scan = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count() / scanned;
    const double per = tree / q.size();
    std::printf("torus-%-4d %9d %9.3f %8zu %12.2f %12.1f %9.0f %10.1e\n", n, m.numFaces(), build, q.size(), 1e6 * per,
                1e6 * scan, scan / per, worst);
  }
  std::printf(
      "ratio: a scan of every face over a query through the box tree, same queries, same run; build s: the\n"
      "whole mesh construction (topology, geometry and the tree); agree: largest difference of the distances\n");
}

}  // namespace

int main() {
  std::printf("%-10s %9s %5s %7s %11s %9s %14s %8s\n", "mesh", "faces", "path", "threads", "crossings", "seconds",
              "crossings/s", "ratio");
  for (int n : {100, 200, 400}) {
    const SurfaceMesh m = makeTorus(3.0, 1.0, n, n / 2);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> U(0, 1);
    const int traces = 2000;
    std::vector<SurfacePoint> starts;
    std::vector<Eigen::Vector3d> dirs;
    for (int i = 0; i < traces; ++i) {
      double a = U(rng), b = U(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const int f = static_cast<int>(U(rng) * m.numFaces());
      starts.push_back(SurfacePoint{f, Eigen::Vector3d(1 - a - b, a, b)});
      const double t = 2 * M_PI * U(rng);
      dirs.push_back(std::cos(t) * m.layout(f).ex + std::sin(t) * m.layout(f).ey);
    }
    TraceOptions opt;
    opt.length = 40.0;  // about 2.1 turns around the tube's length scale
    double base = 0;
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    traceGeodesics(m, starts, dirs, opt, 1);  // warm up: page in the mesh and the allocator
    for (bool path : {true, false})
      for (int threads : {1, hw, 1, hw}) {
        opt.recordPath = path;
        const auto t0 = std::chrono::steady_clock::now();
        const auto res = traceGeodesics(m, starts, dirs, opt, threads);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        long crossings = 0;
        for (const auto& r : res) crossings += r.crossings;
        const double rate = crossings / s;
        if (threads == 1 && path) base = rate;
        std::printf("torus-%-4d %9d %5s %7d %11ld %9.3f %14.3e %8.2f\n", n, m.numFaces(), path ? "yes" : "no", threads,
                    crossings, s, rate, rate / base);
        if (hw == 1) break;
      }
  }
  std::printf("ratio: against one thread recording the path, same mesh, same run\n\n");

  // Heat-method distance: factorisation once, then solves; and shortest-path queries.
  std::printf("%-12s %9s %11s %11s %11s %13s %14s\n", "mesh", "faces", "factor s", "solve s", "solve/fact",
              "path query s", "path/solve");
  for (int level : {5, 6, 7}) {
    const SurfaceMesh m = makeIcosphere(10.0, level);
    const auto t0 = std::chrono::steady_clock::now();
    const HeatDistanceSolver heat(m);
    const auto t1 = std::chrono::steady_clock::now();
    const int solves = 5;
    for (int i = 0; i < solves; ++i) heat.fromVertices({i * 7});
    const auto t2 = std::chrono::steady_clock::now();
    const ShortestPathSolver paths(m);
    const int queries = 20;
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> U(0, m.numFaces() - 1);
    const auto t3 = std::chrono::steady_clock::now();
    for (int i = 0; i < queries; ++i)
      paths.solve(SurfacePoint{U(rng), Eigen::Vector3d(0.2, 0.3, 0.5)},
                  SurfacePoint{U(rng), Eigen::Vector3d(0.5, 0.3, 0.2)});
    const auto t4 = std::chrono::steady_clock::now();
    const double fact = std::chrono::duration<double>(t1 - t0).count();
    const double solve = std::chrono::duration<double>(t2 - t1).count() / solves;
    const double path = std::chrono::duration<double>(t4 - t3).count() / queries;
    std::printf("icosphere-%d %9d %11.3f %11.4f %11.3f %13.4f %14.3f\n", level, m.numFaces(), fact, solve, solve / fact,
                path, path / solve);
  }
  std::printf("ratios: a solve against the factorisation, a shortest path against a distance solve, same mesh\n\n");

  // Pattern methods on the example roof tessellated into about 20k triangles, about 30 curves.
  std::ifstream in(GEOPAT_ROOF_BREP);
  std::stringstream brep;
  brep << in.rdbuf();
  TessellationOptions to;
  to.maxEdgeLength = 330;
  const SurfaceMesh roof = meshFromBrep(brep.str(), to);
  const SurfacePoint mid = roof.pointWithExactPosition(roof.exactSurface()->point(0.5, 0.5));
  const Eigen::Matrix3d D = roof.exactSurface()->firstDerivatives(0.5, 0.5);
  const Eigen::Vector3d dir = D.col(1).normalized();
  const double W = 1300;
  std::printf("%-22s %9s %7s %7s %9s %9s %9s %9s %9s\n", "pattern (roof)", "faces", "rows", "pieces", "min mm",
              "max mm", "mean cv", "coverage", "seconds");
  auto row = [&](const char* name, int rows, int pieces, const std::vector<SpacingProfile>& sp, double cov,
                 double secs) {
    double mn = 1e300, mx = 0, cv = 0;
    int n = 0;
    for (const auto& p : sp)
      if (p.hits > 0) mn = std::min(mn, p.min), mx = std::max(mx, p.max), cv += p.cv, ++n;
    std::printf("%-22s %9d %7d %7d %9.1f %9.1f %9.4f %9.3f %9.3f\n", name, roof.numFaces(), rows, pieces, mn, mx,
                n ? cv / n : 0.0, cov, secs);
  };
  {
    ParallelTransportOptions o;
    o.width = W;
    const auto t0 = std::chrono::steady_clock::now();
    const Pattern p = parallelTransportPattern(roof, mid, dir, o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row("parallel transport", int(p.curves.size()), int(p.curves.size()), p.spacing, p.coverage, secs);
  }
  {
    EvolutionOptions o;
    o.width = W;
    const auto t0 = std::chrono::steady_clock::now();
    const EvolutionPattern p = evolutionPattern(roof, mid, dir, o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row("evolution", int(p.pattern.curves.size()), int(p.pattern.curves.size()), p.pattern.spacing, p.pattern.coverage,
        secs);
  }
  {
    PiecewiseEvolutionOptions o;
    o.evolution.width = W;
    const auto t0 = std::chrono::steady_clock::now();
    const PiecewisePattern p = piecewiseEvolutionPattern(roof, mid, dir, o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row("piecewise evolution", int(p.rows.size()), p.pieces, p.spacing, p.coverage, secs);
  }
  std::printf("(width %.0f mm; spacing measured along perpendicular geodesics, timings include it)\n\n", W);
  benchClosestPoint();
  return 0;
}
