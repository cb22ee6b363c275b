/* kernels.c — evaluation of the cascade kernels of kernels.h with the fast
 * Bessel functions of bessel.h.  J1(z)/z and J2(z)/z^2 are entire; their small-z series avoid
 * cancellation near the Mach line where z -> 0. */
#include "kernels.h"

#include "bessel.h"

#include <math.h>

void dt_kg_init(dt_kg *g, double mach, double k)
{
    double B2 = mach * mach - 1.0;
    g->k = k;
    g->mach = mach;
    g->B = sqrt(B2);
    g->delta = k * mach * mach / B2;
    g->mu = k * mach / B2;
}

double complex dt_kernel_k0(const dt_kg *g, double s)
{
    double j0, j1;
    dt_bessel_j01(g->mu * s, &j0, &j1);
    return dt_cis(-g->delta * s) * j0;
}

double complex dt_kernel_b(const dt_kg *g, double Y, double s)
{
    double j0, j1;
    dt_bessel_j01(g->mu * s, &j0, &j1);
    return dt_cis(-g->delta * s) * (-g->mu * j1 - 0.5 * g->mu * g->mu * Y * j0);
}

/* J1(z)/z and J2(z)/z^2.  Below z = 0.5 their Taylor series (error < 1e-13);
 * above, J2 from the recurrence 2 J1/z - J0, whose cancellation costs at most
 * a factor 8/z^2 < 32 in relative accuracy there. */
static void j12_scaled(double z, double *j1z, double *j2z2)
{
    if (z < 0.5) {
        double z2 = z * z;
        *j1z = 0.5 + z2 * (-1.0 / 16 + z2 * (1.0 / 384 + z2 * (-1.0 / 18432 + z2 / 1474560.0)));
        *j2z2 = 0.125 + z2 * (-1.0 / 96 + z2 * (1.0 / 3072 + z2 * (-1.0 / 184320 + z2 / 17694720.0)));
        return;
    }
    double j0, j1;
    dt_bessel_j01(z, &j0, &j1);
    *j1z = j1 / z;
    *j2z2 = (2.0 * j1 / z - j0) / (z * z);
}

double complex dt_kernel_r(const dt_kg *g, double Y, double s)
{
    if (s <= Y)
        return 0.0;
    double mu2 = g->mu * g->mu;
    double z = g->mu * sqrt((s - Y) * (s + Y));
    double a, b;
    j12_scaled(z, &a, &b);
    return mu2 * dt_cis(-g->delta * s) * (a + mu2 * Y * Y * b);
}

double complex dt_kernel_r_half(const dt_kg *g, double Y, double s, int sign)
{
    double mu2 = g->mu * g->mu;
    double z = g->mu * sqrt((s - Y) * (s + Y));
    double j0, j1, y0, y1;
    dt_bessel_jy01(z, &j0, &j1, &y0, &y1);
    double j2 = 2.0 * j1 / z - j0;
    double y2 = 2.0 * y1 / z - y0;
    double complex h1 = j1 + sign * I * y1, h2 = j2 + sign * I * y2;
    return 0.5 * mu2 * dt_cis(-g->delta * s) * (h1 / z + mu2 * Y * Y * h2 / (z * z));
}
