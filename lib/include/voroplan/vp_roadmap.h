/*
 * vp_roadmap.h — from a triangulation of inflated circles to the roadmap: path points, roadmap edges
 * and the adjacency matrix.
 *
 * Voronoi (or power) vertices are the circumcentres (power centres) of finite triangles; each
 * triangulation edge between two active generators gives a Voronoi edge on their bisector (a segment,
 * a ray at the hull, a line in dim 1). Every edge is clipped to the workspace shrunk by the robot
 * radius and the parts inside inflated circles are cut off; the free parts of the shrunk workspace
 * boundary close the roadmap. Every roadmap edge is then at least robot radius + safety from every
 * obstacle's circumscribed circle.
 */
#ifndef VP_ROADMAP_H
#define VP_ROADMAP_H

#include "vp_triangulation.h"
#include "vp_search.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a path point is. */
enum {
    VP_PT_VERTEX = 0,   /* a Voronoi / power vertex */
    VP_PT_CUT = 1,      /* where a Voronoi edge meets an inflated circle */
    VP_PT_BOUNDARY = 2, /* where a Voronoi edge meets the shrunk workspace boundary */
    VP_PT_CORNER = 3,   /* a corner of the shrunk workspace */
    VP_PT_BCUT = 4,     /* where the shrunk workspace boundary meets an inflated circle */
    VP_PT_START = 5,
    VP_PT_GOAL = 6,
    VP_PT_MIDPOINT = 7, /* midpoint of a roadmap edge, joined to start or goal (voronoi mode) */
    VP_PT_LINK = 8      /* where a start/goal connection meets a roadmap edge (power mode) */
};

/* A generator as the roadmap sees it: an inflated circle and its grid image, the same values (the
 * planner makes them so): c.c is g in metres (rounded to vp_real) and, in power mode, c.r^2 is w in
 * square metres. The constructions use c, a Voronoi vertex g and w (its offset from a generator in
 * exact integers: vp_power_centre). */
typedef struct {
    vp_circle_t c;     /* inflated circle (metres) */
    vp_ipoint_t g;     /* centre on the predicate grid */
    int64_t w;         /* grid weight (power mode: inflated radius^2 on the grid; voronoi mode: 0) */
} vp_gen_t;

/* One roadmap edge between path points a and b. For a piece of the Voronoi edge of generators
 * (g0, g1), both are set; for a piece of the workspace boundary g0 is the generator whose cell holds
 * it (VP_NONE if there is no generator) and g1 is VP_NONE. */
typedef struct {
    vp_idx_t a, b;
    vp_idx_t g0, g1;
} vp_redge_t;

#define VP_PT_FREE 255 /* kind of a free point slot */

/* Voronoi edges a diagram can have at once (a triangulation of G vertices has at most 3G - 6 edges), and
 * the slots of their table (open addressing, linear probing, loaded to at most 4/5: issue 9, RAM). */
#define VP_MAX_VEDGES (3 * VP_MAX_GENERATORS)
#define VP_VEDGE_SLOTS ((5 * VP_MAX_VEDGES) / 4 + 1)

/* A Voronoi edge of the current diagram and the roadmap pieces made from it. */
typedef struct {
    vp_idx_t ga, gb;   /* generators, ga < gb; ga == VP_NONE: empty slot */
    vp_idx_t head;     /* its first piece (a roadmap edge), the others chained through enext */
    vp_idx_t cross[2]; /* border entries it made where it leaves the workspace, VP_NONE */
    uint16_t stamp;    /* last pass (build or update) that emitted it: the low 16 bits of vp_roadmap_t.stamp
                          (stamp_next clears these when those wrap) */
} vp_vedge_t;

/* A point where a Voronoi edge meets the shrunk workspace boundary, or a corner. Entries are kept in
 * perimeter order in `order`; `gap` holds the roadmap pieces of the boundary from this entry to the
 * next one in that order. Its point and its position along the perimeter follow from side and t
 * (vp_roadmap.c border_p, border_s). */
