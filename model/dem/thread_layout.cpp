#include "dem/thread_layout.hpp"

#include "dem/neighbours.hpp"
#include "dem/pair_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wetdem::dem {

namespace {
std::size_t pair_of(std::int64_t entry) {
  return static_cast<std::size_t>((entry > 0 ? entry : -entry) - 1);
}
} // namespace

void ThreadLayout::build(std::span<const std::uint32_t> first_pair, const Incidence& incidence,
                         std::span<const Pair> pair_list, int team, std::size_t alignment,
                         std::span<const double> fractions) {
  const std::size_t pairs = pair_list.size();
  threads = team;
  align = alignment;
  const auto nt = static_cast<std::size_t>(team);
  const std::size_t units = (pairs + alignment - 1) / alignment;
  bounds.resize(nt + 1);
  if (fractions.size() == nt) {
    split.assign(fractions.begin(), fractions.end());
    double below = 0.0; // the fractions of the ranges before t
    bounds[0] = 0;
    for (std::size_t t = 1; t < nt; ++t) {
      below += split[t - 1];
      const auto u =
          static_cast<std::size_t>(std::llround(std::clamp(below, 0.0, 1.0) * static_cast<double>(units)));
      bounds[t] = std::max(bounds[t - 1], std::min(pairs, u * alignment));
    }
    bounds[nt] = pairs;
  } else {
    split.assign(nt, 1.0 / static_cast<double>(team));
    for (std::size_t t = 0; t <= nt; ++t)
      bounds[t] = std::min(pairs, units * t / nt * alignment);
  }
  const std::size_t n = first_pair.size();
  // Each particle's owner (the range holding its first pair; the last bound <= it, as empty ranges have
  // equal bounds) and its first term at or after the owner's range (the incidence is in pair order).
  constexpr std::size_t pairless = SIZE_MAX; // owned by its share's thread
  std::vector<std::size_t> owner(n, pairless);
  std::vector<std::uint32_t> from(n);
  std::vector<double> work(n + 1, 0.0); // prefix: the phase-after-the-barrier work of particles below k
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t fp = first_pair[k];
    from[k] = incidence.start[k + 1];
    if (fp < pairs) {
      owner[k] =
          static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), fp) - bounds.begin()) - 1;
      while (from[k] > incidence.start[k] && pair_of(incidence.entries[from[k] - 1]) >= bounds[owner[k] + 1])
        --from[k];
    }
    const std::uint32_t count = incidence.start[k + 1] - from[k];
    work[k + 1] = work[k] + 1.0 + deferred_work * static_cast<double>(count);
  }
  lay_out_shares(work, pair_list);
  // Who sums what: the owner its particles' first terms (into the force, or carried when the particle is in
  // another share), the share's thread the rest (deferred).
  std::vector<std::vector<Run>> by_thread(nt);
  std::vector<std::vector<std::uint32_t>> carried_by(nt);
  std::vector<std::uint32_t> carry_of(n, no_slot);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t share = share_of(k);
    if (owner[k] == pairless) owner[k] = share;
    const auto i = static_cast<std::uint32_t>(k);
    if (owner[k] != share) {
      carried_by[owner[k]].push_back(i);
      continue;
    }
    std::vector<Run>& r = by_thread[owner[k]];
    if (!r.empty() && r.back().end == i)
      ++r.back().end;
    else
      r.push_back({i, i + 1});
  }
  carry_start.assign(1, 0);
  for (const std::vector<std::uint32_t>& c : carried_by) {
    for (std::size_t s = 0; s < c.size(); ++s)
      carry_of[c[s]] = static_cast<std::uint32_t>(carry_start.back() + s);
    carry_start.push_back(carry_start.back() + c.size());
  }
  carry.assign(carry_start.back(), Term{});
  struct Slot {
    std::uint32_t pair;
    bool end_i;
    std::uint32_t slot;
  };
  std::vector<Slot> slots;
  // The slots of incidence entries lo .. hi - 1, each taking slot().
  const auto slot_ends = [&](std::uint32_t lo, std::uint32_t hi, auto slot) {
    for (std::uint32_t s = lo; s < hi; ++s) {
      const std::int32_t e = incidence.entries[s];
      slots.push_back({static_cast<std::uint32_t>(pair_of(e)), e > 0, slot()});
    }
  };
  deferred.clear();
  std::size_t term_count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t first = incidence.start[k], last = incidence.start[k + 1];
    if (carry_of[k] != no_slot) slot_ends(first, from[k], [&] { return carry_of[k] | carry_bit; });
    if (from[k] == last && carry_of[k] == no_slot) continue;
    const auto slot = static_cast<std::uint32_t>(term_count);
    deferred.push_back({static_cast<std::uint32_t>(k), from[k], slot, carry_of[k]});
    slot_ends(from[k], last, [&] { return static_cast<std::uint32_t>(term_count++); });
  }
  if (term_count >= carry_bit || carry.size() >= carry_bit)
    throw std::length_error("dem::ThreadLayout: more than 2^31 - 1 deferred or carried terms");
  terms.assign(term_count, Term{});
  std::sort(slots.begin(), slots.end(), [](const Slot& a, const Slot& b) {
    return a.pair < b.pair || (a.pair == b.pair && a.end_i < b.end_i);
  });
  stores.clear();
  for (const Slot& sl : slots) {
    if (stores.empty() || stores.back().pair != sl.pair) stores.push_back({sl.pair, no_slot, no_slot});
    (sl.end_i ? stores.back().slot_i : stores.back().slot_j) = sl.slot;
  }
  stores.push_back({UINT32_MAX, no_slot, no_slot});
  owned_runs.clear();
  run_start.assign(1, 0);
  for (const std::vector<Run>& r : by_thread) {
    owned_runs.insert(owned_runs.end(), r.begin(), r.end());
    run_start.push_back(owned_runs.size());
  }
  deferred_start.assign(nt + 1, deferred.size());
  deferred_start[0] = 0;
  for (std::size_t t = 1; t < nt; ++t)
    deferred_start[t] = static_cast<std::size_t>(
        std::lower_bound(deferred.begin(), deferred.end(), shares[t],
                         [](const Deferred& d, std::size_t k) { return d.particle < k; }) -
        deferred.begin());
  split_shares();
  split_after();
}

