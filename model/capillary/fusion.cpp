#include "capillary/fusion.hpp"

#include "bridge/fast_math.hpp"
#include "capillary/fusion_caps.hpp"
#include "core/enum_names.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>

namespace wetdem::capillary {

void BridgeEnds::clear() {
  i.clear();
  j.clear();
  normal.clear();
  angle_i.clear();
  angle_j.clear();
}

void BridgeEnds::resize(std::size_t n) {
  i.resize(n);
  j.resize(n);
  normal.resize(n);
  angle_i.resize(n);
  angle_j.resize(n);
}

void BridgeEnds::push_back(int pi, int pj, const Eigen::Vector3d& n, double delta_i, double delta_j) {
  i.push_back(pi);
  j.push_back(pj);
  normal.push_back(n);
  angle_i.push_back(delta_i);
  angle_j.push_back(delta_j);
}

namespace {
using detail::caps_meet;

void check_ends(std::size_t particle_count, const BridgeEnds& b) {
  for (std::size_t k = 0; k < b.size(); ++k) // the message is built only on failure (this loop is hot)
    if (b.i[k] < 0 || b.j[k] < 0 || static_cast<std::size_t>(b.i[k]) >= particle_count ||
        static_cast<std::size_t>(b.j[k]) >= particle_count)
      require_input(false, "bridge particle index", static_cast<double>(k),
                    "both ends must be existing particles");
  if (2 * b.size() > std::numeric_limits<std::uint32_t>::max())
    require_input(false, "bridges", static_cast<double>(b.size()), "at most 2^31 - 1 bridges");
}
} // namespace

void BridgeIncidence::update(std::size_t particle_count, const BridgeEnds& b) {
  if (particle_count == particles_ && b.i == i_ && b.j == j_) return; // the same pairs: rows unchanged
  check_ends(particle_count, b);
  offset.assign(particle_count + 1, 0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    ++offset[static_cast<std::size_t>(b.i[k]) + 1];
    ++offset[static_cast<std::size_t>(b.j[k]) + 1];
  }
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  end.resize(2 * b.size());
  slot.resize(2 * b.size());
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (std::size_t k = 0; k < b.size(); ++k)
    for (std::size_t side = 0; side < 2; ++side) {
      const auto e = static_cast<std::uint32_t>(2 * k + side);
      const auto p = static_cast<std::size_t>(side == 0 ? b.i[k] : b.j[k]);
      slot[e] = fill[p];
      end[fill[p]++] = e;
    }
  particles_ = particle_count;
  i_ = b.i;
  j_ = b.j;
}

// One row a name (core/enum_names.hpp).
constexpr EnumNames<FusionAngleRule, 2> angle_rule_names{
    "fusion angle rule",
    {{{FusionAngleRule::own, "own"}, {FusionAngleRule::yade_id_order, "yade-id-order"}}}};
FusionAngleRule parse_fusion_angle_rule(const std::string& name) {
  return angle_rule_names.parse(name);
}
std::string to_string(FusionAngleRule r) {
  return std::string(angle_rule_names.name(r));
}

double fusion_test_angle(const BridgeEnds& b, std::size_t k, bool j_end, FusionAngleRule rule) {
  if (rule == FusionAngleRule::own) return j_end ? b.angle_j[k] : b.angle_i[k];
  // The i end is on the lower original id: candidates come with i <= j, and the DEM orients its pairs by
  // original id also when its memory order differs (dem/spatial_order.hpp).
  const bool lower_end = !j_end;
  return lower_end ? std::min(std::max(b.angle_i[k], b.angle_j[k]), 0.5 * std::numbers::pi)
                   : std::min(b.angle_i[k], b.angle_j[k]);
}

void FusionCounter::count(std::size_t particle_count, const BridgeEnds& b, std::vector<int>& m,
                          FusionAngleRule rule) {
  incidence_.update(particle_count, b);
  const BridgeIncidence& inc = incidence_;
  // Structure of arrays in incidence order: slot x holds one bridge end on its particle with the branch
  // direction seen from that particle, the end's filling angle, its cosine and sine. The pair loop of a
  // particle then streams over contiguous slots.
  const std::size_t slots = inc.end.size();
  for (auto* v : {&ux_, &uy_, &uz_, &angle_, &cos_, &sin_})
    v->resize(slots);
  overlaps_.resize(slots);
  m.resize(b.size());
  const auto ns = static_cast<std::int64_t>(slots), np = static_cast<std::int64_t>(particle_count),
             nb = static_cast<std::int64_t>(b.size());
  // The pair loop of one particle's slots [lo, hi): the slot's own values in registers, its count local.
  const auto count_overlaps = [end = inc.end.data(), ux = ux_.data(), uy = uy_.data(), uz = uz_.data(),
                               angle = angle_.data(), cs = cos_.data(), sn = sin_.data(),
                               overlaps = overlaps_.data()](std::size_t lo, std::size_t hi) {
    for (std::size_t x = lo; x < hi; ++x) {
      const std::uint32_t a = end[x] / 2;
      const double xx = ux[x], xy = uy[x], xz = uz[x], ax = angle[x], cx = cs[x], sx = sn[x];
      int n = 0;
      for (std::size_t y = x + 1; y < hi; ++y) {
        if (end[y] / 2 == a) continue; // a sphere bridged to its own periodic image: one bridge
        const int meet = caps_meet(xx * ux[y] + xy * uy[y] + xz * uz[y], ax, angle[y], cx, sx, cs[y], sn[y]);
        n += meet;
        overlaps[y] += meet;
      }
      overlaps[x] += n;
    }
  };
#pragma omp parallel if (dem::go_parallel(slots))
  {
    // The last angle's cosine and sine, per thread: equal spheres at equal gaps (lattices) share them.
    double last = std::numeric_limits<double>::quiet_NaN(), last_cos = 1.0, last_sin = 0.0;
#pragma omp for schedule(static)
    for (std::int64_t sx = 0; sx < ns; ++sx) {
      const auto x = static_cast<std::size_t>(sx);
      const std::size_t e = inc.end[x], k = e / 2;
      const double sign = e % 2 == 1 ? -1.0 : 1.0; // the j end sees the branch vector reversed
      ux_[x] = sign * b.normal[k].x();
      uy_[x] = sign * b.normal[k].y();
      uz_[x] = sign * b.normal[k].z();
      const double a = fusion_test_angle(b, k, e % 2 == 1, rule);
      if (a != last) {
        last = a;
        const bridge::CosSin cs = bridge::fast_cos_sin(a); // error <= 1e-15: caps_meet's 1e-12 band holds
        last_cos = cs.cos;
        last_sin = cs.sin;
      }
      angle_[x] = a;
      cos_[x] = last_cos;
      sin_[x] = last_sin;
      overlaps_[x] = 0;
    }
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t p = 0; p < np; ++p)
      count_overlaps(inc.offset[static_cast<std::size_t>(p)], inc.offset[static_cast<std::size_t>(p) + 1]);
#pragma omp for schedule(static) nowait // the region's end is the barrier
    for (std::int64_t sk = 0; sk < nb; ++sk) {
      const auto k = static_cast<std::size_t>(sk);
      m[k] = overlaps_[inc.slot[2 * k]] + overlaps_[inc.slot[2 * k + 1]];
    }
  }
}

