/*
 * test_regress.c — one test per bug found (issue 8), named after its cause, kept for good. Paths are
 * checked by tests/regress/oracle.h (independent geometry against the true shapes).
 */
#include <voroplan/voroplan.h>
#include "../unit/vp_test_build.h"
#include "vp_test_support.h"
#include "oracle.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static vp_planner_t g_p;
static vp_path_t g_path;
static vp_roadmap_t g_before, g_after;

static void init(double x0, double y0, double x1, double y1, double r, double s, vp_diagram_t d)
{
    vp_planner_cfg_t cfg;
    vp_test_cfg(&cfg, x0, y0, x1, y1, r, s, d);
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
}

static void add_circle(int32_t id, double x, double y, double r)
{
    vp_obstacle_t ob = circle_ob(id, x, y, r);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
}

static vp_obstacle_t polygon(int32_t id, const double *xy, int n)
{
    vp_obstacle_t ob;
    int i;
    memset(&ob, 0, sizeof(ob));
    ob.id = id;
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = (uint8_t)n;
    for (i = 0; i < n; ++i) {
        ob.verts[i] = v2(xy[2 * i], xy[2 * i + 1]);
    }
    return ob;
}

/* plan with the shortcut path and with the raw roadmap path (the same roadmap: the same answer); every
 * path found must keep the promise. Returns the error of the shortcut plan. (The default path, the
 * shortest, is regress_shortest_margin_escape's: it may find a path where the roadmap has none.) */
static vp_err_t plan_checked(vp_vec2_t s, vp_vec2_t g)
{
    vp_plan_opts_t opts;
    vp_err_t err, err2;
    char msg[256];
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTCUT; /* (explicit: the library's default may change) */
    opts.shortcut = false;
    err2 = vp_planner_plan(&g_p, s, g, &opts, &g_path);
    if (err2 == VP_OK && oracle_check_path(&g_p, &g_path, s, g, msg, sizeof(msg)) != 0) {
        print_error("(no shortcut) %s\n", msg);
        fail();
    }
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTCUT;
    err = vp_planner_plan(&g_p, s, g, &opts, &g_path);
    assert_int_equal(err, err2);
    if (err == VP_OK && oracle_check_path(&g_p, &g_path, s, g, msg, sizeof(msg)) != 0) {
        print_error("%s\n", msg);
        fail();
    }
    return err;
}

/* Issue 8, K1: with the start inside a polygon's inflated circumscribed circle, the margin rule
 * accepted any move away from the circle's centre, which for a polygon can run into the shape. */
static void regress_polygon_margin_escape(void **state)
{
    static const double quad[] = {3, 4, 9, 4, 9, 6, 7, 6};
    int it, iters = vp_test_iters(200), found = 0, tried = 0;
    vp_obstacle_t ob = polygon(4, quad, 4);
    (void)state;
    init(0, 0, 12, 10, 0.25, 0.3, VP_DIAGRAM_POWER);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(plan_checked(v2(4.35, 5), v2(9.3, 5)), VP_OK);
    /* the fuzzer's family: random maps, the robot 0.3-1 m from a triangle */
    for (it = 0; it < iters; ++it) {
        double tri[6], cx = vp_test_uniform(3, 9), cy = vp_test_uniform(3, 7);
        vp_vec2_t s, g;
        int k, tries;
        vp_diagram_t mode = it % 4 == 3 ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        for (k = 0; k < 3; ++k) {
            double a = 2.0943951 * k + vp_test_uniform(-0.6, 0.6), r = vp_test_uniform(0.5, 2.5);
            tri[2 * k] = cx + r * cos(a);
            tri[2 * k + 1] = cy + r * sin(a);
        }
        init(0, 0, 12, 10, 0.25, vp_test_uniform(0, 0.4), mode);
        ob = polygon(1, tri, 3);
        if (vp_planner_add_obstacle(&g_p, &ob) != VP_OK) {
            continue; /* too thin */
        }
        if (vp_test_rand() % 2) {
            add_circle(2, vp_test_uniform(0, 12), vp_test_uniform(0, 10), vp_test_uniform(0.1, 1.0));
        }
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        for (tries = 0; tries < 100; ++tries) {
            double d;
            s = v2(vp_test_uniform(0.25, 11.75), vp_test_uniform(0.25, 9.75));
            d = or_point_shape(&g_p.obst[0], or_pt(s));
            if (d >= 0.3 && d <= 1.0 && vp_planner_check_position(&g_p, s, NULL) == VP_OK) {
                break;
            }
        }
        if (tries == 100) {
            continue;
        }
        for (tries = 0; tries < 100; ++tries) {
            g = v2(vp_test_uniform(0.25, 11.75), vp_test_uniform(0.25, 9.75));
            if (vp_planner_check_position(&g_p, g, NULL) == VP_OK) {
                break;
            }
        }
        if (tries == 100) {
            continue;
        }
        tried++;
        found += plan_checked(s, g) == VP_OK;
    }
    printf("# polygon margin: %d of %d queries found a path, every one clear of the true shapes\n", found, tried);
}

/* The shortest path (opts.path = VP_PATH_SHORTEST) for s -> g and g -> s, checked by the oracle; its
 * error must be the roadmap's (a false no-path is a failure too). Returns the error of s -> g. */
static vp_err_t plan_shortest_checked(vp_vec2_t s, vp_vec2_t g, int *no_path_mismatch, int *fallback)
{
    vp_plan_opts_t opts;
    vp_err_t err = VP_OK, err_rm;
    char msg[256];
    int dir;
    for (dir = 0; dir < 2; ++dir) {
        vp_vec2_t a = dir ? g : s, b = dir ? s : g;
        vp_err_t e;
        vp_plan_opts_default(&opts);
        opts.path = VP_PATH_SHORTCUT;
        err_rm = vp_planner_plan(&g_p, a, b, &opts, &g_path);
        opts.path = VP_PATH_SHORTEST;
        e = vp_planner_plan(&g_p, a, b, &opts, &g_path);
        if (e == VP_OK && oracle_check_path(&g_p, &g_path, a, b, msg, sizeof(msg)) != 0) {
            print_error("(shortest, %s) %s\n", dir ? "goal in margin" : "start in margin", msg);
            fail();
        }
        if (e == VP_OK && g_path.kind != VP_PATH_SHORTEST) {
            ++*fallback; /* the search found none, the roadmap decided (counted, printed) */
            print_message("shortest: no path in its graph, the roadmap's for (%g, %g) -> (%g, %g)\n", (double)a.x,
                          (double)a.y, (double)b.x, (double)b.y);
        }
        if (e != err_rm && !(e == VP_OK && err_rm == VP_ERR_NO_PATH)) {
            print_error("shortest: error %d, roadmap %d for (%g, %g) -> (%g, %g)\n", (int)e, (int)err_rm, (double)a.x,
                        (double)a.y, (double)b.x, (double)b.y);
            ++*no_path_mismatch;
        } else if (e != err_rm) {
            /* a path (checked above) where the roadmap has none: the roadmap's gap, not this test's */
            print_message("# shortest found a path, the roadmap (%s) none: (%g, %g) -> (%g, %g)\n",
                          g_p.cfg.diagram == VP_DIAGRAM_VORONOI ? "voronoi" : "power", (double)a.x, (double)a.y,
                          (double)b.x, (double)b.y);
        }
        if (dir == 0) {
            err = e;
        }
    }
    return err;
}

/* The shortest-path search (vp_path.c) kept the old margin rule after the roadmap's was fixed: from a
 * start inside a disc it left straight away from the disc's centre (issue 8's K1 again: through the
 * polygon). Now vp_path asks the planner for the true shapes' cone and rule. Both diagrams, start and
 * goal in the margin, and the random triangle maps of regress_polygon_margin_escape. */
