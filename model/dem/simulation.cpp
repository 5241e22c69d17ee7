#include "dem/simulation.hpp"

#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/leapfrog.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/team_barrier.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace wetdem::dem {

void IntegrationParams::validate() const {
  require_input(std::isfinite(damping) && damping >= 0.0 && damping < 1.0, "damping", damping,
                "must be in [0, 1)");
  require_input(std::isfinite(timestep_safety) && timestep_safety > 0.0 && timestep_safety <= 1.0,
                "timestep safety", timestep_safety, "must be in (0, 1]");
  require_non_negative("skin", skin);
  require_input(contact_skin > 0.0, "contact candidates' skin (fraction of the skin)", contact_skin,
                "must be > 0 (infinity: every pair of the list)");
}

KineticMeasure parse_kinetic_measure(const std::string& name) {
  if (name == "all") return KineticMeasure::all;
  if (name == "coupled") return KineticMeasure::coupled;
  throw InputError("kinetic energy measure '" + name + "': allowed are all, coupled");
}

std::string to_string(KineticMeasure m) {
  return m == KineticMeasure::all ? "all" : "coupled";
}

void EquilibriumCriterion::validate() const {
  require_positive("unbalanced force ratio", unbalanced_force);
  require_positive("kinetic energy ratio", kinetic_ratio);
  require_positive("stress tolerance", stress_tolerance);
  require_input(check_every >= 1, "equilibrium check interval (steps)", static_cast<double>(check_every),
                "must be >= 1");
}

double critical_timestep(const Particles& p, const ContactLaw& law) {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    dt = std::min(dt, std::sqrt(p.mass[i] / law.plane_normal_stiffness(p.radius[i])));
  return dt;
}

double scaled_critical_timestep(const Particles& p, const ContactLaw& law) {
  double dt = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    dt = std::max(dt, std::sqrt(p.mass[i] / law.plane_normal_stiffness(p.radius[i])));
  return dt;
}

void scaled_inertia(const Particles& p, const ContactLaw& law, std::vector<double>& mass,
                    std::vector<double>& inertia) {
  const double tc = scaled_critical_timestep(p, law);
  mass.resize(p.size());
  inertia.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass[i] = law.plane_normal_stiffness(p.radius[i]) * tc * tc; // sqrt(m' / (2 E r)) = t_c
    inertia[i] = p.inertia[i] * (mass[i] / p.mass[i]);           // same shape factor as the true inertia
  }
}

// Sums over the pairs of one step, in a fixed order (stress_sum: f (x) l; axial stiffness: kn l_k^4 / |l|^2;
// iso stiffness: kn |l|^2 / 3).
struct Simulation::Totals : InteractionTotals {};

Simulation::Simulation(Packing packing, ContactLaw law, IntegrationParams params)
    : packing_(std::move(packing)), law_(law), params_(params) {
  law_.validate();
  params_.validate();
  require_input(!packing_.particles.empty(), "number of particles", 0.0,
                "a simulation needs at least one sphere");
  const auto& r = packing_.particles.radius;
  double mean = 0.0;
  for (double x : r)
    mean += x;
  mean /= static_cast<double>(r.size());
  skin_ = params_.skin > 0.0 ? params_.skin : 0.1 * mean;
  if (reordered()) {
    ids_.resize(r.size());
    for (std::size_t k = 0; k < ids_.size(); ++k)
      ids_[k] = static_cast<std::uint32_t>(k);
    slots_ = ids_;
  }
  refresh_timestep();
  rebuild();
}

void Simulation::set_law(const ContactLaw& law) {
  law.validate();
  law_ = law;
  refresh_timestep();
}

void Simulation::set_extra_forces(ExtraPairForces* extra) {
  extra_ = extra;
  if (list_range() > state_.range) rebuild();
}

void Simulation::set_servo(const StressServo& servo) {
  servo.validate();
  servo_ = servo;
  if (servo_.mode != ServoMode::cell || !packing_.cell.periodic())
    packing_.cell.set_strain_rate(Vec3::Zero());
}

void Simulation::refresh_timestep() {
  if (!params_.density_scaling) {
    dt_ = params_.timestep_safety * critical_timestep(packing_.particles, law_);
    return;
  }
  refresh_inertia();
  dt_ = params_.timestep_safety * scaled_critical_timestep(packing_.particles, law_);
}

void Simulation::refresh_inertia() {
  if (params_.density_scaling) scaled_inertia(packing_.particles, law_, scaled_mass_, scaled_inertia_);
}

std::span<const double> Simulation::inertial_mass() const {
  return params_.density_scaling ? std::span<const double>(scaled_mass_)
                                 : std::span<const double>(packing_.particles.mass);
}
std::span<const double> Simulation::inertial_inertia() const {
  return params_.density_scaling ? std::span<const double>(scaled_inertia_)
                                 : std::span<const double>(packing_.particles.inertia);
}

double Simulation::list_range() const {
  return skin_ + (extra_ ? extra_->required_range() : 0.0);
}

void Simulation::rebuild() {
  if (reordered()) reorder();
  rebuild_pair_list(packing_.particles, packing_.cell, list_range(), skin_, state_,
                    reordered() ? std::span<const std::uint32_t>(ids_) : std::span<const std::uint32_t>());
  build_incidence();
  select_candidates();
  ++rebuilds_;
}

// After build_incidence() (every stored pair term +0).
void Simulation::select_candidates() {
  select_contact_candidates(packing_.particles, packing_.cell, state_, contact_skin(), candidates_);
}

void Simulation::renew_candidates() {
  const std::vector<std::uint32_t> old = std::move(candidates_.pairs);
  select_candidates();
  // The pairs no longer computed hold +0 stored terms again: the ones gather_forces() reads for every pair of
  // the list (if any are stored), and the lean steps' deferred ones (add_deferred(): ThreadLayout::forget).
  const std::vector<std::uint32_t>& now = candidates_.pairs;
  std::size_t k = 0;
  for (const std::uint32_t c : old) {
    while (k < now.size() && now[k] < c)
      ++k;
    if (k < now.size() && now[k] == c) continue;
    if (!pair_force_.empty()) pair_force_[c] = pair_torque_i_[c] = pair_torque_j_[c] = Vec3::Zero();
    layout_.forget(c);
  }
  ++candidate_renewals_;
}

namespace {
// Sorts `keys` (with `values` alongside) by operator< of Key(keys[k]).
template <class T, class V, class Key>
void sort_together(std::vector<T>& keys, std::vector<V>& values, Key key) {
  std::vector<std::uint32_t> order(keys.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<std::uint32_t>(k);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key(keys[a]) < key(keys[b]); });
  apply_order(keys, order);
  apply_order(values, order);
}

// The particle indices of the pairs and wall contacts through `map` (old index -> new); pairs keep their
// orientation, wall contacts are sorted again.
void relabel(PairState& st, std::span<const std::uint32_t> map) {
  for (Pair& pr : st.pairs) {
    pr.i = map[pr.i];
    pr.j = map[pr.j];
  }
  for (WallContact& w : st.wall_contacts)
    w.particle = map[w.particle];
  sort_together(st.wall_contacts, st.wall_shear_force, [](const WallContact& w) { return w; });
}
} // namespace

