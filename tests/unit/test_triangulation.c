/* test_triangulation.c — CMocka tests of vp_triangulation: the incremental Delaunay and regular
 * triangulation. vp_tri_validate runs after every insertion; independent oracles (128-bit integer
 * predicates written here, brute force over all triples) check the result on small sets; degenerate
 * inputs (0/1/2 points, collinear, cocircular, duplicates, far coordinates, points on edges) and the
 * capacity cases are tables of their own. VP_TEST_SEED replays a run, VP_TEST_ITERS scales the loops. */
#include <voroplan/voroplan.h>
#include "vp_test_support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define NMAX VP_MAX_GENERATORS
#define W62 ((int64_t)1 << 62)

typedef struct {
    vp_ipoint_t p;
    int64_t w;
} pt_t;

static vp_triangulation_t g_t, g_copy;
static pt_t g_pts[NMAX];
static int g_order[NMAX];
static vp_idx_t g_ring[VP_MAX_TRIANGLES];

static vp_ipoint_t P(int64_t x, int64_t y)
{
    vp_ipoint_t p;
    p.x = (int32_t)x;
    p.y = (int32_t)y;
    return p;
}

/* ---- independent oracle: 128-bit integers, translation invariant --------------------------------
 * o_orient is exact for every int32 input; o_power and o_power1d work on differences to d and are exact
 * while the points lie within 2^24 of each other and weights stay below 2^44 (their only use). */
typedef __int128 i128;

static int sgn128(i128 v) { return (v > 0) - (v < 0); }

static int o_orient(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c)
{
    i128 abx = (i128)b.x - a.x, aby = (i128)b.y - a.y, acx = (i128)c.x - a.x, acy = (i128)c.y - a.y;
    return sgn128(abx * acy - aby * acx);
}

static int o_power(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc, vp_ipoint_t d,
                   int64_t wd)
{
    i128 ax = (i128)a.x - d.x, ay = (i128)a.y - d.y, bx = (i128)b.x - d.x, by = (i128)b.y - d.y;
    i128 cx = (i128)c.x - d.x, cy = (i128)c.y - d.y;
    i128 la = ax * ax + ay * ay - ((i128)wa - wd), lb = bx * bx + by * by - ((i128)wb - wd);
    i128 lc = cx * cx + cy * cy - ((i128)wc - wd);
    return sgn128(ax * (by * lc - cy * lb) - ay * (bx * lc - cx * lb) + la * (bx * cy - cx * by));
}

/* collinear a != b, d: +1 if the lifted d lies strictly below the line through lifted a and b */
static int o_power1d(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t d, int64_t wd)
{
    i128 ux = (i128)b.x - a.x, uy = (i128)b.y - a.y;
    i128 tb = ux * ux + uy * uy, td = ((i128)d.x - a.x) * ux + ((i128)d.y - a.y) * uy;
    i128 adx = (i128)a.x - d.x, ady = (i128)a.y - d.y, bdx = (i128)b.x - d.x, bdy = (i128)b.y - d.y;
    i128 ha = adx * adx + ady * ady - ((i128)wa - wd), hb = bdx * bdx + bdy * bdy - ((i128)wb - wd);
    return sgn128(ha * (tb - td) + hb * td);
}

/* ---- helpers ------------------------------------------------------------------------------------ */
static void shuffle(int *a, int n)
{
    int i;
    for (i = n - 1; i > 0; --i) {
        int j = (int)vp_test_randint(0, i), x = a[i];
        a[i] = a[j];
        a[j] = x;
    }
}

static vp_err_t ins(vp_triangulation_t *t, int v, int64_t x, int64_t y, int64_t w)
{
    g_pts[v].p = P(x, y);
    g_pts[v].w = t->weighted ? w : 0;
    return vp_tri_insert(t, (vp_idx_t)v, P(x, y), w);
}

static int count_state(const vp_triangulation_t *t, int state)
{
    int v, n = 0;
    for (v = 0; v < NMAX; ++v) {
        n += vp_tri_vstate(t, v) == state;
    }
    return n;
}

static int count_ghosts(const vp_triangulation_t *t)
{
    int s, n = 0;
    for (s = 0; s < t->n_slots; ++s) {
        n += vp_tri_live(&t->tri[s]) && vp_tri_ghost(&t->tri[s]);
    }
    return n;
}

/* validate, plus what validate does not promise: no leaked slot, counts by state */
static void check_structure(const vp_triangulation_t *t, int no_leak)
{
    int free_len = 0;
    vp_idx_t f;
    assert_int_equal(vp_tri_validate(t), VP_OK);
    assert_int_equal(count_state(t, VP_TV_ACTIVE), t->n_active);
    for (f = t->free_head; f != VP_NONE && free_len <= VP_MAX_TRIANGLES; f = t->tri[f].n[0]) {
        ++free_len;
    }
    if (no_leak) {
        assert_int_equal(free_len, t->n_slots - t->n_tri);
    }
    if (t->dim == 2) {
        assert_int_equal(t->n_tri, 2 * t->n_active - 2);
    } else {
        assert_int_equal(t->n_tri, 0);
        assert_int_equal(t->n_line, t->n_active);
    }
}

/* Global property with the library predicates (any coordinates): every inserted point, active or
 * hidden, is on or outside every circumcircle (on or above every lifted plane) and inside the hull. */
static void check_global(const vp_triangulation_t *t, int n)
{
    int s, q;
    if (t->dim < 2) {
        return;
    }
    for (s = 0; s < t->n_slots; ++s) {
        const vp_tri_t *tr = &t->tri[s];
        if (!vp_tri_live(tr)) {
            continue;
        }
        for (q = 0; q < n; ++q) {
            const vp_tvert_t *d = &t->vert[q];
            if (vp_tri_vstate(t, (vp_idx_t)q) == VP_TV_UNUSED) {
                continue;
            }
            if (!vp_tri_ghost(tr)) {
                const vp_tvert_t *a = &t->vert[tr->v[0]], *b = &t->vert[tr->v[1]], *c = &t->vert[tr->v[2]];
                if (t->weighted) {
                    assert_true(vp_power_test(a->p, a->w, b->p, b->w, c->p, c->w, d->p, d->w) <= 0);
                } else {
                    assert_true(vp_incircle(a->p, b->p, c->p, d->p) <= 0);
                }
            } else {
                int k = tr->v[0] == VP_VINF ? 0 : tr->v[1] == VP_VINF ? 1 : 2;
                const vp_tvert_t *a = &t->vert[tr->v[(k + 1) % 3]], *b = &t->vert[tr->v[(k + 2) % 3]];
                int o = vp_orient(a->p, b->p, d->p);
                assert_true(o <= 0);
                if (o == 0) {
                    assert_true(vp_power_test1d(a->p, a->w, b->p, b->w, d->p, d->w) <= 0);
                }
            }
        }
    }
}

/* vp_tri_ring of every active vertex: one entry per incident triangle, consecutive entries form a live
 * triangle with v in that cyclic order, counter-clockwise, VP_VINF at most once and last. */
static void check_rings(const vp_triangulation_t *t)
{
    int v, s, k;
    if (t->dim < 2) {
        return;
    }
    for (v = 0; v < NMAX; ++v) {
        vp_idx_t n = 0;
        int incident = 0;
        if (vp_tri_vstate(t, v) != VP_TV_ACTIVE) {
            continue;
        }
        assert_int_equal(vp_tri_ring(t, (vp_idx_t)v, g_ring, VP_MAX_TRIANGLES, &n), VP_OK);
        for (s = 0; s < t->n_slots; ++s) {
            const vp_tri_t *tr = &t->tri[s];
            incident += vp_tri_live(tr) && (tr->v[0] == v || tr->v[1] == v || tr->v[2] == v);
        }
        assert_int_equal(n, incident);
        for (k = 0; k < n; ++k) {
            vp_idx_t a = g_ring[k], b = g_ring[(k + 1) % n];
            int found = 0;
            if (a == VP_VINF) {
                assert_int_equal(k, n - 1);
            }
            for (s = 0; s < t->n_slots && !found; ++s) {
                const vp_tri_t *tr = &t->tri[s];
                int i;
                if (!vp_tri_live(tr)) {
                    continue;
                }
                for (i = 0; i < 3; ++i) {
                    found |= tr->v[i] == v && tr->v[(i + 1) % 3] == a && tr->v[(i + 2) % 3] == b;
                }
            }
            assert_true(found);
            if (a != VP_VINF && b != VP_VINF) {
                assert_int_equal(o_orient(t->vert[v].p, t->vert[a].p, t->vert[b].p), 1);
            }
        }
    }
}

/* Active vertices on the boundary of their convex hull, by brute force (O(n^3)). */
static int oracle_hull_count(const vp_triangulation_t *t)
{
    static int act[NMAX];
    int n = 0, i, j, k, h = 0;
    for (i = 0; i < NMAX; ++i) {
        if (vp_tri_vstate(t, i) == VP_TV_ACTIVE) {
            act[n++] = i;
        }
    }
    for (i = 0; i < n; ++i) {
        int on = 0;
        for (j = 0; j < n && !on; ++j) {
            int neg = 0;
            if (j == i) {
                continue;
            }
            for (k = 0; k < n && !neg; ++k) {
                neg = o_orient(t->vert[act[i]].p, t->vert[act[j]].p, t->vert[act[k]].p) < 0;
            }
            on = !neg;
        }
        h += on;
    }
    return h;
}

/* Euler count against the oracle hull: finite triangles = 2n - 2 - h. */
static void check_euler_hull(const vp_triangulation_t *t)
{
    int h = oracle_hull_count(t);
    assert_int_equal(count_ghosts(t), h);
    assert_int_equal(t->n_tri - h, 2 * t->n_active - 2 - h);
}

/* Apply a random orientation of the plane and insert points 0..n-1 in random order, validating each. */
static void insert_all(vp_triangulation_t *t, const pt_t *pts, int n, int validate_each)
{
    int i;
    for (i = 0; i < n; ++i) {
        g_order[i] = i;
    }
    shuffle(g_order, n);
    for (i = 0; i < n; ++i) {
        int v = g_order[i];
        assert_int_equal(ins(t, v, pts[v].p.x, pts[v].p.y, pts[v].w), VP_OK);
        assert_int_not_equal(vp_tri_vstate(t, v), VP_TV_UNUSED);
        if (validate_each) {
            check_structure(t, 1);
        }
    }
}

/* ---- brute-force triangulation oracle ----------------------------------------------------------- */
typedef struct {
    int a, b, c;
} tri3_t;

static tri3_t norm3(int a, int b, int c)
{
    tri3_t r;
    if (a < b && a < c) {
        r.a = a, r.b = b, r.c = c;
    } else if (b < a && b < c) {
        r.a = b, r.b = c, r.c = a;
    } else {
        r.a = c, r.b = a, r.c = b;
    }
    return r;
}

static int tri3_cmp(const void *x, const void *y)
{
    const tri3_t *p = (const tri3_t *)x, *q = (const tri3_t *)y;
    if (p->a != q->a) return p->a - q->a;
    if (p->b != q->b) return p->b - q->b;
    return p->c - q->c;
}

/* Lifted test of d against CCW (a, b, c) with the oracle: > 0 conflict (below the plane). */
static int o_test(const pt_t *a, const pt_t *b, const pt_t *c, const pt_t *d)
{
    return o_power(a->p, a->w, b->p, b->w, c->p, c->w, d->p, d->w);
}

/* Compare the finite triangles with the brute force: (a, b, c) is a face exactly when every other point
 * is strictly outside its circumcircle / strictly above its lifted plane. Returns 0 (skipped) when a
 * tie (cocircular / coplanar lift) makes the answer not unique, 1 when compared. */
static int oracle_faces(const vp_triangulation_t *t, const pt_t *pts, int n)
{
    static tri3_t want[4096], have[4096];
    int nw = 0, nh = 0, i, j, k, m, s;
    for (i = 0; i < n; ++i) {
        for (j = i + 1; j < n; ++j) {
            for (k = j + 1; k < n; ++k) {
                int o = o_orient(pts[i].p, pts[j].p, pts[k].p), a = i, b = o > 0 ? j : k, c = o > 0 ? k : j;
                int face = 1;
                if (o == 0) {
                    continue;
                }
                for (m = 0; m < n; ++m) {
                    int r;
                    if (m == i || m == j || m == k) {
                        continue;
                    }
                    r = o_test(&pts[a], &pts[b], &pts[c], &pts[m]);
                    if (r == 0) {
                        return 0;
                    }
                    face &= r < 0;
                }
                if (face) {
                    assert_true(nw < 4096);
                    want[nw++] = norm3(a, b, c);
                }
            }
        }
    }
    for (s = 0; s < t->n_slots; ++s) {
        const vp_tri_t *tr = &t->tri[s];
        if (vp_tri_live(tr) && !vp_tri_ghost(tr)) {
            assert_true(nh < 4096);
            have[nh++] = norm3(tr->v[0], tr->v[1], tr->v[2]);
        }
    }
    qsort(want, (size_t)nw, sizeof want[0], tri3_cmp);
    qsort(have, (size_t)nh, sizeof have[0], tri3_cmp);
    assert_int_equal(nh, nw);
    for (i = 0; i < nw; ++i) {
        assert_int_equal(tri3_cmp(&want[i], &have[i]), 0);
    }
    return 1;
}

/* Hidden-point oracle by the lower hull: q is hidden when its lifted point lies strictly above the plane
 * of some triangle of the other points that contains q, and active when strictly below all of them (or
 * outside their hull). Returns -1 hidden, +1 active, 0 tie. */
static int oracle_hidden(const pt_t *pts, int n, int q)
{
    int i, j, k, any = 0, below_all = 1;
    for (i = 0; i < n; ++i) {
        for (j = i + 1; j < n; ++j) {
            for (k = j + 1; k < n; ++k) {
                int o, a, b, c, r;
                if (i == q || j == q || k == q) {
                    continue;
                }
                o = o_orient(pts[i].p, pts[j].p, pts[k].p);
                if (o == 0) {
                    continue;
                }
                a = i, b = o > 0 ? j : k, c = o > 0 ? k : j;
                if (o_orient(pts[a].p, pts[b].p, pts[q].p) < 0 || o_orient(pts[b].p, pts[c].p, pts[q].p) < 0 ||
                    o_orient(pts[c].p, pts[a].p, pts[q].p) < 0) {
                    continue;
                }
                any = 1;
                r = o_test(&pts[a], &pts[b], &pts[c], &pts[q]);
                if (r < 0) {
                    return -1;
                }
                below_all &= r > 0;
            }
        }
    }
    return (!any || below_all) ? 1 : 0;
}

/* n distinct random points in [-r, r]^2 around (bx, by), weights in [0, wmax]. */
static void random_points(pt_t *pts, int n, int64_t bx, int64_t by, int64_t r, int64_t wmax)
{
    int i, j;
    for (i = 0; i < n; ++i) {
        int dup;
        do {
            pts[i].p = P(bx + vp_test_randint(-r, r), by + vp_test_randint(-r, r));
            pts[i].w = vp_test_randint(0, wmax);
            dup = 0;
            for (j = 0; j < i; ++j) {
                dup |= pts[j].p.x == pts[i].p.x && pts[j].p.y == pts[i].p.y;
            }
        } while (dup);
    }
}

static int all_collinear(const pt_t *pts, int n)
{
    int i, j;
    for (i = 2; i < n; ++i) {
        for (j = 1; j < i; ++j) {
            if (o_orient(pts[0].p, pts[j].p, pts[i].p) != 0) {
                return 0;
            }
        }
    }
    return 1;
}

/* ---- tests: 0, 1, 2 points, collinear, first point off the line -------------------------------- */
static void test_empty(void **state)
{
    vp_idx_t tri = 0, n = 7, out[4];
    (void)state;
    vp_tri_init(&g_t, false);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.dim, -1);
    assert_int_equal(vp_tri_locate(&g_t, P(0, 0), &tri), VP_ERR_STATE);
    assert_int_equal(vp_tri_ring(&g_t, 0, out, 4, &n), VP_ERR_INVALID);
    assert_int_equal(n, 0);
    vp_tri_init(&g_t, true);
    check_structure(&g_t, 1);
}

