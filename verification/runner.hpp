#pragma once
// One case, in two steps that may run in separate processes (ctest fixtures, a job array):
//   run:     the case's commands, each a process of its own, in the case folder; output in <out>/<case>/
//   compare: every comparison and figure; the outcome is written to <out>/<case>/outcome.json
// and a report step that collects the outcomes of many cases (report.hpp).
#include "compare.hpp"
#include "figures.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace wetdem::verification {

struct RunContext {
  std::string root;   // repository root (cases/, reference/)
  std::string out;    // the output folder; each case writes into out/<case>/
  std::string wetdem; // the wetdem executable, substituted for {wetdem}
  // verify --resume: a case goes on after the commands an earlier, stopped run step finished (its record,
  // run_record_file), when they, the case's scene files and the build are the same; else it starts over.
  bool resume = false;
  std::string build = {}; // this build's identity (commit, compiler), kept in the record
};

struct RunOutcome {
  bool ok = true;
  std::string error;             // the failed command and its exit code
  double seconds = 0.0;          // wall time of the run step (informational only, never checked)
  std::size_t kept_commands = 0; // --resume: commands an earlier run step finished (not in run.json)
};

// <out>/<case>/run-progress.json: the build, the scene files and the command lines of the commands that
// finished (exit 0), rewritten (atomically) after each; read by a run step with RunContext::resume.
inline constexpr const char* run_record_file = "run-progress.json";

struct CaseOutcome {
  std::string name;
  RunOutcome run;
  std::vector<ComparisonRow> rows;
  std::vector<FigureOutcome> figures;
  std::string error;   // a comparison that could not be made (missing file, bad column): the case fails
  bool failed() const; // run failed, an error, or a row with status fail
};

std::string case_out_dir(const RunContext& ctx, const std::string& case_name);

// Wall-time limit of a case's run step: its timeout_s, else its tier's default. A command still running at
// the limit is stopped (SIGTERM, then SIGKILL) and the case fails naming the limit. The defaults are several
// times the longest case of each tier as measured (fast: about 1 min; the study grid as one case: 2.9 h).
inline constexpr double default_timeout_fast_s = 900.0;
inline constexpr double default_timeout_full_s = 4.0 * 3600.0;
inline constexpr double default_timeout_study_s = 12.0 * 3600.0;
double case_timeout_s(const CaseSpec& spec);

// An advisory lock (flock) on a file: released when the process ends, however it ends, so a killed verify
// never leaves a stale lock. `exclusive` false takes a shared lock. InputError (exit 2) naming the folder and
// the holder's pid when another live process holds it.
class OutputLock {
public:
  OutputLock(const std::string& file, bool exclusive, const std::string& what);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

private:
  int fd_ = -1;
};

// The run step: clears <out>/<case>/, runs the commands (stops at the first that fails or passes the case's
// timeout), logs to run.log. Throws Interrupted (process.hpp) after SIGINT/SIGTERM, once the child ended.
// With ctx.resume it keeps the folder and goes on after the finished commands of its record, each `wetdem
// run` command with --resume-or-start (a killed run continues from its checkpoint); when every command had
// finished nothing runs again.
RunOutcome run_case(const RunContext& ctx, const CaseSpec& spec);
// The compare step: all comparisons and figures. Bad references (NaN, provenance) throw InputError;
// missing result files or columns are recorded in CaseOutcome::error.
// `bitwise` selects the comparisons (compare.hpp); with BitwiseMode::only no figures are drawn.
CaseOutcome compare_case(const RunContext& ctx, const CaseSpec& spec, const RunOutcome& run,
                         BitwiseMode bitwise = BitwiseMode::automatic);

// outcome.json in the case folder: written by the compare step, read by the report step.
void write_outcome(const RunContext& ctx, const CaseOutcome& outcome);
CaseOutcome read_outcome(const RunContext& ctx, const std::string& case_name); // InputError when absent
void write_run_outcome(const RunContext& ctx, const std::string& case_name, const RunOutcome& run);
RunOutcome read_run_outcome(const RunContext& ctx, const std::string& case_name); // InputError when absent

// The JSON of outcome.json (nlohmann's to_json/from_json, found by ADL; run.json's in runner.cpp). from_json
// throws InputError for a status not in status_names and nlohmann::json::exception for a missing or mistyped
// field.
nlohmann::json to_json(const ComparisonRow& row);
void to_json(nlohmann::json& j, Status s);
void from_json(const nlohmann::json& j, Status& s);
void to_json(nlohmann::json& j, const ComparisonRow& row);
void from_json(const nlohmann::json& j, ComparisonRow& row);
void to_json(nlohmann::json& j, const CaseOutcome& outcome);
void from_json(const nlohmann::json& j, CaseOutcome& outcome);

} // namespace wetdem::verification
