/* test_tui_form.c — the curses-free parts of the terminal UI: layout at
 * many sizes, the parameter form, the key table (which the screen tests
 * and the help rely on), text width/ASCII fallback and the help text. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>

#include <curses.h>
#include <locale.h>
#include <string.h>

#include "fields.h"
#include "help.h"
#include "keys.h"
#include "layout.h"
#include "state.h"
#include "textw.h"

static bool inside(layout_rect r, int lines, int cols)
{
    return r.y >= 0 && r.x >= 0 && r.h > 0 && r.w > 0 && r.y + r.h <= lines && r.x + r.w <= cols;
}

static bool overlap(layout_rect a, layout_rect b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

static void test_layout_sizes(void **state)
{
    (void)state;
    for (int lines = 24; lines <= 80; lines += 7) {
        for (int cols = 80; cols <= 240; cols += 13) {
            layout l;
            layout_compute(lines, cols, false, &l);
            assert_false(l.too_small);
            layout_rect r[] = { l.title, l.params, l.results, l.plot, l.hint, l.status, l.keybar };
            size_t n = sizeof r / sizeof r[0];
            for (size_t i = 0; i < n; i++) {
                assert_true(inside(r[i], lines, cols));
                for (size_t j = i + 1; j < n; j++) assert_false(overlap(r[i], r[j]));
            }
            assert_true(l.plot.h >= 8);
            assert_true(l.results.h >= 10);
            assert_true(l.params.w >= 42);
        }
    }
}

static void test_layout_too_small(void **state)
{
    (void)state;
    layout l;
    layout_compute(23, 80, false, &l);
    assert_true(l.too_small);
    layout_compute(24, 79, false, &l);
    assert_true(l.too_small);
    layout_compute(20, 60, false, &l);
    assert_true(l.too_small);
    layout_compute(24, 80, false, &l);
    assert_false(l.too_small);
    assert_false(l.inline_hints);
    layout_compute(60, 200, false, &l);
    assert_true(l.inline_hints);
    /* the full-window plot: every row but the status line, at every size */
    for (int lines = 24; lines <= 80; lines += 7) {
        for (int cols = 80; cols <= 240; cols += 13) {
            layout_compute(lines, cols, true, &l);
            assert_true(l.full_plot);
            assert_int_equal(l.plot.y, 0);
            assert_int_equal(l.plot.h, lines - 1);
            assert_int_equal(l.plot.w, cols);
            assert_int_equal(l.status.y, lines - 1);
            assert_int_equal(l.params.w * l.params.h + l.results.w * l.results.h + l.hint.h + l.keybar.h +
                             l.title.h, 0);
        }
    }
    layout_compute(20, 60, true, &l);
    assert_true(l.too_small);
}

static void test_fields_rows(void **state)
{
    (void)state;
    fields_form f;
    fields_init(&f);
    size_t np = 0;
    tt_param_table(&np);
    size_t headings = 0, params = 0;
    for (size_t i = 0; i < f.nrows; i++) {
        if (f.rows[i].param == NULL) headings++;
        else params++;
    }
    assert_int_equal(headings, TT_SECTION_COUNT);
    assert_int_equal(params, np);
    assert_non_null(fields_selected(&f));
    /* headings come first in each section, sections in order */
    assert_null(f.rows[0].param);
    assert_int_equal(f.rows[0].section, TT_SECTION_VEHICLE);
    assert_string_equal(fields_section_title(TT_SECTION_SOIL), "Soil");
}

static void test_fields_move_wraps(void **state)
{
    (void)state;
    fields_form f;
    fields_init(&f);
    const tt_param *first = fields_selected(&f);
    fields_move(&f, -1);
    const tt_param *last = fields_selected(&f);
    assert_ptr_not_equal(first, last);
    assert_ptr_equal(last, f.rows[f.nrows - 1].param);
    fields_move(&f, 1);
    assert_ptr_equal(fields_selected(&f), first);
    size_t np = 0;
    tt_param_table(&np);
    fields_move(&f, (int)np);   /* a full round */
    assert_ptr_equal(fields_selected(&f), first);
    const tt_param *c = tt_param_find("soil.cohesion");
    fields_select(&f, c);
    assert_ptr_equal(fields_selected(&f), c);
}

