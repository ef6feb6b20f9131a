/* paths.h — where trackturn keeps and finds files (XDG base directories).
 *
 *   user presets    $XDG_DATA_HOME/trackturn/presets  (~/.local/share/...)
 *   shipped presets TT_DATADIR/presets when installed, else the source
 *                   tree's presets/ next to build/ (found from /proc/self/exe)
 *   history         $XDG_STATE_HOME/trackturn/history (~/.local/state/...)
 *
 * The environment is read here, never in core/: core's preset functions
 * take these folders as arguments. */
#ifndef TT_PATHS_H
#define TT_PATHS_H

#include <stdbool.h>
#include <stddef.h>
#include "status.h"

#define TT_PATH_MAX 4096

/* $XDG_DATA_HOME/trackturn/presets (relative XDG values are ignored, as the
 * spec says). TT_ERR_IO when neither XDG_DATA_HOME nor HOME is usable. */
tt_status tt_paths_user_presets(char *buf, size_t len);

/* The shipped presets folder: TT_DATADIR/presets if it exists, else
 * <dir of the executable>/../presets (the build tree), else "presets".
 * TT_ERR_IO when none exists. */
tt_status tt_paths_shipped_presets(char *buf, size_t len);

/* $XDG_STATE_HOME/trackturn/history. */
tt_status tt_paths_history_file(char *buf, size_t len);

/* mkdir -p (mode 0700 for new folders). */
tt_status tt_paths_make_dirs(const char *dir, char *err, size_t errlen);

/* Resolve a preset name or path with the user folder first, then the
 * shipped one (core's tt_preset_resolve over the folders above). */
tt_status tt_paths_resolve_preset(const char *ref, char *path, size_t len, char *err, size_t errlen);

/* Where "save NAME" writes: the user folder + NAME.ini (a path is kept as is).
 * Creates the user folder. */
tt_status tt_paths_user_preset_target(const char *ref, char *path, size_t len, char *err, size_t errlen);

typedef struct {
    char name[256];  /* without .ini */
    bool user;       /* from the user folder (shadows a shipped one of the same name) */
} tt_preset_entry;

/* Available presets: user ones, then shipped ones not shadowed by a user
 * one, each group sorted by name. Returns the total count (entries beyond
 * max are not written). */
size_t tt_paths_list_presets(tt_preset_entry *out, size_t max);

#endif
