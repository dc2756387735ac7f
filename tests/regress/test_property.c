/*
 * test_property.c — a random property test on small adversarial maps (polygons near start and goal,
 * near-collinear and cocircular centres, circles touching or crossing the workspace edge, duplicates,
 * start/goal in margins, workspaces far from the origin), in both diagram modes.
 *
 * Checked with independent geometry (oracle.h, nothing from lib/):
 *   - every path found keeps the promise of oracle_check_path (true shapes, shrunk workspace);
 *   - a start or goal clearly free (clearance >= robot radius + tol, inside the shrunk workspace) is not
 *     refused as a collision or outside;
 *   - power mode (complete in the circle model): a no_path is wrong when a conservative search proves a
 *     path — the straight segment, or a 4-connected grid whose cells are entirely free of the model's
 *     inflated circles (each polygon's smallest enclosing circle found by brute force over the circles
 *     through 2 or 3 of its vertices, enlarged by a hair).
 * VP_TEST_ITERS sets the number of maps (default 300: about a second); the seed is printed.
 */
#include <voroplan/voroplan.h>
#include "../unit/vp_test_build.h"
#include "vp_test_support.h"
#include "oracle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static vp_planner_t g_p;
static vp_path_t g_path;

#define MAX_OB 10
#define GRID_MAX 160

typedef struct {
    double x, y, r;
} ccirc_t;

static unsigned char g_cell[GRID_MAX * GRID_MAX];
static int g_queue[GRID_MAX * GRID_MAX];

/* smallest of the candidate circles through 2 or 3 of the vertices that hold them all: the smallest
 * enclosing circle (it is always one of those), by brute force */
static bool holds_all(const vp_obstacle_t *ob, double x, double y, double r)
{
    int i;
    for (i = 0; i < ob->n_verts; ++i) {
        if (hypot((double)ob->verts[i].x - x, (double)ob->verts[i].y - y) > r * (1.0 + 1e-12) + 1e-12) {
            return false;
        }
    }
    return true;
}

/* The circle of the circle model: the shape itself, or the smallest circle enclosing the polygon,
 * enlarged by a hair (1e-9 relative: rounding of the brute force) so that it holds the model's. */
static ccirc_t cover(const vp_obstacle_t *ob)
{
    ccirc_t c, best;
    int i, j, k, n = ob->n_verts;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        c.x = (double)ob->circle.c.x;
        c.y = (double)ob->circle.c.y;
        c.r = (double)ob->circle.r;
        return c;
    }
    best.x = best.y = 0.0;
    best.r = INFINITY;
    for (i = 0; i < n; ++i) {
        double ax = (double)ob->verts[i].x, ay = (double)ob->verts[i].y;
        for (j = i + 1; j < n; ++j) {
            double bx = (double)ob->verts[j].x, by = (double)ob->verts[j].y;
            c.x = 0.5 * (ax + bx);
            c.y = 0.5 * (ay + by);
            c.r = 0.5 * hypot(bx - ax, by - ay);
            if (c.r < best.r && holds_all(ob, c.x, c.y, c.r)) {
                best = c;
            }
            for (k = j + 1; k < n; ++k) {
                double cx = (double)ob->verts[k].x, cy = (double)ob->verts[k].y;
                double ux = bx - ax, uy = by - ay, vx = cx - ax, vy = cy - ay, d = 2.0 * (ux * vy - uy * vx);
                double lu = ux * ux + uy * uy, lv = vx * vx + vy * vy;
                if (d == 0.0) {
                    continue;
                }
                c.x = ax + (vy * lu - uy * lv) / d;
                c.y = ay + (ux * lv - vx * lu) / d;
                c.r = hypot(c.x - ax, c.y - ay);
                if (c.r < best.r && holds_all(ob, c.x, c.y, c.r)) {
                    best = c;
                }
            }
        }
    }
    best.r = best.r * (1.0 + 1e-9) + 1e-9;
    return best;
}

/* Is x at least `margin` outside every covering circle inflated by robot radius + safety? */
static bool clear_of_covers(const ccirc_t *cv, int n, double infl, double x, double y, double margin)
{
    int k;
    for (k = 0; k < n; ++k) {
        if (hypot(x - cv[k].x, y - cv[k].y) < cv[k].r + infl + margin) {
            return false;
        }
    }
    return true;
}

/* A conservative proof that s and g are connected in the circle model: the straight segment, or a
 * grid path through cells that lie entirely in the free space of the covering circles. */
