/* lcm_hostile: a hostile publisher against a running vp_daemon.
 * Usage: lcm_hostile URL SCENARIO.json
 * 1. a valid map and request: the path must equal the library's own plan on the same map (exactly);
 * 2. garbage bytes, truncated messages, trailing bytes, wrong fingerprints, negative and huge counts,
 *    NaN/Inf fields, radius <= 0, invalid polygons, unknown enums, duplicate ids, each expected to be
 *    rejected with a given kind; the daemon's status counters must say exactly that;
 * 3. a flood of 3000 detections with a duplicate id: all rejected, counted;
 * 4. a flood of valid detections (tiny obstacles): each answered by a path; prints messages/s;
 * 5. the original map again: the path equals the first one, and the daemon is still up.
 * Exit 0 on success, 1 with a line per failure. Every wait has a timeout. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "voroplan/voroplan.h"
#include "lcm_it.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"
#include "vp_scenario.h"

static lcm_t *g_lcm;
static vp_lcm_channels_t g_ch;
static lcm_it_daemon_t g_d; /* the daemon's last status and path */
static int g_fail;
static vp_planner_t g_planner;
static vp_path_t g_ref;

static void check(bool ok, const char *what)
{
    if (!ok) {
        printf("lcm_hostile: FAIL: %s\n", what);
        g_fail++;
    }
}

static void pump_ms(int ms)
{
    lcm_it_pump_ms(g_lcm, ms);
}

static void sleep_us(long us)
{
    struct timespec ts = {us / 1000000, (us % 1000000) * 1000};
    nanosleep(&ts, NULL);
}

/* wait until the status satisfies want (rejected >= n) or a timeout */
static bool wait_rejected(int64_t n, double timeout_s)
{
    double end = vp_lcm_mono_us() + timeout_s * 1e6;
    while (vp_lcm_mono_us() < end) {
        lcm_handle_timeout(g_lcm, 10);
        if (g_d.have_st && g_d.st.rejected >= n) {
            pump_ms(150); /* a later status would show more than expected */
            return true;
        }
    }
    return false;
}

static bool wait_path(int32_t req, int32_t det, double timeout_s)
{
    double end = vp_lcm_mono_us() + timeout_s * 1e6;
    g_d.path.request_id = -99;
    while (vp_lcm_mono_us() < end) {
        lcm_handle_timeout(g_lcm, 10);
        if (g_d.path.request_id == req && g_d.path.detection_seq == det) {
            return true;
        }
    }
    return false;
}

/* ---- messages -------------------------------------------------------------------------------- */

static vp_scenario_t g_scn;
static vp_lcm_obstacle_buf_t g_ob[256];
static voroplan_obstacle_t g_obm[256];

static void make_map(voroplan_map_t *m, int32_t seq)
{
    memset(m, 0, sizeof *m);
    m->utime = vp_lcm_utime_now();
    m->seq = seq;
    m->ws_min[0] = (double)g_scn.ws_min.x;
    m->ws_min[1] = (double)g_scn.ws_min.y;
    m->ws_max[0] = (double)g_scn.ws_max.x;
    m->ws_max[1] = (double)g_scn.ws_max.y;
    m->robot_radius = (double)g_scn.robot_radius;
    m->safety = (double)g_scn.safety;
    for (size_t i = 0; i < g_scn.n_obst && i < 256; i++) {
        vp_lcm_obstacle_to_msg(&g_scn.obst[i], &g_ob[i]);
        g_obm[i] = g_ob[i].msg;
    }
    m->n_obstacles = (int32_t)g_scn.n_obst;
    m->obstacles = g_obm;
}

static void make_request(voroplan_plan_request_t *m, int32_t id)
{
    memset(m, 0, sizeof *m);
    m->request_id = id;
    m->map_seq = VOROPLAN_PLAN_REQUEST_T_MAP_ANY;
    m->start[0] = (double)g_scn.start.x;
    m->start[1] = (double)g_scn.start.y;
    m->goal[0] = (double)g_scn.goal.x;
    m->goal[1] = (double)g_scn.goal.y;
}

