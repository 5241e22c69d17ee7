#pragma once
// An exception must not leave an OpenMP region: the runtime calls std::terminate (exit 134, no message).
// ParallelErrors carries one out instead. Every iteration runs its work through run(index, work); the
// exception of the lowest failing index is kept (so the message does not depend on the thread count or the
// schedule), later iterations are skipped once one has failed, and rethrow() after the region throws it.
//
//   ParallelErrors errors;
//   #pragma omp parallel for
//   for (std::int64_t i = 0; i < n; ++i)
//     errors.run(i, [&] { work(i); });
//   errors.rethrow();
#include <atomic>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>

namespace wetdem {

class ParallelErrors {
public:
  template <class Work> void run(std::int64_t index, Work&& work) noexcept {
    if (index > first_.load(std::memory_order_relaxed)) return; // an earlier iteration failed
    try {
      work();
    } catch (...) {
      keep(index, std::current_exception());
    }
  }
  bool failed() const { return first_.load(std::memory_order_relaxed) != none; }
  // Throws the kept exception, if any (call after the region, on one thread).
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

private:
  static constexpr std::int64_t none = std::numeric_limits<std::int64_t>::max();
  void keep(std::int64_t index, std::exception_ptr e) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (index >= first_.load(std::memory_order_relaxed) && error_) return;
    first_.store(index, std::memory_order_relaxed);
    error_ = std::move(e);
  }

  std::atomic<std::int64_t> first_{none};
  std::mutex mutex_;
  std::exception_ptr error_;
};

} // namespace wetdem
