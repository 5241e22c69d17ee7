#include "io/vtkhdf.hpp"

#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_writer.hpp"

#include <array>
#include <cstdio>
#include <initializer_list>

namespace wetdem::io {

namespace {
constexpr std::uint8_t vtk_vertex = 1, vtk_line = 3;

// The unstructured-grid skeleton of VTKHDF 1.0: points, one cell type for all cells of `points_per_cell`.
void write_grid(Hdf5Writer& h5, const std::vector<double>& points, std::uint8_t type,
                std::int64_t points_per_cell) {
  const auto n_points = static_cast<std::int64_t>(points.size() / 3);
  const std::int64_t n_cells = n_points / points_per_cell;
  h5.group("/VTKHDF");
  const std::array<std::int64_t, 2> version{1, 0};
  h5.attribute("/VTKHDF", "Version", version);
  h5.attribute("/VTKHDF", "Type", "UnstructuredGrid");
  const std::array<std::int64_t, 1> np{n_points}, nc{n_cells}, nconn{n_points};
  h5.dataset("/VTKHDF/NumberOfPoints", np, {1});
  h5.dataset("/VTKHDF/NumberOfCells", nc, {1});
  h5.dataset("/VTKHDF/NumberOfConnectivityIds", nconn, {1});
  h5.dataset("/VTKHDF/Points", points, {static_cast<std::uint64_t>(n_points), 3});
  std::vector<std::int64_t> connectivity(static_cast<std::size_t>(n_points)), offsets;
  for (std::int64_t k = 0; k < n_points; ++k)
    connectivity[static_cast<std::size_t>(k)] = k;
  for (std::int64_t c = 0; c <= n_cells; ++c)
    offsets.push_back(c * points_per_cell);
  h5.dataset("/VTKHDF/Connectivity", connectivity, {static_cast<std::uint64_t>(n_points)});
  h5.dataset("/VTKHDF/Offsets", offsets, {static_cast<std::uint64_t>(n_cells + 1)});
  const std::vector<std::uint8_t> types(static_cast<std::size_t>(n_cells), type);
  h5.dataset("/VTKHDF/Types", types, {static_cast<std::uint64_t>(n_cells)});
}

// FieldData: the step's suction (Pa) and index, one value each.
void write_field_data(Hdf5Writer& h5, const VtkStep& at) {
  h5.group("/VTKHDF/FieldData");
  const std::array<double, 1> suction{at.suction};
  const std::array<std::int64_t, 1> step{static_cast<std::int64_t>(at.step)};
  h5.dataset("/VTKHDF/FieldData/suction_Pa", suction, {1});
  h5.dataset("/VTKHDF/FieldData/step", step, {1});
}

// One VTKHDF file: the grid (cells of `points_per_cell` points), one array per entry of `arrays` in `data`
// ("PointData" or "CellData", one value per point or cell), and the step's FieldData.
using NamedArray = std::pair<const char*, const std::vector<double>*>;
void write_vtkhdf(const std::filesystem::path& file, const std::vector<double>& points, std::uint8_t type,
                  std::int64_t points_per_cell, const std::string& data,
                  std::initializer_list<NamedArray> arrays, const VtkStep& at) {
  write_hdf5_atomically(file, [&](Hdf5Writer& h5) {
    write_grid(h5, points, type, points_per_cell);
    const std::string group = "/VTKHDF/" + data;
    h5.group(group);
    for (const auto& [name, values] : arrays)
      h5.dataset(group + "/" + name, *values, {static_cast<std::uint64_t>(values->size())});
    write_field_data(h5, at);
  });
}
} // namespace

void write_particles_vtkhdf(const std::filesystem::path& file, const dem::Packing& packing,
                            const capillary::BridgeNetwork& bridges, const VtkStep& at) {
  const auto& p = packing.particles;
  std::vector<double> points, radius(p.radius), fixed, fused(p.size(), 0.0);
  for (const auto& x : p.position)
    points.insert(points.end(), {x.x(), x.y(), x.z()});
  for (auto f : p.fixed)
    fixed.push_back(f);
  for (std::size_t k = 0; k < bridges.size(); ++k)
    if (bridges.fusion[k] > 0) {
      fused[static_cast<std::size_t>(bridges.ends.i[k])] += 1.0;
      fused[static_cast<std::size_t>(bridges.ends.j[k])] += 1.0;
    }
  write_vtkhdf(file, points, vtk_vertex, 1, "PointData",
               {{"radius", &radius}, {"fixed", &fixed}, {"fused_bridges", &fused}}, at);
}

void write_bridges_vtkhdf(const std::filesystem::path& file, const dem::Packing& packing,
                          const capillary::BridgeNetwork& bridges, const VtkStep& at) {
  std::vector<double> points, volume, force, fusion;
  for (std::size_t k = 0; k < bridges.size(); ++k) {
    const Eigen::Vector3d& xi = packing.particles.position[static_cast<std::size_t>(bridges.ends.i[k])];
    const Eigen::Vector3d xj = xi + bridges.branch[k];
    points.insert(points.end(), {xi.x(), xi.y(), xi.z(), xj.x(), xj.y(), xj.z()});
    volume.push_back(bridges.pendular_volume[k] + bridges.added_volume[k]);
    force.push_back(bridges.force[k]);
    fusion.push_back(bridges.fusion[k]);
  }
  write_vtkhdf(file, points, vtk_line, 2, "CellData",
               {{"volume", &volume}, {"force", &force}, {"fusion_number", &fusion}}, at);
}

std::string vtkhdf_step_name(const std::string& scene, const std::string& what, std::size_t step) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "-%04zu.hdf", step);
  return scene + "-" + what + tag;
}

std::string vtkhdf_series_name(const std::string& scene, const std::string& what) {
  return scene + "-" + what + ".hdf.series";
}

void write_vtkhdf_series(const std::filesystem::path& file,
                         const std::vector<std::pair<std::string, double>>& files) {
  std::string json = "{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n";
  for (std::size_t k = 0; k < files.size(); ++k) {
    json += "    {\"name\": \"" + files[k].first +
            "\", \"time\": " + number_text(files[k].second, round_trip_digits) + "}" +
            (k + 1 < files.size() ? ",\n" : "\n");
  }
  json += "  ]\n}\n";
  write_text_atomically(file, json);
}

} // namespace wetdem::io
