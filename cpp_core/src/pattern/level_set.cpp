#include "geopat/pattern/level_set.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <exception>
#include <nlopt.hpp>

#include "geopat/core/error.h"
#include "geopat/core/least_squares.h"
#include "geopat/core/progress.h"

namespace geopat {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

namespace {

void checkCancel(const LevelSetOptions& o, int it) {
  if (o.progress && !o.progress(std::min(1.0, static_cast<double>(it) / std::max(1, o.maxIterations))))
    throw Cancelled("level-set optimisation cancelled");
}

// Levenberg-Marquardt on the residuals (geopat/core/least_squares.h), recording the energy
// after each iteration, reporting progress, honouring the time limit.
void gaussNewton(const LevelSetEnergy& E, Eigen::VectorXd& x, const LevelSetOptions& o, LevelSetResult& res,
                 Clock::time_point t0) {
  LeastSquaresOptions lo;
  lo.maxIterations = o.maxIterations;
  lo.relativeTolerance = o.relativeTolerance;
  lo.absoluteTolerance = 1e-20 * res.initial.total;  // round-off of a zero-residual problem
  lo.extrapolate = o.extrapolate;  // (the crawl of a pattern turning on the surface)
  lo.blocks = E.families();  // a web: its fields' blocks factorised apart (bench 'web' table: 0.67x at 100k)
  lo.iterationDone = [&](int it, double F) {
    res.energy.push_back(F);
    res.seconds.push_back(secondsSince(t0));
    checkCancel(o, it);
    return !(o.timeLimit > 0 && res.seconds.back() > o.timeLimit);
  };
  CancelScope scope(o.progress, "level-set optimisation");  // (inside factorisations too)
  const LeastSquaresReport rep = levenbergMarquardt(
      [&E](const Eigen::VectorXd& phi, Eigen::VectorXd& r, Eigen::SparseMatrix<double>* J) { E.residuals(phi, r, J); },
      x, lo);
  res.iterations = rep.iterations;
  res.factorizations = rep.factorizations;
  res.stop = rep.stop == LeastSquaresStop::Stopped     ? PatternStop::TimeLimit
             : rep.stop == LeastSquaresStop::Converged ? PatternStop::Converged
                                                       : PatternStop::IterationLimit;
}

void nloptMinimise(const LevelSetEnergy& E, Eigen::VectorXd& x, const LevelSetOptions& o, LevelSetResult& res,
                   Clock::time_point t0) {
  const int n = E.variables();
  const bool bobyqa = o.solver == LevelSetSolver::BOBYQA;
  nlopt::opt opt(bobyqa ? nlopt::LN_BOBYQA : nlopt::LD_LBFGS, n);
  opt.set_maxeval(o.maxIterations);
  opt.set_ftol_rel(o.relativeTolerance);
  if (o.timeLimit > 0) opt.set_maxtime(o.timeLimit);
  if (bobyqa) opt.set_initial_step(0.1);
  struct Ctx {
    const LevelSetEnergy* E;
    const LevelSetOptions* o;
    LevelSetResult* res;
    Eigen::VectorXd best;
    double bestF;
    Clock::time_point t0;
    int evals = 0;
    bool cancelled = false;
    std::exception_ptr error;  // what the progress callback or the energy threw, rethrown after
  };
  Ctx ctx{&E, &o, &res, x, E.evaluate(x).total, t0, 0, false, nullptr};
  opt.set_min_objective(
      [](const std::vector<double>& v, std::vector<double>& g, void* data) {
        auto* c = static_cast<Ctx*>(data);
        const Eigen::Map<const Eigen::VectorXd> phi(v.data(), v.size());
        Eigen::VectorXd grad;
        const auto t = c->E->evaluate(phi, g.empty() ? nullptr : &grad);
        if (!g.empty()) Eigen::Map<Eigen::VectorXd>(g.data(), g.size()) = grad;
        ++c->evals;
        if (t.total < c->bestF) {
          c->bestF = t.total;
          c->best = phi;
          c->res->energy.push_back(t.total);
          c->res->seconds.push_back(secondsSince(c->t0));
        }
        bool goOn = true;
        try {
          if (c->o->progress) goOn = c->o->progress(std::min(1.0, double(c->evals) / std::max(1, c->o->maxIterations)));
        } catch (...) {  // (nlopt would turn it into a bare "nlopt failure")
          c->error = std::current_exception();
          throw nlopt::forced_stop();
        }
        if (!goOn) {
          c->cancelled = true;
          throw nlopt::forced_stop();
        }
        return t.total;
      },
      &ctx);
  std::vector<double> v(x.data(), x.data() + n);
  double fmin = 0;
  nlopt::result rc = nlopt::FAILURE;
  try {
    rc = opt.optimize(v, fmin);
  } catch (const nlopt::roundoff_limited&) {
    rc = nlopt::ROUNDOFF_LIMITED;  // as far as round-off lets it go: keep the best point
  } catch (const nlopt::forced_stop&) {
    rc = nlopt::FORCED_STOP;  // the callback cancelled or threw: see below
  } catch (const std::runtime_error&) {
    // nlopt's generic failure: L-BFGS's line search finds no lower point (seen with ftol_rel = 0 near the
    // minimum). The best point seen is kept, as at the round-off limit; anything else is rethrown.
    if (ctx.error || ctx.cancelled || ctx.evals == 0) throw;
    rc = nlopt::ROUNDOFF_LIMITED;
  }
  if (ctx.error) std::rethrow_exception(ctx.error);
  if (ctx.cancelled) throw Cancelled("level-set optimisation cancelled");
  x = ctx.best;  // nlopt may stop (round-off, limits) away from the best point it saw
  res.iterations = ctx.evals;
  res.stop = rc == nlopt::MAXTIME_REACHED   ? PatternStop::TimeLimit
             : rc == nlopt::MAXEVAL_REACHED ? PatternStop::IterationLimit
                                            : PatternStop::Converged;
}

}  // namespace

LevelSetResult minimiseLevelSetEnergy(const LevelSetEnergy& E, const Eigen::VectorXd& x0, const LevelSetOptions& o) {
  if (x0.size() != E.variables())
    throw InvalidInput("phi0 has " + std::to_string(x0.size()) + " values for " + std::to_string(E.variables()) +
                       " unknowns: give one value per vertex (and family)");
  if (!x0.allFinite())
    throw InvalidInput("phi0 has non-finite values: give a source that reaches every part of the surface");
  if (!(x0.maxCoeff() - x0.minCoeff() > 1e-12 * (1.0 + x0.cwiseAbs().maxCoeff())))
    throw InvalidInput("phi0 is constant: it has no level curves; start from a field that varies across the surface "
                       "(random_field, direction_field or distance_field)");
  requireCount(o.maxIterations, 1, 1'000'000, "max_iterations");
  requireRange(o.timeLimit, 0.0, std::numeric_limits<double>::infinity(), "time_limit", " (seconds; 0: none)");
  const auto t0 = Clock::now();
  LevelSetResult res;
  res.initial = E.evaluate(x0);
  Eigen::VectorXd x = x0;
  if (o.solver == LevelSetSolver::GaussNewton)
    gaussNewton(E, x, o, res, t0);
  else
    nloptMinimise(E, x, o, res, t0);
  res.phi = x;
  res.final = E.evaluate(x);
  return res;
}

void extractLevels(const SurfaceMesh& mesh, LevelSetResult& res, int families, double width) {
  const int nv = mesh.numVertices();
  const double area = mesh.totalArea();
  SpacingOptions so;
  so.maxDistance = 3 * width;  // as for the other patterns: a level farther away is not a neighbour
  for (int i = 0; i < families; ++i) {
    const Eigen::VectorXd phi = res.phi.segment(i * nv, nv);
    std::vector<std::vector<MeshCurve>> levels;
    std::vector<int> values;
    const double lo = std::ceil(phi.minCoeff()), hi = std::floor(phi.maxCoeff());
    if (hi - lo > 100000) throw InvalidInput("the level-set field has more than 100000 levels: raise the width");
    for (double k = lo; k <= hi; ++k) {
      std::vector<MeshCurve> lv = extractLevelSet(mesh, phi, k);
      if (lv.empty()) continue;
      levels.push_back(std::move(lv));
      values.push_back(static_cast<int>(k));
    }
    std::vector<SpacingProfile> spacing;
    double strip = 0;
    for (size_t l = 0; l + 1 < levels.size(); ++l) {
      spacing.push_back(measureSpacing(mesh, levels[l], levels[l + 1], so));
      strip += stripArea(spacing.back());
    }
    res.levels.push_back(std::move(levels));
    res.levelValues.push_back(std::move(values));
    res.spacing.push_back(std::move(spacing));
    res.coverage.push_back(area > 0 ? std::min(1.0, strip / area) : 0.0);
  }
}

LevelSetResult levelSetPattern(const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, const LevelSetOptions& options) {
  const LevelSetEnergy E(mesh, options);
  LevelSetResult res = minimiseLevelSetEnergy(E, phi0, options);
  extractLevels(mesh, res, 1, options.width);
  return res;
}

}  // namespace geopat
