/*
 * test_lcm_convert — the wall shapes of obstacle_t (SHAPE_SEGMENT, SHAPE_CAPSULE: vertices[0..2) the ends,
 * radius half the thickness) through the edge validation of apps/common/vp_lcm_convert.c: accepted walls
 * become the library's VP_SHAPE_SEGMENT / VP_SHAPE_CAPSULE with exactly the message's numbers and come
 * back unchanged (to_msg, encode, decode, from_msg), inside a map, a detection and a move; bad walls are
 * refused with the kind and a message naming the field. The circle and polygon rules are unchanged.
 * Exit 0 when every check holds.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vp_lcm_convert.h"

static int g_fail;

#define CHECK(cond, ...)                                                                                           \
    do {                                                                                                           \
        if (!(cond)) {                                                                                             \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                                                   \
            fprintf(stderr, __VA_ARGS__);                                                                          \
            fputc('\n', stderr);                                                                                   \
            g_fail++;                                                                                              \
        }                                                                                                          \
    } while (0)

static double g_xy[16][2];
static double *g_rows[16];

/* an obstacle_t message of a wall */
static voroplan_obstacle_t wall_msg(int32_t id, int8_t shape, double ax, double ay, double bx, double by, double r)
{
    voroplan_obstacle_t m;
    memset(&m, 0, sizeof m);
    for (int i = 0; i < 16; i++) {
        g_rows[i] = g_xy[i];
    }
    m.id = id;
    m.shape = shape;
    m.radius = r;
    m.n_vertices = 2;
    g_xy[0][0] = ax;
    g_xy[0][1] = ay;
    g_xy[1][0] = bx;
    g_xy[1][1] = by;
    m.vertices = g_rows;
    return m;
}

/* refused with this kind and a message containing `want` */
static void refused(const voroplan_obstacle_t *m, vp_lcm_reject_t kind, const char *want)
{
    vp_obstacle_t ob;
    vp_lcm_error_t err;
    vp_lcm_reject_t k;
    memset(&err, 0, sizeof err);
    k = vp_lcm_obstacle_from_msg(m, "detection: obstacle", &ob, &err);
    CHECK(k == kind, "expected %s for '%s', got %s (%s)", vp_lcm_reject_name(kind), want, vp_lcm_reject_name(k),
          err.msg);
    CHECK(k == VP_LCM_OK || strstr(err.msg, want) != NULL, "message '%s' does not contain '%s'", err.msg, want);
    CHECK(k == VP_LCM_OK || strstr(err.msg, "detection: obstacle (id ") != NULL, "message '%s' names no field",
          err.msg);
}

static void accepted_wall(int8_t shape, uint8_t lib_shape)
{
    voroplan_obstacle_t m = wall_msg(7, shape, 14.15, 3.0, 14.15, 9.0, 0.15);
    vp_obstacle_t ob, back;
    vp_lcm_obstacle_buf_t b;
    vp_lcm_error_t err;
    CHECK(vp_lcm_obstacle_from_msg(&m, "obstacle", &ob, &err) == VP_LCM_OK, "a wall is refused: %s", err.msg);
    CHECK(ob.id == 7 && ob.shape == lib_shape && ob.n_verts == 2, "wall: id %ld shape %u n_verts %u", (long)ob.id,
          (unsigned)ob.shape, (unsigned)ob.n_verts);
    CHECK(ob.verts[0].x == (vp_real)14.15 && ob.verts[0].y == (vp_real)3.0 && ob.verts[1].x == (vp_real)14.15 &&
              ob.verts[1].y == (vp_real)9.0 && ob.circle.r == (vp_real)0.15,
          "wall: the numbers changed in the conversion");
    CHECK(vp_obstacle_check(&ob) == VP_OK, "an accepted wall fails vp_obstacle_check");
    vp_lcm_obstacle_to_msg(&ob, &b);
    CHECK(b.msg.shape == shape && b.msg.n_vertices == 2 && b.msg.radius == 0.15 && b.msg.vertices[1][1] == 9.0,
          "to_msg: shape %d n %ld radius %g", (int)b.msg.shape, (long)b.msg.n_vertices, b.msg.radius);
    CHECK(vp_lcm_obstacle_from_msg(&b.msg, "back", &back, &err) == VP_LCM_OK, "back: %s", err.msg);
    CHECK(memcmp(&back, &ob, sizeof ob) == 0, "the wall changes on the way to a message and back");
}

