#include "capillary/network_builder.hpp"

#include "bridge/fast_math.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <omp.h>
#include <optional>
#include <sstream>
#include <utility>

namespace wetdem::capillary {

namespace {
[[noreturn]] void rethrow_with_pair(const std::exception_ptr& e, const CandidateView& pairs,
                                    std::span<const double> radius, std::size_t k, double suction) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& err) {
    std::ostringstream msg;
    msg.precision(9);
    msg << err.what() << " [bridge between particles " << pairs.i(k) << " and " << pairs.j(k) << ": radii "
        << radius[static_cast<std::size_t>(pairs.i(k))] << ", "
        << radius[static_cast<std::size_t>(pairs.j(k))] << " m, distance " << pairs.branch(k).norm()
        << " m, suction " << suction << " Pa]";
    throw InputError(msg.str());
  }
}

std::uint64_t pair_key(int i, int j) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}

// The last rupture gap a block computed, by radii (equal spheres share it).
struct LastRupture {
  double ri = std::numeric_limits<double>::quiet_NaN(), rj = ri, gap = ri;
};
} // namespace

double NetworkBuilder::rupture_gap(const bridge::BridgeLaw& law, std::size_t k, double ri, double rj,
                                   double suction, const CapillarySettings& s) {
  if (rupture_ri_[k] == ri && rupture_rj_[k] == rj) return rupture_[k];
  double gap = 0.0;
  try {
    gap = law.rupture_gap(ri, rj, suction, s.contact_angle, s.surface_tension);
  } catch (...) { // not filtered: the law's evaluate() decides and reports
    return std::numeric_limits<double>::infinity();
  }
  rupture_ri_[k] = ri;
  rupture_rj_[k] = rj;
  rupture_[k] = gap;
  return gap;
}

void NetworkBuilder::prepare_rupture_filter(const bridge::BridgeLaw& law, double suction,
                                            const CapillarySettings& s, std::size_t n, bool volumes) {
  if (rupture_law_ != &law || rupture_suction_ != suction || rupture_angle_ != s.contact_angle ||
      rupture_gamma_ != s.surface_tension) { // another law or suction: no gap kept applies
    rupture_ri_.clear();
    rupture_rj_.clear();
    rupture_law_ = &law;
    rupture_suction_ = suction;
    rupture_angle_ = s.contact_angle;
    rupture_gamma_ = s.surface_tension;
  }
  // A law keeping pair memos holds each pair's rupture gap in its memo and answers a pair past it from there:
  // it gets memos instead of gaps (no bridge changes: past rupture every law gives exists = false), unless
  // this build needs the volumes, which the memo path does not answer (law.hpp). A law that keeps nothing
  // per pair: gaps, no memos.
  const bool memos = law.pair_memo_values() > 0 && !volumes;
  filter_gaps_ = !memos;
  rupture_ri_.resize(memos ? 0 : n, std::numeric_limits<double>::quiet_NaN());
  rupture_rj_.resize(memos ? 0 : n, std::numeric_limits<double>::quiet_NaN());
  rupture_.resize(memos ? 0 : n);
  memo_.resize(memos ? n : 0);
}

// Exceptions must not leave an OpenMP region: the failure of the lowest candidate index is kept and
// rethrown, whatever the thread count.
struct detail::FirstFailure {
  std::size_t candidate;
  std::exception_ptr error;
  void keep(std::size_t k, std::exception_ptr e) {
#pragma omp critical(wetdem_bridge_failure)
    if (k < candidate) {
      candidate = k;
      error = std::move(e);
    }
  }
};

namespace {
// fill_block() where every candidate goes to the law (the drying path, every pair within rupture, no kept
// rupture gaps): the candidates read in one loop, their gaps and normals in vector loops (measure_block).
// `source` reads the candidates (CandidateView::visit).
template <class Source>
std::size_t fill_every(const Source& source, std::span<const double> radius, const CapillarySettings& s,
                       std::size_t k, std::size_t hi, detail::QueryBlock& block,
                       std::vector<bridge::PairMemo>& memo) {
  const std::size_t end = std::min(hi, k + detail::QueryBlock::capacity);
  std::size_t q = 0;
  for (; k < end; ++k, ++q) {
    const int pi = source.i(k), pj = source.j(k);
    block.put(q, k, pi, pj, radius[static_cast<std::size_t>(pi)], radius[static_cast<std::size_t>(pj)],
              memo.empty() ? nullptr : &memo[k], source.branch(k));
  }
  block.n = q;
  detail::measure_block(block, true, s.contact_tolerance);
  return k;
}
} // namespace

