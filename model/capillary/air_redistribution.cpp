#include "capillary/air_redistribution.hpp"

#include "core/errors.hpp"

#include <algorithm>

namespace wetdem::capillary {

double AirRedistribution::saturation() const {
  if (overfilled || flooded_fraction >= 1.0) return 1.0; // no air left (overfilled: flagged, see header)
  const double sp = pendular_water / pore_volume;
  return std::min(1.0, sp + flooded_fraction * (1.0 - sp)); // min: a round-off guard only (<= 1 ulp)
}

AirRedistribution redistribute_air(std::span<const double> pendular_volume, std::span<const int> fusion,
                                   double pore_volume, double max_me) {
  AirRedistribution r;
  redistribute_air(pendular_volume, std::optional(fusion), pore_volume, max_me, r);
  return r;
}

namespace {
// The pendular totals into r; true if there is a redistribution to do.
bool pendular_totals(std::span<const double> pendular_volume, std::size_t fusion_size, bool has_fusion,
                     double pore_volume, double max_me, AirRedistribution& r) {
  require_positive("pore volume", pore_volume);
  require_input(max_me >= 1.0, "max_me", max_me, "MaxMe must be >= 1");
  if (has_fusion && pendular_volume.size() != fusion_size)
    require_input(false, "fusion numbers", static_cast<double>(fusion_size), "one per bridge");
  r.pore_volume = pore_volume;
  r.pendular_water = 0.0;
  for (double v : pendular_volume)
    r.pendular_water += v;
  r.overfilled = r.pendular_water > pore_volume;
  r.remaining_air = r.overfilled ? 0.0 : pore_volume - r.pendular_water;
  const std::size_t nb = pendular_volume.size();
  r.added_volume.assign(nb, 0.0);
  r.flooded_fraction = 0.0;
  return nb != 0 && has_fusion;
}

// Eq. (5), normalised per bridge (header), over fusion numbers of type M (int or double).
template <class M> void added_volumes(std::span<const M> fusion, double max_me, AirRedistribution& r) {
  const std::size_t nb = fusion.size();
  double share_sum = 0.0; // sum_i min(m_i, MaxMe) / MaxMe
  for (std::size_t k = 0; k < nb; ++k) {
    const double share = std::min(static_cast<double>(fusion[k]), max_me) / max_me;
    share_sum += share;
    r.added_volume[k] = r.remaining_air * share / static_cast<double>(nb); // eq. (5), normalised per bridge
  }
  r.flooded_fraction = share_sum / static_cast<double>(nb);
}
} // namespace

void redistribute_air(std::span<const double> pendular_volume, std::optional<std::span<const int>> fusion,
                      double pore_volume, double max_me, AirRedistribution& r) {
  if (pendular_totals(pendular_volume, fusion ? fusion->size() : 0, fusion.has_value(), pore_volume, max_me,
                      r))
    added_volumes(*fusion, max_me, r);
}

void redistribute_air(std::span<const double> pendular_volume, std::span<const double> fusion,
                      double pore_volume, double max_me, AirRedistribution& r) {
  if (pendular_totals(pendular_volume, fusion.size(), true, pore_volume, max_me, r))
    added_volumes(fusion, max_me, r);
}

} // namespace wetdem::capillary
