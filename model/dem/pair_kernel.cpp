#include "dem/pair_kernel.hpp"

#include "core/target_clones.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define WETDEM_PAIR_AVX512 1
#else
#define WETDEM_PAIR_AVX512 0
#endif

namespace wetdem::dem {

namespace {
// The kernel's clones where GCC or Clang targets x86-64 (core/target_clones.hpp): AVX-512 (x86-64-v4, 8
// doubles a vector, masks for the selects), AVX2 (4 doubles) and the baseline, picked at load time. x86-64-v4
// has FMA, but this library is built with -ffp-contract=off (CMakeLists.txt): no clone contracts a * b + c,
// and add, multiply, divide and sqrt round the same in any lane width: the same bits on any CPU.

constexpr std::size_t lanes = PairBlock::lanes;

// The inputs of one block, structure of arrays (gathered from the particles by the pairs' indices).
struct Gathered {
  double xix[lanes], xiy[lanes], xiz[lanes], xjx[lanes], xjy[lanes], xjz[lanes];
  double ox[lanes], oy[lanes], oz[lanes]; // image shift as doubles
  double ri[lanes], rj[lanes];
  double vix[lanes], viy[lanes], viz[lanes], vjx[lanes], vjy[lanes], vjz[lanes];
  double wix[lanes], wiy[lanes], wiz[lanes], wjx[lanes], wjy[lanes], wjz[lanes];
  double fsx[lanes], fsy[lanes], fsz[lanes];
};

// The pairs' particle indices and image shifts; padding lanes (k >= n) repeat the first pair (a valid index,
// the lanes overwritten by pad()).
struct Ends {
  std::uint32_t i[lanes], j[lanes], c[lanes];
};
void ends(const PairKernelInput& in, std::size_t lo, std::size_t n, Ends& e, Gathered& g) {
  for (std::size_t k = 0; k < lanes; ++k) {
    const std::uint32_t c = in.index[lo + (k < n ? k : 0)];
    const Pair& pr = in.pairs[c];
    e.i[k] = pr.i, e.j[k] = pr.j, e.c[k] = c;
    g.ox[k] = pr.shift.x(), g.oy[k] = pr.shift.y(), g.oz[k] = pr.shift.z();
  }
}

void pad(std::size_t n, Gathered& g) { // padding: a pair at unit distance without contact
  for (std::size_t k = n; k < lanes; ++k) {
    g.xix[k] = g.xiy[k] = g.xiz[k] = g.xjy[k] = g.xjz[k] = 0.0;
    g.xjx[k] = 1.0;
    g.ox[k] = g.oy[k] = g.oz[k] = g.ri[k] = g.rj[k] = 0.0;
    g.vix[k] = g.viy[k] = g.viz[k] = g.vjx[k] = g.vjy[k] = g.vjz[k] = 0.0;
    g.wix[k] = g.wiy[k] = g.wiz[k] = g.wjx[k] = g.wjy[k] = g.wjz[k] = 0.0;
    g.fsx[k] = g.fsy[k] = g.fsz[k] = 0.0;
  }
}

// v[idx[k]] (a Vec3 array as doubles) into x[k], y[k], z[k]: plain copies.
void gather3(const double* v, const std::uint32_t* idx, double* x, double* y, double* z) {
  for (std::size_t k = 0; k < lanes; ++k) {
    const double* e = v + 3 * std::size_t{idx[k]};
    x[k] = e[0], y[k] = e[1], z[k] = e[2];
  }
}

#if WETDEM_PAIR_AVX512
#define WETDEM_AVX512 __attribute__((target("avx512f,avx512vl")))
// gather3 for 8 lanes with AVX-512: each Vec3 one masked 3-double load (no read beyond it), the 8 rows
// transposed into x, y, z by permutes. Moves the same doubles.
WETDEM_AVX512 inline __m512d two_rows(const double* v, const std::uint32_t* idx) {
  const __m256d a = _mm256_maskz_loadu_pd(0x7, v + 3 * std::size_t{idx[0]});
  const __m256d b = _mm256_maskz_loadu_pd(0x7, v + 3 * std::size_t{idx[1]});
  return _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(a), b, 1); // x y z 0 x y z 0
}
WETDEM_AVX512 inline void gather3x8(const double* v, const std::uint32_t* idx, double* x, double* y,
                                    double* z) {
  const __m512d r01 = two_rows(v, idx), r23 = two_rows(v, idx + 2), r45 = two_rows(v, idx + 4),
                r67 = two_rows(v, idx + 6);
  const __m512i xy = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13),
                zz = _mm512_setr_epi64(2, 6, 10, 14, 2, 6, 10, 14);
  const __m512d a = _mm512_permutex2var_pd(r01, xy, r23); // x0..x3 y0..y3
  const __m512d b = _mm512_permutex2var_pd(r45, xy, r67); // x4..x7 y4..y7
  const __m512d c = _mm512_permutex2var_pd(r01, zz, r23); // z0..z3 z0..z3
  const __m512d d = _mm512_permutex2var_pd(r45, zz, r67); // z4..z7 z4..z7
  _mm512_storeu_pd(x, _mm512_maskz_shuffle_f64x2(0xFF, a, b, 0x44));
  _mm512_storeu_pd(y, _mm512_maskz_shuffle_f64x2(0xFF, a, b, 0xEE));
  _mm512_storeu_pd(z, _mm512_maskz_shuffle_f64x2(0xFF, c, d, 0x44));
}

