#pragma once
// How the threads of the lean DEM steps split the pair list (dem/thread_layout.hpp: thread t computes the
// pairs of its range, which also sets its particles). On a shared or virtual machine two cores do not run at
// the same speed, and which one is slower changes from run to run: equal ranges then leave the faster thread
// waiting at every step's barrier. With `timed`, each thread adds up its busy time before that barrier
// (its pair range and its interior's move) over `window` steps; when the slowest exceeds the mean by more
// than `tolerance`, the ranges are laid out again in proportion to the speeds measured (rebalanced()). Timing
// only: no result depends on the split, as on the layout.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace wetdem::dem {

struct TeamBalance {
  std::vector<double> split; // the fractions of the pairs by thread, summing to 1 (empty: equal)
  bool timed = true;         // re-split from the measured busy times
  int window = 128;          // steps per measurement (a layout costs one or two 10,000-sphere steps)
  static constexpr double tolerance = 0.03;
  // No thread's fraction below least / team, nor above (2 - least) / team.
  static constexpr double least = 0.5;
};

// The busy times of a team being measured, by thread and by window parity (the window finished is read while
// the next is summed), each thread's on cache lines of its own; `steps` counts the team's steps since its
// split was laid out (across the regions that rebuilds and renewals end).
struct TeamClock {
  struct alignas(64) Thread {
    std::array<double, 2> seconds{};
  };
  std::vector<Thread> threads;
  std::int64_t steps = 0;
  void reset(std::size_t team) {
    threads.assign(team, Thread{});
    steps = 0;
  }
};

// The fractions of a team of `team` threads: b.split when it has one per thread, else equal.
std::vector<double> team_fractions(const TeamBalance& b, int team);

// Whether the busy times measured under `split` (a thread's time taken as its fraction over its own speed)
// call for a new split: the slowest exceeds the mean by more than TeamBalance::tolerance (and every time is
// positive). If so, `next` (as many as `busy`) takes the fractions that give every thread the same busy time,
// clamped to TeamBalance::least. No allocation; the same inputs give the same fractions on every thread.
bool rebalanced(std::span<const double> split, std::span<const double> busy, std::span<double> next);

} // namespace wetdem::dem
