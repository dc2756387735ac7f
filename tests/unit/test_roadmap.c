/*
 * test_roadmap.c — the roadmap built from a triangulation: clearance from every inflated circle, edges
 * on the right bisectors, the free boundary covered, degenerate diagrams (0, 1, collinear, cocircular),
 * and the point/edge capacities.
 */
#include <voroplan/voroplan.h>
#include "vp_test_build.h"
#include "vp_test_support.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static vp_triangulation_t g_tri;
static vp_roadmap_t g_rm;
static vp_gen_t g_gen[VP_MAX_GENERATORS];

#ifdef VP_REAL_FLOAT
#define TOL 2e-3
#else
#define TOL 1e-7
#endif

static double seg_point_dist(vp_vec2_t a, vp_vec2_t b, double px, double py)
{
    double ax = (double)a.x, ay = (double)a.y, dx = (double)b.x - ax, dy = (double)b.y - ay;
    double l2 = dx * dx + dy * dy, t = 0.0;
    if (l2 > 0.0) {
        t = ((px - ax) * dx + (py - ay) * dy) / l2;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    }
    return hypot(ax + t * dx - px, ay + t * dy - py);
}

/* A generator as the planner makes it (vp_roadmap.h, vp_gen_t): its circle IS its grid values, centre
 * g / 2^VP_GRID_BITS and radius on the grid with r^2 = w, since the roadmap takes some constructions
 * from the grid values (a power centre's determinant) and others from the circle. */
static void set_gen(vp_idx_t i, double x, double y, double r, bool weighted)
{
    vp_gen_t *g = &g_gen[i];
    int32_t rg;
    assert_int_equal(vp_grid_from_real((vp_real)x, &g->g.x), VP_OK);
    assert_int_equal(vp_grid_from_real((vp_real)y, &g->g.y), VP_OK);
    assert_int_equal(vp_grid_from_real((vp_real)r, &rg), VP_OK);
    g->c.c.x = vp_grid_to_real(g->g.x);
    g->c.c.y = vp_grid_to_real(g->g.y);
    g->c.r = vp_grid_to_real(rg);
    g->w = 0;
    if (weighted) {
        assert_int_equal(vp_grid_weight(g->c.r, &g->w), VP_OK);
    }
}

static void build(vp_idx_t n, bool weighted, double x0, double y0, double x1, double y1)
{
    vp_idx_t i;
    vp_tri_init(&g_tri, weighted);
    for (i = 0; i < n; ++i) {
        assert_int_equal(vp_tri_insert(&g_tri, i, g_gen[i].g, g_gen[i].w), VP_OK);
    }
    assert_int_equal(vp_tri_validate(&g_tri), VP_OK);
    assert_int_equal(vp_roadmap_build(&g_rm, &g_tri, g_gen, n, v2(x0, y0), v2(x1, y1), weighted), VP_OK);
}

static double power(vp_idx_t g, double x, double y, bool weighted)
{
    double dx = x - (double)g_gen[g].c.c.x, dy = y - (double)g_gen[g].c.c.y;
    double w = weighted ? (double)g_gen[g].c.r * (double)g_gen[g].c.r : 0.0;
    return dx * dx + dy * dy - w;
}

