// The network builder's kept storage, its rupture filter, the fusion counter's kept incidence and the
// parallel force sums: each is checked against the plain computation it replaces (fresh builds, an unfiltered
// build, fusion_numbers(), the serial force loop). Tolerance: none (bitwise), since each replacement performs
// the same floating-point operations in the same order; the thread-count checks lower the DEM's parallel
// threshold so that 2 threads really split the work.
#include "../bridge/test_util.hpp" // small_table
#include "bridge/law.hpp"
#include "bridge/table.hpp"
#include "capillary/capillary_forces.hpp"
#include "capillary/network_builder.hpp"
#include "capillary/suction_test.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/psd.hpp"
#include "small_random_packing.hpp"

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <memory>
#include <omp.h>
#include <random>

using namespace wetdem;
using namespace wetdem::capillary;

namespace {
dem::Packing loose_packing() {
  return test::small_random_packing();
}

// Forwards to a law and counts the answers past rupture (exists = false) it was asked for.
class CountingLaw final : public bridge::BridgeLaw {
public:
  explicit CountingLaw(const bridge::BridgeLaw& law) : law_(law) {}
  std::string_view name() const override { return law_.name(); }
  bridge::BridgeState evaluate(const bridge::BridgeQuery& q) const override {
    const bridge::BridgeState b = law_.evaluate(q);
    if (!b.exists) ++past_rupture;
    return b;
  }
  double rupture_gap(double r1, double r2, double su, double angle, double gamma) const override {
    return law_.rupture_gap(r1, r2, su, angle, gamma);
  }
  mutable std::atomic<long> past_rupture{0};

private:
  const bridge::BridgeLaw& law_;
};

struct Threads { // runs with n threads and every loop parallel (the hook too); restores the defaults
  explicit Threads(int n) {
    omp_set_num_threads(n);
    dem::parallel_min_items() = 0;
    HookThreads::policy() = HookThreads::Policy::all;
  }
  ~Threads() {
    omp_set_num_threads(omp_get_num_procs());
    dem::parallel_min_items() = 4096;
    HookThreads::policy() = HookThreads::Policy::faster;
  }
};

void require_same(const BridgeNetwork& a, const BridgeNetwork& b) {
  REQUIRE(a.size() == b.size());
  CHECK(a.ends.i == b.ends.i);
  CHECK(a.ends.j == b.ends.j);
  CHECK(a.ends.normal == b.ends.normal);
  CHECK(a.ends.angle_i == b.ends.angle_i);
  CHECK(a.ends.angle_j == b.ends.angle_j);
  CHECK(a.branch == b.branch);
  CHECK(a.pendular_volume == b.pendular_volume);
  CHECK(a.pendular_force == b.pendular_force);
  CHECK(a.force == b.force);
  CHECK(a.fusion == b.fusion);
  CHECK(a.added_volume == b.added_volume);
  CHECK(a.air.added_volume == b.air.added_volume);
  CHECK(a.air.flooded_fraction == b.air.flooded_fraction);
  CHECK(a.air.pendular_water == b.air.pendular_water);
  CHECK(a.air.remaining_air == b.air.remaining_air);
  CHECK(a.air.overfilled == b.air.overfilled);
}

// A network with what a DEM step reads (the hook's: NetworkContent::forces) against a full one: no pendular
// volumes and forces, the rest bitwise.
void require_same_forces(const BridgeNetwork& a, const BridgeNetwork& b) {
  CHECK(a.pendular_volume.empty());
  CHECK(a.pendular_force.empty());
  BridgeNetwork without = b;
  without.pendular_volume.clear();
  without.pendular_force.clear();
  require_same(a, without);
}

struct LawCase {
  const char* name;
  std::unique_ptr<bridge::BridgeLaw> law;
  double contact_angle;
};

std::vector<LawCase> laws() {
  std::vector<LawCase> v;
  v.push_back({"toroidal", bridge::make_bridge_law("toroidal"), 0.0});
  v.push_back({"table", std::make_unique<bridge::TableLaw>(bridge::test::small_table(0.1)), 0.3});
  return v;
}
} // namespace

