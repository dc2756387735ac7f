/*
 * lcm_fleet_cost URL SIDE [POSES] — the cost of another robot's pose to a fleet daemon, against a
 * running `vp_daemon --fleet 1` on URL (lcm_fleet_cost.sh). Robot 1 gets a map of SIDE x SIDE
 * circles (radius 0.4 on a 2 m grid, one street free each way through the middle) and a request
 * along its street; then robot 2 drives down the other street, one pose every 20 ms, 0.5 m apart
 * (POSES of them, default 150), through robot 1's path. Each pose is one local remove + add of robot
 * 2's disc and one replan of robot 1's request. Then the same map is sent again 3 times (a full build
 * + plan each: what the pose would cost without local updates). Between the two, robot 1 sends POSES
 * plan requests from its start (a replan with no update: path_t.plan_us).
 * Checked (the functional part only, no timing): every pose applied (status_t.fleet_poses), a path
 * published for each, every request answered, nothing rejected. Printed, not checked: status_t.fleet_pose_us_mean / _max
 * (the daemon's update + replan + publish per pose) and the daemon's build + plan of the same map
 * (path_t.plan_us of the map's path: decode, build, plan, publish).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "lcm_it.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"

typedef struct {
    bool have_status;
    voroplan_status_t st;
    int paths;
    int32_t last_map_seq;
    double last_plan_us;
    int8_t last_status;
    int replans;                 /* paths answering the replan-only requests (request_id >= 100) */
    double replan_sum, replan_max;
} ctx_t;

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    ctx_t *c = user;
    (void)ch;
    if (lcm_it_status(rb, &c->st)) {
        c->have_status = true;
    }
}

static void on_path(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    ctx_t *c = user;
    voroplan_path_t m;
    vp_lcm_error_t err;
    (void)ch;
    if (vp_lcm_decode_path(rb->data, rb->data_size, &m, &err) == VP_LCM_OK) {
        c->paths++;
        c->last_map_seq = m.map_seq;
        c->last_plan_us = m.plan_us;
        c->last_status = m.status;
        if (m.request_id >= 100) {
            c->replans++;
            c->replan_sum += m.plan_us;
            c->replan_max = m.plan_us > c->replan_max ? m.plan_us : c->replan_max;
        }
        voroplan_path_t_decode_cleanup(&m);
    }
}

static void spin(lcm_t *lcm, double seconds)
{
    double t_end = vp_lcm_mono_us() + seconds * 1e6;
    while (vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(lcm, 5);
    }
}

static bool fresh_status(lcm_t *lcm, ctx_t *c)
{
    double t_end;
    spin(lcm, 0.4);
    c->have_status = false;
    t_end = vp_lcm_mono_us() + 3e6;
    while (!c->have_status && vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(lcm, 50);
    }
    return c->have_status;
}

/* the map's path (path_t.map_seq == seq), within 20 s: its plan_us, or -1 */
static double map_path(lcm_t *lcm, ctx_t *c, int32_t seq)
{
    double t_end = vp_lcm_mono_us() + 20e6;
    while (c->last_map_seq != seq && vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(lcm, 50);
    }
    return c->last_map_seq == seq ? c->last_plan_us : -1.0;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y ? 1 : 0;
}

