#include "geopat/core/progress.h"

#include "geopat/core/error.h"

namespace geopat {

namespace {
thread_local CancelScope* innermost = nullptr;
}

CancelScope::CancelScope(ProgressCallback progress, std::string what, std::chrono::steady_clock::duration interval)
    : progress_(std::move(progress)),
      what_(std::move(what)),
      interval_(interval),
      last_(std::chrono::steady_clock::now()),
      outer_(innermost) {
  innermost = this;
}

CancelScope::~CancelScope() { innermost = outer_; }

void checkCancelled() {
  CancelScope* s = innermost;
  if (!s || !s->progress_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - s->last_ < s->interval_) return;
  s->last_ = now;
  if (!s->progress_(-1.0)) throw Cancelled(s->what_ + " cancelled");
}

}  // namespace geopat
