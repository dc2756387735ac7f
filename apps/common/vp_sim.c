/* vp_sim.c: see vp_sim.h */
#define _POSIX_C_SOURCE 200809L /* clock_gettime with -std=c99 */
#include "vp_sim.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vp_json_out.h"

/* ---- declarations ---------------------------------------------------------------------------- */

typedef struct {
    const char *file;
    const vp_scenario_t *scn;
    vp_planner_t *p;
    const vp_sim_opts_t *o;
    vp_sim_result_t *r;
    vp_path_t *path;      /* scratch for the planner's answers */
    vp_sim_robot_t robot;
    size_t checked;       /* the segment of the current path the safety net has passed, (size_t)-1: none */
} sim_t;

static double distance(vp_vec2_t a, vp_vec2_t b);
static double now_us(void);
static bool push_point(vp_sim_result_t *r, vp_vec2_t q);
static bool push_path(vp_sim_result_t *r, const vp_path_t *path, vp_vec2_t from);
static vp_sim_event_t *push_event(vp_sim_result_t *r);
#if defined(__GNUC__) || defined(__clang__)
__attribute__((format(printf, 3, 4)))
#endif
static vp_sim_status_t fail(vp_sim_result_t *r, vp_sim_status_t st, const char *fmt, ...);
static vp_sim_status_t plan_status(vp_err_t e);

static bool check_segment(sim_t *s);
static bool check_world(sim_t *s, vp_vec2_t a);
static vp_sim_status_t detect(sim_t *s, size_t i, double t);
static vp_sim_status_t start(sim_t *s);
static vp_sim_status_t step(sim_t *s, bool *done);
static void write_points(FILE *f, const vp_vec2_t *pts, size_t n);
static void write_ids(FILE *f, const vp_scenario_t *scn, const vp_sim_result_t *r, bool detected);

/* ---- helpers --------------------------------------------------------------------------------- */

static double distance(vp_vec2_t a, vp_vec2_t b)
{
    return hypot((double)a.x - (double)b.x, (double)a.y - (double)b.y);
}

/* ---- result storage -------------------------------------------------------------------------- */

static double now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e6 + (double)ts.tv_nsec / 1e3;
}

static bool push_point(vp_sim_result_t *r, vp_vec2_t q)
{
    if (r->n_traj > 0) {
        vp_vec2_t last = r->traj[r->n_traj - 1u];
        if (last.x == q.x && last.y == q.y) {
            return true;
        }
    }
    if (r->n_traj == r->cap_traj) {
        size_t cap = r->cap_traj == 0 ? 64 : 2 * r->cap_traj;
        vp_vec2_t *t = realloc(r->traj, cap * sizeof *t);
        if (t == NULL) {
            return false;
        }
        r->traj = t;
        r->cap_traj = cap;
    }
    r->traj[r->n_traj++] = q;
    return true;
}

static bool push_path(vp_sim_result_t *r, const vp_path_t *path, vp_vec2_t from)
{
    vp_sim_path_t *sp;
    if (r->n_paths == r->cap_paths) {
        size_t cap = r->cap_paths == 0 ? 4 : 2 * r->cap_paths;
        vp_sim_path_t *t = realloc(r->paths, cap * sizeof *t);
        if (t == NULL) {
            return false;
        }
        r->paths = t;
        r->cap_paths = cap;
    }
    sp = &r->paths[r->n_paths];
    sp->pts = malloc((path->n > 0 ? path->n : 1u) * sizeof *sp->pts);
    if (sp->pts == NULL) {
        return false;
    }
    memcpy(sp->pts, path->pts, path->n * sizeof *sp->pts);
    sp->n = path->n;
    sp->length = (double)path->length;
    sp->from = from;
    /* the path starts where the robot stands, exactly */
    if (sp->n > 0) {
        sp->pts[0] = from;
    }
    r->n_paths++;
    return true;
}

static vp_sim_event_t *push_event(vp_sim_result_t *r)
{
    if (r->n_events == r->cap_events) {
        size_t cap = r->cap_events == 0 ? 4 : 2 * r->cap_events;
        vp_sim_event_t *t = realloc(r->events, cap * sizeof *t);
        if (t == NULL) {
            return NULL;
        }
        r->events = t;
        r->cap_events = cap;
    }
    memset(&r->events[r->n_events], 0, sizeof r->events[0]);
    return &r->events[r->n_events++];
}

