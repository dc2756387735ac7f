/*
 * fuzz_api.c — libFuzzer harness: the library API as an operation sequence decoded from the bytes.
 *
 * Bytes: a header of three bytes (h0, h1: workspace, robot radius, safety, diagram, plan options:
 * search, count_both, the path kind — shortest, shortcut, roadmap, always set explicitly — with max_dev
 * and clearance, decode_opts; h2: the obstacle model — bit 0 the cover model (power mode's default),
 * else the circumscribed one; bits 1-3 the cover's tolerance, k_cover_tol; bit 4 the extended shapes:
 * walls with flat and round ends and non-convex polygons in the polygon operation, gen_extended) and
 * then operations until the bytes run out (at most FZ_MAX_OPS): add a circle, add a polygon (or wall),
 * remove, build, plan, add with a used or extreme id. The inputs kept from before h2 existed were
 * rewritten with h2 = 0 inserted (the circumscribed model, no extended shapes: they decode as they did).
 * Values are drawn from adversarial families: near-collinear and cocircular centres
 * (exactly cocircular: Pythagorean points on a circle of 65 grid-power units), duplicates, touching and
 * nested circles, tiny and huge radii, coordinates near VP_COORD_MAX, start/goal in the safety margin
 * of the last obstacle and near the workspace edge.
 *
 * After every operation, with the harness's own geometry (fuzz_check.c, check_util.c; nothing from
 * lib/):
 *   - the planner holds exactly the obstacles the harness thinks it added (count and ids);
 *   - once built: the current query is planned; VP_OK paths start at start, end at goal, stay in the
 *     workspace shrunk by the robot radius and keep the robot radius from every true shape (the circle,
 *     polygon, wall's rectangle or capsule as given; within the tolerance of fuzz_check.h), in either
 *     model; VP_ERR_COLLISION / VP_ERR_OUTSIDE must be true of start or goal;
 *     VP_ERR_NO_PATH in power mode is cross-checked by the straight segment and, on maps of at most
 *     FZ_GRID_MAX_SHAPES shapes, by a conservative grid (fuzz_check.h) in the planner's model: a shape
 *     the planner holds as its cover (k > 1 circles, read from the planner) blocks the points within
 *     robot radius + safety + tolerance of the true shape, any other its inflated circumscribed circle;
 *   - a non-convex polygon must be refused; every refusal of init, add, remove and build must be deserved
 *     by the harness's own tests of the input (INVALID, RANGE, CAPACITY, DUPLICATE, NOT_FOUND; bands where
 *     float may decide either way), and an input those tests find certainly invalid or out of range must
 *     be refused ("refusals" below, before check_fresh);
 *   - voronoi mode (G4): a VP_ERR_RANGE of the build, a local add or a remove only where the harness's
 *     own bound of the merged circles may pass VP_COORD_MAX, and a built map never where its lower
 *     bound certainly does; a local add or remove that says VP_ERR_RANGE must be what a fresh build of
 *     the obstacles it would leave says, and an accepted one what a fresh build accepts (the bounds and
 *     their proof: "refusals" below);
 *   - the path kind (check_kind): out->kind is the one asked for (VP_PATH_ROADMAP when opts.shortcut is
 *     false; a shortest request may fall back to VP_PATH_SHORTCUT, and its path is then the shortcut
 *     path bit for bit); lengths: length is the polyline's, length_exact == length except for the
 *     shortest path, whose exact length lies between |start - goal| and its polyline's. Power mode only
 *     (voronoi mode's shortest path also avoids the merged circles, which the harness does not know):
 *     each bend of a shortest path lies within max_dev (+ clearance) of an inflated circle (cover model:
 *     of a true shape grown by the inflation and the tolerance); with start and
 *     goal outside every inflated circle, the shortest path is not longer than the shortcut path when that
 *     one keeps a margin (np_margin) from the circles (so it is a path of the shortest search's model
 *     too), and a shortest path means the roadmap must find one (completeness);
 *   - after every add/remove on a built map (local updates, refused or not): a second planner is built
 *     from the same obstacles and must answer the same query bit for bit (error, points, lengths).
 * Any failure prints "FINDING <kind>: ..." and aborts.
 *
 * Capacities: tests/fuzz/fuzz_config.h (24 obstacles, 64 generators); planners in static memory.
 */
#include "fuzz_check.h"
#include "fuzz_shape.h"
#include "voroplan/voroplan.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef VP_REAL_FLOAT
#define FZ_IS_FLOAT 1
#else
#define FZ_IS_FLOAT 0
#endif

#define FZ_MAX_OPS 32

/* Known, open findings (FINDINGS.md) that a long run may suppress so that it keeps finding others: only
 * those named in the environment variable FZ_SUPPRESS (e.g. "G9,G13"; tools/fuzz sets it from the
 * `suppress:` line of findings/OPEN, or from --suppress, for the fuzzing runs of --ci and --long, never
 * for the replay of findings). A temporary list: remove an entry when its fix is merged.
 *   G1  voronoi mode: adding an obstacle to a built map returns VP_ERR_INTERNAL (fixed: VP_ERR_RANGE now)
 *   (G4, voronoi mode's VP_ERR_RANGE for a merged circle beyond VP_COORD_MAX, is no longer suppressible:
 *   it is the documented contract, and the harness checks it, "refusals" below)
 *   G9  a locally updated map's path has the same length as a fresh build's, one point more or less
 *   G13 the shortest path with a clearance: a locally updated map's path differs from a fresh build's
 *   G14 the shortest path with start or goal in an inflated circle (a margin): the same
 *   G53 the cover model: adding a shape whose cover needs far more circles than the capacity took
 *       seconds (vp_cover counted them all before it said VP_ERR_CAPACITY; fixed: it stops at
 *       capacity + 1, regress_cover_refusal_stops_at_capacity); with G53 suppressed the harness does not
 *       add a shape whose cover it estimates at more than 8 x VP_MAX_GENERATORS circles (big_cover)
 * (FZ_KNOWN_RANGE_SUM, F6, was removed when h-safety 2dbe369 fixed it.) */
static int suppressed(const char *id)
{
    static const char *env;
    static int init;
    size_t n = strlen(id);
    if (!init) {
        env = getenv("FZ_SUPPRESS");
        init = 1;
    }
    /* whole ids of the comma-separated list ("G1" is not "G13") */
    for (const char *e = env; e != NULL && *e != '\0'; e = strchr(e, ',') != NULL ? strchr(e, ',') + 1 : NULL) {
        if (strncmp(e, id, n) == 0 && (e[n] == ',' || e[n] == '\0')) {
            return 1;
        }
    }
    return 0;
}
#define FZ_GRID_MAX_SHAPES 16

/* FZ_TRACE=1 in the environment: print each operation and its result on stderr (replaying a finding) */
static int trace_on(void)
{
    static int t = -1;
    if (t < 0) {
        const char *e = getenv("FZ_TRACE");
        t = e != NULL && *e != '\0' && *e != '0';
    }
    return t;
}
#define TRACE(...) (trace_on() ? (void)fprintf(stderr, __VA_ARGS__) : (void)0)

typedef struct {
    const uint8_t *d;
    size_t n, i;
} rd_t;

static vp_planner_t g_p, g_ref;
static vp_path_t g_path, g_path_ref, g_path_cmp;
static vp_plan_opts_t g_opts;
static char g_note[160];

/* the harness's own record of the obstacles: true shapes, delta (fuzz_check.h), walls as given, and
 * whether the planner holds each as its cover (world_update) */
static shape_t g_shape[VP_MAX_OBSTACLES];
static double g_delta[VP_MAX_OBSTACLES];
static fz_wall_t g_wall[VP_MAX_OBSTACLES];
static unsigned char g_cov[VP_MAX_OBSTACLES];
static int g_n;
static pt_t g_enc_c[VP_MAX_OBSTACLES];
static double g_enc_r[VP_MAX_OBSTACLES];
static fz_world_t g_w;
static char g_what[256];
static char g_model_json[96];
static int g_cover;         /* power mode in the cover model */
static double g_cover_tol;  /* cfg.tolerance */

static uint8_t u8(rd_t *r)
{
    return r->i < r->n ? r->d[r->i++] : 0;
}

static double frac(rd_t *r)
{
    unsigned a = u8(r);
    a |= (unsigned)u8(r) << 8;
    return a / 65535.0;
}

static int more(const rd_t *r)
{
    return r->i < r->n;
}

/* state of the decoder: workspace and the last centres for the relative families */
typedef struct {
    double lx, ly, hx, hy, S, rr, safety;
    pt_t prev[2];
    double prev_r;
    int n_prev;
    int32_t next_id;
    int ext; /* the header's extended shapes: walls and non-convex polygons in gen_polygon */
} gen_t;

static const double k_tiny[8] = {0.0, 0x1p-16, 0x1p-17, 1e-6, 1e-9, 0x1p-20, 1e-4, 0x1p-30};

static double tiny(rd_t *r)
{
    uint8_t b = u8(r);
    double t = k_tiny[b & 7];
    return (b & 8) ? -t : t;
}

/* Pythagorean triples with hypotenuse 65 (exactly cocircular points) */
static const int k_py[8][2] = {{65, 0}, {63, 16}, {60, 25}, {56, 33}, {52, 39}, {39, 52}, {33, 56}, {16, 63}};

