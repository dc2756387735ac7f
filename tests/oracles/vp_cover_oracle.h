/*
 * vp_cover_oracle.h — an independent checker of circle covers (lib/src/vp_cover.c), for the tests.
 *
 * Independent of lib/: its own shapes and distances, in long double (80-bit on x86 hosts; where long
 * double is double, as on Arm, the checker's own rounding is counted in its slack). A shape is a convex
 * polygon (either orientation), a capsule (the points within w of a segment) or a disc. The checks are
 * by dense sampling:
 *  - every circle within the tolerance: points on each circle's boundary (the farthest point of a disc
 *    from a convex set is on the disc's boundary) are within tol + slack of the shape; and, for the
 *    convex shapes here, the closed form: sd(centre) + r <= tol + slack (a disc lies within tol of a
 *    convex set exactly when that holds);
 *  - the shape inside the union: points on the shape's boundary (vertices included) and on a grid over
 *    its bounding box that fall inside the shape are within slack of some circle's disc.
 */
#ifndef VP_COVER_ORACLE_H
#define VP_COVER_ORACLE_H

#define ORC_COVER_MAX_VERTS 64

typedef enum { ORC_POLY = 0, ORC_CAPSULE = 1, ORC_DISC = 2 } orc_shape_kind_t;

typedef struct {
    int kind;
    int n;                          /* ORC_POLY: vertices */
    long double x[ORC_COVER_MAX_VERTS], y[ORC_COVER_MAX_VERTS];
    long double ax, ay, bx, by, w;  /* ORC_CAPSULE: axis a-b, half-width w; ORC_DISC: centre a, radius w */
} orc_shape_t;

typedef struct {
    long double x, y, r;
} orc_circle_t;

/* The exact rectangle of the wall a-b of half-width w (flat ends), as a 4-vertex polygon. */
void orc_shape_rect(orc_shape_t *s, long double ax, long double ay, long double bx, long double by,
                    long double w);

/* Signed distance from (px, py) to the shape: > 0 outside, <= 0 inside. */
long double orc_shape_sd(const orc_shape_t *s, long double px, long double py);

/* The report of one check: the worst excess of a circle's boundary over tol (max sd - tol, should be
 * <= slack), the worst uncovered distance of a shape point (should be <= slack), and where. */
typedef struct {
    long double worst_out;    /* max over sampled circle points of sd - tol */
    int worst_out_circle;
    long double worst_centre; /* max over circles of sd(centre) + r - tol */
    long double worst_uncov;  /* max over sampled shape points of min_i (|p - c_i| - r_i) */
    long double uncov_x, uncov_y;
    long samples;
} orc_cover_report_t;

/* Sample circles c[0..k) against shape s: per_circle points on each circle, per_edge + 1 points on each
 * edge (capsule: on each side and each end circle), (grid + 1)^2 points over the bounding box. Returns 0
 * when worst_out, worst_centre and worst_uncov are all <= slack, else 1. */
int orc_cover_check(const orc_shape_t *s, const orc_circle_t *c, int k, long double tol, long double slack,
                    int per_circle, int per_edge, int grid, orc_cover_report_t *rep);

#endif /* VP_COVER_ORACLE_H */
