#include "geopat/pattern/piecewise_evolution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "evolution_steps.h"
#include "geopat/core/error.h"

namespace geopat {
namespace {

using namespace evolution;

// One row of pieces: the pieces, the arc lengths of the junctions between them, each piece's
// largest target distance / W, and the stretch of the parent row (its arc length) each piece
// was fitted to.
struct Row {
  std::vector<MeshCurve> pieces;
  std::vector<double> breaks, deviation;
  std::vector<std::pair<double, double>> spans;
};

// The rows evolved to one side of the source, nearest first.
struct Side {
  std::vector<Row> rows;
  PatternStop stop = PatternStop::NotRun;
};

// Stations along the pieces of a row, arc length counted on across them; the row's length in *length.
std::vector<Station> rowStations(const SurfaceMesh& mesh, const std::vector<MeshCurve>& row, double step,
                                 double* length) {
  std::vector<Station> st;
  double offset = 0;
  for (const MeshCurve& c : row) {
    for (Station x : stations(mesh, c, step)) x.s += offset, st.push_back(x);
    double len = 0;
    for (size_t i = 1; i < c.points.size(); ++i)
      len += (mesh.position(c.points[i]) - mesh.position(c.points[i - 1])).norm();
    offset += len;
  }
  *length = offset;
  return st;
}

// Fits the pieces of the next row to the targets at distance W from the stations of the previous
// one, piece after piece along it.
class RowFitter {
 public:
  RowFitter(const SurfaceMesh& mesh, const PiecewiseEvolutionOptions& po, const std::vector<Station>& st,
            const Targets& tg, int side, double step)
      : mesh_(mesh),
        po_(po),
        st_(st),
        tg_(tg),
        side_(side),
        step_(step),
        W_(po.evolution.width),
        eps_(po.tolerance * W_),
        minPiece_(po.minPieceLength > 0 ? po.minPieceLength : 3 * W_),
        maxLength_(std::min(po.evolution.maxLength, longestCurve(mesh, W_))) {}

  Row fit(const std::vector<double>& prevBreaks) const {
    Row row;
    size_t j = 0;
    while (j < st_.size()) {
      while (j < st_.size() && !tg_.reached[j]) ++j;
      if (j >= st_.size()) break;
      size_t jr = j;  // the run of reached stations
      while (jr + 1 < st_.size() && tg_.reached[jr + 1]) ++jr;
      const size_t j1 = piece(j, jr, prevBreaks, row);
      j = j1 + 1;
    }
    return row;
  }

 private:
  // A geodesic fitted to targets [j0, j1]: its start on the perpendicular at the middle station.
  MeshCurve fitTo(size_t j0, size_t j1) const {
    std::vector<const Eigen::Vector3d*> tp;
    for (size_t jj = j0; jj <= j1; ++jj)
      if (tg_.reached[jj]) tp.push_back(&tg_.points[jj]);
    return fitOffsetGeodesic(mesh_, st_[(j0 + j1) / 2], side_, tp, W_, W_, 0.0, maxLength_,
                             po_.evolution.maxEvaluations);
  }

  // The last station of [j, upTo] up to which every target is within tolerance of the polyline X.
  size_t prefix(const std::vector<Eigen::Vector3d>& X, size_t j, size_t upTo) const {
    size_t e = j;
    for (size_t i = j; i <= upTo; ++i) {
      double d = 0;
      footArc(tg_.points[i], X, &d);
      if (d > eps_) break;
      e = i;
    }
    return e;
  }

  // The piece starting at station j of the run [j, jr]: fitted, shortened to the prefix it keeps
  // within tolerance, stretched to the minimum piece length when a fit there holds, aligned with
  // the previous row's breakpoints; appended to the row. Returns its last station.
  size_t piece(size_t j, size_t jr, const std::vector<double>& prevBreaks, Row& row) const {
    MeshCurve cand;
    std::vector<Eigen::Vector3d> X;
    size_t j1 = jr;
    for (int iter = 0; iter < 4; ++iter) {
      cand = fitTo(j, j1);
      X = positions(mesh_, cand);
      const size_t e = prefix(X, j, jr);
      const bool holds = e >= j1;  // it holds where it was fitted, maybe further
      j1 = e;                      // else refit on the prefix
      if (holds) break;
    }
    // aim for the minimum piece length if a fit there stays within tolerance
    if (j1 < jr && st_[j1].s - st_[j].s < minPiece_) {
      size_t m = j1;
      while (m < jr && st_[m].s - st_[j].s < minPiece_) ++m;
      MeshCurve c2 = fitTo(j, m);
      const std::vector<Eigen::Vector3d> X2 = positions(mesh_, c2);
      if (prefix(X2, j, m) >= m) cand = std::move(c2), X = X2, j1 = prefix(X2, j, jr);
    }
    // align with the previous row's breakpoints: cut a little earlier (still within tolerance)
    if (po_.alignment > 0 && j1 < jr)
      for (double b : prevBreaks)
        if (b > st_[j].s && b <= st_[j1].s + 1e-12 && st_[j1].s - b <= po_.alignment * W_) {
          while (j1 > j && st_[j1].s > b) --j1;
          break;
        }
    double dev = 0;
    for (size_t i = j; i <= j1; ++i) {
      double d = 0;
      footArc(tg_.points[i], X, &d);
      dev = std::max(dev, d / W_);
    }
    double a0 = footArc(tg_.points[j], X), a1 = footArc(tg_.points[j1], X);
    if (a0 > a1) std::swap(a0, a1);
    MeshCurve pc = trim(mesh_, cand, a0 - 0.5 * step_, a1 + 0.5 * step_);
    if (pc.points.size() >= 2) {
      row.pieces.push_back(std::move(pc));
      row.deviation.push_back(dev);
      row.spans.emplace_back(st_[j].s, st_[j1].s);
      if (j1 + 1 < st_.size()) row.breaks.push_back(0.5 * (st_[j1].s + st_[j1 + 1].s));
    }
    return j1;
  }

