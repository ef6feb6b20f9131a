/* paths.c — XDG folders, the shipped presets folder, the preset list (paths.h). */
#include "paths.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <pwd.h>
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

tt_status paths_user_presets(char *buf, size_t len)
{
    return xdg_base("XDG_DATA_HOME", ".local/share", "/presets", buf, len);
}

tt_status paths_state_file(const char *name, char *buf, size_t len)
{
    char tail[NAME_MAX + 2];
    if ((size_t)snprintf(tail, sizeof tail, "/%s", name) >= sizeof tail)
        return TT_ERR_IO;
    tt_status st = xdg_base("XDG_STATE_HOME", ".local/state", tail, buf, len);
    if (st != TT_OK)
        return st;
    char dir[PATH_MAX], err[256];
    snprintf(dir, sizeof dir, "%s", buf);
    char *slash = strrchr(dir, '/');
    if (slash)
        *slash = '\0';
    return paths_make_dirs(dir, err, sizeof err);
}

tt_status paths_shipped_presets(char *buf, size_t len)
{
    char exe[PATH_MAX];
    /* Prefer the tree the running binary came from: a build run from the
     * source tree must see its own presets, not an older installed set. */
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            char candidate[PATH_MAX + 32];
            snprintf(candidate, sizeof candidate, "%s/../presets", exe);
            /* only a source tree: the binary sits in build/ (or build/tests/) */
            char marker[PATH_MAX + 32];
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

tt_status paths_expand_user(const char *name, char *out, size_t len, char *err, size_t errlen)
{
    if (name[0] != '~') {
        if (strlen(name) >= len) {
            tt_errorf(err, errlen, "'%.200s...': the name is longer than %zu bytes", name, len - 1);
            return TT_ERR_INVALID;
        }
        snprintf(out, len, "%s", name);
        return TT_OK;
    }
    const char *slash = strchr(name, '/');
    size_t ulen = slash ? (size_t)(slash - name - 1) : strlen(name) - 1;
    const char *rest = slash ? slash : "";
    const char *home = NULL;
    if (ulen == 0) {
        home = getenv("HOME");
        if (!home || !*home) {
            const struct passwd *pw = getpwuid(getuid());
            home = pw ? pw->pw_dir : NULL;
        }
        if (!home || !*home) {
            tt_errorf(err, errlen, "'%s': no home folder to expand ~ to (HOME is not set)", name);
            return TT_ERR_INVALID;
        }
    } else {
        char user[256];
        if (ulen >= sizeof user) {
            tt_errorf(err, errlen, "'%.80s...': no such user", name);
            return TT_ERR_INVALID;
        }
        memcpy(user, name + 1, ulen);
        user[ulen] = '\0';
        const struct passwd *pw = getpwnam(user);
        if (!pw || !pw->pw_dir || !*pw->pw_dir) {
            tt_errorf(err, errlen, "'%s': there is no user '%s' to expand ~%s to", name, user, user);
            return TT_ERR_INVALID;
        }
        home = pw->pw_dir;
    }
    if (strlen(home) + strlen(rest) >= len) {
        tt_errorf(err, errlen, "'%s': the expanded name is longer than %zu bytes", name, len - 1);
        return TT_ERR_INVALID;
    }
    snprintf(out, len, "%s%s", home, rest);
    return TT_OK;
}

tt_status paths_make_dirs(const char *dir, char *err, size_t errlen)
{
    char tmp[PATH_MAX];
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

tt_status paths_resolve_preset(const char *ref, char *path, size_t len, char *err, size_t errlen)
{
    char user[PATH_MAX], shipped[PATH_MAX];
    bool have_user = paths_user_presets(user, sizeof user) == TT_OK;
    bool have_shipped = paths_shipped_presets(shipped, sizeof shipped) == TT_OK;
    return tt_preset_resolve(ref, have_user ? user : NULL, have_shipped ? shipped : NULL, path, len, err, errlen);
}

bool paths_preset_shadows(const char *ref)
{
    char user[PATH_MAX], shipped[PATH_MAX];
    return paths_user_presets(user, sizeof user) == TT_OK && paths_shipped_presets(shipped, sizeof shipped) == TT_OK &&
           tt_preset_shadows(ref, user, shipped);
}

tt_status paths_make_user_presets(char *dir, size_t len, char *err, size_t errlen)
{
    if (paths_user_presets(dir, len) != TT_OK) {
        snprintf(err, errlen, "no user preset folder (neither XDG_DATA_HOME nor HOME is set)");
        return TT_ERR_IO;
    }
    return paths_make_dirs(dir, err, errlen);
}

/* ---- the preset list ---------------------------------------------------------- */

/* a + b into buf; "" when it does not fit (a cut path would be wrong) */
static void join(char *buf, size_t len, const char *a, const char *b)
{
    size_t na = strlen(a), nb = strlen(b);
    if (na + nb + 1 > len) { if (len) buf[0] = '\0'; return; }
    memcpy(buf, a, na);
    memcpy(buf + na, b, nb + 1);
}

/* The name without its shipped: spelling, for sorting. */
static const char *bare_name(const char *name)
{
    const size_t n = sizeof TT_PRESET_SHIPPED_PREFIX - 1;
    return strncmp(name, TT_PRESET_SHIPPED_PREFIX, n) == 0 ? name + n : name;
}

static int entry_cmp(const void *pa, const void *pb)
{
    const paths_preset *a = pa, *b = pb;
    if (a->shipped != b->shipped) return a->shipped ? 1 : -1;
    return strcmp(bare_name(a->name), bare_name(b->name));
}

/* Append dir's *.ini files that are regular files (a link to one
 * followed). A shipped one that a user preset of the same
 * name shadows is listed under its own spelling, shipped:NAME, and the
 * user's entry is marked as shadowing it. */
static size_t scan_dir(const char *dir, bool shipped, paths_preset *out, size_t n, size_t max)
{
    DIR *d = opendir(dir);
    if (!d) return n;
    struct dirent *e;
    while ((e = readdir(d)) != NULL && n < max) {
        size_t len = strlen(e->d_name);
        if (len <= 4 || strcmp(e->d_name + len - 4, ".ini") != 0 || e->d_name[0] == '.') continue;
        char sub[PATH_MAX], full[PATH_MAX];
        join(sub, sizeof sub, "/", e->d_name);
        join(full, sizeof full, dir, sub);
        struct stat st;   /* a folder, a FIFO, a dangling link: not a preset that loads */
        if (stat(full, &st) != 0 || !S_ISREG(st.st_mode)) continue;
        char name[TT_PRESET_NAME_MAX];
        snprintf(name, sizeof name, "%.*s", (int)(len - 4), e->d_name);
        bool shadowed = false;
        for (size_t i = 0; i < n; i++)
            if (!out[i].shipped && strcmp(out[i].name, name) == 0) {
                shadowed = true;   /* a bare name resolves to the user's file first */
                out[i].shadows = true;
            }
        paths_preset *p = &out[n++];
        memset(p, 0, sizeof *p);
        const char *prefix = shadowed ? TT_PRESET_SHIPPED_PREFIX : "";
        if (strlen(prefix) + strlen(name) >= sizeof p->name) { n--; continue; }   /* too long to name */
        memcpy(p->name, prefix, strlen(prefix));
        memcpy(p->name + strlen(prefix), name, strlen(name) + 1);
        memcpy(p->path, full, sizeof p->path);
        p->shipped = shipped;
    }
    closedir(d);
    return n;
}

size_t paths_list_presets(paths_preset *out, size_t max)
{
    char dir[PATH_MAX];
    size_t n = 0;
    if (paths_user_presets(dir, sizeof dir) == TT_OK)
        n = scan_dir(dir, false, out, n, max);
    if (paths_shipped_presets(dir, sizeof dir) == TT_OK)
        n = scan_dir(dir, true, out, n, max);
    qsort(out, n, sizeof out[0], entry_cmp);
    return n;
}
