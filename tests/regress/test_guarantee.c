/*
 * test_guarantee.c — issue 11, item 4: the two guarantees of the cover model, on random maps of walls
 * (segments with flat ends, capsules), boxes (rotated rectangles) and circles, power mode, tolerance
 * 0.05 m, checked with this file's own geometry and oracle.h (nothing from lib/):
 *   - safety: every path found keeps at least robot radius + safety from every TRUE shape (start and
 *     goal are chosen at least that far, so oracle_check_path's rule is exactly this);
 *   - completeness up to the tolerance: whenever a grid search over the true shapes inflated by
 *     robot radius + safety + tolerance finds a path, the planner finds one (both path kinds). The grid
 *     is conservative: a cell counts free only if its whole square keeps that distance (its centre
 *     keeps the distance plus half its diagonal, plus 1 mm for the grid snapping of the circles) and
 *     lies inside the workspace shrunk by the robot radius; 4-connected moves stay inside the union of
 *     two free squares. Since the cover's circles lie within the tolerance of the shape, such a path
 *     keeps out of every inflated circle, and power mode is complete in its circle model.
 * VP_TEST_ITERS sets the number of maps (default 300); VP_GUARANTEE_LONG=1 runs 5000. Seed printed.
 */
#include <voroplan/voroplan.h>
#include "../unit/vp_test_build.h"
#include "vp_test_support.h"
#include "oracle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static vp_planner_t g_p;
static vp_path_t g_path;

#define W 10.0
#define H 8.0
#define ROBOT 0.2
#define SAFETY 0.1
#define TOL 0.05
#define CELL 0.08
#define NX 125 /* W / CELL */
#define NY 100 /* H / CELL */
#define MAX_OB 14

/* ---- the test's own distances (double) ------------------------------------------------------------ */

typedef struct {
    double x, y;
} gp_t;

static double g_dist_seg(gp_t p, gp_t a, gp_t b)
{
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy, t = 0.0;
    if (l2 > 0.0) {
        t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    }
    return hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/* distance from p to a convex polygon (0 inside) */
static double g_dist_poly(gp_t p, const gp_t *v, int n)
{
    int i, pos = 0, neg = 0;
    double m = INFINITY;
    for (i = 0; i < n; ++i) {
        gp_t a = v[i], b = v[(i + 1) % n];
        double c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        pos |= c > 0.0;
        neg |= c < 0.0;
        m = fmin(m, g_dist_seg(p, a, b));
    }
    return (pos && neg) ? m : 0.0;
}

/* distance from p to obstacle ob's true shape, from its fields as the planner was given them */
static double g_dist_shape(const vp_obstacle_t *ob, gp_t p)
{
    gp_t v[VP_MAX_POLY_VERTS];
    int i;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        return fmax(0.0, hypot(p.x - (double)ob->circle.c.x, p.y - (double)ob->circle.c.y) - (double)ob->circle.r);
    }
    if (ob->shape == VP_SHAPE_CAPSULE) {
        gp_t a = {(double)ob->verts[0].x, (double)ob->verts[0].y}, b = {(double)ob->verts[1].x, (double)ob->verts[1].y};
        return fmax(0.0, g_dist_seg(p, a, b) - (double)ob->circle.r);
    }
    if (ob->shape == VP_SHAPE_SEGMENT) {
        double ax = (double)ob->verts[0].x, ay = (double)ob->verts[0].y, bx = (double)ob->verts[1].x,
               by = (double)ob->verts[1].y, l = hypot(bx - ax, by - ay), h = (double)ob->circle.r;
        double wx = -(by - ay) / l * h, wy = (bx - ax) / l * h;
        v[0].x = ax + wx; v[0].y = ay + wy;
        v[1].x = bx + wx; v[1].y = by + wy;
        v[2].x = bx - wx; v[2].y = by - wy;
        v[3].x = ax - wx; v[3].y = ay - wy;
        return g_dist_poly(p, v, 4);
    }
    for (i = 0; i < ob->n_verts; ++i) {
        v[i].x = (double)ob->verts[i].x;
        v[i].y = (double)ob->verts[i].y;
    }
    return g_dist_poly(p, v, ob->n_verts);
}

/* ---- random maps ------------------------------------------------------------------------------------ */

static vp_obstacle_t g_obs[MAX_OB];
static int g_n;

