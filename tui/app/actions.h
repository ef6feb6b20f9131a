/* actions.h — what a key or a ':' command does to the calculator's
 * state: set a value, step it, load, save, ask before quitting, open the
 * line editor. Each returns what changed (state.h app_reaction) and leaves
 * recomputing and painting to the main loop; messages go to the status
 * line. No curses, no readline. */
#ifndef TT_ACTIONS_H
#define TT_ACTIONS_H

#include <stdbool.h>
#include <stddef.h>
#include "state.h"

/* Set a parameter from text (units allowed). Refuses an invalid value or
 * one that makes the scenario invalid (keeps the old one, says why);
 * APP_REACT_RECOMPUTE when accepted. */
app_reaction actions_assign(app_state *a, const tt_param *p, const char *text);
/* Say on the status line that p was set: "soil.cohesion = 5 kPa" (shown:
 * the value as to be shown, NULL = its current value), and when p does not
 * act here, that and why: such an input is accepted, and the user told so. */
void actions_say_value(app_state *a, const tt_param *p, const char *shown);
/* Set a numeric value already in SI (the step keys, reset) and say so. */
app_reaction actions_set_value(app_state *a, const tt_param *p, double value);
/* +/- and </>: the selected number steps (clamped to a closed bound),
 * a choice cycles. */
app_reaction actions_step(app_state *a, int dir, bool coarse);
/* The selected field back to the loaded preset's value. */
app_reaction actions_reset_field(app_state *a);
/* Every value back to the loaded preset's. */
app_reaction actions_reset_all(app_state *a);
/* The next (dir 1) or previous (-1) plot view, or a given one. */
app_reaction actions_plot_step(app_state *a, int dir);
app_reaction actions_plot_show(app_state *a, app_view view);
/* ":plot [KIND] [Z0=...] [sigma=A:B]" (figure.h figure_spec_parse): show
 * the plot and take the user's sinkages and ranges; says what it drew and
 * what does not act on this plot. */
app_reaction actions_plot_spec(app_state *a, const char *words);
/* 'z': the plot in the whole window (every row but the status line), or back. */
app_reaction actions_full_plot(app_state *a);

/* The name that loads the built-in scenario (the title calls it so). */
#define APP_DEFAULT_PRESET TT_PRESET_DEFAULT

/* Load a preset by name or path into the state, without a message or a
 * recompute (also before the screen starts). A status other than TT_OK
 * with err when it cannot (TT_ERR_IO: not found or unreadable); nothing
 * changes then. err may hold a note on success (the keys
 * that took the built-in default), else "". */
tt_status actions_load_into(app_state *a, const char *name_or_path, char *err, size_t errlen);
/* Load and say so; on error nothing changes. */
app_reaction actions_load(app_state *a, const char *name_or_path);
/* The same, but asks first when there are unsaved changes. */
app_reaction actions_request_load(app_state *a, const char *name_or_path);
/* A key pressed while a question is asked (APP_MODE_ASK): one of its
 * answers, or Esc / Ctrl-C for the one that loses nothing; any other key
 * keeps asking. */
app_reaction actions_answer(app_state *a, int key);
/* Open the preset list. */
app_reaction actions_open_load_list(app_state *a);
/* Save to the current file, or ask for a name when there is none. */
app_reaction actions_save(app_state *a);
/* Save under a name (user preset folder) or a path. */
app_reaction actions_save_as(app_state *a, const char *name_or_path);
/* The entered runs changed (added, saved, forgotten): keep the unsaved
 * ones in the journal (a->runs_journal), or remove it when none are. */
void actions_runs_changed(app_state *a);
/* At start: set up this session's journal and take back the runs that
 * earlier sessions left in theirs (ended by a signal, a closed terminal or
 * a crash before the runs were saved), and say where a scenario that such
 * a session could not save was kept. Messages on the status line. */
void actions_recover(app_state *a);
/* The session ends on SIGTERM or SIGHUP (no question can be asked):
 * unsaved changes of the scenario are written to the state folder's
 * recovered.ini. Returns the path written ("" when there was nothing to
 * keep) for a message after the terminal is restored. */
const char *actions_keep_on_signal(app_state *a, char *path, size_t len);
/* Write the entered runs (E6) as field-check CSV to path; asks before
 * replacing a file unless replace. */
app_reaction actions_save_runs(app_state *a, const char *path, bool replace);
/* Quit, asking first when there are unsaved changes or unsaved runs. */
app_reaction actions_request_quit(app_state *a);

/* Start editing the selected field (APP_REACT_LINE). */
app_reaction actions_begin_edit(app_state *a);
/* The edited text was accepted: assign it (a bare number is in the unit shown). */
app_reaction actions_finish_edit(app_state *a, const char *line);
/* The ':' command line (APP_REACT_LINE). */
app_reaction actions_begin_command(app_state *a);

/* Undo the last change of the scenario (a field, :set, a mode, a reset,
 * a load: then the preset open before), redo what was undone; the status
 * line names what ("undid soil.cohesion 5 kPa → 4.14 kPa"). */
app_reaction actions_undo(app_state *a);
app_reaction actions_redo(app_state *a);

/* Pin the current results as the baseline the results panel compares
 * with; pin a preset's results instead (nothing changes when it cannot
 * be loaded or has no results); clear it. */
app_reaction actions_baseline_pin(app_state *a);
app_reaction actions_baseline_preset(app_state *a, const char *name_or_path);
app_reaction actions_baseline_off(app_state *a);

/* Open the explain page of a result (NULL or "": the last one), step to
 * the next (dir 1) or previous (-1) result, close it. */
app_reaction actions_explain(app_state *a, const char *name);
app_reaction actions_explain_step(app_state *a, int dir);
app_reaction actions_explain_close(app_state *a);

#endif
