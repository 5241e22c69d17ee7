#pragma once
// The order of a packing's particles (scene key [packing] numbering). The index of a particle decides which
// sphere of a pair is the lower one, which matters only to rules that look at it: [fusion] angle_rule =
// "yade-id-order" (Yade's checkFusion gives the larger filling angle to the interaction's id1). In Yade the
// ids follow the order the spheres were appended (makeCloud's draw order, or the order of a sphere list):
// `generation` keeps the order the packing was built in, `largest-first` sorts by decreasing radius (ties
// in generation order), `shuffled` draws a permutation from the scene seed. Positions, radii and every other
// per-particle field move together; the packing itself (geometry, cell) is unchanged.
#include "dem/packing.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::dem {

enum class Numbering { generation, largest_first, shuffled };
Numbering parse_numbering(const std::string& name); // InputError naming the allowed values
std::string to_string(Numbering n);

// order[k]: the old index of the particle that becomes particle k. generation: the identity. shuffled: a
// Fisher-Yates permutation from mt19937_64 seeded with `seed` (its own stream, portable across standard
// libraries: no std::shuffle or std::uniform_int_distribution).
std::vector<std::size_t> particle_order(const Particles& p, Numbering n, std::uint64_t seed);

// Reorders every per-particle field of `p` so that new particle k is old particle order[k]. InputError
// unless order is a permutation of the particles.
void renumber(Particles& p, const std::vector<std::size_t>& order);

} // namespace wetdem::dem