static pt_t gen_point(rd_t *r, gen_t *g)
{
    uint8_t m = u8(r);
    pt_t q;
    switch (m % 10) {
    default:
    case 0: /* uniform */
        q.x = g->lx + frac(r) * (g->hx - g->lx);
        q.y = g->ly + frac(r) * (g->hy - g->ly);
        break;
    case 1: /* uniform, off the 2^-16 grid */
        q.x = g->lx + frac(r) * (g->hx - g->lx) + tiny(r);
        q.y = g->ly + frac(r) * (g->hy - g->ly) + tiny(r);
        break;
    case 2: { /* near a workspace edge: at the shrunk boundary, give or take a little */
        uint8_t e = u8(r);
        double t = frac(r), off = tiny(r) + ((e & 4) ? g->rr : 0.0) + ((e & 8) ? frac(r) * g->rr : 0.0);
        q.x = g->lx + t * (g->hx - g->lx);
        q.y = g->ly + t * (g->hy - g->ly);
        switch (e & 3) {
        case 0: q.x = g->lx + off; break;
        case 1: q.x = g->hx - off; break;
        case 2: q.y = g->ly + off; break;
        default: q.y = g->hy - off; break;
        }
        break;
    }
    case 3: /* a duplicate, or almost, of the last centre */
        q = g->n_prev > 0 ? g->prev[0] : (pt_t){g->lx, g->ly};
        q.x += tiny(r);
        q.y += tiny(r);
        break;
    case 4: /* near-collinear with the last two centres */
        if (g->n_prev >= 2) {
            double t = (frac(r) - 0.25) * 4.0, dx = g->prev[0].x - g->prev[1].x, dy = g->prev[0].y - g->prev[1].y;
            double e = tiny(r);
            q.x = g->prev[1].x + t * dx - e * dy;
            q.y = g->prev[1].y + t * dy + e * dx;
        } else {
            q.x = g->lx + frac(r) * (g->hx - g->lx);
            q.y = (g->ly + g->hy) / 2;
        }
        break;
    case 5: { /* exactly cocircular about the workspace centre (or the last centre) */
        uint8_t b = u8(r);
        double unit = ldexp(1.0, (int)floor(log2(fmax(g->S, 1e-9) / 140.0)) - (b >> 6));
        pt_t c = (b & 32) && g->n_prev > 0 ? g->prev[0]
                                           : (pt_t){ldexp(floor(ldexp((g->lx + g->hx) / 2, 8)), -8),
                                                    ldexp(floor(ldexp((g->ly + g->hy) / 2, 8)), -8)};
        const int *t = k_py[b & 7];
        q.x = c.x + ((b & 8) ? -1 : 1) * t[0] * unit;
        q.y = c.y + ((b & 16) ? -1 : 1) * t[1] * unit;
        break;
    }
    case 6: { /* a workspace corner, give or take a little */
        uint8_t b = u8(r);
        q.x = ((b & 1) ? g->hx : g->lx) + tiny(r);
        q.y = ((b & 2) ? g->hy : g->ly) + tiny(r);
        break;
    }
    case 7: { /* near VP_COORD_MAX */
        uint8_t b = u8(r);
        q.x = ((b & 1) ? -1 : 1) * (VP_COORD_MAX - frac(r) * ((b & 4) ? 1.0 : 100.0));
        q.y = ((b & 2) ? -1 : 1) * (VP_COORD_MAX - frac(r) * ((b & 8) ? 1.0 : 100.0));
        break;
    }
    case 8: /* at touching distance from the last circle, in a direction */
        if (g->n_prev > 0) {
            double a = frac(r) * 6.283185307179586, d = g->prev_r + fabs(tiny(r)) + frac(r) * g->prev_r;
            q.x = g->prev[0].x + d * cos(a);
            q.y = g->prev[0].y + d * sin(a);
        } else {
            q.x = g->lx;
            q.y = g->hy;
        }
        break;
    case 9: /* on a coarse lattice (equal coordinates, axis-aligned collinear sets) */
        q.x = g->lx + (double)(u8(r) % 9) * (g->hx - g->lx) / 8.0;
        q.y = g->ly + (double)(u8(r) % 9) * (g->hy - g->ly) / 8.0;
        break;
    }
    return q;
}

static double gen_radius(rd_t *r, gen_t *g, pt_t c)
{
    uint8_t m = u8(r);
    double v;
    switch (m % 9) {
    default:
    case 0: v = 1e-3 + frac(r) * g->S / 4; break;
    case 1: v = fabs(k_tiny[u8(r) & 7]) + 1e-9; break;                          /* tiny */
    case 2: v = g->S * (0.5 + frac(r)); break;                                   /* huge */
    case 3: v = g->n_prev > 0 ? dist(c, g->prev[0]) - g->prev_r + tiny(r) : 0.5; break; /* touching */
    case 4: v = g->n_prev > 0 ? g->prev_r * frac(r) : 0.5; break;               /* nested */
    case 5: v = g->n_prev > 0 ? g->prev_r : 0.5; break;                          /* equal */
    case 6: v = g->rr * (0.25 + frac(r)); break;                                  /* robot-sized */
    case 7: v = VP_COORD_MAX * frac(r) + tiny(r); break;                          /* up to the range */
    case 8: v = 0.05 + frac(r) * 1.5; break;
    }
    return v;
}

static void remember(gen_t *g, pt_t c, double rad)
{
    g->prev[1] = g->prev[0];
    g->prev[0] = c;
    g->prev_r = rad;
    if (g->n_prev < 2) {
        g->n_prev++;
    }
}

/* a wall's half-width */
static double gen_half_width(rd_t *r, gen_t *g)
{
    uint8_t b = u8(r);
    switch (b & 7) {
    default:
    case 0: return 0.005;
    case 1: return 0.05;
    case 2: return 0.1;
    case 3: return 0.15;
    case 4: return g->rr * (0.25 + frac(r));                  /* robot-sized */
    case 5: return fabs(k_tiny[u8(r) & 7]) + 1e-6;            /* thin */
    case 6: return 1e-4 + frac(r) * g->S / 16;                /* up to a sixteenth of the workspace */
    case 7: return 0.3;
    }
}

/* Extended shapes (gen_polygon, m & 4 with the header's ext bit): m & 3 = 0 a flat-ended wall, 1 a
 * round-ended one, from c at a length of two gen_radius, at an angle (m & 8: axis-aligned, (m >> 4) & 3
 * quarter turns); 2 a wall from c to a second point (m & 8: round ends); 3 a non-convex polygon (a dart:
 * a tip, two wings and a notch between them at 0.2-0.8 of the radius), which the API must refuse.
 * Returns 2 for a wall, -1 for the dart. */
static int gen_extended(rd_t *r, gen_t *g, vp_obstacle_t *ob, uint8_t m, pt_t c)
{
    pt_t b;
    double hw;
    if ((m & 3) == 3) {
        double R = gen_radius(r, g, c), a0 = frac(r) * 6.283185307179586, depth = 0.2 + 0.6 * frac(r);
        static const double ang[4] = {0.0, 2.4, 3.141592653589793, -2.4};
        ob->shape = VP_SHAPE_POLYGON;
        ob->n_verts = 4;
        for (int i = 0; i < 4; i++) {
            double rr = i == 2 ? depth * R : R;
            ob->verts[i].x = (vp_real)(c.x + rr * cos(a0 + ang[i]));
            ob->verts[i].y = (vp_real)(c.y + rr * sin(a0 + ang[i]));
        }
        remember(g, c, R);
        return -1;
    }
    if ((m & 3) == 2) {
        b = gen_point(r, g);
    } else {
        double L = 2.0 * gen_radius(r, g, c), a = (m & 8) ? 1.5707963267948966 * ((m >> 4) & 3) : frac(r) * 6.283185307179586;
        b.x = c.x + L * cos(a);
        b.y = c.y + L * sin(a);
    }
    hw = gen_half_width(r, g);
    ob->shape = ((m & 3) == 1 || ((m & 3) == 2 && (m & 8))) ? VP_SHAPE_CAPSULE : VP_SHAPE_SEGMENT;
    ob->n_verts = 2;
    ob->verts[0] = (vp_vec2_t){(vp_real)c.x, (vp_real)c.y};
    ob->verts[1] = (vp_vec2_t){(vp_real)b.x, (vp_real)b.y};
    ob->circle.r = (vp_real)hw;
    remember(g, (pt_t){(c.x + b.x) / 2, (c.y + b.y) / 2}, dist(c, b) / 2 + hw);
    return 2;
}

/* Would the cover of ob at the tolerance t take far more circles than the planner can hold (G53)? An
 * estimate, not a bound: the boundary's length over the longest chord a circle within t of it covers,
 * 2 sqrt(2 (R + t) t) (R the circumscribed radius), and the area over 8 t sqrt((R + t) t) (fitted to
 * vp_cover's counts: a 12 km triangle at 0.1, 0.2, 0.5 m takes 1.0 M, 464 k, 173 k circles; estimated
 * 2.4 M, 847 k, 211 k; a 2 m square at 0.05 m 63, estimated 38), against 8 x VP_MAX_GENERATORS. */
static int big_cover(const vp_obstacle_t *ob)
{
    double P = 0.0, A = 0.0, delta, R, t = g_cover_tol, k;
    pt_t c;
    shape_t sh;
    if (!g_cover || ob->shape == VP_SHAPE_CIRCLE) {
        return 0;
    }
    sh = fz_to_shape(ob, &delta);
    fz_shape_enclosing(&sh, &c, &R);
    if (sh.is_capsule) {
        P = 2.0 * dist(sh.c, sh.d) + 6.283185307179586 * sh.r;
        A = 2.0 * sh.r * dist(sh.c, sh.d) + 3.141592653589793 * sh.r * sh.r;
    }
    for (int i = 0; !sh.is_capsule && i < sh.n; i++) {
        P += dist(sh.v[i], sh.v[(i + 1) % sh.n]);
        A += 0.5 * cross(sh.v[0], sh.v[i], sh.v[(i + 1) % sh.n]);
    }
    k = fmax(P / (2.0 * sqrt(2.0 * (R + t) * t)), fabs(A) / (8.0 * t * sqrt((R + t) * t)));
    return k > 8.0 * VP_MAX_GENERATORS;
}

/* a polygon whose turns have both signs, each of at least 1e-3 of the largest (in double) */
static int clearly_nonconvex(const vp_obstacle_t *ob)
{
    double tmax = 0.0, pos = 0.0, neg = 0.0;
    int n = ob->n_verts;
    if (ob->shape != VP_SHAPE_POLYGON) {
        return 0;
    }
    for (int i = 0; i < n; i++) {
        pt_t a = {(double)ob->verts[(i + n - 1) % n].x, (double)ob->verts[(i + n - 1) % n].y};
        pt_t b = {(double)ob->verts[i].x, (double)ob->verts[i].y};
        pt_t c = {(double)ob->verts[(i + 1) % n].x, (double)ob->verts[(i + 1) % n].y};
        double t = cross(a, b, c);
        tmax = fmax(tmax, fabs(t));
        pos = fmax(pos, t);
        neg = fmax(neg, -t);
    }
    return pos > 1e-3 * tmax && neg > 1e-3 * tmax;
}

