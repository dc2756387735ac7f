/*
 * check_traj.c — `check_path traj`: an independent check of `vp_plan sim` output against the scenario's
 * TRUE shapes, known and unknown (cJSON and check_util's geometry; nothing from lib/ or apps/common/).
 *
 *   check_path traj SCENARIO.json OUT.json [--status S] [--diagram D] [--replans K]
 *                   [--detected ID,ID,...] [--undetected ID,...] [--inside ID] [--in-range ID,...]
 *                   [--events no]
 *
 * The trajectory: starts at start; every point in the workspace shrunk by robot.radius; every segment at
 * least robot.radius from every obstacle's true shape, known and unknown (exact segment-circle and
 * segment-polygon distances); length is its length; when reached it ends at goal and took
 * ceil(length / (speed dt)) steps. The events: one per replan, type detect, each id an unknown
 * obstacle detected once, `at` a point of the trajectory reached at t (arc length = speed * t, t a
 * multiple of dt), the circle the smallest circle enclosing the true shape (brute force here), the
 * robot not in collision with it, inside_inflated as computed here, update_us and replan_us >= 0.
 * The sensor, replayed: the robot senses at arc lengths k * speed * dt, heading along the segment it is
 * on (at a vertex: the incoming and the outgoing heading, and those of the events there). An obstacle
 * is seen when some point of its shape lies in the sector (radius sensor.range, opening sensor.fov_deg),
 * computed here by clipping the shape to the sector's wedge(s). Each detected obstacle must be seen at
 * its stop point with the event's heading and at no earlier sensing point; an undetected one at none.
 * (Seen earlier/never uses the sector shrunk by 1e-6 m and 1e-6 rad, seen at the stop the sector grown
 * by as much: printed coordinates have 9 digits.)
 * --detected: the event ids in this order; --undetected: these ids never detected; --inside: the robot
 * was inside that obstacle's inflated circle (circle + robot.radius + robot.safety) at its detection;
 * --in-range: the trajectory came within sensor.range of these obstacles (so that a field of view, not
 * the distance, is what kept an undetected one unseen).
 * --events no: only the trajectory is checked (start, workspace, clearance from every true shape, known
 * and unknown, walls whole; length, goal and steps), not the events and the sensor: for runs whose
 * detections are the scenario's convex pieces (a capsule's end discs are pieces with ids of their own,
 * detected after the wall), which this checker, knowing the file's shapes only, does not model.
 * Exit 0 when everything holds; otherwise 1 with the reason on stderr.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_util.h"

#define TOL_SENSE 1e-6   /* metres / radians the sector is grown or shrunk by */
#define TOL_VERTEX 1e-6  /* a sensing point this close to a trajectory vertex is at it */
#define MAX_IDS 64

int check_traj(int argc, char **argv);

typedef struct {
    double t, heading, update_us, replan_us, clearance_out;
    long id;
    pt_t at;
    int vertex;          /* index of `at` in the trajectory */
    pt_t cc;
    double cr;
    int inside_flag;
    int ok;              /* result "ok" */
} event_t;

typedef struct {
    pt_t *p;
    double *cum;         /* arc length at each vertex */
    int n;
} traj_t;

/* ---- sector visibility: clip the shape to the wedge, then the nearest point to the apex ------- */

static pt_t dir(double a)
{
    pt_t u;
    u.x = cos(a);
    u.y = sin(a);
    return u;
}

/* cross(u, q - apex) */
static double side(pt_t apex, pt_t u, pt_t q)
{
    return u.x * (q.y - apex.y) - u.y * (q.x - apex.x);
}

/* keep the part of polygon in[0..n) where sgn * side(apex, u, q) >= 0; returns the count */
static int clip(const pt_t *in, int n, pt_t apex, pt_t u, double sgn, pt_t *out)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        pt_t p = in[i], q = in[(i + 1) % n];
        double fp = sgn * side(apex, u, p), fq = sgn * side(apex, u, q);
        if (fp >= 0.0) {
            out[m++] = p;
        }
        if ((fp > 0.0 && fq < 0.0) || (fp < 0.0 && fq > 0.0)) {
            double t = fp / (fp - fq);
            out[m].x = p.x + t * (q.x - p.x);
            out[m].y = p.y + t * (q.y - p.y);
            m++;
        }
    }
    return m;
}

