/*
 * vp_search.h — the roadmap's adjacency matrix and the paper's two Dijkstra searches.
 *
 * The matrix is the paper's abstraction: row i is path point i, entry (i, j) is the weight W(i, j) or
 * infinite. Its weight is derived from the points, W(i, j) = |p_i - p_j|, so only the finite entries are
 * stored: each one is a pair of half-entries (i -> j, j -> i) in a pool, and row i is the list of its
 * half-entries (an incidence list). Memory O(points + entries):
 *   VP_MAX_POINTS * I (row heads) + VP_MAX_ADJ * 4*I (two half-entries: column and next)
 * (I = sizeof(vp_idx_t); the formulas with the capacities are in vp_config.h). Every operation costs the
 * degree of the rows it touches, never the width of a row.
 */
#ifndef VP_SEARCH_H
#define VP_SEARCH_H

#include "vp_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Which Dijkstra to run. */
typedef enum {
    VP_SEARCH_IMPROVED = 0, /* the paper's improved Dijkstra: infinite entries never evaluated */
    VP_SEARCH_CLASSICAL = 1 /* the classical Dijkstra: every unlabeled entry evaluated each round */
} vp_search_kind_t;

typedef struct {
    vp_idx_t head[VP_MAX_POINTS];    /* first half-entry of row i, VP_NONE: no finite entry */
    vp_idx_t col[2 * VP_MAX_ADJ];    /* column of a half-entry; half-entries 2k and 2k+1 are (i,j), (j,i) */
    vp_idx_t next[2 * VP_MAX_ADJ];   /* next half-entry of the same row; for a free entry k, next[2k]
                                        chains the free list */
    vp_idx_t n;                      /* points in use: rows and columns [0, n) */
    vp_idx_t n_slots, free_head;     /* entries [0, n_slots) have been used; free ones are chained */
    vp_idx_t n_entries;              /* finite entries (pairs) stored */
} vp_adjmat_t;

/* Use n points (n <= VP_MAX_POINTS) with no finite entry. Cost n (row heads only). */
void vp_adj_reset(vp_adjmat_t *m, vp_idx_t n);
/* Grow to n points; the new rows and columns are empty. n >= m->n. Cost n - m->n.
 * (Shrinking: a caller may lower m->n past rows it emptied with vp_adj_isolate.) */
void vp_adj_grow(vp_adjmat_t *m, vp_idx_t n);
/* Make the symmetric entry (i, j), i != j, both < m->n, finite (setting it twice changes nothing).
 * Returns VP_OK, VP_ERR_CAPACITY (VP_MAX_ADJ entries in use: nothing changes). Cost deg(i). */
vp_err_t vp_adj_set(vp_adjmat_t *m, vp_idx_t i, vp_idx_t j) VP_CHECK_RESULT;
/* Make entry (i, j) infinite again (an infinite one stays so). Cost deg(i) + deg(j). */
void vp_adj_clear(vp_adjmat_t *m, vp_idx_t i, vp_idx_t j);
/* Clear row and column i. Cost deg(i) + the degrees of its neighbours. */
void vp_adj_isolate(vp_adjmat_t *m, vp_idx_t i);
/* Is entry (i, j) finite? Cost deg(i). */
bool vp_adj_get(const vp_adjmat_t *m, vp_idx_t i, vp_idx_t j);
/* Number of finite entries in row i. Cost deg(i). */
vp_idx_t vp_adj_degree(const vp_adjmat_t *m, vp_idx_t i);

/* State of one search, caller-owned (inside vp_planner_t). Per point v, mark[v] == gen says that dist,
 * prev and heap_pos hold this search's values; any other point is unreached (infinite, no predecessor,
 * not in the heap, unlabeled). So a search touches only the points it reaches: nothing is cleared
 * per search except, once, the marks of rows that are new since the last one (and, every 65535
 * searches, the marks in use when gen wraps). Read it through vp_search_labeled/dist/prev. */
