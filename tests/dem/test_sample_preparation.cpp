// The one-call sample preparation: expansion, size restoration, consolidation, working friction.
#include "core/errors.hpp"
#include "dem/sample_preparation.hpp"
#include "io/snapshot.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <unistd.h>

using namespace wetdem::dem;

namespace {
// 200 spheres, expansion to 10 kPa at the generation angle, one consolidation to 20 kPa, working 30 deg.
SamplePreparation two_stage_plan() {
  SamplePreparation plan;
  plan.packing.count = 200;
  plan.packing.seed = 7;
  plan.law.friction_angle = 30.0 * std::numbers::pi / 180.0;
  plan.consolidation = {20e3};
  return plan;
}
} // namespace

TEST_CASE("prepare_sample: 10 kPa expansion at 0.5 deg, sizes restored, 20 kPa, working 30 deg",
          "[dem][sample]") {
  SamplePreparation plan = two_stage_plan();
  const auto psd = SizeDistribution::beta(1.6e-4, 2.4e-4, 1.0, 1.0);
  std::vector<std::string> lines;
  const PreparedSample s = prepare_sample(psd, plan, [&](const std::string& l) { lines.push_back(l); });
  CHECK(lines.size() == 2);
  CHECK(s.expansion.converged);
  CHECK(s.expansion.mean_stress == Approx(10e3).epsilon(1e-2)); // the criterion's 1 %
  REQUIRE(s.consolidations.size() == 1);
  for (int k = 0; k < 3; ++k)
    CHECK(s.sim->stats().stress(k, k) == Approx(20e3).epsilon(1e-2));
  CHECK(s.radius_factor > 1.0);
  CHECK(s.sim->law().friction_angle == plan.law.friction_angle);
  // Sizes back at the sampled ones: d50 and Cu of the packing agree with the target within the sampling
  // error of 200 spheres (Kolmogorov bound 2.5 / sqrt(N_eff) ~ 0.2 in mass fraction, ~8 % in d50 for a
  // uniform-by-mass PSD over dmax/dmin = 1.5).
  CHECK(s.sampled.d50 == Approx(s.target.d50).epsilon(0.08));
  CHECK(s.sampled.cu == Approx(s.target.cu).epsilon(0.05));
  CHECK(s.sim->particles().max_radius() <= 0.5 * psd.dmax() * (1 + 1e-12));
}

TEST_CASE("resume_preparation from a checkpoint in either stage gives the uninterrupted sample bit for bit",
          "[dem][sample][restart]") {
  SamplePreparation plan = two_stage_plan();
  const auto psd = SizeDistribution::beta(1.6e-4, 2.4e-4, 1.0, 1.0);
  // One file per process: the GCC and Clang trees' test runs may run at once.
  const auto file = std::filesystem::temp_directory_path() /
                    ("wetdem-test-preparation-checkpoint-" + std::to_string(::getpid()) + ".h5");
  for (const int stage : {0, 1}) {
    // Reference: the uninterrupted preparation, its checkpoint at the 4th check of `stage` kept (a snapshot
    // file, as `wetdem run` writes it).
    PreparationCheckpoint kept;
    int seen = 0;
    plan.checkpoint = [&](const Simulation& sim, const PreparationCheckpoint& at) {
      if (at.stage != stage || ++seen != 4) return;
      wetdem::io::write_snapshot(file, sim, {"test", ""});
      kept = at;
    };
    const PreparedSample whole = prepare_sample(psd, plan);
    REQUIRE(seen >= 4);
    CHECK(kept.stage_so_far.steps == 4 * plan.criterion.check_every);
    plan.checkpoint = {};
    const PreparedSample resumed = resume_preparation(
        std::make_unique<Simulation>(wetdem::io::restart(wetdem::io::read_snapshot(file))), kept, psd, plan);
    CHECK(resumed.expansion.steps == whole.expansion.steps);
    CHECK(resumed.expansion.porosity == whole.expansion.porosity);
    REQUIRE(resumed.consolidations.size() == 1);
    CHECK(resumed.consolidations[0].steps == whole.consolidations[0].steps);
    CHECK(resumed.consolidations[0].mean_stress == whole.consolidations[0].mean_stress);
    CHECK(resumed.radius_factor == whole.radius_factor);
    const Packing a = whole.sim->packing_by_id(), b = resumed.sim->packing_by_id();
    REQUIRE(a.particles.size() == b.particles.size());
    bool same = a.cell.lengths() == b.cell.lengths();
    for (std::size_t k = 0; k < a.particles.size(); ++k)
      same = same && a.particles.position[k] == b.particles.position[k] &&
             a.particles.radius[k] == b.particles.radius[k] &&
             a.particles.velocity[k] == b.particles.velocity[k];
    CHECK(same);
    CHECK(resumed.sim->law().friction_angle == plan.law.friction_angle);
  }
  std::filesystem::remove(file);
}

TEST_CASE("resume_preparation refuses a checkpoint of a stage the plan does not have",
          "[dem][sample][restart]") {
  SamplePreparation plan;
  plan.packing.count = 20;
  PreparationCheckpoint at;
  at.stage = 2; // the plan has the expansion and no consolidation
  at.finished.resize(2);
  at.first_radius = 1e-4;
  auto sim = std::make_unique<Simulation>(
      random_loose_packing(SizeDistribution::beta(1e-4, 2e-4, 1, 1), plan.packing), plan.law);
  CHECK_THROWS_AS(resume_preparation(std::move(sim), at, SizeDistribution::beta(1e-4, 2e-4, 1, 1), plan),
                  wetdem::InputError);
}
