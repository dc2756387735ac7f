/*
 * consumer.c — a program outside voroplan that uses it as an installed library: it plans around one
 * obstacle and prints the path; exit 0 only when a path was found that avoids the obstacle and the
 * version macros match what the build says (-DVP_EXPECT_VERSION="x.y.z").
 * Built four ways by tests/install: find_package (voroplan::voroplan and voroplan::voroplan_host),
 * vp_add_library from the installed tree, pkg-config, and cross-compiled for the Cortex-M4F.
 */
#include <voroplan/voroplan.h>
#include <voroplan/vp_version.h>

#ifndef VP_CONSUMER_NO_STDIO
#include <stdio.h>
#include <string.h>
#endif

#define STR2(x) #x
#define STR(x) STR2(x)

static vp_planner_t planner;
static vp_path_t path;

int consumer_run(void);

int consumer_run(void)
{
    vp_planner_cfg_t cfg;
    vp_plan_opts_t opts;
    vp_obstacle_t ob;
    vp_idx_t i;
    vp_planner_cfg_default(&cfg);
    cfg.ws_min.x = 0; cfg.ws_min.y = 0;
    cfg.ws_max.x = 20; cfg.ws_max.y = 15;
    cfg.robot_radius = VP_REAL(0.25);
    cfg.safety = VP_REAL(0.15);
    if (vp_planner_init(&planner, &cfg) != VP_OK) return 10;
    ob.id = 1;
    ob.shape = VP_SHAPE_CIRCLE;
    ob.n_verts = 0;
    ob.circle.c.x = 10; ob.circle.c.y = VP_REAL(7.5);
    ob.circle.r = VP_REAL(1.2);
    if (vp_planner_add_obstacle(&planner, &ob) != VP_OK) return 11;
    if (vp_planner_build(&planner) != VP_OK) return 12;
    vp_plan_opts_default(&opts);
    {
        vp_vec2_t s, g;
        s.x = 1; s.y = VP_REAL(7.5);
        g.x = 19; g.y = VP_REAL(7.5);
        if (vp_planner_plan(&planner, s, g, &opts, &path) != VP_OK) return 13;
    }
    if (path.n < 3) return 14;  /* the straight line is blocked: at least one turn */
    /* every path point keeps clear of the inflated circle (1.2 + 0.25 + 0.15) */
    for (i = 0; i < path.n; i++) {
        vp_real dx = path.pts[i].x - 10, dy = path.pts[i].y - VP_REAL(7.5);
        if (dx * dx + dy * dy < VP_REAL(1.6) * VP_REAL(1.6) * VP_REAL(0.999)) return 15;
    }
    return 0;
}

#ifndef VP_CONSUMER_NO_STDIO
int main(void)
{
    int rc;
    vp_idx_t i;
    char v[32];
    snprintf(v, sizeof v, "%d.%d.%d", VP_VERSION_MAJOR, VP_VERSION_MINOR, VP_VERSION_PATCH);
#ifdef VP_EXPECT_VERSION
    if (strcmp(v, STR(VP_EXPECT_VERSION)) != 0 || strcmp(VP_VERSION_STRING, STR(VP_EXPECT_VERSION)) != 0) {
        printf("consumer: version %s / %s, the build says %s\n", v, VP_VERSION_STRING, STR(VP_EXPECT_VERSION));
        return 20;
    }
#endif
    rc = consumer_run();
    if (rc != 0) {
        printf("consumer: FAIL (%d)\n", rc);
        return rc;
    }
    printf("consumer: voroplan %s, VP_MAX_OBSTACLES %d, sizeof(vp_real) %u, path of %u points, %.3f m:",
           VP_VERSION_STRING, (int)VP_MAX_OBSTACLES, (unsigned)sizeof(vp_real), (unsigned)path.n,
           (double)path.length);
    for (i = 0; i < path.n; i++) printf(" (%.3f, %.3f)", (double)path.pts[i].x, (double)path.pts[i].y);
    printf("\nconsumer: OK\n");
    return 0;
}
#endif