// Morton order of the folded positions (as rebuild_pair_list folds them: its reference positions are the
// keys' input), ties by original id: a function of the state alone (dem/spatial_order.hpp).
void Simulation::reorder() {
  Particles& p = packing_.particles;
  std::vector<Vec3> folded(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    folded[i] = packing_.cell.wrap(p.position[i]);
  const std::vector<std::uint32_t> order = curve_order(folded, ids_, params_.spatial_order);
  bool identity = true;
  for (std::size_t k = 0; identity && k < order.size(); ++k)
    identity = order[k] == k;
  if (identity) return;
  const std::vector<std::uint32_t> new_from_old = inverse_permutation(order);
  apply_order(p, order);
  apply_order(ids_, order);
  slots_ = inverse_permutation(ids_);
  // The reference positions and radii are set again by the rebuild that follows (and empty at the first); the
  // old pairs' shear history is matched by it.
  relabel(state_, new_from_old);
  if (params_.density_scaling) {
    apply_order(scaled_mass_, order);
    apply_order(scaled_inertia_, order);
  }
  if (extra_) extra_->permute(new_from_old);
}

Packing Simulation::packing_by_id() const {
  if (!reordered()) return packing_;
  Packing out = packing_;
  apply_order(out.particles, slots_);
  return out;
}

PairState Simulation::pair_state_by_id() const {
  PairState st = state_;
  if (!reordered()) return st;
  apply_order(st.reference_position, slots_);
  apply_order(st.reference_radius, slots_);
  relabel(st, ids_); // oriented by id: each pair is (i < j) or a self-image pair, as find_pairs gives
  sort_together(st.pairs, st.shear_force, [](const Pair& pr) { return pr; });
  return st;
}

// After restore(): the memory order of the last rebuild, from its folded positions (the reference ones).
void Simulation::order_restored_state() {
  if (!reordered()) return; // the slots are the ids
  const std::size_t n = packing_.particles.size();
  ids_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    ids_[k] = static_cast<std::uint32_t>(k);
  const std::vector<std::uint32_t> order =
      curve_order(state_.reference_position, ids_, params_.spatial_order);
  apply_order(packing_.particles, order);
  ids_ = order;
  slots_ = inverse_permutation(ids_);
  apply_order(state_.reference_position, order);
  apply_order(state_.reference_radius, order);
  relabel(state_, slots_);
  sort_together(state_.pairs, state_.shear_force, slot_order_key); // find_pairs' order in memory
}

// Incidence lists in pair order: deterministic per-particle sums.
void Simulation::build_incidence() {
  const std::size_t np = state_.pairs.size();
  incidence_.build(state_.pairs, packing_.particles.size());
  first_pair_.assign(packing_.particles.size(), static_cast<std::uint32_t>(np));
  for (std::size_t k = 0; k < first_pair_.size(); ++k) // incidence lists are in pair order
    if (incidence_.start[k] < incidence_.start[k + 1]) {
      const std::int64_t e = incidence_.entries[incidence_.start[k]];
      first_pair_[k] = static_cast<std::uint32_t>((e > 0 ? e : -e) - 1);
    }
  if (!pair_force_.empty()) { // kept by steps on several threads: +0 terms for the new pairs
    pair_force_.clear();
    ensure_pair_terms();
  }
  contact_count_.assign(packing_.particles.size(), 0); // no contact noted before the next full step
  contact_normal_force_.assign(packing_.particles.size(), Vec3::Zero());
  wall_force_.assign(state_.wall_contacts.size(), Vec3::Zero());
  wall_torque_.assign(state_.wall_contacts.size(), Vec3::Zero());
  layout_ = ThreadLayout{}; // laid out again for the new pairs
}

void Simulation::ensure_pair_terms() {
  const std::size_t np = state_.pairs.size();
  if (pair_force_.size() == np) return;
  pair_force_.assign(np, Vec3::Zero());
  pair_torque_i_.assign(np, Vec3::Zero());
  pair_torque_j_.assign(np, Vec3::Zero());
}

namespace {
Motion motion_of(const Simulation& sim) {
  return {sim.timestep(), sim.params().damping, sim.inertial_mass().data(), sim.inertial_inertia().data()};
}
} // namespace

PairKernelInput Simulation::kernel_input() {
  Particles& p = packing_.particles;
  return PairKernelInput{state_.pairs.data(),
                         candidates_.pairs.data(),
                         candidates_.pairs.size(),
                         p.position.data(),
                         p.velocity.data(),
                         p.angular_velocity.data(),
                         p.radius.data(),
                         state_.shear_force.data(),
                         packing_.cell.lengths(),
                         packing_.cell.strain_rate(),
                         law_,
                         law_.friction_coefficient(),
                         dt_};
}

namespace {
// A pair's term onto an end's sums: its force (the reaction -F on i, F on j) and its torque.
template <bool reaction> inline void add_term(Vec3& f_sum, Vec3& t_sum, const Vec3& f, const Vec3& t) {
  if constexpr (reaction)
    f_sum -= f;
  else
    f_sum += f;
  t_sum += t;
}

// The same where a layout store's slot puts it (dem/thread_layout.hpp): no_slot the particle's own sums,
// carry_bit its owner's carried sum, else stored whole in terms[slot] for add_deferred().
template <bool reaction>
inline void add_end_term(std::uint32_t slot, Vec3& f_sum, Vec3& t_sum, ThreadLayout::Term* carry,
                         ThreadLayout::Term* terms, const Vec3& f, const Vec3& t) {
  if (slot == ThreadLayout::no_slot) {
    add_term<reaction>(f_sum, t_sum, f, t);
  } else if (slot & ThreadLayout::carry_bit) {
    ThreadLayout::Term& sum = carry[slot & ~ThreadLayout::carry_bit];
    add_term<reaction>(sum.force, sum.torque, f, t);
  } else {
    terms[slot] = {f, t};
  }
}
} // namespace

// Wang & Li (2015) eqs. (1)-(3) for the contact candidates lo .. hi - 1 (positions in candidates_.pairs; the
// other pairs add +0 terms: dem/contact_candidates.hpp), a block at a time (dem/pair_kernel.hpp: vectorised,
// the scalar law's operations per pair), their sums (D: which the step needs) into t in pair order. Store:
// every pair's force and torques into pair_force_ / pair_torque_*_ (full steps); all: each added to both
// ends; owned (a thread's range): each added to the ends the caller owns, into its carried sums for those of
// them in another share, and stored in the layout's terms for the others (add_deferred), as the layout's
// stores say (dem/thread_layout.hpp). Every level and sink compute the same forces with the same operations.
template <Simulation::Diagnostics D, Simulation::PairSink S>
void Simulation::pair_range(const PairKernelInput& in, std::size_t lo, std::size_t hi, Totals& t) {
  // The arrays' addresses held here: the stores to the doubles below could otherwise alias the vectors'
  // own pointers, reloaded at every term.
  Vec3* const force = packing_.particles.force.data();
  Vec3* const torque = packing_.particles.torque.data();
  Vec3* const stored_force = pair_force_.data();
  Vec3* const stored_torque_i = pair_torque_i_.data();
  Vec3* const stored_torque_j = pair_torque_j_.data();
  // Owned: the deferred terms' slots, met in pair order (dem/thread_layout.hpp).
  const ThreadLayout::Store* store =
      S == PairSink::owned && lo < hi ? layout_.store_from(in.index[lo]) : nullptr;
  ThreadLayout::Term* const terms = layout_.terms.data();
  ThreadLayout::Term* const carry = layout_.carry.data();
  std::uint32_t* const noted = contact_count_.data();
  Vec3* const noted_force = contact_normal_force_.data();
  PairBlock b;
  for (std::size_t s = lo; s < hi; s += PairBlock::lanes) {
    const std::size_t n = std::min(PairBlock::lanes, hi - s);
    contact_block(in, s, n, b);
    if constexpr (S == PairSink::store) {
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t c = in.index[s + k];
        stored_force[c] = b.force(k);
        stored_torque_i[c] = b.torque_i(k);
        stored_torque_j[c] = b.torque_j(k);
      }
    } else {
      // Owned: a block whose pairs have no store adds every term directly, as the all sink (most blocks;
      // the stores are the pairs with an end in another share or deferred).
      bool direct = true;
      if constexpr (S == PairSink::owned) {
        while (store->pair < in.index[s])
          ++store;
        direct = store->pair > in.index[s + n - 1]; // the candidates' pair indices increase
      }
      if (direct) { // gather_forces() order: i's reaction and torque, then j's (+0 terms if no contact)
        for (std::size_t k = 0; k < n; ++k) {
          const Pair pr = in.pairs[in.index[s + k]];
          add_term<true>(force[pr.i], torque[pr.i], b.force(k), b.torque_i(k));
          add_term<false>(force[pr.j], torque[pr.j], b.force(k), b.torque_j(k));
        }
      } else { // the same, each end where the layout's store says (the pairs not computed keep +0 terms)
        for (std::size_t k = 0; k < n; ++k) {
          const std::uint32_t c = in.index[s + k];
          const Pair pr = in.pairs[c];
          while (store->pair < c)
            ++store;
          const bool listed = store->pair == c;
          add_end_term<true>(listed ? store->slot_i : ThreadLayout::no_slot, force[pr.i], torque[pr.i], carry,
                             terms, b.force(k), b.torque_i(k));
          add_end_term<false>(listed ? store->slot_j : ThreadLayout::no_slot, force[pr.j], torque[pr.j],
                              carry, terms, b.force(k), b.torque_j(k));
        }
      }
    }
    if constexpr (D == Diagnostics::full && S == PairSink::all) { // the contacts, for decoupled_axis()
      for (std::size_t k = 0; k < n; ++k) {
        if (b.force(k) == Vec3::Zero()) continue; // as the kernel left the shear force (after the step)
        const std::uint32_t c = in.index[s + k];
        const Pair pr = in.pairs[c];
        const Vec3 normal_force = b.force(k) - in.shear_force[c];
        ++noted[pr.i], ++noted[pr.j];
        noted_force[pr.i] = noted_force[pr.j] = normal_force; // the last in pair order stays
      }
    }
    if constexpr (D != Diagnostics::dynamics) {
      for (std::size_t k = 0; k < n; ++k) {
        if (!b.touch[k]) continue;
        const Vec3 f = b.force(k), l = b.branch(k);
        const double d = b.d[k], kn = b.kn[k];
        t.stress_sum.noalias() += f * l.transpose();
        const Vec3 l2 = l.cwiseProduct(l);
        t.axial_stiffness += kn * l2.cwiseProduct(l2) / (d * d);
        t.iso_stiffness += kn * d * d / 3.0;
        if constexpr (D == Diagnostics::full) {
          t.elastic_energy += contact_energy({kn, b.kt[k]}, b.overlap[k], b.fn[k], b.shear(k));
          t.force_sum += f.norm();
          t.contacts += 1.0;
        }
      }
    }
  }
}

