#pragma once
// "Redistribution of air volume", Wang & Li (2015) eq. (5), with its normalisation made explicit.
//
// Eq. (5) as printed, V_a^i = (V_V - sum_j V_m^j) * m_i / MaxMe, hands every fully fused bridge (m_i = MaxMe)
// the whole remaining air volume: summed over N_b bridges that is N_b times the air, Sr >> 1. We read the
// share m_i / MaxMe as a share of the air PER BRIDGE:
//
//   V_a^i = A * min(m_i, MaxMe) / (MaxMe * N_b),   A = max(0, V_V - sum_j V_m^j)   (the remaining air)
//
// so the flooded fraction of the remaining air is f = <min(m, MaxMe)> / MaxMe in [0, 1] (the mean relative
// fusion number), handed to the bridges in proportion to their fusion numbers. Then
//   - a fully fused simple cubic packing (every m_i = MaxMe = 8) is exactly saturated: f = 1, Sr = 1;
//   - Sr = S_p + f (1 - S_p) <= 1 for any packing with pendular saturation S_p <= 1;
//   - with no fusion f = 0 and the pendular state is unchanged.
// If the pendular bridges alone already exceed the pore volume (S_p > 1, overlapping menisci counted twice),
// no air is left to redistribute (A = 0): Sr is taken as 1 and the state is flagged as overfilled; the flag
// goes into every record and `wetdem run` warns on stderr, so the clamp is never silent.
#include <optional>
#include <span>
#include <vector>

namespace wetdem::capillary {

struct AirRedistribution {
  std::vector<double> added_volume; // V_a^i per bridge, m^3
  double flooded_fraction = 0.0;    // f
  double pendular_water = 0.0;      // sum_j V_m^j, m^3
  double remaining_air = 0.0;       // A, m^3
  bool overfilled = false;          // sum_j V_m^j > V_V
  double saturation() const;        // Sr = S_p + f (1 - S_p), exactly 1 when f = 1
  double pore_volume = 0.0;
};

AirRedistribution redistribute_air(std::span<const double> pendular_volume, std::span<const int> fusion,
                                   double pore_volume, double max_me);

// The same into `r`, reusing its storage. Without `fusion` (nullopt: the variants other than `paper`) every
// m_i counts as 0: nothing is added, f = 0, and the totals are those of the pendular bridges.
void redistribute_air(std::span<const double> pendular_volume, std::optional<std::span<const int>> fusion,
                      double pore_volume, double max_me, AirRedistribution& r);
// The same with real fusion numbers (m_eff of the smooth rule, fusion_regularised.hpp): integral values give
// the bits of the int overload.
void redistribute_air(std::span<const double> pendular_volume, std::span<const double> fusion,
                      double pore_volume, double max_me, AirRedistribution& r);

} // namespace wetdem::capillary
