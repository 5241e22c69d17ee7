// Regenerating references: the diff summary, the golden provenance header, and `reference update` on a
// temporary root (regenerable references rewritten and logged, paper references never touched).
#include "case_text.hpp"
#include "core/errors.hpp"
#include "golden.hpp"
#include "process.hpp"
#include "reference.hpp"
#include "root.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace wetdem::verification;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Case g: one command writing r.csv (k = 1, v = 2), gated against the golden reference/golden/g.csv.
const std::string case_g_golden = R"(shows = "g"
tier = "fast"
label = "verification"
run = [["sh", "-c", "printf 'k,v\n1,2\n' > {out}/r.csv"]]
)" + testing::compare_toml("r.csv", "reference/golden/g.csv", true,
                           R"({ name = "v", rel = 0, abs = 1e-12 })");

struct TempRoot {
  fs::path dir = fs::temp_directory_path() / ("wetdem-test-golden-" + std::to_string(getpid()));
  TempRoot() {
    fs::remove_all(dir);
    fs::create_directories(dir / "cases" / "g");
    fs::create_directories(dir / "reference" / "golden");
  }
  ~TempRoot() { fs::remove_all(dir); }
  // `wetdem reference update --case g` on this root, reading the case spec as it stands now.
  std::vector<UpdateLine> update_case_g(const std::string& date,
                                        ResultSource source = ResultSource::rerun) const {
    const CaseSpec spec = discover_cases(dir.string(), {"g"}, std::nullopt).front();
    const RunContext ctx{dir.string(), (dir / "out").string(), "wetdem"};
    return update_references(ctx, spec, "0.1.0", date, source);
  }
};
} // namespace

TEST_CASE("golden: the diff summary says what changed and by how much", "[verification][golden]") {
  const CsvTable a = parse_csv("k,v,w\n1,2,3\n2,4,5\n", "a");
  CHECK(diff_summary(std::nullopt, a, "k") == "new file (2 rows)");
  CHECK(diff_summary(parse_csv("# other comments do not count\nk,v,w\n1,2,3\n2,4,5\n", "b"), a, "k") ==
        "unchanged");
  const std::string s = diff_summary(parse_csv("k,v,w\n1,2,3\n2,4.4,5\n", "b"), a, "k");
  CHECK_THAT(s, Contains("2 -> 2 rows") && Contains("v: max |change| 0.4 (rel 0.0909) at k=2"));
  CHECK_THAT(s, !Contains("w:"));
  CHECK_THAT(diff_summary(parse_csv("k,v\n1,2\n", "b"), a, "k"),
             Contains("1 -> 2 rows") && Contains("column w added"));
}

TEST_CASE("golden: a result without provenance gets a golden header; NaN is refused",
          "[verification][golden]") {
  CaseSpec spec;
  spec.name = "g";
  spec.shows = "a golden run";
  spec.seed = 7;
  spec.run = {{"{wetdem}", "run", "scene.toml"}};
  const std::string text =
      reference_text_for(parse_csv("k,v\n1,2\n", "r"), spec, "0.1.0", "2026-01-01 00:00 UTC");
  const Reference r = parse_reference(text, "new");
  CHECK(r.provenance.kind == ReferenceKind::golden);
  CHECK(r.provenance.field("seed") == "7");
  CHECK_THAT(r.provenance.field("command"), Contains("{wetdem} run scene.toml"));
  CHECK_THAT(r.provenance.field("date"), Contains("2026-01-01"));
  CHECK_THROWS_WITH(reference_text_for(parse_csv("k,v\n1,nan\n", "r"), spec, "0.1.0", "d"), Contains("NaN"));
}

TEST_CASE("golden: reference update rewrites golden references, never paper ones, and logs it",
          "[verification][golden]") {
  TempRoot t;
  std::ofstream(t.dir / "reference" / "paper.csv") << "# kind: paper\n# source: p\n# section: 1\nk,v\n1,5\n";
  std::ofstream(t.dir / "cases" / "g" / "case.toml")
      << case_g_golden
      << testing::compare_toml("r.csv", "reference/paper.csv", false, R"({ name = "v", rel = 0, abs = 1 })");
  auto lines = t.update_case_g("2026-01-01 00:00 UTC");
  REQUIRE(lines.size() == 2);
  CHECK(lines[0].written);
  CHECK(lines[0].change == "new file (1 rows)");
  CHECK_FALSE(lines[1].written);
  CHECK_THAT(lines[1].change, Contains("skipped: a paper reference"));
  CHECK(read_reference((t.dir / "reference" / "golden" / "g.csv").string()).provenance.kind ==
        ReferenceKind::golden);
  CHECK_THAT(slurp(t.dir / "reference" / "paper.csv"), Contains("1,5"));
  lines = t.update_case_g("2026-01-02 00:00 UTC"); // same numbers: file kept
  CHECK(lines[0].change == "unchanged");
  CHECK_FALSE(lines[0].written);
  const std::string log = slurp(t.dir / "reference" / "CHANGELOG.md");
  CHECK_THAT(log, Contains("2026-01-01") && Contains("2026-01-02") &&
                      Contains("`reference/golden/g.csv`: new file"));
}

