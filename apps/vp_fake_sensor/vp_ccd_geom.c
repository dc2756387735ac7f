/* vp_ccd_geom.c: see vp_ccd_geom.h */
#include "vp_ccd_geom.h"

#include <math.h>
#include <string.h>

#include <ccd/ccd.h>
#include <ccd/vec3.h>

/* ---- declarations ---------------------------------------------------------------------------- */

typedef enum { SH_OBSTACLE, SH_SECTOR, SH_CAPSULE } shape_kind_t;

typedef struct {
    shape_kind_t kind;
    const vp_obstacle_t *ob;  /* SH_OBSTACLE: a circle, a convex polygon, or a wall (segment, capsule) */
    vp_obstacle_t rect;       /* SH_OBSTACLE, ob a VP_SHAPE_SEGMENT: its rectangle (vp_segment_polygon) */
    double ax, ay, bx, by;    /* SH_SECTOR: apex (a); SH_CAPSULE: segment a-b */
    double r;                 /* sector range, capsule radius */
    double heading, half;     /* SH_SECTOR: centre direction and half opening (<= pi/2, or pi: disc) */
} shape_t;

static void support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out);
static bool meet(const shape_t *a, const shape_t *b);

/* ---- support functions ----------------------------------------------------------------------- */

static void best(double *bx, double *by, double *bd, double x, double y, double dx, double dy)
{
    double d = x * dx + y * dy;
    if (d > *bd) {
        *bd = d;
        *bx = x;
        *by = y;
    }
}

static void support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out)
{
    const shape_t *s = obj;
    double dx = ccdVec3X(dir), dy = ccdVec3Y(dir), n = hypot(dx, dy);
    double ux = n > 0.0 ? dx / n : 0.0, uy = n > 0.0 ? dy / n : 0.0;
    double x = 0.0, y = 0.0, bd = -INFINITY;
    switch (s->kind) {
    case SH_OBSTACLE:
        if (s->ob->shape == VP_SHAPE_CIRCLE) {
            x = (double)s->ob->circle.c.x + (double)s->ob->circle.r * ux;
            y = (double)s->ob->circle.c.y + (double)s->ob->circle.r * uy;
        } else if (s->ob->shape == VP_SHAPE_CAPSULE) {
            /* the farther end of the axis, pushed out by the radius */
            best(&x, &y, &bd, (double)s->ob->verts[0].x, (double)s->ob->verts[0].y, dx, dy);
            best(&x, &y, &bd, (double)s->ob->verts[1].x, (double)s->ob->verts[1].y, dx, dy);
            x += (double)s->ob->circle.r * ux;
            y += (double)s->ob->circle.r * uy;
        } else if (s->ob->shape == VP_SHAPE_SEGMENT) {
            for (int i = 0; i < s->rect.n_verts; i++) {
                best(&x, &y, &bd, (double)s->rect.verts[i].x, (double)s->rect.verts[i].y, dx, dy);
            }
        } else {
            for (int i = 0; i < s->ob->n_verts; i++) {
                best(&x, &y, &bd, (double)s->ob->verts[i].x, (double)s->ob->verts[i].y, dx, dy);
            }
        }
        break;
    case SH_CAPSULE:
        if (s->ax * dx + s->ay * dy >= s->bx * dx + s->by * dy) {
            x = s->ax;
            y = s->ay;
        } else {
            x = s->bx;
            y = s->by;
        }
        x += s->r * ux;
        y += s->r * uy;
        break;
    case SH_SECTOR:
        if (s->half >= 3.14159) { /* the disc */
            x = s->ax + s->r * ux;
            y = s->ay + s->r * uy;
            break;
        }
        best(&x, &y, &bd, s->ax, s->ay, dx, dy);
        best(&x, &y, &bd, s->ax + s->r * cos(s->heading - s->half), s->ay + s->r * sin(s->heading - s->half), dx, dy);
        best(&x, &y, &bd, s->ax + s->r * cos(s->heading + s->half), s->ay + s->r * sin(s->heading + s->half), dx, dy);
        if (n > 0.0) {
            /* the arc point in direction u, when u lies within the opening */
            double cu = ux * cos(s->heading) + uy * sin(s->heading);
            if (cu >= cos(s->half)) {
                best(&x, &y, &bd, s->ax + s->r * ux, s->ay + s->r * uy, dx, dy);
            }
        }
        break;
    }
    ccdVec3Set(out, x, y, ccdVec3Z(dir) >= 0.0 ? 1.0 : -1.0);
}