static void test_fields_scroll_keeps_selection_visible(void **state)
{
    (void)state;
    fields_form f;
    fields_init(&f);
    for (int h = 3; h <= 50; h += 4) {
        for (size_t k = 0; k < f.nrows + 3; k++) {
            fields_move(&f, (k % 5 == 0) ? -3 : 1);
            fields_scroll(&f, h);
            assert_true(f.selected >= f.top);
            assert_true(f.selected < f.top + (size_t)h);
        }
    }
}

static void test_fields_differs(void **state)
{
    (void)state;
    tt_scenario a, b;
    tt_scenario_default(&a);
    b = a;
    assert_false(fields_any_differs(&a, &b));
    const tt_param *p = tt_param_find("vehicle.mass");
    tt_param_set(&b, p, 3500);
    assert_true(fields_differs(p, &b, &a));
    assert_false(fields_differs(tt_param_find("soil.cohesion"), &b, &a));
    assert_true(fields_any_differs(&a, &b));
}

static void test_keys_required_bindings(void **state)
{
    (void)state;
    /* the bindings the brief and the screen tests rely on */
    assert_int_equal(keys_lookup(KEY_UP), KEYS_ACT_PREV_FIELD);
    assert_int_equal(keys_lookup('k'), KEYS_ACT_PREV_FIELD);
    assert_int_equal(keys_lookup(KEY_BTAB), KEYS_ACT_PREV_FIELD);
    assert_int_equal(keys_lookup(KEY_DOWN), KEYS_ACT_NEXT_FIELD);
    assert_int_equal(keys_lookup('j'), KEYS_ACT_NEXT_FIELD);
    assert_int_equal(keys_lookup('\t'), KEYS_ACT_NEXT_FIELD);
    assert_int_equal(keys_lookup('+'), KEYS_ACT_STEP_UP);
    assert_int_equal(keys_lookup('-'), KEYS_ACT_STEP_DOWN);
    assert_int_equal(keys_lookup('>'), KEYS_ACT_COARSE_UP);
    assert_int_equal(keys_lookup('<'), KEYS_ACT_COARSE_DOWN);
    assert_int_equal(keys_lookup('\r'), KEYS_ACT_EDIT);
    assert_int_equal(keys_lookup('p'), KEYS_ACT_PLOT_NEXT);
    assert_int_equal(keys_lookup('P'), KEYS_ACT_PLOT_PREV);
    assert_int_equal(keys_lookup(':'), KEYS_ACT_COMMAND);
    assert_int_equal(keys_lookup(KEY_F(1)), KEYS_ACT_HELP);
    assert_int_equal(keys_lookup('?'), KEYS_ACT_HELP);
    assert_int_equal(keys_lookup(KEY_F(2)), KEYS_ACT_SAVE);
    assert_int_equal(keys_lookup(0x13), KEYS_ACT_SAVE);
    assert_int_equal(keys_lookup(KEY_F(3)), KEYS_ACT_LOAD);
    assert_int_equal(keys_lookup(KEY_F(5)), KEYS_ACT_MODE);
    assert_int_equal(keys_lookup('m'), KEYS_ACT_MODE);
    assert_int_equal(keys_lookup(KEY_F(10)), KEYS_ACT_QUIT);
    assert_int_equal(keys_lookup('q'), KEYS_ACT_QUIT);
    assert_int_equal(keys_lookup(0x03), KEYS_ACT_INTERRUPT);
    assert_int_equal(keys_lookup('z'), KEYS_ACT_FULL_PLOT);
    assert_int_equal(keys_lookup('Z'), KEYS_ACT_NONE);
}

