/*
 * vp_sim.h — the paper's Steps 1-6 in one process (host code): plan with the known obstacles, drive
 * along the path at robot.speed with a fixed time step, let a fake sensor detect the unknown obstacles,
 * give the planner each detected obstacle as its circumscribed circle, update the map, replan from
 * where the robot stands, go on until the goal is reached or no path remains.
 *
 * Three layers, usable on their own (a fake-sensor process needs the first two, not the planner loop):
 *   - sensor and clearance geometry: is an obstacle's true shape inside the sensor's sector, how far is
 *     a segment from a shape (vp_sim_geom.c);
 *   - the robot: a point moving along a polyline, heading = direction of the current segment
 *     (vp_sim_geom.c);
 *   - vp_sim_run: the loop over time steps with the planner in the same process, and its result
 *     (trajectory, detection events with measured update and replan times, every planned path)
 *     (vp_sim.c; its drawing: vp_sim_svg.c).
 *
 *     vp_sim_opts_t o;  vp_sim_result_t r;
 *     vp_sim_opts_default(&o);                       // dt 0.05 s, power diagram
 *     vp_sim_run("map.json", &scn, planner, &o, &r);  // planner: caller's (calloc'd: it is large)
 *     vp_sim_write_json(stdout, &scn, &o, &r);
 *     vp_sim_result_free(&r);
 *
 * Safety net: the loop never trusts a path. Before the robot drives a segment, the segment is checked
 * against the workspace (shrunk by robot.radius) and every obstacle the planner knows (known shapes and
 * detected circles); while it drives, every step is checked against the true shapes of the unknown
 * obstacles not detected yet (what the robot would bump into if the sensor missed it). A failure stops
 * the robot where it is, with status VP_SIM_ERROR or VP_SIM_COLLISION and a message.
 */
#ifndef VP_SIM_H
#define VP_SIM_H

#include <stdio.h>
#include "voroplan/voroplan.h"
#include "vp_scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VP_SIM_DEFAULT_DT 0.05     /* seconds per step */
#define VP_SIM_MAX_STEPS 20000000L /* a guard: more steps than this is VP_SIM_ERROR (dt too small) */

#define VP_SIM_GOAL_TOL 1e-6       /* metres: closer than this to the goal at the end of a path is the goal */
#define VP_SIM_CLEAR_TOL 1e-6      /* metres: clearance the safety net forgives (rounding of the planner) */

/* The message (after "FILE: obstacles: ") for vp_planner_build's VP_ERR_RANGE in voronoi mode: every inflated
 * circle passed the scenario's range check, so only the merge made a circle beyond VP_COORD_MAX (docs/model.md,
 * G4); invalid input for that mode (vp_plan exit 2), not an internal error. */
#define VP_MERGE_RANGE_MSG                                                                                      \
    "in voronoi mode overlapping inflated circles merge into their smallest enclosing circle, and a merged "    \
    "circle of this map lies beyond the planner's coordinate range of +-30000 m (each circle alone is within " \
    "it; --diagram power plans this map)"

/* ---- geometry -------------------------------------------------------------------------------- */

/* True when some point of ob's shape (circle or convex polygon) lies in the closed circular sector with
 * apex pos, radius range, opening fov_deg (0, 360] centred on heading (radians); 360 is the full disc.
 * Exact up to rounding: the shape meets the sector iff a vertex of one lies in the other or their
 * boundaries (two radii and the arc; the polygon's edges or the circle) meet. */
bool vp_sim_sector_sees(const vp_obstacle_t *ob, vp_vec2_t pos, double heading, double range, double fov_deg);

/* Distance from the segment [a, b] to ob's shape; 0 when they touch or overlap. */
double vp_sim_segment_distance(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b);

/* ---- the robot ------------------------------------------------------------------------------- */

/* A robot centre following a polyline (not owned: it must live while the robot follows it). */
typedef struct {
    const vp_vec2_t *pts;
    size_t n;
    size_t seg;     /* driving [pts[seg], pts[seg + 1]]; seg + 1 == n: at the end */
    vp_vec2_t pos;
    double heading; /* radians, direction of the current segment (kept over zero-length ones) */
} vp_sim_robot_t;

/* Follow pts[0..n) (n >= 1) from pts[0]. heading is kept when the polyline has no length. */
void vp_sim_robot_follow(vp_sim_robot_t *r, const vp_vec2_t *pts, size_t n, double heading);
/* True when the robot stands at the polyline's last point. */
bool vp_sim_robot_at_end(const vp_sim_robot_t *r);
/* Move at most d metres (d >= 0) along the current segment, never past its end. Arriving at the end
 * of the segment moves on to the next non-empty one (pos exactly the corner, heading the new
 * segment's). Returns the distance moved; *corner is set when the robot arrived at a corner (or at the
 * last point). */
