// Python bindings: pattern methods, level sets, vector fields, webs.
#include "conversions.h"

namespace geopat::bind {

void bindPattern(py::module_& m) {
  m.def(
      "parallel_transport_pattern",
      [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& direction, double width, double angle,
         double maxLength) {
        const SurfacePoint s = toSurfacePoint(mesh, start);
        ParallelTransportOptions o;
        o.width = width;
        o.angle = angle;
        o.maxLength = maxLength;
        Pattern pat;
        {
          py::gil_scoped_release nogil;
          pat = parallelTransportPattern(mesh, s, direction, o);
        }
        return patternDict(pat);
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"), py::arg("angle") = M_PI / 2,
      py::arg("max_length") = std::numeric_limits<double>::infinity(),
      "The parallel transport method: geodesics leaving the source geodesic (through start, along\n"
      "direction) every `width` of its arc length at `angle` (radians) to it. Returns a dict: curves\n"
      "(list of (faces, barycentric)), source, stations, spacing (per neighbour pair: s, width, min,\n"
      "max, mean, cv, s_min, s_max, hits), coverage.");

  m.def(
      "evolution_pattern",
      [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& direction, double width, int side,
         double maxLength, int maxCurves, double maxResidual) {
        const SurfacePoint s = toSurfacePoint(mesh, start);
        EvolutionOptions o;
        o.width = width;
        o.side = side;
        o.maxLength = maxLength;
        o.maxCurves = maxCurves;
        o.maxResidual = maxResidual;
        EvolutionPattern ev;
        {
          py::gil_scoped_release nogil;
          ev = evolutionPattern(mesh, s, direction, o);
        }
        py::dict d = patternDict(ev.pattern);
        d["stop_reason"] = ev.stopReason;
        d["residuals"] = vec(ev.residuals);
        return d;
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"), py::arg("side") = 0,
      py::arg("max_length") = std::numeric_limits<double>::infinity(), py::arg("max_curves") = 1000,
      py::arg("max_residual") = 0.1,
      "The evolution method: from the source geodesic, each next geodesic best fits (nlopt BOBYQA,\n"
      "from the Jacobi-field prediction) the points at distance `width` along perpendiculars from\n"
      "the previous one; it stops when the surface is covered or no fit is within max_residual * width.\n"
      "Returns the dict of parallel_transport_pattern plus stop_reason and residuals.");

  m.def(
      "piecewise_evolution_pattern",
      [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& direction, double width,
         double tolerance, double minPieceLength, double alignment, int side, double maxLength, int maxRows) {
        const SurfacePoint s = toSurfacePoint(mesh, start);
        PiecewiseEvolutionOptions o;
        o.evolution.width = width;
        o.evolution.side = side;
        o.evolution.maxLength = maxLength;
        o.evolution.maxCurves = maxRows;
        o.tolerance = tolerance;
        o.minPieceLength = minPieceLength;
        o.alignment = alignment;
        PiecewisePattern pw;
        {
          py::gil_scoped_release nogil;
          pw = piecewiseEvolutionPattern(mesh, s, direction, o);
        }
        py::dict d;
        py::list rows, spacing, breaks, devs;
        for (size_t i = 0; i < pw.rows.size(); ++i) {
          py::list pieces;
          for (const auto& c : pw.rows[i]) pieces.append(surfacePointArrays(c.points));
          rows.append(pieces);
          breaks.append(vec(pw.breakpoints[i]));
          devs.append(vec(pw.deviation[i]));
        }
        for (const auto& sp : pw.spacing) spacing.append(spacingDict(sp));
        d["rows"] = rows;
        d["breakpoints"] = breaks;
        d["deviation"] = devs;
        d["spacing"] = spacing;
        d["coverage"] = pw.coverage;
        d["pieces"] = pw.pieces;
        d["stop_reason"] = pw.stopReason;
        return d;
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"), py::arg("tolerance") = 0.05,
      py::arg("min_piece_length") = 0.0, py::arg("alignment") = 1.0, py::arg("side") = 0,
      py::arg("max_length") = std::numeric_limits<double>::infinity(), py::arg("max_rows") = 1000,
      "The piecewise evolution method: rows of geodesic pieces, each keeping the points at distance\n"
      "`width` from the previous row within tolerance * width; rows split where one geodesic cannot.\n"
      "min_piece_length (0: 3 * width) is aimed at; alignment * width is how far a breakpoint moves to\n"
      "line up with the previous row's. Returns a dict: rows (list of lists of (faces, barycentric)),\n"
      "breakpoints, deviation (per piece, / width), spacing (per row pair), coverage, pieces, stop_reason.");

  m.def(
      "fit_geodesic",
      [](const SurfaceMesh& mesh, const RowMatX3d& points, double maxLength) {
        std::vector<Eigen::Vector3d> pts(points.rows());
        for (Eigen::Index i = 0; i < points.rows(); ++i) pts[i] = points.row(i).transpose();
        GeodesicFit f;
        {
          py::gil_scoped_release nogil;
          f = fitGeodesic(mesh, pts, maxLength);
        }
        py::dict d;
        d["start"] = py::make_tuple(f.start.face, f.start.bary);
        d["direction"] = f.direction;
        d["curve"] = surfacePointArrays(f.curve.points);
        d["rms"] = f.rms;
        return d;
      },
      py::arg("mesh"), py::arg("points"), py::arg("max_length") = std::numeric_limits<double>::infinity(),
      "The geodesic nearest to a curve given by points on the surface (N x 3): a dict with start\n"
      "(face, barycentric), direction, curve (faces, barycentric) and rms distance of the points.");

  m.def(
      "level_set_pattern",
      [](const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, double width, double lambda, double nu,
         const std::string& solver, int maxIterations, double timeLimit, const py::object& progress) {
        const LevelSetOptions o = levelSetOptions(width, lambda, nu, solver, maxIterations, timeLimit, progress);
        LevelSetResult r;
        {
          py::gil_scoped_release nogil;
          r = levelSetPattern(mesh, phi0, o);
        }
        return levelSetDict(r);
      },
      py::arg("mesh"), py::arg("phi0"), py::arg("width"), py::arg("lambda_") = 0.01, py::arg("nu") = 1.0,
      py::arg("solver") = "gauss-newton", py::arg("max_iterations") = 100, py::arg("time_limit") = 0.0,
      py::arg("progress") = py::none(),
      "The level-set method: minimises F = F_k + lambda F_Delta + nu F_w from phi0 (one value per\n"
      "vertex) with 'gauss-newton', 'lbfgs' or 'bobyqa' (the thesis' baseline). progress(fraction)\n"
      "returning False cancels (geopat.Cancelled). Returns a dict: phi, energy and seconds (the trace),\n"
      "initial and final terms, iterations, stop_reason, levels (per level k: its polylines as (faces,\n"
      "barycentric)), level_values, spacing (per neighbour pair), coverage.");

  m.def(
      "distance_field",
      [](const PyHeat& heat, const Eigen::VectorXi& faces, const RowMatX3d& bary, double width) {
        const auto pts = toSurfacePoints(*heat.mesh, faces, bary);
        MeshCurve c{pts};
        py::gil_scoped_release nogil;
        return distanceField(*heat.mesh, *heat.solver, c, width);
      },
      py::arg("heat"), py::arg("faces"), py::arg("barycentric"), py::arg("width"),
      "Signed heat-method distance to a curve on the heat solver's mesh, over width: + on the curve's left.");
  m.def(
      "direction_field",
      [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& d, double width) {
        return directionField(mesh, toSurfacePoint(mesh, start), d, width);
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"),
      "Planes across `direction` through start, over width (levels run along the direction).");
  m.def("random_field", &randomField, py::arg("mesh"), py::arg("width"), py::arg("seed") = 1u,
        "Uniform random values in [0, extent / width) (the thesis' start).");

  m.def(
      "geodesic_web",
      [](const SurfaceMesh& mesh, const std::vector<Eigen::VectorXd>& phi0, double width, double angle,
         double angleWeight, double lambda, double nu, int maxIterations, const py::object& progress) {
        WebOptions o;
        o.levelSet = levelSetOptions(width, lambda, nu, "gauss-newton", maxIterations, 0.0, progress);
        o.families = static_cast<int>(phi0.size());
        o.angle = angle;
        o.angleWeight = angleWeight;
        WebResult w;
        {
          py::gil_scoped_release nogil;
          w = webPattern(mesh, phi0, o);
        }
        py::dict d;
        py::list fams;
        for (size_t i = 0; i < w.fields.levels.size(); ++i) fams.append(familyDict(w.fields, i));
        d["families"] = fams;
        d["phi"] = w.fields.phi;
        d["initial"] = termsDict(w.fields.initial);
        d["final"] = termsDict(w.fields.final);
        d["iterations"] = w.fields.iterations;
        d["stop_reason"] = w.fields.stopReason;
        std::vector<SurfacePoint> pts;
        Eigen::VectorXi fa(w.nodes.size()), fb(w.nodes.size()), la(w.nodes.size()), lb(w.nodes.size());
        Eigen::VectorXd ang(w.nodes.size());
        for (size_t i = 0; i < w.nodes.size(); ++i) {
          pts.push_back(w.nodes[i].point);
          fa[i] = w.nodes[i].familyA, fb[i] = w.nodes[i].familyB;
          la[i] = w.nodes[i].levelA, lb[i] = w.nodes[i].levelB;
          ang[i] = w.nodes[i].angle;
        }
        py::dict nodes;
        nodes["points"] = surfacePointArrays(pts);
        nodes["family_a"] = fa, nodes["family_b"] = fb, nodes["level_a"] = la, nodes["level_b"] = lb;
        nodes["angle"] = ang;
        d["nodes"] = nodes;
        d["mean_angle"] = w.meanAngle, d["min_angle"] = w.minAngle, d["max_angle"] = w.maxAngle;
        d["angle_std"] = w.angleStd;
        return d;
      },
      py::arg("mesh"), py::arg("phi0"), py::arg("width"), py::arg("angle") = M_PI / 2, py::arg("angle_weight") = 1.0,
      py::arg("lambda_") = 0.01, py::arg("nu") = 1.0, py::arg("max_iterations") = 100, py::arg("progress") = py::none(),
      "A geodesic web: 2 or 3 fields (phi0, one value per vertex each) optimised together with the\n"
      "angle term for crossing angle `angle` (radians). Returns families (each as level_set_pattern's\n"
      "levels, level_values, spacing, coverage), phi, terms, nodes (points, family_a/b, level_a/b,\n"
      "angle) and the crossing angles' mean, min, max and std.");

  m.def(
      "segmented_level_set",
      [](const SurfaceMesh& mesh, const Eigen::Vector3d& direction, double width, double tolerance,
         double residualTolerance, double lambda, double nu, int maxIterations, const py::object& progress) {
        VectorFieldOptions vo;
        vo.progress = progressOf(progress);
        SegmentationOptions so;
        so.width = width;
        so.tolerance = tolerance;
        so.residualTolerance = residualTolerance;
        const LevelSetOptions lo = levelSetOptions(width, lambda, nu, "gauss-newton", maxIterations, 0.0, py::none());
        SegmentedLevelSet r;
        {
          py::gil_scoped_release nogil;
          r = segmentedLevelSet(mesh, direction, vo, so, lo);
        }
        const GeodesicVectorField& field = r.field;
        const Segmentation& seg = r.segmentation;
        const std::vector<PatchPattern>& pats = r.patches;
        py::dict d;
        d["vectors"] = RowMatX3d(field.vectors);
        d["spread"] = field.spread;
        d["field_residual"] = py::make_tuple(field.initialResidual, field.finalResidual);
        d["patch"] = seg.patch;
        d["patch_count"] = seg.count;
        d["singularities"] = seg.singularities;
        py::list patches;
        for (const PatchPattern& p : pats) {
          py::dict pd = levelSetDict(p.pattern, p.faces);
          pd["faces"] = p.faces;
          patches.append(pd);
        }
        d["patches"] = patches;
        return d;
      },
      py::arg("mesh"), py::arg("direction"), py::arg("width"), py::arg("tolerance") = 0.05,
      py::arg("residual_tolerance") = 0.05, py::arg("lambda_") = 0.01, py::arg("nu") = 1.0,
      py::arg("max_iterations") = 100, py::arg("progress") = py::none(),
      "Geodesic vector field from `direction` (projected on every face), segmentation where one family\n"
      "no longer fits (spacing drift over one width above tolerance, residual above residual_tolerance\n"
      "radians, singularities), and a level-set pattern per patch started from the integrated field.\n"
      "Returns vectors, spread, field_residual (initial, final), patch (per face), patch_count,\n"
      "singularities, patches (each level_set_pattern's dict, faces in the whole mesh, plus faces).");
}

}  // namespace geopat::bind