static void test_keys_table_consistent(void **state)
{
    (void)state;
    size_t n = 0;
    const keys_binding *t = keys_table(&n);
    assert_true(n > 0);
    for (size_t i = 0; i < n; i++) {
        for (size_t j = i + 1; j < n; j++) assert_int_not_equal(t[i].key, t[j].key);
        assert_true(t[i].action > KEYS_ACT_NONE && t[i].action < KEYS_ACT_COUNT);
    }
    for (int a = 1; a < KEYS_ACT_COUNT; a++) {
        char names[128];
        keys_names_for((keys_action)a, names, sizeof names);
        assert_true(names[0] != '\0');
        assert_true(keys_action_help((keys_action)a)[0] != '\0');
    }
    char names[128];
    keys_names_for(KEYS_ACT_EDIT, names, sizeof names);
    assert_string_equal(names, "Enter, e");   /* CR, LF and KEY_ENTER named once */
}

static void test_textw(void **state)
{
    (void)state;
    assert_int_equal(textw_width("ω_s"), 3);
    assert_int_equal(textw_width("kN·m"), 4);
    assert_int_equal(textw_prefix_bytes("ω_s", 1), strlen("ω"));
    assert_int_equal(textw_prefix_bytes("abc", 10), 3);
    char out[64];
    assert_string_equal(textw_render("0 ≤ φ < 60 deg", false, out, sizeof out), "0 <= phi < 60 deg");
    assert_string_equal(textw_render("ω_s kN·m", false, out, sizeof out), "w_s kN*m");
    assert_string_equal(textw_render("ω_s kN·m", true, out, sizeof out), "ω_s kN·m");
    char tiny[4];
    textw_render("ωωω", true, tiny, sizeof tiny);   /* never cuts a code point */
    assert_string_equal(tiny, "ω");
    textw_render("☃x", false, out, sizeof out);      /* unknown glyph: one '?' */
    assert_string_equal(out, "?x");
}

/* Text from outside the program (a file name) is shown, not obeyed:
 * controls in caret notation, bytes that are not UTF-8 as \xNN; text
 * already shown is shown the same again. */
static void test_textw_shown(void **state)
{
    (void)state;
    char out[128], again[128];
    assert_string_equal(textw_shown("evil\x1b[2Jname", true, out, sizeof out), "evil^[[2Jname");
    assert_int_equal(textw_width(out), 13);
    assert_string_equal(textw_shown("bad\xff" "byte\x7f", true, out, sizeof out), "bad\\xffbyte^?");
    assert_string_equal(textw_shown("c1\xc2\x9b" "x", true, out, sizeof out), "c1\\xc2\\x9bx");
    assert_string_equal(textw_shown("\xed\xa0\x80", true, out, sizeof out), "\\xed\\xa0\\x80");   /* a surrogate */
    assert_string_equal(textw_shown("σ_o\t", false, out, sizeof out), "sigma_o^I");
    assert_string_equal(textw_shown("σ_o\t", true, out, sizeof out), "σ_o^I");
    textw_shown("evil\x1b[2J\xff", true, out, sizeof out);
    assert_string_equal(textw_shown(out, true, again, sizeof again), out);
}

/* A text wrapped at a width breaks at the last blank that fits; a word
 * longer than the line is cut there. */
static void test_textw_line_bytes(void **state)
{
    (void)state;
    assert_int_equal(textw_line_bytes("short", 10), 5);
    assert_int_equal(textw_line_bytes("Write it anew? (y/n)", 10), strlen("Write it"));
    assert_int_equal(textw_line_bytes("σσσ σσσ", 5), strlen("σσσ"));
    assert_int_equal(textw_line_bytes("/a/very/long/path rest", 8), 8);
    assert_int_equal(textw_line_bytes("  indented words", 6), 6);   /* only leading blanks: cut */
}

/* Columns as the terminal counts them in a UTF-8 locale (wcwidth, as
 * curses does): a CJK character takes two, a combining mark none; in the
 * C locale every character counts one (they are shown escaped there). A
 * line with no room for one wide character still advances by it. */
