/*
 * vp_roadmap.c — triangulation of inflated circles -> roadmap (path points, edges, adjacency matrix),
 * built whole or updated locally after a change of the triangulation.
 *
 * Every Voronoi edge (dual of a triangulation edge between two active generators) and every piece of
 * the shrunk workspace boundary between two crossings is handled the same way: as a straight segment
 * from which the open inside of the relevant inflated circles is removed; what is left becomes roadmap
 * edges ("pieces"). Which circles are relevant:
 *  - power mode: a point of the power cell of g that lies inside any circle lies inside circle g
 *    (pow_k >= pow_g there), so a boundary piece in cell g needs circle g only and an edge of (a, b)
 *    circles a and b (which meet its line in the same points; both, for rounding: set_discs);
 *  - voronoi mode: a big circle k may reach into cells beyond its own. A cell h meets the open disc k
 *    only if |c_h - c_k| < 2 r_k, and the cells crossed by the segment from c_k to such a point form a
 *    chain of Delaunay neighbours that all satisfy the same bound, so a breadth-first search from k
 *    over neighbours within 2 r_k finds every cell that disc k reaches ("cut records").
 *
 * Ownership, which makes local updates possible: a Voronoi edge owns its pieces (and their cut points)
 * and the border entries where it leaves the workspace; a border entry owns its point and the boundary
 * pieces up to the next entry; a triangle owns its Voronoi vertex point. Geometry is computed from
 * canonically ordered inputs (generators and triangle vertices ordered by their grid points), so an
 * update produces bit for bit the coordinates a full build produces.
 * Where triangles share one circumcircle exactly (cocircular points, decided by the exact predicates)
 * the zero-length Voronoi edge between them is kept as a link between their two vertex points.
 */
#include "voroplan/vp_roadmap.h"

#include <string.h>

/* ---- declarations ------------------------------------------------------------------------------ */

enum { VP_END_POINT = 0, VP_END_TRI = 1, VP_END_BORDER = 2 };

/* One end of a segment to be cut: an existing point, a triangle's Voronoi vertex (created on first use)
 * or a border entry (its point created on first use). */
typedef struct {
    uint8_t type;
    vp_idx_t ref;
    vp_vec2_t p;
} vp_end_t;

/* The circles that may cut one segment. */
typedef struct {
    vp_idx_t first[2]; /* circles always tested (VP_NONE: none) */
    vp_idx_t cells[2]; /* voronoi mode: cells whose cut records are tested too */
} vp_discs_t;

typedef struct {
    const vp_roadmap_t *rm;
    const vp_discs_t *ds;
    int stage;
    vp_idx_t cur;
} vp_disc_iter_t;

static void disc_iter_start(vp_disc_iter_t *it, const vp_roadmap_t *rm, const vp_discs_t *ds);
static vp_idx_t disc_iter_next(vp_disc_iter_t *it);
static bool grid_less(const vp_gen_t *gen, vp_idx_t a, vp_idx_t b);
static bool gen_closer(const vp_gen_t *gen, bool weighted, vp_ipoint_t q, vp_idx_t a, vp_idx_t b);
static int32_t grid_clamp(vp_real v);
static bool tri_centre(const vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t ti,
                       vp_vec2_t *out);
static int tri_conflict(const vp_triangulation_t *t, vp_idx_t ti, vp_idx_t v);
static vp_err_t resolve_end(vp_roadmap_t *rm, const vp_end_t *e, vp_idx_t *pt);
static void grid_power(const vp_gen_t *gk, vp_vec2_t a, vp_real *e);
static bool disc_roots(const vp_gen_t *gk, const vp_end_t *ea, const vp_end_t *eb, vp_real *e);
static bool disc_interval(const vp_gen_t *gk, const vp_end_t *ea, const vp_end_t *eb, vp_real *lim);
static vp_err_t piece_point(vp_roadmap_t *rm, const vp_end_t *a, const vp_end_t *b, vp_real lam, uint8_t kind,
                           vp_idx_t *pt);
static vp_err_t emit_segment(vp_roadmap_t *rm, const vp_gen_t *gen, const vp_end_t *a, const vp_end_t *b,
                             const vp_discs_t *ds, vp_idx_t g0, vp_idx_t g1, vp_idx_t *head);
static void free_pieces(vp_roadmap_t *rm, vp_idx_t *head);
static vp_err_t border_insert(vp_roadmap_t *rm, int side, vp_vec2_t p, vp_idx_t ga, vp_idx_t gb, vp_idx_t *idx);
static void border_remove(vp_roadmap_t *rm, vp_idx_t b);
static void border_group(const vp_roadmap_t *rm, vp_idx_t b, vp_idx_t *lo, vp_idx_t *hi);
static vp_idx_t border_group_pt(const vp_roadmap_t *rm, vp_idx_t b, bool others);
static bool border_before(const vp_roadmap_t *rm, vp_vec2_t a, vp_vec2_t b);
static void border_group_sync(vp_roadmap_t *rm, vp_idx_t b);
static vp_err_t border_point(vp_roadmap_t *rm, vp_idx_t b, vp_idx_t *pt);
static void border_drop_pt(vp_roadmap_t *rm, vp_idx_t b);
static vp_idx_t border_at(const vp_roadmap_t *rm, vp_idx_t pos);
static vp_vec2_t border_p(const vp_roadmap_t *rm, const vp_border_t *bd);
static vp_real border_s(const vp_roadmap_t *rm, const vp_border_t *bd);
static void border_dirty_prev(vp_roadmap_t *rm, vp_idx_t pos);
static vp_err_t make_end(vp_roadmap_t *rm, int side, vp_real x, vp_real y, vp_idx_t a, vp_idx_t b, vp_idx_t tri,
                         vp_vec2_t v, vp_end_t *end, vp_idx_t *cross);
static vp_vec2_t bisector_foot(const vp_roadmap_t *rm, const vp_gen_t *ga, const vp_gen_t *gb);
static vp_err_t emit_bisector(vp_roadmap_t *rm, const vp_gen_t *gen, vp_vedge_t *ve, bool lo_inf, vp_vec2_t lo_v,
                              vp_idx_t lo_tri, bool hi_inf, vp_vec2_t hi_v, vp_idx_t hi_tri);
static vp_err_t emit_tri_edge(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t ti,
                              int e);
static vp_vedge_t *vedge_find(vp_roadmap_t *rm, vp_idx_t a, vp_idx_t b, bool create);
static void vedge_remove(vp_roadmap_t *rm, vp_idx_t a, vp_idx_t b);
static vp_err_t build_cut_records(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen,
                                  vp_idx_t n_gen);
#ifndef VP_NO_VORONOI_MODE
static void mark_cell(vp_roadmap_t *rm, vp_idx_t x);
static vp_err_t cut_add(vp_roadmap_t *rm, vp_idx_t cell, vp_idx_t circle);
static void cut_unlink(vp_idx_t *head, vp_idx_t *next, vp_idx_t r);
static void cut_drop_circle(vp_roadmap_t *rm, vp_idx_t k);
static void cut_drop_cell(vp_roadmap_t *rm, vp_idx_t x);
static void search_start(vp_roadmap_t *rm);
static vp_err_t reach_from(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t k);
static vp_err_t redo_cells(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen);
#endif
static vp_err_t apply_log(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen);
static vp_err_t emit_gap(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t pos);
static vp_err_t redo_gaps(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, bool all);
static void set_discs(const vp_roadmap_t *rm, vp_discs_t *ds, vp_idx_t a, vp_idx_t b);

/* ---- small helpers ----------------------------------------------------------------------------- */

/* grid units per metre (exact) */
#define RM_GRID_SCALE ((vp_real)((int32_t)1 << VP_GRID_BITS))

/* The canonical order of generators: by grid point (distinct for active generators). */
static bool grid_less(const vp_gen_t *gen, vp_idx_t a, vp_idx_t b)
{
    return gen[a].g.x < gen[b].g.x || (gen[a].g.x == gen[b].g.x && gen[a].g.y < gen[b].g.y);
}

/* A Voronoi edge of (a, b) is cut by both circles in both modes. In power mode they meet the bisector
 * in the same points, but only in exact arithmetic: beside a huge circle the computed edge lies
 * ~1e-8 m off the radical axis, which the huge circle crosses at a grazing angle (~ h / r), so its
 * cut alone may leave a point millimetres inside the small circle (fuzz G5); the union keeps every
 * cut point outside both circles as computed. */
static void set_discs(const vp_roadmap_t *rm, vp_discs_t *ds, vp_idx_t a, vp_idx_t b)
{
    ds->first[0] = a;
    ds->first[1] = b;
    ds->cells[0] = rm->weighted ? VP_NONE : a;
    ds->cells[1] = rm->weighted ? VP_NONE : b;
}

static void disc_iter_start(vp_disc_iter_t *it, const vp_roadmap_t *rm, const vp_discs_t *ds)
{
    it->rm = rm;
    it->ds = ds;
    it->stage = 0;
    it->cur = VP_NONE;
}

static vp_idx_t disc_iter_next(vp_disc_iter_t *it)
{
    while (it->stage < 4) {
        if (it->stage < 2) {
            vp_idx_t k = it->ds->first[it->stage];
            it->stage++;
            if (k != VP_NONE) {
                return k;
            }
            continue;
        }
        /* stages 2 and 3: the cut records of a cell (voronoi mode only: cells[] are VP_NONE in power mode) */
#ifdef VP_NO_VORONOI_MODE
        it->stage++;
#else
        if (it->cur == VP_NONE) {
            vp_idx_t cell = it->ds->cells[it->stage - 2];
            it->cur = (cell == VP_NONE) ? VP_NONE : it->rm->cut_head[cell];
        } else {
            it->cur = it->rm->cut_next[it->cur];
        }
        if (it->cur == VP_NONE) {
            it->stage++;
            continue;
        }
        return it->rm->cut_circle[it->cur];
#endif
    }
    return VP_NONE;
}

/* Circumcentre (voronoi mode) or power centre (power mode) of finite triangle ti: its exact value
 * rounded once (vp_power_centre), so that it depends neither on how the triangle is stored nor on which
 * triangles of an exactly cocircular vertex exist (they depend on the order of updates: fuzz G9's
 * variant, each triangle's own rounding put them an ulp apart). Floating-point solves lost it: from a
 * huge circle's centre, squares of ~15 km (fuzz G5, G5b: metres off), a determinant of near-collinear
 * centres rounded to 0 (G8: taken as at infinity), numerators of 1e14 for 3e4 with a far circle and two
 * a grid step apart (G15: at the far circle's centre, 12 km off). False when the grid points are
 * collinear (the edge then runs to infinity, as in dimension 1). */
static bool tri_centre(const vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t ti,
                       vp_vec2_t *out)
{
    const vp_tri_t *tr = &t->tri[ti];
    const vp_gen_t *a = &gen[tr->v[0]], *b = &gen[tr->v[1]], *c = &gen[tr->v[2]];
    if (ti < rm->n_tri_init && rm->tri_pt[ti] != VP_NONE) {
        *out = rm->pt[rm->tri_pt[ti]]; /* made by another of its edges: the same value */
        return true;
    }
    return vp_power_centre(&a->g, a->w, &b->g, b->w, &c->g, c->w, out);
}

