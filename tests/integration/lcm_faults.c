/* lcm_faults: vp_daemon --journal under kill -9, and its journal under truncation and bit flips.
 * Usage: lcm_faults DAEMON URL SCENARIO.json WORKDIR KILLS CORRUPTIONS SEED [BATCH [KNOWN]]
 * (BATCH: the daemon's --journal-batch, default 1; a process kill loses nothing with any batch.
 * KNOWN: the share of the changes that are detections of an obstacle the map holds exactly so, with
 * a new seq and pose, default 0.15: nothing to add, answered by a path from the new pose)
 *
 * Phase 1 (kills): one client (a map, one request, then detections, removals, moves and detections of
 * obstacles known already, each from a
 * pose on the last answered path, as a robot that follows it) against a daemon with a journal (small
 * --journal-max-bytes, so that snapshots and new journal files happen during the run). KILLS times:
 * a few changes are sent and answered, one more is sent and the daemon is killed with SIGKILL at
 * once (a third of the time) or after a random 0-15 ms (cubed: most short): before, while or after it
 * reads, journals, applies and answers the change; one restart in five is itself killed 0-20 ms after
 * it starts (during the replay). It is restarted on the same journal. After each restart:
 *   - the path the daemon publishes from the replayed journal answers the last change it had
 *     answered, or the one in flight (never an earlier one), and is bit-identical to the library's
 *     own plan (this process, a fresh build) on the map of every change up to that one, from that
 *     change's pose;
 *   - the roadmap it publishes with it is that map: the same generator circles and diagram points
 *     as the library's fresh build, bit for bit (as sets), and as many edges;
 *   - its status_t: the model's obstacle count, journal_replayed >= 1, journal_dropped <= 1, nothing
 *     rejected; between restarts journal_written grows by one record per change applied (+ at most
 *     one snapshot each);
 *   - the change in flight is sent again (as a sensor does): its path is again the library's plan,
 *     whether the daemon had journaled it (answered as a repeat) or not (applied now).
 * Every answered path along the way is compared the same way.
 * Phase 2 (corruptions): the journal left by phase 1, CORRUPTIONS times truncated at a random byte or
 * with 1-3 random bits flipped, replayed with `DAEMON --journal COPY --journal-check`: it must exit 0
 * (no crash), replay exactly the records before the first damaged byte (the record boundaries come
 * from this program's own walk of the file), and recover the state of that prefix (its "state crc"
 * equals that of the undamaged prefix replayed alone).
 * Phase 3: the daemon itself started on a journal with a torn tail (one warning line naming the
 * offset, the file cut back to its valid prefix), on one with a corrupt first record and on one with
 * a corrupt record in the middle (one warning line naming its offset, the file kept as FILE.bad, a
 * new journal holding the state of the valid prefix); each time its status_t journal_replayed,
 * journal_dropped and journal_written are checked.
 * Exit 0 on success, 1 with one line per failure; every wait has a timeout. Prints times and counts. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include "voroplan/voroplan.h"
#include "lcm_it.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"
#include "vp_scenario.h"

#define REQ 4242
#define MAX_MODEL 2048
#define MAX_PATHS 4096

typedef struct {
    int32_t req, det, map_seq, n;
    int8_t status;
    double (*pts)[2];
} got_path_t;

typedef struct change_s change_t;

static lcm_t *g_lcm;
static vp_lcm_channels_t g_ch;
static bool g_have_st;
static voroplan_status_t g_st;
static got_path_t g_paths[MAX_PATHS];
static int g_npaths;
static int g_fail;
static vp_scenario_t g_scn;
static vp_planner_t g_ref;
static vp_path_t g_refpath;
static vp_obstacle_t g_model[MAX_MODEL];
static size_t g_nmodel;
static const char *g_daemon, *g_url, *g_work;
static char g_journal[1024];
static unsigned g_seed;
static const char *g_batch = "1";
static char g_tag[40] = "1"; /* in the file names: the batch, + "k" with KNOWN (tests run in parallel) */
static double g_known = 0.15; /* share of the changes that are detections of an obstacle known already */
/* the last roadmap_t received (the daemon's whole map: circles and diagram points) */
static double (*g_rm_circ)[3], (*g_rm_pts)[2];
static int32_t g_rm_nc, g_rm_np, g_rm_ne;
static long g_rm_count;
/* the pose of the last answered change and the library's path from it (the next pose is on it) */
static vp_vec2_t g_pose;
static vp_vec2_t g_lastref[VP_MAX_PATH];
static size_t g_lastref_n;

static void fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void fail(const char *fmt, ...)
{
    va_list ap;
    printf("lcm_faults: FAIL: ");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
    g_fail++;
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    (void)ch;
    (void)u;
    if (lcm_it_status(rb, &g_st)) {
        g_have_st = true;
    }
}

static void on_path(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    vp_lcm_error_t e;
    voroplan_path_t m;
    (void)ch;
    (void)u;
    if (g_npaths < MAX_PATHS && vp_lcm_decode_path(rb->data, rb->data_size, &m, &e) == VP_LCM_OK) {
        got_path_t *p = &g_paths[g_npaths++];
        p->req = m.request_id;
        p->det = m.detection_seq;
        p->map_seq = m.map_seq;
        p->status = m.status;
        p->n = m.n_points;
        p->pts = malloc((size_t)(m.n_points > 0 ? m.n_points : 1) * sizeof *p->pts);
        for (int32_t i = 0; i < m.n_points; i++) {
            p->pts[i][0] = m.points[i][0];
            p->pts[i][1] = m.points[i][1];
        }
        voroplan_path_t_decode_cleanup(&m);
    }
}