static vp_sim_status_t fail(vp_sim_result_t *r, vp_sim_status_t st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->msg, sizeof r->msg, fmt, ap);
    va_end(ap);
    r->status = st;
    return st;
}

/* the status of a plan error other than VP_OK */
static vp_sim_status_t plan_status(vp_err_t e)
{
    switch (e) {
    case VP_ERR_NO_PATH:
    case VP_ERR_COLLISION: return VP_SIM_NO_PATH;
    case VP_ERR_CAPACITY: return VP_SIM_CAPACITY;
    default: return VP_SIM_ERROR;
    }
}

/* ---- the loop -------------------------------------------------------------------------------- */


/* The safety net: the segment the robot is about to drive, against the workspace and every obstacle
 * the planner knows. */
static bool check_segment(sim_t *s)
{
    const vp_sim_robot_t *rb = &s->robot;
    const vp_scenario_t *scn = s->scn;
    vp_vec2_t a = rb->pos, b = rb->pts[rb->seg + 1u];
    double rad = (double)scn->robot_radius, tol = VP_SIM_CLEAR_TOL;
    vp_vec2_t ends[2];
    ends[0] = a;
    ends[1] = b;
    for (int k = 0; k < 2; k++) {
        if ((double)ends[k].x < (double)scn->ws_min.x + rad - tol || (double)ends[k].x > (double)scn->ws_max.x - rad + tol ||
            (double)ends[k].y < (double)scn->ws_min.y + rad - tol || (double)ends[k].y > (double)scn->ws_max.y - rad + tol) {
            fail(s->r, VP_SIM_ERROR,
                 "%s: safety net: path %zu, segment %zu to [%.9g, %.9g] leaves the workspace shrunk by robot.radius; "
                 "not driven",
                 s->file, s->r->n_paths - 1u, rb->seg, (double)b.x, (double)b.y);
            return false;
        }
    }
    for (vp_idx_t i = 0; i < s->p->n_obst; i++) {
        double d = vp_sim_segment_distance(&s->p->obst[i], a, b);
        if (d < rad - tol) {
            fail(s->r, VP_SIM_ERROR,
                 "%s: safety net: path %zu, segment %zu [%.9g, %.9g]-[%.9g, %.9g] passes %.9g m from obstacle %ld, "
                 "less than robot.radius %.9g; not driven",
                 s->file, s->r->n_paths - 1u, rb->seg, (double)a.x, (double)a.y, (double)b.x, (double)b.y, d,
                 (long)s->p->obst[i].id, rad);
            return false;
        }
    }
    s->checked = rb->seg;
    return true;
}

/* The world: the robot moved from a to its position; it must not have touched an unknown obstacle the
 * sensor has not reported. */
static bool check_world(sim_t *s, vp_vec2_t a)
{
    const vp_scenario_t *scn = s->scn;
    for (size_t i = 0; i < scn->n_unknown; i++) {
        double d;
        if (s->r->detected[i]) {
            continue;
        }
        d = vp_sim_segment_distance(&scn->unknown[i], a, s->robot.pos);
        if (d < (double)scn->robot_radius - VP_SIM_CLEAR_TOL) {
            fail(s->r, VP_SIM_COLLISION,
                 "%s: the robot moving from [%.9g, %.9g] to [%.9g, %.9g] would touch unknown obstacle %ld, which "
                 "the sensor has not seen (range %.9g m, field of view %.9g deg); stopped",
                 s->file, (double)a.x, (double)a.y, (double)s->robot.pos.x, (double)s->robot.pos.y,
                 (long)scn->unknown[i].id, (double)scn->sensor_range, (double)scn->sensor_fov_deg);
            return false;
        }
    }
    return true;
}

