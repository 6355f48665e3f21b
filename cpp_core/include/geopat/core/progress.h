// Progress reporting and cancellation for long loops.
#pragma once
#include <algorithm>
#include <chrono>
#include <functional>
#include <string>

namespace geopat {

/// Called with a fraction in [0, 1]; return false to cancel (the core then throws Cancelled).
/// A fraction of -1 says the work reports no fraction (a CancelScope's check): the callback is
/// only asked whether to go on. An empty function reports nothing and never cancels. It may be
/// called from worker threads, but never from two threads at once.
using ProgressCallback = std::function<bool(double fraction)>;

/// Makes work that reports no fraction (a tessellation, a mesh's construction) cancellable:
/// while a scope is alive, checkCancelled() on the same thread asks its callback (with -1, at
/// most every `interval`) and throws Cancelled(what) when it says stop. Scopes nest; an empty
/// callback makes a scope that never cancels.
class CancelScope {
 public:
  CancelScope(ProgressCallback progress, std::string what,
              std::chrono::steady_clock::duration interval = std::chrono::milliseconds(50));
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  friend void checkCancelled();
  friend bool cancellable();
  ProgressCallback progress_;
  std::string what_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point last_;
  CancelScope* outer_;
};

/// Throws Cancelled when the innermost CancelScope of this thread's callback says stop; a clock
/// read otherwise (call it between the phases of long work; in its loops, checkCancelledAt).
void checkCancelled();

/// Whether this thread has a CancelScope with a callback (checkCancelled can throw).
bool cancellable();

/// Runs `work`, which cannot check for Cancel itself (a sparse factorisation), on a thread of its
/// own while this thread waits and calls checkCancelled() (every 20 ms). When that throws, the
/// Cancelled goes on from here at once and `work` runs on to its end in the background: it must
/// own (or share) everything it touches. What `work` throws is rethrown here. Abandoned work is
/// waited for (cancellably) before the next runs, so at most one holds memory in the background,
/// and at exit the process waits for it. Without a CancelScope (cancellable() false), `work` runs
/// on this thread.
void runCancellably(std::function<void()> work);

/// checkCancelled at every 65,536th element i of a loop (0 included).
inline void checkCancelledAt(long long i) {
  if ((i & 0xffff) == 0) checkCancelled();
}

/// `progress` for a step that reports 0..1 itself, mapped to [lo, hi] of the whole (clamped; a
/// negative fraction, work that reports none, is passed on as it is); empty when it is empty.
inline ProgressCallback progressWithin(const ProgressCallback& progress, double lo, double hi) {
  if (!progress) return {};
  return [progress, lo, hi](double f) {
    return progress(f < 0 ? f : lo + (hi - lo) * std::min(f, 1.0));
  };
}

}  // namespace geopat
