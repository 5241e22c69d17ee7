#pragma once
// A barrier for the threads of one parallel region that spins for a bounded time before it blocks (C++20
// atomic wait: a futex on Linux). OpenMP's own barriers, with the passive wait policy wetdem runs with
// (cli/openmp_wait_policy.hpp), put a thread that arrives first to sleep at once; on a virtual machine waking
// it costs tens of microseconds, a tenth of a 10,000-sphere DEM step per barrier (docs/measurements.md, "DEM
// benchmark"). Spinning for a while catches the usual case, a partner a few microseconds behind; a partner
// that has lost its core (a loaded machine) is waited for asleep after the bound, as with PASSIVE.
// Synchronisation only: no result depends on it.
#include <atomic>
#include <chrono>
#include <cstdint>

namespace wetdem::dem {

class TeamBarrier {
public:
  // `team` threads call wait(); each spins at most `spin` per wait.
  TeamBarrier(int team, std::chrono::nanoseconds spin)
      : team_(static_cast<std::uint32_t>(team)), spin_(spin) {}
  TeamBarrier(const TeamBarrier&) = delete;
  TeamBarrier& operator=(const TeamBarrier&) = delete;

  // Returns when every thread of the team has called it (the n-th time); what each wrote before is then
  // visible to all.
  bool wait() { return wait(spin_); }
  // The same, spinning at most `spin` (threads may pass different bounds); true if this wait outlasted it.
  bool wait(std::chrono::nanoseconds spin) { return wait(arrive(), spin); }
  // The same in two halves (a split-phase barrier): arrive() publishes what the thread wrote before it and
  // returns a ticket; wait(ticket, spin) returns when every thread has arrived with that ticket, after which
  // what each wrote before arriving is visible to all. Between the two the thread may do work that neither
  // reads nor writes what the others touch before their own wait.
  std::uint32_t arrive();
  bool wait(std::uint32_t ticket, std::chrono::nanoseconds spin);

private:
  alignas(64) std::atomic<std::uint32_t> arrived_{0};
  alignas(64) std::atomic<std::uint32_t> generation_{0};
  std::uint32_t team_;
  std::chrono::nanoseconds spin_;
};

} // namespace wetdem::dem
