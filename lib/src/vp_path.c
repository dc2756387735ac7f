/*
 * vp_path.c — the exact shortest path among discs in a rectangle: lazy A* over the tangent graph.
 *
 * The model. The free space is the rectangle [lo, hi] minus the open discs. A shortest path in it is
 * "taut": it consists of straight segments that are tangent to the discs where they meet them (or end at
 * start / goal) and of arcs along disc boundaries, entered and left tangentially in one turning sense.
 * The rectangle is convex, so its boundary is never a bend point; circle/circle and circle/wall crossings
 * are not either (a taut path does not bend there). Arcs whose interior would touch another disc (deeper
 * than tol: arc_block) or leave the rectangle are not used (at a point where two discs touch no polyline
 * can stay outside both).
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
 * Start and goal inside one disc (no segment may start and end inside it): the path must leave the disc
 * and come back, and the shortest way to do so bends once on its circle, start -> x -> goal, at the
 * point x where both segments are allowed and |start - x| + |x - goal| is least (a reflection point,
 * or the end of the allowed part: "bounce", below); that point is one more exit point.
 * What is optimal, then: the search is exact over its graph, and the graph holds every taut path whose
 * part inside the start's (goal's) discs is one straight segment that goes straight to a tangent point
 * or the other end or bends only where a cone edge or such a tangent leaves the discs, and the bounce. With the disc as its own shape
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
 * edges in increasing order of f = g + cost + h(end) (next_cand moves it), and the heap holds each
 * node's next candidate. So the heap top is always the open edge of least f — exactly the edge order of
 * A* run on the whole graph. The arc part of an edge is checked when the candidate is scanned (against
 * how far the free arc reaches from the node's point in either sense: O(1) per candidate after a set-up
 * per node over the discs that meet its circle). An edge whose segment is not free refutes its key for
 * good (the segment is the same for every edge with that key, so none of them is valid): next_cand
 * checks the segments of the first candidates it finds and passes the blocked ones (the heap then pops
 * the others in the order it would have popped them all), the one it leaves unchecked is checked when
 * popped; a popped edge with a free segment makes its end a node with g = the popped f - h: with a
 * consistent h the first edge popped into a state carries that state's least g, so it is never reopened.
 * (Refuted keys are not stored: the same segment may be checked again from another node on its disc.)
 *
 * Locality. The discs are sorted by the cell of a grid over the rectangle (about one disc per cell;
 * discs larger than a cell are kept apart and seen by every check). A segment check looks at the cells
 * within the largest radius of the segment (a disc can refuse a segment only when its centre lies within
 * its radius of it), the free arcs of a node at the cells its circle's neighbours can be in, the margin
 * points at the cells around the start's (goal's) discs. The candidates of a node at p: every
 * candidate ends at a point q with f - g >= |p - q| + |q - goal|, and those after the cursor also have
 * f - g >= S0 = max(cf - g, |p - goal|); next_cand scans the cells that may hold a disc meeting the
 * ellipse |p - q| + |q - goal| <= S (scan_level: per row of cells the ellipse's x-extent, grown by the
 * largest radius), S = S0 + the cell side times 4^k / 16, k = 0, 1, ..., until the least candidate found
 * has f - g <= S (then nothing outside can come before it) — the discs of a thin ellipse about the
 * segment from p to the goal, not every disc. Within it a disc is passed by lower bounds of its
 * candidates' f (scan_disc: the distances, the ellipse's own bound beside the segment, the wedge of an
 * arc node's free arc), a candidate with an arc by its chord before the arc's atan2 (cand_lb), and one
 * whose tangent point lies inside another disc is passed as refuted (cand_covered). The result is the
 * same as a scan of all discs (the unit-test builds check every scan, segment check and free arc against
 * it, and that no disc or candidate passed by a bound or the wedge had a candidate below it:
 * VP_PATH_CHECK_SCAN), so the argument below is unchanged.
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
 * Cost: O(discs + cells) to sort the discs by cell (a counting sort); per reached node a free-arc set-up over the discs
 * near its circle and, per cursor move, a scan of the discs in the ellipse of its next candidates; per
 * checked segment the discs near it (all of them for the discs larger than a cell). Memory:
 * vp_path_ws_t; no heap, no recursion; stack well below 1 KiB.
 */
#include "voroplan/vp_path.h"

#include <string.h>

#ifdef VP_PATH_CHECK_SCAN
/* The configuration that asks for the checks says what a mismatch does (tests/unit/vp_test_config.h:
 * the test support's handler, which fails the test); the library itself neither stops nor prints. */
#ifndef VP_PATH_CHECK_FAIL
#define VP_PATH_CHECK_FAIL() VP_ASSERT(0)
#endif
#endif

/* ---- declarations ------------------------------------------------------------------------------ */

#define VP_PI VP_REAL(3.14159265358979323846)
#define VP_TWO_PI VP_REAL(6.28318530717958647692)

#ifdef VP_REAL_FLOAT
#define VP_PATH_EPS VP_REAL(4e-6)
#define VP_PATH_AEPS VP_REAL(2e-5)
#define VP_PATH_SQRT_EPS VP_REAL(4e-4) /* above the root of float's epsilon */
#else
#define VP_PATH_EPS VP_REAL(1e-11)
#define VP_PATH_AEPS VP_REAL(1e-9)
#define VP_PATH_SQRT_EPS VP_REAL(2e-8) /* above the root of double's epsilon */
#endif

/* Halvings of the polyline step around an arc before giving up on a neighbour's clearance. */
#define VP_PATH_REFINE 12u
/* Most polyline steps around one arc. */
#define VP_PATH_ARC_STEPS 4096u

enum { PN_START = 0, PN_ARC = 1, PN_EXIT = 2, PN_ENTRY = 3, PN_GOAL = 4 };

/* One candidate edge out of a node (vp_path.h). */
typedef vp_path_cand_t vp_cand_t;

/* The discs whose centres may lie in a box of cells (columns i0..i1 of rows j..j1), then the large
 * discs: gq_start, then gq_next until VP_NONE. */
typedef vp_path_gq_t vp_gq_t;

static vp_real dist(vp_vec2_t a, vp_vec2_t b);
static vp_real arc_sweep(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, vp_vec2_t q, int o);
static bool tangent(const vp_circle_t *a, int oa, const vp_circle_t *b, int ob, vp_vec2_t *ta, vp_vec2_t *tb);
static bool disc_rule(const vp_circle_t *c, vp_vec2_t a, vp_vec2_t b, vp_real tol, bool a_may, bool b_may);
static bool seg_free(vp_path_ws_t *ws, vp_vec2_t a, vp_vec2_t b);
static VP_NOINLINE void grid_build(vp_path_ws_t *ws);
static void gq_start(const vp_path_ws_t *ws, vp_gq_t *q, vp_real x0, vp_real y0, vp_real x1, vp_real y1);
static vp_idx_t gq_next(const vp_path_ws_t *ws, vp_gq_t *q);
static uint32_t grid_ix(vp_real v, vp_real o, vp_real inv, uint32_t n);
static bool in_box(const vp_path_ws_t *ws, vp_vec2_t p);
static vp_real arc_tol(const vp_path_ws_t *ws, vp_idx_t i);
static void arc_limits(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, vp_real *lim);
static uint32_t hash_of(const vp_path_ws_t *ws, uint32_t ksrc, uint32_t kdst);
static void hash_resize(vp_path_ws_t *ws, uint32_t n);
static vp_idx_t lookup(const vp_path_ws_t *ws, uint32_t ksrc, uint32_t kdst);
static vp_err_t new_node(vp_path_ws_t *ws, const vp_cand_t *c, vp_idx_t parent, vp_real g, vp_idx_t *out);
static bool cand_lb(const vp_path_ws_t *ws, vp_idx_t x, uint32_t id, vp_cand_t *c, vp_real lbmax);
static bool cand(const vp_path_ws_t *ws, vp_idx_t x, uint32_t id, vp_cand_t *c);
static bool key_before(vp_real fa, vp_vec2_t pa, uint32_t ia, vp_real fb, vp_vec2_t pb, uint32_t ib);
static bool next_cand(vp_path_ws_t *ws, vp_idx_t x);
static bool heap_less(const vp_path_ws_t *ws, vp_idx_t a, vp_idx_t b);
static void heap_up(vp_path_ws_t *ws, vp_idx_t k);
static void heap_down(vp_path_ws_t *ws, vp_idx_t k);
static void heap_push(vp_path_ws_t *ws, vp_idx_t x);
static void heap_remove_top(vp_path_ws_t *ws);
static uint8_t away_dirs(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t q, vp_vec2_t *u);
static uint8_t margin_points(vp_path_ws_t *ws, vp_vec2_t q, vp_vec2_t *pt, vp_idx_t *pd);
static VP_NOINLINE uint8_t bounce(vp_path_ws_t *ws, vp_vec2_t *pt, vp_idx_t *pd);
static vp_err_t emit(vp_vec2_t *pts, vp_idx_t cap, vp_idx_t *n, vp_vec2_t p, vp_real *len);
static VP_NOINLINE vp_err_t emit_arc(const vp_path_ws_t *ws, vp_idx_t x, vp_real max_dev, vp_vec2_t *pts,
                                     vp_idx_t cap, vp_idx_t *n, vp_real *len);

/* ---- geometry ---------------------------------------------------------------------------------- */

/* sin and cos of x for |x| <= 64 (the path's angles: sweeps and steps of at most a turn, a bounce
 * point's angle), without libm's: its argument reduction for huge arguments (newlib's
 * __kernel_rem_pio2f) takes 552 B of stack on the Cortex-M0+, more than the rest of the plan's deepest
 * call. x = n pi/2 + t, |t| <= pi/4 (Cody and Waite: pi/2 as a short hi, so n hi is exact for |n| <
 * 128, and the rest lo), then the Taylor series of sin and cos of t to below the rounding of vp_real.
 * Leaf function, bounded (no loop). */
