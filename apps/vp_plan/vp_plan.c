/*
 * vp_plan — plan a path for a voroplan-scenario/1 file and print it as JSON (optionally draw it as SVG);
 * `sim` drives the robot along it with a fake sensor and replans around the unknown obstacles it finds.
 * Thin: parse the command line, load the scenario (apps/common), call the library or vp_sim, print.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "voroplan/voroplan.h"
#include "voroplan/vp_version.h"
#include "vp_gridmap.h"
#include "vp_json_out.h"
#include "vp_scenario.h"
#include "vp_sim.h"
#include "vp_svg.h"

/* Exit codes, as documented by --help. */
enum { EXIT_PATH = 0, EXIT_INTERNAL = 1, EXIT_INVALID = 2, EXIT_NO_PATH = 3, EXIT_CAPACITY = 4 };

#define PROG "vp_plan"
#define MSG_MAX 640

typedef struct {
    bool sim;          /* the sim command (else plan) */
    const char *file;
    const char *svg;
    vp_diagram_t diagram;
    vp_search_kind_t search;
    bool shortcut;
    vp_path_kind_t path; /* --path */
    double clearance;  /* --clearance, metres >= 0 */
    double dt;         /* sim: seconds per step */
    vp_gridmap_args_t map; /* plan --map: an occupancy-grid map instead of a scenario */
} args_t;

static const char usage_text[] =
    "usage: " PROG " plan SCENARIO.json [--diagram power|voronoi] [--dijkstra improved|classical]\n"
    "                     [--path shortest|shortcut|roadmap] [--clearance C] [--no-shortcut] [--svg OUT.svg]\n"
    "       " PROG " sim SCENARIO.json [--diagram power|voronoi] [--svg OUT.svg] [--dt SECONDS]\n"
    "                     [--dijkstra improved|classical] [--path shortest|shortcut|roadmap] [--clearance C]\n"
    "                     [--no-shortcut]\n"
    "       " PROG " plan --map MAP.yaml --start X,Y --goal X,Y --robot-radius R [--safety S]\n"
    "                     [--tolerance T] [--unknown-free] [plan options]\n"
    "       " PROG " map2scenario MAP.yaml --start X,Y --goal X,Y --robot-radius R [--safety S]\n"
    "                     [--tolerance T] [--unknown-free] > SCENARIO.json\n"
    "       " PROG " --help | plan --help | sim --help | --version\n";

static const char help_text[] =
    "Plan a collision-free path for a robot on a voroplan-scenario/1 map (the Voronoi-diagram planner\n"
    "of \"The Path Planning for Mobile Robot Based on Voronoi Diagram\") and print it as one JSON object.\n"
    "\n"
    "Options of plan:\n"
    "  --diagram power|voronoi   power: power diagram of the inflated circles (default, complete);\n"
    "                            voronoi: the paper's Voronoi diagram of merged inflated circles\n"
    "  --dijkstra improved|classical\n"
    "                            which Dijkstra gives the roadmap path (default improved); both always run on\n"
    "                            the same matrix so that both evaluation counts are reported\n"
    "  --path shortest|shortcut|roadmap\n"
    "                            shortest (default): the exact shortest path around the inflated circles\n"
    "                            (tangent segments and arcs; arcs as points outside the circles, within\n"
    "                            0.01 m); shortcut: the roadmap path string-pulled; roadmap: the paper's\n"
    "                            Dijkstra path as it is\n"
    "  --clearance C             shortest: keep C metres more from every inflated circle where the map\n"
    "                            allows it; where it does not, the path keeps the minimum and the output\n"
    "                            says \"clearance_fallback\":true (default 0)\n"
    "  --no-shortcut             the same as --path roadmap\n"
    "  --svg OUT.svg             also draw the map, inflated circles, roadmap, path points, the path, the\n"
    "                            raw roadmap path and start B / goal E (also written when there is no path)\n"
    "  -h, --help                this text\n"
    "Options may also be written --opt=value. The scenario format, voroplan-scenario/1, is described in\n"
    "docs/scenario.md (installed: share/doc/voroplan/docs/scenario.md); unknown fields are reported as\n"
    "warnings on stderr and ignored; unknown obstacles are drawn but not planned around (they are what\n"
    "a simulation's sensor discovers).\n"
    "--map MAP.yaml plans on a ROS map_server occupancy grid (YAML + PGM, docs/gridmap.md) instead: the\n"
    "workspace is the map's extent; --start, --goal, --robot-radius are required, --safety (default 0);\n"
    "the blocked cells' boundary becomes rectangles whose circumscribed circle is within --tolerance\n"
    "(default 0.05 m) of them; unknown cells are occupied unless --unknown-free. map2scenario writes\n"
    "that map as a scenario file on stdout (a summary on stderr; the same exit codes).\n"
    "\n";