/* The unknown obstacle i is detected: stop, give the planner its circle, update, replan from here. */
static vp_sim_status_t detect(sim_t *s, size_t i, double t)
{
    vp_sim_result_t *r = s->r;
    const vp_scenario_t *scn = s->scn;
    vp_vec2_t at = s->robot.pos;
    vp_obstacle_t ob;
    vp_sim_event_t *ev;
    vp_err_t e;
    double t0, t1;

    r->detected[i] = true;
    if (!push_point(r, at) || (ev = push_event(r)) == NULL) {
        return fail(r, VP_SIM_ERROR, "%s: out of memory", s->file);
    }
    ev->t = t;
    ev->id = scn->unknown[i].id;
    ev->unknown_index = i;
    ev->at = at;
    ev->heading = s->robot.heading;
    ev->circle = vp_obstacle_circle(&scn->unknown[i]);
    ev->clearance = distance(at, ev->circle.c) - (double)ev->circle.r - (double)scn->robot_radius;

    /* what the paper's robot gives the planner: the circumscribed circle, with the obstacle's id; in the
     * cover model (power mode) the true shape, a wall whole (vp_scenario_planner_obstacle: the first of
     * its pieces seen adds it, with the file's id) */
    memset(&ob, 0, sizeof ob);
    ob.id = scn->unknown[i].id;
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle = ev->circle;
    if (s->p->cfg.diagram == VP_DIAGRAM_POWER && s->p->cfg.model == VP_MODEL_COVER) {
        const vp_scn_piece_t *pm = scn->unknown_piece != NULL ? &scn->unknown_piece[i] : NULL;
        if (pm != NULL && (pm->file_shape == VP_SCN_SHAPE_SEGMENT || pm->file_shape == VP_SCN_SHAPE_CAPSULE)) {
            ob = pm->seg; /* pm->seg.id: the file's id */
        } else {
            ob = scn->unknown[i];
        }
    }

    t0 = now_us();
    e = vp_planner_find_obstacle(s->p, ob.id) != VP_NONE ? VP_OK : vp_planner_add_obstacle(s->p, &ob);
    if (e == VP_OK && !s->p->built) {
        /* a planner without local updates: rebuild */
        ev->rebuilt = true;
        e = vp_planner_build(s->p);
    }
    t1 = now_us();
    ev->update_us = t1 - t0;
    if (e != VP_OK) {
        ev->replan = e;
        return fail(r, e == VP_ERR_CAPACITY ? VP_SIM_CAPACITY : VP_SIM_ERROR,
                    "%s: adding detected obstacle %ld to the map: %s", s->file, (long)ob.id, vp_strerror(e));
    }
    r->replans++;
    e = vp_planner_plan(s->p, at, scn->goal, &s->o->plan, s->path);
    if (e == VP_ERR_STATE) {
        double t2 = now_us(), t3;
        ev->rebuilt = true;
        e = vp_planner_build(s->p);
        t3 = now_us();
        ev->update_us += t3 - t2;
        t1 = t3;
        if (e == VP_OK) {
            e = vp_planner_plan(s->p, at, scn->goal, &s->o->plan, s->path);
        }
    }
    ev->replan_us = now_us() - t1;
    ev->replan = e;
    if (e == VP_ERR_COLLISION) {
        return fail(r, VP_SIM_NO_PATH,
                    "%s: the robot at [%.9g, %.9g] is closer than robot.radius to the circumscribed circle of "
                    "detected obstacle %ld (t = %.3f s): in the circle model it cannot move",
                    s->file, (double)at.x, (double)at.y, (long)ob.id, t);
    }
    if (e != VP_OK) {
        return fail(r, plan_status(e), "%s: no path from [%.9g, %.9g] to the goal after detecting obstacle %ld "
                    "(t = %.3f s): %s", s->file, (double)at.x, (double)at.y, (long)ob.id, t, vp_strerror(e));
    }
    ev->path = r->n_paths;
    if (!push_path(r, s->path, at)) {
        return fail(r, VP_SIM_ERROR, "%s: out of memory", s->file);
    }
    vp_sim_robot_follow(&s->robot, r->paths[r->n_paths - 1u].pts, r->paths[r->n_paths - 1u].n, s->robot.heading);
    s->checked = (size_t)-1;
    return VP_SIM_REACHED;
}

