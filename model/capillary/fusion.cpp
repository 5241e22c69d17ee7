#include "capillary/fusion.hpp"

#include "bridge/fast_math.hpp"
#include "capillary/fusion_caps.hpp"
#include "core/enum_names.hpp"
#include "core/errors.hpp"
#include "core/target_clones.hpp"
#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <bit>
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

bool BridgeIncidence::update(std::size_t particle_count, const BridgeEnds& b, bool with_slots) {
  if (particle_count == particles_ && (slot.size() == 2 * b.size()) == with_slots && b.i == i_ && b.j == j_)
    return false; // the same pairs: rows unchanged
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
  return true;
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
  // The angle picked through a table of the two arrays: no branch (the ends of a group's gather are random
  // i and j ends; a branch on j_end was mispredicted half the time).
  if (rule == FusionAngleRule::own) {
    const double* const own[2] = {b.angle_i.data(), b.angle_j.data()};
    return own[j_end ? 1 : 0][k];
  }
  // The i end is on the lower original id: candidates come with i <= j, and the DEM orients its pairs by
  // original id also when its memory order differs (dem/spatial_order.hpp).
  const double on_lower = std::min(std::max(b.angle_i[k], b.angle_j[k]), 0.5 * std::numbers::pi),
               on_higher = std::min(b.angle_i[k], b.angle_j[k]);
  const double angle[2] = {on_lower, on_higher};
  return angle[j_end ? 1 : 0];
}

