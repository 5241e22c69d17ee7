#pragma once
// Seed ensembles (issue #14, docs/reproducibility.md): a case on a random packing rerun over independent
// seeds; per key the mean, sample standard deviation, min and max of every numeric result column. The fast
// tier runs one seed and passes when each gated quantity lies in the band |value - mean| <= max(k sd, abs).
// Written only by `wetdem reference update --case NAME --ensemble`.
#include "golden.hpp"
#include "runner.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace wetdem::verification {

// The seeds of a case's ensemble: ensemble_first_seed, +1, ... (ensemble_members of them). InputError when
// the case has no ensemble_members.
std::vector<std::int64_t> ensemble_seeds(const CaseSpec& spec);

// A scene or script text with every `seed = N` (TOML) or `seed=N` (sh) line set to `seed`; `count` is the
// number of lines replaced.
std::string with_seed(const std::string& text, std::int64_t seed, int& count);

// Per key row of the members (one table per seed, the same keys in the same order; InputError naming the seed
// otherwise): key, then <column>_mean, _sd (n - 1), _min, _max for every numeric column but the key.
CsvTable ensemble_statistics(const std::vector<CsvTable>& members, const std::vector<std::int64_t>& seeds,
                             const std::string& key);
// The members in one table: a `seed` column, then the result's columns.
CsvTable ensemble_members_table(const std::vector<CsvTable>& members, const std::vector<std::int64_t>& seeds);

// The false-alarm check of a band comparison: each member against the band of the other members (mean and
// sd without it), at the comparison's k and abs. Every (member, key, column) is one check.
struct LeaveOneOut {
  std::size_t checks = 0, outside = 0;
  double worst_ratio = 0.0; // max |x - mean_-j| / max(k sd_-j, abs)
  std::string worst;        // where: "saturation @ suction_Pa=3490, seed 104"
};
LeaveOneOut leave_one_out(const std::vector<CsvTable>& members, const std::vector<std::int64_t>& seeds,
                          const ComparisonSpec& band_comparison);

// One seed's rows of a members table (ensemble_members_table's inverse: the result's columns, its rows in
// order, cells as stored); `path` labels messages. InputError when the table has no `seed` column.
CsvTable member_of(const CsvTable& members_table, std::int64_t seed);
// The seeds a members table holds, in their order of appearance.
std::vector<std::int64_t> member_seeds(const CsvTable& members_table);
// "" when `run` has the columns and cells of `stored`; else where they first differ ("row 3, porosity: 0.35
// stored, 0.36 now").
std::string first_difference(const CsvTable& stored, const CsvTable& run);

// The exclusions of a case as provenance: "108 (its PSD 4 preparation does not settle ...); ...", "" if none.
std::string exclusions_text(const CaseSpec& spec);

// How a generation treats the members stored beside an ensemble (reference/ensemble/<case>/*.members.csv).
// reuse_stored: a seed held by every stored members file of the case (made by this toolchain and build) is
// taken from there, not rerun (e.g. to add members after ensemble_members was raised); the first such seed is
// rerun all the same and must equal its stored rows in every cell, else nothing is written (the stored
// members then belong to another model or scene: regenerate without reuse).
struct EnsembleOptions {
  bool reuse_stored = false;
};

// Runs the case once per seed (each member in ctx.out/<case>-ensemble/seed-<s>/, scenes copied with the seed
// replaced; a member whose earlier run there succeeded with the same scenes is reused, so a killed generation
// resumes), then writes every ensemble the case's comparisons name (band comparisons, band = ...) and its
// members file, and appends the update to reference/CHANGELOG.md. `progress` gets one line per member.
// The output folder of one member's run (its RunContext::out): ctx.out/<case>-ensemble/seed-<seed>/.
std::string ensemble_member_out(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed);
// Runs (or reuses) one member as update_ensembles does, and nothing else: a task of a job array. InputError
// when `seed` is not one of the case's; CheckFailure when its run fails.
void run_ensemble_member(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed,
                         const std::function<void(const std::string&)>& progress);

std::vector<UpdateLine> update_ensembles(const RunContext& ctx, const CaseSpec& spec,
                                         const std::string& version, const std::string& date,
                                         const std::function<void(const std::string&)>& progress,
                                         const EnsembleOptions& options = {});

} // namespace wetdem::verification
