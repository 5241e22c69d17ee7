// The network builder's vector loops over a block of candidates (network_builder.hpp detail): the branch
// lengths, unit normals and gaps, and the fused forces. Built with -ffp-contract=off, -fno-math-errno and
// -fno-trapping-math (capillary/CMakeLists.txt): each lane performs the scalar code's operations in its
// order (no contraction into FMA on the clones that have it; square roots and divisions of every lane, the
// selects keeping the scalar code's choice), so the results are the same bits on any CPU.
#include "capillary/network_builder.hpp"
#include "core/target_clones.hpp"

#include <algorithm>

// The 4-wide vectors of add_bridge_stress stay inside it (GCC and Clang warn that passing them would
// change the ABI without AVX).
#if defined(__GNUC__) // GCC and Clang
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace wetdem::capillary::detail {

// Where GCC or Clang targets x86-64 (core/target_clones.hpp): clones for AVX-512 (8 lanes), AVX2 (4 lanes)
// and the baseline, picked at load time. A square root or division costs the divider the same time on 1, 4 or
// 8 lanes.

namespace {
WETDEM_CLONES_AVX512_AVX2 void measure_block_clones(QueryBlock& block, bool gaps, double tolerance) {
  const std::size_t n = block.n;
  const double* __restrict x = block.branch[0], * __restrict y = block.branch[1], * __restrict z = block.branch[2];
  double* __restrict nx = block.normal[0], * __restrict ny = block.normal[1], * __restrict nz = block.normal[2];
  const double* __restrict r1 = block.r1, * __restrict r2 = block.r2;
  double* __restrict gap = block.gap;
  if (gaps)
    for (std::size_t q = 0; q < n; ++q) {
      const double d = branch_length(x[q], y[q], z[q]);
      nx[q] = d > 0.0 ? x[q] / d : x[q];
      ny[q] = d > 0.0 ? y[q] / d : y[q];
      nz[q] = d > 0.0 ? z[q] / d : z[q];
      const double apart = d - r1[q] - r2[q];
      gap[q] = apart <= tolerance * std::min(r1[q], r2[q]) ? 0.0 : apart;
    }
  else
    for (std::size_t q = 0; q < n; ++q) {
      const double d = branch_length(x[q], y[q], z[q]);
      nx[q] = d > 0.0 ? x[q] / d : x[q];
      ny[q] = d > 0.0 ? y[q] / d : y[q];
      nz[q] = d > 0.0 ? z[q] / d : z[q];
    }
}

template <FusedForce f>
[[gnu::always_inline]] inline void fused_loop(std::size_t n, const double* __restrict pendular,
                                              const int* __restrict m, double* __restrict force) {
  for (std::size_t k = 0; k < n; ++k)
    force[k] = fused_force(f, pendular[k], static_cast<double>(m[k]));
}
template <FusedForce f>
[[gnu::always_inline]] inline void fused_in_place(std::size_t n, const int* __restrict m,
                                                  double* __restrict force) {
  for (std::size_t k = 0; k < n; ++k)
    force[k] = fused_force(f, force[k], static_cast<double>(m[k]));
}

WETDEM_CLONES_AVX512_AVX2 void fused_forces_clones(FusedForce f, std::size_t n, const double* pendular,
                                                   const int* m, double* force) {
  switch (f) {
  case FusedForce::pendular:
    return fused_loop<FusedForce::pendular>(n, pendular, m, force);
  case FusedForce::zero_fused:
    return fused_loop<FusedForce::zero_fused>(n, pendular, m, force);
  case FusedForce::reduced:
    return fused_loop<FusedForce::reduced>(n, pendular, m, force);
  }
}

WETDEM_CLONES_AVX512_AVX2 void fuse_forces_in_place_clones(FusedForce f, std::size_t n, const int* m,
                                                           double* force) {
  switch (f) {
  case FusedForce::pendular:
    return; // F unchanged
  case FusedForce::zero_fused:
    return fused_in_place<FusedForce::zero_fused>(n, m, force);
  case FusedForce::reduced:
    return fused_in_place<FusedForce::reduced>(n, m, force);
  }
}

// The three columns as 4-wide vectors (the fourth element unused): column c += f * l_c, element by element
// the operations of Eigen's sum.noalias() += f * l.transpose().
WETDEM_CLONES_AVX512_AVX2 void add_bridge_stress_clones(std::size_t n, const double* force,
                                                        const Eigen::Vector3d* normal,
                                                        const Eigen::Vector3d* branch, Eigen::Matrix3d& sum,
                                                        double& force_sum) {
  using Four = double __attribute__((vector_size(4 * sizeof(double))));
  Four col[3];
  for (int c = 0; c < 3; ++c)
    col[c] = Four{sum(0, c), sum(1, c), sum(2, c), 0.0};
  double total = force_sum;
  for (std::size_t k = 0; k < n; ++k) {
    total += force[k];
    const Eigen::Vector3d& u = normal[k];
    const Four f = -(Four{u.x(), u.y(), u.z(), 0.0} * force[k]); // -(F n): the force of i on j
    const Eigen::Vector3d& l = branch[k];
    col[0] += f * l.x();
    col[1] += f * l.y();
    col[2] += f * l.z();
  }
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      sum(r, c) = col[c][r];
  force_sum = total;
}

// The one pass over bridges sorted by their first end: the particles' forces (f_i += F n summed in registers
// over the run of particle i, f_j -= F n) and, `with_stress`, the stress and the force sum.
template <bool with_stress>
[[gnu::always_inline]] inline void sorted_pass(const BridgeNetwork& net, Eigen::Vector3d* particle_force,
                                               Eigen::Matrix3d* sum, double* force_sum) {
  using Four = double __attribute__((vector_size(4 * sizeof(double))));
  Four col[3] = {};
  double total = 0.0;
  if constexpr (with_stress) {
    for (int c = 0; c < 3; ++c)
      col[c] = Four{(*sum)(0, c), (*sum)(1, c), (*sum)(2, c), 0.0};
    total = *force_sum;
  }
  const std::size_t nb = net.size();
  const int *end_i = net.ends.i.data(), *end_j = net.ends.j.data();
  const double* force = net.force.data();
  const Eigen::Vector3d *normal = net.ends.normal.data(), *branch = net.branch.data();
  for (std::size_t k = 0; k < nb;) {
    const int p = end_i[k];
    Eigen::Vector3d fp = particle_force[p]; // its j-side sums done: those bridges came before
    do {
      const Eigen::Vector3d f = force[k] * normal[k];
      if constexpr (with_stress) {
        total += force[k];
        const Four on_j = -Four{f.x(), f.y(), f.z(), 0.0}; // -(F n): the force of i on j
        const Eigen::Vector3d& l = branch[k];
        col[0] += on_j * l.x();
        col[1] += on_j * l.y();
        col[2] += on_j * l.z();
      }
      fp += f;
      const int q = end_j[k];
      if (q == p) // a bridge to its own image (rare)
        fp -= f;
      else
        particle_force[q] -= f;
      ++k;
    } while (k < nb && end_i[k] == p);
    particle_force[p] = fp;
  }
  if constexpr (with_stress) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        (*sum)(r, c) = col[c][r];
    *force_sum = total;
  }
}

WETDEM_CLONES_AVX512_AVX2 void add_sorted_bridge_forces_clones(const BridgeNetwork& net,
                                                               Eigen::Vector3d* particle_force,
                                                               Eigen::Matrix3d& sum, double& force_sum) {
  sorted_pass<true>(net, particle_force, &sum, &force_sum);
}

WETDEM_CLONES_AVX512_AVX2 void add_sorted_particle_forces_clones(const BridgeNetwork& net,
                                                                 Eigen::Vector3d* particle_force) {
  sorted_pass<false>(net, particle_force, nullptr, nullptr);
}
} // namespace