static bool provably_connected(const vp_planner_t *p, const ccirc_t *cv, int n, vp_vec2_t s, vp_vec2_t g)
{
    double r = (double)p->cfg.robot_radius, infl = r + (double)p->cfg.safety, m = oracle_tol(p) + 1e-6;
    double lox = (double)p->cfg.ws_min.x + r, loy = (double)p->cfg.ws_min.y + r;
    double hix = (double)p->cfg.ws_max.x - r, hiy = (double)p->cfg.ws_max.y - r;
    double h = fmax(hix - lox, hiy - loy) / GRID_MAX, hd = h * 0.7072;
    int nx = (int)((hix - lox) / h), ny = (int)((hiy - loy) / h), i, j, head = 0, tail = 0, si, sj, gi, gj, k;
    bool straight = true;
    for (k = 0; k < n; ++k) {
        straight = straight && or_point_seg((or_pt_t){cv[k].x, cv[k].y}, or_pt(s), or_pt(g)) >= cv[k].r + infl + m;
    }
    if (straight) {
        return true;
    }
    if (nx < 1 || ny < 1 || nx > GRID_MAX || ny > GRID_MAX) {
        return false;
    }
    for (j = 0; j < ny; ++j) {
        for (i = 0; i < nx; ++i) {
            double x = lox + (i + 0.5) * h, y = loy + (j + 0.5) * h;
            g_cell[j * nx + i] = clear_of_covers(cv, n, infl, x, y, hd + m) ? 1 : 0;
        }
    }
    si = (int)(((double)s.x - lox) / h);
    sj = (int)(((double)s.y - loy) / h);
    gi = (int)(((double)g.x - lox) / h);
    gj = (int)(((double)g.y - loy) / h);
    if (si < 0 || sj < 0 || gi < 0 || gj < 0 || si >= nx || gi >= nx || sj >= ny || gj >= ny ||
        !g_cell[sj * nx + si] || !g_cell[gj * nx + gi]) {
        return false;
    }
    g_cell[sj * nx + si] = 2;
    g_queue[tail++] = sj * nx + si;
    while (head < tail) {
        int c = g_queue[head++], ci = c % nx, cj = c / nx, d;
        static const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
        if (ci == gi && cj == gj) {
            return true;
        }
        for (d = 0; d < 4; ++d) {
            int ni = ci + di[d], nj = cj + dj[d];
            if (ni < 0 || nj < 0 || ni >= nx || nj >= ny || g_cell[nj * nx + ni] != 1) {
                continue;
            }
            g_cell[nj * nx + ni] = 2;
            g_queue[tail++] = nj * nx + ni;
        }
    }
    return false;
}

static vp_obstacle_t random_polygon(int32_t id, double cx, double cy, double size)
{
    vp_obstacle_t ob;
    int n = (int)vp_test_randint(3, 5), i;
    double a0 = vp_test_uniform(0, 6.2831853);
    memset(&ob, 0, sizeof(ob));
    ob.id = id;
    ob.shape = VP_SHAPE_POLYGON;
    ob.n_verts = (uint8_t)n;
    for (i = 0; i < n; ++i) {
        /* angles in increasing order with a bounded jitter: convex; thin ones now and then */
        double a = a0 + 6.2831853 * (i + vp_test_uniform(-0.3, 0.3)) / n;
        double rr = size * (vp_test_rand() % 4 == 0 ? vp_test_uniform(0.05, 1.0) : vp_test_uniform(0.6, 1.0));
        ob.verts[i] = v2(cx + rr * cos(a), cy + rr * sin(a));
    }
    return ob;
}

/* a point of the shrunk workspace; near obstacle k (in its margin) when near >= 0 */
static vp_vec2_t pick_point(double x0, double y0, double w, double h, double r, double infl, int near)
{
    int tries;
    vp_vec2_t q = v2(vp_test_uniform(x0 + r, x0 + w - r), vp_test_uniform(y0 + r, y0 + h - r));
    if (near < 0 || near >= (int)g_p.n_obst) {
        return q;
    }
    for (tries = 0; tries < 200; ++tries) {
        double d;
        ccirc_t c = cover(&g_p.obst[near]);
        double a = vp_test_uniform(0, 6.2831853), rr = vp_test_uniform(0, c.r + infl + 0.2);
        q = v2(c.x + rr * cos(a), c.y + rr * sin(a));
        d = or_point_shape(&g_p.obst[near], or_pt(q));
        if (d >= r && d <= infl + 0.3 && (double)q.x > x0 + r && (double)q.x < x0 + w - r && (double)q.y > y0 + r &&
            (double)q.y < y0 + h - r) {
            return q;
        }
    }
    return q;
}

