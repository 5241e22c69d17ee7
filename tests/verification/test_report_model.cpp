// The report model (report_model.hpp) and its two renderers (report_render.hpp): the gate and the validation
// verdict are decided once, in the model, from the comparison rows; Markdown and HTML only format it.
#include "case_spec.hpp"
#include "core/errors.hpp"
#include "figures.hpp"
#include "report.hpp"
#include "report_fixture.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace wetdem::verification;
using Catch::Matchers::Contains;
using wetdem::verification::testing::make_case;

namespace {
ComparisonRow row(ReferenceKind kind, bool gate, double value, double ref, double tol = 0.1) {
  ComparisonRow r;
  r.case_name = "c";
  r.result = "r.csv";
  r.column = "v";
  r.key = "1";
  r.quantity = "v @ k=1 in r.csv";
  r.value = value;
  r.reference = ref;
  r.reference_kind = kind;
  r.source = "reference/r.csv (" + to_string(kind) + ", test)";
  r.deviation = value - ref;
  r.tolerance = tol;
  r.within = std::abs(r.deviation) <= tol;
  r.gate = gate;
  r.status = gate ? (r.within ? Status::pass : Status::fail) : Status::reported;
  return r;
}

// The golden passes and the paper does not: the toyoura / Table 1 situation.
CaseReport golden_pass_paper_outside() {
  return make_case("paper-off", Label::validation,
                   {row(ReferenceKind::golden, true, 1.0, 1.0), row(ReferenceKind::paper, false, 3.0, 1.0),
                    row(ReferenceKind::paper, false, 1.05, 1.0)});
}

const std::vector<Cell>& summary_of(const ReportModel& m, const std::string& name) {
  for (const auto& r : m.summary.rows)
    if (r.at(0).text == name) return r;
  FAIL("no summary row for " << name);
  return m.summary.rows.front();
}
} // namespace

TEST_CASE("report model: a paper comparison outside its tolerance says outside, never pass",
          "[verification][report][model]") {
  const CaseReport c = golden_pass_paper_outside();
  const Gate g = regression_gate(c.outcome);
  CHECK(g.word == "pass"); // the golden holds
  const Verdict v = validation_verdict(Label::validation, c.outcome);
  CHECK(v.word == VerdictWord::outside);
  CHECK(v.compared == 2);
  CHECK(v.outside == 1);
  CHECK_THAT(v.detail(), Contains("1 of 2 outside tolerance against the paper or data"));

  const ReportModel m = build_report_model({c}, {"0.1.0", "fast", "/r", "", "", "", "", -1.0});
  const auto& s = summary_of(m, "paper-off");
  CHECK(s.at(2).text == "pass");
  CHECK(s.at(3).text == "outside");
  CHECK(s.at(3).tone == Tone::outside);
  CHECK(s.at(0).link == "case-paper-off");
  // Both documents carry the verdict in their summary table, before the first section.
  const std::string md = render_markdown(m), html = render_html(m, [](const std::string&) { return ""; });
  const auto md_summary = md.find("## Summary"), md_first = md.find("## Verification");
  REQUIRE(md_summary < md_first);
  CHECK(md.find("| **outside** (1 of 2 outside", md_summary) < md_first);
  const auto html_summary = html.find("id=\"summary\""),
             html_first = html.find("id=\"section-verification\"");
  REQUIRE(html_summary < html_first);
  CHECK(html.find("<span class=\"outside\">outside</span>", html_summary) < html_first);
  CHECK_THAT(md, Contains("### paper-off — pass (gate), validation outside"));
}

