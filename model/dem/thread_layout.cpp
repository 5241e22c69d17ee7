#include "dem/thread_layout.hpp"

#include "dem/neighbours.hpp"
#include "dem/pair_list.hpp"

#include <algorithm>

namespace wetdem::dem {

namespace {
std::size_t pair_of(std::int64_t entry) {
  return static_cast<std::size_t>((entry > 0 ? entry : -entry) - 1);
}
} // namespace

void ThreadLayout::build(std::span<const std::uint32_t> first_pair, const Incidence& incidence,
                         std::span<const Pair> pair_list, int team, std::size_t alignment) {
  const std::size_t pairs = pair_list.size();
  threads = team;
  align = alignment;
  const auto nt = static_cast<std::size_t>(team);
  const std::size_t units = (pairs + alignment - 1) / alignment;
  bounds.resize(nt + 1);
  for (std::size_t t = 0; t <= nt; ++t)
    bounds[t] = std::min(pairs, units * t / nt * alignment);
  const std::size_t n = first_pair.size();
  std::vector<std::vector<Run>> by_thread(nt);
  std::vector<double> work(n + 1, 0.0); // prefix: the phase-after-the-barrier work of particles below k
  deferred.clear();
  struct Slot {
    std::uint32_t pair;
    bool end_i;
    std::uint32_t slot;
  };
  std::vector<Slot> slots;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t fp = first_pair[k];
    // The range holding fp (the last bound <= fp: empty ranges have equal bounds), or the index share.
    const std::size_t owner =
        fp < pairs
            ? static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), fp) - bounds.begin()) -
                  1
            : k * nt / n;
    std::vector<Run>& r = by_thread[owner];
    const auto i = static_cast<std::uint32_t>(k);
    if (!r.empty() && r.back().end == i)
      ++r.back().end;
    else
      r.push_back({i, i + 1});
    const std::size_t end = bounds[owner + 1];
    // The incidence is in pair order: the terms at or after `end` are its last ones.
    std::uint32_t from = incidence.start[k + 1];
    while (from > incidence.start[k] && pair_of(incidence.entries[from - 1]) >= end)
      --from;
    const std::uint32_t count = incidence.start[k + 1] - from;
    if (count > 0) {
      const auto slot = static_cast<std::uint32_t>(slots.size());
      deferred.push_back({i, from, slot});
      for (std::uint32_t s = from; s < incidence.start[k + 1]; ++s) {
        const std::int64_t e = incidence.entries[s];
        slots.push_back(
            {static_cast<std::uint32_t>(pair_of(e)), e > 0, static_cast<std::uint32_t>(slots.size())});
      }
    }
    work[k + 1] = work[k] + 1.0 + deferred_work * static_cast<double>(count);
  }
  terms.assign(slots.size(), Term{});
  std::sort(slots.begin(), slots.end(), [](const Slot& a, const Slot& b) {
    return a.pair < b.pair || (a.pair == b.pair && a.end_i < b.end_i);
  });
  stores.clear();
  for (const Slot& sl : slots) {
    if (stores.empty() || stores.back().pair != sl.pair) stores.push_back({sl.pair, no_slot, no_slot});
    (sl.end_i ? stores.back().slot_i : stores.back().slot_j) = sl.slot;
  }
  owned_runs.clear();
  run_start.assign(1, 0);
  for (const std::vector<Run>& r : by_thread) {
    owned_runs.insert(owned_runs.end(), r.begin(), r.end());
    run_start.push_back(owned_runs.size());
  }
  // Shares of equal work: shares[t] the first k with work below it >= t / nt of the total, or:
  shares.assign(nt + 1, n);
  deferred_start.assign(nt + 1, deferred.size());
  shares[0] = deferred_start[0] = 0;
  for (std::size_t t = 1; t < nt; ++t) {
    const double goal = work[n] * static_cast<double>(t) / static_cast<double>(nt);
    shares[t] = static_cast<std::size_t>(std::lower_bound(work.begin(), work.end(), goal) - work.begin());
    shares[t] = std::min(std::max(shares[t], shares[t - 1]), n);
    // From the first particle i of the range's first pair, when it has one: with the pairs in increasing i
    // the pair loop of thread t then reads as i only the particles thread t moved (and checked), whose
    // positions and velocities stay in that core's cache (docs/measurements.md, "Two threads").
    if (bounds[t] < pairs)
      shares[t] = std::min(std::max(shares[t - 1], std::size_t{pair_list[bounds[t]].i}), n);
    deferred_start[t] = static_cast<std::size_t>(
        std::lower_bound(deferred.begin(), deferred.end(), shares[t],
                         [](const Deferred& d, std::size_t k) { return d.particle < k; }) -
        deferred.begin());
  }
}

const ThreadLayout::Store* ThreadLayout::store_from(std::size_t c) const {
  return stores.data() + (std::lower_bound(stores.begin(), stores.end(), c,
                                           [](const Store& st, std::size_t pair) { return st.pair < pair; }) -
                          stores.begin());
}

void ThreadLayout::forget(std::size_t c) {
  const auto it = std::lower_bound(stores.begin(), stores.end(), c,
                                   [](const Store& st, std::size_t pair) { return st.pair < pair; });
  if (it == stores.end() || it->pair != c) return;
  for (const std::uint32_t slot : {it->slot_i, it->slot_j})
    if (slot != no_slot) terms[slot] = Term{};
}

} // namespace wetdem::dem
