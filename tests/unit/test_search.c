/* test_search.c — the sparse adjacency matrix and the two Dijkstra searches (lib/src/vp_search.c).
 *
 * The matrix (incidence lists over a pool of VP_MAX_ADJ entries) is checked against a byte-per-entry
 * model; the searches against Bellman-Ford in double over
 * the test's own edge list, on random graphs up to VP_MAX_POINTS points. The classical and the improved
 * search must agree bit for bit (dist, prev, labeled set, path) and their counters must follow exactly
 * from the labeled set: classical = sum of (n - k) over the expanded rounds, improved = edges touching an
 * expanded point. */
#include <voroplan/voroplan.h>
#include "vp_test_support.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define N_MAX ((int)VP_MAX_POINTS)
#define MAX_EDGES ((size_t)VP_MAX_POINTS * (VP_MAX_POINTS - 1) / 2)

typedef struct {
    vp_idx_t a, b;
} edge_t;

static vp_adjmat_t g_m;
static vp_vec2_t g_pts[VP_MAX_POINTS];
static vp_search_t g_sc; /* classical */
static vp_search_t g_si; /* improved */
static unsigned char g_model[VP_MAX_POINTS][VP_MAX_POINTS];
static edge_t g_edges[MAX_EDGES];
static size_t g_n_edges;
static double g_ref[VP_MAX_POINTS];
static vp_idx_t g_path_c[VP_MAX_POINTS];
static vp_idx_t g_path_i[VP_MAX_POINTS];
static vp_idx_t g_perm[VP_MAX_POINTS];
static unsigned char g_seen[VP_MAX_POINTS];

/* ---- helpers ------------------------------------------------------------------------------------- */

static void reseed(uint64_t salt)
{
    vp_test_reseed(vp_test_seed() ^ (salt * 0x9E3779B97F4A7C15ull));
}

static int rand_int(int lo, int hi)
{
    return (int)vp_test_randint(lo, hi);
}

static double pdist(int a, int b)
{
    double dx = (double)g_pts[b].x - (double)g_pts[a].x;
    double dy = (double)g_pts[b].y - (double)g_pts[a].y;
    return sqrt(dx * dx + dy * dy);
}

static int close_to(double got, double want)
{
    return fabs(got - want) <= VP_TEST_REL_TOL * (1.0 + fabs(want));
}

static int labeled(const vp_search_t *s, int v)
{
    return (int)vp_search_labeled(s, (vp_idx_t)v);
}

/* Edges a random graph may have: the matrix holds VP_MAX_ADJ entries. */
static size_t edge_room(void)
{
    return (size_t)VP_MAX_ADJ < MAX_EDGES ? (size_t)VP_MAX_ADJ : MAX_EDGES;
}

/* An edge probability of at most p that keeps the expected edges of n points well inside the room. */
static double fit_probability(double p, int n)
{
    double pairs = 0.5 * (double)n * (double)(n - 1);
    double lim = pairs > 0.0 ? 0.8 * (double)edge_room() / pairs : 1.0;
    return p < lim ? p : lim;
}

/* Start a graph of n points and no edges, in the matrix and in the model. */
static void graph_begin(int n)
{
    vp_adj_reset(&g_m, (vp_idx_t)n);
    for (int i = 0; i < n; i++) {
        memset(g_model[i], 0, (size_t)n);
    }
    g_n_edges = 0;
}

static void graph_add(int a, int b)
{
    if (a == b || g_model[a][b] || g_n_edges >= edge_room()) {
        return;
    }
    g_model[a][b] = g_model[b][a] = 1;
    g_edges[g_n_edges].a = (vp_idx_t)a;
    g_edges[g_n_edges].b = (vp_idx_t)b;
    g_n_edges++;
    assert_int_equal(vp_adj_set(&g_m, (vp_idx_t)a, (vp_idx_t)b), VP_OK);
}

static void random_points(int n, double size)
{
    for (int i = 0; i < n; i++) {
        g_pts[i].x = (vp_real)vp_test_uniform(0.0, size);
        g_pts[i].y = (vp_real)vp_test_uniform(0.0, size);
    }
}

static void random_perm(int n)
{
    for (int i = 0; i < n; i++) {
        g_perm[i] = (vp_idx_t)i;
    }
    for (int i = n - 1; i > 0; i--) {
        int j = rand_int(0, i);
        vp_idx_t t = g_perm[i];
        g_perm[i] = g_perm[j];
        g_perm[j] = t;
    }
}

/* Single-source distances by Bellman-Ford over g_edges, in double. */
static void reference(int n, int src)
{
    for (int v = 0; v < n; v++) {
        g_ref[v] = INFINITY;
    }
    g_ref[src] = 0.0;
    for (int round = 0; round < n; round++) {
        int changed = 0;
        for (size_t e = 0; e < g_n_edges; e++) {
            int a = g_edges[e].a, b = g_edges[e].b;
            double w = pdist(a, b);
            if (g_ref[a] + w < g_ref[b]) {
                g_ref[b] = g_ref[a] + w;
                changed = 1;
            }
            if (g_ref[b] + w < g_ref[a]) {
                g_ref[a] = g_ref[b] + w;
                changed = 1;
            }
        }
        if (!changed) {
            break;
        }
    }
}

typedef struct {
    vp_err_t err;
    uint32_t classical, improved, labeled;
    vp_idx_t path_n;
} run_t;

/* Run both searches on g_m / g_pts from src to dst and check everything against the reference (which
 * must be computed for src). */
