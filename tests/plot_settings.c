/* plot_settings.c — plot settings without gnuplot: terminal names, refused
 * sizes and bad figure data (each with a message saying what is wrong), and
 * the data-file driver's file names and contents. */
#include "plot_testlib.h"
#include "tap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void)
{
    tap_plan(20);    /* every test below, fixed: one that drops out fails the plan */
    static const char *const names[] = { "auto", "qt", "wxt", "x11", "png", "svg", "pdf",
                                          "dumb" };
    int round = 1;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        dt_plot_terminal t;
        round &= dt_plot_terminal_parse(names[i], &t) == 0 &&
                 strcmp(dt_plot_terminal_name(t), names[i]) == 0;
    }
    ok(round, "terminal names parse and print back");
    dt_plot_terminal t;
    ok(dt_plot_terminal_parse("pngcairo", &t) == 0 && t == DT_TERM_PNG &&
           dt_plot_terminal_parse("pdfcairo", &t) == 0 && t == DT_TERM_PDF,
           "pngcairo and pdfcairo are png and pdf");
    ok(dt_plot_terminal_parse("postscript", &t) != 0 && dt_plot_terminal_parse(NULL, &t) != 0,
           "unknown terminal names are refused");

    sample_data d;
    sample_fill(&d);
    capture c = { 0 };
    dt_plotter *p = capture_plotter(&c, NULL, 0);
    dt_plotter_set_driver(p, DT_PLOT_DRIVER_DATAFILE);
    char err[512];
    dt_plot_settings s;
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_PNG;
    s.width = 5;
    s.height = 400;
    dt_plot_status st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "16 ... 10000") && strstr(err, "pixels"),
           "a 5-pixel width is refused: %s", err);
    s.terminal = DT_TERM_DUMB;
    s.width = 2000;
    s.height = 30;
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "characters"), "a 2000-column dumb plot is refused");
    s.width = 0;
    s.height = 0;
    s.terminal = (dt_plot_terminal)42;
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL, "an unknown terminal value is refused");

    dt_plot_settings_init(&s);
    st = dt_plot_kf(p, &s, d.kf, 0, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "series"), "kf with no series: %s", err);
    dt_plot_kf_series broken = d.kf[0];
    broken.kf = NULL;
    st = dt_plot_kf(p, &s, &broken, 1, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "malformed"), "kf with a missing array: %s", err);
    dt_plot_aero_data empty = d.aero;
    empty.n = 0;
    st = dt_plot_aero(p, &s, &empty, err, sizeof err);
    ok(st == DT_PLOT_EINVAL, "aero with no phases is refused: %s", err);
    dt_plot_locus_point nan_point = d.locus[0];
    nan_point.omega = NAN;
    st = dt_plot_locus(p, &s, &nan_point, 1, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "NaN"), "locus of NaN only is refused: %s", err);
    dt_plot_pressure_data none = d.pressure;
    none.dp_plunge = none.dp_pitch = NULL;
    st = dt_plot_pressure(p, &s, &none, err, sizeof err);
    ok(st == DT_PLOT_EINVAL, "pressure with neither motion is refused");
    ok(dt_plot_kf(NULL, &s, d.kf, 3, NULL, err, sizeof err) == DT_PLOT_EINVAL,
           "a NULL plotter is refused, not dereferenced");

    /* names: output fig.png -> fig.dat, fig.gp; the .gp draws to fig.png */
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_PNG;
    char out[1100];
    snprintf(out, sizeof out, "%s", scratch("fig.v2.png"));
    s.output = out;
    st = dt_plot_aero(p, &s, &d.aero, err, sizeof err);
    char *gp = read_text(scratch("fig.v2.gp"));
    char *dat = read_text(scratch("fig.v2.dat"));
    ok(st == DT_PLOT_OK && gp && dat, "output fig.v2.png gives fig.v2.dat and fig.v2.gp");
    char line[1300];
    snprintf(line, sizeof line, "set output '%s'", out);
    ok(gp && strstr(gp, line) && strstr(gp, "set terminal pngcairo enhanced size 960,720"),
           "the .gp draws the same PNG at the figure's default size");
    ok(gp && strstr(gp, "data index 0 using 1:2") && !strchr(gp, '\001'),
           "the .gp reads the data as `data index N`, no internal tokens left");
    ok(dat && strstr(dat, "beta_deg lhh_re lhh_im lha_re lha_im lah_re lah_im laa_re laa_im"),
           "the .dat names its columns like the aero command's CSV");
    ok(dat && strstr(dat, "\n0 -0.34 -1.71 "), "the .dat holds the numbers (%%.10g)");
    ok(gp && strstr(gp, "set arrow from 210, graph 0 to 210, graph 1") &&
           strstr(gp, "set arrow from 335, graph 0"), "resonance phases become vertical lines");
    free(gp);
    free(dat);

    /* a window terminal in the .gp waits for the window to be closed */
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_AUTO;
    s.datafile = scratch("window");
    setenv("DISPLAY", ":98", 1);
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    unsetenv("DISPLAY");
    gp = read_text(scratch("window.gp"));
    ok(st == DT_PLOT_OK && gp && !strstr(gp, "set terminal") &&
           strstr(gp, "pause mouse close"),
           "under a display the .gp leaves the terminal to gnuplot and waits for the window");
    free(gp);
    s.datafile = scratch("text");
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    gp = read_text(scratch("text.gp"));
    ok(st == DT_PLOT_OK && gp && strstr(gp, "set terminal dumb") &&
           !strstr(gp, "pause"), "without a display the .gp draws text");
    free(gp);

    dt_plotter_free(p);
    capture_reset(&c);
    return scratch_done(done_testing());
}
