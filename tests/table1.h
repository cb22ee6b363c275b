/* table1.h — the rotors of the seed's Table I (help seed, section 3) and one
 * complete run of it with the exact cascade solver, shared by the test that
 * compares our k_f with the seed's (tests/test_table1.c) and the benchmark
 * that times it (bench/bench_table1.c).
 *
 * Table I: Cascade B (stagger 63.4 deg, solidity 1.497, M 1.281, N 12),
 * EA = midchord (a = 0), zeta_h = zeta_a = 0.0025, mu = 200, r_alpha =
 * 0.5774, for x_alpha = +0.1 and -0.1, eps = 0 (tuned) and 0.10 (alternate
 * spacing); coupled k_f at the seed's frequency ratios and the SDOF torsion
 * k_f.  The ratios below are the rows the seed ran (its table has no others).
 * Each run builds a fresh solver and a fresh loads cache per eps, so it is
 * "cold": nothing is carried from an earlier run. */
#ifndef DT_TEST_TABLE1_H
#define DT_TEST_TABLE1_H

#include <stdlib.h>
#include <string.h>

#include "core/aero.h"
#include "core/aerocache.h"
#include "core/flutter.h"

enum { T1_PARTS = 4, T1_MAXROWS = 11, T1_ROWS = 40, DT_T1_MAXWORKERS = 16 };

typedef struct {
    double xalpha, eps;
    int n;
    double ratio[T1_MAXROWS];
} t1_part;

/* The four parts in the seed's order. */
static const t1_part t1_parts[T1_PARTS] = {
    { 0.1, 0.0, 10, { 0.1, 0.4, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4 } },
    { 0.1, 0.1, 8, { 0.1, 0.4, 0.6, 0.8, 0.9, 1.1, 1.2, 1.4 } },
    { -0.1, 0.0, 11, { 0.1, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8 } },
    { -0.1, 0.1, 11, { 0.1, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8 } },
};

typedef struct {
    dt_flutter_sweep_row row[T1_PARTS][T1_MAXROWS];   /* coupled (and SDOF) */
    long aero_calls;      /* loads the solver computed (cache misses) */
    long phase_evals;     /* phase evaluations the searches asked for */
} t1_result;

/* The flutter problem of one part, loads from the cache `c`. */
static inline dt_flutter_problem t1_problem(const t1_part *pt, dt_aerocache *c)
{
    dt_flutter_problem p;
    memset(&p, 0, sizeof p);
    p.loads = dt_aerocache_loads;
    p.loads_ctx = c;
    p.cascade = dt_cascade_b();
    p.cascade.detuning = pt->eps;
    p.per = pt->eps != 0 ? 2 : 1;
    p.ea = 0.5;
    dt_section s = { 200, 0.5774, pt->xalpha, 0.0025, 0.0025, 1.0, 1.0 };
    p.structure = dt_structure_uniform(&s);
    return p;
}

/* Run the whole table: a fresh solver (resolution res, NULL = defaults) and
 * cache for each eps, shared by both x_alpha (the loads do not depend on the
 * structure); the search options o (NULL = defaults).  With o->threads > 1
 * each worker gets a solver of its own in front of the one cache
 * (aerocache.h's workers).  Returns DT_OK or the first failure. */
static inline dt_status t1_run(const dt_aero_resolution *res, const dt_flutter_opts *o,
                               t1_result *out)
{
    memset(out, 0, sizeof *out);
    int nw = o && o->threads > 1 ? o->threads : 1;
    if (nw > DT_T1_MAXWORKERS)
        nw = DT_T1_MAXWORKERS;
    dt_status st = DT_OK;
    for (int e = 0; e < 2 && st == DT_OK; e++) {
        dt_cascade c = dt_cascade_b();
        c.detuning = e ? 0.1 : 0.0;
        dt_aero *a[DT_T1_MAXWORKERS] = { NULL };
        dt_aerocache_worker wk[DT_T1_MAXWORKERS];
        void *more[DT_T1_MAXWORKERS];
        dt_aerocache *cache = dt_aerocache_new(0);
        if (!cache)
            return DT_ENOMEM;
        for (int w = 0; w < nw && st == DT_OK; w++) {
            st = dt_aero_new(&c, res, &a[w]);
            wk[w] = (dt_aerocache_worker){ cache, a[w] };
            if (w > 0)
                more[w - 1] = &wk[w];
        }
        if (st == DT_OK)
            st = dt_aerocache_bind(cache, dt_aero_provider, a[0], NULL, 0);
        for (int i = 0; i < T1_PARTS && st == DT_OK; i++) {
            const t1_part *pt = &t1_parts[i];
            if (pt->eps != c.detuning)
                continue;
            dt_flutter_problem p = t1_problem(pt, cache);
            p.loads = dt_aerocache_worker_loads;
            p.loads_ctx = &wk[0];
            p.loads_ctx_more = more;
            p.nmore = nw - 1;
            st = dt_flutter_sweep_ratio(&p, o, NULL, pt->n, pt->ratio, out->row[i], NULL);
            for (int j = 0; j < pt->n && st == DT_OK; j++)
                out->phase_evals += out->row[i][j].coupled.evaluations;
            if (st == DT_OK)
                out->phase_evals += out->row[i][0].sdof.evaluations;
        }
        dt_aerocache_stats cs;
        dt_aerocache_get_stats(cache, &cs);
        out->aero_calls += (long)cs.misses;
        dt_aerocache_free(cache);
        for (int w = 0; w < nw; w++)
            dt_aero_free(a[w]);
    }
    return st;
}

#endif