static run_t check_search(int src, int dst)
{
    int n = g_m.n;
    run_t r;
    memset(&r, 0, sizeof r);
    vp_err_t ec = vp_dijkstra_classical(&g_m, g_pts, (vp_idx_t)src, (vp_idx_t)dst, &g_sc);
    vp_err_t ei = vp_dijkstra_improved(&g_m, g_pts, (vp_idx_t)src, (vp_idx_t)dst, &g_si);
    assert_int_equal(ec, ei);
    r.err = ec;

    /* the same labeling, bit for bit */
    for (int v = 0; v < n; v++) {
        vp_real dc = vp_search_dist(&g_sc, (vp_idx_t)v), di = vp_search_dist(&g_si, (vp_idx_t)v);
        assert_memory_equal(&dc, &di, sizeof(vp_real));
        assert_int_equal(vp_search_prev(&g_sc, (vp_idx_t)v), vp_search_prev(&g_si, (vp_idx_t)v));
        assert_int_equal(labeled(&g_sc, v), labeled(&g_si, v));
    }
    assert_int_equal(g_sc.labeled_count, g_si.labeled_count);
    assert_true(g_si.evaluations <= g_sc.evaluations);
    r.classical = g_sc.evaluations;
    r.improved = g_si.evaluations;
    r.labeled = g_sc.labeled_count;

    /* the labeled set and the counters follow from each other */
    uint32_t nl = 0;
    for (int v = 0; v < n; v++) {
        nl += (uint32_t)labeled(&g_sc, v);
    }
    assert_int_equal(nl, g_sc.labeled_count);
    assert_true(labeled(&g_sc, src));
    uint32_t rounds = ec == VP_OK ? nl - 1u : nl; /* rounds that evaluated */
    uint32_t want_c = 0;
    for (uint32_t k = 1; k <= rounds; k++) {
        want_c += (uint32_t)n - k;
    }
    assert_int_equal(g_sc.evaluations, want_c);
    uint32_t want_i = 0;
    for (size_t e = 0; e < g_n_edges; e++) {
        int a = g_edges[e].a, b = g_edges[e].b;
        int xa = labeled(&g_sc, a) && !(ec == VP_OK && a == dst);
        int xb = labeled(&g_sc, b) && !(ec == VP_OK && b == dst);
        want_i += (uint32_t)(xa || xb);
    }
    assert_int_equal(g_si.evaluations, want_i);

    vp_idx_t cnt_c = 99, cnt_i = 99;
    vp_err_t pc = vp_search_path(&g_sc, (vp_idx_t)src, (vp_idx_t)dst, g_path_c, VP_MAX_POINTS, &cnt_c);
    vp_err_t pi = vp_search_path(&g_si, (vp_idx_t)src, (vp_idx_t)dst, g_path_i, VP_MAX_POINTS, &cnt_i);
    assert_int_equal(pc, pi);
    assert_int_equal(cnt_c, cnt_i);

    if (isinf(g_ref[dst])) {
        assert_int_equal(ec, VP_ERR_NO_PATH);
        assert_int_equal(pc, VP_ERR_NO_PATH);
        assert_int_equal(cnt_c, 0);
        /* the whole component of src, nothing else */
        for (int v = 0; v < n; v++) {
            assert_int_equal(labeled(&g_sc, v), !isinf(g_ref[v]));
        }
        return r;
    }

    assert_int_equal(ec, VP_OK);
    assert_int_equal(pc, VP_OK);
    vp_real d_dst = vp_search_dist(&g_sc, (vp_idx_t)dst);
    assert_true(close_to((double)d_dst, g_ref[dst]));
    /* Dijkstra's invariant: labeled points are final and no nearer than dst's label */
    for (int v = 0; v < n; v++) {
        vp_real dv = vp_search_dist(&g_sc, (vp_idx_t)v);
        if (labeled(&g_sc, v)) {
            assert_true(dv <= d_dst);
            assert_true(close_to((double)dv, g_ref[v]));
        } else {
            assert_true(!(dv < d_dst));
        }
    }
    /* the path: src..dst, simple, along set entries, as long as the shortest distance */
    assert_memory_equal(g_path_c, g_path_i, (size_t)cnt_c * sizeof(vp_idx_t));
    assert_true(cnt_c >= 1 && cnt_c <= n);
    assert_int_equal(g_path_c[0], src);
    assert_int_equal(g_path_c[cnt_c - 1], dst);
    memset(g_seen, 0, (size_t)n);
    double len = 0.0;
    for (int k = 0; k < cnt_c; k++) {
        int v = g_path_c[k];
        assert_true(v < n);
        assert_false(g_seen[v]);
        g_seen[v] = 1;
        if (k > 0) {
            int u = g_path_c[k - 1];
            assert_true(g_model[u][v]);
            len += pdist(u, v);
        }
    }
    assert_true(close_to(len, g_ref[dst]));
    r.path_n = cnt_c;
    return r;
}

/* ---- random graphs ------------------------------------------------------------------------------- */

enum { G_SPARSE, G_DENSE, G_TREE_PLUS, G_GEOMETRIC, G_LATTICE, G_KINDS };

/* Build a random graph of kind k with about n points (a lattice rounds n down); returns n. */
static int random_graph(int kind, int n)
{
    switch (kind) {
    case G_SPARSE: { /* few random edges: usually several components */
        random_points(n, 100.0);
        graph_begin(n);
        int e = rand_int(0, 2 * n < (int)edge_room() ? 2 * n : (int)edge_room());
        for (int k = 0; k < e; k++) {
            graph_add(rand_int(0, n - 1), rand_int(0, n - 1));
        }
        break;
    }
    case G_DENSE: {
        random_points(n, 100.0);
        /* a few coincident points: zero-length edges and exact ties */
        for (int k = 0; k < n / 8; k++) {
            g_pts[rand_int(0, n - 1)] = g_pts[rand_int(0, n - 1)];
        }
        graph_begin(n);
        double p = fit_probability(vp_test_uniform(0.05, 0.9), n);
        for (int a = 0; a < n; a++) {
            for (int b = a + 1; b < n; b++) {
                if (vp_test_uniform(0.0, 1.0) < p) {
                    graph_add(a, b);
                }
            }
        }
        break;
    }
    case G_TREE_PLUS: { /* connected: a random tree in a random order, then extra edges */
        random_points(n, 100.0);
        graph_begin(n);
        random_perm(n);
        for (int k = 1; k < n; k++) {
            graph_add(g_perm[k], g_perm[rand_int(0, k - 1)]);
        }
        int e = rand_int(0, n);
        for (int k = 0; k < e; k++) {
            graph_add(rand_int(0, n - 1), rand_int(0, n - 1));
        }
        break;
    }
    case G_GEOMETRIC: { /* a roadmap-like graph: points joined within a radius */
        random_points(n, 100.0);
        graph_begin(n);
        double r = vp_test_uniform(0.8, 2.5) * 100.0 / sqrt((double)n);
        /* about pi r^2 / 100^2 of the pairs are joined: keep them inside the room */
        double rmax = 100.0 * sqrt(fit_probability(1.0, n) / 3.3);
        if (r > rmax) {
            r = rmax;
        }
        for (int a = 0; a < n; a++) {
            for (int b = a + 1; b < n; b++) {
                if (pdist(a, b) < r) {
                    graph_add(a, b);
                }
            }
        }
        break;
    }
    default: { /* integer lattice, shuffled indices, random holes: many exactly equal path lengths */
        int side = (int)sqrt((double)n);
        if (side < 1) {
            side = 1;
        }
        n = side * side;
        random_perm(n);
        for (int k = 0; k < n; k++) {
            g_pts[g_perm[k]].x = (vp_real)(k % side);
            g_pts[g_perm[k]].y = (vp_real)(k / side);
        }
        graph_begin(n);
        double keep = vp_test_uniform(0.6, 1.0);
        if (2.0 * n * keep > 0.9 * (double)edge_room()) {
            keep = 0.9 * (double)edge_room() / (2.0 * n);
        }
        for (int k = 0; k < n; k++) {
            if (k % side + 1 < side && vp_test_uniform(0.0, 1.0) < keep) {
                graph_add(g_perm[k], g_perm[k + 1]);
            }
            if (k + side < n && vp_test_uniform(0.0, 1.0) < keep) {
                graph_add(g_perm[k], g_perm[k + side]);
            }
        }
        break;
    }
    }
    return n;
}

