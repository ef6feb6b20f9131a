/* outfile.c — the one file writer (outfile.h). */
#define _GNU_SOURCE   /* fallocate(2): reserve space without changing the file */
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define TEMP_NAME ".trackturn-XXXXXX"
#define LINK_HOPS 40

/* ---- temporaries a signal handler may have to remove ---------------------------
 * The one process-wide table of the library: temporary files are a
 * process-wide resource, and a handler can only reach them through a static.
 * A slot is claimed with an atomic exchange, its path written before `used`
 * is published, so the handler sees either nothing or a whole path. */
#define PENDING_MAX 8
static struct {
    atomic_int used;
    char path[PATH_MAX];
} pending[PENDING_MAX];

static int pending_add(const char *path)
{
    for (int i = 0; i < PENDING_MAX; i++) {
        int expected = 0;
        if (atomic_compare_exchange_strong(&pending[i].used, &expected, 2)) {   /* 2: being filled */
            snprintf(pending[i].path, sizeof pending[i].path, "%s", path);
            atomic_store(&pending[i].used, 1);
            return i;
        }
    }
    return -1;   /* more than PENDING_MAX writes at once: the file is still written, only not cleaned on a signal */
}

static void pending_drop(int slot)
{
    if (slot >= 0 && slot < PENDING_MAX)
        atomic_store(&pending[slot].used, 0);
}

void tt_outfile_remove_temporaries(void)
{
    for (int i = 0; i < PENDING_MAX; i++)
        if (atomic_load(&pending[i].used) == 1)
            (void)unlink(pending[i].path);   /* async-signal-safe */
}

/* ---- stamps ------------------------------------------------------------------------ */

void tt_file_stamp_of(const char *path, tt_file_stamp *stamp)
{
    struct stat sb;
    memset(stamp, 0, sizeof *stamp);
    if (stat(path, &sb) != 0)
        return;
    stamp->exists = true;
    stamp->dev = sb.st_dev;
    stamp->ino = sb.st_ino;
    stamp->size = sb.st_size;
    stamp->mtime = sb.st_mtim;
    stamp->ctime = sb.st_ctim;
}

bool tt_file_stamp_same(const tt_file_stamp *a, const tt_file_stamp *b)
{
    if (a->exists != b->exists)
        return false;
    if (!a->exists)
        return true;
    return a->dev == b->dev && a->ino == b->ino && a->size == b->size && a->mtime.tv_sec == b->mtime.tv_sec &&
           a->mtime.tv_nsec == b->mtime.tv_nsec && a->ctime.tv_sec == b->ctime.tv_sec &&
           a->ctime.tv_nsec == b->ctime.tv_nsec;
}

/* ---- opening ------------------------------------------------------------------------- */

/* Follow symlinks from path to the file they end at (which need not exist
 * yet: a dangling link names the file to create). false on a loop. */
static bool follow_links(const char *path, char *out, size_t outlen)
{
    char cur[PATH_MAX];
    snprintf(cur, sizeof cur, "%s", path);
    for (int hop = 0; hop < LINK_HOPS; hop++) {
        struct stat sb;
        if (lstat(cur, &sb) != 0 || !S_ISLNK(sb.st_mode)) {
            snprintf(out, outlen, "%s", cur);
            return true;
        }
        char link[PATH_MAX];
        ssize_t n = readlink(cur, link, sizeof link - 1);
        if (n < 0)
            return false;
        link[n] = '\0';
        if (link[0] == '/') {
            snprintf(cur, sizeof cur, "%s", link);
        } else {
            /* relative to the folder of the link */
            char *slash = strrchr(cur, '/');
            char next[PATH_MAX];
            int w = slash ? snprintf(next, sizeof next, "%.*s/%s", (int)(slash - cur), cur, link)
                          : snprintf(next, sizeof next, "%s", link);
            if (w < 0 || (size_t)w >= sizeof next)
                return false;
            memcpy(cur, next, (size_t)w + 1);
        }
    }
    errno = ELOOP;
    return false;
}

static tt_status open_fail(tt_outfile *of, char *err, size_t errlen, tt_status st, const char *why)
{
    tt_errorf(err, errlen, "cannot write %s: %s", of->path, why);
    of->fp = NULL;
    return st;
}

/* Contents to memory, for writing over the target at commit. */
static tt_status open_in_place(tt_outfile *of, char *err, size_t errlen)
{
    if (access(of->target, W_OK) != 0)
        return open_fail(of, err, errlen, TT_ERR_IO, strerror(errno));
    of->how = TT_OUT_IN_PLACE;
    of->fp = open_memstream(&of->mem, &of->memlen);
    return of->fp ? TT_OK : open_fail(of, err, errlen, TT_ERR_NO_MEMORY, "out of memory");
}

