/* harness.h — run the real trackturn binary on a pseudo-terminal and read
 * its screen through libvterm, the way a user sees it.
 *
 * Every session gets a pinned environment (TERM=xterm-256color,
 * LC_ALL=C.UTF-8, INPUTRC=/dev/null) and a throwaway HOME with its own
 * XDG data/state/config directories, so a test never reads or writes the
 * developer's files. Waiting is always "poll the pty until the screen
 * shows X or the timeout passes" — never a bare sleep. */
#ifndef TT_SCREEN_HARNESS_H
#define TT_SCREEN_HARNESS_H

#include <stdbool.h>
#include <stddef.h>
#include <sys/types.h>

/* Timeout for every wait, generous for a loaded 2-core machine. */
#define SCR_TIMEOUT_MS 10000

typedef struct scr_session scr_session;

/* Start `binary` with args (NULL-terminated, may be NULL) on a rows x cols
 * terminal. env_extra: NULL-terminated "NAME=value" strings added to the
 * pinned environment (may be NULL). home: an existing throwaway home to
 * reuse (NULL = make a new one, removed by scr_close). */
scr_session *scr_open(const char *binary, const char *const *args, int rows, int cols,
                      const char *const *env_extra, const char *home);
/* A throwaway home to share between sessions (e.g. save, then reopen);
 * scr_home_remove deletes it with everything in it. */
bool scr_home_new(char *buf, size_t len);
void scr_home_remove(const char *home);
/* Kill the child if still running, free everything, remove an own home. */
void scr_close(scr_session *s);

/* The throwaway home directory of the session. */
const char *scr_home(const scr_session *s);
/* The program's process id (for signals). */
pid_t scr_pid(const scr_session *s);
/* Whether the program has the terminal on the alternate screen now. */
bool scr_altscreen(const scr_session *s);
/* After the program closed the terminal: whether it left it in line
 * mode with echo (ICANON and ECHO), as a shell needs it. */
bool scr_tty_restored(const scr_session *s);

/* Send raw bytes to the program (keys as the terminal would send them). */
void scr_send(scr_session *s, const char *bytes);
/* Cursor keys as the terminal sends them in its current mode (normal
 * "ESC [ B" or, after the program's keypad_xmit, application "ESC O B"):
 * libvterm encodes them from the mode the program selected. */
typedef enum { SCR_KEY_UP, SCR_KEY_DOWN, SCR_KEY_LEFT, SCR_KEY_RIGHT } scr_cursor_key;
void scr_cursor(scr_session *s, scr_cursor_key k);
/* Key sequences that do not depend on the mode (xterm). */
#define KEY_S_ESC    "\033"
#define KEY_S_ENTER  "\r"
#define KEY_S_TAB    "\t"
#define KEY_S_F1     "\033OP"
#define KEY_S_F2     "\033OQ"
#define KEY_S_F3     "\033OR"
#define KEY_S_F4     "\033OS"
#define KEY_S_F5     "\033[15~"
#define KEY_S_F10    "\033[21~"

/* Read whatever output is pending for up to ms milliseconds (feeds vterm). */
void scr_pump(scr_session *s, int ms);
/* Wait until the screen contains text (UTF-8); false on timeout. */
bool scr_wait_text(scr_session *s, const char *text, int timeout_ms);
/* Wait until the screen no longer contains text. */
bool scr_wait_gone(scr_session *s, const char *text, int timeout_ms);
/* Wait until the output has been quiet for quiet_ms (a redraw finished). */
void scr_wait_quiet(scr_session *s, int quiet_ms, int timeout_ms);
/* Wait for output to start and then to pause for quiet_ms; returns the
 * time (scr_now_ms) of the last byte received, or -1 if nothing came
 * within timeout_ms. Used to time a redraw from the outside. */
double scr_wait_redraw(scr_session *s, int quiet_ms, int timeout_ms);
/* Whether the current screen contains text. */
bool scr_has_text(scr_session *s, const char *text);

/* One row as UTF-8 (trailing blanks kept); returns bytes written. */
size_t scr_row(scr_session *s, int row, char *buf, size_t len);
/* One cell as UTF-8 (" " when empty). */
void scr_cell(scr_session *s, int row, int col, char out[16]);
/* Whether the cell is drawn in reverse video (how the UI marks the selected field). */
bool scr_cell_reverse(scr_session *s, int row, int col);
/* The row on which text appears first, or -1. */
int scr_find_row(scr_session *s, const char *text);
/* The whole screen, rows separated by '\n' (for failure messages). */
void scr_dump(scr_session *s, char *buf, size_t len);

/* Change the terminal size (TIOCSWINSZ on the pty + the vterm size); the
 * kernel sends SIGWINCH to the program. */
void scr_resize(scr_session *s, int rows, int cols);
int scr_rows(const scr_session *s);
int scr_cols(const scr_session *s);

/* Wait for the program to exit; true with its exit status (or 128+signal). */
bool scr_wait_exit(scr_session *s, int timeout_ms, int *status);

/* Milliseconds on a monotonic clock. */
double scr_now_ms(void);

#endif
