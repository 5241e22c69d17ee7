#include "commands/slurm_submit.hpp"

#include "core/errors.hpp"
#include "ensemble.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace wetdem::cli {

namespace fs = std::filesystem;
using namespace verification;

namespace {
// The compare step and the start of a task on a loaded node, on top of the cases' own run-step limits.
constexpr double task_margin_s = 600.0;

SlurmOptions with_default_time(SlurmOptions o, double longest_run_s) {
  if (o.time.empty()) o.time = slurm_time(longest_run_s + task_margin_s);
  return o;
}

// An outcome recorded by a compare step after a run step that finished (its comparisons may have failed).
bool finished_outcome(const RunContext& ctx, const std::string& case_name) {
  try {
    return read_outcome(ctx, case_name).run.ok;
  } catch (const InputError&) {
    return false;
  }
}

std::string logs_text(const std::string& folder, std::size_t index) {
  return task_log(folder, index) + ", " + task_log(folder, index, true);
}

void print_submitted(const std::string& id, const ArrayJob& job, const SlurmOptions& o, std::ostream& out) {
  out << "submitted Slurm job " << id << ": " << job.tasks.size() << " task(s), time limit " << o.time
      << " each; script " << script_file(job) << ", task list " << tasks_file(job) << ", logs "
      << (fs::path(job.folder) / "logs").string() << "/task-<index>.{out,err}" << std::endl;
}

// Waits for the array, or (--no-wait) says how to follow and collect it. True when it has ended.
bool wait_or_return(const std::string& id, const ArrayJob& job, const SchedulerOptions& o,
                    const std::function<std::size_t()>& finished) {
  if (o.no_wait) {
    std::cout << "not waiting (--no-wait): follow it with `squeue --jobs=" << id
              << "`; when it has left the queue, collect with\n  " << job.collect_hint << std::endl;
    return false;
  }
  wait_for_array(id, job.tasks.size(), o.slurm, finished, std::cout);
  return true;
}
} // namespace