static void test_small_unweighted(void **state)
{
    vp_idx_t out[8], n = 0, tri = 0;
    (void)state;
    vp_tri_init(&g_t, false);
    assert_int_equal(ins(&g_t, 0, 5, 5, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.dim, 0);
    assert_int_equal(vp_tri_ring(&g_t, 0, out, 8, &n), VP_OK);
    assert_int_equal(n, 0);
    assert_int_equal(ins(&g_t, 1, 5, 5, 0), VP_OK); /* duplicate */
    assert_int_equal(vp_tri_vstate(&g_t, 1), VP_TV_HIDDEN);
    assert_int_equal(g_t.n_active, 1);
    check_structure(&g_t, 1);
    assert_int_equal(ins(&g_t, 2, 7, 9, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.dim, 1);
    assert_int_equal(vp_tri_locate(&g_t, P(0, 0), &tri), VP_ERR_STATE);
    assert_int_equal(vp_tri_ring(&g_t, 0, out, 8, &n), VP_OK);
    assert_int_equal(n, 1);
    assert_int_equal(out[0], 2);
    /* the line (5,5) + t (2,4): t = 2, -1, 0.5, duplicate at t = 1 */
    assert_int_equal(ins(&g_t, 3, 9, 13, 0), VP_OK);
    assert_int_equal(ins(&g_t, 4, 3, 1, 0), VP_OK);
    assert_int_equal(ins(&g_t, 5, 6, 7, 0), VP_OK);
    assert_int_equal(ins(&g_t, 6, 7, 9, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(vp_tri_vstate(&g_t, 6), VP_TV_HIDDEN);
    assert_int_equal(g_t.n_line, 5);
    {
        const vp_idx_t want[5] = {4, 0, 5, 2, 3};
        int i;
        for (i = 0; i < 5; ++i) {
            assert_int_equal(g_t.line[i], want[i]);
        }
    }
    assert_int_equal(vp_tri_ring(&g_t, 5, out, 8, &n), VP_OK);
    assert_int_equal(n, 2);
    assert_int_equal(out[0], 0);
    assert_int_equal(out[1], 2);
    assert_int_equal(vp_tri_ring(&g_t, 5, out, 1, &n), VP_ERR_CAPACITY);
    assert_int_equal(n, 1);
    assert_int_equal(vp_tri_ring(&g_t, 6, out, 8, &n), VP_ERR_INVALID);
    /* off the line: the fan; every line point stays on the hull */
    assert_int_equal(ins(&g_t, 7, 0, 0, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.dim, 2);
    assert_int_equal(g_t.n_active, 6);
    assert_int_equal(g_t.n_tri, 10);
    assert_int_equal(count_ghosts(&g_t), 6);
    check_rings(&g_t);
    check_global(&g_t, 8);
    assert_int_equal(vp_tri_locate(&g_t, P(1, 1), &tri), VP_OK);
    /* a duplicate of a hull vertex and of the apex in two dimensions */
    assert_int_equal(ins(&g_t, 8, 9, 13, 0), VP_OK);
    assert_int_equal(ins(&g_t, 9, 0, 0, 0), VP_OK);
    assert_int_equal(vp_tri_vstate(&g_t, 8), VP_TV_HIDDEN);
    assert_int_equal(vp_tri_vstate(&g_t, 9), VP_TV_HIDDEN);
    check_structure(&g_t, 1);
}

static void test_small_weighted(void **state)
{
    vp_idx_t out[8], n = 0;
    (void)state;
    /* lifted heights h = |p|^2 - w on the x axis */
    vp_tri_init(&g_t, true);
    assert_int_equal(ins(&g_t, 0, 0, 0, 100), VP_OK);  /* h -100 */
    assert_int_equal(ins(&g_t, 1, 0, 0, 50), VP_OK);   /* duplicate, lighter: hidden */
    assert_int_equal(vp_tri_vstate(&g_t, 1), VP_TV_HIDDEN);
    assert_int_equal(ins(&g_t, 2, 0, 0, 100), VP_OK);  /* duplicate, same weight: hidden */
    assert_int_equal(vp_tri_vstate(&g_t, 2), VP_TV_HIDDEN);
    assert_int_equal(ins(&g_t, 3, 0, 0, 101), VP_OK);  /* heavier: replaces 0 */
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_ACTIVE);
    assert_int_equal(vp_tri_vstate(&g_t, 0), VP_TV_HIDDEN);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.dim, 0);
    assert_int_equal(ins(&g_t, 4, 10, 0, 100), VP_OK); /* h 0 */
    check_structure(&g_t, 1);
    assert_int_equal(g_t.dim, 1);
    assert_int_equal(ins(&g_t, 5, 5, 0, 0), VP_OK);    /* h 25 above the chord (-50.5): hidden */
    assert_int_equal(vp_tri_vstate(&g_t, 5), VP_TV_HIDDEN);
    assert_int_equal(ins(&g_t, 6, 5, 0, 80), VP_OK);   /* h -55 below: active */
    assert_int_equal(vp_tri_vstate(&g_t, 6), VP_TV_ACTIVE);
    assert_int_equal(ins(&g_t, 7, 2, 0, 0), VP_OK);    /* h 4 above (-3,5) chord: hidden */
    assert_int_equal(vp_tri_vstate(&g_t, 7), VP_TV_HIDDEN);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.n_line, 3);
    assert_int_equal(vp_tri_ring(&g_t, 6, out, 8, &n), VP_OK);
    assert_int_equal(n, 2);
    /* a heavier duplicate of the end point (10,0): h -100, then (5,0) at -55 is above the chord -100.5 */
    assert_int_equal(ins(&g_t, 8, 10, 0, 200), VP_OK);
    assert_int_equal(vp_tri_vstate(&g_t, 4), VP_TV_HIDDEN);
    assert_int_equal(vp_tri_vstate(&g_t, 6), VP_TV_HIDDEN);
    assert_int_equal(g_t.n_line, 2);
    check_structure(&g_t, 1);
    /* far beyond an end point with a large weight: it dominates the old end point */
    assert_int_equal(ins(&g_t, 9, 20, 0, 700), VP_OK); /* h -300; (10,0) at -100 is above (-101 .. -300) chord? */
    check_structure(&g_t, 1);
    assert_int_equal(vp_tri_vstate(&g_t, 9), VP_TV_ACTIVE);
    assert_int_equal(vp_tri_vstate(&g_t, 8), o_power1d(P(0, 0), 101, P(20, 0), 700, P(10, 0), 200) > 0 ?
                     VP_TV_ACTIVE : VP_TV_HIDDEN);
    /* off the line */
    assert_int_equal(ins(&g_t, 10, 3, 7, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.dim, 2);
    check_rings(&g_t);
    check_global(&g_t, 11);
    /* dominated in two dimensions: lighter than the plane of its triangle */
    assert_int_equal(ins(&g_t, 11, 4, 1, 0), VP_OK);
    check_structure(&g_t, 1);
    check_global(&g_t, 12);
}

/* Many points on one line in random order (duplicates included), then one point off the line. */
static void run_collinear(int weighted, int64_t x0, int64_t y0, int64_t dx, int64_t dy, int64_t span, int side)
{
    int n = 120, i, distinct = 0, j;
    vp_tri_init(&g_t, weighted != 0);
    for (i = 0; i < n; ++i) {
        int64_t k = vp_test_randint(-span, span);
        g_pts[i].p = P(x0 + k * dx, y0 + k * dy);
        g_pts[i].w = weighted ? vp_test_randint(0, 4 * dx * dx + 4 * dy * dy) : 0;
    }
    for (i = 0; i < n; ++i) {
        int dup = 0;
        for (j = 0; j < i; ++j) {
            dup |= g_pts[j].p.x == g_pts[i].p.x && g_pts[j].p.y == g_pts[i].p.y;
        }
        distinct += !dup;
    }
    insert_all(&g_t, g_pts, n, 1);
    assert_int_equal(g_t.dim, 1);
    if (!weighted) {
        assert_int_equal(g_t.n_active, distinct);
    }
    for (i = 0; i + 1 < g_t.n_line; ++i) {
        assert_int_equal(o_orient(g_pts[g_t.line[0]].p, g_pts[g_t.line[i]].p, g_pts[g_t.line[i + 1]].p), 0);
    }
    /* off the line on the chosen side */
    {
        int64_t ox = x0 + (span / 3) * dx - side * dy, oy = y0 + (span / 3) * dy + side * dx;
        int before = g_t.n_active;
        assert_int_equal(ins(&g_t, n, ox, oy, 0), VP_OK);
        check_structure(&g_t, 1);
        assert_int_equal(g_t.dim, 2);
        assert_int_equal(g_t.n_active, before + 1);
        assert_int_equal(count_ghosts(&g_t), before + 1);
        check_rings(&g_t);
        check_global(&g_t, n + 1);
    }
    /* and a few more around */
    for (i = n + 1; i < n + 40; ++i) {
        int64_t k = vp_test_randint(-span, span), off = vp_test_randint(-3, 3);
        assert_int_equal(ins(&g_t, i, x0 + k * dx - off * dy, y0 + k * dy + off * dx,
                             weighted ? vp_test_randint(0, dx * dx + dy * dy) : 0),
                         VP_OK);
        check_structure(&g_t, 1);
    }
    check_global(&g_t, n + 40);
    check_rings(&g_t);
}

static void test_collinear(void **state)
{
    int it, iters = vp_test_iters(4);
    (void)state;
    for (it = 0; it < iters; ++it) {
        run_collinear(0, 7, -3, 3, 2, 200, 1);
        run_collinear(0, 7, -3, 3, 2, 200, -1);
        run_collinear(1, 7, -3, 3, 2, 200, 1);
        run_collinear(1, 7, -3, -3, 2, 200, -1);
        run_collinear(0, 0, 0, 1, 0, 100, 1);   /* horizontal */
        run_collinear(1, 0, 0, 0, 1, 100, -1);  /* vertical */
        /* far out: 1-unit steps near 1000 m and near the int32 limit */
        run_collinear(0, 65536000, 65536000, 1, 1, 50, 1);
        run_collinear(1, 65536000, -65536000, 1, -1, 50, -1);
        run_collinear(0, 2147483000, -2147483000, 1, 0, 500, 1);
        run_collinear(1, -2147483000, 2147483000, 0, -1, 500, 1);
    }
}

/* Points on a line spanning the whole int32 range, then off it. */
static void test_collinear_full_range(void **state)
{
    int weighted, i, n = 60;
    (void)state;
    for (weighted = 0; weighted < 2; ++weighted) {
        vp_tri_init(&g_t, weighted != 0);
        for (i = 0; i < n; ++i) {
            int64_t x = vp_test_randint(INT32_MIN, INT32_MAX);
            g_pts[i].p = P(x, x);
            g_pts[i].w = weighted ? vp_test_randint(0, W62 - 1) : 0;
        }
        insert_all(&g_t, g_pts, n, 1);
        assert_int_equal(g_t.dim, 1);
        assert_int_equal(ins(&g_t, n, INT32_MAX, INT32_MIN, 0), VP_OK);
        check_structure(&g_t, 1);
        assert_int_equal(ins(&g_t, n + 1, INT32_MIN, INT32_MAX, weighted ? W62 - 1 : 0), VP_OK);
        check_structure(&g_t, 1);
        check_global(&g_t, n + 2);
        check_rings(&g_t);
    }
}

/* ---- tests: cocircular and grids ----------------------------------------------------------------- */
/* The 36 integer points of x^2 + y^2 = 65^2 (= 5^2 * 13^2). */
static int circle65(pt_t *pts, int64_t cx, int64_t cy, int64_t w)
{
    static const int q[][2] = {{0, 65}, {16, 63}, {25, 60}, {33, 56}, {39, 52}};
    int n = 0, i, sx, sy, sw;
    for (i = 0; i < 5; ++i) {
        for (sw = 0; sw < 2; ++sw) {
            for (sx = -1; sx <= 1; sx += 2) {
                for (sy = -1; sy <= 1; sy += 2) {
                    int x = sx * q[i][sw], y = sy * q[i][1 - sw], j, dup = 0;
                    for (j = 0; j < n; ++j) {
                        dup |= pts[j].p.x == cx + x && pts[j].p.y == cy + y;
                    }
                    if (!dup) {
                        pts[n].p = P(cx + x, cy + y);
                        pts[n].w = w;
                        ++n;
                    }
                }
            }
        }
    }
    return n;
}

static void test_cocircular(void **state)
{
    static const int64_t centres[][2] = {{0, 0}, {65536000, -65536000}, {2147483647 - 70, 2147483647 - 70},
                                         {-2147483647 + 70, 3}};
    int it, c, weighted, iters = vp_test_iters(5);
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (c = 0; c < 4; ++c) {
            for (weighted = 0; weighted < 2; ++weighted) {
                int n = circle65(g_pts, centres[c][0], centres[c][1], weighted ? 12345 : 0);
                assert_int_equal(n, 36);
                vp_tri_init(&g_t, weighted != 0);
                insert_all(&g_t, g_pts, n, 1);
                assert_int_equal(g_t.n_active, 36);
                assert_int_equal(count_ghosts(&g_t), 36);
                assert_int_equal(g_t.n_tri - 36, 34); /* 2n - 2 - h */
                check_global(&g_t, n);
                check_rings(&g_t);
                /* the centre: a fan of 36 */
                assert_int_equal(ins(&g_t, n, centres[c][0], centres[c][1], weighted ? 12345 : 0), VP_OK);
                check_structure(&g_t, 1);
                assert_int_equal(g_t.n_tri - 36, 36);
                check_global(&g_t, n + 1);
                /* the 12 points of the concentric circle of radius 5 */
                {
                    static const int r5[12][2] = {{5, 0}, {-5, 0}, {0, 5}, {0, -5}, {3, 4}, {-3, 4},
                                                  {3, -4}, {-3, -4}, {4, 3}, {-4, 3}, {4, -3}, {-4, -3}};
                    int i;
                    for (i = 0; i < 12; ++i) {
                        assert_int_equal(ins(&g_t, n + 1 + i, centres[c][0] + r5[i][0], centres[c][1] + r5[i][1],
                                             weighted ? 12345 : 0),
                                         VP_OK);
                        check_structure(&g_t, 1);
                    }
                    check_global(&g_t, n + 13);
                    check_rings(&g_t);
                    check_euler_hull(&g_t);
                }
            }
        }
    }
}

static void test_grid(void **state)
{
    static const int64_t bases[][3] = {{0, 0, 1}, {-5, 3, 7}, {65536000, 65536000, 1},
                                       {2147483647 - 9, -2147483647 + 1, 1}, {-1000000000, 1000000000, 100000000}};
    int it, b, weighted, iters = vp_test_iters(3);
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (b = 0; b < 5; ++b) {
            for (weighted = 0; weighted < 2; ++weighted) {
                int n = 0, i, j;
                for (i = 0; i < 10; ++i) {
                    for (j = 0; j < 10; ++j) {
                        g_pts[n].p = P(bases[b][0] + i * bases[b][2], bases[b][1] + j * bases[b][2]);
                        g_pts[n].w = weighted ? 77 : 0;
                        ++n;
                    }
                }
                vp_tri_init(&g_t, weighted != 0);
                insert_all(&g_t, g_pts, n, 1);
                assert_int_equal(g_t.n_active, 100);
                assert_int_equal(count_ghosts(&g_t), 36);
                assert_int_equal(g_t.n_tri - 36, 162);
                check_global(&g_t, n);
                check_rings(&g_t);
                /* the same grid again: every point a duplicate */
                for (i = 0; i < n; ++i) {
                    assert_int_equal(ins(&g_t, n + i, g_pts[i].p.x, g_pts[i].p.y, g_pts[i].w), VP_OK);
                    assert_int_equal(vp_tri_vstate(&g_t, n + i), VP_TV_HIDDEN);
                }
                check_structure(&g_t, 1);
            }
        }
    }
}

/* ---- tests: duplicates --------------------------------------------------------------------------- */
static void test_duplicates(void **state)
{
    int i, n = 40;
    vp_idx_t before[64], after[64], nb = 0, na = 0;
    (void)state;
    /* Delaunay: a duplicate is hidden and nothing else changes */
    vp_tri_init(&g_t, false);
    random_points(g_pts, n, 0, 0, 1000, 0);
    insert_all(&g_t, g_pts, n, 1);
    for (i = 0; i < n; ++i) {
        memcpy(&g_copy, &g_t, sizeof g_t);
        assert_int_equal(ins(&g_t, n + i, g_pts[i].p.x, g_pts[i].p.y, 5), VP_OK);
        assert_int_equal(vp_tri_vstate(&g_t, n + i), VP_TV_HIDDEN);
        assert_memory_equal(g_t.tri, g_copy.tri, sizeof g_t.tri);
        assert_int_equal(g_t.n_active, g_copy.n_active);
        check_structure(&g_t, 1);
    }
    /* regular: lighter and equal duplicates are hidden, a heavier one takes the vertex's place */
    vp_tri_init(&g_t, true);
    random_points(g_pts, n, 0, 0, 1000, 1000);
    insert_all(&g_t, g_pts, n, 1);
    for (i = 0; i < n; ++i) {
        int v = i;
        if (vp_tri_vstate(&g_t, v) != VP_TV_ACTIVE) {
            continue;
        }
        memcpy(&g_copy, &g_t, sizeof g_t);
        assert_int_equal(ins(&g_t, 100 + i, g_pts[v].p.x, g_pts[v].p.y, g_pts[v].w), VP_OK);
        assert_int_equal(vp_tri_vstate(&g_t, 100 + i), VP_TV_HIDDEN);
        assert_memory_equal(g_t.tri, g_copy.tri, sizeof g_t.tri);
        if (g_pts[v].w > 0) {
            assert_int_equal(ins(&g_t, 150 + i, g_pts[v].p.x, g_pts[v].p.y, g_pts[v].w - 1), VP_OK);
            assert_int_equal(vp_tri_vstate(&g_t, 150 + i), VP_TV_HIDDEN);
        }
        assert_int_equal(vp_tri_ring(&g_t, (vp_idx_t)v, before, 64, &nb), VP_OK);
        /* heavier by one unit: replaces v; its neighbours are unchanged unless dominated */
        assert_int_equal(ins(&g_t, 200 + i, g_pts[v].p.x, g_pts[v].p.y, g_pts[v].w + 1), VP_OK);
        assert_int_equal(vp_tri_vstate(&g_t, 200 + i), VP_TV_ACTIVE);
        assert_int_equal(vp_tri_vstate(&g_t, v), VP_TV_HIDDEN);
        assert_true(g_t.n_active <= g_copy.n_active);
        assert_int_equal(vp_tri_ring(&g_t, (vp_idx_t)(200 + i), after, 64, &na), VP_OK);
        assert_true(na >= 2 && nb >= 2);
        check_structure(&g_t, 1);
        check_global(&g_t, 250);
        g_pts[v].w += 1;
    }
    /* a much heavier duplicate hides its neighbourhood */
    {
        int v = -1;
        for (i = 0; i < n && v < 0; ++i) {
            if (vp_tri_vstate(&g_t, 200 + i) == VP_TV_ACTIVE) {
                v = 200 + i;
            }
        }
        assert_true(v >= 0);
        assert_int_equal(ins(&g_t, 250, g_t.vert[v].p.x, g_t.vert[v].p.y, 4000000), VP_OK);
        assert_int_equal(vp_tri_vstate(&g_t, v), VP_TV_HIDDEN);
        check_structure(&g_t, 1);
        check_global(&g_t, 251);
        assert_true(g_t.n_active < g_copy.n_active);
    }
}

/* ---- tests: points on edges, outside collinear with hull edges ------------------------------------ */
static void test_on_edges(void **state)
{
    vp_idx_t tri = 0;
    int s, v = 3, it;
    (void)state;
    vp_tri_init(&g_t, false);
    assert_int_equal(ins(&g_t, 0, 0, 0, 0), VP_OK);
    assert_int_equal(ins(&g_t, 1, 8, 0, 0), VP_OK);
    assert_int_equal(ins(&g_t, 2, 0, 8, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.n_tri, 4);
    assert_int_equal(vp_tri_locate(&g_t, P(4, 0), &tri), VP_OK);
    assert_int_equal(ins(&g_t, v++, 4, 0, 0), VP_OK); /* on a hull edge */
    check_structure(&g_t, 1);
    assert_int_equal(count_ghosts(&g_t), 4);
    assert_int_equal(ins(&g_t, v++, 4, 4, 0), VP_OK); /* on the hypotenuse */
    check_structure(&g_t, 1);
    assert_int_equal(count_ghosts(&g_t), 5);
    /* outside, collinear with hull edges, beyond either end */
    assert_int_equal(ins(&g_t, v++, 12, 0, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(ins(&g_t, v++, -4, 0, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(ins(&g_t, v++, 0, 16, 0), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(ins(&g_t, v++, -8, -16, 0), VP_OK); /* beyond (-4,0) on the line of (0,16)-(-4,0) */
    check_structure(&g_t, 1);
    assert_int_equal(ins(&g_t, v++, 24, 0, 0), VP_OK);   /* beyond (12,0) on the bottom edge */
    check_structure(&g_t, 1);
    check_euler_hull(&g_t);
    /* split interior edges at their midpoints, as long as some have even coordinate sums */
    for (it = 0; it < 30 && v < NMAX; ++it) {
        int done = 0;
        for (s = 0; s < g_t.n_slots && !done; ++s) {
            const vp_tri_t *tr = &g_t.tri[s];
            int i;
            if (!vp_tri_live(tr) || vp_tri_ghost(tr)) {
                continue;
            }
            for (i = 0; i < 3 && !done; ++i) {
                vp_ipoint_t a = g_t.vert[tr->v[(i + 1) % 3]].p, b = g_t.vert[tr->v[(i + 2) % 3]].p;
                if (((a.x + b.x) & 1) == 0 && ((a.y + b.y) & 1) == 0 && !vp_tri_ghost(&g_t.tri[tr->n[i]])) {
                    int before = g_t.n_active;
                    assert_int_equal(ins(&g_t, v, (a.x + b.x) / 2, (a.y + b.y) / 2, 0), VP_OK);
                    if (vp_tri_vstate(&g_t, v) == VP_TV_ACTIVE) {
                        assert_int_equal(g_t.n_active, before + 1);
                        done = 1;
                    }
                    ++v;
                    check_structure(&g_t, 1);
                }
            }
        }
    }
    check_global(&g_t, v);
    check_rings(&g_t);
    check_euler_hull(&g_t);
}

static void test_on_edges_weighted(void **state)
{
    (void)state;
    /* beyond a hull vertex, collinear, heavy: the old hull vertex is hidden (64 > (256 - 200) / 2) */
    vp_tri_init(&g_t, true);
    assert_int_equal(ins(&g_t, 0, 0, 0, 0), VP_OK);
    assert_int_equal(ins(&g_t, 1, 8, 0, 0), VP_OK);
    assert_int_equal(ins(&g_t, 2, 0, 8, 0), VP_OK);
    assert_int_equal(ins(&g_t, 3, 16, 0, 200), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(vp_tri_vstate(&g_t, 1), VP_TV_HIDDEN);
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_ACTIVE);
    assert_int_equal(g_t.n_active, 3);
    /* the same, lighter (64 < (256 - 100) / 2): the hull keeps three collinear vertices */
    vp_tri_init(&g_t, true);
    assert_int_equal(ins(&g_t, 0, 0, 0, 0), VP_OK);
    assert_int_equal(ins(&g_t, 1, 8, 0, 0), VP_OK);
    assert_int_equal(ins(&g_t, 2, 0, 8, 0), VP_OK);
    assert_int_equal(ins(&g_t, 3, 16, 0, 100), VP_OK);
    check_structure(&g_t, 1);
    assert_int_equal(g_t.n_active, 4);
    assert_int_equal(count_ghosts(&g_t), 4);
    /* exactly on the chord (64 == (256 - 128) / 2): the old vertex may stay; validate decides */
    assert_int_equal(ins(&g_t, 4, -8, 0, 128), VP_OK);
    check_structure(&g_t, 1);
    check_global(&g_t, 5);
    /* on a hull edge, too light: hidden, nothing changes */
    vp_tri_init(&g_t, true);
    assert_int_equal(ins(&g_t, 0, 0, 0, 100), VP_OK);
    assert_int_equal(ins(&g_t, 1, 8, 0, 100), VP_OK);
    assert_int_equal(ins(&g_t, 2, 0, 8, 100), VP_OK);
    memcpy(&g_copy, &g_t, sizeof g_t);
    assert_int_equal(ins(&g_t, 3, 4, 0, 0), VP_OK);
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_HIDDEN);
    assert_memory_equal(g_t.tri, g_copy.tri, sizeof g_t.tri);
    check_structure(&g_t, 1);
    /* inside, too light: hidden */
    assert_int_equal(ins(&g_t, 4, 2, 2, 0), VP_OK);
    assert_int_equal(vp_tri_vstate(&g_t, 4), VP_TV_HIDDEN);
    /* on a hull edge, heavy enough: splits it */
    assert_int_equal(ins(&g_t, 5, 4, 0, 200), VP_OK);
    assert_int_equal(vp_tri_vstate(&g_t, 5), VP_TV_ACTIVE);
    check_structure(&g_t, 1);
    check_global(&g_t, 6);
    /* a heavy point inside hides everything but the hull */
    assert_int_equal(ins(&g_t, 6, 3, 3, 1000000), VP_OK);
    check_structure(&g_t, 1);
    check_global(&g_t, 7);
    /* a heavy point outside hides hull vertices too */
    assert_int_equal(ins(&g_t, 7, -5, -5, 100000000), VP_OK);
    check_structure(&g_t, 1);
    check_global(&g_t, 8);
    assert_true(g_t.n_active >= 3);
}

/* ---- tests: far coordinates ---------------------------------------------------------------------- */
static void test_far(void **state)
{
    static const int64_t bases[][2] = {{65536000, 65536000},
                                       {-65536000, 65536000 - 1},
                                       {2147483647 - 5, 2147483647 - 5},
                                       {-2147483647 - 1, -2147483647 - 1},
                                       {2147483647 - 5, -2147483647 - 1}};
    int b, weighted, it, iters = vp_test_iters(3);
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (b = 0; b < 5; ++b) {
            for (weighted = 0; weighted < 2; ++weighted) {
                int n = 0, i, j, s, q;
                int64_t bx = bases[b][0], by = bases[b][1];
                int64_t sx = bx > 0 ? -1 : 1, sy = by > 0 ? -1 : 1; /* stay in int32 */
                for (i = 0; i < 6; ++i) {
                    for (j = 0; j < 6; ++j) {
                        g_pts[n].p = P(bx + sx * i, by + sy * j);
                        g_pts[n].w = weighted ? vp_test_randint(0, 3) : 0;
                        ++n;
                    }
                }
                /* nearly collinear: a line of slope 2 and points 1 unit off it */
                for (i = 0; i < 10; ++i) {
                    g_pts[n].p = P(bx + sx * (10 + i), by + sy * 2 * i);
                    g_pts[n].w = weighted ? vp_test_randint(0, 3) : 0;
                    ++n;
                    g_pts[n].p = P(bx + sx * (10 + i), by + sy * (2 * i + 1));
                    g_pts[n].w = weighted ? vp_test_randint(0, 3) : 0;
                    ++n;
                }
                vp_tri_init(&g_t, weighted != 0);
                insert_all(&g_t, g_pts, n, 1);
                check_global(&g_t, n);
                check_rings(&g_t);
                check_euler_hull(&g_t);
                /* the oracle agrees on every triangle (differences are small) */
                for (s = 0; s < g_t.n_slots; ++s) {
                    const vp_tri_t *tr = &g_t.tri[s];
                    if (!vp_tri_live(tr) || vp_tri_ghost(tr)) {
                        continue;
                    }
                    for (q = 0; q < n; ++q) {
                        assert_true(o_test(&g_pts[tr->v[0]], &g_pts[tr->v[1]], &g_pts[tr->v[2]], &g_pts[q]) <= 0);
                    }
                }
            }
        }
    }
}

/* The corners of the int32 box and random points anywhere in it, with weights up to 2^62 - 1. */
static void test_full_range(void **state)
{
    int weighted, it, iters = vp_test_iters(3);
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (weighted = 0; weighted < 2; ++weighted) {
            int n = 0, i;
            g_pts[n++].p = P(INT32_MIN, INT32_MIN);
            g_pts[n++].p = P(INT32_MAX, INT32_MIN);
            g_pts[n++].p = P(INT32_MAX, INT32_MAX);
            g_pts[n++].p = P(INT32_MIN, INT32_MAX);
            g_pts[n++].p = P(INT32_MIN + 1, INT32_MIN);
            g_pts[n++].p = P(INT32_MAX, INT32_MAX - 1);
            g_pts[n++].p = P(0, 0);
            g_pts[n++].p = P(-1, 1);
            while (n < 120) {
                g_pts[n++].p = P(vp_test_randint(INT32_MIN, INT32_MAX), vp_test_randint(INT32_MIN, INT32_MAX));
            }
            for (i = 0; i < n; ++i) {
                g_pts[i].w = weighted ? vp_test_randint(0, W62 - 1) : 0;
            }
            vp_tri_init(&g_t, weighted != 0);
            insert_all(&g_t, g_pts, n, 1);
            check_global(&g_t, n);
            check_rings(&g_t);
        }
    }
}

/* ---- tests: random property runs up to capacity -------------------------------------------------- */
/* distribution d: 0 uniform wide, 1 small box (duplicates, cocircular, collinear), 2 cluster far out,
 * 3 a few lines, 4 small grid with duplicates, 5 int32 extremes mixed in */
static void make_points(int d, int weighted, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        int64_t x = 0, y = 0, w = 0;
        switch (d) {
        case 0:
            x = vp_test_randint(-(1 << 30), 1 << 30);
            y = vp_test_randint(-(1 << 30), 1 << 30);
            w = vp_test_randint(0, (int64_t)1 << 56);
            break;
        case 1:
            x = vp_test_randint(-30, 30);
            y = vp_test_randint(-30, 30);
            w = vp_test_randint(0, 60);
            break;
        case 2:
            x = 65536000 + vp_test_randint(-5000, 5000);
            y = -65536000 + vp_test_randint(-5000, 5000);
            w = vp_test_randint(0, 2000000);
            break;
        case 3: {
            int64_t c = vp_test_randint(0, 3) * 17 - 20;
            x = vp_test_randint(-400, 400);
            y = (c % 2 == 0) ? 3 * x + c : c * 5; /* slanted lines and horizontal ones */
            w = vp_test_randint(0, 300);
            break;
        }
        case 4:
            x = vp_test_randint(-8, 8) * 3;
            y = vp_test_randint(-8, 8) * 3;
            w = vp_test_randint(0, 20);
            break;
        default:
            if (vp_test_randint(0, 3) == 0) {
                x = vp_test_randint(0, 1) ? INT32_MAX - vp_test_randint(0, 3) : INT32_MIN + vp_test_randint(0, 3);
                y = vp_test_randint(0, 1) ? INT32_MAX - vp_test_randint(0, 3) : INT32_MIN + vp_test_randint(0, 3);
            } else {
                x = vp_test_randint(INT32_MIN, INT32_MAX);
                y = vp_test_randint(INT32_MIN, INT32_MAX);
            }
            w = vp_test_randint(0, W62 - 1);
            break;
        }
        g_pts[i].p = P(x, y);
        g_pts[i].w = weighted ? w : 0;
    }
}

static void test_random_property(void **state)
{
    int it, d, weighted, iters = vp_test_iters(2), hidden_total = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (d = 0; d < 6; ++d) {
            for (weighted = 0; weighted < 2; ++weighted) {
                vp_idx_t tri = 0;
                int q;
                make_points(d, weighted, NMAX);
                vp_tri_init(&g_t, weighted != 0);
                insert_all(&g_t, g_pts, NMAX, 1);
                check_global(&g_t, NMAX);
                check_rings(&g_t);
                if (weighted) {
                    hidden_total += count_state(&g_t, VP_TV_HIDDEN);
                } else if (d == 0) {
                    assert_int_equal(g_t.n_active, NMAX); /* distinct with overwhelming probability */
                }
                /* locate: closed containing triangle, or a ghost whose edge sees the point */
                for (q = 0; q < 200 && g_t.dim == 2; ++q) {
                    vp_ipoint_t p = g_pts[vp_test_randint(0, NMAX - 1)].p;
                    const vp_tri_t *tr;
                    if (q % 2) {
                        p = P(vp_test_randint(INT32_MIN, INT32_MAX), vp_test_randint(INT32_MIN, INT32_MAX));
                    }
                    if (q % 7 == 0) {
                        g_t.hint = VP_NONE; /* the scan fallback */
                    }
                    assert_int_equal(vp_tri_locate(&g_t, p, &tri), VP_OK);
                    tr = &g_t.tri[tri];
                    assert_true(vp_tri_live(tr));
                    if (vp_tri_ghost(tr)) {
                        int k = tr->v[0] == VP_VINF ? 0 : tr->v[1] == VP_VINF ? 1 : 2;
                        assert_int_equal(
                            o_orient(g_t.vert[tr->v[(k + 1) % 3]].p, g_t.vert[tr->v[(k + 2) % 3]].p, p), 1);
                    } else {
                        int i;
                        for (i = 0; i < 3; ++i) {
                            assert_true(o_orient(g_t.vert[tr->v[(i + 1) % 3]].p, g_t.vert[tr->v[(i + 2) % 3]].p,
                                                 p) >= 0);
                        }
                    }
                }
                check_structure(&g_t, 1);
            }
        }
    }
    assert_true(hidden_total > 0);
}

/* Insertion orders that make long walks and many hull changes. */
static void test_orders(void **state)
{
    int weighted, kind, i, n = 200;
    (void)state;
    for (weighted = 0; weighted < 2; ++weighted) {
        for (kind = 0; kind < 4; ++kind) {
            vp_tri_init(&g_t, weighted != 0);
            for (i = 0; i < n; ++i) {
                int64_t x, y;
                switch (kind) {
                case 0: /* sorted by x: each point outside the hull */
                    x = i * 13;
                    y = (i * 7919) % 101;
                    break;
                case 1: /* convex position on a parabola */
                    x = i - n / 2;
                    y = (i - n / 2) * (i - n / 2);
                    break;
                case 2: /* spiral inwards */
                    x = (n - i) * ((i % 4) < 2 ? 1 : -1) * 10;
                    y = (n - i) * ((i % 4) == 1 || (i % 4) == 2 ? 1 : -1) * 10;
                    break;
                default: /* row-major grid */
                    x = i % 15;
                    y = i / 15;
                    break;
                }
                assert_int_equal(ins(&g_t, i, x, y, weighted ? (i * 37) % 50 : 0), VP_OK);
                check_structure(&g_t, 1);
            }
            check_global(&g_t, n);
            check_rings(&g_t);
        }
    }
}

/* ---- tests: brute-force oracles on small sets ---------------------------------------------------- */
static void test_oracle_delaunay(void **state)
{
    int it, iters = vp_test_iters(2000), compared = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        int n = (int)vp_test_randint(3, 12);
        int64_t r = (it % 3 == 0) ? 6 : (it % 3 == 1) ? 1000 : 100000;
        int64_t bx = (it % 5 == 0) ? 65536000 : (it % 5 == 1) ? 2147483647 - 200000 : 0;
        random_points(g_pts, n, bx, -bx, r, 0);
        vp_tri_init(&g_t, false);
        insert_all(&g_t, g_pts, n, 1);
        assert_int_equal(g_t.n_active, n); /* distinct points are never hidden in Delaunay mode */
        if (all_collinear(g_pts, n)) {
            assert_true(g_t.dim <= 1);
            continue;
        }
        assert_int_equal(g_t.dim, 2);
        check_euler_hull(&g_t);
        compared += oracle_faces(&g_t, g_pts, n);
    }
    if (iters >= 40) { /* enough sets for the check to mean something (VP_TEST_ITERS may be small) */
        assert_true(compared > iters / 4);
    }
}

static void test_oracle_regular(void **state)
{
    int it, iters = vp_test_iters(2000), compared = 0, hidden = 0, checked = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        int n = (int)vp_test_randint(3, 12), q;
        int64_t r = (it % 3 == 0) ? 6 : (it % 3 == 1) ? 1000 : 100000;
        int64_t bx = (it % 5 == 0) ? 65536000 : (it % 5 == 1) ? -2147483647 + 200000 : 0;
        random_points(g_pts, n, bx, bx, r, r * r / 2);
        vp_tri_init(&g_t, true);
        insert_all(&g_t, g_pts, n, 1);
        if (all_collinear(g_pts, n)) {
            continue;
        }
        assert_int_equal(g_t.dim, 2);
        for (q = 0; q < n; ++q) {
            int o = oracle_hidden(g_pts, n, q);
            if (o < 0) {
                assert_int_equal(vp_tri_vstate(&g_t, q), VP_TV_HIDDEN);
                ++hidden;
            } else if (o > 0) {
                assert_int_equal(vp_tri_vstate(&g_t, q), VP_TV_ACTIVE);
            }
            checked += o != 0;
        }
        compared += oracle_faces(&g_t, g_pts, n);
        check_euler_hull(&g_t);
    }
    if (iters >= 40) {
        assert_true(compared > iters / 4);
        assert_true(hidden > 0);
        assert_true(checked > iters);
    }
}

