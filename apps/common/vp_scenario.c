/* vp_scenario.c: see vp_scenario.h */
#include "vp_scenario.h"
#include "vp_json_out.h"
#include "voroplan/vp_cover.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* ---- declarations ---------------------------------------------------------------------------- */

#define FIELD_MAX 96                          /* a field path: "unknown[12345].polygon[15][1]" */
#define FILE_MAX_BYTES ((size_t)1 << 30)      /* refuse to read more than 1 GiB (e.g. /dev/zero) */
#define MAX_WARNINGS 10                       /* unknown-field warnings printed per file */
#define NUM_MAX 40                            /* a number in a message: "-1.2345678901234567e-308" */
#define WALK_DEPTH (CJSON_NESTING_LIMIT + 2)  /* deepest document cJSON parses, plus the root */

typedef struct {
    const char *file;
    vp_scn_error_t *err;
    FILE *warn;
    unsigned n_warn;
} ctx_t;

static vp_scn_status_t fail(ctx_t *c, vp_scn_status_t st, const char *field, const char *fmt, ...);
static void warn_field(ctx_t *c, const char *field, const char *fmt, ...);
static const char *type_name(const cJSON *item);
static const char *num(char *buf, double v);
static void line_col(const char *text, size_t off, size_t *line, size_t *col);
static void append(char *out, const char *src);
static void join(char *out, const char *prefix, const char *key);
static void join_index(char *out, const char *prefix, size_t i);
static vp_scn_status_t check_keys(ctx_t *c, const cJSON *obj, const char *path, const char *const *allowed);
static vp_scn_status_t get_object(ctx_t *c, const cJSON *parent, const char *key, const char *prefix,
                                  bool required, const cJSON **out);
static vp_scn_status_t as_number(ctx_t *c, const cJSON *item, const char *field, double *out);
static vp_scn_status_t get_number(ctx_t *c, const cJSON *obj, const char *key, const char *prefix,
                                  bool required, double def, double *out);
static vp_scn_status_t as_coord(ctx_t *c, const cJSON *item, const char *field, double *out);
static vp_scn_status_t held_positive(ctx_t *c, const char *field, double v);
static vp_scn_status_t as_vec2(ctx_t *c, const cJSON *item, const char *field, vp_vec2_t *out);
static vp_scn_status_t get_vec2(ctx_t *c, const cJSON *obj, const char *key, const char *prefix,
                                vp_vec2_t *out);
/* the pieces of one obstacle of the file (vp_scenario.h: vp_scn_piece_t); a simple polygon of n
 * vertices is cut into at most n - 2 triangles before they are merged */
#define PIECES_MAX (VP_MAX_POLY_VERTS + 2)
typedef struct {
    vp_obstacle_t ob[PIECES_MAX];
    vp_scn_piece_t meta; /* file_id, file_shape, seg (file_index and piece: set by the list) */
    size_t n;
} pieces_t;

static vp_scn_status_t parse_obstacle(ctx_t *c, const cJSON *item, const char *field, pieces_t *out);
static vp_scn_status_t parse_segment(ctx_t *c, const cJSON *seg, const char *field, pieces_t *out);
static bool on_segment(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t p);
static bool segments_meet(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t p, vp_ipoint_t q);
static vp_scn_status_t decompose_polygon(ctx_t *c, const char *field, const vp_obstacle_t *poly, pieces_t *out);
static vp_scn_status_t parse_obstacle_list(ctx_t *c, const cJSON *root, const char *key,
                                           vp_obstacle_t **out, vp_scn_piece_t **meta, size_t *n);
static vp_scn_status_t parse_model(ctx_t *c, const cJSON *root, vp_scenario_t *scn);
static vp_scn_status_t check_unique_ids(ctx_t *c, const vp_scenario_t *scn);
static vp_scn_status_t assign_piece_ids(ctx_t *c, vp_scenario_t *scn);
static vp_scn_status_t check_inside(ctx_t *c, const vp_scenario_t *scn, const char *field, vp_vec2_t q);
static vp_scn_status_t check_inflated(ctx_t *c, const vp_scenario_t *scn, const char *list,
                                      const vp_obstacle_t *ob, const vp_scn_piece_t *meta, size_t n);
static vp_scn_status_t check_strings(ctx_t *c, const cJSON *root, const char *text, size_t len);
static vp_scn_status_t parse_root(ctx_t *c, const cJSON *root, vp_scenario_t *scn);
static vp_scn_status_t read_file(ctx_t *c, const char *path, char **text, size_t *len);
static char *default_name(const char *path);
static char *dup_string(const char *s);

/* ---- messages -------------------------------------------------------------------------------- */

static vp_scn_status_t fail(ctx_t *c, vp_scn_status_t st, const char *field, const char *fmt, ...)
{
    size_t used;
    va_list ap;
    c->err->status = st;
    if (field != NULL && field[0] != '\0') {
        snprintf(c->err->msg, sizeof c->err->msg, "%s: %s: ", c->file, field);
    } else {
        snprintf(c->err->msg, sizeof c->err->msg, "%s: ", c->file);
    }
    used = strlen(c->err->msg);
    va_start(ap, fmt);
    vsnprintf(c->err->msg + used, sizeof c->err->msg - used, fmt, ap);
    va_end(ap);
    /* one line, always: a name or a snippet may hold control characters */
    for (char *s = c->err->msg; *s != '\0'; s++) {
        if ((unsigned char)*s < 0x20) {
            *s = ' ';
        }
    }
    return st;
}

static void warn_field(ctx_t *c, const char *field, const char *fmt, ...)
{
    va_list ap;
    if (c->warn == NULL) {
        return;
    }
    c->n_warn++;
    if (c->n_warn > MAX_WARNINGS) {
        if (c->n_warn == MAX_WARNINGS + 1) {
            fprintf(c->warn, "%s: warning: more unknown fields not shown\n", c->file);
        }
        return;
    }
    fprintf(c->warn, "%s: warning: %s: ", c->file, field);
    va_start(ap, fmt);
    vfprintf(c->warn, fmt, ap);
    va_end(ap);
    fputc('\n', c->warn);
}

static const char *type_name(const cJSON *item)
{
    if (cJSON_IsObject(item)) return "an object";
    if (cJSON_IsArray(item)) return "an array";
    if (cJSON_IsString(item)) return "a string";
    if (cJSON_IsNumber(item)) return "a number";
    if (cJSON_IsBool(item)) return "a boolean";
    if (cJSON_IsNull(item)) return "null";
    return "an invalid value";
}

/* v in the shortest "%.Ng" that reads back as exactly v (at most 17 digits), so that a message shows
 * the value that was wrong: -30000.0000001 stays -30000.0000001, 0.1 stays 0.1; at least the digits
 * of the integer part, so that 30000 is not written 3e+04. buf: NUM_MAX bytes. */
static const char *num(char *buf, double v)
{
    int first = 1;
    if (!isfinite(v)) {
        snprintf(buf, NUM_MAX, "%g", v); /* inf, -inf, nan */
        return buf;
    }
    if (fabs(v) >= 1.0 && fabs(v) < 1e17) {
        first = snprintf(buf, NUM_MAX, "%.0f", fabs(v)); /* digits of the integer part (or one more) */
    }
    for (int prec = first; prec <= 17; prec++) {
        snprintf(buf, NUM_MAX, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) {
            break;
        }
    }
    return buf;
}

/* 1-based line and column (in bytes) of offset off in text */
static void line_col(const char *text, size_t off, size_t *line, size_t *col)
{
    *line = 1;
    *col = 1;
    for (size_t i = 0; i < off; i++) {
        if (text[i] == '\n') {
            ++*line;
            *col = 1;
        } else {
            ++*col;
        }
    }
}

/* Append src to out (FIELD_MAX bytes, NUL-terminated), truncating: field paths are short. */
static void append(char *out, const char *src)
{
    size_t n = strlen(out);
    while (*src != '\0' && n + 1 < FIELD_MAX) {
        out[n++] = *src++;
    }
    out[n] = '\0';
}

/* prefix + "." + key, or key alone at the top level */
static void join(char *out, const char *prefix, const char *key)
{
    out[0] = '\0';
    if (prefix != NULL && prefix[0] != '\0') {
        append(out, prefix);
        append(out, ".");
    }
    append(out, key);
}

/* prefix + "[i]" */
static void join_index(char *out, const char *prefix, size_t i)
{
    char idx[32];
    sprintf(idx, "[%zu]", i);
    out[0] = '\0';
    append(out, prefix);
    append(out, idx);
}

/* ---- typed accessors ------------------------------------------------------------------------- */

