// The packing of the wetdem/LAMMPS benchmark (bench/lammps/run.sh) as a LAMMPS data file:
//   lammps_data --packing P.txt --out P.data [--density 2650] [--young 50e6]
// atom_style sphere ("id type diameter density x y z"), one atom type, SI units, the packing's periodic cell
// as the box [0, L). Prints the variables the LAMMPS input needs to run wetdem's contact law as closely as
// gran/hooke/history allows (one constant stiffness): dt = 0.3 min sqrt(m / (2 E r)) (wetdem's rule), the
// Verlet skin 0.1 mean radius (wetdem's default), kn = 2 E R1 R2 / (R1 + R2) of two mean-radius spheres
// (eq. (1) at the mean size).
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "packing_text.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

int main(int argc, char** argv) {
  using namespace wetdem;
  CLI::App app{"A packing text file as a LAMMPS data file (atom_style sphere)"};
  std::string packing_file, out;
  double density = 2650.0, young = 50e6;
  app.add_option("--packing", packing_file, "packing text file (bench/yade/packing_text.hpp)")->required();
  app.add_option("--out", out, "LAMMPS data file")->required();
  app.add_option("--density", density, "kg/m^3")->capture_default_str();
  app.add_option("--young", young, "contact modulus E of eq. (1), Pa")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const dem::Packing p = bench::read_packing_text(packing_file);
    const dem::Vec3& L = p.cell.lengths();
    const std::size_t n = p.particles.size();
    std::string text = "LAMMPS data file: wetdem packing " + packing_file + " (SI units)\n\n" +
                       std::to_string(n) + " atoms\n1 atom types\n\n0 " + bench::exact(L.x()) + " xlo xhi\n0 " +
                       bench::exact(L.y()) + " ylo yhi\n0 " + bench::exact(L.z()) + " zlo zhi\n\nAtoms # sphere\n\n";
    double dt = INFINITY;
    for (std::size_t k = 0; k < n; ++k) {
      const dem::Vec3 x = p.cell.wrap(p.particles.position[k]);
      const double r = p.particles.radius[k];
      text += std::to_string(k + 1) + " 1 " + bench::exact(2.0 * r) + ' ' + bench::exact(density) + ' ' +
              bench::exact(x.x()) + ' ' + bench::exact(x.y()) + ' ' + bench::exact(x.z()) + '\n';
      const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * density;
      dt = std::min(dt, 0.3 * std::sqrt(m / (2.0 * young * r)));
    }
    io::write_text_atomically(out, text);
    const double mean_r = std::accumulate(p.particles.radius.begin(), p.particles.radius.end(), 0.0) /
                          static_cast<double>(n);
    const double kn = young * mean_r; // 2 E r r / (r + r)
    const double meff = 0.5 * 4.0 / 3.0 * std::numbers::pi * mean_r * mean_r * mean_r * density;
    // variables for in.granular: dt, skin, kn, kt = 0.4 kn, gamman = 0.3 sqrt(kn / meff) (1/s), gammat
    std::printf("dt %.17g\nskin %.17g\nkn %.17g\nkt %.17g\ngamman %.17g\ngammat %.17g\n", dt, 0.1 * mean_r, kn,
                0.4 * kn, 0.3 * std::sqrt(kn / meff), 0.15 * std::sqrt(kn / meff));
  } catch (const InputError& e) {
    std::fprintf(stderr, "lammps_data: %s\n", e.what());
    return 2;
  }
  return 0;
}