/* some point of s lies in the wedge from direction a1 counter-clockwise to a2 (a2 - a1 <= pi), within
 * range of the apex */
static int wedge_sees(const shape_t *s, pt_t apex, double a1, double a2, double range)
{
    pt_t u1 = dir(a1), u2 = dir(a2);
    if (s->is_circle) {
        pt_t v;
        double d, r = s->r;
        v.x = s->c.x - apex.x;
        v.y = s->c.y - apex.y;
        d = hypot(v.x, v.y);
        if (d <= r) {
            return 1;
        }
        if (side(apex, u1, s->c) >= 0.0 && side(apex, u2, s->c) <= 0.0) {
            return d - r <= range; /* its nearest point lies towards the centre, inside the wedge */
        }
        /* else the nearest point of disc and wedge lies on one of the two bounding rays */
        for (int k = 0; k < 2; k++) {
            pt_t u = k == 0 ? u1 : u2;
            double b = u.x * v.x + u.y * v.y, perp2 = d * d - b * b, h;
            if (perp2 > r * r) {
                continue;
            }
            h = sqrt(r * r - perp2);
            if (b + h >= 0.0 && fmax(0.0, b - h) <= range) {
                return 1;
            }
        }
        return 0;
    }
    {
        pt_t a[MAX_VERTS + 4], b[MAX_VERTS + 4];
        int n = clip(s->v, s->n, apex, u1, 1.0, a);
        double m = INFINITY;
        n = clip(a, n, apex, u2, -1.0, b);
        if (n == 0) {
            return 0;
        }
        if (in_convex(s, apex)) {
            return 1; /* the apex is in the wedge and in the shape */
        }
        for (int i = 0; i < n; i++) {
            m = fmin(m, point_seg(apex, b[i], b[(i + 1) % n]));
        }
        return m <= range;
    }
}

/* some point of s lies in the sector: apex, range, half opening `half` (radians) around heading */
static int sector_sees(const shape_t *s, pt_t apex, double heading, double range, double half)
{
    const double pi = 3.14159265358979323846;
    if (half >= pi) {
        return point_shape(apex, s) <= range;
    }
    if (half <= 0.5 * pi) {
        return wedge_sees(s, apex, heading - half, heading + half, range);
    }
    return wedge_sees(s, apex, heading - half, heading, range) || wedge_sees(s, apex, heading, heading + half, range);
}

/* ---- smallest enclosing circle, by brute force over pairs and triples ----------------------- */

static int encloses(pt_t c, double r, const pt_t *p, int n)
{
    for (int i = 0; i < n; i++) {
        if (dist(c, p[i]) > r * (1.0 + 1e-12) + 1e-12) {
            return 0;
        }
    }
    return 1;
}

static void enclosing_circle(const shape_t *s, pt_t *c, double *r)
{
    double best = INFINITY;
    if (s->is_circle) {
        *c = s->c;
        *r = s->r;
        return;
    }
    for (int i = 0; i < s->n; i++) {
        for (int j = i + 1; j < s->n; j++) {
            pt_t m;
            double rr;
            m.x = 0.5 * (s->v[i].x + s->v[j].x);
            m.y = 0.5 * (s->v[i].y + s->v[j].y);
            rr = 0.5 * dist(s->v[i], s->v[j]);
            if (rr < best && encloses(m, rr, s->v, s->n)) {
                best = rr;
                *c = m;
            }
            for (int k = j + 1; k < s->n; k++) {
                pt_t a = s->v[i], b = s->v[j], q = s->v[k], o;
                double d = 2.0 * (a.x * (b.y - q.y) + b.x * (q.y - a.y) + q.x * (a.y - b.y));
                if (d == 0.0) {
                    continue;
                }
                o.x = ((a.x * a.x + a.y * a.y) * (b.y - q.y) + (b.x * b.x + b.y * b.y) * (q.y - a.y) +
                       (q.x * q.x + q.y * q.y) * (a.y - b.y)) / d;
                o.y = ((a.x * a.x + a.y * a.y) * (q.x - b.x) + (b.x * b.x + b.y * b.y) * (a.x - q.x) +
                       (q.x * q.x + q.y * q.y) * (b.x - a.x)) / d;
                rr = dist(o, a);
                if (rr < best && encloses(o, rr, s->v, s->n)) {
                    best = rr;
                    *c = o;
                }
            }
        }
    }
    *r = best;
}