// Full steps on several threads: every pair's force and torques stored, then gather_forces().
// The sums per fixed chunk of sum_chunk pairs, added in chunk order: the same for any thread count.
Simulation::Totals Simulation::stored_contact_forces() {
  ensure_pair_terms();
  const PairKernelInput in = kernel_input();
  const std::size_t np = state_.pairs.size();
  const auto chunks = static_cast<std::int64_t>((np + sum_chunk - 1) / sum_chunk);
  std::vector<Totals> partial(static_cast<std::size_t>(chunks));
  // Fixed-size arithmetic only: nothing in this region can throw.
#pragma omp parallel for schedule(static) if (go_parallel(np))
  for (std::int64_t c = 0; c < chunks; ++c) {
    const auto lo = static_cast<std::size_t>(c) * sum_chunk;
    pair_range<Diagnostics::full, PairSink::store>(in, candidates_.lower(lo),
                                                   candidates_.lower(std::min(np, lo + sum_chunk)),
                                                   partial[static_cast<std::size_t>(c)]);
  }
  Totals total;
  for (const Totals& c : partial)
    total += c;
  return total;
}

// Full steps on one thread: the all sink in pair order, so each particle's force and torque take the terms
// in gather_forces()'s order from +0 (the same bits, dem/contact_candidates.hpp on the pairs not computed),
// and its contacts are noted as they come (contact_count_, contact_normal_force_). The sums per chunk of
// sum_chunk pairs, added in chunk order, as stored_contact_forces().
Simulation::Totals Simulation::ordered_contact_forces() {
  Particles& p = packing_.particles;
  std::fill(p.force.begin(), p.force.end(), Vec3::Zero());
  std::fill(p.torque.begin(), p.torque.end(), Vec3::Zero());
  std::fill(contact_count_.begin(), contact_count_.end(), 0u);
  const PairKernelInput in = kernel_input();
  const std::size_t np = state_.pairs.size();
  Totals total;
  for (std::size_t lo = 0; lo < np; lo += sum_chunk) {
    Totals chunk;
    pair_range<Diagnostics::full, PairSink::all>(in, candidates_.lower(lo),
                                                 candidates_.lower(std::min(np, lo + sum_chunk)), chunk);
    total += chunk;
  }
  return total;
}

