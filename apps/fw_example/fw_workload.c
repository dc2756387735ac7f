/*
 * fw_workload.c — seeded random maps and queries of fw_workload.h.
 */
#include "fw_workload.h"

/* ---- declarations ------------------------------------------------------------------------------ */

static uint32_t next(fw_workload_t *w);
static float uniform(fw_workload_t *w, float lo, float hi);
static float root(float a);

/* cos and sin of k * 2 pi / 16, the rotations of a polygon */
static const float k_rot[16][2] = {
    {1.0f, 0.0f}, {0.92387953f, 0.38268343f}, {0.70710678f, 0.70710678f}, {0.38268343f, 0.92387953f},
    {0.0f, 1.0f}, {-0.38268343f, 0.92387953f}, {-0.70710678f, 0.70710678f}, {-0.92387953f, 0.38268343f},
    {-1.0f, 0.0f}, {-0.92387953f, -0.38268343f}, {-0.70710678f, -0.70710678f}, {-0.38268343f, -0.92387953f},
    {0.0f, -1.0f}, {0.38268343f, -0.92387953f}, {0.70710678f, -0.70710678f}, {0.92387953f, -0.38268343f},
};

/* unit regular polygons of 3..6 vertices, counter-clockwise from angle 0 */
static const float k_poly3[3][2] = {{1.0f, 0.0f}, {-0.5f, 0.8660254f}, {-0.5f, -0.8660254f}};
static const float k_poly4[4][2] = {{1.0f, 0.0f}, {0.0f, 1.0f}, {-1.0f, 0.0f}, {0.0f, -1.0f}};
static const float k_poly5[5][2] = {{1.0f, 0.0f}, {0.30901699f, 0.95105652f}, {-0.80901699f, 0.58778525f},
                                    {-0.80901699f, -0.58778525f}, {0.30901699f, -0.95105652f}};
static const float k_poly6[6][2] = {{1.0f, 0.0f}, {0.5f, 0.8660254f}, {-0.5f, 0.8660254f},
                                    {-1.0f, 0.0f}, {-0.5f, -0.8660254f}, {0.5f, -0.8660254f}};

/* ---- random numbers ---------------------------------------------------------------------------- */

static uint32_t next(fw_workload_t *w)
{
    /* xorshift32 */
    uint32_t x = w->rng;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    w->rng = x;
    return x;
}

/* Uniform in [lo, hi), 24 random bits. */
static float uniform(fw_workload_t *w, float lo, float hi)
{
    return lo + (hi - lo) * ((float)(next(w) >> 8) * (1.0f / 16777216.0f));
}

/* Square root by Newton's method (a > 0): no libm, the same on every target. */
static float root(float a)
{
    float x = a > 1.0f ? a : 1.0f;
    int i;
    for (i = 0; i < 40; ++i) {
        x = 0.5f * (x + a / x);
    }
    return x;
}

/* ---- public ------------------------------------------------------------------------------------ */

