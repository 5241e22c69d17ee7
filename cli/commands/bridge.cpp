// wetdem bridge: one liquid bridge between two spheres under suction control, by any bridge law.
#include "bridge/law.hpp"
#include "commands/print_result.hpp"
#include "commands/registry.hpp"
#include "commands/vocabulary.hpp"
#include "core/units.hpp"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace wetdem::cli {

namespace {
struct BridgeOptions {
  bridge::BridgeQuery query{0.0, 0.0, 0.0, 0.0, 0.0, units::water_surface_tension};
  std::string law = "young-laplace";
  std::string table;
  bool json = false;
};

int run_bridge(const BridgeOptions& o) {
  bridge::BridgeLawOptions opt;
  opt.table_file = o.table;
  const auto law = bridge::make_bridge_law(o.law, opt);
  const bridge::BridgeState st = law->evaluate(o.query);
  const nlohmann::ordered_json out = {{"law", std::string(law->name())},
                                      {"exists", st.exists},
                                      {"volume", st.volume},
                                      {"force", st.force},
                                      {"filling_angle_1", st.filling_angle_1},
                                      {"filling_angle_2", st.filling_angle_2},
                                      {"neck_radius", st.neck_radius},
                                      {"rupture_gap", st.rupture_gap}};
  print_result(out, o.json);
  return 0;
}

void add_bridge_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<BridgeOptions>();
  CLI::App* sub =
      app.add_subcommand("bridge", "Volume, force, filling angles and rupture gap of one liquid bridge "
                                   "between two spheres at a given suction");
  add_quantity(sub, "r1", o->query.r1, "Radius of sphere 1 (> 0)", "m", "mm", mm_to_m, true);
  add_quantity(sub, "r2", o->query.r2, "Radius of sphere 2 (> 0)", "m", "mm", mm_to_m, true);
  add_quantity(sub, "gap", o->query.gap, "Surface gap (>= 0)", "m", "mm", mm_to_m, true);
  add_quantity(sub, "suction", o->query.suction, "Matric suction ua - uw (>= 0)", "Pa", "kPa", kpa_to_pa, true);
  add_quantity(sub, "contact-angle", o->query.contact_angle, "Contact angle (>= 0, below a right angle)", "rad", "deg",
               deg_to_rad, false, true);
  sub->add_option("--surface-tension", o->query.surface_tension, "Surface tension, N/m (> 0)")
      ->capture_default_str();
  sub->add_option("--law", o->law, "Bridge law: young-laplace, table, toroidal, willett, rabinovich, mikami")
      ->capture_default_str();
  sub->add_option("--table", o->table, "HDF5 table for --law table (written by `wetdem bridge-table`)");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
  sub->callback([&action, o] { action = [o] { return run_bridge(*o); }; });
}

const Registrar registrar{"bridge", add_bridge_command};
} // namespace

} // namespace wetdem::cli
