#pragma once
// The table law's interpolation kernels (internal to the table law: table.cpp, table_cache.cpp and the tests
// that look inside a pair memo). Every lookup, direct or through a suction slice or a pair memo, performs the
// same operations in the same order, so all give bitwise identical results; table_kernels.cpp is compiled
// with -ffp-contract=off (bridge/CMakeLists.txt) so that no build contracts them differently into FMA.
#include "bridge/law.hpp"
#include "bridge/table.hpp"

#include <cstddef>
#include <cstdint>

namespace wetdem::bridge::table_kernels {

constexpr int nf = BridgeTable::fields;
constexpr int row_values = 4 * nf; // one ratio row of a stencil: 4 w nodes x all fields, contiguous

// One query in units of the smaller sphere rs <= rl = k rs (SI gap, surface tension gamma).
struct Query {
  double k, rs, gap, gamma;
  bool first_small;
};

// The table law's pair memo (law.hpp PairMemo): `tag` the first node of the w stencil held (-1: none), and in
// `values` the values along_ratio() gives at the 4 w nodes of that stencil for fields 1-3 (force and the two
// filling angles; the volume, field 0, and the neck radius, field 4, are not kept: the memo path answers what
// a DEM step needs, law.hpp), nodes 0-2 in 4 slots each, the fourth the pair's key r_s, r_l and its rupture
// gap (SI), node 3 in the last 3 values (the batched lookup reads it as the 4 values from the rupture gap on:
// one 4-wide vector per node). The owner is an id of the law and the run's Su / gamma (TableLaw), so the key
// needs no s = Su r_s / gamma.
namespace memo {
constexpr int slots = 4;               // per w node 0-2
constexpr int row_fields = 3;          // force, the two filling angles (table fields 1-3)
constexpr int first_field = 1;         // the table field in slot 0
constexpr int key = row_fields;        // r_s at key, r_l at key + slots
constexpr int rupture = 2 * slots + 3; // the rupture gap, in the fourth slot of node 2
constexpr int size = 3 * slots + 3;    // TableLaw::pair_memo_values()
// Where node 0-3 keeps field 0-2 (force, angle 1, angle 2), and key i = 0, 1 (r_s, r_l).
constexpr int value(int node, int field) {
  return node * slots + field;
}
constexpr int key_at(int i) {
  return key + i * slots;
}
static_assert(size <= PairMemo::capacity);
static_assert(first_field + row_fields < nf); // the neck radius is the table's last field
} // namespace memo

// A lookup at s = Su r_s / gamma straight from the table, and one from a slice at its suction.
BridgeState direct_lookup(const BridgeTable& t, double s, const Query& q);
BridgeState slice_lookup(const SuctionSlice& slice, const Query& q);
// Memo lookups of a batch of pairs of one run (law.hpp PairRun: arrays r1, r2, gap and memos, n <=
// memo_batch), surface tension `gamma` (the run's checks passed). Lane i is valid if its memo belongs to
// `owner` (the law and the run's Su / gamma) with the key {r_s, r_l} of the pair and its gap
// is finite and >= 0. A valid lane past its memo's rupture gap, or whose w stencil starts at the memo's node
// (`tag`), is done (done[i], its answers set): the last contraction of the row fill_memo kept, so bitwise
// slice_lookup / direct_lookup's result. Any other lane is to be refilled (its answers to be overwritten).
constexpr int memo_batch = 16;
struct MemoLanes {
  int n;
  int prefetch; // memo[memo_batch + i] for i < prefetch: the next batch's memos, fetched into the cache

  const double *r1, *r2, *gap;
  PairMemo* const* memo;
  double gamma;
  std::uint32_t owner;
};
void memo_lookup_lanes(const BridgeTable& t, const MemoLanes& in, const PairAnswers& out, bool* done);
// Refill the memo (all of it for a new key, else the stencil's values) and look up: bitwise the result of
// slice_lookup / direct_lookup but for the volume and the neck radius (0).
BridgeState fill_memo_from_slice(const SuctionSlice& slice, PairMemo& m, const Query& q, bool new_key);
BridgeState fill_memo_direct(const BridgeTable& t, double s, PairMemo& m, const Query& q, bool new_key);

// A block of queries: all at one slice, or all direct (suction s[i] each); results to out[index[i]]. The
// block plans every query before finishing them, so that the processor overlaps their dependency chains.
constexpr int block_size = 8;
struct Block {
  int n = 0;
  const SuctionSlice* slice = nullptr; // nullptr: the direct path
  Query q[block_size];
  double s[block_size];
  std::size_t index[block_size];
};
void finish_block(const BridgeTable& t, const Block& b, BridgeState* out);

// D_rupt* (units of r_s) at k = r_l / r_s and s = Su r_s / gamma, straight from the table.
double scaled_rupture_gap(const BridgeTable& t, double k, double s);

} // namespace wetdem::bridge::table_kernels