/* a map of a circle, a polygon, a flat and a round wall, encoded and decoded as the daemon does */
static void map_roundtrip(void)
{
    vp_obstacle_t obs[4], out[4];
    vp_lcm_obstacle_buf_t b[4];
    voroplan_obstacle_t om[4];
    voroplan_map_t m, d;
    vp_planner_cfg_t cfg;
    vp_lcm_error_t err;
    size_t n = 0;
    static uint8_t buf[8192];
    int len;
    memset(obs, 0, sizeof obs);
    obs[0].id = 1;
    obs[0].shape = VP_SHAPE_CIRCLE;
    obs[0].circle.c.x = 6;
    obs[0].circle.c.y = 3;
    obs[0].circle.r = 1.2;
    obs[1].id = 2;
    obs[1].shape = VP_SHAPE_POLYGON;
    obs[1].n_verts = 3;
    obs[1].verts[0] = (vp_vec2_t){10, 1};
    obs[1].verts[1] = (vp_vec2_t){12, 1};
    obs[1].verts[2] = (vp_vec2_t){11, 2};
    CHECK(vp_segment_obstacle(&obs[2], (vp_vec2_t){14, 3}, (vp_vec2_t){14, 9}, 0.3, false) == VP_OK, "segment");
    obs[2].id = 3;
    CHECK(vp_segment_obstacle(&obs[3], (vp_vec2_t){2, 8}, (vp_vec2_t){5, 9}, 0.2, true) == VP_OK, "capsule");
    obs[3].id = 4;
    for (int i = 0; i < 4; i++) {
        vp_lcm_obstacle_to_msg(&obs[i], &b[i]);
        om[i] = b[i].msg;
    }
    memset(&m, 0, sizeof m);
    m.seq = 5;
    m.ws_max[0] = 20;
    m.ws_max[1] = 10;
    m.robot_radius = 0.3;
    m.safety = 0.1;
    m.n_obstacles = 4;
    m.obstacles = om;
    len = voroplan_map_t_encode(buf, 0, (int)sizeof buf, &m);
    CHECK(len > 0, "encode");
    CHECK(vp_lcm_decode_map(buf, (size_t)len, &d, &err) == VP_LCM_OK, "decode: %s", err.msg);
    vp_planner_cfg_default(&cfg);
    CHECK(vp_lcm_map_from_msg(&d, &cfg, out, 4, &n, &err) == VP_LCM_OK && n == 4, "map: %s", err.msg);
    for (size_t i = 0; i < n; i++) {
        CHECK(out[i].id == obs[i].id && out[i].shape == obs[i].shape && out[i].n_verts == obs[i].n_verts,
              "map obstacle %zu: id or shape", i);
        CHECK(obs[i].shape == VP_SHAPE_POLYGON || out[i].circle.r == obs[i].circle.r, "map obstacle %zu: radius", i);
        CHECK(memcmp(out[i].verts, obs[i].verts, obs[i].n_verts * sizeof obs[i].verts[0]) == 0,
              "map obstacle %zu: vertices", i);
    }
    voroplan_map_t_decode_cleanup(&d);
    {
        /* a wall with 3 vertices inside a map: refused, naming the obstacle */
        double x3[3][2] = {{1, 1}, {2, 2}, {3, 1}};
        double *r3[3] = {x3[0], x3[1], x3[2]};
        om[2].n_vertices = 3;
        om[2].vertices = r3;
        len = voroplan_map_t_encode(buf, 0, (int)sizeof buf, &m);
        CHECK(vp_lcm_decode_map(buf, (size_t)len, &d, &err) == VP_LCM_OK, "decode 2: %s", err.msg);
        CHECK(vp_lcm_map_from_msg(&d, &cfg, out, 4, &n, &err) == VP_LCM_REJ_COUNT &&
                  strstr(err.msg, "map: obstacles[2] (id 3): n_vertices: a wall has 2") != NULL,
              "map with a 3-vertex wall: %s", err.msg);
        voroplan_map_t_decode_cleanup(&d);
    }
}

