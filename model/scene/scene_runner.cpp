#include "scene/scene_runner.hpp"

#include "bridge/law.hpp"
#include "dem/packing_lattice.hpp"
#include "dem/sample_preparation.hpp"
#include "dem/stress.hpp"
#include "io/snapshot.hpp"
#include "io/suction_curve.hpp"
#include "io/vtkhdf.hpp"
#include "scene/size_distribution.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

namespace wetdem::scene {

namespace {
// kind = "random": loose packing, radius expansion, consolidations, working friction
// (dem/sample_preparation).
std::unique_ptr<dem::Simulation> prepare_random(const Scene& s, const RunOptions& options) {
  const PackingSpec& p = s.packing;
  const PreparationSpec& x = *s.preparation;
  dem::SamplePreparation plan;
  plan.packing.count = p.count;
  plan.packing.solid_fraction = p.initial_solid_fraction;
  plan.packing.seed = s.seed;
  plan.packing.density = p.density;
  plan.packing.boundary = s.boundary.kind;
  const ContactSpec c = s.contact.value_or(ContactSpec{}); // the declared defaults (scene/keys.hpp)
  plan.law = {c.modulus, c.stiffness_ratio, c.friction_angle};
  plan.confining_stress = x.confining_stress;
  plan.generation_friction_angle = x.generation_friction_angle;
  plan.consolidation = x.consolidation;
  plan.restore_sizes = x.restore_sizes;
  plan.max_steps = x.max_steps;
  plan.integration.density_scaling = x.density_scaling;
  if (s.relaxation) {
    plan.integration.damping = s.relaxation->damping;
    plan.criterion.unbalanced_force = s.relaxation->unbalanced_force;
    plan.criterion.kinetic_ratio = s.relaxation->kinetic_ratio;
    plan.criterion.stress_tolerance = s.relaxation->stress_tolerance;
  }
  const dem::SizeDistribution psd = size_distribution(p);
  dem::PreparedSample prep = dem::prepare_sample(psd, plan, options.progress);
  if (options.progress) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "gradation: d10 %.4g (target %.4g) d50 %.4g (%.4g) d60 %.4g (%.4g) m, Cu %.4g (%.4g)",
                  prep.sampled.d10, prep.target.d10, prep.sampled.d50, prep.target.d50, prep.sampled.d60,
                  prep.target.d60, prep.sampled.cu, prep.target.cu);
    options.progress(buf);
  }
  return std::move(prep.sim);
}

dem::Packing build_packing(const Scene& s, const RunOptions& options,
                           std::unique_ptr<dem::Simulation>& prepared) {
  const PackingSpec& p = s.packing;
  dem::Packing packing;
  if (p.kind == PackingSpec::Kind::random) {
    prepared = prepare_random(s, options);
    packing = prepared->packing();
  } else if (p.kind == PackingSpec::Kind::snapshot) {
    packing = io::read_snapshot(p.snapshot_file).packing; // the state a prepared scene ended in, bitwise
  } else {
    packing = p.kind == PackingSpec::Kind::simple_cubic
                  ? dem::simple_cubic_lattice(p.cells, 0.5 * p.diameter, p.density)
                  : dem::fcc_lattice(p.cells, 0.5 * p.diameter, p.density);
  }
  if (s.particles.fixed) packing.particles.freeze_all();
  return packing;
}

capillary::SuctionTestSettings suction_settings(const Scene& s) {
  capillary::SuctionTestSettings t;
  t.capillary.variant = s.fusion.variant;
  t.capillary.path = s.suction_test->path;
  t.capillary.contact_angle = s.bridges->contact_angle;
  t.capillary.surface_tension = s.bridges->surface_tension;
  t.suctions = s.suction_test->suctions;
  t.max_me = s.fusion.max_me;
  t.skeleton = s.suction_test->skeleton;
  t.specific_gravity = s.suction_test->specific_gravity;
  if (t.skeleton == capillary::Skeleton::relaxed) {
    const RelaxationSpec x = s.relaxation.value_or(RelaxationSpec{});
    t.relaxation.contact = {s.contact->modulus, s.contact->stiffness_ratio, s.contact->friction_angle};
    t.relaxation.integration.damping = x.damping;
    t.relaxation.integration.density_scaling = x.density_scaling;
    if (s.boundary.confining_stress > 0.0) {
      t.relaxation.servo.mode = dem::ServoMode::cell;
      t.relaxation.servo.target = s.boundary.confining_stress;
    }
    t.relaxation.criterion.unbalanced_force = x.unbalanced_force;
    t.relaxation.criterion.kinetic_ratio = x.kinetic_ratio;
    t.relaxation.criterion.stress_tolerance = x.stress_tolerance;
    t.relaxation.max_steps = x.max_steps;
  }
  return t;
}