/* an obstacle other than a circle: a convex polygon of a family chosen by m (below), or, with the
 * header's extended shapes and m & 4, gen_extended's. Returns its vertex count, -1 for a non-convex
 * polygon. */
static int gen_polygon(rd_t *r, gen_t *g, vp_obstacle_t *ob)
{
    uint8_t m = u8(r);
    pt_t c = gen_point(r, g);
    int n = 3 + (m >> 4) % (VP_MAX_POLY_VERTS - 2);
    if (g->ext && (m & 4)) {
        return gen_extended(r, g, ob, m, c);
    }
    ob->shape = VP_SHAPE_POLYGON;
    switch (m % 4) {
    default:
    case 0:
    case 1: { /* convex: sorted angles on a circle */
        double R = gen_radius(r, g, c), a0 = frac(r) * 6.283185307179586;
        for (int i = 0; i < n; i++) {
            double a = a0 + 6.283185307179586 * (i + 0.8 * frac(r)) / n;
            ob->verts[i].x = (vp_real)(c.x + R * cos(a));
            ob->verts[i].y = (vp_real)(c.y + R * sin(a));
        }
        remember(g, c, R);
        break;
    }
    case 2: { /* an axis-aligned box, perhaps with one slanted side (issue 8, K1) */
        double w = gen_radius(r, g, c), h = gen_radius(r, g, c), s = (m & 8) ? frac(r) * w : 0.0;
        n = 4;
        ob->verts[0] = (vp_vec2_t){(vp_real)(c.x - w), (vp_real)(c.y - h)};
        ob->verts[1] = (vp_vec2_t){(vp_real)(c.x + w), (vp_real)(c.y - h)};
        ob->verts[2] = (vp_vec2_t){(vp_real)(c.x + w), (vp_real)(c.y + h)};
        ob->verts[3] = (vp_vec2_t){(vp_real)(c.x - w + s), (vp_real)(c.y + h)};
        remember(g, c, hypot(w, h));
        break;
    }
    case 3: { /* a sliver triangle: the third vertex almost on the line of the first two */
        pt_t b = gen_point(r, g);
        double e = tiny(r) + (m & 8 ? frac(r) * 1e-3 : 0.0), t = frac(r);
        n = 3;
        ob->verts[0] = (vp_vec2_t){(vp_real)c.x, (vp_real)c.y};
        ob->verts[1] = (vp_vec2_t){(vp_real)b.x, (vp_real)b.y};
        ob->verts[2] = (vp_vec2_t){(vp_real)(c.x + t * (b.x - c.x) - e * (b.y - c.y)),
                                   (vp_real)(c.y + t * (b.y - c.y) + e * (b.x - c.x))};
        remember(g, c, dist(c, b));
        break;
    }
    }
    ob->n_verts = (uint8_t)n;
    return n;
}

static void trace_ob(const char *what, const vp_obstacle_t *ob, vp_err_t e)
{
    if (!trace_on()) {
        return;
    }
    fprintf(stderr, "op %s id %ld ", what, (long)ob->id);
    if (ob->shape == VP_SHAPE_SEGMENT || ob->shape == VP_SHAPE_CAPSULE) {
        fprintf(stderr, "%s (%.17g, %.17g)-(%.17g, %.17g) half-width %.17g",
                ob->shape == VP_SHAPE_SEGMENT ? "flat wall" : "round wall", (double)ob->verts[0].x,
                (double)ob->verts[0].y, (double)ob->verts[1].x, (double)ob->verts[1].y, (double)ob->circle.r);
    } else if (ob->shape == VP_SHAPE_CIRCLE) {
        fprintf(stderr, "circle (%.17g, %.17g) r %.17g", (double)ob->circle.c.x, (double)ob->circle.c.y,
                (double)ob->circle.r);
    } else {
        fprintf(stderr, "polygon");
        for (int i = 0; i < (int)ob->n_verts; i++) {
            fprintf(stderr, " (%.17g, %.17g)", (double)ob->verts[i].x, (double)ob->verts[i].y);
        }
    }
    fprintf(stderr, ": %s\n", vp_strerror(e));
}

/* the record of ob (into *sh, *delta, *wall) */
static void record(const vp_obstacle_t *ob, shape_t *sh, double *delta, fz_wall_t *wall)
{
    *sh = fz_to_shape(ob, delta);
    memset(wall, 0, sizeof *wall);
    if (ob->shape == VP_SHAPE_SEGMENT || ob->shape == VP_SHAPE_CAPSULE) {
        wall->kind = ob->shape == VP_SHAPE_SEGMENT ? 1 : 2;
        wall->a = (pt_t){(double)ob->verts[0].x, (double)ob->verts[0].y};
        wall->b = (pt_t){(double)ob->verts[1].x, (double)ob->verts[1].y};
        wall->half_width = (double)ob->circle.r;
    }
}

static void shadow_add(const vp_obstacle_t *ob)
{
    record(ob, &g_shape[g_n], &g_delta[g_n], &g_wall[g_n]);
    g_cov[g_n] = 0;
    g_n++;
}

static void shadow_del(int k)
{
    g_n--;
    g_shape[k] = g_shape[g_n];
    g_delta[k] = g_delta[g_n];
    g_wall[k] = g_wall[g_n];
    g_cov[k] = g_cov[g_n];
}

/* a finding's reproducer prints ob as the scenario's "unknown" obstacle */
static void set_pending(const vp_obstacle_t *ob, vp_vec2_t s, vp_vec2_t gl)
{
    static shape_t sh;
    static fz_wall_t wall;
    double delta;
    record(ob, &sh, &delta, &wall);
    g_w.pending = &sh;
    g_w.pending_wall = &wall;
    g_w.has_query = 1;
    g_w.qs = (pt_t){(double)s.x, (double)s.y};
    g_w.qg = (pt_t){(double)gl.x, (double)gl.y};
}

/* a finding about an obstacle the planner refused (or accepted) */
static void pending_finding(const vp_obstacle_t *ob, vp_vec2_t s, vp_vec2_t gl, const char *kind, const char *what,
                            vp_err_t e)
{
    set_pending(ob, s, gl);
    fz_finding(&g_w, kind, "%s id %ld: %s", what, (long)ob->id, vp_strerror(e));
}

static int shadow_find(int32_t id)
{
    for (int i = 0; i < g_n; i++) {
        if (g_shape[i].id == id) {
            return i;
        }
    }
    return -1;
}

static void world_update(void)
{
    g_w.shape = g_shape;
    g_w.n = g_n;
    g_w.delta = g_delta;
    g_w.wall = g_wall;
    g_w.pending = NULL;
    g_w.pending_wall = NULL;
    fz_world_prepare(&g_w, FZ_IS_FLOAT, g_enc_c, g_enc_r);
    g_w.covered = g_cover ? g_cov : NULL;
    g_w.cover_tol = g_cover_tol;
    if (!g_cover || !g_p.built) {
        return;
    }
    /* which shapes the planner holds as their cover (k circles within the tolerance, fuzz_check.h), as
     * their circle (a circle), or as one circle that may be either (vp_cover may have refused it) */
    for (int i = 0; i < g_n; i++) {
        int k = fz_obstacle_circles(&g_p, (int32_t)g_shape[i].id);
        g_cov[i] = g_shape[i].is_circle ? 0
                   : (k > 1 || fz_cover_in_range(&g_shape[i], g_enc_r[i], g_cover_tol, FZ_REAL_EPS)) ? 1 : 2;
    }
}

static pt_t pt_of(vp_vec2_t v)
{
    pt_t q = {(double)v.x, (double)v.y};
    return q;
}

/* the least distance of the point a (seg = 0) or the segment a-b from what the planner blocks
 * (fz_shape_gap: the inflated enclosing circles; in the cover model, the shapes grown by the inflation
 * and the tolerance), less a slack (INFINITY when there is none): > 0 is outside every inflated circle
 * by more than the slack. The slack is np_margin plus k x (|centre| + radius), k = 4e-5 (float) or 1e-9
 * (double), 10x VP_CLEAR_EPS / 100x: the library's circle of a polygon tens of kilometres across, and
 * its grid circle grown to contain it, may be larger than the harness's by that much, which
 * np_margin (relative to the workspace) does not cover when the obstacle lies far outside it. */
static double infl_gap(pt_t a, pt_t b, int seg)
{
    double m = INFINITY, infl = g_w.radius + g_w.safety, k = FZ_IS_FLOAT ? 4e-5 : 1e-9;
    for (int i = 0; i < g_n; i++) {
        pt_t c = g_w.enc_c[i];
        double R = g_w.enc_r[i] + infl, slack = g_w.np_margin + k * (fabs(c.x) + fabs(c.y) + R);
        double d = fz_shape_gap(&g_w, i, a, seg ? b : a) - slack;
        m = d < m ? d : m;
    }
    return m;
}

static double poly_len(const pt_t *pts, int n)
{
    double l = 0.0;
    for (int i = 0; i + 1 < n; i++) {
        l += dist(pts[i], pts[i + 1]);
    }
    return l;
}

