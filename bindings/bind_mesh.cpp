// Python bindings: SurfaceMesh (arrays, files, CAD faces and shells) and the primitive meshes.
#include "conversions.h"

namespace geopat::bind {

void bindMesh(py::module_& m) {
  py::class_<CurvatureResult>(m, "Curvature", "Vertex curvatures of a mesh.")
      .def_readonly("gaussian", &CurvatureResult::gaussian, "angle defect / mixed area")
      .def_readonly("mean", &CurvatureResult::mean, "from the cotangent Laplacian")
      .def_readonly("k1", &CurvatureResult::k1, "principal curvatures, k1 >= k2")
      .def_readonly("k2", &CurvatureResult::k2)
      .def_readonly("d1", &CurvatureResult::d1, "unit principal directions (V x 3)")
      .def_readonly("d2", &CurvatureResult::d2);
  py::class_<SurfaceMesh, std::shared_ptr<SurfaceMesh>>(
      m, "SurfaceMesh",
      "A validated, consistently oriented, manifold triangle mesh.\n\n"
      "Build it from arrays with SurfaceMesh(V, F), from a file with SurfaceMesh.from_file(path), or\n"
      "from an OpenCASCADE face with SurfaceMesh.from_brep(brep_string, ...). Invalid input raises\n"
      "ValueError naming the first offending element.")
      .def(py::init([](const RowMatX3d& V, const IndexRows& F, const py::object& progress) {
             const ProgressCallback cb = progressOf(progress);
             Eigen::MatrixX3d V3(V);
             Eigen::MatrixX3i F3(F);
             py::gil_scoped_release nogil;
             CancelScope scope(cb, "building the mesh");
             return std::make_shared<SurfaceMesh>(V3, F3);
           }),
           py::arg("V"), py::arg("F"), py::arg("progress") = py::none(),
           "Mesh from an N x 3 float array of points and an M x 3 int array of triangles. progress:\n"
           "None or a callable asked with -1 (no fraction) about every 50 ms whether to go on; returning\n"
           "False raises geopat.Cancelled.")
      .def_static(
          "from_file",
          [](const std::string& path) {
            py::gil_scoped_release nogil;
            return std::make_shared<SurfaceMesh>(readMesh(path));
          },
          py::arg("path"), "Reads an .off, .obj or .stl file.")
      .def_static(
          "from_brep",
          [](const std::string& brep, double maxEdgeLength, double deflection, int faceIndex, int maxVertices,
             const std::optional<std::vector<int>>& faces, const py::object& progress) {
            TessellationOptions o;
            o.maxEdgeLength = maxEdgeLength;
            o.deflection = deflection;
            o.faceIndex = faceIndex;
            o.maxVertices = maxVertices;
            const ProgressCallback cb = progressOf(progress);
            py::gil_scoped_release nogil;
            CancelScope scope(cb, "the tessellation");
            if (faces) return std::make_shared<SurfaceMesh>(meshFromBrepFaces(brep, *faces, o));
            return std::make_shared<SurfaceMesh>(meshFromBrep(brep, o));
          },
          py::arg("brep"), py::arg("max_edge_length") = 0.0, py::arg("deflection") = 0.0, py::arg("face_index") = 0,
          py::arg("max_vertices") = TessellationOptions{}.maxVertices, py::arg("faces") = py::none(),
          py::arg("progress") = py::none(),
          "Tessellates face `face_index` of a BREP string (shape.exportBrepToString()), or the faces\n"
          "listed in `faces` (0-based; [] for all) joined along the edges they share into one mesh\n"
          "with a chart per face (chart_of).\n\n"
          "max_edge_length: longest triangle edge (0: the diagonal / 50); deflection: largest\n"
          "chord error (0: no limit). Untrimmed faces get an arc-length adapted parameter grid of\n"
          "well-shaped triangles; trimmed faces are meshed by OpenCASCADE's BRepMesh, their boundary\n"
          "refined on the trimming curves, and remeshed. The mesh keeps (u, v) per triangle corner\n"
          "and the exact surface. progress: None or a callable asked with -1 (no fraction) about every\n"
          "50 ms whether to go on; returning False raises geopat.Cancelled.")
      .def("write", &writeMesh, py::arg("path"), "Writes the mesh as .off, .obj or .stl.")
      .def_property_readonly("n_vertices", &SurfaceMesh::numVertices, "Number of vertices.")
      .def_property_readonly("n_faces", &SurfaceMesh::numFaces, "Number of triangles.")
      .def_property_readonly("n_edges", &SurfaceMesh::numEdges, "Number of edges.")
      .def_property_readonly("n_components", &SurfaceMesh::numComponents, "Number of connected components.")
      .def_property_readonly(
          "vertices", [](const SurfaceMesh& s) { return RowMatX3d(s.vertices()); }, "N x 3 points.")
      .def_property_readonly(
          "faces", [](const SurfaceMesh& s) { return RowMatX3i(s.faces()); }, "M x 3 triangles.")
      .def(
          "face_normals", [](const SurfaceMesh& s) { return RowMatX3d(s.faceNormals()); }, "Unit face normals, M x 3.")
      .def(
          "vertex_normals", [](const SurfaceMesh& s) { return RowMatX3d(s.vertexNormals()); },
          "Angle-weighted unit vertex normals, N x 3.")
      .def("face_areas", &SurfaceMesh::faceAreas, "Triangle areas.")
      .def("vertex_areas", &SurfaceMesh::vertexAreas, "Mixed Voronoi vertex areas.")
      .def(
          "corner_angles", [](const SurfaceMesh& s) { return RowMatX3d(s.cornerAngles()); },
          "M x 3 corner angles (radians).")
      .def(
          "angle_sums", [](const SurfaceMesh& s) { return Eigen::VectorXd(s.angleSums()); },
          "Total angle around each vertex (2*pi at a flat interior vertex).")
      .def("total_area", &SurfaceMesh::totalArea, "Surface area.")
      .def("mean_edge_length", &SurfaceMesh::meanEdgeLength, "Mean length of the edges.")
      .def(
          "decimated",
          [](const SurfaceMesh& s, int vertices, const py::object& progress) {
            const ProgressCallback cb = progressOf(progress);
            py::gil_scoped_release nogil;
            CancelScope scope(cb, "the decimation");
            return std::make_shared<SurfaceMesh>(decimated(s, vertices));
          },
          py::arg("vertices"), py::arg("progress") = py::none(),
          "A coarser mesh of the same surface, of about `vertices` vertices: OpenMesh's quadric\n"
          "decimater, refusing collapses that turn a face's normal by over 45 degrees or make a\n"
          "triangle's aspect ratio pass 10 (it may stop above `vertices`). No exact surface or\n"
          "parameters. About 43 us a collapse (4.0-4.2 s from 100k to 6k vertices). progress: None or a\n"
          "callable asked with -1 about every 1,000 collapses; returning False raises geopat.Cancelled.")
      .def("boundary_loops", &SurfaceMesh::boundaryLoops, "Boundary loops as vertex lists, surface on their left.")
      .def(
          "is_boundary_vertex",
          [](const SurfaceMesh& s, long long v) {
            if (v < 0 || v >= s.numVertices())
              throw InvalidInput("vertex index " + std::to_string(v) + " is out of range: the mesh has " +
                                 std::to_string(s.numVertices()) + " vertices");
            return s.isBoundaryVertex(static_cast<int>(v));
          },
          py::arg("v"), "True if vertex v lies on the boundary.")
      .def(
          "curvature",
          [](const SurfaceMesh& s, int passes) {
            CurvatureOptions o;
            o.smoothingPasses = passes;
            CurvatureResult r;
            {
              py::gil_scoped_release nogil;
              r = computeCurvature(s, o);
            }
            return r;
          },
          py::arg("smoothing_passes") = 0,
          "Vertex curvatures (a Curvature): gaussian (angle defect / area), mean (cotangent Laplacian),\n"
          "k1 >= k2 and unit directions d1, d2 (least-squares fit of the shape operator).")
      .def(
          "closest_point",
          [](const SurfaceMesh& s, const Eigen::Vector3d& q) {
            SurfacePoint p = s.closestPoint(q);
            return py::make_tuple(p.face, p.bary);
          },
          py::arg("point"), "The closest surface point to a 3D point, as (face, barycentric).")
      .def(
          "point_with_exact_position",
          [](const SurfaceMesh& s, const Eigen::Vector3d& x) {
            SurfacePoint p;
            {
              py::gil_scoped_release nogil;
              p = s.pointWithExactPosition(x);
            }
            return py::make_tuple(p.face, p.bary);
          },
          py::arg("point"),
          "The surface point (face, barycentric) whose exact-surface position is `point` (the inverse\n"
          "of exact_positions); the closest point when the mesh has no exact surface.")
      .def(
          "position",
          [](const SurfaceMesh& s, int f, const Eigen::Vector3d& w) {
            SurfacePoint p{f, w};
            s.checkSurfacePoint(p, "position");
            return Eigen::Vector3d(s.position(p));
          },
          py::arg("face"), py::arg("barycentric"), "3D position of the surface point (face, barycentric).")
      .def_property_readonly("has_parameters", &SurfaceMesh::hasParameters,
                             "True when the mesh was made from a CAD face and keeps (u, v).")
      .def_property_readonly("has_exact_surface", &SurfaceMesh::hasExactSurface,
                             "True when surface points map onto an exact (CAD) surface.")
      .def("vertex_parameters", &SurfaceMesh::vertexParameters, "N x 2 (u, v) per vertex.")
      .def_property_readonly("n_charts", &SurfaceMesh::numCharts,
                             "Number of charts (CAD faces) the parameters belong to; 0 without parameters.")
      .def(
          "chart_of",
          [](const SurfaceMesh& s, const Indices& faces) {
            Eigen::VectorXi out(faces.size());
            for (Eigen::Index i = 0; i < faces.size(); ++i) {
              s.checkSurfacePoint(SurfacePoint{faces[i], Eigen::Vector3d(1, 0, 0)}, "chart_of");
              out[i] = s.chartOf(faces[i]);
            }
            return out;
          },
          py::arg("faces"),
          "The chart (the CAD face, in the order meshed) of each triangle in `faces`: the face\n"
          "whose (u, v) parameters() returns for a point in that triangle.")
      .def("corner_parameters", &SurfaceMesh::cornerParameters, "M x 6 (u, v) per triangle corner.")
      .def(
          "parameters",
          [](const SurfaceMesh& s, const Indices& faces, const RowMatX3d& bary) {
            const auto pts = toSurfacePoints(s, faces, bary);
            Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> uv(pts.size(), 2);
            {
              py::gil_scoped_release nogil;
              for (size_t i = 0; i < pts.size(); ++i) uv.row(i) = s.parameters(pts[i]).transpose();
            }
            return uv;
          },
          py::arg("faces"), py::arg("barycentric"),
          "(u, v) of surface points, refined by Newton projection onto the exact surface.")
      .def(
          "exact_positions",
          [](const SurfaceMesh& s, const Indices& faces, const RowMatX3d& bary) {
            const auto pts = toSurfacePoints(s, faces, bary);
            RowMatX3d X(pts.size(), 3);
            {
              py::gil_scoped_release nogil;
              for (size_t i = 0; i < pts.size(); ++i) X.row(i) = s.exactPosition(pts[i]).transpose();
            }
            return X;
          },
          py::arg("faces"), py::arg("barycentric"),
          "Points on the exact surface for surface points (their mesh positions if there is none).")
      .def("__repr__", [](const SurfaceMesh& s) {
        return "<geopat.SurfaceMesh " + std::to_string(s.numVertices()) + " vertices, " + std::to_string(s.numFaces()) +
               " faces, " + std::to_string(s.numComponents()) + " component(s)>";
      });

  m.def("brep_face_count", &countBrepFaces, py::arg("brep"), "Number of faces in a BREP string.");
  m.def(
      "continued_face_brep",
      [](const std::string& brep, double margin, int continuity, int faceIndex) {
        py::gil_scoped_release nogil;
        return continuedFaceBrep(brep, margin, continuity, faceIndex);
      },
      py::arg("brep"), py::arg("margin"), py::arg("continuity") = 1, py::arg("face_index") = 0,
      "Face `face_index` of a BREP string with its B-spline or Bezier surface continued `margin` past\n"
      "its bounds where it does not close (OpenCASCADE's GeomLib::ExtendSurfByLength; continuity 1:\n"
      "along the tangents), as an untrimmed face's BREP string; '' for an analytic surface.");
  m.def("make_grid", &makeGrid, py::arg("nx"), py::arg("ny"), py::arg("sx"), py::arg("sy"), "Planar grid mesh.");
  m.def("make_cylinder", &makeCylinder, py::arg("r"), py::arg("h"), py::arg("n"), py::arg("m"), "Open cylinder mesh.");
  m.def("make_cone", &makeCone, py::arg("r0"), py::arg("r1"), py::arg("h"), py::arg("n"), py::arg("m"),
        "Truncated cone mesh.");
  m.def("make_icosphere", &makeIcosphere, py::arg("r"), py::arg("level"), "Subdivided icosahedron on a sphere.");
  m.def("make_torus", &makeTorus, py::arg("R"), py::arg("r"), py::arg("n"), py::arg("m"), "Torus mesh.");
  m.def("make_saddle", &makeSaddle, py::arg("a"), py::arg("c"), py::arg("n"),
        "Hyperbolic paraboloid z = (x^2 - y^2) / (2c) over [-a, a]^2.");
  m.attr("__version__") = GEOPAT_VERSION;
}

}  // namespace geopat::bind