// The inverse: x[k], y[k], z[k] into v[idx[k]] for 8 lanes (masked 3-double stores).
WETDEM_AVX512 inline void scatter3x8(const double* x, const double* y, const double* z,
                                     const std::uint32_t* idx, double* v) {
  const __m512d X = _mm512_loadu_pd(x), Y = _mm512_loadu_pd(y), Z = _mm512_loadu_pd(z);
  const __m512d a = _mm512_maskz_shuffle_f64x2(0xFF, X, Y, 0x44); // x0..x3 y0..y3
  const __m512d b = _mm512_maskz_shuffle_f64x2(0xFF, X, Y, 0xEE); // x4..x7 y4..y7
  const __m512d c = _mm512_maskz_shuffle_f64x2(0xFF, Z, Z, 0x44); // z0..z3 z0..z3
  const __m512d d = _mm512_maskz_shuffle_f64x2(0xFF, Z, Z, 0xEE); // z4..z7 z4..z7
  const __m512i lo = _mm512_setr_epi64(0, 4, 8, 8, 1, 5, 9, 9),
                hi = _mm512_setr_epi64(2, 6, 10, 10, 3, 7, 11, 11);
  const __m512d rows[4] = {_mm512_permutex2var_pd(a, lo, c), _mm512_permutex2var_pd(a, hi, c),
                           _mm512_permutex2var_pd(b, lo, d), _mm512_permutex2var_pd(b, hi, d)};
  for (int r = 0; r < 4; ++r) {
    _mm256_mask_storeu_pd(v + 3 * std::size_t{idx[2 * r]}, 0x7,
                          _mm512_maskz_extractf64x4_pd(0xF, rows[r], 0));
    _mm256_mask_storeu_pd(v + 3 * std::size_t{idx[2 * r + 1]}, 0x7,
                          _mm512_maskz_extractf64x4_pd(0xF, rows[r], 1));
  }
}

WETDEM_AVX512 void gather_avx512(const PairKernelInput& in, const Ends& e, Gathered& g) {
  const double* x = in.position->data();
  const double* v = in.velocity->data();
  const double* w = in.angular_velocity->data();
  const double* fs = in.shear_force->data();
  for (std::size_t h = 0; h < lanes; h += 8) {
    gather3x8(x, e.i + h, g.xix + h, g.xiy + h, g.xiz + h);
    gather3x8(x, e.j + h, g.xjx + h, g.xjy + h, g.xjz + h);
    gather3x8(v, e.i + h, g.vix + h, g.viy + h, g.viz + h);
    gather3x8(v, e.j + h, g.vjx + h, g.vjy + h, g.vjz + h);
    gather3x8(w, e.i + h, g.wix + h, g.wiy + h, g.wiz + h);
    gather3x8(w, e.j + h, g.wjx + h, g.wjy + h, g.wjz + h);
    gather3x8(fs, e.c + h, g.fsx + h, g.fsy + h, g.fsz + h);
  }
}

