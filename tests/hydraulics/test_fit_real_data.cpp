// Real data: Toyoura sand (44 points) and the main drying path of Hostun sand, fitted by wetdem and by two
// independent fitters:
//  - gnuplot's `fit` (run live by this test; Marquardt-Levenberg of its own, no GSL) with starting values
//  read by
//    eye from the data, in the files' own units (cm of head, kPa);
//  - SWRC Fit (Seki 2007), the sample result published with its sample data set, which is the Toyoura file:
//    repository sekika/swrcfit, doc/en/README.md and result.txt ("swrcfit swrc.txt"), printed to 5 digits.
// Both minimise the same unweighted sum of squares, so the minima must agree; tolerances are in units of the
// parameter's standard error, the natural scale of "the same fit".
#include "gnuplot_fit.hpp"
#include "hydraulics/head_units.hpp"
#include "hydraulics/swcc_fit.hpp"
#include "hydraulics/swcc_table.hpp"
#include "io/csv_table.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace wetdem::hydraulics;
using wetdem::hydraulics::test::gnuplot_fit;
using wetdem::hydraulics::test::GnuplotFit;

namespace {
const std::string data_dir = WETDEM_SHARED_DATA_DIR;
const std::string gnuplot = WETDEM_GNUPLOT_EXECUTABLE;

SwccData read_curve(const std::string& file) {
  return swcc_from_table(wetdem::io::CsvTable::read(data_dir + "/" + file));
}

// Our parameter `ours` (in wetdem units, divided by `to_file_units`) against gnuplot's: within 1% of a
// standard error (both stop at a relative cost change ~1e-12, where a parameter is fixed to ~1e-5 SE; 0.01 SE
// leaves room for the flat directions of the 4-5 parameter fits), and the standard errors within 1% of each
// other (the same formula, evaluated with different finite-difference Jacobians at nearly the same point).
void check_against_gnuplot(const FitResult& r, const GnuplotFit& g, const std::string& ours,
                           const std::string& theirs, double to_file_units) {
  const auto& p = r.parameter(ours);
  REQUIRE(p.standard_error.has_value());
  const double v = p.value * to_file_units, se = *p.standard_error * to_file_units;
  INFO(ours << ": wetdem " << v << " +- " << se << ", gnuplot " << g.value(theirs) << " +- "
            << g.error(theirs));
  CHECK(std::abs(v - g.value(theirs)) <= 0.01 * se);
  CHECK(se == Approx(g.error(theirs)).epsilon(0.01));
}

void check_sum_of_squares(const FitResult& r, const GnuplotFit& g) {
  // At a common minimum, a parameter offset of 0.01 SE raises the cost by ~1e-4/ndf relative: 1e-5.
  CHECK(r.sum_of_squares == Approx(g.wssr).epsilon(1e-5));
  CHECK(static_cast<int>(r.points) - 4 - (r.model == RetentionModel::fredlund_xing) == g.ndf);
}

// SWRC Fit's printed value: within `k` standard errors (see the cases for k).
void check_against_swrcfit(const FitResult& r, const std::string& ours, double published,
                           double to_file_units, double k) {
  const auto& p = r.parameter(ours);
  const double v = p.value * to_file_units, se = *p.standard_error * to_file_units;
  INFO(ours << ": wetdem " << v << " +- " << se << ", SWRC Fit " << published);
  CHECK(std::abs(v - published) <= k * se);
}

// What every model shares: the water range (gnuplot names it tr, ts) and the cost at the minimum.
void check_water_range_against_gnuplot(const FitResult& r, const GnuplotFit& g) {
  check_against_gnuplot(r, g, "residual", "tr", 1.0);
  check_against_gnuplot(r, g, "saturated", "ts", 1.0);
  check_sum_of_squares(r, g);
}
// SWRC Fit's qs and qr, within `k` standard errors.
void check_water_range_against_swrcfit(const FitResult& r, double qs, double qr, double k) {
  check_against_swrcfit(r, "saturated", qs, 1.0, k);
  check_against_swrcfit(r, "residual", qr, 1.0, k);
}
} // namespace