typedef struct {
    vp_real dist[VP_MAX_POINTS];
    vp_idx_t prev[VP_MAX_POINTS];
    vp_idx_t heap[VP_MAX_POINTS];     /* improved search: binary heap of tentative points; classical:
                                         scratch (the columns of the row being expanded) */
    vp_idx_t heap_pos[VP_MAX_POINTS]; /* position in heap; VP_NONE absent; VP_SEARCH_LABELED labeled */
    uint16_t mark[VP_MAX_POINTS];
    uint16_t gen;
    vp_idx_t n;                       /* points of the matrix of the last search */
    vp_idx_t n_marked;                /* marks [0, n_marked) are valid (never above gen) */
    vp_idx_t n_heap;
    uint32_t evaluations; /* d(t) + W(t, v) evaluations of the last search (the paper's Table 1) */
    uint32_t labeled_count;
    const vp_vec2_t *pts; /* the points of the last search: ties in distance go by (x, y) */
} vp_search_t;

#define VP_SEARCH_LABELED ((vp_idx_t)(VP_NONE - 1u))

/* Make s ready for its first search (s may hold anything before). Cost O(1). */
void vp_search_init(vp_search_t *s);

/* The paper's classical Dijkstra from src to dst over points pts[0..m->n): every round labels the
 * unlabeled point t of least d (ties: the point first in (x, y) order), then evaluates d(t) + W(t, v)
 * for every unlabeled v, finite entry or not (an entry not stored reads as infinite); it stops when dst
 * is labeled or no finite d is left. Cost O(n^2). Returns VP_OK (the tree is read through
 * vp_search_dist/prev), VP_ERR_NO_PATH, VP_ERR_CAPACITY (only with VP_MAX_POINTS > 92682: m->n above
 * that, where the counter n(n-1)/2 would not fit uint32_t). s->evaluations counts the evaluations. */
vp_err_t vp_dijkstra_classical(const vp_adjmat_t *m, const vp_vec2_t *pts, vp_idx_t src, vp_idx_t dst,
                               vp_search_t *s) VP_CHECK_RESULT;

/* The improved Dijkstra: the same labeling order and result, but it evaluates d(t) + W(t, v) only for the
 * stored (finite) entries of row t, and picks the next t from a binary heap. Cost O(E' log n') over the
 * n' points it reaches and their E' entries, independent of the capacity and of m->n.
 * Returns VP_OK, VP_ERR_NO_PATH. */
vp_err_t vp_dijkstra_improved(const vp_adjmat_t *m, const vp_vec2_t *pts, vp_idx_t src, vp_idx_t dst,
                              vp_search_t *s) VP_CHECK_RESULT;

/* The one entry point: run the search of this kind (vp_dijkstra_improved or vp_dijkstra_classical). */
vp_err_t vp_search_run(vp_search_kind_t kind, const vp_adjmat_t *m, const vp_vec2_t *pts, vp_idx_t src,
                       vp_idx_t dst, vp_search_t *s) VP_CHECK_RESULT;

/* What the last search left for point v < s->n: labeled (final), its distance (infinite if unreached),
 * its predecessor on the tree (VP_NONE for src and unreached points). */
bool vp_search_labeled(const vp_search_t *s, vp_idx_t v);
vp_real vp_search_dist(const vp_search_t *s, vp_idx_t v);
vp_idx_t vp_search_prev(const vp_search_t *s, vp_idx_t v);

/* Write the path found by the last search, src first, to out[0..*count) (at most cap entries).
 * Returns VP_OK, VP_ERR_NO_PATH (dst not reached), VP_ERR_CAPACITY (longer than cap). */
vp_err_t vp_search_path(const vp_search_t *s, vp_idx_t src, vp_idx_t dst, vp_idx_t *out, vp_idx_t cap,
                        vp_idx_t *count) VP_CHECK_RESULT;

#ifdef __cplusplus
}
#endif

#endif /* VP_SEARCH_H */
