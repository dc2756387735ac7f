/*
 * test_planner.c — the facade: every error code, paths on degenerate and random maps, the clearance
 * rule, completeness of power mode against a grid search of the same free space, the map unchanged
 * by a plan, and the two searches agreeing.
 */
#include <voroplan/voroplan.h>
#include "vp_test_build.h"
#include "vp_test_support.h"
#include "../regress/oracle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static vp_planner_t g_planner;
static vp_path_t g_path;

/* ---- helpers ---------------------------------------------------------------------------------- */

/* Tolerance of clearance checks, relative to the map scale. */
static double tol_for(const vp_planner_t *p)
{
    double m = fabs((double)p->cfg.ws_min.x);
    if (fabs((double)p->cfg.ws_max.x) > m) m = fabs((double)p->cfg.ws_max.x);
    if (fabs((double)p->cfg.ws_max.y) > m) m = fabs((double)p->cfg.ws_max.y);
#ifdef VP_REAL_FLOAT
    return 2e-4 * (m + 1.0);
#else
    return 1e-8 * (m + 1.0);
#endif
}

/* The property the user cares about: the path runs from start to goal inside the shrunk workspace, and
 * every segment keeps from every obstacle's TRUE shape at least min(robot radius + safety, the
 * clearances of its ends) (tests/regress/oracle.h, independent geometry); and its length is right. */
static void check_path(const vp_planner_t *p, const vp_path_t *path, vp_vec2_t s, vp_vec2_t g)
{
    double tol = tol_for(p), len = 0.0;
    vp_idx_t i;
    assert_true(path->n >= 1);
    assert_true(fabs((double)path->pts[0].x - (double)s.x) <= tol && fabs((double)path->pts[0].y - (double)s.y) <= tol);
    assert_true(fabs((double)path->pts[path->n - 1].x - (double)g.x) <= tol &&
                fabs((double)path->pts[path->n - 1].y - (double)g.y) <= tol);
    for (i = 0; i < path->n; ++i) {
        double x = (double)path->pts[i].x, y = (double)path->pts[i].y;
        double r = (double)p->cfg.robot_radius;
        assert_true(x >= (double)p->cfg.ws_min.x + r - tol && x <= (double)p->cfg.ws_max.x - r + tol);
        assert_true(y >= (double)p->cfg.ws_min.y + r - tol && y <= (double)p->cfg.ws_max.y - r + tol);
        if (i > 0) {
            len += hypot(x - (double)path->pts[i - 1].x, y - (double)path->pts[i - 1].y);
        }
    }
    assert_true(fabs(len - (double)path->length) <= 1e-3 * (len + 1.0));
    if (path->kind == VP_PATH_SHORTEST) {
        /* the exact shortest path is no longer than the roadmap path (power mode; the voronoi-mode roadmap
         * may pass through merged circles where start or goal lie inside them) */
        assert_true(path->n_raw == 0 || p->cfg.diagram != VP_DIAGRAM_POWER || (double)path->length_exact <= (double)path->length_raw * (1.0 + 1e-5) + tol);
    } else {
        assert_true((double)path->length <= (double)path->length_raw * (1.0 + 1e-5) + tol);
    }
    {
        char msg[256];
        if (oracle_check_path(p, path, s, g, msg, sizeof(msg)) != 0) {
            print_error("%s\n", msg);
            fail();
        }
    }
}

static void plan_ok(vp_planner_t *p, vp_vec2_t s, vp_vec2_t g)
{
    vp_plan_opts_t opts;
    vp_err_t err;
    vp_plan_opts_default(&opts);
    opts.count_both = true;
    err = vp_planner_plan(p, s, g, &opts, &g_path);
    if (err != VP_OK) {
        print_error("plan (%g,%g)->(%g,%g): %s\n", (double)s.x, (double)s.y, (double)g.x, (double)g.y,
                    vp_strerror(err));
    }
    assert_int_equal(err, VP_OK);
    check_path(p, &g_path, s, g);
    assert_true(g_path.evals_improved <= g_path.evals_classical);
    assert_true(g_path.evals_classical <= (uint32_t)g_path.path_points * (uint32_t)(g_path.path_points - 1) / 2u);
}

/* ---- errors ----------------------------------------------------------------------------------- */

static void test_init_errors(void **state)
{
    vp_planner_cfg_t cfg;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.25, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    cfg.ws_min.x = (vp_real)NAN;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.25, 0.1, VP_DIAGRAM_POWER);
    cfg.robot_radius = (vp_real)INFINITY;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 10, 0, 0, 10, 0.25, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.0, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 10, 10, -1.0, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.25, -0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.25, 0.1, (vp_diagram_t)7);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 0.4, 10, 0.25, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 1e6, 10, 0.25, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_RANGE);
}

static void test_obstacle_errors(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t ob;
    vp_idx_t i;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 40, 40, 0.25, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    ob = circle_ob(1, 5, 5, -1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_ERR_INVALID);
    ob = circle_ob(1, NAN, 5, 1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_ERR_INVALID);
    ob = box_ob(1, 2, 2, 2, 3); /* zero area */
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_ERR_INVALID);
    assert_int_equal(g_planner.n_obst, 0);
    ob = circle_ob(1, 5, 5, 1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(1, 2, 2, 1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_ERR_DUPLICATE);
    assert_int_equal(g_planner.n_obst, 1);
    assert_int_equal(vp_planner_find_obstacle(&g_planner, 1), 0);
    assert_int_equal(vp_planner_find_obstacle(&g_planner, 2), VP_NONE);
    /* capacity: MAX fits, MAX + 1 does not, and the state is kept */
    for (i = 1; i < VP_MAX_OBSTACLES; ++i) {
        ob = circle_ob((int32_t)(i + 1), 1.0 + 38.0 * (double)(i % 17) / 17.0, 1.0 + 38.0 * (double)(i / 17) / 18.0, 0.3);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    }
    assert_int_equal(g_planner.n_obst, VP_MAX_OBSTACLES);
    ob = circle_ob(100000, 5, 5, 0.1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_ERR_CAPACITY);
    assert_int_equal(g_planner.n_obst, VP_MAX_OBSTACLES);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    plan_ok(&g_planner, v2(0.5, 0.5), v2(39.5, 39.5));
}

static void test_plan_errors(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t ob;
    vp_plan_opts_t opts;
    int32_t hit = 0;
    (void)state;
    vp_plan_opts_default(&opts);
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.25, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    assert_int_equal(vp_planner_plan(&g_planner, v2(1, 1), v2(9, 9), &opts, &g_path), VP_ERR_STATE);
    ob = box_ob(7, 4, 4, 6, 6);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    assert_int_equal(vp_planner_plan(&g_planner, v2(NAN, 1), v2(9, 9), &opts, &g_path), VP_ERR_INVALID);
    assert_int_equal(vp_planner_plan(&g_planner, v2(0.1, 1), v2(9, 9), &opts, &g_path), VP_ERR_OUTSIDE);
    assert_int_equal(vp_planner_plan(&g_planner, v2(1, 1), v2(9, 9.9), &opts, &g_path), VP_ERR_OUTSIDE);
    assert_int_equal(vp_planner_plan(&g_planner, v2(5, 5), v2(9, 9), &opts, &g_path), VP_ERR_COLLISION);
    assert_int_equal(vp_planner_plan(&g_planner, v2(1, 1), v2(6.2, 5), &opts, &g_path), VP_ERR_COLLISION);
    assert_int_equal(vp_planner_check_position(&g_planner, v2(6.2, 5), &hit), VP_ERR_COLLISION);
    assert_int_equal(hit, 7);
    assert_int_equal(vp_planner_check_position(&g_planner, v2(6.3, 5), &hit), VP_OK);
    /* adding an obstacle to a built map updates it: it stays built and plans around the newcomer */
    ob = circle_ob(8, 2, 8, 0.5);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    assert_true(g_planner.built);
    plan_ok(&g_planner, v2(1, 1), v2(9, 9));
    assert_int_equal(vp_planner_plan(&g_planner, v2(2, 8.6), v2(9, 9), &opts, &g_path), VP_ERR_COLLISION);
    assert_int_equal(vp_planner_remove_obstacle(&g_planner, 12345), VP_ERR_NOT_FOUND);
}

/* A wall across the workspace: no path, in both modes; the map stays usable. */
static void test_no_path(void **state)
{
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_planner_cfg_t cfg;
        vp_obstacle_t ob;
        vp_plan_opts_t opts;
        int i;
        vp_test_cfg(&cfg, 0, 0, 10, 6, 0.25, 0.1, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        for (i = 0; i < 7; ++i) {
            ob = circle_ob(i + 1, 5.0, 0.5 + (double)i * 0.85, 0.5);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        vp_plan_opts_default(&opts);
        opts.count_both = true;
        assert_int_equal(vp_planner_plan(&g_planner, v2(1, 3), v2(9, 3), &opts, &g_path), VP_ERR_NO_PATH);
        assert_int_equal(g_path.n, 0);
        plan_ok(&g_planner, v2(1, 3), v2(2, 5)); /* same side still plans */
    }
}

/* ---- degenerate maps --------------------------------------------------------------------------- */

static void test_empty_map(void **state)
{
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_planner_cfg_t cfg;
        vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0.15, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        plan_ok(&g_planner, v2(1, 7.5), v2(19, 7.5));
        /* nothing in the way: string pulling gives the straight segment */
        assert_int_equal(g_path.n, 2);
        assert_true(fabs((double)g_path.length - 18.0) < 1e-3);
        plan_ok(&g_planner, v2(3, 3), v2(3, 3));
    }
}

static void test_one_two_obstacles(void **state)
{
    int mode, n;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        for (n = 1; n <= 2; ++n) {
            vp_planner_cfg_t cfg;
            vp_obstacle_t ob;
            vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0.15, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
            assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
            ob = circle_ob(1, 10, 7.5, 2.0);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
            if (n == 2) {
                ob = box_ob(2, 14, 2, 16, 5);
                assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
            }
            assert_int_equal(vp_planner_build(&g_planner), VP_OK);
            plan_ok(&g_planner, v2(1, 7.5), v2(19, 7.5));
            assert_true((double)g_path.length > 18.0); /* it had to go around */
            plan_ok(&g_planner, v2(19, 1), v2(1, 14));
        }
    }
}