static void test_textw_wide_characters(void **state)
{
    (void)state;
    if (!setlocale(LC_CTYPE, "C.UTF-8"))
        skip();
    assert_int_equal(textw_width("田んぼ"), 6);
    assert_int_equal(textw_width("e\xcc\x81t\xc3\xa9"), 3);        /* e + combining acute, t, é */
    assert_int_equal(textw_width_n("田んぼ", strlen("田")), 2);
    assert_int_equal(textw_prefix_bytes("田んぼ", 3), strlen("田"));  /* the second would need 4 */
    assert_int_equal(textw_prefix_bytes("田んぼ", 4), strlen("田ん"));
    assert_int_equal(textw_line_bytes("田んぼ", 1), strlen("田"));
    assert_int_equal(textw_width("σ_o kN·m …"), 10);
    char out[64];
    assert_int_equal(textw_cut("田んぼ.ini", 5, true, out, sizeof out), 5);
    assert_string_equal(out, "田ん…");
    setlocale(LC_CTYPE, "C");
    assert_int_equal(textw_width("田んぼ"), 3);
}

/* Every glyph the program can show has an ASCII spelling for a terminal
 * that is not UTF-8: every string literal of core/ and tui/ is checked
 * (comments are skipped), and the help text as built. */
static int unknown_glyphs_in(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    int bad = 0, lineno = 0;
    bool in_comment = false;
    char line[4096];
    while (fgets(line, sizeof line, f)) {
        lineno++;
        bool in_string = false;
        char lit[4096];
        size_t n = 0;
        for (size_t i = 0; line[i]; i++) {
            char c = line[i];
            if (in_comment) {
                if (c == '*' && line[i + 1] == '/') { in_comment = false; i++; }
                continue;
            }
            if (!in_string) {
                if (c == '/' && line[i + 1] == '*') { in_comment = true; i++; continue; }
                if (c == '/' && line[i + 1] == '/') break;
                if (c == '\'' && line[i + 1]) { i++; if (line[i] == '\\') i++; while (line[i] && line[i] != '\'') i++; continue; }
                if (c == '"') { in_string = true; n = 0; }
                continue;
            }
            if (c == '\\' && line[i + 1]) { i++; continue; }
            if (c == '"') {
                in_string = false;
                lit[n] = '\0';
                size_t at = textw_unknown(lit);
                if (at < n) {
                    print_error("%s:%d: no ASCII spelling for the glyph at \"%.12s\"\n", path, lineno, lit + at);
                    bad++;
                }
                continue;
            }
            if (n + 1 < sizeof lit) lit[n++] = c;
        }
    }
    fclose(f);
    return bad;
}

static void test_every_glyph_has_ascii(void **state)
{
    (void)state;
    static const char *const dirs[] = { "core", "tui", "tui/fig", "tui/batch", "tui/app" };
    int bad = 0, files = 0;
    for (size_t d = 0; d < sizeof dirs / sizeof dirs[0]; d++) {
        char dir[600];
        snprintf(dir, sizeof dir, "%s/%s", TT_SOURCE_DIR, dirs[d]);
        DIR *dp = opendir(dir);
        assert_non_null(dp);
        struct dirent *e;
        while ((e = readdir(dp)) != NULL) {
            size_t len = strlen(e->d_name);
            if (len < 3 || (strcmp(e->d_name + len - 2, ".c") != 0 && strcmp(e->d_name + len - 2, ".h") != 0))
                continue;
            char path[1200];
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            bad += unknown_glyphs_in(path);
            files++;
        }
        closedir(dp);
    }
    assert_true(files > 40);   /* it really read the sources */
    static help_text h;
    size_t nc = 0;
    const commands_entry *cmds = commands_table(&nc);
    help_build(&h, cmds, nc);
    for (size_t l = 0; l < h.n; l++) {
        size_t at = textw_unknown(h.line[l]);
        if (h.line[l][at]) {
            print_error("help line %zu: no ASCII spelling for \"%.12s\"\n", l, h.line[l] + at);
            bad++;
        }
    }
    assert_int_equal(bad, 0);
    assert_int_equal(textw_unknown("☃x"), 0);   /* and the check can fail */
    assert_int_equal(textw_unknown("1 − e^(−j/K)"), strlen("1 − e^(−j/K)"));
}

