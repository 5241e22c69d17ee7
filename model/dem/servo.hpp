#pragma once
// The isotropic stress servo of the DEM (Simulation::set_servo): strain increments that drive the controlled
// stress to a target, per axis (cell strain or wall motion) or as a mean (radius expansion).
#include "dem/vec.hpp"

namespace wetdem::dem {

enum class ServoMode { none, cell, radius };

// Isotropic stress servo: drives each diagonal stress (cell mode, per axis) or the mean stress (radius mode)
// to `target` (Pa, compression positive) with strain increments gain * error / affine stiffness, at most
// max_strain_per_step in magnitude. The controlled stress is the Love-Weber stress in a periodic cell and the
// boundary stress (wall force / wall area, StepStats::boundary_stress) in a box; in a box, cell mode moves
// each pair of opposite walls symmetrically (the particles are not mapped).
struct StressServo {
  ServoMode mode = ServoMode::none;
  double target = 0.0;
  double gain = 0.1;
  double max_strain_per_step = 1.0e-5;
  void validate() const;
};

// The servo's increment for one step. Cell mode: the strain increment per axis (negative: compression) from
// the controlled stress per axis and the affine stiffness d sigma_kk / d eps_k * V per axis. Radius mode: the
// radius growth factor - 1 in x (y, z zero) from the controlled mean stress and the isotropic stiffness
// d p / d eps * V. None: zero. A zero stiffness (no contact) steps by the cap towards the target.
Vec3 servo_increment(const StressServo& servo, const Vec3& stress, double mean_stress,
                     const Vec3& axial_stiffness, double iso_stiffness, double volume);

} // namespace wetdem::dem
