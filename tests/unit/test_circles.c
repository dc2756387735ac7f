/* Unit tests of vp_circles: shape validation, smallest enclosing circle, enclose2, distances and the
 * paper's merge of inflated circles. Built in double (test_circles_d) and float (test_circles_f).
 * Oracles are brute force and computed in double from the vp_real inputs. */
#include <voroplan/voroplan.h>
#include "vp_test_support.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#ifdef VP_REAL_FLOAT
#define REAL_EPS ((double)FLT_EPSILON)
#else
#define REAL_EPS DBL_EPSILON
#endif

/* Absolute tolerance for a result of size r computed from coordinates of magnitude up to m: the
 * relative test tolerance plus the rounding of the coordinates themselves. */
static double tol_of(double r, double m)
{
    return VP_TEST_REL_TOL * r + 4.0 * REAL_EPS * m;
}

static vp_vec2_t V(double x, double y)
{
    vp_vec2_t v;
    v.x = (vp_real)x;
    v.y = (vp_real)y;
    return v;
}

static vp_circle_t C(double x, double y, double r)
{
    vp_circle_t c;
    c.c = V(x, y);
    c.r = (vp_real)r;
    return c;
}

static double dist_d(vp_vec2_t a, vp_vec2_t b)
{
    return hypot((double)b.x - (double)a.x, (double)b.y - (double)a.y);
}

static vp_obstacle_t circle_ob(double x, double y, double r)
{
    vp_obstacle_t ob;
    memset(&ob, 0, sizeof ob);
    ob.id = 1;
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle = C(x, y, r);
    return ob;
}

static vp_obstacle_t poly_ob(const double (*v)[2], int n)
{
    vp_obstacle_t ob;
    int i;
    memset(&ob, 0, sizeof ob);
    ob.id = 2;
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = (uint8_t)n;
    for (i = 0; i < n && i < VP_MAX_POLY_VERTS; ++i) {
        ob.verts[i] = V(v[i][0], v[i][1]);
    }
    return ob;
}

/* Regular n-gon (n <= VP_MAX_POLY_VERTS), counter-clockwise unless cw. */
static vp_obstacle_t regular_ob(int n, double cx, double cy, double r, int cw)
{
    vp_obstacle_t ob;
    int i;
    memset(&ob, 0, sizeof ob);
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = (uint8_t)n;
    for (i = 0; i < n && i < VP_MAX_POLY_VERTS; ++i) {
        double a = 2.0 * M_PI * (double)(cw ? -i : i) / (double)n + 0.3;
        ob.verts[i] = V(cx + r * cos(a), cy + r * sin(a));
    }
    return ob;
}

static void want_check(const char *name, const vp_obstacle_t *ob, vp_err_t want)
{
    vp_err_t got = vp_obstacle_check(ob);
    if (got != want) {
        print_error("vp_obstacle_check(%s) = %d, want %d\n", name, (int)got, (int)want);
        fail();
    }
}

/* ---- vp_obstacle_check ----------------------------------------------------------------------- */
static void test_check_circle(void **state)
{
    (void)state;
    const double cm = (double)VP_COORD_MAX;
    vp_obstacle_t ob;
    struct {
        const char *name;
        double x, y, r;
        vp_err_t want;
    } cases[] = {
        {"ok", 1.0, 2.0, 0.5, VP_OK},
        {"tiny radius", 0.0, 0.0, 1e-6, VP_OK},
        {"nan x", NAN, 0.0, 1.0, VP_ERR_INVALID},
        {"nan y", 0.0, NAN, 1.0, VP_ERR_INVALID},
        {"inf x", INFINITY, 0.0, 1.0, VP_ERR_INVALID},
        {"-inf y", 0.0, -INFINITY, 1.0, VP_ERR_INVALID},
        {"nan r", 0.0, 0.0, NAN, VP_ERR_INVALID},
        {"inf r", 0.0, 0.0, INFINITY, VP_ERR_INVALID},
        {"r 0", 0.0, 0.0, 0.0, VP_ERR_INVALID},
        {"r -0", 0.0, 0.0, -0.0, VP_ERR_INVALID},
        {"r negative", 0.0, 0.0, -1.0, VP_ERR_INVALID},
        {"r very negative", 0.0, 0.0, -2.0 * cm, VP_ERR_INVALID},
        {"x at max", cm, -cm, 1.0, VP_OK},
        {"r at max", 0.0, 0.0, cm, VP_OK},
        {"x beyond", cm + 1.0, 0.0, 1.0, VP_ERR_RANGE},
        {"y beyond", 0.0, -cm - 1.0, 1.0, VP_ERR_RANGE},
        {"r beyond", 0.0, 0.0, cm + 1.0, VP_ERR_RANGE},
        {"nan beats range", cm * 2.0, NAN, 1.0, VP_ERR_INVALID},
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        ob = circle_ob(cases[i].x, cases[i].y, cases[i].r);
        want_check(cases[i].name, &ob, cases[i].want);
    }
    ob = circle_ob(0, 0, 1);
    ob.shape = 2;
    want_check("shape 2", &ob, VP_ERR_INVALID);
    ob.shape = 255;
    want_check("shape 255", &ob, VP_ERR_INVALID);
}

static void test_check_polygon(void **state)
{
    (void)state;
    const double cm = (double)VP_COORD_MAX;
    static const double tri[][2] = {{0, 0}, {4, 0}, {1, 3}};
    static const double tri_cw[][2] = {{0, 0}, {1, 3}, {4, 0}};
    static const double tiny[][2] = {{5, 5}, {5.001, 5}, {5, 5.001}};
    static const double line3[][2] = {{0, 0}, {1, 0}, {2, 0}};
    static const double point3[][2] = {{1, 1}, {1, 1}, {1, 1}};
    static const double mid_edge[][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
    static const double concave[][2] = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};
    static const double rep_consec[][2] = {{0, 0}, {1, 0}, {1, 0}, {0, 1}};
    static const double rep_close[][2] = {{0, 0}, {1, 0}, {0, 1}, {0, 0}};
    static const double rep_apart[][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 0}, {-1, 1}};
    static const double bowtie[][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    static const double big[][2] = {{-30000, -30000}, {30000, -30000}, {0, 30000}};
    static const double beyond_x[][2] = {{0, 0}, {30001, 0}, {0, 1}};
    static const double beyond_y[][2] = {{0, 0}, {1, 0}, {0, -30001}};
    double nan_v[][2] = {{0, 0}, {1, 0}, {NAN, 1}};
    double inf_v[][2] = {{0, 0}, {INFINITY, 0}, {0, 1}};
    vp_obstacle_t ob;
    int n;
    (void)cm;

    ob = poly_ob(tri, 3);
    want_check("triangle ccw (capacity 3)", &ob, VP_OK);
    ob = poly_ob(tri_cw, 3);
    want_check("triangle cw", &ob, VP_OK);
    ob = poly_ob(tiny, 3);
    want_check("tiny triangle", &ob, VP_OK);
    ob = poly_ob(big, 3);
    want_check("vertices at VP_COORD_MAX", &ob, VP_OK);
    for (n = 3; n <= VP_MAX_POLY_VERTS; ++n) {
        ob = regular_ob(n, 3.0, -2.0, 1.5, 0);
        want_check("regular ccw", &ob, VP_OK);
        ob = regular_ob(n, 3.0, -2.0, 1.5, 1);
        want_check("regular cw", &ob, VP_OK);
    }
    ob = regular_ob(VP_MAX_POLY_VERTS, 0.0, 0.0, 1.0, 0);
    want_check("VP_MAX_POLY_VERTS", &ob, VP_OK);
    ob.n_verts = (uint8_t)(VP_MAX_POLY_VERTS + 1);
    want_check("VP_MAX_POLY_VERTS + 1", &ob, VP_ERR_INVALID);
    ob.n_verts = 255;
    want_check("255 vertices", &ob, VP_ERR_INVALID);
    for (n = 0; n < 3; ++n) {
        ob = poly_ob(tri, n);
        want_check("fewer than 3 vertices", &ob, VP_ERR_INVALID);
    }
    ob = poly_ob(line3, 3);
    want_check("zero area (collinear triangle)", &ob, VP_ERR_INVALID);
    ob = poly_ob(point3, 3);
    want_check("zero area (one point)", &ob, VP_ERR_INVALID);
    ob = poly_ob(mid_edge, 5);
    want_check("collinear consecutive", &ob, VP_ERR_INVALID);
    ob = poly_ob(concave, 5);
    want_check("non-convex", &ob, VP_ERR_INVALID);
    ob = poly_ob(rep_consec, 4);
    want_check("repeated consecutive vertex", &ob, VP_ERR_INVALID);
    ob = poly_ob(rep_close, 4);
    want_check("last vertex repeats first", &ob, VP_ERR_INVALID);
    ob = poly_ob(rep_apart, 5);
    want_check("repeated non-consecutive vertex", &ob, VP_ERR_INVALID);
    ob = poly_ob(bowtie, 4);
    want_check("self-intersecting", &ob, VP_ERR_INVALID);
#if VP_MAX_POLY_VERTS >= 5
    {
        /* pentagram: every turn has the same sign, but it winds twice */
        double star[5][2];
        int i;
        for (i = 0; i < 5; ++i) {
            double a = 2.0 * M_PI * (double)((2 * i) % 5) / 5.0;
            star[i][0] = cos(a);
            star[i][1] = sin(a);
        }
        ob = poly_ob((const double (*)[2])star, 5);
        want_check("pentagram", &ob, VP_ERR_INVALID);
    }
#endif
    ob = poly_ob((const double (*)[2])nan_v, 3);
    want_check("nan vertex", &ob, VP_ERR_INVALID);
    ob = poly_ob((const double (*)[2])inf_v, 3);
    want_check("inf vertex", &ob, VP_ERR_INVALID);
    ob = poly_ob(beyond_x, 3);
    want_check("vertex beyond VP_COORD_MAX (x)", &ob, VP_ERR_RANGE);
    ob = poly_ob(beyond_y, 3);
    want_check("vertex beyond VP_COORD_MAX (y)", &ob, VP_ERR_RANGE);
}

