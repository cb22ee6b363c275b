/* plot_png.c — every figure drawn as a real PNG (and SVG and PDF) by gnuplot:
 * the file must be a well-formed PNG of exactly the requested size whose
 * pixels are not one colour and whose size is well above a blank image's;
 * and the data-file driver's FILE.gp must redraw the same figure. */
#include "plot_testlib.h"
#include "tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef dt_plot_status (*figure_fn)(dt_plotter *, const dt_plot_settings *,
                                    const sample_data *, char *, size_t);

static dt_plot_status fig_aero(dt_plotter *p, const dt_plot_settings *s,
                               const sample_data *d, char *e, size_t n)
{ return dt_plot_aero(p, s, &d->aero, e, n); }
static dt_plot_status fig_locus(dt_plotter *p, const dt_plot_settings *s,
                                const sample_data *d, char *e, size_t n)
{ return dt_plot_locus(p, s, d->locus, d->nlocus, "test data", e, n); }
static dt_plot_status fig_kf(dt_plotter *p, const dt_plot_settings *s,
                             const sample_data *d, char *e, size_t n)
{ return dt_plot_kf(p, s, d->kf, 3, "test data", e, n); }
static dt_plot_status fig_pressure(dt_plotter *p, const dt_plot_settings *s,
                                   const sample_data *d, char *e, size_t n)
{ return dt_plot_pressure(p, s, &d->pressure, e, n); }

static const struct {
    const char *name;
    figure_fn draw;
    int w, h;            /* a requested size */
    int dw, dh;          /* the figure's default size */
} figures[] = {
    { "aero", fig_aero, 900, 700, 960, 720 },
    { "locus", fig_locus, 640, 560, 800, 700 },
    { "kf", fig_kf, 700, 500, 800, 600 },
    { "pressure", fig_pressure, 600, 640, 800, 800 },
};
enum { NFIG = sizeof figures / sizeof figures[0] };

/* A blank image of the same size by the same gnuplot: the yardstick for
 * "has content".  Returns its size in bytes or -1. */
static long blank_png_size(int w, int h)
{
    const char *path = scratch("blank.png");
    char script[1400];
    snprintf(script, sizeof script, "set terminal pngcairo size %d,%d\nset output '%s'\n"
             "unset border\nunset tics\nunset key\nplot [0:1][0:1] NaN\nunset output\n",
             w, h, path);
    FILE *f = fopen(scratch("blank.gp"), "w");
    if (!f)
        return -1;
    fputs(script, f);
    fclose(f);
    if (run_gnuplot_script(scratch_dir(), "blank.gp") != 0)
        return -1;
    return file_size(path);
}

/* Every PNG check on one file: structure, size, content. */
static void check_png(const char *what, const char *path, int w, int h)
{
    int pw = 0, ph = 0;
    char why[256] = "";
    int valid = png_check(path, &pw, &ph, why, sizeof why) == 0;
    ok(valid, "%s: valid PNG (signature, chunk CRCs, IHDR ... IEND)%s%s", what,
           valid ? "" : ": ", why);
    ok(pw == w && ph == h, "%s: IHDR says %dx%d, requested %dx%d", what, pw, ph, w, h);
    long blank = blank_png_size(w, h), size = file_size(path);
    ok(blank > 0 && size > 3 * blank, "%s: %ld bytes, more than 3x a blank image (%ld)",
           what, size, blank);
    double nonbg = 0;
    int colours = 0;
    if (png_content(path, &nonbg, &colours) == 0) {
        ok(nonbg > 0.02 && colours >= 8,
               "%s: %.1f%% of the pixels are not background, %d colours", what,
               100 * nonbg, colours);
    } else {
        tap_skip(1, "gnuplot", "gnuplot cannot read PNG files here", "%s: pixel content", what);
    }
}

