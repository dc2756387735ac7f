/* vp_tangent_oracle.c: see vp_tangent_oracle.h. Test code: clarity over speed, heap allowed. */
#include "vp_tangent_oracle.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ORC_PI 3.14159265358979323846

typedef struct {
    double x, y;
    int disc;     /* the circle the node lies on, -1 for none (start, goal) */
    double ang;   /* its angle on that circle */
} onode_t;

typedef struct {
    int to;
    double w;
} oedge_t;

typedef struct {
    onode_t *node;
    int n_node, cap_node;
    int *ea, *eb;
    double *ew;
    int n_edge, cap_edge;
    int fail;
} ograph_t;

static int add_node(ograph_t *g, double x, double y, int disc, double ang)
{
    if (g->n_node == g->cap_node) {
        int c = g->cap_node ? 2 * g->cap_node : 256;
        onode_t *nn = realloc(g->node, (size_t)c * sizeof *nn);
        if (nn == NULL) {
            g->fail = 1;
            return -1;
        }
        g->node = nn;
        g->cap_node = c;
    }
    g->node[g->n_node].x = x;
    g->node[g->n_node].y = y;
    g->node[g->n_node].disc = disc;
    g->node[g->n_node].ang = ang;
    return g->n_node++;
}

static void add_edge(ograph_t *g, int a, int b, double w)
{
    if (a < 0 || b < 0) {
        return;
    }
    if (g->n_edge == g->cap_edge) {
        int c = g->cap_edge ? 2 * g->cap_edge : 1024;
        int *na = realloc(g->ea, (size_t)c * sizeof *na);
        int *nb = na ? realloc(g->eb, (size_t)c * sizeof *nb) : NULL;
        double *nw = nb ? realloc(g->ew, (size_t)c * sizeof *nw) : NULL;
        if (na) g->ea = na;
        if (nb) g->eb = nb;
        if (nw == NULL) {
            g->fail = 1;
            return;
        }
        g->ew = nw;
        g->cap_edge = c;
    }
    g->ea[g->n_edge] = a;
    g->eb[g->n_edge] = b;
    g->ew[g->n_edge] = w;
    g->n_edge++;
}

/* ---- the model's rules ---------------------------------------------------------------------- */

/* squared distance from p to the segment [a, b] */
static double seg_dist2(double ax, double ay, double bx, double by, double px, double py)
{
    double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy, t = 0.0, ex, ey;
    if (l2 > 0.0) {
        t = ((px - ax) * dx + (py - ay) * dy) / l2;
        if (t < 0.0) t = 0.0;
        if (t > 1.0) t = 1.0;
    }
    ex = ax + t * dx - px;
    ey = ay + t * dy - py;
    return ex * ex + ey * ey;
}

static double sq(double v)
{
    return v * v;
}

static int in_box(const orc_box_t *b, double x, double y, double tol)
{
    return x >= b->lox - tol && x <= b->hix + tol && y >= b->loy - tol && y <= b->hiy + tol;
}

/* The disc rule for one segment a -> b (see the header). */
static int seg_ok_disc(const orc_disc_t *c, double ax, double ay, double bx, double by, double tol, int a_may,
                       int b_may)
{
    double r = c->r - tol;
    int a_in = a_may && r > 0.0 && sq(ax - c->x) + sq(ay - c->y) < r * r; /* only start and goal may be inside */
    int b_in = b_may && r > 0.0 && sq(bx - c->x) + sq(by - c->y) < r * r;
    if (a_in && b_in) return 0;
    /* straight away from the centre (a ray along the cone's edge is perpendicular: within tol) */
    if (a_in) return (bx - ax) * (ax - c->x) + (by - ay) * (ay - c->y) >= -tol * hypot(bx - ax, by - ay);
    if (b_in) return (ax - bx) * (bx - c->x) + (ay - by) * (by - c->y) >= -tol * hypot(bx - ax, by - ay);
    if (r <= 0.0) return 1;
    if (fmin(ax, bx) > c->x + r || fmax(ax, bx) < c->x - r || fmin(ay, by) > c->y + r || fmax(ay, by) < c->y - r) return 1;
    return seg_dist2(ax, ay, bx, by, c->x, c->y) >= r * r;
}