#ifdef VP_REAL_FLOAT
#define VP_PIO2_HI VP_REAL(0x1.921fp+0)
#define VP_PIO2_LO VP_REAL(0x1.6a8886p-17)
#else
#define VP_PIO2_HI VP_REAL(0x1.921fb544p+0)
#define VP_PIO2_LO VP_REAL(0x1.0b4611a626331p-34)
#endif
static VP_NOINLINE void sin_cos(vp_real x, vp_real *sn, vp_real *cs)
{
    vp_real q = x * (VP_REAL(2.0) / VP_PI), t, t2, s, c;
    int32_t n;
    q = q < VP_REAL(0.0) ? q - VP_REAL(0.5) : q + VP_REAL(0.5);
    q = q < VP_REAL(-100.0) ? VP_REAL(-100.0) : (q > VP_REAL(100.0) ? VP_REAL(100.0) : q);
    n = (int32_t)q; /* rounded to nearest (truncation of q +- 1/2); NaN: the clamp keeps it NaN, n any */
    t = (x - (vp_real)n * VP_PIO2_HI) - (vp_real)n * VP_PIO2_LO;
    t2 = t * t;
#ifdef VP_REAL_FLOAT
    s = t * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(6.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(20.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(42.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(72.0))))));
    c = (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(2.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(12.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(30.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(56.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(90.0)))))));
#else
    s = t * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(6.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(20.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(42.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(72.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(110.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(156.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(210.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(272.0))))))))));
    c = (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(2.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(12.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(30.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(56.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(90.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(132.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(182.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(240.0)) * (VP_REAL(1.0) - t2 * (VP_REAL(1.0) / VP_REAL(306.0)))))))))));
#endif
    switch (n & 3) {
    case 0:
        *sn = s;
        *cs = c;
        break;
    case 1:
        *sn = c;
        *cs = -s;
        break;
    case 2:
        *sn = -s;
        *cs = -c;
        break;
    default:
        *sn = -c;
        *cs = s;
        break;
    }
}

static vp_real sin_small(vp_real x)
{
    vp_real s, c;
    sin_cos(x, &s, &c);
    return s;
}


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

/* The segment in ws->mr (seg_free) from inside disc i (a margin) in the cone the caller's rule gives at
 * its end inside (from_a: a, else b; edges within tol), as the exit and entry rays are. Out of
 * seg_disc's and margin_rule's frames, and its arguments in the workspace: its directions are not on
 * the stack while the caller's segment rule runs, nor much of anything while its own runs (the
 * deepest calls of a plan). */
static VP_NOINLINE bool in_cone(vp_path_ws_t *ws, vp_idx_t i, bool from_a)
{
    /* the directions in the workspace (cone_u), the segment's vector computed after the call: nothing
     * of this frame is live while the caller's rule runs but ws, i and from_a */
    uint8_t nu = ws->away(ws->mctx, ws->tag[i], from_a ? ws->mr.a : ws->mr.b, ws->cone_u, (uint8_t)VP_PATH_AWAY), k;
    const vp_vec2_t q = from_a ? ws->mr.a : ws->mr.b, o = from_a ? ws->mr.b : ws->mr.a;
    vp_real vx = o.x - q.x, vy = o.y - q.y, vl = VP_SQRT(vx * vx + vy * vy);
    nu = nu > VP_PATH_AWAY ? (uint8_t)VP_PATH_AWAY : nu;
    for (k = 0; k < nu; ++k) {
        if (vx * ws->cone_u[k].x + vy * ws->cone_u[k].y < -ws->tol * vl) {
            return false;
        }
    }
    return true;
}

/* Segment check of disc i (the rule below for a -> b; bb the segment's bounding box). An end inside
 * (the start or the goal) with the caller's rule installed: the other end must lie outside (the model:
 * no bend point in a disc), and the cone and the caller's rule decide, which seg_free asks after the
 * geometric checks (margin_rule, *rule set here): not below this frame and the grid walk's, the deepest
 * calls of a plan (the caller's rule measures distances to true shapes). */
static bool seg_disc(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t a, vp_vec2_t b, bool a_may, bool b_may,
                     const vp_real *bb, bool *rule)
{
    const vp_circle_t *c = &ws->disc[i];
    bool a_in, b_in;
    if (c->c.x + c->r < bb[0] || c->c.x - c->r > bb[1] || c->c.y + c->r < bb[2] || c->c.y - c->r > bb[3]) {
        return true; /* bounding boxes apart */
    }
    a_in = dist(a, c->c) < c->r - ws->tol;
    b_in = dist(b, c->c) < c->r - ws->tol;
    if (ws->seg_ok != NULL && ((a_may && a_in) || (b_may && b_in))) {
        *rule = true;
        return !(a_in && b_in);
    }
    return disc_rule(c, a, b, ws->tol, a_may, b_may);
}

/* The caller's rule for disc i and the segment in ws->mr, which has an end inside it (seg_disc): in the
 * cone at the end inside (from_a: a, the start's when both may be), then the caller's segment rule. */
static bool margin_disc(vp_path_ws_t *ws, vp_idx_t i, bool from_a)
{
    return in_cone(ws, i, from_a) && ws->seg_ok(ws->mctx, ws->tag[i], ws->mr.a, ws->mr.b);
}

/* The discs that hold an end of a -> b that may lie inside one (a_may: the start, b_may: the goal), for
 * margin_rule (ws->mr, vp_path_mr_t): those whose centres lie within grmax of that end, then the large
 * ones (gq), each once (the goal's pass skips the start's). st: 0 / 2 the start's / goal's pass to
 * begin, 1 / 3 under way, 4 done. */
typedef vp_path_mr_t vp_mr_t;

/* The next such disc (m->from_a: it holds a), VP_NONE at the end. Out of margin_rule's frame: the grid
 * walk's state is not on the stack while the caller's rule runs. */
static VP_NOINLINE vp_idx_t mr_next(const vp_path_ws_t *ws, vp_mr_t *m)
{
    const vp_real R = ws->grmax;
    uint32_t guard = 0;
    while (m->st < 4u && guard++ < 4u) {
        const bool pb = m->st >= 2u;
        vp_idx_t i;
        if ((m->st & 1u) == 0u) {
            vp_vec2_t q = pb ? m->b : m->a;
            if (!(pb ? m->b_may : m->a_may)) {
                m->st = (uint8_t)(m->st + 2u);
                continue;
            }
            gq_start(ws, &m->q, q.x - R, q.y - R, q.x + R, q.y + R);
            m->st++;
        }
        while ((i = gq_next(ws, &m->q)) != VP_NONE) {
            const vp_circle_t *c = &ws->disc[i];
            bool a_in = m->a_may && dist(m->a, c->c) < c->r - ws->tol;
            if (pb ? (!a_in && dist(m->b, c->c) < c->r - ws->tol) : a_in) {
                m->from_a = a_in;
                return i;
            }
        }
        m->st++;
    }
    return VP_NONE;
}

/* The caller's rule for every disc that holds an end of a -> b that may lie inside one (seg_disc): in
 * the cone at the end inside (the start's when both may be), then the caller's segment rule, for the
 * segment seg_free put in ws->mr. Called by seg_free once the geometric checks passed. */
static VP_NOINLINE bool margin_rule(vp_path_ws_t *ws)
{
    const vp_mr_t *m = &ws->mr; /* in the workspace (seg_free sets a, b, a_may, b_may): the frame below
                                 * the caller's rule stays small */
    vp_idx_t i;
    ws->mr.st = 0;
    while ((i = mr_next(ws, &ws->mr)) != VP_NONE) {
        if (!margin_disc(ws, i, m->from_a)) {
            return false;
        }
    }
    return true;
}

/* Segment check: endpoints in the rectangle (convex: then all of it), every disc's rule. Only a disc
 * whose centre lies within its radius of the segment can refuse it (an end inside, or the segment
 * through its interior): per row of cells, the cells within grmax of the segment's part in the row's
 * band (grown by grmax), then the large discs. O(discs near the segment). */
