#include "report_model.hpp"

#include "process.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace wetdem::verification {

namespace {
int significant_digits(const std::string& s) {
  const std::size_t end = std::min(s.find_first_of("eE"), s.size());
  int digits = 0;
  bool leading = true;
  for (std::size_t i = 0; i < end; ++i) {
    if (s[i] < '0' || s[i] > '9') continue;
    if (leading && s[i] == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

std::string plural(int n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

bool validates(const ComparisonRow& r) {
  return r.reference_kind == ReferenceKind::paper || r.reference_kind == ReferenceKind::data;
}
} // namespace

std::string display_number(double v, int digits) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (significant_digits(s) <= digits) return s;
  r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  return std::string(buf, r.ptr);
}

std::string Gate::counts() const {
  std::string s = std::to_string(pass) + " pass, " + std::to_string(fail) + " fail";
  if (skipped) s += ", " + std::to_string(skipped) + " skipped";
  if (reported) s += ", " + std::to_string(reported) + " reported";
  return s;
}

Gate regression_gate(const CaseOutcome& o) {
  Gate g;
  for (const auto& r : o.rows) {
    g.pass += r.status == Status::pass;
    g.fail += r.status == Status::fail;
    g.skipped += r.status == Status::skipped;
    g.reported += r.status == Status::reported;
  }
  g.word = o.failed() ? "FAIL" : g.pass ? "pass" : g.skipped ? "skipped" : "none";
  return g;
}

std::string Verdict::text() const {
  return word == VerdictWord::inside ? "inside" : word == VerdictWord::outside ? "outside" : "n/a";
}

std::string Verdict::detail() const {
  if (word == VerdictWord::not_applicable) return "no comparison with the paper or data";
  std::string s =
      std::to_string(outside) + " of " + std::to_string(compared) + " outside tolerance against " + basis;
  if (banded)
    s += "; " + std::to_string(outside_band) + " of " + std::to_string(banded) +
         " references outside our seed band";
  return s;
}

Verdict validation_verdict(Label label, const CaseOutcome& o) {
  const bool external = std::any_of(o.rows.begin(), o.rows.end(), [](const ComparisonRow& r) {
    return validates(r) && r.status != Status::skipped;
  });
  Verdict v;
  if (!external && label != Label::comparison) return v;
  v.basis = external ? "the paper or data" : "the other model";
  for (const auto& r : o.rows) {
    const bool counted =
        external ? validates(r) && r.status != Status::skipped : !r.gate && r.status != Status::skipped;
    if (!counted) continue;
    ++v.compared;
    v.outside += !r.within;
    if (r.reference_in_band) {
      ++v.banded;
      v.outside_band += !*r.reference_in_band;
    }
  }
  if (v.compared == 0) return Verdict{};
  v.word = v.outside ? VerdictWord::outside : VerdictWord::inside;
  return v;
}

namespace {
double ratio(const ComparisonRow& r) {
  if (std::isnan(r.deviation)) return HUGE_VAL;
  return r.tolerance > 0.0 ? std::abs(r.deviation) / r.tolerance : (r.deviation == 0.0 ? 0.0 : HUGE_VAL);
}

std::string status_word(const ComparisonRow& r) {
  std::string s = to_string(r.status);
  if (r.status == Status::reported) s += r.within ? " (within)" : " (outside)";
  return s;
}

// The key as a reader wants it: "suction_Pa=1078.7315", not the reference's "1078.7314999999999".
std::string display_key(const std::string& key) {
  char* end = nullptr;
  const double v = std::strtod(key.c_str(), &end);
  return end && *end == '\0' && !key.empty() ? display_number(v, 10) : key;
}

std::string display_quantity(const ComparisonRow& r) {
  std::string q = r.quantity;
  const std::string from = "=" + r.key + " in ";
  if (const auto at = q.find(from); !r.key.empty() && at != std::string::npos)
    q.replace(at, from.size(), "=" + display_key(r.key) + " in ");
  return q;
}

// "suction_Pa=1078.7315" out of "saturation @ suction_Pa=1078.7314999999999 in cubic.csv"
std::string key_of(const ComparisonRow& r) {
  const std::string q = display_quantity(r);
  const auto at = q.find(" @ "), in = q.rfind(" in ");
  return at == std::string::npos || in == std::string::npos || in < at ? display_key(r.key)
                                                                       : q.substr(at + 3, in - at - 3);
}

TableLine line_of(const ComparisonRow& r, const std::string& quantity) {
  const double rel = r.reference != 0.0 ? r.deviation / std::abs(r.reference) : std::nan("");
  return {quantity,
          display_number(r.value),
          display_number(r.reference),
          display_number(r.deviation, 3),
          display_number(rel, 3),
          display_number(r.tolerance, 3),
          r.status == Status::skipped ? "—" : display_number(ratio(r), 3),
          status_word(r) + (r.note.empty() ? "" : ": " + r.note)};
}

Tone tone_of_status(const std::string& status) {
  if (status.rfind("fail", 0) == 0) return Tone::fail;
  if (status.rfind("pass", 0) == 0) return Tone::pass;
  return status.rfind("reported (within", 0) == 0 || status.rfind("skipped", 0) == 0 ? Tone::muted
                                                                                     : Tone::outside;
}

Tone tone_of(const Gate& g) {
  return g.word == "FAIL" ? Tone::fail : g.word == "pass" ? Tone::pass : Tone::muted;
}
Tone tone_of(const Verdict& v) {
  return v.word == VerdictWord::outside  ? Tone::outside
         : v.word == VerdictWord::inside ? Tone::pass
                                         : Tone::muted;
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

std::vector<std::string> sources_of(const CaseOutcome& o) {
  std::vector<std::string> s;
  for (const auto& r : o.rows)
    if (std::find(s.begin(), s.end(), r.source) == s.end()) s.push_back(r.source);
  return s;
}

Table deviation_cells(const CaseOutcome& o) {
  Table t{{"quantity", "ours", "reference", "deviation", "rel. dev.", "tolerance", "|dev|/tol", "status"},
          {}};
  if (o.rows.empty()) return t;
  for (const auto& l : deviation_table(o))
    t.rows.push_back({{l.quantity},
                      {l.value},
                      {l.reference},
                      {l.deviation},
                      {l.relative},
                      {l.tolerance},
                      {l.ratio},
                      {l.status, tone_of_status(l.status)}});
  return t;
}

CaseSection case_section(const CaseReport& cr) {
  const CaseOutcome& o = cr.outcome;
  const std::string& name = cr.spec.name;
  CaseSection s;
  s.name = name;
  s.anchor = "case-" + name;
  s.gate = regression_gate(o);
  s.verdict = validation_verdict(cr.spec.label, o);
  s.shows = cr.spec.shows;
  s.heading = s.gate.word + " (gate), validation " + s.verdict.text();
  s.facts = "Tier " + to_string(cr.spec.tier) + "; label " + to_string(cr.spec.label) + "; run " +
            display_number(o.run.seconds, 3) + " s. Gate: " + s.gate.counts() +
            ". Validation: " + s.verdict.text() + " (" + s.verdict.detail() + ").";
  s.reproduce = "wetdem verify --case " + name;
  s.where = "commands in cases/" + name + "/case.toml, output in " + name + "/";
  for (const auto& cmd : cr.spec.run)
    s.commands.push_back(command_line(cmd));
  s.notes = cr.spec.notes;
  if (!o.run.ok) s.errors.push_back("Run failed: " + o.run.error);
  if (!o.error.empty()) s.errors.push_back("Comparison error: " + o.error);
  s.deviations = deviation_cells(o);
  s.deviations_folded = s.gate.word != "FAIL" && s.verdict.word != VerdictWord::outside && s.errors.empty();
  s.references = sources_of(o);
  for (const auto& f : o.figures)
    s.figures.push_back({f.title, f.png.empty() ? "" : name + "/" + f.png,
                         f.svg.empty() ? "" : name + "/" + f.svg, name + "/" + f.script, f.message});
  return s;
}

std::vector<Cell> summary_row(const CaseSection& s, Label label, double seconds) {
  return {{s.name, Tone::plain, s.anchor, ""},
          {to_string(label)},
          {s.gate.word, tone_of(s.gate), "", s.gate.counts()},
          {s.verdict.text(), tone_of(s.verdict), "",
           s.verdict.word == VerdictWord::not_applicable ? "" : s.verdict.detail()},
          {display_number(seconds, 3)}};
}

std::string wall_text(double seconds) {
  if (seconds < 0.0) return "unknown";
  const long s = std::lround(seconds);
  return display_number(seconds, 4) + " s" +
         (s >= 60 ? " (" + std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s)" : std::string());
}
} // namespace

std::vector<TableLine> deviation_table(const CaseOutcome& outcome, std::size_t max_rows) {
  // Group by (result, source, column), in order of first appearance.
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
        lines.push_back(line_of(*r, display_quantity(*r)));
      continue;
    }
    const ComparisonRow* worst = *std::max_element(
        rows.begin(), rows.end(), [](const auto* a, const auto* b) { return ratio(*a) < ratio(*b); });
    std::size_t failed = 0, outside = 0;
    for (const auto* r : rows) {
      failed += r->status == Status::fail;
      outside += r->status == Status::reported && !r->within;
    }
    TableLine l = line_of(*worst, worst->column + " in " + worst->result + ", largest |dev|/tol of " +
                                      std::to_string(rows.size()) + " points: at " + key_of(*worst));
    if (failed) l.status = "fail (" + std::to_string(failed) + " of " + std::to_string(rows.size()) + ")";
    if (!failed && outside)
      l.status = "reported (" + std::to_string(outside) + " of " + std::to_string(rows.size()) + " outside)";
    lines.push_back(l);
  }
  return lines;
}

ReportModel build_report_model(const std::vector<CaseReport>& cases, const ReportInfo& info) {
  ReportModel m;
  m.title = "wetdem verification report";
  double run_total = 0.0;
  int cases_failed = 0, pass = 0, fail = 0, reported = 0, skipped = 0, inside = 0, outside = 0;
  m.summary.head = {"case", "label", "regression gate", "validation verdict", "run (s)"};
  for (Label label : all_labels) {
    LabelSection sec{label,
                     section_title(label),
                     "section-" + to_string(label),
                     {},
                     "No " + to_string(label) + " cases in this run."};
    for (const auto& cr : cases) {
      if (cr.spec.label != label) continue;
      CaseSection s = case_section(cr);
      m.summary.rows.push_back(summary_row(s, label, cr.outcome.run.seconds));
      run_total += cr.outcome.run.seconds;
      cases_failed += s.gate.word == "FAIL";
      pass += s.gate.pass, fail += s.gate.fail, reported += s.gate.reported, skipped += s.gate.skipped;
      inside += s.verdict.word == VerdictWord::inside;
      outside += s.verdict.word == VerdictWord::outside;
      sec.cases.push_back(std::move(s));
    }
    m.sections.push_back(std::move(sec));
  }
  m.paper_tables = paper_tables(cases);
  m.header = {{"date", info.date_utc.empty() ? "unknown" : info.date_utc},
              {"wetdem", info.version},
              {"commit", info.commit.empty() ? "unknown" : info.commit},
              {"compiler", info.compiler.empty() ? "unknown" : info.compiler},
              {"host", info.host.empty() ? "unknown" : info.host},
              {"tier", info.tier},
              {"root", info.root},
              {"wall time", wall_text(info.wall_seconds) + "; run steps " + wall_text(run_total)}};
  m.outcome = {cases_failed ? std::to_string(cases_failed) + " FAILED" : std::string("all passed"),
               cases_failed ? Tone::fail : Tone::pass, "",
               plural(static_cast<int>(cases.size()), "case") + "; gated quantities: " +
                   std::to_string(pass) + " pass, " + std::to_string(fail) + " fail" +
                   (skipped ? ", " + std::to_string(skipped) +
                                  " bitwise goldens skipped (another toolchain recorded them)"
                            : std::string()) +
                   "; " + std::to_string(reported) + " reported only (never gate); validation verdicts: " +
                   std::to_string(inside) + " inside, " + std::to_string(outside) + " outside"};
  m.method =
      "Regression gate: a quantity passes when |ours - reference| <= max(rel |reference|, abs); against an "
      "N-seed ensemble of the case (random packings) when |ours - mean| <= max(k sd, abs), the band "
      "(docs/reproducibility.md). Validation verdict: whether our numbers lie within the stated tolerance of "
      "the paper's and the measured data's (reference kinds paper and data, gated or reported): outside when "
      "any one does not. A case can pass its gate (its goldens hold) and lie outside the paper: the two are "
      "separate questions (docs/report.md).";
  return m;
}

} // namespace wetdem::verification
