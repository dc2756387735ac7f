/*
 * vp_planner.c — the facade: obstacles -> circles -> triangulation -> roadmap -> search -> path.
 *
 * A plan adds start, goal and the points that join them to the roadmap as temporaries and removes them
 * again before it returns, so the built map is the same before and after any plan.
 */
#include "voroplan/voroplan.h"

#include <string.h>

/* ---- declarations ------------------------------------------------------------------------------ */

/* Relative tolerance of the numeric clearance checks of joining segments and shortcuts (not topology:
 * the diagram's topology is decided by the exact predicates). Cut points lie on their circle up to
 * rounding, so a segment that touches a circle is accepted within this much of its scale. */
/* How far ahead along the path the shortcut pass looks for a point it can reach directly. */
#define VP_SHORTCUT_WINDOW 64u

/* Candidates a join tries, nearest first, before it gives up (each try costs O(points + edges)). */
#define VP_JOIN_ATTEMPTS 256u
/* Voronoi mode: further roadmap points at the very place a join ends that it joins too (each one
 * temporary edge: two joins of 3 edges and 4 more each stay within VP_PLAN_TMP_EDGES with the retries). */
#define VP_JOIN_SAME_PLACE 4u

#ifdef VP_REAL_FLOAT
#define VP_CLEAR_EPS VP_REAL(4e-6)
#define VP_REL_SLACK VP_REAL(1e-6) /* > 8 float epsilons: the roundings of an inflated radius */
#else
#define VP_CLEAR_EPS VP_REAL(1e-11)
#define VP_REL_SLACK VP_REAL(2e-15) /* > 8 double epsilons */
#endif

/* One step of the predicate grid, in metres (a power of two: exact). */
#define VP_GRID_STEP (VP_REAL(1.0) / (vp_real)((int32_t)1 << VP_GRID_BITS))

static bool finite2(vp_vec2_t p);
static vp_real dist2(vp_vec2_t a, vp_vec2_t b);
static vp_vec2_t seg_closest(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c, vp_real *t_from_a);
static vp_real seg_circle_dist(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c);
static bool gen_rule(const vp_planner_t *p, vp_idx_t g, vp_vec2_t a, vp_vec2_t b, vp_real tol);
static bool shape_rule(const vp_planner_t *p, const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b, vp_real tol);
static uint8_t shape_away(const vp_planner_t *p, const vp_obstacle_t *ob, vp_vec2_t q, vp_vec2_t *u, uint8_t n,
                          uint8_t cap, bool any);
static uint8_t sp_away(const void *ctx, vp_idx_t tag, vp_vec2_t q, vp_vec2_t *u, uint8_t cap);
static bool sp_seg(const void *ctx, vp_idx_t tag, vp_vec2_t a, vp_vec2_t b);
static bool walk_blocked(const vp_planner_t *p, vp_idx_t h, vp_vec2_t a, vp_vec2_t b, vp_real tol, bool *near);
static int walk_free(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b, vp_real tol);
static bool segment_scan(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b, vp_real tol);
static bool segment_free(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b);
static void restore_map(vp_planner_t *p, const vp_idx_t *split, vp_idx_t n_split);
static vp_err_t tmp_point(vp_planner_t *p, vp_vec2_t q, uint8_t kind, vp_idx_t *idx);
static vp_err_t tmp_edge(vp_planner_t *p, vp_idx_t a, vp_idx_t b, vp_idx_t g0, vp_idx_t g1);
static bool map_point(const vp_planner_t *p, vp_idx_t i);
static bool map_edge(const vp_planner_t *p, vp_idx_t e);
static bool join_edge(const vp_planner_t *p, vp_idx_t e, const vp_idx_t *split, vp_idx_t n_split);
static vp_err_t split_edge(vp_planner_t *p, vp_idx_t e, vp_vec2_t q, uint8_t kind, vp_idx_t *pt,
                           vp_idx_t *split, vp_idx_t *n_split);
static bool edge_dead(vp_idx_t e, const vp_idx_t *split, vp_idx_t n_split);
#ifndef VP_NO_VORONOI_MODE
static vp_err_t join_voronoi(vp_planner_t *p, vp_idx_t s, vp_idx_t *split, vp_idx_t *n_split);
#endif
static vp_err_t join_power(vp_planner_t *p, vp_idx_t s, vp_idx_t *split, vp_idx_t *n_split, bool *general);
static vp_err_t join_free(vp_planner_t *p, vp_idx_t s, bool reached, vp_idx_t *split, vp_idx_t *n_split);
static vp_idx_t fan_step(const vp_triangulation_t *t, vp_idx_t g, vp_idx_t *ti);
typedef struct {
    vp_real d;   /* squared distance from the point to join */
    vp_vec2_t c; /* where the join would end */
    uint32_t id; /* a point or edge slot: the last resort only */
} vp_cand_t;
static bool cand_less(const vp_roadmap_t *rm, uint32_t base, const vp_cand_t *a, const vp_cand_t *b);
static void nearest_on_edge(const vp_roadmap_t *rm, vp_idx_t e, vp_vec2_t q, vp_vec2_t *c, vp_real *t);
static vp_err_t link_at(vp_planner_t *p, vp_idx_t s, vp_idx_t e, vp_vec2_t c, vp_real t, uint8_t kind,
                        vp_idx_t *split, vp_idx_t *n_split);
static bool gen_before(const vp_planner_t *p, vp_idx_t a, vp_idx_t b);
static void bisector_exit(const vp_planner_t *p, vp_idx_t g, vp_idx_t h, vp_vec2_t q, vp_vec2_t d, vp_real *tmax,
                          vp_idx_t *exit_g);
static vp_real clear_tol(const vp_planner_t *p);
static uint32_t id_hash(const vp_planner_t *p, int32_t id);
static void id_resize(vp_planner_t *p, uint32_t n);
static uint32_t id_probe(const vp_planner_t *p, int32_t id);
static void id_erase(vp_planner_t *p, uint32_t i);
static vp_vec2_t shrunk_lo(const vp_planner_t *p);
static vp_vec2_t shrunk_hi(const vp_planner_t *p);
static vp_err_t gen_fill(const vp_planner_t *p, vp_circle_t c, vp_gen_t *gn);
static vp_err_t gen_set(vp_planner_t *p, vp_idx_t g, vp_circle_t c);
static vp_err_t apply_log(vp_planner_t *p);
static vp_idx_t gen_alloc(vp_planner_t *p);
static void gen_release(vp_planner_t *p, vp_idx_t g);
static VP_NOINLINE vp_err_t obst_put(vp_planner_t *p, const vp_obstacle_t *ob, vp_idx_t *i);
static void obst_drop(vp_planner_t *p, vp_idx_t i);
static bool cover_model(const vp_planner_t *p);
static VP_NOINLINE vp_err_t obst_circles(vp_planner_t *p, vp_idx_t i, vp_idx_t cap, vp_idx_t *k);
static vp_real cover_lower_bound(const vp_planner_t *p, vp_idx_t i);
static void gen_own(vp_planner_t *p, vp_idx_t g, vp_idx_t i);
static VP_NOINLINE vp_err_t power_add(vp_planner_t *p, vp_idx_t i, vp_idx_t k);
static VP_NOINLINE vp_err_t power_remove(vp_planner_t *p, vp_idx_t i);
static vp_err_t tri_undo(vp_planner_t *p, vp_idx_t i, vp_idx_t n, bool insert);
static void member_unlink(vp_planner_t *p, vp_idx_t i);
static void member_link(vp_planner_t *p, vp_idx_t i, vp_idx_t g);
#ifndef VP_NO_VORONOI_MODE
static VP_NOINLINE vp_idx_t absorb_overlaps(vp_planner_t *p, const vp_circle_t *m, vp_real infl, vp_idx_t *n_g,
                                            vp_idx_t *n_gone);
static vp_err_t voronoi_update(vp_planner_t *p, vp_idx_t n_g, vp_idx_t n_gone);
static VP_NOINLINE vp_err_t voronoi_rebuild(vp_planner_t *p, vp_err_t err);
#endif
static void shortcut(const vp_planner_t *p, vp_path_t *out);
static vp_err_t search_route(vp_planner_t *p, const vp_plan_opts_t *opts, vp_idx_t s_pt, vp_idx_t g_pt,
                             vp_path_t *out, vp_idx_t *n_route_out);
static vp_err_t plan_roadmap(vp_planner_t *p, vp_vec2_t start, vp_vec2_t goal, const vp_plan_opts_t *opts,
                             bool do_shortcut, vp_path_t *out);
static vp_err_t plan_shortest(vp_planner_t *p, vp_vec2_t start, vp_vec2_t goal, vp_real extra, vp_real max_dev,
                              vp_path_t *out);

/* ---- geometry helpers -------------------------------------------------------------------------- */

static bool finite2(vp_vec2_t p)
{
    return VP_ISFINITE(p.x) && VP_ISFINITE(p.y);
}

static vp_real dist2(vp_vec2_t a, vp_vec2_t b)
{
    vp_real dx = a.x - b.x, dy = a.y - b.y;
    return dx * dx + dy * dy;
}

/* The point of segment ab nearest to c, and its parameter from a in [0, 1]. Computed from the end that
 * comes first in (x, y) order, so that the result does not depend on which way round the segment is
 * stored: a locally updated roadmap may hold an edge the other way round from a fresh build, and the
 * two must plan alike to the bit. */
static vp_vec2_t seg_closest(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c, vp_real *t_from_a)
{
    bool swap = b.x < a.x || (b.x == a.x && b.y < a.y);
    vp_vec2_t o = swap ? b : a, f = swap ? a : b, q;
    vp_real dx = f.x - o.x, dy = f.y - o.y;
    vp_real l2 = dx * dx + dy * dy;
    vp_real t = VP_REAL(0.0);
    if (l2 > VP_REAL(0.0)) {
        t = ((c.x - o.x) * dx + (c.y - o.y) * dy) / l2;
        t = t < VP_REAL(0.0) ? VP_REAL(0.0) : (t > VP_REAL(1.0) ? VP_REAL(1.0) : t);
    }
    q.x = o.x + t * dx;
    q.y = o.y + t * dy;
    *t_from_a = swap ? VP_REAL(1.0) - t : t;
    return q;
}

/* Distance from c to the segment [a, b]. */
static vp_real seg_circle_dist(vp_vec2_t a, vp_vec2_t b, vp_vec2_t c)
{
    vp_real t;
    vp_vec2_t q = seg_closest(a, b, c, &t);
    return VP_SQRT(dist2(q, c));
}

static vp_real clear_tol(const vp_planner_t *p)
{
    vp_real m = VP_FABS(p->cfg.ws_min.x);
    if (VP_FABS(p->cfg.ws_min.y) > m) m = VP_FABS(p->cfg.ws_min.y);
    if (VP_FABS(p->cfg.ws_max.x) > m) m = VP_FABS(p->cfg.ws_max.x);
    if (VP_FABS(p->cfg.ws_max.y) > m) m = VP_FABS(p->cfg.ws_max.y);
    return VP_CLEAR_EPS * (m + VP_REAL(1.0));
}

/* The safety rule of one segment against generator g's circle (which holds the inflated circles of the
 * obstacles of g). A segment with no end inside the circle must not enter it: it keeps robot radius +
 * safety from those obstacles. A segment with an end inside (start or goal in a margin, or a shortcut
 * from there) must keep from the TRUE shape of each obstacle of g at least the least of: robot radius +
 * safety and the clearances of its two ends — it never comes closer to a shape than its ends are (the
 * distance to a convex shape is convex along a segment, so this is the same as saying its minimum is
 * at an end) unless it stays out of the shape's margin. Both ends of every segment checked here are at
 * least the robot radius from every shape (start and goal are checked, roadmap points lie outside every
 * circle), so the segment is too, up to tol. Cost O(1) for a circle no end is in, else O(vertices) per
 * obstacle of g. */
static bool gen_rule(const vp_planner_t *p, vp_idx_t g, vp_vec2_t a, vp_vec2_t b, vp_real tol)
{
    vp_circle_t c = p->gen[g].c;
    vp_real r = c.r - tol;
    vp_idx_t o;
    uint32_t guard = 0;
    if (!(dist2(a, c.c) < r * r) && !(dist2(b, c.c) < r * r)) {
        return seg_circle_dist(a, b, c.c) >= r;
    }
    for (o = p->gen_first[g]; o != VP_NONE && guard++ < VP_MAX_OBSTACLES; o = p->obst_next[o]) {
        if (!shape_rule(p, &p->obst[o], a, b, tol)) {
            return false;
        }
    }
    return true;
}

/* The rule of a segment with an end in a margin against one true shape: it keeps at least the least of
 * robot radius + safety and its ends' clearances from it (gen_rule). O(vertices). */