TEST_CASE("Toyoura sand: van Genuchten against gnuplot and SWRC Fit", "[hydraulics][validation]") {
  const SwccData d = read_curve("toyoura-sand-swrc.csv");
  REQUIRE(d.suction_Pa.size() == 44);
  const FitResult r = fit_van_genuchten(d.suction_Pa, d.water);
  REQUIRE(r.converged);
  // gnuplot gets the suction in cm of head, as in the file.
  std::vector<double> head;
  for (const double p : d.suction_Pa)
    head.push_back(p / pascal_per_cm_head);
  const auto cm_file = test::write_columns("toyoura_cm.dat", head, d.water);
  const GnuplotFit g = gnuplot_fit(gnuplot, cm_file, "tr + (ts - tr) / (1 + (a*x)**n)**(1 - 1/n)",
                                   {{"ts", 0.39}, {"tr", 0.05}, {"a", 0.02}, {"n", 10.0}}, "toyoura_vg");
  check_against_gnuplot(r, g, "alpha", "a", pascal_per_cm_head); // 1/Pa -> 1/cm
  check_against_gnuplot(r, g, "n", "n", 1.0);
  check_water_range_against_gnuplot(r, g);
  // SWRC Fit (Octave leasqr, its default stopping tolerance, 5 printed digits): qs 0.38671, qr 0.055302,
  // alpha 0.021563 cm^-1, n 15.913, R2 0.99247. Its minimum is the same to within 0.2 SE (alpha: 0.17 SE);
  // accepted 0.25 SE. R^2 to 1e-5 (half a unit of the 5th printed decimal, 5e-6, plus the stopping
  // tolerance).
  check_water_range_against_swrcfit(r, 0.38671, 0.055302, 0.25);
  check_against_swrcfit(r, "alpha", 0.021563, pascal_per_cm_head, 0.25);
  check_against_swrcfit(r, "n", 15.913, 1.0, 0.25);
  CHECK(r.r_squared == Approx(0.99247).margin(1e-5));
  std::filesystem::remove(cm_file);
}

TEST_CASE("Toyoura sand: Brooks-Corey and Fredlund-Xing against gnuplot and SWRC Fit",
          "[hydraulics][validation]") {
  const SwccData d = read_curve("toyoura-sand-swrc.csv");
  std::vector<double> head;
  for (const double p : d.suction_Pa)
    head.push_back(p / pascal_per_cm_head);
  const auto cm_file = test::write_columns("toyoura_cm.dat", head, d.water);

  const FitResult bc = fit_brooks_corey(d.suction_Pa, d.water);
  REQUIRE(bc.converged);
  const GnuplotFit gb = gnuplot_fit(gnuplot, cm_file, "x > hb ? tr + (ts - tr) * (hb/x)**l : ts",
                                    {{"ts", 0.39}, {"tr", 0.05}, {"hb", 40.0}, {"l", 5.0}}, "toyoura_bc");
  check_against_gnuplot(bc, gb, "air_entry", "hb", 1.0 / pascal_per_cm_head); // Pa -> cm
  check_against_gnuplot(bc, gb, "lambda", "l", 1.0);
  check_water_range_against_gnuplot(bc, gb);
  // SWRC Fit BC: qs 0.38316, qr 0.047638, hb 41.704 cm, lambda 7.0104, R2 0.99279. The BC cost has kinks
  // where a point crosses hb; SWRC Fit stopped at another point of lower R^2 (0.99279 < wetdem's and
  // gnuplot's 0.99284), 0.56 SE away in hb. Accepted: within 1 SE, and R^2 not below SWRC Fit's (less half a
  // printed unit).
  check_water_range_against_swrcfit(bc, 0.38316, 0.047638, 1.0);
  check_against_swrcfit(bc, "air_entry", 41.704, 1.0 / pascal_per_cm_head, 1.0);
  check_against_swrcfit(bc, "lambda", 7.0104, 1.0, 1.0);
  CHECK(bc.r_squared >= 0.99279 - 5e-6);

  const FitResult fx = fit_fredlund_xing(d.suction_Pa, d.water);
  REQUIRE(fx.converged);
  const GnuplotFit gf =
      gnuplot_fit(gnuplot, cm_file, "tr + (ts - tr) / (log(exp(1) + (x/a)**n))**m",
                  {{"ts", 0.39}, {"tr", 0.05}, {"a", 45.0}, {"n", 10.0}, {"m", 1.0}}, "toyoura_fx");
  check_against_gnuplot(fx, gf, "a", "a", 1.0 / pascal_per_cm_head);
  check_against_gnuplot(fx, gf, "n", "n", 1.0);
  check_against_gnuplot(fx, gf, "m", "m", 1.0);
  check_water_range_against_gnuplot(fx, gf);
  // SWRC Fit FX (C = 1): qs 0.38442, qr 0.034417, a 44.142 cm, m 1.1128, n 24.028, R2 0.99414; as for VG.
  check_water_range_against_swrcfit(fx, 0.38442, 0.034417, 0.25);
  check_against_swrcfit(fx, "a", 44.142, 1.0 / pascal_per_cm_head, 0.25);
  check_against_swrcfit(fx, "m", 1.1128, 1.0, 0.25);
  check_against_swrcfit(fx, "n", 24.028, 1.0, 0.25);
  CHECK(fx.r_squared == Approx(0.99414).margin(1e-5));
  std::filesystem::remove(cm_file);
}

