#pragma once
// Flush-to-zero and denormals-are-zero on every thread while it works in one task arena, as
// Embree recommends for speed; each thread's previous floating-point mode is restored on exit.

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

namespace pace::trace {

inline void flush_denormals_on_this_thread() noexcept {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

class FlushDenormalsObserver : public tbb::task_scheduler_observer {
 public:
  explicit FlushDenormalsObserver(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) { observe(true); }
  ~FlushDenormalsObserver() override { observe(false); }
  FlushDenormalsObserver(const FlushDenormalsObserver&) = delete;
  FlushDenormalsObserver& operator=(const FlushDenormalsObserver&) = delete;

  void on_scheduler_entry(bool /*is_worker*/) override {
    saved_csr() = _mm_getcsr();
    flush_denormals_on_this_thread();
  }
  void on_scheduler_exit(bool /*is_worker*/) override { _mm_setcsr(saved_csr()); }

 private:
  // The thread's own control register value from before it entered the arena.
  static unsigned& saved_csr() noexcept {
    thread_local unsigned csr = _mm_getcsr();
    return csr;
  }
};

// Restores the calling thread's floating-point mode when it goes out of scope: a thread that
// calls task_arena::execute works in the arena and so gets the observer's mode meanwhile.
class FloatingPointModeGuard {
 public:
  FloatingPointModeGuard() noexcept : saved_(_mm_getcsr()) {}
  ~FloatingPointModeGuard() { _mm_setcsr(saved_); }
  FloatingPointModeGuard(const FloatingPointModeGuard&) = delete;
  FloatingPointModeGuard& operator=(const FloatingPointModeGuard&) = delete;

 private:
  unsigned saved_;
};

}  // namespace pace::trace
