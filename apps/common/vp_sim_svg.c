/* vp_sim_svg.c: vp_sim_write_svg (see vp_sim.h), the paper's Figures 3-5 from a simulation's result,
 * drawn with the layered primitives of vp_svg. */
#include "vp_sim.h"

#include <stdio.h>

#include "vp_svg.h"

/* ---- declarations ---------------------------------------------------------------------------- */

static void layer_obstacles(vp_svg_t *s, const vp_scenario_t *scn, const vp_sim_result_t *r, bool detected);
static void layer_sensor(vp_svg_t *s, const vp_scenario_t *scn, const vp_sim_result_t *r);
static void layer_stops(vp_svg_t *s, const vp_sim_result_t *r);
static void legend(vp_svg_t *s, const vp_scenario_t *scn, const vp_sim_result_t *r);
static size_t count_detected(const vp_sim_result_t *r, bool detected);

static const vp_svg_style_t STOP_DOT = {"#000000", "#ffd92f", 1.5, NULL, 1.0};

/* ---- layers ---------------------------------------------------------------------------------- */

static size_t count_detected(const vp_sim_result_t *r, bool detected)
{
    size_t n = 0;
    for (size_t i = 0; i < r->n_unknown; i++) {
        n += r->detected[i] == detected;
    }
    return n;
}

/* The true shape piece i (of n, pieces pm, may be NULL) stands for: a wall whole (its first piece draws
 * it, the others nothing), else the piece (the pieces of a non-convex polygon tile it). */
static void true_shape(vp_svg_t *s, const vp_obstacle_t *ob, const vp_scn_piece_t *pm, const vp_svg_style_t *st)
{
    if (pm != NULL && (pm->file_shape == VP_SCN_SHAPE_SEGMENT || pm->file_shape == VP_SCN_SHAPE_CAPSULE)) {
        if (pm->piece == 0) {
            vp_svg_obstacles(s, &pm->seg, 1, st);
        }
        return;
    }
    vp_svg_obstacles(s, ob, 1, st);
}

/* the unknown obstacles, detected (true shape, and the circle the planner got) or never seen */
static void layer_obstacles(vp_svg_t *s, const vp_scenario_t *scn, const vp_sim_result_t *r, bool detected)
{
    for (size_t i = 0; i < scn->n_unknown && i < r->n_unknown; i++) {
        const vp_scn_piece_t *pm = scn->unknown_piece != NULL ? &scn->unknown_piece[i] : NULL;
        bool seen = r->detected[i];
        if (pm != NULL && (pm->file_shape == VP_SCN_SHAPE_SEGMENT || pm->file_shape == VP_SCN_SHAPE_CAPSULE)) {
            /* a wall is drawn once, with its first piece: detected when any of its pieces was */
            if (pm->piece != 0) {
                continue;
            }
            for (size_t j = 0; j < scn->n_unknown && j < r->n_unknown; j++) {
                seen = seen || (r->detected[j] && scn->unknown_piece[j].file_index == pm->file_index);
            }
        }
        if (seen != detected) {
            continue;
        }
        true_shape(s, &scn->unknown[i], pm, detected ? &VP_SVG_DETECTED : &VP_SVG_UNKNOWN);
    }
    if (detected) {
        for (size_t k = 0; k < r->n_events; k++) {
            vp_svg_circle(s, r->events[k].circle.c, (double)r->events[k].circle.r, &VP_SVG_DETECTED_CIRCLE);
        }
    }
}

/* the sensor's sector at each stop point, as it was at the detection */
static void layer_sensor(vp_svg_t *s, const vp_scenario_t *scn, const vp_sim_result_t *r)
{
    for (size_t k = 0; k < r->n_events; k++) {
        vp_svg_sector(s, r->events[k].at, (double)scn->sensor_range, r->events[k].heading,
                      (double)scn->sensor_fov_deg, &VP_SVG_SENSOR);
    }
}

/* each stop point: a dot, S1, S2, ...; where the robot stopped for good, why */
static void layer_stops(vp_svg_t *s, const vp_sim_result_t *r)
{
    char label[32];
    for (size_t k = 0; k < r->n_events; k++) {
        vp_svg_dot(s, r->events[k].at, 5.0, &STOP_DOT);
        snprintf(label, sizeof label, "S%zu", k + 1u);
        vp_svg_text(s, r->events[k].at, 8.0, 16.0, 14.0, "#6b4e00", label);
    }
    if (r->status != VP_SIM_REACHED && r->n_traj > 0) {
        vp_svg_text(s, r->end, 8.0, -10.0, 14.0, "#a31b10", vp_sim_status_name(r->status));
    }
}