TEST_CASE("a reused builder gives the networks of fresh builds, filtered or not, on 1, 2 and 3 threads",
          "[capillary][builder]") {
  // Reference: build_bridge_network() on one thread, fresh for every suction; the builders are kept across
  // the suctions of a drying path and back (bridges appear, rupture and reappear).
  const dem::Packing p = loose_packing();
  const double pore = p.cell.volume() - p.particles.solid_volume();
  for (const LawCase& lc : laws()) {
    CAPTURE(lc.name);
    CapillarySettings s;
    s.variant = FusionVariant::paper;
    s.contact_angle = lc.contact_angle;
    const std::vector<double> suctions{500.0, 2000.0, 8000.0, 30000.0, 500.0};
    const double range = bridge_search_range(*lc.law, p.particles.max_radius(), suctions.front(), s);
    const CandidatePairs pairs = candidate_pairs(p, range, s.contact_tolerance);
    std::vector<BridgeNetwork> fresh, fresh_forces;
    {
      Threads one(1);
      for (double su : suctions) {
        fresh.push_back(build_bridge_network(*lc.law, p.particles.radius, pairs, su, s, 8.0, pore));
        fresh_forces.push_back(build_bridge_forces(*lc.law, p.particles.radius, pairs, su, s));
      }
    }
    for (int threads : {1, 2, 3}) // 3: the builder's compaction moves the shares one after the other
      for (bool filter : {false, true}) {
        CAPTURE(threads, filter);
        Threads t(threads);
        NetworkBuilder builder(filter);
        BridgeNetwork net;
        for (std::size_t k = 0; k < suctions.size(); ++k) {
          builder.build(*lc.law, p.particles.radius, pairs, suctions[k], s, 8.0, pore, net);
          require_same(net, fresh[k]);
        }
        // The DEM hook's builder: what a step reads (no volumes asked of the table law's memos, law.hpp),
        // twice per suction (the second build from the memos).
        NetworkBuilder forces(filter, NetworkContent::forces);
        for (std::size_t k = 0; k < suctions.size(); ++k)
          for (int again = 0; again < 2; ++again) {
            forces.build_forces(*lc.law, p.particles.radius, pairs, suctions[k], s, net);
            require_same_forces(net, fresh_forces[k]);
          }
      }
    CHECK(fresh.front().size() > fresh[3].size()); // bridges did rupture along the path
    CHECK(fresh[3].size() > 0);
  }
}

TEST_CASE("the rupture filter keeps the pairs past rupture away from the law", "[capillary][builder]") {
  // Reference: the same candidates unfiltered hand the law many pairs past rupture; filtered, the second
  // build (rupture gaps kept) hands it none beyond the 1e-9 round-off margin of the filter.
  const dem::Packing p = loose_packing();
  for (const LawCase& lc : laws()) {
    CAPTURE(lc.name);
    CapillarySettings s;
    s.contact_angle = lc.contact_angle;
    const double su = 8000.0;
    const double range = bridge_search_range(*lc.law, p.particles.max_radius(), 500.0, s);
    const CandidatePairs pairs = candidate_pairs(p, range, s.contact_tolerance);
    const CountingLaw counted(*lc.law);
    BridgeNetwork plain, filtered;
    NetworkBuilder(false).build_forces(counted, p.particles.radius, pairs, su, s, plain);
    const long unfiltered = counted.past_rupture.exchange(0);
    NetworkBuilder builder(true);
    builder.build_forces(counted, p.particles.radius, pairs, su, s, filtered);
    builder.build_forces(counted, p.particles.radius, pairs, su, s, filtered);
    CHECK(unfiltered > 100);
    CHECK(counted.past_rupture == 0);
    require_same(filtered, plain);
  }
}

