#include "dem/preparation.hpp"

#include "dem/stress.hpp"

namespace wetdem::dem {

PreparationResult preparation_state(const Simulation& sim, const EquilibriumCriterion& c,
                                    std::int64_t steps) {
  PreparationResult r;
  r.converged = sim.at_equilibrium(c);
  r.steps = steps;
  r.mean_stress = sim.controlled_mean_stress(); // Love-Weber (periodic) or boundary (walls)
  // By original id: the same sum as without a spatial order on the same state.
  r.porosity =
      porosity(sim.reordered() ? sim.packing_by_id().particles : sim.particles(), sim.cell().volume());
  r.coordination = coordination_number(sim.stats().contacts, sim.particles().size());
  r.unbalanced_force = sim.stats().unbalanced_force;
  return r;
}

namespace {
PreparationResult servo_run(Simulation& sim, ServoMode mode, double target, const EquilibriumCriterion& c,
                            std::int64_t max_steps, double max_strain_per_step, const RelaxResult& done) {
  StressServo servo;
  servo.mode = mode;
  servo.target = target;
  servo.max_strain_per_step = max_strain_per_step;
  sim.set_servo(servo);
  const RelaxResult rr = sim.relax(c, max_steps, done);
  PreparationResult r = preparation_state(sim, c, rr.steps);
  r.converged = rr.converged;
  sim.set_servo(StressServo{});
  return r;
}
} // namespace

PreparationResult expand_radii_to_stress(Simulation& sim, double target, const EquilibriumCriterion& c,
                                         std::int64_t max_steps, double max_strain_per_step,
                                         const RelaxResult& done) {
  return servo_run(sim, ServoMode::radius, target, c, max_steps, max_strain_per_step, done);
}

PreparationResult consolidate_to_stress(Simulation& sim, double target, const EquilibriumCriterion& c,
                                        std::int64_t max_steps, double max_strain_per_step,
                                        const RelaxResult& done) {
  return servo_run(sim, ServoMode::cell, target, c, max_steps, max_strain_per_step, done);
}

} // namespace wetdem::dem