/* Steps 1-2: the planner, the known map, the first path. */
static vp_sim_status_t start(sim_t *s)
{
    vp_sim_result_t *r = s->r;
    const vp_scenario_t *scn = s->scn;
    vp_scn_error_t err;
    vp_err_t e;
    double t0, t1;

    switch (vp_scenario_setup_planner(s->file, scn, s->o->diagram, s->p, &err)) {
    case VP_SCN_OK: break;
    case VP_SCN_CAPACITY: return fail(r, VP_SIM_CAPACITY, "%s", err.msg);
    case VP_SCN_NOMEM: return fail(r, VP_SIM_ERROR, "%s", err.msg);
    default: return fail(r, VP_SIM_INVALID, "%s", err.msg);
    }
    t0 = now_us();
    e = vp_planner_build(s->p);
    t1 = now_us();
    r->build_us = t1 - t0;
    if (e == VP_ERR_RANGE && s->o->diagram == VP_DIAGRAM_VORONOI) {
        return fail(r, VP_SIM_INVALID, "%s: obstacles: " VP_MERGE_RANGE_MSG, s->file);
    }
    if (e != VP_OK) {
        return fail(r, e == VP_ERR_CAPACITY ? VP_SIM_CAPACITY : VP_SIM_ERROR, "%s: building the map of %zu obstacles: %s",
                    s->file, scn->n_obst, vp_strerror(e));
    }
    if (!push_point(r, scn->start)) {
        return fail(r, VP_SIM_ERROR, "%s: out of memory", s->file);
    }
    e = vp_planner_plan(s->p, scn->start, scn->goal, &s->o->plan, s->path);
    r->plan_us = now_us() - t1;
    switch (e) {
    case VP_OK: break;
    case VP_ERR_INVALID:
    case VP_ERR_OUTSIDE:
    case VP_ERR_COLLISION:
        return fail(r, VP_SIM_INVALID, "%s: start or goal: %s", s->file, vp_strerror(e));
    case VP_ERR_NO_PATH:
        return fail(r, VP_SIM_NO_PATH, "%s: no path from start to goal with the %zu known obstacles", s->file,
                    scn->n_obst);
    default:
        return fail(r, plan_status(e), "%s: planning: %s", s->file, vp_strerror(e));
    }
    if (!push_path(r, s->path, scn->start)) {
        return fail(r, VP_SIM_ERROR, "%s: out of memory", s->file);
    }
    vp_sim_robot_follow(&s->robot, r->paths[0].pts, r->paths[0].n, 0.0);
    s->checked = (size_t)-1;
    return VP_SIM_REACHED;
}

/* Steps 3-6, one time step: sense (and replan) until nothing new is seen, then drive speed * dt. */
static vp_sim_status_t step(sim_t *s, bool *done)
{
    vp_sim_result_t *r = s->r;
    const vp_scenario_t *scn = s->scn;
    double d = (double)scn->speed * s->o->dt;
    vp_sim_status_t st;
    bool seen = true;

    *done = false;
    while (seen && !vp_sim_robot_at_end(&s->robot)) {
        seen = false;
        for (size_t i = 0; i < scn->n_unknown; i++) {
            if (!r->detected[i] && vp_sim_sector_sees(&scn->unknown[i], s->robot.pos, s->robot.heading,
                                                      (double)scn->sensor_range, (double)scn->sensor_fov_deg)) {
                if ((st = detect(s, i, r->t)) != VP_SIM_REACHED) {
                    return st;
                }
                seen = true; /* a new heading: look again */
                break;
            }
        }
    }
    if (vp_sim_robot_at_end(&s->robot)) {
        vp_vec2_t q = s->robot.pos;
        if (distance(q, scn->goal) > VP_SIM_GOAL_TOL) {
            return fail(r, VP_SIM_ERROR, "%s: the path ends at [%.9g, %.9g], not at the goal", s->file, (double)q.x,
                        (double)q.y);
        }
        /* snap: the trajectory ends exactly at the goal (the corner just recorded is q) */
        if (r->n_traj > 1 && r->traj[r->n_traj - 1u].x == q.x && r->traj[r->n_traj - 1u].y == q.y) {
            r->n_traj--;
        }
        if (!push_point(r, scn->goal)) {
            return fail(r, VP_SIM_ERROR, "%s: out of memory", s->file);
        }
        r->end = scn->goal;
        *done = true;
        return VP_SIM_REACHED;
    }
    if (r->steps >= VP_SIM_MAX_STEPS) {
        return fail(r, VP_SIM_ERROR, "%s: more than %ld time steps (is --dt too small?)", s->file, VP_SIM_MAX_STEPS);
    }
    while (d > 0.0 && !vp_sim_robot_at_end(&s->robot)) {
        vp_vec2_t from = s->robot.pos;
        bool corner;
        if (s->checked != s->robot.seg && !check_segment(s)) {
            return r->status;
        }
        d -= vp_sim_robot_move(&s->robot, d, &corner);
        if (!check_world(s, from)) {
            s->robot.pos = from;
            return r->status;
        }
        if (corner && !push_point(r, s->robot.pos)) {
            return fail(r, VP_SIM_ERROR, "%s: out of memory", s->file);
        }
    }
    r->steps++;
    r->t = (double)r->steps * s->o->dt;
    return VP_SIM_REACHED;
}