static bool shape_rule(const vp_planner_t *p, const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b, vp_real tol)
{
    vp_real need = p->cfg.robot_radius + p->cfg.safety, d;
    d = vp_obstacle_distance(ob, a);
    if (d < need) need = d;
    d = vp_obstacle_distance(ob, b);
    if (d < need) need = d;
    return vp_obstacle_segment_distance(ob, a, b) >= need - tol;
}

/* walk_free's test of generator h's circle: true if the segment is blocked by it as gen_rule says (it
 * comes closer than r - tol with no end inside); *near when it comes within r + 4 tol otherwise. */
static bool walk_blocked(const vp_planner_t *p, vp_idx_t h, vp_vec2_t a, vp_vec2_t b, vp_real tol, bool *near)
{
    vp_circle_t c = p->gen[h].c;
    vp_real dh = seg_circle_dist(a, b, c.c), r = c.r - tol;
    if (!(dh < c.r + VP_REAL(4.0) * tol)) {
        return false;
    }
    if (dh < r && !(dist2(a, c.c) < r * r) && !(dist2(b, c.c) < r * r)) {
        return true;
    }
    *near = true; /* grazed, or an end inside: the scan decides */
    return false;
}

/* Power mode: decide segment_free by walking the cells of the power diagram that a-b crosses, testing
 * each cell's circle and its neighbours'. Returns 1 (free), 0 (blocked) or -1 (undecided: scan).
 *
 * Why the cells crossed are enough: a point x of the segment inside any generator's circle has negative
 * power to it, so also to the generator whose cell holds x (the least power there), i.e. x is inside
 * that circle too (a hidden generator has no cell, and its circle lies in the union of the others). So
 * the segment meets the union of the circles iff it meets the circle of a cell it crosses. The walk's
 * exits are computed in floating point and may put a point of the segment into a cell next to the one
 * that holds it; the neighbours of every cell walked through are tested too, and a segment that comes
 * within 4 tol of any tested circle is left to the scan, as is one with an end in a circle (the scan's
 * margin rule), a triangulation of dimension < 2 and a walk that does not get through in
 * 2 * VP_MAX_GENERATORS steps. A blocked answer is gen_rule's own for that circle (no end inside it), so
 * the walk answers as the scan does whenever it answers. Cost O(cells crossed * their degree), plus
 * O(sqrt(generators)) to find a's cell. */
static int walk_free(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b, vp_real tol)
{
    const vp_triangulation_t *t = &p->tri;
    vp_vec2_t d;
    vp_idx_t g;
    uint32_t step;
    bool near = false;
    if (t->dim < 2) {
        return -1;
    }
    g = vp_roadmap_cell(t, p->gen, true, a);
    if (g == VP_NONE || walk_blocked(p, g, a, b, tol, &near)) {
        return g == VP_NONE ? -1 : 0;
    }
    d.x = b.x - a.x;
    d.y = b.y - a.y;
    for (step = 0; step < 2u * VP_MAX_GENERATORS; ++step) {
        vp_idx_t start = t->vtri[g], ti = start, next = VP_NONE;
        vp_real texit = VP_REAL_INF;
        uint32_t guard = 0;
        do {
            vp_idx_t h = fan_step(t, g, &ti);
            if (h != VP_VINF) {
                if (walk_blocked(p, h, a, b, tol, &near)) {
                    return 0;
                }
                /* an exit towards h has d.(c_h - c_g) > 0, so h's own walk never exits back to g: no
                 * two cells hand the walk to each other */
                bisector_exit(p, g, h, a, d, &texit, &next);
            }
        } while (ti != start && ++guard < VP_MAX_TRIANGLES);
        if (!(texit < VP_REAL(1.0)) || next == VP_NONE) {
            return near ? -1 : 1; /* b is in g's cell */
        }
        g = next;
    }
    return -1;
}

/* gen_rule against every generator. Cost O(generators). */
static bool segment_scan(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b, vp_real tol)
{
    vp_idx_t g;
    for (g = 0; g < p->n_gen; ++g) {
        if (vp_tri_vstate(&p->tri, g) == VP_TV_UNUSED) {
            continue; /* a free generator slot */
        }
        if (!gen_rule(p, g, a, b, tol)) {
            return false;
        }
    }
    return true;
}

/* Is segment a-b free for the robot: gen_rule against every generator (power mode: walk_free, which
 * answers as the scan does in O(cells crossed), and the scan where it leaves the answer open). */
static bool segment_free(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b)
{
    vp_real tol = clear_tol(p);
    if (p->cfg.diagram == VP_DIAGRAM_POWER) {
        int w = walk_free(p, a, b, tol);
        if (w >= 0) {
            return w == 1;
        }
    }
    return segment_scan(p, a, b, tol);
}

#ifdef VP_WALK_VERIFY
/* Test builds only (tests/unit/test_walk.c): walk_free's answer (1, 0 or -1) and the scan's. */
void vp_planner_segment_check(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b, int *walk, bool *scan);
void vp_planner_segment_check(const vp_planner_t *p, vp_vec2_t a, vp_vec2_t b, int *walk, bool *scan)
{
    vp_real tol = clear_tol(p);
    *walk = p->cfg.diagram == VP_DIAGRAM_POWER ? walk_free(p, a, b, tol) : -1;
    *scan = segment_scan(p, a, b, tol);
}
#endif

/* ---- temporaries of a plan --------------------------------------------------------------------- */

static bool edge_dead(vp_idx_t e, const vp_idx_t *split, vp_idx_t n_split)
{
    vp_idx_t i;
    for (i = 0; i < n_split; ++i) {
        if (split[i] == e) {
            return true;
        }
    }
    return false;
}

/* A point of the running plan (start, goal, a link): recorded so that the plan can give it back. */
static vp_err_t tmp_point(vp_planner_t *p, vp_vec2_t q, uint8_t kind, vp_idx_t *idx)
{
    vp_err_t err;
    if (p->n_tmp_pts >= VP_PLAN_TMP_PTS) {
        return VP_ERR_INTERNAL;
    }
    err = vp_roadmap_add_point(&p->rm, q, kind, idx);
    if (err == VP_OK) {
        p->tmp_pts[p->n_tmp_pts++] = *idx;
    }
    return err;
}

static vp_err_t tmp_edge(vp_planner_t *p, vp_idx_t a, vp_idx_t b, vp_idx_t g0, vp_idx_t g1)
{
    vp_idx_t e;
    vp_err_t err;
    if (a == b) {
        return VP_OK;
    }
    if (p->n_tmp_edges >= VP_PLAN_TMP_EDGES) {
        return VP_ERR_INTERNAL;
    }
    err = vp_roadmap_add_edge(&p->rm, a, b, g0, g1, &e);
    if (err == VP_OK) {
        p->tmp_edges[p->n_tmp_edges++] = e;
    }
    return err;
}

/* Is point i / edge e part of the map (not free, not a temporary of this plan)? */
static bool map_point(const vp_planner_t *p, vp_idx_t i)
{
    uint8_t k = p->rm.kind[i];
    return k != VP_PT_FREE && k != VP_PT_START && k != VP_PT_GOAL && k != VP_PT_LINK && k != VP_PT_MIDPOINT;
}

static bool map_edge(const vp_planner_t *p, vp_idx_t e)
{
    const vp_redge_t *ed = &p->rm.edge[e];
    return ed->a != VP_NONE && map_point(p, ed->a) && map_point(p, ed->b);
}

/* Can a join end on edge e: a live piece of the roadmap as the running plan has it, i.e. an edge of
 * the map that no join split, or a half of a split one (a temporary edge without start or goal; the
 * joins themselves are not roadmap). Slots [0, rm->n_edges): temporaries may sit in any of them. */
static bool join_edge(const vp_planner_t *p, vp_idx_t e, const vp_idx_t *split, vp_idx_t n_split)
{
    const vp_redge_t *ed = &p->rm.edge[e];
    uint8_t ka, kb;
    if (ed->a == VP_NONE || edge_dead(e, split, n_split)) {
        return false;
    }
    ka = p->rm.kind[ed->a];
    kb = p->rm.kind[ed->b];
    return ka != VP_PT_START && ka != VP_PT_GOAL && kb != VP_PT_START && kb != VP_PT_GOAL;
}

/* Put point q (on edge e) into the roadmap: edge e is replaced by its two halves for this plan. */
static vp_err_t split_edge(vp_planner_t *p, vp_idx_t e, vp_vec2_t q, uint8_t kind, vp_idx_t *pt,
                           vp_idx_t *split, vp_idx_t *n_split)
{
    vp_roadmap_t *rm = &p->rm;
    vp_redge_t ed = rm->edge[e];
    vp_err_t err;
    if (*n_split >= VP_PLAN_TMP_SPLITS) {
        return VP_ERR_INTERNAL;
    }
    err = tmp_point(p, q, kind, pt);
    if (err != VP_OK) {
        return err;
    }
    split[(*n_split)++] = e;
    vp_adj_clear(&rm->adj, ed.a, ed.b);
    err = tmp_edge(p, ed.a, *pt, ed.g0, ed.g1);
    if (err == VP_OK) {
        err = tmp_edge(p, *pt, ed.b, ed.g0, ed.g1);
    }
    return err;
}

/* Give back the plan's temporaries, newest first (vp_roadmap_free_*: that restores every slot and
 * free list exactly), and the matrix entries of the map edges it split (a split half was a temporary:
 * its slot is free again). Edges first: a point's edges must be gone before it. */
static void restore_map(vp_planner_t *p, const vp_idx_t *split, vp_idx_t n_split)
{
    vp_roadmap_t *rm = &p->rm;
    vp_idx_t i;
    while (p->n_tmp_edges > 0u) {
        vp_roadmap_free_edge(rm, p->tmp_edges[--p->n_tmp_edges]);
    }
    while (p->n_tmp_pts > 0u) {
        vp_roadmap_free_point(rm, p->tmp_pts[--p->n_tmp_pts]);
    }
    for (i = 0; i < n_split; ++i) {
        vp_idx_t e = split[i];
        if (e < rm->n_edges && map_edge(p, e)) {
            /* cannot fail: split_edge cleared this entry, and freeing the temporaries freed theirs */
            vp_err_t err = vp_adj_set(&rm->adj, rm->edge[e].a, rm->edge[e].b);
            VP_ASSERT(err == VP_OK);
            (void)err;
        }
    }
}

/* The place of join candidate k as cand_less compares it: the ends of its edge (ids from base on are
 * edges: id - base) in the order of their bytes, so whichever way round the edge is stored, or its end
 * point twice (a point, or no candidate). */
static void cand_ends(const vp_roadmap_t *rm, uint32_t base, const vp_cand_t *k, vp_vec2_t *e)
{
    e[0] = k->c;
    e[1] = k->c;
    if (k->id >= base && k->id - base < (uint32_t)rm->n_edges) {
        const vp_redge_t *ed = &rm->edge[k->id - base];
        int swap = memcmp(&rm->pt[ed->b], &rm->pt[ed->a], sizeof(vp_vec2_t)) < 0;
        e[0] = rm->pt[swap ? ed->b : ed->a];
        e[1] = rm->pt[swap ? ed->a : ed->b];
    }
}

/* Join candidates in (distance, end point x, end point y, the candidate's edge ends, slot) order (ids
 * from base on are edge slots + base; the edge ends compared as bytes: any fixed order of the values
 * does). Slots are the last resort: a locally updated roadmap holds its edges in other slots than a
 * fresh build, and distances tie in floating point (a join end on a split edge's half and the foot of
 * the perpendicular on the other half, 1.4e-4 m apart, at the same float distance), so a tie broken by
 * slot made the two maps join differently (regress_join_tie_by_slot). Two edges can hold the same
 * nearest point too: a power edge that lies on a side of the shrunk workspace (two equal circles whose
 * bisector is that side) gives a Voronoi edge and a boundary piece along the same line, cut by the two
 * circles at floats 3e-7 m apart; they tied in distance and end point and the slot chose (fuzz G55,
 * regress_join_tie_overlapping_edges). */
static bool cand_less(const vp_roadmap_t *rm, uint32_t base, const vp_cand_t *a, const vp_cand_t *b)
{
    vp_vec2_t ea[2], eb[2];
    int k;
    if (a->d != b->d) {
        return a->d < b->d;
    }
    if (a->c.x != b->c.x) {
        return a->c.x < b->c.x;
    }
    if (a->c.y != b->c.y) {
        return a->c.y < b->c.y;
    }
    cand_ends(rm, base, a, ea);
    cand_ends(rm, base, b, eb);
    k = memcmp(ea, eb, sizeof ea);
    return k != 0 ? k < 0 : a->id < b->id;
}

/* The point of roadmap edge e nearest to q: *c, at parameter *t in [0, 1] from its end a. */
static void nearest_on_edge(const vp_roadmap_t *rm, vp_idx_t e, vp_vec2_t q, vp_vec2_t *c, vp_real *t)
{
    *c = seg_closest(rm->pt[rm->edge[e].a], rm->pt[rm->edge[e].b], q, t);
}