/* ---- smallest enclosing circle --------------------------------------------------------------- */
/* Brute force: every circle through 2 or 3 of the points, the smallest that holds them all. */
static double oracle_mec(const vp_vec2_t *p, size_t n, double *ocx, double *ocy)
{
    double best = INFINITY, bx = (double)p[0].x, by = (double)p[0].y, m = 0.0;
    size_t i, j, k, t;
    for (i = 0; i < n; ++i) {
        m = fmax(m, fmax(fabs((double)p[i].x), fabs((double)p[i].y)));
    }
    if (n == 1) {
        best = 0.0;
    }
    for (i = 0; i < n; ++i) {
        for (j = i + 1; j < n; ++j) {
            for (k = j; k < n; ++k) {
                double ax = (double)p[i].x, ay = (double)p[i].y;
                double ux = (double)p[j].x - ax, uy = (double)p[j].y - ay;
                double cx, cy, r;
                int ok = 1;
                if (k == j) {
                    cx = ax + ux / 2.0;
                    cy = ay + uy / 2.0;
                } else {
                    double vx = (double)p[k].x - ax, vy = (double)p[k].y - ay;
                    double d = 2.0 * (ux * vy - uy * vx);
                    double uu = ux * ux + uy * uy, vv = vx * vx + vy * vy;
                    if (d == 0.0) {
                        continue;
                    }
                    cx = ax + (vy * uu - uy * vv) / d;
                    cy = ay + (ux * vv - vx * uu) / d;
                }
                r = hypot((double)p[i].x - cx, (double)p[i].y - cy);
                if (r >= best) {
                    continue;
                }
                for (t = 0; t < n && ok; ++t) {
                    ok = hypot((double)p[t].x - cx, (double)p[t].y - cy) <= r + 1e-12 * (r + m);
                }
                if (ok) {
                    best = r;
                    bx = cx;
                    by = cy;
                }
            }
        }
    }
    *ocx = bx;
    *ocy = by;
    return best;
}

/* vp_enclosing_circle against the oracle: same radius, every point inside. */
static void check_mec(const vp_vec2_t *p, size_t n, const char *what)
{
    vp_circle_t c;
    double ox, oy, ro, m = 0.0, tol;
    size_t i;
    assert_int_equal(vp_enclosing_circle(p, n, &c), VP_OK);
    ro = oracle_mec(p, n, &ox, &oy);
    for (i = 0; i < n; ++i) {
        m = fmax(m, fmax(fabs((double)p[i].x), fabs((double)p[i].y)));
    }
    tol = tol_of(ro, m);
    if (!(fabs((double)c.r - ro) <= tol)) {
        print_error("%s: n=%zu radius %.17g, oracle %.17g (tol %.3g)\n", what, n, (double)c.r, ro, tol);
        fail();
    }
    for (i = 0; i < n; ++i) {
        double d = dist_d(c.c, p[i]);
        if (!(d <= (double)c.r + tol)) {
            print_error("%s: point %zu at %.17g outside radius %.17g\n", what, i, d, (double)c.r);
            fail();
        }
    }
}

static void test_mec_degenerate(void **state)
{
    (void)state;
    vp_circle_t c = C(7, 7, 7);
    vp_vec2_t p[8] = {{0, 0}};
    vp_vec2_t bad[2];
    double off;

    assert_int_equal(vp_enclosing_circle(p, 0, &c), VP_ERR_INVALID);
    bad[0] = V(0, 0);
    bad[1] = V(NAN, 1);
    assert_int_equal(vp_enclosing_circle(bad, 2, &c), VP_ERR_INVALID);
    bad[1] = V(1, INFINITY);
    assert_int_equal(vp_enclosing_circle(bad, 2, &c), VP_ERR_INVALID);

    /* one point: itself, radius 0 exactly */
    p[0] = V(3.25, -1.5);
    assert_int_equal(vp_enclosing_circle(p, 1, &c), VP_OK);
    assert_true(c.c.x == p[0].x && c.c.y == p[0].y && c.r == 0);
    /* duplicates of one point */
    p[1] = p[0];
    p[2] = p[0];
    assert_int_equal(vp_enclosing_circle(p, 3, &c), VP_OK);
    assert_true(c.c.x == p[0].x && c.c.y == p[0].y && c.r == 0);
    /* two points: the diameter */
    p[0] = V(-1, 2);
    p[1] = V(3, 5);
    assert_int_equal(vp_enclosing_circle(p, 2, &c), VP_OK);
    assert_true(fabs((double)c.c.x - 1.0) <= tol_of(1, 5) && fabs((double)c.c.y - 3.5) <= tol_of(1, 5));
    assert_true(fabs((double)c.r - 2.5) <= tol_of(2.5, 5));
    check_mec(p, 2, "two points");
    /* two points, each repeated */
    p[2] = p[0];
    p[3] = p[1];
    p[4] = p[1];
    check_mec(p, 5, "two points repeated");
    assert_int_equal(vp_enclosing_circle(p, 5, &c), VP_OK);
    assert_true(fabs((double)c.r - 2.5) <= tol_of(2.5, 5));
    /* all collinear: the farthest pair */
    p[0] = V(0, 0);
    p[1] = V(1, 1);
    p[2] = V(3, 3);
    p[3] = V(2, 2);
    p[4] = V(-1, -1);
    p[5] = V(0.5, 0.5);
    assert_int_equal(vp_enclosing_circle(p, 6, &c), VP_OK);
    assert_true(fabs((double)c.c.x - 1.0) <= tol_of(1, 3) && fabs((double)c.c.y - 1.0) <= tol_of(1, 3));
    assert_true(fabs((double)c.r - 2.0 * sqrt(2.0)) <= tol_of(3, 3));
    check_mec(p, 6, "collinear");
    /* square: four cocircular points, and the same far from the origin */
    for (off = 0.0; off < 2000.0; off += 1000.25) {
        p[0] = V(off + 0, -off + 0);
        p[1] = V(off + 1, -off + 0);
        p[2] = V(off + 1, -off + 1);
        p[3] = V(off + 0, -off + 1);
        assert_int_equal(vp_enclosing_circle(p, 4, &c), VP_OK);
        assert_true(fabs((double)c.c.x - (off + 0.5)) <= tol_of(1, off + 1));
        assert_true(fabs((double)c.c.y - (-off + 0.5)) <= tol_of(1, off + 1));
        assert_true(fabs((double)c.r - sqrt(0.5)) <= tol_of(1, off + 1));
        check_mec(p, 4, "square");
    }
    /* obtuse triangle: the longest side is the diameter; acute: the circumcircle */
    p[0] = V(0, 0);
    p[1] = V(10, 0);
    p[2] = V(4, 1);
    assert_int_equal(vp_enclosing_circle(p, 3, &c), VP_OK);
    assert_true(fabs((double)c.r - 5.0) <= tol_of(5, 10));
    p[2] = V(5, 8);
    assert_int_equal(vp_enclosing_circle(p, 3, &c), VP_OK);
    assert_true(fabs((double)c.r - (25.0 + 64.0) / 16.0) <= tol_of(6, 10));
    check_mec(p, 3, "acute");
    /* the input is not modified */
    {
        vp_vec2_t q[4] = {{4, 1}, {0, 0}, {10, 0}, {5, 8}};
        vp_vec2_t copy[4];
        memcpy(copy, q, sizeof q);
        assert_int_equal(vp_enclosing_circle(q, 4, &c), VP_OK);
        assert_memory_equal(copy, q, sizeof q);
    }
}

