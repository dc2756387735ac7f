/*
 * vp_journal.h — the daemon's crash-safe journal (docs/journal.md): an append-only file of records,
 * each one change the daemon accepted, written (and by default fsync'ed) before the daemon acts on it.
 * Host code (POSIX files); nothing here enters lib/.
 *
 * File:    "VPJRNL1\n" (8 bytes), then records.
 * Record:  u32 length | u8 type | u32 seq | payload[length] | u32 crc     (little-endian)
 *          crc = CRC-32 (IEEE 802.3, reflected, poly 0xEDB88320, init and final xor 0xFFFFFFFF) of
 *          every byte before it in the record (length, type, seq, payload). seq is the record's number,
 *          each record's seq is the previous one's + 1 (also across a snapshot's new file).
 *
 * Reading is a pure scan of a buffer (vp_journal_scan): it calls back once per valid record and stops
 * at the first one that is not: a torn tail (the file ends inside a record, or its last record fails
 * its CRC and nothing follows) or a corrupt record with bytes after it (bad length, type, seq or CRC).
 * Either way everything before it is valid and is the result; the scan never reads out of bounds.
 *
 * Writing: vp_journal_open (append), vp_journal_append (one record; fsync every `batch` records,
 * 1 = every record), vp_journal_replace (a new file with the given records: written to FILE.tmp,
 * fsync, rename over FILE, fsync of the directory, so that FILE is always the old or the new one).
 */
#ifndef VP_JOURNAL_H
#define VP_JOURNAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define VP_JOURNAL_MAGIC "VPJRNL1\n"
#define VP_JOURNAL_MAGIC_LEN 8u
#define VP_JOURNAL_HEAD 9u   /* length, type, seq */
#define VP_JOURNAL_TAIL 4u   /* crc */
#define VP_JOURNAL_MAX_PAYLOAD (64u * 1024u * 1024u)

/* Record types (the payload is the LCM message as it arrived, except the snapshot). */
enum {
    VP_JREC_MAP = 1,       /* map_t bytes */
    VP_JREC_DETECTION = 2, /* detection_t bytes */
    VP_JREC_FORGET = 3,    /* forget_t bytes */
    VP_JREC_MOVE = 4,      /* move_t bytes */
    VP_JREC_REQUEST = 5,   /* plan_request_t bytes */
    VP_JREC_SNAPSHOT = 6,  /* the whole state: vp_daemon_journal.c snapshot_payload(), docs/journal.md */
    VP_JREC_LAST = 6
};

/* CRC-32 (IEEE): vp_crc32(s, n) == vp_crc32_update(0, s, n); "123456789" -> 0xCBF43926. */
uint32_t vp_crc32_update(uint32_t crc, const void *buf, size_t n);
uint32_t vp_crc32(const void *buf, size_t n);

/* How a scan ended. */
typedef enum {
    VP_JSCAN_OK = 0,      /* every byte belongs to a valid record */
    VP_JSCAN_EMPTY = 1,   /* no bytes at all, or a torn header: a new journal */
    VP_JSCAN_TORN = 2,    /* the last record is incomplete or fails its CRC: dropped */
    VP_JSCAN_CORRUPT = 3, /* a bad record with bytes after it: the scan stopped there */
    VP_JSCAN_BADHEAD = 4, /* not a journal (wrong magic) */
    VP_JSCAN_STOPPED = 5  /* the callback asked to stop */
} vp_jscan_status_t;

typedef struct {
    vp_jscan_status_t status;
    uint64_t records;     /* valid records visited */
    uint64_t valid_end;   /* bytes of the valid prefix (header included) */
    uint64_t bad_offset;  /* TORN / CORRUPT / BADHEAD: where the bad part starts */
    uint32_t first_seq, last_seq; /* of the valid records (0 if none) */
    char msg[200];        /* one line: what was wrong, at which offset */
} vp_jscan_t;

/* Return false to stop the scan (status VP_JSCAN_STOPPED, the record counted as visited). */
typedef bool (*vp_journal_visit_fn)(void *user, uint8_t type, uint32_t seq, const uint8_t *payload, uint32_t len);

vp_jscan_status_t vp_journal_scan(const uint8_t *buf, size_t len, vp_journal_visit_fn visit, void *user,
                                  vp_jscan_t *out);

/* Read a whole file into a malloc'ed buffer (*buf NULL and *len 0 if it does not exist).
 * Returns 0, or -1 with err filled. */
int vp_journal_read_file(const char *path, uint8_t **buf, size_t *len, char *err, size_t errlen);

/* Encode one record into out (VP_JOURNAL_HEAD + len + VP_JOURNAL_TAIL bytes). */
void vp_journal_encode(uint8_t *out, uint8_t type, uint32_t seq, const void *payload, uint32_t len);

typedef struct {
    int fd;
    char path[4096];
    uint32_t next_seq;
    uint64_t size;        /* bytes in the file */
    unsigned batch;       /* fsync every batch records (>= 1) */
    unsigned unsynced;    /* records written since the last fsync */
    uint64_t written;     /* records appended since open */
    uint64_t syncs;
} vp_journal_t;

/* Open path for appending, after a scan: truncate it to valid_end (dropping a torn or corrupt tail),
 * write the magic if it is empty. next_seq: the seq of the next record. Returns 0 or -1 (err). */
int vp_journal_open(vp_journal_t *j, const char *path, uint64_t valid_end, uint32_t next_seq, unsigned batch,
                    char *err, size_t errlen);

/* Append one record (written in full before it returns; fsync per the batch policy). 0 or -1 (err). */
int vp_journal_append(vp_journal_t *j, uint8_t type, const void *payload, uint32_t len, char *err, size_t errlen);

/* fsync now if anything is unsynced. 0 or -1 (err). */
int vp_journal_sync(vp_journal_t *j, char *err, size_t errlen);

/* Replace the file by a new one holding exactly these records (atomically, see above), and keep
 * appending to it. 0, or -1 with err: before the rename (writing or fsync of FILE.tmp failed) the old
 * file and j are still in use and FILE.tmp is gone; if only the fsync of the directory after the
 * rename failed, the new file is in place and j appends to it (a power loss may bring the old back). */
typedef struct {
    uint8_t type;
    const void *payload;
    uint32_t len;
} vp_jrec_t;
int vp_journal_replace(vp_journal_t *j, const vp_jrec_t *recs, size_t n, char *err, size_t errlen);

void vp_journal_close(vp_journal_t *j);

#ifdef __cplusplus
}
#endif

#endif /* VP_JOURNAL_H */
