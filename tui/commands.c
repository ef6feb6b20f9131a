/* commands.c — ':' commands and their completion. */
#include "commands.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <readline/readline.h>

#include "figure.h"
#include "svg.h"

typedef void (*commands_fn)(app_state *a, char *args);

static void cmd_set(app_state *a, char *args);
static void cmd_load(app_state *a, char *args);
static void cmd_save(app_state *a, char *args);
static void cmd_saveas(app_state *a, char *args);
static void cmd_mode(app_state *a, char *args);
static void cmd_plot(app_state *a, char *args);
static void cmd_export(app_state *a, char *args);
static void cmd_reset(app_state *a, char *args);
static void cmd_help(app_state *a, char *args);
static void cmd_quit(app_state *a, char *args);
static void cmd_quit_force(app_state *a, char *args);

static const commands_entry commands_list[] = {
    { "set",    "set KEY=VALUE",   "e.g. :set soil.cohesion=12kPa (no unit: SI)" },
    { "load",   "load [NAME|PATH]", "load a preset, yours first (no name: the list)" },
    { "save",   "save",            "save to the preset file (asks for a name if none)" },
    { "saveas", "saveas NAME|PATH", "save as a new preset (your folder, or PATH)" },
    { "mode",   "mode [MODE]",     "brake, pivot, general, straight (none: next)" },
    { "plot",   "plot [KIND]",     "slip, sinkage, torque, top (none: next)" },
    { "export", "export FILE",     "write the plot as FILE.svg (.png needs gnuplot)" },
    { "reset",  "reset [KEY]",     "back to the preset's values (all, or one key)" },
    { "help",   "help",            "this help" },
    { "quit",   "quit",            "quit (asks when there are unsaved changes)" },
    { "quit!",  "quit!",           "quit without saving" },
};
static const commands_fn commands_fns[] = {
    cmd_set, cmd_load, cmd_save, cmd_saveas, cmd_mode, cmd_plot, cmd_export, cmd_reset,
    cmd_help, cmd_quit, cmd_quit_force,
};
#define COMMANDS_N (sizeof commands_list / sizeof commands_list[0])

const commands_entry *commands_table(size_t *count)
{
    *count = COMMANDS_N;
    return commands_list;
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s)) s++;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
    return s;
}

void commands_execute(app_state *a, const char *line)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", line);
    char *s = trim(buf);
    if (s[0] == ':') s = trim(s + 1);
    if (s[0] == '\0') return;
    char *args = s;
    while (*args && !isspace((unsigned char)*args)) args++;
    if (*args) *args++ = '\0';
    args = trim(args);
    /* unique prefixes work too (":q", ":w" as in vi are aliases) */
    if (strcmp(s, "q") == 0) s = (char *)"quit";
    else if (strcmp(s, "q!") == 0) s = (char *)"quit!";
    else if (strcmp(s, "w") == 0) s = (char *)"save";
    else if (strcmp(s, "e") == 0) s = (char *)"load";
    size_t match = COMMANDS_N, nmatch = 0;
    for (size_t i = 0; i < COMMANDS_N; i++) {
        if (strcmp(commands_list[i].name, s) == 0) { match = i; nmatch = 1; break; }
        if (strncmp(commands_list[i].name, s, strlen(s)) == 0) { match = i; nmatch++; }
    }
    if (nmatch != 1) {
        app_message(a, true, "%s command ':%s'; commands: set load save saveas mode plot export "
                    "reset help quit (Tab completes)", nmatch ? "ambiguous" : "unknown", s);
        return;
    }
    commands_fns[match](a, args);
}

static void cmd_set(app_state *a, char *args)
{
    char *eq = strchr(args, '=');
    if (eq == NULL) {
        app_message(a, true, ":set needs KEY=VALUE, e.g. :set soil.cohesion=12kPa");
        return;
    }
    *eq = '\0';
    char *key = trim(args), *value = trim(eq + 1);
    const tt_param *p = tt_param_find(key);
    if (p == NULL) {
        app_message(a, true, ":set: unknown parameter '%s' (Tab completes the keys)", key);
        return;
    }
    if (app_assign(a, p, value)) {
        char shown[96];
        tt_param_format(p, &a->cur, shown, sizeof shown);
        fields_select(&a->form, p);
        app_message(a, false, "%s = %s", p->key, shown);
    }
}