namespace {
// The clones of the count's loops where GCC or Clang targets x86-64 (core/target_clones.hpp): AVX-512
// (x86-64-v4), AVX2 and the baseline. The pair loop's AVX-512 form is written with intrinsics
// (count_fast_avx512: GCC 12 splits AVX-512 vector-extension masks lane by lane). x86-64-v4 has FMA: this
// file is built with -ffp-contract=off (capillary/CMakeLists.txt), so nothing contracts a * b + c; every
// clone performs the element operations of the scalar code in its order: the same bits on any CPU.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WETDEM_FUSION_AVX512 1
#else
#define WETDEM_FUSION_AVX512 0
#endif

constexpr double half_pi = 0.5 * std::numbers::pi;

// The cosines and sines of n angles (np >= n: the padding too), a vector loop. Error <= 1e-15: caps_meet's
// 1e-12 band holds; the rare angle outside [0, pi/2] is redone by fast_cos_sin (its std::cos / std::sin
// branch).
WETDEM_CLONES_AVX512_AVX2 void cos_sin(const double* __restrict angle, double* __restrict cs,
                                       double* __restrict sn, std::size_t n, std::size_t np) {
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

// The bridge ends of particles counted in double precision (count_particles: a particle with more ends than
// a lane group takes, or a lane of a group counted again), gathered in incidence order into contiguous arrays
// (structure of arrays, one per thread, grown as needed): the branch direction seen from the particle, the
// end's test angle (fusion_test_angle, the one definition), its cosine and sine, and its overlap count.
// `slack` ends past the last are zeros: a lane block reads (and adds zeros) past a particle's ends.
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

// The overlap counts of the ends of particles [p_lo, p_hi) in double precision (caps_meet's test, lane blocks
// of each particle's own ends), each end's count written at its end code.
WETDEM_CLONES_AVX512_AVX2 void count_particles(const BridgeIncidence& inc, const BridgeEnds& b,
                                               FusionAngleRule rule, std::size_t p_lo, std::size_t p_hi,
                                               bool avx512, ChunkCaps& caps, int* end_overlaps) {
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

// The lane groups: 16 particles side by side, the pair test in single precision with a rigorous band.
//
// The particles with 1 to max_group_ends ends are sorted by their end count within windows of group_window
// particles and taken 16 at a time: a lane group, each particle one lane, its ends slot by slot (position
// 16 slot + lane, in incidence order), a lane with fewer ends than the group's slots padded. The pair of
// slots (a, b), a < b, is tested for the 16 particles at once: no lane block, no broadcast, no per-particle
// loop, every lane a particle's pair (bar the pads).
//
// The test runs in float, as a filter with a rigorous band: it decides a pair only where its float margin
// f = dot_f - (cos_f a cos_f c - sin_f a sin_f c) lies outside [-lane_band, lane_band], and then decides it
// as the literal criterion acos(clamp(dot)) <= fl(da + dc) does (dot: the double dot product of the double
// normals, fusion_caps.hpp). A lane with any pair within the band, a normal longer than sqrt(1.02), a test
// angle outside [0, pi/2) or a bridge to its own image is counted again by count_particles (double, caps_meet
// near its 1e-12 band, acos there): the counts are the literal criterion's, integer for integer.
// Why (u = 2^-24, float rounding; normals |n| <= 1.01 by the check, angles in [0, pi/2)):
//  - S = fl(da + dc) <= 2 (pi_d / 2 - ulp) < pi: the literal's da + dc >= pi never holds.
//  - dot_f (floats of the normals, products and sums in float) differs from the double dot by at most
//    (3 + 2) u |n_a| |n_c| (1 + 1e-6) + 4e-16 <= 3.1e-7.
//  - cos_f, sin_f (lane_cos_sin) are within eps = 5e-7 of cos, sin (test_fusion_count checks the bound):
//    the float product term within 4 eps (1 + eps) + 3 u (1 + 2 eps)^2 <= 2.2e-6 of cos da cos dc - sin da
//    sin dc, which is within |S - (da + dc)| <= 3.5e-16 of cos S; the last subtraction rounds by
//    <= u |f| <= 1.3e-7.
//  So |f - (dot - cos S)| <= E = 2.7e-6. If f > lane_band (1.5e-5 > E + 1e-15), dot > cos S + 1e-15: for
//  dot >= 1 the literal's acos(1) = 0 <= S holds, else acos(dot) < S - 1e-15 and the computed acos (within
//  an ulp, 4.5e-16) is <= S: the caps meet. If f < -lane_band, dot < cos S - 1e-15: dot <= -1 gives
//  acos(-1) = pi > S, else acos(dot) > S + 1e-15: they do not. A NaN fails both comparisons (and the
//  angle and normal checks catch non-finite input first).
constexpr std::size_t group_lanes = 16;
// Particles sorted by their end count together (measured: 128 slower, 512 alike).
constexpr std::size_t group_window = 2048;
constexpr std::size_t max_group_ends = 48; // a particle with more: count_particles alone
constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
constexpr float lane_band = 0x1p-16f;     // 1.5e-5
constexpr float lane_norm2_limit = 1.02f; // |n|^2 of a normal (float) the band's proof allows
constexpr float pad_t = 2.0f;             // a pad's t (outside lane_cos_sin's [-pi/4, pi/4])
// A pad's cosine and sine: cos_p^2 - sin_p^2 = 12 and cos_p c - sin_p s = 4 c + 2 s >= 2 (c + s) >= 1.9 for a
// real end's c, s >= -eps (c + s >= 1 - 2 eps): with its zero normal a pad's margin is <= -1.9, never met,
// far from the band.
constexpr float pad_cos = 4.0f, pad_sin = -2.0f;

// One group's ends in single precision (per-thread scratch, grown as needed): the normal seen from the
// particle, t = test angle - pi/4 (NaN outside [0, pi/2), pad_t for a pad), then cos and sin of the angle,
// and each position's overlap count.
class GroupCaps {
public:
  float *ux = nullptr, *uy = nullptr, *uz = nullptr, *t = nullptr, *cs = nullptr, *sn = nullptr;
  std::int32_t* count = nullptr;

  // Room for n positions (the counts zeroed). The seven columns in one block, each 64-byte aligned and
  // staggered by 256 bytes past a multiple of 4 KB (a count's store never aliases a column's load in the
  // 4 KB address bits: no false store-to-load dependency, whatever the allocator returns).
  void reserve(std::size_t n) {
    if (n > capacity_) {
      capacity_ = std::max<std::size_t>(2 * n, 512);
      const std::size_t stride = (capacity_ * sizeof(float) + 4095) / 4096 * 4096 + 256; // bytes
      block_.resize(7 * stride + 64); // (operator new: objects are created implicitly, C++20)
      unsigned char* base = block_.data();
      base += (64 - reinterpret_cast<std::uintptr_t>(base) % 64) % 64;
      float* column[6];
      for (std::size_t i = 0; i < 6; ++i)
        column[i] = reinterpret_cast<float*>(base + i * stride);
      ux = column[0];
      uy = column[1];
      uz = column[2];
      t = column[3];
      cs = column[4];
      sn = column[5];
      count = reinterpret_cast<std::int32_t*>(base + 6 * stride);
    }
    std::fill(count, count + n, 0);
  }

private:
  std::vector<unsigned char> block_;
  std::size_t capacity_ = 0;
};

// A test angle in [0, pi/2) as lane_cos_sin's t = angle - pi/4 (pi/4 in two parts), rounded to float.
constexpr double quarter_pi_hi = 0.78539816339744828, quarter_pi_lo = 3.0616169978683830e-17;
inline float lane_t(double angle) {
  return static_cast<float>((angle - quarter_pi_hi) - quarter_pi_lo);
}

// The ends of group positions end[0 .. n) into the columns (pads[s]: the pad lanes of slot s), branch-free:
// a pad reads the end its code names (a real end of its group) and is overwritten.
WETDEM_CLONES_AVX512_AVX2 void gather_group(const BridgeEnds& b, FusionAngleRule rule,
                                            const std::uint32_t* __restrict end,
                                            const std::uint16_t* __restrict pads, std::size_t n,
                                            float* __restrict ux, float* __restrict uy, float* __restrict uz,
                                            float* __restrict t) {
  const Eigen::Vector3d* normal = b.normal.data();
  for (std::size_t q = 0; q < n; ++q) {
    const bool pad = (pads[q / group_lanes] >> (q % group_lanes) & 1u) != 0;
    const std::uint32_t k = end[q] / 2, j_end = end[q] % 2;
    const double sign = 1.0 - 2.0 * j_end; // the j end sees the branch vector reversed
    const double angle = fusion_test_angle(b, k, j_end != 0, rule);
    const bool in_range = angle >= 0.0 && angle < half_pi;
    ux[q] = pad ? 0.0f : static_cast<float>(sign * normal[k].x());
    uy[q] = pad ? 0.0f : static_cast<float>(sign * normal[k].y());
    uz[q] = pad ? 0.0f : static_cast<float>(sign * normal[k].z());
    t[q] = pad ? pad_t : (in_range ? lane_t(angle) : std::numeric_limits<float>::quiet_NaN());
  }
}

#if WETDEM_FUSION_AVX512
// One end as [x y z angle]: its normal by a masked 256-bit load, the
// test angle as the fourth element (the own rule's from angle_i or angle_j by its address, else
// fusion_test_angle's).
template <bool own>
[[gnu::target("avx512f,avx512vl"), gnu::always_inline]] inline __m256d
end_vector(const BridgeEnds& b, FusionAngleRule rule, std::uint32_t code) {
  const std::uint32_t k = code / 2, j = code % 2;
  // fusion_test_angle, the one definition (inlined: the own rule's both angles read, one selected).
  const __m256d angle = _mm256_set1_pd(fusion_test_angle(b, k, j != 0, own ? FusionAngleRule::own : rule));
  return _mm256_blend_pd(_mm256_maskz_loadu_pd(0x7, b.normal[k].data()), angle, 0x8);
}
// Ends c, d as [x y z a x y z a].
template <bool own>
[[gnu::target("avx512f,avx512vl"), gnu::always_inline]] inline __m512d
end_pair(const BridgeEnds& b, FusionAngleRule rule, const std::uint32_t* code) {
  const __m512d lo =
      _mm512_maskz_insertf64x4(0xff, _mm512_setzero_pd(), end_vector<own>(b, rule, code[0]), 0);
  return _mm512_maskz_insertf64x4(0xff, lo, end_vector<own>(b, rule, code[1]), 1);
}

// gather_group in AVX-512, 8 ends a step: the ends as [x y z angle] (end_vector), transposed into x, y, z and
// angle vectors by permutes (gathers cost more). The same values as gather_group.
template <bool own>
[[gnu::target("avx512f,avx512vl")]] void
gather_group_avx512(const BridgeEnds& b, FusionAngleRule rule, const std::uint32_t* __restrict end,
                    const std::uint16_t* __restrict pads, std::size_t n, float* __restrict ux,
                    float* __restrict uy, float* __restrict uz, float* __restrict t) {
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double)); // 3 contiguous doubles, no padding
  const __m256i one = _mm256_set1_epi32(1);
  // Element l of a is l, of b 8 + l: two pairs [x y z a x y z a] to [x0 x1 x2 x3 y0 y1 y2 y3] and
  // [z0 z1 z2 z3 a0 a1 a2 a3].
  const __m512i take_xy = _mm512_set_epi64(13, 9, 5, 1, 12, 8, 4, 0),
                take_za = _mm512_set_epi64(15, 11, 7, 3, 14, 10, 6, 2);
  const __m512d zero = _mm512_setzero_pd(), hp = _mm512_set1_pd(half_pi), qhi = _mm512_set1_pd(quarter_pi_hi),
                qlo = _mm512_set1_pd(quarter_pi_lo);
  const __m256 nan = _mm256_set1_ps(std::numeric_limits<float>::quiet_NaN()),
               pad_value = _mm256_set1_ps(pad_t);
  for (std::size_t q = 0; q < n; q += 8) {
    const __m256i e = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(end + q));
    const auto real = static_cast<__mmask8>(~(pads[q / group_lanes] >> (q % group_lanes)));
    const __mmask8 j_end = _mm256_mask_test_epi32_mask(real, e, one);
    const __m512d e01 = end_pair<own>(b, rule, end + q), e23 = end_pair<own>(b, rule, end + q + 2),
                  e45 = end_pair<own>(b, rule, end + q + 4), e67 = end_pair<own>(b, rule, end + q + 6);
    const __m512d xy03 = _mm512_permutex2var_pd(e01, take_xy, e23),
                  xy47 = _mm512_permutex2var_pd(e45, take_xy, e67),
                  za03 = _mm512_permutex2var_pd(e01, take_za, e23),
                  za47 = _mm512_permutex2var_pd(e45, take_za, e67);
    const __m512d x = _mm512_maskz_shuffle_f64x2(0xff, xy03, xy47, 0x44),
                  y = _mm512_maskz_shuffle_f64x2(0xff, xy03, xy47, 0xee),
                  z = _mm512_maskz_shuffle_f64x2(0xff, za03, za47, 0x44),
                  angle = _mm512_maskz_shuffle_f64x2(0xff, za03, za47, 0xee);
    // The j end sees the branch vector reversed; a pad's normal is zero, its t pad_t.
    const __m512d sign =
        _mm512_maskz_mov_pd(real, _mm512_mask_blend_pd(j_end, _mm512_set1_pd(1.0), _mm512_set1_pd(-1.0)));
    const __mmask8 in_range =
        _mm512_cmp_pd_mask(angle, zero, _CMP_GE_OQ) & _mm512_cmp_pd_mask(angle, hp, _CMP_LT_OQ);
    const __m256 tf = _mm512_maskz_cvtpd_ps(0xff, _mm512_sub_pd(_mm512_sub_pd(angle, qhi), qlo));
    _mm256_storeu_ps(ux + q, _mm512_maskz_cvtpd_ps(0xff, _mm512_mul_pd(sign, x)));
    _mm256_storeu_ps(uy + q, _mm512_maskz_cvtpd_ps(0xff, _mm512_mul_pd(sign, y)));
    _mm256_storeu_ps(uz + q, _mm512_maskz_cvtpd_ps(0xff, _mm512_mul_pd(sign, z)));
    _mm256_storeu_ps(t + q, _mm256_mask_blend_ps(real, pad_value, _mm256_mask_blend_ps(in_range, nan, tf)));
  }
}
#endif

