/*
 * vp_cover.c — cover a shape with circles within a tolerance (contract: include/voroplan/vp_cover.h).
 *
 * Notation. S the shape (convex: a circle, a polygon P, a capsule), tau the tolerance, sd(c) the signed
 * distance from c to S (> 0 outside, <= 0 inside), D(c, r) the closed disc. u = the unit roundoff
 * (2^-24 float, 2^-53 double), E = VP_CV_EPS = 2u (the machine epsilon).
 *
 * 1. When is a disc within the tolerance? D(c, r) ⊆ S ⊕ tau  <=>  sd(c) + r <= tau, for convex S.
 *    If c is outside S, the point of D(c, r) farthest from S is at distance dist(c, S) + r. If c is in
 *    S, write h_K for the support function; D(c, r) = D(c, r - tau) ⊕ tau and Minkowski addition of a
 *    disc cancels between convex sets (h_{A⊕B} = h_A + h_B), so D(c, r) ⊆ S ⊕ tau <=> D(c, r - tau) ⊆
 *    S <=> r - tau <= the distance from c to the boundary of S = -sd(c) (r <= tau is trivially fine).
 *    So every test of the tolerance below is "sd(c) + r <= tau", made on the circle that is written out.
 *
 * 2. Rounding of that test. sd is vp_obstacle_distance (vp_circles.c), whose proven bound is
 *    |computed - exact| <= 80 u rho, rho <= max over vertices v of |c - v| (<= rho_c (1 + 3u), rho_c that
 *    maximum as computed). cell_test accepts when fl(fl(sd + m) + r) <= tau with
 *    m = 64 E rho_c + 2 E (|sd| + r) = 128 u rho_c + 4 u (|sd| + r): the two additions lose at most
 *    2u (|sd| + m + r), so exact sd + r <= computed sd + 80.3 u rho_c + r <= tau. It skips a cell (no
 *    circle: the cell does not meet S) when fl(sd - m) > r: then exact sd > r, D(c, r) ∩ S is empty and
 *    the cell, inside D(c, r), misses S too.
 *
 * 3. Polygons: cells. The frame is o = vertex i of the thinnest edge i (the edge whose farthest vertex
 *    is nearest its line), d = (dx, dy) = that edge's direction divided by its computed length, and
 *    n = (-dy, dx), so that s(p) = d.(p - o), t(p) = n.(p - o) is exactly a similarity (a rotation
 *    scaled by |d|, |d| in [1 - 4u, 1 + 4u]) for the computed d: the "exact frame". Slabs
 *    [s_j, s_j+1] of the exact frame, j = 0..J, from S0 to S1, and in each slab cells [t_k, t_k+1] from
 *    tlo to thi, all of them vp_real numbers, consecutive ones sharing their ends. Each cell is an exact
 *    rectangle of the plane. Shape ⊆ union of the cells:
 *     - a vertex's computed s (or t) is within E_v = 4 E D_o of its exact one, D_o = max |v - o|_1 as
 *       computed (a subtraction and a dot product, relative errors 3u each, |d| <= 1 + 4u); S0 and S1
 *       are the computed extremes widened by 2 E_v, so S0 <= exact min s and S1 >= exact max s;
 *     - slab_trange: the points of edge [v_i, v_j] in slab [sa, sb] have parameters mu in [0, 1] with
 *       exact s(mu) in [sa, sb]; s(mu) is within E_v of the linear s~(mu) of the computed ends (the
 *       difference is linear in mu and at most E_v at both ends), so s~(mu) is in [sa - 2E_v, sb + 2E_v]
 *       (the widening also absorbs the rounding of sa - 2E_v); the computed parameters of those two
 *       values are within 3.1 u |lambda| of exact and are widened by 4E then clamped to [0, 1], so they
 *       enclose every such mu (an edge whose computed s-range misses the window has no point in the
 *       slab; one parallel to the cut, s1 == s2, is taken whole). t~ at the two parameters is computed
 *       within 3u (|t_i| + |t_j|) <= E_v and t(mu) is within E_v of t~(mu), so [tlo, thi] = the extremes
 *       widened by 3 E_v holds the exact t of every point of S in the slab (S is convex: the t-extremes
 *       of its part in the slab lie on its edges there);
 *     so the cells of a slab cover S's part of it, and the slabs cover S.
 *    Cell ⊆ its circle (cell_circle): the exact cell is the rectangle with centre
 *    x* = o + (sm d + tm n) / |d|^2 and half-diagonal h* = sqrt(ds^2 + dt^2) / (2 |d|) (sm, tm the exact
 *    mid values, ds = sb - sa, dt = tb - ta). The circle written has centre c = fl(o + l), l = the local
 *    centre as computed, and radius r = fl(h + 2 err), h = the half-diagonal as computed:
 *     - h* <= h (1 + 11u): ds, dt relative u, squares, sum, root, halving 3.5u, 1/|d| <= 1 + 4.1u;
 *     - |c - x*| <= |c - (o + l)| + |l - (sm d + tm n)| + |sm d + tm n| |1 - 1/|d|^2|
 *                <= u (|c.x| + |c.y|) + 4.4u (|sm| + |tm|) + 10.2u (|sm| + |tm|) (+ u (|sm| + |tm|), the
 *       rounding of the mid values), so err = 8E h + 2E (|c.x| + |c.y|) + 20E (|sm| + |tm|) bounds
 *       h* - h + |c - x*| with room for its own rounding (5u relative) and that of h + 2 err (u).
 *     so the exact cell ⊆ D(x*, h*) ⊆ D(c, h* + |c - x*|) ⊆ D(c, r).
 *    Each cell's circle then passes cell_test (kept) or is skipped (the cell misses S). Therefore
 *    S ⊆ union of the kept circles ⊆ S ⊕ tau, exactly.
 *    Progress: a cell of size at most tau/4 x tau/4 that meets S has its centre within h* <= 0.18 tau of
 *    S; with cover_check's bound on the margins (err, m <= tau / 8), it passes cell_test or is skipped.
 *    So slabs of width min(rest, tau/4) with cells of height tau/4 always work (the fallback), and the
 *    loops advance at least tau/4 per step (S0..S1 and tlo..thi are bounded by cover_check).
 *
 * 4. The single circle (the circumscribed one): vp_enclosing_circle re-measures its radius from the
 *    returned centre to every vertex as computed (relative error 3u of an exact distance), so
 *    r (1 + 4E) >= every exact |c - v|; the disc is convex and holds every vertex, so it holds S.
 *    It is kept when it passes cell_test.
 *
 * 5. Capsules: centres c_j = fl(a + fl(lambda_j (b - a))), lambda_j = fl(j / (n - 1)) (0 and 1 exact);
 *    q_j = a + lambda_j (b - a) exactly is on the axis and |c_j - q_j| <= delta = 2E |b - a|_1 +
 *    E |c_j|_1. A point p of the capsule has its nearest axis point q within the half-width w of it;
 *    q lies between q_j and q_j+1 (lambda is monotone), at most half their spacing Delta* <=
 *    (1/(n - 1) + 2u) |b - a| (1 + 3u) from the nearer one, and p - q is normal to the axis unless q is an
 *    end (then q = q_0 or q_n-1, |p - q_j| <= w). So D(c_j, sqrt(w^2 + Delta*^2 / 4) + delta) covers,
 *    and it is within the tolerance when that radius + delta <= w + tau (sd(c_j) <= delta - w); the
 *    code computes the spacing from L (1 + 8E) / (n - 1) and tests with the margins of section 2.
 *
 * No recursion, no heap, every loop bounded by a count checked in cover_check or by a constant.
 */
