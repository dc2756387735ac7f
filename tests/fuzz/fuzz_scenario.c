/*
 * fuzz_scenario.c — libFuzzer harness: scenario bytes -> vp_scenario_parse (apps/common/vp_scenario.c,
 * cJSON) -> in both diagram modes: vp_scenario_setup_planner, build, plan start -> goal; then each
 * `unknown` obstacle is added to the built map (a local update) and the plan is repeated. Each plan is
 * made with every path kind vp_plan offers (--path shortcut, roadmap, shortest; the shortest with
 * --clearance 0 or the robot radius).
 * Built four times (tests/fuzz/CMakeLists.txt): small capacities (fuzz_config.h) and the host
 * capacities (apps/common/vp_host_config.h), vp_real double and float.
 *
 * Checks, with the harness's own geometry (fuzz_check.h): an accepted scenario has finite values, a
 * proper workspace, radius > 0, safety >= 0, no more obstacles than the capacity; every VP_OK path
 * starts at start, ends at goal, stays in the shrunk workspace and keeps the robot radius from every
 * true shape known to the planner; a power-mode no_path is cross-checked (straight segment; the grid on
 * maps of at most FZ_GRID_MAX_SHAPES shapes). Errors other than the documented ones are findings.
 */
#include "fuzz_check.h"
#include "fuzz_shape.h"
#include "vp_scenario.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef VP_REAL_FLOAT
#define FZ_IS_FLOAT 1
#else
#define FZ_IS_FLOAT 0
#endif

#define FZ_GRID_MAX_SHAPES 16

static vp_planner_t g_p;
static vp_path_t g_path;
static size_t g_size; /* of the input */

/* the pieces' records (fuzz_shape.h) and what the planner holds each as (model_update) */
static shape_t g_shapes[2 * VP_MAX_OBSTACLES < FZ_MAX_SHAPES ? 2 * VP_MAX_OBSTACLES : FZ_MAX_SHAPES];
static double g_delta[sizeof g_shapes / sizeof g_shapes[0]];
static unsigned char g_cov[sizeof g_shapes / sizeof g_shapes[0]];

static void add_shape(fz_world_t *w, const vp_obstacle_t *ob)
{
    g_shapes[w->n] = fz_to_shape(ob, &g_delta[w->n]);
    g_cov[w->n] = 0;
    w->n++;
}

/* The planner's model of the pieces, for the no-path checks (fuzz_check.h): in the cover model of power
 * mode a piece the planner holds as k > 1 circles is blocked as its true shape grown by the tolerance,
 * and so is a piece it does not hold (a wall's end discs and rectangle: the wall went in whole, under the
 * file's id, which its first piece keeps); a piece held as one circle, as such a shape too, unless
 * vp_cover may have refused it (fz_cover_in_range): then as either that or its circumscribed circle. A
 * wall held as one circle that vp_cover may have refused blocks its circumscribed circle, which the
 * pieces do not tell: no no-path claims then. */
static void model_update(fz_world_t *w)
{
    w->covered = NULL;
    w->np_off = 0;
    if (g_p.cfg.diagram != VP_DIAGRAM_POWER || g_p.cfg.model != VP_MODEL_COVER || !g_p.built) {
        return;
    }
    w->covered = g_cov;
    w->cover_tol = (double)g_p.cfg.tolerance;
    for (int i = 0; i < w->n; i++) {
        int k = fz_obstacle_circles(&g_p, (int32_t)g_shapes[i].id);
        g_cov[i] = g_shapes[i].is_circle && k == 1 ? 0
                   : (k != 1 || fz_cover_in_range(&g_shapes[i], w->enc_r[i], w->cover_tol, FZ_REAL_EPS)) ? 1 : 2;
    }
    for (vp_idx_t i = 0; i < g_p.n_obst; i++) {
        const vp_obstacle_t *ob = &g_p.obst[i];
        if ((ob->shape == VP_SHAPE_SEGMENT || ob->shape == VP_SHAPE_CAPSULE) && fz_obstacle_circles(&g_p, ob->id) == 1) {
            double delta, r;
            pt_t c;
            shape_t sh = fz_to_shape(ob, &delta);
            fz_shape_enclosing(&sh, &c, &r);
            w->np_off |= !fz_cover_in_range(&sh, r, w->cover_tol, FZ_REAL_EPS);
        }
    }
}

