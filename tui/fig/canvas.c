/* canvas.c — braille/ASCII drawing surface (canvas.h). */
#include "canvas.h"
#include "textw.h"

#include <stdlib.h>
#include <string.h>

/* Braille dot bits by sub-pixel position (column 0..1, row 0..3):
 * dots 1-2-3-7 down the left column, 4-5-6-8 down the right. */
static const uint8_t braille_bit[4][2] = {
    { 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 }
};

/* ASCII mode: the mark of a set cell, by colour index, so that series in
 * a monochrome ASCII plot still differ. */
static const char ascii_marks[] = "*o+x#%@&=-:";

char canvas_ascii_mark(int color)
{
    int k = color < 0 ? 0 : color % (int)(sizeof ascii_marks - 1);
    return ascii_marks[k];
}

bool canvas_init(canvas *c, int w, int h, bool utf8)
{
    memset(c, 0, sizeof *c);
    if (w < 1 || h < 1)
        return false;
    size_t n = (size_t)w * (size_t)h;
    c->dots = calloc(n, sizeof *c->dots);
    c->text = calloc(n, sizeof *c->text);
    c->color = malloc(n * sizeof *c->color);
    if (!c->dots || !c->text || !c->color) {
        canvas_free(c);
        return false;
    }
    c->w = w;
    c->h = h;
    c->utf8 = utf8;
    memset(c->color, -1, n);
    return true;
}

void canvas_free(canvas *c)
{
    free(c->dots);
    free(c->text);
    free(c->color);
    memset(c, 0, sizeof *c);
}

void canvas_clear(canvas *c)
{
    size_t n = (size_t)c->w * (size_t)c->h;
    if (n == 0)
        return;
    memset(c->dots, 0, n * sizeof *c->dots);
    memset(c->text, 0, n * sizeof *c->text);
    memset(c->color, -1, n);
}

int canvas_px_per_col(const canvas *c) { return c->utf8 ? 2 : 1; }
int canvas_px_per_row(const canvas *c) { return c->utf8 ? 4 : 1; }
int canvas_px_width(const canvas *c) { return c->w * canvas_px_per_col(c); }
int canvas_px_height(const canvas *c) { return c->h * canvas_px_per_row(c); }

static signed char clamp_color(int color)
{
    return (signed char)(color < -1 ? -1 : color > 127 ? 127 : color);
}

/* One sub-pixel; in ASCII mode the cell shows mark (1: by colour). */
static void dot_mark(canvas *c, int x, int y, int color, uint8_t mark)
{
    if (x < 0 || y < 0 || x >= canvas_px_width(c) || y >= canvas_px_height(c))
        return;
    int col = x / canvas_px_per_col(c), row = y / canvas_px_per_row(c);
    size_t i = (size_t)row * (size_t)c->w + (size_t)col;
    if (c->utf8) {
        c->dots[i] |= braille_bit[y % 4][x % 2];
    } else {
        const int old = c->color[i];
        const bool shared = old >= 0 && old < c->share_colors && color >= 0 && color < c->share_colors;
        if (c->dots[i] && shared && old != color && col % 2 != 0)
            return;   /* the other curve's column */
        c->dots[i] = mark;
    }
    c->color[i] = clamp_color(color);
}

void canvas_dot(canvas *c, int x, int y, int color)
{
    dot_mark(c, x, y, color, 1);
}

bool canvas_blank(const canvas *c, int col, int row)
{
    if (col < 0 || row < 0 || col >= c->w || row >= c->h)
        return false;
    size_t i = (size_t)row * (size_t)c->w + (size_t)col;
    return c->text[i] == 0 && c->dots[i] == 0;
}

void canvas_line(canvas *c, int x0, int y0, int x1, int y1, int color)
{
    canvas_line_mark(c, x0, y0, x1, y1, color, 0);
}

void canvas_line_mark(canvas *c, int x0, int y0, int x1, int y1, int color, char mark)
{
    uint8_t m = (unsigned char)mark > 0x20 && (unsigned char)mark < 0x7f ? (uint8_t)mark : 1;
    /* Bresenham; lines far outside are clipped to a sane length first so
     * a wild data point cannot make us loop for long. */
    const int lim = 1 << 15;
    if (x0 < -lim || x0 > lim || x1 < -lim || x1 > lim ||
        y0 < -lim || y0 > lim || y1 < -lim || y1 > lim)
        return;
    int dx = abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
    int dy = -abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (;;) {
        dot_mark(c, x0, y0, color, m);
        if (x0 == x1 && y0 == y1)
            break;
        int e2 = 2 * err;
        if (e2 >= dy) { err += dy; x0 += sx; }
        if (e2 <= dx) { err += dx; y0 += sy; }
    }
}

void canvas_put(canvas *c, int col, int row, uint32_t cp, int color)
{
    if (col < 0 || row < 0 || col >= c->w || row >= c->h || cp == 0)
        return;
    if (!c->utf8 && cp >= 0x80)
        cp = (uint32_t)(unsigned char)canvas_ascii_fallback(cp);
    size_t i = (size_t)row * (size_t)c->w + (size_t)col;
    c->text[i] = cp;
    c->color[i] = clamp_color(color);
}

