/*
 * vp_triangulation.h — incremental Delaunay (voronoi mode) and regular (power mode) triangulation of
 * grid points, with the paper's circumcircle (Bowyer-Watson) insertion.
 *
 * The hull is closed by ghost triangles that share one symbolic infinite vertex VP_VINF, so every
 * triangle has three neighbours and points outside the hull need no special case. Fewer than three
 * non-collinear points (0, 1, 2, or all on one line) are kept as a sorted line (dim <= 1); the first
 * point off that line turns it into a triangulation. All decisions use the exact predicates of
 * vp_predicates.h: cocircular and collinear inputs, duplicates and hidden (dominated) weighted points
 * are handled exactly. Elements refer to each other by index only; no recursion. Vertices can be
 * removed again (vp_tri_remove), locally: the result is the triangulation of the remaining vertices.
 *
 * Memory: all in vp_triangulation_t, sized by VP_MAX_GENERATORS and VP_MAX_TRIANGLES.
 */
#ifndef VP_TRIANGULATION_H
#define VP_TRIANGULATION_H

#include "vp_predicates.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The infinite vertex of ghost triangles. */
#define VP_VINF ((vp_idx_t)(VP_NONE - 1))

VP_STATIC_ASSERT(VP_MAX_TRIANGLES < (uint32_t)VP_VINF, tri_index_fits);
VP_STATIC_ASSERT(VP_MAX_GENERATORS < (uint32_t)VP_VINF, gen_index_fits);
VP_STATIC_ASSERT(VP_MAX_TRIANGLES >= 2 * VP_MAX_GENERATORS, tri_capacity_enough);

/* A triangle: vertices counter-clockwise (a ghost triangle has VP_VINF as one vertex, the outside of
 * its hull edge lies to the left of the edge's finite vertices taken in that cyclic order, so a ghost
 * (a, b, VP_VINF) stands for the hull edge b -> a of the counter-clockwise hull; VP_VINF may sit at any
 * of the three positions);
 * n[i] is the neighbour across the edge opposite v[i]. A free slot has v[0] == VP_NONE and its next
 * free slot in n[0]. */
typedef struct {
    vp_idx_t v[3];
    vp_idx_t n[3];
} vp_tri_t;

enum { VP_TV_UNUSED = 0, VP_TV_ACTIVE = 1, VP_TV_HIDDEN = 2, VP_TV_STAGED = 3 /* vp_tri_stage */ };

/* A vertex's point and weight; its triangle and state are in vp_triangulation_t.vtri / vstate (apart, so
 * that no entry is padded to the weight's alignment: 16 + I + 1 bytes a vertex, not 24). */
typedef struct {
    vp_ipoint_t p;
    int64_t w;     /* weight (0 in Delaunay mode) */
} vp_tvert_t;

/* Entries of the change log (each kind). RAM: 5 * VP_TRI_LOG * I */
#define VP_TRI_LOG VP_MAX_TRIANGLES

