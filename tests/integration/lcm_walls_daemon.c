/* lcm_walls_daemon: walls (obstacle_t SHAPE_SEGMENT / SHAPE_CAPSULE) through a running vp_daemon.
 * Usage: lcm_walls_daemon URL
 * 1. a map of a flat wall and a capsule, and a request: the path is the library's own plan on the same
 *    walls (cover model, exactly: same points and length);
 * 2. a detection of a flat wall across the route: added (n_obstacles 3), the new path is the library's
 *    plan from the detection's pose with the three walls;
 * 3. the same detection again with a new seq: answered as a repeat (status duplicates + 1), one path;
 * 4. a detection with that id and the same ends but twice the thickness: another obstacle with an id
 *    in use, rejected as a duplicate id (rejected_duplicate + 1), no path, the map unchanged
 *    (regress_wall_thickness_repeat: the daemon's "same obstacle" test compared a wall's ends only, so
 *    this was answered as a repeat and the thicker wall silently dropped);
 * 5. a malformed wall (three vertices): rejected as a count, naming the field.
 * Exit 0 on success, 1 with a line per failure. Every wait has a timeout. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "voroplan/voroplan.h"
#include "lcm_it.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"

static lcm_t *g_lcm;
static vp_lcm_channels_t g_ch;
static lcm_it_daemon_t g_d; /* the daemon's last status and path */
static int g_fail;
static vp_planner_t g_planner;
static vp_path_t g_ref;

static void check(bool ok, const char *what)
{
    if (!ok) {
        printf("lcm_walls_daemon: FAIL: %s\n", what);
        g_fail++;
    } else {
        printf("lcm_walls_daemon: ok: %s\n", what);
    }
}

static void pump_ms(int ms)
{
    lcm_it_pump_ms(g_lcm, ms);
}

static bool wait_path(int32_t req, int32_t det, double timeout_s)
{
    double end = vp_lcm_mono_us() + timeout_s * 1e6;
    while (vp_lcm_mono_us() < end) {
        lcm_handle_timeout(g_lcm, 10);
        if (g_d.path.request_id == req && g_d.path.detection_seq == det) {
            return true;
        }
    }
    return false;
}

/* the next status after now (the counters of what was sent before) */
static void fresh_status(void)
{
    g_d.have_st = false;
    pump_ms(150);
    for (int i = 0; i < 200 && !g_d.have_st; i++) {
        lcm_handle_timeout(g_lcm, 10);
    }
}

/* the daemon's last path equals the library's plan (cover model, the daemon's defaults) */
static bool same_as_library(const vp_obstacle_t *obst, size_t n, vp_vec2_t from, vp_vec2_t goal)
{
    vp_planner_cfg_t cfg;
    vp_plan_opts_t opts;
    vp_planner_cfg_default(&cfg);
    cfg.ws_min = (vp_vec2_t){0, 0};
    cfg.ws_max = (vp_vec2_t){20, 10};
    cfg.robot_radius = 0.3;
    cfg.safety = 0.1;
    vp_plan_opts_default(&opts);
    if (vp_planner_init(&g_planner, &cfg) != VP_OK) {
        return false;
    }
    for (size_t i = 0; i < n; i++) {
        if (vp_planner_add_obstacle(&g_planner, &obst[i]) != VP_OK) {
            return false;
        }
    }
    if (vp_planner_build(&g_planner) != VP_OK || vp_planner_plan(&g_planner, from, goal, &opts, &g_ref) != VP_OK) {
        return false;
    }
    if (g_d.path.pts == NULL || g_d.path.status != VOROPLAN_PATH_T_STATUS_OK || (vp_idx_t)g_d.path.n != g_ref.n ||
        g_d.path.length != (double)g_ref.length) {
        printf("lcm_walls_daemon: daemon %d points %.9g m, library %u points %.9g m\n", (int)g_d.path.n, g_d.path.length,
               (unsigned)g_ref.n, (double)g_ref.length);
        return false;
    }
    for (vp_idx_t i = 0; i < g_ref.n; i++) {
        if (g_d.path.pts[i][0] != (double)g_ref.pts[i].x || g_d.path.pts[i][1] != (double)g_ref.pts[i].y) {
            return false;
        }
    }
    return true;
}

static void publish_detection(int32_t seq, vp_vec2_t pos, const vp_obstacle_t *ob, int32_t n_vertices_override)
{
    voroplan_detection_t m;
    vp_lcm_obstacle_buf_t b;
    memset(&m, 0, sizeof m);
    vp_lcm_obstacle_to_msg(ob, &b);
    m.utime = vp_lcm_utime_now();
    m.seq = seq;
    m.pose.utime = m.utime;
    m.pose.x = (double)pos.x;
    m.pose.y = (double)pos.y;
    m.obstacle = b.msg;
    if (n_vertices_override > 0) {
        m.obstacle.n_vertices = n_vertices_override;
    }
    voroplan_detection_t_publish(g_lcm, g_ch.detection, &m);
}