/* Decode one UTF-8 sequence; advances *s. Malformed bytes give U+FFFD. */
static uint32_t utf8_next(const char **s)
{
    const unsigned char *p = (const unsigned char *)*s;
    uint32_t cp;
    int extra;
    if (p[0] < 0x80) { cp = p[0]; extra = 0; }
    else if ((p[0] & 0xE0) == 0xC0) { cp = p[0] & 0x1Fu; extra = 1; }
    else if ((p[0] & 0xF0) == 0xE0) { cp = p[0] & 0x0Fu; extra = 2; }
    else if ((p[0] & 0xF8) == 0xF0) { cp = p[0] & 0x07u; extra = 3; }
    else { *s += 1; return 0xFFFD; }
    for (int k = 1; k <= extra; k++) {
        if ((p[k] & 0xC0) != 0x80) { *s += k; return 0xFFFD; }
        cp = (cp << 6) | (p[k] & 0x3Fu);
    }
    *s += 1 + extra;
    return cp;
}

static int code_points(const char *utf8)
{
    int n = 0;
    while (utf8 && *utf8) {
        utf8_next(&utf8);
        n++;
    }
    return n;
}

char canvas_ascii_fallback(uint32_t cp)
{
    if (cp < 0x80)
        return (char)cp;
    switch (cp) {
    case 0x00B7: case 0x22C5: case 0x00D7: return '*';   /* · ⋅ × */
    case 0x00B0: return 'o';                             /* ° */
    case 0x2212: case 0x2013: case 0x2014:               /* − – — */
    case 0x2500: case 0x2501: return '-';                /* box horizontals */
    case 0x2502: case 0x2503: return '|';
    case 0x250C: case 0x2510: case 0x2514: case 0x2518:
    case 0x251C: case 0x2524: case 0x252C: case 0x2534: case 0x253C: return '+';
    case 0x2264: return '<';                             /* ≤ */
    case 0x2265: return '>';                             /* ≥ */
    case 0x2190: return '<';                             /* ← */
    case 0x2192: return '>';                             /* → */
    case 0x2191: return '^';                             /* ↑ */
    case 0x2193: return 'v';                             /* ↓ */
    case 0x25CF: case 0x25C6: case 0x25C9: return 'O';  /* ● ◆ ◉ */
    case 0x254B: return '@';                             /* ╋ */
    case 0x2571: return '/';                             /* ╱ */
    case 0x2591: return '.';                             /* ░ */
    case 0x2592: return ':';                             /* ▒ */
    case 0x2593: return '#';                             /* ▓ */
    case 0x2588: return '@';                             /* █ */
    case 0x03C3: return 's';                             /* σ */
    case 0x03C4: return 't';                             /* τ */
    case 0x03C6: return 'f';                             /* φ */
    case 0x03C9: return 'w';                             /* ω */
    case 0x03B3: return 'g';                             /* γ */
    case 0x03BC: return 'u';                             /* μ */
    case 0x03B4: return 'd';                             /* δ */
    default: return '?';
    }
}

int canvas_text_width(bool utf8_canvas, const char *utf8)
{
    if (!utf8)
        return 0;
    if (utf8_canvas)
        return code_points(utf8);
    char ascii[1024];
    return (int)strlen(textw_render(utf8, false, ascii, sizeof ascii));
}

int canvas_text(canvas *c, int col, int row, const char *utf8, int color)
{
    /* text in ASCII takes the spelling of every other text ("sigma_o",
     * "kN*m"); single glyphs (canvas_put) keep their one-cell fallback */
    char ascii[1024];
    if (utf8 && !c->utf8)
        utf8 = textw_render(utf8, false, ascii, sizeof ascii);
    int used = 0;
    while (utf8 && *utf8) {
        uint32_t cp = utf8_next(&utf8);
        if (col + used >= c->w)
            break;
        /* a space in a label is a glyph too: it hides the graphics under it */
        canvas_put(c, col + used, row, cp, color);
        used++;
    }
    return used;
}

static int utf8_encode(uint32_t cp, char out[5])
{
    int n;
    if (cp < 0x80) { out[0] = (char)cp; n = 1; }
    else if (cp < 0x800) {
        out[0] = (char)(0xC0 | (cp >> 6));
        out[1] = (char)(0x80 | (cp & 0x3F)); n = 2;
    } else if (cp < 0x10000) {
        out[0] = (char)(0xE0 | (cp >> 12));
        out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[2] = (char)(0x80 | (cp & 0x3F)); n = 3;
    } else {
        out[0] = (char)(0xF0 | (cp >> 18));
        out[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
        out[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[3] = (char)(0x80 | (cp & 0x3F)); n = 4;
    }
    out[n] = '\0';
    return n;
}

void canvas_cell(const canvas *c, int col, int row, char out[5], int *color)
{
    out[0] = ' ';
    out[1] = '\0';
    if (color)
        *color = -1;
    if (col < 0 || row < 0 || col >= c->w || row >= c->h)
        return;
    size_t i = (size_t)row * (size_t)c->w + (size_t)col;
    if (color)
        *color = c->color[i];
    if (c->text[i]) {
        utf8_encode(c->text[i], out);
    } else if (c->dots[i]) {
        if (c->utf8) {
            utf8_encode(0x2800u + c->dots[i], out);
        } else {
            out[0] = c->dots[i] > 1 ? (char)c->dots[i] : canvas_ascii_mark(c->color[i]);
        }
    }
}

size_t canvas_row(const canvas *c, int row, char *buf, size_t len)
{
    size_t used = 0;
    if (len == 0)
        return 0;
    for (int col = 0; col < c->w; col++) {
        char cell[5];
        canvas_cell(c, col, row, cell, NULL);
        size_t n = strlen(cell);
        if (used + n + 1 > len)
            break;
        memcpy(buf + used, cell, n);
        used += n;
    }
    buf[used] = '\0';
    return used;
}
