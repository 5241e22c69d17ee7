#include "bridge/yade_tables.hpp"

#include "bridge/young_laplace.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace wetdem::bridge {

std::string yade_table_name(double ratio) {
  std::ostringstream name;
  name << "M(r=" << ratio << ")"; // default stream formatting: 1, 1.1, 1.25, 10
  return name.str();
}

std::vector<std::string> write_yade_tables(const std::string& directory, const YadeTableGrid& g) {
  require_input(g.suction_nodes >= 2, "yade table suction_nodes", g.suction_nodes, "must be >= 2");
  require_input(g.gap_nodes >= 2, "yade table gap_nodes", g.gap_nodes, "must be >= 2");
  require_positive("yade table suction_min", g.suction_min);
  require_input(g.suction_max > g.suction_min, "yade table suction_max", g.suction_max,
                "must be > suction_min");
  std::vector<std::string> written;
  constexpr double deg = 180.0 / std::numbers::pi;
  for (const double r : g.ratios) {
    require_input(r >= 1.0, "yade table ratio R2/R1", r, "must be >= 1 (R1 is the smaller sphere)");
    // In units of R1 for the solver: gap_R1 = D r, s_R1 = P / r.
    std::vector<double> suction(static_cast<std::size_t>(g.suction_nodes));
    for (int i = 0; i < g.suction_nodes; ++i)
      suction[static_cast<std::size_t>(i)] =
          g.suction_min *
          std::pow(g.suction_max / g.suction_min, static_cast<double>(i) / (g.suction_nodes - 1));
    std::vector<double> rupture; // D_rupt / R2 at each suction
    for (const double p : suction)
      rupture.push_back(young_laplace_rupture_gap(r, p / r, g.contact_angle) / r);
    const std::string path = directory + "/" + yade_table_name(r);
    std::ostringstream out; // written in one piece through the checked atomic writer (issue #17)
    out.precision(17);      // round-trips every double: a row re-evaluates to itself
    out << r << '\n' << g.gap_nodes << '\n';
    for (int j = 0; j < g.gap_nodes; ++j) {
      const double d = rupture.front() * j / (g.gap_nodes - 1) * (1.0 - 1e-9); // below rupture at suction_min
      std::ostringstream rows;
      rows.precision(17);
      int n = 0;
      for (std::size_t i = 0; i < suction.size() && d <= rupture[i]; ++i) {
        const ScaledState b = young_laplace_bridge({r, d * r, suction[i] / r, g.contact_angle});
        if (!b.exists) break;
        rows << d << ' ' << suction[i] << ' ' << b.volume / (r * r * r) << ' '
             << b.force / (2.0 * std::numbers::pi * r) << ' ' << b.filling_angle_1 * deg << ' '
             << b.filling_angle_2 * deg << '\n';
        ++n;
      }
      out << n << '\n' << rows.str();
    }
    io::write_text_atomically(path, out.str());
    written.push_back(path);
  }
  return written;
}

} // namespace wetdem::bridge
