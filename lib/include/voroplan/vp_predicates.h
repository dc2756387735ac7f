/*
 * vp_predicates.h — exact geometric predicates on grid points.
 *
 * Coordinates are signed 32-bit grid values (2^-VP_GRID_BITS m, see vp_config.h), weights are
 * non-negative 64-bit values below 2^62 (squared grid radii). Every predicate returns the exact sign of
 * its determinant (+1, 0, -1): intermediate values are held in fixed-width integers of 192 bits, so no
 * rounding, no epsilon and no overflow can occur for any input in range. The in-circle and power tests
 * first try a floating-point filter with a proven error bound (VP_PRED_FILTER) and run the integer
 * path only when it cannot decide; the results are the same. Cost of the integer path: a few dozen integer
 * multiplications, no division, no floating point; stack at -Os: power test 264 B on Cortex-M4F,
 * 328 B on Cortex-M0+ (orientation under 100 B).
 */
#ifndef VP_PREDICATES_H
#define VP_PREDICATES_H

#include "vp_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int32_t x, y;
} vp_ipoint_t;

/* Snap a coordinate (metres) to the grid: round(v * 2^VP_GRID_BITS), ties toward +infinity (exact).
 * Returns VP_OK, VP_ERR_INVALID for NaN/Inf, VP_ERR_RANGE for |v| > VP_COORD_MAX. */
vp_err_t vp_grid_from_real(vp_real v, int32_t *out) VP_CHECK_RESULT;
/* The grid value back in metres (rounded to vp_real). */
vp_real vp_grid_to_real(int32_t g);
/* Squared grid radius as a power-diagram weight: r_grid^2, r_grid = round(r * 2^VP_GRID_BITS).
 * Returns VP_OK, VP_ERR_INVALID (NaN/Inf or r < 0), VP_ERR_RANGE (r > VP_COORD_MAX). */
vp_err_t vp_grid_weight(vp_real r, int64_t *out) VP_CHECK_RESULT;

/* Power comparison at grid point q: the sign of pow_a(q) - pow_b(q), pow_p(q) = |q - p|^2 - wp (weights
 * of any int64 value; 0 for the Euclidean distance). */
int vp_power_cmp(vp_ipoint_t q, vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb);

/* The same difference pow_a(q) - pow_b(q), weights w[0] of a and w[1] of b, in square grid units: its
 * exact value rounded to vp_real (within a few ulps: one rounding per 32-bit limb; 0 only when it is 0).
 * The constructions that need a power bisector or a power near q take it from here: in floating point
 * the powers of a circle kilometres away cancel (fuzz G41: a crossing 1 mm off in float, 21 km from the
 * circle's centre). Arguments by pointer: it runs on the firmware's deepest stack. */
vp_real vp_power_diff(const vp_ipoint_t *q, const vp_ipoint_t *a, const vp_ipoint_t *b, const int64_t w[2]);

/* Orientation: +1 if a, b, c turn counter-clockwise, -1 clockwise, 0 collinear (or coincident). */
int vp_orient(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c);

/* The power centre of grid points a, b, c with weights wa, wb, wc (weights 0: the circumcentre) in
 * metres, its exact value rounded once to nearest (ties to even): it depends only on the centre, not on
 * which three generators name it (the triangles of an exactly cocircular vertex agree to the bit: fuzz
 * G9's variant), and no cancellation loses it (fuzz G15: float numerators cancelled to 0, a vertex 12 km
 * off). False when a, b, c are collinear. Cost: where the compiler has a 128-bit integer (64-bit
 * hosts), exact numerators in it and one integer division per coordinate, whose remainder decides the
 * rounding; elsewhere (Cortex-M) vp_power_centre_portable. */
bool vp_power_centre(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb, const vp_ipoint_t *c,
                     int64_t wc, vp_vec2_t *out);
/* The portable evaluation of vp_power_centre (192-bit limbs, a floating-point quotient corrected by its
 * exact remainder): what vp_power_centre runs where the compiler has no 128-bit integer (Cortex-M), and
 * the oracle its 128-bit evaluation is tested against on hosts (the same results, bit for bit). */
bool vp_power_centre_portable(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb,
                              const vp_ipoint_t *c, int64_t wc, vp_vec2_t *out);

/* Sign of the dot product (b - a) . (c - a). */
int vp_dot_sign(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c);

/* In-circle: for a, b, c counter-clockwise, +1 if d lies strictly inside their circumcircle,
 * 0 on it, -1 outside. (Equals vp_power_test with all weights 0.) */
int vp_incircle(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c, vp_ipoint_t d);

/* Power (orthocircle) test of the regular triangulation: for a, b, c counter-clockwise with weights
 * wa, wb, wc, +1 if the weighted point (d, wd) is in conflict with the triangle (its lifted point
 * (d, |d|^2 - wd) lies strictly below the plane through the lifted a, b, c), 0 on it, -1 above.
 * The determinant is | a-d, |a-d|^2 - (wa-wd) ; b-d, ... ; c-d, ... |. */
int vp_power_test(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc,
                  vp_ipoint_t d, int64_t wd);

/* The exact integer evaluations of the two tests above, without the floating-point filter (the
 * oracle the filter is tested against; same contract and results). */
int vp_incircle_exact(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c, vp_ipoint_t d);
int vp_power_test_exact(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc,
                        vp_ipoint_t d, int64_t wd);

#if VP_PRED_FILTER
/* The floating-point filter alone (VP_PRED_FILTER, vp_config.h): the sign of the determinant (+1 or
 * -1) when its rounding error provably cannot change it, 0 when uncertain (then vp_incircle /
 * vp_power_test run the exact path). Never wrong; 0 for every exactly degenerate input. The power
 * filter returns 0 for weights outside [0, 2^62). Cost: about 30 floating-point operations. */
int vp_incircle_filter(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c, vp_ipoint_t d);
int vp_power_test_filter(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc,
                         vp_ipoint_t d, int64_t wd);
#endif

/* The same test in one dimension, for collinear a, b, d with a != b: +1 if (d, wd) is in conflict with
 * the segment ab (its lifted value lies strictly below the line through the lifted a and b, evaluated
 * at d), 0 on it, -1 above. With zero weights: +1 exactly when d lies strictly between a and b.
 * Result is unspecified (but defined) if the points are not collinear or a == b. */
int vp_power_test1d(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t d, int64_t wd);

#ifdef __cplusplus
}
#endif

#endif /* VP_PREDICATES_H */
