// The case spec parser: a valid case, and every kind of bad spec rejected with file, line and key.
#include "case_spec.hpp"
#include "core/errors.hpp"

#include <catch2/catch.hpp>

using namespace wetdem::verification;
using Catch::Matchers::Contains;

namespace {
const std::string valid = R"toml(shows = "The lattice shall match eq. (12) to 1e-10."
tier = "full"
label = "verification"
seed = 42
run = [["{wetdem}", "run", "scene.toml", "--out", "{out}"]]

[[compare]]
result = "swcc.csv"
reference = "reference/closedform/cubic.csv"
key = "suction_Pa"
gate = true
columns = [
  { name = "saturation", rel = 1e-10, abs = 1e-14 },
  { name = "stress", reference = "suction_stress_Pa", rel = 0, abs = 1e-9 },
]

[[figure]]
name = "fig6"
title = "Fig. 6"
xlabel = "suction (kPa)"
ylabel = "Sr"
logx = true
xrange = [0.1, 100]
series = [{ data = "reference", file = "reference/closedform/cubic.csv", x = "suction_Pa", y = "saturation", x_scale = 1e-3 }]
)toml";

CaseSpec parse(const std::string& text) {
  return parse_case_spec_text(text, "cases/x/case.toml", "x");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.substr(0, at) + to + s.substr(at + from.size());
}
} // namespace

TEST_CASE("case spec: a valid case", "[verification][spec]") {
  const CaseSpec c = parse(valid);
  CHECK(c.name == "x");
  CHECK(c.tier == Tier::full);
  CHECK(c.label == Label::verification);
  CHECK(c.seed == 42);
  REQUIRE(c.run.size() == 1);
  CHECK(c.run[0] == std::vector<std::string>{"{wetdem}", "run", "scene.toml", "--out", "{out}"});
  REQUIRE(c.comparisons.size() == 1);
  const ComparisonSpec& cmp = c.comparisons[0];
  CHECK(cmp.line == 7);
  CHECK(cmp.reference_key == "suction_Pa");
  CHECK(cmp.key_tolerance == 1e-9); // the documented default
  REQUIRE(cmp.columns.size() == 2);
  CHECK(cmp.columns[1].reference_name == "suction_stress_Pa");
  CHECK(cmp.columns[0].reference_name == "saturation");
  REQUIRE(c.figures.size() == 1);
  CHECK(c.figures[0].xrange->first == 0.1);
  CHECK(c.figures[0].series[0].style == "lines"); // references default to lines, results to points
  CHECK(c.figures[0].series[0].x_scale == 1e-3);
}

TEST_CASE("case spec: every bad kind names file, line and key", "[verification][spec]") {
  using P = std::pair<std::string, std::vector<std::string>>; // spec text, fragments of the message
  const std::vector<P> bad = {
      {replace(valid, "tier = \"full\"", "tier = \"slow\""),
       {"cases/x/case.toml:2", "key 'tier'", "'slow'", "fast, full, study"}},
      {replace(valid, "shows = \"The lattice shall match eq. (12) to 1e-10.\"\n", ""),
       {"key 'shows'", "missing"}},
      {replace(valid, "seed = 42", "gates = 42"), {":4:", "key 'gates'", "unknown key"}},
      {replace(valid, "gate = true", "gate = \"yes\""), {":11:", "key 'compare[1].gate'", "true or false"}},
      {replace(valid, "gate = true", "gatee = true"), {"key 'compare[1].gatee'", "unknown key"}},
      {replace(valid, "gate = true\n", ""), {"key 'compare[1].gate'", "missing"}},
      {replace(valid, "rel = 1e-10", "rel = -1e-10"), {":13:", "key 'compare[1].columns[1].rel'", ">= 0"}},
      {replace(valid, "rel = 0, abs = 1e-9", "rel = 0, abs = 0"), {"columns[2].rel", "both 0"}},
      {replace(valid, "abs = 1e-14 ", "abs = \"small\" "), {"columns[1].abs", "must be a number"}},
      {replace(valid, "columns = [", "columns = [\n  { name = \"saturation\", rel = 1, abs = 1 },"),
       {"listed twice"}},
      {replace(valid, "[\"{wetdem}\", \"run\", \"scene.toml\", \"--out\", \"{out}\"]", "[\"{wetdem}\", 3]"),
       {"key 'run'", "strings"}},
      {replace(valid, "run = [[\"{wetdem}\", \"run\", \"scene.toml\", \"--out\", \"{out}\"]]", "run = []"),
       {"key 'run'", "non-empty"}},
      {replace(valid, "reference = \"reference/closedform/cubic.csv\"\nkey",
               "reference = \"../cubic.csv\"\nkey"),
       {"key 'compare[1].reference'", "without '..'"}},
      {replace(valid, "result = \"swcc.csv\"", "result = \"/tmp/swcc.csv\""),
       {"compare[1].result", "relative path"}},
      {replace(valid, "data = \"reference\"", "data = \"model\""), {"figure[1].series[1].data", "'model'"}},
      {replace(valid, "xrange = [0.1, 100]", "xrange = [100, 0.1]"),
       {"figure[1].xrange", "min must be < max"}},
      {replace(valid, "name = \"fig6\"", "name = \"fig 6/a\""), {"figure[1].name", "file name"}},
      {replace(valid, "label = \"verification\"", "label = 3"), {":3:", "key 'label'", "string"}},
      {replace(valid, "[[compare]]", "[compare]"), {"key 'compare'", "array of tables"}},
      {replace(valid, "key = \"suction_Pa\"", "key = \"suction_Pa"), {"cases/x/case.toml:10", "TOML syntax"}},
  };
  for (const auto& [text, fragments] : bad) {
    INFO(text);
    try {
      parse(text);
      FAIL("accepted a bad spec");
    } catch (const wetdem::InputError& e) {
      for (const auto& f : fragments)
        CHECK_THAT(e.what(), Contains(f));
    }
  }
}