double vp_sim_robot_move(vp_sim_robot_t *r, double d, bool *corner);

/* ---- the simulation -------------------------------------------------------------------------- */

typedef enum {
    VP_SIM_REACHED = 0,   /* at the goal */
    VP_SIM_NO_PATH = 1,   /* no path from the robot's position (initially or after a detection) */
    VP_SIM_INVALID = 2,   /* the scenario is rejected (message names the file and the field) */
    VP_SIM_CAPACITY = 3,  /* a planner capacity was exceeded */
    VP_SIM_ERROR = 4,     /* internal: a planner error, a path the safety net refused, out of memory */
    VP_SIM_COLLISION = 5  /* the robot would touch an unknown obstacle the sensor never saw */
} vp_sim_status_t;

typedef struct {
    double dt;               /* seconds per step, > 0 */
    vp_diagram_t diagram;
    vp_plan_opts_t plan;     /* options of every plan (default: vp_plan_opts_default, the shortest path) */
} vp_sim_opts_t;

/* One detection: the robot stopped at `at`, the planner got the circle, the map was updated and a
 * new path planned from `at`. */
typedef struct {
    double t;               /* simulated seconds */
    int32_t id;             /* the unknown obstacle's id */
    size_t unknown_index;   /* its index in scn->unknown */
    vp_vec2_t at;           /* robot centre at the detection */
    double heading;         /* robot heading at the detection (radians) */
    vp_circle_t circle;     /* what the planner was given: the shape's circumscribed circle */
    double clearance;       /* distance from `at` to that circle minus robot.radius (< safety: inside the
                               inflated circle) */
    double update_us;       /* wall clock (CLOCK_MONOTONIC) of the map update: add, and a build if the
                               planner was no longer built after the add */
    double replan_us;       /* wall clock of the replan from `at` */
    bool rebuilt;           /* the update needed a full vp_planner_build */
    vp_err_t replan;        /* VP_OK, or why the replan gave no path */
    size_t path;            /* index in paths[] of the new path, when replan == VP_OK */
} vp_sim_event_t;

typedef struct {
    vp_vec2_t *pts;
    size_t n;
    double length;
    vp_vec2_t from;         /* where it was planned from */
} vp_sim_path_t;

typedef struct {
    vp_sim_status_t status;
    char msg[VP_SCN_MSG_MAX];     /* why, when status is not VP_SIM_REACHED */
    double t;                     /* simulated seconds at the end */
    long steps;
    vp_vec2_t *traj;              /* the points the robot passed: start, corners, stop points, end */
    size_t n_traj, cap_traj;
    double length;                /* of traj */
    vp_sim_event_t *events;
    size_t n_events, cap_events;
    vp_sim_path_t *paths;         /* every path planned, the first from start; the last one is followed
                                     at the end (unless the last replan gave no path) */
    size_t n_paths, cap_paths;
    bool *detected;               /* per scn->unknown */
    size_t n_unknown;
    double plan_us;               /* the initial build + plan */
    double build_us;
    size_t replans;               /* replans after a detection (successful or not) */
    vp_vec2_t end;                /* where the robot stands at the end */
} vp_sim_result_t;

void vp_sim_opts_default(vp_sim_opts_t *o);

/* Run the simulation of scenario scn (loaded from `file`, used in messages) with planner p (caller's
 * storage; it is initialised here and holds the final map afterwards, for drawing). Fills r (release
 * with vp_sim_result_free, also after a failure) and returns r->status. */
vp_sim_status_t vp_sim_run(const char *file, const vp_scenario_t *scn, vp_planner_t *p, const vp_sim_opts_t *o,
                           vp_sim_result_t *r);

void vp_sim_result_free(vp_sim_result_t *r);

/* "reached", "no_path", "invalid", "capacity", "error", "collision". */
const char *vp_sim_status_name(vp_sim_status_t st);

/* The result as one line of JSON (see vp_plan sim --help). */
void vp_sim_write_json(FILE *f, const vp_scenario_t *scn, const vp_sim_opts_t *o, const vp_sim_result_t *r);

/* Draw the run as the paper's Figures 3-5 do: known obstacles, detected ones (true shape and the circle
 * given to the planner), the ones never seen, the old paths (dashed), the stop points with the sensor
 * sector, the diagram after the last update with its inflated circles, the last path, the driven
 * trajectory, B and E. p is the planner after vp_sim_run. Returns 0, -1 on a write error. */
int vp_sim_write_svg(FILE *f, const vp_scenario_t *scn, const vp_planner_t *p, const vp_sim_opts_t *o,
                     const vp_sim_result_t *r);

#ifdef __cplusplus
}
#endif

#endif /* VP_SIM_H */