/* one plan with the given path kind (vp_plan --path KIND [--clearance C]) and its checks */
static void plan_kind(fz_world_t *w, const vp_scenario_t *scn, vp_diagram_t diagram, vp_path_kind_t kind,
                      double clearance)
{
    static const char *const names[3] = {"--path shortest", "--path shortcut", "--path roadmap"};
    static char note[64];
    vp_plan_opts_t opts;
    pt_t s = {(double)scn->start.x, (double)scn->start.y}, g = {(double)scn->goal.x, (double)scn->goal.y};
    vp_err_t e;
    vp_plan_opts_default(&opts);
    opts.path = kind;
    opts.clearance = (vp_real)clearance;
    if (clearance > 0) {
        snprintf(note, sizeof note, "%s --clearance %.17g", names[kind], clearance);
    } else {
        snprintf(note, sizeof note, "%s", names[kind]);
    }
    w->plan_note = note;
    w->has_query = 1;
    w->qs = s;
    w->qg = g;
    w->voronoi = diagram == VP_DIAGRAM_VORONOI;
    e = vp_planner_plan(&g_p, scn->start, scn->goal, &opts, &g_path);
    switch (e) {
    case VP_OK: {
        static pt_t pts[VP_MAX_PATH];
        for (int i = 0; i < (int)g_path.n; i++) {
            pts[i].x = (double)g_path.pts[i].x;
            pts[i].y = (double)g_path.pts[i].y;
        }
        fz_check_path(w, pts, (int)g_path.n, s, g);
        if (g_path.kind != kind && !(kind == VP_PATH_SHORTEST && g_path.kind == VP_PATH_SHORTCUT)) {
            fz_finding(w, "path-kind", "asked for path kind %d, got %d", (int)kind, (int)g_path.kind);
        }
        break;
    }
    case VP_ERR_NO_PATH:
        if (diagram == VP_DIAGRAM_POWER) {
            const char *how = "";
            if (fz_path_exists(w, s, g, w->n <= FZ_GRID_MAX_SHAPES, &how)) {
                fz_finding(w, "false-no-path", "power mode: no_path from (%.17g, %.17g) to (%.17g, %.17g), but %s", s.x,
                           s.y, g.x, g.y, how);
            }
        }
        break;
    case VP_ERR_COLLISION: /* an unknown obstacle added on top of the start or goal */
    case VP_ERR_CAPACITY:
        break;
    default:
        fz_finding(w, "plan-error", "plan: %s", vp_strerror(e));
    }
}

/* the path kinds a vp_plan user can select: shortcut (the default), roadmap, shortest (its clearance, 0
 * or the robot radius, chosen by the parity of the input's length: no byte of the scenario is taken) */
static void plan_and_check(fz_world_t *w, const vp_scenario_t *scn, vp_diagram_t diagram)
{
    plan_kind(w, scn, diagram, VP_PATH_SHORTCUT, 0.0);
    plan_kind(w, scn, diagram, VP_PATH_ROADMAP, 0.0);
    plan_kind(w, scn, diagram, VP_PATH_SHORTEST, (g_size & 1) ? (double)scn->robot_radius : 0.0);
}

VP_STATIC_ASSERT(VP_COORD_MAX == 30000, fz_coord_max_is_the_librarys);

/* Voronoi mode (G4): may the merge of the world's circumscribed circles (and of extra, if not NULL) make
 * a circle beyond VP_COORD_MAX? (fz_merge_may_range) */
