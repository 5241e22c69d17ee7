#pragma once
// Water retention (SWCC) models: effective saturation Se(psi) in [0, 1] and water(psi) = r + (s - r) Se.
// Suction psi in Pa (>= 0; psi <= 0 is treated as saturated, Se = 1). Water is in the unit of the data
// (degree of saturation, volumetric or gravimetric water content).
#include <optional>
#include <string>
#include <string_view>

namespace wetdem::hydraulics {

enum class RetentionModel { van_genuchten, brooks_corey, fredlund_xing };

// The pore-network model a van Genuchten curve is paired with for the relative permeability; it fixes m:
// Mualem (1976): m = 1 - 1/n (the paper's eq. (14), RETC's default); Burdine (1953): m = 1 - 2/n (n > 2).
enum class PoreModel { mualem, burdine };
inline double vg_m(double n, PoreModel restriction) {
  return 1.0 - (restriction == PoreModel::burdine ? 2.0 : 1.0) / n;
}

// "vg", "bc", "fx" <-> the model; parse throws InputError naming the allowed values.
RetentionModel parse_retention_model(std::string_view name);
std::string short_name(RetentionModel model);
std::string long_name(RetentionModel model); // "van Genuchten", "Brooks-Corey", "Fredlund-Xing"

// van Genuchten (1980); Wang & Li (2015) section 4.1 eq. (14): Se = [1 + (alpha psi)^n]^-m, m = 1 - 1/n
// (Mualem's restriction, as the paper and RETC use it). alpha in 1/Pa, n > 1, 0 < m.
double vg_effective_saturation(double suction, double alpha, double n, double m);
inline double vg_effective_saturation(double suction, double alpha, double n) {
  return vg_effective_saturation(suction, alpha, n, 1.0 - 1.0 / n);
}

// Brooks & Corey (1964): Se = (psi_b / psi)^lambda for psi > psi_b, else 1. psi_b (air entry) in Pa.
double bc_effective_saturation(double suction, double air_entry, double lambda);

// Fredlund & Xing (1994) correction factor, their eq. (26):
//   C(psi) = 1 - ln(1 + psi/psi_r) / ln(1 + psi_max/psi_r),  psi_max = 10^6 kPa (zero water content)
// psi_r is the suction at residual water content (Fredlund & Xing suggest 1500 kPa without other data).
struct FxCorrection {
  double residual_suction = 1.5e6; // Pa
  double max_suction = 1.0e9;      // Pa, where C = 0
};
double fx_correction_factor(double suction, const FxCorrection& c);

// Fredlund & Xing (1994) eq. (22)/(26) with a residual as SWRC Fit writes it:
//   Se = C(psi) / [ln(e + (psi/a)^n)]^m, C = 1 unless a correction is given. a in Pa, n > 0, m > 0.
double fx_effective_saturation(double suction, double a, double n, double m,
                               const std::optional<FxCorrection>& correction = std::nullopt);

// water(psi) = residual + (saturated - residual) Se(psi), the same for every model below.
template <class Model> double water_from_se(const Model& model, double suction) {
  return model.residual + (model.saturated - model.residual) * model.effective_saturation(suction);
}

struct VanGenuchten {
  double alpha = 0.0; // 1/Pa
  double n = 0.0;
  double residual = 0.0;
  double saturated = 0.0;
  PoreModel restriction = PoreModel::mualem; // m = 1 - 1/n (Mualem) or 1 - 2/n (Burdine)
  double m() const { return vg_m(n, restriction); }
  double effective_saturation(double suction) const {
    return vg_effective_saturation(suction, alpha, n, m());
  }
  double water(double suction) const { return water_from_se(*this, suction); }
};

struct BrooksCorey {
  double air_entry = 0.0; // Pa
  double lambda = 0.0;
  double residual = 0.0;
  double saturated = 0.0;
  double effective_saturation(double suction) const {
    return bc_effective_saturation(suction, air_entry, lambda);
  }
  double water(double suction) const { return water_from_se(*this, suction); }
};

struct FredlundXing {
  double a = 0.0; // Pa
  double n = 0.0;
  double m = 0.0;
  double residual = 0.0;
  double saturated = 0.0;
  std::optional<FxCorrection> correction;
  double effective_saturation(double suction) const {
    return fx_effective_saturation(suction, a, n, m, correction);
  }
  double water(double suction) const { return water_from_se(*this, suction); }
};

} // namespace wetdem::hydraulics
