#pragma once
// Regular packings of equal spheres of radius r and the constants of Wang & Li (2015) eqs. (12)-(15), derived
// from the lattice itself (bridges per sphere, pore volume per sphere, Love-Weber stress) or as printed.
#include "core/enum_names.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace wetdem::closedform {

// "tetrahedral" is the paper's name for the close-packed (fcc) lattice: 12 contacts per sphere.
enum class Packing { simple_cubic, tetrahedral };
enum class ConstantsSource { geometry, paper };
inline constexpr EnumNames<Packing, 2> packing_names{
    "packing", {{{Packing::simple_cubic, "cubic"}, {Packing::tetrahedral, "tetrahedral"}}}};
inline constexpr EnumNames<ConstantsSource, 2> constants_names{
    "constants", {{{ConstantsSource::geometry, "geometry"}, {ConstantsSource::paper, "paper"}}}};

Packing parse_packing(const std::string& name);           // "cubic" | "tetrahedral"; InputError otherwise
ConstantsSource parse_constants(const std::string& name); // "geometry" | "paper"
std::string to_string(Packing p);
std::string to_string(ConstantsSource c);

// The lattice for spheres of unit radius: primitive vectors (columns) and all contact vectors (length 2).
struct Lattice {
  Eigen::Matrix3d primitive;             // columns a1, a2, a3
  std::vector<Eigen::Vector3d> contacts; // branch vectors to every touching neighbour
  double volume_per_sphere() const;      // |det(primitive)|, one sphere per primitive cell
  double pore_volume_per_sphere() const; // volume_per_sphere - 4 pi / 3
  double porosity() const;
  double critical_filling_angle() const; // half the smallest angle between two contact directions
};
Lattice make_lattice(Packing p);

// Sr = saturation * f(theta), f = (sec - 1)^2 [1 - (pi/2 - theta) tan]       (eqs. 12, 14)
// sigma_s = suction_stress * (tan - sec + 1)^2 tan / (tan - 2 sec + 2) * Su  (eqs. 13, 15)
struct LatticeConstants {
  double saturation;
  double suction_stress;
  double critical_filling_angle; // rad: 45 deg cubic, 30 deg tetrahedral
};

// From the lattice: Sr = (z/2) V_bridge / V_pore and sigma_s = tr(sigma)/3 with the Love-Weber stress
// sigma = (1/V) sum_bridges F l (x) n over the z/2 bridges of a sphere.
LatticeConstants geometry_constants(Packing p);
// As printed: 3 pi / (2 (2 - pi/3)) and pi/4 (eqs. 12, 13), 180/7 and 20/9 (eqs. 14, 15).
LatticeConstants paper_constants(Packing p);
LatticeConstants constants(Packing p, ConstantsSource source);

} // namespace wetdem::closedform