#include "voroplan/vp_cover.h"
#include "voroplan/vp_circles.h"

#include <float.h>

/* ---- local constants ------------------------------------------------------------------------- */
#ifdef VP_REAL_FLOAT
#define VP_CV_EPS FLT_EPSILON
#else
#define VP_CV_EPS DBL_EPSILON
#endif
/* bisection steps of a cell's height and of a slab's width */
#define VP_CV_BISECT 16
#define VP_CV_REFINE 10
/* slab width candidates: lmax, lmax * 0.8, ... down to tau / 4 (at most log(2^22) / log(1.25) = 69) */
#define VP_CV_SHRINK VP_REAL(0.8)
#define VP_CV_CANDIDATES 72
/* most slabs, and most cells in one slab (cover_check) */
#define VP_CV_MAX_STEPS 1048576.0

/* ---- types ----------------------------------------------------------------------------------- */
typedef struct {
    const vp_obstacle_t *poly; /* a polygon that passed vp_obstacle_check */
    size_t n;
    vp_real tol;
    vp_real quarter;                 /* tol / 4: the fallback cell size */
    vp_vec2_t o, d;                  /* frame origin (a vertex) and axis */
    vp_real s[VP_MAX_POLY_VERTS];    /* the vertices' frame coordinates, as computed */
    vp_real t[VP_MAX_POLY_VERTS];
    vp_real ev;                      /* E_v: bound on |computed - exact| of those */
    vp_real s0, s1;                  /* the s-range of the slabs */
    vp_real width;                   /* the t-extent of the vertices */
    size_t max_cells;                /* most cells in a slab */
    vp_circle_t *out;
    size_t cap;
    size_t count;                    /* circles counted so far (written while < cap) */
    size_t limit;                    /* stop once more than this many are needed: cap when out is
                                        given, SIZE_MAX when only counting (out NULL) (fuzz G53) */
} cover_ctx_t;

