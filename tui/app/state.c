/* state.c — the calculator's state and what follows from it: the results
 * of the scenario and the figure of the plot view (state.h).
 *
 * The figure is recomputed only when the scenario (generation), the view
 * or the plot size changed, so a keystroke that only moves the selection
 * costs a repaint, not a sweep. */
#include "state.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fieldcheck.h"

#define STATE_COARSE_POINTS 25

void state_init(app_state *a)
{
    memset(a, 0, sizeof *a);
    tt_scenario_default(&a->cur);
    a->ref = a->cur;
    snprintf(a->preset_name, sizeof a->preset_name, "default");
    snprintf(a->meta.name, sizeof a->meta.name, "default");
    a->fig_view = -1;
    a->view = APP_VIEW_SLIP;
    fields_init(&a->form);
    a->eval_pending = true;
    a->an = analysis_new();
    a->sens_result = TT_OUT_T_OUTER;
    a->band = true;
    history_init(&a->hist);
    snprintf(a->explain_name, sizeof a->explain_name, "MT_outer");
    a->line_return = APP_MODE_NORMAL;
}

void state_free(app_state *a)
{
    measure_clear(&a->measured);
    free(a->report);
    a->report = NULL;
    analysis_free(a->an);
    a->an = NULL;
    free(a->explain);
    a->explain = NULL;
    history_free(&a->hist);
}

/* Keep text for :messages (a status line cuts long ones); a repeat of the last is kept once. */
static void keep_message(app_state *a, bool error, const char *text)
{
    if (!text[0]) return;
    size_t last = (a->msg_first + a->msg_count + APP_MESSAGES - 1) % APP_MESSAGES;
    if (a->msg_count && strcmp(a->messages[last].text, text) == 0) return;
    size_t i = (a->msg_first + a->msg_count) % APP_MESSAGES;
    if (a->msg_count == APP_MESSAGES) a->msg_first = (a->msg_first + 1) % APP_MESSAGES;
    else a->msg_count++;
    snprintf(a->messages[i].text, sizeof a->messages[i].text, "%s", text);
    a->messages[i].error = error;
}

void state_message(app_state *a, bool error, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(a->status, sizeof a->status, fmt, ap);
    va_end(ap);
    a->status_error = error;
    keep_message(a, error, a->status);
}

void state_log(app_state *a, bool error, const char *fmt, ...)
{
    char text[sizeof a->messages[0].text];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    keep_message(a, error, text);
}

void state_question_text(const app_state *a, char *buf, size_t len)
{
    const app_question *q = &a->ask;
    snprintf(buf, len, "%s %s%s%s", q->text, q->keys, q->detail[0] ? " — " : "", q->detail);
}

bool state_modified(const app_state *a)
{
    return !tt_preset_same_scenario(&a->cur, &a->ref) ||
           memcmp(&a->meta.spreads, &a->ref_spreads, sizeof a->ref_spreads) != 0;
}

void state_set_scenario(app_state *a, const tt_scenario *s)
{
    a->cur = *s;
    a->generation++;
    a->eval_pending = true;
}

static double elapsed_ms(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) * 1e3 + (double)(t1.tv_nsec - t0->tv_nsec) / 1e6;
}

