/* vp_journal.c: see vp_journal.h and docs/journal.md */
#define _POSIX_C_SOURCE 200809L /* fsync, ftruncate with -std=c99 */
#include "vp_journal.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- CRC-32 ---------------------------------------------------------------------------------- */

static uint32_t g_crc_table[256];
static bool g_crc_ready;

static void crc_init(void)
{
    for (uint32_t i = 0; i < 256u; i++) {
        uint32_t c = i;
        for (int k = 0; k < 8; k++) {
            c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        }
        g_crc_table[i] = c;
    }
    g_crc_ready = true;
}

uint32_t vp_crc32_update(uint32_t crc, const void *buf, size_t n)
{
    const uint8_t *p = buf;
    uint32_t c = crc ^ 0xFFFFFFFFu;
    if (!g_crc_ready) {
        crc_init();
    }
    for (size_t i = 0; i < n; i++) {
        c = g_crc_table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
    }
    return c ^ 0xFFFFFFFFu;
}

uint32_t vp_crc32(const void *buf, size_t n)
{
    return vp_crc32_update(0, buf, n);
}

/* ---- encoding -------------------------------------------------------------------------------- */

static uint32_t get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static void put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

void vp_journal_encode(uint8_t *out, uint8_t type, uint32_t seq, const void *payload, uint32_t len)
{
    put_u32(out, len);
    out[4] = type;
    put_u32(out + 5, seq);
    if (len > 0) {
        memcpy(out + VP_JOURNAL_HEAD, payload, len);
    }
    put_u32(out + VP_JOURNAL_HEAD + len, vp_crc32(out, VP_JOURNAL_HEAD + (size_t)len));
}

/* ---- scanning -------------------------------------------------------------------------------- */

static bool all_zero(const uint8_t *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (p[i] != 0) {
            return false;
        }
    }
    return true;
}

static vp_jscan_status_t scan_end(vp_jscan_t *o, vp_jscan_status_t st, uint64_t at)
{
    o->status = st;
    o->bad_offset = at;
    return st;
}

vp_jscan_status_t vp_journal_scan(const uint8_t *buf, size_t len, vp_journal_visit_fn visit, void *user,
                                  vp_jscan_t *o)
{
    size_t pos = VP_JOURNAL_MAGIC_LEN;
    memset(o, 0, sizeof *o);
    if (len < VP_JOURNAL_MAGIC_LEN) {
        if (len == 0 || memcmp(buf, VP_JOURNAL_MAGIC, len) == 0) {
            snprintf(o->msg, sizeof o->msg, "journal: %zu bytes, no record: a new journal", len);
            return scan_end(o, VP_JSCAN_EMPTY, 0);
        }
        snprintf(o->msg, sizeof o->msg, "journal: not a voroplan journal (%zu bytes, wrong magic)", len);
        return scan_end(o, VP_JSCAN_BADHEAD, 0);
    }
    if (memcmp(buf, VP_JOURNAL_MAGIC, VP_JOURNAL_MAGIC_LEN) != 0) {
        snprintf(o->msg, sizeof o->msg, "journal: not a voroplan journal (wrong magic at offset 0)");
        return scan_end(o, VP_JSCAN_BADHEAD, 0);
    }
    o->valid_end = pos;
    while (pos < len) {
        size_t rem = len - pos, need;
        uint32_t l, seq, crc;
        uint8_t type;
        const char *why = NULL;
        if (all_zero(buf + pos, rem)) {
            snprintf(o->msg, sizeof o->msg, "journal: torn tail at offset %zu: %zu zero bytes dropped", pos, rem);
            return scan_end(o, VP_JSCAN_TORN, pos);
        }
        if (rem < VP_JOURNAL_HEAD) {
            snprintf(o->msg, sizeof o->msg, "journal: torn tail at offset %zu: %zu bytes of a record header dropped",
                     pos, rem);
            return scan_end(o, VP_JSCAN_TORN, pos);
        }
        l = get_u32(buf + pos);
        type = buf[pos + 4];
        seq = get_u32(buf + pos + 5);
        if (l > VP_JOURNAL_MAX_PAYLOAD) {
            why = "length above the maximum";
        } else if (type < 1 || type > VP_JREC_LAST) {
            why = "unknown record type";
        } else if (o->records > 0 && seq != o->last_seq + 1u) {
            why = "sequence number out of order";
        }
        if (why != NULL) {
            snprintf(o->msg, sizeof o->msg,
                     "journal: corrupt record at offset %zu (length %lu, type %u, seq %lu): %s; replay stops there, "
                     "%zu bytes dropped", pos, (unsigned long)l, (unsigned)type, (unsigned long)seq, why, rem);
            return scan_end(o, VP_JSCAN_CORRUPT, pos);
        }
        need = VP_JOURNAL_HEAD + (size_t)l + VP_JOURNAL_TAIL;
        if (need > rem) {
            snprintf(o->msg, sizeof o->msg,
                     "journal: torn tail at offset %zu: record seq %lu needs %zu bytes, %zu present; dropped", pos,
                     (unsigned long)seq, need, rem);
            return scan_end(o, VP_JSCAN_TORN, pos);
        }
        crc = get_u32(buf + pos + VP_JOURNAL_HEAD + l);
        if (crc != vp_crc32(buf + pos, VP_JOURNAL_HEAD + (size_t)l)) {
            if (need == rem) {
                snprintf(o->msg, sizeof o->msg,
                         "journal: torn tail at offset %zu: the last record (seq %lu, %zu bytes) fails its CRC; dropped",
                         pos, (unsigned long)seq, need);
                return scan_end(o, VP_JSCAN_TORN, pos);
            }
            snprintf(o->msg, sizeof o->msg,
                     "journal: corrupt record at offset %zu (seq %lu, %zu bytes): CRC mismatch; replay stops there, "
                     "%zu bytes dropped", pos, (unsigned long)seq, need, rem);
            return scan_end(o, VP_JSCAN_CORRUPT, pos);
        }
        if (o->records == 0) {
            o->first_seq = seq;
        }
        o->last_seq = seq;
        o->records++;
        pos += need;
        o->valid_end = pos;
        if (visit != NULL && !visit(user, type, seq, buf + pos - need + VP_JOURNAL_HEAD, l)) {
            snprintf(o->msg, sizeof o->msg, "journal: replay stopped by the reader after record seq %lu at offset %zu",
                     (unsigned long)seq, pos - need);
            return scan_end(o, VP_JSCAN_STOPPED, pos);
        }
    }
    snprintf(o->msg, sizeof o->msg, "journal: %llu records, %zu bytes, all valid", (unsigned long long)o->records, len);
    o->status = VP_JSCAN_OK;
    return VP_JSCAN_OK;
}

