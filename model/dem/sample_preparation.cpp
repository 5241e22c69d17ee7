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

PreparedSample prepare_sample(const SizeDistribution& psd, const SamplePreparation& plan,
                              const std::function<void(const std::string&)>& progress) {
  plan.law.validate();
  require_positive("confining stress (Pa)", plan.confining_stress);
  ContactLaw generation = plan.law;
  generation.friction_angle = plan.generation_friction_angle;
  generation.validate();
  PreparedSample out;
  out.sim =
      std::make_unique<Simulation>(random_loose_packing(psd, plan.packing), generation, plan.integration);
  Simulation& sim = *out.sim;
  const auto observe = [&](const std::string& stage) {
    if (plan.observe_stage) sim.set_relax_observer(plan.observe_stage(stage));
  };
  const auto radius_of_first = [&sim] { return sim.particles().radius[sim.particle_slots()[0]]; };
  const double r0 = radius_of_first(); // of the particle of original id 0, wherever it is in memory
  observe("radius expansion");
  out.expansion = expand_radii_to_stress(sim, plan.confining_stress, plan.criterion, plan.max_steps);
  check_stage("radius expansion", out.expansion, progress);
  out.radius_factor = radius_of_first() / r0; // every radius grew by this factor
  if (plan.restore_sizes) sim.scale_geometry(1.0 / out.radius_factor);
  for (std::size_t k = 0; k < plan.consolidation.size(); ++k) {
    std::ostringstream stage;
    stage << "consolidation " << k + 1 << "/" << plan.consolidation.size() << " ("
          << plan.consolidation[k] * 1e-3 << " kPa)";
    observe(stage.str());
    out.consolidations.push_back(
        consolidate_to_stress(sim, plan.consolidation[k], plan.criterion, plan.max_steps));
    check_stage(stage.str(), out.consolidations.back(), progress);
  }
  sim.set_relax_observer({});
  sim.set_law(plan.law);
  out.sampled = packing_gradation(sim.packing_by_id().particles);
  out.target = psd.gradation();
  return out;
}

} // namespace wetdem::dem
