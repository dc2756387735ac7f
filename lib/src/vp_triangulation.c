/* vp_triangulation.c: see include/voroplan/vp_triangulation.h
 *
 * Incremental Delaunay / regular triangulation with ghost triangles (one symbolic vertex VP_VINF closes
 * the hull) and Bowyer-Watson insertion. Every decision is an exact predicate of vp_predicates.h; there is
 * no floating point in this file. All scratch lives in vp_triangulation_t: no recursion, no heap, every
 * loop bounded by a capacity.
 *
 * Conventions. A triangle (v0, v1, v2) is counter-clockwise; n[i] lies across the edge opposite v[i],
 * i.e. across the directed edge v[i+1] -> v[i+2]. A ghost (a, b, VP_VINF), in any rotation, has the
 * outside of the hull to the left of a -> b; the finite triangle across holds that edge as b -> a.
 * Two triangles sharing an edge hold it in opposite directions.
 *
 * Removal (vp_tri_remove) fills the polygon left by a vertex's star by ear elimination: an ear is cut
 * when no vertex of the polygon is in conflict with it (nor lies on it while on its circle / plane).
 * Every edge of the polygon is an edge of the triangulation without the vertex, so a conflict from
 * outside the polygon would have to cross one of them, which a convex lifted surface forbids: checking
 * the polygon's vertices is enough, and an accepted ear is a triangle of the result. VP_VINF takes part
 * like any vertex (ghost ears use the half-plane test). Hidden vertices are kept in per-triangle lists
 * (the triangle containing them), maintained by every cavity and every fill, so that a removal re-inserts
 * exactly the hidden vertices of the star it destroys: no other can be uncovered.
 */
#include "voroplan/voroplan.h"
#include "vp_filter.h"

/* ---- local constants ------------------------------------------------------------------------- */
#define VP_MARK_CAVITY ((uint8_t)1)  /* mark[]: triangle is in the cavity */
#define VP_MARK_OUTSIDE ((uint8_t)2) /* mark[]: triangle was tested and is not in conflict */
#define VP_LINK_INNER VP_VINF        /* link[]: vertex of the cavity that is not on its boundary */
#define VP_LINK_INF ((uint32_t)VP_MAX_GENERATORS) /* link[] index of VP_VINF */
#define VP_LINK_PLANNED ((vp_idx_t)(VP_VINF - 1u)) /* link[]: inner vertex whose new triangle is planned */
#define VP_LINK_HOLE ((vp_idx_t)0) /* link[]: vertex of the polygon of a removal */
#define VP_WEIGHT_LIMIT ((int64_t)1 << 62)
#define VP_RNG_SEED 0x2545F491u
#define VP_BND_CAP ((uint32_t)VP_MAX_TRIANGLES + 4u)

VP_STATIC_ASSERT((uint32_t)VP_MAX_TRIANGLES + 4u < (uint32_t)VP_VINF - 1u, tri_scratch_fits_index);

static const uint8_t vp_next3[3] = {1u, 2u, 0u};
static const uint8_t vp_prev3[3] = {2u, 0u, 1u};

/* ---- helpers: declarations ------------------------------------------------------------------- */
static bool vp_same_point(vp_ipoint_t a, vp_ipoint_t b);
static uint32_t vp_l1(int32_t a, int32_t b);
static uint32_t vp_link_index(vp_idx_t v);
static uint32_t vp_index_in(const vp_tri_t *tr, vp_idx_t v);
static uint32_t vp_inf_index(const vp_tri_t *tr);
static uint32_t vp_edge_ending(const vp_tri_t *tr, vp_idx_t u);
static bool vp_slot_live(const vp_triangulation_t *t, vp_idx_t s);
static uint32_t vp_coin3(vp_triangulation_t *t);
static bool vp_conflict(const vp_triangulation_t *t, const vp_tri_t *tr, vp_ipoint_t p, int64_t w);
static bool vp_contains(const vp_triangulation_t *t, const vp_tri_t *tr, vp_ipoint_t p);
static int vp_side(const vp_triangulation_t *t, const vp_idx_t *v, vp_ipoint_t p, int64_t w);
static bool vp_on_closed(const vp_triangulation_t *t, const vp_idx_t *v, vp_ipoint_t p);
static void vp_hide(vp_triangulation_t *t, vp_idx_t v);
static void vp_forget(vp_triangulation_t *t, vp_idx_t v);
static void vp_hid_attach(vp_triangulation_t *t, vp_idx_t h, vp_idx_t s);
static void vp_hid_detach(vp_triangulation_t *t, vp_idx_t h);
static vp_idx_t vp_hid_take(vp_triangulation_t *t, vp_idx_t s, vp_idx_t *head, vp_idx_t *tail);

static uint32_t vp_slots_available(const vp_triangulation_t *t, uint32_t need);
static vp_idx_t vp_slot_alloc(vp_triangulation_t *t);
static void vp_log_dead(vp_triangulation_t *t, vp_idx_t s);
static void vp_log_new(vp_triangulation_t *t, vp_idx_t s);
static void vp_slot_free(vp_triangulation_t *t, vp_idx_t s);
static void vp_tri_set(vp_triangulation_t *t, vp_idx_t s, vp_idx_t a, vp_idx_t b, vp_idx_t c, vp_idx_t n0,
                       vp_idx_t n1, vp_idx_t n2);

static int vp_line_cmp(const vp_triangulation_t *t, uint32_t i, vp_ipoint_t p);
static uint32_t vp_line_search(const vp_triangulation_t *t, vp_ipoint_t p);
static bool vp_line_dominated(const vp_triangulation_t *t, uint32_t i);
static void vp_line_remove(vp_triangulation_t *t, uint32_t i);
static void vp_line_prune(vp_triangulation_t *t, uint32_t i);
static vp_err_t vp_line_insert(vp_triangulation_t *t, vp_idx_t v);
static vp_err_t vp_lift_to_2d(vp_triangulation_t *t, vp_idx_t v);
static vp_err_t vp_insert_any(vp_triangulation_t *t, vp_idx_t v);

static vp_err_t vp_scan(const vp_triangulation_t *t, vp_ipoint_t p, vp_idx_t *out);
static vp_err_t vp_walk(vp_triangulation_t *t, vp_ipoint_t p, vp_idx_t *out);
static void vp_jump(vp_triangulation_t *t, vp_ipoint_t p);

static vp_err_t vp_cavity_grow(vp_triangulation_t *t, vp_idx_t seed, vp_ipoint_t p, int64_t w, uint32_t *nc,
                               uint32_t *nb);
static void vp_cavity_unlink(vp_triangulation_t *t, uint32_t nc);
static vp_err_t vp_cavity_check(vp_triangulation_t *t, vp_ipoint_t p, uint32_t nc, uint32_t nb, uint32_t *nk);
static vp_idx_t vp_star_find(const vp_triangulation_t *t, vp_ipoint_t p, uint32_t nb, vp_ipoint_t q);
static vp_err_t vp_cavity_plan_hidden(vp_triangulation_t *t, vp_ipoint_t p, uint32_t nc, uint32_t nb, uint32_t n);
static void vp_cavity_fill(vp_triangulation_t *t, vp_idx_t v, uint32_t nc, uint32_t nb, uint32_t nk);
static vp_err_t vp_insert_2d(vp_triangulation_t *t, vp_idx_t v);

static vp_err_t vp_remove_line(vp_triangulation_t *t, vp_idx_t v);
static void vp_hole_unmark(vp_triangulation_t *t, uint32_t m);
static vp_err_t vp_star_collect(vp_triangulation_t *t, vp_idx_t v, uint32_t *pd, uint32_t *pnfin);
static bool vp_hole_collinear(const vp_triangulation_t *t, uint32_t d);
static vp_idx_t vp_ear_blocker(const vp_triangulation_t *t, uint32_t m, uint32_t ia, uint32_t ib, uint32_t ic);
static vp_err_t vp_ear_plan(vp_triangulation_t *t, uint32_t d);
static vp_idx_t vp_hole_commit(vp_triangulation_t *t, vp_idx_t v, uint32_t d);
static vp_err_t vp_remove_rebuild(vp_triangulation_t *t, vp_idx_t v, uint32_t d, uint32_t hidden);
static vp_err_t vp_remove_2d(vp_triangulation_t *t, vp_idx_t v);

static void vp_brio_order(vp_triangulation_t *t, vp_idx_t *o, uint32_t n);
static void vp_dup_canonical(vp_triangulation_t *t, vp_idx_t n);

static bool vp_ring_walk(const vp_triangulation_t *t, vp_idx_t v, vp_idx_t start, vp_idx_t *out, uint32_t cap,
                         uint32_t *count, vp_idx_t *after_inf);
static bool vp_check_slots(const vp_triangulation_t *t);
static bool vp_check_vertices(const vp_triangulation_t *t);
static bool vp_check_line(const vp_triangulation_t *t);
static bool vp_check_triangle(const vp_triangulation_t *t, vp_idx_t s);
static bool vp_check_hull(const vp_triangulation_t *t, uint32_t n_ghosts);
static bool vp_check_rings(const vp_triangulation_t *t);
static bool vp_check_hidden_2d(const vp_triangulation_t *t);
static bool vp_check_hidden_lists(const vp_triangulation_t *t);
static bool vp_check_2d(const vp_triangulation_t *t);

/* ---- small helpers --------------------------------------------------------------------------- */
static bool vp_same_point(vp_ipoint_t a, vp_ipoint_t b) { return a.x == b.x && a.y == b.y; }

/* |a - b| of two grid coordinates (below 2^32) */
static uint32_t vp_l1(int32_t a, int32_t b)
{
    int64_t d = (int64_t)a - b;
    return (uint32_t)((d < 0) ? -d : d);
}

/* Index into link[] of a vertex (VP_VINF maps to the extra last entry). */
static uint32_t vp_link_index(vp_idx_t v) { return (v == VP_VINF) ? VP_LINK_INF : (uint32_t)v; }

/* Position 0..2 of vertex v in the triangle, 3 if absent. */
static uint32_t vp_index_in(const vp_tri_t *tr, vp_idx_t v)
{
#if VP_HAVE_INT128
    /* 64-bit hosts: the first match by arithmetic rather than a branch on the position (random in a
     * star: a loop that exits there is mispredicted about once a call) */
    uint32_t n0 = (uint32_t)(tr->v[0] != v), n1 = (uint32_t)(tr->v[1] != v), n2 = (uint32_t)(tr->v[2] != v);
    return n0 * (1u + n1 * (1u + n2)); /* 0 if v[0] = v, else 1 if v[1] = v, else 2 if v[2] = v, else 3 */
#else
    /* Cortex-M: short pipelines, little or no prediction; the loop is fewer instructions */
    uint32_t i;
    for (i = 0; i < 3u && tr->v[i] != v; ++i) {
    }
    return i;
#endif
}

/* The index j of the edge of tr that ends at its vertex u: v[prev3[j]] = u (0..2; any value when u is
 * not in tr, which the caller's check of the edge then rejects). On 64-bit hosts without a branch on the
 * random position (a triangle's vertices are distinct, so at most one test holds). */
static uint32_t vp_edge_ending(const vp_tri_t *tr, vp_idx_t u)
{
#if VP_HAVE_INT128
    return vp_next3[(uint32_t)(tr->v[1] == u) + 2u * (uint32_t)(tr->v[2] == u)];
#else
    return vp_next3[vp_index_in(tr, u) % 3u];
#endif
}

/* Position of VP_VINF, 3 if finite: by a loop (most triangles are finite: three predicted tests). */
static uint32_t vp_inf_index(const vp_tri_t *tr)
{
#if VP_HAVE_INT128
    uint32_t i;
    for (i = 0; i < 3u && tr->v[i] != VP_VINF; ++i) {
    }
    return i;
#else
    return vp_index_in(tr, VP_VINF); /* the same loop */
#endif
}

static bool vp_slot_live(const vp_triangulation_t *t, vp_idx_t s)
{
    return s < t->n_slots && vp_tri_live(&t->tri[s]);
}

/* The walk's coin: a 32-bit LCG, high bits taken, 0..2. */
static uint32_t vp_coin3(vp_triangulation_t *t)
{
    t->rng = t->rng * 1664525u + 1013904223u;
    return (t->rng >> 16) % 3u;
}

/* The conflict test of the weighted point (p, w) against the triangle (a, b, c) = v[0..2],
 * counter-clockwise, at most one of them VP_VINF: +1 in conflict, 0 on it, -1 not. Finite: inside the
 * circumcircle / below the lifted plane. Ghost (a, b, INF): outside edge a->b, or on its line and in
 * conflict with the segment in one dimension (unweighted: strictly between a and b). */
static int vp_side(const vp_triangulation_t *t, const vp_idx_t *v, vp_ipoint_t p, int64_t w)
{
    const vp_tvert_t *x, *y;
    vp_idx_t a = v[0], b = v[1], c = v[2];
    int o;
    if (a != VP_VINF && b != VP_VINF && c != VP_VINF) {
        const vp_tvert_t *z = &t->vert[c];
        x = &t->vert[a];
        y = &t->vert[b];
#if VP_PRED_FILTER == 1
        /* the double filter inline (vp_filter.h), the exact test only when it is uncertain: this is the
         * test a build runs most (about ten per insertion). Hosts only: on the Cortex-M4F (float filter)
         * two inline copies cost 1.5 KB of flash, so it calls the public tests there */
        if (t->weighted) {
            o = vp_ft_weighted(&x->p, x->w, &y->p, y->w, &z->p, z->w, &p, w);
            return (o != 0) ? o : vp_power_test_exact(x->p, x->w, y->p, y->w, z->p, z->w, p, w);
        }
        o = vp_ft_unweighted(&x->p, &y->p, &z->p, &p);
        return (o != 0) ? o : vp_incircle_exact(x->p, y->p, z->p, p);
#else
        if (t->weighted) {
            return vp_power_test(x->p, x->w, y->p, y->w, z->p, z->w, p, w);
        }
        return vp_incircle(x->p, y->p, z->p, p);
#endif
    }
    /* the finite edge, in the triangle's cyclic order after VP_VINF */
    x = &t->vert[(a == VP_VINF) ? b : (b == VP_VINF) ? c : a];
    y = &t->vert[(a == VP_VINF) ? c : (b == VP_VINF) ? a : b];
    o = vp_orient_inline(x->p, y->p, p);
    if (o != 0) {
        return o;
    }
    return vp_power_test1d(x->p, x->w, y->p, y->w, p, w);
}