// The borders cut into slices of equal work: a border particle 1, a deferred one deferred_work more (its
// adds cost about as much as its move and drift: 6.5 against 5.3 ns, measured on 10,000 relaxed spheres).
void ThreadLayout::split_after() {
  const auto nt = static_cast<std::size_t>(threads);
  double total = 0.0;
  for (const Run& r : border_runs)
    total += static_cast<double>(r.end - r.begin);
  total += deferred_work * static_cast<double>(deferred.size());
  after_runs.clear();
  after_start.assign(1, 0);
  after_deferred_start.assign(1, 0);
  std::size_t d = 0, t = 1;
  double done = 0.0;
  const auto goal = [&] { return total * static_cast<double>(t) / static_cast<double>(nt); };
  for (const Run& r : border_runs) {
    for (std::uint32_t k = r.begin; k < r.end; ++k) {
      while (t < nt && done >= goal()) { // cut before k
        after_start.push_back(after_runs.size());
        after_deferred_start.push_back(d);
        ++t;
      }
      if (after_runs.size() > after_start.back() && after_runs.back().end == k)
        ++after_runs.back().end;
      else
        after_runs.push_back({k, k + 1});
      done += 1.0;
      if (d < deferred.size() && deferred[d].particle == k) done += deferred_work, ++d;
    }
  }
  while (after_start.size() <= nt) {
    after_start.push_back(after_runs.size());
    after_deferred_start.push_back(deferred.size());
  }
}

// Each share's particles into its interior and its border (the deferred particles and their neighbours
// within line_reach), both as runs in index order.
void ThreadLayout::split_shares() {
  interior_runs.clear();
  border_runs.clear();
  interior_start.assign(1, 0);
  border_start.assign(1, 0);
  const auto add = [](std::vector<Run>& runs, std::size_t first_of_thread, std::uint32_t begin,
                      std::uint32_t end) {
    if (begin == end) return;
    if (runs.size() > first_of_thread && runs.back().end == begin)
      runs.back().end = end;
    else
      runs.push_back({begin, end});
  };
  for (int t = 0; t < threads; ++t) {
    const auto u = static_cast<std::size_t>(t);
    const std::size_t first_interior = interior_runs.size(), first_border = border_runs.size();
    const auto lo = static_cast<std::uint32_t>(shares[u]), hi = static_cast<std::uint32_t>(shares[u + 1]);
    std::uint32_t k = lo;
    for (const Deferred& d : deferred_of(t)) {
      // d.particle and its neighbours within line_reach, in the share and after the border so far
      const std::uint32_t from = std::max(k, d.particle - std::min(d.particle - lo, line_reach));
      const std::uint32_t to = std::min(hi, d.particle + line_reach + 1);
      add(interior_runs, first_interior, k, from);
      add(border_runs, first_border, from, to);
      k = to;
    }
    add(interior_runs, first_interior, k, hi);
    interior_start.push_back(interior_runs.size());
    border_start.push_back(border_runs.size());
  }
}

// Shares of equal work: shares[t] the first k with work below it >= t / nt of the total, or:
void ThreadLayout::lay_out_shares(const std::vector<double>& work, std::span<const Pair> pair_list) {
  const auto nt = static_cast<std::size_t>(threads);
  const std::size_t n = work.size() - 1, pairs = pair_list.size();
  shares.assign(nt + 1, n);
  shares[0] = 0;
  for (std::size_t t = 1; t < nt; ++t) {
    const double goal = work[n] * static_cast<double>(t) / static_cast<double>(nt);
    shares[t] = static_cast<std::size_t>(std::lower_bound(work.begin(), work.end(), goal) - work.begin());
    shares[t] = std::min(std::max(shares[t], shares[t - 1]), n);
    // From the first particle i of the range's first pair, when it has one: with the pairs in increasing i
    // the pair loop of thread t then reads as i only the particles thread t moved (and checked), whose
    // positions and velocities stay in that core's cache (docs/measurements.md, "Two threads").
    if (bounds[t] < pairs)
      shares[t] = std::min(std::max(shares[t - 1], std::size_t{pair_list[bounds[t]].i}), n);
  }
}

std::size_t ThreadLayout::share_of(std::size_t k) const {
  return static_cast<std::size_t>(std::upper_bound(shares.begin(), shares.end() - 1, k) - shares.begin()) - 1;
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
    if (slot != no_slot && !(slot & carry_bit)) terms[slot] = Term{}; // a carried sum starts from +0 anyway
}

} // namespace wetdem::dem