static VP_NOINLINE bool seg_free_grid(const vp_path_ws_t *ws, bool *rule)
{
    const vp_vec2_t a = ws->mr.a, b = ws->mr.b;
    bool a_may = a.x == ws->start.x && a.y == ws->start.y, b_may = b.x == ws->goal.x && b.y == ws->goal.y;
    vp_real bb[4], R = ws->grmax, dx = b.x - a.x, dy = b.y - a.y;
    uint32_t j, j0, j1, k;
    bb[0] = a.x < b.x ? a.x : b.x;
    bb[1] = a.x < b.x ? b.x : a.x;
    bb[2] = a.y < b.y ? a.y : b.y;
    bb[3] = a.y < b.y ? b.y : a.y;
    if (!in_box(ws, a) || !in_box(ws, b)) {
        return false;
    }
    j0 = grid_ix(bb[2] - R, ws->gorg.y, ws->ginv, ws->gny);
    j1 = grid_ix(bb[3] + R, ws->gorg.y, ws->ginv, ws->gny);
    for (j = j0; j <= j1; ++j) {
        vp_real ylo = j == 0u ? -VP_REAL_INF : ws->gorg.y + (vp_real)j * ws->gs - R;
        vp_real yhi = j + 1u == ws->gny ? VP_REAL_INF : ws->gorg.y + (vp_real)(j + 1u) * ws->gs + R;
        vp_real xa = bb[0], xb = bb[1];
        uint32_t i0, i1;
        if (dy != VP_REAL(0.0)) {
            /* the part of the segment in the band */
            vp_real t0 = (ylo - a.y) / dy, t1 = (yhi - a.y) / dy, t;
            if (t0 > t1) {
                t = t0;
                t0 = t1;
                t1 = t;
            }
            t0 = t0 > VP_REAL(0.0) ? t0 : VP_REAL(0.0);
            t1 = t1 < VP_REAL(1.0) ? t1 : VP_REAL(1.0);
            if (t0 > t1) {
                continue;
            }
            xa = a.x + t0 * dx;
            xb = a.x + t1 * dx;
            if (xa > xb) {
                t = xa;
                xa = xb;
                xb = t;
            }
        }
        i0 = grid_ix(xa - R, ws->gorg.x, ws->ginv, ws->gnx);
        i1 = grid_ix(xb + R, ws->gorg.x, ws->ginv, ws->gnx);
        for (k = ws->cell[j * ws->gnx + i0]; k < ws->cell[j * ws->gnx + i1 + 1u]; ++k) {
            if (!seg_disc(ws, (vp_idx_t)k, a, b, a_may, b_may, bb, rule)) {
                return false;
            }
        }
    }
    for (k = ws->cell[ws->gnx * ws->gny]; k < ws->n_disc; ++k) {
        if (!seg_disc(ws, (vp_idx_t)k, a, b, a_may, b_may, bb, rule)) {
            return false;
        }
    }
    return true;
}

static bool seg_free(vp_path_ws_t *ws, vp_vec2_t a, vp_vec2_t b)
{
    bool rule = false, ok;
    ws->mr.a = a; /* the segment in the workspace: seg_free_grid and margin_rule read it from there */
    ws->mr.b = b;
    ok = seg_free_grid(ws, &rule);
    if (ok && rule) {
        ws->mr.a_may = a.x == ws->start.x && a.y == ws->start.y;
        ws->mr.b_may = b.x == ws->goal.x && b.y == ws->goal.y;
        ok = margin_rule(ws);
    }
#ifdef VP_PATH_CHECK_SCAN
    {
        /* every disc, as before the grid: the same answer */
        bool a_may = a.x == ws->start.x && a.y == ws->start.y, b_may = b.x == ws->goal.x && b.y == ws->goal.y, all;
        vp_real bb[4];
        uint32_t k;
        bb[0] = a.x < b.x ? a.x : b.x;
        bb[1] = a.x < b.x ? b.x : a.x;
        bb[2] = a.y < b.y ? a.y : b.y;
        bb[3] = a.y < b.y ? b.y : a.y;
        all = in_box(ws, a) && in_box(ws, b);
        for (k = 0; k < ws->n_disc && all; ++k) {
            bool r = false;
            all = seg_disc(ws, (vp_idx_t)k, a, b, a_may, b_may, bb, &r);
            if (all && r) {
                all = margin_disc(ws, (vp_idx_t)k, a_may && dist(a, ws->disc[k].c) < ws->disc[k].r - ws->tol);
            }
        }
        if (all != ok) {
            VP_PATH_CHECK_FAIL();
        }
    }
#endif
    return ok;
}

/* ---- the grid ------------------------------------------------------------------------------------ */

/* The column (row) of coordinate v: cells of side 1 / inv from o, the outer ones reaching to infinity. */
static uint32_t grid_ix(vp_real v, vp_real o, vp_real inv, uint32_t n)
{
    vp_real t = (v - o) * inv;
    if (!(t >= VP_REAL(1.0))) {
        return 0; /* also NaN */
    }
    return t < (vp_real)n ? (uint32_t)t : n - 1u;
}

/* The sort key of disc i: its cell, gnx * gny for a disc larger than a cell. */
static uint32_t grid_key(const vp_path_ws_t *ws, uint32_t i)
{
    const vp_circle_t *c = &ws->disc[i];
    if (!(c->r <= ws->gs)) {
        return ws->gnx * ws->gny;
    }
    return grid_ix(c->c.y, ws->gorg.y, ws->ginv, ws->gny) * ws->gnx + grid_ix(c->c.x, ws->gorg.x, ws->ginv, ws->gnx);
}

/* The order of the discs within a cell: by x, y, r, tag (geometry first: the same order for the same
 * circles whatever order they were added in). */
static bool disc_before(const vp_path_ws_t *ws, uint32_t a, uint32_t b)
{
    const vp_circle_t *ca = &ws->disc[a], *cb = &ws->disc[b];
    if (ca->c.x != cb->c.x) {
        return ca->c.x < cb->c.x;
    }
    if (ca->c.y != cb->c.y) {
        return ca->c.y < cb->c.y;
    }
    return ca->r != cb->r ? ca->r < cb->r : ws->tag[a] < ws->tag[b];
}

/* The sort's scratch: one cell key per disc, in the node table's memory (no node exists while the grid
 * is built: vp_path_shortest empties the table after every search), read and written as bytes (memcpy:
 * no other type's lvalue touches the nodes' storage). */
VP_STATIC_ASSERT(sizeof(((vp_path_ws_t *)0)->node) >= VP_PATH_MAX_DISCS * sizeof(vp_idx_t), path_sort_scratch);
VP_STATIC_ASSERT(VP_MAX_PATH_GRID < VP_NONE, path_grid_keys_fit);

static vp_idx_t key_get(const vp_path_ws_t *ws, uint32_t i)
{
    vp_idx_t v;
    memcpy(&v, (const unsigned char *)ws->node + (size_t)i * sizeof v, sizeof v);
    return v;
}

static void key_set(vp_path_ws_t *ws, uint32_t i, vp_idx_t v)
{
    memcpy((unsigned char *)ws->node + (size_t)i * sizeof v, &v, sizeof v);
}

static void disc_swap(vp_path_ws_t *ws, uint32_t a, uint32_t b)
{
    vp_circle_t c = ws->disc[a];
    vp_idx_t t = ws->tag[a];
    ws->disc[a] = ws->disc[b];
    ws->tag[a] = ws->tag[b];
    ws->disc[b] = c;
    ws->tag[b] = t;
}

/* Heap sort's sift-down of k in [0, n) of the discs from o on. */
static void disc_sift(vp_path_ws_t *ws, uint32_t o, uint32_t k, uint32_t n)
{
    uint32_t guard = 0;
    while (guard++ < 64u) {
        uint32_t l = 2u * k + 1u, m = k;
        if (l < n && disc_before(ws, o + m, o + l)) {
            m = l;
        }
        if (l + 1u < n && disc_before(ws, o + m, o + l + 1u)) {
            m = l + 1u;
        }
        if (m == k) {
            break;
        }
        disc_swap(ws, o + k, o + m);
        k = m;
    }
}

/* The grid of the discs: cells of side gs over the rectangle, about one disc per cell (at most
 * VP_MAX_PATH_GRID), gs grown while more than an eighth of the discs are larger than a cell (those are
 * scanned by every check); disc[] and tag[] sorted by cell, then by disc_before within a cell, and cell[]
 * set: a counting sort (each disc's key computed once, counted, then every disc swapped straight to the
 * next free place of its cell: a placed disc's key is VP_NONE), then an insertion sort of each cell
 * (mostly 0-3 discs), a heap sort of more than 8 (the large ones' may hold an eighth of them). O(discs + cells + the large discs' log); the
 * heap sort of all discs by (cell, x, y, r, tag) it replaces, the same order, took 0.9 ms of a 1.4 ms
 * plan at 5,064 discs. */
static VP_NOINLINE void grid_build(vp_path_ws_t *ws)
{
    const uint32_t n = ws->n_disc;
    vp_real w = ws->hi.x - ws->lo.x, h = ws->hi.y - ws->lo.y, s, rm = VP_REAL(0.0);
    uint32_t cells = n < (uint32_t)VP_MAX_PATH_GRID ? n : (uint32_t)VP_MAX_PATH_GRID, it, i, k, nc, sum;
    w = w > VP_REAL(0.0) ? w : VP_REAL(0.0);
    h = h > VP_REAL(0.0) ? h : VP_REAL(0.0);
    cells = cells > 0u ? cells : 1u;
    s = w * h > VP_REAL(0.0) ? VP_SQRT(w * h / (vp_real)cells) : (w > h ? w : h) / (vp_real)cells;
    if (!(s > VP_REAL(0.0)) || !VP_ISFINITE(s)) {
        s = VP_REAL(1.0);
    }
    for (it = 0; it < 64u; ++it) {
        uint32_t big = 0;
        for (i = 0; i < n; ++i) {
            big += ws->disc[i].r > s ? 1u : 0u;
        }
        if (8u * big <= n) {
            break;
        }
        s *= VP_REAL(2.0);
    }
    ws->gs = s;
    ws->ginv = VP_REAL(1.0) / s;
    ws->gorg = ws->lo;
    ws->gnx = w / s < (vp_real)cells ? (uint32_t)(w / s) + 1u : cells;
    ws->gnx = ws->gnx < cells ? ws->gnx : cells;
    ws->gny = h / s < (vp_real)(cells / ws->gnx) ? (uint32_t)(h / s) + 1u : cells / ws->gnx;
    ws->gny = ws->gny > 0u ? ws->gny : 1u;
    nc = ws->gnx * ws->gny;
    for (i = 0; i < n; ++i) {
        if (ws->disc[i].r <= s && ws->disc[i].r > rm) {
            rm = ws->disc[i].r;
        }
    }
    /* the margin: a centre rounded into a neighbouring cell, the tolerance of the checks */
    ws->grmax = rm + s * VP_REAL(0.015625) + VP_REAL(4.0) * ws->tol;
    /* counts, then the first place of each cell (cell nc: the large discs) */
    for (k = 0; k <= nc; ++k) {
        ws->cell[k] = 0;
    }
    for (i = 0; i < n; ++i) {
        vp_idx_t key = (vp_idx_t)grid_key(ws, i);
        key_set(ws, i, key);
        ws->cell[key]++;
    }
    for (k = 0, sum = 0; k <= nc; ++k) {
        uint32_t c = ws->cell[k];
        ws->cell[k] = (vp_idx_t)sum;
        sum += c;
    }
    /* every place before i holds its disc; the one at i goes to its cell's next free place (at or after
     * i: the places before are taken), the disc there comes to i, until i's own comes (at most n moves
     * in all) */
    for (i = 0; i < n; ++i) {
        uint32_t guard = 0;
        vp_idx_t key;
        while ((key = key_get(ws, i)) != VP_NONE && guard++ < n) {
            uint32_t d = ws->cell[key]++;
            if (d != i) {
                disc_swap(ws, i, d);
                key_set(ws, i, key_get(ws, d));
            }
            key_set(ws, d, VP_NONE);
        }
    }
    /* cell[k] is the end of cell k now: the starts one further on */
    for (k = nc; k > 0u; --k) {
        ws->cell[k] = ws->cell[k - 1u];
    }
    ws->cell[0] = 0;
    for (k = 0; k <= nc; ++k) {
        uint32_t o = ws->cell[k], m = (k < nc ? (uint32_t)ws->cell[k + 1u] : n) - o;
        if (m < 2u) {
            continue;
        }
        if (m <= 8u) {
            /* insertion sort: a cell's few discs */
            for (i = 1u; i < m; ++i) {
                uint32_t l;
                for (l = i; l > 0u && disc_before(ws, o + l, o + l - 1u); --l) {
                    disc_swap(ws, o + l, o + l - 1u);
                }
            }
            continue;
        }
        for (i = m / 2u; i > 0u; --i) {
            disc_sift(ws, o, i - 1u, m);
        }
        for (i = m; i > 1u; --i) {
            disc_swap(ws, o, o + i - 1u);
            disc_sift(ws, o, 0, i - 1u);
        }
    }
}

