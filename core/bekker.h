/* bekker.h — extension E2 (Bekker sinkage, compaction resistance) and
 * E3 (slip-sinkage). */
#ifndef TT_BEKKER_H
#define TT_BEKKER_H

#include <stddef.h>
#include "status.h"
#include "scenario.h"

/* E2/E3: sinkage z0 = (p / (k_c/b + k_phi))^(1/n), n = n0 + n1*slip.
 * TT_ERR_INVALID if k_c/b + k_phi <= 0 or n <= 0. */
tt_status tt_bekker_sinkage(const tt_soil *soil, double pressure, double width, double slip,
                            double *sinkage);
/* E2: compaction resistance R_c = b (k_c/b + k_phi) z0^(n+1) / (n+1), N. */
double tt_bekker_compaction_resistance(const tt_soil *soil, double width, double sinkage, double slip);

#define TT_BEKKER_SMALL_SINKAGE 0.005    /* m: below this a Bekker sinkage gets a note */

/* E2 plausibility: when a Bekker sinkage is below TT_BEKKER_SMALL_SINKAGE,
 * writes a one-line warning into buf and returns its length; else 0. */
int tt_bekker_sinkage_note(double sinkage, char *buf, size_t len);

#endif