/* the path kind and lengths of a VP_OK result (the checks of the header comment's "path kind") */
static void check_kind(const vp_path_t *path, const pt_t *pts, vp_vec2_t s, vp_vec2_t gl)
{
    int n = (int)path->n;
    vp_path_kind_t want = g_opts.shortcut ? g_opts.path : VP_PATH_ROADMAP;
    double L = poly_len(pts, n), rel = FZ_IS_FLOAT ? 1e-5 : 1e-9, slack = g_w.tol * (n + 1) + rel * L;
    double le = (double)path->length_exact, lp = (double)path->length;
    pt_t ps = pt_of(s), pg = pt_of(gl);
    if (path->kind != want && !(want == VP_PATH_SHORTEST && path->kind == VP_PATH_SHORTCUT)) {
        fz_finding(&g_w, "path-kind", "asked for path kind %d (shortcut %d), got kind %d", (int)g_opts.path,
                   (int)g_opts.shortcut, (int)path->kind);
    }
    if (fabs(lp - L) > slack) {
        fz_finding(&g_w, "path-length", "kind %d: length %.17g, the polyline of %d points is %.17g long",
                   (int)path->kind, lp, n, L);
    }
    if (path->kind != VP_PATH_SHORTEST) {
        if (memcmp(&path->length_exact, &path->length, sizeof path->length) != 0) {
            fz_finding(&g_w, "path-length", "kind %d: length_exact %.17g differs from length %.17g", (int)path->kind,
                       le, lp);
        }
        if (want == VP_PATH_SHORTEST) { /* a fallback to the roadmap: the shortcut path itself */
            vp_plan_opts_t o = g_opts;
            vp_err_t e;
            o.path = VP_PATH_SHORTCUT;
            e = vp_planner_plan(&g_p, s, gl, &o, &g_path_cmp);
            if (e != VP_OK || g_path_cmp.n != path->n || memcmp(&g_path_cmp.length, &path->length, sizeof path->length) ||
                memcmp(g_path_cmp.pts, path->pts, path->n * sizeof path->pts[0]) != 0) {
                fz_finding(&g_w, "shortest-fallback", "the shortest request fell back to the roadmap (%u points, "
                           "length %.17g), the shortcut plan gives %s, %u points, length %.17g", (unsigned)path->n, lp,
                           vp_strerror(e), (unsigned)g_path_cmp.n, (double)g_path_cmp.length);
            }
        }
        return;
    }
    /* the shortest path */
    if (!(le <= lp + slack) || !(le >= dist(ps, pg) - slack)) {
        fz_finding(&g_w, "shortest-length", "exact length %.17g, polyline %.17g, straight start-goal %.17g", le, lp,
                   dist(ps, pg));
    }
    if (!g_w.voronoi) { /* power mode: every bend on an inflated circle (voronoi: merged circles unknown here) */
        double extra = path->clearance_fallback ? 0.0 : (double)g_opts.clearance;
        for (int i = 1; i + 1 < n; i++) {
            double gap = infl_gap(pts[i], pts[i], 0);
            if (gap > extra + (double)g_opts.max_dev) {
                fz_finding(&g_w, "shortest-bend", "point %d of %d (%.17g, %.17g) is %.17g beyond every inflated circle "
                           "(max_dev %.17g, clearance %.17g)", i, n, pts[i].x, pts[i].y, gap, (double)g_opts.max_dev,
                           extra);
            }
        }
    }
    if (g_w.voronoi || (g_opts.clearance > 0 && !path->clearance_fallback) || g_n == 0 ||
        !(infl_gap(ps, ps, 0) > 0.0) || !(infl_gap(pg, pg, 0) > 0.0)) {
        /* voronoi mode: the shortest path also avoids the merged circles, the shortcut path does not; a
         * clearance kept; start / goal in a margin (the search's graph is not complete there) */
        return;
    }
    {
        vp_plan_opts_t o = g_opts;
        vp_err_t e;
        static pt_t q[VP_MAX_PATH];
        o.path = VP_PATH_SHORTCUT;
        o.count_both = false;
        e = vp_planner_plan(&g_p, s, gl, &o, &g_path_cmp);
        if (e == VP_OK) {
            int m = (int)g_path_cmp.n, clear = 1;
            double lc = (double)g_path_cmp.length;
            for (int i = 0; i < m; i++) {
                q[i] = pt_of(g_path_cmp.pts[i]);
            }
            for (int i = 0; i + 1 < m && clear; i++) {
                clear = infl_gap(q[i], q[i + 1], 1) > 0.0;
            }
            if (clear && !(le <= lc + slack + rel * lc)) {
                fz_finding(&g_w, "shortest-longer", "shortest path: exact length %.17g (%d points); the shortcut path "
                           "(%d points, at least %.3g from every inflated circle) is %.17g long", le, n, m,
                           g_w.np_margin, lc);
            }
        } else if (e == VP_ERR_NO_PATH && !g_w.voronoi) {
            fz_finding(&g_w, "false-no-path", "power mode: the shortcut plan says no_path from (%.17g, %.17g) to "
                       "(%.17g, %.17g), but the shortest path (%d points, length %.17g) found one", ps.x, ps.y, pg.x,
                       pg.y, n, le);
        } else if (e != VP_ERR_NO_PATH && e != VP_ERR_CAPACITY) {
            fz_finding(&g_w, "plan-error", "the shortcut plan beside a shortest path: %s", vp_strerror(e));
        }
    }
}

/* the harness's own judgement of one plan result */
static void check_result(vp_err_t e, const vp_path_t *path, vp_vec2_t s, vp_vec2_t gl)
{
    pt_t ps = pt_of(s), pg = pt_of(gl);
    static pt_t pts[VP_MAX_PATH];
    g_w.has_query = 1;
    g_w.qs = ps;
    g_w.qg = pg;
    int which = -1;
    double cs, cg;
    switch (e) {
    case VP_OK:
        for (int i = 0; i < (int)path->n; i++) {
            pts[i] = pt_of(path->pts[i]);
        }
        fz_check_path(&g_w, pts, (int)path->n, ps, pg);
        check_kind(path, pts, s, gl);
        break;
    case VP_ERR_OUTSIDE:
        if (fz_in_shrunk(&g_w, ps, -g_w.tol) && fz_in_shrunk(&g_w, pg, -g_w.tol)) {
            fz_finding(&g_w, "false-outside", "start (%.17g, %.17g) and goal (%.17g, %.17g) are inside", ps.x, ps.y,
                       pg.x, pg.y);
        }
        break;
    case VP_ERR_COLLISION:
        cs = fz_point_clearance(&g_w, ps, &which);
        cg = fz_point_clearance(&g_w, pg, &which);
        if (cs > g_w.radius + g_w.tol && cg > g_w.radius + g_w.tol) {
            fz_finding(&g_w, "false-collision", "start clearance %.17g, goal clearance %.17g, robot radius %.17g", cs,
                       cg, g_w.radius);
        }
        break;
    case VP_ERR_NO_PATH:
        if (g_p.cfg.diagram == VP_DIAGRAM_POWER) {
            const char *how = "";
            if (fz_path_exists(&g_w, ps, pg, g_n <= FZ_GRID_MAX_SHAPES, &how)) {
                fz_finding(&g_w, "false-no-path", "power mode: no_path from (%.17g, %.17g) to (%.17g, %.17g), but %s",
                           ps.x, ps.y, pg.x, pg.y, how);
            }
        }
        break;
    case VP_ERR_CAPACITY:
        break;
    default:
        fz_finding(&g_w, "plan-error", "vp_planner_plan returned %d (%s)", (int)e, vp_strerror(e));
    }
}

static void check_shadow(void)
{
    if ((int)g_p.n_obst != g_n) {
        fz_finding(&g_w, "obstacle-count", "planner holds %u obstacles, the harness added %d", (unsigned)g_p.n_obst,
                   g_n);
    }
    for (int i = 0; i < g_n; i++) {
        if (vp_planner_find_obstacle(&g_p, (int32_t)g_shape[i].id) == VP_NONE) {
            fz_finding(&g_w, "obstacle-lost", "obstacle id %ld not found", g_shape[i].id);
        }
    }
}

