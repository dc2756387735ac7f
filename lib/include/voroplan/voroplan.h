/*
 * voroplan.h — Voronoi-diagram path planning for mobile robots, in static memory.
 * The only header a user includes.
 *
 * Obstacles (circles, convex polygons) are replaced by their circumscribed circles inflated by the robot
 * radius plus a safety margin. The circle centres generate a Voronoi diagram — the paper's (voronoi
 * mode, overlapping circles merged) or the power diagram of the circles (power mode, the default, no
 * merging, complete) — built incrementally from a Delaunay / regular triangulation with exact
 * predicates. Its free edges, closed by the free parts of the workspace boundary, form the roadmap;
 * start and goal are joined to it and Dijkstra runs over an integer-indexed adjacency matrix.
 *
 * Usage:
 *
 *     static vp_planner_t planner;               // all memory: sizeof(vp_planner_t), see vp_config.h
 *     vp_planner_cfg_t cfg;
 *     vp_planner_cfg_default(&cfg);
 *     cfg.ws_min = (vp_vec2_t){0, 0}; cfg.ws_max = (vp_vec2_t){20, 15};
 *     cfg.robot_radius = 0.25f; cfg.safety = 0.15f;
 *     if (vp_planner_init(&planner, &cfg) != VP_OK) { ... }
 *     vp_obstacle_t ob = { .id = 1, .shape = VP_SHAPE_CIRCLE, .circle = {{6, 3}, 1.2f} };
 *     if (vp_planner_add_obstacle(&planner, &ob) != VP_OK) { ... }
 *     if (vp_planner_build(&planner) != VP_OK) { ... }
 *     static vp_path_t path;
 *     vp_plan_opts_t opts;
 *     vp_plan_opts_default(&opts);
 *     vp_err_t err = vp_planner_plan(&planner, (vp_vec2_t){1, 7.5f}, (vp_vec2_t){19, 7.5f}, &opts, &path);
 *     // err == VP_OK: path.pts[0..path.n) from start to goal, path.length metres
 *
 * Threading: a planner is not shared between threads without a lock. Nothing here allocates, does I/O
 * or keeps pointers to caller data after a call returns.
 */
#ifndef VOROPLAN_H
#define VOROPLAN_H

#include "vp_types.h"
#include "vp_predicates.h"
#include "vp_circles.h"
#include "vp_cover.h"
#include "vp_triangulation.h"
#include "vp_search.h"
#include "vp_roadmap.h"
#include "vp_path.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Slots of the obstacle id table. RAM: VP_ID_SLOTS * I */
#define VP_ID_SLOTS (2 * VP_MAX_OBSTACLES + 1)

/* every obstacle has at least one generator (power mode: k, its cover's circles) */
VP_STATIC_ASSERT(VP_MAX_GENERATORS >= VP_MAX_OBSTACLES, generators_hold_obstacles);

typedef enum {
    VP_DIAGRAM_POWER = 0,  /* power diagram of the inflated circles (default): no merging, complete */
    VP_DIAGRAM_VORONOI = 1 /* the paper: Voronoi diagram of the centres of merged inflated circles */
} vp_diagram_t;

/* vp_search_kind_t (which Dijkstra) is in vp_search.h. */

/* How an obstacle becomes circles (the obstacle model). */
typedef enum {
    VP_MODEL_COVER = 0,        /* power mode default: the k circles of vp_cover (vp_cover.h) whose union
                                  contains the true shape and lies within cfg.tolerance of it; a compact
                                  shape stays one circle, a wall becomes a row of small ones */
    VP_MODEL_CIRCUMSCRIBED = 1 /* the paper: one circumscribed circle per obstacle */
} vp_model_t;

typedef struct {
    vp_vec2_t ws_min, ws_max; /* workspace rectangle, ws_min < ws_max on both axes */
    vp_real robot_radius;     /* > 0 */
    vp_real safety;           /* >= 0: the paper's minimum safe distance */
    vp_diagram_t diagram;
    vp_model_t model;         /* power mode only: voronoi mode always uses VP_MODEL_CIRCUMSCRIBED (its
                                 merge of overlapping circles would merge a cover back into one circle) */
    vp_real tolerance;        /* cover model: how far the circles may reach beyond the true shape, metres,
                                 > 0 (default 0.05); finite and >= 0 otherwise (unused) */
} vp_planner_cfg_t;

