// Benchmark of the level-set method.
// 1. Gauss-Newton (ours) against the thesis' derivative-free BOBYQA and against L-BFGS, on
//    cutty.off and parabolic_cyclide.off from the same start: the time to reach F within 1 % of
//    the converged value and what the others reach in the time they are given. Ratios are against
//    Gauss-Newton measured in the same run.
// 2. The default stop against the converged result (relative tolerance 1e-9, 100 iterations: the
//    defaults before the stop rule changed) on surfaces not in the tests, at sizes up to 100k
//    vertices: time, iterations, factorisations, F over the converged F, and how the time grows.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "geopat/core/threads.h"
#include "geopat/geodesic/heat_distance.h"
#include "geopat/mesh/decimate.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/primitives.h"
#include "geopat/pattern/geodesic_web.h"
#include "geopat/pattern/initial_fields.h"
#include "geopat/pattern/level_set.h"
#include "geopat/pattern/vector_field.h"

using namespace geopat;

namespace {

// First time the best-so-far energy of a run is at or below F (infinity: never).
double timeTo(const LevelSetResult& r, double F) {
  if (r.initial.total <= F) return 0;
  for (size_t i = 0; i < r.energy.size(); ++i)
    if (r.energy[i] <= F) return r.seconds[i];
  return INFINITY;
}

// The BLAS this process loaded (CHOLMOD's dense kernels): the reference BLAS is several times slower.
std::string blasInUse() {
  std::ifstream maps("/proc/self/maps");
  std::string line, found = "unknown";
  while (std::getline(maps, line)) {
    if (line.find("openblas") != std::string::npos) return "OpenBLAS";
    if (line.find("libblas.so") != std::string::npos) found = line.substr(line.find('/'));
  }
  return found;
}

void defaultStopTable() {
  std::printf("\n%-26s %7s %9s %12s %8s %5s %12s %8s %5s %5s %8s %8s %5s %8s\n", "surface (W)", "verts", "F0",
              "F_converged", "s", "its", "F_default", "s", "its", "fact", "F/F_conv", "plain_s", "its", "F/F_conv");
  struct Case {
    std::string name;
    SurfaceMesh mesh;
    double width;
  };
  std::vector<Case> cases;
  const std::string data = GEOPAT_TEST_DATA;
  cases.push_back({"parabolic_cyclide (1.5)", readMesh(data + "/parabolic_cyclide.off"), 1.5});
  cases.push_back({"parabolic_cyclide (4)", readMesh(data + "/parabolic_cyclide.off"), 4.0});
  std::vector<double> saddleN, saddleS;
  for (int n : {100, 177, 317}) cases.push_back({"monkey saddle (2/15)", makeMonkeySaddle(1.0, n - 1), 2.0 / 15});
  for (const Case& c : cases) {
    const SurfaceMesh& m = c.mesh;
    const Eigen::Vector3d mid = m.vertices().colwise().mean();
    const Eigen::VectorXd phi0 = directionField(m, m.closestPoint(mid), Eigen::Vector3d(1, 0.3, 0), c.width);
    LevelSetOptions ref;
    ref.width = c.width;
    ref.relativeTolerance = 1e-9;
    ref.maxIterations = 100;
    const LevelSetResult conv = levelSetPattern(m, phi0, ref);
    LevelSetOptions o;
    o.width = c.width;
    const auto t0 = std::chrono::steady_clock::now();
    const LevelSetResult def = levelSetPattern(m, phi0, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    LevelSetOptions plain = o;  // the baseline: without the extrapolation along the crawl
    plain.extrapolate = false;
    const auto tp = std::chrono::steady_clock::now();
    const LevelSetResult pl = levelSetPattern(m, phi0, plain);
    const double sp = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
    std::printf("%-26s %7d %9.3f %12.4f %8.2f %5d %12.4f %8.2f %5d %5d %8.4f %8.2f %5d %8.4f\n", c.name.c_str(),
                m.numVertices(), conv.initial.total, conv.final.total, conv.seconds.back(), conv.iterations,
                def.final.total, s, def.iterations, def.factorizations, def.final.total / conv.final.total, sp,
                pl.iterations, pl.final.total / conv.final.total);
    if (c.name.rfind("monkey", 0) == 0) {
      saddleN.push_back(m.numVertices());
      saddleS.push_back(s);
    }
  }
  const size_t k = saddleN.size() - 1;
  std::printf(
      "converged: relative tolerance 1e-9, at most 100 iterations (the defaults until 2026-12-18); default: 1e-4.\n"
      "plain_s, its, F/F_conv: the default stop without the extrapolation along the crawl (the baseline).\n"
      "fact: Cholesky factorisations (the rest of the damped solves reuse one by conjugate gradients).\n"
      "monkey saddle: time grows as n^%.2f from %d to %d vertices. BLAS: %s\n",
      std::log(saddleS[k] / saddleS[0]) / std::log(saddleN[k] / saddleN[0]), int(saddleN[0]), int(saddleN[k]),
      blasInUse().c_str());
}

// The geodesic vector field (from the direction (1, 0.3, 0) projected onto each face) on the
// monkey saddles: time to the default stop, iterations, geodesic residual Q, the objective over
// the converged one's (relative tolerance 1e-9), the patches its segmentation cuts at W = 2/15,
// and growth. The field's deviation from the start is mesh-independent: equal at every size.
void vectorFieldTable() {
  std::printf("\n%-16s %7s %8s %5s %6s %8s %6s %8s %5s %9s %9s %10s %8s %7s\n", "vector field", "verts", "seconds",
              "its", "c_its", "decim_s", "dec_s", "direct_s", "its", "F/F_conv", "Fd/F_conv", "conv_s", "dev_deg",
              "patches");
  std::vector<double> n, t;
  for (int k : {60, 100, 177, 317}) {
    const SurfaceMesh m = makeMonkeySaddle(1.0, k - 1);
    const Eigen::MatrixX3d start = projectedDirections(m, Eigen::Vector3d(1, 0.3, 0));
    // started from the saddle at 4 times the edge length (what the workbench does with a face),
    // and from the mesh decimated (what the core does without a coarse mesh)
    const SurfaceMesh coarse = makeMonkeySaddle(1.0, (k - 1) / 4);
    const auto t0 = std::chrono::steady_clock::now();
    const GeodesicVectorField f = geodesicVectorField(m, start, {}, &coarse);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // the mesh decimated as the core does without a coarse mesh, timed apart: a Mesh-object base's
    // decimation is kept by the workbench for the next recompute on the same mesh
    const auto tm = std::chrono::steady_clock::now();
    const bool coarseStart = m.numFaces() > VectorFieldOptions{}.coarseStartAbove;
    const SurfaceMesh dec = coarseStart ? decimated(m, m.numVertices() / VectorFieldOptions::coarseFactor) : m;
    const double sdec = std::chrono::duration<double>(std::chrono::steady_clock::now() - tm).count();
    const auto tk = std::chrono::steady_clock::now();
    const GeodesicVectorField fm = geodesicVectorField(m, start, {}, coarseStart ? &dec : nullptr);
    const double skept = std::chrono::duration<double>(std::chrono::steady_clock::now() - tk).count();
    const double sm = sdec + skept;
    VectorFieldOptions direct;  // the baseline: from the given directions at every size
    direct.coarseStartAbove = 0;
    const auto td = std::chrono::steady_clock::now();
    const GeodesicVectorField fd = geodesicVectorField(m, start, direct);
    const double sd = std::chrono::duration<double>(std::chrono::steady_clock::now() - td).count();
    VectorFieldOptions tight = direct;  // the converged reference, from the given directions
    tight.relativeTolerance = 1e-9;
    tight.maxIterations = 400;
    const auto t1 = std::chrono::steady_clock::now();
    const GeodesicVectorField c = geodesicVectorField(m, start, tight);
    const double sc = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    double dev = 0;  // RMS angle between the field and its start, degrees
    for (int i = 0; i < m.numFaces(); ++i) {
      const double a = std::acos(std::min(1.0, std::abs(start.row(i).dot(f.vectors.row(i)))));
      dev += a * a;
    }
    SegmentationOptions so;
    so.width = 2.0 / 15;
    const Segmentation seg = segmentSurface(m, f, so);
    std::printf("%-16s %7d %8.2f %5d %6d %8.2f %6.2f %8.2f %5d %9.5f %9.5f %10.2f %8.2f %7d\n", "monkey saddle",
                m.numVertices(), s, f.iterations, f.coarseIterations, sm, coarseStart ? sdec : 0.0, sd, fd.iterations,
                f.objective / c.objective,
                std::max(fm.objective, fd.objective) / c.objective, sc,
                std::sqrt(dev / m.numFaces()) * 180 / M_PI, seg.count);
    n.push_back(m.numVertices());
    t.push_back(s);
  }
  const size_t k = n.size() - 1;
  std::printf(
      "vector field: time grows as n^%.2f from %d to %d vertices (was 12.6 / 43.5 / 171 s at 10k / 31k / 100k\n"
      "before 2026-12-18, the anchor then growing with the resolution). seconds, its: started (above 40,000\n"
      "faces) from the field on the saddle at 4 times the edge length, c_its its iterations; decim_s: from the mesh\n"
      "decimated instead (as the core does without a coarse mesh), dec_s of it the decimation (kept by the\n"
      "workbench for a Mesh base's next recompute); direct_s, its: from the given directions (the baseline); F/F_conv: the objective over the\n"
      "converged one's (direct, tolerance 1e-9), Fd/F_conv the larger of the other two's; conv_s: the converged\n"
      "reference's time; dev_deg: RMS angle to the start; patches: segmentSurface at W = 2/15.\n",
      std::log(t[k] / t[0]) / std::log(n[k] / n[0]), int(n[0]), int(n[k]));
}

// The webs' case: the monkey saddle of k x k vertices, two direction fields through its middle
// at 90 degrees, W = 2/15.
struct WebCase {
  SurfaceMesh m;
  std::vector<Eigen::VectorXd> phi0;
  WebOptions o;
};
WebCase webCase(int k) {
  WebCase w{makeMonkeySaddle(1.0, k - 1), {}, {}};
  const double W = 2.0 / 15;
  const SurfacePoint c = w.m.closestPoint(w.m.vertices().colwise().mean());
  w.phi0 = {directionField(w.m, c, Eigen::Vector3d(1, 0.3, 0), W), directionField(w.m, c, Eigen::Vector3d(-0.3, 1, 0), W)};
  w.o.levelSet.width = W;
  return w;
}

// Geodesic webs (two families, 90 degrees) on the monkey saddles, from two direction fields
// through the middle at W = 2/15: time to the default stop (relative decrease 1e-4), iterations,
// factorisations, and the energy over the converged one's (1e-9, at most 200 iterations) where
// that reference is affordable (to 31k vertices; at 100k it would take several minutes).
void webTable() {
  std::printf("\n%-16s %7s %8s %5s %5s %12s %10s %10s %9s %7s %8s %5s %12s\n", "web (2 families)", "verts", "seconds",
              "its", "fact", "F", "conv_s", "F_conv", "F/F_conv", "nodes", "plain_s", "its", "F_plain");
  std::vector<double> n, t;
  for (int k : {100, 177, 317}) {
    const auto [m, phi0, o] = webCase(k);
    const auto t0 = std::chrono::steady_clock::now();
    const WebResult w = webPattern(m, phi0, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    WebOptions plain = o;  // the baseline: without the extrapolation along the crawl
    plain.levelSet.extrapolate = false;
    const auto tp = std::chrono::steady_clock::now();
    const WebResult wp = webPattern(m, phi0, plain);
    const double sp = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
    double sc = 0, Fc = 0;
    if (m.numVertices() < 50000) {
      WebOptions tight = o;
      tight.levelSet.relativeTolerance = 1e-9;
      tight.levelSet.maxIterations = 200;
      const auto t1 = std::chrono::steady_clock::now();
      Fc = webPattern(m, phi0, tight).fields.final.total;
      sc = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    }
    char conv[64] = "         -          -         -";
    if (Fc > 0) std::snprintf(conv, sizeof conv, "%10.2f %10.5f %9.5f", sc, Fc, w.fields.final.total / Fc);
    std::printf("%-16s %7d %8.2f %5d %5d %12.5f %s %7zu %8.2f %5d %12.5f\n", "monkey saddle", m.numVertices(), s,
                w.fields.iterations, w.fields.factorizations, w.fields.final.total, conv, w.nodes.size(), sp,
                wp.fields.iterations, wp.fields.final.total);
    n.push_back(m.numVertices());
    t.push_back(s);
  }
  const size_t k = n.size() - 1;
  std::printf("web: time grows as n^%.2f from %d to %d vertices; fact: Cholesky factorisations (the other steps\n"
              "reuse one by conjugate gradients); conv_s, F_conv: the converged reference (1e-9, at most 200 iterations);\n"
              "plain_s, its, F_plain: the default stop without the extrapolation along the crawl (the baseline).\n",
              std::log(t[k] / t[0]) / std::log(n[k] / n[0]), int(n[0]), int(n[k]));
}

// The same work with a switch off and on (set(false), set(true)), alternated, the best of `reps`
// runs each way; the switch is left on (the core's default).
template <typename Set, typename Work>
std::pair<double, double> alternated(Set set, Work work, int reps = 2) {
  double out[2] = {1e30, 1e30};
  for (int rep = 0; rep < reps; ++rep)
    for (int on = 0; on < 2; ++on) {
      set(on == 1);
      const auto t0 = std::chrono::steady_clock::now();
      work(on);
      out[on] = std::min(out[on], std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  set(true);
  return {out[0], out[1]};
}

// CHOLMOD's OpenMP teams (Debian's build: 4 threads) beside OpenBLAS's threads, against the
// core's default that runs them on one thread (SerialOpenMP) around its factorisations: the
// same work both ways, alternated, best of two each. The factors are the same.
void threadsTable() {
  std::printf("\n%-40s %8s %10s %10s %7s\n", "CHOLMOD's OpenMP teams", "size", "teams_s", "serial_s", "ratio");
  const auto best = [](const auto& work) { return alternated(setSerialOpenMP, [&](int) { work(); }); };
  for (int k : {100, 177}) {
    const SurfaceMesh m = makeMonkeySaddle(1.0, k - 1);
    const Eigen::MatrixX3d start = projectedDirections(m, Eigen::Vector3d(1, 0.3, 0));
    const auto [teams, serial] = best([&] { geodesicVectorField(m, start); });
    std::printf("%-40s %8d %10.2f %10.2f %6.2fx\n", "vector field, monkey saddle (vertices)", m.numVertices(), teams,
                serial, serial / teams);
  }
  {
    const SurfaceMesh m = makeMonkeySaddle(1.0, 176);
    const Eigen::Vector3d mid = m.vertices().colwise().mean();
    const Eigen::VectorXd phi0 = directionField(m, m.closestPoint(mid), Eigen::Vector3d(1, 0.3, 0), 2.0 / 15);
    LevelSetOptions o;
    o.width = 2.0 / 15;
    const auto [teams, serial] = best([&] { levelSetPattern(m, phi0, o); });
    std::printf("%-40s %8d %10.2f %10.2f %6.2fx\n", "level set, monkey saddle (vertices)", m.numVertices(), teams,
                serial, serial / teams);
  }
  for (int level : {6, 7}) {
    const SurfaceMesh m = makeIcosphere(1.0, level);
    HeatDistanceOptions h;
    h.refinements = 0;
    const auto [teams, serial] = best([&] { HeatDistanceSolver heat(m, h); });
    std::printf("%-40s %8d %10.2f %10.2f %6.2fx\n", "heat method's factorisations (triangles)", m.numFaces(), teams,
                serial, serial / teams);
  }
  std::printf("teams_s: CHOLMOD's OpenMP teams on (GEOPAT_CHOLMOD_OPENMP=1); serial_s: the default; ratio: serial / teams.\n");
}

// A web's two fields' factorisations and solves side by side on two threads (OpenBLAS on one
// thread each) against one after the other (OpenBLAS on its own threads): the same webs as the
// web table, to the default stop, alternated, best of two (one each at 100k).
void sideBySideTable() {
  std::printf("\n%-40s %8s %10s %10s %7s %6s\n", "web's blocks side by side", "verts", "serial_s", "side_s", "ratio",
              "its");
  for (int k : {100, 177, 317}) {
    const WebCase w = webCase(k);
    int its[2] = {0, 0};
    const auto [serial, side] = alternated(
        setSideBySide, [&](int on) { its[on] = webPattern(w.m, w.phi0, w.o).fields.iterations; }, k > 200 ? 1 : 2);
    std::printf("%-40s %8d %10.2f %10.2f %6.2fx %3d/%d\n", "web, monkey saddle", w.m.numVertices(), serial, side,
                side / serial, its[0], its[1]);
  }
  std::printf("serial_s: the blocks one after the other; side_s: side by side (the default); ratio: side / serial;\n"
              "its: iterations each way (the solves' round-off differs).\n");
}

}  // namespace

int main(int argc, char** argv) {
  // one table alone: geopat_bench_level_set <name>
  const std::pair<const char*, void (*)()> alone[] = {{"default-stop", defaultStopTable},
                                                      {"vector-field", vectorFieldTable},
                                                      {"web", webTable},
                                                      {"threads", threadsTable},
                                                      {"side-by-side", sideBySideTable}};
  for (const auto& [name, table] : alone)
    if (argc > 1 && std::string(argv[1]) == name) {
      table();
      return 0;
    }
  std::printf("%-22s %7s %-12s %9s %12s %12s %10s %s\n", "mesh", "verts", "solver", "budget_s", "F_reached",
              "GN_s_to_it", "ratio", "note");
  struct Case {
    const char* file;
    double width;
    double bobyqaCap;
  };
  for (const Case c : {Case{"cutty.off", 1.0, 30.0}, Case{"parabolic_cyclide.off", 1.5, 60.0}}) {
    const SurfaceMesh m = readMesh(std::string(GEOPAT_TEST_DATA) + "/" + c.file);
    const Eigen::Vector3d mid = m.vertices().colwise().mean();
    const Eigen::VectorXd phi0 = directionField(m, m.closestPoint(mid), Eigen::Vector3d(1, 0.3, 0), c.width);
    LevelSetOptions o;
    o.width = c.width;
    o.maxIterations = 200;
    o.relativeTolerance = 1e-12;
    const LevelSetResult gn = levelSetPattern(m, phi0, o);
    const double Fc = gn.final.total, t1 = timeTo(gn, 1.01 * Fc);
    std::printf("%-22s %7d %-12s %9.3f %12.5e %12.3f %10s F0 %.4e, converged F %.5e after %d iterations (%.3f s)\n",
                c.file, m.numVertices(), "GaussNewton", gn.seconds.back(), 1.01 * Fc, t1, "1.0x", gn.initial.total, Fc,
                gn.iterations, gn.seconds.back());
    for (LevelSetSolver s : {LevelSetSolver::LBFGS, LevelSetSolver::BOBYQA}) {
      const bool bobyqa = s == LevelSetSolver::BOBYQA;
      LevelSetOptions q = o;
      q.solver = s;
      q.timeLimit = bobyqa ? std::min(c.bobyqaCap, 100 * t1) : t1;
      q.maxIterations = 1000000;
      q.relativeTolerance = 0;
      const LevelSetResult r = levelSetPattern(m, phi0, q);
      const double Fr = r.final.total, tg = timeTo(gn, Fr);
      char ratio[32];
      if (tg > 0)
        std::snprintf(ratio, sizeof ratio, "%.0fx", q.timeLimit / tg);
      else  // no progress at all: Gauss-Newton is below it after its first iteration
        std::snprintf(ratio, sizeof ratio, ">%.0fx", q.timeLimit / gn.seconds.front());
      std::printf("%-22s %7d %-12s %9.3f %12.5e %12.3f %10s %d evaluations, %s\n", c.file, m.numVertices(),
                  bobyqa ? "BOBYQA" : "L-BFGS", q.timeLimit, Fr, tg, ratio, r.iterations,
                  Fr > gn.initial.total * 0.999 ? "no progress from the start" : "");
    }
  }
  std::printf(
      "budget: L-BFGS gets Gauss-Newton's time to 1 %% of its converged F, BOBYQA 100 times that (at most 30 / 60 s).\n"
      "ratio: that budget over Gauss-Newton's time to the energy the other reached (GN_s_to_it); '>': the other\n"
      "never got below the start (BOBYQA spends its first 2n+1 evaluations building its model).\n");
  defaultStopTable();
  vectorFieldTable();
  webTable();
  threadsTable();
  sideBySideTable();
  return 0;
}