static int seg_ok(const orc_disc_t *d, int n, const orc_box_t *box, double ax, double ay, double bx, double by,
                  int a_may, int b_may)
{
    int i;
    if (!in_box(box, ax, ay, box->tol) || !in_box(box, bx, by, box->tol)) return 0;
    for (i = 0; i < n; ++i) {
        if (!seg_ok_disc(&d[i], ax, ay, bx, by, box->tol, a_may, b_may)) return 0;
    }
    return 1;
}

static int point_free(const orc_disc_t *d, int n, const orc_box_t *box, double x, double y, int skip)
{
    int i;
    if (!in_box(box, x, y, box->tol)) return 0;
    for (i = 0; i < n; ++i) {
        double r = d[i].r - box->tol;
        if (i != skip && r > 0.0 && sq(x - d[i].x) + sq(y - d[i].y) < r * r) return 0;
    }
    return 1;
}

/* ---- nodes ---------------------------------------------------------------------------------- */

static int add_circle_node(ograph_t *g, const orc_disc_t *d, int i, double x, double y)
{
    return add_node(g, x, y, i, atan2(y - d[i].y, x - d[i].x));
}

/* Tangents from point node p to every circle it lies outside of; tangent points become nodes. */
static void point_tangents(ograph_t *g, const orc_disc_t *d, int n, const orc_box_t *box, int p, int p_may)
{
    int i, s;
    for (i = 0; i < n; ++i) {
        double px = g->node[p].x, py = g->node[p].y;
        double dx = px - d[i].x, dy = py - d[i].y, dist = hypot(dx, dy), base, a;
        if (i == g->node[p].disc || dist <= d[i].r) continue;
        base = atan2(dy, dx);
        a = acos(d[i].r / dist);
        for (s = -1; s <= 1; s += 2) {
            double tx = d[i].x + d[i].r * cos(base + s * a), ty = d[i].y + d[i].r * sin(base + s * a);
            if (seg_ok(d, n, box, px, py, tx, ty, p_may, 0)) {
                int t = add_circle_node(g, d, i, tx, ty);
                add_edge(g, p, t, hypot(tx - px, ty - py));
            }
        }
    }
}

/* The ray from q in unit direction (rx, ry): allowed by every disc q is inside of (never closer to its
 * centre), and where it leaves the last of them (*t along the ray, *j that disc). 0 when not allowed. */
static int ray_exit(const orc_disc_t *d, int n, const orc_box_t *box, double qx, double qy, double rx, double ry,
                    double *t, int *j)
{
    int i;
    *t = -1.0;
    *j = -1;
    for (i = 0; i < n; ++i) {
        double vx = qx - d[i].x, vy = qy - d[i].y, vl = hypot(vx, vy);
        if (vl < d[i].r - box->tol) {
            double b = rx * vx + ry * vy, c = vl * vl - d[i].r * d[i].r, ti;
            if (b < -1e-12 * vl) return 0; /* this direction moves closer to disc i */
            ti = -b + sqrt(b * b - c);
            if (ti > *t) {
                *t = ti;
                *j = i;
            }
        }
    }
    return *j >= 0;
}

/* Where the first segment from q (inside discs) may end and the path bend: on the last of q's discs
 * that the segment leaves, for the directions the segment cannot turn past — the edges of the allowed
 * cone (perpendicular to q - centre of a disc q is in), and the tangents from q to another disc whose
 * tangent point lies inside q's discs (the segment grazes that disc, and cannot end there: it goes on
 * to where it leaves them). Nodes (exit points), with an edge from q. */
