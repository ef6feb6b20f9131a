/* state.h — the state of the interactive calculator and what it shows:
 * the scenario being edited, its results and figure, the mode of the
 * screen. Changed by the actions (actions.c) and the ':' commands
 * (commands.c), read by the painters (ui*.c), owned by the main loop
 * (app.c). No curses, no readline.
 *
 * An action returns an app_reaction mask saying what it changed, and the
 * main loop decides what to recompute and repaint, as htop's actions
 * return an Htop_Reaction: actions never call the loop or the painters. */
#ifndef TT_STATE_H
#define TT_STATE_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include <time.h>
#include "analysis.h"
#include "explain.h"
#include "fields.h"
#include "figure.h"
#include "history.h"
#include "layout.h"
#include "budget.h"
#include "model.h"
#include "paths.h"
#include "preset.h"
#include "scenario.h"
#include "term.h"
#include "measure.h"

typedef enum {
    APP_MODE_NORMAL,    /* moving between fields */
    APP_MODE_EDIT,      /* readline line editing the selected field */
    APP_MODE_COMMAND,   /* ':' command line */
    APP_MODE_SAVEAS,    /* readline line asking for a preset name */
    APP_MODE_HELP,      /* full-screen help */
    APP_MODE_LOAD,      /* preset list */
    APP_MODE_ASK,       /* a question on the status line (a->ask): one key answers */
    APP_MODE_REPORT     /* full-screen text report (field check, E6), scrollable */
} app_mode;

/* What the plot panel shows. */
typedef enum {
    APP_VIEW_SLIP, APP_VIEW_SINKAGE, APP_VIEW_TORQUE,
    APP_VIEW_TOPVIEW,       /* top view: the lateral shear stress over the patches */
    APP_VIEW_PRESSURE,      /* top view: the ground pressure p(x, y) (docs/model.md §12) */
    APP_VIEW_SENSITIVITY,   /* the tornado chart of one result (:sensitivity) */
    APP_VIEW_COUNT
} app_view;

/* The views drawn as a top view of the tracks. */
static inline bool state_view_is_top(app_view view)
{
    return view == APP_VIEW_TOPVIEW || view == APP_VIEW_PRESSURE;
}

/* What an action changed (a mask; 0: only the state the screen shows, so
 * a repaint does). */
typedef enum {
    APP_REACT_NONE = 0,
    APP_REACT_RECOMPUTE = 1 << 0,   /* the scenario changed: results and figure are stale */
    APP_REACT_LINE = 1 << 1,        /* start the line editor that a->line describes */
    APP_REACT_REDRAW_ALL = 1 << 2,  /* repaint every cell of the terminal (Ctrl-L) */
    APP_REACT_QUIT = 1 << 3,        /* leave the main loop */
    APP_REACT_LAYOUT = 1 << 4       /* the panels move (full-window plot): rebuild them */
} app_reaction;

/* The line editor an action asks for (APP_REACT_LINE). */
typedef enum {
    APP_COMPLETE_FILES,     /* file names (readline's own) */
    APP_COMPLETE_COMMAND,   /* ':' commands and their arguments */
    APP_COMPLETE_VALUE      /* the choice words of the field being edited */
} app_completion;

typedef struct {
    char prompt[192];
    char prefill[TT_PRESET_NAME_MAX]; /* a value, or a preset name to save as */
    bool history;           /* accepted lines go to the history */
    app_completion complete;
} app_line;

#define APP_MAX_PRESETS 128

/* What a full-screen text report shows (APP_MODE_REPORT). */
typedef enum {
    APP_REPORT_FIELDCHECK,   /* :fieldcheck: 'p' plots it, :export writes that figure */
    APP_REPORT_TEXT          /* anything else (:measure list, :messages) */
} app_report;

/* The status messages kept for :messages (the status line shows the last one). */
#define APP_MESSAGES 64
typedef struct {
    char text[1024];
    bool error;
} app_message;

/* The field check of the current point (extension E6): the run entered
 * with :measure at this operating point, its measured torques and what
 * the model predicts for it now (as :fieldcheck predicts). */
