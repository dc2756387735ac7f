/*
 * vp_circles.c — obstacle shapes and their circles (contract: include/voroplan/vp_circles.h).
 *
 * Numerics. Nothing here decides topology: these are numeric constructions whose results are snapped
 * to the grid later. Two tolerances exist, both a few dozen units in the last place of vp_real:
 *  - the smallest enclosing circle works in coordinates relative to the first point, and its
 *    containment tests accept a point within VP_MEC_TOL * r of the circle, so that rounding alone
 *    (cocircular or repeated points) does not trigger a rebuild of the circle; a triple whose cross
 *    product is within VP_MEC_TOL of zero, relative to its side lengths, is treated as collinear.
 *    The returned radius is then re-measured from the returned centre to every input point, so every
 *    point is inside the returned circle as vp_real computes distances.
 *  - the merge's sweep window is widened by VP_SWEEP_WIDEN relative to the magnitudes involved, so
 *    that it never skips a pair that the touch test |c1 - c2|^2 <= (r1 + r2 + 2*inflate)^2 accepts.
 *    The touch test itself is the contract's, evaluated once per pair, symmetric in its arguments.
 *
 * Distance to a polygon (vp_obstacle_distance; the sides and distances of vp_segment_point_distance and
 * vp_obstacle_segment_distance too). u = the unit roundoff (2^-24 float, 2^-53 double).
 *  - Each edge [a, b] is measured from its end nearer p (edge_dist2): w = p - that end, e = b - a, the
 *    side e x w, the projection e . w. From the far end the side of a 42 km edge is off by ~u |e| 42 km,
 *    2.5 mm of distance in float however near p is to the other end (fuzz G17, G23 and six more: a start
 *    0.07 m beyond a sliver's tip was inside it). With rho_i = min(|p - a|, |p - b|), edge i's distance
 *    and signed line distance are within delta_i = 16 u rho_i of exact: e and w are within u of theirs,
 *    the cross and dot products within 2u |e| |w| of theirs, the division and square root add 3u
 *    relative, a clamp decided wrongly at the near end moves the foot by less than 4u rho_i, and the far
 *    end clamps only an edge shorter than sqrt(6u) rho_i.
 *  - Inside or outside. The signs of the sides cannot tell it beyond the tip of a sliver thinner than the
 *    rounding (check_polygon accepts angles below u): p is within delta of both long sides' lines there,
 *    and "inside every side" made a point metres beyond the tip -(its distance). With m_seg = the least
 *    edge distance and m_line = the largest line distance (signed, > 0 outside), exactly m_seg = -m_line
 *    inside and m_seg >= m_line > 0 outside. p is taken inside when m_seg + 3 m_line <= 0 and the result
 *    is m_line inside, m_seg outside. With both within delta of exact the result is within 5 delta of
 *    the signed distance sd: a true inside point taken outside has |sd| < 2 delta (result m_seg <=
 *    |sd| + delta), a true outside point taken inside has sd <= 4 delta (result m_line in (-delta, 0]).
 *  - Bound: |vp_obstacle_distance(p) - sd(p)| <= 80 u rho, rho = the largest rho_i of the edges that
 *    attain, exactly or as computed, m_seg or m_line. So at most 80 u (|p| + 2^0.5 VP_COORD_MAX)
 *    (0.2 m float, 4e-10 m double), and 80 u |p - v| when those edges end at a vertex v (beside a
 *    sliver's tip: 5e-6 m in float for p 1 m from it). Proven for a convex polygon: check_polygon's float
 *    turns can accept a vertex whose exact turn has the other sign by a relative u or so (a u-flat
 *    vertex), where the shape is off its convex hull by about u times the vertex's edges.
 *
 * Merge rule (vp_merge_circles). Passes repeat until one finds no touching pair. One pass tests every
 * pair of the current circles (sort and sweep on x, union-find) and joins all touching pairs at once,
 * transitively. The circle of a joined group is the fold of vp_circle_enclose2 over the circles it
 * joins, taken in the canonical order: radius descending, then centre x ascending, then centre y
 * ascending (circles equal in all three are identical, so ties cannot matter). Every value computed is
 * therefore a function of the set of input circles only: the output is the same bit for bit whatever
 * the input order, except for the output order (smallest input index) and group[].
 *
 * No recursion, no heap, every loop bounded by the vertex or circle count passed in.
 */
#include "voroplan/voroplan.h"

#include <float.h>

/* ---- local constants ------------------------------------------------------------------------- */
#ifdef VP_REAL_FLOAT
#define VP_REAL_EPS FLT_EPSILON
#else
#define VP_REAL_EPS DBL_EPSILON
#endif
/* Relative containment / collinearity tolerance of the enclosing-circle construction. */
#define VP_MEC_TOL (VP_REAL(64.0) * VP_REAL_EPS)
/* Relative widening of the merge sweep window (covers the rounding of the touch test). */
#define VP_SWEEP_WIDEN (VP_REAL(16.0) * VP_REAL_EPS)

