/* outfile.h — the one writer of files: presets, batch output, figures
 * and field-check CSV all go through it.
 *
 * What a write promises (docs/files.md says it for users):
 *   - It succeeds completely or leaves the old file as it was. Everything
 *     is first written to a temporary file in the target's folder, synced,
 *     then renamed over the target, and the folder synced (a new file gets
 *     0666 minus the umask; a replaced one keeps its mode and, where the
 *     system lets us, its owner and group).
 *   - A symlink is followed: its target is written, the link stays.
 *   - A file with several hard links, one owned by someone else, or one in
 *     a folder we may not create files in, is written in place (so every
 *     link and the owner stay): the new contents are held in memory, the
 *     space is reserved first, then the file is overwritten and cut to
 *     length. Only an I/O error in the middle of that can damage it, and
 *     the message then says so.
 *   - A device or a FIFO (/dev/null, /dev/stdout, a pipe someone reads) is
 *     written into directly, never replaced; a FIFO that no process reads
 *     is refused at once instead of blocking. A directory or a socket is
 *     refused.
 *   - With an expected stamp, the write is refused (TT_ERR_CONFLICT) when
 *     the target changed since the stamp was taken: someone else's newer
 *     edit is never overwritten unasked.
 *   - A temporary file has a short name (.trackturn-XXXXXX), so a target
 *     name may have the full 255 bytes, and it is removed on every failure;
 *     tt_outfile_remove_temporaries() removes the ones still pending from a
 *     signal handler (the front ends call it before the process ends). */
#ifndef TT_OUTFILE_H
#define TT_OUTFILE_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>
#include <time.h>
#include "status.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

/* What identifies a version of a file on disk (after symlinks). */
typedef struct {
    bool exists;
    dev_t dev;
    ino_t ino;
    off_t size;
    struct timespec mtime, ctime;
} tt_file_stamp;

/* The stamp of path now (exists = false when there is no such file). */
void tt_file_stamp_of(const char *path, tt_file_stamp *stamp);
/* Whether two stamps name the same version of the same file. */
bool tt_file_stamp_same(const tt_file_stamp *a, const tt_file_stamp *b);

typedef enum {
    TT_OUT_REPLACE,   /* temporary file renamed over the target */
    TT_OUT_IN_PLACE,  /* contents held in memory, then written over the target */
    TT_OUT_STREAM     /* a device or FIFO: written into directly */
} tt_out_how;

typedef struct {
    FILE *fp;                    /* write here */
    char path[PATH_MAX];         /* as the caller named it (messages) */
    char target[PATH_MAX];       /* the file really written, symlinks followed */
    char temp[PATH_MAX];         /* TT_OUT_REPLACE: the temporary file */
    tt_out_how how;
    bool replaces;               /* the target existed when the file was opened */
    bool check_stamp;            /* refuse at commit if the target is no longer `stamp` */
    tt_file_stamp stamp;
    char *mem;                   /* TT_OUT_IN_PLACE: the buffer of fp */
    size_t memlen;
    int slot;                    /* in the table of pending temporaries, -1 = none */
} tt_outfile;

/* Start writing path. expect (may be NULL): the stamp the caller read the
 * file at; the commit is refused with TT_ERR_CONFLICT if it changed (a
 * stamp with exists = false: refused if the file has appeared meanwhile).
 * TT_ERR_IO (or TT_ERR_NO_MEMORY) with "cannot write PATH: reason" in err. */
tt_status tt_outfile_open(tt_outfile *of, const char *path, const tt_file_stamp *expect, char *err,
                          size_t errlen);
/* Finish: flush, sync and put the contents in place as described above.
 * On failure nothing is left behind and err says what failed ("cannot
 * write PATH (could not STEP it): reason; the old file is unchanged"). */
tt_status tt_outfile_commit(tt_outfile *of, char *err, size_t errlen);
/* Give up: nothing is written, the temporary is removed. Safe to call twice. */
void tt_outfile_abort(tt_outfile *of);

/* The whole of data (len bytes) to path, as above. */
tt_status tt_outfile_write(const char *path, const char *data, size_t len, const tt_file_stamp *expect,
                           char *err, size_t errlen);

/* Remove every temporary file a write in progress has made. Only
 * async-signal-safe calls: for the front ends' handlers of signals that
 * end the process. */
void tt_outfile_remove_temporaries(void);

#endif
