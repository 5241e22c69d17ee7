// wetdem bridge-yade-tables: a bridge law tabulated as the M(r=1) ... M(r=10) files Yade 2023.02a's capillary
// law reads (format: model/bridge/yade_tables.hpp), for side-by-side runs with Yade (bench/yade, issue #15).
#include "bridge/law.hpp"
#include "bridge/yade_tables.hpp"
#include "commands/registry.hpp"
#include "io/atomic_file.hpp"

#include <iostream>
#include <memory>

namespace wetdem::cli {

namespace {
struct YadeTablesOptions {
  std::string dir;
  std::string law = "young-laplace";
  std::string table;
  bridge::YadeTableGrid grid;
};

int run_yade_tables(const YadeTablesOptions& o) {
  io::require_writable_folder(o.dir, "--dir");
  const auto law = bridge::make_bridge_law(o.law, {o.table});
  const bridge::YadeTableReport rep = bridge::write_yade_tables(*law, o.dir, o.grid);
  for (const auto& path : rep.paths)
    std::cout << "wrote " << path << '\n';
  std::cout << rep.rows << " rows from law " << o.law << "; " << rep.out_of_range
            << " grid points outside the law's range left out (Yade interpolates over them)\n";
  return 0;
}

void add_yade_tables_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<YadeTablesOptions>(
      app, action, run_yade_tables, "bridge-yade-tables",
      "Write a bridge law as Yade's capillary-law tables M(r=1) ... M(r=10) (8 columns, "
      "groups scaled by the larger radius: D/R2, Su R2/gamma, V/R2^3, F/(2 pi gamma R2))");
  sub->add_option("--dir", o->dir, "Existing output directory")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--law", o->law, "Bridge law (young-laplace, table, toroidal, ...)")->capture_default_str();
  sub->add_option("--table", o->table, "HDF5 table for --law table (written by `wetdem bridge-table`)");
  sub->add_option("--distances", o->grid.distances, "D* blocks per file, from 0 to the largest rupture gap")
      ->capture_default_str();
  sub->add_flag("--quadratic-distances", o->grid.quadratic_distances,
                "Space the D* blocks quadratically (dense at small gaps) instead of linearly");
  sub->add_option("--pressures", o->grid.pressures, "P* = Su R2 / gamma values per block: 0, then geometric")
      ->capture_default_str();
  sub->add_option("--p-min", o->grid.p_min, "First positive P* (> 0)")->capture_default_str();
  sub->add_option("--p-max", o->grid.p_max, "Last P*")->capture_default_str();
  sub->add_option("--contact-angle", o->grid.contact_angle, "Contact angle, rad, in [0, pi/2)")
      ->capture_default_str();
}

const Registrar registrar{"bridge-yade-tables", add_yade_tables_command};
} // namespace

} // namespace wetdem::cli
