/* vp_sim_geom.c: the sensor's sector, segment clearance and the robot moving along a polyline
 * (see vp_sim.h). Host code, double precision whatever vp_real is. */
#include "vp_sim.h"

#include <math.h>

/* ---- declarations ---------------------------------------------------------------------------- */

typedef struct {
    double x, y;
} v2_t;

static v2_t v2(vp_vec2_t p);
static v2_t sub(v2_t a, v2_t b);
static double dot(v2_t a, v2_t b);
static double cross3(v2_t o, v2_t a, v2_t b);
static double len(v2_t a);
static bool segments_meet(v2_t a, v2_t b, v2_t c, v2_t d);
static bool in_sector(v2_t q, v2_t apex, v2_t u, double range, double cos_half, bool full);
static bool segment_meets_arc(v2_t a, v2_t b, v2_t apex, v2_t u, double range, double cos_half, bool full);
static double point_segment(v2_t p, v2_t a, v2_t b);
static bool in_convex(const vp_obstacle_t *ob, v2_t q);

static void robot_skip_empty(vp_sim_robot_t *r);

/* ---- vector helpers -------------------------------------------------------------------------- */

static v2_t v2(vp_vec2_t p)
{
    v2_t q;
    q.x = (double)p.x;
    q.y = (double)p.y;
    return q;
}

static v2_t sub(v2_t a, v2_t b)
{
    v2_t q;
    q.x = a.x - b.x;
    q.y = a.y - b.y;
    return q;
}

static double dot(v2_t a, v2_t b)
{
    return a.x * b.x + a.y * b.y;
}

static double cross3(v2_t o, v2_t a, v2_t b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

static double len(v2_t a)
{
    return hypot(a.x, a.y);
}

/* closed segments [a, b] and [c, d] have a common point (collinear overlaps included) */
static bool segments_meet(v2_t a, v2_t b, v2_t c, v2_t d)
{
    double d1 = cross3(c, d, a), d2 = cross3(c, d, b), d3 = cross3(a, b, c), d4 = cross3(a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
        return true;
    }
    /* touching or collinear: an endpoint on the other segment */
    return point_segment(a, c, d) == 0.0 || point_segment(b, c, d) == 0.0 || point_segment(c, a, b) == 0.0 ||
           point_segment(d, a, b) == 0.0;
}

static double point_segment(v2_t p, v2_t a, v2_t b)
{
    v2_t ab = sub(b, a), ap = sub(p, a);
    double l2 = dot(ab, ab), t;
    v2_t q;
    if (l2 == 0.0) {
        return len(ap);
    }
    t = dot(ap, ab) / l2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    q.x = a.x + t * ab.x;
    q.y = a.y + t * ab.y;
    return len(sub(p, q));
}

/* q inside or on the convex polygon ob (either orientation) */
static bool in_convex(const vp_obstacle_t *ob, v2_t q)
{
    bool pos = false, neg = false;
    for (unsigned i = 0; i < ob->n_verts; i++) {
        double c = cross3(v2(ob->verts[i]), v2(ob->verts[(i + 1u) % ob->n_verts]), q);
        pos = pos || c > 0.0;
        neg = neg || c < 0.0;
    }
    return !(pos && neg);
}

/* ---- the sensor's sector --------------------------------------------------------------------- */

/* q in the closed sector: within range of the apex and at most the half opening from the heading u
 * (unit vector): u.v >= |v| cos(half). */
static bool in_sector(v2_t q, v2_t apex, v2_t u, double range, double cos_half, bool full)
{
    v2_t v = sub(q, apex);
    double d = len(v);
    if (d > range) {
        return false;
    }
    return full || d == 0.0 || dot(v, u) >= d * cos_half;
}

/* the segment [a, b] meets the sector's arc (the whole circle when full) */
static bool segment_meets_arc(v2_t a, v2_t b, v2_t apex, v2_t u, double range, double cos_half, bool full)
{
    /* |a + t (b - a) - apex|^2 = range^2, t in [0, 1] */
    v2_t ab = sub(b, a), pa = sub(a, apex);
    double A = dot(ab, ab), B = 2.0 * dot(pa, ab), C = dot(pa, pa) - range * range, disc, sq;
    if (A == 0.0) {
        return false; /* a point: in_sector of the vertices decides */
    }
    disc = B * B - 4.0 * A * C;
    if (disc < 0.0) {
        return false;
    }
    sq = sqrt(disc);
    for (int k = 0; k < 2; k++) {
        double t = (-B + (k == 0 ? -sq : sq)) / (2.0 * A);
        v2_t q, v;
        if (t < 0.0 || t > 1.0) {
            continue;
        }
        q.x = a.x + t * ab.x;
        q.y = a.y + t * ab.y;
        v = sub(q, apex);
        if (full || dot(v, u) >= len(v) * cos_half) {
            return true;
        }
    }
    return false;
}

bool vp_sim_sector_sees(const vp_obstacle_t *ob, vp_vec2_t pos, double heading, double range, double fov_deg)
{
    const double pi = 3.14159265358979323846;
    bool full = fov_deg >= 360.0;
    double half = 0.5 * fov_deg * pi / 180.0, cos_half = cos(half);
    v2_t apex = v2(pos), u, e1, e2;
    u.x = cos(heading);
    u.y = sin(heading);
    /* the ends of the two bounding radii */
    e1.x = apex.x + range * cos(heading - half);
    e1.y = apex.y + range * sin(heading - half);
    e2.x = apex.x + range * cos(heading + half);
    e2.y = apex.y + range * sin(heading + half);

    if (ob->shape == VP_SHAPE_CIRCLE) {
        v2_t c = v2(ob->circle.c), v = sub(c, apex);
        double r = (double)ob->circle.r, d = len(v);
        if (in_sector(c, apex, u, range, cos_half, full)) {
            return true;
        }
        if (full) {
            return d <= range + r;
        }
        /* the centre is outside: its distance to the sector is its distance to the boundary */
        if (point_segment(c, apex, e1) <= r || point_segment(c, apex, e2) <= r) {
            return true;
        }
        /* the arc: its nearest point to c is in c's direction when that lies in the opening (else an end,
         * done above) */
        return dot(v, u) >= d * cos_half && d - range <= r;
    }

    /* polygon: a vertex in the sector, the apex in the polygon, or an edge across the boundary */
    for (unsigned i = 0; i < ob->n_verts; i++) {
        if (in_sector(v2(ob->verts[i]), apex, u, range, cos_half, full)) {
            return true;
        }
    }
    if (in_convex(ob, apex)) {
        return true;
    }
    for (unsigned i = 0; i < ob->n_verts; i++) {
        v2_t a = v2(ob->verts[i]), b = v2(ob->verts[(i + 1u) % ob->n_verts]);
        if (!full && (segments_meet(a, b, apex, e1) || segments_meet(a, b, apex, e2))) {
            return true;
        }
        if (segment_meets_arc(a, b, apex, u, range, cos_half, full)) {
            return true;
        }
    }
    return false;
}

double vp_sim_segment_distance(const vp_obstacle_t *ob, vp_vec2_t a, vp_vec2_t b)
{
    v2_t pa = v2(a), pb = v2(b);
    double m;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        m = point_segment(v2(ob->circle.c), pa, pb) - (double)ob->circle.r;
        return m > 0.0 ? m : 0.0;
    }
    if (ob->shape == VP_SHAPE_CAPSULE) {
        /* the distance between the segment and the capsule's axis, less its half-width */
        v2_t c = v2(ob->verts[0]), d = v2(ob->verts[1]);
        if (segments_meet(pa, pb, c, d)) {
            return 0.0;
        }
        m = fmin(fmin(point_segment(c, pa, pb), point_segment(d, pa, pb)),
                 fmin(point_segment(pa, c, d), point_segment(pb, c, d))) - (double)ob->circle.r;
        return m > 0.0 ? m : 0.0;
    }
    if (ob->shape == VP_SHAPE_SEGMENT) {
        /* its rectangle, computed here in double (half-width circle.r either side of the axis) */
        vp_obstacle_t rect = *ob;
        double ax = (double)ob->verts[0].x, ay = (double)ob->verts[0].y, ex = (double)ob->verts[1].x - ax,
               ey = (double)ob->verts[1].y - ay, l = hypot(ex, ey), h = (double)ob->circle.r;
        double wx = -ey / l * h, wy = ex / l * h;
        rect.shape = VP_SHAPE_POLYGON;
        rect.n_verts = 4;
        rect.verts[0].x = (vp_real)(ax + wx);
        rect.verts[0].y = (vp_real)(ay + wy);
        rect.verts[1].x = (vp_real)(ax + ex + wx);
        rect.verts[1].y = (vp_real)(ay + ey + wy);
        rect.verts[2].x = (vp_real)(ax + ex - wx);
        rect.verts[2].y = (vp_real)(ay + ey - wy);
        rect.verts[3].x = (vp_real)(ax - wx);
        rect.verts[3].y = (vp_real)(ay - wy);
        return vp_sim_segment_distance(&rect, a, b);
    }
    if (in_convex(ob, pa) || in_convex(ob, pb)) {
        return 0.0;
    }
    /* two disjoint convex sets: the least distance is from a vertex of one to the other */
    m = INFINITY;
    for (unsigned i = 0; i < ob->n_verts; i++) {
        v2_t c = v2(ob->verts[i]), d = v2(ob->verts[(i + 1u) % ob->n_verts]);
        if (segments_meet(pa, pb, c, d)) {
            return 0.0;
        }
        m = fmin(m, point_segment(c, pa, pb));
        m = fmin(m, point_segment(pa, c, d));
        m = fmin(m, point_segment(pb, c, d));
    }
    return m;
}

