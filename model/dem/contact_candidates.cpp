#include "dem/contact_candidates.hpp"

#include "dem/drift_of_all.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::dem {

std::size_t ContactCandidates::lower(std::size_t c) const {
  return static_cast<std::size_t>(std::lower_bound(pairs.begin(), pairs.end(), c) - pairs.begin());
}

void select_contact_candidates(const Particles& p, const PeriodicCell& cell, const PairState& state,
                               double skin, ContactCandidates& out) {
  const bool every = !std::isfinite(skin);
  out.pairs.clear();
  for (std::size_t c = 0; c < state.pairs.size(); ++c)
    if (every || state.shear_force[c] != Vec3::Zero() || pair_gap(p, cell, state.pairs[c]) <= skin)
      out.pairs.push_back(static_cast<std::uint32_t>(c));
  out.reference_position = p.position;
  out.reference_radius = p.radius;
  out.reference_lengths = cell.lengths();
  out.skin = skin;
}

Vec3 candidate_scale(const PeriodicCell& cell, const ContactCandidates& c) {
  return cell.periodic() ? Vec3(cell.lengths().cwiseQuotient(c.reference_lengths)) : Vec3(Vec3::Ones());
}

bool contact_candidates_stale(const ListDrift& drift, const PeriodicCell& cell, const ContactCandidates& c) {
  if (!std::isfinite(c.skin)) return false; // every pair of the list
  // A pair outside is at most 2 rmax + skin long at the selection (longer ones close by the strain no sooner:
  // (1 - strain) gap > the rest for every gap > skin once it holds at skin). The margin covers the round-off
  // of the selected gaps and of this bound, ~1e-16 of the lengths, many times over.
  const double reach = 2.0 * drift.max_radius + c.skin;
  return worst_gap_closing(drift, largest_strain(candidate_scale(cell, c)), reach) > c.skin - 1e-12 * reach;
}

bool contact_candidates_stale(const Particles& p, const PeriodicCell& cell, const ContactCandidates& c) {
  const Vec3 scale = candidate_scale(cell, c);
  const ListDrift drift =
      drift_of_all(p.size(), [&](std::size_t i, ListDrift& d) { add_candidate_drift(p, c, scale, i, d); });
  return contact_candidates_stale(drift, cell, c);
}

} // namespace wetdem::dem