/* the map and query as a voroplan-scenario/1 file on stderr: the reproducer of a failure */
static void dump(vp_vec2_t s, vp_vec2_t g)
{
    unsigned k;
    int i;
    fprintf(stderr, "{\"format\": \"voroplan-scenario/1\", \"name\": \"property\", \"workspace\": {\"min\": [%.17g, %.17g], "
                    "\"max\": [%.17g, %.17g]}, \"robot\": {\"radius\": %.17g, \"safety\": %.17g}, \"start\": [%.17g, %.17g], "
                    "\"goal\": [%.17g, %.17g], \"obstacles\": [",
            (double)g_p.cfg.ws_min.x, (double)g_p.cfg.ws_min.y, (double)g_p.cfg.ws_max.x, (double)g_p.cfg.ws_max.y,
            (double)g_p.cfg.robot_radius, (double)g_p.cfg.safety, (double)s.x, (double)s.y, (double)g.x, (double)g.y);
    for (k = 0; k < g_p.n_obst; ++k) {
        const vp_obstacle_t *ob = &g_p.obst[k];
        fprintf(stderr, "%s{\"id\": %d, ", k ? ", " : "", (int)ob->id);
        if (ob->shape == VP_SHAPE_CIRCLE) {
            fprintf(stderr, "\"circle\": {\"center\": [%.17g, %.17g], \"radius\": %.17g}}", (double)ob->circle.c.x,
                    (double)ob->circle.c.y, (double)ob->circle.r);
        } else {
            fprintf(stderr, "\"polygon\": [");
            for (i = 0; i < ob->n_verts; ++i) {
                fprintf(stderr, "%s[%.17g, %.17g]", i ? ", " : "", (double)ob->verts[i].x, (double)ob->verts[i].y);
            }
            fprintf(stderr, "]}");
        }
    }
    fprintf(stderr, "]}\n");
}

/* the checked promise for one query; counts into *found / *judged */
static void query(vp_vec2_t s, vp_vec2_t g, const ccirc_t *cv, int n, int *found, int *judged, int *asked)
{
    vp_plan_opts_t opts;
    vp_err_t err;
    char msg[320];
    double r = (double)g_p.cfg.robot_radius, tol = oracle_tol(&g_p);
    unsigned k;
    int e;
    for (e = 0; e < 2; ++e) {
        vp_vec2_t q = e ? g : s;
        double dmin = INFINITY;
        vp_err_t chk = vp_planner_check_position(&g_p, q, NULL);
        bool inside = (double)q.x >= (double)g_p.cfg.ws_min.x + r + tol && (double)q.x <= (double)g_p.cfg.ws_max.x - r - tol &&
                      (double)q.y >= (double)g_p.cfg.ws_min.y + r + tol && (double)q.y <= (double)g_p.cfg.ws_max.y - r - tol;
        for (k = 0; k < g_p.n_obst; ++k) {
            dmin = fmin(dmin, or_point_shape(&g_p.obst[k], or_pt(q)));
        }
        if (inside && dmin >= r + tol && chk != VP_OK) {
            print_error("free point (%.9g,%.9g) (clearance %.9g) refused: %s\n", (double)q.x, (double)q.y, dmin,
                        vp_strerror(chk));
            fail();
        }
        if (chk != VP_OK) {
            return;
        }
    }
    (*asked)++;
    vp_plan_opts_default(&opts);
    opts.shortcut = vp_test_rand() % 4 != 0;
    err = vp_planner_plan(&g_p, s, g, &opts, &g_path);
    if (err == VP_OK) {
        (*found)++;
        if (oracle_check_path(&g_p, &g_path, s, g, msg, sizeof(msg)) != 0) {
            print_error("%s mode, start (%.9g,%.9g) goal (%.9g,%.9g): %s\n",
                        g_p.cfg.diagram == VP_DIAGRAM_POWER ? "power" : "voronoi", (double)s.x, (double)s.y,
                        (double)g.x, (double)g.y, msg);
            dump(s, g);
            fail();
        }
        return;
    }
    if (err != VP_ERR_NO_PATH) {
        print_error("plan: %s\n", vp_strerror(err));
        fail();
    }
    if (g_p.cfg.diagram == VP_DIAGRAM_POWER) {
        (*judged)++;
        if (provably_connected(&g_p, cv, n, s, g)) {
            print_error("power mode: no_path, but start (%.9g,%.9g) and goal (%.9g,%.9g) are connected\n",
                        (double)s.x, (double)s.y, (double)g.x, (double)g.y);
            dump(s, g);
            fail();
        }
    }
}