/* Join point s to roadmap edge e at c (parameter t): to an end when c is one, else through a new
 * point that splits e for this plan. */
static vp_err_t link_at(vp_planner_t *p, vp_idx_t s, vp_idx_t e, vp_vec2_t c, vp_real t, uint8_t kind,
                        vp_idx_t *split, vp_idx_t *n_split)
{
    vp_roadmap_t *rm = &p->rm;
    vp_idx_t m;
    vp_err_t err;
    if (t == VP_REAL(0.0) || dist2(c, rm->pt[rm->edge[e].a]) == VP_REAL(0.0)) {
        return tmp_edge(p, s, rm->edge[e].a, VP_NONE, VP_NONE);
    }
    if (t == VP_REAL(1.0) || dist2(c, rm->pt[rm->edge[e].b]) == VP_REAL(0.0)) {
        return tmp_edge(p, s, rm->edge[e].b, VP_NONE, VP_NONE);
    }
    err = split_edge(p, e, c, kind, &m, split, n_split);
    if (err != VP_OK) {
        return err;
    }
    return tmp_edge(p, s, m, VP_NONE, VP_NONE);
}

/* Is generator a before b in (centre x, centre y, radius) order? */
static bool gen_before(const vp_planner_t *p, vp_idx_t a, vp_idx_t b)
{
    const vp_circle_t *ca = &p->gen[a].c, *cb = &p->gen[b].c;
    if (ca->c.x != cb->c.x) {
        return ca->c.x < cb->c.x;
    }
    if (ca->c.y != cb->c.y) {
        return ca->c.y < cb->c.y;
    }
    return ca->r < cb->r;
}

/* Power mode: lower *tmax to where the ray q + t d leaves the half-plane of g's cell against h
 * (pow_g(x) <= pow_h(x), i.e. 2 (x - c_g).n <= |n|^2 - (w_h - w_g) with n = c_h - c_g). */
static void bisector_exit(const vp_planner_t *p, vp_idx_t g, vp_idx_t h, vp_vec2_t q, vp_vec2_t d, vp_real *tmax,
                          vp_idx_t *exit_g)
{
    vp_vec2_t cg = p->gen[g].c.c, ch = p->gen[h].c.c;
    vp_real nx = ch.x - cg.x, ny = ch.y - cg.y;
    vp_real nd = nx * d.x + ny * d.y;
    if (nd > VP_REAL(0.0)) {
        vp_real rhs = nx * nx + ny * ny - (p->gen[h].c.r * p->gen[h].c.r - p->gen[g].c.r * p->gen[g].c.r);
        vp_real tq = (VP_REAL(0.5) * rhs - ((q.x - cg.x) * nx + (q.y - cg.y) * ny)) / nd;
        /* a ray through a Voronoi vertex leaves by two sides at once: the side against the circle
         * first in (x, y, r) order, not the one the triangulation happens to list first */
        bool tie = tq == *tmax && *exit_g != VP_NONE && gen_before(p, h, *exit_g);
        if (tq < *tmax || tie) {
            *tmax = tq;
            *exit_g = h;
        }
    }
}

/* ---- joining start and goal -------------------------------------------------------------------- */

#ifndef VP_NO_VORONOI_MODE
/* The paper: join the nearest temporary point (Voronoi vertex or roadmap-edge midpoint; here any
 * roadmap point, so that maps without Voronoi vertices still join) by a free segment. Candidates are
 * taken in order of distance; at most VP_JOIN_ATTEMPTS of them. */
static vp_err_t join_voronoi(vp_planner_t *p, vp_idx_t s, vp_idx_t *split, vp_idx_t *n_split)
{
    vp_roadmap_t *rm = &p->rm;
    vp_vec2_t q = rm->pt[s];
    vp_cand_t last;
    uint32_t attempt;
    const uint32_t n_cand = (uint32_t)p->base_pts + (uint32_t)rm->n_edges;
    last.d = -VP_REAL(1.0);
    last.c = q;
    last.id = 0;
    for (attempt = 0; attempt < VP_JOIN_ATTEMPTS && attempt < n_cand; ++attempt) {
        /* next candidate after last in cand_less order; id < base_pts: a point, else base_pts + edge
         * index: that edge's midpoint */
        vp_cand_t best, k;
        best.d = VP_REAL_INF;
        best.c = q;
        best.id = UINT32_MAX;
        for (k.id = 0; k.id < n_cand; ++k.id) {
            if (k.id < p->base_pts) {
                if (!map_point(p, (vp_idx_t)k.id)) {
                    continue;
                }
                k.c = rm->pt[k.id];
            } else {
                vp_idx_t e = (vp_idx_t)(k.id - p->base_pts);
                if (!join_edge(p, e, split, *n_split)) {
                    continue;
                }
                k.c.x = VP_REAL(0.5) * (rm->pt[rm->edge[e].a].x + rm->pt[rm->edge[e].b].x);
                k.c.y = VP_REAL(0.5) * (rm->pt[rm->edge[e].a].y + rm->pt[rm->edge[e].b].y);
            }
            k.d = dist2(q, k.c);
            if (cand_less(rm, p->base_pts, &last, &k) && cand_less(rm, p->base_pts, &k, &best)) { /* the next after last */
                best = k;
            }
        }
        if (best.id == UINT32_MAX) {
            break;
        }
        last = best;
        if (!segment_free(p, q, best.c)) {
            continue;
        }
        if (best.id < p->base_pts) {
            vp_err_t err = tmp_edge(p, s, (vp_idx_t)best.id, VP_NONE, VP_NONE);
            uint32_t i, more = 0;
            /* and every other roadmap point at that very place (a workspace corner or a Voronoi vertex
             * held by points of different edges): the place is the nearest vertex, not one of its slots,
             * which a local update numbers otherwise than a fresh build (fuzz G52: two equal routes round
             * a corner, one from each point there). The same segment: free. */
            for (i = 0; i < p->base_pts && err == VP_OK && more < VP_JOIN_SAME_PLACE; ++i) {
                if (i != best.id && map_point(p, (vp_idx_t)i) && rm->pt[i].x == best.c.x &&
                    rm->pt[i].y == best.c.y) {
                    err = tmp_edge(p, s, (vp_idx_t)i, VP_NONE, VP_NONE);
                    more++;
                }
            }
            return err;
        }
        return link_at(p, s, (vp_idx_t)(best.id - p->base_pts), best.c, VP_REAL(0.5), VP_PT_MIDPOINT, split, n_split);
    }
    return VP_ERR_NO_PATH;
}
#endif

/* Around generator g in the triangulation: the neighbour across triangle *ti's edge after g (VP_VINF
 * on the hull), and *ti moves on to the next triangle of g's fan. */
static vp_idx_t fan_step(const vp_triangulation_t *t, vp_idx_t g, vp_idx_t *ti)
{
    const vp_tri_t *tr = &t->tri[*ti];
    int j = tr->v[0] == g ? 0 : (tr->v[1] == g ? 1 : 2);
    *ti = tr->n[(j + 2) % 3];
    return tr->v[(j + 1) % 3];
}

/* Fallback and general join: the nearest point of any roadmap edge that a free segment reaches,
 * edges taken in order of distance. O(edges) per candidate plus O(generators) per segment check.
 * With reached, only edges whose ends the last search labeled (the part of the roadmap it reached)
 * count, and VP_ERR_NO_PATH says there is none. */
static vp_err_t join_free(vp_planner_t *p, vp_idx_t s, bool reached, vp_idx_t *split, vp_idx_t *n_split)
{
    vp_roadmap_t *rm = &p->rm;
    vp_vec2_t q = rm->pt[s];
    vp_cand_t last;
    uint32_t attempt;
    last.d = -VP_REAL(1.0);
    last.c = q;
    last.id = 0;
    for (attempt = 0; attempt < VP_JOIN_ATTEMPTS; ++attempt) {
        vp_cand_t best, k;
        vp_real best_t = VP_REAL(0.0);
        best.d = VP_REAL_INF;
        best.c = q;
        best.id = UINT32_MAX;
        for (k.id = 0; k.id < rm->n_edges; ++k.id) {
            vp_real t;
            const vp_redge_t *ed = &rm->edge[k.id];
            if (!join_edge(p, (vp_idx_t)k.id, split, *n_split) ||
                (reached && (ed->a >= p->ws.road.search.n || ed->b >= p->ws.road.search.n ||
                             !vp_search_labeled(&p->ws.road.search, ed->a) ||
                             !vp_search_labeled(&p->ws.road.search, ed->b)))) {
                continue;
            }
            nearest_on_edge(rm, (vp_idx_t)k.id, q, &k.c, &t);
            k.d = dist2(q, k.c);
            if (cand_less(rm, 0, &last, &k) && cand_less(rm, 0, &k, &best)) { /* the next after last */
                best = k;
                best_t = t;
            }
        }
        if (best.id == UINT32_MAX) {
            break;
        }
        last = best;
        if (segment_free(p, q, best.c)) {
            return link_at(p, s, (vp_idx_t)best.id, best.c, best_t, VP_PT_LINK, split, n_split);
        }
    }
    return VP_ERR_NO_PATH;
}

/* Power mode: from q straight away from the centre of the circle whose cell holds q, to the boundary of
 * that cell (a Voronoi edge of the cell or the workspace boundary). Inside the cell every point is
 * at least as far (in power) from other circles as from this one, and the power to this one grows
 * along the ray, so the segment cannot enter any circle when q is outside them all. Where that join
 * cannot be made (q in overlapping circles, a rounding corner case) *general is set: the caller then
 * runs join_free (not from here, so that the two frames are never on the stack at once). Out of line:
 * inlined, its frame was in plan_roadmap's below every later join and search (M0+ stack). */
static VP_NOINLINE vp_err_t join_power(vp_planner_t *p, vp_idx_t s, vp_idx_t *split, vp_idx_t *n_split, bool *general)
{
    vp_roadmap_t *rm = &p->rm;
    const vp_triangulation_t *t = &p->tri;
    vp_vec2_t q = rm->pt[s], d, x;
    vp_idx_t g = vp_roadmap_cell(t, p->gen, true, q), exit_g = VP_NONE, e;
    vp_real tmax = VP_REAL_INF, len, best_t = VP_REAL(0.0), tol;
    vp_cand_t best, k;
    if (g == VP_NONE) {
        *general = true;
        return VP_OK;
    }
    d.x = q.x - p->gen[g].c.c.x;
    d.y = q.y - p->gen[g].c.c.y;
    len = VP_SQRT(d.x * d.x + d.y * d.y);
    if (!(len > VP_REAL(0.0))) {
        *general = true;
        return VP_OK;
    }
    d.x /= len;
    d.y /= len;
    /* the workspace */
    if (d.x > VP_REAL(0.0)) tmax = (rm->hi.x - q.x) / d.x;
    if (d.x < VP_REAL(0.0)) tmax = (rm->lo.x - q.x) / d.x;
    if (d.y > VP_REAL(0.0) && (rm->hi.y - q.y) / d.y < tmax) tmax = (rm->hi.y - q.y) / d.y;
    if (d.y < VP_REAL(0.0) && (rm->lo.y - q.y) / d.y < tmax) tmax = (rm->lo.y - q.y) / d.y;
    /* the cell's sides against its neighbours */
    if (t->dim == 2) {
        vp_idx_t start = t->vtri[g], ti = start;
        uint32_t guard = 0;
        do {
            vp_idx_t h = fan_step(t, g, &ti);
            if (h != VP_VINF) {
                bisector_exit(p, g, h, q, d, &tmax, &exit_g);
            }
        } while (ti != start && ++guard < VP_MAX_TRIANGLES);
    } else {
        vp_idx_t i;
        for (i = 0; i < t->n_line; ++i) {
            if (t->line[i] != g) {
                bisector_exit(p, g, t->line[i], q, d, &tmax, &exit_g);
            }
        }
    }
    if (!(tmax >= VP_REAL(0.0))) {
        tmax = VP_REAL(0.0);
    }
    x.x = q.x + tmax * d.x;
    x.y = q.y + tmax * d.y;
    /* the roadmap edge of that cell side nearest to the exit point */
    best.d = VP_REAL_INF;
    best.c = x;
    best.id = UINT32_MAX;
    for (e = 0; e < rm->n_edges; ++e) {
        const vp_redge_t *ed = &rm->edge[e];
        bool match;
        vp_real u;
        if (!join_edge(p, e, split, *n_split)) {
            continue;
        }
        if (exit_g == VP_NONE) {
            match = ed->g1 == VP_NONE && ed->g0 == g;
        } else {
            match = (ed->g0 == g && ed->g1 == exit_g) || (ed->g0 == exit_g && ed->g1 == g);
        }
        if (!match) {
            continue;
        }
        k.id = e;
        nearest_on_edge(rm, e, x, &k.c, &u);
        k.d = dist2(k.c, x);
        if (cand_less(rm, 0, &k, &best)) {
            best = k;
            best_t = u;
        }
    }
    tol = VP_REAL(16.0) * clear_tol(p) + VP_REAL(1e-3) * p->cfg.robot_radius;
    if (best.id != UINT32_MAX && best.d <= tol * tol && segment_free(p, q, best.c)) {
        return link_at(p, s, (vp_idx_t)best.id, best.c, best_t, VP_PT_LINK, split, n_split);
    }
    /* q inside overlapping circles, or a rounding corner case: the general join */
    *general = true;
    return VP_OK;
}