/* ---- helpers --------------------------------------------------------------------------------- */

static const shape_t *find_unknown(const scenario_t *sc, long id, int *index)
{
    for (int i = 0; i < sc->n_unknown; i++) {
        if (sc->unknown[i].id == id) {
            *index = i;
            return &sc->unknown[i];
        }
    }
    return NULL;
}

/* "1,2,3" -> ids; returns the count or -1 */
static int parse_ids(const char *s, long *ids)
{
    int n = 0;
    while (*s != '\0') {
        char *end;
        long v = strtol(s, &end, 10);
        if (end == s || n >= MAX_IDS) {
            return -1;
        }
        ids[n++] = v;
        s = *end == ',' ? end + 1 : end;
        if (*end != ',' && *end != '\0') {
            return -1;
        }
    }
    return n;
}

static double seg_heading(const traj_t *tr, int i)
{
    return atan2(tr->p[i + 1].y - tr->p[i].y, tr->p[i + 1].x - tr->p[i].x);
}

static double angle_diff(double a, double b)
{
    const double pi = 3.14159265358979323846;
    double d = fmod(fabs(a - b), 2.0 * pi);
    return d > pi ? 2.0 * pi - d : d;
}

/* The headings the robot may have had at arc length s (up to 2 + events there); returns the count and
 * the position. */
static int headings_at(const traj_t *tr, const event_t *ev, int n_ev, double s, pt_t *q, double *h)
{
    int n = 0, i = 0;
    while (i + 1 < tr->n && tr->cum[i + 1] < s - TOL_VERTEX) {
        i++;
    }
    /* segment i holds s (or s is at its end) */
    if (tr->n == 1) {
        *q = tr->p[0];
    } else if (fabs(s - tr->cum[i]) <= TOL_VERTEX || fabs(s - tr->cum[i + 1]) <= TOL_VERTEX) {
        int v = fabs(s - tr->cum[i]) <= TOL_VERTEX ? i : i + 1;
        *q = tr->p[v];
        if (v > 0) {
            h[n++] = seg_heading(tr, v - 1);
        }
        if (v + 1 < tr->n) {
            h[n++] = seg_heading(tr, v);
        }
        for (int k = 0; k < n_ev && n < 2 + MAX_IDS; k++) {
            if (ev[k].vertex == v) {
                h[n++] = ev[k].heading;
            }
        }
    } else {
        double t = (s - tr->cum[i]) / (tr->cum[i + 1] - tr->cum[i]);
        q->x = tr->p[i].x + t * (tr->p[i + 1].x - tr->p[i].x);
        q->y = tr->p[i].y + t * (tr->p[i + 1].y - tr->p[i].y);
        h[n++] = seg_heading(tr, i);
    }
    return n;
}

/* ---- the check ------------------------------------------------------------------------------- */