static void on_roadmap(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    vp_lcm_error_t e;
    voroplan_roadmap_t m;
    (void)ch;
    (void)u;
    if (vp_lcm_decode_roadmap(rb->data, rb->data_size, &m, &e) != VP_LCM_OK) {
        return;
    }
    free(g_rm_circ);
    free(g_rm_pts);
    g_rm_circ = malloc((size_t)(m.n_circles > 0 ? m.n_circles : 1) * sizeof *g_rm_circ);
    g_rm_pts = malloc((size_t)(m.n_points > 0 ? m.n_points : 1) * sizeof *g_rm_pts);
    for (int32_t i = 0; i < m.n_circles; i++) {
        memcpy(g_rm_circ[i], m.circles[i], sizeof g_rm_circ[i]);
    }
    for (int32_t i = 0; i < m.n_points; i++) {
        memcpy(g_rm_pts[i], m.points[i], sizeof g_rm_pts[i]);
    }
    g_rm_nc = m.n_circles;
    g_rm_np = m.n_points;
    g_rm_ne = m.n_edges;
    g_rm_count++;
    voroplan_roadmap_t_decode_cleanup(&m);
}

static double now_s(void)
{
    return vp_lcm_mono_us() / 1e6;
}

/* the first path from index *from on for (req, det): its index, or -1 after timeout_s */
static int wait_path(int *from, int32_t req, int32_t det, double timeout_s)
{
    double end = now_s() + timeout_s;
    for (;;) {
        for (; *from < g_npaths; (*from)++) {
            if (g_paths[*from].req == req && (det == -2 || g_paths[*from].det == det)) {
                return (*from)++;
            }
        }
        if (now_s() > end) {
            return -1;
        }
        lcm_handle_timeout(g_lcm, 5);
    }
}

static void send_change(const change_t *c);

/* wait for the path of change c, sending it again every 0.5 s (as a sensor does: UDP may drop it) */
static int wait_change(int *from, const change_t *c, int32_t seq, double timeout_s)
{
    double end = now_s() + timeout_s;
    int k = -1;
    while (k < 0 && now_s() < end) {
        k = wait_path(from, REQ, seq, 0.5);
        if (k < 0) {
            send_change(c);
        }
    }
    return k;
}

/* take what is still on the wire from a killed daemon (a late status or path), so that none of it is
 * taken for the new daemon's */
static void drain(void)
{
    int n = g_npaths;
    double quiet_until = now_s() + 0.05;
    while (now_s() < quiet_until) {
        lcm_handle_timeout(g_lcm, 5);
        if (g_npaths != n) {
            n = g_npaths;
            quiet_until = now_s() + 0.05;
        }
    }
    g_have_st = false;
}

/* ---- the daemon ------------------------------------------------------------------------------ */

static pid_t spawn_daemon(void)
{
    char log[1100];
    pid_t pid;
    snprintf(log, sizeof log, "%s/faults_daemon%s.log", g_work, g_tag);
    pid = fork();
    if (pid == 0) {
        int fd = open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
            dup2(fd, 2);
            close(fd);
        }
        execl(g_daemon, g_daemon, "--lcm-url", g_url, "--journal", g_journal, "--journal-max-bytes", "6000",
              "--journal-batch", g_batch, "--status-hz", "50", "--exit-after", "300", (char *)NULL);
        _exit(127);
    }
    return pid;
}

static bool wait_status(double timeout_s)
{
    double end = now_s() + timeout_s;
    g_have_st = false;
    while (!g_have_st && now_s() < end) {
        lcm_handle_timeout(g_lcm, 5);
    }
    return g_have_st;
}

/* ---- the reference: the library here, a fresh build of the model ------------------------------ */

static vp_err_t reference(const vp_obstacle_t *extra, int32_t remove_id, vp_vec2_t pose)
{
    vp_planner_cfg_t cfg;
    vp_plan_opts_t opts;
    vp_err_t e;
    vp_planner_cfg_default(&cfg);
    cfg.ws_min = g_scn.ws_min;
    cfg.ws_max = g_scn.ws_max;
    cfg.robot_radius = g_scn.robot_radius;
    cfg.safety = g_scn.safety;
    e = vp_planner_init(&g_ref, &cfg);
    for (size_t i = 0; i < g_nmodel && e == VP_OK; i++) {
        if (g_model[i].id != remove_id) {
            e = vp_planner_add_obstacle(&g_ref, &g_model[i]);
        }
    }
    if (e == VP_OK && extra != NULL) {
        e = vp_planner_add_obstacle(&g_ref, extra);
    }
    if (e == VP_OK) {
        e = vp_planner_build(&g_ref);
    }
    if (e != VP_OK) {
        return e;
    }
    vp_plan_opts_default(&opts);
    e = vp_planner_plan(&g_ref, pose, g_scn.goal, &opts, &g_refpath);
    if (e == VP_OK) {
        g_refpath.pts[0] = pose;
    }
    return e;
}

static int cmp3(const void *a, const void *b)
{
    const double *x = a, *y = b;
    for (int i = 0; i < 3; i++) {
        if (x[i] != y[i]) {
            return x[i] < y[i] ? -1 : 1;
        }
    }
    return 0;
}

static int cmp2(const void *a, const void *b)
{
    const double *x = a, *y = b;
    for (int i = 0; i < 2; i++) {
        if (x[i] != y[i]) {
            return x[i] < y[i] ? -1 : 1;
        }
    }
    return 0;
}

/* The daemon's last roadmap_t is the map of the last reference() (a fresh build of the model): the
 * same generator circles and the same diagram points, bit for bit, as sets (a map rebuilt from a
 * snapshot and one grown by local updates may number them differently), and as many edges. */
