/* core_tap.h — the old spelling of the TAP helper (tap_ok(&t, ...),
 * tap_close(&t, ...), tap_done(&t)) mapped onto tap.h, the one helper; no
 * state or output of its own.  Only test_table1.c still uses it (it is being
 * rewritten with the aerodynamics fix); new tests include tap.h. */
#ifndef DT_CORE_TAP_H
#define DT_CORE_TAP_H

#include "tap.h"

typedef struct {
    int n, failed;    /* unused: tap.h keeps the count */
} tap_state;

#define tap_ok(t, ...) ((void)(t), ok(__VA_ARGS__))
#define tap_close(t, ...) ((void)(t), (tap_close)(__VA_ARGS__))
#define tap_cclose(t, ...) ((void)(t), (tap_cclose)(__VA_ARGS__))
#define tap_done(t) ((void)(t), done_testing())

#endif
