// wetdem DEM steps on a packing text file, the wetdem side of the relaxed Yade benchmark (bench/yade/run.sh
// --relaxed) and of the LAMMPS benchmark (bench/lammps/run.sh, dry). Every sphere free in the file's fixed
// periodic cell; contact law eq. (1)-(3) with its defaults (E 50 MPa, ks/kn 0.4, 30 deg), density 2650,
// damping 0.7, dt = 0.3 min sqrt(m / 2 E r), Verlet skin 0.1 mean radius (IntegrationParams defaults).
// With --suction > 0: capillary bridges as DEM pair forces (capillary::CapillaryPairForces: drying path,
// every pair within rupture, the fusion variant), the setup of a relaxed suction test. Measures, on the state
// read from the file:
//   1. --warmup steps (not timed), then --steps steps: wall and CPU (process) seconds per step; the capillary
//      forces' own wall time per step (a timing wrapper around CapillaryPairForces::add);
//   2. with --relax: from the file's state again, steps until the unbalanced force ratio <= --unbalanced
//      (checked every 50 steps; the kinetic-energy criterion off, as in Yade's unbalancedForce() loop): one
//      SWCC point's relaxation, its steps (the first one included) and wall seconds (the first one, setup,
//      left out).
// Writes one CSV row (--out). Threads: OMP_NUM_THREADS. A benchmark program, not a test.
#include "bridge/law.hpp"
#include "capillary/capillary_forces.hpp"
#include "core/errors.hpp"
#include "dem/simulation.hpp"
#include "detection_range.hpp"
#include "io/atomic_file.hpp"
#include "packing_text.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <omp.h>
#include <vector>

