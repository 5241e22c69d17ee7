#include "io/snapshot.hpp"

#include "core/errors.hpp"
#include "core/number_text.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_reader.hpp"

#include <cmath>
#include <cstdio>

namespace wetdem::io {

namespace {
constexpr const char* format = "wetdem-snapshot-1";
using Dims = std::vector<std::uint64_t>;

void write_vec3s(Hdf5Writer& w, const std::string& path, const std::vector<dem::Vec3>& v) {
  std::vector<double> flat(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k)
      flat[3 * i + k] = v[i][k];
  w.dataset(path, flat, {v.size(), 3});
}

void write_vec3(Hdf5Writer& w, const std::string& path, const dem::Vec3& v) {
  w.dataset(path, std::span<const double>(v.data(), 3), {3});
}

void write_integer(Hdf5Writer& w, const std::string& object, const std::string& name, std::int64_t v) {
  w.attribute(object, name, std::span<const std::int64_t>(&v, 1));
}

std::vector<dem::Vec3> read_vec3s(const Hdf5Reader& r, const std::string& path, std::size_t rows) {
  Dims dims;
  const auto flat = r.doubles(path, dims);
  if (dims != Dims{rows, 3}) throw InputError("snapshot: dataset " + path + " has the wrong shape");
  std::vector<dem::Vec3> v(rows);
  for (std::size_t i = 0; i < rows; ++i)
    v[i] = dem::Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return v;
}

dem::Vec3 read_vec3(const Hdf5Reader& r, const std::string& path) {
  Dims dims;
  const auto d = r.doubles(path, dims);
  if (dims != Dims{3}) throw InputError("snapshot: dataset " + path + " has the wrong shape");
  return dem::Vec3(d[0], d[1], d[2]);
}

std::int64_t read_integer(const Hdf5Reader& r, const std::string& object, const std::string& name) {
  const auto v = r.attribute_integers(object, name);
  if (v.size() != 1) throw InputError("snapshot: attribute " + object + "@" + name + " is not one integer");
  return v[0];
}

void write_common(Hdf5Writer& w, const dem::Packing& pk, const dem::ContactLaw& law,
                  const SnapshotInfo& info) {
  w.attribute("/", "format", std::string(format));
  w.attribute("/", "wetdem_version", std::string(version_string));
  w.attribute("/", "scene_name", info.scene_name);
  w.attribute("/", "scene_text", info.scene_text);
  w.group("/cell");
  w.attribute("/cell", "boundary", std::string(dem::to_string(pk.cell.boundary())));
  write_vec3(w, "/cell/lengths", pk.cell.lengths());
  write_vec3(w, "/cell/strain_rate", pk.cell.strain_rate());
  write_vec3(w, "/cell/origin", pk.cell.origin());
  const dem::Particles& p = pk.particles;
  w.group("/particles");
  write_vec3s(w, "/particles/position", p.position);
  write_vec3s(w, "/particles/velocity", p.velocity);
  write_vec3s(w, "/particles/angular_velocity", p.angular_velocity);
  w.dataset("/particles/radius", p.radius, {p.size()});
  w.dataset("/particles/fixed", p.fixed, {p.size()});
  w.attribute("/particles", "density", p.density);
  w.group("/contact_law");
  w.attribute("/contact_law", "contact_modulus", law.young);
  w.attribute("/contact_law", "stiffness_ratio", law.stiffness_ratio);
  w.attribute("/contact_law", "friction_angle", law.friction_angle);
}

// st: the pair state by original id (dem::Simulation::pair_state_by_id()).
void write_dynamics(Hdf5Writer& w, const dem::Simulation& sim, const dem::PairState& st) {
  const std::string d = "/dynamics";
  w.group(d);
  w.attribute(d, "time", sim.time());
  w.attribute(d, "dt", sim.timestep());
  write_integer(w, d, "steps", sim.steps_done());
  write_integer(w, d, "rebuilds", sim.rebuilds());
  w.attribute(d, "skin", sim.skin());
  w.attribute(d, "damping", sim.params().damping);
  w.attribute(d, "timestep_safety", sim.params().timestep_safety);
  write_integer(w, d, "servo_mode", static_cast<std::int64_t>(sim.servo().mode));
  w.attribute(d, "servo_target", sim.servo().target);
  w.attribute(d, "servo_gain", sim.servo().gain);
  w.attribute(d, "servo_max_strain_per_step", sim.servo().max_strain_per_step);
  // Written only when not the default, so that files of default runs stay as they were; absent = default.
  if (sim.params().spatial_order != dem::SpatialOrder::none)
    w.attribute(d, "spatial_order", dem::to_string(sim.params().spatial_order));
  if (sim.params().density_scaling) write_integer(w, d, "density_scaling", 1);
  w.attribute(d, "range", st.range);
  write_vec3s(w, d + "/reference_position", st.reference_position);
  w.dataset(d + "/reference_radius", st.reference_radius, {st.reference_radius.size()});
  write_vec3(w, d + "/reference_lengths", st.reference_lengths);
  const std::size_t m = st.pairs.size();
  std::vector<std::int64_t> ij(2 * m), shift(3 * m);
  for (std::size_t k = 0; k < m; ++k) {
    ij[2 * k] = st.pairs[k].i;
    ij[2 * k + 1] = st.pairs[k].j;
    for (int a = 0; a < 3; ++a)
      shift[3 * k + a] = st.pairs[k].shift[a];
  }
  w.group("/contacts");
  w.dataset("/contacts/ij", ij, {m, 2});
  w.dataset("/contacts/shift", shift, {m, 3});
  write_vec3s(w, "/contacts/shear_force", st.shear_force);
  if (sim.cell().periodic()) return;
  write_vec3(w, d + "/reference_origin", st.reference_origin);
  const std::size_t mw = st.wall_contacts.size();
  std::vector<std::int64_t> pw(2 * mw);
  for (std::size_t k = 0; k < mw; ++k) {
    pw[2 * k] = st.wall_contacts[k].particle;
    pw[2 * k + 1] = st.wall_contacts[k].wall;
  }
  w.group("/walls");
  w.dataset("/walls/contacts", pw, {mw, 2});
  write_vec3s(w, "/walls/shear_force", st.wall_shear_force);
}

void read_wall_contacts(const Hdf5Reader& r, dem::PairState& st) {
  Dims dims;
  st.reference_origin = read_vec3(r, "/dynamics/reference_origin");
  const auto pw = r.integers("/walls/contacts", dims);
  const std::size_t mw = pw.size() / 2;
  st.wall_contacts.resize(mw);
  for (std::size_t k = 0; k < mw; ++k) {
    if (pw[2 * k] < 0 || pw[2 * k + 1] < 0 || pw[2 * k + 1] >= dem::wall_count)
      throw InputError("snapshot: /walls/contacts holds a negative particle index or a wall outside 0..5");
    st.wall_contacts[k] = {static_cast<std::uint32_t>(pw[2 * k]), static_cast<std::uint8_t>(pw[2 * k + 1])};
  }
  st.wall_shear_force = read_vec3s(r, "/walls/shear_force", mw);
}

// What a snapshot read back must satisfy before any DEM code sees it (issue #17: NaN or 1e10 m positions
// crashed the neighbour search; a 1 cm sphere in a 0.32 mm cell ran away). Positions lie within one cell
// length of the cell (a periodic state is wrapped at every neighbour-list rebuild, a box holds its
// particles), no sphere is wider than the cell, velocities are finite, flags are 0 or 1.
void validate_packing(const std::filesystem::path& file, const dem::Packing& pk) {
  const auto bad = [&](const std::string& what) {
    throw InputError(file.string() + ": damaged or invalid snapshot: " + what);
  };
  const dem::Vec3& L = pk.cell.lengths();
  const dem::Vec3& o = pk.cell.origin();
  if (!pk.cell.strain_rate().allFinite()) bad("/cell/strain_rate is not finite");
  const dem::Particles& p = pk.particles;
  if (!(std::isfinite(p.density) && p.density > 0.0)) bad("/particles@density must be finite and > 0");
  const double smallest = L.minCoeff();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::string at = " of particle " + std::to_string(i);
    const double r = p.radius[i];
    if (!(std::isnormal(r) && r > 0.0)) bad("radius" + at + " = " + number_text(r) + ", must be > 0");
    if (r > 0.5 * smallest * (1.0 + 1e-9))
      bad("radius" + at + " = " + number_text(r) + " m exceeds half the smallest cell length (" +
          number_text(smallest) + " m)");
    if (!p.position[i].allFinite()) bad("/particles/position" + at + " is not finite");
    for (int k = 0; k < 3; ++k)
      if (p.position[i][k] < o[k] - L[k] || p.position[i][k] > o[k] + 2.0 * L[k])
        bad("/particles/position" + at + " lies outside the cell (more than one cell length beyond it)");
    if (!p.velocity[i].allFinite()) bad("/particles/velocity" + at + " is not finite");
    if (!p.angular_velocity[i].allFinite()) bad("/particles/angular_velocity" + at + " is not finite");
    if (p.fixed[i] > 1) bad("/particles/fixed" + at + " must be 0 or 1");
  }
}

void validate_dynamics(const std::filesystem::path& file, const Snapshot::Dynamics& d, std::size_t n) {
  const auto bad = [&](const std::string& what) {
    throw InputError(file.string() + ": damaged or invalid snapshot: " + what);
  };
  if (!(std::isfinite(d.time) && d.time >= 0.0)) bad("/dynamics@time must be finite and >= 0");
  if (!(std::isfinite(d.dt) && d.dt >= 0.0)) bad("/dynamics@dt must be finite and >= 0");
  if (d.steps < 0 || d.rebuilds < 0) bad("/dynamics@steps and @rebuilds must be >= 0");
  for (double v : {d.params.skin, d.params.damping, d.params.timestep_safety, d.servo.target, d.servo.gain,
                   d.servo.max_strain_per_step, d.state.range})
    if (!std::isfinite(v)) bad("a /dynamics attribute is not finite");
  for (const auto& x : d.state.reference_position)
    if (!x.allFinite()) bad("/dynamics/reference_position is not finite");
  if (d.state.reference_radius.size() != n) bad("/dynamics/reference_radius has the wrong length");
  for (double r : d.state.reference_radius)
    if (!std::isfinite(r)) bad("/dynamics/reference_radius is not finite");
  for (const auto& pair : d.state.pairs)
    if (pair.i >= n || pair.j >= n) bad("/contacts/ij holds a particle index >= the particle count");
  for (const auto& f : d.state.shear_force)
    if (!f.allFinite()) bad("/contacts/shear_force is not finite");
  for (const auto& w : d.state.wall_contacts)
    if (w.particle >= n) bad("/walls/contacts holds a particle index >= the particle count");
  for (const auto& f : d.state.wall_shear_force)
    if (!f.allFinite()) bad("/walls/shear_force is not finite");
}

dem::Packing read_packing(const Hdf5Reader& r) {
  dem::Packing pk;
  // Snapshots written before walls existed have no boundary attribute: periodic.
  const bool walls =
      r.has_attribute("/cell", "boundary") && r.attribute_string("/cell", "boundary") == "walls";
  if (r.has_attribute("/cell", "boundary") && !walls && r.attribute_string("/cell", "boundary") != "periodic")
    throw InputError("snapshot: /cell@boundary must be periodic or walls");
  pk.cell = walls ? dem::PeriodicCell(read_vec3(r, "/cell/lengths"), dem::Boundary::walls,
                                      read_vec3(r, "/cell/origin"))
                  : dem::PeriodicCell(read_vec3(r, "/cell/lengths"));
  pk.cell.set_strain_rate(read_vec3(r, "/cell/strain_rate"));
  Dims dims;
  const auto radius = r.doubles("/particles/radius", dims);
  const std::size_t n = radius.size();
  dem::Particles& p = pk.particles;
  for (double x : radius)
    p.add(dem::Vec3::Zero(), x);
  p.set_density(r.attribute_double("/particles", "density"));
  p.position = read_vec3s(r, "/particles/position", n);
  p.velocity = read_vec3s(r, "/particles/velocity", n);
  p.angular_velocity = read_vec3s(r, "/particles/angular_velocity", n);
  p.fixed = r.bytes("/particles/fixed", dims);
  if (p.fixed.size() != n) throw InputError("snapshot: dataset /particles/fixed has the wrong shape");
  return pk;
}

Snapshot::Dynamics read_dynamics(const Hdf5Reader& r, std::size_t n, bool walls) {
  const std::string d = "/dynamics";
  Snapshot::Dynamics dy;
  dy.time = r.attribute_double(d, "time");
  dy.dt = r.attribute_double(d, "dt");
  dy.steps = read_integer(r, d, "steps");
  dy.rebuilds = read_integer(r, d, "rebuilds");
  dy.params.skin = r.attribute_double(d, "skin");
  dy.params.damping = r.attribute_double(d, "damping");
  dy.params.timestep_safety = r.attribute_double(d, "timestep_safety");
  const auto mode = read_integer(r, d, "servo_mode");
  if (mode < 0 || mode > 2) throw InputError("snapshot: servo_mode out of range");
  dy.servo.mode = static_cast<dem::ServoMode>(mode);
  dy.servo.target = r.attribute_double(d, "servo_target");
  dy.servo.gain = r.attribute_double(d, "servo_gain");
  dy.servo.max_strain_per_step = r.attribute_double(d, "servo_max_strain_per_step");
  if (r.has_attribute(d, "spatial_order")) try {
      dy.params.spatial_order = dem::parse_spatial_order(r.attribute_string(d, "spatial_order"));
    } catch (const InputError& e) {
      throw InputError(std::string("snapshot: /dynamics@spatial_order: ") + e.what());
    }
  if (r.has_attribute(d, "density_scaling"))
    dy.params.density_scaling = read_integer(r, d, "density_scaling") != 0;
  dem::PairState& st = dy.state;
  st.range = r.attribute_double(d, "range");
  st.reference_position = read_vec3s(r, d + "/reference_position", n);
  Dims dims;
  st.reference_radius = r.doubles(d + "/reference_radius", dims);
  st.reference_lengths = read_vec3(r, d + "/reference_lengths");
  const auto ij = r.integers("/contacts/ij", dims);
  const std::size_t m = ij.size() / 2;
  const auto shift = r.integers("/contacts/shift", dims);
  if (shift.size() != 3 * m) throw InputError("snapshot: /contacts/shift and /contacts/ij differ in length");
  st.pairs.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (ij[2 * k] < 0 || ij[2 * k + 1] < 0)
      throw InputError("snapshot: negative particle index in /contacts/ij");
    st.pairs[k] = {static_cast<std::uint32_t>(ij[2 * k]), static_cast<std::uint32_t>(ij[2 * k + 1]),
                   dem::Shift(static_cast<int>(shift[3 * k]), static_cast<int>(shift[3 * k + 1]),
                              static_cast<int>(shift[3 * k + 2]))};
  }
  st.shear_force = read_vec3s(r, "/contacts/shear_force", m);
  if (walls) read_wall_contacts(r, st);
  return dy;
}
} // namespace

