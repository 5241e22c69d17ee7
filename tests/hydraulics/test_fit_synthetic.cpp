// Fits of synthetic curves with known parameters across the paper's range (Wang & Li 2015, Tables 1 and 2:
// alpha 0.003-0.345 cm^-1, n 1.6-2.1), with and without seeded noise.
#include "hydraulics/air_entry.hpp"
#include "hydraulics/head_units.hpp"
#include "hydraulics/swcc_fit.hpp"
#include "synthetic_curves.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <thread>
#include <utility>

using namespace wetdem::hydraulics;
using wetdem::hydraulics::test::sample_curve;

namespace {
// Suctions from alpha psi = 0.01 to 1000 (Se from 1 - 2e-4 down to below 0.02 for n = 1.6), 40 points.
test::Curve vg_curve(const VanGenuchten& vg, double sigma, std::uint64_t seed) {
  return sample_curve([&](double psi) { return vg.water(psi); }, 0.01 / vg.alpha, 1000.0 / vg.alpha, 40,
                      sigma, seed);
}

void check_within_se(const FitResult& r, const char* name, double truth, double k) {
  const auto& p = r.parameter(name);
  REQUIRE(p.standard_error.has_value());
  INFO(name << " = " << p.value << " +- " << *p.standard_error << ", truth " << truth);
  CHECK(std::abs(p.value - truth) <= k * *p.standard_error);
}

// A model's curve sampled at 60 points over [lo, hi] (Pa), exactly and with noise 0.004 (seed); `fit` of the
// noisy samples must recover each of `truth` within 4 SE. Returns the fit of the exact samples (converged),
// for the case's own checks to solver precision.
template <class Model, class Fit>
FitResult fit_exact_and_noisy(const Model& model, Fit fit, double lo, double hi, std::uint64_t seed,
                              std::initializer_list<std::pair<const char*, double>> truth) {
  const auto water = [&](double p) { return model.water(p); };
  const auto exact = sample_curve(water, lo, hi, 60);
  const FitResult r = fit(exact.suction, exact.water);
  REQUIRE(r.converged);
  const auto noisy = sample_curve(water, lo, hi, 60, 0.004, seed);
  const FitResult rn = fit(noisy.suction, noisy.water);
  REQUIRE(rn.converged);
  for (const auto& [name, value] : truth)
    check_within_se(rn, name, value, 4.0);
  return r;
}
} // namespace

TEST_CASE("vg: exact curves across the paper's range are recovered to solver precision",
          "[hydraulics][fit]") {
  for (double alpha_cm : {0.003, 0.026, 0.345})
    for (double n : {1.6, 1.85, 2.1}) {
      const VanGenuchten truth{alpha_per_Pa_from_per_cm(alpha_cm), n, 0.05, 0.40};
      const test::Curve c = vg_curve(truth, 0.0, 1);
      const FitResult r = fit_van_genuchten(c.suction, c.water);
      INFO("alpha " << alpha_cm << " cm^-1, n " << n << ": " << r.message);
      REQUIRE(r.converged);
      // Noise-free data: only the solver's stopping tests (xtol, gtol 1e-12) and the central-difference
      // Jacobian (relative error ~1e-10) limit the agreement: 1e-9 relative.
      CHECK(r.value("alpha") == Approx(truth.alpha).epsilon(1e-9));
      CHECK(r.value("n") == Approx(n).epsilon(1e-9));
      CHECK(r.value("residual") == Approx(0.05).epsilon(1e-9));
      CHECK(r.value("saturated") == Approx(0.40).epsilon(1e-9));
      CHECK(r.r_squared == Approx(1.0).margin(1e-12));
      // The air entry 1/alpha is the reciprocal of the fitted alpha in Pa.
      REQUIRE(r.air_entry.inverse_alpha.has_value());
      CHECK(*r.air_entry.inverse_alpha == Approx(pascal_per_cm_head / alpha_cm).epsilon(1e-7));
    }
}

