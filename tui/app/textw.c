/* textw.c — UTF-8 column counting and ASCII transliteration. */
#include "textw.h"

#include <string.h>

static bool is_cont(unsigned char c) { return (c & 0xC0u) == 0x80u; }

int textw_width(const char *s)
{
    int w = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        if (!is_cont(*p)) w++;
    return w;
}

int textw_width_n(const char *s, size_t n)
{
    int w = 0;
    for (size_t i = 0; i < n && s[i]; i++)
        if (!is_cont((unsigned char)s[i])) w++;
    return w;
}

size_t textw_prefix_bytes(const char *s, int cols)
{
    size_t i = 0;
    int w = 0;
    while (s[i]) {
        if (!is_cont((unsigned char)s[i])) {
            if (w == cols) break;
            w++;
        }
        i++;
    }
    return i;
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
    { "∫", "int" }, { "±", "+-" },   { "₀", "0" },     { "ₒ", "o" },
    { "ᵢ", "i" },   { "│", "|" },    { "─", "-" },     { "▶", ">" },
    { "⁻¹", "^-1" }, { "½", "1/2" }, { "ε", "eps" },   { "λ", "lambda" }, { "§", "sec. " }, { "∞", "inf" },
    { "⁰", "^0" },  { "¹", "^1" },   { "━", "-" },     { "┤", "+" },     { "┬", "+" },
    { "└", "+" },   { "●", "o" },    { "ω", "w" },
};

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