typedef struct {
    vp_real t;       /* its coordinate along its side (x on the bottom and the top, y on the sides) */
    vp_idx_t pt;     /* its path point once created, else VP_NONE */
    vp_idx_t ga, gb; /* generators of the crossing Voronoi edge; VP_NONE for a corner */
    vp_idx_t gap;    /* first piece of the boundary after it (chained through enext) */
    vp_idx_t pos;    /* its index in order[]; VP_NONE for a free slot */
    vp_idx_t cell;   /* the generator whose cell holds its gap (VP_NONE: none) */
    uint8_t dirty;   /* its gap must be made again */
    uint8_t side;    /* 0 bottom, 1 right, 2 top, 3 left (a corner: the side whose start or end it is
                        that gives its position again) */
} vp_border_t;

typedef struct {
    /* path points: slots [0, n_pts) of which the free ones have kind VP_PT_FREE; a free slot's pt.x
     * chains the free list (its next free slot as a number, -1 none: vp_roadmap.c free_next) */
    vp_vec2_t pt[VP_MAX_POINTS];
    uint8_t kind[VP_MAX_POINTS]; /* VP_PT_* */
    vp_idx_t n_pts, pt_free, n_live_pts;
    /* roadmap edges: slots [0, n_edges), a free one has a == VP_NONE */
    vp_redge_t edge[VP_MAX_EDGES];
    vp_idx_t enext[VP_MAX_EDGES]; /* chain of an owner's pieces, or the free list */
    vp_idx_t n_edges, edge_free, n_live_edges;
    vp_adjmat_t adj;
    vp_vec2_t lo, hi; /* the shrunk workspace the roadmap was built in */
    bool weighted;
    /* owners of the pieces */
    vp_idx_t tri_pt[VP_MAX_TRIANGLES]; /* Voronoi vertex point of a triangle, VP_NONE until used */
    vp_vedge_t vedge[VP_VEDGE_SLOTS];
    vp_idx_t n_vedges;
    /* What is in use (init and build cost what the map holds, not the capacity): the table's size for
     * this build (vedge_slots_for: twice the generators with room to spare, at most VP_VEDGE_SLOTS; an
     * update that outgrows it asks for a build), the tri_pt[] entries and the generator-indexed entries
     * (cut_head, cut_chead, dcell_mark, seen) initialised so far. */
    uint32_t n_vslots;
    vp_idx_t n_tri_init, n_gen_init;
    vp_border_t border[VP_MAX_BORDER];
    vp_idx_t order[VP_MAX_BORDER]; /* live border entries by s */
    vp_idx_t n_border, border_hw, border_free;
    uint32_t stamp;
#ifndef VP_NO_VORONOI_MODE
    /* voronoi mode: circles reaching into cells beyond their own ("cut records"), listed per cell
     * and per circle (compiled out with -DVP_NO_VORONOI_MODE, as the update scratch below) */
    vp_idx_t cut_head[VP_MAX_GENERATORS];  /* per cell */
    vp_idx_t cut_chead[VP_MAX_GENERATORS]; /* per circle */
    vp_idx_t cut_next[VP_MAX_CUTS];        /* next in its cell's list, or the free list */
    vp_idx_t cut_cnext[VP_MAX_CUTS];       /* next in its circle's list */
    vp_idx_t cut_circle[VP_MAX_CUTS];
    vp_idx_t cut_cell[VP_MAX_CUTS];
    vp_idx_t n_cuts, cut_free;
    vp_idx_t dcell[VP_MAX_GENERATORS]; /* update scratch: cells whose cut records changed */
    uint32_t dcell_mark[VP_MAX_GENERATORS];
    vp_idx_t n_dcell;
    vp_idx_t cand[VP_MAX_GENERATORS];
    vp_idx_t queue[VP_MAX_GENERATORS];
    uint32_t seen[VP_MAX_GENERATORS];
    uint32_t seen_stamp;
#endif
} vp_roadmap_t;