typedef enum {
    VP_PATH_SHORTEST = 0, /* the exact shortest path in the model: tangents and arcs (vp_path.h), default */
    VP_PATH_SHORTCUT = 1, /* the roadmap path, string-pulled against the inflated circles */
    VP_PATH_ROADMAP = 2   /* the paper's path: Dijkstra on the Voronoi roadmap, as it is */
} vp_path_kind_t;

typedef struct {
    vp_search_kind_t search; /* which Dijkstra gives the roadmap path (both give the same one) */
    bool shortcut;           /* false: the roadmap path whatever `path` says (the older switch) */
    bool count_both;         /* also run the other Dijkstra on the same matrix, for its counter;
                                with path = shortest: run the roadmap search too, for its counters */
    vp_path_kind_t path;     /* which path (default VP_PATH_SHORTEST; VP_PATH_SHORTCUT and
                                VP_PATH_ROADMAP give the paper's roadmap path) */
    vp_real max_dev;         /* shortest: largest distance of the polyline from the true arcs, > 0 (0.01 m) */
    vp_real clearance;       /* shortest: preferred extra distance from every inflated circle, >= 0 (0):
                                kept where the map allows it, else the path falls back to none */
} vp_plan_opts_t;

/* A planned path, owned by the caller. */
typedef struct {
    vp_vec2_t pts[VP_MAX_PATH]; /* start first, goal last */
    vp_idx_t n;
    vp_real length;           /* of pts (after the shortcut pass, when asked for) */
    vp_real length_raw;       /* along the roadmap, before shortcutting */
    vp_idx_t n_raw;           /* points of the roadmap path */
    vp_idx_t path_points;     /* points in the matrix the search ran on (roadmap + start, goal, midpoints) */
    uint32_t evals_classical; /* d(t)+W(t,v) evaluations of the classical search, 0 if not run */
    uint32_t evals_improved;  /* same for the improved search, 0 if not run */
    vp_path_kind_t kind;      /* the path pts holds */
    vp_real length_exact;     /* shortest: the exact length, arcs as arcs (<= length); else = length */
    bool roadmap_run;         /* the roadmap search ran (its counters, n_raw, length_raw are set) */
    bool clearance_fallback;  /* a clearance was asked for and the map did not allow it: none kept */
} vp_path_t;

/* Temporaries of one plan: start, goal and up to 8 links (two joins of each end, and one more of each
 * when the roadmap holds no path at first: vp_planner.c, plan_roadmap), each link a point, a join edge
 * and the two halves of the edge it splits. */
#define VP_PLAN_TMP_PTS 10u
#define VP_PLAN_TMP_EDGES 24u
#define VP_PLAN_TMP_SPLITS 8u

/* The workspace of a plan's searches, which never run at once (issue 9: one memory for both, and for
 * the scratch of map changes, vp_plan_upd_t): the roadmap's Dijkstra and the route it gives
 * (plan_roadmap), or the shortest-path search (plan_shortest). vp_planner_t.ws_user says which one used
 * it last (VP_WS_NONE after a map change); the other makes its part ready again before it starts
 * (vp_search_init, O(1), then the first search clears the marks of the points in use once;
 * vp_path_init, O(1)). */
typedef struct {
    vp_search_t search;
    vp_idx_t route[VP_MAX_POINTS];
} vp_plan_road_t;

/* The scratch of one map change (add, remove, build), in the same memory: a change never runs during a
 * plan, and nothing in it outlives the call. */
typedef struct {
    vp_circle_t merged[VP_MAX_GENERATORS]; /* voronoi mode: the merged circles; power mode: the circles
                                              of the obstacle being added (its cover) */
#ifndef VP_NO_VORONOI_MODE
    /* voronoi-mode update: the obstacles to merge again, their circles and groups, the generators that
     * leave and come, the search queue */
    vp_idx_t mobst[VP_MAX_OBSTACLES];
    vp_circle_t mcirc[VP_MAX_OBSTACLES];
    vp_idx_t mgroup[VP_MAX_OBSTACLES];
    vp_idx_t gone[VP_MAX_GENERATORS], born[VP_MAX_GENERATORS];
    vp_idx_t scratch[2 * VP_MAX_OBSTACLES];
#endif
} vp_plan_upd_t;

typedef union {
    vp_plan_road_t road;
    vp_path_ws_t path;
    vp_plan_upd_t upd;
} vp_plan_ws_t;

enum { VP_WS_NONE = 0, VP_WS_ROAD = 1, VP_WS_PATH = 2 };

/* One planner: every byte it uses. Fields are readable (the apps draw from them); change them only
 * through the functions below. */
