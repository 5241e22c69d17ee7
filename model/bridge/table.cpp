// The tabulated bridge law (bridge/table.hpp): the checks and the entry points. The interpolation kernels
// are in table_kernels.cpp, the per-thread slice cache in table_cache.cpp, the generation in
// table_generate.cpp, the HDF5 file in table_hdf5.cpp.
#include "bridge/table.hpp"

#include "bridge/dimensionless.hpp"
#include "bridge/fast_math.hpp"
#include "bridge/table_cache.hpp"
#include "bridge/table_kernels.hpp"
#include "core/errors.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <string>

namespace wetdem::bridge {

using namespace table_kernels;

namespace {
// The quick validity tests (no strings); on failure the callers run the full checks, which throw.
inline bool finite_positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
inline bool common_inputs_ok(const BridgeQuery& q, double table_angle) { // suction, tension, contact angle
  return std::isfinite(q.suction) && q.suction >= 0.0 && finite_positive(q.surface_tension) &&
         std::abs(q.contact_angle - table_angle) <= 1e-12 && q.contact_angle >= 0.0 &&
         q.contact_angle < 0.5 * std::numbers::pi;
}
inline bool pair_inputs_ok(const BridgeQuery& q) {
  return finite_positive(q.r1) && finite_positive(q.r2) && std::isfinite(q.gap) && q.gap >= 0.0;
}
inline bool in_table(const BridgeTable& t, double k, double s) {
  return k >= 1.0 && k <= t.grid.ratio_max * (1.0 + 1e-12) && s >= t.grid.suction_min * (1.0 - 1e-12) &&
         s <= t.grid.suction_max * (1.0 + 1e-12);
}

void check_in_table(const BridgeTable& t, double k, double s, double contact_angle) {
  const bool inside = std::abs(contact_angle - t.grid.contact_angle) <= 1e-12 && in_table(t, k, s);
  if (inside) return; // the messages below are built only on failure
  require_input(std::abs(contact_angle - t.grid.contact_angle) <= 1e-12, "table law contact angle (rad)",
                contact_angle,
                "must equal the table's contact angle " + std::to_string(t.grid.contact_angle));
  require_input(k >= 1.0 && k <= t.grid.ratio_max * (1.0 + 1e-12), "table law radius ratio r_large / r_small",
                k, "must be <= the table's ratio_max " + std::to_string(t.grid.ratio_max));
  require_input(s >= t.grid.suction_min * (1.0 - 1e-12) && s <= t.grid.suction_max * (1.0 + 1e-12),
                "table law r_small Su / gamma", s,
                "must lie in the table's range [" + std::to_string(t.grid.suction_min) + ", " +
                    std::to_string(t.grid.suction_max) + "]");
}

ScaledState to_scaled(const BridgeState& b) {
  return {b.exists, b.volume, b.force, b.filling_angle_1, b.filling_angle_2, b.neck_radius, b.rupture_gap};
}

std::atomic<std::uint64_t> next_table_id{1};

// The pair memos' owner (PairMemo::owner, bridge/table_kernels.hpp): one id, process-wide, per table law and
// Su / gamma that a run with memos used, so that a memo's key needs no s = Su r_s / gamma. The thread's last
// one answers without the lock (a DEM step's runs share it).
std::uint32_t memo_owner(std::uint64_t law, double su_over_gamma) {
  struct Last {
    std::uint64_t law = 0;
    double su_over_gamma = 0;
    std::uint32_t owner = 0;
  };
  thread_local Last last;
  if (last.owner != 0 && last.law == law && last.su_over_gamma == su_over_gamma) return last.owner;
  static std::mutex mutex;
  static std::map<std::pair<std::uint64_t, double>, std::uint32_t> owners;
  const std::lock_guard lock(mutex);
  const auto [at, added] = owners.try_emplace({law, su_over_gamma}, 0);
  if (added) {
    if (owners.size() >= std::numeric_limits<std::uint32_t>::max())
      throw InputError("table law: more than 2^32 - 2 (law, suction) pairs evaluated with pair memos");
    at->second = static_cast<std::uint32_t>(owners.size());
  }
  last = {law, su_over_gamma, at->second};
  return at->second;
}
} // namespace

ScaledState interpolate_in_slice(const SuctionSlice& slice, double k, double gap) {
  return to_scaled(slice_lookup(slice, {k, 1.0, gap, 1.0, true}));
}

ScaledState interpolate_bridge(const BridgeTable& t, double k, double gap, double s, double contact_angle) {
  check_in_table(t, k, s, contact_angle);
  return to_scaled(direct_lookup(t, s, {k, 1.0, gap, 1.0, true}));
}

TableLaw::TableLaw(BridgeTable table) : table_(std::move(table)), id_(next_table_id++) {}

namespace {
// The batch calls' checks: the quick tests of suction, surface tension and contact angle once per run of
// queries sharing them (Su / gamma once), then the pair's own; `pair` holds the query in units of its smaller
// sphere. false: the query fails a check and goes to evaluate(), which throws the InputError naming it.
struct ScaledQueries {
  struct Pair {
    bool first_small;
    double rs, rl, k, s;
  };
  double suction = std::nan(""), tension = std::nan(""), angle = std::nan(""), su_over_gamma = 0;
  bool run_ok = false;
  Pair pair{};
  // The query's run checks and its pair in units of the smaller sphere, all but the ratio k.
  void scale(const BridgeTable& t, const BridgeQuery& q) {
    if (!(q.suction == suction && q.surface_tension == tension && q.contact_angle == angle)) {
      suction = q.suction;
      tension = q.surface_tension;
      angle = q.contact_angle;
      run_ok = common_inputs_ok(q, t.grid.contact_angle);
      su_over_gamma = q.suction / q.surface_tension;
    }
    pair.first_small = q.r1 <= q.r2;
    // Without a branch: in a polydisperse packing the order of a pair's radii is random.
    pair.rs = select_bits(pair.first_small, q.r1, q.r2);
    pair.rl = select_bits(pair.first_small, q.r2, q.r1);
    pair.s = su_over_gamma * pair.rs;
  }
  // After scale(): the ratio and the pair's checks.
  bool accept_scaled(const BridgeTable& t, const BridgeQuery& q) {
    pair.k = pair.rl / pair.rs;
    return run_ok && pair_inputs_ok(q) && in_table(t, pair.k, pair.s);
  }
  bool accept(const BridgeTable& t, const BridgeQuery& q) {
    scale(t, q);
    return accept_scaled(t, q);
  }
};

// The full checks of evaluate(), in its order: they throw the InputError naming the first bad value.
void check_query(const BridgeTable& t, const BridgeQuery& q) {
  check_rupture_inputs(q.r1, q.r2, q.suction, q.contact_angle, q.surface_tension);
  if (!(std::isfinite(q.gap) && q.gap >= 0.0)) require_non_negative("bridge gap (m)", q.gap);
  const double rs = std::min(q.r1, q.r2);
  check_in_table(t, std::max(q.r1, q.r2) / rs, q.suction / q.surface_tension * rs, q.contact_angle);
}
} // namespace

BridgeState TableLaw::evaluate(const BridgeQuery& q) const {
  if (!(common_inputs_ok(q, table_.grid.contact_angle) && pair_inputs_ok(q))) [[unlikely]]
    check_query(table_, q);
  const bool first_small = q.r1 <= q.r2;
  const double rs = first_small ? q.r1 : q.r2, rl = first_small ? q.r2 : q.r1;
  const double k = rl / rs, s = q.suction / q.surface_tension * rs;
  if (!in_table(table_, k, s)) [[unlikely]]
    check_in_table(table_, k, s, q.contact_angle);
  if (const SuctionSlice* slice = thread_slice_cache().find(table_, id_, s))
    return slice_lookup(*slice, {k, rs, q.gap, q.surface_tension, first_small});
  return direct_lookup(table_, s, {k, rs, q.gap, q.surface_tension, first_small});
}

void TableLaw::evaluate_many(std::span<const BridgeQuery> queries, std::span<BridgeState> out) const {
  require_input(out.size() == queries.size(), "evaluate_many output size", static_cast<double>(out.size()),
                "must equal the number of queries");
  Block block;
  const auto flush = [&] {
    if (block.n > 0) finish_block(table_, block, out.data());
    block.n = 0;
  };
  ScaledQueries scaled;
  SliceRun run{thread_slice_cache()};
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const BridgeQuery& q = queries[i];
    if (!scaled.accept(table_, q)) [[unlikely]] {
      flush();
      out[i] = evaluate(q); // throws evaluate's InputError (the same checks failed)
      run.slice = nullptr;  // (had it not thrown, its cache look-up might have replaced that slice)
      continue;
    }
    const auto [first_small, rs, rl, k, s] = scaled.pair;
    if (!run.holds(s)) {
      if (block.slice && block.slice->suction != s) flush(); // the cache may now rebuild that slice
      run.find(table_, id_, s);
    }
    const SuctionSlice* slice = run.slice;
    if (slice && k == 1.0) { // equal spheres at a cached slice: a short chain, no gain from a block
      out[i] = slice_lookup(*slice, {k, rs, q.gap, q.surface_tension, first_small});
      continue;
    }
    if (slice != block.slice) flush();
    block.slice = slice;
    block.q[block.n] = {k, rs, q.gap, q.surface_tension, first_small};
    block.s[block.n] = s;
    block.index[block.n] = i;
    if (++block.n == block_size) flush();
  }
  flush();
}

