/*
 * oracle.h — independent geometry for the tests: what a path must satisfy, checked against the TRUE
 * obstacle shapes the planner was given, in double, with no function of lib/ (only its types and the
 * input fields cfg and obst[]). Header-only (static functions) so that every test binary has its own copy.
 *
 * The promise checked (README "Two diagram modes"): the path starts at start, ends at goal, every point
 * lies in the workspace shrunk by the robot radius, and every segment [a, b] keeps from every
 * obstacle's shape at least min(robot radius + safety, clearance of a, clearance of b) — so at least the
 * robot radius (start and goal are never closer: that is a collision), and it never comes closer to a
 * shape than its ends are unless it stays out of the shape's margin. Tolerance: oracle_tol().
 */
#ifndef VP_ORACLE_H
#define VP_ORACLE_H

#include <voroplan/voroplan.h>

#include <math.h>
#include <stdio.h>

typedef struct {
    double x, y;
} or_pt_t;

static or_pt_t or_pt(vp_vec2_t v)
{
    or_pt_t p;
    p.x = (double)v.x;
    p.y = (double)v.y;
    return p;
}

static double or_dist(or_pt_t a, or_pt_t b)
{
    return hypot(a.x - b.x, a.y - b.y);
}

static double or_cross(or_pt_t o, or_pt_t a, or_pt_t b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

static double or_point_seg(or_pt_t p, or_pt_t a, or_pt_t b)
{
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy, t;
    or_pt_t q;
    if (l2 == 0.0) {
        return or_dist(p, a);
    }
    t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    q.x = a.x + t * dx;
    q.y = a.y + t * dy;
    return or_dist(p, q);
}

/* segments [a, b] and [c, d] cross properly */
static int or_cross_proper(or_pt_t a, or_pt_t b, or_pt_t c, or_pt_t d)
{
    double d1 = or_cross(c, d, a), d2 = or_cross(c, d, b), d3 = or_cross(a, b, c), d4 = or_cross(a, b, d);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

static double or_seg_seg(or_pt_t a, or_pt_t b, or_pt_t c, or_pt_t d)
{
    double m;
    if (or_cross_proper(a, b, c, d)) {
        return 0.0;
    }
    m = or_point_seg(a, c, d);
    m = fmin(m, or_point_seg(b, c, d));
    m = fmin(m, or_point_seg(c, a, b));
    m = fmin(m, or_point_seg(d, a, b));
    return m;
}

/* p inside (or on) the convex polygon of ob, either orientation */
static int or_in_convex(const vp_obstacle_t *ob, or_pt_t p)
{
    int pos = 0, neg = 0, i, n = (int)ob->n_verts;
    for (i = 0; i < n; i++) {
        double c = or_cross(or_pt(ob->verts[i]), or_pt(ob->verts[(i + 1) % n]), p);
        pos |= c > 0;
        neg |= c < 0;
    }
    return !(pos && neg);
}

/* A wall segment with flat ends as its rectangle (the oracle's own, in double): a polygon obstacle
 * whose vertices are the rectangle's corners rounded to vp_real (so a corner may move by an ulp). */
static vp_obstacle_t or_seg_rect(const vp_obstacle_t *ob)
{
    vp_obstacle_t r = *ob;
    double ax = (double)ob->verts[0].x, ay = (double)ob->verts[0].y, bx = (double)ob->verts[1].x,
           by = (double)ob->verts[1].y, l = hypot(bx - ax, by - ay), h = (double)ob->circle.r;
    double wx = -(by - ay) / l * h, wy = (bx - ax) / l * h;
    r.shape = VP_SHAPE_POLYGON;
    r.n_verts = 4;
    r.verts[0].x = (vp_real)(ax + wx); r.verts[0].y = (vp_real)(ay + wy);
    r.verts[1].x = (vp_real)(bx + wx); r.verts[1].y = (vp_real)(by + wy);
    r.verts[2].x = (vp_real)(bx - wx); r.verts[2].y = (vp_real)(by - wy);
    r.verts[3].x = (vp_real)(ax - wx); r.verts[3].y = (vp_real)(ay - wy);
    return r;
}

/* distance from p to the obstacle's shape, 0 inside */
static double or_point_shape(const vp_obstacle_t *ob, or_pt_t p)
{
    double m = INFINITY;
    int i, n = (int)ob->n_verts;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        return fmax(0.0, or_dist(p, or_pt(ob->circle.c)) - (double)ob->circle.r);
    }
    if (ob->shape == VP_SHAPE_CAPSULE) {
        return fmax(0.0, or_point_seg(p, or_pt(ob->verts[0]), or_pt(ob->verts[1])) - (double)ob->circle.r);
    }
    if (ob->shape == VP_SHAPE_SEGMENT) {
        vp_obstacle_t r = or_seg_rect(ob);
        return or_point_shape(&r, p);
    }
    if (or_in_convex(ob, p)) {
        return 0.0;
    }
    for (i = 0; i < n; i++) {
        m = fmin(m, or_point_seg(p, or_pt(ob->verts[i]), or_pt(ob->verts[(i + 1) % n])));
    }
    return m;
}

/* distance from segment [a, b] to the obstacle's shape, 0 when they meet */
static double or_seg_shape(const vp_obstacle_t *ob, or_pt_t a, or_pt_t b)
{
    double m = INFINITY;
    int i, n = (int)ob->n_verts;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        return fmax(0.0, or_point_seg(or_pt(ob->circle.c), a, b) - (double)ob->circle.r);
    }
    if (ob->shape == VP_SHAPE_CAPSULE) {
        return fmax(0.0, or_seg_seg(a, b, or_pt(ob->verts[0]), or_pt(ob->verts[1])) - (double)ob->circle.r);
    }
    if (ob->shape == VP_SHAPE_SEGMENT) {
        vp_obstacle_t r = or_seg_rect(ob);
        return or_seg_shape(&r, a, b);
    }
    if (or_in_convex(ob, a) || or_in_convex(ob, b)) {
        return 0.0;
    }
    for (i = 0; i < n; i++) {
        m = fmin(m, or_seg_seg(a, b, or_pt(ob->verts[i]), or_pt(ob->verts[(i + 1) % n])));
    }
    return m;
}

