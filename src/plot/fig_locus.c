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
#include <stdio.h>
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
    int labels = dtp_block_new(sc, "labels", "Re Im text: the phases of the branches starting "
                               "there (lowest k)");
    int arrows = dtp_block_new(sc, "arrows", "Re Im dRe dIm: the last step of each branch, "
                               "towards increasing k");
    int cross = dtp_block_new(sc, "crossings", "Re Im k: where a branch crosses Im = 0");
    dtp_block_columns(sc, cross, "re,im,k", "Im omega = 0 crossings");
    /* their k labels, alternately left and right of the mark so that two
     * close crossings stay readable */
    int cross_lbl[2];
    cross_lbl[0] = dtp_block_new(sc, "crossk", "Re Im k: labels to the left");
    cross_lbl[1] = dtp_block_new(sc, "crossk", "Re Im k: labels to the right");
    int count[2] = { 0, 0 }, joined = 0, narrows = 0, ncross = 0;
    char a[32], b[32], c[32], e[32];
    /* A label that would overprint one already placed joins it instead: a
     * cluster of branches gets one label listing its phases ("0,30,60°"),
     * cut with "..." when long.  Distances are fractions of the data's
     * extent; a label is about four characters wide and one high. */
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (int i = 0; i < m; i++) {
        xlo = fmin(xlo, creal(q[i].omega));
        xhi = fmax(xhi, creal(q[i].omega));
        ylo = fmin(ylo, cimag(q[i].omega));
        yhi = fmax(yhi, cimag(q[i].omega));
    }
    double xw = xhi > xlo ? xhi - xlo : 1, yw = yhi > ylo ? yhi - ylo : 1;
    double near_x = 0.07, near_y = sc->dumb ? 0.06 : 0.035;
    typedef struct { double u, v, re, im; char text[40]; int nphase; } label;
    label *placed = malloc(sizeof *placed * (size_t)m);
    int nplaced = 0;
    for (int i = 0; i < m; i++) {
        int new_branch = i == 0 || q[i].phase_deg != q[i - 1].phase_deg ||
                         q[i].mode != q[i - 1].mode;
        int last = i == m - 1 || q[i + 1].phase_deg != q[i].phase_deg ||
                   q[i + 1].mode != q[i].mode;

        if (new_branch && i > 0)
            dtp_rowf(sc, lines, "\n");
        else if (!new_branch && q[i].brk)
            dtp_rowf(sc, lines, "\n");   /* a resonance between the two k: no jump drawn */
        if (!new_branch && !q[i].brk) {
            joined = 1;
            /* Im omega = 0 between the previous point and this one */
            double i0 = cimag(q[i - 1].omega), i1 = cimag(q[i].omega);
            if ((i0 > 0 && i1 <= 0) || (i0 < 0 && i1 >= 0) || (i0 == 0 && i1 != 0 && i == 1)) {
                double t = i0 == i1 ? 0 : i0 / (i0 - i1);
                double re = creal(q[i - 1].omega) + t * (creal(q[i].omega) - creal(q[i - 1].omega));
                double kk = q[i - 1].k + t * (q[i].k - q[i - 1].k);
                dtp_rowf(sc, cross, "%s 0 %s\n", dtp_num(a, re), dtp_num(c, kk));
                dtp_rowf(sc, cross_lbl[ncross % 2], "%s 0 %s\n", a, c);
                ncross++;
            }
        }
        if (last && !new_branch) {
            /* the direction of k: an arrow over the branch's last step */
            double dx = creal(q[i].omega) - creal(q[i - 1].omega);
            double dy = cimag(q[i].omega) - cimag(q[i - 1].omega);
            if (dx != 0 || dy != 0) {
                char d1[32], d2[32];
                dtp_rowf(sc, arrows, "%s %s %s %s\n", dtp_num(a, creal(q[i - 1].omega)),
                         dtp_num(b, cimag(q[i - 1].omega)), dtp_num(d1, dx), dtp_num(d2, dy));
                narrows++;
            }
        }
        dtp_num(a, creal(q[i].omega));
        dtp_num(b, cimag(q[i].omega));
        dtp_num(c, q[i].k);
        dtp_num(e, q[i].phase_deg);
        int t = q[i].torsion != 0;
        dtp_rowf(sc, lines, "%s %s %s %s %d\n", a, b, c, e, t);
        dtp_rowf(sc, pts[t], "%s %s %s %s\n", a, b, c, e);
        count[t]++;
        if (new_branch && placed) {
            double u = (creal(q[i].omega) - xlo) / xw, v = (cimag(q[i].omega) - ylo) / yw;
            int hit = -1;
            for (int j = 0; j < nplaced && hit < 0; j++)
                if (fabs(u - placed[j].u) < near_x && fabs(v - placed[j].v) < near_y)
                    hit = j;
            char ph[16];
            snprintf(ph, sizeof ph, "%g", q[i].phase_deg);
            if (hit < 0) {
                label *L = &placed[nplaced++];
                L->u = u;
                L->v = v;
                L->re = creal(q[i].omega);
                L->im = cimag(q[i].omega);
                snprintf(L->text, sizeof L->text, "%s", ph);
                L->nphase = 1;
            } else {
                label *L = &placed[hit];
                size_t o = strlen(L->text);
                /* the same phase twice (its two modes) is named once */
                char with[20];
                snprintf(with, sizeof with, ",%s", ph);
                int dup = strcmp(L->text, ph) == 0 || strstr(L->text, with) != NULL ||
                          (strncmp(L->text, ph, strlen(ph)) == 0 && L->text[strlen(ph)] == ',');
                if (!dup && L->nphase < 4 && o + strlen(ph) + 2 < sizeof L->text) {
                    snprintf(L->text + o, sizeof L->text - o, ",%s", ph);
                    L->nphase++;
                } else if (!dup && L->nphase == 4) {
                    snprintf(L->text + o, sizeof L->text - o, ",...");
                    L->nphase++;
                }
            }
        }
    }
    for (int j = 0; j < nplaced; j++)
        dtp_rowf(sc, labels, "%s %s %s°\n", dtp_num(a, placed[j].re), dtp_num(b, placed[j].im),
                 placed[j].text);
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
    if (narrows) {
        dtp_cmdf(sc, ", \\\n     ");
        dtp_source(sc, arrows);
        dtp_cmdf(sc, sc->dumb ? " using 1:2:3:4 with vectors head lt 8 title 'k increasing'"
                              : " using 1:2:3:4 with vectors head filled size screen 0.012,25 "
                                "lc rgb '#606060' lw 1.5 title 'k increasing'");
    }
    if (ncross) {
        dtp_cmdf(sc, ", \\\n     ");
        dtp_source(sc, cross);
        dtp_cmdf(sc, sc->dumb ? " using 1:2 with points lt 3 pt 'X' title 'Im ω = 0 at k'"
                              : " using 1:2 with points lt 3 pt 3 ps 2 lw 2 "
                                "title 'Im ω = 0 (flutter onset) at k'");
        for (int side = 0; side < 2 && side < ncross; side++) {
            dtp_cmdf(sc, ", \\\n     ");
            dtp_source(sc, cross_lbl[side]);
            dtp_cmdf(sc, " using 1:2:(sprintf('k=%%.3g', $3)) with labels offset char %s,-0.9 "
                     "%s %s notitle", side ? "0.8" : "-0.8", side ? "left" : "right",
                     sc->dumb ? "" : "font ',8' tc rgb '#a00000'");
        }
    }
    dtp_cmdf(sc, ", \\\n     ");
    dtp_source(sc, labels);
    dtp_cmdf(sc, " using 1:2:3 with labels offset char 0.8,0.6 "
             "left %s notitle\n", sc->dumb ? "" : "font ',8' tc rgb '#404040'");
    return dtp_finish(p, &job, err, errlen);
}