/* o is obstacle ob (its rectangle made when it is a flat wall); false for a wall with no rectangle */
static bool obstacle_shape(shape_t *o, const vp_obstacle_t *ob)
{
    memset(o, 0, sizeof *o);
    o->kind = SH_OBSTACLE;
    o->ob = ob;
    if (ob->shape == VP_SHAPE_SEGMENT) {
        return vp_segment_polygon(ob, &o->rect) == VP_OK;
    }
    return true;
}

/* A point inside the shape (MPR starts from the segment between the two shapes' inner points). */
static void center(const void *obj, ccd_vec3_t *out)
{
    const shape_t *s = obj;
    double x = 0.0, y = 0.0;
    if (s->kind == SH_OBSTACLE) {
        const vp_obstacle_t *ob = s->ob->shape == VP_SHAPE_SEGMENT ? &s->rect : s->ob;
        if (ob->shape == VP_SHAPE_CIRCLE) {
            x = (double)ob->circle.c.x;
            y = (double)ob->circle.c.y;
        } else {
            int n = ob->shape == VP_SHAPE_CAPSULE ? 2 : ob->n_verts;
            for (int i = 0; i < n; i++) {
                x += (double)ob->verts[i].x / n;
                y += (double)ob->verts[i].y / n;
            }
        }
    } else if (s->kind == SH_CAPSULE) {
        x = 0.5 * (s->ax + s->bx);
        y = 0.5 * (s->ay + s->by);
    } else if (s->half >= 3.14159) {
        x = s->ax;
        y = s->ay;
    } else {
        x = s->ax + 0.5 * s->r * cos(s->heading);
        y = s->ay + 0.5 * s->r * sin(s->heading);
    }
    ccdVec3Set(out, x, y, 0.0);
}

/* Do the two shapes meet? libccd (the shapes as prisms: support z = +-1, centres z = 0): GJK, and where
 * it says no, MPR. GJK alone missed a disc reaching 5e-5 m into a capsule (app.ccd_walls,
 * VP_TEST_SEED=1); MPR alone saw a wall 1.7 cm beyond a 90-degree sector (VP_TEST_SEED=5). For the disc
 * (the sensing range, a sweep's end) MPR decides; for sectors GJK. */
static bool meet(const shape_t *a, const shape_t *b)
{
    ccd_t ccd;
    bool disc = (a->kind == SH_SECTOR && a->half >= 3.14159) || (b->kind == SH_SECTOR && b->half >= 3.14159);
    CCD_INIT(&ccd);
    ccd.support1 = support;
    ccd.support2 = support;
    ccd.center1 = center;
    ccd.center2 = center;
    ccd.max_iterations = 200;
    ccd.mpr_tolerance = 1e-12;
    if (disc) {
        return ccdMPRIntersect(a, b, &ccd) != 0;
    }
    return ccdGJKIntersect(a, b, &ccd) != 0;
}

/* ---- public ---------------------------------------------------------------------------------- */

bool vp_ccd_sector_sees(const vp_obstacle_t *ob, vp_vec2_t pos, double heading, double range, double fov_deg)
{
    const double pi = 3.14159265358979323846;
    shape_t o, s;
    double half = fov_deg * pi / 360.0;
    memset(&s, 0, sizeof s);
    if (!obstacle_shape(&o, ob)) {
        return false;
    }
    s.kind = SH_SECTOR;
    s.ax = (double)pos.x;
    s.ay = (double)pos.y;
    s.r = range;
    if (fov_deg >= 360.0) {
        s.half = pi;
        s.heading = heading;
        return meet(&s, &o);
    }
    if (half <= pi / 2.0) {
        s.half = half;
        s.heading = heading;
        return meet(&s, &o);
    }
    /* wider than a half-plane: two convex halves */
    s.half = half / 2.0;
    s.heading = heading - half / 2.0;
    if (meet(&s, &o)) {
        return true;
    }
    s.heading = heading + half / 2.0;
    return meet(&s, &o);
}

bool vp_ccd_capsule_hits(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b, double r)
{
    shape_t o, c;
    memset(&c, 0, sizeof c);
    if (!obstacle_shape(&o, ob)) {
        return true; /* a flat wall without a rectangle (never accepted by the checks): count it as a hit */
    }
    c.kind = SH_CAPSULE;
    c.ax = (double)a.x;
    c.ay = (double)a.y;
    c.bx = (double)b.x;
    c.by = (double)b.y;
    c.r = r;
    return meet(&c, &o);
}