TEST_CASE("a fusion counter rebuilds its incidence when the bridges change", "[capillary][fusion]") {
  // Reference: fusion_numbers() of each bridge set on its own.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), a(0.0, 0.8);
  std::uniform_int_distribution<int> pick(0, 49);
  const auto random_ends = [&] {
    BridgeEnds b;
    while (b.size() < 300) {
      const int i = pick(rng), j = pick(rng);
      if (i == j) continue;
      // Named draws in GCC's order (last argument first): argument evaluation order is unspecified (issue
      // #21).
      const double a2 = a(rng), a1 = a(rng), z = u(rng), y = u(rng), x = u(rng);
      b.push_back(i, j, Eigen::Vector3d(x, y, z).normalized(), a1, a2);
    }
    return b;
  };
  const BridgeEnds first = random_ends(), second = random_ends();
  FusionCounter counter;
  std::vector<int> m;
  for (const BridgeEnds* b : {&first, &second, &second, &first}) {
    counter.count(50, *b, m);
    CHECK(m == fusion_numbers(50, *b));
  }
  BridgeEnds moved = first; // same pairs, other directions and angles: rows kept, numbers recomputed
  for (std::size_t k = 0; k < moved.size(); ++k) {
    moved.normal[k] = -moved.normal[k];
    moved.angle_i[k] *= 1.3;
  }
  counter.count(50, moved, m);
  CHECK(m == fusion_numbers(50, moved));
  CHECK_THROWS_AS(counter.count(40, first, m), InputError); // fewer particles: rebuilt and checked
}

TEST_CASE("forces summed through the incidence equal the serial loop's, on 1 and 2 threads",
          "[capillary][forces]") {
  const dem::Packing p = loose_packing();
  const auto law = bridge::make_bridge_law("toroidal");
  CapillarySettings s;
  const double range = bridge_search_range(*law, p.particles.max_radius(), 2000.0, s);
  const CandidatePairs pairs = candidate_pairs(p, range, s.contact_tolerance);
  NetworkBuilder builder;
  BridgeNetwork net;
  builder.build_forces(*law, p.particles.radius, pairs, 2000.0, s, net);
  REQUIRE(net.size() > 0);
  std::vector<Eigen::Vector3d> start(p.particles.size());
  for (std::size_t k = 0; k < start.size(); ++k) // nonzero starting forces (the contact forces in a DEM step)
    start[k] = Eigen::Vector3d(1e-7 * static_cast<double>(k), -3e-8, 2e-9 * static_cast<double>(k % 7));
  std::vector<Eigen::Vector3d> serial = start;
  add_capillary_forces(net, serial);
  for (int threads : {1, 2}) {
    Threads t(threads);
    std::vector<Eigen::Vector3d> parallel = start;
    add_capillary_forces(net, builder.incidence(), parallel);
    CHECK(parallel == serial);
  }
  BridgeNetwork other;
  NetworkBuilder(false).build_forces(*law, p.particles.radius, pairs, 30000.0, s, other);
  REQUIRE(other.size() != net.size());
  CHECK_THROWS_AS(add_capillary_forces(other, builder.incidence(), serial), InputError);
}

// The plain computation the DEM hook must equal: build_bridge_forces() on the list's pairs, the network's
// forces added by the serial loop to `start` and its stress summed in bridge order.
struct PlainForces {
  BridgeNetwork net;
  std::vector<Eigen::Vector3d> force;
  dem::StressAccumulator stress;
  PlainForces(const bridge::BridgeLaw& law, const dem::Packing& p, const std::vector<dem::Pair>& list,
              double su, const CapillarySettings& s, const Eigen::Vector3d& start) {
    CandidatePairs pairs;
    for (const dem::Pair& pr : list)
      pairs.push_back(static_cast<int>(pr.i), static_cast<int>(pr.j),
                      p.cell.branch(p.particles.position[pr.i], p.particles.position[pr.j], pr.shift));
    net = build_bridge_forces(law, p.particles.radius, pairs, su, s);
    force.assign(p.particles.size(), start);
    add_capillary_forces(net, force);
    for (std::size_t k = 0; k < net.size(); ++k)
      stress.add(net.branch[k], -(net.force[k] * net.ends.normal[k]));
  }
};

