/* exits.c — core status to exit status (exits.h). */
#include "exits.h"

#include <sysexits.h>

int exits_of_status(tt_status st, exits_while w)
{
    switch (st) {
    case TT_OK:              return 0;
    case TT_ERR_IO:
    case TT_ERR_CONFLICT:    return w == EXITS_READING ? EX_NOINPUT : EX_CANTCREAT;
    case TT_ERR_NO_MEMORY:   return EX_OSERR;
    case TT_ERR_UNSUPPORTED: return EX_UNAVAILABLE;
    case TT_ERR_CANCELLED:   return 128 + 2;   /* SIGINT */
    case TT_ERR_INVALID:
    case TT_ERR_RANGE:
    case TT_ERR_PARSE:
    case TT_ERR_UNIT:
    case TT_ERR_UNKNOWN_KEY:
    case TT_ERR_FORMAT:
    case TT_ERR_NO_SOLUTION:
    case TT_ERR_BUDGET:
    case TT_ERR_ACCURACY:    return EX_DATAERR;
    case TT_STATUS_COUNT:    break;
    }
    return EX_SOFTWARE;
}
