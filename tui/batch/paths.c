/* paths.c — XDG folders, the shipped presets folder, preset listing. */
#include "paths.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "preset.h"

#ifndef TT_DATADIR
#define TT_DATADIR "/usr/local/share/trackturn"
#endif

static bool is_dir(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0 && S_ISDIR(sb.st_mode);
}

/* An XDG base folder: $var if absolute, else $HOME/fallback. */
static tt_status xdg_base(const char *var, const char *fallback, const char *tail, char *buf, size_t len)
{
    const char *v = getenv(var);
    int w;
    if (v && v[0] == '/') {
        w = snprintf(buf, len, "%s/trackturn%s", v, tail);
    } else {
        const char *home = getenv("HOME");
        if (!home || home[0] != '/')
            return TT_ERR_IO;
        w = snprintf(buf, len, "%s/%s/trackturn%s", home, fallback, tail);
    }
    return (w < 0 || (size_t)w >= len) ? TT_ERR_IO : TT_OK;
}

tt_status tt_paths_user_presets(char *buf, size_t len)
{
    return xdg_base("XDG_DATA_HOME", ".local/share", "/presets", buf, len);
}

tt_status tt_paths_history_file(char *buf, size_t len)
{
    return xdg_base("XDG_STATE_HOME", ".local/state", "/history", buf, len);
}

tt_status tt_paths_shipped_presets(char *buf, size_t len)
{
    char exe[TT_PATH_MAX];
    /* Prefer the tree the running binary came from: a build run from the
     * source tree must see its own presets, not an older installed set. */
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            char candidate[TT_PATH_MAX + 32];
            snprintf(candidate, sizeof candidate, "%s/../presets", exe);
            /* only a source tree: the binary sits in build/ (or build/tests/) */
            char marker[TT_PATH_MAX + 32];
            snprintf(marker, sizeof marker, "%s/../core/preset.h", exe);
            if (!is_dir(candidate) || access(marker, F_OK) != 0) {
                snprintf(candidate, sizeof candidate, "%s/../../presets", exe);
                snprintf(marker, sizeof marker, "%s/../../core/preset.h", exe);
            }
            if (!(is_dir(candidate) && access(marker, F_OK) == 0)) {
                /* an installed binary: PREFIX/bin/trackturn beside
                 * PREFIX/share/trackturn/presets, whatever PREFIX it was
                 * built for (so a relocated or DESTDIR-staged install works) */
                snprintf(candidate, sizeof candidate, "%s/../share/trackturn/presets", exe);
                snprintf(marker, sizeof marker, "%s", candidate);
            }
            if (is_dir(candidate) && access(marker, F_OK) == 0) {
                char *real = realpath(candidate, NULL);
                int w = snprintf(buf, len, "%s", real ? real : candidate);
                free(real);
                return (w < 0 || (size_t)w >= len) ? TT_ERR_IO : TT_OK;
            }
        }
    }
    if (is_dir(TT_DATADIR "/presets")) {
        int w = snprintf(buf, len, "%s", TT_DATADIR "/presets");
        return (w < 0 || (size_t)w >= len) ? TT_ERR_IO : TT_OK;
    }
    if (is_dir("presets")) {
        snprintf(buf, len, "presets");
        return TT_OK;
    }
    return TT_ERR_IO;
}

tt_status tt_paths_make_dirs(const char *dir, char *err, size_t errlen)
{
    char tmp[TT_PATH_MAX];
    int w = snprintf(tmp, sizeof tmp, "%s", dir);
    if (w < 0 || (size_t)w >= sizeof tmp) {
        snprintf(err, errlen, "folder name too long");
        return TT_ERR_IO;
    }
    for (char *p = tmp + 1;; p++) {
        bool end = *p == '\0';
        if (*p == '/' || end) {
            *p = '\0';
            if (mkdir(tmp, 0700) != 0 && errno != EEXIST) {
                snprintf(err, errlen, "cannot create folder '%s': %s", tmp, strerror(errno));
                return TT_ERR_IO;
            }
            if (end)
                break;
            *p = '/';
        }
    }
    if (!is_dir(dir)) {
        snprintf(err, errlen, "'%s' is not a folder", dir);
        return TT_ERR_IO;
    }
    return TT_OK;
}

