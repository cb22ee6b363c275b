/* cmd_files.c — load (run a command file) and save (write the parameters as
 * a command file that restores them exactly). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/commands.h"
#include "cli/params.h"
#include "cli/run.h"
#include "cli/session.h"

#include "config.h"

int cmd_load(struct dt_session *s, int argc, char **argv)
{
    if (argc != 2)
        return dt_error(s, "usage: load FILE");
    /* A bare name that is not here may be one of the examples. */
    return dt_run_file_or_example(s, argv[1]);
}

/* Append " NAME VALUE" (or " even NAME V odd NAME V" when the sets differ). */
static void write_assignment(FILE *f, const dt_param *prm, const dt_params *p)
{
    char even[DT_PARAM_VALUE_MAX], odd[DT_PARAM_VALUE_MAX];   /* room for quoted text */
    prm->get(prm, p, DT_SET_E, 1, even, sizeof even);
    if (prm->flags & DT_PARAM_PERSET) {
        prm->get(prm, p, DT_SET_O, 1, odd, sizeof odd);
        if (strcmp(even, odd) != 0) {
            fprintf(f, " even %s %s odd %s %s", prm->name, even, prm->name, odd);
            return;
        }
    }
    fprintf(f, " %s %s", prm->name, even);
}

/* Parameters that dt_params_check relates to each other go into one set
 * command (a file may be loaded over any state, and an intermediate state
 * could be refused); every other parameter gets a line of its own. */
static void write_params(FILE *f, const dt_params *p)
{
    fprintf(f, "# %s parameters, written by 'save'; 'load' this file to restore them.\nset",
            PACKAGE_STRING);
    for (int i = 0; i < dt_param_count; i++)
        if ((dt_param_table[i].flags & DT_PARAM_LINKED))
            write_assignment(f, &dt_param_table[i], p);
    fputc('\n', f);
    for (int i = 0; i < dt_param_count; i++) {
        const dt_param *prm = &dt_param_table[i];
        if (prm->flags & (DT_PARAM_LINKED | DT_PARAM_ALIAS))
            continue;
        fputs("set", f);
        write_assignment(f, prm, p);
        fputc('\n', f);
    }
}

/* The permissions a new file gets from the user's umask (mkstemp gives 0600). */
static mode_t new_file_mode(void)
{
    mode_t mask = umask(0);
    umask(mask);
    return 0666 & ~mask;
}

int cmd_save(struct dt_session *s, int argc, char **argv)
{
    if (argc != 2)
        return dt_error(s, "usage: save FILE");
    const char *path = argv[1];
    /* Write a temporary file beside the target, then rename it over the
     * target: a reader never sees half a file, and a failed save leaves the
     * old one intact. */
    size_t n = strlen(path);
    char *tmp = malloc(n + 16);
    if (!tmp)
        return dt_error(s, "out of memory");
    snprintf(tmp, n + 16, "%s.tmpXXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int e = errno;
        free(tmp);
        return dt_error(s, "cannot write '%s': %s", path, strerror(e));
    }
    FILE *f = fdopen(fd, "w");
    if (!f) {
        int e = errno;
        close(fd);
        unlink(tmp);
        free(tmp);
        return dt_error(s, "cannot write '%s': %s", path, strerror(e));
    }
    write_params(f, &s->p);
    int bad = ferror(f);
    int e = errno;
    if (fchmod(fileno(f), new_file_mode()) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (fclose(f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (!bad && rename(tmp, path) != 0) {
        bad = 1;
        e = errno;
    }
    if (bad) {
        unlink(tmp);
        free(tmp);
        return dt_error(s, "cannot write '%s': %s", path, strerror(e));
    }
    free(tmp);
    return 0;
}
