/*
 * test_scenario_pieces — the convex pieces vp_scenario.c cuts simple non-convex polygons into, checked
 * with this file's own geometry (long double; nothing from lib/): on random simple polygons (star-shaped
 * about a point: one vertex in each of n equal angular sectors, random radii) of 4 to
 * VP_MAX_POLY_VERTS vertices, every piece is strictly convex, its vertices are vertices of the polygon,
 * its centroid is inside the polygon, and the pieces' areas sum to the polygon's area: so the pieces
 * tile the polygon (inside it, convex, without overlap). The first piece keeps the file's id, the
 * others get fresh ids. Also segments: a flat one is one 4-vertex piece, a round one 3 pieces.
 * Prints the seed (VP_TEST_SEED to replay); exit 0 when every check holds.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vp_scenario.h"

static uint64_t g_rng;

static double urand(void)
{
    g_rng = g_rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(g_rng >> 11) / 9007199254740992.0;
}

static long double cross(long double ax, long double ay, long double bx, long double by, long double cx, long double cy)
{
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

static long double area(const long double *x, const long double *y, int n)
{
    long double a = 0.0L;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        a += x[i] * y[j] - x[j] * y[i];
    }
    return a / 2.0L;
}

/* winding-number test, point strictly inside (the centroid of a piece never lies on the boundary) */
static int inside(const long double *x, const long double *y, int n, long double px, long double py)
{
    int w = 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        if (y[i] <= py) {
            if (y[j] > py && cross(x[i], y[i], x[j], y[j], px, py) > 0) {
                w++;
            }
        } else if (y[j] <= py && cross(x[i], y[i], x[j], y[j], px, py) < 0) {
            w--;
        }
    }
    return w != 0;
}

static int check_polygon(int it, int n, const double *vx, const double *vy)
{
    char text[4096];
    size_t used;
    vp_scenario_t scn;
    vp_scn_error_t err;
    long double px[64], py[64], a_poly, a_sum = 0.0L;
    used = (size_t)snprintf(text, sizeof text,
                            "{\"format\": \"voroplan-scenario/1\", \"workspace\": {\"min\": [-20, -20], \"max\": [20, 20]},"
                            " \"robot\": {\"radius\": 0.1}, \"start\": [-19, -19], \"goal\": [19, 19],"
                            " \"obstacles\": [{\"id\": 5, \"polygon\": [");
    for (int i = 0; i < n; i++) {
        used += (size_t)snprintf(text + used, sizeof text - used, "%s[%.17g, %.17g]", i ? ", " : "", vx[i], vy[i]);
        px[i] = (long double)(vp_real)vx[i];
        py[i] = (long double)(vp_real)vy[i];
    }
    snprintf(text + used, sizeof text - used, "]}, {\"id\": 9, \"circle\": {\"center\": [15, 15], \"radius\": 1}}]}");
    if (vp_scenario_parse("gen.json", text, strlen(text), &scn, &err, NULL) != VP_SCN_OK) {
        /* only the rules of docs/scenario.md may reject it (points too close to a line for the grid) */
        if (strstr(err.msg, "lie on one line") == NULL && strstr(err.msg, "same point") == NULL &&
            strstr(err.msg, "rejected by the planner") == NULL) {
            fprintf(stderr, "polygon %d: %s\n", it, err.msg);
            return 1;
        }
        return 0;
    }
    a_poly = fabsl(area(px, py, n));
    for (size_t k = 0; k < scn.n_obst; k++) {
        const vp_obstacle_t *ob = &scn.obst[k];
        long double qx[64], qy[64], cx = 0.0L, cy = 0.0L, a;
        int m = ob->n_verts, sign = 0;
        if (scn.obst_piece[k].file_index == 1) {
            continue; /* the circle */
        }
        if (ob->shape != VP_SHAPE_POLYGON || m < 3) {
            fprintf(stderr, "polygon %d: piece %zu is not a polygon\n", it, k);
            return 1;
        }
        if ((scn.obst_piece[k].piece == 0) != (ob->id == 5) || ob->id == 9) {
            fprintf(stderr, "polygon %d: piece %zu has id %ld\n", it, k, (long)ob->id);
            return 1;
        }
        for (int i = 0; i < m; i++) {
            int found = 0;
            qx[i] = (long double)ob->verts[i].x;
            qy[i] = (long double)ob->verts[i].y;
            cx += qx[i];
            cy += qy[i];
            for (int j = 0; j < n && !found; j++) {
                found = qx[i] == px[j] && qy[i] == py[j];
            }
            if (!found) {
                fprintf(stderr, "polygon %d: piece %zu vertex %d is not a vertex of the polygon\n", it, k, i);
                return 1;
            }
        }
        for (int i = 0; i < m; i++) {
            long double t = cross(qx[i], qy[i], qx[(i + 1) % m], qy[(i + 1) % m], qx[(i + 2) % m], qy[(i + 2) % m]);
            int s = t > 0 ? 1 : (t < 0 ? -1 : 0);
            if (s == 0 || (sign != 0 && s != sign)) {
                fprintf(stderr, "polygon %d: piece %zu is not strictly convex\n", it, k);
                return 1;
            }
            sign = s;
        }
        a = fabsl(area(qx, qy, m));
        a_sum += a;
        if (!inside(px, py, n, cx / m, cy / m)) {
            fprintf(stderr, "polygon %d: piece %zu lies outside the polygon\n", it, k);
            return 1;
        }
    }
    if (fabsl(a_sum - a_poly) > 1e-9L * a_poly) {
        fprintf(stderr, "polygon %d: pieces' area %.12Lg, polygon's %.12Lg\n", it, a_sum, a_poly);
        return 1;
    }
    vp_scenario_free(&scn);
    return 0;
}