int vp_journal_read_file(const char *path, uint8_t **buf, size_t *len, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    long n;
    *buf = NULL;
    *len = 0;
    if (f == NULL) {
        if (errno == ENOENT) {
            return 0;
        }
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        snprintf(err, errlen, "%s: cannot read its size: %s", path, strerror(errno));
        fclose(f);
        return -1;
    }
    *buf = malloc(n > 0 ? (size_t)n : 1u);
    if (*buf == NULL) {
        snprintf(err, errlen, "%s: out of memory for %ld bytes", path, n);
        fclose(f);
        return -1;
    }
    if (n > 0 && fread(*buf, 1, (size_t)n, f) != (size_t)n) {
        snprintf(err, errlen, "%s: read error", path);
        free(*buf);
        *buf = NULL;
        fclose(f);
        return -1;
    }
    fclose(f);
    *len = (size_t)n;
    return 0;
}

/* ---- writing --------------------------------------------------------------------------------- */

static int write_all(int fd, const uint8_t *p, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) {
                continue;
            }
            return -1;
        }
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

/* fsync the directory holding path (a rename or a new file is durable only then) */
static int sync_dir(const char *path)
{
    char dir[4096];
    const char *slash = strrchr(path, '/');
    int fd, rc;
    if (slash == NULL) {
        strcpy(dir, ".");
    } else if (slash == path) {
        strcpy(dir, "/");
    } else {
        size_t k = (size_t)(slash - path);
        if (k >= sizeof dir) {
            errno = ENAMETOOLONG;
            return -1;
        }
        memcpy(dir, path, k);
        dir[k] = '\0';
    }
    fd = open(dir, O_RDONLY | O_DIRECTORY);
    if (fd < 0) {
        return -1;
    }
    rc = fsync(fd);
    close(fd);
    return rc;
}

