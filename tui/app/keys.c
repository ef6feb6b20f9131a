/* keys.c — the key binding table. */
#include "keys.h"

#include <curses.h>
#include <string.h>

#define CTRL(c) ((c) & 0x1f)

static const key_binding keys_bindings[] = {
    { KEY_UP,        "Up",        KEY_ACT_PREV_FIELD,  NULL },
    { 'k',           "k",         KEY_ACT_PREV_FIELD,  NULL },
    { KEY_BTAB,      "Shift-Tab", KEY_ACT_PREV_FIELD,  NULL },
    { KEY_DOWN,      "Down",      KEY_ACT_NEXT_FIELD,  NULL },
    { 'j',           "j",         KEY_ACT_NEXT_FIELD,  NULL },
    { '\t',          "Tab",       KEY_ACT_NEXT_FIELD,  NULL },
    { '+',           "+",         KEY_ACT_STEP_UP,     NULL },
    { '=',           "=",         KEY_ACT_STEP_UP,     NULL },
    { KEY_RIGHT,     "Right",     KEY_ACT_STEP_UP,     NULL },
    { '-',           "-",         KEY_ACT_STEP_DOWN,   NULL },
    { KEY_LEFT,      "Left",      KEY_ACT_STEP_DOWN,   NULL },
    { '>',           ">",         KEY_ACT_COARSE_UP,   NULL },
    { '<',           "<",         KEY_ACT_COARSE_DOWN, NULL },
    { '\r',          "Enter",     KEY_ACT_EDIT,        NULL },
    { '\n',          "Enter",     KEY_ACT_EDIT,        NULL },
    { KEY_ENTER,     "Enter",     KEY_ACT_EDIT,        NULL },
    { 'e',           "e",         KEY_ACT_EDIT,        NULL },
    { 'u',           "u",         KEY_ACT_RESET_FIELD, NULL },
    { 'p',           "p",         KEY_ACT_PLOT_NEXT,   NULL },
    { KEY_F(4),      "F4",        KEY_ACT_PLOT_NEXT,   "Plot" },
    { 'P',           "P",         KEY_ACT_PLOT_PREV,   NULL },
    { ':',           ":",         KEY_ACT_COMMAND,     NULL },
    { KEY_F(1),      "F1",        KEY_ACT_HELP,        "Help" },
    { '?',           "?",         KEY_ACT_HELP,        NULL },
    { KEY_F(2),      "F2",        KEY_ACT_SAVE,        "Save" },
    { CTRL('s'),     "Ctrl-S",    KEY_ACT_SAVE,        NULL },
    { KEY_F(3),      "F3",        KEY_ACT_LOAD,        "Load" },
    { KEY_F(5),      "F5",        KEY_ACT_MODE,        "Mode" },
    { 'm',           "m",         KEY_ACT_MODE,        NULL },
    { CTRL('l'),     "Ctrl-L",    KEY_ACT_REDRAW,      NULL },
    { KEY_F(10),     "F10",       KEY_ACT_QUIT,        "Quit" },
    { 'q',           "q",         KEY_ACT_QUIT,        NULL },
    { CTRL('c'),     "Ctrl-C",    KEY_ACT_INTERRUPT,   NULL },
};

static const char *const keys_help_text[KEY_ACT_COUNT] = {
    [KEY_ACT_NONE]        = "",
    [KEY_ACT_PREV_FIELD]  = "previous field",
    [KEY_ACT_NEXT_FIELD]  = "next field",
    [KEY_ACT_STEP_UP]     = "increase by the field's step (choices: next one)",
    [KEY_ACT_STEP_DOWN]   = "decrease by the field's step (choices: previous)",
    [KEY_ACT_COARSE_UP]   = "increase by the coarse step",
    [KEY_ACT_COARSE_DOWN] = "decrease by the coarse step",
    [KEY_ACT_EDIT]        = "edit the value; units allowed (4.14 kPa, 13 deg)",
    [KEY_ACT_RESET_FIELD] = "undo: back to the loaded preset's value",
    [KEY_ACT_PLOT_NEXT]   = "next plot (slip, sinkage, torque, top view)",
    [KEY_ACT_PLOT_PREV]   = "previous plot",
    [KEY_ACT_COMMAND]     = "command line; Tab completes (commands below)",
    [KEY_ACT_HELP]        = "this help: keys, commands, model summary",
    [KEY_ACT_SAVE]        = "save the preset (asks for a name if it has none)",
    [KEY_ACT_LOAD]        = "load a preset from a list (yours and shipped)",
    [KEY_ACT_MODE]        = "next turning mode (brake, pivot, general, straight)",
    [KEY_ACT_REDRAW]      = "redraw the screen",
    [KEY_ACT_QUIT]        = "quit (asks when there are unsaved changes)",
    [KEY_ACT_INTERRUPT]   = "quit request; asks before dropping unsaved changes",
};

const key_binding *keys_table(size_t *count)
{
    *count = sizeof keys_bindings / sizeof keys_bindings[0];
    return keys_bindings;
}

key_action keys_lookup(int key)
{
    for (size_t i = 0; i < sizeof keys_bindings / sizeof keys_bindings[0]; i++)
        if (keys_bindings[i].key == key) return keys_bindings[i].action;
    return KEY_ACT_NONE;
}

const char *keys_action_help(key_action action)
{
    if ((int)action < 0 || action >= KEY_ACT_COUNT) return "";
    return keys_help_text[action];
}

void keys_names_for(key_action action, char *buf, size_t len)
{
    if (len == 0) return;
    buf[0] = '\0';
    size_t used = 0;
    for (size_t i = 0; i < sizeof keys_bindings / sizeof keys_bindings[0]; i++) {
        const key_binding *b = &keys_bindings[i];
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