static int check_trajectory(const scenario_t *sc, const char *out, const cJSON *arr, traj_t *tr, double length)
{
    const cJSON *p;
    double worst = INFINITY;
    long worst_id = 0;
    int n = cJSON_GetArraySize(arr);
    if (n < 1) {
        return failf("%s: empty trajectory", out);
    }
    tr->p = calloc((size_t)n, sizeof *tr->p);
    tr->cum = calloc((size_t)n, sizeof *tr->cum);
    if (tr->p == NULL || tr->cum == NULL) {
        return failf("out of memory");
    }
    cJSON_ArrayForEach(p, arr)
    {
        pt_t cur;
        int k = tr->n;
        if (!pt(p, &cur)) {
            return failf("%s: trajectory[%d] is not [x, y]", out, k);
        }
        if (cur.x < sc->lo.x + sc->radius - TOL_POS || cur.x > sc->hi.x - sc->radius + TOL_POS ||
            cur.y < sc->lo.y + sc->radius - TOL_POS || cur.y > sc->hi.y - sc->radius + TOL_POS) {
            return failf("%s: trajectory[%d] = [%.9g, %.9g] leaves the workspace shrunk by the robot radius", out, k,
                         cur.x, cur.y);
        }
        tr->p[k] = cur;
        tr->cum[k] = k == 0 ? 0.0 : tr->cum[k - 1] + dist(tr->p[k - 1], cur);
        if (k > 0) {
            for (int list = 0; list < 2; list++) {
                const shape_t *shapes = list == 0 ? sc->obst : sc->unknown;
                int ns = list == 0 ? sc->n_obst : sc->n_unknown;
                for (int o = 0; o < ns; o++) {
                    double d = seg_shape(tr->p[k - 1], cur, &shapes[o]);
                    if (d < worst) {
                        worst = d;
                        worst_id = shapes[o].id;
                    }
                    if (d < sc->radius - TOL_POS) {
                        return failf("%s: trajectory segment %d [%.9g, %.9g]-[%.9g, %.9g] is %.9g from %s obstacle "
                                     "%ld, less than the robot radius %.9g",
                                     out, k - 1, tr->p[k - 1].x, tr->p[k - 1].y, cur.x, cur.y, d,
                                     list == 0 ? "known" : "unknown", shapes[o].id, sc->radius);
                    }
                }
            }
        }
        tr->n++;
    }
    if (dist(tr->p[0], sc->start) > TOL_POS) {
        return failf("%s: trajectory starts at [%.9g, %.9g], not at start", out, tr->p[0].x, tr->p[0].y);
    }
    if (fabs(tr->cum[tr->n - 1] - length) > 1e-6 * fmax(1.0, length) + tr->n * TOL_POS) {
        return failf("%s: length %.9g but the trajectory is %.9g long", out, length, tr->cum[tr->n - 1]);
    }
    printf("check_path: trajectory: %d points, length %.6g, least clearance to a true shape %.6g m (obstacle "
           "%ld), robot radius %.6g\n",
           tr->n, length, worst, worst_id, sc->radius);
    return 0;
}

/* the sim ran voronoi mode (its model is always the circumscribed circles) */
static int g_circle_model;

