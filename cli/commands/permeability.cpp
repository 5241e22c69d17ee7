// wetdem permeability: k(psi) of a simulated SWCC as the paper does it (section 4.1, Figs. 12, 14, 17): the
// van Genuchten fit of the curve (Mualem, m = 1 - 1/n), the saturated permeability by Kozeny-Carman, eq.
// (15), with the void ratio of the run and S0 from the scene's particle size distribution, and k(psi) = ks
// kr(psi).
#include "commands/print_result.hpp"
#include "commands/registry.hpp"
#include "core/errors.hpp"
#include "hydraulics/kozeny_carman.hpp"
#include "hydraulics/permeability_curve.hpp"
#include "hydraulics/swcc_fit.hpp"
#include "hydraulics/swcc_table.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"
#include "scene/parse.hpp"
#include "scene/size_distribution.hpp"

#include <cstdio>
#include <sstream>

namespace wetdem::cli {

namespace {
struct PermeabilityOptions {
  std::string curve, scene, out;
  bool json = false;
};

int run_permeability(const PermeabilityOptions& o) {
  const io::CsvTable table = io::CsvTable::read(o.curve);
  const std::vector<double> porosity = table.numbers("porosity");
  require_input(!porosity.empty() && porosity.front() > 0.0 && porosity.front() < 1.0, o.curve + ": porosity",
                porosity.empty() ? 0.0 : porosity.front(),
                "a porosity in (0, 1) (the curve of `wetdem run`)");
  const double e = porosity.front() / (1.0 - porosity.front());
  const double s0 = scene::specific_surface(scene::load_scene(o.scene).packing);
  const hydraulics::SwccData data = hydraulics::swcc_from_table(table);
  const hydraulics::FitResult fit = hydraulics::fit_van_genuchten(data.suction_Pa, data.water);
  if (!fit.converged) {
    std::cerr << "wetdem: permeability: the van Genuchten fit " << fit.message << '\n';
    return 1;
  }
  const hydraulics::SaturatedPermeability ks = hydraulics::kozeny_carman(e, s0);
  const auto curve = hydraulics::permeability_curve(fit, ks, data.suction_Pa);

  std::ostringstream csv;
  csv << "# kozeny-carman: void_ratio " << e << ", S0_per_m " << s0 << ", ks_m_per_s "
      << ks.hydraulic_conductivity_m_per_s << " (eq. 15, K0 2.5, T sqrt2, water at 20 C)\n"
      << "suction_Pa,relative_permeability,hydraulic_conductivity_m_per_s,intrinsic_permeability_m2\n";
  char row[160];
  for (const auto& p : curve) {
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g\n", p.suction_Pa, p.relative_permeability,
                  p.hydraulic_conductivity_m_per_s, p.intrinsic_permeability_m2);
    csv << row;
  }
  if (!o.out.empty()) io::write_text_atomically(o.out, csv.str());
  const nlohmann::ordered_json out = {
      {"void_ratio", e},
      {"specific_surface_per_m", s0},
      {"saturated_hydraulic_conductivity_m_per_s", ks.hydraulic_conductivity_m_per_s},
      {"saturated_intrinsic_permeability_m2", ks.intrinsic_permeability_m2},
      {"vg_alpha_per_Pa", fit.value("alpha")},
      {"vg_n", fit.value("n")},
      {"points", curve.size()}};
  print_result(out, o.json);
  return 0;
}

void add_permeability_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<PermeabilityOptions>(
      app, action, run_permeability, "permeability",
      "k(psi) of an SWCC: VG fit + Mualem kr, Kozeny-Carman ks (eq. 15) from the scene's PSD");
  add_input_file(sub, "curve", o->curve,
                 "The SWCC of `wetdem run` (CSV with suction_Pa, saturation, porosity)");
  add_input_file(sub, "--scene", o->scene, "The scene that made the curve (its [packing] gives S0)");
  sub->add_option("--out", o->out,
                  "Write suction_Pa, relative_permeability, hydraulic_conductivity_m_per_s, ...");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
}

const Registrar registrar{"permeability", add_permeability_command};
} // namespace

} // namespace wetdem::cli