/* Exact in-circle / power test of finite triangle ti against vertex v. */
static int tri_conflict(const vp_triangulation_t *t, vp_idx_t ti, vp_idx_t v)
{
    const vp_tri_t *tr = &t->tri[ti];
    const vp_tvert_t *a = &t->vert[tr->v[0]], *b = &t->vert[tr->v[1]], *c = &t->vert[tr->v[2]];
    if (t->weighted) {
        return vp_power_test(a->p, a->w, b->p, b->w, c->p, c->w, t->vert[v].p, t->vert[v].w);
    }
    return vp_incircle(a->p, b->p, c->p, t->vert[v].p);
}

/* ---- points, edges, pieces --------------------------------------------------------------------- */

static vp_err_t resolve_end(vp_roadmap_t *rm, const vp_end_t *e, vp_idx_t *pt)
{
    vp_idx_t *slot;
    uint8_t kind;
    if (e->type == VP_END_POINT) {
        *pt = e->ref;
        return VP_OK;
    }
    if (e->type == VP_END_TRI) {
        slot = &rm->tri_pt[e->ref];
        kind = VP_PT_VERTEX;
    } else {
        slot = &rm->border[e->ref].pt;
        if (*slot == VP_NONE) {
            return border_point(rm, e->ref, pt);
        }
        kind = VP_PT_BOUNDARY;
    }
    if (*slot == VP_NONE) {
        vp_err_t err = vp_roadmap_add_point(rm, e->p, kind, slot);
        if (err != VP_OK) {
            return err;
        }
    }
    *pt = *slot;
    return VP_OK;
}

/* The power of a to gk's circle on the grid, e[2] (the grid cut's first stage): the exact power
 * at a's grid point ag (vp_power_diff) plus its change to a; e[0], e[1] = a - c as (ag - g) rounded once
 * plus a - ag (exact, under half a grid step). */
static VP_NOINLINE void grid_power(const vp_gen_t *gk, vp_vec2_t a, vp_real *e)
{
    vp_ipoint_t ag;
    int64_t w[2];
    vp_real ox, oy;
    ag.x = grid_clamp(a.x);
    ag.y = grid_clamp(a.y);
    w[0] = gk->w;
    w[1] = 0;
    if (w[0] == 0 && vp_grid_weight(gk->c.r, &w[0]) != VP_OK) {
        w[0] = 0; /* not reached: the radius is a grid value in range */
    }
    ox = a.x - vp_grid_to_real(ag.x);
    oy = a.y - vp_grid_to_real(ag.y);
    e[0] = (vp_real)((int64_t)ag.x - gk->g.x) / RM_GRID_SCALE;
    e[1] = (vp_real)((int64_t)ag.y - gk->g.y) / RM_GRID_SCALE;
    e[2] = vp_power_diff(&ag, &gk->g, &ag, w) / (RM_GRID_SCALE * RM_GRID_SCALE);
    e[2] += VP_REAL(2.0) * (e[0] * ox + e[1] * oy) + (ox * ox + oy * oy);
    e[0] += ox;
    e[1] += oy;
}

/* disc_interval for a circle larger than the segment's coordinates, on the grid (see there), of the
 * segment ea-eb, its second stage: from e = grid_power's, e[0], e[1] = (l0, l1). The stages are apart
 * and take few arguments, so that little is on the stack while vp_power_diff runs: Cortex-M0+'s worst
 * stack runs through them. */
static VP_NOINLINE bool disc_roots(const vp_gen_t *gk, const vp_end_t *ea, const vp_end_t *eb, vp_real *e)
{
    const vp_real dx = eb->p.x - ea->p.x, dy = eb->p.y - ea->p.y, alpha = dx * dx + dy * dy;
    const vp_real r2 = gk->c.r * gk->c.r, ex = e[0], ey = e[1], pw = e[2];
    vp_real cross, beta, disc, sq, q, la, lb;
    if (!(alpha > VP_REAL(0.0))) {
        e[0] = VP_REAL(-1.0);
        e[1] = VP_REAL(2.0);
        return pw < VP_REAL(0.0);
    }
    cross = dx * ey - dy * ex;
    beta = dx * ex + dy * ey;
    disc = alpha * r2 <= beta * beta ? alpha * r2 - cross * cross : beta * beta - alpha * pw;
    if (!(disc > VP_REAL(0.0))) {
        return false;
    }
    sq = VP_SQRT(disc);
    q = beta < VP_REAL(0.0) ? sq - beta : -(beta + sq); /* -(beta + sign(beta) sq), no cancellation */
    la = q / alpha;
    lb = pw / q;
    e[0] = la < lb ? la : lb;
    e[1] = la < lb ? lb : la;
    return true;
}

/* The open interval (l0, l1) of the segment parameter inside circle k, false if the segment's line
 * misses the open disc; a segment of one point (alpha 0) is wholly inside or outside. The segment is
 * a + lam (dx, dy), alpha = dx^2 + dy^2; on it the power to the circle is alpha lam^2 + 2 beta lam + P,
 * beta = (dx, dy) . (a - c), P = |a - c|^2 - r^2; lim[0], lim[1] = (l0, l1); in floating point, as
 * before (the discriminant as alpha r^2 - cross^2, see below), for a circle no larger than the segment's
 * coordinates (|a.x| + |a.y| + |dx| + |dy|: emit_segment chooses). For a larger one (beside a workspace,
 * a circle of kilometres) grid_power and disc_roots, which avoid these float cancellations:
 *  - P is taken on the grid, where the circle is exact (its centre a grid point, its radius a grid
 *    value: gen_fill), from a's grid point ag: the
 *    exact power at ag (vp_power_diff) plus its change to a (a - ag exact, under half a grid step),
 *    and a - c as (ag - g) rounded once plus a - ag. In floating point |a - c|^2 - r^2 cancels to the
 *    resolution of r^2 (32 m^2 at 21 km in float): a 21 km circle's cut of a border side came 0.8 mm
 *    short, leaving a piece in its cell inside a 0.5 m circle (fuzz G40,
 *    regress_huge_circle_cut_on_grid);
 *  - the discriminant alpha (r^2 - h^2), h the centre's distance from the line, is taken as
 *    alpha r^2 - cross^2 when alpha r^2 <= beta^2 (a small circle seen from afar: beta^2 - alpha P has
 *    two terms growing with the square of the distance from a: a 24 km edge past a 1 m circle, 5e16
 *    against 6e8, fuzz G11; a 15 m border side past a 1 cm circle, fuzz G10), else as beta^2 - alpha P
 *    (a huge circle near a: r^2 and cross^2 agree to its float resolution, 32 m^2 at 21 km);
 *  - the root nearer lam = 0 is P / (alpha x the other one) (Vieta), not a difference of -beta and
 *    the square root, which agree near the circle's edge. */
static VP_NOINLINE bool disc_interval(const vp_gen_t *gk, const vp_end_t *ea, const vp_end_t *eb, vp_real *lim)
{
    const vp_vec2_t a = ea->p;
    const vp_real dx = eb->p.x - a.x, dy = eb->p.y - a.y, alpha = dx * dx + dy * dy;
    const vp_real r2 = gk->c.r * gk->c.r;
    vp_real ex = a.x - gk->c.c.x, ey = a.y - gk->c.c.y, cross = dx * ey - dy * ex, disc, sq, beta;
    if (!(alpha > VP_REAL(0.0))) {
        lim[0] = VP_REAL(-1.0);
        lim[1] = VP_REAL(2.0);
        return ex * ex + ey * ey < r2;
    }
    disc = alpha * r2 - cross * cross;
    if (!(disc > VP_REAL(0.0))) {
        return false;
    }
    beta = dx * ex + dy * ey;
    sq = VP_SQRT(disc);
    lim[0] = (-beta - sq) / alpha;
    lim[1] = (-beta + sq) / alpha;
    return true;
}

/* The path point at parameter lam of segment a-b: the end itself at 0 (end a) or 1 (end b), else a
 * new cut point (owned by the piece). */
static vp_err_t piece_point(vp_roadmap_t *rm, const vp_end_t *a, const vp_end_t *b, vp_real lam, uint8_t kind,
                           vp_idx_t *pt)
{
    vp_vec2_t p;
    if (lam <= VP_REAL(0.0)) {
        return resolve_end(rm, a, pt);
    }
    if (lam >= VP_REAL(1.0)) {
        return resolve_end(rm, b, pt);
    }
    p.x = a->p.x + lam * (b->p.x - a->p.x);
    p.y = a->p.y + lam * (b->p.y - a->p.y);
    return vp_roadmap_add_point(rm, p, kind, pt);
}

/* Remove the open insides of the circles of ds from segment a-b and add what is left as roadmap edges
 * tagged (g0, g1), chained from *head. Sweep over the segment parameter without storing the
 * intervals: each step skips the circles covering the current position, then runs free to the next
 * circle start. Ends at one place (two vertices that rounding put together, a cocircular pair) are
 * linked by an edge of length 0 unless a circle covers them: dropping it disconnected the map there
 * (fuzz G12). */
static vp_err_t emit_segment(vp_roadmap_t *rm, const vp_gen_t *gen, const vp_end_t *a, const vp_end_t *b,
                             const vp_discs_t *ds, vp_idx_t g0, vp_idx_t g1, vp_idx_t *head)
{
    vp_real dx = b->p.x - a->p.x, dy = b->p.y - a->p.y;
    vp_real scale = VP_FABS(a->p.x) + VP_FABS(a->p.y) + VP_FABS(dx) + VP_FABS(dy);
    vp_real cur = VP_REAL(0.0);
    uint32_t step;
    const uint32_t max_steps = 2u * (2u * VP_MAX_GENERATORS + VP_MAX_CUTS) + 4u;
    const uint8_t kind = (g1 == VP_NONE) ? (uint8_t)VP_PT_BCUT : (uint8_t)VP_PT_CUT;
    for (step = 0; step < max_steps; ++step) {
        vp_disc_iter_t it;
        vp_idx_t k;
        vp_real next = VP_REAL(1.0), lim[3];
        bool moved = true;
        uint32_t pass = 0;
        /* skip what covers cur (circles are open: a start exactly at cur counts as covering); the pass
         * that moves no more has found the next circle start after cur */
        while (moved && pass++ < max_steps) {
            moved = false;
            next = VP_REAL(1.0);
            disc_iter_start(&it, rm, ds);
            while ((k = disc_iter_next(&it)) != VP_NONE) {
                /* a radius no larger than the segment's coordinates: in floating point, its roundings of
                 * the size of the roadmap points' own (u r); else on the grid (the grid evaluation cost a
                 * quarter of the build time when done for every circle) */
                if (gen[k].c.r <= scale) {
                    if (!disc_interval(&gen[k], a, b, lim)) {
                        continue;
                    }
                } else {
                    grid_power(&gen[k], a->p, lim);
                    if (!disc_roots(&gen[k], a, b, lim)) {
                        continue;
                    }
                }
                if (lim[0] <= cur && cur < lim[1]) {
                    cur = lim[1];
                    moved = true;
                } else if (lim[0] > cur && lim[0] < next) {
                    next = lim[0];
                }
            }
        }
        if (cur >= VP_REAL(1.0)) {
            return VP_OK;
        }
        if (next > cur) {
            vp_idx_t pa, pb, e;
            vp_err_t err = piece_point(rm, a, b, cur, kind, &pa);
            if (err == VP_OK) {
                err = piece_point(rm, a, b, next, kind, &pb);
            }
            if (err == VP_OK && pa != pb) {
                err = vp_roadmap_add_edge(rm, pa, pb, g0, g1, &e);
                if (err == VP_OK) {
                    rm->enext[e] = *head;
                    *head = e;
                }
            }
            if (err != VP_OK) {
                return err;
            }
        }
        cur = next;
    }
    return VP_ERR_INTERNAL;
}

