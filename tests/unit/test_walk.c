/* The power-mode segment test by cells crossed (walk_free in lib/src/vp_planner.c) against the scan over
 * every generator it replaces. Built against a library compiled with VP_WALK_VERIFY, which exports
 * vp_planner_segment_check: the walk's answer (1 free, 0 blocked, -1 left to the scan) and the scan's.
 * Whenever the walk answers, it must answer as the scan does; and it must answer most segments, or the
 * planner is back to O(generators) per segment. Maps: random circles and boxes, dense and overlapping
 * ones, a cocircular grid, collinear centres, a map 1000 m from the origin; segments between random
 * points, from points inside circles, along grid lines through cocircular vertices. */
#include <voroplan/voroplan.h>
#include "vp_test_build.h"
#include "vp_test_support.h"
#include <stdio.h>

void vp_planner_segment_check(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b, int *walk, bool *scan);

static vp_planner_t g_p;

typedef struct {
    long segments, decided, free_decided, blocked_decided, mismatches;
    long fe_segments, fe_decided; /* of those with ends the planner accepts */
} walk_count_t;

static void check_segments(const vp_planner_t *p, double x0, double y0, double x1, double y1, int n,
                           bool free_ends, walk_count_t *c)
{
    int i;
    for (i = 0; i < n; ++i) {
        vp_vec2_t a, b;
        int w;
        bool s;
        if (i % 4 == 3) {
            /* a short segment: most cross few cells */
            double ax = vp_test_uniform(x0, x1), ay = vp_test_uniform(y0, y1);
            double l = 0.05 * (x1 - x0);
            a = v2(ax, ay);
            b = v2(ax + vp_test_uniform(-l, l), ay + vp_test_uniform(-l, l));
        } else {
            a = v2(vp_test_uniform(x0, x1), vp_test_uniform(y0, y1));
            b = v2(vp_test_uniform(x0, x1), vp_test_uniform(y0, y1));
        }
        if (free_ends) {
            /* ends the planner accepts (a robot could stand there): a segment with an end in an
             * inflated circle is the scan's by design, so these few are left to it */
            int tries = 0;
            while (tries++ < 50 && (vp_planner_check_position(p, a, NULL) != VP_OK ||
                                    vp_planner_check_position(p, b, NULL) != VP_OK)) {
                a = v2(vp_test_uniform(x0, x1), vp_test_uniform(y0, y1));
                b = v2(a.x + vp_test_uniform(-0.5, 0.5) * (x1 - x0), a.y + vp_test_uniform(-0.5, 0.5) * (y1 - y0));
            }
        }
        vp_planner_segment_check(p, a, b, &w, &s);
        c->segments++;
        if (free_ends && vp_planner_check_position(p, a, NULL) == VP_OK && vp_planner_check_position(p, b, NULL) == VP_OK) {
            c->fe_segments++;
            c->fe_decided += w >= 0;
        }
        if (w >= 0) {
            c->decided++;
            if (w == 1) {
                c->free_decided++;
            } else {
                c->blocked_decided++;
            }
            if ((w == 1) != s) {
                c->mismatches++;
                print_message("mismatch: (%.17g, %.17g)-(%.17g, %.17g): walk %d, scan %d\n", (double)a.x,
                              (double)a.y, (double)b.x, (double)b.y, w, (int)s);
            }
        }
    }
}

