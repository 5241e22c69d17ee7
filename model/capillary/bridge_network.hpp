#pragma once
// Liquid bridges on a packing at one suction: which pairs hold a bridge (wetting or drying path), the bridge
// law's volume, force and filling angles, fusion numbers, the fusion variant's forces and, for the paper's
// variant, the redistributed air volume (eq. 5). Structure of arrays, one entry per existing bridge.
#include "bridge/law.hpp"
#include "capillary/air_redistribution.hpp"
#include "capillary/fusion.hpp"
#include "capillary/fusion_regularised.hpp"

#include <numbers>
#include <span>
#include <vector>

namespace wetdem::capillary {

// Candidate pairs from the neighbour search: i < j, branch = x_j - x_i (periodic minimum image).
struct CandidatePairs {
  std::vector<int> i, j;
  std::vector<Eigen::Vector3d> branch;
  std::size_t size() const { return i.size(); }
  void clear();
  void push_back(int pi, int pj, const Eigen::Vector3d& l);
};

// Wetting path: bridges form only at contacts (gap <= 0). Drying path: every pair within the rupture gap
// holds a bridge (the bridges formed when wet persist until they rupture).
enum class WettingPath { drying, wetting };
WettingPath parse_wetting_path(const std::string& name);
std::string to_string(WettingPath p);

// Which pairs may hold a bridge on the drying path (scene key [bridges] network).
enum class BridgeNetworkRule {
  within_rupture, // every pair within its rupture gap (the bridges formed when wet persist until rupture)
  // Emulates Yade 2023.02a with createDistantMeniscii = false: Law2_ScGeom_CapillaryPhys_Capillarity creates
  // a meniscus only on an interaction whose spheres touch (penetration depth >= 0), then keeps computing it
  // while the spheres separate until the law finds no bridge (past rupture), where the interaction is erased.
  // Here: a bridge forms only at a contact (gap within the contact tolerance) and is kept by the builder
  // (NetworkBuilder's held pairs) while it exists; once ruptured it forms again only at a new contact.
  contacts,
};
BridgeNetworkRule parse_bridge_network_rule(const std::string& name);
std::string to_string(BridgeNetworkRule r);

struct CapillarySettings {
  FusionVariant variant = FusionVariant::paper;
  BridgeNetworkRule network = BridgeNetworkRule::within_rupture;
  FusionAngleRule angle_rule = FusionAngleRule::own; // the fusion test's filling angles (fusion.hpp)
  // The band of the regularised rules, rad (fusion_regularised.hpp); the other rules do not read it.
  double fusion_band = default_fusion_band_deg * std::numbers::pi / 180.0;
  WettingPath path = WettingPath::drying;
  double contact_angle = 0.0;      // rad
  double surface_tension = 0.0728; // N/m
  // Pairs whose surface gap is within this fraction of the smaller radius count as touching (gap 0): lattice
  // positions carry round-off of order 1e-16 r, which must not decide whether a contact exists.
  double contact_tolerance = 1e-9;
};

struct BridgeNetwork {
  BridgeEnds ends;                     // particles, unit normals, filling angles per end
  std::vector<Eigen::Vector3d> branch; // l = x_j - x_i
  std::vector<double> pendular_volume; // V_m from the law, m^3
  std::vector<double> added_volume;    // V_a from eq. (5) (rules that redistribute air), m^3
  std::vector<double> pendular_force;  // F from the law, N
  std::vector<double> force;           // F after the fusion variant, N (attractive)
  std::vector<int> fusion;             // m_i, the paper's count of overlapping caps
  std::vector<double> fusion_weight;   // m_eff of a regularised rule (fusion_regularised.hpp); else empty
  AirRedistribution air;               // totals of eq. (5) (flooded fraction 0 unless the rule redistributes)
  // The fusion number the rule uses: m_eff for a regularised rule, else m.
  double fusion_number(std::size_t k) const {
    return fusion_weight.empty() ? static_cast<double>(fusion[k]) : fusion_weight[k];
  }
  std::size_t size() const { return ends.size(); }
};

// The neighbour-search range (surface gap) that finds every pair able to hold a bridge at this suction:
// 0 on the wetting path, the rupture gap of the two largest spheres on the drying path.
double bridge_search_range(const bridge::BridgeLaw& law, double largest_radius, double suction,
                           const CapillarySettings& s);

// All bridges at `suction` (Pa) over the candidate pairs. `max_me` is MaxMe of eq. (5); `pore_volume` V_V.
// Overlapping spheres (gap < 0, DEM contacts) are given the bridge of touching spheres (gap 0).
BridgeNetwork build_bridge_network(const bridge::BridgeLaw& law, std::span<const double> radius,
                                   const CandidatePairs& pairs, double suction, const CapillarySettings& s,
                                   double max_me, double pore_volume);

// Only what the forces need (law, fusion, eq. 6): no eq. (5) volumes (`air` and `added_volume` stay empty).
// The DEM hook calls this every step; the records of the relaxed state use build_bridge_network.
BridgeNetwork build_bridge_forces(const bridge::BridgeLaw& law, std::span<const double> radius,
                                  const CandidatePairs& pairs, double suction, const CapillarySettings& s);

// MaxMe taken automatically: the mean fusion number of the packing at saturation, i.e. every contact holding
// a bridge whose filling angles take their zero-suction value theta0 = 2 atan(1/2) (eq. 11 at Su = 0, 53.13
// deg) on both particles. Simple cubic: 4 neighbours at 90 deg on each end, MaxMe = 8 (the paper's value);
// close-packed (fcc): 6 neighbours within 106 deg on each end, MaxMe = 12. At least 1.
double saturation_fusion_number(std::span<const double> radius, const CandidatePairs& contacts);

// Capillary forces on the particles: f_i += F n, f_j -= F n (attraction along the branch vector).
void add_capillary_forces(const BridgeNetwork& net, std::span<Eigen::Vector3d> force);
// The same, particles in parallel through `incidence` (the incidence of net's bridges, e.g.
// NetworkBuilder::incidence() after building net): each particle's sum in bridge order, so bitwise the serial
// loop's for any thread count. InputError if the incidence does not fit the network.
void add_capillary_forces(const BridgeNetwork& net, const BridgeIncidence& incidence,
                          std::span<Eigen::Vector3d> force);

} // namespace wetdem::capillary
