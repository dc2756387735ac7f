/*
 * fuzz_shape.h — the harnesses' record of an obstacle's true shape (fuzz_check.h's shape_t, in double,
 * computed here: nothing from lib/), and how many circles the planner holds it as (read from the
 * planner's public fields, not computed).
 */
#ifndef FUZZ_SHAPE_H
#define FUZZ_SHAPE_H

#include "fuzz_check.h"
#include "voroplan/voroplan.h"

#include <float.h>
#include <math.h>
#include <string.h>

#ifdef VP_REAL_FLOAT
#define FZ_REAL_EPS ((double)FLT_EPSILON)
#else
#define FZ_REAL_EPS DBL_EPSILON
#endif

/* The true shape of ob: a circle, a convex polygon, a capsule (the points within circle.r of the axis
 * verts[0]-verts[1]) or a flat-ended wall as its rectangle (a + w, b + w, b - w, a - w, w the axis turned
 * left, of length half-width, in double). *delta: how much a path may come closer to this record than to
 * the library's shape (fuzz_check.h: the library's rectangle is computed in vp_real), 0 for the others. */
static inline shape_t fz_to_shape(const vp_obstacle_t *ob, double *delta)
{
    shape_t s;
    memset(&s, 0, sizeof s);
    s.id = ob->id;
    *delta = 0.0;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        s.is_circle = 1;
        s.c.x = (double)ob->circle.c.x;
        s.c.y = (double)ob->circle.c.y;
        s.r = (double)ob->circle.r;
    } else if (ob->shape == VP_SHAPE_CAPSULE) {
        s.is_capsule = 1;
        s.c.x = (double)ob->verts[0].x;
        s.c.y = (double)ob->verts[0].y;
        s.d.x = (double)ob->verts[1].x;
        s.d.y = (double)ob->verts[1].y;
        s.r = (double)ob->circle.r;
    } else if (ob->shape == VP_SHAPE_SEGMENT) {
        pt_t a = {(double)ob->verts[0].x, (double)ob->verts[0].y}, b = {(double)ob->verts[1].x, (double)ob->verts[1].y};
        double hw = (double)ob->circle.r, l = hypot(b.x - a.x, b.y - a.y);
        pt_t u = {l > 0 ? -(b.y - a.y) / l * hw : 0.0, l > 0 ? (b.x - a.x) / l * hw : 0.0};
        s.n = 4;
        s.v[0] = (pt_t){a.x + u.x, a.y + u.y};
        s.v[1] = (pt_t){b.x + u.x, b.y + u.y};
        s.v[2] = (pt_t){b.x - u.x, b.y - u.y};
        s.v[3] = (pt_t){a.x - u.x, a.y - u.y};
        *delta = 8.0 * FZ_REAL_EPS * (fabs(a.x) + fabs(a.y) + fabs(b.x) + fabs(b.y) + hw);
    } else {
        s.n = ob->n_verts;
        for (int i = 0; i < s.n && i < MAX_VERTS; i++) {
            s.v[i].x = (double)ob->verts[i].x;
            s.v[i].y = (double)ob->verts[i].y;
        }
    }
    return s;
}

/* How many generators (circles) the built power-mode planner holds obstacle id as: its cover's k, or 1
 * (its circumscribed circle); 0 when unknown or not built. Voronoi mode: 1 (a merged circle). */
static inline int fz_obstacle_circles(const vp_planner_t *p, int32_t id)
{
    vp_idx_t i = vp_planner_find_obstacle(p, id), g;
    int k = 0;
    if (i == VP_NONE || !p->built) {
        return 0;
    }
    if (p->cfg.diagram != VP_DIAGRAM_POWER) {
        return 1;
    }
    for (g = p->obst_gen[i]; g != VP_NONE && k <= (int)VP_MAX_GENERATORS; g = p->gen_next[g]) {
        k++;
    }
    return k;
}

#endif /* FUZZ_SHAPE_H */
