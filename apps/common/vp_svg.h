/*
 * vp_svg.h — draw maps, roadmaps and paths as SVG, in layers. Host code.
 *
 * A drawing maps the world rectangle [lo, hi] (metres, y up) onto a canvas of a given pixel width
 * (y down, flipped here), keeping the aspect ratio, with a margin for labels, a title and a scale bar.
 * Each layer is an SVG group (<g id="...">); layers are drawn in the order they are opened, so a
 * later layer lies on top. Map layers are clipped to the world rectangle, label layers are not.
 *
 *     vp_svg_t s;
 *     vp_svg_begin(&s, f, lo, hi, 800, "corridor");
 *     vp_svg_layer_begin(&s, "obstacles", true);  vp_svg_obstacles(&s, obst, n, &VP_SVG_OBSTACLE);
 *     vp_svg_layer_end(&s);
 *     ...
 *     if (vp_svg_end(&s) != 0) { write error }
 *
 * The Figure-2 layers of the paper are vp_svg_draw_plan(); a simulation adds its own layers (an old
 * path, a stop point) with the same primitives and styles.
 */
#ifndef VP_SVG_H
#define VP_SVG_H

#include <stdio.h>
#include "voroplan/voroplan.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How a shape is drawn. Strings are SVG colours ("#1f77b4", "none"); dash is a dasharray in pixels
 * ("6 4") or NULL for solid; widths are in pixels. */
typedef struct {
    const char *stroke;
    const char *fill;
    double stroke_px;
    const char *dash;
    double opacity; /* fill opacity, 0..1 */
} vp_svg_style_t;

/* The styles of the Figure-2 layers, for reuse (a sim draws an old path in VP_SVG_OLD_PATH, ...). */
extern const vp_svg_style_t VP_SVG_WORKSPACE, VP_SVG_OBSTACLE, VP_SVG_UNKNOWN, VP_SVG_INFLATED,
    VP_SVG_ROADMAP, VP_SVG_PATH_POINT, VP_SVG_PATH, VP_SVG_RAW_PATH, VP_SVG_OLD_PATH, VP_SVG_MARKER;
/* The simulation's layers (paper Figures 3-5): a detected obstacle's true shape and the circle the
 * planner was given, the driven trajectory, the sensor's sector at a stop point. */
extern const vp_svg_style_t VP_SVG_DETECTED, VP_SVG_DETECTED_CIRCLE, VP_SVG_TRAJECTORY, VP_SVG_SENSOR;
/* The circles each obstacle stands for, not inflated (vp_svg_cover). */
extern const vp_svg_style_t VP_SVG_COVER;

typedef struct {
    FILE *f;
    vp_vec2_t lo, hi;     /* world rectangle */
    double scale;         /* pixels per metre */
    double margin;        /* pixels around the world rectangle */
    double top;           /* pixels above the world rectangle (title) */
    double width, height; /* canvas, pixels */
    int depth;            /* open layers */
    double legend_x;      /* where the next legend entry goes, pixels */
    int legend_row;       /* the legend row it goes in */
    int legend_rows;      /* rows the canvas has room for */
} vp_svg_t;

/* Start a drawing of [lo, hi] (lo < hi) on f, width_px wide (height follows), with a title line
 * (may be NULL). */
void vp_svg_begin(vp_svg_t *s, FILE *f, vp_vec2_t lo, vp_vec2_t hi, double width_px, const char *title);
/* The same with room for legend_rows >= 1 legend rows (vp_svg_begin: 1). */
void vp_svg_begin_rows(vp_svg_t *s, FILE *f, vp_vec2_t lo, vp_vec2_t hi, double width_px, const char *title,
                       int legend_rows);
/* Finish: close open layers, draw the scale bar, close the document. Returns 0, or -1 if a write to
 * f failed (f is not closed here). */
int vp_svg_end(vp_svg_t *s);

/* Add an entry to the legend rows under the map: a line (line = true) or a filled swatch in st. An
 * entry that does not fit in the row goes to the next one, while there is one. */
