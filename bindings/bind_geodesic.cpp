// Python bindings: straightest and shortest geodesics, heat distance, transport, Darboux frames, Jacobi fields.
#include "conversions.h"

namespace geopat::bind {

namespace {

// The results of the geodesic tools as read-only classes.
void bindGeodesicResults(py::module_& m) {
  py::class_<ShortestPathResult> sp(m, "ShortestPath", "A locally shortest geodesic between two surface points.");
  field(sp, "points", &ShortestPathResult::points, "polyline: start, every edge crossing and vertex corner, end");
  field(sp, "surface_points", &ShortestPathResult::surfacePoints, "(faces, barycentric) of every point");
  sp.def_property_readonly(
        "faces", [](const ShortestPathResult& r) { return facesOf(r.surfacePoints); }, "face of each point")
      .def_property_readonly(
          "barycentric", [](const ShortestPathResult& r) { return barycentricOf(r.surfacePoints); },
          "barycentric coordinates of each point");
  field(sp, "vertices", &ShortestPathResult::vertices, "mesh vertex at each point, or -1");
  field(sp, "strip", &ShortestPathResult::faces, "the faces the path runs through, in order");
  sp.def_readonly("length", &ShortestPathResult::length)
      .def_readonly("iterations", &ShortestPathResult::iterations, "rerouting rounds used");

  py::class_<DarbouxFrame> fr(m, "DarbouxFrame", "The Darboux frame along a curve on the surface.");
  field(fr, "s", &DarbouxFrame::s, "arc length");
  field(fr, "points", &DarbouxFrame::points, "curve points (on the exact surface if exact)");
  field(fr, "T", &DarbouxFrame::T, "unit tangent");
  field(fr, "n", &DarbouxFrame::n, "surface normal");
  field(fr, "u", &DarbouxFrame::u, "n x T");
  field(fr, "geodesic_curvature", &DarbouxFrame::geodesicCurvature, "positive: turning towards u");
  field(fr, "normal_curvature", &DarbouxFrame::normalCurvature, "positive on a sphere with outward normals");
  field(fr, "geodesic_torsion", &DarbouxFrame::geodesicTorsion, "zero along lines of curvature");

  py::class_<JacobiField> jf(m, "JacobiField", "Jacobi fields along a geodesic and their fit to a target width.");
  field(jf, "s", &JacobiField::s, "arc length");
  field(jf, "K", &JacobiField::K, "Gaussian curvature");
  field(jf, "w1", &JacobiField::w1, "w(0) = 1, w'(0) = 0");
  field(jf, "w2", &JacobiField::w2, "w(0) = 0, w'(0) = 1");
  jf.def_readonly("a", &JacobiField::a).def_readonly("b", &JacobiField::b);
  field(jf, "fit", &JacobiField::fit, "a w1 + b w2 (empty without a target)");
  jf.def_readonly("rms_error", &JacobiField::rmsError);
}

}  // namespace

void bindGeodesic(py::module_& m) {
  bindGeodesicResults(m);
  // the defaults of the arguments: the core's option structs
  const TraceOptions tr0;
  const HeatDistanceOptions heat0;
  const DarbouxOptions fr0;
  py::class_<PyTrace>(m, "Trace", "A traced straightest geodesic. Its arrays are read-only views.")
      .def_property_readonly(
          "points",
          [](const py::object& self) {
            const auto& v = traceOf(self).r.points;
            return view<double>(self, v.empty() ? nullptr : v[0].data(), {py::ssize_t(v.size()), 3},
                                {py::ssize_t(sizeof(Eigen::Vector3d)), py::ssize_t(sizeof(double))});
          },
          "N x 3 polyline: start, every edge or vertex crossing, end.")
      .def_property_readonly(
          "faces",
          [](const py::object& self) {
            const auto& v = traceOf(self).r.surfacePoints;
            return view<int>(self, v.empty() ? nullptr : &v[0].face, {py::ssize_t(v.size())},
                             {py::ssize_t(sizeof(SurfacePoint))});
          },
          "Face of each polyline point's surface point.")
      .def_property_readonly(
          "barycentric",
          [](const py::object& self) {
            const auto& v = traceOf(self).r.surfacePoints;
            return view<double>(self, v.empty() ? nullptr : v[0].bary.data(), {py::ssize_t(v.size()), 3},
                                {py::ssize_t(sizeof(SurfacePoint)), py::ssize_t(sizeof(double))});
          },
          "N x 3 barycentric coordinates in those faces.")
      .def_property_readonly(
          "vertices",
          [](const py::object& self) {
            const auto& v = traceOf(self).r.vertices;
            return view<int>(self, v.data(), {py::ssize_t(v.size())}, {py::ssize_t(sizeof(int))});
          },
          "Mesh vertex passed at each point, or -1.")
      .def_property_readonly(
          "length", [](const PyTrace& t) { return t.r.length; }, "Arc length traced.")
      .def_property_readonly(
          "final_face", [](const PyTrace& t) { return t.r.finalPoint.face; }, "Face of the end point.")
      .def_property_readonly(
          "final_barycentric", [](const PyTrace& t) { return Eigen::Vector3d(t.r.finalPoint.bary); },
          "Barycentric coordinates of the end point in final_face.")
      .def_property_readonly(
          "final_direction", [](const PyTrace& t) { return Eigen::Vector3d(t.r.finalDirection); },
          "Unit tangent at the end.")
      .def_property_readonly(
          "stop", [](const PyTrace& t) { return std::string(toString(t.r.stop)); },
          "'length', 'boundary' or 'step_limit'.")
      .def_property_readonly(
          "crossings", [](const PyTrace& t) { return t.r.crossings; }, "Number of edges and vertices crossed.")
      .def("__repr__", [](const PyTrace& t) {
        return "<geopat.Trace " + std::to_string(t.r.points.size()) + " points, length " + std::to_string(t.r.length) +
               ", stop " + toString(t.r.stop) + ">";
      });

  m.def(
      "trace_geodesic",
      [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& direction, double length,
         long maxSteps, double vertexTolerance, bool stopWhenClosed) {
        const SurfacePoint s = toSurfacePoint(mesh, start);
        TraceOptions o = traceOptions(length, maxSteps, vertexTolerance);
        o.stopWhenClosed = stopWhenClosed;
        PyTrace t;
        {
          py::gil_scoped_release nogil;
          t.r = traceGeodesic(mesh, s, direction, o);
        }
        return t;
      },
      py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("length") = tr0.length,
      py::arg("max_steps") = tr0.maxSteps, py::arg("vertex_tolerance") = tr0.vertexTolerance,
      py::arg("stop_when_closed") = tr0.stopWhenClosed,
      "Traces a straightest geodesic (Polthier and Schmies 1998).\n\n"
      "start: a 3D point (snapped to the closest surface point) or (face, barycentric).\n"
      "direction: a 3D tangent vector (projected onto the surface). The trace stops at the\n"
      "boundary, at `length`, after `max_steps` face crossings (0: 20 per face, or 8 per mean edge\n"
      "length of `length`, from 100,000 to 2 million) or, with stop_when_closed, where it passes\n"
      "its start again heading\n"
      "the same way (\"closed\"), and says which in `stop`.");

  m.def(
      "trace_geodesics",
      [](const SurfaceMesh& mesh, const Indices& faces, const RowMatX3d& bary, const RowMatX3d& directions,
         double length, long maxSteps, double vertexTolerance, int threads) {
        const auto starts = toSurfacePoints(mesh, faces, bary);
        std::vector<Eigen::Vector3d> dirs(directions.rows());
        for (Eigen::Index i = 0; i < directions.rows(); ++i) dirs[i] = directions.row(i).transpose();
        const TraceOptions o = traceOptions(length, maxSteps, vertexTolerance);
        std::vector<TraceResult> rs;
        {
          py::gil_scoped_release nogil;
          rs = traceGeodesics(mesh, starts, dirs, o, threads);
        }
        py::list out(rs.size());
        for (size_t i = 0; i < rs.size(); ++i) out[i] = py::cast(PyTrace{std::move(rs[i])});
        return out;
      },
      py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("directions"), py::arg("length") = tr0.length,
      py::arg("max_steps") = tr0.maxSteps, py::arg("vertex_tolerance") = tr0.vertexTolerance, py::arg("threads") = 0,
      "Many traces at once on `threads` threads (0: all cores), without the GIL.");

  py::class_<PyShortestPaths>(
      m, "ShortestPathSolver",
      "Locally shortest geodesics between surface points on one mesh (the search graph is built once).\n\n"
      "A Dijkstra path on the mesh edges and the unfolded diagonals of adjacent faces gives a strip of\n"
      "faces; the funnel algorithm straightens the path inside the unfolded strip; wherever it bends\n"
      "around an interior vertex whose other side spans less than pi, the strip is rerouted, until\n"
      "the path is straight across every edge and bends only at saddle or boundary vertices.")
      .def(py::init([](std::shared_ptr<SurfaceMesh> mesh) {
             const SurfaceMesh& m = requireMesh(mesh, "ShortestPathSolver");
             auto p = std::make_unique<PyShortestPaths>(PyShortestPaths{mesh, nullptr});
             py::gil_scoped_release nogil;
             p->solver = std::make_unique<ShortestPathSolver>(m);
             return p.release();
           }),
           py::arg("mesh"))
      .def(
          "solve",
          [](const PyShortestPaths& s, const py::object& a, const py::object& b) {
            const SurfacePoint pa = toSurfacePoint(*s.mesh, a, "a"), pb = toSurfacePoint(*s.mesh, b, "b");
            ShortestPathResult r;
            {
              py::gil_scoped_release nogil;
              r = s.solver->solve(pa, pb);
            }
            return r;
          },
          py::arg("a"), py::arg("b"),
          "The shortest geodesic between two surface points, each a 3D point (snapped to the closest\n"
          "surface point) or (face, barycentric): a ShortestPath.");

  py::class_<PyHeat>(m, "HeatDistanceSolver",
                     "Geodesic distance by the heat method, factorised once and reused for every query.")
      .def(py::init([](std::shared_ptr<SurfaceMesh> mesh, double timeFactor, bool intrinsicDelaunay,
                       bool averageBoundaryConditions, int refinements, const py::object& progress) {
             requireMesh(mesh, "HeatDistanceSolver");
             HeatDistanceOptions o;
             o.refinements = refinements;
             o.timeFactor = timeFactor;
             o.intrinsicDelaunay = intrinsicDelaunay;
             o.averageBoundaryConditions = averageBoundaryConditions;
             const ProgressCallback cb = progressOf(progress);
             auto p = std::make_unique<PyHeat>(PyHeat{mesh, nullptr});
             py::gil_scoped_release nogil;
             CancelScope scope(cb, "the heat method's factorisation");
             p->solver = std::make_unique<HeatDistanceSolver>(*mesh, o);
             return p.release();
           }),
           py::arg("mesh"), py::arg("time_factor") = heat0.timeFactor,
           py::arg("intrinsic_delaunay") = heat0.intrinsicDelaunay,
           py::arg("average_boundary_conditions") = heat0.averageBoundaryConditions,
           py::arg("refinements") = heat0.refinements, py::arg("progress") = py::none(),
           "time_factor: t = time_factor * h^2 (h the mean edge length); intrinsic_delaunay: build the\n"
           "operators on the intrinsic Delaunay triangulation; average_boundary_conditions: average the\n"
           "Neumann and Dirichlet heat flows on meshes with boundary; refinements: intrinsic midpoint\n"
           "subdivisions before solving (x4 triangles each, same surface; -1: one below 50,000 triangles,\n"
           "none above); progress: None or a callable asked with -1 (no fraction) about every 50 ms,\n"
           "factorisations included, whether to go on; returning False raises geopat.Cancelled.")
      .def(
          "from_vertices",
          [](const PyHeat& s, const std::vector<int>& v) {
            py::gil_scoped_release nogil;
            return s.solver->fromVertices(v);
          },
          py::arg("vertices"), "Distance per vertex from a set of source vertices (inf where unreachable).")
      .def(
          "from_points",
          [](const PyHeat& s, const Indices& faces, const RowMatX3d& bary) {
            const auto pts = toSurfacePoints(*s.mesh, faces, bary);
            py::gil_scoped_release nogil;
            return s.solver->fromPoints(pts);
          },
          py::arg("faces"), py::arg("barycentric"),
          "Distance per vertex from surface points (a point set, or the dense points of a curve).")
      .def_property_readonly(
          "flips", [](const PyHeat& s) { return s.solver->flips(); }, "Edge flips of the intrinsic Delaunay option.");

  m.def(
      "transport",
      [](const SurfaceMesh& mesh, const Indices& faces, const RowMatX3d& bary, const Eigen::Vector3d& v0) {
        const auto pts = toSurfacePoints(mesh, faces, bary);
        TransportResult r;
        {
          py::gil_scoped_release nogil;
          r = transportAlong(mesh, pts, v0);
        }
        return py::make_tuple(rows(r.vectors), r.holonomy, r.closed);
      },
      py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("vector"),
      "Parallel transport of a tangent vector along a path of surface points (consecutive points in\n"
      "one face or in faces sharing an edge or a vertex, as traces and shortest paths give them).\n"
      "Returns (vectors N x 3, holonomy, closed): for a closed path the rotation (radians) once around.");

  m.def(
      "join_with_shortest_paths",
      [](const SurfaceMesh& mesh, const Indices& faces, const RowMatX3d& bary, bool closed) {
        const auto pts = toSurfacePoints(mesh, faces, bary);
        std::vector<SurfacePoint> out;
        {
          py::gil_scoped_release nogil;
          out = joinWithShortestPaths(mesh, pts, closed);
        }
        return surfacePointArrays(out);
      },
      py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("closed") = false,
      "A path through the points with consecutive points joined by shortest geodesics: (faces, barycentric).");

  m.def(
      "gaussian_curvature_at",
      [](const SurfaceMesh& mesh, const Indices& faces, const RowMatX3d& bary) {
        const auto pts = toSurfacePoints(mesh, faces, bary);
        std::vector<double> K;
        {
          py::gil_scoped_release nogil;  // (3 s at 400k triangles of the roof: the window must not stall)
          K = gaussianCurvatureAt(mesh, pts);
        }
        return vec(K);
      },
      py::arg("mesh"), py::arg("faces"), py::arg("barycentric"),
      "Gaussian curvature at surface points: the exact surface's when there is one, else the vertex\n"
      "values interpolated.");

  m.def(
      "darboux_frame",
      [](const SurfaceMesh& mesh, const Indices& faces, const RowMatX3d& bary, bool exact, double spacing) {
        const auto pts = toSurfacePoints(mesh, faces, bary);
        DarbouxOptions o;
        o.exact = exact;
        o.spacing = spacing;
        DarbouxFrame fr;
        {
          py::gil_scoped_release nogil;
          fr = darbouxFrame(mesh, pts, o);
        }
        return fr;
      },
      py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("exact") = fr0.exact,
      py::arg("spacing") = fr0.spacing,
      "The Darboux frame (T, n, u = n x T) of a curve of surface points and its geodesic curvature,\n"
      "normal curvature (positive on a sphere with outward normals) and geodesic torsion, on the exact\n"
      "surface when there is one. spacing > 0 resamples the curve at that arc length first.");

  m.def(
      "jacobi_field",
      [](const SurfaceMesh& mesh, const Indices& faces, const RowMatX3d& bary, const std::vector<double>& target,
         bool exact) {
        const auto pts = toSurfacePoints(mesh, faces, bary);
        JacobiOptions o;
        o.exact = exact;
        JacobiField J;
        {
          py::gil_scoped_release nogil;
          J = jacobiField(mesh, pts, target, o);
        }
        return J;
      },
      py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("target") = std::vector<double>{},
      py::arg("exact") = JacobiOptions{}.exact,
      "Jacobi fields along a geodesic of surface points: w1 (w=1, w'=0), w2 (w=0, w'=1) solving\n"
      "w'' + K w = 0, and for a target width per point the least-squares fit a*w1 + b*w2.");
}

}  // namespace geopat::bind
