/* bessel.c — the fast J0, J1 of bessel.h: Chebyshev fits made once per
 * process from GSL (pthread_once, so threads may share them). */
#include "bessel.h"

#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <pthread.h>

enum { NA = 20, NB = 16 };
static const double XA = 8.0;

static double cj0[NA], cj1x[NA];        /* region A, in t = 2 (x/8)^2 - 1 */
static double cp[2][NB], cq[2][NB];     /* region B, in t = 16/x - 1 */
static pthread_once_t fitted = PTHREAD_ONCE_INIT;

/* Chebyshev coefficients of f on [-1, 1] from its values at the n points
 * cos(pi (k + 1/2)/n). */
static void cheb_fit(const double *f, int n, double *c)
{
    for (int j = 0; j < n; j++) {
        double s = 0;
        for (int k = 0; k < n; k++)
            s += f[k] * cos(M_PI * j * (k + 0.5) / n);
        c[j] = 2.0 * s / n;
    }
    c[0] *= 0.5;
}

static double cheb_sum(const double *c, int n, double t)
{
    double b0 = 0, b1 = 0;
    for (int j = n - 1; j >= 1; j--) {
        double b2 = b1;
        b1 = b0;
        b0 = 2.0 * t * b1 - b2 + c[j];
    }
    return t * b0 - b1 + c[0];
}

static void fit_all(void)
{
    double fa[NA], fb[NA];
    for (int k = 0; k < NA; k++) {
        double t = cos(M_PI * (k + 0.5) / NA), x = XA * sqrt(0.5 * (t + 1.0));
        fa[k] = gsl_sf_bessel_J0(x);
        fb[k] = x > 1e-8 ? gsl_sf_bessel_J1(x) / x : 0.5;
    }
    cheb_fit(fa, NA, cj0);
    cheb_fit(fb, NA, cj1x);
    /* P + iQ = sqrt(pi x/2) (J + iY) e^{-i chi}: the modulus-phase form */
    for (int n = 0; n < 2; n++) {
        double fp[NB], fq[NB];
        for (int k = 0; k < NB; k++) {
            double t = cos(M_PI * (k + 0.5) / NB), x = 2.0 * XA / (t + 1.0);
            double chi = x - n * M_PI / 2 - M_PI / 4, s = sqrt(M_PI * x / 2);
            double J = n ? gsl_sf_bessel_J1(x) : gsl_sf_bessel_J0(x);
            double Y = n ? gsl_sf_bessel_Y1(x) : gsl_sf_bessel_Y0(x);
            fp[k] = s * (J * cos(chi) + Y * sin(chi));
            fq[k] = s * (Y * cos(chi) - J * sin(chi));
        }
        cheb_fit(fp, NB, cp[n]);
        cheb_fit(fq, NB, cq[n]);
    }
}

void dt_bessel_j01(double x, double *j0, double *j1)
{
    pthread_once(&fitted, fit_all);
    if (x <= XA) {
        double t = 2.0 * (x / XA) * (x / XA) - 1.0;
        *j0 = cheb_sum(cj0, NA, t);
        *j1 = x * cheb_sum(cj1x, NA, t);
        return;
    }
    double t = 2.0 * XA / x - 1.0, a = sqrt(2.0 / (M_PI * x));
    double sn = sin(x), cs = cos(x);
    double c0 = (cs + sn) * M_SQRT1_2, s0 = (sn - cs) * M_SQRT1_2;   /* chi_0 = x - pi/4 */
    /* chi_1 = chi_0 - pi/2: cos chi_1 = s0, sin chi_1 = -c0 */
    *j0 = a * (cheb_sum(cp[0], NB, t) * c0 - cheb_sum(cq[0], NB, t) * s0);
    *j1 = a * (cheb_sum(cp[1], NB, t) * s0 + cheb_sum(cq[1], NB, t) * c0);
}

double dt_bessel_j1x(double x)
{
    pthread_once(&fitted, fit_all);
    if (x <= XA)
        return cheb_sum(cj1x, NA, 2.0 * (x / XA) * (x / XA) - 1.0);
    double j0, j1;
    dt_bessel_j01(x, &j0, &j1);
    return j1 / x;
}
