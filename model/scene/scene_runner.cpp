#include "scene/scene_runner.hpp"

#include "bridge/law.hpp"
#include "core/errors.hpp"
#include "core/number_text.hpp"
#include "dem/packing_lattice.hpp"
#include "dem/sample_preparation.hpp"
#include "dem/stress.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_reader.hpp"
#include "io/memory_budget.hpp"
#include "io/snapshot.hpp"
#include "io/suction_curve.hpp"
#include "io/vtkhdf.hpp"
#include "scene/packing_file.hpp"
#include "scene/restart_file.hpp"
#include "scene/size_distribution.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <span>

namespace wetdem::scene {

namespace {
// At most one checkpoint per options.checkpoint_interval seconds of wall time (0: every one offered).
class CheckpointClock {
public:
  explicit CheckpointClock(double interval) : interval_(interval) {}
  bool due() {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_) return false;
    last_ = now;
    return true;
  }

private:
  double interval_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// kind = "random": loose packing, radius expansion, consolidations, working friction
// (dem/sample_preparation).
// Checkpoints go to <scene>.restart.h5 at most every options.checkpoint_interval seconds; `resume`
// continues from one.
std::unique_ptr<dem::Simulation> prepare_random(const Scene& s, const RunOptions& options,
                                                const RestartState* resume) {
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
  plan.integration.spatial_order = x.spatial_order;
  if (s.relaxation) {
    plan.integration.damping = s.relaxation->damping;
    plan.criterion.unbalanced_force = s.relaxation->unbalanced_force;
    plan.criterion.kinetic_ratio = s.relaxation->kinetic_ratio;
    plan.criterion.kinetic_measure = s.relaxation->kinetic_measure;
    plan.criterion.stress_tolerance = s.relaxation->stress_tolerance;
  }
  if (options.status)
    plan.observe_stage = [&options](const std::string& stage) {
      return relax_reporter(stage, options.status_interval, options.status);
    };
  const dem::SizeDistribution psd = size_distribution(p);
  if (options.progress)
    options.progress("generation: " + std::to_string(p.count) +
                     " spheres by random sequential addition, then the radius expansion");
  const std::filesystem::path restart = restart_file(options.out_dir, s);
  CheckpointClock clock(options.checkpoint_interval);
  plan.checkpoint = [&](const dem::Simulation& sim, const dem::PreparationCheckpoint& at) {
    if (!clock.due()) return;
    write_preparation_restart(restart, s, sim, at);
    if (options.checkpoint_written)
      options.checkpoint_written("the preparation's checkpoint (" +
                                 dem::preparation_stage_name(plan, at.stage) + ", step " +
                                 std::to_string(at.stage_so_far.steps) + ") is");
  };
  dem::PreparedSample prep =
      resume ? dem::resume_preparation(std::make_unique<dem::Simulation>(io::restart(resume->snapshot)),
                                       *resume->preparation, psd, plan, options.progress)
             : dem::prepare_sample(psd, plan, options.progress);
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

dem::Packing build_packing(const Scene& s, const RunOptions& options, const RestartState* resume,
                           std::unique_ptr<dem::Simulation>& prepared) {
  const PackingSpec& p = s.packing;
  dem::Packing packing;
  if (p.kind == PackingSpec::Kind::random) {
    prepared = prepare_random(s, options, resume);
    packing = prepared->packing_by_id();
  } else if (p.kind == PackingSpec::Kind::snapshot) {
    packing = io::read_snapshot(p.snapshot_file).packing; // the state a prepared scene ended in, bitwise
  } else if (p.kind == PackingSpec::Kind::file) {
    packing = packing_from_file(p, s.file);
  } else {
    packing = p.kind == PackingSpec::Kind::simple_cubic
                  ? dem::simple_cubic_lattice(p.cells, 0.5 * p.diameter, p.density)
                  : dem::fcc_lattice(p.cells, 0.5 * p.diameter, p.density);
  }
  if (p.numbering != dem::Numbering::generation) // the finished packing, its particles in the scene's order
    dem::renumber(packing.particles, dem::particle_order(packing.particles, p.numbering, s.seed));
  if (s.particles.fixed) packing.particles.freeze_all();
  return packing;
}

capillary::SuctionTestSettings suction_settings(const Scene& s) {
  capillary::SuctionTestSettings t;
  t.capillary.variant = s.fusion.variant;
  t.capillary.fusion_band = s.fusion.band;
  t.capillary.angle_rule = s.fusion.angle_rule;
  t.capillary.network = s.bridges->network;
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
    t.relaxation.integration.spatial_order = x.spatial_order;
    if (s.boundary.confining_stress > 0.0) {
      t.relaxation.servo.mode = dem::ServoMode::cell;
      t.relaxation.servo.target = s.boundary.confining_stress;
    }
    t.relaxation.criterion.unbalanced_force = x.unbalanced_force;
    t.relaxation.criterion.kinetic_ratio = x.kinetic_ratio;
    t.relaxation.criterion.kinetic_measure = x.kinetic_measure;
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

// The largest r Su / gamma any law is used at (upper end of bridge::AccuracyGrid's 1e5, with a decade of
// margin): the meniscus radius gamma / Su is then a millionth of the sphere's radius, below a nanometre for
// 0.1 mm spheres, where Young-Laplace capillarity no longer applies (and the toroidal law returned a
// negative volume at 1e75, issue #17). Checked at the scene's edge, before any work.
constexpr double max_dimensionless_suction = 1e6;

void check_suction_range(const Scene& s, const dem::Packing& packing) {
  const double r_max = packing.particles.max_radius(), gamma = s.bridges->surface_tension;
  for (double su : s.suction_test->suctions)
    if (!(r_max * su / gamma <= max_dimensionless_suction))
      throw InputError(s.file + ": [suction_test] suction " + number_text(su) + " Pa gives r Su / gamma = " +
                       number_text(r_max * su / gamma) + " on the largest sphere (r = " + number_text(r_max) +
                       " m); the bridge laws hold up to " + number_text(max_dimensionless_suction) +
                       " (suction <= " + number_text(max_dimensionless_suction * gamma / r_max) +
                       " Pa here)");
}

// Spheres the scene will hold, known before anything is built (a snapshot's count is its file's).
double planned_particles(const Scene& s) {
  const PackingSpec& p = s.packing;
  if (p.kind == PackingSpec::Kind::random) return static_cast<double>(p.count);
  if (p.kind == PackingSpec::Kind::snapshot || p.kind == PackingSpec::Kind::file) return 0.0; // the file's
  const double n3 = static_cast<double>(p.cells) * p.cells * p.cells;
  return p.kind == PackingSpec::Kind::simple_cubic ? n3 : 4.0 * n3;
}

std::filesystem::path curve_file(const std::filesystem::path& dir, const Scene& s, const char* ext) {
  return dir / (s.name + ext);
}

// --vtk: the step's particles and bridges (io/vtkhdf.hpp) and the two series over the steps so far, each
// step's suction its time value (step k is the file NNNN = k; a resumed run's records hold the earlier ones).
void write_vtk_step(const std::filesystem::path& dir, const std::string& scene, std::size_t step,
                    const std::vector<capillary::SuctionRecord>& records, const dem::Packing& pk,
                    const capillary::BridgeNetwork& net) {
  const io::VtkStep at{step, records.back().suction};
  io::write_particles_vtkhdf(dir / io::vtkhdf_step_name(scene, "particles", step), pk, net, at);
  io::write_bridges_vtkhdf(dir / io::vtkhdf_step_name(scene, "bridges", step), pk, net, at);
  for (const char* what : {"particles", "bridges"}) {
    std::vector<std::pair<std::string, double>> files;
    for (std::size_t k = 0; k < records.size(); ++k)
      files.emplace_back(io::vtkhdf_step_name(scene, what, k), records[k].suction);
    io::write_vtkhdf_series(dir / io::vtkhdf_series_name(scene, what), files);
  }
}

io::RunMetadata run_metadata(const Scene& s, const capillary::SuctionTestSettings& settings) {
  return {s.name,
          s.text,
          s.bridges->law,
          capillary::to_string(s.fusion.variant),
          capillary::to_string(settings.capillary.path),
          capillary::to_string(settings.skeleton),
          0.0,
          dem::to_string(s.packing.numbering),
          capillary::to_string(s.bridges->network),
          capillary::to_string(s.fusion.angle_rule)};
}

// --resume: the records of the steps done (from the curve file) and where the suction test goes on; a relaxed
// run continues from the restart file's simulation (`simulation`, which must outlive the test).
void resume_suction_test(const RestartState& resumed, const Scene& s, const std::filesystem::path& out_dir,
                         const std::filesystem::path& restart, capillary::SuctionTestSettings& settings,
                         std::vector<capillary::SuctionRecord>& records,
                         std::optional<dem::Simulation>& simulation) {
  const bool relaxed = settings.skeleton == capillary::Skeleton::relaxed;
  std::size_t first = resumed.steps_done;
  const auto h5 = curve_file(out_dir, s, ".h5");
  if (!relaxed) first = std::filesystem::exists(h5) ? io::read_suction_curve_records(h5).size() : 0;
  first = std::min(first, settings.suctions.size());
  if (first > 0) {
    records = io::read_suction_curve_records(h5);
    if (records.size() < first)
      throw InputError("--resume: " + h5.string() + " holds fewer steps than " + restart.string());
    records.resize(first);
  }
  settings.first_step = first;
  // The hysteresis rule's fused-pair state runs along the whole path and is not in the restart file.
  // So do the bridges held by network = "contacts" on a relaxed skeleton (on a fixed one they are its
  // contacts, found again).
  require_input(first == 0 || !relaxed || s.bridges->network != capillary::BridgeNetworkRule::contacts,
                "--resume", static_cast<double>(first),
                "a relaxed run with [bridges] network = \"contacts\" cannot resume mid-path; run it again");
  require_input(first == 0 || s.fusion.variant != capillary::FusionVariant::hysteresis, "--resume",
                static_cast<double>(first),
                "a run with [fusion] variant = \"hysteresis\" cannot resume mid-path; run it again");
  if (relaxed && (first > 0 || resumed.within.steps > 0)) {
    simulation.emplace(io::restart(resumed.snapshot));
    settings.resume_simulation = &*simulation;
    settings.resume_max_me = resumed.max_me;
    settings.resume_within = resumed.within;
  }
}

// What a finished suction step writes: the curve first, then the state the next step needs (a kill between
// the two redoes this step from the previous restart state, with the same result), then the progress.
struct StepWriter {
  const Scene& s;
  const RunOptions& options;
  const capillary::SuctionTestSettings& original; // before a resume changed them
  const std::filesystem::path& restart;
  io::RunMetadata& meta;
  std::vector<capillary::SuctionRecord>& records;
  const dem::Simulation* const& checkpoint; // the relaxed skeleton's simulation after the step
  double initial_max_me;
  std::chrono::steady_clock::time_point start;

  void operator()(std::size_t step, const capillary::SuctionRecord& r, const capillary::BridgeNetwork& net,
                  const dem::Packing& pk) const {
    const bool relaxed = original.skeleton == capillary::Skeleton::relaxed;
    const std::size_t steps = original.suctions.size();
    records.push_back(r);
    if (options.vtk || s.output.vtk) write_vtk_step(options.out_dir, s.name, step, records, pk, net);
    if (relaxed) meta.max_me = capillary::resolve_max_me(pk, original);
    io::write_suction_curve(options.out_dir, meta, records, &pk);
    if (relaxed && checkpoint) write_restart(restart, s, nullptr, checkpoint, step + 1, initial_max_me);
    if (options.steps_done) options.steps_done(records.size(), steps);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.progress && (sec > 1.0 || step + 1 == steps))
      options.progress(progress_line(step, steps, r, sec));
    if (r.overfilled && options.progress)
      options.progress("warning: pendular bridge volumes exceed the pore volume at suction " +
                       std::to_string(r.suction) + " Pa; Sr taken as 1 (flagged in the .h5 records)");
  }
};

// A relaxed skeleton: --status lines during each relaxation, and the simulation kept for the restart file.
void observe_relaxations(capillary::SuctionTestSettings& settings, const RunOptions& options,
                         const dem::Simulation*& checkpoint) {
  const std::size_t steps = settings.suctions.size();
  if (options.status)
    settings.observe_relaxation = [&settings, &options, steps](std::size_t step) {
      return relax_reporter("relaxation " + std::to_string(step + 1) + "/" + std::to_string(steps) + " (" +
                                number_text(settings.suctions[step] * 1e-3) + " kPa)",
                            options.status_interval, options.status);
    };
  settings.checkpoint = [&checkpoint](std::size_t, const dem::Simulation& sim) { checkpoint = &sim; };
}
} // namespace

std::filesystem::path restart_file(const std::filesystem::path& out_dir, const Scene& scene) {
  return out_dir / (scene.name + ".restart.h5");
}

RunSummary run_scene(const Scene& s, const RunOptions& options) {
  // Before any work: the output folder is writable, the memory the scene needs is there.
  io::require_writable_folder(options.out_dir, "--out");
  io::require_memory(planned_particles(s) * io::bytes_per_particle,
                     "[packing] of " + s.file + " (" + number_text(planned_particles(s)) + " spheres)");
  const std::filesystem::path restart = restart_file(options.out_dir, s);
  std::optional<RestartState> resumed;
  if (options.resume) {
    resumed = read_restart(restart, s);
    if (!resumed->preparation && !s.suction_test)
      throw InputError("--resume: " + s.file + " has no [suction_test] to continue");
    if (resumed->preparation && s.packing.kind != PackingSpec::Kind::random)
      throw InputError("--resume: " + restart.string() + " holds a preparation, but [packing] of " + s.file +
                       " is not kind = \"random\"");
  }
  RunSummary summary;
  std::unique_ptr<dem::Simulation> prepared;
  const auto t_packing = std::chrono::steady_clock::now();
  dem::Packing packing = resumed && !resumed->preparation
                             ? resumed->snapshot.packing
                             : build_packing(s, options, resumed ? &*resumed : nullptr, prepared);
  if (resumed && resumed->preparation) resumed.reset(); // the preparation is done: the test starts afresh
  summary.packing_seconds = seconds_since(t_packing);
  summary.particles = packing.particles.size();
  summary.porosity = dem::porosity(packing.particles, packing.cell.volume());
  if (!s.suction_test) {
    if (prepared) { // mechanics-only scene: the prepared sample as a restartable snapshot
      const auto file = options.out_dir / (s.name + ".h5");
      io::write_snapshot(file, *prepared, {s.name, s.text});
      summary.written.push_back(file);
    }
    std::error_code ec;
    std::filesystem::remove(restart, ec); // a preparation's checkpoint: the sample is final
    summary.packing = packing;
    return summary;
  }
  check_suction_range(s, packing);

  const auto start = std::chrono::steady_clock::now();
  const auto law = bridge::make_bridge_law(s.bridges->law, bridge::BridgeLawOptions{s.bridges->table_file});
  capillary::SuctionTestSettings settings = suction_settings(s);
  const capillary::SuctionTestSettings original = settings;
  const bool relaxed = settings.skeleton == capillary::Skeleton::relaxed;
  io::RunMetadata meta = run_metadata(s, settings);
  std::vector<capillary::SuctionRecord> records;
  std::optional<dem::Simulation> resume_sim;
  // MaxMe on the initial skeleton (what a relaxed test resolves and keeps): stored in the restart file.
  double initial_max_me = 0.0;
  if (resumed) {
    initial_max_me = resumed->max_me;
    resume_suction_test(*resumed, s, options.out_dir, restart, settings, records, resume_sim);
  } else {
    if (relaxed) initial_max_me = capillary::resolve_max_me(packing, settings);
    write_restart(restart, s, &packing, nullptr, 0, initial_max_me);
  }
  if (!relaxed) meta.max_me = capillary::resolve_max_me(packing, original); // the skeleton does not move
  if (options.steps_done) options.steps_done(records.size(), original.suctions.size());
  const dem::Simulation* checkpoint_sim = nullptr;
  if (relaxed) observe_relaxations(settings, options, checkpoint_sim);
  CheckpointClock clock(options.checkpoint_interval);
  if (relaxed)
    settings.checkpoint_within = [&](std::size_t step, const dem::Simulation& sim,
                                     const dem::RelaxResult& at) {
      if (!clock.due()) return;
      write_restart(restart, s, nullptr, &sim, step, initial_max_me, &at);
      if (options.checkpoint_written)
        options.checkpoint_written("the first " + std::to_string(step) +
                                   " suction step(s) and a checkpoint of relaxation " +
                                   std::to_string(step + 1) + " (step " + std::to_string(at.steps) + ") are");
    };
  const StepWriter write_step{s,       options,        original,       restart, meta,
                              records, checkpoint_sim, initial_max_me, start};
  capillary::run_suction_test(packing, *law, settings, write_step);
  summary.suction_test_seconds = seconds_since(start);
  summary.records = records;
  summary.packing = packing;
  std::error_code ec;
  std::filesystem::remove(restart, ec); // the run is complete: its curve files are final
  summary.written = {curve_file(options.out_dir, s, ".csv"), curve_file(options.out_dir, s, ".h5")};
  return summary;
}
} // namespace wetdem::scene
