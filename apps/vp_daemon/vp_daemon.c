/*
 * vp_daemon — the planner as an LCM service. One planner (static, host capacities) holds the map it
 * has learned: a map_t builds it, a detection_t adds the obstacle locally (the map stays built) and
 * replans from the detection's pose, a plan_request_t plans. After every change it publishes a path_t
 * and a roadmap_t; a status_t goes out at a steady rate. Every message is validated at the edge
 * (vp_lcm_convert.h): a bad one is rejected, counted, logged in one line, and changes nothing.
 * A forget_t removes an obstacle, a move_t removes one and adds one as one change. A path answers the
 * request it names on the map it names: a request waits for its map, a new map ends a request that
 * named another one (docs/lcm-protocol.md). With --journal FILE every accepted map, detection,
 * removal, move and request is appended to the journal (vp_journal.h) before it is acted on; at start
 * the journal is replayed and the path it gave is published again (docs/journal.md).
 * See --help and README.md "The LCM system".
 */
#define _POSIX_C_SOURCE 200809L /* sigaction with -std=c99 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "voroplan/voroplan.h"
#include "vp_daemon.h"
#include "vp_journal.h"
#include "vp_json_out.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"

/* ---- declarations (daemon_t: vp_daemon.h) ----------------------------------------------------- */

static volatile sig_atomic_t g_stop;

/* all memory of the planner and of the messages it publishes (host capacities: large, static) */
vp_planner_t g_planner;
static vp_path_t g_path;
static vp_obstacle_t g_obst[VP_MAX_OBSTACLES];     /* an incoming map */
static vp_obstacle_t g_old[VP_MAX_OBSTACLES];      /* the map held, while it is replaced */
static double g_path_xy[VP_MAX_PATH][2];
static double *g_path_rows[VP_MAX_PATH];
static double g_rm_xy[VP_MAX_POINTS][2];
static double *g_rm_rows[VP_MAX_POINTS];
static int32_t g_rm_e[VP_MAX_EDGES][2];
static int32_t *g_rm_erows[VP_MAX_EDGES];
static int32_t g_rm_remap[VP_MAX_POINTS];
static double g_rm_c[VP_MAX_GENERATORS][3];
static double *g_rm_crows[VP_MAX_GENERATORS];