/* A device or FIFO (of->target): never replaced, written into like a
 * shell's '>' would. A FIFO nobody reads fails at once (ENXIO) instead of
 * blocking. */
static tt_status open_stream(tt_outfile *of, char *err, size_t errlen)
{
    int fd = open(of->target, O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return open_fail(of, err, errlen, TT_ERR_IO,
                         errno == ENXIO ? "it is a FIFO that no process is reading" : strerror(errno));
    int fl = fcntl(fd, F_GETFL);
    if (fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) != 0 || !(of->fp = fdopen(fd, "w"))) {
        int e = errno;
        close(fd);
        return open_fail(of, err, errlen, TT_ERR_IO, strerror(e));
    }
    of->replaces = true;
    of->how = TT_OUT_STREAM;
    return TT_OK;
}

tt_status tt_outfile_open(tt_outfile *of, const char *path, const tt_file_stamp *expect, char *err,
                          size_t errlen)
{
    memset(of, 0, sizeof *of);
    of->slot = -1;
    if (!path || !path[0] || strlen(path) >= sizeof of->path) {
        tt_errorf(err, errlen, "cannot write: %s", path && path[0] ? "the path is too long" : "no file name");
        return TT_ERR_IO;
    }
    snprintf(of->path, sizeof of->path, "%s", path);
    if (expect) {
        of->check_stamp = true;
        of->stamp = *expect;
    }
    /* a device or pipe is opened by the name given: /dev/stdout into a pipe
     * is a link to "pipe:[N]", which only the kernel can follow */
    struct stat given;
    if (stat(path, &given) == 0 && (S_ISCHR(given.st_mode) || S_ISBLK(given.st_mode) || S_ISFIFO(given.st_mode))) {
        snprintf(of->target, sizeof of->target, "%s", path);
        return open_stream(of, err, errlen);
    }
    if (!follow_links(path, of->target, sizeof of->target))
        return open_fail(of, err, errlen, TT_ERR_IO, strerror(errno));

    struct stat sb;
    of->replaces = stat(of->target, &sb) == 0;
    if (!of->replaces && errno != ENOENT)
        return open_fail(of, err, errlen, TT_ERR_IO, strerror(errno));
    mode_t mode;
    if (of->replaces) {
        if (S_ISDIR(sb.st_mode))
            return open_fail(of, err, errlen, TT_ERR_IO, "it is a directory");
        if (S_ISCHR(sb.st_mode) || S_ISBLK(sb.st_mode) || S_ISFIFO(sb.st_mode))
            return open_stream(of, err, errlen);
        if (!S_ISREG(sb.st_mode))
            return open_fail(of, err, errlen, TT_ERR_IO, "it is not a regular file");
        /* a rename would break the other links, or give the file to us */
        if (sb.st_nlink > 1 || (sb.st_uid != geteuid() && geteuid() != 0))
            return open_in_place(of, err, errlen);
        mode = sb.st_mode & 07777;
    } else {
        mode_t mask = umask(0);
        umask(mask);
        mode = (mode_t)(0666 & ~mask);
    }

    /* the temporary goes next to the target, so the rename stays in one
     * file system; its name is short so that any target name fits */
    const char *slash = strrchr(of->target, '/');
    int w = slash ? snprintf(of->temp, sizeof of->temp, "%.*s/" TEMP_NAME, (int)(slash - of->target), of->target)
                  : snprintf(of->temp, sizeof of->temp, TEMP_NAME);
    if (w < 0 || (size_t)w >= sizeof of->temp)
        return open_fail(of, err, errlen, TT_ERR_IO, "the path is too long");
    int fd = mkstemp(of->temp);
    if (fd < 0) {
        int e = errno;
        of->temp[0] = '\0';
        if (of->replaces && (e == EACCES || e == EPERM))   /* a writable file in a folder we may not add to */
            return open_in_place(of, err, errlen);
        return open_fail(of, err, errlen, TT_ERR_IO, strerror(e));
    }
    of->slot = pending_add(of->temp);
    of->how = TT_OUT_REPLACE;
    if (of->replaces && sb.st_uid == geteuid())
        (void)fchown(fd, (uid_t)-1, sb.st_gid);   /* keep the group where we may */
    else if (of->replaces)
        (void)fchown(fd, sb.st_uid, sb.st_gid);   /* root keeps the owner too */
    if (fchmod(fd, mode) != 0 || !(of->fp = fdopen(fd, "w"))) {
        int e = errno;
        close(fd);
        unlink(of->temp);
        pending_drop(of->slot);
        of->slot = -1;
        return open_fail(of, err, errlen, TT_ERR_IO, strerror(e));
    }
    return TT_OK;
}

