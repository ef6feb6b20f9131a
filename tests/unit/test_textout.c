/* test_textout.c — text shown to people is shown, not obeyed: escapes
 * and controls visible, invalid UTF-8 as \xNN, glyphs kept or spelt in
 * ASCII, UTF-8 sequences cut between writes put back together. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "textout.h"

/* What `parts` written one fputs each come out as. */
static char *through(bool ascii, const char *const *parts)
{
    static char *buf;
    size_t len;
    free(buf);
    buf = NULL;
    FILE *mem = open_memstream(&buf, &len);
    assert_non_null(mem);
    FILE *t = textout_open(mem, ascii);
    assert_non_null(t);
    for (size_t i = 0; parts[i]; i++) {
        fputs(parts[i], t);
        fflush(t);      /* each part its own write: sequences get cut */
    }
    assert_int_equal(fclose(t), 0);
    fclose(mem);
    return buf;
}

static void test_controls_shown_not_obeyed(void **state)
{
    (void)state;
    const char *osc[] = { "name \x1b]0;owned\x07 end\n", NULL };
    assert_string_equal(through(false, osc), "name \\x1b]0;owned\\x07 end\n");
    const char *keep[] = { "a\tb\r\nc\n", NULL };
    assert_string_equal(through(false, keep), "a\tb\r\nc\n");
    const char *del_c1[] = { "x\x7f y\xc2\x9b[2J\n", NULL };       /* DEL and C1 CSI */
    assert_string_equal(through(false, del_c1), "x\\x7f y\\xc2\\x9b[2J\n");
}

static void test_invalid_utf8_escaped(void **state)
{
    (void)state;
    const char *latin1[] = { "caf\xe9 ok\n", NULL };
    assert_string_equal(through(false, latin1), "caf\\xe9 ok\n");
    const char *overlong[] = { "\xc0\xaf|\xed\xa0\x80|\n", NULL };
    assert_string_equal(through(false, overlong), "\\xc0\\xaf|\\xed\\xa0\\x80|\n");
    const char *unfinished[] = { "end \xe2\x89", NULL };           /* cut at the very end */
    assert_string_equal(through(false, unfinished), "end \\xe2\\x89");
}

static void test_glyphs_kept_or_spelt(void **state)
{
    (void)state;
    const char *phi[] = { "φ = 13°, ≤ 1 kN·m\n", NULL };
    assert_string_equal(through(false, phi), "φ = 13°, ≤ 1 kN·m\n");
    assert_string_equal(through(true, phi), "phi = 13deg, <= 1 kN*m\n");
    /* a sequence cut between two writes is one glyph again */
    const char *cut[] = { "\xcf", "\x86 and \xe2\x89", "\xa4\n", NULL };
    assert_string_equal(through(false, cut), "φ and ≤\n");
    assert_string_equal(through(true, cut), "phi and <=\n");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_controls_shown_not_obeyed),
        cmocka_unit_test(test_invalid_utf8_escaped),
        cmocka_unit_test(test_glyphs_kept_or_spelt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