static void on_signal(int sig);
static void usage(FILE *f);
int64_t rejected_total(const daemon_t *d);
void reject(daemon_t *d, const char *channel, const vp_lcm_error_t *err);
static void publish_status(daemon_t *d);
static void publish_path(daemon_t *d, int8_t status, const char *reason, int32_t detection_seq, double t0);
static vp_err_t load_map(vp_planner_cfg_t cfg, const vp_obstacle_t *obst, size_t n);
static vp_err_t rebuild_as(daemon_t *d, const vp_planner_cfg_t *cfg, const vp_obstacle_t *obst, size_t n);
static vp_lcm_reject_t kind_of(vp_err_t e);
void on_map(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_detection(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_plan_request(const lcm_recv_buf_t *rb, const char *channel, void *user);
static void on_pose(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_forget(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_move(const lcm_recv_buf_t *rb, const char *channel, void *user);
static bool request_live(const daemon_t *d);
static bool change_is_repeat(daemon_t *d, uint8_t kind, int32_t seq, int32_t id);
static void change_seen(daemon_t *d, uint8_t kind, int32_t seq, int32_t id);

/* ---- helpers --------------------------------------------------------------------------------- */

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void usage(FILE *f)
{
    fputs("usage: vp_daemon [--lcm-url URL] [--recv-buf BYTES] [--prefix P] [--channel KIND=NAME]...\n"
          "                 [--status-hz HZ] [--diagram power|voronoi] [--path shortest|shortcut|roadmap]\n"
          "                 [--clearance C] [--no-shortcut] [--model cover|circumscribed] [--tolerance T]\n"
          "                 [--exit-after SECONDS]\n"
          "                 [--journal FILE [--journal-batch N] [--journal-max-bytes B] [--journal-check]]\n"
          "                 [--fleet K [--fleet-base B] [--fleet-margin M] [--fleet-timeout S]] [--quiet]\n"
          "\n"
          "The voroplan planner as an LCM service. It subscribes to MAP (map_t: build the map),\n"
          "DETECTION (detection_t: add the obstacle locally, replan from the detection's pose to the\n"
          "last request's goal), FORGET (forget_t: remove an obstacle, replan), MOVE (move_t: remove one\n"
          "and add one as one change, replan), PLAN_REQUEST (plan_request_t: plan on the map it names; a\n"
          "different diagram rebuilds the map in it) and POSE (pose_t: the robot's position).\n"
          "It publishes PATH (path_t) and ROADMAP (roadmap_t) after every change and STATUS (status_t)\n"
          "at --status-hz (default 5). A message that fails validation (decoding, counts, NaN, radius,\n"
          "polygon, duplicate id, no map yet) is rejected, counted in status_t.rejected_*, logged as one\n"
          "line on stderr, and changes nothing.\n"
          "\n",
          f);
    vp_lcm_channels_usage(f);
    fputs("  --status-hz HZ       status messages per second, > 0 (default 5)\n"
          "  --diagram D          diagram of a map before any request asks for one (default power)\n"
          "  --path K             the paths published, as vp_plan's --path: shortest (default; the exact\n"
          "                       shortest path around the inflated circles, arcs as points outside them\n"
          "                       within 0.01 m), shortcut (the roadmap path string-pulled) or roadmap\n"
          "  --clearance C        shortest: keep C metres more from every inflated circle where the map\n"
          "                       allows it, else the minimum (default 0)\n"
          "  --no-shortcut        publish roadmap paths (no string pulling; the same as --path roadmap)\n"
          "  --model M            the obstacle model of power-mode maps, as a scenario's model.obstacles:\n"
          "                       cover (default: each obstacle the circles of vp_cover within --tolerance\n"
          "                       of its true shape) or circumscribed (one circle each, the paper's; voronoi\n"
          "                       mode always). map_t carries no model: give the scenario's, so that the\n"
          "                       daemon plans what vp_plan sim plans on it\n"
          "  --tolerance T        the cover model's tolerance, metres in (0, 1000] (default 0.05)\n"
          "  --exit-after S       exit after S seconds (a guard for scripts; default never)\n"
          "  --journal FILE       append every accepted map, detection, removal, move and request to FILE\n"
          "                       before acting on it; at start replay FILE and publish its path again\n"
          "                       (docs/journal.md). A torn tail is dropped, a corrupt record stops the\n"
          "                       replay there (the file is kept as FILE.bad); one warning line each\n"
          "  --journal-batch N    fsync every N records (default 1: every record; N > 1 may lose up to\n"
          "                       N-1 records on a power loss, never on a process crash)\n"
          "  --journal-max-bytes B  past B bytes write a snapshot into a new journal (default 67108864)\n"
          "  --journal-check      replay FILE, print what it holds, exit (FILE is not changed)\n"
          "  --fleet K            robot K (1..99) of a fleet: own channels <base>K_<KIND> (unless --prefix);\n"
          "                       also takes the other robots' DETECTION, FORGET, MOVE (into this map)\n"
          "                       and POSE (each robot a moving disc); docs/lcm-protocol.md \"The fleet\"\n"
          "  --fleet-base B       the fleet's channel base (default VOROPLAN_R)\n"
          "  --fleet-margin M     another robot's disc: the robot radius + M metres (default 0.25)\n"
          "  --fleet-timeout S    drop a robot's disc S seconds after its last pose (default 1)\n"
          "  --quiet              log rejections and errors only\n"
          "\n"
          "Exit: 0 on SIGINT/SIGTERM or --exit-after, 2 on a usage error, 1 if LCM or the journal cannot\n"
          "start.\n",
          f);
}

int64_t rejected_total(const daemon_t *d)
{
    int64_t s = 0;
    for (int i = 1; i < 6; i++) {
        s += d->rejected_kind[i];
    }
    return s;
}

void reject(daemon_t *d, const char *channel, const vp_lcm_error_t *err)
{
    int k = (int)err->kind;
    if (k < 1 || k > 5) {
        k = VP_LCM_REJ_STATE;
    }
    d->rejected_kind[k]++;
    snprintf(d->last_error, sizeof d->last_error, "%s: %s", channel, err->msg);
    fprintf(stderr, DAEMON_NAME ": rejected %s (%s): %s\n", channel, vp_lcm_reject_name((vp_lcm_reject_t)k), err->msg);
}

static vp_lcm_reject_t kind_of(vp_err_t e)
{
    switch (e) {
    case VP_ERR_DUPLICATE: return VP_LCM_REJ_DUPLICATE;
    case VP_ERR_INVALID:
    case VP_ERR_RANGE: return VP_LCM_REJ_VALUE;
    default: return VP_LCM_REJ_STATE;
    }
}

/* ---- publishing ------------------------------------------------------------------------------ */

static void publish_status(daemon_t *d)
{
    voroplan_status_t s;
    memset(&s, 0, sizeof s);
    s.utime = vp_lcm_utime_now();
    s.seq = ++d->status_seq;
    s.state = d->have_map ? VOROPLAN_STATUS_T_STATE_BUILT : VOROPLAN_STATUS_T_STATE_NO_MAP;
    s.map_seq = d->map_seq;
    s.n_obstacles = d->have_map ? (int32_t)g_planner.n_obst : 0;
    s.handled = d->handled;
    s.rejected = rejected_total(d);
    s.rejected_decode = d->rejected_kind[VP_LCM_REJ_DECODE];
    s.rejected_count = d->rejected_kind[VP_LCM_REJ_COUNT];
    s.rejected_value = d->rejected_kind[VP_LCM_REJ_VALUE];
    s.rejected_duplicate = d->rejected_kind[VP_LCM_REJ_DUPLICATE];
    s.rejected_state = d->rejected_kind[VP_LCM_REJ_STATE];
    s.paths_published = d->paths_published;
    s.last_latency_us = d->last_latency_us;
    s.duplicates = d->duplicates;
    s.maps_missed = d->maps_missed;
    s.changes_missed = d->changes_missed;
    s.requests_dropped = d->requests_dropped;
    s.udp_drops = vp_lcm_udp_drops();
    s.journal_written = (int64_t)d->jn.written;
    s.journal_replayed = d->journal_replayed;
    s.journal_dropped = d->journal_dropped;
    s.fleet_robot = d->fleet.id;
    for (int k = 1; k <= FLEET_MAX_ROBOTS; k++) {
        s.fleet_discs += d->fleet.robots[k].live ? 1 : 0;
    }
    s.fleet_shared = d->fleet.n_applied;
    s.fleet_known = d->fleet.n_known;
    s.fleet_clashes = d->fleet.n_clashes;
    s.fleet_poses = d->fleet.n_poses;
    s.fleet_pose_us_mean = d->fleet.n_poses > 0 ? d->fleet.pose_us_sum / (double)d->fleet.n_poses : 0.0;
    s.fleet_pose_us_max = d->fleet.pose_us_max;
    s.fleet_timeouts = d->fleet.n_timeouts;
    s.last_error = d->last_error;
    if (voroplan_status_t_publish(d->lcm, d->ch.status, &s) != 0) {
        fprintf(stderr, DAEMON_NAME ": publishing %s failed\n", d->ch.status);
    }
}

void publish_roadmap(daemon_t *d)
{
    const vp_roadmap_t *rm = &g_planner.rm;
    voroplan_roadmap_t m;
    int32_t np = 0, ne = 0, nc = 0;
    if (d->replaying || d->lcm == NULL) {
        return;
    }
    memset(&m, 0, sizeof m);
    for (vp_idx_t i = 0; i < rm->n_pts; i++) {
        g_rm_remap[i] = -1;
        if (rm->kind[i] == VP_PT_FREE) {
            continue;
        }
        g_rm_remap[i] = np;
        g_rm_xy[np][0] = (double)rm->pt[i].x;
        g_rm_xy[np][1] = (double)rm->pt[i].y;
        np++;
    }
    for (vp_idx_t i = 0; i < rm->n_edges; i++) {
        const vp_redge_t *e = &rm->edge[i];
        if (e->a < rm->n_pts && e->b < rm->n_pts && g_rm_remap[e->a] >= 0 && g_rm_remap[e->b] >= 0) {
            g_rm_e[ne][0] = g_rm_remap[e->a];
            g_rm_e[ne][1] = g_rm_remap[e->b];
            ne++;
        }
    }
    for (vp_idx_t i = 0; i < g_planner.n_gen; i++) {
        if (vp_tri_vstate(&g_planner.tri, i) == VP_TV_UNUSED) {
            continue;
        }
        g_rm_c[nc][0] = (double)g_planner.gen[i].c.c.x;
        g_rm_c[nc][1] = (double)g_planner.gen[i].c.c.y;
        g_rm_c[nc][2] = (double)g_planner.gen[i].c.r;
        nc++;
    }
    vp_lcm_rows(g_rm_xy, g_rm_rows, (size_t)np);
    for (int32_t i = 0; i < ne; i++) {
        g_rm_erows[i] = g_rm_e[i];
    }
    for (int32_t i = 0; i < nc; i++) {
        g_rm_crows[i] = g_rm_c[i];
    }
    m.utime = vp_lcm_utime_now();
    m.seq = ++d->roadmap_seq;
    m.map_seq = d->map_seq;
    m.diagram = d->diagram == VP_DIAGRAM_VORONOI ? VOROPLAN_PLAN_REQUEST_T_DIAGRAM_VORONOI
                                                 : VOROPLAN_PLAN_REQUEST_T_DIAGRAM_POWER;
    m.n_points = np;
    m.points = g_rm_rows;
    m.n_edges = ne;
    m.edges = g_rm_erows;
    m.n_circles = nc;
    m.circles = g_rm_crows;
    if (voroplan_roadmap_t_publish(d->lcm, d->ch.roadmap, &m) != 0) {
        fprintf(stderr, DAEMON_NAME ": publishing %s failed\n", d->ch.roadmap);
    }
}

/* publish g_path (STATUS_OK) or an empty path with a reason; t0: when the cause arrived */
static void publish_path(daemon_t *d, int8_t status, const char *reason, int32_t detection_seq, double t0)
{
    voroplan_path_t m;
    memset(&m, 0, sizeof m);
    m.utime = vp_lcm_utime_now();
    m.seq = ++d->path_seq;
    m.request_id = d->request_id;
    m.map_seq = d->map_seq; /* request_live(): the map the request names (or any map, MAP_ANY) */
    m.detection_seq = detection_seq;
    m.status = status;
    m.reason = (char *)(reason != NULL ? reason : "");
    if (status == VOROPLAN_PATH_T_STATUS_OK) {
        for (vp_idx_t i = 0; i < g_path.n; i++) {
            g_path_xy[i][0] = (double)g_path.pts[i].x;
            g_path_xy[i][1] = (double)g_path.pts[i].y;
        }
        vp_lcm_rows(g_path_xy, g_path_rows, g_path.n);
        m.n_points = (int32_t)g_path.n;
        m.points = g_path_rows;
        m.length = (double)g_path.length;
    }
    m.plan_us = vp_lcm_mono_us() - t0;
    if (voroplan_path_t_publish(d->lcm, d->ch.path, &m) != 0) {
        fprintf(stderr, DAEMON_NAME ": publishing %s failed\n", d->ch.path);
        return;
    }
    d->paths_published++;
    if (detection_seq >= 0) {
        d->last_latency_us = vp_lcm_mono_us() - t0;
    }
    if (!d->quiet) {
        if (status == VOROPLAN_PATH_T_STATUS_OK) {
            fprintf(stderr, DAEMON_NAME ": path %ld (request %ld, map %ld, detection %ld): %u points, %.3f m, %.0f us\n",
                    (long)m.seq, (long)m.request_id, (long)m.map_seq, (long)detection_seq, (unsigned)m.n_points,
                    m.length, m.plan_us);
        } else {
            fprintf(stderr, DAEMON_NAME ": path %ld (request %ld, detection %ld): none: %s\n", (long)m.seq,
                    (long)m.request_id, (long)detection_seq, m.reason);
        }
    }
}

void plan_and_publish(daemon_t *d, int32_t detection_seq, double t0)
{
    char reason[160];
    vp_err_t e;
    int8_t st;
    int yield;
    if (!request_live(d)) {
        return;
    }
    d->last_answer = detection_seq;
    d->req_answered = true;
    if (d->replaying || d->lcm == NULL) {
        return; /* the path is published once, at the end of the replay */
    }
    yield = fleet_fit_discs(d);
    if (yield != 0) {
        d->fleet.n_yields++;
        snprintf(reason, sizeof reason, "from [%.9g, %.9g]: yielding to robot %d (inside its disc while it moves)",
                 (double)d->cur.x, (double)d->cur.y, yield);
        publish_path(d, VOROPLAN_PATH_T_STATUS_NO_PATH, reason, detection_seq, t0);
        return;
    }
    e = vp_planner_plan(&g_planner, d->cur, d->goal, &d->opts, &g_path);
    if (e == VP_OK) {
        g_path.pts[0] = d->cur; /* the path starts where the robot stands, exactly */
        publish_path(d, VOROPLAN_PATH_T_STATUS_OK, "", detection_seq, t0);
        return;
    }
    switch (e) {
    case VP_ERR_NO_PATH: st = VOROPLAN_PATH_T_STATUS_NO_PATH; break;
    case VP_ERR_COLLISION: st = VOROPLAN_PATH_T_STATUS_NO_PATH; break;
    case VP_ERR_INVALID:
    case VP_ERR_OUTSIDE: st = VOROPLAN_PATH_T_STATUS_INVALID; break;
    case VP_ERR_CAPACITY: st = VOROPLAN_PATH_T_STATUS_CAPACITY; break;
    default: st = VOROPLAN_PATH_T_STATUS_ERROR; break;
    }
    snprintf(reason, sizeof reason, "from [%.9g, %.9g] to [%.9g, %.9g]: %s", (double)d->cur.x, (double)d->cur.y,
             (double)d->goal.x, (double)d->goal.y, vp_strerror(e));
    publish_path(d, st, reason, detection_seq, t0);
}

/* ---- the map --------------------------------------------------------------------------------- */

/* init, add, build: the planner holds exactly this map, or (on error) is not built */
static vp_err_t load_map(vp_planner_cfg_t cfg, const vp_obstacle_t *obst, size_t n)
{
    vp_err_t e = vp_planner_init(&g_planner, &cfg);
    for (size_t i = 0; i < n && e == VP_OK; i++) {
        e = vp_planner_add_obstacle(&g_planner, &obst[i]);
    }
    if (e == VP_OK) {
        e = vp_planner_build(&g_planner);
    }
    return e;
}

/* Replace the map with (cfg, obst[0..n)); on failure put the old one back. */
static vp_err_t rebuild_as(daemon_t *d, const vp_planner_cfg_t *cfg, const vp_obstacle_t *obst, size_t n)
{
    vp_planner_cfg_t old_cfg = g_planner.cfg;
    size_t n_old = d->have_map ? g_planner.n_obst : 0;
    vp_err_t e;
    memcpy(g_old, g_planner.obst, n_old * sizeof g_old[0]);
    e = load_map(*cfg, obst, n);
    if (e != VP_OK && d->have_map) {
        vp_err_t e2 = load_map(old_cfg, g_old, n_old);
        if (e2 != VP_OK) {
            fprintf(stderr, DAEMON_NAME ": the previous map could not be rebuilt (%s): no map\n", vp_strerror(e2));
            d->have_map = false;
        }
    }
    return e;
}

/* ---- requests and changes -------------------------------------------------------------------- */

/* the request is answered on the map held: it names this map (or any map) */
static bool request_live(const daemon_t *d)
{
    return d->have_request && d->have_map &&
           (d->req_map_seq == VOROPLAN_PLAN_REQUEST_T_MAP_ANY || d->req_map_seq == d->map_seq);
}

bool same_obstacle(const vp_obstacle_t *a, const vp_obstacle_t *b)
{
    if (a->id != b->id || a->shape != b->shape) {
        return false;
    }
    if (a->shape == VP_SHAPE_CIRCLE) {
        return a->circle.c.x == b->circle.c.x && a->circle.c.y == b->circle.c.y && a->circle.r == b->circle.r;
    }
    if (a->n_verts != b->n_verts || (a->shape != VP_SHAPE_POLYGON && a->circle.r != b->circle.r)) {
        return false; /* a wall (segment, capsule): its ends and its half-thickness circle.r */
    }
    for (int i = 0; i < a->n_verts; i++) {
        if (a->verts[i].x != b->verts[i].x || a->verts[i].y != b->verts[i].y) {
            return false;
        }
    }
    return true;
}

/* the change with this seq was the last one applied: it came again (its path was lost) */
static bool change_is_repeat(daemon_t *d, uint8_t kind, int32_t seq, int32_t id)
{
    return d->last_det_seq >= 0 && seq == d->last_det_seq && kind == d->last_det_kind && id == d->last_det_id;
}

static void change_seen(daemon_t *d, uint8_t kind, int32_t seq, int32_t id)
{
    if (d->last_det_seq >= 0 && seq > d->last_det_seq + 1) {
        d->changes_missed += (int64_t)seq - d->last_det_seq - 1; /* changes this daemon never heard */
    }
    d->last_det_seq = seq;
    d->last_det_id = id;
    d->last_det_kind = kind;
}

/* ---- handlers -------------------------------------------------------------------------------- */

void on_map(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    voroplan_map_t m;
    vp_lcm_error_t err;
    vp_planner_cfg_t cfg;
    size_t n = 0;
    vp_err_t e;
    if (vp_lcm_decode_map(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    vp_planner_cfg_default(&cfg);
    cfg.diagram = d->diagram;
    cfg.model = d->model;
    cfg.tolerance = d->tolerance;
    if (vp_lcm_map_from_msg(&m, &cfg, g_obst, VP_MAX_OBSTACLES, &n, &err) != VP_LCM_OK) {
        voroplan_map_t_decode_cleanup(&m);
        reject(d, channel, &err);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        if (fleet_id_reserved(d, g_obst[i].id)) {
            vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "map %ld: obstacle %ld: ids from %ld on are the fleet's robot discs",
                        (long)m.seq, (long)g_obst[i].id, (long)FLEET_DISC_ID_BASE);
            voroplan_map_t_decode_cleanup(&m);
            reject(d, channel, &err);
            return;
        }
    }
    if (!journal_log(d, VP_JREC_MAP, rb->data, rb->data_size, channel)) {
        voroplan_map_t_decode_cleanup(&m);
        return;
    }
    e = rebuild_as(d, &cfg, g_obst, n);
    if (e != VP_OK) {
        vp_lcm_fail(&err, kind_of(e), "map %ld: building %zu obstacles: %s; the previous map is kept", (long)m.seq, n,
                    vp_strerror(e));
        voroplan_map_t_decode_cleanup(&m);
        reject(d, channel, &err);
        return;
    }
    d->have_map = true;
    d->map_seq = m.seq;
    d->last_det_seq = -1;
    fleet_after_map(d);
    d->handled++;
    voroplan_map_t_decode_cleanup(&m);
    if (!d->quiet) {
        fprintf(stderr, DAEMON_NAME ": %smap %ld: %zu obstacles, built (%s diagram) in %.0f us\n",
                d->replaying ? "replay: " : "", (long)d->map_seq, n,
                d->diagram == VP_DIAGRAM_VORONOI ? "voronoi" : "power", vp_lcm_mono_us() - t0);
    }
    if (d->have_request && !request_live(d) && d->req_answered) {
        /* the request was answered on another map: it is over, never answered on this one */
        d->requests_dropped++;
        d->have_request = false;
        if (!d->quiet) {
            fprintf(stderr, DAEMON_NAME ": request %ld (map %ld) ended by map %ld\n", (long)d->request_id,
                    (long)d->req_map_seq, (long)d->map_seq);
        }
    }
    publish_roadmap(d);
    plan_and_publish(d, -1, t0); /* a request waiting for this map, or one for any map */
    journal_after(d);
}

/* Shared by detection and move: add ob (the map stays built). */
vp_err_t add_built(const vp_obstacle_t *ob)
{
    vp_err_t e = vp_planner_add_obstacle(&g_planner, ob);
    if (e == VP_OK && !g_planner.built) {
        e = vp_planner_build(&g_planner); /* the library left it unbuilt: make it whole again */
    }
    return e;
}

vp_err_t remove_built(int32_t id)
{
    vp_err_t e = vp_planner_remove_obstacle(&g_planner, id);
    if (e == VP_OK && !g_planner.built) {
        e = vp_planner_build(&g_planner);
    }
    return e;
}

static void answer_repeat(daemon_t *d, int32_t seq, vp_vec2_t pos, double t0)
{
    /* the sensor sent it again (its path was lost, or it restarted): the same replan, nothing applied */
    d->handled++;
    d->duplicates++;
    d->cur = pos;
    d->have_pose = true;
    plan_and_publish(d, seq, t0);
}

void on_detection(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    voroplan_detection_t m;
    vp_lcm_error_t err;
    vp_obstacle_t ob;
    vp_vec2_t pos;
    double heading;
    vp_idx_t k;
    vp_err_t e;
    if (vp_lcm_decode_detection(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    if (vp_lcm_detection_from_msg(&m, &pos, &heading, &ob, &err) != VP_LCM_OK) {
        voroplan_detection_t_decode_cleanup(&m);
        reject(d, channel, &err);
        return;
    }
    voroplan_detection_t_decode_cleanup(&m);
    if (fleet_id_reserved(d, ob.id)) {
        vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "detection %ld: obstacle %ld: ids from %ld on are the fleet's robot discs",
                    (long)m.seq, (long)ob.id, (long)FLEET_DISC_ID_BASE);
        reject(d, channel, &err);
        return;
    }
    if (!d->have_map) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "detection %ld (obstacle %ld): no map yet", (long)m.seq, (long)ob.id);
        reject(d, channel, &err);
        return;
    }
    k = vp_planner_find_obstacle(&g_planner, ob.id);
    if (change_is_repeat(d, VP_JREC_DETECTION, m.seq, ob.id)) {
        answer_repeat(d, m.seq, pos, t0); /* sent again (its path was lost): answered, not journaled again */
        return;
    }
    if (k != VP_NONE && same_obstacle(&g_planner.obst[k], &ob)) {
        /* an obstacle known exactly so, in a new detection: nothing added, but its pose and its path are
         * new, so it is journaled like a change (regress_journal_known_detection: before, a daemon
         * killed after answering one published, once restarted, the older path from the older pose) */
        if (!journal_log(d, VP_JREC_DETECTION, rb->data, rb->data_size, channel)) {
            return;
        }
        change_seen(d, VP_JREC_DETECTION, m.seq, ob.id);
        answer_repeat(d, m.seq, pos, t0);
        journal_after(d);
        return;
    }
    if (k != VP_NONE) {
        vp_lcm_fail(&err, VP_LCM_REJ_DUPLICATE, "detection %ld: obstacle %ld: %s; map unchanged", (long)m.seq,
                    (long)ob.id, vp_strerror(VP_ERR_DUPLICATE));
        reject(d, channel, &err);
        return;
    }
    if (!journal_log(d, VP_JREC_DETECTION, rb->data, rb->data_size, channel)) {
        return;
    }
    e = add_built(&ob);
    if (e != VP_OK) {
        vp_lcm_fail(&err, kind_of(e), "detection %ld: obstacle %ld: %s; map unchanged", (long)m.seq, (long)ob.id,
                    vp_strerror(e));
        reject(d, channel, &err);
        return;
    }
    d->handled++;
    d->cur = pos;
    d->have_pose = true;
    change_seen(d, VP_JREC_DETECTION, m.seq, ob.id);
    if (!d->quiet && !d->replaying) {
        fprintf(stderr, DAEMON_NAME ": detection %ld: obstacle %ld added at [%.3f, %.3f] (%u obstacles)\n", (long)m.seq,
                (long)ob.id, (double)pos.x, (double)pos.y, (unsigned)g_planner.n_obst);
    }
    plan_and_publish(d, m.seq, t0);
    publish_roadmap(d);
    journal_after(d);
}

void on_forget(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    voroplan_forget_t m;
    vp_lcm_error_t err;
    vp_vec2_t pos;
    double heading;
    int32_t id;
    vp_err_t e;
    if (vp_lcm_decode_forget(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    voroplan_forget_t_decode_cleanup(&m);
    if (vp_lcm_forget_from_msg(&m, &pos, &heading, &id, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    if (fleet_id_reserved(d, id)) {
        vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "forget %ld: obstacle %ld: ids from %ld on are the fleet's robot discs",
                    (long)m.seq, (long)id, (long)FLEET_DISC_ID_BASE);
        reject(d, channel, &err);
        return;
    }
    if (!d->have_map) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "forget %ld (obstacle %ld): no map yet", (long)m.seq, (long)id);
        reject(d, channel, &err);
        return;
    }
    if (change_is_repeat(d, VP_JREC_FORGET, m.seq, id)) {
        answer_repeat(d, m.seq, pos, t0);
        return;
    }
    if (vp_planner_find_obstacle(&g_planner, id) == VP_NONE) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "forget %ld: obstacle %ld is not in the map", (long)m.seq, (long)id);
        reject(d, channel, &err);
        return;
    }
    if (!journal_log(d, VP_JREC_FORGET, rb->data, rb->data_size, channel)) {
        return;
    }
    e = remove_built(id);
    if (e != VP_OK) {
        vp_lcm_fail(&err, kind_of(e), "forget %ld: obstacle %ld: %s; map unchanged", (long)m.seq, (long)id,
                    vp_strerror(e));
        reject(d, channel, &err);
        return;
    }
    d->handled++;
    d->cur = pos;
    d->have_pose = true;
    change_seen(d, VP_JREC_FORGET, m.seq, id);
    if (!d->quiet && !d->replaying) {
        fprintf(stderr, DAEMON_NAME ": forget %ld: obstacle %ld removed (%u obstacles)\n", (long)m.seq, (long)id,
                (unsigned)g_planner.n_obst);
    }
    plan_and_publish(d, m.seq, t0);
    publish_roadmap(d);
    journal_after(d);
}

void on_move(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    voroplan_move_t m;
    vp_lcm_error_t err;
    vp_obstacle_t ob, old;
    vp_vec2_t pos;
    double heading;
    int32_t old_id;
    vp_idx_t k;
    vp_err_t e;
    if (vp_lcm_decode_move(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    if (vp_lcm_move_from_msg(&m, &pos, &heading, &old_id, &ob, &err) != VP_LCM_OK) {
        voroplan_move_t_decode_cleanup(&m);
        reject(d, channel, &err);
        return;
    }
    voroplan_move_t_decode_cleanup(&m);
    if (fleet_id_reserved(d, ob.id) || fleet_id_reserved(d, old_id)) {
        vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "move %ld: obstacle %ld -> %ld: ids from %ld on are the fleet's robot discs",
                    (long)m.seq, (long)old_id, (long)ob.id, (long)FLEET_DISC_ID_BASE);
        reject(d, channel, &err);
        return;
    }
    if (!d->have_map) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "move %ld (obstacle %ld): no map yet", (long)m.seq, (long)old_id);
        reject(d, channel, &err);
        return;
    }
    if (change_is_repeat(d, VP_JREC_MOVE, m.seq, ob.id)) {
        answer_repeat(d, m.seq, pos, t0);
        return;
    }
    k = vp_planner_find_obstacle(&g_planner, old_id);
    if (k == VP_NONE) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "move %ld: obstacle %ld is not in the map", (long)m.seq, (long)old_id);
        reject(d, channel, &err);
        return;
    }
    if (ob.id != old_id && vp_planner_find_obstacle(&g_planner, ob.id) != VP_NONE) {
        vp_lcm_fail(&err, VP_LCM_REJ_DUPLICATE, "move %ld: new obstacle %ld: %s; map unchanged", (long)m.seq,
                    (long)ob.id, vp_strerror(VP_ERR_DUPLICATE));
        reject(d, channel, &err);
        return;
    }
    if (!journal_log(d, VP_JREC_MOVE, rb->data, rb->data_size, channel)) {
        return;
    }
    old = g_planner.obst[k];
    e = remove_built(old_id);
    if (e == VP_OK) {
        e = add_built(&ob);
        if (e != VP_OK && add_built(&old) != VP_OK) { /* put the old one back: the map unchanged */
            fprintf(stderr, DAEMON_NAME ": move %ld: obstacle %ld could not be put back: rebuilding\n", (long)m.seq,
                    (long)old_id);
            if (vp_planner_build(&g_planner) != VP_OK) {
                d->have_map = false;
            }
        }
    }
    if (e != VP_OK) {
        vp_lcm_fail(&err, kind_of(e), "move %ld: obstacle %ld -> %ld: %s; map unchanged", (long)m.seq, (long)old_id,
                    (long)ob.id, vp_strerror(e));
        reject(d, channel, &err);
        return;
    }
    d->handled++;
    d->cur = pos;
    d->have_pose = true;
    change_seen(d, VP_JREC_MOVE, m.seq, ob.id);
    if (!d->quiet && !d->replaying) {
        fprintf(stderr, DAEMON_NAME ": move %ld: obstacle %ld -> %ld (%u obstacles)\n", (long)m.seq, (long)old_id,
                (long)ob.id, (unsigned)g_planner.n_obst);
    }
    plan_and_publish(d, m.seq, t0);
    publish_roadmap(d);
    journal_after(d);
}

