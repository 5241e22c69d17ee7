#include "dem/team_balance.hpp"

#include <algorithm>
#include <numeric>

namespace wetdem::dem {

std::vector<double> team_fractions(const TeamBalance& b, int team) {
  const auto nt = static_cast<std::size_t>(team);
  if (b.split.size() == nt) return b.split;
  return std::vector<double>(nt, 1.0 / static_cast<double>(team));
}

bool rebalanced(std::span<const double> split, std::span<const double> busy, std::span<double> next) {
  const std::size_t nt = busy.size();
  if (nt < 2 || split.size() != nt || next.size() != nt) return false;
  if (std::any_of(busy.begin(), busy.end(), [](double b) { return !(b > 0.0); })) return false;
  const double mean = std::accumulate(busy.begin(), busy.end(), 0.0) / static_cast<double>(nt);
  if (*std::max_element(busy.begin(), busy.end()) <= mean * (1.0 + TeamBalance::tolerance)) return false;
  for (std::size_t t = 0; t < nt; ++t)
    next[t] = split[t] / busy[t]; // thread t's speed: its fraction of the pairs per second
  const double lo = TeamBalance::least / static_cast<double>(nt);
  const double hi = (2.0 - TeamBalance::least) / static_cast<double>(nt);
  // Normalised and clamped to [lo, hi] a few times (the others share what a clamped one leaves), then
  // normalised.
  for (int pass = 0; pass < 3; ++pass) {
    const double sum = std::accumulate(next.begin(), next.end(), 0.0);
    for (double& f : next)
      f = std::clamp(f / sum, lo, hi);
  }
  const double sum = std::accumulate(next.begin(), next.end(), 0.0);
  for (double& f : next)
    f /= sum;
  return true;
}

} // namespace wetdem::dem
