/*
 * fw_example — voroplan as robot firmware uses it, bare metal, no heap, no printf.
 *
 * A statically allocated planner gets the map the robot was given (a 20 m x 15 m floor, the map of
 * tests/data/default.json), builds it and plans from the robot's position to its goal. The robot
 * drives along the path; at the start of the first long leg its sensor reports an obstacle standing
 * in the middle of it; the obstacle is added to the built map (a local update: only the region around
 * it changes, no rebuild) and a new path planned from where the robot stands. The example checks that
 * the map was updated in place and that the new path keeps clear of the new obstacle, and prints both
 * paths. (The cost of each call at 64 obstacles is in the tools/budget report.)
 *
 * Output and exit go through fw_board.c (semihosting under QEMU); exit status 0 means every step did
 * what it should.
 */
#include "fw_board.h"

#include <voroplan/voroplan.h>

/* All the planner's memory, and the caller-owned path: nothing else is needed. */
static vp_planner_t g_planner;
static vp_path_t g_path;

/* ---- declarations ------------------------------------------------------------------------------ */

typedef struct {
    int32_t id;
    float x, y, r;      /* a circle when n == 0 */
    uint8_t n;          /* else a convex polygon of n vertices */
    float v[6][2];
} fw_shape_t;

static int load_map(void);
static int step(const char *what, vp_err_t err);
static void print_path(const char *name, const vp_path_t *path);
static float path_clearance(const vp_path_t *path, vp_vec2_t c);

/* The known map (metres). */
static const fw_shape_t k_map[] = {
    {1, 3.0f, 6.5f, 1.0f, 0, {{0}}},
    {2, 0, 0, 0, 4, {{7.5f, 1.5f}, {9.5f, 1.5f}, {9.5f, 3.5f}, {7.5f, 3.5f}}},
    {3, 6.5f, 11.5f, 1.1f, 0, {{0}}},
    {4, 0, 0, 0, 3, {{11.8f, 3.2f}, {14.4f, 3.0f}, {13.2f, 5.2f}}},
    {5, 17.0f, 6.5f, 1.2f, 0, {{0}}},
    {6, 0, 0, 0, 5, {{10.2f, 11.4f}, {11.8f, 11.4f}, {12.3f, 12.9f}, {11.0f, 13.8f}, {9.7f, 12.9f}}},
    {7, 2.5f, 12.5f, 0.8f, 0, {{0}}},
    {8, 0, 0, 0, 4, {{13.8f, 12.9f}, {15.5f, 12.9f}, {15.5f, 14.2f}, {13.8f, 14.2f}}},
    {9, 18.0f, 2.0f, 0.9f, 0, {{0}}},
    {10, 0, 0, 0, 6, {{5.3f, 2.0f}, {4.85f, 2.78f}, {3.95f, 2.78f}, {3.5f, 2.0f}, {3.95f, 1.22f}, {4.85f, 1.22f}}},
    {11, 0, 0, 0, 4, {{8.2f, 8.1f}, {9.9f, 8.3f}, {9.7f, 9.8f}, {8.4f, 9.6f}}},
    {12, 14.2f, 8.0f, 0.7f, 0, {{0}}},
};

#define DETECTED_ID 101
#define DETECTED_RADIUS 0.6f
/* The robot stands at the start of the leg: leave it room (2 x (radius + robot radius + safety)). */
#define LEG_MIN 2.5f

/* ---- main -------------------------------------------------------------------------------------- */

