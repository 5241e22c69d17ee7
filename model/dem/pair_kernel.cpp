#include "dem/pair_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace wetdem::dem {

namespace {
// The kernel's clones where GCC targets x86-64: AVX-512 (x86-64-v4, 8 doubles a vector, masks for the
// selects), AVX2 (4 doubles) and the baseline, picked at load time. x86-64-v4 has FMA, but this library is
// built with -ffp-contract=off (CMakeLists.txt): no clone contracts a * b + c, and add, multiply, divide and
// sqrt round the same in any lane width: the same bits on any CPU.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define WETDEM_PAIR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define WETDEM_PAIR_CLONES
#endif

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

void gather(const PairKernelInput& in, std::size_t lo, std::size_t n, Gathered& g) {
  for (std::size_t k = 0; k < n; ++k) {
    const Pair& pr = in.pairs[lo + k];
    const Vec3 &xi = in.position[pr.i], &xj = in.position[pr.j];
    const Vec3 &vi = in.velocity[pr.i], &vj = in.velocity[pr.j];
    const Vec3 &wi = in.angular_velocity[pr.i], &wj = in.angular_velocity[pr.j];
    const Vec3& fs = in.shear_force[lo + k];
    g.xix[k] = xi.x(), g.xiy[k] = xi.y(), g.xiz[k] = xi.z();
    g.xjx[k] = xj.x(), g.xjy[k] = xj.y(), g.xjz[k] = xj.z();
    g.ox[k] = pr.shift.x(), g.oy[k] = pr.shift.y(), g.oz[k] = pr.shift.z();
    g.ri[k] = in.radius[pr.i], g.rj[k] = in.radius[pr.j];
    g.vix[k] = vi.x(), g.viy[k] = vi.y(), g.viz[k] = vi.z();
    g.vjx[k] = vj.x(), g.vjy[k] = vj.y(), g.vjz[k] = vj.z();
    g.wix[k] = wi.x(), g.wiy[k] = wi.y(), g.wiz[k] = wi.z();
    g.wjx[k] = wj.x(), g.wjy[k] = wj.y(), g.wjz[k] = wj.z();
    g.fsx[k] = fs.x(), g.fsy[k] = fs.y(), g.fsz[k] = fs.z();
  }
  for (std::size_t k = n; k < lanes; ++k) { // padding: a pair at unit distance without contact
    g.xix[k] = g.xiy[k] = g.xiz[k] = g.xjy[k] = g.xjz[k] = 0.0;
    g.xjx[k] = 1.0;
    g.ox[k] = g.oy[k] = g.oz[k] = g.ri[k] = g.rj[k] = 0.0;
    g.vix[k] = g.viy[k] = g.viz[k] = g.vjx[k] = g.vjy[k] = g.vjz[k] = 0.0;
    g.wix[k] = g.wiy[k] = g.wiz[k] = g.wjx[k] = g.wjy[k] = g.wjz[k] = 0.0;
    g.fsx[k] = g.fsy[k] = g.fsz[k] = 0.0;
  }
}

// Every lane as the scalar loop computes one pair (dem/simulation.cpp's history; contact_law.hpp), with the
// branches as selects. Eigen's Vector3d sums (dot, squaredNorm) run x + y first, then + z.
WETDEM_PAIR_CLONES void compute(const Gathered& g, const PairKernelInput& in, PairBlock& b) {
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
    const std::uint32_t j = in.pairs[c].j;
    __builtin_prefetch(&in.position[j]);
    __builtin_prefetch(&in.velocity[j]);
    __builtin_prefetch(&in.angular_velocity[j]);
    __builtin_prefetch(&in.radius[j]);
  }
}

void contact_block(const PairKernelInput& in, std::size_t lo, std::size_t n, PairBlock& out) {
  prefetch_next(in, lo + n, std::min(lo + n + lanes, in.count));
  Gathered g;
  gather(in, lo, n, g);
  compute(g, in, out);
  for (std::size_t k = 0; k < lanes; ++k)
    out.touch[k] = !(out.overlap[k] <= 0.0);
  for (std::size_t k = 0; k < n; ++k)
    in.shear_force[lo + k] = out.shear(k);
}

} // namespace wetdem::dem
