/* textfile.c — bounded whole-file reading. */
#include "textfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static tt_status fail(char *err, size_t errlen, tt_status st, const char *path, const char *why)
{
    if (err && errlen)
        snprintf(err, errlen, "%s: %s", path, why);
    return st;
}

tt_status tt_textfile_read(const char *path, size_t max, char **data, size_t *len,
                            char *err, size_t errlen)
{
    /* Non-blocking open: opening a FIFO for reading would otherwise wait
     * for a writer forever (and a device could do anything). The type is
     * checked on the open descriptor, so a file swapped in between a
     * stat() and the open cannot slip through. */
    const int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return fail(err, errlen, TT_ERR_IO, path, strerror(errno));
    struct stat sb;
    if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        const char *why = "not a regular file";
        if (fstat(fd, &sb) != 0)
            why = strerror(errno);
        else if (S_ISDIR(sb.st_mode))
            why = "a directory, not a file";
        close(fd);
        return fail(err, errlen, TT_ERR_IO, path, why);
    }
    const int flags = fcntl(fd, F_GETFL);
    FILE *f = flags >= 0 && fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) == 0 ? fdopen(fd, "rb") : NULL;
    if (!f) {
        const int e = errno;
        close(fd);
        return fail(err, errlen, TT_ERR_IO, path, strerror(e));
    }
    char *buf = malloc(max + 1);
    if (!buf) {
        fclose(f);
        return fail(err, errlen, TT_ERR_NO_MEMORY, path, "out of memory");
    }
    /* read one byte more than allowed: that is how a too large file shows */
    const size_t n = fread(buf, 1, max + 1, f);
    const bool bad = ferror(f) != 0;
    fclose(f);
    if (bad || n > max) {
        free(buf);
        if (bad)
            return fail(err, errlen, TT_ERR_IO, path, "read error");
        char why[64];
        snprintf(why, sizeof why, "file too large (more than %zu bytes)", max);
        return fail(err, errlen, TT_ERR_FORMAT, path, why);
    }
    buf[n] = '\0';
    *data = buf;
    *len = n;
    return TT_OK;
}

/* Length of the UTF-8 sequence at s (at most n bytes) and its code point;
 * 0 when it is not a valid, shortest-form sequence. */
static size_t utf8_decode(const unsigned char *s, size_t n, unsigned long *cp)
{
    const unsigned char b = s[0];
    size_t len;
    unsigned long c, min;
    if (b < 0x80) {
        *cp = b;
        return 1;
    } else if ((b & 0xE0) == 0xC0) {
        len = 2, c = b & 0x1Fu, min = 0x80;
    } else if ((b & 0xF0) == 0xE0) {
        len = 3, c = b & 0x0Fu, min = 0x800;
    } else if ((b & 0xF8) == 0xF0) {
        len = 4, c = b & 0x07u, min = 0x10000;
    } else {
        return 0;
    }
    if (len > n)
        return 0;
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        c = (c << 6) | (s[i] & 0x3Fu);
    }
    if (c < min || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF))
        return 0;
    *cp = c;
    return len;
}

size_t tt_text_check(const char *s, size_t n, const char **why)
{
    const unsigned char *u = (const unsigned char *)s;
    for (size_t i = 0; i < n;) {
        unsigned long cp;
        const size_t len = utf8_decode(u + i, n - i, &cp);
        if (len == 0) {
            if (why)
                *why = "invalid UTF-8";
            return i;
        }
        if ((cp < 0x20 && cp != '\t') || cp == 0x7F || (cp >= 0x80 && cp < 0xA0)) {
            if (why)
                *why = "control character";
            return i;
        }
        i += len;
    }
    return n;
}