// The candidates from k on (below hi) that may hold a bridge, into the block until it is full: the queries
// (gap 0 for touching or overlapping spheres: a contact), their memos with the rupture filter; returns the
// candidate to go on from.
std::size_t NetworkBuilder::fill_block(const bridge::BridgeLaw& law, std::span<const double> radius,
                                       const CandidateView& pairs, double suction, const CapillarySettings& s,
                                       std::size_t k, std::size_t hi, detail::QueryBlock& block) {
  block.n = 0;
  if (!filter_gaps_ && s.path == WettingPath::drying && s.network == BridgeNetworkRule::within_rupture)
    return pairs.visit(
        [&](const auto& source) { return fill_every(source, radius, s, k, hi, block, memo_); });
  LastRupture last;
  for (; k < hi && block.n < detail::QueryBlock::capacity; ++k) {
    const int pi = pairs.i(k), pj = pairs.j(k);
    const double ri = radius[static_cast<std::size_t>(pi)], rj = radius[static_cast<std::size_t>(pj)];
    const Eigen::Vector3d branch = pairs.branch(k);
    double gap = detail::branch_length(branch.x(), branch.y(), branch.z()) - ri - rj;
    if (gap <= s.contact_tolerance * std::min(ri, rj)) gap = 0.0; // touching or overlapping: a contact
    if (s.path == WettingPath::wetting && gap > 0.0) continue;
    if (s.network == BridgeNetworkRule::contacts && gap > 0.0 &&
        !std::binary_search(held_.begin(), held_.end(), pair_key(pi, pj)))
      continue; // apart and not holding a bridge: none forms without contact
    if (filter_gaps_ && gap > 0.0) {
      if (!(last.ri == ri && last.rj == rj)) last = {ri, rj, rupture_gap(law, k, ri, rj, suction, s)};
      if (gap > last.gap * (1.0 + 1e-9)) continue; // past rupture: no bridge
    }
    const std::size_t q = block.n++;
    block.put(q, k, pi, pj, ri, rj, memo_.empty() ? nullptr : &memo_[k], branch);
    block.gap[q] = gap;
  }
  detail::measure_block(block, false, s.contact_tolerance);
  return k;
}

namespace {
// The law's answers for the block; false (the failure kept) if a query fails: the error path only finds the
// block's first failing query one by one.
bool evaluate_block(const bridge::BridgeLaw& law, bool with_memos, double suction, const CapillarySettings& s,
                    detail::QueryBlock& block, detail::FirstFailure& failure) {
  const bridge::PairRun run{block.n, block.r1,        block.r2,          block.gap,
                            suction, s.contact_angle, s.surface_tension, with_memos ? block.memo : nullptr};
  try {
    law.evaluate_run(run, block.answers());
    return true;
  } catch (...) {
    std::size_t k_fail = block.candidate[0];
    std::exception_ptr e = std::current_exception();
    for (std::size_t q = 0; q < block.n; ++q)
      try {
        (void)law.evaluate(run.query(q));
      } catch (...) {
        k_fail = block.candidate[q];
        e = std::current_exception();
        break;
      }
    failure.keep(k_fail, e);
    return false;
  }
}

// The block's bridges from query q on into `net` from position o on, in candidate order, with what `content`
// keeps (forces: the law's force into net.force, to be fused in place); returns their count. `bounded`: only
// below position `limit` (*next set to the first query not written).
template <NetworkContent content, bool bounded = false>
std::size_t write_bridges(const detail::QueryBlock& block, std::size_t q, std::size_t o, std::size_t limit,
                          BridgeNetwork& net, std::size_t* next = nullptr) {
  // Every query is written at o, which moves on only past a bridge (without a branch on exists: bridges and
  // ruptured pairs alternate at random): o stays inside this share's room.
  constexpr bool full = content == NetworkContent::full;
  const std::size_t first = o;
  int *end_i = net.ends.i.data(), *end_j = net.ends.j.data();
  Eigen::Vector3d *normal = net.ends.normal.data(), *branch = net.branch.data();
  double *angle_i = net.ends.angle_i.data(), *angle_j = net.ends.angle_j.data();
  double *volume = net.pendular_volume.data(), *force = full ? net.pendular_force.data() : net.force.data();
  const std::size_t n = block.n;
  for (; q < n; ++q) {
    if constexpr (bounded)
      if (o == limit) break;
    end_i[o] = block.i[q];
    end_j[o] = block.j[q];
    normal[o] = Eigen::Vector3d(block.normal[0][q], block.normal[1][q], block.normal[2][q]);
    angle_i[o] = block.angle_1[q];
    angle_j[o] = block.angle_2[q];
    branch[o] = Eigen::Vector3d(block.branch[0][q], block.branch[1][q], block.branch[2][q]);
    if constexpr (full) volume[o] = block.volume[q];
    force[o] = block.force[q];
    o += block.exists[q] ? 1 : 0;
  }
  if (next) *next = q;
  return o - first;
}

template <NetworkContent content>
std::size_t write_block(const detail::QueryBlock& block, std::size_t o, BridgeNetwork& net) {
  return write_bridges<content>(block, 0, o, 0, net);
}
} // namespace