/* Everything a roadmap promises, checked by brute force over all generators. */
static void check_roadmap(vp_idx_t n, bool weighted)
{
    vp_idx_t e, k, i;
    double scale = 1.0 + fabs((double)g_rm.hi.x) + fabs((double)g_rm.hi.y);
    double tol = TOL * scale;
    for (i = 0; i < g_rm.n_pts; ++i) {
        if (g_rm.kind[i] == VP_PT_FREE) {
            continue;
        }
        assert_true((double)g_rm.pt[i].x >= (double)g_rm.lo.x - tol && (double)g_rm.pt[i].x <= (double)g_rm.hi.x + tol);
        assert_true((double)g_rm.pt[i].y >= (double)g_rm.lo.y - tol && (double)g_rm.pt[i].y <= (double)g_rm.hi.y + tol);
    }
    for (e = 0; e < g_rm.n_edges; ++e) {
        const vp_redge_t *ed = &g_rm.edge[e];
        vp_vec2_t a, b;
        if (ed->a == VP_NONE) {
            continue; /* a free slot */
        }
        a = g_rm.pt[ed->a];
        b = g_rm.pt[ed->b];
        double mx, my;
        mx = 0.5 * ((double)a.x + (double)b.x);
        my = 0.5 * ((double)a.y + (double)b.y);
        assert_true(vp_adj_get(&g_rm.adj, ed->a, ed->b));
        /* clearance: out of every inflated circle (touching allowed) */
        for (k = 0; k < n; ++k) {
            double d = seg_point_dist(a, b, (double)g_gen[k].c.c.x, (double)g_gen[k].c.c.y);
            if (d < (double)g_gen[k].c.r - tol) {
                print_error("edge %u (%g,%g)-(%g,%g) [%u,%u] enters circle %u: %g < %g\n", (unsigned)e, (double)a.x,
                            (double)a.y, (double)b.x, (double)b.y, (unsigned)ed->g0, (unsigned)ed->g1, (unsigned)k, d,
                            (double)g_gen[k].c.r);
            }
            assert_true(d >= (double)g_gen[k].c.r - tol);
        }
        if (ed->g1 != VP_NONE) {
            /* on the (power) bisector of g0 and g1, and no generator is nearer there */
            double p0 = power(ed->g0, mx, my, weighted), p1 = power(ed->g1, mx, my, weighted);
            double mag = fabs(p0) + 1.0;
            assert_true(fabs(p0 - p1) <= 1e2 * tol * mag);
            for (k = 0; k < n; ++k) {
                if (vp_tri_vstate(&g_tri, k) != VP_TV_ACTIVE) {
                    continue;
                }
                assert_true(power(k, mx, my, weighted) >= p0 - 1e2 * tol * mag);
            }
        } else {
            /* a boundary piece lies on the shrunk boundary, in the cell it names */
            bool on_x = fabs(mx - (double)g_rm.lo.x) <= tol || fabs(mx - (double)g_rm.hi.x) <= tol;
            bool on_y = fabs(my - (double)g_rm.lo.y) <= tol || fabs(my - (double)g_rm.hi.y) <= tol;
            assert_true(on_x || on_y);
            if (ed->g0 != VP_NONE) {
                double p0 = power(ed->g0, mx, my, weighted), mag = fabs(p0) + 1.0;
                for (k = 0; k < n; ++k) {
                    if (vp_tri_vstate(&g_tri, k) == VP_TV_ACTIVE) {
                        assert_true(power(k, mx, my, weighted) >= p0 - 1e2 * tol * mag);
                    }
                }
            }
        }
    }
}

/* Every point of the shrunk boundary that is clear of all circles lies on a boundary roadmap edge. */
static void check_boundary_covered(vp_idx_t n)
{
    double w = (double)g_rm.hi.x - (double)g_rm.lo.x, h = (double)g_rm.hi.y - (double)g_rm.lo.y;
    double per = 2.0 * (w + h);
    int s;
    double tol = TOL * (1.0 + fabs((double)g_rm.hi.x) + fabs((double)g_rm.hi.y));
    for (s = 0; s < 997; ++s) {
        double t = per * (s + 0.5) / 997.0, x, y, best = 1e300;
        vp_idx_t k, e;
        bool clear = true;
        if (t < w) { x = (double)g_rm.lo.x + t; y = (double)g_rm.lo.y; }
        else if (t < w + h) { x = (double)g_rm.hi.x; y = (double)g_rm.lo.y + (t - w); }
        else if (t < 2 * w + h) { x = (double)g_rm.hi.x - (t - w - h); y = (double)g_rm.hi.y; }
        else { x = (double)g_rm.lo.x; y = (double)g_rm.hi.y - (t - 2 * w - h); }
        for (k = 0; k < n; ++k) {
            if (hypot(x - (double)g_gen[k].c.c.x, y - (double)g_gen[k].c.c.y) < (double)g_gen[k].c.r + 1e-3 * (w + h)) {
                clear = false;
            }
        }
        if (!clear) {
            continue;
        }
        for (e = 0; e < g_rm.n_edges; ++e) {
            if (g_rm.edge[e].a != VP_NONE && g_rm.edge[e].g1 == VP_NONE) {
                double d = seg_point_dist(g_rm.pt[g_rm.edge[e].a], g_rm.pt[g_rm.edge[e].b], x, y);
                if (d < best) best = d;
            }
        }
        if (best > 10 * tol) {
            print_error("free boundary point (%g,%g) not on the roadmap (%g)\n", x, y, best);
        }
        assert_true(best <= 10 * tol);
    }
}