static void legend(vp_svg_t *s, const vp_scenario_t *scn, const vp_sim_result_t *r)
{
    vp_svg_legend(s, "obstacle", &VP_SVG_OBSTACLE, false);
    if (count_detected(r, true) > 0) {
        vp_svg_legend(s, "detected", &VP_SVG_DETECTED, false);
        vp_svg_legend(s, "its circle", &VP_SVG_DETECTED_CIRCLE, true);
    }
    if (count_detected(r, false) > 0) {
        vp_svg_legend(s, "never seen", &VP_SVG_UNKNOWN, false);
    }
    vp_svg_legend(s, "cover circle", &VP_SVG_COVER, true);
    vp_svg_legend(s, "inflated circle", &VP_SVG_INFLATED, true);
    vp_svg_legend(s, "roadmap", &VP_SVG_ROADMAP, true);
    if (r->n_paths > 1 || (r->n_paths == 1 && r->status != VP_SIM_REACHED)) {
        vp_svg_legend(s, "old path", &VP_SVG_OLD_PATH, true);
    }
    if (r->n_events > 0) {
        vp_svg_legend(s, "sensor at stop S", &VP_SVG_SENSOR, false);
    }
    if (r->status == VP_SIM_REACHED) {
        vp_svg_legend(s, "last path", &VP_SVG_PATH, true);
    }
    vp_svg_legend(s, "driven", &VP_SVG_TRAJECTORY, true);
    (void)scn;
}

/* ---- public ---------------------------------------------------------------------------------- */

int vp_sim_write_svg(FILE *f, const vp_scenario_t *scn, const vp_planner_t *p, const vp_sim_opts_t *o,
                     const vp_sim_result_t *r)
{
    char title[256];
    vp_svg_t s;
    /* the path being followed at the end: the last one, when the robot did not stop for want of one */
    size_t n_old = r->n_paths, last = (size_t)-1;
    if (r->status == VP_SIM_REACHED && r->n_paths > 0) {
        last = r->n_paths - 1u;
        n_old = last;
    }
    snprintf(title, sizeof title, "%.100s: sim, %s diagram, %s, %zu detection%s, driven %.3f m in %.2f s",
             scn->name, o->diagram == VP_DIAGRAM_VORONOI ? "voronoi" : "power", vp_sim_status_name(r->status),
             r->n_events, r->n_events == 1 ? "" : "s", r->length, r->t);
    vp_svg_begin_rows(&s, f, scn->ws_min, scn->ws_max, 800.0, title, 2);

    vp_svg_layer_begin(&s, "workspace", false);
    vp_svg_rect(&s, p->cfg.ws_min, p->cfg.ws_max, &VP_SVG_WORKSPACE);
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "sensor", true);
    layer_sensor(&s, scn, r); /* under everything */
    vp_svg_layer_end(&s);

    /* the known obstacles: the planner's list holds them first, then the detected circles */
    vp_svg_layer_begin(&s, "obstacles", true);
    for (size_t i = 0; i < scn->n_obst; i++) {
        true_shape(&s, &scn->obst[i], scn->obst_piece != NULL ? &scn->obst_piece[i] : NULL, &VP_SVG_OBSTACLE);
    }
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "unknown", true);
    layer_obstacles(&s, scn, r, false);
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "detected", true);
    layer_obstacles(&s, scn, r, true);
    vp_svg_layer_end(&s);

    /* the map after the last update: each obstacle's cover circles (the known and the detected ones,
     * as the planner holds them), then the inflated circles */
    vp_svg_layer_begin(&s, "cover", true);
    vp_svg_cover(&s, p, &VP_SVG_COVER);
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "inflated", true);
    if (p->built) {
        vp_svg_inflated(&s, p, &VP_SVG_INFLATED);
    }
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "roadmap", true);
    if (p->built) {
        vp_svg_roadmap(&s, p, &VP_SVG_ROADMAP, NULL);
    }
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "path-points", true);
    if (p->built) {
        vp_svg_roadmap(&s, p, NULL, &VP_SVG_PATH_POINT);
    }
    vp_svg_layer_end(&s);

    /* the driven trajectory, a broad band under the paths it followed */
    vp_svg_layer_begin(&s, "trajectory", true);
    vp_svg_polyline(&s, r->traj, r->n_traj, &VP_SVG_TRAJECTORY);
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "old-paths", true);
    for (size_t k = 0; k < n_old; k++) {
        vp_svg_polyline(&s, r->paths[k].pts, r->paths[k].n, &VP_SVG_OLD_PATH);
    }
    vp_svg_layer_end(&s);

    if (last != (size_t)-1) {
        vp_svg_layer_begin(&s, "path", true);
        vp_svg_polyline(&s, r->paths[last].pts, r->paths[last].n, &VP_SVG_PATH);
        vp_svg_layer_end(&s);
    }

    vp_svg_layer_begin(&s, "stops", false);
    layer_stops(&s, r);
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "labels", false);
    vp_svg_endpoints(&s, scn->start, scn->goal);
    vp_svg_layer_end(&s);

    vp_svg_layer_begin(&s, "legend", false);
    legend(&s, scn, r);
    vp_svg_layer_end(&s);
    return vp_svg_end(&s);
}
