#pragma once
// Capillary bridges as pair forces of the DEM (dem::ExtraPairForces): every step, over the simulation's pair
// list, the bridge law gives each bridge's force at the current gap, fusion reduces it (the scene's variant),
// and F n acts on both particles and enters the Love-Weber stress the servo sees (Scholtes et al. 2009).
// The network is rebuilt into kept storage (network_builder.hpp) with the rupture filter: the Verlet list
// holds the same candidates for many steps, so the rupture gap of each is computed once per list; the
// forces go to the particles in parallel, each particle's sum in bridge order (the serial loop's result).
#include "capillary/bridge_network.hpp"
#include "capillary/network_builder.hpp"
#include "dem/extra_forces.hpp"

#include <chrono>

namespace wetdem::capillary {

// How many threads the hook runs on (its results are the same bits on any count): all of the OpenMP team, or
// one. A second virtual core can cost more than it gives -- sharing a physical core, or taken by another
// process -- and then a step on two threads is slower than on one (docs/measurements.md, "Capillary hook on
// two threads"). So the hook times a few calls on all threads, then as many on one (a run of calls settles
// its data in its cores' caches; taken in turn, each call would pay for the other's), and runs on the faster
// until it tries both again.
class HookThreads {
public:
  enum class Policy { faster, all, one }; // faster: timed choice; all, one: fixed (tests)
  static Policy& policy();                // process-wide, default faster
  // The thread count for the next call, given the team's size.
  int pick(int most);
  // The call just picked took `seconds` on `threads`.
  void record(int threads, double seconds);
  int trials_of_one() const { return trials_one_; } // calls timed on one thread (tests)

  static constexpr int warm_calls = 4;   // the first calls, on all threads, untimed (storage grows)
  static constexpr int trial_calls = 6;  // per choice in a trial, all first (the fastest of each counts)
  static constexpr int run_calls = 1000; // on the faster choice, then a trial again (~1 s)
private:
  int warm_ = 0, call_ = 0; // calls since the trial began (trial_calls on all, as many on one)
  bool counted_ = false;    // the call picked is timed (policy faster, more than one thread)
  double best_all_ = 0, best_one_ = 0;
  bool one_ = false; // the faster choice of the last trial
  int trials_one_ = 0;
};

class CapillaryPairForces final : public dem::ExtraPairForces {
public:
  // `largest_radius` sets the pair range (the rupture gap of the two largest spheres at this suction).
  CapillaryPairForces(const bridge::BridgeLaw& law, const CapillarySettings& settings, double suction,
                      double largest_radius);

  double required_range() const override { return range_; }
  void add(const dem::ForceContext& ctx, dem::Particles& p, dem::StressAccumulator& stress) override;

  double force_magnitude_sum() const override { return force_sum_; }
  std::size_t force_count() const override { return network_.size(); }
  // Spatial order (dem/spatial_order.hpp): the pair histories kept by particle index -- the hysteresis
  // rule's fused pairs, the contacts rule's held pairs -- follow the particles to their new indices (the
  // law's pair memos and the rupture gaps are checked against their radii and need nothing).
  void permute(std::span<const std::uint32_t> new_from_old) override;
  // The last step's network: what the step reads (NetworkContent::forces: no pendular volumes and forces).
  const BridgeNetwork& last_network() const { return network_; }
  NetworkBuilder& builder() { return builder_; } // e.g. its fusion history (hysteresis rule)
  const HookThreads& threads() const { return threads_; }

private:
  const bridge::BridgeLaw& law_;
  CapillarySettings settings_;
  double suction_, range_;
  void add_on_this_team(const dem::ForceContext& ctx, dem::Particles& p, dem::StressAccumulator& stress);

  NetworkBuilder builder_{true, NetworkContent::forces}; // rupture filter; what the step reads
  HookThreads threads_;
  BridgeNetwork network_;
  double force_sum_ = 0.0;
};

} // namespace wetdem::capillary
