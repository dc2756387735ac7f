/* vp_daemon_journal.c — the daemon's journal glue: what is journaled, the snapshot record, the replay
 * at start (docs/journal.md). The file format itself is vp_journal.c. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vp_daemon.h"

/* ---- the journal ----------------------------------------------------------------------------- */

/* Append the message before it is acted on. False (the message rejected) if it cannot be written. */
bool journal_log(daemon_t *d, uint8_t type, const void *buf, size_t len, const char *channel)
{
    char msg[VP_LCM_REASON_MAX];
    vp_lcm_error_t err;
    if (!d->journal_on || d->replaying) {
        return true;
    }
    if (vp_journal_append(&d->jn, type, buf, (uint32_t)len, msg, sizeof msg) != 0) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "journal: %s: the message is not applied", msg);
        reject(d, channel, &err);
        return false;
    }
    return true;
}

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

static uint32_t get32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static void put_f64(uint8_t *p, double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    put32(p, (uint32_t)u);
    put32(p + 4, (uint32_t)(u >> 32));
}

static double get_f64(const uint8_t *p)
{
    uint64_t u = (uint64_t)get32(p) | ((uint64_t)get32(p + 4) << 32);
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}

#define SNAP_FIXED 37u /* version, diagram, have_map, have_request, req_answered, cur (2 f64), 4 i32 */

/* In a fleet the planner also holds what this robot did not learn itself: the other robots' discs
 * and the obstacles they reported (d->fleet.shared). Neither is journaled (a disc is stale after a
 * restart, the shared ones come again from the others' snapshots), and a disc id in a snapshot would
 * be refused on replay (fleet_id_reserved), which once stopped the whole replay
 * (regress_fleet_journal_snapshot). True: the obstacle is this robot's own. */
static bool own_obstacle(const daemon_t *d, const vp_obstacle_t *ob)
{
    if (d->fleet.id == 0) {
        return true;
    }
    if (fleet_id_reserved(d, ob->id)) {
        return false;
    }
    for (size_t i = 0; i < d->fleet.n_shared; i++) {
        if (d->fleet.shared[i].id == ob->id) {
            return false;
        }
    }
    return true;
}

/* The snapshot record: the whole state in one payload (docs/journal.md):
 *   u8 version (1), u8 diagram, u8 have_map, u8 have_request, u8 req_answered, f64 cur.x, f64 cur.y,
 *   i32 last_det_seq, i32 last_det_id, i32 last_det_kind, i32 last_answer,
 *   u32 n, map_t bytes [n] (the map held: its config and its own obstacles, own_obstacle(); seq =
 *   map_seq), u32 n,
 *   plan_request_t bytes [n] (the request: id, map it names, start = cur, goal, diagram; n = 0 if none)
 * Returns a malloc'ed buffer, or NULL. */