static void regress_shortest_margin_escape(void **state)
{
    static const double quad[] = {3, 4, 9, 4, 9, 6, 7, 6};
    int it, iters = vp_test_iters(200), found = 0, tried = 0, mismatch = 0, fallback = 0, m;
    vp_obstacle_t ob = polygon(4, quad, 4);
    (void)state;
    for (m = 0; m < 2; ++m) {
        init(0, 0, 12, 10, 0.25, 0.3, m ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        assert_int_equal(plan_shortest_checked(v2(4.35, 5), v2(9.3, 5), &mismatch, &fallback), VP_OK);
    }
    assert_int_equal(mismatch, 0);
    assert_int_equal(fallback, 0);
    for (it = 0; it < iters; ++it) {
        double tri[6], cx = vp_test_uniform(3, 9), cy = vp_test_uniform(3, 7);
        vp_vec2_t s, g;
        int k, tries;
        vp_diagram_t mode = it % 4 == 3 ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        for (k = 0; k < 3; ++k) {
            double a = 2.0943951 * k + vp_test_uniform(-0.6, 0.6), r = vp_test_uniform(0.5, 2.5);
            tri[2 * k] = cx + r * cos(a);
            tri[2 * k + 1] = cy + r * sin(a);
        }
        init(0, 0, 12, 10, 0.25, vp_test_uniform(0, 0.4), mode);
        ob = polygon(1, tri, 3);
        if (vp_planner_add_obstacle(&g_p, &ob) != VP_OK) {
            continue; /* too thin */
        }
        if (vp_test_rand() % 2) {
            add_circle(2, vp_test_uniform(0, 12), vp_test_uniform(0, 10), vp_test_uniform(0.1, 1.0));
        }
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        for (tries = 0; tries < 100; ++tries) {
            double d;
            s = v2(vp_test_uniform(0.25, 11.75), vp_test_uniform(0.25, 9.75));
            d = or_point_shape(&g_p.obst[0], or_pt(s));
            if (d >= 0.3 && d <= 1.0 && vp_planner_check_position(&g_p, s, NULL) == VP_OK) {
                break;
            }
        }
        if (tries == 100) {
            continue;
        }
        for (tries = 0; tries < 100; ++tries) {
            g = v2(vp_test_uniform(0.25, 11.75), vp_test_uniform(0.25, 9.75));
            if (vp_planner_check_position(&g_p, g, NULL) == VP_OK) {
                break;
            }
        }
        if (tries == 100) {
            continue;
        }
        tried++;
        found += plan_shortest_checked(s, g, &mismatch, &fallback) == VP_OK;
    }
    printf("# shortest, margin: %d of %d queries found a path (and its reverse), every one clear of the true "
           "shapes; %d answers differ from the roadmap's; %d times the search's graph had none and the "
           "roadmap's path was returned\n",
           found, tried, mismatch, fallback);
    assert_true(tried >= iters / 2);
    assert_int_equal(mismatch, 0);
    /* the graph's known gap (vp_path.c): rare, at most 1 query in 100 (both directions counted) */
    assert_true(fallback * 100 <= 2 * tried);
}

/* Issue 8, K3: the triangulation decided on grid-snapped centres, while circumcentres, bisectors and
 * cuts used the unsnapped ones; for centres almost on one line the two disagree. Now a generator's
 * circle IS its grid values (centre g / 2^GRID_BITS, radius^2 = w) and holds the true inflated circle. */
static void regress_near_collinear_poles(void **state)
{
    vp_idx_t g;
    double step = 1.0 / (double)(1 << VP_GRID_BITS);
    (void)state;
    init(0, 0, 20, 110, 0.25, 0, VP_DIAGRAM_POWER);
    add_circle(1, 19.5, 28.7, 0.2);
    add_circle(2, 19.500004, 48.7, 0.4);
    add_circle(3, 19.500008, 71.0, 0.2);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(plan_checked(v2(19, 44), v2(19.45, 52)), VP_OK);
    for (g = 0; g < g_p.n_gen; ++g) {
        const vp_gen_t *gn = &g_p.gen[g];
        const vp_obstacle_t *ob = &g_p.obst[g_p.gen_obst[g]];
        double r = (double)gn->c.r;
        /* the geometry is the predicates' values */
        assert_true((double)gn->c.c.x == (double)gn->g.x * step && (double)gn->c.c.y == (double)gn->g.y * step);
        assert_true(r / step == floor(r / step) && (double)gn->w == (r / step) * (r / step));
        /* and holds the true inflated circle */
        assert_true(hypot((double)gn->c.c.x - (double)ob->circle.c.x, (double)gn->c.c.y - (double)ob->circle.c.y) +
                        (double)ob->circle.r + 0.25 <=
                    r);
    }
    /* the same three in float-sized offsets and mirrored, in both modes */
    {
        int mode;
        for (mode = 0; mode < 2; ++mode) {
            init(0, 0, 110, 20, 0.25, 0.05, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
            add_circle(1, 28.7, 19.5, 0.2);
            add_circle(2, 48.7, 19.500004, 0.4);
            add_circle(3, 71.0, 19.500008, 0.2);
            add_circle(4, 90.0, 19.499996, 0.3);
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
            (void)plan_checked(v2(44, 19), v2(52, 19.45));
            (void)plan_checked(v2(44, 19.6), v2(80, 19.7));
        }
    }
}

/* Issue 8, K4: the start's extra join split the edge the goal needed, and split halves were excluded
 * from later joins: a false no-path beside a free straight segment. */
static void regress_join_split_edge(void **state)
{
    int it, iters = vp_test_iters(100), found = 0, tried = 0;
    (void)state;
    init(0, 0, 20, 20, 0.25, 0, VP_DIAGRAM_POWER);
    add_circle(1, 19.15, 10, 0.33);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(plan_checked(v2(19.4, 5.41), v2(19.64, 9.56)), VP_OK);
    /* start and goal near the same edge, joined by a free straight segment: a path must exist */
    for (it = 0; it < iters; ++it) {
        double cx = vp_test_uniform(17, 19.5), cy = vp_test_uniform(2, 18), r = vp_test_uniform(0.1, 0.6);
        vp_vec2_t s = v2(vp_test_uniform(18.5, 19.75), vp_test_uniform(0.25, 19.75));
        vp_vec2_t g = v2(vp_test_uniform(18.5, 19.75), vp_test_uniform(0.25, 19.75));
        vp_obstacle_t ob;
        unsigned k;
        bool straight = true;
        init(0, 0, 20, 20, 0.25, 0, it % 2 ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        add_circle(1, cx, cy, r);
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        if (vp_planner_check_position(&g_p, s, NULL) != VP_OK || vp_planner_check_position(&g_p, g, NULL) != VP_OK) {
            continue;
        }
        for (k = 0; k < g_p.n_obst; ++k) {
            ob = g_p.obst[k];
            straight = straight && or_seg_shape(&ob, or_pt(s), or_pt(g)) >= 0.25 + 1e-3;
        }
        tried++;
        if (plan_checked(s, g) == VP_OK) {
            found++;
        } else if (straight && it % 2 == 0) {
            print_error("power mode: no path beside the free segment (%.9g,%.9g)-(%.9g,%.9g), circle (%.9g,%.9g) r %.9g\n",
                        (double)s.x, (double)s.y, (double)g.x, (double)g.y, cx, cy, r);
            fail();
        }
    }
    printf("# join split edge: %d of %d queries found a path\n", found, tried);
}

/* Issue 8: robot radius + safety (or an obstacle's inflated circle) beyond the grid was refused only by
 * the build, as "coordinate out of range" from inside. Now init and add_obstacle say so, unchanged. */
static void regress_inflation_out_of_range(void **state)
{
    vp_planner_cfg_t cfg;
    vp_obstacle_t ob;
    (void)state;
    vp_planner_cfg_default(&cfg);
    cfg.ws_max = v2(20, 20);
    cfg.robot_radius = (vp_real)0.25;
    cfg.safety = (vp_real)30000;
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_ERR_RANGE);
    cfg.safety = (vp_real)(VP_COORD_MAX / 2); /* large but on the grid */
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
    cfg.safety = (vp_real)0.1;
    assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
    add_circle(1, 5, 5, 1);
    memset(&ob, 0, sizeof(ob));
    ob.id = 2;
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle.c = v2(10, 10);
    ob.circle.r = (vp_real)29999.9;
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_ERR_RANGE);
    assert_int_equal(g_p.n_obst, 1);
    assert_true(vp_planner_find_obstacle(&g_p, 2) == VP_NONE);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_ERR_RANGE); /* built: the map stays */
    assert_true(g_p.built);
    assert_int_equal(plan_checked(v2(1, 1), v2(19, 19)), VP_OK);
    ob.circle.r = (vp_real)2;
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
}

/* The parts of the roadmap a plan may touch, compared slot by slot over the slots in use (slots past
 * the end hold nothing). */
static void roadmap_equal(const vp_roadmap_t *a, const vp_roadmap_t *b)
{
    vp_idx_t i, j;
    assert_int_equal(a->n_pts, b->n_pts);
    assert_int_equal(a->pt_free, b->pt_free);
    assert_int_equal(a->n_live_pts, b->n_live_pts);
    assert_int_equal(a->n_edges, b->n_edges);
    assert_int_equal(a->edge_free, b->edge_free);
    assert_int_equal(a->n_live_edges, b->n_live_edges);
    assert_memory_equal(a->pt, b->pt, sizeof(a->pt[0]) * a->n_pts);
    assert_memory_equal(a->kind, b->kind, sizeof(a->kind[0]) * a->n_pts);
    assert_memory_equal(a->edge, b->edge, sizeof(a->edge[0]) * a->n_edges);
    assert_memory_equal(a->enext, b->enext, sizeof(a->enext[0]) * a->n_edges);
    for (i = 0; i < a->n_pts; ++i) {
        for (j = 0; j < a->n_pts; ++j) {
            if (i != j) {
                assert_int_equal(vp_adj_get(&a->adj, i, j), vp_adj_get(&b->adj, i, j));
            }
        }
    }
    assert_memory_equal(a->vedge, b->vedge, sizeof(a->vedge));
    assert_memory_equal(a->border, b->border, sizeof(a->border));
    assert_memory_equal(a->tri_pt, b->tri_pt, sizeof(a->tri_pt));
}

/* Issue 8: a plan did not restore the roadmap's free-slot bookkeeping exactly: a slot taken from the
 * free list that was the last slot in use went back by shrinking the slot count, off the free list.
 * Local updates (removes) make free slots; plans after them must leave the roadmap as it was. */
