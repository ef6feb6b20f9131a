/* textfile.c — bounded whole-file reading. */
#include "textfile.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static tt_status fail(char *err, size_t errlen, tt_status st, const char *path, const char *why)
{
    if (err && errlen)
        snprintf(err, errlen, "%s: %s", path, why);
    return st;
}

tt_status tt_textfile_read(const char *path, size_t max, char **data, size_t *len,
                            char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return fail(err, errlen, TT_ERR_IO, path, strerror(errno));
    struct stat sb;
    if (fstat(fileno(f), &sb) == 0 && !S_ISREG(sb.st_mode)) {
        fclose(f);
        return fail(err, errlen, TT_ERR_IO, path, "not a regular file");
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
