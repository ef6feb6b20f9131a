/* harness.c — forkpty + libvterm screen-test driver (harness.h). */
#include "harness.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>
#include <vterm.h>

struct scr_session {
    pid_t pid;
    int fd;              /* pty master, -1 once the child hung up */
    bool exited;
    int status;
    VTerm *vt;
    VTermScreen *screen;
    int rows, cols;
    char home[256];
    bool own_home;
    bool altscreen;              /* the program switched to the alternate screen */
    bool have_final_tty;         /* final_tty holds the terminal as the program left it */
    struct termios final_tty;
};

/* libvterm reports the program's terminal-mode changes here. */
static int vterm_settermprop(VTermProp prop, VTermValue *val, void *user)
{
    scr_session *s = user;
    if (prop == VTERM_PROP_ALTSCREEN)
        s->altscreen = val->boolean != 0;
    return 1;
}

static const VTermScreenCallbacks screen_callbacks = { .settermprop = vterm_settermprop };

double scr_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

/* vterm answers terminal queries (e.g. cursor position reports) here. */
static void vterm_out(const char *bytes, size_t len, void *user)
{
    scr_session *s = user;
    while (s->fd >= 0 && len > 0) {
        ssize_t n = write(s->fd, bytes, len);
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN)
                continue;
            return;
        }
        bytes += n;
        len -= (size_t)n;
    }
}

static bool make_dir(const char *base, const char *sub)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", base, sub);
    /* create every component */
    for (char *q = p + strlen(base) + 1; *q; q++) {
        if (*q == '/') {
            *q = '\0';
            mkdir(p, 0700);
            *q = '/';
        }
    }
    return mkdir(p, 0700) == 0 || errno == EEXIST;
}

static void child_exec(const char *binary, const char *const *args,
                       const char *const *env_extra, const char *home)
{
    const char *path = getenv("PATH");
    char keep_path[4096];
    snprintf(keep_path, sizeof keep_path, "%s", path ? path : "/usr/bin:/bin");
    clearenv();
    char buf[600];
    setenv("PATH", keep_path, 1);
    setenv("TERM", "xterm-256color", 1);
    setenv("LC_ALL", "C.UTF-8", 1);
    setenv("LANG", "C.UTF-8", 1);
    setenv("INPUTRC", "/dev/null", 1);
    setenv("HOME", home, 1);
    snprintf(buf, sizeof buf, "%s/.local/share", home);
    setenv("XDG_DATA_HOME", buf, 1);
    snprintf(buf, sizeof buf, "%s/.local/state", home);
    setenv("XDG_STATE_HOME", buf, 1);
    snprintf(buf, sizeof buf, "%s/.config", home);
    setenv("XDG_CONFIG_HOME", buf, 1);
    setenv("ESCDELAY", "25", 1);
    for (size_t i = 0; env_extra && env_extra[i]; i++)
        putenv((char *)env_extra[i]);

    const char *argv[32];
    size_t n = 0;
    argv[n++] = binary;
    for (size_t i = 0; args && args[i] && n < 31; i++)
        argv[n++] = args[i];
    argv[n] = NULL;
    execv(binary, (char *const *)argv);
    fprintf(stderr, "screen-test: cannot run %s: %s\n", binary, strerror(errno));
    _exit(127);
}

scr_session *scr_open(const char *binary, const char *const *args, int rows, int cols,
                      const char *const *env_extra, const char *home)
{
    scr_session *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->fd = -1;
    s->rows = rows;
    s->cols = cols;
    if (home) {
        snprintf(s->home, sizeof s->home, "%s", home);
    } else {
        snprintf(s->home, sizeof s->home, "/tmp/tt-screen-XXXXXX");
        if (!mkdtemp(s->home)) {
            free(s);
            return NULL;
        }
        s->own_home = true;
    }
    make_dir(s->home, ".local/share/trackturn/presets");
    make_dir(s->home, ".local/state/trackturn");
    make_dir(s->home, ".config");

    struct winsize ws = { .ws_row = (unsigned short)rows, .ws_col = (unsigned short)cols };
    fflush(stdout);
    s->pid = forkpty(&s->fd, NULL, NULL, &ws);
    if (s->pid < 0) {
        scr_close(s);
        return NULL;
    }
    if (s->pid == 0)
        child_exec(binary, args, env_extra, s->home);

    fcntl(s->fd, F_SETFL, fcntl(s->fd, F_GETFL) | O_NONBLOCK);
    s->vt = vterm_new(rows, cols);
    vterm_set_utf8(s->vt, 1);
    vterm_output_set_callback(s->vt, vterm_out, s);
    s->screen = vterm_obtain_screen(s->vt);
    vterm_screen_enable_altscreen(s->screen, 1);
    vterm_screen_set_callbacks(s->screen, &screen_callbacks, s);
    vterm_screen_reset(s->screen, 1);
    return s;
}

