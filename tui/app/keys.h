/* keys.h — the ONE table of key bindings of the main screen. Dispatch
 * (keys_lookup), the help screen and the key bar are all generated from
 * it, so documentation cannot drift from behaviour. */
#ifndef TT_KEYS_H
#define TT_KEYS_H

#include <stddef.h>

typedef enum {
    KEY_ACT_NONE,
    KEY_ACT_PREV_FIELD,
    KEY_ACT_NEXT_FIELD,
    KEY_ACT_STEP_UP,
    KEY_ACT_STEP_DOWN,
    KEY_ACT_COARSE_UP,
    KEY_ACT_COARSE_DOWN,
    KEY_ACT_EDIT,
    KEY_ACT_RESET_FIELD,
    KEY_ACT_PLOT_NEXT,
    KEY_ACT_PLOT_PREV,
    KEY_ACT_COMMAND,
    KEY_ACT_HELP,
    KEY_ACT_SAVE,
    KEY_ACT_LOAD,
    KEY_ACT_MODE,
    KEY_ACT_REDRAW,
    KEY_ACT_QUIT,
    KEY_ACT_INTERRUPT,   /* Ctrl-C: a quit request that asks about unsaved changes */
    KEY_ACT_COUNT
} key_action;

typedef struct {
    int key;              /* curses key code or character */
    const char *name;     /* as shown in help: "Up", "k", "F2", "Ctrl-S" */
    key_action action;
    const char *bar;      /* label in the key bar ("Save"), NULL if not shown there */
} key_binding;

/* All bindings, in help order (grouped by action). */
const key_binding *keys_table(size_t *count);
/* The action bound to a key, KEY_ACT_NONE if none. */
key_action keys_lookup(int key);
/* One-line description of an action for the help screen. */
const char *keys_action_help(key_action action);
/* "Up, k, Shift-Tab": every key bound to the action, comma separated. */
void keys_names_for(key_action action, char *buf, size_t len);

#endif
