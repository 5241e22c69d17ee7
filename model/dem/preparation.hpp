#pragma once
// Sample preparation of Wang & Li (2015) section 4: radius expansion of a loose random packing to a target
// isotropic confining stress (paper: 10 kPa) with a generation friction angle that sets the density, then
// consolidation of the cell to other confining stresses, then the working friction angle.
#include "dem/simulation.hpp"

#include <cstdint>

namespace wetdem::dem {

struct PreparationResult {
  bool converged = false;
  std::int64_t steps = 0;
  double mean_stress = 0.0; // Pa: the controlled one, Love-Weber (periodic cell) or boundary stress (walls)
  double porosity = 0.0;    // of the cell / box volume
  double coordination = 0.0;
  double unbalanced_force = 0.0;
};

// Current state of a simulation as a PreparationResult (converged = at_equilibrium(c)).
PreparationResult preparation_state(const Simulation& sim, const EquilibriumCriterion& c, std::int64_t steps);

// The servo's default cap on the strain (radius growth) per step of each stage.
inline constexpr double expansion_max_strain = 2.0e-5, consolidation_max_strain = 1.0e-5;

// Radius expansion: all radii scaled by a common factor each step (servo on the mean stress) until
// equilibrium at `target` Pa. The friction angle in use is the simulation's law (set the generation angle
// before). Leaves the servo off afterwards.
// `done`: continue a stage stopped at a checkpoint (Simulation::relax).
PreparationResult expand_radii_to_stress(Simulation& sim, double target, const EquilibriumCriterion& c,
                                         std::int64_t max_steps,
                                         double max_strain_per_step = expansion_max_strain,
                                         const RelaxResult& done = {});

// Consolidation (or unloading): the three cell lengths (walls: the three pairs of opposite walls)
// servo-controlled to an isotropic stress `target` Pa.
PreparationResult consolidate_to_stress(Simulation& sim, double target, const EquilibriumCriterion& c,
                                        std::int64_t max_steps,
                                        double max_strain_per_step = consolidation_max_strain,
                                        const RelaxResult& done = {});

} // namespace wetdem::dem
