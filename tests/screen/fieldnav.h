/* fieldnav.h — find and select a parameter field on the calculator's
 * screen (shared by the screen tests and the UI bench). */
#ifndef TT_SCREEN_FIELDNAV_H
#define TT_SCREEN_FIELDNAV_H

#include <stdbool.h>
#include "harness.h"
#include "scenario.h"

/* The selected field: the parameter row in reverse video; NULL if none. */
const tt_param *scr_selected_param(scr_session *s);
/* Press Down until the parameter `key` is selected; false on timeout. */
bool scr_goto_field(scr_session *s, const char *key);

#endif
