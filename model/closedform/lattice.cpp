#include "closedform/lattice.hpp"

#include "core/errors.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace wetdem::closedform {

using std::numbers::pi;

Packing parse_packing(const std::string& name) {
  return packing_names.parse(name);
}
ConstantsSource parse_constants(const std::string& name) {
  return constants_names.parse(name);
}
std::string to_string(Packing p) {
  return std::string(packing_names.name(p));
}
std::string to_string(ConstantsSource c) {
  return std::string(constants_names.name(c));
}

double Lattice::volume_per_sphere() const {
  return std::abs(primitive.determinant());
}
double Lattice::pore_volume_per_sphere() const {
  return volume_per_sphere() - 4.0 * pi / 3.0;
}
double Lattice::porosity() const {
  return pore_volume_per_sphere() / volume_per_sphere();
}

double Lattice::critical_filling_angle() const {
  double smallest = pi;
  for (std::size_t i = 0; i < contacts.size(); ++i)
    for (std::size_t j = i + 1; j < contacts.size(); ++j) {
      const double c = contacts[i].dot(contacts[j]) / (contacts[i].norm() * contacts[j].norm());
      smallest = std::min(smallest, std::acos(std::clamp(c, -1.0, 1.0)));
    }
  return 0.5 * smallest; // two caps of this half-angle meet when their axes are `smallest` apart
}

Lattice make_lattice(Packing p) {
  Lattice lat;
  if (p == Packing::simple_cubic) {
    lat.primitive = 2.0 * Eigen::Matrix3d::Identity();
  } else {
    const double a =
        std::numbers::sqrt2; // fcc primitive vectors (0,1,1), (1,0,1), (1,1,0) scaled to contact 2r
    lat.primitive << 0, a, a, a, 0, a, a, a, 0;
  }
  // Contacts: every lattice vector of length 2r (diameter); the shortest vectors lie within |n_k| <= 2.
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) {
        const Eigen::Vector3d v = lat.primitive * Eigen::Vector3d(i, j, k);
        if (std::abs(v.norm() - 2.0) < 1e-12) lat.contacts.push_back(v);
      }
  return lat;
}

LatticeConstants geometry_constants(Packing p) {
  const Lattice lat = make_lattice(p);
  const double bridges_per_sphere = 0.5 * static_cast<double>(lat.contacts.size());
  // Sr = bridges * V_bridge / V_pore; V_bridge / r^3 = 2 pi f(theta), so the coefficient is bridges * 2 pi /
  // V_pore.
  const double saturation = bridges_per_sphere * 2.0 * pi / lat.pore_volume_per_sphere();
  // Love-Weber: sigma_ij = (1/V) sum over the sphere's bridges of F l_i n_j; each contact vector is counted
  // from both ends, hence the factor 1/2. Per unit force, with l in units of r, the mean stress is tr/3.
  Eigen::Matrix3d fabric = Eigen::Matrix3d::Zero();
  for (const auto& l : lat.contacts)
    fabric += 0.5 * l * l.normalized().transpose();
  const double mean_per_force = fabric.trace() / 3.0 / lat.volume_per_sphere(); // sigma_s = this * F / r^2
  // F = pi gamma r (r1 / r)^2 tan / (tan - 2 sec + 2) * (r Su / gamma) by the gorge method, which gives
  // sigma_s = mean_per_force * pi * (tan - sec + 1)^2 tan / (tan - 2 sec + 2) * Su.
  return {saturation, mean_per_force * pi, lat.critical_filling_angle()};
}

LatticeConstants paper_constants(Packing p) {
  if (p == Packing::simple_cubic) return {3.0 * pi / (2.0 * (2.0 - pi / 3.0)), pi / 4.0, pi / 4.0};
  return {180.0 / 7.0, 20.0 / 9.0, pi / 6.0};
}

LatticeConstants constants(Packing p, ConstantsSource source) {
  return source == ConstantsSource::geometry ? geometry_constants(p) : paper_constants(p);
}

} // namespace wetdem::closedform
