/* term.c — newterm start-up, signals and terminal restore. */
#include "term.h"

#include "outfile.h"

#include <curses.h>
#include <langinfo.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sysexits.h>
/* terminfo's <term.h>, not ours: -Itui/app puts this folder first */
#if defined __has_include
#if __has_include(<ncursesw/term.h>)
#include <ncursesw/term.h>
#else
#include <ncurses/term.h>
#endif
#else
#include <ncursesw/term.h>
#endif
#include <termios.h>
#include <unistd.h>

static SCREEN *term_screen;
static bool term_running;
static struct termios term_saved_tios;
static bool term_have_tios;
/* Terminfo strings that undo what curses did, copied at start so the
 * fatal-signal handler can write them with write(2) (async-signal-safe). */
static char term_reset_seq[256];
static size_t term_reset_len;
static volatile sig_atomic_t term_sigint, term_sigterm;

static void term_add_cap(const char *name)
{
    char *s = tigetstr(name);
    if (s == NULL || s == (char *)-1) return;
    size_t n = strlen(s);
    if (term_reset_len + n >= sizeof term_reset_seq) return;
    memcpy(term_reset_seq + term_reset_len, s, n);
    term_reset_len += n;
}

static void term_on_flag_signal(int sig)
{
    if (sig == SIGINT) term_sigint = 1;
    else term_sigterm = sig;
}

/* Fatal signal: restore the tty with async-signal-safe calls only, then
 * re-raise with the default action so the exit status and core dump are
 * what they would have been. */
static void term_on_fatal_signal(int sig)
{
    if (term_running) {
        if (term_reset_len > 0) {
            ssize_t ignored = write(STDOUT_FILENO, term_reset_seq, term_reset_len);
            (void)ignored;
        }
        if (term_have_tios) tcsetattr(STDIN_FILENO, TCSAFLUSH, &term_saved_tios);
    }
    tt_outfile_remove_temporaries();   /* a save in progress leaves nothing behind */
    signal(sig, SIG_DFL);
    raise(sig);
}

static void term_install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    sa.sa_handler = term_on_flag_signal;   /* no SA_RESTART: getch returns at once */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    sa.sa_handler = term_on_fatal_signal;
    sa.sa_flags = (int)SA_RESETHAND;
    /* Every other signal whose default action ends the process (signal(7):
     * Term and Core). Left alone: SIGKILL/SIGSTOP (cannot be caught),
     * SIGTSTP/SIGTTIN/SIGTTOU/SIGCONT (stop and resume: ncurses handles
     * them), SIGCHLD/SIGURG/SIGWINCH (ignored by default). A signal the
     * user set to SIG_IGN before starting us stays ignored (nohup). */
    static const int fatal[] = {
        SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGQUIT, SIGTRAP, SIGSYS, SIGXCPU, SIGXFSZ,
        SIGUSR1, SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF, SIGPIPE, SIGPOLL,
#ifdef SIGSTKFLT
        SIGSTKFLT,
#endif
#ifdef SIGPWR
        SIGPWR,
#endif
    };
    for (size_t i = 0; i < sizeof fatal / sizeof fatal[0]; i++) {
        struct sigaction old;
        if (sigaction(fatal[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
            continue;
        sigaction(fatal[i], &sa, NULL);
    }
}

static void term_atexit(void) { term_stop(); }

int term_start(term_caps *caps)
{
    setlocale(LC_ALL, "");
    setlocale(LC_NUMERIC, "C");   /* numbers are read and written in the C locale */
    caps->utf8 = strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
    caps->color = false;

    if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
        fprintf(stderr, "trackturn: the interactive calculator needs a terminal on stdin and "
                        "stdout; for scripts and pipes use `trackturn --batch` (see --help)\n");
        return EX_USAGE;
    }
    const char *tname = getenv("TERM");
    if (tname == NULL || tname[0] == '\0') {
        fprintf(stderr, "trackturn: TERM is not set, so the terminal type is unknown; set TERM "
                        "(e.g. TERM=xterm-256color) or use `trackturn --batch`\n");
        return EX_UNAVAILABLE;
    }
    /* A terminal that cannot address the cursor (TERM=dumb, a printing
     * terminal) cannot show a full-screen form: refuse it like an unknown
     * one, asking terminfo before curses writes anything. */
    int terr = 0;
    if (setupterm(tname, STDOUT_FILENO, &terr) == OK) {
        const char *cup = tigetstr("cup");
        const bool addressable = cup != NULL && cup != (char *)-1;
        del_curterm(cur_term);
        if (!addressable) {
            fprintf(stderr, "trackturn: terminal type '%s' cannot move the cursor, so it cannot show "
                            "the calculator; set TERM to a full-screen type or use `trackturn --batch`\n",
                    tname);
            return EX_UNAVAILABLE;
        }
    }
    if (tcgetattr(STDIN_FILENO, &term_saved_tios) == 0) term_have_tios = true;

    /* newterm (not initscr) so an unknown TERM gives us an error to
     * report instead of curses printing and exiting on its own. */
    term_screen = newterm(NULL, stdout, stdin);
    if (term_screen == NULL) {
        fprintf(stderr, "trackturn: unknown terminal type '%s' (no terminfo entry); set TERM to "
                        "a known type or use `trackturn --batch`\n", tname);
        return EX_UNAVAILABLE;
    }
    set_term(term_screen);
    term_running = true;
    term_reset_len = 0;
    term_add_cap("sgr0");
    term_add_cap("cnorm");
    term_add_cap("rmkx");
    term_add_cap("rmcup");
    atexit(term_atexit);
    term_install_signals();

    raw();            /* Ctrl-C, Ctrl-S arrive as keys: we decide what they mean */
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    set_escdelay(25); /* Esc answers at once, arrow sequences still decode */
    curs_set(0);

    const char *nc = getenv("NO_COLOR");
    if ((nc == NULL || nc[0] == '\0') && has_colors()) {
        start_color();
        use_default_colors();
        caps->color = COLORS >= 8;
    }
    return 0;
}

void term_stop(void)
{
    if (!term_running) return;
    term_running = false;
    curs_set(1);
    endwin();
    fflush(stdout);
    if (term_screen != NULL) {
        delscreen(term_screen);
        term_screen = NULL;
    }
}

bool term_take_interrupt(void)
{
    if (!term_sigint) return false;
    term_sigint = 0;
    return true;
}

int term_take_terminate(void)
{
    int s = term_sigterm;
    term_sigterm = 0;
    return s;
}

bool term_signal_pending(void)
{
    return term_sigint != 0 || term_sigterm != 0;
}