// cos and sin of pi/4 + t for the n values t (|t| <= pi/4; a pad's stays a pad, a NaN NaN), in float: sin t
// to t^11 and cos t to t^10 by Horner (remainders t^13/13! <= 7e-12, t^12/12! <= 1.2e-10), then cos x =
// (cos t - sin t) / sqrt 2, sin x = (cos t + sin t) / sqrt 2. Error <= eps = 5e-7 (the rounding of t, of the
// Horner steps and of the rotation; test_fusion_count checks it over [0, pi/2)).
WETDEM_CLONES_AVX512_AVX2 void lane_cos_sin(const float* __restrict t, float* __restrict cs,
                                            float* __restrict sn, std::size_t n) {
  for (std::size_t q = 0; q < n; ++q) {
    const float x = t[q], x2 = x * x;
    const float s =
        x * (1.0f +
             x2 * (-1.0f / 6 +
                   x2 * (1.0f / 120 + x2 * (-1.0f / 5040 + x2 * (1.0f / 362880 + x2 * (-1.0f / 39916800))))));
    const float c =
        1.0f + x2 * (-1.0f / 2 +
                     x2 * (1.0f / 24 + x2 * (-1.0f / 720 + x2 * (1.0f / 40320 + x2 * (-1.0f / 3628800)))));
    constexpr float inv_sqrt2 = 0.70710678118654752440f;
    const bool pad = x == pad_t;
    cs[q] = pad ? pad_cos : (c - s) * inv_sqrt2;
    sn[q] = pad ? pad_sin : (c + s) * inv_sqrt2;
  }
}