/* ---- shortcut ---------------------------------------------------------------------------------- */

/* String pulling: from each kept point, jump to the farthest later point of the path (looking at most
 * VP_SHORTCUT_WINDOW points ahead) that one free segment reaches. Cost O(n * window) segment checks,
 * each O(generators). */
static void shortcut(const vp_planner_t *p, vp_path_t *out)
{
    vp_idx_t n = out->n, w = 0, cur = 0;
    vp_real len = VP_REAL(0.0);
    uint32_t guard = 0;
    if (n < 3u) {
        return;
    }
    /* out->pts is compacted in place: w is the last kept point, cur its index in the original order
     * (reading never falls behind writing: cur >= w) */
    while (cur + 1u < n && guard++ < VP_MAX_PATH) {
        vp_idx_t far = (vp_idx_t)(cur + 1u), k;
        vp_idx_t last = (n - 1u - cur > VP_SHORTCUT_WINDOW) ? (vp_idx_t)(cur + VP_SHORTCUT_WINDOW) : (vp_idx_t)(n - 1u);
        for (k = last; k > cur + 1u; --k) {
            if (segment_free(p, out->pts[w], out->pts[k])) {
                far = k;
                break;
            }
        }
        len += VP_SQRT(dist2(out->pts[w], out->pts[far]));
        /* keep far right after w; the points between are dropped */
        out->pts[w + 1u] = out->pts[far];
        {
            vp_idx_t shift = (vp_idx_t)(far - (w + 1u)), m;
            if (shift > 0u) {
                for (m = (vp_idx_t)(far + 1u); m < n; ++m) {
                    out->pts[m - shift] = out->pts[m];
                }
                n = (vp_idx_t)(n - shift);
            }
        }
        w++;
        cur = w;
    }
    out->n = n;
    out->length = len;
}

/* ---- public ------------------------------------------------------------------------------------ */

const char *vp_strerror(vp_err_t err)
{
    switch (err) {
    case VP_OK: return "ok";
    case VP_ERR_INVALID: return "invalid value";
    case VP_ERR_CAPACITY: return "capacity exceeded";
    case VP_ERR_NO_PATH: return "no path";
    case VP_ERR_OUTSIDE: return "outside the workspace";
    case VP_ERR_COLLISION: return "in collision with an obstacle";
    case VP_ERR_DUPLICATE: return "duplicate obstacle id";
    case VP_ERR_NOT_FOUND: return "no obstacle with that id";
    case VP_ERR_STATE: return "map not built";
    case VP_ERR_RANGE: return "coordinate out of range";
    case VP_ERR_INTERNAL: return "internal error";
    }
    return "unknown error";
}

void vp_planner_cfg_default(vp_planner_cfg_t *cfg)
{
    VP_ASSERT(cfg != NULL);
    cfg->ws_min.x = VP_REAL(0.0);
    cfg->ws_min.y = VP_REAL(0.0);
    cfg->ws_max.x = VP_REAL(10.0);
    cfg->ws_max.y = VP_REAL(10.0);
    cfg->robot_radius = VP_REAL(0.25);
    cfg->safety = VP_REAL(0.0);
    cfg->diagram = VP_DIAGRAM_POWER;
    cfg->model = VP_MODEL_COVER;
    cfg->tolerance = VP_REAL(0.05);
}

void vp_plan_opts_default(vp_plan_opts_t *opts)
{
    VP_ASSERT(opts != NULL);
    opts->search = VP_SEARCH_IMPROVED;
    opts->shortcut = true;
    opts->count_both = false;
    opts->path = VP_PATH_SHORTEST;
    opts->max_dev = VP_REAL(0.01);
    opts->clearance = VP_REAL(0.0);
}

vp_err_t vp_planner_init(vp_planner_t *p, const vp_planner_cfg_t *cfg)
{
    const vp_real lim = (vp_real)VP_COORD_MAX;
    VP_ASSERT(p != NULL && cfg != NULL);
    p->n_obst = 0;
    p->n_gen = 0;
    p->gen_free = VP_NONE;
    p->built = false;
    p->base_pts = 0;
    p->base_edges = 0;
    p->n_tmp_pts = 0;
    p->n_tmp_edges = 0;
    p->updates_local = 0;
    p->updates_rebuilt = 0;
    id_resize(p, (VP_ID_SLOTS < 33) ? (uint32_t)VP_ID_SLOTS : 33u);
    p->ws_user = VP_WS_NONE; /* the searches make their part of ws ready when they start */
    vp_planner_cfg_default(&p->cfg);
    vp_tri_init(&p->tri, true);
    if (!finite2(cfg->ws_min) || !finite2(cfg->ws_max) || !VP_ISFINITE(cfg->robot_radius) ||
        !VP_ISFINITE(cfg->safety) || !VP_ISFINITE(cfg->tolerance)) {
        return VP_ERR_INVALID;
    }
    if (VP_FABS(cfg->ws_min.x) > lim || VP_FABS(cfg->ws_min.y) > lim || VP_FABS(cfg->ws_max.x) > lim ||
        VP_FABS(cfg->ws_max.y) > lim || cfg->robot_radius > lim || cfg->safety > lim || cfg->tolerance > lim) {
        return VP_ERR_RANGE;
    }
    if (!(cfg->ws_min.x < cfg->ws_max.x && cfg->ws_min.y < cfg->ws_max.y) || !(cfg->robot_radius > VP_REAL(0.0)) ||
        cfg->safety < VP_REAL(0.0) || (cfg->diagram != VP_DIAGRAM_POWER && cfg->diagram != VP_DIAGRAM_VORONOI) ||
        (cfg->model != VP_MODEL_COVER && cfg->model != VP_MODEL_CIRCUMSCRIBED) || cfg->tolerance < VP_REAL(0.0) ||
        (cfg->diagram == VP_DIAGRAM_POWER && cfg->model == VP_MODEL_COVER && !(cfg->tolerance > VP_REAL(0.0)))) {
        return VP_ERR_INVALID;
    }
#ifdef VP_NO_VORONOI_MODE
    if (cfg->diagram != VP_DIAGRAM_POWER) {
        return VP_ERR_INVALID; /* compiled out (vp_config.h) */
    }
#endif
    if (!(cfg->ws_max.x - cfg->ws_min.x > VP_REAL(2.0) * cfg->robot_radius &&
          cfg->ws_max.y - cfg->ws_min.y > VP_REAL(2.0) * cfg->robot_radius)) {
        return VP_ERR_INVALID;
    }
    {
        /* the inflation must have a generator radius on the grid (that of a point obstacle) */
        vp_gen_t probe;
        vp_circle_t zero;
        zero.c.x = VP_REAL(0.0);
        zero.c.y = VP_REAL(0.0);
        zero.r = VP_REAL(0.0);
        p->cfg = *cfg;
        if (gen_fill(p, zero, &probe) != VP_OK) {
            vp_planner_cfg_default(&p->cfg);
            return VP_ERR_RANGE;
        }
    }
    return VP_OK;
}

/* ---- obstacle ids ------------------------------------------------------------------------------- */

static uint32_t id_hash(const vp_planner_t *p, int32_t id)
{
    uint32_t h = (uint32_t)id * 2654435761u;
    return (h ^ (h >> 16)) % p->n_id_slots;
}

/* The table slot holding id, or the empty slot where it would go. */
static uint32_t id_probe(const vp_planner_t *p, int32_t id)
{
    uint32_t i = id_hash(p, id), n;
    for (n = 0; n < p->n_id_slots; ++n) {
        vp_idx_t k = p->id_slot[i];
        if (k == VP_NONE || p->obst[k].id == id) {
            return i;
        }
        i = (i + 1u) % p->n_id_slots;
    }
    return i; /* not reached: the table is never more than half full */
}

/* Slots [0, n) empty and in use (n <= VP_ID_SLOTS), the ids of obst[] entered again: the table grows
 * with the obstacles (never more than half full), so init costs what is used. */
static void id_resize(vp_planner_t *p, uint32_t n)
{
    vp_idx_t k;
    uint32_t i;
    p->n_id_slots = n;
    for (i = 0; i < n; ++i) {
        p->id_slot[i] = VP_NONE;
    }
    for (k = 0; k < p->n_obst; ++k) {
        p->id_slot[id_probe(p, p->obst[k].id)] = k;
    }
}

/* Drop the id at slot i, closing the probe sequence behind it (backward shift). */
static void id_erase(vp_planner_t *p, uint32_t i)
{
    uint32_t j = i, n;
    p->id_slot[i] = VP_NONE;
    for (n = 0; n < p->n_id_slots; ++n) {
        uint32_t home;
        j = (j + 1u) % p->n_id_slots;
        if (p->id_slot[j] == VP_NONE) {
            break;
        }
        home = id_hash(p, p->obst[p->id_slot[j]].id);
        if ((i < j) ? (home <= i || home > j) : (home <= i && home > j)) {
            p->id_slot[i] = p->id_slot[j];
            p->id_slot[j] = VP_NONE;
            i = j;
        }
    }
}

vp_idx_t vp_planner_find_obstacle(const vp_planner_t *p, int32_t id)
{
    VP_ASSERT(p != NULL);
    return p->id_slot[id_probe(p, id)];
}

/* ---- generators and map updates ------------------------------------------------------------------ */

static vp_vec2_t shrunk_lo(const vp_planner_t *p)
{
    vp_vec2_t lo;
    lo.x = p->cfg.ws_min.x + p->cfg.robot_radius;
    lo.y = p->cfg.ws_min.y + p->cfg.robot_radius;
    return lo;
}

static vp_vec2_t shrunk_hi(const vp_planner_t *p)
{
    vp_vec2_t hi;
    hi.x = p->cfg.ws_max.x - p->cfg.robot_radius;
    hi.y = p->cfg.ws_max.y - p->cfg.robot_radius;
    return hi;
}

/* The generator of circumscribed circle c: its centre snapped to the predicate grid, its inflated
 * radius rounded up to a grid value r_g with weight w = r_g^2 (power mode) — exactly the values the
 * predicates decide on — and gn->c the circle of those values in metres, which every construction
 * (Voronoi vertices, bisectors, cuts, joins) uses. So that its clearance is never less than the true
 * circle's, gn->c holds the true inflated circle (centre c.c, radius c.r + robot radius + safety):
 * its radius is at least that plus the snapping distance |c.c - gn->c.c| (bounded by |dx| + |dy|, each
 * difference exact: the two values are within a grid step) plus relative rounding slack.
 * VP_ERR_RANGE when the inflated circle is beyond VP_COORD_MAX (then *gn is unspecified). */
static vp_err_t gen_fill(const vp_planner_t *p, vp_circle_t c, vp_gen_t *gn)
{
    vp_real r, dx, dy;
    int32_t rg;
    vp_err_t err;
    gn->w = 0;
    err = vp_grid_from_real(c.c.x, &gn->g.x);
    if (err == VP_OK) {
        err = vp_grid_from_real(c.c.y, &gn->g.y);
    }
    if (err != VP_OK) {
        return err;
    }
    gn->c.c.x = vp_grid_to_real(gn->g.x);
    gn->c.c.y = vp_grid_to_real(gn->g.y);
    dx = VP_FABS(c.c.x - gn->c.c.x);
    dy = VP_FABS(c.c.y - gn->c.c.y);
    r = c.r + p->cfg.robot_radius + p->cfg.safety;
    r = (r + dx + dy) * (VP_REAL(1.0) + VP_REL_SLACK) + VP_GRID_STEP;
    if (!(r <= (vp_real)VP_COORD_MAX)) {
        return VP_ERR_RANGE;
    }
    err = vp_grid_from_real(r, &rg); /* to nearest: >= r - half a step, the step above covers that */
    if (err != VP_OK) {
        return err;
    }
    gn->c.r = vp_grid_to_real(rg);
    if (gn->c.r > (vp_real)VP_COORD_MAX) {
        return VP_ERR_RANGE;
    }
    if (p->cfg.diagram == VP_DIAGRAM_POWER) {
        /* gn->c.r * 2^VP_GRID_BITS is an integer (a grid value, rounded to vp_real at most to a coarser
         * integer), so w is exactly the square of the radius the constructions use */
        err = vp_grid_weight(gn->c.r, &gn->w);
    }
    return err;
}

