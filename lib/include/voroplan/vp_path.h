/*
 * vp_path.h — the exact shortest path among discs in a rectangle (the planning model), in static memory.
 *
 * The robot centre stays in the rectangle [lo, hi] (the workspace shrunk by the robot radius) and out of
 * the open discs (the inflated circles). The shortest such path is made of straight segments tangent to
 * the discs (start/goal to disc tangents, bitangents) and arcs along disc boundaries; vp_path_shortest
 * finds it by A* over that tangent graph, generated lazily (see vp_path.c for the argument that the
 * result is the global optimum, and for what is not optimal when start or goal lies in a margin ruled
 * by true shapes, vp_path_set_margin). Arcs come out as polyline vertices that never enter their disc (the
 * polyline circumscribes the arc), within a given deviation of it.
 *
 * Start or goal may lie inside discs (an obstacle's margin, not a collision): a segment that starts
 * (ends) inside a disc must obey the disc's margin rule — by default move straight away from (come
 * straight towards) its centre; with vp_path_set_margin the caller's rule for the true shapes the disc
 * stands for (never closer to a shape than the segment's ends, the cone of allowed directions given by
 * the shapes' outward normals) — and end (start) outside it; where a ray from the start along an edge
 * of that cone, or along a tangent to another disc whose tangent point lies inside the start's discs,
 * leaves the last of them, the path may bend (and the same for the goal). Start and goal inside one
 * disc: the path may bend once on its circle between a segment from the start and one to the goal, at
 * the allowed point of least total length (the bounce: it leaves the disc and comes back).
 *
 * Memory: all in vp_path_ws_t (caller-owned, see vp_config.h: VP_MAX_PATH_NODES, VP_MAX_PATH_GRID,
 * VP_MAX_PATH_SCAN).
 * No heap, no recursion, every loop bounded by a capacity.
 */
#ifndef VP_PATH_H
#define VP_PATH_H

#include "vp_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Discs one search can hold: power mode uses the generators, voronoi mode also each obstacle's own. */
#define VP_PATH_MAX_DISCS (VP_MAX_GENERATORS + VP_MAX_OBSTACLES)
/* Exit points of the start's margin, entry points of the goal's (the edges of the cone of allowed
 * directions: 2, and a few more that rounding cannot tell apart; tangents that graze another disc inside
 * the margin: 0-2 in the unit tests' maps; of more, the nearest, whatever the order of the discs). */
#define VP_PATH_MARGIN 4u
#define VP_PATH_TARGETS (1u + VP_PATH_MARGIN)
/* The start's bend points: its margin's exit points, and one bounce point (start and goal inside one
 * disc: where the path leaves that disc and comes back, vp_path.c "bounce"). */
#define VP_PATH_EXITS (VP_PATH_MARGIN + 1u)
/* Angles a bounce point's search samples around a disc's circle. */
#define VP_PATH_BOUNCE_SAMPLES 128u
/* Directions one disc's margin rule may give at a point (vp_path_away_fn). */
#define VP_PATH_AWAY 4u
/* Hash slots of the node table (keys of reached / refuted tangents). */
#define VP_PATH_HASH (2 * VP_MAX_PATH_NODES)

VP_STATIC_ASSERT(VP_PATH_MAX_DISCS < 0x3FFFFFFF, path_discs_fit);
VP_STATIC_ASSERT(VP_MAX_PATH_NODES < VP_NONE, path_nodes_fit);

/* The margin rule of the caller's model (optional: vp_path_set_margin; without it a disc is its own
 * shape: "away" is straight away from its centre). tag is the value given to vp_path_add_disc_tag.
 * away: at q inside the disc, up to cap unit vectors u (written to u, count returned) such that a move
 * from q in a direction v with v . u >= 0 for all of them never comes closer to the shapes the disc
 * stands for (the outward normals at the nearest points of those shapes that q is within the margin
 * of); 0: no constraint. seg: is the segment a-b, which has an end inside the disc, allowed by the
 * rule of the shapes the disc stands for (the caller's exact rule, the final word on such segments). */
typedef uint8_t (*vp_path_away_fn)(const void *ctx, vp_idx_t tag, vp_vec2_t q, vp_vec2_t *u, uint8_t cap);
typedef bool (*vp_path_seg_fn)(const void *ctx, vp_idx_t tag, vp_vec2_t a, vp_vec2_t b);

