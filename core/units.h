/* units.h — parse and format "number unit" values per physical quantity.
 *
 * Everything inside the core is SI. Users type and read display units:
 * "4.14 kPa", "13 deg", "2.5 cm", "3.4 t", "56 rpm". Numbers are always
 * parsed and printed in the C locale (a '.' decimal point), whatever
 * LC_NUMERIC says, so presets and CSV are portable. */
#ifndef TT_UNITS_H
#define TT_UNITS_H

#include <stdbool.h>
#include <stddef.h>
#include "status.h"

/* Standard gravity, m/s^2 (CGPM 1901): weight = mass * TT_GRAVITY. The one
 * definition the model and its defaults use. */
#define TT_GRAVITY 9.80665

typedef enum {
    TT_Q_RATIO,          /* dimensionless: slip, exponent, friction coefficient (accepts "%") */
    TT_Q_LENGTH,         /* m   (mm, cm, m, km, in, ft) */
    TT_Q_MASS,           /* kg  (g, kg, t) */
    TT_Q_PRESSURE,       /* Pa  (Pa, kPa, MPa, bar, psi) */
    TT_Q_ANGLE,          /* rad (rad, deg, °) */
    TT_Q_ANGULAR_SPEED,  /* rad/s (rad/s, rpm, deg/s) */
    TT_Q_SPEED,          /* m/s (m/s, km/h, mm/s) */
    TT_Q_UNIT_WEIGHT,    /* N/m^3 (N/m3, kN/m3) */
    TT_Q_FORCE,          /* N (N, kN) */
    TT_Q_MOMENT,         /* N·m (N*m, Nm, kN*m, kNm) */
    TT_Q_POWER,          /* W (W, kW) */
    TT_Q_KC,             /* Bekker k_c: N/m^(n+1) (kN/m^(n+1) accepted as "kN") */
    TT_Q_KPHI,           /* Bekker k_phi: N/m^(n+2) (kN/m^(n+2) accepted as "kN") */
    TT_Q_CHOICE,         /* an enumerated word (not a number) */
    TT_Q_COUNT
} tt_quantity;

/* The SI unit's printable name for a quantity ("m", "Pa", "rad/s", "" for ratio). */
const char *tt_units_si_name(tt_quantity q);

/* Factor that turns one `unit` of quantity q into SI (e.g. "kPa" -> 1000).
 * Returns TT_ERR_UNIT when the unit is not one of q's. Case-sensitive
 * where SI needs it (mm vs Mm); whitespace is not allowed inside. */
tt_status tt_units_factor(tt_quantity q, const char *unit, double *factor);

/* (Parameters are not called si_value: <signal.h> defines that as a macro.)
 * Parse "number [unit]" (leading/trailing blanks allowed, unit optional: then SI)
 * into an SI value. Rejects trailing junk, NaN, infinity, empty text.
 * On error, if err != NULL, writes a short reason ("unknown unit 'kpa' for
 * a pressure; use Pa, kPa, MPa, bar or psi"). */
tt_status tt_units_parse(tt_quantity q, const char *text, double *value_si,
                         char *err, size_t errlen);

/* Format an SI value in `unit` (NULL or "" = SI) with `digits` significant
 * digits, e.g. "4.14 kPa". C locale. Returns the length written (like snprintf). */
int tt_units_format(char *buf, size_t len, tt_quantity q, double value_si,
                    const char *unit, int digits);

/* Format an SI value so that parsing it back gives exactly the same double
 * ("%.17g" shortest round-trip, SI unit appended). */
int tt_units_format_exact(char *buf, size_t len, tt_quantity q, double value_si);

/* The accepted unit names of q for messages and docs: "Pa, kPa, MPa, bar or psi"
 * ("no unit or %" for a ratio). Returns the length written (like snprintf). */
int tt_units_list(tt_quantity q, char *buf, size_t len);

/* Format v (SI) in `unit` with the fewest significant digits (15..17) that
 * parse back to exactly v; falls back to tt_units_format_exact (SI) when the
 * display unit cannot represent v exactly. For files that must round-trip
 * but stay readable ("4.14 kPa" rather than "4140 Pa"). */
int tt_units_format_roundtrip(char *buf, size_t len, tt_quantity q, double v, const char *unit);

/* ---- a number written without its unit ------------------------------------
 * A bare number is SI everywhere (":set", --set, --sweep, --uncertain,
 * presets, field-check CSV); where the value is shown in another unit the
 * front ends say how they read it, in these words. */

/* The unit written after the number of "number [unit]" text, without the
 * blanks around it, into unit ("" when there is none). false when text
 * does not start with a plain number (then unit is ""). */
bool tt_units_written(const char *text, char *unit, size_t len);

/* How a number typed without a unit was read, for a quantity q shown in
 * `unit`: "no unit given: read as SI; type 4.14kPa for kilopascal", with
 * `typed` (the number as written: "4.14", or "2:8:1" for a sweep) before
 * the unit to type. false (buf "") when `unit` is empty or SI itself:
 * then a bare number means what it shows and nothing needs saying. */
bool tt_units_no_unit_hint(tt_quantity q, const char *unit, const char *typed, char *buf, size_t len);

/* The note for a value typed as a bare number: "4.14 Pa (no unit given:
 * read as SI; type 4.14kPa for kilopascal)". false (buf "") when text
 * carries a unit, is not a plain number, is 0 (the same in every unit), or
 * tt_units_no_unit_hint has nothing to say. */
bool tt_units_bare_number_note(tt_quantity q, const char *unit, const char *text, char *buf, size_t len);

#endif