/* Warn about keys not in `allowed` (NULL-terminated) and reject a known key given twice. */
static vp_scn_status_t check_keys(ctx_t *c, const cJSON *obj, const char *path, const char *const *allowed)
{
    char field[FIELD_MAX];
    for (size_t k = 0; allowed[k] != NULL; k++) {
        unsigned seen = 0;
        for (const cJSON *it = obj->child; it != NULL; it = it->next) {
            if (it->string != NULL && strcmp(it->string, allowed[k]) == 0) {
                seen++;
            }
        }
        if (seen > 1) {
            join(field, path, allowed[k]);
            return fail(c, VP_SCN_INVALID, field, "given %u times (a field may appear once)", seen);
        }
    }
    for (const cJSON *it = obj->child; it != NULL; it = it->next) {
        bool known = false;
        for (size_t k = 0; allowed[k] != NULL && !known; k++) {
            known = it->string != NULL && strcmp(it->string, allowed[k]) == 0;
        }
        if (!known) {
            join(field, path, it->string != NULL ? it->string : "?");
            warn_field(c, field, "unknown field, ignored");
        }
    }
    return VP_SCN_OK;
}

static vp_scn_status_t get_object(ctx_t *c, const cJSON *parent, const char *key, const char *prefix,
                                  bool required, const cJSON **out)
{
    char field[FIELD_MAX];
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(parent, key);
    join(field, prefix, key);
    *out = NULL;
    if (it == NULL) {
        return required ? fail(c, VP_SCN_INVALID, field, "missing (required)") : VP_SCN_OK;
    }
    if (!cJSON_IsObject(it)) {
        return fail(c, VP_SCN_INVALID, field, "must be an object (got %s)", type_name(it));
    }
    *out = it;
    return VP_SCN_OK;
}

/* *out is written on every path (NaN when the item is rejected), so no caller reads an unset value. */
static vp_scn_status_t as_number(ctx_t *c, const cJSON *item, const char *field, double *out)
{
    char b[NUM_MAX];
    *out = NAN;
    if (!cJSON_IsNumber(item)) {
        return fail(c, VP_SCN_INVALID, field, "must be a number (got %s)", type_name(item));
    }
    if (!isfinite(item->valuedouble)) {
        return fail(c, VP_SCN_INVALID, field, "must be a finite number (got %s)", num(b, item->valuedouble));
    }
    *out = item->valuedouble;
    return VP_SCN_OK;
}

static vp_scn_status_t get_number(ctx_t *c, const cJSON *obj, const char *key, const char *prefix,
                                  bool required, double def, double *out)
{
    char field[FIELD_MAX];
    const cJSON *it = obj != NULL ? cJSON_GetObjectItemCaseSensitive(obj, key) : NULL;
    join(field, prefix, key);
    if (it == NULL) {
        if (required) {
            return fail(c, VP_SCN_INVALID, field, "missing (required)");
        }
        *out = def;
        return VP_SCN_OK;
    }
    return as_number(c, it, field, out);
}

/* A positive number (a radius, a thickness, the tolerance, a speed, the sensor's range or angle) as the
 * planner holds it: v (> 0, checked by the caller) rounded to vp_real must still be a positive, finite,
 * normal number. A float build turned robot.radius 1e-95 into 0, which the planner then took for a robot
 * of no size (fuzz G57, regress_float_positive_underflow), and would turn a speed of 1e300 into
 * infinity; the range test comes before the conversion, which is undefined outside the range. */
static vp_scn_status_t held_positive(ctx_t *c, const char *field, double v)
{
    char b[3][NUM_MAX];
    const bool is_float = sizeof(vp_real) == sizeof(float);
    const double lo = is_float ? (double)FLT_MIN : DBL_MIN, hi = is_float ? (double)FLT_MAX : DBL_MAX;
    if (v < lo || v > hi) {
        return fail(c, VP_SCN_INVALID, field, "%s is beyond what the planner's numbers (%s) hold: from %s to %s",
                    num(b[0], v), is_float ? "float" : "double", num(b[1], lo), num(b[2], hi));
    }
    return VP_SCN_OK;
}

/* A coordinate or length: finite and within the planner's range. */
static vp_scn_status_t as_coord(ctx_t *c, const cJSON *item, const char *field, double *out)
{
    char b[2][NUM_MAX];
    vp_scn_status_t st = as_number(c, item, field, out);
    if (st != VP_SCN_OK) {
        return st;
    }
    if (fabs(*out) > (double)VP_COORD_MAX) {
        return fail(c, VP_SCN_INVALID, field, "beyond the planner's coordinate range of +-%s m (got %s)",
                    num(b[0], (double)VP_COORD_MAX), num(b[1], *out));
    }
    return VP_SCN_OK;
}

static vp_scn_status_t as_vec2(ctx_t *c, const cJSON *item, const char *field, vp_vec2_t *out)
{
    char sub[FIELD_MAX];
    double v[2];
    if (!cJSON_IsArray(item)) {
        return fail(c, VP_SCN_INVALID, field, "must be an array [x, y] (got %s)", type_name(item));
    }
    if (cJSON_GetArraySize(item) != 2) {
        return fail(c, VP_SCN_INVALID, field, "must be an array [x, y] of 2 numbers (got %d elements)",
                    cJSON_GetArraySize(item));
    }
    for (int i = 0; i < 2; i++) {
        join_index(sub, field, (size_t)i);
        vp_scn_status_t st = as_coord(c, cJSON_GetArrayItem(item, i), sub, &v[i]);
        if (st != VP_SCN_OK) {
            return st;
        }
    }
    out->x = (vp_real)v[0];
    out->y = (vp_real)v[1];
    return VP_SCN_OK;
}

static vp_scn_status_t get_vec2(ctx_t *c, const cJSON *obj, const char *key, const char *prefix,
                                vp_vec2_t *out)
{
    char field[FIELD_MAX];
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    join(field, prefix, key);
    if (it == NULL) {
        return fail(c, VP_SCN_INVALID, field, "missing (required)");
    }
    return as_vec2(c, it, field, out);
}

/* ---- obstacles ------------------------------------------------------------------------------- */

