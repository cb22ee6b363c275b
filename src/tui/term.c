/* term.c — curses on the program's terminal, given back whatever happens
 * (term.h). */
#include "tui/term.h"

#include <curses.h>
#include <poll.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

/* Signals after which the program cannot go on: the terminal is restored and
 * the signal raised again with its default action. */
static const int fatal_signals[] = { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT,
                                     SIGTERM, SIGHUP, SIGQUIT };
enum { NFATAL = sizeof fatal_signals / sizeof fatal_signals[0] };

/* What the signal handlers need, so it cannot live in the caller's structs:
 * file-scope by necessity, and only one explorer runs at a time. */
static struct {
    volatile sig_atomic_t active;        /* curses is running on the terminal */
    volatile sig_atomic_t resized;
    volatile sig_atomic_t interrupted;
    struct termios saved;                /* the terminal's modes before curses */
    int have_saved;
    SCREEN *screen;
    struct sigaction old_fatal[NFATAL], old_int, old_winch;
    int atexit_done;
} term;

static void restore_modes(void)
{
    if (term.have_saved)
        tcsetattr(STDIN_FILENO, TCSANOW, &term.saved);
}

static void on_fatal(int sig)
{
    if (term.active) {
        term.active = 0;
        /* The modes first: tcsetattr is async-signal-safe and is what makes
         * the shell usable again; endwin() then leaves the alternate screen
         * and shows the cursor.  If endwin itself faults, SA_RESETHAND has
         * already made that fault fatal with the modes restored. */
        restore_modes();
        endwin();
    }
    raise(sig);   /* the default action now (SA_RESETHAND), at once (SA_NODEFER) */
}

static void on_int(int sig)
{
    (void)sig;
    term.interrupted = 1;
}

static void on_winch(int sig)
{
    (void)sig;
    term.resized = 1;
}

/* A program that calls exit() while the explorer runs still leaves the
 * terminal usable. */
static void at_exit(void)
{
    dt_term_close();
}

static void install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    sa.sa_handler = on_fatal;
    sa.sa_flags = SA_RESETHAND | SA_NODEFER;
    for (int i = 0; i < NFATAL; i++)
        sigaction(fatal_signals[i], &sa, &term.old_fatal[i]);
    /* No SA_RESTART: the explorer's poll() returns at once with EINTR. */
    sa.sa_flags = 0;
    sa.sa_handler = on_int;
    sigaction(SIGINT, &sa, &term.old_int);
    sa.sa_handler = on_winch;
    sigaction(SIGWINCH, &sa, &term.old_winch);
}

static void uninstall(void)
{
    for (int i = 0; i < NFATAL; i++)
        sigaction(fatal_signals[i], &term.old_fatal[i], NULL);
    sigaction(SIGINT, &term.old_int, NULL);
    sigaction(SIGWINCH, &term.old_winch, NULL);
}

int dt_term_open(char *err, size_t len)
{
    if (term.screen) {
        snprintf(err, len, "the explorer is already running");
        return 1;
    }
    if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
        snprintf(err, len, "the explorer needs a terminal (standard input and output are not both one)");
        return 1;
    }
    const char *type = getenv("TERM");
    if (!type || !*type || strcmp(type, "dumb") == 0) {
        snprintf(err, len, "the explorer needs a screen-oriented terminal, but TERM is %s",
                 type && *type ? type : "not set");
        return 1;
    }
    term.have_saved = tcgetattr(STDIN_FILENO, &term.saved) == 0;
    term.resized = 0;
    term.interrupted = 0;
    /* Handlers before curses: then curses leaves SIGWINCH to us (it installs
     * its own only where none is set), and a crash during start-up is covered. */
    install();
    fflush(stdout);
    /* The character set of the user's locale (only LC_CTYPE: numbers keep
     * the C locale's decimal point), so that ncursesw draws UTF-8 text
     * (the locus's ω, α, °) as characters. */
    setlocale(LC_CTYPE, "");
    term.screen = newterm(NULL, stdout, stdin);
    if (!term.screen) {
        uninstall();
        restore_modes();
        snprintf(err, len, "cannot start the explorer on terminal type '%s'", type);
        return 1;
    }
    term.active = 1;
    if (!term.atexit_done && atexit(at_exit) == 0)
        term.atexit_done = 1;
    raw();          /* Ctrl-C, Ctrl-Z, Ctrl-S arrive as keys */
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    nodelay(stdscr, TRUE);
    set_escdelay(25);   /* Esc alone leaves without a noticeable wait */
    curs_set(0);
    return 0;
}

void dt_term_close(void)
{
    if (!term.screen)
        return;
    term.active = 0;
    endwin();
    restore_modes();
    delscreen(term.screen);
    term.screen = NULL;
    uninstall();
    fflush(stdout);
}

int dt_term_resized(void)
{
    int r = term.resized;
    term.resized = 0;
    return r;
}

int dt_term_interrupted(void)
{
    int r = term.interrupted;
    term.interrupted = 0;
    return r;
}

void dt_term_follow_size(void)
{
    struct winsize ws;
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_row > 0 && ws.ws_col > 0)
        resizeterm(ws.ws_row, ws.ws_col);
}

int dt_term_signalled(void)
{
    return term.resized || term.interrupted;
}

int dt_term_wait(int timeout_ms)
{
    struct pollfd p = { STDIN_FILENO, POLLIN, 0 };
    if (poll(&p, 1, timeout_ms) <= 0)
        return 0;
    if (p.revents & POLLIN)
        return 1;
    return (p.revents & (POLLHUP | POLLERR | POLLNVAL)) ? -1 : 0;
}
