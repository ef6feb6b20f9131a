/* textw.c — UTF-8 column counting and ASCII transliteration. */
#include "textw.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

static bool is_cont(unsigned char c) { return (c & 0xC0u) == 0x80u; }

/* Length of the valid UTF-8 sequence at s (1 for ASCII), 0 when it is not one. */
static size_t utf8_seq(const unsigned char *s)
{
    const unsigned char b = s[0];
    size_t n = b < 0x80 ? 1 : (b & 0xE0) == 0xC0 ? 2 : (b & 0xF0) == 0xE0 ? 3 : (b & 0xF8) == 0xF0 ? 4 : 0;
    for (size_t i = 1; i < n; i++)
        if (!is_cont(s[i]))
            return 0;
    if (n == 2 && b < 0xC2) return 0;                                        /* overlong */
    if (n == 3 && ((b == 0xE0 && s[1] < 0xA0) || (b == 0xED && s[1] >= 0xA0))) return 0;   /* overlong, surrogate */
    if (n == 4 && ((b == 0xF0 && s[1] < 0x90) || b > 0xF4 || (b == 0xF4 && s[1] >= 0x90))) return 0;
    return n;
}

/* The columns of the character at p as the terminal shows it (wcwidth in
 * the program's locale, as curses counts; 1 where that is unknown: an
 * ASCII byte, a byte that is no UTF-8, or a locale that is not UTF-8) and
 * its bytes in *len. A wide (CJK) character takes 2, a combining mark 0. */
static int glyph(const unsigned char *p, size_t *len)
{
    const size_t n = utf8_seq(p);
    if (n <= 1) {
        *len = 1;
        return 1;
    }
    unsigned cp = p[0] & (0x7Fu >> n);
    for (size_t i = 1; i < n; i++)
        cp = (cp << 6) | (p[i] & 0x3Fu);
    *len = n;
    const int w = wcwidth((wchar_t)cp);
    return w < 0 ? 1 : w;
}

int textw_width(const char *s)
{
    int w = 0;
    size_t len;
    for (const unsigned char *p = (const unsigned char *)s; *p; p += len)
        w += glyph(p, &len);
    return w;
}

int textw_width_n(const char *s, size_t n)
{
    int w = 0;
    size_t len;
    for (size_t i = 0; i < n && s[i]; i += len)
        w += glyph((const unsigned char *)s + i, &len);
    return w;
}

size_t textw_prefix_bytes(const char *s, int cols)
{
    size_t i = 0, len;
    int w = 0;
    while (s[i]) {
        const int g = glyph((const unsigned char *)s + i, &len);
        if (w + g > cols) break;
        w += g;
        i += len;
    }
    return i;
}

int textw_cut(const char *s, int cols, bool utf8, char *out, size_t outlen)
{
    if (outlen == 0)
        return 0;
    textw_shown(s, utf8, out, outlen);
    if (cols <= 0) {
        out[0] = '\0';
        return 0;
    }
    int w = textw_width(out);
    if (w <= cols)
        return w;
    const char *ell = utf8 ? "\xe2\x80\xa6" : "...";
    int ew = utf8 ? 1 : 3;
    if (cols <= ew) {             /* no room for any text: the mark alone says it is cut */
        size_t n = textw_prefix_bytes(ell, cols);
        memcpy(out, ell, n);
        out[n] = '\0';
        return cols;
    }
    size_t keep = textw_prefix_bytes(out, cols - ew);
    while (keep > 0 && out[keep - 1] == ' ')
        keep--;                   /* "mass; …", not "mass; …" with a blank before it */
    if (keep + strlen(ell) + 1 > outlen)
        keep = outlen - strlen(ell) - 1;
    memcpy(out + keep, ell, strlen(ell) + 1);
    return textw_width(out);
}

/* Glyphs the program's texts use, with their ASCII spelling. */
static const struct { const char *utf8, *ascii; } translit[] = {
    { "ω", "w" },   { "φ", "phi" },  { "σ", "sigma" }, { "γ", "gamma" },
    { "μ", "mu" },  { "τ", "tau" },  { "δ", "delta" }, { "θ", "theta" },
    { "Δ", "D" },   { "π", "pi" },   { "·", "*" },     { "×", "x" },
    { "≤", "<=" },  { "≥", ">=" },   { "≠", "!=" },    { "≈", "~" },
    { "°", "deg" }, { "²", "^2" },   { "³", "^3" },    { "—", "-" },
    { "–", "-" },   { "…", "..." },  { "→", "->" },    { "←", "<-" },
    { "↑", "^" },   { "↓", "v" },    { "•", "*" },     { "√", "sqrt" },
    { "∫∫", "integral" }, { "∫", "int" }, { "±", "+-" },   { "₀", "0" },     { "ₒ", "o" },
    { "ᵢ", "i" },   { "│", "|" },    { "─", "-" },     { "▶", ">" },
    { "⁻¹", "^-1" }, { "½", "1/2" }, { "ε", "eps" },   { "λ", "lambda" }, { "§", "sec. " }, { "∞", "inf" },
    { "⁰", "^0" },  { "¹", "^1" },   { "━", "-" },     { "┤", "+" },     { "┬", "+" },
    { "└", "+" },   { "●", "o" },    { "−", "-" },     { "ⁿ", "^n" },    { "ₛ", "s" },
    { "┼", "+" },    { "├", "+" },     { "┴", "+" },     { "┐", "+" },
    { "┌", "+" },   { "┘", "+" },    { "║", "|" },     { "═", "=" },     { "η", "eta" },
    { "ρ", "rho" }, { "Σ", "Sum" },  { "∂", "d" },     { "′", "'" },     { "‘", "'" },
    { "’", "'" },   { "“", "\"" },   { "”", "\"" },    { "≅", "~=" },    { "∝", "~" },
    { "░", "." },   { "▒", ":" },    { "▓", "#" },     { "█", "@" },
};

