#pragma once
// The comparator: every reference row is matched by its key to a result row, then each listed column is
// checked as |value - ref| <= max(rel |ref|, abs); against a seed ensemble (reference kind ensemble) as
// |value - mean| <= max(k sd, abs), the band of docs/reproducibility.md. One row per compared quantity.
#include "case_spec.hpp"
#include "core/enum_names.hpp"
#include "csv.hpp"
#include "reference.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wetdem::verification {

enum class Status { pass, fail, reported, skipped };
inline constexpr EnumNames<Status, 4> status_names{"status",
                                                   {{{Status::pass, "pass"},
                                                     {Status::fail, "fail"},
                                                     {Status::reported, "reported"},
                                                     {Status::skipped, "skipped"}}}};
std::string to_string(Status s);
Status
parse_status(std::string_view name); // InputError "status 'x': allowed are pass, fail, reported, skipped"

struct ComparisonRow {
  std::string case_name;
  std::string quantity; // "saturation @ suction_Pa=1000 in cubic.csv"
  std::string result;   // the result file (relative to the case output folder)
  std::string column;   // the result column
  std::string key;      // the key value as written in the reference
  double value = 0.0;   // ours (NaN when the result row is missing)
  double reference = 0.0;
  std::string source;     // reference file and its provenance summary
  double deviation = 0.0; // value - reference
  double tolerance = 0.0; // max(rel |ref|, abs)
  bool within = false;    // |deviation| <= tolerance (NaN never is)
  bool gate = true;
  Status status = Status::pass; // gated: pass | fail; not gated: reported (missing rows: fail)
  std::string note;             // e.g. "no result row for this key"; where a value lies in a seed band
  // The kind of the reference file: paper and data rows make the validation verdict (report_model.hpp).
  ReferenceKind reference_kind = ReferenceKind::paper;
  // With ComparisonSpec::band: whether the reference (a paper value) lies inside the model's seed band at
  // this size (the verdict's second reading, report_model.hpp); empty without a band or a band row.
  std::optional<bool> reference_in_band;
  std::string group; // ComparisonSpec::group of the block that made the row
};

// Which comparisons a compare step makes: bitwise goldens only where the toolchain matches (automatic), none
// of them (skip: the statistical and exact gates, ctest's case-compare), or only them (ctest label bitwise).
enum class BitwiseMode { automatic, skip, only };
bool comparison_selected(const ComparisonSpec& c, BitwiseMode mode);

// A comparison's reference and, when it names one, the seed band its reference is set against; the named
// columns are checked to exist (ensemble: <name>_mean and <name>_sd). InputError on a broken reference.
struct LoadedReference {
  Reference reference;
  std::optional<Reference> band;
};
LoadedReference load_reference(const std::string& root, const ComparisonSpec& c);

// A bitwise comparison on another toolchain than the one that recorded its golden: one skipped row saying so.
std::optional<ComparisonRow> bitwise_skip(const std::string& case_name, const ComparisonSpec& c,
                                          const Reference& reference);

// "inside the 10-seed band [0.70, 0.74] (mean +- 4 sd, width 0.04; at +1.2 sd)"
std::string band_position(double value, double mean, double sd, double half_width, int members, double k);

// Compares one result table with one reference as `spec` says. Missing result rows become failed rows with
// a note (also when not gated: a report must not silently drop numbers). InputError when a named column is
// absent or a reference key appears twice.
// With `band` (ComparisonSpec::band), each row also says where the reference value lies in the model's seed
// band at this size.
std::vector<ComparisonRow> compare_tables(const std::string& case_name, const ComparisonSpec& spec,
                                          const CsvTable& result, const Reference& reference,
                                          const Reference* band = nullptr);

// max(rel |ref|, abs)
double tolerance(const ColumnSpec& c, double reference);

} // namespace wetdem::verification
