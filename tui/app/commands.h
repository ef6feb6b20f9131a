/* commands.h — the ':' command line: a table of commands (also used by
 * the help screen), their execution against the app state, and readline
 * completion of command names, parameter keys, choice words, preset
 * names and file paths. */
#ifndef TT_COMMANDS_H
#define TT_COMMANDS_H

#include <stdbool.h>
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
/* What completes at `start` of a command line (pure, testable): the
 * candidate words (all of them; readline filters by the typed prefix),
 * the character to append after a unique match ('=' after a :set key,
 * '\0' none, COMPL_APPEND_SMART), or file names. */
#define COMPL_APPEND_SMART (-1)   /* blank after a word, nothing after "NAME=" */
typedef enum { COMPL_WORDS, COMPL_WORDS_OR_FILES, COMPL_FILES } commands_completion;
commands_completion commands_candidates(const char *line, int start, const char **out, size_t max,
                                        size_t *count, int *append);
/* When a :set value is a bare number for a parameter shown in a non-SI
 * unit: the note for the status line ("4.14 Pa (no unit given: read as
 * SI; type 4.14kPa for kilopascal)"). False when no note is needed. */
bool commands_bare_number_note(const tt_param *p, const char *value, char *buf, size_t len);
/* Wrap the prose lines of a report at width columns (table rows, with
 * runs of blanks inside, stay whole). malloc'ed; NULL when out of memory. */
char *commands_wrap_prose(const char *text, int width, size_t *len);
/* readline completer for editing one field: its choice words. */
void commands_set_edit_param(const tt_param *p);
char **commands_complete_value(const char *text, int start, int end);

#endif
