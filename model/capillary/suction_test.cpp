#include "capillary/suction_test.hpp"

#include "capillary/capillary_forces.hpp"
#include "capillary/network_builder.hpp"
#include "core/enum_names.hpp"
#include "core/errors.hpp"
#include "dem/neighbours.hpp"
#include "dem/stress.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::capillary {

// One row a name (core/enum_names.hpp).
constexpr EnumNames<Skeleton, 2> skeleton_names{
    "skeleton", {{{Skeleton::fixed, "fixed"}, {Skeleton::relaxed, "relaxed"}}}};
Skeleton parse_skeleton(const std::string& name) {
  return skeleton_names.parse(name);
}
std::string to_string(Skeleton s) {
  return std::string(skeleton_names.name(s));
}

void validate_suction_program(const SuctionTestSettings& s) {
  require_input(!s.suctions.empty(), "suctions", 0.0, "at least one suction is needed");
  for (double su : s.suctions)
    require_positive("suction (Pa)", su);
  const bool drying = s.capillary.path == WettingPath::drying;
  for (std::size_t k = 1; k < s.suctions.size(); ++k)
    require_input(drying ? s.suctions[k] > s.suctions[k - 1] : s.suctions[k] < s.suctions[k - 1],
                  "suction (Pa)", s.suctions[k],
                  drying ? "a drying path needs strictly increasing suctions"
                         : "a wetting path needs strictly decreasing suctions");
  require_input(s.max_me == 0.0 || (std::isfinite(s.max_me) && s.max_me >= 1.0), "max_me", s.max_me,
                "MaxMe must be >= 1, or 0/auto for the automatic rule");
  require_positive("specific gravity", s.specific_gravity);
}

CandidatePairs candidate_pairs(const dem::Packing& packing, double range, double contact_tolerance) {
  const auto& p = packing.particles;
  const std::vector<dem::Pair> pairs =
      dem::find_pairs(p, packing.cell, range + contact_tolerance * p.min_radius());
  CandidatePairs c;
  c.i.reserve(pairs.size());
  c.j.reserve(pairs.size());
  c.branch.reserve(pairs.size());
  for (const dem::Pair& pr : pairs)
    c.push_back(static_cast<int>(pr.i), static_cast<int>(pr.j),
                packing.cell.branch(p.position[pr.i], p.position[pr.j], pr.shift));
  return c;
}

namespace {
bool is_contact(const std::vector<double>& radius, const CandidatePairs& c, std::size_t k, double tolerance) {
  const double ri = radius[static_cast<std::size_t>(c.i[k])], rj = radius[static_cast<std::size_t>(c.j[k])];
  return c.branch[k].norm() - ri - rj <= tolerance * std::min(ri, rj);
}

CandidatePairs contacts_only(const dem::Packing& packing, const CandidatePairs& c, double tolerance) {
  CandidatePairs out;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (is_contact(packing.particles.radius, c, k, tolerance)) out.push_back(c.i[k], c.j[k], c.branch[k]);
  return out;
}
} // namespace

double coordination(const dem::Packing& packing, const CandidatePairs& pairs, double contact_tolerance) {
  if (packing.particles.empty()) return 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    n += is_contact(packing.particles.radius, pairs, k, contact_tolerance);
  return 2.0 * static_cast<double>(n) / static_cast<double>(packing.particles.size());
}

double resolve_max_me(const dem::Packing& packing, const SuctionTestSettings& s) {
  if (s.max_me > 0.0) return s.max_me;
  const CandidatePairs contacts = contacts_only(
      packing, candidate_pairs(packing, 0.0, s.capillary.contact_tolerance), s.capillary.contact_tolerance);
  return saturation_fusion_number(packing.particles.radius, contacts);
}

