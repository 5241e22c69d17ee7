#pragma once
// The Verlet pair list of the DEM with its shear history: built within a range (the skin plus what an extra
// force needs), kept while no contact can have been missed, rebuilt with the shear forces of surviving pairs
// carried over. In a box (Boundary::walls) it also holds the candidate sphere-wall contacts within the skin.
#include "dem/cell.hpp"
#include "dem/neighbours.hpp"
#include "dem/particles.hpp"
#include "dem/vec.hpp"
#include "dem/walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace wetdem::dem {

// The complete dynamic state (what a restart needs besides the particles and the cell).
struct PairState {
  std::vector<Pair> pairs;              // the Verlet list, sorted
  std::vector<Vec3> shear_force;        // per pair: shear force on j, N (zero when not in contact)
  std::vector<Vec3> reference_position; // positions at the last rebuild (skin criterion)
  std::vector<double> reference_radius;
  Vec3 reference_lengths = Vec3::Ones();
  double range = 0.0; // pair list range (skin + extra) used at the last rebuild
  // Walls only (empty / zero in a periodic cell):
  std::vector<WallContact> wall_contacts; // candidate sphere-wall contacts (gap <= skin), sorted
  std::vector<Vec3> wall_shear_force;     // per wall contact: shear force on the particle, N
  Vec3 reference_origin = Vec3::Zero();   // box origin at the last rebuild
};

// True when a contact may have been missed since the last rebuild: the worst-case closing of any gap
// (displacements, affine strain of a periodic cell, radius growth, wall travel) exceeds what the skin leaves
// beyond `range` (the range the list would be built with now).
bool pair_list_stale(const Particles& p, const PeriodicCell& cell, const PairState& state, double skin,
                     double range);

// What pair_list_stale reads of the particles, as maxima over some of them (so any split of the particles
// gives the same values, combined in any order): squared displacement from the reference position (scaled
// by the cell's change since the rebuild), radius growth, radius.
struct ListDrift {
  double displacement2 = 0.0, growth = 0.0, max_radius = 0.0;
  void merge(const ListDrift& o) {
    displacement2 = std::max(displacement2, o.displacement2);
    growth = std::max(growth, o.growth);
    max_radius = std::max(max_radius, o.max_radius);
  }
};
// The scale of the reference positions: new / reference cell lengths (periodic), else ones.
Vec3 reference_scale(const PeriodicCell& cell, const PairState& state);
inline void add_drift(const Particles& p, const Vec3& reference_position, double reference_radius,
                      const Vec3& scale, std::size_t i, ListDrift& d) {
  d.displacement2 =
      std::max(d.displacement2, (p.position[i] - reference_position.cwiseProduct(scale)).squaredNorm());
  d.growth = std::max(d.growth, p.radius[i] - reference_radius);
  d.max_radius = std::max(d.max_radius, p.radius[i]);
}
inline void add_drift(const Particles& p, const PairState& state, const Vec3& scale, std::size_t i,
                      ListDrift& d) {
  add_drift(p, state.reference_position[i], state.reference_radius[i], scale, i, d);
}
// The worst-case closing of the gap of a pair up to `reach` long since the reference: the two particles
// approach by 2 * max displacement, an affine strain (the largest |scale - 1|) shortens it by strain * reach,
// and both radii grow.
inline double worst_gap_closing(const ListDrift& d, double strain, double reach) {
  return 2.0 * std::sqrt(d.displacement2) + strain * reach + 2.0 * d.growth;
}
inline double largest_strain(const Vec3& scale) {
  return (scale - Vec3::Ones()).cwiseAbs().maxCoeff();
}
// pair_list_stale from the drift of every particle.
bool pair_list_stale(const ListDrift& drift, const PeriodicCell& cell, const PairState& state, double skin,
                     double range);

// Folds the positions into the cell, finds every pair within `range` and, in a box, every sphere-wall
// contact within `skin`; the shear force of each surviving pair (wall contact) is carried over.
// `ids` (empty: the identity) are the particles' original ids (dem/spatial_order.hpp): each pair is then
// oriented by them, i the lower original id (a self-image pair as found), and the list keeps find_pairs'
// order, by slot_order_key. With the identity that is the sorted order of Pair's operator<.
void rebuild_pair_list(Particles& p, const PeriodicCell& cell, double range, double skin, PairState& state,
                       std::span<const std::uint32_t> ids = {});

// The pair as find_pairs gives it in memory order: i <= j (i == j: the self-image pair itself), the shift
// negated when i and j are swapped. The pair list is sorted by this key; two pairs with equal keys are the
// same image pair.
Pair slot_order_key(const Pair& pr);

// Pairs of each particle in pair order (CSR): pairs of particle k are entries[start[k] .. start[k + 1]),
// each the pair index + 1 when k is i of the pair and -(index + 1) when k is j. Deterministic per-particle
// sums walk them in this order.
struct Incidence {
  std::vector<std::uint32_t> start;
  std::vector<std::int32_t> entries;
  // Throws InputError for more than max_pairs pairs (their signed entries would not fit).
  void build(std::span<const Pair> pairs, std::size_t particles);
  static constexpr std::size_t max_pairs = 0x7fffffff;
};

} // namespace wetdem::dem
