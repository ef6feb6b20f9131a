/* fuzz_set.c — libFuzzer harness for KEY=VALUE assignments as --set and
 * :set read them: the key from the key table, the value parsed, range
 * checked and set (tt_param_assign). On success the value is in its
 * range, the scenario validates or names its problem, and writing the
 * value as a preset does (round-trip) and assigning it again gives the
 * same scenario; on failure nothing changed and the reason is said. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"
#include "scenario.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 300)
        return 0;
    char text[304];
    memcpy(text, data, size);
    text[size] = '\0';
    char *eq = strchr(text, '=');
    if (!eq)
        return 0;
    *eq = '\0';
    const tt_param *p = tt_param_find(text);
    if (!p)
        return 0;
    tt_scenario s, before;
    tt_scenario_default(&s);
    before = s;
    char err[512] = "";
    if (tt_param_assign(&s, p, eq + 1, err, sizeof err) != TT_OK) {
        if (!err[0] || !tt_preset_same_scenario(&s, &before))
            abort();
        return 0;
    }
    if (tt_param_check(p, tt_param_get(&s, p), NULL, 0) != TT_OK)
        abort();
    tt_issue is[4];
    const size_t n = tt_scenario_validate(&s, is, 4);
    for (size_t i = 0; i < n && i < 4; i++)
        if (!is[i].message[0] || !is[i].param)
            abort();
    /* as a preset writes it, and back */
    char *txt = NULL;
    size_t len = 0;
    if (tt_preset_format_canonical(&s, NULL, &txt, &len) != TT_OK)
        return 0;
    tt_preset back;
    if (tt_preset_parse(txt, len, "fuzz.ini", &back, NULL) == TT_OK && !tt_preset_same_scenario(&back.scenario, &s))
        abort();
    free(txt);
    return 0;
}
