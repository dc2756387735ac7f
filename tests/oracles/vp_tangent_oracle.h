/*
 * vp_tangent_oracle.h — the exact shortest path among discs in a rectangle, for the tests.
 *
 * Independent of lib/: its own geometry (trigonometric tangents, breakpoints by circle intersections),
 * plain double, heap allocation. The full tangent visibility graph: every bitangent of every pair of
 * circles, the tangents from start and goal, arcs along the circles between consecutive breakpoints
 * (tangent points and circle/circle, circle/wall crossings), Dijkstra. O(n^3) for n discs.
 *
 * The model (the same as lib/src/vp_path.c states it, written again here):
 * - the path runs inside the rectangle [lo, hi] and outside the open discs;
 * - start or goal may lie inside discs (a margin of an obstacle, not a collision): a segment that
 *   starts inside a disc must move straight away from its centre (never closer) and end outside it;
 *   a segment that ends inside a disc (the goal) likewise, read backwards; no segment both starts and
 *   ends inside the same disc; no other point of the path is inside a disc. Where a segment leaving the start along the boundary of the allowed
 *   cone of directions leaves the last of the start's discs, the path may bend (the exit point on
 *   that disc), and the same for the goal; where start and goal lie inside one disc, the path may bend
 *   at a point of that disc's circle between a segment from the start and one to the goal (the
 *   bounce: it leaves the disc and comes back; the best such point over the circle).
 */
#ifndef VP_TANGENT_ORACLE_H
#define VP_TANGENT_ORACLE_H

typedef struct {
    double x, y, r;
} orc_disc_t;

typedef struct {
    double lox, loy, hix, hiy; /* the rectangle the path stays in */
    double tol;                /* absolute tolerance of "touches" (0: 1e-11 * scale, as the library in double) */
} orc_box_t;

/* The shortest path length from (sx, sy) to (gx, gy). Returns 0 and *len, or 1 (no path), or -1
 * (out of memory). */
int orc_shortest(const orc_disc_t *d, int n, const orc_box_t *box, double sx, double sy, double gx,
                 double gy, double *len);

/* Check a polyline pts[0..m) (x, y pairs) against the model: every vertex inside the box (within tol),
 * every segment obeys the disc rule above within tol (a segment from or to a margin, or both: it
 * never comes closer to the disc's centre than its ends inside, by more than the distance tol). Returns 0 when safe, else the index of the first
 * bad segment + 1; *why says what. */
int orc_polyline_check(const orc_disc_t *d, int n, const orc_box_t *box, const double *pts, int m,
                       double tol, const char **why);

#endif
