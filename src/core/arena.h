/* arena.h — memory for the work of one reduced frequency, kept from one k to
 * the next.
 *
 * A flutter search sets up a new k hundreds of times, each set-up a few
 * hundred small arrays (kernel matrices, image operators, the system matrix)
 * freed when the next k comes.  Freed to malloc, they return to the system
 * (the heap's top is trimmed) and the next k takes its pages again: for a
 * detuned set that page-faulting cost as much as the arithmetic (0.7 of
 * 2.0 ms).  The arena hands out pieces of one block and takes them all back
 * at once; after a k that needed more, the block grows to fit the next in
 * one piece.  A block larger than DT_ARENA_KEEP is not kept: the rare
 * corner that needs gigabytes does not pin them. */
#ifndef DT_ARENA_H
#define DT_ARENA_H

#include <stddef.h>

enum { DT_ARENA_KEEP = 64 << 20 };   /* bytes */

typedef struct dt_arena_chunk dt_arena_chunk;

typedef struct {
    unsigned char *base;    /* the block, or NULL */
    size_t cap, used;       /* bytes */
    dt_arena_chunk *more;   /* pieces that did not fit since the last reset */
    size_t more_bytes;
} dt_arena;

/* A zeroed piece of `bytes` (any alignment a double complex needs), or NULL
 * when memory is exhausted (or the size overflows). */
void *dt_arena_alloc(dt_arena *a, size_t bytes);

/* The same, not zeroed: for arrays the caller fills entirely. */
void *dt_arena_alloc_raw(dt_arena *a, size_t bytes);

/* Take every piece back (they must not be used again). */
void dt_arena_reset(dt_arena *a);

void dt_arena_free(dt_arena *a);

#endif