/* Cuts say so: "…" (ASCII "..."), never a silently shortened text. */
static void test_textw_cut(void **state)
{
    (void)state;
    char out[128];
    assert_int_equal(textw_cut("vehicle mass; each track", 30, true, out, sizeof out), 24);
    assert_string_equal(out, "vehicle mass; each track");
    assert_int_equal(textw_cut("vehicle mass; each track", 14, true, out, sizeof out), 14);
    assert_string_equal(out, "vehicle mass;…");
    assert_int_equal(textw_cut("vehicle mass; each track", 14, false, out, sizeof out), 14);
    assert_string_equal(out, "vehicle mas...");
    assert_int_equal(textw_cut("angle φ of friction", 10, false, out, sizeof out), 10);
    assert_string_equal(out, "angle p...");               /* measured after the ASCII spelling */
    assert_int_equal(textw_cut("abc", 1, true, out, sizeof out), 1);
    assert_string_equal(out, "…");
    assert_int_equal(textw_cut("abc", 0, true, out, sizeof out), 0);
    assert_string_equal(out, "");
}

/* Every label of the key table fits the 80-column parameter panel beside
 * its default value without a cut (abbreviated at most), and never
 * passes its room at any width. */
static void test_labels_fit_80_columns(void **state)
{
    (void)state;
    size_t n = 0;
    const tt_param *t = tt_param_table(&n);
    tt_scenario s;
    tt_scenario_default(&s);
    for (size_t k = 0; k < n; k++) {
        char value[96], out[160];
        if (t[k].quantity == TT_Q_CHOICE)
            snprintf(value, sizeof value, "%s", "");
        else
            tt_param_format_number(&t[k], tt_param_get(&s, &t[k]), value, sizeof value);
        /* ui_params.c at 80 columns: label room 26 - the value's width (20 for choices) */
        int room = t[k].quantity == TT_Q_CHOICE ? 20 : 26 - textw_width(value);
        for (int utf8 = 0; utf8 < 2; utf8++) {
            int used = fields_label_fit(&t[k], room, utf8, out, sizeof out);
            assert_true(used <= room);
            if (strstr(out, utf8 ? "…" : "..."))
                print_message("%s: '%s' cut in %d columns\n", t[k].key, out, room);
            assert_null(strstr(out, utf8 ? "…" : "..."));
        }
        for (int w = 0; w < 40; w++)
            assert_true(fields_label_fit(&t[k], w, true, out, sizeof out) <= w);
    }
    char out[160];
    fields_label_fit(tt_param_find("soil.shear_modulus"), 22, true, out, sizeof out);
    assert_string_equal(out, "Shear deform. modulus");
}

static void test_plot_view_names(void **state)
{
    (void)state;
    app_view v;
    assert_true(state_view_parse("top", &v));
    assert_int_equal(v, APP_VIEW_TOPVIEW);
    assert_true(state_view_parse("topview", &v));
    assert_int_equal(v, APP_VIEW_TOPVIEW);
    assert_string_equal(state_view_name(APP_VIEW_TORQUE), "torque");
    assert_false(state_view_parse("field", &v));
}

/* The words of s, one blank between them. */
static void words_of(const char *s, char *out, size_t len)
{
    size_t o = 0;
    for (const char *p = s; *p && o + 1 < len; p++)
        if (*p != ' ' || (o > 0 && out[o - 1] != ' ' && p[1] && p[1] != ' ')) out[o++] = *p;
    while (o > 0 && out[o - 1] == ' ') o--;
    out[o] = '\0';
}

/* Wrapped at a width, every help line fits it as shown, a row goes on at
 * its hang column, and its words are all there in order. */