static void evaluate(app_state *a)
{
    a->no_turn = false;
    tt_issue issues[4];
    size_t n = tt_scenario_validate(&a->cur, issues, 4);
    if (n > 0) {
        a->result_ok = false;
        snprintf(a->result_error, sizeof a->result_error, "%s%s", issues[0].message,
                 n > 1 ? " (and more: fix this first)" : "");
        return;
    }
    a->paper_ok = false;
    if (a->cur.model.kinematics == TT_KIN_PREDICTED) {
        /* beside the prediction (E4): the paper's model at the slips the
         * form gives (about 20 µs, against 1-5 ms for the equilibrium) */
        tt_scenario imposed = a->cur;
        imposed.model.kinematics = TT_KIN_IMPOSED;
        tt_budget b;
        tt_budget_init(&b, TT_BUDGET_POINT, a->cancel, a->cancel_ctx);
        tt_status ps = tt_evaluate_with(&imposed, NULL, &b, &a->paper);
        a->paper_ok = ps == TT_OK || ps == TT_ERR_ACCURACY;
    }
    /* the last result starts the equilibrium (E4): one branch as the user
     * edits; a solve cancelled by a waiting key or signal changes nothing
     * and is done again after it */
    tt_budget budget;
    tt_budget_init(&budget, TT_BUDGET_POINT, a->cancel, a->cancel_ctx);
    tt_result *fresh = malloc(sizeof *fresh);
    if (!fresh) {
        a->result_ok = false;
        snprintf(a->result_error, sizeof a->result_error, "out of memory");
        return;
    }
    const bool from_last = a->result_ok;
    tt_status st = tt_evaluate_with(&a->cur, from_last ? &a->result : NULL, &budget, fresh);
    if (st == TT_ERR_BUDGET && from_last && a->cur.model.kinematics == TT_KIN_PREDICTED) {
        /* a start from the last result can spend the budget where a search
         * from cold finds the turn (a nearly still belt): the answer must
         * not depend on the way the user came to these inputs */
        tt_budget_init(&budget, TT_BUDGET_POINT, a->cancel, a->cancel_ctx);
        st = tt_evaluate_with(&a->cur, NULL, &budget, fresh);
    }
    if (st == TT_ERR_CANCELLED) {
        free(fresh);
        a->eval_pending = true;
        return;
    }
    a->result = *fresh;
    free(fresh);
    if (st == TT_OK || st == TT_ERR_ACCURACY) {
        a->result_ok = true;
        a->result_error[0] = '\0';
    } else if (st == TT_ERR_BUDGET) {
        a->result_ok = false;
        snprintf(a->result_error, sizeof a->result_error, "no result: %s", a->result.message);
    } else if (st == TT_ERR_NO_SOLUTION) {
        /* the panel's heading already says "The vehicle cannot turn here:" */
        a->result_ok = false;
        a->no_turn = true;
        snprintf(a->result_error, sizeof a->result_error, "%s", a->result.message);
    } else {
        a->result_ok = false;
        snprintf(a->result_error, sizeof a->result_error, "the model could not be evaluated: %s",
                 a->result.message[0] ? a->result.message : tt_strerror(st));
    }
}

void state_evaluate(app_state *a)
{
    if (!a->eval_pending) return;
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    a->eval_pending = false;
    evaluate(a);
    a->eval_ms += elapsed_ms(&t0);
}

/* Points for the plot's width: one per column is as fine as the eye can
 * follow a braille curve. */
static size_t full_points(const app_state *a)
{
    size_t np = (size_t)(a->lay.plot.w > 0 ? a->lay.plot.w : 40);
    if (np > FIGURE_MAX_POINTS) np = FIGURE_MAX_POINTS;
    if (np < STATE_COARSE_POINTS) np = STATE_COARSE_POINTS;
    return np;
}

void state_update_figure(app_state *a, bool coarse)
{
    state_evaluate(a);
    if (state_view_is_top(a->view) || a->view == APP_VIEW_SENSITIVITY || a->lay.too_small) return;
    size_t full = full_points(a);
    bool same = a->fig_generation == a->generation && a->fig_view == (int)a->view;
    if (same && a->fig_points == full) return;
    if (same && coarse) return;          /* already have at least the coarse one */
    size_t np = coarse ? STATE_COARSE_POINTS : full;
    figure_kind k = state_view_kind(a->view);
    /* with the result in hand: in predicted mode (E4) this skips the
     * equilibrium solve, so a figure costs what it costs in imposed mode */
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    /* a key or a signal waiting stops the work (a->cancel): the figure on
     * screen stays, and this one is built again after it */
    figure *fresh = malloc(sizeof *fresh);
    if (!fresh) return;
    tt_budget budget;
    tt_budget_init(&budget, TT_BUDGET_UNLIMITED, a->cancel, a->cancel_ctx);
    tt_status st = a->result_ok ? figure_build_budgeted(k, &a->cur, &a->result, &a->plot_opts, np, &budget, fresh)
                                : TT_ERR_INVALID;
    a->fig_ms += elapsed_ms(&t0);
    if (st == TT_ERR_CANCELLED) {
        free(fresh);
        return;
    }
    a->fig_ok = st == TT_OK;
    if (a->fig_ok) a->fig = *fresh;
    free(fresh);
    a->fig_generation = a->generation;
    a->fig_view = (int)a->view;
    a->fig_points = np;
}