static vp_err_t gen_set(vp_planner_t *p, vp_idx_t g, vp_circle_t c)
{
    return gen_fill(p, c, &p->gen[g]);
}

/* Bring the roadmap up to date with the triangulation's change log: locally when the log allows it,
 * else by building the roadmap again. */
static vp_err_t apply_log(vp_planner_t *p)
{
    vp_err_t err = VP_ERR_STATE;
    if (!p->tri.log_full && p->tri.dim == 2) {
        err = vp_roadmap_update(&p->rm, &p->tri, p->gen, p->n_gen);
        if (err == VP_OK) {
            p->updates_local++;
        }
    }
    if (err != VP_OK) {
        err = vp_roadmap_build(&p->rm, &p->tri, p->gen, p->n_gen, shrunk_lo(p), shrunk_hi(p), true);
        p->updates_rebuilt++;
    }
    return err;
}

static vp_idx_t gen_alloc(vp_planner_t *p)
{
    vp_idx_t g = p->gen_free;
    if (g != VP_NONE) {
        p->gen_free = p->gen_next[g];
        return g;
    }
    if (p->n_gen >= VP_MAX_GENERATORS) {
        return VP_NONE;
    }
    return p->n_gen++;
}

static void gen_release(vp_planner_t *p, vp_idx_t g)
{
    p->gen_next[g] = p->gen_free;
    p->gen_free = g;
}

/* Take obstacle i out of its generator's member list. */
static void member_unlink(vp_planner_t *p, vp_idx_t i)
{
    vp_idx_t g = p->obst_gen[i];
    vp_idx_t *link;
    uint32_t guard = 0;
    if (g == VP_NONE) {
        return;
    }
    link = &p->gen_first[g];
    while (*link != VP_NONE && guard++ < VP_MAX_OBSTACLES) {
        if (*link == i) {
            *link = p->obst_next[i];
            break;
        }
        link = &p->obst_next[*link];
    }
    p->obst_gen[i] = VP_NONE;
}

/* Obstacle i joins generator g's member list, which is kept in decreasing obstacle index: the order a
 * build makes (it links obstacles 0, 1, ... at the head), so that a local merge lists a generator's
 * obstacles as a fresh build does (the shortest path's margin rule reads them in order: fuzz G34, G19;
 * regress_member_order_local_merge). O(members). */
static void member_link(vp_planner_t *p, vp_idx_t i, vp_idx_t g)
{
    vp_idx_t *link = &p->gen_first[g];
    uint32_t guard = 0;
    p->obst_gen[i] = g;
    while (*link != VP_NONE && *link > i && guard++ < VP_MAX_OBSTACLES) {
        link = &p->obst_next[*link];
    }
    p->obst_next[i] = *link;
    *link = i;
}

/* Obstacle i leaves the array (and its generator's members): the last one takes its place. Power mode:
 * i's generators are gone already (obst_gen[i] == VP_NONE, or the map is not built); the last obstacle's
 * generators are told its new index. */
static void obst_drop(vp_planner_t *p, vp_idx_t i)
{
    vp_idx_t last = (vp_idx_t)(p->n_obst - 1u);
    if (p->cfg.diagram == VP_DIAGRAM_POWER) {
        id_erase(p, id_probe(p, p->obst[i].id));
        if (i != last) {
            vp_idx_t g;
            uint32_t guard = 0;
            p->obst[i] = p->obst[last];
            p->ocirc[i] = p->ocirc[last];
            p->obst_gen[i] = p->built ? p->obst_gen[last] : VP_NONE;
            p->obst_next[i] = VP_NONE;
            for (g = p->obst_gen[i]; g != VP_NONE && g < p->n_gen && guard++ < VP_MAX_GENERATORS; g = p->gen_next[g]) {
                p->gen_first[g] = i;
                p->gen_obst[g] = i;
            }
            p->id_slot[id_probe(p, p->obst[i].id)] = i;
        }
        p->n_obst = last;
        return;
    }
    member_unlink(p, i);
    id_erase(p, id_probe(p, p->obst[i].id));
    if (i != last) {
        vp_idx_t g = p->obst_gen[last];
        member_unlink(p, last);
        p->obst[i] = p->obst[last];
        p->ocirc[i] = p->ocirc[last];
        p->obst_gen[i] = VP_NONE;
        if (g != VP_NONE) {
            member_link(p, i, g);
            if (p->cfg.diagram == VP_DIAGRAM_POWER) {
                p->gen_obst[g] = i;
            }
        }
        p->id_slot[id_probe(p, p->obst[i].id)] = i;
    }
    p->n_obst = last;
}

#ifndef VP_NO_VORONOI_MODE
/* ---- voronoi mode: local merge -------------------------------------------------------------------- */

/* Absorb into the group every generator whose merged circle the merge rule joins with the merged
 * circle m (not inflated; infl the robot radius + safety): vp_circles_touch on m and the generator's
 * merged circle as the merge computed it (p->gmerged[h]), the very test of vp_merge_circles, so that the
 * update joins exactly what a build
 * joins (fuzz G51: a test on the generator's grid circle, whose radius sums round otherwise, kept apart
 * in float two circles a build merges). A search over the triangulation from the generator nearest to
 * m's centre, through generators whose grid centre is within r_m + inflation + rmax of it (they induce
 * a connected part of the Delaunay graph; a generator the rule joins is within it: its grid circle holds
 * its inflated merged circle grown by the snapping distance). Returns how many it found. */
static VP_NOINLINE vp_idx_t absorb_overlaps(vp_planner_t *p, const vp_circle_t *m, vp_real infl, vp_idx_t *n_g,
                                            vp_idx_t *n_gone)
{
    const vp_triangulation_t *t = &p->tri;
    vp_idx_t start = vp_roadmap_cell(t, p->gen, false, m->c), qh = 0, qt = 0, found = 0;
    vp_real lim = m->r + infl + p->rmax;
    vp_idx_t *queue = p->ws.upd.scratch;
    lim = lim * lim * VP_REAL(1.0001);
    if (start == VP_NONE) {
        return 0;
    }
    if (++p->gseen_stamp == 0u) {
        memset(p->gseen, 0, sizeof(p->gseen));
        p->gseen_stamp = 1u;
    }
    p->gseen[start] = p->gseen_stamp;
    queue[qt++] = start;
    while (qh < qt) {
        vp_idx_t h = queue[qh++], k;
        vp_real dx = p->gen[h].c.c.x - m->c.x, dy = p->gen[h].c.c.y - m->c.y, d2 = dx * dx + dy * dy;
        bool gone_already = false;
        if (d2 > lim && h != start) {
            continue;
        }
        for (k = 0; k < *n_gone; ++k) {
            gone_already = gone_already || p->ws.upd.gone[k] == h;
        }
        if (!gone_already && vp_circles_touch(m, &p->gmerged[h], infl)) {
            vp_idx_t o;
            uint32_t guard = 0;
            p->ws.upd.gone[(*n_gone)++] = h;
            for (o = p->gen_first[h]; o != VP_NONE && guard++ < VP_MAX_OBSTACLES; o = p->obst_next[o]) {
                p->ws.upd.mobst[(*n_g)++] = o;
            }
            found++;
        }
        /* walk on through the neighbours */
        if (t->dim == 2) {
            vp_idx_t s0 = t->vtri[h], ti = s0;
            uint32_t guard = 0;
            do {
                const vp_tri_t *tr = &t->tri[ti];
                int j = tr->v[0] == h ? 0 : (tr->v[1] == h ? 1 : 2);
                vp_idx_t x = tr->v[(j + 1) % 3];
                if (x != VP_VINF && vp_tri_vstate(t, x) == VP_TV_ACTIVE && p->gseen[x] != p->gseen_stamp &&
                    qt < 2u * VP_MAX_OBSTACLES) {
                    p->gseen[x] = p->gseen_stamp;
                    queue[qt++] = x;
                }
                ti = tr->n[(j + 2) % 3];
            } while (ti != s0 && ++guard < VP_MAX_TRIANGLES);
        } else {
            vp_idx_t i;
            for (i = 0; i < t->n_line; ++i) {
                vp_idx_t x = t->line[i];
                if (p->gseen[x] != p->gseen_stamp && qt < 2u * VP_MAX_OBSTACLES) {
                    p->gseen[x] = p->gseen_stamp;
                    queue[qt++] = x;
                }
            }
        }
    }
    return found;
}

/* Voronoi mode, built map: obstacles mobst[0..n_g) (without a generator) and generators gone[0..n_gone)
 * (already absorbed, their members in mobst) are merged again until no merged circle overlaps another
 * generator; then the gone generators leave the triangulation, the merged ones enter it (each keeps its
 * merged circle in p->gmerged[g], as a build leaves them), and the roadmap is updated. On
 * VP_ERR_CAPACITY the caller rebuilds the previous map. */
static vp_err_t voronoi_update(vp_planner_t *p, vp_idx_t n_g, vp_idx_t n_gone)
{
    vp_real infl = p->cfg.robot_radius + p->cfg.safety;
    vp_idx_t n_out = 0, k, n_born = 0;
    uint32_t round;
    vp_err_t err = VP_OK;
    for (round = 0; round <= VP_MAX_GENERATORS; ++round) {
        vp_idx_t found = 0;
        for (k = 0; k < n_g; ++k) {
            p->ws.upd.mcirc[k] = p->ocirc[p->ws.upd.mobst[k]];
        }
        err = vp_merge_circles(p->ws.upd.mcirc, n_g, infl, p->ws.upd.merged, &n_out, p->ws.upd.mgroup,
                               p->ws.upd.scratch);
        if (err != VP_OK) {
            return err;
        }
        for (k = 0; k < n_out; ++k) {
            found = (vp_idx_t)(found + absorb_overlaps(p, &p->ws.upd.merged[k], infl, &n_g, &n_gone));
        }
        if (found == 0u) {
            break;
        }
    }
    vp_tri_log_reset(&p->tri);
    for (k = 0; k < n_gone && err == VP_OK; ++k) {
        vp_idx_t g = p->ws.upd.gone[k];
        err = vp_tri_remove(&p->tri, g);
        while (p->gen_first[g] != VP_NONE) {
            member_unlink(p, p->gen_first[g]);
        }
        gen_release(p, g);
    }
    for (k = 0; k < n_g; ++k) {
        p->obst_gen[p->ws.upd.mobst[k]] = VP_NONE;
    }
    for (k = 0; k < n_out && err == VP_OK; ++k) {
        vp_idx_t g = gen_alloc(p), o;
        if (g == VP_NONE) {
            return VP_ERR_CAPACITY;
        }
        p->gen_first[g] = VP_NONE;
        p->gmerged[g] = p->ws.upd.merged[k];
        err = gen_set(p, g, p->ws.upd.merged[k]);
        if (err == VP_OK) {
            err = vp_tri_insert(&p->tri, g, p->gen[g].g, p->gen[g].w);
        }
        if (p->gen[g].c.r > p->rmax) {
            p->rmax = p->gen[g].c.r;
        }
        for (o = 0; o < n_g; ++o) {
            if (p->ws.upd.mgroup[o] == k) {
                member_link(p, p->ws.upd.mobst[o], g);
            }
        }
        p->ws.upd.born[n_born++] = g;
    }
    if (err != VP_OK) {
        return err;
    }
    err = vp_roadmap_update_cells(&p->rm, &p->tri, p->gen, p->ws.upd.gone, n_gone, p->ws.upd.born, n_born, p->rmax);
    if (err == VP_ERR_STATE) {
        err = vp_roadmap_build(&p->rm, &p->tri, p->gen, p->n_gen, shrunk_lo(p), shrunk_hi(p), false);
        p->updates_rebuilt++;
    } else if (err == VP_OK) {
        p->updates_local++;
    }
    return err;
}

/* After a voronoi update that failed with err: build the map of the obstacles in the table again;
 * err passed on when it is VP_ERR_CAPACITY or VP_ERR_RANGE (documented refusals), else VP_ERR_INTERNAL. */
static VP_NOINLINE vp_err_t voronoi_rebuild(vp_planner_t *p, vp_err_t err)
{
    if (vp_planner_build(p) != VP_OK) {
        return VP_ERR_INTERNAL;
    }
    return (err == VP_ERR_CAPACITY || err == VP_ERR_RANGE) ? err : VP_ERR_INTERNAL;
}
#endif /* VP_NO_VORONOI_MODE */

/* ---- power mode: an obstacle's k generators -------------------------------------------------------- */

/* Does obstacle i become its cover (else its circumscribed circle)? Power mode only: voronoi mode merges
 * overlapping circles, which would merge a cover back into one circle. */
static bool cover_model(const vp_planner_t *p)
{
    return p->cfg.diagram == VP_DIAGRAM_POWER && p->cfg.model == VP_MODEL_COVER;
}

