/*
 * vp_ccd_geom.h — the fake sensor's geometry through libccd (GJK on convex shapes): a circular sector
 * (the sensor's field of view) against an obstacle's true shape (a circle, a convex polygon, or a wall:
 * VP_SHAPE_SEGMENT by its rectangle, VP_SHAPE_CAPSULE by its axis and radius), and the robot disc swept
 * along a segment (a capsule) against it. 2-D shapes are extruded to prisms z in [-1, 1] for libccd's 3-D
 * GJK, so two prisms meet exactly when the 2-D shapes do. A sector wider than 180 degrees is not
 * convex: it is tested as two sectors of half its opening. Host code.
 */
#ifndef VP_CCD_GEOM_H
#define VP_CCD_GEOM_H

#include <stdbool.h>
#include "voroplan/voroplan.h"

/* True when the closed sector (apex pos, radius range, opening fov_deg in (0, 360] centred on heading
 * radians) meets ob's shape. */
bool vp_ccd_sector_sees(const vp_obstacle_t *ob, vp_vec2_t pos, double heading, double range, double fov_deg);

/* True when the disc of radius r swept from a to b meets ob's shape. */
bool vp_ccd_capsule_hits(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b, double r);

#endif /* VP_CCD_GEOM_H */