typedef struct {
    vp_planner_cfg_t cfg;
    bool built;
    vp_obstacle_t obst[VP_MAX_OBSTACLES]; /* [0, n_obst), in no particular order after removals */
    vp_idx_t n_obst;
    vp_circle_t ocirc[VP_MAX_OBSTACLES];  /* circumscribed circle of each obstacle (not inflated) */
    vp_idx_t obst_gen[VP_MAX_OBSTACLES];  /* generator that holds each obstacle (power mode: the first
                                             of its k generators, the others through gen_next) */
    vp_idx_t id_slot[VP_ID_SLOTS];        /* obstacle id -> index, open addressing, VP_NONE empty */
    uint32_t n_id_slots;                  /* slots in use: grows with the obstacles (rehashed from obst) */
    vp_gen_t gen[VP_MAX_GENERATORS];      /* slots [0, n_gen); a free one is UNUSED in the triangulation */
    vp_idx_t gen_obst[VP_MAX_GENERATORS]; /* power mode: the obstacle of each generator */
    vp_idx_t gen_next[VP_MAX_GENERATORS]; /* a free slot: the next free one; power mode, a slot in use:
                                             the next generator of the same obstacle (VP_NONE: last) */
    vp_idx_t n_gen, gen_free;
    vp_idx_t gen_first[VP_MAX_GENERATORS]; /* first obstacle a generator holds (list through obst_next;
                                              power mode: its one obstacle, obst_next VP_NONE) */
    vp_idx_t obst_next[VP_MAX_OBSTACLES];
#ifndef VP_NO_VORONOI_MODE
    vp_real rmax;                          /* at least every inflated radius (voronoi-mode searches) */
    vp_circle_t gmerged[VP_MAX_GENERATORS]; /* each generator's merged circle (not inflated) as
                                               vp_merge_circles made it: a local update joins a generator
                                               by the merge's own rule on it (fuzz G51) */
    uint32_t gseen[VP_MAX_GENERATORS];     /* voronoi-mode update: generators seen by the search */
    uint32_t gseen_stamp;
#endif
    vp_triangulation_t tri;
    vp_roadmap_t rm;
    vp_plan_ws_t ws;                       /* the searches of a plan (ws.road or ws.path), a change's ws.upd */
    uint8_t ws_user;                       /* VP_WS_*: which part of ws holds its state */
    vp_idx_t tmp_pts[VP_PLAN_TMP_PTS], tmp_edges[VP_PLAN_TMP_EDGES]; /* temporaries of the running plan,
                                                                       * in the order taken */
    vp_idx_t n_tmp_pts, n_tmp_edges;
    vp_idx_t base_pts, base_edges; /* roadmap slots when the running plan started */
    uint32_t updates_local, updates_rebuilt; /* map updates done locally / by a full build */
} vp_planner_t;

/* Fill cfg with defaults: workspace [0,10]^2, robot radius 0.25, safety 0, power diagram, cover model
 * with tolerance 0.05 m. */
void vp_planner_cfg_default(vp_planner_cfg_t *cfg);
/* Fill opts with defaults: shortest path (max_dev 0.01, clearance 0), improved search, shortcut on,
 * count_both off. */
void vp_plan_opts_default(vp_plan_opts_t *opts);

/* Start an empty planner with cfg (copied). Returns VP_OK, VP_ERR_INVALID (a value not finite, an
 * inverted workspace, radius <= 0, safety < 0, unknown diagram or model, tolerance < 0 or, in the cover
 * model of power mode, <= 0, workspace not wider than the robot),
 * VP_ERR_RANGE (beyond VP_COORD_MAX). On error the planner is left empty but usable after a new init. */
vp_err_t vp_planner_init(vp_planner_t *p, const vp_planner_cfg_t *cfg) VP_CHECK_RESULT;

/* Add an obstacle (copied). Returns VP_OK, VP_ERR_INVALID / VP_ERR_RANGE (see vp_obstacle_check;
 * voronoi mode, built map: also a merged circle beyond VP_COORD_MAX, as vp_planner_build would say),
 * VP_ERR_DUPLICATE (id in use), VP_ERR_CAPACITY (VP_MAX_OBSTACLES, or the map has no room for the
 * change). On error nothing changes (the map is the same as before, its points and edges perhaps in
 * other slots).
 * Before the first build this only records the obstacle (its cover is made by the build). On a built map
 * it updates the map locally, at a cost proportional to the changed region (O(1) expected for a small
 * obstacle): power mode — the obstacle's k circles (its cover, or its circumscribed circle) go into the
 * triangulation (only the triangles in conflict with them change) and the roadmap's Voronoi edges,
 * vertices and boundary pieces of that region are replaced, once for the k circles; cost O(k) covering
 * (vp_cover) plus O(k + region); VP_ERR_CAPACITY when the k circles do not fit VP_MAX_GENERATORS (or
 * the triangulation, roadmap) — nothing changes then (a shape whose cover vp_cover refuses as out of
 * range for the tolerance, kilometres across, stands as its circumscribed circle);
 * voronoi mode — the circles the new one overlaps are found by a search around it, merged with it
 * (repeating while the merged circle overlaps more), leave the triangulation, the merged circles enter
 * it, and the roadmap of the cells involved (and of cells that big circles reach) is re-made.
 * The map stays built and equals a full build from the resulting obstacles. */