// The scene of the DEM hook's tests: the loose packing, toroidal bridges at 2 kPa, fusion variant reduce.
struct HookScene {
  dem::Packing p = loose_packing();
  std::unique_ptr<bridge::BridgeLaw> law = bridge::make_bridge_law("toroidal");
  CapillarySettings s = [] {
    CapillarySettings c;
    c.variant = FusionVariant::reduce;
    return c;
  }();
  double su = 2000.0;
};

TEST_CASE("the DEM hook's one-pass forces need the pair order, out of order it sums per particle",
          "[capillary][forces]") {
  // Reference: build_bridge_forces() on the same pairs, forces added by the serial loop, stress in bridge
  // order. When the bridges run in increasing i with j >= i (the DEM's sorted pair list) the hook sums the
  // forces in one pass, on one thread with the stress, on 2 and 3 threads beside the stress; the same list
  // reversed takes the incidence loop. All exact.
  HookScene scene;
  auto& [p, law, s, su] = scene;
  const double range = bridge_search_range(*law, p.particles.max_radius(), su, s) + 5e-6;
  std::vector<dem::Pair> list = dem::find_pairs(p.particles, p.cell, range);
  for (const bool reversed : {false, true}) {
    CAPTURE(reversed);
    if (reversed) std::reverse(list.begin(), list.end());
    const PlainForces expected(*law, p, list, su, s, Eigen::Vector3d(1e-9, -2e-9, 3e-9));
    REQUIRE(expected.net.size() > 100);
    CHECK(detail::sorted_by_first_end(expected.net.ends) == !reversed);
    for (const int threads : {1, 2, 3}) {
      CAPTURE(threads);
      Threads t(threads);
      CapillaryPairForces hook(*law, s, su, p.particles.max_radius());
      std::fill(p.particles.force.begin(), p.particles.force.end(), Eigen::Vector3d(1e-9, -2e-9, 3e-9));
      dem::StressAccumulator stress;
      hook.add(dem::ForceContext{p.cell, list, 0.0, 0.0}, p.particles, stress);
      CHECK(p.particles.force == expected.force);
      CHECK(stress.sum == expected.stress.sum);
    }
  }
}

TEST_CASE("the DEM hook applies the network's forces and stress as the plain computation does",
          "[capillary][forces]") {
  // Reference: build_bridge_forces() on the same pair list, its forces added by the serial loop and its
  // stress summed in bridge order; the hook is called three times (rupture gaps and incidence kept), the
  // last after the particles moved (gaps changed, some bridges ruptured).
  HookScene scene;
  auto& [p, law, s, su] = scene;
  CapillaryPairForces hook(*law, s, su, p.particles.max_radius());
  const double skin = 5e-6;
  for (int call = 0; call < 3; ++call) {
    CAPTURE(call);
    if (call == 2)
      for (std::size_t k = 0; k < p.particles.size(); ++k)
        p.particles.position[k] =
            p.cell.wrap(p.particles.position[k] + Eigen::Vector3d(2e-6 * static_cast<double>(k % 3), 0, 0));
    const std::vector<dem::Pair> list = dem::find_pairs(p.particles, p.cell, hook.required_range() + skin);
    const PlainForces expected(*law, p, list, su, s, Eigen::Vector3d::Zero());

    std::fill(p.particles.force.begin(), p.particles.force.end(), Eigen::Vector3d::Zero());
    dem::StressAccumulator stress;
    hook.add(dem::ForceContext{p.cell, list, 0.0, 0.0}, p.particles, stress);
    require_same_forces(hook.last_network(), expected.net);
    CHECK(p.particles.force == expected.force);
    CHECK(stress.sum == expected.stress.sum);
    CHECK(hook.force_count() == expected.net.size());
  }
}