enum { MEC_RANDOM_MAX = 24 };

static size_t random_points(vp_vec2_t *p, int kind)
{
    size_t n = (size_t)vp_test_randint(1, kind == 6 ? MEC_RANDOM_MAX : 12);
    double s = vp_test_uniform(0.05, 20.0);
    double ox = vp_test_uniform(-50, 50), oy = vp_test_uniform(-50, 50);
    double ang = vp_test_uniform(0, 2.0 * M_PI);
    vp_vec2_t base[3];
    size_t i;
    if (kind == 4) {
        ox = vp_test_uniform(900, 1100) * (vp_test_randint(0, 1) ? 1.0 : -1.0);
        oy = vp_test_uniform(-1100, 1100);
        s = vp_test_uniform(0.1, 5.0);
    }
    for (i = 0; i < 3; ++i) {
        base[i] = V(ox + vp_test_uniform(-s, s), oy + vp_test_uniform(-s, s));
    }
    for (i = 0; i < n; ++i) {
        double a = vp_test_uniform(0, 2.0 * M_PI), t = vp_test_uniform(-s, s);
        switch (kind) {
        case 1: /* on one circle */
            p[i] = V(ox + s * cos(a), oy + s * sin(a));
            break;
        case 2: /* on one line */
            p[i] = V(ox + t * cos(ang), oy + t * sin(ang));
            break;
        case 3: /* duplicates of three points */
            p[i] = base[vp_test_randint(0, 2)];
            break;
        case 5: /* regular polygon vertices, as obstacles give them */
            a = ang + 2.0 * M_PI * (double)i / (double)n;
            p[i] = V(ox + s * cos(a), oy + s * sin(a));
            break;
        default: /* uniform in a square (kind 0, 4 far from the origin, 6 more points) */
            p[i] = V(ox + vp_test_uniform(-s, s), oy + vp_test_uniform(-s, s));
            break;
        }
    }
    return n;
}

static void test_mec_random(void **state)
{
    (void)state;
    vp_vec2_t p[MEC_RANDOM_MAX];
    int it, iters = vp_test_iters(3000);
    for (it = 0; it < iters; ++it) {
        int kind = (int)(it % 7);
        size_t n = random_points(p, kind);
        char what[32];
        snprintf(what, sizeof what, "random kind %d", kind);
        check_mec(p, n, what);
    }
}

static void test_obstacle_circle(void **state)
{
    (void)state;
    static const double sq[][2] = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
    static const double obtuse[][2] = {{0, 0}, {10, 0}, {4, 1}};
    vp_obstacle_t ob = circle_ob(2, 3, 0.75);
    vp_circle_t c = vp_obstacle_circle(&ob);
    assert_true(c.c.x == ob.circle.c.x && c.c.y == ob.circle.c.y && c.r == ob.circle.r);
    ob = poly_ob(sq, 4);
    c = vp_obstacle_circle(&ob);
    assert_true(fabs((double)c.c.x - 2) <= tol_of(1, 3) && fabs((double)c.c.y - 2) <= tol_of(1, 3));
    assert_true(fabs((double)c.r - sqrt(2.0)) <= tol_of(1.5, 3));
    ob = poly_ob(obtuse, 3);
    c = vp_obstacle_circle(&ob);
    assert_true(fabs((double)c.c.x - 5) <= tol_of(5, 10) && fabs((double)c.c.y) <= tol_of(5, 10));
    assert_true(fabs((double)c.r - 5) <= tol_of(5, 10));
    ob = regular_ob(VP_MAX_POLY_VERTS, 1000.0, -1000.0, 0.5, 1);
    c = vp_obstacle_circle(&ob);
    check_mec(ob.verts, VP_MAX_POLY_VERTS, "regular polygon obstacle");
    assert_true(fabs((double)c.r - 0.5) <= tol_of(0.5, 1000));
}

/* ---- vp_circle_enclose2 ---------------------------------------------------------------------- */
static void check_enclose2(vp_circle_t a, vp_circle_t b)
{
    vp_circle_t e = vp_circle_enclose2(a, b);
    vp_circle_t f = vp_circle_enclose2(b, a);
    double d = dist_d(a.c, b.c), ra = (double)a.r, rb = (double)b.r;
    double m = fmax(fmax(fabs((double)a.c.x), fabs((double)a.c.y)), fmax(fabs((double)b.c.x), fabs((double)b.c.y)));
    double want, tol;
    if (d + rb <= ra) {
        want = ra;
    } else if (d + ra <= rb) {
        want = rb;
    } else {
        want = (d + ra + rb) / 2.0;
    }
    tol = tol_of(want, m + want);
    /* containment */
    assert_true(dist_d(e.c, a.c) + ra <= (double)e.r + tol);
    assert_true(dist_d(e.c, b.c) + rb <= (double)e.r + tol);
    /* minimality: no circle holding both is smaller than want, and e is not larger */
    if (!(fabs((double)e.r - want) <= tol)) {
        print_error("enclose2 radius %.17g, want %.17g\n", (double)e.r, want);
        fail();
    }
    /* the argument order does not matter (up to rounding) */
    assert_true(fabs((double)e.r - (double)f.r) <= tol);
    assert_true(dist_d(e.c, f.c) <= tol);
}

static void test_enclose2(void **state)
{
    (void)state;
    vp_circle_t a = C(0, 0, 3), b = C(1, 0, 1), e;
    int it, iters = vp_test_iters(3000);
    /* containment returns the larger circle itself */
    e = vp_circle_enclose2(a, b);
    assert_memory_equal(&e, &a, sizeof e);
    e = vp_circle_enclose2(b, a);
    assert_memory_equal(&e, &a, sizeof e);
    b = C(2, 0, 1); /* internally tangent */
    e = vp_circle_enclose2(b, a);
    assert_memory_equal(&e, &a, sizeof e);
    e = vp_circle_enclose2(a, a); /* identical */
    assert_memory_equal(&e, &a, sizeof e);
    b = C(0, 0, 5); /* concentric */
    e = vp_circle_enclose2(a, b);
    assert_memory_equal(&e, &b, sizeof e);
    /* apart: on the centre line, spanning both far sides */
    a = C(0, 0, 1);
    b = C(10, 0, 2);
    e = vp_circle_enclose2(a, b);
    assert_true(fabs((double)e.c.x - 5.5) <= tol_of(6.5, 10) && fabs((double)e.c.y) <= tol_of(6.5, 10));
    assert_true(fabs((double)e.r - 6.5) <= tol_of(6.5, 10));
    /* a point and a circle */
    a = C(3, 4, 0);
    b = C(0, 0, 1);
    e = vp_circle_enclose2(a, b);
    assert_true(fabs((double)e.r - 3.0) <= tol_of(3, 5));
    check_enclose2(C(0, 0, 1), C(3, 0, 1));
    check_enclose2(C(1000.5, -999.25, 0.3), C(1001.0, -999.0, 0.2));
    for (it = 0; it < iters; ++it) {
        double s = vp_test_uniform(0.01, 100.0), ox = vp_test_uniform(-1000, 1000);
        double oy = vp_test_uniform(-1000, 1000);
        a = C(ox + vp_test_uniform(-s, s), oy + vp_test_uniform(-s, s), vp_test_uniform(0, s));
        b = C(ox + vp_test_uniform(-s, s), oy + vp_test_uniform(-s, s), vp_test_uniform(0, s));
        if (it % 5 == 0) {
            b.c = a.c; /* concentric */
        }
        check_enclose2(a, b);
    }
}

/* ---- distances ------------------------------------------------------------------------------- */
static double oracle_seg(vp_vec2_t a, vp_vec2_t b, vp_vec2_t p, int samples, double *spacing)
{
    double best = INFINITY;
    int j;
    for (j = 0; j <= samples; ++j) {
        double t = (double)j / (double)samples;
        double x = (double)a.x + t * ((double)b.x - (double)a.x);
        double y = (double)a.y + t * ((double)b.y - (double)a.y);
        best = fmin(best, hypot((double)p.x - x, (double)p.y - y));
    }
    *spacing = dist_d(a, b) / (double)samples;
    return best;
}

