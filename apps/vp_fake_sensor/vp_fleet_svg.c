/*
 * vp_fleet_svg — one SVG of a fleet run: the world of a scenario (workspace, known obstacles, the
 * unknown ones' true shapes) and every robot's trajectory from its vp_fake_sensor --track file (one
 * colour per robot, its start, its goal, its disc where it ended, the places it held). Used by
 * `tools/demo --fleet`.
 * usage: vp_fleet_svg SCENARIO.json OUT.svg TRACK...   (at most 12 tracks; exit 0, 2 usage or input)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "voroplan/voroplan.h"
#include "vp_scenario.h"
#include "vp_svg.h"

#define MAX_TRACKS 12

static const char *colors[MAX_TRACKS] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                                         "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#000000", "#aec7e8"};

/* the P lines of a track (x, y), and its W (holding) points */
static int read_track(const char *path, vp_vec2_t **pts, size_t *n, vp_vec2_t **holds, size_t *nh)
{
    FILE *f = fopen(path, "r");
    char line[256];
    size_t cap = 0, caph = 0;
    *pts = NULL;
    *holds = NULL;
    *n = *nh = 0;
    if (f == NULL) {
        fprintf(stderr, "vp_fleet_svg: %s: cannot read\n", path);
        return 2;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        char k;
        double t, a, b;
        if (sscanf(line, "%c %lf %lf %lf", &k, &t, &a, &b) != 4) {
            fprintf(stderr, "vp_fleet_svg: %s: bad line: %s", path, line);
            fclose(f);
            return 2;
        }
        if (k == 'P' || k == 'W') {
            vp_vec2_t **arr = k == 'P' ? pts : holds;
            size_t *cnt = k == 'P' ? n : nh, *cp = k == 'P' ? &cap : &caph;
            if (*cnt == *cp) {
                vp_vec2_t *t2;
                *cp = *cp == 0 ? 256 : 2 * *cp;
                t2 = realloc(*arr, *cp * sizeof *t2);
                if (t2 == NULL) {
                    fclose(f);
                    return 2;
                }
                *arr = t2;
            }
            (*arr)[*cnt].x = (vp_real)a;
            (*arr)[*cnt].y = (vp_real)b;
            (*cnt)++;
        }
    }
    fclose(f);
    return 0;
}

int main(int argc, char **argv)
{
    vp_scenario_t scn;
    vp_scn_error_t err;
    vp_svg_t s;
    FILE *f;
    char title[160];
    int rc = 0;
    if (argc < 4 || argc - 3 > MAX_TRACKS) {
        fprintf(stderr, "usage: vp_fleet_svg SCENARIO.json OUT.svg TRACK... (1..%d tracks)\n", MAX_TRACKS);
        return 2;
    }
    memset(&scn, 0, sizeof scn);
    if (vp_scenario_load(argv[1], &scn, &err, stderr) != VP_SCN_OK) {
        fprintf(stderr, "%s\n", err.msg);
        return 2;
    }
    f = fopen(argv[2], "w");
    if (f == NULL) {
        fprintf(stderr, "vp_fleet_svg: %s: cannot write\n", argv[2]);
        vp_scenario_free(&scn);
        return 2;
    }
    snprintf(title, sizeof title, "fleet: %d robots (vp_daemon --fleet, vp_fake_sensor --fleet)", argc - 3);
    vp_svg_begin_rows(&s, f, scn.ws_min, scn.ws_max, 900.0, title, 2);
    vp_svg_rect(&s, scn.ws_min, scn.ws_max, &VP_SVG_WORKSPACE);
    vp_svg_obstacles(&s, scn.obst, scn.n_obst, &VP_SVG_OBSTACLE);
    vp_svg_obstacles(&s, scn.unknown, scn.n_unknown, &VP_SVG_UNKNOWN);
    vp_svg_legend(&s, "known obstacle", &VP_SVG_OBSTACLE, false);
    vp_svg_legend(&s, "unknown (found by one robot, shared)", &VP_SVG_UNKNOWN, false);
    for (int i = 3; i < argc && rc == 0; i++) {
        vp_vec2_t *pts, *holds;
        size_t n, nh;
        vp_svg_style_t line = {colors[i - 3], "none", 2.0, NULL, 0.0};
        vp_svg_style_t disc = {colors[i - 3], colors[i - 3], 1.0, NULL, 0.25};
        char label[32];
        rc = read_track(argv[i], &pts, &n, &holds, &nh);
        if (rc == 0 && n > 0) {
            vp_svg_polyline(&s, pts, n, &line);
            vp_svg_circle(&s, pts[0], (double)scn.robot_radius, &disc);
            vp_svg_circle(&s, pts[n - 1u], (double)scn.robot_radius, &disc);
            vp_svg_dot(&s, pts[0], 3.0, &line);
            for (size_t j = 0; j < nh; j++) {
                vp_svg_dot(&s, holds[j], 5.0, &line);
            }
            snprintf(label, sizeof label, "robot %d", i - 2);
            vp_svg_text(&s, pts[0], 6.0, -6.0, 12.0, colors[i - 3], label);
            vp_svg_legend(&s, label, &line, true);
        }
        free(pts);
        free(holds);
    }
    if (vp_svg_end(&s) != 0 || fclose(f) != 0) {
        fprintf(stderr, "vp_fleet_svg: %s: write error\n", argv[2]);
        rc = 2;
    }
    vp_scenario_free(&scn);
    return rc;
}
