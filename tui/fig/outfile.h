/* outfile.h — write a file atomically: everything goes to a temporary
 * file next to the target, which replaces the target only when all of it
 * was written and synced. A failed run never leaves half a file behind,
 * and an existing file stays intact. */
#ifndef TT_OUTFILE_H
#define TT_OUTFILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef struct {
    FILE *fp;            /* write here */
    char *path;          /* the target */
    char *temp_path;     /* the temporary file in the same directory */
} outfile;

/* Create the temporary file. false with "cannot create PATH: reason" in err. */
bool outfile_open(outfile *of, const char *path, char *err, size_t errlen);
/* Flush, fsync, close and rename onto the target. false (and the temporary
 * removed) if any write failed, with the reason in err. */
bool outfile_commit(outfile *of, char *err, size_t errlen);
/* Give up: close and remove the temporary file. Safe to call twice. */
void outfile_abort(outfile *of);

#endif