/* ---- refusals, and voronoi mode's merge against VP_COORD_MAX (G4), judged by the harness ----------
 *
 * Every refusal of vp_planner_init, vp_planner_add_obstacle, vp_planner_remove_obstacle and
 * vp_planner_build is checked against the harness's own tests of the input (verdicts 0: the harness
 * says the refusal is not deserved, 1: a band where float and the harness may disagree, either answer
 * accepted, 2: the refusal is certain — and then VP_OK is a finding):
 *   INVALID  circle: a value not finite or r <= 0 (exact: the stored vp_real values, compared in
 *            double). Polygon: 3..VP_MAX_POLY_VERTS finite vertices, strictly convex: each turn
 *            (b - a) x (c - b) and each vertex's side of every edge it is not an end of, relative to the
 *            product of the two lengths (the sine of the angle), in double from the stored values; the
 *            band is |sine| <= 64 eps (eps the vp_real epsilon: the library's vp_real turn is within
 *            about 6 eps |e1| |e2| of exact, the difference of two products of rounded differences), so
 *            near-collinear vertices (slivers, near-duplicates) may go either way, and a zero-length edge
 *            (repeated vertex) is certain. Walls: two ends, finite, half-width > 0, ends apart (exact);
 *            a flat wall's rectangle is made by the library in vp_real, its corners within
 *            d = 4 eps (|a.x| + |a.y| + |b.x| + |b.y| + hw) of exact (fuzz_check.h), which can turn the
 *            right angles of a rectangle whose sides are a few d long by as much as the angle itself: band
 *            when min(length, 2 hw) <= 64 d, else certainly valid (an exact rectangle is never invalid).
 *   RANGE    a stored coordinate, radius or half-width beyond VP_COORD_MAX: certain (exact). The inflated
 *            circumscribed circle (the harness's enclosing circle + robot radius + safety) or its centre,
 *            or a flat wall's corner, beyond VP_COORD_MAX by more than the band b = 1e-4 (float) or 1e-10
 *            (double) x VP_COORD_MAX + 2^-14 m (3 m / 0.06 mm): certain; within b of it: band. b covers
 *            the library's rounding up of a generator radius (relative 1e-6 / 2e-15 plus two grid steps
 *            and the snapping), its enclosing circle's containment tolerance (64 eps relative) and the
 *            float sums, each far below b. Voronoi mode: the merge bound below.
 *   CAPACITY the planner holds VP_MAX_OBSTACLES obstacles; or, in the cover model of power mode on a
 *            built map, a shape other than a circle (the harness has no upper bound of its cover's
 *            count: accepted) or a circle when the map's generators (read from the planner) would pass
 *            VP_MAX_OBSTACLES. Otherwise — the circumscribed model and voronoi mode, one circle per
 *            obstacle, so at most VP_MAX_OBSTACLES = 24 generators against triangles, points, edges and
 *            cuts sized for VP_MAX_GENERATORS = 64 (fuzz_config.h) — CAPACITY is a finding, from an add,
 *            a remove or a build.
 *   init     INVALID: min >= max, radius <= 0, safety < 0, tolerance < 0, or <= 0 in the cover model of
 *            power mode (exact); a side not wider than 2 radii (band: 8 eps of the coordinates). RANGE: a
 *            value beyond VP_COORD_MAX (exact); radius + safety within the band b of it (the probe
 *            generator).
 *
 * G4, voronoi mode. The library merges circumscribed circles (not inflated) while two touch,
 * |c1 - c2| <= r1 + r2 + 2 infl (infl = robot radius + safety), each merge the smallest circle
 * enclosing the two (vp_circles.h), and a merged circle whose centre or inflated radius is beyond
 * VP_COORD_MAX is VP_ERR_RANGE for the build, a local add and a remove (voroplan.h; nothing changes).
 * Upper bound (merge_may_range): every merged circle E made from a set S of m input circles (in any
 * order of merges: a binary tree over S) has
 *   (a) its centre in the convex hull of S's centres (the enclosing circle of two circles is centred on
 *       the segment between their centres, or is the larger one), so within S's bounding box B_S, and
 *   (b) r_E <= rho + (D / 2) log2 m, rho the largest radius of S, D the diagonal of B_S.
 * Proof of (b) by induction: a leaf has r = rho at most (log2 1 = 0). E = enclose(A, B): either one
 * holds the other, r_E = max(r_A, r_B), or r_E = (|c_A - c_B| + r_A + r_B) / 2 <= D / 2 + (r_A + r_B) / 2
 * (both centres in B_S by (a)) <= rho + (D / 2)(1 + (log2 m_A + log2 m_B) / 2) = rho + (D / 2) log2(2
 * sqrt(m_A m_B)) <= rho + (D / 2) log2(m_A + m_B) (2 sqrt(xy) <= x + y).
 * Groups: starting from singletons, two sets are joined while their regions (centre in B_S, radius at
 * most U_S = the bound (b)) may touch: distance(B_S, B_T) <= U_S + U_T + 2 infl + slack (slack: the
 * band's relative part of the magnitudes, + 2^-14 m). When no two sets may touch, no merge can ever
 * join circles of two sets (by induction over the merges: a merged circle of S stays in S's region),
 * so every merged circle lies in the region of one set: a centre in B_S, a radius <= U_S. VP_ERR_RANGE
 * is accepted only when, for some set, U_S + infl or a coordinate of B_S comes within the band b of
 * VP_COORD_MAX; otherwise a finding.
 * Lower bound (merge_must_range): circles that touch by more than the slack are in one group at the end
 * (a merged circle holds its inputs, so the circles holding two touching ones touch too), and a merged
 * circle holding circles i and j has r >= (|c_i - c_j| + r_i + r_j) / 2 and >= r_i. When that bound of
 * some group + infl passes VP_COORD_MAX by more than b, a built voronoi map (VP_OK) is a finding.
 * Local == fresh (the contract: the map equals a full build of its obstacles): an add or a remove that
 * says VP_ERR_RANGE (voronoi, built map) must be the answer of a fresh build of the obstacles it would
 * have made; an accepted update whose obstacles a fresh build refuses with VP_ERR_RANGE is a finding
 * (check_fresh). */
static double range_band(void)
{
    return (FZ_IS_FLOAT ? 1e-4 : 1e-10) * (double)VP_COORD_MAX + 0x1p-14;
}

static double range_rel(void)
{
    return FZ_IS_FLOAT ? 1e-4 : 1e-10;
}

/* strict convexity of v[0..n) (either orientation): 0 certain, 1 band, 2 certainly not */
static int convex_verdict(const pt_t *v, int n)
{
    double band = 64.0 * FZ_REAL_EPS;
    int pos = 0, neg = 0, amb = 0, sign;
    if (n < 3 || n > VP_MAX_POLY_VERTS) {
        return 2;
    }
    for (int i = 0; i < n; i++) {
        pt_t a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
        double ex = b.x - a.x, ey = b.y - a.y, fx = c.x - b.x, fy = c.y - b.y;
        double l = hypot(ex, ey) * hypot(fx, fy), t = ex * fy - ey * fx;
        if (l == 0.0) {
            return 2; /* a repeated vertex: the turn is 0 in vp_real too */
        }
        if (fabs(t) <= band * l) {
            amb = 1;
        } else if (t > 0) {
            pos++;
        } else {
            neg++;
        }
    }
    if (pos > 0 && neg > 0) {
        return 2;
    }
    if (pos == 0 && neg == 0) {
        return 1;
    }
    sign = pos > 0 ? 1 : -1;
    for (int i = 0; i < n; i++) {
        pt_t a = v[i], b = v[(i + 1) % n];
        for (int j = 0; j < n; j++) {
            double s, l;
            if (j == i || j == (i + 1) % n) {
                continue;
            }
            s = cross(a, b, v[j]);
            l = dist(a, b) * dist(a, v[j]);
            if (fabs(s) <= band * l) {
                amb = 1;
            } else if (s * sign < 0) {
                return 2; /* a star: a vertex on the outer side of an edge */
            }
        }
    }
    return amb;
}

/* VP_ERR_INVALID for ob: 0 certainly valid, 1 band, 2 certainly invalid (the header above) */
static int invalid_verdict(const vp_obstacle_t *ob)
{
    if (ob->shape == VP_SHAPE_CIRCLE) {
        double x = (double)ob->circle.c.x, y = (double)ob->circle.c.y, r = (double)ob->circle.r;
        return (!isfinite(x) || !isfinite(y) || !isfinite(r) || !(r > 0.0)) ? 2 : 0;
    }
    if (ob->shape == VP_SHAPE_POLYGON) {
        pt_t v[MAX_VERTS];
        int n = ob->n_verts;
        if (n < 3 || n > VP_MAX_POLY_VERTS) {
            return 2;
        }
        for (int i = 0; i < n; i++) {
            v[i] = (pt_t){(double)ob->verts[i].x, (double)ob->verts[i].y};
            if (!isfinite(v[i].x) || !isfinite(v[i].y)) {
                return 2;
            }
        }
        return convex_verdict(v, n);
    }
    if (ob->shape == VP_SHAPE_SEGMENT || ob->shape == VP_SHAPE_CAPSULE) {
        pt_t a = {(double)ob->verts[0].x, (double)ob->verts[0].y}, b = {(double)ob->verts[1].x, (double)ob->verts[1].y};
        double hw = (double)ob->circle.r, d;
        if (ob->n_verts != 2 || !isfinite(a.x) || !isfinite(a.y) || !isfinite(b.x) || !isfinite(b.y) ||
            !isfinite(hw) || !(hw > 0.0) || (a.x == b.x && a.y == b.y)) {
            return 2;
        }
        if (ob->shape == VP_SHAPE_CAPSULE) {
            return 0;
        }
        d = 4.0 * FZ_REAL_EPS * (fabs(a.x) + fabs(a.y) + fabs(b.x) + fabs(b.y) + hw);
        return fmin(dist(a, b), 2.0 * hw) > 64.0 * d ? 0 : 1;
    }
    return 2;
}

/* VP_ERR_RANGE for ob on its own: 0 certainly in range, 1 band, 2 certainly out (the header above) */
static int range_verdict(const vp_obstacle_t *ob)
{
    double M = 0.0, big, lim = (double)VP_COORD_MAX, band = range_band(), delta, r;
    shape_t sh = fz_to_shape(ob, &delta);
    pt_t c;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        M = fmax(fmax(fabs((double)ob->circle.c.x), fabs((double)ob->circle.c.y)), (double)ob->circle.r);
    } else {
        int n = ob->shape == VP_SHAPE_POLYGON ? ob->n_verts : 2;
        for (int i = 0; i < n && i < VP_MAX_POLY_VERTS; i++) {
            M = fmax(M, fmax(fabs((double)ob->verts[i].x), fabs((double)ob->verts[i].y)));
        }
        if (ob->shape != VP_SHAPE_POLYGON) {
            M = fmax(M, (double)ob->circle.r);
        }
    }
    if (M > lim) {
        return 2;
    }
    fz_shape_enclosing(&sh, &c, &r);
    big = fmax(r + g_w.radius + g_w.safety, fmax(fabs(c.x), fabs(c.y)));
    for (int i = 0; ob->shape == VP_SHAPE_SEGMENT && i < 4; i++) { /* the rectangle's corners */
        big = fmax(big, fmax(fabs(sh.v[i].x), fabs(sh.v[i].y)));
    }
    return big > lim + band ? 2 : (big > lim - band ? 1 : 0);
}

/* the generators the built map holds (read from the planner: counts, no geometry) */
static int gens_in_use(void)
{
    int k = 0;
    for (int i = 0; i < g_n; i++) {
        k += fz_obstacle_circles(&g_p, (int32_t)g_shape[i].id);
    }
    return k;
}

/* may an add of ob say VP_ERR_CAPACITY (the header above)? */
static int add_capacity_ok(const vp_obstacle_t *ob)
{
    if (g_n >= VP_MAX_OBSTACLES) {
        return 1;
    }
    if (!g_p.built || !g_cover) {
        return 0;
    }
    return ob->shape != VP_SHAPE_CIRCLE || gens_in_use() + 1 > VP_MAX_OBSTACLES;
}

/* may a remove (of a known id) or a build say VP_ERR_CAPACITY? Only in the cover model with more
 * generators than the circumscribed model can reach (a build: in the cover model) */
static int remove_capacity_ok(void)
{
    return g_p.built && g_cover && gens_in_use() > VP_MAX_OBSTACLES;
}

/* the circles the voronoi-mode merge starts from: the enclosing circle of each shape of the record but
 * the one with id `without`, and of `extra` (or NULL) */
static int merge_inputs(fz_circ_t *out, const vp_obstacle_t *extra, long without)
{
    int n = 0;
    for (int i = 0; i < g_n; i++) {
        if (g_shape[i].id != without) {
            fz_shape_enclosing(&g_shape[i], &out[n].c, &out[n].r);
            n++;
        }
    }
    if (extra != NULL) {
        double delta;
        shape_t sh = fz_to_shape(extra, &delta);
        fz_shape_enclosing(&sh, &out[n].c, &out[n].r);
        n++;
    }
    return n;
}