typedef struct {
    vp_tvert_t vert[VP_MAX_GENERATORS];
    vp_idx_t vtri[VP_MAX_GENERATORS];  /* dim == 2 and active: one incident triangle of the vertex (may be
                                          a ghost); otherwise VP_NONE */
    uint8_t vstate[VP_MAX_GENERATORS]; /* VP_TV_* (read it through vp_tri_vstate) */
    vp_tri_t tri[VP_MAX_TRIANGLES];
    vp_idx_t n_slots;   /* slots [0, n_slots) have been handed out at least once */
    vp_idx_t free_head; /* first free slot below n_slots, VP_NONE if none */
    vp_idx_t n_tri;     /* live triangles, ghosts included */
    vp_idx_t n_active;  /* active (not hidden) vertices */
    int8_t dim;         /* -1 empty, 0 one point, 1 all collinear, 2 triangulated */
    bool weighted;      /* regular (power) triangulation when true */
    vp_idx_t line[VP_MAX_GENERATORS]; /* dim <= 1: the active vertices in order along their line */
    vp_idx_t n_line;
    vp_idx_t hint;      /* where the next point location starts (dim == 2: always a live triangle) */
    uint32_t rng;       /* state of the walk's coin (deterministic) */
    vp_idx_t v_end;     /* one past the highest vertex index ever inserted (the jump's sample range) */
    vp_idx_t v_init;    /* vertex-indexed entries [0, v_init) are initialised; the others read as
                         * VP_TV_UNUSED (vp_tri_vstate): init and reset cost what is used, not capacity */
    bool bulk;          /* inside vp_tri_insert_all: walks start at the last insertion, no jump */
    /* dim == 2: every hidden vertex sits in the list of one live finite triangle that contains it (its
     * closure), so that a removal finds the hidden vertices it may uncover without a scan.
     * RAM: VP_MAX_TRIANGLES * I + 2 * VP_MAX_GENERATORS * I */
    vp_idx_t hid_head[VP_MAX_TRIANGLES]; /* first hidden vertex of the triangle, VP_NONE if none */
    vp_idx_t hid_tri[VP_MAX_GENERATORS]; /* hidden vertex -> its triangle; VP_NONE otherwise and in dim <= 1 */
    vp_idx_t hid_next[VP_MAX_GENERATORS]; /* next hidden vertex of the same triangle */
    /* scratch of one insertion, kept here so that the stack stays small */
    vp_idx_t cavity[VP_MAX_TRIANGLES];
    vp_idx_t stack[VP_MAX_TRIANGLES];
    uint8_t mark[VP_MAX_TRIANGLES];
    vp_idx_t bnd[VP_MAX_TRIANGLES + 4]; /* boundary edges of the cavity as (triangle, edge) pairs */
    uint8_t bnd_edge[VP_MAX_TRIANGLES + 4];
    vp_idx_t link[VP_MAX_GENERATORS + 1]; /* vertex -> new triangle starting at it; [VP_MAX_GENERATORS] is VP_VINF */
    /* scratch of one removal: the polygon left by the removed vertex and the vertex that blocks each ear.
     * RAM: 2 * (VP_MAX_GENERATORS + 1) * I */
    vp_idx_t hole[VP_MAX_GENERATORS + 1];
    vp_idx_t hole_blk[VP_MAX_GENERATORS + 1];
    /* change log since the last vp_tri_log_reset, read by vp_roadmap_update */
    vp_idx_t log_dead[VP_TRI_LOG];       /* slots of destroyed triangles */
    vp_idx_t log_dead_v[3 * VP_TRI_LOG]; /* their vertices, as they were */
    vp_idx_t log_new[VP_TRI_LOG];        /* slots of created triangles (some may have died again) */
    vp_idx_t n_log_dead, n_log_new;
    bool log_full; /* more changes than the log holds, or a change made in dim <= 1: rebuild instead */
} vp_triangulation_t;

/* Start empty. weighted selects the regular triangulation (power mode). Cost: a few scalars; the arrays
 * are initialised as they come into use (vertices up to v_init, triangle slots up to n_slots), so that a
 * planner of a large capacity starts, and is reset, in time and resident memory of what it holds. */
void vp_tri_init(vp_triangulation_t *t, bool weighted);

/* The state (VP_TV_*) of vertex v: VP_TV_UNUSED for every index not yet in use. Read vertex states
 * through this, never t->vstate[v] directly: entries at and above v_init are not initialised. */
static inline uint8_t vp_tri_vstate(const vp_triangulation_t *t, vp_idx_t v)
{
    return (v < t->v_init) ? t->vstate[v] : (uint8_t)VP_TV_UNUSED;
}

/* Insert vertex v (v < VP_MAX_GENERATORS, state UNUSED) at grid point p with weight w (w >= 0, < 2^62;
 * ignored unless weighted). Afterwards vstate[v] is ACTIVE, or HIDDEN when v duplicates an active
 * point (Delaunay: always; regular: when its weight is not larger) or is dominated; an insertion may
 * also turn other vertices HIDDEN. Returns VP_OK; VP_ERR_CAPACITY when the triangles would not fit
 * (nothing changed); VP_ERR_INTERNAL if a consistency check fails (nothing changed); VP_ERR_INVALID
 * when weighted and w is outside [0, 2^62), or v is out of range or not UNUSED (that is also an
 * assert; nothing changed). "Nothing changed" excludes the scratch arrays cavity..hole_blk.
 * A vertex that ends up hidden joins the hidden list of a triangle containing it (dim 2).
 * Cost: a jump-and-walk (the nearest of about n^(1/3) sampled vertices and the last insertion's, then a
 * walk: O(n^(1/3)) expected, independent of where the last insertion was) plus the size of the cavity, plus (hidden vertices of the cavity)
 * x (its boundary) orientations to give them their new triangles; the first point off a line builds the
 * fan of the 2 * n_line triangles at once (and scans the vertices for hidden ones). Stack (-Os,
 * predicates included, from -fcallgraph-info): 568 bytes on Cortex-M4F, 632 on Cortex-M0+. */
