#pragma once
// Explicit DEM of spheres in the periodic cell or in a box with rigid walls (the cell's Boundary): the
// contact law of Wang & Li (2015) section 2.1 (dem/contact_law.hpp; sphere-wall contacts in its sphere-plane
// limit, dem/walls.hpp), leapfrog integration (the velocity form of Verlet), local non-viscous damping
// (Cundall & Strack 1979), a Verlet pair list with a skin (dem/pair_list.hpp), an isotropic stress servo
// (cell strain or wall motion, or radius expansion; dem/servo.hpp) and an equilibrium criterion.
//
// One step:  pairs (rebuilt when the skin may be exceeded)  ->  contact forces per pair (parallel)  ->
//   per-particle sums in a fixed order (parallel)  ->  wall contact forces (walls only)  ->  extra pair
//   forces (hook)  ->  stress servo  ->  leapfrog update of free particles  ->  homogeneous cell deformation
//   / wall motion / radius growth.
// Every reduction has a fixed order, so results are identical for any OpenMP thread count. A periodic cell
// does no wall work: its wall contact list stays empty and every wall step is skipped.
#include "dem/contact_candidates.hpp"
#include "dem/contact_law.hpp"
#include "dem/extra_forces.hpp"
#include "dem/leapfrog.hpp"
#include "dem/neighbours.hpp"
#include "dem/packing.hpp"
#include "dem/pair_list.hpp"
#include "dem/partner_core_watch.hpp"
#include "dem/servo.hpp"
#include "dem/spatial_order.hpp"
#include "dem/team_balance.hpp"
#include "dem/thread_layout.hpp"
#include "dem/vec.hpp"
#include "dem/walls.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace wetdem::dem {

struct IntegrationParams {
  double damping = 0.7;         // Cundall local damping coefficient, [0, 1); 0 = none (energy conserving)
  double timestep_safety = 0.3; // dt = safety * critical_timestep(), (0, 1]
  double skin = 0.0;            // Verlet skin, m; 0 = automatic: 0.1 * mean radius
  // Density (mass) scaling for quasi-static runs (off by default: the true masses, bitwise as before).
  // On: each sphere integrates with the inertial mass m'_i = 2 E r_i t_c^2 and the inertia
  // I'_i = I_i m'_i / m_i, where t_c = max_j sqrt(m_j / (2 E r_j)) is the largest sphere's bound.
  // Every sphere then has the largest one's critical step: dt = safety * t_c instead of safety * min_j,
  // r_max / r_min times larger. m'_i >= m_i, equal for the largest. Gravity is not modelled, so the masses
  // enter only the dynamics (the path), never a static equilibrium (forces and stresses at rest contain no
  // mass). The Particles keep their true masses; see Simulation::inertial_mass(), StepStats::kinetic_energy.
  bool density_scaling = false;
  // Memory order of the particles (dem/spatial_order.hpp): none keeps the packing's order (bitwise as
  // before); morton re-sorts along a Morton curve at every neighbour-list rebuild (faster on large
  // packings, sums in another order: results move by round-off).
  SpatialOrder spatial_order = SpatialOrder::none;
  // Contact candidates (dem/contact_candidates.hpp): the contact kernel computes the pairs of the list within
  // contact_skin * skin of touching (or with a shear history), selected again when the particles may have
  // closed that gap. Any value gives the same results bit for bit, only the speed changes; infinity computes
  // every pair of the list (the list also holds the pairs that only extra forces need, e.g. bridges).
  double contact_skin = 0.25; // a fraction of the skin, > 0 (infinity allowed)
  void validate() const;      // throws InputError
};

// Leapfrog stability bound of the stiffest contact any particle can have: min_i sqrt(m_i / (2 E r_i))
// (2 E r_i bounds kn of eq. (1) for any partner; the rotational stiffness ks a^2 / I gives no smaller bound).
double critical_timestep(const Particles& p, const ContactLaw& law);

// Density scaling (IntegrationParams::density_scaling): t_c = max_i sqrt(m_i / (2 E r_i)) with the true
// masses, and the inertial masses m'_i = 2 E r_i t_c^2 (so sqrt(m'_i / (2 E r_i)) = t_c for every i).
double scaled_critical_timestep(const Particles& p, const ContactLaw& law);
void scaled_inertia(const Particles& p, const ContactLaw& law, std::vector<double>& mass,
                    std::vector<double>& inertia);

// The kinetic energy the equilibrium criterion compares with the elastic energy.
enum class KineticMeasure {
  all,     // translational + rotational of every particle (StepStats::kinetic_energy; the default)
  coupled, // without the spin of the particles nothing can turn (Simulation::decoupled_spin_energy)
};
KineticMeasure parse_kinetic_measure(const std::string& name); // throws InputError naming the allowed
std::string to_string(KineticMeasure m);

