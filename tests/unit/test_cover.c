/* Unit tests of vp_cover: covers of circles, convex polygons, wall segments and capsules by circles
 * within a tolerance, checked by the independent oracle tests/oracles/vp_cover_oracle.c (long double,
 * its own geometry, compiled into this test): dense samples of every circle's boundary lie within the
 * tolerance of the true shape, every circle passes the closed form sd(centre) + r <= tol, and samples
 * of the shape (boundary, vertices, a grid inside) lie in the union. vp_cover.c proves both exactly,
 * so the slack is only the oracle's own rounding (and, for a flat-ended segment, the rounding of its
 * rectangle's corners, which vp_cover.h bounds). Built in double (test_cover_d) and float (test_cover_f). */
#include <voroplan/voroplan.h>
#include <voroplan/vp_cover.h>
#include "vp_test_support.h"

#include "../oracles/vp_cover_oracle.c"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#ifdef VP_REAL_FLOAT
#define REAL_EPS ((long double)FLT_EPSILON)
#else
#define REAL_EPS ((long double)DBL_EPSILON)
#endif

#define CAP 8192
static vp_circle_t g_out[CAP];
static orc_circle_t g_orc[CAP];

static vp_vec2_t V(double x, double y)
{
    vp_vec2_t v;
    v.x = (vp_real)x;
    v.y = (vp_real)y;
    return v;
}

static vp_obstacle_t poly_ob(const double (*v)[2], int n)
{
    vp_obstacle_t ob;
    int i;
    memset(&ob, 0, sizeof ob);
    ob.id = 7;
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = (uint8_t)n;
    for (i = 0; i < n; ++i) {
        ob.verts[i] = V(v[i][0], v[i][1]);
    }
    return ob;
}

/* The oracle's shape of an obstacle, from the vp_real values (exact in long double); *extra: the
 * distance by which the library's shape may differ from it (a flat segment's rounded corners). */
static void to_orc(const vp_obstacle_t *ob, orc_shape_t *s, long double *extra)
{
    int i;
    memset(s, 0, sizeof *s);
    *extra = 0.0L;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        s->kind = ORC_DISC;
        s->ax = ob->circle.c.x;
        s->ay = ob->circle.c.y;
        s->w = ob->circle.r;
    } else if (ob->shape == VP_SHAPE_CAPSULE) {
        s->kind = ORC_CAPSULE;
        s->ax = ob->verts[0].x;
        s->ay = ob->verts[0].y;
        s->bx = ob->verts[1].x;
        s->by = ob->verts[1].y;
        s->w = ob->circle.r;
    } else if (ob->shape == VP_SHAPE_SEGMENT) {
        long double ax = ob->verts[0].x, ay = ob->verts[0].y, bx = ob->verts[1].x, by = ob->verts[1].y;
        orc_shape_rect(s, ax, ay, bx, by, (long double)ob->circle.r);
        /* vp_cover.h: the corners are within 4 eps (|a| + |b| + w) of the exact ones (|.| the larger
         * coordinate magnitude; 8 eps with the 1-norms) */
        *extra = 8.0L * REAL_EPS * (fabsl(ax) + fabsl(ay) + fabsl(bx) + fabsl(by) + (long double)ob->circle.r);
    } else {
        s->kind = ORC_POLY;
        s->n = ob->n_verts;
        for (i = 0; i < ob->n_verts; ++i) {
            s->x[i] = ob->verts[i].x;
            s->y[i] = ob->verts[i].y;
        }
    }
}

/* The magnitude of the shape's coordinates plus its size, for the oracle's own rounding. */
static long double shape_scale(const orc_shape_t *s)
{
    long double m = fabsl(s->ax) + fabsl(s->ay) + fabsl(s->bx) + fabsl(s->by) + s->w;
    int i;
    for (i = 0; i < s->n; ++i) {
        m = fmaxl(m, fabsl(s->x[i]) + fabsl(s->y[i]));
    }
    return m;
}

