#pragma once
// Sums whose result does not depend on the OpenMP thread count: fixed chunks of `chunk` terms are summed in
// parallel (each chunk sequentially) and the chunk sums are then added in chunk order.
#include "core/parallel_errors.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem::dem {

inline constexpr std::size_t sum_chunk = 2048;

// Loops over fewer items than this run on one thread (a parallel region costs more than it saves on small
// packings, and much more when the cores are shared). Tests lower it to exercise the threads.
inline std::size_t& parallel_min_items() {
  static std::size_t n = 4096;
  return n;
}
inline bool go_parallel(std::size_t items) {
  return items >= parallel_min_items();
}

// chunk(lo, hi, acc) adds the terms lo .. hi - 1 into acc, in order (acc starts value-initialised: T{} or a
// zero matrix via `zero`); the chunks are [c sum_chunk, (c + 1) sum_chunk). An exception thrown by a chunk is
// rethrown after the parallel loop (core/parallel_errors.hpp).
template <class T, class Chunk> T deterministic_chunk_sum(std::size_t n, const T& zero, Chunk chunk) {
  const std::size_t chunks = (n + sum_chunk - 1) / sum_chunk;
  std::vector<T> partial(chunks, zero);
  ParallelErrors errors;
#pragma omp parallel for schedule(static) if (go_parallel(n))
  for (std::int64_t c = 0; c < static_cast<std::int64_t>(chunks); ++c)
    errors.run(c, [&] {
      const std::size_t lo = static_cast<std::size_t>(c) * sum_chunk;
      T acc = zero;
      chunk(lo, std::min(n, lo + sum_chunk), acc);
      partial[static_cast<std::size_t>(c)] = acc;
    });
  errors.rethrow();
  T total = zero;
  for (const T& p : partial)
    total += p;
  return total;
}

// term(k, acc) adds term k into acc: deterministic_chunk_sum term by term.
template <class T, class Term> T deterministic_sum(std::size_t n, const T& zero, Term term) {
  return deterministic_chunk_sum(n, zero, [&](std::size_t lo, std::size_t hi, T& acc) {
    for (std::size_t k = lo; k < hi; ++k)
      term(k, acc);
  });
}

} // namespace wetdem::dem
