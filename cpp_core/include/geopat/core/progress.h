// Progress reporting and cancellation for long loops.
#pragma once
#include <functional>

namespace geopat {

/// Called with a fraction in [0, 1]; return false to cancel (the core then throws Cancelled).
/// An empty function reports nothing and never cancels. It may be called from worker threads,
/// but never from two threads at once.
using ProgressCallback = std::function<bool(double fraction)>;

}  // namespace geopat
