/*
 * vp_scenario.h — load a `voroplan-scenario/1` file (docs/scenario.md) into a plain struct.
 *
 * Host code: the obstacle arrays are allocated with malloc, sized by the file, and released by
 * vp_scenario_free. Every rule of docs/scenario.md is checked here, once, at the edge; a rejected file
 * produces one line naming the file and the field, e.g.
 *     maps/a.json: obstacles[1].circle.radius: must be > 0 (got -1)
 * Shapes are checked with the library's vp_obstacle_check (the geometry lives in lib/ only), and each
 * obstacle's inflated circle (circumscribed radius + robot.radius + robot.safety, summed as the planner
 * sums it) must lie within the coordinate range +-VP_COORD_MAX, as must robot.radius + robot.safety:
 *     maps/a.json: robot.safety: robot.radius + robot.safety = 30000.25 m is out of range (max 30000 m, ...)
 * Every string of the document, field names included, must be well-formed UTF-8 without an escaped NUL
 * (\u0000): JSON text is UTF-8, and a NUL would cut a C string short. Numbers in messages are written
 * in the shortest form that reads back as the value in the file (-30000.0000001, not -30000).
 *
 * Unknown fields are not an error (the format may grow); each is reported as a warning line on the
 * stream passed to vp_scenario_load (or not at all when it is NULL), so that a typo is visible.
 */
#ifndef VP_SCENARIO_H
#define VP_SCENARIO_H

#include <stddef.h>
#include <stdio.h>
#include "voroplan/voroplan.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VP_SCENARIO_FORMAT "voroplan-scenario/1"

/* Defaults of the optional fields (docs/scenario.md). */
#define VP_SCENARIO_DEFAULT_SAFETY 0.0
#define VP_SCENARIO_DEFAULT_SPEED 0.5
#define VP_SCENARIO_DEFAULT_RANGE 2.0
#define VP_SCENARIO_DEFAULT_FOV_DEG 360.0
/* model.tolerance when absent: how far a cover's circles may reach beyond the true shape (metres) */
#define VP_SCENARIO_DEFAULT_TOLERANCE 0.05

/* model.obstacles: how the planner is to replace each obstacle by circles. DEFAULT when the file does
 * not say (the planner's default: cover). vp_scenario_planner_cfg passes it and model.tolerance to the
 * planner (vp_planner_cfg_t model, tolerance); in the cover model a wall reaches the planner whole, as
 * VP_SHAPE_SEGMENT / VP_SHAPE_CAPSULE (vp_scenario_planner_obstacle), else as its pieces. */
typedef enum {
    VP_SCN_MODEL_DEFAULT = 0,
    VP_SCN_MODEL_CIRCUMSCRIBED = 1, /* "circumscribed": one circumscribed circle each (the paper's) */
    VP_SCN_MODEL_COVER = 2          /* "cover": k circles within model.tolerance of the true shape */
} vp_scn_model_t;

/* The shape an obstacle has in the file. */
typedef enum {
    VP_SCN_SHAPE_CIRCLE = 0,
    VP_SCN_SHAPE_POLYGON = 1,   /* convex polygon: one piece */
    VP_SCN_SHAPE_NONCONVEX = 2, /* simple non-convex polygon: its convex pieces */
    VP_SCN_SHAPE_SEGMENT = 3,   /* wall with flat ends: one piece, its rectangle (vp_segment_polygon) */
    VP_SCN_SHAPE_CAPSULE = 4    /* wall with round ends: three pieces, its rectangle and the two end discs */
} vp_scn_shape_t;

/* Where an entry of obst[] / unknown[] comes from. An obstacle of the file becomes one or more
 * entries (pieces), convex shapes the planner takes today; their union is the file's shape (a
 * segment's rectangle has its corners rounded as vp_segment_polygon says). The first piece keeps the
 * file's id; the others get ids no obstacle of the file uses (above the largest, or below the
 * smallest when there is no room above). */
typedef struct {
    int32_t file_id;     /* the id in the file */
    uint32_t file_index; /* its index in `obstacles` (or `unknown`) */
    uint8_t file_shape;  /* vp_scn_shape_t */
    uint8_t piece;       /* 0 for the first piece */
    vp_obstacle_t seg;   /* segment and capsule: the wall itself (vp_segment_obstacle), else zero */
} vp_scn_piece_t;

