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

tt_status tt_read_text_file(const char *path, size_t max, char **data, size_t *len,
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
