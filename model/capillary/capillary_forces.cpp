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

HookThreads::Policy& HookThreads::policy() {
  static Policy p = Policy::faster;
  return p;
}

int HookThreads::pick(int most) {
  counted_ = most > 1 && policy() == Policy::faster;
  if (most <= 1 || policy() == Policy::all) return most;
  if (policy() == Policy::one) return 1;
  if (warm_ < warm_calls) return most;
  if (call_ < 2 * trial_calls) return call_ < trial_calls ? most : 1;
  return one_ ? 1 : most;
}

void HookThreads::record(int threads, double seconds) {
  if (!counted_) return;
  if (warm_ < warm_calls) {
    ++warm_;
    return;
  }
  if (call_ < 2 * trial_calls) {
    double& best = threads == 1 ? best_one_ : best_all_;
    if (call_ % trial_calls == 0 || seconds < best) best = seconds; // the first call of each choice
    if (threads == 1) ++trials_one_;
  }
  if (++call_ == 2 * trial_calls) one_ = best_one_ < best_all_;
  if (call_ == 2 * trial_calls + run_calls) call_ = 0;
}

void CapillaryPairForces::add(const dem::ForceContext& ctx, dem::Particles& p,
                              dem::StressAccumulator& stress) {
  const int most = omp_get_max_threads();
  if (most == 1) return add_on_this_team(ctx, p, stress); // nothing to choose, nothing timed
  const int threads = threads_.pick(most);
  const auto start = std::chrono::steady_clock::now();
  if (threads == most) {
    add_on_this_team(ctx, p, stress);
  } else { // the builder's, the fusion count's and the forces' regions on one thread
    omp_set_num_threads(threads);
    try {
      add_on_this_team(ctx, p, stress);
    } catch (...) {
      omp_set_num_threads(most);
      throw;
    }
    omp_set_num_threads(most);
  }
  threads_.record(threads, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void CapillaryPairForces::add_on_this_team(const dem::ForceContext& ctx, dem::Particles& p,
                                           dem::StressAccumulator& stress) {
  // Forces need only the law, fusion and eq. (6); eq. (5) (volumes) is left to the record of the relaxed
  // state.
  builder_.build_forces(law_, p.radius, CandidateView(ctx.pairs, ctx.cell, p.position), suction_, settings_,
                        network_);
  // The force sum and the stress serial in bridge order (deterministic sums); F n formed again for the
  // particles' sums (no per-bridge array of it: 24 B per bridge, README "Memory").
  double force_sum = 0.0;
  // Bridges in the DEM's pair order (increasing i, j >= i): the particles' forces in one pass over them. On
  // one thread the stress in the same pass; on more, the stress (serial in bridge order) and the forces at
  // the same time, one task each, taken by the first free thread (a late thread leaves both to the other).
  // Out of order: the stress serial, then the forces per particle in parallel. The same bits on every path.
  const std::size_t nb = network_.size();
  const bool one_thread = omp_get_max_threads() == 1 || !dem::go_parallel(nb);
  const auto stress_of_bridges = [&] {
    detail::add_bridge_stress(nb, network_.force.data(), network_.ends.normal.data(), network_.branch.data(),
                              stress.sum, force_sum);
  };
  if (!detail::sorted_by_first_end(network_.ends)) {
    stress_of_bridges();
    add_capillary_forces(network_, builder_.incidence(), p.force);
  } else if (one_thread) {
    detail::add_sorted_bridge_forces(network_, p.force.data(), stress.sum, force_sum);
  } else {
#pragma omp parallel for schedule(dynamic, 1) num_threads(2)
    for (int task = 0; task < 2; ++task) // fixed-size arithmetic only: nothing here can throw
      if (task == 0)
        detail::add_sorted_particle_forces(network_, p.force.data());
      else
        stress_of_bridges();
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