TEST_CASE("report model: the verdict reads the paper and data rows only", "[verification][report][model]") {
  SECTION("all within: inside, whether gated or reported") {
    const auto o =
        make_case("x", Label::validation,
                  {row(ReferenceKind::paper, true, 1.0, 1.0), row(ReferenceKind::data, false, 1.05, 1.0)})
            .outcome;
    const Verdict v = validation_verdict(Label::validation, o);
    CHECK(v.word == VerdictWord::inside);
    CHECK(v.basis == "the paper or data");
    CHECK(v.text() == "inside");
  }
  SECTION("a measured data row outside makes it outside") {
    const auto o = make_case("x", Label::validation, {row(ReferenceKind::data, false, 2.0, 1.0)}).outcome;
    CHECK(validation_verdict(Label::validation, o).word == VerdictWord::outside);
  }
  SECTION("a missing value is outside") {
    auto r = row(ReferenceKind::paper, false, std::nan(""), 1.0);
    r.status = Status::fail;
    CHECK(validation_verdict(Label::validation, make_case("x", Label::validation, {r}).outcome).word ==
          VerdictWord::outside);
  }
  SECTION("pure verification: n/a, also with reported closed-form rows outside") {
    const auto o =
        make_case("x", Label::verification,
                  {row(ReferenceKind::closed_form, true, 1.0, 1.0),
                   row(ReferenceKind::closed_form, false, 5.0, 1.0), row(ReferenceKind::golden, true, 1, 1)})
            .outcome;
    const Verdict v = validation_verdict(Label::verification, o);
    CHECK(v.word == VerdictWord::not_applicable);
    CHECK(v.text() == "n/a");
  }
  SECTION("skipped bitwise goldens never count") {
    auto r = row(ReferenceKind::paper, true, std::nan(""), std::nan(""));
    r.status = Status::skipped;
    CHECK(validation_verdict(Label::validation, make_case("x", Label::validation, {r}).outcome).word ==
          VerdictWord::not_applicable);
  }
  SECTION("a model comparison is judged by its reported rows against the other model") {
    const auto o = make_case("x", Label::comparison,
                             {row(ReferenceKind::closed_form, false, 1.5, 1.0),
                              row(ReferenceKind::closed_form, true, 1, 1)})
                       .outcome;
    const Verdict v = validation_verdict(Label::comparison, o);
    CHECK(v.word == VerdictWord::outside);
    CHECK(v.basis == "the other model");
    CHECK(v.compared == 1);
  }
  SECTION("the seed-band reading is counted beside the tolerance, never instead of it") {
    auto a = row(ReferenceKind::paper, false, 3.0, 1.0), b = row(ReferenceKind::paper, false, 3.0, 1.0);
    a.reference_in_band = true;
    b.reference_in_band = false;
    const Verdict v =
        validation_verdict(Label::validation, make_case("x", Label::validation, {a, b}).outcome);
    CHECK(v.word == VerdictWord::outside); // inside the band does not make a deviation inside the tolerance
    CHECK(v.banded == 2);
    CHECK(v.outside_band == 1);
    CHECK_THAT(v.detail(), Contains("1 of 2 references outside our seed band"));
  }
}

TEST_CASE("report model: the gate word", "[verification][report][model]") {
  CHECK(regression_gate(make_case("x", Label::verification, {row(ReferenceKind::golden, true, 2, 1)}).outcome)
            .word == "FAIL");
  CHECK(regression_gate(make_case("x", Label::validation, {row(ReferenceKind::paper, false, 2, 1)}).outcome)
            .word == "none");
  auto skipped = row(ReferenceKind::golden, true, 1, 1);
  skipped.status = Status::skipped;
  const Gate g = regression_gate(make_case("x", Label::validation, {skipped}).outcome);
  CHECK(g.word == "skipped");
  CHECK(g.counts() == "0 pass, 0 fail, 1 skipped");
}

TEST_CASE("report model: both renderers format the one model", "[verification][report][model]") {
  ReportModel m = build_report_model(
      {golden_pass_paper_outside(),
       make_case("ver", Label::verification, {row(ReferenceKind::golden, true, 1, 1)})},
      {"0.1.0", "fast", "/r", "2026-12-23 14:00:00 UTC", "abc123", "gcc 12", "host-1", 75.5});
  // Whatever the model says is what both documents print: change it, and both follow.
  m.sections.back().cases.front().heading = "HEADING-FROM-THE-MODEL";
  m.summary.rows.front().at(3).detail = "DETAIL-FROM-THE-MODEL";
  m.header.emplace_back("extra", "HEADER-FROM-THE-MODEL");
  const std::string md = render_markdown(m), html = render_html(m, [](const std::string&) { return ""; });
  for (const char* s : {"HEADING-FROM-THE-MODEL", "DETAIL-FROM-THE-MODEL", "HEADER-FROM-THE-MODEL",
                        "2026-12-23 14:00:00 UTC", "abc123", "gcc 12", "host-1", "75.5 s (1 min 16 s)"}) {
    CHECK_THAT(md, Contains(s));
    CHECK_THAT(html, Contains(s));
  }
  // The contents link every case in both.
  for (const auto& sec : m.sections)
    for (const auto& c : sec.cases) {
      CHECK_THAT(md, Contains("](#" + c.anchor + ")") && Contains("<a id=\"" + c.anchor + "\">"));
      CHECK_THAT(html, Contains("href=\"#" + c.anchor + "\"") && Contains("id=\"" + c.anchor + "\""));
    }
}

