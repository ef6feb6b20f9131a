/* appstate.h — the state of the interactive calculator, shared by the
 * event loop (app.c), the commands (commands.c) and the screen painters
 * (ui_*.c). Logic changes the state; painters only read it, the way tig
 * and htop keep their views apart from their models. */
#ifndef TT_APPSTATE_H
#define TT_APPSTATE_H

#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include "fields.h"
#include "figure.h"
#include "layout.h"
#include "model.h"
#include "plots.h"
#include "preset.h"
#include "scenario.h"
#include "term.h"
#include "uimeasure.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

typedef enum {
    APP_MODE_NORMAL,    /* moving between fields */
    APP_MODE_EDIT,      /* readline line editing the selected field */
    APP_MODE_COMMAND,   /* ':' command line */
    APP_MODE_SAVEAS,    /* readline line asking for a preset name */
    APP_MODE_HELP,      /* full-screen help */
    APP_MODE_LOAD,      /* preset list */
    APP_MODE_QUIT_ASK,  /* "Unsaved changes. Save before quitting? (y/n/c)" */
    APP_MODE_LOAD_ASK,  /* "Unsaved changes will be lost. Load NAME anyway? (y/n)" */
    APP_MODE_REPORT     /* full-screen text report (field check, E6), scrollable */
} app_mode;

#define APP_MAX_PRESETS 128

typedef struct {
    char name[128];
    char path[PATH_MAX];
    bool shipped;       /* from the installed/shipped directory */
} app_preset_entry;

typedef struct {
    tt_scenario cur;            /* what the user sees and edits */
    tt_scenario ref;            /* the loaded (or last saved) preset: '*' marks differences */
    char preset_name[128];      /* "default" for the built-in scenario */
    char preset_path[PATH_MAX]; /* "" when not from/to a file */
    bool preset_shipped;        /* a shipped file: saving asks for a name */
    tt_preset_meta meta;        /* name, description, source written on save */

    tt_result result;           /* of cur, valid when result_ok */
    bool result_ok;
    bool eval_pending;          /* cur changed, result not yet recomputed (see app_result_now) */
    char result_error[512];     /* why there are no numbers (validation, no solution) */
    unsigned generation;        /* bumped on every accepted change of cur */

    plot_view view;
    figure fig;                 /* cached: rebuilt only when generation or view changes */
    unsigned fig_generation;
    int fig_view;               /* -1 = none */
    size_t fig_points;
    bool fig_ok;

    fields_form form;
    layout lay;
    term_caps caps;
    app_mode mode;
    const tt_param *editing;    /* field of APP_MODE_EDIT */
    char edit_prefill[128];

    char status[512];           /* last message */
    bool status_error;

    /* help screen */
    int help_top;
    /* preset list */
    app_preset_entry presets[APP_MAX_PRESETS];
    size_t npresets, preset_sel, preset_top;

    /* extension E4: why no steady turn exists (from tt_equilibrium_solve) */
    bool no_turn;               /* TT_ERR_NO_SOLUTION: "The vehicle cannot turn here" */
    tt_result paper;            /* predicted mode: the paper's model at the form's slips */
    bool paper_ok;

    /* extension E6: runs entered with :measure, and the last report */
    uimeasure_list measured;
    char *report;               /* malloc'ed text, lines separated by '\n' */
    size_t report_len;
    char report_title[160];
    int report_top, report_left;
    figure fc_fig;              /* predicted against measured with the 1:1 line (E6) */
    bool fc_fig_ok, report_plot; /* report_plot: the report shows fc_fig ('p' toggles) */

    char pending_load[PATH_MAX]; /* preset waiting for APP_MODE_LOAD_ASK's answer */
    bool quit_after_save;       /* a save started from the quit question */
    bool quit;
} app_state;

/* ---- actions shared by keys and commands (app.c) ---- */

/* A message in the status line (error = shown as an error). */
void app_message(app_state *a, bool error, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Set a parameter from text (units allowed). Refuses an invalid value or
 * one that makes the scenario invalid (keeps the old one, says why).
 * Returns true if accepted. */
bool app_assign(app_state *a, const tt_param *p, const char *text);
/* Set a numeric value already in SI (used by the step keys). */
bool app_set_value(app_state *a, const tt_param *p, double value);
/* Recompute the results after cur changed (in predicted mode, while a
 * key is handled, this may be deferred: eval_pending). */
void app_recompute(app_state *a);
/* Bring result up to date now if it is pending; anything reading result
 * during a key calls this first. */
void app_result_now(app_state *a);
/* Load a preset by name or path; on error nothing changes. */
bool app_load(app_state *a, const char *name_or_path);
/* The same, but asks first when there are unsaved changes. */
void app_request_load(app_state *a, const char *name_or_path);
/* Save to the current file, or ask for a name when there is none. */
void app_save(app_state *a);
/* Save under a name (user preset dir) or a path. */
bool app_save_as(app_state *a, const char *name_or_path);
/* Quit, asking first when there are unsaved changes. */
void app_request_quit(app_state *a);
/* Open the preset list. */
void app_open_load_list(app_state *a);
bool app_modified(const app_state *a);
/* Show a text report full screen (takes text, malloc'ed; lines end in '\n'). */
void app_show_report(app_state *a, const char *title, char *text, size_t len);

#endif
