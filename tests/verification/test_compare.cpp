// The comparator: |value - ref| <= max(rel |ref|, abs), rows matched by key, missing rows are failures.
#include "compare.hpp"
#include "core/errors.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace wetdem::verification;
using Catch::Matchers::Contains;

namespace {
Reference ref(const std::string& rows) {
  std::string text = "# kind: closed-form\n# source: test\n# command: none\n";
  text += rows;
  return parse_reference(text, "reference/r.csv");
}
CsvTable result(const std::string& rows) {
  return parse_csv(rows, "out/r.csv");
}

ComparisonSpec spec(bool gate = true) {
  // Built in one go: assigning short literals to its strings trips GCC 12's false -Wrestrict (PR 105651).
  return ComparisonSpec{"r.csv", "reference/r.csv", "k", "k", 1e-9, gate, {{"v", "v", 1e-6, 1e-12}}, 0, false, "", 0.0};
}
} // namespace

TEST_CASE("compare: within and outside max(rel |ref|, abs)", "[verification][compare]") {
  // ref 2: tolerance 2e-6; ref 0: the absolute floor 1e-12 applies.
  const auto rows = compare_tables("c", spec(), result("k,v\n1,2.0000019\n2,2.0000021\n3,1e-13\n4,2e-12\n"),
                                   ref("k,v\n1,2\n2,2\n3,0\n4,0\n"));
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].status == Status::pass);
  CHECK(rows[0].tolerance == Approx(2e-6).epsilon(1e-15));
  CHECK(rows[0].deviation == Approx(1.9e-6).epsilon(1e-6));
  CHECK(rows[1].status == Status::fail);
  CHECK(rows[2].status == Status::pass);
  CHECK(rows[2].tolerance == 1e-12);
  CHECK(rows[3].status == Status::fail);
  CHECK(rows[0].quantity == "v @ k=1 in r.csv");
  CHECK_THAT(rows[0].source, Contains("reference/r.csv") && Contains("closed-form"));
}

TEST_CASE("compare: the tolerance itself passes, exactly", "[verification][compare]") {
  ComparisonSpec s = spec();
  s.columns = {{"v", "v", 0.0, 0.5}}; // 0.5 and 1.5 are exact in binary: |1.5 - 1| = 0.5 = tol
  CHECK(compare_tables("c", s, result("k,v\n1,1.5\n"), ref("k,v\n1,1\n"))[0].status == Status::pass);
  CHECK(compare_tables("c", s, result("k,v\n1,1.5000001\n"), ref("k,v\n1,1\n"))[0].status == Status::fail);
}

TEST_CASE("compare: rows matched by key, in any order, within the key tolerance", "[verification][compare]") {
  ComparisonSpec s = spec();
  s.key_tolerance = 1e-9;
  const auto rows =
      compare_tables("c", s, result("k,v\n1000.0000000001,5\n99,7\n10,3\n"), ref("k,v\n10,3\n1e3,5\n"));
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].status == Status::pass);
  CHECK(rows[1].status == Status::pass);
  s.key_tolerance = 0.0; // exact keys: 1000.0000000001 no longer matches 1e3
  CHECK(compare_tables("c", s, result("k,v\n1000.0000000001,5\n"), ref("k,v\n1e3,5\n"))[0].status ==
        Status::fail);
}

TEST_CASE("compare: text keys match exactly", "[verification][compare]") {
  const auto rows =
      compare_tables("c", spec(), result("k,v\ncubic,1\ntetrahedral,2\n"), ref("k,v\ntetrahedral,2\n"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].status == Status::pass);
}

TEST_CASE("compare: a missing result row fails, also when only reported", "[verification][compare]") {
  for (bool gate : {true, false}) {
    const auto rows = compare_tables("c", spec(gate), result("k,v\n1,2\n"), ref("k,v\n1,2\n5,3\n"));
    REQUIRE(rows.size() == 2);
    CHECK(rows[1].status == Status::fail);
    CHECK(std::isnan(rows[1].value));
    CHECK_THAT(rows[1].note, Contains("no result row with k = 5"));
  }
}

TEST_CASE("compare: reported comparisons never fail on a deviation, but say whether it is within",
          "[verification][compare]") {
  const auto rows = compare_tables("c", spec(false), result("k,v\n1,2\n2,9\n"), ref("k,v\n1,2\n2,3\n"));
  CHECK(rows[0].status == Status::reported);
  CHECK(rows[0].within);
  CHECK(rows[1].status == Status::reported);
  CHECK_FALSE(rows[1].within);
}

TEST_CASE("compare: NaN in a result is never within tolerance", "[verification][compare]") {
  const auto rows = compare_tables("c", spec(), result("k,v\n1,nan\n"), ref("k,v\n1,2\n"));
  CHECK(rows[0].status == Status::fail);
  CHECK_FALSE(rows[0].within);
  CHECK(compare_tables("c", spec(), result("k,v\n1,oops\n"), ref("k,v\n1,2\n"))[0].status == Status::fail);
}

TEST_CASE("compare: columns and keys by name, with reference aliases", "[verification][compare]") {
  ComparisonSpec s = spec();
  s.key = "radius_m";
  s.reference_key = "diameter_m";
  s.columns = {{"ours", "theirs", 0.0, 0.1}};
  const auto rows =
      compare_tables("c", s, result("x,ours,radius_m\n0,1.05,5\n"), ref("theirs,diameter_m\n1,5\n"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].status == Status::pass);
  CHECK(rows[0].value == 1.05);
}

TEST_CASE("compare: absent columns and duplicate reference keys are input errors",
          "[verification][compare]") {
  CHECK_THROWS_WITH(compare_tables("c", spec(), result("k,w\n1,2\n"), ref("k,v\n1,2\n")),
                    Contains("out/r.csv") && Contains("'v'"));
  CHECK_THROWS_WITH(compare_tables("c", spec(), result("k,v\n1,2\n"), ref("k,v\n1,2\n1,3\n")),
                    Contains("reference/r.csv:6") && Contains("matches the key of line 5"));
}
