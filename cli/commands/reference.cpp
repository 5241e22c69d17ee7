// wetdem reference: generate closed-form reference tables, show a reference's provenance, and regenerate a
// case's closed-form/golden references (the only way they change; each update is logged in
// reference/CHANGELOG.md).
#include "reference.hpp"

#include "closedform/lattice.hpp"
#include "closedform_tables.hpp"
#include "commands/registry.hpp"
#include "commands/slurm_submit.hpp"
#include "commands/verify_common.hpp"
#include "commands/vocabulary.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "core/version.hpp"
#include "ensemble.hpp"
#include "golden.hpp"
#include "io/atomic_file.hpp"
#include "io/memory_budget.hpp"
#include "process.hpp"
#include "root.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace wetdem::cli {

std::string current_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("wetdem") : p.string();
}

namespace {
using namespace verification;

struct CurveOptions {
  std::string packing, constants = "geometry", out;
  double diameter = 0.0, suction_min = 0.0, suction_max = 0.0, surface_tension = units::water_surface_tension;
  int points = 0;
};

struct CriticalOptions {
  std::vector<std::string> packings;
  std::vector<double> diameters, radii;
  std::string constants = "geometry", out;
  double surface_tension = units::water_surface_tension;
};

struct UpdateOptions {
  std::string case_name;
  std::optional<std::string> root;
  std::string out;
  std::string from;      // an earlier run's output folder (holding <case>/): take its results, do not rerun
  bool ensemble = false; // the case's seed ensembles (bands) instead of its goldens
  bool reuse_stored = false;          // --ensemble: seeds of the stored members files taken, one rerun
  std::optional<std::int64_t> member; // --member SEED: only that member's run (a task of a job array)
  SchedulerOptions scheduler;         // --scheduler slurm: the members as a job array
};

void write_table(const CsvTable& t, const std::string& out) {
  if (out.empty() || out == "-") {
    std::cout << to_csv_text(t);
    return;
  }
  write_csv(out, t);
}

std::string g(double v) {
  return format_number(v);
}

// Checked before anything is computed or opened: sizes (subnormal ones too), the memory the table needs, the
// output folder.
void check_output(const std::string& out) {
  if (!out.empty() && out != "-") io::require_writable_file(out, "--out");
}

int run_curve(const CurveOptions& o) {
  require_positive("--diameter", o.diameter);
  require_positive("--suction-min", o.suction_min);
  require_positive("--suction-max", o.suction_max);
  require_positive("--surface-tension", o.surface_tension);
  // One row: about a dozen numbers as text and in the table, a few hundred bytes; 1 KiB per point is
  // generous.
  io::require_memory(1024.0 * std::max(o.points, 0), "--points " + std::to_string(o.points));
  check_output(o.out);
  CurveRequest r{closedform::parse_packing(o.packing),
                 closedform::parse_constants(o.constants),
                 o.diameter,
                 o.surface_tension,
                 o.suction_min,
                 o.suction_max,
                 o.points};
  const std::string cmd = "wetdem reference closed-form --packing " + o.packing + " --constants " +
                          o.constants + " --diameter " + g(o.diameter) + " --surface-tension " +
                          g(o.surface_tension) + " --suction-min " + g(o.suction_min) + " --suction-max " +
                          g(o.suction_max) + " --points " + std::to_string(o.points) + " --out <this file>";
  write_table(closed_form_curve(r, cmd), o.out);
  return 0;
}

int run_critical(const CriticalOptions& o) {
  require_input(o.diameters.empty() != o.radii.empty(), "--diameter/--radius", 0,
                "give sphere sizes either as --diameter or as --radius, not both");
  for (double d : o.diameters)
    require_positive("--diameter", d);
  for (double r : o.radii)
    require_positive("--radius", r);
  require_positive("--surface-tension", o.surface_tension);
  check_output(o.out);
  std::vector<closedform::Packing> packings;
  std::string cmd =
      "wetdem reference critical --constants " + o.constants + " --surface-tension " + g(o.surface_tension);
  for (const auto& p : o.packings) {
    packings.push_back(closedform::parse_packing(p));
    cmd += " --packing " + p;
  }
  std::vector<double> diameters = o.diameters;
  for (double d : o.diameters)
    cmd += " --diameter " + g(d);
  for (double r : o.radii) {
    diameters.push_back(2.0 * r);
    cmd += " --radius " + g(r);
  }
  write_table(closed_form_critical(packings, diameters, closedform::parse_constants(o.constants),
                                   o.surface_tension, cmd + " --out <this file>"),
              o.out);
  return 0;
}

int run_show(const std::string& path) {
  const Reference r = read_reference(path);
  std::cout << path << ": " << r.table.rows.size() << " rows, columns";
  for (const auto& c : r.table.columns)
    std::cout << ' ' << c;
  std::cout << "\nprovenance: " << r.provenance.summary() << '\n';
  for (const auto& [k, v] : r.provenance.fields)
    std::cout << "  " << k << ": " << v << '\n';
  return 0;
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

// The seed ensembles of a case: its member runs stay in --out (default out/ensemble) so that a killed
// generation resumes where it stopped.
int run_update_ensemble(const UpdateOptions& o, const std::string& root, const CaseSpec& spec) {
  const std::string out = std::filesystem::absolute(o.out.empty() ? "out/ensemble" : o.out).string();
  const RunContext ctx{root, out, current_executable()};
  auto print = [](const std::string& l) { std::cout << "  " << l << std::endl; };
  if (o.member) {
    run_ensemble_member(ctx, spec, *o.member, print);
    return 0;
  }
  if (o.scheduler.is_slurm()) {
    const std::string again = "wetdem reference update --root " + shell_quote(root) + " --case " +
                              shell_quote(spec.name) + " --ensemble --out " + shell_quote(out) +
                              " (reuses the members that ran)";
    if (!submit_ensemble_array(ctx, spec, o.scheduler, again)) return 0;
  }
  std::cout << "wetdem reference update --ensemble: case " << spec.name << ", " << ensemble_seeds(spec).size()
            << " seeds, member runs in " << out << '/' << spec.name << "-ensemble" << std::endl;
  const auto lines =
      update_ensembles(ctx, spec, version_string, utc_now(), print, EnsembleOptions{o.reuse_stored});
  for (const auto& l : lines)
    std::cout << "updated " << l.reference << ": " << l.change << '\n';
  std::cout << "logged in " << root << "/reference/CHANGELOG.md\n";
  return 0;
}

int run_update(const UpdateOptions& o) {
  check_scheduler_options(o.scheduler);
  if ((o.scheduler.is_slurm() || o.member) && !o.ensemble)
    throw InputError(std::string(o.member ? "--member" : "--scheduler slurm") + " needs --ensemble");
  const std::string root = resolve_root(o.root, WETDEM_SOURCE_DIR);
  const CaseSpec spec = discover_cases(root, {o.case_name}, std::nullopt).front();
  if (o.ensemble) return run_update_ensemble(o, root, spec);
  const bool earlier = !o.from.empty();
  const bool temporary = o.out.empty() && !earlier;
  const std::string out =
      temporary
          ? (std::filesystem::temp_directory_path() / ("wetdem-reference-update-" + std::to_string(getpid())))
                .string()
          : std::filesystem::absolute(earlier ? o.from : o.out).string();
  const RunContext ctx{root, out, current_executable()};
  io::require_writable_folder(std::filesystem::path(root) / "reference", "--root (its reference/ folder)");
  if (!earlier) io::require_writable_folder(out, "--out");
  const auto lines = update_references(ctx, spec, version_string, utc_now(),
                                       earlier ? ResultSource::earlier_run : ResultSource::rerun);
  for (const auto& l : lines)
    std::cout << (l.written ? "updated " : "kept    ") << l.reference << ": " << l.change << '\n';
  std::cout << "logged in " << root << "/reference/CHANGELOG.md\n";
  if (temporary) std::filesystem::remove_all(out);
  return 0;
}

// What the closed-form reference commands share: surface tension, the constants' source and the output file.
template <class Options> void add_lattice_output_options(CLI::App* sub, Options& o) {
  sub->add_option("--surface-tension", o.surface_tension, "N/m (> 0)")->capture_default_str();
  sub->add_option("--constants", o.constants, "geometry or paper")
      ->capture_default_str()
      ->check(CLI::IsMember(closedform::constants_names.names()));
  sub->add_option("--out", o.out, "CSV file to write (default: stdout)");
}

void add_curve(CLI::App& ref, Action& action) {
  auto [sub, o] =
      add_command<CurveOptions>(ref, action, run_curve, "closed-form",
                                "SWCC/SSCC curve of a lattice, eqs. (11)-(15), log-spaced suctions");
  add_packing_option(sub, o->packing, "simple_cubic (alias cubic) or fcc (alias tetrahedral)");
  sub->add_option("--diameter", o->diameter, "Sphere diameter, m (> 0)")->required();
  sub->add_option("--suction-min", o->suction_min, "Smallest suction, Pa (> 0)")->required();
  sub->add_option("--suction-max", o->suction_max, "Largest suction, Pa (> suction-min)")->required();
  sub->add_option("--points", o->points, "Number of suctions, log-spaced, ends included (>= 2)")->required();
  add_lattice_output_options(sub, *o);
}

void add_critical(CLI::App& ref, Action& action) {
  auto [sub, o] = add_command<CriticalOptions>(
      ref, action, run_critical, "critical",
      "State of a lattice at its critical filling angle (air entry), one row per packing and size");
  add_packing_option(sub, o->packings, "simple_cubic (alias cubic) or fcc (alias tetrahedral); repeatable");
  sub->add_option("--diameter", o->diameters, "Sphere diameter, m (repeatable)");
  sub->add_option("--radius", o->radii, "Sphere radius, m (repeatable; instead of --diameter)");
  add_lattice_output_options(sub, *o);
}

void add_reference_command(CLI::App& app, Action& action) {
  CLI::App* ref =
      app.add_subcommand("reference", "Generate, inspect and regenerate stored references (reference/)");
  ref->require_subcommand(1);
  add_curve(*ref, action);
  add_critical(*ref, action);

  auto [show, show_path] = add_command<std::string>(
      *ref, action, run_show, "show", "Check a reference file (provenance, no NaN) and print its provenance");
  show->add_option("file", *show_path, "Reference CSV")->required();

  auto [update, u] = add_command<UpdateOptions>(
      *ref, action, run_update, "update",
      "Rerun a case (or take an earlier run, --from) and replace its closed-form/golden "
      "references; appends the changes to reference/CHANGELOG.md");
  update->add_option("--case", u->case_name, "The case whose references to regenerate")->required();
  update->add_option("--root", u->root, "Repository root (as for verify)");
  auto* out_opt =
      update->add_option("--out", u->out, "Keep the run output here (default: a temporary folder, removed)");
  update
      ->add_option("--from", u->from,
                   "Do not rerun: take the results an earlier run left in DIR/<case>/ (`wetdem verify --case "
                   "NAME --out DIR`, or the case's commands run into that layout)")
      ->excludes(out_opt);
  update
      ->add_flag("--ensemble", u->ensemble,
                 "Write the case's seed ensembles (reference/ensemble/: mean, sd, min, max per key over "
                 "ensemble_members seeds) instead of its goldens; member runs kept in --out (default "
                 "out/ensemble) and reused when rerun")
      ->excludes("--from");
  update->add_option("--member", u->member,
                     "With --ensemble: run only the member of this seed into --out and write nothing else (a "
                     "task of --scheduler slurm)");
  add_scheduler_options(*update, u->scheduler, "seed");
  update
      ->add_flag(
          "--reuse-stored", u->reuse_stored,
          "With --ensemble: a seed held by every stored members file (reference/ensemble/<case>/"
          "*.members.csv, same toolchain and build) is taken from there, not rerun (to add members); the "
          "first of them is rerun and must equal its stored rows, else nothing is written")
      ->needs("--ensemble");
}

const Registrar registrar{"reference", add_reference_command};
} // namespace

} // namespace wetdem::cli
