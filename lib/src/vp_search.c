/* vp_search.c: see include/voroplan/vp_search.h
 *
 * The sparse matrix: entry k (a pair of finite entries (i, j) and (j, i)) is the two half-entries 2k and
 * 2k + 1; col[h] is the column of half-entry h and col[h ^ 1] its row. Row i is the list head[i] ->
 * next[] -> ... of its half-entries. A row never holds a column twice (vp_adj_set looks first), and only
 * rows [0, n) hold entries, all with columns in [0, n): reset empties rows [0, n), grow empties the new
 * rows, set stays below n, and a row leaves the range only after vp_adj_isolate.
 *
 * Both searches compute a relaxation as vp_relax_value(d(t), W(t, v)) through the same function, so the
 * classical and the improved search see bit-identical tentative distances, label the same points in the
 * same order (least distance, then least index) and leave the same dist/prev. The order of the entries in
 * a row does not change that: a point's distance only ever goes down to the least relaxation, and the
 * heap orders by (distance, index), a total order. */
#include "voroplan/voroplan.h"

/* The index type holds every point index, VP_SEARCH_LABELED and VP_NONE are never one. */
VP_STATIC_ASSERT(VP_MAX_POINTS < VP_SEARCH_LABELED, search_points_fit_index);
/* Half-entry indices fit the index type too. */
VP_STATIC_ASSERT((unsigned long long)VP_MAX_ADJ * 2ull < (unsigned long long)VP_NONE, search_entries_fit_index);
VP_STATIC_ASSERT(VP_MAX_ADJ >= 1, search_entries_positive);
/* The classical counter reaches n(n-1)/2, which fits uint32_t up to n = 92682 points: a capacity above
 * that (host scale) has the classical search refuse larger matrices (VP_ERR_CAPACITY). */
#define VP_CLASSICAL_MAX_POINTS 92682u
VP_STATIC_ASSERT(92682ull * 92681ull / 2ull <= 0xFFFFFFFFull && 92683ull * 92682ull / 2ull > 0xFFFFFFFFull,
                 search_classical_bound_exact);

/* ---- static helpers ------------------------------------------------------------------------------ */
static vp_idx_t vp_adj_find(const vp_adjmat_t *m, vp_idx_t i, vp_idx_t j, vp_idx_t *before);
static void vp_adj_unlink(vp_adjmat_t *m, vp_idx_t row, vp_idx_t h, vp_idx_t before);
static void vp_adj_drop(vp_adjmat_t *m, vp_idx_t i, vp_idx_t h, vp_idx_t before);

static vp_real vp_weight(const vp_vec2_t *pts, vp_idx_t a, vp_idx_t b);
static vp_real vp_relax_value(vp_real dt, vp_real w);
static void vp_touch(vp_search_t *s, vp_idx_t v);
static bool vp_is_labeled(const vp_search_t *s, vp_idx_t v);
static void vp_label(vp_search_t *s, vp_idx_t v);
static void vp_search_start(vp_search_t *s, vp_idx_t n, vp_idx_t src);

static bool vp_tie_before(const vp_search_t *s, vp_idx_t a, vp_idx_t b);
static bool vp_heap_less(const vp_search_t *s, vp_idx_t a, vp_idx_t b);
static void vp_heap_place(vp_search_t *s, vp_idx_t pos, vp_idx_t v);
static void vp_heap_sift_up(vp_search_t *s, vp_idx_t pos);
static void vp_heap_sift_down(vp_search_t *s, vp_idx_t pos);
static void vp_heap_decrease(vp_search_t *s, vp_idx_t v);
static vp_idx_t vp_heap_pop(vp_search_t *s);

static vp_idx_t vp_classical_select(const vp_search_t *s, vp_idx_t n);

/* ---- rows ---------------------------------------------------------------------------------------- */
/* The half-entry of row i with column j, VP_NONE if (i, j) is infinite; *before its predecessor in the
 * row (VP_NONE: it is the head). A row holds each column at most once: at most n rounds. */