enum { VP_KEY_WINDOW = 0, VP_KEY_CANON = 1 };

/* ---- static helpers -------------------------------------------------------------------------- */
static vp_real cross3(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c);
static vp_real turn(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c);
static vp_real dist2(vp_vec2_t a, vp_vec2_t b);
static vp_real edge_dist2(vp_vec2_t a, vp_vec2_t b, vp_vec2_t p, vp_real *side, vp_real *line2);
static bool real_ok(vp_real v);
static bool real_in_range(vp_real v);
static vp_err_t check_circle(const vp_circle_t *c);
static vp_err_t check_polygon(const vp_vec2_t *v, size_t n);
static vp_real poly_distance(const vp_obstacle_t *ob, vp_vec2_t p);
static vp_real poly_segment_distance(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b);
static vp_real seg_seg_dist2(vp_vec2_t a, vp_vec2_t b, vp_vec2_t u, vp_vec2_t v);
static vp_real seg_seg_dist(vp_vec2_t a, vp_vec2_t b, vp_vec2_t u, vp_vec2_t v);

static bool mec_inside(const vp_circle_t *c, vp_vec2_t q);
static vp_circle_t mec_two(vp_vec2_t a, vp_vec2_t b);
static vp_circle_t mec_three(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c);
static vp_vec2_t mec_local(const vp_vec2_t *pts, size_t i);
static vp_real mec_need(const vp_vec2_t *pts, size_t n, const vp_circle_t *c);
static vp_circle_t mec_best(const vp_vec2_t *pts, size_t n, vp_circle_t c);

static vp_real win_lo(const vp_circle_t *c);
static vp_real win_hi(const vp_circle_t *c, vp_real inflate);
static bool key_less(const vp_circle_t *c, vp_idx_t a, vp_idx_t b, int key);
static void sift_down(vp_idx_t *idx, size_t root, size_t end, const vp_circle_t *c, int key);
static void sort_idx(vp_idx_t *idx, vp_idx_t m, const vp_circle_t *c, int key);
static vp_idx_t uf_find(vp_idx_t *parent, vp_idx_t x, vp_idx_t n);
static bool uf_union(vp_idx_t *parent, vp_idx_t a, vp_idx_t b, vp_idx_t n);
static bool merge_sweep(const vp_idx_t *act, vp_idx_t m, const vp_circle_t *out, vp_real inflate,
                        vp_idx_t *parent, vp_idx_t n);
static vp_idx_t merge_fold(vp_idx_t *act, vp_idx_t m, vp_circle_t *out, vp_idx_t *parent,
                           vp_idx_t *lead, vp_idx_t n);
static vp_idx_t merge_output(vp_circle_t *out, vp_idx_t *parent, vp_idx_t *first, vp_idx_t *label,
                             vp_idx_t n);

