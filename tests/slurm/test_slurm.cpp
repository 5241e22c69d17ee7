// The job-array files of --scheduler slurm (verification/slurm.hpp), without Slurm: the task list, the
// generated sbatch script, the time format and the option checks.
#include "core/errors.hpp"
#include "slurm.hpp"

#include <catch2/catch.hpp>

using namespace wetdem::verification;
using Catch::Matchers::Contains;

namespace {
ArrayJob job() {
  ArrayJob j;
  j.folder = "/shared/my out/slurm";
  j.job_name = "wetdem-verify";
  j.script_name = "verify.sbatch";
  j.what = "A task runs a case.";
  j.tasks = {"case-a", "case-b"};
  j.commands = {{"/opt/wetdem", "verify", "--out", "/shared/my out", "--case", "{task}"}};
  j.collect_hint = "wetdem verify --step report";
  return j;
}
} // namespace

TEST_CASE("slurm: a time limit in sbatch's D-HH:MM:SS, rounded up to minutes", "[slurm]") {
  CHECK(slurm_time(900.0 + 600.0) == "0-00:25:00");
  CHECK(slurm_time(1.0) == "0-00:01:00");
  CHECK(slurm_time(12.0 * 3600.0 + 61.0) == "0-12:02:00");
  CHECK(slurm_time(3.0 * 86400.0) == "3-00:00:00");
}

TEST_CASE("slurm: the task list maps array indices to tasks", "[slurm]") {
  CHECK(tasks_text(job()) ==
        "# wetdem-verify: Slurm array index<TAB>task, read by verify.sbatch\n0\tcase-a\n1\tcase-b\n");
  CHECK(tasks_file(job()) == "/shared/my out/slurm/tasks.tsv");
  CHECK(task_log("/x/slurm", 3) == "/x/slurm/logs/task-3.out");
  CHECK(task_log("/x/slurm", 3, true) == "/x/slurm/logs/task-3.err");
}

TEST_CASE("slurm: the script sets the options, one CPU and thread per task, logs per task", "[slurm]") {
  SlurmOptions o;
  o.account = "proj1";
  o.partition = "short";
  o.time = "1:00:00";
  o.max_running = 4;
  o.sbatch_options = {"--qos=normal"};
  const std::string s = sbatch_script(job(), o);
  for (const char* line :
       {"#SBATCH --array=0-1%4\n", "#SBATCH --cpus-per-task=1\n", "#SBATCH --time=1:00:00\n",
        "#SBATCH --account=proj1\n", "#SBATCH --partition=short\n", "#SBATCH --qos=normal\n",
        "#SBATCH --output=/shared/my out/slurm/logs/task-%a.out\n",
        "#SBATCH --error=/shared/my out/slurm/logs/task-%a.err\n", "export OMP_NUM_THREADS=1",
        "'/shared/my out/slurm/tasks.tsv'",
        "/opt/wetdem verify --out '/shared/my out' --case \"$task\" || status=$?\n"})
    CHECK_THAT(s, Contains(line));
  SlurmOptions none; // no account, partition or time: the cluster's defaults
  const std::string d = sbatch_script(job(), none);
  CHECK_THAT(d, !Contains("--account") && !Contains("--partition") && !Contains("--time") &&
                    Contains("--array=0-1\n"));
}

TEST_CASE("slurm: options are checked, naming the option and what is allowed", "[slurm]") {
  auto with = [](auto set) {
    SlurmOptions o;
    set(o);
    return o;
  };
  CHECK_NOTHROW(validate(with([](SlurmOptions& o) { o.time = "2-12:30"; })));
  CHECK_NOTHROW(validate(with([](SlurmOptions& o) { o.time = "90"; })));
  CHECK_THROWS_WITH(validate(with([](SlurmOptions& o) { o.time = "2h"; })), Contains("--slurm-time '2h'"));
  CHECK_THROWS_WITH(validate(with([](SlurmOptions& o) { o.time = "0"; })), Contains("positive"));
  CHECK_THROWS_WITH(validate(with([](SlurmOptions& o) { o.partition = "a;rm"; })),
                    Contains("--slurm-partition"));
  CHECK_THROWS_WITH(validate(with([](SlurmOptions& o) { o.sbatch_options = {"--output=x"}; })),
                    Contains("wetdem sets --output itself"));
  CHECK_THROWS_WITH(validate(with([](SlurmOptions& o) { o.sbatch_options = {"--mem=$(x)"}; })),
                    Contains("--slurm-option"));
  CHECK_THROWS_WITH(validate(with([](SlurmOptions& o) { o.max_running = -1; })),
                    Contains("--slurm-max-running"));
  CHECK_THROWS_WITH(validate(with([](SlurmOptions& o) { o.poll_s = 0.0; })), Contains("--slurm-poll"));
}

TEST_CASE("slurm: shell quoting", "[slurm]") {
  CHECK(shell_quote("/a/b-c_d.e") == "/a/b-c_d.e");
  CHECK(shell_quote("a b") == "'a b'");
  CHECK(shell_quote("it's") == "'it'\\''s'");
}
