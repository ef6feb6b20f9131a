/* keys.h — the ONE table of key bindings of the main screen. Dispatch
 * (keys_lookup), the help screen and the key bar are all generated from
 * it, so documentation cannot drift from behaviour. */
#ifndef TT_KEYS_H
#define TT_KEYS_H

#include <stddef.h>

typedef enum {
    KEYS_ACT_NONE,
    KEYS_ACT_PREV_FIELD,
    KEYS_ACT_NEXT_FIELD,
    KEYS_ACT_STEP_UP,
    KEYS_ACT_STEP_DOWN,
    KEYS_ACT_COARSE_UP,
    KEYS_ACT_COARSE_DOWN,
    KEYS_ACT_EDIT,
    KEYS_ACT_RESET_FIELD,
    KEYS_ACT_PLOT_NEXT,
    KEYS_ACT_PLOT_PREV,
    KEYS_ACT_FULL_PLOT,   /* z: the plot fills the window (projector view) */
    KEYS_ACT_COMMAND,
    KEYS_ACT_HELP,
    KEYS_ACT_SAVE,
    KEYS_ACT_LOAD,
    KEYS_ACT_MODE,
    KEYS_ACT_UNDO,        /* what-if and teaching: undo, redo, baseline, explain, messages */
    KEYS_ACT_REDO,
    KEYS_ACT_BASELINE,
    KEYS_ACT_EXPLAIN,
    KEYS_ACT_MESSAGES,
    KEYS_ACT_REDRAW,
    KEYS_ACT_QUIT,
    KEYS_ACT_INTERRUPT,   /* Ctrl-C: a quit request that asks about unsaved changes */
    KEYS_ACT_COUNT
} keys_action;

typedef struct {
    int key;              /* curses key code or character */
    const char *name;     /* as shown in help: "Up", "k", "F2", "Ctrl-S" */
    keys_action action;
    const char *bar;      /* label in the key bar ("Save"), NULL if not shown there */
} keys_binding;

/* All bindings, in help order (grouped by action). */
const keys_binding *keys_table(size_t *count);
/* The action bound to a key, KEYS_ACT_NONE if none. */
keys_action keys_lookup(int key);
/* One-line description of an action for the help screen. */
const char *keys_action_help(keys_action action);
/* "Up, k, Shift-Tab": every key bound to the action, comma separated. */
void keys_names_for(keys_action action, char *buf, size_t len);

#endif