static void exit_points(ograph_t *g, const orc_disc_t *d, int n, const orc_box_t *box, int q, int *out, int *n_out)
{
    double qx = g->node[q].x, qy = g->node[q].y;
    int k, s, e;
    *n_out = 0;
    for (k = 0; k < n; ++k) {
        double ux = qx - d[k].x, uy = qy - d[k].y, ul = hypot(ux, uy);
        int inside = ul < d[k].r - box->tol;
        if (inside && ul == 0.0) continue;
        if (!inside && !(ul > d[k].r)) continue;
        for (s = -1; s <= 1; s += 2) {
            double rx, ry, tbest, tmin = 0.0;
            int jbest, dup = 0;
            if (inside) {
                rx = -s * uy / ul; /* an edge of the cone of disc k */
                ry = s * ux / ul;
            } else {
                /* the tangent from q to disc k: it counts only when its point is inside q's discs */
                double a = atan2(-uy, -ux) + s * asin(d[k].r / ul), tl = sqrt(ul * ul - d[k].r * d[k].r);
                rx = cos(a);
                ry = sin(a);
                tmin = tl;
            }
            if (!ray_exit(d, n, box, qx, qy, rx, ry, &tbest, &jbest) || !(tbest > tmin)) continue;
            {
                double ex = qx + tbest * rx, ey = qy + tbest * ry;
                for (e = 0; e < *n_out; ++e) {
                    if (hypot(g->node[out[e]].x - ex, g->node[out[e]].y - ey) < 1e-9) dup = 1;
                }
                if (dup || !point_free(d, n, box, ex, ey, jbest) || !seg_ok(d, n, box, qx, qy, ex, ey, 1, 0)) continue;
                out[*n_out] = add_circle_node(g, d, jbest, ex, ey);
                add_edge(g, q, out[*n_out], tbest);
                (*n_out)++;
            }
        }
    }
}

/* Start and goal inside one disc k: no segment both starts and ends inside it, so the path leaves k
 * and comes back; the shortest such turn is one bend at a point x of k's circle, start -> x -> goal,
 * the least |start - x| + |x - goal| over the points of the circle from which both segments are
 * allowed. Here: 20,000 angles around every such circle, then a pattern search from the best allowed
 * one (the step halved while neither neighbour is better). The best point becomes a node (on disc k),
 * with edges from the start and to the goal. */
static double bounce_at(const orc_disc_t *d, int n, const orc_box_t *box, int k, double a, double sx, double sy,
                        double gx, double gy, double *x, double *y)
{
    *x = d[k].x + d[k].r * cos(a);
    *y = d[k].y + d[k].r * sin(a);
    if (!point_free(d, n, box, *x, *y, k) || !seg_ok(d, n, box, sx, sy, *x, *y, 1, 0) ||
        !seg_ok(d, n, box, *x, *y, gx, gy, 0, 1)) {
        return INFINITY;
    }
    return hypot(*x - sx, *y - sy) + hypot(gx - *x, gy - *y);
}

static void bounce_node(ograph_t *g, const orc_disc_t *d, int n, const orc_box_t *box, int s, int t)
{
    double sx = g->node[s].x, sy = g->node[s].y, gx = g->node[t].x, gy = g->node[t].y, best = INFINITY, bx = 0.0,
           by = 0.0, x, y;
    int k, m, bk = -1;
    for (k = 0; k < n; ++k) {
        double a = 0.0, f = INFINITY, h = 2.0 * ORC_PI / 20000.0;
        if (!(hypot(sx - d[k].x, sy - d[k].y) < d[k].r - box->tol) || !(hypot(gx - d[k].x, gy - d[k].y) < d[k].r - box->tol)) {
            continue;
        }
        for (m = 0; m < 20000; ++m) {
            double fa = bounce_at(d, n, box, k, 2.0 * ORC_PI * m / 20000.0, sx, sy, gx, gy, &x, &y);
            if (fa < f) {
                f = fa;
                a = 2.0 * ORC_PI * m / 20000.0;
            }
        }
        for (m = 0; m < 100 && f < INFINITY; ++m) {
            double fl = bounce_at(d, n, box, k, a - h, sx, sy, gx, gy, &x, &y);
            double fr = bounce_at(d, n, box, k, a + h, sx, sy, gx, gy, &x, &y);
            if (fl < f && !(fr < fl)) {
                f = fl;
                a -= h;
            } else if (fr < f) {
                f = fr;
                a += h;
            } else {
                h *= 0.5;
            }
        }
        if (f < best) {
            best = bounce_at(d, n, box, k, a, sx, sy, gx, gy, &bx, &by);
            bk = k;
        }
    }
    if (bk >= 0) {
        int b = add_circle_node(g, d, bk, bx, by);
        add_edge(g, s, b, hypot(bx - sx, by - sy));
        add_edge(g, b, t, hypot(gx - bx, gy - by));
    }
}