/* ---- tests: capacity ----------------------------------------------------------------------------- */
static void test_capacity_max(void **state)
{
    int weighted;
    (void)state;
    for (weighted = 0; weighted < 2; ++weighted) {
        random_points(g_pts, NMAX, 0, 0, 1 << 20, weighted ? 1000 : 0);
        vp_tri_init(&g_t, weighted != 0);
        insert_all(&g_t, g_pts, NMAX, 0);
        check_structure(&g_t, 1);
        if (!weighted) {
            assert_int_equal(g_t.n_active, NMAX);
            assert_int_equal(g_t.n_tri, 2 * NMAX - 2);
        }
        assert_true(g_t.n_slots <= VP_MAX_TRIANGLES);
        check_global(&g_t, NMAX);
    }
}

/* Slots [0, end) handed out: those past n_slots come into use as dead triangles (vp_tri_init leaves
 * them uninitialised), so that only the free list and the slots past end can be given out. */
static void use_slots(vp_triangulation_t *t, uint32_t end)
{
    uint32_t s;
    for (s = t->n_slots; s < end; ++s) {
        t->tri[s].v[0] = t->tri[s].v[1] = t->tri[s].v[2] = VP_NONE;
        t->tri[s].n[0] = t->tri[s].n[1] = t->tri[s].n[2] = VP_NONE;
        t->hid_head[s] = VP_NONE;
        t->mark[s] = 0u;
    }
    t->n_slots = (vp_idx_t)end;
}

