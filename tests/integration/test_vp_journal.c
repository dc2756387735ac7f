/* test_vp_journal: the daemon's journal (apps/vp_daemon/vp_journal.c) on its own, CMocka.
 * CRC-32 against published check values; a journal of records scanned whole, truncated at every byte,
 * with every single bit flipped, with a corrupt record in the middle, records out of order, a
 * zero-filled tail; the file functions (open, append, replace) in a temporary directory; the order
 * of a replace's writes, fsyncs and rename, and a replace whose fsync fails (fsync and rename are
 * wrapped: -Wl,--wrap=fsync,--wrap=rename, tests/integration/CMakeLists.txt). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "vp_journal.h"

/* ---- helpers --------------------------------------------------------------------------------- */

#define N_REC 7

typedef struct {
    uint8_t buf[4096];
    size_t len;
    size_t off[N_REC + 1]; /* record i starts at off[i]; off[N_REC] = len */
    uint8_t type[N_REC];
    uint32_t plen[N_REC];
    uint8_t payload[N_REC][64];
} jfile_t;

/* a journal of N_REC records, seq 5.., payloads of 0..60 bytes of a fixed pattern (never all zero) */
static void make_journal(jfile_t *j)
{
    memset(j, 0, sizeof *j);
    memcpy(j->buf, VP_JOURNAL_MAGIC, VP_JOURNAL_MAGIC_LEN);
    j->len = VP_JOURNAL_MAGIC_LEN;
    for (int i = 0; i < N_REC; i++) {
        j->type[i] = (uint8_t)(1 + i % VP_JREC_LAST);
        j->plen[i] = (uint32_t)(i * 10);
        for (uint32_t k = 0; k < j->plen[i]; k++) {
            j->payload[i][k] = (uint8_t)(17u * k + 31u * (unsigned)i + 1u);
        }
        j->off[i] = j->len;
        vp_journal_encode(j->buf + j->len, j->type[i], 5u + (uint32_t)i, j->payload[i], j->plen[i]);
        j->len += VP_JOURNAL_HEAD + j->plen[i] + VP_JOURNAL_TAIL;
    }
    j->off[N_REC] = j->len;
}

typedef struct {
    const jfile_t *j;
    int seen;
    int stop_after; /* 0: never */
    bool mismatch;
} visit_t;

static bool visit(void *user, uint8_t type, uint32_t seq, const uint8_t *payload, uint32_t len)
{
    visit_t *v = user;
    int i = v->seen;
    if (i >= N_REC || type != v->j->type[i] || seq != 5u + (uint32_t)i || len != v->j->plen[i] ||
        (len > 0 && memcmp(payload, v->j->payload[i], len) != 0)) {
        v->mismatch = true;
    }
    v->seen++;
    return v->stop_after == 0 || v->seen < v->stop_after;
}

/* records wholly inside the first n bytes */
static int whole_records(const jfile_t *j, size_t n)
{
    int k = 0;
    while (k < N_REC && j->off[k + 1] <= n) {
        k++;
    }
    return k;
}

/* ---- CRC-32 ---------------------------------------------------------------------------------- */

static void test_crc32_vectors(void **state)
{
    static const char fox[] = "The quick brown fox jumps over the lazy dog";
    uint8_t zeros[32];
    (void)state;
    memset(zeros, 0, sizeof zeros);
    assert_int_equal(vp_crc32("", 0), 0x00000000u);
    assert_int_equal(vp_crc32("a", 1), 0xE8B7BE43u);
    assert_int_equal(vp_crc32("123456789", 9), 0xCBF43926u);
    assert_int_equal(vp_crc32(fox, strlen(fox)), 0x414FA339u);
    assert_int_equal(vp_crc32(zeros, 32), 0x190A55ADu);
    /* incremental == whole */
    assert_int_equal(vp_crc32_update(vp_crc32("1234", 4), "56789", 5), 0xCBF43926u);
}

/* ---- scanning -------------------------------------------------------------------------------- */

