#pragma once
// `--scheduler slurm` of `wetdem verify` (one array task per case) and of `wetdem reference update
// --ensemble` (one task per seed): the options, the submission, the wait and what the collection needs
// (docs/cluster.md).
#include "runner.hpp"
#include "slurm.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::cli {

struct SchedulerOptions {
  std::string scheduler = "local";
  verification::SlurmOptions slurm;
  bool no_wait = false;
  bool resume = false;                  // verify: submit only the cases without a finished outcome
  std::vector<CLI::Option*> slurm_only; // given without --scheduler slurm: refused
  bool is_slurm() const { return scheduler == "slurm"; }
};

// --scheduler, --slurm-account, --slurm-partition, --slurm-time, --slurm-max-running, --slurm-option,
// --slurm-poll, --no-wait. `task` says what one array task runs ("case", "seed").
void add_scheduler_options(CLI::App& sub, SchedulerOptions& o, const std::string& task);
// InputError for a --slurm-* option without --scheduler slurm, and for the values (verification::validate).
void check_scheduler_options(const SchedulerOptions& o);

// The folder of a verify run's array: <out>/slurm.
std::string verify_slurm_folder(const verification::RunContext& ctx);

// Submits one task per case (its run step, then its compare step), after removing the cases' earlier run and
// outcome records; with --resume only the cases whose outcome is missing or whose run did not finish. Waits
// for the array unless --no-wait; returns true when the outcomes are there to collect.
bool submit_verify_array(const verification::RunContext& ctx,
                         const std::vector<verification::CaseSpec>& cases, const SchedulerOptions& o,
                         const std::string& bitwise, const std::string& collect_hint);

// The outcome the compare step of `case_name` recorded; when it recorded none and the case was a task of the
// array recorded in <out>/slurm, a failed outcome naming the task, what Slurm says of it and its log files.
// InputError as read_outcome otherwise.
verification::CaseOutcome collected_outcome(const verification::RunContext& ctx,
                                            const std::string& case_name);
// Prints each failed case that was an array task, with its task index and log files.
void print_failed_tasks(const verification::RunContext& ctx,
                        const std::vector<verification::CaseOutcome>& failed);

// The ensemble of `spec` as one task per seed (`wetdem reference update --ensemble --member SEED`), members
// in ctx.out/<case>-ensemble/, the array's files in ctx.out/<case>-ensemble/slurm. Waits unless --no-wait;
// returns true when every member ran (CheckFailure naming each failed seed and its log otherwise).
bool submit_ensemble_array(const verification::RunContext& ctx, const verification::CaseSpec& spec,
                           const SchedulerOptions& o, const std::string& collect_hint);

} // namespace wetdem::cli
