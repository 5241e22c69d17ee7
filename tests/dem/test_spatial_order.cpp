// Spatial order (dem/spatial_order.hpp): the Morton sort, a sorted run against an unsorted one where the bits
// are provably the same, outputs by original id, bitwise restart and 1 = 2 threads with sorting on.
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/spatial_order.hpp"
#include "io/snapshot.hpp"
#include "same_state.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <omp.h>
#include <unistd.h>

using namespace wetdem;
using namespace wetdem::dem;
namespace fs = std::filesystem;

namespace {
Packing loose_packing(Boundary boundary = Boundary::periodic) {
  RandomPackingSpec spec;
  spec.count = 200;
  spec.seed = 3;
  spec.boundary = boundary;
  return random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec);
}

IntegrationParams with_order(SpatialOrder o) {
  IntegrationParams p;
  p.spatial_order = o;
  return p;
}

// Radius expansion into contact, then a consolidation: shear history, rebuilds, the servo's sums.
void load(Simulation& sim, std::int64_t expansion = 4000, std::int64_t consolidation = 1000) {
  StressServo servo;
  servo.mode = ServoMode::radius;
  servo.target = 10e3;
  sim.set_servo(servo);
  sim.run(expansion);
  servo.mode = ServoMode::cell;
  sim.set_servo(servo);
  sim.run(consolidation);
}

bool same_state(const PairState& a, const PairState& b) {
  return a.pairs == b.pairs && a.shear_force == b.shear_force &&
         a.reference_position == b.reference_position && a.reference_radius == b.reference_radius &&
         a.reference_lengths == b.reference_lengths && a.range == b.range;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wetdem_test_order_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}
} // namespace