TEST_CASE("report model: numbers are short and round-trip", "[verification][report][model]") {
  CHECK(display_number(0.025) == "0.025");
  CHECK(display_number(1e-12) == "1e-12");
  CHECK(display_number(1078.7314999999999) == "1078.731");
  CHECK(display_number(1078.7314999999999, 10) == "1078.7315");
  CHECK(display_number(0.1 + 0.2) == "0.3");
  CHECK(display_number(std::nan("")) == "—");
  // A reference key with float noise is shown short in the deviation table.
  CaseOutcome o;
  auto r = row(ReferenceKind::data, false, 0.33, 0.372, 0.026);
  r.key = "1078.7314999999999";
  r.quantity = "volumetric_water_content @ suction_Pa=1078.7314999999999 in t.csv";
  o.rows = {r};
  const auto lines = deviation_table(o);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].quantity == "volumetric_water_content @ suction_Pa=1078.7315 in t.csv");
  CHECK(lines[0].deviation == "-0.042");
}

TEST_CASE("figures: legend position, tick formats, wrapped titles and an SVG beside the PNG",
          "[verification][figures]") {
  FigureSpec f;
  f.name = "k";
  f.title =
      "Fig. 12: permeability against suction, four PSDs (10,000 spheres; VG-Mualem, Kozeny-Carman eq. 15)";
  f.xlabel = "suction (kPa)";
  f.ylabel = "k (m/s)";
  f.logx = f.logy = true;
  f.series = {{SeriesData::result, "a.csv", "x", "y", 1.0, 1.0, "PSD 1", "linespoints", ""},
              {SeriesData::result, "b.csv", "x", "y", 1.0, 1.0, "PSD 4", "linespoints", ""}};
  const std::vector<SeriesExtent> extents = {{200, 0.5, 100, 1e-12, 1e-6}, {10, 0.5, 100, 1e-12, 1e-6}};
  std::string g = gnuplot_script(f, extents);
  CHECK_THAT(g, Contains("set key noenhanced below"));
  CHECK(tick_format(true, 0.1, 100) == "%g"); // default: outside the axes
  CHECK_THAT(g, Contains("set format y '10^{%L}'") && Contains("set format x '%g'"));
  CHECK_THAT(g,
             Contains("pt 7 ps 0.8 lw 1.5 pi 10") && Contains("pt 5 ps 0.8 lw 1.5 pi 1")); // distinct markers
  CHECK_THAT(g, Contains("set output 'k.svg'") && Contains("set terminal svg"));
  CHECK_THAT(g, Contains("set title 'Fig. 12: permeability against suction, four PSDs (10,000 spheres; "
                         "VG-Mualem,'.\"\\n\".'Kozeny-Carman eq. 15)' noenhanced"));
  f.legend = "top left";
  CHECK_THAT(gnuplot_script(f, extents), Contains("set key noenhanced inside top left"));
  f.legend = "off";
  CHECK_THAT(gnuplot_script(f, extents), Contains("unset key"));

  CHECK(tick_format(false, 1e-6, 2e-6) == "%g");
  CHECK(tick_format(true, 0.5, 100) == "%g");
  CHECK(tick_format(true, 1e-12, 1e-6) == "10^{%L}");
  f.xrange = std::make_pair(0.4, 3.0); // under a decade: every 1-9 of it labelled
  CHECK_THAT(gnuplot_script(f, extents), Contains("set xtics add (0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 2, 3)"));
  f.xrange = std::make_pair(0.5, 40.0);
  CHECK_THAT(gnuplot_script(f, extents), Contains("set xtics add (0.5, 1, 2, 5, 10, 20)"));
  const auto lines = wrap_title(f.title, 80);
  REQUIRE(lines.size() == 2);
  for (const auto& l : lines)
    CHECK(l.size() <= 80);
  CHECK(wrap_title("short") == std::vector<std::string>{"short"});
}

TEST_CASE("case spec: a figure's legend position is checked", "[verification][case_spec]") {
  const std::string base = R"(shows = "t"
tier = "fast"
label = "verification"
run = [["true"]]
[[compare]]
result = "o.csv"
reference = "reference/r.csv"
key = "x"
gate = true
columns = [{ name = "y", rel = 0, abs = 1 }]
[[figure]]
name = "f"
title = "t"
xlabel = "x"
ylabel = "y"
series = [{ data = "result", file = "o.csv", x = "x", y = "y" }]
)";
  CHECK(parse_case_spec_text(base, "case.toml", "t").figures.at(0).legend == "outside");
  CHECK(parse_case_spec_text(base + "legend = \"bottom right\"\n", "case.toml", "t").figures.at(0).legend ==
        "bottom right");
  CHECK_THROWS_WITH(parse_case_spec_text(base + "legend = \"left\"\n", "case.toml", "t"),
                    Contains("legend") && Contains("'left': allowed"));
}