VP_STATIC_ASSERT(VP_COORD_MAX == 30000, fz_coord_max_is_the_librarys);

/* the upper bound of the header (fz_merge_may_range, fuzz_check.c: the scenario harness uses it too) */
static int merge_may_range(const fz_circ_t *in, int n, double *worst)
{
    return fz_merge_may_range(in, n, g_w.radius + g_w.safety, FZ_IS_FLOAT, worst);
}

/* the lower bound of the header: 1 when a merged circle of in[0..n) is certainly beyond VP_COORD_MAX */
static int merge_must_range(const fz_circ_t *in, int n, double *worst)
{
    static int par[VP_MAX_OBSTACLES + 1];
    double infl = g_w.radius + g_w.safety, lim = (double)VP_COORD_MAX, rel = range_rel();
    *worst = 0.0;
    for (int i = 0; i < n; i++) {
        par[i] = i;
    }
    for (int i = 0; i < n; i++) {
        for (int j = i + 1; j < n; j++) {
            double d = dist(in[i].c, in[j].c);
            double slack = rel * (fabs(in[i].c.x) + fabs(in[i].c.y) + fabs(in[j].c.x) + fabs(in[j].c.y) + in[i].r +
                                  in[j].r + infl) + 0x1p-14;
            if (d < in[i].r + in[j].r + 2.0 * infl - slack) {
                int a = i, b = j;
                while (par[a] != a) {
                    a = par[a];
                }
                while (par[b] != b) {
                    b = par[b];
                }
                par[a < b ? b : a] = a < b ? a : b;
            }
        }
    }
    for (int i = 0; i < n; i++) {
        int a = i;
        while (par[a] != a) {
            a = par[a];
        }
        *worst = fmax(*worst, in[i].r + infl);
        for (int j = i + 1; j < n; j++) {
            int b = j;
            while (par[b] != b) {
                b = par[b];
            }
            if (a == b) {
                *worst = fmax(*worst, 0.5 * (dist(in[i].c, in[j].c) + in[i].r + in[j].r) + infl);
            }
        }
    }
    return *worst > lim + range_band();
}

/* g_ref := a fresh planner of the map's obstacles but id `without`, and `extra` (or NULL); its build's
 * result */
static vp_err_t fresh_build_of(const vp_obstacle_t *extra, long without)
{
    if (vp_planner_init(&g_ref, &g_p.cfg) != VP_OK) {
        fz_finding(&g_w, "fresh-init", "the planner's own configuration is refused");
    }
    for (vp_idx_t i = 0; i < g_p.n_obst; i++) {
        vp_err_t ea;
        if ((long)g_p.obst[i].id == without) {
            continue;
        }
        ea = vp_planner_add_obstacle(&g_ref, &g_p.obst[i]);
        if (ea != VP_OK) {
            fz_finding(&g_w, "fresh-add", "obstacle id %ld of the map refused by a fresh planner: %s",
                       (long)g_p.obst[i].id, vp_strerror(ea));
        }
    }
    if (extra != NULL) {
        vp_err_t ea = vp_planner_add_obstacle(&g_ref, extra);
        if (ea != VP_OK) {
            fz_finding(&g_w, "fresh-add", "obstacle id %ld refused by a fresh planner (unbuilt): %s", (long)extra->id,
                       vp_strerror(ea));
        }
    }
    return vp_planner_build(&g_ref);
}

/* a voronoi-mode VP_ERR_RANGE of a local add (extra) or remove (without) on the built map: the merge
 * bound must allow it, and a fresh build of the obstacles the change would have made must say it too */
static void check_merge_refusal(const vp_obstacle_t *extra, long without, vp_vec2_t s, vp_vec2_t gl, const char *what)
{
    static fz_circ_t in[VP_MAX_OBSTACLES + 1];
    double worst;
    int n = merge_inputs(in, extra, without);
    vp_err_t eb;
    if (extra != NULL) {
        set_pending(extra, s, gl);
    }
    if (!merge_may_range(in, n, &worst)) {
        fz_finding(&g_w, "range-refused", "%s: VP_ERR_RANGE, but the harness bounds every merged circle of the %d "
                   "obstacles by %.17g (its |centre coordinates| and inflated radius; VP_COORD_MAX %d, band %.3g)",
                   what, n, worst, (int)VP_COORD_MAX, range_band());
    }
    eb = fresh_build_of(extra, without);
    g_w.pending = NULL;
    if (eb != VP_ERR_RANGE) {
        if (extra != NULL) {
            set_pending(extra, s, gl);
        }
        fz_finding(&g_w, "local-vs-fresh", "%s on the built map: VP_ERR_RANGE (a merged circle beyond VP_COORD_MAX); a "
                   "fresh build of the obstacles it would leave: %s", what, vp_strerror(eb));
    }
}

/* the harness's judgement of an add's result e (ob not yet in the record); 1 when ob is now held */
static int judge_add(const vp_obstacle_t *ob, vp_err_t e, vp_vec2_t s, vp_vec2_t gl, const char *what)
{
    int inv = invalid_verdict(ob), rng = range_verdict(ob), dup = shadow_find(ob->id) >= 0;
    switch (e) {
    case VP_OK:
        if (dup) {
            fz_finding(&g_w, "duplicate-accepted", "id %ld added twice", (long)ob->id);
        }
        if (inv == 2) {
            pending_finding(ob, s, gl, "invalid-accepted", what, e);
        }
        if (rng == 2) {
            pending_finding(ob, s, gl, "range-accepted", what, e);
        }
        return 1;
    case VP_ERR_INVALID:
        if (inv == 0) {
            pending_finding(ob, s, gl, "invalid-refused", what, e);
        }
        return 0;
    case VP_ERR_RANGE:
        if (rng == 0) {
            if (!g_w.voronoi || !g_p.built || dup) {
                pending_finding(ob, s, gl, "range-refused", what, e);
            }
            check_merge_refusal(ob, LONG_MIN, s, gl, what);
        }
        return 0;
    case VP_ERR_DUPLICATE:
        if (!dup) {
            pending_finding(ob, s, gl, "add-error", what, e);
        }
        return 0;
    case VP_ERR_CAPACITY:
        if (!add_capacity_ok(ob)) {
            pending_finding(ob, s, gl, "capacity-refused", what, e);
        }
        return 0;
    case VP_ERR_INTERNAL:
        if (!(g_w.voronoi && suppressed("G1"))) {
            pending_finding(ob, s, gl, "add-error", what, e);
        }
        return 0;
    default:
        pending_finding(ob, s, gl, "add-error", what, e);
        return 0;
    }
}

/* the harness's judgement of vp_planner_init's result e for cfg (the header above) */
static void judge_init(const vp_planner_cfg_t *cfg, vp_err_t e)
{
    double lx = (double)cfg->ws_min.x, ly = (double)cfg->ws_min.y, hx = (double)cfg->ws_max.x,
           hy = (double)cfg->ws_max.y, rr = (double)cfg->robot_radius, sf = (double)cfg->safety,
           tl = (double)cfg->tolerance, lim = (double)VP_COORD_MAX, band = range_band();
    double wb = 8.0 * FZ_REAL_EPS * (fabs(lx) + fabs(ly) + fabs(hx) + fabs(hy) + rr);
    double mx = fmax(fmax(fabs(lx), fabs(ly)), fmax(fabs(hx), fabs(hy))), ws = fmin(hx - lx - 2 * rr, hy - ly - 2 * rr);
    int rng = (mx > lim || rr > lim || sf > lim || tl > lim || rr + sf > lim + band) ? 2 : (rr + sf > lim - band ? 1 : 0);
    int inv = !(lx < hx && ly < hy) || !(rr > 0) || sf < 0 || tl < 0 ||
                      (cfg->diagram == VP_DIAGRAM_POWER && cfg->model == VP_MODEL_COVER && !(tl > 0)) || ws < -wb
                  ? 2
                  : (ws <= wb ? 1 : 0);
    if (e == VP_OK ? (inv == 2 || rng == 2)
                   : !((e == VP_ERR_INVALID && inv >= 1) || (e == VP_ERR_RANGE && rng >= 1))) {
        fz_finding(&g_w, "init-error", "vp_planner_init: %s; the harness's verdict: invalid %d, out of range %d "
                   "(0 no, 1 either, 2 certain)", vp_strerror(e), inv, rng);
    }
}

