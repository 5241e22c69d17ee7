#pragma once
// Regularised fusion rules (issue #16): fusion numbers that do not jump by whole bridges as two caps begin or
// stop overlapping, so that a relaxed skeleton can settle (with the paper's m, the force F/(1+m) of eq. (6)
// switches by a finite amount at first touch and grains chatter across the switch).
//
// The margin of a pair of caps a, c on one particle is s = delta_a + delta_c - acos(u_a . u_c) (rad): s >= 0
// is the paper's "contacting or overlapped" (fusion.hpp). With a band b > 0 ([fusion] band_deg):
//
//   smooth:     w(s) = clamp(1/2 + s / b, 0, 1)   (0 below -b/2, 1 above +b/2, linear in between)
//               m_eff_i = sum over the pairs of caps of bridge i, on both its particles, of w(s)
//               F'_i = F_i / (1 + m_eff_i)                                        (eq. 6 with m_eff)
//               V_a^i = A min(m_eff_i, MaxMe) / (MaxMe N_b)                       (eq. 5 with m_eff)
//   hysteresis: a pair fuses once s >= +b and unfuses once s <= -b; in between it keeps its previous state
//               (at the first evaluation the paper's state s >= 0; later a pair not fused at the previous
//               evaluation, a new one included, is unfused); m stays an integer and enters eqs. (5) and (6)
//               as the paper's m does.
//
// Consistency with eq. (6) as b -> 0. The paper's weight is the step H(s) (1 for s >= 0). |w(s) - H(s)| <= 1
// and is nonzero only for |s| < b/2, so for every pair with s != 0 w(s) = H(s) as soon as b < 2|s|: on a
// fixed skeleton, where the margins are fixed numbers, m_eff = m exactly (and eqs. 5, 6 give the paper's
// values to the bit) once b is below twice the smallest nonzero |s| of the network. Before that, the error of
// a sum over many pairs whose margins have a smooth density rho(s) near 0 is
//   sum (w - H) ~ N_pairs int_{-b/2}^{b/2} (w(s) - H(s)) rho(s) ds = -N_pairs rho'(0) b^2 / 24 + O(b^3)
// since w - H is odd about s = 0 (the ramp is centred on first touch): the smooth rule converges to the
// paper's Sr and suction stress at second order in b on a random packing (measured: docs/fusion.md, case
// fusion-smooth-convergence). A one-sided ramp, or hysteresis, which shifts the switch by +-b, converges at
// first order only. The only pairs never recovered are those with s = 0 exactly (caps that touch, e.g. a
// lattice exactly at its critical angle), where w = 1/2 against the paper's 1.
//
// The smooth force is continuous in the positions (w is continuous in s, s in the branch vectors and the
// filling angles); its slope is at most F/b per radian of margin, small against the contact stiffness for
// any b of a degree or more (docs/fusion.md).
#include "capillary/fusion.hpp"

#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

namespace wetdem::capillary {

// The default [fusion] band_deg, measured (docs/fusion.md "The default band"): the widest band whose fixed-
// skeleton Sr stays within 2e-3 (the bound of the paper variant's unsettled states) of the paper variant's on
// the 500-sphere random packing (max |dSr| 1.53e-3 at 1 deg, 2.74e-3 at 2 deg); settling measured no better at
// 2 or 4 deg (the relaxed steps that settle with any band settle at 1 deg).
inline constexpr double default_fusion_band_deg = 1.0;

// The smooth rule's weight of one pair of caps with margin s (rad) for band b > 0 (rad).
inline double ramp_weight(double margin, double band) {
  const double w = 0.5 + margin / band;
  return w <= 0.0 ? 0.0 : (w >= 1.0 ? 1.0 : w);
}

// The state of the hysteresis rule between evaluations: the pairs of caps that are fused, each as (the shared
// particle, the far particles of its two bridges, in increasing order). Two bridges between the same two
// particles through different periodic images share a key (cells of at least 3 largest grains have none).
class FusionHistory {
public:
  struct Pair {
    std::uint32_t particle, far_a, far_c;
    bool operator==(const Pair&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Pair& p) const noexcept;
  };
  bool started() const { return started_; } // false before the first evaluation
  bool fused(const Pair& p) const { return fused_.contains(p); }
  std::size_t size() const { return fused_.size(); }
  // The particles moved to other indices (the DEM's spatial order): particle k is now new_from_old[k].
  void permute(std::span<const std::uint32_t> new_from_old);

private:
  friend class RegularisedFusion;
  std::unordered_set<Pair, Hash> fused_;
  bool started_ = false;
};

// Fusion numbers under a regularised rule (smooth or hysteresis), with storage kept between calls (the DEM
// asks every step). m gets the paper's count (the caps that meet, as fusion_numbers()); m_eff the rule's
// fusion number, which eqs. (5) and (6) use. Deterministic: sums in incidence order, the same on any thread
// count (the smooth rule runs particles in parallel as FusionCounter does; hysteresis is serial).
class RegularisedFusion {
public:
  // band in rad, > 0 (InputError otherwise).
  void evaluate(std::size_t particle_count, const BridgeEnds& bridges, OverlapMeasure measure, double band,
                std::vector<int>& m, std::vector<double>& m_eff);
  const BridgeIncidence& incidence() const { return incidence_; }
  // Hysteresis only: the fused pairs after the last evaluate() (carried from one network to the next).
  FusionHistory& history() { return history_; }

private:
  void prepare_slots(const BridgeEnds& b, double band);
  void ramp(std::size_t particle_count, double band);
  void hysteresis(std::size_t particle_count, double band);

  BridgeIncidence incidence_;
  // Per slot: the branch direction seen from the slot's particle, the end's filling angle, the cosine and
  // sine of (angle + band / 4) (a pre-test: pairs with acos(dot) > da + dc + band / 2 weigh 0), the far
  // particle, the paper's count and the rule's weight sum.
  std::vector<double> ux_, uy_, uz_, angle_, cos_, sin_, cos_wide_, sin_wide_, weight_;
  std::vector<std::uint32_t> far_;
  std::vector<int> overlaps_;
  FusionHistory history_, next_;
};

} // namespace wetdem::capillary
