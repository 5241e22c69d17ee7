// wetdem closed-form: Wang & Li (2015) eqs. (11)-(15) for a regular packing at one suction.
#include "closedform/lattice_state.hpp"
#include "commands/print_result.hpp"
#include "commands/registry.hpp"
#include "commands/vocabulary.hpp"
#include "core/units.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

// The state's JSON keys are its members' names (SI units).
namespace wetdem::closedform {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LatticeState, dimensionless_suction, filling_angle, saturation,
                                   suction_stress, fused, critical_filling_angle, critical_suction)
} // namespace wetdem::closedform

namespace wetdem::cli {

namespace {
struct ClosedFormOptions {
  std::string packing;
  double diameter = 0.0;
  double suction = 0.0;
  double surface_tension = units::water_surface_tension;
  std::string constants = "geometry";
  bool json = false;
};

int run_closed_form(const ClosedFormOptions& o) {
  using namespace closedform;
  const LatticeState st =
      lattice_state(parse_packing(closed_form_packing(o.packing)), parse_constants(o.constants), o.diameter,
                    o.suction, o.surface_tension);
  nlohmann::json out = st;
  out["packing"] = o.packing;
  out["constants"] = o.constants;
  print_result(out, o.json);
  return 0;
}

void add_closed_form_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_command<ClosedFormOptions>(
      app, action, run_closed_form, "closed-form",
      "Filling angle, saturation and suction stress of a regular packing (Wang & Li 2015, eqs. 11-15)");
  sub->add_option(
         "--packing", opts->packing,
         "Lattice: simple_cubic (alias cubic) or fcc (close-packed; alias tetrahedral, the paper's name)")
      ->required()
      ->check(CLI::IsMember(packing_names()));
  add_quantity(sub, "diameter", opts->diameter, "Sphere diameter (> 0)", "m", "mm", mm_to_m, true);
  add_quantity(sub, "suction", opts->suction, "Matric suction ua - uw (>= 0)", "Pa", "kPa", kpa_to_pa, true);
  sub->add_option("--surface-tension", opts->surface_tension, "Surface tension, N/m (> 0)")
      ->capture_default_str();
  sub->add_option("--constants", opts->constants,
                  "geometry: constants derived from the lattice; paper: the printed 180/7 and 20/9")
      ->capture_default_str()
      ->check(CLI::IsMember(closedform::constants_names.names()));
  sub->add_flag("--json", opts->json, "Print one JSON object (SI units)");
}

const Registrar registrar{"closed-form", add_closed_form_command};
} // namespace

} // namespace wetdem::cli
