/* vp_lcm_convert.c: see vp_lcm_convert.h */
#include "vp_lcm_convert.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- declarations ---------------------------------------------------------------------------- */

/* A walk over a raw LCM buffer (big-endian), checking sizes before LCM's decoder runs. */
typedef struct {
    const uint8_t *b;
    size_t len, pos;
    const char *type;
    vp_lcm_error_t *err;
} walk_t;

static bool w_skip(walk_t *w, size_t n, const char *field);
static bool w_i32(walk_t *w, int32_t *v, const char *field);
static bool w_count(walk_t *w, int32_t max, size_t elem, int32_t *n, const char *field);
static bool w_string(walk_t *w, const char *field);
static bool w_fingerprint(walk_t *w, int64_t hash);
static bool w_obstacle(walk_t *w, const char *field);
static bool w_end(walk_t *w);
static void w_init(walk_t *w, const void *buf, size_t len, const char *type, vp_lcm_error_t *err);
static bool finite2(const double v[2]);
static const char *shape_rule(uint8_t shape);
static int cmp_id(const void *a, const void *b);

/* ---- errors ---------------------------------------------------------------------------------- */

const char *vp_lcm_reject_name(vp_lcm_reject_t kind)
{
    switch (kind) {
    case VP_LCM_OK: return "ok";
    case VP_LCM_REJ_DECODE: return "decode";
    case VP_LCM_REJ_COUNT: return "count";
    case VP_LCM_REJ_VALUE: return "value";
    case VP_LCM_REJ_DUPLICATE: return "duplicate";
    default: return "state";
    }
}

vp_lcm_reject_t vp_lcm_fail(vp_lcm_error_t *err, vp_lcm_reject_t kind, const char *fmt, ...)
{
    va_list ap;
    err->kind = kind;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    for (char *c = err->msg; *c != '\0'; c++) { /* one line, printable */
        if (*c == '\n' || *c == '\r') {
            *c = ' ';
        }
    }
    return kind;
}

/* ---- the raw walk ---------------------------------------------------------------------------- */

static void w_init(walk_t *w, const void *buf, size_t len, const char *type, vp_lcm_error_t *err)
{
    w->b = buf;
    w->len = buf == NULL ? 0 : len;
    w->pos = 0;
    w->type = type;
    w->err = err;
}

static bool w_skip(walk_t *w, size_t n, const char *field)
{
    if (n > w->len - w->pos) {
        vp_lcm_fail(w->err, VP_LCM_REJ_DECODE, "%s: truncated at %s (%zu bytes, need %zu more at offset %zu)",
                    w->type, field, w->len, n, w->pos);
        return false;
    }
    w->pos += n;
    return true;
}

