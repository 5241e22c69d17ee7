#pragma once
// The bridge laws, one row each: what make_bridge_law() builds, what bridge_law_names() lists (scene files,
// CLI choices, error messages) and what the shared contract tests (tests/bridge/test_properties.cpp) loop
// over. A new law is its own file plus one row in registry.cpp (docs/extending.md, "A bridge law").
#include "bridge/law.hpp"

#include <memory>
#include <span>
#include <string_view>

namespace wetdem::bridge {

struct BridgeLawRow {
  std::string_view name;
  std::string_view summary; // one line: what the law is and where it comes from
  // The properties every suction-controlled law shares (results depend only on the dimensionless groups,
  // swapping the spheres swaps the filling angles) are tested for this law; false says why not in `summary`.
  bool contract_tests;
  std::unique_ptr<BridgeLaw> (*make)(const BridgeLawOptions& options);
};

// Every law, in the order bridge_law_names() lists them.
std::span<const BridgeLawRow> bridge_laws();

} // namespace wetdem::bridge