static void regress_plan_restores_slots(void **state)
{
    int it, iters = vp_test_iters(30);
    (void)state;
    for (it = 0; it < iters; ++it) {
        int n = (int)vp_test_randint(2, 30), i, q;
        init(0, 0, 20, 15, 0.2, 0.1, it % 3 == 2 ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        for (i = 0; i < n; ++i) {
            add_circle(i + 1, vp_test_uniform(0, 20), vp_test_uniform(0, 15), vp_test_uniform(0.1, 0.8));
        }
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        for (q = 0; q < 12; ++q) {
            vp_plan_opts_t opts;
            vp_err_t err;
            vp_vec2_t s = v2(vp_test_uniform(0.2, 19.8), vp_test_uniform(0.2, 14.8));
            vp_vec2_t g = v2(vp_test_uniform(0.2, 19.8), vp_test_uniform(0.2, 14.8));
            if (q % 3 == 0) {
                /* an update between plans: frees and takes slots anywhere */
                int32_t id = (int32_t)vp_test_randint(1, n);
                if (vp_planner_find_obstacle(&g_p, id) != VP_NONE) {
                    err = vp_planner_remove_obstacle(&g_p, id);
                    assert_true(err == VP_OK || err == VP_ERR_CAPACITY);
                }
            }
            memcpy(&g_before, &g_p.rm, sizeof(g_before));
            vp_plan_opts_default(&opts);
            /* every path kind: the shortcut and roadmap paths, and the shortest (the default since this
             * test was written), alone and with count_both (the roadmap's joins and search as well; a
             * shortest search that finds none falls back to the roadmap too) */
            switch (q % 4) {
            case 0: opts.path = VP_PATH_SHORTCUT; break;
            case 1: opts.path = VP_PATH_SHORTCUT; opts.shortcut = false; break;
            case 2: opts.path = VP_PATH_SHORTEST; break;
            default: opts.path = VP_PATH_SHORTEST; opts.count_both = true; break;
            }
            err = vp_planner_plan(&g_p, s, g, &opts, &g_path);
            (void)err;
            memcpy(&g_after, &g_p.rm, sizeof(g_after));
            roadmap_equal(&g_before, &g_after);
        }
    }
}

/* ---- h-local: fuzz findings G3 (the boundary) ------------------------------------------------- */

/* Fuzz finding G3: two equal circles mirrored about x = y put their power bisector (y = x) through two
 * corners of the shrunk workspace exactly. The crossing's border entry and the corner's were two path
 * points at one place with a zero-length gap and no piece between them, so the bisector was not joined
 * to the boundary: no_path with a free straight segment from start to goal. Entries at one perimeter
 * position now share one path point. Built at once and by local updates, in both number types. */
static void regress_border_corner_crossing_no_path(void **state)
{
    int local;
    (void)state;
    for (local = 0; local < 2; ++local) {
        vp_idx_t i;
        init(0, 0, 10, 10, 0.10000000149011612, 0, VP_DIAGRAM_POWER);
        add_circle(1, 1.9607843160629272, 0.16388189792633057, 0.5);
        if (local) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        add_circle(2, 0.16388189792633057, 1.9607843160629272, 0.5);
        if (!local) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        assert_int_equal(plan_checked(v2(1.75, 7.4375), v2(4.875, 4.5078125)), VP_OK);
        /* and the corners where the bisector leaves are single points of the roadmap */
        for (i = 0; i < g_p.rm.n_pts; ++i) {
            vp_idx_t j;
            if (g_p.rm.kind[i] == VP_PT_FREE) {
                continue;
            }
            for (j = (vp_idx_t)(i + 1u); j < g_p.rm.n_pts; ++j) {
                assert_false(g_p.rm.kind[j] != VP_PT_FREE && g_p.rm.pt[i].x == g_p.rm.pt[j].x &&
                             g_p.rm.pt[i].y == g_p.rm.pt[j].y);
            }
        }
    }
}

/* Fuzz finding G6: on the 60 km workspace, three circles whose centres differ by one grid step and a
 * circle in the corner give two power vertices that float rounding puts centimetres apart in the
 * reverse order along their common Voronoi edge; the edge was dropped as "zero length", the two
 * vertices were no longer connected and a free straight start-goal segment got no_path. The edge is
 * now kept as the link between the two vertices. */
static void regress_reversed_vertex_edge_no_path(void **state)
{
    static const double c[5][3] = {{-29999.999161754266, -29999.99940860645, 0.08814793621728848},
                                   {-17339.894728007705, 20206.454551003517, 1.4205882352941177},
                                   {-17339.894743266494, 20206.454535744728, 1.4205882352941177},
                                   {-17339.894758525283, 20206.45452048594, 1.4205882352941177},
                                   {-30000, 24610.208285648892, 1.4205882352941177}};
    int i;
    (void)state;
    init(-30000, -30000, 30000, 30000, 0.1, 0.3, VP_DIAGRAM_POWER);
    for (i = 0; i < 5; ++i) {
        add_circle(i + 1, c[i][0], c[i][1], c[i][2]);
    }
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(plan_checked(v2(-16640, 0), v2(15000, 15000)), VP_OK);
}

/* ---- h-safe2: fuzz findings G5 and G8 (safety) -------------------------------------------------- */

/* Every live roadmap edge keeps at least the robot radius from every obstacle's true shape (the
 * roadmap stays out of every inflated circle, which holds the shape grown by the radius), by the
 * oracle's geometry. Returns the number of edges that do not. */
static int roadmap_edges_clear(void)
{
    const vp_roadmap_t *rm = &g_p.rm;
    double tol = oracle_tol(&g_p), r = (double)g_p.cfg.robot_radius;
    int bad = 0;
    vp_idx_t e, k;
    for (e = 0; e < rm->n_edges; ++e) {
        or_pt_t a, b;
        if (rm->edge[e].a == VP_NONE) {
            continue;
        }
        a = or_pt(rm->pt[rm->edge[e].a]);
        b = or_pt(rm->pt[rm->edge[e].b]);
        for (k = 0; k < g_p.n_obst; ++k) {
            double d = or_seg_shape(&g_p.obst[k], a, b);
            if (d < r - tol) {
                print_error("roadmap edge %u (%.17g,%.17g)-(%.17g,%.17g) comes %.9g from obstacle %d\n", (unsigned)e,
                            a.x, a.y, b.x, b.y, d, (int)g_p.obst[k].id);
                bad++;
            }
        }
    }
    return bad;
}

/* Fuzz finding G5 (power mode): a polygon whose circumscribed circle is 21 km across reaches into the
 * workspace beside two small circles. The Voronoi edges of the huge circle and a small one were cut
 * by the huge circle alone (in exact arithmetic both meet the radical axis in the same points), but
 * the computed edge lies ~1e-8 m off that axis and the huge circle crosses it at a grazing angle
 * (~ chord / radius), so the cut points landed 0.4-0.55 mm inside the small circles: a roadmap point,
 * and a path from it, closer than the robot radius. Edges are now cut by both circles. The same with
 * a circle of 50 m in float (13.8 mm inside before). Built at once and by local updates. */
static void regress_power_edge_cut_by_one_circle(void **state)
{
    static const double huge[] = {-29958.039215686276, -29999.56363775082, 4.179750277943084, 4.1960774313725491,
                                  -17398.216948912261, -17397.208317797813};
    static const double big[3][3] = {{-34.41815185546875, -24.926021575927734, 50},
                                     {5.3320951461791992, 4.7977895736694336, 0.5},
                                     {5.0819811820983887, 5.7130818367004395, 0.5}};
    int local, map;
    (void)state;
    for (map = 0; map < 2; ++map) {
        for (local = 0; local < 2; ++local) {
            init(0, 0, 10, 10, 0.25, 0, VP_DIAGRAM_POWER);
            if (map == 0) {
                vp_obstacle_t ob = polygon(14, huge, 3);
                add_circle(6, 3.3174019607843137, 6.2549019607843137, 0.5);
                if (local) {
                    assert_int_equal(vp_planner_build(&g_p), VP_OK);
                }
                add_circle(7, 2.3330269607843137, 6.0049019607843137, 0.5);
                assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
            } else {
                add_circle(1, big[1][0], big[1][1], big[1][2]);
                add_circle(2, big[2][0], big[2][1], big[2][2]);
                if (local) {
                    assert_int_equal(vp_planner_build(&g_p), VP_OK);
                }
                add_circle(3, big[0][0], big[0][1], big[0][2]);
            }
            if (!local) {
                assert_int_equal(vp_planner_build(&g_p), VP_OK);
            }
            assert_int_equal(roadmap_edges_clear(), 0);
            (void)plan_checked(v2(0.28222705424582284, 3.3472190432593267), v2(1.2941023882697611, 7.2548867019952512));
            (void)plan_checked(v2(3.4, 5.2), v2(1.9, 7.0));
            (void)plan_checked(v2(9, 1), v2(5.5, 5.4));
        }
    }
}

/* Fuzz finding G8 (float builds): three centres almost on one line (exact orientation 578 grid units
 * squared against products of 1e11) have their power centre 800 km away; the power centre's
 * determinant was computed from the rounded coordinates and came out 0 in float, so the vertex was
 * taken as "at infinity" and all three Voronoi edges crossed the workspace as whole lines. The top
 * boundary piece then fell in the cell of a circle hidden inside the polygon's inflated circle and was
 * not cut by the polygon's: a path along the top edge through the polygon. The determinant is now the
 * exact orientation, rounded once (vp_orient_value; now vp_power_centre, numerators exact too). */
static void regress_power_centre_rounded_orientation(void **state)
{
    static const double quad[] = {18.548171997070312, 14.179449081420898, 11.85877513885498,  15.910177230834961,
                                  10.128046035766602, 9.2207794189453125, 16.81744384765625, 7.49005126953125};
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_obstacle_t ob = polygon(3, quad, 4);
        init(0, 0, 20, 15, 0.25, 0, mode ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER);
        add_circle(1, 5.999847412109375, 7.5001144409179688, 0.94999998807907104);
        add_circle(2, 11.955748558044434, 10.500114440917969, 0.94999998807907104);
        assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        assert_int_equal(roadmap_edges_clear(), 0);
        assert_int_equal(plan_checked(v2(1.0000762939453125, 7.5001144409179688), v2(18.999923706054688, 7.5001144409179688)),
                         VP_OK);
    }
}

/* Fuzz findings G5 in float and G5b: beside a circle of 1-21 km the power centres were computed from
 * the big circle's centre (the least grid point), where both equations are differences of squares of
 * ~15 km (|b - a|^2 - (w_b - w_a), 2e8 m^2 cancelling to 4e4) rounded in float: vertices metres off,
 * roadmap edges through the small circles (13 cm with a 1 km circle, 12 m with 21 km; G5b: a path
 * through circle 8). They are now computed from the generator of least weight. Checked in both number
 * types. */
