#pragma once
// O(N) neighbour search for polydisperse spheres in the periodic cell (a linked cell list).
//
// find_pairs returns every interacting image pair (i, j, shift) whose surface gap
//   |xj + shift .* L - xi| - (ri + rj)  <=  extra_range
// exactly once: i < j, or i == j with shift lexicographically positive (a sphere touching its own image in a
// small cell). The same two spheres may appear with several shifts when the cell is small (a 2 x 2 x 2 simple
// cubic lattice touches each neighbour on both sides). The order is deterministic and independent of the
// thread count: by i, then j, then shift. extra_range >= 0 is the caller's: a Verlet skin for the DEM, the
// bridge rupture gap for the capillary network (up to a few radii is fine; cost grows with it).
// Shifts refer to the positions as stored (they need not be folded into the cell).
// In a box with walls (Boundary::walls) there are no images: every shift is zero, each pair (i < j) appears
// once, and the grid covers the spheres' bounding box (spheres overlapping a wall are searched too).
#include "dem/cell.hpp"
#include "dem/particles.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem::dem {

// A pair's image shift in 3 bytes (a Pair takes 12 B instead of 20): a pair list's images lie a few cells
// away; one outside [-127, 127] throws InputError. Converts to and from Shift.
class PairShift {
public:
  PairShift() = default;
  PairShift(const Shift& s) { // NOLINT(google-explicit-constructor): a Shift where a Pair takes one
    for (int k = 0; k < 3; ++k) {
      if (s[k] < -127 || s[k] > 127) throw_out_of_range(s[k]);
      v_[static_cast<std::size_t>(k)] = static_cast<std::int8_t>(s[k]);
    }
  }
  operator Shift() const { return {v_[0], v_[1], v_[2]}; } // NOLINT(google-explicit-constructor)
  int operator[](int k) const { return v_[static_cast<std::size_t>(k)]; }
  int x() const { return v_[0]; }
  int y() const { return v_[1]; }
  int z() const { return v_[2]; }
  Shift operator-() const { return -Shift(*this); }
  PairShift& operator+=(const Shift& d) { return *this = Shift(Shift(*this) + d); }
  friend bool operator==(const PairShift& a, const PairShift& b) = default;
  friend bool operator==(const PairShift& a, const Shift& b) { return Shift(a) == b; }

private:
  [[noreturn]] static void throw_out_of_range(int component);
  std::array<std::int8_t, 3> v_{};
};

struct Pair {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
  PairShift shift;
};

bool operator<(const Pair& a, const Pair& b);
bool operator==(const Pair& a, const Pair& b);

// Surface gap of a pair (negative: overlap).
double pair_gap(const Particles& p, const PeriodicCell& cell, const Pair& pr);

// Throws InputError unless extra_range is finite and >= 0.
std::vector<Pair> find_pairs(const Particles& p, const PeriodicCell& cell, double extra_range);

// Reference O(N^2 * images) search with the same contract, for tests.
std::vector<Pair> find_pairs_brute_force(const Particles& p, const PeriodicCell& cell, double extra_range);

} // namespace wetdem::dem
