#include "geopat/core/threads.h"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace geopat {

namespace {

// A runtime's setter and getter of an int (a thread count, OpenMP's max-active-levels), looked up
// in the copy already loaded: libgomp and OpenBLAS are CHOLMOD's dependencies, loaded with it in
// the module's local scope, which RTLD_DEFAULT does not search. The core links neither itself
// (compiling with -fopenmp would also switch on Eigen's own threading). The handle is kept: the
// library stays loaded with CHOLMOD anyway.
struct SetGet {
  using Set = void (*)(int);
  using Get = int (*)();
  Set set = nullptr;
  Get get = nullptr;
  SetGet(std::initializer_list<const char*> libraries, const char* setter, const char* getter) {
    for (const char* name : libraries) {
      void* lib = dlopen(name, RTLD_NOW | RTLD_NOLOAD);
      if (!lib) continue;
      set = reinterpret_cast<Set>(dlsym(lib, setter));
      get = reinterpret_cast<Get>(dlsym(lib, getter));
      if (!get) set = nullptr;
      return;
    }
  }
};

const SetGet& openMP() {
  static const SetGet o({"libgomp.so.1"}, "omp_set_max_active_levels", "omp_get_max_active_levels");
  return o;
}

std::atomic<bool>& serial() {
  static std::atomic<bool> on([] {
    const char* e = std::getenv("GEOPAT_CHOLMOD_OPENMP");
    return !(e && std::strcmp(e, "1") == 0);
  }());
  return on;
}

// OpenBLAS's thread count (Debian: libopenblas.so.0 under the libblas.so.3 alternative)
const SetGet& openBlas() {
  static const SetGet o({"libopenblas.so.0", "libblas.so.3"}, "openblas_set_num_threads", "openblas_get_num_threads");
  return o;
}

// the SerialBlas guards alive, and OpenBLAS's count before the first of them
std::mutex blasMutex;
int blasGuards = 0, blasSaved = -1;

std::atomic<bool> sideBySideOn{true};

}  // namespace

SerialBlas::SerialBlas() {
  const SetGet& o = openBlas();
  if (!o.set) return;
  const std::lock_guard<std::mutex> lock(blasMutex);
  if (blasGuards++ == 0) {
    blasSaved = o.get();
    if (blasSaved > 1) o.set(1);
  }
}

SerialBlas::~SerialBlas() {
  const SetGet& o = openBlas();
  if (!o.set) return;
  const std::lock_guard<std::mutex> lock(blasMutex);
  if (--blasGuards == 0 && blasSaved > 1) o.set(blasSaved);
}

int blasThreads() {
  const SetGet& o = openBlas();
  return o.get ? o.get() : -1;
}

bool sideBySide() { return sideBySideOn.load(); }

void setSideBySide(bool on) { sideBySideOn.store(on); }

void runSideBySide(int n, const std::function<void(int)>& work) {
  if (n <= 0) return;
  const int cores = sideBySide() ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : 1;
  const int threads = std::min(n, cores);
  std::vector<std::exception_ptr> errors(threads);
  auto share = [&](int t) {
    const SerialOpenMP serial;
    try {
      for (int i = t; i < n; i += threads) work(i);
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  if (threads == 1) {
    share(0);
  } else {
    const SerialBlas blas;
    std::vector<std::thread> others;
    int started = 1;
    try {
      for (; started < threads; ++started) others.emplace_back(share, started);
    } catch (const std::system_error&) {  // (no thread to be had: the rest here)
    }
    share(0);
    for (int t = started; t < threads; ++t) share(t);
    for (std::thread& th : others) th.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

bool serialOpenMP() { return serial().load(); }

void setSerialOpenMP(bool on) { serial().store(on); }

SerialOpenMP::SerialOpenMP() {
  const SetGet& o = openMP();
  if (!o.set || !serialOpenMP()) return;
  saved_ = o.get();
  o.set(0);
}

SerialOpenMP::~SerialOpenMP() {
  if (saved_ >= 0) openMP().set(saved_);
}

int openMPActiveLevels() {
  const SetGet& o = openMP();
  return o.get ? o.get() : -1;
}

}  // namespace geopat
