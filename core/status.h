/* status.h — status codes returned by every fallible core function.
 *
 * The core never prints, exits or aborts: it reports what went wrong
 * through these codes (and, for validation, through tt_issue lists). */
#ifndef TT_STATUS_H
#define TT_STATUS_H

#include <stddef.h>

typedef enum {
    TT_OK = 0,
    TT_ERR_INVALID,       /* scenario or argument fails validation */
    TT_ERR_RANGE,         /* value outside its allowed range */
    TT_ERR_PARSE,         /* text could not be parsed as a number */
    TT_ERR_UNIT,          /* unknown unit, or a unit of the wrong kind */
    TT_ERR_UNKNOWN_KEY,   /* no parameter of that name */
    TT_ERR_ACCURACY,      /* integral did not reach the tolerance (result kept, error reported) */
    TT_ERR_NO_MEMORY,
    TT_ERR_IO,            /* reading or writing a file failed (errno kept by caller) */
    TT_ERR_FORMAT,        /* malformed file */
    TT_ERR_UNSUPPORTED,   /* option not available (e.g. Crosheck's unrecovered law) */
    TT_ERR_NO_SOLUTION,   /* an equation system has no (steady-turn) solution */
    TT_ERR_CONFLICT,      /* a file changed on disk since it was read: not overwritten */
    TT_ERR_BUDGET,        /* the solve's work budget was spent first (budget.h) */
    TT_ERR_CANCELLED,     /* the front end's cancel callback stopped the solve */
    TT_STATUS_COUNT
} tt_status;

/* A static English description of a status code; never NULL. */
const char *tt_strerror(tt_status status);

/* The message that goes with a status: printf into err (errlen bytes,
 * always terminated); nothing when err is NULL or errlen 0. The one
 * helper every fallible function writes its err with. */
void tt_errorf(char *err, size_t errlen, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* GSL's default error handler aborts the process. This switches it off
 * (GSL then returns its error codes, which the core turns into tt_status).
 * The handler is GSL's process-wide setting, not state of the core; every
 * core entry that calls GSL calls this first, so a front end need not. */
void tt_status_guard_gsl(void);

#endif
