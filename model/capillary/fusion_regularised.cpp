#include "capillary/fusion_regularised.hpp"

#include "bridge/fast_math.hpp"
#include "capillary/fusion_caps.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wetdem::capillary {

std::size_t FusionHistory::Hash::operator()(const Pair& p) const noexcept {
  std::uint64_t h = p.particle;
  h = h * 0x9E3779B97F4A7C15ULL + p.far_a;
  h = h * 0x9E3779B97F4A7C15ULL + p.far_c;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

namespace {
// The margin s = da + dc - acos(dot) of two caps (rad).
inline double cap_margin(double dot, double da, double dc) {
  return da + dc - std::acos(std::clamp(dot, -1.0, 1.0));
}

// True if the pair can be decided without acos as "margin <= -widen * 2" (the caps are farther apart than
// da + dc + 2 widen): dot below cos((da + widen) + (dc + widen)) by more than the cosine form's round-off.
// cw, sw: the cosine and sine of (angle + widen) of each end.
inline bool clearly_apart(double dot, double a_sum_wide, double cwx, double swx, double cwy, double swy) {
  return a_sum_wide < std::numbers::pi && std::clamp(dot, -1.0, 1.0) - (cwx * cwy - swx * swy) < -1e-12;
}
} // namespace

void RegularisedFusion::prepare_slots(const BridgeEnds& b, double band) {
  const BridgeIncidence& inc = incidence_;
  const std::size_t slots = inc.end.size();
  for (auto* v : {&ux_, &uy_, &uz_, &angle_, &cos_, &sin_, &cos_wide_, &sin_wide_, &weight_})
    v->resize(slots);
  far_.resize(slots);
  overlaps_.resize(slots);
  const auto ns = static_cast<std::int64_t>(slots);
#pragma omp parallel for schedule(static) if (dem::go_parallel(slots))
  for (std::int64_t sx = 0; sx < ns; ++sx) {
    const auto x = static_cast<std::size_t>(sx);
    const std::size_t e = inc.end[x], k = e / 2;
    const bool j_end = e % 2 == 1;
    const double sign = j_end ? -1.0 : 1.0; // the j end sees the branch vector reversed
    ux_[x] = sign * b.normal[k].x();
    uy_[x] = sign * b.normal[k].y();
    uz_[x] = sign * b.normal[k].z();
    const double a = fusion_test_angle(b, k, j_end, FusionAngleRule::own); // the one definition (fusion.hpp)
    angle_[x] = a;
    const bridge::CosSin cs = bridge::fast_cos_sin(a), wide = bridge::fast_cos_sin(a + band);
    cos_[x] = cs.cos;
    sin_[x] = cs.sin;
    cos_wide_[x] = wide.cos;
    sin_wide_[x] = wide.sin;
    far_[x] = static_cast<std::uint32_t>(j_end ? b.i[k] : b.j[k]);
    overlaps_[x] = 0;
    weight_[x] = 0.0;
  }
}

void RegularisedFusion::ramp(std::size_t particle_count, double band) {
  const BridgeIncidence& inc = incidence_;
  // Per particle: its pairs of slots; w > 0 needs s > -band/2, so the pre-test widens each angle by band/4
  // (prepare_slots was called with band / 4).
  const auto np = static_cast<std::int64_t>(particle_count);
#pragma omp parallel for schedule(dynamic, 256) if (dem::go_parallel(inc.end.size()))
  for (std::int64_t p = 0; p < np; ++p) {
    const std::size_t lo = inc.offset[static_cast<std::size_t>(p)],
                      hi = inc.offset[static_cast<std::size_t>(p) + 1];
    for (std::size_t x = lo; x < hi; ++x) {
      const std::uint32_t a = inc.end[x] / 2;
      int n = 0;
      double w_sum = 0.0;
      for (std::size_t y = x + 1; y < hi; ++y) {
        if (inc.end[y] / 2 == a) continue; // a sphere bridged to its own periodic image: one bridge
        const double dot = ux_[x] * ux_[y] + uy_[x] * uy_[y] + uz_[x] * uz_[y];
        if (clearly_apart(dot, angle_[x] + angle_[y] + 0.5 * band, cos_wide_[x], sin_wide_[x], cos_wide_[y],
                          sin_wide_[y]))
          continue; // w = 0 and the caps do not meet
        const int meet = detail::caps_meet(dot, angle_[x], angle_[y], cos_[x], sin_[x], cos_[y], sin_[y]);
        const double w = ramp_weight(cap_margin(dot, angle_[x], angle_[y]), band);
        n += meet;
        overlaps_[y] += meet;
        w_sum += w;
        weight_[y] += w;
      }
      overlaps_[x] += n;
      weight_[x] += w_sum;
    }
  }
}

void FusionHistory::permute(std::span<const std::uint32_t> new_from_old) {
  std::unordered_set<Pair, Hash> out;
  out.reserve(fused_.size());
  for (const Pair& p : fused_) {
    const std::uint32_t a = new_from_old[p.far_a], c = new_from_old[p.far_c];
    out.insert({new_from_old[p.particle], std::min(a, c), std::max(a, c)});
  }
  fused_ = std::move(out);
}

void RegularisedFusion::hysteresis(std::size_t particle_count, double band) {
  const BridgeIncidence& inc = incidence_;
  next_.fused_.clear();
  // Serial: the next state is one set (a measured candidate rule, docs/fusion.md). State can be fused only if
  // s > -band: the pre-test widens each angle by band / 2 (prepare_slots was called with band / 2).
  for (std::size_t p = 0; p < particle_count; ++p) {
    const std::size_t lo = inc.offset[p], hi = inc.offset[p + 1];
    for (std::size_t x = lo; x < hi; ++x) {
      const std::uint32_t a = inc.end[x] / 2;
      for (std::size_t y = x + 1; y < hi; ++y) {
        if (inc.end[y] / 2 == a) continue;
        const double dot = ux_[x] * ux_[y] + uy_[x] * uy_[y] + uz_[x] * uz_[y];
        if (clearly_apart(dot, angle_[x] + angle_[y] + band, cos_wide_[x], sin_wide_[x], cos_wide_[y],
                          sin_wide_[y]))
          continue; // unfused, and the caps do not meet
        const int meet = detail::caps_meet(dot, angle_[x], angle_[y], cos_[x], sin_[x], cos_[y], sin_[y]);
        overlaps_[x] += meet;
        overlaps_[y] += meet;
        const double s = cap_margin(dot, angle_[x], angle_[y]);
        const FusionHistory::Pair key{static_cast<std::uint32_t>(p), std::min(far_[x], far_[y]),
                                      std::max(far_[x], far_[y])};
        bool fused = false;
        if (s >= band)
          fused = true;
        else if (s > -band) // inside the band: the previous state (the paper's at the first evaluation)
          fused = history_.started() ? history_.fused(key) : meet == 1;
        if (!fused) continue;
        weight_[x] += 1.0;
        weight_[y] += 1.0;
        next_.fused_.insert(key);
      }
    }
  }
  std::swap(history_.fused_, next_.fused_);
  history_.started_ = true;
}

void RegularisedFusion::evaluate(std::size_t particle_count, const BridgeEnds& b, OverlapMeasure measure,
                                 double band, std::vector<int>& m, std::vector<double>& m_eff) {
  require_input(std::isfinite(band) && band > 0.0 && band < std::numbers::pi, "fusion band (rad)", band,
                "0 < band < pi");
  require_input(measure != OverlapMeasure::count, "overlap measure", 0.0,
                "a regularised rule (ramp or hysteresis); the paper's count is FusionCounter");
  incidence_.update(particle_count, b);
  if (measure == OverlapMeasure::ramp) {
    prepare_slots(b, 0.25 * band);
    ramp(particle_count, band);
  } else {
    prepare_slots(b, 0.5 * band);
    hysteresis(particle_count, band);
  }
  m.resize(b.size());
  m_eff.resize(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t si = incidence_.slot[2 * k], sj = incidence_.slot[2 * k + 1];
    m[k] = overlaps_[si] + overlaps_[sj];
    m_eff[k] = weight_[si] + weight_[sj];
  }
}

} // namespace wetdem::capillary
