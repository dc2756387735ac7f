/*
 * vp_path.c — the exact shortest path among discs in a rectangle: lazy A* over the tangent graph.
 *
 * The model. The free space is the rectangle [lo, hi] minus the open discs. A shortest path in it is
 * "taut": it consists of straight segments that are tangent to the discs where they meet them (or end at
 * start / goal) and of arcs along disc boundaries, entered and left tangentially in one turning sense.
 * The rectangle is convex, so its boundary is never a bend point; circle/circle and circle/wall crossings
 * are not either (a taut path does not bend there). Arcs whose interior would touch another disc or leave
 * the rectangle are not used (at a point where two discs touch no polyline can stay outside both).
 * Start and goal may lie inside discs (the margin of an obstacle): a segment with an end inside a disc
 * obeys the disc's margin rule and ends (starts) outside it. Without vp_path_set_margin the disc is its
 * own shape: the segment moves straight away from its centre. With it (the planner), the disc stands
 * for true shapes (a generator's obstacles, or one obstacle): the caller gives the cone of directions
 * that never come closer to a shape q is within the margin of (outward normals at the shapes' nearest
 * points; q beyond every margin: the nearest shape's), and such a segment must lie in that cone (its
 * edges within tol) and pass the caller's rule (it never comes closer to a shape than its ends are, up
 * to the planner's tolerance, unless it stays out of the shape's margin: gen_rule in vp_planner.c). The path may bend where
 * the segment leaves the last of those discs (an "exit" point on that disc; "entry" points for the goal, read backwards)
 * when it cannot turn further: along an edge of that cone, or along a tangent to another disc whose
 * tangent point lies inside those discs (it grazes that disc, and goes on to where it leaves them).
 * What is optimal, then: the search is exact over its graph, and the graph holds every taut path whose
 * part inside the start's (goal's) discs is one straight segment that goes straight to a tangent point
 * or the other end or bends only where a cone edge or such a tangent leaves the discs. With the disc as its own shape
 * that is every taut path of the model. With true shapes it is every taut path of the model "cone and
 * rule", but not of the planner's rule alone: that rule also allows segments outside the cone (from a
 * point beyond a shape's margin, whose cone is the nearest shape's, narrower than the rule; segments
 * that come closer to a shape by less than the tolerance), and bends inside a disc around a shape are
 * not in the graph. So the path is the shortest of those the graph holds, every segment allowed by the
 * caller's rule (safe), but it may be longer than the shortest path the planner's rule allows, and
 * where the margin leaves no exit the search can report no path that the roadmap finds (rare:
 * regress_shortest_margin_escape counts them, 2 of 400 directed queries with VP_TEST_SEED=24311312267910
 * in float; vp_planner_plan then lets the roadmap decide).
 *
 * The graph. A node is a bend point with its state: the start, an exit point, a tangent point on disc m
 * reached with turning sense o (the path continues along m in sense o), an entry point, the goal. The
 * edges out of a node on disc i with sense o are: along i in sense o over a free arc, then the tangent
 * segment (i, o) -> (m, o') for every other disc m and sense o', or the tangent to a target point, or
 * (entry points on i) the arc alone. Out of the start and exit points: the tangents from the point to
 * every disc in either sense, the segment to a target point, and (exit points) the arcs along their disc
 * as above. Every edge has its exact length (arc length + segment length). The tangent segment of an
 * edge depends only on its key (source disc and sense, or source point; target disc and sense, or target
 * point), not on where along the source disc the path arrived; the arc part depends on that.
 *
 * The search. A* with h(x) = |x - goal|, which is consistent (no edge is shorter than the straight
 * distance it covers), over edges generated lazily: every reached node keeps a cursor over its candidate
 * edges in increasing order of f = g + cost + h(end) (recomputed by a scan of its O(discs) candidates
 * whenever the cursor moves), and the heap holds each node's next candidate. So the heap top is always
 * the open edge of least f — exactly the edge order of A* run on the whole graph. The arc part of an edge
 * is checked when the candidate is scanned (against how far the free arc reaches from the node's point
 * in either sense: O(1) per candidate after an O(discs) set-up per node); the segment part, which costs
 * O(discs), only when the edge is popped. A popped edge whose segment is not free refutes its key for good (the segment is the
 * same for every edge with that key, so none of them is valid), otherwise its end becomes a node with g = the popped f - h: with a
 * consistent h the first edge popped into a state carries that state's least g, so it is never reopened.
 * (Refuted keys are not stored: the same segment may be checked again from another node on its disc.)
 * The first goal edge popped ends the search with the least length over all paths in the graph, and the
 * graph holds every taut path of the model (start and goal outside every disc, or the discs their own
 * shapes; see above for true-shape margins) — so the result is then the global optimum, not the best
 * path of one homotopy class. Ties are broken by candidate id, so a plan is deterministic.
 *
 * Output. Arcs become polyline vertices on the circumscribing polygon of the arc (the polyline is made of
 * tangent lines of the circle, vertices at radius r / cos(theta/2), within max_dev of the arc), so no
 * chord enters the disc; where such a polygon would cut into a neighbouring disc or leave the rectangle,
 * the steps are halved until it does not (bounded).
 *
 * Cost: per reached node one scan of O(discs) candidates per cursor move; per popped edge one O(discs)
 * segment check. Memory: vp_path_ws_t; no heap, no recursion; stack well below 1 KiB.
 */
#include "voroplan/vp_path.h"

/* ---- declarations ------------------------------------------------------------------------------ */

#define VP_PI VP_REAL(3.14159265358979323846)
#define VP_TWO_PI VP_REAL(6.28318530717958647692)

#ifdef VP_REAL_FLOAT
#define VP_PATH_EPS VP_REAL(4e-6)
#define VP_PATH_AEPS VP_REAL(2e-5)
#else
#define VP_PATH_EPS VP_REAL(1e-11)
#define VP_PATH_AEPS VP_REAL(1e-9)
#endif

/* Halvings of the polyline step around an arc before giving up on a neighbour's clearance. */
#define VP_PATH_REFINE 12u
/* Most polyline steps around one arc. */
#define VP_PATH_ARC_STEPS 4096u

enum { PN_START = 0, PN_ARC = 1, PN_EXIT = 2, PN_ENTRY = 3, PN_GOAL = 4 };

/* One candidate edge out of a node. */
typedef struct {
    vp_vec2_t from, arr;
    vp_real cost, dep;
    uint32_t ksrc, kdst;
    vp_idx_t disc;
    int8_t orient, dep_o;
    uint8_t kind;
    bool seg;
} vp_cand_t;

