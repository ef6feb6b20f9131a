/* app.h — the interactive full-screen calculator (ncurses + readline). */
#ifndef TT_APP_H
#define TT_APP_H

/* Run the UI on a terminal. preset: NULL for the built-in default
 * scenario, else a preset name or path. Returns a process exit status
 * (0, or a sysexits.h code when it cannot start, with a message on stderr
 * pointing to batch mode). */
int app_run(const char *preset);

#endif