struct EquilibriumCriterion {
  double unbalanced_force = 1.0e-2; // mean |net force| on free particles / mean |contact force|
  double kinetic_ratio = 1.0e-4;    // kinetic energy / elastic energy stored in the contacts
  KineticMeasure kinetic_measure = KineticMeasure::all;
  double stress_tolerance = 1.0e-2; // |stress - target| / target, servo runs only
  std::int64_t check_every = 50;    // steps between checks
  void validate() const;
};

struct StepStats {
  Mat3 stress =
      Mat3::Zero(); // Love-Weber stress, sphere-sphere contacts + extra forces, over the cell/box, Pa
  Mat3 contact_stress = Mat3::Zero();
  // Walls only (zero in a periodic cell):
  Vec3 boundary_stress = Vec3::Zero();         // per axis: mean normal force of the two walls / wall area, Pa
  std::array<double, wall_count> wall_force{}; // normal force pressed on each wall, N
  Mat3 wall_stress = Mat3::Zero(); // (1/V) sum over wall contacts of f_on_wall (x) (centre -> contact point):
                                   // stress + wall_stress = boundary stress at static equilibrium
  std::size_t wall_contacts = 0;   // sphere-wall contacts with overlap > 0
  double unbalanced_force = 0.0;
  // J, translational + rotational, at the half step, with the true masses. The equilibrium criterion uses
  // this one also with density scaling: static equilibrium itself is certified by the unbalanced force
  // (massless), and the scaled masses would amplify by up to (r_max / r_min)^2 the energy of the rattlers,
  // force-free small grains that local damping cannot slow, which then blocks convergence (measured: 250
  // spheres, span 5, 300k steps at unbalanced force 1e-13: scaled-mass ratio stuck at 1.6e-4, true 1.1e-5).
  double kinetic_energy = 0.0;
  // With the inertial (density-scaled) masses; = kinetic_energy without density scaling.
  double inertial_kinetic_energy = 0.0;
  double elastic_energy = 0.0; // J, normal and shear springs
  std::size_t contacts = 0;    // sphere-sphere pairs with overlap > 0
};

struct RelaxResult {
  bool converged = false;
  std::int64_t steps = 0;
  // How close the relaxation came, for a step that ran out of max_steps: the unbalanced force ratio and the
  // kinetic/elastic energy ratio (0 without elastic energy, where the criterion ignores it) after the last
  // step, and the smallest unbalanced force ratio seen at a check.
  double unbalanced_force = 0.0;
  double kinetic_ratio = 0.0;
  double min_unbalanced_force = 0.0; // = unbalanced_force when no check was reached
};

// Where a relaxation stands, at each check of relax() (for progress reports): the step, the criterion's
// values and the criterion itself. stress_error: max over the controlled axes of |stress - target| / target
// (0 without a servo); kinetic_ratio: 0 without elastic energy (the criterion then ignores it).
struct RelaxProgress {
  std::int64_t steps = 0, max_steps = 0;
  double unbalanced_force = 0.0, kinetic_ratio = 0.0, stress_error = 0.0;
  bool servo = false;
  const EquilibriumCriterion* criterion = nullptr;
};
// Called at every check of relax() when set (none: one test per check, no other cost). It only reads: a
// relaxation is the same bit for bit with and without an observer.
using RelaxObserver = std::function<void(const RelaxProgress&)>;
// Where a relaxation stands at a check that did not hold (steps, min_unbalanced_force so far): what
// Simulation::relax() takes to continue it.
using RelaxCheckpoint = std::function<void(const RelaxResult&)>;
class Simulation;
struct PairKernelInput; // dem/pair_kernel.hpp
// The progress of `sim` after `steps` of a relaxation towards `c` (dem/relax_progress.cpp).
RelaxProgress relax_progress(const Simulation& sim, const EquilibriumCriterion& c, std::int64_t steps,
                             std::int64_t max_steps);

class Simulation {
public:
  // Throws InputError on invalid law/params or an empty packing.
  Simulation(Packing packing, ContactLaw law, IntegrationParams params = {});

