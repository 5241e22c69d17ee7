#include "dem/pair_list.hpp"

#include "core/errors.hpp"
#include "dem/drift_of_all.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace wetdem::dem {

Vec3 reference_scale(const PeriodicCell& cell, const PairState& state) {
  // A periodic cell maps positions affinely with its lengths; walls move alone (the particles stay).
  return cell.periodic() ? Vec3(cell.lengths().cwiseQuotient(state.reference_lengths)) : Vec3(Vec3::Ones());
}

bool pair_list_stale(const Particles& p, const PeriodicCell& cell, const PairState& state, double skin,
                     double range) {
  const Vec3 scale = reference_scale(cell, state);
  const ListDrift drift =
      drift_of_all(p.size(), [&](std::size_t i, ListDrift& d) { add_drift(p, state, scale, i, d); });
  return pair_list_stale(drift, cell, state, skin, range);
}

bool pair_list_stale(const ListDrift& drift, const PeriodicCell& cell, const PairState& state, double skin,
                     double range) {
  // Worst case: two particles approach by 2 * max displacement, an affine strain shortens a pair of length
  // up to (2 rmax + range) by |scale - 1| of it, and both radii grow.
  const double strain = largest_strain(reference_scale(cell, state));
  const double reach = 2.0 * drift.max_radius + state.range;
  if (worst_gap_closing(drift, strain, reach) > skin - (range - state.range)) return true;
  if (cell.periodic()) return false;
  const double disp = std::sqrt(drift.displacement2), growth = drift.growth;
  // A sphere-wall gap closes by the sphere's displacement, its growth and the wall's travel.
  const Vec3 low = (cell.origin() - state.reference_origin).cwiseAbs();
  const Vec3 high =
      (cell.origin() + cell.lengths() - state.reference_origin - state.reference_lengths).cwiseAbs();
  return disp + growth + std::max(low.maxCoeff(), high.maxCoeff()) > skin;
}

namespace {
// Candidate sphere-wall contacts within the skin; shear history carried over (particle indices do not change:
// a box does not refold positions).
void rebuild_wall_contacts(const Particles& p, const PeriodicCell& cell, double skin, PairState& state) {
  std::vector<WallContact> fresh = find_wall_contacts(p, cell, skin);
  std::vector<Vec3> shear(fresh.size(), Vec3::Zero());
  std::size_t h = 0;
  for (std::size_t c = 0; c < fresh.size(); ++c) {
    while (h < state.wall_contacts.size() && state.wall_contacts[h] < fresh[c])
      ++h;
    if (h < state.wall_contacts.size() && state.wall_contacts[h] == fresh[c])
      shear[c] = state.wall_shear_force[h];
  }
  state.wall_contacts = std::move(fresh);
  state.wall_shear_force = std::move(shear);
  state.reference_origin = cell.origin();
}
} // namespace

Pair slot_order_key(const Pair& pr) {
  return pr.i <= pr.j ? pr : Pair{pr.j, pr.i, Shift(-pr.shift)};
}

void rebuild_pair_list(Particles& p, const PeriodicCell& cell, double range, double skin, PairState& state,
                       std::span<const std::uint32_t> ids) {
  // Fold positions into the cell; an old pair (i, j, s) becomes (i, j, s + moved_j - moved_i).
  std::vector<Shift> moved(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    p.position[i] = cell.wrap(p.position[i], &moved[i]);
  std::vector<std::pair<Pair, Vec3>> history;
  for (std::size_t c = 0; c < state.pairs.size(); ++c) {
    if (state.shear_force[c] == Vec3::Zero()) continue;
    Pair pr = state.pairs[c];
    pr.shift += moved[pr.j] - moved[pr.i];
    history.emplace_back(slot_order_key(pr), state.shear_force[c]);
  }
  std::sort(history.begin(), history.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  state.range = range;
  state.pairs = find_pairs(p, cell, state.range);
  state.shear_force.assign(state.pairs.size(), Vec3::Zero());
  auto h = history.begin();
  for (std::size_t c = 0; c < state.pairs.size() && h != history.end(); ++c) {
    while (h != history.end() && h->first < state.pairs[c])
      ++h;
    if (h != history.end() && h->first == state.pairs[c]) state.shear_force[c] = h->second;
  }
  if (!ids.empty()) // orientation by original id: the shear force on j is that of the same end as before
    for (Pair& pr : state.pairs)
      if (ids[pr.i] > ids[pr.j]) pr = Pair{pr.j, pr.i, Shift(-pr.shift)};
  state.reference_position = p.position;
  state.reference_radius = p.radius;
  state.reference_lengths = cell.lengths();
  if (!cell.periodic()) rebuild_wall_contacts(p, cell, skin, state);
}

void Incidence::build(std::span<const Pair> pairs, std::size_t particles) {
  const std::size_t np = pairs.size();
  require_input(np <= max_pairs, "number of Verlet pairs", static_cast<double>(np),
                "must be at most 2^31 - 1 (32-bit signed incidence entries)");
  start.assign(particles + 1, 0);
  for (const Pair& pr : pairs) {
    ++start[pr.i + 1];
    ++start[pr.j + 1];
  }
  for (std::size_t k = 0; k < particles; ++k)
    start[k + 1] += start[k];
  entries.resize(2 * np);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t c = 0; c < np; ++c) {
    const auto sc = static_cast<std::int32_t>(c + 1);
    entries[fill[pairs[c].i]++] = sc;
    entries[fill[pairs[c].j]++] = -sc;
  }
}

} // namespace wetdem::dem