/* Sampled boundary distance, sign by an even-odd ray cast (polygons) or the radius (circles). */
static double oracle_distance(const vp_obstacle_t *ob, vp_vec2_t p, double *err)
{
    double best = INFINITY, sp, px = (double)p.x, py = (double)p.y;
    int i, n = ob->n_verts, inside = 0;
    *err = 0.0;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        const int S = 4096;
        double cx = (double)ob->circle.c.x, cy = (double)ob->circle.c.y, r = (double)ob->circle.r;
        for (i = 0; i < S; ++i) {
            double a = 2.0 * M_PI * (double)i / (double)S;
            best = fmin(best, hypot(px - (cx + r * cos(a)), py - (cy + r * sin(a))));
        }
        *err = M_PI * r / (double)S;
        return hypot(px - cx, py - cy) < r ? -best : best;
    }
    for (i = 0; i < n; ++i) {
        vp_vec2_t a = ob->verts[i], b = ob->verts[(i + 1) % n];
        double ay = (double)a.y, by = (double)b.y;
        best = fmin(best, oracle_seg(a, b, p, 512, &sp));
        *err = fmax(*err, sp / 2.0);
        if ((ay > py) != (by > py)) {
            double x = (double)a.x + (py - ay) * ((double)b.x - (double)a.x) / (by - ay);
            if (px < x) {
                inside = !inside;
            }
        }
    }
    return inside ? -best : best;
}

static void check_distance(const vp_obstacle_t *ob, vp_vec2_t p, double size, double m)
{
    double err, want = oracle_distance(ob, p, &err);
    double got = (double)vp_obstacle_distance(ob, p);
    double tol = err + tol_of(size, m);
    if (!(fabs(got - want) <= tol)) {
        print_error("distance at (%.9g, %.9g): %.17g, oracle %.17g (tol %.3g)\n", (double)p.x, (double)p.y,
                    got, want, tol);
        fail();
    }
}

