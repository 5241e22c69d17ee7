#pragma once
// One vocabulary for the command line and the scene files: the CLI takes the scenes' packing names
// (simple_cubic, fcc) beside its older ones (cubic, tetrahedral), and each quantity in SI (--diameter, m) or
// in the scene's unit (--diameter-mm), never both at once.
#include "core/units.hpp"

#include <CLI/CLI.hpp>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace wetdem::cli {

// The packing names --packing accepts: the scene's and the closed form's.
inline const std::vector<std::string>& packing_names() {
  static const std::vector<std::string> names{"simple_cubic", "fcc", "cubic", "tetrahedral"};
  return names;
}

// The closed form's name (closedform::parse_packing) of a --packing value: simple_cubic -> cubic, fcc ->
// tetrahedral (the paper's name for the close-packed lattice), the old names unchanged.
inline std::string closed_form_packing(const std::string& name) {
  if (name == "simple_cubic") return "cubic";
  if (name == "fcc") return "tetrahedral";
  return name;
}

// simple_cubic -> cubic, fcc -> tetrahedral, for CLI::Transformer on options whose code takes the old names.
inline const std::map<std::string, std::string>& packing_aliases() {
  static const std::map<std::string, std::string> aliases{{"simple_cubic", "cubic"}, {"fcc", "tetrahedral"}};
  return aliases;
}

// --packing, required, one of packing_names(), stored under the closed form's name (cubic, tetrahedral).
template <class Target>
CLI::Option* add_packing_option(CLI::App* sub, Target& target, const std::string& what) {
  return sub->add_option("--packing", target, what)
      ->required()
      ->check(CLI::IsMember(packing_names()))
      ->transform(CLI::Transformer(packing_aliases()));
}

// The scene parser's own conversions (model/scene/parse.cpp), so --diameter-mm X is bitwise diameter_mm = X.
inline double mm_to_m(double v) {
  return v * units::mm;
}
inline double kpa_to_pa(double v) {
  return v * units::kPa;
}
inline double deg_to_rad(double v) {
  return v * std::numbers::pi / 180.0;
}

// Adds --<name> in the SI unit and --<name>-<unit> in the scene's unit (converted by to_si), mutually
// exclusive; when `required`, exactly one of them must be given. Returns the group (its name is the
// quantity's).
inline CLI::App* add_quantity(CLI::App* sub, const std::string& name, double& si_value,
                              const std::string& what, const std::string& si_unit, const std::string& unit,
                              double (*to_si)(double), bool required, bool show_default = false) {
  CLI::App* group = sub->add_option_group(name);
  CLI::Option* si = group->add_option("--" + name, si_value, what + ", " + si_unit);
  if (show_default) si->capture_default_str();
  group->add_option_function<double>(
      "--" + name + "-" + unit, [&si_value, to_si](const double& v) { si_value = to_si(v); },
      what + ", " + unit + " (instead of --" + name + ")");
  group->require_option(required ? 1 : 0, 1);
  return group;
}

} // namespace wetdem::cli