WETDEM_AVX512 void scatter_shear_avx512(const PairBlock& b, const Ends& e, Vec3* shear) {
  for (std::size_t h = 0; h < lanes; h += 8)
    scatter3x8(b.sx + h, b.sy + h, b.sz + h, e.c + h, shear->data());
}

bool cpu_avx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return yes;
}
#endif

void gather(const PairKernelInput& in, const Ends& e, Gathered& g) {
#if WETDEM_PAIR_AVX512
  if (cpu_avx512()) return gather_avx512(in, e, g);
#endif
  gather3(in.position->data(), e.i, g.xix, g.xiy, g.xiz);
  gather3(in.position->data(), e.j, g.xjx, g.xjy, g.xjz);
  gather3(in.velocity->data(), e.i, g.vix, g.viy, g.viz);
  gather3(in.velocity->data(), e.j, g.vjx, g.vjy, g.vjz);
  gather3(in.angular_velocity->data(), e.i, g.wix, g.wiy, g.wiz);
  gather3(in.angular_velocity->data(), e.j, g.wjx, g.wjy, g.wjz);
  gather3(in.shear_force->data(), e.c, g.fsx, g.fsy, g.fsz);
}

// Every lane as the scalar loop computes one pair (dem/simulation.cpp's history; contact_law.hpp), with the
// branches as selects. Eigen's Vector3d sums (dot, squaredNorm) run x + y first, then + z.
WETDEM_CLONES_AVX512_AVX2 void compute(const Gathered& g, const PairKernelInput& in, PairBlock& b) {
  const double Lx = in.lengths.x(), Ly = in.lengths.y(), Lz = in.lengths.z();
  const double rx = in.strain_rate.x(), ry = in.strain_rate.y(), rz = in.strain_rate.z();
  const double young = in.law.young, alpha = in.law.stiffness_ratio;
  const double mu = in.friction, dt = in.dt;
#pragma omp simd
  for (std::size_t k = 0; k < lanes; ++k) {
    // cell.branch: xj + shift .* L - xi
    const double lx = (g.xjx[k] + g.ox[k] * Lx) - g.xix[k];
    const double ly = (g.xjy[k] + g.oy[k] * Ly) - g.xiy[k];
    const double lz = (g.xjz[k] + g.oz[k] * Lz) - g.xiz[k];
    const double ri = g.ri[k], rj = g.rj[k];
    const double d = std::sqrt((lx * lx + ly * ly) + lz * lz);
    const double overlap = (ri + rj) - d;
    const bool touch = !(overlap <= 0.0);
    const double nx = lx / d, ny = ly / d, nz = lz / d;
    const double kn = pair_normal_stiffness(young, ri, rj); // eq. (1), as ContactLaw
    const double kt = tangential_stiffness(alpha, kn);      // eq. (2)
    const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
    // rotate_shear: the shear force into the new tangent plane, magnitude kept
    double fx = g.fsx[k], fy = g.fsy[k], fz = g.fsz[k];
    const double old = std::sqrt((fx * fx + fy * fy) + fz * fz);
    const double along = (fx * nx + fy * ny) + fz * nz;
    const double px = fx - along * nx, py = fy - along * ny, pz = fz - along * nz;
    const double now = std::sqrt((px * px + py * py) + pz * pz);
    const double keep = old / now;
    const bool turned = old > 0.0, kept = now > 0.0;
    fx = turned ? (kept ? px * keep : 0.0) : fx;
    fy = turned ? (kept ? py * keep : 0.0) : fy;
    fz = turned ? (kept ? pz * keep : 0.0) : fz;
    // Velocity of j's contact point relative to i's, with the cell's strain rate; its tangential part.
    const double cix = g.wiy[k] * nz - g.wiz[k] * ny, ciy = g.wiz[k] * nx - g.wix[k] * nz,
                 ciz = g.wix[k] * ny - g.wiy[k] * nx; // omega_i x n
    const double cjx = g.wjy[k] * nz - g.wjz[k] * ny, cjy = g.wjz[k] * nx - g.wjx[k] * nz,
                 cjz = g.wjx[k] * ny - g.wjy[k] * nx; // omega_j x n
    const double vx = ((g.vjx[k] - aj * cjx) - (g.vix[k] + ai * cix)) + rx * lx;
    const double vy = ((g.vjy[k] - aj * cjy) - (g.viy[k] + ai * ciy)) + ry * ly;
    const double vz = ((g.vjz[k] - aj * cjz) - (g.viz[k] + ai * ciz)) + rz * lz;
    const double vn = (vx * nx + vy * ny) + vz * nz;
    const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;
    // contact_force_step: incremental shear force, Coulomb limit of eq. (3)
    const double kdt = kt * dt;
    fx = fx - kdt * vtx, fy = fy - kdt * vty, fz = fz - kdt * vtz;
    const double fn = kn * overlap;
    const double fs_max = mu * fn;
    const double fs_norm = std::sqrt((fx * fx + fy * fy) + fz * fz);
    const double cap = fs_max / fs_norm;
    const bool slips = fs_norm > fs_max;
    fx = slips ? fx * cap : fx, fy = slips ? fy * cap : fy, fz = slips ? fz * cap : fz;
    // n x fs: the torque arm's direction
    const double tx = ny * fz - nz * fy, ty = nz * fx - nx * fz, tz = nx * fy - ny * fx;
    b.fx[k] = touch ? fn * nx + fx : 0.0;
    b.fy[k] = touch ? fn * ny + fy : 0.0;
    b.fz[k] = touch ? fn * nz + fz : 0.0;
    b.tix[k] = touch ? -ai * tx : 0.0, b.tiy[k] = touch ? -ai * ty : 0.0, b.tiz[k] = touch ? -ai * tz : 0.0;
    b.tjx[k] = touch ? -aj * tx : 0.0, b.tjy[k] = touch ? -aj * ty : 0.0, b.tjz[k] = touch ? -aj * tz : 0.0;
    b.sx[k] = touch ? fx : 0.0, b.sy[k] = touch ? fy : 0.0, b.sz[k] = touch ? fz : 0.0; // lost: history ends
    b.lx[k] = lx, b.ly[k] = ly, b.lz[k] = lz, b.d[k] = d;
    b.kn[k] = kn, b.kt[k] = kt, b.overlap[k] = overlap, b.fn[k] = fn;
  }
}
} // namespace

