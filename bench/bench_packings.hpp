#pragma once
// The benchmarks' packings, prepared one way for all of them (bench_dem, bench_relaxed_step, yade_prep): a
// loose random packing expanded to a confining stress, then tiled periodically to the benchmark's size.
#include "dem/packing.hpp"
#include "dem/preparation.hpp"
#include "dem/simulation.hpp"

#include <cstdint>
#include <numbers>
#include <utility>

namespace wetdem::bench {

// Radius expansion of `start` to `stress` Pa at 0.5 deg generation friction, equilibrium at unbalanced force
// 0.05 and stress within 5 % (dem::expand_radii_to_stress, servo gain 1e-4). `result` (if given) says whether
// and after how many steps it converged.
inline dem::Packing expanded_to_stress(dem::Packing start, double stress, std::int64_t max_steps,
                                       dem::PreparationResult* result = nullptr) {
  dem::Simulation sim(std::move(start), dem::ContactLaw{});
  dem::ContactLaw generation;
  generation.friction_angle = 0.5 * std::numbers::pi / 180.0;
  sim.set_law(generation);
  dem::EquilibriumCriterion c;
  c.unbalanced_force = 0.05;
  c.stress_tolerance = 0.05;
  const dem::PreparationResult r = dem::expand_radii_to_stress(sim, stress, c, max_steps, 1e-4);
  if (result) *result = r;
  return sim.packing();
}

// `base` repeated kx x ky x kz times in a cell of kx x ky x kz its edges (positions wrapped into the cell
// first).
inline dem::Packing tiled(const dem::Packing& base, int kx, int ky, int kz) {
  const dem::Vec3 copies(kx, ky, kz);
  dem::Packing out{dem::Particles{}, dem::PeriodicCell(base.cell.lengths().cwiseProduct(copies))};
  for (int a = 0; a < kx; ++a)
    for (int b = 0; b < ky; ++b)
      for (int c = 0; c < kz; ++c) {
        const dem::Vec3 offset = base.cell.image_offset(dem::Shift(a, b, c));
        for (std::size_t i = 0; i < base.particles.size(); ++i)
          out.particles.add(base.cell.wrap(base.particles.position[i]) + offset, base.particles.radius[i]);
      }
  return out;
}

} // namespace wetdem::bench
