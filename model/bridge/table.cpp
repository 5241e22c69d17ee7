#include "bridge/table.hpp"

#include "bridge/dimensionless.hpp"
#include "bridge/fast_math.hpp"
#include "core/errors.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <iterator>
#include <numbers>
#include <string>

namespace wetdem::bridge {

namespace {
// A 4-point stencil on a uniform axis: first node and Lagrange weights at x (clamped into the axis).
struct Stencil {
  int first;
  double weight[4];
};

inline Stencil stencil(const Axis& a, double x) {
  const double u = (x - a.lo) * a.inverse_step();
  // u >= 0 inside the axis, where truncation is floor; the clamp keeps the stencil inside at both ends.
  const int i = std::clamp(static_cast<int>(u) - 1, 0, a.n - 4);
  const double t = u - i; // position within the stencil, in [0, 3] inside the axis
  constexpr double sixth = 1.0 / 6.0;
  Stencil s;
  s.first = i;
  s.weight[0] = -(t - 1.0) * (t - 2.0) * (t - 3.0) * sixth;
  s.weight[1] = t * (t - 2.0) * (t - 3.0) * 0.5;
  s.weight[2] = -t * (t - 1.0) * (t - 3.0) * 0.5;
  s.weight[3] = t * (t - 1.0) * (t - 2.0) * sixth;
  return s;
}

// The one combination every lookup path uses (same operations, same order: bitwise identical results).
inline double combine(const double w[4], double a, double b, double c, double d) {
  return w[0] * a + w[1] * b + w[2] * c + w[3] * d;
}

constexpr int nf = BridgeTable::fields;
constexpr int row_values = 4 * nf; // one ratio row of a stencil: 4 w nodes x all fields, contiguous

// out[j] = combine(w, v[j], v[j + stride], v[j + 2 stride], v[j + 3 stride]) for j < count: the stencil in
// ln s applied to `count` contiguous node values (an independent loop: vectorised, same rounding per
// element).
template <int count>
inline void contract(const double w[4], const double* v, std::size_t stride, double* out) {
  for (int j = 0; j < count; ++j)
    out[j] = combine(w, v[j], v[j + stride], v[j + 2 * stride], v[j + 3 * stride]);
}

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

// The (ratio, w) rows at one suction, computed from the table on the fly: D_rupt* of fine ratio row ik and
// the 20 values of ratio row ik from w node iw0 on.
struct DirectRows {
  const BridgeTable* t = nullptr;
  Stencil ss, sr; // in ln s on the node and on the rupture grid
  DirectRows() = default;
  DirectRows(const BridgeTable& table, double s) : t(&table) {
    const double ln_s = fast_log(s);
    ss = stencil(t->ln_suction, ln_s);
    sr = stencil(t->rupture_ln_suction, ln_s);
  }
  double rupture(int ik) const {
    const double* r = &t->rupture[static_cast<std::size_t>(ik) * t->rupture_ln_suction.n + sr.first];
    return combine(sr.weight, r[0], r[1], r[2], r[3]);
  }
  const double* row(int ik, int iw0, double* buffer) const {
    contract<row_values>(ss.weight, &t->nodes[t->node(ik, ss.first, 0, iw0)],
                         static_cast<std::size_t>(t->w.n) * nf, buffer);
    return buffer;
  }
};

// The same rows read from a suction slice (built by make_suction_slice with the same contractions).
struct SliceRows {
  const SuctionSlice* slice = nullptr;
  double rupture(int ik) const { return slice->rupture[static_cast<std::size_t>(ik)]; }
  const double* row(int ik, int iw0, double*) const {
    return &slice->nodes[(static_cast<std::size_t>(ik) * slice->table->w.n + iw0) * nf];
  }
};

// D_rupt* at ln k = x (k == 1, equal spheres: the first row; a stencil there has weights 1, 0, 0, 0).
template <class Rows>
inline double rupture_at(const BridgeTable& t, const Rows& rows, bool unit_ratio, double x) {
  if (unit_ratio) return rows.rupture(0);
  const Stencil sr = stencil(t.rupture_ln_ratio, x);
  return combine(sr.weight, rows.rupture(sr.first), rows.rupture(sr.first + 1), rows.rupture(sr.first + 2),
                 rows.rupture(sr.first + 3));
}

// One query in units of the smaller sphere rs <= rl = k rs (SI gap, surface tension gamma), and its lookup
// in two phases: plan (ratio, rupture gap, w stencil: the long dependency chain of logs, a division and a
// square root) and finish (the contractions). A batch plans several queries before finishing them, so the
// processor overlaps their chains; one query plans then finishes: the same operations either way.
struct Query {
  double k, rs, gap, gamma;
  bool first_small;
};
struct Plan {
  bool unit_ratio, exists;
  double x;       // ln k (0 for equal spheres)
  double rupture; // SI
  Stencil sk, sw;
};

template <class Rows>
[[gnu::always_inline]] inline Plan plan(const BridgeTable& t, const Rows& rows, const Query& q) {
  Plan p;
  p.unit_ratio = q.k == 1.0;
  p.x = p.unit_ratio ? 0.0 : fast_log(q.k);
  p.rupture = q.rs * rupture_at(t, rows, p.unit_ratio, p.x);
  p.exists = !(q.gap > p.rupture);
  if (!p.exists) return p;
  p.sw = stencil(t.w, std::sqrt(1.0 - q.gap / p.rupture));
  if (!p.unit_ratio) p.sk = stencil(t.ln_ratio, p.x);
  return p;
}

// The 20 values (4 w nodes x all fields, from node iw0) interpolated in ratio; equal spheres (k == 1
// exactly) skip the ratio stencil: it would reproduce the first row exactly.
template <class Rows>
[[gnu::always_inline]] inline const double* along_ratio(const Rows& rows, bool unit_ratio, const Stencil& sk,
                                                        int iw0, double (&buffer)[5][row_values]) {
  if (unit_ratio) return rows.row(0, iw0, buffer[0]);
  const double* r0 = rows.row(sk.first, iw0, buffer[0]);
  const double* r1 = rows.row(sk.first + 1, iw0, buffer[1]);
  const double* r2 = rows.row(sk.first + 2, iw0, buffer[2]);
  const double* r3 = rows.row(sk.first + 3, iw0, buffer[3]);
  for (int j = 0; j < row_values; ++j)
    buffer[4][j] = combine(sk.weight, r0[j], r1[j], r2[j], r3[j]);
  return buffer[4];
}

// The last contraction (along w) of an existing bridge and its scaling to SI.
[[gnu::always_inline]] inline BridgeState from_row(const double* along_k, const Stencil& sw, double rupture,
                                                   const Query& q) {
  double f[nf];
  for (int i = 0; i < 4; ++i) // fields 0-3 as one vector, then field 4 (the loop of 5 is not vectorised)
    f[i] = combine(sw.weight, along_k[i], along_k[nf + i], along_k[2 * nf + i], along_k[3 * nf + i]);
  f[4] = combine(sw.weight, along_k[4], along_k[nf + 4], along_k[2 * nf + 4], along_k[3 * nf + 4]);
  BridgeState out;
  out.rupture_gap = rupture;
  out.exists = true;
  out.volume = (f[0] * f[0]) * (f[0] * f[0]) * (q.rs * q.rs * q.rs);
  out.force = (f[1] * f[1]) * (q.gamma * q.rs);
  out.filling_angle_1 = q.first_small ? f[2] : f[3];
  out.filling_angle_2 = q.first_small ? f[3] : f[2];
  out.neck_radius = f[4] * q.rs;
  return out;
}

template <class Rows>
[[gnu::always_inline]] inline BridgeState finish(const Rows& rows, const Plan& p, const Query& q) {
  if (!p.exists) {
    BridgeState out;
    out.rupture_gap = p.rupture;
    return out;
  }
  double buffer[5][row_values];
  return from_row(along_ratio(rows, p.unit_ratio, p.sk, p.sw.first, buffer), p.sw, p.rupture, q);
}

// The pair memo (law.hpp PairMemo) of the table law: key {r_s, r_l, s}; values[0] the rupture gap (SI),
// values[1] ln k, values[2..21] along_ratio() of the w stencil starting at node `tag` (-1: none held).
constexpr int memo_rupture = 0, memo_ln_ratio = 1, memo_row = 2;
static_assert(memo_row + row_values <= static_cast<int>(std::size(PairMemo{}.values)));

// The lookups, each compiled twice where GCC targets x86-64: for AVX2 (4 doubles a vector: the direct path's
// 3-D contraction takes half the instructions) and for the baseline, picked at load time by the CPU. Neither
// uses FMA (avx2 does not imply fma; table.cpp is built with -ffp-contract=off) and the element operations
// and their order are the same, so both round identically: the results do not depend on the CPU.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define WETDEM_TABLE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WETDEM_TABLE_CLONES
#endif
WETDEM_TABLE_CLONES BridgeState direct_lookup(const BridgeTable& t, double s, const Query& q) {
  const DirectRows rows(t, s);
  return finish(rows, plan(t, rows, q), q);
}
WETDEM_TABLE_CLONES BridgeState slice_lookup(const SuctionSlice& slice, const Query& q) {
  const SliceRows rows{&slice};
  return finish(rows, plan(*slice.table, rows, q), q);
}

// Through the pair's memo (key already matched): true with `out` set when the rupture gap decides or the w
// stencil's first node is the memo's, false when the memo must be refilled.
WETDEM_TABLE_CLONES bool memo_lookup(const BridgeTable& t, const PairMemo& m, const Query& q,
                                     BridgeState& out) {
  const double rupture = m.values[memo_rupture];
  if (q.gap > rupture) {
    out = BridgeState{};
    out.rupture_gap = rupture;
    return true;
  }
  const Stencil sw = stencil(t.w, std::sqrt(1.0 - q.gap / rupture));
  if (sw.first != m.tag) return false;
  out = from_row(m.values + memo_row, sw, rupture, q);
  return true;
}

// Refills the memo from the rows (all of it for a new key, else the stencil's values) and looks up: the
// operations of plan() and finish(), so bitwise their result.
template <class Rows>
[[gnu::always_inline]] inline BridgeState fill_memo(const BridgeTable& t, const Rows& rows, PairMemo& m,
                                                    const Query& q, bool new_key) {
  Plan p;
  if (new_key) {
    p = plan(t, rows, q);
    m.values[memo_rupture] = p.rupture;
    m.values[memo_ln_ratio] = p.x;
  } else {
    p.unit_ratio = q.k == 1.0;
    p.x = m.values[memo_ln_ratio];
    p.rupture = m.values[memo_rupture];
    p.exists = !(q.gap > p.rupture);
    if (p.exists) {
      p.sw = stencil(t.w, std::sqrt(1.0 - q.gap / p.rupture));
      if (!p.unit_ratio) p.sk = stencil(t.ln_ratio, p.x);
    }
  }
  m.tag = -1;
  if (!p.exists) return finish(rows, p, q);
  double buffer[5][row_values];
  const double* a = along_ratio(rows, p.unit_ratio, p.sk, p.sw.first, buffer);
  std::copy(a, a + row_values, m.values + memo_row);
  m.tag = p.sw.first;
  return from_row(m.values + memo_row, p.sw, p.rupture, q);
}
WETDEM_TABLE_CLONES BridgeState fill_memo_from_slice(const SuctionSlice& slice, PairMemo& m, const Query& q,
                                                     bool new_key) {
  return fill_memo(*slice.table, SliceRows{&slice}, m, q, new_key);
}
WETDEM_TABLE_CLONES BridgeState fill_memo_direct(const BridgeTable& t, double s, PairMemo& m, const Query& q,
                                                 bool new_key) {
  return fill_memo(t, DirectRows(t, s), m, q, new_key);
}

// A block of queries: all at one slice, or all direct (suction s[i] each); results to out[index[i]].
constexpr int block_size = 8;
struct Block {
  int n = 0;
  const SuctionSlice* slice = nullptr; // nullptr: the direct path
  Query q[block_size];
  double s[block_size];
  std::size_t index[block_size];
};
WETDEM_TABLE_CLONES void finish_block(const BridgeTable& t, const Block& b, BridgeState* out) {
  Plan p[block_size];
  if (b.slice) {
    const SliceRows rows{b.slice};
    for (int i = 0; i < b.n; ++i)
      p[i] = plan(t, rows, b.q[i]);
    for (int i = 0; i < b.n; ++i)
      out[b.index[i]] = finish(rows, p[i], b.q[i]);
    return;
  }
  DirectRows rows[block_size];
  for (int i = 0; i < b.n; ++i) {
    rows[i] = DirectRows(t, b.s[i]);
    p[i] = plan(t, rows[i], b.q[i]);
  }
  for (int i = 0; i < b.n; ++i)
    out[b.index[i]] = finish(rows[i], p[i], b.q[i]);
}

ScaledState to_scaled(const BridgeState& b) {
  return {b.exists, b.volume, b.force, b.filling_angle_1, b.filling_angle_2, b.neck_radius, b.rupture_gap};
}

// Per-thread cache of slices: a suction s = Su r_s / gamma gets its slice once `slice_after` lookups at it
// have been counted (a DEM step evaluates all bridges at one Su: one s per particle size, so a mono-, bi- or
// tridisperse packing keeps one slice per size); lookups at other suctions take the direct path. Both paths
// give identical results, so what the cache holds changes only the cost. A continuous size distribution has
// an s per particle: the counts of its suctions push each other out and its lookups stay direct.
struct SliceCache {
  static constexpr int slots = 4; // slices kept (least recently used replaced)
  static constexpr int sets = 16; // suctions being counted: 2-way set-associative by a hash of s
  static constexpr int slice_after = 64;
  static constexpr std::uint64_t in_use = 1024;
  struct Candidate {
    std::uint64_t id = 0, used = 0;
    double s = 0;
    int count = 0;
  };
  SuctionSlice slice[slots];
  std::uint64_t slot_id[slots] = {}; // the keys of the slices, side by side for the scan
  double slot_s[slots] = {};
  std::uint64_t slice_used[slots] = {};
  Candidate candidate[sets][2];
  std::uint64_t clock = 0;