static bool same_map(char *why, size_t whylen)
{
    static double rc[VP_MAX_GENERATORS][3], rp[VP_MAX_POINTS][2];
    const vp_roadmap_t *rm = &g_ref.rm;
    int32_t nc = 0, np = 0, ne = 0;
    for (vp_idx_t i = 0; i < g_ref.n_gen; i++) {
        if (vp_tri_vstate(&g_ref.tri, i) != VP_TV_UNUSED) {
            rc[nc][0] = (double)g_ref.gen[i].c.c.x;
            rc[nc][1] = (double)g_ref.gen[i].c.c.y;
            rc[nc][2] = (double)g_ref.gen[i].c.r;
            nc++;
        }
    }
    for (vp_idx_t i = 0; i < rm->n_pts; i++) {
        if (rm->kind[i] != VP_PT_FREE) {
            rp[np][0] = (double)rm->pt[i].x;
            rp[np][1] = (double)rm->pt[i].y;
            np++;
        }
    }
    for (vp_idx_t i = 0; i < rm->n_edges; i++) {
        const vp_redge_t *e = &rm->edge[i];
        ne += e->a < rm->n_pts && e->b < rm->n_pts && rm->kind[e->a] != VP_PT_FREE && rm->kind[e->b] != VP_PT_FREE;
    }
    if (nc != g_rm_nc || np != g_rm_np || ne != g_rm_ne) {
        snprintf(why, whylen, "%ld circles, %ld points, %ld edges; the library's fresh build: %ld, %ld, %ld",
                 (long)g_rm_nc, (long)g_rm_np, (long)g_rm_ne, (long)nc, (long)np, (long)ne);
        return false;
    }
    qsort(rc, (size_t)nc, sizeof rc[0], cmp3);
    qsort(g_rm_circ, (size_t)nc, sizeof g_rm_circ[0], cmp3);
    qsort(rp, (size_t)np, sizeof rp[0], cmp2);
    qsort(g_rm_pts, (size_t)np, sizeof g_rm_pts[0], cmp2);
    for (int32_t i = 0; i < nc; i++) {
        if (cmp3(rc[i], g_rm_circ[i]) != 0) {
            snprintf(why, whylen, "circle [%.17g, %.17g, %.17g] where the fresh build has [%.17g, %.17g, %.17g]",
                     g_rm_circ[i][0], g_rm_circ[i][1], g_rm_circ[i][2], rc[i][0], rc[i][1], rc[i][2]);
            return false;
        }
    }
    for (int32_t i = 0; i < np; i++) {
        if (cmp2(rp[i], g_rm_pts[i]) != 0) {
            snprintf(why, whylen, "diagram point [%.17g, %.17g] where the fresh build has [%.17g, %.17g]",
                     g_rm_pts[i][0], g_rm_pts[i][1], rp[i][0], rp[i][1]);
            return false;
        }
    }
    return true;
}

/* the daemon's path equals the reference (status and every point, bit for bit) */
static bool same_path(const got_path_t *p, vp_err_t ref_e)
{
    if (ref_e != VP_OK) {
        return p->status != VOROPLAN_PATH_T_STATUS_OK;
    }
    if (p->status != VOROPLAN_PATH_T_STATUS_OK || p->n != (int32_t)g_refpath.n) {
        return false;
    }
    for (int32_t i = 0; i < p->n; i++) {
        if (p->pts[i][0] != (double)g_refpath.pts[i].x || p->pts[i][1] != (double)g_refpath.pts[i].y) {
            return false;
        }
    }
    return true;
}

/* ---- changes --------------------------------------------------------------------------------- */

struct change_s {
    int kind; /* 0 detection, 1 forget, 2 move, 3 detection of an obstacle known exactly so (a new seq) */
    int32_t seq;
    vp_vec2_t pose; /* where the robot is: on the last answered path (the midpoint of one of its legs) */
    int32_t id;     /* detection/move: the (new) obstacle id; forget: the id removed */
    vp_obstacle_t ob;
};

static double urand(void)
{
    return (double)rand_r(&g_seed) / ((double)RAND_MAX + 1.0);
}

static bool free_of_ends(double x, double y, double r)
{
    return hypot(x - (double)g_scn.start.x, y - (double)g_scn.start.y) > r + 1.2 &&
           hypot(x - (double)g_scn.goal.x, y - (double)g_scn.goal.y) > r + 1.2;
}

static void random_circle(vp_obstacle_t *ob, int32_t id)
{
    double x, y, r;
    do {
        x = (double)g_scn.ws_min.x + 0.8 + urand() * ((double)(g_scn.ws_max.x - g_scn.ws_min.x) - 1.6);
        y = (double)g_scn.ws_min.y + 0.8 + urand() * ((double)(g_scn.ws_max.y - g_scn.ws_min.y) - 1.6);
        r = 0.05 + 0.2 * urand();
    } while (!free_of_ends(x, y, r));
    memset(ob, 0, sizeof *ob);
    ob->id = id;
    ob->shape = VP_SHAPE_CIRCLE;
    ob->circle.c.x = (vp_real)x;
    ob->circle.c.y = (vp_real)y;
    ob->circle.r = (vp_real)r;
}

static int32_t g_next_id = 20000;