static vp_scn_status_t parse_obstacle(ctx_t *c, const cJSON *item, const char *field, pieces_t *out)
{
    static const char *const keys[] = {"id", "circle", "polygon", "segment", NULL};
    static const char *const circle_keys[] = {"center", "radius", NULL};
    static const char *const shape_names[] = {"circle", "polygon", "segment"};
    char sub[FIELD_MAX];
    char b[2][NUM_MAX];
    vp_scn_status_t st;
    const cJSON *id, *circle, *poly, *seg, *shapes[3];
    vp_obstacle_t *ob = &out->ob[0];
    double v;
    int n_shapes = 0, first = -1, second = -1;

    if (!cJSON_IsObject(item)) {
        return fail(c, VP_SCN_INVALID, field,
                    "must be an object {\"id\": ..., \"circle\", \"polygon\" or \"segment\"} (got %s)",
                    type_name(item));
    }
    if ((st = check_keys(c, item, field, keys)) != VP_SCN_OK) {
        return st;
    }
    memset(out, 0, sizeof *out);
    out->n = 1;

    join(sub, field, "id");
    id = cJSON_GetObjectItemCaseSensitive(item, "id");
    if (id == NULL) {
        return fail(c, VP_SCN_INVALID, sub, "missing (required)");
    }
    if ((st = as_number(c, id, sub, &v)) != VP_SCN_OK) {
        return st;
    }
    if (v != floor(v) || v < (double)INT32_MIN || v > (double)INT32_MAX) {
        return fail(c, VP_SCN_INVALID, sub, "must be an integer in the 32-bit range (got %s)", num(b[0], v));
    }
    ob->id = (int32_t)v;
    out->meta.file_id = ob->id;

    circle = cJSON_GetObjectItemCaseSensitive(item, "circle");
    poly = cJSON_GetObjectItemCaseSensitive(item, "polygon");
    seg = cJSON_GetObjectItemCaseSensitive(item, "segment");
    shapes[0] = circle;
    shapes[1] = poly;
    shapes[2] = seg;
    for (int k = 0; k < 3; k++) {
        if (shapes[k] != NULL) {
            n_shapes++;
            if (first < 0) {
                first = k;
            } else if (second < 0) {
                second = k;
            }
        }
    }
    if (n_shapes > 1) {
        return fail(c, VP_SCN_INVALID, field, "has both \"%s\" and \"%s\" (exactly one shape allowed)",
                    shape_names[first], shape_names[second]);
    }
    if (n_shapes == 0) {
        return fail(c, VP_SCN_INVALID, field,
                    "has no shape (needs exactly one of \"circle\", \"polygon\", \"segment\")");
    }
    if (seg != NULL) {
        join(sub, field, "segment");
        return parse_segment(c, seg, sub, out);
    }

    if (circle != NULL) {
        char shape[FIELD_MAX];
        join(shape, field, "circle");
        out->meta.file_shape = VP_SCN_SHAPE_CIRCLE;
        if (!cJSON_IsObject(circle)) {
            return fail(c, VP_SCN_INVALID, shape, "must be an object {\"center\": [x, y], \"radius\": r} (got %s)",
                        type_name(circle));
        }
        if ((st = check_keys(c, circle, shape, circle_keys)) != VP_SCN_OK) {
            return st;
        }
        ob->shape = VP_SHAPE_CIRCLE;
        if ((st = get_vec2(c, circle, "center", shape, &ob->circle.c)) != VP_SCN_OK) {
            return st;
        }
        if ((st = get_number(c, circle, "radius", shape, true, 0.0, &v)) != VP_SCN_OK) {
            return st;
        }
        join(sub, shape, "radius");
        if (!(v > 0.0)) {
            return fail(c, VP_SCN_INVALID, sub, "must be > 0 (got %s)", num(b[0], v));
        }
        if ((st = held_positive(c, sub, v)) != VP_SCN_OK) {
            return st;
        }
        if (v > (double)VP_COORD_MAX) {
            return fail(c, VP_SCN_INVALID, sub, "beyond the planner's range of %s m (got %s)",
                        num(b[0], (double)VP_COORD_MAX), num(b[1], v));
        }
        ob->circle.r = (vp_real)v;
        st = VP_SCN_OK;
        switch (vp_obstacle_check(ob)) {
        case VP_OK: break;
        case VP_ERR_RANGE:
            st = fail(c, VP_SCN_INVALID, shape, "beyond the planner's coordinate range");
            break;
        default:
            st = fail(c, VP_SCN_INVALID, shape, "rejected by the planner as an invalid circle");
            break;
        }
        return st;
    }

    join(sub, field, "polygon");
    out->meta.file_shape = VP_SCN_SHAPE_POLYGON;
    if (!cJSON_IsArray(poly)) {
        return fail(c, VP_SCN_INVALID, sub, "must be an array of [x, y] vertices (got %s)", type_name(poly));
    }
    {
        int n = cJSON_GetArraySize(poly);
        int i = 0;
        vp_ipoint_t g[VP_MAX_POLY_VERTS];
        bool on_grid = true, flat = true;
        if (n < 3) {
            return fail(c, VP_SCN_INVALID, sub, "needs at least 3 vertices (got %d)", n);
        }
        if (n > VP_MAX_POLY_VERTS) {
            return fail(c, VP_SCN_INVALID, sub, "has %d vertices, more than the planner's VP_MAX_POLY_VERTS = %d",
                        n, VP_MAX_POLY_VERTS);
        }
        ob->shape = VP_SHAPE_POLYGON;
        ob->n_verts = (uint8_t)n;
        for (const cJSON *vert = poly->child; vert != NULL; vert = vert->next, i++) {
            char vf[FIELD_MAX];
            join_index(vf, sub, (size_t)i);
            if ((st = as_vec2(c, vert, vf, &ob->verts[i])) != VP_SCN_OK) {
                return st;
            }
        }
        switch (vp_obstacle_check(ob)) {
        case VP_OK:
            return VP_SCN_OK;
        case VP_ERR_RANGE:
            return fail(c, VP_SCN_INVALID, sub, "beyond the planner's coordinate range");
        default:
            break;
        }
        /* Say which rule failed, with the library's exact orientation test on its grid. */
        for (i = 0; i < n && on_grid; i++) {
            on_grid = vp_grid_from_real(ob->verts[i].x, &g[i].x) == VP_OK &&
                      vp_grid_from_real(ob->verts[i].y, &g[i].y) == VP_OK;
        }
        if (on_grid) {
            int k = 1; /* a vertex apart from the first: all others on the line through both means flat */
            while (k < n && g[k].x == g[0].x && g[k].y == g[0].y) {
                k++;
            }
            for (i = 1; i < n && k < n && flat; i++) {
                flat = vp_orient(g[0], g[k], g[i]) == 0;
            }
        }
        if (on_grid && flat) {
            return fail(c, VP_SCN_INVALID, sub, "zero area: all %d vertices lie on one line", n);
        }
        /* not convex: a simple polygon is cut into convex pieces */
        {
            vp_obstacle_t whole = *ob;
            return decompose_polygon(c, sub, &whole, out);
        }
    }
}

/* "segment": {"from": [x, y], "to": [x, y], "thickness": t, "ends": "flat" | "round"} */
static vp_scn_status_t parse_segment(ctx_t *c, const cJSON *seg, const char *field, pieces_t *out)
{
    static const char *const seg_keys[] = {"from", "to", "thickness", "ends", NULL};
    char sub[FIELD_MAX];
    char b[2][NUM_MAX];
    vp_scn_status_t st;
    vp_vec2_t a, e;
    const cJSON *ends;
    bool round_ends = false;
    double t;
    vp_err_t err;
    if (!cJSON_IsObject(seg)) {
        return fail(c, VP_SCN_INVALID, field,
                    "must be an object {\"from\": [x, y], \"to\": [x, y], \"thickness\": t, \"ends\": \"flat\" or "
                    "\"round\"} (got %s)",
                    type_name(seg));
    }
    if ((st = check_keys(c, seg, field, seg_keys)) != VP_SCN_OK ||
        (st = get_vec2(c, seg, "from", field, &a)) != VP_SCN_OK ||
        (st = get_vec2(c, seg, "to", field, &e)) != VP_SCN_OK ||
        (st = get_number(c, seg, "thickness", field, true, 0.0, &t)) != VP_SCN_OK) {
        return st;
    }
    join(sub, field, "thickness");
    if (!(t > 0.0) || t > (double)VP_COORD_MAX) {
        return fail(c, VP_SCN_INVALID, sub, "must be > 0 and at most %s (got %s)", num(b[0], (double)VP_COORD_MAX),
                    num(b[1], t));
    }
    if ((st = held_positive(c, sub, t)) != VP_SCN_OK) {
        return st;
    }
    ends = cJSON_GetObjectItemCaseSensitive(seg, "ends");
    join(sub, field, "ends");
    if (ends != NULL) {
        if (!cJSON_IsString(ends)) {
            return fail(c, VP_SCN_INVALID, sub, "must be the string \"flat\" or \"round\" (got %s)", type_name(ends));
        }
        if (strcmp(ends->valuestring, "round") == 0) {
            round_ends = true;
        } else if (strcmp(ends->valuestring, "flat") != 0) {
            return fail(c, VP_SCN_INVALID, sub, "must be \"flat\" or \"round\" (got \"%.64s\")", ends->valuestring);
        }
    }
    if (a.x == e.x && a.y == e.y) {
        return fail(c, VP_SCN_INVALID, field, "\"from\" and \"to\" are the same point [%s, %s]",
                    num(b[0], (double)a.x), num(b[1], (double)a.y));
    }
    out->meta.file_shape = (uint8_t)(round_ends ? VP_SCN_SHAPE_CAPSULE : VP_SCN_SHAPE_SEGMENT);
    err = vp_segment_obstacle(&out->meta.seg, a, e, (vp_real)t, round_ends);
    out->meta.seg.id = out->meta.file_id;
    if (err == VP_OK) {
        /* the rectangle, for both ends (a capsule is the rectangle and the two end discs) */
        vp_obstacle_t flat = out->meta.seg;
        flat.shape = VP_SHAPE_SEGMENT;
        err = vp_segment_polygon(&flat, &out->ob[0]);
    }
    if (err == VP_ERR_RANGE) {
        return fail(c, VP_SCN_INVALID, field, "beyond the planner's coordinate range");
    }
    if (err != VP_OK) {
        return fail(c, VP_SCN_INVALID, field,
                    "too thin for the planner's numbers: its rectangle (thickness %s) is not a valid polygon",
                    num(b[0], t));
    }
    out->ob[0].id = out->meta.file_id;
    out->n = 1;
    if (round_ends) {
        for (int k = 0; k < 2; k++) {
            vp_obstacle_t *d = &out->ob[1 + k];
            memset(d, 0, sizeof *d);
            d->shape = VP_SHAPE_CIRCLE;
            d->circle.c = k == 0 ? a : e;
            d->circle.r = out->meta.seg.circle.r;
            if (vp_obstacle_check(d) != VP_OK) {
                return fail(c, VP_SCN_INVALID, field, "beyond the planner's coordinate range");
            }
        }
        out->n = 3;
    }
    return VP_SCN_OK;
}

/* Segments [a, b] and [p, q] (grid points) meet, ends included. Exact (vp_orient). */
static bool on_segment(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t p)
{
    return (p.x >= (a.x < b.x ? a.x : b.x)) && (p.x <= (a.x > b.x ? a.x : b.x)) &&
           (p.y >= (a.y < b.y ? a.y : b.y)) && (p.y <= (a.y > b.y ? a.y : b.y));
}

static bool segments_meet(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t p, vp_ipoint_t q)
{
    int o1 = vp_orient(a, b, p), o2 = vp_orient(a, b, q), o3 = vp_orient(p, q, a), o4 = vp_orient(p, q, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) {
        return true;
    }
    return (o1 == 0 && on_segment(a, b, p)) || (o2 == 0 && on_segment(a, b, q)) ||
           (o3 == 0 && on_segment(p, q, a)) || (o4 == 0 && on_segment(p, q, b));
}

/* A simple polygon that is not convex, cut into convex pieces: checked simple (no repeated vertex, no
 * three consecutive vertices on one line, no two edges that meet other than neighbours at their
 * common vertex), ear clipping into triangles, then Hertel-Mehlhorn: neighbouring pieces are merged
 * while the union stays strictly convex and within VP_MAX_POLY_VERTS vertices. Every decision is the
 * library's exact orientation test on its grid (vp_orient); the pieces keep the file's vertices and
 * each passes vp_obstacle_check. At most n - 2 pieces. */
