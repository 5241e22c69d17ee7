// Copies expanded by the case parser (case_spec.hpp): `for` variables, [[scene]] templates,
// [compare_defaults]; the run step writes the scenes; errors still name the file, the block's line and the
// key.
#include "case_spec.hpp"
#include "case_text.hpp"
#include "core/errors.hpp"
#include "runner.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace wetdem::verification;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
const std::string head = R"toml(shows = "s"
tier = "fast"
label = "verification"
for = { d_mm = ["0.2", 0.05], variant = ["paper", "binary"] }
run = [["{wetdem}", "run", "{out}/c-d{d_mm}mm-{variant}.toml", "--out", "{out}"], ["sh", "{case}/after.sh"]]

[[scene]]
template = "lattice.toml.in"
file = "c-d{d_mm}mm-{variant}.toml"

[compare_defaults]
reference = "reference/closedform/c-d{d_mm}mm.csv"
key = "suction_Pa"
key_tolerance = 1e-12
)toml";

// A [[compare]] block that takes reference and key from [compare_defaults].
std::string defaulted_block(const std::string& result, bool gate, const std::string& columns) {
  return "\n[[compare]]\nresult = \"" + result + "\"\ngate = " + (gate ? "true" : "false") + "\ncolumns = [" +
         columns + "]\n";
}

const std::string blocks =
    defaulted_block("c-d{d_mm}mm-paper.csv", true, R"({ name = "saturation", rel = 1e-10, abs = 1e-14 })") +
    "\n" +
    testing::compare_toml("fixed.csv", "reference/closedform/fixed.csv", false,
                          R"({ name = "v", rel = 0, abs = 1 })");

CaseSpec parse(const std::string& text) {
  return parse_case_spec_text(text, "cases/t/case.toml", "t");
}
} // namespace

TEST_CASE("case expansion: commands, scenes and comparisons over the variables they mention",
          "[verification][case_spec]") {
  const CaseSpec c = parse(head + blocks);
  // run: the first command over d_mm x variant (d_mm before variant, the last fastest), the second once.
  REQUIRE(c.run.size() == 5);
  CHECK(c.run[0][2] == "{out}/c-d0.2mm-paper.toml");
  CHECK(c.run[1][2] == "{out}/c-d0.2mm-binary.toml");
  CHECK(c.run[2][2] == "{out}/c-d0.05mm-paper.toml"); // a number is written in its shortest form
  CHECK(c.run[3][2] == "{out}/c-d0.05mm-binary.toml");
  CHECK(c.run[4] == std::vector<std::string>{"sh", "{case}/after.sh"});
  REQUIRE(c.scenes.size() == 4);
  CHECK(c.scenes[1].file == "c-d0.2mm-binary.toml");
  CHECK(c.scenes[1].values == std::map<std::string, std::string>{{"d_mm", "0.2"}, {"variant", "binary"}});
  // compare: the first block mentions d_mm (in its own key and in the default reference): two copies with
  // the defaults; the second mentions no variable: once, with its own reference and key.
  REQUIRE(c.comparisons.size() == 3);
  CHECK(c.comparisons[0].result == "c-d0.2mm-paper.csv");
  CHECK(c.comparisons[0].reference == "reference/closedform/c-d0.2mm.csv");
  CHECK(c.comparisons[1].reference == "reference/closedform/c-d0.05mm.csv");
  CHECK(c.comparisons[1].key == "suction_Pa");
  CHECK(c.comparisons[1].key_tolerance == 1e-12);
  CHECK(c.comparisons[1].gate);
  CHECK(c.comparisons[2].key == "k");
  CHECK(c.comparisons[2].key_tolerance == 1e-12); // the one default it does not set
  CHECK_FALSE(c.comparisons[2].gate);
  // Consecutive blocks over the same variables repeat as a group: the order of the copies they replace.
  const CaseSpec g = parse(
      head +
      defaulted_block("c-d{d_mm}mm-paper.csv", true, R"({ name = "saturation", rel = 1e-10, abs = 1e-14 })") +
      defaulted_block("c-d{d_mm}mm-binary.csv", false,
                      R"({ name = "suction_stress_Pa", rel = 1e-10, abs = 1e-9 })"));
  REQUIRE(g.comparisons.size() == 4);
  CHECK(g.comparisons[0].result == "c-d0.2mm-paper.csv");
  CHECK(g.comparisons[1].result == "c-d0.2mm-binary.csv");
  CHECK(g.comparisons[2].result == "c-d0.05mm-paper.csv");
  CHECK(g.comparisons[3].result == "c-d0.05mm-binary.csv");
  CHECK(expand_variables("diameter_mm = {d_mm}\nx = { a = 1 }\n{out}", {{"d_mm", "0.2"}}) ==
        "diameter_mm = 0.2\nx = { a = 1 }\n{out}");
}