/* n for the i-th random graph (kinds cycle with i): mostly small, every kind sometimes at and near
 * VP_MAX_POINTS. */
static int random_size(int i)
{
    int block = i / G_KINDS;
    if (block % 10 == 3) {
        return N_MAX;
    }
    if (block % 10 == 7) {
        return rand_int(N_MAX - 70, N_MAX);
    }
    if (block % 3 == 1) {
        return rand_int(60, 300);
    }
    return rand_int(1, 70);
}

static void test_random_graphs_vs_bellman_ford(void **state)
{
    (void)state;
    reseed(1);
    int iters = vp_test_iters(250);
    int ok = 0, no_path = 0;
    for (int i = 0; i < iters; i++) {
        int kind = i % G_KINDS;
        int n = random_graph(kind, random_size(i));
        int pairs = n > 300 ? 2 : 6;
        for (int p = 0; p < pairs; p++) {
            int src = rand_int(0, n - 1);
            int dst = rand_int(0, n - 1);
            reference(n, src);
            run_t r = check_search(src, dst);
            if (r.err == VP_OK) {
                ok++;
            } else {
                no_path++;
            }
        }
    }
    print_message("# %d reachable and %d unreachable searches checked\n", ok, no_path);
    /* the generator must produce both kinds, or the test proves less than it says */
    assert_true(ok > iters);
    assert_true(no_path > iters / 10);
}

/* ---- counters ------------------------------------------------------------------------------------ */

/* With dst labeled last on a connected map: classical n(n-1)/2, improved = edges. dst is the point
 * farthest from src by a clear margin, so every build labels it last. */
static void test_counters_full_exploration(void **state)
{
    (void)state;
    reseed(2);
    int iters = vp_test_iters(120);
    int checked = 0;
    /* maps that are not connected, or have no clear farthest point, are skipped: draw up to 4x as many
     * as needed (a fixed count was flaky at the target's small iteration counts) */
    for (int i = 0; i < 4 * iters && checked <= iters / 2; i++) {
        int kind = (i % 3 == 0) ? G_GEOMETRIC : G_TREE_PLUS;
        int n = random_graph(kind, (i % 20 == 5) ? N_MAX : rand_int(2, 200));
        int src = rand_int(0, n - 1);
        reference(n, src);
        int far = -1, connected = 1;
        double best = -1.0, second = -1.0;
        for (int v = 0; v < n; v++) {
            if (isinf(g_ref[v])) {
                connected = 0;
                break;
            }
            if (g_ref[v] > best) {
                second = best;
                best = g_ref[v];
                far = v;
            } else if (g_ref[v] > second) {
                second = g_ref[v];
            }
        }
        if (!connected || best - second < 1e-3 * (1.0 + best)) {
            continue;
        }
        run_t r = check_search(src, far);
        assert_int_equal(r.err, VP_OK);
        assert_int_equal(r.labeled, n);
        assert_int_equal(r.classical, (uint32_t)n * (uint32_t)(n - 1) / 2u);
        assert_int_equal(r.improved, g_n_edges);
        checked++;
    }
    assert_true(checked > iters / 2);
}

/* On a complete graph the improved search has nothing to skip. */
static void test_counters_complete_graph(void **state)
{
    (void)state;
    reseed(3);
    int sizes[] = {2, 3, 31, 32, 33, 100};
    /* the largest complete graph the matrix holds, if smaller than 100 points */
    int n_full = 2;
    while ((size_t)(n_full + 1) * (size_t)n_full / 2u <= edge_room() && n_full < N_MAX) {
        n_full++;
    }
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        int n = sizes[k] < n_full ? sizes[k] : n_full;
        /* points on a line: the last one is farthest from the first */
        for (int v = 0; v < n; v++) {
            g_pts[v].x = (vp_real)v;
            g_pts[v].y = (vp_real)((v * 7) % 3);
        }
        graph_begin(n);
        for (int a = 0; a < n; a++) {
            for (int b = a + 1; b < n; b++) {
                graph_add(a, b);
            }
        }
        reference(n, 0);
        assert_int_equal(g_n_edges, (size_t)(n * (n - 1) / 2));
        run_t r = check_search(0, n - 1);
        uint32_t full = (uint32_t)(n * (n - 1) / 2);
        assert_int_equal(r.classical, full);
        assert_int_equal(r.improved, full);
    }
}

static int segments_cross(int a, int b, int c, int d)
{
    double o1 = ((double)g_pts[b].x - g_pts[a].x) * ((double)g_pts[c].y - g_pts[a].y) -
                ((double)g_pts[b].y - g_pts[a].y) * ((double)g_pts[c].x - g_pts[a].x);
    double o2 = ((double)g_pts[b].x - g_pts[a].x) * ((double)g_pts[d].y - g_pts[a].y) -
                ((double)g_pts[b].y - g_pts[a].y) * ((double)g_pts[d].x - g_pts[a].x);
    double o3 = ((double)g_pts[d].x - g_pts[c].x) * ((double)g_pts[a].y - g_pts[c].y) -
                ((double)g_pts[d].y - g_pts[c].y) * ((double)g_pts[a].x - g_pts[c].x);
    double o4 = ((double)g_pts[d].x - g_pts[c].x) * ((double)g_pts[b].y - g_pts[c].y) -
                ((double)g_pts[d].y - g_pts[c].y) * ((double)g_pts[b].x - g_pts[c].x);
    return o1 * o2 < 0.0 && o3 * o4 < 0.0;
}

/* The paper's Table 1 setting: a planar roadmap of start, goal and Voronoi vertices, the goal labeled
 * last. The classical search evaluates n(n-1)/2 entries (55 for 11 points, 66 for 12); the improved one
 * only the roadmap's edges. */
