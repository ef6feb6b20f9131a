/* canvas.h — a terminal-independent drawing surface for the plots.
 *
 * A grid of w x h character cells. Graphics go into sub-pixels: 2 x 4 per
 * cell as Unicode braille (U+2800..U+28FF) when utf8 is set, 1 x 1 per cell
 * otherwise (ASCII fallback: the cell shows a mark character chosen by the
 * colour index, so monochrome ASCII curves stay distinguishable). Text and
 * single glyphs go into a text layer that covers the graphics of its cell.
 * Every cell carries one colour index (-1 = default colour); the last
 * drawing in a cell sets it.
 *
 * Nothing here needs curses, so the canvas is unit-tested directly and the
 * interactive UI (tui/app/plots.c) only copies finished cells into a WINDOW. */
#ifndef TT_CANVAS_H
#define TT_CANVAS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct {
    int w, h;            /* cells */
    bool utf8;           /* braille sub-pixels and non-ASCII text allowed */
    uint8_t *dots;       /* w*h: braille dot mask; in ASCII mode the mark of the
                            cell (1 = the mark of its colour index) */
    uint32_t *text;      /* w*h: code point of the text layer, 0 = none */
    signed char *color;  /* w*h: colour index, -1 = default */
    int share_colors;    /* ASCII mode: colours 0..share_colors-1 share a cell
                            (0 after canvas_init: the last drawing wins) */
} canvas;

/* Allocate a w x h canvas (w, h >= 1). Returns false when out of memory
 * (the canvas is then empty and canvas_free is still safe). */
bool canvas_init(canvas *c, int w, int h, bool utf8);
void canvas_free(canvas *c);
void canvas_clear(canvas *c);

/* Sub-pixel resolution: 2w x 4h (braille) or w x h (ASCII). */
int canvas_px_width(const canvas *c);
int canvas_px_height(const canvas *c);
/* Sub-pixels per cell horizontally and vertically. */
int canvas_px_per_col(const canvas *c);
int canvas_px_per_row(const canvas *c);

/* Set one sub-pixel (x right, y down; outside the canvas is ignored). In
 * ASCII mode a cell that holds the mark of another of the share_colors
 * keeps it on odd columns, so two curves through the same cells both
 * show ("#o#o"), as braille shows both dots. */
void canvas_dot(canvas *c, int x, int y, int color);
/* Straight line between two sub-pixels, both ends included. */
void canvas_line(canvas *c, int x0, int y0, int x1, int y1, int color);
/* The same, with the ASCII mark its cells show in ASCII mode (a printable
 * character; braille mode draws dots as canvas_line). */
void canvas_line_mark(canvas *c, int x0, int y0, int x1, int y1, int color, char mark);
/* Whether a cell is blank: no text, no dots. */
bool canvas_blank(const canvas *c, int col, int row);

/* One glyph (a Unicode code point) into the text layer of a cell; in
 * ASCII mode it is replaced by its ASCII stand-in (box drawing -> | - +). */
void canvas_put(canvas *c, int col, int row, uint32_t cp, int color);
/* UTF-8 text from (col, row) to the right, clipped at the edge. In ASCII
 * mode non-ASCII code points are shown as a close ASCII stand-in
 * (σ -> s, · -> *, Greek -> Latin, others -> '?'). Returns the cells used. */
int canvas_text(canvas *c, int col, int row, const char *utf8, int color);

/* Number of cells canvas_text needs for a UTF-8 string on a canvas that
 * is (utf8_canvas) or is not UTF-8: one per code point, or the length of
 * its ASCII spelling (textw.h: "sigma_o", "kN*m"). */
int canvas_text_width(bool utf8_canvas, const char *utf8);

/* The cell as a NUL-terminated UTF-8 string (at most 4 bytes + NUL) and
 * its colour index. A blank cell gives " ". */
void canvas_cell(const canvas *c, int col, int row, char out[5], int *color);
/* A whole row as UTF-8 (for tests and plain-text output); returns bytes written. */
size_t canvas_row(const canvas *c, int row, char *buf, size_t len);

/* The mark a set sub-pixel of this colour index shows in ASCII mode. */
char canvas_ascii_mark(int color);
/* The ASCII stand-in for a code point (used for text in ASCII mode). */
char canvas_ascii_fallback(uint32_t cp);

#endif
