#pragma once
// Independent runs as one Slurm job array (docs/cluster.md): `wetdem verify --scheduler slurm` (one task per
// case) and `wetdem reference update --ensemble --scheduler slurm` (one task per seed). Beside the outputs,
// in one folder: the task list (tasks.tsv: array index, task name), the generated sbatch script, the job
// record (job.json) and one stdout and one stderr file per task (logs/). Every file goes through
// io::AtomicFile. Waiting polls squeue, so no accounting (sacct) is needed; a task's result is read from the
// files it wrote.
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace wetdem::verification {

struct SlurmOptions {
  std::string account;                     // --account; empty: the cluster's default
  std::string partition;                   // --partition; empty: the cluster's default
  std::string time;                        // --time (Slurm's formats); empty: the caller's default
  int max_running = 0;                     // at most this many tasks at once (--array=0-N%M); 0: no limit
  std::vector<std::string> sbatch_options; // more #SBATCH lines, each one option (e.g. --qos=normal)
  double poll_s = 10.0;                    // seconds between squeue polls while waiting
  bool wait = true;                        // false: submit and return (--no-wait)
};

// InputError naming the option and what is allowed: a time Slurm cannot read, a name with blanks or shell
// characters, an extra option that is not one "--name[=value]" word.
void validate(const SlurmOptions& o);
// Seconds as Slurm's D-HH:MM:SS, rounded up to whole minutes.
std::string slurm_time(double seconds);

// A command of a task: its arguments, the word "{task}" standing for the task's name.
using TaskCommand = std::vector<std::string>;

struct ArrayJob {
  std::string folder;                // holds tasks.tsv, <script>, job.json, logs/
  std::string job_name;              // e.g. wetdem-verify
  std::string script_name;           // e.g. verify.sbatch
  std::string what;                  // one line for the script's header: what a task runs
  std::vector<std::string> tasks;    // task i is array index i
  std::vector<TaskCommand> commands; // run in order by every task; the task's exit status is the last failure
  std::string collect_hint;          // the command that collects the outcomes (for --no-wait and the script)
};

std::string tasks_file(const ArrayJob& job);
std::string script_file(const ArrayJob& job);
std::string record_file(const std::string& folder);
// The stdout and stderr files of task `index`.
std::string task_log(const std::string& folder, std::size_t index, bool stderr_file = false);

std::string tasks_text(const ArrayJob& job);
std::string sbatch_script(const ArrayJob& job, const SlurmOptions& o);

// The job an earlier submission into `folder` recorded (job.json), with its task names; nullopt when none.
struct JobRecord {
  std::string job_id;
  std::vector<std::string> tasks;
};
std::optional<JobRecord> read_job_record(const std::string& folder);

// InputError naming the job when the job recorded in `folder` still has tasks in the queue (squeue), so that
// neither a second submission nor a collection runs over it. Nothing is checked without squeue or a record.
void require_no_live_job(const std::string& folder, const std::string& what);

// Writes the task list and the script, submits them with sbatch and writes the job record; returns the job
// id. InputError when sbatch is not on PATH or refuses the job (its message quoted).
std::string submit_array(const ArrayJob& job, const SlurmOptions& o);

// Polls squeue until no task of the job is left; prints a status line whenever the counts change
// ("slurm job 12: 1 pending, 2 running, 0 left the queue, of 3; 0:42"). `finished()` counts the tasks that
// wrote their result. Throws Interrupted (process.hpp) after SIGINT/SIGTERM, the job left running.
void wait_for_array(const std::string& job_id, std::size_t tasks, const SlurmOptions& o,
                    const std::function<std::size_t()>& finished, std::ostream& out);

// What Slurm says about a task that wrote no result (e.g. "TIMEOUT, exit code 0:15"), from sacct or, without
// accounting, scontrol while the job is still known; empty when neither knows.
std::string task_state(const std::string& job_id, std::size_t index);

// Single-quoted for a POSIX shell.
std::string shell_quote(const std::string& s);

} // namespace wetdem::verification
