#include "dem/leapfrog.hpp"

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

} // namespace wetdem::dem
