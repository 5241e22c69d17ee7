#include "dem/spatial_order.hpp"

#include "core/enum_names.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::dem {

namespace {
constexpr EnumNames<SpatialOrder, 2> spatial_order_names{
    "spatial order", {{{SpatialOrder::none, "none"}, {SpatialOrder::morton, "morton"}}}};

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
  constexpr double cells = 2097152.0; // 2^21
  std::uint64_t key = 0;
  for (int k = 0; k < 3; ++k) {
    const double u = extent[k] > 0.0 ? (x[k] - lo[k]) / extent[k] * cells : 0.0;
    const auto c = static_cast<std::uint64_t>(std::clamp(u, 0.0, cells - 1.0));
    key |= spread_bits(c) << k;
  }
  return key;
}

std::vector<std::uint32_t> morton_order(std::span<const Vec3> position, std::span<const std::uint32_t> ids) {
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
    e[i] = {morton_key(position[i], lo, extent), ids[i], static_cast<std::uint32_t>(i)};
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
