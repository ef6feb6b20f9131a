/* outfile.c — atomic file output: temporary file, fsync, rename, fsync
 * of the folder (outfile.h). */
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void free_names(tt_outfile *of)
{
    free(of->path);
    free(of->temp_path);
    of->path = NULL;
    of->temp_path = NULL;
}

tt_status tt_outfile_open(tt_outfile *of, const char *path, char *err, size_t errlen)
{
    memset(of, 0, sizeof *of);
    size_t n = strlen(path);
    of->path = strdup(path);
    of->temp_path = malloc(n + sizeof ".tmp-XXXXXX");
    if (!of->path || !of->temp_path) {
        tt_errorf(err, errlen, "cannot create %s: out of memory", path);
        free_names(of);
        return TT_ERR_NO_MEMORY;
    }
    memcpy(of->temp_path, path, n);
    memcpy(of->temp_path + n, ".tmp-XXXXXX", sizeof ".tmp-XXXXXX");
    int fd = mkstemp(of->temp_path);
    if (fd < 0) {
        tt_errorf(err, errlen, "cannot create %s: %s", path, strerror(errno));
        free_names(of);
        return TT_ERR_IO;
    }
    /* mkstemp makes the file 0600: a replacement keeps the mode of the
     * file it replaces, a new file (a table, a figure, a preset meant to
     * be shared) gets the usual 0666 minus the user's umask */
    struct stat sb;
    of->replaces = stat(path, &sb) == 0;
    mode_t mode;
    if (of->replaces) {
        mode = sb.st_mode & 07777;
    } else {
        mode_t mask = umask(0);
        umask(mask);
        mode = (mode_t)(0666 & ~mask);
    }
    if (fchmod(fd, mode) != 0 || !(of->fp = fdopen(fd, "w"))) {
        tt_errorf(err, errlen, "cannot create %s: %s", path, strerror(errno));
        close(fd);
        unlink(of->temp_path);
        free_names(of);
        return TT_ERR_IO;
    }
    return TT_OK;
}

/* fsync the folder of path, so that the rename is on the disk too */
static void sync_folder(const char *path)
{
    const char *slash = strrchr(path, '/');
    char *dir = slash ? strndup(path, slash == path ? 1 : (size_t)(slash - path)) : strdup(".");
    if (!dir)
        return;
    int dfd = open(dir, O_RDONLY | O_DIRECTORY);
    if (dfd >= 0) {
        (void)fsync(dfd);
        close(dfd);
    }
    free(dir);
}

tt_status tt_outfile_commit(tt_outfile *of, char *err, size_t errlen)
{
    if (!of->fp) {
        tt_errorf(err, errlen, "cannot write: file not open");
        return TT_ERR_IO;
    }
    const char *step = NULL;
    int saved = 0;
    if (ferror(of->fp) || fflush(of->fp) != 0) { step = "write"; saved = errno ? errno : EIO; }
    if (!step && fsync(fileno(of->fp)) != 0)   { step = "flush"; saved = errno; }
    if (fclose(of->fp) != 0 && !step)          { step = "close"; saved = errno; }
    of->fp = NULL;
    if (!step && rename(of->temp_path, of->path) != 0) { step = "replace"; saved = errno; }
    if (step) {
        tt_errorf(err, errlen, "cannot write %s (could not %s it): %s%s", of->path, step, strerror(saved),
                  of->replaces ? "; the old file is unchanged" : "");
        unlink(of->temp_path);
        free_names(of);
        return TT_ERR_IO;
    }
    sync_folder(of->path);
    free_names(of);
    return TT_OK;
}

void tt_outfile_abort(tt_outfile *of)
{
    if (of->fp) {
        fclose(of->fp);
        of->fp = NULL;
    }
    if (of->temp_path)
        unlink(of->temp_path);
    free_names(of);
}

tt_status tt_outfile_write(const char *path, const char *data, size_t len, char *err, size_t errlen)
{
    tt_outfile of;
    tt_status st = tt_outfile_open(&of, path, err, errlen);
    if (st != TT_OK)
        return st;
    (void)fwrite(data, 1, len, of.fp);   /* a short write sets the error flag: commit reports it */
    return tt_outfile_commit(&of, err, errlen);
}