static vp_idx_t vp_adj_find(const vp_adjmat_t *m, vp_idx_t i, vp_idx_t j, vp_idx_t *before)
{
    vp_idx_t h = m->head[i];
    vp_idx_t prev = VP_NONE;
    uint32_t guard;
    for (guard = 0u; h != VP_NONE && guard < (uint32_t)m->n; ++guard) {
        if (m->col[h] == j) {
            break;
        }
        prev = h;
        h = m->next[h];
    }
    if (h != VP_NONE && m->col[h] != j) {
        h = VP_NONE; /* a row longer than n: cannot happen (see the invariant above) */
    }
    *before = prev;
    return h;
}

static void vp_adj_unlink(vp_adjmat_t *m, vp_idx_t row, vp_idx_t h, vp_idx_t before)
{
    if (before == VP_NONE) {
        m->head[row] = m->next[h];
    } else {
        m->next[before] = m->next[h];
    }
}

/* Remove the entry of half-entry h of row i (before: its predecessor there) from both rows and free it. */
static void vp_adj_drop(vp_adjmat_t *m, vp_idx_t i, vp_idx_t h, vp_idx_t before)
{
    vp_idx_t j = m->col[h];
    vp_idx_t mate;
    vp_idx_t k = (vp_idx_t)(h / 2u);
    vp_adj_unlink(m, i, h, before);
    mate = vp_adj_find(m, j, i, &before);
    VP_ASSERT(mate == (vp_idx_t)(h ^ 1u));
    if (mate != VP_NONE) {
        vp_adj_unlink(m, j, mate, before);
    }
    m->next[2u * (uint32_t)k] = m->free_head;
    m->free_head = k;
    m->n_entries--;
}

/* ---- search state -------------------------------------------------------------------------------- */
/* W(a, b) = |p_a - p_b|, only ever computed for a stored entry. */
static vp_real vp_weight(const vp_vec2_t *pts, vp_idx_t a, vp_idx_t b)
{
    vp_real dx = pts[b].x - pts[a].x;
    vp_real dy = pts[b].y - pts[a].y;
    return VP_SQRT(dx * dx + dy * dy);
}

/* d(t) + W(t, v): one function for both searches, so both round the same way. */
static vp_real vp_relax_value(vp_real dt, vp_real w)
{
    vp_real d = dt + w;
    return d;
}

/* Give v this search's initial values the first time the search reaches it. */
static void vp_touch(vp_search_t *s, vp_idx_t v)
{
    if (s->mark[v] != s->gen) {
        s->mark[v] = s->gen;
        s->dist[v] = VP_REAL_INF;
        s->prev[v] = VP_NONE;
        s->heap_pos[v] = VP_NONE;
    }
}

static bool vp_is_labeled(const vp_search_t *s, vp_idx_t v)
{
    return s->mark[v] == s->gen && s->heap_pos[v] == VP_SEARCH_LABELED;
}

/* v is touched and not in the heap. */
static void vp_label(vp_search_t *s, vp_idx_t v)
{
    s->heap_pos[v] = VP_SEARCH_LABELED;
    s->labeled_count++;
}

/* A new generation: every point unreached, src at distance 0, heap empty. The marks of rows new since
 * the last search are cleared once (they may hold anything); when gen wraps, the marks in use are. */
static void vp_search_start(vp_search_t *s, vp_idx_t n, vp_idx_t src)
{
    uint32_t v;
    s->gen++;
    if (s->gen == 0u) {
        for (v = 0u; v < s->n_marked; ++v) {
            s->mark[v] = 0u;
        }
        s->gen = 1u;
    }
    for (v = s->n_marked; v < n; ++v) {
        s->mark[v] = 0u;
    }
    if (n > s->n_marked) {
        s->n_marked = n;
    }
    s->n = n;
    s->n_heap = 0;
    s->evaluations = 0u;
    s->labeled_count = 0u;
    vp_touch(s, src);
    s->dist[src] = VP_REAL(0.0);
}