std::vector<int> fusion_numbers(std::size_t particle_count, const BridgeEnds& b, FusionAngleRule rule) {
  FusionCounter counter;
  std::vector<int> m;
  counter.count(particle_count, b, m, rule);
  return m;
}

double mean_fusion_number(std::span<const int> m) {
  if (m.empty()) return 0.0;
  const long total = std::accumulate(m.begin(), m.end(), 0L);
  return static_cast<double>(total) / static_cast<double>(m.size());
}

double mean_fusion_number(std::span<const double> m_eff) {
  if (m_eff.empty()) return 0.0;
  double total = 0.0;
  for (double m : m_eff)
    total += m;
  return total / static_cast<double>(m_eff.size());
}

namespace {
// The registry (one row per variant, in enum order: fusion_rule() indexes it).
constexpr FusionRule rules[] = {
    {FusionVariant::none, "none", FusedForce::pendular, OverlapMeasure::count, false,
     "pendular bridges only (no fusion)"},
    {FusionVariant::binary, "binary", FusedForce::zero_fused, OverlapMeasure::count, false,
     "Jiang et al. (2004): F = 0 once m >= 1"},
    {FusionVariant::reduce, "reduce", FusedForce::reduced, OverlapMeasure::count, false,
     "Wang & Li (2015) eq. (6); Yade's binaryFusion = False"},
    {FusionVariant::paper, "paper", FusedForce::reduced, OverlapMeasure::count, true,
     "Wang & Li (2015) eqs. (5) and (6)"},
    {FusionVariant::smooth, "smooth", FusedForce::reduced, OverlapMeasure::ramp, true,
     "wetdem (issue #16): eqs. (5) and (6) with m_eff, a linear ramp over band_deg around first touch"},
    {FusionVariant::hysteresis, "hysteresis", FusedForce::reduced, OverlapMeasure::hysteresis, true,
     "wetdem (issue #16): eqs. (5) and (6), pairs fuse at margin +band_deg and unfuse at -band_deg"},
};
} // namespace

std::span<const FusionRule> fusion_rules() {
  return rules;
}

const FusionRule& fusion_rule(FusionVariant v) {
  const auto k = static_cast<std::size_t>(v);
  require_input(k < std::size(rules) && rules[k].variant == v, "fusion variant", static_cast<double>(k),
                "one of the registered variants");
  return rules[k];
}

std::string fusion_variant_names() {
  std::string names;
  for (const FusionRule& r : rules)
    names += (names.empty() ? "" : ", ") + std::string(r.name);
  return names;
}

FusionVariant parse_fusion_variant(const std::string& name) {
  for (const FusionRule& r : rules)
    if (name == r.name) return r.variant;
  throw InputError("fusion variant '" + name + "': allowed are " + fusion_variant_names());
}

std::string to_string(FusionVariant v) {
  return fusion_rule(v).name;
}

double fused_force(FusionVariant v, double force, int m) {
  return fused_force(fusion_rule(v).force, force, static_cast<double>(m));
}

} // namespace wetdem::capillary
