// Resident memory per particle, per candidate pair and per bridge, measured against the storage the code
// keeps (README "Benchmarks", "Memory"). Simple cubic lattices of n^3 spheres (d = 0.2 mm) go through
//   fixed skeleton (the path of capillary::run_suction_test, suction_test.cpp): the particles, the candidate
//     pairs, the bridge network at one suction through a kept capillary::NetworkBuilder (built twice);
//   relaxed skeleton: a dem::Simulation (its Verlet state), then capillary::CapillaryPairForces attached and
//     stepped (the DEM hook: the builder with the rupture filter, one bridge::PairMemo per candidate if the
//     law keeps pair memos, as the table law does).
// Each stage prints the growth of the resident set (/proc/self/statm) and the peak above the stage's start
// (VmHWM, reset through /proc/self/clear_refs), both in bytes per item, next to the bytes the code's arrays
// account for (sizeof of the stored types times their counts, below; resident: the network's room for a
// candidate without a bridge is partly never written, see unwritten_room_bytes). Two search ranges per size:
// `narrow` (the rupture range: on the lattice every candidate is one of the 3 n^3 contacts, all bridged) and
// `wide` (0.9 r more: 9 n^3 candidates, the 6 n^3 edge diagonals past rupture), so a candidate's bytes
// separate from a bridge's; slopes between the two largest sizes remove the fixed overheads.
//   bench_memory [n ...]                       default 20 50 100; the wide range only for n <= 50
// Law: the table of WETDEM_BRIDGE_TABLE if set (its resident size printed), else the toroidal law (memory
// does not depend on the law, except for the table itself). Large blocks are mmap'ed (mallopt below) so a
// freed stage returns its pages and every stage starts from the same baseline.
#include "bridge/table.hpp"
#include "capillary/capillary_forces.hpp"
#include "capillary/network_builder.hpp"
#include "capillary/suction_test.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/packing_lattice.hpp"
#include "dem/simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <malloc.h>
#include <memory>
#include <omp.h>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

using namespace wetdem;

namespace {
constexpr double radius = 1e-4;   // m (d = 0.2 mm)
constexpr double suction = 2.0e3; // Pa: pendular (critical suction of the lattice 515 Pa)
constexpr double wide_extra = 0.9 * radius;

double resident_bytes() {
  std::ifstream in("/proc/self/statm");
  double size = 0, resident = 0;
  in >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

double peak_bytes() { // VmHWM
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key)
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return 1024.0 * kb;
    }
  return 0.0;
}

double process_peak = 0.0; // the largest VmHWM seen before any reset

void reset_peak() {
  process_peak = std::max(process_peak, peak_bytes());
  std::ofstream("/proc/self/clear_refs") << "5";
}

// One stage: resident growth and peak above the start.
struct Probe {
  double start = resident_bytes();
  Probe() { reset_peak(); }
  double grown() const { return resident_bytes() - start; }
  double peak() const { return peak_bytes() - start; }
};

// ---- The bytes the arrays account for (sizeof of the stored types, so they follow the code). ----
using V3 = Eigen::Vector3d;
constexpr double particle_bytes =
    5 * sizeof(V3) + 3 * sizeof(double) + sizeof(std::uint8_t);  // dem::Particles
constexpr double candidate_bytes = 2 * sizeof(int) + sizeof(V3); // CandidatePairs
// NetworkBuilder per candidate: the network's room for every candidate (BridgeEnds i, j, normal, angle_i,
// angle_j; branch, pendular_volume, pendular_force); its queries and the law's answers are held a block at a
// time (capillary::detail::QueryBlock, one per thread: a fixed size).
constexpr double builder_candidate_bytes = 2 * sizeof(int) + 2 * sizeof(V3) + 4 * sizeof(double);
// Of that room the normal and branch (Eigen vectors, not initialised) are written only where a bridge is
// compacted: a candidate without a bridge leaves them untouched, never resident.
constexpr double unwritten_room_bytes = 2 * sizeof(V3);
// With the rupture filter: memo_ if the law keeps pair memos (each holds its pair's rupture gap), else
// rupture_ri_, rupture_rj_, rupture_.
double filter_candidate_bytes(const bridge::BridgeLaw& law) {
  return law.pair_memo_values() > 0 ? sizeof(bridge::PairMemo) : 3 * sizeof(double);
}
// Per bridge: force, fusion; BridgeIncidence end (2 ends; no slots for a counting rule), i_, j_;
// FusionCounter per end: overlaps and its lane groups' position (LaneGroups::end; no pads on the lattice,
// where every particle has 6 ends) (the test angles, cosines and sines are per-thread scratch of one group).
// build() adds added_volume and air.added_volume.
constexpr double bridge_bytes = sizeof(double) + sizeof(int) + 2 * sizeof(std::uint32_t) + 2 * sizeof(int) +
                                2 * sizeof(int) + 2 * sizeof(std::uint32_t);