/* A lower bound of the circles any cover of obstacle i within the tolerance t needs (0 for a circle):
 * the shape S is convex, so a point farther than t beyond the line of one of its sides is farther than t
 * from S; a cover circle (radius rho <= R + t, R the circumscribed radius: it lies within t of S) thus
 * reaches at most t beyond that line and covers a chord of it at most 2 sqrt(2 rho t) long. Every point
 * of the longest straight side (length L: a polygon's side, a wall's length) is covered, so at least
 * L / (2 sqrt(2 (R + t) t)) circles; computed with 1/2 of slack for the rounding. O(vertices). */
static vp_real cover_lower_bound(const vp_planner_t *p, vp_idx_t i)
{
    const vp_obstacle_t *ob = &p->obst[i];
    vp_real t = p->cfg.tolerance, lmax = VP_REAL(0.0), c;
    uint8_t k, n = ob->n_verts <= VP_MAX_POLY_VERTS ? ob->n_verts : (uint8_t)VP_MAX_POLY_VERTS;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        return VP_REAL(0.0);
    }
    for (k = 0; k < n; ++k) {
        vp_real l = VP_SQRT(dist2(ob->verts[k], ob->verts[(uint8_t)(k + 1u) < n ? (uint8_t)(k + 1u) : 0u]));
        if (ob->shape != VP_SHAPE_POLYGON) {
            l = VP_SQRT(dist2(ob->verts[0], ob->verts[1]));
        }
        if (l > lmax) {
            lmax = l;
        }
    }
    c = VP_REAL(2.0) * VP_SQRT(VP_REAL(2.0) * (p->ocirc[i].r + t) * t);
    return c > VP_REAL(0.0) ? VP_REAL(0.5) * lmax / c : VP_REAL(0.0);
}

/* Every circle of the cover in p->ws.upd.merged[0..n) makes a generator (gen_fill: its centre on the
 * predicate grid, its inflated radius within VP_COORD_MAX). A cover reaches up to the tolerance beyond
 * the shape and so beyond the circumscribed circle that vp_planner_add_obstacle checked: a shape at
 * the edge of the range was accepted by the add and refused by the build (fuzz api_f, float, a triangle
 * at x = -29999.97 with the tolerance 0.4: regress_cover_beyond_coord_max). */
static bool cover_on_grid(const vp_planner_t *p, size_t n)
{
    size_t j;
    for (j = 0; j < n; j++) {
        vp_gen_t probe;
        if (gen_fill(p, p->ws.upd.merged[j], &probe) != VP_OK) {
            return false;
        }
    }
    return true;
}

/* The circles obstacle i stands for in the map, into p->ws.upd.merged[0..*k): its cover within the
 * tolerance (vp_cover), or its circumscribed circle (the circumscribed model, or a shape vp_cover refuses
 * as out of range for the tolerance). VP_ERR_CAPACITY when more than cap (*k then says how many). Out of
 * line: vp_cover's frame stays out of the update's call chain. */
static VP_NOINLINE vp_err_t obst_circles(vp_planner_t *p, vp_idx_t i, vp_idx_t cap, vp_idx_t *k)
{
    size_t n = 0;
    vp_err_t err;
    if (!cover_model(p)) {
        *k = 1;
        if (cap < 1u) {
            return VP_ERR_CAPACITY;
        }
        p->ws.upd.merged[0] = p->ocirc[i];
        return VP_OK;
    }
    if (cover_lower_bound(p, i) > (vp_real)cap) {
        *k = cap; /* at least cap + 1: vp_cover would count them all first (seconds for kilometres) */
        return VP_ERR_CAPACITY;
    }
    /* always at the generator capacity, not at what is left (cap): vp_cover stops once it needs more
     * circles than it may write, and a cover that fits is the same for every capacity at least its
     * size, so a build (obstacles in turn, less and less left) and a local add make the same cover */
    err = vp_cover(&p->obst[i], p->cfg.tolerance, p->ws.upd.merged, (size_t)VP_MAX_GENERATORS, &n);
    if (err == VP_OK && n > (size_t)cap) {
        err = VP_ERR_CAPACITY;
    }
    if (err == VP_OK && !cover_on_grid(p, n)) {
        err = VP_ERR_RANGE; /* regress_cover_beyond_coord_max */
    }
    if (err == VP_ERR_RANGE) {
        /* a shape too large for the tolerance in vp_real (kilometres at 0.05 m in float) or needing more
         * than 2^20 slabs, or a cover with a circle beyond VP_COORD_MAX (the cover reaches up to the
         * tolerance past the shape; the circumscribed circle was checked when the obstacle was added): it
         * stands as its circumscribed circle, which contains it (safe; the tolerance's completeness does
         * not hold beside it) */
        *k = 1;
        if (cap < 1u) {
            return VP_ERR_CAPACITY;
        }
        p->ws.upd.merged[0] = p->ocirc[i];
        return VP_OK;
    }
    *k = n < (size_t)VP_MAX_GENERATORS ? (vp_idx_t)n : (vp_idx_t)VP_MAX_GENERATORS;
    if (err == VP_OK && n == 0u) {
        err = VP_ERR_INTERNAL; /* vp_cover gives at least one circle */
    }
    return err;
}

/* Generator g (in use) stands for obstacle i: the head of i's list of generators. */
static void gen_own(vp_planner_t *p, vp_idx_t g, vp_idx_t i)
{
    p->gen_first[g] = i;
    p->gen_obst[g] = i;
    p->gen_next[g] = p->obst_gen[i];
    p->obst_gen[i] = g;
}

/* Undo a partial power_add (insert) or power_remove (!insert) of obstacle i: the first n generators of
 * its list leave (insert) or enter again (!insert) the triangulation; after an insert, they are released
 * and i has no generator. If the triangulation had changed (n > 0), the roadmap is built again from it
 * (the previous map: it fitted before). Returns VP_OK, or VP_ERR_INTERNAL (the map is then not built). */
static vp_err_t tri_undo(vp_planner_t *p, vp_idx_t i, vp_idx_t n, bool insert)
{
    vp_idx_t g = p->obst_gen[i], k;
    vp_err_t err = VP_OK, e;
    for (k = 0; k < n && g != VP_NONE; ++k) {
        vp_idx_t next = p->gen_next[g];
        e = insert ? vp_tri_remove(&p->tri, g) : vp_tri_insert(&p->tri, g, p->gen[g].g, p->gen[g].w);
        if (e != VP_OK) {
            err = VP_ERR_INTERNAL;
        }
        g = next;
    }
    if (insert) {
        uint32_t guard = 0;
        g = p->obst_gen[i];
        while (g != VP_NONE && guard++ < VP_MAX_GENERATORS) {
            vp_idx_t next = p->gen_next[g];
            gen_release(p, g);
            g = next;
        }
        p->obst_gen[i] = VP_NONE;
    }
    if (n > 0u && err == VP_OK) {
        err = vp_roadmap_build(&p->rm, &p->tri, p->gen, p->n_gen, shrunk_lo(p), shrunk_hi(p), true);
        err = err == VP_OK ? VP_OK : VP_ERR_INTERNAL;
    }
    if (err != VP_OK) {
        p->built = false;
    }
    return err;
}

/* Power mode, built map: obstacle i (in the table, no generator) gets generators for its circles
 * p->ws.upd.merged[0..k), which enter the triangulation, and the roadmap is updated once from the change log
 * of all k (locally when the log allows it). On any error the map is put back as it was (tri_undo) and
 * i has no generator: VP_ERR_CAPACITY (generator slots, triangles, roadmap), VP_ERR_RANGE; or
 * VP_ERR_INTERNAL (not built). Cost O(k + the changed region). */
static VP_NOINLINE vp_err_t power_add(vp_planner_t *p, vp_idx_t i, vp_idx_t k)
{
    vp_idx_t j, n_in = 0;
    vp_err_t err = VP_OK, e;
    p->obst_gen[i] = VP_NONE;
    p->obst_next[i] = VP_NONE;
    vp_tri_log_reset(&p->tri);
    for (j = 0; j < k && err == VP_OK; ++j) {
        vp_idx_t g = gen_alloc(p);
        if (g == VP_NONE) {
            err = VP_ERR_CAPACITY;
            break;
        }
        err = gen_set(p, g, p->ws.upd.merged[j]);
        if (err == VP_OK) {
            err = vp_tri_insert(&p->tri, g, p->gen[g].g, p->gen[g].w);
        }
        if (err != VP_OK) {
            gen_release(p, g); /* a failed insertion changes nothing */
            break;
        }
        gen_own(p, g, i);
        n_in++;
    }
    if (err == VP_OK) {
        err = apply_log(p);
        if (err == VP_OK) {
            return VP_OK;
        }
    }
    e = tri_undo(p, i, n_in, true);
    return e == VP_OK ? err : e;
}

/* Power mode, built map: obstacle i's generators leave the triangulation and the roadmap is updated
 * once; on VP_OK they are released (i has none). On error the map is put back as it was (tri_undo):
 * VP_ERR_CAPACITY (hidden circles that do not fit back, roadmap), or VP_ERR_INTERNAL (not built). */
static VP_NOINLINE vp_err_t power_remove(vp_planner_t *p, vp_idx_t i)
{
    vp_idx_t g = p->obst_gen[i], n_out = 0;
    vp_err_t err = VP_OK, e;
    uint32_t guard = 0;
    vp_tri_log_reset(&p->tri);
    while (g != VP_NONE && guard++ < VP_MAX_GENERATORS) {
        err = vp_tri_remove(&p->tri, g);
        if (err != VP_OK) {
            break;
        }
        n_out++;
        g = p->gen_next[g];
    }
    if (err == VP_OK) {
        err = apply_log(p);
    }
    if (err == VP_OK) {
        g = p->obst_gen[i];
        guard = 0;
        while (g != VP_NONE && guard++ < VP_MAX_GENERATORS) {
            vp_idx_t next = p->gen_next[g];
            gen_release(p, g);
            g = next;
        }
        p->obst_gen[i] = VP_NONE;
        return VP_OK;
    }
    e = tri_undo(p, i, n_out, false);
    return e == VP_OK ? err : e;
}

/* Check obstacle ob and put it into the obstacle table as obstacle *i (no generator yet). Out of line:
 * its probe generator must not sit in the frame of vp_planner_add_obstacle, which goes on to the
 * deepest call chain of the library (voronoi_update; the 1 KiB stack budget, tools/budget). */
static VP_NOINLINE vp_err_t obst_put(vp_planner_t *p, const vp_obstacle_t *ob, vp_idx_t *i)
{
    vp_err_t err;
    uint32_t slot;
    err = vp_obstacle_check(ob);
    if (err != VP_OK) {
        return err;
    }
    {
        /* its inflated circle must be a generator on the grid (in voronoi mode a merged circle can
         * still be larger: the build or update then says VP_ERR_RANGE) */
        vp_gen_t probe;
        err = gen_fill(p, vp_obstacle_circle(ob), &probe);
        if (err != VP_OK) {
            return err;
        }
    }
    slot = id_probe(p, ob->id);
    if (p->id_slot[slot] != VP_NONE) {
        return VP_ERR_DUPLICATE;
    }
    if (p->n_obst >= VP_MAX_OBSTACLES) {
        return VP_ERR_CAPACITY;
    }
    if (2u * ((uint32_t)p->n_obst + 1u) >= p->n_id_slots && p->n_id_slots < (uint32_t)VP_ID_SLOTS) {
        uint32_t n = 4u * ((uint32_t)p->n_obst + 1u) + 1u;
        id_resize(p, n < (uint32_t)VP_ID_SLOTS ? n : (uint32_t)VP_ID_SLOTS);
        slot = id_probe(p, ob->id);
    }
    *i = p->n_obst;
    p->obst[*i] = *ob;
    p->ocirc[*i] = vp_obstacle_circle(ob);
    p->obst_gen[*i] = VP_NONE;
    p->id_slot[slot] = *i;
    p->n_obst++;
    return VP_OK;
}

vp_err_t vp_planner_add_obstacle(vp_planner_t *p, const vp_obstacle_t *ob)
{
    vp_err_t err;
    vp_idx_t i, g;
    VP_ASSERT(p != NULL && ob != NULL);
    p->ws_user = VP_WS_NONE; /* the change's scratch (ws.upd) takes the searches' memory */
    err = obst_put(p, ob, &i);
    if (err != VP_OK || !p->built) {
        return err;
    }
#ifndef VP_NO_VORONOI_MODE
    if (p->cfg.diagram == VP_DIAGRAM_VORONOI) {
        p->ws.upd.mobst[0] = i;
        err = voronoi_update(p, 1, 0);
        if (err != VP_OK) {
            /* put back the map as it was: a full build from the previous obstacles */
            obst_drop(p, i);
            return voronoi_rebuild(p, err);
        }
        return VP_OK;
    }
#endif
    p->obst_gen[i] = VP_NONE;
    err = obst_circles(p, i, (vp_idx_t)VP_MAX_GENERATORS, &g);
    if (err == VP_OK) {
        err = power_add(p, i, g);
    }
    if (err != VP_OK) {
        obst_drop(p, i); /* its generators are gone again (power_add) */
    }
    return err;
}

