/* textout.h — text for a person's terminal, made safe to show.
 *
 * Batch messages and the table carry text from outside the program: file
 * names, --set values, preset names. An escape sequence in any of them
 * would retitle or clear the terminal. textout wraps a stream so that what
 * goes through it is shown, not obeyed: control characters other than
 * newline, tab and carriage return become visible escapes (\x1b), bytes
 * that are not UTF-8 become \xNN, and, for a terminal whose locale is not
 * UTF-8, every other glyph is written in its ASCII spelling (textw.h). */
#ifndef TT_TEXTOUT_H
#define TT_TEXTOUT_H

#include <stdbool.h>
#include <stdio.h>

/* A stream writing into `under` as above (ascii: transliterate non-ASCII
 * glyphs too). fclose flushes it and leaves `under` open. NULL when out of
 * memory: write to `under` then. */
FILE *textout_open(FILE *under, bool ascii);

/* Whether the locale's character set (LC_CTYPE, as the environment sets
 * it) is UTF-8: text for the terminal may then keep its glyphs. */
bool textout_locale_utf8(void);

#endif