// Single-precision lanes (GCC / Clang vector extensions) and their comparison masks (-1 where true).
using FLanes = float __attribute__((vector_size(group_lanes * sizeof(float))));
using ILanes = decltype(FLanes{} < FLanes{});

// The positions' columns (ux, uy, uz, cs, sn of GroupCaps), copied: a store of a count aliases no column.
struct Columns {
  const float* __restrict x, * __restrict y, * __restrict z, * __restrict c, * __restrict s;
};
// One slot's ends in lanes, copied in (a function returning a vector would change the ABI).
struct LaneSlot {
  FLanes x, y, z, c, s;
};
[[gnu::always_inline]] inline void load_slot(LaneSlot& v, const Columns& g, std::size_t slot) {
  const std::size_t p = group_lanes * slot;
  std::memcpy(&v.x, g.x + p, sizeof v.x);
  std::memcpy(&v.y, g.y + p, sizeof v.y);
  std::memcpy(&v.z, g.z + p, sizeof v.z);
  std::memcpy(&v.c, g.c + p, sizeof v.c);
  std::memcpy(&v.s, g.s + p, sizeof v.s);
}

// The pair test of a group of `slots` slots, every pair of slots a < b in its 16 lanes: each met pair added
// to both positions' counts. Returns the lanes to count again (a pair within the band, a test angle outside
// [0, pi/2): a NaN cosine, or a normal beyond the check), as bits.
WETDEM_CLONES_AVX512_AVX2 unsigned count_group(GroupCaps& caps, std::size_t slots) {
  const Columns g{caps.ux, caps.uy, caps.uz, caps.cs, caps.sn};
  std::int32_t* __restrict count = caps.count;
  ILanes bad = {};
  FLanes least = {};
  least += std::numeric_limits<float>::infinity();
  for (std::size_t a = 0; a < slots; ++a) {
    LaneSlot sa;
    ILanes ca;
    load_slot(sa, g, a);
    std::memcpy(&ca, count + group_lanes * a, sizeof ca);
    bad |= ~((sa.c == sa.c) & ((sa.x * sa.x + sa.y * sa.y) + sa.z * sa.z <= lane_norm2_limit));
    for (std::size_t b = a + 1; b < slots; ++b) {
      LaneSlot sb;
      ILanes cb;
      load_slot(sb, g, b);
      std::memcpy(&cb, count + group_lanes * b, sizeof cb);
      const FLanes margin = (sa.x * sb.x + sa.y * sb.y + sa.z * sb.z) - (sa.c * sb.c - sa.s * sb.s);
      const FLanes magnitude = margin < 0.0f ? -margin : margin;
      least = magnitude < least ? magnitude : least;
      const ILanes meets = margin > lane_band;
      ca -= meets; // masks are -1
      cb -= meets;
      std::memcpy(count + group_lanes * b, &cb, sizeof cb);
    }
    std::memcpy(count + group_lanes * a, &ca, sizeof ca);
  }
  bad |= ~(least > lane_band);
  unsigned bits = 0;
  for (std::size_t l = 0; l < group_lanes; ++l)
    bits |= bad[l] != 0 ? 1u << l : 0u;
  return bits;
}