static void test_empty(void **state)
{
    (void)state;
    build(0, true, 0, 0, 10, 5);
    assert_int_equal(g_rm.n_pts, 4);
    assert_int_equal(g_rm.n_edges, 4);
    check_roadmap(0, true);
    check_boundary_covered(0);
}

static void test_one_circle(void **state)
{
    (void)state;
    set_gen(0, 5, 0.5, 1.5, true); /* cuts the lower side */
    build(1, true, 0, 0, 10, 5);
    check_roadmap(1, true);
    check_boundary_covered(1);
    assert_int_equal(g_rm.n_edges, 5); /* four sides, the lower one in two pieces */
}

static void test_collinear(void **state)
{
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_idx_t i;
        for (i = 0; i < 7; ++i) {
            set_gen(i, 1.0 + 1.25 * i, 1.0 + 0.75 * i, 0.2 + 0.05 * i, mode == 0); /* on the grid: exactly collinear */
        }
        build(7, mode == 0, 0, 0, 10, 8);
        assert_true(g_tri.dim == 1);
        check_roadmap(7, mode == 0);
        check_boundary_covered(7);
    }
}

static void test_cocircular_grid(void **state)
{
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_idx_t i, j, n = 0, a, b;
        int links = 0;
        for (i = 0; i < 6; ++i) {
            for (j = 0; j < 6; ++j) {
                set_gen(n++, 1.0 + 2.0 * i, 1.0 + 2.0 * j, 0.4, mode == 0);
            }
        }
        build(n, mode == 0, 0, 0, 12, 12);
        check_roadmap(n, mode == 0);
        check_boundary_covered(n);
        /* the two triangles of each grid square share one circumcentre: their vertex points coincide and
         * are linked by the zero-length Voronoi edge between them, so the roadmap stays connected there */
        for (a = 0; a < g_rm.n_pts; ++a) {
            for (b = (vp_idx_t)(a + 1); b < g_rm.n_pts; ++b) {
                if (g_rm.kind[a] == VP_PT_VERTEX && g_rm.kind[b] == VP_PT_VERTEX) {
                    double d = hypot((double)g_rm.pt[a].x - (double)g_rm.pt[b].x,
                                     (double)g_rm.pt[a].y - (double)g_rm.pt[b].y);
                    if (d <= 1e-3) {
                        assert_true(vp_adj_get(&g_rm.adj, a, b));
                        links++;
                    }
                }
            }
        }
        assert_true(links > 0);
    }
}

static void test_far_from_origin(void **state)
{
    int mode;
    (void)state;
    for (mode = 0; mode < 2; ++mode) {
        vp_idx_t i;
        for (i = 0; i < 30; ++i) {
            set_gen(i, 1000.0 + vp_test_uniform(0, 20), 1000.0 + vp_test_uniform(0, 15), vp_test_uniform(0.1, 0.6),
                    mode == 0);
        }
        build(30, mode == 0, 1000, 1000, 1020, 1015);
        check_roadmap(30, mode == 0);
    }
}

static void test_random(void **state)
{
    int iters = vp_test_iters(100), it;
    (void)state;
    for (it = 0; it < iters; ++it) {
        bool weighted = (it % 2) == 0;
        vp_idx_t n = (vp_idx_t)vp_test_randint(0, VP_MAX_GENERATORS / 2), i;
        double rmax = vp_test_uniform(0.05, 1.5);
        for (i = 0; i < n; ++i) {
            set_gen(i, vp_test_uniform(-2, 22), vp_test_uniform(-2, 17), vp_test_uniform(0.02, rmax), weighted);
        }
        build(n, weighted, 0, 0, 20, 15);
        check_roadmap(n, weighted);
        if (weighted) {
            check_boundary_covered(n);
        }
    }
}

