// Generation of the bridge table (bridge/table.hpp): every node an exact Young-Laplace bridge
// (bridge/young_laplace.hpp), computed on its own, so the table does not depend on the thread count. The
// lookups are in table_kernels.cpp (kernels) and table_cache.cpp (the slice cache), the HDF5 file in
// table_hdf5.cpp.
#include "bridge/dimensionless.hpp"
#include "bridge/table.hpp"
#include "bridge/young_laplace.hpp"
#include "core/errors.hpp"
#include "core/parallel_errors.hpp"
#include "core/version.hpp"

#include <cmath>
#include <string>

namespace wetdem::bridge {

namespace {
void check_grid(const BridgeTableGrid& g) {
  require_input(std::isfinite(g.ratio_max) && g.ratio_max > 1.0, "table ratio_max", g.ratio_max,
                "must be a finite number > 1");
  require_input(g.ratio_nodes >= 4, "table ratio_nodes", g.ratio_nodes, "must be >= 4 (cubic stencils)");
  require_positive("table suction_min (r Su / gamma)", g.suction_min);
  require_input(std::isfinite(g.suction_max) && g.suction_max > g.suction_min, "table suction_max",
                g.suction_max, "must be finite and > suction_min");
  require_input(g.suction_nodes >= 4, "table suction_nodes", g.suction_nodes,
                "must be >= 4 (cubic stencils)");
  require_input(g.gap_nodes >= 4, "table gap_nodes", g.gap_nodes, "must be >= 4 (cubic stencils)");
  require_input(g.rupture_refinement >= 1 && g.rupture_refinement <= 64, "table rupture_refinement",
                g.rupture_refinement, "must be an integer in [1, 64]");
  check_rupture_inputs(1.0, 1.0, 1.0, g.contact_angle, 1.0);
}

} // namespace

void set_table_axes(BridgeTable& t) {
  const BridgeTableGrid& g = t.grid;
  t.ln_ratio = {0.0, std::log(g.ratio_max), g.ratio_nodes};
  t.ln_suction = {std::log(g.suction_min), std::log(g.suction_max), g.suction_nodes};
  t.w = {0.0, 1.0, g.gap_nodes};
  t.rupture_ln_ratio = {t.ln_ratio.lo, t.ln_ratio.hi, (g.ratio_nodes - 1) * g.rupture_refinement + 1};
  t.rupture_ln_suction = {t.ln_suction.lo, t.ln_suction.hi, (g.suction_nodes - 1) * g.rupture_refinement + 1};
}

void set_table_rupture(BridgeTable& t) {
  t.rupture.resize(t.ln_rupture.size());
  for (std::size_t i = 0; i < t.ln_rupture.size(); ++i)
    t.rupture[i] = std::exp(t.ln_rupture[i]);
}

namespace {
// The nodes of one (ratio, suction) line of the table: w = 0 .. 1 below the rupture gap.
void generate_nodes(BridgeTable& t, int ik, int is, const YoungLaplaceSettings& generator) {
  const BridgeTableGrid& grid = t.grid;
  const double k = std::exp(t.ln_ratio.at(ik)), s = std::exp(t.ln_suction.at(is));
  const double rupt = young_laplace_rupture_gap(k, s, grid.contact_angle, generator); // w = 0 exactly
  for (int iw = 0; iw < t.w.n; ++iw) {
    const double w = t.w.at(iw);
    const ScaledState b = young_laplace_bridge({k, rupt * (1.0 - w * w), s, grid.contact_angle}, generator);
    if (!b.exists) throw CheckFailure("bridge table: no young-laplace bridge at a node below rupture");
    t.nodes[t.node(ik, is, 0, iw)] = std::sqrt(std::sqrt(b.volume));
    t.nodes[t.node(ik, is, 1, iw)] = std::sqrt(b.force);
    t.nodes[t.node(ik, is, 2, iw)] = b.filling_angle_1;
    t.nodes[t.node(ik, is, 3, iw)] = b.filling_angle_2;
    t.nodes[t.node(ik, is, 4, iw)] = b.neck_radius;
  }
}
} // namespace

BridgeTable generate_bridge_table(const BridgeTableGrid& grid, const YoungLaplaceSettings& generator) {
  check_grid(grid);
  BridgeTable t;
  t.grid = grid;
  t.generator = generator;
  set_table_axes(t);
  t.generated_by = std::string("wetdem ") + version_string + ", law young-laplace";
  const int nk = t.ln_ratio.n, ns = t.ln_suction.n, nw = t.w.n;
  const int rk = t.rupture_ln_ratio.n, rs = t.rupture_ln_suction.n;
  t.nodes.assign(static_cast<std::size_t>(nk) * ns * nw * BridgeTable::fields, 0.0);
  t.ln_rupture.assign(static_cast<std::size_t>(rk) * rs, 0.0);
  // Every node is computed on its own: the table does not depend on the schedule or the thread count. A
  // node that throws (e.g. a grid beyond the generator's range) is rethrown after its loop.
  ParallelErrors errors;
#pragma omp parallel for schedule(dynamic) collapse(2)
  for (int ik = 0; ik < rk; ++ik)
    for (int is = 0; is < rs; ++is)
      errors.run(static_cast<std::int64_t>(ik) * rs + is, [&] {
        const double k = std::exp(t.rupture_ln_ratio.at(ik)), s = std::exp(t.rupture_ln_suction.at(is));
        t.ln_rupture[static_cast<std::size_t>(ik) * rs + is] =
            std::log(young_laplace_rupture_gap(k, s, grid.contact_angle, generator));
      });
  errors.rethrow();
#pragma omp parallel for schedule(dynamic) collapse(2)
  for (int ik = 0; ik < nk; ++ik)
    for (int is = 0; is < ns; ++is)
      errors.run(static_cast<std::int64_t>(ik) * ns + is, [&] { generate_nodes(t, ik, is, generator); });
  errors.rethrow();
  set_table_rupture(t);
  return t;
}

} // namespace wetdem::bridge