/* slab_cells: the slab needs more circles than the limit leaves (the count stopped there) */
#define VP_CV_TOO_MANY (-2L)

enum { VP_CELL_FAIL = 0, VP_CELL_KEEP = 1, VP_CELL_SKIP = 2 };

/* ---- static helpers -------------------------------------------------------------------------- */
static bool real_ok(vp_real v);
static vp_real absr(vp_real v);
static vp_real maxr(vp_real a, vp_real b);
static vp_real minr(vp_real a, vp_real b);
static vp_real far_vertex(const vp_obstacle_t *p, size_t n, vp_vec2_t c);
static int cell_test(const cover_ctx_t *cx, const vp_circle_t *c);
static void cell_circle(const cover_ctx_t *cx, vp_real sa, vp_real sb, vp_real ta, vp_real tb,
                        vp_circle_t *c);
static bool slab_trange(const cover_ctx_t *cx, vp_real sa, vp_real sb, vp_real *tlo, vp_real *thi);
static long slab_cells(cover_ctx_t *cx, vp_real sa, vp_real sb, bool write);
static void emit(cover_ctx_t *cx, const vp_circle_t *c);
static bool too_many(const cover_ctx_t *cx, long k, bool write);
static vp_err_t frame_init(cover_ctx_t *cx);
static vp_err_t cover_polygon(cover_ctx_t *cx);
static vp_err_t cover_capsule(const vp_obstacle_t *ob, vp_real tol, vp_circle_t *out, size_t cap,
                              size_t *n_out);

/* ---- small helpers --------------------------------------------------------------------------- */
static bool real_ok(vp_real v)
{
    return VP_ISFINITE(v) != 0;
}

static vp_real absr(vp_real v)
{
    return VP_FABS(v);
}

static vp_real maxr(vp_real a, vp_real b)
{
    return a > b ? a : b;
}

static vp_real minr(vp_real a, vp_real b)
{
    return a < b ? a : b;
}

/* max over the vertices of |c - v|, as computed */
static vp_real far_vertex(const vp_obstacle_t *p, size_t n, vp_vec2_t c)
{
    size_t i;
    vp_real m2 = VP_REAL(0.0);
    for (i = 0; i < n; ++i) {
        vp_real dx = p->verts[i].x - c.x, dy = p->verts[i].y - c.y, d2 = dx * dx + dy * dy;
        if (d2 > m2) {
            m2 = d2;
        }
    }
    return VP_SQRT(m2);
}

/* Section 2 of the file head: keep, skip or fail the circle c for the polygon. */
static int cell_test(const cover_ctx_t *cx, const vp_circle_t *c)
{
    vp_real sd = vp_obstacle_distance(cx->poly, c->c);
    vp_real rho = far_vertex(cx->poly, cx->n, c->c);
    vp_real m = VP_REAL(64.0) * VP_CV_EPS * rho + VP_REAL(2.0) * VP_CV_EPS * (absr(sd) + c->r);
    if ((sd + m) + c->r <= cx->tol) {
        return VP_CELL_KEEP;
    }
    if (sd - m > c->r) {
        return VP_CELL_SKIP;
    }
    return VP_CELL_FAIL;
}

/* Section 3: the circle holding the exact cell [sa, sb] x [ta, tb] of the frame. */
static void cell_circle(const cover_ctx_t *cx, vp_real sa, vp_real sb, vp_real ta, vp_real tb,
                        vp_circle_t *c)
{
    vp_real sm = (sa + sb) * VP_REAL(0.5), tm = (ta + tb) * VP_REAL(0.5);
    vp_real ds = sb - sa, dt = tb - ta;
    vp_real lx = sm * cx->d.x - tm * cx->d.y;
    vp_real ly = sm * cx->d.y + tm * cx->d.x;
    vp_real h, err;
    c->c.x = cx->o.x + lx;
    c->c.y = cx->o.y + ly;
    h = VP_REAL(0.5) * VP_SQRT(ds * ds + dt * dt);
    err = VP_REAL(8.0) * VP_CV_EPS * h + VP_REAL(2.0) * VP_CV_EPS * (absr(c->c.x) + absr(c->c.y)) +
          VP_REAL(20.0) * VP_CV_EPS * (absr(sm) + absr(tm));
    c->r = h + VP_REAL(2.0) * err;
}