static void reap(scr_session *s, bool block)
{
    if (s->exited || s->pid <= 0)
        return;
    int st;
    pid_t r = waitpid(s->pid, &st, block ? 0 : WNOHANG);
    if (r == s->pid) {
        s->exited = true;
        s->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
}

static int rm_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb; (void)flag; (void)ftw;
    remove(path);
    return 0;
}

bool scr_home_new(char *buf, size_t len)
{
    if (snprintf(buf, len, "/tmp/tt-screen-XXXXXX") >= (int)len)
        return false;
    return mkdtemp(buf) != NULL;
}

void scr_home_remove(const char *home)
{
    if (home && strncmp(home, "/tmp/tt-screen-", 15) == 0)   /* never anything else */
        nftw(home, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

void scr_close(scr_session *s)
{
    if (!s)
        return;
    if (s->pid > 0 && !s->exited) {
        kill(s->pid, SIGTERM);
        double end = scr_now_ms() + 3000;
        while (!s->exited && scr_now_ms() < end) {
            scr_pump(s, 20);
            reap(s, false);
        }
        if (!s->exited) {
            kill(s->pid, SIGKILL);
            reap(s, true);
        }
    }
    if (s->fd >= 0)
        close(s->fd);
    if (s->vt)
        vterm_free(s->vt);
    if (s->own_home)
        scr_home_remove(s->home);
    free(s);
}

const char *scr_home(const scr_session *s) { return s->home; }
pid_t scr_pid(const scr_session *s) { return s->pid; }
bool scr_altscreen(const scr_session *s) { return s->altscreen; }

bool scr_tty_restored(const scr_session *s)
{
    return s->have_final_tty && (s->final_tty.c_lflag & (ICANON | ECHO)) == (ICANON | ECHO);
}
int scr_rows(const scr_session *s) { return s->rows; }
int scr_cols(const scr_session *s) { return s->cols; }

void scr_send(scr_session *s, const char *bytes)
{
    size_t len = strlen(bytes);
    while (s->fd >= 0 && len > 0) {
        ssize_t n = write(s->fd, bytes, len);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            if (errno == EAGAIN) {
                scr_pump(s, 5);      /* the program is busy: drain its output first */
                continue;
            }
            return;
        }
        bytes += n;
        len -= (size_t)n;
    }
}

void scr_cursor(scr_session *s, scr_cursor_key k)
{
    static const VTermKey map[] = { VTERM_KEY_UP, VTERM_KEY_DOWN, VTERM_KEY_LEFT, VTERM_KEY_RIGHT };
    /* vterm writes the sequence through vterm_out, i.e. to the program */
    vterm_keyboard_key(s->vt, map[k], VTERM_MOD_NONE);
}

/* Returns true if any output arrived. */
static bool pump_once(scr_session *s, int ms)
{
    if (s->fd < 0) {
        reap(s, false);
        return false;
    }
    struct pollfd p = { .fd = s->fd, .events = POLLIN };
    int r = poll(&p, 1, ms < 0 ? 0 : ms);
    if (r <= 0)
        return false;
    bool got = false;
    char buf[8192];
    for (;;) {
        ssize_t n = read(s->fd, buf, sizeof buf);
        if (n > 0) {
            vterm_input_write(s->vt, buf, (size_t)n);
            got = true;
            continue;
        }
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0 && errno == EAGAIN)
            break;
        /* EOF or EIO: the child closed the terminal; keep its last modes */
        s->have_final_tty = tcgetattr(s->fd, &s->final_tty) == 0;
        close(s->fd);
        s->fd = -1;
        reap(s, false);
        break;
    }
    return got;
}

void scr_pump(scr_session *s, int ms)
{
    double end = scr_now_ms() + ms;
    do {
        double left = end - scr_now_ms();
        pump_once(s, left > 0 ? (int)left : 0);
    } while (scr_now_ms() < end && s->fd >= 0);
}

