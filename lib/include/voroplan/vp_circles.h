/*
 * vp_circles.h — obstacle shapes and their circles: validation, smallest enclosing circle,
 * distance to a shape, and the paper's merge of overlapping inflated circles.
 * No recursion; every loop is bounded by the number of vertices or circles passed in.
 */
#ifndef VP_CIRCLES_H
#define VP_CIRCLES_H

#include "vp_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Check one obstacle's shape. Circle: finite centre, finite radius > 0. Polygon: 3..VP_MAX_POLY_VERTS
 * finite vertices forming a strictly convex polygon of non-zero area, either orientation (collinear
 * consecutive vertices are rejected). Segment, capsule: as vp_segment_check (vp_cover.h).
 * Coordinates and radius must be within VP_COORD_MAX. Returns VP_OK, VP_ERR_INVALID or VP_ERR_RANGE. */
vp_err_t vp_obstacle_check(const vp_obstacle_t *ob) VP_CHECK_RESULT;

/* The polygon part of vp_obstacle_check: verts[0..n) strictly convex, finite, within VP_COORD_MAX. */
vp_err_t vp_polygon_check(const vp_vec2_t *verts, size_t n) VP_CHECK_RESULT;

/* Smallest circle enclosing n >= 1 points (iterative Welzl / move-to-front, no recursion; the input
 * array is not modified). O(n^3) worst case, intended for polygon vertex counts.
 * Returns VP_OK, VP_ERR_INVALID if n == 0. */
vp_err_t vp_enclosing_circle(const vp_vec2_t *pts, size_t n, vp_circle_t *out) VP_CHECK_RESULT;

/* The circumscribed circle of an obstacle's shape: the circle itself, or the smallest circle enclosing
 * the polygon (a segment: its rectangle's corners; a capsule: centred on the axis' midpoint). The obstacle must have passed vp_obstacle_check. */
vp_circle_t vp_obstacle_circle(const vp_obstacle_t *ob);

/* Smallest circle enclosing two circles (the larger one if it contains the other). */
vp_circle_t vp_circle_enclose2(vp_circle_t a, vp_circle_t b);

/* Signed distance from point p to the obstacle's shape: > 0 outside, <= 0 inside (a segment: its
 * rectangle, vp_segment_polygon; a capsule: the distance to its axis less the half-width). */
vp_real vp_obstacle_distance(const vp_obstacle_t *ob, vp_vec2_t p);

/* Distance from the segment [a, b] to the obstacle's shape: 0 if they meet, else the least distance
 * between a point of the segment and a point of the shape (a convex set: the distance is convex along
 * the segment). Cost O(vertices). */
vp_real vp_obstacle_segment_distance(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b);

/* Distance from point p to the segment [a, b]. */
vp_real vp_segment_point_distance(vp_vec2_t a, vp_vec2_t b, vp_vec2_t p);

/* The paper's merge (voronoi mode). circles[0..n) are circumscribed circles (not inflated); two are
 * merged while their circles inflated by `inflate` overlap or touch (|c1 - c2| <= r1 + r2 + 2*inflate);
 * the merged circle is vp_circle_enclose2 of the two, and merging repeats until no two overlap.
 * On return group[i] (i < n) is the index of the output circle that holds input circle i, out[0..*n_out)
 * are the merged circumscribed circles (not inflated), ordered by the smallest input index they hold.
 * out must hold n circles (it is also working storage past *n_out) and may be circles itself (the
 * merge in place); scratch must hold at least 2*n entries. A non-finite circle or a negative radius is VP_ERR_INVALID. The result does not depend on the order of the input other than
 * through the output order. Returns VP_OK, VP_ERR_INVALID (inflate < 0 or not finite).
 * Cost: O(n log n) per pass (sort and sweep on x), passes until nothing merges (at most n). */
/* The merge's touch test, exactly as vp_merge_circles evaluates it (this function): |a.c - b.c|^2 <=
 * ((a.r + b.r) + 2*inflate)^2 in vp_real, a and b not inflated. Symmetric in a and b (the sums and the
 * squared differences do not depend on the order). A local update that looks for the
 * merged circles a new one touches must decide with this test (and on the merged circles as the merge
 * computed them), so that it joins exactly what a merge of all the circles joins. */
bool vp_circles_touch(const vp_circle_t *a, const vp_circle_t *b, vp_real inflate);

vp_err_t vp_merge_circles(const vp_circle_t *circles, vp_idx_t n, vp_real inflate, vp_circle_t *out,
                          vp_idx_t *n_out, vp_idx_t *group, vp_idx_t *scratch) VP_CHECK_RESULT;

#ifdef __cplusplus
}
#endif

#endif /* VP_CIRCLES_H */
