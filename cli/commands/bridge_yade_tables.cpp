// wetdem bridge-yade-tables: the exact (young-laplace) bridge tabulated in Yade's "M(r=...)" text format.
#include "bridge/yade_tables.hpp"
#include "commands/registry.hpp"
#include "io/atomic_file.hpp"

#include <iostream>
#include <memory>

namespace wetdem::cli {

namespace {
struct YadeTablesOptions {
  std::string dir;
  bridge::YadeTableGrid grid;
};

int run_yade_tables(const YadeTablesOptions& o) {
  io::require_writable_folder(o.dir, "--dir");
  for (const auto& path : bridge::write_yade_tables(o.dir, o.grid))
    std::cout << "wrote " << path << '\n';
  return 0;
}

void add_yade_tables_command(CLI::App& app, Action& action) {
  auto [sub, o] =
      add_command<YadeTablesOptions>(app, action, run_yade_tables, "bridge-yade-tables",
                                     "Write young-laplace bridges as Yade capillary-law tables M(r=...)");
  sub->add_option("--dir", o->dir, "Existing output directory")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--ratios", o->grid.ratios, "Radius ratios R2/R1 >= 1, one file each")
      ->capture_default_str();
  sub->add_option("--suction-min", o->grid.suction_min, "Smallest Su R2 / gamma (> 0)")
      ->capture_default_str();
  sub->add_option("--suction-max", o->grid.suction_max, "Largest Su R2 / gamma")->capture_default_str();
  sub->add_option("--suction-nodes", o->grid.suction_nodes, "Suctions per gap block (log-spaced)")
      ->capture_default_str();
  sub->add_option("--gap-nodes", o->grid.gap_nodes, "Gap blocks, uniform in D / R2 up to rupture")
      ->capture_default_str();
  sub->add_option("--contact-angle", o->grid.contact_angle, "Contact angle, rad, in [0, pi/2)")
      ->capture_default_str();
}

const Registrar registrar{"bridge-yade-tables", add_yade_tables_command};
} // namespace

} // namespace wetdem::cli
