/* plot_inject.c — user text must never run as a gnuplot command.  Titles,
 * labels, legend names, notes and output file names carrying backquotes,
 * system(...), a closing quote followed by a command, or gnuplot macros are
 * plotted (both by the gnuplot pipe and through FILE.gp) and a marker file
 * that any executed command would create must not appear; the text must come
 * out literally.  Newlines and other control characters, and output names
 * starting with '|', are refused with a clear message. */
#include "plot_testlib.h"
#include "tap.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char marker[1100];

/* The attacks, each a template where %s is the marker's path. */
static const char *const attack[] = {
    "`touch %s`",
    "system(\"touch %s\")",
    "'; system(\"touch %s\"); '",
    "''; system('touch %s') #",
    "\"; system(\"touch %s\") #",
    "@M `touch %s` $(touch %s) \\' \\\"",
    "x' . system('touch %s') . '",
};
enum { NATTACK = sizeof attack / sizeof attack[0] };

static void fill(char *out, size_t len, int i)
{
    snprintf(out, len, attack[i], marker, marker);
}

int main(void)
{
    tap_plan(55);    /* every test below, fixed: one that drops out fails the plan */
    if (!real_gnuplot()) {
        tap_skip_rest("gnuplot", "no gnuplot on $PATH", "injection tests");
        return scratch_done(done_testing());
    }
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    snprintf(marker, sizeof marker, "%s", scratch("pwned"));
    sample_data d;
    sample_fill(&d);
    capture c = { 0 };
    dt_plotter *p = capture_plotter(&c, NULL, 0);
    char err[512], text[2048];

    for (int i = 0; i < NATTACK; i++) {
        fill(text, sizeof text, i);
        dt_plot_settings s;
        dt_plot_settings_init(&s);

        /* as title, labels, legend name and note on the dumb terminal: the
         * text must be drawn literally */
        s.terminal = DT_TERM_DUMB;
        s.width = 240;     /* wide enough for the whole title */
        s.height = 30;
        s.title = text;
        s.xlabel = text;
        s.ylabel = text;
        dt_plot_kf_series one = d.kf[0];
        one.name = text;
        capture_reset(&c);
        dt_plot_status st = dt_plot_kf(p, &s, &one, 1, text, err, sizeof err);
        ok(st == DT_PLOT_OK && c.text && strstr(c.text, text),
               "attack %d as title/labels/legend: drawn literally%s%s", i + 1,
               st ? ": " : "", st ? err : "");
        ok(!file_exists(marker), "attack %d as title/labels/legend: nothing ran", i + 1);

        /* as the output file name, in the scratch directory: the marker's
         * path holds slashes, so the name uses a bare "pwned" instead (run
         * from the current directory, it would create ./pwned) */
        char out[3200];
        dt_plot_settings_init(&s);
        s.terminal = DT_TERM_PNG;
        s.width = 320;
        s.height = 240;
        char bare[2048];
        snprintf(bare, sizeof bare, attack[i], "pwned", "pwned");
        snprintf(out, sizeof out, "%s/%s.png", scratch_dir(), bare);
        s.output = out;
        st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
        int pw = 0, ph = 0;
        char why[256];
        int valid = png_check(out, &pw, &ph, why, sizeof why) == 0;
        ok(st == DT_PLOT_OK && valid && pw == 320,
               "attack %d as output file name: the PNG has exactly that name%s%s", i + 1,
               st ? ": " : "", st ? err : "");
        ok(!file_exists(marker) && !file_exists("pwned"),
               "attack %d as output file name: nothing ran", i + 1);

        /* through the data-file driver and `gnuplot FILE.gp` */
        dt_plotter_set_driver(p, DT_PLOT_DRIVER_DATAFILE);
        dt_plot_settings_init(&s);
        s.terminal = DT_TERM_PNG;
        s.width = 320;
        s.height = 240;
        char base[64], gp[80], png[3200];
        snprintf(base, sizeof base, "%s/inject%d", scratch_dir(), i);
        snprintf(gp, sizeof gp, "inject%d.gp", i);
        snprintf(png, sizeof png, "%s/%s-replot.png", scratch_dir(), bare);
        s.datafile = base;
        s.output = png;
        s.title = text;
        s.xlabel = text;
        st = dt_plot_kf(p, &s, &one, 1, text, err, sizeof err);
        int rc = run_gnuplot_script(scratch_dir(), gp);
        valid = png_check(png, &pw, &ph, why, sizeof why) == 0;
        ok(st == DT_PLOT_OK && rc == 0 && valid,
               "attack %d through FILE.gp: gnuplot %s draws it (status %d)", i + 1, gp, rc);
        ok(!file_exists(marker) && !file_exists("pwned"),
               "attack %d through FILE.gp: nothing ran", i + 1);
        dt_plotter_set_driver(p, DT_PLOT_DRIVER_GNUPLOT);
    }

    /* refusals */
    dt_plot_settings s;
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_PNG;
    char pipe_out[1200];
    snprintf(pipe_out, sizeof pipe_out, "|touch %s", marker);
    s.output = pipe_out;
    dt_plot_status st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "'|'") && !file_exists(marker),
           "output '|touch ...' is refused: %s", err);

    static const struct { const char *text, *word; } bad[] = {
        { "title\nsystem('touch /tmp/x')", "newline" },
        { "title\rset output", "carriage return" },
        { "tab\there", "tab" },
        { "escape \033[31m", "control character" },
        { "del \177", "control character" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        dt_plot_settings_init(&s);
        s.terminal = DT_TERM_DUMB;
        s.title = bad[i].text;
        capture_reset(&c);
        st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
        ok(st == DT_PLOT_EINVAL && strstr(err, "title") && strstr(err, bad[i].word) &&
               c.outputs == 0, "a title with a %s is refused and nothing is drawn: %s",
               bad[i].word, err);
    }
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_DUMB;
    dt_plot_kf_series one = d.kf[0];
    one.name = "name\nunset output";
    st = dt_plot_kf(p, &s, &one, 1, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "series name"), "a legend name with a newline "
           "is refused: %s", err);
    st = dt_plot_kf(p, &s, d.kf, 3, "note\n!touch x", err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "note"), "a note with a newline is refused");
    dt_plot_settings_init(&s);
    s.terminal = DT_TERM_PNG;
    s.output = "fig\n.png";
    st = dt_plot_kf(p, &s, d.kf, 3, NULL, err, sizeof err);
    ok(st == DT_PLOT_EINVAL && strstr(err, "output file name") && !file_exists("fig"),
           "an output name with a newline is refused: %s", err);

    /* the checks themselves, as the command interpreter would call them */
    ok(dt_plot_check_text("title", "It's a 'quoted' `title` $x @y", err, sizeof err) == 0,
           "quotes, backquotes, $ and @ are allowed in text (they are quoted)");
    ok(dt_plot_check_output("./|odd.png", err, sizeof err) == 0,
           "./|odd.png names a file and is allowed");
    char big[1100];
    memset(big, 'a', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    ok(dt_plot_check_text("title", big, err, sizeof err) != 0 && strstr(err, "too long"),
           "a 1099-character title is refused as too long");

    ok(!file_exists(marker), "in the end: the marker file %s does not exist", marker);
    dt_plotter_free(p);
    capture_reset(&c);
    return scratch_done(done_testing());
}