static void property_adversarial_maps(void **state)
{
    int it, iters = vp_test_iters(300), found = 0, judged = 0, asked = 0;
    (void)state;
    for (it = 0; it < iters; ++it) {
        vp_planner_cfg_t cfg;
        ccirc_t cv[MAX_OB];
        double far = vp_test_rand() % 8 == 0 ? vp_test_uniform(-29000, 29000) : 0.0;
        double x0 = far, y0 = vp_test_rand() % 8 == 0 ? vp_test_uniform(-29000, 29000) : 0.0;
        double w = vp_test_uniform(3, 15), h = vp_test_uniform(3, 15);
        double r = vp_test_uniform(0.05, 0.5), infl;
        int n = (int)vp_test_randint(1, MAX_OB), i, q, kind = (int)vp_test_randint(0, 4);
        vp_planner_cfg_default(&cfg);
        cfg.ws_min = v2(x0, y0);
        cfg.ws_max = v2(x0 + w, y0 + h);
        cfg.robot_radius = (vp_real)r;
        cfg.safety = (vp_real)(vp_test_rand() % 3 == 0 ? 0.0 : vp_test_uniform(0, 0.3));
        cfg.diagram = it % 3 == 2 ? VP_DIAGRAM_VORONOI : VP_DIAGRAM_POWER;
        assert_int_equal(vp_planner_init(&g_p, &cfg), VP_OK);
        infl = r + (double)cfg.safety;
        for (i = 0; i < n; ++i) {
            vp_obstacle_t ob;
            double cx = x0 + vp_test_uniform(0, w), cy = y0 + vp_test_uniform(0, h), rr = vp_test_uniform(0.05, 1.2);
            int k = kind == 4 ? (int)vp_test_randint(0, 3) : kind;
            switch (k) {
            case 0: /* polygons */
                ob = random_polygon(i + 1, cx, cy, rr * 1.5);
                break;
            case 1: /* centres almost on one line (x or y), offsets below and near the grid step */
                if (it % 2) {
                    ob = circle_ob(i + 1, x0 + w * 0.6 + vp_test_uniform(-1e-5, 1e-5) * i, y0 + h * (i + 0.5) / n, rr * 0.5);
                } else {
                    ob = circle_ob(i + 1, x0 + w * (i + 0.5) / n, y0 + h * 0.4 + vp_test_uniform(-1e-5, 1e-5) * i, rr * 0.5);
                }
                break;
            case 2: { /* cocircular centres */
                double a = 6.2831853 * i / n + vp_test_uniform(-1e-6, 1e-6);
                ob = circle_ob(i + 1, x0 + w / 2 + 0.35 * w * cos(a), y0 + h / 2 + 0.35 * h * sin(a), rr * 0.4);
                break;
            }
            default: /* circles touching or crossing the workspace edge, duplicates */
                if (g_p.n_obst > 0 && vp_test_rand() % 4 == 0) {
                    ob = g_p.obst[vp_test_randint(0, (int64_t)g_p.n_obst - 1)];
                    ob.id = i + 1;
                } else if (vp_test_rand() % 2) {
                    ob = circle_ob(i + 1, x0 + (vp_test_rand() % 2 ? -rr : w + rr) + vp_test_uniform(-0.3, 0.3), cy, rr);
                } else {
                    ob = circle_ob(i + 1, cx, y0 + (vp_test_rand() % 2 ? -rr : h + rr) + vp_test_uniform(-0.3, 0.3), rr);
                }
                break;
            }
            if (vp_planner_add_obstacle(&g_p, &ob) != VP_OK) {
                continue; /* a degenerate polygon */
            }
        }
        if (vp_planner_build(&g_p) != VP_OK) {
            continue; /* capacity: not this test's subject */
        }
        for (i = 0; i < (int)g_p.n_obst; ++i) {
            cv[i] = cover(&g_p.obst[i]);
        }
        for (q = 0; q < 3; ++q) {
            int ns = g_p.n_obst > 0 && vp_test_rand() % 2 ? (int)vp_test_randint(0, (int64_t)g_p.n_obst - 1) : -1;
            int ng = g_p.n_obst > 0 && vp_test_rand() % 2 ? (int)vp_test_randint(0, (int64_t)g_p.n_obst - 1) : -1;
            vp_vec2_t s = pick_point(x0, y0, w, h, r, infl, ns), g = pick_point(x0, y0, w, h, r, infl, ng);
            query(s, g, cv, (int)g_p.n_obst, &found, &judged, &asked);
        }
    }
    printf("# property: %d maps, %d queries, %d paths (all clear of the true shapes), %d power-mode no_paths "
           "none of them provably wrong\n", iters, asked, found, judged);
    assert_true(asked > 0 && found > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(property_adversarial_maps),
    };
    (void)vp_test_seed();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
