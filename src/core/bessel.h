/* bessel.h — J0 and J1 of real argument, fast, for the cascade kernels.
 *
 * The kernels evaluate J0 and J1 some 10^4-10^5 times per reduced frequency,
 * and GSL's general-purpose routines were 40 % of that time.  Here:
 *   0 <= x <= 8:  J0(x) and J1(x)/x as Chebyshev series in 2 (x/8)^2 - 1
 *                 (both are entire functions of x^2: 20 terms give 3e-15);
 *   x > 8:        the Hankel form J_n = sqrt(2/(pi x)) (P_n cos chi_n - Q_n
 *                 sin chi_n), chi_n = x - n pi/2 - pi/4, with the slowly
 *                 varying P_n, Q_n as Chebyshev series in 16/x - 1 (one
 *                 sincos serves both orders).
 * The coefficients are fitted to GSL's J0, J1, Y0, Y1 once per process (at
 * Chebyshev points, by a cosine transform), so nothing here is copied or
 * tabulated by hand.  Agreement with GSL: tests/test_bessel.c (1e-14
 * absolute below 8, 1e-13 relative to sqrt(2/(pi x)) above). */
#ifndef DT_BESSEL_H
#define DT_BESSEL_H

/* J0(x) and J1(x) for x >= 0. */
void dt_bessel_j01(double x, double *j0, double *j1);

/* J1(x)/x, entire (1/2 at x = 0), for x >= 0. */
double dt_bessel_j1x(double x);

#endif
