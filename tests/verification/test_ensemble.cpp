// Seed ensembles and bands (docs/reproducibility.md): the statistics, the leave-one-out false-alarm check,
// the seed rewrite of a case's scenes, the comparator's band rule and the bitwise goldens' toolchain gate.
#include "compare.hpp"
#include "core/errors.hpp"
#include "ensemble.hpp"
#include "toolchain.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace wetdem::verification;
using Catch::Matchers::Contains;

namespace {
CsvTable table(const std::string& text, const std::string& path = "m.csv") {
  return parse_csv(text, path);
}

ComparisonSpec band_spec(double k, double abs) {
  ComparisonSpec c{"r.csv", "reference/ensemble/c/r.csv", "s", "s",   1e-9,
                   true,    {{"v", "v", 0.0, abs, k}},    0,   false, "",
                   0.0};
  return c;
}

Reference ensemble(const std::string& rows, int members = 10) {
  return parse_reference(
      "# kind: ensemble\n# source: test\n# command: c\n# version: v\n# date: d\n# seeds: 1 2\n"
      "# toolchain: GCC 1.2.3\n# members: " +
          std::to_string(members) + "\n" + rows,
      "reference/ensemble/c/r.csv");
}
} // namespace

TEST_CASE("ensemble: mean, sample sd, min and max per key and column", "[verification][ensemble]") {
  const std::vector<CsvTable> m{table("s,v,name\n1,1,a\n2,10,a\n"), table("s,v,name\n1,2,b\n2,10,b\n"),
                                table("s,v,name\n1,3,c\n2,10,c\n")};
  const CsvTable t = ensemble_statistics(m, {1, 2, 3}, "s");
  // The text column is not a statistic; the key is kept as written.
  CHECK(t.columns == std::vector<std::string>{"s", "v_mean", "v_sd", "v_min", "v_max"});
  CHECK(t.rows[0] == std::vector<std::string>{"1", "2", "1", "1", "3"}); // sd of 1, 2, 3 with n - 1: 1
  CHECK(t.rows[1] == std::vector<std::string>{"2", "10", "0", "10", "10"});
}

TEST_CASE("ensemble: members with other keys, rows or columns are refused, naming the seed",
          "[verification][ensemble]") {
  const CsvTable a = table("s,v\n1,1\n2,2\n"), b = table("s,v\n1,1\n3,2\n", "seed7.csv");
  CHECK_THROWS_WITH(ensemble_statistics({a, a, b}, {5, 6, 7}, "s"),
                    Contains("seed 7") && Contains("key s = 3"));
  CHECK_THROWS_WITH(ensemble_statistics({a, a, table("s,v\n1,1\n", "x.csv")}, {5, 6, 7}, "s"),
                    Contains("1 rows"));
  CHECK_THROWS_WITH(ensemble_statistics({a, a}, {5, 6}, "s"), Contains("at least 3"));
  CHECK_THROWS_WITH(ensemble_statistics({a, a, table("s,v\n1,nan\n2,2\n")}, {5, 6, 7}, "s"),
                    Contains("not finite"));
}

TEST_CASE("ensemble: leave-one-out counts members outside the band of the others",
          "[verification][ensemble]") {
  // Nine members at 0 +- 1 and one at 100: only the outlier falls outside mean_-j +- 3 sd_-j.
  std::vector<CsvTable> m;
  std::vector<std::int64_t> seeds;
  for (int i = 0; i < 10; ++i) {
    const double v = i == 9 ? 100.0 : (i % 2 ? 1.0 : -1.0);
    m.push_back(table("s,v\n1," + format_number(v) + "\n"));
    seeds.push_back(101 + i);
  }
  const LeaveOneOut l = leave_one_out(m, seeds, band_spec(3.0, 0.0));
  CHECK(l.checks == 10);
  // Without the outlier the others have sd ~1.05, so 100 is ~90 sd away; with it, sd ~ 31.6 and each small
  // member lies within 3 sd.
  CHECK(l.outside == 1);
  CHECK_THAT(l.worst, Contains("seed 110"));
  CHECK(leave_one_out(m, seeds, band_spec(3.0, 200.0)).outside == 0); // the floor covers it
}