static void regress_power_centre_cancelling_squares(void **state)
{
    static const double g5b[] = {-29958.0390625, -29999.564453125, 4.179750442504883, 4.196077346801758,
                                 -17398.216796875, -17397.208984375};
    static const double big[3][3] = {{-460.0640869140625, -880.40936279296875, 1000},
                                     {3.7202033996582031, 5.6797370910644531, 0.5},
                                     {2.5624608993530273, 5.7825531959533691, 0.5}};
    vp_obstacle_t ob = polygon(14, g5b, 3);
    vp_err_t err;
    (void)state;
    /* G5b's map (tests/fuzz/findings/scenario/G5b_float_chain_collision.json): no path, as in double */
    init(0, 0, 10, 10, 0.25, 0, VP_DIAGRAM_POWER);
    add_circle(7, 2.333026885986328, 6.004901885986328, 0.5);
    add_circle(8, 1.3486520051956177, 5.754901885986328, 0.5);
    add_circle(9, 0.9114935994148254, 6.497053146362305, 0.5);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(roadmap_edges_clear(), 0);
    err = plan_checked(v2(0.2822270691394806, 3.3472189903259277), v2(1.294102430343628, 7.254886627197266));
    assert_true(err == VP_OK || err == VP_ERR_NO_PATH);
    /* a circle of 1 km reaching into the workspace beside two small ones */
    init(0, 0, 10, 10, 0.25, 0, VP_DIAGRAM_POWER);
    add_circle(1, big[0][0], big[0][1], big[0][2]);
    add_circle(2, big[1][0], big[1][1], big[1][2]);
    add_circle(3, big[2][0], big[2][1], big[2][2]);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(roadmap_edges_clear(), 0);
    (void)plan_checked(v2(9, 9), v2(9, 1));
    (void)plan_checked(v2(3, 9.5), v2(6, 3));
}

/* ---- h-safe3: fuzz findings G9-G12 ------------------------------------------------------------ */

/* Fuzz findings G11 and G10 (float): where a roadmap segment a-b meets a circle was solved with the
 * discriminant beta^2 - alpha gamma, two terms that grow with the square of the centre's distance from
 * a, cancelling to alpha (r^2 - h^2). G11 (workspace of +-30 km): the power edge of a 1.5 m circle and a
 * tiny one is a line 24 km long through both inflated circles, 0.47 m from the tiny one's centre:
 * 5e16 against 6e8, the discriminant came out <= 0, the edge was not cut and ran through the circle
 * (0.47 m from it with a robot radius of 1 m). It is now alpha r^2 - cross^2, with nothing that large
 * to cancel. Built at once and by local updates. */
static void regress_cut_discriminant_cancelling_squares(void **state)
{
    static const double c[4][3] = {{4992, -6656, 0.5},
                                   {-29915.76953125, -19411.765625, 2647.059814453125},
                                   {16857.404296875, 0.45777064561843872, 1.4972877502441406},
                                   {16858.310546875, 3.2077004909515381, 0.00010000100155593827}};
    int local, i;
    (void)state;
    for (local = 0; local < 2; ++local) {
        init(-30000, -30000, 30000, 30000, 1, 0.15000000596046448, VP_DIAGRAM_POWER);
        for (i = 0; i < 4; ++i) {
            if (local && i == 3) {
                assert_int_equal(vp_planner_build(&g_p), VP_OK);
            }
            add_circle(i == 3 ? INT32_MAX : i, c[i][0], c[i][1], c[i][2]);
        }
        if (!local) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        assert_int_equal(roadmap_edges_clear(), 0);
        assert_int_equal(plan_checked(v2(8588.2353515625, 0), v2(29966.666015625, 29900)), VP_OK);
    }
    /* G10 (voronoi mode, float, robot radius 1 mm): the left side of the shrunk workspace, 15 m long,
     * cut by a circle of 1.2 cm 5.5 m from its end: beta^2 and alpha gamma of 6.7e3 for a difference
     * of 0.026, 4 % of it lost in float; the cut point fell 0.5 mm inside the circle and the start's
     * join to it came within 0.5 mm of the obstacle. Both modes. */
    for (local = 0; local < 4; ++local) {
        init(0, 0, 20, 15, 0.0010000000474974513, 0, local & 2 ? VP_DIAGRAM_POWER : VP_DIAGRAM_VORONOI);
        add_circle(1, 29957.291015625, -29999.572265625, 9.5467430583084933e-07);
        add_circle(2, 29999.87109375, -29999.92578125, 0.0010000000474974513);
        if (local & 1) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        add_circle(INT32_MAX, 0.0057984283193945885, 5.4575419425964355, 0.010765774175524712);
        if (!(local & 1)) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        assert_int_equal(roadmap_edges_clear(), 0);
        assert_int_equal(plan_checked(v2(0.39154648780822754, 6.4117646217346191), v2(2.5, 1.875)), VP_OK);
    }
}

/* Fuzz finding G12 (power mode, float): six equal circles a grid step apart on a diagonal and a circle
 * 16 m away. The power centres of the triangles (far circle, two neighbours) cancel in float (products
 * of 5e3 for numerators of 2e-3) and land up to 0.5 m off, two of them at one place; the Voronoi edge
 * between those two had length 0, and emit_segment dropped every segment of length 0, so the two
 * vertex points were not linked (the G6 link of reversed vertices went through it) and the map fell
 * apart: no_path beside a free straight segment. Ends at one place are now linked by an edge of
 * length 0 unless a circle covers them. Built at once and by local updates. */
static void regress_coinciding_vertices_unlinked_no_path(void **state)
{
    static const double c[12][3] = {
        {4, 0.11787594109773636, 2.5010380744934082},
        {0.077515833079814911, 13.70588207244873, 1.4205882549285889},
        {0, 0, 0.0010000000474974513},
        {2.000152587890625, 0, 1.9992525577545166},
        {0.27034518122673035, -1.2851251363754272, 1.7893364429473877},
        {0.077500574290752411, 13.705866813659668, 0.061192493885755539},
        {18.203708648681641, 2.4557106494903564, 1.4205882549285889},
        {18.203693389892578, 2.4556953907012939, 1.4205882549285889},
        {18.203678131103516, 2.4556801319122314, 1.4205882549285889},
        {18.203662872314453, 2.4556648731231689, 1.4205882549285889},
        {18.203647613525391, 2.4556496143341064, 1.4205882549285889},
        {18.203632354736328, 2.4556343555450439, 1.4205882549285889}};
    int local, i;
    (void)state;
    for (local = 0; local < 2; ++local) {
        init(0, 0, 20, 15, 0.25, 0.15000000596046448, VP_DIAGRAM_POWER);
        for (i = 0; i < 12; ++i) {
            if (local && i == 6) {
                assert_int_equal(vp_planner_build(&g_p), VP_OK);
            }
            add_circle(i + 1, c[i][0], c[i][1], c[i][2]);
        }
        if (!local) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        assert_int_equal(roadmap_edges_clear(), 0);
        assert_int_equal(plan_checked(v2(10.000152587890625, 0.30006867647171021), v2(10.000152587890625, 14.699931144714355)),
                         VP_OK);
        assert_int_equal(plan_checked(v2(10, 8), v2(12, 8)), VP_OK);
    }
}

/* Fuzz finding G9 (power mode, both number types): five equal circles on one circle about the workspace
 * centre make a Voronoi vertex of degree 5 at (10, 7.5). The roadmap holds it as the points of its three
 * triangles, linked by edges of length 0 along the triangulation's two diagonals; a local update and a
 * fresh build choose different diagonals, and the roadmap path listed every point it passed: one
 * point more after the updates than in a fresh build, at the same length. Steps of length 0 are now
 * left out of the path. Both plans, roadmap and shortcut, with no point repeated. */
static void regress_cocircular_vertex_path_points(void **state)
{
    static const double c[8][3] = {{-0x1p-17, -0x1p-17, 0x1p-1},
                                   {0x1.f815ebafc8aa5p-2, 0x1.47974302ae5edp-3, 0x1.c009c009c009cp-5},
                                   {0x1.f8162bafc8aa5p-2, 0x1.47974302ae5edp-3, 0x1.000300030003p-3},
                                   {2.125, 9.5, 0x1.000300030003p-3},
                                   {17.5, 10.625, 0x1.000300030003p-3},
                                   {3, 11.625, 0x1.000300030003p-3},
                                   {16.5, 12.375, 0x1.000300030003p-3},
                                   {5.125, 14, 0x1.000300030003p-3}};
    static vp_path_t paths[2][2];
    vp_vec2_t s = v2(0x1.3601360136013p+1, 0x1.d14cd14cd14cdp+0), g = v2(19.75, 0x1.7e817e817e818p+3);
    int local, i, sc;
    (void)state;
    for (local = 0; local < 2; ++local) {
        init(0, 0, 20, 15, 0.25, 0x1.0c6f7a0b5ed8dp-20, VP_DIAGRAM_POWER);
        for (i = 0; i < 8; ++i) {
            add_circle(i + 1, c[i][0], c[i][1], c[i][2]);
            if (i == 0 && local) {
                assert_int_equal(vp_planner_build(&g_p), VP_OK);
            }
        }
        if (!local) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        assert_int_equal(plan_checked(s, g), VP_OK);
        for (sc = 0; sc < 2; ++sc) {
            vp_plan_opts_t opts;
            vp_idx_t k;
            vp_plan_opts_default(&opts);
            opts.path = VP_PATH_SHORTCUT;
            opts.shortcut = sc == 1;
            assert_int_equal(vp_planner_plan(&g_p, s, g, &opts, &paths[local][sc]), VP_OK);
            for (k = 1; k < paths[local][sc].n; ++k) {
                assert_false(paths[local][sc].pts[k].x == paths[local][sc].pts[k - 1u].x &&
                             paths[local][sc].pts[k].y == paths[local][sc].pts[k - 1u].y);
            }
        }
    }
    for (sc = 0; sc < 2; ++sc) {
        assert_int_equal(paths[0][sc].n, paths[1][sc].n);
        assert_true(paths[0][sc].length == paths[1][sc].length);
        assert_memory_equal(paths[0][sc].pts, paths[1][sc].pts, sizeof(vp_vec2_t) * paths[0][sc].n);
    }
}