static vp_real dist(vp_vec2_t a, vp_vec2_t b);
static vp_real arc_sweep(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, vp_vec2_t q, int o);
static bool tangent(const vp_circle_t *a, int oa, const vp_circle_t *b, int ob, vp_vec2_t *ta, vp_vec2_t *tb);
static bool disc_rule(const vp_circle_t *c, vp_vec2_t a, vp_vec2_t b, vp_real tol, bool a_may, bool b_may);
static bool seg_free(const vp_path_ws_t *ws, vp_vec2_t a, vp_vec2_t b);
static bool in_box(const vp_path_ws_t *ws, vp_vec2_t p);
static vp_real arc_tol(const vp_path_ws_t *ws, vp_idx_t i);
static void arc_limits(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, vp_real *lim);
static uint32_t hash_of(const vp_path_ws_t *ws, uint32_t ksrc, uint32_t kdst);
static void hash_resize(vp_path_ws_t *ws, uint32_t n);
static vp_idx_t lookup(const vp_path_ws_t *ws, uint32_t ksrc, uint32_t kdst);
static vp_err_t new_node(vp_path_ws_t *ws, const vp_cand_t *c, vp_idx_t parent, vp_real g, vp_idx_t *out);
static bool cand(const vp_path_ws_t *ws, vp_idx_t x, uint32_t id, vp_cand_t *c);
static bool key_before(vp_real fa, vp_vec2_t pa, uint32_t ia, vp_real fb, vp_vec2_t pb, uint32_t ib);
static bool next_cand(vp_path_ws_t *ws, vp_idx_t x);
static bool heap_less(const vp_path_ws_t *ws, vp_idx_t a, vp_idx_t b);
static void heap_up(vp_path_ws_t *ws, vp_idx_t k);
static void heap_down(vp_path_ws_t *ws, vp_idx_t k);
static void heap_push(vp_path_ws_t *ws, vp_idx_t x);
static void heap_remove_top(vp_path_ws_t *ws);
static uint8_t away_dirs(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t q, vp_vec2_t *u);
static uint8_t margin_points(const vp_path_ws_t *ws, vp_vec2_t q, vp_vec2_t *pt, vp_idx_t *pd);
static vp_err_t emit(vp_vec2_t *pts, vp_idx_t cap, vp_idx_t *n, vp_vec2_t p, vp_real *len);
static VP_NOINLINE vp_err_t emit_arc(const vp_path_ws_t *ws, vp_idx_t x, vp_real max_dev, vp_vec2_t *pts,
                                     vp_idx_t cap, vp_idx_t *n, vp_real *len);

/* ---- geometry ---------------------------------------------------------------------------------- */

static vp_real dist(vp_vec2_t a, vp_vec2_t b)
{
    vp_real dx = a.x - b.x, dy = a.y - b.y;
    return VP_SQRT(dx * dx + dy * dy);
}

/* The sweep (radians, [0, 2 pi)) of the arc of disc i from its point p to its point q in sense o, from
 * the chord q - p against the radius p - c (atan2 of their cross and of the dot of p - c with q - c), not
 * from two absolute angles: on a disc far larger than its angles' resolution (kilometres in float) two
 * atan2 values are as far off as the arc is long. An arc that goes back by at most tol along the circle
 * is none (rounding), not all but that of the circle. */
static vp_real arc_sweep(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, vp_vec2_t q, int o)
{
    const vp_circle_t *ci = &ws->disc[i];
    vp_real vx = p.x - ci->c.x, vy = p.y - ci->c.y, dx = q.x - p.x, dy = q.y - p.y;
    vp_real s = (vp_real)o * VP_ATAN2(vx * dy - vy * dx, vx * (vx + dx) + vy * (vy + dy));
    if (s < VP_REAL(0.0)) {
        s = -s * ci->r <= ws->tol ? VP_REAL(0.0) : s + VP_TWO_PI;
    }
    return s;
}

/* The segment that leaves circle a with turning sense oa (+1: a on its left) and arrives at circle b
 * with sense ob, tangent to both (a radius 0 is a point; its sense does not matter). With w = cb - ca,
 * travel direction u and L = u turned left: ta = ca - oa ra L, tb = cb - ob rb L, so w.L = ob rb - oa ra
 * = k and u = w / |w| turned clockwise by asin(k / |w|). False when the tangent does not exist. */
static bool tangent(const vp_circle_t *a, int oa, const vp_circle_t *b, int ob, vp_vec2_t *ta, vp_vec2_t *tb)
{
    vp_real wx = b->c.x - a->c.x, wy = b->c.y - a->c.y;
    vp_real d = VP_SQRT(wx * wx + wy * wy);
    vp_real k = (vp_real)ob * b->r - (vp_real)oa * a->r, s, c, ux, uy;
    if (!(d > VP_FABS(k)) || !(d > VP_REAL(0.0))) {
        return false;
    }
    wx /= d;
    wy /= d;
    s = k / d;
    c = VP_SQRT(VP_REAL(1.0) - s * s);
    ux = wx * c + wy * s;
    uy = -wx * s + wy * c;
    /* L = (-uy, ux) */
    ta->x = a->c.x + (vp_real)oa * a->r * uy;
    ta->y = a->c.y - (vp_real)oa * a->r * ux;
    tb->x = b->c.x + (vp_real)ob * b->r * uy;
    tb->y = b->c.y - (vp_real)ob * b->r * ux;
    return true;
}

/* The disc rule for one segment a -> b: from inside the disc (a may be there only when a_may: the start)
 * straight away from its centre, into it (b_may: the goal) straight towards it, never inside at both
 * ends, otherwise not through its interior. */
static bool disc_rule(const vp_circle_t *c, vp_vec2_t a, vp_vec2_t b, vp_real tol, bool a_may, bool b_may)
{
    vp_real r = c->r - tol, dx = b.x - a.x, dy = b.y - a.y, l2, t, px, py;
    bool a_in = a_may && dist(a, c->c) < r;
    bool b_in = b_may && dist(b, c->c) < r;
    if (a_in && b_in) {
        return false;
    }
    /* a ray along an edge of the cone of allowed directions is perpendicular: within tol */
    if (a_in) {
        return dx * (a.x - c->c.x) + dy * (a.y - c->c.y) >= -tol * VP_SQRT(dx * dx + dy * dy);
    }
    if (b_in) {
        return -dx * (b.x - c->c.x) - dy * (b.y - c->c.y) >= -tol * VP_SQRT(dx * dx + dy * dy);
    }
    l2 = dx * dx + dy * dy;
    t = VP_REAL(0.0);
    if (l2 > VP_REAL(0.0)) {
        t = ((c->c.x - a.x) * dx + (c->c.y - a.y) * dy) / l2;
        t = t < VP_REAL(0.0) ? VP_REAL(0.0) : (t > VP_REAL(1.0) ? VP_REAL(1.0) : t);
    }
    px = a.x + t * dx - c->c.x;
    py = a.y + t * dy - c->c.y;
    return px * px + py * py >= r * r || r <= VP_REAL(0.0);
}

static bool in_box(const vp_path_ws_t *ws, vp_vec2_t p)
{
    return p.x >= ws->lo.x - ws->tol && p.x <= ws->hi.x + ws->tol && p.y >= ws->lo.y - ws->tol &&
           p.y <= ws->hi.y + ws->tol;
}

