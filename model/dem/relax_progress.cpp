#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::dem {

RelaxProgress relax_progress(const Simulation& sim, const EquilibriumCriterion& c, std::int64_t steps,
                             std::int64_t max_steps) {
  const StepStats& st = sim.stats();
  RelaxProgress p{steps, max_steps, st.unbalanced_force, 0.0, 0.0, false, &c};
  if (st.elastic_energy > 0.0) p.kinetic_ratio = st.kinetic_energy / st.elastic_energy;
  const StressServo& servo = sim.servo();
  p.servo = servo.mode == ServoMode::cell || servo.mode == ServoMode::radius;
  const Vec3 stress = sim.controlled_stress();
  if (servo.mode == ServoMode::cell)
    for (int k = 0; k < 3; ++k)
      p.stress_error = std::max(p.stress_error, std::abs(stress[k] - servo.target) / servo.target);
  else if (servo.mode == ServoMode::radius)
    p.stress_error = std::abs(sim.controlled_mean_stress() - servo.target) / servo.target;
  return p;
}

} // namespace wetdem::dem