static vp_scn_status_t decompose_polygon(ctx_t *c, const char *field, const vp_obstacle_t *poly, pieces_t *out)
{
    const int n = poly->n_verts;
    vp_ipoint_t g[VP_MAX_POLY_VERTS];
    int ring[VP_MAX_POLY_VERTS], nl = n, low = 0;
    int pc[PIECES_MAX][VP_MAX_POLY_VERTS], pn[PIECES_MAX], np = 0;
    for (int i = 0; i < n; i++) {
        if (vp_grid_from_real(poly->verts[i].x, &g[i].x) != VP_OK ||
            vp_grid_from_real(poly->verts[i].y, &g[i].y) != VP_OK) {
            return fail(c, VP_SCN_INVALID, field, "beyond the planner's coordinate range");
        }
    }
    for (int i = 0; i < n; i++) {
        for (int j = i + 1; j < n; j++) {
            if (g[i].x == g[j].x && g[i].y == g[j].y) {
                return fail(c, VP_SCN_INVALID, field, "vertices %d and %d are the same point (on the planner's grid)",
                            i, j);
            }
        }
    }
    for (int i = 0; i < n; i++) {
        if (vp_orient(g[(i + n - 1) % n], g[i], g[(i + 1) % n]) == 0) {
            return fail(c, VP_SCN_INVALID, field,
                        "vertices %d, %d, %d lie on one line (not a convex polygon, and a non-convex one may not "
                        "have three consecutive vertices on a line)",
                        (i + n - 1) % n, i, (i + 1) % n);
        }
    }
    for (int i = 0; i < n; i++) {
        for (int j = i + 1; j < n; j++) {
            if (j == i + 1 || (i == 0 && j == n - 1)) {
                continue;
            }
            if (segments_meet(g[i], g[(i + 1) % n], g[j], g[(j + 1) % n])) {
                return fail(c, VP_SCN_INVALID, field,
                            "not a simple polygon: edges %d-%d and %d-%d cross or touch (convex pieces need a "
                            "polygon without self-intersections)",
                            i, (i + 1) % n, j, (j + 1) % n);
            }
        }
    }
    /* counter-clockwise ring: the lowest (then leftmost) vertex is convex, its turn gives the orientation */
    for (int i = 1; i < n; i++) {
        if (g[i].y < g[low].y || (g[i].y == g[low].y && g[i].x < g[low].x)) {
            low = i;
        }
    }
    {
        bool ccw = vp_orient(g[(low + n - 1) % n], g[low], g[(low + 1) % n]) > 0;
        for (int i = 0; i < n; i++) {
            ring[i] = ccw ? i : n - 1 - i;
        }
    }
    /* ear clipping: each pass removes one ear (a simple polygon has one), at most n - 3 passes */
    for (int pass = 0; pass < n && nl > 3; pass++) {
        int ear = -1;
        for (int k = 0; k < nl && ear < 0; k++) {
            int p = ring[(k + nl - 1) % nl], v = ring[k], q = ring[(k + 1) % nl];
            bool empty = true;
            if (vp_orient(g[p], g[v], g[q]) <= 0) {
                continue;
            }
            for (int m = 0; m < nl && empty; m++) {
                int w = ring[m];
                if (w == p || w == v || w == q) {
                    continue;
                }
                empty = !(vp_orient(g[p], g[v], g[w]) >= 0 && vp_orient(g[v], g[q], g[w]) >= 0 &&
                          vp_orient(g[q], g[p], g[w]) >= 0);
            }
            if (empty) {
                ear = k;
            }
        }
        if (ear < 0) {
            return fail(c, VP_SCN_INVALID, field, "could not be cut into convex pieces (no ear found)");
        }
        pc[np][0] = ring[(ear + nl - 1) % nl];
        pc[np][1] = ring[ear];
        pc[np][2] = ring[(ear + 1) % nl];
        pn[np++] = 3;
        for (int k = ear; k + 1 < nl; k++) {
            ring[k] = ring[k + 1];
        }
        nl--;
    }
    if (nl != 3 || vp_orient(g[ring[0]], g[ring[1]], g[ring[2]]) <= 0) {
        return fail(c, VP_SCN_INVALID, field, "could not be cut into convex pieces (a degenerate triangle is left)");
    }
    pc[np][0] = ring[0];
    pc[np][1] = ring[1];
    pc[np][2] = ring[2];
    pn[np++] = 3;
    /* Hertel-Mehlhorn: merge two pieces across their common edge while the result is strictly convex;
     * each merge removes a piece, so at most np - 1 of them */
    for (int merges = 0; merges < PIECES_MAX; merges++) {
        bool merged = false;
        for (int a = 0; a < np && !merged; a++) {
            for (int bb = a + 1; bb < np && !merged; bb++) {
                for (int i = 0; i < pn[a] && !merged; i++) {
                    int u = pc[a][i], v = pc[a][(i + 1) % pn[a]];
                    for (int j = 0; j < pn[bb] && !merged; j++) {
                        int m[2 * VP_MAX_POLY_VERTS], nm = 0;
                        bool convex = true;
                        if (pc[bb][j] != v || pc[bb][(j + 1) % pn[bb]] != u || pn[a] + pn[bb] - 2 > VP_MAX_POLY_VERTS) {
                            continue;
                        }
                        for (int k = 0; k < pn[a]; k++) { /* a from v round to u */
                            m[nm++] = pc[a][(i + 1 + k) % pn[a]];
                        }
                        for (int k = 2; k < pn[bb]; k++) { /* b after u, up to before v */
                            m[nm++] = pc[bb][(j + k) % pn[bb]];
                        }
                        for (int k = 0; k < nm && convex; k++) {
                            convex = vp_orient(g[m[(k + nm - 1) % nm]], g[m[k]], g[m[(k + 1) % nm]]) > 0;
                        }
                        if (!convex) {
                            continue;
                        }
                        for (int k = 0; k < nm; k++) {
                            pc[a][k] = m[k];
                        }
                        pn[a] = nm;
                        for (int k = bb; k + 1 < np; k++) {
                            memcpy(pc[k], pc[k + 1], sizeof pc[k]);
                            pn[k] = pn[k + 1];
                        }
                        np--;
                        merged = true;
                    }
                }
            }
        }
        if (!merged) {
            break;
        }
    }
    out->meta.file_shape = VP_SCN_SHAPE_NONCONVEX;
    out->n = (size_t)np;
    for (int k = 0; k < np; k++) {
        vp_obstacle_t *ob = &out->ob[k];
        memset(ob, 0, sizeof *ob);
        ob->id = out->meta.file_id;
        ob->shape = VP_SHAPE_POLYGON;
        ob->n_verts = (uint8_t)pn[k];
        for (int i = 0; i < pn[k]; i++) {
            ob->verts[i] = poly->verts[pc[k][i]];
        }
        if (vp_obstacle_check(ob) != VP_OK) {
            return fail(c, VP_SCN_INVALID, field,
                        "its convex piece %d (of %d) is rejected by the planner (vertices too close to a line "
                        "for its numbers)",
                        k, np);
        }
    }
    return VP_SCN_OK;
}

static vp_scn_status_t parse_obstacle_list(ctx_t *c, const cJSON *root, const char *key,
                                           vp_obstacle_t **out, vp_scn_piece_t **meta, size_t *n)
{
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(root, key);
    size_t count = 0, i = 0, cap, used = 0;
    pieces_t *pc;
    *out = NULL;
    *meta = NULL;
    *n = 0;
    if (arr == NULL) {
        return VP_SCN_OK;
    }
    if (!cJSON_IsArray(arr)) {
        return fail(c, VP_SCN_INVALID, key, "must be an array of obstacles (got %s)", type_name(arr));
    }
    for (const cJSON *it = arr->child; it != NULL; it = it->next) {
        count++;
    }
    if (count > (size_t)VP_MAX_OBSTACLES) {
        return fail(c, VP_SCN_CAPACITY, key, "%zu obstacles, more than the planner's capacity VP_MAX_OBSTACLES = %d",
                    count, VP_MAX_OBSTACLES);
    }
    if (count == 0) {
        return VP_SCN_OK;
    }
    cap = count;
    *out = calloc(cap, sizeof **out);
    *meta = calloc(cap, sizeof **meta);
    pc = malloc(sizeof *pc);
    if (*out == NULL || *meta == NULL || pc == NULL) {
        free(pc);
        return fail(c, VP_SCN_NOMEM, key, "out of memory for %zu obstacles", count);
    }
    for (const cJSON *it = arr->child; it != NULL; it = it->next, i++) {
        char field[FIELD_MAX];
        vp_scn_status_t st;
        join_index(field, key, i);
        if ((st = parse_obstacle(c, it, field, pc)) != VP_SCN_OK) {
            free(pc);
            *n = used;
            return st;
        }
        if (used + pc->n > (size_t)VP_MAX_OBSTACLES) {
            free(pc);
            *n = used;
            return fail(c, VP_SCN_CAPACITY, key,
                        "the convex pieces of the obstacles are more than the planner's capacity VP_MAX_OBSTACLES = %d",
                        VP_MAX_OBSTACLES);
        }
        if (used + pc->n > cap) {
            size_t ncap = 2 * cap + PIECES_MAX;
            vp_obstacle_t *no = realloc(*out, ncap * sizeof **out);
            vp_scn_piece_t *nm;
            if (no != NULL) {
                *out = no;
            }
            nm = no != NULL ? realloc(*meta, ncap * sizeof **meta) : NULL;
            if (nm != NULL) {
                *meta = nm;
            }
            if (no == NULL || nm == NULL) {
                free(pc);
                *n = used;
                return fail(c, VP_SCN_NOMEM, key, "out of memory for the pieces of %zu obstacles", count);
            }
            cap = ncap;
        }
        for (size_t k = 0; k < pc->n; k++) {
            (*out)[used] = pc->ob[k];
            (*meta)[used] = pc->meta;
            (*meta)[used].file_index = (uint32_t)i;
            (*meta)[used].piece = (uint8_t)k;
            used++;
        }
    }
    free(pc);
    *n = used;
    return VP_SCN_OK;
}