/* The discs whose centres may lie in [x0, x1] x [y0, y1] (the cells it meets), then the large ones. */
static void gq_start(const vp_path_ws_t *ws, vp_gq_t *q, vp_real x0, vp_real y0, vp_real x1, vp_real y1)
{
    q->i0 = grid_ix(x0, ws->gorg.x, ws->ginv, ws->gnx);
    q->i1 = grid_ix(x1, ws->gorg.x, ws->ginv, ws->gnx);
    q->j = grid_ix(y0, ws->gorg.y, ws->ginv, ws->gny);
    q->j1 = grid_ix(y1, ws->gorg.y, ws->ginv, ws->gny);
    q->k = 0;
    q->end = 0;
    q->big = false;
}

static vp_idx_t gq_next(const vp_path_ws_t *ws, vp_gq_t *q)
{
    uint32_t guard = 0;
    while (q->k >= q->end && !q->big && guard++ <= ws->gny) {
        if (q->j > q->j1) {
            q->big = true;
            q->k = ws->cell[ws->gnx * ws->gny];
            q->end = ws->n_disc;
        } else {
            q->k = ws->cell[q->j * ws->gnx + q->i0];
            q->end = ws->cell[q->j * ws->gnx + q->i1 + 1u];
            q->j++;
        }
    }
    return q->k < q->end ? (vp_idx_t)q->k++ : VP_NONE;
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
 * shortest-longer, regress_concentric_discs). The blocked part is where the circle lies deeper than tol
 * in the other disc (a segment may enter a disc by tol too: disc_rule): where two equal discs nearly
 * coincide, their circles cross at points that move by the radii's rounding over the centres' distance d
 * (a float ulp of 1 m over d = 0.3 mm: 4e-4 rad), more than the top of one lies inside its free arc
 * (d / 2r), and the arc to the bitangent between them was refused (fuzz G49, G50,
 * regress_near_duplicate_discs); with tol the end moves by tol / d, far more than the rounding, and
 * discs within tol of each other block none of each other's circle. Touching discs still block their
 * point of contact. O(discs near the circle): see arc_limits below. */
static bool arc_block(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, uint32_t j, vp_real *lim)
{
    const vp_circle_t ci = ws->disc[i];
    vp_real vx = p.x - ci.c.x, vy = p.y - ci.c.y, l2 = vx * vx + vy * vy, lv = VP_SQRT(l2), at = arc_tol(ws, i);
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
            return false;
        }
        psi = VP_ATAN2(cr, dt);
        /* 1 - cos(beta) = (rs^2 - e^2) / (2 m), m = lv d, rs = rj - tol (deeper than tol); at least 1
         * when all of i's circle is in that (rs >= d + lv): beta = pi, also for d = 0 (no division
         * then); below 0 (rs <= |e|: at most touching) a point, beta = 0 */
        h = cj.r > ws->tol ? cj.r - ws->tol : VP_REAL(0.0);
        h = (h - e) * (h + e);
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
            return false;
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
        return true;
    }
    for (s = 0; s < 2; ++s) {
        vp_real l = (s ? sc : VP_TWO_PI - sc) - beta + at;
        if (l < lim[s]) {
            lim[s] = l;
        }
    }
    return false;
}

/* arc_limits: the parts of the discs that meet disc i's circle (centres within |p - c| + their radius +
 * tol of its centre: the cells of that box and the large discs), then the walls; the least of their
 * limits, or at either side when p lies in one of them (arc_block). */
static void arc_limits(const vp_path_ws_t *ws, vp_idx_t i, vp_vec2_t p, vp_real *lim)
{
    const vp_circle_t ci = ws->disc[i];
    vp_real vx = p.x - ci.c.x, vy = p.y - ci.c.y, lv = VP_SQRT(vx * vx + vy * vy), e = lv + ws->grmax + ws->tol;
    uint32_t w = 0;
    vp_gq_t q;
    vp_idx_t j;
    lim[0] = VP_TWO_PI;
    lim[1] = VP_TWO_PI;
    if (!(lv > VP_REAL(0.0))) {
        return;
    }
    gq_start(ws, &q, ci.c.x - e, ci.c.y - e, ci.c.x + e, ci.c.y + e);
    while ((j = gq_next(ws, &q)) != VP_NONE) {
        if (arc_block(ws, i, p, j, lim)) {
            w = 4u; /* p in a blocked part */
            break;
        }
    }
    for (w = w < 4u ? 0u : 4u; w < 4u; ++w) {
        if (arc_block(ws, i, p, (uint32_t)ws->n_disc + w, lim)) {
            break;
        }
    }
#ifdef VP_PATH_CHECK_SCAN
    {
        /* every disc, as before the grid: the same limits */
        vp_real all[2];
        all[0] = VP_TWO_PI;
        all[1] = VP_TWO_PI;
        for (w = 0; w < (uint32_t)ws->n_disc + 4u; ++w) {
            if (arc_block(ws, i, p, w, all)) {
                break;
            }
        }
        if (all[0] != lim[0] || all[1] != lim[1]) {
            VP_PATH_CHECK_FAIL();
        }
    }
#endif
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
    nd->unchecked = 0u;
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
 * does not exist or its arc is not free; also (cand_lb, the scans) when it has an arc and a lower bound of
 * its f, the arc's chord for the arc, is above lbmax: then the arc's sweep (an atan2) is not needed. */
static bool cand_lb(const vp_path_ws_t *ws, vp_idx_t x, uint32_t id, vp_cand_t *c, vp_real lbmax)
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
        vp_real sl = c->seg ? dist(c->from, c->arr) : VP_REAL(0.0), sw;
        if (lbmax < VP_REAL_INF && nd->g + (dist(nd->pt, c->from) + sl) + dist(c->arr, ws->goal) > lbmax) {
            /* f = g + (sweep r + sl) + h, term by term at least this (an arc is no shorter than its
             * chord), up to rounding far below the margin scan_disc gives lbmax */
#ifdef VP_PATH_CHECK_SCAN
            vp_cand_t t;
            if (cand_lb(ws, x, id, &t, VP_REAL_INF) &&
                nd->g + t.cost + dist(t.arr, ws->goal) < lbmax - VP_REAL(2.0) * ws->tol - VP_REAL(8.0) * VP_PATH_EPS * lbmax) {
                VP_PATH_CHECK_FAIL(); /* the chord's bound above the candidate's f */
            }
#endif
            return false;
        }
        sw = arc_sweep(ws, nd->disc, nd->pt, c->from, o);
        if (sw > nd->lim[o > 0 ? 1 : 0]) {
            return false;
        }
        c->dep = sw;
        c->dep_o = (int8_t)o;
        c->cost = sw * ci->r + sl;
    }
    return true;
}