static void test_collinear_centres(void **state)
{
    int mode, i;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_planner_cfg_t cfg;
        vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0.1, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        for (i = 0; i < 6; ++i) {
            vp_obstacle_t ob = circle_ob(i + 1, 2.0 + 3.0 * i, 2.0 + 2.0 * i, 0.6);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        assert_true(g_planner.tri.dim <= 1);
        plan_ok(&g_planner, v2(1, 14), v2(19, 1));
        plan_ok(&g_planner, v2(3.5, 4.5), v2(16, 12.2));
    }
}

static void test_cocircular_ring_and_grid(void **state)
{
    int mode, i, j;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_planner_cfg_t cfg;
        vp_test_cfg(&cfg, 0, 0, 20, 20, 0.2, 0.05, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        /* a square grid: every in-circle test of four neighbours is exactly 0 */
        for (i = 0; i < 5; ++i) {
            for (j = 0; j < 5; ++j) {
                vp_obstacle_t ob = circle_ob(i * 5 + j + 1, 2.0 + 4.0 * i, 2.0 + 4.0 * j, 0.8);
                assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
            }
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        plan_ok(&g_planner, v2(0.5, 0.5), v2(19.5, 19.5));
        plan_ok(&g_planner, v2(4, 4), v2(16, 8));
        /* a ring: points on one circle */
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        for (i = 0; i < 12; ++i) {
            double a = 2.0 * M_PI * i / 12.0;
            vp_obstacle_t ob = circle_ob(i + 1, 10.0 + 6.0 * cos(a), 10.0 + 6.0 * sin(a), 0.7);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        plan_ok(&g_planner, v2(10, 10), v2(19, 19));
    }
}

static void test_far_from_origin(void **state)
{
    int mode, i;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_planner_cfg_t cfg;
        vp_test_cfg(&cfg, 1000, 1000, 1020, 1015, 0.25, 0.15, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        for (i = 0; i < 8; ++i) {
            vp_obstacle_t ob = circle_ob(i + 1, 1003.0 + 2.0 * i, 1003.0 + (double)((i * 7) % 9), 0.6);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        plan_ok(&g_planner, v2(1001, 1007.5), v2(1019, 1007.5));
    }
}

/* Obstacles with one centre: power mode hides the smaller circle, voronoi mode merges them. */
static void test_duplicate_centres(void **state)
{
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_planner_cfg_t cfg;
        vp_obstacle_t ob;
        vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0.1, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        ob = circle_ob(1, 10, 7.5, 1.0);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        ob = circle_ob(2, 10, 7.5, 2.0);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        ob = box_ob(3, 9, 6.5, 11, 8.5); /* its circumscribed circle has the same centre too */
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        ob = circle_ob(4, 4, 4, 0.5);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        if (mode == 0) {
            assert_int_equal(g_planner.tri.n_active, 2);
        } else {
            assert_int_equal(g_planner.n_gen, 2);
        }
        plan_ok(&g_planner, v2(1, 7.5), v2(19, 7.5));
        assert_true((double)g_path.length > 18.0);
    }
}

/* Start inside an inflated circle but not in collision: the path leaves straight away from it. */
static void test_start_inside_inflated(void **state)
{
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_planner_cfg_t cfg;
        vp_obstacle_t ob;
        vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0.5, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        ob = circle_ob(1, 10, 7.5, 1.0);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        ob = circle_ob(2, 4, 3, 1.0);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        /* 1.4 m from the centre: 0.4 from the shape (> radius 0.25), inside the 1.75 inflated circle */
        plan_ok(&g_planner, v2(8.6, 7.5), v2(19, 7.5));
        plan_ok(&g_planner, v2(1, 1), v2(11.2, 8.3));
    }
}

/* Power mode keeps the corridors between close polygons that voronoi mode merges away. */
static void test_corridors(void **state)
{
    vp_planner_cfg_t cfg;
    vp_plan_opts_t opts;
    int i, mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_test_cfg(&cfg, 0, 0, 12, 8, 0.2, 0.05, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        /* two rows of long boxes with a 1.2 m corridor between them; their circumscribed circles overlap */
        for (i = 0; i < 5; ++i) {
            vp_obstacle_t ob = box_ob(i + 1, 1.0 + 2.0 * i, 0.0, 2.9 + 2.0 * i, 3.4);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
            ob = box_ob(i + 11, 1.0 + 2.0 * i, 4.6, 2.9 + 2.0 * i, 8.0);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        vp_plan_opts_default(&opts);
        if (mode == 0) {
            /* the power diagram of the circumscribed circles still has a way through (the boxes' circles
             * overlap each other, but the corridor's middle line stays outside them) */
            vp_err_t err = vp_planner_plan(&g_planner, v2(0.5, 4), v2(11.5, 4), &opts, &g_path);
            if (err == VP_OK) {
                check_path(&g_planner, &g_path, v2(0.5, 4), v2(11.5, 4));
            }
            assert_true(err == VP_OK || err == VP_ERR_NO_PATH);
            assert_true(g_planner.n_gen == 10);
        } else {
            assert_true(g_planner.n_gen < 10); /* merged */
        }
    }
}

/* ---- random maps ------------------------------------------------------------------------------- */

static void random_map(vp_planner_t *p, vp_diagram_t mode, int n, double w, double h, double rmax)
{
    vp_planner_cfg_t cfg;
    int i;
    vp_test_cfg(&cfg, 0, 0, w, h, 0.2, vp_test_uniform(0.0, 0.2), mode);
    assert_int_equal(vp_planner_init(p, &cfg), VP_OK);
    for (i = 0; i < n; ++i) {
        vp_obstacle_t ob = random_obstacle(i + 1, w, h, rmax);
        assert_int_equal(vp_planner_add_obstacle(p, &ob), VP_OK);
    }
    assert_int_equal(vp_planner_build(p), VP_OK);
}

static bool free_in_model(const vp_planner_t *p, double x, double y, double margin)
{
    vp_idx_t k;
    double infl = (double)p->cfg.robot_radius + (double)p->cfg.safety;
    for (k = 0; k < p->n_obst; ++k) {
        double R = (double)p->ocirc[k].r + infl;
        if (hypot(x - (double)p->ocirc[k].c.x, y - (double)p->ocirc[k].c.y) < R + margin) {
            return false;
        }
    }
    return true;
}

static bool random_free_point(const vp_planner_t *p, vp_vec2_t *out, double margin)
{
    int tries;
    double r = (double)p->cfg.robot_radius;
    for (tries = 0; tries < 1000; ++tries) {
        double x = vp_test_uniform((double)p->cfg.ws_min.x + r + margin, (double)p->cfg.ws_max.x - r - margin);
        double y = vp_test_uniform((double)p->cfg.ws_min.y + r + margin, (double)p->cfg.ws_max.y - r - margin);
        if (free_in_model(p, x, y, margin)) {
            *out = v2(x, y);
            return true;
        }
    }
    return false;
}

static void test_random_paths(void **state)
{
    int iters = vp_test_iters(120), it;
    int asked[2] = {0, 0}, found[2] = {0, 0};
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_diagram_t mode = (it % 2) ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        int n = (int)vp_test_randint(0, 60), q;
        random_map(&g_planner, mode, n, 20, 15, 0.9);
        for (q = 0; q < 4; ++q) {
            vp_vec2_t s, g;
            vp_plan_opts_t opts;
            vp_err_t err;
            if (!random_free_point(&g_planner, &s, 0.0) || !random_free_point(&g_planner, &g, 0.0)) {
                continue;
            }
            vp_plan_opts_default(&opts);
            opts.count_both = true;
            opts.search = (q % 2) ? VP_SEARCH_CLASSICAL : VP_SEARCH_IMPROVED;
            opts.shortcut = q < 3;
            err = vp_planner_plan(&g_planner, s, g, &opts, &g_path);
            assert_true(err == VP_OK || err == VP_ERR_NO_PATH);
            asked[it % 2]++;
            if (err == VP_OK) {
                found[it % 2]++;
                check_path(&g_planner, &g_path, s, g);
            }
        }
    }
    printf("# random paths: power %d of %d queries found a path, voronoi %d of %d\n", found[0], asked[0], found[1],
           asked[1]);
    /* start and goal are free in the circle model, on maps of 0-60 obstacles in 300 m^2. Measured
     * (VP_TEST_ITERS=3000, double): power 5981 of 6000 (99.7 %), voronoi 3101 of 6000 (51.7 %: the
     * merge walls off corridors). A planner that silently says no_path too often fails here. The four
     * queries of a map succeed or fail together, so the spread is that of the maps, not of the
     * queries: over 40 seeds at 30 voronoi maps (120 queries) 62.8 found, standard deviation 8.9 (a
     * binomial would give 5.5), and a bound of 30 % failed 2 seeds in 160 (274505401082436,
     * 221306659469485: 34 and 35 of 120). Now 60 maps per mode (240 queries: mean ~126, sd ~12.6) and
     * bounds of 90 % / 25 %, more than 5 standard deviations below. */
    if (asked[0] >= 40) {
        assert_true(found[0] >= (asked[0] * 90) / 100);
    }
    if (asked[1] >= 40) {
        assert_true(found[1] >= (asked[1] * 25) / 100);
    }
}

/* A plan leaves the built map exactly as it was. */
static void test_plan_keeps_map(void **state)
{
    static vp_roadmap_t before;
    vp_vec2_t s, g;
    vp_idx_t i;
    vp_real len1;
    (void)state;
    random_map(&g_planner, VP_DIAGRAM_POWER, 40, 20, 15, 0.8);
    memcpy(&before, &g_planner.rm, sizeof(before));
    assert_true(random_free_point(&g_planner, &s, 0.0));
    assert_true(random_free_point(&g_planner, &g, 0.0));
    {
        vp_plan_opts_t opts;
        vp_err_t e1, e2;
        vp_plan_opts_default(&opts);
        e1 = vp_planner_plan(&g_planner, s, g, &opts, &g_path);
        len1 = g_path.length;
        e2 = vp_planner_plan(&g_planner, s, g, &opts, &g_path);
        assert_int_equal(e1, e2);
        if (e1 == VP_OK) {
            assert_true(len1 == g_path.length);
        }
    }
    assert_int_equal(before.n_pts, g_planner.rm.n_pts);
    assert_int_equal(before.n_edges, g_planner.rm.n_edges);
    assert_memory_equal(before.edge, g_planner.rm.edge, sizeof(vp_redge_t) * before.n_edges);
    assert_int_equal(before.adj.n_entries, g_planner.rm.adj.n_entries);
    for (i = 0; i < before.n_pts; ++i) {
        vp_idx_t j;
        for (j = 0; j < before.n_pts; ++j) {
            assert_int_equal(vp_adj_get(&before.adj, i, j), vp_adj_get(&g_planner.rm.adj, i, j));
        }
    }
}

/* Completeness of power mode: on random maps it finds a path exactly when a grid search over the same
 * free space does. The grid is made conservative (cells free with margin +h: a grid path is a true
 * path) and optimistic (margin -h, 8-connected: no grid path means no true path); maps where the two
 * disagree are too close to call at this resolution and are counted, not judged. */
typedef struct {
    int nx, ny;
    double h, x0, y0;
    unsigned char *cell;
    int *queue;
} grid_t;

static bool grid_search(const vp_planner_t *p, grid_t *gr, vp_vec2_t s, vp_vec2_t g, double margin, bool diag)
{
    int i, j, head = 0, tail = 0;
    int si, sj, gi, gj;
    double r = (double)p->cfg.robot_radius;
    double lox = (double)p->cfg.ws_min.x + r, loy = (double)p->cfg.ws_min.y + r;
    double hix = (double)p->cfg.ws_max.x - r, hiy = (double)p->cfg.ws_max.y - r;
    for (j = 0; j < gr->ny; ++j) {
        for (i = 0; i < gr->nx; ++i) {
            double x = gr->x0 + (i + 0.5) * gr->h, y = gr->y0 + (j + 0.5) * gr->h;
            /* conservative (margin > 0): the whole cell inside the shrunk workspace; optimistic: the
             * grid reaches one cell beyond it, so a path along the boundary is never missed */
            bool inside = margin <= 0.0 || (x >= lox + gr->h && x <= hix - gr->h && y >= loy + gr->h && y <= hiy - gr->h);
            gr->cell[j * gr->nx + i] = (inside && free_in_model(p, x, y, margin)) ? 1 : 0;
        }
    }
    si = (int)(((double)s.x - gr->x0) / gr->h);
    sj = (int)(((double)s.y - gr->y0) / gr->h);
    gi = (int)(((double)g.x - gr->x0) / gr->h);
    gj = (int)(((double)g.y - gr->y0) / gr->h);
    if (si < 0 || sj < 0 || gi < 0 || gj < 0 || si >= gr->nx || gi >= gr->nx || sj >= gr->ny || gj >= gr->ny) {
        return false;
    }
    if (!gr->cell[sj * gr->nx + si] || !gr->cell[gj * gr->nx + gi]) {
        return false;
    }
    gr->cell[sj * gr->nx + si] = 2;
    gr->queue[tail++] = sj * gr->nx + si;
    while (head < tail) {
        int c = gr->queue[head++], ci = c % gr->nx, cj = c / gr->nx, di, dj;
        if (ci == gi && cj == gj) {
            return true;
        }
        for (dj = -1; dj <= 1; ++dj) {
            for (di = -1; di <= 1; ++di) {
                int ni = ci + di, nj = cj + dj;
                if ((di == 0 && dj == 0) || (!diag && di != 0 && dj != 0)) continue;
                if (ni < 0 || nj < 0 || ni >= gr->nx || nj >= gr->ny) continue;
                if (gr->cell[nj * gr->nx + ni] != 1) continue;
                gr->cell[nj * gr->nx + ni] = 2;
                gr->queue[tail++] = nj * gr->nx + ni;
            }
        }
    }
    return false;
}

static void test_power_completeness(void **state)
{
    int iters = vp_test_iters(40), it, decided = 0, found = 0, undecided = 0;
    grid_t gr;
    (void)state;
    for (it = 0; it < iters; ++it) {
        int n = (int)vp_test_randint(5, 45), q;
        double w = 12, h = 9;
        random_map(&g_planner, VP_DIAGRAM_POWER, n, w, h, 1.2);
        gr.h = 0.04;
        gr.x0 = (double)g_planner.cfg.robot_radius - gr.h;
        gr.y0 = gr.x0;
        gr.nx = (int)ceil((w - 2.0 * (double)g_planner.cfg.robot_radius) / gr.h) + 2;
        gr.ny = (int)ceil((h - 2.0 * (double)g_planner.cfg.robot_radius) / gr.h) + 2;
        gr.cell = malloc((size_t)(gr.nx * gr.ny));
        gr.queue = malloc(sizeof(int) * (size_t)(gr.nx * gr.ny));
        assert_non_null(gr.cell);
        assert_non_null(gr.queue);
        for (q = 0; q < 3; ++q) {
            vp_vec2_t s, g;
            vp_plan_opts_t opts;
            vp_err_t err;
            bool sure_yes, maybe;
            if (!random_free_point(&g_planner, &s, 2.0 * gr.h) || !random_free_point(&g_planner, &g, 2.0 * gr.h)) {
                continue;
            }
            vp_plan_opts_default(&opts);
            err = vp_planner_plan(&g_planner, s, g, &opts, &g_path);
            assert_true(err == VP_OK || err == VP_ERR_NO_PATH);
            sure_yes = grid_search(&g_planner, &gr, s, g, gr.h, false);
            maybe = grid_search(&g_planner, &gr, s, g, -gr.h, true);
            if (sure_yes) {
                if (err != VP_OK) {
                    print_error("map %d query %d: grid finds a path, planner says %s\n", it, q, vp_strerror(err));
                }
                assert_int_equal(err, VP_OK);
                decided++;
                found++;
            } else if (!maybe) {
                assert_int_equal(err, VP_ERR_NO_PATH);
                decided++;
            } else {
                undecided++;
            }
            if (err == VP_OK) {
                check_path(&g_planner, &g_path, s, g);
            }
        }
        free(gr.cell);
        free(gr.queue);
    }
    printf("# completeness: %d queries decided by the grid (%d with a path), %d too close to call\n", decided,
           found, undecided);
    assert_true(decided > 0);
}

/* ---- local updates ----------------------------------------------------------------------------- */

static vp_planner_t g_rebuilt;

static int cmp_seg(const void *a, const void *b)
{
    const double *x = a, *y = b;
    int k;
    for (k = 0; k < 4; ++k) {
        if (x[k] != y[k]) {
            return x[k] < y[k] ? -1 : 1;
        }
    }
    return 0;
}

/* The roadmap as a sorted list of segments (ends ordered), in exact coordinates. */
static size_t roadmap_segments(const vp_planner_t *p, double *out)
{
    size_t n = 0;
    vp_idx_t e;
    for (e = 0; e < p->rm.n_edges; ++e) {
        const vp_redge_t *ed = &p->rm.edge[e];
        double ax, ay, bx, by;
        if (ed->a == VP_NONE) {
            continue;
        }
        ax = (double)p->rm.pt[ed->a].x;
        ay = (double)p->rm.pt[ed->a].y;
        bx = (double)p->rm.pt[ed->b].x;
        by = (double)p->rm.pt[ed->b].y;
        if (bx < ax || (bx == ax && by < ay)) {
            double tx = ax, ty = ay;
            ax = bx; ay = by; bx = tx; by = ty;
        }
        out[4 * n] = ax;
        out[4 * n + 1] = ay;
        out[4 * n + 2] = bx;
        out[4 * n + 3] = by;
        n++;
    }
    qsort(out, n, 4 * sizeof(double), cmp_seg);
    return n;
}

/* p equals a full build from its obstacles: same roadmap segments bit for bit, same plans. */
/* g_rebuilt = a fresh planner built from p's configuration and obstacles (in p's order). */
static void rebuild_from(const vp_planner_t *p)
{
    vp_idx_t i;
    assert_int_equal(vp_planner_init(&g_rebuilt, &p->cfg), VP_OK);
    for (i = 0; i < p->n_obst; ++i) {
        assert_int_equal(vp_planner_add_obstacle(&g_rebuilt, &p->obst[i]), VP_OK);
    }
    assert_int_equal(vp_planner_build(&g_rebuilt), VP_OK);
}

static void check_equals_rebuild(vp_planner_t *p)
{
    static double sa[4 * VP_MAX_EDGES], sb[4 * VP_MAX_EDGES];
    size_t na, nb;
    int q;
    assert_true(p->built);
    rebuild_from(p);
    assert_int_equal(vp_tri_validate(&p->tri), VP_OK);
    assert_int_equal(p->tri.n_active, g_rebuilt.tri.n_active);
    na = roadmap_segments(p, sa);
    nb = roadmap_segments(&g_rebuilt, sb);
    if (na != nb || memcmp(sa, sb, na * 4 * sizeof(double)) != 0) {
        size_t k;
        for (k = 0; k < na && k < nb; ++k) {
            if (memcmp(&sa[4 * k], &sb[4 * k], 4 * sizeof(double)) != 0) {
                print_error("first difference at segment %zu: (%.17g,%.17g)-(%.17g,%.17g) vs (%.17g,%.17g)-(%.17g,%.17g)\n",
                            k, sa[4 * k], sa[4 * k + 1], sa[4 * k + 2], sa[4 * k + 3], sb[4 * k], sb[4 * k + 1],
                            sb[4 * k + 2], sb[4 * k + 3]);
                break;
            }
        }
        print_error("updated map: %zu segments, rebuilt: %zu\n", na, nb);
    }
    assert_int_equal(na, nb);
    assert_memory_equal(sa, sb, na * 4 * sizeof(double));
    if (p->rm.n_live_pts != g_rebuilt.rm.n_live_pts) {
        vp_idx_t k;
        for (k = 0; k < p->rm.n_pts; ++k) {
            if (p->rm.kind[k] != VP_PT_FREE && vp_adj_degree(&p->rm.adj, k) == 0) {
                print_error("point %u of kind %u at (%.17g, %.17g) has no edge\n", (unsigned)k, (unsigned)p->rm.kind[k],
                            (double)p->rm.pt[k].x, (double)p->rm.pt[k].y);
            }
        }
    }
    assert_int_equal(p->rm.n_live_pts, g_rebuilt.rm.n_live_pts);
    for (q = 0; q < 3; ++q) {
        vp_vec2_t s, g;
        vp_plan_opts_t opts;
        static vp_path_t other;
        vp_err_t e1, e2;
        if (!random_free_point(p, &s, 0.0) || !random_free_point(p, &g, 0.0)) {
            continue;
        }
        vp_plan_opts_default(&opts);
        e1 = vp_planner_plan(p, s, g, &opts, &g_path);
        e2 = vp_planner_plan(&g_rebuilt, s, g, &opts, &other);
        assert_int_equal(e1, e2);
        if (e1 == VP_OK) {
            assert_int_equal(g_path.n, other.n);
            assert_true(g_path.length == other.length);
            assert_true(g_path.length_raw == other.length_raw);
            assert_memory_equal(g_path.pts, other.pts, sizeof(vp_vec2_t) * g_path.n);
            check_path(p, &g_path, s, g);
        }
    }
}

/* A Voronoi edge keeps the low 16 bits of the pass (build or update) that made it (vp_vedge_t.stamp: 12 B
 * an entry instead of 16, issue 9). An edge left untouched since the pass 65536 passes ago would read as
 * made in this one, and an update that re-makes it (voronoi mode: the edges around a cell whose cut
 * records changed) would keep it as it was; stamp_next clears the entries' stamps when those 16 bits
 * wrap. Here the built map's edges get the stamp of pass 1 and the counter is put 3 passes before the
 * wrap, so the third update runs as pass 1 again; after every update the map equals a full build. (Without
 * the clear this test still passes on the seeds tried: an update removes the edges of the triangles it
 * destroys before it makes those of the new ones, so a stale stamp only matters for voronoi mode's
 * re-made cells, and only where their pieces changed.) */
static void test_vedge_stamp_wrap(void **state)
{
    int m, op;
    uint32_t local = 0;
    (void)state;
    for (m = 0; m < 4; ++m) {
        vp_diagram_t mode = (m % 2) ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        uint32_t n;
        random_map(&g_planner, mode, 40, 20, 15, mode == VP_DIAGRAM_VORONOI ? 0.6 : 0.9);
        for (n = 0; n < g_planner.rm.n_vslots; ++n) {
            if (g_planner.rm.vedge[n].ga != VP_NONE) {
                g_planner.rm.vedge[n].stamp = 1u;
            }
        }
        g_planner.rm.stamp = (g_planner.rm.stamp | 0xFFFFu) - 2u;
        for (op = 0; op < 8; ++op) {
            if (op % 3 == 2 && g_planner.n_obst > 0) {
                int32_t id = g_planner.obst[vp_test_randint(0, g_planner.n_obst - 1)].id;
                assert_int_equal(vp_planner_remove_obstacle(&g_planner, id), VP_OK);
            } else {
                vp_obstacle_t ob = random_obstacle(900 + op, 20, 15, mode == VP_DIAGRAM_VORONOI ? 0.8 : 0.9);
                assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
            }
            check_equals_rebuild(&g_planner);
        }
        local += g_planner.updates_local;
        assert_true((uint16_t)g_planner.rm.stamp > 1u && (uint16_t)g_planner.rm.stamp < 0xFFFDu); /* it wrapped */
    }
    assert_true(local > 0u); /* updated locally across the wrap, not only by builds */
}

/* The roadmap's Dijkstra (with its route) and the shortest-path search share one workspace (vp_plan_ws_t,
 * issue 9): each makes its part ready again when the other used it last. Plans of every kind in a random
 * order, each equal (points, lengths, counters, kind) to the same plan on a planner fresh from a build. */
static void test_plan_workspace_shared(void **state)
{
    static vp_path_t other;
    int m, q, runs = 0;
    (void)state;
    for (m = 0; m < 4; ++m) {
        vp_diagram_t mode = (m % 2) ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        random_map(&g_planner, mode, 30, 20, 15, 0.8);
        for (q = 0; q < 24; ++q) {
            vp_vec2_t s, g;
            vp_plan_opts_t opts;
            vp_err_t e1, e2;
            if (!random_free_point(&g_planner, &s, 0.0) || !random_free_point(&g_planner, &g, 0.0)) {
                continue;
            }
            vp_plan_opts_default(&opts);
            opts.path = (vp_path_kind_t)vp_test_randint(0, 2);
            opts.search = vp_test_randint(0, 1) ? VP_SEARCH_CLASSICAL : VP_SEARCH_IMPROVED;
            opts.count_both = vp_test_randint(0, 2) == 0;
            rebuild_from(&g_planner);
            e1 = vp_planner_plan(&g_planner, s, g, &opts, &g_path);
            e2 = vp_planner_plan(&g_rebuilt, s, g, &opts, &other);
            assert_int_equal(e1, e2);
            assert_int_equal(g_path.kind, other.kind);
            assert_int_equal(g_path.evals_classical, other.evals_classical);
            assert_int_equal(g_path.evals_improved, other.evals_improved);
            assert_int_equal(g_path.path_points, other.path_points);
            if (e1 == VP_OK) {
                assert_int_equal(g_path.n, other.n);
                assert_true(g_path.length == other.length);
                assert_true(g_path.length_exact == other.length_exact);
                assert_memory_equal(g_path.pts, other.pts, sizeof(vp_vec2_t) * g_path.n);
                runs++;
            }
        }
    }
    assert_true(runs > 40);
}

/* A planner on memory full of garbage (reused, or never cleared: init costs what is used, issue 9)
 * plans as one on clean memory, through a build and local updates, in both modes. */
static void test_garbage_memory_plans_as_clean(void **state)
{
    static const unsigned char garbage[] = {0xa5u, 0xffu};
    int g, op;
    (void)state;
    for (g = 0; g < 4; ++g) {
        vp_diagram_t mode = (g % 2) ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        memset(&g_planner, garbage[g / 2], sizeof g_planner);
        memset(&g_rebuilt, garbage[1 - g / 2], sizeof g_rebuilt);
        random_map(&g_planner, mode, 25, 20, 15, mode == VP_DIAGRAM_VORONOI ? 0.5 : 0.9);
        check_equals_rebuild(&g_planner);
        for (op = 0; op < 6; ++op) {
            if (op % 2 == 0 && g_planner.n_obst > 0) {
                int32_t id = g_planner.obst[vp_test_randint(0, g_planner.n_obst - 1)].id;
                assert_int_equal(vp_planner_remove_obstacle(&g_planner, id), VP_OK);
            } else {
                vp_obstacle_t ob = random_obstacle(900 + op, 20, 15, 0.6);
                assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
            }
            check_equals_rebuild(&g_planner);
        }
    }
}

/* The Voronoi-edge table is sized by the map at each build (issue 9): a map built empty and grown by
 * local adds outgrows it, the add that does so builds the roadmap again with a larger table, and the
 * map still equals a full build; most adds stay local. */
static void test_vedge_table_grows_by_rebuild(void **state)
{
    int m, k;
    (void)state;
    for (m = 0; m < 2; ++m) {
        vp_diagram_t mode = m ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        uint32_t slots0;
        random_map(&g_planner, mode, 0, 20, 15, 0.3);
        slots0 = g_planner.rm.n_vslots;
        assert_true(slots0 < VP_VEDGE_SLOTS || VP_MAX_GENERATORS <= 16);
        for (k = 0; k < 40 && g_planner.n_gen + 1 < VP_MAX_GENERATORS; ++k) {
            vp_obstacle_t ob = random_obstacle(100 + k, 20, 15, 0.3);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
            if (k % 8 == 7) {
                check_equals_rebuild(&g_planner);
            }
        }
        check_equals_rebuild(&g_planner);
        if (VP_MAX_GENERATORS > 40) {
            assert_true(g_planner.rm.n_vslots > slots0); /* it grew */
            assert_true(g_planner.updates_rebuilt > 0u);
            assert_true(g_planner.updates_local > g_planner.updates_rebuilt);
        }
    }
}

/* The obstacle-id table grows with the obstacles (issue 9: init costs what is used): ids that collide
 * in any small table (multiples of 2^16 and of the table sizes, negative, extreme) are all found after
 * each growth, after removals (the backward shift) and after growing again; duplicates stay refused. */
static void test_id_table_grows(void **state)
{
    vp_planner_cfg_t cfg;
    int32_t ids[VP_MAX_OBSTACLES];
    int n = VP_MAX_OBSTACLES < 200 ? VP_MAX_OBSTACLES : 200, k, j;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 100, 100, 0.1, 0.0, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    assert_true(g_planner.n_id_slots < VP_ID_SLOTS || VP_ID_SLOTS <= 33);
    for (k = 0; k < n; ++k) {
        vp_obstacle_t ob;
        ids[k] = (k % 4 == 0) ? k * 65536 : (k % 4 == 1) ? -k * 33 : (k % 4 == 2) ? INT32_MAX - k : k * 401;
        ob = circle_ob(ids[k], 1.0 + (double)(k % 14) * 7.0, 1.0 + (double)(k / 14) * 7.0, 0.2);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_ERR_DUPLICATE);
        for (j = 0; j <= k; ++j) {
            vp_idx_t i = vp_planner_find_obstacle(&g_planner, ids[j]);
            assert_true(i != VP_NONE && g_planner.obst[i].id == ids[j]);
        }
        assert_true(2u * g_planner.n_obst < g_planner.n_id_slots); /* never more than half full */
    }
    for (k = 0; k < n; k += 2) {
        assert_int_equal(vp_planner_remove_obstacle(&g_planner, ids[k]), VP_OK);
    }
    for (k = 0; k < n; ++k) {
        vp_idx_t i = vp_planner_find_obstacle(&g_planner, ids[k]);
        if (k % 2 == 0) {
            assert_int_equal(i, VP_NONE);
        } else {
            assert_true(i != VP_NONE && g_planner.obst[i].id == ids[k]);
        }
    }
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    check_equals_rebuild(&g_planner);
}