constexpr double swcc_bridge_bytes = bridge_bytes + 2 * sizeof(double);
// Per particle: BridgeIncidence offset; LaneGroups particle, and per group of 16 its begin, exact and the
// pads of its 6 slots (the lattice).
constexpr double builder_particle_bytes =
    2 * sizeof(std::uint32_t) +
    (sizeof(std::uint32_t) + sizeof(std::uint16_t) + 6 * sizeof(std::uint16_t)) / 16.0;
// dem::Simulation: PairState reference_position, reference_radius; ContactCandidates reference_position,
// reference_radius (their pair indices: contact_candidate_bytes); incidence_.start, first_pair_; the contacts
// the full steps note (contact_count_ uint32, contact_normal_force_). With a spatial order also ids_, slots_
// (memory slot <-> original id: dem_order_bytes; none here).
constexpr double dem_particle_bytes =
    2 * (sizeof(V3) + sizeof(double)) + 2 * sizeof(std::uint32_t) + sizeof(std::uint32_t) + sizeof(V3);
constexpr double dem_order_bytes = 2 * sizeof(std::uint32_t);
constexpr double contact_candidate_bytes = sizeof(std::uint32_t); // per pair the contact kernel computes
// Per Verlet pair: Pair, shear_force; incidence_ (2 ends). Steps on several threads also keep every pair's
// force and torques (pair_force_, pair_torque_i_, pair_torque_j_: dem_threads_pair_bytes).
constexpr double dem_pair_bytes =
    sizeof(dem::Pair) + sizeof(V3) + 2 * sizeof(decltype(dem::Incidence::entries)::value_type);
constexpr double dem_threads_pair_bytes = 3 * sizeof(V3);
// What the first step adds per Verlet pair: the stored terms if it runs on several threads.
double dem_step_pair_bytes(std::size_t particles) {
  return omp_get_max_threads() > 1 && dem::go_parallel(particles) ? dem_threads_pair_bytes : 0.0;
}
// CapillaryPairForces per Verlet pair: the filtered builder (it reads the DEM's pair list, no copy).
double hook_pair_bytes(const bridge::BridgeLaw& law) {
  return builder_candidate_bytes + filter_candidate_bytes(law);
}

struct Row {
  const char* stage;
  double items, grown, peak, accounted; // items: the count the bytes are per
  const char* per;
};

void print(int n, const char* range, const Row& r) {
  std::printf("%4d^3 %-6s %-34s %10.0f %-9s %9.1f %9.1f %9.1f\n", n, range, r.stage, r.items, r.per,
              r.grown / r.items, r.peak / r.items, r.accounted);
}

// The measured figures of one lattice size and range, kept for the slopes.
struct Sample {
  double particles = 0, candidates = 0, bridges = 0, verlet = 0, contact_candidates = 0, hook_bridges = 0;
  double particles_grown = 0, candidates_grown = 0, network_grown = 0, network_peak = 0, sim_grown = 0,
         dem_grown = 0, hook_grown = 0, hook_peak = 0;
};

// The bytes a bridge should cost by the accounting above: per candidate (or Verlet pair) and per bridge, the
// builder's per-particle share, less the room of the candidates that hold no bridge (never written).
double accounted_per_bridge(double per_candidate_bytes, double candidates, double per_bridge_bytes,
                            double bridges, double particles) {
  return (per_candidate_bytes * candidates + per_bridge_bytes * bridges + builder_particle_bytes * particles -
          unwritten_room_bytes * (candidates - bridges)) /
         bridges;
}

void fixed_skeleton(int n, double extra, const char* name, const bridge::BridgeLaw& law, Sample& out) {
  capillary::CapillarySettings s;
  s.variant = capillary::FusionVariant::paper;
  const double range = capillary::bridge_search_range(law, radius, suction, s) + extra;
  std::optional<dem::Packing> packing;
  {
    Probe p;
    packing = dem::simple_cubic_lattice(n, radius);
    out.particles = static_cast<double>(packing->particles.size());
    out.particles_grown = p.grown();
    print(n, name, {"particles", out.particles, p.grown(), p.peak(), particle_bytes, "particle"});
  }
  std::optional<capillary::CandidatePairs> pairs;
  {
    Probe p;
    pairs = capillary::candidate_pairs(*packing, range, s.contact_tolerance);
    out.candidates = static_cast<double>(pairs->size());
    out.candidates_grown = p.grown();
    print(n, name, {"candidate pairs", out.candidates, p.grown(), p.peak(), candidate_bytes, "candidate"});
  }
  const double pore = packing->cell.volume() - packing->particles.solid_volume();
  capillary::NetworkBuilder builder;
  capillary::BridgeNetwork net;
  Probe p;
  builder.build(law, packing->particles.radius, *pairs, suction, s, 8.0, pore, net);
  out.bridges = static_cast<double>(net.size());
  out.network_grown = p.grown();
  out.network_peak = p.peak();
  const double accounted = accounted_per_bridge(builder_candidate_bytes, out.candidates, swcc_bridge_bytes,
                                                out.bridges, out.particles);
  print(n, name, {"network (builder), 1st build", out.bridges, p.grown(), p.peak(), accounted, "bridge"});
  Probe again;
  builder.build(law, packing->particles.radius, *pairs, suction, s, 8.0, pore, net);
  print(n, name, {"network, 2nd build (growth)", out.bridges, again.grown(), again.peak(), 0.0, "bridge"});
}

