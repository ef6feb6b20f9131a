/* testlocale.h — a decimal-comma locale (de_DE.UTF-8) for the tests that
 * check numbers do not follow the locale. A machine that has none installed
 * gets one built with localedef(1) into TT_TEST_LOCPATH (a folder of the
 * build tree, named by the Makefile) and found through LOCPATH, which needs
 * no root; glibc reads LOCPATH on every setlocale(3). The locale is built
 * in a fresh folder and renamed into place, so tests running at the same
 * time never see half of one. Only the test files that use it include it. */
#ifndef TT_TESTLOCALE_H
#define TT_TESTLOCALE_H

#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#ifndef TT_TEST_LOCPATH
#error "TT_TEST_LOCPATH: the Makefile names the folder for a locale the tests build"
#endif

#define TT_TEST_LOCALE "de_DE.UTF-8"

/* Sets CATEGORY to de_DE.UTF-8 and returns its name, or NULL (with the
 * reason printed) when it is neither installed nor buildable. */
static const char *test_comma_locale(int category)
{
    if (setlocale(category, TT_TEST_LOCALE))
        return TT_TEST_LOCALE;
    /* glibc remembers a locale it did not find for the rest of the process:
     * build first, then point LOCPATH at it */
    const char *dir = TT_TEST_LOCPATH;
    struct stat sb;
    if (stat(TT_TEST_LOCPATH "/" TT_TEST_LOCALE "/LC_NUMERIC", &sb) == 0)
        goto built;
    if (mkdir(dir, 0755) != 0 && errno != EEXIST) {
        fprintf(stderr, "testlocale: cannot create %s\n", dir);
        return NULL;
    }
    char work[PATH_MAX], cmd[4 * PATH_MAX + 256];
    if (snprintf(work, sizeof work, "%s/.new.XXXXXX", dir) >= (int)sizeof work || !mkdtemp(work))
        return NULL;
    /* localedef says why when it fails; the names hold no quote */
    if (snprintf(cmd, sizeof cmd,
             "localedef -i de_DE -f UTF-8 '%s/" TT_TEST_LOCALE "' && "
             "{ mv -T '%s/" TT_TEST_LOCALE "' '%s/" TT_TEST_LOCALE "' 2>/dev/null || true; }; "
             "st=$?; rm -rf '%s'; exit $st", work, work, dir, work) >= (int)sizeof cmd)
        return NULL;
    const int st = system(cmd);
    if (st != 0) {
        fprintf(stderr, "testlocale: building " TT_TEST_LOCALE " in %s failed (status %d)\n", dir, st);
        return NULL;
    }
built:
    if (setenv("LOCPATH", dir, 1) != 0)
        return NULL;
    return setlocale(category, TT_TEST_LOCALE) ? TT_TEST_LOCALE : NULL;
}

#endif