vp_err_t vp_tri_insert(vp_triangulation_t *t, vp_idx_t v, vp_ipoint_t p, int64_t w) VP_CHECK_RESULT;

/* Bulk build, step 1: record point p and weight w of vertex v (v < VP_MAX_GENERATORS, state UNUSED)
 * for vp_tri_insert_all; vstate[v] becomes STAGED, the triangulation does not change. Returns VP_OK,
 * VP_ERR_INVALID as vp_tri_insert (v out of range or not UNUSED: also an assert; weight out of range). */
vp_err_t vp_tri_stage(vp_triangulation_t *t, vp_idx_t v, vp_ipoint_t p, int64_t w) VP_CHECK_RESULT;

/* Bulk build, step 2: insert the staged vertices 0..n-1 into the empty triangulation t (fresh from
 * vp_tri_init) in a spatial order: a deterministic shuffle, BRIO rounds (each the last 3/4 of what is
 * left), each round in Hilbert order by median splits, in place (the order lives in the removal scratch
 * hole[], no extra RAM), no recursion. The result is the triangulation vp_tri_insert gives for the
 * vertices in index order 0..n-1: the same triangles (up to ties: cocircular / coplanar lifted points,
 * where no triangulation is canonical; slot numbers differ) and the same ACTIVE / HIDDEN states: among
 * exact duplicates (equal point and weight) the lowest index is the active one.
 * Returns VP_OK; VP_ERR_INVALID (t not empty, n > VP_MAX_GENERATORS, or a vertex below n not STAGED;
 * nothing changed); otherwise the error of the vp_tri_insert that failed (VP_ERR_CAPACITY,
 * VP_ERR_INTERNAL), with the vertices inserted before it in place and the others still STAGED.
 * Cost: O(n log n) expected for the sort, then insertions whose walks are short (Hilbert neighbours).
 * Stack: vp_tri_insert's plus 24 range frames of 12 bytes (64 above 1024 generators). */
vp_err_t vp_tri_insert_all(vp_triangulation_t *t, vp_idx_t n) VP_CHECK_RESULT;

/* Remove vertex v (ACTIVE or HIDDEN): afterwards the triangulation is that of the remaining vertices, the
 * one a fresh insertion of them gives (up to ties, where it is not unique: cocircular / coplanar lifted
 * points, equal duplicates), and vert[v] is UNUSED again (p, w cleared) so v can be inserted again.
 * - ACTIVE, dim 2: the star of v goes and its polygon (VP_VINF included for a hull vertex) is filled by
 *   ear elimination: an ear is cut when no vertex of the polygon is in conflict with it, by the exact
 *   in-circle / power test (ghost ears by the half-plane and 1D tests). The hidden vertices listed in the
 *   star's triangles, the only ones the removal can uncover, are then inserted again (each becomes active
 *   or stays hidden). vtri[] of the polygon's vertices and the hint are set to new live triangles.
 * - ACTIVE, dim 2, the other active vertices collinear or fewer than 3: then every triangle is in v's star
 *   or next to it; all are freed and the remaining vertices inserted again into an empty line, by the
 *   line's rules (which may hide some; a hidden vertex off the line makes it two-dimensional again).
 * - ACTIVE, dim <= 1: taken off the line; the hidden vertices between its two neighbours are inserted
 *   again. Costs a scan of all VP_MAX_GENERATORS vertices (dim <= 1 only).
 * - HIDDEN: it leaves its triangle's list; the triangulation does not change.
 * Change log: every destroyed triangle is appended to log_dead (with its vertices), every created one to
 * log_new; a slot refilled in place is in both. A removal in dim <= 1 or one that changes the dimension
 * sets log_full.
 * Returns VP_OK; VP_ERR_INVALID when v is UNUSED (nothing changed) or out of range (also an assert);
 * VP_ERR_CAPACITY when the h hidden vertices of the star might not fit back (2h - 2 free slots are
 * needed; nothing changed); VP_ERR_INTERNAL when a consistency check of the star or the polygon fails
 * (nothing changed). "Nothing changed" excludes the scratch arrays cavity..hole_blk. The insertions
 * that follow the filled polygon can fail only for a structure that was already inconsistent; they
 * would then return VP_ERR_INTERNAL with the removal done.
 * Cost, dim 2: degree d of v: O(d) ear tests of O(d) predicates each per cut in the worst case (an ear
 * blocked by a vertex still in the polygon is not tested again), O(d^2) in practice, no scan; plus one
 * insertion per hidden vertex of the star. Stack (as for vp_tri_insert): 656 bytes on Cortex-M4F, 728
 * on Cortex-M0+. */
