#pragma once
// Memory estimated before it is allocated (issue #17: 1e8 spheres, --points 1e8 or a huge table grid ran
// until the allocator failed). An input whose estimate exceeds the memory the machine has available is
// refused, naming both figures, unless the limit is raised (`wetdem --memory-limit GIB ...`).
#include <cstdint>
#include <string_view>

namespace wetdem::io {

// MemAvailable of /proc/meminfo, bytes (0 when unknown: then no check is made).
std::uint64_t available_memory_bytes();

// The limit in force: set_memory_limit's value if set (bytes), else available_memory_bytes().
void set_memory_limit(double bytes); // <= 0: back to the available memory
std::uint64_t memory_limit_bytes();

// Throws InputError "<what> needs about X GiB, more than the Y GiB available ..." when bytes > the limit.
void require_memory(double bytes, std::string_view what);

// Estimates, from README "Memory" (bytes kept per particle, Verlet pair and bridge), rounded up: a relaxed
// DEM particle with its share of about 3 Verlet pairs and their bridges is about 2.5 KiB; 4 KiB leaves room
// for the neighbour search's grid and the output records.
inline constexpr double bytes_per_particle = 4096.0;

} // namespace wetdem::io
