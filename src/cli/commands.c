/* commands.c — the command table (from commands.def), command lookup, and the
 * handler of quit/exit. */
#include "cli/commands.h"

#include <stdio.h>
#include <string.h>

#include "cli/parse.h"
#include "cli/session.h"
#include "cli/suggest.h"

const dt_command dt_commands[] = {
#define DT_COMMAND(name, abbrev, synopsis, summary, handler, complete) \
    { name, abbrev, synopsis, summary, handler, complete },
#include "cli/commands.def"
#undef DT_COMMAND
};

const int dt_command_count = (int)(sizeof dt_commands / sizeof dt_commands[0]);

const dt_command *dt_command_find(const char *word, char *err, size_t len)
{
    size_t n = strlen(word);
    int prefix_of = 0;
    for (int i = 0; i < dt_command_count; i++) {
        const dt_command *c = &dt_commands[i];
        if (n == 0 || strncmp(c->name, word, n) != 0)
            continue;
        if (n >= strlen(c->abbrev))
            return c;
        prefix_of++;
    }
    char shown[80];
    dt_printable(word, shown, sizeof shown);
    if (prefix_of) {
        size_t o = (size_t)snprintf(err, len, "'%s' is too short to name one command:", shown);
        for (int i = 0; i < dt_command_count && o < len; i++)
            if (strncmp(dt_commands[i].name, word, n) == 0)
                o += (size_t)snprintf(err + o, len - o, " %s", dt_commands[i].name);
    } else {
        dt_suggest g;
        dt_suggest_init(&g, word);
        for (int i = 0; i < dt_command_count; i++)
            dt_suggest_offer(&g, dt_commands[i].name);
        const char *best = dt_suggest_best(&g);
        if (best)
            snprintf(err, len, "unknown command '%s' (did you mean '%s'? type 'help' for the list)",
                     shown, best);
        else
            snprintf(err, len, "unknown command '%s' (type 'help' for the list)", shown);
    }
    return NULL;
}

int cmd_quit(struct dt_session *s, int argc, char **argv)
{
    if (argc > 1)
        return dt_error(s, "%s takes no arguments", argv[0]);
    return 2;
}
