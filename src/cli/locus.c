/* locus.c — the root locus's points (locus.h). */
#include "cli/locus.h"

#include <math.h>
#include <stdlib.h>

#include "core/cascade.h"

enum { RES_MAX = 32 };

dt_status dt_locus_points(const dt_flutter_problem *p, int nk, double *k, int only,
                          const dt_flutter_hooks *hooks, dt_plot_locus_point **pt, int *n,
                          int *at)
{
    int np = dt_flutter_nphases(p), nm = dt_flutter_nmodes(p);
    size_t total = (size_t)nk * (size_t)np * (size_t)nm;
    dt_mode *modes = malloc(sizeof *modes * total);
    dt_plot_locus_point *out = malloc(sizeof *out * (total ? total : 1));
    *pt = NULL;
    *n = 0;
    *at = 0;
    if (!modes || !out) {
        free(modes);
        free(out);
        return DT_ENOMEM;
    }
    int done = 0, nudged = -1;
    dt_status st = DT_OK;
    while (done < nk) {
        int more = 0;
        st = dt_flutter_locus(p, nk - done, k + done, modes + (size_t)done * np * nm, &more,
                              hooks);
        done += more;
        if (st == DT_OK)
            break;
        if (st == DT_ESINGULAR && nudged != done) {
            /* a k of the list exactly at a phase's resonance: a millionth
             * aside, invisible in the figure, the loads exist */
            nudged = done;
            k[done] *= 1 + 1e-6;
            continue;
        }
        break;
    }
    if (st != DT_OK) {
        *at = done;
        free(modes);
        free(out);
        return st;
    }
    int m = 0;
    for (int r = 0; r < np; r++) {
        /* the resonances of this phase inside the list's k range */
        double res[RES_MAX];
        int nres = dt_resonance_k(&p->cascade, p->per, dt_flutter_phase(p, r), k[nk - 1] * 1.001,
                                  res, RES_MAX);
        if (nres > RES_MAX)
            nres = RES_MAX;
        for (int i = 0; i < nk; i++) {
            int brk = 0;
            for (int j = 0; i > 0 && j < nres; j++)
                brk |= res[j] > k[i - 1] && res[j] <= k[i];
            for (int j = 0; j < nm; j++) {
                const dt_mode *md = &modes[((size_t)i * np + r) * nm + j];
                if (only >= 0 && md->type != only)
                    continue;
                out[m++] = (dt_plot_locus_point){ k[i], dt_flutter_phase(p, r) * 180 / M_PI,
                                                  md->omega, j, md->type == DT_TORSION, brk };
            }
        }
    }
    free(modes);
    *pt = out;
    *n = m;
    return DT_OK;
}