vp_err_t fw_workload_map(fw_workload_t *w, vp_planner_t *p, uint32_t seed, vp_idx_t n, float area,
                         fw_layout_t layout, vp_diagram_t diagram)
{
    uint32_t grid = 1;
    vp_planner_cfg_t cfg;
    vp_err_t err;
    vp_idx_t i;
    w->rng = seed * 2654435761u + 0x9E3779B9u;
    if (w->rng == 0u) {
        w->rng = 1u;
    }
    w->side = root(area * (float)n) + 4.0f;
    vp_planner_cfg_default(&cfg);
    cfg.ws_min.x = 0.0f;
    cfg.ws_min.y = 0.0f;
    cfg.ws_max.x = w->side;
    cfg.ws_max.y = w->side;
    cfg.robot_radius = 0.25f;
    cfg.safety = 0.15f;
    cfg.diagram = diagram;
    /* the budgeted workload is the circumscribed model's (64 obstacles = 64 generators at the firmware
     * capacities; a cover makes k circles per polygon) */
    cfg.model = VP_MODEL_CIRCUMSCRIBED;
    err = vp_planner_init(p, &cfg);
    while (grid * grid < n) {
        grid++;
    }
    for (i = 0; err == VP_OK && i < n; ++i) {
        vp_obstacle_t ob;
        float x = uniform(w, 1.0f, w->side - 1.0f), y = uniform(w, 1.0f, w->side - 1.0f);
        float r = uniform(w, 0.1f, 0.5f);
        uint32_t kind = next(w) % 6u, k;
        if (layout == FW_LAYOUT_WALLS && i % 2u == 0u) {
            /* walk the walls 1 m inside, n/2 obstacles evenly spaced */
            float t = (float)i / (float)n * 4.0f * (w->side - 2.0f), l = w->side - 2.0f;
            int side = (int)(t / l);
            t -= (float)side * l;
            x = side == 0 ? 1.0f + t : side == 1 ? w->side - 1.0f : side == 2 ? w->side - 1.0f - t : 1.0f;
            y = side == 0 ? 1.0f : side == 1 ? 1.0f + t : side == 2 ? w->side - 1.0f : w->side - 1.0f - t;
        } else if (layout == FW_LAYOUT_LATTICE) {
            float step = (w->side - 2.0f) / (float)grid;
            x = 1.0f + step * (0.5f + (float)(i % grid));
            y = 1.0f + step * (0.5f + (float)(i / grid));
        } else if (layout == FW_LAYOUT_CLUSTERS) {
            float q = 0.25f * w->side, cx = (i % 4u == 0u || i % 4u == 3u) ? 0.3f : 0.7f;
            float cy = (i % 4u < 2u) ? 0.3f : 0.7f;
            x = cx * w->side + uniform(w, -0.5f * q, 0.5f * q);
            y = cy * w->side + uniform(w, -0.5f * q, 0.5f * q);
        }
        for (k = 0; k < VP_MAX_POLY_VERTS; ++k) {
            ob.verts[k].x = 0.0f;
            ob.verts[k].y = 0.0f;
        }
        ob.id = (int32_t)i + 1;
        ob.circle.c.x = x;
        ob.circle.c.y = y;
        ob.circle.r = r;
        if (kind < 4u || VP_MAX_POLY_VERTS < 6) {
            /* two thirds circles */
            ob.shape = VP_SHAPE_CIRCLE;
            ob.n_verts = 0;
        } else {
            uint32_t nv = 3u + next(w) % 4u;
            const float(*u)[2] = nv == 3u ? k_poly3 : nv == 4u ? k_poly4 : nv == 5u ? k_poly5 : k_poly6;
            const float *rot = k_rot[next(w) % 16u];
            ob.shape = VP_SHAPE_POLYGON;
            ob.n_verts = (uint8_t)nv;
            for (k = 0; k < nv; ++k) {
                ob.verts[k].x = x + r * (rot[0] * u[k][0] - rot[1] * u[k][1]);
                ob.verts[k].y = y + r * (rot[1] * u[k][0] + rot[0] * u[k][1]);
            }
        }
        err = vp_planner_add_obstacle(p, &ob);
    }
    return err;
}

int fw_workload_query(fw_workload_t *w, const vp_planner_t *p, vp_vec2_t *start, vp_vec2_t *goal)
{
    vp_vec2_t *q[2];
    int i, tries;
    q[0] = start;
    q[1] = goal;
    for (i = 0; i < 2; ++i) {
        for (tries = 0; tries < 1000; ++tries) {
            q[i]->x = uniform(w, 0.5f, w->side - 0.5f);
            q[i]->y = uniform(w, 0.5f, w->side - 0.5f);
            if (vp_planner_check_position(p, *q[i], NULL) == VP_OK) {
                break;
            }
        }
        if (tries == 1000) {
            return 1;
        }
    }
    return 0;
}