vp_err_t vp_planner_remove_obstacle(vp_planner_t *p, int32_t id)
{
    vp_idx_t i, g;
    vp_err_t err;
    VP_ASSERT(p != NULL);
    p->ws_user = VP_WS_NONE; /* the change's scratch (ws.upd) takes the searches' memory */
    i = vp_planner_find_obstacle(p, id);
    if (i == VP_NONE) {
        return VP_ERR_NOT_FOUND;
    }
    if (!p->built) {
        obst_drop(p, i);
        return VP_OK;
    }
#ifndef VP_NO_VORONOI_MODE
    if (p->cfg.diagram == VP_DIAGRAM_VORONOI) {
        vp_idx_t n_g = 0, o;
        uint32_t guard = 0;
        g = p->obst_gen[i];
        member_unlink(p, i); /* out of its group; the update reads only the obstacles in mobst */
        for (o = p->gen_first[g]; o != VP_NONE && guard++ < VP_MAX_OBSTACLES; o = p->obst_next[o]) {
            p->ws.upd.mobst[n_g++] = o;
        }
        p->ws.upd.gone[0] = g;
        err = voronoi_update(p, n_g, 1);
        if (err != VP_OK) {
            p->built = false; /* the obstacle is still in the table: build the previous map */
            return voronoi_rebuild(p, err);
        }
        obst_drop(p, i); /* only now: it may move the last obstacle into slot i */
        return VP_OK;
    }
#endif
    (void)g;
    err = power_remove(p, i);
    if (err == VP_OK) {
        obst_drop(p, i);
    }
    return err;
}

vp_err_t vp_planner_build(vp_planner_t *p)
{
    vp_real infl;
    vp_idx_t i;
    vp_err_t err = VP_OK;
    bool weighted;
    const vp_circle_t *circ;
    VP_ASSERT(p != NULL);
    p->ws_user = VP_WS_NONE; /* the build's scratch (ws.upd) takes the searches' memory */
    p->built = false;
    infl = p->cfg.robot_radius + p->cfg.safety;
    weighted = p->cfg.diagram == VP_DIAGRAM_POWER;
    p->gen_free = VP_NONE;
    circ = p->ocirc;
    vp_tri_init(&p->tri, weighted);
    if (weighted) {
        /* power mode: obstacle i's k circles are the next k generator slots, staged in that order */
        p->n_gen = 0;
        for (i = 0; i < p->n_obst && err == VP_OK; ++i) {
            vp_idx_t k = 0, j;
            p->obst_gen[i] = VP_NONE;
            p->obst_next[i] = VP_NONE;
            err = obst_circles(p, i, (vp_idx_t)(VP_MAX_GENERATORS - p->n_gen), &k);
            for (j = 0; j < k && err == VP_OK; ++j) {
                vp_idx_t g = p->n_gen++;
                err = gen_set(p, g, p->ws.upd.merged[j]);
                if (err == VP_OK) {
                    err = vp_tri_stage(&p->tri, g, p->gen[g].g, p->gen[g].w);
                }
                gen_own(p, g, i);
            }
        }
    } else {
#ifndef VP_NO_VORONOI_MODE
        /* each generator keeps its merged circle (gmerged): a local update tests the merge rule on it */
        err = vp_merge_circles(p->ocirc, p->n_obst, infl, p->gmerged, &p->n_gen, p->obst_gen, p->ws.upd.scratch);
        if (err != VP_OK) {
            return err;
        }
        circ = p->gmerged;
#else
        (void)infl;
        return VP_ERR_STATE; /* init refuses voronoi mode in this build */
#endif
    }
    for (i = 0; i < p->n_gen && err == VP_OK && !weighted; ++i) {
        err = gen_set(p, i, circ[i]);
        if (err == VP_OK) {
            err = vp_tri_stage(&p->tri, i, p->gen[i].g, p->gen[i].w);
        }
    }
    if (err == VP_OK) {
        err = vp_tri_insert_all(&p->tri, (vp_idx_t)p->n_gen);
    }
#ifndef VP_NO_VORONOI_MODE
    p->rmax = VP_REAL(0.0);
#endif
    for (i = 0; i < p->n_gen && !weighted; ++i) {
        p->gen_first[i] = VP_NONE;
#ifndef VP_NO_VORONOI_MODE
        if (p->gen[i].c.r > p->rmax) {
            p->rmax = p->gen[i].c.r;
        }
#endif
    }
    for (i = 0; i < p->n_obst && !weighted; ++i) {
        vp_idx_t g = p->obst_gen[i];
        p->obst_gen[i] = VP_NONE;
        member_link(p, i, g);
    }
    if (err == VP_OK) {
        err = vp_roadmap_build(&p->rm, &p->tri, p->gen, p->n_gen, shrunk_lo(p), shrunk_hi(p), weighted);
    }
    if (err != VP_OK) {
        return err;
    }
    p->built = true;
    return VP_OK;
}

vp_err_t vp_planner_check_position(const vp_planner_t *p, vp_vec2_t q, int32_t *obstacle_id)
{
    vp_idx_t i;
    VP_ASSERT(p != NULL);
    if (!finite2(q)) {
        return VP_ERR_INVALID;
    }
    if (q.x < p->cfg.ws_min.x + p->cfg.robot_radius || q.x > p->cfg.ws_max.x - p->cfg.robot_radius ||
        q.y < p->cfg.ws_min.y + p->cfg.robot_radius || q.y > p->cfg.ws_max.y - p->cfg.robot_radius) {
        return VP_ERR_OUTSIDE;
    }
    for (i = 0; i < p->n_obst; ++i) {
        if (vp_obstacle_distance(&p->obst[i], q) < p->cfg.robot_radius) {
            if (obstacle_id != NULL) {
                *obstacle_id = p->obst[i].id;
            }
            return VP_ERR_COLLISION;
        }
    }
    return VP_OK;
}

/* The roadmap path (the paper's; string-pulled when do_shortcut). */
/* The roadmap search of the running plan from s_pt to g_pt (the selected kind, and the other one first
 * with count_both, whose path must be the same): the counters into out, the route into ws.road.route. */
static vp_err_t search_route(vp_planner_t *p, const vp_plan_opts_t *opts, vp_idx_t s_pt, vp_idx_t g_pt,
                             vp_path_t *out, vp_idx_t *n_route_out)
{
    vp_roadmap_t *rm = &p->rm;
    vp_idx_t n_route = 0;
    vp_err_t err = VP_OK;
    {
        vp_search_kind_t other = opts->search == VP_SEARCH_IMPROVED ? VP_SEARCH_CLASSICAL : VP_SEARCH_IMPROVED;
        out->path_points = rm->n_pts;
        if (opts->count_both) {
            /* the other search first, on the same matrix; its path must be the same */
            err = vp_search_run(other, &rm->adj, rm->pt, s_pt, g_pt, &p->ws.road.search);
            if (err == VP_OK || err == VP_ERR_NO_PATH) {
                if (other == VP_SEARCH_CLASSICAL) {
                    out->evals_classical = p->ws.road.search.evaluations;
                } else {
                    out->evals_improved = p->ws.road.search.evaluations;
                }
                if (err == VP_OK) {
                    err = vp_search_path(&p->ws.road.search, s_pt, g_pt, p->ws.road.route, VP_MAX_POINTS,
                                         &n_route);
                }
                if (err == VP_ERR_NO_PATH) {
                    err = VP_OK; /* decided by the selected search below */
                    n_route = 0;
                }
            }
        }
    }
    if (err == VP_OK) {
        vp_idx_t n_first = n_route;
        err = vp_search_run(opts->search, &rm->adj, rm->pt, s_pt, g_pt, &p->ws.road.search);
        if (opts->search == VP_SEARCH_CLASSICAL) {
            out->evals_classical = p->ws.road.search.evaluations;
        } else {
            out->evals_improved = p->ws.road.search.evaluations;
        }
        if (err == VP_OK && opts->count_both) {
            /* the two searches agree point for point, or something is wrong */
            vp_idx_t k = 0, cur = g_pt;
            uint32_t guard = 0;
            if (n_first == 0u) {
                err = VP_ERR_INTERNAL;
            }
            while (err == VP_OK && guard++ < VP_MAX_POINTS) {
                if (k >= n_first || p->ws.road.route[n_first - 1u - k] != cur) {
                    err = VP_ERR_INTERNAL;
                    break;
                }
                k++;
                if (cur == s_pt) {
                    break;
                }
                cur = p->ws.road.search.prev[cur];
            }
            if (err == VP_OK && k != n_first) {
                err = VP_ERR_INTERNAL;
            }
        }
        if (err == VP_OK) {
            err = vp_search_path(&p->ws.road.search, s_pt, g_pt, p->ws.road.route, VP_MAX_POINTS,
                                 &n_route);
        }
    }
    *n_route_out = n_route;
    return err;
}

static vp_err_t plan_roadmap(vp_planner_t *p, vp_vec2_t start, vp_vec2_t goal, const vp_plan_opts_t *opts,
                             bool do_shortcut, vp_path_t *out)
{
    vp_roadmap_t *rm = &p->rm;
    vp_idx_t split[VP_PLAN_TMP_SPLITS];
    vp_idx_t n_split = 0, s_pt = VP_NONE, g_pt = VP_NONE, n_route = 0, i;
    vp_err_t err;
    bool searched = false;
    VP_ASSERT(p != NULL && opts != NULL && out != NULL);
    out->n = 0;
    out->n_raw = 0;
    out->length = VP_REAL(0.0);
    out->length_raw = VP_REAL(0.0);
    out->path_points = 0;
    out->evals_classical = 0;
    out->evals_improved = 0;
    if (!p->built) {
        return VP_ERR_STATE;
    }
    err = vp_planner_check_position(p, start, NULL);
    if (err == VP_OK) {
        err = vp_planner_check_position(p, goal, NULL);
    }
    if (err != VP_OK) {
        return err;
    }
    if (p->ws_user != VP_WS_ROAD) {
        vp_search_init(&p->ws.road.search); /* the shortest-path search used the memory since */
        p->ws_user = VP_WS_ROAD;
    }
    p->base_pts = rm->n_pts;
    p->base_edges = rm->n_edges;
    p->n_tmp_pts = 0;
    p->n_tmp_edges = 0;
    err = tmp_point(p, start, VP_PT_START, &s_pt);
    if (err == VP_OK) {
        err = tmp_point(p, goal, VP_PT_GOAL, &g_pt);
    }
    if (err == VP_OK) {
        bool same = dist2(start, goal) == VP_REAL(0.0);
        if (same) {
            err = tmp_edge(p, s_pt, g_pt, VP_NONE, VP_NONE);
        } else if (p->cfg.diagram == VP_DIAGRAM_POWER) {
            /* the join that cannot collide, plus the nearest free one (often shorter: the radial join
             * can lead past a goal and back); Dijkstra takes whichever is better */
            int k;
            for (k = 0; k < 2 && err == VP_OK; ++k) {
                vp_idx_t q = k == 0 ? s_pt : g_pt;
                bool general = false;
                err = join_power(p, q, split, &n_split, &general);
                if (err == VP_OK && general) {
                    err = join_free(p, q, false, split, &n_split);
                }
                if (err == VP_OK) {
                    (void)join_free(p, q, false, split, &n_split);
                }
            }
        } else {
#ifndef VP_NO_VORONOI_MODE
            err = join_voronoi(p, s_pt, split, &n_split);
            if (err == VP_OK) {
                err = join_voronoi(p, g_pt, split, &n_split);
            }
#else
            err = VP_ERR_STATE; /* init refuses voronoi mode in this build */
#endif
        }
    }
    if (err == VP_OK) {
        err = search_route(p, opts, s_pt, g_pt, out, &n_route);
        searched = err == VP_ERR_NO_PATH;
    }
    if (searched) {
        /* only after a search of this plan: its labels are what join_free(reached) reads (a join that
         * failed leaves the last plan's labels, of another map state) */
        /* The joins ended where the roadmap does not connect start and goal; a start or goal in a
         * margin can still reach the other's part of the roadmap by a free segment (every join of a goal
         * in a margin can end in a pocket that circles close, regress_margin_goal_pocket_joins): one
         * more join of the goal into the part the search reached from the start, then one of the start
         * into the part a search from the goal reaches. */
        vp_err_t e2 = join_free(p, g_pt, true, split, &n_split);
        if (e2 == VP_OK) {
            err = search_route(p, opts, s_pt, g_pt, out, &n_route);
        } else if (e2 != VP_ERR_NO_PATH) {
            err = e2;
        }
        if (err == VP_ERR_NO_PATH) {
            e2 = vp_search_run(VP_SEARCH_IMPROVED, &rm->adj, rm->pt, g_pt, s_pt, &p->ws.road.search);
            if (e2 == VP_ERR_NO_PATH) {
                e2 = join_free(p, s_pt, true, split, &n_split);
                if (e2 == VP_OK) {
                    err = search_route(p, opts, s_pt, g_pt, out, &n_route);
                } else if (e2 != VP_ERR_NO_PATH) {
                    err = e2;
                }
            } else if (e2 != VP_OK) {
                err = e2;
            }
        }
    }
    if (err == VP_OK && n_route > VP_MAX_PATH) {
        err = VP_ERR_CAPACITY;
    }
    if (err == VP_OK) {
        /* Steps of length 0 are no path points: a Voronoi vertex of k cocircular generators is the k - 2
         * points of its triangles, linked by edges of length 0 along the triangulation's diagonals,
         * which depend on the order of the updates; listing every point passed gave a locally updated
         * map a path of one point more than a fresh build's (fuzz G9). Start and goal stay. */
        vp_real len = VP_REAL(0.0);
        vp_idx_t n = 0;
        for (i = 0; i < n_route; ++i) {
            vp_vec2_t q = rm->pt[p->ws.road.route[i]];
            if (n > 0u && out->pts[n - 1u].x == q.x && out->pts[n - 1u].y == q.y) {
                if (n > 1u) {
                    n--; /* q replaces the point it repeats */
                } else if (i + 1u < n_route) {
                    continue; /* the start stays */
                }
            } else if (n > 0u) {
                len += VP_SQRT(dist2(out->pts[n - 1u], q));
            }
            out->pts[n++] = q;
        }
        n_route = n;
        out->n = n_route;
        out->n_raw = n_route;
        out->length = len;
        out->length_raw = len;
        if (do_shortcut) {
            shortcut(p, out);
        }
    }
    if (err == VP_ERR_NO_PATH && segment_free(p, start, goal)) {
        /* The roadmap holds no path, but the straight segment keeps the clearance rule: it is the path.
         * A start or goal in a margin may have every join end in a pocket of the roadmap that circles
         * close, while the segment leaves the margin elsewhere (regress_margin_goal_pocket_straight_free).
         * The searches' counters stay those of the roadmap. */
        out->pts[0] = start;
        out->pts[1] = goal;
        out->n = 2;
        out->n_raw = 2;
        out->length = VP_SQRT(dist2(start, goal));
        out->length_raw = out->length;
        err = VP_OK;
    }
    restore_map(p, split, n_split);
    if (err != VP_OK) {
        out->n = 0;
    }
    return err;
}