  // Memory order. particles(), packing() and pair_state() hold the particles in their memory slots: slot k
  // is the particle of original id particle_ids()[k] (its index in the packing the simulation was built
  // from). With spatial_order none the slots are the ids, and both maps are empty (nothing stored).
  // Outputs and every id-dependent rule use the original ids: packing_by_id(), pair_state_by_id().
  std::span<const std::uint32_t> particle_ids() const { return ids_; }     // slot -> original id
  std::span<const std::uint32_t> particle_slots() const { return slots_; } // original id -> slot
  std::uint32_t particle_slot(std::uint32_t id) const { return reordered() ? slots_[id] : id; }
  bool reordered() const { return params_.spatial_order != SpatialOrder::none; }
  Packing packing_by_id() const;
  PairState pair_state_by_id() const; // pairs (i, j) by original id in Pair's order, references by id

  Particles& particles() { return packing_.particles; }
  const Particles& particles() const { return packing_.particles; }
  PeriodicCell& cell() { return packing_.cell; }
  const PeriodicCell& cell() const { return packing_.cell; }
  const Packing& packing() const { return packing_; }
  const ContactLaw& law() const { return law_; }
  void set_law(const ContactLaw& law); // e.g. generation -> working friction angle
  const IntegrationParams& params() const { return params_; }

  // Non-owning; nullptr removes. Its required_range() is added to the pair list range.
  void set_extra_forces(ExtraPairForces* extra);
  void set_servo(const StressServo& servo);
  const StressServo& servo() const { return servo_; }

  // Uniform scaling of the whole geometry by s > 0 (positions, radii, cell, skin; shear forces by s^2,
  // angular velocities and strain rate by 1/s). With kn proportional to size (eq. (1)) this is an exact
  // similarity of the dynamics: stresses, porosity and velocities unchanged, time scaled by s. Used after a
  // radius expansion to bring the sizes back to the target distribution.
  void scale_geometry(double s);

  // One step with every diagnostic of StepStats computed.
  void step();
  // `steps` steps; StepStats (stats(), decoupled_spin_energy()) are those of the last one. The steps before
  // it compute only what the dynamics needs (see Diagnostics), with the same forces and motion bit for bit.
  void run(std::int64_t steps);
  // Steps until the criterion holds at a check, or max_steps. `done`: the relaxation continues one that ran
  // done.steps (a multiple of c.check_every, stopped at a check that did not hold: a RelaxCheckpoint's) with
  // done.min_unbalanced_force, on the state restored from then (io::restart): bitwise the same steps.
  RelaxResult relax(const EquilibriumCriterion& c, std::int64_t max_steps, const RelaxResult& done = {});
  bool at_equilibrium(const EquilibriumCriterion& c) const;
  void set_relax_observer(RelaxObserver observer) { relax_observer_ = std::move(observer); }
  // Called at every check of relax() at which the criterion did not hold (where a relaxation may be continued
  // from; none: no cost). It only reads, like the observer.
  void set_relax_checkpoint(RelaxCheckpoint checkpoint) { relax_checkpoint_ = std::move(checkpoint); }
  // The spin energy (true inertia) that no force of the last step depends on, of the free particles:
  // - no sphere-sphere or wall contact and no torque: nothing turns the sphere (capillary bridges pull along
  //   the branch), so its angular velocity stays until a contact forms: all of its spin;
  // - exactly one contact, whose normal n the torque is perpendicular to: the spin about n,
  //   I (omega.n)^2 / 2, which makes no slip at that contact (omega x n = 0 for omega || n) and so enters
  //   no force; the contact's torque -a n x f_s has no component along n to slow it (only the per-axis
  //   local damping does, weakly).
  // Counted, such spins hold the kinetic criterion at force balance for ever: measured at the 10 kPa step of
  // the 1000-sphere speed/accuracy study, smooth rule, after 30,000 steps, unbalanced force 1e-12, 57 % of
  // the rotational energy in 2 contact-free spheres and 43 % in the axial spin of 3 one-contact spheres
  // (docs/fusion.md, "Settling of relaxed steps"). On a new contact a spin is coupled again and counted.
  double decoupled_spin_energy() const;
  // The kinetic energy measure m of the last step: kinetic_energy, less decoupled_spin_energy() if coupled.
  double kinetic_energy(KineticMeasure m) const;

  const StepStats& stats() const { return stats_; } // of the last step
  // The stress the servo controls and the equilibrium criterion checks, per axis: the Love-Weber diagonal
  // (periodic) or the boundary stress (walls).
  Vec3 controlled_stress() const;
  double controlled_mean_stress() const; // radius mode: tr(sigma)/3 (periodic), mean boundary stress (walls)
  double time() const { return time_; }
  double timestep() const { return dt_; }
  // The masses / rotational inertias the integrator uses: the particles' (true) ones, or the density-scaled
  // ones (IntegrationParams::density_scaling), refreshed with every radius change.
  std::span<const double> inertial_mass() const;
  std::span<const double> inertial_inertia() const;
  std::int64_t steps_done() const { return steps_; }
  std::int64_t rebuilds() const { return rebuilds_; }

