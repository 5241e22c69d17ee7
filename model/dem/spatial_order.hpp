#pragma once
// Spatial order of the particles in memory (scene key spatial_order of [preparation] and [relaxation]).
// With `morton` (or `hilbert`), the DEM re-sorts its particles along a Morton (Z-order) or a Hilbert curve at
// every neighbour-list rebuild, so that spheres close in space sit close in memory: the pair loop and the per-particle sums then
// read nearby memory instead of jumping through the whole packing (measured: README "Performance").
//
// The order is a pure function of the folded positions at the rebuild: the key of each sphere is the
// interleaved bits of its 21-bit grid coordinates in the positions' bounding box, ties broken by the
// original id. It does not depend on the order before the sort nor on how often it ran, so a run restarted
// from a snapshot computes it again from the snapshot's reference positions (those of the last rebuild).
//
// What it changes: the memory slot of each particle (never its original id, which outputs and id-dependent
// rules keep using), and so the order of the terms of every sum over pairs or particles; each pair's own
// force is bitwise the same (pairs keep their orientation by original id), the sums move by round-off.
#include "dem/particles.hpp"
#include "dem/vec.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace wetdem::dem {

enum class SpatialOrder { none, morton, hilbert };
SpatialOrder parse_spatial_order(const std::string& name); // InputError naming the allowed values
std::string to_string(SpatialOrder o);

// The Morton key of x in the box [lo, lo + extent] (21 bits per axis, 63 in all).
std::uint64_t morton_key(const Vec3& x, const Vec3& lo, const Vec3& extent);
// The Hilbert key of x in the same grid (Skilling 2004, "Programming the Hilbert curve"): consecutive keys
// are neighbouring grid cells, without the Z curve's jumps.
std::uint64_t hilbert_key(const Vec3& x, const Vec3& lo, const Vec3& extent);

// order[k]: the index (into `position` and `ids`) of the particle that goes to slot k, by increasing key
// (curve: morton or hilbert) of its position in the positions' bounding box, ties by increasing ids[index].
std::vector<std::uint32_t> curve_order(std::span<const Vec3> position, std::span<const std::uint32_t> ids,
                                       SpatialOrder curve);
inline std::vector<std::uint32_t> morton_order(std::span<const Vec3> position,
                                               std::span<const std::uint32_t> ids) {
  return curve_order(position, ids, SpatialOrder::morton);
}

// inverse[order[k]] = k.
std::vector<std::uint32_t> inverse_permutation(std::span<const std::uint32_t> order);

// out[k] = v[order[k]].
template <class T> void apply_order(std::vector<T>& v, std::span<const std::uint32_t> order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    out[k] = v[order[k]];
  v = std::move(out);
}

// Every per-particle field of p (positions, velocities, forces, radii, masses, inertias, fixed flags) by
// `order`: new slot k holds old slot order[k].
void apply_order(Particles& p, std::span<const std::uint32_t> order);

} // namespace wetdem::dem
