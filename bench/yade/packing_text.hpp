#pragma once
// The packing text file shared by the wetdem and Yade sides of the benchmark: '#' comment lines, one of them
//   # cell LX LY LZ
// (periodic cell edge lengths, m), then one sphere per line, "x y z r" in metres, positions in [0, L).
#include "dem/packing.hpp"

#include <string>

namespace wetdem::bench {

// 17 significant digits: an exact round trip.
std::string exact(double v);

// Writes (atomically, io/atomic_file.hpp) with 17 significant digits (exact round trip). Throws InputError if the file cannot be written.
void write_packing_text(const std::string& path, const dem::Packing& packing);

// Throws InputError naming the file and line on a missing cell line, a malformed line or a bad radius.
dem::Packing read_packing_text(const std::string& path);

} // namespace wetdem::bench
