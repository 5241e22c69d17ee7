#pragma once
// The contact candidates: the pairs of the Verlet list that can touch before the candidates are renewed, a
// second, tighter Verlet level inside the pair list (whose range also covers what extra forces need, e.g. the
// capillary rupture distance, and the list's own skin). The contact kernel computes these pairs only.
//
// Why no bit changes: a pair outside the candidates has no shear history (a pair with one is always taken)
// and a gap > skin at the selection; while contact_candidates_stale() is false it has closed by less, so it
// does not touch: the scalar law gives it +0 force, +0 torques and a zero shear force, and every diagnostic
// skips it. Adding +0 leaves any sum that started at +0 as it is (x + 0 = x for x != -0, and such a sum is
// never -0: in round-to-nearest a sum is -0 only if both terms are), so skipping the pair gives the bits of
// computing it, whatever the candidates are. The pair list itself, and what extra forces see of it, do not
// change.
#include "dem/cell.hpp"
#include "dem/pair_list.hpp"
#include "dem/particles.hpp"
#include "dem/vec.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem::dem {

struct ContactCandidates {
  std::vector<std::uint32_t> pairs;     // indices into the pair list, increasing
  std::vector<Vec3> reference_position; // at the selection (the drift is measured from them)
  std::vector<double> reference_radius;
  Vec3 reference_lengths = Vec3::Ones();
  double skin = 0.0; // selected: gap <= skin or a shear history; infinite: every pair of the list

  // The position in `pairs` of the first candidate at or after pair index c.
  std::size_t lower(std::size_t c) const;
};

// The candidates of `state`'s pair list on the particles as they are, with skin `skin` (> 0, may be
// infinite).
void select_contact_candidates(const Particles& p, const PeriodicCell& cell, const PairState& state,
                               double skin, ContactCandidates& out);

// The drift of particle i from the candidates' reference (as add_drift for the pair list).
Vec3 candidate_scale(const PeriodicCell& cell, const ContactCandidates& c);
inline void add_candidate_drift(const Particles& p, const ContactCandidates& c, const Vec3& scale,
                                std::size_t i, ListDrift& d) {
  add_drift(p, c.reference_position[i], c.reference_radius[i], scale, i, d);
}

// True when a pair outside the candidates may touch: the worst-case closing of a gap since the selection (as
// pair_list_stale bounds it) reaches the candidates' skin, less a margin for the round-off of the gaps.
bool contact_candidates_stale(const ListDrift& drift, const PeriodicCell& cell, const ContactCandidates& c);
// The same from the drift of every particle.
bool contact_candidates_stale(const Particles& p, const PeriodicCell& cell, const ContactCandidates& c);

} // namespace wetdem::dem
