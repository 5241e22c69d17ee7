// dem::PartnerCoreWatch (dem/partner_core_watch.hpp): a team thread that shares its core with a busy thread
// is found lacking a core; one that sleeps, or has its core, is not. Linux only (the kernel's per-thread
// scheduler statistics); where they cannot be read, or a thread cannot be pinned, the cases say so and
// check only what the contract says for that case.
#include "dem/partner_core_watch.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

using wetdem::dem::current_thread_id;
using wetdem::dem::PartnerCoreWatch;
using wetdem::dem::run_queue_delay_ns;

namespace {
// Pins the calling thread to `cpu`; false where the system refuses.
bool pin_to(int cpu) {
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
#else
  (void)cpu;
  return false;
#endif
}

// The CPU this thread may run on (the first of its affinity mask), -1 if unknown.
int some_allowed_cpu() {
#if defined(__linux__)
  cpu_set_t set;
  if (pthread_getaffinity_np(pthread_self(), sizeof set, &set) != 0) return -1;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) return c;
#endif
  return -1;
}

void spin_for(std::chrono::milliseconds wall) {
  const auto until = std::chrono::steady_clock::now() + wall;
  volatile double x = 0.0;
  while (std::chrono::steady_clock::now() < until)
    for (int k = 0; k < 1000; ++k)
      x = x + 1.0;
}
} // namespace

TEST_CASE("a thread's run-queue delay is read for this process's threads and refused for others",
          "[dem][threads][core-watch]") {
  CHECK_FALSE(run_queue_delay_ns(0).has_value());
  CHECK_FALSE(run_queue_delay_ns(-5).has_value());
  CHECK_FALSE(run_queue_delay_ns(0x7ffffff0).has_value()); // no such thread in this process
  const std::optional<std::int64_t> a = run_queue_delay_ns(current_thread_id());
  if (!a) {
    WARN("this system's per-thread scheduler statistics cannot be read: the team is never paused here");
    return;
  }
  CHECK(*a >= 0);
  spin_for(std::chrono::milliseconds(2));
  const std::optional<std::int64_t> b = run_queue_delay_ns(current_thread_id());
  REQUIRE(b.has_value());
  CHECK(*b >= *a); // a total: it never falls
}

TEST_CASE("a team thread that shares its core with a busy thread is found lacking a core; a sleeping one "
          "is not",
          "[dem][threads][core-watch]") {
  if (!run_queue_delay_ns(current_thread_id())) {
    WARN("per-thread scheduler statistics unreadable: not checked");
    return;
  }
  const int cpu = some_allowed_cpu();
  // Seat 0 is this thread (the one that waits), seat 1 the partner. The partner either works on `cpu` next
  // to a busy thread pinned there too (the scheduler halves its time: about 50 % of the wall time waiting),
  // or sleeps (never runnable, so never waiting for a core, however loaded the machine).
  for (const bool crowded : {true, false}) {
    CAPTURE(crowded);
    PartnerCoreWatch watch;
    std::atomic<bool> stop{false}, pinned_ok{true}, seated{false};
    std::mutex m;
    std::condition_variable cv;
    std::thread hog;
    if (crowded)
      hog = std::thread([&] {
        if (!pin_to(cpu)) pinned_ok = false;
        while (!stop.load(std::memory_order_relaxed))
          spin_for(std::chrono::milliseconds(1));
      });
    std::thread partner([&] {
      watch.seat(1, 2);
      seated = true;
      if (crowded) {
        if (!pin_to(cpu)) pinned_ok = false;
        while (!stop.load(std::memory_order_relaxed))
          spin_for(std::chrono::milliseconds(1));
      } else {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return stop.load(); });
      }
    });
    watch.seat(0, 2);
    while (!seated.load())
      std::this_thread::yield();
    CHECK_FALSE(watch.lacks_core(0)); // the first answer only opens a window
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    CHECK_FALSE(watch.lacks_core(0)); // inside the 20 ms window: no answer yet
    std::this_thread::sleep_for(PartnerCoreWatch::window + std::chrono::milliseconds(60));
    const bool lacking = watch.lacks_core(0);
    {
      std::lock_guard<std::mutex> lock(m);
      stop = true;
    }
    cv.notify_all();
    partner.join();
    if (hog.joinable()) hog.join();
    if (!pinned_ok) {
      WARN("threads cannot be pinned to one CPU here: the crowded case is not checked");
      continue;
    }
    CHECK(lacking == crowded);
    CHECK(watch.readable());
  }
}

TEST_CASE("a copy of the watch watches afresh", "[dem][threads][core-watch]") {
  PartnerCoreWatch watch;
  watch.seat(0, 2);
  watch.seat(1, 2);
  CHECK_FALSE(watch.lacks_core(0));
  const PartnerCoreWatch copy = watch;
  CHECK(copy.readable() == watch.readable());
  CHECK_FALSE(watch.lacks_core(-1)); // seats outside the team's range are not watched
  CHECK_FALSE(watch.lacks_core(PartnerCoreWatch::max_team));
}

TEST_CASE("a pause asked again soon after the last lasts twice as long, up to the bound; a later one starts "
          "short",
          "[dem][threads][core-watch]") {
  using wetdem::dem::next_team_pause;
  using wetdem::dem::team_pause_again;
  using wetdem::dem::team_pause_max;
  using wetdem::dem::team_pause_min;
  CHECK(next_team_pause(0, 0) == team_pause_min); // the first
  std::int64_t span = team_pause_min;
  int doublings = 0;
  while (span < team_pause_max) {
    const std::int64_t next = next_team_pause(span, team_pause_again); // asked again at the bound: soon
    REQUIRE(next == 2 * span);
    span = next, ++doublings;
  }
  CHECK(doublings == 8); // 8 .. 2048
  CHECK(next_team_pause(team_pause_max, 0) == team_pause_max);
  CHECK(next_team_pause(team_pause_max, team_pause_again + 1) == team_pause_min); // a passing load
  CHECK(next_team_pause(100, 1) == 200);                                          // any length doubles
  CHECK(next_team_pause(1500, 1) == team_pause_max);                              // clamped
}
