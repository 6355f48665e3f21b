// Python bindings: pattern methods, level sets, vector fields, webs.
#include "conversions.h"

namespace geopat::bind {

// The results of the pattern methods as read-only classes.
void bindPatternResults(py::module_& m) {
  py::enum_<PatternStop>(m, "PatternStop", "Why a pattern method stopped (the evolution methods: per side).")
      .value("not_run", PatternStop::NotRun, "this side was not evolved")
      .value("covered", PatternStop::Covered, "the surface is covered")
      .value("no_fit", PatternStop::NoFit, "no geodesic keeps the next targets within the allowed residual")
      .value("max_curves", PatternStop::MaxCurves, "the limit of curves (rows) to a side was reached")
      .value("converged", PatternStop::Converged, "the energy no longer falls")
      .value("iteration_limit", PatternStop::IterationLimit, "the iterations ran out first")
      .value("time_limit", PatternStop::TimeLimit, "the time limit was reached first");

  py::class_<MeshCurve> curve(m, "MeshCurve",
                              "A curve on a mesh as surface points (faces, barycentric), in the tracers' convention.");
  curve
      .def(py::init([](const Indices& faces, const RowMatX3d& bary) {
             if (faces.size() != bary.rows())
               throw InvalidInput("a MeshCurve's faces and barycentric coordinates need the same length (got " +
                                  std::to_string(faces.size()) + " faces, " + std::to_string(bary.rows()) +
                                  " barycentric rows)");
             MeshCurve c;
             for (Eigen::Index i = 0; i < faces.size(); ++i) {
               const Eigen::Vector3d b = bary.row(i).transpose();
               const std::string what = "MeshCurve point " + std::to_string(i);
               if (faces[i] < 0) throw InvalidInput(what + ": face " + std::to_string(faces[i]) + " must be >= 0");
               checkBarycentric(b, what);
               c.points.push_back({faces[i], b});
             }
             return c;
           }),
           py::arg("faces"), py::arg("barycentric"),
           "A curve from its points' faces and barycentric coordinates (checked on the mesh where it is used).")
      .def_property_readonly(
          "faces", [](const MeshCurve& c) { return facesOf(c.points); }, "face of each point")
      .def_property_readonly(
          "barycentric", [](const MeshCurve& c) { return barycentricOf(c.points); },
          "barycentric coordinates of each point (N x 3)")
      .def("__len__", [](const MeshCurve& c) { return c.points.size(); })
      .def("__repr__",
           [](const MeshCurve& c) { return "<geopat.MeshCurve " + std::to_string(c.points.size()) + " points>"; });

  py::class_<SpacingProfile> sp(m, "SpacingProfile",
                                "The spacing between two neighbouring curves, measured along perpendicular geodesics.");
  field(sp, "s", &SpacingProfile::s, "arc length of the stations along the first curve");
  field(sp, "width", &SpacingProfile::width, "geodesic distance to the second curve at each station (NaN: no hit)");
  sp.def_readonly("hits", &SpacingProfile::hits, "stations whose perpendicular met the second curve")
      .def_readonly("min", &SpacingProfile::min)
      .def_readonly("max", &SpacingProfile::max)
      .def_readonly("mean", &SpacingProfile::mean)
      .def_readonly("cv", &SpacingProfile::cv, "coefficient of variation: standard deviation / mean")
      .def_readonly("s_min", &SpacingProfile::sMin, "where the minimum occurs")
      .def_readonly("s_max", &SpacingProfile::sMax, "where the maximum occurs")
      .def("__repr__", [](const SpacingProfile& p) {
        return "<geopat.SpacingProfile " + std::to_string(p.hits) + " hits, mean " + std::to_string(p.mean) + ">";
      });

  py::class_<Pattern> pat(m, "Pattern", "A family of curves with its source and measured spacing.");
  part(pat, "source", &Pattern::source, "the source geodesic (joined both ways)");
  pat.def_readonly("curves", &Pattern::curves, "the family, ordered across the surface (MeshCurve each)");
  field(pat, "stations", &Pattern::stations, "arc length on the source where each curve starts");
  field(pat, "station_on_curve", &Pattern::stationOnCurve, "arc length on each curve where it meets the source");
  pat.def_readonly("spacing", &Pattern::spacing, "SpacingProfile from curve i to curve i + 1")
      .def_readonly("coverage", &Pattern::coverage, "strip area / surface area, at most 1");

  py::class_<EvolutionPattern> ev(m, "EvolutionPattern", "The evolution method's pattern and why each side stopped.");
  part(ev, "pattern", &EvolutionPattern::pattern, "the curves (a Pattern)");
  ev.def_property_readonly(
        "stop", [](const EvolutionPattern& e) { return py::make_tuple(e.stop[0], e.stop[1]); },
        "(left, right): PatternStop of each side")
      .def_property_readonly(
          "stop_reason", [](const EvolutionPattern& e) { return describeSides(e.stop); },
          "\"left: covered; right: no fit\" and the like");
  field(ev, "residuals", &EvolutionPattern::residuals, "RMS fit deviation / W of each evolved curve");

  py::class_<PiecewisePattern> pw(m, "PiecewisePattern", "Rows of geodesic pieces (the piecewise evolution method).");
  pw.def_readonly("rows", &PiecewisePattern::rows, "per row its pieces (MeshCurve each), the source's row included")
      .def_readonly("breakpoints", &PiecewisePattern::breakpoints, "per row: arc lengths of its junctions")
      .def_readonly("deviation", &PiecewisePattern::deviation, "per row, per piece: largest target distance / W")
      .def_readonly("spacing", &PiecewisePattern::spacing, "SpacingProfile between rows i and i + 1")
      .def_readonly("coverage", &PiecewisePattern::coverage)
      .def_readonly("pieces", &PiecewisePattern::pieces)
      .def_property_readonly(
          "stop", [](const PiecewisePattern& e) { return py::make_tuple(e.stop[0], e.stop[1]); },
          "(left, right): PatternStop of each side")
      .def_property_readonly(
          "stop_reason", [](const PiecewisePattern& e) { return describeSides(e.stop); }, "as for EvolutionPattern");

  py::class_<GeodesicFit> fit(m, "GeodesicFit", "The geodesic nearest to a curve given by points.");
  fit.def_property_readonly(
         "start", [](const GeodesicFit& f) { return py::make_tuple(f.start.face, f.start.bary); },
         "(face, barycentric) of a point of the geodesic near the middle of the points")
      .def_readonly("direction", &GeodesicFit::direction, "its tangent there");
  part(fit, "curve", &GeodesicFit::curve, "the geodesic, traced both ways (a MeshCurve)");
  fit.def_readonly("rms", &GeodesicFit::rms, "root mean square distance of the points to it");

  py::class_<LevelSetEnergy::Terms>(m, "EnergyTerms", "The terms of the level-set energy F.")
      .def_readonly("curvature", &LevelSetEnergy::Terms::curvature, "F_k")
      .def_readonly("regularity", &LevelSetEnergy::Terms::regularity, "F_Delta")
      .def_readonly("width", &LevelSetEnergy::Terms::width, "F_w")
      .def_readonly("angle", &LevelSetEnergy::Terms::angle, "F_angle (webs)")
      .def_readonly("total", &LevelSetEnergy::Terms::total, "F");

  py::class_<LevelSetResult> ls(m, "LevelSetResult",
                                "An optimised level-set field (or a web's fields, stacked) and its levels per family.");
  ls.def_readonly("phi", &LevelSetResult::phi, "the field(s), one value per vertex and family");
  field(ls, "energy", &LevelSetResult::energy, "the best F after each iteration");
  field(ls, "seconds", &LevelSetResult::seconds, "when each entry of energy was reached");
  ls.def_readonly("initial", &LevelSetResult::initial, "EnergyTerms at the start")
      .def_readonly("final", &LevelSetResult::final, "EnergyTerms at the end")
      .def_readonly("iterations", &LevelSetResult::iterations)
      .def_readonly("factorizations", &LevelSetResult::factorizations,
                    "Gauss-Newton: Cholesky factorisations (the other damped solves reuse one by conjugate gradients)")
      .def_readonly("stop", &LevelSetResult::stop, "PatternStop: converged, iteration_limit or time_limit")
      .def_readonly("levels", &LevelSetResult::levels, "per family, per level: its polylines (MeshCurve each)")
      .def_readonly("level_values", &LevelSetResult::levelValues, "per family: the value k of each level")
      .def_readonly("spacing", &LevelSetResult::spacing, "per family: SpacingProfile from each level to the next")
      .def_readonly("coverage", &LevelSetResult::coverage, "per family: strip area / surface area");

  py::class_<WebNode>(m, "WebNode", "Where a level of one family crosses a level of another (a gridshell joint).")
      .def_property_readonly(
          "point", [](const WebNode& n) { return py::make_tuple(n.point.face, n.point.bary); }, "(face, barycentric)")
      .def_readonly("family_a", &WebNode::familyA)
      .def_readonly("family_b", &WebNode::familyB)
      .def_readonly("level_a", &WebNode::levelA)
      .def_readonly("level_b", &WebNode::levelB)
      .def_readonly("angle", &WebNode::angle, "crossing angle, radians in [0, pi/2]");

  py::class_<WebResult> web(m, "WebResult",
                            "A geodesic web: its fields and their levels, the nodes, the crossing angles.");
  part(web, "fields", &WebResult::fields, "the LevelSetResult of every family (levels, spacing per family)");
  web.def_property_readonly(
      "node_points",
      [](const WebResult& w) {
        std::vector<SurfacePoint> pts;
        for (const WebNode& n : w.nodes) pts.push_back(n.point);
        return surfacePointArrays(pts);
      },
      "(faces, barycentric) of every node");
  parts(web, "nodes", &WebResult::nodes, "the WebNode list");
  web.def_readonly("mean_angle", &WebResult::meanAngle, "radians")
      .def_readonly("min_angle", &WebResult::minAngle)
      .def_readonly("max_angle", &WebResult::maxAngle)
      .def_readonly("angle_std", &WebResult::angleStd);

  py::class_<GeodesicVectorField> gvf(m, "GeodesicVectorField",
                                      "A unit vector per face whose integral curves are geodesics.");
  gvf.def_readonly("vectors", &GeodesicVectorField::vectors, "per face (F x 3)")
      .def_readonly("spread", &GeodesicVectorField::spread, "per face: the field's spread across itself")
      .def_readonly("initial_residual", &GeodesicVectorField::initialResidual)
      .def_readonly("final_residual", &GeodesicVectorField::finalResidual)
      .def_readonly("iterations", &GeodesicVectorField::iterations)
      .def_readonly("coarse_iterations", &GeodesicVectorField::coarseIterations,
                    "the iterations of its coarse start (0 without one)");

  py::class_<Segmentation> seg(m, "Segmentation", "The surface cut into patches where one family no longer fits.");
  field(seg, "patch", &Segmentation::patch, "per face, its patch");
  seg.def_readonly("count", &Segmentation::count);
  field(seg, "singularities", &Segmentation::singularities, "vertices");
  seg.def_readonly("cut_edges", &Segmentation::cutEdges);

  py::class_<PatchPattern> pp(m, "PatchPattern", "The level-set pattern of one patch.");
  field(pp, "faces", &PatchPattern::faces, "the patch's faces in the whole mesh");
  part(pp, "pattern", &PatchPattern::pattern, "its LevelSetResult (faces numbered in the patch)");
  pp.def_property_readonly("levels", &levelsInWholeMesh, "its levels with faces numbered in the whole mesh");

  py::class_<SegmentedLevelSet> sls(m, "SegmentedLevelSet", "The segmented level-set method's result.");
  part(sls, "field", &SegmentedLevelSet::field, "the GeodesicVectorField");
  part(sls, "segmentation", &SegmentedLevelSet::segmentation, "the Segmentation");
  parts(sls, "patches", &SegmentedLevelSet::patches, "a PatchPattern per patch");
}

void bindPattern(py::module_& m) {
  bindPatternResults(m);
  // the defaults of the arguments: the core's option structs (one source for each)
  const ParallelTransportOptions pt0;
  const EvolutionOptions ev0;
  const PiecewiseEvolutionOptions pw0;
  const LevelSetOptions ls0;
  const WebOptions web0;
  const SegmentationOptions seg0;
  m.def(
      "border_rows",
      [](const SurfaceMesh& mesh, const py::list& curves, double width, int maxRows) {
        const auto cs = curvesOf(mesh, curves);
        py::gil_scoped_release nogil;
        const BorderRows b = borderRows(mesh, cs, width, maxRows);
        return std::make_pair(b.before, b.after);
      },
      py::arg("mesh"), py::arg("curves"), py::arg("width"), py::arg("max_rows") = 4,
      "The curves of the rows beyond a family's outermost curves (curves ordered across the surface,\n"
      "`width` apart), where the surface reaches further: (rows before the first curve, outermost first;\n"
      "rows after the last, innermost first), MeshCurve each. A row is the geodesic through the end of\n"
      "a perpendicular geodesic `width` long from an outermost curve, along its tangent carried there;\n"
      "where the border is nearer than a width, no row's centre is on the mesh and none is made (give\n"
      "a mesh of the surface continued past its border for those).");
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
        return pat;
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"), py::arg("angle") = pt0.angle,
      py::arg("max_length") = pt0.maxLength,
      "The parallel transport method: geodesics leaving the source geodesic (through start, along\n"
      "direction) every `width` of its arc length at `angle` (radians) to it. Returns a Pattern.");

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
        return ev;
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"), py::arg("side") = ev0.side,
      py::arg("max_length") = ev0.maxLength, py::arg("max_curves") = ev0.maxCurves,
      py::arg("max_residual") = ev0.maxResidual,
      "The evolution method: from the source geodesic, each next geodesic best fits (nlopt BOBYQA,\n"
      "from the Jacobi-field prediction) the points at distance `width` along perpendiculars from\n"
      "the previous one; it stops when the surface is covered or no fit is within max_residual * width.\n"
      "Returns an EvolutionPattern.");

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
        return pw;
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"), py::arg("tolerance") = pw0.tolerance,
      py::arg("min_piece_length") = pw0.minPieceLength, py::arg("alignment") = pw0.alignment,
      py::arg("side") = pw0.evolution.side, py::arg("max_length") = pw0.evolution.maxLength,
      py::arg("max_rows") = pw0.evolution.maxCurves,
      "The piecewise evolution method: rows of geodesic pieces, each keeping the points at distance\n"
      "`width` from the previous row within tolerance * width; rows split where one geodesic cannot.\n"
      "min_piece_length (0: 3 * width) is aimed at; alignment * width is how far a breakpoint moves to\n"
      "line up with the previous row's. Returns a PiecewisePattern.");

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
        return f;
      },
      py::arg("mesh"), py::arg("points"), py::arg("max_length") = std::numeric_limits<double>::infinity(),
      "The geodesic nearest to a curve given by points on the surface (N x 3): a GeodesicFit.");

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
        return r;
      },
      py::arg("mesh"), py::arg("phi0"), py::arg("width"), py::arg("lambda_") = ls0.lambda, py::arg("nu") = ls0.nu,
      py::arg("solver") = "gauss-newton", py::arg("max_iterations") = ls0.maxIterations,
      py::arg("time_limit") = ls0.timeLimit, py::arg("progress") = py::none(),
      "The level-set method: minimises F = F_k + lambda F_Delta + nu F_w from phi0 (one value per\n"
      "vertex) with 'gauss-newton', 'lbfgs' or 'bobyqa' (the thesis' baseline). progress(fraction)\n"
      "returning False cancels (geopat.Cancelled). Returns a LevelSetResult (one family).");

  m.def(
      "distance_field",
      [](const PyHeat& heat, const Indices& faces, const RowMatX3d& bary, double width) {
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
        return w;
      },
      py::arg("mesh"), py::arg("phi0"), py::arg("width"), py::arg("angle") = web0.angle,
      py::arg("angle_weight") = web0.angleWeight, py::arg("lambda_") = ls0.lambda, py::arg("nu") = ls0.nu,
      py::arg("max_iterations") = ls0.maxIterations, py::arg("progress") = py::none(),
      "A geodesic web: 2 or 3 fields (phi0, one value per vertex each) optimised together with the\n"
      "angle term for crossing angle `angle` (radians). Returns a WebResult.");

  m.attr("COARSE_START_ABOVE") = VectorFieldOptions{}.coarseStartAbove;
  m.attr("COARSE_FACTOR") = VectorFieldOptions::coarseFactor;
  m.def(
      "segmented_level_set",
      [](const SurfaceMesh& mesh, const Eigen::Vector3d& direction, double width, double tolerance,
         double residualTolerance, double lambda, double nu, int maxIterations, const py::object& progress,
         const std::shared_ptr<SurfaceMesh>& coarse, int coarseStartAbove) {
        VectorFieldOptions vo;
        vo.coarseStartAbove = coarseStartAbove;
        const ProgressCallback cb = progressOf(progress);
        SegmentationOptions so;
        so.width = width;
        so.tolerance = tolerance;
        so.residualTolerance = residualTolerance;
        const LevelSetOptions lo = levelSetOptions(width, lambda, nu, "gauss-newton", maxIterations, 0.0, py::none());
        SegmentedLevelSet r;
        {
          py::gil_scoped_release nogil;
          r = segmentedLevelSet(mesh, direction, vo, so, lo, cb, coarse.get());
        }
        return r;
      },
      py::arg("mesh"), py::arg("direction"), py::arg("width"), py::arg("tolerance") = seg0.tolerance,
      py::arg("residual_tolerance") = seg0.residualTolerance, py::arg("lambda_") = ls0.lambda, py::arg("nu") = ls0.nu,
      py::arg("max_iterations") = ls0.maxIterations, py::arg("progress") = py::none(),
      py::arg("coarse") = py::none(), py::arg("coarse_start_above") = VectorFieldOptions{}.coarseStartAbove,
      "Geodesic vector field from `direction` (projected on every face), segmentation where one family\n"
      "no longer fits (spacing drift over one width above tolerance, residual above residual_tolerance\n"
      "radians, singularities), and a level-set pattern per patch started from the integrated field.\n"
      "Above `coarse_start_above` faces (COARSE_START_ABOVE, 40,000; 0: never) the field starts from\n"
      "its solution on `coarse`, a coarser mesh of the same surface (a tessellation at 4 times the\n"
      "edge length), or without one on the mesh decimated to a COARSE_FACTOR-th of its vertices.\n"
      "Returns a SegmentedLevelSet.");
}

}  // namespace geopat::bind