static void test_scan_whole(void **state)
{
    jfile_t j;
    vp_jscan_t sc;
    visit_t v = {&j, 0, 0, false};
    (void)state;
    make_journal(&j);
    assert_int_equal(vp_journal_scan(j.buf, j.len, visit, &v, &sc), VP_JSCAN_OK);
    assert_int_equal(v.seen, N_REC);
    assert_false(v.mismatch);
    assert_int_equal(sc.records, N_REC);
    assert_int_equal(sc.valid_end, j.len);
    assert_int_equal(sc.first_seq, 5);
    assert_int_equal(sc.last_seq, 5 + N_REC - 1);
    /* empty and header-only */
    assert_int_equal(vp_journal_scan(j.buf, 0, visit, &v, &sc), VP_JSCAN_EMPTY);
    assert_int_equal(vp_journal_scan(j.buf, VP_JOURNAL_MAGIC_LEN, NULL, NULL, &sc), VP_JSCAN_OK);
    assert_int_equal(sc.records, 0);
}

static void test_scan_truncated_at_every_byte(void **state)
{
    jfile_t j;
    (void)state;
    make_journal(&j);
    for (size_t n = 0; n <= j.len; n++) {
        vp_jscan_t sc;
        visit_t v = {&j, 0, 0, false};
        vp_jscan_status_t st = vp_journal_scan(j.buf, n, visit, &v, &sc);
        int want = whole_records(&j, n);
        assert_false(v.mismatch);
        assert_int_equal(v.seen, want);
        assert_int_equal(sc.records, (uint64_t)want);
        if (n < VP_JOURNAL_MAGIC_LEN) {
            assert_int_equal(st, VP_JSCAN_EMPTY);
            assert_int_equal(sc.valid_end, 0);
        } else if (n == j.off[want]) {
            assert_int_equal(st, VP_JSCAN_OK); /* cut at a record boundary: nothing torn */
            assert_int_equal(sc.valid_end, n);
        } else {
            assert_int_equal(st, VP_JSCAN_TORN); /* a cut is never called corruption */
            assert_int_equal(sc.valid_end, j.off[want]);
            assert_int_equal(sc.bad_offset, j.off[want]);
            assert_non_null(strstr(sc.msg, "torn tail at offset"));
        }
    }
}

static void test_scan_every_bit_flip(void **state)
{
    jfile_t j;
    (void)state;
    make_journal(&j);
    for (size_t byte = 0; byte < j.len; byte++) {
        for (int bit = 0; bit < 8; bit++) {
            vp_jscan_t sc;
            visit_t v = {&j, 0, 0, false};
            int rec = byte < VP_JOURNAL_MAGIC_LEN ? -1 : whole_records(&j, byte); /* the record hit */
            vp_jscan_status_t st;
            j.buf[byte] ^= (uint8_t)(1u << bit);
            st = vp_journal_scan(j.buf, j.len, visit, &v, &sc);
            j.buf[byte] ^= (uint8_t)(1u << bit);
            assert_false(v.mismatch); /* nothing damaged is ever handed out */
            if (rec < 0) {
                assert_int_equal(st, VP_JSCAN_BADHEAD);
                assert_int_equal(v.seen, 0);
                continue;
            }
            assert_int_equal(v.seen, rec); /* exactly the records before the damaged one */
            assert_true(st == VP_JSCAN_TORN || st == VP_JSCAN_CORRUPT);
            assert_int_equal(sc.bad_offset, j.off[rec]);
            assert_int_equal(sc.valid_end, j.off[rec]);
            if (st == VP_JSCAN_CORRUPT) {
                assert_true(rec < N_REC - 1 || byte < j.off[rec] + VP_JOURNAL_HEAD); /* last record: only its header */
            }
        }
    }
}

static void test_scan_corrupt_middle(void **state)
{
    jfile_t j;
    vp_jscan_t sc;
    visit_t v = {&j, 0, 0, false};
    (void)state;
    make_journal(&j);
    j.buf[j.off[3] + VP_JOURNAL_HEAD + 2] ^= 0xFF; /* payload of record 3 */
    assert_int_equal(vp_journal_scan(j.buf, j.len, visit, &v, &sc), VP_JSCAN_CORRUPT);
    assert_int_equal(v.seen, 3);
    assert_int_equal(sc.bad_offset, j.off[3]);
    assert_non_null(strstr(sc.msg, "corrupt record at offset"));
    assert_non_null(strstr(sc.msg, "CRC mismatch"));
}

