/* test_export.c — :export and --plot -o: the format chosen by the file
 * name's extension, the refusals (messages byte for byte), what each
 * format holds (the batch results, then the curves or the stress field),
 * files that cannot be written (a folder, a FIFO nobody reads, a
 * read-only folder), and ~ in the calculator's file names. */
#include <errno.h>
#include <fcntl.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmocka.h>

#include "batch.h"
#include "export.h"
#include "figure.h"
#include "paths.h"

static char dir[64];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/tt-export-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[256];
    snprintf(cmd, sizeof cmd, "chmod -R u+w %s; rm -rf %s", dir, dir);
    return system(cmd) == 0 ? 0 : -1;
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *buf = malloc((size_t)n + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
    buf[n] = '\0';
    fclose(f);
    if (len)
        *len = (size_t)n;
    return buf;
}

static void refused(const char *name, const char *message)
{
    char err[512] = "";
    export_format fmt = EXPORT_SVG;
    assert_false(export_format_of(name, &fmt, err, sizeof err));
    if (strcmp(err, message) != 0)
        print_message("'%s':\n  got  %s\n  want %s\n", name, err, message);
    assert_string_equal(err, message);
}

static void test_format_by_extension(void **state)
{
    (void)state;
    static const struct { const char *name; export_format fmt; } ok[] = {
        { "fig8.svg", EXPORT_SVG }, { "FIG8.SVG", EXPORT_SVG }, { "a/b.c/fig.png", EXPORT_PNG },
        { "res.csv", EXPORT_CSV }, { "res.Json", EXPORT_JSON }, { "/tmp/x.y.json", EXPORT_JSON },
    };
    for (size_t k = 0; k < sizeof ok / sizeof ok[0]; k++) {
        export_format fmt = (export_format)-1;
        char err[256] = "untouched";
        assert_true(export_format_of(ok[k].name, &fmt, err, sizeof err));
        assert_int_equal(fmt, ok[k].fmt);
    }
    refused("res.pdf", "'res.pdf': .pdf is not a format trackturn writes; name the file .svg, .png "
                       "(drawn by gnuplot), .csv or .json");
    refused("x.tar.gz", "'x.tar.gz': .gz is not a format trackturn writes; name the file .svg, .png "
                        "(drawn by gnuplot), .csv or .json");
    refused("fig", "'fig': no extension to choose the format by; name the file .svg, .png (drawn by "
                   "gnuplot), .csv or .json");
    refused("out.d/", "'out.d/': no extension to choose the format by; name the file .svg, .png (drawn "
                      "by gnuplot), .csv or .json");
    refused(".svg", "'.svg': no extension to choose the format by; name the file .svg, .png (drawn by "
                    "gnuplot), .csv or .json");
    refused("fig.", "'fig.': . is not a format trackturn writes; name the file .svg, .png (drawn by "
                    "gnuplot), .csv or .json");
}

typedef struct {
    tt_scenario s;
    tt_result r;
    figure fig;
} plot_fixture;

static plot_fixture *fixture(figure_kind kind)
{
    plot_fixture *p = calloc(1, sizeof *p);
    assert_non_null(p);
    tt_scenario_default(&p->s);
    assert_int_equal(tt_evaluate(&p->s, &p->r), TT_OK);
    if (kind != FIGURE_TOP)
        assert_int_equal(figure_build_with(kind, &p->s, &p->r, NULL, 21, &p->fig), TT_OK);
    return p;
}

/* The batch results of the default scenario, as --format csv|json writes them. */
static char *batch_results(cli_format format)
{
    static batch_job job;
    memset(&job, 0, sizeof job);
    tt_scenario_default(&job.base);
    job.scenario_name = "default";
    job.format = format;
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    FILE *err = fopen("/dev/null", "w");
    assert_non_null(out);
    assert_non_null(err);
    assert_int_equal(batch_run(&job, out, err), 0);
    fclose(out);
    fclose(err);
    return buf;
}

