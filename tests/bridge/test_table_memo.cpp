// The table law's pair memos (law.hpp PairMemo, TableLaw::evaluate_pairs): a DEM-like sequence of steps in
// which gaps drift within and across w intervals, bridges rupture and form, radii change, the suction changes
// and memos are handed to other pairs (a Verlet list rebuilt) gives bit for bit what evaluate() gives, on
// equal spheres (the slice shortcut), on two sizes (slices) and on a continuous size distribution (the direct
// path); bad queries throw evaluate's error; the default of other laws ignores the memos.
#include "bridge/law.hpp"
#include "bridge/table.hpp"
#include "bridge/table_kernels.hpp"
#include "core/errors.hpp"
#include "test_util.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <span>
#include <string>
#include <vector>

using namespace wetdem;
using namespace wetdem::bridge;
using wetdem::bridge::test::small_table;

namespace {

// Every field the memo path answers: all but the volume and the neck radius, which the table law's
// evaluate_pairs leaves 0 (law.hpp).
bool same_memo_fields(const BridgeState& a, const BridgeState& b) {
  return a.exists == b.exists && a.force == b.force && a.filling_angle_1 == b.filling_angle_1 &&
         a.filling_angle_2 == b.filling_angle_2 && a.rupture_gap == b.rupture_gap;
}
// An answer of evaluate_pairs against evaluate's: the memo path's fields bitwise, the other two 0.
bool same_as_memo_path(const BridgeState& pairs, const BridgeState& single) {
  return same_memo_fields(pairs, single) && pairs.volume == 0.0 && pairs.neck_radius == 0.0;
}
bool same(const BridgeState& a, const BridgeState& b) {
  return same_memo_fields(a, b) && a.volume == b.volume && a.neck_radius == b.neck_radius;
}

struct Pair {
  double r1, r2, fraction; // gap = fraction * rupture gap of the pair (> 1: ruptured)
};

// Pairs of radii from `sizes` (continuous: every radius its own), gap fractions spread over [0, 1.1].
std::vector<Pair> make_pairs(int n, bool continuous, const std::vector<double>& sizes, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Pair> pairs;
  for (int i = 0; i < n; ++i) {
    const auto pick = [&] {
      return continuous ? 1.0 + 1.9 * u(rng)
                        : sizes[static_cast<std::size_t>(u(rng) * static_cast<double>(sizes.size()))];
    };
    const double f = u(rng) < 0.2 ? 0.0 : 1.1 * u(rng); // a fifth in contact (w = 1)
    pairs.push_back({pick(), pick(), f});
  }
  return pairs;
}

// Steps of a DEM-like run: every pair queried each step, the gaps drifting by up to `drift` of the rupture
// gap per step; at step 20 the memos are rotated among the pairs (a rebuilt Verlet list) and at step 30 the
// suction changes. Counts the results that differ from evaluate() on a law with no memos.
std::size_t run_steps(const std::vector<Pair>& start, double drift, std::mt19937_64& rng, int& existing) {
  TableLaw law(small_table()), reference(small_table());
  std::vector<Pair> pairs = start;
  std::vector<PairMemo> memo(pairs.size());
  std::vector<PairMemo*> memo_of(pairs.size());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t differ = 0;
  existing = 0;
  for (int step = 0; step < 40; ++step) {
    const double su = step < 30 ? 20.0 : 7.0;
    std::vector<BridgeQuery> qs;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      Pair& pr = pairs[p];
      pr.fraction = std::max(0.0, pr.fraction + drift * u(rng));
      qs.push_back({pr.r1, pr.r2, pr.fraction * law.rupture_gap(pr.r1, pr.r2, su, 0.3, 1.0), su, 0.3, 1.0});
      memo_of[p] = &memo[step < 20 ? p : (p + 7) % pairs.size()];
    }
    std::vector<BridgeState> out(qs.size());
    law.evaluate_pairs(qs, out, memo_of);
    for (std::size_t p = 0; p < qs.size(); ++p) {
      const BridgeState ref = reference.evaluate(qs[p]);
      differ += same_as_memo_path(out[p], ref) ? 0 : 1;
      existing += ref.exists ? 1 : 0;
    }
  }
  return differ;
}
} // namespace