TEST_CASE("the hook runs on the faster of all threads and one, timed in turn", "[capillary][forces]") {
  // Reference: the choice rule itself (capillary_forces.hpp HookThreads): warm_calls calls on all threads,
  // then a trial of trial_calls calls on all threads and as many on one, the fastest call of each deciding;
  // run_calls calls on the faster; a trial again. Fixed policies ignore the times.
  using H = HookThreads;
  REQUIRE(H::policy() == H::Policy::faster);
  const auto trial = [](H& h, double all, double one) {
    for (int c = 0; c < 2 * H::trial_calls; ++c) {
      const int t = h.pick(4);
      REQUIRE(t == (c < H::trial_calls ? 4 : 1));
      h.record(t, (t == 1 ? one : all) * (c % 3 == 0 ? 1.5 : 1.0)); // the fastest counts, not the mean
    }
  };
  H h;
  CHECK(h.pick(1) == 1);
  h.record(1, 1.0); // one thread in the team: not timed
  for (int c = 0; c < H::warm_calls; ++c) {
    REQUIRE(h.pick(4) == 4);
    h.record(4, 1.0); // slow warm-up calls do not count
  }
  trial(h, 1e-3, 2e-3); // all faster
  for (int c = 0; c < H::run_calls; ++c) {
    REQUIRE(h.pick(4) == 4);
    h.record(4, 9.0); // a slow call outside a trial changes nothing
  }
  trial(h, 2e-3, 1e-3); // one faster
  for (int c = 0; c < H::run_calls; ++c) {
    REQUIRE(h.pick(4) == 1);
    h.record(1, 1e-3);
  }
  CHECK(h.trials_of_one() == 2 * H::trial_calls);
  CHECK(h.pick(4) == 4); // the next trial begins on all threads
  H::policy() = H::Policy::all;
  CHECK(h.pick(4) == 4);
  H::policy() = H::Policy::one;
  CHECK(h.pick(4) == 1);
  H::policy() = H::Policy::faster;
}

TEST_CASE("the hook's results do not depend on the threads its timed choice takes", "[capillary][forces]") {
  // Reference: the same hook calls with the policy fixed to all threads (2 and 3); with the timed choice
  // the trial runs calls on one thread in between. Bitwise.
  HookScene scene;
  dem::Packing& p = scene.p; // (references, not a structured binding: Clang 14 lambdas cannot capture one)
  const bridge::BridgeLaw& law = *scene.law;
  const CapillarySettings& s = scene.s;
  const double su = scene.su;
  const std::vector<dem::Pair> list =
      dem::find_pairs(p.particles, p.cell, bridge_search_range(law, p.particles.max_radius(), su, s) + 5e-6);
  for (const int threads : {2, 3}) {
    CAPTURE(threads);
    const auto run = [&](HookThreads::Policy policy, int& on_one) {
      Threads t(threads);
      HookThreads::policy() = policy;
      CapillaryPairForces hook(law, s, su, p.particles.max_radius());
      std::vector<std::vector<Eigen::Vector3d>> forces;
      for (int call = 0; call < HookThreads::warm_calls + 2 * HookThreads::trial_calls + 2; ++call) {
        std::fill(p.particles.force.begin(), p.particles.force.end(), Eigen::Vector3d(1e-9, -2e-9, 3e-9));
        dem::StressAccumulator stress;
        hook.add(dem::ForceContext{p.cell, list, 0.0, 0.0}, p.particles, stress);
        forces.push_back(p.particles.force);
        forces.back().push_back(stress.sum.col(0));
      }
      on_one = hook.threads().trials_of_one();
      HookThreads::policy() = HookThreads::Policy::all;
      return forces;
    };
    int fixed_one = 0, timed_one = 0;
    const auto fixed = run(HookThreads::Policy::all, fixed_one);
    const auto timed = run(HookThreads::Policy::faster, timed_one);
    CHECK(fixed_one == 0);
    CHECK(timed_one == HookThreads::trial_calls);
    CHECK(timed == fixed);
  }
}