/* (split: C99 compilers need only support 4095 characters in one string) */
static const char help_output_text[] =
    "Output (stdout, one line of JSON):\n"
    "  {\"status\":\"ok\",\"scenario\":NAME,\"diagram\":\"power\"|\"voronoi\",\"length\":L,\n"
    "   \"path\":[[x,y],...],\"length_raw\":L0,\"path_points\":n,\"generators\":g,\n"
    "   \"dijkstra\":{\"classical\":c,\"improved\":i},\"path_kind\":K,\"length_exact\":LE,\n"
    "   \"clearance\":C,\"clearance_fallback\":B}\n"
    "    scenario     the scenario's name (its file name without .json when it has none)\n"
    "    length       metres along path; path runs from start to goal (the polyline of the --path kind)\n"
    "    length_raw   metres along the roadmap path before shortcutting (the roadmap search runs for\n"
    "                 its counters with every --path; >= length_exact)\n"
    "    path_points  points of the matrix the search ran on (roadmap + start, goal and links)\n"
    "    generators   Voronoi generators: inflated circles after merging (voronoi), or in power mode\n"
    "                 each obstacle's cover circles (one for a circle or a compact shape, k for a wall)\n"
    "                 or, in the circumscribed model, one per obstacle\n"
    "    dijkstra     d(t)+W(t,v) evaluations of the classical and of the improved search (roadmap)\n"
    "    path_kind    \"shortest\", \"shortcut\" or \"roadmap\": the path given (shortcut also when the\n"
    "                 shortest-path search ran out of nodes, VP_MAX_PATH_NODES)\n"
    "    length_exact shortest: the exact length, arcs as arcs (length is the polyline's); else = length\n"
    "    clearance, clearance_fallback  --clearance, and whether the map did not allow it\n"
    "  Otherwise {\"status\":S,\"error\":MESSAGE,...} with the same message on stderr, S one of\n"
    "    no_path   start and goal are not connected (also scenario, diagram, generators)\n"
    "    invalid   bad scenario file or command line; the message names the file and the field\n"
    "    capacity  the map exceeds a compile-time capacity of the planner (VP_MAX_*)\n"
    "    error     internal or I/O error (e.g. the SVG file cannot be written)\n"
    "Numbers are printed with 9 significant digits, '.' as decimal point. Output is valid UTF-8: the\n"
    "scenario's strings must be UTF-8 without \\u0000 (else invalid input); a byte of a file name that is\n"
    "not UTF-8 (in scenario, when the file has no name, or in a message) is written as \\ufffd.\n"
    "\n"
    "Exit status:\n"
    "  0  path found       3  no path\n"
    "  1  internal error   4  capacity exceeded\n"
    "  2  invalid input (scenario file, or command line: unknown option, missing file, bad value)\n";