/* Any sequence of local adds and removes gives the map a full build gives, in both modes. */
static void test_local_updates_equal_rebuild(void **state)
{
    int iters = vp_test_iters(12), it;
    uint32_t local = 0, rebuilt = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        int n0 = (int)vp_test_randint(0, 40), op, next_id = 1000;
        vp_diagram_t mode = (it % 2) ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        random_map(&g_planner, mode, n0, 20, 15, mode == VP_DIAGRAM_VORONOI ? 0.5 : 0.9);
        check_equals_rebuild(&g_planner);
        for (op = 0; op < 30; ++op) {
            bool add = g_planner.n_obst == 0 || vp_test_rand() % 5 < 3;
            vp_err_t err;
            if (add) {
                vp_obstacle_t ob = random_obstacle(next_id++, 20, 15, mode == VP_DIAGRAM_VORONOI ? 0.5 : 0.9);
                err = vp_planner_add_obstacle(&g_planner, &ob);
            } else {
                vp_idx_t k = (vp_idx_t)vp_test_randint(0, (int64_t)g_planner.n_obst - 1);
                err = vp_planner_remove_obstacle(&g_planner, g_planner.obst[k].id);
            }
            assert_int_equal(err, VP_OK);
            check_equals_rebuild(&g_planner);
        }
        local += g_planner.updates_local;
        rebuilt += g_planner.updates_rebuilt;
    }
    printf("# local updates: %u local, %u by a full roadmap build (dimension changes)\n", (unsigned)local, (unsigned)rebuilt);
    assert_true(local > 0); /* the local path ran (the share of rebuilds depends on the random maps) */
}

