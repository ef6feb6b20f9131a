/* test_canvas.c — the braille/ASCII drawing surface. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "canvas.h"

static void test_sizes(void **state)
{
    (void)state;
    canvas c;
    assert_true(canvas_init(&c, 10, 3, true));
    assert_int_equal(canvas_px_width(&c), 20);
    assert_int_equal(canvas_px_height(&c), 12);
    canvas_free(&c);
    assert_true(canvas_init(&c, 10, 3, false));
    assert_int_equal(canvas_px_width(&c), 10);
    assert_int_equal(canvas_px_height(&c), 3);
    canvas_free(&c);
    assert_false(canvas_init(&c, 0, 3, true));
    canvas_free(&c); /* safe on a failed init */
}

static void test_braille_dots(void **state)
{
    (void)state;
    canvas c;
    char cell[5];
    int color;
    assert_true(canvas_init(&c, 2, 1, true));
    canvas_cell(&c, 0, 0, cell, &color);
    assert_string_equal(cell, " ");
    assert_int_equal(color, -1);

    canvas_dot(&c, 0, 0, 3);           /* dot 1 -> U+2801 */
    canvas_cell(&c, 0, 0, cell, &color);
    assert_string_equal(cell, "\xe2\xa0\x81");
    assert_int_equal(color, 3);

    canvas_dot(&c, 1, 3, 3);           /* + dot 8 -> U+2881 */
    canvas_cell(&c, 0, 0, cell, NULL);
    assert_string_equal(cell, "\xe2\xa2\x81");

    /* all eight dots of the second cell: U+28FF */
    for (int y = 0; y < 4; y++)
        for (int x = 2; x < 4; x++)
            canvas_dot(&c, x, y, 1);
    canvas_cell(&c, 1, 0, cell, NULL);
    assert_string_equal(cell, "\xe2\xa3\xbf");

    /* outside: ignored, nothing else changes */
    canvas_dot(&c, -1, 0, 1);
    canvas_dot(&c, 4, 0, 1);
    canvas_dot(&c, 0, 4, 1);
    canvas_cell(&c, 0, 0, cell, NULL);
    assert_string_equal(cell, "\xe2\xa2\x81");

    canvas_clear(&c);
    canvas_cell(&c, 1, 0, cell, &color);
    assert_string_equal(cell, " ");
    assert_int_equal(color, -1);
    canvas_free(&c);
}

static void test_line_horizontal_and_diagonal(void **state)
{
    (void)state;
    canvas c;
    char row[64];
    assert_true(canvas_init(&c, 4, 1, true));
    canvas_line(&c, 0, 0, 7, 0, 0);    /* top row of dots across 4 cells: dots 1+4 = U+2809 */
    canvas_row(&c, 0, row, sizeof row);
    assert_string_equal(row, "\xe2\xa0\x89\xe2\xa0\x89\xe2\xa0\x89\xe2\xa0\x89");
    canvas_free(&c);

    /* ASCII: a diagonal from corner to corner sets exactly the diagonal */
    assert_true(canvas_init(&c, 4, 4, false));
    canvas_line(&c, 0, 0, 3, 3, 1);
    for (int r = 0; r < 4; r++) {
        char expect[5] = "    ";
        expect[r] = 'o';               /* colour 1 -> second ASCII mark */
        canvas_row(&c, r, row, sizeof row);
        assert_string_equal(row, expect);
    }
    /* reversed end points draw the same cells */
    canvas_clear(&c);
    canvas_line(&c, 3, 3, 0, 0, 0);
    canvas_row(&c, 2, row, sizeof row);
    assert_string_equal(row, "  * ");
    /* absurd coordinates are refused rather than looped over */
    canvas_line(&c, -100000000, 0, 100000000, 0, 0);
    canvas_free(&c);
}

static void test_text_layer(void **state)
{
    (void)state;
    canvas c;
    char row[64];
    assert_true(canvas_init(&c, 8, 1, true));
    canvas_line(&c, 0, 0, 15, 3, 2);
    assert_int_equal(canvas_text(&c, 1, 0, "σ_o kN·m", 5), 7);   /* clipped at the edge */
    canvas_row(&c, 0, row, sizeof row);
    /* the first cell keeps its braille, the text covers the rest */
    assert_memory_equal(row + 3, "σ_o kN·", strlen("σ_o kN·"));
    int color;
    char cell[5];
    canvas_cell(&c, 2, 0, cell, &color);
    assert_string_equal(cell, "_");
    assert_int_equal(color, 5);
    assert_int_equal(canvas_text_width(true, "kN·m"), 4);
    assert_int_equal(canvas_text_width(false, "σ_o kN·m"), 12);   /* "sigma_o kN*m" */
    canvas_free(&c);

    /* ASCII mode: text takes the one ASCII spelling of every other text */
    assert_true(canvas_init(&c, 14, 1, false));
    canvas_text(&c, 0, 0, "σ_o kN·m", -1);
    canvas_row(&c, 0, row, sizeof row);
    assert_string_equal(row, "sigma_o kN*m  ");
    canvas_free(&c);
    assert_int_equal(canvas_ascii_fallback(0x2502), '|');
    assert_int_equal(canvas_ascii_fallback(0x4E00), '?');
}

static void test_row_buffer_too_small(void **state)
{
    (void)state;
    canvas c;
    char row[7];
    assert_true(canvas_init(&c, 5, 1, true));
    canvas_text(&c, 0, 0, "ab", 0);
    canvas_dot(&c, 8, 0, 0);           /* sub-pixel 8 = the last cell */
    /* "ab  " fits in 4 bytes + NUL, the braille cell (3 more bytes) does not */
    assert_int_equal(canvas_row(&c, 0, row, sizeof row), 4);
    assert_string_equal(row, "ab  ");
    canvas_free(&c);
}

/* ASCII: two curves through the same cells both show, alternately, when
 * their colours share cells; otherwise the last drawing wins. */
static void test_ascii_shared_cells(void **state)
{
    (void)state;
    canvas c;
    char row[64];
    assert_true(canvas_init(&c, 8, 1, false));
    canvas_line_mark(&c, 0, 0, 7, 0, 0, '#');
    canvas_line_mark(&c, 0, 0, 7, 0, 1, 'o');
    canvas_row(&c, 0, row, sizeof row);
    assert_string_equal(row, "oooooooo");
    canvas_free(&c);
    assert_true(canvas_init(&c, 8, 1, false));
    c.share_colors = 2;
    canvas_line_mark(&c, 0, 0, 7, 0, 0, '#');
    canvas_line_mark(&c, 0, 0, 7, 0, 1, 'o');
    canvas_line_mark(&c, 0, 0, 3, 0, 1, 'o');   /* the same curve again: its own cells */
    canvas_line_mark(&c, 5, 0, 5, 0, 5, ':');   /* a colour outside the shared ones: drawn over */
    canvas_row(&c, 0, row, sizeof row);
    assert_string_equal(row, "o#o#o:o#");
    canvas_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sizes),
        cmocka_unit_test(test_braille_dots),
        cmocka_unit_test(test_line_horizontal_and_diagonal),
        cmocka_unit_test(test_text_layer),
        cmocka_unit_test(test_row_buffer_too_small),
        cmocka_unit_test(test_ascii_shared_cells),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