/* Tag of the disc of obstacle o's own inflated circle (voronoi mode) in the shortest-path search: the
 * generators' discs are tagged with their index. */
#define VP_TAG_OBST ((vp_idx_t)VP_MAX_GENERATORS)
VP_STATIC_ASSERT((uint32_t)VP_MAX_GENERATORS + VP_MAX_OBSTACLES < VP_NONE, sp_tags_fit);

/* The outward normal of shape ob at its point nearest q, appended to u[n] (if q is within its margin,
 * robot radius + safety, and n < cap); the new count. A move from q along v with v . u >= 0 never comes
 * closer to the shape (the distance to a convex set is convex along a line, its derivative at q is
 * v . u). q is outside the shape (its clearance is at least the robot radius). O(vertices). */
static uint8_t shape_away(const vp_planner_t *p, const vp_obstacle_t *ob, vp_vec2_t q, vp_vec2_t *u, uint8_t n,
                          uint8_t cap, bool any)
{
    vp_real tol = clear_tol(p), best = VP_REAL_INF, l;
    vp_vec2_t nq = q;
    uint8_t k;
    if (n >= cap || (!any && !(vp_obstacle_distance(ob, q) < p->cfg.robot_radius + p->cfg.safety + tol))) {
        return n;
    }
    if (ob->shape == VP_SHAPE_CIRCLE) {
        nq = ob->circle.c;
        best = VP_REAL(0.0);
    }
    for (k = 0; ob->shape != VP_SHAPE_CIRCLE && k < ob->n_verts && k < VP_MAX_POLY_VERTS; ++k) {
        vp_vec2_t a = ob->verts[k], b = ob->verts[k + 1u < ob->n_verts ? k + 1u : 0u], m;
        vp_real dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy, t = VP_REAL(0.0);
        if (l2 > VP_REAL(0.0)) {
            t = ((q.x - a.x) * dx + (q.y - a.y) * dy) / l2;
            t = t < VP_REAL(0.0) ? VP_REAL(0.0) : (t > VP_REAL(1.0) ? VP_REAL(1.0) : t);
        }
        m.x = a.x + t * dx;
        m.y = a.y + t * dy;
        if (dist2(m, q) < best) {
            best = dist2(m, q);
            nq = m;
        }
    }
    l = VP_SQRT(dist2(q, nq));
    if (!(l > VP_REAL(0.0)) || !(best < VP_REAL_INF)) {
        return n;
    }
    u[n].x = (q.x - nq.x) / l;
    u[n].y = (q.y - nq.y) / l;
    return (uint8_t)(n + 1u);
}

/* vp_path's margin rule (vp_path_set_margin): the cone and the rule of the true shapes a disc stands for
 * (a generator's obstacles, or one obstacle in voronoi mode). */
static uint8_t sp_away(const void *ctx, vp_idx_t tag, vp_vec2_t q, vp_vec2_t *u, uint8_t cap)
{
    const vp_planner_t *p = (const vp_planner_t *)ctx;
    uint8_t n = 0;
    vp_idx_t o;
    uint32_t guard = 0;
    vp_idx_t near = VP_NONE;
    vp_real dn = VP_REAL_INF, d;
    if (tag >= VP_TAG_OBST) {
        return tag - VP_TAG_OBST < p->n_obst ? shape_away(p, &p->obst[tag - VP_TAG_OBST], q, u, 0, cap, true) : 0u;
    }
    for (o = p->gen_first[tag]; o != VP_NONE && guard++ < VP_MAX_OBSTACLES; o = p->obst_next[o]) {
        n = shape_away(p, &p->obst[o], q, u, n, cap, false);
        d = vp_obstacle_distance(&p->obst[o], q);
        if (d < dn) {
            dn = d;
            near = o;
        }
    }
    if (n == 0u && near != VP_NONE) {
        /* q is in the circle but beyond every shape's margin: the nearest shape's cone (narrower than
         * the rule needs, but its edges are moves that keep the clearance q has) */
        n = shape_away(p, &p->obst[near], q, u, 0, cap, true);
    }
    return n;
}

static bool sp_seg(const void *ctx, vp_idx_t tag, vp_vec2_t a, vp_vec2_t b)
{
    const vp_planner_t *p = (const vp_planner_t *)ctx;
    vp_real tol = clear_tol(p);
    vp_idx_t o;
    uint32_t guard = 0;
    if (tag >= VP_TAG_OBST) {
        return tag - VP_TAG_OBST < p->n_obst && shape_rule(p, &p->obst[tag - VP_TAG_OBST], a, b, tol);
    }
    for (o = p->gen_first[tag]; o != VP_NONE && guard++ < VP_MAX_OBSTACLES; o = p->obst_next[o]) {
        if (!shape_rule(p, &p->obst[o], a, b, tol)) {
            return false;
        }
    }
    return true;
}

/* The shortest path (vp_path.h) around the circles the planner holds, each grown by extra. Power mode:
 * the generators, centred where the predicates saw them (the grid point), with a radius grown by the
 * snapping distance so that it still contains the true inflated circle; voronoi mode: the merged
 * circles and each obstacle's own inflated circle (leaving a merged circle can pass one of them). */
static vp_err_t plan_shortest(vp_planner_t *p, vp_vec2_t start, vp_vec2_t goal, vp_real extra, vp_real max_dev,
                              vp_path_t *out)
{
    vp_path_ws_t *ws = &p->ws.path;
    vp_real infl = p->cfg.robot_radius + p->cfg.safety;
    vp_idx_t g;
    vp_err_t err = VP_OK;
    if (p->ws_user != VP_WS_PATH) {
        vp_path_init(ws); /* the roadmap search used the memory since */
        p->ws_user = VP_WS_PATH;
    }
    vp_path_reset(ws, shrunk_lo(p), shrunk_hi(p));
    vp_path_set_margin(ws, sp_away, sp_seg, p);
    for (g = 0; g < p->n_gen && err == VP_OK; ++g) {
        vp_circle_t c;
        vp_real dx, dy;
        if (vp_tri_vstate(&p->tri, g) == VP_TV_UNUSED) {
            continue; /* a free generator slot */
        }
        c.c.x = vp_grid_to_real(p->gen[g].g.x);
        c.c.y = vp_grid_to_real(p->gen[g].g.y);
        dx = c.c.x - p->gen[g].c.c.x;
        dy = c.c.y - p->gen[g].c.c.y;
        c.r = (p->gen[g].c.r + VP_SQRT(dx * dx + dy * dy) + extra) * (VP_REAL(1.0) + VP_REAL(2.0) * VP_CLEAR_EPS);
        err = vp_path_add_disc_tag(ws, c, g);
    }
#ifndef VP_NO_VORONOI_MODE
    if (p->cfg.diagram == VP_DIAGRAM_VORONOI) {
        for (g = 0; g < p->n_obst && err == VP_OK; ++g) {
            vp_circle_t c = p->ocirc[g];
            c.r += infl + extra;
            err = vp_path_add_disc_tag(ws, c, (vp_idx_t)(VP_TAG_OBST + g));
        }
    }
#else
    (void)infl;
#endif
    if (err == VP_OK) {
        err = vp_path_shortest(ws, start, goal, max_dev, out->pts, VP_MAX_PATH, &out->n, &out->length_exact,
                               &out->length);
    }
    return err;
}

vp_err_t vp_planner_plan(vp_planner_t *p, vp_vec2_t start, vp_vec2_t goal, const vp_plan_opts_t *opts,
                         vp_path_t *out)
{
    vp_path_kind_t kind;
    vp_err_t err;
    VP_ASSERT(p != NULL && opts != NULL && out != NULL);
    kind = opts->shortcut ? opts->path : VP_PATH_ROADMAP;
    out->kind = kind;
    out->roadmap_run = false;
    out->clearance_fallback = false;
    out->length_exact = VP_REAL(0.0);
    if (kind != VP_PATH_SHORTEST) {
        if (kind != VP_PATH_SHORTCUT && kind != VP_PATH_ROADMAP) {
            out->n = 0;
            return VP_ERR_INVALID;
        }
        err = plan_roadmap(p, start, goal, opts, kind == VP_PATH_SHORTCUT, out);
        out->roadmap_run = err == VP_OK || err == VP_ERR_NO_PATH;
        out->length_exact = out->length;
        return err;
    }
    if (!(opts->max_dev > VP_REAL(0.0)) || !VP_ISFINITE(opts->max_dev) || !(opts->clearance >= VP_REAL(0.0)) ||
        !VP_ISFINITE(opts->clearance)) {
        out->n = 0;
        return VP_ERR_INVALID;
    }
    if (opts->count_both) {
        /* the roadmap search as well, for its counters (Table 1) and the roadmap path's length */
        err = plan_roadmap(p, start, goal, opts, false, out);
        if (err != VP_OK && err != VP_ERR_NO_PATH) {
            return err;
        }
        out->roadmap_run = true;
    } else {
        out->n = 0;
        out->n_raw = 0;
        out->length = VP_REAL(0.0);
        out->length_raw = VP_REAL(0.0);
        out->path_points = 0;
        out->evals_classical = 0;
        out->evals_improved = 0;
        if (!p->built) {
            return VP_ERR_STATE;
        }
        err = vp_planner_check_position(p, start, NULL);
        if (err == VP_OK) {
            err = vp_planner_check_position(p, goal, NULL);
        }
        if (err != VP_OK) {
            return err;
        }
    }
    err = plan_shortest(p, start, goal, opts->clearance, opts->max_dev, out);
    if (err == VP_ERR_NO_PATH && opts->clearance > VP_REAL(0.0)) {
        err = plan_shortest(p, start, goal, VP_REAL(0.0), opts->max_dev, out);
        out->clearance_fallback = err == VP_OK;
    }
    if (err == VP_ERR_CAPACITY || err == VP_ERR_NO_PATH) {
        /* the search ran out of nodes (VP_MAX_PATH_NODES; a map without a path exhausts them), or found
         * none (its graph is not complete when start or goal lies in a margin ruled by true shapes, see
         * vp_path.c): the roadmap (complete in power mode) decides, and its string-pulled path is
         * returned, said so by out->kind */
        err = plan_roadmap(p, start, goal, opts, true, out);
        out->roadmap_run = err == VP_OK || err == VP_ERR_NO_PATH;
        out->kind = VP_PATH_SHORTCUT;
        out->length_exact = out->length;
    }
    if (err != VP_OK) {
        out->n = 0;
    }
    return err;
}