// The particles of the next block's j ends (random in memory; the i ends are mostly this block's) on their
// way into the cache while this block computes. Only a hint: no result depends on it.
void prefetch_next(const PairKernelInput& in, std::size_t next, std::size_t end) {
  for (std::size_t c = next; c < end; ++c) {
    const std::uint32_t j = in.pairs[in.index[c]].j;
    __builtin_prefetch(&in.position[j]);
    __builtin_prefetch(&in.velocity[j]);
    __builtin_prefetch(&in.angular_velocity[j]);
    __builtin_prefetch(&in.radius[j]);
  }
}

void contact_block(const PairKernelInput& in, std::size_t lo, std::size_t n, PairBlock& out) {
  prefetch_next(in, lo + n, std::min(lo + n + lanes, in.count));
  Ends e;
  Gathered g;
  ends(in, lo, n, e, g);
  gather(in, e, g);
  for (std::size_t k = 0; k < lanes; ++k)
    g.ri[k] = in.radius[e.i[k]], g.rj[k] = in.radius[e.j[k]];
  pad(n, g);
  compute(g, in, out);
  for (std::size_t k = 0; k < lanes; ++k)
    out.touch[k] = !(out.overlap[k] <= 0.0);
#if WETDEM_PAIR_AVX512
  if (n == lanes && cpu_avx512()) return scatter_shear_avx512(out, e, in.shear_force);
#endif
  for (std::size_t k = 0; k < n; ++k)
    in.shear_force[e.c[k]] = out.shear(k);
}

} // namespace wetdem::dem