/* Free a chain of pieces and the cut points they own. */
static void free_pieces(vp_roadmap_t *rm, vp_idx_t *head)
{
    uint32_t guard = 0;
    while (*head != VP_NONE && guard++ < VP_MAX_EDGES) {
        vp_idx_t e = *head, ends[2];
        int k;
        *head = rm->enext[e];
        ends[0] = rm->edge[e].a;
        ends[1] = rm->edge[e].b;
        vp_roadmap_free_edge(rm, e);
        for (k = 0; k < 2; ++k) {
            uint8_t kind = rm->kind[ends[k]];
            if (kind == VP_PT_CUT || kind == VP_PT_BCUT) {
                vp_roadmap_free_point(rm, ends[k]);
            }
        }
    }
}

/* ---- the border: crossings and corners in perimeter order ---------------------------------------- */

static vp_idx_t border_at(const vp_roadmap_t *rm, vp_idx_t pos)
{
    return rm->order[pos % rm->n_border];
}

/* The gap before position pos changes: drop its pieces now (they may end at a point about to go) and
 * make it again later. */
static void border_dirty_prev(vp_roadmap_t *rm, vp_idx_t pos)
{
    vp_idx_t prev;
    if (rm->n_border == 0u) {
        return;
    }
    prev = border_at(rm, (vp_idx_t)(pos + rm->n_border - 1u));
    free_pieces(rm, &rm->border[prev].gap);
    rm->border[prev].dirty = 1;
}

/* Where border entry bd lies: its point (the side's fixed coordinate and t) and its position along the
 * perimeter, counter-clockwise from the lower-left corner, by the formula border_insert decided with (the
 * same operations on the same values: the same result). Neither is stored (issue 9: 8 B an entry). */
static vp_vec2_t border_p(const vp_roadmap_t *rm, const vp_border_t *bd)
{
    vp_vec2_t p;
    switch (bd->side) {
    case 0: p.x = bd->t; p.y = rm->lo.y; break;
    case 1: p.x = rm->hi.x; p.y = bd->t; break;
    case 2: p.x = bd->t; p.y = rm->hi.y; break;
    default: p.x = rm->lo.x; p.y = bd->t; break;
    }
    return p;
}

static vp_real border_s(const vp_roadmap_t *rm, const vp_border_t *bd)
{
    vp_real w = rm->hi.x - rm->lo.x, h = rm->hi.y - rm->lo.y;
    switch (bd->side) {
    case 0: return bd->t - rm->lo.x;
    case 1: return w + (bd->t - rm->lo.y);
    case 2: return w + h + (rm->hi.x - bd->t);
    default: return w + h + w + (rm->hi.y - bd->t);
    }
}

/* Add a border entry at point p of side (0 bottom, 1 right, 2 top, 3 left), in perimeter order. */
static vp_err_t border_insert(vp_roadmap_t *rm, int side, vp_vec2_t p, vp_idx_t ga, vp_idx_t gb, vp_idx_t *idx)
{
    vp_border_t *bd;
    vp_real w = rm->hi.x - rm->lo.x, h = rm->hi.y - rm->lo.y, s;
    vp_idx_t b, lo = 0, hi = rm->n_border, i;
    if (rm->border_free == VP_NONE && rm->border_hw >= VP_MAX_BORDER) {
        return VP_ERR_CAPACITY;
    }
    /* put the point exactly on its side, inside the side's range */
    if (p.x < rm->lo.x) p.x = rm->lo.x;
    if (p.x > rm->hi.x) p.x = rm->hi.x;
    if (p.y < rm->lo.y) p.y = rm->lo.y;
    if (p.y > rm->hi.y) p.y = rm->hi.y;
    switch (side) {
    case 0: p.y = rm->lo.y; s = p.x - rm->lo.x; break;
    case 1: p.x = rm->hi.x; s = w + (p.y - rm->lo.y); break;
    case 2: p.y = rm->hi.y; s = w + h + (rm->hi.x - p.x); break;
    default: p.x = rm->lo.x; s = w + h + w + (rm->hi.y - p.y); break;
    }
    /* entries at one position share one path point (border_point): a position that rounds to a
     * corner's is that corner, exactly, and the end of the left side is the start of the bottom; the
     * corner is kept on the side whose formula gives that position again (border_s) */
    if (!(s < VP_REAL(2.0) * (w + h)) || s == VP_REAL(0.0)) {
        s = VP_REAL(0.0);
        p = rm->lo;
        side = 0;
    } else if (s == w) {
        p.x = rm->hi.x;
        p.y = rm->lo.y;
        side = 0;
    } else if (s == w + h) {
        p = rm->hi;
        side = 1;
    } else if (s == w + h + w) {
        p.x = rm->lo.x;
        p.y = rm->hi.y;
        side = 2;
    }
    if (rm->border_free != VP_NONE) {
        b = rm->border_free;
        rm->border_free = rm->border[b].gap;
    } else {
        b = rm->border_hw++;
    }
    bd = &rm->border[b];
    bd->side = (uint8_t)side;
    bd->t = (side == 0 || side == 2) ? p.x : p.y;
    bd->pt = VP_NONE;
    bd->ga = ga;
    bd->gb = gb;
    bd->gap = VP_NONE;
    bd->cell = VP_NONE;
    bd->dirty = 1;
    /* position: after every entry with smaller s, or equal s and before p along the side (a
     * geometric order, the same in every map), or at p with a smaller (ga, gb) key */
    while (lo < hi) {
        vp_idx_t mid = (vp_idx_t)(lo + (hi - lo) / 2u);
        const vp_border_t *m = &rm->border[rm->order[mid]];
        vp_real ms = border_s(rm, m);
        vp_vec2_t mp = border_p(rm, m);
        bool same = ms == s && mp.x == p.x && mp.y == p.y;
        bool before = ms < s || (ms == s && !same && border_before(rm, mp, p)) ||
                      (same && (m->ga < ga || (m->ga == ga && m->gb < gb)));
        if (before) {
            lo = (vp_idx_t)(mid + 1u);
        } else {
            hi = mid;
        }
    }
    for (i = rm->n_border; i > lo; --i) {
        rm->order[i] = rm->order[i - 1u];
        rm->border[rm->order[i]].pos = i;
    }
    rm->order[lo] = b;
    bd->pos = lo;
    rm->n_border++;
    border_dirty_prev(rm, lo);
    border_group_sync(rm, b);
    *idx = b;
    return VP_OK;
}

/* Border entries at one perimeter position (equal s: adjacent in order, never across the wrap, see
 * border_insert) are one place: the gap between two of them has length 0 and no piece, so they share
 * one path point, or a Voronoi edge that leaves the workspace exactly at a corner (or two that leave
 * at one point) would not be connected to the boundary (issue: mirror circles, false no_path).
 * The point of b's group: the first entry's (others: other than b) that has one, else VP_NONE. */
static void border_group(const vp_roadmap_t *rm, vp_idx_t b, vp_idx_t *lo, vp_idx_t *hi)
{
    const vp_real s = border_s(rm, &rm->border[b]);
    vp_idx_t pos = rm->border[b].pos;
    *lo = pos;
    *hi = pos;
    while (*lo > 0u && border_s(rm, &rm->border[rm->order[*lo - 1u]]) == s) {
        --*lo;
    }
    while (*hi + 1u < rm->n_border && border_s(rm, &rm->border[rm->order[*hi + 1u]]) == s) {
        ++*hi;
    }
}

/* Is border point a before b counter-clockwise? Both lie on one side at one perimeter position. */
static bool border_before(const vp_roadmap_t *rm, vp_vec2_t a, vp_vec2_t b)
{
    if (a.y == rm->lo.y && b.y == rm->lo.y) {
        return a.x < b.x;
    }
    if (a.x == rm->hi.x && b.x == rm->hi.x) {
        return a.y < b.y;
    }
    if (a.y == rm->hi.y && b.y == rm->hi.y) {
        return a.x > b.x;
    }
    return a.y > b.y;
}

/* The shared point of b's group lies at the group's first entry, whichever entry made it: an update
 * makes the entries in another order than a build (fuzz a7e096b6: three Voronoi edges a grid step
 * apart leave the workspace at one float position 30 km out, their point took the first one's y). */
static void border_group_sync(vp_roadmap_t *rm, vp_idx_t b)
{
    vp_idx_t lo, hi, pt = border_group_pt(rm, b, false);
    if (pt != VP_NONE) {
        border_group(rm, b, &lo, &hi);
        rm->pt[pt] = border_p(rm, &rm->border[rm->order[lo]]);
    }
}

static vp_idx_t border_group_pt(const vp_roadmap_t *rm, vp_idx_t b, bool others)
{
    vp_idx_t lo, hi, i;
    border_group(rm, b, &lo, &hi);
    for (i = lo; i <= hi; ++i) {
        vp_idx_t c = rm->order[i];
        if ((!others || c != b) && rm->border[c].pt != VP_NONE) {
            return rm->border[c].pt;
        }
    }
    return VP_NONE;
}

/* The path point of border entry b: its group's, else a new one (a corner's kind if a corner is
 * at that position: corners exist from the build on, so the kind does not depend on the order of
 * creation). */
static vp_err_t border_point(vp_roadmap_t *rm, vp_idx_t b, vp_idx_t *pt)
{
    vp_border_t *bd = &rm->border[b];
    vp_idx_t shared = border_group_pt(rm, b, false);
    if (shared == VP_NONE) {
        uint8_t kind = VP_PT_BOUNDARY;
        vp_idx_t lo, hi, i;
        border_group(rm, b, &lo, &hi);
        for (i = lo; i <= hi; ++i) {
            if (rm->border[rm->order[i]].ga == VP_NONE) {
                kind = VP_PT_CORNER;
            }
        }
        {
            vp_err_t err = vp_roadmap_add_point(rm, border_p(rm, &rm->border[rm->order[lo]]), kind, &shared);
            if (err != VP_OK) {
                return err;
            }
        }
    }
    bd->pt = shared;
    *pt = shared;
    return VP_OK;
}

/* Free the path point of b (no piece reaches it) and forget it in every entry that shares it. */
static void border_drop_pt(vp_roadmap_t *rm, vp_idx_t b)
{
    const vp_idx_t pt = rm->border[b].pt;
    vp_idx_t lo, hi, i;
    vp_roadmap_free_point(rm, pt);
    border_group(rm, b, &lo, &hi);
    for (i = lo; i <= hi; ++i) {
        vp_border_t *c = &rm->border[rm->order[i]];
        if (c->pt == pt) {
            c->pt = VP_NONE;
        }
    }
}