/* Of two points at the same distance, the one first in (x, y) order; of two at one place, the one whose
 * route back (prev, prev of prev, ...) first reaches a point first in (x, y) order, where the routes
 * part; the index only when the routes meet (or are the same places back to the source): then either
 * gives the same path. Not the index alone: a locally updated roadmap holds its points in other slots
 * than a fresh build, and both must take the same path when two routes have the same float length
 * (fuzz G52: equal routes round a workspace corner through two points at the corner). The points of a
 * route back are labeled (their prev final), so the order does not change while a and b wait in the
 * heap. At most n steps back. */
static bool vp_tie_before(const vp_search_t *s, vp_idx_t a, vp_idx_t b)
{
    vp_vec2_t pa = s->pts[a], pb = s->pts[b];
    vp_idx_t ra = a, rb = b;
    uint32_t guard;
    if (pa.x != pb.x) {
        return pa.x < pb.x;
    }
    if (pa.y != pb.y) {
        return pa.y < pb.y;
    }
    for (guard = 0u; guard < (uint32_t)s->n; ++guard) {
        ra = s->prev[ra];
        rb = s->prev[rb];
        if (ra == rb) {
            break; /* the routes meet (or both start here): the same path either way */
        }
        if (ra == VP_NONE || rb == VP_NONE) {
            return ra == VP_NONE; /* the source first */
        }
        pa = s->pts[ra];
        pb = s->pts[rb];
        if (pa.x != pb.x) {
            return pa.x < pb.x;
        }
        if (pa.y != pb.y) {
            return pa.y < pb.y;
        }
    }
    return a < b;
}

/* ---- indexed binary heap ------------------------------------------------------------------------- */
/* Order by distance, ties as in vp_tie_before: the classical search's choice. Only touched points of
 * finite distance enter the heap. */
static bool vp_heap_less(const vp_search_t *s, vp_idx_t a, vp_idx_t b)
{
    if (s->dist[a] != s->dist[b]) {
        return s->dist[a] < s->dist[b];
    }
    return vp_tie_before(s, a, b);
}

static void vp_heap_place(vp_search_t *s, vp_idx_t pos, vp_idx_t v)
{
    s->heap[pos] = v;
    s->heap_pos[v] = pos;
}

/* pos halves each round: at most log2(VP_MAX_POINTS) rounds. */
static void vp_heap_sift_up(vp_search_t *s, vp_idx_t pos)
{
    vp_idx_t v = s->heap[pos];
    while (pos > 0u) {
        vp_idx_t parent = (vp_idx_t)((pos - 1u) / 2u);
        vp_idx_t pv = s->heap[parent];
        if (!vp_heap_less(s, v, pv)) {
            break;
        }
        vp_heap_place(s, pos, pv);
        pos = parent;
    }
    vp_heap_place(s, pos, v);
}

/* pos at least doubles each round and stays below n_heap: at most log2(VP_MAX_POINTS) rounds. */
static void vp_heap_sift_down(vp_search_t *s, vp_idx_t pos)
{
    vp_idx_t v = s->heap[pos];
    for (;;) {
        uint32_t child = 2u * (uint32_t)pos + 1u;
        vp_idx_t cv;
        if (child >= s->n_heap) {
            break;
        }
        if (child + 1u < s->n_heap && vp_heap_less(s, s->heap[child + 1u], s->heap[child])) {
            child++;
        }
        cv = s->heap[child];
        if (!vp_heap_less(s, cv, v)) {
            break;
        }
        vp_heap_place(s, pos, cv);
        pos = (vp_idx_t)child;
    }
    vp_heap_place(s, pos, v);
}