/* Segment check: endpoints in the rectangle (convex: then all of it), every disc's rule. O(discs). */
static bool seg_free(const vp_path_ws_t *ws, vp_vec2_t a, vp_vec2_t b)
{
    vp_idx_t i;
    bool a_may = a.x == ws->start.x && a.y == ws->start.y, b_may = b.x == ws->goal.x && b.y == ws->goal.y;
    vp_real x0 = a.x < b.x ? a.x : b.x, x1 = a.x < b.x ? b.x : a.x;
    vp_real y0 = a.y < b.y ? a.y : b.y, y1 = a.y < b.y ? b.y : a.y;
    if (!in_box(ws, a) || !in_box(ws, b)) {
        return false;
    }
    for (i = 0; i < ws->n_disc; ++i) {
        const vp_circle_t *c = &ws->disc[i];
        if (c->c.x + c->r < x0 || c->c.x - c->r > x1 || c->c.y + c->r < y0 || c->c.y - c->r > y1) {
            continue; /* bounding boxes apart */
        }
        bool a_in = dist(a, c->c) < c->r - ws->tol, b_in = dist(b, c->c) < c->r - ws->tol;
        if (ws->seg_ok != NULL && ((a_may && a_in) || (b_may && b_in))) {
            /* an end inside (the start or the goal): the other end outside (the model: no bend point
             * in a disc), the segment in the cone, and the caller's rule for the true shapes */
            vp_vec2_t u[VP_PATH_AWAY], q = a_may && a_in ? a : b, o = a_may && a_in ? b : a;
            vp_real vx = o.x - q.x, vy = o.y - q.y, vl = VP_SQRT(vx * vx + vy * vy);
            uint8_t nu, k;
            if (a_in && b_in) {
                return false;
            }
            /* in the cone the caller gives (edges: within tol), as the exit and entry rays are */
            nu = away_dirs(ws, i, q, u);
            for (k = 0; k < nu; ++k) {
                if (vx * u[k].x + vy * u[k].y < -ws->tol * vl) {
                    return false;
                }
            }
            if (!ws->seg_ok(ws->mctx, ws->tag[i], a, b)) {
                return false;
            }
            continue;
        }
        if (!disc_rule(c, a, b, ws->tol, a_may, b_may)) {
            return false;
        }
    }
    return true;
}

/* ---- blocked arcs -------------------------------------------------------------------------------- */

/* The angle tolerance on disc i: atol, or the angle of tol along its circle where that is less (a disc
 * of kilometres: atol would be metres there). */
static vp_real arc_tol(const vp_path_ws_t *ws, vp_idx_t i)
{
    return ws->tol < ws->atol * ws->disc[i].r ? ws->tol / ws->disc[i].r : ws->atol;
}

/* How far (radians) the free arc of disc i reaches from its point p clockwise (lim[0]) and counter-
 * clockwise (lim[1]): up to the first part of the circle that lies in another disc or outside the
 * rectangle (touching counts), plus the angle tolerance arc_tol (all when p is in such a part). Each part is found from p: the angle to
 * the other disc's centre from the cross and dot of p - c with that centre - p, its half width from
 * that centre's distance to the circle through p, (d^2 - |p - c|^2) / (d + |p - c|): no absolute angles
 * and no difference of squared radii, which on a disc of kilometres (float) are millimetres off, as far
 * as a small disc beside the arc reaches into it. The centres' distance d comes as |p - c| d = the norm
 * of that cross and dot (Lagrange's identity), good to the rounding of p, not as the root of |p - c|^2 +
 * (d^2 - |p - c|^2): for centres that coincide that is the root of a rounding (1.5e-8 r in double, 3e-4 r
 * in float, or NaN), and a disc given twice blocked a quarter of its own circle either side of p (fuzz
 * shortest-longer, regress_concentric_discs). O(discs). */
static void arc_limits(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, vp_real *lim)
{
    const vp_circle_t ci = ws->disc[i];
    vp_real vx = p.x - ci.c.x, vy = p.y - ci.c.y, l2 = vx * vx + vy * vy, lv = VP_SQRT(l2), at = arc_tol(ws, i);
    uint32_t j;
    lim[0] = VP_TWO_PI;
    lim[1] = VP_TWO_PI;
    for (j = 0; j < (uint32_t)ws->n_disc + 4u && lv > VP_REAL(0.0); ++j) {
        vp_real psi, h, beta, sc;
        int s;
        /* h = sin^2(beta / 2) of the blocked part's half width beta, psi the angle to its centre */
        if (j < ws->n_disc) {
            const vp_circle_t cj = ws->disc[j];
            vp_real wx = cj.c.x - p.x, wy = cj.c.y - p.y, vw = vx * wx + vy * wy, cr = vx * wy - vy * wx, dt = l2 + vw;
            vp_real e2 = VP_REAL(2.0) * vw + wx * wx + wy * wy, m = VP_SQRT(dt * dt + cr * cr), e = e2 * lv / (m + l2);
            if (j == i || VP_FABS(e - ws->tol) >= cj.r) {
                /* e = d - lv >= rj + tol or <= tol - rj: apart, or inside disc i (its interior meets no
                 * point of i's circle) */
                continue;
            }
            psi = VP_ATAN2(cr, dt);
            /* 1 - cos(beta) = (rj^2 - e^2) / (2 m), m = lv d; at least 1 when all of i's circle is in j
             * (rj >= d + lv): beta = pi, also for d = 0 (no division then) */
            h = (cj.r - e) * (cj.r + e);
            m *= VP_REAL(4.0);
            h = h < m ? h / m : VP_REAL(1.0);
        } else {
            /* left, right, bottom, top (axis w >> 1, the high side when w & 1): the part beyond the wall,
             * centred at its outward normal n; the centre is dd from the wall (p's distance inside it plus
             * v . n), cos(beta) = dd / lv */
            uint32_t w = j - ws->n_disc, ax = w >> 1u;
            vp_real sg = (w & 1u) ? VP_REAL(1.0) : -VP_REAL(1.0), vn = sg * (ax ? vy : vx);
            vp_real dd = sg * ((w & 1u) ? (ax ? ws->hi.y - p.y : ws->hi.x - p.x) : (ax ? ws->lo.y - p.y : ws->lo.x - p.x));
            dd += vn;
            if (!(dd < lv + ws->tol)) {
                continue;
            }
            psi = VP_ATAN2(ax ? sg * vx : -sg * vy, vn);
            h = (lv - dd) / (VP_REAL(2.0) * lv);
        }
        h = h >= VP_REAL(1.0) ? VP_REAL(1.0) : (h > VP_REAL(0.0) ? VP_SQRT(h) : VP_REAL(0.0));
        beta = VP_REAL(2.0) * VP_ATAN2(h, VP_SQRT(VP_REAL(1.0) - h * h));
        sc = psi < VP_REAL(0.0) ? psi + VP_TWO_PI : psi;
        if (beta >= VP_PI - at || sc < beta - at || sc > VP_TWO_PI - beta + at) {
            lim[0] = at; /* p itself is in the blocked part */
            lim[1] = at;
            return;
        }
        for (s = 0; s < 2; ++s) {
            vp_real l = (s ? sc : VP_TWO_PI - sc) - beta + at;
            if (l < lim[s]) {
                lim[s] = l;
            }
        }
    }
}

/* ---- node table --------------------------------------------------------------------------------- */

static uint32_t hash_of(const vp_path_ws_t *ws, uint32_t ksrc, uint32_t kdst)
{
    uint32_t h = ksrc * 2654435761u ^ (kdst + 0x9E3779B9u) * 2246822519u;
    h ^= h >> 15;
    return h % ws->n_hash;
}

/* Heads [0, n) empty and in use (n <= VP_PATH_HASH), the nodes so far linked again: the table grows
 * with the search (at most half as many nodes as heads), so init costs what is used. */