static void test_distance_exact(void **state)
{
    (void)state;
    static const double sq[][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    static const double sq_cw[][2] = {{0, 0}, {0, 2}, {2, 2}, {2, 0}};
    vp_obstacle_t ob = circle_ob(0, 0, 1);
    int k;
    assert_true(fabs((double)vp_obstacle_distance(&ob, V(0, 0)) + 1.0) <= tol_of(1, 1));
    assert_true(fabs((double)vp_obstacle_distance(&ob, V(3, 4)) - 4.0) <= tol_of(5, 5));
    assert_true(fabs((double)vp_obstacle_distance(&ob, V(0.6, 0.8))) <= tol_of(1, 1));
    assert_true(vp_obstacle_distance(&ob, V(0.5, 0)) < 0);
    for (k = 0; k < 2; ++k) {
        ob = poly_ob(k ? sq_cw : sq, 4);
        assert_true(fabs((double)vp_obstacle_distance(&ob, V(1, 1)) + 1.0) <= tol_of(1, 2));
        assert_true(fabs((double)vp_obstacle_distance(&ob, V(1, 0.5)) + 0.5) <= tol_of(1, 2));
        assert_true(fabs((double)vp_obstacle_distance(&ob, V(3, 1)) - 1.0) <= tol_of(1, 3));
        assert_true(fabs((double)vp_obstacle_distance(&ob, V(3, 3)) - sqrt(2.0)) <= tol_of(2, 3));
        assert_true(fabs((double)vp_obstacle_distance(&ob, V(-3, -4)) - 5.0) <= tol_of(5, 4));
        assert_true(vp_obstacle_distance(&ob, V(2, 2)) <= 0); /* a vertex */
        assert_true(vp_obstacle_distance(&ob, V(1, 2)) <= 0); /* on an edge */
        assert_true(vp_obstacle_distance(&ob, V(1, 2.001)) > 0);
        assert_true(vp_obstacle_distance(&ob, V(1, 1.999)) < 0);
    }
    /* segment */
    assert_true(fabs((double)vp_segment_point_distance(V(0, 0), V(4, 0), V(2, 3)) - 3.0) <= tol_of(3, 4));
    assert_true(fabs((double)vp_segment_point_distance(V(0, 0), V(4, 0), V(7, 4)) - 5.0) <= tol_of(5, 7));
    assert_true(fabs((double)vp_segment_point_distance(V(0, 0), V(4, 0), V(-3, -4)) - 5.0) <= tol_of(5, 4));
    assert_true(fabs((double)vp_segment_point_distance(V(1, 1), V(1, 1), V(4, 5)) - 5.0) <= tol_of(5, 5));
    assert_true(vp_segment_point_distance(V(0, 0), V(4, 4), V(2, 2)) == 0);
}

static void test_distance_random(void **state)
{
    (void)state;
    int it, iters = vp_test_iters(400), skipped = 0;
    for (it = 0; it < iters; ++it) {
        vp_obstacle_t ob;
        double cx = vp_test_uniform(-100, 100), cy = vp_test_uniform(-100, 100);
        double s = vp_test_uniform(0.2, 10), m;
        int q;
        if (it % 4 == 0) {
            ob = circle_ob(cx, cy, s);
        } else {
            /* convex polygon: sorted angles on an ellipse, rotated, either orientation */
            int n = (int)vp_test_randint(3, VP_MAX_POLY_VERTS), i, j;
            double ang[VP_MAX_POLY_VERTS], ea = s, eb = s * vp_test_uniform(0.3, 1.0);
            double rot = vp_test_uniform(0, 2 * M_PI);
            int cw = (int)vp_test_randint(0, 1);
            for (i = 0; i < n; ++i) {
                ang[i] = vp_test_uniform(0, 2 * M_PI);
            }
            for (i = 1; i < n; ++i) { /* insertion sort */
                double t = ang[i];
                for (j = i; j > 0 && ang[j - 1] > t; --j) {
                    ang[j] = ang[j - 1];
                }
                ang[j] = t;
            }
            memset(&ob, 0, sizeof ob);
            ob.shape = VP_SHAPE_POLYGON;
            ob.n_verts = (uint8_t)n;
            for (i = 0; i < n; ++i) {
                double a = ang[cw ? n - 1 - i : i];
                double x = ea * cos(a), y = eb * sin(a);
                ob.verts[i] = V(cx + x * cos(rot) - y * sin(rot), cy + x * sin(rot) + y * cos(rot));
            }
            if (vp_obstacle_check(&ob) != VP_OK) {
                skipped++;
                continue;
            }
        }
        m = fmax(fabs(cx), fabs(cy)) + 3.0 * s;
        for (q = 0; q < 40; ++q) {
            vp_vec2_t p = V(cx + vp_test_uniform(-2.0 * s, 2.0 * s), cy + vp_test_uniform(-2.0 * s, 2.0 * s));
            check_distance(&ob, p, 3.0 * s, m);
        }
        if (ob.shape == VP_SHAPE_POLYGON) {
            for (q = 0; q < ob.n_verts; ++q) { /* the vertices themselves: distance 0 */
                check_distance(&ob, ob.verts[q], 3.0 * s, m);
            }
        }
    }
    assert_true(skipped < iters / 4 + 1);
}

static void test_segment_random(void **state)
{
    (void)state;
    int it, iters = vp_test_iters(2000);
    for (it = 0; it < iters; ++it) {
        double s = vp_test_uniform(0.01, 50), sp;
        vp_vec2_t a = V(vp_test_uniform(-s, s), vp_test_uniform(-s, s));
        vp_vec2_t b = it % 10 == 0 ? a : V(vp_test_uniform(-s, s), vp_test_uniform(-s, s));
        vp_vec2_t p = V(vp_test_uniform(-2 * s, 2 * s), vp_test_uniform(-2 * s, 2 * s));
        double want = oracle_seg(a, b, p, 4096, &sp);
        double got = (double)vp_segment_point_distance(a, b, p);
        assert_true(fabs(got - want) <= sp / 2.0 + tol_of(4 * s, 2 * s));
    }
}

/* ---- distances beside long slivers (fuzz G17, G23: false VP_ERR_COLLISION) ---------------------- */
/* Unit roundoff of vp_real. */
#define REAL_U (REAL_EPS / 2.0)

/* Long double oracle of one edge seen from p, from the end nearer p (the exact side and projection do
 * not depend on the end; from the far end a long double side of a 42 km edge would be off by more than
 * the double build's bound): the segment distance, and *line = the signed distance to the edge's line,
 * > 0 on the right of a->b (outside a counter-clockwise polygon), *rho = p's distance to that end. */
static long double ld_edge(vp_vec2_t a, vp_vec2_t b, vp_vec2_t p, long double *line, long double *rho)
{
    long double ex = (long double)b.x - a.x, ey = (long double)b.y - a.y;
    long double ax = (long double)p.x - a.x, ay = (long double)p.y - a.y;
    long double bx = (long double)p.x - b.x, by = (long double)p.y - b.y;
    long double l = sqrtl(ex * ex + ey * ey), da = sqrtl(ax * ax + ay * ay), db = sqrtl(bx * bx + by * by);
    long double wx = da <= db ? ax : bx, wy = da <= db ? ay : by, t;
    *rho = da <= db ? da : db;
    *line = -(ex * wy - ey * wx) / l;
    t = (ax * ex + ay * ey) / (l * l); /* only its sign and whether it passes 1 matter */
    if (t <= 0.0L) return da;
    if (t >= 1.0L) return db;
    return fabsl(*line);
}

/* vp_obstacle_distance against the long double oracle, within the bound of vp_circles.c's head:
 * 80 u rho, rho over the edges that may attain the least distance or the largest line distance as
 * computed (each value within 16 u rho_i of exact). Returns the error in units of u * rho. */
static double check_sliver_distance(const vp_obstacle_t *ob, vp_vec2_t p)
{
    long double seg[VP_MAX_POLY_VERTS], line[VP_MAX_POLY_VERTS], rho[VP_MAX_POLY_VERTS];
    long double mseg = INFINITY, mline = -INFINITY, dseg = 0, dline = 0, r = 0, want, o;
    const vp_vec2_t *v = ob->verts;
    int i, n = ob->n_verts;
    double got = (double)vp_obstacle_distance(ob, p), tol;
    o = ((long double)v[1].x - v[0].x) * ((long double)v[2].y - v[1].y) -
        ((long double)v[1].y - v[0].y) * ((long double)v[2].x - v[1].x);
    for (i = 0; i < n; ++i) {
        seg[i] = ld_edge(v[i], v[(i + 1) % n], p, &line[i], &rho[i]);
        if (o < 0) line[i] = -line[i];
        if (seg[i] < mseg) { mseg = seg[i]; dseg = 16.0L * REAL_U * rho[i]; }
        if (line[i] > mline) { mline = line[i]; dline = 16.0L * REAL_U * rho[i]; }
    }
    for (i = 0; i < n; ++i) {
        long double d = 16.0L * REAL_U * rho[i];
        if ((seg[i] - d <= mseg + dseg || line[i] + d >= mline - dline) && rho[i] > r) r = rho[i];
    }
    want = mline <= 0 ? mline : mseg;
    /* the library's bound, plus the oracle's own rounding: where long double is no wider than double
     * (Arm targets) the oracle is computed in the library's precision, a few ulps of the coordinates */
    {
        long double mag = fabsl((long double)p.x) + fabsl((long double)p.y);
        for (i = 0; i < n; ++i) {
            long double m = fabsl((long double)v[i].x) + fabsl((long double)v[i].y);
            if (m > mag) mag = m;
        }
        tol = (double)(80.0L * REAL_U * r + 64.0L * LDBL_EPSILON * (r + mag));
        /* and where the oracle's own line distance is within its rounding of 0 (a sliver thinner than
         * long double resolves: only where long double is double), it cannot say inside or outside:
         * either answer is accepted */
        if (fabsl(mline) <= 64.0L * LDBL_EPSILON * (r + mag) && fabs(got - (double)mseg) <= tol) {
            want = mseg;
        }
    }
    if (!(fabs(got - (double)want) <= tol)) {
        print_error("sliver distance at (%a, %a): %.17g, oracle %.17Lg (tol %.3g, rho %.3Lg)\n", (double)p.x,
                    (double)p.y, got, want, tol, r);
        for (i = 0; i < n; ++i) print_error("  vertex (%a, %a)\n", (double)v[i].x, (double)v[i].y);
        fail();
    }
    return r > 0 ? fabs(got - (double)want) / (double)(REAL_U * r) : 0.0;
}

static vp_obstacle_t tri_ob(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c)
{
    vp_obstacle_t ob;
    memset(&ob, 0, sizeof ob);
    ob.id = 3;
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = 3;
    ob.verts[0] = a;
    ob.verts[1] = b;
    ob.verts[2] = c;
    return ob;
}

/* Cause 1 (fuzz G17, G23, and bf9f0523 & co.): a side computed from the far end of a 42 km edge. p is
 * 0.088 m beyond the tip T of the sliver A T B, on the outer side of edge A->T by eps = ulp(30000) / 8
 * only, and inside its other two sides; from A, p - A rounds to a point of the line A T and the side is
 * 0: "inside every side", the distance was -0.088. B is offset so that p stays inside T->B (1 m float,
 * 1e-7 m double). */
static void regress_polygon_side_from_far_vertex(void **state)
{
    double eps = 30000.0 * REAL_EPS / 8.0;
#ifdef VP_REAL_FLOAT
    double off = 1.0;
#else
    double off = 1e-7;
#endif
    vp_vec2_t A = V(-30000, -30000), T = V(0, 0), B = V(-30000, -30000 + off), p = V(0.0625, 0.0625 - eps);
    vp_obstacle_t ob = tri_ob(A, T, B);
    double want = dist_d(T, p);
    (void)state;
    assert_int_equal(vp_obstacle_check(&ob), VP_OK);
    assert_true(fabs((double)vp_obstacle_distance(&ob, p) - want) <= 80.0 * REAL_U * want);
    (void)check_sliver_distance(&ob, p);
    /* the polygon of fuzz artifact bf9f0523 (a 10 m workspace, robot 0.25 m): its goal, 5.74 m away */
    ob = tri_ob(V(-29998.82421875, -29998.82421875), V(9.9999999747524271e-07, 9.9999999747524271e-07),
                V(-29645.92578125, -29645.865234375));
    assert_int_equal(vp_obstacle_check(&ob), VP_OK);
    assert_true(vp_obstacle_distance(&ob, V(9.5001144409179688, 9.4999618530273438)) > 5.7);
    assert_true(vp_obstacle_distance(&ob, V(0.50003814697265625, 0.50003814697265625)) > 0.7);
}

/* The same far-end side in vp_obstacle_segment_distance's crossing test: the segment a b lies beyond the
 * tip T of regress_polygon_side_from_far_vertex's sliver, both ends on the outer side of A->T by eps or
 * less, its line crossing the axis 0.27 m inside the sliver (so it separates A and T). From A the side
 * of a was 0, which the crossing test takes for "a on the line": the distance was 0 (a false contact). */
static void regress_segment_side_from_far_vertex(void **state)
{
    double eps = 30000.0 * REAL_EPS / 8.0;
#ifdef VP_REAL_FLOAT
    double off = 1.0;
#else
    double off = 1e-7;
#endif
    vp_vec2_t T = V(0, 0), a = V(0.0625, 0.0625 - eps), b = V(0.03125, 0.03125 - 0.875 * eps);
    vp_obstacle_t ob = tri_ob(V(-30000, -30000), T, V(-30000, -30000 + off));
    double want = dist_d(T, b), got = (double)vp_obstacle_segment_distance(&ob, a, b);
    (void)state;
    assert_int_equal(vp_obstacle_check(&ob), VP_OK);
    if (!(fabs(got - want) <= 80.0 * REAL_U * dist_d(T, a))) {
        print_error("segment distance %.17g, want %.17g\n", got, want);
        fail();
    }
    got = (double)vp_obstacle_segment_distance(&ob, b, a);
    assert_true(fabs(got - want) <= 80.0 * REAL_U * dist_d(T, a));
}

/* Cause 2: inside by the signs of the sides alone, beyond the tip of a sliver thinner than the rounding
 * (its angle below u; check_polygon accepts it). T = (0, 0), A = (-30000, -30000), B a few ulps off the
 * line T A; p about 2 m beyond T: every side, even from the near end, has p inside, and the distance
 * was -2.1 m. Found by a search over such slivers, one per number type. */
static void regress_sliver_tip_sign_rule(void **state)
{
#ifdef VP_REAL_FLOAT
    vp_vec2_t B = V(-0x1.ee8p+13, -0x1.ee7ffep+13), p = V(0x1.7bb656p+0, 0x1.7bb656p+0);
#else
    vp_vec2_t B = V(-0x1.b928p+13, -0x1.b927ffffffffep+13), p = V(0x1.797c517be39c8p+0, 0x1.797c517be39c7p+0);
#endif
    vp_vec2_t T = V(0, 0);
    vp_obstacle_t ob = tri_ob(T, V(-30000, -30000), B);
    double want = dist_d(T, p);
    (void)state;
    assert_int_equal(vp_obstacle_check(&ob), VP_OK);
    assert_true(fabs((double)vp_obstacle_distance(&ob, p) - want) <= 80.0 * REAL_U * want);
    (void)check_sliver_distance(&ob, p);
}

/* The bound on random slivers: a tip within 1 mm of the origin, far vertices 5 to 30 km away, some
 * thinner than the rounding, a fourth vertex sometimes; points in [-2, 2]^2, on the axis beyond the tip
 * (1 mm to 1 km) and beside the long sides. */
static void test_distance_sliver_random(void **state)
{
    int it, iters = vp_test_iters(3000), used = 0;
    double worst = 0.0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_obstacle_t ob;
        double ang = vp_test_uniform(0, 2 * M_PI), L = vp_test_uniform(5000, 30000), L2, wid, c, s;
        double tx = vp_test_uniform(-1e-3, 1e-3), ty = vp_test_uniform(-1e-3, 1e-3);
        int q, kind = it % 3;
        c = cos(ang);
        s = sin(ang);
        L2 = L * vp_test_uniform(0.3, 1.0);
        wid = kind == 0 ? vp_test_uniform(1, 20) * 30000.0 * REAL_EPS : L2 * vp_test_uniform(1e-6, 1e-2);
        memset(&ob, 0, sizeof ob);
        ob.shape = VP_SHAPE_POLYGON;
        ob.n_verts = kind == 2 ? 4 : 3;
        ob.verts[0] = V(tx, ty);
        ob.verts[1] = V(tx + L * c, ty + L * s);
        if (kind == 2) {
            ob.verts[2] = V(tx + L * c - 0.5 * wid * s, ty + L * s + 0.5 * wid * c);
            ob.verts[3] = V(tx + L2 * c - wid * s, ty + L2 * s + wid * c);
        } else {
            ob.verts[2] = V(tx + L2 * c - wid * s, ty + L2 * s + wid * c);
        }
        if (vp_obstacle_check(&ob) != VP_OK) {
            continue;
        }
        used++;
        for (q = 0; q < 20; ++q) {
            vp_vec2_t p;
            double D = pow(10.0, vp_test_uniform(-3, 3)), side = vp_test_uniform(-1, 1) * D * 1e-3;
            if (q < 8) {
                p = V(vp_test_uniform(-2, 2), vp_test_uniform(-2, 2));
            } else if (q < 14) {
                p = V(tx - D * c - side * s, ty - D * s + side * c); /* beyond the tip */
            } else {
                p = V(tx + D * c - side * s, ty + D * s + side * c); /* beside the long sides */
            }
            worst = fmax(worst, check_sliver_distance(&ob, p));
        }
    }
    print_message("slivers: %d of %d accepted, worst error %.3g u rho (bound 80)\n", used, iters, worst);
    assert_true(used > iters / 4);
}

