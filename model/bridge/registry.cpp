#include "bridge/registry.hpp"

#include "bridge/regression.hpp"
#include "bridge/table.hpp"
#include "bridge/toroidal.hpp"
#include "bridge/young_laplace.hpp"
#include "core/errors.hpp"

#include <algorithm>
#include <array>

namespace wetdem::bridge {

namespace {
// Regression laws give the force of a bridge of given volume; under suction control the volume comes from
// options.volume_law.
template <Regression kind> std::unique_ptr<BridgeLaw> make_regression(const BridgeLawOptions& options) {
  if (options.volume_law != "toroidal" && options.volume_law != "young-laplace")
    throw InputError("bridge volume law '" + options.volume_law + "' for " +
                     std::string(regression_names.name(kind)) + ": allowed are toroidal, young-laplace");
  return std::make_unique<RegressionLaw>(kind, make_bridge_law(options.volume_law, options));
}

// clang-format off
const std::array rows{
  BridgeLawRow{"young-laplace", "exact Young-Laplace bridge (Scholtes et al. 2009 family), bridge/young_laplace.hpp", true,
               [](const BridgeLawOptions&) -> std::unique_ptr<BridgeLaw> { return std::make_unique<YoungLaplaceLaw>(); }},
  BridgeLawRow{"table", "interpolated young-laplace table of `wetdem bridge-table` (options.table_file); contract: tests/bridge/test_table.cpp against young-laplace", false,
               [](const BridgeLawOptions& o) -> std::unique_ptr<BridgeLaw> { return std::make_unique<TableLaw>(read_bridge_table(o.table_file)); }},
  BridgeLawRow{"toroidal", "toroidal (circular meridian) approximation, bridge/toroidal.hpp", true,
               [](const BridgeLawOptions&) -> std::unique_ptr<BridgeLaw> { return std::make_unique<ToroidalLaw>(); }},
  BridgeLawRow{"willett", "Willett et al. (2000) regression force at the volume law's volume; contract: tests/bridge/test_regression.cpp", false,
               make_regression<Regression::willett>},
  BridgeLawRow{"rabinovich", "Rabinovich et al. (2005) regression force; contract: tests/bridge/test_regression.cpp", false,
               make_regression<Regression::rabinovich>},
  BridgeLawRow{"mikami", "Mikami et al. (1998) regression force; contract: tests/bridge/test_regression.cpp", false,
               make_regression<Regression::mikami>},
};
// clang-format on

std::string allowed_names() {
  std::string list;
  for (const auto& r : rows)
    list += (list.empty() ? "" : ", ") + std::string(r.name);
  return list;
}
} // namespace

std::span<const BridgeLawRow> bridge_laws() {
  return rows;
}

const std::vector<std::string>& bridge_law_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& r : rows)
      out.emplace_back(r.name);
    return out;
  }();
  return names;
}

void BridgeLaw::evaluate_many(std::span<const BridgeQuery> queries, std::span<BridgeState> out) const {
  require_input(out.size() == queries.size(), "evaluate_many output size", static_cast<double>(out.size()),
                "must equal the number of queries");
  for (std::size_t k = 0; k < queries.size(); ++k)
    out[k] = evaluate(queries[k]);
}

void BridgeLaw::evaluate_pairs(std::span<const BridgeQuery> queries, std::span<BridgeState> out,
                               std::span<PairMemo* const> memos) const {
  require_input(memos.size() == queries.size(), "evaluate_pairs memo count",
                static_cast<double>(memos.size()), "must equal the number of queries");
  evaluate_many(queries, out);
}

void BridgeLaw::evaluate_run(const PairRun& run, const PairAnswers& out) const {
  constexpr std::size_t chunk = 64;
  BridgeQuery q[chunk];
  BridgeState b[chunk];
  for (std::size_t base = 0; base < run.n; base += chunk) {
    const std::size_t n = std::min(chunk, run.n - base);
    for (std::size_t k = 0; k < n; ++k)
      q[k] = run.query(base + k);
    if (run.memo)
      evaluate_pairs(std::span(q, n), std::span(b, n), std::span(run.memo + base, n));
    else
      evaluate_many(std::span(q, n), std::span(b, n));
    for (std::size_t k = 0; k < n; ++k)
      out.set(base + k, b[k]);
  }
}

std::unique_ptr<BridgeLaw> make_bridge_law(std::string_view name, const BridgeLawOptions& options) {
  for (const auto& r : rows)
    if (r.name == name) return r.make(options);
  throw InputError("bridge law '" + std::string(name) + "': allowed are " + allowed_names());
}

} // namespace wetdem::bridge