std::string progress_line(std::size_t step, std::size_t steps, const capillary::SuctionRecord& r,
                          double seconds) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "[%zu/%zu] suction %.6g kPa  Sr %.6f  Me %.3f  bridges %zu  (%.1f s)",
                step + 1, steps, r.suction * 1e-3, r.saturation, r.mean_fusion_number, r.bridges, seconds);
  std::string line = buf;
  if (r.relaxation_steps > 0) line += "  relaxed in " + std::to_string(r.relaxation_steps) + " steps";
  if (!r.equilibrium) {
    std::snprintf(buf, sizeof buf,
                  " (NOT at equilibrium: unbalanced force %.3g, smallest %.3g, kinetic ratio %.3g)",
                  r.unbalanced_force, r.min_unbalanced_force, r.kinetic_ratio);
    line += buf;
  }
  return line;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

RunSummary run_scene(const Scene& s, const RunOptions& options) {
  RunSummary summary;
  std::unique_ptr<dem::Simulation> prepared;
  const auto t_packing = std::chrono::steady_clock::now();
  dem::Packing packing = build_packing(s, options, prepared);
  summary.packing_seconds = seconds_since(t_packing);
  summary.particles = packing.particles.size();
  summary.porosity = dem::porosity(packing.particles, packing.cell.volume());
  if (!s.suction_test) {
    if (prepared) { // mechanics-only scene: the prepared sample as a restartable snapshot
      std::filesystem::create_directories(options.out_dir);
      const auto file = options.out_dir / (s.name + ".h5");
      io::write_snapshot(file, *prepared, {s.name, s.text});
      summary.written.push_back(file);
    }
    return summary;
  }

  const auto start = std::chrono::steady_clock::now();
  const auto law = bridge::make_bridge_law(s.bridges->law, bridge::BridgeLawOptions{s.bridges->table_file});
  const capillary::SuctionTestSettings settings = suction_settings(s);
  const std::size_t steps = settings.suctions.size();
  const bool vtk = options.vtk || s.output.vtk;
  if (vtk) std::filesystem::create_directories(options.out_dir);
  const capillary::StepObserver observe = [&](std::size_t step, const capillary::SuctionRecord& r,
                                              const capillary::BridgeNetwork& net, const dem::Packing& pk) {
    if (vtk) {
      char tag[32];
      std::snprintf(tag, sizeof tag, "-%04zu.vtkhdf", step);
      io::write_particles_vtkhdf(options.out_dir / (s.name + "-particles" + tag), pk, net);
      io::write_bridges_vtkhdf(options.out_dir / (s.name + "-bridges" + tag), pk, net);
    }
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.progress && (sec > 1.0 || step + 1 == steps))
      options.progress(progress_line(step, steps, r, sec));
    if (r.overfilled && options.progress)
      options.progress("warning: pendular bridge volumes exceed the pore volume at suction " +
                       std::to_string(r.suction) + " Pa; Sr taken as 1 (flagged in the .h5 records)");
  };
  summary.records = capillary::run_suction_test(packing, *law, settings, observe);
  summary.suction_test_seconds = seconds_since(start);

  io::RunMetadata meta{s.name,
                       s.text,
                       s.bridges->law,
                       capillary::to_string(s.fusion.variant),
                       capillary::to_string(settings.capillary.path),
                       capillary::to_string(settings.skeleton),
                       capillary::resolve_max_me(packing, settings)};
  io::write_suction_curve(options.out_dir, meta, summary.records);
  summary.written = {options.out_dir / (s.name + ".csv"), options.out_dir / (s.name + ".h5")};
  return summary;
}

} // namespace wetdem::scene
