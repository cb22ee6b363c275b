/* test_threads.c — the flutter search on worker threads gives the serial
 * answer.  The whole of Table I (44 searches through dt_flutter_sweep_ratio,
 * tuned and detuned, tests/table1.h) runs with one thread and with four
 * (more workers than this machine may have cores, so the items interleave
 * differently), and every boundary — k_f strict and main, the critical phase,
 * the mode type, the resonance flag, the interval count — must be the same,
 * bit for bit in k_f: each evaluation depends on (k, phase) alone and every
 * search stage collects its items in order, so the thread count may change
 * the time, never the answer.  Prints TAP. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "table1.h"
#include "tap.h"

static int same(double x, double y)   /* bit for bit; NaN (no k_f) equals NaN */
{
    return x == y || (isnan(x) && isnan(y));
}

static int same_boundary(const dt_flutter_boundary *a, const dt_flutter_boundary *b)
{
    if (a->n != b->n || !same(a->kf, b->kf) || a->certified != b->certified)
        return 0;
    for (int i = 0; i < a->n; i++) {
        const dt_flutter_interval *x = &a->iv[i], *y = &b->iv[i];
        if (x->k_hi != y->k_hi || x->k_lo != y->k_lo || x->phase_index != y->phase_index ||
            x->type != y->type || x->resonance != y->resonance)
            return 0;
    }
    return 1;
}

int main(void)
{
    tap_plan(3);
    static t1_result serial, parallel;
    dt_flutter_opts o;
    dt_flutter_opts_default(&o);
    o.khi = 2.5;   /* as examples/table1.dt */
    dt_status s1 = t1_run(NULL, &o, &serial);
    o.threads = 4;
    dt_status s4 = t1_run(NULL, &o, &parallel);
    ok(s1 == DT_OK && s4 == DT_OK, "Table I runs with 1 and with 4 threads (%s, %s)",
       dt_strerror(s1), dt_strerror(s4));
    int same = 0, total = 0;
    for (int i = 0; i < T1_PARTS; i++)
        for (int j = 0; j < t1_parts[i].n; j++) {
            const dt_flutter_sweep_row *a = &serial.row[i][j], *b = &parallel.row[i][j];
            total += 2;
            same += same_boundary(&a->coupled.strict, &b->coupled.strict) &&
                    same_boundary(&a->coupled.main, &b->coupled.main);
            same += same_boundary(&a->sdof.strict, &b->sdof.strict) &&
                    same_boundary(&a->sdof.main, &b->sdof.main);
        }
    ok(total == 2 * T1_ROWS && same == total,
       "every coupled and SDOF boundary identical with 4 threads (%d of %d)", same, total);
    ok(serial.phase_evals == parallel.phase_evals,
       "the same phase evaluations asked for (%ld, %ld)", serial.phase_evals,
       parallel.phase_evals);
    return done_testing();
}