/* ---- merge ----------------------------------------------------------------------------------- */
enum { MERGE_MAX = 320 };

typedef struct {
    vp_circle_t out[MERGE_MAX + 1];
    vp_idx_t group[MERGE_MAX + 1];
    vp_idx_t scratch[2 * MERGE_MAX + 2];
    vp_idx_t n_out;
} merge_res_t;

static const vp_idx_t CANARY = (vp_idx_t)0xA5A5u;

/* vp_merge_circles with exactly n / 2n entries and canaries right after them. */
static vp_err_t run_merge(const vp_circle_t *in, vp_idx_t n, vp_real inflate, merge_res_t *res)
{
    vp_circle_t canary_c = C(12345.0, -678.0, 9.0);
    vp_err_t err;
    assert_true(n <= MERGE_MAX);
    res->out[n] = canary_c;
    res->group[n] = CANARY;
    res->scratch[2 * n] = CANARY;
    res->scratch[2 * n + 1] = CANARY;
    res->n_out = CANARY;
    err = vp_merge_circles(in, n, inflate, res->out, &res->n_out, res->group, res->scratch);
    assert_memory_equal(&res->out[n], &canary_c, sizeof canary_c);
    assert_int_equal(res->group[n], CANARY);
    assert_int_equal(res->scratch[2 * n], CANARY);
    assert_int_equal(res->scratch[2 * n + 1], CANARY);
    return err;
}

/* The contract's touch test, in vp_real as the library evaluates it. */
static int touch(vp_circle_t a, vp_circle_t b, vp_real inflate)
{
    vp_real s = (a.r + b.r) + (vp_real)2 * inflate;
    vp_real dx = b.c.x - a.c.x, dy = b.c.y - a.c.y;
    return dx * dx + dy * dy <= s * s;
}

static int canon_less(vp_circle_t a, vp_circle_t b)
{
    if (a.r != b.r) {
        return a.r > b.r;
    }
    if (a.c.x != b.c.x) {
        return a.c.x < b.c.x;
    }
    return a.c.y < b.c.y;
}

/* Reference merge, naively: every pass joins the components of the all-pairs touch graph of the
 * current circles; a component's circle is the enclose2 fold of its circles in canonical order
 * (radius descending, x, y). Output numbered by smallest input index. */
static vp_idx_t ref_merge(const vp_circle_t *in, vp_idx_t n, vp_real inflate, vp_circle_t *out, vp_idx_t *group)
{
    static vp_circle_t cur[MERGE_MAX];
    static int comp[MERGE_MAX], of[MERGE_MAX], order[MERGE_MAX], label[MERGE_MAX];
    int m = n, i, j, k, pass;
    vp_idx_t n_out = 0;
    for (i = 0; i < (int)n; ++i) {
        cur[i] = in[i];
        of[i] = i; /* input i is in current circle of[i] */
    }
    for (pass = 0; pass <= (int)n; ++pass) {
        int changed = 0, n_comp = 0;
        for (i = 0; i < m; ++i) {
            comp[i] = i;
        }
        for (i = 0; i < m; ++i) { /* label propagation until stable */
            for (j = 0; j < m; ++j) {
                if (i != j && comp[i] != comp[j] && touch(cur[i], cur[j], inflate)) {
                    int from = comp[i] > comp[j] ? comp[i] : comp[j];
                    int to = comp[i] < comp[j] ? comp[i] : comp[j];
                    for (k = 0; k < m; ++k) {
                        if (comp[k] == from) {
                            comp[k] = to;
                        }
                    }
                    changed = 1;
                }
            }
        }
        if (!changed) {
            break;
        }
        /* canonical order of the current circles (insertion sort) */
        for (i = 0; i < m; ++i) {
            order[i] = i;
        }
        for (i = 1; i < m; ++i) {
            int t = order[i];
            for (j = i; j > 0 && canon_less(cur[t], cur[order[j - 1]]); --j) {
                order[j] = order[j - 1];
            }
            order[j] = t;
        }
        {
            static vp_circle_t next[MERGE_MAX];
            static int newidx[MERGE_MAX], have[MERGE_MAX];
            for (i = 0; i < m; ++i) {
                have[i] = -1;
            }
            for (i = 0; i < m; ++i) {
                int g = order[i], c = comp[g];
                if (have[c] < 0) {
                    have[c] = n_comp;
                    next[n_comp] = cur[g];
                    n_comp++;
                } else {
                    next[have[c]] = vp_circle_enclose2(next[have[c]], cur[g]);
                }
            }
            for (i = 0; i < m; ++i) {
                newidx[i] = have[comp[i]];
            }
            for (i = 0; i < (int)n; ++i) {
                of[i] = newidx[of[i]];
            }
            for (i = 0; i < n_comp; ++i) {
                cur[i] = next[i];
            }
            m = n_comp;
        }
    }
    for (i = 0; i < m; ++i) {
        label[i] = -1;
    }
    for (i = 0; i < (int)n; ++i) {
        if (label[of[i]] < 0) {
            label[of[i]] = n_out;
            out[n_out] = cur[of[i]];
            n_out++;
        }
        group[i] = (vp_idx_t)label[of[i]];
    }
    return n_out;
}

