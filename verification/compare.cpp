#include "compare.hpp"

#include "core/errors.hpp"
#include "core/number_text.hpp"
#include "toolchain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace wetdem::verification {

std::string to_string(Status s) {
  return std::string(status_names.name(s));
}
Status parse_status(std::string_view name) {
  return status_names.parse(name);
}

double tolerance(const ColumnSpec& c, double reference) {
  return std::max(c.rel * std::abs(reference), c.abs);
}

namespace {
std::optional<double> as_number(const CsvTable& t, std::size_t row, std::size_t col) {
  try {
    return t.number(row, col);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

bool keys_match(const std::string& a_text, std::optional<double> a, const std::string& b_text,
                std::optional<double> b, double rel) {
  if (a && b) return std::abs(*a - *b) <= rel * std::abs(*b) || *a == *b;
  return a_text == b_text;
}

// Index of the result row whose key matches reference row `i`, or nullopt.
std::optional<std::size_t> find_row(const CsvTable& result, std::size_t rkey, const std::string& key_text,
                                    std::optional<double> key, double rel) {
  for (std::size_t i = 0; i < result.rows.size(); ++i)
    if (keys_match(result.rows[i][rkey], as_number(result, i, rkey), key_text, key, rel)) return i;
  return std::nullopt;
}
bool is_ensemble(const Reference& r) {
  return r.provenance.kind == ReferenceKind::ensemble;
}

int members_of(const Reference& r) {
  try {
    return std::stoi(r.provenance.field("members"));
  } catch (const std::exception&) {
    throw InputError(r.table.path + ": provenance: an ensemble needs a '# members: N' line");
  }
}

// The band of one ensemble row and column: mean, sd; nullopt when the key is not in the ensemble.
struct BandCell {
  double mean, sd;
};
std::optional<BandCell> band_cell(const Reference& band, const std::string& key_column,
                                  const std::string& key_text, std::optional<double> key,
                                  double key_tolerance, const std::string& column) {
  const CsvTable& t = band.table;
  const std::size_t kc = t.column(key_column);
  const auto row = find_row(t, kc, key_text, key, key_tolerance);
  if (!row) return std::nullopt;
  return BandCell{t.number(*row, t.column(column + "_mean")), t.number(*row, t.column(column + "_sd"))};
}
} // namespace

bool comparison_selected(const ComparisonSpec& c, BitwiseMode mode) {
  return mode == BitwiseMode::automatic || (mode == BitwiseMode::only) == c.bitwise;
}

LoadedReference load_reference(const std::string& root, const ComparisonSpec& c) {
  namespace fs = std::filesystem;
  LoadedReference l{read_reference((fs::path(root) / c.reference).string()), std::nullopt};
  const CsvTable& t = l.reference.table;
  t.column(c.reference_key);
  const bool banded = c.columns.front().k > 0.0;
  if (banded != is_ensemble(l.reference))
    throw InputError(c.reference + ": a " + to_string(l.reference.provenance.kind) + " reference " +
                     (banded ? "cannot take band columns (k): give rel and abs"
                             : "is a seed ensemble: its columns need k (band half-width in sd) and abs"));
  for (const auto& col : c.columns) {
    if (!banded) {
      t.column(col.reference_name);
      continue;
    }
    t.column(col.reference_name + "_mean");
    t.column(col.reference_name + "_sd");
  }
  if (banded) members_of(l.reference);
  if (c.bitwise &&
      (l.reference.provenance.field("toolchain").empty() || l.reference.provenance.field("build").empty()))
    throw InputError(c.reference +
                     ": a bitwise comparison needs the '# toolchain:' and '# build:' lines of the "
                     "run that recorded it");
  if (!c.band.empty()) {
    l.band = read_reference((fs::path(root) / c.band).string());
    if (!is_ensemble(*l.band))
      throw InputError(c.band + ": band = must name a seed ensemble (kind: ensemble)");
    members_of(*l.band);
    l.band->table.column(c.key);
    for (const auto& col : c.columns)
      l.band->table.column(col.name + "_mean"), l.band->table.column(col.name + "_sd");
  }
  return l;
}

std::optional<ComparisonRow> bitwise_skip(const std::string& case_name, const ComparisonSpec& c,
                                          const Reference& reference) {
  if (!c.bitwise) return std::nullopt;
  const ToolchainMatch m =
      match_toolchain(reference.provenance.field("toolchain"), reference.provenance.field("build"));
  if (m.matches) return std::nullopt;
  ComparisonRow row;
  row.case_name = case_name;
  row.quantity = "bitwise golden " + c.reference;
  row.result = c.result;
  row.column = "(all)";
  row.value = row.reference = row.deviation = row.tolerance = std::nan("");
  row.source = c.reference + " (" + reference.provenance.summary() + ")";
  row.reference_kind = reference.provenance.kind;
  row.gate = c.gate;
  row.status = Status::skipped;
  row.note = "bitwise golden skipped: " + m.reason;
  return row;
}

std::string band_position(double value, double mean, double sd, double half_width, int members, double k) {
  const bool inside = std::abs(value - mean) <= half_width;
  std::string s = std::string(inside ? "inside" : "outside") + " the " + std::to_string(members) +
                  "-seed band [" + number_text(mean - half_width, 4) + ", " +
                  number_text(mean + half_width, 4) + "] (mean " + number_text(mean, 4) + ", sd " +
                  number_text(sd, 4) + ", ";
  s += k * sd >= half_width ? number_text(k, 4) + " sd" : "abs floor";
  s += ", width " + number_text(2.0 * half_width, 4);
  if (sd > 0.0)
    s += "; at " + std::string(value >= mean ? "+" : "") + number_text((value - mean) / sd, 4) + " sd";
  return s + ")";
}

std::vector<ComparisonRow> compare_tables(const std::string& case_name, const ComparisonSpec& spec,
                                          const CsvTable& result, const Reference& reference,
                                          const Reference* band) {
  const CsvTable& ref = reference.table;
  const bool ensemble = is_ensemble(reference);
  const int members = ensemble ? members_of(reference) : 0;
  const std::size_t rkey = result.column(spec.key);
  const std::size_t fkey = ref.column(spec.reference_key);
  std::vector<std::pair<std::size_t, std::size_t>> cols; // (result, reference) column indices
  std::vector<std::size_t> sd_cols;                      // ensemble: the <name>_sd columns
  for (const ColumnSpec& c : spec.columns) {
    cols.emplace_back(result.column(c.name),
                      ref.column(ensemble ? c.reference_name + "_mean" : c.reference_name));
    if (ensemble) sd_cols.push_back(ref.column(c.reference_name + "_sd"));
  }

  for (std::size_t i = 0; i < ref.rows.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (keys_match(ref.rows[k][fkey], as_number(ref, k, fkey), ref.rows[i][fkey], as_number(ref, i, fkey),
                     spec.key_tolerance))
        throw InputError(ref.path + ":" + std::to_string(ref.row_lines[i]) + ": key " + spec.reference_key +
                         " = " + ref.rows[i][fkey] + " matches the key of line " +
                         std::to_string(ref.row_lines[k]));

  const std::string source = spec.reference + " (" + reference.provenance.summary() + ")";
  std::vector<ComparisonRow> rows;
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    const std::string& key_text = ref.rows[i][fkey];
    const auto match = find_row(result, rkey, key_text, as_number(ref, i, fkey), spec.key_tolerance);
    for (std::size_t c = 0; c < spec.columns.size(); ++c) {
      const ColumnSpec& col = spec.columns[c];
      ComparisonRow row;
      row.case_name = case_name;
      row.result = spec.result;
      row.column = col.name;
      row.key = key_text;
      row.quantity = col.name + " @ " + spec.key + "=" + key_text + " in " + spec.result;
      row.reference = ref.number(i, cols[c].second);
      row.source = source;
      row.reference_kind = reference.provenance.kind;
      const double sd = ensemble ? ref.number(i, sd_cols[c]) : 0.0;
      row.tolerance = ensemble ? std::max(col.k * sd, col.abs) : tolerance(col, row.reference);
      row.gate = spec.gate;
      row.group = spec.group;
      if (!match) {
        row.value = std::nan("");
        row.deviation = std::nan("");
        row.status = Status::fail;
        row.note = "no result row with " + spec.key + " = " + key_text + " in " + spec.result;
      } else {
        const auto v = as_number(result, *match, cols[c].first);
        row.value = v ? *v : std::nan("");
        row.deviation = row.value - row.reference;
        row.within = std::abs(row.deviation) <= row.tolerance; // false for NaN
        if (!v) row.note = "result cell '" + result.rows[*match][cols[c].first] + "' is not a number";
        row.status = spec.gate ? (row.within ? Status::pass : Status::fail) : Status::reported;
        if (!v) row.status = Status::fail;
        if (v && ensemble)
          row.note = band_position(row.value, row.reference, sd, row.tolerance, members, col.k);
        if (v && band) { // the reference (a paper value) against our seed band at this size
          const auto cell = band_cell(*band, spec.key, result.rows[*match][rkey],
                                      as_number(result, *match, rkey), spec.key_tolerance, col.name);
          if (cell) row.reference_in_band = std::abs(row.reference - cell->mean) <= spec.band_k * cell->sd;
          row.note = "reference " + number_text(row.reference, 4) + ": " +
                     (cell ? band_position(row.reference, cell->mean, cell->sd, spec.band_k * cell->sd,
                                           members_of(*band), spec.band_k)
                           : "no row of " + spec.band + " for this key");
        }
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

} // namespace wetdem::verification