/* v (touched) just got a lower distance: insert it or move it up. */
static void vp_heap_decrease(vp_search_t *s, vp_idx_t v)
{
    vp_idx_t pos = s->heap_pos[v];
    if (pos == VP_NONE) {
        VP_ASSERT(s->n_heap < VP_MAX_POINTS);
        pos = s->n_heap;
        s->n_heap++;
        vp_heap_place(s, pos, v);
    }
    vp_heap_sift_up(s, pos);
}

/* Remove and return the least point; the heap is not empty. */
static vp_idx_t vp_heap_pop(vp_search_t *s)
{
    vp_idx_t top = s->heap[0];
    s->heap_pos[top] = VP_NONE;
    s->n_heap--;
    if (s->n_heap > 0u) {
        vp_heap_place(s, 0u, s->heap[s->n_heap]);
        vp_heap_sift_down(s, 0u);
    }
    return top;
}

/* ---- classical selection ------------------------------------------------------------------------- */
/* The unlabeled point of least distance, ties as in vp_tie_before; VP_NONE if every one is infinite.
 * The classical search touches every point when it starts. */
static vp_idx_t vp_classical_select(const vp_search_t *s, vp_idx_t n)
{
    vp_idx_t best = VP_NONE;
    uint32_t v;
    for (v = 0u; v < n; ++v) {
        if (s->heap_pos[v] != VP_SEARCH_LABELED && s->dist[v] < VP_REAL_INF &&
            (best == VP_NONE || vp_heap_less(s, (vp_idx_t)v, best))) {
            best = (vp_idx_t)v;
        }
    }
    return best;
}

/* ---- public: adjacency matrix -------------------------------------------------------------------- */
void vp_adj_reset(vp_adjmat_t *m, vp_idx_t n)
{
    uint32_t i;
    VP_ASSERT(m != NULL);
    VP_ASSERT(n <= VP_MAX_POINTS);
    for (i = 0u; i < n; ++i) {
        m->head[i] = VP_NONE;
    }
    m->n = n;
    m->n_slots = 0;
    m->free_head = VP_NONE;
    m->n_entries = 0;
}

void vp_adj_grow(vp_adjmat_t *m, vp_idx_t n)
{
    uint32_t r;
    VP_ASSERT(m != NULL);
    VP_ASSERT(n >= m->n && n <= VP_MAX_POINTS);
    /* only the new rows' heads: no row holds a column >= m->n (see the invariant above) */
    for (r = m->n; r < n; ++r) {
        m->head[r] = VP_NONE;
    }
    m->n = n;
}

vp_err_t vp_adj_set(vp_adjmat_t *m, vp_idx_t i, vp_idx_t j)
{
    vp_idx_t before;
    vp_idx_t k;
    uint32_t h;
    VP_ASSERT(m != NULL);
    VP_ASSERT(i < m->n && j < m->n && i != j);
    if (vp_adj_find(m, i, j, &before) != VP_NONE) {
        return VP_OK;
    }
    if (m->free_head != VP_NONE) {
        k = m->free_head;
        m->free_head = m->next[2u * (uint32_t)k];
    } else if (m->n_slots < VP_MAX_ADJ) {
        k = m->n_slots++;
    } else {
        return VP_ERR_CAPACITY;
    }
    h = 2u * (uint32_t)k;
    m->col[h] = j;
    m->next[h] = m->head[i];
    m->head[i] = (vp_idx_t)h;
    m->col[h + 1u] = i;
    m->next[h + 1u] = m->head[j];
    m->head[j] = (vp_idx_t)(h + 1u);
    m->n_entries++;
    return VP_OK;
}

void vp_adj_clear(vp_adjmat_t *m, vp_idx_t i, vp_idx_t j)
{
    vp_idx_t before;
    vp_idx_t h;
    VP_ASSERT(m != NULL);
    VP_ASSERT(i < m->n && j < m->n && i != j);
    h = vp_adj_find(m, i, j, &before);
    if (h != VP_NONE) {
        vp_adj_drop(m, i, h, before);
    }
}

