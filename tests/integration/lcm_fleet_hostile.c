/*
 * lcm_fleet_hostile URL — against a running `vp_daemon --fleet 1 --fleet-timeout 3` on URL: bad
 * and good messages on the other robots' channels (robot 2) and on its own, the daemon's status
 * checked exactly after each: garbage, a reserved (disc) id, a clash of ids, a known obstacle, a
 * new one, a NaN pose, a pose (a disc), its own pose (no disc), snapshots (garbage, reserved id,
 * a new obstacle), moves (applied, known, a clash that keeps the old one, a disc id), a forget, the
 * disc's timeout, channels of no robot (ignored), and a last snapshot naming exactly what is left.
 * Exit 0 when every counter is as expected.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "voroplan_detection_t.h"
#include "voroplan_forget_t.h"
#include "voroplan_map_t.h"
#include "voroplan_move_t.h"
#include "voroplan_plan_request_t.h"
#include "voroplan_pose_t.h"
#include "voroplan_status_t.h"
#include "lcm_it.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"

typedef struct {
    bool have;
    voroplan_status_t st;
    int snapshots;          /* robot 1's snapshots heard on VOROPLAN_R1_SHARED */
    int32_t snap_ids[8];    /* the ids of the last one */
    int32_t snap_n;
} ctx_t;

static void on_shared(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    ctx_t *c = user;
    voroplan_map_t m;
    vp_lcm_error_t err;
    (void)ch;
    if (vp_lcm_decode_map(rb->data, rb->data_size, &m, &err) == VP_LCM_OK) {
        c->snapshots++;
        c->snap_n = m.n_obstacles;
        for (int32_t i = 0; i < m.n_obstacles && i < 8; i++) {
            c->snap_ids[i] = m.obstacles[i].id;
        }
        voroplan_map_t_decode_cleanup(&m);
    }
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    ctx_t *c = user;
    (void)ch;
    if (lcm_it_status(rb, &c->st)) {
        c->have = true;
    }
}

/* the next status after a pause (the daemon has handled what was sent before it) */
static bool fresh_status(lcm_t *lcm, ctx_t *c)
{
    double t_end = vp_lcm_mono_us() + 3e6, settle = vp_lcm_mono_us() + 3e5;
    while (vp_lcm_mono_us() < settle) {
        lcm_handle_timeout(lcm, 20);
    }
    c->have = false;
    while (!c->have && vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(lcm, 50);
    }
    return c->have;
}

static voroplan_obstacle_t circle(int32_t id, double x, double y, double r)
{
    voroplan_obstacle_t o;
    memset(&o, 0, sizeof o);
    o.id = id;
    o.shape = VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE;
    o.center[0] = x;
    o.center[1] = y;
    o.radius = r;
    return o;
}

static void detection(lcm_t *lcm, const char *ch, int32_t seq, voroplan_obstacle_t o)
{
    voroplan_detection_t m;
    memset(&m, 0, sizeof m);
    m.seq = seq;
    m.pose.x = 1.0;
    m.pose.y = 5.0;
    m.obstacle = o;
    voroplan_detection_t_publish(lcm, ch, &m);
}

static void pose(lcm_t *lcm, const char *ch, double x, double y)
{
    voroplan_pose_t m;
    memset(&m, 0, sizeof m);
    m.x = x;
    m.y = y;
    voroplan_pose_t_publish(lcm, ch, &m);
}

static void move(lcm_t *lcm, int32_t seq, int32_t old_id, voroplan_obstacle_t o)
{
    voroplan_move_t m;
    memset(&m, 0, sizeof m);
    m.seq = seq;
    m.pose.x = 5.0;
    m.pose.y = 1.5;
    m.old_id = old_id;
    m.obstacle = o;
    voroplan_move_t_publish(lcm, "VOROPLAN_R2_MOVE", &m);
}

static void snapshot(lcm_t *lcm, const char *ch, voroplan_obstacle_t *obs, int32_t n)
{
    voroplan_map_t m;
    memset(&m, 0, sizeof m);
    m.seq = 1;
    m.ws_max[0] = 10.0;
    m.ws_max[1] = 10.0;
    m.robot_radius = 0.25;
    m.n_obstacles = n;
    m.obstacles = obs;
    voroplan_map_t_publish(lcm, ch, &m);
}

static int fails;

#define EXPECT(field, want)                                                                                       \
    do {                                                                                                          \
        if ((long long)c.st.field != (long long)(want)) {                                                         \
            fprintf(stderr, "FAIL: %s: %s = %lld, expected %lld\n", step, #field, (long long)c.st.field,          \
                    (long long)(want));                                                                           \
            fails++;                                                                                              \
        }                                                                                                         \
    } while (0)

