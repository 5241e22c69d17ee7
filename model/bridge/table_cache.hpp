#pragma once
// The table law's per-thread cache of suction slices (bridge/table.hpp SuctionSlice). What it holds changes
// only the cost of a lookup, never its result (the slice and the direct path are bitwise equal).
#include "bridge/table.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace wetdem::bridge::table_kernels {

// Per-thread cache of slices: a suction s = Su r_s / gamma gets its slice once `slice_after` lookups at it
// have been counted (a DEM step evaluates all bridges at one Su: one s per particle size, so a mono-, bi- or
// tridisperse packing keeps one slice per size); lookups at other suctions take the direct path. Both paths
// give identical results, so what the cache holds changes only the cost. A continuous size distribution has
// an s per particle: the counts of its suctions push each other out and its lookups stay direct.
struct SliceCache {
  static constexpr int slots = 4; // slices kept (least recently used replaced)
  static constexpr int sets = 16; // suctions being counted: 2-way set-associative by a hash of s
  static constexpr int slice_after = 64;
  static constexpr std::uint64_t in_use = 1024;
  struct Candidate {
    std::uint64_t id = 0, used = 0;
    double s = 0;
    int count = 0;
  };
  SuctionSlice slice[slots];
  std::uint64_t slot_id[slots] = {}; // the keys of the slices, side by side for the scan
  double slot_s[slots] = {};
  std::uint64_t slice_used[slots] = {};
  Candidate candidate[sets][2];
  std::uint64_t clock = 0;

  // The slice for s if it is (or now becomes) cached, else nullptr.
  const SuctionSlice* find(const BridgeTable& t, std::uint64_t id, double s) {
    ++clock;
    for (int i = 0; i < slots; ++i)
      if (slot_s[i] == s && slot_id[i] == id) {
        slice_used[i] = clock;
        return &slice[i];
      }
    Candidate* set = candidate[(std::bit_cast<std::uint64_t>(s) * 0x9e3779b97f4a7c15ULL) >> 60];
    Candidate* c = set[0].id == id && set[0].s == s   ? &set[0]
                   : set[1].id == id && set[1].s == s ? &set[1]
                   : set[0].used <= set[1].used       ? &set[0]
                                                      : &set[1];
    if (!(c->id == id && c->s == s)) *c = {id, 0, s, 0};
    c->used = clock;
    if (++c->count < slice_after) return nullptr;
    // No slice is replaced while in use (asked for within the last `in_use` look-ups): more suctions in turn
    // than slots (queries over many suctions) would otherwise rebuild slices over and over.
    const int victim = static_cast<int>(std::min_element(slice_used, slice_used + slots) - slice_used);
    if (slice_used[victim] != 0 && clock - slice_used[victim] < in_use) return nullptr;
    c->count = 0;
    make_suction_slice(t, s, slice[victim]);
    slice[victim].table_id = slot_id[victim] = id;
    slot_s[victim] = s;
    slice_used[victim] = clock;
    return &slice[victim];
  }
};

// The calling thread's cache.
SliceCache& thread_slice_cache();

// The cached slice of the current run of batch queries at one suction: the cache is asked once a run, but a
// miss asks again at every query (the count of misses is what builds the slice).
struct SliceRun {
  SliceCache& cache;
  double s = std::nan("");
  const SuctionSlice* slice = nullptr;
  bool holds(double suction) const { return suction == s && slice; }
  const SuctionSlice* find(const BridgeTable& t, std::uint64_t id, double suction) {
    slice = cache.find(t, id, suction);
    s = suction;
    return slice;
  }
};

} // namespace wetdem::bridge::table_kernels
