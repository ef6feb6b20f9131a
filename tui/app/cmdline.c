/* cmdline.c — GNU readline in callback mode inside curses.
 *
 * Readline keeps global state, so this module is the only user of it. */
#include "cmdline.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <readline/history.h>
#include <readline/readline.h>

#include "textw.h"

static int cl_pending = EOF;          /* the key readline's getc will return */
static bool cl_active;
static bool cl_history;
static cmdline_state cl_state = CMDLINE_CANCELLED;
static char *cl_line;                 /* accepted line (malloc'ed by readline) */
static char *cl_history_path;
static char cl_prompt[160];
static const char *cl_prefill_text;
static char cl_matches[512];
static FILE *cl_null;                 /* readline's output goes nowhere */
/* Completion of ":set KEY" appends '=' (no blank): a '=' typed right after
 * it steps over it instead of doubling it, as editors do with an
 * auto-closed bracket. The position just after the appended '=', or -1. */
static int cl_auto_eq = -1;
static complete_fn cl_complete_fn;    /* the words of the current line's completion */
static const void *cl_complete_ctx;
#define CL_COMPLETE_MAX 256
static const char *cl_words[CL_COMPLETE_MAX + 1];
static size_t cl_nwords;

static int cl_getc(FILE *f)
{
    (void)f;
    int c = cl_pending;
    cl_pending = EOF;
    return c;
}

static int cl_input_available(void) { return cl_pending != EOF; }

static void cl_redisplay(void) { /* drawn by cmdline_draw in the main redraw */ }

static void cl_on_line(char *line)
{
    /* called by readline from inside rl_callback_read_char */
    free(cl_line);
    cl_line = line;
    cl_state = line ? CMDLINE_ACCEPTED : CMDLINE_CANCELLED;  /* NULL = EOF (Ctrl-D) */
    if (line && cl_history && line[0] != '\0') add_history(line);
    rl_callback_handler_remove();
    cl_active = false;
}

/* Readline would print the candidate list on its own output; show it in
 * the hint line instead. */
static void cl_display_matches(char **matches, int num, int max_length)
{
    (void)max_length;
    size_t used = 0;
    cl_matches[0] = '\0';
    for (int i = 1; i <= num && matches[i]; i++) {
        size_t n = strlen(matches[i]);
        if (used + n + 2 >= sizeof cl_matches) break;
        if (used) cl_matches[used++] = ' ';
        memcpy(cl_matches + used, matches[i], n);
        used += n;
        cl_matches[used] = '\0';
    }
}

static int cl_startup_prefill(void)
{
    if (cl_prefill_text) rl_insert_text(cl_prefill_text);
    cl_prefill_text = NULL;
    rl_startup_hook = NULL;
    return 0;
}

/* ---- completion: complete.h's words through readline ---------------------- */

static char *cl_generator(const char *text, int state)
{
    static size_t idx, len;
    if (state == 0) { idx = 0; len = strlen(text); }
    while (idx < cl_nwords) {
        const char *w = cl_words[idx++];
        if (strncmp(w, text, len) == 0) return strdup(w);
    }
    return NULL;
}

/* rl_attempted_completion_function: the words, else (COMPLETE_FILES, or
 * no word matches with COMPLETE_WORDS_OR_FILES) readline's own file names. */
static char **cl_complete(const char *text, int start, int end)
{
    (void)end;
    size_t n = 0;
    int append = ' ';
    complete_kind k = cl_complete_fn(cl_complete_ctx, rl_line_buffer, start, cl_words, CL_COMPLETE_MAX,
                                     &n, &append);
    cl_words[n] = NULL;
    cl_nwords = n;
    if (k != COMPLETE_FILES) {
        if (append == COMPLETE_APPEND_SMART) {
            size_t len = strlen(text), hits = 0;
            const char *last = NULL;
            for (size_t i = 0; i < n; i++)
                if (strncmp(cl_words[i], text, len) == 0) { hits++; last = cl_words[i]; }
            append = hits == 1 && last[strlen(last) - 1] != '=' ? ' ' : '\0';
        }
        rl_completion_append_character = append;
        rl_attempted_completion_over = 1;     /* no file-name fallback */
        char **m = rl_completion_matches(text, cl_generator);
        if (m || k == COMPLETE_WORDS) return m;
    }
    /* readline's own file-name completer */
    rl_attempted_completion_over = 0;
    rl_completion_append_character = ' ';
    return NULL;
}

/* ---- the line ------------------------------------------------------------------ */

void cmdline_init(const char *history_path)
{
    rl_readline_name = "trackturn";
    rl_catch_signals = 0;        /* term.c owns the signals */
    rl_catch_sigwinch = 0;       /* curses handles resizes (KEY_RESIZE) */
    rl_change_environment = 0;   /* do not export LINES/COLUMNS */
    rl_prep_term_function = NULL;   /* curses already owns the tty */
    rl_deprep_term_function = NULL;
    rl_getc_function = cl_getc;
    rl_input_available_hook = cl_input_available;
    rl_redisplay_function = cl_redisplay;
    rl_completion_display_matches_hook = cl_display_matches;
    cl_null = fopen("/dev/null", "w");
    if (cl_null) rl_outstream = cl_null;
    using_history();
    stifle_history(1000);
    if (history_path) {
        cl_history_path = strdup(history_path);
        if (read_history(history_path) != 0 && errno != ENOENT) { /* unreadable: start empty */ }
    }
}