void on_plan_request(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    voroplan_plan_request_t m;
    vp_lcm_error_t err;
    vp_vec2_t start, goal;
    vp_diagram_t diagram;
    uint8_t buf[128];
    int n;
    if (vp_lcm_decode_plan_request(rb->data, rb->data_size, &m, &err) != VP_LCM_OK ||
        vp_lcm_plan_request_from_msg(&m, &start, &goal, &diagram, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    voroplan_plan_request_t_decode_cleanup(&m);
    if ((m.flags & VOROPLAN_PLAN_REQUEST_T_FLAG_FROM_POSE) != 0) {
        if (!d->have_pose) {
            vp_lcm_fail(&err, VP_LCM_REJ_STATE, "plan_request %ld: FLAG_FROM_POSE: no pose known yet",
                        (long)m.request_id);
            reject(d, channel, &err);
            return;
        }
        start = d->cur;
    }
    /* journaled as resolved: the start it plans from, no flags (the replay needs no pose_t) */
    m.start[0] = (double)start.x;
    m.start[1] = (double)start.y;
    m.flags = 0;
    n = voroplan_plan_request_t_encode(buf, 0, (int)sizeof buf, &m);
    if (n < 0 || !journal_log(d, VP_JREC_REQUEST, buf, (size_t)n, channel)) {
        if (n < 0) {
            vp_lcm_fail(&err, VP_LCM_REJ_STATE, "plan_request %ld: cannot encode it for the journal",
                        (long)m.request_id);
            reject(d, channel, &err);
        }
        return;
    }
    if (d->have_map && diagram != d->diagram) {
        vp_planner_cfg_t cfg = g_planner.cfg;
        size_t nob = g_planner.n_obst;
        vp_err_t e;
        memcpy(g_obst, g_planner.obst, nob * sizeof g_obst[0]);
        cfg.diagram = diagram;
        e = rebuild_as(d, &cfg, g_obst, nob);
        if (e != VP_OK) {
            vp_lcm_fail(&err, kind_of(e), "plan_request %ld: rebuilding the map in the %s diagram: %s",
                        (long)m.request_id, diagram == VP_DIAGRAM_VORONOI ? "voronoi" : "power", vp_strerror(e));
            reject(d, channel, &err);
            return;
        }
        d->diagram = diagram;
        publish_roadmap(d);
    }
    if (!d->have_request || m.request_id != d->request_id) {
        d->last_det_seq = -1; /* another client run: its change numbers start again */
        d->req_answered = false;
    }
    d->diagram = diagram;
    d->have_request = true;
    d->request_id = m.request_id;
    d->req_map_seq = m.map_seq;
    d->goal = goal;
    d->cur = start;
    d->have_pose = true;
    d->handled++;
    if (!request_live(d)) {
        if (d->have_map) {
            d->maps_missed++; /* the map it names was lost, or is late: it waits for it */
        }
        if (!d->quiet) {
            fprintf(stderr, DAEMON_NAME ": plan_request %ld waits for map %ld (held: %s %ld)\n", (long)m.request_id,
                    (long)m.map_seq, d->have_map ? "map" : "none", (long)d->map_seq);
        }
        return;
    }
    plan_and_publish(d, -1, t0);
    journal_after(d);
}

static void on_pose(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    voroplan_pose_t m;
    vp_lcm_error_t err;
    vp_vec2_t pos;
    double heading;
    if (vp_lcm_decode_pose(rb->data, rb->data_size, &m, &err) != VP_LCM_OK ||
        vp_lcm_pose_from_msg(&m, "pose", &pos, &heading, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    voroplan_pose_t_decode_cleanup(&m);
    d->cur = pos;
    d->have_pose = true;
    d->handled++;
}

/* ---- main ------------------------------------------------------------------------------------ */

int main(int argc, char **argv)
{
    static daemon_t d;
    const char *url = NULL, *prefix = VP_LCM_DEFAULT_PREFIX;
    const char *chan_args[16];
    int n_chan = 0;
    double hz = 5.0, exit_after = 0.0, t_start, next_status;
    struct sigaction sa;
    lcm_subscription_t *subs[6];
    long recv_buf = VP_LCM_RECV_BUF_DEFAULT;
    bool check_only = false, prefix_given = false;
    int64_t udp_drops;
    char fleet_prefix[FLEET_BASE_MAX + 16];
    char url_buf[1024];

    memset(&d, 0, sizeof d);
    vp_plan_opts_default(&d.opts);
    d.diagram = VP_DIAGRAM_POWER;
    {
        vp_planner_cfg_t c0;
        vp_planner_cfg_default(&c0);
        d.model = c0.model;
        d.tolerance = c0.tolerance;
    }
    d.last_det_seq = -1;
    d.last_answer = -1;
    d.journal_batch = 1;
    d.journal_max = 64u * 1024u * 1024u;
    d.jn.fd = -1;
    snprintf(d.fleet.base, sizeof d.fleet.base, "VOROPLAN_R");
    d.fleet.margin = 0.25;
    d.fleet.timeout_us = 1e6;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--fleet") == 0 || strcmp(a, "--fleet-base") == 0 || strcmp(a, "--fleet-margin") == 0 ||
                   strcmp(a, "--fleet-timeout") == 0) {
            char *end;
            double x;
            if (v == NULL) {
                fprintf(stderr, DAEMON_NAME ": %s needs a value (see --help)\n", a);
                return 2;
            }
            i++;
            if (strcmp(a, "--fleet-base") == 0) {
                size_t len = strlen(v);
                bool ok = len > 0 && len < FLEET_BASE_MAX;
                for (size_t j = 0; ok && j < len; j++) {
                    ok = (v[j] >= 'A' && v[j] <= 'Z') || (v[j] >= 'a' && v[j] <= 'z') || (v[j] >= '0' && v[j] <= '9') ||
                         v[j] == '_';
                }
                if (!ok) {
                    fprintf(stderr, DAEMON_NAME ": --fleet-base: 1..%d of A-Z a-z 0-9 _ (got '%s')\n",
                            FLEET_BASE_MAX - 1, v);
                    return 2;
                }
                snprintf(d.fleet.base, sizeof d.fleet.base, "%s", v);
                continue;
            }
            x = strtod(v, &end);
            if (*end != '\0' || !isfinite(x) || x < 0.0 || (strcmp(a, "--fleet") == 0 && (x < 1.0 || x > FLEET_MAX_ROBOTS || x != floor(x))) ||
                (strcmp(a, "--fleet-timeout") == 0 && !(x > 0.0)) || x > 1e6) {
                fprintf(stderr, DAEMON_NAME ": %s: %s (got '%s')\n", a,
                        strcmp(a, "--fleet") == 0 ? "a robot id 1..99" : strcmp(a, "--fleet-margin") == 0 ? "metres >= 0" : "seconds > 0", v);
                return 2;
            }
            if (strcmp(a, "--fleet") == 0) {
                d.fleet.id = (int)x;
            } else if (strcmp(a, "--fleet-margin") == 0) {
                d.fleet.margin = x;
            } else {
                d.fleet.timeout_us = x * 1e6;
            }
        } else if (strcmp(a, "--quiet") == 0) {
            d.quiet = true;
        } else if (strcmp(a, "--no-shortcut") == 0) {
            d.opts.shortcut = false;
        } else if (strcmp(a, "--journal-check") == 0) {
            check_only = true;
        } else if (v == NULL && (strcmp(a, "--lcm-url") == 0 || strcmp(a, "--prefix") == 0 ||
                                 strcmp(a, "--channel") == 0 || strcmp(a, "--status-hz") == 0 ||
                                 strcmp(a, "--diagram") == 0 || strcmp(a, "--exit-after") == 0 ||
                                 strcmp(a, "--journal") == 0 || strcmp(a, "--journal-batch") == 0 ||
                                 strcmp(a, "--journal-max-bytes") == 0 || strcmp(a, "--recv-buf") == 0)) {
            fprintf(stderr, DAEMON_NAME ": %s needs a value (see --help)\n", a);
            return 2;
        } else if (strcmp(a, "--lcm-url") == 0) {
            url = argv[++i];
        } else if (strcmp(a, "--journal") == 0) {
            d.journal_path = argv[++i];
        } else if (strcmp(a, "--journal-batch") == 0 || strcmp(a, "--journal-max-bytes") == 0 ||
                   strcmp(a, "--recv-buf") == 0) {
            char *end;
            unsigned long long x;
            bool is_batch = strcmp(a, "--journal-batch") == 0, is_recv = strcmp(a, "--recv-buf") == 0;
            errno = 0;
            x = strtoull(argv[++i], &end, 10);
            if (*end != '\0' || errno != 0 || argv[i][0] == '-' || x == 0 || x > (1ull << 40) ||
                (is_batch && x > 1000000ull) || (is_recv && x > 1ull << 30)) {
                fprintf(stderr, DAEMON_NAME ": %s: must be a whole number in 1..%llu (got '%s')\n", a,
                        is_batch ? 1000000ull : is_recv ? 1ull << 30 : 1ull << 40, argv[i]);
                return 2;
            }
            if (is_recv) {
                recv_buf = (long)x;
            } else if (is_batch) {
                d.journal_batch = (unsigned)x;
            } else {
                d.journal_max = (uint64_t)x;
            }
        } else if (strcmp(a, "--prefix") == 0) {
            prefix = argv[++i];
            prefix_given = true;
        } else if (strcmp(a, "--channel") == 0) {
            if (n_chan == 16) {
                fprintf(stderr, DAEMON_NAME ": too many --channel options\n");
                return 2;
            }
            chan_args[n_chan++] = argv[++i];
        } else if (strcmp(a, "--status-hz") == 0 || strcmp(a, "--exit-after") == 0) {
            char *end;
            double x = strtod(argv[++i], &end);
            if (*end != '\0' || !isfinite(x) || !(x > 0.0)) {
                fprintf(stderr, DAEMON_NAME ": %s: must be a number > 0 (got '%s')\n", a, argv[i]);
                return 2;
            }
            if (a[2] == 's') {
                hz = x;
            } else {
                exit_after = x;
            }
        } else if (strcmp(a, "--path") == 0 || strcmp(a, "--clearance") == 0) {
            if (v == NULL) {
                fprintf(stderr, DAEMON_NAME ": %s needs a value (see --help)\n", a);
                return 2;
            }
            i++;
            if (strcmp(a, "--clearance") == 0) {
                char *end;
                double x = strtod(v, &end);
                if (*end != '\0' || !isfinite(x) || x < 0.0 || x > 1e6) {
                    fprintf(stderr, DAEMON_NAME ": --clearance: metres in 0..1e6 (got '%s')\n", v);
                    return 2;
                }
                d.opts.clearance = (vp_real)x;
            } else if (!vp_path_kind_parse(v, &d.opts.path)) {
                fprintf(stderr, DAEMON_NAME ": --path: " VP_PATH_KIND_NAMES " (got '%s')\n", v);
                return 2;
            }
        } else if (strcmp(a, "--model") == 0 || strcmp(a, "--tolerance") == 0) {
            if (v == NULL) {
                fprintf(stderr, DAEMON_NAME ": %s needs a value (see --help)\n", a);
                return 2;
            }
            i++;
            if (strcmp(a, "--tolerance") == 0) {
                char *end;
                double x = strtod(v, &end);
                if (end == v || *end != '\0' || !isfinite(x) || !(x > 0.0) || x > 1000.0) {
                    fprintf(stderr, DAEMON_NAME ": --tolerance: metres in (0, 1000] (got '%s')\n", v);
                    return 2;
                }
                d.tolerance = (vp_real)x;
            } else if (strcmp(v, "cover") == 0) {
                d.model = VP_MODEL_COVER;
            } else if (strcmp(v, "circumscribed") == 0) {
                d.model = VP_MODEL_CIRCUMSCRIBED;
            } else {
                fprintf(stderr, DAEMON_NAME ": --model: cover or circumscribed (got '%s')\n", v);
                return 2;
            }
        } else if (strcmp(a, "--diagram") == 0) {
            i++;
            if (strcmp(argv[i], "power") == 0) {
                d.diagram = VP_DIAGRAM_POWER;
            } else if (strcmp(argv[i], "voronoi") == 0) {
                d.diagram = VP_DIAGRAM_VORONOI;
            } else {
                fprintf(stderr, DAEMON_NAME ": --diagram: power or voronoi (got '%s')\n", argv[i]);
                return 2;
            }
        } else {
            fprintf(stderr, DAEMON_NAME ": unknown argument '%s' (see --help)\n", a);
            return 2;
        }
    }
    if (d.fleet.id > 0 && !prefix_given) {
        snprintf(fleet_prefix, sizeof fleet_prefix, "%s%d_", d.fleet.base, d.fleet.id);
        prefix = fleet_prefix; /* robot k's own channels: <base><k>_<KIND> */
    }
    if (!vp_lcm_channels_default(&d.ch, prefix)) {
        fprintf(stderr, DAEMON_NAME ": --prefix: too long\n");
        return 2;
    }
    for (int i = 0; i < n_chan; i++) {
        if (!vp_lcm_channels_set(&d.ch, chan_args[i], stderr)) {
            return 2;
        }
    }
    d.status_period_us = 1e6 / hz;
    d.exit_after_us = exit_after * 1e6;
    if (check_only) {
        if (d.journal_path == NULL) {
            fprintf(stderr, DAEMON_NAME ": --journal-check needs --journal FILE\n");
            return 2;
        }
        return journal_start(&d, true);
    }
    if (!vp_lcm_url_with_recv_buf(url, recv_buf, url_buf, sizeof url_buf)) {
        fprintf(stderr, DAEMON_NAME ": --lcm-url: too long\n");
        return 2;
    }

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);

    if (d.journal_path != NULL && journal_start(&d, false) != 0) {
        return 1;
    }
    d.lcm = lcm_create(url_buf);
    if (d.lcm == NULL) {
        fprintf(stderr, DAEMON_NAME ": cannot start LCM on %s (is there a multicast route? see README.md)\n", url_buf);
        vp_journal_close(&d.jn);
        return 1;
    }
    subs[0] = lcm_subscribe(d.lcm, d.ch.map, on_map, &d);
    subs[1] = lcm_subscribe(d.lcm, d.ch.detection, on_detection, &d);
    subs[2] = lcm_subscribe(d.lcm, d.ch.plan_request, on_plan_request, &d);
    subs[3] = lcm_subscribe(d.lcm, d.ch.pose, on_pose, &d);
    subs[4] = lcm_subscribe(d.lcm, d.ch.forget, on_forget, &d);
    subs[5] = lcm_subscribe(d.lcm, d.ch.move, on_move, &d);
    for (int i = 0; i < 6; i++) {
        if (subs[i] == NULL) {
            fprintf(stderr, DAEMON_NAME ": subscribing failed\n");
            lcm_destroy(d.lcm);
            return 1;
        }
        lcm_subscription_set_queue_capacity(subs[i], 4096);
    }
    if (d.fleet.id > 0 && fleet_subscribe(&d) != 0) {
        lcm_destroy(d.lcm);
        return 1;
    }
    if (!d.quiet) {
        fprintf(stderr, DAEMON_NAME ": listening on %s (%s, %s, %s, %s, %s, %s); publishing %s, %s, %s\n", url_buf,
                d.ch.map, d.ch.detection, d.ch.forget, d.ch.move, d.ch.plan_request, d.ch.pose, d.ch.path,
                d.ch.roadmap, d.ch.status);
    }
    if (d.have_map) { /* what the replayed journal gave: the roadmap and the path it would have published */
        double t0 = vp_lcm_mono_us();
        publish_roadmap(&d);
        plan_and_publish(&d, d.last_answer, t0);
    }
    t_start = vp_lcm_mono_us();
    next_status = t_start;
    while (!g_stop) {
        double now = vp_lcm_mono_us();
        int wait_ms;
        if (now >= next_status) {
            publish_status(&d);
            next_status += d.status_period_us;
            if (next_status < now) {
                next_status = now + d.status_period_us;
            }
        }
        fleet_tick(&d, now);
        if (d.exit_after_us > 0.0 && now - t_start >= d.exit_after_us) {
            fprintf(stderr, DAEMON_NAME ": --exit-after reached\n");
            break;
        }
        wait_ms = (int)((next_status - now) / 1000.0) + 1;
        if (wait_ms > 100) {
            wait_ms = 100;
        }
        {
            int got = lcm_handle_timeout(d.lcm, wait_ms);
            if (got < 0 && errno != EINTR && !g_stop) {
                fprintf(stderr, DAEMON_NAME ": lcm_handle_timeout failed\n");
                break;
            }
            if (got == 0 && d.journal_on && d.jn.unsynced > 0) { /* --journal-batch: idle, so sync now */
                char msg[VP_LCM_REASON_MAX];
                if (vp_journal_sync(&d.jn, msg, sizeof msg) != 0) {
                    fprintf(stderr, DAEMON_NAME ": journal: %s\n", msg);
                }
            }
        }
    }
    publish_status(&d);
    vp_journal_close(&d.jn);
    for (int i = 0; i < 6; i++) {
        lcm_unsubscribe(d.lcm, subs[i]);
    }
    udp_drops = vp_lcm_udp_drops(); /* before the sockets close */
    lcm_destroy(d.lcm);
    fprintf(stderr,
            DAEMON_NAME ": exit: %lld handled, %lld rejected, %lld paths published, %lld duplicates answered, "
                        "%lld maps missed, %lld journal records written; fleet: %lld shared applied, %lld known, %lld clashes, "
                        "%lld poses (update+replan mean %.0f us, max %.0f us), %lld timeouts, %lld poses received, %lld snapshots sent, %lld yields\n",
            (long long)d.handled, (long long)rejected_total(&d), (long long)d.paths_published,
            (long long)d.duplicates, (long long)d.maps_missed, (long long)d.jn.written, (long long)d.fleet.n_applied,
            (long long)d.fleet.n_known, (long long)d.fleet.n_clashes, (long long)d.fleet.n_poses,
            d.fleet.n_poses > 0 ? d.fleet.pose_us_sum / (double)d.fleet.n_poses : 0.0, d.fleet.pose_us_max,
            (long long)d.fleet.n_timeouts, (long long)d.fleet.n_pose_msgs, (long long)d.fleet.n_snapshots,
            (long long)d.fleet.n_yields);
    fprintf(stderr, DAEMON_NAME ": exit: the kernel dropped %lld UDP datagrams at its sockets (-1: unknown)\n",
            (long long)udp_drops);
    return 0;
}
