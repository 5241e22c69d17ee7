#pragma once
// Who does what in the parallel region of a lean DEM step (dem/simulation.hpp): thread t computes the pairs
// bounds[t] .. bounds[t + 1] - 1 (equal counts) and owns the particles whose first pair (in pair order) lies
// in that range, plus the pair-less particles of its share of the indices. The owner zeroes its particles'
// forces and adds their terms of its own pairs as the pair loop goes; the terms of later ranges are stored
// and added, after a barrier, in pair order by whichever thread moves the particle (an equal share of the
// indices each): every particle's force is summed in pair order, as one thread sums it. The layout depends on
// the pair list and the team alone; no result depends on it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace wetdem::dem {

struct ThreadLayout {
  struct Run {
    std::uint32_t begin, end; // particles begin .. end - 1
  };
  std::vector<std::size_t> bounds;    // threads + 1 pair indices; multiples of `align` but the last
  std::vector<Run> runs;              // the owned particles as runs of consecutive indices, by thread
  std::vector<std::size_t> run_start; // threads + 1: thread t's runs are run_start[t] .. run_start[t + 1] - 1
  int threads = 0;                    // 0: not built
  std::size_t align = 0;

  // first_pair[k]: particle k's first pair (`pairs` if it has none).
  void build(std::span<const std::uint32_t> first_pair, std::size_t pairs, int team, std::size_t alignment);
  bool fits(int team, std::size_t alignment) const { return threads == team && align == alignment; }
  std::span<const Run> owned(int t) const {
    return {runs.data() + run_start[static_cast<std::size_t>(t)],
            runs.data() + run_start[static_cast<std::size_t>(t) + 1]};
  }
};

} // namespace wetdem::dem
