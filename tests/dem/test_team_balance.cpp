// dem::rebalanced (dem/team_balance.hpp): the pair fractions that equalise the threads' busy times, from the
// times measured under the fractions before; no re-split within the tolerance; the clamp. References: the
// closed form of the equal-time split, fraction_t proportional to fraction_t / busy_t (each thread's speed).
#include "dem/packing_lattice.hpp"
#include "dem/simulation.hpp"
#include "dem/team_balance.hpp"

#include <catch2/catch.hpp>
#include <numeric>
#include <vector>

using namespace wetdem::dem;

TEST_CASE("the timed split gives each thread pairs in proportion to its measured speed",
          "[dem][threads][balance]") {
  std::vector<double> next(2);
  // thread 0 took twice as long for the same half: it gets a third
  REQUIRE(rebalanced(std::vector<double>{0.5, 0.5}, std::vector<double>{2.0e-3, 1.0e-3}, next));
  CHECK(next[0] == Approx(1.0 / 3.0).epsilon(1e-15));
  CHECK(next[1] == Approx(2.0 / 3.0).epsilon(1e-15));
  // from an uneven split: speeds 0.3 / 1 and 0.7 / 1.4 per ms, fractions 0.375 and 0.625
  REQUIRE(rebalanced(std::vector<double>{0.3, 0.7}, std::vector<double>{1.0, 1.4}, next));
  CHECK(next[0] == Approx(0.375).epsilon(1e-15));
  CHECK(next[1] == Approx(0.625).epsilon(1e-15));
  // three threads: the busy times the new fractions predict (fraction / speed) are equal, and sum to 1
  std::vector<double> three(3);
  const std::vector<double> split{0.2, 0.5, 0.3}, busy{1.0, 2.0, 0.9};
  REQUIRE(rebalanced(split, busy, three));
  CHECK(std::accumulate(three.begin(), three.end(), 0.0) == Approx(1.0).epsilon(1e-15));
  for (std::size_t t = 1; t < 3; ++t)
    CHECK(three[t] * busy[t] / split[t] == Approx(three[0] * busy[0] / split[0]).epsilon(1e-14));
}

TEST_CASE("the timed split keeps the layout within its tolerance and clamps a stalled thread",
          "[dem][threads][balance]") {
  std::vector<double> next(2, -1.0);
  const std::vector<double> equal{0.5, 0.5};
  // slowest 2.9 % above the mean (tolerance 3 %): no re-split, next untouched
  const double r = 1.0 + 2.0 * 0.029 / (1.0 - 0.029);
  CHECK_FALSE(rebalanced(equal, std::vector<double>{1.0, r}, next));
  CHECK(next[0] == -1.0);
  CHECK(rebalanced(equal, std::vector<double>{1.0, 1.07}, next)); // 3.4 % above the mean
  // a thread that lost its core for the window: held at least / team of the pairs
  REQUIRE(rebalanced(equal, std::vector<double>{1.0, 50.0}, next));
  CHECK(next[1] == Approx(TeamBalance::least / 2.0).epsilon(1e-15));
  CHECK(next[0] == Approx(1.0 - TeamBalance::least / 2.0).epsilon(1e-15));
  // no measurement (a time not positive), or sizes that do not match: nothing to do
  CHECK_FALSE(rebalanced(equal, std::vector<double>{0.0, 1.0}, next));
  CHECK_FALSE(rebalanced(equal, std::vector<double>{1.0, 2.0, 3.0}, next));
  CHECK_FALSE(
      rebalanced(std::vector<double>{1.0}, std::vector<double>{1.0}, std::span<double>(next.data(), 1)));
}

TEST_CASE("a team's fractions are the balance's split when it has one per thread, else equal",
          "[dem][threads][balance]") {
  TeamBalance b;
  CHECK(team_fractions(b, 2) == std::vector<double>{0.5, 0.5});
  b.split = {0.25, 0.75};
  CHECK(team_fractions(b, 2) == b.split);
  CHECK(team_fractions(b, 4) == std::vector<double>(4, 0.25));
}

TEST_CASE("a team balance with fractions below 0, not summing to 1 or without a window is refused",
          "[dem][threads][balance]") {
  Simulation sim(simple_cubic_lattice(3, 1e-4), ContactLaw{});
  const auto refused = [&](TeamBalance b, const char* what) {
    CAPTURE(what);
    CHECK_THROWS_AS(sim.set_team_balance(std::move(b)), std::invalid_argument);
  };
  refused({{-0.1, 1.1}, true, 128}, "negative");
  refused({{0.4, 0.4}, true, 128}, "sum 0.8");
  refused({{0.5, 0.5}, true, 0}, "window 0");
  sim.set_team_balance({{0.4, 0.6}, false, 128});
  CHECK(sim.team_balance().split == std::vector<double>{0.4, 0.6});
}