static void test_scan_out_of_order_and_zero_tail(void **state)
{
    jfile_t j, k;
    vp_jscan_t sc;
    size_t r2;
    (void)state;
    make_journal(&j);
    /* record 2 replaced by a valid record with seq 99: out of order */
    k = j;
    r2 = j.off[2];
    vp_journal_encode(k.buf + r2, j.type[2], 99u, j.payload[2], j.plen[2]);
    assert_int_equal(vp_journal_scan(k.buf, k.len, NULL, NULL, &sc), VP_JSCAN_CORRUPT);
    assert_int_equal(sc.records, 2);
    assert_non_null(strstr(sc.msg, "out of order"));
    /* unknown type, huge length */
    k = j;
    vp_journal_encode(k.buf + r2, 0, 7u, j.payload[2], j.plen[2]);
    assert_int_equal(vp_journal_scan(k.buf, k.len, NULL, NULL, &sc), VP_JSCAN_CORRUPT);
    assert_int_equal(sc.records, 2);
    k = j;
    k.buf[r2 + 3] = 0x7F;
    assert_int_equal(vp_journal_scan(k.buf, k.len, NULL, NULL, &sc), VP_JSCAN_CORRUPT);
    assert_int_equal(sc.records, 2);
    /* a zero-filled tail (a file extended by a crash, never written) is torn, not corrupt */
    k = j;
    memset(k.buf + k.len, 0, 100);
    assert_int_equal(vp_journal_scan(k.buf, k.len + 100, NULL, NULL, &sc), VP_JSCAN_TORN);
    assert_int_equal(sc.records, N_REC);
    assert_int_equal(sc.valid_end, j.len);
}

static void test_scan_reader_stops(void **state)
{
    jfile_t j;
    vp_jscan_t sc;
    visit_t v = {&j, 0, 4, false};
    (void)state;
    make_journal(&j);
    assert_int_equal(vp_journal_scan(j.buf, j.len, visit, &v, &sc), VP_JSCAN_STOPPED);
    assert_int_equal(v.seen, 4);
    assert_int_equal(sc.records, 4);
}

/* ---- files ----------------------------------------------------------------------------------- */

static void test_files(void **state)
{
    char dir[] = "/tmp/vp_journal_testXXXXXX", path[256], err[256];
    vp_journal_t jn;
    uint8_t *buf;
    size_t len;
    vp_jscan_t sc;
    FILE *f;
    vp_jrec_t snap;
    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/journal", dir);
    /* a new journal, 3 records, batch 2 */
    assert_int_equal(vp_journal_read_file(path, &buf, &len, err, sizeof err), 0);
    assert_null(buf);
    assert_int_equal(vp_journal_open(&jn, path, 0, 1, 2, err, sizeof err), 0);
    assert_int_equal(vp_journal_append(&jn, VP_JREC_MAP, "map", 3, err, sizeof err), 0);
    assert_int_equal(jn.unsynced, 1);
    assert_int_equal(vp_journal_append(&jn, VP_JREC_DETECTION, "det", 3, err, sizeof err), 0);
    assert_int_equal(jn.unsynced, 0);
    assert_int_equal(vp_journal_append(&jn, VP_JREC_FORGET, "fg", 2, err, sizeof err), 0);
    assert_int_not_equal(vp_journal_append(&jn, 0, "x", 1, err, sizeof err), 0); /* bad type refused */
    vp_journal_close(&jn);
    assert_int_equal(vp_journal_read_file(path, &buf, &len, err, sizeof err), 0);
    assert_int_equal(vp_journal_scan(buf, len, NULL, NULL, &sc), VP_JSCAN_OK);
    assert_int_equal(sc.records, 3);
    assert_int_equal(sc.last_seq, 3);
    free(buf);
    /* a torn tail: open() cuts it off at valid_end, appending goes on after the valid records */
    f = fopen(path, "ab");
    assert_non_null(f);
    fwrite("\x20\x00\x00\x00\x02", 1, 5, f);
    fclose(f);
    assert_int_equal(vp_journal_read_file(path, &buf, &len, err, sizeof err), 0);
    assert_int_equal(vp_journal_scan(buf, len, NULL, NULL, &sc), VP_JSCAN_TORN);
    free(buf);
    assert_int_equal(vp_journal_open(&jn, path, sc.valid_end, sc.last_seq + 1u, 1, err, sizeof err), 0);
    assert_int_equal(vp_journal_append(&jn, VP_JREC_MOVE, "mv", 2, err, sizeof err), 0);
    /* a snapshot: the file is replaced, seq goes on, appending goes on in the new file */
    snap.type = VP_JREC_SNAPSHOT;
    snap.payload = "snapshot";
    snap.len = 8;
    assert_int_equal(vp_journal_replace(&jn, &snap, 1, err, sizeof err), 0);
    assert_int_equal(vp_journal_append(&jn, VP_JREC_REQUEST, "rq", 2, err, sizeof err), 0);
    vp_journal_close(&jn);
    assert_int_equal(vp_journal_read_file(path, &buf, &len, err, sizeof err), 0);
    assert_int_equal(vp_journal_scan(buf, len, NULL, NULL, &sc), VP_JSCAN_OK);
    assert_int_equal(sc.records, 2);
    assert_int_equal(sc.first_seq, 5);
    assert_int_equal(sc.last_seq, 6);
    assert_int_equal(buf[VP_JOURNAL_MAGIC_LEN + 4], VP_JREC_SNAPSHOT);
    free(buf);
    snprintf(err, sizeof err, "%s.tmp", path);
    assert_int_not_equal(access(err, F_OK), 0); /* no temporary file left behind */
    unlink(path);
    rmdir(dir);
}

