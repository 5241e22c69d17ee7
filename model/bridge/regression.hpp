#pragma once
// Regression (curve-fit) laws for the capillary force of a bridge of given VOLUME: Willett et al. (2000),
// Rabinovich et al. (2005), Mikami et al. (1998) in the form of Soulie et al. (2006).
//
// They are volume-controlled. Under suction control wetdem takes the bridge volume, filling angles, neck
// radius, existence and rupture gap from a "volume law" (default `toroidal`, option `young-laplace`) at the
// query's suction and gap, and only the force from the regression at that volume and gap.
//
// Ranges enforced (InputError outside): V / R^3 in [1e-5, 0.1] with R the radius each fit is written in, and
// theta_c <= 50 deg for willett and mikami (the ranges of the fitted Laplace-Young solutions as reported by
// the authors; see README for what was and was not checked here); rabinovich theta_c < 90 deg.
#include "bridge/law.hpp"
#include "core/enum_names.hpp"

#include <memory>
#include <string_view>

namespace wetdem::bridge {

enum class Regression { willett, rabinovich, mikami };
inline constexpr EnumNames<Regression, 3> regression_names{"regression law",
                                                           {{{Regression::willett, "willett"},
                                                             {Regression::rabinovich, "rabinovich"},
                                                             {Regression::mikami, "mikami"}}}};

// Capillary force (N, attractive positive) of a bridge of volume V (m^3) at surface gap D (m), SI throughout.
double regression_force(Regression kind, double r1, double r2, double gap, double volume,
                        double contact_angle, double surface_tension);

class RegressionLaw final : public BridgeLaw {
public:
  RegressionLaw(Regression kind, std::unique_ptr<BridgeLaw> volume_law);
  std::string_view name() const override;
  BridgeState evaluate(const BridgeQuery& q) const override;
  double rupture_gap(double r1, double r2, double suction, double contact_angle,
                     double surface_tension) const override;

private:
  Regression kind_;
  std::unique_ptr<BridgeLaw> volume_law_;
};

} // namespace wetdem::bridge