typedef struct {
    size_t runs;                 /* runs entered */
    size_t run;                  /* 1-based number of the matching run; 0: none at this point */
    size_t matches;              /* runs at this point (the last one is shown) */
    bool has_outer, has_inner;
    double meas_outer, meas_inner, pred_outer, pred_inner;   /* N*m */
    bool pred_ok;
    char why[256];               /* when pred_ok is false */
} app_field_point;
/* The questions the calculator asks before it loses or overwrites work. */
typedef enum {
    APP_ASK_QUIT,       /* unsaved changes: save before quitting? (y/n/c) */
    APP_ASK_QUIT_RUNS,  /* measured runs not saved: quit anyway? (y/n) */
    APP_ASK_LOAD,       /* unsaved changes will be lost: load path anyway? (y/n) */
    APP_ASK_CONFLICT,   /* the file changed on disk: (o)verwrite, (r)eload, (s)ave as, (c)ancel */
    APP_ASK_CANONICAL,  /* its comments cannot be kept: write it without them? (y/n) */
    APP_ASK_REPLACE,    /* save as: path exists, replace it? (y/n) */
    APP_ASK_SHADOW,     /* save as: a shipped preset's name, shadow it? (y/n) */
    APP_ASK_REPLACE_RUNS /* :measure save: path exists, replace it? (y/n) */
} app_ask_kind;

/* Shown question first, then its answers, then why it is asked:
 * "Write it anew without its comments? (y/n) — the comments and layout of
 * FILE cannot be kept: line 3: ...", wrapped over as many rows as it needs
 * (ui.c), and kept in the message list with the answer given. */
typedef struct {
    app_ask_kind kind;
    char text[200];             /* the question ("Save your changes before quitting?") */
    char keys[64];              /* its answers as shown ("(y/n/c)") */
    char detail[900];           /* why it is asked, the file it is about ("" when the question says it all) */
    char answers[8];            /* the keys that answer it, e.g. "ync" */
    char path[PATH_MAX];        /* the file it is about */
    tt_file_stamp stamp;        /* that file as it was when the question was asked */
} app_question;

typedef struct {
    tt_scenario cur;            /* what the user sees and edits */
    tt_scenario ref;            /* the loaded (or last saved) preset: '*' marks differences */
    char preset_name[TT_PRESET_NAME_MAX]; /* "default" for the built-in scenario */
    char preset_path[PATH_MAX]; /* "" when not from/to a file */
    tt_file_stamp preset_stamp; /* preset_path as loaded or last saved: a newer edit is not overwritten */
    bool preset_shipped;        /* a shipped file: saving asks for a name */
    bool preset_shadows;        /* a user preset that hides the shipped one of its name */
    tt_preset_meta meta;        /* name, description, source and the inputs' spreads
                                   ([uncertainty], :uncertain) written on save */
    tt_spread_set ref_spreads;  /* the spreads as loaded (or last saved): changes are unsaved too */

    tt_cancel_fn cancel;        /* set by the loop: a solve stops when it says so (a key or a */
    void *cancel_ctx;           /* signal waiting), and the results stay stale until redone */
    char busy[300];             /* long work a command does before the next key (:fieldcheck), */
    struct timespec busy_since; /* "" when none: the loop's cancel callback shows it on the */
    double busy_s;              /* status line with the seconds it has taken (busy_s) */
    tt_result result;           /* of cur, valid when result_ok */
    bool result_ok;
    bool eval_pending;          /* cur changed, result not yet recomputed (state_evaluate) */
    char result_error[512];     /* why there are no numbers (validation, no solution) */
    unsigned generation;        /* bumped on every accepted change of cur */
    double eval_ms, fig_ms;     /* time spent in the model and the figure (TRACKTURN_TIMING) */

    app_view view;
    bool full_plot;             /* 'z': the plot fills the window */
    figure_options plot_opts;   /* the user's sinkages and ranges (:plot ... Z0= sigma=) */
    figure fig;                 /* cached: rebuilt only when generation, view or options change */
    unsigned fig_generation;
    int fig_view;               /* -1 = none */
    size_t fig_points;
    bool fig_ok;

    fields_form form;
    layout lay;
    term_caps caps;
    app_mode mode;
    const tt_param *editing;    /* field of APP_MODE_EDIT */
    app_line line;              /* the line editor asked for (APP_REACT_LINE) */

    char status[512];           /* last message */
    bool status_error;

    /* help screen */
    int help_top;
    /* preset list */
    paths_preset presets[APP_MAX_PRESETS];   /* paths_list_presets */
    size_t npresets, preset_sel, preset_top;

    /* extension E4: why no steady turn exists (tt_result.message) */
    bool no_turn;               /* TT_ERR_NO_SOLUTION: "The vehicle cannot turn here" */
    tt_result paper;            /* predicted mode: the paper's model at the form's slips */
    bool paper_ok;

    /* extension E6: runs entered with :measure, and the last report */
    measure_list measured;
    bool runs_unsaved;          /* runs entered since the last :measure save (quitting asks) */
    char runs_journal[PATH_MAX]; /* where unsaved runs are kept meanwhile ("" = nowhere): a
                                    session that ends on a signal or a crash leaves them there,
                                    and the next one takes them back (actions_recover) */
    char *report;               /* malloc'ed text, lines separated by '\n' */
    size_t report_len;
    char report_title[160];
    int report_top, report_left;
    figure fc_fig;              /* predicted against measured with the 1:1 line (E6) */
    bool fc_fig_ok, report_plot; /* report_plot: the report shows fc_fig ('p' toggles) */

    /* sensitivity and uncertainty, computed between keys (analysis.h) */
    analysis *an;               /* NULL when out of memory: the features are off */
    tt_output sens_result;      /* the tornado's result (:sensitivity RESULT), T_outer at start */
    bool band;                  /* the slip plot draws the 90 % band when spreads are set (:band) */
    figure band_fig;            /* the slip figure with its band, as last drawn */

    app_question ask;           /* of APP_MODE_ASK */
    bool quit_after_save;       /* a save started from the quit question */

    /* ---- what-if and teaching ---- */
    history_list hist;              /* u undoes, Ctrl-R redoes (actions_undo, actions_redo) */
    bool base_ok;               /* a baseline is pinned ('b', :baseline) */
    tt_result base;             /* its results: the panel shows the change against them */
    char base_label[200];       /* what it is: "default, brake turn", "preset paddy-38-pivot, ..." */
    bool explain_open;          /* the explain page covers the panels ('x', :explain) */
    char explain_name[24];      /* the result it derives (a CSV column) */
    explain_page *explain;      /* malloc'ed; rebuilt when the scenario changes (state_update_explain) */
    unsigned explain_generation;
    bool explain_built;
    int explain_top, explain_left;
    app_message messages[APP_MESSAGES];   /* a ring, oldest first from msg_first */
    size_t msg_first, msg_count;
    app_report report_kind;     /* of the report shown (APP_MODE_REPORT) */
    app_mode line_return;       /* the mode a line editor returns to (a report, or normal) */
    bool report_status;         /* the report's bottom bar shows the status line (after a command) */
    app_field_point field;      /* E6 at the current point (state_update_field) */
    unsigned field_generation;
    size_t field_runs;          /* measured.n when field was computed */
} app_state;