/* ---- Dijkstra -------------------------------------------------------------------------------- */

static double dijkstra(const ograph_t *g, int s, int t)
{
    int n = g->n_node, i, *first, *next, *heap, hn = 0, *pos;
    double *dist, res = -1.0;
    char *done;
    first = malloc((size_t)n * sizeof *first);
    next = malloc((size_t)(2 * g->n_edge + 1) * sizeof *next);
    dist = malloc((size_t)n * sizeof *dist);
    done = calloc((size_t)n, 1);
    heap = malloc((size_t)n * sizeof *heap);
    pos = malloc((size_t)n * sizeof *pos);
    if (!first || !next || !dist || !done || !heap || !pos) goto out;
    for (i = 0; i < n; ++i) {
        first[i] = -1;
        dist[i] = INFINITY;
        pos[i] = -1;
    }
    /* adjacency: half-edge h = 2e (a->b) or 2e+1 (b->a) */
    for (i = 0; i < g->n_edge; ++i) {
        next[2 * i] = first[g->ea[i]];
        first[g->ea[i]] = 2 * i;
        next[2 * i + 1] = first[g->eb[i]];
        first[g->eb[i]] = 2 * i + 1;
    }
    dist[s] = 0.0;
    heap[hn] = s;
    pos[s] = hn++;
    while (hn > 0) {
        int u = heap[0], h;
        /* pop */
        heap[0] = heap[--hn];
        pos[heap[0]] = 0;
        pos[u] = -1;
        {
            int k = 0;
            for (;;) {
                int l = 2 * k + 1, r = l + 1, m = k, tmp;
                if (l < hn && dist[heap[l]] < dist[heap[m]]) m = l;
                if (r < hn && dist[heap[r]] < dist[heap[m]]) m = r;
                if (m == k) break;
                tmp = heap[k]; heap[k] = heap[m]; heap[m] = tmp;
                pos[heap[k]] = k; pos[heap[m]] = m;
                k = m;
            }
        }
        done[u] = 1;
        if (u == t) {
            res = dist[u];
            break;
        }
        for (h = first[u]; h >= 0; h = next[h]) {
            int e = h / 2, v = (h & 1) ? g->ea[e] : g->eb[e];
            double nd = dist[u] + g->ew[e];
            if (done[v] || nd >= dist[v]) continue;
            dist[v] = nd;
            if (pos[v] < 0) {
                heap[hn] = v;
                pos[v] = hn++;
            }
            {
                int k = pos[v];
                while (k > 0) {
                    int par = (k - 1) / 2, tmp;
                    if (dist[heap[par]] <= dist[heap[k]]) break;
                    tmp = heap[k]; heap[k] = heap[par]; heap[par] = tmp;
                    pos[heap[k]] = k; pos[heap[par]] = par;
                    k = par;
                }
            }
        }
    }
out:
    free(first); free(next); free(dist); free(done); free(heap); free(pos);
    return res;
}

/* ---- the graph -------------------------------------------------------------------------------- */

