/*
 * test_ccd_walls — the fake sensor's libccd geometry (apps/vp_fake_sensor/vp_ccd_geom.c) on walls, the
 * shapes it now detects and checks in their true form: VP_SHAPE_SEGMENT (the rectangle of the axis and
 * half-width circle.r) and VP_SHAPE_CAPSULE (the points within circle.r of the axis). On random walls,
 * robot moves and sensor positions, vp_ccd_capsule_hits (the robot disc swept along a segment) and
 * vp_ccd_sector_sees (the sensing disc, and a 90-degree sector) must agree with this file's own
 * distances (long double, nothing from lib/ or apps/), except within 1e-6 m of the decision. Prints the
 * seed (VP_TEST_SEED to replay); exit 0 when every case agrees.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "vp_ccd_geom.h"

typedef long double ld;

static uint64_t g_rng;

static double urand(void)
{
    g_rng = g_rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(g_rng >> 11) / 9007199254740992.0;
}

static ld pt_seg(ld px, ld py, ld ax, ld ay, ld bx, ld by)
{
    ld ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey, t = 0.0L;
    if (l2 > 0.0L) {
        t = ((px - ax) * ex + (py - ay) * ey) / l2;
        t = t < 0.0L ? 0.0L : (t > 1.0L ? 1.0L : t);
    }
    return hypotl(px - (ax + t * ex), py - (ay + t * ey));
}

static ld orient(ld ax, ld ay, ld bx, ld by, ld cx, ld cy)
{
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

static ld seg_seg(const ld a[2], const ld b[2], const ld c[2], const ld d[2])
{
    ld o1 = orient(a[0], a[1], b[0], b[1], c[0], c[1]), o2 = orient(a[0], a[1], b[0], b[1], d[0], d[1]);
    ld o3 = orient(c[0], c[1], d[0], d[1], a[0], a[1]), o4 = orient(c[0], c[1], d[0], d[1], b[0], b[1]);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
        return 0.0L;
    }
    return fminl(fminl(pt_seg(a[0], a[1], c[0], c[1], d[0], d[1]), pt_seg(b[0], b[1], c[0], c[1], d[0], d[1])),
                 fminl(pt_seg(c[0], c[1], a[0], a[1], b[0], b[1]), pt_seg(d[0], d[1], a[0], a[1], b[0], b[1])));
}

/* distance from segment [p, q] to the wall (axis a-b, half-width h, round or flat ends) */
static ld wall_dist(const ld p[2], const ld q[2], const ld a[2], const ld b[2], ld h, int round)
{
    ld ex = b[0] - a[0], ey = b[1] - a[1], l = hypotl(ex, ey);
    ld ux = ex / l, uy = ey / l, c[4][2];
    ld m;
    int inside;
    if (round) {
        m = seg_seg(p, q, a, b) - h;
        return m > 0.0L ? m : 0.0L;
    }
    /* the rectangle: a +- h n, b +- h n */
    c[0][0] = a[0] - uy * h;
    c[0][1] = a[1] + ux * h;
    c[1][0] = b[0] - uy * h;
    c[1][1] = b[1] + ux * h;
    c[2][0] = b[0] + uy * h;
    c[2][1] = b[1] - ux * h;
    c[3][0] = a[0] + uy * h;
    c[3][1] = a[1] - ux * h;
    /* p inside: its coordinates along and across the axis */
    {
        ld s = (p[0] - a[0]) * ux + (p[1] - a[1]) * uy, t = -(p[0] - a[0]) * uy + (p[1] - a[1]) * ux;
        inside = s >= 0.0L && s <= l && fabsl(t) <= h;
    }
    if (inside) {
        return 0.0L;
    }
    m = INFINITY;
    for (int i = 0; i < 4; i++) {
        ld d = seg_seg(p, q, c[i], c[(i + 1) % 4]);
        m = d < m ? d : m;
    }
    return m;
}

/* regress_ccd_disc_gjk_miss (VP_TEST_SEED=1 of the loop below): libccd's GJK intersection test said a
 * sensing disc 5.2e-5 m into a round wall does not meet it (the fake sensor then misses the wall); the
 * disc is now decided by MPR. The same wall and place; ranges 5e-5 m beyond and short of its distance. */
static long regress_ccd_disc_gjk_miss(void)
{
    vp_obstacle_t ob;
    ld a[2], b[2], p[2] = {3.81085L, 8.46616L}, d;
    long bad = 0;
    if (vp_segment_obstacle(&ob, (vp_vec2_t){5.29321, 8.27141}, (vp_vec2_t){6.99775, 8.42963}, 2.0 * 0.154721,
                            true) != VP_OK) {
        return 1;
    }
    a[0] = (ld)ob.verts[0].x;
    a[1] = (ld)ob.verts[0].y;
    b[0] = (ld)ob.verts[1].x;
    b[1] = (ld)ob.verts[1].y;
    d = wall_dist(p, p, a, b, (ld)ob.circle.r, 1);
    for (int k = 0; k < 8; k++) {
        double range = (double)d + (k < 4 ? 1.0 : -1.0) * 5.2e-5 * (1.0 + 0.25 * k);
        bool got = vp_ccd_sector_sees(&ob, (vp_vec2_t){3.81085, 8.46616}, 0.1 * k, range, 360.0);
        if (got != (k < 4)) {
            printf("FAIL regress_ccd_disc_gjk_miss: range %.9f, distance %.9Lf: seen %d\n", range, d, got);
            bad++;
        }
    }
    return bad;
}

