/*
 * lcm_fleet_spread URL — against two running daemons on URL, `vp_daemon --fleet 1` and `vp_daemon
 * --fleet 2` (lcm_fleet_spread.sh): every change one robot's perception stack reports reaches both
 * maps, the robot's own daemon and the other one, and both replan. In turn: robot 2 detects obstacle
 * 50 across both robots' straight lines; robot 2 moves it (50 -> 51); robot 1 moves 51 in place (the
 * same id, another circle); robot 1 forgets 51; robot 2 forgets obstacle 1 of the map both were given.
 * After each step, for each daemon:
 *   - what it holds: a robot that appears (a new id's first pose) makes every daemon publish its
 *     obstacles on <base><own>_SHARED; the set of ids and each circle must be exactly the expected
 *     ones (so a forget and the old half of a move really left the map);
 *   - its last path (its own robot's request, replanned after the change): OK, from the request's
 *     start to its goal, and every segment at least (radius + robot radius) from every obstacle the
 *     step leaves (this file's own arithmetic), longer than the straight line while obstacle 50/51
 *     blocks it, exactly the straight line (8 m) once it is forgotten;
 *   - status_t: fleet_shared counts the other robot's changes applied, nothing rejected.
 * Exit 0 when all hold.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "lcm_it.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"

#define MAX_OBS 16
#define MAX_PTS 256
#define ROBOT_R 0.25

typedef struct {
    int32_t id;
    double x, y, r;
} circ_t;

typedef struct {
    bool have_status;
    voroplan_status_t st;
    int snapshots;
    circ_t snap[MAX_OBS];
    int n_snap;
    int paths;
    int8_t path_status;
    double length;
    double pts[MAX_PTS][2];
    int n_pts;
} robot_t;

static robot_t g_r[3];
static int fails;

static int robot_of(const char *ch)
{
    return strncmp(ch, "VOROPLAN_R1_", 12) == 0 ? 1 : strncmp(ch, "VOROPLAN_R2_", 12) == 0 ? 2 : 0;
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    int k = robot_of(ch);
    (void)user;
    if (k != 0 && lcm_it_status(rb, &g_r[k].st)) {
        g_r[k].have_status = true;
    }
}

static void on_shared(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    voroplan_map_t m;
    vp_lcm_error_t err;
    int k = robot_of(ch);
    (void)user;
    if (k != 0 && vp_lcm_decode_map(rb->data, rb->data_size, &m, &err) == VP_LCM_OK) {
        robot_t *r = &g_r[k];
        r->snapshots++;
        r->n_snap = 0;
        for (int32_t i = 0; i < m.n_obstacles && r->n_snap < MAX_OBS; i++) {
            const voroplan_obstacle_t *o = &m.obstacles[i];
            circ_t c = {o->id, o->center[0], o->center[1], o->shape == VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE ? o->radius : -1.0};
            r->snap[r->n_snap++] = c;
        }
        voroplan_map_t_decode_cleanup(&m);
    }
}

static void on_path(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    voroplan_path_t m;
    vp_lcm_error_t err;
    int k = robot_of(ch);
    (void)user;
    if (k != 0 && vp_lcm_decode_path(rb->data, rb->data_size, &m, &err) == VP_LCM_OK) {
        robot_t *r = &g_r[k];
        r->paths++;
        r->path_status = m.status;
        r->length = m.length;
        r->n_pts = m.n_points < MAX_PTS ? m.n_points : MAX_PTS;
        for (int i = 0; i < r->n_pts; i++) {
            r->pts[i][0] = m.points[i][0];
            r->pts[i][1] = m.points[i][1];
        }
        voroplan_path_t_decode_cleanup(&m);
    }
}

static void spin(lcm_t *lcm, double seconds)
{
    double t_end = vp_lcm_mono_us() + seconds * 1e6;
    while (vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(lcm, 20);
    }
}

/* a fresh status of both daemons (each has handled everything sent before) */
static bool fresh_status(lcm_t *lcm)
{
    double t_end;
    spin(lcm, 0.4);
    g_r[1].have_status = g_r[2].have_status = false;
    t_end = vp_lcm_mono_us() + 3e6;
    while (!(g_r[1].have_status && g_r[2].have_status) && vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(lcm, 50);
    }
    return g_r[1].have_status && g_r[2].have_status;
}