TEST_CASE("vg: noisy curves across the paper's range: truth within 4 standard errors", "[hydraulics][fit]") {
  // sigma = 0.004 in water content on a 0.35 range (about 1% of the range), 40 points. If the asymptotic
  // standard errors are right, each estimate is within 4 SE of the truth with probability 0.99994; the 36
  // checks below are for fixed seeds, so the outcome is deterministic.
  std::uint64_t seed = 100;
  for (double alpha_cm : {0.003, 0.026, 0.345})
    for (double n : {1.6, 1.85, 2.1}) {
      const VanGenuchten truth{alpha_per_Pa_from_per_cm(alpha_cm), n, 0.05, 0.40};
      const test::Curve c = vg_curve(truth, 0.004, ++seed);
      const FitResult r = fit_van_genuchten(c.suction, c.water);
      INFO("alpha " << alpha_cm << " cm^-1, n " << n << ", seed " << seed << ": " << r.message);
      REQUIRE(r.converged);
      check_within_se(r, "alpha", truth.alpha, 4.0);
      check_within_se(r, "n", n, 4.0);
      check_within_se(r, "residual", 0.05, 4.0);
      check_within_se(r, "saturated", 0.40, 4.0);
      // The noise sets the scale of the misfit: RMSE ~ sigma sqrt((N - P)/N), N = 40, P = 4; its relative
      // spread is 1/sqrt(2 (N - P)) = 11.8%, so within 3 of those (35%).
      CHECK(r.rmse == Approx(0.004 * std::sqrt(36.0 / 40.0)).epsilon(0.35));
    }
}

TEST_CASE("vg: standard errors have their nominal coverage", "[hydraulics][fit]") {
  // 300 replicates of one curve (alpha 0.026 cm^-1, n 1.85): |n_hat - n| <= SE should hold in 68.3% of them.
  // Binomial standard deviation sqrt(0.683 * 0.317 / 300) = 2.7%; accepted 60-77% (3 sigma).
  const VanGenuchten truth{alpha_per_Pa_from_per_cm(0.026), 1.85, 0.05, 0.40};
  int inside_n = 0, inside_alpha = 0;
  const int replicates = 300;
  for (int k = 0; k < replicates; ++k) {
    const test::Curve c = vg_curve(truth, 0.004, 5000 + static_cast<std::uint64_t>(k));
    const FitResult r = fit_van_genuchten(c.suction, c.water);
    REQUIRE(r.converged);
    inside_n += std::abs(r.value("n") - truth.n) <= *r.parameter("n").standard_error;
    inside_alpha += std::abs(r.value("alpha") - truth.alpha) <= *r.parameter("alpha").standard_error;
  }
  const double fn = static_cast<double>(inside_n) / replicates,
               fa = static_cast<double>(inside_alpha) / replicates;
  INFO("coverage n " << fn << ", alpha " << fa);
  CHECK(fn >= 0.60);
  CHECK(fn <= 0.77);
  CHECK(fa >= 0.60);
  CHECK(fa <= 0.77);
}

TEST_CASE("vg: fixed residual and saturated are held and not reported with errors", "[hydraulics][fit]") {
  const VanGenuchten truth{alpha_per_Pa_from_per_cm(0.031), 1.68, 0.0, 1.0};
  const test::Curve c = vg_curve(truth, 0.003, 7);
  FitOptions o;
  o.fixed_residual = 0.0;
  o.fixed_saturated = 1.0;
  const FitResult r = fit_van_genuchten(c.suction, c.water, o);
  REQUIRE(r.converged);
  CHECK(r.value("residual") == 0.0);
  CHECK(r.value("saturated") == 1.0);
  CHECK(r.parameter("residual").fixed);
  CHECK_FALSE(r.parameter("saturated").standard_error.has_value());
  check_within_se(r, "alpha", truth.alpha, 4.0);
  check_within_se(r, "n", truth.n, 4.0);
}

