#include "dem/packing_random.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace wetdem::dem {

namespace {
// Buckets of side >= the largest diameter: an overlap can only be with a sphere in the 27 buckets around.
class Buckets {
public:
  // Fewer than 3 buckets per side would visit one bucket twice: use a single bucket then.
  Buckets(double L, double dmax) : n_(bucket_count(L, dmax)), size_(L / n_) {
    cells_.resize(static_cast<std::size_t>(n_) * n_ * n_);
  }
  template <class Visit> bool any_near(const Vec3& x, Visit visit) const {
    const auto c = index(x);
    const int span = n_ >= 3 ? 1 : 0;
    for (int a = -span; a <= span; ++a)
      for (int b = -span; b <= span; ++b)
        for (int d = -span; d <= span; ++d) {
          const auto& cell = cells_[flat(c[0] + a, c[1] + b, c[2] + d)];
          for (std::uint32_t j : cell)
            if (visit(j)) return true;
        }
    return false;
  }
  void insert(const Vec3& x, std::uint32_t id) {
    const auto c = index(x);
    cells_[flat(c[0], c[1], c[2])].push_back(id);
  }

private:
  static int bucket_count(double L, double dmax) {
    const int n = static_cast<int>(std::floor(L / dmax));
    return n >= 3 ? n : 1;
  }
  std::array<int, 3> index(const Vec3& x) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = std::min(n_ - 1, static_cast<int>(x[k] / size_));
    return c;
  }
  std::size_t flat(int a, int b, int c) const {
    const auto w = [this](int v) { return ((v % n_) + n_) % n_; };
    return (static_cast<std::size_t>(w(a)) * n_ + w(b)) * n_ + w(c);
  }
  int n_;
  double size_;
  std::vector<std::vector<std::uint32_t>> cells_;
};
// Renumbers the spheres in the order of a grid of cells about one diameter wide (x slowest), so that
// neighbours in space are near in memory: the DEM's pair loops then stay in cache for large packings.
Packing spatially_sorted(const Packing& in) {
  const Particles& p = in.particles;
  const double cell = 2.0 * p.max_radius();
  const Vec3& L = in.cell.lengths();
  std::array<int, 3> n{};
  for (int k = 0; k < 3; ++k)
    n[k] = std::max(1, static_cast<int>(L[k] / cell));
  std::vector<std::pair<std::int64_t, std::uint32_t>> key(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::int64_t flat = 0;
    for (int k = 0; k < 3; ++k)
      flat = flat * n[k] + std::min(n[k] - 1, static_cast<int>(p.position[i][k] / L[k] * n[k]));
    key[i] = {flat, static_cast<std::uint32_t>(i)};
  }
  std::sort(key.begin(), key.end());
  Packing out{Particles{}, in.cell};
  out.particles.density = p.density;
  for (const auto& [flat, i] : key)
    out.particles.add(p.position[i], p.radius[i]);
  out.particles.set_density(p.density);
  return out;
}
} // namespace

Packing random_loose_packing(const SizeDistribution& psd, const RandomPackingSpec& spec) {
  require_input(spec.count >= 1, "particle count", static_cast<double>(spec.count), "must be >= 1");
  require_input(
      std::isfinite(spec.solid_fraction) && spec.solid_fraction > 0.0 && spec.solid_fraction <= 0.45,
      "initial solid fraction", spec.solid_fraction, "must be in (0, 0.45] (random sequential addition)");
  require_positive("solid density", spec.density);
  std::mt19937_64 rng(spec.seed);
  std::vector<double> d = psd.sample(spec.count, rng);
  std::sort(d.begin(), d.end(), std::greater<>());
  double vs = 0.0;
  for (double x : d)
    vs += sphere_volume(0.5 * x);
  const bool walls = spec.boundary == Boundary::walls;
  const double L = std::cbrt(vs / spec.solid_fraction) + (walls ? d.front() : 0.0);
  // Minimum image overlap checks need L >= 2 dmax.
  require_input(L >= 2.0 * d.front(), "particle count", static_cast<double>(spec.count),
                "too few spheres: the cell edge would be below twice the largest diameter");
  Packing pk{Particles{}, PeriodicCell(Vec3::Constant(L), spec.boundary)};
  pk.particles.density = spec.density;
  Buckets buckets(L, d.front());
  for (double di : d) {
    const double ri = 0.5 * di;
    bool placed = false;
    for (std::size_t t = 0; t < spec.attempts_per_sphere && !placed; ++t) {
      // Walls: the centre at least ri from every wall (box [0, L]); minimum_image_branch is then direct.
      const double lo = walls ? ri : 0.0, span = walls ? L - di : L;
      // Three named draws, z first: the order of constructor arguments is unspecified in C++ (GCC 12 drew z
      // first, Clang 14 x first), so the draws are sequenced here, in GCC's order that made every golden.
      const double z = lo + span * uniform01(rng);
      const double y = lo + span * uniform01(rng);
      const double xc = lo + span * uniform01(rng);
      const Vec3 x(xc, y, z);
      const bool overlaps = buckets.any_near(x, [&](std::uint32_t j) {
        const double reach = ri + pk.particles.radius[j];
        return pk.cell.minimum_image_branch(x, pk.particles.position[j]).squaredNorm() < reach * reach;
      });
      if (overlaps) continue;
      buckets.insert(x, static_cast<std::uint32_t>(pk.particles.add(x, ri)));
      placed = true;
    }
    require_input(placed, "initial solid fraction", spec.solid_fraction,
                  "random sequential addition could not place every sphere; lower it");
  }
  pk.particles.set_density(spec.density);
  return spatially_sorted(pk);
}

} // namespace wetdem::dem