  // Pair list and shear history (sorted pairs; shear force on j per pair).
  const PairState& pair_state() const { return state_; }
  double skin() const { return skin_; }
  // The pairs the contact kernel computes (IntegrationParams::contact_skin): indices into pair_state().pairs;
  // how often they were selected again between pair list rebuilds.
  std::span<const std::uint32_t> contact_candidates() const { return candidates_.pairs; }
  std::int64_t candidate_renewals() const { return candidate_renewals_; }
  // How the threads of the lean steps split the pairs (dem/team_balance.hpp); no result depends on it.
  // Throws std::invalid_argument for a fraction below 0, fractions that do not sum to 1, a window below 1.
  void set_team_balance(TeamBalance b);
  const TeamBalance& team_balance() const { return balance_; }
  std::int64_t team_rebalances() const { return team_rebalances_; } // the timed re-splits so far
  // The next `steps` lean steps run on one thread, the same bits as on the team. The team's barriers ask for
  // it when the other threads lack a core (dem/partner_core_watch.hpp: another process holds it), since steps
  // on the one core are then faster than waiting for the others a time slice at a time; for how long:
  // next_team_pause().
  void pause_team(std::int64_t steps) { team_pause_ = std::max<std::int64_t>(0, steps); }
  // Whether the barriers may pause the team (on by default); off, the team waits for the others however long
  // (a measurement of the team itself, a test that needs its steps).
  void set_team_pauses(bool allowed) { team_pauses_allowed_ = allowed; }
  std::int64_t team_paused_steps() const { return team_pause_; }    // left
  std::int64_t team_pauses() const { return team_pauses_; }         // asked by the barriers so far
  std::int64_t team_steps_done() const { return team_steps_done_; } // lean steps the team took in one region
  bool team_watch_readable() const { return watch_.readable(); }    // false: the delays cannot be read

  // Restart: replaces the packing (positions as stored, not refolded) and the dynamic state exactly, so the
  // run continues bitwise as the one that was saved. Construct with the saved law and params (skin set to
  // the saved skin()), set the saved servo, then restore. Throws InputError if sizes do not match.
  // `packing` and `state` by original id (packing_by_id(), pair_state_by_id()); with a spatial order, the
  // memory order of the last rebuild is computed again from state.reference_position. Restore before
  // set_extra_forces().
  void restore(Packing packing, const PairState& state, double time, double dt, std::int64_t steps,
               std::int64_t rebuilds);

private:
  struct Totals;
  // What a step computes besides the forces and the motion (model only what is asked for):
  // - dynamics: nothing else (no servo; the steps between the checks of relax(), before the last of run());
  // - servo: the contact stress and the affine stiffnesses the stress servo needs every step;
  // - full: every StepStats field (step(), the last step of run(), every check of relax()).
  // The forces, torques and motion are the same bit for bit at every level.
  enum class Diagnostics { dynamics, servo, full };
  Diagnostics lean_diagnostics() const; // what a step between reports needs: servo or dynamics
  void step(Diagnostics level);
  // Where the pair loop puts each pair's force and torques (the per-particle sums always take them in pair
  // order, so every way gives the same bits):
  // - owned (lean steps, several threads): added directly to the particles the range's thread owns
  //   (dem/thread_layout.hpp), stored for the others, which are added after every range (add_deferred);
  // - all (lean steps, one thread): added to both particles as it goes;
  // - store (full steps, several threads): stored for every pair and summed by gather_forces(), which notes
  //   the contacts per particle (decoupled_axis());
  // Full steps on one thread take the all sink and note the contacts as they come (ordered_contact_forces()).
  enum class PairSink { owned, all, store };
  template <Diagnostics D> Totals lean_forces(bool move);
  // `count` steps at lean_diagnostics(): in one parallel region for as long as they allow (team_steps),
  // else one at a time.
  void lean_steps(std::int64_t count);
  // Lean steps whose whole work is the pair loop and the leapfrog (the dynamics level in a periodic cell
  // without extra forces), on a team of several threads: up to `count` in one parallel region, the drift
  // check of each step folded into the previous one's leapfrog (two barriers a step, no fork and join).
  struct TeamSteps {
    std::int64_t done = 0;             // steps completed
    bool stale = false, renew = false; // stopped before step `done`: rebuild / renew the candidates first
    bool whole = true;                 // false: the region had fewer threads than the layout (nested)
    bool rebalance = false;            // stopped before step `done` to lay out `split` (timed balance)
    bool lacked_core = false;          // the other threads lacked a core: pause after step `done`
    std::vector<double> split;
  };
  bool team_steps_apply() const;
  TeamSteps team_steps(std::int64_t count, bool check);
  template <Diagnostics D, PairSink S>
  void pair_range(const PairKernelInput& in, std::size_t lo, std::size_t hi, Totals& t);
  PairKernelInput kernel_input();
  Totals stored_contact_forces();
  Totals ordered_contact_forces();
  void ensure_pair_terms(); // pair_force_, pair_torque_*_ sized to the pair list (+0 terms) if they are not
  int lean_team() const;
  void add_deferred(const ThreadLayout::Deferred& d);
  void zero_owned(int t);
  void integrate_lean();
  double list_range() const;
  void rebuild();
  double contact_skin() const { return params_.contact_skin * skin_; }
  void select_candidates();
  void renew_candidates(); // between rebuilds: selected again, the stored terms of the dropped ones zeroed
  void reorder(); // spatial order: the particles and all that is kept per particle or pair to Morton order
  void order_restored_state();
  void build_incidence();
  void build_layout(int team, std::size_t align); // layout_ for the team, in balance_'s fractions
  void gather_forces();
  void servo_update(const Totals& t, const WallTotals& w);
  WallTotals wall_forces();
  void move_walls();
  void integrate(bool kinetic_energy);
  void unbalanced_force(const Totals& t, const WallTotals& w);
  void refresh_timestep();
  void refresh_inertia();
  // Particle i's spin axis that no force acts through (decoupled_spin_energy): NaN = none (coupled), zero
  // vector = every axis (no contact), else the unit normal of the one contact.
  Vec3 decoupled_axis(std::size_t i) const;