  // The slice for s if it is (or now becomes) cached, else nullptr.
  const SuctionSlice* find(const BridgeTable& t, std::uint64_t id, double s) {
    ++clock;
    for (int i = 0; i < slots; ++i)
      if (slot_s[i] == s && slot_id[i] == id) {
        slice_used[i] = clock;
        return &slice[i];
      }
    Candidate* set = candidate[(std::bit_cast<std::uint64_t>(s) * 0x9e3779b97f4a7c15ULL) >> 60];
    Candidate* c = set[0].id == id && set[0].s == s   ? &set[0]
                   : set[1].id == id && set[1].s == s ? &set[1]
                   : set[0].used <= set[1].used       ? &set[0]
                                                      : &set[1];
    if (!(c->id == id && c->s == s)) *c = {id, 0, s, 0};
    c->used = clock;
    if (++c->count < slice_after) return nullptr;
    // No slice is replaced while in use (asked for within the last `in_use` look-ups): more suctions in turn
    // than slots (queries over many suctions) would otherwise rebuild slices over and over.
    const int victim = static_cast<int>(std::min_element(slice_used, slice_used + slots) - slice_used);
    if (slice_used[victim] != 0 && clock - slice_used[victim] < in_use) return nullptr;
    c->count = 0;
    make_suction_slice(t, s, slice[victim]);
    slice[victim].table_id = slot_id[victim] = id;
    slot_s[victim] = s;
    slice_used[victim] = clock;
    return &slice[victim];
  }
};

// Not inlined: the compiler would otherwise recompute the thread-local address (a call in a shared
// library) at every use inside evaluate_many's loop.
[[gnu::noinline]] SliceCache* thread_cache() {
  thread_local SliceCache cache;
  return &cache;
}

std::atomic<std::uint64_t> next_table_id{1};
} // namespace

void make_suction_slice(const BridgeTable& t, double s, SuctionSlice& slice) {
  const DirectRows direct(t, s);
  const int nk = t.ln_ratio.n, block = nf * t.w.n;
  slice.table = &t;
  slice.table_id = 0;
  slice.suction = s;
  slice.nodes.resize(static_cast<std::size_t>(nk) * block);
  // The same contraction as DirectRows::row, element by element (so identical values).
  for (int ik = 0; ik < nk; ++ik) {
    const double* v = &t.nodes[t.node(ik, direct.ss.first, 0, 0)];
    double* out = &slice.nodes[static_cast<std::size_t>(ik) * block];
    for (int j = 0; j < block; ++j)
      out[j] = combine(direct.ss.weight, v[j], v[j + block], v[j + 2 * block], v[j + 3 * block]);
  }
  slice.rupture.resize(static_cast<std::size_t>(t.rupture_ln_ratio.n));
  for (int ik = 0; ik < t.rupture_ln_ratio.n; ++ik)
    slice.rupture[static_cast<std::size_t>(ik)] = direct.rupture(ik);
}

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
  bool accept(const BridgeTable& t, const BridgeQuery& q) {
    if (!(q.suction == suction && q.surface_tension == tension && q.contact_angle == angle)) {
      suction = q.suction;
      tension = q.surface_tension;
      angle = q.contact_angle;
      run_ok = common_inputs_ok(q, t.grid.contact_angle);
      su_over_gamma = q.suction / q.surface_tension;
    }
    pair.first_small = q.r1 <= q.r2;
    pair.rs = pair.first_small ? q.r1 : q.r2;
    pair.rl = pair.first_small ? q.r2 : q.r1;
    pair.k = pair.rl / pair.rs;
    pair.s = su_over_gamma * pair.rs;
    return run_ok && pair_inputs_ok(q) && in_table(t, pair.k, pair.s);
  }
};