static void make_change(change_t *c, int32_t seq)
{
    size_t n_learned = g_nmodel - g_scn.n_obst; /* the model: known obstacles first, then learned ones */
    double u = urand();
    memset(c, 0, sizeof *c);
    c->seq = seq;
    c->pose = g_pose;
    if (g_lastref_n >= 2) {
        size_t i = (size_t)(urand() * (double)(g_lastref_n - 1));
        i = i < g_lastref_n - 1 ? i : g_lastref_n - 2;
        c->pose.x = (g_lastref[i].x + g_lastref[i + 1].x) / 2;
        c->pose.y = (g_lastref[i].y + g_lastref[i + 1].y) / 2;
    }
    if (n_learned > 0 && urand() < g_known) {
        /* seen again from here: nothing to add, a new seq and pose: answered by a path from the pose */
        c->kind = 3;
        c->ob = g_model[g_scn.n_obst + (size_t)(urand() * (double)n_learned) % n_learned];
        c->id = c->ob.id;
    } else if (n_learned == 0 || u < 0.6) {
        c->kind = 0;
        c->id = g_next_id++;
        random_circle(&c->ob, c->id);
    } else {
        size_t k = g_scn.n_obst + (size_t)(urand() * (double)n_learned);
        c->kind = u < 0.8 ? 1 : 2;
        c->id = g_model[k].id;
        if (c->kind == 2) {
            random_circle(&c->ob, c->id);
        }
    }
}

static vp_err_t change_reference(const change_t *c)
{
    if (c->kind == 3) {
        return reference(NULL, INT32_MIN, c->pose);
    }
    return reference(c->kind == 1 ? NULL : &c->ob, c->kind == 0 ? INT32_MIN : c->id, c->pose);
}

/* the reference path just compared answered: the robot is there now, the next pose is on it */
static void answered_at(vp_vec2_t pose, vp_err_t re)
{
    g_pose = pose;
    g_lastref_n = 0;
    if (re == VP_OK) {
        memcpy(g_lastref, g_refpath.pts, g_refpath.n * sizeof g_lastref[0]);
        g_lastref_n = g_refpath.n;
    }
}

static void apply_change(const change_t *c)
{
    if (c->kind == 3) {
        return;
    }
    if (c->kind != 0) {
        for (size_t i = 0; i < g_nmodel; i++) {
            if (g_model[i].id == c->id) {
                memmove(&g_model[i], &g_model[i + 1], (g_nmodel - i - 1) * sizeof g_model[0]);
                g_nmodel--;
                break;
            }
        }
    }
    if (c->kind != 1 && g_nmodel < MAX_MODEL) {
        g_model[g_nmodel++] = c->ob;
    }
}

static void send_change(const change_t *c)
{
    vp_lcm_obstacle_buf_t b;
    voroplan_pose_t pose;
    memset(&pose, 0, sizeof pose);
    pose.x = (double)c->pose.x;
    pose.y = (double)c->pose.y;
    if (c->kind == 0 || c->kind == 3) {
        voroplan_detection_t m;
        memset(&m, 0, sizeof m);
        vp_lcm_obstacle_to_msg(&c->ob, &b);
        m.seq = c->seq;
        m.pose = pose;
        m.obstacle = b.msg;
        voroplan_detection_t_publish(g_lcm, g_ch.detection, &m);
    } else if (c->kind == 1) {
        voroplan_forget_t m;
        memset(&m, 0, sizeof m);
        m.seq = c->seq;
        m.pose = pose;
        m.obstacle_id = c->id;
        voroplan_forget_t_publish(g_lcm, g_ch.forget, &m);
    } else {
        voroplan_move_t m;
        memset(&m, 0, sizeof m);
        vp_lcm_obstacle_to_msg(&c->ob, &b);
        m.seq = c->seq;
        m.pose = pose;
        m.old_id = c->id;
        m.obstacle = b.msg;
        voroplan_move_t_publish(g_lcm, g_ch.move, &m);
    }
}

static void send_map_and_request(void)
{
    static vp_lcm_obstacle_buf_t ob[256];
    static voroplan_obstacle_t obm[256];
    voroplan_map_t m;
    voroplan_plan_request_t r;
    memset(&m, 0, sizeof m);
    m.seq = 1;
    m.ws_min[0] = (double)g_scn.ws_min.x;
    m.ws_min[1] = (double)g_scn.ws_min.y;
    m.ws_max[0] = (double)g_scn.ws_max.x;
    m.ws_max[1] = (double)g_scn.ws_max.y;
    m.robot_radius = (double)g_scn.robot_radius;
    m.safety = (double)g_scn.safety;
    for (size_t i = 0; i < g_scn.n_obst && i < 256; i++) {
        vp_lcm_obstacle_to_msg(&g_scn.obst[i], &ob[i]);
        obm[i] = ob[i].msg;
    }
    m.n_obstacles = (int32_t)(g_scn.n_obst < 256 ? g_scn.n_obst : 256);
    m.obstacles = obm;
    voroplan_map_t_publish(g_lcm, g_ch.map, &m);
    memset(&r, 0, sizeof r);
    r.request_id = REQ;
    r.map_seq = 1;
    r.start[0] = (double)g_scn.start.x;
    r.start[1] = (double)g_scn.start.y;
    r.goal[0] = (double)g_scn.goal.x;
    r.goal[1] = (double)g_scn.goal.y;
    voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &r);
}

static void sleep_ms(double ms)
{
    struct timespec ts;
    ts.tv_sec = (time_t)(ms / 1000.0);
    ts.tv_nsec = (long)((ms - (double)ts.tv_sec * 1000.0) * 1e6);
    nanosleep(&ts, NULL);
}

/* ---- phase 1 --------------------------------------------------------------------------------- */

/* the daemon's roadmap after its restart (published just before the replayed path) is the map of the
 * last reference() */
static void check_map(int cycle, long rm_before, const char *what)
{
    char why[300];
    double end = now_s() + 1.0;
    while (g_rm_count == rm_before && now_s() < end) {
        lcm_handle_timeout(g_lcm, 5);
    }
    if (g_rm_count == rm_before) {
        fail("cycle %d: no roadmap after the restart", cycle);
    } else if (!same_map(why, sizeof why)) {
        fail("cycle %d: the map after the restart (%s) is not the library's fresh build: %s", cycle, what, why);
    }
}