namespace {
// One incidence entry's stored pair term added to a particle's force f and torque t: entry e > 0, the
// particle is i of pair e - 1 (the reaction); e < 0, it is j of pair -e - 1.
void add_pair_term(std::int64_t e, const std::vector<Vec3>& force, const std::vector<Vec3>& torque_i,
                   const std::vector<Vec3>& torque_j, Vec3& f, Vec3& t) {
  if (e > 0) {
    f -= force[e - 1];
    t += torque_i[e - 1];
  } else {
    f += force[-e - 1];
    t += torque_j[-e - 1];
  }
}

// Maxima per thread, on cache lines of their own: from the pair list's reference and the candidates'.
struct alignas(64) PaddedDrift {
  ListDrift drift, candidates;
};
// The drift of particles lo .. hi - 1 from the pair list's reference (positions scaled by `scale`) and from
// the candidates' (by `c_scale`).
PaddedDrift drift_of_share(const Particles& p, const PairState& s, const Vec3& scale,
                           const ContactCandidates& c, const Vec3& c_scale, std::size_t lo, std::size_t hi) {
  PaddedDrift d;
  const DriftReference list{s.reference_position.data(), s.reference_radius.data(), scale};
  const DriftReference candidates{c.reference_position.data(), c.reference_radius.data(), c_scale};
  add_drifts(p, lo, hi, list, d.drift, candidates, d.candidates); // add_drift's values, both in one pass
  return d;
}
// The same over runs of particles, merged into d (maxima: exact in any order).
void add_drift_of_runs(const Particles& p, const PairState& s, const Vec3& scale, const ContactCandidates& c,
                       const Vec3& c_scale, std::span<const ThreadLayout::Run> runs, PaddedDrift& d) {
  for (const ThreadLayout::Run& r : runs) {
    const PaddedDrift part = drift_of_share(p, s, scale, c, c_scale, r.begin, r.end);
    d.drift.merge(part.drift);
    d.candidates.merge(part.candidates);
  }
}
void zero_forces_of_runs(Particles& p, std::span<const ThreadLayout::Run> runs) {
  for (const ThreadLayout::Run& r : runs)
    for (std::size_t i = r.begin; i < r.end; ++i)
      p.force[i] = p.torque[i] = Vec3::Zero();
}
void move_runs(Particles& p, std::span<const ThreadLayout::Run> runs, const Motion& m) {
  for (const ThreadLayout::Run& r : runs)
    move_particles(p, r.begin, r.end, m);
}
// Whether the threads' drifts, merged in thread order, may have outgrown the pair list (list), else the
// contact candidates (candidates).
struct Staleness {
  bool list = false, candidates = false;
};
Staleness staleness(std::span<const PaddedDrift> drift, const PeriodicCell& cell, const PairState& s,
                    double skin, double range, const ContactCandidates& c) {
  ListDrift all, all_candidates;
  for (const PaddedDrift& d : drift) {
    all.merge(d.drift);
    all_candidates.merge(d.candidates);
  }
  Staleness st;
  st.list = pair_list_stale(all, cell, s, skin, range);
  st.candidates = !st.list && contact_candidates_stale(all_candidates, cell, c);
  return st;
}
} // namespace

// Thread t's sums before its pair range: the forces and torques of the particles it owns. Its carried sums
// are +0 already: laid out so, and set back by add_deferred() once read.
void Simulation::zero_owned(int t) {
  zero_forces_of_runs(packing_.particles, layout_.owned(t));
}

// Particle k's terms from the pairs at or after `end` (the end of the range of its owner, which added the
// others directly), in pair order, onto what the owner added.
void Simulation::add_deferred(const ThreadLayout::Deferred& d) {
  Particles& p = packing_.particles;
  const std::size_t k = d.particle;
  const bool carried = d.carry != ThreadLayout::no_slot;
  Vec3 f = carried ? layout_.carry[d.carry].force : p.force[k];
  Vec3 t = carried ? layout_.carry[d.carry].torque : p.torque[k];
  if (carried) layout_.carry[d.carry] = ThreadLayout::Term{}; // +0 for the owner's next step
  const ThreadLayout::Term* term = layout_.terms.data() + d.slot;
  for (std::uint32_t s = d.from; s < incidence_.start[k + 1]; ++s, ++term) { // add_pair_term's operations
    if (incidence_.entries[s] > 0)
      f -= term->force;
    else
      f += term->force;
    t += term->torque;
  }
  p.force[k] = f;
  p.torque[k] = t;
}

int Simulation::lean_team() const {
#ifdef _OPENMP
  if (team_pause_ > 0) return 1; // the other threads lacked a core (pause_team())
  return go_parallel(packing_.particles.size()) ? omp_get_max_threads() : 1;
#else
  return 1;
#endif
}

// Lean steps: one parallel region (two at a rebuild), its threads laid out as dem/thread_layout.hpp says.
// Each first takes the drift of its share of the particles; if the pair list is stale (every thread decides
// alike from the maxima) the region ends, the list is rebuilt and a second region does the rest. Then each
// zeroes the particles it owns and computes its pair range; after a barrier it adds the deferred terms of its
// share of the particles and, with `move` (nothing else adds forces this step), integrates them. The shares
// are the ones the drift check of the next step reads (their data stay in that core's cache). A team smaller
// than asked (a nested region) takes the layout's threads in turn.
template <Simulation::Diagnostics D> Simulation::Totals Simulation::lean_forces(bool move) {
  const int team = lean_team();
  const std::size_t align = D == Diagnostics::dynamics ? PairBlock::lanes : sum_chunk;
  std::vector<PaddedDrift> drift(static_cast<std::size_t>(team));
  std::vector<Totals> partial;
  Particles& p = packing_.particles;
  bool stale = false, renew = false;
  std::atomic<bool> lacked{false};      // a thread found the others without a core (watch_)
  const auto region = [&](bool check) { // a rebuild may move every array: pointers taken here
    if (!layout_.fits(team, align)) build_layout(team, align);
    const Motion motion = motion_of(*this);
    const std::size_t np = state_.pairs.size();
    partial.assign(D == Diagnostics::dynamics ? 0 : (np + sum_chunk - 1) / sum_chunk, Totals{});
    const PairKernelInput in = kernel_input();
    const std::vector<std::size_t>& bounds = layout_.bounds;
    const Vec3 scale = reference_scale(packing_.cell, state_);
    const Vec3 candidate_scale_now = candidate_scale(packing_.cell, candidates_);
    const auto share = [&](int v) { return layout_.shares[static_cast<std::size_t>(v)]; };
    TeamBarrier barrier(team, barrier_spin);
    // Fixed-size arithmetic only: nothing in this region can throw.
#pragma omp parallel num_threads(team) if (team > 1)
    {
      const TeamSeat seat = team_seat();
      const int first = seat.first, stride = seat.stride;
      if (stride == team && team > 1) watch_.seat(first, team);
      const auto sync = [&] { // every thread of the team takes the same branch
        if (stride == team) {
          if (barrier.wait() && others_lack_core(first)) lacked.store(true, std::memory_order_relaxed);
        } else {
#pragma omp barrier
        }
      };
      bool go = true;
      if (check) {
        for (int v = first; v < team; v += stride)
          drift[static_cast<std::size_t>(v)] =
              drift_of_share(p, state_, scale, candidates_, candidate_scale_now, share(v), share(v + 1));
        sync();
        const Staleness st = staleness(drift, packing_.cell, state_, skin_, list_range(), candidates_);
        go = !st.list && !st.candidates;
        if (first == 0) stale = st.list, renew = st.candidates;
      }
      if (go) {
        for (int v = first; v < team; v += stride) {
          const auto u = static_cast<std::size_t>(v);
          zero_owned(v);
          const auto range = [&](std::size_t lo, std::size_t hi, Totals& t) { // pair indices
            const std::size_t clo = candidates_.lower(lo), chi = candidates_.lower(hi);
            if (team == 1)
              pair_range<D, PairSink::all>(in, clo, chi, t);
            else
              pair_range<D, PairSink::owned>(in, clo, chi, t);
          };
          if constexpr (D == Diagnostics::dynamics) {
            Totals none;
            range(bounds[u], bounds[u + 1], none);
          } else { // the ranges are whole chunks
            for (std::size_t lo = bounds[u]; lo < bounds[u + 1]; lo += sum_chunk)
              range(lo, std::min(bounds[u + 1], lo + sum_chunk), partial[lo / sum_chunk]);
          }
        }
        sync();
        for (int v = first; v < team; v += stride) {
          for (const ThreadLayout::Deferred& d : layout_.deferred_of(v))
            add_deferred(d);
          if (move) move_particles(p, share(v), share(v + 1), motion);
        }
        sync(); // the region's own end barrier then finds every thread there
      }
    }
  };
  region(true);
  if (stale || renew) {
    if (stale)
      rebuild();
    else
      renew_candidates();
    region(false);
  }
  if (lacked.load(std::memory_order_relaxed)) pause_team_for_core();
  Totals total; // the chunk sums in chunk order, any thread count
  for (const Totals& c : partial)
    total += c;
  return total;
}

