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

/* the straight segment keeps out of every inflated circumscribed circle (with the oracle's tolerance
 * to spare): power mode is complete in the circle model, where a box is its circle; a segment that
 * keeps only the radius plus safety from the true box may cross that circle and the map rightly have
 * no path (seeds 3592390748140, 2832181536763 and six more: about 1 run in 100 failed). The circles
 * of the test's own: random_obstacle makes circles and axis-aligned boxes, whose smallest circle is
 * centred on the box with half its diagonal as radius. */
static int straight_free(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b)
{
    double infl = (double)p->cfg.robot_radius + (double)p->cfg.safety + 10.0 * oracle_tol(p);
    vp_idx_t k;
    for (k = 0; k < p->n_obst; ++k) {
        const vp_obstacle_t *ob = &p->obst[k];
        or_pt_t c;
        double r;
        if (ob->shape == VP_SHAPE_CIRCLE) {
            c = or_pt(ob->circle.c);
            r = (double)ob->circle.r;
        } else {
            or_pt_t lo = or_pt(ob->verts[0]), hi = or_pt(ob->verts[0]);
            int i;
            for (i = 1; i < (int)ob->n_verts; ++i) {
                or_pt_t v = or_pt(ob->verts[i]);
                lo.x = fmin(lo.x, v.x);
                lo.y = fmin(lo.y, v.y);
                hi.x = fmax(hi.x, v.x);
                hi.y = fmax(hi.y, v.y);
            }
            c.x = 0.5 * (lo.x + hi.x);
            c.y = 0.5 * (lo.y + hi.y);
            r = 0.5 * hypot(hi.x - lo.x, hi.y - lo.y);
        }
        if (or_point_seg(c, or_pt(a), or_pt(b)) < r + infl) {
            return 0;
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
                    /* complete in the circle model: no straight segment free of the circles either */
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