/* Remove border entry b with its gap and its point (the pieces ending at the point must be gone). */
static void border_remove(vp_roadmap_t *rm, vp_idx_t b)
{
    vp_border_t *bd = &rm->border[b];
    vp_idx_t i, pos = bd->pos;
    border_dirty_prev(rm, pos);
    free_pieces(rm, &bd->gap);
    if (bd->pt != VP_NONE && border_group_pt(rm, b, true) == VP_NONE) {
        vp_roadmap_free_point(rm, bd->pt); /* no other entry at this position shares it */
    }
    for (i = pos; i + 1u < rm->n_border; ++i) {
        rm->order[i] = rm->order[i + 1u];
        rm->border[rm->order[i]].pos = i;
    }
    rm->n_border--;
    bd->pos = VP_NONE;
    bd->pt = VP_NONE;
    bd->gap = rm->border_free;
    rm->border_free = b;
    if (pos < rm->n_border && border_s(rm, &rm->border[rm->order[pos]]) == border_s(rm, bd)) {
        border_group_sync(rm, rm->order[pos]); /* b may have been the first of its group */
    }
}

/* ---- Voronoi edges ----------------------------------------------------------------------------- */

static uint32_t vedge_hash(const vp_roadmap_t *rm, vp_idx_t a, vp_idx_t b)
{
    uint32_t h = (uint32_t)a * 2654435761u ^ ((uint32_t)b * 40503u + 0x9E37u);
    return (h ^ (h >> 15)) % rm->n_vslots;
}

/* The table's size for a build over n_gen generator slots: as VP_VEDGE_SLOTS is for VP_MAX_GENERATORS,
 * for twice n_gen plus 16 (local adds fill it up to that before a build must grow it). */
static uint32_t vedge_slots_for(vp_idx_t n_gen)
{
    uint32_t n = 2u * (uint32_t)n_gen + 16u;
    return (n >= (uint32_t)VP_MAX_GENERATORS) ? (uint32_t)VP_VEDGE_SLOTS : (15u * n) / 4u + 1u;
}

/* The next pass (build or update): rm->stamp counts them, never 0 in its low 16 bits, which are what a
 * Voronoi edge keeps (vp_vedge_t.stamp). When those wrap, every entry's stamp is set to 0 (once in 65535
 * passes, n_vslots entries), so that an entry left untouched since the pass 65535 ago does not read as made
 * in this one. */
static void stamp_next(vp_roadmap_t *rm)
{
    ++rm->stamp;
    if ((uint16_t)rm->stamp == 0u) {
        uint32_t n;
        for (n = 0; n < rm->n_vslots && n < (uint32_t)VP_VEDGE_SLOTS; ++n) {
            rm->vedge[n].stamp = 0;
        }
        ++rm->stamp;
    }
}

/* Voronoi edges the table holds at its size for this build. */
static uint32_t vedge_cap(const vp_roadmap_t *rm)
{
    return (rm->n_vslots >= (uint32_t)VP_VEDGE_SLOTS) ? (uint32_t)VP_MAX_VEDGES : 4u * (rm->n_vslots - 1u) / 5u;
}

/* No room for another Voronoi edge: a build sizes the table again unless it is at its capacity. */
static vp_err_t vedge_full(const vp_roadmap_t *rm)
{
    return (rm->n_vslots < (uint32_t)VP_VEDGE_SLOTS) ? VP_ERR_STATE : VP_ERR_CAPACITY;
}

/* Entries [n_tri_init, t->n_slots) of tri_pt and [n_gen_init, n_gen) of the generator-indexed arrays
 * come into use. */
static void use_entries(vp_roadmap_t *rm, const vp_triangulation_t *t, vp_idx_t n_gen)
{
    uint32_t i;
    for (i = rm->n_tri_init; i < (uint32_t)t->n_slots; ++i) {
        rm->tri_pt[i] = VP_NONE;
    }
    if (t->n_slots > rm->n_tri_init) {
        rm->n_tri_init = t->n_slots;
    }
#ifndef VP_NO_VORONOI_MODE
    for (i = rm->n_gen_init; i < (uint32_t)n_gen; ++i) {
        rm->cut_head[i] = VP_NONE;
        rm->cut_chead[i] = VP_NONE;
        rm->dcell_mark[i] = 0;
        rm->seen[i] = 0;
    }
#endif
    if (n_gen > rm->n_gen_init) {
        rm->n_gen_init = n_gen;
    }
}

/* The table entry of Voronoi edge {a, b}; with create, a new empty one if absent (NULL when full). */
static vp_vedge_t *vedge_find(vp_roadmap_t *rm, vp_idx_t a, vp_idx_t b, bool create)
{
    uint32_t i, n;
    if (a > b) {
        vp_idx_t tmp = a;
        a = b;
        b = tmp;
    }
    i = vedge_hash(rm, a, b);
    for (n = 0; n < rm->n_vslots; ++n) {
        vp_vedge_t *ve = &rm->vedge[i];
        if (ve->ga == a && ve->gb == b) {
            return ve;
        }
        if (ve->ga == VP_NONE) {
            if (!create || (uint32_t)rm->n_vedges >= vedge_cap(rm)) {
                return NULL;
            }
            ve->ga = a;
            ve->gb = b;
            ve->head = VP_NONE;
            ve->cross[0] = ve->cross[1] = VP_NONE;
            ve->stamp = 0;
            rm->n_vedges++;
            return ve;
        }
        i = (i + 1u) % rm->n_vslots;
    }
    return NULL;
}

/* Drop Voronoi edge {a, b}: its pieces, cut points and border entries; then close the gap in the
 * probe sequence (backward shift, no tombstones). */
static void vedge_remove(vp_roadmap_t *rm, vp_idx_t a, vp_idx_t b)
{
    vp_vedge_t *ve = vedge_find(rm, a, b, false);
    uint32_t i, j, n;
    int k;
    if (ve == NULL) {
        return;
    }
    free_pieces(rm, &ve->head);
    for (k = 0; k < 2; ++k) {
        if (ve->cross[k] != VP_NONE) {
            border_remove(rm, ve->cross[k]);
        }
    }
    i = (uint32_t)(ve - rm->vedge);
    ve->ga = VP_NONE;
    rm->n_vedges--;
    j = i;
    for (n = 0; n < rm->n_vslots; ++n) {
        uint32_t home;
        j = (j + 1u) % rm->n_vslots;
        if (rm->vedge[j].ga == VP_NONE) {
            break;
        }
        home = vedge_hash(rm, rm->vedge[j].ga, rm->vedge[j].gb);
        /* move j back into the hole at i unless its home lies cyclically in (i, j] */
        if ((i < j) ? (home <= i || home > j) : (home <= i && home > j)) {
            rm->vedge[i] = rm->vedge[j];
            rm->vedge[j].ga = VP_NONE;
            i = j;
        }
    }
}

/* One end of a clipped Voronoi edge: a border crossing at (x, y) when the workspace clipped it
 * (side >= 0, recorded in *cross), else the Voronoi vertex v of triangle tri. */
static vp_err_t make_end(vp_roadmap_t *rm, int side, vp_real x, vp_real y, vp_idx_t a, vp_idx_t b, vp_idx_t tri,
                         vp_vec2_t v, vp_end_t *end, vp_idx_t *cross)
{
    if (side >= 0) {
        vp_vec2_t p;
        vp_err_t err;
        p.x = x;
        p.y = y;
        end->type = VP_END_BORDER;
        err = border_insert(rm, side, p, a, b, &end->ref);
        if (err == VP_OK) {
            end->p = border_p(rm, &rm->border[end->ref]);
            *cross = end->ref;
        }
        return err;
    }
    end->type = VP_END_TRI;
    end->ref = tri;
    end->p = v;
    return VP_OK;
}

/* The foot point of the power bisector of ga and gb (emit_bisector, which holds the reasons; apart and
 * with three arguments, so that its frame is not on the stack of every Voronoi edge: Cortex-M0+'s
 * worst stack runs through emit_bisector). */
static VP_NOINLINE vp_vec2_t bisector_foot(const vp_roadmap_t *rm, const vp_gen_t *ga, const vp_gen_t *gb)
{
    vp_real gdx = (vp_real)((int64_t)gb->g.x - ga->g.x), gdy = (vp_real)((int64_t)gb->g.y - ga->g.y);
    vp_real dx = gdx / RM_GRID_SCALE, dy = gdy / RM_GRID_SCALE, s;
    vp_ipoint_t qg;
    vp_vec2_t p0;
    if (VP_FABS(ga->c.c.x) + VP_FABS(ga->c.c.y) + ga->c.r + VP_FABS(gb->c.c.x) + VP_FABS(gb->c.c.y) + gb->c.r <=
        VP_REAL(4.0) * (VP_FABS(rm->lo.x) + VP_FABS(rm->lo.y) + VP_FABS(rm->hi.x) + VP_FABS(rm->hi.y))) {
        /* circles no larger or farther than the workspace's coordinates: from ga, every rounding of
         * their size, as the roadmap points' own are (the exact difference cost 6 % of a build) */
        vp_real wa = rm->weighted ? ga->c.r * ga->c.r : VP_REAL(0.0);
        vp_real wb = rm->weighted ? gb->c.r * gb->c.r : VP_REAL(0.0);
        s = VP_REAL(0.5) + (wa - wb) / (VP_REAL(2.0) * (dx * dx + dy * dy));
        p0.x = ga->c.c.x + s * dx;
        p0.y = ga->c.c.y + s * dy;
    } else {
        /* the workspace's centre on the grid: the truncated product is exact (mid x 2^16 is an integer
         * already where vp_real cannot hold a finer one, |mid| >= 256 in float), and so is its value in
         * metres; |mid| <= VP_COORD_MAX, in range */
        vp_real mx = VP_REAL(0.5) * rm->lo.x + VP_REAL(0.5) * rm->hi.x;
        vp_real my = VP_REAL(0.5) * rm->lo.y + VP_REAL(0.5) * rm->hi.y;
        qg.x = (int32_t)(mx * RM_GRID_SCALE);
        qg.y = (int32_t)(my * RM_GRID_SCALE);
        int64_t w[2];
        w[0] = rm->weighted ? ga->w : 0;
        w[1] = rm->weighted ? gb->w : 0;
        s = vp_power_diff(&qg, &ga->g, &gb->g, w) / (VP_REAL(2.0) * (gdx * gdx + gdy * gdy));
        p0.x = (vp_real)qg.x / RM_GRID_SCALE - s * dx;
        p0.y = (vp_real)qg.y / RM_GRID_SCALE - s * dy;
    }
    return p0;
}

/* The Voronoi edge ve = {a, b}, taken from a to b with a the lesser in grid order. Its line is the (power) bisector, parametrised as
 * P0 + tau*u with u pointing to the left of a->b. lo end: the vertex of the triangle on the right of
 * a->b (or -infinity), hi end: the one on the left (or +infinity). Clip to the shrunk workspace, then
 * cut. */
