/* complete.h — what the line editor completes: the interface between
 * the ':' command table (commands.c knows the words) and readline
 * (cmdline.c shows them). No curses, no readline. */
#ifndef TT_COMPLETE_H
#define TT_COMPLETE_H

#include <stddef.h>

typedef enum {
    COMPLETE_WORDS,           /* only the candidate words */
    COMPLETE_WORDS_OR_FILES,  /* the words; file names when none matches */
    COMPLETE_FILES            /* file names */
} complete_kind;

/* The character to append after a unique match: a character, '\0' for
 * none, or COMPLETE_APPEND_SMART: a blank after a word, nothing after a
 * word ending in '=' ("T_o=" takes its value at once). */
#define COMPLETE_APPEND_SMART (-1)

/* What completes at byte `start` of `line`: up to max candidate words
 * into out (all of them: the line editor filters by the typed prefix),
 * their number in *count and the character to append. ctx is the
 * completer's own (the app state, the field being edited). */
typedef complete_kind (*complete_fn)(const void *ctx, const char *line, int start, const char **out,
                                     size_t max, size_t *count, int *append);

#endif
