/* test_power_only.c — the library compiled with -DVP_NO_VORONOI_MODE (lib/include/voroplan/vp_config.h):
 * voronoi mode is refused at init, and the power mode that is left plans as it does in the full
 * library: every path is checked by the independent oracle (tests/regress/oracle.h, geometry of its
 * own), locally updated maps plan exactly like fresh builds, and no_path answers on small maps are
 * checked against a free straight segment. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "voroplan/voroplan.h"
#include "vp_test_build.h"
#include "vp_test_support.h"
#include "../regress/oracle.h"

#ifndef VP_NO_VORONOI_MODE
#error "test_power_only.c is built against the library compiled with -DVP_NO_VORONOI_MODE"
#endif

static vp_planner_t g_p, g_fresh;
static vp_path_t g_path, g_other;

/* a random start or goal the planner accepts */
static int random_query_point(const vp_planner_t *p, vp_vec2_t *q)
{
    int k;
    for (k = 0; k < 200; ++k) {
        *q = v2(vp_test_uniform((double)p->cfg.ws_min.x, (double)p->cfg.ws_max.x),
                vp_test_uniform((double)p->cfg.ws_min.y, (double)p->cfg.ws_max.y));
        if (vp_planner_check_position(p, *q, NULL) == VP_OK) {
            return 1;
        }
    }
    return 0;
}

/* The circumscribed circle of a shape of random_obstacle, by the test's own geometry: the circle itself,
 * or a rectangle's centre and half-diagonal (the smallest circle holding a rectangle). 0 for other shapes. */
static int own_circle(const vp_obstacle_t *ob, double *cx, double *cy, double *r)
{
    if (ob->shape == VP_SHAPE_CIRCLE) {
        *cx = (double)ob->circle.c.x;
        *cy = (double)ob->circle.c.y;
        *r = (double)ob->circle.r;
        return 1;
    }
    if (ob->shape == VP_SHAPE_POLYGON && ob->n_verts == 4) {
        double x0 = (double)ob->verts[0].x, y0 = (double)ob->verts[0].y;
        double x2 = (double)ob->verts[2].x, y2 = (double)ob->verts[2].y;
        *cx = 0.5 * (x0 + x2);
        *cy = 0.5 * (y0 + y2);
        *r = 0.5 * sqrt((x2 - x0) * (x2 - x0) + (y2 - y0) * (y2 - y0));
        return 1;
    }
    return 0;
}

/* The straight segment is a path in the planning model, with the oracle's tolerance to spare: it keeps
 * the robot radius plus safety from every true shape, and it does not come near the inflated
 * circumscribed circle of any obstacle that holds neither end (a segment with no end in a circle must
 * not enter it: README "Two diagram modes"). An end within the tolerance band of a circle's boundary
 * makes the answer "not proven" (0), as does a shape without a circle of the test's own. A box's true
 * shape can leave the segment free while its circle blocks it (VP_TEST_SEED=51818375758323 claimed a
 * straight path through a rectangle's circle, where no_path was right). */
static int straight_free(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b)
{
    double tol = 10.0 * oracle_tol(p), infl = (double)p->cfg.robot_radius + (double)p->cfg.safety;
    double need = infl + tol;
    vp_idx_t k;
    for (k = 0; k < p->n_obst; ++k) {
        double cx, cy, r, da, db;
        or_pt_t c;
        if (or_seg_shape(&p->obst[k], or_pt(a), or_pt(b)) < need || !own_circle(&p->obst[k], &cx, &cy, &r)) {
            return 0;
        }
        c.x = cx;
        c.y = cy;
        r += infl;
        da = or_dist(or_pt(a), c);
        db = or_dist(or_pt(b), c);
        if (fabs(da - r) <= tol || fabs(db - r) <= tol) {
            return 0; /* an end on the boundary, as far as the test can tell */
        }
        if (da > r && db > r && or_point_seg(c, or_pt(a), or_pt(b)) < r + tol) {
            return 0; /* enters a circle that holds neither end */
        }
    }
    return 1;
}

static void test_voronoi_refused(void **state)
{
    vp_planner_cfg_t cfg;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.25, 0.0, VP_DIAGRAM_VORONOI);
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_ERR_INVALID);
    vp_test_cfg(&cfg, 0, 0, 10, 10, 0.25, 0.0, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
}

/* Random maps changed by local adds and removes: after every change each plan is safe by the oracle
 * and equal, point for point, to the plan of a fresh build of the same obstacles. */
static void test_updates_safe_and_equal(void **state)
{
    int iters = vp_test_iters(40), it, planned = 0, no_path = 0;
    char msg[256];
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_planner_cfg_t cfg;
        int i, op, next_id = 1;
        vp_test_cfg(&cfg, 0, 0, 20, 15, 0.2, vp_test_uniform(0.0, 0.2), VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
        for (i = (int)vp_test_randint(0, 30); i > 0; --i) {
            vp_obstacle_t ob = random_obstacle(next_id++, 20, 15, 0.9);
            assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
        }
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        for (op = 0; op < 20; ++op) {
            vp_idx_t k;
            int q;
            if (g_p.n_obst == 0 || vp_test_rand() % 5 < 3) {
                vp_obstacle_t ob = random_obstacle(next_id++, 20, 15, 0.9);
                assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
            } else {
                k = (vp_idx_t)vp_test_randint(0, (int64_t)g_p.n_obst - 1);
                assert_int_equal(vp_planner_remove_obstacle(&g_p, g_p.obst[k].id), VP_OK);
            }
            assert_int_equal(vp_planner_init(&g_fresh, &g_p.cfg), VP_OK);
            for (k = 0; k < g_p.n_obst; ++k) {
                assert_int_equal(vp_planner_add_obstacle(&g_fresh, &g_p.obst[k]), VP_OK);
            }
            assert_int_equal(vp_planner_build(&g_fresh), VP_OK);
            for (q = 0; q < 2; ++q) {
                vp_vec2_t s, g;
                vp_plan_opts_t opts;
                vp_err_t e1, e2;
                if (!random_query_point(&g_p, &s) || !random_query_point(&g_p, &g)) {
                    continue;
                }
                vp_plan_opts_default(&opts);
                if (q == 1) {
                    opts.path = VP_PATH_SHORTEST;
                }
                e1 = vp_planner_plan(&g_p, s, g, &opts, &g_path);
                e2 = vp_planner_plan(&g_fresh, s, g, &opts, &g_other);
                assert_int_equal(e1, e2);
                if (e1 == VP_OK) {
                    planned++;
                    if (oracle_check_path(&g_p, &g_path, s, g, msg, sizeof(msg)) != 0) {
                        print_error("%s\n", msg);
                        fail();
                    }
                    assert_int_equal(g_path.n, g_other.n);
                    assert_memory_equal(g_path.pts, g_other.pts, sizeof(vp_vec2_t) * g_path.n);
                } else {
                    assert_int_equal(e1, VP_ERR_NO_PATH);
                    no_path++;
                    /* complete: no free straight segment either */
                    assert_false(straight_free(&g_p, s, g));
                }
            }
        }
    }
    printf("# power-only: %d paths checked by the oracle, %d no_path (none with a free straight segment)\n",
           planned, no_path);
    assert_true(planned > iters * 20); /* most queries on these sparse maps have a path */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_voronoi_refused),
        cmocka_unit_test(test_updates_safe_and_equal),
    };
    vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
