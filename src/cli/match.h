/* match.h — which name of a table a typed word means: the one rule for
 * commands, parameters and figures (and their tab completion).
 *
 * The rule: a word names a row when it is the row's name, or a prefix of
 * the name at least as long as the row's shortest accepted abbreviation
 * (commands.def marks one per command; a table without abbreviations
 * accepts any nonempty prefix).  A full name always wins, so a name that is
 * the prefix of another (zeta, zetah) stays reachable; a prefix that two
 * rows accept names neither (ambiguous), and one shorter than every
 * abbreviation it begins names none (too short).
 *
 * A table is described as qsort describes an array: its first row, the
 * count, the size of a row and where in a row the name and the
 * abbreviation (const char *) sit. */
#ifndef DT_MATCH_H
#define DT_MATCH_H

#include <stddef.h>

typedef struct {
    const void *rows;    /* the first row */
    size_t count;        /* rows */
    size_t size;         /* sizeof one row */
    size_t name;         /* offsetof(row, name) */
    size_t abbrev;       /* offsetof(row, abbreviation), or DT_MATCH_ANY_PREFIX */
} dt_names;

#define DT_MATCH_ANY_PREFIX ((size_t)-1)

/* What dt_match returns when no row is named. */
enum {
    DT_MATCH_NONE = -1,        /* the word begins no name */
    DT_MATCH_AMBIGUOUS = -2,   /* two or more rows accept it */
    DT_MATCH_SHORT = -3        /* it begins names, but is shorter than their
                                * abbreviations */
};

/* The name of row i. */
const char *dt_names_at(const dt_names *t, size_t i);

/* The index of the row word names (the rule above), or a DT_MATCH_ code. */
int dt_match(const dt_names *t, const char *word);

/* Append " NAME" to buf (a string of room len) for every name that word
 * begins, in table order; returns buf. */
char *dt_match_candidates(const dt_names *t, const char *word, char *buf, size_t len);

/* The name closest to word by edit distance (suggest.h), or NULL when none
 * is close enough to be a typo. */
const char *dt_match_suggest(const dt_names *t, const char *word);

/* Every name joined with sep ("aero|locus|kf|pressure") into buf; returns buf. */
char *dt_names_join(const dt_names *t, const char *sep, char *buf, size_t len);

#endif