static uint8_t *snapshot_payload(daemon_t *d, uint32_t *len, size_t *n_own)
{
    size_t n_all = g_planner.n_obst, n = 0, pos;
    vp_lcm_obstacle_buf_t *bufs = calloc(n_all > 0 ? n_all : 1u, sizeof *bufs);
    voroplan_obstacle_t *obs = calloc(n_all > 0 ? n_all : 1u, sizeof *obs);
    voroplan_map_t m;
    voroplan_plan_request_t r;
    int map_len = 0, req_len = 0;
    uint8_t *out = NULL;
    if (bufs == NULL || obs == NULL) {
        goto done;
    }
    for (size_t i = 0; i < n_all; i++) {
        if (!own_obstacle(d, &g_planner.obst[i])) {
            continue;
        }
        vp_lcm_obstacle_to_msg(&g_planner.obst[i], &bufs[n]);
        obs[n] = bufs[n].msg;
        obs[n].vertices = bufs[n].rows;
        n++;
    }
    memset(&m, 0, sizeof m);
    m.seq = d->map_seq;
    m.ws_min[0] = (double)g_planner.cfg.ws_min.x;
    m.ws_min[1] = (double)g_planner.cfg.ws_min.y;
    m.ws_max[0] = (double)g_planner.cfg.ws_max.x;
    m.ws_max[1] = (double)g_planner.cfg.ws_max.y;
    m.robot_radius = (double)g_planner.cfg.robot_radius;
    m.safety = (double)g_planner.cfg.safety;
    m.n_obstacles = (int32_t)n;
    m.obstacles = obs;
    memset(&r, 0, sizeof r);
    r.request_id = d->request_id;
    r.map_seq = d->req_map_seq;
    r.start[0] = (double)d->cur.x;
    r.start[1] = (double)d->cur.y;
    r.goal[0] = (double)d->goal.x;
    r.goal[1] = (double)d->goal.y;
    r.diagram = d->diagram == VP_DIAGRAM_VORONOI ? VOROPLAN_PLAN_REQUEST_T_DIAGRAM_VORONOI
                                                 : VOROPLAN_PLAN_REQUEST_T_DIAGRAM_POWER;
    if (d->have_map) {
        map_len = voroplan_map_t_encoded_size(&m);
    }
    if (d->have_request) {
        req_len = voroplan_plan_request_t_encoded_size(&r);
    }
    out = malloc(SNAP_FIXED + 8u + (size_t)map_len + (size_t)req_len);
    if (out == NULL) {
        goto done;
    }
    out[0] = 1;
    out[1] = d->diagram == VP_DIAGRAM_VORONOI ? 1 : 0;
    out[2] = d->have_map;
    out[3] = d->have_request;
    out[4] = d->req_answered;
    put_f64(out + 5, (double)d->cur.x);
    put_f64(out + 13, (double)d->cur.y);
    put32(out + 21, (uint32_t)d->last_det_seq);
    put32(out + 25, (uint32_t)d->last_det_id);
    put32(out + 29, (uint32_t)d->last_det_kind);
    put32(out + 33, (uint32_t)d->last_answer);
    pos = SNAP_FIXED;
    put32(out + pos, (uint32_t)map_len);
    pos += 4;
    if (map_len > 0 && voroplan_map_t_encode(out + pos, 0, map_len, &m) != map_len) {
        free(out);
        out = NULL;
        goto done;
    }
    pos += (size_t)map_len;
    put32(out + pos, (uint32_t)req_len);
    pos += 4;
    if (req_len > 0 && voroplan_plan_request_t_encode(out + pos, 0, req_len, &r) != req_len) {
        free(out);
        out = NULL;
        goto done;
    }
    pos += (size_t)req_len;
    *len = (uint32_t)pos;
    *n_own = n;
done:
    free(bufs);
    free(obs);
    return out;
}