/* regress_join_tie_by_slot (VP_TEST_SEED=15795455333299925669, float): after these local updates the
 * start's two joins end 1.4e-4 m apart on the two halves of one border edge at the same float
 * distance; the join chose by edge slot, which differs between the updated map and a fresh build, so
 * the two planned different roadmap paths (16.5129547 m against 16.5128155 m). Joins now choose by
 * distance, then by where they end (vp_planner.c cand_less). */
static void regress_join_tie_by_slot(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t ob;
    vp_vec2_t s, g;
    int k;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 0x1.4p+4, 0x1.ep+3, 0.2, 0x1.2eb06p-5, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    ob = circle_ob(1, 0x1.201942p+4, 0x1.daf408p+3, 0x1.36517cp-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(2, 0x1.a094f2p+2, 0x1.741c1ep+3, 0x1.05d4b8p+3, 0x1.84018p+3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(3, 0x1.564a2p+3, 0x1.55374cp+3, 0x1.e663a2p-2);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(4, 0x1.34bdfp+2, 0x1.16397ap+1, 0x1.90fd88p-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(5, 0x1.c7871ap+3, 0x1.c9a982p-4, 0x1.3e66dp-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(6, 0x1.3b8332p+3, 0x1.6c5672p+1, 0x1.60c7c4p+3, 0x1.98f692p+1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(7, 0x1.804a92p+0, 0x1.7c53c4p+2, 0x1.72a13cp-2);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(8, 0x1.5632a6p+3, 0x1.4cdd0cp+2, 0x1.b3f13ep-3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(9, 0x1.100938p+4, 0x1.710246p+2, 0x1.3720a2p-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(10, 0x1.8aebf2p+3, 0x1.e5031p+0, 0x1.b65828p-2);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(11, 0x1.e86fd8p+2, 0x1.a5b56p+3, 0x1.133204p+3, 0x1.acd6e6p+3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(12, -0x1.788b3ap-2, 0x1.39848cp+2, 0x1.37231ap-1, 0x1.7c7678p+2);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(13, 0x1.375796p+4, 0x1.30e9fp+0, 0x1.9bf7eep-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(14, 0x1.f5e47ep+2, 0x1.f0bdep+2, 0x1.2b128p+3, 0x1.014a8ap+3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(15, 0x1.961852p+2, 0x1.3c278p+1, 0x1.a4cda8p-3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(16, 0x1.30c8e6p+1, 0x1.639608p+1, 0x1.9ea38p-3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(17, 0x1.205486p+4, 0x1.087cdep-1, 0x1.41285cp-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(18, 0x1.d23cf6p+3, 0x1.92f266p+3, 0x1.8e4e4cp-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(19, 0x1.0ac8eap+3, 0x1.641338p+3, 0x1.17fa66p+3, 0x1.869424p+3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(20, 0x1.8d784p+1, 0x1.cdc9a4p-1, 0x1.8b7efep-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = circle_ob(21, 0x1.a429a6p+1, 0x1.1ee444p+0, 0x1.72c5a2p-3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    ob = circle_ob(1000, 0x1.c541d6p+3, 0x1.b1e6d6p+3, 0x1.ef31a6p-4);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(1001, 0x1.01100ep+3, 0x1.59034cp+2, 0x1.24a9fep+3, 0x1.b4c90cp+2);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    assert_int_equal(vp_planner_remove_obstacle(&g_planner, 1), VP_OK);
    assert_int_equal(vp_planner_remove_obstacle(&g_planner, 12), VP_OK);
    ob = circle_ob(1002, 0x1.b259c2p+3, 0x1.3d89e2p+3, 0x1.3fe306p-1);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    ob = box_ob(1003, 0x1.35819ep+1, 0x1.3cd1dap+3, 0x1.804e3p+1, 0x1.7571fep+3);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    s.x = (vp_real)0x1.5ad6fcp+1;
    s.y = (vp_real)0x1.be96f8p+3;
    g.x = (vp_real)0x1.18d826p+4;
    g.y = (vp_real)0x1.bf2dccp+3;
    assert_true(g_planner.updates_local > 0u);
    rebuild_from(&g_planner);
    for (k = 0; k < 2; ++k) {
        vp_plan_opts_t opts;
        static vp_path_t other;
        vp_plan_opts_default(&opts);
        opts.shortcut = k == 0;
        assert_int_equal(vp_planner_plan(&g_planner, s, g, &opts, &g_path), VP_OK);
        assert_int_equal(vp_planner_plan(&g_rebuilt, s, g, &opts, &other), VP_OK);
        assert_int_equal(g_path.n, other.n);
        assert_true(g_path.length_raw == other.length_raw);
        assert_true(g_path.length == other.length);
        assert_memory_equal(g_path.pts, other.pts, sizeof(vp_vec2_t) * g_path.n);
        check_path(&g_planner, &g_path, s, g);
    }
}

/* A voronoi-mode local merge listed a merged generator's obstacles in another order than a fresh build
 * of the same obstacles (member_link prepended, the merge linked its members in merge order); the
 * shortest path's margin rule reads the list in order, so the two maps planned apart (fuzz G34, G19).
 * Every obstacle's generator must list the same obstacles in the same order as in a rebuild. */
static void regress_member_order_local_merge(void **state)
{
    vp_planner_cfg_t cfg;
    int r;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 20, 20, 0.25, 0.05, VP_DIAGRAM_VORONOI);
    for (r = 0; r < 8; ++r) {
        vp_idx_t i;
        int k;
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        /* a cluster of overlapping circles that merge into one generator, added in a scrambled order */
        for (k = 0; k < 6; ++k) {
            int m = (k * 5 + r) % 6;
            vp_obstacle_t ob = circle_ob(k + 1, 8.0 + 0.4 * m, 10.0 + 0.3 * (m % 3), 0.5);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        for (k = 0; k < 3; ++k) {
            vp_obstacle_t ob = circle_ob(100 + k, 8.2 + 0.5 * k, 10.4, 0.45);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_remove_obstacle(&g_planner, (int32_t)(1 + r % 6)), VP_OK);
        rebuild_from(&g_planner);
        for (i = 0; i < g_planner.n_obst; ++i) {
            vp_idx_t a = g_planner.gen_first[g_planner.obst_gen[i]];
            vp_idx_t b = g_rebuilt.gen_first[g_rebuilt.obst_gen[i]];
            uint32_t guard = 0;
            while ((a != VP_NONE || b != VP_NONE) && guard++ < VP_MAX_OBSTACLES) {
                assert_true(a != VP_NONE && b != VP_NONE);
                assert_int_equal(g_planner.obst[a].id, g_rebuilt.obst[b].id);
                a = g_planner.obst_next[a];
                b = g_rebuilt.obst_next[b];
            }
        }
    }
}

/* regress_voronoi_add_merge_out_of_range (fuzz G1): in voronoi mode a new circle that merges with a
 * known one into a circle beyond VP_COORD_MAX (here of ~33 km) was refused as VP_ERR_INTERNAL, as if
 * the library were broken. It is VP_ERR_RANGE, as a full build of the same map says (docs/model.md),
 * and the map stays as it was. */
static void regress_voronoi_add_merge_out_of_range(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t a = circle_ob(1, -30000, 30000, 14249.943778667886);
    vp_obstacle_t b = circle_ob(2, -16501.258869306475, 0, 18647.107945056774);
    vp_vec2_t s = v2(-1664, -1248), g = v2(-1664, -20000);
    vp_plan_opts_t opts;
    vp_err_t before;
    (void)state;
    vp_test_cfg(&cfg, -30000, -30000, 30000, 30000, 0.25, 1e-6, VP_DIAGRAM_VORONOI);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &a), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    vp_plan_opts_default(&opts);
    before = vp_planner_plan(&g_planner, s, g, &opts, &g_path);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &b), VP_ERR_RANGE);
    assert_int_equal(g_planner.n_obst, 1);
    assert_true(g_planner.built);
    assert_int_equal(vp_planner_find_obstacle(&g_planner, 2), VP_NONE);
    assert_int_equal(vp_planner_plan(&g_planner, s, g, &opts, &g_path), before);
    /* the same map built whole: the same answer */
    assert_int_equal(vp_planner_init(&g_rebuilt, &cfg), VP_OK);
    assert_int_equal(vp_planner_add_obstacle(&g_rebuilt, &a), VP_OK);
    assert_int_equal(vp_planner_add_obstacle(&g_rebuilt, &b), VP_OK);
    assert_int_equal(vp_planner_build(&g_rebuilt), VP_ERR_RANGE);
}

/* ---- the cover model (issue 11, step 4) ------------------------------------------------------- */

/* A wall: a segment (flat ends) or a capsule of length [0.5, lmax) and thickness [0.05, 0.3), random
 * direction, centred in [0, w) x [0, h). */
static vp_obstacle_t random_wall(int32_t id, double w, double h, double lmax)
{
    vp_obstacle_t ob;
    double x = vp_test_uniform(0, w), y = vp_test_uniform(0, h), l = vp_test_uniform(0.5, lmax);
    double t = vp_test_uniform(0.0, 3.14159265358979), th = vp_test_uniform(0.05, 0.3);
    bool round_ends = vp_test_rand() % 2 == 0;
    vp_vec2_t a = v2(x - 0.5 * l * cos(t), y - 0.5 * l * sin(t)), b = v2(x + 0.5 * l * cos(t), y + 0.5 * l * sin(t));
    memset(&ob, 0, sizeof ob);
    assert_int_equal(vp_segment_obstacle(&ob, a, b, (vp_real)th, round_ends), VP_OK);
    ob.id = id;
    return ob;
}

/* One in three a wall, else random_obstacle (boxes and circles). */
static vp_obstacle_t random_mixed(int32_t id, double w, double h)
{
    if (vp_test_rand() % 3 == 0) {
        return random_wall(id, w, h, 4.0);
    }
    return random_obstacle(id, w, h, 0.7);
}

static void cover_cfg(vp_planner_cfg_t *cfg, double w, double h, double tol)
{
    vp_test_cfg(cfg, 0, 0, w, h, 0.2, vp_test_uniform(0.0, 0.15), VP_DIAGRAM_POWER);
    cfg->model = VP_MODEL_COVER;
    cfg->tolerance = (vp_real)tol;
}

/* The planner's generators are exactly the covers of its obstacles: obstacle i owns vp_cover's k circles
 * (a list through gen_next), each generator is owned by one obstacle (gen_obst, gen_first), and the
 * generators in use are the sum of the k. */
static void check_cover_generators(const vp_planner_t *p)
{
    static vp_circle_t circ[VP_MAX_GENERATORS];
    vp_idx_t i, used = 0, g;
    for (g = 0; g < p->n_gen; ++g) {
        if (vp_tri_vstate(&p->tri, g) != VP_TV_UNUSED) {
            used++;
            assert_true(p->gen_obst[g] < p->n_obst);
            assert_int_equal(p->gen_first[g], p->gen_obst[g]);
        }
    }
    for (i = 0; i < p->n_obst; ++i) {
        size_t k = 0, n = 0;
        assert_int_equal(vp_cover(&p->obst[i], p->cfg.tolerance, circ, VP_MAX_GENERATORS, &k), VP_OK);
        for (g = p->obst_gen[i]; g != VP_NONE && n <= k; g = p->gen_next[g]) {
            assert_int_equal(p->gen_obst[g], i);
            n++;
        }
        assert_int_equal(n, k);
        used = (vp_idx_t)(used - k);
    }
    assert_int_equal(used, 0);
}

/* Local updates with the cover model on maps of walls (segments, capsules), boxes and circles: after
 * every add and remove the map equals a full build bit for bit (roadmap segments, plans), each obstacle
 * holds its cover's circles, and every plan keeps robot radius + safety from the true shapes (the
 * oracle). */
static void test_cover_updates_equal_rebuild(void **state)
{
    int iters = vp_test_iters(8), it;
    size_t most = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_planner_cfg_t cfg;
        int n0 = (int)vp_test_randint(0, 12), op, next_id = 1000, i;
        cover_cfg(&cfg, 20, 15, it % 2 ? 0.05 : vp_test_uniform(0.04, 0.2));
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        for (i = 0; i < n0; ++i) {
            vp_obstacle_t ob = random_mixed(i + 1, 20, 15);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        check_cover_generators(&g_planner);
        check_equals_rebuild(&g_planner);
        for (op = 0; op < 16; ++op) {
            bool add = g_planner.n_obst == 0 || vp_test_rand() % 5 < 3;
            vp_err_t err;
            if (add) {
                vp_obstacle_t ob = random_mixed(next_id++, 20, 15);
                err = vp_planner_add_obstacle(&g_planner, &ob);
            } else {
                vp_idx_t k = (vp_idx_t)vp_test_randint(0, (int64_t)g_planner.n_obst - 1);
                err = vp_planner_remove_obstacle(&g_planner, g_planner.obst[k].id);
            }
            assert_int_equal(err, VP_OK);
            check_cover_generators(&g_planner);
            check_equals_rebuild(&g_planner);
            if ((size_t)g_planner.tri.n_active > most) {
                most = (size_t)g_planner.tri.n_active;
            }
        }
    }
    printf("# cover updates: up to %zu active generators\n", most);
}

/* An obstacle whose cover does not fit the generators left is refused (VP_ERR_CAPACITY) whole: no
 * generator, no table entry, the map a full build's; then removing walls makes room and it fits. */
static void test_cover_capacity_rollback(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t big;
    int i, refused = 0, id = 1;
    (void)state;
    cover_cfg(&cfg, 40, 40, 0.05);
    cfg.safety = (vp_real)0.05;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    memset(&big, 0, sizeof big);
    /* a 30 m wall: more circles than VP_MAX_GENERATORS holds once a few short walls are in */
    assert_int_equal(vp_segment_obstacle(&big, v2(5, 35), v2(35, 35), (vp_real)0.2, false), VP_OK);
    big.id = 9999;
    for (i = 0; i < 40 && !refused; ++i) {
        vp_obstacle_t w;
        vp_idx_t n = g_planner.n_obst;
        vp_err_t err;
        memset(&w, 0, sizeof w);
        assert_int_equal(vp_segment_obstacle(&w, v2(4 + 0.9 * i, 4), v2(4 + 0.9 * i, 8), (vp_real)0.1, true), VP_OK);
        w.id = id++;
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &w), VP_OK);
        err = vp_planner_add_obstacle(&g_planner, &big);
        if (err == VP_ERR_CAPACITY) {
            refused = 1;
            assert_int_equal(g_planner.n_obst, n + 1u);
            assert_int_equal(vp_planner_find_obstacle(&g_planner, big.id), VP_NONE);
            check_cover_generators(&g_planner);
            check_equals_rebuild(&g_planner);
        } else {
            assert_int_equal(err, VP_OK);
            assert_int_equal(vp_planner_remove_obstacle(&g_planner, big.id), VP_OK);
        }
    }
    assert_true(refused);
    /* the same refusal from a full build */
    assert_int_equal(vp_planner_init(&g_rebuilt, &g_planner.cfg), VP_OK);
    for (i = 0; i < (int)g_planner.n_obst; ++i) {
        assert_int_equal(vp_planner_add_obstacle(&g_rebuilt, &g_planner.obst[i]), VP_OK);
    }
    assert_int_equal(vp_planner_add_obstacle(&g_rebuilt, &big), VP_OK);
    assert_int_equal(vp_planner_build(&g_rebuilt), VP_ERR_CAPACITY);
    /* room made by removals: the wall fits, and the map is a full build's */
    while (g_planner.n_obst > 2u) {
        assert_int_equal(vp_planner_remove_obstacle(&g_planner, g_planner.obst[0].id), VP_OK);
    }
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &big), VP_OK);
    check_cover_generators(&g_planner);
    check_equals_rebuild(&g_planner);
}

/* Segments and capsules are planner obstacles: checked, measured by hand, and planned around. */
static void test_segment_shapes(void **state)
{
    vp_obstacle_t cap, seg;
    vp_circle_t c;
    (void)state;
    memset(&cap, 0, sizeof cap);
    memset(&seg, 0, sizeof seg);
    assert_int_equal(vp_segment_obstacle(&cap, v2(0, 0), v2(4, 0), (vp_real)1.0, true), VP_OK);
    assert_int_equal(vp_segment_obstacle(&seg, v2(0, 0), v2(4, 0), (vp_real)1.0, false), VP_OK);
    assert_int_equal(vp_obstacle_check(&cap), VP_OK);
    assert_int_equal(vp_obstacle_check(&seg), VP_OK);
    /* capsule: the axis' distance less 0.5 */
    assert_true(fabs((double)vp_obstacle_distance(&cap, v2(2, 2)) - 1.5) < 1e-6);
    assert_true(fabs((double)vp_obstacle_distance(&cap, v2(5, 0)) - 0.5) < 1e-6);
    assert_true(fabs((double)vp_obstacle_distance(&cap, v2(5, 1)) - (sqrt(2.0) - 0.5)) < 1e-6);
    assert_true((double)vp_obstacle_distance(&cap, v2(2, 0.2)) < 0.0);
    /* segment: the rectangle [0, 4] x [-0.5, 0.5] */
    assert_true(fabs((double)vp_obstacle_distance(&seg, v2(5, 0)) - 1.0) < 1e-6);
    assert_true(fabs((double)vp_obstacle_distance(&seg, v2(4.5, 1)) - sqrt(0.5)) < 1e-6);
    assert_true(fabs((double)vp_obstacle_distance(&seg, v2(-1, 0.25)) - 1.0) < 1e-6);
    assert_true((double)vp_obstacle_distance(&seg, v2(3.9, 0.4)) < 0.0);
    assert_true(fabs((double)vp_obstacle_segment_distance(&cap, v2(2, 2), v2(2, 1)) - 0.5) < 1e-6);
    assert_true(fabs((double)vp_obstacle_segment_distance(&seg, v2(5, 2), v2(5, -2)) - 1.0) < 1e-6);
    assert_true(fabs((double)vp_obstacle_segment_distance(&cap, v2(5, 2), v2(5, -2)) - 0.5) < 1e-6);
    assert_true((double)vp_obstacle_segment_distance(&seg, v2(2, 2), v2(2, -2)) == 0.0);
    assert_true((double)vp_obstacle_segment_distance(&cap, v2(-2, 2), v2(6, -2)) == 0.0);
    /* the circumscribed circles contain the shapes */
    c = vp_obstacle_circle(&cap);
    assert_true(fabs((double)c.c.x - 2.0) < 1e-6 && fabs((double)c.c.y) < 1e-6);
    assert_true((double)c.r >= 2.5 && (double)c.r < 2.5 + 1e-5);
    c = vp_obstacle_circle(&seg);
    assert_true((double)c.r >= sqrt(4.25) * (1.0 - 1e-6) && (double)c.r < sqrt(4.25) + 1e-5);
    /* malformed: the same answers as vp_segment_check */
    seg.verts[1] = seg.verts[0];
    assert_int_equal(vp_obstacle_check(&seg), VP_ERR_INVALID);
    cap.circle.r = (vp_real)-1.0;
    assert_int_equal(vp_obstacle_check(&cap), VP_ERR_INVALID);
}

/* Issue 11's corridor: 20 x 10 m, robot radius 0.3, safety 0.1, the wall [14, 14.3] x [3, 9]. From
 * x = 11.5 (2.5 m from the wall, inside its circumscribed circle's margin) the circumscribed model may
 * refuse; the cover model (26 circles) goes round below the wall, keeping the margin from the true
 * rectangle (the oracle), in both path kinds. Both models plan from the far start. */
static void test_cover_corridor_wall(void **state)
{
    static const vp_path_kind_t kinds[2] = {VP_PATH_SHORTCUT, VP_PATH_SHORTEST};
    vp_planner_cfg_t cfg;
    vp_obstacle_t wall;
    vp_vec2_t s = v2(11.5, 6), far = v2(1, 5), g = v2(19, 5);
    int m, k;
    (void)state;
    wall = box_ob(1, 14, 3, 14.3, 9);
    for (m = 0; m < 2; ++m) {
        vp_test_cfg(&cfg, 0, 0, 20, 10, 0.3, 0.1, VP_DIAGRAM_POWER);
        cfg.model = m ? VP_MODEL_CIRCUMSCRIBED : VP_MODEL_COVER;
        assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
        assert_int_equal(vp_planner_add_obstacle(&g_planner, &wall), VP_OK);
        assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        assert_int_equal(g_planner.tri.n_active, m ? 1 : 26);
        for (k = 0; k < 2; ++k) {
            vp_plan_opts_t opts;
            vp_err_t err;
            vp_plan_opts_default(&opts);
            opts.path = kinds[k];
            err = vp_planner_plan(&g_planner, far, g, &opts, &g_path);
            assert_int_equal(err, VP_OK);
            check_path(&g_planner, &g_path, far, g);
            err = vp_planner_plan(&g_planner, s, g, &opts, &g_path);
            if (m == 0) {
                assert_int_equal(err, VP_OK);
                check_path(&g_planner, &g_path, s, g);
            } else {
                printf("# corridor, circumscribed model, from (11.5, 6): %s\n", vp_strerror(err));
            }
        }
    }
}

/* Shapes too large for their cover: a 38 km quadrilateral (the API fuzz harness's slow unit: vp_cover
 * counted its cells for 10 s before the planner's lower bound of k, cover_lower_bound) builds, as its
 * cover or — when vp_cover refuses the tolerance at that size — as its circumscribed circle, or is
 * refused for capacity; a 2 km wall (thousands of circles) is refused for capacity and leaves the map
 * as it was (double), or stands as its circumscribed circle (float: vp_cover refuses the tolerance at
 * that size). Nothing here asserts on time. */
static void test_cover_huge_shapes(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t ob, wall;
    vp_err_t err;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0.0, VP_DIAGRAM_POWER);
    cfg.model = VP_MODEL_COVER;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    memset(&ob, 0, sizeof ob);
    ob.id = 2;
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = 4;
    ob.verts[0] = v2(-1858.0032958984375, 18248.05078125);
    ob.verts[1] = v2(-11856.458984375, 13995.2822265625);
    ob.verts[2] = v2(-1865.8760986328125, -18247.248046875);
    ob.verts[3] = v2(18251.142578125, -1827.3837890625);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    err = vp_planner_build(&g_planner);
    assert_true(err == VP_OK || err == VP_ERR_CAPACITY);
    assert_int_equal(vp_planner_remove_obstacle(&g_planner, 2), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    memset(&wall, 0, sizeof wall);
    assert_int_equal(vp_segment_obstacle(&wall, v2(-1000, 7), v2(1000, 7.5), (vp_real)0.2, false), VP_OK);
    wall.id = 3;
    err = vp_planner_add_obstacle(&g_planner, &wall);
    if (err == VP_OK) {
        /* float: vp_cover refuses 0.05 m at 1 km coordinates (range): the circumscribed circle */
        assert_int_equal(g_planner.n_obst, 1);
        assert_int_equal(g_planner.tri.n_active, 1);
    } else {
        assert_int_equal(err, VP_ERR_CAPACITY);
        assert_int_equal(g_planner.n_obst, 0);
    }
    check_equals_rebuild(&g_planner);
}

/* Init refuses a bad model or tolerance; voronoi mode ignores the model (circumscribed). */
static void test_model_cfg(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t wall = box_ob(1, 14, 3, 14.3, 9);
    (void)state;
    vp_planner_cfg_default(&cfg);
    assert_int_equal(cfg.model, VP_MODEL_COVER);
    assert_true(cfg.tolerance == (vp_real)0.05);
    cfg.tolerance = (vp_real)0.0;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    cfg.tolerance = (vp_real)NAN;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    cfg.tolerance = (vp_real)0.05;
    cfg.model = (vp_model_t)7;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_ERR_INVALID);
    cfg.model = VP_MODEL_CIRCUMSCRIBED;
    cfg.tolerance = (vp_real)0.0; /* unused */
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
#ifndef VP_NO_VORONOI_MODE
    vp_test_cfg(&cfg, 0, 0, 20, 10, 0.3, 0.1, VP_DIAGRAM_VORONOI);
    cfg.model = VP_MODEL_COVER;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &wall), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    assert_int_equal(g_planner.tri.n_active, 1);
#else
    (void)wall;
#endif
}

/* Running out of room in the middle of an update leaves the map as it was. */
static void test_update_capacity_keeps_map(void **state)
{
    vp_planner_cfg_t cfg;
    int i, refused = 0;
    (void)state;
    /* a dense cluster of overlapping circles: every Voronoi edge is cut, so the points run out before
     * the obstacles do */
    vp_test_cfg(&cfg, 0, 0, 12, 12, 0.1, 0.1, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    for (i = 0; i < VP_MAX_OBSTACLES && refused == 0; ++i) {
        vp_obstacle_t ob = circle_ob(i + 1, vp_test_uniform(0.5, 11.5), vp_test_uniform(0.5, 11.5), 0.05);
        vp_idx_t n = g_planner.n_obst;
        vp_err_t err = vp_planner_add_obstacle(&g_planner, &ob);
        if (err == VP_ERR_CAPACITY) {
            refused = 1;
            assert_int_equal(g_planner.n_obst, n);
            assert_int_equal(vp_planner_find_obstacle(&g_planner, ob.id), VP_NONE);
        } else {
            assert_int_equal(err, VP_OK);
        }
    }
    check_equals_rebuild(&g_planner);
    printf("# capacity: %s after %d obstacles (%u of %u points used)\n", refused ? "refused" : "never refused", i,
           (unsigned)g_planner.rm.n_live_pts, (unsigned)VP_MAX_POINTS);
    assert_true(refused);
}

/* The roadmap's points used up on purpose (filler points): a local update that runs out of room in
 * the middle falls back to building the roadmap whole (which drops the filler), and the map is then
 * exactly a full build's, in both modes, for adds and for removes. */
static void test_update_capacity_midway(void **state)
{
    static vp_idx_t filler[VP_MAX_POINTS];
    int mode, kind, refused = 0, tries = 0, power_add_refused = 0; /* (counts fallbacks, see below) */
    int run_tries, run_fallback, run_refused, run_local;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        for (kind = 0; kind < 2; ++kind) {
            vp_idx_t n_fill = 0;
            vp_vec2_t nowhere;
            int step;
            bool done = false;
            run_tries = run_fallback = run_refused = run_local = 0;
            /* adds: a sparse map, where a new cell in the open needs new Voronoi vertices */
            random_map(&g_planner, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER, kind ? 40 : 10, 20, 15, 0.6);
            nowhere.x = (vp_real)-1e3;
            nowhere.y = (vp_real)-1e3;
            for (step = 0; step < 150 && !done && g_planner.n_obst > 1; ++step) {
                vp_idx_t n_obst = g_planner.n_obst, k;
                uint32_t rebuilt = g_planner.updates_rebuilt;
                int32_t victim = g_planner.obst[0].id;
                vp_obstacle_t ob;
                vp_vec2_t where;
                vp_err_t err;
                /* a small circle in the open adds a cell, so it needs points it cannot have */
                if (!random_free_point(&g_planner, &where, 0.5)) {
                    break;
                }
                ob = circle_ob(5000 + step, (double)where.x, (double)where.y, 0.02);
                /* no free point left */
                while (g_planner.rm.n_live_pts < VP_MAX_POINTS) {
                    assert_int_equal(vp_roadmap_add_point(&g_planner.rm, nowhere, VP_PT_CUT, &filler[n_fill]), VP_OK);
                    n_fill++;
                }
                tries++;
                run_tries++;
                err = kind ? vp_planner_remove_obstacle(&g_planner, victim) : vp_planner_add_obstacle(&g_planner, &ob);
                if (err != VP_OK && err != VP_ERR_CAPACITY) {
                    print_error("mode %d %s: %s\n", mode, kind ? "remove" : "add", vp_strerror(err));
                }
                assert_true(err == VP_OK || err == VP_ERR_CAPACITY);
                if (err == VP_ERR_CAPACITY || g_planner.updates_rebuilt != rebuilt) {
                    /* the roadmap was built whole again (to restore it, or after a change of dimension):
                     * the filler is gone with it */
                    n_fill = 0;
                }
                if (err == VP_OK && g_planner.updates_rebuilt == rebuilt) {
                    run_local++; /* it fitted in the points it freed (see below) */
                }
                if (g_planner.updates_rebuilt != rebuilt) {
                    power_add_refused += (mode == 0 && kind == 0); /* the fallback was taken */
                    run_fallback++;
                }
                if (err == VP_ERR_CAPACITY) {
                    refused++;
                    run_refused++;
                    done = true;
                    assert_int_equal(g_planner.n_obst, n_obst);
                    assert_true(g_planner.built);
                    if (kind) {
                        assert_int_not_equal(vp_planner_find_obstacle(&g_planner, victim), VP_NONE);
                    } else {
                        assert_int_equal(vp_planner_find_obstacle(&g_planner, ob.id), VP_NONE);
                    }
                }
                (void)k;
            }
            printf("#   %s %s: %d updates, %d by a whole roadmap build, %d refused, %d local\n", mode ? "voronoi" : "power",
                   kind ? "removes" : "adds", run_tries, run_fallback, run_refused, run_local);
            /* what was counted: each run tried updates with no point free, and each was local, a whole
             * build or refused (a refusal ends the run). An add in the open nearly always needs more
             * points than it frees, so nearly all adds fall back or are refused; not all: with
             * VP_TEST_SEED=266498312515618 one add in 150 (a new cell of 0.02 m at (18.11, 9.58)) fitted
             * in the points it freed. That one was checked below like the rest: the map after the run
             * equals a full build. */
            assert_true(run_tries > 0);
            assert_true(run_refused <= 1 && (run_refused == 1) == done);
            if (kind == 0) {
                assert_true(run_fallback + run_refused > 0);
            }
            {
                vp_idx_t k;
                for (k = n_fill; k-- > 0;) {
                    vp_roadmap_free_point(&g_planner.rm, filler[k]);
                }
            }
            check_equals_rebuild(&g_planner);
        }
    }
    printf("# capacity midway: %d updates tried with no point free, %d power-mode adds fell back to a whole roadmap "
           "build, %d refused; the map equalled a full build after each run\n", tries, power_add_refused, refused);
    assert_true(power_add_refused > 0);
    assert_true(tries >= 4); /* every run tried */
}

/* test_local_updates_equal_rebuild with VP_TEST_SEED=2815001669631: a plan whose joins failed went on
 * to the retry joins into "the part of the roadmap the last search reached", but no search had run in that
 * plan: the labels were the last plan's, different on the updated map and on the fresh build, so one
 * map joined and found a 29.3 m roadmap route and the other took the straight segment (length_raw 29.30
 * against 7.00). The retry now runs only after a search of the same plan. */
static void regress_retry_join_stale_search_labels(void **state)
{
    /* the generator's state when that run reached test_local_updates_equal_rebuild (host: the target
     * builds divide the iterations of the tests before it, so there the maps differ) */
    vp_test_reseed(1252281106611665883ull);
    test_local_updates_equal_rebuild(state);
    vp_test_reseed(vp_test_seed());
}

/* regress_join_tie_overlapping_edges (fuzz G55: the api_f long run of session 8; float, power mode,
 * cover model, the roadmap path). The wall's cover circles at x = 0 and x = 0.5 have equal radii, so
 * their power edge is the line x = 0.25: the left side of the shrunk workspace. The roadmap holds that
 * edge's piece (cut by the circles at y = 0.61902827) and the boundary piece along the same side (cut
 * at 0.61902857), up to the vertex with circle 8, which lies on the side (0.25, 6.63944006 computed as
 * the vertex, 6.63944054 as the crossing of the other edge there). The goal, 0.5 mm from the side,
 * has the same nearest point on both pieces at the same distance; the join then chose by edge slot,
 * and after these updates the slots differ from a fresh build's: a path of 7 points against 6
 * (12.2033443 m against 12.2033434 m). Joins now compare the candidates' edge ends before the slot
 * (vp_planner.c cand_less). */
static void regress_join_tie_overlapping_edges(void **state)
{
    static const struct {
        int op; /* 0 add circle, 1 remove, 2 build */
        int32_t id;
        double x, y, r;
    } ops[] = {
        {0, 2, 18.125, 7.5, 1.525978950667195e-05}, {2, 0, 0, 0, 0},
        {0, 3, 16.5, 12.375, 0.12500572204589844}, {2, 0, 0, 0, 0},
        {0, 4, 16.5, 12.375, 0.086029410362243652}, {0, 5, 6.5, 5.4375, 0.086029410362243652},
        {0, 6, 3.5, 12.375, 0.0013814755948260427}, {2, 0, 0, 0, 0},
        {1, 3, 0, 0, 0}, {2, 0, 0, 0, 0},
        {1, 5, 0, 0, 0},
        {0, 7, 3.5, 12.375, 0.086029410362243652}, {0, 8, 3.5, 12.375, 0.086044669151306152},
        {0, 9, 3.5, 12.375, 1.6611815690994263}, {1, 6, 0, 0, 0},
        {0, 10, 1.46875, 12.375, 2.1186470985412598}, {1, 4, 0, 0, 0},
        {1, 9, 0, 0, 0}, {1, 10, 0, 0, 0},
    };
    vp_planner_cfg_t cfg;
    vp_obstacle_t ob;
    vp_plan_opts_t opts;
    static vp_path_t other;
    vp_vec2_t s = v2(2.000152587890625, 1.465552806854248), g = v2(0.25052642822265625, 4.3405814170837402);
    size_t k;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0.0, VP_DIAGRAM_POWER);
    cfg.model = VP_MODEL_COVER;
    cfg.tolerance = (vp_real)0.20000000298023224;
    assert_int_equal(vp_planner_init(&g_planner, &cfg), VP_OK);
    assert_int_equal(vp_planner_build(&g_planner), VP_OK);
    memset(&ob, 0, sizeof ob);
    assert_int_equal(vp_segment_obstacle(&ob, v2(0, 0.029297322034835815), v2(1, 0.029297322034835815),
                                         (vp_real)0.60000002384185791, true), VP_OK);
    ob.id = 1;
    assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
    for (k = 0; k < sizeof ops / sizeof ops[0]; ++k) {
        if (ops[k].op == 0) {
            ob = circle_ob(ops[k].id, ops[k].x, ops[k].y, ops[k].r);
            assert_int_equal(vp_planner_add_obstacle(&g_planner, &ob), VP_OK);
        } else if (ops[k].op == 1) {
            assert_int_equal(vp_planner_remove_obstacle(&g_planner, ops[k].id), VP_OK);
        } else {
            assert_int_equal(vp_planner_build(&g_planner), VP_OK);
        }
    }
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTCUT;
    opts.shortcut = false;
    rebuild_from(&g_planner);
    assert_int_equal(vp_planner_plan(&g_planner, s, g, &opts, &g_path), VP_OK);
    assert_int_equal(vp_planner_plan(&g_rebuilt, s, g, &opts, &other), VP_OK);
    assert_int_equal(g_path.n, other.n);
    assert_true(g_path.length == other.length);
    assert_memory_equal(g_path.pts, other.pts, sizeof(vp_vec2_t) * g_path.n);
    check_equals_rebuild(&g_planner);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_errors),
        cmocka_unit_test(test_obstacle_errors),
        cmocka_unit_test(test_plan_errors),
        cmocka_unit_test(test_no_path),
        cmocka_unit_test(test_empty_map),
        cmocka_unit_test(test_one_two_obstacles),
        cmocka_unit_test(test_collinear_centres),
        cmocka_unit_test(test_cocircular_ring_and_grid),
        cmocka_unit_test(test_far_from_origin),
        cmocka_unit_test(test_duplicate_centres),
        cmocka_unit_test(test_start_inside_inflated),
        cmocka_unit_test(test_corridors),
        cmocka_unit_test(test_random_paths),
        cmocka_unit_test(test_plan_keeps_map),
        cmocka_unit_test(test_power_completeness),
        cmocka_unit_test(test_garbage_memory_plans_as_clean),
        cmocka_unit_test(test_vedge_table_grows_by_rebuild),
        cmocka_unit_test(test_vedge_stamp_wrap),
        cmocka_unit_test(test_plan_workspace_shared),
        cmocka_unit_test(test_id_table_grows),
        cmocka_unit_test(test_local_updates_equal_rebuild),
        cmocka_unit_test(regress_retry_join_stale_search_labels),
        cmocka_unit_test(test_cover_updates_equal_rebuild),
        cmocka_unit_test(test_cover_capacity_rollback),
        cmocka_unit_test(test_segment_shapes),
        cmocka_unit_test(test_cover_corridor_wall),
        cmocka_unit_test(test_model_cfg),
        cmocka_unit_test(test_cover_huge_shapes),
        cmocka_unit_test(test_update_capacity_keeps_map),
        cmocka_unit_test(test_update_capacity_midway),
        cmocka_unit_test(regress_join_tie_by_slot),
        cmocka_unit_test(regress_voronoi_add_merge_out_of_range),
        cmocka_unit_test(regress_member_order_local_merge),
        cmocka_unit_test(regress_join_tie_overlapping_edges),
    };
    vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