static int phase_kills(int kills)
{
    int from = 0, replay_inflight = 0, replay_answered = 0, done_cycles = 0, replay_kills = 0, maps_checked = 0;
    long long replayed_sum = 0, written_sum = 0;
    int32_t seq = 0, answered = -1;
    change_t inflight;
    bool have_inflight = false;
    double t0 = now_s(), restart_sum = 0.0, restart_max = 0.0;
    pid_t pid = -1;
    for (size_t i = 0; i < g_scn.n_obst && i < MAX_MODEL; i++) {
        g_model[g_nmodel++] = g_scn.obst[i];
    }
    g_pose = g_scn.start;
    for (int cycle = 0; cycle <= kills && g_fail == 0; cycle++) {
        double ts;
        long rm_before;
        int k, applied = 0;
        drain();
        if (cycle > 0 && urand() < 0.2) {
            /* killed again while it starts: reading, replaying, cutting a torn tail, publishing */
            pid = spawn_daemon();
            sleep_ms(20.0 * urand());
            kill(pid, SIGKILL);
            waitpid(pid, NULL, 0);
            replay_kills++;
            drain();
        }
        ts = now_s();
        from = g_npaths;
        rm_before = g_rm_count;
        pid = spawn_daemon();
        if (pid < 0 || !wait_status(5.0)) {
            fail("cycle %d: the daemon gave no status within 5 s", cycle);
            break;
        }
        done_cycles = cycle;
        if (cycle == 0) {
            vp_err_t re;
            send_map_and_request();
            k = wait_path(&from, REQ, -1, 5.0);
            re = reference(NULL, INT32_MIN, g_scn.start);
            if (k < 0 || !same_path(&g_paths[k], re)) {
                fail("cycle 0: the first path is missing or differs from the library's plan");
                break;
            }
            answered_at(g_scn.start, re);
        } else {
            /* the path from the replayed journal */
            double dt;
            k = wait_path(&from, REQ, -2, 5.0);
            dt = now_s() - ts;
            restart_sum += dt;
            restart_max = dt > restart_max ? dt : restart_max;
            if (k < 0) {
                fail("cycle %d: no path after the restart (replay)", cycle);
                break;
            }
            if (have_inflight && g_paths[k].det == inflight.seq) {
                /* the change in flight was journaled before the kill: the map holds it */
                replay_inflight++;
                if (!same_path(&g_paths[k], change_reference(&inflight))) {
                    fail("cycle %d: the replayed path (change %ld in flight) differs from the library's plan", cycle,
                         (long)inflight.seq);
                }
                check_map(cycle, rm_before, "the change in flight journaled");
            } else if (g_paths[k].det == answered) {
                replay_answered++;
                if (!same_path(&g_paths[k], reference(NULL, INT32_MIN, g_pose))) {
                    fail("cycle %d: the replayed path (change %ld, answered) differs from the library's plan", cycle,
                         (long)answered);
                }
                check_map(cycle, rm_before, "the last answered change");
            } else {
                fail("cycle %d: the replayed path answers change %ld; the last answered was %ld, in flight %ld", cycle,
                     (long)g_paths[k].det, (long)answered, have_inflight ? (long)inflight.seq : -1L);
            }
            maps_checked++;
            if (have_inflight) { /* the sensor sends it again */
                vp_err_t re = change_reference(&inflight);
                send_change(&inflight);
                k = wait_change(&from, &inflight, inflight.seq, 5.0);
                if (k < 0 || !same_path(&g_paths[k], re)) {
                    fail("cycle %d: change %ld sent again: %s", cycle, (long)inflight.seq,
                         k < 0 ? "no path" : "path differs from the library's plan");
                    break;
                }
                apply_change(&inflight);
                answered_at(inflight.pose, re);
                answered = inflight.seq;
                have_inflight = false;
            }
            /* the daemon's own account: the obstacles of the model, the journal replayed at start */
            if (!wait_status(2.0) || g_st.n_obstacles != (int32_t)g_nmodel || g_st.journal_replayed < 1 ||
                g_st.journal_dropped > 1 || g_st.rejected != 0) {
                fail("cycle %d: status after the restart: %ld obstacles (model %zu), %lld journal records replayed, "
                     "%lld dropped, %lld rejected", cycle, (long)g_st.n_obstacles, g_nmodel,
                     (long long)g_st.journal_replayed, (long long)g_st.journal_dropped, (long long)g_st.rejected);
                break;
            }
            replayed_sum += g_st.journal_replayed;
        }
        if (cycle == kills) {
            kill(pid, SIGTERM);
            waitpid(pid, NULL, 0);
            break;
        }
        /* a few answered changes, then one in flight and the kill */
        {
            int n = 1 + (int)(urand() * 4.0);
            int64_t written0;
            if (!wait_status(2.0)) {
                fail("cycle %d: no status", cycle);
                break;
            }
            written0 = g_st.journal_written;
            for (int i = 0; i < n && g_fail == 0; i++) {
                change_t c;
                vp_err_t re;
                make_change(&c, ++seq);
                re = change_reference(&c);
                if (i == n - 1) {
                    /* status_t.journal_written: one record per change applied (+ one per snapshot) */
                    if (applied > 0 && (!wait_status(2.0) || g_st.journal_written - written0 < applied ||
                                        g_st.journal_written - written0 > 2 * applied)) {
                        fail("cycle %d: status_t.journal_written went from %lld to %lld for %d changes applied",
                             cycle, (long long)written0, (long long)g_st.journal_written, applied);
                        break;
                    }
                    written_sum += g_st.journal_written - written0;
                    send_change(&c);
                    inflight = c;
                    have_inflight = true;
                    { /* at once (a third), else 0-15 ms, most of them short: killed before, while and after
                       * the daemon reads, journals, applies and answers it */
                        double u = urand();
                        if (urand() >= 0.34) {
                            sleep_ms(15.0 * u * u * u);
                        }
                    }
                    break;
                }
                send_change(&c);
                k = wait_change(&from, &c, c.seq, 5.0);
                if (k < 0 || !same_path(&g_paths[k], re)) {
                    fail("cycle %d: change %ld (kind %d): %s", cycle, (long)c.seq, c.kind,
                         k < 0 ? "no path" : "path differs from the library's plan");
                    break;
                }
                apply_change(&c);
                answered_at(c.pose, re);
                answered = c.seq;
                applied++;
            }
        }
        if (g_fail != 0) {
            break;
        }
        kill(pid, SIGKILL);
        waitpid(pid, NULL, 0);
        pid = -1;
    }
    if (pid > 0 && g_fail != 0) {
        kill(pid, SIGKILL);
        waitpid(pid, NULL, 0);
    }
    printf("lcm_faults: %d kill -9 of the daemon in %.1f s (and %d more while it started); %ld changes sent, "
           "each from a pose on the last path; restart -> replayed path mean %.0f ms, max %.0f ms; the replayed path "
           "answered the last answered change %d times, the change in flight %d times; the map after %d restarts "
           "equal to the library's fresh build (circles, diagram points); %lld journal records replayed in all "
           "(status_t.journal_replayed), %lld written between restarts (status_t.journal_written); map at the end: "
           "%zu obstacles\n",
           done_cycles, now_s() - t0, replay_kills, (long)seq, done_cycles > 0 ? restart_sum / done_cycles * 1e3 : 0.0,
           restart_max * 1e3, replay_answered, replay_inflight, maps_checked, replayed_sum, written_sum, g_nmodel);
    return g_fail;
}

