// wetdem fit: van Genuchten, Brooks-Corey or Fredlund-Xing fit of an SWCC read from a CSV file.
// Exit 0 for a converged fit, 1 when the fit does not converge (no parameters are printed), 2 for bad input.
#include "commands/registry.hpp"
#include "core/errors.hpp"
#include "hydraulics/head_units.hpp"
#include "hydraulics/swcc_fit.hpp"
#include "hydraulics/swcc_table.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

// The fit's summary keys are its members' names; the numbers are added by fit_json.
namespace wetdem::hydraulics {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FitResult, converged, points, iterations, message)
} // namespace wetdem::hydraulics

namespace wetdem::cli {

namespace {
struct FitCommandOptions {
  std::string model;
  std::string file;
  std::optional<double> fix_residual;
  std::optional<double> fix_saturated;
  bool fx_correction = false;
  double fx_residual_suction = hydraulics::FxCorrection{}.residual_suction;
  bool main_drying = false;
  std::string vg_restriction = "mualem";
  bool json = false;
  std::string curve; // --curve: the fitted curve as CSV
  int curve_points = 201;
};

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json fit_json(const hydraulics::FitResult& r, const hydraulics::SwccData& d) {
  nlohmann::json out = r; // converged, points, iterations, message
  out["model"] = hydraulics::short_name(r.model);
  out["suction_column"] = d.suction_column;
  out["water_column"] = d.water_column;
  if (!r.converged) return out; // no numbers from a fit that did not converge
  nlohmann::json params = nlohmann::json::object(), errors = nlohmann::json::object();
  nlohmann::json fixed = nlohmann::json::array(), at_bound = nlohmann::json::array();
  for (const auto& p : r.parameters) {
    params[p.name] = p.value;
    errors[p.name] = optional_number(p.standard_error);
    if (p.fixed) fixed.push_back(p.name);
    if (p.at_bound) at_bound.push_back(p.name);
  }
  out["parameters"] = params;
  out["standard_errors"] = errors;
  out["fixed"] = fixed;
  out["at_bound"] = at_bound;
  out["r_squared"] = r.r_squared;
  out["rmse"] = r.rmse;
  out["air_entry_Pa"] = {{"inverse_alpha", optional_number(r.air_entry.inverse_alpha)},
                         {"tangent", optional_number(r.air_entry.tangent)}};
  if (r.model == hydraulics::RetentionModel::van_genuchten)
    out["m_restriction"] =
        r.vg_restriction == hydraulics::PoreModel::burdine ? "1 - 2/n (Burdine)" : "1 - 1/n (Mualem)";
  if (r.fx_correction)
    out["fx_correction"] = {{"residual_suction_Pa", r.fx_correction->residual_suction},
                            {"max_suction_Pa", r.fx_correction->max_suction}};
  out["units"] = {{"alpha", "1/Pa"},
                  {"air_entry", "Pa"},
                  {"a", "Pa"},
                  {"residual", d.water_column},
                  {"saturated", d.water_column},
                  {"rmse", d.water_column}};
  return out;
}

std::string shortest_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The fitted curve at `points` log-spaced suctions over the data's positive range (Pa): columns suction_Pa,
// suction_kPa, the water column by its name and effective_saturation, shortest round-trip numbers.
std::string fitted_curve_csv(const hydraulics::FitResult& r, const hydraulics::SwccData& d, int points) {
  using namespace hydraulics;
  double lo = 0.0, hi = 0.0;
  for (double s : d.suction_Pa)
    if (s > 0.0) {
      lo = lo == 0.0 ? s : std::min(lo, s);
      hi = std::max(hi, s);
    }
  if (hi <= lo) throw InputError("--curve: the data hold fewer than two positive suctions");
  std::string csv = "# wetdem fit --model " + short_name(r.model) + " --curve: the fitted curve at " +
                    std::to_string(points) + " log-spaced suctions over the data's range\n" +
                    "suction_Pa,suction_kPa," + d.water_column + ",effective_saturation\n";
  for (int i = 0; i < points; ++i) {
    const double s = lo * std::pow(hi / lo, static_cast<double>(i) / (points - 1));
    double w = 0.0, se = 0.0;
    if (r.model == RetentionModel::van_genuchten) {
      w = r.van_genuchten().water(s);
      se = r.van_genuchten().effective_saturation(s);
    } else if (r.model == RetentionModel::brooks_corey) {
      w = r.brooks_corey().water(s);
      se = r.brooks_corey().effective_saturation(s);
    } else {
      w = r.fredlund_xing().water(s);
      se = r.fredlund_xing().effective_saturation(s);
    }
    csv += shortest_number(s) + ',' + shortest_number(s * 1e-3) + ',' + shortest_number(w) + ',' +
           shortest_number(se) + '\n';
  }
  return csv;
}

int run_fit(const FitCommandOptions& o) {
  using namespace hydraulics;
  const io::CsvTable table = io::CsvTable::read(o.file);
  SwccData data = swcc_from_table(table);
  if (o.main_drying) data = select_points(data, main_drying_path(data.suction_Pa));
  FitOptions fo;
  fo.fixed_residual = o.fix_residual;
  fo.fixed_saturated = o.fix_saturated;
  if (o.fx_correction) fo.fx_correction = FxCorrection{o.fx_residual_suction};
  fo.vg_restriction = o.vg_restriction == "burdine" ? PoreModel::burdine : PoreModel::mualem;
  const FitResult r = fit_retention_curve(parse_retention_model(o.model), data.suction_Pa, data.water, fo);
  const nlohmann::json out = fit_json(r, data);
  if (o.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    for (const auto& [key, value] : out.items())
      std::cout << key << ' ' << value.dump() << '\n';
    if (r.converged && r.model == RetentionModel::van_genuchten) // the paper's unit (Tables 1 and 2)
      std::cout << "alpha_per_cm " << alpha_per_cm_from_per_Pa(r.value("alpha"))
                << " (1 cm of water = " << pascal_per_cm_head << " Pa)\n";
  }
  if (!r.converged) {
    std::cerr << "wetdem: fit " << r.message << '\n'; // "not converged: <why>"
    return 1;                                         // no curve from a fit that did not converge
  }
  if (!o.curve.empty()) io::write_text_atomically(o.curve, fitted_curve_csv(r, data, o.curve_points));
  return 0;
}

void add_fit_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<FitCommandOptions>(
      app, action, run_fit, "fit",
      "Fit a water retention model (van Genuchten, Brooks-Corey, Fredlund-Xing) to an SWCC in a CSV file");
  sub->add_option("--model", o->model,
                  "vg (van Genuchten, m = 1 - 1/n), bc (Brooks-Corey), fx (Fredlund-Xing)")
      ->required()
      ->check(CLI::IsMember({"vg", "bc", "fx"}));
  sub->add_option(
         "curve", o->file,
         "CSV with a header: suction column suction_Pa, suction_kPa or head_cm; water column saturation, "
         "volumetric_water_content or water_content; '#' lines are comments")
      ->required();
  sub->add_option("--fix-residual", o->fix_residual,
                  "Hold the residual water value fixed (unit of the water column)");
  sub->add_option("--fix-saturated", o->fix_saturated,
                  "Hold the saturated water value fixed (unit of the water column)");
  sub->add_flag("--fx-correction", o->fx_correction, "Fredlund-Xing: apply the correction factor C(psi)");
  sub->add_option("--fx-residual-suction", o->fx_residual_suction,
                  "Fredlund-Xing C(psi): residual suction, Pa")
      ->capture_default_str();
  sub->add_option("--vg-restriction", o->vg_restriction,
                  "van Genuchten: m = 1 - 1/n (mualem, the paper's) or m = 1 - 2/n (burdine)")
      ->capture_default_str()
      ->check(CLI::IsMember({"mualem", "burdine"}));
  sub->add_flag("--main-drying", o->main_drying,
                "Use only the main drying path (points whose suction exceeds every earlier one in the file)");
  sub->add_flag("--json", o->json, "Print one JSON object (alpha in 1/Pa, suctions in Pa)");
  sub->add_option("--curve", o->curve,
                  "Also write the fitted curve to this CSV (suction_Pa, suction_kPa, the water column, "
                  "effective_saturation), e.g. for `wetdem plot`");
  sub->add_option("--curve-points", o->curve_points, "Points of --curve, log-spaced over the data's suctions")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
}

const Registrar registrar{"fit", add_fit_command};
} // namespace

} // namespace wetdem::cli
