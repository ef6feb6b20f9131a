/* help.h — the text of the help screen: every key (generated from the
 * key table in keys.c), the ':' commands (from the command table it is
 * given) and a one-page summary of the model, saying what is the paper's
 * and what is an extension. Pure text, no curses. */
#ifndef TT_HELP_H
#define TT_HELP_H

#include <stdbool.h>
#include <stddef.h>
#include "commands.h"

#define HELP_MAX_LINES 400
#define HELP_LINE_LEN 320

typedef struct {
    char line[HELP_MAX_LINES][HELP_LINE_LEN];
    unsigned char heading[HELP_MAX_LINES];   /* 1 = a heading line */
    unsigned char hang[HELP_MAX_LINES];      /* the column a wrapped line goes on at */
    size_t n;
} help_text;

/* Build the text; cmds: the command table (commands_table). */
void help_build(help_text *h, const commands_entry *cmds, size_t ncmds);

/* in as shown (textw_render: ASCII unless utf8) wrapped at width columns
 * into out: a line too long breaks at a blank and goes on at its hang
 * column (a key's or command's description under the description), so
 * nothing is cut. */
void help_wrap(const help_text *in, int width, bool utf8, help_text *out);

#endif