TEST_CASE("golden: reference update --from takes an earlier run's results and does not rerun",
          "[verification][golden]") {
  TempRoot t;
  // The case's command would write v = 2; the earlier run left v = 3: the golden must get 3.
  std::ofstream(t.dir / "cases" / "g" / "case.toml") << case_g_golden;
  const fs::path golden = t.dir / "reference" / "golden" / "g.csv";
  // No earlier run at all: bad input, nothing written.
  CHECK_THROWS_AS(t.update_case_g("2026-01-01 00:00 UTC", ResultSource::earlier_run), wetdem::InputError);
  fs::create_directories(t.dir / "out" / "g");
  // The folder without the result: bad input naming the file, nothing written.
  CHECK_THROWS_WITH(t.update_case_g("2026-01-01 00:00 UTC", ResultSource::earlier_run),
                    Contains("r.csv: result of case g not found"));
  CHECK_FALSE(fs::exists(golden));
  std::ofstream(t.dir / "out" / "g" / "r.csv") << "k,v\n1,3\n";
  auto lines = t.update_case_g("2026-01-01 00:00 UTC", ResultSource::earlier_run);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].written);
  CHECK_THAT(slurp(golden), Contains("1,3"));
  CHECK_THAT(slurp(t.dir / "reference" / "CHANGELOG.md"),
             Contains("--case g --from " + (t.dir / "out").string()));
  // A run record of verify that says the run failed: refused.
  std::ofstream(t.dir / "out" / "g" / "run.json")
      << R"({"ok": false, "error": "exit code 1: x", "seconds": 1})";
  CHECK_THROWS_AS(t.update_case_g("2026-01-02 00:00 UTC", ResultSource::earlier_run), wetdem::CheckFailure);
  CHECK_THAT(slurp(golden), Contains("1,3"));
}

TEST_CASE("golden: a model run compared with a closed form never overwrites the closed form",
          "[verification][golden]") {
  TempRoot t;
  const std::string closed = "# kind: closed-form\n# source: eq. 1\n# command: gen\nk,v\n1,5\n";
  std::ofstream(t.dir / "reference" / "closed.csv") << closed;
  std::ofstream(t.dir / "cases" / "g" / "case.toml") << R"(shows = "g"
tier = "fast"
label = "comparison"
run = [["sh", "-c", "printf 'k,v\n1,2\n' > {out}/run.csv; printf '# kind: closed-form\n# source: eq. 1\n# command: gen\nk,v\n1,6\n' > {out}/cf.csv"]]
)" << testing::compare_toml("run.csv", "reference/closed.csv", false, R"({ name = "v", rel = 0, abs = 1 })");
  auto lines = t.update_case_g("2026-01-01 00:00 UTC");
  REQUIRE(lines.size() == 1);
  CHECK_FALSE(lines[0].written);
  CHECK_THAT(lines[0].change, Contains("skipped: a closed-form reference") && Contains("would be golden"));
  CHECK(slurp(t.dir / "reference" / "closed.csv") == closed);
  // The closed form's own output (kind: closed-form) does rewrite it.
  std::ofstream(t.dir / "cases" / "g" / "case.toml", std::ios::app) << R"([[compare]]
result = "cf.csv"
reference = "reference/closed2.csv"
key = "k"
gate = true
columns = [{ name = "v", rel = 0, abs = 1e-12 }]
)";
  std::ofstream(t.dir / "reference" / "closed2.csv") << closed;
  lines = t.update_case_g("2026-01-01 00:00 UTC");
  REQUIRE(lines.size() == 2);
  CHECK(lines[1].written);
  CHECK_THAT(slurp(t.dir / "reference" / "closed2.csv"), Contains("1,6"));
}

TEST_CASE("root: --root, then $WETDEM_ROOT, then the compiled default", "[verification][root]") {
  TempRoot t;
  CHECK(resolve_root(t.dir.string(), "/nonexistent") == t.dir.lexically_normal().string());
  CHECK_THROWS_WITH(resolve_root(std::string("/nonexistent"), ""), Contains("--root /nonexistent"));
  setenv("WETDEM_ROOT", t.dir.c_str(), 1);
  CHECK(resolve_root(std::nullopt, "/nonexistent") == t.dir.lexically_normal().string());
  unsetenv("WETDEM_ROOT");
  CHECK(resolve_root(std::nullopt, t.dir.string()) == t.dir.lexically_normal().string());
  CHECK(is_root(WETDEM_SOURCE_DIR)); // this repository
}

TEST_CASE("root: case discovery by name and tier", "[verification][root]") {
  const auto fast = discover_cases(WETDEM_SOURCE_DIR, {}, Tier::fast);
  CHECK_FALSE(fast.empty());
  for (const auto& c : fast)
    CHECK(c.tier == Tier::fast);
  // Nested: full holds every fast case and no study case; study holds everything.
  const auto full = discover_cases(WETDEM_SOURCE_DIR, {}, Tier::full);
  const auto study = discover_cases(WETDEM_SOURCE_DIR, {}, Tier::study);
  CHECK(full.size() > fast.size());
  CHECK(study.size() > full.size());
  for (const auto& c : full)
    CHECK(c.tier != Tier::study);
  CHECK_THROWS_WITH(discover_cases(WETDEM_SOURCE_DIR, {"nope"}, Tier::fast),
                    Contains("--case nope: no such case"));
}

TEST_CASE("process: case commands get passive OpenMP waiting unless the user chose",
          "[verification][process]") {
  TempRoot t;
  const bool user_set = std::getenv("OMP_WAIT_POLICY") != nullptr;
  const std::string before = user_set ? std::getenv("OMP_WAIT_POLICY") : "";
  const fs::path log = t.dir / "env.log";
  REQUIRE(run_process({"sh", "-c", "echo policy=$OMP_WAIT_POLICY"}, t.dir.string(), log.string()) == 0);
  CHECK_THAT(slurp(log), Contains("policy=" + (user_set ? before : std::string("passive"))));
}
