/* term.h — the terminal's life cycle: start-up with newterm, the
 * capabilities the UI may use, signals, and restoring the terminal on
 * every way out (normal exit, exit(), SIGTERM/SIGHUP, fatal signals).
 *
 * Like tmux and htop, the screen code never calls endwin itself: it asks
 * term_stop(), which is idempotent and is also what the signal and atexit
 * paths use. */
#ifndef TT_TERM_H
#define TT_TERM_H

#include <stdbool.h>

typedef struct {
    bool utf8;    /* locale is UTF-8: Unicode glyphs and braille allowed */
    bool color;   /* colour pairs may be used (false for NO_COLOR, monochrome) */
} term_caps;

/* Start curses on stdin/stdout. On failure writes a message to stderr
 * (pointing to `trackturn --batch`) and returns a sysexits code:
 * EX_USAGE when stdin/stdout is not a terminal, EX_UNAVAILABLE for an
 * unknown TERM. Returns 0 on success. */
int term_start(term_caps *caps);

/* Restore the terminal (endwin, cursor, keypad). Safe to call twice. */
void term_stop(void);

/* Pending signal requests, polled by the main loop (handlers only set
 * flags; the real work happens outside the handler). */
bool term_take_interrupt(void);  /* SIGINT arrived: treat as a quit request */
int term_take_terminate(void);   /* SIGTERM/SIGHUP number, or 0 */
bool term_signal_pending(void);  /* either is waiting (not taken): long work should stop */

#endif
