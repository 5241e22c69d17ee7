// wetdem run: build and run a scene (packing, bridges, the suction-controlled test); write <scene>.csv/.h5.
#include "commands/registry.hpp"
#include "io/atomic_file.hpp"
#include "scene/parse.hpp"
#include "scene/scene_runner.hpp"
#include "signals.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sys/ioctl.h>
#include <unistd.h>

namespace wetdem::cli {

namespace {
struct RunCliOptions {
  std::string scene;
  std::string out = ".";
  bool vtk = false;
  bool quiet = false;
  std::string timing;                // JSON file for the wall time per phase (empty: none)
  std::string resume;                // the output folder of a killed run to continue (empty: a new run)
  bool resume_or_start = false;      // --out: continue a killed run there if its restart file is, else start
  std::string progress = "lines";    // lines | bar | none
  double progress_interval = -1.0;   // s between reports; < 0: 2 s for lines, 0.2 s for a bar
  double checkpoint_interval = 60.0; // s between a preparation's checkpoints
};

// Progress on stderr (--progress): plain lines (every ~2 s within a long phase), or on a terminal a bar
// redrawn in place with carriage returns; the permanent lines (stages, suction steps) print above it. A
// stderr that is not a terminal always gets plain lines.
class ProgressPrinter {
public:
  explicit ProgressPrinter(bool bar) : bar_(bar) {}
  void line(const std::string& text) {
    if (drawn_) std::cerr << "\r\033[K";
    drawn_ = false;
    std::cerr << text << '\n';
  }
  void status(const scene::ProgressStatus& s) {
    if (!bar_) {
      std::cerr << scene::status_line(s) << '\n';
      return;
    }
    constexpr int width = 24;
    const int filled = static_cast<int>(std::lround(std::clamp(s.fraction, 0.0, 1.0) * width));
    std::string text = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                       std::string(static_cast<std::size_t>(width - filled), '.') + "] " + s.phase + ", " +
                       scene::eta_text(s) + " | " + scene::step_text(s); // cut at the right edge
    const std::size_t columns = terminal_columns();
    if (text.size() >= columns) text.resize(columns - 1);
    std::cerr << "\r\033[K" << text << std::flush;
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::cerr << "\r\033[K" << std::flush;
    drawn_ = false;
  }

private:
  static std::size_t terminal_columns() {
    winsize w{};
    if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 20) return w.ws_col;
    return 100;
  }
  bool bar_;
  bool drawn_ = false;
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
  opts.resume = !o.resume.empty() ||
                (o.resume_or_start && std::filesystem::exists(scene::restart_file(opts.out_dir, s)));
  if (o.resume_or_start)
    std::cerr << (opts.resume ? "continuing the killed run in " : "no restart file: a new run in ")
              << opts.out_dir.string() << std::endl;
  opts.vtk = o.vtk || s.output.vtk;
  // SIGINT/SIGTERM (cli/signals.hpp): what is on disk and how to continue. Before the first checkpoint of
  // a preparation or the suction test's start, nothing; then the preparation's last checkpoint; then the
  // finished suction steps.
  opts.checkpoint_interval = o.checkpoint_interval;
  const std::string resume_hint =
      "; continue with: wetdem run " + o.scene + " --resume " + opts.out_dir.string();
  set_interrupt_note("nothing to resume yet (a preparation writes its first checkpoint after " +
                         std::to_string(static_cast<long>(o.checkpoint_interval)) + " s): run it again",
                     "");
  opts.checkpoint_written = [resume_hint, dir = opts.out_dir.string()](const std::string& kept) {
    set_interrupt_note(kept + " kept in " + dir + resume_hint, "");
  };
  opts.steps_done = [resume_hint, dir = opts.out_dir.string()](std::size_t done, std::size_t) {
    set_interrupt_note("the first ", " suction step(s) are kept in " + dir + resume_hint);
    set_interrupt_count(static_cast<long>(done));
  };
  const std::string mode = o.quiet ? "none" : o.progress;
  std::shared_ptr<ProgressPrinter> printer;
  if (mode != "none") {
    const bool bar = mode == "bar" && isatty(STDERR_FILENO) != 0; // a pipe or file: plain lines
    printer = std::make_shared<ProgressPrinter>(bar);
    opts.progress = [printer](const std::string& line) { printer->line(line); };
    opts.status = [printer](const scene::ProgressStatus& st) { printer->status(st); };
    opts.status_interval = o.progress_interval >= 0.0 ? o.progress_interval : bar ? 0.2 : 2.0;
  }
  const scene::RunSummary r = scene::run_scene(s, opts);
  if (printer) printer->finish();
  std::cout << "scene " << s.name << ": " << r.particles << " particles, porosity " << r.porosity << '\n';
  for (const auto& f : r.written)
    std::cout << "wrote " << f.string() << '\n';
  if (!o.timing.empty()) write_timing(o.timing, s, r);
  return 0;
}

void add_run_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<RunCliOptions>(
      app, action, run_run, "run", "Run a scene file: packing, bridges, the suction-controlled test");
  add_input_file(sub, "scene", o->scene, "Scene file (TOML)");
  auto* out =
      sub->add_option("--out", o->out, "Output folder for <scene>.csv and <scene>.h5")->capture_default_str();
  sub->add_option(
         "--resume", o->resume,
         "Continue the run that was killed in this output folder (its <scene>.restart.h5); the final "
         "files equal an uninterrupted run's")
      ->excludes(out);
  sub->add_flag("--resume-or-start", o->resume_or_start,
                "Continue a killed run in --out if its <scene>.restart.h5 is there (as --resume), else start "
                "a new run (wetdem verify --resume gives it to a case's wetdem run commands)")
      ->excludes("--resume");
  sub->add_flag("--vtk", o->vtk, "Also write per-step particles and bridges (VTKHDF) for ParaView");
  sub->add_flag("--quiet", o->quiet, "No progress lines (as --progress none)");
  sub->add_option("--progress", o->progress,
                  "Progress on stderr: lines (a line every ~2 s within the long phases: phase, step, the "
                  "criterion against its target, ETA), bar (redrawn in place on a terminal; plain lines "
                  "otherwise) or none")
      ->check(CLI::IsMember({"lines", "bar", "none"}))
      ->capture_default_str();
  sub->add_option(
         "--progress-interval", o->progress_interval,
         "Seconds between progress reports within a phase (default 2 for lines, 0.2 for a bar; 0: at "
         "every equilibrium check)")
      ->check(CLI::Range(0.0, 3600.0));
  sub->add_option("--checkpoint-interval", o->checkpoint_interval,
                  "Seconds of wall time between the checkpoints that a random packing's preparation and "
                  "each relaxation of a relaxed skeleton write to <scene>.restart.h5 (0: at every "
                  "equilibrium check); --resume continues from the last")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  sub->add_option("--timing", o->timing,
                  "Write the wall time per phase (packing, suction test; seconds) to this JSON file");
}

const Registrar registrar{"run", add_run_command};
} // namespace

} // namespace wetdem::cli