/* plan the query on the updated map and on a fresh build of the same obstacles: bit for bit */
static void check_fresh(vp_vec2_t s, vp_vec2_t gl, const vp_plan_opts_t *opts)
{
    vp_err_t e1, e2, eb;
    if (vp_planner_init(&g_ref, &g_p.cfg) != VP_OK) {
        fz_finding(&g_w, "fresh-init", "the planner's own configuration is refused");
    }
    for (vp_idx_t i = 0; i < g_p.n_obst; i++) {
        vp_err_t ea = vp_planner_add_obstacle(&g_ref, &g_p.obst[i]);
        if (ea != VP_OK) {
            fz_finding(&g_w, "fresh-add", "obstacle id %ld of the updated map refused by a fresh planner: %s",
                       (long)g_p.obst[i].id, vp_strerror(ea));
        }
    }
    eb = vp_planner_build(&g_ref);
    if (eb == VP_ERR_CAPACITY && g_cover) {
        return; /* the cover model: an update may fit where a full build does not (or the reverse) */
    }
    if (eb == VP_ERR_RANGE && g_w.voronoi) {
        static fz_circ_t in[VP_MAX_OBSTACLES + 1];
        double worst;
        int may = merge_may_range(in, merge_inputs(in, NULL, LONG_MIN), &worst);
        fz_finding(&g_w, "local-vs-fresh", "the locally updated map holds obstacles whose fresh build says VP_ERR_RANGE "
                   "(a merged circle beyond VP_COORD_MAX; the harness's bound %.17g: %s); the update should have "
                   "said so", worst, may ? "may be beyond" : "within the range");
    }
    if (eb != VP_OK) {
        fz_finding(&g_w, "fresh-build", "fresh build of the updated map's obstacles: %s", vp_strerror(eb));
    }
    e1 = vp_planner_plan(&g_p, s, gl, opts, &g_path);
    e2 = vp_planner_plan(&g_ref, s, gl, opts, &g_path_ref);
    TRACE("  plan (local / fresh): %s %u pts len %.17g / %s %u pts len %.17g\n", vp_strerror(e1),
          (unsigned)g_path.n, (double)g_path.length, vp_strerror(e2), (unsigned)g_path_ref.n, (double)g_path_ref.length);
    check_result(e1, &g_path, s, gl);
    if (g_opts.path == VP_PATH_SHORTEST && g_opts.shortcut &&
        ((suppressed("G13") && g_opts.clearance > 0) ||
         (suppressed("G14") && (!(infl_gap(pt_of(s), pt_of(s), 0) > 0.0) || !(infl_gap(pt_of(gl), pt_of(gl), 0) > 0.0))))) {
        return; /* known open: the shortest path out of (into) a margin differs after a local update */
    }
    if (suppressed("G9") && e1 == VP_OK && e2 == VP_OK &&
        memcmp(&g_path.length, &g_path_ref.length, sizeof g_path.length) == 0 &&
        (g_path.n + 1u == g_path_ref.n || g_path_ref.n + 1u == g_path.n)) {
        return; /* known open: the same length with one point more or less */
    }
    if (e1 != e2) {
        fz_finding(&g_w, "local-vs-fresh", "updated map: %s, fresh build: %s", vp_strerror(e1), vp_strerror(e2));
    }
    if (e1 == VP_OK && (g_path.n != g_path_ref.n || memcmp(&g_path.length, &g_path_ref.length, sizeof g_path.length) ||
                        memcmp(g_path.pts, g_path_ref.pts, g_path.n * sizeof g_path.pts[0]) != 0)) {
        unsigned k = 0;
        while (k + 1 < g_path.n && k + 1 < g_path_ref.n &&
               memcmp(&g_path.pts[k], &g_path_ref.pts[k], sizeof g_path.pts[k]) == 0) {
            k++;
        }
        fz_finding(&g_w, "local-vs-fresh", "updated map: %u points, length %.17g; fresh build: %u points, length %.17g; "
                   "point %u: (%.17g, %.17g) vs (%.17g, %.17g)", (unsigned)g_path.n, (double)g_path.length,
                   (unsigned)g_path_ref.n, (double)g_path_ref.length, k, (double)g_path.pts[k].x,
                   (double)g_path.pts[k].y, (double)g_path_ref.pts[k].x, (double)g_path_ref.pts[k].y);
    }
}

/* The plan options from the header's second byte h1: bit 3 the search, bit 4 count_both, bits 5-7 (k) the
 * path kind, bit 2 (alt) a variant of it. k = 0, 5, 7 keep the encoding from before the path kinds
 * (VP_PATH_SHORTCUT; alt: opts.shortcut off, the roadmap path), so that reproducers and corpora written
 * then (F3, G1, G10 have h1 = 0xff, G11 0xa4) decode as they did. No byte is read.
 *   k = 1  VP_PATH_SHORTEST, defaults (max_dev 0.01 m, clearance 0); alt: opts.shortcut off, which
 *          makes it the roadmap path whatever opts.path says
 *   k = 2  VP_PATH_SHORTEST with clearance = the robot radius; alt: clearance = the workspace size, which
 *          no map allows (the fallback to none, out->clearance_fallback)
 *   k = 3  VP_PATH_ROADMAP through opts.path (opts.shortcut on); alt: and opts.shortcut off
 *   k = 4  VP_PATH_SHORTEST with max_dev 1e-4 m (many polyline points, below float resolution at 30 km);
 *          alt: max_dev 0.5 m
 *   k = 6  VP_PATH_SHORTEST with max_dev 1e-3 x the workspace size; alt: and clearance 1e-3 m */
static void decode_opts(uint8_t h1, const gen_t *g, vp_plan_opts_t *o)
{
    int alt = (h1 & 4) != 0;
    vp_plan_opts_default(o);
    o->search = (h1 & 8) ? VP_SEARCH_CLASSICAL : VP_SEARCH_IMPROVED;
    o->count_both = (h1 & 16) != 0;
    switch ((h1 >> 5) & 7) {
    default: /* 0, 5, 7 */
        o->path = VP_PATH_SHORTCUT; /* (explicit: the library's default may change) */
        o->shortcut = !alt;
        break;
    case 1:
        o->path = VP_PATH_SHORTEST;
        o->shortcut = !alt;
        break;
    case 2:
        o->path = VP_PATH_SHORTEST;
        o->clearance = (vp_real)(alt ? g->S : g->rr);
        break;
    case 3:
        o->path = VP_PATH_ROADMAP;
        o->shortcut = !alt;
        break;
    case 4:
        o->path = VP_PATH_SHORTEST;
        o->max_dev = (vp_real)(alt ? 0.5 : 1e-4);
        break;
    case 6:
        o->path = VP_PATH_SHORTEST;
        o->max_dev = (vp_real)(1e-3 * g->S);
        o->clearance = (vp_real)(alt ? 1e-3 : 0.0);
        break;
    }
}

/* the plan options as vp_plan arguments, for the reproducer */
static void note_opts(const vp_plan_opts_t *o)
{
    static const char *const kinds[3] = {"shortest", "shortcut", "roadmap"};
    int k = (int)o->path;
    snprintf(g_note, sizeof g_note, "--path %s%s%s", k >= 0 && k < 3 ? kinds[k] : "?",
             o->shortcut ? "" : " --no-shortcut", o->search == VP_SEARCH_CLASSICAL ? " --dijkstra classical" : "");
    if (o->path == VP_PATH_SHORTEST && o->shortcut) {
        size_t l = strlen(g_note);
        snprintf(g_note + l, sizeof g_note - l, " --clearance %.17g (max_dev %.17g)", (double)o->clearance,
                 (double)o->max_dev);
    }
}

