// The report writer (summary.json, report.md, report.html) and a whole case through the run and compare
// steps.
#include "core/errors.hpp"
#include "report.hpp"
#include "report_fixture.hpp"
#include "runner.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

using namespace wetdem::verification;
using Catch::Matchers::Contains;
using wetdem::verification::testing::make_case;
namespace fs = std::filesystem;

namespace {
ComparisonRow row(const std::string& case_name, const std::string& key, double value, double ref, Status s) {
  ComparisonRow r;
  r.case_name = case_name;
  r.result = "r.csv";
  r.column = "v";
  r.key = key;
  r.quantity = "v @ k=" + key + " in r.csv";
  r.value = value;
  r.reference = ref;
  r.source = "reference/r.csv (paper, test)";
  r.deviation = value - ref;
  r.tolerance = 0.1;
  r.within = std::abs(r.deviation) <= r.tolerance;
  r.gate = s != Status::reported;
  r.status = s;
  return r;
}

// A case with one figure of one result series (o.csv, columns x and y_column) rendered in `out`.
std::vector<FigureOutcome> render_one(const fs::path& out, const std::string& y_column) {
  CaseSpec spec;
  FigureSpec f;
  f.name = "f";
  f.title = "Fig. 0";
  f.xlabel = "x";
  f.ylabel = "y";
  f.logx = true;
  f.series = {{SeriesData::result, "o.csv", "x", y_column, 1.0, 1.0, "DEM", "linespoints", ""}};
  spec.figures = {f};
  return render_figures(spec, out.string(), out.string());
}

const ReportInfo test_info{"0.1.0", "fast", "/r", "", "", "", "", -1.0};

fs::path temp_dir(const std::string& tag) {
  const fs::path p = fs::temp_directory_path() / ("wetdem-test-" + tag + "-" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
} // namespace

TEST_CASE("report: base64 (RFC 4648 test vectors)", "[verification][report]") {
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
}

TEST_CASE("report: summary.json holds one row per compared quantity", "[verification][report]") {
  const std::vector<CaseReport> cases = {
      make_case("a", Label::verification, {row("a", "1", 1.0, 1.05, Status::pass)}),
      make_case("b", Label::validation, {row("b", "2", 2.0, 1.0, Status::reported)})};
  const auto j = nlohmann::json::parse(summary_json(cases, test_info));
  REQUIRE(j.at("rows").size() == 2);
  const auto& r = j.at("rows")[1];
  for (const char* field :
       {"case", "quantity", "value", "reference", "source", "deviation", "tolerance", "status"})
    CHECK(r.contains(field));
  CHECK(r.at("status") == "reported");
  CHECK(r.at("deviation") == 1.0);
  CHECK(j.at("passed") == true);
  CHECK(j.at("reported") == 1);
  CHECK(j.at("cases")[0].at("label") == "verification");
}

TEST_CASE("report: verification and validation in separate sections, failures visible",
          "[verification][report]") {
  const std::vector<CaseReport> cases = {
      make_case("val", Label::validation, {row("val", "1", 3.0, 1.0, Status::reported)}),
      make_case("ver", Label::verification, {row("ver", "1", 3.0, 1.0, Status::fail)})};
  const std::string md = report_markdown(cases, test_info);
  const auto ver = md.find("## Verification"), val = md.find("## Validation");
  REQUIRE(ver != std::string::npos);
  REQUIRE(val != std::string::npos);
  CHECK(md.find("### ver — FAIL") > ver);
  CHECK(md.find("### ver — FAIL") < val);
  CHECK(md.find("### val — none (gate), validation outside") > val);
  CHECK_THAT(md, Contains("1 FAILED") && Contains("reported (outside)") &&
                     Contains("reference/r.csv (paper, test)"));
}

TEST_CASE("report: model comparison is a section of its own, between verification and validation",
          "[verification][report]") {
  const std::vector<CaseReport> cases = {
      make_case("val", Label::validation, {row("val", "1", 3.0, 1.0, Status::reported)}),
      make_case("cmp", Label::comparison, {row("cmp", "1", 1.1, 1.0, Status::reported)}),
      make_case("ver", Label::verification, {row("ver", "1", 1.0, 1.0, Status::pass)})};
  const std::string md = report_markdown(cases, test_info);
  const auto ver = md.find("## Verification"), cmp = md.find("## Model comparison"),
             val = md.find("## Validation");
  REQUIRE(ver != std::string::npos);
  REQUIRE(cmp != std::string::npos);
  REQUIRE(val != std::string::npos);
  CHECK(ver < cmp);
  CHECK(cmp < val);
  const auto at = md.find("### cmp — none (gate)");
  CHECK(at > cmp);
  CHECK(at < val);
  CHECK(md.find("### ver") < cmp); // a verification case never lands in the comparison section
  const auto j = nlohmann::json::parse(summary_json(cases, test_info));
  CHECK(j.at("cases")[1].at("label") == "comparison");
}

TEST_CASE("report: long curves collapse to their worst point", "[verification][report]") {
  CaseOutcome o;
  for (int i = 0; i < 20; ++i)
    o.rows.push_back(row("c", std::to_string(i), 1.0 + (i == 7 ? 0.08 : 0.01), 1.0, Status::pass));
  const auto lines = deviation_table(o, 12);
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0].quantity, Contains("20 points") && Contains("k=7"));
  o.rows.resize(5);
  CHECK(deviation_table(o, 12).size() == 5);
}

