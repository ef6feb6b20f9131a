/* test_tui_form.c — the curses-free parts of the terminal UI: layout at
 * many sizes, the parameter form, the key table (which the screen tests
 * and the help rely on), text width/ASCII fallback and the help text. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <curses.h>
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
            layout_compute(lines, cols, &l);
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
    layout_compute(23, 80, &l);
    assert_true(l.too_small);
    layout_compute(24, 79, &l);
    assert_true(l.too_small);
    layout_compute(20, 60, &l);
    assert_true(l.too_small);
    layout_compute(24, 80, &l);
    assert_false(l.too_small);
    assert_false(l.inline_hints);
    layout_compute(60, 200, &l);
    assert_true(l.inline_hints);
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
        cmocka_unit_test(test_plot_view_names),
        cmocka_unit_test(test_help_lists_every_key),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
