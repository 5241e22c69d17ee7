#include "dem/spatial_order.hpp"

#include "core/enum_names.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace wetdem::dem {

namespace {
constexpr EnumNames<SpatialOrder, 3> spatial_order_names{
    "spatial order",
    {{{SpatialOrder::none, "none"}, {SpatialOrder::morton, "morton"}, {SpatialOrder::hilbert, "hilbert"}}}};

constexpr int key_bits = 21; // per axis
constexpr double grid_cells = 2097152.0; // 2^21

// The grid cell of x along each axis.
std::array<std::uint32_t, 3> grid_cell(const Vec3& x, const Vec3& lo, const Vec3& extent) {
  std::array<std::uint32_t, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const double u = extent[k] > 0.0 ? (x[k] - lo[k]) / extent[k] * grid_cells : 0.0;
    c[k] = static_cast<std::uint32_t>(std::clamp(u, 0.0, grid_cells - 1.0));
  }
  return c;
}

// The 21 low bits of v spread to every third bit.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffffULL;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
} // namespace

SpatialOrder parse_spatial_order(const std::string& name) {
  return spatial_order_names.parse(name);
}
std::string to_string(SpatialOrder o) {
  return std::string(spatial_order_names.name(o));
}

std::uint64_t morton_key(const Vec3& x, const Vec3& lo, const Vec3& extent) {
  const auto c = grid_cell(x, lo, extent);
  std::uint64_t key = 0;
  for (int k = 0; k < 3; ++k)
    key |= spread_bits(c[k]) << k;
  return key;
}

std::uint64_t hilbert_key(const Vec3& x, const Vec3& lo, const Vec3& extent) {
  auto X = grid_cell(x, lo, extent);
  // Skilling's AxesToTranspose: undo the excess work, then Gray-encode.
  for (std::uint32_t q = 1u << (key_bits - 1); q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i)
      if (X[i] & q) {
        X[0] ^= p; // invert
      } else {     // exchange
        const std::uint32_t t = (X[0] ^ X[i]) & p;
        X[0] ^= t;
        X[i] ^= t;
      }
  }
  for (int i = 1; i < 3; ++i)
    X[i] ^= X[i - 1];
  std::uint32_t t = 0;
  for (std::uint32_t q = 1u << (key_bits - 1); q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  std::uint64_t key = 0; // the transposed index, most significant bit of X[0] first
  for (int b = key_bits - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i)
      key = key << 1 | (((X[i] ^ t) >> b) & 1u);
  return key;
}

std::vector<std::uint32_t> curve_order(std::span<const Vec3> position, std::span<const std::uint32_t> ids,
                                       SpatialOrder curve) {
  const std::size_t n = position.size();
  if (n == 0) return {};
  Vec3 lo = position[0], hi = position[0];
  for (const Vec3& x : position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const Vec3 extent = hi - lo;
  struct Entry {
    std::uint64_t key;
    std::uint32_t id, index;
  };
  std::vector<Entry> e(n);
  for (std::size_t i = 0; i < n; ++i)
    e[i] = {curve == SpatialOrder::hilbert ? hilbert_key(position[i], lo, extent)
                                           : morton_key(position[i], lo, extent),
            ids[i], static_cast<std::uint32_t>(i)};
  std::sort(e.begin(), e.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.id < b.id; // ids are distinct: a total order
  });
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k)
    order[k] = e[k].index;
  return order;
}

std::vector<std::uint32_t> inverse_permutation(std::span<const std::uint32_t> order) {
  std::vector<std::uint32_t> inv(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    inv[order[k]] = static_cast<std::uint32_t>(k);
  return inv;
}

void apply_order(Particles& p, std::span<const std::uint32_t> order) {
  apply_order(p.position, order);
  apply_order(p.velocity, order);
  apply_order(p.angular_velocity, order);
  apply_order(p.force, order);
  apply_order(p.torque, order);
  apply_order(p.radius, order);
  apply_order(p.mass, order);
  apply_order(p.inertia, order);
  apply_order(p.fixed, order);
}

} // namespace wetdem::dem
