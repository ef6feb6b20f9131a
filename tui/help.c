/* help.c — help screen text. */
#include "help.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "keys.h"

__attribute__((format(printf, 3, 4)))
static void help_add(help_text *h, int heading, const char *fmt, ...)
{
    if (h->n >= HELP_MAX_LINES) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(h->line[h->n], HELP_LINE_LEN, fmt, ap);
    va_end(ap);
    h->heading[h->n] = (unsigned char)heading;
    h->n++;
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
    "#Extensions (not in the paper; labelled [ext] on screen)",
    "  F_y = ∫∫ τ sin δ — the shear thrust (companion of (9)), and the E5 gap:",
    "       |F_y| against T/r — how consistent the imposed slips are.",
    "  E1 motion resistance R_j in the torques;  E2 Bekker sinkage from n, k_c, k_φ;",
    "  E3 slip-sinkage n = n + n_1 σ;  E4 predicted slips from full equilibrium",
    "       (model.kinematics = predicted), with turning-centre offset s_0;",
    "  E6 field check of measured torques (batch --field-check).",
    "Numerics: adaptive cubature split where the integrand is not smooth; every",
    "integral to model.tolerance (1e-6 relative); the error estimate is shown.",
    "See docs/model.md for the derivation and the accuracy measured.",
};

void help_build(help_text *h)
{
    h->n = 0;
    help_add(h, 1, "trackturn help — Esc, q or F1 closes; j/k, PgUp/PgDn scroll");
    help_add(h, 0, "%s", "");
    help_add(h, 1, "Keys");
    for (int a = 1; a < KEY_ACT_COUNT; a++) {
        char names[96];
        keys_names_for((key_action)a, names, sizeof names);
        if (names[0] == '\0') continue;
        help_add(h, 0, "  %-18s %s", names, keys_action_help((key_action)a));
    }
    help_add(h, 0, "  %-18s %s", "Esc (editing)", "cancel the edit; the old value stays");
    help_add(h, 0, "  %-18s %s", "Tab (editing)", "complete choices, keys, presets, files");
    help_add(h, 0, "%s", "");
    help_add(h, 1, "Commands (type : first)");
    size_t nc = 0;
    const commands_entry *cmds = commands_table(&nc);
    for (size_t i = 0; i < nc; i++)
        help_add(h, 0, "  :%-17s %s", cmds[i].usage, cmds[i].help);
    help_add(h, 0, "%s", "");
    help_add(h, 0, "Values accept units: 4.14 kPa, 13 deg, 2.5 cm, 3.4 t, 56 rpm. In a field,");
    help_add(h, 0, "a bare number is in the unit shown; in :set, as in preset files, it is SI.");
    help_add(h, 0, "Fields marked * differ from the loaded preset; dimmed fields do not");
    help_add(h, 0, "matter in the current mode. History: $XDG_STATE_HOME/trackturn/history.");
    help_add(h, 0, "%s", "");
    for (size_t i = 0; i < sizeof help_model / sizeof help_model[0]; i++) {
        const char *s = help_model[i];
        if (s[0] == '#') help_add(h, 1, "%s", s + 1);
        else help_add(h, 0, "%s", s);
    }
}