static void hash_resize(vp_path_ws_t *ws, uint32_t n)
{
    uint32_t i;
    ws->n_hash = n;
    for (i = 0; i < n; ++i) {
        ws->hash[i] = VP_NONE;
    }
    for (i = 0; i < ws->n_node; ++i) { /* in creation order: each chain newest first, as before */
        uint32_t h = hash_of(ws, ws->node[i].ksrc, ws->node[i].kdst);
        ws->node[i].hnext = ws->hash[h];
        ws->hash[h] = (vp_idx_t)i;
    }
}

static vp_idx_t lookup(const vp_path_ws_t *ws, uint32_t ksrc, uint32_t kdst)
{
    vp_idx_t x = ws->hash[hash_of(ws, ksrc, kdst)];
    uint32_t guard = 0;
    while (x != VP_NONE && guard++ < VP_MAX_PATH_NODES) {
        if (ws->node[x].ksrc == ksrc && ws->node[x].kdst == kdst) {
            return x;
        }
        x = ws->node[x].hnext;
    }
    return VP_NONE;
}

static vp_err_t new_node(vp_path_ws_t *ws, const vp_cand_t *c, vp_idx_t parent, vp_real g, vp_idx_t *out)
{
    vp_pnode_t *nd;
    uint32_t h;
    if (ws->n_node >= VP_MAX_PATH_NODES) {
        return VP_ERR_CAPACITY;
    }
    if (2u * ((uint32_t)ws->n_node + 1u) > ws->n_hash && ws->n_hash < (uint32_t)VP_PATH_HASH) {
        uint32_t n = 4u * ((uint32_t)ws->n_node + 1u);
        hash_resize(ws, n < (uint32_t)VP_PATH_HASH ? n : (uint32_t)VP_PATH_HASH);
    }
    h = hash_of(ws, c->ksrc, c->kdst);
    nd = &ws->node[ws->n_node];
    nd->pt = c->arr;
    nd->g = g;
    nd->cf = -VP_REAL_INF;
    nd->cid = 0;
    nd->dep = c->dep;
    nd->ksrc = c->ksrc;
    nd->kdst = c->kdst;
    nd->disc = c->disc;
    nd->parent = parent;
    nd->hpos = VP_NONE;
    nd->orient = c->orient;
    nd->dep_o = c->dep_o;
    nd->kind = c->kind;
    nd->lim[0] = VP_REAL(0.0);
    nd->lim[1] = VP_REAL(0.0);
    if (c->disc != VP_NONE) {
        arc_limits(ws, c->disc, c->arr, nd->lim);
    }
    nd->hnext = ws->hash[h];
    ws->hash[h] = ws->n_node;
    *out = ws->n_node;
    ws->n_node++;
    return VP_OK;
}

/* ---- candidates --------------------------------------------------------------------------------- */

/* Candidate ids of a node: 8 m + q for disc m (q 0, 1: tangent from the node's point arriving with
 * sense -1 / +1; q 2..5: arc along the node's disc with sense (q - 2) >> 1 ? +1 : -1, then the bitangent
 * arriving with sense (q - 2) & 1 ? +1 : -1); then 8 n + 8 k + q for target k (q 0: segment from the
 * point; q 1, 2: arc with sense -1 / +1 then the tangent to the target; q 3, 4: arc with sense -1 / +1 to
 * the target on the same disc); then 8 n + 8 VP_PATH_TARGETS + e for the start's exit point e. False when the candidate
 * does not exist or its arc is not free. */
static bool cand(const vp_path_ws_t *ws, vp_idx_t x, uint32_t id, vp_cand_t *c)
{
    const vp_pnode_t *nd = &ws->node[x];
    const uint32_t nd8 = 8u * (uint32_t)ws->n_disc;
    const uint32_t pcode = 2u * (uint32_t)ws->n_disc + (uint32_t)x;
    const bool point = nd->kind == PN_START || nd->kind == PN_EXIT;
    int o = 0;
    vp_circle_t src;
    c->seg = true;
    c->dep_o = 0;
    c->dep = VP_REAL(0.0);
    c->from = nd->pt;
    src.c = nd->pt;
    src.r = VP_REAL(0.0);
    if (nd->kind == PN_ENTRY) {
        if (id != nd8) {
            return false;
        }
    }
    if (id < nd8) {
        vp_idx_t m = (vp_idx_t)(id >> 3);
        uint32_t q = id & 7u;
        int om;
        if (m == nd->disc || q > 5u) {
            return false;
        }
        if (q < 2u) {
            vp_vec2_t t0;
            if (!point) {
                return false;
            }
            om = q ? 1 : -1;
            if (!tangent(&src, 0, &ws->disc[m], om, &t0, &c->arr)) {
                return false;
            }
            c->ksrc = pcode;
            c->cost = dist(nd->pt, c->arr);
        } else {
            if (nd->disc == VP_NONE) {
                return false;
            }
            o = ((q - 2u) >> 1) ? 1 : -1;
            om = ((q - 2u) & 1u) ? 1 : -1;
            if (nd->kind == PN_ARC && o != nd->orient) {
                return false;
            }
            if (!tangent(&ws->disc[nd->disc], o, &ws->disc[m], om, &c->from, &c->arr)) {
                return false;
            }
            c->ksrc = 2u * (uint32_t)nd->disc + (o > 0 ? 1u : 0u);
        }
        c->kdst = 2u * (uint32_t)m + (om > 0 ? 1u : 0u);
        c->disc = m;
        c->orient = (int8_t)om;
        c->kind = PN_ARC;
    } else if (id < nd8 + 8u * VP_PATH_TARGETS) {
        uint32_t k = (id - nd8) >> 3, q = (id - nd8) & 7u;
        if (k >= ws->n_tgt || q > 4u) {
            return false;
        }
        c->arr = ws->tgt[k];
        c->disc = ws->tgt_disc[k];
        c->orient = 0;
        c->kind = k == 0u ? PN_GOAL : PN_ENTRY;
        c->kdst = 2u * (uint32_t)ws->n_disc + k;
        if (nd->kind == PN_ENTRY && k != 0u) {
            return false;
        }
        if (q == 0u) {
            if (!point && nd->kind != PN_ENTRY) {
                return false;
            }
            c->ksrc = pcode;
            c->cost = dist(nd->pt, c->arr);
        } else {
            if (nd->disc == VP_NONE || nd->kind == PN_ENTRY) {
                return false;
            }
            o = (q == 1u || q == 3u) ? -1 : 1;
            if (nd->kind == PN_ARC && o != nd->orient) {
                return false;
            }
            c->ksrc = 2u * (uint32_t)nd->disc + (o > 0 ? 1u : 0u);
            if (q <= 2u) {
                vp_circle_t t;
                t.c = c->arr;
                t.r = VP_REAL(0.0);
                if (!tangent(&ws->disc[nd->disc], o, &t, 0, &c->from, &c->arr)) {
                    return false;
                }
                c->arr = ws->tgt[k];
            } else {
                if (k == 0u || ws->tgt_disc[k] != nd->disc) {
                    return false;
                }
                c->from = c->arr;
                c->seg = false;
                c->kdst += VP_PATH_TARGETS;
            }
        }
    } else {
        uint32_t e = id - nd8 - 8u * VP_PATH_TARGETS;
        if (nd->kind != PN_START || e >= (uint32_t)ws->n_ex) {
            return false;
        }
        c->arr = ws->ex[e];
        c->disc = ws->ex_disc[e];
        c->orient = 0;
        c->kind = PN_EXIT;
        c->ksrc = pcode;
        c->kdst = 2u * (uint32_t)ws->n_disc + 2u * VP_PATH_TARGETS + e;
        c->cost = dist(nd->pt, c->arr);
    }
    if (o != 0) {
        /* the arc along the node's disc from its point to c->from */
        const vp_circle_t *ci = &ws->disc[nd->disc];
        vp_real sw = arc_sweep(ws, nd->disc, nd->pt, c->from, o);
        if (sw > nd->lim[o > 0 ? 1 : 0]) {
            return false;
        }
        c->dep = sw;
        c->dep_o = (int8_t)o;
        c->cost = sw * ci->r + (c->seg ? dist(c->from, c->arr) : VP_REAL(0.0));
    }
    return true;
}

