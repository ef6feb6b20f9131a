/* outfile.h — write a file atomically: everything goes to a temporary
 * file next to the target, which replaces the target only when all of it
 * was written and synced; then the folder is synced, so the rename itself
 * survives a crash. A failed write never leaves half a file behind, and an
 * existing file stays intact. The replacement keeps the mode of the file
 * it replaces (a new file gets 0666 minus the umask). The one writer of
 * presets, batch output, figures and field-check CSV. */
#ifndef TT_OUTFILE_H
#define TT_OUTFILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "status.h"

typedef struct {
    FILE *fp;            /* write here */
    char *path;          /* the target */
    char *temp_path;     /* the temporary file in the same folder */
    bool replaces;       /* the target existed when the file was opened */
} tt_outfile;

/* Create the temporary file. TT_ERR_IO (or TT_ERR_NO_MEMORY) with
 * "cannot create PATH: reason" in err. */
tt_status tt_outfile_open(tt_outfile *of, const char *path, char *err, size_t errlen);
/* Flush, fsync, close and rename onto the target, fsync the folder.
 * TT_ERR_IO (and the temporary removed) if any step failed, with
 * "cannot write PATH (could not STEP it): reason" in err. */
tt_status tt_outfile_commit(tt_outfile *of, char *err, size_t errlen);
/* Give up: close and remove the temporary file. Safe to call twice. */
void tt_outfile_abort(tt_outfile *of);

/* The whole of data (len bytes) to path, atomically as above. */
tt_status tt_outfile_write(const char *path, const char *data, size_t len, char *err, size_t errlen);

#endif