static bool w_i32(walk_t *w, int32_t *v, const char *field)
{
    const uint8_t *p;
    if (!w_skip(w, 4, field)) {
        return false;
    }
    p = w->b + w->pos - 4;
    *v = (int32_t)(((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | (uint32_t)p[3]);
    return true;
}

/* an array count: 0..max, and room for n elements of elem bytes */
static bool w_count(walk_t *w, int32_t max, size_t elem, int32_t *n, const char *field)
{
    if (!w_i32(w, n, field)) {
        return false;
    }
    if (*n < 0 || *n > max) {
        vp_lcm_fail(w->err, VP_LCM_REJ_COUNT, "%s: %s: must be in 0..%ld (got %ld)", w->type, field, (long)max,
                    (long)*n);
        return false;
    }
    return w_skip(w, (size_t)*n * elem, field);
}

static bool w_string(walk_t *w, const char *field)
{
    int32_t n;
    if (!w_i32(w, &n, field)) {
        return false;
    }
    if (n < 1 || n > VP_LCM_STRING_MAX) {
        vp_lcm_fail(w->err, VP_LCM_REJ_COUNT, "%s: %s: string length must be in 1..%d (got %ld)", w->type, field,
                    VP_LCM_STRING_MAX, (long)n);
        return false;
    }
    if (!w_skip(w, (size_t)n, field)) {
        return false;
    }
    if (memchr(w->b + w->pos - (size_t)n, 0, (size_t)n) != w->b + w->pos - 1) {
        vp_lcm_fail(w->err, VP_LCM_REJ_DECODE, "%s: %s: string is not NUL-terminated exactly at its end", w->type,
                    field);
        return false;
    }
    return true;
}

static bool w_fingerprint(walk_t *w, int64_t hash)
{
    uint64_t got = 0;
    if (w->len < 8) {
        vp_lcm_fail(w->err, VP_LCM_REJ_DECODE, "%s: %zu bytes, shorter than a fingerprint", w->type, w->len);
        return false;
    }
    for (int i = 0; i < 8; i++) {
        got = (got << 8) | w->b[i];
    }
    if (got != (uint64_t)hash) {
        vp_lcm_fail(w->err, VP_LCM_REJ_DECODE, "%s: wrong fingerprint 0x%016llx (expected 0x%016llx): another type",
                    w->type, (unsigned long long)got, (unsigned long long)(uint64_t)hash);
        return false;
    }
    w->pos = 8;
    return true;
}

/* obstacle_t: id, shape, center[2], radius, n_vertices, vertices[n][2] */
static bool w_obstacle(walk_t *w, const char *field)
{
    int32_t n;
    char f[96];
    snprintf(f, sizeof f, "%s.n_vertices", field);
    return w_skip(w, 4 + 1 + 16 + 8, field) && w_count(w, VP_MAX_POLY_VERTS, 16, &n, f);
}

static bool w_end(walk_t *w)
{
    if (w->pos != w->len) {
        vp_lcm_fail(w->err, VP_LCM_REJ_DECODE, "%s: %zu bytes after the message's end (%zu bytes)", w->type,
                    w->len - w->pos, w->pos);
        return false;
    }
    if (w->len > (size_t)INT32_MAX) {
        vp_lcm_fail(w->err, VP_LCM_REJ_DECODE, "%s: too large (%zu bytes)", w->type, w->len);
        return false;
    }
    return true;
}

/* decode after a successful walk; the decoded length must be the buffer's */
#define VP_LCM_DECODE(type, buf, len, out, err)                                                              \
    do {                                                                                                     \
        int got_ = type##_decode((buf), 0, (int)(len), (out));                                               \
        if (got_ < 0 || (size_t)got_ != (len)) {                                                             \
            if (got_ >= 0) {                                                                                 \
                type##_decode_cleanup(out);                                                                  \
            }                                                                                                \
            memset((out), 0, sizeof *(out));                                                                 \
            return vp_lcm_fail((err), VP_LCM_REJ_DECODE, "%s: LCM decoding failed (%d of %zu bytes)", #type, \
                               got_, (size_t)(len));                                                         \
        }                                                                                                    \
    } while (0)

/* ---- decoding -------------------------------------------------------------------------------- */

vp_lcm_reject_t vp_lcm_decode_map(const void *buf, size_t len, voroplan_map_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    int32_t n;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "map", err);
    if (!w_fingerprint(&w, __voroplan_map_t_get_hash()) || !w_skip(&w, 8 + 4 + 32 + 16, "header") ||
        !w_i32(&w, &n, "n_obstacles")) {
        return err->kind;
    }
    if (n < 0 || n > VP_MAX_OBSTACLES) {
        return vp_lcm_fail(err, VP_LCM_REJ_COUNT, "map: n_obstacles: must be in 0..%d (got %ld)", VP_MAX_OBSTACLES,
                           (long)n);
    }
    for (int32_t i = 0; i < n; i++) {
        char f[48];
        snprintf(f, sizeof f, "obstacles[%ld]", (long)i);
        if (!w_obstacle(&w, f)) {
            return err->kind;
        }
    }
    if (!w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_map_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_detection(const void *buf, size_t len, voroplan_detection_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "detection", err);
    if (!w_fingerprint(&w, __voroplan_detection_t_get_hash()) || !w_skip(&w, 8 + 4 + 32, "header") ||
        !w_obstacle(&w, "obstacle") || !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_detection_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_forget(const void *buf, size_t len, voroplan_forget_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "forget", err);
    /* utime, seq, pose (fingerprint-less nested: utime, x, y, heading), obstacle_id */
    if (!w_fingerprint(&w, __voroplan_forget_t_get_hash()) || !w_skip(&w, 8 + 4 + 32 + 4, "fields") || !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_forget_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_move(const void *buf, size_t len, voroplan_move_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "move", err);
    if (!w_fingerprint(&w, __voroplan_move_t_get_hash()) || !w_skip(&w, 8 + 4 + 32 + 4, "header") ||
        !w_obstacle(&w, "obstacle") || !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_move_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_plan_request(const void *buf, size_t len, voroplan_plan_request_t *out,
                                           vp_lcm_error_t *err)
{
    walk_t w;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "plan_request", err);
    if (!w_fingerprint(&w, __voroplan_plan_request_t_get_hash()) || !w_skip(&w, 8 + 4 + 4 + 32 + 1 + 1, "fields") ||
        !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_plan_request_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_pose(const void *buf, size_t len, voroplan_pose_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "pose", err);
    if (!w_fingerprint(&w, __voroplan_pose_t_get_hash()) || !w_skip(&w, 8 + 24, "fields") || !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_pose_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_path(const void *buf, size_t len, voroplan_path_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    int32_t n;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "path", err);
    if (!w_fingerprint(&w, __voroplan_path_t_get_hash()) || !w_skip(&w, 8 + 4 * 4 + 1 + 16, "header") ||
        !w_count(&w, VP_MAX_PATH, 16, &n, "n_points") || !w_string(&w, "reason") || !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_path_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_roadmap(const void *buf, size_t len, voroplan_roadmap_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    int32_t n;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "roadmap", err);
    if (!w_fingerprint(&w, __voroplan_roadmap_t_get_hash()) || !w_skip(&w, 8 + 4 + 4 + 1, "header") ||
        !w_count(&w, VP_MAX_POINTS, 16, &n, "n_points") || !w_count(&w, VP_MAX_EDGES, 8, &n, "n_edges") ||
        !w_count(&w, VP_MAX_GENERATORS, 24, &n, "n_circles") || !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_roadmap_t, buf, len, out, err);
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_decode_status(const void *buf, size_t len, voroplan_status_t *out, vp_lcm_error_t *err)
{
    walk_t w;
    memset(out, 0, sizeof *out);
    w_init(&w, buf, len, "status", err);
    if (!w_fingerprint(&w, __voroplan_status_t_get_hash()) || !w_skip(&w, 8 + 4 + 1 + 4 + 4 + 8 * 8 + 8 + 8 * 8 + 4 + 4 + 7 * 8, "fields") ||
        !w_string(&w, "last_error") || !w_end(&w)) {
        return err->kind;
    }
    VP_LCM_DECODE(voroplan_status_t, buf, len, out, err);
    return VP_LCM_OK;
}

/* ---- messages -> library types --------------------------------------------------------------- */

static bool finite2(const double v[2])
{
    return isfinite(v[0]) && isfinite(v[1]);
}

/* what vp_obstacle_check asks of a shape, for the message of a rejection */
static const char *shape_rule(uint8_t shape)
{
    switch (shape) {
    case VP_SHAPE_CIRCLE: return "circle";
    case VP_SHAPE_POLYGON: return "polygon (convex, non-zero area)";
    case VP_SHAPE_SEGMENT: return "wall, flat ends (a rectangle not too thin for the planner's numbers, in range)";
    default: return "wall, round ends (in range)";
    }
}

vp_lcm_reject_t vp_lcm_obstacle_from_msg(const voroplan_obstacle_t *m, const char *field, vp_obstacle_t *ob,
                                         vp_lcm_error_t *err)
{
    vp_err_t e;
    memset(ob, 0, sizeof *ob);
    ob->id = m->id;
    if (m->shape == VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE) {
        if (!finite2(m->center) || !isfinite(m->radius)) {
            return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): circle: not a finite number", field, (long)m->id);
        }
        if (!(m->radius > 0.0)) {
            return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): radius: must be > 0 (got %.9g)", field,
                               (long)m->id, m->radius);
        }
        if (m->n_vertices != 0) {
            return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): a circle has n_vertices 0 (got %ld)", field,
                               (long)m->id, (long)m->n_vertices);
        }
        ob->shape = VP_SHAPE_CIRCLE;
        ob->circle.c.x = (vp_real)m->center[0];
        ob->circle.c.y = (vp_real)m->center[1];
        ob->circle.r = (vp_real)m->radius;
    } else if (m->shape == VOROPLAN_OBSTACLE_T_SHAPE_POLYGON) {
        if (m->n_vertices < 3 || m->n_vertices > VP_MAX_POLY_VERTS) {
            return vp_lcm_fail(err, VP_LCM_REJ_COUNT, "%s (id %ld): n_vertices: must be in 3..%d (got %ld)", field,
                               (long)m->id, VP_MAX_POLY_VERTS, (long)m->n_vertices);
        }
        ob->shape = VP_SHAPE_POLYGON;
        ob->n_verts = (uint8_t)m->n_vertices;
        for (int32_t i = 0; i < m->n_vertices; i++) {
            if (!finite2(m->vertices[i])) {
                return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): vertices[%ld]: not a finite number", field,
                                   (long)m->id, (long)i);
            }
            ob->verts[i].x = (vp_real)m->vertices[i][0];
            ob->verts[i].y = (vp_real)m->vertices[i][1];
        }
    } else if (m->shape == VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT || m->shape == VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE) {
        /* a wall: vertices[0], vertices[1] the ends of its axis, radius half its thickness */
        if (m->n_vertices != 2) {
            return vp_lcm_fail(err, VP_LCM_REJ_COUNT, "%s (id %ld): n_vertices: a wall has 2 (its two ends) (got %ld)",
                               field, (long)m->id, (long)m->n_vertices);
        }
        for (int32_t i = 0; i < 2; i++) {
            if (!finite2(m->vertices[i])) {
                return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): vertices[%ld]: not a finite number", field,
                                   (long)m->id, (long)i);
            }
        }
        if (!isfinite(m->radius) || !(m->radius > 0.0)) {
            return vp_lcm_fail(err, VP_LCM_REJ_VALUE,
                               "%s (id %ld): radius: half the wall's thickness, must be > 0 (got %.9g)", field,
                               (long)m->id, m->radius);
        }
        ob->shape = m->shape == VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT ? VP_SHAPE_SEGMENT : VP_SHAPE_CAPSULE;
        ob->n_verts = 2;
        for (int i = 0; i < 2; i++) {
            ob->verts[i].x = (vp_real)m->vertices[i][0];
            ob->verts[i].y = (vp_real)m->vertices[i][1];
        }
        ob->circle.r = (vp_real)m->radius;
        if (ob->verts[0].x == ob->verts[1].x && ob->verts[0].y == ob->verts[1].y) {
            return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): vertices: the two ends of a wall must differ", field,
                               (long)m->id);
        }
    } else {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): shape: unknown value %d", field, (long)m->id,
                           (int)m->shape);
    }
    e = vp_obstacle_check(ob);
    if (e != VP_OK) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s (id %ld): %s: %s", field, (long)m->id, shape_rule(ob->shape),
                           vp_strerror(e));
    }
    return VP_LCM_OK;
}