static void detection_and_move(void)
{
    voroplan_detection_t det, d;
    voroplan_move_t mv, dm;
    vp_obstacle_t ob;
    vp_vec2_t pos;
    double heading;
    int32_t old_id;
    vp_lcm_error_t err;
    static uint8_t buf[2048];
    int len;
    memset(&det, 0, sizeof det);
    det.seq = 3;
    det.pose.x = 11.5;
    det.pose.y = 6;
    det.obstacle = wall_msg(101, VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT, 14.15, 3, 14.15, 9, 0.15);
    len = voroplan_detection_t_encode(buf, 0, (int)sizeof buf, &det);
    CHECK(vp_lcm_decode_detection(buf, (size_t)len, &d, &err) == VP_LCM_OK, "detection decode: %s", err.msg);
    CHECK(vp_lcm_detection_from_msg(&d, &pos, &heading, &ob, &err) == VP_LCM_OK && ob.shape == VP_SHAPE_SEGMENT &&
              ob.id == 101,
          "detection of a wall: %s", err.msg);
    voroplan_detection_t_decode_cleanup(&d);
    memset(&mv, 0, sizeof mv);
    mv.seq = 4;
    mv.old_id = 101;
    mv.obstacle = wall_msg(101, VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE, 14.15, 3, 14.15, 8, -0.15);
    len = voroplan_move_t_encode(buf, 0, (int)sizeof buf, &mv);
    CHECK(vp_lcm_decode_move(buf, (size_t)len, &dm, &err) == VP_LCM_OK, "move decode: %s", err.msg);
    CHECK(vp_lcm_move_from_msg(&dm, &pos, &heading, &old_id, &ob, &err) == VP_LCM_REJ_VALUE &&
              strstr(err.msg, "move: obstacle (id 101): radius: half the wall's thickness, must be > 0 (got -0.15)") !=
                  NULL,
          "move to a wall of negative thickness: %s", err.msg);
    voroplan_move_t_decode_cleanup(&dm);
}

int main(void)
{
    voroplan_obstacle_t m;
    accepted_wall(VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT, VP_SHAPE_SEGMENT);
    accepted_wall(VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE, VP_SHAPE_CAPSULE);

    /* counts: a wall has exactly its two ends */
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT, 0, 0, 1, 0, 0.1);
    m.n_vertices = 3;
    refused(&m, VP_LCM_REJ_COUNT, "n_vertices: a wall has 2 (its two ends) (got 3)");
    m.n_vertices = 0;
    refused(&m, VP_LCM_REJ_COUNT, "n_vertices: a wall has 2 (its two ends) (got 0)");
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE, 0, 0, 1, 0, 0.1);
    m.n_vertices = 1;
    refused(&m, VP_LCM_REJ_COUNT, "n_vertices: a wall has 2");
    /* values */
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT, 0, 0, 1, 0, 0.0);
    refused(&m, VP_LCM_REJ_VALUE, "radius: half the wall's thickness, must be > 0 (got 0)");
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE, 0, 0, 1, 0, NAN);
    refused(&m, VP_LCM_REJ_VALUE, "radius: half the wall's thickness, must be > 0 (got nan)");
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT, 0, 0, INFINITY, 0, 0.1);
    refused(&m, VP_LCM_REJ_VALUE, "vertices[1]: not a finite number");
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE, 2, 3, 2, 3, 0.1);
    refused(&m, VP_LCM_REJ_VALUE, "vertices: the two ends of a wall must differ");
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT, 0, 0, 1e6, 0, 0.1);
    refused(&m, VP_LCM_REJ_VALUE, "wall, flat ends");
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE, 0, 0, 40000, 0, 0.1);
    refused(&m, VP_LCM_REJ_VALUE, "wall, round ends");
    /* a flat wall thinner than the rounding of its corners (vp_segment_check) */
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT, 1000, 1000, 1001, 1000, 1e-14);
    refused(&m, VP_LCM_REJ_VALUE, "wall, flat ends");
    /* unknown shapes are still unknown */
    m = wall_msg(5, 4, 0, 0, 1, 0, 0.1);
    refused(&m, VP_LCM_REJ_VALUE, "shape: unknown value 4");
    m = wall_msg(5, -1, 0, 0, 1, 0, 0.1);
    refused(&m, VP_LCM_REJ_VALUE, "shape: unknown value -1");
    /* a polygon of two vertices is not a wall */
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_POLYGON, 0, 0, 1, 0, 0.1);
    refused(&m, VP_LCM_REJ_COUNT, "n_vertices: must be in 3..");
    /* the circle rules are unchanged */
    m = wall_msg(5, VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE, 0, 0, 1, 0, 0.5);
    refused(&m, VP_LCM_REJ_VALUE, "a circle has n_vertices 0 (got 2)");
    m.n_vertices = 0;
    refused(&m, VP_LCM_OK, "");

    map_roundtrip();
    detection_and_move();
    if (g_fail == 0) {
        printf("test_lcm_convert: all checks hold\n");
    }
    return g_fail == 0 ? 0 : 1;
}