void vp_svg_legend(vp_svg_t *s, const char *label, const vp_svg_style_t *st, bool line);

/* Open / close a layer. clip: clip it to the world rectangle. id: [A-Za-z0-9_-] only. */
void vp_svg_layer_begin(vp_svg_t *s, const char *id, bool clip);
void vp_svg_layer_end(vp_svg_t *s);

/* World to canvas. */
double vp_svg_x(const vp_svg_t *s, double x);
double vp_svg_y(const vp_svg_t *s, double y);

/* Primitives, in world coordinates (dot radius and text size in pixels). */
void vp_svg_line(vp_svg_t *s, vp_vec2_t a, vp_vec2_t b, const vp_svg_style_t *st);
void vp_svg_polyline(vp_svg_t *s, const vp_vec2_t *pts, size_t n, const vp_svg_style_t *st);
void vp_svg_polygon(vp_svg_t *s, const vp_vec2_t *pts, size_t n, const vp_svg_style_t *st);
void vp_svg_rect(vp_svg_t *s, vp_vec2_t lo, vp_vec2_t hi, const vp_svg_style_t *st);
void vp_svg_circle(vp_svg_t *s, vp_vec2_t c, double r, const vp_svg_style_t *st);
void vp_svg_dot(vp_svg_t *s, vp_vec2_t c, double r_px, const vp_svg_style_t *st);
/* The circular sector with apex c, radius r, opening fov_deg (0, 360] centred on heading (radians,
 * counter-clockwise from +x); 360 draws the disc. */
void vp_svg_sector(vp_svg_t *s, vp_vec2_t c, double r, double heading, double fov_deg, const vp_svg_style_t *st);
/* Text at p shifted by (dx_px, dy_px) on the canvas (dy down), escaped. */
void vp_svg_text(vp_svg_t *s, vp_vec2_t p, double dx_px, double dy_px, double size_px, const char *color,
                 const char *text);

/* The true shapes of obstacles, one element each: a circle, a polygon, a flat wall as its rectangle
 * (vp_segment_polygon), a round-ended wall as one outline (<path>: two sides, two half circles). */
void vp_svg_obstacles(vp_svg_t *s, const vp_obstacle_t *obst, size_t n, const vp_svg_style_t *st);
/* The circles each of the planner's obstacles stands for, NOT inflated, one <circle> each: in the cover
 * model of power mode its cover (vp_cover at cfg.tolerance: the circles of the planner's generators before
 * the robot radius and safety are added), else (and for a shape vp_cover refuses for the tolerance) its
 * circumscribed circle p->ocirc. Returns the number drawn: in power mode the planner's generators. */
size_t vp_svg_cover(vp_svg_t *s, const vp_planner_t *p, const vp_svg_style_t *st);
/* The planner's inflated circles (p->gen[].c, merged ones in voronoi mode). */
void vp_svg_inflated(vp_svg_t *s, const vp_planner_t *p, const vp_svg_style_t *st);
/* The roadmap: edges p->rm.edge[] between p->rm.pt[], and optionally its points as dots. */
void vp_svg_roadmap(vp_svg_t *s, const vp_planner_t *p, const vp_svg_style_t *edge_st,
                    const vp_svg_style_t *point_st);
/* A start (labelled B) and a goal (labelled E), as in the paper. */
void vp_svg_endpoints(vp_svg_t *s, vp_vec2_t start, vp_vec2_t goal);

/* Everything of the paper's Figure 2, each in its own layer: workspace, obstacles (true shapes),
 * unknown obstacles (outlined), cover circles ("cover"), inflated circles, roadmap, path points, raw
 * roadmap path (if raw != NULL and n_raw > 1), path (if n > 1), B and E. p must be built. */
void vp_svg_draw_plan(vp_svg_t *s, const vp_planner_t *p, const vp_obstacle_t *unknown, size_t n_unknown,
                      const vp_vec2_t *path, size_t n, const vp_vec2_t *raw, size_t n_raw, vp_vec2_t start,
                      vp_vec2_t goal);

#ifdef __cplusplus
}
#endif

#endif /* VP_SVG_H */
