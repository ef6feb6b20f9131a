/* commands.h — the ':' command line: a table of commands (also used by
 * the help screen), their execution against the app state, and readline
 * completion of command names, parameter keys, choice words, preset
 * names and file paths. */
#ifndef TT_COMMANDS_H
#define TT_COMMANDS_H

#include <stddef.h>

typedef struct {
    const char *name;     /* "set" */
    const char *usage;    /* "set KEY=VALUE" */
    const char *help;     /* one line */
} commands_entry;

const commands_entry *commands_table(size_t *count);

#include "appstate.h"

/* Run one command line (without the leading ':'). Messages go to the
 * status line; errors name the command, the argument and what is allowed. */
void commands_execute(app_state *a, const char *line);

/* readline completer for the command line; needs the app for preset names. */
void commands_set_app(app_state *a);
char **commands_complete(const char *text, int start, int end);
/* readline completer for editing one field: its choice words. */
void commands_set_edit_param(const tt_param *p);
char **commands_complete_value(const char *text, int start, int end);

#endif
