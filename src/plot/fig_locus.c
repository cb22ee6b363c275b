/* fig_locus.c — the root-locus figure (seed figs 9-10): the aeroelastic
 * eigenvalues omega/omega_alpha in the complex plane for every mode of every
 * phase over a list of reduced frequencies.  Bending and torsion modes get
 * different point types and colours; the points of one branch (same phase and
 * mode) are joined in order of k and labelled with the phase at their lowest
 * k, where the aerodynamic forces (which grow like 1/k^2 relative to the
 * structure's) pull the branches furthest apart; the line Im omega = 0 is the
 * stability boundary (with e^{i omega t} a mode grows when Im omega < 0).
 * A label that would overprint another is left out. */
#include "plot_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const dtp_figure locus_figure = { "locus", 800, 700, 79, 32 };

/* Branch order: phase, then mode, then k. */
static int by_branch(const void *pa, const void *pb)
{
    const dt_plot_locus_point *a = pa, *b = pb;
    if (a->phase_deg != b->phase_deg)
        return a->phase_deg < b->phase_deg ? -1 : 1;
    if (a->mode != b->mode)
        return a->mode < b->mode ? -1 : 1;
    if (a->k != b->k)
        return a->k < b->k ? -1 : 1;
    return 0;
}

static int usable(const dt_plot_locus_point *q)
{
    return isfinite(q->phase_deg) && isfinite(q->k) &&
           isfinite(creal(q->omega)) && isfinite(cimag(q->omega));
}