static vp_err_t emit_bisector(vp_roadmap_t *rm, const vp_gen_t *gen, vp_vedge_t *ve, bool lo_inf, vp_vec2_t lo_v,
                              vp_idx_t lo_tri, bool hi_inf, vp_vec2_t hi_v, vp_idx_t hi_tri)
{
    vp_idx_t a = grid_less(gen, ve->gb, ve->ga) ? ve->gb : ve->ga;
    vp_idx_t b = a == ve->ga ? ve->gb : ve->ga;
    const vp_gen_t *ga = &gen[a], *gb = &gen[b];
    /* the grid bisector (the one the predicates decided on): pow_a - pow_b is f(q) + 2 (gb - ga) . (p - q)
     * in grid units; for circles larger or farther than the workspace, its foot point from q, the
     * shrunk workspace's centre on the grid, with f(q) exact and rounded once. From ga as
     * ga + s (gb - ga) it cancelled: 21 km from a huge circle's centre, s = 1 - 2e-5 and its weight of
     * 4.5e8 m^2 (float resolution 32 m^2) put a border crossing 1 mm off, ahead of another one, and the
     * boundary gap after them in the wrong cell, cut by the wrong circle: a path up a wall through a
     * 0.5 m circle (fuzz G41, regress_bisector_foot_cancelling). */
    vp_real gdx = (vp_real)((int64_t)gb->g.x - ga->g.x), gdy = (vp_real)((int64_t)gb->g.y - ga->g.y);
    vp_real gd2 = gdx * gdx + gdy * gdy;
    vp_real dx = gdx / RM_GRID_SCALE, dy = gdy / RM_GRID_SCALE;
    vp_real len, ux, uy, px, py, tlo, thi;
    int lo_side = -1, hi_side = -1;
    int axis;
    vp_end_t e0, e1;
    vp_discs_t ds;
    vp_err_t err;
    if (!(gd2 > VP_REAL(0.0))) {
        return VP_OK;
    }
    len = VP_SQRT(dx * dx + dy * dy);
    {
        vp_vec2_t p0 = bisector_foot(rm, ga, gb);
        px = p0.x;
        py = p0.y;
    }
    ux = -dy / len;
    uy = dx / len;
    tlo = lo_inf ? -VP_REAL_INF : (lo_v.x - px) * ux + (lo_v.y - py) * uy;
    thi = hi_inf ? VP_REAL_INF : (hi_v.x - px) * ux + (hi_v.y - py) * uy;
    if (!(tlo < thi)) {
        /* zero length, or reversed by rounding: the two vertices were computed apart (far from the
         * centres, with large weights, by up to centimetres), but the exact triangulation says the
         * edge is there, so it is kept as the link between them, as a cocircular pair's is (the map
         * would fall apart there: fuzz G6, false no_path). Only inside the shrunk workspace. */
        if (!lo_inf && !hi_inf && lo_v.x >= rm->lo.x && lo_v.x <= rm->hi.x && lo_v.y >= rm->lo.y &&
            lo_v.y <= rm->hi.y && hi_v.x >= rm->lo.x && hi_v.x <= rm->hi.x && hi_v.y >= rm->lo.y &&
            hi_v.y <= rm->hi.y) {
            e0.type = VP_END_TRI;
            e0.ref = lo_tri;
            e0.p = lo_v;
            e1.type = VP_END_TRI;
            e1.ref = hi_tri;
            e1.p = hi_v;
            set_discs(rm, &ds, a, b);
            return emit_segment(rm, gen, &e0, &e1, &ds, a, b, &ve->head);
        }
        return VP_OK;
    }
    for (axis = 0; axis < 2; ++axis) {
        vp_real uc = axis == 0 ? ux : uy;
        vp_real pc = axis == 0 ? px : py;
        vp_real lo = axis == 0 ? rm->lo.x : rm->lo.y;
        vp_real hi = axis == 0 ? rm->hi.x : rm->hi.y;
        int side_lo = axis == 0 ? 3 : 0; /* the side at coordinate lo */
        int side_hi = axis == 0 ? 1 : 2;
        if (uc == VP_REAL(0.0)) {
            if (pc < lo || pc > hi) {
                return VP_OK;
            }
            continue;
        }
        {
            vp_real t1 = (lo - pc) / uc, t2 = (hi - pc) / uc;
            vp_real enter = uc > VP_REAL(0.0) ? t1 : t2;
            vp_real leave = uc > VP_REAL(0.0) ? t2 : t1;
            int s_enter = uc > VP_REAL(0.0) ? side_lo : side_hi;
            int s_leave = uc > VP_REAL(0.0) ? side_hi : side_lo;
            if (enter > tlo) {
                tlo = enter;
                lo_side = s_enter;
            }
            if (leave < thi) {
                thi = leave;
                hi_side = s_leave;
            }
        }
    }
    if (!(tlo < thi)) {
        /* The edge meets the shrunk workspace in one point at most. When that point is a Voronoi vertex
         * on the boundary with this edge leaving from it (or the edge touches a corner), the cells along
         * the boundary still change there: record the crossing (no piece), or the gaps after it inherit
         * the cell of an earlier crossing and are cut by the wrong circle; a gap ran through a circle
         * (regress_vertex_on_border_crossing). */
        int side = -1, vend = -1; /* vend: the vertex at that point, 0 the lo one, 1 the hi one */
        vp_real t = thi;
        vp_idx_t *cr = &ve->cross[1];
        if (lo_side < 0 && hi_side >= 0 && !lo_inf && lo_v.x >= rm->lo.x && lo_v.x <= rm->hi.x &&
            lo_v.y >= rm->lo.y && lo_v.y <= rm->hi.y) {
            side = hi_side;
            t = tlo;
            vend = 0;
        } else if (hi_side < 0 && lo_side >= 0 && !hi_inf && hi_v.x >= rm->lo.x && hi_v.x <= rm->hi.x &&
                   hi_v.y >= rm->lo.y && hi_v.y <= rm->hi.y) {
            side = lo_side;
            cr = &ve->cross[0];
            vend = 1;
        } else if (lo_side >= 0 && hi_side >= 0 && tlo == thi) {
            side = hi_side;
        }
        if (side < 0) {
            return VP_OK;
        }
        /* a vertex there: it and the crossing are one place, linked (an edge of length 0 or a hair more,
         * as a piece of the edge would be had rounding put the clipped end past the vertex), or the map
         * falls apart there when no other edge reaches both (fuzz G44, regress_vertex_on_border_link) */
        e1.type = VP_END_TRI;
        e1.ref = vend == 0 ? lo_tri : hi_tri;
        e1.p = vend == 0 ? lo_v : hi_v;
        err = make_end(rm, side, px + t * ux, py + t * uy, a, b, hi_tri, hi_v, vend == 0 ? &e1 : &e0, cr);
        if (vend < 0 || err != VP_OK) {
            return err; /* a corner touched (no vertex: the crossing alone), or an error */
        }
        if (vend == 0) {
            e0.type = VP_END_TRI;
            e0.ref = lo_tri;
            e0.p = lo_v;
        }
    } else {
        err = make_end(rm, lo_side, px + tlo * ux, py + tlo * uy, a, b, lo_tri, lo_v, &e0, &ve->cross[0]);
        if (err == VP_OK) {
            err = make_end(rm, hi_side, px + thi * ux, py + thi * uy, a, b, hi_tri, hi_v, &e1, &ve->cross[1]);
        }
        if (err != VP_OK) {
            return err;
        }
    }
    set_discs(rm, &ds, a, b);
    return emit_segment(rm, gen, &e0, &e1, &ds, a, b, &ve->head);
}

/* The Voronoi edge dual to edge e of live triangle ti (the edge opposite v[e]), if both its ends are
 * finite and it was not emitted in this update yet. */
static vp_err_t emit_tri_edge(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t ti,
                              int e)
{
    const vp_tri_t *tr = &t->tri[ti];
    vp_idx_t a = tr->v[(e + 1) % 3], b = tr->v[(e + 2) % 3];
    vp_idx_t left = ti, right = tr->n[e];
    vp_vec2_t lv = {VP_REAL(0.0), VP_REAL(0.0)}, rv = lv;
    bool linf, rinf;
    vp_vedge_t *ve;
    if (a == VP_VINF || b == VP_VINF) {
        return VP_OK;
    }
    ve = vedge_find(rm, a, b, false);
    if (ve != NULL && ve->stamp == (uint16_t)rm->stamp) {
        return VP_OK; /* made in this pass from the triangle on its other side */
    }
    if (ve != NULL) {
        vedge_remove(rm, a, b); /* left over from before: make it again */
    }
    ve = vedge_find(rm, a, b, true);
    if (ve == NULL) {
        return vedge_full(rm);
    }
    ve->stamp = (uint16_t)rm->stamp;
    /* ti holds a->b counter-clockwise, so ti is on the left of a->b */
    if (grid_less(gen, b, a)) {
        vp_idx_t tmp = left; /* canonical direction ga->gb: the sides swap */
        left = right;
        right = tmp;
    }
    linf = vp_tri_ghost(&t->tri[left]) || !tri_centre(rm, t, gen, left, &lv);
    rinf = vp_tri_ghost(&t->tri[right]) || !tri_centre(rm, t, gen, right, &rv);
    if (!linf && !rinf) {
        /* both ends finite: an exactly cocircular pair has one vertex; keep the two vertex points linked
         * when that vertex is free */
        const vp_tri_t *tq = &t->tri[right];
        int k;
        for (k = 0; k < 3; ++k) {
            if (tq->n[k] == left && tri_conflict(t, left, tq->v[k]) == 0) {
                vp_discs_t ds;
                vp_end_t e0, e1;
                set_discs(rm, &ds, ve->ga, ve->gb);
                e0.type = VP_END_TRI;
                e0.ref = right;
                e0.p = rv;
                e1.type = VP_END_TRI;
                e1.ref = left;
                e1.p = lv;
                if (lv.x < rm->lo.x || lv.x > rm->hi.x || lv.y < rm->lo.y || lv.y > rm->hi.y) {
                    return VP_OK;
                }
                return emit_segment(rm, gen, &e0, &e1, &ds, ve->ga, ve->gb, &ve->head);
            }
        }
    }
    return emit_bisector(rm, gen, ve, rinf, rv, right, linf, lv, left);
}

/* ---- voronoi mode: circles that reach beyond their own cell ------------------------------------ */
#ifndef VP_NO_VORONOI_MODE

/* Note that the cut records of cell x changed: its edges and boundary pieces are re-made. */
static void mark_cell(vp_roadmap_t *rm, vp_idx_t x)
{
    if (rm->dcell_mark[x] != rm->stamp && rm->n_dcell < VP_MAX_GENERATORS) {
        rm->dcell_mark[x] = rm->stamp;
        rm->dcell[rm->n_dcell++] = x;
    }
}

