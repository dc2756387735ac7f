/*
 * fuzz_check.h — the fuzz harnesses' own geometry and path checks, in double, sharing nothing with
 * lib/ (distances come from tests/apps/check_util.c; the enclosing circle and the no-path
 * cross-checks are here). A failed check prints "FINDING <kind>: ..." and aborts, which libFuzzer
 * records as a crash (the artifact is the input).
 *
 * Tolerance (fz_world_t.tol): a path point or a segment may come closer to a true shape than the
 * robot radius, and leave the shrunk workspace, by at most
 *     tol = 2^-16 m + k * (scale + 1),  k = 1e-5 (float) or 1e-10 (double),
 * where scale is the largest |coordinate| of the workspace. 2^-16 m is the library's grid (centres and
 * radii are snapped to it, README "Exactness"); k*(scale+1) is about 84 float ULPs (2^-23 relative) or
 * 450,000 double ULPs at the scale: a few roundings of constructed points (circumcentres, cut points),
 * and 2.5x (float) / 10x (double) the relative tolerance the library itself grants its clearance checks
 * (VP_CLEAR_EPS in lib/src/vp_planner.c). Anything beyond that is a real collision.
 *
 * No-path cross-checks (power mode, which promises completeness in the circle model): the model is the
 * workspace shrunk by the robot radius minus the open discs of radius (smallest enclosing circle of the
 * shape + robot radius + safety). Both checks are conservative — they only claim a path exists when it
 * does with a margin of `np_margin` (1e-4 * (scale + 1) + 1e-3 m) — so a claim is a finding:
 *   - the straight start-goal segment is free with that margin;
 *   - a grid of cells over the shrunk workspace, a cell free when its whole square is (every disc at
 *     least the margin away from the square); start and goal each in a free cell, and the free cells
 *     4-connected between them (adjacent free squares: the segment between their centres is free).
 */
#ifndef FUZZ_CHECK_H
#define FUZZ_CHECK_H

#include "check_util.h"

#define FZ_MAX_SHAPES 12100
#define FZ_GRID 48

typedef struct {
    pt_t lo, hi;           /* workspace */
    double radius, safety; /* robot */
    const shape_t *shape;  /* the true obstacle shapes */
    int n;
    double *enc_r;         /* smallest enclosing circle of each shape (fz_world_prepare) */
    pt_t *enc_c;
    double tol, np_margin;
    const char *what;      /* harness context printed with a finding */
    int has_query;         /* start/goal below are set: a finding prints a scenario JSON reproducer */
    pt_t qs, qg;
    int voronoi;           /* the diagram (for the reproducer's note) */
    const char *plan_note; /* the plan options as vp_plan arguments (e.g. "--path shortest"), or NULL */
    const shape_t *pending; /* an obstacle being added to the built map (printed as "unknown"), or NULL */
} fz_world_t;

/* print "FINDING kind: ..." (and the context) on stderr and abort */
void fz_finding(const fz_world_t *w, const char *kind, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4), noreturn))
#endif
    ;

/* tolerances (above) and the enclosing circles; is_float: the library's vp_real is float */
void fz_world_prepare(fz_world_t *w, int is_float, pt_t *enc_c, double *enc_r);

/* smallest circle enclosing pts[0..n), n <= MAX_VERTS (brute force: exact enough for a check) */
void fz_enclosing_circle(const pt_t *pts, int n, pt_t *c, double *r);

/* least distance from q to any shape (INFINITY when none) and the index of that shape */
double fz_point_clearance(const fz_world_t *w, pt_t q, int *which);

/* q in the workspace shrunk by the robot radius, within tol (sign > 0) or with margin m inside */
int fz_in_shrunk(const fz_world_t *w, pt_t q, double slack);

/* the path checks: starts at start, ends at goal, every point in the shrunk workspace, every segment at
 * least radius - tol from every true shape. Aborts with a finding otherwise. */
void fz_check_path(const fz_world_t *w, const pt_t *pts, int n, pt_t start, pt_t goal);

/* 1 when a path provably exists in the circle model (the straight segment or the grid), else 0;
 * *how names the check that found it */
int fz_path_exists(const fz_world_t *w, pt_t start, pt_t goal, int use_grid, const char **how);

#endif /* FUZZ_CHECK_H */