/* "model": {"obstacles": "cover" | "circumscribed", "tolerance": T} (optional, and so are its fields) */
static vp_scn_status_t parse_model(ctx_t *c, const cJSON *root, vp_scenario_t *scn)
{
    static const char *const model_keys[] = {"obstacles", "tolerance", NULL};
    const cJSON *model, *it;
    vp_scn_status_t st;
    char b[2][NUM_MAX];
    double v;
    scn->model = VP_SCN_MODEL_DEFAULT;
    scn->tolerance = (vp_real)VP_SCENARIO_DEFAULT_TOLERANCE;
    if ((st = get_object(c, root, "model", "", false, &model)) != VP_SCN_OK || model == NULL) {
        return st;
    }
    if ((st = check_keys(c, model, "model", model_keys)) != VP_SCN_OK) {
        return st;
    }
    it = cJSON_GetObjectItemCaseSensitive(model, "obstacles");
    if (it != NULL) {
        if (!cJSON_IsString(it)) {
            return fail(c, VP_SCN_INVALID, "model.obstacles", "must be the string \"cover\" or \"circumscribed\" (got %s)",
                        type_name(it));
        }
        if (strcmp(it->valuestring, "cover") == 0) {
            scn->model = VP_SCN_MODEL_COVER;
        } else if (strcmp(it->valuestring, "circumscribed") == 0) {
            scn->model = VP_SCN_MODEL_CIRCUMSCRIBED;
        } else {
            return fail(c, VP_SCN_INVALID, "model.obstacles", "must be \"cover\" or \"circumscribed\" (got \"%.64s\")",
                        it->valuestring);
        }
    }
    if ((st = get_number(c, model, "tolerance", "model", false, VP_SCENARIO_DEFAULT_TOLERANCE, &v)) != VP_SCN_OK) {
        return st;
    }
    if (!(v > 0.0) || v > (double)VP_COORD_MAX) {
        return fail(c, VP_SCN_INVALID, "model.tolerance", "must be > 0 and at most %s (got %s)",
                    num(b[0], (double)VP_COORD_MAX), num(b[1], v));
    }
    if ((st = held_positive(c, "model.tolerance", v)) != VP_SCN_OK) {
        return st;
    }
    scn->tolerance = (vp_real)v;
    return VP_SCN_OK;
}

/* ids unique across both lists (the files' ids: the first piece of each obstacle): sort (id,
 * position) pairs, O(n log n) for 10,000+ obstacles */
typedef struct {
    int32_t id;
    size_t pos; /* < n_obst: obstacles[pos]; otherwise unknown[pos - n_obst] (piece positions) */
} id_entry_t;

static int cmp_id(const void *a, const void *b)
{
    const id_entry_t *x = a, *y = b;
    if (x->id != y->id) {
        return x->id < y->id ? -1 : 1;
    }
    return x->pos < y->pos ? -1 : (x->pos > y->pos ? 1 : 0);
}

static vp_scn_status_t check_unique_ids(ctx_t *c, const vp_scenario_t *scn)
{
    size_t n = scn->n_obst + scn->n_unknown, m = 0;
    id_entry_t *e;
    vp_scn_status_t st = VP_SCN_OK;
    if (n < 2) {
        return VP_SCN_OK;
    }
    e = malloc(n * sizeof *e);
    if (e == NULL) {
        return fail(c, VP_SCN_NOMEM, "obstacles", "out of memory checking ids");
    }
    for (size_t i = 0; i < n; i++) {
        const vp_scn_piece_t *pm = i < scn->n_obst ? &scn->obst_piece[i] : &scn->unknown_piece[i - scn->n_obst];
        if (pm->piece != 0) {
            continue;
        }
        e[m].pos = i;
        e[m].id = pm->file_id;
        m++;
    }
    qsort(e, m, sizeof *e, cmp_id);
    for (size_t i = 1; i < m; i++) {
        if (e[i].id == e[i - 1].id) {
            char first[FIELD_MAX], second[FIELD_MAX];
            size_t p0 = e[i - 1].pos, p1 = e[i].pos;
            if (p0 < scn->n_obst) {
                snprintf(first, sizeof first, "obstacles[%lu]", (unsigned long)scn->obst_piece[p0].file_index);
            } else {
                snprintf(first, sizeof first, "unknown[%lu]",
                         (unsigned long)scn->unknown_piece[p0 - scn->n_obst].file_index);
            }
            if (p1 < scn->n_obst) {
                snprintf(second, sizeof second, "obstacles[%lu].id", (unsigned long)scn->obst_piece[p1].file_index);
            } else {
                snprintf(second, sizeof second, "unknown[%lu].id",
                         (unsigned long)scn->unknown_piece[p1 - scn->n_obst].file_index);
            }
            st = fail(c, VP_SCN_INVALID, second, "duplicate id %ld (already used by %s)", (long)e[i].id, first);
            break;
        }
    }
    free(e);
    return st;
}

/* The pieces after the first of an obstacle get ids that no obstacle of the file has: counting up
 * from the largest id, or down from the smallest when the 32-bit range has no room above. */
static vp_scn_status_t assign_piece_ids(ctx_t *c, vp_scenario_t *scn)
{
    int64_t lo = INT32_MAX, hi = INT32_MIN, extra = 0, next, step;
    size_t n = scn->n_obst + scn->n_unknown;
    for (size_t i = 0; i < n; i++) {
        const vp_scn_piece_t *pm = i < scn->n_obst ? &scn->obst_piece[i] : &scn->unknown_piece[i - scn->n_obst];
        if (pm->piece != 0) {
            extra++;
        } else {
            lo = pm->file_id < lo ? pm->file_id : lo;
            hi = pm->file_id > hi ? pm->file_id : hi;
        }
    }
    if (extra == 0) {
        return VP_SCN_OK;
    }
    if (hi + extra <= (int64_t)INT32_MAX) {
        next = hi + 1;
        step = 1;
    } else if (lo - extra >= (int64_t)INT32_MIN) {
        next = lo - 1;
        step = -1;
    } else {
        return fail(c, VP_SCN_INVALID, "obstacles",
                    "no free ids left for the %ld extra convex pieces (ids span the whole 32-bit range)", (long)extra);
    }
    for (size_t i = 0; i < n; i++) {
        vp_scn_piece_t *pm = i < scn->n_obst ? &scn->obst_piece[i] : &scn->unknown_piece[i - scn->n_obst];
        vp_obstacle_t *ob = i < scn->n_obst ? &scn->obst[i] : &scn->unknown[i - scn->n_obst];
        if (pm->piece != 0) {
            ob->id = (int32_t)next;
            next += step;
        }
    }
    return VP_SCN_OK;
}

static vp_scn_status_t check_inside(ctx_t *c, const vp_scenario_t *scn, const char *field, vp_vec2_t q)
{
    char b[6][NUM_MAX];
    if (q.x < scn->ws_min.x || q.x > scn->ws_max.x || q.y < scn->ws_min.y || q.y > scn->ws_max.y) {
        return fail(c, VP_SCN_INVALID, field, "[%s, %s] is outside the workspace [%s, %s]..[%s, %s]",
                    num(b[0], (double)q.x), num(b[1], (double)q.y), num(b[2], (double)scn->ws_min.x),
                    num(b[3], (double)scn->ws_min.y), num(b[4], (double)scn->ws_max.x),
                    num(b[5], (double)scn->ws_max.y));
    }
    return VP_SCN_OK;
}

/* The planner makes one generator of each obstacle: its circumscribed circle inflated by
 * robot.radius + robot.safety, computed as the planner computes it (the same vp_real sum, in the same
 * order), whose centre and radius it snaps to its grid. Check here, where a field can be named, that
 * the inflated radius is within VP_COORD_MAX and that the whole inflated circle lies inside the
 * coordinate range +-VP_COORD_MAX (else the build would fail with "coordinate out of range"). */
