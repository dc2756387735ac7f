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
 * A wall with flat ends (VP_SHAPE_SEGMENT) is its rectangle, computed here in double; the library's is
 * computed in vp_real (vp_cover.h: within 4 eps (|a| + |b| + half-width) of the exact one), so a path may
 * come closer to this one by delta[i] = 8 eps (|a.x| + |a.y| + |b.x| + |b.y| + half-width) more (eps the
 * vp_real machine epsilon; delta 0 for other shapes).
 *
 * No-path cross-checks (power mode, which promises completeness in its model): the model is the
 * workspace shrunk by the robot radius minus, per shape, what the planner blocks:
 *   - a shape held as its circumscribed circle (covered[i] == 0: the circumscribed model, voronoi mode,
 *     a circle, or a shape the cover fell back from): the open disc of radius (smallest enclosing circle
 *     of the shape + robot radius + safety);
 *   - a shape held as its cover (covered[i] == 1: the cover model, k circles within cover_tol of the
 *     shape, vp_cover.h; k = 1 too, a circle within the tolerance, not always the circumscribed one):
 *     every point closer than robot radius + safety + cover_tol (+ delta[i]) to the true shape (the
 *     cover's circles lie within cover_tol of it: README "Two diagram modes", completeness up to the
 *     tolerance);
 *   - covered[i] == 2: one circle that may be either (the cover model, where vp_cover may have refused
 *     the shape as out of range, fz_cover_in_range, and the planner then holds its circumscribed
 *     circle): both regions.
 * Both checks are conservative — they only claim a path exists when it does with a margin of
 * `np_margin` (1e-4 * (scale + 1) + 1e-3 m) — so a claim is a finding:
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

/* a wall as given (for the reproducer's JSON: its shape_t is a rectangle or a capsule) */
typedef struct {
    int kind; /* 0 not a wall, 1 flat ends, 2 round ends */
    pt_t a, b;
    double half_width;
} fz_wall_t;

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
    const double *delta;   /* per shape: how much closer than the radius a path may come (above), or NULL */
    const unsigned char *covered; /* per shape: 0 its circle, 1 its cover within cover_tol, 2 either; NULL: 0 */
    double cover_tol;      /* the cover model's tolerance (metres) */
    const fz_wall_t *wall; /* per shape (and pending_wall for pending): walls as given, or NULL */
    const fz_wall_t *pending_wall;
    const char *model_json; /* the reproducer's "model" member ("\"model\": {...}"), or NULL */
    int np_off;            /* the planner's model is not known well enough: no no-path claims */
} fz_world_t;

/* print "FINDING kind: ..." (and the context) on stderr and abort */
void fz_finding(const fz_world_t *w, const char *kind, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4), noreturn))
#endif
    ;

/* tolerances (above) and the enclosing circles; is_float: the library's vp_real is float */
void fz_world_prepare(fz_world_t *w, int is_float, pt_t *enc_c, double *enc_r);

/* the least distance from the point a (a == b) or the segment [a, b] to what the planner blocks for
 * shape i (above: its inflated circle, or the true shape grown by radius + safety + cover_tol + delta):
 * > 0 outside it, <= 0 in it (a lower bound of the distance to that region's boundary from outside) */
double fz_shape_gap(const fz_world_t *w, int i, pt_t a, pt_t b);

/* May vp_cover not refuse the shape (enclosing radius r) as out of range at the tolerance t (vp_cover.h:
 * VP_ERR_RANGE for a tolerance below 32 eps (|coordinates| + size) + 1024 eps (size + tolerance), eps
 * the vp_real machine epsilon, or for more than 2^20 slabs or cells)? 1 with a factor of 4 on the first
 * and a size of at most 1024 tolerances (slabs and cells then number far below 2^20), and the shape's
 * coordinates + 2 t + 1 m below 30000 (VP_COORD_MAX: a cover circle beyond it makes the planner hold the
 * circumscribed circle too); 0 when it may. */
int fz_cover_in_range(const shape_t *sh, double r, double t, double eps);

/* the smallest circle enclosing the shape (a capsule: its axis' midpoint) */
void fz_shape_enclosing(const shape_t *sh, pt_t *c, double *r);

/* the library's VP_COORD_MAX (this library is built without the planner's headers; the harnesses
 * static-assert that the two agree) */
#define FZ_COORD_MAX 30000.0

/* a circle, as the voronoi-mode merge bound takes its inputs */
typedef struct {
    pt_t c;
    double r;
} fz_circ_t;

/* Voronoi mode (G4): may a merged circle of the circumscribed circles in[0..n) (inflated by infl) lie
 * beyond VP_COORD_MAX, within the band of the float or double library? 1 when it may (VP_ERR_RANGE is
 * then allowed), 0 when every merged circle certainly stays inside; *worst: the largest bound found.
 * The bound and its proof: tests/fuzz/fuzz_api.c, "refusals". */
int fz_merge_may_range(const fz_circ_t *in, int n, double infl, int is_float, double *worst);

/* smallest circle enclosing pts[0..n), n <= MAX_VERTS (brute force: exact enough for a check) */
void fz_enclosing_circle(const pt_t *pts, int n, pt_t *c, double *r);

/* least distance from q to any shape, less its delta (INFINITY when none), and the index of that shape */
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