/* The order of candidate edges: by f, equal f by where the edge ends (x, then y), then by candidate id
 * (which orders by disc index: so only for edges that end at one point). Breaking ties of f by id alone
 * made the path depend on the discs' order, which a local update of the planner changes (fuzz G21, G22:
 * near-coincident circles, a bend 1e-6 m or 3e-5 m apart). */
static bool key_before(vp_real fa, vp_vec2_t pa, uint32_t ia, vp_real fb, vp_vec2_t pb, uint32_t ib)
{
    if (fa != fb) {
        return fa < fb;
    }
    if (pa.x != pb.x) {
        return pa.x < pb.x;
    }
    return pa.y != pb.y ? pa.y < pb.y : ia < ib;
}

/* Scan node x's candidates for the least (f, end, id) (key_before) after its cursor whose key is not taken yet; the
 * cursor moves there (VP_REAL_INF: none left). O(discs). */
static bool next_cand(vp_path_ws_t *ws, vp_idx_t x)
{
    vp_pnode_t *nd = &ws->node[x];
    const uint32_t nd8 = 8u * (uint32_t)ws->n_disc, total = nd8 + 8u * VP_PATH_TARGETS + VP_PATH_MARGIN;
    uint32_t id, best_id = UINT32_MAX;
    vp_real best_f = VP_REAL_INF;
    vp_vec2_t cur = nd->pt, best = nd->pt;
    vp_cand_t c;
    /* the q of a disc's ids (8 m + q) cand may accept from this node: on an arc (sense -1 or +1) only 2, 3
     * or 4, 5, its sense (cand refuses the others, and decides on these) */
    const uint32_t qs = nd->kind != PN_ARC ? 0x3Fu : 0x0Cu << (nd->orient + 1);
    if (nd->cf > -VP_REAL_INF && cand(ws, x, nd->cid, &c)) {
        cur = c.arr; /* the cursor's end, its tie key */
    }
    for (id = 0; id < total; ++id) {
        vp_real f;
        if ((id & 7u) == 0u && id < nd8 && best_id != UINT32_MAX) {
            /* a lower bound for every edge to disc m: the point's distance to the disc, then the disc's
             * to the goal (arc and segment are at least the first, the rest at least the second) */
            const vp_circle_t *cm = &ws->disc[id >> 3];
            vp_real thr = best_f * (VP_REAL(1.0) + VP_REAL(4.0) * VP_PATH_EPS) + ws->tol;
            vp_real d1 = dist(nd->pt, cm->c) - cm->r, lb = nd->g + (d1 > VP_REAL(0.0) ? d1 : VP_REAL(0.0));
            if (!(lb > thr)) { /* else lb + the second term is above thr too (rounding is monotone) */
                vp_real d2 = dist(cm->c, ws->goal) - cm->r;
                lb += d2 > VP_REAL(0.0) ? d2 : VP_REAL(0.0);
            }
            if (lb > thr) {
                id += 7u;
                continue;
            }
        }
        if ((id < nd8 && ((qs >> (id & 7u)) & 1u) == 0u) || !cand(ws, x, id, &c)) {
            continue;
        }
        f = nd->g + c.cost + dist(c.arr, ws->goal);
        if (!key_before(nd->cf, cur, nd->cid, f, c.arr, id)) {
            continue; /* at or before the cursor: already taken */
        }
        if (!key_before(f, c.arr, id, best_f, best, best_id)) {
            continue;
        }
        if (lookup(ws, c.ksrc, c.kdst) != VP_NONE) {
            continue;
        }
        best_f = f;
        best_id = id;
        best = c.arr;
    }
    nd->cf = best_f;
    nd->cid = best_id;
    return best_id != UINT32_MAX;
}

/* ---- heap of nodes by their next candidate ------------------------------------------------------ */

static bool heap_less(const vp_path_ws_t *ws, vp_idx_t a, vp_idx_t b)
{
    const vp_pnode_t *x = &ws->node[a], *y = &ws->node[b];
    vp_cand_t ca, cb;
    if (x->cf != y->cf || !cand(ws, a, x->cid, &ca) || !cand(ws, b, y->cid, &cb)) {
        return x->cf < y->cf;
    }
    /* equal f: by where the edges end, then by candidate id and node (the same point) */
    if (ca.arr.x != cb.arr.x || ca.arr.y != cb.arr.y || x->cid != y->cid) {
        return key_before(x->cf, ca.arr, x->cid, y->cf, cb.arr, y->cid);
    }
    return a < b;
}

static void heap_up(vp_path_ws_t *ws, vp_idx_t k)
{
    uint32_t guard = 0;
    while (k > 0u && guard++ < 64u) {
        vp_idx_t par = (vp_idx_t)((k - 1u) / 2u), t;
        if (!heap_less(ws, ws->heap[k], ws->heap[par])) {
            break;
        }
        t = ws->heap[k];
        ws->heap[k] = ws->heap[par];
        ws->heap[par] = t;
        ws->node[ws->heap[k]].hpos = k;
        ws->node[ws->heap[par]].hpos = par;
        k = par;
    }
}

static void heap_down(vp_path_ws_t *ws, vp_idx_t k)
{
    uint32_t guard = 0;
    while (guard++ < 64u) {
        uint32_t l = 2u * (uint32_t)k + 1u, r = l + 1u, m = k;
        vp_idx_t t;
        if (l < ws->n_heap && heap_less(ws, ws->heap[l], ws->heap[m])) {
            m = l;
        }
        if (r < ws->n_heap && heap_less(ws, ws->heap[r], ws->heap[m])) {
            m = r;
        }
        if (m == k) {
            break;
        }
        t = ws->heap[k];
        ws->heap[k] = ws->heap[m];
        ws->heap[m] = t;
        ws->node[ws->heap[k]].hpos = k;
        ws->node[ws->heap[m]].hpos = (vp_idx_t)m;
        k = (vp_idx_t)m;
    }
}

static void heap_push(vp_path_ws_t *ws, vp_idx_t x)
{
    ws->heap[ws->n_heap] = x;
    ws->node[x].hpos = ws->n_heap;
    ws->n_heap++;
    heap_up(ws, (vp_idx_t)(ws->n_heap - 1u));
}

static void heap_remove_top(vp_path_ws_t *ws)
{
    ws->node[ws->heap[0]].hpos = VP_NONE;
    ws->n_heap--;
    if (ws->n_heap > 0u) {
        ws->heap[0] = ws->heap[ws->n_heap];
        ws->node[ws->heap[0]].hpos = 0;
        heap_down(ws, 0);
    }
}

