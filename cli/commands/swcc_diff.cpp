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

void print_csv(const std::vector<io::ColumnDiff>& diffs, const std::string& key) {
  std::cout << "column,rows,max_abs,rms_abs,max_rel,rms_rel,relative_rows,zero_reference_mismatches," << key
            << "_at_max_abs\n";
  for (const io::ColumnDiff& d : diffs)
    std::cout << d.column << ',' << d.rows << ',' << number_text(d.max_abs, round_trip_digits) << ','
              << number_text(d.rms_abs, round_trip_digits) << ',' << number_text(d.max_rel, round_trip_digits)
              << ',' << number_text(d.rms_rel, round_trip_digits) << ',' << d.relative_rows << ','
              << d.zero_reference_mismatches << ',' << number_text(d.key_at_max_abs, round_trip_digits)
              << '\n';
}

void print_json(const std::vector<io::ColumnDiff>& diffs, const SwccDiffOptions& o) {
  nlohmann::ordered_json cols = nlohmann::ordered_json::object();
  for (const io::ColumnDiff& d : diffs)
    cols[d.column] = {{"rows", d.rows},
                      {"max_abs", d.max_abs},
                      {"rms_abs", d.rms_abs},
                      {"max_rel", d.max_rel},
                      {"rms_rel", d.rms_rel},
                      {"relative_rows", d.relative_rows},
                      {"zero_reference_mismatches", d.zero_reference_mismatches},
                      {o.diff.key + "_at_max_abs", d.key_at_max_abs}};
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
  sub->add_option("result", o->result, "The curve to judge (CSV with a header)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("reference", o->reference, "The reference curve (CSV); each of its rows must be matched")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--key", o->diff.key, "Key column matching the rows")->capture_default_str();
  sub->add_option("--columns", o->diff.columns, "Value columns compared")->capture_default_str();
  sub->add_option("--key-tolerance", o->diff.key_tolerance, "Relative tolerance of the key match (>= 0)")
      ->capture_default_str();
  sub->add_flag("--json", o->json, "Print one JSON object instead of CSV rows (one per column)");
}

const Registrar registrar{"swcc-diff", add_swcc_diff_command};
} // namespace

} // namespace wetdem::cli