static void check_circles(const vp_obstacle_t *ob, double tol, size_t k, const char *what);

/* Cover ob at tol, check it with the oracle; returns k. */
static size_t check_cover(const vp_obstacle_t *ob, double tol, const char *what)
{
    size_t k = 0;
    vp_err_t err = vp_cover(ob, (vp_real)tol, g_out, CAP, &k);
    if (err != VP_OK) {
        fprintf(stderr, "%s: vp_cover: %s (k = %zu)\n", what, vp_strerror(err), k);
    }
    assert_int_equal(err, VP_OK);
    check_circles(ob, tol, k, what);
    return k;
}

/* g_out[0..k) must be a cover of ob within tol (the oracle's checks). */
static void check_circles(const vp_obstacle_t *ob, double tol, size_t k, const char *what)
{
    orc_shape_t s;
    orc_cover_report_t rep;
    long double extra, slack;
    size_t i;
    assert_true(k >= 1u && k <= CAP);
    for (i = 0; i < k; ++i) {
        g_orc[i].x = g_out[i].c.x;
        g_orc[i].y = g_out[i].c.y;
        g_orc[i].r = g_out[i].r;
        assert_true(isfinite(g_out[i].r) && g_out[i].r > 0);
    }
    to_orc(ob, &s, &extra);
    slack = extra + 256.0L * LDBL_EPSILON * (shape_scale(&s) + (long double)tol);
    if (orc_cover_check(&s, g_orc, (int)k, (long double)(vp_real)tol, slack, 96, 200, 80, &rep) != 0) {
        fprintf(stderr,
                "%s: k = %zu, circle boundary beyond tol by %Lg (circle %d), centre test %Lg, uncovered %Lg at "
                "(%.9Lg, %.9Lg), slack %Lg\n",
                what, k, rep.worst_out, rep.worst_out_circle, rep.worst_centre, rep.worst_uncov, rep.uncov_x,
                rep.uncov_y, slack);
        fail();
    }
}

/* ---- tests ----------------------------------------------------------------------------------- */
static void test_circle_is_itself(void **state)
{
    vp_obstacle_t ob;
    size_t k = 9;
    (void)state;
    memset(&ob, 0, sizeof ob);
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle.c = V(3, 4);
    ob.circle.r = (vp_real)1.5;
    assert_int_equal(vp_cover(&ob, (vp_real)0.01, g_out, 1, &k), VP_OK);
    assert_int_equal(k, 1);
    assert_true(g_out[0].c.x == ob.circle.c.x && g_out[0].c.y == ob.circle.c.y && g_out[0].r == ob.circle.r);
    assert_int_equal(check_cover(&ob, 0.01, "circle"), 1);
}

/* A compact shape whose circumscribed circle is within the tolerance stays one circle. */
static void test_compact_stays_one(void **state)
{
    static const double sq[4][2] = {{0, 0}, {0.1, 0}, {0.1, 0.1}, {0, 0.1}};
    static const double tri[3][2] = {{5, 5}, {5.2, 5}, {5.1, 5.17}};
    vp_obstacle_t ob = poly_ob(sq, 4);
    (void)state;
    /* the square's circle exceeds it by 0.0707 - 0.05 = 0.0207 */
    assert_int_equal(check_cover(&ob, 0.05, "square 0.1"), 1);
    assert_true(check_cover(&ob, 0.015, "square 0.1 tight") > 1);
    ob = poly_ob(tri, 3);
    assert_int_equal(check_cover(&ob, 0.1, "triangle"), 1); /* r 0.114, centre 0.05 deep */
}

