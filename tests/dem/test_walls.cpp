// Rigid walls (Boundary::walls): sphere-plane contact law, energy, neighbour search without images, the wall
// stress servo, radius expansion in the box, bitwise restart, thread independence.
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/preparation.hpp"
#include "dem/sample_preparation.hpp"
#include "dem/stress.hpp"
#include "dem/walls.hpp"
#include "frictionless_gas.hpp"
#include "io/snapshot.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <omp.h>
#include <random>
#include <unistd.h>

using namespace wetdem::dem;

namespace {
Packing one_sphere_in_box(const Vec3& x, double r, double L) {
  Packing pk{Particles{}, PeriodicCell(Vec3::Constant(L), Boundary::walls)};
  pk.particles.add(x, r);
  return pk;
}

// A small random packing in a box, loaded by radius growth into contact, then under the wall servo.
Simulation box_loading_run(std::size_t count, std::int64_t growth_steps, std::int64_t servo_steps,
                           double max_strain_per_step = 1e-5) {
  RandomPackingSpec spec;
  spec.count = count;
  spec.seed = 11;
  spec.boundary = Boundary::walls;
  Simulation sim(random_loose_packing(SizeDistribution::beta(1e-4, 2e-4, 1.5, 2.0), spec), ContactLaw{});
  StressServo servo;
  servo.mode = ServoMode::radius;
  servo.target = 10e3;
  servo.max_strain_per_step = max_strain_per_step;
  sim.set_servo(servo);
  sim.run(growth_steps);
  servo.mode = ServoMode::cell; // with walls: each pair of opposite walls servo-controlled
  servo.target = 15e3;
  sim.set_servo(servo);
  sim.run(servo_steps);
  return sim;
}

bool has_history(const std::vector<Vec3>& shear) {
  for (const Vec3& f : shear)
    if (f != Vec3::Zero()) return true;
  return false;
}
} // namespace

TEST_CASE("boundary kind: names, and a periodic cell has no walls", "[dem][walls]") {
  CHECK(parse_boundary("periodic") == Boundary::periodic);
  CHECK(parse_boundary("walls") == Boundary::walls);
  CHECK(to_string(Boundary::walls) == "walls");
  CHECK_THROWS_WITH(parse_boundary("box"), Catch::Contains("allowed are periodic, walls"));
  Particles p;
  p.add(Vec3(1e-4, 0.5, 0.5), 1e-3); // overlaps where a wall would be
  CHECK(find_wall_contacts(p, PeriodicCell(Vec3::Ones()), 0.1).empty());
  CHECK(find_wall_contacts(p, PeriodicCell(Vec3::Ones(), Boundary::walls), 0.0).size() == 1);
  PeriodicCell periodic(Vec3::Ones());
  CHECK_THROWS_AS(periodic.set_box(Vec3::Zero(), Vec3::Ones()), wetdem::InputError); // no walls to move
  CHECK_THROWS_AS(PeriodicCell(Vec3::Ones(), Boundary::periodic, Vec3::Ones()), wetdem::InputError);
  PeriodicCell box(Vec3::Ones(), Boundary::walls);
  CHECK(box.wrap(Vec3(1.5, -0.5, 0.5)) == Vec3(1.5, -0.5, 0.5)); // no folding in a box
  CHECK(box.minimum_image_shift(Vec3::Zero(), Vec3(0.9, 0.9, 0.9)) == Shift::Zero());
  box.set_box(Vec3(0.1, 0.2, 0.3), Vec3(0.5, 0.5, 0.5));
  CHECK(box.volume() == 0.125);
  CHECK(wall_gap(p, box, WallContact{0, 0}) == Approx(1e-4 - 0.1 - 1e-3).epsilon(1e-14));
}

