/* test_tui_history.c — the undo ring of the calculator (tui/app/history.c)
 * and the explain page's ASCII form (textw_render over explain.c's text):
 * steps come back in order, a new change drops what was undone, the ring
 * keeps the last HISTORY_MAX steps, loads own their documents, the status
 * text names what changed. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explain.h"
#include "history.h"
#include "model.h"
#include "textw.h"

static tt_scenario with_cohesion(double c)
{
    tt_scenario s;
    tt_scenario_default(&s);
    s.soil.cohesion = c;
    return s;
}

static void test_undo_redo_order(void **state)
{
    (void)state;
    static history_list h;
    history_init(&h);
    assert_null(history_undo(&h));
    assert_null(history_redo(&h));
    for (int i = 0; i < 5; i++) {
        history_step st = { .before = with_cohesion(1000.0 * i), .after = with_cohesion(1000.0 * (i + 1)) };
        history_push(&h, &st);
    }
    assert_int_equal(history_can_undo(&h), 5);
    for (int i = 4; i >= 0; i--) {
        const history_step *st = history_undo(&h);
        assert_non_null(st);
        assert_true(st->before.soil.cohesion == 1000.0 * i);
    }
    assert_null(history_undo(&h));
    assert_int_equal(history_can_redo(&h), 5);
    const history_step *st = history_redo(&h);
    assert_true(st->after.soil.cohesion == 1000.0);
    /* a new change drops the four steps still undone */
    history_step nw = { .before = with_cohesion(1000.0), .after = with_cohesion(7.0) };
    history_push(&h, &nw);
    assert_int_equal(history_can_redo(&h), 0);
    assert_int_equal(history_can_undo(&h), 2);
    history_free(&h);
}

static void test_ring_keeps_the_last(void **state)
{
    (void)state;
    static history_list h;
    history_init(&h);
    for (int i = 0; i < HISTORY_MAX + 57; i++) {
        history_step st = { .before = with_cohesion(i), .after = with_cohesion(i + 1) };
        /* loads own their documents: the ring frees the dropped ones (ASan/valgrind check) */
        if (i % 10 == 0) {
            st.doc_before = calloc(1, sizeof(history_doc));
            st.doc_after = calloc(1, sizeof(history_doc));
        }
        history_push(&h, &st);
    }
    assert_int_equal(history_can_undo(&h), HISTORY_MAX);
    int expect = HISTORY_MAX + 56;
    for (const history_step *st; (st = history_undo(&h)); expect--)
        assert_true(st->before.soil.cohesion == expect);
    assert_int_equal(expect, 56);   /* the oldest 57 are gone */
    history_free(&h);
}

static void test_describe(void **state)
{
    (void)state;
    tt_scenario a, b;
    tt_scenario_default(&a);
    b = a;
    b.soil.cohesion = 5000;
    char t[300];
    history_describe(&b, &a, t, sizeof t);
    assert_string_equal(t, "soil.cohesion 5 kPa → 4.14 kPa");
    assert_ptr_equal(history_single_change(&a, &b), tt_param_find("soil.cohesion"));
    b.turn.mode = TT_MODE_PIVOT;
    history_describe(&a, &b, t, sizeof t);
    assert_string_equal(t, "soil.cohesion 4.14 kPa → 5 kPa and turn.mode brake → pivot");
    assert_null(history_single_change(&a, &b));
    b.vehicle.mass = 4000;
    b.turn.sinkage = 0.1;
    history_describe(&a, &b, t, sizeof t);
    assert_string_equal(t, "4 values (vehicle.mass, soil.cohesion, turn.mode, …)");
}

/* LC_ALL=C: the explain pages through the calculator's transliteration are
 * plain ASCII, with the spellings the guide uses. */
static void test_explain_ascii(void **state)
{
    (void)state;
    static explain_page pg;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    size_t n = 0;
    const char *const *names = explain_names(&n);
    for (size_t i = 0; i < n; i++) {
        char err[600];
        if (explain_build(&s, &r, names[i], ":explain", &pg, err, sizeof err) != TT_OK) continue;   /* E4 ones */
        for (size_t k = 0; k < pg.n; k++) {
            char out[1024];
            textw_render(pg.line[k].text, false, out, sizeof out);
            for (const unsigned char *p = (const unsigned char *)out; *p; p++)
                if (*p >= 0x80) fail_msg("%s: non-ASCII byte in '%s'", names[i], out);
        }
    }
    assert_int_equal(explain_build(&s, &r, "Md_outer", ":explain", &pg, NULL, 0), TT_OK);
    char *text = explain_text(&pg, NULL), out[8192];
    textw_render(text, false, out, sizeof out);
    free(text);
    assert_non_null(strstr(out, "N_phi = tan^2(45deg + phi/2) = tan^2(51.5deg) = 1.580"));
    assert_non_null(strstr(out, "2 c Z_0 sqrt(N_phi) = 2 * 4.14 kPa * 0.08 m * sqrt(1.580)"));
    assert_non_null(strstr(out, "M_d = F_p L^2/4 = 922.3 N/m * (1.5 m)^2/4 = 518.8 N*m"));
    assert_int_equal(explain_build(&s, &r, "MT_outer", ":explain", &pg, NULL, 0), TT_OK);
    text = explain_text(&pg, NULL);
    textw_render(text, false, out, sizeof out);
    free(text);
    assert_non_null(strstr(out, "M_T = integral y tau cos delta dA"));
    assert_non_null(strstr(out, "-b/2 <= x <= b/2"));
    assert_non_null(strstr(out, "|M_T| <= tau_max b L^2/4"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_undo_redo_order),
        cmocka_unit_test(test_ring_keeps_the_last),
        cmocka_unit_test(test_describe),
        cmocka_unit_test(test_explain_ascii),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