// The cached slice of the current run of batch queries at one suction: the cache is asked once a run, but a
// miss asks again at every query (the count of misses is what builds the slice).
struct SliceRun {
  SliceCache& cache;
  double s = std::nan("");
  const SuctionSlice* slice = nullptr;
  bool holds(double suction) const { return suction == s && slice; }
  const SuctionSlice* find(const BridgeTable& t, std::uint64_t id, double suction) {
    slice = cache.find(t, id, suction);
    s = suction;
    return slice;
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
  if (const SuctionSlice* slice = thread_cache()->find(table_, id_, s))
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
  SliceRun run{*thread_cache()};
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

void TableLaw::evaluate_pairs(std::span<const BridgeQuery> queries, std::span<BridgeState> out,
                              std::span<PairMemo* const> memos) const {
  require_input(out.size() == queries.size(), "evaluate_pairs output size", static_cast<double>(out.size()),
                "must equal the number of queries");
  require_input(memos.size() == queries.size(), "evaluate_pairs memo count",
                static_cast<double>(memos.size()), "must equal the number of queries");
  ScaledQueries scaled;
  SliceRun run{*thread_cache()};
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const BridgeQuery& q = queries[i];
    if (!scaled.accept(table_, q)) [[unlikely]] {
      out[i] = evaluate(q); // throws evaluate's InputError (the same checks failed)
      run.slice = nullptr;
      continue;
    }
    const auto [first_small, rs, rl, k, s] = scaled.pair;
    const Query query{k, rs, q.gap, q.surface_tension, first_small};
    PairMemo& m = *memos[i];
    const bool same_key = m.owner == id_ && m.key[0] == rs && m.key[1] == rl && m.key[2] == s;
    if (same_key && memo_lookup(table_, m, query, out[i])) continue;
    if (!same_key) {
      m.owner = id_;
      m.key[0] = rs;
      m.key[1] = rl;
      m.key[2] = s;
    }
    if (!run.holds(s)) run.find(table_, id_, s);
    out[i] = run.slice ? fill_memo_from_slice(*run.slice, m, query, !same_key)
                       : fill_memo_direct(table_, s, m, query, !same_key);
  }
}

double TableLaw::rupture_gap(double r1, double r2, double suction, double contact_angle,
                             double surface_tension) const {
  check_rupture_inputs(r1, r2, suction, contact_angle, surface_tension);
  const double rs = std::min(r1, r2);
  const double k = std::max(r1, r2) / rs, s = suction / surface_tension * rs;
  check_in_table(table_, k, s, contact_angle);
  const bool unit_ratio = k == 1.0;
  return rs * rupture_at(table_, DirectRows(table_, s), unit_ratio, unit_ratio ? 0.0 : fast_log(k));
}

} // namespace wetdem::bridge
