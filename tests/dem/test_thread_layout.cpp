// dem::ThreadLayout's contract (dem/thread_layout.hpp), checked on the pair list of a random packing for 2
// and 3 threads: every particle is zeroed once, by the thread that sums it first; a thread adds directly
// only to particles of its own share and carries the sums of the others it owns; every term of a range after
// a particle's owner's is stored for the share's thread, in pair order. The bitwise runs on 1-3 threads
// (test_threads.cpp) check the sums; this checks that no thread writes the forces of another's share, which
// those runs cannot see (only the step's time depends on it: docs/measurements.md, "Two threads").
#include "dem/neighbours.hpp"
#include "dem/packing_random.hpp"
#include "dem/pair_list.hpp"
#include "dem/psd.hpp"
#include "dem/simulation.hpp"
#include "dem/thread_layout.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace wetdem::dem;

namespace {
struct Laid {
  std::vector<Pair> pairs;
  Incidence incidence;
  std::vector<std::uint32_t> first_pair;
};

Laid pair_list_of_random_packing() {
  RandomPackingSpec spec;
  spec.count = 2000;
  spec.solid_fraction = 0.4;
  spec.seed = 5;
  IntegrationParams params;
  params.skin = 1e-4;
  const Simulation sim(random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec), ContactLaw{},
                       params);
  Laid l;
  l.pairs = sim.pair_state().pairs;
  const std::size_t n = sim.particles().size();
  l.incidence.build(l.pairs, n);
  l.first_pair.assign(n, static_cast<std::uint32_t>(l.pairs.size()));
  for (std::size_t k = 0; k < n; ++k)
    if (l.incidence.start[k] < l.incidence.start[k + 1]) {
      const std::int32_t e = l.incidence.entries[l.incidence.start[k]];
      l.first_pair[k] = static_cast<std::uint32_t>((e > 0 ? e : -e) - 1);
    }
  return l;
}

// Teams and pair fractions (empty: equal; dem/team_balance.hpp) the contract is checked for.
struct Team {
  int threads;
  std::vector<double> fractions;
};
const std::vector<Team>& teams() {
  static const std::vector<Team> t{
      {2, {}}, {3, {}}, {2, {0.3, 0.7}}, {2, {0.72, 0.28}}, {3, {0.5, 0.2, 0.3}}};
  return t;
}

ThreadLayout laid_out(const Laid& l, int team, const std::vector<double>& fractions) {
  ThreadLayout layout;
  layout.build(l.first_pair, l.incidence, l.pairs, team, 16, fractions);
  return layout;
}

std::size_t range_of(const ThreadLayout& layout, std::size_t c) {
  std::size_t t = 0;
  while (c >= layout.bounds[t + 1])
    ++t;
  return t;
}
} // namespace

