#pragma once
// The two kinds of failure wetdem reports, and how the CLI maps them to exit codes:
//   InputError   - the user asked for something invalid (bad value, unknown key, out of a law's range):
//                  exit 2
//   CheckFailure - a computation ran but a gated check did not hold: exit 1
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace wetdem {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws InputError("<name> = <value>: <allowed>").
[[noreturn]] void throw_input_error(std::string_view name, double value, std::string_view allowed);

// Throws InputError("<name> = <value>: <allowed>") unless `ok`. The checks sit on hot paths (bridge laws,
// fusion): they build no string unless they fail.
inline void require_input(bool ok, std::string_view name, double value, std::string_view allowed) {
  if (!ok) [[unlikely]]
    throw_input_error(name, value, allowed);
}

// Common checks on physical inputs; each names the quantity in its message.
// Subnormal numbers (below 2.2e-308) are refused too: no physical input is one, and they turned into
// inf or NaN downstream (issue #17: closed-form --diameter 1e-320 printed null).
inline void require_positive(std::string_view name, double value) { // finite, normal and > 0
  require_input(std::isnormal(value) && value > 0.0, name, value,
                "must be a finite number > 0 (and not subnormal, below 2.2e-308)");
}
inline void require_non_negative(std::string_view name, double value) { // finite and >= 0, not subnormal
  require_input(value == 0.0 || (std::isnormal(value) && value > 0.0), name, value,
                "must be a finite number >= 0 (and not subnormal, below 2.2e-308)");
}

} // namespace wetdem
