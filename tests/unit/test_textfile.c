/* test_textfile.c — bounded whole-file reading refuses what is not a
 * regular file without blocking (a FIFO with no writer would hang a
 * blocking open forever), follows symlinks, and bounds the size. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "textfile.h"

static char dir[64];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/tt-textfile-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    const char *names[] = { "fifo", "plain", "link", "big" };
    char p[128];
    for (size_t i = 0; i < 4; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        unlink(p);
    }
    return rmdir(dir);
}

static tt_status read_it(const char *name, size_t max, char *err, size_t errlen, char **data)
{
    char p[128];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    size_t len;
    *data = NULL;
    return tt_textfile_read(p, max, data, &len, err, errlen);
}

static void test_fifo_refused_without_blocking(void **state)
{
    (void)state;
    char p[128], err[256], want[256], *data;
    snprintf(p, sizeof p, "%s/fifo", dir);
    assert_int_equal(mkfifo(p, 0600), 0);
    alarm(5);   /* a blocking open would hang: let the test fail instead */
    assert_int_equal(read_it("fifo", 100, err, sizeof err, &data), TT_ERR_IO);
    alarm(0);
    snprintf(want, sizeof want, "%s: not a regular file", p);
    assert_string_equal(err, want);
    assert_null(data);
}

static void test_directory_refused(void **state)
{
    (void)state;
    char err[256], want[256];
    size_t len;
    char *data = NULL;
    assert_int_equal(tt_textfile_read(dir, 100, &data, &len, err, sizeof err), TT_ERR_IO);
    snprintf(want, sizeof want, "%s: a directory, not a file", dir);
    assert_string_equal(err, want);
}

static void test_symlink_followed_and_size_bounded(void **state)
{
    (void)state;
    char p[128], l[128], err[256], *data;
    snprintf(p, sizeof p, "%s/plain", dir);
    snprintf(l, sizeof l, "%s/link", dir);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs("[scenario]\nname = x\n", f);
    fclose(f);
    assert_int_equal(symlink(p, l), 0);
    assert_int_equal(read_it("link", 100, err, sizeof err, &data), TT_OK);
    assert_string_equal(data, "[scenario]\nname = x\n");
    free(data);
    assert_int_equal(read_it("plain", 10, err, sizeof err, &data), TT_ERR_FORMAT);
    assert_non_null(strstr(err, "file too large (more than 10 bytes)"));
}

static void test_text_check(void **state)
{
    (void)state;
    const char *why = NULL;
    static const struct { const char *s; size_t bad; const char *why; } cases[] = {
        { "plain ascii\twith a tab", 22, NULL },
        { "\xcf\x86 \xe2\x89\xa4 \xf0\x9f\x9a\x9c", 10, NULL },   /* phi, <=, a tractor */
        { "ab\x1b[2J", 2, "control character" },
        { "x\x7f", 1, "control character" },
        { "x\xc2\x9b", 1, "control character" },            /* C1 CSI */
        { "caf\xe9", 3, "invalid UTF-8" },
        { "\xc0\xaf", 0, "invalid UTF-8" },                  /* overlong '/' */
        { "\xed\xa0\x80", 0, "invalid UTF-8" },              /* a surrogate */
        { "\xf4\x90\x80\x80", 0, "invalid UTF-8" },          /* past U+10FFFF */
        { "ok\xe2\x89", 2, "invalid UTF-8" },                 /* cut short */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        why = NULL;
        const size_t n = strlen(cases[i].s);
        assert_int_equal(tt_text_check(cases[i].s, n, &why), cases[i].why ? cases[i].bad : n);
        if (cases[i].why)
            assert_string_equal(why, cases[i].why);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fifo_refused_without_blocking),
        cmocka_unit_test(test_directory_refused),
        cmocka_unit_test(test_symlink_followed_and_size_bounded),
        cmocka_unit_test(test_text_check),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
