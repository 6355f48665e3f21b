// How the core's sparse factorisations share the machine's cores.
#pragma once
#include <functional>

namespace geopat {

/// While one of these is alive, the OpenMP parallel regions its thread opens run on that thread
/// alone (the thread's max-active-levels 0), then the thread's setting from before is restored.
/// The core opens one around its sparse Cholesky factorisations, on the thread that runs them:
/// Debian's CHOLMOD runs parts of its supernodal assembly in OpenMP teams of a fixed 4 threads
/// (CHOLMOD_OMP_NUM_THREADS) beside OpenBLAS's own threads, and on 2 cores their idle threads
/// spin against each other's work (a vector field at 10k vertices: 1.9-2.2 s with them, 1.4-1.7 s
/// without, the same factors). Other threads, FreeCAD's among them, keep their own setting. A
/// no-op where no OpenMP runtime (libgomp) is loaded.
class SerialOpenMP {
 public:
  SerialOpenMP();
  ~SerialOpenMP();
  SerialOpenMP(const SerialOpenMP&) = delete;
  SerialOpenMP& operator=(const SerialOpenMP&) = delete;

 private:
  int saved_ = -1;  // the thread's setting before, -1 without an OpenMP runtime
};

/// Whether SerialOpenMP acts: yes unless the environment has GEOPAT_CHOLMOD_OPENMP=1 when first
/// asked (for a machine where CHOLMOD's teams pay); `make bench` turns it off for its baseline.
bool serialOpenMP();
void setSerialOpenMP(bool on);

/// The calling thread's OpenMP max-active-levels (-1 where no OpenMP runtime is loaded).
int openMPActiveLevels();

/// While one of these is alive, OpenBLAS runs each call on the thread that makes it (its thread
/// count 1, a process-wide setting), then the count from before is restored when the last of
/// them (nested or on other threads) ends. The core opens one where it runs factorisations side
/// by side on threads of its own (a web's fields): OpenBLAS's pool serves one parallel call at a
/// time, and two CHOLMOD factorisations side by side took 2.5-3.5x as long as one after the
/// other; with OpenBLAS on one thread, 0.40-0.75x (level-set systems of 31k and 100k vertices,
/// 2 cores). A no-op where OpenBLAS is not loaded (the reference BLAS has no threads).
class SerialBlas {
 public:
  SerialBlas();
  ~SerialBlas();
  SerialBlas(const SerialBlas&) = delete;
  SerialBlas& operator=(const SerialBlas&) = delete;
};

/// OpenBLAS's thread count (-1 where OpenBLAS is not loaded).
int blasThreads();

/// Runs work(0) ... work(n - 1), side by side on up to the machine's cores (the first on the
/// calling thread), each thread's OpenMP teams on one thread (SerialOpenMP) and, when more than
/// one runs at once, OpenBLAS's too (SerialBlas). The first exception thrown is rethrown after
/// all have ended.
void runSideBySide(int n, const std::function<void(int)>& work);

/// Whether runSideBySide uses more than the calling thread (yes by default; `make bench` turns
/// it off for its baseline: the same items one after the other, OpenBLAS on its own threads).
bool sideBySide();
void setSideBySide(bool on);

}  // namespace geopat
