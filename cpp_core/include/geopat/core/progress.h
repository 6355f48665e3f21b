// Progress reporting and cancellation for long loops.
#pragma once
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
  ProgressCallback progress_;
  std::string what_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point last_;
  CancelScope* outer_;
};

/// Throws Cancelled when the innermost CancelScope of this thread's callback says stop; a clock
/// read otherwise (call it every few thousand elements of a long loop, or between its phases).
void checkCancelled();

}  // namespace geopat