/* Is the weighted point (p, w) in conflict with the live triangle? (vp_side > 0) */
static bool vp_conflict(const vp_triangulation_t *t, const vp_tri_t *tr, vp_ipoint_t p, int64_t w)
{
    return vp_side(t, tr->v, p, w) > 0;
}

/* vp_conflict as the cavity's growth asks it (the test a build runs most, about ten per insertion). On
 * hosts (double filter), for a finite triangle: the in-circle / power filter inline and the exact test
 * only when it is uncertain, without vp_side's call and dispatch. Elsewhere, and for ghosts,
 * vp_conflict itself (on the Cortex-M4F an inline copy would cost flash). */
static inline bool vp_grow_conflict(const vp_triangulation_t *t, const vp_tri_t *tr, vp_ipoint_t p, int64_t w)
{
#if VP_PRED_FILTER == 1
    vp_idx_t a = tr->v[0], b = tr->v[1], c = tr->v[2];
    bool finite = a != VP_VINF && b != VP_VINF && c != VP_VINF;
    if (!t->weighted && finite) {
        const vp_ipoint_t *pa = &t->vert[a].p, *pb = &t->vert[b].p, *pc = &t->vert[c].p;
        int o = vp_ft_unweighted(pa, pb, pc, &p);
        return ((o != 0) ? o : vp_incircle_exact(*pa, *pb, *pc, p)) > 0;
    }
    if (finite) {
        const vp_tvert_t *x = &t->vert[a], *y = &t->vert[b], *z = &t->vert[c];
        int o = vp_ft_weighted(&x->p, x->w, &y->p, y->w, &z->p, z->w, &p, w);
        return ((o != 0) ? o : vp_power_test_exact(x->p, x->w, y->p, y->w, z->p, z->w, p, w)) > 0;
    }
#endif
    return vp_conflict(t, tr, p, w);
}

/* For p with vp_side == 0: does p lie on the closed triangle (finite), or on the closed hull edge (ghost)? */
static bool vp_on_closed(const vp_triangulation_t *t, const vp_idx_t *v, vp_ipoint_t p)
{
    vp_idx_t a = v[0], b = v[1], c = v[2];
    if (a != VP_VINF && b != VP_VINF && c != VP_VINF) {
        vp_ipoint_t pa = t->vert[a].p, pb = t->vert[b].p, pc = t->vert[c].p;
        return vp_orient_inline(pa, pb, p) >= 0 && vp_orient_inline(pb, pc, p) >= 0 && vp_orient_inline(pc, pa, p) >= 0;
    }
    {
        vp_idx_t x = (a == VP_VINF) ? b : (b == VP_VINF) ? c : a;
        vp_idx_t y = (a == VP_VINF) ? c : (b == VP_VINF) ? a : b;
        return vp_orient_inline(t->vert[x].p, t->vert[y].p, p) == 0 && vp_dot_sign(p, t->vert[x].p, t->vert[y].p) <= 0;
    }
}

/* Does the closed finite triangle contain p? (false for ghosts) */
static bool vp_contains(const vp_triangulation_t *t, const vp_tri_t *tr, vp_ipoint_t p)
{
    uint32_t i;
    if (vp_tri_ghost(tr)) {
        return false;
    }
    for (i = 0; i < 3u; ++i) {
        if (vp_orient_inline(t->vert[tr->v[vp_next3[i]]].p, t->vert[tr->v[vp_prev3[i]]].p, p) < 0) {
            return false;
        }
    }
    return true;
}

static void vp_hide(vp_triangulation_t *t, vp_idx_t v)
{
    t->vstate[v] = (uint8_t)VP_TV_HIDDEN;
    t->vtri[v] = VP_NONE;
}

/* Back to UNUSED, as vp_tri_init leaves a vertex (in no list). */
static void vp_forget(vp_triangulation_t *t, vp_idx_t v)
{
    vp_tvert_t *x = &t->vert[v];
    x->p.x = 0;
    x->p.y = 0;
    x->w = 0;
    t->vtri[v] = VP_NONE;
    t->vstate[v] = (uint8_t)VP_TV_UNUSED;
    t->hid_tri[v] = VP_NONE;
    t->hid_next[v] = VP_NONE;
}

/* ---- hidden vertices: one list per finite triangle ------------------------------------------- */
/* In dim 2 every hidden vertex is in the list of one live finite triangle whose closure contains it. */
static void vp_hid_attach(vp_triangulation_t *t, vp_idx_t h, vp_idx_t s)
{
    t->hid_tri[h] = s;
    t->hid_next[h] = t->hid_head[s];
    t->hid_head[s] = h;
}

/* Take h out of its triangle's list (a walk along that list). */
static void vp_hid_detach(vp_triangulation_t *t, vp_idx_t h)
{
    vp_idx_t s = t->hid_tri[h];
    vp_idx_t *at;
    uint32_t guard;
    if (s == VP_NONE || s >= VP_MAX_TRIANGLES) {
        return;
    }
    at = &t->hid_head[s];
    for (guard = 0; *at != VP_NONE && *at != h && guard < (uint32_t)VP_MAX_GENERATORS; ++guard) {
        at = &t->hid_next[*at];
    }
    if (*at == h) {
        *at = t->hid_next[h];
    }
    t->hid_tri[h] = VP_NONE;
    t->hid_next[h] = VP_NONE;
}

/* Move the list of triangle s, in order, to the end of the list (*head, *tail) linked by hid_next;
 * returns its length. The vertices keep their state; their hid_tri becomes VP_NONE. */
static vp_idx_t vp_hid_take(vp_triangulation_t *t, vp_idx_t s, vp_idx_t *head, vp_idx_t *tail)
{
    vp_idx_t h = t->hid_head[s], n = 0;
    t->hid_head[s] = VP_NONE;
    while (h != VP_NONE && n < VP_MAX_GENERATORS) {
        vp_idx_t next = t->hid_next[h];
        t->hid_next[h] = VP_NONE;
        t->hid_tri[h] = VP_NONE;
        if (*tail == VP_NONE) {
            *head = h;
        } else {
            t->hid_next[*tail] = h;
        }
        *tail = h;
        ++n;
        h = next;
    }
    return n;
}

/* ---- change log ------------------------------------------------------------------------------ */
/* Every change of a triangle's vertex set is logged: the slot with the vertices it had, then the slot
 * as new. Past the log's capacity only log_full is set (the reader then rebuilds); once it is set,
 * nothing more is written (the reader ignores the log: a bulk build from empty sets it with its first
 * change of dimension). */
static void vp_log_dead(vp_triangulation_t *t, vp_idx_t s)
{
    if (t->log_full) {
        return;
    }
    if (t->n_log_dead < VP_TRI_LOG) {
        uint32_t k = 3u * (uint32_t)t->n_log_dead;
        t->log_dead[t->n_log_dead++] = s;
        t->log_dead_v[k] = t->tri[s].v[0];
        t->log_dead_v[k + 1u] = t->tri[s].v[1];
        t->log_dead_v[k + 2u] = t->tri[s].v[2];
    } else {
        t->log_full = true;
    }
}

static void vp_log_new(vp_triangulation_t *t, vp_idx_t s)
{
    if (t->log_full) {
        return;
    }
    if (t->n_log_new < VP_TRI_LOG) {
        t->log_new[t->n_log_new++] = s;
    } else {
        t->log_full = true;
    }
}

/* ---- triangle slots -------------------------------------------------------------------------- */
/* Slots that can be handed out, counted up to need (the free list is walked no further than that). */
static uint32_t vp_slots_available(const vp_triangulation_t *t, uint32_t need)
{
    uint32_t have = (uint32_t)VP_MAX_TRIANGLES - (uint32_t)t->n_slots;
    uint32_t steps = 0;
    vp_idx_t s = t->free_head;
    while (have < need && s != VP_NONE && s < t->n_slots && steps < (uint32_t)t->n_slots) {
        ++have;
        ++steps;
        s = t->tri[s].n[0];
    }
    return have;
}

/* Hand out a slot; the caller has checked vp_slots_available. */
static vp_idx_t vp_slot_alloc(vp_triangulation_t *t)
{
    vp_idx_t s = t->free_head;
    if (s != VP_NONE) {
        t->free_head = t->tri[s].n[0];
    } else {
        VP_ASSERT(t->n_slots < VP_MAX_TRIANGLES);
        s = t->n_slots;
        t->n_slots = (vp_idx_t)(s + 1u);
        t->hid_head[s] = VP_NONE; /* a slot's entries come into use with it (vp_tri_init) */
        t->mark[s] = 0u;
    }
    vp_log_new(t, s);
    return s;
}

/* Free a slot (its hidden vertices have been taken away). */
static void vp_slot_free(vp_triangulation_t *t, vp_idx_t s)
{
    vp_log_dead(t, s);
    vp_tri_set(t, s, VP_NONE, VP_NONE, VP_NONE, t->free_head, VP_NONE, VP_NONE);
    t->free_head = s;
    t->hid_head[s] = VP_NONE;
}

static void vp_tri_set(vp_triangulation_t *t, vp_idx_t s, vp_idx_t a, vp_idx_t b, vp_idx_t c, vp_idx_t n0,
                       vp_idx_t n1, vp_idx_t n2)
{
    vp_tri_t *tr = &t->tri[s];
    tr->v[0] = a;
    tr->v[1] = b;
    tr->v[2] = c;
    tr->n[0] = n0;
    tr->n[1] = n1;
    tr->n[2] = n2;
}

/* ---- dim <= 1: the sorted line --------------------------------------------------------------- */
/* Position of p (on the line, n_line >= 2) against line[i] in the order line[0] -> line[1]:
 * -1 before, 0 the same point, +1 after. */
static int vp_line_cmp(const vp_triangulation_t *t, uint32_t i, vp_ipoint_t p)
{
    vp_ipoint_t li = t->vert[t->line[i]].p;
    if (vp_same_point(li, p)) {
        return 0;
    }
    if (i == 0u) {
        return vp_dot_sign(li, p, t->vert[t->line[1]].p) > 0 ? 1 : -1;
    }
    return vp_dot_sign(li, p, t->vert[t->line[0]].p) > 0 ? -1 : 1;
}

/* First index i in [0, n_line] with p not after line[i] (binary search, n_line >= 2). */
static uint32_t vp_line_search(const vp_triangulation_t *t, vp_ipoint_t p)
{
    uint32_t lo = 0, hi = t->n_line;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2u;
        if (vp_line_cmp(t, mid, p) > 0) {
            lo = mid + 1u;
        } else {
            hi = mid;
        }
    }
    return lo;
}

/* Is the interior line vertex i dominated by its two neighbours (weighted only)? */
static bool vp_line_dominated(const vp_triangulation_t *t, uint32_t i)
{
    const vp_tvert_t *l, *r, *d;
    if (!t->weighted || i == 0u || i + 1u >= t->n_line) {
        return false;
    }
    l = &t->vert[t->line[i - 1u]];
    r = &t->vert[t->line[i + 1u]];
    d = &t->vert[t->line[i]];
    return vp_power_test1d(l->p, l->w, r->p, r->w, d->p, d->w) <= 0;
}

static void vp_line_remove(vp_triangulation_t *t, uint32_t i)
{
    uint32_t k;
    for (k = i; k + 1u < t->n_line; ++k) {
        t->line[k] = t->line[k + 1u];
    }
    t->n_line = (vp_idx_t)(t->n_line - 1u);
}

/* After line[i] was inserted or replaced, hide the neighbours it dominates, on both sides. */
static void vp_line_prune(vp_triangulation_t *t, uint32_t i)
{
    uint32_t guard;
    for (guard = 0; guard < (uint32_t)VP_MAX_GENERATORS && i >= 1u && vp_line_dominated(t, i - 1u); ++guard) {
        vp_hide(t, t->line[i - 1u]);
        vp_line_remove(t, i - 1u);
        t->n_active = (vp_idx_t)(t->n_active - 1u);
        --i;
    }
    for (guard = 0; guard < (uint32_t)VP_MAX_GENERATORS && vp_line_dominated(t, i + 1u); ++guard) {
        vp_hide(t, t->line[i + 1u]);
        vp_line_remove(t, i + 1u);
        t->n_active = (vp_idx_t)(t->n_active - 1u);
    }
}

/* Insert v (vert[v] filled in, state UNUSED) into a line of at most one dimension; p on the line. */
static vp_err_t vp_line_insert(vp_triangulation_t *t, vp_idx_t v)
{
    vp_tvert_t *pv = &t->vert[v];
    uint32_t n = t->n_line, i, k;
    t->log_full = true; /* no triangles to log in dim <= 1 */
    if (n == 0u) {
        i = 0;
    } else if (n == 1u) {
        i = vp_same_point(t->vert[t->line[0]].p, pv->p) ? 0u : 1u;
    } else {
        i = vp_line_search(t, pv->p);
    }
    if (i < n && vp_same_point(t->vert[t->line[i]].p, pv->p)) {
        /* duplicate position: the heavier point stays, the old one on a tie */
        vp_idx_t old = t->line[i];
        if (!t->weighted || pv->w <= t->vert[old].w) {
            vp_hide(t, v);
            return VP_OK;
        }
        vp_hide(t, old);
        t->line[i] = v;
        t->vstate[v] = (uint8_t)VP_TV_ACTIVE;
        vp_line_prune(t, i);
        return VP_OK;
    }
    if (t->weighted && i > 0u && i < n) {
        const vp_tvert_t *l = &t->vert[t->line[i - 1u]];
        const vp_tvert_t *r = &t->vert[t->line[i]];
        if (vp_power_test1d(l->p, l->w, r->p, r->w, pv->p, pv->w) <= 0) {
            vp_hide(t, v);
            return VP_OK;
        }
    }
    for (k = n; k > i; --k) {
        t->line[k] = t->line[k - 1u];
    }
    t->line[i] = v;
    t->n_line = (vp_idx_t)(n + 1u);
    t->n_active = (vp_idx_t)(t->n_active + 1u);
    t->vstate[v] = (uint8_t)VP_TV_ACTIVE;
    t->dim = (int8_t)((t->n_line >= 2u) ? 1 : 0);
    vp_line_prune(t, i);
    return VP_OK;
}

