#include "capillary/fusion.hpp"

#include "bridge/fast_math.hpp"
#include "capillary/fusion_caps.hpp"
#include "core/enum_names.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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

void BridgeIncidence::update(std::size_t particle_count, const BridgeEnds& b, bool with_slots) {
  if (particle_count == particles_ && (slot.size() == 2 * b.size()) == with_slots && b.i == i_ && b.j == j_)
    return; // the same pairs: rows unchanged
  check_ends(particle_count, b);
  offset.assign(particle_count + 1, 0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    ++offset[static_cast<std::size_t>(b.i[k]) + 1];
    ++offset[static_cast<std::size_t>(b.j[k]) + 1];
  }
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  end.resize(2 * b.size());
  slot.resize(with_slots ? 2 * b.size() : 0);
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (std::size_t k = 0; k < b.size(); ++k)
    for (std::size_t side = 0; side < 2; ++side) {
      const auto e = static_cast<std::uint32_t>(2 * k + side);
      const auto p = static_cast<std::size_t>(side == 0 ? b.i[k] : b.j[k]);
      if (with_slots) slot[e] = fill[p];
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

namespace {
// The cosines and sines of n angles (np >= n: the padding too), a vector loop. Error <= 1e-15: caps_meet's
// 1e-12 band holds; the rare angle outside [0, pi/2] is redone by fast_cos_sin (its std::cos / std::sin
// branch).
WETDEM_VECTOR_CLONES void cos_sin(const double* __restrict angle, double* __restrict cs,
                                  double* __restrict sn, std::size_t n, std::size_t np) {
  std::int64_t outside = 0;
#pragma omp simd reduction(| : outside)
  for (std::size_t y = 0; y < np; ++y) {
    const bridge::CosSin v = bridge::fast_cos_sin_in_range(angle[y]);
    cs[y] = v.cos;
    sn[y] = v.sin;
    outside |= (angle[y] >= 0.0 ? 0 : 1) | (angle[y] <= 0.5 * std::numbers::pi ? 0 : 1); // [0, pi/2]
  }
  if (outside == 0) [[likely]]
    return;
  for (std::size_t y = 0; y < n; ++y)
    if (!bridge::in_fast_cos_sin_range(angle[y])) {
      const bridge::CosSin v = bridge::fast_cos_sin(angle[y]);
      cs[y] = v.cos;
      sn[y] = v.sin;
    }
}

// One particle's bridge ends for its pair loop, gathered into contiguous arrays (structure of arrays, one per
// thread, grown as needed; 64-bit lanes throughout, so the pair loop vectorises): the branch direction seen
// from the particle, the end's test angle (fusion_test_angle, the one definition), its cosine and sine, its
// bridge (as a double: exact, and the pair loop's lanes stay doubles), and the pair loop's counts. The arrays
// are padded to a multiple of `lanes` with ends whose counts are never read. Each bridge end belongs to one
// particle, so each end's angle, cosine and sine are computed once per count, here (no per-end arrays).
class ParticleCaps {
public:
  static constexpr std::size_t lanes = 4;
  double *ux = nullptr, *uy = nullptr, *uz = nullptr, *angle = nullptr, *cs = nullptr, *sn = nullptr,
         *bridge = nullptr;
  std::int64_t *count = nullptr, *rare = nullptr;

  // The ends inc.end[lo, lo + n) of one particle; returns their count rounded up to lanes.
  [[gnu::always_inline]] std::size_t gather(const BridgeIncidence& inc, std::size_t lo, std::size_t n,
                                            const BridgeEnds& b, FusionAngleRule rule) {
    reserve(n + lanes);
    for (std::size_t y = 0; y < n; ++y) {
      const std::uint32_t e = inc.end[lo + y], k = e / 2;
      const double sign = e % 2 == 1 ? -1.0 : 1.0; // the j end sees the branch vector reversed
      ux[y] = sign * b.normal[k].x();
      uy[y] = sign * b.normal[k].y();
      uz[y] = sign * b.normal[k].z();
      angle[y] = fusion_test_angle(b, k, e % 2 == 1, rule);
      bridge[y] = static_cast<double>(k);
    }
    for (std::size_t l = 0; l < lanes; ++l) { // the padding (a fixed count: no call to memset)
      ux[n + l] = uy[n + l] = uz[n + l] = angle[n + l] = 0.0;
      bridge[n + l] = -1.0;
    }
    const std::size_t np = (n + lanes - 1) / lanes * lanes;
    cos_sin(angle, cs, sn, n, np);
    return np;
  }

private:
  std::vector<double> values_;
  std::vector<std::int64_t> ints_;
  std::size_t capacity_ = 0;
  void reserve(std::size_t n) {
    if (n <= capacity_) return;
    capacity_ = std::max<std::size_t>(2 * n, 64);
    values_.resize(7 * capacity_);
    ints_.resize(2 * capacity_);
    ux = values_.data();
    uy = ux + capacity_;
    uz = uy + capacity_;
    angle = uz + capacity_;
    cs = angle + capacity_;
    sn = cs + capacity_;
    bridge = sn + capacity_;
    count = ints_.data();
    rare = count + capacity_;
  }
};

// The number of other bridges' caps meeting the cap of end x, one by one (caps_meet, with its exact form
// near the boundary).
int overlaps_exactly(const ParticleCaps& c, std::size_t n, std::size_t x) {
  int count = 0;
  for (std::size_t y = 0; y < n; ++y)
    if (c.bridge[y] != c.bridge[x])
      count += caps_meet(c.ux[x] * c.ux[y] + c.uy[x] * c.uy[y] + c.uz[x] * c.uz[y], c.angle[x], c.angle[y],
                         c.cs[x], c.sn[x], c.cs[y], c.sn[y]);
  return count;
}

// Four lanes of doubles (GCC / Clang vector extensions; the baseline clone splits them into SSE2 halves) and
// their comparison masks (64-bit lanes, -1 where true).
using Lanes = double __attribute__((vector_size(4 * sizeof(double))));
using LaneMask = decltype(Lanes{} < Lanes{});
static_assert(sizeof(Lanes) == ParticleCaps::lanes * sizeof(double));

// The pair tests of the ends x in [xb, xb + lanes) against every end y < n, into c.count and c.rare: the
// lanes' counts stay in registers across the y loop. Per lane the operations of caps_meet's common case, in
// its order: dot = ux_x uy_y + ..., margin = clamp(dot, -1, 1) - (cos_x cos_y - sin_x sin_y). The test is
// symmetric to the bit (the dot product's and the cosine form's products commute), so the full square gives
// each end its count without a reduction across lanes. c.rare marks an end with a pair within caps_meet's
// band or with angles summing to pi or more: its count is redone by overlaps_exactly().
[[gnu::always_inline]] inline void lane_block(ParticleCaps& c, std::size_t xb, std::size_t n) {
  Lanes ux, uy, uz, ax, cx, sx, bx; // (copied in: a function returning a vector would change the ABI)
  std::memcpy(&ux, c.ux + xb, sizeof(Lanes));
  std::memcpy(&uy, c.uy + xb, sizeof(Lanes));
  std::memcpy(&uz, c.uz + xb, sizeof(Lanes));
  std::memcpy(&ax, c.angle + xb, sizeof(Lanes));
  std::memcpy(&cx, c.cs + xb, sizeof(Lanes));
  std::memcpy(&sx, c.sn + xb, sizeof(Lanes));
  std::memcpy(&bx, c.bridge + xb, sizeof(Lanes));
  const Lanes lo = {-1.0, -1.0, -1.0, -1.0}, hi = {1.0, 1.0, 1.0, 1.0};
  LaneMask count = {}, rare = {};
  for (std::size_t y = 0; y < n; ++y) {
    const double yx = c.ux[y], yy = c.uy[y], yz = c.uz[y], ay = c.angle[y], cy = c.cs[y], sy = c.sn[y],
                 by = c.bridge[y];
    const Lanes dot = ux * yx + uy * yy + uz * yz;
    const Lanes clamped = dot < lo ? lo : (hi < dot ? hi : dot); // std::clamp(dot, -1, 1)
    const Lanes margin = clamped - (cx * cy - sx * sy);
    const Lanes magnitude = margin < 0.0 ? -margin : margin;
    const LaneMask other = bx != by; // not a sphere's bridge to its own image
    const LaneMask near = ~(magnitude > 1e-12), wide = ax + ay >= std::numbers::pi;
    count -= (margin > 0.0) & other; // masks are -1
    rare |= (near | wide) & other;
  }
  for (std::size_t l = 0; l < ParticleCaps::lanes; ++l) {
    c.count[xb + l] = count[l];
    c.rare[xb + l] = rare[l];
  }
}

// The overlap counts of the ends of particles [p_lo, p_hi), each end's count written at its end code.
WETDEM_VECTOR_CLONES void count_particles(const BridgeIncidence& inc, const BridgeEnds& b,
                                          FusionAngleRule rule, std::size_t p_lo, std::size_t p_hi,
                                          ParticleCaps& caps, int* end_overlaps) {
  for (std::size_t p = p_lo; p < p_hi; ++p) {
    const std::size_t lo = inc.offset[p], n = inc.offset[p + 1] - lo;
    if (n == 0) continue;
    const std::size_t np = caps.gather(inc, lo, n, b, rule);
    for (std::size_t xb = 0; xb < np; xb += ParticleCaps::lanes)
      lane_block(caps, xb, n);
    for (std::size_t x = 0; x < n; ++x)
      end_overlaps[inc.end[lo + x]] =
          caps.rare[x] != 0 ? overlaps_exactly(caps, n, x) : static_cast<int>(caps.count[x]);
  }
}
} // namespace

void FusionCounter::count(std::size_t particle_count, const BridgeEnds& b, std::vector<int>& m,
                          FusionAngleRule rule) {
  incidence_.update(particle_count, b, false); // the count reads no slots
  end_overlaps_.resize(2 * b.size());
  m.resize(b.size());
  // Per particle, its ends gathered into contiguous arrays; each end's count written only while its particle
  // is processed (race-free, and integers: the same for any thread count or order).
  constexpr std::size_t chunk = 256; // particles
  const auto chunks = static_cast<std::int64_t>((particle_count + chunk - 1) / chunk),
             nb = static_cast<std::int64_t>(b.size());
#pragma omp parallel if (dem::go_parallel(incidence_.end.size()))
  {
    ParticleCaps caps;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t c = 0; c < chunks; ++c) {
      const auto lo = static_cast<std::size_t>(c) * chunk;
      count_particles(incidence_, b, rule, lo, std::min(lo + chunk, particle_count), caps,
                      end_overlaps_.data());
    }
#pragma omp for schedule(static) nowait // the region's end is the barrier
    for (std::int64_t sk = 0; sk < nb; ++sk) {
      const auto k = static_cast<std::size_t>(sk);
      m[k] = end_overlaps_[2 * k] + end_overlaps_[2 * k + 1];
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
