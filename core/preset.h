/* preset.h — scenario preset files: INI text (read with inih) in, INI text
 * out, atomic saving (outfile.h), and name -> path resolution over explicit
 * folders.
 *
 * Format (docs/presets.md):
 *
 *   [scenario]            name, description, source, format = 1
 *   [vehicle] [soil] [turn] [model]
 *   mass = 3400 kg        section + key = the parameter key "vehicle.mass"
 *   [uncertainty]         optional: one standard deviation per input (spread.h)
 *   soil.cohesion = 0.5 kPa          soil.shear_modulus = 0.5 cm, uniform
 *
 * Loading never half-applies: the result is written only when the whole
 * file is valid. The core does not read the environment: callers (tui/paths)
 * find the user's and the shipped preset folders. */
#ifndef TT_PRESET_H
#define TT_PRESET_H

#include <stdbool.h>
#include <stddef.h>
#include "outfile.h"
#include "status.h"
#include "scenario.h"
#include "spread.h"

#define TT_PRESET_FORMAT     1
#define TT_PRESET_MAX_BYTES  (64 * 1024) /* larger files are refused */
#define TT_PRESET_MAX_LINE   196         /* bytes per line, without the line end (inih's buffer) */
#define TT_PRESET_META_MAX   160         /* bytes of name / description / source */
#define TT_PRESET_NAME_MAX   256         /* bytes of a preset's name (its file name without
                                            .ini) with the NUL: a file name has at most 255 */
#define TT_PRESET_MAX_KEYS   64          /* >= rows of the key table */
#define TT_PRESET_MAX_ERRORS 8           /* messages kept; count goes on */
#define TT_PRESET_MESSAGE    400

/* What a file says about its scenario besides the values themselves:
 * [scenario] name, description, source, and the inputs' uncertainties
 * ([uncertainty]); saving writes all of it back. */
typedef struct {
    char name[TT_PRESET_META_MAX + 1];
    char description[TT_PRESET_META_MAX + 1];
    char source[TT_PRESET_META_MAX + 1];
    tt_spread_set spreads;
} tt_preset_meta;

typedef struct {
    tt_scenario scenario;
    tt_preset_meta meta;
    bool given[TT_PRESET_MAX_KEYS]; /* per key-table row: set by the file */
    int line[TT_PRESET_MAX_KEYS];   /* its line number (0 = not in the file) */
    bool bare[TT_PRESET_MAX_KEYS];  /* a number without a unit where the key is shown in
                                       another unit than SI (read as SI: see tt_preset_bare_note) */
} tt_preset;

typedef struct {
    size_t count;                    /* errors found (may exceed those kept) */
    char message[TT_PRESET_MAX_ERRORS][TT_PRESET_MESSAGE]; /* "file:line: message" */
} tt_preset_errors;

/* Parse preset text of `len` bytes (need not be NUL-terminated; NUL bytes
 * are an error). `origin` names it in messages ("presets/x.ini"). Omitted
 * keys take the built-in default. On success fills *out; on any error
 * leaves *out untouched, fills *errors and returns TT_ERR_FORMAT (or
 * TT_ERR_NO_MEMORY). errors may be NULL. */
tt_status tt_preset_parse(const char *data, size_t len, const char *origin, tt_preset *out,
                          tt_preset_errors *errors);

/* Read and parse a file (at most TT_PRESET_MAX_BYTES). TT_ERR_IO when it
 * cannot be read ("path: No such file or directory" in errors). */
tt_status tt_preset_load(const char *path, tt_preset *out, tt_preset_errors *errors);

/* Keys that matter in the loaded scenario (tt_param_is_active) but that
 * the file did not set, so they took the built-in default (the optional
 * turn.sinkage_inner is never listed). Writes up to max rows into
 * keys (may be NULL) and returns how many there are. */
size_t tt_preset_defaulted(const tt_preset *p, const tt_param **keys, size_t max);
/* The same as text: "vehicle.mass, soil.k_c" ("" when none). */
int tt_preset_defaulted_text(const tt_preset *p, char *buf, size_t len);

/* The i-th (0, 1, ...) value the file gave as a bare number where the key
 * is shown in another unit, which is read as SI:
 * "soil.cohesion = 5 (line 12) is 5 Pa (no unit given: read as SI; type
 * 5kPa for kilopascal)". False when there is no i-th. */
bool tt_preset_bare_note(const tt_preset *p, size_t i, char *buf, size_t len);

/* Whether two scenarios agree exactly in every key (and sinkage_inner_given). */
bool tt_preset_same_scenario(const tt_scenario *a, const tt_scenario *b);

/* A canonical preset text: every key, each with a comment (meaning, unit,
 * accepted units, range, where the built-in default comes from), values
 * that read back exactly. *text is malloc'ed; free() it. meta may be NULL. */
tt_status tt_preset_format_canonical(const tt_scenario *s, const tt_preset_meta *meta, char **text,
                                     size_t *len);

/* Patch existing preset text: only values that differ from s (or meta) are
 * rewritten, missing keys that differ from the default are added at the end
 * of their section; comments, order and spacing stay. *text is malloc'ed. */
tt_status tt_preset_patch_text(const char *old, size_t oldlen, const tt_scenario *s,
                               const tt_preset_meta *meta, char **text, size_t *len);

/* Save as: a canonical file at path (outfile.h: atomic, links and devices
 * kept). expect (may be NULL): the stamp of the file the caller agreed to
 * replace, or one with exists = false for "only if there is none yet";
 * TT_ERR_CONFLICT when the file is no longer that. */
tt_status tt_preset_save_as(const char *path, const tt_scenario *s, const tt_preset_meta *meta,
                            const tt_file_stamp *expect, char *err, size_t errlen);

/* Save over a preset: patch it (only changed values rewritten; comments,
 * order and spacing stay), or write a canonical file when there is none.
 * expect (may be NULL): the stamp at load; TT_ERR_CONFLICT when the file
 * changed since (someone else's edit is never overwritten). TT_ERR_FORMAT
 * when the comments and layout cannot be kept (err says why): nothing is
 * written, and a caller that asked may then tt_preset_save_as. TT_ERR_IO
 * when it is not a regular file. *patched (may be NULL): the file was
 * patched rather than created. */
tt_status tt_preset_save(const char *path, const tt_scenario *s, const tt_preset_meta *meta,
                         const tt_file_stamp *expect, bool *patched, char *err, size_t errlen);

/* A preset reference is a path when it contains '/' or ends in ".ini";
 * otherwise it is a name looked up in the folders. */
bool tt_preset_is_path(const char *ref);

/* "shipped:NAME" names the shipped preset NAME even when a user preset of
 * the same name shadows it. */
#define TT_PRESET_SHIPPED_PREFIX "shipped:"

/* The name that means the built-in default scenario (tt_scenario_default)
 * wherever a preset name is taken, before any file of that name. */
#define TT_PRESET_DEFAULT "default"

/* Resolve a name (or path) to a readable file: user_dir/NAME.ini first,
 * then shipped_dir/NAME.ini (either dir may be NULL); "shipped:NAME" looks
 * in shipped_dir only. A path is used as it is. TT_ERR_IO with a message
 * naming the places looked in. */
tt_status tt_preset_resolve(const char *ref, const char *user_dir, const char *shipped_dir, char *path,
                            size_t pathlen, char *err, size_t errlen);

/* Whether the name ref resolves to a user preset that shadows a shipped
 * one of the same name (then "shipped:NAME" still reaches the shipped one,
 * and front ends say so). false for paths and "shipped:" references. */
bool tt_preset_shadows(const char *ref, const char *user_dir, const char *shipped_dir);

#endif