/* ---- phase 2 --------------------------------------------------------------------------------- */

static uint8_t *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    uint8_t *b;
    long n;
    if (f == NULL) {
        return NULL;
    }
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = malloc((size_t)n + 1u);
    if (b != NULL && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    *len = (size_t)n;
    return b;
}

static unsigned long g_state_crc; /* of the last check_replay: the replayed state (its "state crc") */

/* replay path with --journal-check: 0 and the replayed count, or -1 (crash, timeout, bad output) */
static long check_replay(const char *path, int *status)
{
    char cmd[3000], line[1024];
    FILE *p;
    long n = -1;
    g_state_crc = 0xFFFFFFFFFul; /* no such line */
    snprintf(cmd, sizeof cmd, "timeout 10 '%s' --journal '%s' --journal-check 2>/dev/null", g_daemon, path);
    p = popen(cmd, "r");
    if (p == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, p) != NULL) {
        char *r = strstr(line, " records replayed");
        if (r != NULL) {
            char *s = r;
            while (s > line && s[-1] >= '0' && s[-1] <= '9') {
                s--;
            }
            n = strtol(s, NULL, 10);
        }
        if ((r = strstr(line, "state crc ")) != NULL) {
            g_state_crc = strtoul(r + 10, NULL, 16);
        }
    }
    *status = pclose(p);
    return n;
}

/* The end of every whole record of the journal j (len bytes), at most cap: this program's own walk of
 * the format (docs/journal.md: the 8-byte magic, then records of length:u32 type:u8 seq:u32,
 * payload[length], crc:u32). Returns how many. */
static size_t record_ends(const uint8_t *j, size_t len, size_t *bound, size_t cap)
{
    size_t nb = 0;
    for (size_t pos = 8; pos + 9 <= len && nb < cap;) {
        uint32_t l = (uint32_t)j[pos] | ((uint32_t)j[pos + 1] << 8) | ((uint32_t)j[pos + 2] << 16) |
                     ((uint32_t)j[pos + 3] << 24);
        pos += 9u + l + 4u;
        if (pos > len) {
            break;
        }
        bound[nb++] = pos;
    }
    return nb;
}

