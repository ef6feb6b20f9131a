/* textw.h — display text helpers: UTF-8 column counting and an ASCII
 * fallback for terminals whose locale is not UTF-8.
 *
 * The core's labels, symbols and units contain a few non-ASCII glyphs
 * (φ, γ_s, σ_o, ω, ·, ≤, °). On a UTF-8 terminal they are shown as is; on
 * any other terminal they are transliterated ("phi", "<=") so nothing is
 * shown as mojibake. Pure functions: no curses. */
#ifndef TT_TEXTW_H
#define TT_TEXTW_H

#include <stdbool.h>
#include <stddef.h>

/* Number of terminal columns of a UTF-8 string (every code point is one
 * column: the program's own texts contain no wide or combining glyphs). */
int textw_width(const char *s);
/* Columns of the first n bytes of s. */
int textw_width_n(const char *s, size_t n);

/* Byte length of the longest prefix of s that fits in `cols` columns. */
size_t textw_prefix_bytes(const char *s, int cols);

/* Copy s into out (size outlen), transliterated to ASCII unless utf8 is
 * true. Always NUL-terminates. Returns out. */
char *textw_render(const char *s, bool utf8, char *out, size_t outlen);

/* s as a terminal shows it (textw_render), made safe first: a control
 * character in caret notation ("^[" for escape, "^?" for DEL), a C1
 * control and a byte that is not UTF-8 as \xNN, so text from outside the
 * program (a file name) is shown, not obeyed, and measured as shown.
 * Always NUL-terminates. Returns out. */
char *textw_shown(const char *s, bool utf8, char *out, size_t outlen);

/* Bytes of the first line when s is wrapped at cols columns: the whole of
 * s when it fits, else up to the last blank that fits (a word longer than
 * the line is cut at cols). The caller skips the blanks after it. */
size_t textw_line_bytes(const char *s, int cols);

/* Offset of the first non-ASCII glyph in s that has no ASCII spelling
 * (strlen(s) when every one has): what textw_render would show as '?'. */
size_t textw_unknown(const char *s);

/* s shown on the terminal (textw_shown) in at most cols columns:
 * whole when it fits, else cut and ended with "…" ("..." in ASCII), so a
 * cut never passes for the whole text. Returns the columns used. */
int textw_cut(const char *s, int cols, bool utf8, char *out, size_t outlen);

/* Wrap the prose lines of a report at width columns, the indent kept plus
 * two (table rows, with runs of blanks inside, stay whole). malloc'ed;
 * NULL when out of memory. */
char *textw_wrap_prose(const char *text, int width, size_t *len);

#endif