/* ---- public ---------------------------------------------------------------------------------- */

void vp_sim_opts_default(vp_sim_opts_t *o)
{
    o->dt = VP_SIM_DEFAULT_DT;
    o->diagram = VP_DIAGRAM_POWER;
    vp_plan_opts_default(&o->plan);
}

vp_sim_status_t vp_sim_run(const char *file, const vp_scenario_t *scn, vp_planner_t *p, const vp_sim_opts_t *o,
                           vp_sim_result_t *r)
{
    sim_t s;
    vp_sim_status_t st;
    bool done = false;

    memset(r, 0, sizeof *r);
    memset(&s, 0, sizeof s);
    s.file = file;
    s.scn = scn;
    s.p = p;
    s.o = o;
    s.r = r;
    r->status = VP_SIM_ERROR;
    r->n_unknown = scn->n_unknown;
    r->detected = calloc(scn->n_unknown > 0 ? scn->n_unknown : 1u, sizeof *r->detected);
    s.path = calloc(1, sizeof *s.path); /* VP_MAX_PATH points: never on the stack */
    if (r->detected == NULL || s.path == NULL) {
        free(s.path);
        return fail(r, VP_SIM_ERROR, "%s: out of memory", file);
    }
    if (!(o->dt > 0.0) || !isfinite(o->dt)) {
        free(s.path);
        return fail(r, VP_SIM_INVALID, "%s: dt must be a finite number > 0", file);
    }
    st = start(&s);
    while (st == VP_SIM_REACHED && !done) {
        st = step(&s, &done);
    }
    if (st != VP_SIM_REACHED && r->n_traj > 0) {
        /* stopped where it stands */
        r->end = s.robot.pts != NULL ? s.robot.pos : scn->start;
        if (!push_point(r, r->end)) {
            st = fail(r, VP_SIM_ERROR, "%s: out of memory", file);
        }
    }
    for (size_t i = 1; i < r->n_traj; i++) {
        r->length += distance(r->traj[i], r->traj[i - 1u]);
    }
    r->status = st;
    free(s.path);
    return st;
}

void vp_sim_result_free(vp_sim_result_t *r)
{
    for (size_t i = 0; i < r->n_paths; i++) {
        free(r->paths[i].pts);
    }
    free(r->paths);
    free(r->traj);
    free(r->events);
    free(r->detected);
    memset(r, 0, sizeof *r);
}

const char *vp_sim_status_name(vp_sim_status_t st)
{
    switch (st) {
    case VP_SIM_REACHED: return "reached";
    case VP_SIM_NO_PATH: return "no_path";
    case VP_SIM_INVALID: return "invalid";
    case VP_SIM_CAPACITY: return "capacity";
    case VP_SIM_COLLISION: return "collision";
    default: return "error";
    }
}

static void write_points(FILE *f, const vp_vec2_t *pts, size_t n)
{
    fputc('[', f);
    for (size_t i = 0; i < n; i++) {
        if (i > 0) {
            fputc(',', f);
        }
        vp_json_point(f, pts[i]);
    }
    fputc(']', f);
}

