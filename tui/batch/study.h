/* study.h — batch mode at one operating point: the sensitivity of the
 * results to every input that acts (--sensitivity [RESULT]) and the
 * propagation of the inputs' spreads (--uncertain, a preset's
 * [uncertainty]) by Monte Carlo, as table, CSV or JSON.
 *
 * CSV: the sensitivity table (one row per input that acts: key, value,
 * unit, e_<result>..., d_<result>..., e_err_<result>..., d_err_<result>...,
 * scheme, step), and/or the uncertainty table (one row per result: result,
 * unit, value, mean, sd, q05, q95, mean_lin, sd_lin, n, se_mean); with both,
 * the second follows the first after an empty line. SI units. */
#ifndef TT_STUDY_H
#define TT_STUDY_H

#include <stdio.h>
#include "batch.h"

/* Returns 0; EX_USAGE for a RESULT that does not exist in this scenario;
 * EX_DATAERR when the point itself is invalid or has no steady turn, or
 * a spread does not fit; EX_OSERR without memory. Failed samples and rows
 * are counted in the output and reported on err. */
int study_run(const batch_job *job, FILE *out, FILE *err);

#endif