static int check_segments(void)
{
    const char *text = "{\"format\": \"voroplan-scenario/1\", \"workspace\": {\"min\": [0, 0], \"max\": [20, 10]},"
                       " \"robot\": {\"radius\": 0.3}, \"start\": [1, 5], \"goal\": [19, 5],"
                       " \"model\": {\"obstacles\": \"cover\", \"tolerance\": 0.02},"
                       " \"obstacles\": [{\"id\": 2147483647, \"segment\": {\"from\": [14.15, 3], \"to\": [14.15, 9],"
                       " \"thickness\": 0.3}}, {\"id\": 4, \"segment\": {\"from\": [5, 1], \"to\": [5, 4],"
                       " \"thickness\": 0.2, \"ends\": \"round\"}}]}";
    vp_scenario_t scn;
    vp_scn_error_t err;
    if (vp_scenario_parse("seg.json", text, strlen(text), &scn, &err, NULL) != VP_SCN_OK) {
        fprintf(stderr, "segments: %s\n", err.msg);
        return 1;
    }
    if (scn.n_obst != 4 || scn.model != VP_SCN_MODEL_COVER || fabs((double)scn.tolerance - 0.02) > 1e-7 ||
        scn.obst[0].n_verts != 4 || scn.obst_piece[0].file_shape != VP_SCN_SHAPE_SEGMENT ||
        scn.obst[0].id != INT32_MAX || scn.obst[1].id != 4 || scn.obst_piece[3].file_shape != VP_SCN_SHAPE_CAPSULE ||
        scn.obst[2].shape != VP_SHAPE_CIRCLE || scn.obst[3].shape != VP_SHAPE_CIRCLE ||
        scn.obst[2].id != 3 || scn.obst[3].id != 2 || /* no room above INT32_MAX: counting down from 4 */
        fabs((double)scn.obst[2].circle.r - 0.1) > 1e-7 ||
        fabs((double)scn.obst[0].verts[0].x - 14.0) > 1e-6 || scn.obst_piece[3].seg.shape != VP_SHAPE_CAPSULE) {
        fprintf(stderr, "segments: unexpected pieces (%zu; ids %ld %ld %ld %ld)\n", scn.n_obst,
                (long)scn.obst[0].id, (long)scn.obst[1].id, (long)(scn.n_obst > 2 ? scn.obst[2].id : 0),
                (long)(scn.n_obst > 3 ? scn.obst[3].id : 0));
        return 1;
    }
    vp_scenario_free(&scn);
    return 0;
}

int main(void)
{
    const char *env = getenv("VP_TEST_SEED");
    uint64_t seed = env != NULL ? strtoull(env, NULL, 0) : (uint64_t)time(NULL);
    int iters = 2000, checked = 0;
    printf("# seed: VP_TEST_SEED=%llu\n", (unsigned long long)seed);
    g_rng = seed;
    if (check_segments() != 0) {
        return 1;
    }
    for (int it = 0; it < iters; it++) {
        double ang[64], vx[64], vy[64], cx = urand() * 10 - 5, cy = urand() * 10 - 5;
        int n = 4 + (int)(urand() * (VP_MAX_POLY_VERTS - 3));
        /* one angle in each of n equal sectors: consecutive gaps < 2 * 2 pi / n <= pi, so the polygon is
         * star-shaped about (cx, cy), hence simple */
        for (int i = 0; i < n; i++) {
            ang[i] = ((double)i + 0.05 + 0.9 * urand()) * 6.283185307179586 / (double)n;
        }
        for (int i = 0; i < n; i++) {
            double r = 0.3 + urand() * 4.0;
            int k = (it % 2) ? i : n - 1 - i; /* both orientations */
            vx[k] = cx + r * cos(ang[i]);
            vy[k] = cy + r * sin(ang[i]);
        }
        if (check_polygon(it, n, vx, vy) != 0) {
            return 1;
        }
        checked++;
    }
    printf("# %d random simple polygons: pieces convex, inside, tiling\n", checked);
    return 0;
}