TEST_CASE("table evaluate_pairs equals evaluate bitwise through every memo state", "[bridge][table]") {
  // Exact equality (every field but the volume and the neck radius, left 0): a memo holds the rupture gap and
  // the very values along_ratio() computes for the stencil, and the last contraction performs the same
  // operations.
  // Drifts of 1e-4 (mostly hits) to 0.05 (the stencil moving most steps) of the rupture gap per step; equal
  // spheres, two sizes and continuous radii.
  std::mt19937_64 rng(12345);
  for (const auto& [name, continuous, sizes] : {std::tuple{"equal", false, std::vector<double>{1.3}},
                                                std::tuple{"two sizes", false, std::vector<double>{1.0, 2.2}},
                                                std::tuple{"continuous", true, std::vector<double>{}}})
    for (const double drift : {1e-4, 1e-2, 5e-2}) {
      const std::vector<Pair> pairs = make_pairs(300, continuous, sizes, rng);
      int existing = 0;
      INFO(name << ", drift " << drift);
      CHECK(run_steps(pairs, drift, rng, existing) == 0);
      CHECK(existing > 300 * 40 / 2); // most queries are bridges, some are past rupture
      CHECK(existing < 300 * 40);
    }
}

TEST_CASE("table evaluate_pairs: batched memo lookups equal evaluate bitwise for any split into calls",
          "[bridge][table]") {
  // The memo lookups run in batches (table_kernels.hpp MemoBatch: vector lanes, padding lanes past the
  // queries, lanes refilled in order). The same pairs and steps handed over in calls of 1, 15, 16, 17 and 33
  // queries (batch boundaries anywhere, a call shorter than a batch), with ruptured, touching (gap 0) and
  // refilled pairs mixed in each batch, give evaluate()'s results bit for bit (but the volume and the neck
  // radius, 0).
  std::mt19937_64 rng(777);
  const std::vector<Pair> start = make_pairs(200, true, {}, rng);
  TableLaw law(small_table()), reference(small_table());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const std::size_t call :
       {std::size_t{1}, std::size_t{15}, std::size_t{16}, std::size_t{17}, std::size_t{33}}) {
    std::vector<Pair> pairs = start;
    std::vector<PairMemo> memo(pairs.size());
    std::size_t differ = 0, hits = 0;
    for (int step = 0; step < 12; ++step) {
      std::vector<BridgeQuery> qs;
      std::vector<PairMemo*> memo_of;
      for (std::size_t p = 0; p < pairs.size(); ++p) {
        Pair& pr = pairs[p];
        pr.fraction = std::max(0.0, pr.fraction + (step % 4 == 3 ? 0.05 : 1e-4) * u(rng));
        qs.push_back(
            {pr.r1, pr.r2, pr.fraction * law.rupture_gap(pr.r1, pr.r2, 20.0, 0.3, 1.0), 20.0, 0.3, 1.0});
        memo_of.push_back(&memo[p]);
      }
      std::vector<BridgeState> out(qs.size());
      for (std::size_t lo = 0; lo < qs.size(); lo += call) {
        const std::size_t n = std::min(call, qs.size() - lo);
        const std::vector<int> tags_before = [&] {
          std::vector<int> t;
          for (std::size_t i = lo; i < lo + n; ++i)
            t.push_back(memo[i].tag);
          return t;
        }();
        law.evaluate_pairs(std::span(qs).subspan(lo, n), std::span(out).subspan(lo, n),
                           std::span<PairMemo* const>(memo_of).subspan(lo, n));
        for (std::size_t i = lo; i < lo + n; ++i)
          hits += memo[i].tag == tags_before[i - lo] && memo[i].tag >= 0 ? 1 : 0;
      }
      for (std::size_t p = 0; p < qs.size(); ++p) {
        const BridgeState ref = reference.evaluate(qs[p]);
        differ += same_as_memo_path(out[p], ref) ? 0 : 1;
      }
    }
    INFO("queries per call " << call);
    CHECK(differ == 0);
    CHECK(hits > 200 * 12 / 2); // most lookups answered by the memo (the batch path), not refilled
  }
}