static vp_lcm_obstacle_buf_t g_dob;
static void make_detection(voroplan_detection_t *m, int32_t seq, int32_t id, double x, double y, double r)
{
    vp_obstacle_t ob;
    memset(&ob, 0, sizeof ob);
    ob.id = id;
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle.c.x = (vp_real)x;
    ob.circle.c.y = (vp_real)y;
    ob.circle.r = (vp_real)r;
    vp_lcm_obstacle_to_msg(&ob, &g_dob);
    memset(m, 0, sizeof *m);
    m->seq = seq;
    m->pose.x = (double)g_scn.start.x;
    m->pose.y = (double)g_scn.start.y;
    m->obstacle = g_dob.msg;
}

static uint8_t g_buf[1 << 16];

#define ENCODE(type, msg) type##_encode(g_buf, 0, (int)sizeof g_buf, (msg))

static int64_t g_expect[6];
static long g_sent;

static void send_raw(const char *ch, const void *b, size_t n, vp_lcm_reject_t kind)
{
    lcm_publish(g_lcm, ch, b, (unsigned)n);
    g_expect[kind]++;
    if (++g_sent % 50 == 0) {
        sleep_us(3000); /* stay below the receive buffer: the test counts every message */
    }
}

static void put_i32(uint8_t *p, int32_t v)
{
    uint32_t u = (uint32_t)v;
    p[0] = (uint8_t)(u >> 24);
    p[1] = (uint8_t)(u >> 16);
    p[2] = (uint8_t)(u >> 8);
    p[3] = (uint8_t)u;
}

/* the library's plan on the scenario's map without obstacle skip_id and with extra (if not NULL) */
static vp_planner_t g_p2;
static vp_path_t g_ref2;
static bool reference2(int32_t skip_id, const vp_obstacle_t *extra)
{
    vp_scn_error_t serr;
    vp_plan_opts_t opts;
    vp_scenario_t sc = g_scn;
    vp_obstacle_t *kept = malloc((g_scn.n_obst + 1u) * sizeof *kept);
    size_t n = 0;
    bool ok;
    for (size_t i = 0; i < g_scn.n_obst; i++) {
        if (g_scn.obst[i].id != skip_id) {
            kept[n++] = g_scn.obst[i];
        }
    }
    if (extra != NULL) {
        kept[n++] = *extra;
    }
    sc.obst = kept;
    sc.n_obst = n;
    vp_plan_opts_default(&opts);
    ok = vp_scenario_setup_planner("reference", &sc, VP_DIAGRAM_POWER, &g_p2, &serr) == VP_SCN_OK &&
         vp_planner_build(&g_p2) == VP_OK && vp_planner_plan(&g_p2, g_scn.start, g_scn.goal, &opts, &g_ref2) == VP_OK;
    g_ref2.pts[0] = g_scn.start;
    free(kept);
    return ok;
}

static bool same_as(const vp_path_t *ref)
{
    if (g_d.path.status != VOROPLAN_PATH_T_STATUS_OK || g_d.path.n != (int32_t)ref->n) {
        return false;
    }
    for (int32_t i = 0; i < g_d.path.n; i++) {
        if (g_d.path.pts[i][0] != (double)ref->pts[i].x || g_d.path.pts[i][1] != (double)ref->pts[i].y) {
            return false;
        }
    }
    return true;
}

static bool same_as_reference(void)
{
    if (g_d.path.status != VOROPLAN_PATH_T_STATUS_OK || g_d.path.n != (int32_t)g_ref.n) {
        return false;
    }
    for (int32_t i = 0; i < g_d.path.n; i++) {
        if (g_d.path.pts[i][0] != (double)g_ref.pts[i].x || g_d.path.pts[i][1] != (double)g_ref.pts[i].y) {
            return false;
        }
    }
    return true;
}