/* Replay a snapshot payload (validated like the messages it holds). False: malformed. */
static bool snapshot_replay(daemon_t *d, const uint8_t *p, uint32_t len)
{
    lcm_recv_buf_t rb;
    uint32_t map_len, req_len;
    int32_t det_seq, det_id, det_kind, answer;
    double cx, cy;
    if (len < SNAP_FIXED + 8u || p[0] != 1 || p[1] > 1 || p[2] > 1 || p[3] > 1 || p[4] > 1) {
        return false;
    }
    map_len = get32(p + SNAP_FIXED);
    if (map_len > len - SNAP_FIXED - 8u) {
        return false;
    }
    req_len = get32(p + SNAP_FIXED + 4u + map_len);
    if (req_len != len - SNAP_FIXED - 8u - map_len || (p[2] != 0) != (map_len > 0) || (p[3] != 0) != (req_len > 0)) {
        return false;
    }
    cx = get_f64(p + 5);
    cy = get_f64(p + 13);
    det_seq = (int32_t)get32(p + 21);
    det_id = (int32_t)get32(p + 25);
    det_kind = (int32_t)get32(p + 29);
    answer = (int32_t)get32(p + 33);
    if (!isfinite(cx) || !isfinite(cy) || det_kind < 0 || det_kind > VP_JREC_LAST) {
        return false;
    }
    d->diagram = p[1] == 1 ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
    memset(&rb, 0, sizeof rb);
    if (map_len > 0) {
        int64_t before = rejected_total(d);
        rb.data = (void *)(p + SNAP_FIXED + 4u);
        rb.data_size = map_len;
        on_map(&rb, "journal snapshot", d);
        if (rejected_total(d) != before) {
            return false;
        }
    }
    if (req_len > 0) {
        int64_t before = rejected_total(d);
        rb.data = (void *)(p + SNAP_FIXED + 8u + map_len);
        rb.data_size = req_len;
        on_plan_request(&rb, "journal snapshot", d);
        if (rejected_total(d) != before) {
            return false;
        }
    }
    d->cur.x = (vp_real)cx;
    d->cur.y = (vp_real)cy;
    d->have_pose = true;
    d->req_answered = p[4] != 0;
    d->last_det_seq = det_seq;
    d->last_det_id = det_id;
    d->last_det_kind = (uint8_t)det_kind;
    d->last_answer = answer;
    return true;
}

/* After a record was acted on: past the size limit, the state goes into a new journal (snapshot). */
void journal_after(daemon_t *d)
{
    char msg[VP_LCM_REASON_MAX];
    uint32_t len = 0;
    size_t n_own = 0;
    uint8_t *snap;
    vp_jrec_t rec;
    if (!d->journal_on || d->replaying || d->jn.size <= d->journal_max) {
        return;
    }
    snap = snapshot_payload(d, &len, &n_own);
    if (snap == NULL) {
        fprintf(stderr, DAEMON_NAME ": journal: out of memory for a snapshot; the journal keeps growing\n");
        return;
    }
    rec.type = VP_JREC_SNAPSHOT;
    rec.payload = snap;
    rec.len = len;
    if (vp_journal_replace(&d->jn, &rec, 1, msg, sizeof msg) != 0) {
        fprintf(stderr, DAEMON_NAME ": journal: snapshot: %s\n", msg);
    } else if (!d->quiet) {
        fprintf(stderr, DAEMON_NAME ": journal: snapshot of %u bytes (%u obstacles) into a new %s\n", (unsigned)len,
                (unsigned)(d->have_map ? n_own : 0), d->jn.path);
    }
    free(snap);
}

static bool replay_record(void *user, uint8_t type, uint32_t seq, const uint8_t *payload, uint32_t len)
{
    daemon_t *d = user;
    lcm_recv_buf_t rb;
    (void)seq;
    memset(&rb, 0, sizeof rb);
    rb.data = (void *)payload;
    rb.data_size = len;
    d->journal_replayed++;
    switch (type) {
    case VP_JREC_MAP: on_map(&rb, "journal map", d); break;
    case VP_JREC_DETECTION: on_detection(&rb, "journal detection", d); break;
    case VP_JREC_FORGET: on_forget(&rb, "journal forget", d); break;
    case VP_JREC_MOVE: on_move(&rb, "journal move", d); break;
    case VP_JREC_REQUEST: on_plan_request(&rb, "journal plan_request", d); break;
    case VP_JREC_SNAPSHOT:
        if (!snapshot_replay(d, payload, len)) {
            fprintf(stderr, DAEMON_NAME ": journal: the snapshot (record seq %lu) is malformed: replay stops there\n",
                    (unsigned long)seq);
            d->journal_replayed--;
            return false;
        }
        break;
    default: break;
    }
    return true;
}

/* Replay the journal, then open it for appending (check_only: print and leave the file alone).
 * Returns 0, or 1 if the journal cannot be used. */