static int read_events(const scenario_t *sc, const char *out, const cJSON *arr, const traj_t *tr, double dt,
                       event_t *ev, int *n_ev)
{
    const cJSON *e;
    int n = 0, last_vertex = 0;
    double last_t = 0.0;
    cJSON_ArrayForEach(e, arr)
    {
        event_t *x = &ev[n];
        const cJSON *type = cJSON_GetObjectItemCaseSensitive(e, "type");
        const cJSON *circle = cJSON_GetObjectItemCaseSensitive(e, "circle");
        const cJSON *res = cJSON_GetObjectItemCaseSensitive(e, "result");
        const cJSON *inside = cJSON_GetObjectItemCaseSensitive(e, "inside_inflated");
        const shape_t *s;
        double idv, hdeg, k, arc, d;
        pt_t cc;
        double cr;
        int ui;
        if (n >= MAX_IDS) {
            return failf("%s: too many events", out);
        }
        memset(x, 0, sizeof *x);
        if (!cJSON_IsString(type) || strcmp(type->valuestring, "detect") != 0 || !num(e, "t", &x->t) ||
            !num(e, "id", &idv) || !pt(cJSON_GetObjectItemCaseSensitive(e, "at"), &x->at) ||
            !num(e, "heading_deg", &hdeg) || !num(e, "update_us", &x->update_us) ||
            !num(e, "replan_us", &x->replan_us) || !pt(cJSON_GetObjectItemCaseSensitive(circle, "center"), &x->cc) ||
            !num(circle, "radius", &x->cr) || !cJSON_IsString(res) || !cJSON_IsBool(inside)) {
            return failf("%s: events[%d]: a field is missing or mistyped", out, n);
        }
        x->id = (long)idv;
        x->heading = hdeg * 3.14159265358979323846 / 180.0;
        x->ok = strcmp(res->valuestring, "ok") == 0;
        x->inside_flag = cJSON_IsTrue(inside);
        if (!(x->update_us >= 0.0) || !(x->replan_us >= 0.0)) {
            return failf("%s: events[%d]: negative time", out, n);
        }
        if ((s = find_unknown(sc, x->id, &ui)) == NULL) {
            return failf("%s: events[%d]: id %ld is not an unknown obstacle", out, n, x->id);
        }
        for (int j = 0; j < n; j++) {
            if (ev[j].id == x->id) {
                return failf("%s: events[%d]: obstacle %ld detected twice", out, n, x->id);
            }
        }
        if (x->t < last_t) {
            return failf("%s: events[%d]: t %.9g before the previous event", out, n, x->t);
        }
        k = x->t / dt;
        if (fabs(k - floor(k + 0.5)) > 1e-6) {
            return failf("%s: events[%d]: t %.9g is not a multiple of dt %.9g", out, n, x->t, dt);
        }
        /* at: a vertex of the trajectory, at or after the previous event's */
        x->vertex = -1;
        for (int v = last_vertex; v < tr->n; v++) {
            if (dist(tr->p[v], x->at) <= TOL_POS) {
                x->vertex = v;
                break;
            }
        }
        if (x->vertex < 0) {
            return failf("%s: events[%d]: at [%.9g, %.9g] is not a point of the trajectory", out, n, x->at.x, x->at.y);
        }
        arc = tr->cum[x->vertex];
        if (fabs(arc - sc->speed * x->t) > 1e-6 * fmax(1.0, arc) + tr->n * TOL_POS) {
            return failf("%s: events[%d]: at t %.9g the robot had driven %.9g m, not speed * t = %.9g", out, n, x->t,
                         arc, sc->speed * x->t);
        }
        /* the heading: along the segment the robot was on, or the new path's (anything at the start) */
        if (x->vertex > 0 && angle_diff(x->heading, seg_heading(tr, x->vertex - 1)) > 1e-6 &&
            (x->vertex + 1 >= tr->n || angle_diff(x->heading, seg_heading(tr, x->vertex)) > 1e-6)) {
            return failf("%s: events[%d]: heading %.9g deg is neither the incoming nor the outgoing direction", out, n,
                         hdeg);
        }
        /* the circle: the smallest one enclosing the true shape; the robot not in collision with it */
        enclosing_circle(s, &cc, &cr);
        if (dist(cc, x->cc) > TOL_POS || fabs(cr - x->cr) > TOL_POS) {
            return failf("%s: events[%d]: circle [%.9g, %.9g] r %.9g, but the enclosing circle of obstacle %ld is "
                         "[%.9g, %.9g] r %.9g",
                         out, n, x->cc.x, x->cc.y, x->cr, x->id, cc.x, cc.y, cr);
        }
        d = dist(x->at, cc) - cr;
        /* the circle model's rule (voronoi mode, or the circumscribed model): the robot may not be in the
         * circle's collision zone; in the cover model only the true shape counts (checked along the
         * trajectory) */
        if ((g_circle_model || sc->circumscribed) && d < sc->radius - TOL_POS) {
            return failf("%s: events[%d]: the robot at the detection is %.9g from obstacle %ld's circle, less than "
                         "the robot radius",
                         out, n, d, x->id);
        }
        if (fabs(d - sc->radius - sc->safety) > 1e-6 && x->inside_flag != (d < sc->radius + sc->safety)) {
            return failf("%s: events[%d]: inside_inflated is %s but the robot is %.9g from the circle (radius + "
                         "safety %.9g)",
                         out, n, x->inside_flag ? "true" : "false", d, sc->radius + sc->safety);
        }
        x->clearance_out = d;
        last_vertex = x->vertex;
        last_t = x->t;
        n++;
    }
    *n_ev = n;
    return 0;
}