/* The first point off the line: the triangulation of collinear points and one apex is the fan from the
 * apex (the only triangulation of those points; no line point can become hidden, since the line is a hull
 * edge of the new set and the apex is extreme). Built at once, so that it fails only on capacity and
 * then changes nothing. With q[0..m) the line in the order that puts p to its left:
 *   F_i = (q_i, q_i+1, p), i < m-1; G_i = (q_i+1, q_i, INF) below the line;
 *   G_top = (p, q_m-1, INF), G_left = (q_0, p, INF). 2m triangles. */
static vp_err_t vp_lift_to_2d(vp_triangulation_t *t, vp_idx_t v)
{
    uint32_t m = t->n_line, i;
    vp_idx_t *s = t->cavity;
    vp_idx_t g_top, g_left;
    bool fwd;
    t->log_full = true; /* a change of dimension: whatever derives from the triangulation is rebuilt */
    VP_ASSERT(m >= 2u && 2u * m <= (uint32_t)VP_MAX_TRIANGLES);
    if (vp_slots_available(t, 2u * m) < 2u * m) {
        return VP_ERR_CAPACITY;
    }
    fwd = vp_orient_inline(t->vert[t->line[0]].p, t->vert[t->line[m - 1u]].p, t->vert[v].p) > 0;
    for (i = 0; i < 2u * m; ++i) {
        s[i] = vp_slot_alloc(t);
    }
    g_top = s[2u * m - 2u];
    g_left = s[2u * m - 1u];
#define VP_Q(j) (fwd ? t->line[(j)] : t->line[m - 1u - (j)])
#define VP_F(j) (s[(j)])
#define VP_G(j) (s[m - 1u + (j)])
    for (i = 0; i + 1u < m; ++i) {
        vp_idx_t qi = VP_Q(i), qn = VP_Q(i + 1u);
        vp_tri_set(t, VP_F(i), qi, qn, v, (i + 2u < m) ? VP_F(i + 1u) : g_top, (i > 0u) ? VP_F(i - 1u) : g_left,
                   VP_G(i));
        vp_tri_set(t, VP_G(i), qn, qi, VP_VINF, (i > 0u) ? VP_G(i - 1u) : g_left,
                   (i + 2u < m) ? VP_G(i + 1u) : g_top, VP_F(i));
        t->vtri[qi] = VP_F(i);
        t->vtri[qn] = VP_F(i);
    }
    vp_tri_set(t, g_top, v, VP_Q(m - 1u), VP_VINF, VP_G(m - 2u), g_left, VP_F(m - 2u));
    vp_tri_set(t, g_left, VP_Q(0u), v, VP_VINF, g_top, VP_G(0u), VP_F(0u));
#undef VP_Q
#undef VP_F
#undef VP_G
    /* the hidden vertices (on the line: duplicates and dominated points) into the fan triangle over their
     * segment; a scan of all vertices, as the fan itself is O(n) */
    for (i = 0; i < (uint32_t)t->v_init; ++i) {
        if (t->vstate[i] == (uint8_t)VP_TV_HIDDEN) {
            uint32_t seg = vp_line_search(t, t->vert[i].p);
            seg = (seg > 0u) ? seg - 1u : 0u;
            seg = (seg > m - 2u) ? m - 2u : seg;
            vp_hid_attach(t, (vp_idx_t)i, s[fwd ? seg : m - 2u - seg]);
        }
    }
    t->vtri[v] = s[0];
    t->vstate[v] = (uint8_t)VP_TV_ACTIVE;
    t->n_tri = (vp_idx_t)(2u * m);
    t->n_active = (vp_idx_t)(m + 1u);
    t->n_line = 0;
    t->dim = 2;
    t->hint = s[0];
    return VP_OK;
}

/* ---- point location -------------------------------------------------------------------------- */
/* Linear scan: a finite triangle containing p, else a ghost whose hull edge sees p. */
static vp_err_t vp_scan(const vp_triangulation_t *t, vp_ipoint_t p, vp_idx_t *out)
{
    uint32_t s;
    for (s = 0; s < t->n_slots; ++s) {
        if (vp_tri_live(&t->tri[s]) && vp_contains(t, &t->tri[s], p)) {
            *out = (vp_idx_t)s;
            return VP_OK;
        }
    }
    for (s = 0; s < t->n_slots; ++s) {
        const vp_tri_t *tr = &t->tri[s];
        uint32_t k;
        if (!vp_tri_live(tr) || (k = vp_inf_index(tr)) == 3u) {
            continue;
        }
        if (vp_orient_inline(t->vert[tr->v[vp_next3[k]]].p, t->vert[tr->v[vp_prev3[k]]].p, p) > 0) {
            *out = (vp_idx_t)s;
            return VP_OK;
        }
    }
    return VP_ERR_INTERNAL;
}

/* Jump-and-walk (Devroye, Mucke and Zhu): before a walk for a point not near the last one, start from
 * the nearest (L1 distance on the grid, exact in 64 bits) of about n^(1/3) vertices drawn with the walk's
 * coin among [0, v_end) and the vertex of the hint, so that the walk is O(n^(1/3)) expected instead of
 * O(sqrt n). dim 2. Sets t->hint to a live triangle of the chosen vertex. */
static void vp_jump(vp_triangulation_t *t, vp_ipoint_t p)
{
    uint32_t m = 1, i;
    uint64_t best = UINT64_MAX;
    vp_idx_t pick = VP_NONE;
    if (vp_slot_live(t, t->hint)) {
        const vp_tri_t *tr = &t->tri[t->hint];
        for (i = 0; i < 3u; ++i) {
            if (tr->v[i] != VP_VINF) {
                pick = tr->v[i];
            }
        }
    }
    if (pick != VP_NONE) {
        const vp_ipoint_t *q = &t->vert[pick].p;
        best = (uint64_t)vp_l1(q->x, p.x) + vp_l1(q->y, p.y);
    }
    while (m < 1024u && (m + 1u) * (m + 1u) * (m + 1u) <= (uint32_t)t->n_active) {
        ++m;
    }
    for (i = 0; i < m && t->v_end > 0u; ++i) {
        vp_idx_t v;
        t->rng = t->rng * 1664525u + 1013904223u;
        v = (vp_idx_t)(((uint64_t)t->rng * t->v_end) >> 32);
        if (t->vstate[v] == (uint8_t)VP_TV_ACTIVE && vp_slot_live(t, t->vtri[v])) {
            const vp_ipoint_t *q = &t->vert[v].p;
            uint64_t dd = (uint64_t)vp_l1(q->x, p.x) + vp_l1(q->y, p.y);
            if (dd < best) {
                best = dd;
                pick = v;
            }
        }
    }
    if (pick != VP_NONE && vp_slot_live(t, t->vtri[pick])) {
        t->hint = t->vtri[pick];
    }
}

/* Stochastic visibility walk from the hint: cross an edge that has p strictly on its far side, trying the
 * edges from a random one; stop in a finite triangle that contains p, or in a ghost that sees p.
 * Bounded by VP_MAX_TRIANGLES steps, then the linear scan. */
static vp_err_t vp_walk(vp_triangulation_t *t, vp_ipoint_t p, vp_idx_t *out)
{
    vp_idx_t cur = t->hint;
    uint32_t steps;
    if (!vp_slot_live(t, cur)) {
        return vp_scan(t, p, out);
    }
    for (steps = 0; steps < (uint32_t)VP_MAX_TRIANGLES; ++steps) {
        const vp_tri_t *tr = &t->tri[cur];
        uint32_t k = vp_inf_index(tr), j;
        vp_idx_t next = VP_NONE;
        if (k < 3u) {
            if (vp_orient_inline(t->vert[tr->v[vp_next3[k]]].p, t->vert[tr->v[vp_prev3[k]]].p, p) > 0) {
                *out = cur;
                return VP_OK;
            }
            next = tr->n[k];
        } else {
            uint32_t e = vp_coin3(t);
            for (j = 0; j < 3u; ++j) {
                uint32_t i = (e + j) % 3u;
                if (vp_orient_inline(t->vert[tr->v[vp_next3[i]]].p, t->vert[tr->v[vp_prev3[i]]].p, p) < 0) {
                    next = tr->n[i];
                    break;
                }
            }
            if (next == VP_NONE) {
                *out = cur;
                return VP_OK;
            }
        }
        if (!vp_slot_live(t, next)) {
            return VP_ERR_INTERNAL;
        }
        cur = next;
    }
    return vp_scan(t, p, out);
}

/* ---- insertion in two dimensions (Bowyer-Watson) --------------------------------------------- */
/* Grow the cavity from seed (in conflict) over neighbours in conflict. Fills cavity[0..nc) and the
 * boundary bnd/bnd_edge[0..nb) as (cavity triangle, edge index). The cavity's triangles and the outside
 * ones tested stay marked on success, for vp_cavity_check to clear in its passes; on failure the marks
 * are cleared here. */
static vp_err_t vp_cavity_grow(vp_triangulation_t *t, vp_idx_t seed, vp_ipoint_t p, int64_t w, uint32_t *nc,
                               uint32_t *nb)
{
    uint32_t c = 0, b = 0, ns = 0, k;
    vp_err_t err = VP_OK;
    t->mark[seed] = VP_MARK_CAVITY;
    t->cavity[c++] = seed;
    t->stack[ns++] = seed;
    while (ns > 0u && err == VP_OK) {
        vp_idx_t s = t->stack[--ns];
        uint32_t i;
        for (i = 0; i < 3u; ++i) {
            vp_idx_t u = t->tri[s].n[i];
            if (!vp_slot_live(t, u)) {
                err = VP_ERR_INTERNAL;
                break;
            }
            if (t->mark[u] == VP_MARK_CAVITY) {
                continue;
            }
            if (t->mark[u] == 0u && vp_grow_conflict(t, &t->tri[u], p, w)) {
                /* each slot is marked once, so c and ns stay below n_slots <= VP_MAX_TRIANGLES */
                t->mark[u] = VP_MARK_CAVITY;
                t->cavity[c++] = u;
                t->stack[ns++] = u;
                continue;
            }
            t->mark[u] = VP_MARK_OUTSIDE; /* tested once even if met across two edges */
            if (b >= VP_BND_CAP) {
                err = VP_ERR_INTERNAL;
                break;
            }
            t->bnd[b] = s;
            t->bnd_edge[b] = (uint8_t)i;
            ++b;
        }
    }
    if (err != VP_OK) {
        for (k = 0; k < b; ++k) {
            t->mark[t->tri[t->bnd[k]].n[t->bnd_edge[k]]] = 0;
        }
        for (k = 0; k < c; ++k) {
            t->mark[t->cavity[k]] = 0;
        }
    }
    *nc = c;
    *nb = b;
    return err;
}

/* Reset link[] for every vertex of the cavity triangles (boundary and inner ones alike). */
static void vp_cavity_unlink(vp_triangulation_t *t, uint32_t nc)
{
    uint32_t k, i;
    for (k = 0; k < nc; ++k) {
        const vp_tri_t *tr = &t->tri[t->cavity[k]];
        for (i = 0; i < 3u; ++i) {
            t->link[vp_link_index(tr->v[i])] = VP_NONE;
        }
    }
}

/* Check the cavity before anything changes, and rewrite the boundary as (outside triangle, its edge index).
 * Clears the growth's marks. Plans where the cavity's hidden vertices go (stack[], see
 * vp_cavity_plan_hidden). Afterwards link[u] = boundary index of the edge starting at u, link[x] =
 * VP_LINK_PLANNED for the nk inner vertices (which will be hidden). On failure link[] is reset and the
 * structure is untouched. The passes over the boundary and the cavity are as few as the checks allow: a
 * pass whose length varies costs a mispredicted branch at its end. */