TEST_CASE("report: the html embeds figures as base64 PNG", "[verification][report]") {
  const fs::path out = temp_dir("html");
  fs::create_directories(out / "c" / "figures");
  std::ofstream(out / "c" / "figures" / "f.png", std::ios::binary)
      << "foobar"; // content only needs to round-trip
  CaseReport c = make_case("c", Label::verification, {row("c", "1", 1.0, 1.0, Status::pass)});
  c.outcome.figures.push_back({"f", "Fig. 6: test", "figures/f.png", "figures/f.svg", "figures/f.gp", ""});
  write_report({c}, test_info, out.string());
  std::ifstream html(out / "report.html");
  const std::string text((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Contains("data:image/png;base64,Zm9vYmFy") && Contains("Fig. 6: test"));
  CHECK(fs::exists(out / "report.md"));
  CHECK(fs::exists(out / "summary.json"));
  fs::remove_all(out);
}

TEST_CASE("runner: a case runs as processes, compares, and fails when its run fails",
          "[verification][runner]") {
  const fs::path root = temp_dir("root");
  fs::create_directories(root / "cases" / "t");
  fs::create_directories(root / "reference");
  std::ofstream(root / "reference" / "r.csv")
      << "# kind: paper\n# source: test\n# section: 1\nk,v\n1,2\n2,4\n";
  const std::string spec_text = R"(shows = "t"
tier = "fast"
label = "validation"
run = [["sh", "-c", "printf 'k,v\n1,2\n2,4.5\n' > {out}/r.csv"]]
[[compare]]
result = "r.csv"
reference = "reference/r.csv"
key = "k"
gate = true
columns = [{ name = "v", rel = 0, abs = 0.1 }]
)";
  std::ofstream(root / "cases" / "t" / "case.toml") << spec_text;
  const CaseSpec spec = parse_case_spec((root / "cases" / "t" / "case.toml").string());
  const RunContext ctx{root.string(), (root / "out").string(), "wetdem"};
  const RunOutcome run = run_case(ctx, spec);
  REQUIRE(run.ok);
  const CaseOutcome o = compare_case(ctx, spec, run);
  REQUIRE(o.rows.size() == 2);
  CHECK(o.rows[0].status == Status::pass);
  CHECK(o.rows[1].status == Status::fail); // 4.5 vs 4: outside 0.1
  CHECK(o.failed());
  write_outcome(ctx, o);
  const CaseOutcome back = read_outcome(ctx, "t");
  CHECK(back.rows.size() == 2);
  CHECK(back.rows[1].status == Status::fail);
  CHECK(back.rows[1].value == 4.5);

  CaseSpec broken = spec;
  broken.run = {{"sh", "-c", "exit 3"}};
  const RunOutcome failed = run_case(ctx, broken);
  CHECK_FALSE(failed.ok);
  CHECK_THAT(failed.error, Contains("exit code 3"));
  const CaseOutcome none = compare_case(ctx, broken, failed);
  CHECK(none.failed());
  CHECK_THAT(none.error, Contains("r.csv")); // the result file was never written
  fs::remove_all(root);
}

TEST_CASE("figures: the gnuplot script reads one data file per series", "[verification][figures]") {
  FigureSpec f;
  f.name = "fig6";
  f.title = "Fig. 6: Wang & Li's SWCC";
  f.xlabel = "suction (kPa)";
  f.ylabel = "Sr";
  f.logx = true;
  f.xrange = std::make_pair(0.1, 100.0);
  f.series = {{SeriesData::reference, "r.csv", "x", "y", 1.0, 1.0, "closed form", "lines", "#1b6ca8"},
              {SeriesData::result, "o.csv", "x", "y", 1.0, 1.0, "DEM", "points", ""}};
  const std::string g = gnuplot_script(f);
  CHECK_THAT(g, Contains("set logscale x") && Contains("set xrange [0.1:100]") &&
                    Contains("'Fig. 6: Wang & Li''s SWCC'"));
  CHECK_THAT(g, Contains("'fig6.1.dat' using 1:2 with lines lw 2 lc rgb '#1b6ca8' title 'closed form'"));
  CHECK_THAT(g, Contains("'fig6.2.dat' using 1:2 with points pt 7") && Contains("set output 'fig6.png'"));
  CHECK_THAT(g, !Contains("logscale y"));
}

TEST_CASE("figures: a figure that cannot be drawn is recorded, never thrown", "[verification][figures]") {
  const fs::path out = temp_dir("fig");
  std::ofstream(out / "o.csv") << "x,y\n1,2\n";
  const auto figures = render_one(out, "nope");
  REQUIRE(figures.size() == 1);
  CHECK(figures[0].png.empty());
  CHECK_THAT(figures[0].message, Contains("no column 'nope'"));
  fs::remove_all(out);
}

TEST_CASE("figures: gnuplot renders a PNG beside its script and data", "[verification][figures]") {
  // gnuplot-nox is a listed dependency (ci/install-deps.sh); the figure is a real PNG (its 8-byte signature).
  const fs::path out = temp_dir("png");
  std::ofstream(out / "o.csv") << "x,y\n1,2\n10,3\n100,5\n";
  const auto figures = render_one(out, "y");
  REQUIRE(figures.size() == 1);
  INFO(figures[0].message);
  REQUIRE(figures[0].png == "figures/f.png");
  std::ifstream png(out / "figures" / "f.png", std::ios::binary);
  std::string magic(8, '\0');
  png.read(magic.data(), 8);
  CHECK(magic == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(fs::exists(out / "figures" / "f.gp"));
  CHECK(fs::exists(out / "figures" / "f.1.dat"));
  fs::remove_all(out);
}