/* Why a load failed. */
typedef enum {
    VP_SCN_OK = 0,
    VP_SCN_INVALID = 1,  /* the file is not a valid scenario (message names the field) */
    VP_SCN_IO = 2,       /* the file could not be read (missing, unreadable, a directory) */
    VP_SCN_CAPACITY = 3, /* valid, but more obstacles than the library's VP_MAX_OBSTACLES */
    VP_SCN_NOMEM = 4     /* out of host memory */
} vp_scn_status_t;

#define VP_SCN_MSG_MAX 512

typedef struct {
    vp_scn_status_t status;
    char msg[VP_SCN_MSG_MAX]; /* one line, no trailing newline, starts with the file name */
} vp_scn_error_t;

typedef struct {
    char *name;         /* `name`, or the file's base name without ".json" when absent; never NULL */
    vp_vec2_t ws_min, ws_max;
    vp_real robot_radius, safety, speed;
    vp_real sensor_range, sensor_fov_deg;
    vp_vec2_t start, goal;
    vp_obstacle_t *obst; /* `obstacles` as pieces, n_obst entries (NULL when 0) */
    vp_scn_piece_t *obst_piece; /* n_obst entries: where each comes from (NULL in a struct a program
                                   filled itself: then each entry is an obstacle of its own) */
    size_t n_obst;
    vp_obstacle_t *unknown; /* `unknown` as pieces, n_unknown entries (NULL when 0) */
    vp_scn_piece_t *unknown_piece;
    size_t n_unknown;
    vp_scn_model_t model;   /* model.obstacles (see vp_scn_model_t) */
    vp_real tolerance;      /* model.tolerance, VP_SCENARIO_DEFAULT_TOLERANCE when absent */
} vp_scenario_t;

/* Read and validate the scenario file `path`. On success returns VP_SCN_OK and fills *scn (release it
 * with vp_scenario_free). On failure *scn is left empty (vp_scenario_free on it is harmless) and err
 * holds the status and the message. Warnings (unknown fields) go to `warn` if not NULL.
 * Capacity: the pieces of obstacles + unknown must not exceed VP_MAX_OBSTACLES (a simulation may add
 * them all). */
vp_scn_status_t vp_scenario_load(const char *path, vp_scenario_t *scn, vp_scn_error_t *err, FILE *warn);

/* The same from a buffer already in memory (len bytes, need not be NUL-terminated); `path` is only
 * used in the messages. */
vp_scn_status_t vp_scenario_parse(const char *path, const char *text, size_t len, vp_scenario_t *scn,
                                  vp_scn_error_t *err, FILE *warn);

/* Release what a load allocated and empty *scn. */
void vp_scenario_free(vp_scenario_t *scn);

/* Fill a planner configuration from the scenario (workspace, robot radius, safety, model, tolerance)
 * and `diagram`. */
void vp_scenario_planner_cfg(const vp_scenario_t *scn, vp_diagram_t diagram, vp_planner_cfg_t *cfg);

/* What the planner of configuration cfg is given for piece `ob` (its entry pm, may be NULL): in the
 * cover model of power mode a wall (segment, capsule) goes in whole as the VP_SHAPE_SEGMENT /
 * VP_SHAPE_CAPSULE obstacle pm->seg (the file's id) in place of its first piece, and its other pieces
 * not at all (false); otherwise the piece itself. Returns whether *out is to be added. */
bool vp_scenario_planner_obstacle(const vp_obstacle_t *ob, const vp_scn_piece_t *pm, const vp_planner_cfg_t *cfg,
                                  vp_obstacle_t *out);

/* Start planner p for the scenario and add its known obstacles (vp_scenario_planner_obstacle), then check start and goal against
 * the workspace and every obstacle (known through vp_planner_check_position, unknown through
 * vp_obstacle_distance). Returns VP_SCN_OK, VP_SCN_INVALID (message names the field, e.g.
 * `file: start: in collision with obstacle 3`) or VP_SCN_CAPACITY. The planner is not built. */
vp_scn_status_t vp_scenario_setup_planner(const char *path, const vp_scenario_t *scn, vp_diagram_t diagram,
                                          vp_planner_t *p, vp_scn_error_t *err);

#ifdef __cplusplus
}
#endif

#endif /* VP_SCENARIO_H */