int main(int argc, char **argv)
{
    vp_obstacle_t obst[3], thick;
    vp_lcm_obstacle_buf_t bufs[2];
    voroplan_obstacle_t om[2];
    voroplan_map_t map;
    voroplan_plan_request_t req;
    vp_vec2_t start = {1, 6}, goal = {19, 6}, pos = {11.5, 6};
    int64_t dup0, rej0, rejc0;
    long paths0;
    if (argc != 2) {
        fprintf(stderr, "usage: lcm_walls_daemon URL\n");
        return 2;
    }
    g_lcm = lcm_create(argv[1]);
    if (g_lcm == NULL) {
        printf("lcm_walls_daemon: FAIL: cannot start LCM on %s\n", argv[1]);
        return 1;
    }
    vp_lcm_channels_default(&g_ch, VP_LCM_DEFAULT_PREFIX);
    lcm_it_watch(g_lcm, &g_ch, &g_d);
    if (!lcm_it_wait_status(g_lcm, &g_d, 10000)) {
        printf("lcm_walls_daemon: FAIL: no status from the daemon\n");
        return 1;
    }

    /* 1. the map: a flat wall and a capsule */
    if (vp_segment_obstacle(&obst[0], (vp_vec2_t){5, 0.5}, (vp_vec2_t){5, 7.5}, 0.2, false) != VP_OK ||
        vp_segment_obstacle(&obst[1], (vp_vec2_t){8, 9.5}, (vp_vec2_t){9, 3}, 0.3, true) != VP_OK ||
        vp_segment_obstacle(&obst[2], (vp_vec2_t){14.15, 3}, (vp_vec2_t){14.15, 9.8}, 0.3, false) != VP_OK ||
        vp_segment_obstacle(&thick, (vp_vec2_t){14.15, 3}, (vp_vec2_t){14.15, 9.8}, 0.6, false) != VP_OK) {
        printf("lcm_walls_daemon: FAIL: vp_segment_obstacle\n");
        return 1;
    }
    obst[0].id = 1;
    obst[1].id = 2;
    obst[2].id = 101;
    thick.id = 101;
    for (int i = 0; i < 2; i++) {
        vp_lcm_obstacle_to_msg(&obst[i], &bufs[i]);
        om[i] = bufs[i].msg;
    }
    memset(&map, 0, sizeof map);
    map.utime = vp_lcm_utime_now();
    map.seq = 7001;
    map.ws_max[0] = 20;
    map.ws_max[1] = 10;
    map.robot_radius = 0.3;
    map.safety = 0.1;
    map.n_obstacles = 2;
    map.obstacles = om;
    voroplan_map_t_publish(g_lcm, g_ch.map, &map);
    pump_ms(100);
    memset(&req, 0, sizeof req);
    req.utime = vp_lcm_utime_now();
    req.request_id = 42;
    req.map_seq = 7001;
    req.start[0] = start.x;
    req.start[1] = start.y;
    req.goal[0] = goal.x;
    req.goal[1] = goal.y;
    voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &req);
    check(wait_path(42, -1, 5.0), "a path for the request on the map of two walls");
    check(same_as_library(obst, 2, start, goal), "it is the library's plan on the same walls (cover model)");

    /* 2. a wall detected across the route */
    g_d.path.request_id = -99;
    publish_detection(1, pos, &obst[2], 0);
    check(wait_path(42, 1, 5.0), "a path after the wall's detection");
    check(same_as_library(obst, 3, pos, goal), "it is the library's plan from the pose with the three walls");
    fresh_status();
    check(g_d.st.n_obstacles == 3, "the daemon holds 3 obstacles");
    dup0 = g_d.st.duplicates;
    rej0 = g_d.st.rejected_duplicate;
    rejc0 = g_d.st.rejected_count;

    /* 3. the same wall again: a repeat */
    g_d.path.request_id = -99;
    publish_detection(2, pos, &obst[2], 0);
    check(wait_path(42, 2, 5.0), "the same wall again is answered with a path");
    fresh_status();
    check(g_d.st.duplicates == dup0 + 1 && g_d.st.rejected_duplicate == rej0, "counted as a repeat, not a rejection");

    /* 4. the same id and ends, twice as thick: not the same obstacle */
    g_d.path.request_id = -99;
    paths0 = g_d.paths;
    publish_detection(3, pos, &thick, 0);
    pump_ms(400);
    fresh_status();
    check(g_d.st.rejected_duplicate == rej0 + 1 && g_d.st.duplicates == dup0 + 1,
          "regress_wall_thickness_repeat: a thicker wall with the id in use is rejected as a duplicate id");
    check(g_d.paths == paths0 && g_d.st.n_obstacles == 3, "no path for it, the map unchanged");

    /* 5. a wall of three vertices */
    publish_detection(4, pos, &obst[2], 3);
    pump_ms(300);
    fresh_status();
    check(g_d.st.rejected_count == rejc0 + 1, "a wall with n_vertices 3 is rejected as a count");

    lcm_it_path_free(&g_d.path);
    lcm_destroy(g_lcm);
    if (g_fail == 0) {
        printf("lcm_walls_daemon: PASS\n");
    }
    return g_fail == 0 ? 0 : 1;
}