/* Section 3: [*tlo, *thi] holds the exact t of every point of the polygon in the exact slab [sa, sb];
 * false when no edge reaches the slab (nothing of the polygon in it). */
static bool slab_trange(const cover_ctx_t *cx, vp_real sa, vp_real sb, vp_real *tlo, vp_real *thi)
{
    size_t i;
    vp_real lo = sa - VP_REAL(2.0) * cx->ev, hi = sb + VP_REAL(2.0) * cx->ev;
    vp_real tmin = VP_REAL_INF, tmax = -VP_REAL_INF;
    for (i = 0; i < cx->n; ++i) {
        size_t j = (i + 1u) % cx->n;
        vp_real s1 = cx->s[i], s2 = cx->s[j], t1 = cx->t[i], t2 = cx->t[j];
        vp_real l0 = VP_REAL(0.0), l1 = VP_REAL(1.0), ta, tb;
        if (maxr(s1, s2) < lo || minr(s1, s2) > hi) {
            continue;
        }
        if (s1 != s2) {
            vp_real den = s2 - s1;
            vp_real a = (lo - s1) / den, b = (hi - s1) / den;
            if (a > b) {
                vp_real x = a;
                a = b;
                b = x;
            }
            l0 = maxr(VP_REAL(0.0), a - VP_REAL(4.0) * VP_CV_EPS);
            l1 = minr(VP_REAL(1.0), b + VP_REAL(4.0) * VP_CV_EPS);
            if (l0 > l1) { /* rounding only: the window meets the edge (tested above) */
                l0 = VP_REAL(0.0);
                l1 = VP_REAL(1.0);
            }
        }
        ta = t1 + l0 * (t2 - t1);
        tb = t1 + l1 * (t2 - t1);
        tmin = minr(tmin, minr(ta, tb));
        tmax = maxr(tmax, maxr(ta, tb));
    }
    if (!(tmin <= tmax)) {
        return false;
    }
    *tlo = tmin - VP_REAL(3.0) * cx->ev;
    *thi = tmax + VP_REAL(3.0) * cx->ev;
    return true;
}

static void emit(cover_ctx_t *cx, const vp_circle_t *c)
{
    if (cx->out != NULL && cx->count < cx->cap) {
        cx->out[cx->count] = *c;
    }
    cx->count++;
}

/* More circles than the limit: the count so far (write: it includes the slab's k) and a trial's k. */
static bool too_many(const cover_ctx_t *cx, long k, bool write)
{
    size_t n = write ? cx->count : cx->count + (size_t)k;
    return n > cx->limit;
}

/* The cells of slab [sa, sb], greedy from tlo: each cell is the tallest the bisection finds that keeps
 * its circle within the tolerance (or is skipped), at least tau/4 tall. Returns the number of circles,
 * or -1 when a tau/4-tall cell fails (a slab too wide), or VP_CV_TOO_MANY as soon as the circles so far
 * and the slab's would be more than cx->limit (the count stops there: a refusal costs the limit's work,
 * not the whole cover's); write: emit them. Loop: at most max_cells cells (each but the last at least
 * tau/4 tall), VP_CV_BISECT tests each. */
