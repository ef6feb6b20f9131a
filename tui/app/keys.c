/* keys.c — the key binding table. */
#include "keys.h"

#include <curses.h>
#include <string.h>

#define CTRL(c) ((c) & 0x1f)

static const keys_binding keys_bindings[] = {
    { KEY_UP,        "Up",        KEYS_ACT_PREV_FIELD,  NULL },
    { 'k',           "k",         KEYS_ACT_PREV_FIELD,  NULL },
    { KEY_BTAB,      "Shift-Tab", KEYS_ACT_PREV_FIELD,  NULL },
    { KEY_DOWN,      "Down",      KEYS_ACT_NEXT_FIELD,  NULL },
    { 'j',           "j",         KEYS_ACT_NEXT_FIELD,  NULL },
    { '\t',          "Tab",       KEYS_ACT_NEXT_FIELD,  NULL },
    { '+',           "+",         KEYS_ACT_STEP_UP,     NULL },
    { '=',           "=",         KEYS_ACT_STEP_UP,     NULL },
    { KEY_RIGHT,     "Right",     KEYS_ACT_STEP_UP,     NULL },
    { '-',           "-",         KEYS_ACT_STEP_DOWN,   NULL },
    { KEY_LEFT,      "Left",      KEYS_ACT_STEP_DOWN,   NULL },
    { '>',           ">",         KEYS_ACT_COARSE_UP,   NULL },
    { '<',           "<",         KEYS_ACT_COARSE_DOWN, NULL },
    { '\r',          "Enter",     KEYS_ACT_EDIT,        NULL },
    { '\n',          "Enter",     KEYS_ACT_EDIT,        NULL },
    { KEY_ENTER,     "Enter",     KEYS_ACT_EDIT,        NULL },
    { 'e',           "e",         KEYS_ACT_EDIT,        NULL },
    { 'U',           "U",         KEYS_ACT_RESET_FIELD, NULL },
    { 'p',           "p",         KEYS_ACT_PLOT_NEXT,   NULL },
    { KEY_F(4),      "F4",        KEYS_ACT_PLOT_NEXT,   "Plot" },
    { 'P',           "P",         KEYS_ACT_PLOT_PREV,   NULL },
    { 'z',           "z",         KEYS_ACT_FULL_PLOT,   NULL },
    { ':',           ":",         KEYS_ACT_COMMAND,     NULL },
    { KEY_F(1),      "F1",        KEYS_ACT_HELP,        "Help" },
    { '?',           "?",         KEYS_ACT_HELP,        NULL },
    { KEY_F(2),      "F2",        KEYS_ACT_SAVE,        "Save" },
    { CTRL('s'),     "Ctrl-S",    KEYS_ACT_SAVE,        NULL },
    { KEY_F(3),      "F3",        KEYS_ACT_LOAD,        "Load" },
    { KEY_F(5),      "F5",        KEYS_ACT_MODE,        "Mode" },
    { 'm',           "m",         KEYS_ACT_MODE,        NULL },
    { 'u',           "u",         KEYS_ACT_UNDO,        NULL },
    { CTRL('r'),     "Ctrl-R",    KEYS_ACT_REDO,        NULL },
    { 'b',           "b",         KEYS_ACT_BASELINE,    NULL },
    { 'x',           "x",         KEYS_ACT_EXPLAIN,     NULL },
    { 'M',           "M",         KEYS_ACT_MESSAGES,    NULL },
    { CTRL('l'),     "Ctrl-L",    KEYS_ACT_REDRAW,      NULL },
    { KEY_F(10),     "F10",       KEYS_ACT_QUIT,        "Quit" },
    { 'q',           "q",         KEYS_ACT_QUIT,        NULL },
    { CTRL('c'),     "Ctrl-C",    KEYS_ACT_INTERRUPT,   NULL },
};

static const char *const keys_help_text[KEYS_ACT_COUNT] = {
    [KEYS_ACT_NONE]        = "",
    [KEYS_ACT_PREV_FIELD]  = "previous field",
    [KEYS_ACT_NEXT_FIELD]  = "next field",
    [KEYS_ACT_STEP_UP]     = "increase by the field's step (choices: next one)",
    [KEYS_ACT_STEP_DOWN]   = "decrease by the field's step (choices: previous)",
    [KEYS_ACT_COARSE_UP]   = "increase by the coarse step",
    [KEYS_ACT_COARSE_DOWN] = "decrease by the coarse step",
    [KEYS_ACT_EDIT]        = "edit the value; units allowed (4.14 kPa, 13 deg)",
    [KEYS_ACT_RESET_FIELD] = "the selected field back to the loaded preset's value",
    [KEYS_ACT_PLOT_NEXT]   = "next plot (slip, sinkage, torque, top view of τ, of p)",
    [KEYS_ACT_PLOT_PREV]   = "previous plot",
    [KEYS_ACT_FULL_PLOT]   = "plot in the whole window and back (projector view; other keys still work)",
    [KEYS_ACT_COMMAND]     = "command line; Tab completes (commands below)",
    [KEYS_ACT_HELP]        = "this help: keys, commands, model summary",
    [KEYS_ACT_SAVE]        = "save the preset (asks for a name if it has none)",
    [KEYS_ACT_LOAD]        = "load a preset from a list (yours and shipped)",
    [KEYS_ACT_MODE]        = "next turning mode (brake, pivot, general, straight)",
    [KEYS_ACT_UNDO]        = "undo the last change (field, :set, mode, reset, load)",
    [KEYS_ACT_REDO]        = "redo what u undid",
    [KEYS_ACT_BASELINE]    = "pin these results as the baseline (then: change in %)",
    [KEYS_ACT_EXPLAIN]     = "explain a result step by step (n/N: next result)",
    [KEYS_ACT_MESSAGES]    = "the recent status messages in full",
    [KEYS_ACT_REDRAW]      = "redraw the screen",
    [KEYS_ACT_QUIT]        = "quit (asks when there are unsaved changes)",
    [KEYS_ACT_INTERRUPT]   = "quit request; asks before dropping unsaved changes",
};

const keys_binding *keys_table(size_t *count)
{
    *count = sizeof keys_bindings / sizeof keys_bindings[0];
    return keys_bindings;
}

keys_action keys_lookup(int key)
{
    for (size_t i = 0; i < sizeof keys_bindings / sizeof keys_bindings[0]; i++)
        if (keys_bindings[i].key == key) return keys_bindings[i].action;
    return KEYS_ACT_NONE;
}

const char *keys_action_help(keys_action action)
{
    if ((int)action < 0 || action >= KEYS_ACT_COUNT) return "";
    return keys_help_text[action];
}

void keys_names_for(keys_action action, char *buf, size_t len)
{
    if (len == 0) return;
    buf[0] = '\0';
    size_t used = 0;
    for (size_t i = 0; i < sizeof keys_bindings / sizeof keys_bindings[0]; i++) {
        const keys_binding *b = &keys_bindings[i];
        if (b->action != action) continue;
        /* Enter has three codes (CR, LF, KEY_ENTER): name it once */
        bool dup = false;
        for (size_t j = 0; j < i; j++)
            if (keys_bindings[j].action == action && strcmp(keys_bindings[j].name, b->name) == 0)
                dup = true;
        if (dup) continue;
        size_t n = strlen(b->name);
        size_t sep = used ? 2 : 0;
        if (used + sep + n + 1 > len) break;
        if (sep) { memcpy(buf + used, ", ", 2); used += 2; }
        memcpy(buf + used, b->name, n);
        used += n;
        buf[used] = '\0';
    }
}