static void test_csv_results_then_curves(void **state)
{
    (void)state;
    plot_fixture *p = fixture(FIGURE_SLIP);
    char path[128], err[512] = "";
    snprintf(path, sizeof path, "%s/res.csv", dir);
    export_plot plot = { .scenario = &p->s, .scenario_name = "default", .result = &p->r, .fig = &p->fig };
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_OK);
    char *text = slurp(path, NULL), *want = batch_results(CLI_FORMAT_CSV);
    /* the results exactly as batch mode writes them, a blank line, the curves */
    assert_memory_equal(text, want, strlen(want));
    const char *curves = text + strlen(want);
    assert_true(strncmp(curves, "\nseries,point,slip ratio σ_o,moment (kN·m)\n", 44) == 0);
    size_t rows = 0;
    for (const char *c = curves + 1; *c; c++)
        rows += *c == '\n';
    assert_int_equal(rows, 1 + 6 * 21 + 2);          /* header, 6 curves of 21 points, 2 markers */
    assert_non_null(strstr(curves, "\n\"M_o, Z0 = 8 cm\",1,0.05,"));
    assert_non_null(strstr(curves, "\noperating point,outer,0.45,"));
    free(text);
    free(want);
    free(p);
}

static void test_json_results_and_curves(void **state)
{
    (void)state;
    plot_fixture *p = fixture(FIGURE_TORQUE);
    char path[128], err[512] = "";
    snprintf(path, sizeof path, "%s/res.JSON", dir);
    export_plot plot = { .scenario = &p->s, .scenario_name = "default", .result = &p->r, .fig = &p->fig };
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_OK);
    char *text = slurp(path, NULL), *want = batch_results(CLI_FORMAT_JSON);
    assert_true(strncmp(text, "{\"results\": ", 12) == 0);
    /* the batch JSON object, whole, then the plot */
    want[strlen(want) - 1] = '\0';                    /* its final newline */
    assert_memory_equal(text + 12, want, strlen(want));
    assert_non_null(strstr(text, ",\n  \"plot\": {\"kind\": \"torque\""));
    assert_non_null(strstr(text, "\"coincides_with\": \"T_o outer\""));
    assert_non_null(strstr(text, "\"markers\": [{\"label\": \"operating point\", \"track\": \"outer\""));
    assert_string_equal(text + strlen(text) - 3, "\n}\n");
    /* balanced braces and brackets outside strings: a well-formed document */
    int depth = 0;
    bool in_str = false;
    for (const char *c = text; *c; c++) {
        if (in_str) {
            if (*c == '\\') c++;
            else if (*c == '"') in_str = false;
            continue;
        }
        if (*c == '"') in_str = true;
        else if (*c == '{' || *c == '[') depth++;
        else if (*c == '}' || *c == ']') { depth--; assert_true(depth >= 0); }
    }
    assert_int_equal(depth, 0);
    free(text);
    free(want);
    free(p);
}

static void test_top_view_exports(void **state)
{
    (void)state;
    plot_fixture *p = fixture(FIGURE_TOP);
    export_plot plot = { .scenario = &p->s, .scenario_name = "default", .result = &p->r, .fig = NULL };
    char path[128], err[512] = "";
    snprintf(path, sizeof path, "%s/top.svg", dir);
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_OK);
    char *svg = slurp(path, NULL);
    assert_true(strncmp(svg, "<?xml", 5) == 0);
    assert_non_null(strstr(svg, "C (vehicle centre)"));
    assert_non_null(strstr(svg, "O (turning centre)"));
    assert_non_null(strstr(svg, ">heading</text>"));
    assert_non_null(strstr(svg, "class=\"colour-scale\""));
    assert_non_null(strstr(svg, " (kPa)</tspan>"));
    assert_string_equal(svg + strlen(svg) - 7, "</svg>\n");
    free(svg);
    snprintf(path, sizeof path, "%s/top.csv", dir);
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_OK);
    char *csv = slurp(path, NULL);
    const char *field = strstr(csv, "\n\ntrack,X from O (m),Y forward (m),tau_x (kPa)\nouter,");
    assert_non_null(field);
    free(csv);
    /* no valid operating point: refused, nothing written */
    p->r.status = TT_ERR_INVALID;
    snprintf(path, sizeof path, "%s/none.svg", dir);
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_ERR_INVALID);
    assert_string_equal(err, "the top view needs a valid operating point (is the scenario valid?)");
    assert_int_equal(access(path, F_OK), -1);
    free(p);
}

