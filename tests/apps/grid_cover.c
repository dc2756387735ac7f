/*
 * grid_cover — occupancy-grid maps in the cover obstacle model (issue 11, item 5).
 *
 *   grid_cover bench MAP.yaml --start X,Y --goal X,Y --robot-radius R [--safety S] [--tolerance T]
 *                    [--unknown-free] [--model cover|circumscribed] [--runs N]
 *       The stages of `vp_plan plan --map` timed one by one, N runs (default 3), one JSON line each:
 *       import (YAML + PGM + boundary pieces, vp_gridmap_scenario), setup (vp_scenario_setup_planner:
 *       the obstacles added, start and goal checked), build (vp_planner_build: covers, diagram,
 *       roadmap), plan (vp_planner_plan, the improved Dijkstra only, the default shortcut path);
 *       CPU seconds (CLOCK_PROCESS_CPUTIME_ID) and wall seconds (CLOCK_MONOTONIC) of each, the
 *       obstacles, the planner's generators, the path length. A figure tool, not a test.
 *
 *   grid_cover outline DIR
 *       The test that a solid region costs its outline, not its area, in the cover model: it writes
 *       maps of one solid square block of side n = 40, 80, 160, 320 cells (0.05 m per cell, a free
 *       margin round it), imports and builds each in the cover model, and checks that the planner's
 *       generators grow with the side (each doubling at most 2.2 times as many) and stay below
 *       2 per boundary cell, where the area grows 4 times per doubling; and that the generators equal
 *       the sum of vp_cover's circles over the import's pieces (the planner covers each piece).
 *       Exit 0 when every check holds.
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vp_gridmap.h"
#include "vp_scenario.h"

static double cpu_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static double wall_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* generators in use (slots freed by removals do not count; a fresh build has none) */
static size_t generators(const vp_planner_t *p)
{
    return p->n_gen;
}

static int bench(int argc, char **argv)
{
    vp_gridmap_args_t g;
    vp_scn_model_t model = VP_SCN_MODEL_COVER;
    int runs = 3;
    char msg[512];
    vp_planner_t *p = calloc(1, sizeof *p);
    vp_path_t *path = calloc(1, sizeof *path);
    if (p == NULL || path == NULL) {
        fprintf(stderr, "grid_cover: out of memory\n");
        return 1;
    }
    vp_gridmap_args_init(&g);
    if (argc < 3) {
        fprintf(stderr, "grid_cover bench MAP.yaml --start X,Y --goal X,Y --robot-radius R [...]\n");
        return 2;
    }
    g.yaml = argv[2];
    for (int i = 3; i < argc; i++) {
        int r = vp_gridmap_option(argc, argv, &i, false, &g, msg, sizeof msg);
        if (r < 0) {
            fprintf(stderr, "%s\n", msg);
            return 2;
        }
        if (r > 0) {
            continue;
        }
        if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            runs = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--model") == 0 && i + 1 < argc) {
            i++;
            model = strcmp(argv[i], "circumscribed") == 0 ? VP_SCN_MODEL_CIRCUMSCRIBED : VP_SCN_MODEL_COVER;
        } else {
            fprintf(stderr, "grid_cover: unexpected argument '%s'\n", argv[i]);
            return 2;
        }
    }
    for (int run = 0; run < runs; run++) {
        vp_scenario_t scn;
        vp_scn_error_t err;
        vp_gridmap_stats_t st;
        vp_plan_opts_t opts;
        vp_err_t e;
        double c0, w0, c1, w1, c2, w2, c3, w3, c4, w4;
        c0 = cpu_s();
        w0 = wall_s();
        if (vp_gridmap_scenario(&g, &scn, &st, &err) != VP_SCN_OK) {
            fprintf(stderr, "%s\n", err.msg);
            return 2;
        }
        scn.model = model;
        scn.tolerance = (vp_real)g.tolerance;
        c1 = cpu_s();
        w1 = wall_s();
        if (vp_scenario_setup_planner(g.yaml, &scn, VP_DIAGRAM_POWER, p, &err) != VP_SCN_OK) {
            fprintf(stderr, "%s\n", err.msg);
            return 2;
        }
        c2 = cpu_s();
        w2 = wall_s();
        e = vp_planner_build(p);
        c3 = cpu_s();
        w3 = wall_s();
        if (e != VP_OK) {
            fprintf(stderr, "grid_cover: build: %s\n", vp_strerror(e));
            return 1;
        }
        vp_plan_opts_default(&opts);
        e = vp_planner_plan(p, scn.start, scn.goal, &opts, path);
        c4 = cpu_s();
        w4 = wall_s();
        printf("{\"map\":\"%s\",\"model\":\"%s\",\"tolerance\":%g,\"run\":%d,\"cells\":%zu,\"blocked\":%zu,"
               "\"boundary\":%zu,\"obstacles\":%zu,\"generators\":%zu,\"plan\":\"%s\",\"length\":%.6f,"
               "\"cpu_s\":{\"import\":%.4f,\"setup\":%.4f,\"build\":%.4f,\"plan\":%.4f,\"total\":%.4f},"
               "\"wall_s\":{\"import\":%.4f,\"setup\":%.4f,\"build\":%.4f,\"plan\":%.4f,\"total\":%.4f}}\n",
               g.yaml, model == VP_SCN_MODEL_CIRCUMSCRIBED ? "circumscribed" : "cover", g.tolerance, run, st.cells,
               st.blocked, st.boundary, scn.n_obst, generators(p), e == VP_OK ? "ok" : vp_strerror(e),
               e == VP_OK ? (double)path->length : 0.0, c1 - c0, c2 - c1, c3 - c2, c4 - c3, c4 - c0, w1 - w0, w2 - w1,
               w3 - w2, w4 - w3, w4 - w0);
        vp_scenario_free(&scn);
    }
    free(p);
    free(path);
    return 0;
}

