/* plot_dumb.c — every figure on the dumb terminal: the text gnuplot draws
 * must reach the caller's output callback, once per figure, with the
 * expected features (title, axis labels, tick labels, legend, border), at the
 * requested size, and with the user's own labels when given.  Also the
 * terminal defaults: no display means dumb, a window terminal without a
 * display is refused. */
#include "plot_testlib.h"
#include "tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Lines and the widest line, counting UTF-8 characters, not bytes. */
static void measure(const char *t, int *lines, int *widest)
{
    *lines = *widest = 0;
    int w = 0;
    for (const unsigned char *c = (const unsigned char *)t; c && *c; c++) {
        if (*c == '\n') {
            (*lines)++;
            if (w > *widest)
                *widest = w;
            w = 0;
        } else if ((*c & 0xc0) != 0x80) {
            w++;
        }
    }
}

/* A line holding every one of the words (space-separated tokens). */
static int line_with_tokens(const char *t, const char *const *tok, int n)
{
    for (const char *line = t; line && *line; ) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        int all = 1;
        for (int i = 0; i < n && all; i++) {
            size_t tl = strlen(tok[i]);
            int found = 0;
            for (const char *p = line; p + tl <= line + len && !found; p++)
                found = strncmp(p, tok[i], tl) == 0 && (p == line || p[-1] == ' ') &&
                        (p + tl == line + len || p[tl] == ' ');
            all = found;
        }
        if (all)
            return 1;
        line = end ? end + 1 : NULL;
    }
    return 0;
}

static int has(const capture *c, const char *s)
{
    return c->text && strstr(c->text, s) != NULL;
}

static void common(const char *what, capture *c, dt_plot_status st, const char *err,
                   int w, int h)
{
    ok(st == DT_PLOT_OK, "%s: drawn on the dumb terminal%s%s", what, st ? ": " : "",
           st ? err : "");
    ok(c->outputs == 1, "%s: the text came in one piece (%d output calls)", what,
           c->outputs);
    int lines, widest;
    measure(c->text, &lines, &widest);
    ok(lines == h && widest <= w, "%s: %d lines, at most %d columns (asked %dx%d)", what,
           lines, widest, w, h);
    ok(!has(c, "DT_OUTPUT") && !has(c, "DT_CHECKPOINT"),
           "%s: no checkpoint marker leaks into the picture", what);
    ok(c->text && strlen(c->text) == c->len && !strchr(c->text, '\f'),
           "%s: plain text: no NUL byte, no form feed", what);
    ok(c->errors == 0, "%s: gnuplot reported no error%s%s", what,
           c->errors ? ": " : "", c->errors ? c->messages : "");
    ok(has(c, "+----"), "%s: the plot border is drawn", what);
}