int main(int argc, char **argv)
{
    voroplan_map_t map;
    voroplan_plan_request_t req;
    voroplan_detection_t det;
    voroplan_pose_t pose;
    vp_scn_error_t serr;
    vp_plan_opts_t opts;
    int n;
    unsigned seed = 12345;
    double t0, t1;
    int64_t rejected_before_2b = 0;

    if (argc != 3) {
        fprintf(stderr, "usage: lcm_hostile URL SCENARIO.json\n");
        return 2;
    }
    if (vp_scenario_load(argv[2], &g_scn, &serr, NULL) != VP_SCN_OK) {
        fprintf(stderr, "%s\n", serr.msg);
        return 2;
    }
    /* the reference: the library in this process, on the same map */
    vp_plan_opts_default(&opts);
    if (vp_scenario_setup_planner(argv[2], &g_scn, VP_DIAGRAM_POWER, &g_planner, &serr) != VP_SCN_OK ||
        vp_planner_build(&g_planner) != VP_OK ||
        vp_planner_plan(&g_planner, g_scn.start, g_scn.goal, &opts, &g_ref) != VP_OK) {
        fprintf(stderr, "lcm_hostile: the reference plan failed\n");
        return 2;
    }
    g_ref.pts[0] = g_scn.start;
    g_lcm = lcm_create(argv[1]);
    if (g_lcm == NULL) {
        fprintf(stderr, "lcm_hostile: cannot start LCM on %s\n", argv[1]);
        return 1;
    }
    vp_lcm_channels_default(&g_ch, VP_LCM_DEFAULT_PREFIX);
    lcm_it_watch(g_lcm, &g_ch, &g_d);
    if (!lcm_it_wait_status(g_lcm, &g_d, 5000)) {
        printf("lcm_hostile: FAIL: no status from the daemon within 5 s\n");
        return 1;
    }

    /* 1. a valid map and request */
    make_map(&map, 1);
    voroplan_map_t_publish(g_lcm, g_ch.map, &map);
    make_request(&req, 1);
    voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &req);
    check(wait_path(1, -1, 5.0), "no path for the first request");
    check(same_as_reference(), "first path differs from the library's plan");
    pump_ms(150);
    /* the daemon runs with --journal (lcm_hostile.sh): one record each for the map and the request */
    check(g_d.st.journal_written == 2, "status_t.journal_written is not 2 after a map and a request");

    /* 2. the hostile messages */
    for (int k = 0; k < 40; k++) { /* garbage on every input channel */
        const char *chs[6] = {g_ch.map, g_ch.detection, g_ch.plan_request, g_ch.pose, g_ch.forget, g_ch.move};
        size_t len = (size_t)(rand_r(&seed) % 300);
        for (size_t i = 0; i < len; i++) {
            g_buf[i] = (uint8_t)rand_r(&seed);
        }
        send_raw(chs[k % 6], g_buf, len, VP_LCM_REJ_DECODE);
    }
    n = ENCODE(voroplan_map_t, &map);
    for (int cut = 0; cut < 20; cut++) { /* truncated maps */
        send_raw(g_ch.map, g_buf, (size_t)(n * cut / 20), VP_LCM_REJ_DECODE);
    }
    g_buf[n] = 0; /* a trailing byte */
    send_raw(g_ch.map, g_buf, (size_t)n + 1u, VP_LCM_REJ_DECODE);
    put_i32(g_buf + 68, -1); /* n_obstacles negative, then huge */
    send_raw(g_ch.map, g_buf, (size_t)n, VP_LCM_REJ_COUNT);
    put_i32(g_buf + 68, 0x7fffffff);
    send_raw(g_ch.map, g_buf, (size_t)n, VP_LCM_REJ_COUNT);
    n = ENCODE(voroplan_map_t, &map);
    g_buf[3] ^= 0x40; /* a wrong fingerprint */
    send_raw(g_ch.map, g_buf, (size_t)n, VP_LCM_REJ_DECODE);
    memset(&pose, 0, sizeof pose); /* another type on the detection channel */
    n = ENCODE(voroplan_pose_t, &pose);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_DECODE);
    make_detection(&det, 100, 900, 10.0, 14.0, 0.2);
    n = ENCODE(voroplan_detection_t, &det);
    put_i32(g_buf + 81, -5); /* n_vertices negative, huge */
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_COUNT);
    put_i32(g_buf + 81, 1000000);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_COUNT);
    /* values */
    make_detection(&det, 101, 901, NAN, 14.0, 0.2);
    n = ENCODE(voroplan_detection_t, &det);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_detection(&det, 102, 902, 10.0, 14.0, -1.0);
    n = ENCODE(voroplan_detection_t, &det);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_detection(&det, 103, 903, 10.0, 14.0, 0.0);
    n = ENCODE(voroplan_detection_t, &det);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_detection(&det, 104, 904, 10.0, 14.0, 0.2);
    det.pose.heading = INFINITY;
    n = ENCODE(voroplan_detection_t, &det);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_detection(&det, 105, 905, 10.0, 14.0, 0.2);
    det.obstacle.shape = 7;
    n = ENCODE(voroplan_detection_t, &det);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    { /* a collinear "polygon", a non-convex one, one with 2 vertices */
        static const double col[3][2] = {{1, 14}, {2, 14}, {3, 14}};
        static const double nc[4][2] = {{1, 13}, {3, 13}, {2, 13.5}, {2, 14.5}};
        make_detection(&det, 106, 906, 0, 0, 0);
        det.obstacle.shape = VOROPLAN_OBSTACLE_T_SHAPE_POLYGON;
        det.obstacle.radius = 0;
        det.obstacle.n_vertices = 3;
        for (int i = 0; i < 3; i++) {
            g_dob.xy[i][0] = col[i][0];
            g_dob.xy[i][1] = col[i][1];
        }
        n = ENCODE(voroplan_detection_t, &det);
        send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
        det.obstacle.n_vertices = 4;
        for (int i = 0; i < 4; i++) {
            g_dob.xy[i][0] = nc[i][0];
            g_dob.xy[i][1] = nc[i][1];
        }
        n = ENCODE(voroplan_detection_t, &det);
        send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
        det.obstacle.n_vertices = 2;
        n = ENCODE(voroplan_detection_t, &det);
        send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_COUNT);
    }
    make_map(&map, 7);
    map.safety = NAN;
    n = ENCODE(voroplan_map_t, &map);
    send_raw(g_ch.map, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_map(&map, 8);
    map.ws_min[0] = 30;
    n = ENCODE(voroplan_map_t, &map);
    send_raw(g_ch.map, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_map(&map, 9);
    map.robot_radius = 0;
    n = ENCODE(voroplan_map_t, &map);
    send_raw(g_ch.map, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_map(&map, 10);
    if (map.n_obstacles >= 2) { /* two obstacles with one id */
        g_obm[1].id = g_obm[0].id;
        n = ENCODE(voroplan_map_t, &map);
        send_raw(g_ch.map, g_buf, (size_t)n, VP_LCM_REJ_DUPLICATE);
    }
    make_request(&req, 11);
    req.goal[1] = NAN;
    n = ENCODE(voroplan_plan_request_t, &req);
    send_raw(g_ch.plan_request, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_request(&req, 12);
    req.diagram = 9;
    n = ENCODE(voroplan_plan_request_t, &req);
    send_raw(g_ch.plan_request, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    pose.x = NAN;
    n = ENCODE(voroplan_pose_t, &pose);
    send_raw(g_ch.pose, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    make_detection(&det, 107, g_scn.n_obst > 0 ? g_scn.obst[0].id : 1, 10.0, 14.0, 0.2); /* a known id */
    n = ENCODE(voroplan_detection_t, &det);
    send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_DUPLICATE);
    { /* removals and moves: every kind of bad one */
        voroplan_forget_t fg;
        voroplan_move_t mv;
        int32_t known = g_scn.n_obst > 0 ? g_scn.obst[0].id : 1;
        int32_t known2 = g_scn.n_obst > 1 ? g_scn.obst[1].id : known;
        memset(&fg, 0, sizeof fg);
        fg.seq = 300;
        fg.pose.x = (double)g_scn.start.x;
        fg.pose.y = (double)g_scn.start.y;
        fg.obstacle_id = 999999; /* not in the map */
        n = ENCODE(voroplan_forget_t, &fg);
        send_raw(g_ch.forget, g_buf, (size_t)n, VP_LCM_REJ_STATE);
        for (int cut = 0; cut < 4; cut++) { /* truncated */
            send_raw(g_ch.forget, g_buf, (size_t)(n * cut / 4), VP_LCM_REJ_DECODE);
        }
        g_buf[n] = 7; /* a trailing byte */
        send_raw(g_ch.forget, g_buf, (size_t)n + 1u, VP_LCM_REJ_DECODE);
        g_buf[0] ^= 1; /* another type */
        send_raw(g_ch.forget, g_buf, (size_t)n, VP_LCM_REJ_DECODE);
        fg.pose.y = NAN;
        n = ENCODE(voroplan_forget_t, &fg);
        send_raw(g_ch.forget, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
        n = ENCODE(voroplan_detection_t, &det); /* a detection on the forget channel */
        send_raw(g_ch.forget, g_buf, (size_t)n, VP_LCM_REJ_DECODE);
        make_detection(&det, 301, 7001, 10.0, 14.0, 0.2);
        memset(&mv, 0, sizeof mv);
        mv.seq = 301;
        mv.pose = det.pose;
        mv.old_id = 999999; /* not in the map */
        mv.obstacle = det.obstacle;
        n = ENCODE(voroplan_move_t, &mv);
        send_raw(g_ch.move, g_buf, (size_t)n, VP_LCM_REJ_STATE);
        put_i32(g_buf + 85, -3); /* obstacle.n_vertices negative, huge */
        send_raw(g_ch.move, g_buf, (size_t)n, VP_LCM_REJ_COUNT);
        put_i32(g_buf + 85, 0x40000000);
        send_raw(g_ch.move, g_buf, (size_t)n, VP_LCM_REJ_COUNT);
        send_raw(g_ch.move, g_buf, (size_t)n - 3u, VP_LCM_REJ_DECODE);
        mv.old_id = known;
        mv.obstacle.id = known2; /* onto another obstacle's id */
        n = ENCODE(voroplan_move_t, &mv);
        if (known2 != known) {
            send_raw(g_ch.move, g_buf, (size_t)n, VP_LCM_REJ_DUPLICATE);
        }
        mv.obstacle.id = known;
        mv.obstacle.radius = -2.0;
        n = ENCODE(voroplan_move_t, &mv);
        send_raw(g_ch.move, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
        mv.obstacle.radius = 0.2;
        mv.pose.heading = INFINITY;
        n = ENCODE(voroplan_move_t, &mv);
        send_raw(g_ch.move, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    }
    { /* plan requests: a negative map seq other than MAP_ANY, unknown flags */
        make_request(&req, 13);
        req.map_seq = -7;
        n = ENCODE(voroplan_plan_request_t, &req);
        send_raw(g_ch.plan_request, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
        make_request(&req, 14);
        req.flags = 0x40;
        n = ENCODE(voroplan_plan_request_t, &req);
        send_raw(g_ch.plan_request, g_buf, (size_t)n, VP_LCM_REJ_VALUE);
    }
    {
        int64_t total = 0;
        for (int k = 1; k < 6; k++) {
            total += g_expect[k];
        }
        check(wait_rejected(total, 10.0), "the daemon did not count every hostile message in 10 s");
        printf("lcm_hostile: sent %lld bad messages; daemon: rejected %lld (decode %lld, count %lld, value %lld, "
               "duplicate %lld, state %lld), expected decode %lld, count %lld, value %lld, duplicate %lld, state %lld\n",
               (long long)total, (long long)g_d.st.rejected, (long long)g_d.st.rejected_decode,
               (long long)g_d.st.rejected_count, (long long)g_d.st.rejected_value, (long long)g_d.st.rejected_duplicate,
               (long long)g_d.st.rejected_state, (long long)g_expect[1], (long long)g_expect[2],
               (long long)g_expect[3], (long long)g_expect[4], (long long)g_expect[5]);
        check(g_d.st.rejected == total && g_d.st.rejected_decode == g_expect[1] && g_d.st.rejected_count == g_expect[2] &&
                  g_d.st.rejected_value == g_expect[3] && g_d.st.rejected_duplicate == g_expect[4] &&
                  g_d.st.rejected_state == g_expect[5],
              "status counters differ from what was sent");
        check(g_d.st.n_obstacles == (int32_t)g_scn.n_obst && g_d.st.map_seq == 1, "the map changed");
        check(g_d.st.journal_written == 2, "a rejected message was written to the journal");
    }
    make_request(&req, 2);
    voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &req);
    check(wait_path(2, -1, 5.0) && same_as_reference(), "after the hostile messages: path differs");
    rejected_before_2b = g_d.st.rejected;

    /* 2b. a valid move, removal and detection of a known obstacle: one path each, the library's plan */
    if (g_scn.n_obst > 0) {
        vp_obstacle_t moved = g_scn.obst[0], orig = g_scn.obst[0];
        vp_lcm_obstacle_buf_t b;
        voroplan_move_t mv;
        voroplan_forget_t fg;
        int64_t jw, dup;
        long paths;
        memset(&moved, 0, sizeof moved);
        moved.id = orig.id;
        moved.shape = VP_SHAPE_CIRCLE;
        moved.circle.c.x = g_scn.ws_max.x - (vp_real)0.6;
        moved.circle.c.y = g_scn.ws_min.y + (vp_real)0.6;
        moved.circle.r = (vp_real)0.2;
        memset(&mv, 0, sizeof mv);
        mv.seq = 400;
        mv.pose.x = (double)g_scn.start.x;
        mv.pose.y = (double)g_scn.start.y;
        mv.old_id = orig.id;
        vp_lcm_obstacle_to_msg(&moved, &b);
        mv.obstacle = b.msg;
        pump_ms(100);
        jw = g_d.st.journal_written;
        dup = g_d.st.duplicates;
        paths = g_d.paths;
        voroplan_move_t_publish(g_lcm, g_ch.move, &mv);
        check(wait_path(2, 400, 5.0) && reference2(orig.id, &moved) && same_as(&g_ref2),
              "move: no path, or not the library's plan on the moved map");
        pump_ms(150);
        check(g_d.paths - paths == 1 && g_d.st.journal_written == jw + 1,
              "move: not one change (one path, one journal record)");
        voroplan_move_t_publish(g_lcm, g_ch.move, &mv); /* sent again: answered, not applied twice */
        check(wait_path(2, 400, 5.0) && same_as(&g_ref2), "move sent again: no path or another one");
        memset(&fg, 0, sizeof fg);
        fg.seq = 401;
        fg.pose = mv.pose;
        fg.obstacle_id = orig.id;
        voroplan_forget_t_publish(g_lcm, g_ch.forget, &fg);
        check(wait_path(2, 401, 5.0) && reference2(orig.id, NULL) && same_as(&g_ref2),
              "forget: no path, or not the library's plan without the obstacle");
        voroplan_forget_t_publish(g_lcm, g_ch.forget, &fg); /* sent again: answered, not applied twice */
        check(wait_path(2, 401, 5.0) && same_as(&g_ref2), "forget sent again: no path or another one");
        pump_ms(150);
        check(g_d.st.duplicates == dup + 2 && g_d.st.journal_written == jw + 2,
              "move and forget sent again: not counted as duplicates, or journaled again");
        make_detection(&det, 402, orig.id, 0, 0, 1);
        vp_lcm_obstacle_to_msg(&orig, &g_dob);
        det.obstacle = g_dob.msg;
        voroplan_detection_t_publish(g_lcm, g_ch.detection, &det);
        check(wait_path(2, 402, 5.0) && same_as_reference(), "the obstacle back: path differs from the first one");
        pump_ms(150);
        check(g_d.st.rejected == rejected_before_2b && g_d.st.n_obstacles == (int32_t)g_scn.n_obst,
              "move / forget / detection: something was rejected or the map differs");
        check(g_d.st.journal_written == jw + 3, "move, forget and detection: not one journal record each");
        printf("lcm_hostile: move, forget (each twice) and detection back: each answered by the library's plan, the "
               "move by one path; the repeats counted as duplicates (%lld), not journaled; journal_written %lld\n",
               (long long)(g_d.st.duplicates - dup), (long long)g_d.st.journal_written);
    }

    /* 3. a flood of duplicate detections */
    t0 = vp_lcm_mono_us();
    make_detection(&det, 200, g_scn.n_obst > 0 ? g_scn.obst[0].id : 1, 10.0, 14.0, 0.2);
    n = ENCODE(voroplan_detection_t, &det);
    for (int k = 0; k < 3000; k++) {
        send_raw(g_ch.detection, g_buf, (size_t)n, VP_LCM_REJ_DUPLICATE);
    }
    check(wait_rejected(g_d.st.rejected + 3000, 20.0), "the flood was not counted in 20 s");
    t1 = vp_lcm_mono_us();
    printf("lcm_hostile: flood of 3000 duplicate detections: rejected_duplicate %lld (expected %lld), %.0f messages/s "
           "end to end (paced sender, status at the daemon's rate)\n",
           (long long)g_d.st.rejected_duplicate, (long long)g_expect[4], 3000.0 / ((t1 - t0) / 1e6));
    check(g_d.st.rejected_duplicate == g_expect[4], "flood: counter");

    /* 4. valid detections, each answered by a path: throughput of add + replan + publish */
    {
        /* counted by the daemon's status (paths_published): this client may drop some of the
         * roadmap and path messages while it sends */
        int64_t before, hbefore, want = 300;
        double end;
        pump_ms(100);
        before = g_d.st.paths_published;
        hbefore = g_d.st.handled;
        t0 = vp_lcm_mono_us();
        for (int k = 0; k < want; k++) {
            /* tiny obstacles in two rows along the top border, away from the path */
            make_detection(&det, 1000 + k, 5000 + k, (double)g_scn.ws_min.x + 0.5 + 0.036 * (k / 2),
                           (double)g_scn.ws_max.y - 0.05 - 0.03 * (k % 2), 0.01);
            n = ENCODE(voroplan_detection_t, &det);
            lcm_publish(g_lcm, g_ch.detection, g_buf, (unsigned)n);
            if (k % 20 == 19) {
                lcm_handle_timeout(g_lcm, 0);
                sleep_us(1000);
            }
        }
        end = vp_lcm_mono_us() + 20e6;
        while (g_d.st.paths_published - before < want && vp_lcm_mono_us() < end) {
            lcm_handle_timeout(g_lcm, 1);
        }
        t1 = vp_lcm_mono_us();
        printf("lcm_hostile: %lld valid detections -> %lld paths published in %.3f s: %.0f detections/s sustained "
               "(each: add + replan + path + roadmap; status at 20 Hz bounds the resolution)\n", (long long)want,
               (long long)(g_d.st.paths_published - before), (t1 - t0) / 1e6,
               (double)(g_d.st.paths_published - before) / ((t1 - t0) / 1e6));
        pump_ms(200);
        /* UDP may drop a message under load: every detection the daemon took got its path */
        check(g_d.st.paths_published - before == g_d.st.handled - hbefore, "a handled detection got no path");
        check(g_d.st.handled - hbefore >= want * 9 / 10, "more than 10% of the valid detections were lost");
    }

    /* 5. the original map again */
    make_map(&map, 2);
    voroplan_map_t_publish(g_lcm, g_ch.map, &map);
    make_request(&req, 3);
    voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &req);
    check(wait_path(3, -1, 5.0) && same_as_reference(), "the original map again: path differs");
    g_d.have_st = false;
    pump_ms(300);
    check(g_d.have_st, "the daemon stopped publishing status");
    printf("lcm_hostile: %s\n", g_fail == 0 ? "PASS" : "FAIL");
    lcm_it_path_free(&g_d.path);
    lcm_destroy(g_lcm);
    vp_scenario_free(&g_scn);
    return g_fail == 0 ? 0 : 1;
}