void Simulation::build_layout(int team, std::size_t align) {
  layout_.build(first_pair_, incidence_, state_.pairs, team, align, team_fractions(balance_, team));
}

void Simulation::set_team_balance(TeamBalance b) {
  double sum = 0.0;
  for (const double f : b.split) {
    if (!(f >= 0.0)) throw std::invalid_argument("dem::TeamBalance: a split fraction below 0");
    sum += f;
  }
  if (!b.split.empty() && std::abs(sum - 1.0) > 1e-9)
    throw std::invalid_argument("dem::TeamBalance: the split fractions sum to " + std::to_string(sum) +
                                ", not 1");
  if (b.window < 1) throw std::invalid_argument("dem::TeamBalance: a window of fewer than 1 step");
  balance_ = std::move(b);
  layout_ = ThreadLayout{}; // laid out again in the new fractions
  team_clock_.reset(0);
}

bool Simulation::team_steps_apply() const {
#ifdef _OPENMP
  return lean_diagnostics() == Diagnostics::dynamics && packing_.cell.periodic() && !extra_ &&
         lean_team() > 1 && !omp_in_parallel();
#else
  return false;
#endif
}

// The steps of lean_forces<dynamics>(true) and step() in one region: each thread v computes the pairs of its
// range (owned sink) and arrives at a barrier; while the others finish their ranges it moves the interior of
// its share (dem/thread_layout.hpp: particles no other range reads or adds to) and takes its drift; after the
// barrier it adds the deferred terms of its slice of the borders (ThreadLayout::after: all shares' borders in
// equal work per thread), moves the slice, zeroes its forces and takes its drift, which the next step's
// check reads after the next barrier (the positions checked are the ones a separate check would read:
// nothing moves the particles between two such steps). Arriving there, it zeroes its interior's forces for
// the next step while the others finish their moves (split-phase barriers, dem/team_barrier.hpp). Every
// thread takes the same branch at a check (the maxima merged in thread order) and at the end of a timing
// window (dem/team_balance.hpp: the busy times, published before the barrier, read by all after it). The
// same forces and motion, bit for bit, as the steps one at a time: each particle's operations are the same,
// only the moment differs.
Simulation::TeamSteps Simulation::team_steps(std::int64_t count, bool check) {
  const int team = lean_team();
  const auto nt = static_cast<std::size_t>(team);
  if (!layout_.fits(team, PairBlock::lanes)) build_layout(team, PairBlock::lanes);
  const Motion motion = motion_of(*this);
  const PairKernelInput in = kernel_input();
  const Vec3 scale = reference_scale(packing_.cell, state_);
  const Vec3 candidate_scale_now = candidate_scale(packing_.cell, candidates_);
  Particles& p = packing_.particles;
  std::vector<PaddedDrift> drift(nt);
  TeamBarrier barrier(team, barrier_spin);
  // The others lacked a core: `lacked` set before a thread arrives at the barrier after the moves and read by
  // all after it (the same branch for all), `lacked_at_end` set when a thread leaves the steps.
  std::atomic<bool> lacked{false}, lacked_at_end{false};
  TeamSteps result;
  const bool timed = balance_.timed;
  const std::int64_t window = std::max(1, balance_.window);
  if (team_clock_.threads.size() != nt) team_clock_.reset(nt);
  std::vector<TeamClock::Thread>& busy = team_clock_.threads;
  const std::int64_t clock = team_clock_.steps; // the team's steps before this region since its split
  std::vector<double> scratch(2 * nt * nt);     // thread t's busy times and next fractions at 2 nt t
  result.split.assign(nt, 0.0);
  // Fixed-size arithmetic only: nothing in this region can throw.
#pragma omp parallel num_threads(team)
  {
    const TeamSeat seat = team_seat();
    const auto u = static_cast<std::size_t>(seat.first);
    if (seat.stride != team) {
      if (seat.first == 0) result.whole = false;
    } else {
      const std::size_t lo = layout_.shares[u], hi = layout_.shares[u + 1];
      watch_.seat(seat.first, team);
      bool lost = false; // this thread found the others without a core: published at its next `moved`
      const auto wait = [&](std::uint32_t ticket) {
        if (barrier.wait(ticket, barrier_spin) && others_lack_core(seat.first)) lost = true;
      };
      const auto add_drift = [&](std::span<const ThreadLayout::Run> runs, PaddedDrift& d) {
        add_drift_of_runs(p, state_, scale, candidates_, candidate_scale_now, runs, d);
      };
      std::uint32_t moved = 0; // the ticket of the barrier after the moves
      if (check) {
        drift[u] = drift_of_share(p, state_, scale, candidates_, candidate_scale_now, lo, hi);
        moved = barrier.arrive();
      }
      std::int64_t n = 0;
      for (; n < count; ++n) {
        if (check || n > 0) {
          wait(moved);
          const Staleness st = staleness(drift, packing_.cell, state_, skin_, list_range(), candidates_);
          if (st.list || st.candidates) {
            if (u == 0) result.stale = st.list, result.renew = st.candidates;
            break;
          }
          if (lacked.load(std::memory_order_relaxed)) break; // the steps left on one thread (pause_team)
        }
        const std::int64_t g = clock + n;                          // this step's index since the split
        const auto w = static_cast<std::size_t>((g / window) % 2); // its window's parity
        if (timed && g % window == 0) { // a window ends: re-split if the busy times call for it
          if (g > 0) {
            const std::span<double> times(scratch.data() + 2 * nt * u, nt), next(times.data() + nt, nt);
            for (std::size_t v = 0; v < nt; ++v)
              times[v] = busy[v].seconds[1 - w];
            if (rebalanced(layout_.split, times, next)) {
              if (u == 0) result.rebalance = true, std::copy(next.begin(), next.end(), result.split.begin());
              break;
            }
          }
          busy[u].seconds[w] = 0.0; // read last at the start of the window before
        }
        if (n == 0) zero_owned(seat.first); // later steps: zeroed after the last one's moves
        const auto started =
            timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
        Totals none;
        pair_range<Diagnostics::dynamics, PairSink::owned>(in, candidates_.lower(layout_.bounds[u]),
                                                           candidates_.lower(layout_.bounds[u + 1]), none);
        // The range's terms are in place and its reads done. The interior moves while the others finish
        // theirs (no other range reads it), the border once every term has come.
        const std::uint32_t summed = barrier.arrive();
        const bool more = n + 1 < count;
        PaddedDrift d;
        move_runs(p, layout_.interior(seat.first), motion);
        if (more) add_drift(layout_.interior(seat.first), d);
        if (timed)
          busy[u].seconds[w] +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        wait(summed);
        for (const ThreadLayout::Deferred& def : layout_.after_deferred(seat.first))
          add_deferred(def);
        move_runs(p, layout_.after(seat.first), motion);
        if (more) { // the next step's check reads the drifts after `moved`; the owned sums start again
          zero_forces_of_runs(p, layout_.after(seat.first)); // before `moved`: their owners may be others
          add_drift(layout_.after(seat.first), d);
          drift[u] = d;
          if (lost) lacked.store(true, std::memory_order_relaxed);
          moved = barrier.arrive();
          zero_forces_of_runs(p, layout_.interior(seat.first)); // all owned by this thread
        }
      }
      if (u == 0) result.done = n;
      if (lost) lacked_at_end.store(true, std::memory_order_relaxed);
    }
  }
  result.lacked_core =
      lacked.load(std::memory_order_relaxed) || lacked_at_end.load(std::memory_order_relaxed);
  team_clock_.steps += result.done;
  return result;
}