/* The wall of issue 11, across the corridor: 0.3 x 6 m at tolerance 0.05. */
static void test_issue_wall(void **state)
{
    static const double w[4][2] = {{14, 3}, {14.3, 3}, {14.3, 9}, {14, 9}};
    vp_obstacle_t ob = poly_ob(w, 4);
    size_t k;
    (void)state;
    k = check_cover(&ob, 0.05, "issue 11 wall");
    printf("# issue 11 wall [[14,3],[14.3,3],[14.3,9],[14,9]] tol 0.05: k = %zu\n", k);
    /* no circle of radius above 0.2 lies within 0.05 of a 0.3 wall, one of 0.2 covers 0.2646 m of it */
    assert_true(k >= 23u);
    assert_true(k <= 27u);
}

/* Wall segments, flat and round ends, axis-parallel and oblique, 6 m x 0.3 m. */
static void test_wall_segments(void **state)
{
    vp_obstacle_t ob;
    size_t k;
    int ends;
    (void)state;
    for (ends = 0; ends < 2; ++ends) {
        assert_int_equal(vp_segment_obstacle(&ob, V(0, 0), V(6, 0), (vp_real)0.3, ends != 0), VP_OK);
        k = check_cover(&ob, 0.05, ends ? "capsule 6 m" : "segment 6 m");
        printf("# %s 6 m x 0.3 m tol 0.05: k = %zu\n", ends ? "capsule" : "segment", k);
        assert_true(k >= 23u && k <= 27u);
        assert_int_equal(vp_segment_obstacle(&ob, V(1.25, -3.5), V(5.5, 0.75), (vp_real)0.3, ends != 0), VP_OK);
        k = check_cover(&ob, 0.05, ends ? "oblique capsule" : "oblique segment");
        assert_true(k >= 23u && k <= 27u);
    }
}

/* Random convex polygons: points at sorted random angles on a random ellipse, rotated, either
 * orientation, some near-regular, some slivers (axis ratio down to 1e-3). */
static int random_polygon(vp_obstacle_t *ob, double cx, double cy, double a, double ratio)
{
    double ang[ORC_COVER_MAX_VERTS], rot = vp_test_uniform(0, 6.283185307179586), b = a * ratio;
    int n = (int)vp_test_randint(3, VP_MAX_POLY_VERTS), i, j;
    for (i = 0; i < n; ++i) {
        ang[i] = vp_test_uniform(0, 6.283185307179586);
    }
    for (i = 1; i < n; ++i) { /* insertion sort */
        double x = ang[i];
        for (j = i - 1; j >= 0 && ang[j] > x; --j) {
            ang[j + 1] = ang[j];
        }
        ang[j + 1] = x;
    }
    memset(ob, 0, sizeof *ob);
    ob->shape = VP_SHAPE_POLYGON;
    ob->n_verts = (uint8_t)n;
    for (i = 0; i < n; ++i) {
        double ex = a * cos(ang[i]), ey = b * sin(ang[i]);
        ob->verts[i] = V(cx + ex * cos(rot) - ey * sin(rot), cy + ex * sin(rot) + ey * cos(rot));
    }
    if (vp_test_rand() % 2) { /* the other orientation */
        for (i = 0; i < n / 2; ++i) {
            vp_vec2_t t = ob->verts[i];
            ob->verts[i] = ob->verts[n - 1 - i];
            ob->verts[n - 1 - i] = t;
        }
    }
    return vp_obstacle_check(ob) == VP_OK;
}

static void test_random_convex(void **state)
{
    int it, iters = vp_test_iters(120), done = 0;
    size_t kmax = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_obstacle_t ob;
        char what[64];
        double a = vp_test_uniform(0.1, 2.0), ratio = it % 4 == 0 ? vp_test_uniform(0.001, 0.05) : vp_test_uniform(0.2, 1.0);
        double tol = vp_test_uniform(0.02, 0.2);
        size_t k;
        if (!random_polygon(&ob, vp_test_uniform(-20, 20), vp_test_uniform(-20, 20), a, ratio)) {
            continue;
        }
        snprintf(what, sizeof what, "random polygon %d", it);
        k = check_cover(&ob, tol, what);
        kmax = k > kmax ? k : kmax;
        done++;
    }
    printf("# random convex polygons: %d checked, largest k %zu\n", done, kmax);
    assert_true(done >= iters / 2);
}

