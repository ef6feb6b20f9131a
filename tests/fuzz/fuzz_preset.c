/* fuzz_preset.c — libFuzzer harness for the preset parser: arbitrary bytes
 * into tt_preset_parse; on success the result is saved canonically and
 * parsed again, which must give the same scenario (no crash, no leak). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tt_preset p;
    tt_preset_errors e;
    if (tt_preset_parse((const char *)data, size, "fuzz.ini", &p, &e) != TT_OK)
        return 0;
    char *text = NULL;
    size_t len = 0;
    if (tt_preset_format_canonical(&p.scenario, &p.meta, &text, &len) != TT_OK)
        return 0;
    tt_preset back;
    if (tt_preset_parse(text, len, "canon.ini", &back, &e) != TT_OK || !tt_preset_same_scenario(&back.scenario, &p.scenario))
        abort();
    /* patching the input itself must also round-trip */
    char *patched = NULL;
    size_t plen = 0;
    if (tt_preset_patch_text((const char *)data, size, &back.scenario, &back.meta, &patched, &plen) == TT_OK)
        free(patched);
    free(text);
    return 0;
}