static vp_scn_status_t check_inflated(ctx_t *c, const vp_scenario_t *scn, const char *list,
                                      const vp_obstacle_t *ob, const vp_scn_piece_t *meta, size_t n)
{
    static const char *const shape_field[] = {"circle", "polygon", "polygon", "segment", "segment"};
    const double lim = (double)VP_COORD_MAX;
    char b[6][NUM_MAX];
    for (size_t i = 0; i < n; i++) {
        char field[FIELD_MAX], sub[FIELD_MAX], rad[FIELD_MAX];
        const bool circle = meta[i].file_shape == VP_SCN_SHAPE_CIRCLE;
        const vp_circle_t cc = vp_obstacle_circle(&ob[i]);
        const vp_real r = cc.r + scn->robot_radius + scn->safety;
        const double ext_x = fabs((double)cc.c.x) + (double)r, ext_y = fabs((double)cc.c.y) + (double)r;
        const bool on_x = ext_x >= ext_y;
        const double centre = (double)(on_x ? cc.c.x : cc.c.y);
        join_index(field, list, meta[i].file_index);
        join(sub, field, shape_field[meta[i].file_shape <= VP_SCN_SHAPE_CAPSULE ? meta[i].file_shape : 1]);
        if ((double)r > lim) {
            if (circle) {
                join(rad, sub, "radius");
                return fail(c, VP_SCN_INVALID, rad,
                            "radius + robot.radius + robot.safety = %s m (the inflated circle) is out of range "
                            "(max %s m, the planner's coordinate range)",
                            num(b[0], (double)r), num(b[1], lim));
            }
            return fail(c, VP_SCN_INVALID, sub,
                        "circumscribed radius %s + robot.radius + robot.safety = %s m (the inflated circle) is out "
                        "of range (max %s m, the planner's coordinate range)",
                        num(b[0], (double)cc.r), num(b[1], (double)r), num(b[2], lim));
        }
        if (ext_x > lim || ext_y > lim) {
            return fail(c, VP_SCN_INVALID, sub,
                        "the inflated circle (centre [%s, %s], radius %s%s + robot.radius + robot.safety = %s m) "
                        "reaches %s = %s, beyond the planner's coordinate range of +-%s m",
                        num(b[0], (double)cc.c.x), num(b[1], (double)cc.c.y),
                        ob[i].shape == VP_SHAPE_CIRCLE ? "" : "(circumscribed) ",
                        num(b[2], (double)cc.r), num(b[3], (double)r), on_x ? "x" : "y",
                        num(b[4], centre >= 0.0 ? centre + (double)r : centre - (double)r), num(b[5], lim));
        }
    }
    return VP_SCN_OK;
}

/* ---- strings --------------------------------------------------------------------------------- */

/* JSON text is UTF-8 (RFC 8259), and a C string ends at its first NUL: cJSON copies bytes that are not
 * UTF-8 into its strings unchecked, and decodes \u0000 into a NUL that silently cuts the string short
 * ("voroplan-scenario/1\u0000junk" would read as the format). So every string of the document, keys
 * included, must be well-formed UTF-8 without an escaped NUL. The raw text is scanned for the first
 * string that is not; cJSON keeps members and elements in document order, so that string is the k-th
 * of a pre-order walk of the tree (each member's key, then its value), which names its field. */
typedef struct {
    size_t token;      /* which string, in document order, from 0 */
    size_t offset;     /* byte offset of the bad byte or of the "\u0000" escape */
    bool nul;          /* an escaped NUL (else bytes that are not UTF-8) */
    unsigned char byte; /* the first bad byte (UTF-8 case) */
} bad_string_t;

/* text: a document cJSON parsed completely, so its '"' outside strings all open strings. */
static bool find_bad_string(const char *text, size_t len, bad_string_t *bad)
{
    size_t i = 0, token = 0;
    bool in = false;
    while (i < len) {
        unsigned char ch = (unsigned char)text[i];
        if (!in) {
            in = ch == '"';
            i++;
        } else if (ch == '"') {
            in = false;
            token++;
            i++;
        } else if (ch == '\\') {
            if (i + 5 < len && text[i + 1] == 'u' && memcmp(text + i + 2, "0000", 4) == 0) {
                bad->token = token;
                bad->offset = i;
                bad->nul = true;
                bad->byte = 0;
                return true;
            }
            i += 2; /* the escaped character; the hex digits of \uXXXX are ASCII and pass below */
        } else if (ch < 0x80) {
            i++;
        } else {
            size_t k = vp_utf8_seq(text + i, len - i);
            if (k == 0) {
                bad->token = token;
                bad->offset = i;
                bad->nul = false;
                bad->byte = ch;
                return true;
            }
            i += k;
        }
    }
    return false;
}

/* The field of the k-th string of the tree (see above): its path into `path`, *is_key when the string
 * is a member's name (path is then the object holding it). Iterative; depth bounded by cJSON's limit. */
static bool string_field(const cJSON *root, size_t k, char *path, bool *is_key)
{
    const cJSON *stack[WALK_DEPTH];
    size_t index[WALK_DEPTH];
    size_t d = 0, count = 0;
    stack[0] = root;
    index[0] = 0;
    for (;;) {
        const cJSON *n = stack[d];
        bool member = d > 0 && cJSON_IsObject(stack[d - 1]);
        bool key_hit = member && count == k;
        bool value_hit = false;
        count += member ? 1u : 0u;
        if (!key_hit && cJSON_IsString(n)) {
            value_hit = count == k;
            count++;
        }
        if (key_hit || value_hit) {
            size_t upto = key_hit ? d - 1 : d;
            path[0] = '\0';
            for (size_t j = 1; j <= upto; j++) {
                if (cJSON_IsObject(stack[j - 1])) {
                    if (path[0] != '\0') {
                        append(path, ".");
                    }
                    append(path, stack[j]->string != NULL ? stack[j]->string : "?");
                } else {
                    char idx[32];
                    snprintf(idx, sizeof idx, "[%zu]", index[j]);
                    append(path, idx);
                }
            }
            *is_key = key_hit;
            return true;
        }
        if ((cJSON_IsObject(n) || cJSON_IsArray(n)) && n->child != NULL && d + 1 < WALK_DEPTH) {
            d++;
            stack[d] = n->child;
            index[d] = 0;
            continue;
        }
        while (d > 0 && stack[d]->next == NULL) {
            d--;
        }
        if (d == 0) {
            return false;
        }
        stack[d] = stack[d]->next;
        index[d]++;
    }
}

static vp_scn_status_t check_strings(ctx_t *c, const cJSON *root, const char *text, size_t len)
{
    bad_string_t bad;
    char field[FIELD_MAX], where[64];
    bool is_key = false;
    size_t line, col;
    if (!find_bad_string(text, len, &bad)) {
        return VP_SCN_OK;
    }
    line_col(text, bad.offset, &line, &col);
    snprintf(where, sizeof where, "at line %zu, column %zu", line, col);
    if (!string_field(root, bad.token, field, &is_key)) {
        field[0] = '\0'; /* cannot happen for a document cJSON parsed; the position still says where */
    }
    if (bad.nul) {
        return fail(c, VP_SCN_INVALID, field, "%s contains an escaped NUL character (\\u0000 %s), which no "
                    "string may contain", is_key ? "a field name" : "the string", where);
    }
    return fail(c, VP_SCN_INVALID, field, "%s is not valid UTF-8 (byte 0x%02x %s)",
                is_key ? "a field name" : "the string", (unsigned)bad.byte, where);
}

/* ---- the document ---------------------------------------------------------------------------- */