/* ---- margins -------------------------------------------------------------------------------------- */

/* The directions that bound disc i's cone at q (inside it): the caller's outward normals of the true
 * shapes (vp_path_set_margin), by default the unit vector from the centre to q (none at the centre). */
static uint8_t away_dirs(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t q, vp_vec2_t *u)
{
    const vp_circle_t ci = ws->disc[i];
    vp_real vx = q.x - ci.c.x, vy = q.y - ci.c.y, vl = VP_SQRT(vx * vx + vy * vy);
    uint8_t n;
    if (ws->away != NULL) {
        n = ws->away(ws->mctx, ws->tag[i], q, u, (uint8_t)VP_PATH_AWAY);
        return n > VP_PATH_AWAY ? (uint8_t)VP_PATH_AWAY : n;
    }
    if (!(vl > VP_REAL(0.0))) {
        return 0;
    }
    u[0].x = vx / vl;
    u[0].y = vy / vl;
    return 1;
}

/* The order of q's margin points: nearer q first, then by x, then y (geometry, not disc index). */
static bool mp_before(vp_vec2_t q, vp_vec2_t a, vp_vec2_t b)
{
    vp_real ea = (a.x - q.x) * (a.x - q.x) + (a.y - q.y) * (a.y - q.y);
    vp_real eb = (b.x - q.x) * (b.x - q.x) + (b.y - q.y) * (b.y - q.y);
    if (ea != eb) {
        return ea < eb;
    }
    return a.x != b.x ? a.x < b.x : a.y < b.y;
}

/* Keep x (on disc d) among q's margin points pt / pd [0, n), which stay in mp_before order: of points
 * within 16 tol of each other the first in that order, of more than VP_PATH_MARGIN the first ones. So
 * the set depends on the geometry, not on the order the discs were added in (a local update of the
 * planner reuses generator slots). The new count. O(VP_PATH_MARGIN). */
static uint8_t margin_keep(const vp_path_ws_t *ws, vp_vec2_t q, vp_vec2_t *pt, vp_idx_t *pd, uint8_t n, vp_vec2_t x,
                           vp_idx_t d)
{
    uint8_t e, w = n;
    for (e = 0; e < n; ++e) {
        if (dist(pt[e], x) <= VP_REAL(16.0) * ws->tol) {
            if (mp_before(q, pt[e], x)) {
                return n; /* a duplicate before x */
            }
            w = e; /* x replaces it */
            break;
        }
    }
    if (w == n) {
        if (n < VP_PATH_MARGIN) {
            n++;
        } else if (!mp_before(q, x, pt[--w])) {
            return n; /* the last one stays */
        }
    }
    for (; w > 0u && mp_before(q, x, pt[w - 1u]); --w) {
        pt[w] = pt[w - 1u];
        pd[w] = pd[w - 1u];
    }
    pt[w] = x;
    pd[w] = d;
    return n;
}

/* q inside discs: where the first segment from q may end and the path bend — on the last of q's discs
 * that the segment leaves, for each direction the segment cannot turn past: an edge of the cone of
 * directions v with v . u >= 0 for every direction u that bounds the cone of a disc holding q (away_dirs:
 * a direction perpendicular to one u that keeps v . u' >= 0 for the others), or a tangent from q to
 * another disc whose tangent point lies inside q's discs (the segment grazes that disc there and cannot
 * end inside: it goes on to where it leaves them; without these points the path would jump to another
 * route where a tangent point crosses a disc's boundary). Two cone edges in exact arithmetic when the
 * cone is a proper cone, rounding can accept a few more, kept too; at most VP_PATH_MARGIN points in the
 * rectangle, the nearest q (margin_keep), written to pt / pd. O(discs^2 x VP_PATH_AWAY^2). */
static uint8_t margin_points(const vp_path_ws_t *ws, vp_vec2_t q, vp_vec2_t *pt, vp_idx_t *pd)
{
    uint8_t n = 0;
    vp_idx_t k, i;
    vp_vec2_t uk[VP_PATH_AWAY], ui[VP_PATH_AWAY];
    int s;
    for (k = 0; k < ws->n_disc; ++k) {
        const vp_circle_t ck = ws->disc[k];
        vp_real dk = dist(q, ck.c);
        uint8_t nk = 1, a;
        if (dk < ck.r - ws->tol) {
            nk = away_dirs(ws, k, q, uk);
        } else if (!(dk > ck.r + ws->tol)) {
            continue; /* q on disc k's circle: no tangent */
        }
        for (a = 0; a < nk; ++a) {
            for (s = -1; s <= 1; s += 2) {
                vp_real rx, ry, tbest = -VP_REAL(1.0), tmin = VP_REAL(0.0);
                vp_idx_t jb = VP_NONE;
                bool ok = true;
                uint8_t ni, b;
                vp_vec2_t x;
                if (dk < ck.r - ws->tol) {
                    rx = -(vp_real)s * uk[a].y; /* an edge of disc k's cone */
                    ry = (vp_real)s * uk[a].x;
                } else {
                    vp_circle_t cq;
                    cq.c = q;
                    cq.r = VP_REAL(0.0);
                    (void)tangent(&cq, 0, &ck, s, &x, &x); /* exists: q is outside disc k */
                    tmin = dist(q, x);
                    rx = (x.x - q.x) / tmin;
                    ry = (x.y - q.y) / tmin;
                }
                for (i = 0; i < ws->n_disc && ok; ++i) {
                    const vp_circle_t ci = ws->disc[i];
                    vp_real vx = q.x - ci.c.x, vy = q.y - ci.c.y, vl = VP_SQRT(vx * vx + vy * vy);
                    if (vl < ci.r - ws->tol) {
                        vp_real bb = rx * vx + ry * vy, cc = vl * vl - ci.r * ci.r, t;
                        ni = away_dirs(ws, i, q, ui);
                        for (b = 0; b < ni; ++b) {
                            if (rx * ui[b].x + ry * ui[b].y < -ws->tol) {
                                ok = false; /* closer to a shape of disc i */
                            }
                        }
                        t = -bb + VP_SQRT(bb * bb - cc);
                        /* a tie (x on both circles): the smaller disc, not the first index (t >= 0 > -1:
                         * jb is set) */
                        if (t > tbest || (t == tbest && ci.r < ws->disc[jb].r)) {
                            tbest = t;
                            jb = i;
                        }
                    }
                }
                if (jb == VP_NONE) {
                    return n; /* q is in no disc (O(discs) then) */
                }
                if (!ok || !(tbest > tmin)) {
                    continue; /* a tangent point outside q's discs: the tangent itself is a candidate */
                }
                x.x = q.x + tbest * rx;
                x.y = q.y + tbest * ry;
                if (in_box(ws, x)) {
                    n = margin_keep(ws, q, pt, pd, n, x, jb); /* outside the rectangle: no segment ends there */
                }
            }
        }
    }
    return n;
}

/* ---- output ----------------------------------------------------------------------------------------- */

