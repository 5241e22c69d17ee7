// HDF5 storage of the bridge table (table.hpp): datasets for the node values and the rupture gaps, the grid
// and the generator settings as attributes of the root group, so a file says how it was made.
#include "bridge/table.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_reader.hpp"
#include "io/hdf5_writer.hpp"
#include "io/memory_budget.hpp"

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace wetdem::bridge {

namespace {
// The table's own messages over io::Hdf5Reader (the one HDF5 reading wrapper): "bridge table '<file>': ...".
class TableFile {
public:
  explicit TableFile(const std::string& path) : path_(path), reader_(open(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("bridge table '" + path_ + "': " + what);
  }

  double attribute(const char* name) const {
    if (!reader_.has_attribute("/", name)) fail(std::string("attribute '") + name + "' missing");
    double v = 0;
    try {
      v = reader_.attribute_double("/", name);
    } catch (const InputError&) {
      fail(std::string("attribute '") + name + "' unreadable or not finite");
    }
    if (!std::isfinite(v)) fail(std::string("attribute '") + name + "' unreadable or not finite");
    return v;
  }

  // Empty when absent.
  std::string text_attribute(const char* name) const {
    return reader_.has_attribute("/", name) ? reader_.attribute_string("/", name) : std::string();
  }

  bool has(const char* name) const { return reader_.exists(name); }

  // The dataset, refused unless it has exactly the shape `dims` (checked before it is read) and finite
  // values.
  std::vector<double> dataset(const char* name, const std::vector<std::uint64_t>& dims) const {
    if (!has(name)) fail(std::string("dataset '") + name + "' missing");
    if (reader_.shape(name) != dims)
      fail(std::string("dataset '") + name + "' has the wrong shape for the grid");
    std::vector<std::uint64_t> have;
    std::vector<double> v;
    try {
      v = reader_.doubles(name, have);
    } catch (const InputError&) {
      fail(std::string("dataset '") + name +
           "' cannot be read: the file is damaged (checksum or storage error)");
    }
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        fail(std::string("dataset '") + name + "' holds a non-finite value at " + std::to_string(i) +
             " (damaged or badly generated; regenerate it with `wetdem bridge-table`)");
    return v;
  }

private:
  static io::Hdf5Reader open(const std::string& path) {
    if (path.empty())
      throw InputError("table law: no table file given (generate one with `wetdem bridge-table`)");
    try {
      return io::Hdf5Reader(path);
    } catch (const InputError&) {
      throw InputError("bridge table '" + path + "': not an HDF5 file or missing");
    }
  }

  std::string path_;
  io::Hdf5Reader reader_;
};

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
int read_count(const TableFile& f, const char* name, int lo, int hi) {
  const double v = f.attribute(name);
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    f.fail(std::string("attribute '") + name + "' = " + std::to_string(v) + ", must be a whole number in [" +
           std::to_string(lo) + ", " + std::to_string(hi) + "]");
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
  // the target is replaced only once the whole table is written and closed
  io::write_hdf5_atomically(path, [&](io::Hdf5Writer& w) {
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
  });
}

BridgeTable read_bridge_table(const std::string& path) {
  const TableFile f(path);
  // Another layout or field set could have the same shapes: refuse any format but this one.
  const std::string format = f.text_attribute("format");
  if (format != format_name)
    f.fail("format '" + format + "', this wetdem reads '" + format_name +
           "' (regenerate it with `wetdem bridge-table`)");
  BridgeTableGrid g;
  g.ratio_max = f.attribute("ratio_max");
  constexpr int max_nodes = 1 << 16;
  g.ratio_nodes = read_count(f, "ratio_nodes", 4, max_nodes);
  g.suction_min = f.attribute("suction_min");
  g.suction_max = f.attribute("suction_max");
  g.suction_nodes = read_count(f, "suction_nodes", 4, max_nodes);
  g.gap_nodes = read_count(f, "gap_nodes", 4, max_nodes);
  g.rupture_refinement = read_count(f, "rupture_refinement", 1, 64);
  g.contact_angle = f.attribute("contact_angle_rad");
  BridgeTable t;
  t.grid = g;
  t.generator.quadrature_tolerance = f.attribute("generator_quadrature_tolerance");
  t.generator.root_tolerance = f.attribute("generator_root_tolerance");
  t.generated_by = f.text_attribute("generated_by");
  if (g.ratio_nodes < 4 || g.suction_nodes < 4 || g.gap_nodes < 4 || g.rupture_refinement < 1 ||
      !(g.ratio_max > 1.0) || !(g.suction_max > g.suction_min) || !(g.suction_min > 0.0))
    f.fail("malformed grid attributes");
  if (f.has("grid") && f.dataset("grid", {std::size(grid_keys)}) != grid_record(g))
    f.fail("the grid attributes differ from the checksummed dataset 'grid' (the file was altered; regenerate "
           "it with `wetdem bridge-table`)");
  io::require_memory(2.0 * 8.0 * BridgeTable::fields * g.ratio_nodes * static_cast<double>(g.suction_nodes) *
                         g.gap_nodes,
                     "bridge table '" + path + "'");
  set_table_axes(t);
  const auto nk = static_cast<std::uint64_t>(g.ratio_nodes), ns = static_cast<std::uint64_t>(g.suction_nodes),
             nw = static_cast<std::uint64_t>(g.gap_nodes);
  t.nodes = reorder_nodes(
      t, f.dataset("nodes", {nk, ns, static_cast<std::uint64_t>(BridgeTable::fields), nw}), false);
  t.ln_rupture = f.dataset("ln_rupture_gap", {static_cast<std::uint64_t>(t.rupture_ln_ratio.n),
                                              static_cast<std::uint64_t>(t.rupture_ln_suction.n)});
  set_table_rupture(t);
  return t;
}

} // namespace wetdem::bridge
