/* lcm_bigmap: a map of 12000 obstacles (about 400 KB on the wire) against a running vp_daemon.
 * Usage: lcm_bigmap URL ROUNDS
 * Each round publishes the map twice back to back (new seqs: the second arrives while the daemon
 * builds the first) and a request naming the second; the daemon must apply it
 * (status: map_seq and 12000 obstacles) and answer the request on it with the library's own plan
 * (this process, the same map). LCM's default receive buffer lost such a map in one of two runs;
 * the daemon asks for recv_buf_size (vp_lcm_util.h). Then a request naming a map that was never
 * sent must be counted in status_t.maps_missed and get no path.
 * ROUNDS 0: the daemon runs with a receive buffer smaller than one LCM fragment (lcm_bigmap.sh's
 * --recv-buf): the map, published once, must be lost and the loss counted (status_t.udp_drops, the
 * kernel's count at the daemon's sockets), and a request naming it counted in maps_missed, unanswered.
 * Exit 0 on success. */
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

#define N_OBST 12000
#define GRID 110 /* 110 x 110 > 12000 cells of 5 m */

static lcm_t *g_lcm;
static vp_lcm_channels_t g_ch;
static lcm_it_daemon_t g_d; /* the daemon's last status and path */
static vp_planner_t g_ref;
static vp_path_t g_refpath;
static vp_obstacle_t g_obst[N_OBST];
static vp_lcm_obstacle_buf_t g_buf[N_OBST];
static voroplan_obstacle_t g_msg[N_OBST];

static void pump(double s)
{
    double end = vp_lcm_mono_us() + s * 1e6;
    while (vp_lcm_mono_us() < end) {
        lcm_handle_timeout(g_lcm, 10);
    }
}