TEST_CASE("the thread layout lets no thread add to the forces of another thread's share",
          "[dem][threads][layout]") {
  const Laid l = pair_list_of_random_packing();
  const std::size_t n = l.first_pair.size(), np = l.pairs.size();
  REQUIRE(np > 3 * 16);
  for (const auto& [team, fractions] : teams()) {
    CAPTURE(team, fractions);
    const ThreadLayout layout = laid_out(l, team, fractions);
    const auto nt = static_cast<std::size_t>(team);
    const auto share_of = [&](std::size_t k) {
      std::size_t s = 0;
      while (k >= layout.shares[s + 1])
        ++s;
      return s;
    };
    // Zeroed once: the owned runs (in the owner's share) and the carried sums cover every particle once.
    std::vector<int> zeroed(n, 0), carried_by(n, -1);
    for (int t = 0; t < team; ++t) {
      for (const ThreadLayout::Run& r : layout.owned(t))
        for (std::size_t k = r.begin; k < r.end; ++k) {
          ++zeroed[k];
          CHECK(share_of(k) == static_cast<std::size_t>(t));
        }
      const std::size_t u = static_cast<std::size_t>(t);
      for (std::size_t s = layout.carry_start[u]; s < layout.carry_start[u + 1]; ++s)
        carried_by[s] = t; // by slot
    }
    std::size_t carried = 0;
    for (const ThreadLayout::Deferred& d : layout.deferred)
      if (d.carry != ThreadLayout::no_slot) {
        ++zeroed[d.particle], ++carried;
        // carried by the owner of its first pair, into a sum of that thread's block, outside its share
        const auto owner = static_cast<int>(range_of(layout, l.first_pair[d.particle]));
        CHECK(carried_by[d.carry] == owner);
        CHECK(share_of(d.particle) != static_cast<std::size_t>(owner));
      }
    CHECK(carried == layout.carry.size());
    CHECK(carried > 0); // the packing has particles that the range bounds separate from their share
    for (std::size_t k = 0; k < n; ++k)
      CHECK(zeroed[k] == 1);
    // Each end of each pair: added directly only inside the pair's thread's share, carried only for a
    // particle of its own block, stored only for a particle another range owns.
    std::size_t next = 0; // stores in pair order
    for (std::size_t c = 0; c < np; ++c) {
      const std::size_t t = range_of(layout, c);
      while (layout.stores[next].pair < c)
        ++next;
      const bool stored = layout.stores[next].pair == c;
      const Pair pr = l.pairs[c];
      for (const bool end_i : {true, false}) {
        const std::size_t k = end_i ? pr.i : pr.j;
        const std::uint32_t slot = stored ? (end_i ? layout.stores[next].slot_i : layout.stores[next].slot_j)
                                          : ThreadLayout::no_slot;
        const std::size_t owner = range_of(layout, l.first_pair[k]);
        if (slot == ThreadLayout::no_slot) {
          CHECK(share_of(k) == t);
          CHECK(owner == t);
        } else if (slot & ThreadLayout::carry_bit) {
          CHECK(owner == t);
          CHECK(share_of(k) != t);
          CHECK(carried_by[slot & ~ThreadLayout::carry_bit] == static_cast<int>(t));
        } else {
          CHECK(owner < t);
          CHECK(slot < layout.terms.size());
        }
      }
    }
    CHECK(layout.stores.back().pair == UINT32_MAX);
    CHECK(layout.bounds.size() == nt + 1);
  }
}

TEST_CASE(
    "a share's interior is read and added to by its own thread alone, cache lines apart from its border",
    "[dem][threads][layout]") {
  const Laid l = pair_list_of_random_packing();
  const std::size_t n = l.first_pair.size(), np = l.pairs.size();
  for (const auto& [team, fractions] : teams()) {
    CAPTURE(team, fractions);
    const ThreadLayout layout = laid_out(l, team, fractions);
    // read[k]: some pair range of a thread other than k's share's reads particle k
    std::vector<char> read_elsewhere(n, 0), deferred(n, 0);
    for (std::size_t c = 0; c < np; ++c)
      for (const std::uint32_t k : {l.pairs[c].i, l.pairs[c].j}) {
        std::size_t s = 0;
        while (k >= layout.shares[s + 1])
          ++s;
        if (s != range_of(layout, c)) read_elsewhere[k] = 1;
      }
    for (const ThreadLayout::Deferred& d : layout.deferred)
      deferred[d.particle] = 1;
    std::vector<int> part(n, 0); // 1 interior, 2 border
    std::size_t interior = 0, border = 0;
    for (int t = 0; t < team; ++t) {
      const auto u = static_cast<std::size_t>(t);
      std::uint32_t last = 0;
      for (const auto& [runs, mark] : {std::pair{layout.interior(t), 1}, std::pair{layout.border(t), 2}}) {
        bool first = true;
        for (const ThreadLayout::Run& r : runs) {
          CHECK(r.begin < r.end);
          CHECK((first || r.begin > last)); // in index order, not touching the previous run
          first = false;
          last = r.end;
          for (std::size_t k = r.begin; k < r.end; ++k) {
            CHECK(k >= layout.shares[u]);
            CHECK(k < layout.shares[u + 1]);
            CHECK(part[k] == 0);
            part[k] = mark;
            (mark == 1 ? interior : border) += 1;
          }
        }
      }
    }
    CHECK(interior > 0);
    CHECK(border > 0);
    for (std::size_t k = 0; k < n; ++k) {
      CAPTURE(k);
      REQUIRE(part[k] != 0); // every particle in its share's interior or border
      if (read_elsewhere[k] || deferred[k]) CHECK(part[k] == 2);
      if (part[k] != 1) continue;
      // no particle within line_reach of an interior one is read elsewhere or deferred
      const std::size_t lo = k >= ThreadLayout::line_reach ? k - ThreadLayout::line_reach : 0;
      for (std::size_t q = lo; q <= std::min(n - 1, k + ThreadLayout::line_reach); ++q) {
        const bool same_share = std::upper_bound(layout.shares.begin(), layout.shares.end(), q) ==
                                std::upper_bound(layout.shares.begin(), layout.shares.end(), k);
        if (same_share) CHECK(!(read_elsewhere[q] || deferred[q]));
      }
    }
  }
}