void Simulation::pause_team_for_core() {
  team_pause_span_ = next_team_pause(team_pause_span_, steps_ - team_pause_end_);
  team_pause_ = team_pause_span_;
  team_pause_end_ = steps_ + team_pause_span_;
  ++team_pauses_;
}

void Simulation::lean_steps(std::int64_t count) {
  bool check = true;
  while (count > 0) {
    if (team_pause_ > 0) { // the other threads lacked a core: these steps on one thread, then the team again
      const std::int64_t k = std::min(count, team_pause_);
      for (std::int64_t s = 0; s < k; ++s)
        step(lean_diagnostics());
      count -= k;
      check = true; // the particles moved since the team's last check
      continue;
    }
    if (!team_steps_apply()) break;
    const TeamSteps r = team_steps(count, check);
    for (std::int64_t s = 0; s < r.done; ++s) { // what step() adds to them
      time_ += dt_;
      ++steps_;
    }
    if (r.done > 0) growth_ = Vec3::Zero(); // servo_update() without a servo
    count -= r.done;
    team_steps_done_ += r.done;
    if (r.lacked_core) pause_team_for_core(); // counted from the steps done
    if (!r.whole) break;
    if (r.stale)
      rebuild();
    else if (r.renew)
      renew_candidates();
    else if (r.rebalance) { // checked before step `done`, nothing moved since
      balance_.split = r.split;
      build_layout(lean_team(), PairBlock::lanes);
      team_clock_.reset(team_clock_.threads.size());
      ++team_rebalances_;
    } else if (!r.lacked_core) // else paused: the steps on one thread, then the team again
      break;
    check = false; // as lean_forces() after a rebuild or renewal
  }
  for (; count > 0; --count)
    step(lean_diagnostics());
}

// The integration of lean steps whose forces are not complete after the pair loop (walls, extra forces):
// each thread its share of the particles, as lean_forces() moves them.
void Simulation::integrate_lean() {
  Particles& p = packing_.particles;
  const Motion motion = motion_of(*this);
  const int team = layout_.threads;
  // Fixed-size arithmetic only: nothing in this region can throw.
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const TeamSeat seat = team_seat();
    const int first = seat.first, stride = seat.stride;
    for (int v = first; v < team; v += stride)
      move_particles(p, layout_.shares[static_cast<std::size_t>(v)],
                     layout_.shares[static_cast<std::size_t>(v) + 1], motion);
  }
}

void Simulation::gather_forces() {
  Particles& p = packing_.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  // Fixed-size arithmetic only: nothing in this region can throw (regions that can:
  // core/parallel_errors.hpp).
#pragma omp parallel for schedule(static) if (go_parallel(p.size()))
  for (std::int64_t k = 0; k < n; ++k) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    std::uint32_t contacts = 0;
    std::size_t last = 0;
    for (std::uint32_t s = incidence_.start[k]; s < incidence_.start[k + 1]; ++s) {
      const std::int32_t e = incidence_.entries[s];
      add_pair_term(e, pair_force_, pair_torque_i_, pair_torque_j_, f, t);
      const auto c = static_cast<std::size_t>((e > 0 ? e : -e) - 1);
      if (pair_force_[c] != Vec3::Zero()) ++contacts, last = c; // the contacts as pair_range() notes them
    }
    p.force[k] = f;
    p.torque[k] = t;
    contact_count_[k] = contacts;
    if (contacts > 0) contact_normal_force_[k] = pair_force_[last] - state_.shear_force[last];
  }
}

// Sphere-wall forces (dem/walls.hpp), added to the particles in contact order (deterministic).
WallTotals Simulation::wall_forces() {
  Particles& p = packing_.particles;
  const WallTotals w = wall_contact_forces(p, packing_.cell, law_, dt_, state_.wall_contacts,
                                           state_.wall_shear_force, wall_force_, wall_torque_);
  for (std::size_t c = 0; c < state_.wall_contacts.size(); ++c) {
    const std::uint32_t i = state_.wall_contacts[c].particle;
    p.force[i] += wall_force_[c];
    p.torque[i] += wall_torque_[c];
  }
  return w;
}

Vec3 Simulation::controlled_stress() const {
  return packing_.cell.periodic() ? Vec3(stats_.stress.diagonal()) : stats_.boundary_stress;
}

double Simulation::controlled_mean_stress() const {
  return packing_.cell.periodic() ? mean_stress(stats_.stress) : stats_.boundary_stress.mean();
}

