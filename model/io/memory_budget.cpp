#include "io/memory_budget.hpp"

#include "core/errors.hpp"

#include <atomic>
#include <cstdio>
#include <fstream>
#include <string>

namespace wetdem::io {

namespace {
std::atomic<double> limit_override{0.0};

std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return buf;
}
} // namespace

std::uint64_t available_memory_bytes() {
  std::ifstream f("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (f >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return 0;
}

void set_memory_limit(double bytes) {
  limit_override.store(bytes > 0.0 ? bytes : 0.0);
}

std::uint64_t memory_limit_bytes() {
  const double o = limit_override.load();
  return o > 0.0 ? static_cast<std::uint64_t>(o) : available_memory_bytes();
}

void require_memory(double bytes, std::string_view what) {
  const std::uint64_t limit = memory_limit_bytes();
  if (limit == 0 || bytes <= static_cast<double>(limit)) return;
  const bool overridden = limit_override.load() > 0.0;
  throw InputError(std::string(what) + " needs about " + gib(bytes) + ", more than the " +
                   gib(static_cast<double>(limit)) +
                   (overridden ? " of --memory-limit" : " this machine has available (MemAvailable)") +
                   "; reduce it, or raise the limit with `wetdem --memory-limit GIB ...`");
}

} // namespace wetdem::io
