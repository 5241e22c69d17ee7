#include "capillary/water_state.hpp"

namespace wetdem::capillary {

Eigen::Matrix3d capillary_stress(const BridgeNetwork& net, double total_volume) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < net.size(); ++k)
    s += net.force[k] * net.branch[k] * net.ends.normal[k].transpose();
  return s / total_volume;
}

SuctionRecord record_suction_step(const BridgeNetwork& net, const PackingVolumes& vol, double suction,
                                  double coordination) {
  SuctionRecord r;
  r.suction = suction;
  r.saturation = net.air.saturation();
  const double water = r.saturation * vol.pore_volume();
  r.water_content = water / (vol.specific_gravity * vol.solid_volume);
  r.volumetric_water_content = water / vol.total_volume;
  r.capillary_stress = capillary_stress(net, vol.total_volume);
  r.suction_stress = r.capillary_stress.trace() / 3.0;
  r.mean_fusion_number = net.fusion_weight.empty()
                             ? mean_fusion_number(net.fusion)
                             : mean_fusion_number(std::span<const double>(net.fusion_weight));
  r.bridges = net.size();
  r.porosity = vol.porosity();
  r.coordination = coordination;
  r.flooded_fraction = net.air.flooded_fraction;
  r.overfilled = net.air.overfilled;
  return r;
}

} // namespace wetdem::capillary
