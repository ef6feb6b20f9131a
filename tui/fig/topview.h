/* topview.h — the top view of both contact patches, the vehicle centre C,
 * the turning centre O and the lateral shear stress tau_x the soil takes
 * over each patch, or the ground pressure p(x, y) (docs/model.md §12): the
 * geometry and the fields the terminal (render.h render_topview) and the
 * SVG (svg.h svg_write_topview) draw. Where a track's end is lifted there
 * is no contact, and nothing is drawn.
 *
 * Frame: the paper's left-turn frame, X lateral from O towards the
 * vehicle, Y forward (the heading); a right turn is drawn mirrored, so O
 * is always on the side the vehicle turns to. tau_x > 0 points away from
 * O. */
#ifndef TT_TOPVIEW_H
#define TT_TOPVIEW_H

#include <stdbool.h>
#include <stddef.h>
#include "model.h"
#include "patch.h"

/* The field shaded over the patches. */
typedef enum {
    TOPVIEW_SHEAR,         /* the lateral shear stress tau_x, by its direction */
    TOPVIEW_PRESSURE       /* the ground pressure p(x, y) */
} topview_field;

typedef struct {
    bool right;            /* a right turn: draw mirrored */
    bool straight;         /* straight running: no turning centre */
    double L, b, B;        /* track length, width, tread (m) */
    double Rs;             /* |turning radius| of C (m) */
    double s0;             /* fore-aft offset of O (E4; 0 in the paper) */
    double X_outer, X_inner; /* the track centre lines, m from O */
    bool o_near;           /* O within three treads: drawn, not pointed at */
    double tau_max_outer, tau_max_inner; /* lateral strength of each patch, at its peak pressure (Pa) */
    double p_outer, p_inner;             /* mean ground pressure of each track (Pa) */
    double p_peak_outer, p_peak_inner;   /* its peak (Pa) */
    tt_patch_input in_outer, in_inner;   /* the patch integrals' input */
} topview;

/* The top view of scenario s at its operating point r. TT_ERR_INVALID
 * (and tv zeroed) when r is not a valid result. */
tt_status topview_build(const tt_scenario *s, const tt_result *r, topview *tv);

/* tau_x (Pa) at (X, Y) in the frame above when it lies on a patch and
 * in contact (*on = true), else 0. */
double topview_stress(const topview *tv, double X, double Y, bool *on);

/* The ground pressure p (Pa) at (X, Y), likewise. */
double topview_pressure(const topview *tv, double X, double Y, bool *on);

/* The larger peak pressure of the two tracks (Pa): the end of the scale. */
double topview_p_max(const topview *tv);

/* The title: TOPVIEW_TITLE_FULL "Top view, left turn, R_s = 0.81 m:
 * lateral shear stress τ_x", TOPVIEW_TITLE_RADIUS without the stress,
 * TOPVIEW_TITLE_SHORT "Top view". */
typedef enum { TOPVIEW_TITLE_FULL, TOPVIEW_TITLE_RADIUS, TOPVIEW_TITLE_SHORT } topview_title_length;
void topview_title(const topview *tv, topview_title_length length, char *buf, size_t len);

/* The largest lateral strength of the two patches (Pa): the end of the
 * colour scale. */
double topview_tau_max(const topview *tv);

/* "τ_max = 12.3 kPa", or "τ_max 12.3 / 11.8 kPa (outer / inner)" when
 * the two patches differ. */
void topview_tau_max_text(const topview *tv, char *buf, size_t len);

#endif
