#pragma once
// The report of a verify run: <out>/summary.json (one row per compared quantity), <out>/report.md and a
// self-contained <out>/report.html (figures embedded as base64 PNG). Verification cases (our model against
// its own closed forms), model comparison cases (one model against another) and validation cases (against the
// paper and data) are in separate sections, in that order.
#include "runner.hpp"

#include <string>
#include <vector>

namespace wetdem::verification {

struct CaseReport {
  CaseSpec spec;
  CaseOutcome outcome;
};

struct ReportInfo {
  std::string version; // wetdem version
  std::string tier;    // "fast", "full" or "selected cases"
  std::string root;    // repository root
};

// One line of a deviation table: a single compared quantity, or the worst of a long curve.
struct TableLine {
  std::string quantity, value, reference, deviation, relative, tolerance, ratio, status;
};
// Curves longer than `max_rows` points collapse to one line per column (the worst |deviation| / tolerance).
std::vector<TableLine> deviation_table(const CaseOutcome& outcome, std::size_t max_rows = 12);

std::string summary_json(const std::vector<CaseReport>& cases, const ReportInfo& info);
std::string report_markdown(const std::vector<CaseReport>& cases, const ReportInfo& info);
// Figures are read from out/<case>/<png> and embedded.
std::string report_html(const std::vector<CaseReport>& cases, const ReportInfo& info, const std::string& out);
// Writes the three files into `out`.
void write_report(const std::vector<CaseReport>& cases, const ReportInfo& info, const std::string& out);

std::string base64(const std::string& bytes);
// "pass", "FAIL", "reported" or "skipped" (only bitwise goldens of another toolchain): the case's status word.
std::string case_status(const CaseOutcome& o);

} // namespace wetdem::verification