static vp_scn_status_t parse_root(ctx_t *c, const cJSON *root, vp_scenario_t *scn)
{
    static const char *const keys[] = {"format", "name", "workspace", "robot", "sensor", "start",
                                       "goal", "model", "obstacles", "unknown", NULL};
    static const char *const ws_keys[] = {"min", "max", NULL};
    static const char *const robot_keys[] = {"radius", "safety", "speed", NULL};
    static const char *const sensor_keys[] = {"range", "fov_deg", NULL};
    const cJSON *it, *ws, *robot, *sensor;
    vp_scn_status_t st;
    char b[3][NUM_MAX];
    double v;

    if (!cJSON_IsObject(root)) {
        return fail(c, VP_SCN_INVALID, NULL, "the document must be a JSON object (got %s)", type_name(root));
    }
    if ((st = check_keys(c, root, "", keys)) != VP_SCN_OK) {
        return st;
    }

    it = cJSON_GetObjectItemCaseSensitive(root, "format");
    if (it == NULL) {
        return fail(c, VP_SCN_INVALID, "format", "missing (required, \"%s\")", VP_SCENARIO_FORMAT);
    }
    if (!cJSON_IsString(it)) {
        return fail(c, VP_SCN_INVALID, "format", "must be the string \"%s\" (got %s)", VP_SCENARIO_FORMAT,
                    type_name(it));
    }
    if (strcmp(it->valuestring, VP_SCENARIO_FORMAT) != 0) {
        return fail(c, VP_SCN_INVALID, "format", "unknown format \"%.64s\" (expected \"%s\")", it->valuestring,
                    VP_SCENARIO_FORMAT);
    }

    it = cJSON_GetObjectItemCaseSensitive(root, "name");
    if (it != NULL && !cJSON_IsString(it)) {
        return fail(c, VP_SCN_INVALID, "name", "must be a string (got %s)", type_name(it));
    }
    scn->name = it != NULL ? dup_string(it->valuestring) : default_name(c->file);
    if (scn->name == NULL) {
        return fail(c, VP_SCN_NOMEM, "name", "out of memory");
    }

    /* workspace */
    if ((st = get_object(c, root, "workspace", "", true, &ws)) != VP_SCN_OK) {
        return st;
    }
    if ((st = check_keys(c, ws, "workspace", ws_keys)) != VP_SCN_OK ||
        (st = get_vec2(c, ws, "min", "workspace", &scn->ws_min)) != VP_SCN_OK ||
        (st = get_vec2(c, ws, "max", "workspace", &scn->ws_max)) != VP_SCN_OK) {
        return st;
    }
    if (!(scn->ws_min.x < scn->ws_max.x) || !(scn->ws_min.y < scn->ws_max.y)) {
        char w[4][NUM_MAX];
        return fail(c, VP_SCN_INVALID, "workspace", "inverted or empty: min [%s, %s] must be < max [%s, %s] on both axes",
                    num(w[0], (double)scn->ws_min.x), num(w[1], (double)scn->ws_min.y), num(w[2], (double)scn->ws_max.x),
                    num(w[3], (double)scn->ws_max.y));
    }

    /* robot */
    if ((st = get_object(c, root, "robot", "", true, &robot)) != VP_SCN_OK ||
        (st = check_keys(c, robot, "robot", robot_keys)) != VP_SCN_OK) {
        return st;
    }
    if ((st = get_number(c, robot, "radius", "robot", true, 0.0, &v)) != VP_SCN_OK) {
        return st;
    }
    if (!(v > 0.0) || v > (double)VP_COORD_MAX) {
        return fail(c, VP_SCN_INVALID, "robot.radius", "must be > 0 and at most %s (got %s)",
                    num(b[0], (double)VP_COORD_MAX), num(b[1], v));
    }
    if ((st = held_positive(c, "robot.radius", v)) != VP_SCN_OK) {
        return st;
    }
    scn->robot_radius = (vp_real)v;
    if ((st = get_number(c, robot, "safety", "robot", false, VP_SCENARIO_DEFAULT_SAFETY, &v)) != VP_SCN_OK) {
        return st;
    }
    if (!(v >= 0.0) || v > (double)VP_COORD_MAX) {
        return fail(c, VP_SCN_INVALID, "robot.safety", "must be >= 0 and at most %s (got %s)",
                    num(b[0], (double)VP_COORD_MAX), num(b[1], v));
    }
    scn->safety = (vp_real)v;
    /* the margin every inflated circle gets, summed as the planner sums it (check_inflated) */
    if ((double)(scn->robot_radius + scn->safety) > (double)VP_COORD_MAX) {
        return fail(c, VP_SCN_INVALID, "robot.safety",
                    "robot.radius + robot.safety = %s m is out of range (max %s m, the planner's coordinate range)",
                    num(b[0], (double)(scn->robot_radius + scn->safety)), num(b[1], (double)VP_COORD_MAX));
    }
    if ((st = get_number(c, robot, "speed", "robot", false, VP_SCENARIO_DEFAULT_SPEED, &v)) != VP_SCN_OK) {
        return st;
    }
    if (!(v > 0.0)) {
        return fail(c, VP_SCN_INVALID, "robot.speed", "must be > 0 (got %s)", num(b[0], v));
    }
    if ((st = held_positive(c, "robot.speed", v)) != VP_SCN_OK) {
        return st;
    }
    scn->speed = (vp_real)v;

    /* sensor (optional, and so are its fields) */
    if ((st = get_object(c, root, "sensor", "", false, &sensor)) != VP_SCN_OK) {
        return st;
    }
    if (sensor != NULL && (st = check_keys(c, sensor, "sensor", sensor_keys)) != VP_SCN_OK) {
        return st;
    }
    if ((st = get_number(c, sensor, "range", "sensor", false, VP_SCENARIO_DEFAULT_RANGE, &v)) != VP_SCN_OK) {
        return st;
    }
    if (!(v > 0.0)) {
        return fail(c, VP_SCN_INVALID, "sensor.range", "must be > 0 (got %s)", num(b[0], v));
    }
    if ((st = held_positive(c, "sensor.range", v)) != VP_SCN_OK) {
        return st;
    }
    scn->sensor_range = (vp_real)v;
    if ((st = get_number(c, sensor, "fov_deg", "sensor", false, VP_SCENARIO_DEFAULT_FOV_DEG, &v)) !=
        VP_SCN_OK) {
        return st;
    }
    if (!(v > 0.0 && v <= 360.0)) {
        return fail(c, VP_SCN_INVALID, "sensor.fov_deg", "must be > 0 and <= 360 (got %s)", num(b[0], v));
    }
    if ((st = held_positive(c, "sensor.fov_deg", v)) != VP_SCN_OK) {
        return st;
    }
    scn->sensor_fov_deg = (vp_real)v;

    /* task */
    if ((st = get_vec2(c, root, "start", "", &scn->start)) != VP_SCN_OK ||
        (st = get_vec2(c, root, "goal", "", &scn->goal)) != VP_SCN_OK) {
        return st;
    }

    /* the obstacle model, then the obstacles (as pieces) */
    if ((st = parse_model(c, root, scn)) != VP_SCN_OK) {
        return st;
    }
    if ((st = parse_obstacle_list(c, root, "obstacles", &scn->obst, &scn->obst_piece, &scn->n_obst)) !=
            VP_SCN_OK ||
        (st = parse_obstacle_list(c, root, "unknown", &scn->unknown, &scn->unknown_piece, &scn->n_unknown)) !=
            VP_SCN_OK) {
        return st;
    }
    if (scn->n_obst + scn->n_unknown > (size_t)VP_MAX_OBSTACLES) {
        return fail(c, VP_SCN_CAPACITY, "unknown",
                    "%zu obstacles + %zu unknown, more than the planner's capacity VP_MAX_OBSTACLES = %d",
                    scn->n_obst, scn->n_unknown, VP_MAX_OBSTACLES);
    }
    if ((st = check_inflated(c, scn, "obstacles", scn->obst, scn->obst_piece, scn->n_obst)) != VP_SCN_OK ||
        (st = check_inflated(c, scn, "unknown", scn->unknown, scn->unknown_piece, scn->n_unknown)) != VP_SCN_OK ||
        (st = check_unique_ids(c, scn)) != VP_SCN_OK || (st = assign_piece_ids(c, scn)) != VP_SCN_OK) {
        return st;
    }

    /* start and goal inside the workspace (against obstacles: vp_scenario_setup_planner) */
    if ((st = check_inside(c, scn, "start", scn->start)) != VP_SCN_OK ||
        (st = check_inside(c, scn, "goal", scn->goal)) != VP_SCN_OK) {
        return st;
    }
    return VP_SCN_OK;
}

/* ---- files ----------------------------------------------------------------------------------- */

static vp_scn_status_t read_file(ctx_t *c, const char *path, char **text, size_t *len)
{
    FILE *f;
    char *buf = NULL;
    size_t cap = 0, n = 0;
    *text = NULL;
    *len = 0;
    errno = 0;
    f = fopen(path, "rb");
    if (f == NULL) {
        return fail(c, VP_SCN_IO, NULL, "cannot open: %s", strerror(errno != 0 ? errno : EIO));
    }
    for (;;) {
        size_t got;
        if (n == cap) {
            size_t ncap = cap == 0 ? 65536 : 2 * cap;
            char *nb;
            if (cap >= FILE_MAX_BYTES) {
                free(buf);
                fclose(f);
                return fail(c, VP_SCN_INVALID, NULL, "file larger than %zu bytes", FILE_MAX_BYTES);
            }
            nb = realloc(buf, ncap + 1);
            if (nb == NULL) {
                free(buf);
                fclose(f);
                return fail(c, VP_SCN_NOMEM, NULL, "out of memory reading the file");
            }
            buf = nb;
            cap = ncap;
        }
        errno = 0;
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            break;
        }
    }
    if (ferror(f)) {
        int e = errno != 0 ? errno : EIO;
        free(buf);
        fclose(f);
        return fail(c, VP_SCN_IO, NULL, "cannot read: %s", strerror(e));
    }
    fclose(f);
    buf[n] = '\0';
    *text = buf;
    *len = n;
    return VP_SCN_OK;
}

static char *dup_string(const char *s)
{
    size_t n = strlen(s);
    char *d = malloc(n + 1);
    if (d != NULL) {
        memcpy(d, s, n + 1);
    }
    return d;
}