dt_plot_status dt_plot_locus(dt_plotter *p, const dt_plot_settings *s,
                             const dt_plot_locus_point *pt, int n,
                             const char *note, char *err, size_t errlen)
{
    if (!pt || n < 1) {
        dtp_seterr(err, errlen, "plot locus: no eigenvalues to draw");
        return DT_PLOT_EINVAL;
    }
    if (dt_plot_check_text("note", note, err, errlen))
        return DT_PLOT_EINVAL;
    /* Sort a copy: the caller's array is read-only and qsort has no context
     * argument in C11, so the comparison must see only the points. */
    dt_plot_locus_point *q = malloc((size_t)n * sizeof *q);
    if (!q) {
        dtp_seterr(err, errlen, "out of memory");
        return DT_PLOT_ENOMEM;
    }
    int m = 0;
    for (int i = 0; i < n; i++)
        if (usable(&pt[i]))
            q[m++] = pt[i];
    if (m == 0) {
        free(q);
        dtp_seterr(err, errlen, "plot locus: every eigenvalue given is NaN or infinite");
        return DT_PLOT_EINVAL;
    }
    qsort(q, (size_t)m, sizeof *q, by_branch);

    dtp_job job;
    dt_plot_status st = dtp_begin(p, s, &locus_figure, &job, err, errlen);
    if (st != DT_PLOT_OK) {
        free(q);
        return st;
    }
    dtp_script *sc = &job.script;
    int lines = dtp_block_new(sc, "branches", "Re(omega/omega_a) Im(omega/omega_a) k phase_deg "
                              "torsion; one branch (phase, mode) per paragraph");
    /* CSV: one segment per branch */
    dtp_block_columns(sc, lines, "re,im,k,phase_deg,torsion", "branches");
    int pts[2];
    pts[0] = dtp_block_new(sc, "bending", "Re Im k phase_deg: bending modes");
    pts[1] = dtp_block_new(sc, "torsion", "Re Im k phase_deg: torsion modes");
    int labels = dtp_block_new(sc, "labels", "Re Im phase_deg: each branch at its lowest k");
    int count[2] = { 0, 0 }, joined = 0;
    char a[32], b[32], c[32], e[32];
    /* Labels that would overprint one already placed are left out: in a
     * tight cluster of branches the first (lowest phase) one is readable,
     * a pile of them is not.  Distances are fractions of the data's extent;
     * a label is about four characters wide and one high. */
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (int i = 0; i < m; i++) {
        xlo = fmin(xlo, creal(q[i].omega));
        xhi = fmax(xhi, creal(q[i].omega));
        ylo = fmin(ylo, cimag(q[i].omega));
        yhi = fmax(yhi, cimag(q[i].omega));
    }
    double xw = xhi > xlo ? xhi - xlo : 1, yw = yhi > ylo ? yhi - ylo : 1;
    double near_x = 0.07, near_y = sc->dumb ? 0.06 : 0.035;
    double *placed = malloc(sizeof *placed * 2 * (size_t)m);
    int nplaced = 0;
    for (int i = 0; i < m; i++) {
        int new_branch = i == 0 || q[i].phase_deg != q[i - 1].phase_deg ||
                         q[i].mode != q[i - 1].mode;

        if (new_branch && i > 0)
            dtp_rowf(sc, lines, "\n");
        if (!new_branch)
            joined = 1;
        dtp_num(a, creal(q[i].omega));
        dtp_num(b, cimag(q[i].omega));
        dtp_num(c, q[i].k);
        dtp_num(e, q[i].phase_deg);
        int t = q[i].torsion != 0;
        dtp_rowf(sc, lines, "%s %s %s %s %d\n", a, b, c, e, t);
        dtp_rowf(sc, pts[t], "%s %s %s %s\n", a, b, c, e);
        count[t]++;
        if (new_branch) {
            double u = (creal(q[i].omega) - xlo) / xw, v = (cimag(q[i].omega) - ylo) / yw;
            int clear = 1;
            for (int j = 0; j < nplaced && clear; j++)
                clear = fabs(u - placed[2 * j]) >= near_x || fabs(v - placed[2 * j + 1]) >= near_y;
            if (clear || !placed) {
                dtp_rowf(sc, labels, "%s %s %s\n", a, b, e);
                if (placed) {
                    placed[2 * nplaced] = u;
                    placed[2 * nplaced + 1] = v;
                    nplaced++;
                }
            }
        }
    }
    free(placed);
    free(q);

    char title[512];
    dtp_title_text(title, sizeof title, "Root locus", note);
    dtp_fit_title(&job, title);
    dtp_palette(sc);
    dtp_set_label(sc, "title", job.settings.title, title);
    dtp_set_label(sc, "xlabel", job.settings.xlabel, "Re ω/ω_α");
    dtp_set_label(sc, "ylabel", job.settings.ylabel, "Im ω/ω_α");
    /* The boundary as an arrow spans the whole plot, whatever the data's
     * range; the NaN curve only gives it a legend entry. */
    dtp_grid_key(sc, "below horizontal");
    /* the y range always reaches Im = 0, so the boundary is inside it */
    dtp_cmdf(sc, "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
             "set yrange [*<0:0<*]\n"
             "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lt 8 lw 1 dt 2\n");
    dtp_cmdf(sc, "plot NaN with lines lt 8 lw 1 dt 2 title 'stability boundary Im ω = 0 (below: growing)'");
    if (joined) {
        dtp_cmdf(sc, ", \\\n     ");
        dtp_source(sc, lines);
        dtp_cmdf(sc, " using 1:2 with lines lc rgb '#b0b0b0' lw 1 notitle");
    }
    /* On the dumb terminal the point characters say the mode's type. */
    static const char *const style[2][2] = {
        { " using 1:2 with points lt 1 pt 7 ps 0.8 title 'bending'",
          " using 1:2 with points lt 2 pt 5 ps 0.8 title 'torsion'" },
        { " using 1:2 with points lt 1 pt 'b' title 'bending'",
          " using 1:2 with points lt 2 pt 't' title 'torsion'" },
    };
    for (int t = 0; t < 2; t++) {
        if (!count[t])
            continue;   /* gnuplot refuses an empty data set */
        dtp_cmdf(sc, ", \\\n     ");
        dtp_source(sc, pts[t]);
        dtp_cmdf(sc, "%s", style[sc->dumb][t]);
    }
    dtp_cmdf(sc, ", \\\n     ");
    dtp_source(sc, labels);
    dtp_cmdf(sc, " using 1:2:(sprintf('%%g°', $3)) with labels offset char 0.8,0.6 "
             "left font ',8' tc rgb '#404040' notitle\n");
    return dtp_finish(p, &job, err, errlen);
}