int main(int argc, char **argv)
{
    lcm_t *lcm;
    ctx_t c;
    const char *step = "start";
    voroplan_map_t map;
    voroplan_obstacle_t obs[2], snap[2];
    voroplan_plan_request_t req;
    static const unsigned char garbage[7] = {1, 2, 3, 4, 5, 6, 7};
    if (argc != 2 || (lcm = lcm_create(argv[1])) == NULL) {
        fprintf(stderr, "usage: lcm_fleet_hostile URL (a vp_daemon --fleet 1 --fleet-timeout 3 on it)\n");
        return 2;
    }
    memset(&c, 0, sizeof c);
    lcm_subscribe(lcm, "VOROPLAN_R1_STATUS", on_status, &c);
    lcm_subscribe(lcm, "VOROPLAN_R1_SHARED", on_shared, &c);
    if (!fresh_status(lcm, &c)) {
        fprintf(stderr, "FAIL: no status from the daemon on VOROPLAN_R1_STATUS\n");
        return 1;
    }
    EXPECT(fleet_robot, 1);

    step = "own map and request";
    memset(&map, 0, sizeof map);
    obs[0] = circle(1, 3.0, 3.0, 0.5);
    obs[1] = circle(2, 7.0, 7.0, 0.5);
    map.seq = 11;
    map.ws_max[0] = 10.0;
    map.ws_max[1] = 10.0;
    map.robot_radius = 0.25;
    map.n_obstacles = 2;
    map.obstacles = obs;
    voroplan_map_t_publish(lcm, "VOROPLAN_R1_MAP", &map);
    memset(&req, 0, sizeof req);
    req.request_id = 5;
    req.map_seq = 11;
    req.start[0] = 1.0;
    req.start[1] = 5.0;
    req.goal[0] = 9.0;
    req.goal[1] = 5.0;
    voroplan_plan_request_t_publish(lcm, "VOROPLAN_R1_PLAN_REQUEST", &req);
    fresh_status(lcm, &c);
    EXPECT(n_obstacles, 2);
    EXPECT(rejected, 0);

    step = "robot 2: garbage detection, a disc id, a clash, a known one, a new one";
    lcm_publish(lcm, "VOROPLAN_R2_DETECTION", garbage, sizeof garbage);
    detection(lcm, "VOROPLAN_R2_DETECTION", 1, circle(2000000005, 5.0, 2.0, 0.3));
    detection(lcm, "VOROPLAN_R2_DETECTION", 2, circle(1, 3.0, 3.0, 0.6)); /* id 1, another radius */
    detection(lcm, "VOROPLAN_R2_DETECTION", 3, circle(2, 7.0, 7.0, 0.5)); /* exactly as held */
    detection(lcm, "VOROPLAN_R2_DETECTION", 4, circle(50, 5.0, 8.0, 0.4));
    fresh_status(lcm, &c);
    EXPECT(rejected_decode, 1);
    EXPECT(rejected_value, 1);
    EXPECT(rejected_duplicate, 1);
    EXPECT(fleet_clashes, 1);
    EXPECT(fleet_known, 1);
    EXPECT(fleet_shared, 1);
    EXPECT(n_obstacles, 3);

    step = "robot 1's own detection with a disc id";
    detection(lcm, "VOROPLAN_R1_DETECTION", 1, circle(2000000002, 5.0, 2.0, 0.3));
    fresh_status(lcm, &c);
    EXPECT(rejected_value, 2);
    EXPECT(n_obstacles, 3);

    step = "robot 2: a NaN pose, a pose; robot 1's own pose";
    pose(lcm, "VOROPLAN_R2_POSE", NAN, 1.0);
    pose(lcm, "VOROPLAN_R2_POSE", 5.0, 1.5);
    pose(lcm, "VOROPLAN_R1_POSE", 1.0, 5.0);
    fresh_status(lcm, &c);
    EXPECT(rejected_value, 3);
    EXPECT(fleet_discs, 1);
    EXPECT(fleet_poses, 1);
    EXPECT(n_obstacles, 4);
    /* robot 2 appeared: robot 1's daemon published what it holds (obstacles 1, 2, 50; not the disc) */
    {
        int seen = 0;
        for (int32_t i = 0; i < c.snap_n && i < 8; i++) {
            seen += c.snap_ids[i] == 1 || c.snap_ids[i] == 2 || c.snap_ids[i] == 50;
        }
        if (c.snapshots != 1 || c.snap_n != 3 || seen != 3) {
            fprintf(stderr, "FAIL: %s: %d snapshot(s) on VOROPLAN_R1_SHARED, the last with %ld obstacles (%d of 1, 2, 50); "
                    "expected one with exactly 1, 2, 50\n", step, c.snapshots, (long)c.snap_n, seen);
            fails++;
        }
    }

    step = "channels of no robot (R0, R100, R2_X): ignored";
    detection(lcm, "VOROPLAN_R0_DETECTION", 1, circle(70, 5.0, 5.0, 0.3));
    detection(lcm, "VOROPLAN_R100_DETECTION", 1, circle(71, 5.0, 5.0, 0.3));
    detection(lcm, "VOROPLAN_R02_DETECTION", 1, circle(72, 5.0, 5.0, 0.3));
    fresh_status(lcm, &c);
    EXPECT(n_obstacles, 4);
    EXPECT(rejected, 5);

    step = "robot 3's snapshots: garbage, a disc id, a new obstacle";
    lcm_publish(lcm, "VOROPLAN_R3_SHARED", garbage, sizeof garbage);
    snap[0] = circle(60, 2.0, 8.0, 0.3);
    snap[1] = circle(2000000001, 5.0, 5.0, 0.3);
    snapshot(lcm, "VOROPLAN_R3_SHARED", snap, 2);
    snapshot(lcm, "VOROPLAN_R3_SHARED", snap, 1);
    fresh_status(lcm, &c);
    EXPECT(rejected_decode, 2);
    EXPECT(rejected_value, 4);
    EXPECT(fleet_shared, 2);
    EXPECT(n_obstacles, 5);

    step = "robot 2 moves 60 -> 61";
    move(lcm, 6, 60, circle(61, 2.0, 8.5, 0.3));
    fresh_status(lcm, &c);
    EXPECT(fleet_shared, 3);
    EXPECT(n_obstacles, 5);
    step = "robot 2's move again (held already: known)";
    move(lcm, 7, 60, circle(61, 2.0, 8.5, 0.3));
    fresh_status(lcm, &c);
    EXPECT(fleet_known, 2);
    EXPECT(fleet_shared, 3);
    EXPECT(n_obstacles, 5);
    step = "robot 2 moves 61 onto id 2 with another shape (a clash: 61 stays)";
    move(lcm, 8, 61, circle(2, 2.0, 8.5, 0.3));
    fresh_status(lcm, &c);
    EXPECT(rejected_duplicate, 2);
    EXPECT(fleet_clashes, 2);
    EXPECT(fleet_shared, 3);
    EXPECT(n_obstacles, 5);
    step = "robot 2 moves 61 to a disc id";
    move(lcm, 9, 61, circle(2000000003, 2.0, 8.5, 0.3));
    fresh_status(lcm, &c);
    EXPECT(rejected_value, 5);
    EXPECT(n_obstacles, 5);

    step = "robot 2 forgets obstacle 50; then its disc times out";
    pose(lcm, "VOROPLAN_R2_POSE", 5.0, 1.5); /* its disc lives on (the steps above took about 2 s) */
    {
        voroplan_forget_t f;
        memset(&f, 0, sizeof f);
        f.seq = 5;
        f.pose.x = 5.0;
        f.pose.y = 1.5;
        f.obstacle_id = 50;
        voroplan_forget_t_publish(lcm, "VOROPLAN_R2_FORGET", &f);
    }
    fresh_status(lcm, &c);
    EXPECT(fleet_shared, 4);
    EXPECT(n_obstacles, 4);
    {
        double t_end = vp_lcm_mono_us() + 3.5e6;
        while (vp_lcm_mono_us() < t_end) {
            lcm_handle_timeout(lcm, 50);
        }
    }
    fresh_status(lcm, &c);
    EXPECT(fleet_discs, 0);
    EXPECT(fleet_timeouts, 1);
    EXPECT(n_obstacles, 3);
    EXPECT(rejected, 9);
    /* exactly 1, 2 and 61 are left (50 forgotten, 60 moved, 61 kept through the clash): robot 4
     * appears, robot 1's daemon publishes them */
    step = "what is left (robot 4 appears: a snapshot)";
    pose(lcm, "VOROPLAN_R4_POSE", 9.0, 1.0);
    fresh_status(lcm, &c);
    {
        int seen = 0;
        for (int32_t i = 0; i < c.snap_n && i < 8; i++) {
            seen += c.snap_ids[i] == 1 || c.snap_ids[i] == 2 || c.snap_ids[i] == 61;
        }
        if (c.snapshots != 2 || c.snap_n != 3 || seen != 3) {
            fprintf(stderr, "FAIL: %s: %d snapshot(s), the last with %ld obstacles (%d of 1, 2, 61); expected a second "
                    "one with exactly 1, 2, 61\n", step, c.snapshots, (long)c.snap_n, seen);
            fails++;
        }
    }
    printf("lcm_fleet_hostile: %s (status: %lld rejected, %lld shared, %lld known, %lld clashes, %lld poses, %lld "
           "timeouts)\n",
           fails == 0 ? "all counters as expected" : "MISMATCH", (long long)c.st.rejected,
           (long long)c.st.fleet_shared, (long long)c.st.fleet_known, (long long)c.st.fleet_clashes,
           (long long)c.st.fleet_poses, (long long)c.st.fleet_timeouts);
    lcm_destroy(lcm);
    return fails == 0 ? 0 : 1;
}
