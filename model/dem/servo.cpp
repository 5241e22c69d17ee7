#include "dem/servo.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::dem {

void StressServo::validate() const {
  if (mode == ServoMode::none) return;
  require_positive("servo target stress (Pa)", target);
  require_input(std::isfinite(gain) && gain > 0.0 && gain <= 1.0, "servo gain", gain, "must be in (0, 1]");
  require_input(std::isfinite(max_strain_per_step) && max_strain_per_step > 0.0 && max_strain_per_step < 0.01,
                "servo max strain per step", max_strain_per_step, "must be in (0, 0.01)");
}

Vec3 servo_increment(const StressServo& servo, const Vec3& stress, double mean_stress,
                     const Vec3& axial_stiffness, double iso_stiffness, double volume) {
  Vec3 growth = Vec3::Zero();
  const double cap = servo.max_strain_per_step;
  const auto increment = [&](double error, double stiffness) {
    // error = target - stress (> 0: more compression wanted); compression is a negative strain.
    const double e = stiffness > 0.0 ? -servo.gain * error * volume / stiffness : (error > 0.0 ? -cap : cap);
    return std::clamp(e, -cap, cap);
  };
  if (servo.mode == ServoMode::cell) {
    for (int k = 0; k < 3; ++k)
      growth[k] = increment(servo.target - stress[k], axial_stiffness[k]);
  } else if (servo.mode == ServoMode::radius) {
    // Radius growth g: overlaps grow by g (ri + rj), as an isotropic compression by g would make them.
    growth.x() = -increment(servo.target - mean_stress, iso_stiffness);
  }
  return growth;
}

} // namespace wetdem::dem
