// Conversions between the core's types and Python's (numpy arrays, surface points, callbacks) and
// the helpers that bind the core's result structs as read-only classes, shared by every area.
#pragma once
#include <memory>
#include <pybind11/eigen.h>
#include <pybind11/eval.h>
#include <pybind11/functional.h>
#include <limits>
#include <sstream>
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
#include "geopat/mesh/decimate.h"
#include "geopat/mesh/mesh_io.h"
#include "geopat/occ/occ_mesh.h"
#include "geopat/mesh/primitives.h"
#include "geopat/panel/panels.h"
#include "geopat/pattern/border_rows.h"
#include "geopat/pattern/evolution.h"
#include "geopat/pattern/fit_geodesic.h"
#include "geopat/pattern/geodesic_web.h"
#include "geopat/pattern/initial_fields.h"
#include "geopat/pattern/level_set.h"
#include "geopat/pattern/piecewise_evolution.h"
#include "geopat/pattern/parallel_transport.h"
#include "geopat/pattern/vector_field.h"

namespace py = pybind11;

namespace geopat::bind {

using RowMatX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowMatX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

// Index arrays from Python (faces of surface points, a mesh's triangles): any integer dtype, each
// value within the int32 range; a float array is refused instead of truncated (0.7 -> 0), an
// int64 value past 2^31 instead of wrapped to a valid index.
struct Indices : Eigen::VectorXi {
  Indices() = default;
  explicit Indices(Eigen::VectorXi v) : Eigen::VectorXi(std::move(v)) {}
};
struct IndexRows : RowMatX3i {
  IndexRows() = default;
  explicit IndexRows(RowMatX3i v) : RowMatX3i(std::move(v)) {}
};

// The values of an integer array of `columns` columns (0: one dimension), checked as above.
inline std::vector<int> checkedIndices(const py::handle& h, int columns, const char* what) {
  py::array a = py::array::ensure(h);
  if (!a) throw InvalidInput(std::string(what) + " must be an array of integers");
  const bool shaped = columns == 0 ? a.ndim() == 1 : (a.ndim() == 2 && a.shape(1) == columns);
  if (a.size() > 0 && !shaped)
    throw InvalidInput(
        std::string(what) + (columns == 0 ? " must be one-dimensional" : " must have 3 columns") +
        " (got an array of shape " +
        std::string(py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))) + ")");
  if (a.size() == 0) return {};
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw InvalidInput(std::string(what) + " must hold integers (got " + std::string(py::str(a.dtype())) +
                       " values; indices are not rounded)");
  const auto v = py::array_t<long long, py::array::forcecast | py::array::c_style>::ensure(a);
  std::vector<int> out(v.size());
  const long long* data = v.data();
  for (py::ssize_t i = 0; i < v.size(); ++i) {
    if (data[i] < std::numeric_limits<int>::min() || data[i] > std::numeric_limits<int>::max() ||
        (kind == 'u' && data[i] < 0))
      throw InvalidInput(std::string(what) + " holds " + std::to_string(static_cast<unsigned long long>(data[i])) +
                         ", beyond the range of indices");
    out[i] = static_cast<int>(data[i]);
  }
  return out;
}

}  // namespace geopat::bind

namespace pybind11::detail {
template <>
struct type_caster<geopat::bind::Indices> {
  PYBIND11_TYPE_CASTER(geopat::bind::Indices, const_name("numpy.ndarray[int]"));
  bool load(handle src, bool) {
    const std::vector<int> v = geopat::bind::checkedIndices(src, 0, "an index array");
    value = geopat::bind::Indices(Eigen::Map<const Eigen::VectorXi>(v.data(), v.size()));
    return true;
  }
};
template <>
struct type_caster<geopat::bind::IndexRows> {
  PYBIND11_TYPE_CASTER(geopat::bind::IndexRows, const_name("numpy.ndarray[int, M x 3]"));
  bool load(handle src, bool) {
    const std::vector<int> v = geopat::bind::checkedIndices(src, 3, "the triangles' vertex indices");
    using Rows = geopat::bind::RowMatX3i;
    value = geopat::bind::IndexRows(Eigen::Map<const Rows>(v.data(), v.size() / 3, 3));
    return true;
  }
};
}  // namespace pybind11::detail