#if WETDEM_FUSION_AVX512
// One slot's ends in AVX-512 registers.
struct SlotCaps {
  __m512 x, y, z, c, s;
};
[[gnu::target("avx512f"), gnu::always_inline]] inline SlotCaps slot_caps(const Columns& g, std::size_t slot) {
  const std::size_t p = group_lanes * slot;
  return {_mm512_loadu_ps(g.x + p), _mm512_loadu_ps(g.y + p), _mm512_loadu_ps(g.z + p),
          _mm512_loadu_ps(g.c + p), _mm512_loadu_ps(g.s + p)};
}
// The lanes whose slot fails the band's premises: a NaN cosine (a test angle outside [0, pi/2)) or a normal
// with |n|^2 > 1.02 (or NaN).
[[gnu::target("avx512f"), gnu::always_inline]] inline __mmask16 unfit(const SlotCaps& a) {
  const __m512 norm2 =
      _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(a.x, a.x), _mm512_mul_ps(a.y, a.y)), _mm512_mul_ps(a.z, a.z));
  return static_cast<__mmask16>(_mm512_cmp_ps_mask(a.c, a.c, _CMP_UNORD_Q) |
                                _mm512_cmp_ps_mask(norm2, _mm512_set1_ps(lane_norm2_limit), _CMP_NLE_UQ));
}
// count_group's margin: (ax bx + ay by + az bz) - (ac bc - as bs).
[[gnu::target("avx512f"), gnu::always_inline]] inline __m512 lane_margin(const SlotCaps& a,
                                                                         const SlotCaps& b) {
  const __m512 dot =
      _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(a.x, b.x), _mm512_mul_ps(a.y, b.y)), _mm512_mul_ps(a.z, b.z));
  return _mm512_sub_ps(dot, _mm512_sub_ps(_mm512_mul_ps(a.c, b.c), _mm512_mul_ps(a.s, b.s)));
}