// Room for n bridges with what `content` keeps (the other arrays emptied).
void NetworkBuilder::resize_bridges(BridgeNetwork& net, std::size_t n, NetworkContent content) {
  const bool full = content == NetworkContent::full;
  net.ends.resize(n);
  net.branch.resize(n);
  net.pendular_volume.resize(full ? n : 0);
  net.pendular_force.resize(full ? n : 0);
  if (!full) net.force.resize(n); // (full: sized after the compaction)
}

// Bridges [from, from + count) of `source` copied to [to, to + count) of `target`, which may be the same
// network (overlapping ranges allowed), with what the build under way keeps.
void NetworkBuilder::copy_bridges(const BridgeNetwork& source, std::size_t from, BridgeNetwork& target,
                                  std::size_t to, std::size_t count) const {
  if ((&source == &target && from == to) || count == 0) return;
  const auto copy = [&](const auto& src, auto& dst) {
    const auto first = src.begin() + static_cast<std::ptrdiff_t>(from),
               last = src.begin() + static_cast<std::ptrdiff_t>(from + count);
    if (&source == &target && to > from)
      std::copy_backward(first, last, dst.begin() + static_cast<std::ptrdiff_t>(to + count));
    else
      std::copy(first, last, dst.begin() + static_cast<std::ptrdiff_t>(to));
  };
  copy(source.ends.i, target.ends.i);
  copy(source.ends.j, target.ends.j);
  copy(source.ends.normal, target.ends.normal);
  copy(source.ends.angle_i, target.ends.angle_i);
  copy(source.ends.angle_j, target.ends.angle_j);
  copy(source.branch, target.branch);
  if (building_ == NetworkContent::full) {
    copy(source.pendular_volume, target.pendular_volume);
    copy(source.pendular_force, target.pendular_force);
  } else {
    copy(source.force, target.force);
  }
}

// One thread's share [lo, hi) of the candidates, a block at a time; its bridges written in candidate order
// from position `start` on. One thread (limit none) grows the room as it goes; more write below `limit` (the
// next share's start) and the rest of the share into `spill`. A failure ends the share.
NetworkBuilder::ShareWrite NetworkBuilder::evaluate_share(
    const bridge::BridgeLaw& law, std::span<const double> radius, const CandidateView& pairs, double suction,
    const CapillarySettings& s, std::size_t lo, std::size_t hi, std::size_t start, std::size_t limit,
    detail::QueryBlock& block, detail::FirstFailure& failure, BridgeNetwork& net, BridgeNetwork& spill) {
  const bool full = building_ == NetworkContent::full;
  ShareWrite w;
  for (std::size_t k = lo; k < hi;) {
    k = fill_block(law, radius, pairs, suction, s, k, hi, block);
    if (!evaluate_block(law, !memo_.empty(), suction, s, block, failure)) break;
    const std::size_t o = start + w.in_place;
    if (limit == no_limit) {
      if (o + block.n > net.ends.size()) resize_bridges(net, o + block.n, building_);
    } else if (o + block.n > limit) { // the share's room may end inside this block
      std::size_t q = 0;
      w.in_place += full ? write_bridges<NetworkContent::full, true>(block, 0, o, limit, net, &q)
                         : write_bridges<NetworkContent::forces, true>(block, 0, o, limit, net, &q);
      if (q == block.n) continue;
      if (spill.ends.size() < w.spilled + (block.n - q))
        resize_bridges(spill, w.spilled + block.n - q, building_);
      w.spilled += full ? write_bridges<NetworkContent::full>(block, q, w.spilled, 0, spill)
                        : write_bridges<NetworkContent::forces>(block, q, w.spilled, 0, spill);
      continue;
    }
    w.in_place += full ? write_block<NetworkContent::full>(block, o, net)
                       : write_block<NetworkContent::forces>(block, o, net);
  }
  return w;
}

