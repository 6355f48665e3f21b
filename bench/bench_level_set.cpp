// Benchmark of the level-set method: Gauss-Newton (ours) against the thesis' derivative-free
// BOBYQA and against L-BFGS, on cutty.off and parabolic_cyclide.off from the same start.
// Prints the time to reach F within 1 % of the converged value and what the others reach in
// the time they are given. Ratios are against Gauss-Newton measured in the same run.
#include <algorithm>
#include <cstdio>
#include <string>

#include "geopat/mesh/mesh_io.h"
#include "geopat/pattern/geodesic_web.h"
#include "geopat/pattern/initial_fields.h"
#include "geopat/pattern/level_set.h"

using namespace geopat;

namespace {

// First time the best-so-far energy of a run is at or below F (infinity: never).
double timeTo(const LevelSetResult& r, double F) {
  if (r.initial.total <= F) return 0;
  for (size_t i = 0; i < r.energy.size(); ++i)
    if (r.energy[i] <= F) return r.seconds[i];
  return INFINITY;
}

}  // namespace

int main() {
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
      q.maxIterations = 100000000;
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
  return 0;
}