int main(int argc, char **argv)
{
    vp_planner_cfg_t cfg;
    vp_plan_opts_t opts;
    vp_vec2_t start = {1.0, 1.0}, goal = {548.0, 548.0};
    voroplan_map_t map;
    voroplan_plan_request_t req;
    int rounds, fails = 0;
    unsigned seed = 7;
    if (argc != 3) {
        fprintf(stderr, "usage: lcm_bigmap URL ROUNDS\n");
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    rounds = atoi(argv[2]);
    vp_planner_cfg_default(&cfg);
    cfg.ws_max.x = 550.0;
    cfg.ws_max.y = 550.0;
    cfg.robot_radius = 0.25;
    for (int i = 0; i < N_OBST; i++) { /* one small circle in each 5 m cell, jittered */
        int cx = i % GRID, cy = i / GRID;
        memset(&g_obst[i], 0, sizeof g_obst[i]);
        g_obst[i].id = i + 1;
        g_obst[i].shape = VP_SHAPE_CIRCLE;
        g_obst[i].circle.c.x = (vp_real)(5.0 * cx + 2.5 + (rand_r(&seed) % 1000) / 1000.0);
        g_obst[i].circle.c.y = (vp_real)(5.0 * cy + 2.5 + (rand_r(&seed) % 1000) / 1000.0);
        g_obst[i].circle.r = (vp_real)(0.3 + (rand_r(&seed) % 1000) / 2000.0);
        vp_lcm_obstacle_to_msg(&g_obst[i], &g_buf[i]);
        g_msg[i] = g_buf[i].msg;
        g_msg[i].vertices = g_buf[i].rows;
    }
    /* the reference */
    vp_plan_opts_default(&opts);
    {
        vp_err_t e = vp_planner_init(&g_ref, &cfg);
        for (int i = 0; i < N_OBST && e == VP_OK; i++) {
            e = vp_planner_add_obstacle(&g_ref, &g_obst[i]);
        }
        if (e == VP_OK) {
            e = vp_planner_build(&g_ref);
        }
        if (e == VP_OK) {
            e = vp_planner_plan(&g_ref, start, goal, &opts, &g_refpath);
        }
        if (e != VP_OK) {
            fprintf(stderr, "lcm_bigmap: the reference plan failed: %s\n", vp_strerror(e));
            return 2;
        }
        g_refpath.pts[0] = start;
    }
    g_lcm = lcm_create(argv[1]);
    if (g_lcm == NULL) {
        fprintf(stderr, "lcm_bigmap: cannot start LCM on %s\n", argv[1]);
        return 1;
    }
    vp_lcm_channels_default(&g_ch, VP_LCM_DEFAULT_PREFIX);
    lcm_it_watch(g_lcm, &g_ch, &g_d);
    if (!lcm_it_wait_status(g_lcm, &g_d, 5000)) {
        printf("lcm_bigmap: FAIL: no status from the daemon within 5 s\n");
        return 1;
    }
    memset(&map, 0, sizeof map);
    map.ws_min[0] = (double)cfg.ws_min.x;
    map.ws_min[1] = (double)cfg.ws_min.y;
    map.ws_max[0] = (double)cfg.ws_max.x;
    map.ws_max[1] = (double)cfg.ws_max.y;
    map.robot_radius = (double)cfg.robot_radius;
    map.n_obstacles = N_OBST;
    map.obstacles = g_msg;
    memset(&req, 0, sizeof req);
    req.start[0] = (double)start.x;
    req.start[1] = (double)start.y;
    req.goal[0] = (double)goal.x;
    req.goal[1] = (double)goal.y;
    printf("lcm_bigmap: map of %d obstacles: %d bytes encoded\n", N_OBST, voroplan_map_t_encoded_size(&map));
    if (rounds == 0) { /* the daemon's buffer cannot hold a fragment: the map is lost, and counted */
        int64_t drops0, missed0;
        map.seq = 299; /* first a map of 10 obstacles, which fits: the daemon then holds a map */
        map.n_obstacles = 10;
        voroplan_map_t_publish(g_lcm, g_ch.map, &map);
        map.n_obstacles = N_OBST;
        pump(1.0);
        drops0 = g_d.st.udp_drops;
        missed0 = g_d.st.maps_missed;
        fails += g_d.st.map_seq == 299 ? 0 : 1;
        map.seq = 300;
        voroplan_map_t_publish(g_lcm, g_ch.map, &map);
        pump(1.0);
        req.request_id = 700;
        req.map_seq = map.seq;
        voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &req);
        pump(1.0);
        printf("lcm_bigmap: a tiny receive buffer: a map of 10 obstacles %s; map %ld %s, status udp_drops %lld -> %lld, maps_missed %lld -> %lld, "
               "request answered: %s\n",
               g_d.st.map_seq >= 299 ? "applied" : "NOT applied", (long)map.seq,
               g_d.st.map_seq == map.seq ? "applied (not lost?)" : "not applied", (long long)drops0,
               (long long)g_d.st.udp_drops, (long long)missed0, (long long)g_d.st.maps_missed,
               g_d.path.request_id == req.request_id ? "yes (wrong)" : "no");
        fails += g_d.st.map_seq == map.seq ? 1 : 0;
        fails += drops0 >= 0 && g_d.st.udp_drops > drops0 ? 0 : 1;
        fails += g_d.st.maps_missed == missed0 + 1 && g_d.path.request_id != req.request_id ? 0 : 1;
    }
    for (int r = 0; r < rounds; r++) {
        double t0 = vp_lcm_mono_us(), end = t0 + 30e6;
        bool ok = false;
        /* two maps back to back: the second arrives while the daemon builds the first, and must wait
         * in the receive buffer (the kernel's default buffer does not hold it) */
        map.seq = 100 + 2 * r;
        voroplan_map_t_publish(g_lcm, g_ch.map, &map);
        map.seq = 101 + 2 * r;
        req.request_id = 500 + r;
        req.map_seq = map.seq;
        voroplan_map_t_publish(g_lcm, g_ch.map, &map); /* once: it must arrive */
        voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &req);
        while (vp_lcm_mono_us() < end && !(g_d.path.request_id == req.request_id && g_d.path.map_seq == map.seq)) {
            lcm_handle_timeout(g_lcm, 20);
        }
        pump(0.3);
        if (g_d.path.request_id == req.request_id && g_d.path.map_seq == map.seq && g_d.path.status == VOROPLAN_PATH_T_STATUS_OK &&
            g_d.path.n == (int32_t)g_refpath.n) {
            ok = true;
            for (int32_t i = 0; i < g_d.path.n; i++) {
                ok = ok && g_d.path.pts[i][0] == (double)g_refpath.pts[i].x && g_d.path.pts[i][1] == (double)g_refpath.pts[i].y;
            }
        }
        ok = ok && g_d.st.map_seq == map.seq && g_d.st.n_obstacles == N_OBST;
        printf("lcm_bigmap: round %d: map %ld %s (status: map %ld, %ld obstacles, maps_missed %lld), path %s, %.2f s\n",
               r, (long)map.seq, g_d.st.map_seq == map.seq ? "applied" : "NOT applied", (long)g_d.st.map_seq,
               (long)g_d.st.n_obstacles, (long long)g_d.st.maps_missed,
               ok ? "= the library's plan" : "missing or different", (vp_lcm_mono_us() - t0) / 1e6);
        fails += ok ? 0 : 1;
    }
    { /* a request for a map never sent: counted, not answered */
        int64_t before = g_d.st.maps_missed;
        req.request_id = 900;
        req.map_seq = 77777;
        voroplan_plan_request_t_publish(g_lcm, g_ch.plan_request, &req);
        pump(0.5);
        printf("lcm_bigmap: request for map 77777 (never sent): maps_missed %lld -> %lld, answered: %s\n",
               (long long)before, (long long)g_d.st.maps_missed, g_d.path.request_id == 900 ? "yes (wrong)" : "no");
        if (g_d.st.maps_missed != before + 1 || g_d.path.request_id == 900) {
            fails++;
        }
    }
    printf("lcm_bigmap: %s\n", fails == 0 ? "PASS" : "FAIL");
    lcm_it_path_free(&g_d.path);
    lcm_destroy(g_lcm);
    return fails == 0 ? 0 : 1;
}