static long slab_cells(cover_ctx_t *cx, vp_real sa, vp_real sb, bool write)
{
    vp_real tlo, thi, t;
    size_t it;
    long k = 0;
    if (!slab_trange(cx, sa, sb, &tlo, &thi)) {
        return 0;
    }
    t = tlo;
    for (it = 0; it < cx->max_cells && t < thi; ++it) {
        vp_circle_t c, best;
        vp_real lo, hi;
        int st, st_best;
        size_t b;
        cell_circle(cx, sa, sb, t, thi, &c);
        st = cell_test(cx, &c);
        if (st != VP_CELL_FAIL) {
            if (st == VP_CELL_KEEP) {
                if (write) {
                    emit(cx, &c);
                }
                k++;
            }
            return too_many(cx, k, write) ? VP_CV_TOO_MANY : k;
        }
        lo = t + cx->quarter;
        if (!(lo < thi)) {
            return -1; /* the rest is below tau/4 and failed */
        }
        cell_circle(cx, sa, sb, t, lo, &best);
        st_best = cell_test(cx, &best);
        if (st_best == VP_CELL_FAIL) {
            return -1;
        }
        hi = thi;
        for (b = 0; b < VP_CV_BISECT; ++b) {
            vp_real mid = lo + (hi - lo) * VP_REAL(0.5);
            if (!(mid > lo && mid < hi)) {
                break;
            }
            cell_circle(cx, sa, sb, t, mid, &c);
            st = cell_test(cx, &c);
            if (st != VP_CELL_FAIL) {
                lo = mid;
                best = c;
                st_best = st;
            } else {
                hi = mid;
            }
        }
        if (st_best == VP_CELL_KEEP) {
            if (write) {
                emit(cx, &best);
            }
            k++;
            if (too_many(cx, k, write)) {
                return VP_CV_TOO_MANY;
            }
        }
        t = lo;
    }
    return t < thi ? -1 : k;
}

/* The frame of section 3, the s-range of the slabs and the loop bounds. */
static vp_err_t frame_init(cover_ctx_t *cx)
{
    const vp_vec2_t *v = cx->poly->verts;
    size_t i, j, best = 0;
    vp_real best_w = VP_REAL_INF, len, d_o = VP_REAL(0.0), smin = VP_REAL_INF, smax = -VP_REAL_INF;
    vp_real tmin = VP_REAL_INF, tmax = -VP_REAL_INF, scale = VP_REAL(0.0), steps;
    for (i = 0; i < cx->n; ++i) {
        vp_vec2_t a = v[i], b = v[(i + 1u) % cx->n];
        vp_real ex = b.x - a.x, ey = b.y - a.y, l = VP_SQRT(ex * ex + ey * ey), w = VP_REAL(0.0);
        for (j = 0; j < cx->n; ++j) {
            vp_real side = absr(ex * (v[j].y - a.y) - ey * (v[j].x - a.x)) / l;
            w = maxr(w, side);
        }
        if (w < best_w) {
            best_w = w;
            best = i;
        }
        scale = maxr(scale, maxr(absr(a.x), absr(a.y)));
    }
    cx->o = v[best];
    cx->d.x = v[(best + 1u) % cx->n].x - cx->o.x;
    cx->d.y = v[(best + 1u) % cx->n].y - cx->o.y;
    len = VP_SQRT(cx->d.x * cx->d.x + cx->d.y * cx->d.y);
    cx->d.x /= len;
    cx->d.y /= len;
    for (i = 0; i < cx->n; ++i) {
        vp_real wx = v[i].x - cx->o.x, wy = v[i].y - cx->o.y;
        cx->s[i] = cx->d.x * wx + cx->d.y * wy;
        cx->t[i] = cx->d.x * wy - cx->d.y * wx;
        d_o = maxr(d_o, absr(wx) + absr(wy));
        smin = minr(smin, cx->s[i]);
        smax = maxr(smax, cx->s[i]);
        tmin = minr(tmin, cx->t[i]);
        tmax = maxr(tmax, cx->t[i]);
    }
    cx->ev = VP_REAL(4.0) * VP_CV_EPS * d_o;
    cx->s0 = smin - VP_REAL(2.0) * cx->ev;
    cx->s1 = smax + VP_REAL(2.0) * cx->ev;
    cx->width = tmax - tmin;
    cx->quarter = cx->tol * VP_REAL(0.25);
    /* the margins of sections 2 and 3 stay below tau / 8 (progress) when tau is at least
     * 32 E |coordinates| + 1024 E (size + tau): |c| <= scale + 2 d_o + tau, rho, sm, tm, h <= 2 d_o + tau */
    if (!(VP_REAL(32.0) * VP_CV_EPS * (scale + d_o) + VP_REAL(1024.0) * VP_CV_EPS * (d_o + cx->tol) <=
          cx->tol)) {
        return VP_ERR_RANGE;
    }
    steps = (cx->s1 - cx->s0) / cx->quarter + VP_REAL(2.0);
    if (!(steps <= (vp_real)VP_CV_MAX_STEPS)) {
        return VP_ERR_RANGE;
    }
    steps = (cx->width + VP_REAL(6.0) * cx->ev) / cx->quarter + VP_REAL(2.0);
    if (!(steps <= (vp_real)VP_CV_MAX_STEPS)) {
        return VP_ERR_RANGE;
    }
    cx->max_cells = (size_t)steps + 1u;
    return VP_OK;
}