/* ---- the order of a replace, and its failures (fsync and rename wrapped) --------------------- */

int __real_fsync(int fd);
int __real_rename(const char *from, const char *to);
int __wrap_fsync(int fd);
int __wrap_rename(const char *from, const char *to);

static char g_events[64][300]; /* "fsync FILE" / "fsync dir PATH" / "rename FROM TO" */
static int g_nev;
static int g_fail_fsync;       /* 1: fsync of a regular file fails, 2: fsync of a directory fails */

static void event(const char *what, const char *a, const char *b)
{
    if (g_nev < 64) {
        snprintf(g_events[g_nev++], sizeof g_events[0], "%s %s%s%s", what, a, b[0] != '\0' ? " " : "", b);
    }
}

int __wrap_fsync(int fd)
{
    char link[64], target[256];
    struct stat st;
    ssize_t n;
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    n = readlink(link, target, sizeof target - 1);
    target[n > 0 ? n : 0] = '\0';
    if (fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        event("fsync dir", target, "");
        if (g_fail_fsync == 2) {
            errno = EIO;
            return -1;
        }
    } else {
        event("fsync", target, "");
        if (g_fail_fsync == 1) {
            errno = EIO;
            return -1;
        }
    }
    return __real_fsync(fd);
}

int __wrap_rename(const char *from, const char *to)
{
    event("rename", from, to);
    return __real_rename(from, to);
}

static int open_fds(void)
{
    int n = 0;
    DIR *d = opendir("/proc/self/fd");
    assert_non_null(d);
    while (readdir(d) != NULL) {
        n++;
    }
    closedir(d);
    return n;
}

static int find_event(const char *ev, int from)
{
    for (int i = from; i < g_nev; i++) {
        if (strcmp(g_events[i], ev) == 0) {
            return i;
        }
    }
    return -1;
}

/* a journal in a new directory with records 1..3; returns its path in path */
static void three_records(vp_journal_t *jn, char *dir, char *path, size_t len)
{
    char err[256];
    assert_non_null(mkdtemp(dir));
    snprintf(path, len, "%s/journal", dir);
    assert_int_equal(vp_journal_open(jn, path, 0, 1, 1, err, sizeof err), 0);
    assert_int_equal(vp_journal_append(jn, VP_JREC_MAP, "map", 3, err, sizeof err), 0);
    assert_int_equal(vp_journal_append(jn, VP_JREC_DETECTION, "det", 3, err, sizeof err), 0);
    assert_int_equal(vp_journal_append(jn, VP_JREC_FORGET, "fg", 2, err, sizeof err), 0);
}

/* the records the file at path holds now */
static uint64_t records_in(const char *path, uint32_t *last_seq)
{
    char err[256];
    uint8_t *buf;
    size_t len;
    vp_jscan_t sc;
    assert_int_equal(vp_journal_read_file(path, &buf, &len, err, sizeof err), 0);
    assert_int_equal(vp_journal_scan(buf, len, NULL, NULL, &sc), VP_JSCAN_OK);
    free(buf);
    *last_seq = sc.last_seq;
    return sc.records;
}