static void test_refusals_write_nothing(void **state)
{
    (void)state;
    plot_fixture *p = fixture(FIGURE_SLIP);
    export_plot plot = { .scenario = &p->s, .scenario_name = "default", .result = &p->r, .fig = &p->fig };
    char path[128], err[512];
    /* a refused name: nothing written, not even a temporary */
    snprintf(path, sizeof path, "%s/res.pdf", dir);
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_ERR_INVALID);
    assert_int_equal(access(path, F_OK), -1);
    /* a folder of the name: refused, the folder stays */
    snprintf(path, sizeof path, "%s/folder.svg", dir);
    assert_int_equal(mkdir(path, 0755), 0);
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_ERR_IO);
    assert_non_null(strstr(err, "folder.svg"));
    struct stat sb;
    assert_int_equal(stat(path, &sb), 0);
    assert_true(S_ISDIR(sb.st_mode));
    /* a FIFO nobody reads: refused at once, not a hang; it stays a FIFO */
    snprintf(path, sizeof path, "%s/pipe.csv", dir);
    assert_int_equal(mkfifo(path, 0644), 0);
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_ERR_IO);
    assert_non_null(strstr(err, "pipe.csv"));
    assert_int_equal(stat(path, &sb), 0);
    assert_true(S_ISFIFO(sb.st_mode));
    /* a folder that does not exist */
    snprintf(path, sizeof path, "%s/no/such/fig.svg", dir);
    assert_int_equal(export_write(path, &plot, err, sizeof err), TT_ERR_IO);
    assert_non_null(strstr(err, "no/such/fig.svg"));
    /* a read-only folder (root may write anywhere: then there is nothing to refuse) */
    char ro[96];
    snprintf(ro, sizeof ro, "%s/ro", dir);
    assert_int_equal(mkdir(ro, 0555), 0);
    snprintf(path, sizeof path, "%s/fig.svg", ro);
    tt_status st = export_write(path, &plot, err, sizeof err);
    if (geteuid() != 0) {
        assert_int_equal(st, TT_ERR_IO);
        assert_non_null(strstr(err, "fig.svg"));
        assert_int_equal(access(path, F_OK), -1);
    } else {
        assert_int_equal(st, TT_OK);
        print_message("running as root: the read-only folder is writable; its refusal not exercised\n");
    }
    free(p);
}

static void test_tilde_expansion(void **state)
{
    (void)state;
    char out[4096], err[512];
    const char *home = getenv("HOME");
    char *saved = home ? strdup(home) : NULL;
    setenv("HOME", "/home/teacher", 1);
    assert_int_equal(paths_expand_user("~/fig8.svg", out, sizeof out, err, sizeof err), TT_OK);
    assert_string_equal(out, "/home/teacher/fig8.svg");
    assert_int_equal(paths_expand_user("~", out, sizeof out, err, sizeof err), TT_OK);
    assert_string_equal(out, "/home/teacher");
    assert_int_equal(paths_expand_user("plots/~x.svg", out, sizeof out, err, sizeof err), TT_OK);
    assert_string_equal(out, "plots/~x.svg");
    assert_int_equal(paths_expand_user("~root/x.svg", out, sizeof out, err, sizeof err), TT_OK);
    assert_string_equal(out, "/root/x.svg");
    assert_int_equal(paths_expand_user("~no-such-user-tt/x.svg", out, sizeof out, err, sizeof err),
                     TT_ERR_INVALID);
    assert_string_equal(err, "'~no-such-user-tt/x.svg': there is no user 'no-such-user-tt' to expand "
                             "~no-such-user-tt to");
    char small[16];
    assert_int_equal(paths_expand_user("~/a-rather-long-name.svg", small, sizeof small, err, sizeof err),
                     TT_ERR_INVALID);
    assert_string_equal(err, "'~/a-rather-long-name.svg': the expanded name is longer than 15 bytes");
    if (saved) {
        setenv("HOME", saved, 1);
        free(saved);
    } else {
        unsetenv("HOME");
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_format_by_extension),
        cmocka_unit_test(test_csv_results_then_curves),
        cmocka_unit_test(test_json_results_and_curves),
        cmocka_unit_test(test_top_view_exports),
        cmocka_unit_test(test_refusals_write_nothing),
        cmocka_unit_test(test_tilde_expansion),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