// count_group in AVX-512 (GCC 12 compiles the vector extension's masks lane by lane in the x86-64-v4 clone),
// two slots a, a + 1 against each later one (twice the independent work per step of the short loops). Each
// pair's margin by count_group's operations: the same counts and lanes (the least |margin| is a minimum, in
// any order).
[[gnu::target("avx512f")]] unsigned count_group_avx512(GroupCaps& caps, std::size_t slots) {
  const Columns g{caps.ux, caps.uy, caps.uz, caps.cs, caps.sn};
  const __m512 band = _mm512_set1_ps(lane_band);
  const __m512i one = _mm512_set1_epi32(1);
  __mmask16 bad = 0;
  __m512 least0 = _mm512_set1_ps(std::numeric_limits<float>::infinity()), least1 = least0;
  std::int32_t* __restrict count = caps.count;
  std::size_t a = 0;
  for (; a + 1 < slots; a += 2) {
    const SlotCaps a0 = slot_caps(g, a), a1 = slot_caps(g, a + 1);
    bad |= static_cast<__mmask16>(unfit(a0) | unfit(a1));
    const __m512 m01 = lane_margin(a0, a1);
    least0 = _mm512_maskz_min_ps(0xffff, _mm512_abs_ps(m01), least0);
    const __mmask16 meets01 = _mm512_cmp_ps_mask(m01, band, _CMP_GT_OQ);
    __m512i c0 = _mm512_loadu_si512(count + group_lanes * a),
            c1 = _mm512_loadu_si512(count + group_lanes * (a + 1));
    c0 = _mm512_mask_add_epi32(c0, meets01, c0, one);
    c1 = _mm512_mask_add_epi32(c1, meets01, c1, one);
    for (std::size_t b = a + 2; b < slots; ++b) {
      const SlotCaps sb = slot_caps(g, b);
      const __m512 m0 = lane_margin(a0, sb), m1 = lane_margin(a1, sb);
      least0 = _mm512_maskz_min_ps(0xffff, _mm512_abs_ps(m0), least0);
      least1 = _mm512_maskz_min_ps(0xffff, _mm512_abs_ps(m1), least1);
      const __mmask16 meets0 = _mm512_cmp_ps_mask(m0, band, _CMP_GT_OQ),
                      meets1 = _mm512_cmp_ps_mask(m1, band, _CMP_GT_OQ);
      c0 = _mm512_mask_add_epi32(c0, meets0, c0, one);
      c1 = _mm512_mask_add_epi32(c1, meets1, c1, one);
      __m512i cb = _mm512_loadu_si512(count + group_lanes * b);
      cb = _mm512_mask_add_epi32(cb, meets0, cb, one);
      _mm512_storeu_si512(count + group_lanes * b, _mm512_mask_add_epi32(cb, meets1, cb, one));
    }
    _mm512_storeu_si512(count + group_lanes * a, c0);
    _mm512_storeu_si512(count + group_lanes * (a + 1), c1);
  }
  if (a < slots) bad |= unfit(slot_caps(g, a)); // the last slot of an odd count: its pairs are done
  bad |= static_cast<__mmask16>(_mm512_cmp_ps_mask(least0, band, _CMP_NGT_UQ) |
                                _mm512_cmp_ps_mask(least1, band, _CMP_NGT_UQ));
  return bad;
}
#endif