/* ---- small geometry -------------------------------------------------------------------------- */
/* (b - a) x (c - a) */
static vp_real cross3(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c)
{
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/* (b - a) x (c - b): the turn at b, as check_polygon tests it */
static vp_real turn(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c)
{
    return (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
}

static vp_real dist2(vp_vec2_t a, vp_vec2_t b)
{
    vp_real dx = b.x - a.x;
    vp_real dy = b.y - a.y;
    return dx * dx + dy * dy;
}

/* ---- validation ------------------------------------------------------------------------------ */
static bool real_ok(vp_real v)
{
    return VP_ISFINITE(v) != 0;
}

static bool real_in_range(vp_real v)
{
    return VP_FABS(v) <= (vp_real)VP_COORD_MAX;
}

static vp_err_t check_circle(const vp_circle_t *c)
{
    if (!real_ok(c->c.x) || !real_ok(c->c.y) || !real_ok(c->r) || !(c->r > VP_REAL(0.0))) {
        return VP_ERR_INVALID;
    }
    if (!real_in_range(c->c.x) || !real_in_range(c->c.y) || !real_in_range(c->r)) {
        return VP_ERR_RANGE;
    }
    return VP_OK;
}

/* Strict convexity: the consecutive cross products (turns) are all non-zero and of one sign; then,
 * so that a star (a polygon winding more than once) is rejected too, every vertex lies strictly on
 * the inner side of every edge it is not an end of. Repeated vertices give a zero cross product. */
static vp_err_t check_polygon(const vp_vec2_t *v, size_t n)
{
    size_t i, j;
    int sign = 0;
    if (n < 3u || n > (size_t)VP_MAX_POLY_VERTS) {
        return VP_ERR_INVALID;
    }
    for (i = 0; i < n; ++i) {
        if (!real_ok(v[i].x) || !real_ok(v[i].y)) {
            return VP_ERR_INVALID;
        }
    }
    for (i = 0; i < n; ++i) {
        if (!real_in_range(v[i].x) || !real_in_range(v[i].y)) {
            return VP_ERR_RANGE;
        }
    }
    for (i = 0; i < n; ++i) {
        vp_vec2_t a = v[i], b = v[(i + 1u) % n], c = v[(i + 2u) % n];
        vp_real t = turn(a, b, c);
        int s = t > VP_REAL(0.0) ? 1 : (t < VP_REAL(0.0) ? -1 : 0);
        if (s == 0 || (sign != 0 && s != sign)) {
            return VP_ERR_INVALID;
        }
        sign = s;
    }
    for (i = 0; i < n; ++i) {
        vp_vec2_t a = v[i], b = v[(i + 1u) % n];
        for (j = 0; j < n; ++j) {
            vp_real side;
            if (j == i || j == (i + 1u) % n) {
                continue;
            }
            side = cross3(a, b, v[j]);
            if (sign > 0 ? !(side > VP_REAL(0.0)) : !(side < VP_REAL(0.0))) {
                return VP_ERR_INVALID;
            }
        }
    }
    return VP_OK;
}

/* ---- point and edge (the numerics of the file head) --------------------------------------- */
/* Edge [a, b] seen from p, all from the end of the edge nearer p (w = p - that end): returns the squared
 * distance from p to the segment; *side = (b - a) x (p - a), > 0 when p is left of a->b; *line2 = the
 * squared distance from p to the edge's line (|w| squared for a zero-length edge). */
static vp_real edge_dist2(vp_vec2_t a, vp_vec2_t b, vp_vec2_t p, vp_real *side, vp_real *line2)
{
    vp_real ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    vp_real wx = p.x - a.x, wy = p.y - a.y, fx = p.x - b.x, fy = p.y - b.y;
    vp_real dn = wx * wx + wy * wy, df = fx * fx + fy * fy, dot, cr, sense = VP_REAL(1.0);
    if (df < dn) { /* from b: the same side (b - a) x (p - b), the projection measured from b */
        vp_real t = dn;
        dn = df;
        df = t;
        wx = fx;
        wy = fy;
        ex = -ex;
        ey = -ey;
        sense = VP_REAL(-1.0);
    }
    cr = ex * wy - ey * wx;
    *side = sense * cr;
    dot = ex * wx + ey * wy;
    *line2 = len2 > VP_REAL(0.0) ? cr * cr / len2 : dn;
    if (!(dot > VP_REAL(0.0)) || !(len2 > VP_REAL(0.0))) {
        return dn; /* beyond the near end */
    }
    return dot >= len2 ? df : *line2; /* beyond the far end (a very short edge), or beside the edge */
}

/* ---- smallest enclosing circle (local coordinates, relative to pts[0]) ------------------------ */
static vp_vec2_t mec_local(const vp_vec2_t *pts, size_t i)
{
    vp_vec2_t q;
    q.x = pts[i].x - pts[0].x;
    q.y = pts[i].y - pts[0].y;
    return q;
}

static bool mec_inside(const vp_circle_t *c, vp_vec2_t q)
{
    vp_real lim = c->r * (VP_REAL(1.0) + VP_MEC_TOL);
    return dist2(c->c, q) <= lim * lim;
}

/* The circle on the diameter ab (radius measured to both ends). */
static vp_circle_t mec_two(vp_vec2_t a, vp_vec2_t b)
{
    vp_circle_t c;
    vp_real da, db;
    c.c.x = (a.x + b.x) * VP_REAL(0.5);
    c.c.y = (a.y + b.y) * VP_REAL(0.5);
    da = dist2(c.c, a);
    db = dist2(c.c, b);
    c.r = VP_SQRT(da > db ? da : db);
    return c;
}

/* The circle through a, b, c, computed relative to a; a (near-)collinear triple gets the circle on its
 * farthest pair. The radius is the largest of the three measured distances. */
static vp_circle_t mec_three(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c)
{
    vp_circle_t out;
    vp_real bx = b.x - a.x, by = b.y - a.y;
    vp_real cx = c.x - a.x, cy = c.y - a.y;
    vp_real bb = bx * bx + by * by;
    vp_real cc = cx * cx + cy * cy;
    vp_real d = VP_REAL(2.0) * (bx * cy - by * cx);
    vp_real ra, rb, rc;
    if (VP_FABS(d) <= VP_REAL(2.0) * VP_MEC_TOL * VP_SQRT(bb) * VP_SQRT(cc)) {
        vp_real bc = dist2(b, c);
        if (bb >= cc && bb >= bc) {
            return mec_two(a, b);
        }
        if (cc >= bc) {
            return mec_two(a, c);
        }
        return mec_two(b, c);
    }
    out.c.x = a.x + (cy * bb - by * cc) / d;
    out.c.y = a.y + (bx * cc - cx * bb) / d;
    ra = dist2(out.c, a);
    rb = dist2(out.c, b);
    rc = dist2(out.c, c);
    if (rb > ra) {
        ra = rb;
    }
    if (rc > ra) {
        ra = rc;
    }
    out.r = VP_SQRT(ra);
    return out;
}

/* The squared radius circle c needs to hold every point (local coordinates). */
static vp_real mec_need(const vp_vec2_t *pts, size_t n, const vp_circle_t *c)
{
    vp_real r2 = VP_REAL(0.0);
    size_t i;
    for (i = 0; i < n; ++i) {
        vp_real d = dist2(c->c, mec_local(pts, i));
        r2 = d > r2 ? d : r2;
    }
    return r2;
}

/* Of the circles on 2 or 3 of the points that hold c's boundary (within the containment tolerance),
 * the one that needs the least radius to hold every point, c itself on ties. The move-to-front pass
 * accepts a point within VP_MEC_TOL r of a circle as inside, so it may stop at a circle that is larger
 * than the smallest by up to that much and whose centre is then off by up to r (2 VP_MEC_TOL)^(1/2)
 * along a sliver's short side: 5 mm at r = 5 m in float (fuzz G42, G27: the diameter circle of the
 * wrong pair of a sliver's ends, 7.6e-6 m larger). Only when at most VP_MEC_SUPPORT points lie in that
 * band (a sliver's 2 or 3; points spread around a circle fix its centre already). */
#define VP_MEC_SUPPORT 4u
static vp_circle_t mec_best(const vp_vec2_t *pts, size_t n, vp_circle_t c)
{
    size_t sup[VP_MEC_SUPPORT], ns = 0, i, j, k;
    vp_real best = mec_need(pts, n, &c), band = best * (VP_REAL(1.0) - VP_REAL(8.0) * VP_MEC_TOL);
    vp_circle_t out = c;
    for (i = 0; i < n; ++i) {
        if (dist2(c.c, mec_local(pts, i)) >= band) {
            if (ns >= VP_MEC_SUPPORT) {
                return c;
            }
            sup[ns++] = i;
        }
    }
    for (i = 0; i < ns; ++i) {
        for (j = i + 1u; j < ns; ++j) {
            for (k = j; k < ns; ++k) { /* k == j: the pair's diameter circle */
                vp_vec2_t a = mec_local(pts, sup[i]), b = mec_local(pts, sup[j]);
                vp_circle_t t = k == j ? mec_two(a, b) : mec_three(a, b, mec_local(pts, sup[k]));
                vp_real need = mec_need(pts, n, &t);
                if (need < best) {
                    best = need;
                    out = t;
                }
            }
        }
    }
    return out;
}

/* ---- merge: sort keys, heapsort, union-find --------------------------------------------------- */
/* The x-window of a circle for the sweep: [x - r, x + r + 2*inflate], widened (see the file head). */
static vp_real win_lo(const vp_circle_t *c)
{
    return (c->c.x - c->r) - VP_SWEEP_WIDEN * (VP_FABS(c->c.x) + c->r);
}

static vp_real win_hi(const vp_circle_t *c, vp_real inflate)
{
    vp_real two_inf = VP_REAL(2.0) * inflate;
    return (c->c.x + c->r + two_inf) + VP_SWEEP_WIDEN * (VP_FABS(c->c.x) + c->r + two_inf);
}

/* The contract's touch test (vp_circles.h): |c1 - c2| <= r1 + r2 + 2*inflate, squared. */
bool vp_circles_touch(const vp_circle_t *a, const vp_circle_t *b, vp_real inflate)
{
    vp_real s = (a->r + b->r) + VP_REAL(2.0) * inflate;
    return dist2(a->c, b->c) <= s * s;
}

static bool key_less(const vp_circle_t *c, vp_idx_t a, vp_idx_t b, int key)
{
    const vp_circle_t *ca = &c[a], *cb = &c[b];
    if (key == VP_KEY_WINDOW) {
        return win_lo(ca) < win_lo(cb);
    }
    if (ca->r != cb->r) {
        return ca->r > cb->r;
    }
    if (ca->c.x != cb->c.x) {
        return ca->c.x < cb->c.x;
    }
    return ca->c.y < cb->c.y;
}

/* Each step at least doubles i, so the loop runs at most log2(end) + 1 times. */
static void sift_down(vp_idx_t *idx, size_t root, size_t end, const vp_circle_t *c, int key)
{
    size_t i = root;
    size_t child = 2u * i + 1u;
    while (child < end) {
        vp_idx_t t;
        if (child + 1u < end && key_less(c, idx[child], idx[child + 1u], key)) {
            child += 1u;
        }
        if (!key_less(c, idx[i], idx[child], key)) {
            break;
        }
        t = idx[i];
        idx[i] = idx[child];
        idx[child] = t;
        i = child;
        child = 2u * i + 1u;
    }
}

/* In-place heapsort of idx[0..m) by key: O(m log m), no recursion, no extra memory. */
static void sort_idx(vp_idx_t *idx, vp_idx_t m, const vp_circle_t *c, int key)
{
    size_t k;
    for (k = (size_t)m / 2u; k > 0u; --k) {
        sift_down(idx, k - 1u, m, c, key);
    }
    for (k = m; k > 1u; --k) {
        vp_idx_t t = idx[0];
        idx[0] = idx[k - 1u];
        idx[k - 1u] = t;
        sift_down(idx, 0u, k - 1u, c, key);
    }
}

/* Root of x, halving the path on the way. A path is shorter than n, so n steps bound the loop. */
static vp_idx_t uf_find(vp_idx_t *parent, vp_idx_t x, vp_idx_t n)
{
    vp_idx_t steps;
    for (steps = 0; steps < n && parent[x] != x; ++steps) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    VP_ASSERT(parent[x] == x);
    return x;
}

/* Join the sets of a and b (the smaller root index wins); false if they were one set already. */
static bool uf_union(vp_idx_t *parent, vp_idx_t a, vp_idx_t b, vp_idx_t n)
{
    vp_idx_t ra = uf_find(parent, a, n);
    vp_idx_t rb = uf_find(parent, b, n);
    if (ra == rb) {
        return false;
    }
    if (ra < rb) {
        parent[rb] = ra;
    } else {
        parent[ra] = rb;
    }
    return true;
}

/* ---- merge: one pass ------------------------------------------------------------------------- */
/* act[0..m) sorted by win_lo: join every touching pair of circles out[act[.]] whose windows overlap.
 * Cost O(m) plus the pairs whose windows overlap. Returns whether anything was joined. */
static bool merge_sweep(const vp_idx_t *act, vp_idx_t m, const vp_circle_t *out, vp_real inflate,
                        vp_idx_t *parent, vp_idx_t n)
{
    bool joined = false;
    vp_idx_t s, t;
    for (s = 0; s < m; ++s) {
        const vp_circle_t *a = &out[act[s]];
        vp_real hi = win_hi(a, inflate);
        for (t = (vp_idx_t)(s + 1u); t < m; ++t) {
            const vp_circle_t *b = &out[act[t]];
            if (win_lo(b) > hi) {
                break;
            }
            if (vp_circles_touch(a, b, inflate) && uf_union(parent, act[s], act[t], n)) {
                joined = true;
            }
        }
    }
    return joined;
}

/* After a sweep that joined something: give every set its circle, the enclose2 fold of its old
 * circles in canonical order, stored at the set's root; compact act[] to the roots. lead[] (indexed
 * by root) is the set's first circle in canonical order, which accumulates the fold. Returns the new
 * number of circles. Only leads are written during the fold, and a lead is read after it is written
 * only as the accumulator, so no old circle is lost before it is folded in. */
static vp_idx_t merge_fold(vp_idx_t *act, vp_idx_t m, vp_circle_t *out, vp_idx_t *parent,
                           vp_idx_t *lead, vp_idx_t n)
{
    vp_idx_t s, m_new = 0;
    sort_idx(act, m, out, VP_KEY_CANON);
    for (s = 0; s < m; ++s) {
        lead[act[s]] = VP_NONE;
    }
    for (s = 0; s < m; ++s) {
        vp_idx_t g = act[s];
        vp_idx_t r = uf_find(parent, g, n);
        vp_idx_t l = lead[r];
        if (l == VP_NONE) {
            lead[r] = g;
        } else {
            out[l] = vp_circle_enclose2(out[l], out[g]);
        }
    }
    for (s = 0; s < m; ++s) {
        vp_idx_t g = act[s];
        if (parent[g] == g) {
            VP_ASSERT(lead[g] != VP_NONE);
            out[g] = out[lead[g]];
            act[m_new] = g;
            m_new++;
        }
    }
    return m_new;
}

/* Number the sets by their smallest input index, move their circles to out[0..k), leave each input's
 * set number in parent[] (which is group[]). first[0..k) and label[0..n) are scratch. The move is in
 * place: set k's root is >= its smallest index >= k, and every out[j] written at step j is never read
 * at a later step (a later set's root exceeds j). Returns k. */
static vp_idx_t merge_output(vp_circle_t *out, vp_idx_t *parent, vp_idx_t *first, vp_idx_t *label,
                             vp_idx_t n)
{
    vp_idx_t i, k = 0;
    for (i = 0; i < n; ++i) {
        parent[i] = uf_find(parent, i, n);
        label[i] = VP_NONE;
    }
    for (i = 0; i < n; ++i) {
        vp_idx_t r = parent[i];
        if (label[r] == VP_NONE) {
            label[r] = k;
            first[k] = r;
            k++;
        }
    }
    for (i = 0; i < k; ++i) {
        VP_ASSERT(first[i] >= i);
        out[i] = out[first[i]];
    }
    for (i = 0; i < n; ++i) {
        parent[i] = label[parent[i]];
    }
    return k;
}

/* ---- public functions ------------------------------------------------------------------------ */
vp_err_t vp_obstacle_check(const vp_obstacle_t *ob)
{
    VP_ASSERT(ob != NULL);
    if (ob->shape == (uint8_t)VP_SHAPE_CIRCLE) {
        return check_circle(&ob->circle);
    }
    if (ob->shape == (uint8_t)VP_SHAPE_POLYGON) {
        return check_polygon(ob->verts, ob->n_verts);
    }
    if (ob->shape == (uint8_t)VP_SHAPE_SEGMENT || ob->shape == (uint8_t)VP_SHAPE_CAPSULE) {
        return vp_segment_check(ob); /* vp_cover.c; its rectangle is checked by vp_polygon_check */
    }
    return VP_ERR_INVALID;
}

vp_err_t vp_polygon_check(const vp_vec2_t *verts, size_t n)
{
    VP_ASSERT(verts != NULL);
    return check_polygon(verts, n);
}

/* Iterative Welzl (the three nested loops of the move-to-front formulation, taken in input order):
 * after step i the circle is the smallest enclosing pts[0..i]; the inner loops rebuild it with pts[i],
 * then also pts[j], on its boundary. Each loop is bounded by n, so O(n^3) worst case. */
vp_err_t vp_enclosing_circle(const vp_vec2_t *pts, size_t n, vp_circle_t *out)
{
    size_t i, j, k;
    vp_circle_t c;
    vp_real r2 = VP_REAL(0.0);
    VP_ASSERT(out != NULL);
    if (n == 0u) {
        return VP_ERR_INVALID;
    }
    VP_ASSERT(pts != NULL);
    for (i = 0; i < n; ++i) {
        if (!real_ok(pts[i].x) || !real_ok(pts[i].y)) {
            return VP_ERR_INVALID;
        }
    }
    c.c = mec_local(pts, 0);
    c.r = VP_REAL(0.0);
    for (i = 1; i < n; ++i) {
        vp_vec2_t qi = mec_local(pts, i);
        if (mec_inside(&c, qi)) {
            continue;
        }
        c.c = qi;
        c.r = VP_REAL(0.0);
        for (j = 0; j < i; ++j) {
            vp_vec2_t qj = mec_local(pts, j);
            if (mec_inside(&c, qj)) {
                continue;
            }
            c = mec_two(qi, qj);
            for (k = 0; k < j; ++k) {
                vp_vec2_t qk = mec_local(pts, k);
                if (!mec_inside(&c, qk)) {
                    c = mec_three(qi, qj, qk);
                }
            }
        }
    }
    c = mec_best(pts, n, c);
    out->c.x = pts[0].x + c.c.x;
    out->c.y = pts[0].y + c.c.y;
    for (i = 0; i < n; ++i) {
        vp_real d = dist2(out->c, pts[i]);
        if (d > r2) {
            r2 = d;
        }
    }
    out->r = VP_SQRT(r2);
    return VP_OK;
}

vp_circle_t vp_obstacle_circle(const vp_obstacle_t *ob)
{
    vp_circle_t c = {{VP_REAL(0.0), VP_REAL(0.0)}, VP_REAL(0.0)};
    vp_err_t err;
    size_t n;
    VP_ASSERT(ob != NULL);
    if (ob->shape == (uint8_t)VP_SHAPE_CIRCLE) {
        return ob->circle;
    }
    if (ob->shape == (uint8_t)VP_SHAPE_CAPSULE) {
        /* the axis' midpoint; the radius re-measured to both ends, plus the half-width, rounded up */
        vp_real da, db;
        c.c.x = ob->verts[0].x + (ob->verts[1].x - ob->verts[0].x) * VP_REAL(0.5);
        c.c.y = ob->verts[0].y + (ob->verts[1].y - ob->verts[0].y) * VP_REAL(0.5);
        da = dist2(c.c, ob->verts[0]);
        db = dist2(c.c, ob->verts[1]);
        c.r = (VP_SQRT(da > db ? da : db) + ob->circle.r) * (VP_REAL(1.0) + VP_REAL(4.0) * VP_REAL_EPS);
        return c;
    }
    if (ob->shape == (uint8_t)VP_SHAPE_SEGMENT) {
        /* the enclosing circle of its rectangle's corners (the polygon vp_cover covers) */
        vp_obstacle_t rect;
        vp_err_t e = vp_segment_polygon(ob, &rect); /* checked: vp_obstacle_check */
        VP_ASSERT(e == VP_OK);
        (void)e;
        err = vp_enclosing_circle(rect.verts, 4u, &c);
        VP_ASSERT(err == VP_OK);
        (void)err;
        return c;
    }
    VP_ASSERT(ob->n_verts >= 3u && ob->n_verts <= VP_MAX_POLY_VERTS);
    n = ob->n_verts <= VP_MAX_POLY_VERTS ? ob->n_verts : (size_t)VP_MAX_POLY_VERTS;
    err = vp_enclosing_circle(ob->verts, n, &c);
    VP_ASSERT(err == VP_OK);
    (void)err;
    return c;
}

vp_circle_t vp_circle_enclose2(vp_circle_t a, vp_circle_t b)
{
    vp_circle_t out;
    vp_real d = VP_SQRT(dist2(a.c, b.c));
    vp_real t, ra, rb;
    if (d + b.r <= a.r) {
        return a;
    }
    if (d + a.r <= b.r) {
        return b;
    }
    /* d > 0 here: with d == 0 the larger circle contains the other. */
    out.r = (d + a.r + b.r) * VP_REAL(0.5);
    t = (out.r - a.r) / d;
    out.c.x = a.c.x + (b.c.x - a.c.x) * t;
    out.c.y = a.c.y + (b.c.y - a.c.y) * t;
    /* re-measure, so that both circles are inside as vp_real computes it */
    ra = VP_SQRT(dist2(out.c, a.c)) + a.r;
    rb = VP_SQRT(dist2(out.c, b.c)) + b.r;
    if (ra > out.r) {
        out.r = ra;
    }
    if (rb > out.r) {
        out.r = rb;
    }
    return out;
}

vp_real vp_obstacle_distance(const vp_obstacle_t *ob, vp_vec2_t p)
{
    VP_ASSERT(ob != NULL);
    if (ob->shape == (uint8_t)VP_SHAPE_CIRCLE) {
        return VP_SQRT(dist2(ob->circle.c, p)) - ob->circle.r;
    }
    if (ob->shape == (uint8_t)VP_SHAPE_CAPSULE) {
        return vp_segment_point_distance(ob->verts[0], ob->verts[1], p) - ob->circle.r;
    }
    if (ob->shape == (uint8_t)VP_SHAPE_SEGMENT) {
        vp_obstacle_t rect;
        vp_err_t e = vp_segment_polygon(ob, &rect); /* checked: vp_obstacle_check */
        VP_ASSERT(e == VP_OK);
        (void)e;
        return poly_distance(&rect, p);
    }
    return poly_distance(ob, p);
}

/* vp_obstacle_distance of a polygon. */
static vp_real poly_distance(const vp_obstacle_t *ob, vp_vec2_t p)
{
    size_t i, n;
    vp_real orient, seg2 = VP_REAL_INF, line2 = VP_REAL_INF;
    bool inner = true;
    VP_ASSERT(ob->n_verts >= 3u && ob->n_verts <= VP_MAX_POLY_VERTS);
    n = ob->n_verts <= VP_MAX_POLY_VERTS ? ob->n_verts : (size_t)VP_MAX_POLY_VERTS;
    /* the orientation check_polygon accepted (every turn has its sign) */
    orient = turn(ob->verts[0], ob->verts[1], ob->verts[2]);
    for (i = 0; i < n; ++i) {
        vp_real side, l2, d2 = edge_dist2(ob->verts[i], ob->verts[(i + 1u) % n], p, &side, &l2);
        if (orient * side < VP_REAL(0.0)) {
            inner = false; /* p is outside this edge's line */
        }
        if (d2 < seg2) {
            seg2 = d2;
        }
        if (l2 < line2) {
            line2 = l2;
        }
    }
    /* inside: m_seg + 3 m_line <= 0 (see the file head), m_line = -sqrt(line2) when p is inside every line */
    return inner && seg2 <= VP_REAL(9.0) * line2 ? -VP_SQRT(line2) : VP_SQRT(seg2);
}

vp_real vp_segment_point_distance(vp_vec2_t a, vp_vec2_t b, vp_vec2_t p)
{
    vp_real side, l2;
    return VP_SQRT(edge_dist2(a, b, p, &side, &l2));
}

/* Squared distance between segments [a, b] and [u, v]: 0 if they cross or touch, else the least
 * squared distance of an end of one to the other (each measured from its nearer end, edge_dist2). */
static vp_real seg_seg_dist2(vp_vec2_t a, vp_vec2_t b, vp_vec2_t u, vp_vec2_t v)
{
    vp_real s1, s2, s3, s4, d, e, l2;
    d = edge_dist2(a, b, u, &s1, &l2);
    e = edge_dist2(a, b, v, &s2, &l2); /* (a polygon's next side measures it again: the same value) */
    if (e < d) d = e;
    e = edge_dist2(u, v, a, &s3, &l2);
    if (e < d) d = e;
    e = edge_dist2(u, v, b, &s4, &l2);
    if (e < d) d = e;
    if (!(s1 == VP_REAL(0.0) && s2 == VP_REAL(0.0)) && /* collinear: the end distances say it */
        ((s1 <= VP_REAL(0.0) && s2 >= VP_REAL(0.0)) || (s1 >= VP_REAL(0.0) && s2 <= VP_REAL(0.0))) &&
        ((s3 <= VP_REAL(0.0) && s4 >= VP_REAL(0.0)) || (s3 >= VP_REAL(0.0) && s4 <= VP_REAL(0.0)))) {
        return VP_REAL(0.0);
    }
    return d;
}

static vp_real seg_seg_dist(vp_vec2_t a, vp_vec2_t b, vp_vec2_t u, vp_vec2_t v)
{
    return VP_SQRT(seg_seg_dist2(a, b, u, v));
}

vp_real vp_obstacle_segment_distance(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b)
{
    vp_real dmin;
    VP_ASSERT(ob != NULL);
    if (ob->shape == (uint8_t)VP_SHAPE_CIRCLE) {
        dmin = vp_segment_point_distance(a, b, ob->circle.c) - ob->circle.r;
        return dmin > VP_REAL(0.0) ? dmin : VP_REAL(0.0);
    }
    if (ob->shape == (uint8_t)VP_SHAPE_CAPSULE) {
        dmin = seg_seg_dist(a, b, ob->verts[0], ob->verts[1]) - ob->circle.r;
        return dmin > VP_REAL(0.0) ? dmin : VP_REAL(0.0);
    }
    if (ob->shape == (uint8_t)VP_SHAPE_SEGMENT) {
        vp_obstacle_t rect;
        vp_err_t e = vp_segment_polygon(ob, &rect); /* checked: vp_obstacle_check */
        VP_ASSERT(e == VP_OK);
        (void)e;
        return poly_segment_distance(&rect, a, b);
    }
    return poly_segment_distance(ob, a, b);
}

/* vp_obstacle_segment_distance of a polygon. */
static vp_real poly_segment_distance(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b)
{
    size_t i, n;
    vp_real dmin;
    /* a segment that starts inside the polygon, or crosses one of its sides, meets it; otherwise the
     * distance between two disjoint segments is that of an end of one to the other. Every side and
     * distance is computed from the end nearer the point (edge_dist2): from the far end, the side of a
     * point beyond a sliver's tip was 0, which the crossing test takes for a contact. */
    if (poly_distance(ob, a) <= VP_REAL(0.0)) {
        return VP_REAL(0.0);
    }
    VP_ASSERT(ob->n_verts >= 3u && ob->n_verts <= VP_MAX_POLY_VERTS);
    n = ob->n_verts <= VP_MAX_POLY_VERTS ? ob->n_verts : (size_t)VP_MAX_POLY_VERTS;
    dmin = VP_REAL_INF;
    for (i = 0; i < n; ++i) {
        vp_real d = seg_seg_dist2(a, b, ob->verts[i], ob->verts[(i + 1u) % n]);
        if (!(d > VP_REAL(0.0))) {
            return VP_REAL(0.0); /* the segments cross or touch */
        }
        if (d < dmin) {
            dmin = d;
        }
    }
    return VP_SQRT(dmin);
}

vp_err_t vp_merge_circles(const vp_circle_t *circles, vp_idx_t n, vp_real inflate, vp_circle_t *out,
                          vp_idx_t *n_out, vp_idx_t *group, vp_idx_t *scratch)
{
    vp_idx_t i, m, pass;
    vp_idx_t *act = scratch;     /* the current circles (their root inputs), scratch[0..n) */
    vp_idx_t *aux = scratch + n; /* lead / label, scratch[n..2n) */
    vp_idx_t *parent = group;    /* union-find over the inputs until the end */
    VP_ASSERT(n_out != NULL);
    if (!real_ok(inflate) || inflate < VP_REAL(0.0)) {
        return VP_ERR_INVALID;
    }
    *n_out = 0;
    if (n == 0u) {
        return VP_OK;
    }
    VP_ASSERT(circles != NULL && out != NULL && group != NULL && scratch != NULL);
    for (i = 0; i < n; ++i) {
        if (!real_ok(circles[i].c.x) || !real_ok(circles[i].c.y) || !real_ok(circles[i].r) ||
            circles[i].r < VP_REAL(0.0)) {
            return VP_ERR_INVALID;
        }
    }
    for (i = 0; i < n; ++i) {
        out[i] = circles[i];
        parent[i] = i;
        act[i] = i;
    }
    m = n;
    /* each pass that joins something removes at least one circle: at most n - 1 such passes + 1 */
    for (pass = 0; pass < n; ++pass) {
        sort_idx(act, m, out, VP_KEY_WINDOW);
        if (!merge_sweep(act, m, out, inflate, parent, n)) {
            break;
        }
        m = merge_fold(act, m, out, parent, aux, n);
    }
    VP_ASSERT(pass < n);
    *n_out = merge_output(out, parent, act, aux, n);
    VP_ASSERT(*n_out == m);
    return VP_OK;
}
