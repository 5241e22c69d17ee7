// outcome.json through the typed mapping (runner.hpp): every field round-trips (NaN as null), every status
// name maps to its status, and a status the harness does not know is refused naming the file, never read as
// another status.
#include "core/errors.hpp"
#include "runner.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

using namespace wetdem::verification;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
CaseOutcome sample_outcome() {
  CaseOutcome o;
  o.name = "c";
  o.run = {false, "command 1 failed", 1.5};
  o.error = "no result file";
  ComparisonRow r;
  r.case_name = "c";
  r.quantity = "saturation @ suction_Pa=1000 in r.csv";
  r.result = "r.csv";
  r.column = "saturation";
  r.key = "1000";
  r.value = std::nan(""); // a missing result row
  r.reference = 0.5;
  r.source = "reference/r.csv (paper)";
  r.deviation = std::nan("");
  r.tolerance = 1e-3;
  r.within = false;
  r.gate = true;
  r.status = Status::fail;
  r.note = "no result row for this key";
  r.reference_kind = ReferenceKind::data;
  r.reference_in_band = false;
  o.rows = {r};
  o.figures = {{"f", "Fig. 1", "figures/f.png", "figures/f.svg", "figures/f.gp", ""}};
  return o;
}
} // namespace

TEST_CASE("outcome json: every field round-trips, NaN as null", "[verification][runner]") {
  const CaseOutcome o = sample_outcome();
  const nlohmann::json j = o;
  CHECK(j.at("rows").at(0).at("value").is_null());
  CHECK(j.at("rows").at(0).at("status") == "fail");
  CHECK(j.at("failed") == true);
  const CaseOutcome back = j.get<CaseOutcome>();
  CHECK(back.name == o.name);
  CHECK(back.run.ok == o.run.ok);
  CHECK(back.run.error == o.run.error);
  CHECK(back.run.seconds == o.run.seconds);
  CHECK(back.error == o.error);
  REQUIRE(back.rows.size() == 1);
  const ComparisonRow& r = back.rows[0];
  CHECK(std::isnan(r.value));
  CHECK(std::isnan(r.deviation));
  CHECK(r.reference == 0.5);
  CHECK(r.tolerance == 1e-3);
  CHECK(r.quantity == o.rows[0].quantity);
  CHECK(r.note == o.rows[0].note);
  CHECK(r.status == Status::fail);
  CHECK(r.gate);
  CHECK_FALSE(r.within);
  REQUIRE(back.figures.size() == 1);
  CHECK(back.figures[0].png == "figures/f.png");
  CHECK(back.figures[0].svg == "figures/f.svg");
  CHECK(r.reference_kind == ReferenceKind::data);
  CHECK(r.reference_in_band == std::optional<bool>(false));
  CHECK(nlohmann::json(back) == j); // and written again, the same JSON
}

TEST_CASE("outcome json: the status names, and an unknown status is refused", "[verification][runner]") {
  for (const auto& [status, name] : status_names.rows) {
    CHECK(nlohmann::json(status) == std::string(name));
    CHECK(nlohmann::json(std::string(name)).get<Status>() == status);
  }
  CHECK_THROWS_WITH(nlohmann::json("passed").get<Status>(),
                    Contains("status 'passed': allowed are pass, fail, reported, skipped"));

  // Through the file: the error names it, and says the step to run again.
  const fs::path root = fs::temp_directory_path() / ("wetdem-test-outcome-" + std::to_string(getpid()));
  fs::remove_all(root);
  const RunContext ctx{root.string(), (root / "out").string(), "wetdem"};
  fs::create_directories(case_out_dir(ctx, "c"));
  write_outcome(ctx, sample_outcome());
  CHECK(read_outcome(ctx, "c").rows.at(0).status == Status::fail);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(fs::path(case_out_dir(ctx, "c")) / "outcome.json"));
  j["rows"][0]["status"] = "passed";
  std::ofstream(fs::path(case_out_dir(ctx, "c")) / "outcome.json") << j.dump(2);
  CHECK_THROWS_AS(read_outcome(ctx, "c"), wetdem::InputError);
  CHECK_THROWS_WITH(read_outcome(ctx, "c"), Contains("outcome.json: damaged case outcome") &&
                                                Contains("status 'passed': allowed are pass, fail"));
  fs::remove_all(root);
}