/* One node of the search: a point where the path bends (on a disc, with its turning sense), the start,
 * an exit or entry point of a margin, the goal. */
typedef struct {
    vp_vec2_t pt;
    vp_real g;        /* exact length from the start (arcs included) */
    vp_real cf;       /* f of its next candidate, VP_REAL_INF when none is left */
    vp_real dep;      /* sweep of the arc along the parent's disc before the segment (when dep_o != 0) */
    vp_real lim[2];   /* how far the free arc reaches from pt, clockwise [0] / counter-clockwise [1], plus
                         the angle tolerance */
    uint32_t cid;     /* id of the next candidate */
    uint32_t ksrc, kdst; /* the key: where the last segment comes from and goes to */
    vp_idx_t disc;    /* disc the node lies on, VP_NONE for start and goal */
    vp_idx_t parent;
    vp_idx_t hpos;    /* position in the heap, VP_NONE if not in it */
    vp_idx_t hnext;   /* next node in the same hash slot */
    int8_t orient;    /* turning sense on disc: +1 counter-clockwise, -1 clockwise, 0 none */
    int8_t dep_o;     /* turning sense of the arc on the parent's disc before the segment, 0 none */
    uint8_t kind;
    uint8_t unchecked; /* the next candidate's segment is not checked yet (next_cand) */
} vp_pnode_t;

/* One candidate of a scan (next_cand): its f, where it ends, its id. */
typedef struct {
    vp_real f;
    vp_vec2_t at;
    uint32_t id;
} vp_path_sb_t;

/* Workspace of the shortest-path search. RAM: see VP_MAX_PATH_NODES in vp_config.h. */
/* One candidate edge out of a node (vp_path.c). */
typedef struct {
    vp_vec2_t from, arr;
    vp_real cost, dep;
    uint32_t ksrc, kdst;
    vp_idx_t disc;
    int8_t orient, dep_o;
    uint8_t kind;
    bool seg;
} vp_path_cand_t;

/* A node's cursor (cf, cur, cid: its current candidate) and the least candidates after it found so far
 * (e[0 .. n), in key order, at most VP_MAX_PATH_SCAN: the workspace's sb), for vp_path.c next_cand. */
typedef struct {
    vp_real cf, lim;
    vp_vec2_t cur;
    uint32_t cid, qs, n;
    uint64_t work; /* candidates evaluated */
    vp_path_sb_t *e;
    vp_path_cand_t *c; /* next_cand's candidate, the scratch of the scan */
} vp_path_scan_t;

/* The discs whose centres may lie in a box of grid cells, then the large ones (vp_path.c gq_start /
 * gq_next). */
typedef struct {
    uint32_t i0, i1, j, j1, k, end;
    bool big;
} vp_path_gq_t;

/* A segment check's walk over the discs that hold its start or goal end, for the caller's margin rule
 * (vp_path.c margin_rule / mr_next). */
typedef struct {
    vp_path_gq_t q;
    vp_vec2_t a, b;
    uint8_t st;
    bool a_may, b_may, from_a;
} vp_path_mr_t;