TEST_CASE("ensemble: every seed line of a scene or script is replaced", "[verification][ensemble]") {
  int n = 0;
  const std::string toml = "[scene]\nname = \"x\"\nseed = 1\n# seed = 1 in a comment stays\n  seed=12 # sh\n";
  const std::string out = with_seed(toml, 105, n);
  CHECK(n == 2);
  CHECK(out == "[scene]\nname = \"x\"\nseed = 105\n# seed = 1 in a comment stays\n  seed=105 # sh\n");
  CHECK(with_seed("seeds = 3\nseed = x\n", 7, n) == "seeds = 3\nseed = x\n");
  CHECK(n == 0);
}

TEST_CASE("ensemble: the seeds of a case", "[verification][ensemble]") {
  CaseSpec c;
  c.path = "cases/c/case.toml";
  c.name = "c";
  CHECK_THROWS_WITH(ensemble_seeds(c), Contains("ensemble_members"));
  c.ensemble_members = 3;
  c.ensemble_first_seed = 101;
  CHECK(ensemble_seeds(c) == std::vector<std::int64_t>{101, 102, 103});
  c.ensemble_exclude = {102};
  CHECK(ensemble_seeds(c) == std::vector<std::int64_t>{101, 103, 104});
}

TEST_CASE("compare: a band is |value - mean| <= max(k sd, abs), and says where the value lies",
          "[verification][compare][ensemble]") {
  const Reference e = ensemble("s,v_mean,v_sd,v_min,v_max\n1,0.5,0.01,0.48,0.52\n2,0,0,0,0\n");
  const auto rows = compare_tables("c", band_spec(4.0, 1e-3), table("s,v\n1,0.539\n2,0.0009\n"), e);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].status == Status::pass); // 3.9 sd
  CHECK(rows[0].reference == 0.5);
  CHECK(rows[0].tolerance == Approx(0.04));
  CHECK_THAT(rows[0].note, Contains("inside the 10-seed band [0.46, 0.54]") && Contains("width 0.08") &&
                               Contains("at +3.9 sd"));
  CHECK(rows[1].status == Status::pass); // sd 0: the absolute floor
  CHECK_THAT(rows[1].note, Contains("abs floor"));
  const auto out = compare_tables("c", band_spec(4.0, 1e-3), table("s,v\n1,0.4599\n2,0.0011\n"), e);
  CHECK(out[0].status == Status::fail);
  CHECK_THAT(out[0].note, Contains("outside the 10-seed band"));
  CHECK(out[1].status == Status::fail);
}

TEST_CASE("compare: a paper value set against the model's seed band", "[verification][compare][ensemble]") {
  const Reference paper = parse_reference(
      "# kind: paper\n# source: Table 1\n# section: 4.1\nk,v\npsd1,0.025\n", "reference/paper/t.csv");
  const Reference band = ensemble("k,v_mean,v_sd,v_min,v_max\npsd1,0.0155,0.001,0.014,0.017\n");
  ComparisonSpec c{"r.csv", "reference/paper/t.csv",        "k", "k",   1e-9,
                   false,   {{"v", "v", 0.0, 0.0005, 0.0}}, 0,   false, "",
                   0.0};
  c.band = "reference/ensemble/c/vg.csv";
  c.band_k = 2.0;
  const auto rows = compare_tables("c", c, table("k,v\npsd1,0.0158\n"), paper, &band);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].status == Status::reported);
  CHECK_THAT(rows[0].note, Contains("reference 0.025: outside the 10-seed band [0.0135, 0.0175]") &&
                               Contains("at +9.5 sd"));
}