static void cmd_load(app_state *a, char *args)
{
    if (args[0] == '\0') { app_open_load_list(a); return; }
    app_request_load(a, args);
}

static void cmd_save(app_state *a, char *args)
{
    if (args[0] != '\0') { app_save_as(a, args); return; }
    app_save(a);
}

static void cmd_saveas(app_state *a, char *args)
{
    if (args[0] == '\0') {
        app_message(a, true, ":saveas needs a preset name or a path, e.g. :saveas my-field-run");
        return;
    }
    app_save_as(a, args);
}

static void cmd_mode(app_state *a, char *args)
{
    const tt_param *p = tt_param_find("turn.mode");
    if (p == NULL) return;
    if (args[0] == '\0') {
        int n = 0;
        while (p->choices[n]) n++;
        int next = ((int)tt_param_get(&a->cur, p) + 1) % n;
        args = (char *)p->choices[next];
    }
    if (app_assign(a, p, args)) app_message(a, false, "turning mode: %s", args);
}

static void cmd_plot(app_state *a, char *args)
{
    plot_view v;
    if (args[0] == '\0') v = (plot_view)(((int)a->view + 1) % PLOT_VIEW_COUNT);
    else if (!plot_view_parse(args, &v)) {
        app_message(a, true, ":plot '%s': unknown plot; allowed slip, sinkage, torque, top", args);
        return;
    }
    a->view = v;
    app_message(a, false, "plot: %s", plot_view_name(v));
}

static void cmd_export(app_state *a, char *args)
{
    if (args[0] == '\0') {
        app_message(a, true, ":export needs a file name ending in .svg or .png, e.g. :export fig8.svg");
        return;
    }
    if (a->view == PLOT_VIEW_TOPVIEW) {
        app_message(a, true, ":export: the top view cannot be exported; switch to slip, sinkage "
                    "or torque (p)");
        return;
    }
    if (!a->fig_ok) {
        app_message(a, true, ":export: no plot to export (%s)", a->result_error);
        return;
    }
    size_t n = strlen(args);
    bool png = n > 4 && strcmp(args + n - 4, ".png") == 0;
    char err[512] = "";
    tt_status st = png ? svg_write_png(args, &a->fig, err, sizeof err)
                       : svg_write_figure(args, &a->fig, err, sizeof err);
    if (st != TT_OK) app_message(a, true, ":export %s: %s", args, err[0] ? err : tt_strerror(st));
    else app_message(a, false, "exported the %s plot to %s", plot_view_name(a->view), args);
}

static void cmd_reset(app_state *a, char *args)
{
    if (args[0] == '\0') {
        a->cur = a->ref;
        app_recompute(a);
        app_message(a, false, "all values back to the preset '%s'", a->preset_name);
        return;
    }
    const tt_param *p = tt_param_find(args);
    if (p == NULL) { app_message(a, true, ":reset: unknown parameter '%s'", args); return; }
    app_set_value(a, p, tt_param_get(&a->ref, p));
}

static void cmd_help(app_state *a, char *args)
{
    (void)args;
    a->mode = APP_MODE_HELP;
    a->help_top = 0;
}

static void cmd_quit(app_state *a, char *args) { (void)args; app_request_quit(a); }
static void cmd_quit_force(app_state *a, char *args) { (void)args; a->quit = true; }

/* ---- completion ---------------------------------------------------------- */

static app_state *commands_app;
static const tt_param *commands_edit_param;
static const char *const *compl_words;   /* NULL-terminated candidate list */
static size_t compl_nwords;
#define COMPL_MAX 256
static const char *compl_buf[COMPL_MAX + 1];

void commands_set_app(app_state *a) { commands_app = a; }
void commands_set_edit_param(const tt_param *p) { commands_edit_param = p; }