int vp_journal_open(vp_journal_t *j, const char *path, uint64_t valid_end, uint32_t next_seq, unsigned batch,
                    char *err, size_t errlen)
{
    struct stat st;
    memset(j, 0, sizeof *j);
    j->fd = -1;
    if (strlen(path) >= sizeof j->path - 8) {
        snprintf(err, errlen, "%s: path too long", path);
        return -1;
    }
    strcpy(j->path, path);
    j->next_seq = next_seq;
    j->batch = batch > 0 ? batch : 1u;
    j->fd = open(path, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (j->fd < 0) {
        snprintf(err, errlen, "%s: cannot open for writing: %s", path, strerror(errno));
        return -1;
    }
    if (valid_end < VP_JOURNAL_MAGIC_LEN) {
        valid_end = 0;
    }
    if (fstat(j->fd, &st) != 0 || ((uint64_t)st.st_size != valid_end && ftruncate(j->fd, (off_t)valid_end) != 0)) {
        snprintf(err, errlen, "%s: cannot truncate to its valid %llu bytes: %s", path, (unsigned long long)valid_end,
                 strerror(errno));
        vp_journal_close(j);
        return -1;
    }
    j->size = valid_end;
    if (valid_end == 0) {
        if (write_all(j->fd, (const uint8_t *)VP_JOURNAL_MAGIC, VP_JOURNAL_MAGIC_LEN) != 0 || fsync(j->fd) != 0 ||
            sync_dir(path) != 0) {
            snprintf(err, errlen, "%s: cannot write the journal header: %s", path, strerror(errno));
            vp_journal_close(j);
            return -1;
        }
        j->size = VP_JOURNAL_MAGIC_LEN;
    } else if (fsync(j->fd) != 0) {
        snprintf(err, errlen, "%s: fsync: %s", path, strerror(errno));
        vp_journal_close(j);
        return -1;
    }
    return 0;
}

int vp_journal_sync(vp_journal_t *j, char *err, size_t errlen)
{
    if (j->fd < 0 || j->unsynced == 0) {
        return 0;
    }
    if (fsync(j->fd) != 0) {
        snprintf(err, errlen, "%s: fsync: %s", j->path, strerror(errno));
        return -1;
    }
    j->unsynced = 0;
    j->syncs++;
    return 0;
}

int vp_journal_append(vp_journal_t *j, uint8_t type, const void *payload, uint32_t len, char *err, size_t errlen)
{
    size_t need = VP_JOURNAL_HEAD + (size_t)len + VP_JOURNAL_TAIL;
    uint8_t *rec;
    if (j->fd < 0) {
        snprintf(err, errlen, "journal: not open");
        return -1;
    }
    if (len > VP_JOURNAL_MAX_PAYLOAD || type < 1 || type > VP_JREC_LAST) {
        snprintf(err, errlen, "journal: record of type %u and %lu bytes not allowed", (unsigned)type,
                 (unsigned long)len);
        return -1;
    }
    rec = malloc(need);
    if (rec == NULL) {
        snprintf(err, errlen, "journal: out of memory for a record of %zu bytes", need);
        return -1;
    }
    vp_journal_encode(rec, type, j->next_seq, payload, len);
    if (write_all(j->fd, rec, need) != 0) {
        int e = errno;
        free(rec);
        /* never leave a torn record behind a live journal: cut back to the last whole one */
        if (ftruncate(j->fd, (off_t)j->size) != 0) {
            snprintf(err, errlen, "%s: write failed (%s) and the partial record could not be cut off", j->path,
                     strerror(e));
        } else {
            snprintf(err, errlen, "%s: write failed: %s", j->path, strerror(e));
        }
        return -1;
    }
    free(rec);
    j->size += need;
    j->next_seq++;
    j->written++;
    j->unsynced++;
    if (j->unsynced >= j->batch) {
        return vp_journal_sync(j, err, errlen);
    }
    return 0;
}

int vp_journal_replace(vp_journal_t *j, const vp_jrec_t *recs, size_t n, char *err, size_t errlen)
{
    char tmp[4096 + 8];
    int fd;
    uint64_t size = VP_JOURNAL_MAGIC_LEN;
    uint32_t seq = j->next_seq;
    snprintf(tmp, sizeof tmp, "%s.tmp", j->path);
    fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot create: %s", tmp, strerror(errno));
        return -1;
    }
    if (write_all(fd, (const uint8_t *)VP_JOURNAL_MAGIC, VP_JOURNAL_MAGIC_LEN) != 0) {
        goto fail;
    }
    for (size_t i = 0; i < n; i++) {
        size_t need = VP_JOURNAL_HEAD + (size_t)recs[i].len + VP_JOURNAL_TAIL;
        uint8_t *rec = recs[i].len <= VP_JOURNAL_MAX_PAYLOAD ? malloc(need) : NULL;
        if (rec == NULL) {
            errno = ENOMEM;
            goto fail;
        }
        vp_journal_encode(rec, recs[i].type, seq, recs[i].payload, recs[i].len);
        if (write_all(fd, rec, need) != 0) {
            free(rec);
            goto fail;
        }
        free(rec);
        seq++;
        size += need;
    }
    if (fsync(fd) != 0) {
        goto fail; /* fd closed there (regress_journal_replace_fsync_fails: it was leaked) */
    }
    if (close(fd) != 0) {
        fd = -1;
        goto fail;
    }
    fd = -1;
    if (rename(tmp, j->path) != 0) {
        goto fail;
    }
    /* The new file is in place, whatever follows: append to it from now on (before, a failing fsync of
     * the directory left j on the old file, unlinked by the rename: every later record was lost,
     * regress_journal_replace_dirsync_fails). */
    {
        int e = sync_dir(j->path) != 0 ? errno : 0;
        int nfd = open(j->path, O_WRONLY | O_APPEND);
        if (nfd < 0) {
            snprintf(err, errlen, "%s: cannot reopen the new journal: %s", j->path, strerror(errno));
            return -1;
        }
        close(j->fd);
        j->fd = nfd;
        j->size = size;
        j->next_seq = seq;
        j->written += n;
        j->unsynced = 0;
        if (e != 0) {
            snprintf(err, errlen, "%s: the new journal is in place and in use, but the fsync of its directory "
                     "failed (%s): after a power loss the old one may come back", j->path, strerror(e));
            return -1;
        }
    }
    return 0;
fail:
    snprintf(err, errlen, "%s: writing the new journal failed: %s; the old one is kept", tmp, strerror(errno));
    if (fd >= 0) {
        close(fd);
    }
    unlink(tmp);
    return -1;
}

void vp_journal_close(vp_journal_t *j)
{
    if (j->fd >= 0) {
        if (j->unsynced > 0) {
            fsync(j->fd);
        }
        close(j->fd);
    }
    j->fd = -1;
}
