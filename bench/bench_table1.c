/* bench_table1.c — what a complete Table I costs with the exact cascade
 * solver (physics.md §5: both x_alpha, both eps, coupled + SDOF = 44 k_f
 * searches over the default krange, target <= 2 s).  Each run is cold: a
 * fresh solver and a fresh loads cache per eps (tests/table1.h), so nothing
 * is carried over from an earlier run.  Prints the wall-clock median of 5
 * runs (and the fastest and slowest), the CPU time of the median run, the
 * number of aerodynamic evaluations (loads the solver computed: the cache's
 * misses) and the phase evaluations the searches asked for (the cache's
 * lookups) — for the default krange [0.5, 2] (the target), then for
 * [0.5, 2.5] as examples/table1.dt searches.  Then one rotor answered cold
 * (a new geometry: fresh solver and cache, one coupled search over the
 * default krange giving k_f strict and main), tuned and detuned, median of
 * RUNS, on one thread.  The target for a new geometry (<= 100 ms tuned,
 * <= 250 ms detuned) is the explorer's on this machine's cores, which
 * bench_explore measures; this line shows what one core needs.  With the
 * argument `rotor`, only these. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "../tests/table1.h"

enum { RUNS = 5 };

static double wall(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

typedef struct {
    double wall, cpu;
} timing;

static int cmp(const void *a, const void *b)
{
    double x = ((const timing *)a)->wall, y = ((const timing *)b)->wall;
    return (x > y) - (x < y);
}

/* Time RUNS cold runs of the table with search options o; print the figures. */
static int measure(const dt_flutter_opts *o, const char *what)
{
    static t1_result r;
    timing t[RUNS];
    for (int i = 0; i < RUNS; i++) {
        double w0 = wall(), c0 = cpu();
        dt_status st = t1_run(NULL, o, &r);
        t[i].wall = wall() - w0;
        t[i].cpu = cpu() - c0;
        if (st != DT_OK) {
            fprintf(stderr, "bench_table1: %s\n", dt_strerror(st));
            return 1;
        }
    }
    qsort(t, RUNS, sizeof *t, cmp);
    int searches = 0;
    for (int i = 0; i < T1_PARTS; i++)
        searches += t1_parts[i].n + 1;
    printf("Table I with the exact solver: %d k_f searches over k in [%g, %g] (%s), cold runs\n",
           searches, o->klo, o->khi, what);
    printf("  wall-clock median of %d runs: %8.3f s   (fastest %.3f, slowest %.3f)\n", RUNS,
           t[RUNS / 2].wall, t[0].wall, t[RUNS - 1].wall);
    printf("  CPU time of that run:         %8.3f s\n", t[RUNS / 2].cpu);
    printf("  aerodynamic evaluations (loads computed): %ld\n", r.aero_calls);
    printf("  phase evaluations asked for by the searches: %ld\n", r.phase_evals);
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* One cold search of Table I's first rotor (x_alpha +0.1) at ratio 0.6 with
 * detuning eps; print the median of RUNS runs. */
static int measure_rotor(const dt_flutter_opts *o, double eps)
{
    timing t[RUNS];
    dt_flutter_result res;
    long misses = 0;
    for (int i = 0; i < RUNS; i++) {
        double w0 = wall(), c0 = cpu();
        t1_part pt = t1_parts[0];
        pt.eps = eps;
        dt_aero *a = NULL;
        dt_aerocache *cache = dt_aerocache_new(0);
        if (!cache)
            return 1;
        dt_flutter_problem p = t1_problem(&pt, cache);
        p.structure.set[0].gamma_h = p.structure.set[1].gamma_h = 0.6;
        dt_status st = dt_aero_new(&p.cascade, NULL, &a);
        if (st == DT_OK)
            st = dt_aerocache_bind(cache, dt_aero_provider, a, NULL, 0);
        if (st == DT_OK)
            st = dt_flutter_search(&p, o, NULL, &res);
        dt_aerocache_stats cs;
        dt_aerocache_get_stats(cache, &cs);
        misses = (long)cs.misses;
        dt_aerocache_free(cache);
        dt_aero_free(a);
        t[i].wall = wall() - w0;
        t[i].cpu = cpu() - c0;
        if (st != DT_OK) {
            fprintf(stderr, "bench_table1: %s\n", dt_strerror(st));
            return 1;
        }
    }
    qsort(t, RUNS, sizeof *t, cmp);
    double c[RUNS];
    for (int i = 0; i < RUNS; i++)
        c[i] = t[i].cpu;
    qsort(c, RUNS, sizeof *c, cmp_double);
    printf("One rotor, cold, %s (x_alpha 0.1, ratio 0.6), k in [%g, %g], %d thread%s: "
           "k_f %.5f, k_f,main %.5f\n", eps != 0 ? "detuned eps 0.1" : "tuned", o->klo, o->khi,
           o->threads, o->threads > 1 ? "s" : "", res.strict.kf, res.main.kf);
    printf("  wall-clock median of %d runs: %8.4f s   (fastest %.4f, slowest %.4f; the target, "
           "<= %s on this machine's cores, is the explorer's: bench_explore)\n",
           RUNS, t[RUNS / 2].wall, t[0].wall, t[RUNS - 1].wall, eps != 0 ? "0.25 s" : "0.1 s");
    printf("  CPU time median:              %8.4f s   (fastest %.4f, slowest %.4f)\n", c[RUNS / 2],
           c[0], c[RUNS - 1]);
    printf("  phase evaluations %ld, loads computed %ld\n", res.evaluations, misses);
    return 0;
}

int main(int argc, char **argv)
{
    dt_flutter_opts o;
    dt_flutter_opts_default(&o);
    if (argc > 1 && !strcmp(argv[1], "rotor"))
        return measure_rotor(&o, 0.0) || measure_rotor(&o, 0.1);
    /* one thread, then every core (the results are the same: tests/test_table1) */
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    char what[200];
    for (int pass = 0; pass < (ncpu > 1 ? 2 : 1); pass++) {
        o.threads = pass ? (int)ncpu : 1;
        o.khi = 2.0;
        snprintf(what, sizeof what, "the default krange, %d thread%s; target <= %s", o.threads,
                 o.threads > 1 ? "s" : "", o.threads > 1 ? "1 s" : "2 s");
        if (measure(&o, what))
            return 1;
        /* examples/table1.dt searches up to 2.5, where every entry has its k_f */
        o.khi = 2.5;
        snprintf(what, sizeof what, "as examples/table1.dt, %d thread%s", o.threads,
                 o.threads > 1 ? "s" : "");
        if (measure(&o, what))
            return 1;
    }
    dt_flutter_opts_default(&o);
    return measure_rotor(&o, 0.0) || measure_rotor(&o, 0.1);
}