void TableLaw::evaluate_run(const PairRun& run, const PairAnswers& answers) const {
  const BridgeQuery common{1.0, 1.0, 0.0, run.suction, run.contact_angle, run.surface_tension};
  if (!run.memo) {
    BridgeLaw::evaluate_run(run, answers); // evaluate_many's blocks
    return;
  }
  PairAnswers out = answers; // the memo path answers no volume (law.hpp)
  out.volume = nullptr;
  if (!common_inputs_ok(common, table_.grid.contact_angle)) [[unlikely]] {
    for (std::size_t k = 0; k < run.n; ++k)
      out.set(k, evaluate(run.query(k))); // throws evaluate's InputError
    return;
  }
  SliceRun slices{thread_slice_cache()};
  const std::uint32_t owner = memo_owner(id_, run.suction / run.surface_tension);
  // A pair its memo does not answer: its checks, then the memo refilled (all of it for a new key).
  const auto refill = [&](std::size_t k) {
    const BridgeQuery q = run.query(k);
    ScaledQueries scaled;
    scaled.scale(table_, q);
    PairMemo& m = *run.memo[k];
    const bool kept_key = m.owner == owner && m.values[memo::key_at(0)] == scaled.pair.rs &&
                          m.values[memo::key_at(1)] == scaled.pair.rl;
    if (!scaled.accept_scaled(table_, q)) [[unlikely]] {
      out.set(k, evaluate(q)); // throws evaluate's InputError (the same checks failed)
      slices.slice = nullptr;
      return;
    }
    const auto [first_small, rs, rl, ratio, s] = scaled.pair;
    const Query query{ratio, rs, q.gap, q.surface_tension, first_small};
    if (!kept_key) {
      m.owner = owner;
      m.values[memo::key_at(0)] = rs;
      m.values[memo::key_at(1)] = rl;
    }
    if (!slices.holds(s)) slices.find(table_, id_, s);
    out.set(k, slices.slice ? fill_memo_from_slice(*slices.slice, m, query, !kept_key)
                            : fill_memo_direct(table_, s, m, query, !kept_key));
  };
  // Batches of memo lookups (table_kernels.hpp memo_lookup_lanes: the memo path does not read the ratio k;
  // the key passed the pair's checks when it was filled); the pairs the memos do not answer are refilled in
  // order.
  MemoLanes lanes{0, 0, nullptr, nullptr, nullptr, nullptr, run.surface_tension, owner};
  bool done[memo_batch];
  for (std::size_t base = 0; base < run.n; base += memo_batch) {
    lanes.n = static_cast<int>(std::min<std::size_t>(memo_batch, run.n - base));
    lanes.prefetch =
        static_cast<int>(std::min<std::size_t>(memo_batch, run.n - std::min(run.n, base + memo_batch)));
    lanes.r1 = run.r1 + base;
    lanes.r2 = run.r2 + base;
    lanes.gap = run.gap + base;
    lanes.memo = run.memo + base;
    const PairAnswers at{out.exists + base,          nullptr,
                         out.force + base,           out.filling_angle_1 + base,
                         out.filling_angle_2 + base, out.rupture_gap + base};
    memo_lookup_lanes(table_, lanes, at, done);
    for (int i = 0; i < lanes.n; ++i)
      if (!done[i]) refill(base + static_cast<std::size_t>(i));
  }
}

