#include "scene/size_distribution.hpp"

#include "core/errors.hpp"
#include "hydraulics/kozeny_carman.hpp"

#include <cmath>

namespace wetdem::scene {

dem::SizeDistribution size_distribution(const PackingSpec& p) {
  require_input(p.kind == PackingSpec::Kind::random, "[packing] kind", 0.0,
                "a PSD belongs to kind = \"random\"");
  return p.psd == "beta" ? dem::SizeDistribution::beta(p.d_min, p.d_max, p.beta_a, p.beta_b)
                         : dem::SizeDistribution::sieve(p.sieve);
}

double specific_surface(const PackingSpec& p) {
  if (p.kind == PackingSpec::Kind::snapshot)
    throw InputError("[packing] kind = \"snapshot\" (" + p.snapshot_file +
                     "): the specific surface needs the PSD; give the scene that prepared the snapshot");
  if (p.kind == PackingSpec::Kind::file) { // the file's spheres: surface / volume = 3 sum r^2 / sum r^3
    double r2 = 0.0, r3 = 0.0;
    for (double r : io::read_packing_file(p.from_file.path, p.from_file.format).radius) {
      r2 += r * r;
      r3 += r * r * r;
    }
    return 3.0 * r2 / (r3 * p.from_file.unit);
  }
  if (p.kind != PackingSpec::Kind::random) return 6.0 / p.diameter;
  const dem::SizeDistribution psd = size_distribution(p);
  constexpr int fractions = 64;
  std::vector<double> sizes, passing;
  for (int k = 0; k <= fractions; ++k) {
    const double d = psd.dmin() * std::pow(psd.dmax() / psd.dmin(), static_cast<double>(k) / fractions);
    sizes.push_back(d);
    passing.push_back(k == 0 ? 0.0 : k == fractions ? 1.0 : psd.passing(d));
  }
  return hydraulics::specific_surface_from_psd(sizes, passing);
}

} // namespace wetdem::scene
