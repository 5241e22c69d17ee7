#pragma once
// The suction-controlled test (Wang & Li 2015, sections 3-4): at each suction of a drying or wetting path,
// bridges, fusion, then either a fixed skeleton (particles frozen: the verification cases) or mechanical
// relaxation under the capillary forces and the confining stress. One record per suction step.
#include "capillary/bridge_network.hpp"
#include "capillary/water_state.hpp"
#include "dem/packing.hpp"
#include "dem/simulation.hpp"

#include <functional>
#include <vector>

namespace wetdem::capillary {

enum class Skeleton { fixed, relaxed };
Skeleton parse_skeleton(const std::string& name);
std::string to_string(Skeleton s);

// The mechanics of a relaxed skeleton: contact law, integration, servo to the confining stress, equilibrium.
struct RelaxationSettings {
  dem::ContactLaw contact;
  dem::IntegrationParams integration;
  dem::StressServo servo;              // mode cell + target: the confining stress held during the test
  dem::EquilibriumCriterion criterion; // ends each step's relaxation
  std::int64_t max_steps = 200000;     // per suction step; not reaching equilibrium is recorded, not hidden
};

struct SuctionTestSettings {
  CapillarySettings capillary;
  std::vector<double> suctions; // Pa, in the order applied: increasing on drying, decreasing on wetting
  double max_me = 0.0;          // MaxMe of eq. (5); 0 = automatic (saturation_fusion_number)
  Skeleton skeleton = Skeleton::fixed;
  double specific_gravity = 2.65; // G_s, for the gravimetric water content
  RelaxationSettings relaxation;  // used by Skeleton::relaxed only
  // Resume of a killed run (wetdem run --resume, docs/faults.md): the steps before first_step are done; a
  // relaxed skeleton continues from resume_simulation (its state after step first_step - 1, restarted from
  // a snapshot, bitwise) with resume_max_me (the MaxMe resolved on the initial skeleton).
  // resume_within: the relaxation of step first_step had run that far (a checkpoint within it; no steps:
  // it starts afresh), resume_simulation holding the state then.
  std::size_t first_step = 0;
  const dem::Simulation* resume_simulation = nullptr;
  double resume_max_me = 0.0;
  dem::RelaxResult resume_within;
  // Relaxed skeleton: called after each step with the simulation as it stands (a restart snapshot).
  std::function<void(std::size_t step, const dem::Simulation&)> checkpoint;
  // Relaxed skeleton (optional): called at the checks of step's relaxation that did not hold, with the
  // simulation and how far the relaxation ran (what resume_within continues); it only reads. Not for the
  // rules whose state runs along the relaxation and is not in a snapshot (fusion variant hysteresis, network
  // contacts: within_checkpoints_possible() is false).
  std::function<void(std::size_t step, const dem::Simulation&, const dem::RelaxResult&)> checkpoint_within;
  // Relaxed skeleton, progress (optional): the observer of step's relaxation (it only reads).
  std::function<dem::RelaxObserver(std::size_t step)> observe_relaxation;
};

// Whether a relaxed skeleton's relaxation can be continued from a checkpoint within it: not when the
// hysteresis rule's fused pairs or the contacts rule's held pairs change along it (they are not in a
// snapshot).
bool within_checkpoints_possible(const CapillarySettings& c);

// Called after each suction step, e.g. to write per-step output (VTK, HDF5).
using StepObserver =
    std::function<void(std::size_t step, const SuctionRecord&, const BridgeNetwork&, const dem::Packing&)>;

// Validates the program (suctions > 0 and finite, monotone along the path) before any work.
void validate_suction_program(const SuctionTestSettings& s);

// Every image pair whose surface gap is at most `range` plus the contact tolerance (contact_tolerance times
// the smallest radius: touching lattice neighbours whose computed gap is +1e-20 m are found), with its branch
// vector.
CandidatePairs candidate_pairs(const dem::Packing& packing, double range, double contact_tolerance);

// Mechanical coordination number 2 N_c / N over the pairs (contacts: gap within the contact tolerance).
double coordination(const dem::Packing& packing, const CandidatePairs& pairs, double contact_tolerance);

// MaxMe used for this packing: the scene's value, or the automatic rule on the current skeleton.
double resolve_max_me(const dem::Packing& packing, const SuctionTestSettings& s);

std::vector<SuctionRecord> run_suction_test(dem::Packing& packing, const bridge::BridgeLaw& law,
                                            const SuctionTestSettings& s, const StepObserver& observe = {});

} // namespace wetdem::capillary