static vp_err_t cut_add(vp_roadmap_t *rm, vp_idx_t cell, vp_idx_t circle)
{
    vp_idx_t r = rm->cut_free;
    if (r != VP_NONE) {
        rm->cut_free = rm->cut_next[r];
    } else {
        if (rm->n_cuts >= VP_MAX_CUTS) {
            return VP_ERR_CAPACITY;
        }
        r = rm->n_cuts++;
    }
    rm->cut_cell[r] = cell;
    rm->cut_circle[r] = circle;
    rm->cut_next[r] = rm->cut_head[cell];
    rm->cut_head[cell] = r;
    rm->cut_cnext[r] = rm->cut_chead[circle];
    rm->cut_chead[circle] = r;
    mark_cell(rm, cell);
    return VP_OK;
}

/* Unlink record r from the list starting at *head chained through next[] (lists are short). */
static void cut_unlink(vp_idx_t *head, vp_idx_t *next, vp_idx_t r)
{
    uint32_t guard = 0;
    while (*head != VP_NONE && guard++ < VP_MAX_CUTS) {
        if (*head == r) {
            *head = next[r];
            return;
        }
        head = &next[*head];
    }
}

/* Drop every record of circle k (the cells it reached are marked). */
static void cut_drop_circle(vp_roadmap_t *rm, vp_idx_t k)
{
    uint32_t guard = 0;
    while (rm->cut_chead[k] != VP_NONE && guard++ < VP_MAX_CUTS) {
        vp_idx_t r = rm->cut_chead[k];
        rm->cut_chead[k] = rm->cut_cnext[r];
        cut_unlink(&rm->cut_head[rm->cut_cell[r]], rm->cut_next, r);
        mark_cell(rm, rm->cut_cell[r]);
        rm->cut_next[r] = rm->cut_free;
        rm->cut_free = r;
    }
}

/* Drop every record of cell x (the cell is gone). */
static void cut_drop_cell(vp_roadmap_t *rm, vp_idx_t x)
{
    uint32_t guard = 0;
    while (rm->cut_head[x] != VP_NONE && guard++ < VP_MAX_CUTS) {
        vp_idx_t r = rm->cut_head[x];
        rm->cut_head[x] = rm->cut_next[r];
        cut_unlink(&rm->cut_chead[rm->cut_circle[r]], rm->cut_cnext, r);
        rm->cut_next[r] = rm->cut_free;
        rm->cut_free = r;
    }
}

/* Start a breadth-first search over active generators (one at a time: it uses queue and seen). */
static void search_start(vp_roadmap_t *rm)
{
    if (++rm->seen_stamp == 0u) {
        memset(rm->seen, 0, sizeof(rm->seen));
        rm->seen_stamp = 1u;
    }
}

/* Iterator over the active neighbours of generator h: around its triangles in dim 2, along the line
 * otherwise. No buffer, so any degree works; bounded by VP_MAX_TRIANGLES steps. */
typedef struct {
    const vp_triangulation_t *t;
    vp_idx_t h, start, ti;
    uint32_t guard;
    vp_idx_t ring[2], n_ring, i;
    bool done;
} vp_nb_iter_t;

static void nb_start(vp_nb_iter_t *it, const vp_triangulation_t *t, vp_idx_t h)
{
    it->t = t;
    it->h = h;
    it->guard = 0;
    it->i = 0;
    it->n_ring = 0;
    it->done = false;
    it->start = it->ti = (t->dim == 2) ? t->vtri[h] : VP_NONE;
    if (t->dim < 2 && vp_tri_ring(t, h, it->ring, 2, &it->n_ring) != VP_OK) {
        it->n_ring = 0;
    }
}

static vp_idx_t nb_next(vp_nb_iter_t *it)
{
    const vp_triangulation_t *t = it->t;
    if (t->dim < 2) {
        while (it->i < it->n_ring) {
            vp_idx_t x = it->ring[it->i++];
            if (x != VP_VINF) {
                return x;
            }
        }
        return VP_NONE;
    }
    while (!it->done && it->ti != VP_NONE && it->guard++ < VP_MAX_TRIANGLES) {
        const vp_tri_t *tr = &t->tri[it->ti];
        int j = tr->v[0] == it->h ? 0 : (tr->v[1] == it->h ? 1 : 2);
        vp_idx_t x = tr->v[(j + 1) % 3];
        if (tr->v[j] != it->h) {
            it->done = true;
            return VP_NONE;
        }
        it->ti = tr->n[(j + 2) % 3];
        if (it->ti == it->start) {
            it->done = true;
        }
        if (x != VP_VINF && vp_tri_vstate(t, x) == VP_TV_ACTIVE) {
            return x;
        }
    }
    return VP_NONE;
}

/* Every cell that circle k may reach: a breadth-first search from k over neighbours within 2 r_k (with
 * a small margin), each recorded as (cell, circle k). */
static vp_err_t reach_from(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t k)
{
    vp_idx_t qh = 0, qt = 0;
    vp_real reach = VP_REAL(2.0) * gen[k].c.r;
    reach = reach * reach * VP_REAL(1.0001);
    search_start(rm);
    rm->seen[k] = rm->seen_stamp;
    rm->queue[qt++] = k;
    while (qh < qt) {
        vp_nb_iter_t it;
        vp_idx_t x;
        nb_start(&it, t, rm->queue[qh++]);
        while ((x = nb_next(&it)) != VP_NONE) {
            vp_err_t err;
            vp_real ex = gen[x].c.c.x - gen[k].c.c.x, ey = gen[x].c.c.y - gen[k].c.c.y;
            if (rm->seen[x] == rm->seen_stamp) {
                continue;
            }
            rm->seen[x] = rm->seen_stamp;
            if (ex * ex + ey * ey > reach) {
                continue;
            }
            if (qt >= VP_MAX_GENERATORS) {
                return VP_ERR_INTERNAL;
            }
            rm->queue[qt++] = x;
            err = cut_add(rm, x, k);
            if (err != VP_OK) {
                return err;
            }
        }
    }
    return VP_OK;
}

#endif /* VP_NO_VORONOI_MODE */

static vp_err_t build_cut_records(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen,
                                  vp_idx_t n_gen)
{
#ifdef VP_NO_VORONOI_MODE
    (void)gen;
    rm->n_gen_init = 0;
    use_entries(rm, t, n_gen);
    return rm->weighted ? VP_OK : VP_ERR_STATE;
#else
    vp_idx_t k;
    rm->n_gen_init = 0;
    use_entries(rm, t, n_gen); /* cut_head, cut_chead, dcell_mark, seen of [0, n_gen) cleared */
    rm->seen_stamp = 0;
    rm->n_cuts = 0;
    rm->cut_free = VP_NONE;
    rm->n_dcell = 0;
    if (rm->weighted) {
        return VP_OK;
    }
    for (k = 0; k < n_gen; ++k) {
        if (vp_tri_vstate(t, k) == VP_TV_ACTIVE) {
            vp_err_t err = reach_from(rm, t, gen, k);
            if (err != VP_OK) {
                return err;
            }
        }
    }
    rm->n_dcell = 0;
    return VP_OK;
#endif
}

/* ---- the workspace boundary -------------------------------------------------------------------- */

/* Make the boundary pieces from the entry at position pos to the next one. The piece lies in the cell
 * that follows the last group of crossings at or before it: of those crossings' generators, the one of
 * least power distance at the piece's midpoint. Without any crossing the whole boundary lies in one
 * cell. */
static vp_err_t emit_gap(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t pos)
{
    vp_idx_t n = rm->n_border, ia = border_at(rm, pos), ib = border_at(rm, (vp_idx_t)(pos + 1u));
    vp_border_t *A = &rm->border[ia];
    const vp_border_t *B = &rm->border[ib];
    vp_real w = rm->hi.x - rm->lo.x, h = rm->hi.y - rm->lo.y;
    const vp_vec2_t ap = border_p(rm, A), bp = border_p(rm, B);
    vp_real len = border_s(rm, B) - border_s(rm, A);
    vp_real mx = VP_REAL(0.5) * (ap.x + bp.x), my = VP_REAL(0.5) * (ap.y + bp.y);
    vp_idx_t cell = VP_NONE, k, g = VP_NONE;
    vp_end_t e0, e1;
    vp_discs_t ds;
    A->dirty = 0;
    A->cell = VP_NONE;
    free_pieces(rm, &A->gap);
    if ((vp_idx_t)(pos + 1u) >= n) {
        len += VP_REAL(2.0) * (w + h);
    }
    if (!(len > VP_REAL(0.0)) || n < 2u) {
        return VP_OK;
    }
    /* the last crossing at or before pos */
    for (k = 0; k < n; ++k) {
        vp_idx_t c = border_at(rm, (vp_idx_t)(pos + n - k));
        if (rm->border[c].ga != VP_NONE) {
            g = c;
            break;
        }
    }
    if (g == VP_NONE) {
        vp_vec2_t m;
        m.x = mx;
        m.y = my;
        cell = vp_roadmap_cell(t, gen, rm->weighted, m);
    } else {
        /* every crossing of that group (same position) is a candidate: the least power at the midpoint,
         * decided exactly (float powers of two circles a grid step apart tie 30 km away, and a tie
         * broken by slot labelled the gap differently after an update: fuzz G24) */
        vp_real s0 = border_s(rm, &rm->border[g]);
        vp_idx_t gp = rm->border[g].pos;
        vp_ipoint_t mg;
        mg.x = grid_clamp(mx);
        mg.y = grid_clamp(my);
        for (k = 0; k < n; ++k) {
            const vp_border_t *G = &rm->border[border_at(rm, (vp_idx_t)(gp + n - k))];
            int q;
            if (G->ga == VP_NONE || border_s(rm, G) != s0) {
                break;
            }
            for (q = 0; q < 2; ++q) {
                vp_idx_t c = q == 0 ? G->ga : G->gb;
                if (cell == VP_NONE || gen_closer(gen, rm->weighted, mg, c, cell)) {
                    cell = c;
                }
            }
        }
    }
    A->cell = cell;
    e0.type = VP_END_BORDER;
    e0.ref = ia;
    e0.p = ap;
    e1.type = VP_END_BORDER;
    e1.ref = ib;
    e1.p = bp;
    if (cell == VP_NONE) {
        ds.first[0] = ds.first[1] = VP_NONE;
        ds.cells[0] = ds.cells[1] = VP_NONE;
    } else {
        set_discs(rm, &ds, cell, VP_NONE);
    }
    return emit_segment(rm, gen, &e0, &e1, &ds, cell, VP_NONE, &A->gap);
}

/* Make again every dirty gap, and the gaps that inherit their cell from a changed crossing (the
 * corners after it, up to the next crossing). all: every gap. */
