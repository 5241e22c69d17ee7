#pragma once
// Per-step visualisation output for ParaView in the VTKHDF format (an HDF5 layout ParaView >= 5.10 reads as a
// vtkUnstructuredGrid): particles as vertices (radius, fixed, fused bridges on the particle) and bridges as
// lines from x_i to x_i + l (periodic images drawn where they act) with volume, force and fusion number.
// Each file also holds FieldData suction_Pa and step (one value each).
//
// Names (docs/h5-layout.md): <scene>-particles-NNNN.hdf, <scene>-bridges-NNNN.hdf and, over all steps,
// <scene>-particles.hdf.series, <scene>-bridges.hdf.series: ParaView 5.11's VTKHDF reader registers the
// extensions "hdf" and "hdf.series" (its readers_iohdf.xml), so both open without picking a reader, and the
// series (ParaView's JSON file-series format) gives each step its suction in Pa as the time value.
#include "capillary/bridge_network.hpp"
#include "dem/packing.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wetdem::io {

struct VtkStep {
  std::size_t step = 0;
  double suction = 0.0; // Pa
};

void write_particles_vtkhdf(const std::filesystem::path& file, const dem::Packing& packing,
                            const capillary::BridgeNetwork& bridges, const VtkStep& at = {});
void write_bridges_vtkhdf(const std::filesystem::path& file, const dem::Packing& packing,
                          const capillary::BridgeNetwork& bridges, const VtkStep& at = {});

// "<scene>-<what>-NNNN.hdf" (what: particles | bridges), and the series file "<scene>-<what>.hdf.series".
std::string vtkhdf_step_name(const std::string& scene, const std::string& what, std::size_t step);
std::string vtkhdf_series_name(const std::string& scene, const std::string& what);

// The JSON file series {"file-series-version": "1.0", "files": [{"name": ..., "time": ...}, ...]}: files
// (names relative to the series file) with their times (suctions in Pa), written atomically.
void write_vtkhdf_series(const std::filesystem::path& file,
                         const std::vector<std::pair<std::string, double>>& files);

} // namespace wetdem::io