/* (a second string: C99 compilers need only support 4095 characters in one) */
static const char sim_help_text[] =
    "sim: the paper's Steps 1-6 in one process. Plan with the known obstacles; drive along the path at\n"
    "robot.speed, one fixed time step after another (heading = direction of the current segment); when\n"
    "an unknown obstacle's true shape has a point inside the sensor's sector (radius sensor.range, opening\n"
    "sensor.fov_deg centred on the heading; 360 = the full disc), stop, give the planner that obstacle as\n"
    "the paper assumes (its circumscribed circle, with its id), update the map, replan from where the\n"
    "robot stands (it may be inside the new inflated circle: the path leaves it), look again, go on.\n"
    "It ends at the goal or where no path remains. Before each segment is driven it is checked against\n"
    "the workspace and every obstacle the planner knows; each step is checked against the true shapes of\n"
    "the unknown obstacles not seen yet: a failure stops the robot (status error or collision).\n"
    "Options of sim: --diagram, --dijkstra, --no-shortcut as for plan, and\n"
    "  --dt SECONDS              time step, > 0 (default 0.05)\n"
    "  --svg OUT.svg             the paper's Figures 3-5: known obstacles, the detected ones (true shape\n"
    "                            and the circle the planner got), the ones never seen, the old paths\n"
    "                            (dashed), each stop point S1, S2, ... with the sensor's sector, the\n"
    "                            diagram and inflated circles after the last update, the last path, the\n"
    "                            driven trajectory, B and E (also written when no path remains)\n"
    "Output (stdout, one line of JSON):\n"
    "  {\"status\":\"reached\"|\"no_path\"|..., \"scenario\":NAME,\"diagram\":D,\"path_kind\":K,\"dt\":s,\"speed\":v,\n"
    "   \"trajectory\":[[x,y],...],\"length\":L,\"time\":T,\"steps\":n,\"replans\":k,\n"
    "   \"events\":[{\"t\":s,\"type\":\"detect\",\"id\":id,\"at\":[x,y],\"heading_deg\":h,\n"
    "              \"circle\":{\"center\":[x,y],\"radius\":r},\"clearance\":c,\"inside_inflated\":b,\n"
    "              \"rebuilt\":b,\"update_us\":u,\"replan_us\":r,\"result\":\"ok\"|\"no_path\",\n"
    "              \"path_length\":l},...],\n"
    "   \"detected\":[ids],\"undetected\":[ids],\"paths\":n,\"planned_length\":l0,\"build_us\":b,\n"
    "   \"plan_us\":p[,\"error\":MESSAGE]}\n"
    "    path_kind    the --path kind every plan asked for (\"shortest\", \"shortcut\" or \"roadmap\")\n"
    "    trajectory   the points the robot passed: start, path corners, stop points, the goal (or where it\n"
    "                 stopped); length is its length in metres, time the simulated seconds\n"
    "    replans      replans after a detection (one per event, also the one that found no path)\n"
    "    t, at        simulated time and robot centre of a detection; heading_deg its heading\n"
    "    circle       what the planner was given; clearance = distance from at to it minus robot.radius,\n"
    "                 inside_inflated = clearance < robot.safety (the robot starts inside the new circle)\n"
    "    update_us    measured wall-clock microseconds (CLOCK_MONOTONIC) of the map update; rebuilt: the\n"
    "                 update needed a full build. replan_us: the same for the replan from at\n"
    "    planned_length  length of the first path; build_us, plan_us: the initial build and plan\n"
    "  status: reached (exit 0), no_path (exit 3: none from start, or none after a detection; also\n"
    "  when the robot stands within robot.radius of the detected circle, e.g. a long wall's, where the\n"
    "  circle model cannot move it),\n"
    "  invalid (exit 2, {\"status\":\"invalid\",\"error\":MESSAGE} as for plan), capacity (exit 4),\n"
    "  error or collision (exit 1: a planner error, a path the safety net refused, the robot about to\n"
    "  touch an unknown obstacle its sensor never saw). Unless reached, the message is also on stderr.\n";

static void print_help(void)
{
    fputs(usage_text, stdout);
    fputc('\n', stdout);
    fputs(help_text, stdout);
    fputs(help_output_text, stdout);
    fputc('\n', stdout);
    fputs(sim_help_text, stdout);
    printf("\nCapacities of this build: %d obstacles (obstacles + unknown), %d vertices per polygon,\n"
           "%d roadmap points, %d path points; the planner takes %zu bytes (allocated, mostly untouched).\n"
           "Start and goal must lie at least robot.radius inside the workspace and from every obstacle.\n",
           VP_MAX_OBSTACLES, VP_MAX_POLY_VERTS, VP_MAX_POINTS, VP_MAX_PATH, sizeof(vp_planner_t));
}

/* ---- output ---------------------------------------------------------------------------------- */

static void print_error(const char *status, const char *msg)
{
    fprintf(stderr, "%s\n", msg);
    fputs("{\"status\":", stdout);
    vp_json_string(stdout, status);
    fputs(",\"error\":", stdout);
    vp_json_string(stdout, msg);
    fputs("}\n", stdout);
}

