// pybind11 bindings: the only place that knows Python. numpy arrays in and out. The module
// registers the core's errors, then each area's bindings (bind_<area>.cpp).
#include "conversions.h"

PYBIND11_MODULE(geopat, m) {
  using namespace geopat;
  m.doc() = "Geodesic Patterns core: surface meshes, straightest geodesics (C++ with Eigen, OpenMesh, OpenCASCADE).";

  static py::exception<Cancelled> cancelled(m, "Cancelled", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      PyErr_SetString(cancelled.ptr(), e.what());  // (py::exception::operator() is deprecated in 2.12+)
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  bind::bindMesh(m);
  bind::bindGeodesic(m);
  bind::bindPattern(m);
  bind::bindPanel(m);
  bind::guardConstruction(m);
}
