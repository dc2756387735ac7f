/* check_util.c: see check_util.h */
#include "check_util.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int segs_cross(pt_t a, pt_t b, pt_t c, pt_t d);
static double seg_seg(pt_t a, pt_t b, pt_t c, pt_t d);
static int load_shapes(const cJSON *list, shape_t **out, int *n);

int failf(const char *fmt, ...)
{
    va_list ap;
    fputs("check_path: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return 1;
}

char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t cap = 0, n = 0;
    if (f == NULL) {
        return NULL;
    }
    for (;;) {
        size_t got;
        if (n + 1 >= cap) {
            char *nb;
            cap = cap == 0 ? 65536 : 2 * cap;
            nb = realloc(buf, cap);
            if (nb == NULL) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
        }
        got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) {
            break;
        }
    }
    fclose(f);
    buf[n] = '\0';
    if (len != NULL) {
        *len = n;
    }
    return buf;
}

int utf8_ok(const char *s, size_t n, size_t *bad)
{
    /* by code point: decode the lead byte's length, the continuation bytes, then the ranges */
    size_t i = 0;
    while (i < n) {
        unsigned lead = (unsigned char)s[i];
        unsigned long cp;
        size_t need, k;
        if (lead < 0x80u) {
            i++;
            continue;
        }
        if ((lead & 0xE0u) == 0xC0u) {
            need = 1, cp = lead & 0x1Fu;
        } else if ((lead & 0xF0u) == 0xE0u) {
            need = 2, cp = lead & 0x0Fu;
        } else if ((lead & 0xF8u) == 0xF0u) {
            need = 3, cp = lead & 0x07u;
        } else {
            *bad = i;
            return 0;
        }
        for (k = 1; k <= need; k++) {
            if (i + k >= n || ((unsigned char)s[i + k] & 0xC0u) != 0x80u) {
                *bad = i;
                return 0;
            }
            cp = (cp << 6) | ((unsigned char)s[i + k] & 0x3Fu);
        }
        if ((need == 1 && cp < 0x80u) || (need == 2 && cp < 0x800u) || (need == 3 && cp < 0x10000u) ||
            cp > 0x10FFFFu || (cp >= 0xD800u && cp < 0xE000u)) {
            *bad = i;
            return 0;
        }
        i += need + 1;
    }
    return 1;
}

cJSON *load_json(const char *path)
{
    char *text = slurp(path, NULL);
    cJSON *j;
    if (text == NULL) {
        failf("%s: cannot read", path);
        return NULL;
    }
    j = cJSON_ParseWithOpts(text, NULL, 1); /* one value, nothing after it */
    free(text);
    if (j == NULL) {
        failf("%s: not valid JSON", path);
    }
    return j;
}

int num(const cJSON *obj, const char *key, double *out)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!cJSON_IsNumber(it)) {
        return 0;
    }
    *out = it->valuedouble;
    return 1;
}

int pt(const cJSON *arr, pt_t *out)
{
    if (!cJSON_IsArray(arr) || cJSON_GetArraySize(arr) != 2 || !cJSON_IsNumber(cJSON_GetArrayItem(arr, 0)) ||
        !cJSON_IsNumber(cJSON_GetArrayItem(arr, 1))) {
        return 0;
    }
    out->x = cJSON_GetArrayItem(arr, 0)->valuedouble;
    out->y = cJSON_GetArrayItem(arr, 1)->valuedouble;
    return 1;
}

/* ---- geometry (independent of lib/) ---------------------------------------------------------- */

double dist(pt_t a, pt_t b)
{
    return hypot(a.x - b.x, a.y - b.y);
}