/* The properties the user cares about, from the contract alone. */
static void check_merge_props(const vp_circle_t *in, vp_idx_t n, vp_real inflate, const merge_res_t *res)
{
    vp_idx_t i, j, next = 0;
    double m = 0.0;
    assert_true(res->n_out <= n);
    assert_true(n == 0 || res->n_out >= 1);
    for (i = 0; i < n; ++i) {
        m = fmax(m, fmax(fabs((double)in[i].c.x), fabs((double)in[i].c.y)) + (double)in[i].r);
    }
    m += 2.0 * (double)inflate;
    /* group[] numbered by first appearance = ordered by smallest input index, every output used */
    for (i = 0; i < n; ++i) {
        vp_idx_t g = res->group[i];
        assert_true(g < res->n_out);
        assert_true(g <= next);
        if (g == next) {
            next++;
        }
    }
    assert_int_equal(next, res->n_out);
    /* every input circle inside its output circle; a group of one is the input itself */
    for (i = 0; i < n; ++i) {
        vp_circle_t o = res->out[res->group[i]];
        int alone = 1;
        assert_true(dist_d(in[i].c, o.c) + (double)in[i].r <= (double)o.r + tol_of((double)o.r, m));
        for (j = 0; j < n; ++j) {
            if (j != i && res->group[j] == res->group[i]) {
                alone = 0;
            }
        }
        if (alone) {
            assert_memory_equal(&o, &in[i], sizeof o);
        }
    }
    /* no two outputs overlap or touch when inflated */
    for (i = 0; i < res->n_out; ++i) {
        for (j = (vp_idx_t)(i + 1); j < res->n_out; ++j) {
            double s = (double)res->out[i].r + (double)res->out[j].r + 2.0 * (double)inflate;
            double d = dist_d(res->out[i].c, res->out[j].c);
            if (!(d > s - tol_of(s, m))) {
                print_error("outputs %u and %u overlap: distance %.17g, radii+2*inflate %.17g\n", (unsigned)i,
                            (unsigned)j, d, s);
                fail();
            }
        }
    }
}

static void check_merge_ref(const vp_circle_t *in, vp_idx_t n, vp_real inflate, const merge_res_t *res)
{
    static vp_circle_t rout[MERGE_MAX];
    static vp_idx_t rgroup[MERGE_MAX];
    vp_idx_t i, rn = ref_merge(in, n, inflate, rout, rgroup);
    assert_int_equal(res->n_out, rn);
    for (i = 0; i < n; ++i) {
        assert_int_equal(res->group[i], rgroup[i]);
    }
    for (i = 0; i < rn; ++i) {
        assert_true(res->out[i].c.x == rout[i].c.x && res->out[i].c.y == rout[i].c.y && res->out[i].r == rout[i].r);
    }
}

/* Full check of one input: contract properties, the reference, and a permuted input giving the same
 * partition and the same circles bit for bit. */
static void check_merge_all(const vp_circle_t *in, vp_idx_t n, vp_real inflate, merge_res_t *res)
{
    static merge_res_t res2;
    static vp_circle_t perm_in[MERGE_MAX];
    static vp_idx_t perm[MERGE_MAX], map[MERGE_MAX];
    vp_idx_t i;
    assert_int_equal(run_merge(in, n, inflate, res), VP_OK);
    check_merge_props(in, n, inflate, res);
    check_merge_ref(in, n, inflate, res);
    for (i = 0; i < n; ++i) {
        perm[i] = i;
    }
    for (i = n; i > 1; --i) {
        vp_idx_t j = (vp_idx_t)vp_test_randint(0, i - 1), t = perm[i - 1];
        perm[i - 1] = perm[j];
        perm[j] = t;
    }
    for (i = 0; i < n; ++i) {
        perm_in[i] = in[perm[i]];
        map[i] = VP_NONE;
    }
    assert_int_equal(run_merge(perm_in, n, inflate, &res2), VP_OK);
    assert_int_equal(res2.n_out, res->n_out);
    for (i = 0; i < n; ++i) {
        vp_idx_t g1 = res->group[perm[i]], g2 = res2.group[i];
        const vp_circle_t *c1 = &res->out[g1], *c2 = &res2.out[g2];
        if (map[g1] == VP_NONE) {
            map[g1] = g2;
        }
        assert_int_equal(map[g1], g2);
        assert_true(c1->c.x == c2->c.x && c1->c.y == c2->c.y && c1->r == c2->r);
    }
}

static merge_res_t g_res;

static void test_merge_errors(void **state)
{
    (void)state;
    vp_circle_t in[2] = {C(0, 0, 1), C(5, 0, 1)};
    assert_int_equal(run_merge(in, 2, (vp_real)-0.1, &g_res), VP_ERR_INVALID);
    assert_int_equal(run_merge(in, 2, (vp_real)NAN, &g_res), VP_ERR_INVALID);
    assert_int_equal(run_merge(in, 2, (vp_real)INFINITY, &g_res), VP_ERR_INVALID);
    assert_int_equal(run_merge(in, 0, (vp_real)-1, &g_res), VP_ERR_INVALID);
    in[1].r = (vp_real)NAN;
    assert_int_equal(run_merge(in, 2, 0, &g_res), VP_ERR_INVALID);
    in[1] = C(5, 0, -1);
    assert_int_equal(run_merge(in, 2, 0, &g_res), VP_ERR_INVALID);
    in[1] = C(INFINITY, 0, 1);
    assert_int_equal(run_merge(in, 2, 0, &g_res), VP_ERR_INVALID);
    /* capacity 0 and 1 */
    assert_int_equal(run_merge(in, 0, 0, &g_res), VP_OK);
    assert_int_equal(g_res.n_out, 0);
    assert_int_equal(run_merge(in, 1, 0, &g_res), VP_OK);
    assert_int_equal(g_res.n_out, 1);
    assert_int_equal(g_res.group[0], 0);
    assert_memory_equal(&g_res.out[0], &in[0], sizeof in[0]);
}

static void test_merge_none(void **state)
{
    (void)state;
    vp_circle_t in[4] = {C(0, 0, 1), C(10, 0, 1), C(0, 10, 2), C(-10, -10, 0)};
    vp_idx_t i;
    check_merge_all(in, 4, (vp_real)0.5, &g_res);
    assert_int_equal(g_res.n_out, 4);
    for (i = 0; i < 4; ++i) {
        assert_int_equal(g_res.group[i], i);
        assert_memory_equal(&g_res.out[i], &in[i], sizeof in[i]);
    }
}

static void test_merge_touch_exact(void **state)
{
    (void)state;
    vp_circle_t in[2];
    vp_circle_t e;
    /* |c1 - c2| == r1 + r2 + 2*inflate exactly (all values exact in float and double) */
    in[0] = C(0, 0, 1);
    in[1] = C(3, 0, 1);
    check_merge_all(in, 2, (vp_real)0.5, &g_res);
    assert_int_equal(g_res.n_out, 1);
    e = vp_circle_enclose2(in[0], in[1]);
    assert_true(fabs((double)g_res.out[0].c.x - 1.5) <= tol_of(2.5, 3) && fabs((double)g_res.out[0].r - 2.5) <= tol_of(2.5, 3));
    assert_memory_equal(&g_res.out[0], &e, sizeof e);
    /* diagonal 3-4-5 */
    in[0] = C(0, 0, 1);
    in[1] = C(3, 4, 1.5);
    check_merge_all(in, 2, (vp_real)1.25, &g_res);
    assert_int_equal(g_res.n_out, 1);
    /* touching without inflation */
    in[1] = C(2, 0, 1);
    check_merge_all(in, 2, 0, &g_res);
    assert_int_equal(g_res.n_out, 1);
    /* one ulp further apart: no merge */
    in[1] = C(3, 0, 1);
#ifdef VP_REAL_FLOAT
    in[1].c.x = nextafterf(3.0f, 4.0f);
#else
    in[1].c.x = nextafter(3.0, 4.0);
#endif
    check_merge_all(in, 2, (vp_real)0.5, &g_res);
    assert_int_equal(g_res.n_out, 2);
    /* equal points (radius 0, no inflation) touch */
    in[0] = C(1, 1, 0);
    in[1] = C(1, 1, 0);
    check_merge_all(in, 2, 0, &g_res);
    assert_int_equal(g_res.n_out, 1);
    assert_true(g_res.out[0].r == 0);
}

static void test_merge_chain(void **state)
{
    (void)state;
    /* A touches B; the merged AB touches C, which touches neither A nor B */
    vp_circle_t in[3] = {C(0, 0, 1), C(2, 0, 1), C(1, 2.9, 1)};
    vp_circle_t ab = vp_circle_enclose2(in[0], in[1]);
    assert_true(touch(in[0], in[1], 0) && !touch(in[0], in[2], 0) && !touch(in[1], in[2], 0));
    assert_true(touch(ab, in[2], 0));
    check_merge_all(in, 3, 0, &g_res);
    assert_int_equal(g_res.n_out, 1);
    /* the same inputs listed C first */
    {
        vp_circle_t in2[3] = {in[2], in[0], in[1]};
        check_merge_all(in2, 3, 0, &g_res);
        assert_int_equal(g_res.n_out, 1);
    }
}

