/* scenario.h — the parameter set of one operating point, the built-in
 * default, the parameter key table and validation (docs/model.md §2).
 *
 * All values are SI. Every front end (UI fields, ":set", batch "--set",
 * preset files) goes through the same key table, so a key such as
 * "soil.cohesion" means the same thing everywhere. */
#ifndef TT_SCENARIO_H
#define TT_SCENARIO_H

#include <stdbool.h>
#include <stddef.h>
#include "status.h"
#include "units.h"

typedef enum { TT_MODE_BRAKE, TT_MODE_PIVOT, TT_MODE_GENERAL, TT_MODE_STRAIGHT, TT_MODE_COUNT } tt_turn_mode;
typedef enum { TT_DIR_LEFT, TT_DIR_RIGHT, TT_DIR_COUNT } tt_turn_direction;
/* What fixes the inner ground speed in a brake turn (docs/model.md §2: 0/0 otherwise). */
typedef enum { TT_BRAKE_BY_SPEED, TT_BRAKE_BY_RADIUS, TT_BRAKE_BY_COUNT } tt_brake_by;
typedef enum {
    TT_LAW_JANOSI_HANAMOTO,  /* (11) default: tau = (c + p tan phi)(1 - e^(-j/K)) */
    TT_LAW_WONG_MU,          /* (5)  tau = p mu (1 - e^(-j/K)) */
    TT_LAW_COULOMB,          /* rigid-plastic, K -> 0: tau = p mu */
    TT_LAW_KITANO_JYOZAKI,   /* (1)  hard ground, anisotropic Coulomb */
    TT_LAW_COUNT
} tt_shear_law;
/* imposed = the paper's (slip and skid are inputs); predicted = extension E4. */
typedef enum { TT_KIN_IMPOSED, TT_KIN_PREDICTED, TT_KIN_COUNT } tt_kinematics;
/* given = Z_0 is an input (paper); bekker = from n, k_c, k_phi (extension E2). */
typedef enum { TT_SINKAGE_GIVEN, TT_SINKAGE_BEKKER, TT_SINKAGE_COUNT } tt_sinkage_source;
/* Normal pressure along each track (docs/model.md §12): uniform = the paper's
 * W_j/(b L); linear = from the track's fore-aft load moment (partial contact
 * once p would turn negative); wheels = peaks under the road wheels on it. */
typedef enum { TT_PRESSURE_UNIFORM, TT_PRESSURE_LINEAR, TT_PRESSURE_WHEELS, TT_PRESSURE_COUNT } tt_pressure_model;

#define TT_MAX_ROAD_WHEELS 20     /* vehicle.road_wheels allowed per track */

typedef struct {
    double mass;              /* m, kg */
    double track_length;      /* L, m: ground-contact length of one track */
    double track_width;       /* b, m */
    double tread;             /* B, m: between track centre lines */
    double sprocket_radius;   /* r, m */
    double cg_height;         /* h, m: centre of gravity above the track's contact plane (0 = paper) */
    double cg_offset;         /* d, m: centre of gravity ahead of the track centres (0 = paper) */
    double road_wheels;       /* n, road wheels per track (a whole number; 0 = no wheel peaks) */
} tt_vehicle;

typedef struct {
    double cohesion;              /* c, Pa */
    double friction_angle;        /* phi, rad */
    double shear_modulus;         /* K, m: shear deformation modulus */
    double unit_weight;           /* gamma_s, N/m^3 (wet) */
    double friction_coefficient;  /* mu, for the Wong and Coulomb laws */
    double sinkage_exponent;      /* n (Bekker) */
    double k_c;                   /* N/m^(n+1) */
    double k_phi;                 /* N/m^(n+2) */
    double sinkage_exponent_slip; /* n_1 of E3: n = n + n_1 * slip (0 = off) */
} tt_soil;

typedef struct {
    int mode;                     /* tt_turn_mode */
    int direction;                /* tt_turn_direction */
    int brake_by;                 /* tt_brake_by */
    double sprocket_speed_outer;  /* omega_o, rad/s (> 0) */
    double sprocket_speed_inner;  /* omega_i, rad/s (general mode only) */
    double slip_outer;            /* sigma_o */
    double skid_inner;            /* sigma_i (general mode; 1 in brake, = sigma_o in pivot) */
    double inner_ground_speed;    /* V_i, m/s (brake mode, brake_by = speed) */
    double radius;                /* R_s, m (brake mode, brake_by = radius) */
    double sinkage;               /* Z_0, m (both tracks unless sinkage_inner_given) */
    double sinkage_inner;         /* Z_0 of the inner track, m */
    bool sinkage_inner_given;     /* false: the inner track sinks like the outer */
} tt_turn;

typedef struct {
    int shear_law;                /* tt_shear_law */
    double tolerance;             /* relative accuracy of every integral */
    int kinematics;               /* tt_kinematics */
    int sinkage_source;           /* tt_sinkage_source */
    double running_gear_coefficient; /* f of E1: running-gear resistance f*W_j (0 = off) */
    bool motion_resistance;       /* E1 on/off (compaction + running gear in the torques) */
    bool centrifugal;             /* E4: include m*omega_s^2*R_s */
    int pressure;                 /* tt_pressure_model */
} tt_model_options;