static void random_map(void)
{
    int i;
    g_n = (int)vp_test_randint(4, MAX_OB);
    for (i = 0; i < g_n; ++i) {
        vp_obstacle_t *ob = &g_obs[i];
        double x = vp_test_uniform(0.5, W - 0.5), y = vp_test_uniform(0.5, H - 0.5);
        double t = vp_test_uniform(0.0, 3.14159265358979);
        int kind = (int)(vp_test_rand() % 4);
        memset(ob, 0, sizeof *ob);
        if (kind <= 1) {
            /* a wall: flat or round ends */
            double l = vp_test_uniform(1.0, 4.0), th = vp_test_uniform(0.05, 0.3);
            vp_vec2_t a = v2(x - 0.5 * l * cos(t), y - 0.5 * l * sin(t)), b = v2(x + 0.5 * l * cos(t), y + 0.5 * l * sin(t));
            assert_int_equal(vp_segment_obstacle(ob, a, b, (vp_real)th, kind == 1), VP_OK);
        } else if (kind == 2) {
            /* a box, turned by t */
            double hx = vp_test_uniform(0.1, 0.6), hy = vp_test_uniform(0.1, 0.6), c = cos(t), s = sin(t);
            static const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
            int k;
            ob->shape = VP_SHAPE_POLYGON;
            ob->n_verts = 4;
            for (k = 0; k < 4; ++k) {
                ob->verts[k] = v2(x + c * sx[k] * hx - s * sy[k] * hy, y + s * sx[k] * hx + c * sy[k] * hy);
            }
        } else {
            ob->shape = VP_SHAPE_CIRCLE;
            ob->circle.c = v2(x, y);
            ob->circle.r = (vp_real)vp_test_uniform(0.1, 0.6);
        }
        ob->id = i + 1;
    }
}

/* ---- the conservative grid ---------------------------------------------------------------------------- */

static unsigned char g_free[NY][NX];
static int g_seen[NY][NX], g_stamp;
static int g_queue[NX * NY];

static void grid_fill(double need)
{
    double hd = CELL * sqrt(0.5) + 1e-3;
    int i, j, k;
    for (j = 0; j < NY; ++j) {
        for (i = 0; i < NX; ++i) {
            gp_t c = {(i + 0.5) * CELL, (j + 0.5) * CELL};
            bool f = c.x - 0.5 * CELL >= ROBOT && c.x + 0.5 * CELL <= W - ROBOT && c.y - 0.5 * CELL >= ROBOT &&
                     c.y + 0.5 * CELL <= H - ROBOT;
            for (k = 0; k < g_n && f; ++k) {
                f = g_dist_shape(&g_obs[k], c) >= need + hd;
            }
            g_free[j][i] = f ? 1u : 0u;
        }
    }
}

static bool grid_connected(int si, int sj, int gi, int gj)
{
    int qh = 0, qt = 0;
    g_stamp++;
    g_seen[sj][si] = g_stamp;
    g_queue[qt++] = sj * NX + si;
    while (qh < qt) {
        int c = g_queue[qh++], ci = c % NX, cj = c / NX, d;
        static const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
        if (ci == gi && cj == gj) {
            return true;
        }
        for (d = 0; d < 4; ++d) {
            int ni = ci + di[d], nj = cj + dj[d];
            if (ni >= 0 && nj >= 0 && ni < NX && nj < NY && g_free[nj][ni] && g_seen[nj][ni] != g_stamp) {
                g_seen[nj][ni] = g_stamp;
                g_queue[qt++] = nj * NX + ni;
            }
        }
    }
    return false;
}

static bool random_free_cell(int *ci, int *cj)
{
    int tries;
    for (tries = 0; tries < 2000; ++tries) {
        int i = (int)vp_test_randint(0, NX - 1), j = (int)vp_test_randint(0, NY - 1);
        if (g_free[j][i]) {
            *ci = i;
            *cj = j;
            return true;
        }
    }
    return false;
}

