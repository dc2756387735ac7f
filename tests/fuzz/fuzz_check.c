/* fuzz_check.c: see fuzz_check.h */
#include "fuzz_check.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* one obstacle of the reproducer's JSON */
static void print_obstacle(const shape_t *s, const fz_wall_t *wall)
{
    fprintf(stderr, "{\"id\": %ld, ", s->id);
    if (wall != NULL && wall->kind != 0) {
        fprintf(stderr, "\"segment\": {\"from\": [%.17g, %.17g], \"to\": [%.17g, %.17g], \"thickness\": %.17g%s}}",
                wall->a.x, wall->a.y, wall->b.x, wall->b.y, 2 * wall->half_width,
                wall->kind == 2 ? ", \"ends\": \"round\"" : "");
    } else if (s->is_capsule) {
        fprintf(stderr, "\"segment\": {\"from\": [%.17g, %.17g], \"to\": [%.17g, %.17g], \"thickness\": %.17g, "
                "\"ends\": \"round\"}}", s->c.x, s->c.y, s->d.x, s->d.y, 2 * s->r);
    } else if (s->is_circle) {
        fprintf(stderr, "\"circle\": {\"center\": [%.17g, %.17g], \"radius\": %.17g}}", s->c.x, s->c.y, s->r);
    } else {
        fprintf(stderr, "\"polygon\": [");
        for (int k = 0; k < s->n; k++) {
            fprintf(stderr, "%s[%.17g, %.17g]", k > 0 ? ", " : "", s->v[k].x, s->v[k].y);
        }
        fprintf(stderr, "]}");
    }
}

void fz_finding(const fz_world_t *w, const char *kind, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "FINDING %s: ", kind);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    if (w != NULL) {
        fprintf(stderr, "  world: ws [%.17g,%.17g]-[%.17g,%.17g] radius %.17g safety %.17g, %d shapes, tol %.3g (%s)\n",
                w->lo.x, w->lo.y, w->hi.x, w->hi.y, w->radius, w->safety, w->n, w->tol,
                w->what != NULL ? w->what : "");
        if (w->covered != NULL) {
            fprintf(stderr, "  cover model, tolerance %.17g; held as covers:", w->cover_tol);
            for (int i = 0; i < w->n; i++) {
                if (w->covered[i]) {
                    fprintf(stderr, " %d", i);
                }
            }
            fputc('\n', stderr);
        }
        for (int i = 0; i < w->n && i < 64; i++) {
            const shape_t *s = &w->shape[i];
            if (s->is_capsule) {
                fprintf(stderr, "  shape %d id %ld capsule (%.17g, %.17g)-(%.17g, %.17g) r %.17g\n", i, s->id, s->c.x,
                        s->c.y, s->d.x, s->d.y, s->r);
            } else if (s->is_circle) {
                fprintf(stderr, "  shape %d id %ld circle (%.17g, %.17g) r %.17g\n", i, s->id, s->c.x, s->c.y, s->r);
            } else {
                fprintf(stderr, "  shape %d id %ld polygon", i, s->id);
                for (int k = 0; k < s->n; k++) {
                    fprintf(stderr, " (%.17g, %.17g)", s->v[k].x, s->v[k].y);
                }
                fputc('\n', stderr);
            }
        }
    }
    if (w != NULL && w->has_query) {
        /* a voroplan-scenario/1 reproducer: `vp_plan plan FILE.json [--diagram voronoi]` */
        fprintf(stderr, "REPRODUCER (%s mode%s%s): {\"format\": \"voroplan-scenario/1\", \"name\": \"%s\", "
                "\"workspace\": {\"min\": [%.17g, %.17g], \"max\": [%.17g, %.17g]}, "
                "\"robot\": {\"radius\": %.17g, \"safety\": %.17g}, \"start\": [%.17g, %.17g], "
                "\"goal\": [%.17g, %.17g], %s%s\"obstacles\": [",
                w->voronoi ? "voronoi" : "power", w->plan_note != NULL ? ", " : "",
                w->plan_note != NULL ? w->plan_note : "", kind, w->lo.x, w->lo.y, w->hi.x, w->hi.y, w->radius, w->safety,
                w->qs.x, w->qs.y, w->qg.x, w->qg.y, w->model_json != NULL ? w->model_json : "",
                w->model_json != NULL ? ", " : "");
        for (int i = 0; i < w->n; i++) {
            fprintf(stderr, "%s", i > 0 ? ", " : "");
            print_obstacle(&w->shape[i], w->wall != NULL ? &w->wall[i] : NULL);
        }
        fprintf(stderr, "]");
        if (w->pending != NULL) {
            fprintf(stderr, ", \"unknown\": [");
            print_obstacle(w->pending, w->pending_wall);
            fprintf(stderr, "]");
        }
        fprintf(stderr, "}\n");
    }
    fflush(stderr);
    abort();
}