static vp_err_t emit(vp_vec2_t *pts, vp_idx_t cap, vp_idx_t *n, vp_vec2_t p, vp_real *len)
{
    if (*n > 0u) {
        vp_real d = dist(pts[*n - 1u], p);
        if (d == VP_REAL(0.0)) {
            return VP_OK;
        }
        *len += d;
    }
    if (*n >= cap) {
        return VP_ERR_CAPACITY;
    }
    pts[*n] = p;
    (*n)++;
    return VP_OK;
}

/* The vertex at angle phi (sense o) from p0 and radius rr = |p0 - c| + off of the disc whose outward unit
 * radius at p0 is u: p0 + (rr cos phi - |p0 - c|) u + rr sin phi (u turned by o). */
static vp_vec2_t arc_vertex(vp_vec2_t p0, const vp_real *u, int o, vp_real off, vp_real rr, vp_real phi)
{
    vp_real s2 = VP_SIN(VP_REAL(0.5) * phi), a = off - VP_REAL(2.0) * rr * s2 * s2, b = (vp_real)o * rr * VP_SIN(phi);
    vp_vec2_t v;
    v.x = p0.x + a * u[0] - b * u[1];
    v.y = p0.y + a * u[1] + b * u[0];
    return v;
}

/* The arc of disc i from its point p0 over sweep (sense o) as the vertices of its circumscribing
 * polygon (tangent lines at p0 and every theta after it; vertices at radius r / cos(theta / 2) + tol,
 * within max_dev + tol of the circle), then the arc's end point q (the tangent point the next segment
 * starts at, as the search checked it). The vertices are p0 moved along its radius and its tangent (a
 * vertex at angle phi and radius rr: rr cos phi - |p0 - c| along the radius, rr sin phi along the
 * tangent), not the centre plus a radius vector: on a disc of kilometres in float the latter is only
 * good to millimetres, the former to the rounding of the offsets. The step is halved while the polygon
 * would cut a neighbouring disc or leave the rectangle. */
static VP_NOINLINE vp_err_t emit_arc(const vp_path_ws_t *ws, vp_idx_t x, vp_real max_dev, vp_vec2_t *pts,
                                     vp_idx_t cap, vp_idx_t *n, vp_real *len)
{
    const vp_pnode_t *from = &ws->node[x], *to = &ws->node[from->parent];
    const vp_idx_t i = from->disc;
    const vp_circle_t ci = ws->disc[i];
    const vp_vec2_t p0 = from->pt;
    const vp_real sweep = to->dep;
    const int o = to->dep_o;
    vp_real r = ci.r, h, th = VP_REAL(0.0), rr = r, off = VP_REAL(0.0), u[2], l0;
    uint32_t k, ref, m;
    vp_err_t err = VP_OK;
    vp_vec2_t q = to->pt;
    {
        /* the arc ends where the segment to `to` starts: the same tangent as its candidate */
        vp_circle_t t;
        const vp_circle_t *tc = &t;
        vp_vec2_t dummy;
        t.c = to->pt;
        t.r = VP_REAL(0.0);
        if (to->kind == PN_ARC) {
            tc = &ws->disc[to->disc];
        }
        if (to->kind == PN_ARC || to->kdst < 2u * (uint32_t)ws->n_disc + VP_PATH_TARGETS) {
            (void)tangent(&ci, o, tc, to->orient, &q, &dummy);
        }
    }
    u[0] = p0.x - ci.c.x;
    u[1] = p0.y - ci.c.y;
    l0 = VP_SQRT(u[0] * u[0] + u[1] * u[1]);
    if (!(sweep * r > ws->tol) || !(l0 > VP_REAL(0.0))) {
        return emit(pts, cap, n, q, len); /* a chord of at most tol along the circle: within tol^2 / (8 r) */
    }
    u[0] /= l0;
    u[1] /= l0;
    /* the largest step t: r / cos(t / 2) = r + max_dev, i.e. 2 sin^2(t / 4) = max_dev / (r + max_dev);
     * 4 sin(t / 4) is less than t: a step a little shorter */
    h = VP_REAL(4.0) * VP_SQRT(max_dev / (VP_REAL(2.0) * (r + max_dev)));
    k = h > VP_REAL(0.0) && sweep / h < (vp_real)VP_PATH_ARC_STEPS ? (uint32_t)(sweep / h) + 1u : VP_PATH_ARC_STEPS;
    for (ref = 0; ref <= VP_PATH_REFINE; ++ref) {
        /* emitted while checked; taken back when a step cuts a neighbour or leaves the rectangle (the last
         * try, at the most steps, is kept whatever it cuts, as before) */
        vp_vec2_t prev = p0;
        vp_idx_t n0 = *n;
        vp_real len0 = *len;
        bool ok = true;
        th = sweep / (vp_real)k;
        h = VP_SIN(VP_REAL(0.25) * th);
        /* rr - l0 = (r - l0) + r (1 / cos(th / 2) - 1) + tol, the middle term without cancellation:
         * 2 r h^2 / (1 - 2 h^2), h = sin(th / 4) */
        h = VP_REAL(2.0) * h * h;
        off = (r - l0) + r * h / (VP_REAL(1.0) - h) + ws->tol;
        rr = l0 + off;
        for (m = 0; m <= k && err == VP_OK; ++m) {
            vp_vec2_t v = m < k ? arc_vertex(p0, u, o, off, rr, ((vp_real)m + VP_REAL(0.5)) * th) : q;
            vp_idx_t j;
            ok = ok && in_box(ws, v);
            for (j = 0; j < ws->n_disc && ok; ++j) {
                const vp_circle_t *cj = &ws->disc[j];
                if (j != i && VP_FABS(cj->c.x - ci.c.x) <= cj->r + rr && VP_FABS(cj->c.y - ci.c.y) <= cj->r + rr) {
                    ok = disc_rule(cj, prev, v, ws->tol, false, false);
                }
            }
            prev = v;
            err = emit(pts, cap, n, v, len);
        }
        if (ok || err != VP_OK || 2u * k > VP_PATH_ARC_STEPS) {
            break;
        }
        *n = n0;
        *len = len0;
        k *= 2u;
    }
    return err;
}

/* ---- public ------------------------------------------------------------------------------------------ */

void vp_path_init(vp_path_ws_t *ws)
{
    uint32_t i;
    VP_ASSERT(ws != NULL);
    ws->n_node = 0;
    i = 64u;
    hash_resize(ws, i < (uint32_t)VP_PATH_HASH ? i : (uint32_t)VP_PATH_HASH);
    ws->n_disc = 0;
    ws->n_heap = 0;
    ws->expanded = 0;
    ws->away = NULL;
    ws->seg_ok = NULL;
    ws->mctx = NULL;
}

void vp_path_reset(vp_path_ws_t *ws, vp_vec2_t lo, vp_vec2_t hi)
{
    vp_real m;
    VP_ASSERT(ws != NULL);
    ws->n_disc = 0;
    ws->away = NULL;
    ws->seg_ok = NULL;
    ws->mctx = NULL;
    ws->lo = lo;
    ws->hi = hi;
    m = VP_FABS(lo.x);
    if (VP_FABS(lo.y) > m) m = VP_FABS(lo.y);
    if (VP_FABS(hi.x) > m) m = VP_FABS(hi.x);
    if (VP_FABS(hi.y) > m) m = VP_FABS(hi.y);
    ws->tol = VP_PATH_EPS * (m + VP_REAL(1.0));
    ws->atol = VP_PATH_AEPS;
}