/* ---- h-safe4: fuzz finding G15 ------------------------------------------------------------------ */

/* Fuzz finding G15 (power mode, float, workspace of +-30 km): eight equal circles a grid step (2^-16 m)
 * apart on a vertical line at x = 24,610 and an equal circle at (-29,900, -29,970). The power centre of
 * a triangle (far circle, two neighbours) was solved in floating point from the far circle (the least
 * grid point among equal weights): its numerators are differences of products of 1e14 for a value of
 * 3e4, 0 in float, so each such vertex came out at the far circle's centre, 19 km from the true one at
 * x = -10,884, and inside that circle: their edges were cut away and the map fell apart, no_path beside
 * a free straight segment. The numerators are now exact integers (vp_power_centre), rounded once.
 * Built at once and by local updates; both number types. */
static void regress_power_centre_cancelling_numerators(void **state)
{
    static const double c[13][3] = {{24610.208984375, 0, 1.4205882549285889},
                                    {24610.208984375, -1.52587890625e-05, 1.4205882549285889},
                                    {24610.208984375, -3.0517578125e-05, 1.4205882549285889},
                                    {24610.208984375, -4.57763671875e-05, 1.4205882549285889},
                                    {24610.208984375, -6.103515625e-05, 1.4205882549285889},
                                    {24610.208984375, -7.62939453125e-05, 1.4205882549285889},
                                    {24610.208984375, -9.1552734375e-05, 1.4205882549285889},
                                    {24610.208984375, -0.0001068115234375, 1.4205882549285889},
                                    {-29900.1640625, -29970.7109375, 1.4205882549285889},
                                    {29999.771484375, 24823.529296875, 1.4205882549285889},
                                    {29999.771484375, 24823.529296875, 0.0010000000474974513},
                                    {29999.7734375, 24823.529296875, 0.0010000000474974513},
                                    {29487.7734375, 22807.529296875, 0.3125}};
    int local, i;
    (void)state;
    for (local = 0; local < 2; ++local) {
        init(-30000, -30000, 30000, 30000, 0.25, 0, VP_DIAGRAM_POWER);
        for (i = 0; i < 13; ++i) {
            if (local && i == 8) {
                assert_int_equal(vp_planner_build(&g_p), VP_OK);
            }
            add_circle(i + 1, c[i][0], c[i][1], c[i][2]);
        }
        if (!local) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
        assert_int_equal(roadmap_edges_clear(), 0);
        assert_int_equal(plan_checked(v2(-512, -2016), v2(4032, 1024)), VP_OK);
        assert_int_equal(plan_checked(v2(-20000, 100), v2(-20000, -100)), VP_OK);
    }
}

/* ---- h-local4: a locally updated map plans exactly like a fresh build ------------------------------ */

static vp_planner_t g_ref;
static vp_path_t g_path_ref;

/* One step of an update scenario: 'c' add circle id at (x, y) radius r, 'r' remove id, 'b' build. */
typedef struct {
    char op;
    int32_t id;
    double x, y, r;
} step_t;

/* Run the steps on g_p (init'ed; adds and removals on a built map are updates: local, or the roadmap
 * built again from the updated triangulation), then build the
 * obstacles it ends with afresh (in its order) in g_ref and plan s -> g on both: bit for bit. */
static void assert_local_as_fresh(const step_t *st, int n, vp_vec2_t s, vp_vec2_t g, vp_path_kind_t kind,
                                  bool shortcut)
{
    vp_plan_opts_t opts;
    vp_err_t e1, e2;
    vp_idx_t i;
    int k;
    for (k = 0; k < n; ++k) {
        if (st[k].op == 'c') {
            add_circle(st[k].id, st[k].x, st[k].y, st[k].r);
        } else if (st[k].op == 'r') {
            assert_int_equal(vp_planner_remove_obstacle(&g_p, st[k].id), VP_OK);
        } else {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
        }
    }
    assert_true(g_p.built && g_p.updates_local + g_p.updates_rebuilt > 0u); /* updated, not built afresh */
    assert_int_equal(vp_planner_init(&g_ref, &g_p.cfg), VP_OK);
    for (i = 0; i < g_p.n_obst; ++i) {
        assert_int_equal(vp_planner_add_obstacle(&g_ref, &g_p.obst[i]), VP_OK);
    }
    assert_int_equal(vp_planner_build(&g_ref), VP_OK);
    vp_plan_opts_default(&opts);
    opts.path = kind;
    opts.shortcut = shortcut;
    e1 = vp_planner_plan(&g_p, s, g, &opts, &g_path);
    e2 = vp_planner_plan(&g_ref, s, g, &opts, &g_path_ref);
    assert_int_equal(e1, VP_OK);
    assert_int_equal(e2, VP_OK);
    assert_int_equal(g_path.n, g_path_ref.n);
    assert_true(g_path.length == g_path_ref.length);
    assert_memory_equal(g_path.pts, g_path_ref.pts, sizeof(vp_vec2_t) * g_path.n);
    assert_int_equal(plan_checked(s, g), VP_OK);
}

/* Fuzz e20285b4 (power mode, float, 20 x 10 m workspace at (-30,000, 29,990), roadmap path): six small
 * circles 60 km away, a grid step to 0.4 m apart, and one added at the workspace corner. The cell that
 * holds a point (vp_roadmap_cell: the start's join, a boundary gap without crossings) was found by a
 * greedy descent on float powers from the triangulation's hint; 60 km away the powers of neighbours a
 * few mm apart tie in float (ulp 256 m^2), so the descent stopped at a cluster circle, not at the
 * corner circle that holds the whole workspace, and where it stopped depended on the hint: after the
 * update the boundary belonged to the corner circle, in a fresh build to a cluster circle, and the
 * paths were 34.8 and 51.8 m long. The descent now compares powers exactly on the grid
 * (vp_power_cmp), ties by grid point, and so ends at the same generator from every start. (Fails
 * without the fix in float; double resolves these powers.) */
static void regress_cell_descent_float_ties(void **state)
{
    static const step_t st[] = {{'c', 2, -0x1.d4ba2ap+14, -0x1.d4b784p+14, 0x1.89715ap-3},
                                {'c', 3, -0x1.d4b9d2p+14, -0x1.d4b6aap+14, 0x1.283d4p-5},
                                {'c', 4, -0x1.d4b9c2p+14, -0x1.d4b682p+14, 0x1.be19fap-8},
                                {'c', 5, -0x1.d4b9bep+14, -0x1.d4b67ap+14, 0x1.4fe36p-10},
                                {'c', 6, -0x1.d4b9bep+14, -0x1.d4b678p+14, 0x1.f9cedep-13},
                                {'c', 7, -0x1.d4b9bep+14, -0x1.d4b678p+14, 0x1.49499ep-13},
                                {'b', 0, 0, 0, 0},
                                {'c', 8, -0x1.d4be6ep+14, 0x1.d498p+14, 0x1.0624dep-10}};
    (void)state;
    init(-30000, 29990, -29980, 30000, 0x1.47ae14p-7, 0x1.0c6f7ap-20, VP_DIAGRAM_POWER);
    assert_local_as_fresh(st, 8, v2(-0x1.d4b8p+14, 0x1.d4a808p+14), v2(-0x1.d499p+14, 0x1.d4a81p+14), VP_PATH_ROADMAP,
                          true);
}

/* Fuzz G24 (power mode, float, +-30 km, the roadmap path): two circles 4e-5 m apart near (3.20, 0.46),
 * the smaller one's cell a half-plane beyond 19.9 km, after the removal of a third circle. A boundary
 * gap after a crossing belongs to the crossing generator of least power at the gap's midpoint; in float
 * the two powers 30 km away (1.8e9 m^2, differing by 4) tied, and the tie went to the lower slot: the
 * removal had left the circles in slots 1 and 2, a fresh build put them in 0 and 1 in the other order,
 * so the whole boundary belonged to one circle after the update (two generators left: the roadmap is
 * built again from the triangulation, in its slots) and to the other in a fresh build,
 * and the start's join found no boundary piece of its cell in the fresh build (a border point 0.018 m
 * apart). The comparison is now exact on the grid, ties by grid point. (Fails without the fix in
 * float.) */
static void regress_border_cell_tie_by_slot(void **state)
{
    static const step_t st[] = {{'c', INT32_MIN, -0x1.a5df16p+14, -0x1.3e6df8p+14, 0x1.bd4f8cp+13},
                                {'c', 2, 0x1.9a299ap+1, 0x1.d4c1d4p-2, 0x1.40014p-1},
                                {'c', 3, 0x1.9a2a1ap+1, 0x1.d4c5d4p-2, 0x1.1f824p-1},
                                {'b', 0, 0, 0, 0},
                                {'r', INT32_MIN, 0, 0, 0}};
    (void)state;
    init(-30000, -30000, 30000, 30000, 0.25, 0, VP_DIAGRAM_POWER);
    assert_local_as_fresh(st, 5, v2(-0x1.c520eap+14, 0), v2(-0x1.c60b4cp+14, 0), VP_PATH_SHORTCUT, false);
}

/* Fuzz a7e096b6 (power mode, float, +-30 km, shortcut path): three equal circles a grid step apart on
 * a vertical line at x = 24,612; their two Voronoi edges (horizontal, 1.5e-5 m apart) and a third leave
 * the workspace at x = 29,999.75 at one float perimeter position (its ulp there is 8 mm), so their
 * border entries share one path point; that point took the coordinates of the entry that asked for it
 * first, which depends on the order the edges are made in: y = -3.8e-5 after an update, -2.3e-5 in a
 * fresh build. The shared point now lies at the group's first entry in an order by position along the
 * side (not by slot), and moves when that entry changes. (Fails without the fix in float.) */