/* The tolerance of the checks: the planner's own clearance tolerance is VP_CLEAR_EPS * (M + 1), M the
 * largest workspace coordinate (4e-6 float, 1e-11 double), and its distances are computed in vp_real,
 * each with an error of a few ulps of M (float: 6e-8 M); 2.5x / 100x that bound covers both. */
static double oracle_tol(const vp_planner_t *p)
{
    double m = fabs((double)p->cfg.ws_min.x);
    m = fmax(m, fabs((double)p->cfg.ws_min.y));
    m = fmax(m, fabs((double)p->cfg.ws_max.x));
    m = fmax(m, fabs((double)p->cfg.ws_max.y));
#ifdef VP_REAL_FLOAT
    return 1e-5 * (m + 1.0);
#else
    return 1e-9 * (m + 1.0);
#endif
}

/* 0 if the path keeps the promise above, else 1 with a message in msg. */
static int oracle_check_path(const vp_planner_t *p, const vp_path_t *path, vp_vec2_t s, vp_vec2_t g, char *msg,
                             size_t msg_len)
{
    double tol = oracle_tol(p), r = (double)p->cfg.robot_radius;
    double infl = r + (double)p->cfg.safety;
    unsigned i, k;
    if (path->n < 1u) {
        snprintf(msg, msg_len, "empty path");
        return 1;
    }
    if (or_dist(or_pt(path->pts[0]), or_pt(s)) > tol || or_dist(or_pt(path->pts[path->n - 1u]), or_pt(g)) > tol) {
        snprintf(msg, msg_len, "path does not run from start to goal");
        return 1;
    }
    for (i = 0; i < path->n; ++i) {
        or_pt_t q = or_pt(path->pts[i]);
        if (!(q.x >= (double)p->cfg.ws_min.x + r - tol && q.x <= (double)p->cfg.ws_max.x - r + tol &&
              q.y >= (double)p->cfg.ws_min.y + r - tol && q.y <= (double)p->cfg.ws_max.y - r + tol)) {
            snprintf(msg, msg_len, "point %u (%.9g,%.9g) outside the shrunk workspace", i, q.x, q.y);
            return 1;
        }
    }
    for (i = 0; i + 1u < path->n; ++i) {
        or_pt_t a = or_pt(path->pts[i]), b = or_pt(path->pts[i + 1u]);
        for (k = 0; k < p->n_obst; ++k) {
            const vp_obstacle_t *ob = &p->obst[k];
            double need = fmin(infl, fmin(or_point_shape(ob, a), or_point_shape(ob, b)));
            double d = or_seg_shape(ob, a, b);
            if (d < need - tol || d < r - tol) {
                snprintf(msg, msg_len,
                         "segment %u (%.9g,%.9g)-(%.9g,%.9g) comes %.9g from obstacle %d (needs %.9g, robot radius %.9g)",
                         i, a.x, a.y, b.x, b.y, d, (int)ob->id, need, r);
                return 1;
            }
        }
    }
    return 0;
}

#endif /* VP_ORACLE_H */