bool state_figure_needs_refine(const app_state *a)
{
    return !state_view_is_top(a->view) && a->view != APP_VIEW_SENSITIVITY && !a->lay.too_small &&
           a->fig_view == (int)a->view &&
           a->fig_generation == a->generation && a->fig_points != full_points(a);
}

void state_show_report(app_state *a, app_report kind, const char *title, char *text, size_t len)
{
    a->report_kind = kind;
    free(a->report);
    a->report = text;
    a->report_len = len;
    snprintf(a->report_title, sizeof a->report_title, "%s", title);
    a->report_top = a->report_left = 0;
    a->report_plot = false;
    a->mode = APP_MODE_REPORT;
}

void state_update_explain(app_state *a)
{
    state_evaluate(a);
    if (a->eval_pending) return;   /* the solve gave way to a key: the page waits for its result */
    if (a->explain_built && a->explain_generation == a->generation) return;
    if (!a->explain && !(a->explain = malloc(sizeof *a->explain))) return;
    char err[600];
    /* without results the page says why (explain_build reads the reason) */
    const bool have = a->result_ok || tt_scenario_validate(&a->cur, NULL, 0) == 0;   /* evaluated */
    if (explain_build(&a->cur, have ? &a->result : NULL, a->explain_name, ":explain", a->explain, err,
                      sizeof err) != TT_OK) {
        /* a result this scenario does not have (E4's with imposed kinematics): the page says so */
        explain_page *pg = a->explain;
        snprintf(pg->title, sizeof pg->title, "%s", a->explain_name);
        pg->n = 1;
        pg->line[0] = (explain_line){ .kind = EXPLAIN_TEXT, .value = 0 };
        snprintf(pg->line[0].text, sizeof pg->line[0].text, "%.300s", err);
    }
    a->explain_built = true;
    a->explain_generation = a->generation;
}

/* The last run entered at the operating point `now` (1-based), 0 if none. */
static size_t field_match(const measure_list *l, const measure_run *now, size_t *matches)
{
    size_t found = 0;
    *matches = 0;
    for (size_t i = 0; i < l->n; i++) {
        const measure_run *r = &l->run[i];
        bool same = r->mode == now->mode && r->slip_outer == now->slip_outer && r->sinkage == now->sinkage &&
                    r->sinkage_inner == now->sinkage_inner &&
                    (r->mode != TT_MODE_GENERAL || r->skid_inner == now->skid_inner) &&
                    (r->mode != TT_MODE_BRAKE || r->inner_ground_speed == now->inner_ground_speed);
        if (same) { found = i + 1; (*matches)++; }
    }
    return found;
}