/* write FILE.tmp, fsync it, rename it over FILE, fsync the directory: in that order */
static void test_replace_order(void **state)
{
    char dir[] = "/tmp/vp_journal_testXXXXXX", path[256], tmp[300], err[256], ev[700];
    vp_journal_t jn;
    vp_jrec_t snap = {VP_JREC_SNAPSHOT, "snapshot", 8};
    int f, r, s;
    uint32_t last;
    (void)state;
    three_records(&jn, dir, path, sizeof path);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    g_nev = 0;
    assert_int_equal(vp_journal_replace(&jn, &snap, 1, err, sizeof err), 0);
    snprintf(ev, sizeof ev, "fsync %s", tmp);
    f = find_event(ev, 0);
    snprintf(ev, sizeof ev, "rename %s %s", tmp, path);
    r = find_event(ev, 0);
    snprintf(ev, sizeof ev, "fsync dir %s", dir);
    s = find_event(ev, r < 0 ? 0 : r);
    assert_true(f >= 0 && r > f && s > r);
    assert_int_equal(records_in(path, &last), 1);
    assert_int_equal(last, 4);
    vp_journal_close(&jn);
    unlink(path);
    rmdir(dir);
}

/* regress_journal_replace_fsync_fails: FILE.tmp's fsync fails: -1, the old journal kept and still
 * appended to, no FILE.tmp left, no file descriptor leaked (one was, per failed snapshot) */
static void test_regress_journal_replace_fsync_fails(void **state)
{
    char dir[] = "/tmp/vp_journal_testXXXXXX", path[256], tmp[300], err[256];
    vp_journal_t jn;
    vp_jrec_t snap = {VP_JREC_SNAPSHOT, "snapshot", 8};
    uint32_t last;
    int fds;
    (void)state;
    three_records(&jn, dir, path, sizeof path);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    fds = open_fds();
    g_fail_fsync = 1;
    for (int i = 0; i < 5; i++) {
        assert_int_not_equal(vp_journal_replace(&jn, &snap, 1, err, sizeof err), 0);
    }
    g_fail_fsync = 0;
    assert_int_equal(open_fds(), fds);
    assert_int_not_equal(access(tmp, F_OK), 0);
    assert_int_equal(vp_journal_append(&jn, VP_JREC_MOVE, "mv", 2, err, sizeof err), 0);
    assert_int_equal(records_in(path, &last), 4);
    assert_int_equal(last, 4);
    vp_journal_close(&jn);
    unlink(path);
    rmdir(dir);
}

/* regress_journal_replace_dirsync_fails: the rename done, the directory's fsync fails: the new file
 * is in place, and the records appended after it go into it (they went into the old file, unlinked
 * by the rename: lost) */
static void test_regress_journal_replace_dirsync_fails(void **state)
{
    char dir[] = "/tmp/vp_journal_testXXXXXX", path[256], err[256];
    vp_journal_t jn;
    vp_jrec_t snap = {VP_JREC_SNAPSHOT, "snapshot", 8};
    uint32_t last;
    (void)state;
    three_records(&jn, dir, path, sizeof path);
    g_fail_fsync = 2;
    assert_int_not_equal(vp_journal_replace(&jn, &snap, 1, err, sizeof err), 0);
    g_fail_fsync = 0;
    assert_non_null(strstr(err, "in use"));
    assert_int_equal(vp_journal_append(&jn, VP_JREC_MOVE, "mv", 2, err, sizeof err), 0);
    assert_int_equal(records_in(path, &last), 2); /* the snapshot (seq 4) and the move (seq 5) */
    assert_int_equal(last, 5);
    vp_journal_close(&jn);
    unlink(path);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc32_vectors),
        cmocka_unit_test(test_scan_whole),
        cmocka_unit_test(test_scan_truncated_at_every_byte),
        cmocka_unit_test(test_scan_every_bit_flip),
        cmocka_unit_test(test_scan_corrupt_middle),
        cmocka_unit_test(test_scan_out_of_order_and_zero_tail),
        cmocka_unit_test(test_scan_reader_stops),
        cmocka_unit_test(test_files),
        cmocka_unit_test(test_replace_order),
        cmocka_unit_test(test_regress_journal_replace_fsync_fails),
        cmocka_unit_test(test_regress_journal_replace_dirsync_fails),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
