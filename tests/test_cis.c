/* test_cis.c — the fast e^{it} of src/core/cis.h against libm's cos and sin:
 * a dense sweep with an irrational step over the kernels' range, the points
 * next to multiples of pi/2 where the quadrant changes and sin or cos is
 * tiny (its relative error is what a product with a large amplitude
 * inherits), the switch to libm at 5e5, and arguments that are not finite.
 * Prints TAP. */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "core/cis.h"
#include "tap.h"

/* error of v against w in units of the last place of w (|w| > 0) */
static double ulps(double v, double w)
{
    return fabs(v - w) / (nextafter(fabs(w), INFINITY) - fabs(w));
}

int main(void)
{
    tap_plan(5);
    double eabs = 0, at = 0;
    for (double t = -1000.0; t < 1000.0; t += 0.000271828) {
        double complex e = dt_cis(t);
        double d = fmax(fabs(creal(e) - cos(t)), fabs(cimag(e) - sin(t)));
        if (d > eabs) { eabs = d; at = t; }
    }
    ok(eabs <= 2.3e-16, "|cis(t) - e^{it}| on [-1000, 1000]: worst %.2g (t = %.6f), the claim 2.3e-16",
       eabs, at);

    /* next to n pi/2 the small component must keep its relative accuracy */
    double erel = 0, atr = 0;
    for (int n = -400000; n <= 400000; n += 997)
        for (int s = -3; s <= 3; s++) {
            double t = n * M_PI_2 + s * 1e-9;
            if (t == 0.0) continue;
            double complex e = dt_cis(t);
            double c = cos(t), sn = sin(t);
            double u = fmax(fabs(c) > 1e-300 ? ulps(creal(e), c) : 0,
                            fabs(sn) > 1e-300 ? ulps(cimag(e), sn) : 0);
            if (u > erel) { erel = u; atr = t; }
        }
    ok(erel <= 4.0, "near n pi/2 up to 6e5: both parts within %.2g units in the last place "
       "(t = %.9g), the claim 4", erel, atr);

    double eb = 0;
    for (double t = 4.99e5; t < 5.01e5; t += 0.0137) {
        double complex e = dt_cis(t);
        eb = fmax(eb, fmax(fabs(creal(e) - cos(t)), fabs(cimag(e) - sin(t))));
    }
    ok(eb <= 2.3e-16, "across the switch to libm at 5e5: worst %.2g", eb);

    double complex z = dt_cis(0.0), m = dt_cis(-0.0);
    ok(creal(z) == 1.0 && cimag(z) == 0.0 && creal(m) == 1.0 && cimag(m) == 0.0,
       "cis(0) = cis(-0) = 1 exactly");
    double complex nn = dt_cis(NAN), in = dt_cis(INFINITY);
    ok(isnan(creal(nn)) && isnan(cimag(nn)) && isnan(creal(in)) && isnan(cimag(in)),
       "cis(NaN) and cis(inf) are NaN (libm's answer), never a number");
    return done_testing();
}
