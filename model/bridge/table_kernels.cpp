// The table law's interpolation kernels (bridge/table_kernels.hpp): tensor-product cubic Lagrange stencils
// over the table, read directly or from a suction slice, and the pair memos. Built with -ffp-contract=off in
// the object library wetdem_bridge_kernels (bridge/CMakeLists.txt): every path performs the same operations
// in the same order, so they give bitwise identical results on any -march.
#include "bridge/table_kernels.hpp"

#include "bridge/fast_math.hpp"
#include "core/target_clones.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace wetdem::bridge {

namespace table_kernels {
namespace {
// A 4-point stencil on a uniform axis: first node and Lagrange weights at x (clamped into the axis).
struct Stencil {
  int first;
  double weight[4];
};

// The stencil's two steps, shared by stencil() and the batched memo lookup (the same operations): the first
// node at x, and the weights at x given that node.
inline int stencil_first(double lo, double inv, int n, double x) {
  const double u = (x - lo) * inv;
  // u >= 0 inside the axis, where truncation is floor; the clamp keeps the stencil inside at both ends.
  return std::clamp(static_cast<int>(u) - 1, 0, n - 4);
}
inline void stencil_weights(double lo, double inv, double x, int first, double& w0, double& w1, double& w2,
                            double& w3) {
  const double u = (x - lo) * inv;
  const double t = u - first; // position within the stencil, in [0, 3] inside the axis
  constexpr double sixth = 1.0 / 6.0;
  w0 = -(t - 1.0) * (t - 2.0) * (t - 3.0) * sixth;
  w1 = t * (t - 2.0) * (t - 3.0) * 0.5;
  w2 = -t * (t - 1.0) * (t - 3.0) * 0.5;
  w3 = t * (t - 1.0) * (t - 2.0) * sixth;
}

inline Stencil stencil(const Axis& a, double x) {
  Stencil s;
  s.first = stencil_first(a.lo, a.inverse_step(), a.n, x);
  stencil_weights(a.lo, a.inverse_step(), x, s.first, s.weight[0], s.weight[1], s.weight[2], s.weight[3]);
  return s;
}

// The one combination every lookup path uses (same operations, same order: bitwise identical results).
inline double combine(const double w[4], double a, double b, double c, double d) {
  return w[0] * a + w[1] * b + w[2] * c + w[3] * d;
}

// out[j] = combine(w, v[j], v[j + stride], v[j + 2 stride], v[j + 3 stride]) for j < count: the stencil in
// ln s applied to `count` contiguous node values (an independent loop: vectorised, same rounding per
// element).
template <int count>
inline void contract(const double w[4], const double* v, std::size_t stride, double* out) {
  for (int j = 0; j < count; ++j)
    out[j] = combine(w, v[j], v[j + stride], v[j + 2 * stride], v[j + 3 * stride]);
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

// A query's lookup in two phases: plan (ratio, rupture gap, w stencil: the long dependency chain of logs, a
// division and a square root) and finish (the contractions). A batch plans several queries before finishing
// them, so the processor overlaps their chains; one query plans then finishes: the same operations either
// way.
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

// V = (V*^(1/4))^4 r_s^3 and F = (F*^(1/2))^2 gamma r_s: the scaling of every path.
inline double scaled_volume(double root, double rs) {
  return (root * root) * (root * root) * (rs * rs * rs);
}
inline double scaled_force(double root, double rs, double gamma) {
  return (root * root) * (gamma * rs);
}

// Fields 0-3 (volume, force, the two filling angles) of an existing bridge: the last contraction (along w)
// of 4 nodes `stride` apart, scaled to SI; the neck radius left 0.
template <int stride>
[[gnu::always_inline]] inline BridgeState four_fields(const double* along_k, const Stencil& sw,
                                                      double rupture, const Query& q) {
  double f[4];
  for (int i = 0; i < 4; ++i) // one vector
    f[i] =
        combine(sw.weight, along_k[i], along_k[stride + i], along_k[2 * stride + i], along_k[3 * stride + i]);
  BridgeState out;
  out.rupture_gap = rupture;
  out.exists = true;
  out.volume = scaled_volume(f[0], q.rs);
  out.force = scaled_force(f[1], q.rs, q.gamma);
  out.filling_angle_1 = q.first_small ? f[2] : f[3];
  out.filling_angle_2 = q.first_small ? f[3] : f[2];
  return out;
}

// The last contraction (along w) of an existing bridge and its scaling to SI: fields 0-3, then field 4 (the
// neck radius).
[[gnu::always_inline]] inline BridgeState from_row(const double* along_k, const Stencil& sw, double rupture,
                                                   const Query& q) {
  BridgeState out = four_fields<nf>(along_k, sw, rupture, q);
  out.neck_radius =
      combine(sw.weight, along_k[4], along_k[nf + 4], along_k[2 * nf + 4], along_k[3 * nf + 4]) * q.rs;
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

// The last contraction of a memo's values (force and the filling angles of 4 w nodes, memo::slots apart):
// from_row's operations for those fields, the volume and the neck radius left 0.
[[gnu::always_inline]] inline BridgeState from_memo_row(const double* values, const Stencil& sw,
                                                        double rupture, const Query& q) {
  static_assert(memo::row_fields == 3 && memo::first_field == 1);
  double f[memo::row_fields];
  for (int i = 0; i < memo::row_fields; ++i)
    f[i] = combine(sw.weight, values[memo::value(0, i)], values[memo::value(1, i)], values[memo::value(2, i)],
                   values[memo::value(3, i)]);
  BridgeState out;
  out.rupture_gap = rupture;
  out.exists = true;
  out.force = scaled_force(f[0], q.rs, q.gamma);
  out.filling_angle_1 = q.first_small ? f[1] : f[2];
  out.filling_angle_2 = q.first_small ? f[2] : f[1];
  return out;
}

// Refills the memo from the rows (all of it for a new key, else the stencil's values) and looks up: the
// operations of plan() and finish(), so bitwise their result (but for the volume and neck radius, 0).
template <class Rows>
[[gnu::always_inline]] inline BridgeState fill_memo(const BridgeTable& t, const Rows& rows, PairMemo& m,
                                                    const Query& q, bool new_key) {
  Plan p;
  if (new_key) {
    p = plan(t, rows, q);
    m.values[memo::rupture] = p.rupture;
  } else { // plan() with the rupture gap from the memo (ln k again: fast_log is deterministic)
    p.unit_ratio = q.k == 1.0;
    p.x = p.unit_ratio ? 0.0 : fast_log(q.k);
    p.rupture = m.values[memo::rupture];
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
  for (int node = 0; node < 4; ++node)
    for (int i = 0; i < memo::row_fields; ++i)
      m.values[memo::value(node, i)] = a[node * nf + memo::first_field + i];
  m.tag = p.sw.first;
  return from_memo_row(m.values, p.sw, p.rupture, q);
}

// The lookups, each compiled twice where GCC or Clang targets x86-64 (core/target_clones.hpp): for AVX2
// (the direct path's 3-D contraction takes half the instructions) and for the baseline. Neither uses FMA
// (this file is built with -ffp-contract=off), so both round identically: the results do not depend on the
// CPU.
WETDEM_CLONES_AVX2 BridgeState direct_lookup_clones(const BridgeTable& t, double s, const Query& q) {
  const DirectRows rows(t, s);
  return finish(rows, plan(t, rows, q), q);
}
WETDEM_CLONES_AVX2 BridgeState slice_lookup_clones(const SuctionSlice& slice, const Query& q) {
  const SliceRows rows{&slice};
  return finish(rows, plan(*slice.table, rows, q), q);
}

#if defined(__GNUC__) // GCC and Clang: their notes on 4-wide vectors and the AVX ABI
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
// Four lanes of 4 doubles (GCC's and Clang's vector extension: one AVX register, two SSE2 halves on the
// baseline); element by element the scalar operations. No helper below takes or returns one by value: Clang
// 14 rejects such a call inside a clone ("AVX vector argument without 'avx' enabled changes the ABI"), even
// where the call is inlined.
using Four = double __attribute__((vector_size(4 * sizeof(double))));
// The same at any double's address (packed: loaded unaligned; Clang keeps a vector typedef's own alignment
// whatever `aligned` says), which may alias the doubles.
struct [[gnu::packed, gnu::may_alias]] FourAt {
  Four v;
};
// Four doubles from p (unaligned), as a reference: a load where its .v is read.
[[gnu::always_inline]] inline const FourAt& load_four(const double* p) {
  return *reinterpret_cast<const FourAt*>(p);
}

// For lanes l = 0..3 of a group: c_l = combine(w_l, node 0, node 1, node 2, node 3) of the memo values
// `row[l]` (force, the filling angles and a key slot, each in its own element; the key's element unused;
// node 3 read from the rupture gap on and turned into that order); then transposed so that slot c of the
// four lanes is f[c].
[[gnu::always_inline]] inline void contract_four_rows(const double* const* row, const double* w0,
                                                      const double* w1, const double* w2, const double* w3,
                                                      Four* f) {
  static_assert(memo::slots == 4 && memo::rupture == 11 && memo::value(3, 0) == 12 && memo::size == 15);
  Four c[4];
  for (int l = 0; l < 4; ++l) {
    const double* r = row[l];
    const Four last = load_four(r + memo::rupture).v; // rupture gap, node 3's three fields
    c[l] = load_four(r).v * w0[l] + load_four(r + 4).v * w1[l] + load_four(r + 8).v * w2[l] +
           __builtin_shufflevector(last, last, 1, 2, 3, 0) * w3[l];
  }
  const Four lo01 = __builtin_shufflevector(c[0], c[1], 0, 4, 2, 6),
             hi01 = __builtin_shufflevector(c[0], c[1], 1, 5, 3, 7),
             lo23 = __builtin_shufflevector(c[2], c[3], 0, 4, 2, 6),
             hi23 = __builtin_shufflevector(c[2], c[3], 1, 5, 3, 7);
  f[0] = __builtin_shufflevector(lo01, lo23, 0, 1, 4, 5);
  f[1] = __builtin_shufflevector(hi01, hi23, 0, 1, 4, 5);
  f[2] = __builtin_shufflevector(lo01, lo23, 2, 3, 6, 7);
  f[3] = __builtin_shufflevector(hi01, hi23, 2, 3, 6, 7);
}

// The comparisons of two Four (-1: true, 0: false per element); `m ? a : b` selects element by element.
using Mask = long long __attribute__((vector_size(4 * sizeof(double))));
// The first min(count, 4) elements of v to p.
[[gnu::always_inline]] inline void store_lanes(const Four& v, double* p, int count) {
  if (count >= 4) {
    std::memcpy(p, &v, sizeof v);
    return;
  }
  for (int l = 0; l < count; ++l)
    p[l] = v[l];
}

// A row of zeros for the padding lanes.
alignas(32) constexpr double zero_row[memo::size] = {};

// The lanes as arrays: their radius order and suction (vector loop), the memo fields (one read per lane),
// the keys, w stencils and outcomes (vector loops: the divisions, square roots and stencils run in vector
// lanes, each lane with the scalar operations, so the same bits), the contraction of each lane's memo row
// (four lanes at a time), the answers chosen without a branch (vector loop).
WETDEM_CLONES_AVX2 void memo_lookup_lanes_clones(const BridgeTable& t, const MemoLanes& in,
                                                 const PairAnswers& out, bool* done) {
  constexpr int nb = memo_batch;
  const int n = in.n;
  const double lo = t.w.lo, inv = t.w.inverse_step();
  const int nw = t.w.n;
  // The lanes' radii and gaps; a short batch padded with lanes that have no memo of this law (owner 0:
  // empty).
  alignas(32) double r1[nb], r2[nb], gap_in[nb];
  if (n == nb) {
    for (int i = 0; i < nb; i += 4) { // four at a time (a loop the compiler would make into calls)
      const Four a = load_four(in.r1 + i).v, b = load_four(in.r2 + i).v, g = load_four(in.gap + i).v;
      store_lanes(a, r1 + i, 4); // copies: a reference to .v would claim its vector's alignment
      store_lanes(b, r2 + i, 4);
      store_lanes(g, gap_in + i, 4);
    }
  } else {
    for (int i = 0; i < nb; ++i) {
      r1[i] = i < n ? in.r1[i] : 1.0;
      r2[i] = i < n ? in.r2[i] : 1.0;
      gap_in[i] = i < n ? in.gap[i] : 0.0;
    }
  }
  alignas(32) double rs[nb], rl[nb];
  for (int i = 0; i < nb; ++i) {
    // Without a branch: in a polydisperse packing the order of a pair's radii is random.
    const bool first_small = r1[i] <= r2[i];
    rs[i] = first_small ? r1[i] : r2[i];
    rl[i] = first_small ? r2[i] : r1[i];
  }
  alignas(32) double key0[nb], key1[nb], rupture[nb], owner[nb];
  alignas(32) int tag[nb], first[nb];
  const double* row[nb];
  for (int i = 0; i < nb; ++i) {
    if (i >= n) {
      owner[i] = 0.0;
      tag[i] = -1;
      key0[i] = key1[i] = 0.0;
      rupture[i] = 1.0;
      row[i] = zero_row;
      continue;
    }
    if (i < in.prefetch) { // the next batch's memos into the cache
      const char* next = reinterpret_cast<const char*>(in.memo[nb + i]);
      for (std::size_t line = 0; line < sizeof(PairMemo); line += 64)
        __builtin_prefetch(next + line);
    }
    const PairMemo& m = *in.memo[i];
    owner[i] = m.owner; // exact as a double: compared in the vector loop below
    tag[i] = m.tag;
    key0[i] = m.values[memo::key_at(0)];
    key1[i] = m.values[memo::key_at(1)];
    rupture[i] = m.values[memo::rupture];
    row[i] = m.values;
  }
  const double own = in.owner;
  alignas(32) double gap[nb], w0[nb], w1[nb], w2[nb], w3[nb], valid[nb];
  for (int i = 0; i < nb; ++i) {
    const bool ok = (owner[i] == own) & (key0[i] == rs[i]) & (key1[i] == rl[i]) & std::isfinite(gap_in[i]) &
                    (gap_in[i] >= 0.0);
    valid[i] = ok ? 1.0 : 0.0;
    gap[i] = ok ? gap_in[i] : 0.0;
    rupture[i] = ok ? rupture[i] : 1.0;
    // An existing bridge has gap <= rupture, so y >= 0 (past rupture y < 0 is clamped: its stencil unused).
    const double y = 1.0 - gap[i] / rupture[i];
    const double x = std::sqrt(y < 0.0 ? 0.0 : y);
    first[i] = stencil_first(lo, inv, nw, x);
    stencil_weights(lo, inv, x, first[i], w0[i], w1[i], w2[i], w3[i]);
  }
  alignas(32) Four f[nb / 4][4];
  for (int i = 0; i < nb; i += 4)
    contract_four_rows(row + i, w0 + i, w1 + i, w2 + i, w3 + i, f[i / 4]);
  for (int i = 0; i < n; ++i) {
    const bool exists = !(gap[i] > rupture[i]);
    out.exists[i] = exists;
    done[i] = (valid[i] != 0.0) & (!exists | (first[i] == tag[i]));
  }
  // The answers, four lanes at a time: scaled_force() (the same products), the filling angles in the pair's
  // order, all 0 past rupture (bit masks: the outcomes alternate at random); no volume (law.hpp).
  for (int i = 0; i < n; i += 4) {
    const Four g = load_four(gap + i).v, r = load_four(rupture + i).v, a = load_four(rs + i).v;
    const Mask exists = ~(g > r), first_small = load_four(r1 + i).v <= load_four(r2 + i).v;
    const Four* c = f[i / 4];
    const Four force = (c[0] * c[0]) * (in.gamma * a);
    const Four a1 = first_small ? c[1] : c[2], a2 = first_small ? c[2] : c[1];
    const Four zero = {0.0, 0.0, 0.0, 0.0};
    store_lanes(exists ? force : zero, out.force + i, n - i);
    store_lanes(exists ? a1 : zero, out.filling_angle_1 + i, n - i);
    store_lanes(exists ? a2 : zero, out.filling_angle_2 + i, n - i);
    store_lanes(r, out.rupture_gap + i, n - i);
  }
}

WETDEM_CLONES_AVX2 BridgeState fill_memo_from_slice_clones(const SuctionSlice& slice, PairMemo& m,
                                                           const Query& q, bool new_key) {
  return fill_memo(*slice.table, SliceRows{&slice}, m, q, new_key);
}
WETDEM_CLONES_AVX2 BridgeState fill_memo_direct_clones(const BridgeTable& t, double s, PairMemo& m,
                                                       const Query& q, bool new_key) {
  return fill_memo(t, DirectRows(t, s), m, q, new_key);
}

WETDEM_CLONES_AVX2 void finish_block_clones(const BridgeTable& t, const Block& b, BridgeState* out) {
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

} // namespace

// What other files call: the clones above have internal linkage (core/target_clones.hpp).
BridgeState direct_lookup(const BridgeTable& t, double s, const Query& q) {
  return direct_lookup_clones(t, s, q);
}
BridgeState slice_lookup(const SuctionSlice& slice, const Query& q) {
  return slice_lookup_clones(slice, q);
}
void memo_lookup_lanes(const BridgeTable& t, const MemoLanes& in, const PairAnswers& out, bool* done) {
  memo_lookup_lanes_clones(t, in, out, done);
}
BridgeState fill_memo_from_slice(const SuctionSlice& slice, PairMemo& m, const Query& q, bool new_key) {
  return fill_memo_from_slice_clones(slice, m, q, new_key);
}
BridgeState fill_memo_direct(const BridgeTable& t, double s, PairMemo& m, const Query& q, bool new_key) {
  return fill_memo_direct_clones(t, s, m, q, new_key);
}
void finish_block(const BridgeTable& t, const Block& b, BridgeState* out) {
  finish_block_clones(t, b, out);
}

double scaled_rupture_gap(const BridgeTable& t, double k, double s) {
  const bool unit_ratio = k == 1.0;
  return rupture_at(t, DirectRows(t, s), unit_ratio, unit_ratio ? 0.0 : fast_log(k));
}
} // namespace table_kernels

void make_suction_slice(const BridgeTable& t, double s, SuctionSlice& slice) {
  using namespace table_kernels;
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

} // namespace wetdem::bridge