TEST_CASE("case spec: the three labels, and nothing else", "[verification][spec]") {
  CHECK(parse(replace(valid, "label = \"verification\"", "label = \"validation\"")).label ==
        Label::validation);
  CHECK(parse(replace(valid, "label = \"verification\"", "label = \"comparison\"")).label ==
        Label::comparison);
  CHECK(to_string(Label::comparison) == "comparison");
  CHECK_THROWS_WITH(parse(replace(valid, "label = \"verification\"", "label = \"compare\"")),
                    Contains("key 'label'") && Contains("'compare'") && Contains("comparison"));
}

TEST_CASE("case spec: a missing file is an InputError naming it", "[verification][spec]") {
  CHECK_THROWS_WITH(parse_case_spec("/nonexistent/case/case.toml"), Contains("/nonexistent/case/case.toml"));
}

TEST_CASE("case spec: band columns, bitwise goldens, a paper value against a band, the ensemble size",
          "[verification][case_spec]") {
  const std::string head = R"toml(shows = "s"
tier = "fast"
label = "validation"
seed = 1
ensemble_members = 8
run = [["{wetdem}"]]
)toml";
  const std::string band = R"toml(
[[compare]]
result = "r.csv"
reference = "reference/ensemble/x/r.csv"
key = "s"
gate = true
columns = [{ name = "saturation", k = 6, abs = 1e-4 }]
[[compare]]
result = "r.csv"
reference = "reference/golden/x/r.csv"
key = "s"
gate = true
bitwise = true
columns = [{ name = "saturation", rel = 1e-10, abs = 1e-15 }]
[[compare]]
result = "vg.csv"
reference = "reference/paper/t.csv"
key = "psd"
gate = false
band = "reference/ensemble/x/vg.csv"
band_k = 2
columns = [{ name = "n", rel = 0, abs = 0.005 }]
)toml";
  const CaseSpec c = parse(head + band);
  CHECK(c.ensemble_members == 8);
  CHECK(c.ensemble_first_seed == 101);
  CHECK(c.comparisons[0].columns[0].k == 6.0);
  CHECK(c.comparisons[0].columns[0].rel == 0.0);
  CHECK_FALSE(c.comparisons[0].bitwise);
  CHECK(c.comparisons[1].bitwise);
  CHECK(c.comparisons[2].band == "reference/ensemble/x/vg.csv");
  CHECK(c.comparisons[2].band_k == 2.0);

  auto with = [&](const std::string& columns) {
    return head + "[[compare]]\nresult = \"r.csv\"\nreference = \"reference/ensemble/x/r.csv\"\nkey = \"s\"\n" +
           "gate = true\ncolumns = [" + columns + "]\n";
  };
  CHECK_THROWS_WITH(parse(with("{ name = \"a\", k = 6, rel = 1e-3, abs = 0 }")), Contains("has no rel"));
  CHECK_THROWS_WITH(parse(with("{ name = \"a\", k = 6, abs = 0 }, { name = \"b\", rel = 1e-3, abs = 0 }")),
                    Contains("every column is a band column"));
  CHECK_THROWS_WITH(parse(head.substr(0, head.find("ensemble_members")) + "ensemble_members = 2\nrun = [[\"x\"]]\n" +
                          band),
                    Contains("ensemble_members") && Contains("[3, 1000]"));
  const std::string paper_without_k = head + R"toml([[compare]]
result = "vg.csv"
reference = "reference/paper/t.csv"
key = "psd"
gate = false
band = "reference/ensemble/x/vg.csv"
columns = [{ name = "n", rel = 0, abs = 0.005 }]
)toml";
  CHECK_THROWS_WITH(parse(paper_without_k), Contains("band_k"));
}