TEST_CASE("bc and fx: exact and noisy curves are recovered", "[hydraulics][fit]") {
  const BrooksCorey bc{2500.0, 1.4, 0.06, 0.38};
  // BC: the air entry sits between samples; 60 points from psi_b/10 to 1000 psi_b.
  const FitResult rb =
      fit_exact_and_noisy(bc, [](const auto& x, const auto& y) { return fit_brooks_corey(x, y); }, 250.0,
                          2.5e6, 11, {{"air_entry", 2500.0}, {"lambda", 1.4}});
  CHECK(rb.value("air_entry") == Approx(2500.0).epsilon(1e-7));
  CHECK(rb.value("lambda") == Approx(1.4).epsilon(1e-7));
  CHECK(rb.value("residual") == Approx(0.06).epsilon(1e-7));
  CHECK(*rb.air_entry.tangent == Approx(2500.0).epsilon(1e-7));

  const FredlundXing fx{3000.0, 2.5, 1.3, 0.03, 0.42, std::nullopt};
  const FitResult rf =
      fit_exact_and_noisy(fx, [](const auto& x, const auto& y) { return fit_fredlund_xing(x, y); }, 30.0, 3e7,
                          12, {{"a", 3000.0}, {"n", 2.5}, {"m", 1.3}});
  CHECK(rf.value("a") == Approx(3000.0).epsilon(1e-6));
  CHECK(rf.value("n") == Approx(2.5).epsilon(1e-6));
  CHECK(rf.value("m") == Approx(1.3).epsilon(1e-6));

  // Fredlund-Xing with the correction factor C(psi) (original form: residual 0).
  FitOptions o;
  o.fx_correction = FxCorrection{};
  o.fixed_residual = 0.0;
  const FredlundXing fxc{3000.0, 2.5, 1.3, 0.0, 0.42, FxCorrection{}};
  const auto fxc_exact = sample_curve([&](double p) { return fxc.water(p); }, 30.0, 3e8, 60);
  const FitResult rc = fit_fredlund_xing(fxc_exact.suction, fxc_exact.water, o);
  REQUIRE(rc.converged);
  CHECK(rc.value("a") == Approx(3000.0).epsilon(1e-6));
  CHECK(rc.value("m") == Approx(1.3).epsilon(1e-6));
  REQUIRE(rc.fx_correction.has_value());
}

TEST_CASE("vg: the fit does not depend on the order of the points and repeats exactly", "[hydraulics][fit]") {
  const VanGenuchten truth{alpha_per_Pa_from_per_cm(0.021), 1.81, 0.05, 0.40};
  test::Curve c = vg_curve(truth, 0.004, 21);
  const FitResult forward = fit_van_genuchten(c.suction, c.water);
  const FitResult again = fit_van_genuchten(c.suction, c.water);
  REQUIRE(forward.converged);
  // Same input, same output, to the bit (no randomness, no threads).
  for (const char* name : {"alpha", "n", "residual", "saturated"})
    CHECK(again.value(name) == forward.value(name));
  std::reverse(c.suction.begin(), c.suction.end());
  std::reverse(c.water.begin(), c.water.end());
  const FitResult reversed = fit_van_genuchten(c.suction, c.water);
  REQUIRE(reversed.converged);
  // Reversed order only reorders the sums, so the iterates differ in the last digits and the solver stops at
  // a slightly different point of the minimum: measured between 1e-11 and 1e-8 SE apart; accepted 1e-8 SE.
  for (const char* name : {"alpha", "n", "residual", "saturated"})
    CHECK(std::abs(reversed.value(name) - forward.value(name)) <=
          1e-8 * *forward.parameter(name).standard_error);
}

TEST_CASE("starting values: one rule from alpha 1e-6 to 1 1/Pa and n 1.15 to 20, bc and fx alike",
          "[hydraulics][fit]") {
  // Far beyond the paper's range, with no per-case tuning: exact curves are recovered to 1e-6 relative (the
  // stopping tests end at ~1e-10 on these well-posed problems; 1e-6 leaves margin for the flattest, n = 1.15,
  // whose curve still holds Se = 0.36 at the largest suction), noisy ones converge.
  for (double alpha : {1e-6, 1e-4, 1e-2, 1.0})
    for (double n : {1.15, 1.6, 3.0, 10.0, 20.0}) {
      const VanGenuchten truth{alpha, n, 0.05, 0.40};
      const FitResult exact =
          fit_van_genuchten(vg_curve(truth, 0.0, 9).suction, vg_curve(truth, 0.0, 9).water);
      INFO("alpha " << alpha << " 1/Pa, n " << n << ": " << exact.message);
      REQUIRE(exact.converged);
      CHECK(exact.value("alpha") == Approx(alpha).epsilon(1e-6));
      CHECK(exact.value("n") == Approx(n).epsilon(1e-6));
      const test::Curve noisy = vg_curve(truth, 0.004, 9);
      CHECK(fit_van_genuchten(noisy.suction, noisy.water).converged);
    }
  for (double hb : {1.0, 1e3, 1e6})
    for (double lambda : {0.2, 1.0, 8.0}) {
      const BrooksCorey truth{hb, lambda, 0.05, 0.40};
      const auto c = sample_curve([&](double p) { return truth.water(p); }, hb / 10, hb * 1e3, 50);
      const FitResult r = fit_brooks_corey(c.suction, c.water);
      INFO("bc air entry " << hb << " Pa, lambda " << lambda << ": " << r.message);
      REQUIRE(r.converged);
      CHECK(r.value("lambda") == Approx(lambda).epsilon(1e-6));
      CHECK(r.value("air_entry") == Approx(hb).epsilon(1e-6));
    }
  for (double a : {1.0, 1e3, 1e6})
    for (double n : {0.8, 3.0, 8.0})
      for (double m : {0.5, 2.0}) {
        const FredlundXing truth{a, n, m, 0.03, 0.40, std::nullopt};
        const auto c = sample_curve([&](double p) { return truth.water(p); }, a / 100, a * 1e4, 50);
        const FitResult r = fit_fredlund_xing(c.suction, c.water);
        INFO("fx a " << a << " Pa, n " << n << ", m " << m << ": " << r.message);
        REQUIRE(r.converged);
        CHECK(r.value("n") == Approx(n).epsilon(1e-5));
        CHECK(r.value("m") == Approx(m).epsilon(1e-5));
      }
}