static run_t table1_map(const double (*pts)[2], int n, const int (*edges)[2], int n_edges)
{
    for (int v = 0; v < n; v++) {
        g_pts[v].x = (vp_real)pts[v][0];
        g_pts[v].y = (vp_real)pts[v][1];
    }
    graph_begin(n);
    for (int e = 0; e < n_edges; e++) {
        graph_add(edges[e][0], edges[e][1]);
    }
    assert_int_equal(g_n_edges, n_edges);
    for (int e = 0; e < n_edges; e++) { /* planar: no two edges cross */
        for (int f = e + 1; f < n_edges; f++) {
            int a = edges[e][0], b = edges[e][1], c = edges[f][0], d = edges[f][1];
            if (a != c && a != d && b != c && b != d) {
                assert_false(segments_cross(a, b, c, d));
            }
        }
    }
    reference(n, 0);
    return check_search(0, n - 1);
}

static void test_table1_paper_maps(void **state)
{
    (void)state;
    /* start 0, goal last, Voronoi vertices between */
    static const double p11[11][2] = {{0, 5}, {2, 8}, {2, 2}, {5, 9},  {5, 5}, {5, 1},
                                      {8, 8}, {8, 2}, {11, 9}, {11, 4}, {14, 5}};
    static const int e11[][2] = {{0, 1}, {0, 2}, {1, 3}, {1, 4}, {2, 4}, {2, 5}, {3, 6}, {4, 6},
                                 {4, 7}, {5, 7}, {6, 8}, {7, 9}, {8, 9}, {8, 10}, {9, 10}};
    static const double p12[12][2] = {{0, 5}, {2, 8}, {2, 2},  {5, 9},  {5, 5},    {5, 1},
                                      {8, 8}, {8, 2}, {11, 9}, {11, 4}, {11, 0.5}, {14, 5}};
    static const int e12[][2] = {{0, 1}, {0, 2}, {1, 3}, {1, 4}, {2, 4},  {2, 5},  {3, 6},
                                 {4, 6}, {4, 7}, {5, 7}, {6, 8}, {7, 9},  {8, 9},  {8, 11},
                                 {9, 11}, {5, 10}, {9, 10}, {10, 11}, {7, 10}};
    int n_e11 = (int)(sizeof e11 / sizeof e11[0]);
    int n_e12 = (int)(sizeof e12 / sizeof e12[0]);

    run_t r11 = table1_map(p11, 11, e11, n_e11);
    print_message("# table 1, 11 points, %d edges: classical %u, improved %u, path %u points\n", n_e11,
                  (unsigned)r11.classical, (unsigned)r11.improved, (unsigned)r11.path_n);
    assert_int_equal(r11.err, VP_OK);
    assert_int_equal(r11.classical, 55);
    assert_int_equal(r11.improved, n_e11);
    assert_int_equal(r11.labeled, 11);

    run_t r12 = table1_map(p12, 12, e12, n_e12);
    print_message("# table 1, 12 points, %d edges: classical %u, improved %u, path %u points\n", n_e12,
                  (unsigned)r12.classical, (unsigned)r12.improved, (unsigned)r12.path_n);
    assert_int_equal(r12.err, VP_OK);
    assert_int_equal(r12.classical, 66);
    assert_int_equal(r12.improved, n_e12);
    assert_int_equal(r12.labeled, 12);
}

/* ---- special cases ------------------------------------------------------------------------------- */

static void test_unreachable(void **state)
{
    (void)state;
    /* two components {0,1,2} and {3,4}, 5 isolated */
    static const double p[6][2] = {{0, 0}, {1, 0}, {2, 0}, {0, 5}, {1, 5}, {3, 3}};
    for (int v = 0; v < 6; v++) {
        g_pts[v].x = (vp_real)p[v][0];
        g_pts[v].y = (vp_real)p[v][1];
    }
    graph_begin(6);
    graph_add(0, 1);
    graph_add(1, 2);
    graph_add(3, 4);
    static const int cases[][2] = {{0, 3}, {0, 4}, {0, 5}, {4, 2}, {5, 0}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        reference(6, cases[k][0]);
        run_t r = check_search(cases[k][0], cases[k][1]);
        assert_int_equal(r.err, VP_ERR_NO_PATH);
    }
    /* the counters of the 0 -> 3 search: component {0,1,2} expanded fully */
    reference(6, 0);
    run_t r = check_search(0, 3);
    assert_int_equal(r.classical, 5 + 4 + 3);
    assert_int_equal(r.improved, 2);
    assert_int_equal(r.labeled, 3);

    /* two points, no edge */
    graph_begin(2);
    reference(2, 0);
    r = check_search(0, 1);
    assert_int_equal(r.err, VP_ERR_NO_PATH);
    assert_int_equal(r.classical, 1);
    assert_int_equal(r.improved, 0);

    /* full capacity, the last point isolated */
    reseed(6);
    random_graph(G_GEOMETRIC, N_MAX);
    vp_adj_isolate(&g_m, (vp_idx_t)(N_MAX - 1));
    for (int v = 0; v < N_MAX - 1; v++) {
        if (g_model[N_MAX - 1][v]) {
            g_model[N_MAX - 1][v] = g_model[v][N_MAX - 1] = 0;
        }
    }
    size_t kept = 0;
    for (size_t e = 0; e < g_n_edges; e++) {
        if (g_edges[e].a != N_MAX - 1 && g_edges[e].b != N_MAX - 1) {
            g_edges[kept++] = g_edges[e];
        }
    }
    g_n_edges = kept;
    reference(N_MAX, 0);
    r = check_search(0, N_MAX - 1);
    assert_int_equal(r.err, VP_ERR_NO_PATH);
    vp_idx_t cnt = 7;
    assert_int_equal(vp_search_path(&g_si, 0, (vp_idx_t)(N_MAX - 1), g_path_i, VP_MAX_POINTS, &cnt),
                     VP_ERR_NO_PATH);
    assert_int_equal(cnt, 0);
}

