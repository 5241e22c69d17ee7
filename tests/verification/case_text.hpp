#pragma once
// case.toml text for the harness tests' fixture cases.
#include <string>

namespace wetdem::verification::testing {

// One [[compare]] block whose rows are matched by the column k; `columns` is what the columns array holds,
// e.g. R"({ name = "v", rel = 0, abs = 1 })".
inline std::string compare_toml(const std::string& result, const std::string& reference, bool gate,
                                const std::string& columns) {
  return "[[compare]]\nresult = \"" + result + "\"\nreference = \"" + reference +
         "\"\nkey = \"k\"\ngate = " + (gate ? "true" : "false") + "\ncolumns = [" + columns + "]\n";
}

} // namespace wetdem::verification::testing