TEST_CASE("a sphere bouncing on a wall: half-sine contact of duration pi sqrt(m/kn), restitution 1",
          "[dem][walls]") {
  // Reference: closed form of a mass m on a linear spring kn = 2 E r (eq. (1), R2 -> infinity): omega =
  // sqrt(kn/m), maximum overlap v0/omega, contact time pi/omega, elastic rebound without damping.
  const double r = 1e-3, v0 = 0.05, L = 0.02;
  IntegrationParams ip;
  ip.damping = 0.0;
  ip.timestep_safety = 0.01; // omega dt = 0.01 * sqrt(2 E r / m) * sqrt(m / (2 E r)) = 0.01
  Simulation sim(one_sphere_in_box(Vec3(r + 1e-5, 0.5 * L, 0.5 * L), r, L), ContactLaw{}, ip);
  sim.particles().velocity[0] = Vec3(-v0, 0, 0);
  const double m = sim.particles().mass[0];
  const double omega = std::sqrt(2.0 * 50e6 * r / m);
  double max_overlap = 0.0, max_force = 0.0, t_start = -1.0, t_end = -1.0;
  for (int s = 0; s < 20000 && t_end < 0.0; ++s) {
    sim.step();
    const double overlap = r - sim.particles().position[0].x();
    max_overlap = std::max(max_overlap, overlap);
    max_force = std::max(max_force, sim.stats().wall_force[0]);
    if (overlap > 0.0 && t_start < 0.0) t_start = sim.time();
    if (overlap <= 0.0 && t_start > 0.0) t_end = sim.time();
  }
  REQUIRE(t_end > 0.0);
  const double dt = sim.timestep();
  // Leapfrog on a linear spring: amplitude and energy errors O((omega dt)^2) = 1e-4.
  CHECK(max_overlap == Approx(v0 / omega).epsilon(1e-4));
  // Peak force kn * max overlap = m v0 omega, sampled at steps: within O((omega dt)^2) = 1e-4 of the peak.
  CHECK(max_force == Approx(m * v0 * omega).epsilon(1e-4));
  // Contact start and end are each detected within one step.
  CHECK(std::abs((t_end - t_start) - std::numbers::pi / omega) <= 2.0 * dt);
  CHECK(sim.particles().velocity[0].x() == Approx(v0).epsilon(1e-4)); // restitution 1 to O((omega dt)^2)
  CHECK(sim.particles().velocity[0].y() == 0.0);                      // head-on: no shear, no spin
  CHECK(sim.particles().angular_velocity[0] == Vec3::Zero());
}

TEST_CASE("shear force on a wall grows with kt until mu Fn, then slides", "[dem][walls]") {
  // The sphere is fixed (prescribed motion) with overlap 1e-5 m on the lower z wall and slides along x at v.
  // Reference: incremental law Fs = kt v t (exact sums of equal increments) until |Fs| = tan(phi) kn overlap,
  // then constant (eq. (3)); the force opposes the sliding, the torque is a n x Fs with a = r - overlap.
  const double r = 1e-3, overlap = 1e-5, v = 1e-2, L = 0.02;
  ContactLaw law;
  law.friction_angle = 20.0 * std::numbers::pi / 180.0;
  IntegrationParams ip;
  ip.damping = 0.0;
  Simulation sim(one_sphere_in_box(Vec3(0.25 * L, 0.5 * L, r - overlap), r, L), law, ip);
  sim.particles().freeze_all();
  sim.particles().velocity[0] = Vec3(v, 0, 0);
  const double kn = 2.0 * law.young * r, kt = law.stiffness_ratio * kn;
  const double a = r - overlap, limit = law.friction_coefficient() * kn * overlap;
  const double dt = sim.timestep();
  bool below = false, slid = false;
  for (int s = 1; s <= 2000; ++s) {
    sim.step();
    const Vec3 f = sim.particles().force[0];
    const double elastic = kt * v * dt * s;
    // Relative tolerance 1e-9: the overlap from positions (round-off 1e-18 m on 1e-5 m) and summed
    // increments.
    CHECK(f.z() == Approx(kn * overlap).epsilon(1e-9));
    if (elastic < limit * (1 - 1e-9)) {
      below = true;
      CHECK(f.x() == Approx(-elastic).epsilon(1e-9));
    } else {
      slid = true;
      CHECK(f.x() == Approx(-limit).epsilon(1e-9));
    }
    CHECK(f.y() == 0.0);
    CHECK(sim.particles().torque[0].y() == Approx(-a * f.x()).epsilon(1e-9)); // (-a e_z) x (f_x e_x)
  }
  CHECK(below);
  CHECK(slid);
}