static void test_merge_new_overlap_behind(void **state)
{
    (void)state;
    /* D lies left of A and B in the sweep (smaller x - r), touches neither, but touches the merged AB,
     * so a later pass has to go back to it. E is far away and stays alone. */
    vp_circle_t a = C(10, 0, 1), b = C(12, 0, 1), d = C(9.6, 2.5, 1), e = C(30, 30, 1);
    vp_circle_t in[4] = {a, e, d, b};
    vp_circle_t ab = vp_circle_enclose2(a, b);
    assert_true((double)d.c.x - (double)d.r < (double)a.c.x - (double)a.r);
    assert_true(touch(a, b, 0) && !touch(d, a, 0) && !touch(d, b, 0) && touch(ab, d, 0));
    check_merge_all(in, 4, 0, &g_res);
    assert_int_equal(g_res.n_out, 2);
    assert_int_equal(g_res.group[0], 0);
    assert_int_equal(g_res.group[1], 1);
    assert_int_equal(g_res.group[2], 0);
    assert_int_equal(g_res.group[3], 0);
    assert_memory_equal(&g_res.out[1], &e, sizeof e);
}

/* A chain built so that each circle only touches the merged circle of all before it: one more pass
 * for each link. */
static void test_merge_cascade(void **state)
{
    (void)state;
    static vp_circle_t in[40];
    static vp_circle_t rout[MERGE_MAX];
    static vp_idx_t rgroup[MERGE_MAX];
    vp_idx_t n = 2, i;
    int tries;
    in[0] = C(0, 0, 1);
    in[1] = C(2, 0, 1);
    while (n < 40) {
        vp_circle_t m, cand;
        int placed = 0;
        assert_int_equal(ref_merge(in, n, 0, rout, rgroup), 1);
        m = rout[0];
        for (tries = 0; tries < 64 && !placed; ++tries) {
            double a = 2.399963 * (double)(n * 7 + tries), rr = 0.2 + 0.3 * (double)m.r;
            double dd = (double)m.r + 0.6 * rr;
            cand = C((double)m.c.x + dd * cos(a), (double)m.c.y + dd * sin(a), rr);
            placed = touch(m, cand, 0);
            for (i = 0; i < n && placed; ++i) {
                placed = !touch(in[i], cand, 0);
            }
        }
        if (!placed) {
            break;
        }
        in[n++] = cand;
    }
    assert_true(n >= 10);
    check_merge_all(in, n, 0, &g_res);
    assert_int_equal(g_res.n_out, 1);
}

static void test_merge_all_one(void **state)
{
    (void)state;
    static vp_circle_t in[VP_MAX_OBSTACLES];
    vp_idx_t i, n = VP_MAX_OBSTACLES;
    for (i = 0; i < n; ++i) {
        in[i] = C(vp_test_uniform(0, 10), vp_test_uniform(0, 10), vp_test_uniform(0.1, 0.5));
    }
    check_merge_all(in, n, (vp_real)3.0, &g_res);
    assert_int_equal(g_res.n_out, 1);
    /* equal x for every circle (ties in the sweep order), touching exactly in a vertical chain */
    for (i = 0; i < n; ++i) {
        in[i] = C(5, 3.0 * (double)((i * 7) % n), 1);
    }
    check_merge_all(in, n, (vp_real)0.5, &g_res);
    assert_int_equal(g_res.n_out, 1);
    /* the same spacing without inflation: nothing touches */
    check_merge_all(in, n, 0, &g_res);
    assert_int_equal(g_res.n_out, n);
}

static void test_merge_random(void **state)
{
    (void)state;
    static vp_circle_t in[MERGE_MAX];
    int it, iters = vp_test_iters(300);
    long merged = 0, total = 0;
    for (it = 0; it < iters; ++it) {
        vp_idx_t n = (vp_idx_t)vp_test_randint(0, it % 10 == 0 ? MERGE_MAX : 120), i;
        double box = sqrt((double)n + 1.0) * vp_test_uniform(0.7, 6.0);
        double ox = it % 3 == 0 ? vp_test_uniform(-1000, 1000) : 0.0;
        vp_real inflate = (vp_real)(it % 7 == 0 ? 0.0 : vp_test_uniform(0, 0.6));
        for (i = 0; i < n; ++i) {
            in[i] = C(ox + vp_test_uniform(0, box), vp_test_uniform(0, box), vp_test_uniform(0.05, 1.0));
            if (i > 0 && vp_test_randint(0, 20) == 0) {
                in[i] = in[vp_test_randint(0, i - 1)]; /* duplicates */
            }
        }
        check_merge_all(in, n, inflate, &g_res);
        merged += (long)(n - g_res.n_out);
        total += n;
    }
    print_message("merge random: %ld of %ld circles merged away\n", merged, total);
    assert_true(merged > 0 && merged < total);
}

/* Fuzz findings G42 and G27 (float): the smallest enclosing circle of a sliver triangle, its two near
 * vertices 1 cm apart across its long axis. The move-to-front pass takes a point within VP_MEC_TOL r
 * of a circle as inside; in float it stopped at the diameter circle of the wrong pair of ends (the far
 * vertex and the nearer one of the pair), 7.6e-6 m (G42) and 9.6e-6 m (G27) larger than the smallest
 * but centred 5 mm (G42) and 6 mm (G27) away from it across the axis, so that the shortest path's
 * bends on the inflated circle lay that far beyond the smallest one's. The circle is now the one of
 * least radius among those through 2 or 3 of the points near its boundary (mec_best). Every order of
 * the vertices: the centre within 256 units in the last place of the oracle's (a sliver's circumcentre
 * is ill-conditioned: the oracle's own, from another vertex, is some 500 double ulps off), 5e-4 m in
 * float, a tenth of the error. Fails without it in float; double passes either way. */
static void regress_sliver_enclosing_wrong_pair(void **state)
{
    static const double sliver[2][3][2] = {
        {{1.4850080013275146, 14.599607467651367}, {8.125, 6.71875}, {8.1327610015869141, 6.7252888679504395}},
        {{6.7058825492858887, 0.019532501697540283}, {0.609375, 10.8125}, {6.695094108581543, 0.013438552618026733}}};
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    int s, k, i;
    (void)state;
    for (s = 0; s < 2; ++s) {
        for (k = 0; k < 6; ++k) {
            vp_vec2_t p[3];
            vp_circle_t c;
            double ox, oy, ro, m = 0.0, off;
            for (i = 0; i < 3; ++i) {
                p[i] = V(sliver[s][perm[k][i]][0], sliver[s][perm[k][i]][1]);
                m = fmax(m, fmax(fabs((double)p[i].x), fabs((double)p[i].y)));
            }
            assert_int_equal(vp_enclosing_circle(p, 3, &c), VP_OK);
            ro = oracle_mec(p, 3, &ox, &oy);
            off = hypot((double)c.c.x - ox, (double)c.c.y - oy);
            if (!(off <= 256.0 * REAL_EPS * (m + ro))) {
                fail_msg("sliver %d, order %d: centre (%.17g, %.17g) is %.3g from the smallest circle's (%.17g, %.17g), "
                         "radius %.17g against %.17g", s, k, (double)c.c.x, (double)c.c.y, off, ox, oy, (double)c.r, ro);
            }
            check_mec(p, 3, "sliver");
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_check_circle),
        cmocka_unit_test(test_check_polygon),
        cmocka_unit_test(test_mec_degenerate),
        cmocka_unit_test(test_mec_random),
        cmocka_unit_test(test_obstacle_circle),
        cmocka_unit_test(test_enclose2),
        cmocka_unit_test(test_distance_exact),
        cmocka_unit_test(test_distance_random),
        cmocka_unit_test(test_segment_random),
        cmocka_unit_test(regress_polygon_side_from_far_vertex),
        cmocka_unit_test(regress_segment_side_from_far_vertex),
        cmocka_unit_test(regress_sliver_tip_sign_rule),
        cmocka_unit_test(regress_sliver_enclosing_wrong_pair),
        cmocka_unit_test(test_distance_sliver_random),
        cmocka_unit_test(test_merge_errors),
        cmocka_unit_test(test_merge_none),
        cmocka_unit_test(test_merge_touch_exact),
        cmocka_unit_test(test_merge_chain),
        cmocka_unit_test(test_merge_new_overlap_behind),
        cmocka_unit_test(test_merge_cascade),
        cmocka_unit_test(test_merge_all_one),
        cmocka_unit_test(test_merge_random),
    };
    (void)vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
