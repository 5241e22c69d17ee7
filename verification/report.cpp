#include "report.hpp"

#include "csv.hpp"
#include "io/atomic_file.hpp"
#include "process.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace wetdem::verification {

namespace fs = std::filesystem;
using nlohmann::json;

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6)
      out += table[(v >> s) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += rest == 2 ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string case_status(const CaseOutcome& o) {
  if (o.failed()) return "FAIL";
  for (const auto& r : o.rows)
    if (r.status == Status::pass) return "pass";
  const bool all_skipped = !o.rows.empty() && std::all_of(o.rows.begin(), o.rows.end(), [](const ComparisonRow& r) {
    return r.status == Status::skipped;
  });
  return o.rows.empty() ? "pass" : all_skipped ? "skipped" : "reported";
}

namespace {
std::string sci(double v, int digits = 4) {
  if (std::isnan(v)) return "—";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

double ratio(const ComparisonRow& r) {
  if (std::isnan(r.deviation)) return HUGE_VAL;
  return r.tolerance > 0.0 ? std::abs(r.deviation) / r.tolerance : (r.deviation == 0.0 ? 0.0 : HUGE_VAL);
}

std::string status_word(const ComparisonRow& r) {
  std::string s = to_string(r.status);
  if (r.status == Status::reported) s += r.within ? " (within)" : " (outside)";
  return s;
}

TableLine line_of(const ComparisonRow& r, const std::string& quantity) {
  const double rel = r.reference != 0.0 ? r.deviation / std::abs(r.reference) : std::nan("");
  return {quantity,
          sci(r.value, 6),
          sci(r.reference, 6),
          sci(r.deviation, 3),
          sci(rel, 3),
          sci(r.tolerance, 3),
          r.status == Status::skipped ? "—" : std::isinf(ratio(r)) ? "∞" : sci(ratio(r), 3),
          status_word(r) + (r.note.empty() ? "" : ": " + r.note)};
}

// "suction_Pa=100" out of "saturation @ suction_Pa=100 in cubic.csv"
std::string key_of(const ComparisonRow& r) {
  const auto at = r.quantity.find(" @ "), in = r.quantity.rfind(" in ");
  return at == std::string::npos || in == std::string::npos || in < at
             ? r.key
             : r.quantity.substr(at + 3, in - at - 3);
}

std::string escape_html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '&':
      out += "&amp;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string escape_md(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

std::vector<std::string> sources_of(const CaseOutcome& o) {
  std::vector<std::string> s;
  for (const auto& r : o.rows)
    if (std::find(s.begin(), s.end(), r.source) == s.end()) s.push_back(r.source);
  return s;
}

struct Counts {
  int pass = 0, fail = 0, reported = 0, skipped = 0, cases_failed = 0;
};
Counts count(const std::vector<CaseReport>& cases) {
  Counts c;
  for (const auto& cr : cases) {
    for (const auto& r : cr.outcome.rows) {
      if (r.status == Status::pass) ++c.pass;
      if (r.status == Status::fail) ++c.fail;
      if (r.status == Status::reported) ++c.reported;
      if (r.status == Status::skipped) ++c.skipped;
    }
    if (cr.outcome.failed()) ++c.cases_failed;
  }
  return c;
}

const char* section_title(Label l) {
  switch (l) {
  case Label::verification:
    return "Verification: the model against its own closed forms and golden runs";
  case Label::comparison:
    return "Model comparison: one model against another (model differences, not code errors)";
  case Label::validation:
    return "Validation: against the paper's numbers and measured data";
  }
  return "";
}

std::string skipped_text(const Counts& c) {
  return c.skipped ? ", " + std::to_string(c.skipped) + " bitwise goldens skipped (another toolchain recorded them)"
                   : std::string();
}

const char* table_head[] = {"quantity",  "ours",      "reference", "deviation",
                            "rel. dev.", "tolerance", "|dev|/tol", "status"};
} // namespace

std::vector<TableLine> deviation_table(const CaseOutcome& outcome, std::size_t max_rows) {
  // Group by (source, column), in order of first appearance.
  std::vector<std::pair<std::string, std::vector<const ComparisonRow*>>> groups;
  for (const auto& r : outcome.rows) {
    const std::string g = r.result + "\n" + r.source + "\n" + r.column;
    auto it = std::find_if(groups.begin(), groups.end(), [&g](const auto& x) { return x.first == g; });
    if (it == groups.end())
      groups.push_back({g, {&r}});
    else
      it->second.push_back(&r);
  }
  std::vector<TableLine> lines;
  for (const auto& [g, rows] : groups) {
    if (rows.size() <= max_rows) {
      for (const ComparisonRow* r : rows)
        lines.push_back(line_of(*r, r->quantity));
      continue;
    }
    const ComparisonRow* worst = *std::max_element(
        rows.begin(), rows.end(), [](const auto* a, const auto* b) { return ratio(*a) < ratio(*b); });
    std::size_t failed = 0;
    for (const auto* r : rows)
      failed += r->status == Status::fail;
    TableLine l = line_of(*worst, worst->column + " in " + worst->result + ", largest |dev|/tol of " +
                                      std::to_string(rows.size()) + " points: at " + key_of(*worst));
    if (failed) l.status = "fail (" + std::to_string(failed) + " of " + std::to_string(rows.size()) + ")";
    lines.push_back(l);
  }
  return lines;
}

std::string summary_json(const std::vector<CaseReport>& cases, const ReportInfo& info) {
  json rows = json::array(), list = json::array();
  for (const auto& cr : cases) {
    for (const auto& r : cr.outcome.rows)
      rows.push_back(to_json(r));
    json figs = json::array();
    for (const auto& f : cr.outcome.figures)
      figs.push_back({{"name", f.name}, {"png", f.png}, {"message", f.message}});
    list.push_back({{"case", cr.spec.name},
                    {"label", to_string(cr.spec.label)},
                    {"tier", to_string(cr.spec.tier)},
                    {"shows", cr.spec.shows},
                    {"status", case_status(cr.outcome)},
                    {"run_ok", cr.outcome.run.ok},
                    {"run_error", cr.outcome.run.error},
                    {"error", cr.outcome.error},
                    {"run_seconds", cr.outcome.run.seconds},
                    {"figures", figs}});
  }
  const Counts c = count(cases);
  const json j = {{"generated_by", "wetdem verify"}, {"version", info.version}, {"tier", info.tier},
                  {"passed", c.cases_failed == 0},   {"gated_pass", c.pass},    {"gated_fail", c.fail},
                  {"reported", c.reported},          {"bitwise_skipped", c.skipped},
                  {"cases", list},                   {"rows", rows}};
  return j.dump(2) + "\n";
}

std::string report_markdown(const std::vector<CaseReport>& cases, const ReportInfo& info) {
  std::ostringstream md;
  const Counts c = count(cases);
  md << "# wetdem verification report\n\nwetdem " << info.version << ", tier " << info.tier << ", "
     << cases.size() << " cases: "
     << (c.cases_failed ? std::to_string(c.cases_failed) + " FAILED" : std::string("all passed")) << "; "
     << c.pass << " gated quantities pass, " << c.fail << " fail, " << c.reported
     << " reported only (never gate)" << skipped_text(c)
     << ".\n\nA quantity passes when |ours - reference| <= max(rel |reference|, abs); against an N-seed "
        "ensemble of the case (random packings) when |ours - mean| <= max(k sd, abs), the band "
        "(docs/reproducibility.md). Reported rows say whether they fall within the stated tolerance but never "
        "fail the run.\n";
  for (Label label : all_labels) {
    md << "\n## " << section_title(label) << "\n";
    bool any = false;
    for (const auto& cr : cases) {
      if (cr.spec.label != label) continue;
      any = true;
      const CaseOutcome& o = cr.outcome;
      md << "\n### " << cr.spec.name << " — " << case_status(o) << "\n\n**Shows:** " << cr.spec.shows
         << "\n\n";
      md << "Tier " << to_string(cr.spec.tier) << "; run " << sci(o.run.seconds, 3)
         << " s. Reproduce: `wetdem verify --case " << cr.spec.name << "` (commands in `cases/"
         << cr.spec.name << "/case.toml`, output in `" << cr.spec.name << "/`).\n";
      if (!cr.spec.notes.empty()) md << "\n**Note:** " << cr.spec.notes << "\n";
      if (!o.run.ok) md << "\n**Run failed:** " << o.run.error << "\n";
      if (!o.error.empty()) md << "\n**Comparison error:** " << o.error << "\n";
      if (!o.rows.empty()) {
        md << "\n|";
        for (const char* h : table_head)
          md << ' ' << h << " |";
        md << "\n|";
        for (std::size_t i = 0; i < std::size(table_head); ++i)
          md << "---|";
        md << "\n";
        for (const auto& l : deviation_table(o))
          md << "| " << escape_md(l.quantity) << " | " << l.value << " | " << l.reference << " | "
             << l.deviation << " | " << l.relative << " | " << l.tolerance << " | " << l.ratio << " | "
             << escape_md(l.status) << " |\n";
        md << "\nReferences:\n";
        for (const auto& s : sources_of(o))
          md << "- " << s << "\n";
      }
      for (const auto& f : o.figures) {
        if (f.png.empty())
          md << "\n*" << f.title << ": not rendered (" << f.message << ")*\n";
        else
          md << "\n![" << f.title << "](" << cr.spec.name << "/" << f.png << ")\n\n*" << f.title
             << "* (script: " << cr.spec.name << "/" << f.script << ")\n";
      }
    }
    if (!any) md << "\nNo " << to_string(label) << " cases in this run.\n";
  }
  return md.str();
}

std::string report_html(const std::vector<CaseReport>& cases, const ReportInfo& info,
                        const std::string& out) {
  std::ostringstream h;
  const Counts c = count(cases);
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>wetdem verification "
       "report</title>\n"
       "<style>body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em;color:#222}"
       "table{border-collapse:collapse;margin:.8em 0;font-size:.9em}td,th{border:1px solid "
       "#bbb;padding:.25em .5em;"
       "text-align:right}td:first-child,th:first-child,td:last-child{text-align:left}th{background:#eee}"
       ".pass{color:#176117}.FAIL,.fail{color:#b00;font-weight:bold}.reported{color:#555}"
       "section.case{border-top:1px solid #ccc;margin-top:1.5em}h2{margin-top:2em;border-bottom:3px solid "
       "#444}"
       "img{max-width:100%;border:1px solid "
       "#ddd}.note{background:#fff6dd;padding:.5em}</style></head><body>\n";
  h << "<h1>wetdem verification report</h1>\n<p>wetdem " << escape_html(info.version) << ", tier "
    << escape_html(info.tier) << ", " << cases.size() << " cases: <b class=\""
    << (c.cases_failed ? "FAIL" : "pass") << "\">"
    << (c.cases_failed ? std::to_string(c.cases_failed) + " FAILED" : std::string("all passed")) << "</b>; "
    << c.pass << " gated quantities pass, " << c.fail << " fail, " << c.reported
    << " reported only (never gate)" << escape_html(skipped_text(c))
    << ".</p>\n<p>A quantity passes when |ours &minus; reference| &le; max(rel |reference|, abs); against an "
       "N-seed ensemble of the case (random packings) when |ours &minus; mean| &le; max(k sd, abs), the band "
       "(docs/reproducibility.md). Reported rows say whether they fall within the stated tolerance but never "
       "fail the run.</p>\n";
  for (Label label : all_labels) {
    h << "<h2>" << section_title(label) << "</h2>\n";
    for (const auto& cr : cases) {
      if (cr.spec.label != label) continue;
      const CaseOutcome& o = cr.outcome;
      const std::string st = case_status(o);
      h << "<section class=\"case\"><h3>" << escape_html(cr.spec.name) << " &mdash; <span class=\"" << st
        << "\">" << st << "</span></h3>\n<p><b>Shows:</b> " << escape_html(cr.spec.shows) << "</p>\n<p>Tier "
        << to_string(cr.spec.tier) << "; run " << sci(o.run.seconds, 3)
        << " s. Reproduce: <code>wetdem verify --case " << escape_html(cr.spec.name) << "</code></p>\n";
      if (!cr.spec.run.empty()) {
        h << "<details><summary>Commands</summary><pre>";
        for (const auto& cmd : cr.spec.run)
          h << escape_html(command_line(cmd)) << "\n";
        h << "</pre></details>\n";
      }
      if (!cr.spec.notes.empty())
        h << "<p class=\"note\"><b>Note:</b> " << escape_html(cr.spec.notes) << "</p>\n";
      if (!o.run.ok) h << "<p class=\"FAIL\">Run failed: " << escape_html(o.run.error) << "</p>\n";
      if (!o.error.empty()) h << "<p class=\"FAIL\">Comparison error: " << escape_html(o.error) << "</p>\n";
      if (!o.rows.empty()) {
        h << "<table><tr>";
        for (const char* th : table_head)
          h << "<th>" << th << "</th>";
        h << "</tr>\n";
        for (const auto& l : deviation_table(o)) {
          const std::string cls = l.status.rfind("fail", 0) == 0   ? "fail"
                                  : l.status.rfind("pass", 0) == 0 ? "pass"
                                                                   : "reported"; // also skipped
          h << "<tr><td>" << escape_html(l.quantity) << "</td><td>" << l.value << "</td><td>" << l.reference
            << "</td><td>" << l.deviation << "</td><td>" << l.relative << "</td><td>" << l.tolerance
            << "</td><td>" << l.ratio << "</td><td class=\"" << cls << "\">" << escape_html(l.status)
            << "</td></tr>\n";
        }
        h << "</table>\n<p>References:</p><ul>";
        for (const auto& s : sources_of(o))
          h << "<li>" << escape_html(s) << "</li>";
        h << "</ul>\n";
      }
      for (const auto& f : o.figures) {
        if (f.png.empty()) {
          h << "<p><i>" << escape_html(f.title) << ": not rendered (" << escape_html(f.message)
            << ")</i></p>\n";
          continue;
        }
        std::ifstream png(fs::path(out) / cr.spec.name / f.png, std::ios::binary);
        std::ostringstream bytes;
        bytes << png.rdbuf();
        h << "<figure><img alt=\"" << escape_html(f.title) << "\" src=\"data:image/png;base64,"
          << base64(bytes.str()) << "\"><figcaption>" << escape_html(f.title)
          << " (script: " << escape_html(cr.spec.name + "/" + f.script) << ")</figcaption></figure>\n";
      }
      h << "</section>\n";
    }
  }
  h << "</body></html>\n";
  return h.str();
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
