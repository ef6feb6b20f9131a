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
 * With model.kinematics = predicted (E4) the figures show the predicted
 * curves themselves, solid and labelled E4: the equilibrium over the
 * sinkage (0 to twice the current depth, a fifth of the points, each solved
 * from its neighbour), drawn against Z_0 in the sinkage plot and as the
 * path of (predicted slip, M or T) in the slip and torque plots; beside
 * them, dashed, the paper's model at imposed kinematics through the
 * predicted point (at the current depth only); the markers are the
 * predicted point, and `note` says which is which. */
#ifndef TT_FIGURE_H
#define TT_FIGURE_H

#include <stdbool.h>
#include <stddef.h>
#include "budget.h"
#include "scenario.h"
#include "fieldcheck.h"
#include "status.h"

/* FIGURE_FIELD needs measured data: build it with figure_build_fieldcheck;
 * FIGURE_TOP, the top view of the contact patches, is no curve figure
 * (render.h render_topview, svg.h svg_write_topview). figure_build refuses
 * both with TT_ERR_INVALID. */
typedef enum { FIGURE_SLIP, FIGURE_SINKAGE, FIGURE_TORQUE, FIGURE_FIELD, FIGURE_TOP, FIGURE_KIND_COUNT } figure_kind;

#define FIGURE_MAX_DEPTHS 5     /* sinkages of the slip plot */
#define FIGURE_MAX_SERIES (2 * FIGURE_MAX_DEPTHS + 2)
#define FIGURE_MAX_POINTS 101

/* How figure.c fills figure_series.style: a track part (0 outer, 1 inner,
 * 2 a third quantity such as M_d) and a variant part (0 = the first
 * depth, the current one by default; 1.. = the other depths of the slip
 * plot). Renderers colour by the track part and dash by the variant; the
 * mark of a style (figure_style_mark) tells every series of a figure apart
 * without colour. */
#define FIGURE_STYLE_TRACKS 3
#define FIGURE_STYLE_VARIANTS FIGURE_MAX_DEPTHS
#define FIGURE_STYLE_COUNT (FIGURE_STYLE_TRACKS * FIGURE_STYLE_VARIANTS)
#define FIGURE_STYLE(track, variant) ((track) + FIGURE_STYLE_TRACKS * (variant))
#define FIGURE_STYLE_TRACK(style) ((style) % FIGURE_STYLE_TRACKS)
#define FIGURE_STYLE_VARIANT(style) ((style) / FIGURE_STYLE_TRACKS)

/* The mark of a style, drawn along its curve and in its legend entry:
 * the shape is the variant's (square, triangle, circle, diamond, triangle
 * down), filled for the outer track, hollow for the inner one; a third
 * quantity gets a cross (M_d) or a slash (the 1:1 line). */
typedef enum {
    FIGURE_MARK_SQUARE, FIGURE_MARK_TRIANGLE, FIGURE_MARK_CIRCLE, FIGURE_MARK_DIAMOND,
    FIGURE_MARK_TRIANGLE_DOWN, FIGURE_MARK_CROSS, FIGURE_MARK_SLASH
} figure_mark;
figure_mark figure_style_mark(int style, bool *filled);

typedef struct {
    char label[64];            /* legend text, e.g. "M_o, Z0 = 8 cm" */
    int style;                 /* 0.. : colour/dash index, same index = same track */
    bool points_only;          /* scatter: draw a marker at each valid point, no line */
    bool labelled;             /* point i is named by figure.point_label[i] (field runs) */
    bool coincident;           /* the same curve as series[same_as], an earlier one: */
    size_t same_as;            /* the legend says so instead of hiding one */
    bool band;                 /* an edge of a 90 % band: dotted, drawn on small plots too */
    bool comparison;           /* the paper's model beside the predicted (E4) curves, at the
                                  current depth: dashed, drawn on small plots too */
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
    char marker_label[48];     /* legend text of the markers; "" = "operating point" */
    double x_min, x_max, y_min, y_max; /* data range incl. markers (y_min <= 0 <= y_max not forced) */
    bool y_from_zero;          /* magnitudes: the y axis starts at zero (axis.h) */
    bool same_scale;           /* predicted against measured: x and y share one range */
    char point_label[FIGURE_MAX_POINTS][16]; /* of the labelled series' points */
} figure;