static char *compl_generator(const char *text, int state)
{
    static size_t idx, len;
    if (state == 0) { idx = 0; len = strlen(text); }
    while (idx < compl_nwords) {
        const char *w = compl_words[idx++];
        if (strncmp(w, text, len) == 0) return strdup(w);
    }
    return NULL;
}

static char **compl_run(const char *text, const char *const *words, size_t n, int append)
{
    compl_words = words;
    compl_nwords = n;
    rl_completion_append_character = append;
    rl_attempted_completion_over = 1;     /* no file-name fallback */
    return rl_completion_matches(text, compl_generator);
}

static void compl_add(size_t *n, const char *w)
{
    if (*n < COMPL_MAX) compl_buf[(*n)++] = w;
    compl_buf[*n] = NULL;
}

char **commands_complete(const char *text, int start, int end)
{
    (void)end;
    /* which word is being completed: the command, or its argument */
    const char *line = rl_line_buffer;
    size_t i = 0;
    while (line[i] == ' ') i++;
    if ((int)i >= start) {
        size_t n = 0;
        for (size_t k = 0; k < COMMANDS_N; k++) compl_add(&n, commands_list[k].name);
        return compl_run(text, compl_buf, n, ' ');
    }
    char cmd[32];
    size_t c = 0;
    while (line[i] && line[i] != ' ' && c + 1 < sizeof cmd) cmd[c++] = line[i++];
    cmd[c] = '\0';
    size_t n = 0;
    if (strcmp(cmd, "set") == 0 || strcmp(cmd, "reset") == 0) {
        /* after "KEY=" complete the key's choice words, else keys */
        const char *eq = NULL;
        for (int k = start - 1; k >= 0 && line[k] != ' '; k--)
            if (line[k] == '=') { eq = line + k; break; }
        if (eq && strcmp(cmd, "set") == 0) {
            char key[64];
            const char *ks = eq;
            while (ks > line && ks[-1] != ' ') ks--;
            size_t kl = (size_t)(eq - ks) < sizeof key ? (size_t)(eq - ks) : sizeof key - 1;
            memcpy(key, ks, kl);
            key[kl] = '\0';
            const tt_param *p = tt_param_find(key);
            if (p && p->choices)
                for (size_t k = 0; p->choices[k]; k++) compl_add(&n, p->choices[k]);
            return compl_run(text, compl_buf, n, ' ');
        }
        size_t np = 0;
        const tt_param *t = tt_param_table(&np);
        for (size_t k = 0; k < np; k++) compl_add(&n, t[k].key);
        return compl_run(text, compl_buf, n, strcmp(cmd, "set") == 0 ? '=' : ' ');
    }
    if (strcmp(cmd, "mode") == 0) {
        const tt_param *p = tt_param_find("turn.mode");
        for (size_t k = 0; p && p->choices[k]; k++) compl_add(&n, p->choices[k]);
        return compl_run(text, compl_buf, n, ' ');
    }
    if (strcmp(cmd, "plot") == 0) {
        for (int v = 0; v < PLOT_VIEW_COUNT; v++) compl_add(&n, plot_view_name((plot_view)v));
        return compl_run(text, compl_buf, n, ' ');
    }
    if (strcmp(cmd, "load") == 0 && commands_app && strchr(text, '/') == NULL) {
        for (size_t k = 0; k < commands_app->npresets; k++)
            compl_add(&n, commands_app->presets[k].name);
        char **m = compl_run(text, compl_buf, n, ' ');
        if (m) return m;
    }
    /* save, saveas, export, load PATH: file names (readline's own completer) */
    rl_attempted_completion_over = 0;
    rl_completion_append_character = ' ';
    return NULL;
}

char **commands_complete_value(const char *text, int start, int end)
{
    (void)start; (void)end;
    size_t n = 0;
    const tt_param *p = commands_edit_param;
    if (p && p->choices)
        for (size_t k = 0; p->choices[k]; k++) compl_add(&n, p->choices[k]);
    return compl_run(text, compl_buf, n, '\0');
}