static vp_err_t vp_cavity_check(vp_triangulation_t *t, vp_ipoint_t p, uint32_t nc, uint32_t nb, uint32_t *nk)
{
    uint32_t k, i, inner = 0, n_hid = 0, e0;
    vp_err_t err = VP_OK, perr = VP_OK;
    for (k = 0; k < nb; ++k) { /* every edge, to clear the growth's OUTSIDE marks even after an error */
        const vp_tri_t *tr = &t->tri[t->bnd[k]];
        uint32_t e = t->bnd_edge[k], j;
        vp_idx_t u = tr->v[vp_next3[e]], w = tr->v[vp_prev3[e]], o = tr->n[e];
        const vp_tri_t *ot = &t->tri[o];
        t->mark[o] = 0;
        if (err != VP_OK) {
            continue;
        }
        /* the edge w -> u in o, then checked */
        j = vp_edge_ending(ot, u);
        if (ot->n[j] != t->bnd[k] || ot->v[vp_next3[j]] != w || ot->v[vp_prev3[j]] != u || u == w) {
            err = VP_ERR_INTERNAL;
        } else if (u != VP_VINF && w != VP_VINF && vp_orient_inline(t->vert[u].p, t->vert[w].p, p) <= 0) {
            err = VP_ERR_INTERNAL; /* the new triangle would not be counter-clockwise */
        } else if (t->link[vp_link_index(u)] != VP_NONE) {
            err = VP_ERR_INTERNAL; /* the boundary is not one simple cycle */
        } else {
            t->link[vp_link_index(u)] = (vp_idx_t)k;
            t->bnd[k] = o;
            t->bnd_edge[k] = (uint8_t)j;
        }
    }
    /* follow the boundary from edge 0, edge to edge by link[] of each end: it must come back to edge 0
     * after exactly nb edges, so that the boundary is one simple cycle and every boundary vertex ends
     * exactly one edge (vp_cavity_fill relies on it) */
    for (k = 0, e0 = 0; k < nb && err == VP_OK; ++k) {
        const vp_tri_t *ot = &t->tri[t->bnd[e0]];
        vp_idx_t nx = t->link[vp_link_index(ot->v[vp_next3[t->bnd_edge[e0]]])];
        if (nx >= nb || (nx == 0u) != (k + 1u == nb)) {
            err = VP_ERR_INTERNAL; /* an edge ends where no edge starts, or the edges form several cycles */
        }
        e0 = nx;
    }
    /* one pass over the cavity, whatever happened before: clear its marks; find its inner vertices;
     * plan its hidden vertices (an error of the plan is reported after the checks that come first) */
    for (k = 0; k < nc; ++k) {
        vp_idx_t s = t->cavity[k], h;
        const vp_tri_t *tr = &t->tri[s];
        t->mark[s] = 0;
        if (err != VP_OK) {
            continue;
        }
        for (i = 0; i < 3u; ++i) {
            vp_idx_t x = tr->v[i];
            if (t->link[vp_link_index(x)] != VP_NONE) {
                continue;
            }
            if (x == VP_VINF) {
                err = VP_ERR_INTERNAL; /* the whole hull in conflict */
                break;
            }
            t->link[x] = VP_LINK_INNER;
            ++inner;
        }
        for (h = t->hid_head[s]; h != VP_NONE && perr == VP_OK; h = t->hid_next[h]) {
            vp_idx_t e;
            if (h >= VP_MAX_GENERATORS || n_hid >= (uint32_t)VP_MAX_GENERATORS) {
                perr = VP_ERR_INTERNAL;
                break;
            }
            e = vp_star_find(t, p, nb, t->vert[h].p);
            if (e == VP_NONE) {
                perr = VP_ERR_INTERNAL;
                break;
            }
            t->stack[n_hid++] = e;
        }
    }
    if (err == VP_OK && (nc + 2u != nb + 2u * inner || (!t->weighted && inner > 0u) || nb < 3u)) {
        err = VP_ERR_INTERNAL; /* not a topological disk, or a Delaunay vertex to hide */
    }
    if (err == VP_OK && nb > nc && vp_slots_available(t, nb - nc) < nb - nc) {
        err = VP_ERR_CAPACITY;
    }
    if (err == VP_OK) {
        err = perr;
    }
    if (err == VP_OK && inner > 0u) {
        err = vp_cavity_plan_hidden(t, p, nc, nb, n_hid);
    }
    if (err != VP_OK) {
        vp_cavity_unlink(t, nc);
        return err;
    }
    *nk = inner;
    return VP_OK;
}

/* The boundary edge k whose new triangle (u, w, p) is finite and contains q (closed), VP_NONE if none. */
static vp_idx_t vp_star_find(const vp_triangulation_t *t, vp_ipoint_t p, uint32_t nb, vp_ipoint_t q)
{
    uint32_t k;
    for (k = 0; k < nb; ++k) {
        const vp_tri_t *o = &t->tri[t->bnd[k]];
        uint32_t j = t->bnd_edge[k];
        vp_idx_t w = o->v[vp_next3[j]], u = o->v[vp_prev3[j]];
        if (u == VP_VINF || w == VP_VINF) {
            continue;
        }
        if (vp_orient_inline(t->vert[u].p, t->vert[w].p, q) >= 0 && vp_orient_inline(t->vert[w].p, p, q) >= 0 &&
            vp_orient_inline(p, t->vert[u].p, q) >= 0) {
            return (vp_idx_t)k;
        }
    }
    return VP_NONE;
}

/* Where the inner vertices of the cavity (to be hidden) go: stack[n..] = the boundary edge whose new
 * triangle contains each, as met in cavity[] (their link[] becomes VP_LINK_PLANNED), after the n
 * hidden vertices of the cavity's lists that vp_cavity_check planned. Before any change, so that a point
 * found in no new triangle is reported. Cost: inner * nb orientations. */
static vp_err_t vp_cavity_plan_hidden(vp_triangulation_t *t, vp_ipoint_t p, uint32_t nc, uint32_t nb, uint32_t n)
{
    uint32_t k, i;
    for (k = 0; k < nc; ++k) {
        const vp_tri_t *tr = &t->tri[t->cavity[k]];
        for (i = 0; i < 3u; ++i) {
            vp_idx_t x = tr->v[i], e;
            if (x == VP_VINF || t->link[x] != VP_LINK_INNER) {
                continue;
            }
            e = vp_star_find(t, p, nb, t->vert[x].p);
            if (e == VP_NONE || n >= (uint32_t)VP_MAX_GENERATORS) {
                return VP_ERR_INTERNAL;
            }
            t->stack[n++] = e;
            t->link[x] = VP_LINK_PLANNED;
        }
    }
    return VP_OK;
}

/* Replace the checked cavity by the star of v: hide the inner vertices, reuse the cavity slots (then
 * free ones) for one triangle (u, w, v) per boundary edge u -> w, and link the star. The slot of
 * boundary edge k is cavity[k] (the slots taken from the free list are put there, past nc); link[u],
 * the index of the edge starting at u, is cleared as the edge ending at u is built. */
static void vp_cavity_fill(vp_triangulation_t *t, vp_idx_t v, uint32_t nc, uint32_t nb, uint32_t nk)
{
    uint32_t k, i;
    vp_idx_t last = VP_NONE, head = VP_NONE, tail = VP_NONE, h;
    /* the hidden vertices of the cavity, then its inner vertices (hidden now), in the order of
     * vp_cavity_check and vp_cavity_plan_hidden, as one list. The slots below min(nb, nc) are reused in
     * place: to the change log each is a triangle gone and a new one; then the slots added, then those
     * freed (the log's order as before) */
    for (k = 0; k < nc; ++k) {
        (void)vp_hid_take(t, t->cavity[k], &head, &tail);
        if (k < nb) {
            vp_log_dead(t, t->cavity[k]);
            vp_log_new(t, t->cavity[k]);
        }
    }
    for (k = 0; k < nc && nk > 0u; ++k) { /* no inner vertex: none is planned */
        const vp_tri_t *tr = &t->tri[t->cavity[k]];
        for (i = 0; i < 3u; ++i) {
            vp_idx_t x = tr->v[i];
            if (x != VP_VINF && t->link[x] == VP_LINK_PLANNED) {
                vp_hide(t, x);
                t->link[x] = VP_NONE;
                t->hid_next[x] = VP_NONE;
                if (tail == VP_NONE) {
                    head = x;
                } else {
                    t->hid_next[tail] = x;
                }
                tail = x;
            }
        }
    }
    for (k = nc; k < nb; ++k) {
        t->cavity[k] = vp_slot_alloc(t); /* nb <= VP_MAX_TRIANGLES: the nb slots are distinct */
    }
    for (k = nb; k < nc; ++k) {
        vp_slot_free(t, t->cavity[k]);
    }
    for (k = 0; k < nb; ++k) {
        vp_idx_t o = t->bnd[k];
        uint32_t j = t->bnd_edge[k];
        vp_idx_t w = t->tri[o].v[vp_next3[j]], u = t->tri[o].v[vp_prev3[j]];
        uint32_t lw = vp_link_index(w);
        vp_idx_t s = t->cavity[k], s_next = t->cavity[t->link[lw]];
        vp_tri_t *tr = &t->tri[s];
        t->link[lw] = VP_NONE; /* w ends this edge only */
        tr->v[0] = u;
        tr->v[1] = w;
        tr->v[2] = v;
        tr->n[0] = s_next;
        tr->n[2] = o;
        t->tri[s_next].n[1] = s;
        t->tri[o].n[j] = s;
        if (u != VP_VINF) {
            t->vtri[u] = s;
        }
        last = s;
    }
    /* each hidden vertex into the new triangle planned for it (the triangle of boundary edge stack[k]) */
    for (h = head, k = 0; h != VP_NONE && k < (uint32_t)VP_MAX_GENERATORS; ++k) {
        vp_idx_t next = t->hid_next[h];
        vp_hid_attach(t, h, t->cavity[t->stack[k]]);
        h = next;
    }
    t->vtri[v] = last;
    t->vstate[v] = (uint8_t)VP_TV_ACTIVE;
    t->n_active = (vp_idx_t)(t->n_active + 1u - nk);
    t->n_tri = (vp_idx_t)(t->n_tri + nb - nc);
    t->hint = last;
}

/* Insert v (vert[v] filled in, state UNUSED) into the triangulation (dim == 2). */
static vp_err_t vp_insert_2d(vp_triangulation_t *t, vp_idx_t v)
{
    vp_ipoint_t p = t->vert[v].p;
    int64_t w = t->vert[v].w;
    vp_idx_t loc = VP_NONE;
    uint32_t nc = 0, nb = 0, nk = 0, i;
    vp_err_t err = vp_walk(t, p, &loc);
    if (err != VP_OK) {
        return err;
    }
    if (!vp_tri_ghost(&t->tri[loc])) {
        const vp_tri_t *tr = &t->tri[loc];
        for (i = 0; i < 3u; ++i) {
            const vp_tvert_t *x = &t->vert[tr->v[i]];
            if (vp_same_point(x->p, p) && (!t->weighted || w <= x->w)) {
                vp_hide(t, v); /* duplicate that does not win */
                vp_hid_attach(t, v, loc);
                return VP_OK;
            }
        }
        if (!vp_conflict(t, tr, p, w)) {
            if (!t->weighted) {
                return VP_ERR_INTERNAL; /* a point inside a Delaunay triangle is always in conflict */
            }
            vp_hide(t, v); /* dominated: its lifted point is above the lower hull */
            vp_hid_attach(t, v, loc);
            return VP_OK;
        }
    }
    err = vp_cavity_grow(t, loc, p, w, &nc, &nb);
    if (err == VP_OK) {
        err = vp_cavity_check(t, p, nc, nb, &nk);
    }
    if (err != VP_OK) {
        return err;
    }
    vp_cavity_fill(t, v, nc, nb, nk);
    return VP_OK;
}

/* ---- bulk insertion: BRIO rounds in Hilbert order ------------------------------------------- */
/* The order array is t->hole (scratch of a removal, unused while inserting): no extra RAM. A
 * deterministic shuffle (the walk's LCG from a fixed seed), then rounds as in Amenta, Choi and Rote's
 * BRIO: the last 3/4 of the array is one round, the 3/4 of the rest before it the round before, and so
 * on; each round is put in Hilbert order by median splits (Hilbert curve of the point set's own
 * quadrants, as CGAL's median policy), without keys and without recursion (an explicit stack of ranges,
 * VP_HS_STACK frames). Each split is a quickselect that falls back to heapsort after too many rounds,
 * so a level costs O(n) expected and O(n log n) at worst: the sort is O(n log n) expected. */

/* Hosts (gcc, clang; the 64-bit targets of VP_HAVE_INT128): the bulk build prefetches the vertex entries
 * of the insertion after next, which its Hilbert order scatters over the vertex arrays (a cache miss
 * each at 100,000 points). A hint only: nothing is read or written through it. */
#if VP_HAVE_INT128 && defined(__GNUC__)
#define VP_PREFETCH 1
#else
#define VP_PREFETCH 0
#endif

/* 3 pending frames per level and at most log4(n) + 2 levels. */
#if VP_MAX_GENERATORS <= 1024
#define VP_HS_STACK 24u
#else
#define VP_HS_STACK 64u
#endif
#define VP_HS_LEAF 6u /* ranges this short are left as they are (a few neighbours: the walk is short) */

typedef struct {
    uint32_t lo, hi; /* the range [lo, hi) of the order array */
    uint8_t axis;    /* 0: split by x first, then y; 1: the other way */
    uint8_t up0, up1; /* descending along the first / second axis */
} vp_hs_frame_t;

/* The elements sorted. Above firmware capacities (VP_MAX_GENERATORS >= 256) a record: the two
 * coordinates, biased to unsigned order (x + 2^31 mod 2^32) and split in 16-bit halves (x: v[0], v[1];
 * y: v[2], n[0]), and the vertex (n[1]), in unused slots of the triangle array (a bulk build starts
 * with no triangle: above n_slots nothing is in use, and there are 2n + 2 slots), so that the splits
 * scan memory in order instead of reading every key through a random index into vert[] (at 100,000
 * points the vertices do not fit a core's cache: two thirds of a build's cache misses were the sort's).
 * On Cortex-M capacities (all in cache) the vertex index, keys read from vert[]. The same comparisons
 * either way, so the same order. */
#if VP_MAX_GENERATORS >= 256
#define VP_HS_RECORDS 1
typedef vp_tri_t vp_hs_el;
typedef uint32_t vp_hs_k;
#else
#define VP_HS_RECORDS 0
typedef vp_idx_t vp_hs_el;
typedef int32_t vp_hs_k;
#endif

/* The key of element a for a split along axis, ascending or descending: the coordinate, bitwise
 * inverted when descending (~k orders the values exactly in reverse, with no overflow), so that a
 * split compares plain integers without branching on the axis or the sense. */
static vp_hs_k vp_hs_key(const vp_triangulation_t *t, const vp_hs_el *a, uint32_t axis, vp_hs_k flip)
{
#if VP_HS_RECORDS
    (void)t;
    return ((axis == 0u) ? ((uint32_t)a->v[0] << 16 | (uint32_t)a->v[1]) : ((uint32_t)a->v[2] << 16 | (uint32_t)a->n[0])) ^
           flip;
#else
    return ((axis == 0u) ? t->vert[*a].p.x : t->vert[*a].p.y) ^ flip;
#endif
}

