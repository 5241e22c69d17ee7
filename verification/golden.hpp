#pragma once
// Regenerating stored references: only by `wetdem reference update --case NAME`, which reruns the case and
// replaces its closed-form and golden references (never paper or data ones) with the new results, and
// appends what changed to reference/CHANGELOG.md.
#include "csv.hpp"
#include "runner.hpp"

#include <optional>
#include <string>
#include <vector>

namespace wetdem::verification {

// What changed between an old and a new reference table, in one line:
// "unchanged", "new file (61 rows)", or "61 -> 61 rows; saturation: max |change| 1.2e-16 (rel 3e-16) at
// suction_Pa=..."
std::string diff_summary(const std::optional<CsvTable>& old_table, const CsvTable& new_table,
                         const std::string& key);

// The new reference text for a result: its own provenance kept when it has one (closed-form tables write
// theirs), otherwise a golden header (case, commands, version, date, seed). Throws InputError when the new
// text is not a valid reference (NaN, missing provenance).
std::string reference_text_for(const CsvTable& result, const CaseSpec& spec, const std::string& version,
                               const std::string& date);

struct UpdateLine {
  std::string reference; // path relative to root
  std::string change;    // diff summary, or why it was skipped
  bool written = false;
};

// Where the new results come from: a fresh run of the case into ctx.out (the default), or the outputs an
// earlier run left in ctx.out/<case>/ (`reference update --from DIR`: what `wetdem verify --case NAME --out
// DIR` leaves, or the case's commands run by hand into that layout), so that an expensive case is not run
// twice. An earlier run is refused when its folder is absent or its run record (run.json, written by verify)
// says it failed; a result file it lacks is an InputError naming the file.
enum class ResultSource { rerun, earlier_run };

// Runs the case's run step into ctx.out (or takes an earlier run's outputs there, see ResultSource), then
// updates each regenerable reference whose content changed and appends a dated entry to
// root/reference/CHANGELOG.md (also when nothing changed, so every update is on record). Returns one line per
// reference.
std::vector<UpdateLine> update_references(const RunContext& ctx, const CaseSpec& spec,
                                          const std::string& version, const std::string& date,
                                          ResultSource source = ResultSource::rerun);

} // namespace wetdem::verification