/* Slabs from s0 to s1, greedy: for each, the width among lmax * 0.8^i (lmax = the rest, at most the
 * thickness + 2 tau: no circle within the tolerance is wider) with the most width per circle, refined
 * by bisection towards the next wider candidate at the same count; the fallback tau/4 always works. */
static vp_err_t cover_polygon(cover_ctx_t *cx)
{
    vp_real s = cx->s0;
    size_t it, max_slabs = (size_t)((cx->s1 - cx->s0) / cx->quarter) + 3u;
    for (it = 0; it < max_slabs && s < cx->s1; ++it) {
        vp_real rest = cx->s1 - s, lmax = minr(rest, cx->width + VP_REAL(2.0) * cx->tol);
        vp_real l = lmax, best_l = VP_REAL(0.0), best_rate = VP_REAL(0.0), sb;
        long best_k = -1;
        size_t ci, best_ci = 0, r;
        bool truncated = false;
        for (ci = 0; ci < VP_CV_CANDIDATES && l >= cx->quarter; ++ci) {
            long k;
            if (best_k >= 0 && l <= best_rate) {
                break; /* l / k <= l: no narrower slab beats the best */
            }
            k = slab_cells(cx, s, l >= rest ? cx->s1 : s + l, false);
            /* a width whose cells pass the limit is no candidate: a cover that chose it has more
             * circles than the limit. So with a limit at least the size of the unlimited cover, every
             * choice is the unlimited one (the widths it chose never pass the limit, and those left out
             * could not have beaten them); with less, the cover fits the limit or VP_ERR_CAPACITY. */
            truncated = truncated || k == VP_CV_TOO_MANY;
            if (k == 0) {
                best_k = 0;
                best_l = l;
                best_ci = ci;
                break;
            }
            if (k > 0 && l / (vp_real)k > best_rate) {
                best_rate = l / (vp_real)k;
                best_k = k;
                best_l = l;
                best_ci = ci;
            }
            l *= VP_CV_SHRINK;
        }
        if (best_k < 0 && truncated) {
            return VP_ERR_CAPACITY; /* every width that works needs more circles than the limit leaves */
        }
        if (best_k < 0) { /* the fallback (section 3: progress) */
            best_l = minr(rest, cx->quarter);
            best_ci = 0;
        } else if (best_ci > 0 && best_k > 0) {
            vp_real lo = best_l, hi = minr(lmax, best_l / VP_CV_SHRINK);
            for (r = 0; r < VP_CV_REFINE; ++r) {
                vp_real mid = lo + (hi - lo) * VP_REAL(0.5);
                long k = slab_cells(cx, s, mid >= rest ? cx->s1 : s + mid, false);
                if (k >= 0 && k <= best_k) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            best_l = lo;
        }
        sb = best_l >= rest ? cx->s1 : s + best_l;
        if (sb > s) {
            long kw = slab_cells(cx, s, sb, true);
            if (kw == VP_CV_TOO_MANY) {
                return VP_ERR_CAPACITY; /* the fallback slab's cells pass the limit */
            }
            if (kw < 0) {
                return VP_ERR_INTERNAL; /* excluded by cover_check's bounds (section 3: progress) */
            }
        } else {
            return VP_ERR_INTERNAL;
        }
        s = sb;
    }
    return s < cx->s1 ? VP_ERR_INTERNAL : VP_OK;
}

/* Section 5. */
static vp_err_t cover_capsule(const vp_obstacle_t *ob, vp_real tol, vp_circle_t *out, size_t cap,
                              size_t *n_out)
{
    vp_vec2_t a = ob->verts[0], b = ob->verts[1];
    vp_real w = ob->circle.r, ex = b.x - a.x, ey = b.y - a.y, len = VP_SQRT(ex * ex + ey * ey);
    vp_real e1 = absr(ex) + absr(ey), scale = maxr(maxr(absr(a.x), absr(a.y)), maxr(absr(b.x), absr(b.y)));
    vp_real delta = VP_REAL(2.0) * VP_CV_EPS * e1 + VP_REAL(4.0) * VP_CV_EPS * (scale + len + w);
    vp_real lim = w + tol, half, room, steps, rad = VP_REAL(0.0);
    size_t n = 0, j, tries;
    if (!(VP_REAL(32.0) * VP_CV_EPS * (scale + len) + VP_REAL(1024.0) * VP_CV_EPS * (w + tol) <= tol)) {
        return VP_ERR_RANGE;
    }
    /* one circle at the midpoint: radius len/2 + w (rounded up), centre within delta of the axis */
    half = len * VP_REAL(0.5) * (VP_REAL(1.0) + VP_REAL(4.0) * VP_CV_EPS) + w + delta;
    if (half + delta + VP_REAL(4.0) * VP_CV_EPS * (half + lim) <= lim) {
        n = 1;
        rad = half;
    } else {
        /* the most half-spacing x with sqrt(w^2 + x^2) + 2 delta within w + tau, less margins */
        room = lim - VP_REAL(3.0) * delta - VP_REAL(8.0) * VP_CV_EPS * lim;
        half = VP_SQRT((room - w) * (room + w));
        steps = len / (VP_REAL(2.0) * half);
        if (!(steps <= (vp_real)VP_CV_MAX_STEPS)) {
            return VP_ERR_RANGE;
        }
        n = (size_t)steps + 2u;
        for (tries = 0; tries < 4u; ++tries, ++n) {
            vp_real sp = len * (VP_REAL(1.0) + VP_REAL(8.0) * VP_CV_EPS) / (vp_real)(n - 1u) * VP_REAL(0.5);
            rad = VP_SQRT(w * w + sp * sp) * (VP_REAL(1.0) + VP_REAL(4.0) * VP_CV_EPS) + delta;
            if (rad + delta + VP_REAL(4.0) * VP_CV_EPS * (rad + lim) <= lim) {
                break;
            }
        }
        if (tries == 4u) {
            return VP_ERR_INTERNAL;
        }
    }
    *n_out = n;
    for (j = 0; j < n && j < cap; ++j) {
        vp_real lam = n == 1u ? VP_REAL(0.5) : (vp_real)j / (vp_real)(n - 1u);
        out[j].c.x = a.x + lam * ex;
        out[j].c.y = a.y + lam * ey;
        out[j].r = rad;
    }
    return n > cap ? VP_ERR_CAPACITY : VP_OK;
}

/* ---- public functions ------------------------------------------------------------------------ */
vp_err_t vp_segment_check(const vp_obstacle_t *ob)
{
    vp_obstacle_t poly;
    vp_vec2_t a, b;
    vp_real w;
    VP_ASSERT(ob != NULL);
    if ((ob->shape != (uint8_t)VP_SHAPE_SEGMENT && ob->shape != (uint8_t)VP_SHAPE_CAPSULE) ||
        ob->n_verts != 2u) {
        return VP_ERR_INVALID;
    }
    a = ob->verts[0];
    b = ob->verts[1];
    w = ob->circle.r;
    if (!real_ok(a.x) || !real_ok(a.y) || !real_ok(b.x) || !real_ok(b.y) || !real_ok(w) ||
        !(w > VP_REAL(0.0)) || (a.x == b.x && a.y == b.y)) {
        return VP_ERR_INVALID;
    }
    if (absr(a.x) > (vp_real)VP_COORD_MAX || absr(a.y) > (vp_real)VP_COORD_MAX ||
        absr(b.x) > (vp_real)VP_COORD_MAX || absr(b.y) > (vp_real)VP_COORD_MAX || w > (vp_real)VP_COORD_MAX) {
        return VP_ERR_RANGE;
    }
    if (ob->shape == (uint8_t)VP_SHAPE_CAPSULE) {
        return VP_OK;
    }
    return vp_segment_polygon(ob, &poly);
}

vp_err_t vp_segment_obstacle(vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b, vp_real thickness, bool round_ends)
{
    size_t i;
    VP_ASSERT(ob != NULL);
    ob->shape = (uint8_t)(round_ends ? VP_SHAPE_CAPSULE : VP_SHAPE_SEGMENT);
    ob->n_verts = 2u;
    ob->circle.c.x = VP_REAL(0.0);
    ob->circle.c.y = VP_REAL(0.0);
    ob->circle.r = thickness * VP_REAL(0.5);
    for (i = 0; i < (size_t)VP_MAX_POLY_VERTS; ++i) {
        ob->verts[i].x = VP_REAL(0.0);
        ob->verts[i].y = VP_REAL(0.0);
    }
    ob->verts[0] = a;
    ob->verts[1] = b;
    return vp_segment_check(ob);
}

vp_err_t vp_segment_polygon(const vp_obstacle_t *seg, vp_obstacle_t *poly)
{
    vp_vec2_t a, b;
    vp_real ex, ey, len, wx, wy;
    size_t i;
    VP_ASSERT(seg != NULL && poly != NULL);
    if (seg->shape != (uint8_t)VP_SHAPE_SEGMENT) {
        return VP_ERR_INVALID;
    }
    a = seg->verts[0];
    b = seg->verts[1];
    ex = b.x - a.x;
    ey = b.y - a.y;
    len = VP_SQRT(ex * ex + ey * ey);
    if (!(len > VP_REAL(0.0)) || !real_ok(len) || !real_ok(seg->circle.r)) {
        return VP_ERR_INVALID;
    }
    wx = -ey / len * seg->circle.r;
    wy = ex / len * seg->circle.r;
    poly->id = seg->id;
    poly->shape = (uint8_t)VP_SHAPE_POLYGON;
    poly->n_verts = 4u;
    poly->circle = seg->circle;
    for (i = 0; i < (size_t)VP_MAX_POLY_VERTS; ++i) {
        poly->verts[i].x = VP_REAL(0.0);
        poly->verts[i].y = VP_REAL(0.0);
    }
    poly->verts[0].x = a.x + wx;
    poly->verts[0].y = a.y + wy;
    poly->verts[1].x = b.x + wx;
    poly->verts[1].y = b.y + wy;
    poly->verts[2].x = b.x - wx;
    poly->verts[2].y = b.y - wy;
    poly->verts[3].x = a.x - wx;
    poly->verts[3].y = a.y - wy;
    return vp_polygon_check(poly->verts, poly->n_verts); /* not vp_obstacle_check: it calls this file */
}

vp_err_t vp_cover(const vp_obstacle_t *ob, vp_real tolerance, vp_circle_t *out, size_t capacity, size_t *n_out)
{
    cover_ctx_t cx;
    vp_obstacle_t rect;
    vp_circle_t mec;
    vp_err_t err;
    VP_ASSERT(ob != NULL && n_out != NULL);
    VP_ASSERT(out != NULL || capacity == 0u);
    *n_out = 0;
    if (!real_ok(tolerance) || !(tolerance > VP_REAL(0.0))) {
        return VP_ERR_INVALID;
    }
    if (tolerance > (vp_real)VP_COORD_MAX) {
        return VP_ERR_RANGE;
    }
    if (ob->shape == (uint8_t)VP_SHAPE_SEGMENT || ob->shape == (uint8_t)VP_SHAPE_CAPSULE) {
        err = vp_segment_check(ob);
        if (err != VP_OK) {
            return err;
        }
        if (ob->shape == (uint8_t)VP_SHAPE_CAPSULE) {
            return cover_capsule(ob, tolerance, out, capacity, n_out);
        }
        err = vp_segment_polygon(ob, &rect);
        if (err != VP_OK) {
            return err;
        }
        cx.poly = &rect;
    } else {
        err = vp_obstacle_check(ob);
        if (err != VP_OK) {
            return err;
        }
        if (ob->shape == (uint8_t)VP_SHAPE_CIRCLE) {
            *n_out = 1u;
            if (capacity < 1u) {
                return VP_ERR_CAPACITY;
            }
            out[0] = ob->circle;
            return VP_OK;
        }
        cx.poly = ob;
    }
    cx.n = cx.poly->n_verts;
    cx.tol = tolerance;
    cx.out = out;
    cx.cap = capacity;
    cx.count = 0;
    cx.limit = out != NULL ? capacity : SIZE_MAX;
    err = frame_init(&cx);
    if (err != VP_OK) {
        return err;
    }
    /* section 4: the circumscribed circle when it is within the tolerance */
    err = vp_enclosing_circle(cx.poly->verts, cx.n, &mec);
    if (err != VP_OK) {
        return VP_ERR_INTERNAL;
    }
    mec.r += mec.r * (VP_REAL(4.0) * VP_CV_EPS);
    if (cell_test(&cx, &mec) == VP_CELL_KEEP) {
        emit(&cx, &mec);
    } else {
        err = cover_polygon(&cx);
        if (err == VP_ERR_CAPACITY) {
            *n_out = cx.count > capacity ? cx.count : capacity + 1u; /* more than capacity: at least this */
        }
        if (err != VP_OK) {
            return err;
        }
    }
    *n_out = cx.count;
    return cx.count > capacity ? VP_ERR_CAPACITY : VP_OK;
}