TEST_CASE("total energy is conserved in a box without damping and friction", "[dem][walls]") {
  // 64 polydisperse spheres with random velocities in a walled box (mu = 0, damping 0), so that they hit each
  // other and the walls. Reference: the initial total energy (both contact forces are conservative).
  // Leapfrog keeps it within O((omega dt)^2) = 1e-2 of the contact energy, a fraction of the total, without
  // drift: tolerance 1e-3 of the total, as for the periodic gas (test_contact.cpp).
  const test::GasRun r =
      test::run_frictionless_gas(PeriodicCell(Vec3::Constant(1e-2), Boundary::walls), 20000);
  CHECK(r.contact_steps > 1000);      // the spheres did collide (contact-steps summed)
  CHECK(r.wall_contact_steps > 1000); // and hit the walls
  CHECK(r.worst_relative_energy_error < 1e-3);
  for (const Vec3& x : r.final_positions) // nobody escaped the box (a bounce overlaps < 1e-2 r)
    CHECK(((x.array() > 0.0).all() && (x.array() < 1e-2).all()));
}

TEST_CASE("neighbour search in a box: no periodic images", "[dem][walls][neighbours]") {
  // Reference: the brute-force search (all pairs, shift 0 only in a box). Two spheres touching through the
  // x faces are a pair in the periodic cell and not in the box.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 L(1e-3, 0.8e-3, 1.2e-3);
  Packing pk{Particles{}, PeriodicCell(L, Boundary::walls)};
  for (int k = 0; k < 300; ++k) {
    // Named draws in GCC's order (last argument first): argument evaluation order is unspecified (issue #21).
    const double r = 2e-5 + 4e-5 * u(rng), z = L.z() * u(rng), y = L.y() * u(rng), x = L.x() * u(rng);
    pk.particles.add(Vec3(x, y, z), r);
  }
  pk.particles.position[0] = Vec3(-1e-6, 0.4e-3, 0.6e-3); // slightly outside: still searched
  const auto fast = find_pairs(pk.particles, pk.cell, 3e-5);
  CHECK(fast == find_pairs_brute_force(pk.particles, pk.cell, 3e-5));
  CHECK(fast.size() > 100);
  for (const Pair& pr : fast)
    CHECK(pr.shift == Shift::Zero());
  Particles two;
  two.add(Vec3(0.5e-4, 0.5e-3, 0.5e-3), 1e-4);
  two.add(Vec3(L.x() - 0.5e-4, 0.5e-3, 0.5e-3), 1e-4);
  CHECK(find_pairs(two, PeriodicCell(Vec3::Constant(1e-3)), 0.0).size() == 1);
  CHECK(find_pairs(two, PeriodicCell(Vec3::Constant(1e-3), Boundary::walls), 0.0).empty());
}

TEST_CASE("radius expansion in a box to 10 kPa, wall servo to 20 kPa, working friction", "[dem][walls]") {
  SamplePreparation plan;
  plan.packing.count = 200;
  plan.packing.seed = 7;
  plan.packing.boundary = Boundary::walls;
  plan.law.friction_angle = 30.0 * std::numbers::pi / 180.0;
  plan.consolidation = {20e3};
  const auto psd = SizeDistribution::beta(1.6e-4, 2.4e-4, 1.0, 1.0);
  const PreparedSample s = prepare_sample(psd, plan);
  const Simulation& sim = *s.sim;
  REQUIRE(!sim.cell().periodic());
  // The servos act on the boundary stress (wall force / wall area); the equilibrium criterion holds it within
  // its stress tolerance, 1 %, of the target.
  CHECK(s.expansion.converged);
  CHECK(s.expansion.mean_stress == Approx(10e3).epsilon(1e-2));
  REQUIRE(s.consolidations.size() == 1);
  CHECK(s.consolidations[0].converged);
  for (int k = 0; k < 3; ++k)
    CHECK(sim.stats().boundary_stress[k] == Approx(20e3).epsilon(1e-2));
  // Static equilibrium of the box content (divergence theorem): the Love-Weber sum over sphere-sphere
  // contacts plus the wall contacts' f (x) (centre -> contact point) equals the boundary stress. Residual:
  // the unbalanced forces (criterion: 1e-2 of the mean contact force) times their lever arms, over the
  // volume; observed 4e-3 of the stress at an unbalanced ratio of 2e-3; tolerance 1e-2, the criterion's
  // ratio.
  const Mat3 total = sim.stats().stress + sim.stats().wall_stress;
  for (int k = 0; k < 3; ++k)
    CHECK(total(k, k) == Approx(sim.stats().boundary_stress[k]).epsilon(1e-2));
  // The internal (sphere-sphere) Love-Weber stress alone is lower: the wall contacts carry part of the load
  // (observed 0.82 of the total).
  CHECK(mean_stress(sim.stats().stress) < mean_stress(total));
  CHECK(mean_stress(sim.stats().stress) > 0.5 * mean_stress(total));
  // Every centre inside the box; porosity from the box volume.
  const Vec3 lo = sim.cell().origin(), hi = lo + sim.cell().lengths();
  for (const Vec3& x : sim.particles().position)
    CHECK((((x - lo).array() > 0.0).all() && ((hi - x).array() > 0.0).all()));
  const double n = porosity(sim.particles(), sim.cell().volume());
  CHECK(s.consolidations[0].porosity == n);
  // Wall effect: the layer within half a diameter of a flat wall is looser than the bulk (e.g. Benenati &
  // Brosilow 1962), and in a box of 200 spheres (edge ~6.5 d) it is 39 % of the volume, so the box sample is
  // looser than the periodic sample of the same spheres at 20 kPa (observed 0.3673,
  // tests/scene/test_scene_random.cpp); bound above by that layer at porosity 0.7 (looser than any measured
  // wall layer) around a bulk at 0.37: 0.61 * 0.37 + 0.39 * 0.7 = 0.50.
  CHECK(n > 0.3673);
  CHECK(n < 0.50);
  CHECK(s.sampled.d50 == Approx(s.target.d50).epsilon(0.08)); // as test_sample_preparation.cpp
}

