/*
 * gen_lcm_seeds.c — writes the seed corpus of the LCM harness (one file per message: a type byte, then
 * the message as LCM encodes it) and the dictionary (each type's 8-byte fingerprint, the first bytes of
 * every encoding). Usage: gen_lcm_seeds CORPUS_DIR DICT_FILE. The outputs are checked in
 * (tests/fuzz/corpus/lcm/, tests/fuzz/lcm.dict); tools/fuzz --regen-seeds rewrites them.
 */
#include "voroplan_detection_t.h"
#include "voroplan_forget_t.h"
#include "voroplan_map_t.h"
#include "voroplan_move_t.h"
#include "voroplan_obstacle_t.h"
#include "voroplan_path_t.h"
#include "voroplan_plan_request_t.h"
#include "voroplan_pose_t.h"
#include "voroplan_roadmap_t.h"
#include "voroplan_status_t.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint8_t g_buf[1 << 16];
static const char *g_dir;
static FILE *g_dict;

static void put(int type, const char *name, int n)
{
    char path[512];
    FILE *f;
    uint8_t t = (uint8_t)type;
    if (n < 0) {
        fprintf(stderr, "gen_lcm_seeds: %s: encode failed\n", name);
        exit(1);
    }
    snprintf(path, sizeof path, "%s/%s", g_dir, name);
    f = fopen(path, "wb");
    if (f == NULL || fwrite(&t, 1, 1, f) != 1 || fwrite(g_buf, 1, (size_t)n, f) != (size_t)n || fclose(f) != 0) {
        fprintf(stderr, "gen_lcm_seeds: %s: cannot write\n", path);
        exit(1);
    }
}

static void fingerprint(const char *type)
{
    fprintf(g_dict, "fp_%s=\"", type);
    for (int i = 0; i < 8; i++) {
        fprintf(g_dict, "\\x%02X", g_buf[i]);
    }
    fprintf(g_dict, "\"\n");
}

