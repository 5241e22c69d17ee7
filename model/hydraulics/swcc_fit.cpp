#include "hydraulics/swcc_fit.hpp"

#include "core/errors.hpp"
#include "hydraulics/air_entry.hpp"
#include "hydraulics/bounded_least_squares.hpp"
#include "hydraulics/number_text.hpp"
#include "hydraulics/starting_values.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wetdem::hydraulics {

namespace {

using Shape = std::function<double(double psi, std::span<const double> shape)>;

struct WaterRange {
  double min = 0.0, max = 0.0;
};

std::string model_label(RetentionModel model) {
  return long_name(model) + " fit";
}

WaterRange validate(RetentionModel model, std::span<const double> suction, std::span<const double> water,
                    const FitOptions& o, std::size_t shape_count) {
  const std::string label = model_label(model);
  if (suction.size() != water.size())
    throw InputError(label + ": " + std::to_string(suction.size()) + " suctions but " +
                     std::to_string(water.size()) + " water values");
  for (std::size_t i = 0; i < suction.size(); ++i) {
    require_input(std::isfinite(suction[i]) && suction[i] >= 0.0,
                  label + ": suction[" + std::to_string(i) + "]", suction[i],
                  "must be a finite number >= 0 (Pa)");
    require_input(std::isfinite(water[i]), label + ": water[" + std::to_string(i) + "]", water[i],
                  "must be a finite number");
  }
  const std::size_t fitted = shape_count + (o.fixed_residual ? 0 : 1) + (o.fixed_saturated ? 0 : 1);
  if (suction.size() < fitted + 1)
    throw InputError(label + ": " + std::to_string(suction.size()) + " points; fitting " +
                     std::to_string(fitted) + " parameters needs at least " + std::to_string(fitted + 1));
  if (o.fixed_residual)
    require_input(std::isfinite(*o.fixed_residual), "fixed residual", *o.fixed_residual, "must be finite");
  if (o.fixed_saturated)
    require_input(std::isfinite(*o.fixed_saturated), "fixed saturated", *o.fixed_saturated, "must be finite");
  if (o.fixed_residual && o.fixed_saturated)
    require_input(*o.fixed_residual < *o.fixed_saturated, "fixed residual", *o.fixed_residual,
                  "must be below the fixed saturated value " + number_text(*o.fixed_saturated));
  const auto [lo, hi] = std::minmax_element(water.begin(), water.end());
  if (!(*hi - *lo > 1e-12 * std::max(1.0, std::abs(*hi))))
    throw InputError(label + ": the water values are all " + number_text(*hi) +
                     ": a flat curve determines no retention parameters");
  return {*lo, *hi};
}

void add_water_specs(std::vector<ParameterSpec>& specs, const CurveLandmarks& c, const WaterRange& w,
                     const FitOptions& o) {
  const double range = w.max - w.min;
  if (o.fixed_residual)
    specs.push_back({"residual", *o.fixed_residual, Reparametrisation::fixed});
  else
    specs.push_back({"residual", c.residual, Reparametrisation::interval, std::min(0.0, w.min), w.max});
  if (o.fixed_saturated)
    specs.push_back({"saturated", *o.fixed_saturated, Reparametrisation::fixed});
  else
    specs.push_back({"saturated", c.saturated, Reparametrisation::interval, w.min, w.max + range});
}

double r_squared(std::span<const double> water, double ssr) {
  const double mean = std::accumulate(water.begin(), water.end(), 0.0) / static_cast<double>(water.size());
  double sst = 0.0;
  for (const double v : water)
    sst += (v - mean) * (v - mean);
  return 1.0 - ssr / sst;
}

FitResult run_fit(RetentionModel model, std::span<const double> suction, std::span<const double> water,
                  const FitOptions& o, const std::vector<ParameterSpec>& shape_specs, const Shape& shape,
                  const WaterRange& w, const CurveLandmarks& c) {
  std::vector<ParameterSpec> specs = shape_specs;
  add_water_specs(specs, c, w, o);
  const std::size_t k = shape_specs.size();
  const CurveModel curve = [&shape, k](double psi, std::span<const double> p) {
    return p[k] + (p[k + 1] - p[k]) * shape(psi, p.first(k));
  };
  LeastSquaresOptions lso;
  lso.max_iterations = o.max_iterations;
  const LeastSquaresSolution sol = bounded_least_squares(suction, water, curve, specs, lso);

  FitResult r;
  r.model = model;
  r.points = suction.size();
  r.iterations = sol.iterations;
  r.converged = sol.converged;
  r.message = sol.message;
  r.sum_of_squares = sol.sum_of_squares;
  r.r_squared = r_squared(water, sol.sum_of_squares);
  r.rmse = std::sqrt(sol.sum_of_squares / static_cast<double>(suction.size()));
  if (r.converged) {
    for (std::size_t j = 0; j < k && r.converged; ++j) // shape parameters must be determined by the data
      if (sol.standard_errors[j] && !(*sol.standard_errors[j] < std::abs(sol.values[j]))) {
        r.converged = false;
        r.message = "not converged: " + specs[j].name + " is not determined by the data (standard error " +
                    number_text(*sol.standard_errors[j]) + " exceeds its value " +
                    number_text(sol.values[j]) + ")";
      }
    const double psi_max = *std::max_element(suction.begin(), suction.end());
    const double se_end = shape(psi_max, std::span<const double>(sol.values).first(k));
    if (r.converged && se_end > o.max_final_effective_saturation) {
      r.converged = false;
      r.message =
          "not converged: the curve does not drain within the data (fitted Se = " + number_text(se_end) +
          " at the largest suction " + number_text(psi_max) + " Pa, above " +
          number_text(o.max_final_effective_saturation) + ")";
    }
  }
  for (std::size_t j = 0; j < specs.size(); ++j) {
    FittedParameter fp{specs[j].name, sol.values[j], sol.standard_errors[j],
                       specs[j].kind == Reparametrisation::fixed, sol.at_bound[j]};
    if (!r.converged) fp.standard_error.reset();
    r.parameters.push_back(fp);
  }
  return r;
}

} // namespace