static int cmp_id(const void *a, const void *b)
{
    int32_t x = *(const int32_t *)a, y = *(const int32_t *)b;
    return (x > y) - (x < y);
}

vp_lcm_reject_t vp_lcm_map_from_msg(const voroplan_map_t *m, vp_planner_cfg_t *cfg, vp_obstacle_t *obst,
                                    size_t cap, size_t *n, vp_lcm_error_t *err)
{
    int32_t *ids;
    *n = 0;
    if (!finite2(m->ws_min) || !finite2(m->ws_max) || !isfinite(m->robot_radius) || !isfinite(m->safety)) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "map: workspace, robot_radius or safety: not a finite number");
    }
    if (!(m->ws_min[0] < m->ws_max[0]) || !(m->ws_min[1] < m->ws_max[1])) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "map: workspace: ws_min must be < ws_max on both axes");
    }
    if (!(m->robot_radius > 0.0)) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "map: robot_radius: must be > 0 (got %.9g)", m->robot_radius);
    }
    if (!(m->safety >= 0.0)) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "map: safety: must be >= 0 (got %.9g)", m->safety);
    }
    if (m->n_obstacles < 0 || (size_t)m->n_obstacles > cap) {
        return vp_lcm_fail(err, VP_LCM_REJ_COUNT, "map: n_obstacles: must be in 0..%zu (got %ld)", cap,
                           (long)m->n_obstacles);
    }
    cfg->ws_min.x = (vp_real)m->ws_min[0];
    cfg->ws_min.y = (vp_real)m->ws_min[1];
    cfg->ws_max.x = (vp_real)m->ws_max[0];
    cfg->ws_max.y = (vp_real)m->ws_max[1];
    cfg->robot_radius = (vp_real)m->robot_radius;
    cfg->safety = (vp_real)m->safety;
    for (int32_t i = 0; i < m->n_obstacles; i++) {
        char f[48];
        snprintf(f, sizeof f, "map: obstacles[%ld]", (long)i);
        if (vp_lcm_obstacle_from_msg(&m->obstacles[i], f, &obst[i], err) != VP_LCM_OK) {
            return err->kind;
        }
    }
    ids = malloc((m->n_obstacles > 0 ? (size_t)m->n_obstacles : 1u) * sizeof *ids);
    if (ids == NULL) {
        return vp_lcm_fail(err, VP_LCM_REJ_STATE, "map: out of memory");
    }
    for (int32_t i = 0; i < m->n_obstacles; i++) {
        ids[i] = m->obstacles[i].id;
    }
    qsort(ids, (size_t)m->n_obstacles, sizeof *ids, cmp_id);
    for (int32_t i = 1; i < m->n_obstacles; i++) {
        if (ids[i] == ids[i - 1]) {
            int32_t dup = ids[i];
            free(ids);
            return vp_lcm_fail(err, VP_LCM_REJ_DUPLICATE, "map: obstacles: id %ld appears more than once", (long)dup);
        }
    }
    free(ids);
    *n = (size_t)m->n_obstacles;
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_pose_from_msg(const voroplan_pose_t *m, const char *field, vp_vec2_t *pos, double *heading,
                                     vp_lcm_error_t *err)
{
    if (!isfinite(m->x) || !isfinite(m->y) || !isfinite(m->heading)) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "%s: x, y, heading: not a finite number", field);
    }
    pos->x = (vp_real)m->x;
    pos->y = (vp_real)m->y;
    *heading = m->heading;
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_detection_from_msg(const voroplan_detection_t *m, vp_vec2_t *pos, double *heading,
                                          vp_obstacle_t *ob, vp_lcm_error_t *err)
{
    if (vp_lcm_pose_from_msg(&m->pose, "detection: pose", pos, heading, err) != VP_LCM_OK) {
        return err->kind;
    }
    return vp_lcm_obstacle_from_msg(&m->obstacle, "detection: obstacle", ob, err);
}