void cmdline_shutdown(void)
{
    if (cl_active) cmdline_cancel();
    if (cl_history_path) {
        if (write_history(cl_history_path) == 0) history_truncate_file(cl_history_path, 1000);
        free(cl_history_path);
        cl_history_path = NULL;
    }
    free(cl_line);
    cl_line = NULL;
    if (cl_null) { fclose(cl_null); cl_null = NULL; rl_outstream = NULL; }
}

void cmdline_begin(const char *prompt, const char *prefill, bool history,
                   complete_fn complete, const void *ctx)
{
    if (cl_active) rl_callback_handler_remove();
    snprintf(cl_prompt, sizeof cl_prompt, "%s", prompt);
    cl_history = history;
    cl_state = CMDLINE_EDITING;
    cl_matches[0] = '\0';
    cl_auto_eq = -1;
    free(cl_line);
    cl_line = NULL;
    cl_complete_fn = complete;
    cl_complete_ctx = ctx;
    rl_attempted_completion_function = complete ? cl_complete : NULL;
    /* no file-name fallback when a custom completer finds nothing */
    rl_completion_entry_function = NULL;
    cl_prefill_text = prefill;
    rl_startup_hook = cl_startup_prefill;
    /* readline draws nothing itself (redisplay hook), so the prompt it
     * gets is empty and cmdline_draw paints cl_prompt */
    rl_callback_handler_install("", cl_on_line);
    if (cl_prefill_text) cl_startup_prefill();   /* some readline versions skip the hook here */
    cl_active = true;
}

const char *cmdline_result(void) { return cl_line ? cl_line : ""; }

void cmdline_cancel(void)
{
    if (!cl_active) return;
    rl_callback_handler_remove();
    cl_active = false;
    cl_state = CMDLINE_CANCELLED;
    cl_matches[0] = '\0';
}

static void cl_send(int c)
{
    cl_pending = c;
    rl_callback_read_char();
}

cmdline_state cmdline_feed(WINDOW *input, int key)
{
    if (!cl_active) return cl_state;
    if (key != '\t') cl_matches[0] = '\0';
    int auto_eq = cl_auto_eq;
    cl_auto_eq = -1;
    if (key == '=' && auto_eq >= 0 && auto_eq == rl_point && rl_point > 0 &&
        rl_point <= rl_end && rl_line_buffer[rl_point - 1] == '=')
        return CMDLINE_EDITING;   /* step over the '=' the completion appended */
    switch (key) {
    case '\t': {
        int before = rl_point;
        cl_send('\t');
        if (cl_active && rl_point > before && rl_line_buffer[rl_point - 1] == '=')
            cl_auto_eq = rl_point;   /* the '=' came with the completion */
        break;
    }
    case 27: {
        /* A lone Esc cancels at once; Esc followed at once by another key
         * is a Meta/Alt combination and goes to readline (M-b, M-f...). */
        nodelay(input, TRUE);
        int next = wgetch(input);
        nodelay(input, FALSE);
        if (next == ERR) {
            cmdline_cancel();
            return CMDLINE_CANCELLED;
        }
        cl_send(27);
        if (cl_active && next < 256) cl_send(next);
        break;
    }
    /* curses decodes the cursor keys itself: call the readline commands */
    case KEY_LEFT:      rl_backward_char(1, 0); break;
    case KEY_RIGHT:     rl_forward_char(1, 0); break;
    case KEY_HOME:      rl_beg_of_line(1, 0); break;
    case KEY_END:       rl_end_of_line(1, 0); break;
    case KEY_DC:        rl_delete(1, 0); break;
    case KEY_BACKSPACE: rl_rubout(1, 0); break;
    case KEY_UP:        if (cl_history) rl_get_previous_history(1, 0); break;
    case KEY_DOWN:      if (cl_history) rl_get_next_history(1, 0); break;
    case KEY_ENTER:     cl_send('\r'); break;
    default:
        if (key >= 0 && key < 256) {
            if (key == 4 && rl_end == 0) {   /* Ctrl-D on an empty line: cancel */
                cmdline_cancel();
                return CMDLINE_CANCELLED;
            }
            cl_send(key);
        }
        break;
    }
    return cl_active ? CMDLINE_EDITING : cl_state;
}

const char *cmdline_matches_text(void) { return cl_matches; }

void cmdline_draw(WINDOW *win, bool utf8)
{
    int w = getmaxx(win);
    werase(win);
    char prompt[200];
    textw_render(cl_prompt, utf8, prompt, sizeof prompt);
    int pw = textw_width(prompt);
    wattron(win, A_BOLD);
    mvwaddnstr(win, 0, 0, prompt, (int)textw_prefix_bytes(prompt, w - 1));
    wattroff(win, A_BOLD);
    if (!cl_active) return;
    const char *buf = rl_line_buffer ? rl_line_buffer : "";
    /* cursor column in code points */
    int point = rl_point;
    char before[1024];
    size_t nb = (size_t)point < sizeof before ? (size_t)point : sizeof before - 1;
    memcpy(before, buf, nb);
    before[nb] = '\0';
    int cur = textw_width(before);
    int room = w - pw - 1;
    if (room < 4) room = 4;
    /* scroll horizontally so the cursor stays visible */
    int first = cur >= room ? cur - room + 1 : 0;
    const char *start = buf + textw_prefix_bytes(buf, first);
    mvwaddnstr(win, 0, pw, start, (int)textw_prefix_bytes(start, room));
    wmove(win, 0, pw + cur - first);
}