/* What the user chose for a figure (":plot slip Z0=5cm,10cm sigma=0.1:0.8",
 * --plot the same); zero-initialised = the defaults: the current sinkage
 * with half and one and a half times it, slip 0.05..0.95 (the paper's
 * Figs. 8-9), sinkage 0 to twice the current one. SI units. */
typedef struct {
    size_t ndepths;                    /* slip plot: 0 = default depths */
    double depth[FIGURE_MAX_DEPTHS];   /* m, in the user's order */
    bool slip_given;                   /* slip and torque plots */
    double slip_from, slip_to;
    bool sinkage_given;                /* sinkage plot */
    double sinkage_from, sinkage_to;   /* m */
} figure_options;

/* Parse a plot specification: "[KIND] [Z0=...] [sigma=A:B]" (words
 * separated by blanks). KIND is a figure_kind_name; without one *kind is
 * kept (the caller's current plot) and *kind_given is false. Z0 is a list
 * of up to FIGURE_MAX_DEPTHS sinkages for the slip plot ("5cm,10cm,15cm")
 * or a range A:B for the sinkage plot; sigma a slip range A:B (slip and
 * torque plots); units as in presets, a bare number is SI; "default"
 * brings either back. Options the kind does not use are kept in *opts for
 * when that plot is shown, and `unused` (may be NULL) names them
 * ("Z0=LIST does not act on the torque plot (it sets the slip plot's
 * sinkages)"). opts is changed only on success.
 * TT_ERR_INVALID etc. with a message naming the word, its value and what
 * is allowed. */
tt_status figure_spec_parse(const char *words, figure_kind *kind, bool *kind_given, figure_options *opts,
                            char *unused, size_t unusedlen, char *err, size_t errlen);
/* The options that act on this kind, as text for a status line:
 * "Z0 = 5, 10, 15 cm; σ_o 0.1 to 0.8" ("defaults" when none). */
void figure_options_describe(figure_kind kind, const figure_options *opts, char *buf, size_t len);

const char *figure_kind_name(figure_kind kind);    /* "slip", "sinkage", "torque", "field" */
bool figure_kind_parse(const char *name, figure_kind *kind);

/* Compute the curves for the scenario with the default options, npoints
 * per curve (<= FIGURE_MAX_POINTS). */
tt_status figure_build(figure_kind kind, const tt_scenario *s, size_t npoints, figure *out);

/* The same with the scenario's own result already computed (cur =
 * tt_evaluate(s), its status in cur->status): figure_build without its
 * one evaluation of the operating point -- in predicted mode that is the
 * equilibrium solve (25-50 ms), so a caller holding the result (the UI)
 * gets the figure at the cost of imposed mode. */
tt_status figure_build_with(figure_kind kind, const tt_scenario *s, const tt_result *cur,
                            const figure_options *opts, size_t npoints, figure *out);
/* The same, every solve spending from budget (a parent: each point gets a
 * child of at most TT_BUDGET_POINT; NULL as figure_build_with). When the
 * budget's cancel callback stops the work, TT_ERR_CANCELLED and the figure
 * is incomplete: the calculator keeps the one it had and builds it again
 * after the key that stopped it. */
tt_status figure_build_budgeted(figure_kind kind, const tt_scenario *s, const tt_result *cur,
                                const figure_options *opts, size_t npoints, tt_budget *budget, figure *out);

/* The slip figure with the 90 % band of each track's curve at the current
 * depth: the curves of the current depth (series 0 and 1, variant 0) are
 * kept, the other depths dropped, and each band added as two dotted series
 * of the track's colour (variant 2; the upper one without a legend entry).
 * lo/hi are per track and point in the figure's units, NaN where a point
 * has no band; nsamples goes into the legend. TT_ERR_INVALID unless f is a
 * slip figure. */
tt_status figure_with_band(const figure *f, const double (*lo)[FIGURE_MAX_POINTS],
                           const double (*hi)[FIGURE_MAX_POINTS], size_t nsamples, figure *out);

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