/* Replay the sensor along the trajectory: sensing points at k * speed * dt. */
static int check_sensor(const scenario_t *sc, const char *out, const traj_t *tr, const event_t *ev, int n_ev,
                        double dt)
{
    const double pi = 3.14159265358979323846;
    double step = sc->speed * dt, total = tr->cum[tr->n - 1];
    double half = sc->fov_deg >= 360.0 ? pi : 0.5 * sc->fov_deg * pi / 180.0;
    long n_sense = 0;
    for (int u = 0; u < sc->n_unknown; u++) {
        const shape_t *s = &sc->unknown[u];
        const event_t *e = NULL;
        double limit;
        for (int k = 0; k < n_ev; k++) {
            if (ev[k].id == s->id) {
                e = &ev[k];
            }
        }
        if (e != NULL) {
            /* seen at its stop point, with the heading the robot had */
            if (!sector_sees(s, e->at, e->heading, sc->range + TOL_SENSE, half + TOL_SENSE)) {
                return failf("%s: obstacle %ld is not in the sensor's sector at its detection point [%.9g, %.9g] "
                             "(heading %.6g deg)",
                             out, s->id, e->at.x, e->at.y, e->heading * 180.0 / pi);
            }
            limit = tr->cum[e->vertex] - TOL_VERTEX; /* no sensing point before this one may see it */
        } else {
            /* none may see it; where the robot stopped for good (goal, or a last stop) it no longer looks */
            limit = total - TOL_VERTEX;
        }
        for (long k = 0;; k++) {
            double sk = (double)k * step, h[2 + MAX_IDS];
            pt_t q;
            int nh;
            if (sk > limit) {
                break;
            }
            nh = headings_at(tr, ev, n_ev, sk, &q, h);
            n_sense++;
            for (int j = 0; j < nh; j++) {
                if (sector_sees(s, q, h[j], sc->range - TOL_SENSE, half < pi ? half - TOL_SENSE : half)) {
                    return failf("%s: obstacle %ld is in the sensor's sector at [%.9g, %.9g] (t = %.9g s, heading %.6g "
                                 "deg) but %s",
                                 out, s->id, q.x, q.y, (double)k * dt, h[j] * 180.0 / pi,
                                 e != NULL ? "was detected only later" : "was never detected");
                }
            }
        }
    }
    printf("check_path: sensor replayed: %d unknown obstacles, %ld sensing checks, %d detections\n", sc->n_unknown,
           n_sense, n_ev);
    return 0;
}