/* The built-in default scenario, nothing computed yet. */
void state_init(app_state *a);
/* Free what the state owns (entered runs, the report). */
void state_free(app_state *a);

/* A message in the status line (error = shown as an error), kept in the
 * message list (:messages). */
void state_message(app_state *a, bool error, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* A message for the list only (a question and its answer): the status line stays. */
void state_log(app_state *a, bool error, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* The question of APP_MODE_ASK as one text: question, answers, " — " detail. */
void state_question_text(const app_state *a, char *buf, size_t len);
/* Whether cur differs from the loaded preset (unsaved changes). */
bool state_modified(const app_state *a);

/* Make s the scenario: the results are stale until state_evaluate. */
void state_set_scenario(app_state *a, const tt_scenario *s);
/* Bring the results up to date now if they are stale; anything reading
 * a->result after a change calls this first. */
void state_evaluate(app_state *a);

/* Rebuild the cached figure of the plot view if the scenario, the view,
 * its options or the plot's size changed. coarse: a quick 25-point figure, so the
 * repaint after a keystroke stays within a frame even where the integrals
 * are slow (pivot turns); state_figure_needs_refine then says that a full
 * one is due. */
void state_update_figure(app_state *a, bool coarse);
bool state_figure_needs_refine(const app_state *a);

/* Show a text report full screen (takes text, malloc'ed; lines end in '\n'). */
void state_show_report(app_state *a, app_report kind, const char *title, char *text, size_t len);

/* The explain page of a->explain_name for the current scenario, rebuilt
 * if the scenario changed since. */
void state_update_explain(app_state *a);
/* The field check of the current point, recomputed if the scenario or
 * the entered runs changed (cheap: one evaluation of one run). */
void state_update_field(app_state *a);

/* What the sensitivity view, the results panel's ± and the slip band need
 * now, whether any of it is still to be computed, and a slice of that
 * work of about budget_ms (true when the screen should be repainted). */
void state_analysis_request(const app_state *a, analysis_request *rq);
bool state_analysis_pending(const app_state *a);
bool state_analysis_step(app_state *a, double budget_ms);
/* The slip figure with the band, when the band is shown and has samples;
 * else NULL (draw a->fig). */
const figure *state_band_figure(app_state *a);

const char *state_view_name(app_view view);        /* "slip", "sinkage", "torque", "top" */
bool state_view_parse(const char *name, app_view *view);
/* The figure kind a view draws (FIGURE_TOP for the top view). */
figure_kind state_view_kind(app_view view);

#endif
