/* batch_write.h — the three batch output formats (table, csv, json),
 * written point by point so a large grid never has to sit in memory. */
#ifndef TT_BATCH_WRITE_H
#define TT_BATCH_WRITE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "batch.h"

#define BATCH_MAX_ISSUES 8

typedef enum {
    BATCH_POINT_OK,        /* evaluated (result valid; status may be TT_ERR_ACCURACY) */
    BATCH_POINT_INVALID,   /* failed validation: issues say why */
    BATCH_POINT_NO_TURN,   /* predicted kinematics: no steady turn exists (message) */
    BATCH_POINT_FAILED     /* the core failed (message) */
} batch_point_kind;

typedef struct {
    size_t index;                      /* 0-based, row-major over the sweeps */
    double swept[CLI_MAX_SWEEPS];      /* the swept values, SI */
    tt_scenario scenario;
    batch_point_kind kind;
    tt_status status;
    tt_result result;
    size_t nissues;                    /* total; at most BATCH_MAX_ISSUES kept */
    tt_issue issues[BATCH_MAX_ISSUES];
    char message[512];
} batch_point;

typedef struct {
    FILE *out;
    const batch_job *job;
    bool predicted;     /* add the E4 columns slip_outer, skid_inner, offset_s0, T_eq_outer, T_eq_inner */
    bool loads;         /* add the load-transfer columns W_outer, W_inner, load_centre, pressure_model
                           (batch_loads_in_play) */
    size_t written;     /* points written so far */
    bool ascii;         /* table text in its ASCII spelling (a terminal that is not UTF-8) */
    /* set before batch_write_end when a signal stopped the run: the file
     * says it holds `written` of `planned` points (CSV and table: a last
     * line "# interrupted after ..."; JSON: "interrupted" and a note) */
    bool interrupted;
    size_t planned;
} batch_writer;

/* Whether the job moves load off the paper's W/2 uniform: a CG height or
 * offset, a pressure model other than uniform, or a sweep over one of
 * them (docs/model.md §12). */
bool batch_loads_in_play(const batch_job *job);

/* "interrupted after 3 of 10 points: this file holds only those" (done:
 * "3 of 10 points"): the words a partial file ends with (CSV and table
 * after "# ", JSON in its notes). */
void batch_interrupted_text(const char *done, char *buf, size_t len);

/* The opening of every JSON document of a job: "{", program, version and
 * the scenario (name, file, source), up to and with the "},\n" after it. */
void batch_json_head(FILE *f, const batch_job *job);

void batch_write_begin(batch_writer *w);
void batch_write_point(batch_writer *w, const batch_point *pt);
void batch_write_end(batch_writer *w);
/* The table's first lines: program, scenario name and file, source. */
void batch_write_title(FILE *f, const batch_job *job);

/* The result columns of CSV output, in order: the paper's model and E5
 * (turning_radius ... rel_error), then the last BATCH_E4_COLUMNS, written
 * only with predicted kinematics (slip_outer ... T_eq_inner). The names
 * :explain and --explain take. */
#define BATCH_E4_COLUMNS 5
const char *const *batch_result_columns(size_t *count);

/* The change of a result against a baseline, in % of the baseline's
 * magnitude: 100 (now - base)/|base| (the sign says which way the value
 * moved); NAN when base is 0 and now is not. */
double batch_change_percent(double now, double base);

/* One CSV field: as it is, or in double quotes (quotes doubled) when it
 * holds a comma, a quote or a newline. */
void batch_csv_text(FILE *out, const char *s);

/* Shortest "%.{15,16,17}g" text that reads back as exactly v, C locale.
 * Non-finite values give "" (the core never returns them; belt and braces). */
int batch_format_number(char *buf, size_t len, double v);
/* The same, written to f. */
void batch_put_number(FILE *f, double v);
/* A JSON number, or null when not finite (strings: json.h). */
void batch_json_number(FILE *f, double v);

void batch_put_padded(FILE *f, const char *s, int width, bool right, bool ascii);

/* The i-th note about the inputs the user gave (--set, --sweep) that do
 * not act in the job's scenario: "turn.skid_inner does not act in this
 * scenario: only a general turn has ..." into buf. false when there is no
 * i-th note. Batch prints them on stderr, JSON carries them. */
bool batch_input_note(const batch_job *job, size_t i, char *buf, size_t len);

#endif