static void regress_border_group_point_creation_order(void **state)
{
    static const step_t st[] = {{'c', 2, 0x1.8088d6p+14, -0x1p-16, 0x1.6babacp+0},
                                {'c', 3, 0x1.8088d6p+14, -0x1p-15, 0x1.6babacp+0},
                                {'c', 4, 0x1.8088d6p+14, -0x1.8p-15, 0x1.6babacp+0},
                                {'c', 6, -0x1.d3d96ap+14, -0x1.d3d96ap+14, 0x1.6babacp+0},
                                {'c', 7, -0x1.d3d96ap+14, -0x1.d3d96ap+14, 0x1.00044cp-16},
                                {'c', 8, 0x1.e8f878p+13, 0x1.e8f878p+13, 0x1.00044cp-16},
                                {'b', 0, 0, 0, 0},
                                {'c', 17, 0x1.d4c1d4p-2, 0x1.d4c1d4p-2, 0x1.8c24ccp+0}};
    (void)state;
    init(-30000, -30000, 30000, 30000, 0.25, 0, VP_DIAGRAM_POWER);
    assert_local_as_fresh(st, 8, v2(0x1.cp+11, -0x1.08p+11), v2(0x1.808e9p+14, -0x1.b94f38p-1), VP_PATH_SHORTCUT,
                          true);
}

/* A power vertex of (10,7), (10,9) and (26,3) fell exactly on the shrunk workspace's right side
 * (x = 18.75, y = 8: robot radius 1.25 in a 20 x 10 m workspace); the edge between (10,9) and (26,3)
 * leaves from it, clipped to one point, and was dropped without its border crossing. The top side then
 * took its cell from the crossing before (the cell of (10,1)), so the circle of (10,9) did not cut it,
 * and the path ran along it 0.25 m from that circle's centre (found by the scenario fuzzer, h-local4).
 * The column of circles at x = 10 closes the workspace: no path. Also in every diagram where an edge
 * leaves at its vertex on a side: each planned path is checked by the oracle. */
static void regress_vertex_on_border_crossing(void **state)
{
    vp_plan_opts_t opts;
    char msg[256];
    int k;
    (void)state;
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTCUT;
    init(0, 0, 20, 10, 1.25, 0.15, VP_DIAGRAM_POWER);
    add_circle(1, 10, 1, 1);
    add_circle(2, 26, 3, 1);
    add_circle(3, 10, 7, 1);
    add_circle(4, 10, 9, 1);
    add_circle(101, 10, 5, 0.8);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(vp_planner_plan(&g_p, v2(2, 5), v2(18, 5), &opts, &g_path), VP_ERR_NO_PATH);
    /* the same with the column moved down by one at a time: the vertex leaves the side; every path the
     * planner gives must keep clear of the circles */
    for (k = 0; k < 4; ++k) {
        init(0, 0, 20, 10, 1.25, 0.15, VP_DIAGRAM_POWER);
        add_circle(1, 10, 1 - 0.25 * k, 1);
        add_circle(2, 26, 3 - 0.25 * k, 1);
        add_circle(3, 10, 7 - 0.25 * k, 1);
        add_circle(4, 10, 9 - 0.25 * k, 1);
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        if (vp_planner_plan(&g_p, v2(2, 5), v2(18, 5), &opts, &g_path) == VP_OK) {
            if (oracle_check_path(&g_p, &g_path, v2(2, 5), v2(18, 5), msg, sizeof(msg)) != 0) {
                fail_msg("k = %d: %s", k, msg);
            }
        }
    }
}

/* Fuzz G9's variant (power mode, both number types, the configuration of h-safe4's ee84df8): four
 * equal 1 cm circles exactly on one circle whose centre lies a third of a grid step off the grid make a
 * Voronoi vertex of degree 4, held as the points of its two triangles; which two depends on the order of
 * the updates. Each triangle's vertex was solved from its own generators and rounded its own way, an
 * ulp apart, so the updated map had other coordinates there than a fresh build (and a point more on the
 * path: two vertex points an ulp apart). The centre is now its exact value rounded once
 * (vp_power_centre): a floating-point quotient corrected by its exact remainder, exact midpoint
 * comparisons only near a tie. (Fails without the fix in both number types.) */
static void regress_cocircular_vertex_rounded_per_triangle(void **state)
{
    static const step_t st[] = {{'c', 100, 3, 3, 0.3},
                                {'c', 101, 17, 12, 0.3},
                                {'c', 102, 3, 12, 0.2},
                                {'c', 1, 5.7217864990234375, 6.9980010986328125, 0.01},
                                {'c', 3, 4.8262481689453125, 2.5203094482421875, 0.01},
                                {'c', 2, 8.408401489257812, 4.3113861083984375, 0.01},
                                {'b', 0, 0, 0, 0},
                                {'c', 4, 3.9307098388671875, 3.4158477783203125, 0.01}};
    (void)state;
    init(0, 0, 20, 15, 0.25, 0, VP_DIAGRAM_POWER);
    assert_local_as_fresh(st, 8, v2(6.320294189453125, 4.659893798828125), v2(5.720294189453125, 4.559893798828125),
                          VP_PATH_SHORTCUT, false);
}

/* Every path found from s to g in each path kind keeps clear of every shape (oracle). */
static void plan_all_kinds_checked(vp_vec2_t s, vp_vec2_t g)
{
    vp_plan_opts_t opts;
    char msg[256];
    int kind;
    (void)plan_checked(s, g);
    for (kind = 0; kind < 3; ++kind) {
        vp_plan_opts_default(&opts);
        opts.path = (vp_path_kind_t)kind;
        opts.max_dev = (vp_real)1e-4;
        if (vp_planner_plan(&g_p, s, g, &opts, &g_path) == VP_OK &&
            oracle_check_path(&g_p, &g_path, s, g, msg, sizeof(msg)) != 0) {
            fail_msg("path kind %d: %s", kind, msg);
        }
    }
}

/* Fuzz finding G41 (power mode, float): a 1 m workspace, robot radius 1 mm, beside a 42 km sliver and
 * a 29 km circle (generators of radius 21 and 29 km), a 0.5 m circle and a 1 mm one. The foot point of
 * each power bisector was computed from the lesser generator in grid order as ga + s (gb - ga): from
 * the generator 21 km away, s = 1 - 2e-5 and its weight of 4.5e8 m^2 (float resolution 32 m^2)
 * cancel, and the bisector of the 21 km circle and the 1 mm one crossed the bottom side 1 mm off,
 * after the crossing of the 1 mm circle and the 0.5 m one instead of before it. The boundary gap after
 * the two then took the 1 mm circle's cell and was not cut by the 0.5 m circle: the roadmap (and the
 * fallback path of the shortest search, which rightly finds none) ran up the right wall x = 0.999
 * through it. The foot point is now taken from the workspace centre with the exact power difference
 * there (vp_power_diff). Every roadmap edge and every path must keep clear of every shape. */
static void regress_bisector_foot_cancelling(void **state)
{
    static const double sliver[] = {-29938.447265625, -29999.630859375, 0.375, 0, -29464.734375, -29524.900390625};
    vp_obstacle_t ob = polygon(2, sliver, 3);
    (void)state;
    init(0, 0, 1, 1, 0.0010000000474974513, 0, VP_DIAGRAM_POWER);
    add_circle(1, 0.50012969970703125, 0.64454108476638794, 0.5);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    add_circle(3, -29938.447265625, -29999.630859375, 29294.576171875);
    add_circle(4, 0.41568627953529358, 0.41568627953529358, 9.9999999747524271e-07);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(roadmap_edges_clear(), 0);
    plan_all_kinds_checked(v2(0.050003815442323685, 0.050003815442323685), v2(0.94999617338180542, 0.94999617338180542));
}

/* Fuzz finding G40 (power mode, float): the same 1 m workspace beside two 30-42 km triangles (generators
 * of radius 21 km centred 15 km away) and two circles of 0.5 and 0.1 m. Where a roadmap segment meets
 * a circle was solved from a - c in floating point, which is rounded to the ulp of the centre's
 * coordinate (1 mm in float 15 km away): the 21 km circle's cut of the top side came 0.8 mm short, and
 * the piece left, in that circle's cell, lay inside the 0.5 m circle (the start's join then reached it).
 * a - c and the power at a are now taken on the grid, the power exactly (disc_interval). */
static void regress_huge_circle_cut_on_grid(void **state)
{
    static const double tri4[] = {-29999.759765625, -29922.732421875, 0.75390625, 0.5, -24255.52734375, -24193.353515625};
    static const double tri5[] = {29999.767578125,    -29999.951171875, 0.296875, 0.65234375,
                                  1472.3421630859375, -1528.449462890625};
    vp_obstacle_t ob;
    (void)state;
    init(0, 0, 1, 1, 0.0010000000474974513, 0, VP_DIAGRAM_POWER);
    add_circle(1, 0.50012969970703125, 0.64454108476638794, 0.5);
    add_circle(3, 0.64705884456634521, 0.64705884456634521, 0.10570675879716873);
    ob = polygon(4, tri4, 3);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    ob = polygon(5, tri5, 3);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(roadmap_edges_clear(), 0);
    plan_all_kinds_checked(v2(0.050003815442323685, 0.050003815442323685), v2(0.94999617338180542, 0.94999617338180542));
}

/* unit.power_only.float with VP_TEST_SEED=18538208047033 (and the full library, float): the goal lies in
 * the margin of a box's inflated circumscribed circle, which with two other circles and the workspace's
 * bottom side closes a pocket (a gap of 1.8 cm between two of the circles). Both joins of the goal (the
 * radial one from the circle's centre and the nearest free one) end in the pocket, whose roadmap does
 * not reach the start's: no_path, while the straight segment from start to goal keeps the clearance
 * rule (it leaves the margin under the box, 0.47 m from it). When the roadmap holds no path, that
 * segment, if it keeps the rule, is the path. */
