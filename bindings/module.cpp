// pybind11 bindings: the only place that knows Python. numpy arrays in and out.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <optional>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "geopat/core/error.h"
#include "geopat/geodesic/darboux.h"
#include "geopat/geodesic/heat_distance.h"
#include "geopat/geodesic/jacobi.h"
#include "geopat/geodesic/shortest_path.h"
#include "geopat/geodesic/trace.h"
#include "geopat/geodesic/transport.h"
#include "geopat/mesh/curvature.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/mesh/occ_mesh.h"
#include "geopat/mesh/primitives.h"
#include "geopat/panel/panels.h"
#include "geopat/pattern/evolution.h"
#include "geopat/pattern/level_set.h"
#include "geopat/pattern/parallel_transport.h"
#include "geopat/pattern/vector_field.h"

namespace py = pybind11;
using namespace geopat;

namespace {

using RowMatX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowMatX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

// A trace owned by Python; its arrays are read-only numpy views of the C++ vectors (no copy).
struct PyTrace {
  TraceResult r;
};

template <class T>
py::array view(const py::object& owner, const T* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

PyTrace& traceOf(const py::object& o) { return o.cast<PyTrace&>(); }

// A start given as (face, barycentric) or as a 3D point (snapped to the closest surface point).
SurfacePoint toSurfacePoint(const SurfaceMesh& m, const py::object& start) {
  if (py::isinstance<py::tuple>(start) && py::len(start) == 2) {
    auto t = start.cast<py::tuple>();
    SurfacePoint p{t[0].cast<int>(), t[1].cast<Eigen::Vector3d>()};
    m.checkSurfacePoint(p, "start");
    return p;
  }
  Eigen::Vector3d x;
  try {
    x = start.cast<Eigen::Vector3d>();
  } catch (const py::cast_error&) {
    throw InvalidInput("start must be a 3D point or a (face, (w0, w1, w2)) tuple");
  }
  return m.closestPoint(x);
}

std::vector<SurfacePoint> toSurfacePoints(const SurfaceMesh& m, const Eigen::VectorXi& faces, const RowMatX3d& bary) {
  if (faces.size() != bary.rows())
    throw InvalidInput("faces and barycentric coordinates must have the same length");
  std::vector<SurfacePoint> pts(faces.size());
  for (Eigen::Index i = 0; i < faces.size(); ++i) {
    pts[i] = SurfacePoint{faces[i], bary.row(i).transpose()};
    m.checkSurfacePoint(pts[i], "surface point");
  }
  return pts;
}

py::tuple surfacePointArrays(const std::vector<SurfacePoint>& pts) {
  Eigen::VectorXi faces(pts.size());
  RowMatX3d bary(pts.size(), 3);
  for (size_t i = 0; i < pts.size(); ++i) {
    faces[i] = pts[i].face;
    bary.row(i) = pts[i].bary.transpose();
  }
  return py::make_tuple(faces, bary);
}

RowMatX3d rows(const std::vector<Eigen::Vector3d>& v) {
  RowMatX3d m(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) m.row(i) = v[i].transpose();
  return m;
}

// Solvers that keep the mesh they were built on alive.
struct PyShortestPaths {
  std::shared_ptr<SurfaceMesh> mesh;
  std::unique_ptr<ShortestPathSolver> solver;
};
struct PyHeat {
  std::shared_ptr<SurfaceMesh> mesh;
  std::unique_ptr<HeatDistanceSolver> solver;
};

Eigen::VectorXd vec(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()); }

py::dict spacingDict(const SpacingProfile& p) {
  py::dict d;
  d["s"] = vec(p.s);
  d["width"] = vec(p.width);
  d["hits"] = p.hits;
  d["min"] = p.min;
  d["max"] = p.max;
  d["mean"] = p.mean;
  d["cv"] = p.cv;
  d["s_min"] = p.sMin;
  d["s_max"] = p.sMax;
  return d;
}

py::dict patternDict(const Pattern& pat) {
  py::dict d;
  py::list curves, spacing;
  for (const auto& c : pat.curves) curves.append(surfacePointArrays(c.points));
  for (const auto& sp : pat.spacing) spacing.append(spacingDict(sp));
  d["curves"] = curves;
  d["source"] = surfacePointArrays(pat.source.points);
  d["spacing"] = spacing;
  d["stations"] = vec(pat.stations);
  d["coverage"] = pat.coverage;
  return d;
}

TraceOptions traceOptions(double length, long maxSteps, double vertexTolerance) {
  TraceOptions o;
  o.length = length;
  o.maxSteps = maxSteps;
  o.vertexTolerance = vertexTolerance;
  return o;
}

// A Python progress callable (fraction -> bool, False cancels) as a core callback.
ProgressCallback progressOf(const py::object& fn) {
  if (fn.is_none()) return {};
  return [fn](double x) {
    py::gil_scoped_acquire gil;
    return fn(x).cast<bool>();
  };
}

LevelSetSolver solverOf(const std::string& name) {
  if (name == "gauss-newton") return LevelSetSolver::GaussNewton;
  if (name == "lbfgs") return LevelSetSolver::LBFGS;
  if (name == "bobyqa") return LevelSetSolver::BOBYQA;
  throw InvalidInput("solver must be 'gauss-newton', 'lbfgs' or 'bobyqa', not '" + name + "'");
}

py::dict termsDict(const LevelSetEnergy::Terms& t) {
  py::dict d;
  d["curvature"] = t.curvature;
  d["regularity"] = t.regularity;
  d["width"] = t.width;
  d["angle"] = t.angle;
  d["total"] = t.total;
  return d;
}

// Level curves as (faces, barycentric) arrays; faceMap (if not empty) renumbers the faces.
py::list levelsList(const std::vector<std::vector<MeshCurve>>& levels, const std::vector<int>& faceMap = {}) {
  py::list out;
  for (const auto& level : levels) {
    py::list pieces;
    for (const MeshCurve& c : level) {
      MeshCurve m = c;
      if (!faceMap.empty())
        for (auto& p : m.points) p.face = faceMap[p.face];
      pieces.append(surfacePointArrays(m.points));
    }
    out.append(pieces);
  }
  return out;
}

// One family of a level-set result (its levels, their values, the spacing between them).
py::dict familyDict(const LevelSetResult& r, size_t i, const std::vector<int>& faceMap = {}) {
  py::dict d;
  d["levels"] = levelsList(r.levels[i], faceMap);
  d["level_values"] = r.levelValues[i];
  py::list spacing;
  for (const auto& sp : r.spacing[i]) spacing.append(spacingDict(sp));
  d["spacing"] = spacing;
  d["coverage"] = r.coverage[i];
  return d;
}

py::dict levelSetDict(const LevelSetResult& r, const std::vector<int>& faceMap = {}) {
  py::dict d = familyDict(r, 0, faceMap);
  d["phi"] = r.phi;
  d["energy"] = vec(r.energy);
  d["seconds"] = vec(r.seconds);
  d["initial"] = termsDict(r.initial);
  d["final"] = termsDict(r.final);
  d["iterations"] = r.iterations;
  d["stop_reason"] = r.stopReason;
  return d;
}

LevelSetOptions levelSetOptions(double width, double lambda, double nu, const std::string& solver, int maxIterations,
                                double timeLimit, const py::object& progress) {
  LevelSetOptions o;
  o.width = width;
  o.lambda = lambda;
  o.nu = nu;
  o.solver = solverOf(solver);
  o.maxIterations = maxIterations;
  o.timeLimit = timeLimit;
  o.progress = progressOf(progress);
  return o;
}

py::dict panelDict(const Panel& p) {
  py::dict d;
  d["s"] = vec(p.s);
  d["centre"] = rows(p.centre);
  d["left"] = rows(p.left);
  d["right"] = rows(p.right);
  d["ruling_angle"] = vec(p.rulingAngle);
  d["capped"] = p.capped;
  d["regression"] = p.regression;
  d["max_twist"] = p.maxTwist;
  d["centre_offset"] = p.centreOffset;
  if (!p.fullLeft.empty()) {
    d["full_left"] = rows(p.fullLeft);
    d["full_right"] = rows(p.fullRight);
  }
  return d;
}

std::vector<Eigen::Vector3d> points3(const RowMatX3d& m) {
  std::vector<Eigen::Vector3d> v(m.rows());
  for (Eigen::Index i = 0; i < m.rows(); ++i) v[i] = m.row(i).transpose();
  return v;
}

Panel panelOf(const py::dict& d) {
  Panel p;
  p.centre = points3(d["centre"].cast<RowMatX3d>());
  p.left = points3(d["left"].cast<RowMatX3d>());
  p.right = points3(d["right"].cast<RowMatX3d>());
  if (p.left.size() != p.centre.size() || p.right.size() != p.centre.size())
    throw InvalidInput("a panel's centre, left and right need the same number of rows");
  if (d.contains("full_left")) {
    p.fullLeft = points3(d["full_left"].cast<RowMatX3d>());
    p.fullRight = points3(d["full_right"].cast<RowMatX3d>());
  }
  if (d.contains("s")) {
    const Eigen::VectorXd s = d["s"].cast<Eigen::VectorXd>();
    p.s.assign(s.data(), s.data() + s.size());
  } else {
    p.s.assign(p.centre.size(), 0.0);
    for (size_t i = 1; i < p.centre.size(); ++i) p.s[i] = p.s[i - 1] + (p.centre[i] - p.centre[i - 1]).norm();
  }
  return p;
}

std::vector<MeshCurve> curvesOf(const SurfaceMesh& mesh, const py::list& curves) {
  std::vector<MeshCurve> out;
  for (const auto& c : curves) {
    const auto t = c.cast<py::tuple>();
    out.push_back(MeshCurve{toSurfacePoints(mesh, t[0].cast<Eigen::VectorXi>(), t[1].cast<RowMatX3d>())});
  }
  return out;
}

PanelOptions panelOptions(double width, double minRulingAngle, double spacing, bool trim) {
  PanelOptions o;
  o.trimToBoundary = trim;
  o.width = width;
  o.minRulingAngle = minRulingAngle;
  o.spacing = spacing;
  return o;
}

}  // namespace