TEST_CASE("Hostun sand: the main drying path is identified from the measuring sequence",
          "[hydraulics][validation]") {
  // The file lists the measurements in order: drying from 0 to 2.59 kPa (lines 5-21), a wetting scan back to
  // 0.99 kPa, a drying scan that passes 2.59 kPa at 2.77 kPa and goes on to 49.98 kPa (lines 41-48), then the
  // main wetting path. Main drying = the points beyond every earlier suction (swcc_table.hpp).
  const SwccData all = read_curve("hostun-sand-retention.csv");
  REQUIRE(all.suction_Pa.size() == 71);
  const SwccData d = select_points(all, main_drying_path(all.suction_Pa));
  std::vector<std::size_t> expected_lines;
  for (std::size_t l = 5; l <= 21; ++l)
    expected_lines.push_back(l);
  for (std::size_t l = 41; l <= 48; ++l)
    expected_lines.push_back(l);
  CHECK(d.lines == expected_lines);
  CHECK(d.suction_Pa.front() == 0.0);
  CHECK(d.suction_Pa.back() == Approx(49980.0).epsilon(1e-15));
  CHECK(d.suction_column == "suction_kPa");
  CHECK(d.water_column == "saturation");
}

TEST_CASE("Hostun sand main drying: van Genuchten, Brooks-Corey, Fredlund-Xing against gnuplot",
          "[hydraulics][validation]") {
  const SwccData all = read_curve("hostun-sand-retention.csv");
  const SwccData d = select_points(all, main_drying_path(all.suction_Pa));
  std::vector<double> kPa;
  for (const double p : d.suction_Pa)
    kPa.push_back(p / 1e3);
  const auto file = test::write_columns("hostun_kPa.dat", kPa, d.water);

  const FitResult vg = fit_van_genuchten(d.suction_Pa, d.water);
  REQUIRE(vg.converged);
  const GnuplotFit g = gnuplot_fit(gnuplot, file, "tr + (ts - tr) / (1 + (a*x)**n)**(1 - 1/n)",
                                   {{"ts", 1.0}, {"tr", 0.05}, {"a", 0.5}, {"n", 4.0}}, "hostun_vg");
  check_against_gnuplot(vg, g, "alpha", "a", 1e3); // 1/Pa -> 1/kPa
  check_against_gnuplot(vg, g, "n", "n", 1.0);
  check_water_range_against_gnuplot(vg, g);

  const FitResult bc = fit_brooks_corey(d.suction_Pa, d.water);
  REQUIRE(bc.converged);
  const GnuplotFit gb = gnuplot_fit(gnuplot, file, "x > hb ? tr + (ts - tr) * (hb/x)**l : ts",
                                    {{"ts", 1.0}, {"tr", 0.05}, {"hb", 1.5}, {"l", 2.0}}, "hostun_bc");
  check_against_gnuplot(bc, gb, "air_entry", "hb", 1e-3);
  check_against_gnuplot(bc, gb, "lambda", "l", 1.0);
  check_sum_of_squares(bc, gb);

  const FitResult fx = fit_fredlund_xing(d.suction_Pa, d.water);
  REQUIRE(fx.converged);
  const GnuplotFit gf =
      gnuplot_fit(gnuplot, file, "tr + (ts - tr) / (log(exp(1) + (x/a)**n))**m",
                  {{"ts", 1.0}, {"tr", 0.05}, {"a", 1.7}, {"n", 5.0}, {"m", 1.0}}, "hostun_fx");
  check_against_gnuplot(fx, gf, "a", "a", 1e-3);
  check_against_gnuplot(fx, gf, "n", "n", 1.0);
  check_against_gnuplot(fx, gf, "m", "m", 1.0);
  check_sum_of_squares(fx, gf);
  std::filesystem::remove(file);
}
