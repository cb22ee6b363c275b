/* fig_kf.c — the flutter-boundary figure (seed figs 7, 11-15): critical
 * reduced frequency k_f against the frequency ratio omega_h/omega_alpha, one
 * curve per named series, coupled and SDOF (solid, dashed), tuned and
 * detuned (colours) overlaid.  Where a series has no k_f (NaN) the curve
 * breaks instead of bridging the gap. */
#include "plot_internal.h"

#include <math.h>
#include <stdio.h>

#define KF_MAX_SERIES 32

static const dtp_figure kf_figure = { "kf", 800, 600, 79, 24 };

dt_plot_status dt_plot_kf(dt_plotter *p, const dt_plot_settings *s,
                          const dt_plot_kf_series *series, int nseries,
                          const char *note, char *err, size_t errlen)
{
    if (nseries < 1 || nseries > KF_MAX_SERIES || !series) {
        dtp_seterr(err, errlen, "plot kf: %d series given; 1 ... %d can be drawn",
                   nseries, KF_MAX_SERIES);
        return DT_PLOT_EINVAL;
    }
    int npoints = 0;
    char a0[32], b0[32];
    for (int i = 0; i < nseries; i++) {
        const dt_plot_kf_series *c = &series[i];
        if (c->n < 0 || (c->n > 0 && (!c->ratio || !c->kf)) ||
            c->color < 0 || c->color > DTP_PALETTE_SIZE) {
            dtp_seterr(err, errlen, "plot kf: series %d is malformed (n = %d, color = %d)",
                       i + 1, c->n, c->color);
            return DT_PLOT_EINVAL;
        }
        if (dt_plot_check_text("series name", c->name, err, errlen) ||
            dt_plot_check_text("note", note, err, errlen))
            return DT_PLOT_EINVAL;
        for (int j = 0; j < c->n; j++)
            npoints += isfinite(c->ratio[j]) && isfinite(c->kf[j]);
    }

    dtp_job job;
    dt_plot_status st = dtp_begin(p, s, &kf_figure, &job, err, errlen);
    if (st != DT_PLOT_OK)
        return st;
    dtp_script *sc = &job.script;
    char title[512];
    dtp_title_text(title, sizeof title, "Critical reduced frequency", note);
    dtp_fit_title(&job, title);

    dtp_palette(sc);
    dtp_set_label(sc, "title", job.settings.title, title);
    dtp_set_label(sc, "xlabel", job.settings.xlabel, "ω_h/ω_α");
    dtp_set_label(sc, "ylabel", job.settings.ylabel, "k_f = ωC/U");
    dtp_grid_key(sc, "below horizontal");
    /* Pad the y range: at least a quarter of the largest k_f, and a margin
     * of a tenth of the data's spread, so that no curve lies on the frame
     * and a difference of 0.01 does not fill the figure. */
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < nseries; i++)
        for (int j = 0; j < series[i].n; j++)
            if (isfinite(series[i].ratio[j]) && isfinite(series[i].kf[j])) {
                lo = fmin(lo, series[i].kf[j]);
                hi = fmax(hi, series[i].kf[j]);
            }
    if (npoints > 0) {
        double span = hi - lo, want = 0.25 * fmax(fabs(hi), 1e-6);
        double half = fmax(0.6 * span, 0.5 * want), mid = 0.5 * (lo + hi);
        double ylo = mid - half, yhi = mid + half;
        if (ylo < 0 && lo >= 0) {   /* k_f > 0: the range starts at 0 at most */
            yhi -= ylo;
            ylo = 0;
        }
        dtp_cmdf(sc, "set yrange [%s:%s]\n", dtp_num(a0, ylo), dtp_num(b0, yhi));
    }
    if (npoints == 0)
        /* nothing but NaN: still a figure with its axes, and say why */
        dtp_cmdf(sc, "set xrange [0:2]\nset yrange [0:2]\n"
                 "set label 1 'no k_f in the searched range' at graph 0.5, graph 0.5 center\n");

    int first = 1, marks_titled = 0, npublished = 0;
    char a[32], b[32];
    for (int i = 0; i < nseries; i++) {
        const dt_plot_kf_series *c = &series[i];
        int blk = dtp_block_new(sc, "kf", "omega_h/omega_alpha  k_f  (a blank line: no k_f)");
        dtp_block_columns(sc, blk, "ratio,kf", c->name ? c->name : "");
        int rows = 0, marked = 0;
        for (int j = 0; j < c->n; j++) {
            if (isfinite(c->ratio[j]) && isfinite(c->kf[j])) {
                if (c->brk && c->brk[j] && rows)
                    dtp_rowf(sc, blk, "\n");   /* another interval: a jump */
                dtp_rowf(sc, blk, "%s %s\n", dtp_num(a, c->ratio[j]), dtp_num(b, c->kf[j]));
                rows++;
                marked += c->mark && c->mark[j];
            } else {
                dtp_rowf(sc, blk, "\n");
            }
        }
        if (rows == 0)
            continue;     /* gnuplot refuses an empty data set */
        dtp_cmdf(sc, first ? "plot " : ", \\\n     ");
        first = 0;
        dtp_source(sc, blk);
        /* The dumb terminal draws each linetype with its own character and
         * has no dashes, so there every series gets its own linetype. */
        int lt = c->color && !sc->dumb ? c->color : i % DTP_PALETTE_SIZE + 1;
        if (c->points) {
            /* published values: symbols (on text, o then x then +) */
            static const char *const chars[] = { "o", "x", "+", "@" };
            if (sc->dumb)
                dtp_cmdf(sc, " using 1:2 with points lt %d pt '%s' title ", lt,
                         chars[npublished++ % 4]);
            else
                dtp_cmdf(sc, " using 1:2 with points lt %d pt %d ps 1.8 title ", lt,
                         npublished++ % 2 ? 11 : 9);
        } else {
            /* A curve drawn earlier is wider, so that one drawn later over
             * it (the tuned rotor over the detuned, equal SDOF values)
             * leaves its edges visible. */
            int later = 0;
            for (int k = i + 1; k < nseries; k++)
                later += !series[k].points && series[k].dashed == c->dashed;
            dtp_cmdf(sc, " using 1:2 with %s lt %d dt %d lw %g title ", dtp_lines(sc), lt,
                     c->dashed ? 2 : 1, sc->dumb ? 1.0 : 2.0 + 2.5 * later);
        }
        dtp_text(sc, "series name", c->name ? c->name : "");
        if (marked) {
            /* the resonance-driven points again, circled */
            int mb = dtp_block_new(sc, "kfres", "omega_h/omega_alpha  k_f: resonance-driven");
            char what[160];
            snprintf(what, sizeof what, "%s: resonance-driven", c->name ? c->name : "");
            dtp_block_columns(sc, mb, "ratio,kf", what);
            for (int j = 0; j < c->n; j++)
                if (c->mark[j] && isfinite(c->ratio[j]) && isfinite(c->kf[j]))
                    dtp_rowf(sc, mb, "%s %s\n", dtp_num(a, c->ratio[j]), dtp_num(b, c->kf[j]));
            dtp_cmdf(sc, ", \\\n     ");
            dtp_source(sc, mb);
            dtp_cmdf(sc, sc->dumb ? " using 1:2 with points lt %d pt 'R' " :
                                    " using 1:2 with points lt %d pt 6 ps 2.2 lw 1.5 ", lt);
            if (marks_titled)
                dtp_cmdf(sc, "notitle");
            else
                dtp_cmdf(sc, "title 'resonance-driven k_f'");
            marks_titled = 1;
        }
    }
    if (first)
        dtp_cmdf(sc, "plot NaN notitle");
    dtp_cmdf(sc, "\n");
    return dtp_finish(p, &job, err, errlen);
}