TEST_CASE("a restarted box run continues bitwise as the uninterrupted one", "[dem][walls][snapshot]") {
  Simulation a = box_loading_run(150, 12000, 500);
  REQUIRE(a.stats().wall_contacts > 0);
  REQUIRE(has_history(a.pair_state().wall_shear_force));
  const auto dir =
      std::filesystem::temp_directory_path() / ("wetdem_test_walls_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "box.h5";
  wetdem::io::write_snapshot(path, a, {"box", "scene"});
  const wetdem::io::Snapshot snap = wetdem::io::read_snapshot(path);
  CHECK(snap.packing.cell.boundary() == Boundary::walls);
  CHECK(snap.packing.cell.origin() == a.cell().origin());
  Simulation b = wetdem::io::restart(snap);
  a.run(3000);
  b.run(3000);
  std::filesystem::remove_all(dir);
  // Reference: the uninterrupted run; exact equality (same operations on the same bits).
  CHECK(a.rebuilds() == b.rebuilds());
  CHECK(a.time() == b.time());
  CHECK(a.particles().position == b.particles().position);
  CHECK(a.particles().velocity == b.particles().velocity);
  CHECK(a.particles().angular_velocity == b.particles().angular_velocity);
  CHECK(a.pair_state().shear_force == b.pair_state().shear_force);
  CHECK(a.pair_state().wall_contacts == b.pair_state().wall_contacts);
  CHECK(a.pair_state().wall_shear_force == b.pair_state().wall_shear_force);
  CHECK(a.cell().origin() == b.cell().origin());
  CHECK(a.cell().lengths() == b.cell().lengths());
  CHECK(a.stats().boundary_stress == b.stats().boundary_stress);
}

TEST_CASE("1 and 2 threads give bitwise identical box runs", "[dem][walls][threads]") {
  // Fixed-order reductions (dem/deterministic_sum.hpp), wall forces added in contact order: identical bits.
  // A fast servo (1e-4 per step) reaches contact in few steps: two threads on a loaded machine pay a time
  // slice per parallel region.
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  omp_set_num_threads(1);
  const Simulation one = box_loading_run(200, 600, 200, 1e-4);
  omp_set_num_threads(2);
  const Simulation two = box_loading_run(200, 600, 200, 1e-4);
  parallel_min_items() = keep;
  REQUIRE(one.stats().wall_contacts > 0);
  REQUIRE(one.stats().contacts > 0);
  REQUIRE(has_history(one.pair_state().wall_shear_force));
  REQUIRE(one.rebuilds() > 2); // lists rebuilt with wall history carried over
  CHECK(one.stats().boundary_stress == two.stats().boundary_stress);
  CHECK(one.stats().stress == two.stats().stress);
  CHECK(one.cell().lengths() == two.cell().lengths());
  CHECK(one.particles().position == two.particles().position);
  CHECK(one.particles().velocity == two.particles().velocity);
  CHECK(one.pair_state().wall_shear_force == two.pair_state().wall_shear_force);
}
