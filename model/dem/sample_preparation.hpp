#pragma once
// The whole preparation of a random sample (Wang & Li 2015 section 4) in one call, for scene runners:
//   loose random packing from the PSD (seeded) -> radius expansion to the confining stress at the generation
//   friction angle -> optional scaling back to the sampled diameters (exact similarity for eq. (1)) ->
//   consolidations to further stresses -> the working friction angle.
#include "dem/packing_random.hpp"
#include "dem/preparation.hpp"
#include "dem/psd.hpp"
#include "dem/simulation.hpp"

#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace wetdem::dem {

// Where a preparation stands at a checkpoint: the stage (0 the radius expansion, k >= 1 consolidation k), the
// steps that stage's relaxation ran and its smallest unbalanced force so far, and the radius of the particle
// of original id 0 before the expansion (the expansion's radius factor is measured against it).
struct PreparationCheckpoint {
  int stage = 0;
  RelaxResult stage_so_far; // steps, min_unbalanced_force
  double first_radius = 0.0;
  double radius_factor = 1.0; // the expansion's common radius growth, once it finished (stage >= 1)
  // The stages before `stage` as they ended (the expansion, then consolidations; for the progress lines).
  std::vector<PreparationResult> finished;
};

struct SamplePreparation {
  RandomPackingSpec packing; // count, initial solid fraction, seed, density
  ContactLaw law;            // working law (its friction angle is applied at the end)
  IntegrationParams integration;
  double confining_stress = 10e3; // Pa, radius expansion target (paper: 10 kPa)
  double generation_friction_angle = 0.5 * std::numbers::pi / 180.0; // rad (paper: 0.5-30 deg)
  bool restore_sizes = true;         // scale the expanded packing back to the sampled diameters
  std::vector<double> consolidation; // Pa, applied in order after the expansion (cell servo)
  EquilibriumCriterion criterion;
  std::int64_t max_steps = 2000000; // per stage
  // Progress (optional): the observer of each stage's relaxation ("radius expansion", "consolidation 1/2
  // (100 kPa)"); it only reads, the sample is the same bit for bit with or without it.
  std::function<RelaxObserver(const std::string& stage)> observe_stage;
  // Checkpoints (optional): called at the checks of each stage's relaxation that did not hold, with the
  // simulation and where the preparation stands (what resume_preparation() continues from). It only reads.
  std::function<void(const Simulation&, const PreparationCheckpoint&)> checkpoint;
};

struct PreparedSample {
  std::unique_ptr<Simulation> sim; // at equilibrium at the last stress, working friction angle set
  PreparationResult expansion;     // state at the end of the radius expansion
  std::vector<PreparationResult> consolidations;
  double radius_factor = 1.0; // common radius growth of the expansion
  Gradation sampled;          // of the final packing
  Gradation target;           // of the PSD
};

// Throws InputError on invalid input and CheckFailure when a stage does not reach equilibrium in max_steps.
// `progress` (optional) receives one line per stage.
PreparedSample prepare_sample(const SizeDistribution& psd, const SamplePreparation& plan,
                              const std::function<void(const std::string&)>& progress = {});
// The same preparation continued from a checkpoint: `sim` the simulation restored from it (io::restart),
// `at` where it stood. The sample is bitwise the one prepare_sample() gives without the interruption.
PreparedSample resume_preparation(std::unique_ptr<Simulation> sim, const PreparationCheckpoint& at,
                                  const SizeDistribution& psd, const SamplePreparation& plan,
                                  const std::function<void(const std::string&)>& progress = {});

// A stage's name in progress lines and messages: "radius expansion" (stage 0), "consolidation 1/2 (100 kPa)".
std::string preparation_stage_name(const SamplePreparation& plan, int stage);

// Gradation (d10, d50, d60, Cu) of the spheres of a packing.
Gradation packing_gradation(const Particles& p);

} // namespace wetdem::dem
