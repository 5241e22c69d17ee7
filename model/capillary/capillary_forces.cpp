#include "capillary/capillary_forces.hpp"

#include <algorithm>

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
  detail::add_bridge_stress(network_.size(), network_.force.data(), network_.ends.normal.data(),
                            network_.branch.data(), stress.sum, force_sum);
  force_sum_ = force_sum;
  add_capillary_forces(network_, builder_.incidence(), p.force);
}

void CapillaryPairForces::permute(std::span<const std::uint32_t> new_from_old) {
  builder_.fusion_history().permute(new_from_old);
  for (std::uint64_t& key : builder_.held_pairs()) // i * 2^32 + j, orientation kept
    key = static_cast<std::uint64_t>(new_from_old[key >> 32]) << 32 | new_from_old[key & 0xffffffffULL];
  std::sort(builder_.held_pairs().begin(), builder_.held_pairs().end());
}

} // namespace wetdem::capillary
