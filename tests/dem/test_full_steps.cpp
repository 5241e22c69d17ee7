// Full steps (step(), the last step of run(), the checks of relax()) on one thread add each pair's force and
// torques to its particles as they come and note the contacts per particle for the decoupled spin; on
// several threads they store every pair's terms, gather them per particle and note the contacts there. Both
// must give the same bits: forces, motion, every StepStats field and the decoupled spin energy (reference:
// the stored-and-gathered path of the same build, 2 threads with every loop parallel; and one thread's lean
// steps for the motion).
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/simulation.hpp"
#include "same_state.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <omp.h>
#include <vector>

using namespace wetdem::dem;

namespace {
// What a full step reports, and what the next step starts from.
struct FullStep {
  StepStats stats;
  double decoupled_spin = 0.0, coupled_kinetic = 0.0;
  Particles particles;
  std::vector<Vec3> shear, wall_shear;
};

bool same(const StepStats& a, const StepStats& b) {
  return a.stress == b.stress && a.contact_stress == b.contact_stress &&
         a.boundary_stress == b.boundary_stress && a.wall_force == b.wall_force &&
         a.wall_stress == b.wall_stress && a.wall_contacts == b.wall_contacts &&
         a.unbalanced_force == b.unbalanced_force && a.kinetic_energy == b.kinetic_energy &&
         a.inertial_kinetic_energy == b.inertial_kinetic_energy && a.elastic_energy == b.elastic_energy &&
         a.contacts == b.contacts;
}

bool same(const FullStep& a, const FullStep& b) {
  const Particles &p = a.particles, &q = b.particles;
  return same(a.stats, b.stats) && a.decoupled_spin == b.decoupled_spin &&
         a.coupled_kinetic == b.coupled_kinetic && testing::same_particles(p, q) &&
         p.angular_velocity == q.angular_velocity && p.force == q.force && p.torque == q.torque &&
         a.shear == b.shear && a.wall_shear == b.wall_shear;
}

// A loose random packing (periodic or in a box), every sphere spinning, grown by the radius servo into
// contact and then left to settle: spheres with no contact, with one and with many, sliding contacts and
// (box) wall contacts. Every `every` steps a full step is taken and recorded; the steps between are full
// steps too (`lean` false) or run()'s lean steps.
std::vector<FullStep> spinning_growth(Boundary boundary, int threads, bool lean) {
  omp_set_num_threads(threads);
  RandomPackingSpec spec;
  spec.count = 300;
  spec.seed = 5;
  spec.boundary = boundary;
  Simulation sim(random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec), ContactLaw{});
  Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) // ~ the spin of the settled steps of docs/fusion.md
  {
    const auto x = static_cast<double>(i);
    p.angular_velocity[i] = Vec3(std::sin(1.0 + x), std::cos(2.0 * x), std::sin(0.5 * x)) * 50.0;
  }
  StressServo servo;
  servo.mode = ServoMode::radius;
  servo.target = 5e3;
  servo.max_strain_per_step = 2e-4;
  sim.set_servo(servo);
  constexpr int every = 50, records = 60;
  std::vector<FullStep> out;
  for (int k = 0; k < records; ++k) {
    if (k == 3 * records / 4) sim.set_servo(StressServo{}); // free settling: rattlers keep their spin
    if (lean)
      sim.run(every);
    else
      for (int s = 0; s < every; ++s)
        sim.step();
    out.push_back({sim.stats(), sim.decoupled_spin_energy(), sim.kinetic_energy(KineticMeasure::coupled),
                   sim.particles(), sim.pair_state().shear_force, sim.pair_state().wall_shear_force});
  }
  return out;
}

void check_paths(Boundary boundary) {
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0; // every loop parallel on 2 threads: the store-and-gather path
  const std::vector<FullStep> one = spinning_growth(boundary, 1, false);
  const std::vector<FullStep> two = spinning_growth(boundary, 2, false);
  const std::vector<FullStep> lean = spinning_growth(boundary, 1, true);
  parallel_min_items() = keep;
  omp_set_num_threads(1);
  // The cases the decoupled spin distinguishes occur: some spin decoupled, some not, contacts at walls.
  int partly = 0;
  std::size_t wall_contacts = 0;
  for (const FullStep& s : one) {
    partly += s.decoupled_spin > 0.0 && s.coupled_kinetic > 0.0 && s.stats.contacts > 0 ? 1 : 0;
    wall_contacts = std::max(wall_contacts, s.stats.wall_contacts);
  }
  CHECK(partly > 10);
  if (boundary == Boundary::walls) CHECK(wall_contacts > 0);
  REQUIRE(one.size() == two.size());
  REQUIRE(one.size() == lean.size());
  int differ_two = 0, differ_lean = 0;
  for (std::size_t k = 0; k < one.size(); ++k) {
    differ_two += same(one[k], two[k]) ? 0 : 1;
    differ_lean += same(one[k], lean[k]) ? 0 : 1;
  }
  CHECK(differ_two == 0);
  CHECK(differ_lean == 0);
}
} // namespace

TEST_CASE("full steps on one thread give the bits of the stored-and-gathered path (periodic cell)",
          "[dem][full]") {
  check_paths(Boundary::periodic);
}

TEST_CASE("full steps on one thread give the bits of the stored-and-gathered path (walls)", "[dem][full]") {
  check_paths(Boundary::walls);
}
