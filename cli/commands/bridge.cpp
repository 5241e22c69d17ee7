// wetdem bridge: one liquid bridge between two spheres under suction control, by any bridge law.
#include "bridge/law.hpp"
#include "commands/print_result.hpp"
#include "commands/registry.hpp"
#include "commands/vocabulary.hpp"
#include "core/errors.hpp"
#include "core/number_text.hpp"
#include "core/units.hpp"

#include <algorithm>
#include <cmath>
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

// The largest r Su / gamma a law is used at, on the larger sphere (as scene_runner.cpp, where it is
// explained): beyond it the meniscus is below molecular size and the laws' numbers mean nothing.
constexpr double max_dimensionless_suction = 1e6;

void check_query(const bridge::BridgeQuery& q) {
  require_positive("--r1", q.r1);
  require_positive("--r2", q.r2);
  require_non_negative("--gap", q.gap);
  require_non_negative("--suction", q.suction);
  require_positive("--surface-tension", q.surface_tension);
  const double s = std::max(q.r1, q.r2) * q.suction / q.surface_tension;
  require_input(s <= max_dimensionless_suction, "--suction", q.suction,
                "gives r Su / gamma = " + number_text(s) +
                    " on the larger sphere; the bridge laws hold up to " +
                    number_text(max_dimensionless_suction));
}

int run_bridge(const BridgeOptions& o) {
  check_query(o.query);
  bridge::BridgeLawOptions opt;
  opt.table_file = o.table;
  const auto law = bridge::make_bridge_law(o.law, opt);
  const bridge::BridgeState st = law->evaluate(o.query);
  if (st.exists && !(std::isfinite(st.volume) && st.volume >= 0.0 && std::isfinite(st.force)))
    throw InputError("bridge law " + o.law + " gives volume " + number_text(st.volume) + " m^3, force " +
                     number_text(st.force) + " N here: outside the range where it holds");
  nlohmann::ordered_json out = {{"law", std::string(law->name())}, {"exists", st.exists}};
  for (const bridge::BridgeStateField& f : bridge::bridge_state_fields)
    out[f.name] = st.*f.member;
  print_result(out, o.json);
  return 0;
}

void add_bridge_command(CLI::App& app, Action& action) {
  auto [sub, o] =
      add_command<BridgeOptions>(app, action, run_bridge, "bridge",
                                 "Volume, force, filling angles and rupture gap of one liquid bridge "
                                 "between two spheres at a given suction");
  add_quantity(sub, "r1", o->query.r1, "Radius of sphere 1 (> 0)", "m", "mm", mm_to_m, true);
  add_quantity(sub, "r2", o->query.r2, "Radius of sphere 2 (> 0)", "m", "mm", mm_to_m, true);
  add_quantity(sub, "gap", o->query.gap, "Surface gap (>= 0)", "m", "mm", mm_to_m, true);
  add_quantity(sub, "suction", o->query.suction, "Matric suction ua - uw (>= 0)", "Pa", "kPa", kpa_to_pa,
               true);
  add_quantity(sub, "contact-angle", o->query.contact_angle, "Contact angle (>= 0, below a right angle)",
               "rad", "deg", deg_to_rad, false, true);
  sub->add_option("--surface-tension", o->query.surface_tension, "Surface tension, N/m (> 0)")
      ->capture_default_str();
  sub->add_option("--law", o->law, "Bridge law: young-laplace, table, toroidal, willett, rabinovich, mikami")
      ->capture_default_str();
  sub->add_option("--table", o->table, "HDF5 table for --law table (written by `wetdem bridge-table`)");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
}

const Registrar registrar{"bridge", add_bridge_command};
} // namespace

} // namespace wetdem::cli
