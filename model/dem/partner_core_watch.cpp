#include "dem/partner_core_watch.hpp"

#include <cstdio>
#include <fcntl.h>
#include <unistd.h>

namespace wetdem::dem {

int current_thread_id() {
#if defined(__linux__)
  return static_cast<int>(::gettid());
#else
  return 0;
#endif
}

std::optional<std::int64_t> run_queue_delay_ns(int tid) {
#if defined(__linux__)
  if (tid <= 0) return std::nullopt;
  char path[64];
  std::snprintf(path, sizeof path, "/proc/self/task/%d/schedstat", tid);
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  char text[128];
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (n <= 0) return std::nullopt;
  text[n] = '\0';
  unsigned long long on_cpu = 0, waiting = 0; // "run time, run-queue delay, time slices", in ns
  if (std::sscanf(text, "%llu %llu", &on_cpu, &waiting) != 2) return std::nullopt;
  return static_cast<std::int64_t>(waiting);
#else
  (void)tid;
  return std::nullopt;
#endif
}

PartnerCoreWatch& PartnerCoreWatch::operator=(const PartnerCoreWatch& other) {
  for (Seat& s : seats_) {
    s.tid.store(0, std::memory_order_relaxed);
    s.team = 0;
    s.based = false;
  }
  readable_.store(other.readable(), std::memory_order_relaxed);
  return *this;
}

void PartnerCoreWatch::seat(int seat, int team) {
  if (seat < 0 || seat >= max_team) return;
  Seat& s = seats_[static_cast<std::size_t>(seat)];
  const int tid = current_thread_id();
  if (s.tid.load(std::memory_order_relaxed) != tid || s.team != team) {
    s.tid.store(tid, std::memory_order_relaxed);
    s.team = team;
    s.based = false; // another thread or team: a fresh window
  }
}

std::optional<std::int64_t> PartnerCoreWatch::others_delay(int seat, int team) const {
  std::int64_t sum = 0;
  for (int v = 0; v < std::min(team, max_team); ++v) {
    if (v == seat) continue;
    const std::optional<std::int64_t> d =
        run_queue_delay_ns(seats_[static_cast<std::size_t>(v)].tid.load(std::memory_order_relaxed));
    if (!d) return std::nullopt;
    sum += *d;
  }
  return sum;
}

bool PartnerCoreWatch::lacks_core(int seat) {
  if (seat < 0 || seat >= max_team || !readable()) return false;
  Seat& s = seats_[static_cast<std::size_t>(seat)];
  const auto now = std::chrono::steady_clock::now();
  if (s.based && now - s.base_time < window) return false; // the window is still open
  const std::optional<std::int64_t> delay = others_delay(seat, s.team);
  if (!delay) {
    readable_.store(false, std::memory_order_relaxed);
    return false;
  }
  const bool had_base = s.based;
  const double waited = static_cast<double>(*delay - s.base_delay);
  const double span = std::chrono::duration<double, std::nano>(now - s.base_time).count();
  s.based = true, s.base_delay = *delay, s.base_time = now;
  return had_base && waited >= lacking_share * span;
}

} // namespace wetdem::dem
