/*
 * vp_types.h — the basic value types and the one error enum of voroplan.
 * Included by voroplan.h; users include voroplan.h only.
 */
#ifndef VP_TYPES_H
#define VP_TYPES_H

#include <stdbool.h>
#include "vp_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The one error enum. Every public function that can fail returns one of these. */
typedef enum {
    VP_OK = 0,
    VP_ERR_INVALID = -1,   /* a value is malformed: NaN/Inf, radius <= 0, degenerate or non-convex polygon,
                              inverted workspace, negative safety, unknown option */
    VP_ERR_CAPACITY = -2,  /* a compile-time capacity (vp_config.h) would be exceeded; state unchanged */
    VP_ERR_NO_PATH = -3,   /* start and goal are not connected in the free space of the model */
    VP_ERR_OUTSIDE = -4,   /* start or goal outside the workspace shrunk by the robot radius */
    VP_ERR_COLLISION = -5, /* start or goal closer than the robot radius to an obstacle's shape */
    VP_ERR_DUPLICATE = -6, /* an obstacle id is already in use */
    VP_ERR_NOT_FOUND = -7, /* no obstacle has that id */
    VP_ERR_STATE = -8,     /* call out of order (plan before build) */
    VP_ERR_RANGE = -9,     /* a coordinate or radius beyond VP_COORD_MAX */
    VP_ERR_INTERNAL = -10  /* an internal consistency check failed: a bug, reported instead of crashing */
} vp_err_t;

typedef struct {
    vp_real x, y;
} vp_vec2_t;

typedef struct {
    vp_vec2_t c;
    vp_real r;
} vp_circle_t;

typedef enum {
    VP_SHAPE_CIRCLE = 0,  /* circle: `circle` */
    VP_SHAPE_POLYGON = 1, /* convex polygon: verts[0..n_verts) */
    VP_SHAPE_SEGMENT = 2, /* wall with flat ends: the rectangle of axis verts[0]-verts[1], half-width circle.r */
    VP_SHAPE_CAPSULE = 3  /* wall with round ends: the points within circle.r of the segment verts[0]-verts[1] */
} vp_shape_t;

/* One obstacle with a caller-chosen id: a circle, a convex polygon (either orientation), or a wall
 * segment. A segment (VP_SHAPE_SEGMENT, VP_SHAPE_CAPSULE) uses the same fields, so the struct is
 * unchanged: verts[0] and verts[1] are the two ends of its axis (distinct), n_verts = 2, circle.r is half
 * its thickness, circle.c is unused; vp_segment_obstacle (vp_cover.h) fills them. The planner takes every
 * shape; in its cover model (the default in power mode) each obstacle becomes the circles of vp_cover. */
typedef struct {
    int32_t id;
    uint8_t shape;   /* vp_shape_t */
    uint8_t n_verts; /* polygon vertices used, 3..VP_MAX_POLY_VERTS; 0 for circles, 2 for segments */
    vp_circle_t circle;                  /* VP_SHAPE_CIRCLE: the shape itself; segments: circle.r */
    vp_vec2_t verts[VP_MAX_POLY_VERTS];  /* VP_SHAPE_POLYGON: the vertices; segments: verts[0..2) */
} vp_obstacle_t;

/* A short, static, English name for an error code ("capacity exceeded"). Never NULL. */
const char *vp_strerror(vp_err_t err);

#ifdef __cplusplus
}
#endif

#endif /* VP_TYPES_H */