int main(void)
{
    tap_plan(52);    /* every test below, fixed: one that drops out fails the plan */
    if (!real_gnuplot()) {
        tap_skip_rest("gnuplot", "no gnuplot on $PATH", "PNG figures");
        return scratch_done(done_testing());
    }
    sample_data d;
    sample_fill(&d);
    capture cap = { 0 };
    dt_plotter *p = capture_plotter(&cap, NULL, 0);
    char err[512], name[128];

    for (int i = 0; i < NFIG; i++) {
        dt_plot_settings s;
        dt_plot_settings_init(&s);
        s.terminal = DT_TERM_PNG;
        snprintf(name, sizeof name, "%s.png", figures[i].name);
        char out[1100];
        snprintf(out, sizeof out, "%s", scratch(name));
        s.output = out;
        s.width = figures[i].w;
        s.height = figures[i].h;
        cap.messages[0] = '\0';
        cap.errors = 0;
        dt_plot_status st = figures[i].draw(p, &s, &d, err, sizeof err);
        ok(st == DT_PLOT_OK, "%s: drawn as PNG%s%s", figures[i].name,
               st ? ": " : "", st ? err : "");
        ok(cap.errors == 0 && strstr(cap.messages, "INFO wrote ") != NULL,
               "%s: no gnuplot errors, and the file is reported", figures[i].name);
        check_png(figures[i].name, out, figures[i].w, figures[i].h);

        /* the default size */
        s.width = s.height = 0;
        snprintf(name, sizeof name, "%s-default.png", figures[i].name);
        snprintf(out, sizeof out, "%s", scratch(name));
        st = figures[i].draw(p, &s, &d, err, sizeof err);
        int pw = 0, ph = 0;
        char why[256];
        png_check(out, &pw, &ph, why, sizeof why);
        ok(st == DT_PLOT_OK && pw == figures[i].dw && ph == figures[i].dh,
               "%s: default size %dx%d (expected %dx%d)", figures[i].name, pw, ph,
               figures[i].dw, figures[i].dh);
    }

    /* the content check itself must tell a blank image apart */
    long bsize = blank_png_size(320, 200);
    double bnonbg = 1;
    int bcolours = 0;
    if (bsize > 0 && png_content(scratch("blank.png"), &bnonbg, &bcolours) == 0)
        ok(bnonbg == 0 && bcolours == 1, "a blank image reads as one colour "
               "(%.1f%% non-background, %d colours)", 100 * bnonbg, bcolours);
    else
        tap_skip(1, "gnuplot", "gnuplot cannot read PNG files here", "blank image content");

    /* SVG and PDF */
    dt_plot_settings s;
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_SVG;
    char out[1100];
    snprintf(out, sizeof out, "%s", scratch("kf.svg"));
    s.output = out;
    s.width = 640;
    s.height = 480;
    dt_plot_status st = fig_kf(p, &s, &d, err, sizeof err);
    char *svg = read_text(out);
    ok(st == DT_PLOT_OK && svg && strstr(svg, "<svg") &&
           strstr(svg, "width=\"640\"") && strstr(svg, "Critical reduced frequency") &&
           strstr(svg, "tuned, SDOF") && strstr(svg, "</svg>"),
           "kf: SVG with its size, title and legend");
    free(svg);

    s.terminal = DT_TERM_PDF;
    snprintf(out, sizeof out, "%s", scratch("aero.pdf"));
    s.width = s.height = 0;
    st = fig_aero(p, &s, &d, err, sizeof err);
    char *pdf = read_text(out);
    long psize = file_size(out);
    ok(st == DT_PLOT_OK && pdf && strncmp(pdf, "%PDF-", 5) == 0 && psize > 5000,
           "aero: PDF file (%ld bytes)", psize);
    ok(pdf && psize > 6 && strstr(pdf + psize - 8, "%%EOF") != NULL,
           "aero: the PDF is complete (ends with %%%%EOF) when the call returns");
    free(pdf);

    /* the data-file driver: FILE.dat + FILE.gp, and gnuplot FILE.gp redraws */
    dt_plotter_set_driver(p, DT_PLOT_DRIVER_DATAFILE);
    ok(dt_plotter_gnuplot_pid(p) == -1, "switching to the data-file driver stops gnuplot");
    for (int i = 0; i < NFIG; i++) {
        dt_plot_settings_init(&s);
        s.terminal = DT_TERM_PNG;
        snprintf(name, sizeof name, "replot-%s.png", figures[i].name);
        snprintf(out, sizeof out, "%s", scratch(name));
        s.output = out;
        s.width = figures[i].w;
        s.height = figures[i].h;
        cap.messages[0] = '\0';
        st = figures[i].draw(p, &s, &d, err, sizeof err);
        char dat[1100], gp[1100], base[64];
        snprintf(base, sizeof base, "replot-%s", figures[i].name);
        snprintf(dat, sizeof dat, "%s.dat", scratch(base));
        snprintf(gp, sizeof gp, "%s.gp", scratch(base));
        ok(st == DT_PLOT_OK && file_exists(dat) && file_exists(gp) && !file_exists(out),
               "%s: data-file driver wrote %s.dat and %s.gp and no picture", figures[i].name,
               base, base);
        ok(strstr(cap.messages, "INFO wrote ") != NULL, "%s: and said so",
               figures[i].name);
        snprintf(name, sizeof name, "%s.gp", base);
        ok(run_gnuplot_script(scratch_dir(), name) == 0, "%s: gnuplot %s runs cleanly",
               figures[i].name, name);
        int pw = 0, ph = 0;
        char why[256];
        int valid = png_check(out, &pw, &ph, why, sizeof why) == 0;
        ok(valid && pw == figures[i].w && ph == figures[i].h,
               "%s: the replot is a valid %dx%d PNG", figures[i].name, pw, ph);
    }
    /* kf.dat: one data set per series, the NaN gap as a blank line */
    char *dat = read_text(scratch("replot-kf.dat"));
    int sets = 0;
    for (const char *c = dat; c && (c = strstr(c, "# index ")); c++)
        sets++;
    ok(sets == 3, "kf.dat holds 3 data sets (found %d)", sets);
    ok(dat && !strstr(dat, "NaN") && !strstr(dat, "nan"),
           "kf.dat: NaN points are left out, not written");
    const char *third = dat ? strstr(dat, "# index 2") : NULL;
    ok(third && strstr(third, "\n\n") && strstr(strstr(third, "\n\n"), "1.1"),
           "kf.dat: the curve breaks (blank line) at the gap and goes on after it");
    free(dat);

    dt_plotter_free(p);
    capture_reset(&cap);
    return scratch_done(done_testing());
}
