#pragma once
// The sphere-sphere contact forces of one step, a block of pairs at a time (Wang & Li (2015) eqs. (1)-(3)),
// vectorised across the pairs of a block: every lane performs the operations of the scalar contact law
// (dem/contact_law.hpp: rotate_shear, contact_force_step) in their order, without a data-dependent branch
// (a lost contact is a select, not a jump), so each pair's force, torques and shear force are the same bit
// for bit as the scalar code's, on any CPU and any lane count (IEEE division and square root are correctly
// rounded; the file is compiled without FMA contraction). The block's outputs stay in L1 for the caller,
// which adds them to the particles, stores them or sums its diagnostics in pair order.
#include "dem/cell.hpp"
#include "dem/contact_law.hpp"
#include "dem/neighbours.hpp"
#include "dem/particles.hpp"
#include "dem/vec.hpp"

#include <cstddef>
#include <cstdint>

namespace wetdem::dem {

// What the kernel reads (and, the shear forces, updates) for the pairs of one step.
struct PairKernelInput {
  const Pair* pairs = nullptr;
  const std::uint32_t* index = nullptr; // the pairs computed (dem/contact_candidates.hpp): pair indices
  std::size_t count = 0;                // of index
  const Vec3* position = nullptr;
  const Vec3* velocity = nullptr;
  const Vec3* angular_velocity = nullptr;
  const double* radius = nullptr;
  Vec3* shear_force =
      nullptr; // per pair (by pair index): shear force on j, updated (zero when the contact is lost)
  Vec3 lengths = Vec3::Ones(); // cell lengths: the image offset shift .* L
  Vec3 strain_rate = Vec3::Zero();
  ContactLaw law;
  double friction = 0.0; // mu = tan(phi), eq. (3)
  double dt = 0.0;
};

// One block's results, lane k = pair index[lo + k]; lanes without contact (overlap <= 0) hold +0 forces and
// torques (the zero terms the scalar loop adds).
struct PairBlock {
  static constexpr std::size_t lanes = 16;
  double fx[lanes], fy[lanes], fz[lanes];    // force on j (on i: its reaction)
  double tix[lanes], tiy[lanes], tiz[lanes]; // torque on i
  double tjx[lanes], tjy[lanes], tjz[lanes]; // torque on j
  // For the step's diagnostics (dem/interaction_totals.hpp): branch vector, its length, springs, overlap,
  // normal force, the shear force after the step, and whether the pair touches.
  double lx[lanes], ly[lanes], lz[lanes], d[lanes], kn[lanes], kt[lanes], overlap[lanes], fn[lanes];
  double sx[lanes], sy[lanes], sz[lanes];
  bool touch[lanes];

  Vec3 force(std::size_t k) const { return {fx[k], fy[k], fz[k]}; }
  Vec3 torque_i(std::size_t k) const { return {tix[k], tiy[k], tiz[k]}; }
  Vec3 torque_j(std::size_t k) const { return {tjx[k], tjy[k], tjz[k]}; }
  Vec3 branch(std::size_t k) const { return {lx[k], ly[k], lz[k]}; }
  Vec3 shear(std::size_t k) const { return {sx[k], sy[k], sz[k]}; }
};

// The pairs index[lo] .. index[lo + n - 1] (n <= PairBlock::lanes) into `out`; their shear forces updated
// in `in`.
void contact_block(const PairKernelInput& in, std::size_t lo, std::size_t n, PairBlock& out);

} // namespace wetdem::dem