static const char *diagram_name(vp_diagram_t d)
{
    return d == VP_DIAGRAM_VORONOI ? "voronoi" : "power";
}

static void print_path(const vp_scenario_t *scn, const args_t *a, const vp_planner_t *p, const vp_path_t *path)
{
    fputs("{\"status\":\"ok\",\"scenario\":", stdout);
    vp_json_string(stdout, scn->name);
    fprintf(stdout, ",\"diagram\":\"%s\",\"length\":", diagram_name(a->diagram));
    vp_json_number(stdout, (double)path->length);
    fputs(",\"path\":[", stdout);
    for (vp_idx_t i = 0; i < path->n; i++) {
        if (i > 0) {
            fputc(',', stdout);
        }
        vp_json_point(stdout, path->pts[i]);
    }
    fputs("],\"length_raw\":", stdout);
    vp_json_number(stdout, (double)path->length_raw);
    fprintf(stdout, ",\"path_points\":%lu,\"generators\":%lu,\"dijkstra\":{\"classical\":%lu,\"improved\":%lu}",
            (unsigned long)path->path_points, (unsigned long)p->n_gen, (unsigned long)path->evals_classical,
            (unsigned long)path->evals_improved);
    fprintf(stdout, ",\"path_kind\":\"%s\",\"length_exact\":",
            vp_path_kind_name(path->kind));
    vp_json_number(stdout, (double)path->length_exact);
    fputs(",\"clearance\":", stdout);
    vp_json_number(stdout, a->clearance);
    fprintf(stdout, ",\"clearance_fallback\":%s}\n", path->clearance_fallback ? "true" : "false");
}

static void print_no_path(const vp_scenario_t *scn, const args_t *a, const vp_planner_t *p, const char *msg)
{
    fprintf(stderr, "%s\n", msg);
    fputs("{\"status\":\"no_path\",\"scenario\":", stdout);
    vp_json_string(stdout, scn->name);
    fprintf(stdout, ",\"diagram\":\"%s\",\"generators\":%lu,\"error\":", diagram_name(a->diagram),
            (unsigned long)p->n_gen);
    vp_json_string(stdout, msg);
    fputs("}\n", stdout);
}

/* ---- command line ---------------------------------------------------------------------------- */

/* "--name" or "--name=value": returns the value (argv[*i + 1] consumed) or NULL after an error. */
static const char *option_value(int argc, char **argv, int *i, const char *name, char *msg)
{
    const char *arg = argv[*i];
    size_t n = strlen(name);
    if (arg[n] == '=') {
        return arg + n + 1;
    }
    if (*i + 1 >= argc) {
        snprintf(msg, MSG_MAX, PROG ": %s: needs a value (see " PROG " --help)", name);
        return NULL;
    }
    (*i)++;
    return argv[*i];
}

static bool is_option(const char *arg, const char *name)
{
    size_t n = strlen(name);
    return strncmp(arg, name, n) == 0 && (arg[n] == '\0' || arg[n] == '=');
}

/* Arguments of plan (sim false) or sim. Returns 0 (args filled), 1 (help printed: exit 0), -1 (msg
 * filled: exit 2). */