static void use_all_slots(vp_triangulation_t *t) { use_slots(t, VP_MAX_TRIANGLES); }

/* the parts of the struct that are not scratch of one insertion */
static void assert_unchanged(const vp_triangulation_t *a, const vp_triangulation_t *b)
{
    size_t nv = b->v_init, ns = b->n_slots, i;
    /* the scalars, then the entries in use: vertices [0, v_init), slots [0, n_slots) (vp_tri_init) */
    assert_int_equal(a->v_init, b->v_init);
    assert_int_equal(a->n_slots, b->n_slots);
    assert_int_equal(a->free_head, b->free_head);
    assert_int_equal(a->n_tri, b->n_tri);
    assert_int_equal(a->n_active, b->n_active);
    assert_int_equal(a->dim, b->dim);
    assert_int_equal(a->weighted, b->weighted);
    assert_int_equal(a->n_line, b->n_line);
    assert_int_equal(a->hint, b->hint);
    assert_int_equal(a->rng, b->rng);
    assert_int_equal(a->v_end, b->v_end);
    assert_int_equal(a->bulk, b->bulk);
    for (i = 0; i < nv; ++i) { /* field by field: the padding of a vertex entry is not state */
        assert_int_equal(a->vert[i].p.x, b->vert[i].p.x);
        assert_int_equal(a->vert[i].p.y, b->vert[i].p.y);
        assert_int_equal(a->vert[i].w, b->vert[i].w);
        assert_int_equal(a->vtri[i], b->vtri[i]);
        assert_int_equal(a->vstate[i], b->vstate[i]);
    }
    assert_memory_equal(a->tri, b->tri, ns * sizeof a->tri[0]);
    assert_memory_equal(a->line, b->line, (size_t)b->n_line * sizeof a->line[0]);
    assert_memory_equal(a->hid_head, b->hid_head, ns * sizeof a->hid_head[0]);
    assert_memory_equal(a->hid_tri, b->hid_tri, nv * sizeof a->hid_tri[0]);
    assert_memory_equal(a->hid_next, b->hid_next, nv * sizeof a->hid_next[0]);
    assert_memory_equal(a->mark, b->mark, ns * sizeof a->mark[0]);
    assert_memory_equal(a->link, b->link, nv * sizeof a->link[0]);
    assert_int_equal(a->link[VP_MAX_GENERATORS], b->link[VP_MAX_GENERATORS]);
}

/* vp_tri_init costs what is used, not the capacity (issue 9): it leaves the arrays alone, and a
 * triangulation started on memory full of garbage (a reused or uninitialised struct) is the one started
 * on zeroed memory, through inserts, a bulk build and removals; the entries past what was used stay
 * untouched. Fails if an array is read before it is brought into use, or cleared over its capacity. */
static void test_init_touches_only_what_is_used(void **state)
{
    static const unsigned char garbage[] = {0xa5u, 0xffu, 0x00u};
    int n = 40, g, weighted, i;
    (void)state;
    for (g = 0; g < 3; ++g) {
        for (weighted = 0; weighted < 2; ++weighted) {
            const unsigned char *tail;
            random_points(g_pts, n, 0, 0, 1000, weighted ? 40000 : 0);
            memset(&g_copy, 0, sizeof g_copy);
            memset(&g_t, garbage[g], sizeof g_t);
            vp_tri_init(&g_copy, weighted != 0);
            vp_tri_init(&g_t, weighted != 0);
            tail = (const unsigned char *)&g_t.vert[VP_MAX_GENERATORS - 1];
            assert_int_equal(tail[0], garbage[g]); /* init wrote no vertex entry */
            assert_int_equal(((const unsigned char *)&g_t.tri[VP_MAX_TRIANGLES - 1])[0], garbage[g]);
            assert_int_equal(g_t.hid_head[VP_MAX_TRIANGLES - 1], (vp_idx_t)(garbage[g] * 0x101u));
            for (i = 0; i < n; ++i) { /* the first half one by one, in index order, then the rest in bulk */
                if (i < n / 2) {
                    assert_int_equal(ins(&g_t, i, g_pts[i].p.x, g_pts[i].p.y, g_pts[i].w), VP_OK);
                    assert_int_equal(ins(&g_copy, i, g_pts[i].p.x, g_pts[i].p.y, g_pts[i].w), VP_OK);
                }
            }
            assert_unchanged(&g_t, &g_copy);
            assert_int_equal(vp_tri_validate(&g_t), VP_OK);
            for (i = 0; i < n / 2; i += 3) {
                assert_int_equal(vp_tri_remove(&g_t, (vp_idx_t)i), VP_OK);
                assert_int_equal(vp_tri_remove(&g_copy, (vp_idx_t)i), VP_OK);
            }
            assert_unchanged(&g_t, &g_copy);
            assert_int_equal(vp_tri_validate(&g_t), VP_OK);
            /* a bulk build on the reused struct: staged vertices are brought into use by vp_tri_stage */
            memset(&g_t, garbage[g], sizeof g_t);
            vp_tri_init(&g_t, weighted != 0);
            vp_tri_init(&g_copy, weighted != 0);
            for (i = 0; i < n; ++i) {
                assert_int_equal(vp_tri_stage(&g_t, (vp_idx_t)i, g_pts[i].p, g_pts[i].w), VP_OK);
                assert_int_equal(vp_tri_stage(&g_copy, (vp_idx_t)i, g_pts[i].p, g_pts[i].w), VP_OK);
            }
            assert_int_equal(vp_tri_insert_all(&g_t, (vp_idx_t)n), VP_OK);
            assert_int_equal(vp_tri_insert_all(&g_copy, (vp_idx_t)n), VP_OK);
            assert_unchanged(&g_t, &g_copy);
            assert_int_equal(vp_tri_validate(&g_t), VP_OK);
            check_global(&g_t, n);
            assert_int_equal(g_t.v_init, n);
            assert_int_equal(tail[0], garbage[g]); /* still untouched past what is used */
            assert_int_equal(vp_tri_vstate(&g_t, VP_MAX_GENERATORS - 1), VP_TV_UNUSED);
        }
    }
}

/* No free slot left: every insertion that needs a new triangle fails with VP_ERR_CAPACITY and changes
 * nothing; insertions that need none (hidden points, a heavier duplicate) still work. */
static void test_capacity_exhausted(void **state)
{
    int n = 50, i;
    (void)state;
    vp_tri_init(&g_t, false);
    random_points(g_pts, n, 0, 0, 1000, 0);
    insert_all(&g_t, g_pts, n, 1);
    assert_int_equal(g_t.free_head, VP_NONE);
    use_all_slots(&g_t); /* the unlisted slots past the old end stay free but unusable */
    assert_int_equal(vp_tri_validate(&g_t), VP_OK);
    {
        const int64_t probes[][2] = {{1, 2}, {5000, 5000}, {-5000, 3}, {0, 0}};
        for (i = 0; i < 4; ++i) {
            int j, dup = 0;
            for (j = 0; j < n; ++j) {
                dup |= g_pts[j].p.x == probes[i][0] && g_pts[j].p.y == probes[i][1];
            }
            if (dup) {
                continue;
            }
            memcpy(&g_copy, &g_t, sizeof g_t);
            assert_int_equal(vp_tri_insert(&g_t, (vp_idx_t)n, P(probes[i][0], probes[i][1]), 0), VP_ERR_CAPACITY);
            assert_unchanged(&g_t, &g_copy);
            assert_int_equal(vp_tri_validate(&g_t), VP_OK);
        }
        /* a point on a hull edge */
        for (i = 0; i < g_t.n_slots; ++i) {
            const vp_tri_t *tr = &g_t.tri[i];
            int k;
            vp_ipoint_t a, b;
            if (!vp_tri_live(tr) || !vp_tri_ghost(tr)) {
                continue;
            }
            k = tr->v[0] == VP_VINF ? 0 : tr->v[1] == VP_VINF ? 1 : 2;
            a = g_t.vert[tr->v[(k + 1) % 3]].p;
            b = g_t.vert[tr->v[(k + 2) % 3]].p;
            if (((a.x + b.x) & 1) == 0 && ((a.y + b.y) & 1) == 0) {
                memcpy(&g_copy, &g_t, sizeof g_t);
                assert_int_equal(vp_tri_insert(&g_t, (vp_idx_t)n, P((a.x + b.x) / 2, (a.y + b.y) / 2), 0),
                                 VP_ERR_CAPACITY);
                assert_unchanged(&g_t, &g_copy);
            }
        }
    }
    /* a duplicate needs nothing */
    assert_int_equal(ins(&g_t, n, g_pts[3].p.x, g_pts[3].p.y, 0), VP_OK);
    assert_int_equal(vp_tri_vstate(&g_t, n), VP_TV_HIDDEN);
    assert_int_equal(vp_tri_validate(&g_t), VP_OK);

    /* regular: a heavier duplicate replaces a vertex with as many triangles as it removes */
    vp_tri_init(&g_t, true);
    random_points(g_pts, n, 0, 0, 1000, 0);
    insert_all(&g_t, g_pts, n, 1);
    assert_int_equal(g_t.free_head, VP_NONE);
    use_all_slots(&g_t);
    memcpy(&g_copy, &g_t, sizeof g_t);
    assert_int_equal(vp_tri_insert(&g_t, (vp_idx_t)n, P(5000, 3), 0), VP_ERR_CAPACITY);
    assert_unchanged(&g_t, &g_copy);
    for (i = 0; i < n; ++i) {
        if (vp_tri_vstate(&g_t, i) == VP_TV_ACTIVE) {
            assert_int_equal(ins(&g_t, n + i, g_pts[i].p.x, g_pts[i].p.y, 1), VP_OK);
            assert_int_equal(vp_tri_vstate(&g_t, n + i), VP_TV_ACTIVE);
            assert_int_equal(vp_tri_vstate(&g_t, i), VP_TV_HIDDEN);
            assert_int_equal(vp_tri_validate(&g_t), VP_OK);
        }
    }
    /* a heavy point hides several vertices: it frees slots, so it fits */
    assert_int_equal(ins(&g_t, 2 * n, 0, 0, 2000000), VP_OK);
    assert_int_equal(vp_tri_validate(&g_t), VP_OK);

    /* the line turning into a triangulation */
    for (i = 0; i < 2; ++i) {
        int k;
        vp_tri_init(&g_t, i != 0);
        for (k = 0; k < 8; ++k) {
            assert_int_equal(ins(&g_t, k, 2 * k, 3 * k, 0), VP_OK);
        }
        use_slots(&g_t, VP_MAX_TRIANGLES - 15); /* 15 < 2 * 8 slots left */
        memcpy(&g_copy, &g_t, sizeof g_t);
        assert_int_equal(vp_tri_insert(&g_t, 8, P(1, 0), 0), VP_ERR_CAPACITY);
        assert_unchanged(&g_t, &g_copy);
        assert_int_equal(vp_tri_validate(&g_t), VP_OK);
        g_t.n_slots = (vp_idx_t)(VP_MAX_TRIANGLES - 16); /* exactly enough (the last slot in use is dead) */
        assert_int_equal(vp_tri_insert(&g_t, 8, P(1, 0), 0), VP_OK);
        assert_int_equal(vp_tri_validate(&g_t), VP_OK);
        assert_int_equal(g_t.n_slots, VP_MAX_TRIANGLES);
    }
}