typedef struct {
    int id;
    double ang;
    int real; /* a graph node (1), a breakpoint of a crossing (0), a point where a disc or wall touches (2) */
} obrk_t;

static int cmp_brk(const void *a, const void *b)
{
    double x = ((const obrk_t *)a)->ang, y = ((const obrk_t *)b)->ang;
    return x < y ? -1 : (x > y ? 1 : 0);
}

static void add_brk(obrk_t **v, int *nv, int *cv, int id, double ang, int real, int *fail)
{
    if (*nv == *cv) {
        int c = *cv ? 2 * *cv : 32;
        obrk_t *nn = realloc(*v, (size_t)c * sizeof *nn);
        if (nn == NULL) {
            *fail = 1;
            return;
        }
        *v = nn;
        *cv = c;
    }
    while (ang < -ORC_PI) ang += 2.0 * ORC_PI;
    while (ang >= ORC_PI) ang -= 2.0 * ORC_PI;
    (*v)[*nv].id = id;
    (*v)[*nv].ang = ang;
    (*v)[*nv].real = real;
    (*nv)++;
}

/* Arcs along circle i: breakpoints are the circle's nodes and its crossings with other circles and
 * the walls; a piece between consecutive breakpoints is free or not as a whole (its midpoint decides). */
static void circle_arcs(ograph_t *g, const orc_disc_t *d, int n, const orc_box_t *box, int i)
{
    obrk_t *v = NULL;
    int nv = 0, cv = 0, k, j, fail = 0, first_real = -1;
    double r = d[i].r;
    for (k = 0; k < g->n_node; ++k) {
        if (g->node[k].disc == i) add_brk(&v, &nv, &cv, k, g->node[k].ang, 1, &fail);
    }
    if (nv == 0) {
        free(v);
        return;
    }
    for (j = 0; j < n; ++j) {
        double dx = d[j].x - d[i].x, dy = d[j].y - d[i].y, dist = hypot(dx, dy), c;
        if (j != i && fabs(dist - (r + d[j].r)) <= box->tol) {
            /* touching from outside: no polyline passes there along the arc */
            add_brk(&v, &nv, &cv, -1, atan2(dy, dx), 2, &fail);
            continue;
        }
        if (j == i || dist == 0.0 || dist >= r + d[j].r || dist <= fabs(r - d[j].r)) continue;
        c = (r * r + dist * dist - d[j].r * d[j].r) / (2.0 * r * dist);
        add_brk(&v, &nv, &cv, -1, atan2(dy, dx) + acos(c), 0, &fail);
        add_brk(&v, &nv, &cv, -1, atan2(dy, dx) - acos(c), 0, &fail);
    }
    {
        /* walls: x = lox, x = hix, y = loy, y = hiy */
        double off[4] = {box->lox - d[i].x, box->hix - d[i].x, box->loy - d[i].y, box->hiy - d[i].y};
        double touch[4] = {ORC_PI, 0.0, -ORC_PI / 2.0, ORC_PI / 2.0};
        for (k = 0; k < 4; ++k) {
            if (fabs(fabs(off[k]) - r) <= box->tol && ((k % 2 == 0) == (off[k] < 0.0))) {
                add_brk(&v, &nv, &cv, -1, touch[k], 2, &fail); /* touching the wall from inside */
            } else if (fabs(off[k]) < r) {
                double a = acos(off[k] / r);
                if (k < 2) {
                    add_brk(&v, &nv, &cv, -1, a, 0, &fail);
                    add_brk(&v, &nv, &cv, -1, -a, 0, &fail);
                } else {
                    add_brk(&v, &nv, &cv, -1, ORC_PI / 2.0 - a, 0, &fail);
                    add_brk(&v, &nv, &cv, -1, ORC_PI / 2.0 + a, 0, &fail);
                }
            }
        }
    }
    if (fail) {
        g->fail = 1;
        free(v);
        return;
    }
    qsort(v, (size_t)nv, sizeof *v, cmp_brk);
    /* walk once around: join consecutive real nodes over free pieces; a blocked piece cuts the chain */
    for (k = 0; k < nv; ++k) {
        if (v[k].real == 1) {
            first_real = k;
            break;
        }
    }
    {
        int cur = first_real, steps;
        double acc = 0.0;
        int prev_id = v[cur].id, alive = 1;
        for (steps = 1; steps <= nv; ++steps) {
            int nx = (cur + 1) % nv;
            double a0 = v[cur].ang, a1 = v[nx].ang, da = a1 - a0, mid, mx, my;
            if (nx <= cur) da += 2.0 * ORC_PI;
            mid = a0 + 0.5 * da;
            mx = d[i].x + r * cos(mid);
            my = d[i].y + r * sin(mid);
            if (da > 0.0 && !point_free(d, n, box, mx, my, i)) {
                alive = 0;
            }
            acc += da * r;
            if (v[nx].real == 2) {
                alive = 0;
            }
            if (v[nx].real == 1) {
                if (alive && v[nx].id != prev_id) add_edge(g, prev_id, v[nx].id, acc);
                prev_id = v[nx].id;
                acc = 0.0;
                alive = 1;
            }
            cur = nx;
        }
    }
    free(v);
}

