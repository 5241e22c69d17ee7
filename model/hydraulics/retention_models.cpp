#include "hydraulics/retention_models.hpp"

#include "core/errors.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wetdem::hydraulics {

namespace {
// One row per model: its short name (CLI, CSV headers) and the name it is known by.
struct RetentionModelRow {
  RetentionModel model;
  std::string_view short_name, long_name;
};
constexpr RetentionModelRow retention_model_rows[] = {
    {RetentionModel::van_genuchten, "vg", "van Genuchten"},
    {RetentionModel::brooks_corey, "bc", "Brooks-Corey"},
    {RetentionModel::fredlund_xing, "fx", "Fredlund-Xing"},
};
const RetentionModelRow& row_of(RetentionModel model) {
  for (const auto& r : retention_model_rows)
    if (r.model == model) return r;
  throw std::logic_error("retention model without a row");
}
} // namespace

RetentionModel parse_retention_model(std::string_view name) {
  std::string allowed;
  for (const auto& r : retention_model_rows) {
    if (r.short_name == name) return r.model;
    allowed +=
        (allowed.empty() ? "" : ", ") + std::string(r.short_name) + " (" + std::string(r.long_name) + ")";
  }
  throw InputError("model = '" + std::string(name) + "': allowed are " + allowed);
}

std::string short_name(RetentionModel model) {
  return std::string(row_of(model).short_name);
}
std::string long_name(RetentionModel model) {
  return std::string(row_of(model).long_name);
}

// Wang & Li (2015) eq. (14) (section 4.1); van Genuchten (1980) eq. (21). Written as exp(-m log1p(y^n)) so
// that large alpha*psi underflows cleanly to 0 instead of forming inf/inf.
double vg_effective_saturation(double suction, double alpha, double n, double m) {
  if (!(suction > 0.0)) return 1.0;
  const double log_y = std::log(alpha * suction);
  const double log_yn = n * log_y;
  const double log1p_yn =
      log_yn > 40.0 ? log_yn + std::log1p(std::exp(-log_yn)) : std::log1p(std::exp(log_yn));
  return std::exp(-m * log1p_yn);
}

// Brooks & Corey (1964) eq. for the effective saturation above the air-entry (bubbling) pressure.
double bc_effective_saturation(double suction, double air_entry, double lambda) {
  if (!(suction > air_entry)) return 1.0;
  return std::exp(-lambda * std::log(suction / air_entry));
}

// Fredlund & Xing (1994) eq. (26).
double fx_correction_factor(double suction, const FxCorrection& c) {
  if (!(suction > 0.0)) return 1.0;
  if (suction >= c.max_suction) return 0.0;
  return 1.0 - std::log1p(suction / c.residual_suction) / std::log1p(c.max_suction / c.residual_suction);
}

// Fredlund & Xing (1994) eq. (26) with Se = (theta - theta_r)/(theta_s - theta_r) as in SWRC Fit; ln(e + x^n)
// is formed as t + log1p(e / e^t) for large t = n ln x to stay finite.
double fx_effective_saturation(double suction, double a, double n, double m,
                               const std::optional<FxCorrection>& correction) {
  if (!(suction > 0.0)) return 1.0;
  const double t = n * std::log(suction / a);
  const double e = std::numbers::e;
  const double log_term = t > 30.0 ? t + std::log1p(e * std::exp(-t)) : std::log(e + std::exp(t));
  const double c = correction ? fx_correction_factor(suction, *correction) : 1.0;
  return c * std::exp(-m * std::log(log_term));
}

} // namespace wetdem::hydraulics
