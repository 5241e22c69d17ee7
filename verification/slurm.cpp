#include "slurm.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "process.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace wetdem::verification {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

struct Captured {
  int status = 127; // exit code; 127 when it could not be started, 128 + signal when killed
  std::string output;
};

// Runs argv (searched in PATH), stdin from /dev/null, stdout and stderr captured together.
Captured capture(const std::vector<std::string>& argv) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return {};
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return {};
  }
  if (pid == 0) {
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  Captured c;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0)
      c.output.append(buf, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR)
      break;
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return c;
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && access((fs::path(d) / program).c_str(), X_OK) == 0) return true;
  return false;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r'))
    s.pop_back();
  return s;
}

std::string one_line(std::string s) {
  s = trimmed(std::move(s));
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

void require_name(const std::string& option, const std::string& value) {
  static const std::regex name("[A-Za-z0-9_.,:+-]+");
  if (!value.empty() && !std::regex_match(value, name))
    throw InputError(option + " '" + value +
                     "': a Slurm name is letters, digits and _ . , : + - (no blanks or shell characters)");
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

// The line of a shell script that runs `command` for the task in $task.
std::string command_text(const TaskCommand& command) {
  std::string line;
  for (const auto& a : command) {
    if (!line.empty()) line += ' ';
    line += a == "{task}" ? std::string("\"$task\"") : shell_quote(a);
  }
  return line;
}
} // namespace

std::string shell_quote(const std::string& s) {
  static const std::regex plain("[A-Za-z0-9_./=:,+@%-]+");
  if (std::regex_match(s, plain)) return s;
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void validate(const SlurmOptions& o) {
  require_name("--slurm-account", o.account);
  require_name("--slurm-partition", o.partition);
  // sbatch --time: minutes, minutes:seconds, hours:minutes:seconds, days-hours, days-hours:minutes,
  // days-hours:minutes:seconds.
  static const std::regex time("([0-9]+(:[0-9]{1,2}){0,2})|([0-9]+-[0-9]{1,2}(:[0-9]{1,2}){0,2})");
  if (!o.time.empty() &&
      (!std::regex_match(o.time, time) || o.time.find_first_not_of("0:-") == std::string::npos))
    throw InputError(
        "--slurm-time '" + o.time +
        "': give a positive time as Slurm reads it: MINUTES, MINUTES:SECONDS, HOURS:MINUTES:SECONDS, "
        "DAYS-HOURS, DAYS-HOURS:MINUTES or DAYS-HOURS:MINUTES:SECONDS (e.g. 90, 2:00:00, 1-12)");
  require_input(o.max_running >= 0, "--slurm-max-running", o.max_running, "must be >= 0 (0: no limit)");
  require_input(o.poll_s > 0.0 && o.poll_s <= 3600.0, "--slurm-poll", o.poll_s,
                "must be in (0, 3600] seconds");
  static const std::regex option("--[a-z][a-z0-9-]*(=[^\\s'\"\\\\$`]+)?");
  for (const auto& s : o.sbatch_options) {
    if (!std::regex_match(s, option))
      throw InputError("--slurm-option '" + s +
                       "': give one sbatch option as --name or --name=value (no blanks, quotes or $), e.g. "
                       "--qos=normal or --mem-per-cpu=2G");
    for (const char* own : {"--array", "--output", "--error", "--job-name", "--chdir", "--account",
                            "--partition", "--time", "--cpus-per-task", "--ntasks", "--wait", "--parsable"}) {
      const std::string p = own;
      if (s == p || s.rfind(p + "=", 0) == 0)
        throw InputError("--slurm-option '" + s + "': wetdem sets " + p +
                         " itself (account, partition and time have their own --slurm-* options)");
    }
  }
}

std::string slurm_time(double seconds) {
  const long minutes = static_cast<long>(std::ceil(std::max(seconds, 60.0) / 60.0));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%ld-%02ld:%02ld:00", minutes / 1440, minutes / 60 % 24, minutes % 60);
  return buf;
}

std::string tasks_file(const ArrayJob& job) {
  return (fs::path(job.folder) / "tasks.tsv").string();
}
std::string script_file(const ArrayJob& job) {
  return (fs::path(job.folder) / job.script_name).string();
}
std::string record_file(const std::string& folder) {
  return (fs::path(folder) / "job.json").string();
}
std::string task_log(const std::string& folder, std::size_t index, bool stderr_file) {
  return (fs::path(folder) / "logs" / ("task-" + std::to_string(index) + (stderr_file ? ".err" : ".out")))
      .string();
}

std::string tasks_text(const ArrayJob& job) {
  std::string t = "# " + job.job_name + ": Slurm array index<TAB>task, read by " + job.script_name + "\n";
  for (std::size_t i = 0; i < job.tasks.size(); ++i)
    t += std::to_string(i) + '\t' + job.tasks[i] + '\n';
  return t;
}

std::string sbatch_script(const ArrayJob& job, const SlurmOptions& o) {
  const std::string logs = (fs::path(job.folder) / "logs").string();
  std::string s = "#!/bin/bash\n";
  s += "# " + job.job_name + ": one Slurm array task per line of " + tasks_file(job) + ".\n";
  s += "# " + job.what + "\n";
  s += "# Generated by wetdem (docs/cluster.md). To rerun, repeat the wetdem command that wrote it (a plain\n"
       "# `sbatch " +
       script_file(job) + "` reruns the same tasks, but unknown to wetdem's job record).\n";
  s += "# Collect the outcomes: " + job.collect_hint + "\n";
  s += "#SBATCH --job-name=" + job.job_name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(job.tasks.size() - 1) +
       (o.max_running > 0 ? "%" + std::to_string(o.max_running) : std::string()) + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (!o.account.empty()) s += "#SBATCH --account=" + o.account + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  for (const auto& x : o.sbatch_options)
    s += "#SBATCH " + x + "\n";
  s += "#SBATCH --output=" + logs + "/task-%a.out\n";
  s += "#SBATCH --error=" + logs + "/task-%a.err\n";
  s += "#SBATCH --chdir=" + job.folder + "\n";
  s += "set -u\n";
  s += "export OMP_NUM_THREADS=1 # one OpenMP thread: the task holds one CPU (--cpus-per-task=1)\n";
  s += "index=${SLURM_ARRAY_TASK_ID:?this script runs as a Slurm array task (sbatch)}\n";
  s += "task=$(awk -F'\\t' -v i=\"$index\" '$1 == i { print $2 }' " + shell_quote(tasks_file(job)) + ")\n";
  s += "if [ -z \"$task\" ]; then\n  echo \"wetdem: no task $index in " + tasks_file(job) +
       "\" >&2\n  exit 2\nfi\n";
  s += "echo \"wetdem: task $index of job ${SLURM_ARRAY_JOB_ID:-?}: $task on $(hostname)\"\n";
  s += "status=0\n";
  for (const auto& c : job.commands)
    s += command_text(c) + " || status=$?\n";
  s += "exit $status\n";
  return s;
}

std::optional<JobRecord> read_job_record(const std::string& folder) {
  const std::string path = record_file(folder);
  std::ifstream f(path);
  if (!f) return std::nullopt;
  try {
    const json j = json::parse(f);
    return JobRecord{j.at("job_id").get<std::string>(), j.at("tasks").get<std::vector<std::string>>()};
  } catch (const json::exception& e) {
    throw InputError(path + ": damaged Slurm job record (" + std::string(e.what()) +
                     "); remove it if no job of it is left (squeue)");
  }
}

namespace {
// The states of the job's tasks still in the queue; nullopt when squeue fails (the reason in `error`).
std::optional<std::vector<std::string>> queued_states(const std::string& job_id, std::string& error) {
  const Captured c = capture({"squeue", "--noheader", "--array", "--jobs=" + job_id, "--format=%T"});
  if (c.status == 0) {
    std::vector<std::string> states;
    std::stringstream lines(c.output);
    for (std::string l; std::getline(lines, l);)
      if (!trimmed(l).empty()) states.push_back(trimmed(l));
    return states;
  }
  // A job that left the queue and was purged from the controller's memory (MinJobAge) is unknown to squeue.
  if (c.output.find("Invalid job id") != std::string::npos) return std::vector<std::string>{};
  error = c.status == 127 ? std::string("squeue not found on PATH") : one_line(c.output);
  return std::nullopt;
}
} // namespace

void require_no_live_job(const std::string& folder, const std::string& what) {
  const auto record = read_job_record(folder);
  if (!record || !on_path("squeue")) return;
  std::string error;
  const auto states = queued_states(record->job_id, error);
  if (states && !states->empty())
    throw InputError(what + ": Slurm job " + record->job_id + " (" + record_file(folder) + ") still has " +
                     std::to_string(states->size()) + " task(s) in the queue; wait for it (squeue --jobs=" +
                     record->job_id + ") or cancel it (scancel " + record->job_id + ")");
}

std::string submit_array(const ArrayJob& job, const SlurmOptions& o) {
  require_input(!job.tasks.empty(), "Slurm job array", 0, "has no task");
  if (!on_path("sbatch"))
    throw InputError("--scheduler slurm: sbatch is not on PATH; run on a machine of the cluster that submits "
                     "jobs (a login node), after loading Slurm (e.g. `module load slurm`)");
  fs::create_directories(fs::path(job.folder) / "logs");
  for (std::size_t i = 0; i < job.tasks.size(); ++i) { // never show an earlier submission's log as this one's
    fs::remove(task_log(job.folder, i));
    fs::remove(task_log(job.folder, i, true));
  }
  fs::remove(record_file(job.folder));
  io::write_text_atomically(tasks_file(job), tasks_text(job));
  io::write_text_atomically(script_file(job), sbatch_script(job, o));
  const Captured c = capture({"sbatch", "--parsable", script_file(job)});
  const std::string out = trimmed(c.output);
  const std::string last =
      out.substr(out.find_last_of('\n') == std::string::npos ? 0 : out.find_last_of('\n') + 1);
  const std::string id = last.substr(0, last.find(';')); // "id" or "id;cluster"
  if (c.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("sbatch " + script_file(job) + " refused the job (exit " + std::to_string(c.status) +
                     "): " + one_line(c.output));
  const json record = {{"job_id", id},
                       {"submitted", utc_now()},
                       {"script", script_file(job)},
                       {"task_list", tasks_file(job)},
                       {"tasks", job.tasks},
                       {"logs", (fs::path(job.folder) / "logs").string()},
                       {"collect", job.collect_hint}};
  io::write_text_atomically(record_file(job.folder), record.dump(1) + "\n");
  return id;
}

void wait_for_array(const std::string& job_id, std::size_t tasks, const SlurmOptions& o,
                    const std::function<std::size_t()>& finished, std::ostream& out) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::string last_line;
  int failed_polls = 0;
  for (;;) {
    std::string error;
    const auto states = queued_states(job_id, error);
    if (!states) {
      // A busy controller answers late or not at all: give it a few polls before giving up.
      if (++failed_polls >= 10)
        throw InputError("squeue failed 10 times in a row (" + error + "); Slurm job " + job_id +
                         " is left as it is: collect it later");
    } else {
      failed_polls = 0;
      std::map<std::string, std::size_t> count;
      for (const auto& s : *states)
        ++count[s];
      const std::size_t pending = count["PENDING"], running = count["RUNNING"] + count["COMPLETING"];
      const std::size_t other = states->size() - std::min(states->size(), pending + running);
      std::string line = "slurm job " + job_id + ": " + std::to_string(pending) + " pending, " +
                         std::to_string(running) + " running, ";
      if (other > 0) line += std::to_string(other) + " other, ";
      line += std::to_string(finished()) + " finished, of " + std::to_string(tasks);
      if (line != last_line)
        out << line << "; " << clock_text(std::chrono::duration<double>(clock::now() - start).count())
            << std::endl;
      last_line = line;
      if (states->empty()) return;
    }
    const auto until = clock::now() + std::chrono::duration<double>(o.poll_s);
    while (clock::now() < until) {
      if (interrupt_signal() != 0) {
        out << "wetdem: stopped waiting; Slurm job " << job_id << " keeps running (scancel " << job_id
            << " stops it)" << std::endl;
        throw_if_interrupted();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
}

std::string task_state(const std::string& job_id, std::size_t index) {
  const std::string id = job_id + "_" + std::to_string(index);
  const Captured a =
      capture({"sacct", "--noheader", "--parsable2", "--jobs=" + id, "--format=State,ExitCode"});
  if (a.status == 0 && !trimmed(a.output).empty()) {
    std::string first = trimmed(a.output.substr(0, a.output.find('\n')));
    const auto bar = first.find('|');
    if (bar != std::string::npos) first = first.substr(0, bar) + ", exit code " + first.substr(bar + 1);
    return first;
  }
  const Captured s = capture({"scontrol", "--oneliner", "show", "job", id});
  if (s.status != 0) return "";
  static const std::regex state("JobState=(\\S+)"), code("ExitCode=(\\S+)");
  std::smatch m1, m2;
  if (!std::regex_search(s.output, m1, state)) return "";
  return m1[1].str() + (std::regex_search(s.output, m2, code) ? ", exit code " + m2[1].str() : std::string());
}

} // namespace wetdem::verification
