#include "detection_range.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::bench {

double bridge_gap_ratio(std::span<const double> radius, const capillary::BridgeNetwork& net) {
  double ratio = 0.0;
  for (std::size_t k = 0; k < net.size(); ++k) {
    const double sum = radius[static_cast<std::size_t>(net.ends.i[k])] + radius[static_cast<std::size_t>(net.ends.j[k])];
    ratio = std::max(ratio, (net.branch[k].norm() - sum) / sum);
  }
  return ratio;
}

double rupture_gap_ratio(const bridge::BridgeLaw& law, double r_min, double r_max, double suction,
                         const capillary::CapillarySettings& s) {
  constexpr int nodes = 33;
  const auto node = [&](int k) { return r_min * std::pow(r_max / r_min, k / double(nodes - 1)); };
  double ratio = 0.0;
  for (int a = 0; a < nodes; ++a)
    for (int b = a; b < nodes; ++b) {
      const double r1 = node(a), r2 = node(b);
      ratio = std::max(ratio, law.rupture_gap(r1, r2, suction, s.contact_angle, s.surface_tension) / (r1 + r2));
    }
  return ratio;
}

} // namespace wetdem::bench
