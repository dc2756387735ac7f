/*
 * vp_cover.h — cover an obstacle's true shape with k circles within a tolerance.
 *
 * The circumscribed circle of a wall is a disc as wide as the wall is long. vp_cover replaces a shape
 * by k circles whose union U contains the shape S and lies within `tolerance` of it:
 *     S ⊆ U  and  every point of U is within `tolerance` of S   (U ⊆ S ⊕ tolerance),
 * both exactly (in real arithmetic), whatever the rounding of vp_real (proof in vp_cover.c).
 * No heap, no recursion; every loop is bounded (see vp_cover's cost).
 */
#ifndef VP_COVER_H
#define VP_COVER_H

#include "vp_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fill *ob (id untouched) with the wall segment from a to b of the given thickness: VP_SHAPE_CAPSULE
 * when round_ends (the points within thickness / 2 of the segment), VP_SHAPE_SEGMENT otherwise (the
 * rectangle of length |b - a| and width thickness, flat ends through a and b).
 * Returns VP_OK, or what vp_segment_check returns for the result (then *ob is filled all the same). */
vp_err_t vp_segment_obstacle(vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b, vp_real thickness,
                             bool round_ends) VP_CHECK_RESULT;

/* Check a segment obstacle: shape VP_SHAPE_SEGMENT or VP_SHAPE_CAPSULE, n_verts == 2, finite ends that
 * differ, finite half-width circle.r > 0, all within VP_COORD_MAX. For VP_SHAPE_SEGMENT, also that its
 * rectangle (vp_segment_polygon) is a strictly convex polygon in vp_real (a wall thinner than the
 * rounding of its corners is not). Returns VP_OK, VP_ERR_INVALID or VP_ERR_RANGE. */
vp_err_t vp_segment_check(const vp_obstacle_t *ob) VP_CHECK_RESULT;

/* The rectangle of a VP_SHAPE_SEGMENT as a VP_SHAPE_POLYGON (4 vertices, same id): a + w, b + w, b - w,
 * a - w with w = (b - a) turned left, scaled to the half-width. Its corners are computed in vp_real, so
 * they are within 4 eps (|a| + |b| + half-width) of the exact rectangle's (eps = the machine epsilon);
 * this polygon is the shape vp_cover covers. Returns VP_OK, or VP_ERR_INVALID / VP_ERR_RANGE as
 * vp_segment_check. */
vp_err_t vp_segment_polygon(const vp_obstacle_t *seg, vp_obstacle_t *poly) VP_CHECK_RESULT;

/* Cover ob's shape with k circles within `tolerance` (> 0, metres): on VP_OK, out[0..k) are circles
 * whose union contains the shape and lies within `tolerance` of it, and *n_out = k.
 *  - circle: k = 1, the circle itself;
 *  - a shape whose circumscribed circle (vp_enclosing_circle of the vertices) is within the tolerance
 *    of it: k = 1, that circle (its radius rounded up a little);
 *  - capsule: k circles centred on the axis, evenly spaced from end to end, the fewest of that form;
 *  - convex polygon, segment (its rectangle): slabs across the polygon's thinnest direction, each
 *    slab cut into the fewest cells the greedy search finds, one circle per cell (k is near the least
 *    possible for walls: a 6 m x 0.3 m wall at tolerance 0.05 needs 26; any cover of it within 0.05
 *    needs at least 23, since no circle of radius above 0.2 fits and one of 0.2 covers 0.265 m of it).
 * `capacity` is the length of out. With out NULL (capacity 0) vp_cover only counts: VP_ERR_CAPACITY
 * (VP_OK for no shape) and *n_out = k, the capacity needed. With out given it stops as soon as it would
 * need more than `capacity` circles: VP_ERR_CAPACITY, *n_out > capacity (at least capacity + 1, not k),
 * out[0..capacity) overwritten; so a refusal costs about the capacity's work, not the whole cover's (fuzz
 * G53: a 9 km hexagon at 0.1 m took 30 s to refuse). The cover given is the same for every capacity of
 * at least its size (slab widths whose cells would pass the capacity are not tried; the widths such a
 * cover chooses never do); with less, VP_ERR_CAPACITY or a cover of at most `capacity` circles. ob must
 * not alias out.
 * Returns VP_OK, VP_ERR_CAPACITY, VP_ERR_INVALID (malformed shape as vp_obstacle_check or
 * vp_segment_check say, tolerance not finite or <= 0), VP_ERR_RANGE (coordinates beyond VP_COORD_MAX,
 * or a tolerance too small for vp_real at the shape's coordinates and size: the tolerance must be at
 * least 32 eps (|coordinates| + size) + 1024 eps (size + tolerance), eps the machine epsilon, (0.05 m
 * allows coordinates to about 10 km in float); or one that would need more than 2^20 slabs or cells in
 * one slab).
 * Cost: for n vertices, each cell tried costs O(n) (a distance and the farthest vertex); a slab tries
 * up to 72 widths plus 10 refinement steps, each a greedy pass over its cells with up to 16 bisection
 * steps per cell; most shapes stop after a few widths (no narrower slab can do better). Stack: the
 * frame (2 n + 12 reals) and one vp_obstacle_t (a segment's rectangle). */
vp_err_t vp_cover(const vp_obstacle_t *ob, vp_real tolerance, vp_circle_t *out, size_t capacity,
                  size_t *n_out) VP_CHECK_RESULT;

#ifdef __cplusplus
}
#endif

#endif /* VP_COVER_H */
