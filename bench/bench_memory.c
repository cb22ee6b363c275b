/* bench_memory.c — peak memory (issue 11): the peak resident set of a
 * complete Table I (tests/table1.h, cold, one thread) and of frequency-ratio
 * sweeps of 10, 100 and 1000 ratios on Table I's first rotor (tuned, Cascade
 * B, x_alpha 0.1) through dt_flutter_sweep_ratio, each in a process of its
 * own (the peak RSS of a process only grows).  A sweep's memory must not grow
 * with the number of ratios beyond its output, the rows it returns: the
 * growth from 100 to 1000 ratios is printed beside 900 rows' size.  The
 * loads cache holds at most 32768 loads (aerocache.h), so it is bounded too. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "../tests/table1.h"

static long peak_kb(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;   /* kilobytes on Linux */
}

static double wall(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* The child's work: print "peak_kb seconds cached_loads". */
static int child(const char *what, int n)
{
    double t0 = wall();
    dt_status st = DT_OK;
    unsigned long held = 0;
    if (!strcmp(what, "table1")) {
        static t1_result r;
        st = t1_run(NULL, NULL, &r);
    } else {
        dt_aero *a = NULL;
        dt_aerocache *cache = dt_aerocache_new(0);
        dt_flutter_sweep_row *rows = malloc((size_t)n * sizeof *rows);
        double *ratio = malloc((size_t)n * sizeof *ratio);
        if (!cache || !rows || !ratio)
            return 1;
        for (int i = 0; i < n; i++)
            ratio[i] = 0.1 + 1.7 * i / (n > 1 ? n - 1 : 1);
        dt_flutter_problem p = t1_problem(&t1_parts[0], cache);
        st = dt_aero_new(&p.cascade, NULL, &a);
        if (st == DT_OK)
            st = dt_aerocache_bind(cache, dt_aero_provider, a, NULL, 0);
        if (st == DT_OK)
            st = dt_flutter_sweep_ratio(&p, NULL, NULL, n, ratio, rows, NULL);
        dt_aerocache_stats cs;
        dt_aerocache_get_stats(cache, &cs);
        held = cs.entries;
        dt_aero_free(a);
        dt_aerocache_free(cache);
        free(rows);
        free(ratio);
    }
    if (st != DT_OK) {
        fprintf(stderr, "bench_memory: %s\n", dt_strerror(st));
        return 1;
    }
    printf("%ld %.2f %lu\n", peak_kb(), wall() - t0, held);
    return 0;
}

/* Run this program as a child doing `what` n; read its peak and time. */
static int measure(const char *self, const char *what, int n, long *kb, double *sec,
                   unsigned long *held)
{
    char cmd[4200], line[200];
    snprintf(cmd, sizeof cmd, "'%s' %s %d", self, what, n);
    FILE *f = popen(cmd, "r");
    if (!f)
        return 1;
    int ok = fgets(line, sizeof line, f) && sscanf(line, "%ld %lf %lu", kb, sec, held) == 3;
    return pclose(f) != 0 || !ok;
}

int main(int argc, char **argv)
{
    if (argc == 3)
        return child(argv[1], atoi(argv[2]));
    char self[4096];
    ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    if (len <= 0) {
        fprintf(stderr, "bench_memory: cannot find its own executable\n");
        return 1;
    }
    self[len] = 0;
    long kb;
    double sec;
    unsigned long held, h[3];
    if (measure(self, "table1", 0, &kb, &sec, &held))
        return 1;
    printf("peak RSS of a complete Table I (44 searches, cold, one thread): %6.1f MB (%.1f s)\n",
           kb / 1024.0, sec);
    const int ns[3] = { 10, 100, 1000 };
    long peak[3];
    for (int i = 0; i < 3; i++) {
        if (measure(self, "sweep", ns[i], &peak[i], &sec, &h[i]))
            return 1;
        printf("peak RSS of a %4d-ratio sweep (+ SDOF):                  %6.1f MB (%.1f s; %lu "
               "loads cached)\n", ns[i], peak[i] / 1024.0, sec, h[i]);
    }
    printf("growth from 100 to 1000 ratios: %.2f MB = the 900 more rows returned (%.2f MB) + %lu "
           "more cached loads (%.2f MB; the cache stops at 32768)\n", (peak[2] - peak[1]) / 1024.0,
           900.0 * sizeof(dt_flutter_sweep_row) / (1024.0 * 1024.0), h[2] - h[1],
           (h[2] - h[1]) * (sizeof(dt_blade_loads) + 24.0) / (1024.0 * 1024.0));
    return 0;
}