const FittedParameter& FitResult::parameter(std::string_view name) const {
  for (const auto& p : parameters)
    if (p.name == name) return p;
  throw std::out_of_range("FitResult: no parameter '" + std::string(name) + "'");
}

VanGenuchten FitResult::van_genuchten() const {
  if (model != RetentionModel::van_genuchten) throw std::logic_error("FitResult: not a van Genuchten fit");
  return {value("alpha"), value("n"), value("residual"), value("saturated"), vg_restriction};
}

BrooksCorey FitResult::brooks_corey() const {
  if (model != RetentionModel::brooks_corey) throw std::logic_error("FitResult: not a Brooks-Corey fit");
  return {value("air_entry"), value("lambda"), value("residual"), value("saturated")};
}

FredlundXing FitResult::fredlund_xing() const {
  if (model != RetentionModel::fredlund_xing) throw std::logic_error("FitResult: not a Fredlund-Xing fit");
  return {value("a"), value("n"), value("m"), value("residual"), value("saturated"), fx_correction};
}

FitResult fit_van_genuchten(std::span<const double> suction, std::span<const double> water,
                            const FitOptions& o) {
  const WaterRange w = validate(RetentionModel::van_genuchten, suction, water, o, 2);
  const CurveLandmarks c = curve_landmarks(suction, water, o.fixed_residual, o.fixed_saturated);
  const PoreModel restriction = o.vg_restriction;
  const VgStart s = vg_start(c, restriction);
  const double n_lower = restriction == PoreModel::burdine ? 2.0 : 1.0; // m = 1 - n_lower/n > 0
  const std::vector<ParameterSpec> shape_specs{{"alpha", s.alpha, Reparametrisation::scale_log},
                                               {"n", s.n, Reparametrisation::offset_log, n_lower}};
  const Shape shape = [restriction](double psi, std::span<const double> p) {
    return vg_effective_saturation(psi, p[0], p[1], vg_m(p[1], restriction));
  };
  FitResult r = run_fit(RetentionModel::van_genuchten, suction, water, o, shape_specs, shape, w, c);
  r.vg_restriction = restriction;
  if (r.converged) {
    const double alpha = r.value("alpha"), n = r.value("n");
    r.air_entry = {1.0 / alpha, vg_tangent_air_entry(alpha, n, vg_m(n, restriction))};
  }
  return r;
}

FitResult fit_brooks_corey(std::span<const double> suction, std::span<const double> water,
                           const FitOptions& o) {
  const WaterRange w = validate(RetentionModel::brooks_corey, suction, water, o, 2);
  const CurveLandmarks c = curve_landmarks(suction, water, o.fixed_residual, o.fixed_saturated);
  const BcStart s = bc_start(c);
  const std::vector<ParameterSpec> shape_specs{{"air_entry", s.air_entry, Reparametrisation::scale_log},
                                               {"lambda", s.lambda, Reparametrisation::scale_log}};
  const Shape shape = [](double psi, std::span<const double> p) {
    return bc_effective_saturation(psi, p[0], p[1]);
  };
  FitResult r = run_fit(RetentionModel::brooks_corey, suction, water, o, shape_specs, shape, w, c);
  if (r.converged) r.air_entry = {std::nullopt, r.value("air_entry")};
  return r;
}

FitResult fit_fredlund_xing(std::span<const double> suction, std::span<const double> water,
                            const FitOptions& o) {
  const WaterRange w = validate(RetentionModel::fredlund_xing, suction, water, o, 3);
  if (o.fx_correction) {
    require_positive("Fredlund-Xing residual suction (Pa)", o.fx_correction->residual_suction);
    require_input(o.fx_correction->max_suction > o.fx_correction->residual_suction,
                  "Fredlund-Xing maximum suction (Pa)", o.fx_correction->max_suction,
                  "must exceed the residual suction");
  }
  const CurveLandmarks c = curve_landmarks(suction, water, o.fixed_residual, o.fixed_saturated);
  const FxStart s = fx_start(c);
  const std::vector<ParameterSpec> shape_specs{{"a", s.a, Reparametrisation::scale_log},
                                               {"n", s.n, Reparametrisation::scale_log},
                                               {"m", s.m, Reparametrisation::scale_log}};
  const std::optional<FxCorrection> corr = o.fx_correction;
  const Shape shape = [corr](double psi, std::span<const double> p) {
    return fx_effective_saturation(psi, p[0], p[1], p[2], corr);
  };
  FitResult r = run_fit(RetentionModel::fredlund_xing, suction, water, o, shape_specs, shape, w, c);
  r.fx_correction = corr;
  if (r.converged) {
    const FredlundXing fx = r.fredlund_xing();
    r.air_entry = {std::nullopt, tangent_air_entry([&fx](double psi) { return fx.effective_saturation(psi); },
                                                   fx.a * 1e-6, fx.a * 1e6)};
  }
  return r;
}

FitResult fit_retention_curve(RetentionModel model, std::span<const double> suction,
                              std::span<const double> water, const FitOptions& options) {
  switch (model) {
  case RetentionModel::van_genuchten:
    return fit_van_genuchten(suction, water, options);
  case RetentionModel::brooks_corey:
    return fit_brooks_corey(suction, water, options);
  case RetentionModel::fredlund_xing:
    return fit_fredlund_xing(suction, water, options);
  }
  throw std::logic_error("fit_retention_curve: unknown model");
}

} // namespace wetdem::hydraulics