  Packing packing_;
  ContactLaw law_;
  IntegrationParams params_;
  StressServo servo_;
  ExtraPairForces* extra_ = nullptr;
  RelaxObserver relax_observer_;     // progress reports (optional)
  RelaxCheckpoint relax_checkpoint_; // checkpoints of a relaxation (optional)
  PairState state_;
  ContactCandidates candidates_;
  std::int64_t candidate_renewals_ = 0;
  // Per pair, this step: force on j, torque on i, torque on j. Only steps on several threads store them (the
  // store sink, the owned sink's deferred pairs): empty until one runs (ensure_pair_terms()).
  std::vector<Vec3> pair_force_, pair_torque_i_, pair_torque_j_;
  // Per particle, the sphere-sphere contacts of the last full step (pair force not zero; decoupled_axis()):
  // how many and the normal force f - f_s of the last in pair order (its direction the normal, normalised
  // where it is read). 32-bit counts: a store of a byte may alias every array the pair loop reads.
  std::vector<std::uint32_t> contact_count_;
  std::vector<Vec3> contact_normal_force_;
  Incidence incidence_;                   // pairs of each particle, in pair order
  std::vector<std::uint32_t> first_pair_; // per particle: its first pair (pairs.size() if none)
  ThreadLayout layout_;                   // lean steps: each thread's pairs and particles
  // Lean steps' barriers (dem/team_barrier.hpp) spin up to barrier_spin, then block. After a wait that
  // outlasted it, the waiting thread asks watch_ whether the others lack a core; if so the team pauses.
  static constexpr std::chrono::nanoseconds barrier_spin{50000};
  PartnerCoreWatch watch_;
  std::int64_t team_pause_ = 0, team_pauses_ = 0, team_steps_done_ = 0;
  bool team_pauses_allowed_ = true;
  std::int64_t team_pause_span_ = 0, team_pause_end_ = 0; // the last pause's length, the step it ended at
  // Thread `seat`'s wait outlasted the spin: whether the team should pause (never with the pauses off).
  bool others_lack_core(int seat) { return team_pauses_allowed_ && watch_.lacks_core(seat); }
  void pause_team_for_core();
  TeamBalance balance_;
  TeamClock team_clock_;
  std::int64_t team_rebalances_ = 0;
  std::vector<Vec3> wall_force_, wall_torque_; // per wall contact, this step: on the particle
  Vec3 growth_ =
      Vec3::Zero(); // strain increment of this step (cell mode) / radius factor - 1 (radius mode, x)
  StepStats stats_;
  std::vector<double> scaled_mass_, scaled_inertia_; // density scaling only (empty otherwise)
  double skin_ = 0.0;
  double dt_ = 0.0;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
  std::int64_t rebuilds_ = 0;
  std::vector<std::uint32_t> ids_, slots_; // original id of each slot, slot of each original id (reordered())
};

} // namespace wetdem::dem
