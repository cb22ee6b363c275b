/* fig_kf.c — the flutter-boundary figure (seed figs 7, 11-15): critical
 * reduced frequency k_f against the frequency ratio omega_h/omega_alpha, one
 * curve per named series, coupled and SDOF (solid, dashed), tuned and
 * detuned (colours) overlaid.  Where a series has no k_f (NaN) the curve
 * breaks instead of bridging the gap. */
#include "plot_internal.h"

#include <math.h>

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
    if (npoints == 0)
        /* nothing but NaN: still a figure with its axes, and say why */
        dtp_cmdf(sc, "set xrange [0:2]\nset yrange [0:2]\n"
                 "set label 1 'no k_f in the searched range' at graph 0.5, graph 0.5 center\n");

    int first = 1;
    char a[32], b[32];
    for (int i = 0; i < nseries; i++) {
        const dt_plot_kf_series *c = &series[i];
        int blk = dtp_block_new(sc, "kf", "omega_h/omega_alpha  k_f  (a blank line: no k_f)");
        dtp_block_columns(sc, blk, "ratio,kf", c->name ? c->name : "");
        int rows = 0;
        for (int j = 0; j < c->n; j++) {
            if (isfinite(c->ratio[j]) && isfinite(c->kf[j])) {
                dtp_rowf(sc, blk, "%s %s\n", dtp_num(a, c->ratio[j]), dtp_num(b, c->kf[j]));
                rows++;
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
        dtp_cmdf(sc, " using 1:2 with %s lt %d dt %d title ", dtp_lines(sc), lt,
                 c->dashed ? 2 : 1);
        dtp_text(sc, "series name", c->name ? c->name : "");
    }
    if (first)
        dtp_cmdf(sc, "plot NaN notitle");
    dtp_cmdf(sc, "\n");
    return dtp_finish(p, &job, err, errlen);
}
