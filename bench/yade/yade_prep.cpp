// Packings of the wetdem/Yade and wetdem/LAMMPS benchmarks (bench/yade/run.sh, bench/lammps/run.sh), written
// by wetdem as packing text files (packing_text.hpp):
//   yade_prep lattice --n N --radius R --out FILE     simple cubic n^3 lattice (dem::simple_cubic_lattice)
//   yade_prep random --n N --r-min A --r-max B [--solid-fraction F] [--seed S] --out FILE
//                                                     random loose packing, every sphere fixed
//   yade_prep relaxed --n N --r-min A --r-max B [--stress 10e3] [--seed S] [--tile KX,KY,KZ] --out FILE
//                                                     the loose packing expanded to a confining stress
//                                                     (radius expansion at 0.5 deg,
//                                                     dem::expand_radii_to_stress), then tiled KX x KY x KZ
//                                                     periodically (KX KY KZ N spheres)
//   yade_prep tile --packing P.txt --tile KX,KY,KZ --out FILE     a packing file tiled the same way
// Yade's capillary tables come from `wetdem bridge-yade-tables` (the one writer of that format).
#include "bench_packings.hpp"
#include "core/errors.hpp"
#include "dem/packing_lattice.hpp"
#include "dem/packing_random.hpp"
#include "dem/preparation.hpp"
#include "dem/psd.hpp"
#include "dem/simulation.hpp"
#include "packing_text.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <vector>

namespace {
using namespace wetdem;

dem::Packing loose(std::size_t n, double r_min, double r_max, double fraction, std::uint64_t seed) {
  dem::RandomPackingSpec spec;
  spec.count = n;
  spec.solid_fraction = fraction;
  spec.seed = seed;
  const auto psd = dem::SizeDistribution::beta(2.0 * r_min, 2.0 * r_max, 1.0, 1.0);
  return dem::random_loose_packing(psd, spec);
}

// Radius expansion (bench/bench_packings.hpp, the preparation of bench/capillary/bench_relaxed_step),
// reported.
dem::Packing expanded(dem::Packing start, double stress) {
  dem::PreparationResult r;
  dem::Packing p = bench::expanded_to_stress(std::move(start), stress, 400000, &r);
  std::printf("yade_prep: radius expansion to %g Pa: %s after %lld steps\n", stress,
              r.converged ? "converged" : "NOT converged", static_cast<long long>(r.steps));
  return p;
}

dem::Packing tiled(const dem::Packing& base, const std::vector<int>& k) {
  if (k.size() != 3 || *std::min_element(k.begin(), k.end()) < 1)
    throw InputError("--tile: expected KX,KY,KZ, each >= 1");
  return bench::tiled(base, k[0], k[1], k[2]);
}

void report(const dem::Packing& p) {
  const double porosity = 1.0 - p.particles.solid_volume() / p.cell.volume();
  const auto [lo, hi] = std::minmax_element(p.particles.radius.begin(), p.particles.radius.end());
  std::printf("yade_prep: %zu spheres, radii %.6g-%.6g m (ratio %.4g), porosity %.4f\n", p.particles.size(),
              *lo, *hi, *hi / *lo, porosity);
}
} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Packings of the wetdem/Yade and wetdem/LAMMPS benchmarks"};
  app.require_subcommand(1);

  int n = 10;
  std::vector<int> tile{1, 1, 1};
  double radius = 1e-4, r_min = 5e-5, r_max = 1e-4, fraction = 0.3, stress = 10e3;
  std::uint64_t seed = 1;
  std::string out, in;

  auto* lattice = app.add_subcommand("lattice", "simple cubic n^3 lattice of touching spheres");
  lattice->add_option("--n", n, "spheres per edge")->required();
  lattice->add_option("--radius", radius, "sphere radius (m)")->required();
  lattice->add_option("--out", out, "packing text file")->required();

  auto* random =
      app.add_subcommand("random", "random loose polydisperse packing (dem::random_loose_packing)");
  auto* relaxed = app.add_subcommand("relaxed", "random packing expanded to a confining stress, tiled");
  for (auto* sub : {random, relaxed}) {
    sub->add_option("--n", n, "number of spheres (before tiling)")->required();
    sub->add_option("--r-min", r_min, "smallest radius (m)")->required();
    sub->add_option("--r-max", r_max, "largest radius (m)")->required();
    sub->add_option("--solid-fraction", fraction, "initial solid volume fraction, <= 0.45")
        ->capture_default_str();
    sub->add_option("--seed", seed, "random seed")->capture_default_str();
    sub->add_option("--out", out, "packing text file")->required();
  }
  relaxed->add_option("--stress", stress, "confining stress of the radius expansion (Pa)")
      ->capture_default_str();
  relaxed->add_option("--tile", tile, "periodic copies along x, y, z")->delimiter(',')->expected(3);
  auto* tile_cmd = app.add_subcommand("tile", "a packing text file tiled periodically");
  tile_cmd->add_option("--packing", in, "packing text file")->required();
  tile_cmd->add_option("--tile", tile, "periodic copies along x, y, z")
      ->delimiter(',')
      ->expected(3)
      ->required();
  tile_cmd->add_option("--out", out, "packing text file")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    const std::size_t count = static_cast<std::size_t>(std::max(n, 0));
    dem::Packing p;
    if (lattice->parsed()) {
      p = dem::simple_cubic_lattice(n, radius);
    } else if (random->parsed()) {
      p = loose(count, r_min, r_max, fraction, seed);
    } else if (relaxed->parsed()) {
      p = tiled(expanded(loose(count, r_min, r_max, fraction, seed), stress), tile);
    } else {
      p = tiled(bench::read_packing_text(in), tile);
    }
    report(p);
    bench::write_packing_text(out, p);
  } catch (const InputError& e) {
    std::fprintf(stderr, "yade_prep: %s\n", e.what());
    return 2;
  }
  return 0;
}
