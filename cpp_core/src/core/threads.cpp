#include "geopat/core/threads.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace geopat {

namespace {

// libgomp's two functions, looked up in the copy already loaded (CHOLMOD's dependency, loaded
// with it in the module's local scope, which RTLD_DEFAULT does not search): the core does not
// link OpenMP itself, and compiling with -fopenmp would also switch on Eigen's own threading.
struct OpenMP {
  using Set = void (*)(int);
  using Get = int (*)();
  Set set = nullptr;
  Get get = nullptr;
  OpenMP() {
    void* lib = dlopen("libgomp.so.1", RTLD_NOW | RTLD_NOLOAD);
    if (!lib) return;
    set = reinterpret_cast<Set>(dlsym(lib, "omp_set_max_active_levels"));
    get = reinterpret_cast<Get>(dlsym(lib, "omp_get_max_active_levels"));
    if (!get) set = nullptr;
    // (the handle is kept: the runtime stays loaded with CHOLMOD anyway)
  }
};

const OpenMP& openMP() {
  static const OpenMP o;
  return o;
}

std::atomic<bool>& serial() {
  static std::atomic<bool> on([] {
    const char* e = std::getenv("GEOPAT_CHOLMOD_OPENMP");
    return !(e && std::strcmp(e, "1") == 0);
  }());
  return on;
}

}  // namespace

bool serialOpenMP() { return serial().load(); }

void setSerialOpenMP(bool on) { serial().store(on); }

SerialOpenMP::SerialOpenMP() {
  const OpenMP& o = openMP();
  if (!o.set || !serialOpenMP()) return;
  saved_ = o.get();
  o.set(0);
}

SerialOpenMP::~SerialOpenMP() {
  if (saved_ >= 0) openMP().set(saved_);
}

int openMPActiveLevels() {
  const OpenMP& o = openMP();
  return o.get ? o.get() : -1;
}

}  // namespace geopat