namespace {
ComparisonRow table_row(const std::string& case_name, const std::string& result,
                        const std::string& table_file, const std::string& key, const std::string& column,
                        double value, double ref) {
  ComparisonRow r = row(ReferenceKind::paper, false, value, ref, 0.005);
  r.case_name = case_name;
  r.result = result;
  r.column = column;
  r.key = key;
  r.source = "reference/paper/" + table_file + " (paper, Wang & Li 2015)";
  return r;
}
} // namespace

TEST_CASE("report model: Tables 1 and 2 in three columns, the platform reading by its result file",
          "[verification][report][model]") {
  ComparisonRow banded = table_row("small", "vg-fit-psd1.csv", "table1-psd1.csv", "psd1", "n", 3.3, 2.09);
  banded.note = "reference 2.09: outside the 8-seed band [3.25, 3.41] (mean 3.33, sd 0.04, 2 sd, width 0.16)";
  const std::vector<CaseReport> cases{
      make_case(
          "small", Label::validation,
          {banded,
           table_row("small", "vg-fit-psd1.csv", "table1-psd1.csv", "psd1", "alpha_per_cm", 0.0156, 0.025),
           row(ReferenceKind::golden, true, 1.0, 1.0)}),
      make_case("big", Label::validation,
                {table_row("big", "vg-physical-s1.csv", "table1-psd1.csv", "psd1", "n", 3.4, 2.09),
                 table_row("big", "vg-platform-s1.csv", "table1-psd1.csv", "psd1", "n", 2.2, 2.09),
                 table_row("big", "vg-platform-generation-s1.csv", "table1-psd1.csv", "psd1", "n", 2.4, 2.09),
                 table_row("big", "vg-platform-s1.csv", "table1-psd1.csv", "psd1", "n", 2.2, 2.09), // again
                 table_row("big", "vg-platform-s1-fit-sr.csv", "table1-psd1.csv", "psd1", "n", 2.1, 2.09),
                 table_row("big", "vg-platform-s1.csv", "table2-sample-a.csv", "a", "n", 1.9, 1.70)})};
  const std::vector<PaperTable> t = paper_tables(cases);
  REQUIRE(t.size() == 2);
  CHECK(t[0].title.rfind("Table 1", 0) == 0);
  CHECK(t[0].table.head.size() == 5);
  REQUIRE(t[0].table.rows.size() == 2); // PSD 1 alpha, then n: the printed order
  const auto& alpha = t[0].table.rows[0];
  CHECK(alpha[0].text == "PSD 1");
  CHECK(alpha[1].text == "alpha (1/cm)");
  CHECK(alpha[2].text == "0.025");
  CHECK(alpha[3].text == "0.0156 (small)");
  CHECK(alpha[4].text == "—"); // no platform row for alpha
  const auto& n = t[0].table.rows[1];
  CHECK(n[3].text == "3.3 (8-seed band [3.25, 3.41]) (small); 3.4 (big)");
  // the repeated comparison of one file counts once; the other fit is listed apart
  CHECK(n[4].text == "2.2 [2.2, 2.4; 2 runs] (big); 2.1 (big, fit Theta = Sr)");
  REQUIRE(t[1].table.rows.size() == 1);
  CHECK(t[1].table.rows[0][0].text == "sample A");
  CHECK(t[1].table.rows[0][3].text == "—");
  CHECK(t[1].table.rows[0][4].text == "1.9 (big)");

  const ReportModel m = build_report_model(cases, ReportInfo{});
  CHECK_THAT(render_markdown(m),
             Contains("## The paper's tables in three columns") && Contains("| PSD 1 | n | 2.09 |"));
  CHECK_THAT(render_html(m, [](const std::string&) { return std::string(); }),
             Contains("<h3 id=\"paper-table-1\">"));
  CHECK(
      paper_tables({make_case("none", Label::validation, {row(ReferenceKind::paper, false, 1, 1)})}).empty());
}

