#include "capillary/bridge_network.hpp"

#include "capillary/network_builder.hpp"
#include "closedform/toroidal_touching.hpp"
#include "core/enum_names.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace wetdem::capillary {

void CandidatePairs::clear() {
  i.clear();
  j.clear();
  branch.clear();
}

void CandidatePairs::push_back(int pi, int pj, const Eigen::Vector3d& l) {
  i.push_back(pi);
  j.push_back(pj);
  branch.push_back(l);
}

// One row a name (core/enum_names.hpp).
constexpr EnumNames<WettingPath, 2> wetting_path_names{
    "path", {{{WettingPath::drying, "drying"}, {WettingPath::wetting, "wetting"}}}};
constexpr EnumNames<BridgeNetworkRule, 2> network_rule_names{
    "bridge network",
    {{{BridgeNetworkRule::within_rupture, "within-rupture"}, {BridgeNetworkRule::contacts, "contacts"}}}};

WettingPath parse_wetting_path(const std::string& name) {
  return wetting_path_names.parse(name);
}
BridgeNetworkRule parse_bridge_network_rule(const std::string& name) {
  return network_rule_names.parse(name);
}
std::string to_string(WettingPath p) {
  return std::string(wetting_path_names.name(p));
}
std::string to_string(BridgeNetworkRule r) {
  return std::string(network_rule_names.name(r));
}

double bridge_search_range(const bridge::BridgeLaw& law, double largest_radius, double suction,
                           const CapillarySettings& s) {
  if (s.path == WettingPath::wetting) return 0.0;
  return law.rupture_gap(largest_radius, largest_radius, suction, s.contact_angle, s.surface_tension);
}

BridgeNetwork build_bridge_forces(const bridge::BridgeLaw& law, std::span<const double> radius,
                                  const CandidatePairs& pairs, double suction, const CapillarySettings& s) {
  BridgeNetwork net;
  NetworkBuilder().build_forces(law, radius, pairs, suction, s, net);
  return net;
}

BridgeNetwork build_bridge_network(const bridge::BridgeLaw& law, std::span<const double> radius,
                                   const CandidatePairs& pairs, double suction, const CapillarySettings& s,
                                   double max_me, double pore_volume) {
  BridgeNetwork net;
  NetworkBuilder().build(law, radius, pairs, suction, s, max_me, pore_volume, net);
  return net;
}

double saturation_fusion_number(std::span<const double> radius, const CandidatePairs& contacts) {
  const double theta0 = closedform::zero_suction_filling_angle();
  BridgeEnds ends;
  for (std::size_t k = 0; k < contacts.size(); ++k)
    ends.push_back(contacts.i[k], contacts.j[k], contacts.branch[k].normalized(), theta0, theta0);
  const std::vector<int> m = fusion_numbers(radius.size(), ends);
  return std::max(1.0, mean_fusion_number(m));
}

void add_capillary_forces(const BridgeNetwork& net, const BridgeIncidence& incidence,
                          std::span<Eigen::Vector3d> force) {
  const auto n = static_cast<std::int64_t>(incidence.offset.empty() ? 0 : incidence.offset.size() - 1);
  require_input(incidence.end.size() == 2 * net.size() && static_cast<std::size_t>(n) <= force.size(),
                "bridge incidence", static_cast<double>(incidence.end.size()),
                "must be the incidence of this network's bridges on these particles");
#pragma omp parallel for schedule(static) if (dem::go_parallel(net.size()))
  for (std::int64_t p = 0; p < n; ++p) { // each particle in bridge order: the serial loop's sums
    Eigen::Vector3d fp = force[static_cast<std::size_t>(p)]; // a local sum: kept in registers
    for (std::uint32_t x = incidence.offset[static_cast<std::size_t>(p)];
         x < incidence.offset[static_cast<std::size_t>(p) + 1]; ++x) {
      const std::uint32_t e = incidence.end[x], k = e / 2;
      // fp - f is fp + (-f) exactly: the sign bit flipped on a j end (-f exactly), no branch on the end.
      const Eigen::Vector3d f = net.force[k] * net.ends.normal[k];
      const std::uint64_t sign = static_cast<std::uint64_t>(e & 1U) << 63;
      fp += Eigen::Vector3d(std::bit_cast<double>(std::bit_cast<std::uint64_t>(f.x()) ^ sign),
                            std::bit_cast<double>(std::bit_cast<std::uint64_t>(f.y()) ^ sign),
                            std::bit_cast<double>(std::bit_cast<std::uint64_t>(f.z()) ^ sign));
    }
    force[static_cast<std::size_t>(p)] = fp;
  }
}

void add_capillary_forces(const BridgeNetwork& net, std::span<Eigen::Vector3d> force) {
  for (std::size_t k = 0; k < net.size(); ++k) { // serial: deterministic accumulation order
    const Eigen::Vector3d f = net.force[k] * net.ends.normal[k];
    force[static_cast<std::size_t>(net.ends.i[k])] += f;
    force[static_cast<std::size_t>(net.ends.j[k])] -= f;
  }
}

} // namespace wetdem::capillary
