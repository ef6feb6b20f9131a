/* fuzz_units.c — libFuzzer harness for "number [unit]" parsing, as every
 * field, :set, --set, preset and CSV value is read: the first byte picks
 * the quantity, the rest is the text. On success the value is finite and
 * writing it back (exactly, in SI) and reading that again gives the same
 * double; on failure the reason is said. No crash, no leak. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 256)
        return 0;
    const tt_quantity q = (tt_quantity)(data[0] % TT_Q_CHOICE);   /* the numeric quantities */
    char text[260];
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    double v = 0;
    char err[256] = "";
    if (tt_units_parse(q, text, &v, err, sizeof err) != TT_OK) {
        if (!err[0])
            abort();
        return 0;
    }
    if (!isfinite(v))
        abort();
    char back[128];
    tt_units_format_exact(back, sizeof back, q, v);
    double again = 0;
    if (tt_units_parse(q, back, &again, err, sizeof err) != TT_OK || memcmp(&again, &v, sizeof v) != 0)
        abort();
    return 0;
}
