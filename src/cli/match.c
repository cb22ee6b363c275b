/* match.c — the one rule by which a typed word names a row of a table of
 * names (match.h). */
#include "cli/match.h"

#include <stdio.h>
#include <string.h>

#include "cli/suggest.h"

static const char *field(const dt_names *t, size_t i, size_t at)
{
    const char *row = (const char *)t->rows + i * t->size;
    const char *s;
    memcpy(&s, row + at, sizeof s);
    return s;
}

const char *dt_names_at(const dt_names *t, size_t i)
{
    return field(t, i, t->name);
}

/* 1 when word is a nonempty prefix of name. */
static int begins(const char *name, const char *word, size_t n)
{
    return n > 0 && strncmp(name, word, n) == 0;
}

int dt_match(const dt_names *t, const char *word)
{
    size_t n = strlen(word);
    int hit = DT_MATCH_NONE, accepted = 0, shorter = 0;
    for (size_t i = 0; i < t->count; i++) {
        const char *name = dt_names_at(t, i);
        if (strcmp(name, word) == 0)
            return (int)i;
        if (!begins(name, word, n))
            continue;
        size_t least = t->abbrev == DT_MATCH_ANY_PREFIX ? 1 : strlen(field(t, i, t->abbrev));
        if (n >= least) {
            hit = (int)i;
            accepted++;
        } else {
            shorter++;
        }
    }
    if (accepted == 1)
        return hit;
    if (accepted > 1)
        return DT_MATCH_AMBIGUOUS;
    return shorter ? DT_MATCH_SHORT : DT_MATCH_NONE;
}

char *dt_match_candidates(const dt_names *t, const char *word, char *buf, size_t len)
{
    size_t n = strlen(word), o = strlen(buf);
    for (size_t i = 0; i < t->count && o < len; i++)
        if (begins(dt_names_at(t, i), word, n))
            o += (size_t)snprintf(buf + o, len - o, " %s", dt_names_at(t, i));
    return buf;
}

const char *dt_match_suggest(const dt_names *t, const char *word)
{
    dt_suggest g;
    dt_suggest_init(&g, word);
    for (size_t i = 0; i < t->count; i++)
        dt_suggest_offer(&g, dt_names_at(t, i));
    return dt_suggest_best(&g);
}

char *dt_names_join(const dt_names *t, const char *sep, char *buf, size_t len)
{
    size_t o = 0;
    if (len)
        buf[0] = '\0';
    for (size_t i = 0; i < t->count && o < len; i++)
        o += (size_t)snprintf(buf + o, len - o, "%s%s", i ? sep : "", dt_names_at(t, i));
    return buf;
}