vp_err_t vp_tri_remove(vp_triangulation_t *t, vp_idx_t v) VP_CHECK_RESULT;

/* Empty the change log. Insertions and removals append to it the triangles they destroy and create,
 * so that a caller can update what it derives from the triangulation locally (vp_roadmap_update). */
void vp_tri_log_reset(vp_triangulation_t *t);

/* Find a live triangle containing grid point p (on its boundary counts; for points outside the hull a
 * ghost triangle whose hull edge sees p). dim must be 2. Returns VP_OK or VP_ERR_STATE (dim < 2);
 * VP_ERR_INTERNAL only for a corrupted structure. Advances t->rng (the walk's coin) and moves the hint.
 * Cost: jump-and-walk as in vp_tri_insert, O(n^(1/3)) expected orientation tests. */
vp_err_t vp_tri_locate(vp_triangulation_t *t, vp_ipoint_t p, vp_idx_t *tri) VP_CHECK_RESULT;

/* The neighbours of active vertex v in counter-clockwise order (VP_VINF included when v is on the
 * hull), written to out[0..*n) with at most cap entries; in dim <= 1 its neighbours on the line.
 * Entry i and entry i+1 (cyclically) span the triangle (v, out[i], out[i+1]), counter-clockwise.
 * A hull vertex lists VP_VINF last: out[0] is the next hull vertex counter-clockwise, out[*n-2] the
 * previous one. In dim <= 1 the order is [previous, next] along line[] (either may be missing).
 * Returns VP_OK, VP_ERR_CAPACITY (cap too small; out holds the first cap, *n = cap), VP_ERR_INVALID
 * (v not active), VP_ERR_INTERNAL (corrupted structure). Cost: two turns around v. */
vp_err_t vp_tri_ring(const vp_triangulation_t *t, vp_idx_t v, vp_idx_t *out, vp_idx_t cap, vp_idx_t *n)
    VP_CHECK_RESULT;

/* Check every invariant: links symmetric, every finite triangle counter-clockwise, vertex->triangle
 * links valid, Euler count (n_tri == 2*n_active - 2 in dim 2), and the empty-circle / power property on
 * every edge (locally Delaunay / regular, which implies it globally), the hull convex and winding once,
 * one fan of triangles per vertex, hidden vertices not in conflict, the scratch marks at rest.
 * Slots handed out but on no free list are tolerated (not counted as leaks).
 * Cost O(triangles) plus one walk per hidden vertex. Returns VP_OK or VP_ERR_INTERNAL. Used by the
 * tests; cheap enough for debugging. */
vp_err_t vp_tri_validate(const vp_triangulation_t *t) VP_CHECK_RESULT;

/* True when the triangle slot is live; true when it is a ghost (one vertex is VP_VINF). */
static inline bool vp_tri_live(const vp_tri_t *tr) { return tr->v[0] != VP_NONE; }
static inline bool vp_tri_ghost(const vp_tri_t *tr)
{
    return tr->v[0] == VP_VINF || tr->v[1] == VP_VINF || tr->v[2] == VP_VINF;
}

#ifdef __cplusplus
}
#endif

#endif /* VP_TRIANGULATION_H */
