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

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include "preset.h"
#include "status.h"

/* $XDG_DATA_HOME/trackturn/presets (a relative XDG value is ignored, as
 * the XDG Base Directory specification says). TT_ERR_IO when neither
 * XDG_DATA_HOME nor HOME is usable. */
tt_status paths_user_presets(char *buf, size_t len);

/* The same folder, created (mkdir -p) for a save; err says why not. */
tt_status paths_make_user_presets(char *dir, size_t len, char *err, size_t errlen);

/* The shipped presets folder: TT_DATADIR/presets if it exists, else
 * <dir of the executable>/../presets (the build tree), else "presets".
 * TT_ERR_IO when none exists. */
tt_status paths_shipped_presets(char *buf, size_t len);

/* $XDG_STATE_HOME/trackturn/NAME ("history", the journal of measured
 * runs, a recovered scenario), its folder created. */
tt_status paths_state_file(const char *name, char *buf, size_t len);

/* A file name typed in the calculator with a shell's ~ expanded: "~/x"
 * and "~" are in $HOME (else the password entry's home), "~user/x" in
 * that user's home; anything else is copied. TT_ERR_INVALID with the
 * reason in err for an unknown user or a name longer than len. */
tt_status paths_expand_user(const char *name, char *out, size_t len, char *err, size_t errlen);

/* mkdir -p (mode 0700 for new folders). */
tt_status paths_make_dirs(const char *dir, char *err, size_t errlen);

/* Resolve a preset name or path with the user folder first, then the
 * shipped one (core's tt_preset_resolve over the folders above). */
tt_status paths_resolve_preset(const char *ref, char *path, size_t len, char *err, size_t errlen);

/* Whether the preset name ref resolves to a user preset that shadows a
 * shipped one (core's tt_preset_shadows over the folders above). */
bool paths_preset_shadows(const char *ref);

typedef struct {
    char name[TT_PRESET_NAME_MAX];  /* without .ini; "shipped:NAME" for a shadowed shipped one */
    char path[PATH_MAX];            /* "" when it does not fit */
    bool shipped;                   /* from the shipped folder */
    bool shadows;                   /* a user preset that hides a shipped one of its name */
} paths_preset;

/* The presets there are: the user's, then the shipped ones (those a user
 * preset of the same name shadows as shipped:NAME), each group sorted by
 * name; at most max. Returns how many were written. */
size_t paths_list_presets(paths_preset *out, size_t max);

#endif
