/* test_outfile.c — the one file writer keeps its promises (outfile.h):
 * complete or not at all, symlinks followed, hard links / mode / owner
 * kept, devices and FIFOs written into (never replaced), a FIFO nobody
 * reads refused at once, directories refused, full-length names, someone
 * else's newer edit never overwritten, no temporary left behind. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "outfile.h"

static char dir[64];

static void rm_tree(const char *d)
{
    DIR *dp = opendir(d);
    if (!dp)
        return;
    struct dirent *e;
    char p[600];
    while ((e = readdir(dp)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        snprintf(p, sizeof p, "%s/%s", d, e->d_name);
        struct stat sb;
        if (lstat(p, &sb) == 0 && S_ISDIR(sb.st_mode))
            rm_tree(p);
        else
            unlink(p);
    }
    closedir(dp);
    rmdir(d);
}

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/tt-outfile-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    rm_tree(dir);
    return 0;
}

static void at(char *buf, size_t len, const char *name)
{
    snprintf(buf, len, "%s/%s", dir, name);
}

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static char *get(const char *path)
{
    static char buf[4096];
    FILE *f = fopen(path, "r");
    if (!f)
        return NULL;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

/* No ".trackturn-*" temporary anywhere in the test folder. */
static void no_temporaries(void)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (strncmp(e->d_name, ".trackturn-", 11) == 0)
            fail_msg("temporary left behind: %s", e->d_name);
    closedir(d);
}

static tt_status write_text(const char *path, const char *text, const tt_file_stamp *expect, char *err, size_t len)
{
    return tt_outfile_write(path, text, strlen(text), expect, err, len);
}

static void test_new_file_and_replace_keep_mode(void **state)
{
    (void)state;
    char p[300], err[600];
    at(p, sizeof p, "a.csv");
    assert_int_equal(write_text(p, "one\n", NULL, err, sizeof err), TT_OK);
    assert_string_equal(get(p), "one\n");
    assert_int_equal(chmod(p, 0640), 0);
    assert_int_equal(write_text(p, "two\n", NULL, err, sizeof err), TT_OK);
    assert_string_equal(get(p), "two\n");
    struct stat sb;
    assert_int_equal(stat(p, &sb), 0);
    assert_int_equal(sb.st_mode & 07777, 0640);
    no_temporaries();
}

static void test_symlink_followed_link_kept(void **state)
{
    (void)state;
    char target[300], link[300], dangling[300], new_target[300], err[600];
    at(target, sizeof target, "target.csv");
    at(link, sizeof link, "link.csv");
    put(target, "old\n");
    assert_int_equal(symlink("target.csv", link), 0);   /* relative, as people make them */
    assert_int_equal(write_text(link, "new\n", NULL, err, sizeof err), TT_OK);
    struct stat sb;
    assert_int_equal(lstat(link, &sb), 0);
    assert_true(S_ISLNK(sb.st_mode));
    assert_string_equal(get(target), "new\n");
    /* a dangling link names the file to create */
    at(dangling, sizeof dangling, "dangling.csv");
    at(new_target, sizeof new_target, "made-by-link.csv");
    assert_int_equal(symlink(new_target, dangling), 0);
    assert_int_equal(write_text(dangling, "made\n", NULL, err, sizeof err), TT_OK);
    assert_int_equal(lstat(dangling, &sb), 0);
    assert_true(S_ISLNK(sb.st_mode));
    assert_string_equal(get(new_target), "made\n");
    no_temporaries();
}

static void test_hard_links_kept(void **state)
{
    (void)state;
    char a[300], b[300], err[600];
    at(a, sizeof a, "h1.ini");
    at(b, sizeof b, "h2.ini");
    put(a, "a fairly long old content that is longer than the new one\n");
    assert_int_equal(link(a, b), 0);
    assert_int_equal(write_text(a, "short\n", NULL, err, sizeof err), TT_OK);
    assert_string_equal(get(b), "short\n");        /* the other name sees it: the link stands */
    struct stat sa, sb;
    assert_int_equal(stat(a, &sa), 0);
    assert_int_equal(stat(b, &sb), 0);
    assert_true(sa.st_ino == sb.st_ino && sa.st_nlink == 2 && sa.st_size == 6);
    no_temporaries();
}

