/* help.c — help screen text. */
#include "help.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "keys.h"
#include "textw.h"

/* The column the description of a key or command row starts at ("  %-18s "). */
#define HELP_DESC_COL 21

/* A line; hang < 0: a wrapped line goes on two columns in from its indent. */
static void help_addv(help_text *h, int heading, int hang, const char *fmt, va_list ap)
{
    if (h->n >= HELP_MAX_LINES) return;
    char *line = h->line[h->n];
    vsnprintf(line, HELP_LINE_LEN, fmt, ap);
    if (hang < 0) hang = (int)strspn(line, " ") + 2;
    h->heading[h->n] = (unsigned char)heading;
    h->hang[h->n] = (unsigned char)hang;
    h->n++;
}

__attribute__((format(printf, 3, 4)))
static void help_add(help_text *h, int heading, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    help_addv(h, heading, -1, fmt, ap);
    va_end(ap);
}

/* A row of the key or command table: wrapped under its description. */
__attribute__((format(printf, 2, 3)))
static void help_row(help_text *h, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    help_addv(h, 0, HELP_DESC_COL, fmt, ap);
    va_end(ap);
}

/* A key or command and what it does; a name wider than its column puts
 * the description on the next line, under the others, not run into it. */
static void help_key_row(help_text *h, const char *name, const char *what)
{
    const int w = textw_width(name);     /* columns, not bytes: "↑/↓" is 3 */
    if (w > 18) {
        help_row(h, "  %s", name);
        help_row(h, "  %-18s %s", "", what);
    } else {
        help_row(h, "  %s%*s %s", name, 18 - w, "", what);
    }
}

/* The model summary: equations (5)-(22) of the paper as rebuilt in
 * docs/model.md, and the extensions, each marked. */
static const char *const help_model[] = {
    "#The model (Math. Probl. Eng. 2020, 4247904: Wong's skid steering, soft soil)",
    "Paper's model, per track j (outer o, inner i); slips are inputs:",
    "  (11) shear stress  τ = (c + p tan φ)(1 − e^(−j/K)),  p = W_j/(b L)",
    "  (5)  Wong's law     τ = p μ (1 − e^(−j/K))  (option; Coulomb: τ = p μ)",
    "  (6)-(8) shear displacement j of an element since it touched down at the",
    "       leading edge, from the hull rotation θ = ω_s t;  j = √(j_x² + j_y²)",
    "  (9)  M_T = ∫∫ y τ cos δ dy dx  — moment of lateral shear resistance (≥ 0)",
    "  (10) cos δ = ω_s y / |V_s|, sliding velocity V_s = (−ω_s y, ω_s X − r ω)",
    "  (12)-(13) slip σ_o = 1 − V_o/U_o,  skid σ_i = 1 − U_i/V_i  (locked: σ_i = 1)",
    "  (14)-(17) U = r ω;  R_s = (B/2)(V_o + V_i)/(V_o − V_i);  ω_s = (V_o − V_i)/B",
    "  (18) bulldozing  F_p = ½ γ_s Z_0² N_φ + 2 c Z_0 √N_φ,  N_φ = tan²(45° + φ/2)",
    "  (19) M_d = F_p L²/4      (20) M = M_T + M_d",
    "  (21)-(22) T_o = T_i = r (M_o + M_i)/B  (no motion resistance in the paper)",
    "Assumptions: W/2 per track (no load transfer), turning centre not offset",
    "(s_0 = 0), uniform pressure, Rankine passive pressure on the sides, steady turn.",
    "Brake turn: inner sprocket locked, so V_i (or R_s) is an extra input.",
    "Pivot: ω_i = −ω_o, σ_i = σ_o, R_s = 0.  Straight: ω_s = 0 (no division by it).",
    "#Extensions (not in the paper; tagged E1-E6 on screen, in the extension colour)",
    "  E1 motion resistance R_j (compaction + running gear) added to the torques",
    "       (model.motion_resistance); rows R and T then carry the tag E1.",
    "  E2 Bekker sinkage Z_0 from n, k_c, k_φ (model.sinkage_source = bekker);",
    "  E3 slip-sinkage n = n + n_1 σ; the Z_0 row in the results is tagged E2/E2+3.",
    "  E4 predicted kinematics (model.kinematics = predicted): slip σ_o, skid σ_i,",
    "       offset s_0 and R_s from the force and yaw-moment balance; T_eq = r·|F_y|",
    "       the equilibrium torque; the paper's (9)-(22) are shown at the predicted",
    "       slips, and its torque at the form's slips beside them. When no steady",
    "       turn exists the panel says: The vehicle cannot turn here, and why.",
    "  E5 F_y = ∫∫ τ sin δ (the shear thrust, companion of (9)) and the gap:",
    "       |F_y| against T/r — how consistent the imposed slips are.",
    "  E6 field check of measured torques: :measure, :fieldcheck (above), batch",
    "       --field-check FILE.",
    "Numerics: adaptive cubature split where the integrand is not smooth; every",
    "integral to model.tolerance (1e-6 relative); the error estimate is shown.",
    "See docs/model.md for the derivation and the accuracy measured.",
};

