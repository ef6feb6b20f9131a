/* textfile.h — read a whole (small) text file, bounded, for the parsers
 * of preset files and field-check CSV. */
#ifndef TT_TEXTFILE_H
#define TT_TEXTFILE_H

#include <stddef.h>
#include "status.h"

/* Reads the regular file at path (at most max bytes) into a malloc'ed,
 * NUL-terminated buffer; *len excludes the NUL. Errors: TT_ERR_IO (cannot
 * open, not a regular file, read error), TT_ERR_FORMAT (larger than max),
 * TT_ERR_NO_MEMORY; err then says "path: why". */
tt_status tt_textfile_read(const char *path, size_t max, char **data, size_t *len,
                            char *err, size_t errlen);

/* Whether s[0..n) is text a file of ours may hold: valid UTF-8 (no
 * overlong forms, surrogates or code points past U+10FFFF) and no control
 * character but the tab (C0, DEL and C1 would reach a terminal as escape
 * sequences). Returns n when it is, else the offset of the first bad byte,
 * with *why (may be NULL) "invalid UTF-8" or "control character". */
size_t tt_text_check(const char *s, size_t n, const char **why);

#endif
