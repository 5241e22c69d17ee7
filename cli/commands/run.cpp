// wetdem run: build and run a scene (packing, bridges, the suction-controlled test); write <scene>.csv/.h5.
#include "commands/registry.hpp"
#include "io/atomic_file.hpp"
#include "scene/parse.hpp"
#include "scene/scene_runner.hpp"
#include "signals.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

namespace wetdem::cli {

namespace {
struct RunCliOptions {
  std::string scene;
  std::string out = ".";
  bool vtk = false;
  bool quiet = false;
  std::string timing; // JSON file for the wall time per phase (empty: none)
  std::string resume; // the output folder of a killed run to continue (empty: a new run)
};

// Wall-clock seconds per phase, apart from the results (machine-dependent, so never in the curve files).
void write_timing(const std::string& file, const scene::Scene& s, const scene::RunSummary& r) {
  const nlohmann::ordered_json j = {{"scene", s.name},
                                    {"particles", r.particles},
                                    {"packing_s", r.packing_seconds},
                                    {"suction_test_s", r.suction_test_seconds},
                                    {"total_s", r.packing_seconds + r.suction_test_seconds}};
  io::write_text_atomically(file, j.dump(2) + "\n");
}

int run_run(const RunCliOptions& o) {
  const scene::Scene s = scene::load_scene(o.scene); // every check before any work
  if (!o.timing.empty()) io::require_writable_file(o.timing, "--timing");
  scene::RunOptions opts;
  opts.out_dir = o.resume.empty() ? o.out : o.resume;
  opts.resume = !o.resume.empty();
  opts.vtk = o.vtk || s.output.vtk;
  // SIGINT/SIGTERM (cli/signals.hpp): the finished steps are on disk; the message says how to continue.
  set_interrupt_note(std::string("the first "), " suction step(s) are kept in " + opts.out_dir.string() +
                                                    "; continue with: wetdem run " + o.scene + " --resume " +
                                                    opts.out_dir.string());
  opts.steps_done = [](std::size_t done, std::size_t) { set_interrupt_count(static_cast<long>(done)); };
  if (!o.quiet) opts.progress = [](const std::string& line) { std::cerr << line << '\n'; };
  const scene::RunSummary r = scene::run_scene(s, opts);
  std::cout << "scene " << s.name << ": " << r.particles << " particles, porosity " << r.porosity << '\n';
  for (const auto& f : r.written)
    std::cout << "wrote " << f.string() << '\n';
  if (!o.timing.empty()) write_timing(o.timing, s, r);
  return 0;
}

void add_run_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<RunCliOptions>(
      app, action, run_run, "run", "Run a scene file: packing, bridges, the suction-controlled test");
  sub->add_option("scene", o->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  auto* out =
      sub->add_option("--out", o->out, "Output folder for <scene>.csv and <scene>.h5")->capture_default_str();
  sub->add_option(
         "--resume", o->resume,
         "Continue the run that was killed in this output folder (its <scene>.restart.h5); the final "
         "files equal an uninterrupted run's")
      ->excludes(out);
  sub->add_flag("--vtk", o->vtk, "Also write per-step particles and bridges (VTKHDF) for ParaView");
  sub->add_flag("--quiet", o->quiet, "No progress lines");
  sub->add_option("--timing", o->timing,
                  "Write the wall time per phase (packing, suction test; seconds) to this JSON file");
}

const Registrar registrar{"run", add_run_command};
} // namespace

} // namespace wetdem::cli
