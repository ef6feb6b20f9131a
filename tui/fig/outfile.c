/* outfile.c — atomic file output (temp file + fsync + rename). */
#include "outfile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void free_names(outfile *of)
{
    free(of->path);
    free(of->temp_path);
    of->path = NULL;
    of->temp_path = NULL;
}

bool outfile_open(outfile *of, const char *path, char *err, size_t errlen)
{
    memset(of, 0, sizeof *of);
    size_t n = strlen(path);
    of->path = strdup(path);
    of->temp_path = malloc(n + sizeof ".tmp-XXXXXX");
    if (!of->path || !of->temp_path) {
        snprintf(err, errlen, "cannot create %s: out of memory", path);
        free_names(of);
        return false;
    }
    memcpy(of->temp_path, path, n);
    memcpy(of->temp_path + n, ".tmp-XXXXXX", sizeof ".tmp-XXXXXX");
    int fd = mkstemp(of->temp_path);
    if (fd < 0) {
        snprintf(err, errlen, "cannot create %s: %s", path, strerror(errno));
        free_names(of);
        return false;
    }
    /* mkstemp makes the file 0600; an exported table or figure is meant to
     * be shared, so give it the usual 0666 minus the user's umask. */
    mode_t mask = umask(0);
    umask(mask);
    (void)fchmod(fd, (mode_t)(0666 & ~mask));
    of->fp = fdopen(fd, "w");
    if (!of->fp) {
        snprintf(err, errlen, "cannot create %s: %s", path, strerror(errno));
        close(fd);
        unlink(of->temp_path);
        free_names(of);
        return false;
    }
    return true;
}

bool outfile_commit(outfile *of, char *err, size_t errlen)
{
    if (!of->fp) {
        snprintf(err, errlen, "cannot write: file not open");
        return false;
    }
    bool ok = true;
    int saved = 0;
    if (ferror(of->fp) || fflush(of->fp) != 0) { ok = false; saved = errno ? errno : EIO; }
    if (ok && fsync(fileno(of->fp)) != 0)      { ok = false; saved = errno; }
    if (fclose(of->fp) != 0 && ok)             { ok = false; saved = errno; }
    of->fp = NULL;
    if (ok && rename(of->temp_path, of->path) != 0) { ok = false; saved = errno; }
    if (!ok) {
        snprintf(err, errlen, "cannot write %s: %s", of->path, strerror(saved));
        unlink(of->temp_path);
    }
    free_names(of);
    return ok;
}

void outfile_abort(outfile *of)
{
    if (of->fp) {
        fclose(of->fp);
        of->fp = NULL;
    }
    if (of->temp_path)
        unlink(of->temp_path);
    free_names(of);
}