static void test_help_wrapped(void **state)
{
    (void)state;
    static help_text h, w;
    size_t nc = 0;
    const commands_entry *cmds = commands_table(&nc);
    help_build(&h, cmds, nc);
    const int widths[] = { 78, 60, 200 };
    for (size_t k = 0; k < sizeof widths / sizeof widths[0]; k++)
        for (int utf8 = 0; utf8 <= 1; utf8++) {
            help_wrap(&h, widths[k], utf8, &w);
            assert_true(w.n >= h.n && w.n < HELP_MAX_LINES);
            if (widths[k] == 200) assert_int_equal(w.n, h.n);   /* wide: nothing to wrap */
            size_t j = 0;
            for (size_t i = 0; i < h.n; i++) {
                char shown[2 * HELP_LINE_LEN], want[2 * HELP_LINE_LEN], joined[4 * HELP_LINE_LEN] = "", got[4 * HELP_LINE_LEN];
                textw_render(h.line[i], utf8, shown, sizeof shown);
                words_of(shown, want, sizeof want);
                do {
                    assert_true(j < w.n);
                    assert_true(textw_width(w.line[j]) <= widths[k]);
                    if (joined[0]) assert_int_equal(strspn(w.line[j], " "), h.hang[i]);
                    snprintf(joined + strlen(joined), sizeof joined - strlen(joined), "%s ", w.line[j]);
                    words_of(joined, got, sizeof got);
                    j++;
                } while (strlen(got) < strlen(want));
                assert_string_equal(got, want);
            }
            assert_int_equal(j, w.n);
        }
    /* the row of :set, wrapped at 78, goes on under its description */
    help_wrap(&h, 78, true, &w);
    bool found = false;
    for (size_t j = 0; j + 1 < w.n && !found; j++)
        if (strncmp(w.line[j], "  :set KEY=VALUE ", 17) == 0) {
            assert_string_equal(w.line[j], "  :set KEY=VALUE     e.g. :set soil.cohesion=12kPa (no unit: SI, not the shown");
            assert_string_equal(w.line[j + 1], "                     unit)");
            found = true;
        }
    assert_true(found);
}

static void test_help_lists_every_key(void **state)
{
    (void)state;
    static help_text h;
    size_t nc = 0;
    const commands_entry *cmds = commands_table(&nc);
    help_build(&h, cmds, nc);
    assert_true(h.n > 30 && h.n < HELP_MAX_LINES);
    /* every row of the command table it was given */
    for (size_t c = 0; c < nc; c++) {
        bool found = false;
        for (size_t l = 0; l < h.n && !found; l++) found = strstr(h.line[l], cmds[c].usage) != NULL;
        assert_true(found);
    }
    size_t n = 0;
    const keys_binding *t = keys_table(&n);
    for (size_t i = 0; i < n; i++) {
        bool found = false;
        for (size_t l = 0; l < h.n && !found; l++) found = strstr(h.line[l], t[i].name) != NULL;
        assert_true(found);
    }
    bool eq20 = false, ext = false;
    for (size_t l = 0; l < h.n; l++) {
        if (strstr(h.line[l], "(20)")) eq20 = true;
        if (strstr(h.line[l], "Extensions")) ext = true;
    }
    assert_true(eq20);
    assert_true(ext);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_layout_sizes),
        cmocka_unit_test(test_layout_too_small),
        cmocka_unit_test(test_fields_rows),
        cmocka_unit_test(test_fields_move_wraps),
        cmocka_unit_test(test_fields_scroll_keeps_selection_visible),
        cmocka_unit_test(test_fields_differs),
        cmocka_unit_test(test_keys_required_bindings),
        cmocka_unit_test(test_keys_table_consistent),
        cmocka_unit_test(test_textw),
        cmocka_unit_test(test_textw_shown),
        cmocka_unit_test(test_textw_line_bytes),
        cmocka_unit_test(test_textw_wide_characters),
        cmocka_unit_test(test_every_glyph_has_ascii),

        cmocka_unit_test(test_textw_cut),
        cmocka_unit_test(test_labels_fit_80_columns),
        cmocka_unit_test(test_plot_view_names),
        cmocka_unit_test(test_help_lists_every_key),
        cmocka_unit_test(test_help_wrapped),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