/* ---- finishing ------------------------------------------------------------------------- */

/* fsync the folder of path, so that the rename is on the disk too */
static void sync_folder(const char *path)
{
    const char *slash = strrchr(path, '/');
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%.*s", slash ? (slash == path ? 1 : (int)(slash - path)) : 1,
             slash ? path : ".");
    int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)fsync(dfd);
        close(dfd);
    }
}

static void cleanup(tt_outfile *of)
{
    if (of->temp[0]) {
        unlink(of->temp);
        of->temp[0] = '\0';
    }
    pending_drop(of->slot);
    of->slot = -1;
    free(of->mem);
    of->mem = NULL;
}

/* Overwrite the target with mem: reserve the space first, so a full disk
 * fails before the old contents are touched. */
static const char *write_over(tt_outfile *of, int *damaged)
{
    int fd = open(of->target, O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return "open";
    if (of->memlen > 0 && fallocate(fd, FALLOC_FL_KEEP_SIZE, 0, (off_t)of->memlen) != 0 &&
        errno != EOPNOTSUPP && errno != ENOSYS && errno != EINVAL) {
        int e = errno;
        close(fd);
        errno = e;
        return "make room for";
    }
    size_t done = 0;
    while (done < of->memlen) {
        ssize_t n = pwrite(fd, of->mem + done, of->memlen - done, (off_t)done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            int e = n < 0 ? errno : EIO;
            *damaged = done > 0;
            close(fd);
            errno = e;
            return "write";
        }
        done += (size_t)n;
    }
    if (ftruncate(fd, (off_t)of->memlen) != 0 || fsync(fd) != 0) {
        int e = errno;
        *damaged = 1;
        close(fd);
        errno = e;
        return "finish";
    }
    return close(fd) == 0 ? NULL : "close";
}

tt_status tt_outfile_commit(tt_outfile *of, char *err, size_t errlen)
{
    if (!of->fp) {
        tt_errorf(err, errlen, "cannot write: file not open");
        return TT_ERR_IO;
    }
    const char *step = NULL;
    int saved = 0, damaged = 0;
    if (ferror(of->fp) || fflush(of->fp) != 0) { step = "write"; saved = errno ? errno : EIO; }
    if (!step && of->how == TT_OUT_REPLACE && fsync(fileno(of->fp)) != 0) { step = "flush"; saved = errno; }
    if (fclose(of->fp) != 0 && !step) { step = of->how == TT_OUT_STREAM ? "write" : "close"; saved = errno; }
    of->fp = NULL;
    tt_status st = TT_ERR_IO;
    if (!step && of->check_stamp) {
        tt_file_stamp now;
        tt_file_stamp_of(of->target, &now);
        if (!tt_file_stamp_same(&now, &of->stamp)) {
            tt_errorf(err, errlen, "not written: %s %s since it was read; nothing was changed", of->path,
                      now.exists ? (of->stamp.exists ? "changed on disk" : "was created by someone else")
                                 : "was removed");
            cleanup(of);
            return TT_ERR_CONFLICT;
        }
    }
    if (!step && of->how == TT_OUT_REPLACE && rename(of->temp, of->target) != 0) { step = "replace"; saved = errno; }
    if (!step && of->how == TT_OUT_IN_PLACE) {
        step = write_over(of, &damaged);
        saved = errno;
    }
    if (step) {
        tt_errorf(err, errlen, "cannot write %s (could not %s it): %s%s", of->path, step, strerror(saved),
                  damaged ? "; the file is damaged (written only in part)"
                          : of->replaces && of->how != TT_OUT_STREAM ? "; the old file is unchanged" : "");
        cleanup(of);
        return st;
    }
    if (of->how == TT_OUT_REPLACE) {
        of->temp[0] = '\0';   /* it is the target now */
        sync_folder(of->target);
    }
    cleanup(of);
    return TT_OK;
}

void tt_outfile_abort(tt_outfile *of)
{
    if (of->fp) {
        fclose(of->fp);
        of->fp = NULL;
    }
    cleanup(of);
}

tt_status tt_outfile_write(const char *path, const char *data, size_t len, const tt_file_stamp *expect,
                           char *err, size_t errlen)
{
    tt_outfile of;
    tt_status st = tt_outfile_open(&of, path, expect, err, errlen);
    if (st != TT_OK)
        return st;
    (void)fwrite(data, 1, len, of.fp);   /* a short write sets the error flag: commit reports it */
    return tt_outfile_commit(&of, err, errlen);
}