size_t textw_unknown(const char *s)
{
    size_t i = 0;
    while (s[i]) {
        if ((unsigned char)s[i] < 0x80u) { i++; continue; }
        bool known = false;
        for (size_t k = 0; k < sizeof translit / sizeof translit[0] && !known; k++)
            known = strncmp(s + i, translit[k].utf8, strlen(translit[k].utf8)) == 0;
        if (!known) return i;
        i++;
        while (s[i] && is_cont((unsigned char)s[i])) i++;
    }
    return i;
}

char *textw_render(const char *s, bool utf8, char *out, size_t outlen)
{
    if (outlen == 0) return out;
    if (utf8) {
        size_t n = strlen(s);
        if (n >= outlen) {           /* cut on a code point boundary */
            n = outlen - 1;
            while (n > 0 && is_cont((unsigned char)s[n])) n--;
        }
        memcpy(out, s, n);
        out[n] = '\0';
        return out;
    }
    size_t o = 0;
    for (const char *p = s; *p && o + 1 < outlen;) {
        unsigned char c = (unsigned char)*p;
        if (c < 0x80u) { out[o++] = *p++; continue; }
        const char *rep = "?";
        size_t skip = 1;
        for (size_t i = 0; i < sizeof translit / sizeof translit[0]; i++) {
            size_t n = strlen(translit[i].utf8);
            if (strncmp(p, translit[i].utf8, n) == 0) { rep = translit[i].ascii; skip = n; break; }
        }
        if (skip == 1)                       /* unknown glyph: skip its continuation bytes */
            while (p[skip] && is_cont((unsigned char)p[skip])) skip++;
        size_t rn = strlen(rep);
        if (o + rn >= outlen) break;
        memcpy(out + o, rep, rn);
        o += rn;
        p += skip;
    }
    out[o] = '\0';
    return out;
}

char *textw_shown(const char *s, bool utf8, char *out, size_t outlen)
{
    if (outlen == 0) return out;
    /* escaped into a copy first (at most 4 bytes for one), then rendered */
    char safe[4096];
    size_t o = 0;
    const unsigned char *p = (const unsigned char *)s;
    while (*p && o + 9 < sizeof safe) {
        const size_t n = utf8_seq(p);
        if (n == 1 && (*p < 0x20 || *p == 0x7F)) {
            safe[o++] = '^';
            safe[o++] = (char)(*p == 0x7F ? '?' : *p + 0x40);
            p++;
        } else if (n == 0 || (n == 2 && p[0] == 0xC2 && p[1] < 0xA0)) {   /* not UTF-8; C1 controls */
            const size_t bytes = n ? 2 : 1;
            for (size_t k = 0; k < bytes; k++)
                o += (size_t)snprintf(safe + o, sizeof safe - o, "\\x%02x", p[k]);
            p += bytes;
        } else {
            memcpy(safe + o, p, n);
            o += n;
            p += n;
        }
    }
    safe[o] = '\0';
    return textw_render(safe, utf8, out, outlen);
}

size_t textw_line_bytes(const char *s, int cols)
{
    size_t n = textw_prefix_bytes(s, cols);
    if (!s[n]) return n;
    size_t lead = 0, sp = n;
    while (s[lead] == ' ') lead++;
    while (sp > lead && s[sp] != ' ') sp--;
    if (sp > lead) return sp;
    if (n > 0) return n;                        /* a word longer than the line: cut */
    size_t len;
    glyph((const unsigned char *)s, &len);      /* no room even for one (wide) character: it alone */
    return len;
}

/* Prose lines of a report (no column gaps after the indent) wrapped at
 * `width` columns with the indent kept plus two; table rows stay whole
 * (the report view scrolls sideways for them). Returns a malloc'ed copy,
 * or NULL when out of memory. */
char *textw_wrap_prose(const char *text, int width, size_t *len)
{
    size_t cap = strlen(text) * 2 + 64, n = 0;
    char *out = malloc(cap);
    if (!out) return NULL;
    const char *p = text;
    while (*p) {
        const char *e = strchr(p, '\n');
        size_t ln = e ? (size_t)(e - p) : strlen(p);
        size_t ind = 0;
        while (ind < ln && p[ind] == ' ') ind++;
        bool table = false;
        for (size_t k = ind; k + 1 < ln; k++)
            if (p[k] == ' ' && p[k + 1] == ' ') { table = true; break; }
        const char *q = p;
        size_t rest = ln;
        bool first = true;
        while (rest > 0) {
            size_t pad = first ? 0 : ind + 2;
            size_t room_cols = (size_t)width > pad + 20 ? (size_t)width - pad : 20;
            size_t take = rest;
            if (!table && textw_width_n(q, rest) > (int)room_cols) {
                take = textw_prefix_bytes(q, (int)room_cols);
                size_t sp = take;
                while (sp > 0 && q[sp] != ' ') sp--;
                if (sp > ind) take = sp;
            }
            if (n + pad + take + 2 >= cap) {
                cap = (cap + pad + take + 2) * 2;
                char *nb = realloc(out, cap);
                if (!nb) { free(out); return NULL; }
                out = nb;
            }
            memset(out + n, ' ', pad);
            n += pad;
            memcpy(out + n, q, take);
            n += take;
            out[n++] = '\n';
            q += take;
            rest -= take;
            while (rest > 0 && *q == ' ') { q++; rest--; }
            first = false;
        }
        if (ln == 0) out[n++] = '\n';
        p = e ? e + 1 : p + ln;
    }
    out[n] = '\0';
    if (len) *len = n;
    return out;
}
