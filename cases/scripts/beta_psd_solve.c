/* The beta PSD of Wang & Li (2015) section 4.1 for a given d50 and Cu: the paper prints only d50 and Cu of its
 * four PSDs (Fig. 10 with the curves is not in the text), so the shape is OUR choice, constrained by them.
 *
 * F(d) = I_x(a, b), x = (d - dmin) / (dmax - dmin) (model/dem/psd.hpp; the same gsl_sf_beta_inc as wetdem).
 * With a = b = 1 (uniform by mass) Cu = (1 + 0.6 (s - 1)) / (1 + 0.1 (s - 1)) for the span s = dmax / dmin:
 * Cu 5.2 needs s = 53 and Cu 6 is never reached (Cu -> 6 as s -> inf), far too wide for 10,000 spheres to
 * hold the largest grains. So the well-graded PSDs 2 and 3 take a = b < 1 (symmetric in x, mass weighted
 * towards both ends of a narrower span), and the two free numbers (a = b and s) are fixed by two conditions:
 *   Cu = d60 / d10 = the paper's value, and
 *   Cc = d30^2 / (d10 d60) = 1, the lower bound of "well graded" (ASTM D2487: 1 <= Cc <= 3; the paper calls
 *        PSDs 2 and 3 well graded): the narrowest span of the symmetric family that is well graded.
 * d50 then sets dmin (x50 = 1/2 for a = b): d50 = dmin (1 + (s - 1) / 2).
 *
 * A third argument sets another Cc (the shape sensitivity of docs/platform-study.md). Along the symmetric
 * family a larger Cc needs a wider span at the same Cu: at Cu 6, Cc 1.1 / 1.2 / 1.3 need spans 12.4 / 15.0 /
 * 20.1, and Cc is bounded by about 1.48 (span 200), so most of ASTM's well-graded range (1 <= Cc <= 3) is out
 * of its reach (an asymmetric a != b would be needed; not done).
 *
 * Build and run:  cc -O2 cases/scripts/beta_psd_solve.c -o /tmp/beta_psd_solve -lgsl -lgslcblas -lm
 *                 /tmp/beta_psd_solve 0.2 5.2     # d50 in mm, Cu (Cc 1)
 *                 /tmp/beta_psd_solve 0.1 6 2     # d50 in mm, Cu, Cc
 * Output for the paper's PSDs 2 and 3 (used in the psd-study cases, psd2 and psd3 scenes):
 *   PSD 2 (d50 0.2 mm, Cu 5.2): see the scene files' comments (printed by this program)
 *   PSD 3 (d50 0.1 mm, Cu 6.0): idem
 */
#include <gsl/gsl_sf_gamma.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* x at which I_x(a, a) = p, by bisection (200 halvings reach round-off; GSL's beta inverse fails for a << 1). */
static double x_at(double p, double a) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    if (gsl_sf_beta_inc(a, a, m) < p) lo = m; else hi = m;
  }
  return 0.5 * (lo + hi);
}
static double d_rel(double p, double a, double s) { return 1.0 + (s - 1.0) * x_at(p, a); } /* d / dmin */
static double cu(double a, double s) { return d_rel(0.6, a, s) / d_rel(0.1, a, s); }
static double cc(double a, double s) {
  const double d30 = d_rel(0.3, a, s);
  return d30 * d30 / (d_rel(0.1, a, s) * d_rel(0.6, a, s));
}
/* a = b giving the target Cu at span s: Cu falls as a grows (mass leaves the ends); bisect in log a. */
static double a_for_cu(double target, double s) {
  double lo = 1e-3, hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double m = sqrt(lo * hi);
    if (cu(m, s) > target) lo = m; else hi = m;
  }
  return sqrt(lo * hi);
}

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) { fprintf(stderr, "usage: %s D50_MM CU [CC (default 1)]\n", argv[0]); return 2; }
  const double d50 = atof(argv[1]), target = atof(argv[2]), cc_target = argc == 4 ? atof(argv[3]) : 1.0;
  if (!(d50 > 0.0) || !(target > 1.0) || !(cc_target > 0.0)) {
    fprintf(stderr, "need D50_MM > 0, CU > 1 and CC > 0\n");
    return 2;
  }
  /* Along the family Cu(a, s) = target, Cc grows with s (a -> 0 at s = Cu gives two point masses, Cc < 1). */
  double lo = target * 1.0001, hi = 200.0;
  if (cc(a_for_cu(target, hi), hi) < cc_target) {
    fprintf(stderr, "Cc %g is out of reach of the symmetric family at Cu %g (Cc %g at span %g)\n", cc_target, target,
            cc(a_for_cu(target, hi), hi), hi);
    return 2;
  }
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (lo + hi);
    if (cc(a_for_cu(target, m), m) < cc_target) lo = m; else hi = m;
  }
  const double s = 0.5 * (lo + hi), a = a_for_cu(target, s);
  const double dmin = d50 / (1.0 + 0.5 * (s - 1.0)), dmax = s * dmin;
  printf("d50_mm %.6g Cu %.6g -> a = b = %.17g span %.17g d_min_mm %.17g d_max_mm %.17g\n", d50, target, a, s,
         dmin, dmax);
  printf("check: d10 %.6g d30 %.6g d50 %.6g d60 %.6g mm, Cu %.6g, Cc %.6g\n", dmin * d_rel(0.1, a, s),
         dmin * d_rel(0.3, a, s), dmin * d_rel(0.5, a, s), dmin * d_rel(0.6, a, s), cu(a, s), cc(a, s));
  return 0;
}