int check_traj(int argc, char **argv)
{
    const char *scn_path, *out, *want_status = NULL, *want_diagram = NULL;
    long want_replans = -1, det[MAX_IDS], undet[MAX_IDS], near[MAX_IDS], inside_id = 0;
    int n_det = -1, n_undet = 0, n_near = 0, want_inside = 0, rc = 1, n_ev = 0, events_too = 1;
    scenario_t sc;
    cJSON *j = NULL;
    const cJSON *st, *name, *dg, *traj, *events;
    double dt, speed, length, tm, steps, replans;
    traj_t tr = {NULL, NULL, 0};
    event_t ev[MAX_IDS];

    if (argc < 4) {
        return failf("traj: needs SCENARIO OUT");
    }
    scn_path = argv[2];
    out = argv[3];
    for (int i = 4; i < argc; i++) {
        if (i + 1 >= argc) {
            return failf("traj: %s needs a value", argv[i]);
        }
        if (strcmp(argv[i], "--status") == 0) {
            want_status = argv[++i];
        } else if (strcmp(argv[i], "--diagram") == 0) {
            want_diagram = argv[++i];
        } else if (strcmp(argv[i], "--replans") == 0) {
            want_replans = strtol(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--detected") == 0) {
            if ((n_det = parse_ids(argv[++i], det)) < 0) {
                return failf("traj: bad id list %s", argv[i]);
            }
        } else if (strcmp(argv[i], "--undetected") == 0) {
            if ((n_undet = parse_ids(argv[++i], undet)) < 0) {
                return failf("traj: bad id list %s", argv[i]);
            }
        } else if (strcmp(argv[i], "--in-range") == 0) {
            if ((n_near = parse_ids(argv[++i], near)) < 0) {
                return failf("traj: bad id list %s", argv[i]);
            }
        } else if (strcmp(argv[i], "--inside") == 0) {
            want_inside = 1;
            inside_id = strtol(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--events") == 0) {
            events_too = strcmp(argv[++i], "no") != 0;
        } else {
            return failf("traj: unknown argument %s", argv[i]);
        }
    }
    if (!load_scenario(scn_path, &sc)) {
        free_scenario(&sc);
        return 1;
    }
    if ((j = load_json(out)) == NULL) {
        goto done;
    }
    st = cJSON_GetObjectItemCaseSensitive(j, "status");
    name = cJSON_GetObjectItemCaseSensitive(j, "scenario");
    dg = cJSON_GetObjectItemCaseSensitive(j, "diagram");
    traj = cJSON_GetObjectItemCaseSensitive(j, "trajectory");
    events = cJSON_GetObjectItemCaseSensitive(j, "events");
    if (!cJSON_IsObject(j) || !cJSON_IsString(st) || !cJSON_IsString(name) || !cJSON_IsString(dg) ||
        !cJSON_IsArray(traj) || !cJSON_IsArray(events) || !num(j, "dt", &dt) || !num(j, "speed", &speed) ||
        !num(j, "length", &length) || !num(j, "time", &tm) || !num(j, "steps", &steps) ||
        !num(j, "replans", &replans)) {
        failf("%s: a field of the sim output is missing or mistyped", out);
        goto done;
    }
    if (want_status != NULL && strcmp(st->valuestring, want_status) != 0) {
        failf("%s: status \"%s\", expected \"%s\"", out, st->valuestring, want_status);
        goto done;
    }
    if (want_diagram != NULL && strcmp(dg->valuestring, want_diagram) != 0) {
        failf("%s: diagram \"%s\", expected \"%s\"", out, dg->valuestring, want_diagram);
        goto done;
    }
    g_circle_model = strcmp(dg->valuestring, "voronoi") == 0;
    if (!(dt > 0.0) || fabs(speed - sc.speed) > 1e-12 || fabs(tm - steps * dt) > 1e-6 * fmax(1.0, tm)) {
        failf("%s: dt %.9g, speed %.9g (scenario %.9g), time %.9g, steps %.0f are inconsistent", out, dt, speed,
              sc.speed, tm, steps);
        goto done;
    }
    if (check_trajectory(&sc, out, traj, &tr, length) != 0) {
        goto done;
    }
    if (strcmp(st->valuestring, "reached") == 0) {
        double need = ceil(length / (speed * dt) - 1e-6);
        if (dist(tr.p[tr.n - 1], sc.goal) > TOL_POS) {
            failf("%s: reached, but the trajectory ends at [%.9g, %.9g], not at goal", out, tr.p[tr.n - 1].x,
                  tr.p[tr.n - 1].y);
            goto done;
        }
        if (fabs(steps - need) > 1.0) {
            failf("%s: %.0f steps to drive %.9g m at %.9g m per step", out, steps, length, speed * dt);
            goto done;
        }
    } else if (!cJSON_IsString(cJSON_GetObjectItemCaseSensitive(j, "error"))) {
        failf("%s: status %s without an error message", out, st->valuestring);
        goto done;
    }
    if (!events_too) {
        if (want_replans >= 0 && replans != (double)want_replans) {
            failf("%s: replans %.0f, expected %ld", out, replans, want_replans);
            goto done;
        }
        printf("check_path: ok (the trajectory; events not checked): %s, %.0f replans, length %.6g\n",
               st->valuestring, replans, length);
        rc = 0;
        goto done;
    }
    if (read_events(&sc, out, events, &tr, dt, ev, &n_ev) != 0) {
        goto done;
    }
    if ((double)n_ev != replans || (want_replans >= 0 && replans != (double)want_replans)) {
        failf("%s: replans %.0f, %d events%s", out, replans, n_ev, want_replans >= 0 ? ", expected more or less" : "");
        if (want_replans >= 0) {
            fprintf(stderr, "check_path: expected %ld replans\n", want_replans);
        }
        goto done;
    }
    for (int k = 0; k < n_ev; k++) {
        int last = k + 1 == n_ev;
        if (!ev[k].ok && !(last && strcmp(st->valuestring, "no_path") == 0)) {
            failf("%s: events[%d]: the replan failed, yet the simulation went on", out, k);
            goto done;
        }
    }
    if (n_det >= 0) {
        if (n_det != n_ev) {
            failf("%s: %d detections, expected %d", out, n_ev, n_det);
            goto done;
        }
        for (int k = 0; k < n_det; k++) {
            if (ev[k].id != det[k]) {
                failf("%s: detection %d is obstacle %ld, expected %ld", out, k, ev[k].id, det[k]);
                goto done;
            }
        }
    }
    for (int k = 0; k < n_undet; k++) {
        int idx;
        if (find_unknown(&sc, undet[k], &idx) == NULL) {
            failf("traj: --undetected %ld is not an unknown obstacle of the scenario", undet[k]);
            goto done;
        }
        for (int m = 0; m < n_ev; m++) {
            if (ev[m].id == undet[k]) {
                failf("%s: obstacle %ld was detected, expected never", out, undet[k]);
                goto done;
            }
        }
    }
    for (int k = 0; k < n_near; k++) {
        int idx;
        double m = INFINITY;
        const shape_t *s = find_unknown(&sc, near[k], &idx);
        if (s == NULL) {
            failf("traj: --in-range %ld is not an unknown obstacle of the scenario", near[k]);
            goto done;
        }
        for (int v = 0; v < tr.n; v++) {
            m = fmin(m, v + 1 < tr.n ? seg_shape(tr.p[v], tr.p[v + 1], s) : point_shape(tr.p[v], s));
        }
        if (!(m <= sc.range)) {
            failf("%s: the trajectory never comes within sensor.range %.9g of obstacle %ld (least %.9g)", out, sc.range,
                  near[k], m);
            goto done;
        }
        printf("check_path: obstacle %ld comes within %.6g m of the robot centre (sensor.range %.6g)\n", near[k], m,
               sc.range);
    }
    if (want_inside) {
        int found = 0;
        for (int k = 0; k < n_ev; k++) {
            if (ev[k].id == inside_id) {
                found = 1;
                if (!(ev[k].clearance_out < sc.radius + sc.safety)) {
                    failf("%s: at the detection of %ld the robot is %.9g from its circle, not inside the inflated "
                          "circle (radius + safety %.9g)",
                          out, inside_id, ev[k].clearance_out, sc.radius + sc.safety);
                    goto done;
                }
                printf("check_path: detection of %ld: the robot is %.6g m from its circle, inside the inflated "
                       "circle (%.6g), not in collision (%.6g)\n",
                       inside_id, ev[k].clearance_out, sc.radius + sc.safety, sc.radius);
            }
        }
        if (!found) {
            failf("%s: obstacle %ld was not detected", out, inside_id);
            goto done;
        }
    }
    if (check_sensor(&sc, out, &tr, ev, n_ev, dt) != 0) {
        goto done;
    }
    printf("check_path: ok: %s, %d replans, length %.6g\n", st->valuestring, n_ev, length);
    rc = 0;
done:
    cJSON_Delete(j);
    free(tr.p);
    free(tr.cum);
    free_scenario(&sc);
    return rc;
}
