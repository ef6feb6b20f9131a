/* figure.h — the curves of one plot, computed from the core, independent
 * of how they are drawn (terminal canvas in render.c, SVG in svg.c).
 *
 * The figures follow the paper: slip plot = M_o and M_i versus slip ratio
 * at the current sinkage and two other depths (Figs. 8-9); sinkage plot =
 * M versus Z_0; torque plot = T_o, T_i versus slip; field plot (E6) =
 * predicted against measured torque per run with the 1:1 line. Values are
 * stored in display units (kN*m, cm, ...) so every renderer shows the same
 * numbers.
 *
 * With model.kinematics = predicted (E4) the slip, torque and sinkage
 * curves are the paper's model at imposed kinematics through the predicted
 * operating point (one equilibrium solve, not one per curve point), the
 * markers are the predicted point, and `note` says so. */
#ifndef TT_FIGURE_H
#define TT_FIGURE_H

#include <stdbool.h>
#include <stddef.h>
#include "scenario.h"
#include "fieldcheck.h"

/* FIGURE_FIELD needs measured data: build it with figure_build_fieldcheck
 * (figure_build refuses it with TT_ERR_INVALID). */
typedef enum { FIGURE_SLIP, FIGURE_SINKAGE, FIGURE_TORQUE, FIGURE_FIELD, FIGURE_KIND_COUNT } figure_kind;

#define FIGURE_MAX_SERIES 8
#define FIGURE_MAX_POINTS 101

/* How figure.c fills figure_series.style: a track part (0 outer, 1 inner,
 * 2 a third quantity such as M_d) and a variant part (0 = the current
 * operating conditions, 1 and 2 = the other depths of the slip plot).
 * Renderers colour by the track part and lighten/dash by the variant. */
#define FIGURE_STYLE_TRACKS 3
#define FIGURE_STYLE(track, variant) ((track) + FIGURE_STYLE_TRACKS * (variant))
#define FIGURE_STYLE_TRACK(style) ((style) % FIGURE_STYLE_TRACKS)
#define FIGURE_STYLE_VARIANT(style) ((style) / FIGURE_STYLE_TRACKS)

typedef struct {
    char label[64];            /* legend text, e.g. "M_o, Z0 = 8 cm" */
    int style;                 /* 0.. : colour/dash index, same index = same track */
    bool points_only;          /* scatter: draw a marker at each valid point, no line */
    size_t n;
    double x[FIGURE_MAX_POINTS];
    double y[FIGURE_MAX_POINTS];
    bool valid[FIGURE_MAX_POINTS]; /* false where the scenario was invalid there */
} figure_series;

typedef struct {
    figure_kind kind;
    char title[96];
    char note[96];             /* "" or one more line for the legend, e.g.
                                  "curves: paper's model at imposed slip; ● predicted" */
    char x_label[64];          /* with unit: "slip ratio σ_o" */
    char y_label[64];          /* with unit: "moment (kN·m)" */
    const char *x_key;         /* the swept parameter key */
    size_t nseries;
    figure_series series[FIGURE_MAX_SERIES];
    size_t nmarkers;           /* current operating point, one per track curve */
    double marker_x[FIGURE_MAX_SERIES], marker_y[FIGURE_MAX_SERIES];
    int marker_style[FIGURE_MAX_SERIES];
    char marker_label[32];     /* legend text of the markers; "" = "operating point" */
    double x_min, x_max, y_min, y_max; /* data range incl. markers (y_min <= 0 <= y_max not forced) */
} figure;

const char *figure_kind_name(figure_kind kind);    /* "slip", "sinkage", "torque", "field" */
bool figure_kind_parse(const char *name, figure_kind *kind);

/* Compute the curves for the scenario, npoints per curve (<= FIGURE_MAX_POINTS). */
tt_status figure_build(figure_kind kind, const tt_scenario *s, size_t npoints, figure *out);

/* The same with the scenario's own result already computed (cur =
 * tt_evaluate(s), its status in cur->status): figure_build without its
 * one evaluation of the operating point -- in predicted mode that is the
 * equilibrium solve (25-50 ms), so a caller holding the result (the UI)
 * gets the figure at the cost of imposed mode. */
tt_status figure_build_with(figure_kind kind, const tt_scenario *s, const tt_result *cur,
                            size_t npoints, figure *out);

/* FIGURE_FIELD (extension E6) from tt_fieldcheck_predict's results: x = measured
 * |T|, y = predicted |T| (kN*m), one point per run.
 *   series[0] "T_o outer" and series[1] "T_i inner": points_only, n = the
 *             number of runs (at most FIGURE_MAX_POINTS: the first ones,
 *             and note says so), valid only where the run has that
 *             measurement and its prediction was computed;
 *   series[2] "1:1": the line y = x over the data range (2 points).
 * sum may be NULL; when given the legend labels carry the MAPE per track.
 * TT_ERR_INVALID when d or pred is NULL or no run has a usable point. */
tt_status figure_build_fieldcheck(const tt_fieldcheck_data *d, const tt_fieldcheck_prediction *pred,
                                  const tt_fieldcheck_summary *sum, figure *out);

#endif