int journal_start(daemon_t *d, bool check_only)
{
    char msg[VP_LCM_REASON_MAX];
    uint8_t *buf = NULL;
    size_t len = 0;
    vp_jscan_t sc;
    uint64_t keep;
    bool moved = false;
    if (vp_journal_read_file(d->journal_path, &buf, &len, msg, sizeof msg) != 0) {
        fprintf(stderr, DAEMON_NAME ": journal: %s\n", msg);
        return 1;
    }
    d->replaying = true;
    vp_journal_scan(buf, len, replay_record, d, &sc);
    d->replaying = false;
    keep = sc.valid_end;
    if (sc.status == VP_JSCAN_TORN || sc.status == VP_JSCAN_CORRUPT || sc.status == VP_JSCAN_BADHEAD ||
        sc.status == VP_JSCAN_STOPPED) {
        d->journal_dropped++;
        fprintf(stderr, DAEMON_NAME ": warning: %s: %s\n", d->journal_path, sc.msg);
    }
    if (check_only) {
        /* the state replayed, as one number: the CRC-32 of the snapshot it would write (0: nothing) */
        uint32_t state_len = 0, state_crc = 0;
        size_t n_own = 0;
        uint8_t *state = d->have_map || d->have_request ? snapshot_payload(d, &state_len, &n_own) : NULL;
        if (state != NULL) {
            state_crc = vp_crc32(state, state_len);
            free(state);
        }
        printf("journal %s: %zu bytes, %s, %lld records replayed (seq %lu..%lu), %lld dropped; map %s (seq %ld, %u "
               "obstacles), request %s, state crc %08lx\n",
               d->journal_path, len,
               sc.status == VP_JSCAN_OK ? "ok" : sc.status == VP_JSCAN_EMPTY ? "empty" : sc.status == VP_JSCAN_TORN ? "torn tail" : "corrupt",
               (long long)d->journal_replayed, (unsigned long)sc.first_seq, (unsigned long)sc.last_seq,
               (long long)d->journal_dropped, d->have_map ? "built" : "none", (long)d->map_seq,
               (unsigned)(d->have_map ? g_planner.n_obst : 0), d->have_request ? "held" : "none",
               (unsigned long)state_crc);
        free(buf);
        return 0;
    }
    if (sc.status == VP_JSCAN_CORRUPT || sc.status == VP_JSCAN_BADHEAD || sc.status == VP_JSCAN_STOPPED) {
        /* keep the evidence; the valid prefix goes on in a new journal (a snapshot just below) */
        char bad[4096 + 8];
        snprintf(bad, sizeof bad, "%s.bad", d->journal_path);
        if (rename(d->journal_path, bad) != 0) {
            fprintf(stderr, DAEMON_NAME ": journal: cannot move the corrupt %s aside to %s: %s\n", d->journal_path, bad,
                    strerror(errno));
            free(buf);
            return 1;
        }
        fprintf(stderr, DAEMON_NAME ": journal: the corrupt journal is kept as %s\n", bad);
        keep = 0;
        moved = true;
    }
    free(buf);
    if (vp_journal_open(&d->jn, d->journal_path, keep, sc.records > 0 ? sc.last_seq + 1u : 1u, d->journal_batch, msg,
                        sizeof msg) != 0) {
        fprintf(stderr, DAEMON_NAME ": journal: %s\n", msg);
        return 1;
    }
    d->journal_on = true;
    d->jn.written = 0;
    if (moved && (d->have_map || d->have_request)) {
        uint64_t max = d->journal_max;
        d->journal_max = 0; /* force the snapshot now */
        journal_after(d);
        d->journal_max = max;
    }
    if (!d->quiet) {
        fprintf(stderr, DAEMON_NAME ": journal %s: %lld records replayed, %lld dropped; map %s (seq %ld, %u obstacles)\n",
                d->journal_path, (long long)d->journal_replayed, (long long)d->journal_dropped,
                d->have_map ? "built" : "none", (long)d->map_seq, (unsigned)(d->have_map ? g_planner.n_obst : 0));
    }
    return 0;
}