int main(void)
{
    tap_plan(53);    /* every test below, fixed: one that drops out fails the plan */
    if (!real_gnuplot()) {
        tap_skip_rest("gnuplot", "no gnuplot on $PATH", "dumb terminal figures");
        return scratch_done(done_testing());
    }
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    sample_data d;
    sample_fill(&d);
    capture c = { 0 };
    dt_plotter *p = capture_plotter(&c, NULL, 0);
    char err[512];
    dt_plot_settings s;
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_DUMB;

    /* kf at 100x30 */
    s.width = 100;
    s.height = 30;
    dt_plot_status st = dt_plot_kf(p, &s, d.kf, 3, "test data", err, sizeof err);
    common("kf", &c, st, err, 100, 30);
    ok(has(&c, "Critical reduced frequency, test data"), "kf: title");
    ok(has(&c, "ω_h/ω_α"), "kf: x label ω_h/ω_α (markup braces dropped)");
    ok(has(&c, "tuned, coupled") && has(&c, "tuned, SDOF") && has(&c, "detuned, coupled"),
           "kf: legend names of all three series");
    static const char *const kf_x[] = { "0.5", "1", "1.5", "2" };
    static const char *const kf_y[] = { "1.2" };
    ok(line_with_tokens(c.text, kf_x, 4), "kf: x tick labels 0.5 1 1.5 2 on one line");
    ok(line_with_tokens(c.text, kf_y, 1), "kf: y tick label 1.2");
    if (!ok(c.errors == 0 && c.text && c.len > 0, "kf: text captured (%zu bytes)", c.len))
        tap_diag("%s", c.messages);

    /* the same again: one more picture, not two */
    capture_reset(&c);
    st = dt_plot_kf(p, &s, d.kf, 3, "test data", err, sizeof err);
    ok(st == DT_PLOT_OK && c.outputs == 1 && has(&c, "Critical reduced frequency"),
           "kf again: exactly one new picture");

    /* the user's own labels */
    capture_reset(&c);
    s.title = "My own title";
    s.xlabel = "frequency ratio";
    s.ylabel = "kf";
    st = dt_plot_kf(p, &s, d.kf, 3, "test data", err, sizeof err);
    ok(st == DT_PLOT_OK && has(&c, "My own title") && has(&c, "frequency ratio") &&
           !has(&c, "Critical reduced frequency"), "kf: set title / xlabel replace the figure's");
    s.title = s.xlabel = s.ylabel = NULL;

    /* aero: four panels at the default size */
    capture_reset(&c);
    s.width = s.height = 0;
    st = dt_plot_aero(p, &s, &d.aero, err, sizeof err);
    common("aero", &c, st, err, 120, 44);
    ok(has(&c, "Tuned aerodynamic coefficients, test data"), "aero: title");
    ok(has(&c, "l_hh, lift due to plunge") && has(&c, "l_hα, lift due to pitch") &&
           has(&c, "l_αh, moment due to plunge") && has(&c, "l_αα, moment due to pitch"),
           "aero: the four panel titles");
    int xl = 0;
    for (const char *q = c.text; q && (q = strstr(q, "β (deg)")); q++)
        xl++;
    ok(xl == 4, "aero: x label β (deg) under each of the 4 panels (found %d)", xl);
    static const char *const beta_ticks[] = { "0", "60", "120", "180", "240", "300", "360" };
    ok(line_with_tokens(c.text, beta_ticks, 7), "aero: beta ticks every 60 degrees to 360");
    ok(has(&c, "Re") && has(&c, "Im") && has(&c, "resonance"), "aero: legend Re, Im, resonance");

    /* locus */
    capture_reset(&c);
    st = dt_plot_locus(p, &s, d.locus, d.nlocus, "test data", err, sizeof err);
    common("locus", &c, st, err, 79, 32);
    ok(has(&c, "Root locus, test data"), "locus: title");
    ok(has(&c, "stability boundary Im ω = 0") && has(&c, "bending") && has(&c, "torsion"),
           "locus: legend with the stability boundary, bending and torsion");
    ok(has(&c, "Re ω/ω_α") && has(&c, "Im ω/ω_α"), "locus: axis labels");
    ok(has(&c, "0°") && has(&c, "180°"), "locus: phase labels at the points");
    ok(has(&c, "---------"), "locus: the Im = 0 line is drawn");

    /* pressure */
    capture_reset(&c);
    st = dt_plot_pressure(p, &s, &d.pressure, err, sizeof err);
    common("pressure", &c, st, err, 79, 44);
    ok(has(&c, "plunge, per unit h/C") && has(&c, "pitch, per radian of α"),
           "pressure: both panel titles");
    static const char *const x_ticks[] = { "0", "0.2", "0.4", "0.6", "0.8", "1" };
    ok(line_with_tokens(c.text, x_ticks, 6) && has(&c, "x/C"), "pressure: x/C axis 0 ... 1");
    ok(has(&c, "Re Δp") && has(&c, "Im Δp"), "pressure: legend");

    /* default terminal: no display -> dumb */
    capture_reset(&c);
    dt_plot_settings_init(&s);
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    ok(st == DT_PLOT_OK && c.outputs == 1 && has(&c, "Critical reduced frequency"),
           "terminal auto without $DISPLAY draws text");
    capture_reset(&c);
    s.width = 800;
    s.height = 600;
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    int lines, widest;
    measure(c.text, &lines, &widest);
    ok(st == DT_PLOT_OK && lines == 24 && widest <= 79,
           "a window size (800x600 pixels) under auto does not make 600 text rows (%d x %d)",
           widest, lines);
    s.width = s.height = 0;

    /* a window terminal needs a display */
    capture_reset(&c);
    s.terminal = DT_TERM_QT;
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "needs a display"),
           "terminal qt without a display is refused: %s", err);

    /* a display but no window terminal in this gnuplot: warn, draw text */
    FILE *f = popen("gnuplot -e 'print GPVAL_TERMINALS' 2>&1", "r");
    char terms[4096] = "";
    if (f) {
        size_t n = fread(terms, 1, sizeof terms - 1, f);
        terms[n] = '\0';
        pclose(f);
    }
    if (strstr(terms, " qt ") || strstr(terms, " wxt ") || strstr(terms, " x11 ")) {
        tap_skip(1, NULL, "this gnuplot has a window terminal", "auto terminal under a display");
    } else {
        setenv("DISPLAY", ":97", 1);
        capture_reset(&c);
        s.terminal = DT_TERM_AUTO;
        st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
        ok(st == DT_PLOT_OK && c.outputs == 1 && strstr(c.messages, "no window terminal"),
               "auto under a display with gnuplot-nox: a warning, and text");
        unsetenv("DISPLAY");
    }

    dt_plotter_free(p);
    capture_reset(&c);
    return scratch_done(done_testing());
}