int orc_shortest(const orc_disc_t *d, int n, const orc_box_t *box0, double sx, double sy, double gx,
                 double gy, double *len)
{
    ograph_t g;
    orc_box_t box = *box0;
    int s, t, i, j, *ex, n_ex = 0, *fx, n_fx = 0, k, l;
    double res;
    memset(&g, 0, sizeof g);
    ex = malloc((size_t)(2 * n + 1) * sizeof *ex);
    fx = malloc((size_t)(2 * n + 1) * sizeof *fx);
    if (ex == NULL || fx == NULL) {
        free(ex);
        free(fx);
        return -1;
    }
    if (box.tol <= 0.0) {
        double m = fmax(fmax(fabs(box.lox), fabs(box.hix)), fmax(fabs(box.loy), fabs(box.hiy)));
        box.tol = 1e-11 * (m + 1.0);
    }
    s = add_node(&g, sx, sy, -1, 0.0);
    t = add_node(&g, gx, gy, -1, 0.0);
    if (sx == gx && sy == gy) {
        *len = 0.0;
        free(g.node);
        free(ex);
        free(fx);
        return 0;
    }
    if (seg_ok(d, n, &box, sx, sy, gx, gy, 1, 1)) add_edge(&g, s, t, hypot(gx - sx, gy - sy));
    exit_points(&g, d, n, &box, s, ex, &n_ex);
    exit_points(&g, d, n, &box, t, fx, &n_fx);
    bounce_node(&g, d, n, &box, s, t);
    point_tangents(&g, d, n, &box, s, 1);
    point_tangents(&g, d, n, &box, t, 1);
    for (k = 0; k < n_ex; ++k) {
        point_tangents(&g, d, n, &box, ex[k], 0);
        if (seg_ok(d, n, &box, g.node[ex[k]].x, g.node[ex[k]].y, gx, gy, 0, 1)) {
            add_edge(&g, ex[k], t, hypot(gx - g.node[ex[k]].x, gy - g.node[ex[k]].y));
        }
        for (l = 0; l < n_fx; ++l) {
            double ax = g.node[ex[k]].x, ay = g.node[ex[k]].y, bx = g.node[fx[l]].x, by = g.node[fx[l]].y;
            if (seg_ok(d, n, &box, ax, ay, bx, by, 0, 0)) add_edge(&g, ex[k], fx[l], hypot(bx - ax, by - ay));
        }
    }
    for (l = 0; l < n_fx; ++l) {
        point_tangents(&g, d, n, &box, fx[l], 0);
        if (seg_ok(d, n, &box, sx, sy, g.node[fx[l]].x, g.node[fx[l]].y, 1, 0)) {
            add_edge(&g, s, fx[l], hypot(sx - g.node[fx[l]].x, sy - g.node[fx[l]].y));
        }
    }
    /* bitangents of every pair: outer (same side) and inner (crossing) */
    for (i = 0; i < n; ++i) {
        for (j = i + 1; j < n; ++j) {
            double dx = d[j].x - d[i].x, dy = d[j].y - d[i].y, dist = hypot(dx, dy), psi = atan2(dy, dx);
            int kind, sgn;
            for (kind = 0; kind < 2; ++kind) {
                double c = kind == 0 ? (d[i].r - d[j].r) / dist : (d[i].r + d[j].r) / dist;
                if (!(dist > 0.0) || !(fabs(c) < 1.0)) continue;
                for (sgn = -1; sgn <= 1; sgn += 2) {
                    double a = psi + sgn * acos(c), nx = cos(a), ny = sin(a);
                    double ax = d[i].x + d[i].r * nx, ay = d[i].y + d[i].r * ny;
                    double bx = kind == 0 ? d[j].x + d[j].r * nx : d[j].x - d[j].r * nx;
                    double by = kind == 0 ? d[j].y + d[j].r * ny : d[j].y - d[j].r * ny;
                    if (!point_free(d, n, &box, ax, ay, i) || !point_free(d, n, &box, bx, by, j)) continue;
                    if (seg_ok(d, n, &box, ax, ay, bx, by, 0, 0)) {
                        int na = add_circle_node(&g, d, i, ax, ay), nb = add_circle_node(&g, d, j, bx, by);
                        add_edge(&g, na, nb, hypot(bx - ax, by - ay));
                    }
                }
            }
        }
    }
    for (i = 0; i < n && !g.fail; ++i) circle_arcs(&g, d, n, &box, i);
    free(ex);
    free(fx);
    if (g.fail) {
        free(g.node); free(g.ea); free(g.eb); free(g.ew);
        return -1;
    }
    res = dijkstra(&g, s, t);
    free(g.node); free(g.ea); free(g.eb); free(g.ew);
    if (res < 0.0) return 1;
    *len = res;
    return 0;
}

