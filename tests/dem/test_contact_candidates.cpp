// Contact candidates (dem/contact_candidates.hpp): the contact kernel computes only the pairs of the list
// that can touch before they are selected again. The claim is exact: the skipped pairs would add +0 terms, so
// a run computes the same bits whatever the candidates' skin, from every pair of the list (infinity, the
// scalar loop's set) to a skin so thin that they are selected again every few steps. Reference: the same run
// with every pair computed, the same build; compared with ==, on 1, 2 and 3 threads.
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/simulation.hpp"
#include "same_state.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <memory>
#include <omp.h>

using namespace wetdem::dem;

namespace {
// Extra pair forces that widen the pair list beyond contacts, as capillary bridges do: a central attraction
// (1 - gap / range) f0 between the surfaces of every pair with 0 < gap <= range, from the list the
// simulation hands over. It records whether that list was the whole pair list (the hook sees every pair,
// never only the candidates).
class GapAttraction final : public ExtraPairForces {
public:
  double required_range() const override { return range; }
  void add(const ForceContext& ctx, Particles& p, StressAccumulator& stress) override {
    pairs_seen = ctx.pairs.size();
    for (const Pair& pr : ctx.pairs) {
      const Vec3 l = ctx.cell.branch(p.position[pr.i], p.position[pr.j], pr.shift);
      const double d = l.norm(), gap = d - p.radius[pr.i] - p.radius[pr.j];
      if (!(gap > 0.0 && gap <= range)) continue;
      const Vec3 f = -(f0 * (1.0 - gap / range) / d) * l; // on j, towards i
      p.force[pr.j] += f;
      p.force[pr.i] -= f;
      stress.add(l, f);
    }
  }
  double range = 1e-4; // m, about half the mean radius
  double f0 = 2e-5;    // N, a tenth of the contact forces at 10 kPa
  std::size_t pairs_seen = 0;
};

struct Run {
  Simulation sim;
  GapAttraction extra;
};

// 2000 spheres: radius expansion to 10 kPa with the attraction, then free settling; lean steps (run) and
// full ones (step) in turn, so that every pair sink and diagnostic level meets the candidates.
std::unique_ptr<Run> run_with(double contact_skin, int threads) {
  omp_set_num_threads(threads);
  RandomPackingSpec spec;
  spec.count = 2000;
  spec.solid_fraction = 0.4;
  spec.seed = 7;
  IntegrationParams params;
  params.contact_skin = contact_skin;
  auto r = std::make_unique<Run>(
      Run{Simulation(random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec), ContactLaw{},
                     params),
          GapAttraction{}});
  r->sim.set_extra_forces(&r->extra);
  StressServo servo;
  servo.mode = ServoMode::radius;
  servo.target = 10e3;
  r->sim.set_servo(servo);
  for (int k = 0; k < 6; ++k) {
    r->sim.run(99);
    r->sim.step();
  }
  r->sim.set_servo(StressServo{});
  r->sim.run(150);
  r->sim.step();
  return r;
}

void require_same(const Simulation& a, const Simulation& b) {
  CHECK(testing::same_particles(a.particles(), b.particles()));
  CHECK(a.particles().angular_velocity == b.particles().angular_velocity);
  CHECK(a.particles().force == b.particles().force);
  CHECK(a.particles().torque == b.particles().torque);
  CHECK(a.pair_state().pairs == b.pair_state().pairs);
  CHECK(a.pair_state().shear_force == b.pair_state().shear_force);
  CHECK(a.stats().stress == b.stats().stress);
  CHECK(a.stats().contact_stress == b.stats().contact_stress);
  CHECK(a.stats().elastic_energy == b.stats().elastic_energy);
  CHECK(a.stats().kinetic_energy == b.stats().kinetic_energy);
  CHECK(a.stats().unbalanced_force == b.stats().unbalanced_force);
  CHECK(a.stats().contacts == b.stats().contacts);
  CHECK(a.decoupled_spin_energy() == b.decoupled_spin_energy()); // reads every pair's stored force
  CHECK(a.rebuilds() == b.rebuilds());
  CHECK(a.time() == b.time());
}
} // namespace

TEST_CASE("the contact candidates change no bit, whatever their skin", "[dem][candidates]") {
  const double every = std::numeric_limits<double>::infinity();
  const std::unique_ptr<Run> all = run_with(every, 1);
  const Simulation& ref = all->sim;
  REQUIRE(ref.stats().contacts > 0);
  REQUIRE(ref.contact_candidates().size() == ref.pair_state().pairs.size());
  CHECK(ref.candidate_renewals() == 0);
  for (const double skin : {0.25, 0.01}) { // the default; thin: selected again every few steps
    INFO("contact skin " << skin << " of the skin");
    const std::unique_ptr<Run> few = run_with(skin, 1);
    const Simulation& sim = few->sim;
    // The test means something: pairs were skipped, renewals happened, the hook saw the whole list.
    CHECK(sim.contact_candidates().size() < sim.pair_state().pairs.size());
    CHECK(sim.contact_candidates().size() >= sim.stats().contacts);
    CHECK(sim.candidate_renewals() > (skin < 0.1 ? 20 : 0));
    CHECK(few->extra.pairs_seen == sim.pair_state().pairs.size());
    require_same(ref, sim);
  }
}

TEST_CASE("the contact candidates give the same bits on 1, 2 and 3 threads", "[dem][candidates][threads]") {
  // Every loop parallel; the threads' pair ranges are pair indices, the candidates of each found in them.
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  const std::unique_ptr<Run> all = run_with(std::numeric_limits<double>::infinity(), 1);
  const std::unique_ptr<Run> two = run_with(0.01, 2), three = run_with(0.01, 3);
  parallel_min_items() = keep;
  REQUIRE(all->sim.pair_state().pairs.size() > 3 * sum_chunk);
  for (const Run* other : {two.get(), three.get()}) {
    CHECK(other->sim.candidate_renewals() > 20);
    require_same(all->sim, other->sim);
  }
}