// The lane groups of these rows (FusionCounter::LaneGroups).
void build_groups(const BridgeIncidence& inc, std::size_t particle_count, FusionCounter::LaneGroups& g) {
  g.begin.assign(1, 0);
  g.end.clear();
  g.pads.clear();
  g.particle.clear();
  g.exact.clear();
  g.alone.clear();
  const auto ends = [&](std::uint32_t p) { return inc.offset[p + 1] - inc.offset[p]; };
  std::vector<std::uint32_t> order;
  for (std::size_t w = 0; w < particle_count; w += group_window) {
    order.clear();
    for (auto p = static_cast<std::uint32_t>(w); p < std::min(w + group_window, particle_count); ++p)
      if (ends(p) > max_group_ends)
        g.alone.push_back(p);
      else if (ends(p) > 0)
        order.push_back(p);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t p, std::uint32_t q) { return ends(p) < ends(q); });
    for (std::size_t first = 0; first < order.size(); first += group_lanes) {
      const std::size_t used = std::min(group_lanes, order.size() - first);
      const std::uint32_t slots = ends(order[first + used - 1]); // the most in the group (sorted)
      std::uint16_t exact = 0;
      for (std::size_t l = 0; l < group_lanes; ++l) {
        const std::uint32_t p = l < used ? order[first + l] : none;
        g.particle.push_back(p);
        if (p != none && std::binary_search(inc.self_image.begin(), inc.self_image.end(), p))
          exact = static_cast<std::uint16_t>(exact | 1u << l);
      }
      g.exact.push_back(exact);
      // A pad takes the code of its lane's first end (of lane 0's in a lane without a particle): the
      // scatter, last position first, writes the real count over the pad's.
      const auto first_end = [&](std::size_t l) {
        return inc.end[inc.offset[order[first + (l < used ? l : 0)]]];
      };
      for (std::uint32_t s = 0; s < slots; ++s) {
        std::uint16_t pads = 0;
        for (std::size_t l = 0; l < group_lanes; ++l) {
          const bool real = l < used && s < ends(order[first + l]);
          g.end.push_back(real ? inc.end[inc.offset[order[first + l]] + s] : first_end(l));
          pads = static_cast<std::uint16_t>(pads | (real ? 0u : 1u << l));
        }
        g.pads.push_back(pads);
      }
      g.begin.push_back(static_cast<std::uint32_t>(g.end.size()));
    }
  }
  g.built = true;
}
} // namespace