/* Squares, triangles, slivers; tiny and huge shapes; coordinates near 1000 m. */
static void test_shapes_and_scales(void **state)
{
    static const double sq[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    static const double tri[3][2] = {{0, 0}, {3, 0}, {0.5, 2}};
    static const double sliver[3][2] = {{0, 0}, {4, 0.01}, {4, 0.012}};
    static const double needle[4][2] = {{0, 0}, {3, 0.0005}, {3.0001, 0.001}, {0, 0.0007}};
    const double scale[3] = {1e-3, 1.0, 400.0};
    const double offset[3][2] = {{0, 0}, {1000, -1000}, {-999.5, 1000.25}};
    int si, oi, p;
    (void)state;
    for (si = 0; si < 3; ++si) {
        for (oi = 0; oi < 3; ++oi) {
            for (p = 0; p < 4; ++p) {
                const double (*src)[2] = p == 0 ? sq : p == 1 ? tri : p == 2 ? sliver : needle;
                int n = p == 0 || p == 3 ? 4 : 3, i;
                double v[4][2], tol = 0.04 * scale[si];
                vp_obstacle_t ob;
                char what[96];
                vp_err_t err;
                size_t k = 0;
                for (i = 0; i < n; ++i) {
                    v[i][0] = offset[oi][0] + scale[si] * src[i][0];
                    v[i][1] = offset[oi][1] + scale[si] * src[i][1];
                }
                ob = poly_ob(v, n);
                if (vp_obstacle_check(&ob) != VP_OK) {
                    continue; /* rounded flat in this number type */
                }
                snprintf(what, sizeof what, "shape %d scale %g offset %d", p, scale[si], oi);
                err = vp_cover(&ob, (vp_real)tol, g_out, CAP, &k);
                if (err == VP_ERR_RANGE) {
                    /* the tolerance below what vp_real resolves there (tiny shape far out, float) */
                    assert_true(scale[si] < 1.0 && oi != 0);
                    continue;
                }
                (void)check_cover(&ob, tol, what);
            }
        }
    }
}

/* Capsules of random length, width and tolerance; one shorter than 2 tol is a single circle. */
static void test_capsules(void **state)
{
    int it, iters = vp_test_iters(60);
    vp_obstacle_t ob;
    (void)state;
    for (it = 0; it < iters; ++it) {
        double x = vp_test_uniform(-1000, 1000), y = vp_test_uniform(-1000, 1000), l = vp_test_uniform(0.01, 8);
        double ang = vp_test_uniform(0, 6.283185307179586), th = vp_test_uniform(0.01, 1.0);
        int ends = (int)(vp_test_rand() % 2);
        char what[64];
        assert_int_equal(vp_segment_obstacle(&ob, V(x, y), V(x + l * cos(ang), y + l * sin(ang)), (vp_real)th,
                                             ends != 0), VP_OK);
        snprintf(what, sizeof what, "%s %d", ends ? "capsule" : "segment", it);
        (void)check_cover(&ob, vp_test_uniform(0.02, 0.3), what);
    }
    assert_int_equal(vp_segment_obstacle(&ob, V(1, 1), V(1.05, 1), (vp_real)0.4, true), VP_OK);
    assert_int_equal(check_cover(&ob, 0.05, "short capsule"), 1);
}

/* Capacity 0, 1, k - 1, k: VP_ERR_CAPACITY reports the k a full run returns. */
static void test_capacity(void **state)
{
    static const double w[4][2] = {{14, 3}, {14.3, 3}, {14.3, 9}, {14, 9}};
    vp_obstacle_t ob = poly_ob(w, 4), cap;
    size_t k = 0, k2 = 0;
    (void)state;
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, g_out, CAP, &k), VP_OK);
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, NULL, 0, &k2), VP_ERR_CAPACITY);
    assert_int_equal(k2, k);
    /* with out given it stops once more than the capacity are needed: *n_out = capacity + 1 */
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, g_out, 1, &k2), VP_ERR_CAPACITY);
    assert_int_equal(k2, 2);
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, g_out, k - 1, &k2), VP_ERR_CAPACITY);
    assert_int_equal(k2, k);
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, g_out, k, &k2), VP_OK);
    assert_int_equal(k2, k);
    assert_int_equal(vp_segment_obstacle(&cap, V(0, 0), V(6, 0), (vp_real)0.3, true), VP_OK);
    assert_int_equal(vp_cover(&cap, (vp_real)0.05, g_out, CAP, &k), VP_OK);
    assert_int_equal(vp_cover(&cap, (vp_real)0.05, g_out, 2, &k2), VP_ERR_CAPACITY);
    assert_int_equal(k2, k);
    memset(&ob, 0, sizeof ob);
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle.r = 1;
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, NULL, 0, &k2), VP_ERR_CAPACITY);
    assert_int_equal(k2, 1);
}