static vp_err_t redo_gaps(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, bool all)
{
    vp_idx_t n = rm->n_border, pos;
    bool any_crossing = false;
    for (pos = 0; pos < n; ++pos) {
        any_crossing = any_crossing || rm->border[rm->order[pos]].ga != VP_NONE;
    }
    if (!any_crossing) {
        all = true; /* one cell holds the whole boundary: it may have changed with no crossing */
    }
    /* spread dirt forward over corners (two rounds cover the wrap-around) */
    {
        uint32_t k;
        for (k = 0; k < 2u * (uint32_t)n; ++k) {
            vp_idx_t cur = border_at(rm, (vp_idx_t)(k % n)), nxt = border_at(rm, (vp_idx_t)((k + 1u) % n));
            if (rm->border[cur].dirty && rm->border[nxt].ga == VP_NONE) {
                if (!rm->border[nxt].dirty) {
                    free_pieces(rm, &rm->border[nxt].gap);
                }
                rm->border[nxt].dirty = 1;
            }
        }
    }
    for (pos = 0; pos < n; ++pos) {
        vp_idx_t b = rm->order[pos];
        if (all || rm->border[b].dirty) {
            vp_err_t err = emit_gap(rm, t, gen, pos);
            if (err != VP_OK) {
                return err;
            }
            rm->border[b].dirty = 2; /* made again: check its ends below */
        }
    }
    /* a border point that no piece reaches any more (its gaps now lie inside a circle) goes, as it
     * would not exist in a fresh build */
    for (pos = 0; pos < n; ++pos) {
        vp_idx_t b = rm->order[pos], nb = border_at(rm, (vp_idx_t)(pos + 1u));
        if (rm->border[b].dirty == 2) {
            vp_idx_t ends[2];
            int k;
            ends[0] = b;
            ends[1] = nb;
            for (k = 0; k < 2; ++k) {
                vp_border_t *bd = &rm->border[ends[k]];
                if (bd->pt != VP_NONE && vp_adj_degree(&rm->adj, bd->pt) == 0u) {
                    border_drop_pt(rm, ends[k]);
                }
            }
        }
    }
    for (pos = 0; pos < n; ++pos) {
        rm->border[rm->order[pos]].dirty = 0;
    }
    return VP_OK;
}

/* ---- point slots ------------------------------------------------------------------------------- */

/* The free list of point slots lives in the free slots' own coordinates (no array of its own, issue 9):
 * the bytes of x hold the next free slot plus one (0: none) as a vp_idx_t, the rest of x and y are 0. The
 * value is below 2^24, so the bytes never make a NaN whatever vp_real is. A free slot's point is read by
 * nothing else (no edge, no matrix entry, never reached by a search). */
VP_STATIC_ASSERT(VP_MAX_POINTS < 16777215 && sizeof(vp_idx_t) <= sizeof(vp_real), free_link_fits);

static vp_idx_t free_next(const vp_roadmap_t *rm, vp_idx_t i)
{
    vp_idx_t n;
    memcpy(&n, &rm->pt[i].x, sizeof n);
    return (vp_idx_t)(n - 1u);
}

static void set_free_next(vp_roadmap_t *rm, vp_idx_t i, vp_idx_t next)
{
    vp_idx_t n = (vp_idx_t)(next + 1u); /* VP_NONE + 1 wraps to 0 */
    rm->pt[i].x = VP_REAL(0.0);
    rm->pt[i].y = VP_REAL(0.0);
    memcpy(&rm->pt[i].x, &n, sizeof n);
}

/* ---- public ------------------------------------------------------------------------------------ */

vp_err_t vp_roadmap_add_point(vp_roadmap_t *rm, vp_vec2_t p, uint8_t kind, vp_idx_t *idx)
{
    vp_idx_t i;
    VP_ASSERT(rm != NULL && idx != NULL);
    if (rm->pt_free != VP_NONE) {
        i = rm->pt_free;
        rm->pt_free = free_next(rm, i);
    } else {
        if (rm->n_pts >= VP_MAX_POINTS) {
            return VP_ERR_CAPACITY;
        }
        i = rm->n_pts++;
        vp_adj_grow(&rm->adj, rm->n_pts);
    }
    rm->pt[i] = p;
    rm->kind[i] = kind;
    rm->n_live_pts++;
    *idx = i;
    return VP_OK;
}

/* Slot invariant of points and edges: the last slot in use is never free (n == 0 or slot n - 1 is
 * live). Then a slot taken from the free list is never the last one, so freeing it pushes it back
 * where it was taken from, and a slot taken at the end is given back by shrinking: freeing in the
 * reverse order of taking restores the exact previous state. Freeing the last slot therefore also
 * gives back the free slots before it (unlinked from the free list). Free slots hold canonical
 * content: a free point slot's x holds its successor on the free list (set_free_next) and its y is 0, a slot
 * past the end is (0, 0); a free edge has no ends and no generators. */
void vp_roadmap_free_point(vp_roadmap_t *rm, vp_idx_t i)
{
    VP_ASSERT(rm != NULL && i < rm->n_pts && rm->kind[i] != VP_PT_FREE);
    vp_adj_isolate(&rm->adj, i);
    rm->kind[i] = VP_PT_FREE;
    rm->pt[i].x = VP_REAL(0.0);
    rm->pt[i].y = VP_REAL(0.0);
    rm->n_live_pts--;
    if (i + 1u == rm->n_pts) {
        rm->n_pts--;
        while (rm->n_pts > 0u && rm->kind[rm->n_pts - 1u] == VP_PT_FREE) {
            vp_idx_t last = (vp_idx_t)(rm->n_pts - 1u), prev = VP_NONE, cur = rm->pt_free;
            uint32_t guard = 0;
            while (cur != VP_NONE && cur != last && guard++ < VP_MAX_POINTS) {
                prev = cur;
                cur = free_next(rm, cur);
            }
            VP_ASSERT(cur == last);
            if (cur == last) {
                vp_idx_t after = free_next(rm, last);
                if (prev == VP_NONE) {
                    rm->pt_free = after;
                } else {
                    set_free_next(rm, prev, after);
                }
            }
            rm->pt[last].x = VP_REAL(0.0); /* past the end: (0, 0) again */
            rm->n_pts = last;
        }
        rm->adj.n = rm->n_pts;
    } else {
        set_free_next(rm, i, rm->pt_free);
        rm->pt_free = i;
    }
}

vp_err_t vp_roadmap_add_edge(vp_roadmap_t *rm, vp_idx_t a, vp_idx_t b, vp_idx_t g0, vp_idx_t g1, vp_idx_t *idx)
{
    vp_idx_t e;
    VP_ASSERT(rm != NULL && a < rm->n_pts && b < rm->n_pts);
    if (a == b) {
        return VP_ERR_INVALID;
    }
    /* the matrix entry first (it fails only when full): then taking the slot cannot fail */
    if ((rm->edge_free == VP_NONE && rm->n_edges >= VP_MAX_EDGES) || vp_adj_set(&rm->adj, a, b) != VP_OK) {
        return VP_ERR_CAPACITY;
    }
    if (rm->edge_free != VP_NONE) {
        e = rm->edge_free;
        rm->edge_free = rm->enext[e];
    } else {
        e = rm->n_edges++;
    }
    rm->edge[e].a = a;
    rm->edge[e].b = b;
    rm->edge[e].g0 = g0;
    rm->edge[e].g1 = g1;
    rm->enext[e] = VP_NONE;
    rm->n_live_edges++;
    if (idx != NULL) {
        *idx = e;
    }
    return VP_OK;
}

void vp_roadmap_free_edge(vp_roadmap_t *rm, vp_idx_t e)
{
    VP_ASSERT(rm != NULL && e < rm->n_edges && rm->edge[e].a != VP_NONE);
    vp_adj_clear(&rm->adj, rm->edge[e].a, rm->edge[e].b);
    rm->edge[e].a = VP_NONE;
    rm->edge[e].b = VP_NONE;
    rm->edge[e].g0 = VP_NONE;
    rm->edge[e].g1 = VP_NONE;
    rm->n_live_edges--;
    if (e + 1u == rm->n_edges) {
        rm->n_edges--;
        rm->enext[e] = VP_NONE;
        while (rm->n_edges > 0u && rm->edge[rm->n_edges - 1u].a == VP_NONE) {
            vp_idx_t last = (vp_idx_t)(rm->n_edges - 1u), *link = &rm->edge_free;
            uint32_t guard = 0;
            while (*link != VP_NONE && *link != last && guard++ < VP_MAX_EDGES) {
                link = &rm->enext[*link];
            }
            VP_ASSERT(*link == last);
            if (*link == last) {
                *link = rm->enext[last];
            }
            rm->enext[last] = VP_NONE;
            rm->n_edges = last;
        }
    } else {
        rm->enext[e] = rm->edge_free;
        rm->edge_free = e;
    }
}

/* Is generator a's power at grid point q below b's, exactly, ties by grid point (grid_less)? The cell
 * search decides by it, so that it ends at the same generator from every start: a locally updated map
 * starts from another hint (and holds its generators in other slots) than a fresh build, and float
 * powers 60 km away tie over generators a grid step apart, so the descent stopped early, at whichever
 * of them it met first (fuzz e20285b4, G24: the border's cell, and so the join, differed). */
static bool gen_closer(const vp_gen_t *gen, bool weighted, vp_ipoint_t q, vp_idx_t a, vp_idx_t b)
{
    int s = vp_power_cmp(q, gen[a].g, weighted ? gen[a].w : 0, gen[b].g, weighted ? gen[b].w : 0);
    return s < 0 || (s == 0 && grid_less(gen, a, b));
}

/* q on the grid, clamped to its range */
static int32_t grid_clamp(vp_real v)
{
    int32_t g = 0;
    if (vp_grid_from_real(v, &g) == VP_ERR_RANGE) {
        g = (int32_t)(v < VP_REAL(0.0) ? -VP_COORD_MAX : VP_COORD_MAX) * ((int32_t)1 << VP_GRID_BITS);
    }
    return g;
}

vp_idx_t vp_roadmap_cell(const vp_triangulation_t *t, const vp_gen_t *gen, bool weighted, vp_vec2_t q)
{
    vp_idx_t g = VP_NONE, i;
    vp_ipoint_t qg;
    uint32_t step;
    if (t->n_active == 0u) {
        return VP_NONE;
    }
    qg.x = grid_clamp(q.x);
    qg.y = grid_clamp(q.y);
    if (t->dim < 2) {
        for (i = 0; i < t->n_line; ++i) {
            if (g == VP_NONE || gen_closer(gen, weighted, qg, t->line[i], g)) {
                g = t->line[i];
            }
        }
        return g;
    }
    if (t->hint < t->n_slots && vp_tri_live(&t->tri[t->hint])) {
        int k;
        for (k = 0; k < 3; ++k) {
            if (t->tri[t->hint].v[k] != VP_VINF) {
                g = t->tri[t->hint].v[k];
            }
        }
    }
    for (i = 0; i < VP_MAX_GENERATORS && g == VP_NONE; ++i) {
        if (vp_tri_vstate(t, i) == VP_TV_ACTIVE) {
            g = i;
        }
    }
    if (g == VP_NONE) {
        return VP_NONE;
    }
    /* descend: the power function is linear on the lifted points, so a vertex with no better neighbour
     * is the minimum over the lower hull (ties broken by grid point: a linear order too) */
    for (step = 0; step < VP_MAX_GENERATORS; ++step) {
        vp_idx_t start = t->vtri[g], ti = start, next = g;
        uint32_t guard = 0;
        do {
            const vp_tri_t *tr = &t->tri[ti];
            int j = tr->v[0] == g ? 0 : (tr->v[1] == g ? 1 : 2);
            vp_idx_t x = tr->v[(j + 1) % 3];
            if (x != VP_VINF && gen_closer(gen, weighted, qg, x, next)) {
                next = x;
            }
            ti = tr->n[(j + 2) % 3];
        } while (ti != start && ++guard < VP_MAX_TRIANGLES);
        if (next == g) {
            break;
        }
        g = next;
    }
    return g;
}


