#include "capillary/network_builder.hpp"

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
[[noreturn]] void rethrow_with_pair(const std::exception_ptr& e, const CandidatePairs& pairs,
                                    std::span<const double> radius, std::size_t k, double suction) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& err) {
    std::ostringstream msg;
    msg.precision(9);
    msg << err.what() << " [bridge between particles " << pairs.i[k] << " and " << pairs.j[k] << ": radii "
        << radius[static_cast<std::size_t>(pairs.i[k])] << ", "
        << radius[static_cast<std::size_t>(pairs.j[k])] << " m, distance " << pairs.branch[k].norm()
        << " m, suction " << suction << " Pa]";
    throw InputError(msg.str());
  }
}

void resize_bridges(BridgeNetwork& net, std::size_t n) {
  net.ends.resize(n);
  net.branch.resize(n);
  net.pendular_volume.resize(n);
  net.pendular_force.resize(n);
}

std::uint64_t pair_key(int i, int j) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}

// The last rupture gap a thread computed, by radii (equal spheres share it).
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

void NetworkBuilder::evaluate_and_compact(const bridge::BridgeLaw& law, std::span<const double> radius,
                                          const CandidatePairs& pairs, double suction,
                                          const CapillarySettings& s, BridgeNetwork& net) {
  const std::size_t n = pairs.size();
  queries_.resize(n);
  states_.resize(n);
  candidate_.resize(n);
  if (rupture_filter_) {
    if (rupture_law_ != &law || rupture_suction_ != suction || rupture_angle_ != s.contact_angle ||
        rupture_gamma_ != s.surface_tension) { // another law or suction: no gap kept applies
      rupture_ri_.clear();
      rupture_rj_.clear();
      rupture_law_ = &law;
      rupture_suction_ = suction;
      rupture_angle_ = s.contact_angle;
      rupture_gamma_ = s.surface_tension;
    }
    rupture_ri_.resize(n, std::numeric_limits<double>::quiet_NaN());
    rupture_rj_.resize(n, std::numeric_limits<double>::quiet_NaN());
    rupture_.resize(n);
    memo_.resize(n);
    memo_of_.resize(n);
  }
  const int threads = dem::go_parallel(n) ? omp_get_max_threads() : 1;
  for (auto* v : {&share_begin_, &share_queries_, &share_bridges_})
    v->assign(static_cast<std::size_t>(threads), 0);
  resize_bridges(net, n); // room for every candidate (one barrier less in the region below)
  // Exceptions must not leave an OpenMP region: the failure of the lowest pair index is kept and rethrown,
  // whatever the thread count.
  std::size_t first_failure = n;
  std::exception_ptr failure;
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num()),
               nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    std::size_t nq = 0;
    LastRupture last;
    for (std::size_t k = lo; k < hi; ++k) {
      const double ri = radius[static_cast<std::size_t>(pairs.i[k])],
                   rj = radius[static_cast<std::size_t>(pairs.j[k])];
      double gap = pairs.branch[k].norm() - ri - rj;
      if (gap <= s.contact_tolerance * std::min(ri, rj)) gap = 0.0; // touching or overlapping: a contact
      if (s.path == WettingPath::wetting && gap > 0.0) continue;
      if (s.network == BridgeNetworkRule::contacts && gap > 0.0 &&
          !std::binary_search(held_.begin(), held_.end(), pair_key(pairs.i[k], pairs.j[k])))
        continue; // apart and not holding a bridge: none forms without contact
      if (rupture_filter_ && gap > 0.0) {
        if (!(last.ri == ri && last.rj == rj)) last = {ri, rj, rupture_gap(law, k, ri, rj, suction, s)};
        if (gap > last.gap * (1.0 + 1e-9)) continue; // past rupture: no bridge
      }
      queries_[lo + nq] = bridge::BridgeQuery{ri, rj, gap, suction, s.contact_angle, s.surface_tension};
      if (rupture_filter_) memo_of_[lo + nq] = &memo_[k];
      candidate_[lo + nq++] = k;
    }
    try {
      const auto queries = std::span(std::as_const(queries_)).subspan(lo, nq);
      const auto states = std::span(states_).subspan(lo, nq);
      if (rupture_filter_)
        law.evaluate_pairs(queries, states, std::span(std::as_const(memo_of_)).subspan(lo, nq));
      else
        law.evaluate_many(queries, states);
    } catch (...) {
      // The error path only: find the share's first failing query one by one.
      std::size_t k_fail = candidate_[lo];
      std::exception_ptr e = std::current_exception();
      for (std::size_t q = 0; q < nq; ++q)
        try {
          (void)law.evaluate(queries_[lo + q]);
        } catch (...) {
          k_fail = candidate_[lo + q];
          e = std::current_exception();
          break;
        }
#pragma omp critical(wetdem_bridge_failure)
      if (k_fail < first_failure) {
        first_failure = k_fail;
        failure = e;
      }
      nq = 0;
    }
    std::size_t nb = 0;
    for (std::size_t q = 0; q < nq; ++q)
      nb += states_[lo + q].exists ? 1 : 0;
    share_begin_[t] = lo;
    share_queries_[t] = nq;
    share_bridges_[t] = nb;
