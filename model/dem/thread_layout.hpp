#pragma once
// Who does what in the parallel region of a lean DEM step (dem/simulation.hpp). Thread t:
// - computes the pairs bounds[t] .. bounds[t + 1] - 1 (equal counts, or the fractions `split`) and owns
//   the particles whose first pair (in pair order) lies in that range, plus the pair-less particles of its
//   index share: it zeroes their forces and adds their terms of its pairs as the pair loop goes, storing
//   the other ends' terms;
// - after a barrier, takes the particles shares[t] .. shares[t + 1] - 1: adds the stored (deferred) terms
//   of those listed in `deferred`, in pair order onto what their owner added, checks the pair list's drift
//   and integrates them. Share t starts at the first particle i of range t's first pair (else, for ranges
//   without pairs, the shares balance particles and deferred terms).
// The deferred terms go to `terms`, each deferred particle's consecutively in its pair order (so its adds
// read them in sequence); `stores` tells the pair loop, by pair, which slots its ends' terms take. An owned
// particle outside its owner's share (an end j of the range's last pairs, or an i whose pairs the range
// bound splits) is summed by its owner in `carry` instead of its force, and its share's thread starts from
// that sum: no thread writes the forces in another's share, whose cache lines would move between the cores
// at every step (docs/measurements.md, "Two threads"). Every particle's force is thus summed in pair order,
// from +0, as one thread sums it. Share t's particles split into its border (the deferred ones, and their
// neighbours within line_reach) and its interior: particles not in `deferred`, so owned by thread t with
// every pair in range t, which no other thread reads or adds to; thread t may move them while the others
// still run their pair ranges. The team steps (dem/simulation.cpp) do the borders after the barrier in slices
// of equal work, one per thread whatever share a particle lies in (`after`). The layout depends on the pair
// list, the team and the fractions alone; no result depends on it.
#include "dem/vec.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace wetdem::dem {

// The calling thread's place in its team: `first` of `stride` threads (0 of 1 outside OpenMP). Work laid out
// for more threads than the team has (inside another parallel region) is taken as first, first + stride, ...
struct TeamSeat {
  int first = 0, stride = 1;
};
inline TeamSeat team_seat() {
#ifdef _OPENMP
  return {omp_get_thread_num(), omp_get_num_threads()};
#else
  return {};
#endif
}

struct Incidence;
struct Pair;

struct ThreadLayout {
  struct Run {
    std::uint32_t begin, end; // particles begin .. end - 1
  };
  struct Deferred {
    std::uint32_t particle; // has terms from pairs at or after the end of its owner's range:
    std::uint32_t from;     // its incidence entries from .. (its last), in pair order,
    std::uint32_t slot;     // in terms[slot], terms[slot + 1], ...
    std::uint32_t carry;    // its owner's sum in carry[carry] (outside the owner's share), or no_slot
  };
  static constexpr std::uint32_t no_slot = UINT32_MAX;
  static constexpr std::uint32_t carry_bit = 1u << 31; // a store's slot that is carry[slot & ~carry_bit]
  struct Store {
    std::uint32_t pair; // UINT32_MAX: the end of the stores
    // Where the pair's ends i and j take their terms: no_slot the particle's force (added directly), with
    // carry_bit its owner's carried sum (added), else terms[slot] (stored).
    std::uint32_t slot_i, slot_j;
  };
  struct Term { // a pair's force on j and torque on the particle (the pair kernel's b.force, b.torque_*)
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  };
  // A deferred term's cost against a particle's (its integration and drift check), for the shares: about
  // the same (measured on 10,000 relaxed spheres). Only the split depends on it, never a result.
  static constexpr double deferred_work = 1.0;
  // A border reaches this far either side: a Vec3 (24 B) shares a 64-byte cache line only with the Vec3s of
  // the particles up to 2 indices away, so the interior moves no line another thread's pair range reads.
  static constexpr std::uint32_t line_reach = 2;

  std::vector<std::size_t> bounds;    // threads + 1 pair indices; multiples of `align` but the last
  std::vector<Run> owned_runs;        // the owned particles as runs of consecutive indices, by thread
  std::vector<std::size_t> run_start; // threads + 1: thread t's runs are run_start[t] .. run_start[t + 1] - 1
  std::vector<std::size_t> shares;    // threads + 1 particle indices
  std::vector<Deferred> deferred;     // by particle
  std::vector<std::size_t> deferred_start; // threads + 1: thread t's share of `deferred`
  std::vector<Store> stores;               // by pair, then the end (pair UINT32_MAX)
  std::vector<Term> terms;              // zero when laid out; a pair that is not computed keeps +0 (forget())
  std::vector<Term> carry;              // by owner, then particle: +0 again once its share's thread read it
  std::vector<std::size_t> carry_start; // threads + 1: thread t's carried sums
  std::vector<Run> interior_runs, border_runs;           // each share's interior and border, as runs
  std::vector<std::size_t> interior_start, border_start; // threads + 1: thread t's runs
  // After the barrier the borders of all shares, in index order, are cut into `threads` slices of equal
  // work (particles and deferred terms): thread t adds the deferred terms of after_deferred(t) and moves
  // after_runs(t), whichever shares they lie in (no range reads them until the next barrier).
  std::vector<Run> after_runs;
  std::vector<std::size_t> after_start, after_deferred_start; // threads + 1
  int threads = 0;                                            // 0: not built
  std::size_t align = 0;
  std::vector<double> split; // each range's fraction of the pairs (dem/team_balance.hpp)

  // first_pair[k]: particle k's first pair (pairs.size() if it has none); `incidence`: the pairs of each
  // particle in pair order; `fractions`: each range's fraction of the pairs (empty: equal).
  void build(std::span<const std::uint32_t> first_pair, const Incidence& incidence,
             std::span<const Pair> pairs, int team, std::size_t alignment,
             std::span<const double> fractions = {});
  bool fits(int team, std::size_t alignment) const { return threads == team && align == alignment; }
  std::span<const Run> owned(int t) const { return slice(owned_runs, run_start, t); }
  std::span<const Deferred> deferred_of(int t) const { return slice(deferred, deferred_start, t); }
  std::span<const Run> interior(int t) const { return slice(interior_runs, interior_start, t); }
  std::span<const Run> border(int t) const { return slice(border_runs, border_start, t); }
  std::span<const Run> after(int t) const { return slice(after_runs, after_start, t); }
  std::span<const Deferred> after_deferred(int t) const { return slice(deferred, after_deferred_start, t); }
  // The first store at or after pair c.
  const Store* store_from(std::size_t c) const;
  // Pair c is no longer computed (dropped from the contact candidates): its terms +0 again.
  void forget(std::size_t c);

private:
  void lay_out_shares(const std::vector<double>& work, std::span<const Pair> pairs);
  void split_shares();                       // interior_runs and border_runs from the shares and `deferred`
  void split_after();                        // after_runs and its starts from border_runs and `deferred`
  std::size_t share_of(std::size_t k) const; // the share holding particle k
  template <class T>
  static std::span<const T> slice(const std::vector<T>& v, const std::vector<std::size_t>& start, int t) {
    const auto u = static_cast<std::size_t>(t);
    return {v.data() + start[u], v.data() + start[u + 1]};
  }
};

} // namespace wetdem::dem