void help_build(help_text *h, const commands_entry *cmds, size_t ncmds)
{
    h->n = 0;
    help_add(h, 1, "trackturn help — Esc, q or F1 closes; j/k, PgUp/PgDn scroll");
    help_add(h, 0, "%s", "");
    help_add(h, 1, "Keys");
    for (int a = 1; a < KEYS_ACT_COUNT; a++) {
        char names[96];
        keys_names_for((keys_action)a, names, sizeof names);
        if (names[0] == '\0') continue;
        help_key_row(h, names, keys_action_help((keys_action)a));
    }
    help_row(h, "  %-18s %s", "Esc (editing)", "cancel the edit; the old value stays");
    help_row(h, "  %-18s %s", "Tab (editing)", "complete choices, keys, presets, files");
    help_add(h, 0, "%s", "");
    help_add(h, 1, "Commands (type : first)");
    for (size_t i = 0; i < ncmds; i++) {
        char usage[96];
        snprintf(usage, sizeof usage, ":%s", cmds[i].usage);
        help_key_row(h, usage, cmds[i].help);
    }
    help_add(h, 0, "%s", "");
    help_add(h, 0, "Values accept units: 4.14 kPa, 13 deg, 2.5 cm, 3.4 t, 56 rpm. In a field,");
    help_add(h, 0, "a bare number is in the unit shown; in :set, as in preset files and batch");
    help_add(h, 0, "--set, it is SI: :set soil.cohesion=4.14 gives 4.14 Pa, and the status line");
    help_add(h, 0, "says so (\"no unit given: read as SI; type 4.14kPa for kilopascal\").");
    help_add(h, 0, ":set accepts blanks around '=' (:set soil.cohesion = 6.5 kPa); Tab after a");
    help_add(h, 0, "key adds the '=' (typing '=' then steps over it).");
    help_add(h, 0, "Fields marked * differ from the loaded preset; dimmed fields do not");
    help_add(h, 0, "matter in the current mode. History: $XDG_STATE_HOME/trackturn/history.");
    help_add(h, 0, "%s", "");
    help_add(h, 1, "What-if and teaching");
    help_add(h, 0, "  b pins the current results as the baseline; from then on the results show,");
    help_add(h, 0, "  per row, the baseline's value, the change and the change in %% (narrow: the");
    help_add(h, 0, "  change in %% only). Change the mode (m) to compare brake with pivot as the");
    help_add(h, 0, "  paper does; :baseline PRESET compares with a preset, :baseline off clears.");
    help_add(h, 0, "  x (or :explain RESULT, Tab completes the CSV column names) derives a result");
    help_add(h, 0, "  equation by equation with this scenario's numbers; +/- and Tab still edit");
    help_add(h, 0, "  the fields and the page follows; n/N steps to the next result, Esc closes.");
    help_add(h, 0, "  u undoes any change (field, :set, mode, reset, load), Ctrl-R redoes; the");
    help_add(h, 0, "  last 200 are kept. U puts the selected field back to the preset's value.");
    help_add(h, 0, "  A status message too long for its line ends in '…  M shows all': M lists");
    help_add(h, 0, "  the recent messages whole. A ↓ at the foot of the results: more rows than");
    help_add(h, 0, "  the panel holds; a taller window (40 rows) shows them.");
    help_add(h, 0, "%s", "");
    help_add(h, 1, "Field check (extension E6)");
    help_add(h, 0, "  :measure T_o=560 T_i=0.55kN*m  records the current operating point (mode,");
    help_add(h, 0, "  slips in use, sinkage) with the measured torques (bare numbers: N·m).");
    help_add(h, 0, "  :measure list / clear / save FILE (field-check CSV, written atomically).");
    help_add(h, 0, "  :fieldcheck FILE (CSV, columns in docs/extensions.md) or :fieldcheck alone");
    help_add(h, 0, "  for the entered runs: predicted vs measured T_o, T_i and %% error per run,");
    help_add(h, 0, "  MAPE per track, calibrations of K, c and K+c+φ with residuals and a warning");
    help_add(h, 0, "  when the data cannot determine them; p there plots predicted against");
    help_add(h, 0, "  measured with the 1:1 line, :export FILE writes that figure. Predictions");
    help_add(h, 0, "  use the paper's model at the measured slips, the other parameters are the");
    help_add(h, 0, "  current scenario's. After :measure the results panel shows the measured");
    help_add(h, 0, "  torques (T_m) of the run at the current point and the model's error.");
    help_add(h, 0, "%s", "");
    for (size_t i = 0; i < sizeof help_model / sizeof help_model[0]; i++) {
        const char *s = help_model[i];
        if (s[0] == '#') help_add(h, 1, "%s", s + 1);
        else help_add(h, 0, "%s", s);
    }
}

void help_wrap(const help_text *in, int width, bool utf8, help_text *out)
{
    out->n = 0;
    if (width < 1) width = 1;
    for (size_t i = 0; i < in->n && out->n < HELP_MAX_LINES; i++) {
        char shown[HELP_LINE_LEN * 2];   /* "σ" is "sigma" in ASCII: wrapped as shown */
        const char *p = textw_render(in->line[i], utf8, shown, sizeof shown);
        int hang = in->hang[i] < width / 2 ? in->hang[i] : 0;
        int indent = 0;   /* the first part at the line's own indent */
        do {
            size_t n = textw_line_bytes(p, width - indent);
            snprintf(out->line[out->n], HELP_LINE_LEN, "%*s%.*s", indent, "", (int)n, p);
            out->heading[out->n] = in->heading[i];
            out->hang[out->n] = (unsigned char)hang;
            out->n++;
            p += n;
            while (*p == ' ') p++;
            indent = hang;
        } while (*p && out->n < HELP_MAX_LINES);
    }
}
