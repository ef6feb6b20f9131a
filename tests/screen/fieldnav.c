/* fieldnav.c — find and select a parameter field on the screen (fieldnav.h). */
#include "fieldnav.h"

#include <string.h>

/* The selected field: the parameter row drawn in reverse video (left
 * panel); its label (perhaps cut with an ellipsis) names the parameter. */
const tt_param *scr_selected_param(scr_session *s)
{
    char row[4096];
    for (int r = 1; r < scr_rows(s) - 3; r++) {
        if (!scr_cell_reverse(s, r, 2) || !scr_cell_reverse(s, r, 8))
            continue;
        scr_row(s, r, row, sizeof row);
        /* the label starts at column 1 and ends at "…" or two blanks */
        char *label = row + 1;
        char *end = strstr(label, "…");
        char *gap = strstr(label, "  ");
        if (!end || (gap && gap < end))
            end = gap;
        if (end)
            *end = '\0';
        size_t len = strlen(label);
        while (len > 0 && label[len - 1] == ' ')
            label[--len] = '\0';
        if (len == 0)
            continue;
        size_t n;
        const tt_param *t = tt_param_table(&n);
        const tt_param *prefix = NULL;
        for (size_t i = 0; i < n; i++) {
            if (strcmp(t[i].label, label) == 0)
                return &t[i];
            if (!prefix && strncmp(t[i].label, label, len) == 0)
                prefix = &t[i];
        }
        return prefix;
    }
    return NULL;
}

/* Move the selection (Down key) until the parameter `key` is selected. */
bool scr_goto_field(scr_session *s, const char *key)
{
    double give_up = scr_now_ms() + 3 * SCR_TIMEOUT_MS;
    for (int i = 0; i < 80 && scr_now_ms() < give_up; i++) {
        const tt_param *p = scr_selected_param(s);
        if (p && strcmp(p->key, key) == 0)
            return true;
        scr_cursor(s, SCR_KEY_DOWN);
        /* wait for the selection to move on */
        double end = scr_now_ms() + 2000;
        while (scr_now_ms() < end && scr_selected_param(s) == p)
            scr_pump(s, 20);
    }
    const tt_param *p = scr_selected_param(s);
    return p && strcmp(p->key, key) == 0;
}