static int parse_args(int argc, char **argv, bool sim, args_t *a, char *msg)
{
    a->sim = sim;
    a->file = NULL;
    a->svg = NULL;
    a->diagram = VP_DIAGRAM_POWER;
    a->search = VP_SEARCH_IMPROVED;
    a->shortcut = true;
    a->path = VP_PATH_SHORTEST;
    a->clearance = 0.0;
    a->dt = VP_SIM_DEFAULT_DT;
    vp_gridmap_args_init(&a->map);
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i], *v;
        int gm;
        if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
            print_help();
            return 1;
        } else if (is_option(arg, "--diagram")) {
            if ((v = option_value(argc, argv, &i, "--diagram", msg)) == NULL) {
                return -1;
            }
            if (strcmp(v, "power") == 0) {
                a->diagram = VP_DIAGRAM_POWER;
            } else if (strcmp(v, "voronoi") == 0) {
                a->diagram = VP_DIAGRAM_VORONOI;
            } else {
                snprintf(msg, MSG_MAX, PROG ": --diagram: unknown value '%.64s' (power or voronoi)", v);
                return -1;
            }
        } else if (is_option(arg, "--dijkstra")) {
            if ((v = option_value(argc, argv, &i, "--dijkstra", msg)) == NULL) {
                return -1;
            }
            if (strcmp(v, "improved") == 0) {
                a->search = VP_SEARCH_IMPROVED;
            } else if (strcmp(v, "classical") == 0) {
                a->search = VP_SEARCH_CLASSICAL;
            } else {
                snprintf(msg, MSG_MAX, PROG ": --dijkstra: unknown value '%.64s' (improved or classical)", v);
                return -1;
            }
        } else if (strcmp(arg, "--no-shortcut") == 0) {
            a->shortcut = false;
        } else if (is_option(arg, "--path")) {
            if ((v = option_value(argc, argv, &i, "--path", msg)) == NULL) {
                return -1;
            }
            if (!vp_path_kind_parse(v, &a->path)) {
                snprintf(msg, MSG_MAX, PROG ": --path: unknown value '%.64s' (" VP_PATH_KIND_NAMES ")", v);
                return -1;
            }
        } else if (is_option(arg, "--clearance")) {
            char *end = NULL;
            if ((v = option_value(argc, argv, &i, "--clearance", msg)) == NULL) {
                return -1;
            }
            a->clearance = strtod(v, &end);
            if (end == v || *end != '\0' || !isfinite(a->clearance) || a->clearance < 0.0 || a->clearance > 1e4) {
                snprintf(msg, MSG_MAX, PROG ": --clearance: must be a number of metres >= 0 (got '%.64s')", v);
                return -1;
            }
        } else if (sim && is_option(arg, "--dt")) {
            char *end = NULL;
            if ((v = option_value(argc, argv, &i, "--dt", msg)) == NULL) {
                return -1;
            }
            a->dt = strtod(v, &end);
            if (v[0] == '\0' || end == NULL || *end != '\0' || !isfinite(a->dt) || !(a->dt > 0.0)) {
                snprintf(msg, MSG_MAX, PROG ": --dt: must be a number of seconds > 0 (got '%.64s')", v);
                return -1;
            }
        } else if (is_option(arg, "--svg")) {
            if ((v = option_value(argc, argv, &i, "--svg", msg)) == NULL) {
                return -1;
            }
            if (v[0] == '\0') {
                snprintf(msg, MSG_MAX, PROG ": --svg: needs a file name");
                return -1;
            }
            a->svg = v;
        } else if (!sim && (gm = vp_gridmap_option(argc, argv, &i, true, &a->map, msg, MSG_MAX)) != 0) {
            if (gm < 0) {
                return -1;
            }
        } else if (arg[0] == '-' && arg[1] != '\0') {
            snprintf(msg, MSG_MAX, PROG ": unknown option '%.64s' (see " PROG " --help)", arg);
            return -1;
        } else if (a->file != NULL) {
            snprintf(msg, MSG_MAX, PROG ": unexpected argument '%.64s' (one scenario file)", arg);
            return -1;
        } else {
            a->file = arg;
        }
    }
    if (a->map.yaml != NULL && a->file != NULL) {
        snprintf(msg, MSG_MAX, PROG ": plan: a scenario file '%.64s' and --map: give one of them", a->file);
        return -1;
    }
    if (a->map.yaml == NULL && (a->map.has_start || a->map.has_goal || a->map.has_radius)) {
        snprintf(msg, MSG_MAX, PROG ": plan: --start, --goal, --robot-radius go with --map (a scenario has them)");
        return -1;
    }
    if (a->map.yaml != NULL) {
        a->file = a->map.yaml;
    }
    if (a->file == NULL) {
        snprintf(msg, MSG_MAX, PROG ": %s: missing the scenario file (see " PROG " --help)", sim ? "sim" : "plan");
        return -1;
    }
    return 0;
}

/* ---- plan ------------------------------------------------------------------------------------ */