void NetworkBuilder::evaluate_and_compact(const bridge::BridgeLaw& law, std::span<const double> radius,
                                          const CandidateView& pairs, double suction,
                                          const CapillarySettings& s, NetworkContent content,
                                          BridgeNetwork& net) {
  const std::size_t n = pairs.size();
  building_ = content;
  filter_gaps_ = false;
  if (rupture_filter_) prepare_rupture_filter(law, suction, s, n, content == NetworkContent::full);
  const int threads = dem::go_parallel(n) ? omp_get_max_threads() : 1;
  const auto nt = static_cast<std::size_t>(threads);
  const auto share = [n, nt](std::size_t u) { return n * u / nt; };
  blocks_.resize(nt);
  spills_.resize(nt);
  // Where each share writes: after the bridges the lower shares held in the last build, if it split as many
  // candidates among as many threads (a DEM step between list rebuilds: then no bridge moves unless a lower
  // share's count changed); else from its first candidate's index. Share u's room ends at the next share's
  // start, the last share's after room for each of its candidates. One thread writes from 0 and grows the
  // room as it goes (evaluate_share): the last build's room, no more filled with zeros again.
  const bool predicted = n == last_candidates_ && share_count_.size() == nt;
  start_.resize(nt + 1);
  start_[0] = 0;
  for (std::size_t u = 1; u < nt; ++u)
    start_[u] = predicted ? start_[u - 1] + share_count_[u - 1] : share(u);
  start_[nt] = start_[nt - 1] + (n - share(nt - 1));
  resize_bridges(net, threads > 1 ? start_[nt] : std::min(n, net.ends.size()), content);
  share_write_.assign(nt, ShareWrite{});
  detail::FirstFailure failure{n, nullptr};
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    // A team smaller than asked (a region inside another) takes the shares in turn.
    const auto t = static_cast<std::size_t>(omp_get_thread_num()),
               team = static_cast<std::size_t>(omp_get_num_threads());
    for (std::size_t u = t; u < nt; u += team)
      share_write_[u] =
          evaluate_share(law, radius, pairs, suction, s, share(u), share(u + 1), start_[u],
                         nt > 1 ? start_[u + 1] : no_limit, blocks_[u], failure, net, spills_[u]);
#pragma omp barrier
    // Compaction in candidate order: each share's bridges after those of the lower shares. With no share
    // spilled every share moves down (or stays): with two threads the second share's target lies past the
    // first share's bridges; with more a target may cover a lower share's bridges not yet moved, so one
    // thread moves them all in order. A spill (rare: a lower share gained bridges) is placed by one thread.
    const auto target = [this](std::size_t u) {
      std::size_t o = 0;
      for (std::size_t v = 0; v < u; ++v)
        o += share_write_[v].in_place + share_write_[v].spilled;
      return o;
    };
    bool spilled = false;
    for (const ShareWrite& w : share_write_)
      spilled = spilled || w.spilled > 0;
    if (!spilled && nt <= 2) {
      for (std::size_t u = t; u < nt; u += team)
        copy_bridges(net, start_[u], net, target(u), share_write_[u].in_place);
    } else {
#pragma omp single
      {
        if (spilled) {
          place_spilled(net);
        } else {
          for (std::size_t u = 1; u < nt; ++u)
            copy_bridges(net, start_[u], net, target(u), share_write_[u].in_place);
        }
      }
    }
  }
  std::size_t total = 0;
  share_count_.resize(nt);
  for (std::size_t u = 0; u < nt; ++u)
    total += share_count_[u] = share_write_[u].in_place + share_write_[u].spilled;
  last_candidates_ = failure.error ? 0 : n;
  resize_bridges(net, total, content);
  if (failure.error) rethrow_with_pair(failure.error, pairs, radius, failure.candidate, suction);
}