TEST_CASE("the pair ranges follow the team's fractions, in whole blocks", "[dem][threads][layout]") {
  const Laid l = pair_list_of_random_packing();
  const std::size_t np = l.pairs.size();
  for (const auto& [team, fractions] : teams()) {
    CAPTURE(team, fractions);
    const ThreadLayout layout = laid_out(l, team, fractions);
    const auto nt = static_cast<std::size_t>(team);
    REQUIRE(layout.split.size() == nt);
    REQUIRE(layout.bounds.size() == nt + 1);
    CHECK(layout.bounds.front() == 0);
    CHECK(layout.bounds.back() == np);
    double below = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
      CHECK(layout.split[t] == (fractions.empty() ? 1.0 / static_cast<double>(team) : fractions[t]));
      CHECK(layout.bounds[t] % 16 == 0);
      CHECK(layout.bounds[t] <= layout.bounds[t + 1]);
      // within one block of its fraction of the pairs
      CHECK(std::abs(static_cast<double>(layout.bounds[t]) - below * static_cast<double>(np)) <= 16.0);
      below += layout.split[t];
    }
  }
}

TEST_CASE("after the barrier the threads share the borders in equal work, each border particle once",
          "[dem][threads][layout]") {
  // Every particle of every share's border is moved by exactly one thread after the barrier, with its
  // deferred terms added by the same thread; the slices are in index order and within a particle's work of
  // an equal split (a border particle 1, a deferred one 1 + deferred_work).
  const Laid l = pair_list_of_random_packing();
  const std::size_t n = l.first_pair.size();
  for (const auto& [team, fractions] : teams()) {
    CAPTURE(team, fractions);
    const ThreadLayout layout = laid_out(l, team, fractions);
    std::vector<int> border(n, 0), after(n, -1), deferred_by(n, -1);
    double total = 0.0;
    for (int t = 0; t < team; ++t)
      for (const ThreadLayout::Run& r : layout.border(t))
        for (std::size_t k = r.begin; k < r.end; ++k)
          border[k] = 1, total += 1.0;
    total += ThreadLayout::deferred_work * static_cast<double>(layout.deferred.size());
    std::uint32_t last = 0;
    for (int t = 0; t < team; ++t) {
      double work = 0.0;
      for (const ThreadLayout::Run& r : layout.after(t)) {
        CHECK(r.begin < r.end);
        CHECK(r.begin >= last); // in index order across the slices
        last = r.end;
        for (std::size_t k = r.begin; k < r.end; ++k) {
          CHECK(after[k] == -1);
          after[k] = t;
          work += 1.0;
        }
      }
      for (const ThreadLayout::Deferred& d : layout.after_deferred(t)) {
        deferred_by[d.particle] = t;
        work += ThreadLayout::deferred_work;
      }
      CHECK(std::abs(work - total / team) <= 1.0 + ThreadLayout::deferred_work);
    }
    std::size_t deferred = 0;
    for (int t = 0; t < team; ++t)
      deferred += layout.after_deferred(t).size();
    CHECK(deferred == layout.deferred.size());
    for (const ThreadLayout::Deferred& d : layout.deferred)
      CHECK(deferred_by[d.particle] == after[d.particle]); // added by the thread that moves it
    for (std::size_t k = 0; k < n; ++k)
      CHECK((after[k] != -1) == (border[k] == 1));
  }
}
