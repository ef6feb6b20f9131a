/* exits.h — the one mapping from a core status to the process exit
 * status (sysexits.h), for the batch front end and the interactive one
 * alike: the same failure ends `trackturn X` and `trackturn --batch X`
 * with the same code. */
#ifndef TT_EXITS_H
#define TT_EXITS_H

#include "status.h"

/* What was being done when the status came: an I/O error reading input
 * is EX_NOINPUT (66), writing output EX_CANTCREAT (73). */
typedef enum { EXITS_READING, EXITS_WRITING } exits_while;

/* 0 for TT_OK; EX_DATAERR (65) for input that is wrong (a bad file,
 * value, unit, an invalid scenario, no steady turn, a spent budget);
 * EX_NOINPUT / EX_CANTCREAT for I/O (and a file changed meanwhile);
 * EX_OSERR for memory; EX_UNAVAILABLE for what is not supported; 130 for
 * a cancelled run (as a shell reports SIGINT); EX_SOFTWARE otherwise. */
int exits_of_status(tt_status st, exits_while w);

#endif