static void print_map(void)
{
    int k;
    for (k = 0; k < g_n; ++k) {
        const vp_obstacle_t *ob = &g_obs[k];
        if (ob->shape == VP_SHAPE_CIRCLE) {
            print_error("  circle (%.17g, %.17g) r %.17g\n", (double)ob->circle.c.x, (double)ob->circle.c.y,
                        (double)ob->circle.r);
        } else if (ob->shape == VP_SHAPE_POLYGON) {
            print_error("  polygon (%.17g, %.17g) (%.17g, %.17g) (%.17g, %.17g) (%.17g, %.17g)\n",
                        (double)ob->verts[0].x, (double)ob->verts[0].y, (double)ob->verts[1].x, (double)ob->verts[1].y,
                        (double)ob->verts[2].x, (double)ob->verts[2].y, (double)ob->verts[3].x, (double)ob->verts[3].y);
        } else {
            print_error("  %s (%.17g, %.17g)-(%.17g, %.17g) half-width %.17g\n",
                        ob->shape == VP_SHAPE_CAPSULE ? "capsule" : "segment", (double)ob->verts[0].x,
                        (double)ob->verts[0].y, (double)ob->verts[1].x, (double)ob->verts[1].y, (double)ob->circle.r);
        }
    }
}

static void test_cover_guarantees(void **state)
{
    static const vp_path_kind_t kinds[2] = {VP_PATH_SHORTCUT, VP_PATH_SHORTEST};
    const char *lng = getenv("VP_GUARANTEE_LONG");
    int iters = (lng != NULL && *lng == '1') ? 5000 : vp_test_iters(300), it;
    int proved = 0, found = 0, refused_capacity = 0, pairs = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_planner_cfg_t cfg;
        int k, q;
        vp_err_t err;
        random_map();
        vp_planner_cfg_default(&cfg);
        cfg.ws_min = v2(0, 0);
        cfg.ws_max = v2(W, H);
        cfg.robot_radius = (vp_real)ROBOT;
        cfg.safety = (vp_real)SAFETY;
        cfg.diagram = VP_DIAGRAM_POWER;
        cfg.model = VP_MODEL_COVER;
        cfg.tolerance = (vp_real)TOL;
        assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
        for (k = 0; k < g_n; ++k) {
            assert_int_equal(vp_planner_add_obstacle(&g_p, &g_obs[k]), VP_OK);
        }
        err = vp_planner_build(&g_p);
        if (err == VP_ERR_CAPACITY) {
            refused_capacity++; /* the test build's capacities (vp_test_config.h) */
            continue;
        }
        assert_int_equal(err, VP_OK);
        grid_fill(ROBOT + SAFETY + TOL);
        for (q = 0; q < 4; ++q) {
            int si, sj, gi, gj;
            vp_vec2_t s, g;
            bool conn;
            if (!random_free_cell(&si, &sj) || !random_free_cell(&gi, &gj)) {
                break;
            }
            s = v2((si + 0.5) * CELL, (sj + 0.5) * CELL);
            g = v2((gi + 0.5) * CELL, (gj + 0.5) * CELL);
            conn = grid_connected(si, sj, gi, gj);
            pairs++;
            proved += conn;
            for (k = 0; k < 2; ++k) {
                vp_plan_opts_t opts;
                char msg[256];
                vp_plan_opts_default(&opts);
                opts.path = kinds[k];
                err = vp_planner_plan(&g_p, s, g, &opts, &g_path);
                if (conn && err != VP_OK) {
                    print_error("map %d (%d obstacles, %u generators), %s: (%.17g, %.17g) -> (%.17g, %.17g): %s, "
                                "but the grid over the true shapes finds a path\n",
                                it, g_n, (unsigned)g_p.tri.n_active, k ? "shortest" : "shortcut", (double)s.x,
                                (double)s.y, (double)g.x, (double)g.y, vp_strerror(err));
                    print_map();
                    fail();
                }
                if (err == VP_OK) {
                    found += k == 0;
                    if (oracle_check_path(&g_p, &g_path, s, g, msg, sizeof msg) != 0) {
                        print_error("map %d: %s\n", it, msg);
                        print_map();
                        fail();
                    }
                } else {
                    assert_true(err == VP_ERR_NO_PATH);
                }
            }
        }
    }
    printf("# cover guarantees: %d maps, %d start/goal pairs, %d proved connected by the grid, %d planned "
           "(shortcut), %d maps over the test capacities\n",
           iters, pairs, proved, found, refused_capacity);
    assert_true(proved > 0);
    assert_true(refused_capacity * 10 < iters);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cover_guarantees),
    };
    vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
