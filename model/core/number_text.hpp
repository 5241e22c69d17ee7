#pragma once
// Numbers as text with a given number of significant digits ("%.<digits>g"): 6 for messages, 10 for the
// docs' defaults, 17 to round-trip a double (goldens compare to round-off).
#include <cstdio>
#include <string>

namespace wetdem {

inline constexpr int round_trip_digits = 17; // a double printed with 17 digits reads back bit for bit

inline std::string number_text(double v, int significant_digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, v);
  return buf;
}

} // namespace wetdem
