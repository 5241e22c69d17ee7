#include "bridge/table_cache.hpp"

namespace wetdem::bridge::table_kernels {

// Not inlined: the compiler would otherwise recompute the thread-local address (a call in a shared
// library) at every use inside evaluate_many's loop.
[[gnu::noinline]] SliceCache& thread_slice_cache() {
  thread_local SliceCache cache;
  return cache;
}

} // namespace wetdem::bridge::table_kernels