typedef struct {
    tt_vehicle vehicle;
    tt_soil soil;
    tt_turn turn;
    tt_model_options model;
} tt_scenario;

/* The built-in default: a 4LZ-4.0-class combine in a brake turn on wet
 * paddy clay loam (docs/model.md §7; assumed values are marked in the key table). */
void tt_scenario_default(tt_scenario *s);

/* ---- the key table ------------------------------------------------------ */

typedef enum { TT_SECTION_VEHICLE, TT_SECTION_SOIL, TT_SECTION_TURN, TT_SECTION_MODEL, TT_SECTION_COUNT } tt_section;

enum {
    TT_PARAM_EXTENSION = 1u << 0, /* only used by an extension beyond the paper */
    TT_PARAM_BOOL      = 1u << 1, /* a bool field, choices {"off","on"} */
    TT_PARAM_INT       = 1u << 2, /* an int (enum) field, TT_Q_CHOICE */
    TT_PARAM_WHOLE     = 1u << 3  /* a double that must be a whole number (a count) */
};

typedef struct {
    const char *key;            /* "soil.cohesion": section.name, as in presets */
    tt_section section;
    const char *label;          /* "Cohesion" */
    const char *symbol;         /* "c" */
    tt_quantity quantity;
    const char *unit;           /* display unit, e.g. "kPa" ("" = SI) */
    double min, max;            /* allowed range, SI */
    bool min_open, max_open;    /* true: the bound itself is not allowed */
    double step, coarse_step;   /* SI steps for +/- and the coarse step */
    int digits;                 /* significant digits when displayed */
    const char *hint;           /* one-line help */
    const char *default_note;   /* where the default comes from, "assumed ..." if assumed */
    const char *const *choices; /* NULL-terminated words for TT_Q_CHOICE */
    size_t offset;              /* offsetof(tt_scenario, field) */
    unsigned flags;             /* TT_PARAM_* */
} tt_param;

const tt_param *tt_param_table(size_t *count);
const tt_param *tt_param_find(const char *key);          /* NULL if unknown */
const char *tt_section_name(tt_section section);          /* "vehicle" ... */

/* Value of a parameter as a double (choices and bools as their index). */
double tt_param_get(const tt_scenario *s, const tt_param *p);
/* Set without any check (use tt_param_check first). */
void tt_param_set(tt_scenario *s, const tt_param *p, double value);
/* Range check of one value; TT_ERR_RANGE with a message naming key, value,
 * unit and the allowed range. */
tt_status tt_param_check(const tt_param *p, double value, char *err, size_t errlen);
/* tt_param_check of the value parsed from `text`: a range error of a bare
 * number where the key is shown in another unit also says how it was read
 * ("turn.sinkage = 800 cm: out of range; allowed ... (no unit given: read
 * as SI; type 8cm for centimetres)"). */
tt_status tt_param_check_typed(const tt_param *p, const char *text, double value, char *err, size_t errlen);
/* Parse text for this parameter: "number [unit]" or a choice word. */
tt_status tt_param_parse(const tt_param *p, const char *text, double *value,
                         char *err, size_t errlen);
/* Parse, check and set in one go (e.g. ":set soil.cohesion=12kPa").
 * On error the scenario is unchanged. */
tt_status tt_param_assign(tt_scenario *s, const tt_param *p, const char *text,
                          char *err, size_t errlen);
/* Display text of the current value in the display unit ("4.14 kPa", "brake"). */
int tt_param_format(const tt_param *p, const tt_scenario *s, char *buf, size_t len);
/* Value only, no unit ("4.14") in the display unit. */
int tt_param_format_number(const tt_param *p, double value, char *buf, size_t len);
/* Allowed range in display units: "0 ≤ c ≤ 1000 kPa" style text. */
int tt_param_range_text(const tt_param *p, char *buf, size_t len);
/* Why the parameter does not act in this scenario, as a phrase that
 * follows "KEY does not act here: " ("only a general turn has an inner
 * skid of its own ..."); NULL when it acts. A parameter that does not act
 * leaves every result bit-identical whatever its value, and never makes
 * the scenario invalid (tests/unit/test_scenario.c checks both). */
const char *tt_param_inactive_reason(const tt_scenario *s, const tt_param *p);
/* tt_param_inactive_reason(s, p) == NULL. */
bool tt_param_is_active(const tt_scenario *s, const tt_param *p);

/* ---- validation --------------------------------------------------------- */

typedef struct {
    const tt_param *param;  /* the field at fault (for cross-field checks: one of them) */
    double value;           /* its SI value */
    char message[256];      /* "soil.cohesion = -1 kPa: allowed 0 ≤ c ≤ 1000 kPa" */
} tt_issue;

/* Checks every field and every cross-field condition of docs/model.md §2 (b < B,
 * V_o > V_i for a turn, the Crosheck law refused, ...). Writes at most
 * max_issues issues and returns how many there are in total (0 = valid). */
size_t tt_scenario_validate(const tt_scenario *s, tt_issue *issues, size_t max_issues);

#endif