void Simulation::servo_update(const Totals& t, const WallTotals& w) {
  // Walls: the same law on the boundary stress, with the wall contacts' affine stiffness added.
  growth_ = servo_increment(servo_, controlled_stress(), controlled_mean_stress(),
                            t.axial_stiffness + w.axial_stiffness, t.iso_stiffness + w.iso_stiffness,
                            packing_.cell.volume());
  if (servo_.mode == ServoMode::cell && packing_.cell.periodic())
    packing_.cell.set_strain_rate(growth_ / dt_);
}

// Walls, cell servo: each pair of opposite walls moves symmetrically by the strain increment of its axis.
void Simulation::move_walls() {
  const PeriodicCell& cell = packing_.cell;
  const Vec3 change = growth_.cwiseProduct(cell.lengths());
  packing_.cell.set_box(cell.origin() - 0.5 * change, cell.lengths() + change);
}

void Simulation::integrate(bool kinetic_energy) {
  Particles& p = packing_.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  const Motion motion = motion_of(*this);
  const double* mass = motion.mass;
  const double* inertia = motion.inertia;
  // Fixed-size arithmetic only: nothing in this region can throw.
#pragma omp parallel for schedule(static) if (go_parallel(p.size()))
  for (std::int64_t i = 0; i < n; ++i)
    move_particle(p, static_cast<std::size_t>(i), motion);
  if (!kinetic_energy) return;
  // Physical (reported) kinetic energy: the true masses.
  stats_.kinetic_energy = deterministic_sum(p.size(), 0.0, [&](std::size_t i, double& e) {
    e += 0.5 * (p.mass[i] * p.velocity[i].squaredNorm() + p.inertia[i] * p.angular_velocity[i].squaredNorm());
  });
  stats_.inertial_kinetic_energy = !params_.density_scaling
                                       ? stats_.kinetic_energy
                                       : deterministic_sum(p.size(), 0.0, [&](std::size_t i, double& e) {
                                           e += 0.5 * (mass[i] * p.velocity[i].squaredNorm() +
                                                       inertia[i] * p.angular_velocity[i].squaredNorm());
                                         });
}

Simulation::Diagnostics Simulation::lean_diagnostics() const {
  return servo_.mode == ServoMode::none ? Diagnostics::dynamics : Diagnostics::servo;
}

// Mean |net force| on the free particles over the mean interaction force: contacts (sphere-sphere and
// sphere-wall) and the extra pair forces (capillary bridges) together.
void Simulation::unbalanced_force(const Totals& t, const WallTotals& w) {
  const Particles& p = packing_.particles;
  double free = 0.0;
  const double net = deterministic_sum(p.size(), 0.0, [&](std::size_t i, double& s) {
    if (!p.fixed[i]) s += p.force[i].norm();
  });
  for (auto f : p.fixed)
    free += f ? 0.0 : 1.0;
  const double count = t.contacts + w.contacts + (extra_ ? static_cast<double>(extra_->force_count()) : 0.0);
  const double mean_contact =
      count > 0.0 ? (t.force_sum + w.force_sum + (extra_ ? extra_->force_magnitude_sum() : 0.0)) / count
                  : 0.0;
  stats_.unbalanced_force = net == 0.0 ? 0.0 // nothing pulls anywhere: balanced (e.g. a symmetric lattice)
                            : mean_contact > 0.0 && free > 0.0 ? (net / free) / mean_contact
                                                               : std::numeric_limits<double>::infinity();
}

void Simulation::step() {
  step(Diagnostics::full);
}

void Simulation::step(Diagnostics level) {
  const bool paused = team_pause_ > 0; // this step on one thread: it counts down the pause
  const bool walls = !packing_.cell.periodic();
  // Lean steps move the particles in their pair loop's region unless walls or extra forces add to the forces
  // first (then integrate_lean() after them).
  const bool moved = level != Diagnostics::full && !walls && !extra_;
  Totals t;
  switch (level) {
  case Diagnostics::dynamics:
    t = lean_forces<Diagnostics::dynamics>(moved);
    break;
  case Diagnostics::servo:
    t = lean_forces<Diagnostics::servo>(moved);
    break;
  case Diagnostics::full: // the contacts noted per particle (decoupled_axis() reads them)
    if (pair_list_stale(packing_.particles, packing_.cell, state_, skin_, list_range()))
      rebuild();
    else if (contact_candidates_stale(packing_.particles, packing_.cell, candidates_))
      renew_candidates();
    if (lean_team() == 1) {
      t = ordered_contact_forces();
    } else {
      t = stored_contact_forces();
      gather_forces();
    }
    break;
  }
  const WallTotals w = walls ? wall_forces() : WallTotals{};
  StressAccumulator extra_stress;
  if (extra_)
    extra_->add(ForceContext{packing_.cell, state_.pairs, time_, dt_}, packing_.particles, extra_stress);
  const double V = packing_.cell.volume();
  if (level != Diagnostics::dynamics) {
    stats_.contact_stress = t.stress_sum / V;
    stats_.stress = (t.stress_sum + extra_stress.sum) / V;
  }
  if (walls) {
    stats_.boundary_stress = boundary_stress(w, packing_.cell);
    stats_.wall_force = w.normal_force;
    stats_.wall_stress = w.stress_sum / V;
    stats_.wall_contacts = static_cast<std::size_t>(w.contacts);
  }
  if (level == Diagnostics::full) {
    stats_.elastic_energy = t.elastic_energy + w.elastic_energy;
    stats_.contacts = static_cast<std::size_t>(t.contacts);
    unbalanced_force(t, w);
  }
  servo_update(t, w);
  if (level == Diagnostics::full)
    integrate(true);
  else if (!moved)
    integrate_lean();
  if (servo_.mode == ServoMode::cell) {
    if (walls)
      move_walls();
    else
      packing_.cell.deform(dt_, packing_.particles);
  }
  if (servo_.mode == ServoMode::radius && growth_.x() != 0.0) {
    Particles& pm = packing_.particles;
    for (std::size_t i = 0; i < pm.size(); ++i)
      pm.set_radius(i, pm.radius[i] * (1.0 + growth_.x()));
    refresh_timestep();
  }
  time_ += dt_;
  ++steps_;
  if (paused) --team_pause_;
}

void Simulation::scale_geometry(double s) {
  require_positive("geometry scale factor", s);
  Particles& p = packing_.particles;
  packing_.cell.set_lengths(s * packing_.cell.lengths(), p); // positions scaled with the cell
  // Similarity: time scales as s (dt ~ r sqrt(rho/E)), so velocities are unchanged and rates scale as 1/s.
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.set_radius(i, s * p.radius[i]);
    p.angular_velocity[i] /= s;
  }
  packing_.cell.set_strain_rate(packing_.cell.strain_rate() / s);
  for (auto& f : state_.shear_force)
    f *= s * s;
  for (auto& f : state_.wall_shear_force)
    f *= s * s;
  state_.reference_origin *= s;
  for (auto& x : state_.reference_position)
    x *= s;
  for (auto& r : state_.reference_radius)
    r *= s;
  state_.reference_lengths *= s;
  state_.range *= s;
  skin_ *= s;
  refresh_timestep();
  rebuild();
}

