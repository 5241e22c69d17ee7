// wetdem swcc-diff: how far one curve (e.g. an SWCC from `wetdem run`) lies from another, rows matched by
// the key column (suction_Pa), columns by name; max and RMS absolute and relative deviations per column.
#include "commands/registry.hpp"
#include "core/number_text.hpp"
#include "io/curve_diff.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace wetdem::cli {

namespace {
struct SwccDiffOptions {
  std::string result, reference;
  io::CurveDiffOptions diff;
  bool json = false;
};

// The figures of a ColumnDiff in the order swcc-diff reports them, as CSV columns and as JSON keys.
struct Figure {
  const char* name; // "_at_max_abs" follows the key column's name
  std::size_t io::ColumnDiff::*count = nullptr;
  double io::ColumnDiff::*value = nullptr; // set when count is not
};
constexpr Figure figures[] = {{"rows", &io::ColumnDiff::rows},
                              {"max_abs", nullptr, &io::ColumnDiff::max_abs},
                              {"rms_abs", nullptr, &io::ColumnDiff::rms_abs},
                              {"max_rel", nullptr, &io::ColumnDiff::max_rel},
                              {"rms_rel", nullptr, &io::ColumnDiff::rms_rel},
                              {"relative_rows", &io::ColumnDiff::relative_rows},
                              {"zero_reference_mismatches", &io::ColumnDiff::zero_reference_mismatches},
                              {"_at_max_abs", nullptr, &io::ColumnDiff::key_at_max_abs}};

std::string figure_name(const Figure& f, const std::string& key) {
  return f.name[0] == '_' ? key + f.name : std::string(f.name);
}

void print_csv(const std::vector<io::ColumnDiff>& diffs, const std::string& key) {
  std::cout << "column";
  for (const Figure& f : figures)
    std::cout << ',' << figure_name(f, key);
  std::cout << '\n';
  for (const io::ColumnDiff& d : diffs) {
    std::cout << d.column;
    for (const Figure& f : figures) {
      std::cout << ',';
      if (f.count)
        std::cout << d.*f.count;
      else
        std::cout << number_text(d.*f.value, round_trip_digits);
    }
    std::cout << '\n';
  }
}

void print_json(const std::vector<io::ColumnDiff>& diffs, const SwccDiffOptions& o) {
  nlohmann::ordered_json cols = nlohmann::ordered_json::object();
  for (const io::ColumnDiff& d : diffs) {
    nlohmann::ordered_json& c = cols[d.column] = nlohmann::ordered_json::object();
    for (const Figure& f : figures)
      if (f.count)
        c[figure_name(f, o.diff.key)] = d.*f.count;
      else
        c[figure_name(f, o.diff.key)] = d.*f.value;
  }
  const nlohmann::ordered_json out = {
      {"result", o.result}, {"reference", o.reference}, {"key", o.diff.key}, {"columns", cols}};
  std::cout << out.dump(2) << '\n';
}

int run_swcc_diff(const SwccDiffOptions& o) {
  const io::CsvTable result = io::CsvTable::read(o.result);
  const io::CsvTable reference = io::CsvTable::read(o.reference);
  const std::vector<io::ColumnDiff> diffs = io::diff_curves(result, reference, o.diff);
  if (o.json)
    print_json(diffs, o);
  else
    print_csv(diffs, o.diff.key);
  return 0;
}

void add_swcc_diff_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<SwccDiffOptions>(
      app, action, run_swcc_diff, "swcc-diff",
      "Deviation of a curve from a reference curve: rows by key, columns by name (max, RMS)");
  add_input_file(sub, "result", o->result, "The curve to judge (CSV with a header)");
  add_input_file(sub, "reference", o->reference,
                 "The reference curve (CSV); each of its rows must be matched");
  sub->add_option("--key", o->diff.key, "Key column matching the rows")->capture_default_str();
  sub->add_option("--columns", o->diff.columns, "Value columns compared")->capture_default_str();
  sub->add_option("--key-tolerance", o->diff.key_tolerance, "Relative tolerance of the key match (>= 0)")
      ->capture_default_str();
  sub->add_flag("--json", o->json, "Print one JSON object instead of CSV rows (one per column)");
}

const Registrar registrar{"swcc-diff", add_swcc_diff_command};
} // namespace

} // namespace wetdem::cli
