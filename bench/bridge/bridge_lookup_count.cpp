// A fixed number of bridge lookups, for instruction counts under callgrind (load-independent, unlike time):
//   bridge_lookup_count LAW SET MODE COUNT [TABLE_FILE]
// LAW a bridge law name, SET mixed | fixed_suction | monodisperse | polydisperse (query_sets.hpp), MODE
// evaluate | many (evaluate_many over the set) | pairs (evaluate_pairs over the set, a memo per query and the
// same gaps each time: every lookup through its memo), COUNT lookups (rounded up to whole sets for `many`).
// Cost per lookup = (instructions at COUNT - instructions at COUNT 0) / COUNT: the difference removes the
// set-up. It uses only the public law interface, so the same binary measures another build of libwetdem
// (LD_LIBRARY_PATH).
#include "bridge/law.hpp"
#include "query_sets.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: bridge_lookup_count LAW SET evaluate|many|pairs COUNT [TABLE_FILE]\n");
    return 2;
  }
  wetdem::bridge::BridgeLawOptions options;
  if (argc > 5) options.table_file = argv[5];
  const auto law = wetdem::bridge::make_bridge_law(argv[1], options);
  const std::vector<wetdem::bridge::BridgeQuery> qs =
      wetdem::bench::make_queries(wetdem::bench::query_set(argv[2]));
  const std::string mode = argv[3];
  const long count = std::atol(argv[4]);
  std::vector<wetdem::bridge::BridgeState> out(qs.size());
  double sum = 0;
  // Warm-up outside the count (both runs do it): the slice cache and young-laplace's branch cache fill here.
  std::vector<wetdem::bridge::PairMemo> memo(qs.size());
  std::vector<wetdem::bridge::PairMemo*> memo_of;
  for (auto& m : memo)
    memo_of.push_back(&m);
  law->evaluate_many(qs, out);
  law->evaluate_pairs(qs, out, memo_of);
  for (const auto& q : qs)
    sum += law->evaluate(q).force;
  if (mode == "many" || mode == "pairs") {
    for (long done = 0; done < count; done += static_cast<long>(qs.size())) {
      if (mode == "many")
        law->evaluate_many(qs, out);
      else
        law->evaluate_pairs(qs, out, memo_of);
      sum += out[0].force;
    }
  } else {
    for (long i = 0; i < count; ++i)
      sum += law->evaluate(qs[static_cast<std::size_t>(i) % qs.size()]).force;
  }
  std::printf("%.17g\n", sum);
  return 0;
}