TEST_CASE("table evaluate_pairs reads the memo: the equality above is not the refill path alone",
          "[bridge][table]") {
  // White-box: the same queries again with the memos' interpolated values doubled change every bridge that
  // is looked up through its memo (the key and stencil unchanged), and none past rupture.
  TableLaw law(small_table());
  std::vector<BridgeQuery> qs;
  for (const double r2 : {1.0, 1.4, 2.1})
    for (const double f : {0.0, 0.5, 0.9, 1.2})
      qs.push_back({1.0, r2, f * law.rupture_gap(1.0, r2, 20.0, 0.3, 1.0), 20.0, 0.3, 1.0});
  std::vector<PairMemo> memo(qs.size());
  std::vector<PairMemo*> memo_of;
  for (auto& m : memo)
    memo_of.push_back(&m);
  std::vector<BridgeState> first(qs.size()), again(qs.size());
  law.evaluate_pairs(qs, first, memo_of);
  REQUIRE(law.pair_memo_values() == table_kernels::memo::size); // the layout read below
  for (auto& m : memo)
    for (int node = 0; node < 4; ++node)
      for (int field = 0; field < table_kernels::memo::row_fields; ++field)
        m.values[table_kernels::memo::value(node, field)] *= 2.0;
  law.evaluate_pairs(qs, again, memo_of);
  for (std::size_t i = 0; i < qs.size(); ++i) {
    INFO("query " << i);
    CHECK(first[i].exists == (i % 4 != 3));
    CHECK(same_memo_fields(first[i], again[i]) == !first[i].exists);
  }
}

TEST_CASE("table evaluate_pairs: a bad query throws evaluate's InputError; counts are checked",
          "[bridge][table]") {
  TableLaw law(small_table());
  std::vector<BridgeQuery> qs(10, BridgeQuery{1.0, 1.5, 0.01, 10.0, 0.3, 1.0});
  std::vector<BridgeState> out(qs.size());
  std::vector<PairMemo> memo(qs.size());
  std::vector<PairMemo*> memo_of;
  for (auto& m : memo)
    memo_of.push_back(&m);
  law.evaluate_pairs(qs, out, memo_of); // fills the memos
  qs[4] = {1.0, 5.0, 0.01, 10.0, 0.3, 1.0};
  std::string single;
  try {
    law.evaluate(qs[4]);
  } catch (const InputError& e) {
    single = e.what();
  }
  CHECK(single.find("ratio") != std::string::npos);
  CHECK_THROWS_WITH(law.evaluate_pairs(qs, out, memo_of), single);
  memo_of.pop_back();
  CHECK_THROWS_WITH(law.evaluate_pairs(qs, out, memo_of), Catch::Contains("memo count"));
}

TEST_CASE("evaluate_pairs of a law without memos is its evaluate_many", "[bridge]") {
  const auto law = make_bridge_law("toroidal");
  const std::vector<BridgeQuery> qs{{1e-4, 2e-4, 1e-6, 1000.0}, {1e-4, 1e-4, 0.0, 3000.0}};
  std::vector<PairMemo> memo(2);
  std::vector<PairMemo*> memo_of{&memo[0], &memo[1]};
  std::vector<BridgeState> out(2);
  law->evaluate_pairs(qs, out, memo_of);
  for (std::size_t i = 0; i < qs.size(); ++i)
    CHECK(same(out[i], law->evaluate(qs[i])));
  CHECK(memo[0].owner == 0); // untouched
}
