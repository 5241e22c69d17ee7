#pragma once
// The drift of every particle from a reference (dem/pair_list.hpp's ListDrift), in parallel; for the model's
// own sources, built with OpenMP.
#include "dem/deterministic_sum.hpp"
#include "dem/pair_list.hpp"

#include <cstddef>
#include <cstdint>

namespace wetdem::dem {

// The maxima of add(i, d) over every particle i (each adds its drift into d): exact in any order, so the same
// for any thread count.
template <class Add> ListDrift drift_of_all(std::size_t particles, Add add) {
  double disp2 = 0.0, growth = 0.0, radius = 0.0;
  const auto n = static_cast<std::int64_t>(particles);
  // Fixed-size arithmetic only: nothing here can throw.
#pragma omp parallel for schedule(static) reduction(max : disp2, growth, radius) if (go_parallel(particles))
  for (std::int64_t i = 0; i < n; ++i) {
    ListDrift d{disp2, growth, radius};
    add(static_cast<std::size_t>(i), d);
    disp2 = d.displacement2, growth = d.growth, radius = d.max_radius;
  }
  return ListDrift{disp2, growth, radius};
}

} // namespace wetdem::dem
