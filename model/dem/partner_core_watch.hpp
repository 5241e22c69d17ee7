#pragma once
// Whether the other threads of a team lack a core: another process of the machine holds it, so that a team
// step waits for them a scheduler time slice at a time. Linux counts, per thread, the time it was runnable
// but not running (/proc/self/task/<tid>/schedstat, its second field, in ns). That time grows for a thread
// that shares its core with another busy process (about half of the wall time), not for a thread that is
// merely slower, nor for one whose virtual CPU the hypervisor holds (the guest does not see it). The team's
// barriers ask only after a wait that outlasted its spin, and the answer is a rate over a window of at least
// `window`, so a kernel thread's burst of a millisecond does not count (docs/measurements.md, "Two threads",
// 2026-12-24 23:17). Synchronisation policy only: no result depends on it.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>

namespace wetdem::dem {

// The calling thread's kernel thread id (gettid); 0 where the system has none.
int current_thread_id();
// The time thread `tid` of this process has waited for a core so far, in ns; nullopt where it cannot be read
// (not Linux, /proc hidden, a kernel without scheduler statistics).
std::optional<std::int64_t> run_queue_delay_ns(int tid);

// How long a team pauses (its steps on one thread) when its other threads lack a core: team_pause_min
// steps the first time, or if the last pause ended more than team_pause_again steps ago; else twice the last
// pause, up to team_pause_max (a lasting load pays for few tries of the team, a passing one for little).
// `last` is the last pause's length (0: none yet), `since_end` the steps since it ended.
inline constexpr std::int64_t team_pause_min = 8, team_pause_max = 2048, team_pause_again = 64;
constexpr std::int64_t next_team_pause(std::int64_t last, std::int64_t since_end) {
  if (last <= 0 || since_end > team_pause_again) return team_pause_min;
  return last >= team_pause_max / 2 ? team_pause_max : 2 * last;
}

class PartnerCoreWatch {
public:
  static constexpr int max_team = 64; // threads beyond it are not watched (their seat is ignored)
  static constexpr std::chrono::milliseconds window{20};
  static constexpr double lacking_share = 0.25; // of the window's wall time spent waiting for a core

  PartnerCoreWatch() = default;
  // A copy (of a Simulation) watches afresh: no seats, no windows.
  PartnerCoreWatch(const PartnerCoreWatch& other) : readable_(other.readable()) {}
  PartnerCoreWatch& operator=(const PartnerCoreWatch& other);

  // Thread `seat` of the team records its thread id (at each region's start; the same id is cheap to store).
  void seat(int seat, int team);
  // Thread `seat` found the team late (a wait outlasted its spin). True if the team's other threads spent at
  // least lacking_share of the time since this thread's last answer (at least `window` ago) waiting for a
  // core. False inside the window, and where the delays cannot be read (readable() then turns false).
  bool lacks_core(int seat);
  bool readable() const { return readable_.load(std::memory_order_relaxed); }

private:
  struct alignas(64) Seat {
    std::atomic<int> tid{0};
    int team = 0;
    bool based = false; // base_delay / base_time hold this seat's last answer
    std::int64_t base_delay = 0;
    std::chrono::steady_clock::time_point base_time{};
  };
  std::optional<std::int64_t> others_delay(int seat, int team) const;

  std::array<Seat, max_team> seats_{};
  std::atomic<bool> readable_{true};
};

} // namespace wetdem::dem