namespace {
// The record of one suction on the packing as it stands (the skeleton does not move while it is measured).
// `builder` keeps its storage from one suction to the next.
SuctionRecord measure(const dem::Packing& packing, const bridge::BridgeLaw& law, const SuctionTestSettings& s,
                      double su, double max_me, const CandidatePairs& pairs, NetworkBuilder& builder,
                      BridgeNetwork& net) {
  const PackingVolumes vol{packing.cell.volume(), packing.particles.solid_volume(), s.specific_gravity};
  builder.build(law, packing.particles.radius, pairs, su, s.capillary, max_me, vol.pore_volume(), net);
  return record_suction_step(net, vol, su, coordination(packing, pairs, s.capillary.contact_tolerance));
}

std::vector<SuctionRecord> run_relaxed_skeleton(dem::Packing& packing, const bridge::BridgeLaw& law,
                                                const SuctionTestSettings& s, const StepObserver& observe) {
  const RelaxationSettings& m = s.relaxation;
  // MaxMe on the initial skeleton, kept for the whole test (a resumed run brings the value it resolved).
  const double max_me = s.resume_simulation ? s.resume_max_me : resolve_max_me(packing, s);
  dem::Simulation sim =
      s.resume_simulation ? *s.resume_simulation : dem::Simulation(packing, m.contact, m.integration);
  if (!s.resume_simulation) sim.set_servo(m.servo);
  std::vector<SuctionRecord> records;
  FusionHistory history; // the hysteresis rule's fused pairs, along the whole path (empty for other rules)
  std::vector<std::uint64_t> held; // network rule contacts: the pairs holding a bridge, along the whole path
  for (std::size_t step = s.first_step; step < s.suctions.size(); ++step) {
    const double su = s.suctions[step];
    dem::RelaxResult relaxed;
    { // the DEM hook's storage (about 620 B per bridge, README "Memory") goes before the record's network
      CapillaryPairForces bridges(law, s.capillary, su, sim.particles().max_radius());
      bridges.builder().fusion_history() = std::move(history);
      bridges.builder().held_pairs() = std::move(held);
      // Between steps the pair histories are by original id; during the relaxation by memory slot.
      if (sim.reordered()) bridges.permute(sim.particle_slots());
      sim.set_extra_forces(&bridges);
      if (s.observe_relaxation) sim.set_relax_observer(s.observe_relaxation(step));
      if (s.checkpoint_within && within_checkpoints_possible(s.capillary))
        sim.set_relax_checkpoint(
            [&s, &sim, step](const dem::RelaxResult& so_far) { s.checkpoint_within(step, sim, so_far); });
      const bool resumed_within = s.resume_simulation && step == s.first_step && s.resume_within.steps > 0;
      require_input(!resumed_within || within_checkpoints_possible(s.capillary), "resume within a relaxation",
                    static_cast<double>(s.resume_within.steps),
                    "not with fusion variant hysteresis or network contacts");
      relaxed = sim.relax(m.criterion, m.max_steps, resumed_within ? s.resume_within : dem::RelaxResult{});
      sim.set_relax_checkpoint({});
      sim.set_extra_forces(nullptr);
      if (sim.reordered()) bridges.permute(sim.particle_ids());
      history = std::move(bridges.builder().fusion_history());
      held = std::move(bridges.builder().held_pairs());
    }
    // The record, the observer and the result by original id (the memory order is the DEM's business).
    const dem::Packing by_id = sim.reordered() ? sim.packing_by_id() : dem::Packing{};
    const dem::Packing& state = sim.reordered() ? by_id : sim.packing();
    const double range = bridge_search_range(law, state.particles.max_radius(), su, s.capillary);
    const CandidatePairs pairs = candidate_pairs(state, range, s.capillary.contact_tolerance);
    NetworkBuilder builder;
    builder.fusion_history() = history; // the record sees the state the relaxation ended in
    builder.held_pairs() = held;
    BridgeNetwork net;
    SuctionRecord r = measure(state, law, s, su, max_me, pairs, builder, net);
    r.relaxation_steps = relaxed.steps;
    r.equilibrium = relaxed.converged;
    r.unbalanced_force = relaxed.unbalanced_force;
    r.kinetic_ratio = relaxed.kinetic_ratio;
    r.min_unbalanced_force = relaxed.min_unbalanced_force;
    r.mean_stress = sim.stats().stress.trace() / 3.0;
    records.push_back(r);
    if (s.checkpoint) s.checkpoint(step, sim);
    if (observe) observe(step, records.back(), net, state);
  }
  packing = sim.packing_by_id();
  return records;
}

std::vector<SuctionRecord> run_fixed_skeleton(dem::Packing& packing, const bridge::BridgeLaw& law,
                                              const SuctionTestSettings& s, const StepObserver& observe) {
  const double r_max = packing.particles.max_radius();
  double range = 0.0; // one neighbour search covers every step: the skeleton does not move
  for (double su : s.suctions)
    range = std::max(range, bridge_search_range(law, r_max, su, s.capillary));
  const CandidatePairs pairs = candidate_pairs(packing, range, s.capillary.contact_tolerance);
  const double max_me = resolve_max_me(packing, s);
  std::vector<SuctionRecord> records;
  records.reserve(s.suctions.size());
  NetworkBuilder builder;
  BridgeNetwork net;
  for (std::size_t step = s.first_step; step < s.suctions.size(); ++step) {
    records.push_back(measure(packing, law, s, s.suctions[step], max_me, pairs, builder, net));
    if (observe) observe(step, records.back(), net, packing);
  }
  return records;
}
} // namespace

bool within_checkpoints_possible(const CapillarySettings& c) {
  return c.variant != FusionVariant::hysteresis && c.network != BridgeNetworkRule::contacts;
}

std::vector<SuctionRecord> run_suction_test(dem::Packing& packing, const bridge::BridgeLaw& law,
                                            const SuctionTestSettings& s, const StepObserver& observe) {
  validate_suction_program(s);
  require_input(!packing.particles.empty(), "particles", 0.0, "the packing has no particles");
  if (s.skeleton == Skeleton::fixed) return run_fixed_skeleton(packing, law, s, observe);
  return run_relaxed_skeleton(packing, law, s, observe);
}

} // namespace wetdem::capillary