static void build_random(double w, double h, int n, double rmax, double off)
{
    vp_planner_cfg_t cfg;
    int i;
    vp_test_cfg(&cfg, off, off, off + w, off + h, 0.2, 0.05, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
    for (i = 0; i < n; ++i) {
        vp_obstacle_t ob = random_obstacle(i + 1, w, h, rmax);
        if (ob.shape == VP_SHAPE_CIRCLE) {
            ob.circle.c.x += (vp_real)off;
            ob.circle.c.y += (vp_real)off;
        } else {
            int k;
            for (k = 0; k < (int)ob.n_verts; ++k) {
                ob.verts[k].x += (vp_real)off;
                ob.verts[k].y += (vp_real)off;
            }
        }
        assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    }
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
}

static void report(const char *what, const walk_count_t *c)
{
    print_message("%s: %ld segments, walk decided %ld (%ld free, %ld blocked), %ld mismatches; with free ends "
                  "%ld, decided %ld\n",
                  what, c->segments, c->decided, c->free_decided, c->blocked_decided, c->mismatches, c->fe_segments,
                  c->fe_decided);
    assert_int_equal(c->mismatches, 0);
}

/* Random maps, sparse to dense. The walk must decide at least 80 % of all segments and 90 % of those
 * whose ends the planner accepts (an end inside a box's circumscribed circle is the scan's), with both
 * answers among them (a walk that always gave up would pass the equality check alone). */
static void test_walk_matches_scan_random(void **state)
{
    walk_count_t c = {0, 0, 0, 0, 0, 0, 0};
    int m;
    (void)state;
    for (m = 0; m < 40; ++m) {
        int n = (int)vp_test_randint(3, 250);
        double side = vp_test_uniform(8.0, 60.0);
        double rmax = (m % 3 == 0) ? 3.0 : 0.8; /* one map in three dense with big, overlapping shapes */
        build_random(side, side, n, rmax, (m % 5 == 4) ? 1000.0 : 0.0);
        check_segments(&g_p, g_p.cfg.ws_min.x, g_p.cfg.ws_min.y, g_p.cfg.ws_max.x, g_p.cfg.ws_max.y, 400, m % 2 == 0, &c);
    }
    report("random maps", &c);
    assert_true(c.decided * 10 >= c.segments * 8);
    assert_true(c.fe_decided * 10 >= c.fe_segments * 9);
    assert_true(c.free_decided > c.segments / 20);
    assert_true(c.blocked_decided > c.segments / 20);
}

/* A cocircular grid (every Voronoi vertex shared by four cells) and collinear centres; segments along
 * the grid lines and diagonals run through the degenerate vertices and along Voronoi edges. */
static void test_walk_matches_scan_degenerate(void **state)
{
    walk_count_t c = {0, 0, 0, 0, 0, 0, 0};
    vp_planner_cfg_t cfg;
    int i, j, k;
    (void)state;
    vp_test_cfg(&cfg, 0, 0, 20, 20, 0.2, 0.0, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
    for (i = 0; i < 9; ++i) {
        for (j = 0; j < 9; ++j) {
            vp_obstacle_t ob = circle_ob(i * 9 + j + 1, 2.0 + 2.0 * i, 2.0 + 2.0 * j, 0.3 + 0.1 * ((i + j) % 2));
            assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
        }
    }
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    for (k = 0; k < 10; ++k) {
        for (i = 0; i <= 9; ++i) {
            double u = 1.0 + 2.0 * i;
            int w1;
            bool s1;
            /* along the Voronoi edges x = u and y = u, and the diagonals through the vertices */
            vp_vec2_t pts[4][2] = {{v2(u, 0.3), v2(u, 19.7)},
                                   {v2(0.3, u), v2(19.7, u)},
                                   {v2(1.0, u), v2(u, 1.0)},
                                   {v2(u, 19.0), v2(19.0, u)}};
            int q;
            for (q = 0; q < 4; ++q) {
                vp_planner_segment_check(&g_p, pts[q][0], pts[q][1], &w1, &s1);
                c.segments++;
                if (w1 >= 0) {
                    c.decided++;
                    c.mismatches += (w1 == 1) != s1;
                }
            }
        }
        check_segments(&g_p, 0.2, 0.2, 19.8, 19.8, 200, k % 2 == 0, &c);
    }
    report("cocircular grid", &c);
    assert_true(c.decided * 10 >= c.segments * 8);

    memset(&c, 0, sizeof(c));
    vp_test_cfg(&cfg, 0, 0, 40, 10, 0.2, 0.0, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
    for (i = 0; i < 12; ++i) {
        vp_obstacle_t ob = circle_ob(i + 1, 2.0 + 3.0 * i, 5.0 + 1e-6 * i, 0.4 + 0.2 * (i % 3));
        assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    }
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    check_segments(&g_p, 0.2, 0.2, 39.8, 9.8, 2000, true, &c);
    report("near-collinear centres", &c);
}

/* Local updates: the walk reads the updated triangulation. */
static void test_walk_matches_scan_after_updates(void **state)
{
    walk_count_t c = {0, 0, 0, 0, 0, 0, 0};
    int r;
    (void)state;
    build_random(30.0, 30.0, 120, 1.0, 0.0);
    for (r = 0; r < 30; ++r) {
        vp_obstacle_t ob = random_obstacle(1000 + r, 30.0, 30.0, 1.5);
        assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
        assert_int_equal(vp_planner_remove_obstacle(&g_p, (int32_t)(r + 1)), VP_OK);
        check_segments(&g_p, 0.2, 0.2, 29.8, 29.8, 100, true, &c);
    }
    report("after local updates", &c);
    assert_true(c.fe_decided * 10 >= c.fe_segments * 9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_walk_matches_scan_random),
        cmocka_unit_test(test_walk_matches_scan_degenerate),
        cmocka_unit_test(test_walk_matches_scan_after_updates),
    };
    (void)vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