vp_err_t vp_planner_add_obstacle(vp_planner_t *p, const vp_obstacle_t *ob) VP_CHECK_RESULT;

/* Remove the obstacle with this id (a retracted detection), updating a built map as add does
 * (power mode: its k generators leave the triangulation, hidden circles they covered come back, the
 * region of their cells is re-made once). Returns VP_OK, VP_ERR_NOT_FOUND, VP_ERR_CAPACITY (the map had no room for
 * the change: nothing changed), VP_ERR_RANGE (voronoi mode: a merged circle beyond VP_COORD_MAX;
 * nothing changed). */
vp_err_t vp_planner_remove_obstacle(vp_planner_t *p, int32_t id) VP_CHECK_RESULT;

/* Build circles, diagram and roadmap from the obstacles added so far. Returns VP_OK, VP_ERR_CAPACITY
 * (generators — the cover model needs k per obstacle —, triangles, points, edges; the planner is then not
 * built), VP_ERR_RANGE (a circle beyond VP_COORD_MAX), VP_ERR_INTERNAL.
 * Cost: O(n log n) expected for n obstacles (plus the voronoi-mode merge), stack < 1 KiB. */
vp_err_t vp_planner_build(vp_planner_t *p) VP_CHECK_RESULT;

/* Plan from start to goal on the built map. opts->path = VP_PATH_SHORTEST: the exact
 * shortest path in the model (vp_path.h) around the inflated circles the planner holds (power mode: the
 * generators, centres as snapped to the predicate grid, radii grown to still contain the true inflated
 * circle; voronoi mode: the merged circles and every obstacle's own inflated circle), inside the
 * workspace shrunk by the robot radius; arcs as polyline vertices outside the circles within
 * opts->max_dev; with opts->clearance > 0 the circles grow by it first, and when that leaves no path the
 * plan falls back to none (out->clearance_fallback). With count_both the roadmap search runs as well
 * (its counters, n_raw, length_raw). Cost: per node reached the circles near it (vp_path.c, "Locality"),
 * no roadmap search by default. This is the default.
 * Otherwise (VP_PATH_SHORTCUT / VP_PATH_ROADMAP, or shortcut false) the roadmap path: start and goal
 * join the roadmap (voronoi mode: the nearest
 * Voronoi vertex or edge midpoint reachable by a free segment; power mode: straight away from the
 * centre of the circle whose cell holds them, to the cell boundary, a segment that cannot collide).
 * Returns VP_OK (out filled), VP_ERR_STATE (not built), VP_ERR_INVALID (not finite), VP_ERR_OUTSIDE,
 * VP_ERR_COLLISION (start or goal closer than the robot radius to a shape), VP_ERR_NO_PATH,
 * VP_ERR_CAPACITY. The built map is unchanged by a plan, whatever it returns. */
vp_err_t vp_planner_plan(vp_planner_t *p, vp_vec2_t start, vp_vec2_t goal, const vp_plan_opts_t *opts,
                         vp_path_t *out) VP_CHECK_RESULT;

/* Check a robot position against the workspace and the obstacles added so far (built or not):
 * VP_OK, VP_ERR_INVALID (not finite), VP_ERR_OUTSIDE (outside the workspace shrunk by the robot radius),
 * VP_ERR_COLLISION (closer than the robot radius to an obstacle's shape; *obstacle_id, if not NULL, is
 * set to that obstacle's id). Cost: O(obstacles). */
vp_err_t vp_planner_check_position(const vp_planner_t *p, vp_vec2_t q, int32_t *obstacle_id) VP_CHECK_RESULT;

/* The index of the obstacle with this id, or VP_NONE. Cost: O(1) expected (a hash of the ids). */
vp_idx_t vp_planner_find_obstacle(const vp_planner_t *p, int32_t id);

#ifdef __cplusplus
}
#endif

#endif /* VOROPLAN_H */
