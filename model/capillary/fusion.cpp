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
#if defined(__x86_64__)
#include <immintrin.h>
#endif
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
  self_image.clear();
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.i[k] == b.j[k]) self_image.push_back(static_cast<std::uint32_t>(b.i[k]));
  std::sort(self_image.begin(), self_image.end());
  self_image.erase(std::unique(self_image.begin(), self_image.end()), self_image.end());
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
  // Both angles read and one selected: no branch, and a loop over ends vectorises (the count's gather).
  if (rule == FusionAngleRule::own) {
    const double on_i = b.angle_i[k], on_j = b.angle_j[k];
    return j_end ? on_j : on_i;
  }
  // The i end is on the lower original id: candidates come with i <= j, and the DEM orients its pairs by
  // original id also when its memory order differs (dem/spatial_order.hpp).
  const double on_lower = std::min(std::max(b.angle_i[k], b.angle_j[k]), 0.5 * std::numbers::pi),
               on_higher = std::min(b.angle_i[k], b.angle_j[k]);
  const double angle[2] = {on_lower, on_higher};
  return angle[j_end ? 1 : 0];
}

namespace {
// The clones of the count's loops where GCC targets x86-64, picked at load time: AVX-512 (x86-64-v4), AVX2
// and the baseline. The pair loop's AVX-512 form is written with intrinsics (count_fast_avx512: GCC 12 splits
// AVX-512 vector-extension masks lane by lane). x86-64-v4 has FMA: this file is built with -ffp-contract=off
// (capillary/CMakeLists.txt), so nothing contracts a * b + c; every clone performs the element operations of
// the scalar code in its order: the same bits on any CPU.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define FUSION_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define FUSION_CLONES
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WETDEM_FUSION_AVX512 1
#else
#define WETDEM_FUSION_AVX512 0
#endif

constexpr double half_pi = 0.5 * std::numbers::pi;

// The cosines and sines of n angles (np >= n: the padding too), a vector loop. Error <= 1e-15: caps_meet's
// 1e-12 band holds; the rare angle outside [0, pi/2] is redone by fast_cos_sin (its std::cos / std::sin
// branch).
FUSION_CLONES void cos_sin(const double* __restrict angle, double* __restrict cs, double* __restrict sn,
                           std::size_t n, std::size_t np) {
  std::int64_t outside = 0;
#pragma omp simd reduction(| : outside)
  for (std::size_t y = 0; y < np; ++y) {
    const bridge::CosSin v = bridge::fast_cos_sin_in_range(angle[y]);
    cs[y] = v.cos;
    sn[y] = v.sin;
    outside |= (angle[y] >= 0.0 ? 0 : 1) | (angle[y] <= half_pi ? 0 : 1); // [0, pi/2]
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

// The bridge ends of a chunk of particles, gathered in incidence order into contiguous arrays (structure of
// arrays, one per thread, grown as needed): the branch direction seen from the particle, the end's test
// angle (fusion_test_angle, the one definition), its cosine and sine, and its overlap count. Each bridge end
// belongs to one particle, so each end's angle, cosine and sine are computed once per count, here, in one
// vector loop per chunk. `slack` ends past the last are zeros: a lane block reads (and adds zeros) past a
// particle's ends.
class ChunkCaps {
public:
  static constexpr std::size_t slack = 8; // the widest lane block (count_fast_avx512)
  double *ux = nullptr, *uy = nullptr, *uz = nullptr, *angle = nullptr, *cs = nullptr, *sn = nullptr;
  std::int32_t* count = nullptr;

  // The ends at incidence positions [lo, lo + n), at y = position - lo.
  [[gnu::always_inline]] void gather(const BridgeIncidence& inc, const BridgeEnds& b, FusionAngleRule rule,
                                     std::size_t lo, std::size_t n) {
    reserve(n + slack);
    const std::uint32_t* end = inc.end.data() + lo;
    for (std::size_t y = 0; y < n; ++y) { // one loop over the chunk's ends, branch-free
      const std::uint32_t k = end[y] / 2, j_end = end[y] % 2;
      const double sign = 1.0 - 2.0 * j_end; // the j end sees the branch vector reversed
      ux[y] = sign * b.normal[k].x();
      uy[y] = sign * b.normal[k].y();
      uz[y] = sign * b.normal[k].z();
      angle[y] = fusion_test_angle(b, k, j_end == 1, rule);
    }
    for (std::size_t y = n; y < n + slack; ++y) // a fixed count: no call to memset
      ux[y] = uy[y] = uz[y] = angle[y] = 0.0;
    std::fill(count, count + n + slack, 0);
    cos_sin(angle, cs, sn, n, n + slack);
  }

private:
  std::vector<double> values_;
  std::vector<std::int32_t> counts_;
  std::size_t capacity_ = 0;
  void reserve(std::size_t n) {
    if (n <= capacity_) return;
    capacity_ = std::max<std::size_t>(2 * n, 256);
    values_.resize(6 * capacity_);
    counts_.resize(capacity_);
    ux = values_.data();
    uy = ux + capacity_;
    uz = uy + capacity_;
    angle = uz + capacity_;
    cs = angle + capacity_;
    sn = cs + capacity_;
    count = counts_.data();
  }
};

// One particle's ends [s, s + n) of the chunk, every ordered pair of different bridges by caps_meet (its
// exact form near the boundary); overwrites their counts. For a particle holding a bridge to its own image,
// a test angle outside [0, pi/2), or a pair near the boundary.
void count_exactly(ChunkCaps& c, const std::uint32_t* end, std::size_t s, std::size_t n) {
  for (std::size_t x = s; x < s + n; ++x) {
    int count = 0;
    for (std::size_t y = s; y < s + n; ++y)
      if (end[y] / 2 != end[x] / 2)
        count += caps_meet(c.ux[x] * c.ux[y] + c.uy[x] * c.uy[y] + c.uz[x] * c.uz[y], c.angle[x], c.angle[y],
                           c.cs[x], c.sn[x], c.cs[y], c.sn[y]);
    c.count[x] = count;
  }
}

// The fast path (count_fast, count_fast_avx512) for one particle's ends [s, s + n), every test angle in
// [0, pi/2) (else it returns false: the caller counts the particle exactly). Each unordered pair once (the
// test is symmetric to the bit: the dot product's and the cosine form's products commute): the ends x in
// lane blocks against each later end y, lanes masked to x < y, each pair added to both ends' counts (lanes
// past n add zeros). Per pair, caps_meet's common case in its operations and order:
//   dot = ux_x ux_y + uy_x uy_y + uz_x uz_y,  margin = dot - (cos_x cos_y - sin_x sin_y);
// the caps meet iff margin > 1e-12 and do not iff margin < -1e-12; a pair in between (or NaN) makes it return
// false, for caps_meet's exact form.
// caps_meet's clamp of dot to [-1, 1] is left out, which decides no pair differently when 0 <= da, dc < pi/2
// (so 0 <= da + dc < pi): |dot| exceeds 1 only by rounding, and cos_x cos_y - sin_x sin_y is within 1e-14 of
// [-1, 1]. For dot > 1 the unclamped margin is the larger and caps_meet's answer is 1 however it is reached
// (acos(1) = 0 <= da + dc); for dot < -1 it is the smaller and the answer is 0 (acos(-1) = pi > da + dc): an
// unclamped margin past the band gives that answer, one within it goes to caps_meet.

// Lanes of doubles (GCC / Clang vector extensions; the baseline clone splits them into SSE2 halves) and
// their comparison masks (64-bit lanes, -1 where true).
constexpr std::size_t lanes = 4;
using Lanes = double __attribute__((vector_size(lanes * sizeof(double))));
using LaneMask = decltype(Lanes{} < Lanes{});

[[gnu::always_inline]] inline bool count_fast(ChunkCaps& c, std::size_t s, std::size_t n) {
  Lanes index; // lane l: l
  for (std::size_t l = 0; l < lanes; ++l)
    index[l] = static_cast<double>(l);
  LaneMask far = ~LaneMask{};
  for (std::size_t xb = s; xb < s + n; xb += lanes) {
    Lanes ux, uy, uz, cs, sn, angle; // (copied in: a function returning a vector would change the ABI)
    std::memcpy(&ux, c.ux + xb, sizeof(Lanes));
    std::memcpy(&uy, c.uy + xb, sizeof(Lanes));
    std::memcpy(&uz, c.uz + xb, sizeof(Lanes));
    std::memcpy(&cs, c.cs + xb, sizeof(Lanes));
    std::memcpy(&sn, c.sn + xb, sizeof(Lanes));
    std::memcpy(&angle, c.angle + xb, sizeof(Lanes));
    const LaneMask own = index < static_cast<double>(s + n - xb); // lanes x < s + n
    far &= ((angle >= 0.0) & (angle < half_pi)) | ~own;
    LaneMask cx = {};
    for (std::size_t y = xb + 1; y < s + n; ++y) {
      const LaneMask valid = index < static_cast<double>(y - xb); // lanes x < y
      const Lanes dot = ux * c.ux[y] + uy * c.uy[y] + uz * c.uz[y];
      const Lanes margin = dot - (cs * c.cs[y] - sn * c.sn[y]);
      const LaneMask meets = (margin > 1e-12) & valid;
      far &= meets | (margin < -1e-12) | ~valid;
      cx -= meets; // masks are -1
      std::int64_t cy = 0;
      for (std::size_t l = 0; l < lanes; ++l)
        cy -= meets[l];
      c.count[y] += static_cast<std::int32_t>(cy);
    }
    for (std::size_t l = 0; l < lanes; ++l)
      c.count[xb + l] += static_cast<std::int32_t>(cx[l]);
  }
  std::int64_t all_far = -1;
  for (std::size_t l = 0; l < lanes; ++l)
    all_far &= far[l];
  return all_far != 0;
}

#if WETDEM_FUSION_AVX512
// count_fast in AVX-512, 8 lanes: the comparisons give bit masks (no lane extraction; a popcount for y's
// count). The same operations in the same order: the same counts and the same verdict.
[[gnu::target("avx512f,avx512vl,popcnt")]] bool count_fast_avx512(ChunkCaps& c, std::size_t s,
                                                                  std::size_t n) {
  const auto upto = [](std::size_t m) { return static_cast<__mmask8>(m >= 8 ? 0xff : (1u << m) - 1); };
  __mmask8 bad = 0; // a lane with a test angle outside [0, pi/2) or a pair within the band
  for (std::size_t xb = s; xb < s + n; xb += 8) {
    const __m512d ux = _mm512_loadu_pd(c.ux + xb), uy = _mm512_loadu_pd(c.uy + xb),
                  uz = _mm512_loadu_pd(c.uz + xb), cs = _mm512_loadu_pd(c.cs + xb),
                  sn = _mm512_loadu_pd(c.sn + xb), angle = _mm512_loadu_pd(c.angle + xb);
    const __mmask8 own = upto(s + n - xb); // lanes x < s + n
    bad |= static_cast<__mmask8>(_mm512_mask_cmp_pd_mask(own, angle, _mm512_setzero_pd(), _CMP_NGE_UQ) |
                                 _mm512_mask_cmp_pd_mask(own, angle, _mm512_set1_pd(half_pi), _CMP_NLT_UQ));
    __m256i cx = _mm256_setzero_si256(); // 32-bit counts
    for (std::size_t y = xb + 1; y < s + n; ++y) {
      const __mmask8 valid = upto(y - xb); // lanes x < y
      const __m512d dot = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ux, _mm512_set1_pd(c.ux[y])),
                                                      _mm512_mul_pd(uy, _mm512_set1_pd(c.uy[y]))),
                                        _mm512_mul_pd(uz, _mm512_set1_pd(c.uz[y])));
      const __m512d margin = _mm512_sub_pd(dot, _mm512_sub_pd(_mm512_mul_pd(cs, _mm512_set1_pd(c.cs[y])),
                                                              _mm512_mul_pd(sn, _mm512_set1_pd(c.sn[y]))));
      // |margin| <= 1e-12 or NaN: not (margin > 1e-12 or margin < -1e-12).
      const __m512d magnitude = _mm512_abs_pd(margin);
      const __mmask8 meets = _mm512_mask_cmp_pd_mask(valid, margin, _mm512_set1_pd(1e-12), _CMP_GT_OQ);
      bad |= _mm512_mask_cmp_pd_mask(valid, magnitude, _mm512_set1_pd(1e-12), _CMP_NGT_UQ);
      cx = _mm256_mask_sub_epi32(cx, meets, cx, _mm256_set1_epi32(-1));
      c.count[y] += __builtin_popcount(meets);
    }
    // Added lane by lane: a vector load of counts just stored one by one would stall (store forwarding).
    alignas(32) std::int32_t add[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(add), cx);
    for (std::size_t l = 0; l < 8; ++l)
      c.count[xb + l] += add[l];
  }
  return bad == 0;
}
#endif

