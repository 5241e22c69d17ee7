#include "io/curve_diff.hpp"

#include "core/errors.hpp"
#include "core/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace wetdem::io {

namespace {
// For every reference row the index of its result row (within the relative key tolerance).
std::vector<std::size_t> match_rows(const CsvTable& result, const CsvTable& reference,
                                    const CurveDiffOptions& o) {
  require_non_negative("key tolerance", o.key_tolerance);
  const std::vector<double> kr = result.numbers(o.key), kf = reference.numbers(o.key);
  std::vector<std::size_t> match;
  for (std::size_t i = 0; i < kf.size(); ++i) {
    std::size_t found = kr.size(), count = 0;
    for (std::size_t j = 0; j < kr.size(); ++j)
      if (std::abs(kr[j] - kf[i]) <= o.key_tolerance * std::abs(kf[i])) {
        found = j;
        ++count;
      }
    if (count != 1)
      throw InputError(reference.where(i, o.key) + ": " + number_text(kf[i], 10) + " matches " +
                       std::to_string(count) + " rows of " + result.source() +
                       " (exactly one needed, relative key tolerance " + number_text(o.key_tolerance, 10) +
                       ")");
    match.push_back(found);
  }
  return match;
}

ColumnDiff diff_column(const std::vector<double>& ours, const std::vector<double>& ref,
                       const std::vector<double>& keys, const std::vector<std::size_t>& match) {
  ColumnDiff d;
  double sum_abs = 0.0, sum_rel = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double dev = std::abs(ours[match[i]] - ref[i]);
    sum_abs += dev * dev;
    if (dev > d.max_abs || d.rows == 0) {
      d.max_abs = dev;
      d.key_at_max_abs = keys[i];
    }
    ++d.rows;
    if (ref[i] != 0.0) {
      const double rel = dev / std::abs(ref[i]);
      d.max_rel = std::max(d.max_rel, rel);
      sum_rel += rel * rel;
      ++d.relative_rows;
    } else if (dev != 0.0) {
      ++d.zero_reference_mismatches;
    }
  }
  if (d.rows > 0) d.rms_abs = std::sqrt(sum_abs / static_cast<double>(d.rows));
  if (d.relative_rows > 0) d.rms_rel = std::sqrt(sum_rel / static_cast<double>(d.relative_rows));
  return d;
}
} // namespace

std::vector<ColumnDiff> diff_curves(const CsvTable& result, const CsvTable& reference,
                                    const CurveDiffOptions& options) {
  if (options.columns.empty()) throw InputError("curve difference: no value columns given");
  const std::vector<std::size_t> match = match_rows(result, reference, options);
  const std::vector<double> keys = reference.numbers(options.key);
  std::vector<ColumnDiff> out;
  for (const std::string& c : options.columns) {
    ColumnDiff d = diff_column(result.numbers(c), reference.numbers(c), keys, match);
    d.column = c;
    out.push_back(d);
  }
  return out;
}

} // namespace wetdem::io