static const double k_rad[8] = {0.25, 0.1, 0.01, 0.5, 1.0, 1e-3, 0.3, -1};
/* the cover model's tolerance (header byte h2, bits 1-3); negative: that fraction of the workspace size */
static const double k_cover_tol[8] = {0.05, 0.1, 0.2, 0.5, -0.01, -0.02, -0.05, 0.01};
static const double k_saf[8] = {0.0, 0.0, 0.15, 0.3, 1e-6, 0.05, -1, 0.0};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rd_t r = {data, size, 0};
    gen_t g;
    vp_planner_cfg_t cfg;
    vp_plan_opts_t opts;
    vp_vec2_t s, gl;
    uint8_t h0 = u8(&r), h1 = u8(&r), h2 = u8(&r);
    int ops = 0;

    memset(&g, 0, sizeof g);
    switch (h0 & 7) {
    default:
    case 0: g.lx = 0; g.ly = 0; g.hx = 10; g.hy = 10; break;
    case 1: g.lx = 0; g.ly = 0; g.hx = 20; g.hy = 15; break;
    case 2: g.lx = 0; g.ly = 0; g.hx = 1; g.hy = 1; break;
    case 3: g.lx = -VP_COORD_MAX; g.ly = VP_COORD_MAX - 10; g.hx = -VP_COORD_MAX + 20; g.hy = VP_COORD_MAX; break;
    case 4: g.lx = -VP_COORD_MAX; g.ly = -VP_COORD_MAX; g.hx = VP_COORD_MAX; g.hy = VP_COORD_MAX; break;
    case 5: g.lx = 0; g.ly = 0; g.hx = 12; g.hy = 10; break;
    case 6:
        g.lx = -100 + 200 * frac(&r);
        g.ly = -100 + 200 * frac(&r);
        g.hx = g.lx + 0.3 + 50 * frac(&r);
        g.hy = g.ly + 0.3 + 50 * frac(&r);
        break;
    case 7: g.lx = 100; g.ly = 0; g.hx = 100.75; g.hy = 40; break;
    }
    g.S = fmax(g.hx - g.lx, g.hy - g.ly);
    g.rr = k_rad[(h0 >> 3) & 7];
    if (g.rr < 0) {
        g.rr = 1e-3 + 2 * frac(&r);
    }
    g.safety = k_saf[(h0 >> 6) | ((h1 & 1) << 2)];
    if (g.safety < 0) {
        g.safety = frac(&r);
    }
    g.next_id = 1;
    g.ext = (h2 & 16) != 0;
    g_cover_tol = k_cover_tol[(h2 >> 1) & 7];
    g_cover_tol = g_cover_tol < 0 ? -g_cover_tol * g.S : g_cover_tol;

    vp_planner_cfg_default(&cfg);
    cfg.ws_min = (vp_vec2_t){(vp_real)g.lx, (vp_real)g.ly};
    cfg.ws_max = (vp_vec2_t){(vp_real)g.hx, (vp_real)g.hy};
    cfg.robot_radius = (vp_real)g.rr;
    cfg.safety = (vp_real)g.safety;
    cfg.diagram = (h1 & 2) ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
    /* the obstacle model (h2 bit 0): the cover model (power mode's default; voronoi mode ignores it and
     * holds circumscribed circles) at the tolerance of bits 1-3, or the circumscribed model */
    cfg.model = (h2 & 1) ? VP_MODEL_COVER : VP_MODEL_CIRCUMSCRIBED;
    cfg.tolerance = (vp_real)g_cover_tol;
    g_cover = (h2 & 1) && cfg.diagram == VP_DIAGRAM_POWER;
    decode_opts(h1, &g, &opts);
    g_opts = opts;

    memset(&g_w, 0, sizeof g_w);
    g_w.lo = (pt_t){(double)cfg.ws_min.x, (double)cfg.ws_min.y};
    g_w.hi = (pt_t){(double)cfg.ws_max.x, (double)cfg.ws_max.y};
    g_w.radius = (double)cfg.robot_radius;
    g_w.safety = (double)cfg.safety;
    g_w.what = g_what;
    g_w.voronoi = cfg.diagram == VP_DIAGRAM_VORONOI;
    note_opts(&opts);
    g_w.plan_note = g_note;
    snprintf(g_what, sizeof g_what, "api harness, %s mode, %s, %s model", cfg.diagram == VP_DIAGRAM_POWER ? "power" : "voronoi",
             FZ_IS_FLOAT ? "float" : "double", (h2 & 1) ? "cover" : "circumscribed");
    if (h2 & 1) {
        snprintf(g_model_json, sizeof g_model_json, "\"model\": {\"obstacles\": \"cover\", \"tolerance\": %.17g}",
                 (double)cfg.tolerance);
    } else {
        snprintf(g_model_json, sizeof g_model_json, "\"model\": {\"obstacles\": \"circumscribed\"}");
    }
    g_w.model_json = g_model_json;
    g_n = 0;
    world_update();

    {
        vp_err_t ei = vp_planner_init(&g_p, &cfg);
        judge_init(&cfg, ei);
        if (ei != VP_OK) {
            return 0; /* an invalid configuration, refused as it deserved: nothing more to try */
        }
    }
    {
        pt_t a = gen_point(&r, &g), b = gen_point(&r, &g);
        s = (vp_vec2_t){(vp_real)a.x, (vp_real)a.y};
        gl = (vp_vec2_t){(vp_real)b.x, (vp_real)b.y};
    }
    TRACE("init ws [%.17g, %.17g]-[%.17g, %.17g] radius %.17g safety %.17g, %s%s; %s; query (%.17g, %.17g) -> "
          "(%.17g, %.17g)\n", g.lx, g.ly, g.hx, g.hy, (double)cfg.robot_radius, (double)cfg.safety, g_what,
          g.ext ? ", extended shapes" : "", g_note, (double)s.x, (double)s.y, (double)gl.x, (double)gl.y);

    while (more(&r) && ops++ < FZ_MAX_OPS) {
        uint8_t op = u8(&r);
        int mutated = 0;
        g_w.has_query = 1; /* findings print the current query with the scenario */
        g_w.qs = pt_of(s);
        g_w.qg = pt_of(gl);
        switch (op % 8) {
        case 0:
        case 1:
        case 2: { /* add a circle */
            vp_obstacle_t ob;
            pt_t c = gen_point(&r, &g);
            double rad = gen_radius(&r, &g, c);
            vp_err_t e;
            memset(&ob, 0, sizeof ob);
            ob.id = g.next_id++;
            ob.shape = VP_SHAPE_CIRCLE;
            ob.circle.c = (vp_vec2_t){(vp_real)c.x, (vp_real)c.y};
            ob.circle.r = (vp_real)rad;
            remember(&g, c, rad);
            e = vp_planner_add_obstacle(&g_p, &ob);
            trace_ob("add circle", &ob, e);
            if (judge_add(&ob, e, s, gl, "add circle")) {
                shadow_add(&ob);
            }
            mutated = 1;
            break;
        }
        case 3: { /* add a polygon (with the header's extended shapes: or a wall, or a non-convex polygon) */
            vp_obstacle_t ob;
            vp_err_t e;
            int nonconvex;
            memset(&ob, 0, sizeof ob);
            ob.id = g.next_id++;
            nonconvex = gen_polygon(&r, &g, &ob) < 0;
            if (big_cover(&ob) && suppressed("G53")) {
                TRACE("op add polygon or wall id %ld: skipped (G53: a cover far beyond the capacity)\n", (long)ob.id);
                break;
            }
            e = vp_planner_add_obstacle(&g_p, &ob);
            trace_ob(ob.shape == VP_SHAPE_POLYGON ? "add polygon" : "add wall", &ob, e);
            if (e == VP_OK && nonconvex && clearly_nonconvex(&ob)) {
                pending_finding(&ob, s, gl, "nonconvex-accepted", "a non-convex polygon", e);
            } else if (judge_add(&ob, e, s, gl, ob.shape == VP_SHAPE_POLYGON ? "add polygon" : "add wall")) {
                shadow_add(&ob);
            }
            mutated = 1;
            break;
        }
        case 4: { /* remove a known obstacle, or an unknown id */
            uint8_t b = u8(&r);
            int32_t id = g_n > 0 && (b & 0x80) == 0 ? (int32_t)g_shape[b % g_n].id : (int32_t)(b & 0x7f) + 1000;
            int k = shadow_find(id);
            vp_err_t e = vp_planner_remove_obstacle(&g_p, id);
            TRACE("op remove id %ld: %s\n", (long)id, vp_strerror(e));
            if (e == VP_OK) {
                if (k < 0) {
                    fz_finding(&g_w, "remove-unknown", "removing unknown id %ld succeeded", (long)id);
                }
                shadow_del(k);
            } else if (e == VP_ERR_RANGE && g_w.voronoi && g_p.built && k >= 0) {
                /* voronoi mode, a merged circle of the rest beyond VP_COORD_MAX (the contract of
                 * vp_planner_remove_obstacle; nothing changed, G47): the bound must allow it, and a
                 * fresh build of the rest must say it */
                check_merge_refusal(NULL, (long)id, s, gl, "remove");
            } else if (e == VP_ERR_CAPACITY && k >= 0 && remove_capacity_ok()) {
                /* the cover model beyond the circumscribed model's generator count */
            } else if (e != VP_ERR_NOT_FOUND || k >= 0) {
                fz_finding(&g_w, e == VP_ERR_CAPACITY ? "capacity-refused" : "remove-error",
                           "remove id %ld (%s to the harness, map %s): %s", (long)id, k >= 0 ? "known" : "unknown",
                           g_p.built ? "built" : "not built", vp_strerror(e));
            }
            mutated = 1;
            break;
        }
        case 5: { /* build */
            vp_err_t e = vp_planner_build(&g_p);
            TRACE("op build: %s\n", vp_strerror(e));
            if (e == VP_ERR_RANGE && g_w.voronoi) {
                /* G4: accepted only where the harness's merge bound allows it */
                static fz_circ_t in[VP_MAX_OBSTACLES + 1];
                double worst;
                if (!merge_may_range(in, merge_inputs(in, NULL, LONG_MIN), &worst)) {
                    fz_finding(&g_w, "build-error", "build: VP_ERR_RANGE, but the harness bounds every merged circle "
                               "by %.17g (its |centre coordinates| and inflated radius; VP_COORD_MAX %d, band %.3g)",
                               worst, (int)VP_COORD_MAX, range_band());
                }
            } else if (e == VP_ERR_CAPACITY ? !g_cover : e != VP_OK) {
                /* CAPACITY: only the cover model's k circles per obstacle can pass the capacities */
                fz_finding(&g_w, e == VP_ERR_CAPACITY ? "capacity-refused" : "build-error", "build: %s", vp_strerror(e));
            }
            break;
        }
        case 6: { /* a new query */
            pt_t a = gen_point(&r, &g), b;
            if (op & 0x80) { /* in the safety margin of the last shape */
                if (g_n > 0) {
                    const shape_t *sh = &g_shape[g_n - 1];
                    double ang = frac(&r) * 6.283185307179586, d = g.rr + frac(&r) * g.safety + fabs(tiny(&r));
                    pt_t base = sh->is_capsule ? ((u8(&r) & 1) ? sh->d : sh->c)
                                               : (sh->is_circle ? sh->c : sh->v[u8(&r) % sh->n]);
                    double br = sh->is_circle || sh->is_capsule ? sh->r : 0.0;
                    a.x = base.x + (br + d) * cos(ang);
                    a.y = base.y + (br + d) * sin(ang);
                }
            }
            b = gen_point(&r, &g);
            if (op & 0x40) {
                s = (vp_vec2_t){(vp_real)a.x, (vp_real)a.y};
                gl = (vp_vec2_t){(vp_real)b.x, (vp_real)b.y};
            } else {
                gl = (vp_vec2_t){(vp_real)a.x, (vp_real)a.y};
                s = (vp_vec2_t){(vp_real)b.x, (vp_real)b.y};
            }
            TRACE("op query (%.17g, %.17g) -> (%.17g, %.17g)\n", (double)s.x, (double)s.y, (double)gl.x, (double)gl.y);
            break;
        }
        case 7: { /* add with a used or extreme id */
            static const int32_t ids[4] = {INT32_MAX, INT32_MIN, -1, 0};
            uint8_t b = u8(&r);
            vp_obstacle_t ob;
            pt_t c = gen_point(&r, &g);
            vp_err_t e;
            memset(&ob, 0, sizeof ob);
            ob.id = (b & 4) && g_n > 0 ? (int32_t)g_shape[(b >> 3) % g_n].id : ids[b & 3];
            ob.shape = VP_SHAPE_CIRCLE;
            ob.circle.c = (vp_vec2_t){(vp_real)c.x, (vp_real)c.y};
            ob.circle.r = (vp_real)gen_radius(&r, &g, c);
            e = vp_planner_add_obstacle(&g_p, &ob);
            trace_ob("add extreme id", &ob, e);
            if (judge_add(&ob, e, s, gl, "add extreme id")) {
                shadow_add(&ob);
            }
            mutated = 1;
            break;
        }
        }
        world_update();
        check_shadow();
        if (g_w.voronoi && g_p.built) {
            /* G4, the other side: a built voronoi map whose merge certainly passes VP_COORD_MAX */
            static fz_circ_t in[VP_MAX_OBSTACLES];
            double worst;
            for (int i = 0; i < g_n; i++) {
                in[i].c = g_enc_c[i];
                in[i].r = g_enc_r[i];
            }
            if (merge_must_range(in, g_n, &worst)) {
                fz_finding(&g_w, "range-accepted", "voronoi mode: the map is built, but a merged circle certainly "
                           "reaches %.17g (inflated radius; VP_COORD_MAX %d, band %.3g)", worst, (int)VP_COORD_MAX,
                           range_band());
            }
        }
        if (!g_p.built) {
            vp_err_t e = vp_planner_plan(&g_p, s, gl, &opts, &g_path);
            if (e != VP_ERR_STATE) {
                fz_finding(&g_w, "plan-unbuilt", "plan on an unbuilt map: %s", vp_strerror(e));
            }
        } else if (mutated) {
            check_fresh(s, gl, &opts);
        } else {
            vp_err_t e = vp_planner_plan(&g_p, s, gl, &opts, &g_path);
            TRACE("  plan: %s %u pts len %.17g\n", vp_strerror(e), (unsigned)g_path.n, (double)g_path.length);
            check_result(e, &g_path, s, gl);
        }
    }
    return 0;
}
