/* fieldcheck_report.h — extension E6 front end: read measured runs from
 * CSV, compare with the model, print per-run table, MAPE per track and
 * the optional calibration. Used by batch --field-check FILE. */
#ifndef TT_FIELDCHECK_REPORT_H
#define TT_FIELDCHECK_REPORT_H

#include <stdint.h>
#include <stdio.h>
#include "fieldcheck.h"
#include "scenario.h"
#include "spread.h"

/* The inputs' spreads for the predicted 90 % band of each run (E6 with
 * uncertainty): NULL, or no spread, for none. */
typedef struct {
    const tt_spread_set *spreads;
    size_t samples;
    uint64_t seed;
} fieldcheck_bands;

/* format: "table", "csv" or "json". Returns a sysexits.h exit status and
 * writes errors (file:line: message) to err_stream. budget (may be NULL):
 * every solve of the report spends from it; when its cancel callback stops
 * the work, nothing is written and the status is 130 (interrupted). */
int fieldcheck_report_run(const char *csv_path, const tt_scenario *base, const fieldcheck_bands *bands,
                          const char *format, tt_budget *budget, FILE *out, FILE *err_stream);

/* The same report for runs already parsed (from a file, or entered in the
 * UI with :measure); csv_path names them in the output. d stays the
 * caller's. The interactive field check (tui :fieldcheck) prints the
 * "table" format into a memory stream and shows it. */
int fieldcheck_report_data(const tt_fieldcheck_data *d, const char *csv_path, const tt_scenario *base,
                           const fieldcheck_bands *bands, const char *format, tt_budget *budget, FILE *out,
                           FILE *err_stream);

/* The exit status of a report its budget's cancel callback stopped. */
#define FIELDCHECK_REPORT_INTERRUPTED 130

#endif