static void test_owner_kept_by_root(void **state)
{
    (void)state;
    if (geteuid() != 0)
        skip();
    char p[300], err[600];
    at(p, sizeof p, "owned.ini");
    put(p, "x\n");
    assert_int_equal(chown(p, 1, 1), 0);
    assert_int_equal(write_text(p, "y\n", NULL, err, sizeof err), TT_OK);
    struct stat sb;
    assert_int_equal(stat(p, &sb), 0);
    assert_true(sb.st_uid == 1 && sb.st_gid == 1);
    assert_string_equal(get(p), "y\n");
}

static void test_devices_and_fifos(void **state)
{
    (void)state;
    char err[600], fifo[300], want[700];
    /* /dev/null stays the device */
    assert_int_equal(write_text("/dev/null", "gone\n", NULL, err, sizeof err), TT_OK);
    struct stat sb;
    assert_int_equal(stat("/dev/null", &sb), 0);
    assert_true(S_ISCHR(sb.st_mode));
    /* a FIFO nobody reads: refused at once, not a hang */
    at(fifo, sizeof fifo, "pipe");
    assert_int_equal(mkfifo(fifo, 0600), 0);
    alarm(5);
    assert_int_equal(write_text(fifo, "x\n", NULL, err, sizeof err), TT_ERR_IO);
    alarm(0);
    snprintf(want, sizeof want, "cannot write %s: it is a FIFO that no process is reading", fifo);
    assert_string_equal(err, want);
    /* a FIFO someone reads gets the bytes, and stays a FIFO */
    int fds[2];
    assert_int_equal(pipe(fds), 0);
    pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        int fd = open(fifo, O_RDONLY);
        char buf[64];
        ssize_t n = fd >= 0 ? read(fd, buf, sizeof buf) : -1;
        if (n > 0 && write(fds[1], buf, (size_t)n) != n)
            _exit(2);
        _exit(n > 0 ? 0 : 1);
    }
    close(fds[1]);
    tt_status st = TT_ERR_IO;
    for (int tries = 0; tries < 200 && st != TT_OK; tries++) {   /* until the reader has opened it */
        st = write_text(fifo, "through\n", NULL, err, sizeof err);
        if (st != TT_OK)
            usleep(10000);
    }
    assert_int_equal(st, TT_OK);
    char got[64] = "";
    ssize_t n = read(fds[0], got, sizeof got - 1);
    assert_true(n > 0);
    got[n] = '\0';
    assert_string_equal(got, "through\n");
    int ws;
    waitpid(pid, &ws, 0);
    close(fds[0]);
    assert_int_equal(lstat(fifo, &sb), 0);
    assert_true(S_ISFIFO(sb.st_mode));
    /* /dev/fd/N of a pipe, as `-o /dev/stdout | cat` gives: a link to
     * "pipe:[N]" that only the kernel can follow; written like a shell's '>' */
    int p2[2];
    assert_int_equal(pipe(p2), 0);
    char devfd[64];
    snprintf(devfd, sizeof devfd, "/dev/fd/%d", p2[1]);
    assert_int_equal(write_text(devfd, "piped\n", NULL, err, sizeof err), TT_OK);
    close(p2[1]);
    n = read(p2[0], got, sizeof got - 1);
    assert_true(n > 0);
    got[n] = '\0';
    assert_string_equal(got, "piped\n");
    close(p2[0]);
    no_temporaries();
}

static void test_directory_refused(void **state)
{
    (void)state;
    char err[600], want[700];
    assert_int_equal(write_text(dir, "x", NULL, err, sizeof err), TT_ERR_IO);
    snprintf(want, sizeof want, "cannot write %s: it is a directory", dir);
    assert_string_equal(err, want);
}