static voroplan_obstacle_t circle(circ_t c)
{
    voroplan_obstacle_t o;
    memset(&o, 0, sizeof o);
    o.id = c.id;
    o.shape = VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE;
    o.center[0] = c.x;
    o.center[1] = c.y;
    o.radius = c.r;
    return o;
}

static voroplan_pose_t pose_at(double x, double y)
{
    voroplan_pose_t p;
    memset(&p, 0, sizeof p);
    p.x = x;
    p.y = y;
    return p;
}

/* distance from (px, py) to the segment a-b */
static double seg_dist(double px, double py, const double a[2], const double b[2])
{
    double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy, t = 0.0;
    if (l2 > 0.0) {
        t = ((px - a[0]) * dx + (py - a[1]) * dy) / l2;
        t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    }
    return hypot(a[0] + t * dx - px, a[1] + t * dy - py);
}

/* Ask for both daemons' snapshots: robot `who` appears (its first pose, far from the paths). */
static void snapshots(lcm_t *lcm, int who)
{
    char ch[32];
    voroplan_pose_t p = pose_at(9.3, 0.7);
    double t_end = vp_lcm_mono_us() + 3e6;
    int s1 = g_r[1].snapshots, s2 = g_r[2].snapshots;
    snprintf(ch, sizeof ch, "VOROPLAN_R%d_POSE", who);
    voroplan_pose_t_publish(lcm, ch, &p);
    while ((g_r[1].snapshots == s1 || g_r[2].snapshots == s2) && vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(lcm, 50);
    }
}

/* After a step: the statuses of what it did, both daemons' snapshots (robot *who, then *who + 1 next
 * time), and the statuses after them. */
static void settle(lcm_t *lcm, int *who)
{
    fresh_status(lcm);
    snapshots(lcm, (*who)++);
    fresh_status(lcm);
}

static void check(const char *step, int k, const circ_t *want, int n_want, bool straight, const double start[2],
                  const double goal[2], int64_t shared)
{
    robot_t *r = &g_r[k];
    /* what it holds */
    int matched = 0;
    for (int i = 0; i < r->n_snap; i++) {
        bool ok = false;
        for (int j = 0; j < n_want; j++) {
            ok = ok || (r->snap[i].id == want[j].id && r->snap[i].x == want[j].x && r->snap[i].y == want[j].y &&
                        r->snap[i].r == want[j].r);
        }
        matched += ok ? 1 : 0;
        if (!ok) {
            fprintf(stderr, "FAIL: %s: daemon %d holds obstacle %ld [%g, %g] r %g, not expected\n", step, k,
                    (long)r->snap[i].id, r->snap[i].x, r->snap[i].y, r->snap[i].r);
            fails++;
        }
    }
    if (matched != n_want || r->n_snap != n_want) {
        fprintf(stderr, "FAIL: %s: daemon %d's snapshot: %d obstacles, %d of the %d expected\n", step, k, r->n_snap,
                matched, n_want);
        fails++;
    }
    /* its path */
    if (r->path_status != VOROPLAN_PATH_T_STATUS_OK || r->n_pts < 2) {
        fprintf(stderr, "FAIL: %s: daemon %d's last path: status %d, %d points\n", step, k, r->path_status, r->n_pts);
        fails++;
        return;
    }
    if (r->pts[0][0] != start[0] || r->pts[0][1] != start[1] || fabs(r->pts[r->n_pts - 1][0] - goal[0]) > 1e-9 ||
        fabs(r->pts[r->n_pts - 1][1] - goal[1]) > 1e-9) {
        fprintf(stderr, "FAIL: %s: daemon %d's path is not from its start to its goal\n", step, k);
        fails++;
    }
    for (int i = 0; i + 1 < r->n_pts; i++) {
        for (int j = 0; j < n_want; j++) {
            double dist = seg_dist(want[j].x, want[j].y, r->pts[i], r->pts[i + 1]);
            if (dist < want[j].r + ROBOT_R - 1e-9) {
                fprintf(stderr, "FAIL: %s: daemon %d's path segment %d passes %.6f m from obstacle %ld's centre (< %g)\n",
                        step, k, i, dist, (long)want[j].id, want[j].r + ROBOT_R);
                fails++;
            }
        }
    }
    if (straight ? fabs(r->length - 8.0) > 1e-9 : !(r->length > 8.01)) {
        fprintf(stderr, "FAIL: %s: daemon %d's path: %.9f m, expected %s\n", step, k, r->length,
                straight ? "the straight 8 m (nothing in the way)" : "a detour (> 8.01 m)");
        fails++;
    }
    if (r->st.fleet_shared != shared || r->st.rejected != 0) {
        fprintf(stderr, "FAIL: %s: daemon %d: fleet_shared %lld (expected %lld), rejected %lld (expected 0)\n", step,
                k, (long long)r->st.fleet_shared, (long long)shared, (long long)r->st.rejected);
        fails++;
    }
    printf("  %s: daemon %d: %d obstacles as expected, path %.6f m (%d points), %lld changes of the other robot "
           "applied\n", step, k, r->n_snap, r->length, r->n_pts, (long long)r->st.fleet_shared);
}

