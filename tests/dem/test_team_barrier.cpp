// dem::TeamBarrier (dem/team_barrier.hpp): after wait(), or wait(ticket) after arrive(), every thread sees
// what each wrote before it arrived, round after round, whether the wait spins or blocks.
#include "dem/team_barrier.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>
#include <vector>

using wetdem::dem::TeamBarrier;

namespace {
// `team` threads, `rounds` rounds: thread t writes value[t] = round before arriving, works between arrive and
// wait (split) or not, and after the wait reads every other thread's value for this round. Counts the
// values read that were not the round's.
int stale_reads(int team, int rounds, bool split, std::chrono::nanoseconds spin) {
  TeamBarrier barrier(team, spin);
  std::vector<std::atomic<int>> value(static_cast<std::size_t>(team));
  std::atomic<int> stale{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < team; ++t)
    threads.emplace_back([&, t] {
      volatile double work = 0.0;
      for (int r = 1; r <= rounds; ++r) {
        value[static_cast<std::size_t>(t)].store(r, std::memory_order_relaxed);
        if (split) {
          const std::uint32_t ticket = barrier.arrive();
          for (int k = 0; k < (t + r) % 7 * 50; ++k) // uneven work between arriving and waiting
            work = work + 1.0;
          barrier.wait(ticket, spin);
        } else {
          barrier.wait(spin);
        }
        for (int q = 0; q < team; ++q)
          if (value[static_cast<std::size_t>(q)].load(std::memory_order_relaxed) != r) ++stale;
        barrier.wait(spin); // nobody writes the next round's value before all have read this one's
      }
    });
  for (std::thread& th : threads)
    th.join();
  return stale.load();
}
} // namespace

TEST_CASE("the team barrier publishes each round's writes, whole or split into arrive and wait",
          "[dem][threads][barrier]") {
  for (const int team : {2, 3})
    for (const bool split : {false, true})
      for (const auto spin : {std::chrono::nanoseconds(0), std::chrono::nanoseconds(50000)}) {
        CAPTURE(team, split, spin.count());
        CHECK(stale_reads(team, 2000, split, spin) == 0);
      }
}

TEST_CASE("a thread arriving last at a split barrier finds it open", "[dem][threads][barrier]") {
  TeamBarrier barrier(1, std::chrono::nanoseconds(0));
  for (int r = 0; r < 3; ++r) {
    const std::uint32_t ticket = barrier.arrive();
    CHECK_FALSE(barrier.wait(ticket, std::chrono::nanoseconds(1000))); // open: no spinning, no blocking
  }
}