static void test_full_length_name(void **state)
{
    (void)state;
    char name[256], p[600], err[600];
    memset(name, 'n', 251);
    memcpy(name + 251, ".csv", 5);           /* 255 bytes: NAME_MAX */
    snprintf(p, sizeof p, "%s/%s", dir, name);
    assert_int_equal(write_text(p, "long\n", NULL, err, sizeof err), TT_OK);
    assert_string_equal(get(p), "long\n");
    assert_int_equal(write_text(p, "again\n", NULL, err, sizeof err), TT_OK);
    assert_string_equal(get(p), "again\n");
    no_temporaries();
}

static void test_newer_edit_not_overwritten(void **state)
{
    (void)state;
    char p[300], err[600], want[800];
    at(p, sizeof p, "shared.ini");
    put(p, "mine\n");
    tt_file_stamp loaded;
    tt_file_stamp_of(p, &loaded);
    assert_true(loaded.exists);
    /* the same version: written */
    assert_int_equal(write_text(p, "saved\n", &loaded, err, sizeof err), TT_OK);
    tt_file_stamp_of(p, &loaded);
    /* someone else edits it (same size, so only the time tells) */
    usleep(20000);
    put(p, "their\n");
    assert_int_equal(write_text(p, "stale\n", &loaded, err, sizeof err), TT_ERR_CONFLICT);
    snprintf(want, sizeof want, "not written: %s changed on disk since it was read; nothing was changed", p);
    assert_string_equal(err, want);
    assert_string_equal(get(p), "their\n");
    /* "only if there is none yet" */
    char fresh[300];
    at(fresh, sizeof fresh, "fresh.ini");
    tt_file_stamp none;
    tt_file_stamp_of(fresh, &none);
    assert_false(none.exists);
    put(fresh, "appeared\n");
    assert_int_equal(write_text(fresh, "mine\n", &none, err, sizeof err), TT_ERR_CONFLICT);
    assert_string_equal(get(fresh), "appeared\n");
    no_temporaries();
}

static void test_failure_leaves_old_file_and_no_temporary(void **state)
{
    (void)state;
    char p[300], err[600], want[800];
    at(p, sizeof p, "full.csv");
    put(p, "old\n");
    /* a full disk, as a file size limit */
    struct rlimit old_limit, small = { 64, 64 };
    getrlimit(RLIMIT_FSIZE, &old_limit);
    small.rlim_max = old_limit.rlim_max;
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
    char big[200];
    memset(big, 'x', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    tt_status st = write_text(p, big, NULL, err, sizeof err);
    setrlimit(RLIMIT_FSIZE, &old_limit);
    signal(SIGXFSZ, old_handler);
    assert_int_equal(st, TT_ERR_IO);
    snprintf(want, sizeof want, "cannot write %s (could not write it): File too large; the old file is unchanged", p);
    assert_string_equal(err, want);
    assert_string_equal(get(p), "old\n");
    no_temporaries();
}

static void test_pending_temporary_removed_for_a_signal(void **state)
{
    (void)state;
    char p[300], err[600];
    at(p, sizeof p, "interrupted.csv");
    tt_outfile of;
    assert_int_equal(tt_outfile_open(&of, p, NULL, err, sizeof err), TT_OK);
    fputs("half", of.fp);
    fflush(of.fp);
    assert_int_equal(access(of.temp, F_OK), 0);
    tt_outfile_remove_temporaries();        /* what a handler calls */
    assert_int_equal(access(of.temp, F_OK), -1);
    tt_outfile_abort(&of);
    assert_int_equal(access(p, F_OK), -1);  /* nothing was written */
    no_temporaries();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_new_file_and_replace_keep_mode),
        cmocka_unit_test(test_symlink_followed_link_kept),
        cmocka_unit_test(test_hard_links_kept),
        cmocka_unit_test(test_owner_kept_by_root),
        cmocka_unit_test(test_devices_and_fifos),
        cmocka_unit_test(test_directory_refused),
        cmocka_unit_test(test_full_length_name),
        cmocka_unit_test(test_newer_edit_not_overwritten),
        cmocka_unit_test(test_failure_leaves_old_file_and_no_temporary),
        cmocka_unit_test(test_pending_temporary_removed_for_a_signal),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
