#pragma once
// What a suction step records (the CSV columns of `wetdem run` and more): degree of saturation, water
// contents, the capillary stress tensor sigma_cap = (1/V) sum F l (x) n (Scholtes et al. 2009, Love-Weber
// form of the bridge forces; tension positive) and its mean, the suction stress.
#include "capillary/bridge_network.hpp"

#include <Eigen/Core>

namespace wetdem::capillary {

struct PackingVolumes {
  double total_volume = 0.0;      // V, m^3 (periodic cell or box)
  double solid_volume = 0.0;      // V_s = sum 4/3 pi r^3 (contact lenses neglected), m^3
  double specific_gravity = 2.65; // G_s = rho_s / rho_w
  double pore_volume() const { return total_volume - solid_volume; }
  double porosity() const { return pore_volume() / total_volume; }
};

struct SuctionRecord {
  double suction = 0.0;                  // Pa
  double saturation = 0.0;               // Sr = V_w / V_V
  double water_content = 0.0;            // w = V_w / (G_s V_s) (gravimetric)
  double volumetric_water_content = 0.0; // V_w / V
  double suction_stress = 0.0;           // tr(sigma_cap) / 3, Pa
  Eigen::Matrix3d capillary_stress = Eigen::Matrix3d::Zero();
  double mean_fusion_number = 0.0; // Me (the mean of m_eff under a regularised rule)
  std::size_t bridges = 0;
  double porosity = 0.0;
  double coordination = 0.0;     // mechanical contacts per particle (2 N_c / N)
  double flooded_fraction = 0.0; // f of eq. (5)
  bool overfilled = false;       // pendular volumes alone exceed the pores
  // Relaxed skeleton only: the DEM steps this suction took, whether equilibrium was reached, and the mean
  // stress of the packing (contacts + bridges, compression positive) at the end.
  std::int64_t relaxation_steps = 0;
  bool equilibrium = true;
  double mean_stress = 0.0;
  // Relaxed skeleton only (0 on a fixed one): dem::RelaxResult's unbalanced force ratio and kinetic/elastic
  // energy ratio at the end of the step's relaxation, and the smallest unbalanced force ratio at a check.
  double unbalanced_force = 0.0;
  double kinetic_ratio = 0.0;
  double min_unbalanced_force = 0.0;
};

// sigma_cap = (1/V) sum_b F_b l_b (x) n_b, summed in bridge order (deterministic).
Eigen::Matrix3d capillary_stress(const BridgeNetwork& net, double total_volume);

SuctionRecord record_suction_step(const BridgeNetwork& net, const PackingVolumes& vol, double suction,
                                  double coordination);

} // namespace wetdem::capillary