void relaxed_skeleton(int n, double skin, const char* name, const bridge::BridgeLaw& law, Sample& out) {
  capillary::CapillarySettings s;
  s.variant = capillary::FusionVariant::reduce;
  dem::IntegrationParams params;
  params.skin = skin;
  std::optional<dem::Simulation> sim;
  {
    Probe p;
    sim.emplace(dem::simple_cubic_lattice(n, radius), dem::ContactLaw{}, params);
    out.particles = static_cast<double>(sim->particles().size());
    out.verlet = static_cast<double>(sim->pair_state().pairs.size());
    out.contact_candidates = static_cast<double>(sim->contact_candidates().size());
    out.sim_grown = p.grown();
    const double accounted =
        (particle_bytes + dem_particle_bytes + (sim->reordered() ? dem_order_bytes : 0.0)) +
        dem_pair_bytes * out.verlet / out.particles +
        contact_candidate_bytes * out.contact_candidates / out.particles;
    print(n, name,
          {"dem::Simulation (skin list)", out.particles, p.grown(), p.peak(), accounted, "particle"});
  }
  {
    Probe p;
    sim->step();
    out.dem_grown = p.grown();
    print(n, name,
          {"DEM step, no bridges (growth)", out.verlet, p.grown(), p.peak(),
           dem_step_pair_bytes(sim->particles().size()), "pair"});
  }
  capillary::CapillaryPairForces bridges(law, s, suction, radius);
  Probe p;
  sim->set_extra_forces(&bridges);
  for (int k = 0; k < 3; ++k)
    sim->step();
  if (sim->pair_state().pairs.size() != static_cast<std::size_t>(out.verlet))
    std::printf("       (the bridges' range rebuilt the Verlet list: %zu pairs)\n",
                sim->pair_state().pairs.size());
  out.verlet = static_cast<double>(sim->pair_state().pairs.size());
  out.hook_bridges = static_cast<double>(bridges.last_network().size());
  out.hook_grown = p.grown();
  out.hook_peak = p.peak();
  const double accounted =
      accounted_per_bridge(hook_pair_bytes(law), out.verlet, bridge_bytes, out.hook_bridges, out.particles);
  print(n, name,
        {"CapillaryPairForces, 3 steps", out.hook_bridges, p.grown(), p.peak(), accounted, "bridge"});
}

void slope(const char* what, double dy, double dx, double accounted) {
  std::printf("  %-58s %9.1f %9.1f\n", what, dy / dx, accounted);
}