/* The polyline check's rule for one segment and one disc: a segment with an end inside the disc (from
 * or to a margin, or both: a straight path from start to goal in the same margin) must never come
 * closer to its centre than its ends inside are, by more than tol (a distance: the planner's safety
 * rule for such a segment); otherwise seg_ok_disc. */
static int seg_ok_poly(const orc_disc_t *c, double ax, double ay, double bx, double by, double tol, int a_may,
                       int b_may)
{
    double r = c->r - tol, da = hypot(ax - c->x, ay - c->y), db = hypot(bx - c->x, by - c->y);
    int a_in = a_may && r > 0.0 && da < r;
    int b_in = b_may && r > 0.0 && db < r;
    if (a_in || b_in) {
        double e = a_in && b_in ? fmin(da, db) : (a_in ? da : db);
        return sqrt(seg_dist2(ax, ay, bx, by, c->x, c->y)) >= e - tol;
    }
    return seg_ok_disc(c, ax, ay, bx, by, tol, a_may, b_may);
}

int orc_polyline_check(const orc_disc_t *d, int n, const orc_box_t *box, const double *pts, int m,
                       double tol, const char **why)
{
    int k, i;
    *why = "ok";
    for (k = 0; k < m; ++k) {
        if (!in_box(box, pts[2 * k], pts[2 * k + 1], tol)) {
            *why = "vertex outside the box";
            return k + 1;
        }
    }
    for (k = 0; k + 1 < m; ++k) {
        for (i = 0; i < n; ++i) {
            if (!seg_ok_poly(&d[i], pts[2 * k], pts[2 * k + 1], pts[2 * k + 2], pts[2 * k + 3], tol, k == 0,
                             k + 2 == m)) {
                *why = "segment enters a disc";
                return k + 1;
            }
        }
    }
    return 0;
}