static void test_invalid_input(void **state)
{
    (void)state;
    vp_tri_init(&g_t, true);
    assert_int_equal(ins(&g_t, 0, 0, 0, 5), VP_OK);
    memcpy(&g_copy, &g_t, sizeof g_t);
    assert_int_equal(vp_tri_insert(&g_t, 1, P(1, 1), -1), VP_ERR_INVALID);
    assert_int_equal(vp_tri_insert(&g_t, 1, P(1, 1), W62), VP_ERR_INVALID);
    assert_unchanged(&g_t, &g_copy);
    assert_int_equal(vp_tri_insert(&g_t, 1, P(1, 1), W62 - 1), VP_OK);
    check_structure(&g_t, 1);
    /* Delaunay mode ignores weights */
    vp_tri_init(&g_t, false);
    assert_int_equal(vp_tri_insert(&g_t, 0, P(1, 1), -1), VP_OK);
    assert_int_equal(g_t.vert[0].w, 0);
    check_structure(&g_t, 1);
}

/* ---- tests: validate rejects broken triangulations ----------------------------------------------- */
/* Flip the edge opposite vertex i of finite triangle s when the quad is strictly convex. */
static int flip(vp_triangulation_t *t, vp_idx_t s, int i)
{
    vp_tri_t *T = &t->tri[s];
    vp_idx_t u = T->n[i], a = T->v[i], b = T->v[(i + 1) % 3], c = T->v[(i + 2) % 3], d, x1, x2, nb, nc;
    vp_tri_t *U = &t->tri[u];
    int j, k;
    if (vp_tri_ghost(T) || vp_tri_ghost(U)) {
        return 0;
    }
    for (j = 0; j < 3 && U->n[j] != s; ++j) {
    }
    d = U->v[j]; /* U = (d, c, b) */
    if (vp_orient(t->vert[a].p, t->vert[b].p, t->vert[d].p) <= 0 ||
        vp_orient(t->vert[a].p, t->vert[d].p, t->vert[c].p) <= 0) {
        return 0;
    }
    nb = T->n[(i + 1) % 3]; /* across (c, a) */
    nc = T->n[(i + 2) % 3]; /* across (a, b) */
    x1 = U->n[(j + 1) % 3]; /* opposite c: across (b, d) */
    x2 = U->n[(j + 2) % 3]; /* opposite b: across (d, c) */
    /* T' = (a, b, d), U' = (a, d, c) */
    T->v[0] = a, T->v[1] = b, T->v[2] = d;
    T->n[0] = x1, T->n[1] = u, T->n[2] = nc;
    U->v[0] = a, U->v[1] = d, U->v[2] = c;
    U->n[0] = x2, U->n[1] = nb, U->n[2] = s;
    for (k = 0; k < 3; ++k) {
        if (t->tri[x1].n[k] == u) t->tri[x1].n[k] = s;
        if (t->tri[nb].n[k] == s) t->tri[nb].n[k] = u;
    }
    t->vtri[a] = s, t->vtri[b] = s, t->vtri[d] = s, t->vtri[c] = u;
    return 1;
}

static void test_validate_rejects(void **state)
{
    int n = 60, s, i, flipped = 0;
    (void)state;
    vp_tri_init(&g_t, false);
    random_points(g_pts, n, 0, 0, 100000, 0);
    insert_all(&g_t, g_pts, n, 1);
    /* a flipped (non-Delaunay) edge; flipping back restores validity */
    for (s = 0; s < g_t.n_slots && flipped < 5; ++s) {
        for (i = 0; i < 3 && flipped < 5; ++i) {
            memcpy(&g_copy, &g_t, sizeof g_t);
            if (vp_tri_live(&g_t.tri[s]) && flip(&g_t, (vp_idx_t)s, i)) {
                /* now tri[s] = (a, b, d) and the old vertex c is strictly inside its circle, unless cocircular */
                const vp_tri_t *tr = &g_t.tri[s];
                vp_idx_t c = g_t.tri[tr->n[1]].v[2];
                if (vp_incircle(g_t.vert[tr->v[0]].p, g_t.vert[tr->v[1]].p, g_t.vert[tr->v[2]].p,
                                g_t.vert[c].p) > 0) {
                    assert_int_equal(vp_tri_validate(&g_t), VP_ERR_INTERNAL);
                    ++flipped;
                }
                assert_int_equal(flip(&g_t, (vp_idx_t)s, 1), 1); /* the new edge (d, a) is opposite v[1] */
                assert_int_equal(vp_tri_validate(&g_t), VP_OK);
                memcpy(&g_t, &g_copy, sizeof g_t);
            }
        }
    }
    assert_true(flipped > 0);
    memcpy(&g_copy, &g_t, sizeof g_t);
#define BREAK_AND_CHECK(...)                                                                                   \
    do {                                                                                                       \
        memcpy(&g_t, &g_copy, sizeof g_t);                                                                     \
        __VA_ARGS__;                                                                                              \
        assert_int_equal(vp_tri_validate(&g_t), VP_ERR_INTERNAL);                                              \
    } while (0)
    for (s = 0; s < g_t.n_slots && !vp_tri_live(&g_t.tri[s]); ++s) {
    }
    BREAK_AND_CHECK(g_t.n_active++);
    BREAK_AND_CHECK(g_t.n_tri--);
    BREAK_AND_CHECK(g_t.tri[s].n[0] = g_t.tri[s].n[1]);
    BREAK_AND_CHECK({ vp_idx_t x = g_t.tri[s].v[0]; g_t.tri[s].v[0] = g_t.tri[s].v[1]; g_t.tri[s].v[1] = x; });
    BREAK_AND_CHECK(g_t.vstate[g_t.tri[s].v[0] == VP_VINF ? g_t.tri[s].v[1] : g_t.tri[s].v[0]] = VP_TV_HIDDEN);
    BREAK_AND_CHECK(g_t.vtri[0] = VP_NONE);
    BREAK_AND_CHECK(g_t.mark[3] = 1);
    BREAK_AND_CHECK(g_t.link[7] = 0);
    BREAK_AND_CHECK(g_t.free_head = (vp_idx_t)s);
    {
        /* reflect a vertex of a finite triangle through the midpoint of its opposite edge */
        int f;
        for (f = 0; f < g_t.n_slots && (!vp_tri_live(&g_t.tri[f]) || vp_tri_ghost(&g_t.tri[f])); ++f) {
        }
        BREAK_AND_CHECK({
            vp_tri_t *tr = &g_t.tri[f];
            vp_ipoint_t b = g_t.vert[tr->v[1]].p, c = g_t.vert[tr->v[2]].p, a = g_t.vert[tr->v[0]].p;
            g_t.vert[tr->v[0]].p = P((int64_t)b.x + c.x - a.x, (int64_t)b.y + c.y - a.y);
        });
    }
    {
        /* a hidden vertex that would be in conflict */
        memcpy(&g_t, &g_copy, sizeof g_t);
        g_t.vert[n].p = P(1, 1);
        g_t.vert[n].w = 0;
        g_t.vtri[n] = VP_NONE;
        g_t.hid_tri[n] = g_t.hid_next[n] = g_t.link[n] = VP_NONE;
        g_t.v_init = (vp_idx_t)(n + 1); /* vertex n comes into use (vp_tri_vstate) */
        g_t.vstate[n] = VP_TV_HIDDEN;
        assert_int_equal(vp_tri_validate(&g_t), VP_ERR_INTERNAL);
        g_t.vstate[n] = VP_TV_UNUSED;
        assert_int_equal(vp_tri_validate(&g_t), VP_OK);
    }
    /* regular: a hidden vertex made heavy is in conflict */
    vp_tri_init(&g_t, true);
    random_points(g_pts, n, 0, 0, 1000, 400000);
    insert_all(&g_t, g_pts, n, 1);
    for (i = 0; i < n && vp_tri_vstate(&g_t, i) != VP_TV_HIDDEN; ++i) {
    }
    assert_true(i < n);
    g_t.vert[i].w = W62 - 1;
    assert_int_equal(vp_tri_validate(&g_t), VP_ERR_INTERNAL);
    /* a line out of order */
    vp_tri_init(&g_t, false);
    for (i = 0; i < 5; ++i) {
        assert_int_equal(ins(&g_t, i, i, 2 * i, 0), VP_OK);
    }
    memcpy(&g_copy, &g_t, sizeof g_t);
    BREAK_AND_CHECK({ vp_idx_t x = g_t.line[1]; g_t.line[1] = g_t.line[2]; g_t.line[2] = x; });
    BREAK_AND_CHECK(g_t.vert[g_t.line[4]].p.y += 1);
    BREAK_AND_CHECK(g_t.dim = 2);
    BREAK_AND_CHECK(g_t.n_line--);
#undef BREAK_AND_CHECK
}

/* A non-Delaunay triangulation (many edges flipped) makes insertions fail the checks before any change,
 * or succeed: an error never leaves a modified structure behind, and the topology stays sound. */
static void test_internal_unchanged(void **state)
{
    int weighted, total_errors = 0, total = 0;
    (void)state;
    for (weighted = 0; weighted < 2; ++weighted) {
        int n = 60, s, i, v = 100, round;
        vp_tri_init(&g_t, weighted != 0);
        random_points(g_pts, n, 0, 0, 1000, weighted ? 20000 : 0);
        insert_all(&g_t, g_pts, n, 1);
        for (round = 0; round < 3; ++round) {
            for (s = 0; s < g_t.n_slots; ++s) {
                if (vp_tri_live(&g_t.tri[s]) && vp_test_randint(0, 1)) {
                    (void)flip(&g_t, (vp_idx_t)s, (int)vp_test_randint(0, 2));
                }
            }
        }
        for (i = 0; i < 400 && v < NMAX; ++i) {
            vp_err_t err;
            memcpy(&g_copy, &g_t, sizeof g_t);
            err = vp_tri_insert(&g_t, (vp_idx_t)v,
                                P(vp_test_randint(-1200, 1200), vp_test_randint(-1200, 1200)),
                                vp_test_randint(0, 20000));
            ++total;
            if (err != VP_OK) {
                assert_int_equal(err, VP_ERR_INTERNAL);
                assert_unchanged(&g_t, &g_copy);
                ++total_errors;
            } else {
                ++v;
            }
            /* links, counts and rings stay consistent whatever the geometry */
            assert_int_equal(g_t.n_tri, 2 * g_t.n_active - 2);
            assert_int_equal(count_state(&g_t, VP_TV_ACTIVE), g_t.n_active);
        }
        check_rings(&g_t);
    }
    print_message("# %d of %d insertions into flipped triangulations refused\n", total_errors, total);
}

/* ---- removal: comparison with a fresh build ------------------------------------------------------ */
/* A triangle as the sorted triple of its vertices' grid points (VP_VINF as the largest point), so that
 * triangulations built in different orders (different slots, different vertex ids of equal duplicates)
 * compare as sets. */
typedef struct {
    int64_t k[6];
} tkey_t;

static tkey_t g_keys_a[VP_MAX_TRIANGLES], g_keys_b[VP_MAX_TRIANGLES], g_keys_c[3 * VP_MAX_TRIANGLES];
static vp_triangulation_t g_fresh, g_before;
static int g_ids[NMAX];

static int tkey_cmp(const void *x, const void *y)
{
    const tkey_t *p = (const tkey_t *)x, *q = (const tkey_t *)y;
    int i;
    for (i = 0; i < 6; ++i) {
        if (p->k[i] != q->k[i]) {
            return p->k[i] < q->k[i] ? -1 : 1;
        }
    }
    return 0;
}

static tkey_t key_of(const vp_triangulation_t *t, const vp_idx_t *v)
{
    int64_t pt[3][2], tmp;
    tkey_t r;
    int i, j;
    for (i = 0; i < 3; ++i) {
        pt[i][0] = v[i] == VP_VINF ? INT64_MAX : t->vert[v[i]].p.x;
        pt[i][1] = v[i] == VP_VINF ? INT64_MAX : t->vert[v[i]].p.y;
    }
    for (i = 0; i < 3; ++i) {
        for (j = i + 1; j < 3; ++j) {
            if (pt[j][0] < pt[i][0] || (pt[j][0] == pt[i][0] && pt[j][1] < pt[i][1])) {
                tmp = pt[i][0], pt[i][0] = pt[j][0], pt[j][0] = tmp;
                tmp = pt[i][1], pt[i][1] = pt[j][1], pt[j][1] = tmp;
            }
        }
    }
    for (i = 0; i < 3; ++i) {
        r.k[2 * i] = pt[i][0];
        r.k[2 * i + 1] = pt[i][1];
    }
    return r;
}

/* The live triangles of t as sorted keys; returns their number. */
static int tri_keys(const vp_triangulation_t *t, tkey_t *out)
{
    int s, n = 0;
    for (s = 0; s < t->n_slots; ++s) {
        if (vp_tri_live(&t->tri[s])) {
            out[n++] = key_of(t, t->tri[s].v);
        }
    }
    qsort(out, (size_t)n, sizeof out[0], tkey_cmp);
    return n;
}

static int in_keys(const tkey_t *set, int n, const tkey_t *k)
{
    return bsearch(k, set, (size_t)n, sizeof set[0], tkey_cmp) != NULL;
}

/* Vertices of one state as sorted (x, y, w) triples (in keys, k[3..5] unused). */
static int state_keys(const vp_triangulation_t *t, int state, tkey_t *out)
{
    int v, n = 0;
    for (v = 0; v < NMAX; ++v) {
        if (vp_tri_vstate(t, v) == state) {
            tkey_t k;
            memset(&k, 0, sizeof k);
            k.k[0] = t->vert[v].p.x;
            k.k[1] = t->vert[v].p.y;
            k.k[2] = t->vert[v].w;
            out[n++] = k;
        }
    }
    qsort(out, (size_t)n, sizeof out[0], tkey_cmp);
    return n;
}