/* Sift o[root] down the heap o[0..n) ordered by the keys (equal coordinates compare equal; the
 * quickselect is deterministic all the same: same input, same steps). */
static void vp_hs_sift(const vp_triangulation_t *t, vp_hs_el *o, uint32_t root, uint32_t n, uint32_t axis,
                       bool down)
{
    uint32_t guard;
    vp_hs_k flip = down ? (vp_hs_k)~(vp_hs_k)0 : (vp_hs_k)0;
    for (guard = 0; guard < 32u; ++guard) {
        uint32_t c = 2u * root + 1u;
        vp_hs_el tmp;
        if (c >= n) {
            return;
        }
        if (c + 1u < n && vp_hs_key(t, &o[c], axis, flip) < vp_hs_key(t, &o[c + 1u], axis, flip)) {
            ++c;
        }
        if (vp_hs_key(t, &o[root], axis, flip) >= vp_hs_key(t, &o[c], axis, flip)) {
            return;
        }
        tmp = o[root];
        o[root] = o[c];
        o[c] = tmp;
        root = c;
    }
}

/* Sort o[0..n) (the fallback of a quickselect that takes too many rounds). */
static void vp_hs_heapsort(const vp_triangulation_t *t, vp_hs_el *o, uint32_t n, uint32_t axis, bool down)
{
    uint32_t i;
    for (i = n / 2u; i > 0u; --i) {
        vp_hs_sift(t, o, i - 1u, n, axis, down);
    }
    for (i = n; i > 1u; --i) {
        vp_hs_el tmp = o[0];
        o[0] = o[i - 1u];
        o[i - 1u] = tmp;
        vp_hs_sift(t, o, 0u, i - 1u, axis, down);
    }
}

/* Put the median of o[lo..hi) at m = lo + (hi - lo) / 2 with nothing greater before it and nothing
 * smaller after it; returns m. Quickselect (median of three, Hoare partition), at most 64 rounds. */
static uint32_t vp_hs_split(const vp_triangulation_t *t, vp_hs_el *o, uint32_t lo, uint32_t hi, uint32_t axis,
                            bool down)
{
    uint32_t m = lo + (hi - lo) / 2u, l = lo, r = hi - 1u, round;
    vp_hs_k flip = down ? (vp_hs_k)~(vp_hs_k)0 : (vp_hs_k)0;
    for (round = 0; round < 64u && r > l; ++round) {
        uint32_t mid = l + (r - l) / 2u, i = l, j = r;
        vp_hs_el tmp;
        vp_hs_k kl = vp_hs_key(t, &o[l], axis, flip), km = vp_hs_key(t, &o[mid], axis, flip),
                kr = vp_hs_key(t, &o[r], axis, flip), piv;
        /* median of three to o[mid] */
        if (km < kl) {
            tmp = o[mid]; o[mid] = o[l]; o[l] = tmp;
            piv = km; km = kl; kl = piv;
        }
        if (kr < km) {
            tmp = o[r]; o[r] = o[mid]; o[mid] = tmp;
            km = kr;
            if (km < kl) {
                tmp = o[mid]; o[mid] = o[l]; o[l] = tmp;
                km = kl;
            }
        }
        piv = km;
        /* Hoare: afterwards [l, j] <= piv <= [i, r], i > j; o[l] <= piv <= o[r] keep both scans in range */
        while (i <= j) {
            while (vp_hs_key(t, &o[i], axis, flip) < piv) {
                ++i;
            }
            while (vp_hs_key(t, &o[j], axis, flip) > piv) {
                --j;
            }
            if (i <= j) {
                tmp = o[i]; o[i] = o[j]; o[j] = tmp;
                ++i;
                if (j == 0u) {
                    break;
                }
                --j;
            }
        }
        if (m <= j) {
            r = j;
        } else if (m >= i) {
            l = i;
        } else {
            return m; /* j < m < i: o[m] equals the pivot and sits between the two parts */
        }
    }
    if (r > l) {
        vp_hs_heapsort(t, &o[l], r - l + 1u, axis, down);
    }
    return m;
}

/* Hilbert order of o[lo..hi) by median splits: split by the first axis, each half by the second, and
 * visit the quadrants in the curve's order with the sub-curves turned (the frame's axis and senses). */
static void vp_hs_sort(const vp_triangulation_t *t, vp_hs_el *o, uint32_t lo, uint32_t hi)
{
    vp_hs_frame_t st[VP_HS_STACK];
    uint32_t n = 0;
    st[n].lo = lo;
    st[n].hi = hi;
    st[n].axis = 0u;
    st[n].up0 = 0u;
    st[n].up1 = 0u;
    ++n;
    while (n > 0u) {
        vp_hs_frame_t f = st[--n];
        uint32_t a = f.axis, b = 1u - f.axis, m1, m2, m3;
        if (f.hi - f.lo <= VP_HS_LEAF) {
            continue;
        }
        m2 = vp_hs_split(t, o, f.lo, f.hi, a, f.up0 != 0u);
        m1 = vp_hs_split(t, o, f.lo, m2, b, f.up1 != 0u);
        m3 = vp_hs_split(t, o, m2, f.hi, b, f.up1 == 0u);
        if (n + 4u > VP_HS_STACK) {
            continue; /* cannot happen (depth <= log4(n) + 2); the order stays valid, only less local */
        }
        /* pushed in reverse: [m3, hi) last visited, [lo, m1) first */
        st[n].lo = m3; st[n].hi = f.hi; st[n].axis = (uint8_t)b;
        st[n].up0 = (uint8_t)(f.up1 == 0u); st[n].up1 = (uint8_t)(f.up0 == 0u); ++n;
        st[n].lo = m2; st[n].hi = m3; st[n].axis = (uint8_t)a; st[n].up0 = f.up0; st[n].up1 = f.up1; ++n;
        st[n].lo = m1; st[n].hi = m2; st[n].axis = (uint8_t)a; st[n].up0 = f.up0; st[n].up1 = f.up1; ++n;
        st[n].lo = f.lo; st[n].hi = m1; st[n].axis = (uint8_t)b; st[n].up0 = f.up1; st[n].up1 = f.up0; ++n;
    }
}

/* o[0..n) = the vertices 0..n-1 in BRIO order (see the banner). dim -1, no slot in use (records). */
static void vp_brio_order(vp_triangulation_t *t, vp_idx_t *o, uint32_t n)
{
    uint32_t i, hi = n, rng = VP_RNG_SEED;
    vp_hs_el *e;
    for (i = 0; i < n; ++i) {
        o[i] = (vp_idx_t)i;
    }
    for (i = n; i > 1u; --i) { /* Fisher-Yates, deterministic */
        uint32_t j;
        vp_idx_t tmp;
        rng = rng * 1664525u + 1013904223u;
        j = (uint32_t)(((uint64_t)(rng >> 8) * i) >> 24);
        tmp = o[i - 1u];
        o[i - 1u] = o[j];
        o[j] = tmp;
    }
#if VP_HS_RECORDS
    /* dim -1: no triangle is live, slots from n_slots on are unused (those below are on the free list);
     * when the records do not fit above n_slots, the free slots are all dropped (the slots handed out
     * then start at 0) */
    if ((uint32_t)t->n_slots + n > (uint32_t)VP_MAX_TRIANGLES) {
        t->n_slots = 0;
        t->free_head = VP_NONE;
    }
    e = &t->tri[t->n_slots]; /* n <= VP_MAX_GENERATORS < VP_MAX_TRIANGLES records */
    for (i = 0; i < n; ++i) {
        const vp_ipoint_t *q = &t->vert[o[i]].p;
#if VP_PREFETCH
        if (i + 8u < n) {
            __builtin_prefetch(&t->vert[o[i + 8u]], 0);
        }
#endif
        uint32_t ux = (uint32_t)q->x ^ 0x80000000u, uy = (uint32_t)q->y ^ 0x80000000u; /* modulo 2^32 (C99 6.3.1.3) */
        e[i].v[0] = (vp_idx_t)(ux >> 16);
        e[i].v[1] = (vp_idx_t)(ux & 0xFFFFu);
        e[i].v[2] = (vp_idx_t)(uy >> 16);
        e[i].n[0] = (vp_idx_t)(uy & 0xFFFFu);
        e[i].n[1] = o[i];
    }
#else
    e = o;
#endif
    while (hi > 64u) {
        uint32_t lo = hi / 4u;
        vp_hs_sort(t, e, lo, hi);
        hi = lo;
    }
    vp_hs_sort(t, e, 0u, hi);
#if VP_HS_RECORDS
    for (i = 0; i < n; ++i) {
        o[i] = e[i].n[1];
    }
#endif
}

/* Among exact duplicates (same point, and same weight when weighted) the lowest index is the active
 * one, as when they are inserted in index order: a hidden duplicate of lower index than the active
 * vertex at its point takes that vertex's place (its triangles, its hidden-list entry). dim 2 only. */
static void vp_dup_canonical(vp_triangulation_t *t, vp_idx_t n)
{
    vp_idx_t h;
    for (h = 0; h < n; ++h) {
        vp_idx_t s = t->hid_tri[h], a = VP_NONE, cur, start;
        const vp_tri_t *tr;
        uint32_t k, guard;
        if (t->vstate[h] != (uint8_t)VP_TV_HIDDEN || s == VP_NONE || !vp_slot_live(t, s)) {
            continue;
        }
        tr = &t->tri[s];
        for (k = 0; k < 3u; ++k) {
            vp_idx_t x = tr->v[k];
            if (x != VP_VINF && vp_same_point(t->vert[x].p, t->vert[h].p)) {
                a = x;
            }
        }
        if (a == VP_NONE || a < h || t->vert[a].w != t->vert[h].w) {
            continue;
        }
        start = t->vtri[a];
        cur = start;
        for (guard = 0; guard < (uint32_t)VP_MAX_TRIANGLES; ++guard) {
            vp_tri_t *q = &t->tri[cur];
            uint32_t i = vp_index_in(q, a);
            if (i == 3u) {
                break; /* cannot happen: vtri[a] is in a's star */
            }
            q->v[i] = h;
            cur = q->n[vp_next3[i]];
            if (cur == start) {
                break;
            }
        }
        vp_hid_detach(t, h);
        t->vstate[h] = (uint8_t)VP_TV_ACTIVE;
        t->vtri[h] = start;
        vp_hide(t, a);
        vp_hid_attach(t, a, s);
    }
}

/* ---- removal --------------------------------------------------------------------------------- */
/* Insert v (vert[v] filled in, state UNUSED) in whatever dimension the triangulation has. */
static vp_err_t vp_insert_any(vp_triangulation_t *t, vp_idx_t v)
{
    if (t->dim == 2) {
        return vp_insert_2d(t, v);
    }
    if (t->dim == 1 && vp_orient_inline(t->vert[t->line[0]].p, t->vert[t->line[t->n_line - 1u]].p, t->vert[v].p) != 0) {
        return vp_lift_to_2d(t, v);
    }
    return vp_line_insert(t, v);
}

/* dim <= 1, v active: take it off the line, then insert again the hidden vertices that lay strictly
 * between its two neighbours (duplicates of v included): no other can be uncovered. A scan of all
 * vertices; the candidates are chained through hid_next (unused in dim <= 1) while they wait. */
static vp_err_t vp_remove_line(vp_triangulation_t *t, vp_idx_t v)
{
    uint32_t i, n, h;
    vp_idx_t head = VP_NONE, tail = VP_NONE, x;
    vp_err_t err = VP_OK;
    for (i = 0; i < t->n_line && t->line[i] != v; ++i) {
    }
    if (i == t->n_line) {
        return VP_ERR_INTERNAL;
    }
    t->log_full = true;
    vp_line_remove(t, i);
    vp_forget(t, v);
    t->n_active = (vp_idx_t)(t->n_active - 1u);
    n = t->n_line;
    t->dim = (int8_t)((n >= 2u) ? 1 : (n == 1u) ? 0 : -1);
    /* line[i - 1] and line[i] are now the neighbours v had (either may be missing) */
    for (h = 0; h < (uint32_t)t->v_init; ++h) {
        vp_ipoint_t q = t->vert[h].p;
        if (t->vstate[h] != (uint8_t)VP_TV_HIDDEN) {
            continue;
        }
        if (n >= 2u && ((i > 0u && vp_line_cmp(t, i - 1u, q) <= 0) || (i < n && vp_line_cmp(t, i, q) >= 0))) {
            continue;
        }
        if (tail == VP_NONE) {
            head = (vp_idx_t)h;
        } else {
            t->hid_next[tail] = (vp_idx_t)h;
        }
        tail = (vp_idx_t)h;
    }
    for (x = head, h = 0; x != VP_NONE && h < (uint32_t)VP_MAX_GENERATORS && err == VP_OK; ++h) {
        vp_idx_t next = t->hid_next[x];
        t->hid_next[x] = VP_NONE;
        t->vstate[x] = (uint8_t)VP_TV_UNUSED;
        err = vp_line_insert(t, x);
        x = next;
    }
    return err;
}

/* Reset the link[] marks of the polygon's first m vertices. */
static void vp_hole_unmark(vp_triangulation_t *t, uint32_t m)
{
    uint32_t k;
    for (k = 0; k < m; ++k) {
        t->link[vp_link_index(t->hole[k])] = VP_NONE;
    }
}

/* The star of active v (dim 2), counter-clockwise from the triangle after VP_VINF (so that VP_VINF, if
 * there, comes last): cavity[k] = (v, hole[k], hole[k+1]) and (bnd[k], bnd_edge[k]) the triangle across
 * the edge hole[k] -> hole[k+1] with that edge's index in it. Checks the star (each triangle is live and
 * holds v, the ring closes, neighbours agree, the polygon's vertices are distinct: marked in link[] with
 * VP_LINK_HOLE, which the caller resets; distinct vertices also bound the walk); *pd = size, *pnfin =
 * finite vertices of the polygon. One walk from vtri[v], and for a hull vertex whose walk did not end
 * with VP_VINF a second one from the triangle after it. Nothing else changes. */
