// How the core's sparse factorisations share the machine's cores.
#pragma once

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

}  // namespace geopat
