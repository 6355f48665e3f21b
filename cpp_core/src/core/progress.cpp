#include "geopat/core/progress.h"

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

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

bool cancellable() { return innermost && innermost->progress_; }

void checkCancelled() {
  CancelScope* s = innermost;
  if (!s || !s->progress_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - s->last_ < s->interval_) return;
  s->last_ = now;
  if (!s->progress_(-1.0)) throw Cancelled(s->what_ + " cancelled");
}

namespace {

// One piece of work on a thread of its own: done is set, under the mutex, as the thread's last act
// on it (the work and what it owned are gone by then).
struct Job {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
};

// Waits for the job, checking for Cancel every 20 ms (checkCancelled throws).
void waitFor(Job& job) {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(job.m);
      if (job.cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return job.done; })) return;
    }
    checkCancelled();
  }
}

// The threads of work abandoned by a Cancel, joined when they are done: by the next
// runCancellably, or at exit (a function-local static: its destructor runs before the shared
// libraries' finalisers, BLAS's among them, which the work may still be using).
struct Abandoned {
  std::mutex m;
  std::vector<std::pair<std::thread, std::shared_ptr<Job>>> threads;
  ~Abandoned() {
    for (auto& [t, job] : threads)
      if (t.joinable()) t.join();
  }
};

Abandoned& abandoned() {
  static Abandoned a;
  return a;
}

}  // namespace

void runCancellably(std::function<void()> work) {
  if (!cancellable()) {
    work();
    return;
  }
  Abandoned& a = abandoned();
  for (;;) {  // abandoned work first: one at a time in the background
    std::shared_ptr<Job> pending;
    {
      std::lock_guard<std::mutex> lock(a.m);
      for (auto it = a.threads.begin(); it != a.threads.end();) {
        bool done;
        {
          std::lock_guard<std::mutex> l(it->second->m);
          done = it->second->done;
        }
        if (done) {
          it->first.join();
          it = a.threads.erase(it);
        } else {
          pending = it->second;
          ++it;
        }
      }
    }
    if (!pending) break;
    waitFor(*pending);
  }
  auto job = std::make_shared<Job>();
  auto task = std::make_shared<std::function<void()>>(std::move(work));
  std::thread thread;
  try {
    thread = std::thread([job, task] {
      try {
        (*task)();
      } catch (...) {
        job->error = std::current_exception();
      }
      *task = nullptr;  // what the work owned is freed before it is reported done
      std::lock_guard<std::mutex> lock(job->m);
      job->done = true;
      job->cv.notify_all();
    });
  } catch (const std::system_error&) {  // no thread to be had: the work on this one
    (*task)();
    return;
  }
  try {
    waitFor(*job);
  } catch (...) {
    std::lock_guard<std::mutex> lock(a.m);
    a.threads.emplace_back(std::move(thread), job);
    throw;
  }
  thread.join();
  if (job->error) std::rethrow_exception(job->error);
}

}  // namespace geopat