int main(int argc, char **argv)
{
    static const double s1[2] = {1.0, 5.0}, g1[2] = {9.0, 5.0}, s2[2] = {9.0, 4.5}, g2[2] = {1.0, 4.5};
    const circ_t o1 = {1, 3.0, 2.0, 0.5}, o2 = {2, 7.0, 8.0, 0.5};
    const circ_t o50 = {50, 5.0, 4.75, 0.5}, o51 = {51, 5.0, 4.6, 0.6}, o51b = {51, 5.0, 4.9, 0.45};
    lcm_t *lcm;
    voroplan_obstacle_t obs[2];
    voroplan_map_t map;
    voroplan_plan_request_t req;
    int who = 10;
    if (argc != 2 || (lcm = lcm_create(argv[1])) == NULL) {
        fprintf(stderr, "usage: lcm_fleet_spread URL (vp_daemon --fleet 1 and --fleet 2 on it)\n");
        return 2;
    }
    lcm_subscribe(lcm, "VOROPLAN_R[12]_STATUS", on_status, NULL);
    lcm_subscribe(lcm, "VOROPLAN_R[12]_SHARED", on_shared, NULL);
    lcm_subscribe(lcm, "VOROPLAN_R[12]_PATH", on_path, NULL);
    if (!fresh_status(lcm)) {
        fprintf(stderr, "FAIL: no status from both daemons (VOROPLAN_R1_STATUS, VOROPLAN_R2_STATUS)\n");
        return 1;
    }

    /* both robots get the same map (ids global) and ask for their own paths */
    memset(&map, 0, sizeof map);
    obs[0] = circle(o1);
    obs[1] = circle(o2);
    map.ws_max[0] = 10.0;
    map.ws_max[1] = 10.0;
    map.robot_radius = ROBOT_R;
    map.n_obstacles = 2;
    map.obstacles = obs;
    memset(&req, 0, sizeof req);
    map.seq = 11;
    voroplan_map_t_publish(lcm, "VOROPLAN_R1_MAP", &map);
    req.request_id = 5;
    req.map_seq = 11;
    memcpy(req.start, s1, sizeof req.start);
    memcpy(req.goal, g1, sizeof req.goal);
    voroplan_plan_request_t_publish(lcm, "VOROPLAN_R1_PLAN_REQUEST", &req);
    map.seq = 21;
    voroplan_map_t_publish(lcm, "VOROPLAN_R2_MAP", &map);
    req.request_id = 6;
    req.map_seq = 21;
    memcpy(req.start, s2, sizeof req.start);
    memcpy(req.goal, g2, sizeof req.goal);
    voroplan_plan_request_t_publish(lcm, "VOROPLAN_R2_PLAN_REQUEST", &req);
    settle(lcm, &who);
    {
        circ_t w[2] = {o1, o2};
        check("the maps", 1, w, 2, true, s1, g1, 0);
        check("the maps", 2, w, 2, true, s2, g2, 0);
    }

    /* robot 2 detects obstacle 50 across both lines */
    {
        voroplan_detection_t m;
        memset(&m, 0, sizeof m);
        m.seq = 1;
        m.pose = pose_at(s2[0], s2[1]);
        m.obstacle = circle(o50);
        voroplan_detection_t_publish(lcm, "VOROPLAN_R2_DETECTION", &m);
        settle(lcm, &who);
        circ_t w[3] = {o1, o2, o50};
        check("robot 2 detects 50", 1, w, 3, false, s1, g1, 1);
        check("robot 2 detects 50", 2, w, 3, false, s2, g2, 0);
    }
    /* robot 2 moves it: 50 -> 51 */
    {
        voroplan_move_t m;
        memset(&m, 0, sizeof m);
        m.seq = 2;
        m.pose = pose_at(s2[0], s2[1]);
        m.old_id = 50;
        m.obstacle = circle(o51);
        voroplan_move_t_publish(lcm, "VOROPLAN_R2_MOVE", &m);
        settle(lcm, &who);
        circ_t w[3] = {o1, o2, o51};
        check("robot 2 moves 50 -> 51", 1, w, 3, false, s1, g1, 2);
        check("robot 2 moves 50 -> 51", 2, w, 3, false, s2, g2, 0);
    }
    /* robot 1 moves 51 in place (same id, another circle) */
    {
        voroplan_move_t m;
        memset(&m, 0, sizeof m);
        m.seq = 1;
        m.pose = pose_at(s1[0], s1[1]);
        m.old_id = 51;
        m.obstacle = circle(o51b);
        voroplan_move_t_publish(lcm, "VOROPLAN_R1_MOVE", &m);
        settle(lcm, &who);
        circ_t w[3] = {o1, o2, o51b};
        check("robot 1 moves 51 in place", 1, w, 3, false, s1, g1, 2);
        check("robot 1 moves 51 in place", 2, w, 3, false, s2, g2, 1);
    }
    /* robot 1 forgets 51: both lines are free again */
    {
        voroplan_forget_t m;
        memset(&m, 0, sizeof m);
        m.seq = 2;
        m.pose = pose_at(s1[0], s1[1]);
        m.obstacle_id = 51;
        voroplan_forget_t_publish(lcm, "VOROPLAN_R1_FORGET", &m);
        settle(lcm, &who);
        circ_t w[2] = {o1, o2};
        check("robot 1 forgets 51", 1, w, 2, true, s1, g1, 2);
        check("robot 1 forgets 51", 2, w, 2, true, s2, g2, 2);
    }
    /* robot 2 forgets obstacle 1 of the maps */
    {
        voroplan_forget_t m;
        memset(&m, 0, sizeof m);
        m.seq = 3;
        m.pose = pose_at(s2[0], s2[1]);
        m.obstacle_id = 1;
        voroplan_forget_t_publish(lcm, "VOROPLAN_R2_FORGET", &m);
        settle(lcm, &who);
        circ_t w[1] = {o2};
        check("robot 2 forgets map obstacle 1", 1, w, 1, true, s1, g1, 3);
        check("robot 2 forgets map obstacle 1", 2, w, 1, true, s2, g2, 2);
    }
    printf("lcm_fleet_spread: %s (%d paths from daemon 1, %d from daemon 2, %d and %d snapshots)\n",
           fails == 0 ? "every change reached both maps and both paths" : "MISMATCH", g_r[1].paths, g_r[2].paths,
           g_r[1].snapshots, g_r[2].snapshots);
    lcm_destroy(lcm);
    return fails == 0 ? 0 : 1;
}
