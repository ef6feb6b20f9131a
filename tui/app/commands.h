/* commands.h — the ':' command line: one table of commands, each entry
 * with its name, usage, help line and function (as tmux's cmd_entry), so
 * dispatch, completion and the help screen read the same rows; and the
 * completion words of command names, parameter keys, choice words and
 * preset names. A command changes the state through actions.h and returns
 * what changed. No curses, no readline. */
#ifndef TT_COMMANDS_H
#define TT_COMMANDS_H

#include <stdbool.h>
#include <stddef.h>
#include "complete.h"
#include "state.h"

typedef struct {
    const char *name;     /* "set" */
    const char *usage;    /* "set KEY=VALUE" */
    const char *help;     /* one line */
    app_reaction (*exec)(app_state *a, char *args);   /* args: the rest of the line, trimmed */
} commands_entry;

/* Every row, in help order; a command with several usages has several
 * consecutive rows of the same name. */
const commands_entry *commands_table(size_t *count);

/* Run one command line (without the leading ':'). Messages go to the
 * status line; errors name the command, the argument and what is allowed.
 * Unique prefixes and the vi aliases :q, :q!, :w, :e work too. */
app_reaction commands_execute(app_state *a, const char *line);

/* complete_fn of the command line; ctx: the const app_state * whose
 * preset list :load completes (may be NULL). */
complete_kind commands_candidates(const void *ctx, const char *line, int start, const char **out,
                                  size_t max, size_t *count, int *append);
/* complete_fn of editing one field; ctx: its const tt_param *. */
complete_kind commands_value_candidates(const void *ctx, const char *line, int start, const char **out,
                                        size_t max, size_t *count, int *append);

/* When a :set value is a bare number for a parameter shown in a non-SI
 * unit: the note for the status line ("4.14 Pa (no unit given: read as
 * SI; type 4.14kPa for kilopascal)"). False when no note is needed. */
bool commands_bare_number_note(const tt_param *p, const char *value, char *buf, size_t len);

#endif
