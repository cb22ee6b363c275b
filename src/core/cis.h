/* cis.h — e^{it} for real t, the phase of every kernel value.
 *
 * A cold load set takes some 4500 of them (kernel rows, plate pressures,
 * lattice weights), and libm's sincos, correct for every t, cost 15 % of the
 * set (callgrind).  The arguments here are moderate (|t| < 10^3), so a
 * reduction by pi/2 and two short polynomials do: t = n pi/2 + r with
 * |r| <= pi/4, pi/2 = P1 + P2 + P3 split so that n P1 and n P2 are exact for
 * |n| < 2^20 (Cody and Waite), then the Taylor series of sin r to r^15 and of
 * cos r to r^16 (the next terms are below 5e-17 at r = pi/4).  Error: one or
 * two units in the last place (tests/test_cis.c).  Arguments past 5e5, or
 * not finite, go to libm. */
#ifndef DT_CIS_H
#define DT_CIS_H

#include <complex.h>
#include <float.h>
#include <math.h>

/* (Not CMPLX: glibc's complex.h defines it for GCC only, not for clang.) */
static inline double complex dt_cis(double t)
{
    if (!(fabs(t) < 5e5))
        return cos(t) + I * sin(t);
    static const double P1 = 1.5707963267341256, P2 = 6.077100506303966e-11,
                        P3 = 2.0222662487959506e-21;
#if FLT_EVAL_METHOD == 0
    /* round to the nearest integer without a libm call: adding 1.5 * 2^52
     * leaves no fraction bits (the default rounding mode is to nearest) */
    const double shift = 6755399441055744.0;
    double n = (t * M_2_PI + shift) - shift;
#else   /* wider intermediates (x87) would keep fraction bits */
    double n = nearbyint(t * M_2_PI);
#endif
    double r = ((t - n * P1) - n * P2) - n * P3, z = r * r;
    double s = r + r * z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 +
               z * (-1.0 / 39916800 + z * (1.0 / 6227020800 + z * (-1.0 / 1307674368000)))))));
    double c = 1.0 + z * (-0.5 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 +
               z * (-1.0 / 3628800 + z * (1.0 / 479001600 + z * (-1.0 / 87178291200 +
               z * (1.0 / 20922789888000))))))));
    switch ((long long)n & 3) {   /* e^{it} = i^n e^{ir} */
    case 0: return c + I * s;
    case 1: return -s + I * c;
    case 2: return -c - I * s;
    default: return s - I * c;
    }
}

/* e^z through dt_cis: for the lattice weights' exponentials, whose real parts
 * are moderate (an overflowing e^{Re z} gives inf or NaN, as cexp may). */
static inline double complex dt_cexp(double complex z)
{
    return exp(creal(z)) * dt_cis(cimag(z));
}

#endif