// Slopes between two sizes (b larger): fixed overheads cancel. Narrow: every candidate a bridge.
void print_slopes(const bridge::BridgeLaw& law, const Sample& a, const Sample& b, const Sample* wa,
                  const Sample* wb) {
  std::printf("\nslopes between %.0f and %.0f spheres (bytes per item)          measured accounted\n",
              a.particles, b.particles);
  const double dn = b.particles - a.particles;
  slope("fixed: particles, per particle", b.particles_grown - a.particles_grown, dn, particle_bytes);
  slope("fixed: candidate pairs, per candidate", b.candidates_grown - a.candidates_grown,
        b.candidates - a.candidates, candidate_bytes);
  const double net_pb = builder_candidate_bytes + swcc_bridge_bytes;
  slope("fixed: network, per bridge (= candidate, narrow)", b.network_grown - a.network_grown,
        b.bridges - a.bridges, net_pb + builder_particle_bytes * dn / (b.bridges - a.bridges));
  slope("fixed: network peak, per bridge", b.network_peak - a.network_peak, b.bridges - a.bridges,
        net_pb + builder_particle_bytes * dn / (b.bridges - a.bridges));
  slope("relaxed: dem::Simulation, per particle (incl. its list)", b.sim_grown - a.sim_grown, dn,
        particle_bytes + dem_particle_bytes + dem_pair_bytes * (b.verlet - a.verlet) / dn +
            contact_candidate_bytes * (b.contact_candidates - a.contact_candidates) / dn);
  slope("relaxed: CapillaryPairForces, per bridge (= pair, narrow)", b.hook_grown - a.hook_grown,
        b.hook_bridges - a.hook_bridges,
        hook_pair_bytes(law) + bridge_bytes +
            builder_particle_bytes * dn / (b.hook_bridges - a.hook_bridges));
  slope("relaxed: CapillaryPairForces peak, per bridge", b.hook_peak - a.hook_peak,
        b.hook_bridges - a.hook_bridges,
        hook_pair_bytes(law) + bridge_bytes +
            builder_particle_bytes * dn / (b.hook_bridges - a.hook_bridges));
  for (const auto& [narrow, wide] : {std::pair{&a, wa}, std::pair{&b, wb}}) {
    if (!wide) continue;
    std::printf("wide against narrow at %.0f spheres (the 6 n^3 candidates past rupture):\n",
                narrow->particles);
    slope("fixed: candidate pairs, per extra candidate", wide->candidates_grown - narrow->candidates_grown,
          wide->candidates - narrow->candidates, candidate_bytes);
    slope("fixed: network, per extra candidate", wide->network_grown - narrow->network_grown,
          wide->candidates - narrow->candidates, builder_candidate_bytes - unwritten_room_bytes);
    const double dsim = wide->sim_grown - narrow->sim_grown, dp = wide->verlet - narrow->verlet;
    slope("relaxed: dem::Simulation, per extra Verlet pair", dsim, dp,
          dem_pair_bytes +
              contact_candidate_bytes * (wide->contact_candidates - narrow->contact_candidates) / dp);
    slope("relaxed: CapillaryPairForces, per extra Verlet pair", wide->hook_grown - narrow->hook_grown, dp,
          hook_pair_bytes(law) - unwritten_room_bytes);
  }
}

std::unique_ptr<bridge::BridgeLaw> make_law() {
  const char* file = std::getenv("WETDEM_BRIDGE_TABLE");
  if (!file) {
    std::printf("law: toroidal (set WETDEM_BRIDGE_TABLE=FILE for the table law)\n");
    return bridge::make_bridge_law("toroidal");
  }
  Probe p;
  auto law = std::make_unique<bridge::TableLaw>(bridge::read_bridge_table(file));
  const bridge::BridgeTable& t = law->table();
  const double doubles = static_cast<double>(t.nodes.size() + t.ln_rupture.size() + t.rupture.size());
  std::printf("law: table %s: %.0f doubles (%.1f MB: nodes %zu, rupture grid 2 x %zu); resident growth "
              "%.1f MB, peak %.1f MB\n",
              file, doubles, 8e-6 * doubles, t.nodes.size(), t.rupture.size(), 1e-6 * p.grown(),
              1e-6 * p.peak());
  return law;
}
} // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 1 << 16); // fixed threshold: large blocks mmap'ed, freed pages returned
  std::vector<int> sizes;
  for (int k = 1; k < argc; ++k)
    sizes.push_back(std::atoi(argv[k]));
  if (sizes.empty()) sizes = {20, 50, 100};
  const auto law = make_law();
  std::printf("accounted: particle %.0f B, DEM per particle %.0f B, Verlet pair %.0f B; candidate %.0f B, "
              "builder per candidate %.0f B (+%.0f B with the rupture filter and this law; PairMemo %zu B), "
              "per bridge "
              "%.0f B (SWCC %.0f B)\n",
              particle_bytes, dem_particle_bytes, dem_pair_bytes, candidate_bytes, builder_candidate_bytes,
              filter_candidate_bytes(*law), sizeof(bridge::PairMemo), bridge_bytes, swcc_bridge_bytes);
  std::printf(
      "  n    range  stage                                   items per        grown      peak accounted"
      "  (bytes per item)\n");
  std::vector<Sample> narrow(sizes.size());
  std::vector<std::optional<Sample>> wide(sizes.size());
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    fixed_skeleton(sizes[k], 0.0, "narrow", *law, narrow[k]);
    relaxed_skeleton(sizes[k], 0.0, "narrow", *law, narrow[k]);
    if (sizes[k] <= 50) {
      wide[k].emplace();
      fixed_skeleton(sizes[k], wide_extra, "wide", *law, *wide[k]);
      relaxed_skeleton(sizes[k], wide_extra, "wide", *law, *wide[k]);
    }
  }
  if (sizes.size() >= 2) {
    const std::size_t a = sizes.size() - 2, b = sizes.size() - 1;
    print_slopes(*law, narrow[a], narrow[b], wide[a] ? &*wide[a] : nullptr, wide[b] ? &*wide[b] : nullptr);
  }
  std::printf("maximum resident set of the process: %.1f MB\n", 1e-6 * std::max(process_peak, peak_bytes()));
  return 0;
}