static int write_svg(const args_t *a, const vp_scenario_t *scn, const vp_planner_t *p, const vp_path_t *path,
                     const vp_path_t *raw, char *msg)
{
    char title[256];
    vp_svg_t s;
    FILE *f = fopen(a->svg, "w");
    int rc;
    if (f == NULL) {
        snprintf(msg, MSG_MAX, PROG ": --svg: cannot write '%.200s'", a->svg);
        return -1;
    }
    if (path != NULL) {
        snprintf(title, sizeof title, "%.120s: %s diagram, %lu generators, length %.3f m (roadmap %.3f m)",
                 scn->name, diagram_name(a->diagram), (unsigned long)p->n_gen, (double)path->length,
                 (double)path->length_raw);
    } else {
        snprintf(title, sizeof title, "%.120s: %s diagram, %lu generators, no path", scn->name,
                 diagram_name(a->diagram), (unsigned long)p->n_gen);
    }
    vp_svg_begin(&s, f, scn->ws_min, scn->ws_max, 800.0, title);
    vp_svg_draw_plan(&s, p, scn->unknown, scn->n_unknown, path != NULL ? path->pts : NULL,
                     path != NULL ? path->n : 0, raw != NULL ? raw->pts : NULL, raw != NULL ? raw->n : 0,
                     scn->start, scn->goal);
    rc = vp_svg_end(&s);
    if (fclose(f) != 0 || rc != 0) {
        snprintf(msg, MSG_MAX, PROG ": --svg: write error on '%.200s'", a->svg);
        return -1;
    }
    return 0;
}

static int run_plan(const args_t *a)
{
    vp_scenario_t scn;
    vp_scn_error_t err;
    vp_planner_t *p = NULL;
    vp_path_t *path = NULL, *raw = NULL;
    vp_plan_opts_t opts;
    vp_err_t e;
    char msg[MSG_MAX];
    int rc = EXIT_INTERNAL;

    switch (a->map.yaml != NULL ? vp_gridmap_scenario(&a->map, &scn, NULL, &err)
                                : vp_scenario_load(a->file, &scn, &err, stderr)) {
    case VP_SCN_OK: break;
    case VP_SCN_CAPACITY: print_error("capacity", err.msg); return EXIT_CAPACITY;
    case VP_SCN_NOMEM: print_error("error", err.msg); return EXIT_INTERNAL;
    default: print_error("invalid", err.msg); return EXIT_INVALID;
    }

    /* hundreds of MB at host capacity, mostly untouched zero pages: never on the stack */
    p = calloc(1, sizeof *p);
    path = calloc(1, sizeof *path);
    if (p == NULL || path == NULL) {
        snprintf(msg, sizeof msg, PROG ": out of memory for the planner (%zu bytes)", sizeof *p);
        print_error("error", msg);
        goto done;
    }

    switch (vp_scenario_setup_planner(a->file, &scn, a->diagram, p, &err)) {
    case VP_SCN_OK: break;
    case VP_SCN_CAPACITY: print_error("capacity", err.msg); rc = EXIT_CAPACITY; goto done;
    case VP_SCN_NOMEM: print_error("error", err.msg); goto done;
    default: print_error("invalid", err.msg); rc = EXIT_INVALID; goto done;
    }

    e = vp_planner_build(p);
    if (e != VP_OK) {
        snprintf(msg, sizeof msg, "%s: building the %s diagram of %zu obstacles: %s", a->file,
                 diagram_name(a->diagram), scn.n_obst, vp_strerror(e));
        if (e == VP_ERR_RANGE && a->diagram == VP_DIAGRAM_VORONOI) {
            /* every inflated circle passed the scenario's range check: only voronoi mode's merge makes a
             * circle beyond VP_COORD_MAX (docs/model.md, G4). The map, not the program, is at fault. */
            snprintf(msg, sizeof msg, "%s: obstacles: " VP_MERGE_RANGE_MSG, a->file);
            print_error("invalid", msg);
            rc = EXIT_INVALID;
        } else if (e == VP_ERR_CAPACITY) {
            print_error("capacity", msg);
            rc = EXIT_CAPACITY;
        } else {
            print_error("error", msg);
        }
        goto done;
    }

    vp_plan_opts_default(&opts);
    opts.search = a->search;
    opts.shortcut = a->shortcut;
    opts.path = a->path;
    opts.clearance = (vp_real)a->clearance;
    opts.count_both = true;
    e = vp_planner_plan(p, scn.start, scn.goal, &opts, path);
    switch (e) {
    case VP_OK:
        rc = EXIT_PATH;
        break;
    case VP_ERR_NO_PATH:
        rc = EXIT_NO_PATH;
        break;
    case VP_ERR_CAPACITY:
        snprintf(msg, sizeof msg, "%s: planning: %s", a->file, vp_strerror(e));
        print_error("capacity", msg);
        rc = EXIT_CAPACITY;
        goto done;
    case VP_ERR_INVALID:
    case VP_ERR_OUTSIDE:
    case VP_ERR_COLLISION:
        snprintf(msg, sizeof msg, "%s: start or goal: %s", a->file, vp_strerror(e));
        print_error("invalid", msg);
        rc = EXIT_INVALID;
        goto done;
    default:
        snprintf(msg, sizeof msg, "%s: planning: %s", a->file, vp_strerror(e));
        print_error("error", msg);
        rc = EXIT_INTERNAL;
        goto done;
    }

    if (a->svg != NULL) {
        /* the raw roadmap path, drawn when the shortcut changed it: the same plan without the pass */
        if (rc == EXIT_PATH && a->shortcut) {
            vp_plan_opts_t ro = opts;
            ro.shortcut = false;
            ro.count_both = false;
            raw = calloc(1, sizeof *raw);
            if (raw == NULL || vp_planner_plan(p, scn.start, scn.goal, &ro, raw) != VP_OK) {
                free(raw);
                raw = NULL;
            }
        }
        if (write_svg(a, &scn, p, rc == EXIT_PATH ? path : NULL, raw, msg) != 0) {
            print_error("error", msg);
            rc = EXIT_INTERNAL;
            goto done;
        }
    }

    if (rc == EXIT_PATH) {
        print_path(&scn, a, p, path);
    } else {
        snprintf(msg, sizeof msg, "%s: no path from start to goal (%s diagram, %lu generators)", a->file,
                 diagram_name(a->diagram), (unsigned long)p->n_gen);
        print_no_path(&scn, a, p, msg);
    }

done:
    free(raw);
    free(path);
    free(p);
    vp_scenario_free(&scn);
    if (fflush(stdout) != 0 && rc != EXIT_INTERNAL) {
        fprintf(stderr, PROG ": write error on stdout\n");
        rc = EXIT_INTERNAL;
    }
    return rc;
}

