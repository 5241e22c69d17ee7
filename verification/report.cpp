#include "report.hpp"

#include "io/atomic_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace wetdem::verification {

namespace fs = std::filesystem;
using nlohmann::json;

std::string case_status(const CaseOutcome& o) {
  if (o.failed()) return "FAIL";
  for (const auto& r : o.rows)
    if (r.status == Status::pass) return "pass";
  const bool all_skipped =
      !o.rows.empty() && std::all_of(o.rows.begin(), o.rows.end(),
                                     [](const ComparisonRow& r) { return r.status == Status::skipped; });
  return o.rows.empty() ? "pass" : all_skipped ? "skipped" : "reported";
}

std::string summary_json(const std::vector<CaseReport>& cases, const ReportInfo& info) {
  json rows = json::array(), list = json::array();
  int pass = 0, fail = 0, reported = 0, skipped = 0;
  bool passed = true;
  for (const auto& cr : cases) {
    for (const auto& r : cr.outcome.rows)
      rows.push_back(to_json(r));
    json figs = json::array();
    for (const auto& f : cr.outcome.figures)
      figs.push_back({{"name", f.name}, {"png", f.png}, {"svg", f.svg}, {"message", f.message}});
    const Gate g = regression_gate(cr.outcome);
    const Verdict v = validation_verdict(cr.spec.label, cr.outcome);
    pass += g.pass, fail += g.fail, reported += g.reported, skipped += g.skipped;
    passed = passed && !cr.outcome.failed();
    list.push_back({{"case", cr.spec.name},
                    {"label", to_string(cr.spec.label)},
                    {"tier", to_string(cr.spec.tier)},
                    {"shows", cr.spec.shows},
                    {"status", case_status(cr.outcome)},
                    {"gate", g.word},
                    {"verdict", v.text()},
                    {"verdict_detail", v.detail()},
                    {"run_ok", cr.outcome.run.ok},
                    {"run_error", cr.outcome.run.error},
                    {"error", cr.outcome.error},
                    {"run_seconds", cr.outcome.run.seconds},
                    {"figures", figs}});
  }
  const json j = {{"generated_by", "wetdem verify"},
                  {"version", info.version},
                  {"commit", info.commit},
                  {"compiler", info.compiler},
                  {"host", info.host},
                  {"date", info.date_utc},
                  {"wall_seconds", info.wall_seconds},
                  {"tier", info.tier},
                  {"passed", passed},
                  {"gated_pass", pass},
                  {"gated_fail", fail},
                  {"reported", reported},
                  {"bitwise_skipped", skipped},
                  {"cases", list},
                  {"rows", rows}};
  return j.dump(2) + "\n";
}

std::string report_markdown(const std::vector<CaseReport>& cases, const ReportInfo& info) {
  return render_markdown(build_report_model(cases, info));
}

std::string report_html(const std::vector<CaseReport>& cases, const ReportInfo& info,
                        const std::string& out) {
  return render_html(build_report_model(cases, info), [&out](const std::string& relative) {
    std::ifstream f(fs::path(out) / relative, std::ios::binary);
    std::ostringstream bytes;
    bytes << f.rdbuf();
    return bytes.str();
  });
}

void write_report(const std::vector<CaseReport>& cases, const ReportInfo& info, const std::string& out) {
  fs::create_directories(out);
  // Through the one checked, atomic writer (io/atomic_file.hpp): a full disk is an error, never a 0-byte
  // report.
  io::write_text_atomically(fs::path(out) / "summary.json", summary_json(cases, info));
  io::write_text_atomically(fs::path(out) / "report.md", report_markdown(cases, info));
  io::write_text_atomically(fs::path(out) / "report.html", report_html(cases, info, out));
}

} // namespace wetdem::verification
