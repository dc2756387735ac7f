// bench_tri: voroplan's triangulation against CGAL 2D triangulations on the same points, one process.
// Build: Delaunay (CGAL Delaunay_triangulation_2, range insert) and weighted (CGAL
// Regular_triangulation_2, range insert; voroplan vp_tri_stage + vp_tri_insert_all), then local
// insert and remove of K new points into the built triangulation (CGAL insert(p) / remove(v) without
// hint; voroplan vp_tri_insert / vp_tri_remove). Best of R repetitions, the two libraries interleaved.
// Output: one line per figure, "key n voroplan_ms cgal_ms" (local ops: microseconds per operation).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Regular_triangulation_2.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <algorithm>

extern "C" {
#include <voroplan/voroplan.h>
}
#include "bench_points.h"

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kern;
typedef CGAL::Delaunay_triangulation_2<Kern> DT;
typedef CGAL::Regular_triangulation_2<Kern> RT;
typedef Kern::Point_2 Point;
typedef Kern::Weighted_point_2 WPoint;

static vp_triangulation_t g_tri; // ~20 MB at the benchmark's capacity

static double now_ms()
{
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

struct Input {
    std::vector<vp_ipoint_t> g;
    std::vector<int64_t> w;
    std::vector<Point> p;
    std::vector<WPoint> wp;
};

static void make_input(Input &in, unsigned n, unsigned seed)
{
    double side = bench_side(n);
    bench_seed(seed);
    for (unsigned i = 0; i < n; ++i) {
        double x = bench_uniform() * side, y = bench_uniform() * side, r = 0.1 + 0.4 * bench_uniform();
        vp_ipoint_t g;
        int64_t w;
        if (vp_grid_from_real(x, &g.x) != VP_OK || vp_grid_from_real(y, &g.y) != VP_OK ||
            vp_grid_weight(r, &w) != VP_OK) {
            std::fprintf(stderr, "bench_tri: point out of range\n");
            std::exit(1);
        }
        in.g.push_back(g);
        in.w.push_back(w);
        // the grid values exactly, so that both libraries decide on the same input
        Point q(std::ldexp((double)g.x, -VP_GRID_BITS), std::ldexp((double)g.y, -VP_GRID_BITS));
        in.p.push_back(q);
        in.wp.push_back(WPoint(q, std::ldexp((double)w, -2 * VP_GRID_BITS)));
    }
}

static double vp_build(const Input &in, unsigned n, bool weighted, double *init_ms)
{
    double t0 = now_ms(), t1;
    vp_tri_init(&g_tri, weighted);
    t1 = now_ms();
    *init_ms = t1 - t0;
    for (unsigned i = 0; i < n; ++i) {
        if (vp_tri_stage(&g_tri, (vp_idx_t)i, in.g[i], in.w[i]) != VP_OK) {
            std::fprintf(stderr, "bench_tri: vp_tri_stage failed\n");
            std::exit(1);
        }
    }
    if (vp_tri_insert_all(&g_tri, (vp_idx_t)n) != VP_OK) {
        std::fprintf(stderr, "bench_tri: vp_tri_insert_all failed\n");
        std::exit(1);
    }
    return now_ms() - t1;
}

int main(int argc, char **argv)
{
    const unsigned sizes[3] = {1000, 10000, 100000};
    const unsigned K = 1000; // local operations per measurement
    unsigned reps_max = (argc > 1) ? (unsigned)std::atoi(argv[1]) : 9;
    if ((size_t)100000 + K > (size_t)VP_MAX_GENERATORS) {
        std::fprintf(stderr, "bench_tri: capacity too small\n");
        return 1;
    }
    std::printf("info filter %d sizeof_tri_MB %.1f\n", (int)VP_PRED_FILTER, (double)sizeof g_tri / 1e6);
    for (unsigned si = 0; si < 3; ++si) {
        unsigned n = sizes[si];
        unsigned reps = (n >= 100000) ? (reps_max + 2) / 3 : reps_max;
        Input in, loc;
        make_input(in, n, 1000u + n);
        make_input(loc, K, 7u + n); // the local points: same density, scaled to the big square below
        {
            double s = bench_side(n) / bench_side(K);
            loc.g.clear(); loc.p.clear(); loc.wp.clear();
            bench_seed(7u + n);
            for (unsigned i = 0; i < K; ++i) {
                double x = bench_uniform() * bench_side(K) * s, y = bench_uniform() * bench_side(K) * s;
                vp_ipoint_t g;
                (void)bench_uniform();
                if (vp_grid_from_real(x, &g.x) != VP_OK || vp_grid_from_real(y, &g.y) != VP_OK) {
                    return 1;
                }
                loc.g.push_back(g);
                Point q(std::ldexp((double)g.x, -VP_GRID_BITS), std::ldexp((double)g.y, -VP_GRID_BITS));
                loc.p.push_back(q);
                loc.wp.push_back(WPoint(q, std::ldexp((double)loc.w[i], -2 * VP_GRID_BITS)));
            }
        }
        for (int weighted = 0; weighted < 2; ++weighted) {
            double best_vp = 1e300, best_cg = 1e300, init = 0, best_ins_vp = 1e300, best_rem_vp = 1e300,
                   best_ins_cg = 1e300, best_rem_cg = 1e300;
            unsigned n_active = 0;
            for (unsigned r = 0; r < reps; ++r) {
                double t0, init_ms;
                best_vp = std::min(best_vp, vp_build(in, n, weighted != 0, &init_ms));
                init = init_ms;
                if (vp_tri_validate(&g_tri) != VP_OK && r == 0) {
                    std::fprintf(stderr, "bench_tri: voroplan triangulation invalid\n");
                    return 1;
                }
                n_active = g_tri.n_active;
                {   // voroplan local insert / remove
                    std::vector<unsigned char> hidden(K);
                    t0 = now_ms();
                    for (unsigned i = 0; i < K; ++i) {
                        vp_tri_log_reset(&g_tri);
                        if (vp_tri_insert(&g_tri, (vp_idx_t)(n + i), loc.g[i], weighted ? loc.w[i] : 0) != VP_OK) {
                            std::fprintf(stderr, "bench_tri: vp_tri_insert failed\n");
                            return 1;
                        }
                    }
                    best_ins_vp = std::min(best_ins_vp, (now_ms() - t0) * 1000.0 / K);
                    for (unsigned i = 0; i < K; ++i) {
                        hidden[i] = vp_tri_vstate(&g_tri, (vp_idx_t)(n + i)) == VP_TV_HIDDEN;
                    }
                    t0 = now_ms();
                    for (unsigned i = 0; i < K; ++i) {
                        vp_tri_log_reset(&g_tri);
                        if (!hidden[i] && vp_tri_remove(&g_tri, (vp_idx_t)(n + i)) != VP_OK) {
                            std::fprintf(stderr, "bench_tri: vp_tri_remove failed\n");
                            return 1;
                        }
                    }
                    best_rem_vp = std::min(best_rem_vp, (now_ms() - t0) * 1000.0 / K);
                }
                if (weighted) {
                    RT rt;
                    std::vector<RT::Vertex_handle> vh;
                    t0 = now_ms();
                    rt.insert(in.wp.begin(), in.wp.end());
                    best_cg = std::min(best_cg, now_ms() - t0);
                    t0 = now_ms();
                    for (unsigned i = 0; i < K; ++i) {
                        vh.push_back(rt.insert(loc.wp[i]));
                    }
                    best_ins_cg = std::min(best_ins_cg, (now_ms() - t0) * 1000.0 / K);
                    t0 = now_ms();
                    for (unsigned i = 0; i < K; ++i) {
                        if (vh[i] != RT::Vertex_handle() && !vh[i]->is_hidden()) {
                            rt.remove(vh[i]);
                        }
                    }
                    best_rem_cg = std::min(best_rem_cg, (now_ms() - t0) * 1000.0 / K);
                } else {
                    DT dt;
                    std::vector<DT::Vertex_handle> vh;
                    t0 = now_ms();
                    dt.insert(in.p.begin(), in.p.end());
                    best_cg = std::min(best_cg, now_ms() - t0);
                    t0 = now_ms();
                    for (unsigned i = 0; i < K; ++i) {
                        vh.push_back(dt.insert(loc.p[i]));
                    }
                    best_ins_cg = std::min(best_ins_cg, (now_ms() - t0) * 1000.0 / K);
                    t0 = now_ms();
                    for (unsigned i = 0; i < K; ++i) {
                        dt.remove(vh[i]);
                    }
                    best_rem_cg = std::min(best_rem_cg, (now_ms() - t0) * 1000.0 / K);
                }
            }
            const char *kind = weighted ? "weighted" : "unweighted";
            std::printf("build_%s %u %.4f %.4f reps %u active %u init_ms %.3f\n", kind, n, best_vp, best_cg, reps,
                        n_active, init);
            std::printf("insert_%s %u %.4f %.4f\n", kind, n, best_ins_vp, best_ins_cg);
            std::printf("remove_%s %u %.4f %.4f\n", kind, n, best_rem_vp, best_rem_cg);
            std::fflush(stdout);
        }
    }
    return 0;
}