vp_lcm_reject_t vp_lcm_forget_from_msg(const voroplan_forget_t *m, vp_vec2_t *pos, double *heading, int32_t *id,
                                       vp_lcm_error_t *err)
{
    if (vp_lcm_pose_from_msg(&m->pose, "forget: pose", pos, heading, err) != VP_LCM_OK) {
        return err->kind;
    }
    *id = m->obstacle_id;
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_move_from_msg(const voroplan_move_t *m, vp_vec2_t *pos, double *heading, int32_t *old_id,
                                     vp_obstacle_t *ob, vp_lcm_error_t *err)
{
    if (vp_lcm_pose_from_msg(&m->pose, "move: pose", pos, heading, err) != VP_LCM_OK) {
        return err->kind;
    }
    *old_id = m->old_id;
    return vp_lcm_obstacle_from_msg(&m->obstacle, "move: obstacle", ob, err);
}

vp_lcm_reject_t vp_lcm_plan_request_from_msg(const voroplan_plan_request_t *m, vp_vec2_t *start, vp_vec2_t *goal,
                                             vp_diagram_t *diagram, vp_lcm_error_t *err)
{
    if (!finite2(m->start) || !finite2(m->goal)) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "plan_request %ld: start, goal: not a finite number",
                           (long)m->request_id);
    }
    if (m->map_seq < 0 && m->map_seq != VOROPLAN_PLAN_REQUEST_T_MAP_ANY) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "plan_request %ld: map_seq: must be >= 0 or MAP_ANY (-1) (got %ld)",
                           (long)m->request_id, (long)m->map_seq);
    }
    if ((m->flags & ~VOROPLAN_PLAN_REQUEST_T_FLAG_FROM_POSE) != 0) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "plan_request %ld: flags: unknown bits 0x%02x", (long)m->request_id,
                           (unsigned)(uint8_t)m->flags);
    }
    if (m->diagram == VOROPLAN_PLAN_REQUEST_T_DIAGRAM_POWER) {
        *diagram = VP_DIAGRAM_POWER;
    } else if (m->diagram == VOROPLAN_PLAN_REQUEST_T_DIAGRAM_VORONOI) {
        *diagram = VP_DIAGRAM_VORONOI;
    } else {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "plan_request %ld: diagram: unknown value %d", (long)m->request_id,
                           (int)m->diagram);
    }
    start->x = (vp_real)m->start[0];
    start->y = (vp_real)m->start[1];
    goal->x = (vp_real)m->goal[0];
    goal->y = (vp_real)m->goal[1];
    return VP_LCM_OK;
}