void detail::lane_cos_sin_of(const double* angle, float* cos_angle, float* sin_angle, std::size_t n) {
  std::vector<float> t(n);
  for (std::size_t q = 0; q < n; ++q)
    t[q] = lane_t(angle[q]);
  lane_cos_sin(t.data(), cos_angle, sin_angle, n);
}

detail::PairKernel& detail::fusion_pair_kernel() {
  static PairKernel kernel = PairKernel::fastest;
  return kernel;
}

void FusionCounter::count(std::size_t particle_count, const BridgeEnds& b, std::vector<int>& m,
                          FusionAngleRule rule) {
  // The incidence (the count reads no slots) and its lane groups, both kept while the pairs stay.
  if (incidence_.update(particle_count, b, false) || !groups_.built)
    build_groups(incidence_, particle_count, groups_);
  end_overlaps_.resize(2 * b.size());
  m.resize(b.size());
  // Per group its ends gathered; each end's count written only while its group (or its particle, counted
  // alone) is processed: race-free, and integers: the same for any thread count or order.
#if WETDEM_FUSION_AVX512
  static const bool cpu_avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                                 __builtin_cpu_supports("popcnt");
  const bool avx512 = cpu_avx512 && detail::fusion_pair_kernel() == detail::PairKernel::fastest;
#else
  constexpr bool avx512 = false;
#endif
  const LaneGroups& g = groups_;
  int* overlaps = end_overlaps_.data();
  const auto groups = static_cast<std::int64_t>(g.exact.size()),
             alone = static_cast<std::int64_t>(g.alone.size()), nb = static_cast<std::int64_t>(b.size());
#pragma omp parallel if (dem::go_parallel(incidence_.end.size()))
  {
    GroupCaps columns;
    ChunkCaps caps;
#pragma omp for schedule(dynamic, 8)
    for (std::int64_t sg = 0; sg < groups; ++sg) {
      const auto k = static_cast<std::size_t>(sg);
      const std::uint32_t* end = g.end.data() + g.begin[k];
      const std::uint16_t* pads = g.pads.data() + g.begin[k] / group_lanes;
      const std::size_t n = g.begin[k + 1] - g.begin[k];
      columns.reserve(n);
#if WETDEM_FUSION_AVX512
      if (avx512)
        (rule == FusionAngleRule::own ? gather_group_avx512<true>
                                      : gather_group_avx512<false>)(b, rule, end, pads, n, columns.ux,
                                                                    columns.uy, columns.uz, columns.t);
      else
#endif
        gather_group(b, rule, end, pads, n, columns.ux, columns.uy, columns.uz, columns.t);
      lane_cos_sin(columns.t, columns.cs, columns.sn, n);
#if WETDEM_FUSION_AVX512
      unsigned again =
          avx512 ? count_group_avx512(columns, n / group_lanes) : count_group(columns, n / group_lanes);
#else
      unsigned again = count_group(columns, n / group_lanes);
#endif
      for (std::size_t q = n; q-- > 0;) // last first: a pad's count (0) is overwritten by its real end's
        overlaps[end[q]] = columns.count[q];
      for (again |= g.exact[k]; again != 0; again &= again - 1) {
        const std::uint32_t p =
            g.particle[group_lanes * k + static_cast<std::size_t>(std::countr_zero(again))];
        count_particles(incidence_, b, rule, p, p + 1, avx512, caps, overlaps);
      }
    }
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t a = 0; a < alone; ++a) {
      const std::uint32_t p = g.alone[static_cast<std::size_t>(a)];
      count_particles(incidence_, b, rule, p, p + 1, avx512, caps, overlaps);
    }
#pragma omp for schedule(static) nowait // the region's end is the barrier
    for (std::int64_t sk = 0; sk < nb; ++sk) {
      const auto k = static_cast<std::size_t>(sk);
      m[k] = overlaps[2 * k] + overlaps[2 * k + 1];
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