static void margin_goal_pocket(void **state)
{
    static const double circles[][4] = {
        {21, 10.4776878, 4.24229527, 0.365487576}, {2, 16.6222897, 5.76903009, 0.730651319},
        {25, 13.174221, 9.41383266, 0.571506202},  {5, 0.580150187, 4.9898386, 0.283540726},
        {6, 1.4100157, 5.12301636, 0.896436393},   {7, 0.633862138, 0.122506708, 0.709081948},
        {8, 3.38791585, 2.68533421, 0.193030477},  {9, 16.0168877, 13.1612854, 0.133460701},
        {11, 16.0234795, 11.9225311, 0.518451869}, {13, 14.1209908, 9.72532654, 0.19088082},
        {14, 13.8566628, 6.43619776, 0.7829898},   {17, 19.7389088, 5.41077995, 0.373630017},
        {18, 19.4676285, 0.777213097, 0.129761323}, {20, 2.91192842, 5.58779812, 0.74155724},
        {22, 12.7200632, 3.03341866, 0.124980018}, {23, 4.03674126, 13.4467468, 0.289629996},
        {24, 5.62403488, 9.43351078, 0.362752378}, {26, 7.28223276, 2.24106741, 0.275891155},
        {28, 17.1189671, 4.85147619, 0.316195369}, {29, 2.8545723, 3.05949616, 0.218475491},
        {30, 3.05577898, 6.32624292, 0.649839461}};
    static const double boxes[][5] = {
        {3, 11.927021, 7.91672277, 13.3238935, 9.22994423},  {10, 2.4594686, 7.91385937, 3.54846191, 8.89812183},
        {12, 17.8785305, 0.578642547, 18.4263477, 2.24465227}, {15, 1.93598402, 0.825602114, 3.24968863, 1.33534145},
        {16, 17.583107, 9.39645958, 18.8285961, 10.8702164},  {19, 15.5525913, 3.04400492, 15.8961086, 3.31899309},
        {27, 12.8918495, 13.2036648, 13.1423597, 14.021224},  {31, 1.41563785, 1.3199563, 2.33836174, 1.92992306},
        {32, 2.4180088, 8.12384033, 2.82709503, 8.73612213}};
    vp_vec2_t s = v2(13.5159178, 1.11939573), g = v2(2.0734911, 0.308518797);
    vp_plan_opts_t opts;
    char msg[256];
    size_t i;
    int blocked = *(const int *)*state;
    init(0, 0, 20, 15, 0.2, 0.173935428, VP_DIAGRAM_POWER);
    if (blocked) {
        add_circle(99, 10.0, 0.871, 0.1); /* on the straight segment: the way out must bend */
    }
    for (i = 0; i < sizeof circles / sizeof circles[0]; ++i) {
        add_circle((int32_t)circles[i][0], circles[i][1], circles[i][2], circles[i][3]);
    }
    for (i = 0; i < sizeof boxes / sizeof boxes[0]; ++i) {
        vp_obstacle_t ob = box_ob((int32_t)boxes[i][0], boxes[i][1], boxes[i][2], boxes[i][3], boxes[i][4]);
        assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    }
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    assert_int_equal(plan_checked(s, g), VP_OK);
    assert_int_equal(plan_checked(g, s), VP_OK);
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTEST;
    assert_int_equal(vp_planner_plan(&g_p, s, g, &opts, &g_path), VP_OK);
    if (oracle_check_path(&g_p, &g_path, s, g, msg, sizeof(msg)) != 0) {
        print_error("(shortest) %s\n", msg);
        fail();
    }
}

static void regress_margin_goal_pocket_straight_free(void **state)
{
    static const int blocked = 0;
    *state = (void *)&blocked;
    margin_goal_pocket(state);
}

/* The same map with a small circle on the straight segment: the goal's way out of the pocket's margin
 * leaves under the box and then bends round that circle. The joins into the part of the roadmap the
 * search reached from the start (join_free with reached) find it. */
static void regress_margin_goal_pocket_joins(void **state)
{
    static const int blocked = 1;
    *state = (void *)&blocked;
    margin_goal_pocket(state);
}

/* The roadmap points at place q (exactly) are all in one connected part of the roadmap. */
static int points_at_linked(vp_vec2_t q)
{
    static vp_idx_t comp[VP_MAX_POINTS], stack[VP_MAX_POINTS];
    const vp_roadmap_t *rm = &g_p.rm;
    vp_idx_t i, first = VP_NONE;
    for (i = 0; i < rm->n_pts; ++i) {
        comp[i] = VP_NONE;
    }
    for (i = 0; i < rm->n_pts; ++i) {
        vp_idx_t top = 0;
        if (rm->kind[i] == VP_PT_FREE || comp[i] != VP_NONE) {
            continue;
        }
        comp[i] = i;
        stack[top++] = i;
        while (top > 0) {
            vp_idx_t x = stack[--top], e;
            for (e = 0; e < rm->n_edges; ++e) {
                vp_idx_t y;
                if (rm->edge[e].a == VP_NONE || (rm->edge[e].a != x && rm->edge[e].b != x)) {
                    continue;
                }
                y = rm->edge[e].a == x ? rm->edge[e].b : rm->edge[e].a;
                if (comp[y] == VP_NONE) {
                    comp[y] = i;
                    stack[top++] = y;
                }
            }
        }
    }
    for (i = 0; i < rm->n_pts; ++i) {
        if (rm->kind[i] == VP_PT_FREE || rm->pt[i].x != q.x || rm->pt[i].y != q.y) {
            continue;
        }
        if (first == VP_NONE) {
            first = i;
        } else if (comp[i] != comp[first]) {
            return 0;
        }
    }
    return 1;
}

/* Found by api_f (session 5) on a build that took every bisector from the exact power difference: a
 * power vertex exactly on a side of the shrunk workspace, and a Voronoi edge leaving it outward, which
 * meets the workspace in that point only; whether its clipped end falls before or after the vertex is
 * rounding. After, the edge had a piece of length 0 from the vertex to its border crossing; before,
 * only the crossing was recorded (regress_vertex_on_border_crossing), and the crossing's border point
 * and the vertex point, at one place, were not linked: the map fell apart there (a false no_path on an
 * ordinary 20 x 15 m map). The two are now linked. Here: three equal circles 65 s from a point of the
 * bottom side (Pythagorean offsets, exact), their power vertex; every roadmap point there must be in
 * one part of the roadmap. */
static void regress_vertex_on_border_link(void **state)
{
    /* (a, h): two circles at (x0 -+ a, lo + h); (u, w): the third at (x0 + u, lo + w); all 65 s from
     * (x0, lo), its Voronoi vertex, exactly */
    static const int pair[3][2] = {{16, 63}, {25, 60}, {33, 56}};
    static const int third[8][2] = {{-39, 52}, {-52, 39}, {-56, 33}, {-60, 25}, {39, 52}, {52, 39}, {56, 33}, {60, 25}};
    int k, bad = 0, n = 0;
    (void)state;
    for (k = 0; k < 3 * 8 * 12; ++k) {
        const int *pr = pair[k % 3], *th = third[(k / 3) % 8];
        double sc = 0.0078125 * (double)(1 + (k / 24) % 3), x0 = 3.0 + 0.515625 * (double)(k / 72), lo = 0.25;
        init(0, 0, 12, 10, 0.25, 0, VP_DIAGRAM_POWER);
        add_circle(1, x0 - pr[0] * sc, lo + pr[1] * sc, 0.25 * sc);
        add_circle(2, x0 + pr[0] * sc, lo + pr[1] * sc, 0.25 * sc);
        add_circle(3, x0 + th[0] * sc, lo + th[1] * sc, 0.25 * sc);
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        n++;
        if (!points_at_linked(v2(x0, lo))) {
            print_error("(a, h) = (%d, %d), third (%d, %d), scale %g, x0 %g: the points at the vertex are not linked\n",
                        pr[0], pr[1], th[0], th[1], sc, x0);
            bad++;
        }
    }
    assert_int_equal(n, 288);
    assert_int_equal(bad, 0);
}

/* Plan s -> g with opts on g_p (updated) and on a fresh build of its obstacles in g_ref: the same
 * generators (count, circles) and the same answer, bit for bit. */
static void assert_fresh_equal(vp_vec2_t s, vp_vec2_t g, const vp_plan_opts_t *opts)
{
    vp_err_t e1, e2;
    vp_idx_t i;
    assert_int_equal(vp_planner_init(&g_ref, &g_p.cfg), VP_OK);
    for (i = 0; i < g_p.n_obst; ++i) {
        assert_int_equal(vp_planner_add_obstacle(&g_ref, &g_p.obst[i]), VP_OK);
    }
    assert_int_equal(vp_planner_build(&g_ref), VP_OK);
    assert_int_equal(g_p.tri.n_active, g_ref.tri.n_active);
    e1 = vp_planner_plan(&g_p, s, g, opts, &g_path);
    e2 = vp_planner_plan(&g_ref, s, g, opts, &g_path_ref);
    assert_int_equal(e1, e2);
    if (e1 == VP_OK) {
        assert_int_equal(g_path.n, g_path_ref.n);
        assert_true(g_path.length == g_path_ref.length);
        assert_memory_equal(g_path.pts, g_path_ref.pts, sizeof(vp_vec2_t) * g_path.n);
    }
}