/* Phases 1 and 2 of an update: the Voronoi edges of the logged dead triangles go (with their pieces,
 * crossings and the triangles' vertex points), those of the logged new triangles that live are made. */
static vp_err_t apply_log(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen)
{
    vp_idx_t i;
    vp_err_t err = VP_OK;
    for (i = 0; i < t->n_log_dead; ++i) {
        const vp_idx_t *v = &t->log_dead_v[3u * (uint32_t)i];
        int e;
        for (e = 0; e < 3; ++e) {
            vp_idx_t a = v[(e + 1) % 3], b = v[(e + 2) % 3];
            if (a != VP_VINF && b != VP_VINF) {
                vedge_remove(rm, a, b);
            }
        }
    }
    for (i = 0; i < t->n_log_dead; ++i) {
        vp_idx_t ti = t->log_dead[i];
        if (rm->tri_pt[ti] != VP_NONE) {
            vp_roadmap_free_point(rm, rm->tri_pt[ti]);
            rm->tri_pt[ti] = VP_NONE;
        }
    }
    for (i = 0; i < t->n_log_new && err == VP_OK; ++i) {
        vp_idx_t ti = t->log_new[i];
        int e;
        if (!vp_tri_live(&t->tri[ti])) {
            continue;
        }
        for (e = 0; e < 3 && err == VP_OK; ++e) {
            err = emit_tri_edge(rm, t, gen, ti, e);
        }
    }
    return err;
}

#ifndef VP_NO_VORONOI_MODE
/* Voronoi mode: re-make the Voronoi edges around every marked cell and the boundary pieces in it. */
static vp_err_t redo_cells(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen)
{
    vp_idx_t i, pos;
    for (i = 0; i < rm->n_dcell; ++i) {
        vp_idx_t x = rm->dcell[i];
        if (vp_tri_vstate(t, x) != VP_TV_ACTIVE) {
            continue;
        }
        for (pos = 0; pos < rm->n_border; ++pos) {
            vp_border_t *bd = &rm->border[rm->order[pos]];
            if (bd->cell == x && !bd->dirty) {
                free_pieces(rm, &bd->gap);
                bd->dirty = 1;
            }
        }
        {
            vp_idx_t start = t->vtri[x], ti = start;
            uint32_t guard = 0;
            do {
                const vp_tri_t *tr = &t->tri[ti];
                int j = tr->v[0] == x ? 0 : (tr->v[1] == x ? 1 : 2);
                vp_err_t err = emit_tri_edge(rm, t, gen, ti, (j + 2) % 3); /* the edge x - v[j+1] */
                if (err != VP_OK) {
                    return err;
                }
                ti = tr->n[(j + 2) % 3];
            } while (ti != start && ++guard < VP_MAX_TRIANGLES);
        }
    }
    /* a Voronoi vertex that no piece reaches any more (a circle now covers it) goes, as it would not
     * exist in a fresh build */
    for (i = 0; i < rm->n_dcell; ++i) {
        vp_idx_t x = rm->dcell[i];
        vp_idx_t start, ti;
        uint32_t guard = 0;
        if (vp_tri_vstate(t, x) != VP_TV_ACTIVE) {
            continue;
        }
        start = ti = t->vtri[x];
        do {
            const vp_tri_t *tr = &t->tri[ti];
            int j = tr->v[0] == x ? 0 : (tr->v[1] == x ? 1 : 2);
            if (rm->tri_pt[ti] != VP_NONE && vp_adj_degree(&rm->adj, rm->tri_pt[ti]) == 0u) {
                vp_roadmap_free_point(rm, rm->tri_pt[ti]);
                rm->tri_pt[ti] = VP_NONE;
            }
            ti = tr->n[(j + 2) % 3];
        } while (ti != start && ++guard < VP_MAX_TRIANGLES);
    }
    rm->n_dcell = 0;
    return VP_OK;
}
#endif /* VP_NO_VORONOI_MODE */

vp_err_t vp_roadmap_update(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t n_gen)
{
    vp_err_t err;
    VP_ASSERT(rm != NULL && t != NULL && gen != NULL);
    if (!rm->weighted || t->log_full || t->dim < 2) {
        return VP_ERR_STATE;
    }
    use_entries(rm, t, n_gen);
    stamp_next(rm);
    err = apply_log(rm, t, gen);
    if (err == VP_OK) {
        err = redo_gaps(rm, t, gen, false);
    }
    return err;
}

vp_err_t vp_roadmap_update_cells(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen,
                                 const vp_idx_t *gone, vp_idx_t n_gone, const vp_idx_t *born, vp_idx_t n_born,
                                 vp_real rmax)
{
#ifdef VP_NO_VORONOI_MODE
    VP_ASSERT(rm != NULL && t != NULL && gen != NULL);
    (void)rm;
    (void)t;
    (void)gen;
    (void)gone;
    (void)n_gone;
    (void)born;
    (void)n_born;
    (void)rmax;
    return VP_ERR_STATE;
#else
    vp_idx_t i, n_cand = 0;
    vp_err_t err = VP_OK;
    VP_ASSERT(rm != NULL && t != NULL && gen != NULL);
    if (rm->weighted || t->log_full || t->dim < 2) {
        return VP_ERR_STATE;
    }
    for (i = 0; i < n_born; ++i) { /* the new generators' entries come into use */
        use_entries(rm, t, (born[i] >= rm->n_gen_init) ? (vp_idx_t)(born[i] + 1u) : rm->n_gen_init);
    }
    if (n_born == 0u) {
        use_entries(rm, t, rm->n_gen_init);
    }
    stamp_next(rm);
    rm->n_dcell = 0;
    /* the records of circles and cells that left */
    for (i = 0; i < n_gone; ++i) {
        cut_drop_circle(rm, gone[i]);
        cut_drop_cell(rm, gone[i]);
    }
    /* the circles within reach of a new cell: |c_j - c_x| < 2 r_j <= 2 rmax; a search over
     * neighbours within 2 rmax of the new centre finds them (their cells chain to it) */
    for (i = 0; i < n_born && err == VP_OK; ++i) {
        vp_idx_t x = born[i], qh = 0, qt = 0;
        vp_real lim = VP_REAL(2.0) * rmax;
        lim = lim * lim * VP_REAL(1.0001);
        search_start(rm);
        rm->seen[x] = rm->seen_stamp;
        rm->queue[qt++] = x;
        while (qh < qt) {
            vp_nb_iter_t it;
            vp_idx_t j;
            nb_start(&it, t, rm->queue[qh++]);
            while ((j = nb_next(&it)) != VP_NONE) {
                vp_real ex = gen[j].c.c.x - gen[x].c.c.x, ey = gen[j].c.c.y - gen[x].c.c.y, d2 = ex * ex + ey * ey;
                vp_real rj = VP_REAL(2.0) * gen[j].c.r;
                if (rm->seen[j] == rm->seen_stamp) {
                    continue;
                }
                rm->seen[j] = rm->seen_stamp;
                if (d2 > lim || qt >= VP_MAX_GENERATORS) {
                    continue;
                }
                rm->queue[qt++] = j;
                if (d2 <= rj * rj * VP_REAL(1.0001) && n_cand < VP_MAX_GENERATORS) {
                    rm->cand[n_cand++] = j;
                }
            }
        }
    }
    if (err != VP_OK) {
        return err;
    }
    /* make the records again: new circles, and the circles near new cells */
    for (i = 0; i < n_born && err == VP_OK; ++i) {
        cut_drop_circle(rm, born[i]);
        err = reach_from(rm, t, gen, born[i]);
    }
    for (i = 0; i < n_cand && err == VP_OK; ++i) {
        if (t->vstate[rm->cand[i]] == VP_TV_ACTIVE) {
            cut_drop_circle(rm, rm->cand[i]);
            err = reach_from(rm, t, gen, rm->cand[i]);
        }
    }
    if (err == VP_OK) {
        err = apply_log(rm, t, gen);
    }
    if (err == VP_OK) {
        err = redo_cells(rm, t, gen);
    }
    if (err == VP_OK) {
        err = redo_gaps(rm, t, gen, false);
    }
    return err;
#endif
}

vp_err_t vp_roadmap_build(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen,
                          vp_idx_t n_gen, vp_vec2_t lo, vp_vec2_t hi, bool weighted)
{
    vp_err_t err;
    uint32_t n;
    vp_idx_t i;
    int c;
    VP_ASSERT(rm != NULL && t != NULL && (gen != NULL || n_gen == 0u));
    if (!(lo.x < hi.x && lo.y < hi.y) || n_gen > VP_MAX_GENERATORS) {
        return VP_ERR_INVALID;
    }
    rm->n_pts = rm->n_live_pts = 0;
    rm->pt_free = VP_NONE;
    rm->n_edges = rm->n_live_edges = 0;
    rm->edge_free = VP_NONE;
    rm->n_border = rm->border_hw = 0;
    rm->border_free = VP_NONE;
    rm->n_vedges = 0;
    rm->lo = lo;
    rm->hi = hi;
    rm->weighted = weighted;
    rm->n_vslots = vedge_slots_for(n_gen);
    for (n = 0; n < rm->n_vslots; ++n) {
        rm->vedge[n].ga = VP_NONE;
    }
    stamp_next(rm);
    rm->n_tri_init = 0; /* tri_pt of [0, t->n_slots) and the generator entries: build_cut_records */
    vp_adj_reset(&rm->adj, 0);
    err = build_cut_records(rm, t, gen, n_gen);
    for (c = 0; c < 4 && err == VP_OK; ++c) {
        vp_vec2_t p;
        vp_idx_t idx;
        p.x = (c == 1 || c == 2) ? hi.x : lo.x;
        p.y = (c >= 2) ? hi.y : lo.y;
        err = border_insert(rm, c, p, VP_NONE, VP_NONE, &idx);
    }
    if (err == VP_OK && t->dim < 2) {
        vp_vec2_t none = {VP_REAL(0.0), VP_REAL(0.0)};
        for (i = 0; i + 1u < t->n_line && err == VP_OK; ++i) {
            vp_idx_t a = t->line[i], b = t->line[i + 1u];
            vp_vedge_t *ve = vedge_find(rm, a, b, true);
            err = ve == NULL ? vedge_full(rm) : emit_bisector(rm, gen, ve, true, none, VP_NONE, true, none, VP_NONE);
        }
    }
    if (t->dim == 2) {
        for (i = 0; i < t->n_slots && err == VP_OK; ++i) {
            int e;
            if (!vp_tri_live(&t->tri[i])) {
                continue;
            }
            for (e = 0; e < 3 && err == VP_OK; ++e) {
                err = emit_tri_edge(rm, t, gen, i, e);
            }
        }
    }
    if (err == VP_OK) {
        err = redo_gaps(rm, t, gen, true);
    }
    return err;
}
