#pragma once
// Runs a scene: builds what it declares (packing, bridges, the suction-controlled test) and writes its
// output.
#include "capillary/water_state.hpp"
#include "dem/packing.hpp"
#include "scene/progress.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace wetdem::scene {

struct RunOptions {
  std::filesystem::path out_dir = ".";
  bool vtk = false;                                 // also per-step VTKHDF (or the scene's [output] vtk)
  std::function<void(const std::string&)> progress; // one line per suction step on long runs
  // Progress within the long phases (scene/progress.hpp: radius expansion, consolidations, each relaxed
  // step), at most once per status_interval seconds; none: no report and no clock read.
  StatusSink status;
  double status_interval = 2.0;
  // Continue the run a kill interrupted in out_dir, from its restart file <scene>.restart.h5 (below).
  bool resume = false;
  // Called with the number of finished suction steps (kept on disk) as the run proceeds.
  std::function<void(std::size_t done, std::size_t steps)> steps_done;
  // A random packing's preparation and each relaxation of a relaxed skeleton write a checkpoint to the
  // restart file at most this often (seconds of wall time; 0: at every check of a relaxation that did not
  // hold), and tell `checkpoint_written` what is kept ("the preparation's checkpoint (radius expansion,
  // step 12000) is").
  double checkpoint_interval = 60.0;
  std::function<void(const std::string& kept)> checkpoint_written;
};

// A run survives a kill (docs/faults.md). A random packing's preparation writes checkpoints (the simulation
// within its stage, every checkpoint_interval seconds) to <scene>.restart.h5; after each finished suction
// step the curve files <scene>.csv and <scene>.h5 are rewritten atomically with the steps done so far, and
// <scene>.restart.h5 holds what the next step needs (the packing before the test; on a relaxed skeleton the
// whole simulation after the step, with the steps done and MaxMe). `resume` continues from it
// (scene/restart_file.hpp); the final files equal an uninterrupted run's byte for byte, and the restart file
// is removed when the run completes.
std::filesystem::path restart_file(const std::filesystem::path& out_dir, const Scene& scene);

struct RunSummary {
  std::size_t particles = 0;
  double porosity = 0.0;
  std::vector<capillary::SuctionRecord> records; // empty without [suction_test]
  std::vector<std::filesystem::path> written;
  dem::Packing packing; // at the end: after the last suction step, or the prepared sample
  // Wall-clock seconds per phase (machine-dependent: reported, never part of the results): building the
  // packing (lattice, radius expansion or snapshot read) and the suction test (bridge law set-up included).
  double packing_seconds = 0.0;
  double suction_test_seconds = 0.0;
};

RunSummary run_scene(const Scene& scene, const RunOptions& options);

} // namespace wetdem::scene