// What other files call: the clones above have internal linkage (core/target_clones.hpp).
void measure_block(QueryBlock& block, bool gaps, double tolerance) {
  measure_block_clones(block, gaps, tolerance);
}
void fused_forces(FusedForce f, std::size_t n, const double* pendular, const int* m, double* force) {
  fused_forces_clones(f, n, pendular, m, force);
}
void fuse_forces_in_place(FusedForce f, std::size_t n, const int* m, double* force) {
  fuse_forces_in_place_clones(f, n, m, force);
}
void add_bridge_stress(std::size_t n, const double* force, const Eigen::Vector3d* normal,
                       const Eigen::Vector3d* branch, Eigen::Matrix3d& sum, double& force_sum) {
  add_bridge_stress_clones(n, force, normal, branch, sum, force_sum);
}
void add_sorted_bridge_forces(const BridgeNetwork& net, Eigen::Vector3d* particle_force, Eigen::Matrix3d& sum,
                              double& force_sum) {
  add_sorted_bridge_forces_clones(net, particle_force, sum, force_sum);
}
void add_sorted_particle_forces(const BridgeNetwork& net, Eigen::Vector3d* particle_force) {
  add_sorted_particle_forces_clones(net, particle_force);
}

bool sorted_by_first_end(const BridgeEnds& ends) {
  const int *i = ends.i.data(), *j = ends.j.data();
  bool sorted = true;
  for (std::size_t k = 0; k < ends.size(); ++k) // no early exit: the loop vectorises
    sorted &= (k == 0 || i[k - 1] <= i[k]) & (i[k] <= j[k]);
  return sorted;
}

} // namespace wetdem::capillary::detail
