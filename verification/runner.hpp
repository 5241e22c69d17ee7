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
};

struct RunOutcome {
  bool ok = true;
  std::string error;    // the failed command and its exit code
  double seconds = 0.0; // wall time of the run step (informational only, never checked)
};

struct CaseOutcome {
  std::string name;
  RunOutcome run;
  std::vector<ComparisonRow> rows;
  std::vector<FigureOutcome> figures;
  std::string error;   // a comparison that could not be made (missing file, bad column): the case fails
  bool failed() const; // run failed, an error, or a row with status fail
};

std::string case_out_dir(const RunContext& ctx, const std::string& case_name);

// The run step: clears <out>/<case>/, runs the commands (stops at the first that fails), logs to run.log.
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

nlohmann::json to_json(const ComparisonRow& row);

} // namespace wetdem::verification
