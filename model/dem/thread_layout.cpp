#include "dem/thread_layout.hpp"

#include <algorithm>

namespace wetdem::dem {

void ThreadLayout::build(std::span<const std::uint32_t> first_pair, std::size_t pairs, int team,
                         std::size_t alignment) {
  threads = team;
  align = alignment;
  const auto nt = static_cast<std::size_t>(team);
  const std::size_t units = (pairs + alignment - 1) / alignment;
  bounds.resize(nt + 1);
  for (std::size_t t = 0; t <= nt; ++t)
    bounds[t] = std::min(pairs, units * t / nt * alignment);
  const std::size_t n = first_pair.size();
  std::vector<std::vector<Run>> by_thread(nt);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t fp = first_pair[k];
    // The range holding fp (the last bound <= fp: empty ranges have equal bounds), or the index share.
    const std::size_t t =
        fp < pairs ? static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), fp) - bounds.begin()) - 1
                   : k * nt / n;
    std::vector<Run>& r = by_thread[t];
    const auto i = static_cast<std::uint32_t>(k);
    if (!r.empty() && r.back().end == i)
      ++r.back().end;
    else
      r.push_back({i, i + 1});
  }
  runs.clear();
  run_start.assign(1, 0);
  for (const std::vector<Run>& r : by_thread) {
    runs.insert(runs.end(), r.begin(), r.end());
    run_start.push_back(runs.size());
  }
}

} // namespace wetdem::dem