void state_update_field(app_state *a)
{
    state_evaluate(a);
    if (a->eval_pending) return;   /* as state_update_explain */
    if (a->field_generation == a->generation && a->field_runs == a->measured.n) return;
    a->field_generation = a->generation;
    a->field_runs = a->measured.n;
    app_field_point *f = &a->field;
    memset(f, 0, sizeof *f);
    f->runs = a->measured.n;
    measure_run now;
    char err[256];
    if (f->runs == 0 || !a->result_ok || measure_point(&a->cur, &a->result, &now, err, sizeof err) != TT_OK)
        return;
    f->run = field_match(&a->measured, &now, &f->matches);
    if (f->run == 0) return;
    const measure_run *r = &a->measured.run[f->run - 1];
    f->has_outer = r->has_T_outer;
    f->has_inner = r->has_T_inner;
    f->meas_outer = r->T_outer;
    f->meas_inner = r->T_inner;
    /* predicted as :fieldcheck predicts it: the run's CSV through the field-check core */
    measure_list one = { (measure_run *)r, 1, 1 };
    size_t len = 0;
    char *csv = measure_csv(&one, &len);
    tt_fieldcheck_data d;
    if (!csv || tt_fieldcheck_parse(csv, len, &d, f->why, sizeof f->why) != TT_OK) {
        free(csv);
        if (!f->why[0]) snprintf(f->why, sizeof f->why, "out of memory");
        return;
    }
    free(csv);
    tt_fieldcheck_prediction pred;
    tt_fieldcheck_summary sum;
    tt_fieldcheck_predict(&d, &a->cur, &pred, &sum);
    tt_fieldcheck_free(&d);
    f->pred_ok = pred.status == TT_OK || pred.status == TT_ERR_ACCURACY;
    f->pred_outer = pred.T_outer;
    f->pred_inner = pred.T_inner;
    if (!f->pred_ok) snprintf(f->why, sizeof f->why, "%s", pred.message);
}

static const char *const view_names[APP_VIEW_COUNT] = { "slip", "sinkage", "torque", "top", "pressure",
                                                        "sensitivity" };


const char *state_view_name(app_view view)
{
    if ((int)view < 0 || view >= APP_VIEW_COUNT)
        return "?";
    return view_names[view];
}

figure_kind state_view_kind(app_view view)
{
    switch (view) {
    case APP_VIEW_SLIP:    return FIGURE_SLIP;
    case APP_VIEW_SINKAGE: return FIGURE_SINKAGE;
    case APP_VIEW_TORQUE:  return FIGURE_TORQUE;
    default:               return FIGURE_TOP;
    }
}

bool state_view_parse(const char *name, app_view *view)
{
    if (!name)
        return false;
    for (int v = 0; v < APP_VIEW_COUNT; v++) {
        if (strcmp(name, view_names[v]) == 0 || (v == APP_VIEW_TOPVIEW && strcmp(name, "topview") == 0)) {
            if (view)
                *view = (app_view)v;
            return true;
        }
    }
    return false;
}

/* ---- sensitivity and uncertainty between keys ---------------------------------------- */

void state_analysis_request(const app_state *a, analysis_request *rq)
{
    const bool full_slip = a->view == APP_VIEW_SLIP && a->fig_ok && a->fig_view == (int)APP_VIEW_SLIP &&
                           a->fig_generation == a->generation && a->fig_points == full_points(a);
    *rq = (analysis_request){
        .scenario = &a->cur,
        .result = a->result_ok && !a->eval_pending ? &a->result : NULL,
        .generation = a->generation,
        .spreads = &a->meta.spreads,
        .sensitivity = a->view == APP_VIEW_SENSITIVITY,
        .band_points = a->band && full_slip && !a->lay.too_small ? a->fig_points : 0,
    };
}

bool state_analysis_pending(const app_state *a)
{
    analysis_request rq;
    state_analysis_request(a, &rq);
    return analysis_pending(a->an, &rq);
}

bool state_analysis_step(app_state *a, double budget_ms)
{
    analysis_request rq;
    state_analysis_request(a, &rq);
    return analysis_step(a->an, &rq, budget_ms);
}

const figure *state_band_figure(app_state *a)
{
    analysis_request rq;
    state_analysis_request(a, &rq);
    const analysis *an = a->an;
    if (!rq.band_points || !analysis_current(an, &rq) || an->band_points != rq.band_points || an->band_done < 2)
        return NULL;
    if (figure_with_band(&a->fig, an->band_lo, an->band_hi, an->band_done - an->band_failed, &a->band_fig) != TT_OK)
        return NULL;
    return &a->band_fig;
}
