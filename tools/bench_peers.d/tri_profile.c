#define _POSIX_C_SOURCE 199309L
/* tri_profile: voroplan's triangulation alone on bench_tri's points, for callgrind and for checking that a
 * change keeps the triangulations bit for bit. Usage: tri_profile N WEIGHTED [K [REPS]]: builds the N
 * points (vp_tri_stage + vp_tri_insert_all), then K local inserts and removes as bench_tri does, and
 * prints an FNV-1a checksum of every triangle slot and vertex entry after each phase ("build", "insert",
 * "remove"); with REPS > 1 also the best time of each phase. Profile one phase with
 *   valgrind --tool=callgrind --branch-sim=yes --toggle-collect=vp_tri_insert_all tri_profile 10000 0
 *   valgrind --tool=callgrind --branch-sim=yes --toggle-collect=vp_tri_remove tri_profile 1000 0 1000 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
static double now(void){struct timespec ts; clock_gettime(CLOCK_MONOTONIC,&ts); return ts.tv_sec*1e3+ts.tv_nsec*1e-6;}
#include <voroplan/voroplan.h>
#include "bench_points.h"
static vp_triangulation_t g;
static uint64_t cks(void)
{
    uint64_t h = 1469598103934665603ull;
    uint32_t s, i;
    for (s = 0; s < g.n_slots; ++s) {
        for (i = 0; i < 3; ++i) { h = (h ^ g.tri[s].v[i]) * 1099511628211ull; h = (h ^ g.tri[s].n[i]) * 1099511628211ull; }
    }
    for (s = 0; s < g.v_init; ++s) { h = (h ^ g.vstate[s]) * 1099511628211ull; h = (h ^ g.vtri[s]) * 1099511628211ull; h = (h ^ g.hid_tri[s]) * 1099511628211ull; }
    return h ^ g.n_slots;
}
int main(int argc, char **argv)
{
    unsigned n, wt, K, reps, i, r;
    double side, best = 1e300, bi = 1e300, br = 1e300, t0;
    static vp_ipoint_t P[101000];
    static int64_t W[101000];
    if (argc < 3) {
        puts("usage: tri_profile N WEIGHTED [K [REPS]]");
        return 2;
    }
    n = (unsigned)atoi(argv[1]);
    wt = (unsigned)atoi(argv[2]);
    K = argc > 3 ? (unsigned)atoi(argv[3]) : 0u;
    reps = argc > 4 ? (unsigned)atoi(argv[4]) : 1u;
    if (n < 3u || n > 100000u || K > 1000u || reps < 1u) {
        puts("tri_profile: N in [3, 100000], K <= 1000, REPS >= 1");
        return 2;
    }
    side = bench_side(n);
    bench_seed(1000u + n);
    for (i = 0; i < n; ++i) {
        double x = bench_uniform() * side, y = bench_uniform() * side, rr = 0.1 + 0.4 * bench_uniform();
        if (vp_grid_from_real(x, &P[i].x) != VP_OK || vp_grid_from_real(y, &P[i].y) != VP_OK ||
            vp_grid_weight(rr, &W[i]) != VP_OK) { puts("point out of range"); return 1; }
    }
    bench_seed(7u + n);
    for (i = 0; i < K; ++i) {
        double x = bench_uniform() * side, y = bench_uniform() * side;
        (void)bench_uniform();
        if (vp_grid_from_real(x, &P[n + i].x) != VP_OK || vp_grid_from_real(y, &P[n + i].y) != VP_OK) {
            puts("point out of range"); return 1; }
        W[n + i] = W[i % n];
    }
    for (r = 0; r < reps; ++r) {
    t0 = now();
    vp_tri_init(&g, wt != 0);
    for (i = 0; i < n; ++i) if (vp_tri_stage(&g, (vp_idx_t)i, P[i], W[i]) != VP_OK) { puts("stage failed"); return 1; }
    if (vp_tri_insert_all(&g, (vp_idx_t)n) != VP_OK) { puts("insert_all failed"); return 1; }
    t0 = now() - t0; if (t0 < best) best = t0;
    if (r + 1 < reps && K) {
        t0 = now();
        for (i = 0; i < K; ++i) { vp_tri_log_reset(&g); if (vp_tri_insert(&g, (vp_idx_t)(n + i), P[n + i], wt ? W[n + i] : 0) != VP_OK) { puts("ins fail"); return 1; } }
        t0 = now() - t0; if (t0 < bi) bi = t0;
        t0 = now();
        for (i = 0; i < K; ++i) { vp_tri_log_reset(&g); if (vp_tri_vstate(&g, (vp_idx_t)(n + i)) == VP_TV_ACTIVE && vp_tri_remove(&g, (vp_idx_t)(n + i)) != VP_OK) { puts("rem fail"); return 1; } }
        t0 = now() - t0; if (t0 < br) br = t0;
    }
    }
    if (reps > 1) printf("time build %.4f ms insert %.4f us remove %.4f us\n", best, bi * 1000.0 / (K ? K : 1), br * 1000.0 / (K ? K : 1));
    printf("build %016llx\n", (unsigned long long)cks());
    if (K) {
        for (i = 0; i < K; ++i) { vp_tri_log_reset(&g); if (vp_tri_insert(&g, (vp_idx_t)(n + i), P[n + i], wt ? W[n + i] : 0) != VP_OK) { puts("ins fail"); return 1; } }
        printf("insert %016llx\n", (unsigned long long)cks());
        for (i = 0; i < K; ++i) { vp_tri_log_reset(&g); if (vp_tri_vstate(&g, (vp_idx_t)(n + i)) == VP_TV_ACTIVE && vp_tri_remove(&g, (vp_idx_t)(n + i)) != VP_OK) { puts("rem fail"); return 1; } }
        printf("remove %016llx\n", (unsigned long long)cks());
        if (vp_tri_validate(&g) != VP_OK) { puts("invalid"); return 1; }
    }
    return 0;
}