static void test_src_equals_dst(void **state)
{
    (void)state;
    /* stale state must not matter: arrays full of garbage, only vp_search_init called */
    memset(&g_sc, 0xA5, sizeof g_sc);
    memset(&g_si, 0x5A, sizeof g_si);
    vp_search_init(&g_sc);
    vp_search_init(&g_si);
    static const double p[5][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}};
    for (int v = 0; v < 5; v++) {
        g_pts[v].x = (vp_real)p[v][0];
        g_pts[v].y = (vp_real)p[v][1];
    }
    graph_begin(5);
    graph_add(0, 1);
    graph_add(1, 2);
    graph_add(2, 3);
    graph_add(2, 4);
    reference(5, 2);
    run_t r = check_search(2, 2);
    assert_int_equal(r.err, VP_OK);
    assert_int_equal(r.classical, 0);
    assert_int_equal(r.improved, 0);
    assert_int_equal(r.labeled, 1);
    assert_int_equal(r.path_n, 1);
    assert_int_equal(g_path_c[0], 2);
    assert_true(vp_search_dist(&g_sc, 2) == VP_REAL(0.0));

    vp_idx_t cnt = 9;
    assert_int_equal(vp_search_path(&g_sc, 2, 2, g_path_c, 0, &cnt), VP_ERR_CAPACITY);
    assert_int_equal(cnt, 0);
    assert_int_equal(vp_search_path(&g_sc, 2, 2, g_path_c, 1, &cnt), VP_OK);
    assert_int_equal(cnt, 1);

    /* capacity 1: one point, no edges */
    g_pts[0].x = g_pts[0].y = VP_REAL(3.0);
    graph_begin(1);
    reference(1, 0);
    r = check_search(0, 0);
    assert_int_equal(r.err, VP_OK);
    assert_int_equal(r.classical, 0);
    assert_int_equal(r.path_n, 1);
}

/* Two shortest paths of equal length: both searches take the one through the point first in (x, y)
 * order (labeled first; the later equal relaxation is not strictly shorter), whatever the points'
 * indices: a locally updated roadmap numbers its points unlike a fresh build, and both must plan the
 * same path (regress_search_tie_by_index). */