/* Insert the vertices of src that are in use into dst, afresh, in random order. */
static void build_fresh(vp_triangulation_t *dst, const vp_triangulation_t *src)
{
    int v, n = 0, i;
    for (v = 0; v < NMAX; ++v) {
        if (vp_tri_vstate(src, v) != VP_TV_UNUSED) {
            g_ids[n++] = v;
        }
    }
    shuffle(g_ids, n);
    vp_tri_init(dst, src->weighted);
    for (i = 0; i < n; ++i) {
        const vp_tvert_t *x = &src->vert[g_ids[i]];
        assert_int_equal(vp_tri_insert(dst, (vp_idx_t)g_ids[i], x->p, x->w), VP_OK);
    }
}

/* The same triangulation: dimension, active and hidden points (with weights), and the same triangles
 * (dim 2, ghosts included) or the same line (as a set). */
static void assert_same(const vp_triangulation_t *a, const vp_triangulation_t *b)
{
    int na, nb, i;
    assert_int_equal(a->dim, b->dim);
    assert_int_equal(a->n_active, b->n_active);
    for (i = VP_TV_ACTIVE; i <= VP_TV_HIDDEN; ++i) {
        na = state_keys(a, i, g_keys_a);
        nb = state_keys(b, i, g_keys_b);
        assert_int_equal(na, nb);
        assert_memory_equal(g_keys_a, g_keys_b, (size_t)na * sizeof g_keys_a[0]);
    }
    if (a->dim == 2) {
        na = tri_keys(a, g_keys_a);
        nb = tri_keys(b, g_keys_b);
        assert_int_equal(na, nb);
        assert_memory_equal(g_keys_a, g_keys_b, (size_t)na * sizeof g_keys_a[0]);
    }
}

static void assert_same_as_fresh(const vp_triangulation_t *t)
{
    build_fresh(&g_fresh, t);
    check_structure(&g_fresh, 1);
    assert_same(t, &g_fresh);
}

/* The change log of one operation against the state before it (g_before): slot by slot, every slot whose
 * triangle is new (or changed) is in log_new and every slot whose old triangle went is in log_dead with
 * that triangle's vertices; as sets of triangles, the live new ones are all the triangles that were not
 * there before, plus old ones only if they were logged dead too (destroyed and made again). Skipped when
 * log_full is set. Returns 1 when checked. */
static int check_log(const vp_triangulation_t *t, const vp_triangulation_t *before)
{
    int s, i, n_old, n_new, n_dead = 0;
    if (t->log_full) {
        return 0;
    }
    assert_true(t->n_log_new <= VP_TRI_LOG && t->n_log_dead <= VP_TRI_LOG);
    for (s = 0; s < VP_MAX_TRIANGLES; ++s) {
        const vp_tri_t *a = &before->tri[s], *b = &t->tri[s];
        int was = s < before->n_slots && vp_tri_live(a), is = s < t->n_slots && vp_tri_live(b);
        int same = was && is && memcmp(a->v, b->v, sizeof a->v) == 0;
        int in_new = 0, in_dead = 0;
        for (i = 0; i < t->n_log_new; ++i) {
            in_new |= t->log_new[i] == s;
        }
        for (i = 0; i < t->n_log_dead; ++i) {
            in_dead |= t->log_dead[i] == s && memcmp(&t->log_dead_v[3 * i], a->v, sizeof a->v) == 0;
        }
        if (is && !same) {
            assert_true(in_new);
        }
        if (was && !same) {
            assert_true(in_dead);
        }
        if (same && in_new) {
            assert_true(in_dead); /* refilled with the same triangle: both, so a reader stays consistent */
        }
    }
    /* as sets of vertex-point triples */
    n_old = tri_keys(before, g_keys_a);
    n_new = 0;
    for (i = 0; i < t->n_log_new; ++i) {
        vp_idx_t sl = t->log_new[i];
        assert_true(sl < t->n_slots);
        if (vp_tri_live(&t->tri[sl])) {
            g_keys_b[n_new++] = key_of(t, t->tri[sl].v);
        }
    }
    qsort(g_keys_b, (size_t)n_new, sizeof g_keys_b[0], tkey_cmp);
    for (i = 0; i < t->n_log_dead; ++i) {
        /* dead vertex triples, read with the vertices' points before the operation (or now, for a vertex
         * inserted by it) */
        const vp_idx_t *v = &t->log_dead_v[3 * i];
        int j, ok = 1;
        for (j = 0; j < 3; ++j) {
            ok &= v[j] == VP_VINF || (v[j] < NMAX && before->vstate[v[j]] != VP_TV_UNUSED) ||
                  (v[j] < NMAX && t->vstate[v[j]] != VP_TV_UNUSED);
        }
        assert_true(ok);
        g_keys_c[n_dead++] = key_of(before->vstate[v[0] == VP_VINF ? v[1] : v[0]] != VP_TV_UNUSED ? before : t, v);
    }
    qsort(g_keys_c, (size_t)n_dead, sizeof g_keys_c[0], tkey_cmp);
    {
        static tkey_t now[VP_MAX_TRIANGLES];
        int n_now = tri_keys(t, now);
        for (i = 0; i < n_now; ++i) {
            if (!in_keys(g_keys_a, n_old, &now[i])) {
                assert_true(in_keys(g_keys_b, n_new, &now[i])); /* new triangle, logged */
            }
        }
        for (i = 0; i < n_new; ++i) {
            assert_true(in_keys(now, n_now, &g_keys_b[i]));
            if (in_keys(g_keys_a, n_old, &g_keys_b[i])) {
                assert_true(in_keys(g_keys_c, n_dead, &g_keys_b[i]));
            }
        }
        for (i = 0; i < n_old; ++i) {
            if (!in_keys(now, n_now, &g_keys_a[i])) {
                assert_true(in_keys(g_keys_c, n_dead, &g_keys_a[i])); /* gone, logged */
            }
        }
    }
    return 1;
}

/* Remove v with every check: validate, the log against the state before, the hint and the vertex links of
 * the star's vertices (validate), v UNUSED. */
static int g_logs_checked;
static void rem(vp_triangulation_t *t, int v)
{
    memcpy(&g_before, t, sizeof *t);
    vp_tri_log_reset(t);
    assert_int_equal(vp_tri_remove(t, (vp_idx_t)v), VP_OK);
    assert_int_equal(vp_tri_vstate(t, v), VP_TV_UNUSED);
    check_structure(t, 1);
    if (t->dim == 2) {
        assert_true(t->hint < t->n_slots && vp_tri_live(&t->tri[t->hint]));
    }
    if (g_before.dim < 2 || t->dim < 2) { /* (dim 2 -> 2 may also pass through a line: 3 vertices left) */
        assert_true(t->log_full || vp_tri_vstate(&g_before, v) == VP_TV_HIDDEN);
    }
    g_logs_checked += check_log(t, &g_before);
}

/* Insert with the same checks. */
static void ins_checked(vp_triangulation_t *t, int v, vp_ipoint_t p, int64_t w)
{
    memcpy(&g_before, t, sizeof *t);
    vp_tri_log_reset(t);
    assert_int_equal(ins(t, v, p.x, p.y, w), VP_OK);
    check_structure(t, 1);
    g_logs_checked += check_log(t, &g_before);
}

static int count_used(const vp_triangulation_t *t) { return NMAX - count_state(t, VP_TV_UNUSED); }

/* A random used / unused vertex id. */
static int pick(const vp_triangulation_t *t, int used)
{
    int v;
    do {
        v = (int)vp_test_randint(0, NMAX - 1);
    } while ((vp_tri_vstate(t, v) != VP_TV_UNUSED) != used);
    return v;
}

/* ---- tests: removal ----------------------------------------------------------------------------- */
/* ---- bulk build (vp_tri_stage + vp_tri_insert_all, BRIO / Hilbert order) ----------------------- */
static vp_triangulation_t g_seq;

static void build_bulk(vp_triangulation_t *t, int weighted, int n)
{
    int i;
    vp_tri_init(t, weighted != 0);
    for (i = 0; i < n; ++i) {
        assert_int_equal(vp_tri_stage(t, (vp_idx_t)i, g_pts[i].p, g_pts[i].w), VP_OK);
        assert_int_equal(vp_tri_vstate(t, i), VP_TV_STAGED);
    }
    assert_int_equal(vp_tri_insert_all(t, (vp_idx_t)n), VP_OK);
}

static void build_in_index_order(vp_triangulation_t *t, int weighted, int n)
{
    int i;
    vp_tri_init(t, weighted != 0);
    for (i = 0; i < n; ++i) {
        assert_int_equal(vp_tri_insert(t, (vp_idx_t)i, g_pts[i].p, g_pts[i].w), VP_OK);
    }
}

/* The bulk build equals the insertion in index order: structure valid, every vertex (by index) in the
 * same state, and, where the input has no ties (general position), the same triangles. On inputs
 * with ties (lattices, cocircular and collinear sets) the triangles may differ but both are valid. */
static void test_insert_all_equals_sequential(void **state)
{
    (void)state;
    int iters = vp_test_iters(60), it, d, weighted, compared = 0;
    for (it = 0; it < iters; ++it) {
        for (d = 0; d < 6; ++d) {
            for (weighted = 0; weighted < 2; ++weighted) {
                int n = (int)vp_test_randint(0, NMAX), i;
                /* random over wide ranges: ties unlikely (d 5 puts points in the corners: square ties) */
                int general = d == 0 || d == 2;
                make_points(d, weighted, n);
                build_bulk(&g_t, weighted, n);
                check_structure(&g_t, 1);
                build_in_index_order(&g_seq, weighted, n);
                if (!weighted || general) { /* weighted ties (coplanar lifted points) may hide either one */
                    for (i = 0; i < n; ++i) {
                        assert_int_equal(vp_tri_vstate(&g_t, i), vp_tri_vstate(&g_seq, i));
                    }
                }
                if (general && n > 0) {
                    assert_same(&g_t, &g_seq);
                    ++compared;
                }
            }
        }
    }
    printf("# bulk build: %d general-position builds compared triangle by triangle\n", compared);
    assert_true(compared > 0);
}

/* A bulk build into a triangulation emptied by removals (dim -1 with free slots below n_slots): the sort's
 * records go in the slots above n_slots, or, when they do not fit there, the free slots are dropped;
 * either way the free list stays whole (no leak, validate) and the result is the triangulation of a
 * fresh bulk build. Small refills (records above n_slots) and near-capacity ones (the pool dropped). */
static void test_insert_all_after_emptied(void **state)
{
    int iters = vp_test_iters(8), it, weighted, dropped = 0, above = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (weighted = 0; weighted < 2; ++weighted) {
            int big = it % 2, m = big ? NMAX : 40, n = big ? NMAX - (int)vp_test_randint(0, 5) : 30, i;
            uint32_t slots;
            make_points(0, weighted, m);
            build_bulk(&g_t, weighted, m);
            for (i = 0; i < m; ++i) {
                g_order[i] = i;
            }
            shuffle(g_order, m);
            for (i = 0; i < m; ++i) {
                if (vp_tri_vstate(&g_t, g_order[i]) != VP_TV_UNUSED) {
                    assert_int_equal(vp_tri_remove(&g_t, (vp_idx_t)g_order[i]), VP_OK);
                }
            }
            assert_int_equal(g_t.dim, -1);
            check_structure(&g_t, 1);
            slots = g_t.n_slots;
            assert_true(slots > 0u);
            make_points(0, weighted, n);
            for (i = 0; i < n; ++i) {
                assert_int_equal(vp_tri_stage(&g_t, (vp_idx_t)i, g_pts[i].p, g_pts[i].w), VP_OK);
            }
            assert_int_equal(vp_tri_insert_all(&g_t, (vp_idx_t)n), VP_OK);
            check_structure(&g_t, 1);
            dropped += slots + (uint32_t)n > (uint32_t)VP_MAX_TRIANGLES;
            above += slots + (uint32_t)n <= (uint32_t)VP_MAX_TRIANGLES;
            build_bulk(&g_seq, weighted, n);
            assert_same(&g_t, &g_seq);
        }
    }
    assert_true(iters < 2 || (dropped > 0 && above > 0));
}

/* Regression guard of the canonical duplicate rule: many vertices on few points, equal weights per point:
 * the lowest index of each group is the active one, whatever the BRIO order put first. */
static void test_insert_all_duplicates_lowest_index(void **state)
{
    (void)state;
    int iters = vp_test_iters(40), it, weighted;
    for (it = 0; it < iters; ++it) {
        for (weighted = 0; weighted < 2; ++weighted) {
            int n = NMAX, groups = (int)vp_test_randint(3, 9), i, j;
            pt_t base[9];
            for (j = 0; j < groups; ++j) {
                base[j].p = P(vp_test_randint(-1000, 1000), vp_test_randint(-1000, 1000));
                base[j].w = weighted ? vp_test_randint(0, 5000) : 0;
            }
            for (i = 0; i < n; ++i) {
                g_pts[i] = base[vp_test_randint(0, groups - 1)];
            }
            build_bulk(&g_t, weighted, n);
            check_structure(&g_t, 1);
            for (i = 0; i < n; ++i) {
                int first = 1;
                for (j = 0; j < i; ++j) {
                    if (g_pts[j].p.x == g_pts[i].p.x && g_pts[j].p.y == g_pts[i].p.y) {
                        first = 0;
                    }
                }
                if (!first) {
                    assert_int_equal(vp_tri_vstate(&g_t, i), VP_TV_HIDDEN);
                } else if (g_t.dim == 2 && !weighted) {
                    assert_int_equal(vp_tri_vstate(&g_t, i), VP_TV_ACTIVE);
                }
            }
            build_in_index_order(&g_seq, weighted, n);
            if (g_t.dim == 2) {
                for (i = 0; i < n; ++i) {
                    assert_int_equal(vp_tri_vstate(&g_t, i), vp_tri_vstate(&g_seq, i));
                }
            }
        }
    }
}

static void test_insert_all_invalid(void **state)
{
    (void)state;
    vp_tri_init(&g_t, false);
    assert_int_equal(vp_tri_insert_all(&g_t, 0), VP_OK); /* nothing to do */
    assert_int_equal(g_t.dim, -1);
    assert_int_equal(vp_tri_insert_all(&g_t, 1), VP_ERR_INVALID); /* vertex 0 not staged */
    assert_int_equal(vp_tri_stage(&g_t, 0, P(0, 0), 0), VP_OK);
    assert_int_equal(vp_tri_insert_all(&g_t, 2), VP_ERR_INVALID); /* vertex 1 not staged */
    assert_int_equal(vp_tri_insert_all(&g_t, (vp_idx_t)(NMAX + 1)), VP_ERR_INVALID);
    assert_int_equal(vp_tri_vstate(&g_t, 0), VP_TV_STAGED);
    assert_int_equal(vp_tri_insert_all(&g_t, 1), VP_OK);
    assert_int_equal(vp_tri_vstate(&g_t, 0), VP_TV_ACTIVE);
    assert_int_equal(vp_tri_stage(&g_t, 1, P(5, 0), 0), VP_OK);
    assert_int_equal(vp_tri_insert_all(&g_t, 2), VP_ERR_INVALID); /* not empty any more */
    vp_tri_init(&g_t, true);
    assert_int_equal(vp_tri_stage(&g_t, 0, P(0, 0), -1), VP_ERR_INVALID);
    assert_int_equal(vp_tri_stage(&g_t, 0, P(0, 0), W62), VP_ERR_INVALID);
    assert_int_equal(vp_tri_vstate(&g_t, 0), VP_TV_UNUSED);
}

/* Location after a bulk build: every query point, inside or outside the hull, far from the previous
 * one (the jump), lands in a triangle that contains it (or a ghost that sees it). */