static int phase_corrupt(int count)
{
    size_t len, nb;
    uint8_t *orig = read_all(g_journal, &len);
    size_t bound[4096]; /* record ends (record_ends) */
    char copy[1100], clean[1100];
    double t0 = now_s();
    int truncs = 0, flips = 0;
    static unsigned long prefix_crc[4097]; /* the state crc of the first k records alone, once each */
    static bool prefix_known[4097];
    if (orig == NULL || len < 8) {
        fail("phase 2: cannot read the journal %s", g_journal);
        return 1;
    }
    nb = record_ends(orig, len, bound, 4096);
    snprintf(copy, sizeof copy, "%s/corrupt%s.jnl", g_work, g_tag);
    snprintf(clean, sizeof clean, "%s/prefix%s.jnl", g_work, g_tag);
    for (int it = 0; it < count && g_fail < 5; it++) {
        uint8_t *b = malloc(len);
        size_t n = len, first_bad = len;
        long want = 0, got;
        int st = 0;
        FILE *f;
        memcpy(b, orig, len);
        if (it % 2 == 0) {
            n = (size_t)(urand() * (double)(len + 1u));
            if (n > len) {
                n = len;
            }
            first_bad = n;
            truncs++;
        } else {
            int k = 1 + (int)(urand() * 3.0);
            for (int i = 0; i < k; i++) {
                size_t at = (size_t)(urand() * (double)len);
                if (at >= len) {
                    at = len - 1;
                }
                b[at] ^= (uint8_t)(1u << (int)(urand() * 8.0));
                first_bad = at < first_bad ? at : first_bad;
            }
            flips++;
        }
        /* the records wholly before the first bad byte (a flipped bit is never inside a valid record) */
        if (first_bad >= 8) {
            while ((size_t)want < nb && bound[want] <= first_bad) {
                want++;
            }
        }
        f = fopen(copy, "wb");
        if (f == NULL || fwrite(b, 1, n, f) != n || fclose(f) != 0) {
            fail("phase 2: cannot write %s", copy);
            free(b);
            break;
        }
        free(b);
        got = check_replay(copy, &st);
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
            fail("phase 2: iteration %d (%s): the replay did not exit 0 (status 0x%x)", it,
                 it % 2 == 0 ? "truncation" : "bit flips", (unsigned)st);
        } else if (got != want) {
            fail("phase 2: iteration %d (%s, first damaged byte %zu of %zu): %ld records replayed, expected %ld", it,
                 it % 2 == 0 ? "truncation" : "bit flips", first_bad, len, got, want);
        } else {
            /* the state recovered is the state of the valid prefix alone (the file cut after record want) */
            unsigned long damaged = g_state_crc;
            size_t keep = want > 0 ? bound[want - 1] : 8u;
            int st2 = 0;
            if (!prefix_known[want]) {
                f = fopen(clean, "wb");
                if (f == NULL || fwrite(orig, 1, keep, f) != keep || fclose(f) != 0) {
                    fail("phase 2: cannot write %s", clean);
                    break;
                }
                if (check_replay(clean, &st2) != want) {
                    fail("phase 2: the first %ld records alone do not replay", want);
                }
                prefix_crc[want] = g_state_crc;
                prefix_known[want] = true;
            }
            if (damaged != prefix_crc[want] || damaged > 0xFFFFFFFFul) {
                fail("phase 2: iteration %d (%s, first damaged byte %zu): the state replayed (crc %08lx) is not the "
                     "state of its valid prefix of %ld records (crc %08lx)", it,
                     it % 2 == 0 ? "truncation" : "bit flips", first_bad, damaged, want, prefix_crc[want]);
            }
        }
    }
    printf("lcm_faults: %d corrupted journals (%d truncations, %d with 1-3 bit flips) of %zu bytes / %zu records "
           "replayed with --journal-check in %.1f s: every replay exited 0 and kept exactly the valid prefix (its record count, "
           "and its state: the CRC-32 of the state equal to that of the clean prefix replayed alone)\n",
           truncs + flips, truncs, flips, len, nb, now_s() - t0);
    free(orig);
    return g_fail;
}

/* ---- phase 3: the daemon itself on a torn and on a corrupt journal ----------------------------- */

/* run the daemon on path for a moment, its stderr into log; its exit status, and in g_st its last
 * status_t (g_have_st: one came) */
static int run_daemon_on(const char *path, const char *log)
{
    int st = -1;
    pid_t pid;
    double end;
    drain();
    pid = fork();
    if (pid == 0) {
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 2);
            close(fd);
        }
        execl(g_daemon, g_daemon, "--lcm-url", g_url, "--journal", path, "--status-hz", "50", "--exit-after", "0.5",
              (char *)NULL);
        _exit(127);
    }
    if (pid < 0) {
        return -1;
    }
    end = now_s() + 10.0;
    while (waitpid(pid, &st, WNOHANG) == 0) {
        if (now_s() > end) {
            kill(pid, SIGKILL);
            waitpid(pid, &st, 0);
            return -1;
        }
        lcm_handle_timeout(g_lcm, 5);
    }
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int count_lines(const char *log, const char *needle)
{
    char line[1024];
    int n = 0;
    FILE *f = fopen(log, "r");
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        n += strstr(line, needle) != NULL;
    }
    fclose(f);
    return n;
}

/* status_t of the daemon just run: replayed, dropped and written records as expected */
static void check_counters(const char *what, long replayed, long dropped, long written)
{
    if (!g_have_st || g_st.journal_replayed != replayed || g_st.journal_dropped != dropped ||
        g_st.journal_written != written) {
        fail("phase 3: %s: status_t journal_replayed %lld, journal_dropped %lld, journal_written %lld; expected %ld, "
             "%ld, %ld%s", what, (long long)g_st.journal_replayed, (long long)g_st.journal_dropped,
             (long long)g_st.journal_written, replayed, dropped, written, g_have_st ? "" : " (no status received)");
    }
}

static void write_file(const char *path, const uint8_t *b, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(b, 1, n, f) != n || fclose(f) != 0) {
        fail("phase 3: cannot write %s", path);
    }
}

/* the daemon on a copy of the journal with record k (0-based, starting at byte at) corrupted by one bit
 * in its payload, bytes after it: replay stops there (one line naming the offset), the file kept as
 * FILE.bad, the prefix goes on in a new journal (a snapshot of its state: the same state) */
