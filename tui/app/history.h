/* history.h — undo and redo of the scenario being edited: every accepted
 * change (a field, :set, a mode, a reset, a load) is a step that holds
 * the scenario before and after it; a load also holds which preset was
 * open before and after (the name, file and the values '*' compares
 * with), so undoing it reopens the old one. The last HISTORY_MAX steps
 * are kept; a new change drops the steps that were undone. No curses. */
#ifndef TT_HISTORY_H
#define TT_HISTORY_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include "outfile.h"
#include "preset.h"
#include "scenario.h"

#define HISTORY_MAX 200

/* What is open: the scenario and the preset it is compared with. */
typedef struct {
    tt_scenario cur, ref;
    char preset_name[TT_PRESET_NAME_MAX];
    char preset_path[PATH_MAX];
    tt_file_stamp preset_stamp;   /* the file as it was read: a save still notices a newer edit */
    bool preset_shipped, preset_shadows;
    tt_preset_meta meta;
    tt_spread_set ref_spreads;    /* the spreads '*' compares with, as ref the values */
} history_doc;

typedef struct {
    tt_scenario before, after;
    history_doc *doc_before, *doc_after;   /* a load (malloc'ed, owned by the history); NULL for an edit */
    char what[160];                        /* "load of paddy-38-pivot"; "" for an edit: its values say */
} history_step;

typedef struct {
    history_step step[HISTORY_MAX];   /* a ring: step[(first + i) % HISTORY_MAX], i < count */
    size_t first, count;
    size_t done;                      /* steps applied: done can be undone, count - done redone */
} history_list;

void history_init(history_list *h);
void history_free(history_list *h);

/* Record a step (the history takes its docs, also when it returns false).
 * Drops what was undone, and the oldest step when full. */
void history_push(history_list *h, const history_step *s);

/* The step to undo (its `before` is to be restored) and the history moved
 * back over it; NULL when there is none. The step stays the history's. */
const history_step *history_undo(history_list *h);
/* The step to redo (its `after` is to be restored); NULL when none. */
const history_step *history_redo(history_list *h);

size_t history_can_undo(const history_list *h);
size_t history_can_redo(const history_list *h);

/* What changed from one scenario to the other, for the status line:
 * "soil.cohesion 5 kPa → 4.14 kPa", "turn.mode brake → pivot and
 * turn.slip_outer 0.45 → 0.3", "7 values (vehicle.mass, soil.cohesion, …)". */
void history_describe(const tt_scenario *from, const tt_scenario *to, char *buf, size_t len);
/* The one parameter that differs, or NULL (none or several). */
const tt_param *history_single_change(const tt_scenario *from, const tt_scenario *to);

#endif