TEST_CASE("compare: bitwise goldens only on the toolchain that recorded them", "[verification][compare]") {
  ComparisonSpec c{"r.csv", "reference/golden/r.csv",      "k", "k",   1e-9,
                   true,    {{"v", "v", 1e-10, 0.0, 0.0}}, 0,   false, "",
                   0.0};
  c.bitwise = true;
  auto golden = [](const std::string& toolchain, const std::string& build) {
    return parse_reference(
        "# kind: golden\n# source: s\n# command: c\n# version: v\n# date: d\n# toolchain: " + toolchain +
            "\n# build: " + build + "\nk,v\n1,2\n",
        "reference/golden/r.csv");
  };
  CHECK_FALSE(bitwise_skip("c", c, golden(build_toolchain(), build_type())));
  const auto skipped = bitwise_skip("c", c, golden("Other 9.9.9", build_type()));
  REQUIRE(skipped);
  CHECK(skipped->status == Status::skipped);
  CHECK_THAT(skipped->note,
             Contains("recorded with Other 9.9.9") && Contains("this build is " + build_toolchain()));
  CHECK(bitwise_skip("c", c, golden(build_toolchain(), "Debug-other")));
  c.bitwise = false; // an exact golden (lattices, closed forms) is compared everywhere
  CHECK_FALSE(bitwise_skip("c", c, golden("Other 9.9.9", build_type())));
  CHECK(comparison_selected(c, BitwiseMode::skip));
  CHECK_FALSE(comparison_selected(c, BitwiseMode::only));
}

TEST_CASE("toolchain: compiler id and version", "[verification]") {
  CHECK_THAT(build_toolchain(), Contains("GCC ") || Contains("Clang "));
  CHECK(match_toolchain(build_toolchain(), build_type()).matches);
}

TEST_CASE("ensemble: excluded seeds carry their reason into the provenance", "[verification][ensemble]") {
  const std::string head = "shows = \"s\"\ntier = \"fast\"\nlabel = \"validation\"\nensemble_members = 3\n";
  const std::string tail =
      "run = [[\"true\"]]\n[[compare]]\nresult = \"r.csv\"\nreference = \"reference/x.csv\"\n"
      "key = \"k\"\ngate = true\ncolumns = [{ name = \"v\", rel = 0, abs = 1 }]\n";
  const CaseSpec c = parse_case_spec_text(
      head + "ensemble_exclude = [{ seed = 102, reason = \"does not settle\" }, 105]\n" + tail,
      "cases/c/case.toml", "c");
  CHECK(c.ensemble_exclude == std::vector<std::int64_t>{102, 105});
  CHECK(exclusions_text(c) == "102 (does not settle); 105 (no reason given in case.toml)");
  CHECK(ensemble_seeds(c) == std::vector<std::int64_t>{101, 103, 104});
  CHECK_THROWS_WITH(
      parse_case_spec_text(head + "ensemble_exclude = [{ seed = 102 }]\n" + tail, "cases/c/case.toml", "c"),
      Contains("ensemble_exclude") && Contains("reason"));
  CHECK_THROWS_WITH(
      parse_case_spec_text(head + "ensemble_exclude = [{ seed = 102, reason = \"x\", why = 1 }]\n" + tail,
                           "cases/c/case.toml", "c"),
      Contains("ensemble_exclude"));
}

TEST_CASE("ensemble: a stored member is read back cell for cell, and a rerun must equal it",
          "[verification][ensemble]") {
  const std::vector<CsvTable> m{table("s,v,name\n1,0.10000000000000001,a\n2,3,a\n"),
                                table("s,v,name\n1,2,b\n2,4,b\n"), table("s,v,name\n1,5,c\n2,6,c\n")};
  const CsvTable all = parse_csv(to_csv_text(ensemble_members_table(m, {101, 102, 103})), "x.members.csv");
  CHECK(member_seeds(all) == std::vector<std::int64_t>{101, 102, 103});
  const CsvTable back = member_of(all, 101);
  CHECK(back.columns == m[0].columns);
  CHECK(back.rows == m[0].rows); // the cells as written, not reformatted numbers
  CHECK(first_difference(back, m[0]).empty());
  CHECK(first_difference(member_of(all, 102), m[0]) == "row 1, v: 2 stored, 0.10000000000000001 now");
  CHECK(first_difference(back, table("s,v\n1,1\n2,3\n")) == "the columns differ");
  CHECK(member_of(all, 104).rows.empty());
  CHECK_THROWS_WITH(member_of(m[0], 101), Contains("seed"));
}