void write_packing_snapshot(const std::filesystem::path& path, const dem::Packing& packing,
                            const dem::ContactLaw& law, const SnapshotInfo& info,
                            const SnapshotExtra& extra) {
  write_hdf5_atomically(path, [&](Hdf5Writer& w) {
    write_common(w, packing, law, info);
    if (extra) extra(w);
  });
}

void write_snapshot(const std::filesystem::path& path, const dem::Simulation& sim, const SnapshotInfo& info,
                    const SnapshotExtra& extra) {
  write_hdf5_atomically(path, [&](Hdf5Writer& w) {
    if (sim.reordered()) { // the file by original id, whatever the memory order
      write_common(w, sim.packing_by_id(), sim.law(), info);
      write_dynamics(w, sim, sim.pair_state_by_id());
    } else {
      write_common(w, sim.packing(), sim.law(), info);
      write_dynamics(w, sim, sim.pair_state());
    }
    if (extra) extra(w);
  });
}

Snapshot read_snapshot(const std::filesystem::path& path) {
  const Hdf5Reader r(path);
  if (!r.has_attribute("/", "format") || r.attribute_string("/", "format") != format)
    throw InputError(path.string() + ": not a wetdem snapshot (attribute format != " + format + ")");
  Snapshot s;
  s.version = r.attribute_string("/", "wetdem_version");
  s.info.scene_name = r.attribute_string("/", "scene_name");
  s.info.scene_text = r.attribute_string("/", "scene_text");
  s.packing = read_packing(r);
  s.law.young = r.attribute_double("/contact_law", "contact_modulus");
  s.law.stiffness_ratio = r.attribute_double("/contact_law", "stiffness_ratio");
  s.law.friction_angle = r.attribute_double("/contact_law", "friction_angle");
  validate_packing(path, s.packing);
  if (r.exists("/dynamics")) {
    s.dynamics = read_dynamics(r, s.packing.particles.size(), !s.packing.cell.periodic());
    validate_dynamics(path, *s.dynamics, s.packing.particles.size());
  }
  return s;
}

dem::Simulation restart(const Snapshot& snap) {
  if (!snap.dynamics)
    throw InputError(snap.info.scene_name + ": the snapshot holds no dynamic state to restart");
  const Snapshot::Dynamics& d = *snap.dynamics;
  dem::Simulation sim(snap.packing, snap.law, d.params);
  sim.set_servo(d.servo);
  sim.restore(snap.packing, d.state, d.time, d.dt, d.steps, d.rebuilds);
  return sim;
}

} // namespace wetdem::io