static void write_ids(FILE *f, const vp_scenario_t *scn, const vp_sim_result_t *r, bool detected)
{
    bool first = true;
    fputc('[', f);
    for (size_t i = 0; i < scn->n_unknown && i < r->n_unknown; i++) {
        if (r->detected[i] == detected) {
            fprintf(f, "%s%ld", first ? "" : ",", (long)scn->unknown[i].id);
            first = false;
        }
    }
    fputc(']', f);
}

void vp_sim_write_json(FILE *f, const vp_scenario_t *scn, const vp_sim_opts_t *o, const vp_sim_result_t *r)
{
    const double deg = 180.0 / 3.14159265358979323846;
    fputs("{\"status\":", f);
    vp_json_string(f, vp_sim_status_name(r->status));
    if (r->n_traj == 0) {
        /* stopped before the simulation began: as vp_plan plan reports it */
        fputs(",\"error\":", f);
        vp_json_string(f, r->msg);
        fputs("}\n", f);
        return;
    }
    fputs(",\"scenario\":", f);
    vp_json_string(f, scn->name);
    fprintf(f, ",\"diagram\":\"%s\",\"path_kind\":\"%s\",\"dt\":", o->diagram == VP_DIAGRAM_VORONOI ? "voronoi" : "power",
            vp_path_kind_name(o->plan.path));
    vp_json_number(f, o->dt);
    fputs(",\"speed\":", f);
    vp_json_number(f, (double)scn->speed);
    fputs(",\"trajectory\":", f);
    write_points(f, r->traj, r->n_traj);
    fputs(",\"length\":", f);
    vp_json_number(f, r->length);
    fputs(",\"time\":", f);
    vp_json_number(f, r->t);
    fprintf(f, ",\"steps\":%ld,\"replans\":%zu,\"events\":[", r->steps, r->replans);
    for (size_t i = 0; i < r->n_events; i++) {
        const vp_sim_event_t *ev = &r->events[i];
        fputs(i > 0 ? ",{\"t\":" : "{\"t\":", f);
        vp_json_number(f, ev->t);
        fprintf(f, ",\"type\":\"detect\",\"id\":%ld,\"at\":", (long)ev->id);
        vp_json_point(f, ev->at);
        fputs(",\"heading_deg\":", f);
        vp_json_number(f, ev->heading * deg);
        fputs(",\"circle\":{\"center\":", f);
        vp_json_point(f, ev->circle.c);
        fputs(",\"radius\":", f);
        vp_json_number(f, (double)ev->circle.r);
        fputs("},\"clearance\":", f);
        vp_json_number(f, ev->clearance);
        fprintf(f, ",\"inside_inflated\":%s,\"rebuilt\":%s,\"update_us\":",
                ev->clearance < (double)scn->safety ? "true" : "false", ev->rebuilt ? "true" : "false");
        vp_json_number(f, floor(ev->update_us * 10.0 + 0.5) / 10.0);
        fputs(",\"replan_us\":", f);
        vp_json_number(f, floor(ev->replan_us * 10.0 + 0.5) / 10.0);
        fputs(",\"result\":", f);
        if (ev->replan == VP_OK) {
            fputs("\"ok\",\"path_length\":", f);
            vp_json_number(f, r->paths[ev->path].length);
        } else {
            vp_json_string(f, ev->replan == VP_ERR_NO_PATH || ev->replan == VP_ERR_COLLISION ? "no_path"
                                                                                            : vp_strerror(ev->replan));
        }
        fputc('}', f);
    }
    fputs("],\"detected\":", f);
    write_ids(f, scn, r, true);
    fputs(",\"undetected\":", f);
    write_ids(f, scn, r, false);
    fprintf(f, ",\"paths\":%zu,\"planned_length\":", r->n_paths);
    vp_json_number(f, r->n_paths > 0 ? r->paths[0].length : 0.0);
    fputs(",\"build_us\":", f);
    vp_json_number(f, floor(r->build_us * 10.0 + 0.5) / 10.0);
    fputs(",\"plan_us\":", f);
    vp_json_number(f, floor(r->plan_us * 10.0 + 0.5) / 10.0);
    if (r->status != VP_SIM_REACHED) {
        fputs(",\"error\":", f);
        vp_json_string(f, r->msg);
    }
    fputs("}\n", f);
}