// The overlap counts of the ends of particles [p_lo, p_hi), each end's count written at its end code.
FUSION_CLONES void count_particles(const BridgeIncidence& inc, const BridgeEnds& b, FusionAngleRule rule,
                                   std::size_t p_lo, std::size_t p_hi, bool avx512, ChunkCaps& caps,
                                   int* end_overlaps) {
  const std::size_t lo = inc.offset[p_lo], n = inc.offset[p_hi] - lo;
  caps.gather(inc, b, rule, lo, n);
  const std::uint32_t* end = inc.end.data() + lo;
  auto self = std::lower_bound(inc.self_image.begin(), inc.self_image.end(), p_lo);
  for (std::size_t p = p_lo; p < p_hi; ++p) {
    const std::size_t s = inc.offset[p] - lo, ends = inc.offset[p + 1] - inc.offset[p];
    const bool self_image = self != inc.self_image.end() && *self == p; // its own bridge twice
    self += self_image ? 1 : 0;
#if WETDEM_FUSION_AVX512
    if (self_image || !(avx512 ? count_fast_avx512(caps, s, ends) : count_fast(caps, s, ends)))
#else
    if (self_image || !count_fast(caps, s, ends))
#endif
      count_exactly(caps, end, s, ends);
  }
  for (std::size_t y = 0; y < n; ++y)
    end_overlaps[end[y]] = caps.count[y];
}
} // namespace

