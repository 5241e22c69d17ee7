#include "bridge/law.hpp"
#include "bridge/regression.hpp"
#include "bridge/table.hpp"
#include "bridge/toroidal.hpp"
#include "bridge/young_laplace.hpp"
#include "core/errors.hpp"

#include <utility>

namespace wetdem::bridge {

const std::vector<std::string>& bridge_law_names() {
  static const std::vector<std::string> names{"young-laplace", "table",      "toroidal",
                                              "willett",       "rabinovich", "mikami"};
  return names;
}

namespace {
std::string allowed_names() {
  std::string list;
  for (const auto& n : bridge_law_names())
    list += (list.empty() ? "" : ", ") + n;
  return list;
}
} // namespace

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

std::unique_ptr<BridgeLaw> make_bridge_law(std::string_view name, const BridgeLawOptions& options) {
  if (name == "toroidal") return std::make_unique<ToroidalLaw>();
  if (name == "young-laplace") return std::make_unique<YoungLaplaceLaw>();
  if (name == "table") return std::make_unique<TableLaw>(read_bridge_table(options.table_file));
  for (const auto& [n, kind] :
       {std::pair{"willett", Regression::willett}, std::pair{"rabinovich", Regression::rabinovich},
        std::pair{"mikami", Regression::mikami}}) {
    if (name != n) continue;
    if (options.volume_law != "toroidal" && options.volume_law != "young-laplace")
      throw InputError("bridge volume law '" + options.volume_law + "' for " + std::string(name) +
                       ": allowed are toroidal, young-laplace");
    BridgeLawOptions inner = options;
    return std::make_unique<RegressionLaw>(kind, make_bridge_law(options.volume_law, inner));
  }
  for (const auto& n : bridge_law_names())
    if (name == n)
      throw InputError("bridge law '" + std::string(name) + "' is not available in this build yet");
  throw InputError("bridge law '" + std::string(name) + "': allowed are " + allowed_names());
}

} // namespace wetdem::bridge