/* a map of side m cells, all free but a solid block of n x n cells at (off, off) */
static int write_block(const char *dir, int m, int n, int off, char *yaml, size_t yaml_max)
{
    char pgm[512];
    FILE *f;
    snprintf(pgm, sizeof pgm, "%s/block_%d.pgm", dir, n);
    snprintf(yaml, yaml_max, "%s/block_%d.yaml", dir, n);
    if ((f = fopen(pgm, "wb")) == NULL) {
        return -1;
    }
    fprintf(f, "P5\n%d %d\n255\n", m, m);
    for (int y = 0; y < m; y++) {
        for (int x = 0; x < m; x++) {
            int in = x >= off && x < off + n && y >= off && y < off + n;
            fputc(in ? 0 : 254, f);
        }
    }
    if (fclose(f) != 0 || (f = fopen(yaml, "w")) == NULL) {
        return -1;
    }
    fprintf(f, "image: block_%d.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
               "occupied_thresh: 0.65\nfree_thresh: 0.196\n", n);
    return fclose(f) == 0 ? 0 : -1;
}

static int outline(const char *dir)
{
    static const int sides[] = {40, 80, 160, 320};
    size_t prev = 0;
    int fails = 0;
    vp_planner_t *p = calloc(1, sizeof *p);
    vp_circle_t *buf = malloc(VP_MAX_GENERATORS * sizeof *buf);
    if (p == NULL || buf == NULL) {
        fprintf(stderr, "grid_cover: out of memory\n");
        return 1;
    }
    for (size_t k = 0; k < sizeof sides / sizeof sides[0]; k++) {
        int n = sides[k], m = n + 40;
        char yaml[512];
        vp_gridmap_args_t g;
        vp_scenario_t scn;
        vp_scn_error_t err;
        vp_gridmap_stats_t st;
        size_t gens, sum = 0;
        if (write_block(dir, m, n, 20, yaml, sizeof yaml) != 0) {
            fprintf(stderr, "grid_cover: cannot write the maps in %s\n", dir);
            return 1;
        }
        vp_gridmap_args_init(&g);
        g.yaml = yaml;
        g.start = (vp_vec2_t){0.5, 0.5};
        g.goal = (vp_vec2_t){(vp_real)(m * 0.05 - 0.5), (vp_real)(m * 0.05 - 0.5)};
        g.has_start = g.has_goal = g.has_radius = true;
        g.robot_radius = 0.2;
        if (vp_gridmap_scenario(&g, &scn, &st, &err) != VP_SCN_OK) {
            fprintf(stderr, "%s\n", err.msg);
            return 1;
        }
        if (scn.model != VP_SCN_MODEL_DEFAULT && scn.model != VP_SCN_MODEL_COVER) {
            fprintf(stderr, "FAIL: the import asks for another model than the cover\n");
            fails++;
        }
        if (vp_scenario_setup_planner(yaml, &scn, VP_DIAGRAM_POWER, p, &err) != VP_SCN_OK ||
            p->cfg.model != VP_MODEL_COVER || vp_planner_build(p) != VP_OK) {
            fprintf(stderr, "FAIL: block %d: setup or build in the cover model failed (%s)\n", n, err.msg);
            return 1;
        }
        gens = generators(p);
        for (size_t i = 0; i < scn.n_obst; i++) {
            size_t c = 0;
            if (vp_cover(&scn.obst[i], p->cfg.tolerance, buf, VP_MAX_GENERATORS, &c) != VP_OK) {
                fprintf(stderr, "FAIL: block %d: vp_cover refuses piece %zu\n", n, i);
                fails++;
            }
            sum += c;
        }
        printf("block %3d x %3d cells: %7zu blocked (area), %5zu boundary cells -> %4zu pieces, %4zu generators "
               "(sum of the pieces' covers %zu)\n",
               n, n, st.blocked, st.boundary, scn.n_obst, gens, sum);
        if (gens != sum) {
            fprintf(stderr, "FAIL: block %d: %zu generators, but the pieces' covers have %zu circles\n", n, gens, sum);
            fails++;
        }
        if ((double)gens > 2.0 * (double)st.boundary) {
            fprintf(stderr, "FAIL: block %d: %zu generators for %zu boundary cells\n", n, gens, st.boundary);
            fails++;
        }
        if (prev > 0 && (double)gens > 2.2 * (double)prev) {
            fprintf(stderr, "FAIL: block %d: %zu generators, %.2f times the half-side block's %zu (the area grows 4 "
                    "times, the outline 2)\n", n, gens, (double)gens / (double)prev, prev);
            fails++;
        }
        prev = gens;
        vp_scenario_free(&scn);
    }
    free(p);
    free(buf);
    if (fails == 0) {
        printf("grid_cover outline: generators grow with the outline in the cover model\n");
    }
    return fails == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "bench") == 0) {
        return bench(argc, argv);
    }
    if (argc == 3 && strcmp(argv[1], "outline") == 0) {
        return outline(argv[2]);
    }
    fprintf(stderr, "usage: grid_cover bench MAP.yaml --start X,Y --goal X,Y --robot-radius R [--safety S]\n"
                    "                        [--tolerance T] [--unknown-free] [--model cover|circumscribed] [--runs N]\n"
                    "       grid_cover outline DIR\n");
    return 2;
}
