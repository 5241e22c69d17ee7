#include "dem/leapfrog.hpp"

#include <algorithm>
#include <cstdint>
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define WETDEM_LEAPFROG_AVX512 1
#else
#define WETDEM_LEAPFROG_AVX512 0
#endif

namespace wetdem::dem {

namespace {
#if WETDEM_LEAPFROG_AVX512
#define WETDEM_AVX512 __attribute__((target("avx512f,avx512vl")))
// damp() of move_particle on 8 components: f - (alpha |f|) sign(v), sign as 1, -1 or +0.
WETDEM_AVX512 inline __m512d damped(__m512d f, __m512d v, __m512d alpha) {
  const __m512d zero = _mm512_setzero_pd();
  __m512d s = _mm512_mask_mov_pd(zero, _mm512_cmp_pd_mask(v, zero, _CMP_GT_OQ), _mm512_set1_pd(1.0));
  s = _mm512_mask_mov_pd(s, _mm512_cmp_pd_mask(v, zero, _CMP_LT_OQ), _mm512_set1_pd(-1.0));
  const __m512d abs_f =
      _mm512_castsi512_pd(_mm512_and_si512(_mm512_castpd_si512(f), _mm512_set1_epi64(0x7fffffffffffffffLL)));
  return _mm512_sub_pd(f, _mm512_mul_pd(_mm512_mul_pd(alpha, abs_f), s));
}

// Particles i0 .. i0 + 7: their Vec3 fields as 24 consecutive doubles, three vectors, component e of
// particle e / 3; the per-particle factors dt / m, dt / I and the free flag spread to them by permutes.
WETDEM_AVX512 void move8(Particles& p, std::size_t i0, const Motion& m) {
  double* x = p.position[i0].data();
  double* v = p.velocity[i0].data();
  double* w = p.angular_velocity[i0].data();
  const double* f = p.force[i0].data();
  const double* t = p.torque[i0].data();
  const __m512d dt = _mm512_set1_pd(m.dt), alpha = _mm512_set1_pd(m.damping);
  const __m512d a = _mm512_div_pd(dt, _mm512_loadu_pd(m.mass + i0));
  const __m512d b = _mm512_div_pd(dt, _mm512_loadu_pd(m.inertia + i0));
  unsigned free = 0;
  for (unsigned k = 0; k < 8; ++k)
    free |= unsigned{p.fixed[i0 + k] == 0} << k;
  const __m512d free_d = _mm512_maskz_mov_pd(static_cast<__mmask8>(free), _mm512_set1_pd(1.0));
  const __m512i spread[3] = {_mm512_setr_epi64(0, 0, 0, 1, 1, 1, 2, 2),
                             _mm512_setr_epi64(2, 3, 3, 3, 4, 4, 4, 5),
                             _mm512_setr_epi64(5, 5, 6, 6, 6, 7, 7, 7)};
  for (int q = 0; q < 3; ++q) {
    const __m512d aq = _mm512_maskz_permutexvar_pd(0xFF, spread[q], a),
                  bq = _mm512_maskz_permutexvar_pd(0xFF, spread[q], b);
    const __mmask8 move = _mm512_cmp_pd_mask(_mm512_maskz_permutexvar_pd(0xFF, spread[q], free_d),
                                             _mm512_setzero_pd(), _CMP_NEQ_OQ);
    const __m512d V = _mm512_loadu_pd(v + 8 * q), W = _mm512_loadu_pd(w + 8 * q);
    const __m512d V1 =
        _mm512_mask_add_pd(V, move, V, _mm512_mul_pd(aq, damped(_mm512_loadu_pd(f + 8 * q), V, alpha)));
    const __m512d W1 =
        _mm512_mask_add_pd(W, move, W, _mm512_mul_pd(bq, damped(_mm512_loadu_pd(t + 8 * q), W, alpha)));
    _mm512_storeu_pd(v + 8 * q, V1);
    _mm512_storeu_pd(w + 8 * q, W1);
    _mm512_storeu_pd(x + 8 * q, _mm512_add_pd(_mm512_loadu_pd(x + 8 * q), _mm512_mul_pd(dt, V1)));
  }
}

// std::max(d, x) in each lane: x where d < x (so the same value as the scalar maxima, +0 and -0 alike).
WETDEM_AVX512 inline __m512d max_into(__m512d d, __m512d x) {
  return _mm512_mask_mov_pd(d, _mm512_cmp_pd_mask(d, x, _CMP_LT_OQ), x);
}

// Lane l of a vector over the 24 doubles of 8 Vec3 (component e in vector e / 8, lane e % 8): `first` picks
// lanes of v0 | v1, `last` (mask `from_v2`) of v2. The components k of the 8 particles: k, k + 3, ..., k
// + 21.
struct Component {
  __m512i first, last;
  __mmask8 from_v2;
};

WETDEM_AVX512 inline __m512d gather(const Component& c, __m512d v0, __m512d v1, __m512d v2) {
  return _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(v0, c.first, v1), c.from_v2, c.last, v2);
}

// Particles i0 .. i0 + 7: add_drift's squared displacement (x - x0 s).squaredNorm() = (dx^2 + dy^2) + dz^2
// and growth r - r0 per lane, into the running maxima.
struct DriftLanes {
  __m512d displacement2, growth;
};
WETDEM_AVX512 void drift8(const double* x, const double* r, const DriftReference& ref, const __m512d scale[3],
                          std::size_t i0, DriftLanes& d) {
  const Component xs{_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 2, 5),
                     0xC0};
  const Component ys{_mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 3, 6),
                     0xE0};
  const Component zs{_mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 4, 7),
                     0xE0};
  const double* x0 = ref.position[i0].data();
  __m512d sq[3];
  for (int q = 0; q < 3; ++q) {
    const __m512d dx =
        _mm512_sub_pd(_mm512_loadu_pd(x + 8 * q), _mm512_mul_pd(_mm512_loadu_pd(x0 + 8 * q), scale[q]));
    sq[q] = _mm512_mul_pd(dx, dx);
  }
  const __m512d n2 =
      _mm512_add_pd(_mm512_add_pd(gather(xs, sq[0], sq[1], sq[2]), gather(ys, sq[0], sq[1], sq[2])),
                    gather(zs, sq[0], sq[1], sq[2]));
  d.displacement2 = max_into(d.displacement2, n2);
  d.growth = max_into(d.growth, _mm512_sub_pd(_mm512_loadu_pd(r), _mm512_loadu_pd(ref.radius + i0)));
}

