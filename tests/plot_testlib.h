/* plot_testlib.h — what the plotting tests share (TAP output is tap.h's): a scratch
 * directory, collecting the plotter's messages and dumb text, sample data for
 * every figure (made-up curves: these tests check drawing, not physics) and
 * checks of the files gnuplot writes (PNG structure and content). */
#ifndef PLOT_TESTLIB_H
#define PLOT_TESTLIB_H

#include <stddef.h>

#include "plot/plot.h"

/* ---- scratch space ---- */
/* A fresh directory under $TMPDIR (or /tmp); removed by scratch_done when
 * every test passed, kept for inspection otherwise.  Returns its path (static). */
const char *scratch_dir(void);
/* Remove the scratch directory if status (done_testing's) is 0, else name
 * it in a comment; returns status. */
int scratch_done(int status);
/* scratch_dir()/name in a static rotating buffer. */
const char *scratch(const char *name);
int file_exists(const char *path);
long file_size(const char *path);
/* The whole file as a NUL-terminated malloc'd string (caller frees), or NULL. */
char *read_text(const char *path);

/* ---- plotter callbacks ---- */
typedef struct {
    char *text;            /* dumb output, concatenated */
    size_t len;
    int outputs;           /* calls of the output callback */
    char messages[8192];   /* every message line, "LEVEL text\n" */
    int errors, warnings;
} capture;

void capture_reset(capture *c);
/* A plotter whose callbacks fill c (zero-initialised by the caller, reset
 * here); gnuplot may be NULL for the default.  Free it with dt_plotter_free. */
dt_plotter *capture_plotter(capture *c, const char *gnuplot, int timeout_ms);

/* ---- sample data ---- */
typedef struct {
    double beta[73];
    dt_tuned_coefs coef[73];
    double res[2];
    dt_plot_aero_data aero;
    double ratio[41], kf_a[41], kf_b[41], kf_c[41];
    dt_plot_kf_series kf[3];
    dt_plot_locus_point locus[12 * 2 * 4];
    int nlocus;
    double x[101];
    double complex dp_h[101], dp_a[101];
    dt_plot_pressure_data pressure;
} sample_data;

void sample_fill(sample_data *d);

/* ---- files ---- */
/* Check PNG structure: signature, every chunk's length and CRC, IHDR first,
 * IEND last.  Returns 0 and fills width/height, or -1 with why filled. */
int png_check(const char *path, int *width, int *height, char *why, size_t len);
/* Pixel statistics by gnuplot itself reading the PNG back (libgd): the
 * fraction of pixels not of the most common (background) colour and the
 * number of distinct colours.  Returns 0, or -1 when gnuplot could not. */
int png_content(const char *path, double *nonbg, int *ncolours);
/* Run `gnuplot FILE` in directory dir; returns its exit status (or -1). */
int run_gnuplot_script(const char *dir, const char *file);
/* The real gnuplot on $PATH (static), or NULL when there is none. */
const char *real_gnuplot(void);

#endif
