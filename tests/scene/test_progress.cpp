// Progress reports (scene/progress.hpp): the phases report their step, criterion and ETA, and a run is the
// same bit for bit with reports at every check as without any.
#include "scene/parse.hpp"
#include "scene/progress.hpp"
#include "scene/scene_runner.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <unistd.h>

using namespace wetdem;
using Catch::Contains;

namespace {
// 60 spheres: radius expansion, one consolidation, then a relaxed skeleton at two suctions (a few seconds);
// the scene of the CLI's progress test too.
const std::filesystem::path relaxed_scene =
    std::filesystem::path(WETDEM_SOURCE_DIR) / "tests" / "scene" / "progress-relaxed.toml";

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
} // namespace

TEST_CASE("progress reports at every check leave the run bitwise unchanged", "[scene][progress]") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("wetdem_test_progress_" + std::to_string(::getpid()));
  const scene::Scene s = scene::load_scene(relaxed_scene);
  scene::RunOptions quiet;
  quiet.out_dir = dir / "quiet";
  const scene::RunSummary a = scene::run_scene(s, quiet);
  scene::RunOptions loud;
  loud.out_dir = dir / "loud";
  std::vector<scene::ProgressStatus> reports;
  std::vector<std::string> lines;
  loud.progress = [&](const std::string& l) { lines.push_back(l); };
  loud.status = [&](const scene::ProgressStatus& st) { reports.push_back(st); };
  loud.status_interval = 0.0; // a report at every check (every 50 steps)
  const scene::RunSummary b = scene::run_scene(s, loud);

  REQUIRE(a.records.size() == 2);
  REQUIRE(b.records.size() == a.records.size());
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    CHECK(same_bits(b.records[k].saturation, a.records[k].saturation));
    CHECK(same_bits(b.records[k].suction_stress, a.records[k].suction_stress));
    CHECK(same_bits(b.records[k].porosity, a.records[k].porosity));
    CHECK(same_bits(b.records[k].unbalanced_force, a.records[k].unbalanced_force));
    CHECK(b.records[k].relaxation_steps == a.records[k].relaxation_steps);
  }
  REQUIRE(b.packing.particles.size() == a.packing.particles.size());
  for (std::size_t i = 0; i < a.packing.particles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      CHECK(same_bits(b.packing.particles.position[i][c], a.packing.particles.position[i][c]));

  // Every long phase reported, each with its criterion against the target and a step within max_steps.
  const auto reported = [&](const std::string& phase) {
    return std::any_of(reports.begin(), reports.end(),
                       [&](const scene::ProgressStatus& r) { return r.phase.rfind(phase, 0) == 0; });
  };
  CHECK(reported("radius expansion"));
  CHECK(reported("consolidation 1/1 (20 kPa)"));
  CHECK(reported("relaxation 1/2 (2 kPa)"));
  for (const scene::ProgressStatus& r : reports) {
    CHECK(r.step > 0);
    CHECK(r.step <= r.max_steps);
    CHECK(r.target > 0.0);
    CHECK((r.fraction >= 0.0 && r.fraction <= 1.0));
    CHECK((std::isnan(r.eta_seconds) || r.eta_seconds >= 0.0));
  }
  CHECK(std::any_of(lines.begin(), lines.end(),
                    [](const std::string& l) { return l.rfind("generation:", 0) == 0; }));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a status line names the phase, the step, the criterion against its target and the ETA",
          "[scene][progress]") {
  scene::ProgressStatus s;
  s.phase = "radius expansion";
  s.step = 12350;
  s.max_steps = 2000000;
  s.criterion = "unbalanced force";
  s.value = 3.2e-2;
  s.target = 1e-2;
  CHECK(scene::status_line(s) ==
        "radius expansion: step 12350/2000000, unbalanced force 0.032 -> 0.01, ETA unknown (no trend)");
  s.max_steps_seconds = 7300;
  CHECK_THAT(scene::status_line(s), Contains("ETA unknown (no trend; max_steps in 2 h 02 min)"));
  s.eta_seconds = 41.2;
  CHECK_THAT(scene::status_line(s), Contains("ETA 41 s") && !Contains("max_steps"));
  s.eta_seconds = 130;
  s.eta_is_max_steps = true;
  CHECK_THAT(scene::status_line(s), Contains("ETA 2 min 10 s (reaches max_steps first)"));
}

TEST_CASE("the ETA follows the criterion's log-rate of decrease, unknown without a trend",
          "[scene][progress]") {
  // A criterion falling as exp(-k steps): ln(ratio) is linear in the step, so the fit is exact and the
  // steps left are ln(ratio_now) / k; with interval 0 every check reports. Steps per second are measured,
  // so only the step count is checked: eta * rate.
  dem::EquilibriumCriterion c;
  std::vector<scene::ProgressStatus> got;
  scene::RelaxProgressReporter rep("test", 0.0, [&](const scene::ProgressStatus& s) { got.push_back(s); });
  const double k = 1e-3, u0 = 1.0;
  for (int step = 50; step <= 1000; step += 50) {
    dem::RelaxProgress p{step, 1000000, u0 * std::exp(-k * step), 0.0, 0.0, false, &c};
    rep(p);
    usleep(1000);
  }
  REQUIRE(!got.empty());
  const scene::ProgressStatus& last = got.back();
  REQUIRE(!std::isnan(last.eta_seconds));
  CHECK(last.criterion == "unbalanced force");
  // steps left: ln(u(1000) / 1e-2) / k = (ln(100) - 1) / 1e-3 = 3605.2; the fraction is step / (step + left)
  CHECK(last.fraction == Approx(1000.0 / (1000.0 + (std::log(100.0) - 1.0) / k)).epsilon(1e-9));
  // a flat criterion: no trend
  scene::RelaxProgressReporter flat("flat", 0.0, [&](const scene::ProgressStatus& s) { got.push_back(s); });
  for (int step = 50; step <= 1000; step += 50) {
    dem::RelaxProgress p{step, 1000000, 0.05 * (1.0 + 0.1 * ((step / 50) % 2)), 0.0, 0.0, false, &c};
    flat(p);
  }
  CHECK(std::isnan(got.back().eta_seconds));
}