static vp_err_t vp_star_collect(vp_triangulation_t *t, vp_idx_t v, uint32_t *pd, uint32_t *pnfin)
{
    vp_idx_t start = t->vtri[v];
    uint32_t d = 0, nfin = 0, pass;
    for (pass = 0; pass < 2u; ++pass) {
        vp_idx_t cur = start, after_inf = VP_NONE;
        d = 0;
        nfin = 0;
        for (;;) {
            const vp_tri_t *tr, *ot;
            uint32_t i, j;
            vp_idx_t c, c2, o;
            if (d > (uint32_t)VP_MAX_GENERATORS || !vp_slot_live(t, cur) ||
                (i = vp_index_in(&t->tri[cur], v)) == 3u) {
                vp_hole_unmark(t, d);
                return VP_ERR_INTERNAL;
            }
            tr = &t->tri[cur];
            c = tr->v[vp_next3[i]];
            c2 = tr->v[vp_prev3[i]];
            o = tr->n[i];
            if (!vp_slot_live(t, o) || vp_index_in(&t->tri[o], v) != 3u || t->link[vp_link_index(c)] != VP_NONE) {
                vp_hole_unmark(t, d);
                return VP_ERR_INTERNAL;
            }
            ot = &t->tri[o];
            j = vp_edge_ending(ot, c); /* the edge c2 -> c */
            if (ot->n[j] != cur || ot->v[vp_next3[j]] != c2 || ot->v[vp_prev3[j]] != c) {
                vp_hole_unmark(t, d);
                return VP_ERR_INTERNAL;
            }
            t->link[vp_link_index(c)] = VP_LINK_HOLE;
            t->cavity[d] = cur;
            t->hole[d] = c;
            t->bnd[d] = o;
            t->bnd_edge[d] = (uint8_t)j;
            nfin += (c != VP_VINF) ? 1u : 0u;
            ++d;
            cur = tr->n[vp_next3[i]];
            if (c == VP_VINF) {
                after_inf = cur;
            }
            if (cur == start) {
                break;
            }
        }
        if (d < 3u) {
            vp_hole_unmark(t, d);
            return VP_ERR_INTERNAL;
        }
        if (after_inf == VP_NONE || after_inf == start) {
            break; /* VP_VINF is not there, or comes last */
        }
        vp_hole_unmark(t, d); /* a hull vertex: walk again from the triangle after VP_VINF */
        start = after_inf;
    }
    *pd = d;
    *pnfin = nfin;
    return VP_OK;
}

/* Are the polygon's finite vertices collinear? (they are distinct points) */
static bool vp_hole_collinear(const vp_triangulation_t *t, uint32_t d)
{
    vp_idx_t a = VP_NONE, b = VP_NONE;
    uint32_t k;
    for (k = 0; k < d; ++k) {
        vp_idx_t x = t->hole[k];
        if (x == VP_VINF) {
            continue;
        }
        if (a == VP_NONE) {
            a = x;
        } else if (b == VP_NONE) {
            b = x;
        } else if (vp_orient_inline(t->vert[a].p, t->vert[b].p, t->vert[x].p) != 0) {
            return false;
        }
    }
    return true;
}

/* The ear (hole[ia], hole[ib], hole[ic]) of the current polygon hole[0..m): VP_NONE when it is a triangle
 * of the triangulation without the removed vertex, else a vertex that blocks it (the tip itself for a
 * finite ear that is not counter-clockwise). An ear is accepted when no other vertex of the polygon is in
 * conflict with it, nor on it (closed triangle, closed hull edge) while on its circle / plane. As the
 * polygon's edges are edges of the new triangulation, a conflict from outside the polygon would cross one
 * of them, which is impossible: the polygon's vertices suffice. Cost: m conflict tests. */
static vp_idx_t vp_ear_blocker(const vp_triangulation_t *t, uint32_t m, uint32_t ia, uint32_t ib, uint32_t ic)
{
    vp_idx_t a = t->hole[ia], b = t->hole[ib], c = t->hole[ic];
    vp_idx_t ear[3];
    uint32_t k;
    ear[0] = a;
    ear[1] = b;
    ear[2] = c;
    if (a != VP_VINF && b != VP_VINF && c != VP_VINF &&
        vp_orient_inline(t->vert[a].p, t->vert[b].p, t->vert[c].p) <= 0) {
        return b;
    }
    /* the m - 3 other vertices, from the one after c (ia, ib, ic are consecutive). Which blocker is
     * found first does not matter: an ear is cut exactly when it has none */
    for (k = (ic + 1u == m) ? 0u : ic + 1u; k != ia; k = (k + 1u == m) ? 0u : k + 1u) {
        vp_idx_t x = t->hole[k];
        int r;
        if (x == VP_VINF) {
            continue;
        }
        r = vp_side(t, ear, t->vert[x].p, t->vert[x].w);
        if (r > 0 || (r == 0 && vp_on_closed(t, ear, t->vert[x].p))) {
            return x;
        }
    }
    return VP_NONE;
}

/* Ear elimination on the polygon hole[0..d) (marked in link[]): cut accepted ears until three vertices
 * remain; stack[j] = position of the j-th tip in the polygon as it was then. hole[] and hole_blk[] are
 * compacted as ears go; the marks are reset. A blocked ear is tested again only when its blocker has
 * been cut or its neighbours changed. Fails (VP_ERR_INTERNAL) only if no ear is found, which a valid
 * triangulation excludes. Cost: O(d) ear tests of O(d) each per cut in the worst case, O(d^2) typically. */
static vp_err_t vp_ear_plan(vp_triangulation_t *t, uint32_t d)
{
    uint32_t m = d, pos = 0, fails = 0, j = 0, k, guard;
    vp_err_t err = VP_OK;
    for (k = 0; k < d; ++k) {
        t->hole_blk[k] = VP_NONE;
    }
    for (guard = 0; m > 3u && err == VP_OK && guard < d * d + d; ++guard) {
        uint32_t ia = (pos + m - 1u) % m, ic = (pos + 1u) % m;
        vp_idx_t blk = t->hole_blk[pos];
        if (fails >= m) {
            err = VP_ERR_INTERNAL;
            break;
        }
        if (blk == VP_NONE || t->link[vp_link_index(blk)] == VP_NONE) {
            blk = vp_ear_blocker(t, m, ia, pos, ic);
            t->hole_blk[pos] = blk;
        }
        if (blk != VP_NONE) {
            ++fails;
            pos = ic;
            continue;
        }
        /* cut the ear at pos */
        t->stack[j++] = (vp_idx_t)pos;
        t->link[vp_link_index(t->hole[pos])] = VP_NONE;
        for (k = pos; k + 1u < m; ++k) {
            t->hole[k] = t->hole[k + 1u];
            t->hole_blk[k] = t->hole_blk[k + 1u];
        }
        --m;
        ia = (pos == 0u) ? m - 1u : pos - 1u;
        ic = pos % m;
        t->hole_blk[ia] = VP_NONE;
        t->hole_blk[ic] = VP_NONE;
        pos = ia;
        fails = 0;
    }
    if (err == VP_OK && m > 3u) {
        err = VP_ERR_INTERNAL;
    }
    if (err == VP_OK && t->hole[0] != VP_VINF && t->hole[1] != VP_VINF && t->hole[2] != VP_VINF &&
        vp_orient_inline(t->vert[t->hole[0]].p, t->vert[t->hole[1]].p, t->vert[t->hole[2]].p) <= 0) {
        err = VP_ERR_INTERNAL;
    }
    vp_hole_unmark(t, m);
    return err;
}

/* Replace the star of v by the planned ears, reusing its slots: d - 2 triangles, the last two slots are
 * freed. Replays the plan with the edges' owners: (bnd[k], bnd_edge[k]) is the triangle beyond the edge
 * hole[k] -> hole[k+1] of the current polygon and that edge's index in it. Returns the hidden vertices
 * of the star as one list (hid_next), now UNUSED, for the caller to insert again. */
static vp_idx_t vp_hole_commit(vp_triangulation_t *t, vp_idx_t v, uint32_t d)
{
    vp_idx_t head = VP_NONE, tail = VP_NONE, h;
    uint32_t k, j, m = d;
    for (k = 0; k < d; ++k) {
        const vp_tri_t *tr = &t->tri[t->cavity[k]];
        t->hole[k] = tr->v[vp_next3[vp_index_in(tr, v)]];
        (void)vp_hid_take(t, t->cavity[k], &head, &tail);
    }
    for (h = head, k = 0; h != VP_NONE && k < (uint32_t)VP_MAX_GENERATORS; ++k) {
        t->vstate[h] = (uint8_t)VP_TV_UNUSED;
        h = t->hid_next[h];
    }
    for (k = 0; k + 2u < d; ++k) {
        vp_log_dead(t, t->cavity[k]); /* refilled in place: a triangle gone and a new one */
        vp_log_new(t, t->cavity[k]);
    }
    vp_slot_free(t, t->cavity[d - 2u]);
    vp_slot_free(t, t->cavity[d - 1u]);
    for (j = 0; j + 2u < d; ++j) {
        vp_idx_t s = t->cavity[j];
        vp_tri_t *tr = &t->tri[s];
        uint32_t pos, ia, ic, i;
        if (m > 3u) {
            pos = t->stack[j];
            ia = (pos + m - 1u) % m;
            ic = (pos + 1u) % m;
        } else {
            ia = 0;
            pos = 1;
            ic = 2;
        }
        tr->v[0] = t->hole[ia];
        tr->v[1] = t->hole[pos];
        tr->v[2] = t->hole[ic];
        tr->n[0] = t->bnd[pos]; /* across hole[pos] -> hole[ic] */
        tr->n[2] = t->bnd[ia];  /* across hole[ia] -> hole[pos] */
        t->tri[t->bnd[pos]].n[t->bnd_edge[pos]] = s;
        t->tri[t->bnd[ia]].n[t->bnd_edge[ia]] = s;
        if (m == 3u) {
            tr->n[1] = t->bnd[ic]; /* across hole[ic] -> hole[ia] */
            t->tri[t->bnd[ic]].n[t->bnd_edge[ic]] = s;
        } else {
            tr->n[1] = VP_NONE; /* set by the triangle on the other side */
            t->bnd[ia] = s;     /* the new edge hole[ia] -> hole[ic] belongs to s, as its edge 1 */
            t->bnd_edge[ia] = 1u;
            for (k = pos; k + 1u < m; ++k) {
                t->hole[k] = t->hole[k + 1u];
                t->bnd[k] = t->bnd[k + 1u];
                t->bnd_edge[k] = t->bnd_edge[k + 1u];
            }
            --m;
        }
        for (i = 0; i < 3u; ++i) {
            if (tr->v[i] != VP_VINF) {
                t->vtri[tr->v[i]] = s;
            }
        }
    }
    vp_forget(t, v);
    t->n_active = (vp_idx_t)(t->n_active - 1u);
    t->n_tri = (vp_idx_t)(t->n_tri - 2u);
    t->hint = t->cavity[0];
    return head;
}

/* The remaining active vertices are collinear (or fewer than three): every finite triangle is in v's
 * star, every other one is a ghost next to it. Free them all and insert the remaining vertices again into
 * an empty line, the active ones in their order along it, then the hidden ones (by the line's rules; one
 * off the line lifts it to two dimensions again). Capacity and consistency are checked first. */
static vp_err_t vp_remove_rebuild(vp_triangulation_t *t, vp_idx_t v, uint32_t d, uint32_t hidden)
{
    uint32_t k, total = 0, outer = 0, need, start = 0;
    vp_idx_t head = VP_NONE, tail = VP_NONE, h;
    vp_err_t err = VP_OK;
    /* all triangles are the star and the distinct triangles beyond it */
    for (k = 0; k < d; ++k) {
        t->mark[t->cavity[k]] = VP_MARK_CAVITY;
    }
    for (k = 0; k < d; ++k) {
        if (t->mark[t->bnd[k]] == 0u) {
            t->mark[t->bnd[k]] = VP_MARK_OUTSIDE;
            ++outer;
        }
        total += (t->hole[k] != VP_VINF) ? 1u : 0u;
    }
    for (k = 0; k < d; ++k) {
        t->mark[t->cavity[k]] = 0;
        t->mark[t->bnd[k]] = 0;
    }
    total += hidden;
    need = (total >= 3u) ? 2u * total - 2u : 0u;
    if (d + outer != t->n_tri) {
        return VP_ERR_INTERNAL;
    }
    if (need > t->n_tri && (uint32_t)t->n_tri + vp_slots_available(t, need - t->n_tri) < need) {
        return VP_ERR_CAPACITY;
    }
    t->log_full = true; /* a change of dimension */
    for (k = 0; k < d; ++k) {
        (void)vp_hid_take(t, t->cavity[k], &head, &tail);
    }
    for (k = 0; k < d; ++k) {
        if (vp_tri_live(&t->tri[t->bnd[k]])) {
            vp_slot_free(t, t->bnd[k]);
        }
    }
    for (k = 0; k < d; ++k) {
        vp_slot_free(t, t->cavity[k]);
        if (t->hole[k] == VP_VINF) {
            start = k + 1u;
        } else {
            t->vstate[t->hole[k]] = (uint8_t)VP_TV_UNUSED;
            t->vtri[t->hole[k]] = VP_NONE;
        }
    }
    for (h = head, k = 0; h != VP_NONE && k < (uint32_t)VP_MAX_GENERATORS; ++k) {
        t->vstate[h] = (uint8_t)VP_TV_UNUSED;
        h = t->hid_next[h];
    }
    vp_forget(t, v);
    t->n_tri = 0;
    t->n_active = 0;
    t->n_line = 0;
    t->dim = -1;
    t->hint = VP_NONE;
    /* the active ones from the one after VP_VINF: their order along the line */
    for (k = 0; k < d && err == VP_OK; ++k) {
        vp_idx_t x = t->hole[(start + k) % d];
        if (x != VP_VINF) {
            err = vp_line_insert(t, x);
        }
    }
    for (h = head, k = 0; h != VP_NONE && k < (uint32_t)VP_MAX_GENERATORS && err == VP_OK; ++k) {
        vp_idx_t next = t->hid_next[h];
        t->hid_next[h] = VP_NONE;
        err = vp_insert_any(t, h);
        h = next;
    }
    return err;
}