/* Build the roadmap of triangulation t over generators gen[0..n_gen) inside the workspace [lo, hi]
 * already shrunk by the robot radius (lo < hi on both axes). weighted: power mode (cuts need only the
 * cell's own circle) or voronoi mode (circles may reach into other cells: found by a bounded search
 * over the triangulation). Returns VP_OK, VP_ERR_INVALID (box), VP_ERR_CAPACITY (points, edges, border
 * entries or cut records full), VP_ERR_INTERNAL. */
vp_err_t vp_roadmap_build(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen,
                          vp_idx_t n_gen, vp_vec2_t lo, vp_vec2_t hi, bool weighted) VP_CHECK_RESULT;

/* Power mode: bring the roadmap up to date after the triangulation changes recorded in t's change log
 * (vp_tri_log_*), touching only the Voronoi edges of the destroyed and created triangles, their
 * vertices and the boundary next to their crossings: cost proportional to the change. The result is the
 * roadmap vp_roadmap_build would make (same points and edges up to order). Returns VP_OK, VP_ERR_STATE
 * (voronoi mode, or a log that overflowed or a change of dimension, or more Voronoi edges than the
 * table was sized for at the last build: build instead), VP_ERR_CAPACITY
 * (the roadmap is then half-updated: build it again from the triangulation it fitted), VP_ERR_INTERNAL. */
vp_err_t vp_roadmap_update(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen, vp_idx_t n_gen)
    VP_CHECK_RESULT;

/* Voronoi mode: the same after generators gone[0..n_gone) left the triangulation and born[0..n_born)
 * entered it (the log records the triangles), rmax an upper bound of every inflated radius. The cut
 * records of the circles that left, that came, and of the circles within reach of a new cell are made
 * again, and the Voronoi edges and boundary pieces of every cell whose records changed are re-made.
 * Returns as vp_roadmap_update (VP_ERR_STATE in power mode). */
vp_err_t vp_roadmap_update_cells(vp_roadmap_t *rm, const vp_triangulation_t *t, const vp_gen_t *gen,
                                 const vp_idx_t *gone, vp_idx_t n_gone, const vp_idx_t *born, vp_idx_t n_born,
                                 vp_real rmax) VP_CHECK_RESULT;

/* The active generator whose (power) cell holds q, by greedy descent over the triangulation from a
 * vertex of t->hint; VP_NONE without generators. Cost O(walk). */
vp_idx_t vp_roadmap_cell(const vp_triangulation_t *t, const vp_gen_t *gen, bool weighted, vp_vec2_t q);

/* Take a point slot (the last freed one first) for p; *idx its index. VP_ERR_CAPACITY when full. */
vp_err_t vp_roadmap_add_point(vp_roadmap_t *rm, vp_vec2_t p, uint8_t kind, vp_idx_t *idx) VP_CHECK_RESULT;
/* Free point slot i; its edges must be gone. Freeing in the reverse order of taking restores the
 * exact previous state (slots, free list, matrix size). */
void vp_roadmap_free_point(vp_roadmap_t *rm, vp_idx_t i);
/* Take an edge slot for a-b (sets the matrix entry); *idx its index (may be NULL). VP_ERR_CAPACITY when
 * full. a == b is refused as VP_ERR_INVALID. */
vp_err_t vp_roadmap_add_edge(vp_roadmap_t *rm, vp_idx_t a, vp_idx_t b, vp_idx_t g0, vp_idx_t g1, vp_idx_t *idx)
    VP_CHECK_RESULT;
/* Free edge slot e and clear its matrix entry. */
void vp_roadmap_free_edge(vp_roadmap_t *rm, vp_idx_t e);

#ifdef __cplusplus
}
#endif

#endif /* VP_ROADMAP_H */