/* Voronoi mode with one big circle among small ones: the big one reaches into the small ones' cells,
 * and the cut records must catch it. */
static void test_big_circle_reaches_other_cells(void **state)
{
    vp_idx_t i, n = 0;
    (void)state;
    set_gen(n++, 10, 7.5, 4.0, false);
    for (i = 0; i < 24; ++i) {
        double a = 2.0 * M_PI * i / 24.0;
        set_gen(n++, 10 + 4.6 * cos(a), 7.5 + 4.6 * sin(a), 0.1, false);
        set_gen(n++, 10 + 5.6 * cos(a + 0.1), 7.5 + 5.6 * sin(a + 0.1), 0.1, false);
    }
    build(n, false, 0, 0, 20, 15);
    check_roadmap(n, false);
    assert_true(g_rm.n_cuts > 0);
}

static void test_capacity(void **state)
{
    vp_idx_t i, idx;
    (void)state;
    build(0, true, 0, 0, 10, 5);
    for (i = g_rm.n_pts; i < VP_MAX_POINTS; ++i) {
        assert_int_equal(vp_roadmap_add_point(&g_rm, v2(1, 1), VP_PT_CUT, &idx), VP_OK);
        assert_int_equal(idx, i);
    }
    assert_int_equal(vp_roadmap_add_point(&g_rm, v2(1, 1), VP_PT_CUT, &idx), VP_ERR_CAPACITY);
    assert_int_equal(g_rm.n_pts, VP_MAX_POINTS);
    for (i = g_rm.n_edges; i < VP_MAX_EDGES; ++i) {
        assert_int_equal(vp_roadmap_add_edge(&g_rm, (vp_idx_t)(i % VP_MAX_POINTS), (vp_idx_t)((i + 1) % VP_MAX_POINTS),
                                             VP_NONE, VP_NONE, NULL),
                         VP_OK);
    }
    assert_int_equal(vp_roadmap_add_edge(&g_rm, 0, 1, VP_NONE, VP_NONE, NULL), VP_ERR_CAPACITY);
    assert_int_equal(vp_roadmap_add_edge(&g_rm, 3, 3, VP_NONE, VP_NONE, NULL), VP_ERR_INVALID);
    assert_int_equal(g_rm.n_edges, VP_MAX_EDGES);
    assert_true(vp_adj_get(&g_rm.adj, VP_MAX_POINTS - 1, 0));
    /* freeing in reverse order gives back exactly the slots taken */
    {
        vp_idx_t e = (vp_idx_t)(VP_MAX_EDGES - 1);
        vp_roadmap_free_edge(&g_rm, e);
        assert_int_equal(g_rm.n_edges, VP_MAX_EDGES - 1);
        assert_int_equal(vp_roadmap_add_edge(&g_rm, 0, 2, VP_NONE, VP_NONE, &e), VP_OK);
        assert_int_equal(e, VP_MAX_EDGES - 1);
        vp_roadmap_free_edge(&g_rm, 5);
        assert_int_equal(vp_roadmap_add_edge(&g_rm, 0, 3, VP_NONE, VP_NONE, &e), VP_OK);
        assert_int_equal(e, 5);
    }
    /* an inverted box is refused */
    assert_int_equal(vp_roadmap_build(&g_rm, &g_tri, g_gen, 0, v2(1, 1), v2(0, 2), true), VP_ERR_INVALID);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_empty),
        cmocka_unit_test(test_one_circle),
        cmocka_unit_test(test_collinear),
        cmocka_unit_test(test_cocircular_grid),
        cmocka_unit_test(test_far_from_origin),
        cmocka_unit_test(test_random),
        cmocka_unit_test(test_big_circle_reaches_other_cells),
        cmocka_unit_test(test_capacity),
    };
    vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