TEST_CASE("vg with Burdine's restriction m = 1 - 2/n: recovery, air entry, Burdine kr", "[hydraulics][fit]") {
  FitOptions o;
  o.vg_restriction = PoreModel::burdine;
  for (double n : {2.3, 3.0, 5.0}) {
    const VanGenuchten truth{alpha_per_Pa_from_per_cm(0.026), n, 0.05, 0.40, PoreModel::burdine};
    const test::Curve c = vg_curve(truth, 0.0, 1);
    const FitResult r = fit_van_genuchten(c.suction, c.water, o);
    INFO("n " << n << ": " << r.message);
    REQUIRE(r.converged);
    CHECK(r.vg_restriction == PoreModel::burdine);
    CHECK(r.value("alpha") == Approx(truth.alpha).epsilon(1e-9)); // as for Mualem's restriction
    CHECK(r.value("n") == Approx(n).epsilon(1e-9));
    CHECK(r.van_genuchten().m() == Approx(1 - 2 / n).epsilon(1e-9));
    // The tangent construction holds for any m; the closed form against the numerical one (as in
    // test_air_entry.cpp, 1e-6 relative).
    const double numeric = tangent_air_entry([&](double p) { return truth.effective_saturation(p); },
                                             1e-3 / truth.alpha, 1e3 / truth.alpha);
    CHECK(*r.air_entry.tangent == Approx(numeric).epsilon(1e-6));
    // A Mualem-restricted fit of the same data is a different curve: its n differs.
    const FitResult mualem = fit_van_genuchten(c.suction, c.water);
    if (mualem.converged) CHECK(std::abs(mualem.value("n") - n) > 0.1);
  }
}

TEST_CASE("vg: fits from several threads give the serial results to the bit", "[hydraulics][fit]") {
  // The harness may fit many curves concurrently; GSL's error handler is process-wide (see
  // bounded_least_squares.cpp), everything else is per fit.
  std::vector<test::Curve> curves;
  std::vector<FitResult> serial;
  for (std::uint64_t k = 0; k < 8; ++k) {
    const VanGenuchten truth{alpha_per_Pa_from_per_cm(0.003 + 0.04 * static_cast<double>(k)), 1.7, 0.05, 0.4};
    curves.push_back(vg_curve(truth, 0.004, 300 + k));
    serial.push_back(fit_van_genuchten(curves.back().suction, curves.back().water));
  }
  std::vector<FitResult> parallel(curves.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < curves.size(); ++k)
    threads.emplace_back([&, k] { parallel[k] = fit_van_genuchten(curves[k].suction, curves[k].water); });
  for (auto& t : threads)
    t.join();
  for (std::size_t k = 0; k < curves.size(); ++k) {
    REQUIRE(parallel[k].converged == serial[k].converged);
    for (const char* name : {"alpha", "n", "residual", "saturated"})
      CHECK(parallel[k].value(name) == serial[k].value(name));
  }
}