vp_lcm_reject_t vp_lcm_path_check(const voroplan_path_t *m, vp_lcm_error_t *err)
{
    if (m->status < VOROPLAN_PATH_T_STATUS_OK || m->status > VOROPLAN_PATH_T_STATUS_ERROR) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "path %ld: status: unknown value %d", (long)m->seq, (int)m->status);
    }
    if (!isfinite(m->length)) {
        return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "path %ld: length: not a finite number", (long)m->seq);
    }
    if (m->status == VOROPLAN_PATH_T_STATUS_OK && m->n_points < 1) {
        return vp_lcm_fail(err, VP_LCM_REJ_COUNT, "path %ld: status ok with no points", (long)m->seq);
    }
    for (int32_t i = 0; i < m->n_points; i++) {
        if (!finite2(m->points[i])) {
            return vp_lcm_fail(err, VP_LCM_REJ_VALUE, "path %ld: points[%ld]: not a finite number", (long)m->seq,
                               (long)i);
        }
    }
    return VP_LCM_OK;
}

/* ---- library types -> messages --------------------------------------------------------------- */

void vp_lcm_rows(double (*xy)[2], double **rows, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        rows[i] = xy[i];
    }
}

void vp_lcm_obstacle_to_msg(const vp_obstacle_t *ob, vp_lcm_obstacle_buf_t *b)
{
    memset(b, 0, sizeof *b);
    b->msg.id = ob->id;
    vp_lcm_rows(b->xy, b->rows, VP_MAX_POLY_VERTS);
    b->msg.vertices = b->rows;
    if (ob->shape == VP_SHAPE_CIRCLE) {
        b->msg.shape = VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE;
        b->msg.center[0] = (double)ob->circle.c.x;
        b->msg.center[1] = (double)ob->circle.c.y;
        b->msg.radius = (double)ob->circle.r;
        b->msg.n_vertices = 0;
    } else if (ob->shape == VP_SHAPE_SEGMENT || ob->shape == VP_SHAPE_CAPSULE) {
        b->msg.shape = ob->shape == VP_SHAPE_SEGMENT ? VOROPLAN_OBSTACLE_T_SHAPE_SEGMENT : VOROPLAN_OBSTACLE_T_SHAPE_CAPSULE;
        b->msg.radius = (double)ob->circle.r;
        b->msg.n_vertices = 2;
        for (int i = 0; i < 2; i++) {
            b->xy[i][0] = (double)ob->verts[i].x;
            b->xy[i][1] = (double)ob->verts[i].y;
        }
    } else {
        b->msg.shape = VOROPLAN_OBSTACLE_T_SHAPE_POLYGON;
        b->msg.n_vertices = ob->n_verts;
        for (int i = 0; i < ob->n_verts; i++) {
            b->xy[i][0] = (double)ob->verts[i].x;
            b->xy[i][1] = (double)ob->verts[i].y;
        }
    }
}