PYBIND11_MODULE(geopat, m) {
  m.doc() = "Geodesic Patterns core: surface meshes, straightest geodesics (C++ with Eigen, OpenMesh, OpenCASCADE).";

  static py::exception<Cancelled> cancelled(m, "Cancelled", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      cancelled(e.what());
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<SurfaceMesh, std::shared_ptr<SurfaceMesh>>(m, "SurfaceMesh",
      "A validated, consistently oriented, manifold triangle mesh.\n\n"
      "Build it from arrays with SurfaceMesh(V, F), from a file with SurfaceMesh.from_file(path), or\n"
      "from an OpenCASCADE face with SurfaceMesh.from_brep(brep_string, ...). Invalid input raises\n"
      "ValueError naming the first offending element.")
      .def(py::init([](const RowMatX3d& V, const RowMatX3i& F) {
             return std::make_shared<SurfaceMesh>(Eigen::MatrixX3d(V), Eigen::MatrixX3i(F));
           }),
           py::arg("V"), py::arg("F"), "Mesh from an N x 3 float array of points and an M x 3 int array of triangles.")
      .def_static("from_file", [](const std::string& path) {
             py::gil_scoped_release nogil;
             return std::make_shared<SurfaceMesh>(readMesh(path));
           }, py::arg("path"), "Reads an .off, .obj or .stl file.")
      .def_static("from_brep", [](const std::string& brep, double maxEdgeLength, double deflection, int faceIndex,
                                  int maxVertices, const std::optional<std::vector<int>>& faces) {
             TessellationOptions o;
             o.maxEdgeLength = maxEdgeLength;
             o.deflection = deflection;
             o.faceIndex = faceIndex;
             o.maxVertices = maxVertices;
             py::gil_scoped_release nogil;
             if (faces) return std::make_shared<SurfaceMesh>(meshFromBrepFaces(brep, *faces, o));
             return std::make_shared<SurfaceMesh>(meshFromBrep(brep, o));
           },
           py::arg("brep"), py::arg("max_edge_length") = 0.0, py::arg("deflection") = 0.0, py::arg("face_index") = 0,
           py::arg("max_vertices") = 2000000, py::arg("faces") = py::none(),
           "Tessellates face `face_index` of a BREP string (shape.exportBrepToString()), or the faces\n"
           "listed in `faces` (0-based; [] for all) joined along the edges they share into one mesh\n"
           "with a chart per face (chart_of).\n\n"
           "max_edge_length: longest triangle edge (0: the diagonal / 50); deflection: largest\n"
           "chord error (0: no limit). Untrimmed faces get an arc-length adapted parameter grid of\n"
           "well-shaped triangles; trimmed faces are meshed by OpenCASCADE's BRepMesh, their boundary\n"
           "refined on the trimming curves, and remeshed. The mesh keeps (u, v) per triangle corner\n"
           "and the exact surface.")
      .def("write", &writeMesh, py::arg("path"), "Writes the mesh as .off, .obj or .stl.")
      .def_property_readonly("n_vertices", &SurfaceMesh::numVertices, "Number of vertices.")
      .def_property_readonly("n_faces", &SurfaceMesh::numFaces, "Number of triangles.")
      .def_property_readonly("n_edges", &SurfaceMesh::numEdges, "Number of edges.")
      .def_property_readonly("n_components", &SurfaceMesh::numComponents, "Number of connected components.")
      .def_property_readonly("vertices", [](const SurfaceMesh& s) { return RowMatX3d(s.vertices()); }, "N x 3 points.")
      .def_property_readonly("faces", [](const SurfaceMesh& s) { return RowMatX3i(s.faces()); }, "M x 3 triangles.")
      .def("face_normals", [](const SurfaceMesh& s) { return RowMatX3d(s.faceNormals()); }, "Unit face normals, M x 3.")
      .def("vertex_normals", [](const SurfaceMesh& s) { return RowMatX3d(s.vertexNormals()); },
           "Angle-weighted unit vertex normals, N x 3.")
      .def("face_areas", &SurfaceMesh::faceAreas, "Triangle areas.")
      .def("vertex_areas", &SurfaceMesh::vertexAreas, "Mixed Voronoi vertex areas.")
      .def("corner_angles", [](const SurfaceMesh& s) { return RowMatX3d(s.cornerAngles()); },
           "M x 3 corner angles (radians).")
      .def("angle_sums", [](const SurfaceMesh& s) { return Eigen::VectorXd(s.angleSums()); },
           "Total angle around each vertex (2*pi at a flat interior vertex).")
      .def("total_area", &SurfaceMesh::totalArea, "Surface area.")
      .def("mean_edge_length", &SurfaceMesh::meanEdgeLength, "Mean length of the edges.")
      .def("boundary_loops", &SurfaceMesh::boundaryLoops, "Boundary loops as vertex lists, surface on their left.")
      .def("is_boundary_vertex", &SurfaceMesh::isBoundaryVertex, py::arg("v"), "True if vertex v lies on the boundary.")
      .def("curvature", [](const SurfaceMesh& s, int passes) {
             CurvatureOptions o;
             o.smoothingPasses = passes;
             CurvatureResult r;
             {
               py::gil_scoped_release nogil;
               r = computeCurvature(s, o);
             }
             py::dict d;
             d["gaussian"] = r.gaussian;
             d["mean"] = r.mean;
             d["k1"] = r.k1;
             d["k2"] = r.k2;
             d["d1"] = RowMatX3d(r.d1);
             d["d2"] = RowMatX3d(r.d2);
             return d;
           },
           py::arg("smoothing_passes") = 0,
           "Vertex curvatures as a dict: gaussian (angle defect / area), mean (cotangent Laplacian),\n"
           "k1 >= k2 and unit directions d1, d2 (least-squares fit of the shape operator).")
      .def("closest_point", [](const SurfaceMesh& s, const Eigen::Vector3d& q) {
             SurfacePoint p = s.closestPoint(q);
             return py::make_tuple(p.face, p.bary);
           }, py::arg("point"), "The closest surface point to a 3D point, as (face, barycentric).")
      .def("point_with_exact_position", [](const SurfaceMesh& s, const Eigen::Vector3d& x) {
             SurfacePoint p;
             {
               py::gil_scoped_release nogil;
               p = s.pointWithExactPosition(x);
             }
             return py::make_tuple(p.face, p.bary);
           }, py::arg("point"),
           "The surface point (face, barycentric) whose exact-surface position is `point` (the inverse\n"
           "of exact_positions); the closest point when the mesh has no exact surface.")
      .def("position", [](const SurfaceMesh& s, int f, const Eigen::Vector3d& w) {
             SurfacePoint p{f, w};
             s.checkSurfacePoint(p, "position");
             return Eigen::Vector3d(s.position(p));
           }, py::arg("face"), py::arg("barycentric"), "3D position of the surface point (face, barycentric).")
      .def_property_readonly("has_parameters", &SurfaceMesh::hasParameters,
                             "True when the mesh was made from a CAD face and keeps (u, v).")
      .def_property_readonly("has_exact_surface", &SurfaceMesh::hasExactSurface,
                             "True when surface points map onto an exact (CAD) surface.")
      .def("vertex_parameters", &SurfaceMesh::vertexParameters, "N x 2 (u, v) per vertex.")
      .def_property_readonly("n_charts", &SurfaceMesh::numCharts,
                             "Number of charts (CAD faces) the parameters belong to; 0 without parameters.")
      .def("chart_of", [](const SurfaceMesh& s, const Eigen::VectorXi& faces) {
             Eigen::VectorXi out(faces.size());
             for (Eigen::Index i = 0; i < faces.size(); ++i) {
               s.checkSurfacePoint(SurfacePoint{faces[i], Eigen::Vector3d(1, 0, 0)}, "chart_of");
               out[i] = s.chartOf(faces[i]);
             }
             return out;
           }, py::arg("faces"),
           "The chart (the CAD face, in the order meshed) of each triangle in `faces`: the face\n"
           "whose (u, v) parameters() returns for a point in that triangle.")
      .def("corner_parameters", &SurfaceMesh::cornerParameters, "M x 6 (u, v) per triangle corner.")
      .def("parameters", [](const SurfaceMesh& s, const Eigen::VectorXi& faces, const RowMatX3d& bary) {
             const auto pts = toSurfacePoints(s, faces, bary);
             Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> uv(pts.size(), 2);
             {
               py::gil_scoped_release nogil;
               for (size_t i = 0; i < pts.size(); ++i) uv.row(i) = s.parameters(pts[i]).transpose();
             }
             return uv;
           }, py::arg("faces"), py::arg("barycentric"),
           "(u, v) of surface points, refined by Newton projection onto the exact surface.")
      .def("exact_positions", [](const SurfaceMesh& s, const Eigen::VectorXi& faces, const RowMatX3d& bary) {
             const auto pts = toSurfacePoints(s, faces, bary);
             RowMatX3d X(pts.size(), 3);
             {
               py::gil_scoped_release nogil;
               for (size_t i = 0; i < pts.size(); ++i) X.row(i) = s.exactPosition(pts[i]).transpose();
             }
             return X;
           }, py::arg("faces"), py::arg("barycentric"),
           "Points on the exact surface for surface points (their mesh positions if there is none).")
      .def("__repr__", [](const SurfaceMesh& s) {
        return "<geopat.SurfaceMesh " + std::to_string(s.numVertices()) + " vertices, " +
               std::to_string(s.numFaces()) + " faces, " + std::to_string(s.numComponents()) + " component(s)>";
      });

  py::class_<PyTrace>(m, "Trace", "A traced straightest geodesic. Its arrays are read-only views.")
      .def_property_readonly("points", [](const py::object& self) {
            const auto& v = traceOf(self).r.points;
            return view<double>(self, v.empty() ? nullptr : v[0].data(), {py::ssize_t(v.size()), 3},
                                {py::ssize_t(sizeof(Eigen::Vector3d)), py::ssize_t(sizeof(double))});
          }, "N x 3 polyline: start, every edge or vertex crossing, end.")
      .def_property_readonly("faces", [](const py::object& self) {
            const auto& v = traceOf(self).r.surfacePoints;
            return view<int>(self, v.empty() ? nullptr : &v[0].face, {py::ssize_t(v.size())},
                             {py::ssize_t(sizeof(SurfacePoint))});
          }, "Face of each polyline point's surface point.")
      .def_property_readonly("barycentric", [](const py::object& self) {
            const auto& v = traceOf(self).r.surfacePoints;
            return view<double>(self, v.empty() ? nullptr : v[0].bary.data(), {py::ssize_t(v.size()), 3},
                                {py::ssize_t(sizeof(SurfacePoint)), py::ssize_t(sizeof(double))});
          }, "N x 3 barycentric coordinates in those faces.")
      .def_property_readonly("vertices", [](const py::object& self) {
            const auto& v = traceOf(self).r.vertices;
            return view<int>(self, v.data(), {py::ssize_t(v.size())}, {py::ssize_t(sizeof(int))});
          }, "Mesh vertex passed at each point, or -1.")
      .def_property_readonly("length", [](const PyTrace& t) { return t.r.length; }, "Arc length traced.")
      .def_property_readonly("final_face", [](const PyTrace& t) { return t.r.finalPoint.face; }, "Face of the end point.")
      .def_property_readonly("final_barycentric", [](const PyTrace& t) { return Eigen::Vector3d(t.r.finalPoint.bary); },
                             "Barycentric coordinates of the end point in final_face.")
      .def_property_readonly("final_direction", [](const PyTrace& t) { return Eigen::Vector3d(t.r.finalDirection); },
                             "Unit tangent at the end.")
      .def_property_readonly("stop", [](const PyTrace& t) { return std::string(toString(t.r.stop)); },
                             "'length', 'boundary' or 'step_limit'.")
      .def_property_readonly("crossings", [](const PyTrace& t) { return t.r.crossings; },
                             "Number of edges and vertices crossed.")
      .def("__repr__", [](const PyTrace& t) {
        return "<geopat.Trace " + std::to_string(t.r.points.size()) + " points, length " + std::to_string(t.r.length) +
               ", stop " + toString(t.r.stop) + ">";
      });

  m.def("trace_geodesic", [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& direction,
                             double length, long maxSteps, double vertexTolerance, bool stopWhenClosed) {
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
        py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("length") = std::numeric_limits<double>::infinity(),
        py::arg("max_steps") = 10000000L, py::arg("vertex_tolerance") = 1e-9, py::arg("stop_when_closed") = false,
        "Traces a straightest geodesic (Polthier and Schmies 1998).\n\n"
        "start: a 3D point (snapped to the closest surface point) or (face, barycentric).\n"
        "direction: a 3D tangent vector (projected onto the surface). The trace stops at the\n"
        "boundary, at `length`, after `max_steps` face crossings or, with stop_when_closed, where\n"
        "it passes its start again heading the same way (\"closed\"), and says which in `stop`.");

  m.def("trace_geodesics", [](const SurfaceMesh& mesh, const Eigen::VectorXi& faces, const RowMatX3d& bary,
                              const RowMatX3d& directions, double length, long maxSteps, double vertexTolerance,
                              int threads) {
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
        py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("directions"),
        py::arg("length") = std::numeric_limits<double>::infinity(), py::arg("max_steps") = 10000000L,
        py::arg("vertex_tolerance") = 1e-9, py::arg("threads") = 0,
        "Many traces at once on `threads` threads (0: all cores), without the GIL.");

  py::class_<PyShortestPaths>(m, "ShortestPathSolver",
      "Locally shortest geodesics between surface points on one mesh (the search graph is built once).\n\n"
      "A Dijkstra path on the mesh edges and the unfolded diagonals of adjacent faces gives a strip of\n"
      "faces; the funnel algorithm straightens the path inside the unfolded strip; wherever it bends\n"
      "around an interior vertex whose other side spans less than pi, the strip is rerouted, until\n"
      "the path is straight across every edge and bends only at saddle or boundary vertices.")
      .def(py::init([](std::shared_ptr<SurfaceMesh> mesh) {
             auto p = new PyShortestPaths{mesh, nullptr};
             py::gil_scoped_release nogil;
             p->solver = std::make_unique<ShortestPathSolver>(*mesh);
             return p;
           }),
           py::arg("mesh"))
      .def("solve", [](const PyShortestPaths& s, const py::object& a, const py::object& b) {
             const SurfacePoint pa = toSurfacePoint(*s.mesh, a), pb = toSurfacePoint(*s.mesh, b);
             ShortestPathResult r;
             {
               py::gil_scoped_release nogil;
               r = s.solver->solve(pa, pb);
             }
             py::dict d;
             d["points"] = rows(r.points);
             auto fbary = surfacePointArrays(r.surfacePoints);
             d["faces"] = fbary[0];
             d["barycentric"] = fbary[1];
             d["vertices"] = Eigen::VectorXi(Eigen::Map<const Eigen::VectorXi>(r.vertices.data(), r.vertices.size()));
             d["strip"] = Eigen::VectorXi(Eigen::Map<const Eigen::VectorXi>(r.faces.data(), r.faces.size()));
             d["length"] = r.length;
             d["iterations"] = r.iterations;
             return d;
           },
           py::arg("a"), py::arg("b"),
           "The shortest geodesic between two surface points, each a 3D point (snapped to the closest\n"
           "surface point) or (face, barycentric), as a dict: points (N x 3), faces,\n"
           "barycentric, vertices (-1 off vertices), strip (faces passed), length, iterations.");

  py::class_<PyHeat>(m, "HeatDistanceSolver",
      "Geodesic distance by the heat method, factorised once and reused for every query.")
      .def(py::init([](std::shared_ptr<SurfaceMesh> mesh, double timeFactor, bool intrinsicDelaunay,
                       bool averageBoundaryConditions, int refinements) {
             HeatDistanceOptions o;
             o.refinements = refinements;
             o.timeFactor = timeFactor;
             o.intrinsicDelaunay = intrinsicDelaunay;
             o.averageBoundaryConditions = averageBoundaryConditions;
             auto p = new PyHeat{mesh, nullptr};
             py::gil_scoped_release nogil;
             p->solver = std::make_unique<HeatDistanceSolver>(*mesh, o);
             return p;
           }),
           py::arg("mesh"), py::arg("time_factor") = 1.0, py::arg("intrinsic_delaunay") = false,
           py::arg("average_boundary_conditions") = true, py::arg("refinements") = 1,
           "time_factor: t = time_factor * h^2 (h the mean edge length); intrinsic_delaunay: build the\n"
           "operators on the intrinsic Delaunay triangulation; average_boundary_conditions: average the\n"
           "Neumann and Dirichlet heat flows on meshes with boundary; refinements: intrinsic midpoint\n"
           "subdivisions before solving (x4 triangles each, same surface).")
      .def("from_vertices", [](const PyHeat& s, const std::vector<int>& v) {
             py::gil_scoped_release nogil;
             return s.solver->fromVertices(v);
           }, py::arg("vertices"), "Distance per vertex from a set of source vertices (inf where unreachable).")
      .def("from_points", [](const PyHeat& s, const Eigen::VectorXi& faces, const RowMatX3d& bary) {
             const auto pts = toSurfacePoints(*s.mesh, faces, bary);
             py::gil_scoped_release nogil;
             return s.solver->fromPoints(pts);
           }, py::arg("faces"), py::arg("barycentric"),
           "Distance per vertex from surface points (a point set, or the dense points of a curve).")
      .def_property_readonly("flips", [](const PyHeat& s) { return s.solver->flips(); },
                             "Edge flips of the intrinsic Delaunay option.");

  m.def("transport", [](const SurfaceMesh& mesh, const Eigen::VectorXi& faces, const RowMatX3d& bary,
                        const Eigen::Vector3d& v0) {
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

  m.def("join_with_shortest_paths", [](const SurfaceMesh& mesh, const Eigen::VectorXi& faces, const RowMatX3d& bary,
                                       bool closed) {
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

  m.def("gaussian_curvature_at", [](const SurfaceMesh& mesh, const Eigen::VectorXi& faces, const RowMatX3d& bary) {
          const auto pts = toSurfacePoints(mesh, faces, bary);
          return vec(gaussianCurvatureAt(mesh, pts));
        },
        py::arg("mesh"), py::arg("faces"), py::arg("barycentric"),
        "Gaussian curvature at surface points: the exact surface's when there is one, else the vertex\n"
        "values interpolated.");

  m.def("darboux_frame", [](const SurfaceMesh& mesh, const Eigen::VectorXi& faces, const RowMatX3d& bary, bool exact,
                            double spacing) {
          const auto pts = toSurfacePoints(mesh, faces, bary);
          DarbouxOptions o;
          o.exact = exact;
          o.spacing = spacing;
          DarbouxFrame fr;
          {
            py::gil_scoped_release nogil;
            fr = darbouxFrame(mesh, pts, o);
          }
          py::dict d;
          d["s"] = vec(fr.s);
          d["points"] = rows(fr.points);
          d["T"] = rows(fr.T);
          d["n"] = rows(fr.n);
          d["u"] = rows(fr.u);
          d["geodesic_curvature"] = vec(fr.geodesicCurvature);
          d["normal_curvature"] = vec(fr.normalCurvature);
          d["geodesic_torsion"] = vec(fr.geodesicTorsion);
          return d;
        },
        py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("exact") = true, py::arg("spacing") = 0.0,
        "The Darboux frame (T, n, u = n x T) of a curve of surface points and its geodesic curvature,\n"
        "normal curvature (positive on a sphere with outward normals) and geodesic torsion, on the exact\n"
        "surface when there is one. spacing > 0 resamples the curve at that arc length first.");

  m.def("jacobi_field", [](const SurfaceMesh& mesh, const Eigen::VectorXi& faces, const RowMatX3d& bary,
                           const std::vector<double>& target, bool exact) {
          const auto pts = toSurfacePoints(mesh, faces, bary);
          JacobiOptions o;
          o.exact = exact;
          JacobiField J;
          {
            py::gil_scoped_release nogil;
            J = jacobiField(mesh, pts, target, o);
          }
          py::dict d;
          d["s"] = vec(J.s);
          d["K"] = vec(J.K);
          d["w1"] = vec(J.w1);
          d["w2"] = vec(J.w2);
          d["a"] = J.a;
          d["b"] = J.b;
          d["fit"] = vec(J.fit);
          d["rms_error"] = J.rmsError;
          return d;
        },
        py::arg("mesh"), py::arg("faces"), py::arg("barycentric"), py::arg("target") = std::vector<double>{},
        py::arg("exact") = true,
        "Jacobi fields along a geodesic of surface points: w1 (w=1, w'=0), w2 (w=0, w'=1) solving\n"
        "w'' + K w = 0, and for a target width per point the least-squares fit a*w1 + b*w2.");

  m.def("parallel_transport_pattern", [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& direction,
                                         double width, double angle, double maxLength) {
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

  m.def("evolution_pattern", [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& direction,
                                double width, int side, double maxLength, int maxCurves, double maxResidual) {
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

  m.def("piecewise_evolution_pattern", [](const SurfaceMesh& mesh, const py::object& start,
                                          const Eigen::Vector3d& direction, double width, double tolerance,
                                          double minPieceLength, double alignment, int side, double maxLength,
                                          int maxRows) {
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

  m.def("fit_geodesic", [](const SurfaceMesh& mesh, const RowMatX3d& points, double maxLength) {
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

  m.def("level_set_pattern", [](const SurfaceMesh& mesh, const Eigen::VectorXd& phi0, double width, double lambda,
                                double nu, const std::string& solver, int maxIterations, double timeLimit,
                                const py::object& progress) {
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

  m.def("distance_field", [](const PyHeat& heat, const Eigen::VectorXi& faces, const RowMatX3d& bary, double width) {
          const auto pts = toSurfacePoints(*heat.mesh, faces, bary);
          MeshCurve c{pts};
          py::gil_scoped_release nogil;
          return distanceField(*heat.mesh, *heat.solver, c, width);
        },
        py::arg("heat"), py::arg("faces"), py::arg("barycentric"), py::arg("width"),
        "Signed heat-method distance to a curve on the heat solver's mesh, over width: + on the curve's left.");
  m.def("direction_field", [](const SurfaceMesh& mesh, const py::object& start, const Eigen::Vector3d& d, double width) {
          return directionField(mesh, toSurfacePoint(mesh, start), d, width);
        },
        py::arg("mesh"), py::arg("start"), py::arg("direction"), py::arg("width"),
        "Planes across `direction` through start, over width (levels run along the direction).");
  m.def("random_field", &randomField, py::arg("mesh"), py::arg("width"), py::arg("seed") = 1u,
        "Uniform random values in [0, extent / width) (the thesis' start).");

  m.def("geodesic_web", [](const SurfaceMesh& mesh, const std::vector<Eigen::VectorXd>& phi0, double width, double angle,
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

  m.def("segmented_level_set", [](const SurfaceMesh& mesh, const Eigen::Vector3d& direction, double width,
                                  double tolerance, double residualTolerance, double lambda, double nu,
                                  int maxIterations, const py::object& progress) {
          VectorFieldOptions vo;
          vo.progress = progressOf(progress);
          SegmentationOptions so;
          so.width = width;
          so.tolerance = tolerance;
          so.residualTolerance = residualTolerance;
          const LevelSetOptions lo = levelSetOptions(width, lambda, nu, "gauss-newton", maxIterations, 0.0, py::none());
          GeodesicVectorField field;
          Segmentation seg;
          std::vector<PatchPattern> pats;
          {
            py::gil_scoped_release nogil;
            field = geodesicVectorField(mesh, projectedDirections(mesh, direction), vo);
            seg = segmentSurface(mesh, field, so);
            pats = patchPatterns(mesh, field, seg, lo);
          }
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

  m.def("binormal_panels", [](const SurfaceMesh& mesh, const py::list& curves, double width, double minRulingAngle,
                              double spacing, bool trim) {
          const auto cs = curvesOf(mesh, curves);
          const PanelOptions o = panelOptions(width, minRulingAngle, spacing, trim);
          std::vector<std::vector<Panel>> ps;
          std::vector<Eigen::Vector3d> splits;
          {
            py::gil_scoped_release nogil;
            for (const auto& c : cs) ps.push_back(binormalPanels(mesh, c, o, &splits));
          }
          py::list out;
          for (size_t k = 0; k < ps.size(); ++k)
            for (const auto& p : ps[k]) {
              py::dict d = panelDict(p);
              d["curve"] = static_cast<int>(k);
              out.append(d);
            }
          py::dict res;
          res["panels"] = out;
          res["splits"] = rows(splits);
          return res;
        },
        py::arg("mesh"), py::arg("curves"), py::arg("width"), py::arg("min_ruling_angle") = 20.0 * M_PI / 180,
        py::arg("spacing") = 0.0, py::arg("trim") = false,
        "The binormal method along each curve ((faces, barycentric)), width `width`: a dict with panels (each\n"
        "a dict: s, centre, left, right, ruling_angle, capped, regression, max_twist, centre_offset, curve)\n"
        "and splits (N x 3: centre points of rulings left out, within min_ruling_angle of the tangent).\n"
        "trim: cut the rulings where they leave the surface over its border.");
  m.def("tangent_developable_panels", [](const SurfaceMesh& mesh, const py::list& curves, double width,
                                         double minRulingAngle, double spacing, bool trim) {
          const auto cs = curvesOf(mesh, curves);
          const PanelOptions o = panelOptions(width, minRulingAngle, spacing, trim);
          std::vector<Panel> ps;
          {
            py::gil_scoped_release nogil;
            ps = tangentDevelopablePanels(mesh, cs, o);
          }
          py::list out;
          for (const auto& p : ps) out.append(panelDict(p));
          py::dict res;
          res["panels"] = out;
          res["splits"] = RowMatX3d(0, 3);
          return res;
        },
        py::arg("mesh"), py::arg("curves"), py::arg("width"), py::arg("min_ruling_angle") = 20.0 * M_PI / 180,
        py::arg("spacing") = 0.0, py::arg("trim") = false,
        "Thesis Algorithm 5 on curves traced at width / 2: panels along the even curves trimmed at the odd\n"
        "ones (strips split where near-tangent rulings are dropped). Returns a dict with panels and splits.");
  m.def("unroll_panel", [](const py::dict& panel) {
          const Panel p = panelOf(panel);
          const FlatPanel f = unroll(p);
          py::dict d;
          auto rows2 = [](const std::vector<Eigen::Vector2d>& v) {
            Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> m(v.size(), 2);
            for (size_t i = 0; i < v.size(); ++i) m.row(i) = v[i].transpose();
            return m;
          };
          d["centre"] = rows2(f.centre);
          d["left"] = rows2(f.left);
          d["right"] = rows2(f.right);
          d["length"] = f.length;
          d["centreline_deviation"] = f.centrelineDeviation;
          d["length_error"] = f.lengthError;
          d["min_width"] = f.minWidth;
          d["max_width"] = f.maxWidth;
          d["gaussian_curvature"] = stripGaussianCurvature(p);
          return d;
        },
        py::arg("panel"), "The exact development of a panel dict: centre, left, right (N x 2), length, "
        "centreline_deviation, length_error, min_width, max_width, gaussian_curvature (of the 3D strip).");
  m.def("panel_gap", [](const py::dict& a, const py::dict& b) {
          const PanelGap g = measureGap(panelOf(a), panelOf(b));
          py::dict d;
          d["max_gap"] = g.maxGap;
          d["where"] = g.where;
          d["gap_area"] = g.gapArea;
          d["overlap_area"] = g.overlapArea;
          d["max_overlap"] = g.maxOverlap;
          return d;
        },
        py::arg("a"), py::arg("b"), "Gap and overlap between the facing boundaries of two neighbouring panels.");
  m.def("panel_surface_distance", [](const SurfaceMesh& mesh, const py::dict& panel) {
          const SurfaceDeviation d = distanceToSurface(mesh, panelOf(panel));
          return py::make_tuple(d.max, d.mean, d.where);
        },
        py::arg("mesh"), py::arg("panel"), "(max, mean, where) distance of the panel to the mesh.");

  m.def("brep_face_count", &countBrepFaces, py::arg("brep"), "Number of faces in a BREP string.");
  m.def("make_grid", &makeGrid, py::arg("nx"), py::arg("ny"), py::arg("sx"), py::arg("sy"), "Planar grid mesh.");
  m.def("make_cylinder", &makeCylinder, py::arg("r"), py::arg("h"), py::arg("n"), py::arg("m"), "Open cylinder mesh.");
  m.def("make_cone", &makeCone, py::arg("r0"), py::arg("r1"), py::arg("h"), py::arg("n"), py::arg("m"),
        "Truncated cone mesh.");
  m.def("make_icosphere", &makeIcosphere, py::arg("r"), py::arg("level"), "Subdivided icosahedron on a sphere.");
  m.def("make_torus", &makeTorus, py::arg("R"), py::arg("r"), py::arg("n"), py::arg("m"), "Torus mesh.");
  m.def("make_saddle", &makeSaddle, py::arg("a"), py::arg("c"), py::arg("n"),
        "Hyperbolic paraboloid z = (x^2 - y^2) / (2c) over [-a, a]^2.");
  m.attr("__version__") = "0.1.0";
}
