#include "bridge/yade_tables.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

namespace wetdem::bridge {

const std::vector<std::string>& yade_ratio_names() {
  static const std::vector<std::string> names{"1", "1.1", "1.25", "1.5", "1.75", "2", "3", "4", "5", "10"};
  return names;
}

namespace {
constexpr double rad_to_deg = 180.0 / std::numbers::pi;

struct Row {
  double d, p, v, f, delta1, delta2;
};

// Units: R2 = 1, gamma = 1, so Su = P*, gap = D*, V = V*, F* = F / (2 pi).
struct ScaledLaw {
  const BridgeLaw& law;
  double ratio, contact_angle;
  // NaN where the law has no answer (a law's validity limit, e.g. the toroidal circle at very low suction).
  double rupture(double p) const {
    try {
      return law.rupture_gap(1.0 / ratio, 1.0, p, contact_angle, 1.0);
    } catch (const InputError&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  }
  bool row(double d, double p, Row& out, YadeTableReport& rep) const {
    try {
      const BridgeState s = law.evaluate({1.0 / ratio, 1.0, d, p, contact_angle, 1.0});
      if (!s.exists) return false;
      out = {d,
             p,
             s.volume,
             s.force / (2.0 * std::numbers::pi),
             s.filling_angle_1 * rad_to_deg,
             s.filling_angle_2 * rad_to_deg};
      return true;
    } catch (const InputError&) {
      ++rep.out_of_range;
      return false;
    }
  }
  // The suction at which gap d ruptures: D_rupt(P) decreases with P; bisection in log P to 1e-12 relative.
  // A NaN (no answer, only at low suction where the gaps are largest) counts as not ruptured.
  double rupture_suction(double d, double p_hi) const {
    if (rupture(p_hi) >= d) return p_hi;
    double lo = 0.0, hi = p_hi;
    for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
      const double mid = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
      const double g = rupture(mid);
      (std::isnan(g) || g >= d ? lo : hi) = mid;
    }
    return lo;
  }
  // The largest rupture gap the law gives on the pressure grid (the first P* it can answer).
  double largest_rupture(const std::vector<double>& pressures) const {
    for (double p : pressures)
      if (const double g = rupture(p); !std::isnan(g)) return g;
    throw InputError("Yade table r = " + std::to_string(ratio) +
                     ": the law gives no rupture gap on the P* grid");
  }
};

std::vector<double> pressure_grid(const YadeTableGrid& g) {
  std::vector<double> p{0.0};
  const int n = g.pressures - 1;
  for (int k = 0; k < n; ++k)
    p.push_back(g.p_min * std::pow(g.p_max / g.p_min, n > 1 ? static_cast<double>(k) / (n - 1) : 0.0));
  return p;
}

std::vector<Row> block(const ScaledLaw& law, double d, const std::vector<double>& pressures, double p_max,
                       YadeTableReport& rep) {
  std::vector<Row> rows;
  Row r{};
  const double p_rupt = law.rupture_suction(d, p_max);
  for (double p : pressures)
    if (p < p_rupt && law.row(d, p, r, rep)) rows.push_back(r);
  if (p_rupt > 0.0 && p_rupt < p_max && law.row(d, p_rupt, r, rep)) rows.push_back(r);
  return rows;
}

void append_row(std::string& out, const Row& r) {
  char line[256]; // nn11, nn33 (liquid-gas surface integrals) are not computed: written as 0
  const int n = std::snprintf(line, sizeof line, "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t0\t0\n", r.d, r.p,
                              r.v, r.f, r.delta1, r.delta2);
  out.append(line, static_cast<std::size_t>(n));
}

// One file in one piece, through the checked atomic writer (issue #17).
void write_file(const std::string& path, const std::string& ratio_name,
                const std::vector<std::vector<Row>>& blocks) {
  std::string out = ratio_name + "\n" + std::to_string(blocks.size()) + "\n";
  for (const auto& b : blocks) {
    out += std::to_string(b.size()) + "\t0\t0\t0\t0\t0\t0\t0\n";
    for (const Row& r : b)
      append_row(out, r);
  }
  io::write_text_atomically(path, out);
}
} // namespace

YadeTableReport write_yade_tables(const BridgeLaw& law, const std::string& dir, const YadeTableGrid& grid) {
  require_input(grid.distances >= 2, "--distances", grid.distances, "at least 2 D* blocks");
  require_input(grid.pressures >= 3, "--pressures", grid.pressures, "at least 3 P* values");
  require_positive("--p-min", grid.p_min);
  require_input(grid.p_max > grid.p_min, "--p-max", grid.p_max, "greater than --p-min");
  require_input(grid.contact_angle >= 0.0 && grid.contact_angle < std::numbers::pi / 2, "--contact-angle",
                grid.contact_angle, "in [0, pi/2) rad");
  const std::vector<double> pressures = pressure_grid(grid);
  YadeTableReport rep;
  for (const std::string& name : yade_ratio_names()) {
    const ScaledLaw scaled{law, std::stod(name), grid.contact_angle};
    // D* from 0 (Yade needs the first block at D* = 0) to just inside the largest rupture gap.
    const double d_max = scaled.largest_rupture(pressures) * (1.0 - 1e-9);
    std::vector<std::vector<Row>> blocks;
    for (int k = 0; k < grid.distances; ++k) {
      const double x = static_cast<double>(k) / (grid.distances - 1);
      const double d = grid.quadratic_distances ? d_max * x * x : d_max * x;
      std::vector<Row> b = block(scaled, d, pressures, grid.p_max, rep);
      if (b.size() < 2) break; // Yade interpolates within a block: a block needs two rows (none: it crashes)
      rep.rows += static_cast<long>(b.size());
      blocks.push_back(std::move(b));
    }
    rep.paths.push_back((std::filesystem::path(dir) / ("M(r=" + name + ")")).string());
    write_file(rep.paths.back(), name, blocks);
  }
  return rep;
}

} // namespace wetdem::bridge
