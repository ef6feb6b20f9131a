/* bekker.c — extension E2 (Bekker pressure-sinkage, compaction
 * resistance) and E3 (slip-sinkage). Not part of the paper's model: the
 * paper takes the sinkage Z_0 as a measured input. */
#include "bekker.h"

#include <math.h>
#include <stdio.h>

/* E3: the sinkage exponent rises with slip, n = n0 + n1*|slip| (Ding et
 * al. 2011 form). The slip ratio is clipped into [0, 1] so that a skid
 * ratio or a reverse-driven track's slip (both may be negative or reach 1)
 * never gives an exponent outside the range the soil data describe. */
static double effective_exponent(const tt_soil *soil, double slip)
{
    double s = fabs(slip);
    if (!(s <= 1.0))            /* also catches NaN */
        s = 1.0;
    return soil->sinkage_exponent + soil->sinkage_exponent_slip * s;
}

/* k_c/b + k_phi: the width-scaled sinkage modulus of Bekker's law. */
static double sinkage_modulus(const tt_soil *soil, double width)
{
    return soil->k_c / width + soil->k_phi;
}

tt_status tt_bekker_sinkage(const tt_soil *soil, double pressure, double width, double slip,
                            double *sinkage)
{
    if (!soil || !sinkage || !(width > 0.0) || !isfinite(width) || !(pressure >= 0.0)
        || !isfinite(pressure))
        return TT_ERR_INVALID;
    double n = effective_exponent(soil, slip);
    double k = sinkage_modulus(soil, width);
    if (!(n > 0.0) || !isfinite(n) || !(k > 0.0) || !isfinite(k))
        return TT_ERR_INVALID;
    /* E2: p = (k_c/b + k_phi) z0^n  =>  z0 = (p/(k_c/b + k_phi))^(1/n) */
    *sinkage = pow(pressure / k, 1.0 / n);
    return isfinite(*sinkage) ? TT_OK : TT_ERR_RANGE;
}

double tt_bekker_compaction_resistance(const tt_soil *soil, double width, double sinkage, double slip)
{
    if (!soil || !(width > 0.0) || !(sinkage > 0.0))
        return 0.0;
    double n = effective_exponent(soil, slip);
    double k = sinkage_modulus(soil, width);
    if (!(n > 0.0) || !(k > 0.0))
        return 0.0;
    /* E2: work of compacting a rut of width b to depth z0 per unit travel,
     * R_c = b ∫0^z0 (k_c/b + k_phi) z^n dz = b (k_c/b + k_phi) z0^(n+1)/(n+1) */
    return width * k * pow(sinkage, n + 1.0) / (n + 1.0);
}

int tt_bekker_sinkage_note(double sinkage, char *buf, size_t len)
{
    if (!(sinkage < TT_BEKKER_SMALL_SINKAGE)) {
        if (buf && len)
            buf[0] = '\0';
        return 0;
    }
    return snprintf(buf, len,
                    "Bekker sinkage is only %.2g mm: textbook k_c, k_phi, n come from plate tests "
                    "on drained soil and give implausibly small sinkage on wet paddy; "
                    "measure Z_0 or fit n, k_c, k_phi on the site",
                    sinkage * 1e3);
}