void TableLaw::evaluate_pairs(std::span<const BridgeQuery> queries, std::span<BridgeState> out,
                              std::span<PairMemo* const> memos) const {
  require_input(out.size() == queries.size(), "evaluate_pairs output size", static_cast<double>(out.size()),
                "must equal the number of queries");
  require_input(memos.size() == queries.size(), "evaluate_pairs memo count",
                static_cast<double>(memos.size()), "must equal the number of queries");
  // Runs of queries sharing suction, contact angle and surface tension, in chunks of arrays for
  // evaluate_run().
  constexpr std::size_t chunk = 64;
  double r1[chunk], r2[chunk], gap[chunk], force[chunk], a1[chunk], a2[chunk], rupture[chunk];
  bool exists[chunk];
  const PairAnswers answers{exists, nullptr, force, a1, a2, rupture}; // no volume on the memo path
  for (std::size_t base = 0; base < queries.size();) {
    const BridgeQuery& q0 = queries[base];
    std::size_t n = 0;
    for (; n < chunk && base + n < queries.size(); ++n) {
      const BridgeQuery& q = queries[base + n];
      if (!(q.suction == q0.suction && q.contact_angle == q0.contact_angle &&
            q.surface_tension == q0.surface_tension))
        break;
      r1[n] = q.r1;
      r2[n] = q.r2;
      gap[n] = q.gap;
    }
    const PairRun run{n, r1, r2, gap, q0.suction, q0.contact_angle, q0.surface_tension, memos.data() + base};
    evaluate_run(run, answers);
    for (std::size_t k = 0; k < n; ++k) {
      BridgeState& b = out[base + k];
      b.exists = exists[k];
      b.volume = 0.0;
      b.force = force[k];
      b.filling_angle_1 = a1[k];
      b.filling_angle_2 = a2[k];
      b.neck_radius = 0.0;
      b.rupture_gap = rupture[k];
    }
    base += n;
  }
}

int TableLaw::pair_memo_values() const {
  return memo::size;
}

double TableLaw::rupture_gap(double r1, double r2, double suction, double contact_angle,
                             double surface_tension) const {
  check_rupture_inputs(r1, r2, suction, contact_angle, surface_tension);
  const double rs = std::min(r1, r2);
  const double k = std::max(r1, r2) / rs, s = suction / surface_tension * rs;
  check_in_table(table_, k, s, contact_angle);
  return rs * scaled_rupture_gap(table_, k, s);
}

} // namespace wetdem::bridge