/* ---- the robot ------------------------------------------------------------------------------- */

static void robot_skip_empty(vp_sim_robot_t *r)
{
    while (r->seg + 1u < r->n && r->pts[r->seg + 1u].x == r->pos.x && r->pts[r->seg + 1u].y == r->pos.y) {
        r->seg++;
    }
    if (r->seg + 1u < r->n) {
        v2_t d = sub(v2(r->pts[r->seg + 1u]), v2(r->pos));
        r->heading = atan2(d.y, d.x);
    }
}

void vp_sim_robot_follow(vp_sim_robot_t *r, const vp_vec2_t *pts, size_t n, double heading)
{
    r->pts = pts;
    r->n = n;
    r->seg = 0;
    r->pos = pts[0];
    r->heading = heading;
    robot_skip_empty(r);
}

bool vp_sim_robot_at_end(const vp_sim_robot_t *r)
{
    return r->seg + 1u >= r->n;
}

double vp_sim_robot_move(vp_sim_robot_t *r, double d, bool *corner)
{
    v2_t p, q, pq;
    double rem;
    *corner = false;
    if (vp_sim_robot_at_end(r) || !(d > 0.0)) {
        return 0.0;
    }
    p = v2(r->pos);
    q = v2(r->pts[r->seg + 1u]);
    pq = sub(q, p);
    rem = len(pq);
    if (d >= rem) {
        r->pos = r->pts[r->seg + 1u];
        r->seg++;
        robot_skip_empty(r);
        *corner = true;
        return rem;
    }
    r->pos.x = (vp_real)(p.x + pq.x * (d / rem));
    r->pos.y = (vp_real)(p.y + pq.y * (d / rem));
    return d;
}