void vp_adj_isolate(vp_adjmat_t *m, vp_idx_t i)
{
    uint32_t guard;
    VP_ASSERT(m != NULL);
    VP_ASSERT(i < m->n);
    /* drop the head entry until the row is empty: one round per entry of row i, at most n */
    for (guard = 0u; m->head[i] != VP_NONE && guard < (uint32_t)m->n; ++guard) {
        vp_adj_drop(m, i, m->head[i], VP_NONE);
    }
    m->head[i] = VP_NONE;
}

bool vp_adj_get(const vp_adjmat_t *m, vp_idx_t i, vp_idx_t j)
{
    vp_idx_t before;
    VP_ASSERT(m != NULL);
    VP_ASSERT(i < m->n && j < m->n);
    return vp_adj_find(m, i, j, &before) != VP_NONE;
}

vp_idx_t vp_adj_degree(const vp_adjmat_t *m, vp_idx_t i)
{
    vp_idx_t h;
    uint32_t c = 0u;
    VP_ASSERT(m != NULL);
    VP_ASSERT(i < m->n);
    for (h = m->head[i]; h != VP_NONE && c < (uint32_t)m->n; h = m->next[h]) {
        c++;
    }
    return (vp_idx_t)c;
}

/* ---- public: searches ---------------------------------------------------------------------------- */
void vp_search_init(vp_search_t *s)
{
    VP_ASSERT(s != NULL);
    s->gen = 0u;
    s->n = 0;
    s->n_marked = 0;
    s->n_heap = 0;
    s->evaluations = 0u;
    s->labeled_count = 0u;
    s->pts = NULL; /* set by each search */
}

vp_err_t vp_dijkstra_classical(const vp_adjmat_t *m, const vp_vec2_t *pts, vp_idx_t src, vp_idx_t dst,
                               vp_search_t *s)
{
    uint32_t round;
    uint32_t v;
    VP_ASSERT(m != NULL && pts != NULL && s != NULL);
    VP_ASSERT(src < m->n && dst < m->n);
#if VP_MAX_POINTS > 92682
    if ((uint32_t)m->n > VP_CLASSICAL_MAX_POINTS) {
        return VP_ERR_CAPACITY;
    }
#endif
    vp_search_start(s, m->n, src);
    s->pts = pts;
    /* the classical search is O(n^2): it touches every point, and heap[] marks the columns of the row
     * being expanded (heap[v] == t: entry (t, v) is stored); t is labeled once, so the mark is new */
    for (v = 0u; v < m->n; ++v) {
        vp_touch(s, (vp_idx_t)v);
        s->heap[v] = VP_NONE;
    }
    /* every round labels one point: at most n rounds */
    for (round = 0u; round < m->n; ++round) {
        vp_real dt;
        vp_idx_t h;
        uint32_t guard;
        vp_idx_t t = vp_classical_select(s, m->n);
        if (t == VP_NONE) {
            break;
        }
        vp_label(s, t);
        if (t == dst) {
            return VP_OK;
        }
        for (h = m->head[t], guard = 0u; h != VP_NONE && guard < (uint32_t)m->n; h = m->next[h], ++guard) {
            s->heap[m->col[h]] = t;
        }
        dt = s->dist[t];
        for (v = 0u; v < m->n; ++v) {
            if (s->heap_pos[v] == VP_SEARCH_LABELED) {
                continue;
            }
            s->evaluations++;
            /* an entry not stored is W = infinity: d(t) + inf < d(v) never holds */
            if (s->heap[v] == t) {
                vp_real d = vp_relax_value(dt, vp_weight(pts, t, (vp_idx_t)v));
                if (d < s->dist[v]) {
                    s->dist[v] = d;
                    s->prev[v] = t;
                }
            }
        }
    }
    return VP_ERR_NO_PATH;
}

