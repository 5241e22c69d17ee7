#include "dem/packing_numbering.hpp"

#include "core/errors.hpp"
#include "dem/spatial_order.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

namespace wetdem::dem {

Numbering parse_numbering(const std::string& name) {
  if (name == "generation") return Numbering::generation;
  if (name == "largest-first") return Numbering::largest_first;
  if (name == "shuffled") return Numbering::shuffled;
  throw InputError("numbering '" + name + "': allowed are generation, largest-first, shuffled");
}

std::string to_string(Numbering n) {
  switch (n) {
  case Numbering::generation:
    return "generation";
  case Numbering::largest_first:
    return "largest-first";
  case Numbering::shuffled:
    return "shuffled";
  }
  return "generation";
}

std::vector<std::size_t> particle_order(const Particles& p, Numbering n, std::uint64_t seed) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (n == Numbering::largest_first) {
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return p.radius[a] > p.radius[b]; });
  } else if (n == Numbering::shuffled) {
    // Its own stream: the packing's draws (seeded with the same seed) are not shifted by it.
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
    for (std::size_t k = order.size(); k > 1; --k) {
      // an unbiased index in [0, k): rejection of the top of the range
      const std::uint64_t bound = static_cast<std::uint64_t>(k);
      const std::uint64_t limit =
          std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
      std::uint64_t x = rng();
      while (x >= limit)
        x = rng();
      std::swap(order[k - 1], order[static_cast<std::size_t>(x % bound)]);
    }
  }
  return order;
}

void renumber(Particles& p, const std::vector<std::size_t>& order) {
  const std::size_t n = p.size();
  std::vector<char> seen(n, 0);
  bool ok = order.size() == n;
  for (std::size_t k = 0; ok && k < n; ++k) {
    ok = order[k] < n && !seen[order[k]];
    if (ok) seen[order[k]] = 1;
  }
  require_input(ok, "particle order", static_cast<double>(order.size()),
                "a permutation of the packing's particles");
  const std::vector<std::uint32_t> slots(order.begin(), order.end()); // below 2^32: particle indices
  apply_order(p, slots);
}

} // namespace wetdem::dem
