/* bench_planner: vp_planner_build (power mode) at the host capacities on the points and radii of
 * bench_tri (same generator), best of R builds. Output: "planner_build n ms reps". */
#include <voroplan/voroplan.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "bench_points.h"

static vp_planner_t g_planner;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

int main(int argc, char **argv)
{
    static const unsigned sizes[2] = {1000, 10000};
    unsigned reps = (argc > 1) ? (unsigned)atoi(argv[1]) : 9, si, r, i;
    for (si = 0; si < 2; ++si) {
        unsigned n = sizes[si];
        double side = bench_side(n), best = 1e300;
        vp_planner_cfg_t cfg;
        vp_planner_cfg_default(&cfg);
        cfg.ws_min.x = -1.0;
        cfg.ws_min.y = -1.0;
        cfg.ws_max.x = side + 1.0;
        cfg.ws_max.y = side + 1.0;
        cfg.robot_radius = 0.05;
        cfg.safety = 0.0;
        cfg.diagram = VP_DIAGRAM_POWER;
        for (r = 0; r < reps; ++r) {
            double t0;
            if (vp_planner_init(&g_planner, &cfg) != VP_OK) {
                fprintf(stderr, "bench_planner: init failed\n");
                return 1;
            }
            bench_seed(1000u + n); /* bench_tri's points */
            for (i = 0; i < n; ++i) {
                vp_obstacle_t ob = {0};
                ob.id = (int32_t)i;
                ob.shape = VP_SHAPE_CIRCLE;
                ob.circle.c.x = bench_uniform() * side;
                ob.circle.c.y = bench_uniform() * side;
                ob.circle.r = 0.1 + 0.4 * bench_uniform();
                if (vp_planner_add_obstacle(&g_planner, &ob) != VP_OK) {
                    fprintf(stderr, "bench_planner: add_obstacle failed\n");
                    return 1;
                }
            }
            t0 = now_ms();
            if (vp_planner_build(&g_planner) != VP_OK) {
                fprintf(stderr, "bench_planner: build failed\n");
                return 1;
            }
            t0 = now_ms() - t0;
            best = t0 < best ? t0 : best;
        }
        printf("planner_build %u %.4f reps %u\n", n, best, reps);
        fflush(stdout);
    }
    return 0;
}
