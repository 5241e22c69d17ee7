// HDF5 storage of the bridge table (table.hpp): datasets for the node values and the rupture gaps, the grid
// and the generator settings as attributes of the root group, so a file says how it was made.
#include "bridge/table.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_writer.hpp"
#include "io/memory_budget.hpp"

#include <cmath>
#include <hdf5.h>
#include <iterator>
#include <string>
#include <vector>

namespace wetdem::bridge {

namespace {
// Owns one HDF5 identifier and closes it with the matching function.
class Handle {
public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Silences HDF5's own error printing while a file is probed (we report errors ourselves); restores it after.
class QuietErrors {
public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

double read_attr(hid_t loc, const char* name, const std::string& file) {
  if (H5Aexists(loc, name) <= 0)
    throw InputError("bridge table '" + file + "': attribute '" + name + "' missing");
  Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
  double v = 0;
  if (!attr.ok() || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0 || !std::isfinite(v))
    throw InputError("bridge table '" + file + "': attribute '" + name + "' unreadable or not finite");
  return v;
}

std::string read_string_attr(hid_t loc, const char* name) {
  if (H5Aexists(loc, name) <= 0) return {};
  Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  std::vector<char> buf(H5Tget_size(type.get()) + 1, '\0');
  H5Aread(attr.get(), type.get(), buf.data());
  return std::string(buf.data());
}

std::vector<double> read_dataset(hid_t file, const char* name, const std::vector<hsize_t>& dims,
                                 const std::string& path) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0)
    throw InputError("bridge table '" + path + "': dataset '" + name + "' missing");
  Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  std::vector<hsize_t> have(dims.size());
  if (H5Sget_simple_extent_ndims(space.get()) != static_cast<int>(dims.size()) ||
      H5Sget_simple_extent_dims(space.get(), have.data(), nullptr) < 0 || have != dims)
    throw InputError("bridge table '" + path + "': dataset '" + name + "' has the wrong shape for the grid");
  std::size_t n = 1;
  for (auto d : dims)
    n *= d;
  std::vector<double> v(n);
  if (H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw InputError("bridge table '" + path + "': dataset '" + name +
                     "' cannot be read: the file is damaged (checksum or storage error)");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw InputError("bridge table '" + path + "': dataset '" + name + "' holds a non-finite value at " +
                       std::to_string(i) +
                       " (damaged or badly generated; regenerate it with `wetdem bridge-table`)");
  return v;
}
// Files written since issue #17 add the dataset "grid" (checksummed like every dataset) to format 2: the grid
// attributes must equal it, so a patched attribute is refused instead of silently moving every node. A file
// without it (written before) is read as before.
constexpr const char* format_name = "wetdem bridge table 2";
constexpr const char* grid_keys[] = {"ratio_max",          "ratio_nodes",      "suction_min",
                                     "suction_max",        "suction_nodes",    "gap_nodes",
                                     "rupture_refinement", "contact_angle_rad"};

std::vector<double> grid_record(const BridgeTableGrid& g) {
  return {g.ratio_max,
          static_cast<double>(g.ratio_nodes),
          g.suction_min,
          g.suction_max,
          static_cast<double>(g.suction_nodes),
          static_cast<double>(g.gap_nodes),
          static_cast<double>(g.rupture_refinement),
          g.contact_angle};
}

// An attribute that must hold a whole number of nodes in [lo, hi].
int read_count(hid_t f, const char* name, const std::string& path, int lo, int hi) {
  const double v = read_attr(f, name, path);
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    throw InputError("bridge table '" + path + "': attribute '" + name + "' = " + std::to_string(v) +
                     ", must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

// The file stores the nodes as [ratio][suction][field][w] (format 2); memory holds [ratio][suction][w][field]
// (table.hpp). Converts between the two: to_file true maps memory to file order.
std::vector<double> reorder_nodes(const BridgeTable& t, const std::vector<double>& from, bool to_file) {
  std::vector<double> to(from.size());
  std::size_t file = 0;
  for (int ik = 0; ik < t.ln_ratio.n; ++ik)
    for (int is = 0; is < t.ln_suction.n; ++is)
      for (int q = 0; q < BridgeTable::fields; ++q)
        for (int iw = 0; iw < t.w.n; ++iw, ++file) {
          const std::size_t memory = t.node(ik, is, q, iw);
          to[to_file ? file : memory] = from[to_file ? memory : file];
        }
  return to;
}
} // namespace

void write_bridge_table(const BridgeTable& t, const std::string& path) {
  io::AtomicFile out(path); // the target is replaced only once the whole table is written and closed
  {
    io::Hdf5Writer w(out.temporary());
    const auto nk = static_cast<std::uint64_t>(t.ln_ratio.n), ns = static_cast<std::uint64_t>(t.ln_suction.n),
               nw = static_cast<std::uint64_t>(t.w.n);
    w.dataset("/nodes", reorder_nodes(t, t.nodes, true),
              {nk, ns, static_cast<std::uint64_t>(BridgeTable::fields), nw});
    w.dataset("/ln_rupture_gap", t.ln_rupture,
              {static_cast<std::uint64_t>(t.rupture_ln_ratio.n),
               static_cast<std::uint64_t>(t.rupture_ln_suction.n)});
    const std::vector<double> grid = grid_record(t.grid);
    w.dataset("/grid", grid, {grid.size()});
    w.attribute("/", "format", std::string(format_name));
    w.attribute("/", "fields",
                std::string("(V/r_s^3)^(1/4), (F/(gamma r_s))^(1/2), delta_small (rad), delta_large "
                            "(rad), r_n/r_s; array [ratio][suction][field][w]"));
    w.attribute(
        "/", "axes",
        std::string("ln(r_large/r_small) in [0, ln ratio_max], ln(r_s Su/gamma), w = sqrt(1 - D/D_rupt)"
                    " in [0, 1]; uniform; ln_rupture_gap on the grid refined by rupture_refinement; grid = "
                    "the grid attributes in the order ratio_max, ratio_nodes, suction_min, suction_max, "
                    "suction_nodes, gap_nodes, rupture_refinement, contact_angle_rad"));
    w.attribute("/", "generated_by", t.generated_by);
    for (std::size_t k = 0; k < grid.size(); ++k)
      w.attribute("/", grid_keys[k], grid[k]);
    w.attribute("/", "generator_quadrature_tolerance", t.generator.quadrature_tolerance);
    w.attribute("/", "generator_root_tolerance", t.generator.root_tolerance);
    w.close();
  }
  out.commit();
}

BridgeTable read_bridge_table(const std::string& path) {
  if (path.empty())
    throw InputError("table law: no table file given (generate one with `wetdem bridge-table`)");
  const QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError("bridge table '" + path + "': not an HDF5 file or missing");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw InputError("bridge table '" + path + "': cannot open");
  const hid_t f = file.get();
  // Another layout or field set could have the same shapes: refuse any format but this one.
  const std::string format = read_string_attr(f, "format");
  if (format != format_name)
    throw InputError("bridge table '" + path + "': format '" + format + "', this wetdem reads '" +
                     format_name + "' (regenerate it with `wetdem bridge-table`)");
  BridgeTableGrid g;
  g.ratio_max = read_attr(f, "ratio_max", path);
  constexpr int max_nodes = 1 << 16;
  g.ratio_nodes = read_count(f, "ratio_nodes", path, 4, max_nodes);
  g.suction_min = read_attr(f, "suction_min", path);
  g.suction_max = read_attr(f, "suction_max", path);
  g.suction_nodes = read_count(f, "suction_nodes", path, 4, max_nodes);
  g.gap_nodes = read_count(f, "gap_nodes", path, 4, max_nodes);
  g.rupture_refinement = read_count(f, "rupture_refinement", path, 1, 64);
  g.contact_angle = read_attr(f, "contact_angle_rad", path);
  BridgeTable t;
  t.grid = g;
  t.generator.quadrature_tolerance = read_attr(f, "generator_quadrature_tolerance", path);
  t.generator.root_tolerance = read_attr(f, "generator_root_tolerance", path);
  t.generated_by = read_string_attr(f, "generated_by");
  if (g.ratio_nodes < 4 || g.suction_nodes < 4 || g.gap_nodes < 4 || g.rupture_refinement < 1 ||
      !(g.ratio_max > 1.0) || !(g.suction_max > g.suction_min) || !(g.suction_min > 0.0))
    throw InputError("bridge table '" + path + "': malformed grid attributes");
  if (H5Lexists(f, "grid", H5P_DEFAULT) > 0 &&
      read_dataset(f, "grid", {std::size(grid_keys)}, path) != grid_record(g))
    throw InputError(
        "bridge table '" + path +
        "': the grid attributes differ from the checksummed dataset 'grid' (the file was altered; "
        "regenerate it with `wetdem bridge-table`)");
  io::require_memory(2.0 * 8.0 * BridgeTable::fields * g.ratio_nodes * static_cast<double>(g.suction_nodes) *
                         g.gap_nodes,
                     "bridge table '" + path + "'");
  set_table_axes(t);
  const auto nk = static_cast<hsize_t>(g.ratio_nodes), ns = static_cast<hsize_t>(g.suction_nodes),
             nw = static_cast<hsize_t>(g.gap_nodes);
  t.nodes = reorder_nodes(
      t, read_dataset(f, "nodes", {nk, ns, static_cast<hsize_t>(BridgeTable::fields), nw}, path), false);
  t.ln_rupture = read_dataset(
      f, "ln_rupture_gap",
      {static_cast<hsize_t>(t.rupture_ln_ratio.n), static_cast<hsize_t>(t.rupture_ln_suction.n)}, path);
  set_table_rupture(t);
  return t;
}

} // namespace wetdem::bridge
