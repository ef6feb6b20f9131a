/* uipresets.c — preset folders and history path (from tui/batch/paths.h), and
 * the preset list with full paths for the F3 dialog. */
#include "uipresets.h"

#include "paths.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>


/* a + b into buf; "" when it does not fit (a cut path would be wrong) */
static void join(char *buf, size_t len, const char *a, const char *b)
{
    size_t na = strlen(a), nb = strlen(b);
    if (na + nb + 1 > len) { if (len) buf[0] = '\0'; return; }
    memcpy(buf, a, na);
    memcpy(buf + na, b, nb + 1);
}

void uipresets_user_dir(char *buf, size_t len)
{
    if (tt_paths_user_presets(buf, len) != TT_OK && len) buf[0] = '\0';
}

void uipresets_shipped_dir(char *buf, size_t len)
{
    if (tt_paths_shipped_presets(buf, len) != TT_OK && len) buf[0] = '\0';
}

bool uipresets_history_path(char *buf, size_t len)
{
    char err[256];
    if (tt_paths_history_file(buf, len) != TT_OK) return false;
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s", buf);
    char *slash = strrchr(dir, '/');
    if (slash) *slash = '\0';
    return tt_paths_make_dirs(dir, err, sizeof err) == TT_OK;
}

bool uipresets_make_user_dir(char *err, size_t errlen)
{
    char dir[PATH_MAX];
    if (tt_paths_user_presets(dir, sizeof dir) != TT_OK) {
        snprintf(err, errlen, "no user preset folder (neither XDG_DATA_HOME nor HOME is set)");
        return false;
    }
    return tt_paths_make_dirs(dir, err, errlen) == TT_OK;
}

static int entry_cmp(const void *pa, const void *pb)
{
    const app_preset_entry *a = pa, *b = pb;
    if (a->shipped != b->shipped) return a->shipped ? 1 : -1;
    return strcmp(a->name, b->name);
}

static void scan_dir(app_state *a, const char *dir, bool shipped)
{
    DIR *d = dir[0] ? opendir(dir) : NULL;
    if (!d) return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL && a->npresets < APP_MAX_PRESETS) {
        size_t n = strlen(e->d_name);
        if (n <= 4 || strcmp(e->d_name + n - 4, ".ini") != 0 || e->d_name[0] == '.') continue;
        char name[128];
        snprintf(name, sizeof name, "%.*s", (int)(n - 4), e->d_name);
        bool shadowed = false;
        for (size_t i = 0; i < a->npresets; i++)
            if (strcmp(a->presets[i].name, name) == 0) shadowed = true;
        if (shadowed) continue;   /* a name resolves to the user's file first */
        app_preset_entry *p = &a->presets[a->npresets++];
        snprintf(p->name, sizeof p->name, "%s", name);
        char sub[PATH_MAX];
        join(sub, sizeof sub, "/", e->d_name);
        join(p->path, sizeof p->path, dir, sub);
        p->shipped = shipped;
    }
    closedir(d);
}

void uipresets_scan(app_state *a)
{
    char dir[PATH_MAX];
    a->npresets = 0;
    uipresets_user_dir(dir, sizeof dir);
    scan_dir(a, dir, false);
    uipresets_shipped_dir(dir, sizeof dir);
    scan_dir(a, dir, true);
    qsort(a->presets, a->npresets, sizeof a->presets[0], entry_cmp);
}