TEST_CASE("morton_order sorts along the Z curve, ties by id, whatever the input order", "[dem][order]") {
  // The 8 corners of a cube: Morton order is x fastest, then y, then z (bit k of the key from axis k).
  std::vector<Vec3> x;
  for (int c : {7, 2, 5, 0, 3, 6, 1, 4})
    x.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  const std::vector<std::uint32_t> ids{10, 11, 12, 13, 14, 15, 16, 17};
  const std::vector<std::uint32_t> order = morton_order(x, ids);
  std::vector<int> corner;
  for (std::uint32_t k : order)
    corner.push_back(static_cast<int>(x[k].x() + 2 * x[k].y() + 4 * x[k].z()));
  CHECK(corner == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  // Two spheres at one place: the lower id first, in whichever order they come.
  const std::vector<Vec3> twin{Vec3(1, 1, 1), Vec3(0, 0, 0), Vec3(1, 1, 1)};
  CHECK(morton_order(twin, std::vector<std::uint32_t>{5, 0, 2}) == std::vector<std::uint32_t>{1, 2, 0});
  CHECK(morton_order(twin, std::vector<std::uint32_t>{1, 0, 2}) == std::vector<std::uint32_t>{1, 0, 2});
  CHECK(inverse_permutation(std::vector<std::uint32_t>{2, 0, 1}) == std::vector<std::uint32_t>{1, 2, 0});
  CHECK(parse_spatial_order("morton") == SpatialOrder::morton);
  CHECK(parse_spatial_order("hilbert") == SpatialOrder::hilbert);
  CHECK_THROWS_WITH(parse_spatial_order("peano"), Catch::Contains("allowed are none, morton, hilbert"));
}

TEST_CASE("hilbert order visits a grid cell by cell, each next to the last", "[dem][order]") {
  // The defining property of the Hilbert curve: on a 2^k grid, consecutive cells share a face. The points
  // sit at cell centres of an 8^3 grid spanning the bounding box.
  std::vector<Vec3> x;
  std::vector<std::uint32_t> ids;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      for (int c = 0; c < 8; ++c) {
        x.emplace_back((c * 37 % 8) + 0.5, b + 0.5, a + 0.5); // an x order scrambled against the curve
        ids.push_back(static_cast<std::uint32_t>(ids.size()));
      }
  x.emplace_back(0.0, 0.0, 0.0); // the bounding box [0, 8]^3: its corners
  x.emplace_back(8.0, 8.0, 8.0);
  ids.push_back(512);
  ids.push_back(513);
  const std::vector<std::uint32_t> order = curve_order(x, ids, SpatialOrder::hilbert);
  int steps_of_one = 0, previous = -1;
  for (std::uint32_t k : order) {
    if (k >= 512) continue; // the two corners
    if (previous >= 0) steps_of_one += (x[k] - x[static_cast<std::size_t>(previous)]).cwiseAbs().sum() == 1.0;
    previous = static_cast<int>(k);
  }
  CHECK(steps_of_one == 511);
  // Morton order jumps (e.g. from the end of one octant to the start of the next).
  const std::vector<std::uint32_t> z = curve_order(x, ids, SpatialOrder::morton);
  int z_steps = 0;
  previous = -1;
  for (std::uint32_t k : z) {
    if (k >= 512) continue;
    if (previous >= 0) z_steps += (x[k] - x[static_cast<std::size_t>(previous)]).cwiseAbs().sum() == 1.0;
    previous = static_cast<int>(k);
  }
  CHECK(z_steps < 511);
}

TEST_CASE("a sorted simulation gives its state by original id, as the unsorted one", "[dem][order]") {
  // Reference: the same packing without spatial order. At construction both fold and search the same pairs;
  // the sorted one holds them in other slots, so its state by id must be the unsorted state bit for bit.
  const Boundary boundary = GENERATE(Boundary::periodic, Boundary::walls);
  const Simulation none(loose_packing(boundary), ContactLaw{}, with_order(SpatialOrder::none));
  const Simulation morton(loose_packing(boundary), ContactLaw{}, with_order(SpatialOrder::morton));
  bool moved = false;
  for (std::size_t k = 0; k < morton.particle_ids().size(); ++k)
    moved = moved || morton.particle_ids()[k] != k;
  REQUIRE(moved); // a random packing is not in Morton order
  const Packing by_id = morton.packing_by_id();
  CHECK(testing::same_particles(by_id.particles, none.particles()));
  CHECK(by_id.particles.fixed == none.particles().fixed);
  CHECK(by_id.particles.mass == none.particles().mass);
  CHECK(same_state(morton.pair_state_by_id(), none.pair_state()));
  // In memory the pairs keep their orientation by original id.
  for (const Pair& pr : morton.pair_state().pairs)
    CHECK(morton.particle_ids()[pr.i] <= morton.particle_ids()[pr.j]);
  // The slot of each id: the map's inverse; without an order the identity, and no map stored.
  bool inverse = true;
  for (std::uint32_t k = 0; k < morton.particle_ids().size(); ++k)
    inverse = inverse && morton.particle_slot(morton.particle_ids()[k]) == k;
  CHECK(inverse);
  CHECK(none.particle_ids().empty());
  CHECK(none.particle_slots().empty());
  CHECK(none.particle_slot(7) == 7);
  // Its snapshot holds the same datasets as the unsorted one's.
  const fs::path a = scratch("none.h5"), b = scratch("morton.h5");
  io::write_snapshot(a, none, {"order", "scene"});
  io::write_snapshot(b, morton, {"order", "scene"});
  const io::Snapshot sa = io::read_snapshot(a), sb = io::read_snapshot(b);
  CHECK(testing::same_particles(sa.packing.particles, sb.packing.particles));
  CHECK(same_state(sa.dynamics->state, sb.dynamics->state));
  CHECK(sb.dynamics->params.spatial_order == SpatialOrder::morton);
  CHECK(sa.dynamics->params.spatial_order == SpatialOrder::none);
}

TEST_CASE("one step sorted and unsorted from one state: each pair's force bit for bit", "[dem][order]") {
  // Reference: the unsorted step. Every pair's force depends on its two particles alone and keeps its
  // orientation (by original id), so the shear force of every pair is the same to the bit after one step
  // from the same state; the per-particle sums take the same terms in another order (round-off only).
  Simulation loaded(loose_packing(), ContactLaw{}, with_order(SpatialOrder::none));
  load(loaded);
  REQUIRE(loaded.stats().contacts > 0);
  const auto from_state = [&](SpatialOrder o) {
    IntegrationParams params = with_order(o);
    params.skin = loaded.skin();
    Simulation sim(loaded.packing(), loaded.law(), params);
    sim.set_servo(loaded.servo());
    sim.restore(loaded.packing(), loaded.pair_state(), loaded.time(), loaded.timestep(), loaded.steps_done(),
                loaded.rebuilds());
    sim.step();
    return sim;
  };
  const Simulation none = from_state(SpatialOrder::none), morton = from_state(SpatialOrder::morton);
  const PairState a = none.pair_state_by_id(), b = morton.pair_state_by_id();
  REQUIRE(a.pairs == b.pairs);
  bool sheared = false;
  for (const Vec3& f : a.shear_force)
    sheared = sheared || f != Vec3::Zero();
  REQUIRE(sheared);
  CHECK(a.shear_force == b.shear_force); // bitwise
  const Packing pa = none.packing_by_id(), pb = morton.packing_by_id();
  double fmax = 0.0, dmax = 0.0;
  for (std::size_t i = 0; i < pa.particles.size(); ++i) {
    fmax = std::max(fmax, pa.particles.force[i].norm());
    dmax = std::max(dmax, (pa.particles.force[i] - pb.particles.force[i]).norm());
  }
  CHECK(dmax <= 1e-13 * fmax); // the same terms summed in another order: a few ulps of the largest
  const double smax = none.stats().stress.cwiseAbs().maxCoeff();
  CHECK((none.stats().stress - morton.stats().stress).cwiseAbs().maxCoeff() <= 1e-13 * smax);
}

TEST_CASE("a sorted run restarted from a snapshot continues bitwise", "[dem][order][io]") {
  // Reference: the uninterrupted sorted run. The restart computes the memory order of the last rebuild again
  // from the snapshot's reference positions, so both run the same operations on the same bits. In the
  // periodic cell, and in a box with walls (wall contacts and their shear history) with density scaling
  // (the scaled masses move with the particles; the snapshot keeps the flag).
  const bool walls = GENERATE(false, true);
  IntegrationParams params = with_order(walls ? SpatialOrder::hilbert : SpatialOrder::morton);
  params.density_scaling = walls;
  Simulation a(loose_packing(walls ? Boundary::walls : Boundary::periodic), ContactLaw{}, params);
  load(a, 4000, 500);
  if (walls) REQUIRE(!a.pair_state().wall_contacts.empty());
  const fs::path path = scratch("restart.h5");
  io::write_snapshot(path, a, {"restart", "scene"});
  Simulation b = io::restart(io::read_snapshot(path));
  REQUIRE(b.reordered());
  CHECK(std::ranges::equal(a.particle_ids(), b.particle_ids()));
  const std::int64_t before = a.rebuilds();
  a.run(3000);
  b.run(3000);
  CHECK(a.rebuilds() > before + 1);
  CHECK(a.rebuilds() == b.rebuilds());
  CHECK(std::ranges::equal(a.particle_ids(), b.particle_ids()));
  CHECK(testing::same_particles(a.particles(), b.particles()));
  CHECK(a.pair_state().pairs == b.pair_state().pairs);
  CHECK(a.pair_state().shear_force == b.pair_state().shear_force);
  CHECK(a.pair_state().wall_shear_force == b.pair_state().wall_shear_force);
  CHECK(a.stats().stress == b.stats().stress);
  CHECK(b.params().density_scaling == walls);
}

TEST_CASE("1 and 2 threads give bitwise identical sorted runs", "[dem][order][threads]") {
  // Reference: the 1-thread sorted run. The order is a function of the positions (ties by id), the pair
  // search and every sum have fixed orders: identical, not merely equal to round-off.
  const auto run_with = [](int threads) {
    omp_set_num_threads(threads);
    Simulation sim(loose_packing(), ContactLaw{}, with_order(SpatialOrder::morton));
    load(sim);
    return sim;
  };
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  const Simulation one = run_with(1);
  const Simulation two = run_with(2);
  parallel_min_items() = keep;
  omp_set_num_threads(omp_get_num_procs());
  REQUIRE(one.stats().contacts > 0);
  CHECK(one.rebuilds() > 2);
  CHECK(std::ranges::equal(one.particle_ids(), two.particle_ids()));
  CHECK(one.stats().stress == two.stats().stress);
  CHECK(testing::same_particles(one.particles(), two.particles()));
  CHECK(one.pair_state().shear_force == two.pair_state().shear_force);
}