tt_status tt_paths_resolve_preset(const char *ref, char *path, size_t len, char *err, size_t errlen)
{
    char user[TT_PATH_MAX], shipped[TT_PATH_MAX];
    bool have_user = tt_paths_user_presets(user, sizeof user) == TT_OK;
    bool have_shipped = tt_paths_shipped_presets(shipped, sizeof shipped) == TT_OK;
    return tt_preset_resolve(ref, have_user ? user : NULL, have_shipped ? shipped : NULL, path, len, err, errlen);
}

tt_status tt_paths_user_preset_target(const char *ref, char *path, size_t len, char *err, size_t errlen)
{
    if (!ref || !ref[0]) {
        snprintf(err, errlen, "empty preset name");
        return TT_ERR_IO;
    }
    if (tt_preset_is_path(ref)) {
        int w = snprintf(path, len, "%s", ref);
        return (w < 0 || (size_t)w >= len) ? TT_ERR_IO : TT_OK;
    }
    char user[TT_PATH_MAX];
    if (tt_paths_user_presets(user, sizeof user) != TT_OK) {
        snprintf(err, errlen, "no user preset folder: set HOME or XDG_DATA_HOME");
        return TT_ERR_IO;
    }
    tt_status st = tt_paths_make_dirs(user, err, errlen);
    if (st != TT_OK)
        return st;
    int w = snprintf(path, len, "%s/%s.ini", user, ref);
    if (w < 0 || (size_t)w >= len) {
        snprintf(err, errlen, "preset path too long");
        return TT_ERR_IO;
    }
    return TT_OK;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(((const tt_preset_entry *)a)->name, ((const tt_preset_entry *)b)->name);
}

/* Append dir's *.ini names (not already listed) to list; returns the new count. */
static size_t scan_dir(const char *dir, bool user, tt_preset_entry **list, size_t count, size_t *cap)
{
    DIR *d = opendir(dir);
    if (!d)
        return count;
    size_t first = count;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        if (n <= 4 || n - 4 >= sizeof(*list)[0].name || strcmp(e->d_name + n - 4, ".ini") != 0 ||
            e->d_name[0] == '.')
            continue;
        char name[256];
        memcpy(name, e->d_name, n - 4);
        name[n - 4] = '\0';
        bool seen = false;
        for (size_t i = 0; i < first && !seen; i++)
            seen = strcmp((*list)[i].name, name) == 0;
        if (seen)
            continue;
        if (count == *cap) {
            size_t ncap = *cap ? *cap * 2 : 32;
            tt_preset_entry *bigger = realloc(*list, ncap * sizeof **list);
            if (!bigger)
                break;
            *list = bigger;
            *cap = ncap;
        }
        snprintf((*list)[count].name, sizeof (*list)[count].name, "%s", name);
        (*list)[count].user = user;
        count++;
    }
    closedir(d);
    qsort(*list + first, count - first, sizeof **list, by_name);
    return count;
}

size_t tt_paths_list_presets(tt_preset_entry *out, size_t max)
{
    tt_preset_entry *list = NULL;
    size_t count = 0, cap = 0;
    char dir[TT_PATH_MAX];
    if (tt_paths_user_presets(dir, sizeof dir) == TT_OK)
        count = scan_dir(dir, true, &list, count, &cap);
    if (tt_paths_shipped_presets(dir, sizeof dir) == TT_OK)
        count = scan_dir(dir, false, &list, count, &cap);
    for (size_t i = 0; i < count && i < max && out; i++)
        out[i] = list[i];
    free(list);
    return count;
}