static int merge_may_range(const fz_world_t *w, const shape_t *extra, double *worst)
{
    int n = w->n + (extra != NULL ? 1 : 0), may;
    fz_circ_t *in = malloc((size_t)(n > 0 ? n : 1) * sizeof *in);
    if (in == NULL) {
        *worst = INFINITY;
        return 1;
    }
    for (int i = 0; i < w->n; i++) {
        fz_shape_enclosing(&w->shape[i], &in[i].c, &in[i].r);
    }
    if (extra != NULL) {
        fz_shape_enclosing(extra, &in[w->n].c, &in[w->n].r);
    }
    may = fz_merge_may_range(in, n, w->radius + w->safety, FZ_IS_FLOAT, worst);
    free(in);
    return may;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static pt_t enc_c[sizeof g_shapes / sizeof g_shapes[0]];
    static double enc_r[sizeof g_shapes / sizeof g_shapes[0]];
    vp_scenario_t scn;
    vp_scn_error_t err;
    vp_scn_status_t st = vp_scenario_parse("fuzz.json", (const char *)data, size, &scn, &err, NULL);
    g_size = size;
    if (st != VP_SCN_OK) {
        if (st != VP_SCN_INVALID && st != VP_SCN_CAPACITY) {
            fz_finding(NULL, "parse-status", "vp_scenario_parse returned %d: %s", (int)st, err.msg);
        }
        if (memchr(err.msg, '\0', sizeof err.msg) == NULL || strchr(err.msg, '\n') != NULL || err.msg[0] == '\0') {
            fz_finding(NULL, "parse-message", "the error message is not one terminated line");
        }
        return 0;
    }
    /* what an accepted scenario promises */
    if (scn.name == NULL || !(scn.ws_min.x < scn.ws_max.x) || !(scn.ws_min.y < scn.ws_max.y) ||
        !(scn.robot_radius > 0) || !(scn.safety >= 0) || !isfinite((double)scn.robot_radius) ||
        !isfinite((double)scn.safety) || !isfinite((double)scn.start.x) || !isfinite((double)scn.start.y) ||
        !isfinite((double)scn.goal.x) || !isfinite((double)scn.goal.y) ||
        scn.n_obst + scn.n_unknown > (size_t)VP_MAX_OBSTACLES) {
        fz_finding(NULL, "parse-accepted-invalid", "an accepted scenario breaks the format's rules");
    }
    for (int d = 0; d < 2; d++) {
        vp_diagram_t diagram = d == 0 ? VP_DIAGRAM_POWER : VP_DIAGRAM_VORONOI;
        fz_world_t w;
        char what[96];
        vp_err_t e;
        st = vp_scenario_setup_planner("fuzz.json", &scn, diagram, &g_p, &err);
        if (st != VP_SCN_OK) {
            if (st != VP_SCN_INVALID && st != VP_SCN_CAPACITY) {
                fz_finding(NULL, "setup-status", "vp_scenario_setup_planner returned %d: %s", (int)st, err.msg);
            }
            break;
        }
        memset(&w, 0, sizeof w);
        w.lo = (pt_t){(double)scn.ws_min.x, (double)scn.ws_min.y};
        w.hi = (pt_t){(double)scn.ws_max.x, (double)scn.ws_max.y};
        w.radius = (double)scn.robot_radius;
        w.safety = (double)scn.safety;
        w.shape = g_shapes;
        w.delta = g_delta;
        w.n = 0;
        for (size_t i = 0; i < scn.n_obst; i++) {
            add_shape(&w, &scn.obst[i]);
        }
        snprintf(what, sizeof what, "scenario harness, %s mode, %s, capacity %d",
                 diagram == VP_DIAGRAM_POWER ? "power" : "voronoi", FZ_IS_FLOAT ? "float" : "double",
                 (int)VP_MAX_OBSTACLES);
        w.what = what;
        fz_world_prepare(&w, FZ_IS_FLOAT, enc_c, enc_r);
        e = vp_planner_build(&g_p);
        if (e == VP_ERR_CAPACITY) {
            continue;
        }
        if (e == VP_ERR_RANGE && diagram == VP_DIAGRAM_VORONOI) {
            /* G4: the merge made a circle beyond VP_COORD_MAX, where the API harness's bound allows it */
            double worst;
            if (!merge_may_range(&w, NULL, &worst)) {
                fz_finding(&w, "build-error", "voronoi build: %s, but every merged circle stays within %.9g m of "
                           "the origin (the harness's bound, fz_merge_may_range)", vp_strerror(e), worst);
            }
            continue;
        }
        if (e != VP_OK) {
            fz_finding(&w, "build-error", "build: %s", vp_strerror(e));
        }
        model_update(&w);
        plan_and_check(&w, &scn, diagram);
        /* the unknown obstacles, one local update each */
        for (size_t i = 0; i < scn.n_unknown; i++) {
            e = vp_planner_add_obstacle(&g_p, &scn.unknown[i]);
            if (e == VP_OK) {
                add_shape(&w, &scn.unknown[i]);
                fz_world_prepare(&w, FZ_IS_FLOAT, enc_c, enc_r);
            } else if (e != VP_ERR_CAPACITY) {
                double delta, worst;
                shape_t sh = fz_to_shape(&scn.unknown[i], &delta);
                if (e == VP_ERR_RANGE && diagram == VP_DIAGRAM_VORONOI && merge_may_range(&w, &sh, &worst)) {
                    continue; /* G4 in a local add: nothing changed (voroplan.h) */
                }
                w.pending = &sh;
                fz_finding(&w, "add-error", "adding unknown[%zu] (id %ld) to the built map: %s", i,
                           (long)scn.unknown[i].id, vp_strerror(e));
            }
            if (!g_p.built) {
                fz_finding(&w, "update-unbuilt", "the map is not built after adding unknown[%zu]", i);
            }
            model_update(&w);
            plan_and_check(&w, &scn, diagram);
        }
    }
    vp_scenario_free(&scn);
    return 0;
}
