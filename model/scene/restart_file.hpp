#pragma once
// A run's restart file <scene>.restart.h5 (docs/faults.md): an io/snapshot.hpp file with a group /restart
// saying where the run stands, written atomically, so a kill leaves the last one whole. Two phases:
//   preparation (/restart@phase = "preparation"): the simulation inside a stage of the sample preparation at
//     a check that did not hold, with @stage, @stage_steps, @min_unbalanced_force, @first_radius,
//     @radius_factor and the finished stages (dataset finished, one row per stage: converged, steps, mean
//     stress, porosity, coordination, unbalanced force);
//   suction test (no @phase): the packing before the test, or on a relaxed skeleton the whole simulation
//     after a step, with @steps_done and @max_me; or within the relaxation of step steps_done (a checkpoint:
//     @relax_steps > 0 and @relax_min_unbalanced_force, how far that relaxation ran).
#include "dem/sample_preparation.hpp"
#include "io/snapshot.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>

namespace wetdem::scene {

struct RestartState {
  io::Snapshot snapshot;
  std::optional<dem::PreparationCheckpoint> preparation; // set: a preparation's checkpoint
  std::size_t steps_done = 0;                            // suction test: the finished steps
  double max_me = 0.0;
  dem::RelaxResult within; // steps > 0: within the relaxation of the next step, that far
};

// Suction test: the packing (`sim` null) or the simulation after `steps_done` steps, or (`within`) inside
// the next step's relaxation.
void write_restart(const std::filesystem::path& file, const Scene& s, const dem::Packing* packing,
                   const dem::Simulation* sim, std::size_t steps_done, double max_me,
                   const dem::RelaxResult* within = nullptr);
// Preparation: the simulation at checkpoint `at`.
void write_preparation_restart(const std::filesystem::path& file, const Scene& s, const dem::Simulation& sim,
                               const dem::PreparationCheckpoint& at);
// InputError when the file is missing, was written for another scene text, or its /restart is damaged.
RestartState read_restart(const std::filesystem::path& file, const Scene& s);

} // namespace wetdem::scene