/* dim 2, v active. */
static vp_err_t vp_remove_2d(vp_triangulation_t *t, vp_idx_t v)
{
    uint32_t d = 0, nfin = 0, hidden = 0, k, need;
    vp_idx_t h;
    vp_err_t err = vp_star_collect(t, v, &d, &nfin);
    if (err != VP_OK) {
        return err;
    }
    for (k = 0; k < d; ++k) {
        for (h = t->hid_head[t->cavity[k]]; h != VP_NONE && hidden <= (uint32_t)VP_MAX_GENERATORS;
             h = t->hid_next[h]) {
            ++hidden;
        }
    }
    if (hidden > (uint32_t)VP_MAX_GENERATORS) {
        vp_hole_unmark(t, d);
        return VP_ERR_INTERNAL;
    }
    if ((uint32_t)t->n_active - 1u < 3u || ((uint32_t)t->n_active - 1u == nfin && vp_hole_collinear(t, d))) {
        vp_hole_unmark(t, d);
        return vp_remove_rebuild(t, v, d, hidden);
    }
    /* the star's d slots take d - 2 triangles; each hidden vertex inserted again may need 2 more */
    need = (hidden > 1u) ? 2u * hidden - 2u : 0u;
    if (vp_slots_available(t, need) < need) {
        vp_hole_unmark(t, d);
        return VP_ERR_CAPACITY;
    }
    err = vp_ear_plan(t, d);
    if (err != VP_OK) {
        return err;
    }
    h = vp_hole_commit(t, v, d);
    for (k = 0; h != VP_NONE && k < (uint32_t)VP_MAX_GENERATORS && err == VP_OK; ++k) {
        vp_idx_t next = t->hid_next[h];
        t->hid_next[h] = VP_NONE;
        err = vp_insert_2d(t, h);
        h = next;
    }
    return err;
}

/* ---- validation ------------------------------------------------------------------------------ */
/* Walk around v from triangle start, counter-clockwise: out[0..cap) gets the vertex after v in each
 * triangle, *count the number of triangles; *after_inf (if not NULL) the triangle that follows the one
 * where VP_VINF comes after v (VP_NONE if none). False if the ring does not close or is inconsistent. */
static bool vp_ring_walk(const vp_triangulation_t *t, vp_idx_t v, vp_idx_t start, vp_idx_t *out, uint32_t cap,
                         uint32_t *count, vp_idx_t *after_inf)
{
    vp_idx_t cur = start;
    uint32_t n = 0;
    if (after_inf != NULL) {
        *after_inf = VP_NONE;
    }
    while (n < (uint32_t)VP_MAX_TRIANGLES) {
        const vp_tri_t *tr;
        uint32_t i;
        if (!vp_slot_live(t, cur)) {
            return false;
        }
        tr = &t->tri[cur];
        i = vp_index_in(tr, v);
        if (i == 3u) {
            return false;
        }
        if (n < cap) {
            out[n] = tr->v[vp_next3[i]];
        }
        ++n;
        if (after_inf != NULL && tr->v[vp_next3[i]] == VP_VINF) {
            *after_inf = tr->n[vp_next3[i]];
        }
        cur = tr->n[vp_next3[i]];
        if (cur == start) {
            *count = n;
            return true;
        }
    }
    return false;
}

/* Live count, free list, scratch at rest. */
static bool vp_check_slots(const vp_triangulation_t *t)
{
    uint32_t s, live = 0, steps = 0;
    vp_idx_t f;
    if (t->n_slots > VP_MAX_TRIANGLES || t->n_tri > t->n_slots) {
        return false;
    }
    for (s = 0; s < t->n_slots; ++s) {
        live += vp_tri_live(&t->tri[s]) ? 1u : 0u;
    }
    if (live != t->n_tri) {
        return false;
    }
    for (f = t->free_head; f != VP_NONE; f = t->tri[f].n[0]) {
        if (f >= t->n_slots || vp_tri_live(&t->tri[f]) || ++steps > (uint32_t)(t->n_slots - t->n_tri)) {
            return false;
        }
    }
    for (s = 0; s < (uint32_t)t->n_slots; ++s) {
        if (t->mark[s] != 0u) {
            return false;
        }
    }
    for (s = 0; s < (uint32_t)t->v_init; ++s) {
        if (t->link[s] != VP_NONE) {
            return false;
        }
    }
    return t->link[VP_LINK_INF] == VP_NONE && t->v_init <= VP_MAX_GENERATORS && t->v_end <= t->v_init;
}

/* States, n_active, vertex -> triangle links. */
static bool vp_check_vertices(const vp_triangulation_t *t)
{
    uint32_t v, active = 0;
    for (v = 0; v < (uint32_t)t->v_init; ++v) {
        const vp_tvert_t *x = &t->vert[v];
        const uint8_t state = t->vstate[v];
        const vp_idx_t xt = t->vtri[v];
        if (state > (uint8_t)VP_TV_HIDDEN) {
            return false;
        }
        if (state == (uint8_t)VP_TV_ACTIVE) {
            ++active;
        }
        if (state == (uint8_t)VP_TV_ACTIVE && t->dim == 2) {
            if (!vp_slot_live(t, xt) || vp_index_in(&t->tri[xt], (vp_idx_t)v) == 3u) {
                return false;
            }
        } else if (xt != VP_NONE) {
            return false;
        }
        if (t->weighted && state != (uint8_t)VP_TV_UNUSED && (x->w < 0 || x->w >= VP_WEIGHT_LIMIT)) {
            return false;
        }
        if (!t->weighted && x->w != 0) {
            return false;
        }
    }
    return active == t->n_active;
}

/* dim <= 1: the line holds exactly the active vertices, strictly ordered, not dominated; hidden vertices
 * are duplicates that lost or dominated points on the line. */
static bool vp_check_line(const vp_triangulation_t *t)
{
    uint32_t n = t->n_line, i, v;
    if (t->n_tri != 0u || n != t->n_active || n > (uint32_t)VP_MAX_GENERATORS) {
        return false;
    }
    if ((t->dim == -1) != (n == 0u) || (t->dim == 0) != (n == 1u) || (t->dim == 1) != (n >= 2u)) {
        return false;
    }
    for (i = 0; i < n; ++i) {
        if (t->line[i] >= VP_MAX_GENERATORS || t->vstate[t->line[i]] != (uint8_t)VP_TV_ACTIVE) {
            return false;
        }
    }
    if (n == 2u && vp_same_point(t->vert[t->line[0]].p, t->vert[t->line[1]].p)) {
        return false;
    }
    for (i = 1; i + 1u < n; ++i) {
        const vp_tvert_t *l = &t->vert[t->line[i - 1u]], *d = &t->vert[t->line[i]], *r = &t->vert[t->line[i + 1u]];
        if (vp_orient_inline(t->vert[t->line[0]].p, t->vert[t->line[n - 1u]].p, d->p) != 0 ||
            vp_dot_sign(d->p, l->p, r->p) >= 0) {
            return false;
        }
        if (t->weighted && vp_power_test1d(l->p, l->w, r->p, r->w, d->p, d->w) <= 0) {
            return false;
        }
    }
    for (v = 0; v < (uint32_t)t->v_init; ++v) {
        const vp_tvert_t *h = &t->vert[v];
        if (t->vstate[v] != (uint8_t)VP_TV_HIDDEN) {
            continue;
        }
        if (n == 0u) {
            return false;
        }
        if (n == 1u) {
            i = 0;
        } else {
            if (vp_orient_inline(t->vert[t->line[0]].p, t->vert[t->line[n - 1u]].p, h->p) != 0) {
                return false;
            }
            i = vp_line_search(t, h->p);
        }
        if (i < n && vp_same_point(t->vert[t->line[i]].p, h->p)) {
            if (t->weighted && h->w > t->vert[t->line[i]].w) {
                return false;
            }
        } else {
            const vp_tvert_t *l, *r;
            if (i == 0u || i >= n) {
                return false;
            }
            l = &t->vert[t->line[i - 1u]];
            r = &t->vert[t->line[i]];
            if (vp_power_test1d(l->p, l->w, r->p, r->w, h->p, h->w) > 0) {
                return false;
            }
        }
    }
    return true;
}

/* One live triangle: its vertices, orientation, neighbour links (symmetric, on the same edge), and the
 * local Delaunay / regular property on each edge (the opposite vertex across is not in conflict). */
static bool vp_check_triangle(const vp_triangulation_t *t, vp_idx_t s)
{
    const vp_tri_t *tr = &t->tri[s];
    uint32_t i, j, inf = 0;
    for (i = 0; i < 3u; ++i) {
        vp_idx_t x = tr->v[i];
        if (x == VP_VINF) {
            ++inf;
        } else if (x >= VP_MAX_GENERATORS || t->vstate[x] != (uint8_t)VP_TV_ACTIVE) {
            return false;
        }
    }
    if (inf > 1u || tr->v[0] == tr->v[1] || tr->v[1] == tr->v[2] || tr->v[2] == tr->v[0]) {
        return false;
    }
    if (inf == 0u && vp_orient_inline(t->vert[tr->v[0]].p, t->vert[tr->v[1]].p, t->vert[tr->v[2]].p) <= 0) {
        return false;
    }
    for (i = 0; i < 3u; ++i) {
        vp_idx_t u = tr->n[i], a = tr->v[vp_next3[i]], b = tr->v[vp_prev3[i]], q;
        const vp_tri_t *ut;
        if (!vp_slot_live(t, u) || u == s) {
            return false;
        }
        ut = &t->tri[u];
        for (j = 0; j < 3u; ++j) {
            if (ut->n[j] == s && ut->v[vp_next3[j]] == b && ut->v[vp_prev3[j]] == a) {
                break;
            }
        }
        if (j == 3u) {
            return false;
        }
        if (tr->v[i] == VP_VINF && vp_tri_ghost(ut)) {
            return false; /* both sides of a hull edge outside */
        }
        q = ut->v[j];
        if (q != VP_VINF && vp_conflict(t, tr, t->vert[q].p, t->vert[q].w)) {
            return false;
        }
    }
    return true;
}

/* The ghosts form one cycle whose hull edges turn one way (no reversal) and wind once: with the outside
 * on the left the hull is walked clockwise, and the edge direction passes the +x axis exactly once. */
static bool vp_check_hull(const vp_triangulation_t *t, uint32_t n_ghosts)
{
    uint32_t s, count = 0, crossings = 0;
    vp_idx_t g0 = VP_NONE, g;
    for (s = 0; s < t->n_slots && g0 == VP_NONE; ++s) {
        if (vp_tri_live(&t->tri[s]) && vp_tri_ghost(&t->tri[s])) {
            g0 = (vp_idx_t)s;
        }
    }
    if (g0 == VP_NONE) {
        return false;
    }
    g = g0;
    do {
        const vp_tri_t *tr = &t->tri[g], *nt;
        uint32_t k = vp_inf_index(tr), kn;
        vp_idx_t a = tr->v[vp_next3[k]], b = tr->v[vp_prev3[k]], c, next = tr->n[vp_next3[k]];
        int64_t dx1, dy1, dx2, dy2;
        int o;
        bool up1, up2;
        nt = &t->tri[next];
        kn = vp_inf_index(nt);
        if (kn == 3u || nt->v[vp_next3[kn]] != b) {
            return false;
        }
        c = nt->v[vp_prev3[kn]];
        o = vp_orient_inline(t->vert[a].p, t->vert[b].p, t->vert[c].p);
        if (o > 0 || (o == 0 && vp_dot_sign(t->vert[b].p, t->vert[a].p, t->vert[c].p) >= 0)) {
            return false;
        }
        dx1 = (int64_t)t->vert[b].p.x - t->vert[a].p.x;
        dy1 = (int64_t)t->vert[b].p.y - t->vert[a].p.y;
        dx2 = (int64_t)t->vert[c].p.x - t->vert[b].p.x;
        dy2 = (int64_t)t->vert[c].p.y - t->vert[b].p.y;
        up1 = dy1 > 0 || (dy1 == 0 && dx1 > 0); /* direction angle in [0, pi) */
        up2 = dy2 > 0 || (dy2 == 0 && dx2 > 0);
        crossings += (up1 && !up2) ? 1u : 0u;
        g = next;
    } while (g != g0 && ++count < n_ghosts);
    return g == g0 && count + 1u == n_ghosts && crossings == 1u;
}

/* Every active vertex: its ring closes, and the rings together cover every incidence of a vertex with
 * a triangle. A ring is a cycle of distinct triangles around v, so it covers all of v's triangles (one
 * fan, a manifold vertex) exactly when the lengths add up. O(triangles). */
static bool vp_check_rings(const vp_triangulation_t *t)
{
    uint32_t v, s, rings = 0, incidences = 0;
    for (v = 0; v < (uint32_t)t->v_init; ++v) {
        uint32_t ring = 0;
        if (t->vstate[v] != (uint8_t)VP_TV_ACTIVE) {
            continue;
        }
        if (!vp_ring_walk(t, (vp_idx_t)v, t->vtri[v], NULL, 0, &ring, NULL) || ring < 2u) {
            return false;
        }
        rings += ring;
    }
    for (s = 0; s < t->n_slots; ++s) {
        if (vp_tri_live(&t->tri[s])) {
            incidences += vp_tri_ghost(&t->tri[s]) ? 2u : 3u;
        }
    }
    return rings == incidences;
}