namespace geopat::bind {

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

// A surface point given as (face, barycentric) or as a 3D point (snapped to the closest surface
// point); `name` is the parameter's, for the message.
inline SurfacePoint toSurfacePoint(const SurfaceMesh& m, const py::object& start, const char* name = "start") {
  const auto refuse = [&] {
    throw InvalidInput(std::string(name) + " must be a 3D point (x, y, z) or a (face, (w0, w1, w2)) tuple (got " +
                       py::repr(start).cast<std::string>().substr(0, 80) + ")");
  };
  const bool pair = (py::isinstance<py::tuple>(start) || py::isinstance<py::list>(start)) && py::len(start) == 2;
  if (pair) {
    auto t = py::reinterpret_borrow<py::sequence>(start);
    if (!PyIndex_Check(t[0].ptr())) refuse();  // a Python or numpy integer, not a float
    SurfacePoint p;
    try {
      p = SurfacePoint{t[0].cast<int>(), t[1].cast<Eigen::Vector3d>()};
    } catch (const py::cast_error&) {
      refuse();
    }
    m.checkSurfacePoint(p, name);
    return p;
  }
  Eigen::Vector3d x;
  try {
    x = start.cast<Eigen::Vector3d>();
  } catch (const py::cast_error&) {
    refuse();
  }
  if (!x.allFinite()) {
    std::ostringstream s;
    s << name << " must be a finite 3D point (got " << x.transpose() << ")";
    throw InvalidInput(s.str());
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

inline Eigen::VectorXi facesOf(const std::vector<SurfacePoint>& pts) {
  Eigen::VectorXi faces(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) faces[i] = pts[i].face;
  return faces;
}

inline RowMatX3d barycentricOf(const std::vector<SurfacePoint>& pts) {
  RowMatX3d bary(pts.size(), 3);
  for (size_t i = 0; i < pts.size(); ++i) bary.row(i) = pts[i].bary.transpose();
  return bary;
}

inline py::tuple surfacePointArrays(const std::vector<SurfacePoint>& pts) {
  return py::make_tuple(facesOf(pts), barycentricOf(pts));
}

inline std::vector<Eigen::Vector3d> points3(const RowMatX3d& m) {
  std::vector<Eigen::Vector3d> v(m.rows());
  for (Eigen::Index i = 0; i < m.rows(); ++i) v[i] = m.row(i).transpose();
  return v;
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

inline TraceOptions traceOptions(double length, long maxSteps, double vertexTolerance) {
  TraceOptions o;
  o.length = length;
  o.maxSteps = maxSteps;
  o.vertexTolerance = vertexTolerance;
  return o;
}

// A Python progress callable (fraction -> bool: True goes on, False cancels) as a core callback;
// any other return value (None included) is an error, so that a callback that forgot its return
// neither cancels nor is taken for a yes.
inline ProgressCallback progressOf(const py::object& fn) {
  if (fn.is_none()) return {};
  if (!PyCallable_Check(fn.ptr()))
    throw InvalidInput("progress must be a callable taking the fraction done and returning True (go on) or False "
                       "(cancel), or None; got " + py::repr(fn).cast<std::string>().substr(0, 80));
  // the callable behind a shared pointer whose deleter takes the GIL: the callback is copied and
  // dropped by the core on threads without the GIL (a CancelScope, progressWithin), and a
  // py::object's reference count may only change under it
  std::shared_ptr<py::object> callable(new py::object(fn), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return [callable](double x) {
    py::gil_scoped_acquire gil;
    const py::object r = (*callable)(x);
    if (!py::isinstance<py::bool_>(r))
      throw InvalidInput("progress must return True (go on) or False (cancel); it returned " +
                         std::string(py::repr(r)) + ": return True to go on");
    return r.cast<bool>();
  };
}

inline LevelSetSolver solverOf(const std::string& name) {
  if (name == "gauss-newton") return LevelSetSolver::GaussNewton;
  if (name == "lbfgs") return LevelSetSolver::LBFGS;
  if (name == "bobyqa") return LevelSetSolver::BOBYQA;
  throw InvalidInput("solver must be 'gauss-newton', 'lbfgs' or 'bobyqa', not '" + name + "'");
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

// Curves given as geopat.MeshCurve objects or (faces, barycentric) pairs, checked on the mesh.
inline std::vector<MeshCurve> curvesOf(const SurfaceMesh& mesh, const py::list& curves) {
  std::vector<MeshCurve> out;
  for (const auto& c : curves) {
    if (py::isinstance<MeshCurve>(c)) {
      const MeshCurve& mc = c.cast<const MeshCurve&>();
      for (const SurfacePoint& p : mc.points) mesh.checkSurfacePoint(p, "curve point");
      out.push_back(mc);
      continue;
    }
    if (!py::isinstance<py::tuple>(c) || py::len(c) != 2)
      throw InvalidInput("each curve must be a geopat.MeshCurve or a (faces, barycentric) pair");
    const auto t = c.cast<py::tuple>();
    out.push_back(MeshCurve{toSurfacePoints(mesh, t[0].cast<Eigen::VectorXi>(), t[1].cast<RowMatX3d>())});
  }
  return out;
}

inline Eigen::VectorXi ints(const std::vector<int>& v) { return Eigen::Map<const Eigen::VectorXi>(v.data(), v.size()); }

inline Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> rows2(const std::vector<Eigen::Vector2d>& v) {
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> m(v.size(), 2);
  for (size_t i = 0; i < v.size(); ++i) m.row(i) = v[i].transpose();
  return m;
}

// Read-only members of a bound result struct S, each a fresh numpy array (or tuple of arrays):
// field(c, "name", &S::member, "doc") for vectors of doubles, ints, 2D and 3D points and surface points.
template <class S>
void field(py::class_<S>& c, const char* name, std::vector<double> S::*m, const char* doc) {
  c.def_property_readonly(
      name, [m](const S& s) { return vec(s.*m); }, doc);
}
template <class S>
void field(py::class_<S>& c, const char* name, std::vector<int> S::*m, const char* doc) {
  c.def_property_readonly(
      name, [m](const S& s) { return ints(s.*m); }, doc);
}
template <class S>
void field(py::class_<S>& c, const char* name, std::vector<Eigen::Vector3d> S::*m, const char* doc) {
  c.def_property_readonly(
      name, [m](const S& s) { return rows(s.*m); }, doc);
}
template <class S>
void field(py::class_<S>& c, const char* name, std::vector<Eigen::Vector2d> S::*m, const char* doc) {
  c.def_property_readonly(
      name, [m](const S& s) { return rows2(s.*m); }, doc);
}
template <class S>
void field(py::class_<S>& c, const char* name, std::vector<SurfacePoint> S::*m, const char* doc) {
  c.def_property_readonly(
      name, [m](const S& s) { return surfacePointArrays(s.*m); }, doc);
}

// A member struct or list of structs, seen from Python as a part of its owner (no copy; the owner
// stays alive while it is used).
template <class S, class T>
void part(py::class_<S>& c, const char* name, T S::*m, const char* doc) {
  c.def_property_readonly(
      name, [m](const S& s) -> const T& { return s.*m; }, py::return_value_policy::reference_internal, doc);
}
template <class S, class T>
void parts(py::class_<S>& c, const char* name, std::vector<T> S::*m, const char* doc) {
  c.def_property_readonly(
      name,
      [m](const py::object& self) {
        py::list out;
        for (const T& x : self.cast<const S&>().*m)
          out.append(py::cast(&x, py::return_value_policy::reference_internal, self));
        return out;
      },
      doc);
}

inline PanelOptions panelOptions(double width, double minRulingAngle, double spacing, bool trim) {
  PanelOptions o;
  o.trimToBoundary = trim;
  o.width = width;
  o.minRulingAngle = minRulingAngle;
  o.spacing = spacing;
  return o;
}

// pybind11 2.10 (Debian's) hands out raw storage when an object made by a direct cls.__new__(cls)
// is used without its constructor having run (pybind11 issue 6153, fixed after 2.13): a crash.
// Every class of the module gets a __new__ that runs the constructor itself (so cls(...) works
// as before and cls.__new__(cls) raises TypeError unless its arguments construct it) and an
// __init__ that has nothing left to do. Objects the core returns are made without __new__.
inline void guardConstruction(py::module_& m) {
  py::dict scope;
  scope["module"] = m;
  py::exec(R"(
def _guard(cls):
    construct = cls.__init__
    make = cls.__new__

    def __new__(c, *args, **kwargs):
        obj = make(c)
        try:
            construct(obj, *args, **kwargs)  # TypeError when nothing constructs it
        except BaseException:
            del obj  # raw storage: no traceback, debugger or test report may reach it
            raise
        return obj

    def __init__(self, *args, **kwargs):
        pass  # constructed in __new__

    cls.__new__ = staticmethod(__new__)
    cls.__init__ = __init__
    cls.__init__.__doc__ = construct.__doc__

for _name in dir(module):
    _cls = getattr(module, _name)
    if isinstance(_cls, type) and not issubclass(_cls, BaseException) and _cls.__module__ == module.__name__:
        if not hasattr(_cls, "__members__"):  # enums keep their own construction
            _guard(_cls)
)",
           scope);
}

// The bindings of each area (bind_<area>.cpp), called in this order by PYBIND11_MODULE.
void bindMesh(py::module_& m);
void bindGeodesic(py::module_& m);
void bindPattern(py::module_& m);
void bindPanel(py::module_& m);

}  // namespace geopat::bind