/* Fuzz G51 (voronoi mode, float, 20 x 15 m, shortest path with clearance 0.1 m): a circle of 2.09 m at
 * (3.5, 12.375), built, then a 30 km triangle added (its inflated circle 21,197.6 m round, centre
 * 21,200.614 m from the circle's). The merge rule (vp_merge_circles) joins two circles when |c1 - c2|
 * <= (r1 + r2) + 2 (radius + safety), from the circles as given: 21200.6152 in float, so a fresh build
 * merges them into one circle. The local update's search for generators its merged circle overlaps
 * (absorb_overlaps) tested another sum, (r1 + radius + safety) + the generator's grid circle's radius
 * (its inflated radius rounded up and grown by the snapping distance): 21200.6133, not touching; the
 * updated map kept two circles and planned 14.64 m round the small one where the fresh build goes
 * straight (5.13 m). (The grid radius is a grid step or so above the true one, so elsewhere that test
 * took in more than the rule, which the update's merge then undid: harmless.) The search now applies
 * the merge rule itself to each generator's merged circle as the merge made it (kept per generator in
 * voronoi mode). The test fails without the fix in float. */
static void regress_voronoi_absorb_merge_rule(void **state)
{
    static const double tri[] = {30000, -29950, 12, 15.375, 834.59002685546875, -807.8143310546875};
    vp_plan_opts_t opts;
    vp_obstacle_t ob;
    int k;
    (void)state;
    init(0, 0, 20, 15, 0.10000000149011612, 0.80091553926467896, VP_DIAGRAM_VORONOI);
    add_circle(2, 3.5, 12.375, 2.0912570953369141);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    ob = polygon(3, tri, 3);
    assert_int_equal(vp_planner_add_obstacle(&g_p, &ob), VP_OK);
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTEST;
    opts.clearance = (vp_real)0.10000000149011612;
    opts.search = VP_SEARCH_CLASSICAL;
    assert_fresh_equal(v2(15, 7.5), v2(9.8670940399169922, 7.5), &opts);
    /* two circles of 1 m, inflated by 0.5 m, 3 + 2^-16 m apart (both centres on the grid): not merged,
     * whichever is added to the built map of the other; 3 m apart (touching): merged */
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTCUT;
    for (k = 0; k < 4; ++k) {
        double gap = k < 2 ? 0x1p-16 : 0.0; /* and exactly touching: merged */
        init(0, 0, 10, 10, 0.25, 0.25, VP_DIAGRAM_VORONOI);
        add_circle(1, k % 2 ? 6 + gap : 3, 5, 1);
        assert_int_equal(vp_planner_build(&g_p), VP_OK);
        add_circle(2, k % 2 ? 3 : 6 + gap, 5, 1);
        assert_int_equal(g_p.tri.n_active, k < 2 ? 2 : 1);
        assert_fresh_equal(v2(4.5, 1), v2(4.5, 9), &opts);
    }
}

/* Fuzz G52 (voronoi, float, +-30 km): two routes of exactly equal length round a workspace corner, by
 * its left or its bottom side. The start's join ended at the corner, where two roadmap points lie (of
 * different edges), and took the one first by slot, which a local update numbers otherwise than a fresh
 * build: the two maps went round different sides. The join now takes every point at that place. */
static void regress_voronoi_join_same_place(void **state)
{
    vp_plan_opts_t opts;
    (void)state;
    init(-30000, -30000, 30000, 30000, 0.25, 9.9999999747524271e-07, VP_DIAGRAM_VORONOI);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    add_circle(1, 30000, 30000, 1.2453306913375854);
    add_circle(2, -30000, 30000, 13294.1181640625);
    add_circle(3, -30000, 30000, 7.6303949754219502e-06);
    add_circle(4, 30000, -30000, 1.1031966096197721e-06);
    add_circle(6, -30000, -30000, 0.10367646813392639);
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTCUT;
    opts.shortcut = false;
    opts.search = VP_SEARCH_CLASSICAL;
    assert_fresh_equal(v2(-22500, -22500), v2(0, 15000), &opts);
    opts.search = VP_SEARCH_IMPROVED;
    assert_fresh_equal(v2(-22500, -22500), v2(0, 15000), &opts);
}

/* Fuzz G52b (the same class): the routes meet again at two points at one place with the same distance;
 * the search ordered such points by slot. vp_search.c's tie now follows their routes back to where they
 * part (the point first in (x, y) order there). */
static void regress_search_tie_same_place(void **state)
{
    vp_plan_opts_t opts;
    (void)state;
    init(-30000, -30000, 30000, 30000, 0.25, 9.9999999747524271e-07, VP_DIAGRAM_VORONOI);
    assert_int_equal(vp_planner_build(&g_p), VP_OK);
    add_circle(1, 30000, 30000, 1.2453306913375854);
    add_circle(2, -30000, 30000, 1.9313226573558495e-09);
    add_circle(3, -30000, -30000, 10022.4306640625);
    add_circle(4, 30000, -30000, 0.26686885952949524);
    add_circle(5, 30000, -30000, 0.80122452974319458);
    add_circle(6, -29782.1015625, -29882.810546875, 175.78492736816406);
    vp_plan_opts_default(&opts);
    opts.path = VP_PATH_SHORTCUT;
    opts.shortcut = false;
    opts.search = VP_SEARCH_CLASSICAL;
    assert_fresh_equal(v2(-22500, 22500), v2(-7430.07568359375, 0), &opts);
    opts.search = VP_SEARCH_IMPROVED;
    assert_fresh_equal(v2(-22500, 22500), v2(-7430.07568359375, 0), &opts);
}

/* Fuzz api_f (float, found by h-path8's run, FUZZ_SEED=77123): in the cover model (tolerance 0.4 m) a
 * triangle at x = -29999.97 was accepted by vp_planner_add_obstacle (its inflated circumscribed circle
 * is on the grid) and the build then said VP_ERR_RANGE: a circle of its cover, which may reach the
 * tolerance beyond the shape, had its centre beyond VP_COORD_MAX. Such a cover now stands as the
 * circumscribed circle (as a shape vp_cover refuses does): the build and a local add succeed, and a
 * locally added map plans as a fresh build. */
static void regress_cover_beyond_coord_max(void **state)
{
    static const double hex[] = {6.2114181518554688, 7.5944352149963379, 5.9318161010742188, 7.7215423583984375,
                                 5.8376965522766113, 7.6655406951904297, 5.7755088806152344, 7.4424009323120117,
                                 5.9376592636108398, 7.2769746780395508, 6.1619982719421387, 7.3346881866455078};
    static const double tri[] = {-29998.029296875, 29922.58203125, -29999.685546875, 29923.86328125,
                                 -29999.966796875, 29921.7890625};
    vp_planner_cfg_t cfg;
    vp_obstacle_t a = polygon(1, hex, 6), b = polygon(2, tri, 3);
    vp_plan_opts_t opts;
    vp_vec2_t s = v2(0.40009155869483948, 0.058594644069671631), g = v2(0, 7.5001144409179688);
    int built_first;
    (void)state;
    for (built_first = 0; built_first < 2; ++built_first) {
        vp_test_cfg(&cfg, 0, 0, 20, 15, 0.25, 0, VP_DIAGRAM_POWER);
        cfg.model = VP_MODEL_COVER;
        cfg.tolerance = (vp_real)0.40000000596046448;
        assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
        assert_int_equal(vp_planner_add_obstacle(&g_p, &a), VP_OK);
        if (built_first) {
            assert_int_equal(vp_planner_build(&g_p), VP_OK);
            assert_int_equal(vp_planner_add_obstacle(&g_p, &b), VP_OK); /* a local add */
        } else {
            assert_int_equal(vp_planner_add_obstacle(&g_p, &b), VP_OK);
            assert_int_equal(vp_planner_build(&g_p), VP_OK); /* was VP_ERR_RANGE */
        }
        vp_plan_opts_default(&opts);
        opts.path = VP_PATH_SHORTCUT;
        opts.search = VP_SEARCH_CLASSICAL;
        assert_fresh_equal(s, g, &opts);
        opts.path = VP_PATH_SHORTEST;
        assert_fresh_equal(s, g, &opts);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(regress_polygon_margin_escape), cmocka_unit_test(regress_near_collinear_poles),
        cmocka_unit_test(regress_join_split_edge),       cmocka_unit_test(regress_inflation_out_of_range),
        cmocka_unit_test(regress_plan_restores_slots),   cmocka_unit_test(regress_shortest_margin_escape),
        cmocka_unit_test(regress_border_corner_crossing_no_path),
        cmocka_unit_test(regress_reversed_vertex_edge_no_path),
        cmocka_unit_test(regress_power_edge_cut_by_one_circle),
        cmocka_unit_test(regress_power_centre_rounded_orientation),
        cmocka_unit_test(regress_power_centre_cancelling_squares),
        cmocka_unit_test(regress_cut_discriminant_cancelling_squares),
        cmocka_unit_test(regress_coinciding_vertices_unlinked_no_path),
        cmocka_unit_test(regress_cocircular_vertex_path_points),
        cmocka_unit_test(regress_power_centre_cancelling_numerators),
        cmocka_unit_test(regress_cell_descent_float_ties),
        cmocka_unit_test(regress_border_cell_tie_by_slot),
        cmocka_unit_test(regress_border_group_point_creation_order),
        cmocka_unit_test(regress_cocircular_vertex_rounded_per_triangle),
        cmocka_unit_test(regress_vertex_on_border_crossing),
        cmocka_unit_test(regress_bisector_foot_cancelling),
        cmocka_unit_test(regress_huge_circle_cut_on_grid),
        cmocka_unit_test(regress_margin_goal_pocket_straight_free),
        cmocka_unit_test(regress_margin_goal_pocket_joins),
        cmocka_unit_test(regress_vertex_on_border_link),
        cmocka_unit_test(regress_voronoi_absorb_merge_rule),
        cmocka_unit_test(regress_voronoi_join_same_place),
        cmocka_unit_test(regress_search_tie_same_place),
        cmocka_unit_test(regress_cover_beyond_coord_max),
    };
    (void)vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