void add_scheduler_options(CLI::App& sub, SchedulerOptions& o, const std::string& task) {
  sub.add_option("--scheduler", o.scheduler,
                 "local (this machine) or slurm: one Slurm array task per " + task +
                     " (sbatch), then collect (docs/cluster.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "slurm"}));
  auto& s = o.slurm;
  o.slurm_only = {
      sub.add_option("--slurm-account", s.account, "sbatch --account (default: the cluster's)"),
      sub.add_option("--slurm-partition", s.partition, "sbatch --partition (default: the cluster's)"),
      sub.add_option("--slurm-time", s.time,
                     "Time limit of one task, as sbatch --time reads it (90, 2:00:00, 1-12; default: the " +
                         task + "'s own run-step limit + 10 min)"),
      sub.add_option("--slurm-max-running", s.max_running, "At most this many tasks at once (0: no limit)"),
      sub.add_option(
          "--slurm-option", s.sbatch_options,
          "One more sbatch option for every task, e.g. --qos=normal or --mem-per-cpu=2G (repeatable)"),
      sub.add_option("--slurm-poll", s.poll_s, "Seconds between squeue polls while waiting")
          ->capture_default_str(),
      sub.add_flag("--no-wait", o.no_wait, "Submit, print the job id and how to collect, and return")};
}

void check_scheduler_options(const SchedulerOptions& o) {
  if (!o.is_slurm())
    for (const CLI::Option* opt : o.slurm_only)
      if (opt->count() > 0)
        throw InputError(opt->get_name() + " applies to --scheduler slurm only (given: --scheduler " +
                         o.scheduler + ")");
  if (o.is_slurm()) validate(o.slurm);
}

std::string verify_slurm_folder(const RunContext& ctx) {
  return (fs::path(ctx.out) / "slurm").string();
}

bool submit_verify_array(const RunContext& ctx, const std::vector<CaseSpec>& cases, const SchedulerOptions& o,
                         const std::string& bitwise, const std::string& collect_hint) {
  double longest = 0.0;
  for (const auto& c : cases)
    longest = std::max(longest, case_timeout_s(c));
  const SlurmOptions slurm = with_default_time(o.slurm, longest);
  ArrayJob job;
  job.folder = verify_slurm_folder(ctx); // its queued job was refused before (verify.cpp)
  job.job_name = "wetdem-verify";
  job.script_name = "verify.sbatch";
  job.what = "A task runs its case's run step, then its compare step (which records the outcome, also of a "
             "failed run), into " +
             ctx.out + ".";
  for (const auto& c : cases) {
    if (o.resume && finished_outcome(ctx, c.name)) continue;
    job.tasks.push_back(c.name);
    for (const char* record : {"run.json", "outcome.json"}) // never collect an earlier run's record
      fs::remove(fs::path(case_out_dir(ctx, c.name)) / record);
  }
  const TaskCommand verify = {ctx.wetdem, "verify", "--root", ctx.root, "--out", ctx.out, "--case", "{task}"};
  TaskCommand run = verify, compare = verify;
  run.insert(run.end(), {"--step", "run"});
  if (o.resume)
    run.push_back("--resume"); // a task that hit its time limit goes on from its finished commands
  compare.insert(compare.end(), {"--step", "compare", "--bitwise", bitwise});
  job.commands = {run, compare};
  job.collect_hint = collect_hint;
  if (job.tasks.empty()) {
    std::cout << "--resume: every case has its outcome; nothing submitted" << std::endl;
    return true;
  }
  if (o.resume)
    std::cout << "--resume: " << cases.size() - job.tasks.size() << " of " << cases.size()
              << " case(s) kept, their outcomes finished" << std::endl;
  const std::string id = submit_array(job, slurm);
  print_submitted(id, job, slurm, std::cout);
  return wait_or_return(id, job, o, [&] {
    return static_cast<std::size_t>(
        std::count_if(job.tasks.begin(), job.tasks.end(), [&](const std::string& c) {
          return fs::exists(fs::path(case_out_dir(ctx, c)) / "outcome.json");
        }));
  });
}

CaseOutcome collected_outcome(const RunContext& ctx, const std::string& case_name) {
  try {
    return read_outcome(ctx, case_name);
  } catch (const InputError&) {
    const std::string folder = verify_slurm_folder(ctx);
    const auto record = read_job_record(folder);
    if (!record) throw;
    const auto it = std::find(record->tasks.begin(), record->tasks.end(), case_name);
    if (it == record->tasks.end()) throw;
    const auto index = static_cast<std::size_t>(it - record->tasks.begin());
    const std::string state = task_state(record->job_id, index);
    const std::string task = "Slurm task " + std::to_string(index) + " of job " + record->job_id +
                             (state.empty() ? std::string() : " (" + state + ")");
    CaseOutcome o;
    o.name = case_name;
    try {
      o.run = read_run_outcome(ctx, case_name);
      o.error = task + ": no outcome recorded by the compare step; logs " + logs_text(folder, index);
    } catch (const InputError&) {
      o.run = {false,
               task + " ended without a run record (time limit, memory, node?); logs " +
                   logs_text(folder, index),
               0.0};
    }
    return o;
  }
}

void print_failed_tasks(const RunContext& ctx, const std::vector<CaseOutcome>& failed) {
  const std::string folder = verify_slurm_folder(ctx);
  const auto record = read_job_record(folder);
  if (!record || failed.empty()) return;
  bool header = false;
  for (const auto& o : failed) {
    const auto it = std::find(record->tasks.begin(), record->tasks.end(), o.name);
    if (it == record->tasks.end()) continue;
    if (!header) std::cerr << "failed Slurm tasks of job " << record->job_id << ":\n";
    header = true;
    const auto index = static_cast<std::size_t>(it - record->tasks.begin());
    std::cerr << "  " << o.name << " (task " << index << "): logs " << logs_text(folder, index)
              << "; the case's own log " << case_out_dir(ctx, o.name) << "/run.log\n";
  }
}

bool submit_ensemble_array(const RunContext& ctx, const CaseSpec& spec, const SchedulerOptions& o,
                           const std::string& collect_hint) {
  const auto seeds = ensemble_seeds(spec);
  const SlurmOptions slurm = with_default_time(o.slurm, case_timeout_s(spec));
  ArrayJob job;
  job.folder = (fs::path(ctx.out) / (spec.name + "-ensemble") / "slurm").string();
  require_no_live_job(job.folder, "--scheduler slurm");
  job.job_name = "wetdem-ensemble-" + spec.name;
  job.script_name = "ensemble.sbatch";
  job.what = "A task runs one seed of case " + spec.name + "'s ensemble into " + ctx.out + "/" + spec.name +
             "-ensemble/seed-<seed> (a member that already ran with the same scenes is reused).";
  for (auto s : seeds)
    job.tasks.push_back(std::to_string(s));
  job.commands = {{ctx.wetdem, "reference", "update", "--root", ctx.root, "--case", spec.name, "--ensemble",
                   "--out", ctx.out, "--member", "{task}"}};
  job.collect_hint = collect_hint;
  auto member_ok = [&](std::int64_t seed) {
    const RunContext m{ctx.root, ensemble_member_out(ctx, spec, seed), ctx.wetdem};
    try {
      return read_run_outcome(m, spec.name).ok;
    } catch (const InputError&) {
      return false;
    }
  };
  const std::string id = submit_array(job, slurm);
  print_submitted(id, job, slurm, std::cout);
  if (!wait_or_return(id, job, o, [&] {
        return static_cast<std::size_t>(std::count_if(seeds.begin(), seeds.end(), member_ok));
      }))
    return false;
  std::string failed;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (!member_ok(seeds[i])) {
      const std::string state = task_state(id, i);
      failed += "\n  seed " + std::to_string(seeds[i]) + " (task " + std::to_string(i) +
                (state.empty() ? std::string() : ", " + state) + "): logs " + logs_text(job.folder, i);
    }
  if (!failed.empty())
    throw CheckFailure("case " + spec.name + ": ensemble members failed on Slurm job " + id +
                       ", nothing written:" + failed +
                       "\nresubmit the same command: the members that ran are reused");
  return true;
}

} // namespace wetdem::cli