static void test_ties_square(void **state)
{
    (void)state;
    static const double sq[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (int v = 0; v < 4; v++) {
        g_pts[v].x = (vp_real)sq[v][0];
        g_pts[v].y = (vp_real)sq[v][1];
    }
    graph_begin(4);
    graph_add(0, 1);
    graph_add(0, 2);
    graph_add(1, 3);
    graph_add(2, 3);

    /* 1 = (1, 0), 2 = (0, 1): through (0, 1), index 2, both ways */
    reference(4, 0);
    run_t r = check_search(0, 3);
    assert_int_equal(r.err, VP_OK);
    assert_int_equal(r.path_n, 3);
    assert_int_equal(g_path_c[1], 2);

    reference(4, 3);
    r = check_search(3, 0);
    assert_int_equal(r.path_n, 3);
    assert_int_equal(g_path_c[1], 2);

    /* the same square with 1 and 2 swapped: (0, 1) is index 1 now, and still the way */
    g_pts[1].x = VP_REAL(0.0);
    g_pts[1].y = VP_REAL(1.0);
    g_pts[2].x = VP_REAL(1.0);
    g_pts[2].y = VP_REAL(0.0);
    reference(4, 0);
    r = check_search(0, 3);
    assert_int_equal(r.path_n, 3);
    assert_int_equal(g_path_c[1], 1);

    /* a ring of 8 unit squares (a 3x3 lattice, centre removed) has ties everywhere; indices chosen so
     * the heap's insertion order differs from index order */
    static const int order[9] = {8, 3, 5, 0, 7, 2, 6, 1, 4};
    for (int k = 0; k < 9; k++) {
        g_pts[order[k]].x = (vp_real)(k % 3);
        g_pts[order[k]].y = (vp_real)(k / 3);
    }
    graph_begin(9);
    for (int k = 0; k < 9; k++) {
        if (k == 4) {
            continue;
        }
        if (k % 3 < 2 && k + 1 != 4) {
            graph_add(order[k], order[k + 1]);
        }
        if (k + 3 < 9 && k + 3 != 4) {
            graph_add(order[k], order[k + 3]);
        }
    }
    for (int src = 0; src < 9; src++) {
        reference(9, src);
        for (int dst = 0; dst < 9; dst++) {
            (void)check_search(src, dst);
        }
    }
}

/* regress_search_tie_by_index: one square numbered two ways (as a locally updated roadmap and a fresh
 * build may number the same points) has two shortest paths of the same float length; both numberings
 * must take the same one, point for point. With ties to the lower index they took different ones. */
static void regress_search_tie_by_index(void **state)
{
    static const double sq[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    static const int numbering[2][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}};
    vp_vec2_t way[2][3];
    (void)state;
    for (int nb = 0; nb < 2; nb++) {
        for (int v = 0; v < 4; v++) {
            g_pts[numbering[nb][v]].x = (vp_real)sq[v][0];
            g_pts[numbering[nb][v]].y = (vp_real)sq[v][1];
        }
        graph_begin(4);
        graph_add(numbering[nb][0], numbering[nb][1]);
        graph_add(numbering[nb][0], numbering[nb][2]);
        graph_add(numbering[nb][1], numbering[nb][3]);
        graph_add(numbering[nb][2], numbering[nb][3]);
        reference(4, numbering[nb][0]);
        run_t r = check_search(numbering[nb][0], numbering[nb][3]);
        assert_int_equal(r.err, VP_OK);
        assert_int_equal(r.path_n, 3);
        for (int k = 0; k < 3; k++) {
            way[nb][k] = g_pts[g_path_c[k]];
            assert_int_equal(g_path_i[k], g_path_c[k]);
        }
    }
    assert_memory_equal(way[0], way[1], sizeof(way[0]));
}

/* ---- vp_search_path ------------------------------------------------------------------------------ */

/* A point with a tentative distance but not labeled when the search stopped has no (final) path. */
static void test_path_tentative_point(void **state)
{
    (void)state;
    static const double p[3][2] = {{0, 0}, {1, 0}, {0, 5}};
    for (int v = 0; v < 3; v++) {
        g_pts[v].x = (vp_real)p[v][0];
        g_pts[v].y = (vp_real)p[v][1];
    }
    graph_begin(3);
    graph_add(0, 1);
    graph_add(0, 2);
    reference(3, 0);
    run_t r = check_search(0, 1);
    assert_int_equal(r.err, VP_OK);
    assert_int_equal(r.labeled, 2);
    assert_true(vp_search_dist(&g_sc, 2) == VP_REAL(5.0)); /* relaxed from 0, never labeled */
    vp_idx_t cnt = 4;
    assert_int_equal(vp_search_path(&g_sc, 0, 2, g_path_c, VP_MAX_POINTS, &cnt), VP_ERR_NO_PATH);
    assert_int_equal(vp_search_path(&g_si, 0, 2, g_path_i, VP_MAX_POINTS, &cnt), VP_ERR_NO_PATH);
    assert_int_equal(cnt, 0);
    /* a point labeled before dst has its final path */
    assert_int_equal(vp_search_path(&g_si, 0, 0, g_path_i, VP_MAX_POINTS, &cnt), VP_OK);
    assert_int_equal(cnt, 1);
}

/* A chain through every point, in a random index order: the longest path a map can have. */
static void test_path_capacity(void **state)
{
    (void)state;
    reseed(4);
    random_perm(N_MAX);
    for (int k = 0; k < N_MAX; k++) {
        g_pts[g_perm[k]].x = (vp_real)k;
        g_pts[g_perm[k]].y = (vp_real)(k % 2);
    }
    graph_begin(N_MAX);
    for (int k = 0; k + 1 < N_MAX; k++) {
        graph_add(g_perm[k], g_perm[k + 1]);
    }
    int src = g_perm[0], dst = g_perm[N_MAX - 1];
    reference(N_MAX, src);
    run_t r = check_search(src, dst);
    assert_int_equal(r.err, VP_OK);
    assert_int_equal(r.path_n, N_MAX);
    assert_int_equal(r.classical, (uint32_t)N_MAX * (uint32_t)(N_MAX - 1) / 2u);
    assert_int_equal(r.improved, N_MAX - 1);
    for (int k = 0; k < N_MAX; k++) {
        assert_int_equal(g_path_c[k], g_perm[k]);
    }

    /* one short: VP_ERR_CAPACITY, nothing written */
    for (int k = 0; k < N_MAX; k++) {
        g_path_i[k] = 0xBEEF;
    }
    vp_idx_t cnt = 5;
    assert_int_equal(vp_search_path(&g_si, (vp_idx_t)src, (vp_idx_t)dst, g_path_i, (vp_idx_t)(N_MAX - 1), &cnt),
                     VP_ERR_CAPACITY);
    assert_int_equal(cnt, 0);
    for (int k = 0; k < N_MAX; k++) {
        assert_int_equal(g_path_i[k], 0xBEEF);
    }
    /* a 3-point path into 2 and 3 entries */
    int mid = g_perm[2];
    assert_int_equal(vp_search_path(&g_si, (vp_idx_t)src, (vp_idx_t)mid, g_path_i, 2, &cnt), VP_ERR_CAPACITY);
    assert_int_equal(vp_search_path(&g_si, (vp_idx_t)src, (vp_idx_t)mid, g_path_i, 3, &cnt), VP_OK);
    assert_int_equal(cnt, 3);
    assert_int_equal(g_path_i[0], g_perm[0]);
    assert_int_equal(g_path_i[1], g_perm[1]);
    assert_int_equal(g_path_i[2], g_perm[2]);
}

/* ---- adjacency matrix ---------------------------------------------------------------------------- */

/* Compare every entry and every degree of g_m with the model. */
static void check_matrix(void)
{
    int n = g_m.n;
    size_t entries = 0;
    for (int i = 0; i < n; i++) {
        int deg = 0;
        for (int j = 0; j < n; j++) {
            assert_int_equal(vp_adj_get(&g_m, (vp_idx_t)i, (vp_idx_t)j), g_model[i][j] != 0);
            deg += g_model[i][j];
        }
        assert_int_equal(vp_adj_degree(&g_m, (vp_idx_t)i), deg);
        entries += (size_t)deg;
    }
    assert_int_equal(g_m.n_entries, entries / 2u);
}

static void model_clear(int n)
{
    for (int i = 0; i < n; i++) {
        memset(g_model[i], 0, (size_t)n);
    }
}

static void set_both(int i, int j)
{
    assert_int_equal(vp_adj_set(&g_m, (vp_idx_t)i, (vp_idx_t)j), VP_OK);
    g_model[i][j] = g_model[j][i] = 1;
}

static void test_adj_capacity_0(void **state)
{
    (void)state;
    memset(&g_m, 0xFF, sizeof g_m);
    vp_adj_reset(&g_m, 0);
    assert_int_equal(g_m.n, 0);
    assert_int_equal(g_m.n_entries, 0);
    assert_int_equal(g_m.head[0], VP_NONE); /* 0xFF.. is VP_NONE anyway: see reset_rows_in_use */
    vp_adj_grow(&g_m, 0);
    assert_int_equal(g_m.n, 0);
    vp_adj_grow(&g_m, 1);
    assert_int_equal(g_m.n, 1);
    assert_false(vp_adj_get(&g_m, 0, 0));
    assert_int_equal(vp_adj_degree(&g_m, 0), 0);
}

static void test_adj_capacity_1(void **state)
{
    (void)state;
    memset(&g_m, 0x5A, sizeof g_m);
    vp_adj_reset(&g_m, 1);
    assert_int_equal(g_m.n, 1);
    assert_false(vp_adj_get(&g_m, 0, 0));
    assert_int_equal(vp_adj_degree(&g_m, 0), 0);
    vp_adj_isolate(&g_m, 0);
    assert_int_equal(vp_adj_degree(&g_m, 0), 0);
    assert_int_equal(g_m.head[1], (vp_idx_t)0x5A5A5A5Au); /* row 1 untouched */
    vp_adj_grow(&g_m, 2);
    assert_false(vp_adj_get(&g_m, 0, 1));
    assert_false(vp_adj_get(&g_m, 1, 0));
    assert_int_equal(vp_adj_set(&g_m, 1, 0), VP_OK);
    assert_true(vp_adj_get(&g_m, 0, 1));
    assert_int_equal(vp_adj_degree(&g_m, 0), 1);
    assert_int_equal(vp_adj_degree(&g_m, 1), 1);
    vp_adj_clear(&g_m, 0, 1);
    assert_false(vp_adj_get(&g_m, 1, 0));
    assert_int_equal(vp_adj_degree(&g_m, 1), 0);
    assert_int_equal(g_m.n_entries, 0);
}

/* Work sized by use: reset and grow write the heads of the rows in use and nothing else (no row is
 * cleared across its width, the entry pool is not touched). */
static void test_adj_reset_rows_in_use(void **state)
{
    (void)state;
    memset(&g_m, 0x5A, sizeof g_m);
    vp_adj_reset(&g_m, 40);
    for (int k = 0; k < 40; k++) {
        assert_int_equal(g_m.head[k], VP_NONE);
    }
    for (int k = 40; k < N_MAX; k++) {
        assert_int_equal(g_m.head[k], (vp_idx_t)0x5A5A5A5Au);
    }
    for (size_t k = 0; k < 2u * (size_t)VP_MAX_ADJ; k++) {
        assert_int_equal(g_m.col[k], (vp_idx_t)0x5A5A5A5Au);
        assert_int_equal(g_m.next[k], (vp_idx_t)0x5A5A5A5Au);
    }
    model_clear(40);
    check_matrix();
    vp_adj_grow(&g_m, 41);
    assert_int_equal(g_m.head[40], VP_NONE);
    if (N_MAX > 41) {
        assert_int_equal(g_m.head[41], (vp_idx_t)0x5A5A5A5Au);
    }
    set_both(40, 3);
    /* entry 0 of the pool, nothing beyond it */
    assert_int_equal(g_m.col[2], (vp_idx_t)0x5A5A5A5Au);
    vp_adj_reset(&g_m, VP_MAX_POINTS);
    for (int k = 0; k < N_MAX; k++) {
        assert_int_equal(g_m.head[k], VP_NONE);
    }
    assert_int_equal(g_m.n_entries, 0);
}

/* Entries in the first and last rows and columns of a full-size matrix, set twice, cleared, isolated. */
static void test_adj_word_boundaries_at_max(void **state)
{
    (void)state;
    const int L = N_MAX - 1;
    const int pairs[][2] = {{0, 31},     {0, 32},      {0, 33},      {31, 32},     {32, 33},
                            {31, 33},    {63, 64},     {64, 95},     {0, L},       {L, L - 1},
                            {L, 31},     {L, 32},      {L, 33},      {L - 2, 33},  {L - 32, L - 31},
                            {L - 31, L}, {L - 33, 1},  {30, L - 30}, {32, L - 32}, {1, 2}};
    const size_t n_pairs = sizeof pairs / sizeof pairs[0];
    memset(&g_m, 0x33, sizeof g_m);
    vp_adj_reset(&g_m, VP_MAX_POINTS);
    model_clear(N_MAX);
    for (size_t k = 0; k < n_pairs; k++) {
        set_both(pairs[k][0], pairs[k][1]);
    }
    assert_int_equal(vp_adj_set(&g_m, 0, 32), VP_OK); /* setting twice changes nothing */
    assert_int_equal(vp_adj_set(&g_m, 32, 0), VP_OK);
    assert_int_equal(g_m.n_entries, n_pairs);
    check_matrix();
    assert_int_equal(vp_adj_degree(&g_m, (vp_idx_t)L), 6);
    assert_int_equal(vp_adj_degree(&g_m, 32), 5);

    vp_adj_clear(&g_m, 33, 0);
    vp_adj_clear(&g_m, (vp_idx_t)L, (vp_idx_t)(L - 31));
    vp_adj_clear(&g_m, 5, 6); /* clearing an infinite entry changes nothing */
    g_model[0][33] = g_model[33][0] = 0;
    g_model[L][L - 31] = g_model[L - 31][L] = 0;
    check_matrix();

    vp_adj_isolate(&g_m, 32);
    vp_adj_isolate(&g_m, (vp_idx_t)L);
    for (int j = 0; j < N_MAX; j++) {
        g_model[32][j] = g_model[j][32] = 0;
        g_model[L][j] = g_model[j][L] = 0;
    }
    check_matrix();
    assert_int_equal(vp_adj_degree(&g_m, 0), 1); /* only {0, 31} is left */
}

static void test_adj_grow(void **state)
{
    (void)state;
    memset(&g_m, 0x11, sizeof g_m);
    vp_adj_reset(&g_m, 10);
    model_clear(N_MAX);
    set_both(0, 9);
    set_both(3, 4);
    vp_adj_grow(&g_m, 33); /* rows 10..32 were garbage */
    assert_int_equal(g_m.n, 33);
    check_matrix();
    set_both(32, 0);
    set_both(9, 31);
    vp_adj_grow(&g_m, 33); /* same size: nothing changes */
    check_matrix();
    vp_adj_grow(&g_m, 64);
    check_matrix();
    vp_adj_grow(&g_m, VP_MAX_POINTS);
    check_matrix();
    set_both(N_MAX - 1, 32);
    check_matrix();
}

/* The pool full: set refuses a new entry and changes nothing; an existing one is still "set"; a
 * cleared or isolated entry's slot is taken again. */
static void test_adj_pool_full(void **state)
{
    (void)state;
    memset(&g_m, 0x77, sizeof g_m);
    vp_adj_reset(&g_m, VP_MAX_POINTS);
    model_clear(N_MAX);
    size_t k = 0;
    for (int a = 0; a < N_MAX && k < (size_t)VP_MAX_ADJ; a++) {
        for (int b = a + 1; b < N_MAX && k < (size_t)VP_MAX_ADJ; b++) {
            set_both(a, b);
            k++;
        }
    }
    assert_int_equal(k, (size_t)VP_MAX_ADJ); /* the points have more pairs than the pool entries */
    assert_int_equal(g_m.n_entries, VP_MAX_ADJ);
    int x = N_MAX - 2, y = N_MAX - 1; /* not set: the pairs above start from the low indices */
    assert_false(vp_adj_get(&g_m, (vp_idx_t)x, (vp_idx_t)y));
    assert_int_equal(vp_adj_set(&g_m, (vp_idx_t)x, (vp_idx_t)y), VP_ERR_CAPACITY);
    assert_false(vp_adj_get(&g_m, (vp_idx_t)x, (vp_idx_t)y));
    assert_int_equal(vp_adj_set(&g_m, 0, 1), VP_OK); /* already set: no entry needed */
    check_matrix();
    vp_adj_clear(&g_m, 1, 0);
    g_model[0][1] = g_model[1][0] = 0;
    set_both(x, y);
    assert_int_equal(vp_adj_set(&g_m, 0, 1), VP_ERR_CAPACITY);
    vp_adj_isolate(&g_m, 0);
    for (int j = 0; j < N_MAX; j++) {
        g_model[0][j] = g_model[j][0] = 0;
    }
    set_both(0, 1);
    check_matrix();
}

/* Random operations against the model, at sizes small and full, the pool filling up at times. */
static void test_adj_random_model(void **state)
{
    (void)state;
    reseed(5);
    int iters = vp_test_iters(40);
    int refused = 0;
    for (int it = 0; it < iters; it++) {
        int n = (it % 8 == 3) ? rand_int(N_MAX - 40, N_MAX) : rand_int(0, 100);
        memset(&g_m, (it & 1) ? 0xFF : 0x00, sizeof g_m);
        vp_adj_reset(&g_m, (vp_idx_t)n);
        model_clear(N_MAX);
        int ops = rand_int(0, 3000);
        for (int o = 0; o < ops; o++) {
            int op = rand_int(0, 99);
            if (op < 3 && g_m.n < N_MAX) {
                int to = g_m.n + rand_int(0, 40);
                if (to > N_MAX) {
                    to = N_MAX;
                }
                vp_adj_grow(&g_m, (vp_idx_t)to);
                continue;
            }
            if (g_m.n < 2) {
                continue;
            }
            int i = rand_int(0, g_m.n - 1), j = rand_int(0, g_m.n - 1);
            if (op < 6) {
                vp_adj_isolate(&g_m, (vp_idx_t)i);
                for (int k = 0; k < g_m.n; k++) {
                    g_model[i][k] = g_model[k][i] = 0;
                }
            } else if (i == j) {
                assert_false(vp_adj_get(&g_m, (vp_idx_t)i, (vp_idx_t)j));
            } else if (op < 70) {
                vp_err_t e = vp_adj_set(&g_m, (vp_idx_t)i, (vp_idx_t)j);
                if (e == VP_OK) {
                    g_model[i][j] = g_model[j][i] = 1;
                } else {
                    assert_int_equal(e, VP_ERR_CAPACITY);
                    assert_int_equal(g_m.n_entries, VP_MAX_ADJ);
                    assert_false(g_model[i][j]);
                    refused++;
                }
            } else if (op < 90) {
                vp_adj_clear(&g_m, (vp_idx_t)i, (vp_idx_t)j);
                g_model[i][j] = g_model[j][i] = 0;
            } else {
                assert_int_equal(vp_adj_get(&g_m, (vp_idx_t)i, (vp_idx_t)j), g_model[i][j] != 0);
                int deg = 0;
                for (int k = 0; k < g_m.n; k++) {
                    deg += g_model[i][k];
                }
                assert_int_equal(vp_adj_degree(&g_m, (vp_idx_t)i), deg);
            }
        }
        check_matrix();
    }
    print_message("# %d sets refused on a full pool\n", refused);
}

/* ---- search state sized by use ------------------------------------------------------------------- */

/* The improved search writes only the points it reaches: on a big matrix, a search inside a small
 * component leaves every other point's state as it was (here: garbage). */
static void test_search_touches_only_reached(void **state)
{
    (void)state;
    reseed(7);
    random_points(N_MAX, 100.0);
    graph_begin(N_MAX);
    graph_add(3, 4);
    graph_add(4, 5);
    graph_add(5, 3);
    graph_add(N_MAX - 1, N_MAX - 2);
    memset(&g_si, 0x6B, sizeof g_si);
    vp_search_init(&g_si);
    reference(N_MAX, 3);
    assert_int_equal(vp_dijkstra_improved(&g_m, g_pts, 3, (vp_idx_t)(N_MAX - 1), &g_si), VP_ERR_NO_PATH);
    assert_int_equal(g_si.labeled_count, 3);
    assert_int_equal(g_si.evaluations, 3);
    /* the second search: the marks are valid now, so it writes only the reached points' marks */
    memset(g_si.dist, 0x6B, sizeof g_si.dist);
    memset(g_si.mark, 0x00, sizeof g_si.mark[0] * 3u); /* 0..2: older generations */
    uint16_t gen_before = g_si.gen;
    assert_int_equal(vp_dijkstra_improved(&g_m, g_pts, 5, 4, &g_si), VP_OK);
    assert_int_equal(g_si.gen, (uint16_t)(gen_before + 1u));
    int touched = 0;
    unsigned char garbage[sizeof(vp_real)];
    memset(garbage, 0x6B, sizeof garbage);
    for (int v = 0; v < N_MAX; v++) {
        if (g_si.mark[v] == g_si.gen) {
            touched++;
            assert_true(v == 3 || v == 4 || v == 5);
        } else {
            assert_memory_equal(&g_si.dist[v], garbage, sizeof garbage);
            assert_true(isinf((double)vp_search_dist(&g_si, (vp_idx_t)v)));
            assert_int_equal(vp_search_prev(&g_si, (vp_idx_t)v), VP_NONE);
            assert_false(vp_search_labeled(&g_si, (vp_idx_t)v));
        }
    }
    assert_int_equal(touched, 3);
    assert_true(vp_search_labeled(&g_si, 4) && vp_search_labeled(&g_si, 5));
    assert_int_equal(vp_search_prev(&g_si, 4), 5);
}

/* The generation counter wraps after 65535 searches: the marks are cleared then, so a point marked
 * long ago with the generation that comes round again is not taken for a reached one. */
static void test_search_generation_wrap(void **state)
{
    (void)state;
    reseed(8);
    int n = random_graph(G_TREE_PLUS, 200);
    vp_search_init(&g_sc);
    vp_search_init(&g_si);
    reference(n, 0);
    (void)check_search(0, n - 1);
    /* as if 65534 searches had run since then: every mark still says generation 1 */
    g_si.gen = 0xFFFFu;
    for (int v = 0; v < n; v++) {
        g_si.mark[v] = 1u;
        g_si.dist[v] = VP_REAL(0.0); /* would be taken for distance 0 */
        g_si.heap_pos[v] = VP_SEARCH_LABELED;
    }
    int src = rand_int(0, n - 1), dst = rand_int(0, n - 1);
    reference(n, src);
    run_t r = check_search(src, dst); /* g_si: generation 0xFFFF -> wraps to 1 */
    assert_int_equal(g_si.gen, 1u);
    assert_int_equal(r.err, VP_OK);
    reference(n, dst);
    r = check_search(dst, src); /* and once more after the wrap */
    assert_int_equal(g_si.gen, 2u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_adj_capacity_0),
        cmocka_unit_test(test_adj_capacity_1),
        cmocka_unit_test(test_adj_reset_rows_in_use),
        cmocka_unit_test(test_adj_word_boundaries_at_max),
        cmocka_unit_test(test_adj_grow),
        cmocka_unit_test(test_adj_pool_full),
        cmocka_unit_test(test_adj_random_model),
        cmocka_unit_test(test_src_equals_dst),
        cmocka_unit_test(test_ties_square),
        cmocka_unit_test(regress_search_tie_by_index),
        cmocka_unit_test(test_unreachable),
        cmocka_unit_test(test_path_capacity),
        cmocka_unit_test(test_path_tentative_point),
        cmocka_unit_test(test_table1_paper_maps),
        cmocka_unit_test(test_counters_complete_graph),
        cmocka_unit_test(test_counters_full_exploration),
        cmocka_unit_test(test_random_graphs_vs_bellman_ford),
        cmocka_unit_test(test_search_touches_only_reached),
        cmocka_unit_test(test_search_generation_wrap),
    };
    (void)vp_test_seed();
    vp_search_init(&g_sc);
    vp_search_init(&g_si);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