detail::PairKernel& detail::fusion_pair_kernel() {
  static PairKernel kernel = PairKernel::fastest;
  return kernel;
}

void FusionCounter::count(std::size_t particle_count, const BridgeEnds& b, std::vector<int>& m,
                          FusionAngleRule rule) {
  incidence_.update(particle_count, b, false); // the count reads no slots
  end_overlaps_.resize(2 * b.size());
  m.resize(b.size());
  // Per chunk of particles, their ends gathered into contiguous arrays; each end's count written only while
  // its particle is processed (race-free, and integers: the same for any thread count or order).
  constexpr std::size_t chunk = 128; // particles (~1100 ends, ~60 KB gathered: measured best of 32-1024)
#if WETDEM_FUSION_AVX512
  static const bool cpu_avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                                 __builtin_cpu_supports("popcnt");
  const bool avx512 = cpu_avx512 && detail::fusion_pair_kernel() == detail::PairKernel::fastest;
#else
  constexpr bool avx512 = false;
#endif
  const auto chunks = static_cast<std::int64_t>((particle_count + chunk - 1) / chunk),
             nb = static_cast<std::int64_t>(b.size());
#pragma omp parallel if (dem::go_parallel(incidence_.end.size()))
  {
    ChunkCaps caps;
#pragma omp for schedule(dynamic, 4)
    for (std::int64_t c = 0; c < chunks; ++c) {
      const auto lo = static_cast<std::size_t>(c) * chunk;
      count_particles(incidence_, b, rule, lo, std::min(lo + chunk, particle_count), avx512, caps,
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