// The shares' bridges in candidate order when some spilled: share u's in-place bridges at start_[u], its
// spilled ones in spills_[u], to go at T_u (the bridges of the lower shares before it). First the shares
// that move down, lowest first, then those that move up, highest first, each followed by its spilled
// bridges: no share is overwritten before it has moved (a share's target lies past where every lower share
// now lies, and below where every higher one goes).
void NetworkBuilder::place_spilled(BridgeNetwork& net) {
  const std::size_t nt = share_write_.size();
  std::vector<std::size_t> to(nt, 0);
  for (std::size_t u = 1; u < nt; ++u)
    to[u] = to[u - 1] + share_write_[u - 1].in_place + share_write_[u - 1].spilled;
  const std::size_t total = to[nt - 1] + share_write_[nt - 1].in_place + share_write_[nt - 1].spilled;
  if (total > net.ends.size()) resize_bridges(net, total, building_);
  for (std::size_t u = 0; u < nt; ++u)
    if (to[u] < start_[u]) copy_bridges(net, start_[u], net, to[u], share_write_[u].in_place);
  for (std::size_t u = nt; u-- > 0;) {
    if (to[u] > start_[u]) copy_bridges(net, start_[u], net, to[u], share_write_[u].in_place);
    copy_bridges(spills_[u], 0, net, to[u] + share_write_[u].in_place, share_write_[u].spilled);
  }
}

void NetworkBuilder::update_held_pairs(const BridgeNetwork& net) {
  held_.resize(net.size());
  for (std::size_t k = 0; k < net.size(); ++k)
    held_[k] = pair_key(net.ends.i[k], net.ends.j[k]);
  std::sort(held_.begin(), held_.end());
}

void NetworkBuilder::build_forces(const bridge::BridgeLaw& law, std::span<const double> radius,
                                  const CandidateView& pairs, double suction, const CapillarySettings& s,
                                  BridgeNetwork& net) {
  build_forces(law, radius, pairs, suction, s, content_, net);
}

void NetworkBuilder::build_forces(const bridge::BridgeLaw& law, std::span<const double> radius,
                                  const CandidateView& pairs, double suction, const CapillarySettings& s,
                                  NetworkContent content, BridgeNetwork& net) {
  require_positive("suction", suction);
  evaluate_and_compact(law, radius, pairs, suction, s, content, net);
  const bool in_place = content == NetworkContent::forces; // net.force holds the law's forces
  if (s.network == BridgeNetworkRule::contacts) update_held_pairs(net);
  const FusionRule& rule = fusion_rule(s.variant);
  const std::size_t nb = net.size();
  net.force.resize(nb); // (in place: already)
  if (rule.uses_band()) {
    require_input(s.angle_rule == FusionAngleRule::own, "fusion angle rule", 0.0,
                  "yade-id-order only with a counting fusion rule (Yade's checkFusion counts)");
    regularised_.evaluate(radius.size(), net.ends, rule.measure, s.fusion_band, net.fusion,
                          net.fusion_weight);
    incidence_ = &regularised_.incidence();
    const double* pendular = in_place ? net.force.data() : net.pendular_force.data();
    for (std::size_t k = 0; k < nb; ++k)
      net.force[k] = fused_force(rule.force, pendular[k], net.fusion_weight[k]);
  } else {
    fusion_.count(radius.size(), net.ends, net.fusion, s.angle_rule);
    incidence_ = &fusion_.incidence();
    net.fusion_weight.clear();
    // serial (vector lanes): too cheap for a parallel region (a barrier under load)
    if (in_place)
      detail::fuse_forces_in_place(rule.force, nb, net.fusion.data(), net.force.data());
    else
      detail::fused_forces(rule.force, nb, net.pendular_force.data(), net.fusion.data(), net.force.data());
  }
  // No eq. (5) here: the air totals and added volumes are left empty (their storage kept).
  std::vector<double> keep = std::move(net.air.added_volume);
  keep.clear();
  net.air = AirRedistribution{};
  net.air.added_volume = std::move(keep);
  net.added_volume.clear();
}

void NetworkBuilder::build(const bridge::BridgeLaw& law, std::span<const double> radius,
                           const CandidateView& pairs, double suction, const CapillarySettings& s,
                           double max_me, double pore_volume, BridgeNetwork& net) {
  build_forces(law, radius, pairs, suction, s, NetworkContent::full, net); // eq. (5): pendular volumes
  // Eq. (5) only for the rules that redistribute the air (with the fusion number the rule uses); the others
  // keep the pendular volumes (f = 0).
  const FusionRule& rule = fusion_rule(s.variant);
  if (rule.redistributes_air && rule.uses_band())
    redistribute_air(net.pendular_volume, std::span<const double>(net.fusion_weight), pore_volume, max_me,
                     net.air);
  else
    redistribute_air(net.pendular_volume,
                     rule.redistributes_air ? std::optional(std::span<const int>(net.fusion)) : std::nullopt,
                     pore_volume, max_me, net.air);
  net.added_volume = net.air.added_volume;
}

} // namespace wetdem::capillary