  const SurfaceMesh& mesh_;
  const PiecewiseEvolutionOptions& po_;
  const std::vector<Station>& st_;
  const Targets& tg_;
  const int side_;
  const double step_, W_, eps_, minPiece_, maxLength_;
};

// Rows to one side of the source (+1 left, -1 right) until covered, unfitted or at the row limit.
Side evolveSide(const SurfaceMesh& mesh, const MeshCurve& source, int side, const PiecewiseEvolutionOptions& po,
                double step) {
  const EvolutionOptions& o = po.evolution;
  const double W = o.width;
  Side out;
  std::vector<MeshCurve> prev{source};
  std::vector<double> prevBreaks;
  double swept = 0;  // strip area of the rows so far
  for (int k = 0;; ++k) {
    if (k >= o.maxCurves) {
      out.stop = PatternStop::MaxCurves;
      return out;
    }
    double length = 0;
    const std::vector<Station> st = rowStations(mesh, prev, step, &length);
    // on a closed surface rows never run out of room: stop once they would cover it
    swept += length * W;
    if (swept > 1.05 * mesh.totalArea()) {
      out.stop = PatternStop::Covered;
      return out;
    }
    const Targets tg = targetsAtDistance(mesh, st, side, W);
    if (tooFewReached(tg, st.size(), o.minStations)) {
      out.stop = PatternStop::Covered;
      return out;
    }
    Row row = RowFitter(mesh, po, st, tg, side, step).fit(prevBreaks);
    if (row.pieces.empty()) {
      out.stop = PatternStop::NoFit;
      return out;
    }
    prev = row.pieces;
    prevBreaks = row.breaks;
    out.rows.push_back(std::move(row));
  }
}

// The rows across the surface (right side far to near, the source, left side), the spacing
// between neighbours (measured from the row each was built from, keeping to the stretches of the
// parent its child's pieces were fitted to) and the coverage.
void assemble(const SurfaceMesh& mesh, const MeshCurve& source, const Side (&sides)[2], double W,
              PiecewisePattern& out) {
  std::vector<const Row*> order;
  for (size_t i = sides[1].rows.size(); i-- > 0;) order.push_back(&sides[1].rows[i]);
  const Row sourceRow{{source}, {}, {0.0}, {}};
  order.push_back(&sourceRow);
  for (const Row& r : sides[0].rows) order.push_back(&r);
  for (const Row* r : order) {
    out.rows.push_back(r->pieces);
    out.breakpoints.push_back(r->breaks);
    out.deviation.push_back(r->deviation);
  }
  double strip = 0;
  const size_t sourceIndex = sides[1].rows.size();
  for (size_t i = 0; i + 1 < out.rows.size(); ++i) {
    SpacingOptions so;
    so.maxDistance = 3 * W;
    const size_t parent = i + 1 <= sourceIndex ? i + 1 : i, child = parent == i ? i + 1 : i;
    so.side = parent == i ? +1 : -1;  // the side the child was evolved to
    SpacingProfile sp = measureSpacing(mesh, out.rows[parent], out.rows[child], so);
    const auto& spans = order[child]->spans;
    summarize(sp, [&](size_t k) {  // inside a stretch of the parent a piece of the child was fitted to
      for (const auto& [a0, a1] : spans)
        if (sp.s[k] >= a0 && sp.s[k] <= a1) return true;
      return false;
    });
    strip += stripArea(sp);
    out.spacing.push_back(std::move(sp));
  }
  for (const auto& r : out.rows) out.pieces += static_cast<int>(r.size());
  out.coverage = std::min(1.0, strip / mesh.totalArea());
}

}  // namespace

PiecewisePattern piecewiseEvolutionPattern(const SurfaceMesh& mesh, const SurfacePoint& start,
                                           const Eigen::Vector3d& direction, const PiecewiseEvolutionOptions& po) {
  const EvolutionOptions& o = po.evolution;
  requirePatternWidth(mesh, o.width);
  evolution::checkOptions(o, "max_rows");
  requirePositive(po.tolerance, "tolerance", ": the largest deviation from the width, as a fraction of it");
  requireRange(po.minPieceLength, 0.0, std::numeric_limits<double>::infinity(), "min_piece_length",
               " (0: three widths)");
  requireRange(po.alignment, 0.0, std::numeric_limits<double>::infinity(), "alignment", " (in widths)");
  mesh.checkSurfacePoint(start, "pattern start");
  const double step = o.step > 0 ? o.step : 2 * mesh.meanEdgeLength();
  const MeshCurve source = traceBothWays(mesh, start, direction, std::min(o.maxLength, longestCurve(mesh, o.width)));
  Side sides[2];
  for (int si = 0; si < 2; ++si) {
    const int side = si == 0 ? +1 : -1;
    if (o.side != 0 && o.side != side) continue;
    sides[si] = evolveSide(mesh, source, side, po, step);
  }
  PiecewisePattern out;
  assemble(mesh, source, sides, o.width, out);
  out.stop = {sides[0].stop, sides[1].stop};
  return out;
}

}  // namespace geopat