vp_err_t vp_dijkstra_improved(const vp_adjmat_t *m, const vp_vec2_t *pts, vp_idx_t src, vp_idx_t dst,
                              vp_search_t *s)
{
    uint32_t round;
    VP_ASSERT(m != NULL && pts != NULL && s != NULL);
    VP_ASSERT(src < m->n && dst < m->n);
    vp_search_start(s, m->n, src);
    s->pts = pts;
    vp_heap_decrease(s, src);
    /* every round labels one point: at most n rounds */
    for (round = 0u; round < m->n && s->n_heap > 0u; ++round) {
        vp_real dt;
        vp_idx_t h;
        uint32_t guard;
        vp_idx_t t = vp_heap_pop(s);
        vp_label(s, t);
        if (t == dst) {
            return VP_OK;
        }
        dt = s->dist[t];
        /* one round per stored entry of row t: at most n */
        for (h = m->head[t], guard = 0u; h != VP_NONE && guard < (uint32_t)m->n; h = m->next[h], ++guard) {
            vp_idx_t v = m->col[h];
            vp_real d;
            vp_touch(s, v);
            if (s->heap_pos[v] == VP_SEARCH_LABELED) {
                continue;
            }
            s->evaluations++;
            d = vp_relax_value(dt, vp_weight(pts, t, v));
            if (d < s->dist[v]) {
                s->dist[v] = d;
                s->prev[v] = t;
                vp_heap_decrease(s, v);
            }
        }
    }
    return VP_ERR_NO_PATH;
}

vp_err_t vp_search_run(vp_search_kind_t kind, const vp_adjmat_t *m, const vp_vec2_t *pts, vp_idx_t src,
                       vp_idx_t dst, vp_search_t *s)
{
    if (kind == VP_SEARCH_CLASSICAL) {
        return vp_dijkstra_classical(m, pts, src, dst, s);
    }
    VP_ASSERT(kind == VP_SEARCH_IMPROVED);
    return vp_dijkstra_improved(m, pts, src, dst, s);
}

bool vp_search_labeled(const vp_search_t *s, vp_idx_t v)
{
    VP_ASSERT(s != NULL && v < s->n);
    return vp_is_labeled(s, v);
}

vp_real vp_search_dist(const vp_search_t *s, vp_idx_t v)
{
    VP_ASSERT(s != NULL && v < s->n);
    return s->mark[v] == s->gen ? s->dist[v] : VP_REAL_INF;
}

vp_idx_t vp_search_prev(const vp_search_t *s, vp_idx_t v)
{
    VP_ASSERT(s != NULL && v < s->n);
    return s->mark[v] == s->gen ? s->prev[v] : VP_NONE;
}

vp_err_t vp_search_path(const vp_search_t *s, vp_idx_t src, vp_idx_t dst, vp_idx_t *out, vp_idx_t cap,
                        vp_idx_t *count)
{
    uint32_t len = 1u;
    uint32_t k;
    vp_idx_t v = dst;
    VP_ASSERT(s != NULL && count != NULL);
    VP_ASSERT(out != NULL || cap == 0u);
    VP_ASSERT(src < VP_MAX_POINTS && dst < VP_MAX_POINTS);
    *count = 0;
    if (dst >= s->n || !vp_is_labeled(s, dst)) {
        return VP_ERR_NO_PATH;
    }
    /* walk back to src over labeled points (their prev is this search's): at most VP_MAX_POINTS */
    while (v != src) {
        v = s->prev[v];
        if (v == VP_NONE || len >= VP_MAX_POINTS) {
            return VP_ERR_NO_PATH; /* src is not on dst's tree branch */
        }
        len++;
    }
    if (len > cap) {
        return VP_ERR_CAPACITY;
    }
    v = dst;
    for (k = len; k > 0u; --k) {
        out[k - 1u] = v;
        v = s->prev[v];
    }
    *count = (vp_idx_t)len;
    return VP_OK;
}