vp_err_t vp_path_add_disc(vp_path_ws_t *ws, vp_circle_t c)
{
    VP_ASSERT(ws != NULL);
    if (!(c.r >= VP_REAL(0.0)) || !VP_ISFINITE(c.c.x) || !VP_ISFINITE(c.c.y) || !VP_ISFINITE(c.r)) {
        return VP_ERR_INVALID;
    }
    if (ws->n_disc >= VP_PATH_MAX_DISCS) {
        return VP_ERR_CAPACITY;
    }
    ws->disc[ws->n_disc] = c;
    ws->tag[ws->n_disc] = VP_NONE;
    ws->n_disc++;
    return VP_OK;
}

vp_err_t vp_path_add_disc_tag(vp_path_ws_t *ws, vp_circle_t c, vp_idx_t tag)
{
    vp_err_t err = vp_path_add_disc(ws, c);
    if (err == VP_OK) {
        ws->tag[ws->n_disc - 1u] = tag;
    }
    return err;
}

void vp_path_set_margin(vp_path_ws_t *ws, vp_path_away_fn away, vp_path_seg_fn seg_ok, const void *ctx)
{
    VP_ASSERT(ws != NULL && (away == NULL) == (seg_ok == NULL));
    ws->away = away;
    ws->seg_ok = seg_ok;
    ws->mctx = ctx;
}

/* The search from ws->start to ws->goal (the targets and exits set): the goal's node in *goal_node, or
 * VP_ERR_NO_PATH. Kept out of vp_path_shortest's frame: the search's locals are not on the stack while
 * trace emits an arc (emit_arc > sinf: libm's argument reduction is deep on Cortex-M0+). */
static VP_NOINLINE vp_err_t search(vp_path_ws_t *ws, vp_idx_t *goal_node)
{
    vp_cand_t c;
    vp_idx_t y = VP_NONE;
    vp_err_t err;
    uint64_t guard = 0, limit;
    /* the start node (new_node takes arr, dep, the key, disc, orient, dep_o and kind) */
    c.arr = ws->start;
    c.dep = VP_REAL(0.0);
    c.ksrc = UINT32_MAX;
    c.kdst = UINT32_MAX;
    c.disc = VP_NONE;
    c.orient = 0;
    c.dep_o = 0;
    c.kind = PN_START;
    err = new_node(ws, &c, VP_NONE, VP_REAL(0.0), &y);
    if (err == VP_OK && next_cand(ws, y)) {
        heap_push(ws, y);
    }
    limit = (uint64_t)VP_MAX_PATH_NODES * (8u * (uint64_t)ws->n_disc + 8u * VP_PATH_TARGETS + VP_PATH_MARGIN);
    while (err == VP_OK && ws->n_heap > 0u && guard++ < limit) {
        vp_idx_t x = ws->heap[0];
        vp_real g;
        if (!cand(ws, x, ws->node[x].cid, &c)) {
            return VP_ERR_INTERNAL;
        }
        g = ws->node[x].g + c.cost;
        if (next_cand(ws, x)) {
            heap_down(ws, 0);
        } else {
            heap_remove_top(ws);
        }
        if (lookup(ws, c.ksrc, c.kdst) != VP_NONE) {
            continue; /* taken since x's cursor moved there */
        }
        if (c.seg && !seg_free(ws, c.from, c.arr)) {
            ws->refuted++; /* blocked (the same segment may come up again from another node on the disc) */
            continue;
        }
        err = new_node(ws, &c, x, g, &y);
        if (err != VP_OK) {
            break;
        }
        ws->expanded++;
        if (c.kind == PN_GOAL) {
            *goal_node = y;
            return VP_OK;
        }
        if (next_cand(ws, y)) {
            heap_push(ws, y);
        }
    }
    return err == VP_OK ? VP_ERR_NO_PATH : err;
}

/* The path from the start to the goal's node as polyline vertices into pts (arcs as emit_arc makes them),
 * the parent links reversed on the way. */
static vp_err_t trace(vp_path_ws_t *ws, vp_idx_t goal_node, vp_real max_dev, vp_vec2_t *pts,
                                  vp_idx_t cap, vp_idx_t *n, vp_real *len_poly)
{
    /* reverse the parent links: then parent is the next node towards the goal */
    vp_idx_t prev = VP_NONE, cur = goal_node, nxt;
    uint32_t steps = 0;
    vp_err_t err;
    while (cur != VP_NONE && steps++ < VP_MAX_PATH_NODES) {
        nxt = ws->node[cur].parent;
        ws->node[cur].parent = prev;
        prev = cur;
        cur = nxt;
    }
    cur = prev; /* the start */
    err = emit(pts, cap, n, ws->start, len_poly);
    steps = 0;
    while (err == VP_OK && cur != VP_NONE && ws->node[cur].parent != VP_NONE && steps++ < VP_MAX_PATH_NODES) {
        const vp_pnode_t *from = &ws->node[cur];
        const vp_pnode_t *to = &ws->node[from->parent];
        if (to->dep_o != 0 && from->disc != VP_NONE) {
            err = emit_arc(ws, cur, max_dev, pts, cap, n, len_poly);
        }
        if (err == VP_OK) {
            err = emit(pts, cap, n, to->pt, len_poly); /* the goal node's point is the goal (tgt[0]) */
        }
        cur = from->parent;
    }
    return err;
}

vp_err_t vp_path_shortest(vp_path_ws_t *ws, vp_vec2_t start, vp_vec2_t goal, vp_real max_dev, vp_vec2_t *pts,
                          vp_idx_t cap, vp_idx_t *n, vp_real *len, vp_real *len_poly)
{
    vp_idx_t i, goal_node = VP_NONE;
    vp_err_t err;
    VP_ASSERT(ws != NULL && pts != NULL && n != NULL && len != NULL && len_poly != NULL);
    *n = 0;
    *len = VP_REAL(0.0);
    *len_poly = VP_REAL(0.0);
    if (!(max_dev > VP_REAL(0.0))) {
        return VP_ERR_INVALID;
    }
    ws->start = start;
    ws->goal = goal;
    ws->n_node = 0;
    ws->n_heap = 0;
    ws->expanded = 0;
    ws->refuted = 0;
    if (start.x == goal.x && start.y == goal.y) {
        if (cap < 2u) {
            return VP_ERR_CAPACITY;
        }
        pts[0] = start;
        pts[1] = goal;
        *n = 2;
        return VP_OK;
    }
    ws->tgt[0] = goal;
    ws->tgt_disc[0] = VP_NONE;
    ws->n_tgt = (uint8_t)(1u + margin_points(ws, goal, &ws->tgt[1], &ws->tgt_disc[1]));
    ws->n_ex = margin_points(ws, start, ws->ex, ws->ex_disc);
    err = search(ws, &goal_node);
    if (err == VP_OK) {
        *len = ws->node[goal_node].g;
        err = trace(ws, goal_node, max_dev, pts, cap, n, len_poly);
    }
    /* leave the hash table empty for the next search */
    for (i = 0; i < ws->n_node; ++i) {
        ws->hash[hash_of(ws, ws->node[i].ksrc, ws->node[i].kdst)] = VP_NONE;
    }
    if (err != VP_OK) {
        *n = 0;
    }
    return err;
}
