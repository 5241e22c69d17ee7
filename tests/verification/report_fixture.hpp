#pragma once
// Shared by the report tests: a case of the given label holding the given comparison rows.
#include "report_model.hpp"

#include <string>
#include <utility>
#include <vector>

namespace wetdem::verification::testing {

inline CaseReport make_case(const std::string& name, Label label, std::vector<ComparisonRow> rows) {
  CaseReport c;
  c.spec.name = name;
  c.spec.label = label;
  c.spec.shows = name + " shows something.";
  c.outcome.name = name;
  c.outcome.rows = std::move(rows);
  return c;
}

} // namespace wetdem::verification::testing
