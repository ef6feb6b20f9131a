/* status.c — descriptions of tt_status codes and their messages, and
 * GSL kept from aborting. */
#include "status.h"

#include <gsl/gsl_errno.h>
#include <stdarg.h>
#include <stdio.h>

#include <gsl/gsl_errno.h>

void tt_errorf(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || !errlen)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

const char *tt_strerror(tt_status status)
{
    switch (status) {
    case TT_OK:              return "success";
    case TT_ERR_INVALID:     return "invalid scenario";
    case TT_ERR_RANGE:       return "value out of range";
    case TT_ERR_PARSE:       return "not a number";
    case TT_ERR_UNIT:        return "unknown or unsuitable unit";
    case TT_ERR_UNKNOWN_KEY: return "unknown parameter";
    case TT_ERR_ACCURACY:    return "requested accuracy not reached";
    case TT_ERR_NO_MEMORY:   return "out of memory";
    case TT_ERR_IO:          return "input/output error";
    case TT_ERR_FORMAT:      return "malformed file";
    case TT_ERR_UNSUPPORTED: return "not supported";
    case TT_ERR_NO_SOLUTION: return "no solution";
    case TT_ERR_CONFLICT:    return "the file changed on disk since it was read";
    case TT_ERR_BUDGET:      return "work budget spent before an answer was found";
    case TT_ERR_CANCELLED:   return "cancelled";
    case TT_STATUS_COUNT:    break;
    }
    return "unknown status";
}

void tt_status_guard_gsl(void)
{
    gsl_set_error_handler_off();
}
