// wetdem bridge-table: generates the table of the `table` bridge law from the exact Young-Laplace law and
// writes it to HDF5 (grid and generator settings as attributes).
#include "bridge/table.hpp"
#include "commands/registry.hpp"
#include "io/atomic_file.hpp"
#include "io/memory_budget.hpp"

#include <algorithm>
#include <iostream>
#include <memory>

namespace wetdem::cli {

namespace {
struct BridgeTableOptions {
  std::string out;
  bridge::BridgeTableGrid grid;
  bridge::YoungLaplaceSettings generator;
};

int run_bridge_table(const BridgeTableOptions& o) {
  const bridge::BridgeTableGrid& g = o.grid;
  // Nodes (5 doubles each) and the refined rupture grid, before anything is allocated.
  const double nodes =
      5.0 * std::max(g.ratio_nodes, 0) * std::max(g.suction_nodes, 0) * std::max(g.gap_nodes, 0);
  const double rupture =
      (std::max(g.ratio_nodes - 1, 0) * static_cast<double>(std::max(g.rupture_refinement, 0)) + 1) *
      (std::max(g.suction_nodes - 1, 0) * static_cast<double>(std::max(g.rupture_refinement, 0)) + 1);
  io::require_memory(3.0 * 8.0 * (nodes + rupture), "the table grid (" + std::to_string(g.ratio_nodes) +
                                                        " x " + std::to_string(g.suction_nodes) + " x " +
                                                        std::to_string(g.gap_nodes) + " nodes)");
  io::require_writable_file(o.out, "--out"); // before the (long) generation
  const bridge::BridgeTable t = bridge::generate_bridge_table(o.grid, o.generator);
  bridge::write_bridge_table(t, o.out);
  std::cout << "wrote " << o.out << ": " << t.ln_ratio.n << " x " << t.ln_suction.n << " x " << t.w.n
            << " nodes (radius ratio x r Su/gamma x gap), contact angle " << o.grid.contact_angle << " rad\n";
  return 0;
}

void add_bridge_table_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<BridgeTableOptions>(
      app, action, run_bridge_table, "bridge-table",
      "Generate the HDF5 table of the `table` bridge law from the exact Young-Laplace law");
  add_output_file(sub, o->out, "Output HDF5 file");
  sub->add_option("--ratio-max", o->grid.ratio_max, "Largest radius ratio r_large / r_small (> 1)")
      ->capture_default_str();
  sub->add_option("--ratio-nodes", o->grid.ratio_nodes, "Nodes in ln(ratio) (>= 4)")->capture_default_str();
  sub->add_option("--suction-min", o->grid.suction_min, "Smallest r_small Su / gamma (> 0)")
      ->capture_default_str();
  sub->add_option("--suction-max", o->grid.suction_max, "Largest r_small Su / gamma")->capture_default_str();
  sub->add_option("--suction-nodes", o->grid.suction_nodes, "Nodes in ln(r Su / gamma) (>= 4)")
      ->capture_default_str();
  sub->add_option("--gap-nodes", o->grid.gap_nodes, "Nodes in w = sqrt(1 - D / D_rupt) (>= 4)")
      ->capture_default_str();
  sub->add_option("--rupture-refinement", o->grid.rupture_refinement,
                  "Refinement of the 2-D rupture-gap grid over the node grid (1-64)")
      ->capture_default_str();
  sub->add_option("--contact-angle", o->grid.contact_angle, "Contact angle, rad, in [0, pi/2)")
      ->capture_default_str();
  sub->add_option("--quadrature-tolerance", o->generator.quadrature_tolerance,
                  "Young-Laplace quadrature tolerance of the generator")
      ->capture_default_str();
}

const Registrar registrar{"bridge-table", add_bridge_table_command};
} // namespace

} // namespace wetdem::cli