TEST_CASE("case expansion: bad variables, defaults and expanded blocks name file, line and key",
          "[verification][case_spec]") {
  std::string text = head + blocks;
  CHECK_THROWS_WITH(
      parse("shows = \"s\"\ntier = \"fast\"\nlabel = \"verification\"\nfor = { out = [\"x\"] }\n"
            "run = [[\"x\"]]\n" +
            blocks),
      Contains("case.toml:4: key 'for': variable 'out'"));
  CHECK_THROWS_WITH(parse(std::string(head).replace(head.find("[\"0.2\", 0.05]"), 13, "[]") + blocks),
                    Contains("variable 'd_mm' must be a non-empty array"));
  CHECK_THROWS_WITH(parse(head + "result = \"r.csv\"\n" + blocks),
                    Contains("key 'compare_defaults.result': unknown key"));
  // An expanded block (a copy without source lines) is named by its block's line: line 16 here.
  text.replace(text.find("gate = true"), 11, "gates = true");
  CHECK_THROWS_WITH(parse(text), Contains("case.toml:16: key 'compare[1].gates': unknown key"));
  CHECK_THROWS_WITH(
      parse(std::string(head).replace(head.find("file = \"c-d"), 11, "file = \"../c-d") + blocks),
      Contains("a file name in the output folder"));
}

TEST_CASE("case expansion: the run step writes each scene from its template before the commands",
          "[verification][runner]") {
  const fs::path root = fs::temp_directory_path() / ("wetdem-test-expansion-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "cases" / "t");
  std::ofstream(root / "cases" / "t" / "lattice.toml.in")
      << "[packing]\ndiameter_mm = {d_mm}\nx = { a = 1 }\n";
  std::ofstream(root / "cases" / "t" / "case.toml") << R"toml(shows = "s"
tier = "fast"
label = "verification"
for = { d_mm = ["0.2", "0.1"] }
run = [["sh", "-c", "cat {out}/s-{d_mm}.toml > {out}/copy-{d_mm}.txt"]]

[[scene]]
template = "lattice.toml.in"
file = "s-{d_mm}.toml"
)toml" << testing::compare_toml("r.csv", "reference/r.csv", false, R"({ name = "v", rel = 0, abs = 1 })");
  const CaseSpec spec = parse_case_spec((root / "cases" / "t" / "case.toml").string());
  const RunContext ctx{root.string(), (root / "out").string(), "wetdem"};
  const RunOutcome run = run_case(ctx, spec);
  REQUIRE(run.ok);
  std::ifstream copy(root / "out" / "t" / "copy-0.1.txt");
  const std::string text{std::istreambuf_iterator<char>(copy), std::istreambuf_iterator<char>()};
  CHECK(text == "[packing]\ndiameter_mm = 0.1\nx = { a = 1 }\n");

  CaseSpec missing = spec;
  missing.scenes[0].template_file = "none.toml.in";
  const RunOutcome failed = run_case(ctx, missing);
  CHECK_FALSE(failed.ok);
  CHECK_THAT(failed.error, Contains("none.toml.in: cannot read it"));
  fs::remove_all(root);
}