int main(int argc, char **argv)
{
    lcm_t *lcm;
    ctx_t c;
    voroplan_map_t map;
    voroplan_obstacle_t *obs;
    voroplan_plan_request_t req;
    int side, poses = 150, n = 0, fails = 0, paths0;
    double mid, builds[3];
    if (argc < 3 || argc > 4 || (side = atoi(argv[2])) < 5 || side > 100 || (argc == 4 && (poses = atoi(argv[3])) < 1) ||
        (lcm = lcm_create(argv[1])) == NULL) {
        fprintf(stderr, "usage: lcm_fleet_cost URL SIDE(5..100) [POSES] (a vp_daemon --fleet 1 on URL)\n");
        return 2;
    }
    mid = 2.0 * (double)(side / 2) + 1.0; /* the free streets: x = mid and y = mid */
    obs = calloc((size_t)side * (size_t)side, sizeof *obs);
    if (obs == NULL) {
        return 1;
    }
    for (int i = 0; i < side; i++) {
        for (int j = 0; j < side; j++) {
            double x = 2.0 * i + 1.0, y = 2.0 * j + 1.0;
            if (x == mid || y == mid) {
                continue;
            }
            obs[n].id = n + 1;
            obs[n].shape = VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE;
            obs[n].center[0] = x;
            obs[n].center[1] = y;
            obs[n].radius = 0.4;
            n++;
        }
    }
    memset(&c, 0, sizeof c);
    c.last_map_seq = -1;
    lcm_subscribe(lcm, "VOROPLAN_R1_STATUS", on_status, &c);
    lcm_subscribe(lcm, "VOROPLAN_R1_PATH", on_path, &c);
    if (!fresh_status(lcm, &c)) {
        fprintf(stderr, "FAIL: no status from the daemon on VOROPLAN_R1_STATUS\n");
        return 1;
    }
    memset(&map, 0, sizeof map);
    map.seq = 1;
    map.ws_max[0] = 2.0 * side;
    map.ws_max[1] = 2.0 * side;
    map.robot_radius = 0.25;
    map.safety = 0.05;
    map.n_obstacles = n;
    map.obstacles = obs;
    memset(&req, 0, sizeof req);
    req.request_id = 1;
    req.map_seq = VOROPLAN_PLAN_REQUEST_T_MAP_ANY;
    req.start[0] = 0.5;
    req.start[1] = mid;
    req.goal[0] = 2.0 * side - 0.5;
    req.goal[1] = mid;
    voroplan_map_t_publish(lcm, "VOROPLAN_R1_MAP", &map);
    voroplan_plan_request_t_publish(lcm, "VOROPLAN_R1_PLAN_REQUEST", &req);
    if (map_path(lcm, &c, 1) < 0.0 || c.last_status != VOROPLAN_PATH_T_STATUS_OK) {
        fprintf(stderr, "FAIL: no path on the %d-obstacle map\n", n);
        return 1;
    }
    fresh_status(lcm, &c);
    paths0 = c.paths;
    /* robot 2 down the street x = mid, through robot 1's */
    for (int p = 0; p < poses; p++) {
        voroplan_pose_t m;
        memset(&m, 0, sizeof m);
        m.utime = vp_lcm_utime_now();
        m.x = mid;
        m.y = 2.0 * side - 0.75 - 0.5 * (double)(p % (4 * side - 2));
        voroplan_pose_t_publish(lcm, "VOROPLAN_R2_POSE", &m);
        spin(lcm, 0.02);
    }
    fresh_status(lcm, &c);
    if (c.st.fleet_poses != poses || c.paths - paths0 < poses || c.st.rejected != 0) {
        fprintf(stderr, "FAIL: %lld of %d poses applied, %d paths for them, %lld rejected\n",
                (long long)c.st.fleet_poses, poses, c.paths - paths0, (long long)c.st.rejected);
        fails++;
    }
    printf("lcm_fleet_cost: %d obstacles: another robot's pose: update + replan mean %.0f us, max %.0f us (%lld poses)\n",
           n, c.st.fleet_pose_us_mean, c.st.fleet_pose_us_max, (long long)c.st.fleet_poses);
    /* a replan alone: robot 1 asks again from its start (new request ids), no update */
    for (int q = 0; q < poses; q++) {
        req.request_id = 100 + q;
        voroplan_plan_request_t_publish(lcm, "VOROPLAN_R1_PLAN_REQUEST", &req);
        spin(lcm, 0.02);
    }
    fresh_status(lcm, &c);
    if (c.replans != poses) {
        fprintf(stderr, "FAIL: %d of %d replan requests answered\n", c.replans, poses);
        fails++;
    }
    printf("lcm_fleet_cost: %d obstacles: a plan request alone (no update): plan mean %.0f us, max %.0f us (%d requests)\n",
           n, c.replans > 0 ? c.replan_sum / c.replans : 0.0, c.replan_max, c.replans);
    /* the same map again: a full build + plan, three times */
    for (int k = 0; k < 3; k++) {
        map.seq = 2 + k;
        voroplan_map_t_publish(lcm, "VOROPLAN_R1_MAP", &map);
        builds[k] = map_path(lcm, &c, map.seq);
        if (builds[k] < 0.0) {
            fprintf(stderr, "FAIL: no path after map %d\n", map.seq);
            fails++;
        }
        spin(lcm, 0.2);
    }
    qsort(builds, 3, sizeof builds[0], cmp_d);
    printf("lcm_fleet_cost: %d obstacles: the same map sent again: build + plan median %.0f us (of 3: %.0f .. %.0f)\n", n,
           builds[1], builds[0], builds[2]);
    free(obs);
    lcm_destroy(lcm);
    return fails == 0 ? 0 : 1;
}
