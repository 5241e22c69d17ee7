#include "capillary/capillary_forces.hpp"

#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <omp.h>

namespace wetdem::capillary {

CapillaryPairForces::CapillaryPairForces(const bridge::BridgeLaw& law, const CapillarySettings& settings,
                                         double suction, double largest_radius)
    : law_(law), settings_(settings), suction_(suction),
      range_(bridge_search_range(law, largest_radius, suction, settings) +
             settings.contact_tolerance * largest_radius) {}

void CapillaryPairForces::add(const dem::ForceContext& ctx, dem::Particles& p,
                              dem::StressAccumulator& stress) {
  // Forces need only the law, fusion and eq. (6); eq. (5) (volumes) is left to the record of the relaxed
  // state.
  builder_.build_forces(law_, p.radius, CandidateView(ctx.pairs, ctx.cell, p.position), suction_, settings_,
                        network_);
  // The force sum and the stress serial in bridge order (deterministic sums); F n formed again for the
  // particles' sums (no per-bridge array of it: 24 B per bridge, README "Memory").
  double force_sum = 0.0;
  // One thread, bridges in the DEM's pair order: the stress and the particles' forces in one pass; else the
  // stress serial, the forces per particle in parallel (the same bits either way).
  const bool one_thread = omp_get_max_threads() == 1 || !dem::go_parallel(network_.size());
  if (one_thread && detail::sorted_by_first_end(network_.ends)) {
    detail::add_sorted_bridge_forces(network_, p.force.data(), stress.sum, force_sum);
  } else {
    detail::add_bridge_stress(network_.size(), network_.force.data(), network_.ends.normal.data(),
                              network_.branch.data(), stress.sum, force_sum);
    add_capillary_forces(network_, builder_.incidence(), p.force);
  }
  force_sum_ = force_sum;
}

void CapillaryPairForces::permute(std::span<const std::uint32_t> new_from_old) {
  builder_.fusion_history().permute(new_from_old);
  for (std::uint64_t& key : builder_.held_pairs()) // i * 2^32 + j, orientation kept
    key = static_cast<std::uint64_t>(new_from_old[key >> 32]) << 32 | new_from_old[key & 0xffffffffULL];
  std::sort(builder_.held_pairs().begin(), builder_.held_pairs().end());
}

} // namespace wetdem::capillary