#pragma omp barrier
    // Compaction in candidate order: each thread writes its own bridges after those of the lower shares
    // (deterministic); `net` holds room for every candidate and is cut to the bridges afterwards.
    std::size_t o = 0;
    for (std::size_t u = 0; u < t; ++u)
      o += share_bridges_[u];
    for (std::size_t q = lo; q < lo + nq; ++q) {
      const bridge::BridgeState& b = states_[q];
      if (!b.exists) continue;
      const std::size_t k = candidate_[q];
      net.ends.i[o] = pairs.i[k];
      net.ends.j[o] = pairs.j[k];
      net.ends.normal[o] = pairs.branch[k].normalized();
      net.ends.angle_i[o] = b.filling_angle_1;
      net.ends.angle_j[o] = b.filling_angle_2;
      net.branch[o] = pairs.branch[k];
      net.pendular_volume[o] = b.volume;
      net.pendular_force[o] = b.force;
      ++o;
    }
  }
  std::size_t total = 0;
  for (std::size_t b : share_bridges_)
    total += b;
  resize_bridges(net, total);
  if (failure) rethrow_with_pair(failure, pairs, radius, first_failure, suction);
}

void NetworkBuilder::update_held_pairs(const BridgeNetwork& net) {
  held_.resize(net.size());
  for (std::size_t k = 0; k < net.size(); ++k)
    held_[k] = pair_key(net.ends.i[k], net.ends.j[k]);
  std::sort(held_.begin(), held_.end());
}

void NetworkBuilder::build_forces(const bridge::BridgeLaw& law, std::span<const double> radius,
                                  const CandidatePairs& pairs, double suction, const CapillarySettings& s,
                                  BridgeNetwork& net) {
  require_positive("suction", suction);
  evaluate_and_compact(law, radius, pairs, suction, s, net);
  if (s.network == BridgeNetworkRule::contacts) update_held_pairs(net);
  const FusionRule& rule = fusion_rule(s.variant);
  const std::size_t nb = net.size();
  net.force.resize(nb);
  if (rule.uses_band()) {
    require_input(s.angle_rule == FusionAngleRule::own, "fusion angle rule", 0.0,
                  "yade-id-order only with a counting fusion rule (Yade's checkFusion counts)");
    regularised_.evaluate(radius.size(), net.ends, rule.measure, s.fusion_band, net.fusion,
                          net.fusion_weight);
    incidence_ = &regularised_.incidence();
    for (std::size_t k = 0; k < nb; ++k)
      net.force[k] = fused_force(rule.force, net.pendular_force[k], net.fusion_weight[k]);
  } else {
    fusion_.count(radius.size(), net.ends, net.fusion, s.angle_rule);
    incidence_ = &fusion_.incidence();
    net.fusion_weight.clear();
    for (std::size_t k = 0; k < nb; ++k) // serial: too cheap for a parallel region (a barrier under load)
      net.force[k] = fused_force(rule.force, net.pendular_force[k], static_cast<double>(net.fusion[k]));
  }
  // No eq. (5) here: the air totals and added volumes are left empty (their storage kept).
  std::vector<double> keep = std::move(net.air.added_volume);
  keep.clear();
  net.air = AirRedistribution{};
  net.air.added_volume = std::move(keep);
  net.added_volume.clear();
}

void NetworkBuilder::build(const bridge::BridgeLaw& law, std::span<const double> radius,
                           const CandidatePairs& pairs, double suction, const CapillarySettings& s,
                           double max_me, double pore_volume, BridgeNetwork& net) {
  build_forces(law, radius, pairs, suction, s, net);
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