static double scale_of(const fz_world_t *w)
{
    return fmax(fmax(fabs(w->lo.x), fabs(w->lo.y)), fmax(fabs(w->hi.x), fabs(w->hi.y)));
}

static int encloses(pt_t c, double r, const pt_t *pts, int n)
{
    double slack = 1e-12 * (r + fabs(c.x) + fabs(c.y) + 1.0);
    for (int i = 0; i < n; i++) {
        if (dist(c, pts[i]) > r + slack) {
            return 0;
        }
    }
    return 1;
}

void fz_enclosing_circle(const pt_t *pts, int n, pt_t *c, double *r)
{
    double best = INFINITY;
    pt_t bc = pts[0];
    /* the smallest enclosing circle is fixed by 2 or 3 of the points: try them all */
    for (int i = 0; i < n; i++) {
        for (int j = i + 1; j < n; j++) {
            pt_t m = {(pts[i].x + pts[j].x) / 2, (pts[i].y + pts[j].y) / 2};
            double rr = dist(pts[i], pts[j]) / 2;
            if (rr < best && encloses(m, rr, pts, n)) {
                best = rr;
                bc = m;
            }
            for (int k = j + 1; k < n; k++) {
                pt_t a = pts[i], b = pts[j], d = pts[k];
                double bx = b.x - a.x, by = b.y - a.y, cx = d.x - a.x, cy = d.y - a.y;
                double den = 2 * (bx * cy - by * cx);
                pt_t o;
                if (den == 0.0) {
                    continue;
                }
                o.x = a.x + (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / den;
                o.y = a.y + (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / den;
                rr = fmax(dist(o, a), fmax(dist(o, b), dist(o, d)));
                if (rr < best && encloses(o, rr, pts, n)) {
                    best = rr;
                    bc = o;
                }
            }
        }
    }
    if (n == 1 || best == INFINITY) { /* (a single point; or rounding: fall back to a bounding circle) */
        pt_t m = {0, 0};
        for (int i = 0; i < n; i++) {
            m.x += pts[i].x / n;
            m.y += pts[i].y / n;
        }
        best = 0;
        for (int i = 0; i < n; i++) {
            best = fmax(best, dist(m, pts[i]));
        }
        bc = m;
    }
    *c = bc;
    *r = best;
}

void fz_world_prepare(fz_world_t *w, int is_float, pt_t *enc_c, double *enc_r)
{
    double s = scale_of(w);
    w->tol = ldexp(1.0, -16) + (is_float ? 1e-5 : 1e-10) * (s + 1.0);
    w->np_margin = 1e-4 * (s + 1.0) + 1e-3;
    w->enc_c = enc_c;
    w->enc_r = enc_r;
    for (int i = 0; i < w->n; i++) {
        fz_shape_enclosing(&w->shape[i], &enc_c[i], &enc_r[i]);
    }
}

void fz_shape_enclosing(const shape_t *sh, pt_t *c, double *r)
{
    if (sh->is_capsule) {
        *c = (pt_t){(sh->c.x + sh->d.x) / 2, (sh->c.y + sh->d.y) / 2};
        *r = dist(sh->c, sh->d) / 2 + sh->r;
    } else if (sh->is_circle) {
        *c = sh->c;
        *r = sh->r;
    } else {
        fz_enclosing_circle(sh->v, sh->n, c, r);
    }
}

int fz_cover_in_range(const shape_t *sh, double r, double t, double eps)
{
    double M = 0.0, size = 2.0 * r;
    if (sh->is_capsule || sh->is_circle) {
        M = fmax(fmax(fabs(sh->c.x), fabs(sh->c.y)), fmax(fabs(sh->d.x), fabs(sh->d.y)));
    }
    for (int k = 0; !sh->is_capsule && !sh->is_circle && k < sh->n; k++) {
        M = fmax(M, fmax(fabs(sh->v[k].x), fabs(sh->v[k].y)));
    }
    /* and the cover's circles (within t of the shape) on the library's grid, |coordinate| <= 30000
     * (VP_COORD_MAX): otherwise the planner holds the circumscribed circle (regress_cover_beyond_coord_max) */
    return t >= 4.0 * (32.0 * eps * (M + size) + 1024.0 * eps * (size + t)) && size <= 1024.0 * t &&
           M + 2.0 * t + 1.0 < 30000.0;
}

static double delta_of(const fz_world_t *w, int i)
{
    return w->delta != NULL ? w->delta[i] : 0.0;
}

static int covered(const fz_world_t *w, int i)
{
    return w->covered != NULL ? w->covered[i] : 0;
}

double fz_shape_gap(const fz_world_t *w, int i, pt_t a, pt_t b)
{
    double infl = w->radius + w->safety, gc = INFINITY, gs = INFINITY;
    int m = covered(w, i);
    if (m != 0) {
        gs = seg_shape(a, b, &w->shape[i]) - (infl + w->cover_tol + delta_of(w, i));
    }
    if (m != 1) {
        gc = point_seg(w->enc_c[i], a, b) - (w->enc_r[i] + infl);
    }
    return gs < gc ? gs : gc;
}

double fz_point_clearance(const fz_world_t *w, pt_t q, int *which)
{
    double m = INFINITY;
    int k = -1;
    for (int i = 0; i < w->n; i++) {
        double d = point_shape(q, &w->shape[i]) - delta_of(w, i);
        if (d < m) {
            m = d;
            k = i;
        }
    }
    if (which != NULL) {
        *which = k;
    }
    return m;
}

int fz_in_shrunk(const fz_world_t *w, pt_t q, double slack)
{
    double r = w->radius;
    return q.x >= w->lo.x + r - slack && q.x <= w->hi.x - r + slack && q.y >= w->lo.y + r - slack &&
           q.y <= w->hi.y - r + slack;
}

void fz_check_path(const fz_world_t *w, const pt_t *pts, int n, pt_t start, pt_t goal)
{
    if (n < 1) {
        fz_finding(w, "empty-path", "VP_OK with %d points", n);
    }
    if (pts[0].x != start.x || pts[0].y != start.y) {
        fz_finding(w, "path-start", "path starts at (%.17g, %.17g), start is (%.17g, %.17g)", pts[0].x, pts[0].y,
                   start.x, start.y);
    }
    if (pts[n - 1].x != goal.x || pts[n - 1].y != goal.y) {
        fz_finding(w, "path-goal", "path ends at (%.17g, %.17g), goal is (%.17g, %.17g)", pts[n - 1].x,
                   pts[n - 1].y, goal.x, goal.y);
    }
    for (int i = 0; i < n; i++) {
        if (!isfinite(pts[i].x) || !isfinite(pts[i].y)) {
            fz_finding(w, "path-nonfinite", "point %d is (%g, %g)", i, pts[i].x, pts[i].y);
        }
        if (!fz_in_shrunk(w, pts[i], w->tol)) {
            fz_finding(w, "path-outside", "point %d of %d (%.17g, %.17g) leaves the workspace shrunk by the robot "
                       "radius (start (%.17g, %.17g), goal (%.17g, %.17g))", i, n, pts[i].x, pts[i].y, start.x,
                       start.y, goal.x, goal.y);
        }
    }
    for (int i = 0; i + 1 < n; i++) {
        for (int k = 0; k < w->n; k++) {
            double d = seg_shape(pts[i], pts[i + 1], &w->shape[k]);
            if (d < w->radius - w->tol - delta_of(w, k)) {
                fz_finding(w, w->shape[k].is_capsule ? "collision-capsule"
                              : w->shape[k].is_circle ? "collision-circle" : "collision-polygon",
                           "segment %d of %d (%.17g, %.17g)-(%.17g, %.17g) is %.17g from shape %d (id %ld), robot "
                           "radius %.17g (start (%.17g, %.17g), goal (%.17g, %.17g))",
                           i, n - 1, pts[i].x, pts[i].y, pts[i + 1].x, pts[i + 1].y, d, k, w->shape[k].id, w->radius,
                           start.x, start.y, goal.x, goal.y);
            }
        }
    }
}

/* a point of the shape (inside it) */
static pt_t shape_point(const shape_t *s)
{
    return s->is_circle || s->is_capsule ? s->c : s->v[0];
}

/* the closed square [q - h, q + h] keeps more than R from the true shape s (convex: the two meet or
 * come within R exactly when the shape comes within R of a side of the square, or one holds the other) */
static int square_clear_of_shape(const shape_t *s, pt_t q, double h, double R)
{
    pt_t c[4] = {{q.x - h, q.y - h}, {q.x + h, q.y - h}, {q.x + h, q.y + h}, {q.x - h, q.y + h}};
    pt_t p = shape_point(s);
    if (p.x >= q.x - h && p.x <= q.x + h && p.y >= q.y - h && p.y <= q.y + h) {
        return 0;
    }
    for (int k = 0; k < 4; k++) {
        if (!(seg_shape(c[k], c[(k + 1) % 4], s) > R)) {
            return 0;
        }
    }
    return 1;
}

/* the closed square [q - h, q + h] keeps at least the margin from what the planner blocks for every
 * shape (circles: squared distances, the margin dwarfs their rounding) */
static int square_free(const fz_world_t *w, pt_t q, double h)
{
    double infl = w->radius + w->safety + w->np_margin;
    for (int i = 0; i < w->n; i++) {
        double dx = fmax(fabs(w->enc_c[i].x - q.x) - h, 0.0), dy = fmax(fabs(w->enc_c[i].y - q.y) - h, 0.0);
        double R = w->enc_r[i] + infl;
        int m = covered(w, i);
        if (m != 1 && dx * dx + dy * dy <= R * R) {
            return 0; /* in the inflated circle */
        }
        if (m != 0) {
            /* the shape grown by the tolerance lies inside its enclosing circle grown by as much: clear
             * of that (grown by the rest), the square is clear; else ask the shape itself */
            double Rs = infl + w->cover_tol + delta_of(w, i), Rc = w->enc_r[i] + Rs;
            if (dx * dx + dy * dy <= Rc * Rc && !square_clear_of_shape(&w->shape[i], q, h, Rs)) {
                return 0;
            }
        }
    }
    return 1;
}

/* 1 (free) or 2 (blocked) for the grid cell (k, j) of fz_path_exists */
static unsigned char cell_state(const fz_world_t *w, double x0, double y0, double x1, double y1, double cs, double h,
                                int k, int j)
{
    pt_t q = {x0 + (k + 0.5) * cs, y0 + (j + 0.5) * cs};
    int inside = q.x + h <= x1 && q.y + h <= y1;
    return (inside && square_free(w, q, h)) ? 1 : 2;
}

int fz_path_exists(const fz_world_t *w, pt_t start, pt_t goal, int use_grid, const char **how)
{
    int i, free_seg = 1;
    if (w->np_off || !fz_in_shrunk(w, start, -w->np_margin) || !fz_in_shrunk(w, goal, -w->np_margin)) {
        return 0;
    }
    for (i = 0; i < w->n && free_seg; i++) {
        free_seg = fz_shape_gap(w, i, start, goal) > w->np_margin;
    }
    if (free_seg) {
        *how = "the straight start-goal segment is free";
        return 1;
    }
    if (!use_grid) {
        return 0;
    }
    {
        /* cells over the shrunk workspace, pulled in by the margin */
        static unsigned char state[FZ_GRID * FZ_GRID]; /* 0 unknown, 1 free, 2 blocked, 3 reached */
        static int queue[FZ_GRID * FZ_GRID];
        double x0 = w->lo.x + w->radius + w->np_margin, y0 = w->lo.y + w->radius + w->np_margin;
        double x1 = w->hi.x - w->radius - w->np_margin, y1 = w->hi.y - w->radius - w->np_margin;
        double cs = fmax(x1 - x0, y1 - y0) / FZ_GRID, h;
        int nx, ny, si, sj, gi, gj, head = 0, tail = 0;
        if (!(cs > 0.0)) {
            return 0;
        }
        nx = (int)ceil((x1 - x0) / cs);
        ny = (int)ceil((y1 - y0) / cs);
        nx = nx < 1 ? 1 : (nx > FZ_GRID ? FZ_GRID : nx);
        ny = ny < 1 ? 1 : (ny > FZ_GRID ? FZ_GRID : ny);
        /* a square cell of side cs; the last row/column is clipped at x1/y1 by treating cells that stick out
         * as blocked */
        h = cs / 2;
        si = (int)floor((start.x - x0) / cs);
        sj = (int)floor((start.y - y0) / cs);
        gi = (int)floor((goal.x - x0) / cs);
        gj = (int)floor((goal.y - y0) / cs);
        if (si < 0 || sj < 0 || gi < 0 || gj < 0 || si >= nx || sj >= ny || gi >= nx || gj >= ny) {
            return 0;
        }
        /* cells are judged when the search first reaches them (most of a blocked map is never visited) */
        memset(state, 0, sizeof state);
#define FZ_CELL(k, j)                                                                                             \
    (state[(j) * FZ_GRID + (k)] != 0 ? state[(j) * FZ_GRID + (k)]                                                  \
                                     : (state[(j) * FZ_GRID + (k)] = cell_state(w, x0, y0, x1, y1, cs, h, k, j)))
        if (FZ_CELL(si, sj) != 1 || FZ_CELL(gi, gj) != 1) {
            return 0;
        }
        queue[tail++] = sj * FZ_GRID + si;
        state[sj * FZ_GRID + si] = 3;
        while (head < tail) {
            int c = queue[head++], cj = c / FZ_GRID, ci = c % FZ_GRID;
            static const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
            if (ci == gi && cj == gj) {
                *how = "a conservative grid search connects them";
                return 1;
            }
            for (int d = 0; d < 4; d++) {
                int ni = ci + di[d], nj = cj + dj[d];
                if (ni >= 0 && nj >= 0 && ni < nx && nj < ny && FZ_CELL(ni, nj) == 1) {
                    state[nj * FZ_GRID + ni] = 3;
                    queue[tail++] = nj * FZ_GRID + ni;
                }
            }
        }
#undef FZ_CELL
    }
    return 0;
}

int fz_merge_may_range(const fz_circ_t *in, int n, double infl, int is_float, double *worst)
{
    const double rel = is_float ? 1e-4 : 1e-10, lim = FZ_COORD_MAX, band = rel * lim + 0x1p-14;
    int *lab = malloc((size_t)(n > 0 ? n : 1) * sizeof *lab), changed = 1, may;
    double *x0 = malloc((size_t)(n > 0 ? n : 1) * 5 * sizeof *x0), *x1, *y0, *y1, *U;
    if (lab == NULL || x0 == NULL) {
        free(lab);
        free(x0);
        *worst = INFINITY;
        return 1; /* no memory: no verdict against the library */
    }
    x1 = x0 + n;
    y0 = x1 + n;
    y1 = y0 + n;
    U = y1 + n;
    for (int i = 0; i < n; i++) {
        lab[i] = i;
    }
    for (int round = 0; changed && round <= n; round++) {
        changed = 0;
        /* the sets' boxes and bounds (a set is named by its smallest member) */
        for (int s = 0; s < n; s++) {
            double rho = 0.0;
            int m = 0;
            if (lab[s] != s) {
                continue;
            }
            x0[s] = y0[s] = INFINITY;
            x1[s] = y1[s] = -INFINITY;
            for (int i = s; i < n; i++) {
                if (lab[i] == s) {
                    x0[s] = fmin(x0[s], in[i].c.x);
                    x1[s] = fmax(x1[s], in[i].c.x);
                    y0[s] = fmin(y0[s], in[i].c.y);
                    y1[s] = fmax(y1[s], in[i].c.y);
                    rho = fmax(rho, in[i].r);
                    m++;
                }
            }
            U[s] = rho + 0.5 * hypot(x1[s] - x0[s], y1[s] - y0[s]) * log2((double)m);
        }
        for (int s = 0; s < n && !changed; s++) {
            for (int t = s + 1; t < n && lab[s] == s && !changed; t++) {
                double dx, dy, mag, gap;
                if (lab[t] != t) {
                    continue;
                }
                dx = fmax(0.0, fmax(x0[t] - x1[s], x0[s] - x1[t]));
                dy = fmax(0.0, fmax(y0[t] - y1[s], y0[s] - y1[t]));
                mag = fmax(fmax(fabs(x0[s]), fabs(x1[s])), fmax(fabs(y0[s]), fabs(y1[s]))) +
                      fmax(fmax(fabs(x0[t]), fabs(x1[t])), fmax(fabs(y0[t]), fabs(y1[t]))) + U[s] + U[t] + infl;
                gap = hypot(dx, dy) - (U[s] + U[t] + 2.0 * infl + rel * mag + 0x1p-14);
                if (gap <= 0.0) {
                    for (int i = 0; i < n; i++) {
                        lab[i] = lab[i] == t ? s : lab[i];
                    }
                    changed = 1;
                }
            }
        }
    }
    *worst = 0.0;
    for (int s = 0; s < n; s++) {
        if (lab[s] == s) {
            double w = fmax(U[s] + infl, fmax(fmax(fabs(x0[s]), fabs(x1[s])), fmax(fabs(y0[s]), fabs(y1[s]))));
            *worst = fmax(*worst, w);
        }
    }
    may = *worst > lim - band;
    free(lab);
    free(x0);
    return may;
}