namespace {
using namespace wetdem;

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu_now() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Forwards to the capillary forces and keeps their wall time (where a relaxed step's time goes).
class TimedForces final : public dem::ExtraPairForces {
public:
  explicit TimedForces(dem::ExtraPairForces& inner) : inner_(inner) {}
  double required_range() const override { return inner_.required_range(); }
  void add(const dem::ForceContext& ctx, dem::Particles& p, dem::StressAccumulator& stress) override {
    const double t0 = wall_now();
    inner_.add(ctx, p, stress);
    seconds += wall_now() - t0;
  }
  double force_magnitude_sum() const override { return inner_.force_magnitude_sum(); }
  std::size_t force_count() const override { return inner_.force_count(); }
  double seconds = 0.0;

private:
  dem::ExtraPairForces& inner_;
};

struct Options {
  std::string packing, out, law = "table", table_file, variant = "reduce";
  double suction = 0.0, unbalanced = 1e-2;
  long warmup = 50, steps = 200, max_relax_steps = 200000;
  long interleave = 0, block = 200, block_warmup = 20; // --interleave: rounds of 1 and N threads in turn
  bool relax = false;
  std::string balance = "timed"; // the DEM threads' pair split (dem/team_balance.hpp): timed or equal
};

struct Setup {
  std::unique_ptr<bridge::BridgeLaw> law;
  std::unique_ptr<capillary::CapillaryPairForces> bridges;
  std::unique_ptr<TimedForces> timed;
  std::unique_ptr<dem::Simulation> sim;
};

// Thread 0's fraction of the pairs in the lean steps (1 on one thread).
double split0(const dem::Simulation& sim) {
  const std::vector<double>& f = sim.team_balance().split;
  return f.empty() ? 1.0 / omp_get_max_threads() : f.front();
}

Setup make_setup(const Options& o, const dem::Packing& packing) {
  Setup s;
  dem::Packing free = packing;
  std::fill(free.particles.fixed.begin(), free.particles.fixed.end(), std::uint8_t{0});
  s.sim = std::make_unique<dem::Simulation>(std::move(free), dem::ContactLaw{});
  dem::TeamBalance balance;
  balance.timed = o.balance == "timed";
  s.sim->set_team_balance(balance);
  if (o.suction > 0) {
    s.law = bridge::make_bridge_law(o.law, {o.table_file});
    capillary::CapillarySettings cs;
    cs.variant = capillary::parse_fusion_variant(o.variant);
    s.bridges = std::make_unique<capillary::CapillaryPairForces>(*s.law, cs, o.suction,
                                                                 s.sim->particles().max_radius());
    s.timed = std::make_unique<TimedForces>(*s.bridges);
    s.sim->set_extra_forces(s.timed.get());
  }
  return s;
}

// --interleave K: K rounds, each `block` steps on 1 thread and then on N (OMP_NUM_THREADS), each block after
// `block_warmup` untimed steps on its thread count (the layout built, the caches filled), on the same
// simulation: both sides of a round meet the host in the same second. Prints each round's wall ms per step
// and speed-up, the speed-ups' minimum, median and maximum, and the ratio of each side's fastest block.
void interleave_threads(const Options& o, dem::Simulation& sim) {
  const int n = omp_get_max_threads();
  std::vector<double> ratio;
  double fastest[2] = {1e300, 1e300}; // the host's interference least: each side's fastest block
  for (long r = 0; r < o.interleave; ++r) {
    double ms[2];
    for (int side = 0; side < 2; ++side) {
      omp_set_num_threads(side == 0 ? 1 : n);
      sim.run(o.block_warmup);
      const double w0 = wall_now();
      sim.run(o.block);
      ms[side] = (wall_now() - w0) / static_cast<double>(o.block) * 1e3;
      fastest[side] = std::min(fastest[side], ms[side]);
    }
    ratio.push_back(ms[0] / ms[1]);
    std::printf("interleave: round %ld: 1 thread %.4f ms/step, %d threads %.4f ms/step, speed-up %.3f\n",
                r + 1, ms[0], n, ms[1], ratio.back());
  }
  omp_set_num_threads(n);
  std::sort(ratio.begin(), ratio.end());
  std::printf("interleave: %d threads / 1, %zu rounds: min %.3f, median %.3f, max %.3f\n", n, ratio.size(),
              ratio.front(), ratio[ratio.size() / 2], ratio.back());
  std::printf("interleave: fastest blocks: 1 thread %.4f ms/step, %d threads %.4f ms/step, speed-up %.3f\n",
              fastest[0], n, fastest[1], fastest[0] / fastest[1]);
}

int run(const Options& o) {
  const dem::Packing packing = bench::read_packing_text(o.packing);
  Setup s = make_setup(o, packing);
  s.sim->step();
  const std::size_t bridges_first = s.bridges ? s.bridges->force_count() : 0;
  s.sim->run(o.warmup);
  if (s.timed) s.timed->seconds = 0.0;
  const std::int64_t rebuilds0 = s.sim->rebuilds();
  const double w0 = wall_now(), c0 = cpu_now();
  s.sim->run(o.steps);
  const double wall = (wall_now() - w0) / static_cast<double>(o.steps);
  const double cpu = (cpu_now() - c0) / static_cast<double>(o.steps);
  const double capillary = s.timed ? s.timed->seconds / static_cast<double>(o.steps) : 0.0;
  const std::size_t bridges = s.bridges ? s.bridges->force_count() : 0;
  double rupture_ratio = 0.0; // Yade's detection range on this relaxed skeleton (detection_range.hpp)
  if (s.law) {
    const auto& radius = packing.particles.radius;
    const auto [lo, hi] = std::minmax_element(radius.begin(), radius.end());
    rupture_ratio = bench::rupture_gap_ratio(*s.law, *lo, *hi, o.suction, capillary::CapillarySettings{});
  }
  std::printf(
      "wetdem: %zu spheres, %d thread(s), Su %g Pa: %.4f ms/step wall (%.4f ms CPU), capillary forces "
      "%.4f ms/step; %zu bridges (%zu after the first step), %zu contacts, %zu list pairs, %lld "
      "rebuilds in the timed steps; %lld team re-splits (thread 0's fraction of the pairs %.3f); %lld team "
      "pauses (other threads without a core%s)\n",
      packing.particles.size(), omp_get_max_threads(), o.suction, wall * 1e3, cpu * 1e3, capillary * 1e3,
      bridges, bridges_first, s.sim->stats().contacts, s.sim->pair_state().pairs.size(),
      static_cast<long long>(s.sim->rebuilds() - rebuilds0), static_cast<long long>(s.sim->team_rebalances()),
      split0(*s.sim), static_cast<long long>(s.sim->team_pauses()),
      s.sim->team_watch_readable() ? "" : "; their delays could not be read");

  if (o.interleave > 0) interleave_threads(o, *s.sim);

  long relax_steps = 0;
  double relax_s = 0.0, relax_unbalanced = 0.0;
  int converged = 0;
  if (o.relax) {
    Setup r = make_setup(o, packing);
    dem::EquilibriumCriterion c;
    c.unbalanced_force = o.unbalanced;
    c.kinetic_ratio = 1e300; // off: Yade's loop tests the unbalanced force alone
    r.sim->step();           // the first step (pair list, bridges found) is setup, as in yade_relaxed.py
    const double t0 = wall_now();
    const dem::RelaxResult res = r.sim->relax(c, o.max_relax_steps);
    relax_s = wall_now() - t0;
    relax_steps = static_cast<long>(res.steps) + 1;
    relax_unbalanced = res.unbalanced_force;
    converged = res.converged ? 1 : 0;
    std::printf("wetdem: relaxation to unbalanced force %g: %s in %ld steps, %.3f s\n", o.unbalanced,
                converged ? "converged" : "NOT converged", relax_steps, relax_s);
  }
  char row[1024];
  std::snprintf(
      row, sizeof row,
      "particles,threads,suction_Pa,bridges_first_step,bridges,contacts,list_pairs,rebuilds,"
      "timed_steps,step_wall_s,step_cpu_s,capillary_s_per_step,relax_unbalanced,relax_steps,relax_s,"
      "relax_converged,relax_final_unbalanced,rupture_gap_ratio,team_rebalances,team_split0,team_pauses\n%zu,"
      "%d,"
      "%.17g,%zu,%zu,%zu,%zu,%lld,%ld,%.17g,%.17g,%.17g,%.17g,%ld,%.17g,%d,%.17g,%.17g,%lld,%.6f,%lld\n",
      packing.particles.size(), omp_get_max_threads(), o.suction, bridges_first, bridges,
      s.sim->stats().contacts, s.sim->pair_state().pairs.size(),
      static_cast<long long>(s.sim->rebuilds() - rebuilds0), o.steps, wall, cpu, capillary, o.unbalanced,
      relax_steps, relax_s, converged, relax_unbalanced, rupture_ratio,
      static_cast<long long>(s.sim->team_rebalances()), split0(*s.sim),
      static_cast<long long>(s.sim->team_pauses()));
  io::write_text_atomically(o.out, row);
  return 0;
}
} // namespace

int main(int argc, char** argv) {
  CLI::App app{"wetdem DEM steps on a packing text file (dry, or with capillary bridges)"};
  Options o;
  app.add_option("--packing", o.packing, "packing text file (bench/yade/packing_text.hpp)")->required();
  app.add_option("--out", o.out, "CSV written here (one row)")->required();
  app.add_option("--suction", o.suction, "Pa; 0 = dry DEM")->capture_default_str();
  app.add_option("--law", o.law, "bridge law")->capture_default_str();
  app.add_option("--table-file", o.table_file, "table law's HDF5 file (law = table)");
  app.add_option("--variant", o.variant, "fusion variant")->capture_default_str();
  app.add_option("--warmup", o.warmup, "untimed steps first")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--steps", o.steps, "timed steps")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--balance", o.balance, "the DEM threads' pair split: timed (re-split by speed) or equal")
      ->capture_default_str()
      ->check(CLI::IsMember({"timed", "equal"}));
  app.add_option("--interleave", o.interleave,
                 "after the timed steps, this many rounds of --block steps on 1 thread, then on all")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--block", o.block, "timed steps per side of an --interleave round")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--block-warmup", o.block_warmup, "untimed steps before each --interleave block")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--relax", o.relax, "also relax from the file's state to --unbalanced (one SWCC point)");
  app.add_option("--unbalanced", o.unbalanced, "unbalanced force ratio of --relax")->capture_default_str();
  app.add_option("--max-relax-steps", o.max_relax_steps, "step limit of --relax")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_dem_packing: %s\n", e.what());
    return 2;
  }
}