static void test_locate_jump(void **state)
{
    (void)state;
    int iters = vp_test_iters(200), it, k;
    make_points(0, 0, NMAX);
    build_bulk(&g_t, 0, NMAX);
    for (it = 0; it < iters; ++it) {
        vp_idx_t s = VP_NONE;
        vp_ipoint_t q = P(vp_test_randint(INT32_MIN + 1, INT32_MAX), vp_test_randint(INT32_MIN + 1, INT32_MAX));
        const vp_tri_t *tr;
        assert_int_equal(vp_tri_locate(&g_t, q, &s), VP_OK);
        tr = &g_t.tri[s];
        assert_true(vp_tri_live(tr));
        for (k = 0; k < 3; ++k) {
            vp_idx_t a = tr->v[(k + 1) % 3], b = tr->v[(k + 2) % 3];
            if (vp_tri_ghost(tr)) {
                if (tr->v[k] == VP_VINF) {
                    assert_true(o_orient(g_t.vert[a].p, g_t.vert[b].p, q) >= 0);
                }
            } else {
                assert_true(o_orient(g_t.vert[a].p, g_t.vert[b].p, q) >= 0);
            }
        }
    }
    check_structure(&g_t, 1);
}

static void test_remove_invalid(void **state)
{
    int weighted;
    (void)state;
    for (weighted = 0; weighted < 2; ++weighted) {
        vp_tri_init(&g_t, weighted != 0);
        assert_int_equal(vp_tri_remove(&g_t, 0), VP_ERR_INVALID);
        random_points(g_pts, 30, 0, 0, 1000, weighted ? 100000 : 0);
        insert_all(&g_t, g_pts, 30, 0);
        memcpy(&g_copy, &g_t, sizeof g_t);
        assert_int_equal(vp_tri_remove(&g_t, 30), VP_ERR_INVALID);
        assert_int_equal(vp_tri_remove(&g_t, NMAX - 1), VP_ERR_INVALID);
        assert_memory_equal(&g_t, &g_copy, sizeof g_t);
        rem(&g_t, 7);
        memcpy(&g_copy, &g_t, sizeof g_t);
        assert_int_equal(vp_tri_remove(&g_t, 7), VP_ERR_INVALID); /* twice */
        assert_memory_equal(&g_t, &g_copy, sizeof g_t);
        ins_checked(&g_t, 7, g_pts[7].p, g_pts[7].w); /* and back */
        assert_same_as_fresh(&g_t);
    }
}

/* 0, 1, 2, 3 points: every dimension drop, both modes, with duplicates that get uncovered. */
static void test_remove_small(void **state)
{
    int weighted;
    (void)state;
    for (weighted = 0; weighted < 2; ++weighted) {
        vp_tri_init(&g_t, weighted != 0);
        ins_checked(&g_t, 0, P(0, 0), 10);
        ins_checked(&g_t, 1, P(0, 0), 5); /* duplicate, hidden */
        assert_int_equal(vp_tri_vstate(&g_t, 1), VP_TV_HIDDEN);
        rem(&g_t, 0); /* dim 0 -> 0: the duplicate takes over */
        assert_int_equal(vp_tri_vstate(&g_t, 1), VP_TV_ACTIVE);
        assert_int_equal(g_t.dim, 0);
        rem(&g_t, 1);
        assert_int_equal(g_t.dim, -1);
        assert_int_equal(g_t.n_active, 0);
        /* a triangle with a duplicate of a corner, then down to nothing */
        ins_checked(&g_t, 0, P(0, 0), 0);
        ins_checked(&g_t, 1, P(100, 0), 0);
        ins_checked(&g_t, 2, P(0, 100), 0);
        ins_checked(&g_t, 3, P(100, 0), 0); /* hidden duplicate of 1 */
        assert_int_equal(g_t.dim, 2);
        assert_same_as_fresh(&g_t);
        rem(&g_t, 1); /* 2 -> 2: the duplicate 3 replaces 1 */
        assert_int_equal(g_t.dim, 2);
        assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_ACTIVE);
        assert_same_as_fresh(&g_t);
        rem(&g_t, 2); /* 2 -> 1 */
        assert_int_equal(g_t.dim, 1);
        assert_same_as_fresh(&g_t);
        rem(&g_t, 0); /* 1 -> 0 */
        assert_int_equal(g_t.dim, 0);
        rem(&g_t, 3); /* 0 -> -1 */
        assert_int_equal(g_t.dim, -1);
        check_structure(&g_t, 1);
        /* the last off-line vertex of a fan: back to the line */
        vp_tri_init(&g_t, weighted != 0);
        {
            int i;
            for (i = 0; i < 10; ++i) {
                ins_checked(&g_t, i, P(10 * i, 20 * i), weighted ? 50 : 0);
            }
            ins_checked(&g_t, 10, P(0, 50), 0);
            assert_int_equal(g_t.dim, 2);
            ins_checked(&g_t, 11, P(20, 45), 0); /* inside the fan */
            ins_checked(&g_t, 12, P(40, 79), 0);
            rem(&g_t, 11);
            rem(&g_t, 12);
            assert_int_equal(g_t.dim, 2);
            rem(&g_t, 10);
            assert_int_equal(g_t.dim, 1);
            assert_int_equal(g_t.n_line, 10);
            assert_same_as_fresh(&g_t);
        }
    }
}

/* A heavy vertex hides lighter ones; removing it uncovers them (hand-made), also through a hull vertex
 * and a hidden vertex that stays hidden. */
static void test_remove_uncovers(void **state)
{
    (void)state;
    vp_tri_init(&g_t, true);
    ins_checked(&g_t, 0, P(0, 0), 0);
    ins_checked(&g_t, 1, P(1000, 0), 0);
    ins_checked(&g_t, 2, P(0, 1000), 0);
    ins_checked(&g_t, 3, P(300, 300), 0);
    ins_checked(&g_t, 4, P(250, 320), 0);
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_ACTIVE);
    assert_int_equal(vp_tri_vstate(&g_t, 4), VP_TV_ACTIVE);
    ins_checked(&g_t, 5, P(280, 300), 200000); /* hides 3 and 4 */
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_HIDDEN);
    assert_int_equal(vp_tri_vstate(&g_t, 4), VP_TV_HIDDEN);
    ins_checked(&g_t, 6, P(200, 200), 10); /* inserted hidden */
    assert_int_equal(vp_tri_vstate(&g_t, 6), VP_TV_HIDDEN);
    ins_checked(&g_t, 7, P(600, 100), 0);
    assert_same_as_fresh(&g_t);
    rem(&g_t, 5);
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_ACTIVE);
    assert_int_equal(vp_tri_vstate(&g_t, 4), VP_TV_ACTIVE);
    assert_same_as_fresh(&g_t);
    check_global(&g_t, 8);
    /* a heavy hull vertex hides a near one; removing it makes that one a hull vertex */
    vp_tri_init(&g_t, true);
    ins_checked(&g_t, 0, P(0, 0), 0);
    ins_checked(&g_t, 1, P(1000, 0), 0);
    ins_checked(&g_t, 2, P(500, 800), 0);
    ins_checked(&g_t, 3, P(500, 10), 0);
    ins_checked(&g_t, 4, P(500, -10), 100000);
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_HIDDEN);
    rem(&g_t, 4);
    assert_int_equal(vp_tri_vstate(&g_t, 3), VP_TV_ACTIVE);
    assert_same_as_fresh(&g_t);
    /* removing a hidden vertex changes nothing else */
    ins_checked(&g_t, 5, P(500, 300), 1000);
    ins_checked(&g_t, 6, P(510, 300), 1000);
    ins_checked(&g_t, 7, P(505, 300), 0);
    assert_int_equal(vp_tri_vstate(&g_t, 7), VP_TV_HIDDEN);
    memcpy(&g_copy, &g_t, sizeof g_t);
    rem(&g_t, 7);
    assert_memory_equal(g_t.tri, g_copy.tri, sizeof g_t.tri);
    assert_int_equal(g_t.n_log_new + g_t.n_log_dead, 0);
    assert_same_as_fresh(&g_t);
}

/* Ties on the polygon: x lies on the hull edge p r with its lifted point exactly on the chord (active,
 * depending on the order), so the ear (r, q, p) has x on its plane and on its closed edge: it must not be
 * cut, nor the flat ear (p, x, r). */
static void test_remove_flat(void **state)
{
    static const int orders[5][5] = {{0, 1, 2, 3, 4}, {2, 1, 0, 3, 4}, {2, 3, 1, 0, 4}, {3, 4, 2, 1, 0}, {1, 2, 3, 4, 0}};
    const int64_t xy[5][3] = {{-10, 0, 200}, {10, 0, 200}, {0, 0, 100}, {0, 10, 0}, {0, 3, 100}}; /* p r x q v */
    int o, k, flat = 0;
    (void)state;
    for (o = 0; o < 5; ++o) {
        vp_tri_init(&g_t, true);
        for (k = 0; k < 5; ++k) {
            int v = orders[o][k];
            ins_checked(&g_t, v, P(xy[v][0], xy[v][1]), xy[v][2]);
        }
        assert_int_equal(vp_tri_vstate(&g_t, 4), VP_TV_ACTIVE);
        flat += vp_tri_vstate(&g_t, 2) == VP_TV_ACTIVE;
        rem(&g_t, 4);
        check_global(&g_t, 5);
        assert_int_equal(g_t.n_active, 4 - (vp_tri_vstate(&g_t, 2) == VP_TV_HIDDEN));
        rem(&g_t, 3); /* then the line p x r, where the 1D rules hide x */
        assert_int_equal(g_t.dim, 1);
        assert_int_equal(vp_tri_vstate(&g_t, 2), VP_TV_HIDDEN);
    }
    assert_true(flat >= 3);
}

/* Hull vertices only, again and again: the polygon holds VP_VINF, ghost ears are cut. */
static void test_remove_hull(void **state)
{
    int it, iters = vp_test_iters(20), weighted;
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (weighted = 0; weighted < 2; ++weighted) {
            int n = 80;
            random_points(g_pts, n, 0, 0, 1 << 20, weighted ? (int64_t)1 << 34 : 0);
            vp_tri_init(&g_t, weighted != 0);
            insert_all(&g_t, g_pts, n, 0);
            while (g_t.dim == 2) {
                int s, v = -1;
                for (s = 0; s < g_t.n_slots && v < 0; ++s) {
                    const vp_tri_t *tr = &g_t.tri[s];
                    if (vp_tri_live(tr) && vp_tri_ghost(tr) && vp_test_randint(0, 3) == 0) {
                        v = tr->v[0] != VP_VINF ? tr->v[0] : tr->v[1];
                    }
                }
                if (v >= 0) {
                    rem(&g_t, v);
                    assert_same_as_fresh(&g_t);
                }
            }
        }
    }
}

/* The removal of a hull vertex does not depend on which triangle of its star vtri[] names: the star is
 * collected in one walk from there and rotated so that VP_VINF comes last (vp_star_collect), and the
 * result, slot for slot, is the same from every start (and equals a fresh build). Interior vertices: the
 * same triangulation from every start (their slots may differ) in general position; with ties
 * (cocircular holes) each start gives a valid triangulation (rem validates it and checks its log). Both
 * modes, random and cocircular sets. */
static int remove_from_every_start(int v, int ties)
{
    vp_idx_t ring[64], start = g_copy.vtri[v], cur = start;
    int n = 0, k, hull = 0;
    do { /* the star's triangles, by the ring (counter-clockwise around v) */
        const vp_tri_t *tr = &g_copy.tri[cur];
        int i = tr->v[0] == v ? 0 : tr->v[1] == v ? 1 : 2;
        assert_int_equal(tr->v[i], v);
        assert_true(n < 64);
        ring[n++] = cur;
        hull |= vp_tri_ghost(tr);
        cur = tr->n[(i + 1) % 3];
    } while (cur != start);
    for (k = 0; k < n; ++k) {
        memcpy(&g_seq, &g_copy, sizeof g_seq);
        g_seq.vtri[v] = ring[k];
        rem(&g_seq, v);
        if (k == 0) {
            memcpy(&g_t, &g_seq, sizeof g_t);
            if (!ties) {
                assert_same_as_fresh(&g_t);
            }
        } else if (hull) {
            assert_int_equal(g_seq.n_slots, g_t.n_slots);
            assert_int_equal(g_seq.free_head, g_t.free_head);
            assert_int_equal(g_seq.hint, g_t.hint);
            assert_memory_equal(g_seq.tri, g_t.tri, (size_t)g_t.n_slots * sizeof g_t.tri[0]);
            assert_memory_equal(g_seq.vtri, g_t.vtri, (size_t)g_t.v_init * sizeof g_t.vtri[0]);
            assert_memory_equal(g_seq.vstate, g_t.vstate, (size_t)g_t.v_init);
            assert_memory_equal(g_seq.log_new, g_t.log_new, (size_t)g_t.n_log_new * sizeof g_t.log_new[0]);
        } else if (!ties) { /* with ties (cocircular holes) the interior's triangles depend on the start */
            assert_same(&g_seq, &g_t);
        }
    }
    return hull;
}

static void test_remove_from_every_start(void **state)
{
    int it, iters = vp_test_iters(6), weighted, hulls = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        for (weighted = 0; weighted < 2; ++weighted) {
            int n, i;
            if (it % 2 == 0) {
                n = 60;
                random_points(g_pts, n, 0, 0, 1 << 20, weighted ? (int64_t)1 << 34 : 0);
            } else {
                n = circle65(g_pts, 0, 0, weighted ? 12345 : 0); /* cocircular: ties in every hole */
                g_pts[n].p = P(0, 0);
                g_pts[n++].w = weighted ? 12345 : 0;
            }
            vp_tri_init(&g_copy, weighted != 0);
            insert_all(&g_copy, g_pts, n, 0);
            for (i = 0; i < n && g_copy.dim == 2 && g_copy.n_active > 4; ++i) {
                int v = (int)vp_test_randint(0, n - 1);
                if (vp_tri_vstate(&g_copy, v) != VP_TV_ACTIVE) {
                    continue;
                }
                hulls += remove_from_every_start(v, it % 2);
                memcpy(&g_seq, &g_copy, sizeof g_seq); /* carry on from the removal */
                rem(&g_seq, v);
                memcpy(&g_copy, &g_seq, sizeof g_copy);
            }
        }
    }
    assert_true(hulls > 0); /* the rotation was exercised */
}

/* Random sequences of insertions and removals, up to capacity and back to empty, both modes: after each
 * operation the structure validates and its log is right; it equals a fresh build of the vertices in use
 * (after each operation while small, every few operations when large, and at the turning points). */
static void run_sequence(int weighted, int64_t r, int64_t wmax, int n_ops, int *uncovered, int *compared)
{
    int op, target_hi = (int)vp_test_randint(NMAX / 2, NMAX), growing = 1;
    vp_tri_init(&g_t, weighted != 0);
    for (op = 0; op < n_ops; ++op) {
        int used = count_used(&g_t), insert;
        if (growing && used >= target_hi) {
            growing = 0;
            assert_same_as_fresh(&g_t), ++*compared;
        } else if (!growing && used == 0) {
            growing = 1;
            target_hi = (int)vp_test_randint(3, NMAX);
        }
        insert = used == 0 || (used < NMAX && vp_test_randint(0, 99) < (growing ? 75 : 25));
        if (insert) {
            int v = pick(&g_t, 0), dup, j;
            vp_ipoint_t p;
            do { /* distinct positions: the comparison with a fresh build needs no tie */
                p = P(vp_test_randint(-r, r), vp_test_randint(-r, r));
                dup = 0;
                for (j = 0; j < NMAX; ++j) {
                    dup |= vp_tri_vstate(&g_t, j) != VP_TV_UNUSED && g_t.vert[j].p.x == p.x && g_t.vert[j].p.y == p.y;
                }
            } while (dup);
            ins_checked(&g_t, v, p, weighted ? vp_test_randint(0, wmax) : 0);
        } else {
            int v = pick(&g_t, 1), q;
            static uint8_t was_hidden[NMAX];
            for (q = 0; q < NMAX; ++q) {
                was_hidden[q] = vp_tri_vstate(&g_t, q) == VP_TV_HIDDEN;
            }
            rem(&g_t, v);
            for (q = 0; q < NMAX; ++q) {
                *uncovered += was_hidden[q] && vp_tri_vstate(&g_t, q) == VP_TV_ACTIVE;
            }
        }
        if (used < 40 || op % 16 == 0) {
            assert_same_as_fresh(&g_t), ++*compared;
        }
    }
    assert_same_as_fresh(&g_t), ++*compared;
}