void Simulation::run(std::int64_t steps) {
  if (steps <= 0) return;
  lean_steps(steps - 1);
  step(Diagnostics::full);
}

Vec3 Simulation::decoupled_axis(std::size_t i) const {
  const Particles& p = packing_.particles;
  const Vec3 coupled = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  if (p.fixed[i]) return coupled;
  // Contacts of the last full step: the pairs' (pair_range, gather_forces) and then the walls' (wall_force_
  // not zero: overlap > 0), their count and the normal force f - f_s of the last.
  std::uint32_t contacts = contact_count_[i];
  Vec3 normal_force = contact_normal_force_[i];
  const std::vector<WallContact>& wc = state_.wall_contacts; // sorted by particle
  const auto first = std::lower_bound(wc.begin(), wc.end(), WallContact{static_cast<std::uint32_t>(i), 0});
  for (auto it = first; it != wc.end() && it->particle == i; ++it) {
    const auto c = static_cast<std::size_t>(it - wc.begin());
    if (wall_force_[c] == Vec3::Zero()) continue;
    ++contacts;
    normal_force = wall_force_[c] - state_.wall_shear_force[c];
  }
  const Vec3& t = p.torque[i];
  if (contacts == 0 && t == Vec3::Zero()) return Vec3::Zero();
  if (contacts != 1) return coupled;
  // One contact: its torque is normal to n up to round-off (1e-12 of |t| allows it; a torque of the extra
  // forces along n would not be, and the spin is then counted).
  const Vec3 normal = normal_force.normalized();
  return std::abs(t.dot(normal)) <= 1e-12 * t.norm() ? normal : coupled;
}

namespace {
// The decoupled part of a spin omega about `axis` (decoupled_axis): all, none (NaN) or the component.
Vec3 decoupled_spin(const Vec3& omega, const Vec3& axis) {
  if (std::isnan(axis.x())) return Vec3::Zero();
  if (axis == Vec3::Zero()) return omega;
  return omega.dot(axis) * axis;
}
} // namespace

double Simulation::decoupled_spin_energy() const {
  const Particles& p = packing_.particles;
  return deterministic_sum(p.size(), 0.0, [&](std::size_t i, double& e) {
    e += 0.5 * p.inertia[i] * decoupled_spin(p.angular_velocity[i], decoupled_axis(i)).squaredNorm();
  });
}

double Simulation::kinetic_energy(KineticMeasure m) const {
  if (m == KineticMeasure::all) return stats_.kinetic_energy;
  const Particles& p = packing_.particles;
  return deterministic_sum(p.size(), 0.0, [&](std::size_t i, double& e) { // as integrate(), less that spin
    const Vec3 coupled = p.angular_velocity[i] - decoupled_spin(p.angular_velocity[i], decoupled_axis(i));
    e += 0.5 * (p.mass[i] * p.velocity[i].squaredNorm() + p.inertia[i] * coupled.squaredNorm());
  });
}

bool Simulation::at_equilibrium(const EquilibriumCriterion& c) const {
  if (stats_.unbalanced_force > c.unbalanced_force) return false;
  // The true-mass kinetic energy (StepStats::kinetic_energy), also with density scaling: see there.
  if (stats_.elastic_energy > 0.0 &&
      kinetic_energy(c.kinetic_measure) > c.kinetic_ratio * stats_.elastic_energy)
    return false;
  const Vec3 stress = controlled_stress();
  if (servo_.mode == ServoMode::cell) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(stress[k] - servo_.target) > c.stress_tolerance * servo_.target) return false;
  } else if (servo_.mode == ServoMode::radius) {
    if (std::abs(controlled_mean_stress() - servo_.target) > c.stress_tolerance * servo_.target) return false;
  }
  return true;
}

RelaxResult Simulation::relax(const EquilibriumCriterion& c, std::int64_t max_steps,
                              const RelaxResult& done) {
  c.validate();
  require_input(done.steps >= 0 && done.steps % c.check_every == 0 && done.steps <= max_steps,
                "relaxation steps done", static_cast<double>(done.steps),
                "a multiple of check_every, at most max_steps (a checkpoint's)");
  RelaxResult r;
  r.steps = done.steps;
  r.min_unbalanced_force = done.min_unbalanced_force;
  bool checked = done.steps > 0;
  while (r.steps < max_steps) {
    // The criterion and the result read the stats of the checks and of the last step only: lean steps up
    // to the next of them.
    const std::int64_t full = std::min(max_steps, (r.steps / c.check_every + 1) * c.check_every);
    lean_steps(full - 1 - r.steps);
    step(Diagnostics::full);
    r.steps = full;
    if (r.steps % c.check_every != 0) continue;
    r.min_unbalanced_force =
        checked ? std::min(r.min_unbalanced_force, stats_.unbalanced_force) : stats_.unbalanced_force;
    checked = true;
    if (relax_observer_) relax_observer_(relax_progress(*this, c, r.steps, max_steps));
    if (at_equilibrium(c)) {
      r.converged = true;
      break;
    }
    if (relax_checkpoint_) relax_checkpoint_(r);
  }
  r.unbalanced_force = stats_.unbalanced_force;
  r.kinetic_ratio =
      stats_.elastic_energy > 0.0 ? kinetic_energy(c.kinetic_measure) / stats_.elastic_energy : 0.0;
  if (!checked) r.min_unbalanced_force = r.unbalanced_force;
  return r;
}

void Simulation::restore(Packing packing, const PairState& state, double time, double dt, std::int64_t steps,
                         std::int64_t rebuilds) {
  const std::size_t n = packing.particles.size();
  require_input(state.reference_position.size() == n && state.reference_radius.size() == n &&
                    state.shear_force.size() == state.pairs.size(),
                "restart state size", static_cast<double>(state.reference_position.size()),
                "must match the particles and pairs of the snapshot");
  for (const Pair& pr : state.pairs)
    require_input(pr.i < n && pr.j < n, "restart pair index", static_cast<double>(std::max(pr.i, pr.j)),
                  "must be below the number of particles");
  require_input(state.wall_shear_force.size() == state.wall_contacts.size() &&
                    (packing.cell.periodic() ? state.wall_contacts.empty() : true),
                "restart wall contacts", static_cast<double>(state.wall_contacts.size()),
                "must match their shear forces (and be none in a periodic cell)");
  for (const WallContact& wc : state.wall_contacts)
    require_input(wc.particle < n && wc.wall < wall_count, "restart wall contact particle",
                  static_cast<double>(wc.particle), "must be below the number of particles (wall below 6)");
  packing_ = std::move(packing);
  state_ = state;
  order_restored_state();
  build_incidence();
  select_candidates();
  refresh_inertia(); // density scaling: the inertial masses of the restored radii (dt as saved)
  time_ = time;
  dt_ = dt;
  steps_ = steps;
  rebuilds_ = rebuilds;
}

} // namespace wetdem::dem