int main(void)
{
    vp_planner_cfg_t cfg;
    vp_plan_opts_t opts;
    vp_obstacle_t seen;
    vp_vec2_t start = {1.5f, 2.0f}, goal = {18.5f, 13.0f}, here, ahead;
    float clearance;
    vp_idx_t k;

    fw_puts("fw_example: voroplan on a bare-metal Cortex-M, sizeof(vp_planner_t) = ");
    fw_put_int((int32_t)sizeof(vp_planner_t));
    fw_puts(" bytes\n");

    vp_planner_cfg_default(&cfg);
    cfg.ws_min.x = 0.0f;
    cfg.ws_min.y = 0.0f;
    cfg.ws_max.x = 20.0f;
    cfg.ws_max.y = 15.0f;
    cfg.robot_radius = 0.25f;
    cfg.safety = 0.15f;
    /* the paper's model: the firmware capacities (64 generators) hold this map's circumscribed circles;
     * its cover at the default 0.05 m is 548 circles (docs/model.md) */
    cfg.model = VP_MODEL_CIRCUMSCRIBED;
    if (step("init", vp_planner_init(&g_planner, &cfg)) || load_map() ||
        step("build", vp_planner_build(&g_planner))) {
        return 1;
    }
    vp_plan_opts_default(&opts);
    if (step("plan", vp_planner_plan(&g_planner, start, goal, &opts, &g_path))) {
        return 1;
    }
    print_path("path", &g_path);

    /* The robot drives along the path; at the start of the first leg long enough for it, an obstacle
     * is seen standing in the middle of that leg. */
    for (k = 0; k + 1u < g_path.n; ++k) {
        float dx = g_path.pts[k + 1u].x - g_path.pts[k].x, dy = g_path.pts[k + 1u].y - g_path.pts[k].y;
        if (dx * dx + dy * dy > LEG_MIN * LEG_MIN) {
            break;
        }
    }
    if (k + 1u >= g_path.n) {
        fw_puts("fw_example: FAIL: no leg long enough for the detected obstacle\n");
        return 1;
    }
    here = g_path.pts[k];
    ahead.x = 0.5f * (g_path.pts[k].x + g_path.pts[k + 1u].x);
    ahead.y = 0.5f * (g_path.pts[k].y + g_path.pts[k + 1u].y);
    seen.id = DETECTED_ID;
    seen.shape = VP_SHAPE_CIRCLE;
    seen.n_verts = 0;
    seen.circle.c = ahead;
    seen.circle.r = DETECTED_RADIUS;
    for (k = 0; k < VP_MAX_POLY_VERTS; ++k) {
        seen.verts[k].x = 0.0f;
        seen.verts[k].y = 0.0f;
    }
    fw_puts("detected obstacle ");
    fw_put_int(DETECTED_ID);
    fw_puts(" at (");
    fw_put_fixed(ahead.x, 2);
    fw_puts(", ");
    fw_put_fixed(ahead.y, 2);
    fw_puts("), radius ");
    fw_put_fixed(DETECTED_RADIUS, 2);
    fw_puts(" m, old path clearance ");
    fw_put_fixed(path_clearance(&g_path, ahead), 2);
    fw_puts(" m\n");

    /* Add it to the built map (updated locally, it stays built) and replan from where the robot is. */
    if (step("add detected obstacle", vp_planner_add_obstacle(&g_planner, &seen))) {
        return 1;
    }
    fw_puts("map updated: ");
    fw_puts(g_planner.built ? "still built" : "NOT built");
    fw_puts(", local updates ");
    fw_put_int((int32_t)g_planner.updates_local);
    fw_puts(", full rebuilds ");
    fw_put_int((int32_t)g_planner.updates_rebuilt);
    fw_puts("\n");
    if (!g_planner.built || step("replan", vp_planner_plan(&g_planner, here, goal, &opts, &g_path))) {
        return 1;
    }
    print_path("new path", &g_path);
    clearance = path_clearance(&g_path, ahead);
    fw_puts("new path clearance from the detected obstacle's centre ");
    fw_put_fixed(clearance, 2);
    fw_puts(" m (needs > radius + robot radius = ");
    fw_put_fixed(DETECTED_RADIUS + cfg.robot_radius, 2);
    fw_puts(" m)\n");
    if (!(clearance > DETECTED_RADIUS + cfg.robot_radius)) {
        fw_puts("fw_example: FAIL: the new path runs into the detected obstacle\n");
        return 1;
    }
    fw_puts("fw_example: OK\n");
    return 0;
}

/* ---- helpers ----------------------------------------------------------------------------------- */

static int load_map(void)
{
    size_t i;
    uint8_t k;
    for (i = 0; i < sizeof k_map / sizeof k_map[0]; ++i) {
        const fw_shape_t *s = &k_map[i];
        vp_obstacle_t ob;
        ob.id = s->id;
        ob.n_verts = s->n;
        ob.shape = s->n == 0u ? VP_SHAPE_CIRCLE : VP_SHAPE_POLYGON;
        ob.circle.c.x = s->x;
        ob.circle.c.y = s->y;
        ob.circle.r = s->r;
        for (k = 0; k < VP_MAX_POLY_VERTS; ++k) {
            ob.verts[k].x = k < s->n ? s->v[k][0] : 0.0f;
            ob.verts[k].y = k < s->n ? s->v[k][1] : 0.0f;
        }
        if (step("add obstacle", vp_planner_add_obstacle(&g_planner, &ob))) {
            return 1;
        }
    }
    return 0;
}

/* Report a failed call; returns non-zero when err is not VP_OK. */
static int step(const char *what, vp_err_t err)
{
    if (err == VP_OK) {
        return 0;
    }
    fw_puts("fw_example: FAIL: ");
    fw_puts(what);
    fw_puts(": ");
    fw_puts(vp_strerror(err));
    fw_puts("\n");
    return 1;
}

static void print_path(const char *name, const vp_path_t *path)
{
    vp_idx_t i;
    fw_puts(name);
    fw_puts(": ");
    fw_put_int((int32_t)path->n);
    fw_puts(" points, ");
    fw_put_fixed(path->length, 2);
    fw_puts(" m (roadmap ");
    fw_put_fixed(path->length_raw, 2);
    fw_puts(" m):");
    for (i = 0; i < path->n; ++i) {
        fw_puts(" (");
        fw_put_fixed(path->pts[i].x, 2);
        fw_puts(", ");
        fw_put_fixed(path->pts[i].y, 2);
        fw_puts(")");
    }
    fw_puts("\n");
}

/* Smallest distance from c to the path's segments. */
static float path_clearance(const vp_path_t *path, vp_vec2_t c)
{
    float best = 1.0e30f, d;
    vp_idx_t i;
    for (i = 1; i < path->n; ++i) {
        d = vp_segment_point_distance(path->pts[i - 1u], path->pts[i], c);
        if (d < best) {
            best = d;
        }
    }
    return best;
}