WETDEM_AVX512 double max_lanes(__m512d v, double start) {
  alignas(64) double lane[8];
  _mm512_store_pd(lane, v);
  for (const double x : lane)
    start = std::max(start, x);
  return start;
}

// The scale of each of the 24 components of 8 Vec3: component e of vector q is s[(8 q + e) % 3].
WETDEM_AVX512 void spread(const Vec3& s, __m512d out[3]) {
  for (int q = 0; q < 3; ++q) {
    alignas(64) double lane[8];
    for (int l = 0; l < 8; ++l)
      lane[l] = s[(8 * q + l) % 3];
    out[q] = _mm512_load_pd(lane);
  }
}

// add_drifts for i0 .. hi - 1 a multiple of 8 apart; returns the end reached.
WETDEM_AVX512 std::size_t add_drifts8(const Particles& p, std::size_t i0, std::size_t hi,
                                      const DriftReference& a, ListDrift& da, const DriftReference& b,
                                      ListDrift& db) {
  __m512d sa[3], sb[3];
  spread(a.scale, sa);
  spread(b.scale, sb);
  DriftLanes la{_mm512_set1_pd(da.displacement2), _mm512_set1_pd(da.growth)};
  DriftLanes lb{_mm512_set1_pd(db.displacement2), _mm512_set1_pd(db.growth)};
  __m512d ra = _mm512_set1_pd(da.max_radius), rb = _mm512_set1_pd(db.max_radius);
  std::size_t i = i0;
  for (; i + 8 <= hi; i += 8) {
    const double* x = p.position[i].data();
    const double* r = p.radius.data() + i;
    drift8(x, r, a, sa, i, la);
    drift8(x, r, b, sb, i, lb);
    const __m512d rv = _mm512_loadu_pd(r);
    ra = max_into(ra, rv);
    rb = max_into(rb, rv);
  }
  da = {max_lanes(la.displacement2, da.displacement2), max_lanes(la.growth, da.growth),
        max_lanes(ra, da.max_radius)};
  db = {max_lanes(lb.displacement2, db.displacement2), max_lanes(lb.growth, db.growth),
        max_lanes(rb, db.max_radius)};
  return i;
}

bool cpu_avx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return yes;
}
#endif
} // namespace

void move_particles(Particles& p, std::size_t lo, std::size_t hi, const Motion& m) {
  std::size_t i = lo;
#if WETDEM_LEAPFROG_AVX512
  if (cpu_avx512())
    for (; i + 8 <= hi; i += 8)
      move8(p, i, m);
#endif
  for (; i < hi; ++i)
    move_particle(p, i, m);
}

void add_drifts(const Particles& p, std::size_t lo, std::size_t hi, const DriftReference& a, ListDrift& da,
                const DriftReference& b, ListDrift& db) {
  std::size_t i = lo;
#if WETDEM_LEAPFROG_AVX512
  if (cpu_avx512()) i = add_drifts8(p, lo, hi, a, da, b, db);
#endif
  for (; i < hi; ++i) {
    add_drift(p, a.position[i], a.radius[i], a.scale, i, da);
    add_drift(p, b.position[i], b.radius[i], b.scale, i, db);
  }
}

} // namespace wetdem::dem