double cross(pt_t o, pt_t a, pt_t b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double point_seg(pt_t p, pt_t a, pt_t b)
{
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy, t;
    pt_t q;
    if (l2 == 0.0) {
        return dist(p, a);
    }
    t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    q.x = a.x + t * dx;
    q.y = a.y + t * dy;
    return dist(p, q);
}

static int segs_cross(pt_t a, pt_t b, pt_t c, pt_t d)
{
    double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

static double seg_seg(pt_t a, pt_t b, pt_t c, pt_t d)
{
    double m;
    if (segs_cross(a, b, c, d)) {
        return 0.0;
    }
    m = point_seg(a, c, d);
    m = fmin(m, point_seg(b, c, d));
    m = fmin(m, point_seg(c, a, b));
    m = fmin(m, point_seg(d, a, b));
    return m;
}

/* inside (or on) a convex polygon of either orientation */
int in_convex(const shape_t *s, pt_t p)
{
    int pos = 0, neg = 0;
    double lx = INFINITY, ly = INFINITY, hx = -INFINITY, hy = -INFINITY;
    for (int i = 0; i < s->n; i++) {
        double c = cross(s->v[i], s->v[(i + 1) % s->n], p);
        pos |= c > 0;
        neg |= c < 0;
        lx = fmin(lx, s->v[i].x);
        ly = fmin(ly, s->v[i].y);
        hx = fmax(hx, s->v[i].x);
        hy = fmax(hy, s->v[i].y);
    }
    /* inside its bounding box too: for a flat polygon (all orientations about 0) the signs alone call
     * every point on the line through it inside (regress_flat_polygon_line_point) */
    return !(pos && neg) && p.x >= lx && p.x <= hx && p.y >= ly && p.y <= hy;
}

double point_shape(pt_t p, const shape_t *s)
{
    double m;
    if (s->is_capsule) {
        return fmax(0.0, point_seg(p, s->c, s->d) - s->r);
    }
    if (s->is_circle) {
        return fmax(0.0, dist(p, s->c) - s->r);
    }
    if (in_convex(s, p)) {
        return 0.0;
    }
    m = INFINITY;
    for (int i = 0; i < s->n; i++) {
        m = fmin(m, point_seg(p, s->v[i], s->v[(i + 1) % s->n]));
    }
    return m;
}

/* distance from segment [a, b] to the shape (0 when they touch or overlap) */
double seg_shape(pt_t a, pt_t b, const shape_t *s)
{
    double m;
    if (s->is_capsule) {
        return fmax(0.0, seg_seg(a, b, s->c, s->d) - s->r);
    }
    if (s->is_circle) {
        return fmax(0.0, point_seg(s->c, a, b) - s->r);
    }
    if (in_convex(s, a) || in_convex(s, b)) {
        return 0.0;
    }
    m = INFINITY;
    for (int i = 0; i < s->n; i++) {
        m = fmin(m, seg_seg(a, b, s->v[i], s->v[(i + 1) % s->n]));
    }
    return m;
}

/* ---- scenario -------------------------------------------------------------------------------- */

static int load_shapes(const cJSON *list, shape_t **out, int *n_out)
{
    int n = cJSON_GetArraySize(list), i = 0, ok;
    const cJSON *o;
    *out = calloc((size_t)(n > 0 ? n : 1), sizeof **out);
    *n_out = 0;
    ok = *out != NULL;
    cJSON_ArrayForEach(o, list)
    {
        shape_t *s;
        const cJSON *circ, *poly, *seg, *v;
        double idv = 0.0;
        if (!ok) {
            break;
        }
        s = &(*out)[i++];
        ok = num(o, "id", &idv);
        s->id = (long)idv;
        circ = cJSON_GetObjectItemCaseSensitive(o, "circle");
        poly = cJSON_GetObjectItemCaseSensitive(o, "polygon");
        seg = cJSON_GetObjectItemCaseSensitive(o, "segment");
        if (seg != NULL) {
            /* a wall (docs/scenario.md): round ends a capsule, flat ends the rectangle a +- w, b +- w */
            const cJSON *ends = cJSON_GetObjectItemCaseSensitive(seg, "ends");
            double t = 0.0;
            ok = ok && pt(cJSON_GetObjectItemCaseSensitive(seg, "from"), &s->c) &&
                 pt(cJSON_GetObjectItemCaseSensitive(seg, "to"), &s->d) && num(seg, "thickness", &t);
            s->r = t / 2.0;
            if (ok && cJSON_IsString(ends) && strcmp(ends->valuestring, "round") == 0) {
                s->is_capsule = 1;
            } else if (ok) {
                double l = dist(s->c, s->d), wx = -(s->d.y - s->c.y) / l * s->r, wy = (s->d.x - s->c.x) / l * s->r;
                s->n = 4;
                s->v[0].x = s->c.x + wx;
                s->v[0].y = s->c.y + wy;
                s->v[1].x = s->d.x + wx;
                s->v[1].y = s->d.y + wy;
                s->v[2].x = s->d.x - wx;
                s->v[2].y = s->d.y - wy;
                s->v[3].x = s->c.x - wx;
                s->v[3].y = s->c.y - wy;
            }
        } else if (circ != NULL) {
            s->is_circle = 1;
            ok = ok && pt(cJSON_GetObjectItemCaseSensitive(circ, "center"), &s->c) && num(circ, "radius", &s->r);
        } else if (cJSON_IsArray(poly) && cJSON_GetArraySize(poly) <= MAX_VERTS) {
            cJSON_ArrayForEach(v, poly)
            {
                ok = ok && pt(v, &s->v[s->n++]);
            }
        } else {
            ok = 0;
        }
    }
    *n_out = i;
    return ok;
}

static void optional(const cJSON *obj, const char *key, double def, double *out)
{
    if (!num(obj, key, out)) {
        *out = def;
    }
}

int load_scenario(const char *path, scenario_t *sc)
{
    cJSON *j = load_json(path);
    const cJSON *ws, *robot, *sensor, *obs, *unk;
    int ok;
    memset(sc, 0, sizeof *sc);
    if (j == NULL) {
        return 0;
    }
    ws = cJSON_GetObjectItemCaseSensitive(j, "workspace");
    robot = cJSON_GetObjectItemCaseSensitive(j, "robot");
    sensor = cJSON_GetObjectItemCaseSensitive(j, "sensor");
    ok = pt(cJSON_GetObjectItemCaseSensitive(ws, "min"), &sc->lo) &&
         pt(cJSON_GetObjectItemCaseSensitive(ws, "max"), &sc->hi) && num(robot, "radius", &sc->radius) &&
         pt(cJSON_GetObjectItemCaseSensitive(j, "start"), &sc->start) &&
         pt(cJSON_GetObjectItemCaseSensitive(j, "goal"), &sc->goal);
    optional(robot, "safety", 0.0, &sc->safety);
    optional(robot, "speed", 0.5, &sc->speed);
    optional(sensor, "range", 2.0, &sc->range);
    optional(sensor, "fov_deg", 360.0, &sc->fov_deg);
    {
        const cJSON *model = cJSON_GetObjectItemCaseSensitive(j, "model");
        const cJSON *mo = cJSON_GetObjectItemCaseSensitive(model, "obstacles");
        sc->circumscribed = cJSON_IsString(mo) && strcmp(mo->valuestring, "circumscribed") == 0;
    }
    obs = cJSON_GetObjectItemCaseSensitive(j, "obstacles");
    unk = cJSON_GetObjectItemCaseSensitive(j, "unknown");
    if (ok && cJSON_IsArray(obs)) {
        ok = load_shapes(obs, &sc->obst, &sc->n_obst);
    }
    if (ok && cJSON_IsArray(unk)) {
        ok = load_shapes(unk, &sc->unknown, &sc->n_unknown);
    }
    cJSON_Delete(j);
    if (!ok) {
        failf("%s: cannot read the scenario fields this checker needs", path);
    }
    return ok;
}

void free_scenario(scenario_t *sc)
{
    free(sc->obst);
    free(sc->unknown);
    memset(sc, 0, sizeof *sc);
}