/* "dir/corridor.json" -> "corridor" */
static char *default_name(const char *path)
{
    const char *base = strrchr(path, '/');
    char *name;
    size_t n;
    base = base != NULL ? base + 1 : path;
    name = dup_string(base);
    if (name == NULL) {
        return NULL;
    }
    n = strlen(name);
    if (n > 5 && strcmp(name + n - 5, ".json") == 0) {
        name[n - 5] = '\0';
    }
    return name;
}

/* ---- public ---------------------------------------------------------------------------------- */

vp_scn_status_t vp_scenario_parse(const char *path, const char *text, size_t len, vp_scenario_t *scn,
                                  vp_scn_error_t *err, FILE *warn)
{
    ctx_t c = {path, err, warn, 0};
    char *buf;
    const char *end = NULL;
    cJSON *root;
    const char *nul;
    vp_scn_status_t st;

    memset(scn, 0, sizeof *scn);
    err->status = VP_SCN_OK;
    err->msg[0] = '\0';

    /* a UTF-8 byte order mark is not JSON, but editors write it: skip it */
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF) {
        text += 3;
        len -= 3;
    }
    /* cJSON wants a NUL-terminated buffer; a NUL inside the file is an error of its own */
    nul = memchr(text, '\0', len);
    if (nul != NULL) {
        return fail(&c, VP_SCN_INVALID, NULL, "malformed JSON: NUL byte at offset %zu", (size_t)(nul - text));
    }
    buf = malloc(len + 1);
    if (buf == NULL) {
        return fail(&c, VP_SCN_NOMEM, NULL, "out of memory");
    }
    memcpy(buf, text, len);
    buf[len] = '\0';

    root = cJSON_ParseWithLengthOpts(buf, len + 1, &end, 1);
    if (root == NULL) {
        size_t off = (end != NULL && end >= buf && end <= buf + len) ? (size_t)(end - buf) : len;
        size_t line, col;
        char near[24];
        size_t k = 0;
        line_col(buf, off, &line, &col);
        for (size_t i = off; i < len && k + 1 < sizeof near && buf[i] != '\n'; i++) {
            unsigned char ch = (unsigned char)buf[i];
            near[k++] = (ch >= 0x20 && ch < 0x7f) ? (char)ch : '?';
        }
        near[k] = '\0';
        if (len == 0 || off >= len) {
            st = fail(&c, VP_SCN_INVALID, NULL, "malformed JSON at line %zu, column %zu: unexpected end of input",
                      line, col);
        } else {
            st = fail(&c, VP_SCN_INVALID, NULL, "malformed JSON at line %zu, column %zu (near '%s')", line, col,
                      near);
        }
        free(buf);
        return st;
    }
    st = check_strings(&c, root, buf, len);
    if (st == VP_SCN_OK) {
        st = parse_root(&c, root, scn);
    }
    cJSON_Delete(root);
    free(buf);
    if (st != VP_SCN_OK) {
        vp_scenario_free(scn);
    }
    return st;
}

vp_scn_status_t vp_scenario_load(const char *path, vp_scenario_t *scn, vp_scn_error_t *err, FILE *warn)
{
    ctx_t c = {path, err, warn, 0};
    char *text;
    size_t len;
    vp_scn_status_t st;
    memset(scn, 0, sizeof *scn);
    err->status = VP_SCN_OK;
    err->msg[0] = '\0';
    if ((st = read_file(&c, path, &text, &len)) != VP_SCN_OK) {
        return st;
    }
    st = vp_scenario_parse(path, text, len, scn, err, warn);
    free(text);
    return st;
}

void vp_scenario_free(vp_scenario_t *scn)
{
    free(scn->name);
    free(scn->obst);
    free(scn->obst_piece);
    free(scn->unknown);
    free(scn->unknown_piece);
    memset(scn, 0, sizeof *scn);
}

void vp_scenario_planner_cfg(const vp_scenario_t *scn, vp_diagram_t diagram, vp_planner_cfg_t *cfg)
{
    vp_planner_cfg_default(cfg);
    cfg->ws_min = scn->ws_min;
    cfg->ws_max = scn->ws_max;
    cfg->robot_radius = scn->robot_radius;
    cfg->safety = scn->safety;
    cfg->diagram = diagram;
    /* the file's model (the planner's default, cover, when it does not say; voronoi mode ignores it) */
    if (scn->model == VP_SCN_MODEL_CIRCUMSCRIBED) {
        cfg->model = VP_MODEL_CIRCUMSCRIBED;
    } else {
        cfg->model = VP_MODEL_COVER;
    }
    cfg->tolerance = scn->tolerance > (vp_real)0.0 ? scn->tolerance : (vp_real)VP_SCENARIO_DEFAULT_TOLERANCE;
}

static vp_scn_status_t check_position(ctx_t *c, const vp_scenario_t *scn, const vp_planner_t *p,
                                      const char *field, vp_vec2_t q)
{
    int32_t id = 0;
    char b[3][NUM_MAX];
    vp_err_t e = vp_planner_check_position(p, q, &id);
    switch (e) {
    case VP_OK:
        break;
    case VP_ERR_OUTSIDE:
        return fail(c, VP_SCN_INVALID, field, "[%s, %s] is closer than robot.radius %s to the workspace boundary",
                    num(b[0], (double)q.x), num(b[1], (double)q.y), num(b[2], (double)scn->robot_radius));
    case VP_ERR_COLLISION:
        for (size_t i = 0; i < scn->n_obst && scn->obst_piece != NULL; i++) { /* a piece: the file's id */
            if (scn->obst[i].id == id) {
                id = scn->obst_piece[i].file_id;
                break;
            }
        }
        return fail(c, VP_SCN_INVALID, field, "in collision with obstacle %ld", (long)id);
    default:
        return fail(c, VP_SCN_INVALID, field, "rejected by the planner: %s", vp_strerror(e));
    }
    for (size_t i = 0; i < scn->n_unknown; i++) {
        if (vp_obstacle_distance(&scn->unknown[i], q) < scn->robot_radius) {
            return fail(c, VP_SCN_INVALID, field, "in collision with unknown obstacle %ld",
                        (long)(scn->unknown_piece != NULL ? scn->unknown_piece[i].file_id : scn->unknown[i].id));
        }
    }
    return VP_SCN_OK;
}

bool vp_scenario_planner_obstacle(const vp_obstacle_t *ob, const vp_scn_piece_t *pm, const vp_planner_cfg_t *cfg,
                                  vp_obstacle_t *out)
{
    if (pm != NULL && cfg->diagram == VP_DIAGRAM_POWER && cfg->model == VP_MODEL_COVER &&
        (pm->file_shape == VP_SCN_SHAPE_SEGMENT || pm->file_shape == VP_SCN_SHAPE_CAPSULE)) {
        if (pm->piece != 0) {
            return false;
        }
        *out = pm->seg;
        out->id = ob->id; /* the first piece's: the file's id */
        return true;
    }
    *out = *ob;
    return true;
}

vp_scn_status_t vp_scenario_setup_planner(const char *path, const vp_scenario_t *scn, vp_diagram_t diagram,
                                          vp_planner_t *p, vp_scn_error_t *err)
{
    ctx_t c = {path, err, NULL, 0};
    vp_planner_cfg_t cfg;
    vp_scn_status_t st;
    vp_err_t e;
    err->status = VP_SCN_OK;
    err->msg[0] = '\0';
    vp_scenario_planner_cfg(scn, diagram, &cfg);
    e = vp_planner_init(p, &cfg);
    if (e == VP_ERR_INVALID) {
        return fail(&c, VP_SCN_INVALID, "workspace",
                    "rejected by the planner: %s (is it wider than the robot, 2 * robot.radius?)", vp_strerror(e));
    }
    if (e != VP_OK) {
        return fail(&c, VP_SCN_INVALID, "workspace", "rejected by the planner: %s", vp_strerror(e));
    }
    for (size_t i = 0; i < scn->n_obst; i++) {
        char field[FIELD_MAX];
        vp_obstacle_t ob;
        join_index(field, "obstacles", scn->obst_piece != NULL ? scn->obst_piece[i].file_index : i);
        if (!vp_scenario_planner_obstacle(&scn->obst[i], scn->obst_piece != NULL ? &scn->obst_piece[i] : NULL, &cfg,
                                          &ob)) {
            continue;
        }
        e = vp_planner_add_obstacle(p, &ob);
        if (e == VP_ERR_CAPACITY) {
            return fail(&c, VP_SCN_CAPACITY, field, "planner full: %s", vp_strerror(e));
        }
        if (e != VP_OK) {
            return fail(&c, VP_SCN_INVALID, field, "rejected by the planner: %s", vp_strerror(e));
        }
    }
    if ((st = check_position(&c, scn, p, "start", scn->start)) != VP_SCN_OK ||
        (st = check_position(&c, scn, p, "goal", scn->goal)) != VP_SCN_OK) {
        return st;
    }
    return VP_SCN_OK;
}