static size_t put_utf8(uint32_t cp, char *out)
{
    if (cp < 0x80) { out[0] = (char)cp; return 1; }
    if (cp < 0x800) {
        out[0] = (char)(0xC0 | (cp >> 6)); out[1] = (char)(0x80 | (cp & 0x3F)); return 2;
    }
    if (cp < 0x10000) {
        out[0] = (char)(0xE0 | (cp >> 12)); out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[2] = (char)(0x80 | (cp & 0x3F)); return 3;
    }
    out[0] = (char)(0xF0 | (cp >> 18)); out[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    out[2] = (char)(0x80 | ((cp >> 6) & 0x3F)); out[3] = (char)(0x80 | (cp & 0x3F)); return 4;
}

void scr_cell(scr_session *s, int row, int col, char out[16])
{
    VTermScreenCell cell;
    VTermPos pos = { .row = row, .col = col };
    size_t n = 0;
    if (row >= 0 && col >= 0 && row < s->rows && col < s->cols && vterm_screen_get_cell(s->screen, pos, &cell))
        for (int k = 0; k < VTERM_MAX_CHARS_PER_CELL && cell.chars[k] && n + 4 < 16; k++) {
            if (cell.chars[k] == (uint32_t)-1)
                break;
            n += put_utf8(cell.chars[k], out + n);
        }
    if (n == 0)
        out[n++] = ' ';
    out[n] = '\0';
}

size_t scr_row(scr_session *s, int row, char *buf, size_t len)
{
    size_t used = 0;
    if (len == 0)
        return 0;
    for (int col = 0; col < s->cols; col++) {
        VTermScreenCell cell;
        VTermPos pos = { .row = row, .col = col };
        char tmp[4 * VTERM_MAX_CHARS_PER_CELL + 1];
        size_t n = 0;
        if (vterm_screen_get_cell(s->screen, pos, &cell)) {
            for (int k = 0; k < VTERM_MAX_CHARS_PER_CELL && cell.chars[k]; k++) {
                if (cell.chars[k] == (uint32_t)-1)
                    break;
                n += put_utf8(cell.chars[k], tmp + n);
            }
            if (cell.width == 2)
                col++;
        }
        if (n == 0)
            tmp[n++] = ' ';
        if (used + n + 1 > len)
            break;
        memcpy(buf + used, tmp, n);
        used += n;
    }
    buf[used] = '\0';
    return used;
}

bool scr_cell_reverse(scr_session *s, int row, int col)
{
    VTermScreenCell cell;
    VTermPos pos = { .row = row, .col = col };
    return vterm_screen_get_cell(s->screen, pos, &cell) && cell.attrs.reverse;
}

int scr_find_row(scr_session *s, const char *text)
{
    char row[4096];
    for (int r = 0; r < s->rows; r++) {
        scr_row(s, r, row, sizeof row);
        if (strstr(row, text))
            return r;
    }
    return -1;
}

bool scr_has_text(scr_session *s, const char *text)
{
    return scr_find_row(s, text) >= 0;
}

void scr_dump(scr_session *s, char *buf, size_t len)
{
    size_t used = 0;
    if (len == 0)
        return;
    buf[0] = '\0';
    char row[4096];
    for (int r = 0; r < s->rows; r++) {
        size_t n = scr_row(s, r, row, sizeof row);
        while (n > 0 && row[n - 1] == ' ')
            row[--n] = '\0';
        int w = snprintf(buf + used, len - used, "%2d|%s\n", r, row);
        if (w < 0 || (size_t)w >= len - used)
            break;
        used += (size_t)w;
    }
}

bool scr_wait_text(scr_session *s, const char *text, int timeout_ms)
{
    double end = scr_now_ms() + timeout_ms;
    for (;;) {
        if (scr_has_text(s, text))
            return true;
        double left = end - scr_now_ms();
        if (left <= 0 || (s->fd < 0 && s->exited))
            return scr_has_text(s, text);
        pump_once(s, left < 50 ? (int)left : 50);
    }
}

bool scr_wait_gone(scr_session *s, const char *text, int timeout_ms)
{
    double end = scr_now_ms() + timeout_ms;
    for (;;) {
        if (!scr_has_text(s, text))
            return true;
        double left = end - scr_now_ms();
        if (left <= 0 || s->fd < 0)
            return !scr_has_text(s, text);
        pump_once(s, left < 50 ? (int)left : 50);
    }
}

void scr_wait_quiet(scr_session *s, int quiet_ms, int timeout_ms)
{
    double end = scr_now_ms() + timeout_ms;
    while (scr_now_ms() < end && s->fd >= 0)
        if (!pump_once(s, quiet_ms))
            return;
}

double scr_wait_redraw(scr_session *s, int quiet_ms, int timeout_ms)
{
    double end = scr_now_ms() + timeout_ms, last = -1;
    while (last < 0 && scr_now_ms() < end && s->fd >= 0)
        if (pump_once(s, 20))
            last = scr_now_ms();
    while (last >= 0 && scr_now_ms() < end && s->fd >= 0 && pump_once(s, quiet_ms))
        last = scr_now_ms();
    return last;
}

void scr_resize(scr_session *s, int rows, int cols)
{
    struct winsize ws = { .ws_row = (unsigned short)rows, .ws_col = (unsigned short)cols };
    s->rows = rows;
    s->cols = cols;
    vterm_set_size(s->vt, rows, cols);
    if (s->fd >= 0)
        ioctl(s->fd, TIOCSWINSZ, &ws);
}

bool scr_wait_exit(scr_session *s, int timeout_ms, int *status)
{
    double end = scr_now_ms() + timeout_ms;
    for (;;) {
        reap(s, false);
        if (s->exited) {
            if (status)
                *status = s->status;
            return true;
        }
        if (scr_now_ms() >= end)
            return false;
        if (s->fd >= 0)
            pump_once(s, 20);
        else {
            struct timespec t = { 0, 10 * 1000 * 1000 };  /* child closed the pty, reaping it */
            nanosleep(&t, NULL);
        }
    }
}