static void test_remove_random(void **state)
{
    int it, iters = vp_test_iters(3), uncovered = 0, compared = 0;
    (void)state;
    g_logs_checked = 0;
    for (it = 0; it < iters; ++it) {
        run_sequence(0, 1 << 20, 0, 1500, &uncovered, &compared);
        run_sequence(1, 1 << 20, (int64_t)1 << 36, 1500, &uncovered, &compared); /* weights ~ spacing^2 */
        run_sequence(1, 1000, 40000, 1500, &uncovered, &compared);
    }
    print_message("# %d comparisons with a fresh build, %d logs checked, %d hidden vertices uncovered\n", compared,
                  g_logs_checked, uncovered);
    assert_true(uncovered > 0);
    assert_true(g_logs_checked > 1000 * iters);
}

/* Many small sets, each removed down to nothing in random order, compared with a fresh build after every
 * step: hull vertices, dimension drops 2 -> 1 -> 0 -> -1, hidden ones uncovered. */
static void test_remove_all(void **state)
{
    int it, iters = vp_test_iters(300), drops = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        int weighted = it % 2, n = (int)vp_test_randint(1, 25), i;
        int64_t r = (it % 3 == 0) ? 20 : 100000;
        random_points(g_pts, n, 0, 0, r, weighted ? r * r / 2 : 0);
        vp_tri_init(&g_t, weighted != 0);
        insert_all(&g_t, g_pts, n, 1);
        for (i = 0; i < n; ++i) {
            g_order[i] = i;
        }
        shuffle(g_order, n);
        for (i = 0; i < n; ++i) {
            int d0 = g_t.dim;
            rem(&g_t, g_order[i]);
            drops += g_t.dim < d0;
            if (r > 20) {
                assert_same_as_fresh(&g_t);
            } else {
                check_global(&g_t, NMAX);
            }
        }
        assert_int_equal(g_t.dim, -1);
        assert_int_equal(g_t.n_tri, 0);
    }
    if (iters >= 40) {
        assert_true(drops > iters);
    }
}

/* Collinear sets (weighted ones hide points in one dimension): removal on the line, then off-line points
 * inserted and removed again. */
static void test_remove_line(void **state)
{
    int it, iters = vp_test_iters(60);
    (void)state;
    for (it = 0; it < iters; ++it) {
        int weighted = it % 2, n = (int)vp_test_randint(2, 60), i, k;
        vp_tri_init(&g_t, weighted != 0);
        for (i = 0; i < n; ++i) {
            int64_t s = vp_test_randint(-100, 100);
            ins_checked(&g_t, i, P(7 + 3 * s, -3 + 2 * s), weighted ? vp_test_randint(0, 300) : 0);
        }
        assert_true(g_t.dim <= 1);
        assert_same_as_fresh(&g_t);
        for (k = 0; k < 3 && count_used(&g_t) > 0; ++k) {
            rem(&g_t, pick(&g_t, 1));
            assert_same_as_fresh(&g_t);
        }
        /* off the line and back */
        ins_checked(&g_t, NMAX - 1, P(7 + 3 * 5 - 2, -3 + 2 * 5 + 3), 0);
        rem(&g_t, NMAX - 1);
        assert_true(g_t.dim <= 1);
        assert_same_as_fresh(&g_t);
        while (count_used(&g_t) > 0) {
            rem(&g_t, pick(&g_t, 1));
            assert_same_as_fresh(&g_t);
        }
    }
}

/* The centre of a ring of 100 points: a vertex of degree 100. */
static void test_remove_high_degree(void **state)
{
    int weighted, i, n = 100;
    (void)state;
    for (weighted = 0; weighted < 2; ++weighted) {
        vp_idx_t deg = 0;
        vp_tri_init(&g_t, weighted != 0);
        for (i = 0; i < n; ++i) {
            double a = 2.0 * 3.14159265358979 * i / n; /* jittered: no four points cocircular */
            ins_checked(&g_t, i,
                        P((int64_t)(1000000.0 * cos(a)) + vp_test_randint(-9, 9),
                          (int64_t)(1000000.0 * sin(a)) + vp_test_randint(-9, 9)),
                        weighted ? vp_test_randint(0, 1000000) : 0);
        }
        ins_checked(&g_t, n, P(3, -2), weighted ? 4000000 : 0);
        assert_int_equal(vp_tri_ring(&g_t, (vp_idx_t)n, g_ring, VP_MAX_TRIANGLES, &deg), VP_OK);
        assert_int_equal(deg, g_t.n_active - 1);
        rem(&g_t, n);
        assert_same_as_fresh(&g_t);
        /* and a hull vertex of high degree: the apex of a fan over a 100-point chord */
        vp_tri_init(&g_t, weighted != 0);
        for (i = 0; i < n; ++i) {
            /* jittered in x AND y: with y = (i - 50)^2 exact, the pairs i, 100 - i share a y, and two pairs
             * whose x jitters have the same sum form an isosceles trapezoid (four cocircular points: the
             * triangulation is not unique, and a removal may rightly differ from a fresh build) */
            ins_checked(&g_t, i,
                        P(i * 1000 + vp_test_randint(-9, 9), (int64_t)(i - 50) * (i - 50) * 16 + vp_test_randint(-9, 9)),
                        weighted ? vp_test_randint(0, 100) : 0);
        }
        ins_checked(&g_t, n, P(50000, -1000000), 0);
        rem(&g_t, n);
        assert_same_as_fresh(&g_t);
    }
}

/* Cocircular and grid sets: the triangulation is not unique; every removal must still validate and keep
 * the empty-circle / power property against every point in use. */
static void test_remove_degenerate(void **state)
{
    int it, iters = vp_test_iters(4);
    (void)state;
    for (it = 0; it < iters; ++it) {
        int weighted;
        for (weighted = 0; weighted < 2; ++weighted) {
            int n = 0, i, j;
            /* the 36 points of x^2 + y^2 = 65^2, its centre, the 12 of radius 5 */
            n = circle65(g_pts, 0, 0, weighted ? 12345 : 0);
            g_pts[n].p = P(0, 0);
            g_pts[n++].w = weighted ? 12345 : 0;
            vp_tri_init(&g_t, weighted != 0);
            insert_all(&g_t, g_pts, n, 0);
            for (i = 0; i < n; ++i) {
                g_order[i] = i;
            }
            shuffle(g_order, n);
            for (i = 0; i < n; ++i) {
                rem(&g_t, g_order[i]);
                check_global(&g_t, NMAX);
                if (i % 3 == 0 && i + 1 < n) { /* put some back */
                    ins_checked(&g_t, g_order[i], g_pts[g_order[i]].p, g_pts[g_order[i]].w);
                    rem(&g_t, g_order[i]);
                }
            }
            /* 12 x 12 grid with duplicates, removed in random order */
            n = 0;
            for (i = 0; i < 12; ++i) {
                for (j = 0; j < 12; ++j) {
                    g_pts[n].p = P(i * 3 - 17, j * 3 + 5);
                    g_pts[n].w = weighted ? (i + j) % 3 : 0;
                    ++n;
                }
            }
            for (i = 0; i < 40; ++i) {
                g_pts[n] = g_pts[vp_test_randint(0, 143)];
                g_pts[n].w = weighted ? vp_test_randint(0, 3) : 0;
                ++n;
            }
            vp_tri_init(&g_t, weighted != 0);
            insert_all(&g_t, g_pts, n, 0);
            for (i = 0; i < n; ++i) {
                g_order[i] = i;
            }
            shuffle(g_order, n);
            for (i = 0; i < n; ++i) {
                rem(&g_t, g_order[i]);
                if (i % 10 == 0) {
                    check_global(&g_t, NMAX);
                }
            }
            assert_int_equal(g_t.dim, -1);
        }
    }
}

/* Capacity: the star's hidden vertices must fit back; when they might not, nothing changes. */
static void test_remove_capacity(void **state)
{
    int v, tried = 0;
    (void)state;
    vp_tri_init(&g_t, true);
    random_points(g_pts, 60, 0, 0, 1000, 300000);
    insert_all(&g_t, g_pts, 60, 0);
    use_all_slots(&g_t); /* no slot left beyond the free list */
    g_t.free_head = VP_NONE;
    assert_int_equal(vp_tri_validate(&g_t), VP_OK);
    for (v = 0; v < 60; ++v) {
        int k, h = 0;
        vp_idx_t deg = 0;
        if (vp_tri_vstate(&g_t, v) != VP_TV_ACTIVE) {
            continue;
        }
        assert_int_equal(vp_tri_ring(&g_t, (vp_idx_t)v, g_ring, VP_MAX_TRIANGLES, &deg), VP_OK);
        /* hidden vertices listed in v's star */
        for (k = 0; k < g_t.n_slots; ++k) {
            const vp_tri_t *tr = &g_t.tri[k];
            vp_idx_t x;
            if (vp_tri_live(tr) && (tr->v[0] == v || tr->v[1] == v || tr->v[2] == v)) {
                for (x = g_t.hid_head[k]; x != VP_NONE; x = g_t.hid_next[x]) {
                    ++h;
                }
            }
        }
        if (h >= 2 && g_t.n_active > 4) {
            memcpy(&g_copy, &g_t, sizeof g_t);
            assert_int_equal(vp_tri_remove(&g_t, (vp_idx_t)v), VP_ERR_CAPACITY);
            assert_unchanged(&g_t, &g_copy);
            assert_memory_equal(g_t.log_new, g_copy.log_new, sizeof g_t.log_new);
            assert_int_equal(g_t.n_log_dead, g_copy.n_log_dead);
            ++tried;
        }
    }
    assert_true(tried > 0);
    /* with no hidden vertex in the star a removal frees two slots and needs none */
    for (v = 0; v < 60; ++v) {
        int k, h = 0;
        if (vp_tri_vstate(&g_t, v) != VP_TV_ACTIVE) {
            continue;
        }
        for (k = 0; k < g_t.n_slots; ++k) {
            const vp_tri_t *tr = &g_t.tri[k];
            if (vp_tri_live(tr) && (tr->v[0] == v || tr->v[1] == v || tr->v[2] == v)) {
                h += g_t.hid_head[k] != VP_NONE;
            }
        }
        if (h == 0 && g_t.n_active > 4) {
            assert_int_equal(vp_tri_remove(&g_t, (vp_idx_t)v), VP_OK);
            assert_int_equal(vp_tri_validate(&g_t), VP_OK);
            assert_int_not_equal(g_t.free_head, VP_NONE);
            break;
        }
    }
}

/* A non-Delaunay triangulation (edges flipped): removals either succeed or fail before any change. */
static void test_remove_internal_unchanged(void **state)
{
    int n = 60, s, round, i, errors = 0, total = 0;
    (void)state;
    vp_tri_init(&g_t, false);
    random_points(g_pts, n, 0, 0, 1000, 0);
    insert_all(&g_t, g_pts, n, 1);
    for (round = 0; round < 3; ++round) {
        for (s = 0; s < g_t.n_slots; ++s) {
            if (vp_tri_live(&g_t.tri[s]) && vp_test_randint(0, 1)) {
                (void)flip(&g_t, (vp_idx_t)s, (int)vp_test_randint(0, 2));
            }
        }
    }
    for (i = 0; i < n && g_t.n_active > 4; ++i) {
        vp_err_t err;
        memcpy(&g_copy, &g_t, sizeof g_t);
        err = vp_tri_remove(&g_t, (vp_idx_t)i);
        ++total;
        if (err != VP_OK) {
            assert_int_equal(err, VP_ERR_INTERNAL);
            assert_unchanged(&g_t, &g_copy);
            ++errors;
        }
        assert_int_equal(g_t.n_tri, 2 * g_t.n_active - 2);
        assert_int_equal(count_state(&g_t, VP_TV_ACTIVE), g_t.n_active);
    }
    check_rings(&g_t);
    print_message("# %d of %d removals from a flipped triangulation refused\n", errors, total);
    /* a star whose neighbour does not point back, a vertex link to a triangle without the vertex */
    vp_tri_init(&g_t, true);
    random_points(g_pts, n, 0, 0, 1000, 30000);
    insert_all(&g_t, g_pts, n, 1);
    for (i = 0; i < n; ++i) {
        if (vp_tri_vstate(&g_t, i) == VP_TV_ACTIVE) {
            vp_idx_t st = g_t.vtri[i], o;
            const vp_tri_t *tr = &g_t.tri[st];
            int k = tr->v[0] == i ? 0 : tr->v[1] == i ? 1 : 2, j;
            o = tr->n[k];
            for (j = 0; j < 3 && g_t.tri[o].n[j] != st; ++j) {
            }
            assert_true(j < 3);
            g_t.tri[o].n[j] = tr->n[(k + 1) % 3];
            memcpy(&g_copy, &g_t, sizeof g_t);
            assert_int_equal(vp_tri_remove(&g_t, (vp_idx_t)i), VP_ERR_INTERNAL);
            assert_unchanged(&g_t, &g_copy);
            g_t.tri[o].n[j] = st;
            g_t.vtri[i] = o;
            memcpy(&g_copy, &g_t, sizeof g_t);
            assert_int_equal(vp_tri_remove(&g_t, (vp_idx_t)i), VP_ERR_INTERNAL);
            assert_unchanged(&g_t, &g_copy);
            g_t.vtri[i] = st;
            assert_int_equal(vp_tri_validate(&g_t), VP_OK);
            break;
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_empty),
        cmocka_unit_test(test_small_unweighted),
        cmocka_unit_test(test_small_weighted),
        cmocka_unit_test(test_collinear),
        cmocka_unit_test(test_collinear_full_range),
        cmocka_unit_test(test_cocircular),
        cmocka_unit_test(test_grid),
        cmocka_unit_test(test_duplicates),
        cmocka_unit_test(test_on_edges),
        cmocka_unit_test(test_on_edges_weighted),
        cmocka_unit_test(test_far),
        cmocka_unit_test(test_full_range),
        cmocka_unit_test(test_random_property),
        cmocka_unit_test(test_insert_all_equals_sequential),
        cmocka_unit_test(test_insert_all_duplicates_lowest_index),
        cmocka_unit_test(test_insert_all_after_emptied),
        cmocka_unit_test(test_insert_all_invalid),
        cmocka_unit_test(test_locate_jump),
        cmocka_unit_test(test_orders),
        cmocka_unit_test(test_oracle_delaunay),
        cmocka_unit_test(test_oracle_regular),
        cmocka_unit_test(test_capacity_max),
        cmocka_unit_test(test_init_touches_only_what_is_used),
        cmocka_unit_test(test_capacity_exhausted),
        cmocka_unit_test(test_invalid_input),
        cmocka_unit_test(test_validate_rejects),
        cmocka_unit_test(test_internal_unchanged),
        cmocka_unit_test(test_remove_invalid),
        cmocka_unit_test(test_remove_small),
        cmocka_unit_test(test_remove_uncovers),
        cmocka_unit_test(test_remove_flat),
        cmocka_unit_test(test_remove_hull),
        cmocka_unit_test(test_remove_from_every_start),
        cmocka_unit_test(test_remove_random),
        cmocka_unit_test(test_remove_all),
        cmocka_unit_test(test_remove_line),
        cmocka_unit_test(test_remove_high_degree),
        cmocka_unit_test(test_remove_degenerate),
        cmocka_unit_test(test_remove_capacity),
        cmocka_unit_test(test_remove_internal_unchanged),
    };
    const char *filter = getenv("VP_TEST_FILTER"); /* e.g. VP_TEST_FILTER='test_oracle*' */
    if (filter != NULL && *filter != '\0') {
        cmocka_set_test_filter(filter);
    }
    (void)vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
