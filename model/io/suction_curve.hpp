#pragma once
// Output of the suction-controlled test: the CSV curve (columns in the documented order, SI units) and the
// HDF5 file with the curve, every per-step record, the scene text and the wetdem version.
#include "capillary/water_state.hpp"
#include "dem/packing.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wetdem::io {

// The CSV columns of `wetdem run`, in order. relaxation_steps and equilibrium (1 or 0) say whether a relaxed
// skeleton's step reached equilibrium within max_steps (fixed skeleton: 0 and 1), so a curve with an
// unconverged step says so in its own file (the progress lines are throttled and --quiet has none), with
// how close it came: unbalanced_force and kinetic_ratio at the step's end, unbalanced_force_min the smallest
// unbalanced force ratio at a check (all 0 on a fixed skeleton).
inline constexpr const char* suction_curve_columns = "suction_Pa,saturation,water_content,volumetric_water_"
                                                     "content,suction_stress_Pa,mean_fusion_number,bridges,"
                                                     "porosity,relaxation_steps,equilibrium,unbalanced_force,"
                                                     "unbalanced_force_min,kinetic_ratio";

std::string suction_curve_csv(const std::vector<capillary::SuctionRecord>& records);

struct RunMetadata {
  std::string scene_name;
  std::string scene_text;
  std::string law, fusion_variant, path, skeleton;
  double max_me = 0.0;
};

// Writes both files atomically: <dir>/<scene>.csv and <dir>/<scene>.h5. `wetdem run` calls it after every
// finished suction step (the files then hold the steps done so far) and once at the end. `packing` (if
// given: the packing at the end of the last record's step) adds /particles/position (folded into the cell),
// /particles/radius and /cell to the .h5 (docs/h5-layout.md).
void write_suction_curve(const std::filesystem::path& dir, const RunMetadata& meta,
                         const std::vector<capillary::SuctionRecord>& records,
                         const dem::Packing* packing = nullptr);

// The records of a curve .h5 written above, every field the file holds, bitwise (a resumed run rewrites
// them unchanged). InputError naming the file when it is missing, damaged or not a wetdem curve.
std::vector<capillary::SuctionRecord> read_suction_curve_records(const std::filesystem::path& file);

} // namespace wetdem::io