/* A cover is the same at every capacity of at least its size (circles bit for bit), and below it either
 * VP_ERR_CAPACITY with *n_out > capacity or a cover of at most capacity circles that the oracle accepts:
 * a build (less and less capacity left) and a local add must make the same cover. Random walls and
 * polygons. */
static void test_capacity_same_cover(void **state)
{
    static vp_circle_t full[CAP];
    int it, iters = vp_test_iters(60), done = 0, below_ok = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_obstacle_t ob;
        double a = vp_test_uniform(0.3, 4.0), ratio = it % 2 == 0 ? vp_test_uniform(0.01, 0.08) : vp_test_uniform(0.2, 1.0);
        double tol = vp_test_uniform(0.02, 0.2);
        size_t k = 0, k2 = 0, c;
        char what[64];
        if (!random_polygon(&ob, vp_test_uniform(-20, 20), vp_test_uniform(-20, 20), a, ratio)) {
            continue;
        }
        snprintf(what, sizeof what, "capacity polygon %d", it);
        k = check_cover(&ob, tol, what);
        memcpy(full, g_out, k * sizeof full[0]);
        for (c = k; c <= k + 3u && c <= CAP; ++c) {
            assert_int_equal(vp_cover(&ob, (vp_real)tol, g_out, c, &k2), VP_OK);
            assert_int_equal(k2, k);
            assert_memory_equal(g_out, full, k * sizeof full[0]);
        }
        for (c = 1; c < k; c += 1u + k / 8u) {
            vp_err_t err = vp_cover(&ob, (vp_real)tol, g_out, c, &k2);
            if (err == VP_OK) {
                assert_true(k2 <= c);
                check_circles(&ob, tol, k2, what);
                below_ok++;
            } else {
                assert_int_equal(err, VP_ERR_CAPACITY);
                assert_true(k2 > c);
            }
        }
        done++;
    }
    printf("# capacity: %d shapes, %d covers that fit below the unlimited size\n", done, below_ok);
    assert_true(done >= iters / 2);
}

/* Fuzz G53: a cover far beyond the capacity was counted to the end before VP_ERR_CAPACITY (a 9 km
 * hexagon at 0.1 m: 30 s). Now the count stops at capacity + 1. A 3 km hexagon at 0.5 m (within the
 * float rounding bound), capacity 64. */
static void regress_cover_refusal_stops_at_capacity(void **state)
{
    double v[6][2];
    vp_obstacle_t ob;
    size_t k = 0;
    int i;
    (void)state;
    for (i = 0; i < 6; ++i) {
        v[i][0] = 1500.0 * cos(1.0471975511965976 * i);
        v[i][1] = 1500.0 * sin(1.0471975511965976 * i);
    }
    ob = poly_ob(v, 6);
    assert_int_equal(vp_cover(&ob, (vp_real)0.5, g_out, 64, &k), VP_ERR_CAPACITY);
    assert_int_equal(k, 65);
}

