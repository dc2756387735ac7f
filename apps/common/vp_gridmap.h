/*
 * vp_gridmap.h — occupancy-grid maps as ROS map_server writes them: a YAML file (image, resolution,
 * origin, negate, occupied_thresh, free_thresh, mode) and a PGM image (P5 binary or P2 ASCII, maxval up
 * to 65535). docs/gridmap.md describes the accepted subset and the import.
 *
 * Host code (malloc with checked sizes). Every input is validated here, at the edge: a rejected file
 * produces one line naming the file (and for the YAML the line and the key), e.g.
 *     maps/office.yaml:2: resolution: must be a finite number > 0 (got 'nan')
 *
 * The import turns the blocked cells (occupied, and unknown unless told otherwise) into convex polygon
 * obstacles through their BOUNDARY only: the blocked cells with a free 4-neighbour are covered by
 * axis-aligned rectangles of blocked cells whose circumscribed circle stays within `tolerance` of the
 * rectangle (half-diagonal - half the shorter side <= tolerance). The scenario asks for the cover model
 * at that tolerance, in which vp_cover keeps each such piece as one circle (its circumscribed circle is
 * within the tolerance), so the planner's generators are the pieces and a solid region costs its outline.
 */
#ifndef VP_GRIDMAP_H
#define VP_GRIDMAP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "voroplan/voroplan.h"
#include "vp_scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VP_GRID_MAX_SIDE 16384u       /* cells per side, checked before anything is allocated */
#define VP_GRID_YAML_MAX 65536u       /* bytes of the YAML file */
#define VP_GRID_PIECE_MAX_SIDE 16u    /* cells per side of one rectangle piece */
#define VP_GRID_DEFAULT_TOLERANCE 0.05 /* metres */

enum { VP_CELL_FREE = 0, VP_CELL_OCCUPIED = 1, VP_CELL_UNKNOWN = 2 };

typedef struct {
    char *image;               /* the image path as resolved (relative to the YAML file's directory) */
    uint32_t width, height;    /* cells */
    double resolution;         /* metres per cell */
    double origin_x, origin_y; /* the lower-left corner of the lower-left cell (yaw must be 0) */
    int negate;
    double occupied_thresh, free_thresh;
    uint32_t maxval;
    uint8_t *cell; /* width * height, row 0 = the image's top row, VP_CELL_* */
} vp_gridmap_t;

/* Read and classify a map (ROS trinary rule: p = (maxval - v) / maxval, or v / maxval when negate;
 * occupied if p > occupied_thresh, free if p < free_thresh, unknown otherwise). On failure *m is empty
 * (vp_gridmap_free harmless), err has the status (VP_SCN_INVALID, VP_SCN_IO, VP_SCN_NOMEM) and message. */
vp_scn_status_t vp_gridmap_load(const char *yaml_path, vp_gridmap_t *m, vp_scn_error_t *err);
void vp_gridmap_free(vp_gridmap_t *m);

/* Options of the import, as given on the command line (--map, --start, --goal, --robot-radius,
 * --safety, --tolerance, --unknown-free). */
typedef struct {
    const char *yaml;
    vp_vec2_t start, goal;
    double robot_radius, safety, tolerance;
    bool has_start, has_goal, has_radius;
    bool unknown_free;
} vp_gridmap_args_t;

/* What the import found (for messages and reports). */
typedef struct {
    size_t cells, occupied, unknown, blocked, boundary, pieces;
} vp_gridmap_stats_t;

void vp_gridmap_args_init(vp_gridmap_args_t *g);

/* argv[*i] is one of the options above (also --opt=value; --map only when with_map): consume it (and
 * its value) and return 1; return 0 when it is not one of them; -1 with msg filled on a bad value. */
int vp_gridmap_option(int argc, char **argv, int *i, bool with_map, vp_gridmap_args_t *g, char *msg,
                      size_t msg_max);

/* The map as a scenario (workspace = the map's extent, one polygon obstacle per boundary piece, ids
 * 1..n, model cover at g->tolerance): load, check the robot options, check start and goal against every blocked CELL (not only the
 * pieces: a point inside a solid region is rejected too), cut the boundary into pieces.
 * VP_SCN_CAPACITY when more pieces than VP_MAX_OBSTACLES are needed (the message gives the count).
 * stats may be NULL. Release *scn with vp_scenario_free. */
vp_scn_status_t vp_gridmap_scenario(const vp_gridmap_args_t *g, vp_scenario_t *scn, vp_gridmap_stats_t *stats,
                                    vp_scn_error_t *err);

/* Write a scenario as a voroplan-scenario/1 file (known obstacles only, its model and tolerance).
 * Returns 0 or -1 (write error). */
int vp_gridmap_write_scenario(FILE *f, const vp_scenario_t *scn);

#ifdef __cplusplus
}
#endif

#endif /* VP_GRIDMAP_H */
