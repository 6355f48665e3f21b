// Conversions between the core's types and Python's (numpy arrays, surface points, callbacks,
// the dicts that results still travel as), shared by the bindings of every area.
#pragma once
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

namespace geopat::bind {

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

inline PyTrace& traceOf(const py::object& o) { return o.cast<PyTrace&>(); }

// A start given as (face, barycentric) or as a 3D point (snapped to the closest surface point).
inline SurfacePoint toSurfacePoint(const SurfaceMesh& m, const py::object& start) {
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

inline std::vector<SurfacePoint> toSurfacePoints(const SurfaceMesh& m, const Eigen::VectorXi& faces,
                                                 const RowMatX3d& bary) {
  if (faces.size() != bary.rows()) throw InvalidInput("faces and barycentric coordinates must have the same length");
  std::vector<SurfacePoint> pts(faces.size());
  for (Eigen::Index i = 0; i < faces.size(); ++i) {
    pts[i] = SurfacePoint{faces[i], bary.row(i).transpose()};
    m.checkSurfacePoint(pts[i], "surface point");
  }
  return pts;
}

inline py::tuple surfacePointArrays(const std::vector<SurfacePoint>& pts) {
  Eigen::VectorXi faces(pts.size());
  RowMatX3d bary(pts.size(), 3);
  for (size_t i = 0; i < pts.size(); ++i) {
    faces[i] = pts[i].face;
    bary.row(i) = pts[i].bary.transpose();
  }
  return py::make_tuple(faces, bary);
}

inline RowMatX3d rows(const std::vector<Eigen::Vector3d>& v) {
  RowMatX3d m(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) m.row(i) = v[i].transpose();
  return m;
}

// Solvers that keep the mesh they were built on alive.
// The mesh a solver is built on: None is refused (a null mesh would be dereferenced).
inline const SurfaceMesh& requireMesh(const std::shared_ptr<SurfaceMesh>& mesh, const char* what) {
  if (!mesh) throw InvalidInput(std::string(what) + ": mesh must be a geopat.SurfaceMesh, got None");
  return *mesh;
}

struct PyShortestPaths {
  std::shared_ptr<SurfaceMesh> mesh;
  std::unique_ptr<ShortestPathSolver> solver;
};
struct PyHeat {
  std::shared_ptr<SurfaceMesh> mesh;
  std::unique_ptr<HeatDistanceSolver> solver;
};

inline Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size());
}

inline py::dict spacingDict(const SpacingProfile& p) {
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

inline py::dict patternDict(const Pattern& pat) {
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

inline TraceOptions traceOptions(double length, long maxSteps, double vertexTolerance) {
  TraceOptions o;
  o.length = length;
  o.maxSteps = maxSteps;
  o.vertexTolerance = vertexTolerance;
  return o;
}

// A Python progress callable (fraction -> bool, False cancels) as a core callback.
inline ProgressCallback progressOf(const py::object& fn) {
  if (fn.is_none()) return {};
  return [fn](double x) {
    py::gil_scoped_acquire gil;
    const py::object r = fn(x);
    if (r.is_none()) return true;  // a callback that only reports
    if (!py::isinstance<py::bool_>(r))
      throw InvalidInput("progress must return True (go on), False (cancel) or None; it returned " +
                         std::string(py::repr(r)));
    return r.cast<bool>();
  };
}

inline LevelSetSolver solverOf(const std::string& name) {
  if (name == "gauss-newton") return LevelSetSolver::GaussNewton;
  if (name == "lbfgs") return LevelSetSolver::LBFGS;
  if (name == "bobyqa") return LevelSetSolver::BOBYQA;
  throw InvalidInput("solver must be 'gauss-newton', 'lbfgs' or 'bobyqa', not '" + name + "'");
}

inline py::dict termsDict(const LevelSetEnergy::Terms& t) {
  py::dict d;
  d["curvature"] = t.curvature;
  d["regularity"] = t.regularity;
  d["width"] = t.width;
  d["angle"] = t.angle;
  d["total"] = t.total;
  return d;
}

// Level curves as (faces, barycentric) arrays; faceMap (if not empty) renumbers the faces.
inline py::list levelsList(const std::vector<std::vector<MeshCurve>>& levels, const std::vector<int>& faceMap = {}) {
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
inline py::dict familyDict(const LevelSetResult& r, size_t i, const std::vector<int>& faceMap = {}) {
  py::dict d;
  d["levels"] = levelsList(r.levels[i], faceMap);
  d["level_values"] = r.levelValues[i];
  py::list spacing;
  for (const auto& sp : r.spacing[i]) spacing.append(spacingDict(sp));
  d["spacing"] = spacing;
  d["coverage"] = r.coverage[i];
  return d;
}

inline py::dict levelSetDict(const LevelSetResult& r, const std::vector<int>& faceMap = {}) {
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

inline LevelSetOptions levelSetOptions(double width, double lambda, double nu, const std::string& solver,
                                       int maxIterations, double timeLimit, const py::object& progress) {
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

inline py::dict panelDict(const Panel& p) {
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

inline std::vector<Eigen::Vector3d> points3(const RowMatX3d& m) {
  std::vector<Eigen::Vector3d> v(m.rows());
  for (Eigen::Index i = 0; i < m.rows(); ++i) v[i] = m.row(i).transpose();
  return v;
}

inline Panel panelOf(const py::dict& d) {
  Panel p;
  p.centre = points3(d["centre"].cast<RowMatX3d>());
  p.left = points3(d["left"].cast<RowMatX3d>());
  p.right = points3(d["right"].cast<RowMatX3d>());
  if (p.left.size() != p.centre.size() || p.right.size() != p.centre.size())
    throw InvalidInput("a panel's centre, left and right need the same number of rows");
  if (d.contains("full_left")) {
    p.fullLeft = points3(d["full_left"].cast<RowMatX3d>());
    p.fullRight = points3(d["full_right"].cast<RowMatX3d>());
    if (p.fullLeft.size() != p.centre.size() || p.fullRight.size() != p.centre.size())
      throw InvalidInput("a panel's full_left and full_right need one row per centre point");
  }
  if (d.contains("s")) {
    const Eigen::VectorXd s = d["s"].cast<Eigen::VectorXd>();
    if (static_cast<size_t>(s.size()) != p.centre.size())
      throw InvalidInput("a panel's s needs one arc length per centre point");
    p.s.assign(s.data(), s.data() + s.size());
  } else {
    p.s.assign(p.centre.size(), 0.0);
    for (size_t i = 1; i < p.centre.size(); ++i) p.s[i] = p.s[i - 1] + (p.centre[i] - p.centre[i - 1]).norm();
  }
  return p;
}

inline std::vector<MeshCurve> curvesOf(const SurfaceMesh& mesh, const py::list& curves) {
  std::vector<MeshCurve> out;
  for (const auto& c : curves) {
    const auto t = c.cast<py::tuple>();
    out.push_back(MeshCurve{toSurfacePoints(mesh, t[0].cast<Eigen::VectorXi>(), t[1].cast<RowMatX3d>())});
  }
  return out;
}

inline PanelOptions panelOptions(double width, double minRulingAngle, double spacing, bool trim) {
  PanelOptions o;
  o.trimToBoundary = trim;
  o.width = width;
  o.minRulingAngle = minRulingAngle;
  o.spacing = spacing;
  return o;
}

// The bindings of each area (bind_<area>.cpp), called in this order by PYBIND11_MODULE.
void bindMesh(py::module_& m);
void bindGeodesic(py::module_& m);
void bindPattern(py::module_& m);
void bindPanel(py::module_& m);

}  // namespace geopat::bind
