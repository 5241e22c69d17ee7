// Inputs of the wetdem/Yade capillary benchmark (bench/yade/run.sh), written by wetdem:
//   yade_prep lattice --n N --radius R --out FILE            simple cubic n^3 lattice
//   (dem::simple_cubic_lattice) yade_prep random --n N --r-min A --r-max B --solid-fraction F --seed S --out
//   FILE yade_prep tables --law toroidal --dir DIR [--distances 80 --pressures 350 --p-max 1e4]
// `tables` writes Yade's M(r=1) ... M(r=10) from a wetdem bridge law (format: bench/yade/README.md).
#include "bridge/law.hpp"
#include "bridge/yade_tables.hpp"
#include "core/errors.hpp"
#include "dem/packing_lattice.hpp"
#include "dem/packing_random.hpp"
#include "dem/psd.hpp"
#include "packing_text.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  using namespace wetdem;
  CLI::App app{"Inputs of the wetdem/Yade capillary benchmark"};
  app.require_subcommand(1);

  int n = 10;
  double radius = 1e-4, r_min = 5e-5, r_max = 1e-4, fraction = 0.3;
  std::uint64_t seed = 1;
  std::string out, dir, law_name = "toroidal", table_file;
  bridge::YadeTableGrid grid;

  auto* lattice = app.add_subcommand("lattice", "simple cubic n^3 lattice of touching spheres");
  lattice->add_option("--n", n, "spheres per edge")->required();
  lattice->add_option("--radius", radius, "sphere radius (m)")->required();
  lattice->add_option("--out", out, "packing text file")->required();

  auto* random =
      app.add_subcommand("random", "random loose polydisperse packing (dem::random_loose_packing)");
  random->add_option("--n", n, "number of spheres")->required();
  random->add_option("--r-min", r_min, "smallest radius (m)")->required();
  random->add_option("--r-max", r_max, "largest radius (m)")->required();
  random->add_option("--solid-fraction", fraction, "solid volume fraction, <= 0.45")->capture_default_str();
  random->add_option("--seed", seed, "random seed")->capture_default_str();
  random->add_option("--out", out, "packing text file")->required();

  auto* tables = app.add_subcommand("tables", "Yade capillary tables M(r=1) ... M(r=10) from a wetdem law");
  tables->add_option("--law", law_name, "bridge law name")->capture_default_str();
  tables->add_option("--table-file", table_file, "table law's HDF5 file (law = table)");
  tables->add_option("--dir", dir, "output directory")->required();
  tables->add_option("--distances", grid.distances, "D* blocks per file")->capture_default_str();
  tables->add_option("--pressures", grid.pressures, "P* values per block")->capture_default_str();
  tables->add_option("--p-max", grid.p_max, "largest P* = Su R2 / gamma")->capture_default_str();
  tables->add_flag("--quadratic-distances", grid.quadratic_distances,
                   "D* blocks spaced quadratically (dense at small gaps) instead of linearly");

  CLI11_PARSE(app, argc, argv);
  try {
    if (lattice->parsed()) {
      bench::write_packing_text(out, dem::simple_cubic_lattice(n, radius));
    } else if (random->parsed()) {
      dem::RandomPackingSpec spec;
      spec.count = static_cast<std::size_t>(std::max(n, 0));
      spec.solid_fraction = fraction;
      spec.seed = seed;
      const auto psd = dem::SizeDistribution::beta(2.0 * r_min, 2.0 * r_max, 1.0, 1.0);
      dem::Packing p = dem::random_loose_packing(psd, spec);
      p.particles.freeze_all();
      bench::write_packing_text(out, p);
    } else {
      std::filesystem::create_directories(dir);
      const auto law = bridge::make_bridge_law(law_name, {table_file});
      const bridge::YadeTableReport rep = bridge::write_yade_tables(*law, dir, grid);
      std::printf("yade_prep: wrote %s/M(r=1) ... M(r=10) from law %s: %ld rows, %ld grid points out of the "
                  "law's range left out\n",
                  dir.c_str(), law_name.c_str(), rep.rows, rep.out_of_range);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "yade_prep: %s\n", e.what());
    return 2;
  }
  return 0;
}
