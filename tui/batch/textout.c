/* textout.c — a filtering stream for text shown to people (textout.h). */
#define _GNU_SOURCE   /* fopencookie */
#include "textout.h"

#include <langinfo.h>
#include <locale.h>
#include <stdlib.h>
#include <string.h>

#include "textw.h"

typedef struct {
    FILE *under;
    bool ascii;
    unsigned char carry[4];   /* the start of a UTF-8 sequence cut by a write */
    size_t ncarry;
} textout;

/* Length of the UTF-8 sequence that starts with b (0: not a start byte). */
static size_t seq_len(unsigned char b)
{
    return b < 0x80 ? 1 : (b & 0xE0) == 0xC0 ? 2 : (b & 0xF0) == 0xE0 ? 3 : (b & 0xF8) == 0xF0 ? 4 : 0;
}

static bool valid_seq(const unsigned char *s, size_t n)
{
    for (size_t i = 1; i < n; i++)
        if ((s[i] & 0xC0) != 0x80)
            return false;
    if (n == 2)
        return s[0] >= 0xC2;   /* no overlong forms */
    if (n == 3)
        return !(s[0] == 0xE0 && s[1] < 0xA0) && !(s[0] == 0xED && s[1] >= 0xA0);
    return n != 4 || (!(s[0] == 0xF0 && s[1] < 0x90) && s[0] <= 0xF4 && !(s[0] == 0xF4 && s[1] >= 0x90));
}

static void put_byte_escape(FILE *f, unsigned char b)
{
    fprintf(f, "\\x%02x", b);
}

/* One whole UTF-8 sequence (n > 1) or one byte. */
static void put_seq(textout *t, const unsigned char *s, size_t n)
{
    if (n == 1) {
        const unsigned char c = s[0];
        if (c < 0x20 && c != '\n' && c != '\t' && c != '\r')
            put_byte_escape(t->under, c);
        else if (c == 0x7F)
            put_byte_escape(t->under, c);
        else
            fputc(c, t->under);
        return;
    }
    if (n == 2 && s[0] == 0xC2 && s[1] < 0xA0) {   /* C1 controls: CSI, OSC, ... */
        put_byte_escape(t->under, s[0]);
        put_byte_escape(t->under, s[1]);
        return;
    }
    if (!t->ascii) {
        fwrite(s, 1, n, t->under);
        return;
    }
    char in[8], out[16];
    memcpy(in, s, n);
    in[n] = '\0';
    fputs(textw_render(in, false, out, sizeof out), t->under);
}

static ssize_t textout_write(void *cookie, const char *buf, size_t size)
{
    textout *t = cookie;
    const unsigned char *b = (const unsigned char *)buf;
    size_t i = 0;
    while (i < size || t->ncarry) {
        if (t->ncarry) {   /* complete the sequence a previous write cut */
            const size_t need = seq_len(t->carry[0]);
            while (t->ncarry < need && i < size && (b[i] & 0xC0) == 0x80)
                t->carry[t->ncarry++] = b[i++];
            if (t->ncarry < need && i == size)
                return (ssize_t)size;               /* still cut: wait for more */
            if (t->ncarry == need && valid_seq(t->carry, need))
                put_seq(t, t->carry, need);
            else
                for (size_t k = 0; k < t->ncarry; k++)
                    put_byte_escape(t->under, t->carry[k]);
            t->ncarry = 0;
            continue;
        }
        const size_t n = seq_len(b[i]);
        if (n == 0) {
            put_byte_escape(t->under, b[i++]);
        } else if (i + n > size) {                  /* cut by the end of this write */
            memcpy(t->carry, b + i, size - i);
            t->ncarry = size - i;
            i = size;
        } else if (n > 1 && !valid_seq(b + i, n)) {
            put_byte_escape(t->under, b[i++]);
        } else {
            put_seq(t, b + i, n);
            i += n;
        }
    }
    return (ssize_t)size;
}

static int textout_close(void *cookie)
{
    textout *t = cookie;
    for (size_t k = 0; k < t->ncarry; k++)   /* a sequence never finished */
        put_byte_escape(t->under, t->carry[k]);
    int rc = fflush(t->under);
    free(t);
    return rc;
}

FILE *textout_open(FILE *under, bool ascii)
{
    textout *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->under = under;
    t->ascii = ascii;
    cookie_io_functions_t io = { .read = NULL, .write = textout_write, .seek = NULL, .close = textout_close };
    FILE *f = fopencookie(t, "w", io);
    if (!f) {
        free(t);
        return NULL;
    }
    /* messages appear as they are written, like stderr's */
    setvbuf(f, NULL, _IOLBF, 0);
    return f;
}

bool textout_locale_utf8(void)
{
    locale_t env = newlocale(LC_CTYPE_MASK, "", (locale_t)0);
    if (!env)
        return false;
    const bool utf8 = strcmp(nl_langinfo_l(CODESET, env), "UTF-8") == 0;
    freelocale(env);
    return utf8;
}
