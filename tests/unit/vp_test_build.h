/* Shared builders of the unit and regression tests: points, configurations and obstacles in the
 * test file's own vp_real. Include after "voroplan/voroplan.h" (the configuration is the test file's);
 * the functions are static inline so that a file using only some of them builds without warnings. */
#ifndef VP_TEST_BUILD_H
#define VP_TEST_BUILD_H

#include <string.h>

#include "vp_test_support.h"

static inline vp_vec2_t v2(double x, double y)
{
    vp_vec2_t p;
    p.x = (vp_real)x;
    p.y = (vp_real)y;
    return p;
}

/* The default configuration on the workspace [x0, x1] x [y0, y1]. */
static inline void vp_test_cfg(vp_planner_cfg_t *cfg, double x0, double y0, double x1, double y1, double r,
                               double s, vp_diagram_t d)
{
    vp_planner_cfg_default(cfg);
    cfg->ws_min = v2(x0, y0);
    cfg->ws_max = v2(x1, y1);
    cfg->robot_radius = (vp_real)r;
    cfg->safety = (vp_real)s;
    cfg->diagram = d;
    /* the unit tests' own models (free_in_model, the power_only witness) are the circumscribed circles;
     * the cover model is tested where a test asks for it (test_planner.c: cover_cfg) */
    cfg->model = VP_MODEL_CIRCUMSCRIBED;
}

static inline vp_obstacle_t circle_ob(int32_t id, double x, double y, double r)
{
    vp_obstacle_t ob;
    memset(&ob, 0, sizeof(ob));
    ob.id = id;
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle.c = v2(x, y);
    ob.circle.r = (vp_real)r;
    return ob;
}

/* The axis-parallel box [x0, x1] x [y0, y1], counter-clockwise from (x0, y0). */
static inline vp_obstacle_t box_ob(int32_t id, double x0, double y0, double x1, double y1)
{
    vp_obstacle_t ob;
    memset(&ob, 0, sizeof(ob));
    ob.id = id;
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = 4;
    ob.verts[0] = v2(x0, y0);
    ob.verts[1] = v2(x1, y0);
    ob.verts[2] = v2(x1, y1);
    ob.verts[3] = v2(x0, y1);
    return ob;
}

/* A random obstacle centred in [0, w) x [0, h): one in three a box of half-sides in [0.1, rmax), else a
 * circle of radius in [0.05, rmax) (the order of the random draws is part of the seeds' meaning). */
static inline vp_obstacle_t random_obstacle(int32_t id, double w, double h, double rmax)
{
    double x = vp_test_uniform(0, w), y = vp_test_uniform(0, h);
    if (vp_test_rand() % 3 == 0) {
        double a = vp_test_uniform(0.1, rmax), b = vp_test_uniform(0.1, rmax);
        return box_ob(id, x - a, y - b, x + a, y + b);
    }
    return circle_ob(id, x, y, vp_test_uniform(0.05, rmax));
}

#endif