typedef struct {
    vp_circle_t disc[VP_PATH_MAX_DISCS];
    vp_idx_t tag[VP_PATH_MAX_DISCS];       /* the caller's tag of a disc (vp_path_add_disc_tag) */
    vp_path_away_fn away;                  /* margin rule, NULL: the disc is its own shape */
    vp_path_seg_fn seg_ok;
    const void *mctx;
    vp_pnode_t node[VP_MAX_PATH_NODES];
    vp_idx_t heap[VP_MAX_PATH_NODES];
    vp_idx_t hash[VP_PATH_HASH];
    uint32_t n_hash; /* heads in use: the table grows with the nodes of the searches (rehashed) */
    vp_idx_t n_disc, n_node, n_heap;
    vp_vec2_t lo, hi, start, goal;
    vp_vec2_t tgt[VP_PATH_TARGETS]; /* the goal and the entry points of its margin */
    vp_idx_t tgt_disc[VP_PATH_TARGETS];
    uint8_t n_tgt;
    vp_vec2_t ex[VP_PATH_EXITS]; /* the exit points of the start's margin, then the bounce point */
    vp_idx_t ex_disc[VP_PATH_EXITS];
    uint8_t n_ex;
    /* the grid (set up by vp_path_shortest, which sorts disc[] / tag[] by it): disc[cell[k] ..
     * cell[k + 1]) have their centres in cell k (column k % gnx, row k / gnx, of side gs from gorg; the
     * outer cells reach to infinity), disc[cell[gnx * gny] .. n_disc) are larger than gs (scanned by
     * every check); grmax: the largest radius in a cell, with a margin for rounding */
    vp_idx_t cell[VP_MAX_PATH_GRID + 1];
    vp_vec2_t gorg;
    vp_real gs, ginv, grmax;
    uint32_t gnx, gny;
    vp_path_sb_t sb[VP_MAX_PATH_SCAN]; /* the least candidates of the scan under way */
    /* off the stack (vp_path.c): the search's popped candidate, next_cand's scan and candidate; the
     * segment checks and the margin rule run below both (the worst stack of a plan) */
    vp_path_cand_t sc, nc;
    vp_path_scan_t ns;
    vp_path_mr_t mr; /* the margin rule's walk (seg_free): not on the stack while the caller's rule runs */
    vp_vec2_t mp_u[2][VP_PATH_AWAY]; /* margin_points' cone directions and grid walks, likewise; during
                                      * the search mp_u[0] holds a scan's wedge (vp_path.c scan_cone) */
    vp_path_gq_t mp_q[2];
    vp_vec2_t cone_u[VP_PATH_AWAY]; /* the caller's directions of a cone test (vp_path.c in_cone) */
    vp_real tol, atol;       /* length and angle tolerances */
    uint32_t expanded;       /* nodes reached (statistics) */
    uint32_t refuted;        /* popped edges whose segment was blocked (statistics) */
    uint64_t work, work_max; /* candidates the scans evaluated so far, and the most (VP_PATH_WORK) */
} vp_path_ws_t;

/* Make ws ready (once, before its first reset: clears the node table). */
void vp_path_init(vp_path_ws_t *ws);
/* Start a new disc set in the rectangle [lo, hi]. */
void vp_path_reset(vp_path_ws_t *ws, vp_vec2_t lo, vp_vec2_t hi);
/* Add one disc (copied). Returns VP_OK, VP_ERR_CAPACITY (VP_PATH_MAX_DISCS), VP_ERR_INVALID (r < 0). A
 * disc that stays clear of the rectangle by more than a margin (vp_path.c disc_near_rect) changes no path:
 * it is left out (VP_OK), and n_disc does not count it. */
vp_err_t vp_path_add_disc(vp_path_ws_t *ws, vp_circle_t c) VP_CHECK_RESULT;
/* The same, with a tag handed to the margin rule's callbacks. */
vp_err_t vp_path_add_disc_tag(vp_path_ws_t *ws, vp_circle_t c, vp_idx_t tag) VP_CHECK_RESULT;
/* Install the margin rule of the caller's model (after vp_path_reset, which removes it): both callbacks
 * or none (NULL). */
void vp_path_set_margin(vp_path_ws_t *ws, vp_path_away_fn away, vp_path_seg_fn seg_ok, const void *ctx);

/* The shortest path from start to goal (both inside [lo, hi], neither in a disc's interior except as
 * described above). pts[0..*n) receives the polyline (start first, goal last; arcs as vertices outside
 * their disc within max_dev of it, max_dev > 0), *len the exact length (arcs as arcs), *len_poly the
 * polyline's. Returns VP_OK, VP_ERR_NO_PATH, VP_ERR_CAPACITY (nodes, more than cap points, or more work
 * than VP_PATH_WORK allows: a deterministic count, not a time),
 * VP_ERR_INVALID (max_dev not > 0). Sorts the discs added since the reset by a grid of the rectangle
 * (their order, not their set, changes; the path does not depend on the order they were added in).
 * Cost: O(discs log discs), then per node and per segment check the discs near it (see vp_path.c,
 * "Locality"); stack < 1 KiB. */
vp_err_t vp_path_shortest(vp_path_ws_t *ws, vp_vec2_t start, vp_vec2_t goal, vp_real max_dev, vp_vec2_t *pts,
                          vp_idx_t cap, vp_idx_t *n, vp_real *len, vp_real *len_poly) VP_CHECK_RESULT;

#ifdef __cplusplus
}
#endif

#endif /* VP_PATH_H */
