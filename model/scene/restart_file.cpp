#include "scene/restart_file.hpp"

#include "core/errors.hpp"
#include "io/hdf5_reader.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <string>
#include <vector>

namespace wetdem::scene {

namespace {
constexpr const char* preparation_phase = "preparation";
constexpr std::uint64_t finished_columns = 6; // converged, steps, mean stress, porosity, coordination, Fu

void write_integer(io::Hdf5Writer& w, const char* name, std::int64_t v) {
  w.attribute("/restart", name, std::span<const std::int64_t>(&v, 1));
}

std::int64_t read_integer(const io::Hdf5Reader& h5, const std::filesystem::path& file, const char* name,
                          std::int64_t lo) {
  const auto v = h5.attribute_integers("/restart", name);
  if (v.size() != 1 || v[0] < lo) throw InputError(file.string() + ": /restart@" + name + " is damaged");
  return v[0];
}

dem::PreparationCheckpoint read_preparation(const io::Hdf5Reader& h5, const std::filesystem::path& file) {
  dem::PreparationCheckpoint at;
  at.stage = static_cast<int>(read_integer(h5, file, "stage", 0));
  at.stage_so_far.steps = read_integer(h5, file, "stage_steps", 0);
  at.stage_so_far.min_unbalanced_force = h5.attribute_double("/restart", "min_unbalanced_force");
  at.first_radius = h5.attribute_double("/restart", "first_radius");
  at.radius_factor = h5.attribute_double("/restart", "radius_factor");
  std::vector<std::uint64_t> dims;
  const std::vector<double> rows = h5.doubles("/restart/finished", dims);
  if (dims.size() != 2 || dims[1] != finished_columns || dims[0] != static_cast<std::uint64_t>(at.stage))
    throw InputError(file.string() + ": /restart/finished must hold one row of " +
                     std::to_string(finished_columns) + " values per finished stage (" +
                     std::to_string(at.stage) + ")");
  for (std::size_t k = 0; k < dims[0]; ++k) {
    const double* v = &rows[k * finished_columns];
    at.finished.push_back({v[0] != 0.0, static_cast<std::int64_t>(v[1]), v[2], v[3], v[4], v[5]});
  }
  return at;
}
} // namespace

void write_restart(const std::filesystem::path& file, const Scene& s, const dem::Packing* packing,
                   const dem::Simulation* sim, std::size_t steps_done, double max_me,
                   const dem::RelaxResult* within) {
  const io::SnapshotExtra extra = [&](io::Hdf5Writer& w) {
    w.group("/restart");
    write_integer(w, "steps_done", static_cast<std::int64_t>(steps_done));
    w.attribute("/restart", "max_me", max_me);
    if (within) {
      write_integer(w, "relax_steps", within->steps);
      w.attribute("/restart", "relax_min_unbalanced_force", within->min_unbalanced_force);
    }
  };
  const io::SnapshotInfo info{s.name, s.text};
  if (sim) {
    io::write_snapshot(file, *sim, info, extra);
  } else {
    const ContactSpec c = s.contact.value_or(ContactSpec{50e6, 0.4, 30.0 * std::numbers::pi / 180.0});
    io::write_packing_snapshot(file, *packing, {c.modulus, c.stiffness_ratio, c.friction_angle}, info, extra);
  }
}

void write_preparation_restart(const std::filesystem::path& file, const Scene& s, const dem::Simulation& sim,
                               const dem::PreparationCheckpoint& at) {
  const io::SnapshotExtra extra = [&](io::Hdf5Writer& w) {
    w.group("/restart");
    w.attribute("/restart", "phase", std::string(preparation_phase));
    write_integer(w, "stage", at.stage);
    write_integer(w, "stage_steps", at.stage_so_far.steps);
    w.attribute("/restart", "min_unbalanced_force", at.stage_so_far.min_unbalanced_force);
    w.attribute("/restart", "first_radius", at.first_radius);
    w.attribute("/restart", "radius_factor", at.radius_factor);
    std::vector<double> rows;
    for (const dem::PreparationResult& r : at.finished)
      rows.insert(rows.end(), {r.converged ? 1.0 : 0.0, static_cast<double>(r.steps), r.mean_stress,
                               r.porosity, r.coordination, r.unbalanced_force});
    w.dataset("/restart/finished", rows, {at.finished.size(), finished_columns});
  };
  io::write_snapshot(file, sim, {s.name, s.text}, extra);
}

RestartState read_restart(const std::filesystem::path& file, const Scene& s) {
  if (!std::filesystem::exists(file))
    throw InputError("--resume: no restart file " + file.string() +
                     " (nothing to resume there: the run completed, or stopped before its first checkpoint)");
  RestartState r;
  r.snapshot = io::read_snapshot(file);
  if (r.snapshot.info.scene_text != s.text)
    throw InputError("--resume: " + file.string() + " was written by a run of another scene text than " +
                     s.file + " (resume with the scene file the run started from)");
  const io::Hdf5Reader h5(file);
  if (h5.has_attribute("/restart", "phase")) {
    const std::string phase = h5.attribute_string("/restart", "phase");
    if (phase != preparation_phase)
      throw InputError(file.string() + ": /restart@phase '" + phase + "': allowed is '" + preparation_phase +
                       "' (or none: a suction test)");
    if (!r.snapshot.dynamics)
      throw InputError(file.string() + ": a preparation's restart file must hold a simulation (/dynamics)");
    r.preparation = read_preparation(h5, file);
    return r;
  }
  r.steps_done = static_cast<std::size_t>(read_integer(h5, file, "steps_done", 0));
  r.max_me = h5.attribute_double("/restart", "max_me");
  if (h5.has_attribute("/restart", "relax_steps")) {
    if (!r.snapshot.dynamics)
      throw InputError(file.string() +
                       ": a checkpoint within a relaxation must hold a simulation (/dynamics)");
    r.within.steps = read_integer(h5, file, "relax_steps", 1);
    r.within.min_unbalanced_force = h5.attribute_double("/restart", "relax_min_unbalanced_force");
  }
  return r;
}

} // namespace wetdem::scene
