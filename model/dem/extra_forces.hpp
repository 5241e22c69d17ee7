#pragma once
// Hook for pair forces beyond the contact law (capillary bridges). The simulation calls add() every step
// after the contact forces and before the integration, with the current candidate pair list, whose range
// covers required_range() (plus the Verlet skin: filter by the gap yourself). Forces and torques go into
// p.force / p.torque; each pair's contribution goes into `stress` (branch from i to j, force exerted by i on
// j) so that it enters the Love-Weber stress seen by the stress servo.
#include "dem/cell.hpp"
#include "dem/neighbours.hpp"
#include "dem/particles.hpp"
#include "dem/stress.hpp"

#include <cstdint>
#include <span>

namespace wetdem::dem {

struct ForceContext {
  const PeriodicCell& cell;
  std::span<const Pair> pairs; // every image pair with gap <= required_range() (+ skin), sorted
  double time = 0.0;           // s
  double dt = 0.0;             // s
};

class ExtraPairForces {
public:
  virtual ~ExtraPairForces() = default;
  // Largest surface gap (m) at which these forces act, e.g. the bridge rupture distance.
  virtual double required_range() const = 0;
  virtual void add(const ForceContext& ctx, Particles& p, StressAccumulator& stress) = 0;
  // Sum of the magnitudes of the pair forces of the last add() and their number: they join the contact
  // forces in the mean interaction force that normalises the unbalanced force ratio (bonded/cohesive pairs
  // carry load without contact).
  virtual double force_magnitude_sum() const { return 0.0; }
  virtual std::size_t force_count() const { return 0; }
  // The simulation moved its particles to other memory slots (spatial order, dem/spatial_order.hpp): the
  // particle in slot k is now in slot new_from_old[k]. Whatever the forces keep by particle index (pair
  // histories) follows. Pairs keep their orientation (by original id). Called at rebuilds only.
  virtual void permute(std::span<const std::uint32_t> new_from_old) { (void)new_from_old; }
};

} // namespace wetdem::dem
