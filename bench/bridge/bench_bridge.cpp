// Cost of one bridge evaluation for each law over the fixed, deterministic query sets of query_sets.hpp
// (mixed, fixed_suction, monodisperse, polydisperse, bidisperse). Runs are named bridge/<set>/<law>[/many];
// under each the ratio reporter prints its time as a ratio to the first run of its set (toroidal, whose code
// this work does not touch: a load-independent yardstick measured side by side in the same process). `/many`
// runs call evaluate_many on the whole set (the capillary network's batch call), `/pairs` runs evaluate_pairs
// with a memo per query (the DEM step's call), cost reported per query. The
// table law reads WETDEM_BRIDGE_TABLE if set, else generates the default table in-process first.
#include "bridge/law.hpp"
#include "bridge/table.hpp"
#include "core/errors.hpp"
#include "query_sets.hpp"
#include "ratio_reporter.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {
using namespace wetdem::bridge;
using wetdem::bench::QuerySet;

std::unique_ptr<BridgeLaw> make_law(const std::string& name) {
  if (name != "table") return make_bridge_law(name);
  static const BridgeTable table = [] {
    const char* file = std::getenv("WETDEM_BRIDGE_TABLE");
    return file ? read_bridge_table(file) : generate_bridge_table(BridgeTableGrid{});
  }();
  return std::make_unique<TableLaw>(table);
}

// The queries of `set` the law accepts (the regression laws refuse bridges outside their V / R^3 range).
std::vector<BridgeQuery> accepted(const BridgeLaw& law, QuerySet set) {
  std::vector<BridgeQuery> qs;
  for (const auto& q : wetdem::bench::make_queries(set))
    try {
      law.evaluate(q);
      qs.push_back(q);
    } catch (const wetdem::InputError&) {
    }
  return qs;
}

void run_law(benchmark::State& state, const std::string& name, QuerySet set) {
  const auto law = make_law(name);
  const std::vector<BridgeQuery> qs = accepted(*law, set);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(law->evaluate(qs[i]));
    i = i + 1 == qs.size() ? 0 : i + 1;
  }
  state.counters["queries"] = static_cast<double>(qs.size());
  state.counters["batch"] = 1;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// evaluate_many over the whole set per iteration; time per query (the set size is divided out).
void run_law_many(benchmark::State& state, const std::string& name, QuerySet set) {
  const auto law = make_law(name);
  const std::vector<BridgeQuery> qs = accepted(*law, set);
  std::vector<BridgeState> out(qs.size());
  for (auto _ : state) {
    law->evaluate_many(qs, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["queries"] = static_cast<double>(qs.size());
  state.counters["batch"] = static_cast<double>(qs.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * qs.size()));
}

// evaluate_pairs over the whole set per iteration, every query a pair with its memo (as in the DEM step's
// capillary update); time per query. drift = 0: the same gaps each time (every lookup through its memo, the
// best case). drift > 0: each pair's gap walks a triangle of +-8 drift D_rupt over 32 iterations (a quasi-
// static relaxation moves gaps by much less than 1e-3 D_rupt a step), so stencils change as in a DEM run.
void run_law_pairs(benchmark::State& state, const std::string& name, QuerySet set, double drift) {
  const auto law = make_law(name);
  const std::vector<BridgeQuery> base = accepted(*law, set);
  constexpr int cycle = 32;
  std::vector<std::vector<BridgeQuery>> steps(cycle, base);
  for (int c = 0; c < cycle; ++c)
    for (std::size_t i = 0; i < base.size(); ++i) {
      const BridgeQuery& q = base[i];
      const double rupt = law->rupture_gap(q.r1, q.r2, q.suction, q.contact_angle, q.surface_tension);
      const double tri = c < cycle / 2 ? c : cycle - c; // 0 .. 16 .. 1
      steps[static_cast<std::size_t>(c)][i].gap = std::max(0.0, q.gap + drift * rupt * (tri - 8.0));
    }
  std::vector<PairMemo> memo(base.size());
  std::vector<PairMemo*> memo_of;
  for (auto& m : memo)
    memo_of.push_back(&m);
  std::vector<BridgeState> out(base.size());
  std::size_t c = 0;
  for (auto _ : state) {
    law->evaluate_pairs(steps[c], out, memo_of);
    c = c + 1 == cycle ? 0 : c + 1;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["queries"] = static_cast<double>(base.size());
  state.counters["batch"] = static_cast<double>(base.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * base.size()));
}

void register_all() {
  const std::pair<const char*, QuerySet> sets[] = {{"mixed", QuerySet::mixed},
                                                   {"fixed_suction", QuerySet::fixed_suction},
                                                   {"monodisperse", QuerySet::monodisperse},
                                                   {"polydisperse", QuerySet::polydisperse},
                                                   {"bidisperse", QuerySet::bidisperse}};
  for (const auto& [set_name, set] : sets) {
    const std::string prefix = std::string("bridge/") + set_name + "/";
    benchmark::RegisterBenchmark((prefix + "toroidal").c_str(), run_law, std::string("toroidal"), set);
    benchmark::RegisterBenchmark((prefix + "table").c_str(), run_law, std::string("table"), set);
    benchmark::RegisterBenchmark((prefix + "table/many").c_str(), run_law_many, std::string("table"), set);
    benchmark::RegisterBenchmark((prefix + "table/pairs").c_str(), run_law_pairs, std::string("table"), set,
                                 0.0);
    benchmark::RegisterBenchmark((prefix + "table/pairs-drift").c_str(), run_law_pairs, std::string("table"),
                                 set, 1e-3);
    benchmark::RegisterBenchmark((prefix + "young-laplace").c_str(), run_law, std::string("young-laplace"),
                                 set);
    if (set == QuerySet::mixed)
      for (const char* law : {"willett", "rabinovich", "mikami"})
        benchmark::RegisterBenchmark((prefix + law).c_str(), run_law, std::string(law), set);
  }
}
} // namespace

int main(int argc, char** argv) {
  register_all();
  // Per-query CPU time and its ratio to the first run of the same set (bridge/<set>/...).
  return wetdem::bench::run_with_ratios(argc, argv, wetdem::bench::RatioMeasure::cpu_per_batch_item);
}
