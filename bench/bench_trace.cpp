// Benchmark of the straightest-geodesic tracer in the core (no Python): face crossings per
// second on tori of three sizes, one thread and all threads. Prints a table.
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>

#include "geopat/geodesic/trace.h"
#include "geopat/mesh/primitives.h"

using namespace geopat;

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
  std::printf("ratio: against one thread recording the path, same mesh, same run\n");
  return 0;
}
