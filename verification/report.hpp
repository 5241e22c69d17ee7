#pragma once
// The report of a verify run: <out>/summary.json (one row per case and per compared quantity),
// <out>/report.md and a self-contained <out>/report.html (figures embedded as base64 PNG, each beside its
// SVG). Both documents render one report model (report_model.hpp: summary table with each case's regression
// gate and validation verdict, contents, then verification, model comparison and validation sections, in that
// order).
#include "report_model.hpp"
#include "report_render.hpp"

#include <string>
#include <vector>

namespace wetdem::verification {

std::string summary_json(const std::vector<CaseReport>& cases, const ReportInfo& info);
std::string report_markdown(const std::vector<CaseReport>& cases, const ReportInfo& info);
// Figures are read from out/<case>/<png> and embedded.
std::string report_html(const std::vector<CaseReport>& cases, const ReportInfo& info, const std::string& out);
// Writes the three files into `out`.
void write_report(const std::vector<CaseReport>& cases, const ReportInfo& info, const std::string& out);

// "pass", "FAIL", "reported" or "skipped" (only bitwise goldens of another toolchain): the case's status word
// on verify's progress lines (the report's gate and verdict: report_model.hpp).
std::string case_status(const CaseOutcome& o);

} // namespace wetdem::verification
