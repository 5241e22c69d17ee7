#include "dem/sample_preparation.hpp"

#include "core/errors.hpp"
#include "dem/stress.hpp"

#include <sstream>

namespace wetdem::dem {

namespace {
void check_stage(const std::string& stage, const PreparationResult& r,
                 const std::function<void(const std::string&)>& progress) {
  std::ostringstream line;
  line.precision(6);
  line << stage << ": " << (r.converged ? "equilibrium" : "NOT converged") << " after " << r.steps
       << " steps, mean stress " << r.mean_stress << " Pa, porosity " << r.porosity;
  if (progress) progress(line.str());
  if (!r.converged)
    throw CheckFailure(stage + " did not reach equilibrium in " + std::to_string(r.steps) +
                       " steps (raise max_steps or loosen the criterion)");
}
} // namespace

Gradation packing_gradation(const Particles& p) {
  std::vector<double> d;
  d.reserve(p.size());
  for (double r : p.radius)
    d.push_back(2.0 * r);
  return gradation_of(d);
}

std::string preparation_stage_name(const SamplePreparation& plan, int stage) {
  if (stage == 0) return "radius expansion";
  std::ostringstream name;
  name << "consolidation " << stage << "/" << plan.consolidation.size() << " ("
       << plan.consolidation[static_cast<std::size_t>(stage - 1)] * 1e-3 << " kPa)";
  return name.str();
}

namespace {

// The stages from at.stage on (that stage continued from at.stage_so_far), then the working law. `sim` is at
// the state the checkpoint `at` describes (or fresh at stage 0, no steps).
PreparedSample run_stages(std::unique_ptr<Simulation> sim_owned, PreparationCheckpoint at,
                          const SizeDistribution& psd, const SamplePreparation& plan,
                          const std::function<void(const std::string&)>& progress) {
  PreparedSample out;
  out.sim = std::move(sim_owned);
  Simulation& sim = *out.sim;
  const auto radius_of_first = [&sim] { return sim.particles().radius[sim.particle_slot(0)]; };
  const int stages = 1 + static_cast<int>(plan.consolidation.size());
  require_input(at.stage >= 0 && at.stage < stages &&
                    at.finished.size() == static_cast<std::size_t>(at.stage),
                "preparation checkpoint stage", static_cast<double>(at.stage),
                "a stage of this preparation (0 the expansion, then one per consolidation)");
  for (int stage = at.stage; stage < stages; ++stage) {
    const std::string name = preparation_stage_name(plan, stage);
    if (plan.observe_stage) sim.set_relax_observer(plan.observe_stage(name));
    if (plan.checkpoint)
      sim.set_relax_checkpoint([&plan, &sim, &at, stage](const RelaxResult& so_far) {
        at.stage = stage;
        at.stage_so_far = so_far;
        plan.checkpoint(sim, at);
      });
    const RelaxResult done = stage == at.stage ? at.stage_so_far : RelaxResult{};
    const PreparationResult r =
        stage == 0 ? expand_radii_to_stress(sim, plan.confining_stress, plan.criterion, plan.max_steps,
                                            expansion_max_strain, done)
                   : consolidate_to_stress(sim, plan.consolidation[static_cast<std::size_t>(stage - 1)],
                                           plan.criterion, plan.max_steps, consolidation_max_strain, done);
    check_stage(name, r, progress);
    at.finished.push_back(r);
    if (stage == 0) {
      at.radius_factor = radius_of_first() / at.first_radius; // every radius grew by this factor
      if (plan.restore_sizes) sim.scale_geometry(1.0 / at.radius_factor);
    }
  }
  out.radius_factor = at.radius_factor;
  sim.set_relax_observer({});
  sim.set_relax_checkpoint({});
  sim.set_law(plan.law);
  out.expansion = at.finished.front();
  out.consolidations.assign(at.finished.begin() + 1, at.finished.end());
  out.sampled = packing_gradation(sim.packing_by_id().particles);
  out.target = psd.gradation();
  return out;
}
} // namespace

PreparedSample prepare_sample(const SizeDistribution& psd, const SamplePreparation& plan,
                              const std::function<void(const std::string&)>& progress) {
  plan.law.validate();
  require_positive("confining stress (Pa)", plan.confining_stress);
  ContactLaw generation = plan.law;
  generation.friction_angle = plan.generation_friction_angle;
  generation.validate();
  auto sim =
      std::make_unique<Simulation>(random_loose_packing(psd, plan.packing), generation, plan.integration);
  PreparationCheckpoint start;
  start.first_radius = sim->particles().radius[sim->particle_slot(0)]; // original id 0, wherever it is
  return run_stages(std::move(sim), std::move(start), psd, plan, progress);
}

PreparedSample resume_preparation(std::unique_ptr<Simulation> sim, const PreparationCheckpoint& at,
                                  const SizeDistribution& psd, const SamplePreparation& plan,
                                  const std::function<void(const std::string&)>& progress) {
  plan.law.validate();
  require_positive("confining stress (Pa)", plan.confining_stress);
  require_input(static_cast<bool>(sim), "preparation checkpoint", 0.0, "needs its restored simulation");
  if (at.stage == 0) require_positive("preparation checkpoint first radius (m)", at.first_radius);
  return run_stages(std::move(sim), at, psd, plan, progress);
}

} // namespace wetdem::dem
