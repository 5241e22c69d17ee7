#pragma once
// HDF5 snapshots of a DEM state and restart from them. File layout (format "wetdem-snapshot-1"):
//   /                 attributes format, wetdem_version, scene_name, scene_text (the scene file)
//   /cell             lengths (3), strain_rate (3), origin (3); attribute boundary = "periodic" | "walls"
//                     (absent in older files: periodic)
//   /particles        position, velocity, angular_velocity (N x 3), radius (N), fixed (N, uint8); attr
//   density /contact_law      attributes contact_modulus, stiffness_ratio, friction_angle (rad) /dynamics
//   (only for a simulation) attributes time, dt, steps, rebuilds, skin, damping,
//                     timestep_safety, servo_mode/target/gain/max_strain_per_step, range,
//                     spatial_order (string, only when not "none"), density_scaling (1, only when on);
//                     reference_position (N x 3), reference_radius (N), reference_lengths (3)
//   /contacts         (only for a simulation) the Verlet pair list: ij (M x 2), shift (M x 3) (int64),
//                     shear_force (M x 3, N, force on j; zero when not touching)
//   /walls            (simulation in a box only) the sphere-wall list: contacts (K x 2 int64: particle, wall
//                     0..5), shear_force (K x 3, N, on the particle); /dynamics/reference_origin (3)
// Every per-particle dataset and every particle index is by original id (dem::Simulation::packing_by_id()),
// whatever the simulation's memory order. Written through io::AtomicFile (temporary + rename): a crash never
// leaves a half-written file. A caller (e.g. the suction test) can add its own groups through `extra` before
// the rename.
#include "dem/simulation.hpp"
#include "io/hdf5_writer.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace wetdem::io {

struct SnapshotInfo {
  std::string scene_name;
  std::string scene_text;
};

using SnapshotExtra = std::function<void(Hdf5Writer& file)>;

// Packing only (no dynamics: a scene without mechanics).
void write_packing_snapshot(const std::filesystem::path& path, const dem::Packing& packing,
                            const dem::ContactLaw& law, const SnapshotInfo& info,
                            const SnapshotExtra& extra = {});
// Complete restartable state of a simulation.
void write_snapshot(const std::filesystem::path& path, const dem::Simulation& sim, const SnapshotInfo& info,
                    const SnapshotExtra& extra = {});

struct Snapshot {
  dem::Packing packing;
  dem::ContactLaw law;
  SnapshotInfo info;
  std::string version;
  struct Dynamics {
    dem::PairState state;
    dem::IntegrationParams params;
    dem::StressServo servo;
    double time = 0.0, dt = 0.0;
    std::int64_t steps = 0, rebuilds = 0;
  };
  std::optional<Dynamics> dynamics;
};

// Throws InputError if the file is missing, not HDF5 or not a wetdem snapshot.
Snapshot read_snapshot(const std::filesystem::path& path);
// A simulation that continues exactly (bitwise) where the saved one stopped. Throws InputError for a
// packing-only snapshot.
dem::Simulation restart(const Snapshot& snap);

} // namespace wetdem::io