/* ---- sim ------------------------------------------------------------------------------------- */

static int run_sim(const args_t *a)
{
    vp_scenario_t scn;
    vp_scn_error_t err;
    vp_planner_t *p = NULL;
    vp_sim_opts_t o;
    vp_sim_result_t r;
    char msg[MSG_MAX];
    int rc = EXIT_INTERNAL;

    memset(&r, 0, sizeof r);
    switch (vp_scenario_load(a->file, &scn, &err, stderr)) {
    case VP_SCN_OK: break;
    case VP_SCN_CAPACITY: print_error("capacity", err.msg); return EXIT_CAPACITY;
    case VP_SCN_NOMEM: print_error("error", err.msg); return EXIT_INTERNAL;
    default: print_error("invalid", err.msg); return EXIT_INVALID;
    }
    p = calloc(1, sizeof *p); /* hundreds of MB at host capacity, mostly untouched: never on the stack */
    if (p == NULL) {
        snprintf(msg, sizeof msg, PROG ": out of memory for the planner (%zu bytes)", sizeof *p);
        print_error("error", msg);
        goto done;
    }
    vp_sim_opts_default(&o);
    o.dt = a->dt;
    o.diagram = a->diagram;
    o.plan.search = a->search;
    o.plan.shortcut = a->shortcut;
    o.plan.path = a->path;
    o.plan.clearance = (vp_real)a->clearance;
    switch (vp_sim_run(a->file, &scn, p, &o, &r)) {
    case VP_SIM_REACHED: rc = EXIT_PATH; break;
    case VP_SIM_NO_PATH: rc = EXIT_NO_PATH; break;
    case VP_SIM_INVALID: rc = EXIT_INVALID; break;
    case VP_SIM_CAPACITY: rc = EXIT_CAPACITY; break;
    default: rc = EXIT_INTERNAL; break;
    }
    if (a->svg != NULL && r.n_traj > 0) {
        FILE *f = fopen(a->svg, "w");
        int wrc;
        if (f == NULL) {
            snprintf(msg, sizeof msg, PROG ": --svg: cannot write '%.200s'", a->svg);
            print_error("error", msg);
            rc = EXIT_INTERNAL;
            goto done;
        }
        wrc = vp_sim_write_svg(f, &scn, p, &o, &r);
        if (fclose(f) != 0 || wrc != 0) {
            snprintf(msg, sizeof msg, PROG ": --svg: write error on '%.200s'", a->svg);
            print_error("error", msg);
            rc = EXIT_INTERNAL;
            goto done;
        }
    }
    if (r.status != VP_SIM_REACHED) {
        fprintf(stderr, "%s\n", r.msg);
    }
    vp_sim_write_json(stdout, &scn, &o, &r);

done:
    vp_sim_result_free(&r);
    free(p);
    vp_scenario_free(&scn);
    if (fflush(stdout) != 0 && rc != EXIT_INTERNAL) {
        fprintf(stderr, PROG ": write error on stdout\n");
        rc = EXIT_INTERNAL;
    }
    return rc;
}

