/*
 * vp_cover_oracle.c — see vp_cover_oracle.h. Independent of lib/ (long double, its own geometry).
 */
#include "vp_cover_oracle.h"

#include <math.h>

static long double orc_seg_dist(long double ax, long double ay, long double bx, long double by, long double px,
                                long double py)
{
    long double ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey, t;
    if (l2 <= 0.0L) {
        return hypotl(px - ax, py - ay);
    }
    t = ((px - ax) * ex + (py - ay) * ey) / l2;
    if (t < 0.0L) {
        t = 0.0L;
    } else if (t > 1.0L) {
        t = 1.0L;
    }
    return hypotl(px - (ax + t * ex), py - (ay + t * ey));
}

void orc_shape_rect(orc_shape_t *s, long double ax, long double ay, long double bx, long double by,
                    long double w)
{
    long double ex = bx - ax, ey = by - ay, l = hypotl(ex, ey);
    long double nx = -ey / l * w, ny = ex / l * w;
    s->kind = ORC_POLY;
    s->n = 4;
    s->x[0] = ax + nx;
    s->y[0] = ay + ny;
    s->x[1] = bx + nx;
    s->y[1] = by + ny;
    s->x[2] = bx - nx;
    s->y[2] = by - ny;
    s->x[3] = ax - nx;
    s->y[3] = ay - ny;
}

/* Polygon: inside when on the inner side of every edge (the orientation from the signed area); the
 * distance is the least distance to an edge segment. */
long double orc_shape_sd(const orc_shape_t *s, long double px, long double py)
{
    if (s->kind == ORC_DISC) {
        return hypotl(px - s->ax, py - s->ay) - s->w;
    }
    if (s->kind == ORC_CAPSULE) {
        return orc_seg_dist(s->ax, s->ay, s->bx, s->by, px, py) - s->w;
    }
    {
        int i, inside = 1;
        long double area = 0.0L, dmin = INFINITY;
        for (i = 0; i < s->n; ++i) {
            int j = (i + 1) % s->n;
            area += s->x[i] * s->y[j] - s->x[j] * s->y[i];
        }
        for (i = 0; i < s->n; ++i) {
            int j = (i + 1) % s->n;
            long double cr = (s->x[j] - s->x[i]) * (py - s->y[i]) - (s->y[j] - s->y[i]) * (px - s->x[i]);
            long double d = orc_seg_dist(s->x[i], s->y[i], s->x[j], s->y[j], px, py);
            if ((area > 0.0L && cr < 0.0L) || (area < 0.0L && cr > 0.0L)) {
                inside = 0;
            }
            if (d < dmin) {
                dmin = d;
            }
        }
        return inside ? -dmin : dmin;
    }
}

static long double orc_uncovered(const orc_circle_t *c, int k, long double px, long double py)
{
    int i;
    long double best = INFINITY;
    for (i = 0; i < k; ++i) {
        long double e = hypotl(px - c[i].x, py - c[i].y) - c[i].r;
        if (e < best) {
            best = e;
        }
    }
    return best;
}

static void orc_shape_point(const orc_shape_t *s, const orc_circle_t *c, int k, long double px, long double py,
                            orc_cover_report_t *rep)
{
    long double u = orc_uncovered(c, k, px, py);
    rep->samples++;
    if (u > rep->worst_uncov) {
        rep->worst_uncov = u;
        rep->uncov_x = px;
        rep->uncov_y = py;
    }
    (void)s;
}

int orc_cover_check(const orc_shape_t *s, const orc_circle_t *c, int k, long double tol, long double slack,
                    int per_circle, int per_edge, int grid, orc_cover_report_t *rep)
{
    const long double two_pi = 6.283185307179586476925286766559L;
    long double minx = INFINITY, miny = INFINITY, maxx = -INFINITY, maxy = -INFINITY;
    int i, j;
    rep->worst_out = -INFINITY;
    rep->worst_out_circle = -1;
    rep->worst_centre = -INFINITY;
    rep->worst_uncov = -INFINITY;
    rep->uncov_x = rep->uncov_y = 0.0L;
    rep->samples = 0;
    /* 1. circle boundaries */
    for (i = 0; i < k; ++i) {
        {
            long double e = orc_shape_sd(s, c[i].x, c[i].y) + c[i].r - tol;
            if (e > rep->worst_centre) {
                rep->worst_centre = e;
            }
        }
        for (j = 0; j < per_circle; ++j) {
            long double a = two_pi * (long double)j / (long double)per_circle;
            long double px = c[i].x + c[i].r * cosl(a), py = c[i].y + c[i].r * sinl(a);
            long double e = orc_shape_sd(s, px, py) - tol;
            rep->samples++;
            if (e > rep->worst_out) {
                rep->worst_out = e;
                rep->worst_out_circle = i;
            }
        }
    }
    /* 2. the shape's boundary and a grid over its bounding box */
    if (s->kind == ORC_POLY) {
        for (i = 0; i < s->n; ++i) {
            int jj = (i + 1) % s->n, m;
            m = per_edge;
            for (j = 0; j <= m; ++j) {
                long double t = (long double)j / (long double)m;
                orc_shape_point(s, c, k, s->x[i] + t * (s->x[jj] - s->x[i]), s->y[i] + t * (s->y[jj] - s->y[i]),
                                rep);
            }
            if (s->x[i] < minx) minx = s->x[i];
            if (s->x[i] > maxx) maxx = s->x[i];
            if (s->y[i] < miny) miny = s->y[i];
            if (s->y[i] > maxy) maxy = s->y[i];
        }
    } else {
        /* capsule or disc: the boundary as the offset of the axis by w */
        long double ex = s->bx - s->ax, ey = s->by - s->ay, l = hypotl(ex, ey);
        long double nx = 0.0L, ny = 0.0L;
        if (s->kind == ORC_DISC) {
            ex = ey = l = 0.0L;
        }
        if (l > 0.0L) {
            nx = -ey / l;
            ny = ex / l;
        }
        for (j = 0; j <= per_edge; ++j) {
            long double t = (long double)j / (long double)per_edge;
            long double qx = s->ax + t * ex, qy = s->ay + t * ey;
            orc_shape_point(s, c, k, qx + s->w * nx, qy + s->w * ny, rep);
            orc_shape_point(s, c, k, qx - s->w * nx, qy - s->w * ny, rep);
        }
        for (j = 0; j < per_edge; ++j) {
            long double a = two_pi * (long double)j / (long double)per_edge;
            orc_shape_point(s, c, k, s->ax + s->w * cosl(a), s->ay + s->w * sinl(a), rep);
            orc_shape_point(s, c, k, s->ax + ex + s->w * cosl(a), s->ay + ey + s->w * sinl(a), rep);
        }
        minx = fminl(s->ax, s->ax + ex) - s->w;
        maxx = fmaxl(s->ax, s->ax + ex) + s->w;
        miny = fminl(s->ay, s->ay + ey) - s->w;
        maxy = fmaxl(s->ay, s->ay + ey) + s->w;
    }
    for (i = 0; i <= grid; ++i) {
        for (j = 0; j <= grid; ++j) {
            long double px = minx + (maxx - minx) * (long double)i / (long double)grid;
            long double py = miny + (maxy - miny) * (long double)j / (long double)grid;
            if (orc_shape_sd(s, px, py) <= 0.0L) {
                orc_shape_point(s, c, k, px, py, rep);
            }
        }
    }
    return (rep->worst_out <= slack && rep->worst_centre <= slack && rep->worst_uncov <= slack) ? 0 : 1;
}
