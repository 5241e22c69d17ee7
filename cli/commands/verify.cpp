// wetdem verify: runs the cases of cases/ against the stored references of reference/ and writes
// DIR/summary.json, DIR/report.md and DIR/report.html (issue 7). Each case's commands are processes of their
// own; with --step a case's run and compare steps, and the report, can be spread over processes or machines
// (ctest -j, a job array): see cases/README.md.
#include "build_info.hpp"
#include "commands/registry.hpp"
#include "commands/slurm_submit.hpp"
#include "commands/verify_common.hpp"
#include "core/compiler.hpp"
#include "core/errors.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "parallel.hpp"
#include "report.hpp"
#include "root.hpp"
#include "runner.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <unistd.h>

namespace wetdem::cli {

namespace {
using namespace verification;

struct VerifyOptions {
  std::string tier = "fast";
  std::vector<std::string> cases;
  std::string out = "out/verify";
  std::optional<std::string> root;
  std::string step = "all";
  int jobs = 1;
  bool list = false;
  std::string bitwise = "auto";
  SchedulerOptions scheduler; // --scheduler slurm: the cases as a job array (commands/slurm_submit.hpp)
};

BitwiseMode bitwise_mode(const std::string& s) {
  return s == "skip" ? BitwiseMode::skip : s == "only" ? BitwiseMode::only : BitwiseMode::automatic;
}

// The exit code ctest reads as "skipped" (SKIP_RETURN_CODE): --bitwise only on a build whose toolchain did
// not record the goldens.
constexpr int skip_exit_code = 77;

std::string counts(const CaseOutcome& o) {
  int pass = 0, fail = 0, reported = 0, skipped = 0;
  for (const auto& r : o.rows) {
    pass += r.status == Status::pass;
    fail += r.status == Status::fail;
    reported += r.status == Status::reported;
    skipped += r.status == Status::skipped;
  }
  return std::to_string(pass) + " pass, " + std::to_string(fail) + " fail, " + std::to_string(reported) +
         " reported" + (skipped ? ", " + std::to_string(skipped) + " bitwise skipped" : std::string());
}

void print_failures(const CaseOutcome& o) {
  if (!o.run.ok) std::cerr << "  run failed: " << o.run.error << '\n';
  if (!o.error.empty()) std::cerr << "  error: " << o.error << '\n';
  int shown = 0;
  for (const auto& r : o.rows)
    if (r.status == Status::fail && shown++ < 10)
      std::cerr << std::setprecision(17) << "  fail: " << r.quantity << ": ours " << r.value << ", reference "
                << r.reference << ", deviation " << r.deviation << ", tolerance " << r.tolerance
                << (r.note.empty() ? "" : " (" + r.note + ")") << '\n';
  for (const auto& f : o.figures)
    if (!f.message.empty()) std::cerr << "  figure " << f.name << " not rendered: " << f.message << '\n';
}

void progress(std::size_t i, std::size_t n, const CaseOutcome& o) {
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.2f s", o.run.seconds);
  std::cout << "[" << i + 1 << "/" << n << "] " << o.name << ": " << case_status(o) << " (" << counts(o)
            << "; run " << secs << ")" << std::endl;
  print_failures(o);
}

int list_cases(const std::vector<CaseSpec>& cases) {
  for (const auto& c : cases)
    std::cout << c.name << "  tier=" << to_string(c.tier) << " label=" << to_string(c.label) << "\n  "
              << c.shows << '\n';
  return 0;
}

// Two verify runs into one --out would overwrite each other's case folders and report (issue #17): a whole
// run holds --out exclusively; a run of selected cases (ctest runs one process per case, concurrently) holds
// it shared and each of its cases exclusively. The children of --jobs run under their parent's locks.
std::vector<std::unique_ptr<OutputLock>> lock_output(const RunContext& ctx, const VerifyOptions& o,
                                                     const std::vector<CaseSpec>& cases) {
  std::vector<std::unique_ptr<OutputLock>> locks;
  if (const char* held = std::getenv("WETDEM_VERIFY_LOCK_HELD"); held && std::string(held) == "1")
    return locks;
  const std::string what = "--out " + ctx.out;
  // A Slurm submission holds --out shared while it waits: its tasks take the case locks.
  const bool slurm = o.scheduler.is_slurm() && o.step == "all";
  const bool whole = !slurm && o.cases.empty() && (o.step == "all" || o.step == "report");
  locks.push_back(std::make_unique<OutputLock>(ctx.out + "/.wetdem-verify.lock", whole, what));
  if (!whole && !slurm)
    for (const auto& c : cases)
      locks.push_back(std::make_unique<OutputLock>(ctx.out + "/.locks/" + c.name + ".lock", true,
                                                   what + " (case " + c.name + ")"));
  return locks;
}

// The report's header (report_model.hpp): when, built from what, by which compiler, where, how long.
ReportInfo report_info(const std::string& tier, const std::string& root,
                       std::chrono::steady_clock::time_point start) {
  char date[64] = "unknown", host[256] = "unknown";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (gmtime_r(&now, &utc)) std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", &utc);
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {version_string, tier, root, date, build_commit, compiler_text(), host, wall};
}

// The same selection, collected by a later report step (for --scheduler slurm --no-wait).
std::string collect_command(const RunContext& ctx, const VerifyOptions& o) {
  std::string c =
      "wetdem verify --step report --root " + shell_quote(ctx.root) + " --out " + shell_quote(ctx.out);
  for (const auto& name : o.cases)
    c += " --case " + shell_quote(name);
  return o.cases.empty() ? c + " --tier " + o.tier : c;
}

void check_scheduler(const VerifyOptions& o) {
  check_scheduler_options(o.scheduler);
  if (!o.scheduler.is_slurm()) return;
  if (o.step != "all" && o.step != "report")
    throw InputError("--scheduler slurm runs the run and compare steps as array tasks: give --step all (the "
                     "default) or report, not --step " +
                     o.step);
  if (o.jobs > 1)
    throw InputError(
        "--jobs is for local runs; with --scheduler slurm every case is a task of its own (limit "
        "how many run at once with --slurm-max-running)");
  if (o.bitwise == "only")
    throw InputError("--bitwise only with --scheduler slurm: check the bitwise goldens after the array, with "
                     "`wetdem verify --step compare --bitwise only` on a machine of the goldens' toolchain");
}

int run_verify(const VerifyOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  check_scheduler(o);
  const std::string root = resolve_root(o.root, WETDEM_SOURCE_DIR);
  const std::vector<CaseSpec> cases = discover_cases(root, o.cases, parse_tier(o.tier));
  if (o.list) return list_cases(cases);
  const RunContext ctx{root, std::filesystem::absolute(o.out).string(), current_executable(),
                       o.scheduler.resume, std::string(build_commit) + ", " + compiler_text()};
  io::require_writable_folder(ctx.out, "--out"); // before any case runs
  // Nothing but the array's own tasks (--step run, compare) writes into --out while its Slurm job is queued.
  if (o.step == "report" || o.step == "all")
    require_no_live_job(verify_slurm_folder(ctx), "--step " + o.step);
  const auto locks = lock_output(ctx, o, cases);
  const std::string tier_label = o.cases.empty() ? o.tier : "selected cases";
  std::cout << "wetdem verify: " << cases.size() << " case(s), tier " << tier_label << ", root " << root
            << ", out " << ctx.out << std::endl;

  std::string step = o.step;
  if (o.scheduler.is_slurm() && step == "all") {
    if (!submit_verify_array(ctx, cases, o.scheduler, o.bitwise, collect_command(ctx, o))) return 0;
    step = "report"; // the tasks ran both steps: collect their outcomes
  }
  bool failed = false;
  const std::size_t n = cases.size();
  auto run_line = [n](std::size_t i, const std::string& name, const RunOutcome& run) {
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.2f s", run.seconds);
    std::cout << "[" << i + 1 << "/" << n << "] " << name << ": run " << (run.ok ? "ok" : "FAILED") << " ("
              << secs << ")" << std::endl;
    if (!run.ok) std::cerr << "  " << run.error << '\n';
  };
  auto kept_line = [&](const CaseSpec& spec, const RunOutcome& run) {
    if (run.kept_commands > 0)
      std::cout << "  --resume: " << run.kept_commands << " of " << spec.run.size()
                << " command(s) finished earlier, kept (" << spec.name << "/" << run_record_file << ")"
                << std::endl;
  };
  // One case's compare step (or, for --step report, the outcome it recorded) and its progress line.
  std::vector<CaseReport> reports;
  auto finish = [&](std::size_t i, const RunOutcome* run) {
    const CaseSpec& spec = cases[i];
    CaseOutcome outcome;
    if (step == "report") {
      outcome = collected_outcome(ctx, spec.name);
      progress(i, n, outcome);
    } else {
      outcome =
          compare_case(ctx, spec, run ? *run : read_run_outcome(ctx, spec.name), bitwise_mode(o.bitwise));
      if (o.bitwise != "only") write_outcome(ctx, outcome); // a bitwise check leaves the case's outcome alone
      progress(i, n, outcome);
    }
    failed = failed || outcome.failed();
    reports.push_back({spec, outcome});
  };

  if (step == "compare" || step == "report") {
    for (std::size_t i = 0; i < n; ++i)
      finish(i, nullptr);
  } else if (o.jobs > 1) { // run steps as concurrent child processes, then the compare steps in order
    const auto runs = run_cases_in_parallel(
        ctx, cases, o.jobs, [&](std::size_t i, const RunOutcome& r) { run_line(i, cases[i].name, r); });
    for (std::size_t i = 0; i < n; ++i) {
      failed = failed || !runs[i].ok;
      if (o.step == "all") finish(i, &runs[i]);
    }
  } else { // one case after the other in this process: run, then compare
    for (std::size_t i = 0; i < n; ++i) {
      if (o.step == "all")
        std::cout << "[" << i + 1 << "/" << n << "] " << cases[i].name << " ..." << std::endl;
      const RunOutcome run = run_case(ctx, cases[i]);
      write_run_outcome(ctx, cases[i].name, run);
      kept_line(cases[i], run);
      failed = failed || !run.ok;
      if (o.step == "run")
        run_line(i, cases[i].name, run);
      else
        finish(i, &run);
    }
  }
  if (o.step == "run") return failed ? 1 : 0;
  if (o.bitwise == "only" && !failed) { // nothing compared: every bitwise golden is of another toolchain
    bool any_compared = false;
    for (const auto& r : reports)
      for (const auto& row : r.outcome.rows)
        any_compared = any_compared || row.status != Status::skipped;
    if (!any_compared) {
      std::cout << "SKIPPED: no bitwise golden of this build's toolchain ("
                << (reports.empty() || reports.front().outcome.rows.empty()
                        ? std::string("no bitwise comparisons")
                        : reports.front().outcome.rows.front().note)
                << ")" << std::endl;
      return skip_exit_code;
    }
  }
  if (o.bitwise == "only") return failed ? 1 : 0;
  if (step == "report") {
    std::vector<CaseOutcome> failures;
    for (const auto& r : reports)
      if (r.outcome.failed()) failures.push_back(r.outcome);
    print_failed_tasks(ctx, failures);
  }
  if (step == "all" || step == "report") {
    write_report(reports, report_info(tier_label, root, start), ctx.out);
    std::cout << "wetdem verify: " << (failed ? "FAILED" : "passed") << "; report in " << ctx.out
              << "/report.html (report.md, summary.json)" << std::endl;
  }
  return failed ? 1 : 0;
}

void add_verify_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<VerifyOptions>(
      app, action, run_verify, "verify", "Run the verification and validation cases and write the report");
  sub->add_option(
         "--tier", o->tier,
         "fast (CI, minutes), full (the paper's cases at its sizes; includes fast) or study (wetdem's "
         "own studies at scale; includes full)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fast", "full", "study"}));
  sub->add_option("--case", o->cases, "Only this case (repeatable); runs it whatever its tier");
  sub->add_option("--out", o->out, "Output folder: summary.json, report.md, report.html, one folder per case")
      ->capture_default_str();
  sub->add_option("--root", o->root,
                  "Repository root holding cases/ and reference/ (default: $WETDEM_ROOT, "
                  "then the source folder wetdem was built from, then the current folder's parents)");
  sub->add_option(
         "--step", o->step,
         "all; or one step, to spread cases over processes: run (the case's commands), compare (needs run; "
         "writes <out>/<case>/outcome.json), report (collects the outcomes)")
      ->capture_default_str()
      ->check(CLI::IsMember({"all", "run", "compare", "report"}));
  sub->add_option("--jobs,-j", o->jobs, "Run the run steps of this many cases at once, each a child process")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_flag("--list", o->list, "List the selected cases and exit");
  add_scheduler_options(*sub, o->scheduler, "case");
  sub->add_flag(
      "--resume", o->scheduler.resume,
      "Go on where a stopped verify (killed, timed out, a failed node) left off: a case whose "
      "commands all finished with this build keeps its run (compared again); another goes on after "
      "the commands it finished, a killed `wetdem run` from its checkpoint (--resume-or-start); with "
      "--scheduler slurm only the cases without a finished outcome are submitted");
  sub->add_option(
         "--bitwise", o->bitwise,
         "auto: bitwise goldens (random packings, ctest label bitwise) compared where this build's "
         "toolchain recorded them, skipped with the reason elsewhere; skip: never; only: nothing else "
         "(exit 77 when every one is of another toolchain; no report, no outcome written)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "skip", "only"}));
}

const Registrar registrar{"verify", add_verify_command};
} // namespace

} // namespace wetdem::cli