int main(int argc, char **argv)
{
    double vx[6][2] = {{3, 4}, {9, 4}, {9, 6}, {7, 6}, {0, 0}, {0, 0}};
    double *rows[6] = {vx[0], vx[1], vx[2], vx[3], vx[4], vx[5]};
    voroplan_obstacle_t ob[3];
    voroplan_map_t map;
    if (argc != 3) {
        fprintf(stderr, "usage: gen_lcm_seeds CORPUS_DIR DICT_FILE\n");
        return 2;
    }
    g_dir = argv[1];
    g_dict = fopen(argv[2], "w");
    if (g_dict == NULL) {
        fprintf(stderr, "gen_lcm_seeds: %s: cannot write\n", argv[2]);
        return 1;
    }
    fprintf(g_dict, "# LCM fingerprints of the voroplan message types (written by gen_lcm_seeds)\n");
    memset(ob, 0, sizeof ob);
    ob[0] = (voroplan_obstacle_t){.id = 1, .shape = 0, .center = {6, 3}, .radius = 1.2, .n_vertices = 0, .vertices = rows};
    ob[1] = (voroplan_obstacle_t){.id = 4, .shape = 1, .n_vertices = 4, .vertices = rows};
    ob[2] = (voroplan_obstacle_t){.id = 7, .shape = 0, .center = {2, 8}, .radius = 0.5, .n_vertices = 0, .vertices = rows};

    memset(&map, 0, sizeof map);
    map.seq = 1;
    map.ws_max[0] = 12;
    map.ws_max[1] = 10;
    map.robot_radius = 0.25;
    map.safety = 0.3;
    map.n_obstacles = 3;
    map.obstacles = ob;
    put(0, "map_three", voroplan_map_t_encode(g_buf, 0, sizeof g_buf, &map));
    fingerprint("map_t");
    map.n_obstacles = 0;
    put(0, "map_empty", voroplan_map_t_encode(g_buf, 0, sizeof g_buf, &map));
    map.n_obstacles = 2;
    ob[2].id = 1; /* a duplicate id: rejected */
    map.obstacles = ob + 1;
    put(0, "map_duplicate", voroplan_map_t_encode(g_buf, 0, sizeof g_buf, &map));
    ob[2].id = 7;
    {
        voroplan_detection_t d;
        memset(&d, 0, sizeof d);
        d.seq = 3;
        d.pose.x = 1;
        d.pose.y = 2;
        d.pose.heading = 0.5;
        d.obstacle = ob[1];
        put(1, "detection_polygon", voroplan_detection_t_encode(g_buf, 0, sizeof g_buf, &d));
        fingerprint("detection_t");
        d.obstacle = ob[0];
        put(1, "detection_circle", voroplan_detection_t_encode(g_buf, 0, sizeof g_buf, &d));
    }
    {
        voroplan_plan_request_t r;
        memset(&r, 0, sizeof r);
        r.request_id = 1;
        r.start[0] = 1;
        r.start[1] = 1;
        r.goal[0] = 11;
        r.goal[1] = 9;
        r.diagram = 1;
        put(2, "plan_request", voroplan_plan_request_t_encode(g_buf, 0, sizeof g_buf, &r));
        fingerprint("plan_request_t");
    }
    {
        voroplan_pose_t p;
        memset(&p, 0, sizeof p);
        p.x = 4;
        p.y = 5;
        p.heading = 3.14;
        put(3, "pose", voroplan_pose_t_encode(g_buf, 0, sizeof g_buf, &p));
        fingerprint("pose_t");
    }
    {
        voroplan_path_t p;
        double pts[3][2] = {{1, 1}, {5, 2}, {11, 9}};
        double *pr[3] = {pts[0], pts[1], pts[2]};
        memset(&p, 0, sizeof p);
        p.seq = 1;
        p.request_id = 1;
        p.map_seq = 1;
        p.detection_seq = -1;
        p.length = 12.5;
        p.n_points = 3;
        p.points = pr;
        p.reason = "";
        put(4, "path_ok", voroplan_path_t_encode(g_buf, 0, sizeof g_buf, &p));
        fingerprint("path_t");
        p.status = 1;
        p.n_points = 0;
        p.length = 0;
        p.reason = "no path";
        put(4, "path_no_path", voroplan_path_t_encode(g_buf, 0, sizeof g_buf, &p));
    }
    {
        voroplan_roadmap_t m;
        double pts[2][2] = {{1, 1}, {5, 2}};
        double *pr[2] = {pts[0], pts[1]};
        int32_t ed[1][2] = {{0, 1}};
        int32_t *er[1] = {ed[0]};
        double ci[1][3] = {{3, 3, 1}};
        double *cr[1] = {ci[0]};
        memset(&m, 0, sizeof m);
        m.seq = 1;
        m.map_seq = 1;
        m.n_points = 2;
        m.points = pr;
        m.n_edges = 1;
        m.edges = er;
        m.n_circles = 1;
        m.circles = cr;
        put(5, "roadmap", voroplan_roadmap_t_encode(g_buf, 0, sizeof g_buf, &m));
        fingerprint("roadmap_t");
    }
    {
        voroplan_status_t s;
        memset(&s, 0, sizeof s);
        s.seq = 9;
        s.state = 1;
        s.handled = 5;
        s.last_error = "map: obstacles[3].radius: must be > 0 (got -1)";
        put(6, "status", voroplan_status_t_encode(g_buf, 0, sizeof g_buf, &s));
        fingerprint("status_t");
    }
    {
        voroplan_forget_t f;
        memset(&f, 0, sizeof f);
        f.seq = 4;
        f.pose.x = 3;
        f.pose.y = 2;
        f.pose.heading = -1;
        f.obstacle_id = 7;
        put(7, "forget", voroplan_forget_t_encode(g_buf, 0, sizeof g_buf, &f));
        fingerprint("forget_t");
    }
    {
        voroplan_move_t mv;
        memset(&mv, 0, sizeof mv);
        mv.seq = 5;
        mv.pose.x = 3;
        mv.pose.y = 2;
        mv.old_id = 7;
        mv.obstacle = ob[2];
        put(8, "move_circle", voroplan_move_t_encode(g_buf, 0, sizeof g_buf, &mv));
        fingerprint("move_t");
        mv.obstacle = ob[1];
        mv.obstacle.id = 9;
        put(8, "move_polygon", voroplan_move_t_encode(g_buf, 0, sizeof g_buf, &mv));
    }
    fprintf(g_dict, "count_max_u32=\"\\x7F\\xFF\\xFF\\xFF\"\ncount_neg=\"\\xFF\\xFF\\xFF\\xFF\"\n");
    fprintf(g_dict, "nan=\"\\x7F\\xF8\\x00\\x00\\x00\\x00\\x00\\x00\"\ninf=\"\\x7F\\xF0\\x00\\x00\\x00\\x00\\x00\\x00\"\n");
    fprintf(g_dict, "minus_one=\"\\xBF\\xF0\\x00\\x00\\x00\\x00\\x00\\x00\"\nzero=\"\\x00\\x00\\x00\\x00\\x00\\x00\\x00\\x00\"\n");
    fprintf(g_dict, "coord_max=\"\\x40\\xDD\\x4C\\x00\\x00\\x00\\x00\\x00\"\n");
    if (fclose(g_dict) != 0) {
        return 1;
    }
    return 0;
}