int main(void)
{
    const char *env = getenv("VP_TEST_SEED");
    uint64_t seed = env != NULL ? strtoull(env, NULL, 10) : (uint64_t)time(NULL);
    long checked = 0, skipped = 0, bad = regress_ccd_disc_gjk_miss();
    g_rng = seed * 2654435761u + 1u;
    printf("test_ccd_walls: seed %llu (VP_TEST_SEED to replay)\n", (unsigned long long)seed);
    for (int it = 0; it < 20000; it++) {
        int round = it & 1;
        double ax = urand() * 10.0, ay = urand() * 10.0, ang = urand() * 6.283185307179586,
               len = 0.05 + urand() * 6.0, h = 0.01 + urand() * 0.3;
        double bx = ax + len * cos(ang), by = ay + len * sin(ang);
        double px = urand() * 12.0 - 1.0, py = urand() * 12.0 - 1.0;
        double qx = px + (urand() - 0.5) * 4.0, qy = py + (urand() - 0.5) * 4.0, r = 0.05 + urand() * 1.0;
        double range = 0.5 + urand() * 3.0, heading = urand() * 6.283185307179586;
        vp_obstacle_t ob;
        ld a[2] = {ax, ay}, b[2] = {bx, by}, p[2] = {px, py}, q[2] = {qx, qy};
        ld d;
        bool got, want;
        if (vp_segment_obstacle(&ob, (vp_vec2_t){(vp_real)ax, (vp_real)ay}, (vp_vec2_t){(vp_real)bx, (vp_real)by},
                                (vp_real)(2.0 * h), round != 0) != VP_OK) {
            continue;
        }
        /* the values the library holds (vp_real), for the reference too */
        a[0] = (ld)ob.verts[0].x;
        a[1] = (ld)ob.verts[0].y;
        b[0] = (ld)ob.verts[1].x;
        b[1] = (ld)ob.verts[1].y;
        /* the robot disc swept along p-q */
        d = wall_dist(p, q, a, b, (ld)ob.circle.r, round);
        if (fabsl(d - (ld)r) < 1e-6L) {
            skipped++;
        } else {
            got = vp_ccd_capsule_hits(&ob, (vp_vec2_t){(vp_real)px, (vp_real)py},
                                      (vp_vec2_t){(vp_real)qx, (vp_real)qy}, r);
            want = d < (ld)r;
            checked++;
            if (got != want) {
                bad++;
                if (bad <= 5) {
                    printf("FAIL %d: capsule_hits %d, distance %.9Lf vs r %.9f (%s wall [%g,%g]-[%g,%g] h %g, "
                           "move [%g,%g]-[%g,%g])\n",
                           it, got, d, r, round ? "round" : "flat", ax, ay, bx, by, h, px, py, qx, qy);
                }
            }
        }
        /* the sensing disc at p */
        d = wall_dist(p, p, a, b, (ld)ob.circle.r, round);
        if (fabsl(d - (ld)range) < 1e-6L) {
            skipped++;
        } else {
            got = vp_ccd_sector_sees(&ob, (vp_vec2_t){(vp_real)px, (vp_real)py}, heading, range, 360.0);
            want = d <= (ld)range;
            checked++;
            if (got != want) {
                bad++;
                if (bad <= 5) {
                    printf("FAIL %d: sector_sees (disc) %d, distance %.9Lf vs range %.9f (%s wall [%g,%g]-[%g,%g] "
                           "h %g, at [%g,%g])\n",
                           it, got, d, range, round ? "round" : "flat", ax, ay, bx, by, h, px, py);
                }
            }
        }
        /* a 90-degree sector sees the wall iff the wall meets the disc sector: the wall's points in the
         * sector's opening within range. Reference: sample the wall's boundary and interior densely enough
         * is costly; instead two sure cases: a wall beyond the range is not seen, and a wall whose axis
         * midpoint lies inside the sector (direction within 40 degrees, distance < range - h) is seen. */
        {
            ld mx = (a[0] + b[0]) / 2.0L, my = (a[1] + b[1]) / 2.0L, dm = hypotl(mx - p[0], my - p[1]);
            ld dir = atan2l(my - p[1], mx - p[0]) - (ld)heading;
            while (dir > 3.14159265358979323846L) {
                dir -= 6.28318530717958647692L;
            }
            while (dir < -3.14159265358979323846L) {
                dir += 6.28318530717958647692L;
            }
            got = vp_ccd_sector_sees(&ob, (vp_vec2_t){(vp_real)px, (vp_real)py}, heading, range, 90.0);
            if (d > (ld)range + 1e-6L && got) {
                bad++;
                printf("FAIL %d: a wall %.6Lf m away seen by a sector of range %g\n", it, d, range);
            } else if (dm < (ld)range - 1e-6L && fabsl(dir) < 0.69L && !got) {
                bad++;
                printf("FAIL %d: a wall whose midpoint is inside the sector is not seen\n", it);
            }
            checked++;
        }
    }
    printf("test_ccd_walls: %ld checks, %ld within 1e-6 m of the decision skipped, %ld disagreements\n", checked,
           skipped, bad);
    return bad == 0 && checked > 30000 ? 0 : 1;
}