static void test_invalid(void **state)
{
    static const double sq[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const double dart[4][2] = {{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}; /* not convex */
    vp_obstacle_t ob = poly_ob(sq, 4), seg;
    size_t k = 5;
    (void)state;
    assert_int_equal(vp_cover(&ob, (vp_real)0.0, g_out, CAP, &k), VP_ERR_INVALID);
    assert_int_equal(k, 0);
    assert_int_equal(vp_cover(&ob, (vp_real)-0.1, g_out, CAP, &k), VP_ERR_INVALID);
    assert_int_equal(vp_cover(&ob, (vp_real)NAN, g_out, CAP, &k), VP_ERR_INVALID);
    assert_int_equal(vp_cover(&ob, (vp_real)INFINITY, g_out, CAP, &k), VP_ERR_INVALID);
    assert_int_equal(vp_cover(&ob, (vp_real)1e-12, g_out, CAP, &k), VP_ERR_RANGE); /* below the rounding */
    ob = poly_ob(dart, 4);
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, g_out, CAP, &k), VP_ERR_INVALID);
    ob.shape = 9;
    assert_int_equal(vp_cover(&ob, (vp_real)0.05, g_out, CAP, &k), VP_ERR_INVALID);
    assert_int_equal(vp_segment_obstacle(&seg, V(1, 1), V(1, 1), (vp_real)0.3, false), VP_ERR_INVALID);
    assert_int_equal(vp_cover(&seg, (vp_real)0.05, g_out, CAP, &k), VP_ERR_INVALID);
    assert_int_equal(vp_segment_obstacle(&seg, V(0, 0), V(1, 1), (vp_real)0.0, true), VP_ERR_INVALID);
    assert_int_equal(vp_segment_obstacle(&seg, V(0, 0), V(1, 1), (vp_real)-1.0, false), VP_ERR_INVALID);
    assert_int_equal(vp_segment_obstacle(&seg, V(0, 0), V(NAN, 1), (vp_real)0.2, false), VP_ERR_INVALID);
    assert_int_equal(vp_segment_obstacle(&seg, V(0, 0), V(40000, 1), (vp_real)0.2, true), VP_ERR_RANGE);
    assert_int_equal(vp_segment_obstacle(&seg, V(0, 0), V(1, 1), (vp_real)0.2, true), VP_OK);
    seg.n_verts = 3;
    assert_int_equal(vp_cover(&seg, (vp_real)0.05, g_out, CAP, &k), VP_ERR_INVALID);
    /* the planner takes segments (issue 11 step 4); a malformed one is refused as vp_segment_check says */
    assert_int_equal(vp_obstacle_check(&seg), VP_ERR_INVALID);
    seg.n_verts = 2;
    assert_int_equal(vp_obstacle_check(&seg), VP_OK);
    /* a rectangle as a polygon, same id */
    assert_int_equal(vp_segment_obstacle(&seg, V(0, 0), V(2, 0), (vp_real)0.5, false), VP_OK);
    seg.id = 42;
    assert_int_equal(vp_segment_polygon(&seg, &ob), VP_OK);
    assert_int_equal(ob.id, 42);
    assert_int_equal(ob.n_verts, 4);
    assert_true(fabs((double)ob.verts[0].y - 0.25) < 1e-6 && fabs((double)ob.verts[2].y + 0.25) < 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_circle_is_itself),
        cmocka_unit_test(test_compact_stays_one),
        cmocka_unit_test(test_issue_wall),
        cmocka_unit_test(test_wall_segments),
        cmocka_unit_test(test_random_convex),
        cmocka_unit_test(test_shapes_and_scales),
        cmocka_unit_test(test_capsules),
        cmocka_unit_test(test_capacity),
        cmocka_unit_test(test_capacity_same_cover),
        cmocka_unit_test(regress_cover_refusal_stops_at_capacity),
        cmocka_unit_test(test_invalid),
    };
    (void)vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