TEST_CASE("report model: a group of runs in Tables 1 and 2 is one band, mean +- sd [min, max; N runs]",
          "[verification][report][model]") {
  auto grouped = [](const std::string& result, double value, const std::string& group) {
    ComparisonRow r = table_row("big", result, "table1-psd1.csv", "psd1", "n", value, 2.09);
    r.group = group;
    return r;
  };
  ComparisonRow missing = grouped("vg-platform-s3.csv", 0.0, "platform, 3 seeds");
  missing.value = std::nan("");
  const std::vector<CaseReport> cases{
      make_case("big", Label::validation,
                {grouped("vg-platform-s1.csv", 2.0, "platform, 3 seeds"),
                 grouped("vg-platform-s2.csv", 2.2, "platform, 3 seeds"),
                 grouped("vg-platform-s2.csv", 2.2, "platform, 3 seeds"), // the same file again: counts once
                 grouped("vg-platform-s4.csv", 2.4, "platform, 3 seeds"),
                 grouped("vg-platform-m8-s1.csv", 1.9, "platform MaxMe 8"),
                 grouped("vg-physical-s1.csv", 3.1, "physical, 2 seeds"), missing,
                 grouped("vg-physical-s2.csv", 3.3, "physical, 2 seeds"),
                 grouped("vg-physical-s1-fit-sr.csv", 3.0, "physical, 2 seeds")})};
  // the missing row belongs to "platform, 3 seeds" (its group), whatever its file
  const std::vector<PaperTable> t = paper_tables(cases);
  REQUIRE(t.size() == 1);
  REQUIRE(t[0].table.rows.size() == 1);
  const auto& n = t[0].table.rows[0];
  // mean 2.2, sd 0.2 (n - 1) over 2.0, 2.2, 2.4; one run gave no number
  CHECK(n[4].text ==
        "2.2 ± 0.2 [2, 2.4; 3 runs; 1 missing] (big, platform, 3 seeds); 1.9 (big, platform MaxMe 8)");
  CHECK(n[3].text == "3.2 ± 0.14 [3.1, 3.3; 2 runs] (big, physical, 2 seeds); 3 (big, physical, 2 seeds, fit "
                     "Theta = Sr)");
}

namespace {
// A golden row of a case's VG fit (result vg-*.csv) at one generation friction angle.
ComparisonRow fit_row(const std::string& result, const std::string& key, double value) {
  ComparisonRow r = row(ReferenceKind::golden, true, value, value);
  r.case_name = "density";
  r.result = result;
  r.column = "n";
  r.key = key;
  return r;
}
} // namespace

TEST_CASE("report model: Fig. 13's porosities in three columns, after Tables 1 and 2",
          "[verification][report][model]") {
  const std::vector<CaseReport> cases{make_case(
      "density", Label::validation,
      {table_row("density", "porosity-physical-s1.csv", "fig13-porosity.csv", "10", "porosity", 0.398, 0.407),
       table_row("density", "porosity-physical-s2.csv", "fig13-porosity.csv", "10", "porosity", 0.396, 0.407),
       table_row("density", "porosity-platform-s1.csv", "fig13-porosity.csv", "10", "porosity", 0.398, 0.407),
       table_row("density", "vg-platform-s1.csv", "table1-psd1.csv", "psd1", "n", 2.2, 2.09),
       fit_row("vg-platform-s1.csv", "friction-10-deg", 2.37),
       fit_row("vg-platform-s2.csv", "friction-10-deg", 2.41),
       fit_row("vg-physical-s1.csv", "friction-10-deg", 4.47)})};
  const std::vector<PaperTable> t = paper_tables(cases);
  REQUIRE(t.size() == 2);
  CHECK(t[0].title.rfind("Table 1", 0) == 0);
  CHECK(t[1].title.rfind("Fig. 13", 0) == 0);
  CHECK(t[1].anchor == "paper-table-3");
  CHECK_THAT(t[1].note, Contains("no VG parameters"));
  REQUIRE(t[1].table.rows.size() == 2); // 10 deg: n (a golden row of a VG fit), then porosity
  const auto& n = t[1].table.rows[0];
  CHECK(n[1].text == "n");
  CHECK(n[2].text == "not printed");
  CHECK(n[3].text == "4.47 (density)");
  CHECK(n[4].text == "2.37 [2.37, 2.41; 2 runs] (density)");
  const auto& porosity = t[1].table.rows[1];
  CHECK(porosity[0].text == "10 deg");
  CHECK(porosity[1].text == "porosity");
  CHECK(porosity[2].text == "0.407");
  CHECK(porosity[3].text == "0.398 [0.396, 0.398; 2 runs] (density)");
  CHECK(porosity[4].text == "0.398 (density)");
}
