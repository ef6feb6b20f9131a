/* uipresets.h — where the UI finds presets and keeps its history: the
 * user's preset folder ($XDG_DATA_HOME/trackturn/presets), the shipped one
 * (TT_DATADIR/presets, or ./presets when run from the source tree), the
 * history file ($XDG_STATE_HOME/trackturn/history), and the list shown by
 * F3. The folders come from tui/batch/paths.h. */
#ifndef TT_UIPRESETS_H
#define TT_UIPRESETS_H

#include <stdbool.h>
#include <stddef.h>
#include "state.h"

/* Folder paths; "" when unknown (no HOME). Not created. */
void uipresets_user_dir(char *buf, size_t len);
void uipresets_shipped_dir(char *buf, size_t len);
/* History file path, creating its folder; false if there is none. */
bool uipresets_history_path(char *buf, size_t len);
/* mkdir -p of the user's preset folder; false with err on failure. */
bool uipresets_make_user_dir(char *err, size_t errlen);
/* Fill a->presets: user's first, then shipped ones not shadowed by a user's. */
void uipresets_scan(app_state *a);

#endif