/* Every hidden vertex lies in the hull and is not in conflict with a triangle containing it (found by a
 * deterministic visibility walk, which terminates in a regular triangulation, else by a scan). On an
 * edge or a vertex all triangles containing it agree, so one suffices. */
static bool vp_check_hidden_2d(const vp_triangulation_t *t)
{
    uint32_t v, steps;
    for (v = 0; v < (uint32_t)t->v_init; ++v) {
        const vp_tvert_t *h = &t->vert[v];
        vp_idx_t cur = t->hint, found = VP_NONE;
        if (t->vstate[v] != (uint8_t)VP_TV_HIDDEN) {
            continue;
        }
        for (steps = 0; steps < t->n_tri && vp_slot_live(t, cur) && found == VP_NONE; ++steps) {
            const vp_tri_t *tr = &t->tri[cur];
            uint32_t k = vp_inf_index(tr), i;
            vp_idx_t next = VP_NONE;
            if (k < 3u) {
                next = tr->n[k];
            } else {
                for (i = 0; i < 3u && next == VP_NONE; ++i) {
                    uint32_t e = (i + steps) % 3u;
                    if (vp_orient_inline(t->vert[tr->v[vp_next3[e]]].p, t->vert[tr->v[vp_prev3[e]]].p, h->p) < 0) {
                        next = tr->n[e];
                    }
                }
                if (next == VP_NONE) {
                    found = cur;
                }
            }
            cur = next;
        }
        if (found == VP_NONE && vp_scan(t, h->p, &found) != VP_OK) {
            return false;
        }
        if (vp_tri_ghost(&t->tri[found]) || !vp_contains(t, &t->tri[found], h->p) ||
            vp_conflict(t, &t->tri[found], h->p, h->w)) {
            return false;
        }
    }
    return true;
}

/* The hidden lists: in dim 2 each hidden vertex is in exactly the list of its live finite triangle hid_tri,
 * which contains it and is not in conflict with it; nothing else is listed. In dim <= 1 all lists are
 * empty. O(triangles + vertices). */
static bool vp_check_hidden_lists(const vp_triangulation_t *t)
{
    uint32_t s, v, listed = 0, hidden = 0;
    for (v = 0; v < (uint32_t)t->v_init; ++v) {
        bool is_hidden = t->vstate[v] == (uint8_t)VP_TV_HIDDEN;
        hidden += is_hidden ? 1u : 0u;
        if ((t->dim < 2 || !is_hidden) && (t->hid_tri[v] != VP_NONE || t->hid_next[v] != VP_NONE)) {
            return false;
        }
    }
    for (s = 0; s < (uint32_t)t->n_slots; ++s) {
        vp_idx_t h = t->hid_head[s];
        const vp_tri_t *tr = &t->tri[s];
        if (h == VP_NONE) {
            continue;
        }
        if (t->dim < 2 || !vp_slot_live(t, (vp_idx_t)s) || vp_tri_ghost(tr)) {
            return false;
        }
        while (h != VP_NONE) {
            const vp_tvert_t *x;
            if (h >= t->v_init || ++listed > hidden) {
                return false;
            }
            x = &t->vert[h];
            if (t->vstate[h] != (uint8_t)VP_TV_HIDDEN || t->hid_tri[h] != s || !vp_contains(t, tr, x->p) ||
                vp_conflict(t, tr, x->p, x->w)) {
                return false;
            }
            h = t->hid_next[h];
        }
    }
    return t->dim < 2 || listed == hidden;
}

static bool vp_check_2d(const vp_triangulation_t *t)
{
    uint32_t s, ghosts = 0;
    if (t->n_line != 0u || t->n_active < 3u || (uint32_t)t->n_tri != 2u * t->n_active - 2u) {
        return false;
    }
    for (s = 0; s < t->n_slots; ++s) {
        if (!vp_tri_live(&t->tri[s])) {
            continue;
        }
        if (!vp_check_triangle(t, (vp_idx_t)s)) {
            return false;
        }
        ghosts += vp_tri_ghost(&t->tri[s]) ? 1u : 0u;
    }
    return vp_check_hull(t, ghosts) && vp_check_rings(t) && vp_check_hidden_2d(t);
}

/* ---- public API ------------------------------------------------------------------------------ */
void vp_tri_log_reset(vp_triangulation_t *t)
{
    VP_ASSERT(t != NULL);
    t->n_log_dead = 0;
    t->n_log_new = 0;
    t->log_full = false;
}

void vp_tri_init(vp_triangulation_t *t, bool weighted)
{
    VP_ASSERT(t != NULL);
    t->n_slots = 0;
    t->free_head = VP_NONE;
    t->n_tri = 0;
    t->n_active = 0;
    t->dim = -1;
    t->weighted = weighted;
    t->n_line = 0;
    t->hint = VP_NONE;
    t->rng = VP_RNG_SEED;
    t->v_end = 0;
    t->v_init = 0;
    t->bulk = false;
    t->link[VP_LINK_INF] = VP_NONE;
    t->n_log_dead = 0;
    t->n_log_new = 0;
    t->log_full = false;
}

/* Bring the vertex entries up to v (included) into use, as vp_tri_init would leave them (v < capacity). */
static void vp_vert_grow(vp_triangulation_t *t, vp_idx_t v)
{
    uint32_t i;
    for (i = t->v_init; i <= (uint32_t)v; ++i) {
        vp_forget(t, (vp_idx_t)i);
        t->link[i] = VP_NONE; /* line[], hole[] and hole_blk[] are written before they are read */
    }
    if ((uint32_t)v >= (uint32_t)t->v_init) {
        t->v_init = (vp_idx_t)(v + 1u);
    }
}

vp_err_t vp_tri_insert(vp_triangulation_t *t, vp_idx_t v, vp_ipoint_t p, int64_t w)
{
    vp_tvert_t saved;
    vp_err_t err;
    uint32_t rng;
    vp_idx_t hint, v_init, saved_tri;
    uint8_t saved_state;
    VP_ASSERT(t != NULL);
    VP_ASSERT(v < VP_MAX_GENERATORS && vp_tri_vstate(t, v) == (uint8_t)VP_TV_UNUSED);
    if (v >= VP_MAX_GENERATORS || vp_tri_vstate(t, v) != (uint8_t)VP_TV_UNUSED) {
        return VP_ERR_INVALID;
    }
    if (t->weighted && (w < 0 || w >= VP_WEIGHT_LIMIT)) {
        return VP_ERR_INVALID;
    }
    v_init = t->v_init;
    vp_vert_grow(t, v);
    saved = t->vert[v];
    saved_tri = t->vtri[v];
    saved_state = t->vstate[v];
    rng = t->rng;
    hint = t->hint;
    t->vert[v].p = p;
    t->vert[v].w = t->weighted ? w : 0;
    t->vtri[v] = VP_NONE;
    if (t->dim == 2) {
        if (!t->bulk) {
            vp_jump(t, p);
        }
        err = vp_insert_2d(t, v);
    } else if (t->dim == 1 &&
               vp_orient_inline(t->vert[t->line[0]].p, t->vert[t->line[t->n_line - 1u]].p, p) != 0) {
        err = vp_lift_to_2d(t, v);
    } else {
        err = vp_line_insert(t, v);
    }
    if (err != VP_OK) {
        t->vert[v] = saved;
        t->vtri[v] = saved_tri;
        t->vstate[v] = saved_state;
        t->rng = rng;
        t->hint = hint;
        t->v_init = v_init; /* the entries grown for v read as unused again */
    } else if ((uint32_t)v >= (uint32_t)t->v_end) {
        t->v_end = (vp_idx_t)(v + 1u);
    }
    return err;
}

vp_err_t vp_tri_stage(vp_triangulation_t *t, vp_idx_t v, vp_ipoint_t p, int64_t w)
{
    VP_ASSERT(t != NULL);
    VP_ASSERT(v < VP_MAX_GENERATORS && vp_tri_vstate(t, v) == (uint8_t)VP_TV_UNUSED);
    if (v >= VP_MAX_GENERATORS || vp_tri_vstate(t, v) != (uint8_t)VP_TV_UNUSED) {
        return VP_ERR_INVALID;
    }
    if (t->weighted && (w < 0 || w >= VP_WEIGHT_LIMIT)) {
        return VP_ERR_INVALID;
    }
    vp_vert_grow(t, v);
    t->vert[v].p = p;
    t->vert[v].w = t->weighted ? w : 0;
    t->vtri[v] = VP_NONE;
    t->vstate[v] = (uint8_t)VP_TV_STAGED;
    return VP_OK;
}

vp_err_t vp_tri_insert_all(vp_triangulation_t *t, vp_idx_t n)
{
    vp_idx_t *o;
    uint32_t i;
    vp_err_t err = VP_OK;
    VP_ASSERT(t != NULL);
    if (n > VP_MAX_GENERATORS || t->dim != -1) {
        return VP_ERR_INVALID;
    }
    for (i = 0; i < n; ++i) {
        if (vp_tri_vstate(t, (vp_idx_t)i) != (uint8_t)VP_TV_STAGED) {
            return VP_ERR_INVALID;
        }
    }
    o = t->hole;
    vp_brio_order(t, o, n);
    t->bulk = true; /* Hilbert neighbours: the walk from the last insertion is short, no jump */
    for (i = 0; i < n && err == VP_OK; ++i) {
        vp_idx_t v = o[i];
#if VP_PREFETCH
        if (i + 2u < n) { /* the entries of the vertex after next (scattered: generator numbers) */
            vp_idx_t x = o[i + 2u];
            __builtin_prefetch(&t->vert[x], 1);
            __builtin_prefetch(&t->vtri[x], 1);
            __builtin_prefetch(&t->vstate[x], 1);
        }
#endif
        t->vstate[v] = (uint8_t)VP_TV_UNUSED;
        err = vp_tri_insert(t, v, t->vert[v].p, t->vert[v].w);
        if (err != VP_OK) {
            t->vstate[v] = (uint8_t)VP_TV_STAGED;
        }
    }
    t->bulk = false;
    for (i = 0; i < n; ++i) {
        o[i] = VP_NONE;
    }
    if (err == VP_OK && t->dim == 2) {
        vp_dup_canonical(t, n);
    }
    return err;
}

vp_err_t vp_tri_remove(vp_triangulation_t *t, vp_idx_t v)
{
    VP_ASSERT(t != NULL);
    VP_ASSERT(v < VP_MAX_GENERATORS);
    if (v >= VP_MAX_GENERATORS || vp_tri_vstate(t, v) == (uint8_t)VP_TV_UNUSED) {
        return VP_ERR_INVALID;
    }
    if (t->vstate[v] == (uint8_t)VP_TV_HIDDEN) {
        vp_hid_detach(t, v);
        vp_forget(t, v);
        if (t->dim < 2) {
            t->log_full = true;
        }
        return VP_OK;
    }
    if (t->dim < 2) {
        return vp_remove_line(t, v);
    }
    return vp_remove_2d(t, v);
}

vp_err_t vp_tri_locate(vp_triangulation_t *t, vp_ipoint_t p, vp_idx_t *tri)
{
    VP_ASSERT(t != NULL && tri != NULL);
    if (t->dim < 2) {
        return VP_ERR_STATE;
    }
    vp_jump(t, p);
    return vp_walk(t, p, tri);
}

vp_err_t vp_tri_ring(const vp_triangulation_t *t, vp_idx_t v, vp_idx_t *out, vp_idx_t cap, vp_idx_t *n)
{
    uint32_t count = 0, i;
    vp_idx_t begin;
    VP_ASSERT(t != NULL && n != NULL && (out != NULL || cap == 0u));
    *n = 0;
    if (v >= VP_MAX_GENERATORS || vp_tri_vstate(t, v) != (uint8_t)VP_TV_ACTIVE) {
        return VP_ERR_INVALID;
    }
    if (t->dim < 2) {
        for (i = 0; i < t->n_line && t->line[i] != v; ++i) {
        }
        if (i == t->n_line) {
            return VP_ERR_INTERNAL;
        }
        if (i > 0u && count < cap) {
            out[count++] = t->line[i - 1u];
        } else if (i > 0u) {
            *n = (vp_idx_t)count;
            return VP_ERR_CAPACITY;
        }
        if (i + 1u < t->n_line && count < cap) {
            out[count++] = t->line[i + 1u];
        } else if (i + 1u < t->n_line) {
            *n = (vp_idx_t)count;
            return VP_ERR_CAPACITY;
        }
        *n = (vp_idx_t)count;
        return VP_OK;
    }
    /* start after VP_VINF, so that a hull vertex lists VP_VINF last */
    if (!vp_ring_walk(t, v, t->vtri[v], NULL, 0, &count, &begin)) {
        return VP_ERR_INTERNAL;
    }
    if (begin == VP_NONE) {
        begin = t->vtri[v];
    }
    if (!vp_ring_walk(t, v, begin, out, cap, &count, NULL)) {
        return VP_ERR_INTERNAL;
    }
    if (count > cap) {
        *n = cap;
        return VP_ERR_CAPACITY;
    }
    *n = (vp_idx_t)count;
    return VP_OK;
}

vp_err_t vp_tri_validate(const vp_triangulation_t *t)
{
    VP_ASSERT(t != NULL);
    if (t->dim < -1 || t->dim > 2 || t->n_active > VP_MAX_GENERATORS) {
        return VP_ERR_INTERNAL;
    }
    if (!vp_check_slots(t) || !vp_check_vertices(t) || !vp_check_hidden_lists(t)) {
        return VP_ERR_INTERNAL;
    }
    if (t->dim < 2) {
        return vp_check_line(t) ? VP_OK : VP_ERR_INTERNAL;
    }
    return vp_check_2d(t) ? VP_OK : VP_ERR_INTERNAL;
}