static void corrupt_record(const uint8_t *orig, size_t len, long k, size_t at, const char *path, const char *bad,
                           const char *log)
{
    char needle[64], what[64];
    uint8_t *b = malloc(len);
    unsigned long prefix_crc;
    size_t l2;
    int st;
    long got;
    snprintf(what, sizeof what, "corrupt record %ld of the journal", k + 1);
    write_file(path, orig, at); /* the valid prefix alone: its state */
    if (check_replay(path, &st) != k) {
        fail("phase 3: %s: the prefix does not replay", what);
    }
    prefix_crc = g_state_crc;
    memcpy(b, orig, len);
    b[at + 9 + 2] ^= 0x10;
    write_file(path, b, len);
    free(b);
    unlink(bad);
    snprintf(needle, sizeof needle, "corrupt record at offset %zu ", at);
    if (run_daemon_on(path, log) != 0 || count_lines(log, needle) != 1 || count_lines(log, "warning") != 1 ||
        count_lines(log, "kept as") != 1) {
        fail("phase 3: %s: the daemon did not exit 0 with one warning line naming offset %zu, the file kept (%s)", what,
             at, log);
    }
    /* the snapshot of the prefix's state is the new journal's one record (none if the prefix is empty) */
    check_counters(what, k, 1, k > 0 ? 1 : 0);
    b = read_all(bad, &l2);
    if (b == NULL || l2 != len) {
        fail("phase 3: %s: %s is not the corrupt journal", what, bad);
    }
    free(b);
    got = check_replay(path, &st);
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0 || got != (k > 0 ? 1 : 0) || g_state_crc != prefix_crc) {
        fail("phase 3: %s: the new journal (%ld records, state crc %08lx) is not the state of the valid prefix (crc "
             "%08lx)", what, got, g_state_crc, prefix_crc);
    }
}

static void phase_recovery(void)
{
    size_t len, l2, nb, bound[4096];
    uint8_t *orig = read_all(g_journal, &len), *b;
    char path[1100], bad[1200], log[1100];
    int st;
    long got;
    if (orig == NULL || len < 200) {
        fail("phase 3: cannot read the journal");
        free(orig);
        return;
    }
    nb = record_ends(orig, len, bound, 4096);
    snprintf(path, sizeof path, "%s/recover%s.jnl", g_work, g_tag);
    snprintf(bad, sizeof bad, "%s.bad", path);
    snprintf(log, sizeof log, "%s/recover%s.log", g_work, g_tag);
    /* a torn tail: 5 bytes cut off the last record */
    write_file(path, orig, len - 5);
    unlink(bad);
    if (run_daemon_on(path, log) != 0 || count_lines(log, "warning") != 1 || count_lines(log, "torn tail at offset") != 1) {
        fail("phase 3: torn tail: the daemon did not exit 0 with exactly one warning line naming the offset (%s)", log);
    }
    check_counters("torn tail", (long)nb - 1, 1, 0);
    b = read_all(path, &l2);
    if (b == NULL || l2 != bound[nb - 2] || memcmp(b, orig, l2) != 0 || access(bad, F_OK) == 0) {
        fail("phase 3: torn tail: the journal was not cut back to its valid prefix (%zu of %zu bytes)", l2, len);
    }
    free(b);
    got = check_replay(path, &st);
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0 || got != (long)nb - 1) {
        fail("phase 3: torn tail: the cut journal does not replay its %zu records", nb - 1);
    }
    /* a corrupt record: the first one, and one in the middle */
    corrupt_record(orig, len, 0, 8, path, bad, log);
    corrupt_record(orig, len, (long)nb / 2, bound[nb / 2 - 1], path, bad, log);
    printf("lcm_faults: the daemon on a torn journal: one warning line, cut back to its valid prefix of %zu records; "
           "on a corrupt record (the first, and record %zu of %zu): stopped there, one line naming its offset, kept as "
           ".bad, a new journal with the state of the valid prefix; status_t journal_replayed / dropped / written as "
           "expected each time%s\n", nb - 1, nb / 2 + 1, nb, g_fail == 0 ? "" : " (FAILED)");
    free(orig);
}

int main(int argc, char **argv)
{
    vp_scn_error_t serr;
    int kills, corruptions;
    if (argc < 8 || argc > 10) {
        fprintf(stderr, "usage: lcm_faults DAEMON URL SCENARIO.json WORKDIR KILLS CORRUPTIONS SEED [BATCH [KNOWN]]\n");
        return 2;
    }
    g_daemon = argv[1];
    g_url = argv[2];
    g_work = argv[4];
    kills = atoi(argv[5]);
    corruptions = atoi(argv[6]);
    g_seed = (unsigned)strtoul(argv[7], NULL, 10);
    if (argc >= 9) {
        g_batch = argv[8];
    }
    snprintf(g_tag, sizeof g_tag, "%s", g_batch);
    if (argc == 10) {
        g_known = atof(argv[9]);
        snprintf(g_tag, sizeof g_tag, "%sk", g_batch);
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    printf("lcm_faults: seed %u, daemon --journal-batch %s, %.0f%% of the changes detections of a known obstacle\n",
           g_seed, g_batch, g_known * 100.0);
    if (vp_scenario_load(argv[3], &g_scn, &serr, NULL) != VP_SCN_OK) {
        fprintf(stderr, "%s\n", serr.msg);
        return 2;
    }
    snprintf(g_journal, sizeof g_journal, "%s/faults%s.jnl", g_work, g_tag);
    unlink(g_journal);
    g_lcm = lcm_create(g_url);
    if (g_lcm == NULL) {
        fprintf(stderr, "lcm_faults: cannot start LCM on %s\n", g_url);
        return 1;
    }
    vp_lcm_channels_default(&g_ch, VP_LCM_DEFAULT_PREFIX);
    lcm_subscribe(g_lcm, g_ch.status, on_status, NULL);
    lcm_subscribe(g_lcm, g_ch.path, on_path, NULL);
    lcm_subscribe(g_lcm, g_ch.roadmap, on_roadmap, NULL);
    signal(SIGPIPE, SIG_IGN);
    if (phase_kills(kills) == 0 && phase_corrupt(corruptions) == 0) {
        phase_recovery();
    }
    for (int i = 0; i < g_npaths; i++) {
        free(g_paths[i].pts);
    }
    lcm_destroy(g_lcm);
    vp_scenario_free(&g_scn);
    printf("lcm_faults: %s\n", g_fail == 0 ? "PASS" : "FAIL");
    return g_fail == 0 ? 0 : 1;
}