static bool cand(const vp_path_ws_t *ws, vp_idx_t x, uint32_t id, vp_cand_t *c)
{
    return cand_lb(ws, x, id, c, VP_REAL_INF);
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

/* Does the segment of candidate c (an edge to a tangent point on a disc, PN_ARC) certainly fail seg_free
 * because its end point c->arr lies inside a disc? Then the scan passes it as if it were refuted: it can
 * never be an edge of the path, and without this test such candidates filled the scan's buffer (in the
 * cover model three blocked tangents in four end inside another circle of the same obstacle's cover,
 * and three next_cand calls in four found all VP_MAX_PATH_SCAN kept ones blocked and scanned again).
 * Exact, not a heuristic: let b = c->arr with |b - cj| < rj - 2 tol for some disc j. seg_free(a, b)
 * checks disc j (seg_free_grid visits every disc whose centre lies within grmax of the segment, and b is
 * within rj <= grmax of cj; a larger disc than a cell is visited always): the bounding boxes are not
 * apart (b is in both); b_may is false (b is not the goal: tested here, exactly as seg_free does); so
 * (i) with the caller's rule and a_may && a_in, seg_disc returns !(a_in && b_in), and b_in holds; (ii)
 * otherwise disc_rule with b_in false: when a_in (a the start, inside j, and no caller's rule) it only
 * tests the direction, so this case is left out here (a == start inside j without a rule); when not,
 * the point of the segment nearest cj is at most |b - cj| from it, and its computed distance at most
 * rounding (far below tol) more, so below rj - tol: refused. Either way the segment is refused, for
 * every edge with c's key. Only discs near b are looked at (a disc missed only costs the refutation
 * later). O(discs within grmax of b). */
static bool cand_covered(const vp_path_ws_t *ws, const vp_cand_t *c)
{
    const vp_real R = ws->grmax;
    const vp_vec2_t b = c->arr;
    const bool a_may = ws->seg_ok == NULL && c->from.x == ws->start.x && c->from.y == ws->start.y;
    vp_gq_t q;
    vp_idx_t j;
    if (c->kind != PN_ARC || (b.x == ws->goal.x && b.y == ws->goal.y)) {
        return false;
    }
    gq_start(ws, &q, b.x - R, b.y - R, b.x + R, b.y + R);
    while ((j = gq_next(ws, &q)) != VP_NONE) {
        const vp_circle_t *cj = &ws->disc[j];
        vp_real rj = cj->r - VP_REAL(2.0) * ws->tol, dx = b.x - cj->c.x, dy = b.y - cj->c.y;
        if (rj > VP_REAL(0.0) && dx * dx + dy * dy < rj * rj &&
            !(a_may && dist(ws->start, cj->c) < cj->r - ws->tol)) {
#ifdef VP_PATH_CHECK_SCAN
            /* the segment check must refuse it (only scans call this: no check is under way, so the
             * margin rule's walk state in the workspace is free) */
            if (seg_free((vp_path_ws_t *)(uintptr_t)ws, c->from, c->arr)) {
                VP_PATH_CHECK_FAIL();
            }
#endif
            return true;
        }
    }
    return false;
}

/* A node's cursor and the least candidates after it (vp_path.h: vp_path_scan_t), for next_cand. */
typedef vp_path_scan_t vp_scan_t;

/* Keep candidate (f, at, id) of node x among b's least if it is after the cursor, before the last kept
 * (or there is room) and its key is not taken. */
static void scan_keep(const vp_path_ws_t *ws, vp_scan_t *b, vp_real f, vp_vec2_t at, uint32_t id, const vp_cand_t *c)
{
    uint32_t w, k;
    if (!key_before(b->cf, b->cur, b->cid, f, at, id)) {
        return; /* at or before the cursor: already taken */
    }
    if (b->n == VP_MAX_PATH_SCAN && !key_before(f, at, id, b->e[b->n - 1u].f, b->e[b->n - 1u].at, b->e[b->n - 1u].id)) {
        return;
    }
    for (w = b->n; w > 0u && key_before(f, at, id, b->e[w - 1u].f, b->e[w - 1u].at, b->e[w - 1u].id); --w) {
    }
    if (w > 0u && b->e[w - 1u].id == id) {
        return; /* kept already (a level scans the cells of the levels before it again) */
    }
    if (lookup(ws, c->ksrc, c->kdst) != VP_NONE || cand_covered(ws, c)) {
        return;
    }
    if (b->n < VP_MAX_PATH_SCAN) {
        b->n++;
    }
    for (k = b->n - 1u; k > w; --k) {
        b->e[k] = b->e[k - 1u];
    }
    b->e[w].f = f;
    b->e[w].at = at;
    b->e[w].id = id;
}

VP_STATIC_ASSERT(VP_PATH_AWAY >= 3, path_wedge_fits);

/* The wedge of an arc node (scan_cone, for scan_disc): a node at p on disc i (centre c, radius r) that
 * goes on in sense o has edges that leave i at the points P(phi) of its free arc, phi from the angle a
 * of p to b = a + o L (L = lim[o], the sweep cand allows), along the travel direction T(phi) there (a
 * tangent segment leaves its disc tangentially). Let u(phi) be the outward unit radius. Every point q =
 * P(phi) + s T(phi), s >= 0, with L <= pi, lies in the wedge at p
 *     u(a) . (q - p) <= 0   and   u(b) . (q - p) >= 0:
 * with d = o (phi - a) in [0, L], u(a) . (P(phi) - p) = r (cos d - 1) <= 0 and u(a) . T(phi) = -sin d
 * <= 0; u(b) . (P(phi) - p) = r (cos(L - d) - cos L) >= 0 and u(b) . T(phi) = sin(L - d) >= 0. A disc m
 * whose every point is outside it (its centre farther than rm + slack beyond one of the two lines) gets
 * no candidate past cand's arc test. The slack: cand also takes a departure up to tol along the circle
 * behind p (sweep 0: arc_sweep), which leaves the first line by at most s tol / r, and rounding of the
 * sweep and of the tangent's direction (far below the angle tolerance atol) moves q by at most s atol;
 * s <= |cm - p| + rm + 4 r (the departure lies within pi r of p along the arc). So slack = (|cm - p| +
 * rm + 4 r) (tol / r + atol) + 8 tol. Set up per next_cand (lim does not change) in ws->mp_u[0], which
 * margin_points uses before the search only: [0] u(a), [1] u(b), [2].x tol / r + atol (-1: off, for
 * other nodes and for L > pi / 2, where the wedge prunes little). */
static void scan_cone(vp_path_ws_t *ws, vp_idx_t x)
{
    vp_vec2_t *w = ws->mp_u[0];
    const vp_pnode_t *nd = &ws->node[x];
    vp_real L, vx, vy, l, sn, cs;
    const vp_circle_t *ci;
    w[2].x = -VP_REAL(1.0);
    if (nd->kind != PN_ARC || nd->disc == VP_NONE) {
        return;
    }
    ci = &ws->disc[nd->disc];
    L = nd->lim[nd->orient > 0 ? 1 : 0];
    vx = nd->pt.x - ci->c.x;
    vy = nd->pt.y - ci->c.y;
    l = VP_SQRT(vx * vx + vy * vy);
    if (!(L <= VP_REAL(0.5) * VP_PI) || !(l > VP_REAL(0.0)) || !(ci->r > VP_REAL(0.0))) {
        return;
    }
    sin_cos((vp_real)nd->orient * L, &sn, &cs);
    w[0].x = vx / l;
    w[0].y = vy / l;
    w[1].x = cs * w[0].x - sn * w[0].y;
    w[1].y = sn * w[0].x + cs * w[0].y;
    w[2].x = ws->tol / ci->r + ws->atol;
}

/* Is disc m (its centre dp from the node's point) outside the node's wedge (scan_cone)? */
static bool cone_out(const vp_path_ws_t *ws, const vp_pnode_t *nd, const vp_circle_t *cm, vp_real dp)
{
    const vp_vec2_t *w = ws->mp_u[0];
    vp_real wx = cm->c.x - nd->pt.x, wy = cm->c.y - nd->pt.y;
    vp_real e = cm->r + (dp + cm->r + VP_REAL(4.0) * ws->disc[nd->disc].r) * w[2].x + VP_REAL(8.0) * ws->tol;
    return w[0].x * wx + w[0].y * wy > e || w[1].x * wx + w[1].y * wy < -e;
}

/* The same for disc m of node x's scan b (dp: its centre's distance from the node's point); the unit-test
 * builds check that cand accepts none of its candidates. */
static bool disc_cone_out(const vp_path_ws_t *ws, vp_idx_t x, vp_idx_t m, const vp_scan_t *b, vp_real dp)
{
    (void)b; /* its q mask: the check's */
    if (!(ws->mp_u[0][2].x >= VP_REAL(0.0)) || !cone_out(ws, &ws->node[x], &ws->disc[m], dp)) {
        return false;
    }
#ifdef VP_PATH_CHECK_SCAN
    {
        uint32_t q;
        for (q = 0; q < 6u; ++q) {
            vp_cand_t t;
            if (((b->qs >> q) & 1u) != 0u && cand(ws, x, 8u * (uint32_t)m + q, &t)) {
                VP_PATH_CHECK_FAIL(); /* a candidate outside the wedge */
            }
        }
    }
#endif
    return true;
}

/* Node x's candidates to disc m (ids 8 m + q) into b (scan_keep). */
static void scan_disc(const vp_path_ws_t *ws, vp_idx_t x, vp_idx_t m, vp_scan_t *b)
{
    const vp_pnode_t *nd = &ws->node[x];
    uint32_t q;
    vp_real thr;
    thr = b->n == VP_MAX_PATH_SCAN && b->e[b->n - 1u].f < b->lim ? b->e[b->n - 1u].f : b->lim;
    if (thr < VP_REAL_INF) {
        /* a lower bound for every edge to disc m: the point's distance to the disc, then the disc's
         * to the goal (arc and segment are at least the first, the rest at least the second); above
         * the last kept (when there is no room) or above the level's bound (b->lim), none is needed */
        const vp_circle_t *cm = &ws->disc[m];
        vp_real dp = dist(nd->pt, cm->c), d1 = dp - cm->r, lb = nd->g + (d1 > VP_REAL(0.0) ? d1 : VP_REAL(0.0));
        thr = thr * (VP_REAL(1.0) + VP_REAL(4.0) * VP_PATH_EPS) + ws->tol;
        if (!(lb > thr) && disc_cone_out(ws, x, m, b, dp)) {
            return;
        }
        if (!(lb > thr)) { /* else lb + the second term is above thr too (rounding is monotone) */
            vp_real dg = dist(cm->c, ws->goal), d2 = dg - cm->r;
            lb += d2 > VP_REAL(0.0) ? d2 : VP_REAL(0.0);
            if (!(lb > thr) && dp > VP_REAL(2.0) * cm->r && dg > VP_REAL(2.0) * cm->r) {
                /* tighter beside the segment from p to the goal: an edge ends at a point q of the
                 * disc, and its f - g >= F(q) = |q - p| + |q - goal| >= F(c) - r G, G a bound of
                 * |grad F| = |u_p + u_g| (the unit vectors from p and from the goal) on the disc:
                 * |u_p(q) - u_p(c)| <= 2 |q - c| / |c - p| (|x/|x| - y/|y|| <= 2 |x - y| / |y|), so
                 * G = |u_p(c) + u_g(c)| + 2 r / dp + 2 r / dg (the disc holds neither p nor the goal:
                 * F is smooth on it). Beside a long segment |u_p + u_g| is small, where the bound
                 * above takes 2 r off: the discs of a thin ellipse, not of one grown by 2 r. */
                vp_real ip = VP_REAL(1.0) / dp, ig = VP_REAL(1.0) / dg;
                vp_real sx = (cm->c.x - nd->pt.x) * ip + (cm->c.x - ws->goal.x) * ig;
                vp_real sy = (cm->c.y - nd->pt.y) * ip + (cm->c.y - ws->goal.y) * ig;
                vp_real G = VP_SQRT(sx * sx + sy * sy) + VP_REAL(2.0) * cm->r * (ip + ig);
                vp_real l2 = nd->g + (dp + dg - cm->r * (G < VP_REAL(2.0) ? G : VP_REAL(2.0)));
#ifdef VP_PATH_CHECK_SCAN
                if (l2 > thr) {
                    for (q = 0; q < 6u; ++q) {
                        vp_cand_t t;
                        if (((b->qs >> q) & 1u) != 0u && cand(ws, x, 8u * (uint32_t)m + q, &t) &&
                            !(nd->g + t.cost + dist(t.arr, ws->goal) > thr - ws->tol)) {
                            VP_PATH_CHECK_FAIL(); /* a candidate below the bound */
                        }
                    }
                }
#endif
                lb = l2 > lb ? l2 : lb;
            }
        }
        if (lb > thr) {
            return;
        }
    }
    if (thr == VP_REAL_INF && disc_cone_out(ws, x, m, b, dist(nd->pt, ws->disc[m].c))) {
        return;
    }
    for (q = 0; q < 6u; ++q) {
        uint32_t id = 8u * (uint32_t)m + q;
        /* the q of a disc's ids cand may accept from this node (b->qs); cand decides on these */
        if (((b->qs >> q) & 1u) == 0u) {
            continue;
        }
        b->work++;
        /* the bound as above, now for this candidate (cand_lb: above it, its f is too, scan_keep would
         * not keep it, or it lies beyond the level's bound, whose candidates next_cand does not take) */
        thr = b->n == VP_MAX_PATH_SCAN && b->e[b->n - 1u].f < b->lim ? b->e[b->n - 1u].f : b->lim;
        thr = thr < VP_REAL_INF ? thr * (VP_REAL(1.0) + VP_REAL(4.0) * VP_PATH_EPS) + ws->tol : thr;
        if (cand_lb(ws, x, id, b->c, thr)) {
            scan_keep(ws, b, nd->g + b->c->cost + dist(b->c->arr, ws->goal), b->c->arr, id, b->c);
        }
    }
}

static void scan_cell(const vp_path_ws_t *ws, vp_idx_t x, uint32_t i, uint32_t j, vp_scan_t *b)
{
    uint32_t k, c = j * ws->gnx + i;
    for (k = ws->cell[c]; k < ws->cell[c + 1u]; ++k) {
        scan_disc(ws, x, (vp_idx_t)k, b);
    }
}

/* Scan the discs of every cell that may hold a disc with a candidate of f - g <= sp (sp = VP_REAL_INF:
 * every cell). Such a candidate ends at a point q of its disc with |q - p| + |q - goal| <= f - g (no edge
 * is shorter than the distance it covers), so the disc meets the ellipse E = {q : |q - p| + |q - goal| <=
 * sp}, and its centre lies within its radius (at most grmax) of E. Per row of cells, the columns of E's
 * part in the row's band grown by the margin mg, that part's x-extent grown by mg: E has its centre m
 * at the middle of p and the goal, semi-axes a = sp / 2 along e = (goal - p) / |goal - p| and b =
 * sqrt((a - D/2)(a + D/2)) across; with y' = y - m.y, its points at height y' have x' = x - m.x =
 * y' (a^2 - b^2) e.x e.y / rho^2 +- (a b / rho^2) sqrt(rho^2 - y'^2) (rho = sqrt(a^2 e.y^2 + b^2 e.x^2)
 * its half height: from x' = a e.x cos t - b e.y sin t, y' = a e.y cos t + b e.x sin t), so over a band
 * the right end is largest at the y' of E's rightmost point, (a^2 - b^2) e.x e.y / sqrt(a^2 e.x^2 + b^2
 * e.y^2), or at the band's edge nearest it (the right end is concave in y'), the left end likewise. mg =
 * grmax + gs / 64 + 16 tol + 4 a sqrt(eps): the discs' radii, a centre rounded across a cell edge, and
 * the rounding of the ends (largest where sqrt(rho^2 - y'^2) is small: a sqrt(eps) there). Before this
 * the cells were walked by a bound of the distances from p and from the goal to each cell grown by
 * grmax, which beside a long segment admits cells as far out as E grown by the cell's diagonal: about
 * 400 cells a scan at 45 m between p and the goal (5,064 discs), against about 150 now. True if some
 * cell was left out. */
static bool scan_level(const vp_path_ws_t *ws, vp_idx_t x, vp_real sp, vp_scan_t *b)
{
    const vp_vec2_t p = ws->node[x].pt, g = ws->goal;
    const vp_real D = dist(p, g);
    vp_real a = VP_REAL(0.5) * sp, hd = VP_REAL(0.5) * D, bq, bm, ex = VP_REAL(1.0), ey = VP_REAL(0.0), rho, wx, yr, cxy, hw;
    vp_real mx = VP_REAL(0.5) * (p.x + g.x), my = VP_REAL(0.5) * (p.y + g.y), mg;
    bool more = false;
    uint32_t j, i, i0, i1;
    bq = (a - hd) * (a + hd);
    bm = bq > VP_REAL(0.0) ? VP_SQRT(bq) : VP_REAL(0.0);
    if (D > VP_REAL(0.0)) {
        ex = (g.x - p.x) / D;
        ey = (g.y - p.y) / D;
    }
    rho = VP_SQRT(a * a * ey * ey + bm * bm * ex * ex);
    wx = VP_SQRT(a * a * ex * ex + bm * bm * ey * ey);
    if (!(sp < VP_REAL_INF) || !(rho > VP_REAL(0.0)) || !(wx > VP_REAL(0.0)) || !VP_ISFINITE(rho * wx)) {
        /* every cell (no bound, or one this cannot use) */
        for (j = 0; j < ws->gny; ++j) {
            for (i = 0; i < ws->gnx; ++i) {
                scan_cell(ws, x, i, j, b);
            }
        }
        return false;
    }
    mg = ws->grmax + ws->gs * VP_REAL(0.015625) + VP_REAL(16.0) * ws->tol + VP_REAL(4.0) * a * VP_PATH_SQRT_EPS;
    yr = (a - bm) * (a + bm) * ex * ey / wx;
    cxy = (a - bm) * (a + bm) * ex * ey / (rho * rho);
    hw = a * bm / (rho * rho);
    for (j = 0; j < ws->gny; ++j) {
        vp_real u0 = j == 0u ? -rho : ws->gorg.y + (vp_real)j * ws->gs - mg - my;
        vp_real u1 = j + 1u == ws->gny ? rho : ws->gorg.y + (vp_real)(j + 1u) * ws->gs + mg - my;
        vp_real yl, yh, xl, xh;
        if (u1 < -rho || u0 > rho) {
            more = true; /* the row's band misses E */
            continue;
        }
        u0 = u0 > -rho ? u0 : -rho;
        u1 = u1 < rho ? u1 : rho;
        yh = yr < u0 ? u0 : (yr > u1 ? u1 : yr);    /* the right end's largest */
        yl = -yr < u0 ? u0 : (-yr > u1 ? u1 : -yr); /* the left end's least */
        xh = yh * cxy + hw * VP_SQRT((rho - yh) * (rho + yh) > VP_REAL(0.0) ? (rho - yh) * (rho + yh) : VP_REAL(0.0));
        xl = yl * cxy - hw * VP_SQRT((rho - yl) * (rho + yl) > VP_REAL(0.0) ? (rho - yl) * (rho + yl) : VP_REAL(0.0));
        i0 = grid_ix(mx + xl - mg, ws->gorg.x, ws->ginv, ws->gnx);
        i1 = grid_ix(mx + xh + mg, ws->gorg.x, ws->ginv, ws->gnx);
        if (i0 > 0u || i1 + 1u < ws->gnx) {
            more = true;
        }
        for (i = i0; i <= i1; ++i) {
            scan_cell(ws, x, i, j, b);
        }
    }
    return more;
}

/* Scan node x's candidates after its cursor (their keys not taken) for the least ones in (f, end, id)
 * order (key_before) into b: every candidate after the cursor has f - g >= S0 = max(cf - g, |p - goal|)
 * (no edge is shorter than the distance it covers). The discs are scanned by levels S = S0 + gs 4^k / 16
 * (a sixteenth of a cell first: most scans end there, in an ellipse a quarter as wide as the cell side's,
 * 1.33 against 1.88 ms a plan at 5,064 discs): at each, the large discs (the first level) and the cells
 * that may hold a disc with a candidate of f - g at most S (scan_level), with a margin for rounding; then
 * every candidate with f - g <= S is in those cells, so the ones kept up to there are the least of all. The scan ends at the first level
 * where one is, or when no cell is left. Then the targets and exit points (all). The bound of the kept
 * ones returned: those with f - g <= it are exact (VP_REAL_INF: all). A node looks at the discs that meet
 * the ellipse {q : |p - q| + |q - goal| <= S} of its next candidates, not at every disc (unless the
 * candidates left are far out). */
static VP_NOINLINE vp_real scan(const vp_path_ws_t *ws, vp_idx_t x, vp_scan_t *b)
{
    const vp_pnode_t *nd = &ws->node[x];
    const uint32_t nd8 = 8u * (uint32_t)ws->n_disc, total = nd8 + 8u * VP_PATH_TARGETS + VP_PATH_EXITS;
    uint32_t id, lev, k;
    vp_real S = VP_REAL_INF, dl;
    bool more;
    b->n = 0;
    b->lim = VP_REAL_INF;
    if (b->qs != 0u) {
        vp_real base = dist(nd->pt, ws->goal);
        for (k = ws->cell[ws->gnx * ws->gny]; k < ws->n_disc; ++k) {
            scan_disc(ws, x, (vp_idx_t)k, b);
        }
        if (b->cf > -VP_REAL_INF && b->cf - nd->g > base) {
            base = b->cf - nd->g;
        }
        for (lev = 0, dl = ws->gs * VP_REAL(0.0625); lev < 64u; ++lev, dl *= VP_REAL(4.0)) {
            vp_real sp;
            S = base + dl;
            sp = S * (VP_REAL(1.0) + VP_REAL(64.0) * VP_PATH_EPS) + VP_REAL(8.0) * ws->tol;
            b->lim = nd->g + sp;
            more = scan_level(ws, x, sp, b);
            if (b->n > 0u && b->e[0].f - nd->g <= S) {
                break;
            }
            if (!more) {
                /* every cell is within S, but the discs in them beyond it were passed: all of them */
                b->lim = VP_REAL_INF;
                (void)scan_level(ws, x, VP_REAL_INF, b);
                S = VP_REAL_INF;
                break;
            }
        }
    }
#ifdef VP_PATH_CHECK_SCAN
    {
        /* the scan of every disc, as before the grid: the same candidates up to S */
        vp_path_sb_t e[VP_MAX_PATH_SCAN];
        vp_scan_t a = *b;
        uint32_t i;
        a.n = 0;
        a.e = e;
        a.lim = VP_REAL_INF;
        if (a.qs != 0u) {
            for (k = 0; k < ws->n_disc; ++k) {
                scan_disc(ws, x, (vp_idx_t)k, &a);
            }
        }
        for (i = 0; i < a.n && i < b->n && !(b->e[i].f - nd->g > S); ++i) {
            if (a.e[i].id != b->e[i].id || a.e[i].f != b->e[i].f) {
                VP_PATH_CHECK_FAIL(); /* not VP_ASSERT: the test builds define NDEBUG (RelWithDebInfo) */
            }
        }
        if (i < b->n && !(b->e[i].f - nd->g > S)) {
            VP_PATH_CHECK_FAIL();
        }
    }
#endif
    b->lim = VP_REAL_INF;
    for (id = nd8; id < total; ++id) {
        if (cand(ws, x, id, b->c)) {
            scan_keep(ws, b, nd->g + b->c->cost + dist(b->c->arr, ws->goal), b->c->arr, id, b->c);
        }
    }
    return S;
}

/* Move node x's cursor to its least candidate after it whose key is not taken, passing those whose
 * segment is blocked (VP_REAL_INF: none left). A blocked candidate would be refuted when popped (the
 * segment is the same for every edge with its key), so passing it here leaves the order in which the
 * heap pops the others as it was: the same search, without a scan per blocked tangent. The exact ones
 * of a scan (scan) are walked in order with their segments checked; when all of them are blocked, one
 * more scan gives the cursor, its segment left to the pop (unchecked: a node does not check segments
 * far beyond what the search reaches). */
static bool next_cand(vp_path_ws_t *ws, vp_idx_t x)
{
    vp_pnode_t *nd = &ws->node[x];
    uint32_t round, i;
    vp_scan_t *b = &ws->ns; /* in the workspace, as the candidate: not on the stack below (seg_free) */
    vp_cand_t *c = &ws->nc;
    b->cf = nd->cf;
    b->cid = nd->cid;
    b->cur = nd->pt;
    b->e = ws->sb;
    b->c = c;
    b->work = 0;
    /* on an arc (sense -1 or +1) only q 2, 3 or 4, 5, its sense; an entry point takes no disc's */
    b->qs = nd->kind == PN_ENTRY ? 0u : (nd->kind != PN_ARC ? 0x3Fu : 0x0Cu << (nd->orient + 1));
    if (nd->cf > -VP_REAL_INF && cand(ws, x, nd->cid, c)) {
        b->cur = c->arr; /* the cursor's end, its tie key */
    }
    scan_cone(ws, x);
    for (round = 0; round < 2u && ws->work <= ws->work_max; ++round) {
        vp_real S = scan(ws, x, b);
        ws->work += b->work;
        b->work = 0;
        for (i = 0; i < b->n && !(b->e[i].f - nd->g > S); ++i) {
            b->cf = b->e[i].f;
            b->cid = b->e[i].id;
            b->cur = b->e[i].at;
            if (round > 0u) {
                nd->unchecked = 1u;
                break;
            }
            if (cand(ws, x, b->cid, c) && (!c->seg || seg_free(ws, c->from, c->arr))) {
                nd->unchecked = 0u;
                break;
            }
            ws->refuted++; /* blocked (the same segment may come up again from another node on the disc) */
        }
        if (i < b->n && !(b->e[i].f - nd->g > S)) {
            nd->cf = b->cf;
            nd->cid = b->cid;
            return true;
        }
        if (i == 0u) {
            break; /* none left */
        }
    }
    nd->cf = VP_REAL_INF;
    nd->cid = UINT32_MAX;
    return false;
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
static uint8_t margin_points(vp_path_ws_t *ws, vp_vec2_t q, vp_vec2_t *pt, vp_idx_t *pd)
{
    uint8_t n = 0;
    vp_idx_t k, i;
    /* the cones' directions and the grid walks in the workspace, not in this frame (the caller's
     * margin rule runs below it, away_dirs) */
    vp_vec2_t *uk = ws->mp_u[0], *ui = ws->mp_u[1];
    vp_real R = ws->grmax, ub[4];
    vp_gq_t *gk = &ws->mp_q[0], *gi = &ws->mp_q[1];
    int s;
    /* q's discs (centres within their radius of q) and the box around them: a disc that holds q, or
     * whose tangent point from q lies in one of them, has its centre within its radius of that box */
    ub[0] = VP_REAL_INF;
    ub[1] = -VP_REAL_INF;
    ub[2] = VP_REAL_INF;
    ub[3] = -VP_REAL_INF;
    gq_start(ws, gi, q.x - R, q.y - R, q.x + R, q.y + R);
    while ((i = gq_next(ws, gi)) != VP_NONE) {
        const vp_circle_t *ci = &ws->disc[i];
        if (dist(q, ci->c) < ci->r - ws->tol) {
            ub[0] = ci->c.x - ci->r < ub[0] ? ci->c.x - ci->r : ub[0];
            ub[1] = ci->c.x + ci->r > ub[1] ? ci->c.x + ci->r : ub[1];
            ub[2] = ci->c.y - ci->r < ub[2] ? ci->c.y - ci->r : ub[2];
            ub[3] = ci->c.y + ci->r > ub[3] ? ci->c.y + ci->r : ub[3];
        }
    }
    if (!(ub[0] <= ub[1])) {
        return 0; /* q is in no disc */
    }
    gq_start(ws, gk, ub[0] - R, ub[2] - R, ub[1] + R, ub[3] + R);
    while ((k = gq_next(ws, gk)) != VP_NONE) {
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
                gq_start(ws, gi, q.x - R, q.y - R, q.x + R, q.y + R);
                while (ok && (i = gq_next(ws, gi)) != VP_NONE) {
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
                        /* a tie (x on both circles): the smaller disc, then the first in disc order
                         * (geometric: grid_build), whatever order the grid visits them in (t >= 0 > -1:
                         * jb is set) */
                        if (t > tbest || (t == tbest && (ci.r < ws->disc[jb].r || (ci.r == ws->disc[jb].r && i < jb)))) {
                            tbest = t;
                            jb = i;
                        }
                    }
                }
                if (!ok || jb == VP_NONE || !(tbest > tmin)) {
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

/* Start and goal inside one disc k (a margin): no segment may both start and end inside it, so the
 * path leaves k and comes back. Where neither margin's exit or entry points serve (they lie inside
 * other discs, or far round), the shortest such path bends once, at a point x of k's circle: start ->
 * x -> goal, the least |start - x| + |x - goal| over the points of k's circle from which both segments
 * are allowed (free, in the cones, the caller's rule) — a reflection point (Alhazen's problem on the
 * circle), or the end of that allowed set (where a segment grazes another disc, a cone edge, or k's
 * circle enters another disc). Without it the search went round a disc far away to turn (18.02x the
 * oracle, VP_ORACLE_LONG=1 with VP_TEST_SEED=5881608328203, float: regress_shortest_bounce). Found
 * by VP_PATH_BOUNCE_SAMPLES angles around the circle, then a pattern search from the best allowed one
 * (the step halved while no neighbour is better; 48 tries, the step down to 2^-48 of a sample's at most): a local optimum
 * of the allowed set, within rounding of it. Of several such discs, the best point. The point (an
 * exit point on disc k: pt, pd) and 1, or 0. O(discs near start and goal x samples). */
static vp_real bounce_len(vp_path_ws_t *ws, vp_idx_t k, vp_real th, vp_vec2_t *x)
{
    const vp_circle_t ck = ws->disc[k];
    vp_real sn, cs;
    sin_cos(th, &sn, &cs);
    x->x = ck.c.x + ck.r * cs;
    x->y = ck.c.y + ck.r * sn;
    if (!seg_free(ws, ws->start, *x) || !seg_free(ws, *x, ws->goal)) {
        return VP_REAL_INF;
    }
    return dist(ws->start, *x) + dist(*x, ws->goal);
}

static VP_NOINLINE uint8_t bounce(vp_path_ws_t *ws, vp_vec2_t *pt, vp_idx_t *pd)
{
    const vp_real R = ws->grmax, h0 = VP_TWO_PI / (vp_real)VP_PATH_BOUNCE_SAMPLES;
    vp_real best = VP_REAL_INF;
    vp_gq_t gk;
    vp_idx_t k;
    gq_start(ws, &gk, ws->start.x - R, ws->start.y - R, ws->start.x + R, ws->start.y + R);
    while ((k = gq_next(ws, &gk)) != VP_NONE) {
        const vp_circle_t ck = ws->disc[k];
        vp_real th = VP_REAL(0.0), f = VP_REAL_INF, h = h0;
        vp_vec2_t x;
        uint32_t m;
        if (!(dist(ws->start, ck.c) < ck.r - ws->tol) || !(dist(ws->goal, ck.c) < ck.r - ws->tol)) {
            continue;
        }
        for (m = 0; m < VP_PATH_BOUNCE_SAMPLES; ++m) {
            vp_real a = (vp_real)m * h0, fa = bounce_len(ws, k, a, &x);
            if (fa < f) {
                f = fa;
                th = a;
            }
        }
        if (!(f < VP_REAL_INF)) {
            continue; /* no allowed point on k's circle */
        }
        for (m = 0; m < 48u; ++m) {
            vp_real fl = bounce_len(ws, k, th - h, &x), fr = bounce_len(ws, k, th + h, &x);
            if (fl < f && !(fr < fl)) {
                f = fl;
                th -= h;
            } else if (fr < f) {
                f = fr;
                th += h;
            } else {
                h *= VP_REAL(0.5);
            }
        }
        if (f < best || (f == best && k < *pd)) {
            best = f;
            (void)bounce_len(ws, k, th, pt);
            *pd = k;
        }
    }
    return best < VP_REAL_INF ? 1u : 0u;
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
    vp_real s2 = sin_small(VP_REAL(0.5) * phi), a = off - VP_REAL(2.0) * rr * s2 * s2, b = (vp_real)o * rr * sin_small(phi);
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
        h = sin_small(VP_REAL(0.25) * th);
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

/* Does disc c come within a margin of the rectangle [lo, hi]? One that does not can block no segment and
 * no arc of the search, which all lie in the rectangle grown by tol (seg_free refuses a segment with an
 * end outside it, arc_limits blocks the part of a circle outside it, emit_arc refines a step that leaves
 * it), nor hold the start or the goal (inside it), so vp_path_add_disc leaves it out. Kept, such discs
 * went to the grid's border cells (grid_key clamps a centre to the grid): the cover circles of polygons
 * kilometres long beyond a 20 m x 15 m workspace, 7,416 of its 8,684 discs, were scanned by every check
 * near the border, and one plan took 17 s (fuzz G56, regress_far_discs_left_out). The margin beyond r,
 * 4 tol + r / 1024 + (|x| + |y|) / 2^20, is above the tol by which a segment may enter a disc and far
 * above the rounding of the distance (a few ulps of the centre, of r and of the rectangle). O(1). */
static bool disc_near_rect(const vp_path_ws_t *ws, vp_circle_t c)
{
    vp_real dx = VP_REAL(0.0), dy = VP_REAL(0.0), m;
    if (!(ws->lo.x <= ws->hi.x && ws->lo.y <= ws->hi.y)) {
        return true;
    }
    if (c.c.x < ws->lo.x) {
        dx = ws->lo.x - c.c.x;
    } else if (c.c.x > ws->hi.x) {
        dx = c.c.x - ws->hi.x;
    }
    if (c.c.y < ws->lo.y) {
        dy = ws->lo.y - c.c.y;
    } else if (c.c.y > ws->hi.y) {
        dy = c.c.y - ws->hi.y;
    }
    m = c.r + VP_REAL(4.0) * ws->tol + c.r * VP_REAL(0.0009765625) +
        (VP_FABS(c.c.x) + VP_FABS(c.c.y)) * VP_REAL(0.00000095367431640625);
    return dx <= m && dy <= m && dx * dx + dy * dy <= m * m;
}

vp_err_t vp_path_add_disc(vp_path_ws_t *ws, vp_circle_t c)
{
    return vp_path_add_disc_tag(ws, c, VP_NONE);
}

vp_err_t vp_path_add_disc_tag(vp_path_ws_t *ws, vp_circle_t c, vp_idx_t tag)
{
    VP_ASSERT(ws != NULL);
    if (!(c.r >= VP_REAL(0.0)) || !VP_ISFINITE(c.c.x) || !VP_ISFINITE(c.c.y) || !VP_ISFINITE(c.r)) {
        return VP_ERR_INVALID;
    }
    if (!disc_near_rect(ws, c)) {
        return VP_OK; /* beyond the search's rectangle: it changes no path */
    }
    if (ws->n_disc >= VP_PATH_MAX_DISCS) {
        return VP_ERR_CAPACITY;
    }
    ws->disc[ws->n_disc] = c;
    ws->tag[ws->n_disc] = tag;
    ws->n_disc++;
    return VP_OK;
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
    vp_cand_t *c = &ws->sc; /* in the workspace: not on the stack below (next_cand, seg_free) */
    vp_idx_t y = VP_NONE;
    vp_err_t err;
    uint32_t guard = 0, limit; /* 32 bits: a smaller frame (the loop ends far earlier, by work_max) */
    uint64_t lim64;
    /* the start node (new_node takes arr, dep, the key, disc, orient, dep_o and kind) */
    c->arr = ws->start;
    c->dep = VP_REAL(0.0);
    c->ksrc = UINT32_MAX;
    c->kdst = UINT32_MAX;
    c->disc = VP_NONE;
    c->orient = 0;
    c->dep_o = 0;
    c->kind = PN_START;
    err = new_node(ws, c, VP_NONE, VP_REAL(0.0), &y);
    if (err == VP_OK && next_cand(ws, y)) {
        heap_push(ws, y);
    }
    lim64 = (uint64_t)VP_MAX_PATH_NODES * (8u * (uint64_t)ws->n_disc + 8u * VP_PATH_TARGETS + VP_PATH_EXITS);
    limit = lim64 < (uint64_t)UINT32_MAX ? (uint32_t)lim64 : UINT32_MAX;
    while (err == VP_OK && ws->n_heap > 0u && guard++ < limit) {
        vp_idx_t x = ws->heap[0];
        vp_real g;
        bool unchecked;
        if (!cand(ws, x, ws->node[x].cid, c)) {
            return VP_ERR_INTERNAL;
        }
        g = ws->node[x].g + c->cost;
        unchecked = ws->node[x].unchecked != 0u;
        if (next_cand(ws, x)) {
            heap_down(ws, 0);
        } else {
            heap_remove_top(ws);
        }
        if (lookup(ws, c->ksrc, c->kdst) != VP_NONE) {
            continue; /* taken since x's cursor moved there */
        }
        if (unchecked && c->seg && !seg_free(ws, c->from, c->arr)) {
            ws->refuted++; /* blocked (next_cand checks the first ones of a scan, not this one) */
            continue;
        }
        err = ws->work > ws->work_max ? VP_ERR_CAPACITY : new_node(ws, c, x, g, &y);
        if (err != VP_OK) {
            break;
        }
        ws->expanded++;
        if (c->kind == PN_GOAL) {
            *goal_node = y;
            return VP_OK;
        }
        if (next_cand(ws, y)) {
            heap_push(ws, y);
        }
    }
    if (err == VP_OK && ws->work > ws->work_max) {
        err = VP_ERR_CAPACITY; /* next_cand stopped: the candidates left unseen may hold the path */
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
    ws->work = 0;
    ws->work_max = (uint64_t)VP_PATH_WORK * ((uint64_t)ws->n_disc + 1024u);
    if (start.x == goal.x && start.y == goal.y) {
        if (cap < 2u) {
            return VP_ERR_CAPACITY;
        }
        pts[0] = start;
        pts[1] = goal;
        *n = 2;
        return VP_OK;
    }
    grid_build(ws);
    ws->tgt[0] = goal;
    ws->tgt_disc[0] = VP_NONE;
    ws->n_tgt = (uint8_t)(1u + margin_points(ws, goal, &ws->tgt[1], &ws->tgt_disc[1]));
    ws->n_ex = margin_points(ws, start, ws->ex, ws->ex_disc);
    ws->n_ex = (uint8_t)(ws->n_ex + bounce(ws, &ws->ex[ws->n_ex], &ws->ex_disc[ws->n_ex]));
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
