#include "dem/team_barrier.hpp"

namespace wetdem::dem {

namespace {
inline void relax_cpu() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
} // namespace

std::uint32_t TeamBarrier::arrive() {
  const std::uint32_t gen = generation_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == team_) { // the last: release the others
    arrived_.store(0, std::memory_order_relaxed);
    generation_.store(gen + 1, std::memory_order_release);
    generation_.notify_all();
  }
  return gen; // no thread arrives again before the generation has moved on: gen is this round's
}

bool TeamBarrier::wait(std::uint32_t gen, std::chrono::nanoseconds spin) {
  if (generation_.load(std::memory_order_acquire) != gen) return false;
  if (spin.count() > 0) {
    const auto until = std::chrono::steady_clock::now() + spin;
    for (unsigned k = 1;; ++k) {
      if (generation_.load(std::memory_order_acquire) != gen) return false;
      relax_cpu();
      if (k % 64 == 0 && std::chrono::steady_clock::now() > until) break;
    }
  }
  for (std::uint32_t g = gen; g == gen; g = generation_.load(std::memory_order_acquire))
    generation_.wait(gen, std::memory_order_acquire);
  return spin.count() > 0;
}

} // namespace wetdem::dem