/* ---- map2scenario ---------------------------------------------------------------------------- */

static int run_map2scenario(int argc, char **argv)
{
    vp_gridmap_args_t g;
    vp_gridmap_stats_t s;
    vp_scenario_t scn;
    vp_scn_error_t err;
    char msg[MSG_MAX];
    vp_gridmap_args_init(&g);
    for (int i = 2; i < argc; i++) {
        int gm = vp_gridmap_option(argc, argv, &i, false, &g, msg, MSG_MAX);
        if (gm < 0) {
            fprintf(stderr, "%s\n", msg);
            return EXIT_INVALID;
        }
        if (gm > 0) {
            continue;
        }
        if ((argv[i][0] == '-' && argv[i][1] != '\0') || g.yaml != NULL) {
            fprintf(stderr, PROG ": map2scenario: unexpected argument '%.64s' (see " PROG " --help)\n", argv[i]);
            return EXIT_INVALID;
        }
        g.yaml = argv[i];
    }
    if (g.yaml == NULL) {
        fprintf(stderr, PROG ": map2scenario: missing the map file (see " PROG " --help)\n");
        return EXIT_INVALID;
    }
    switch (vp_gridmap_scenario(&g, &scn, &s, &err)) {
    case VP_SCN_OK: break;
    case VP_SCN_CAPACITY: fprintf(stderr, "%s\n", err.msg); return EXIT_CAPACITY;
    case VP_SCN_NOMEM: fprintf(stderr, "%s\n", err.msg); return EXIT_INTERNAL;
    default: fprintf(stderr, "%s\n", err.msg); return EXIT_INVALID;
    }
    fprintf(stderr, "%s: %zu cells, %zu occupied, %zu unknown (%s), %zu boundary cells -> %zu obstacles (tolerance %g m)\n",
            g.yaml, s.cells, s.occupied, s.unknown, g.unknown_free ? "free" : "occupied", s.boundary, s.pieces,
            g.tolerance);
    if (vp_gridmap_write_scenario(stdout, &scn) != 0 || fflush(stdout) != 0) {
        fprintf(stderr, PROG ": write error on stdout\n");
        vp_scenario_free(&scn);
        return EXIT_INTERNAL;
    }
    vp_scenario_free(&scn);
    return EXIT_PATH;
}

int main(int argc, char **argv)
{
    char msg[MSG_MAX];
    args_t a;
    if (argc < 2) {
        fputs(usage_text, stderr);
        print_error("invalid", PROG ": missing command (see " PROG " --help)");
        return EXIT_INVALID;
    }
    if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "help") == 0) {
        print_help();
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf(PROG " (voroplan) " VP_VERSION_STRING "\n");
        return 0;
    }
    if (strcmp(argv[1], "plan") == 0 || strcmp(argv[1], "sim") == 0) {
        bool sim = strcmp(argv[1], "sim") == 0;
        switch (parse_args(argc, argv, sim, &a, msg)) {
        case 0: return sim ? run_sim(&a) : run_plan(&a);
        case 1: return 0;
        default: print_error("invalid", msg); return EXIT_INVALID;
        }
    }
    if (strcmp(argv[1], "map2scenario") == 0) {
        return run_map2scenario(argc, argv);
    }
    snprintf(msg, sizeof msg, PROG ": unknown command '%.64s' (see " PROG " --help)", argv[1]);
    print_error("invalid", msg);
    return EXIT_INVALID;
}
