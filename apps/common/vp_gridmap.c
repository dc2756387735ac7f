/*
 * vp_gridmap.c — ROS map_server maps (YAML + PGM) read and turned into a scenario. See vp_gridmap.h and
 * docs/gridmap.md. The YAML reader is a strict line-based parser for the map_server keys only.
 */
#include "vp_gridmap.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "vp_json_out.h"

#define LINE_MAX_LEN 4096

static vp_scn_status_t gfail(vp_scn_error_t *err, vp_scn_status_t st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    err->status = st;
    return st;
}

/* ---- YAML ------------------------------------------------------------------------------------ */

enum { K_IMAGE, K_RESOLUTION, K_ORIGIN, K_NEGATE, K_OCC, K_FREE, K_MODE, K_COUNT };
static const char *const key_names[K_COUNT] = {"image",           "resolution",  "origin", "negate",
                                               "occupied_thresh", "free_thresh", "mode"};

/* A number as YAML writes a plain decimal float: [+-] digits [. digits] [e [+-] digits]. No nan, inf,
 * hex. Returns false when s is not one. */
static bool parse_number(const char *s, double *out)
{
    const char *p = s;
    char *end = NULL;
    bool digits = false;
    if (*p == '+' || *p == '-') {
        p++;
    }
    while (isdigit((unsigned char)*p)) {
        p++;
        digits = true;
    }
    if (*p == '.') {
        p++;
        while (isdigit((unsigned char)*p)) {
            p++;
            digits = true;
        }
    }
    if (!digits) {
        return false;
    }
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-') {
            p++;
        }
        if (!isdigit((unsigned char)*p)) {
            return false;
        }
        while (isdigit((unsigned char)*p)) {
            p++;
        }
    }
    if (*p != '\0') {
        return false;
    }
    errno = 0;
    *out = strtod(s, &end);
    return end == p && isfinite(*out);
}

static void trim(char **s)
{
    char *b = *s, *e;
    while (*b == ' ' || *b == '\t') {
        b++;
    }
    e = b + strlen(b);
    while (e > b && (e[-1] == ' ' || e[-1] == '\t')) {
        *--e = '\0';
    }
    *s = b;
}

/* Remove a comment: '#' at the start or after a blank, outside quotes. */
static void strip_comment(char *s)
{
    char quote = 0;
    for (char *p = s; *p != '\0'; p++) {
        if (quote != 0) {
            if (*p == quote) {
                quote = 0;
            }
        } else if (*p == '\'' || *p == '"') {
            quote = *p;
        } else if (*p == '#' && (p == s || p[-1] == ' ' || p[-1] == '\t')) {
            *p = '\0';
            return;
        }
    }
}

typedef struct {
    const char *path;
    vp_scn_error_t *err;
    char image[LINE_MAX_LEN];
    double resolution, origin[3], occ, free_t;
    int negate;
    int line[K_COUNT]; /* where each key was given, 0 = not given */
} yaml_t;

static vp_scn_status_t yaml_value(yaml_t *y, int key, int ln, char *v)
{
    const char *name = key_names[key];
    double d;
    switch (key) {
    case K_IMAGE: {
        size_t n = strlen(v);
        if ((v[0] == '\'' || v[0] == '"')) {
            if (n < 2 || v[n - 1] != v[0]) {
                return gfail(y->err, VP_SCN_INVALID, "%s:%d: image: unterminated quoted string", y->path, ln);
            }
            v[n - 1] = '\0';
            v++;
            if (strchr(v, '\\') != NULL || strchr(v, v[-1]) != NULL) {
                return gfail(y->err, VP_SCN_INVALID, "%s:%d: image: escapes in quoted strings are not supported",
                             y->path, ln);
            }
        } else if (strchr("[]{}&*!|>%@`", v[0]) != NULL) {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: image: must be a file name (got '%.64s')", y->path, ln, v);
        }
        if (v[0] == '\0') {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: image: empty file name", y->path, ln);
        }
        memcpy(y->image, v, strlen(v) + 1);
        return VP_SCN_OK;
    }
    case K_ORIGIN: {
        char *p = v, *q;
        int n = 0;
        size_t len = strlen(v);
        if (len < 2 || v[0] != '[' || v[len - 1] != ']') {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: origin: must be a list [x, y, yaw] (got '%.64s')", y->path,
                         ln, v);
        }
        v[len - 1] = '\0';
        p = v + 1;
        for (;;) {
            q = strchr(p, ',');
            if (q != NULL) {
                *q = '\0';
            }
            trim(&p);
            if (n >= 3) {
                return gfail(y->err, VP_SCN_INVALID, "%s:%d: origin: must be a list [x, y, yaw] of 3 numbers (got more)",
                             y->path, ln);
            }
            if (!parse_number(p, &y->origin[n])) {
                return gfail(y->err, VP_SCN_INVALID, "%s:%d: origin[%d]: must be a finite number (got '%.64s')",
                             y->path, ln, n, p);
            }
            n++;
            if (q == NULL) {
                break;
            }
            p = q + 1;
        }
        if (n != 3) {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: origin: must be a list [x, y, yaw] of 3 numbers (got %d)",
                         y->path, ln, n);
        }
        if (y->origin[2] != 0.0) {
            return gfail(y->err, VP_SCN_INVALID,
                         "%s:%d: origin: yaw %.9g is not supported (only 0: rotate the image instead)", y->path, ln,
                         y->origin[2]);
        }
        return VP_SCN_OK;
    }
    case K_NEGATE:
        if (strcmp(v, "0") == 0 || strcmp(v, "false") == 0) {
            y->negate = 0;
        } else if (strcmp(v, "1") == 0 || strcmp(v, "true") == 0) {
            y->negate = 1;
        } else {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: negate: must be 0 or 1 (got '%.64s')", y->path, ln, v);
        }
        return VP_SCN_OK;
    case K_MODE:
        if (strcmp(v, "trinary") == 0 || strcmp(v, "scale") == 0) {
            return VP_SCN_OK;
        }
        if (strcmp(v, "raw") == 0) {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: mode: 'raw' is not supported (trinary or scale)", y->path, ln);
        }
        return gfail(y->err, VP_SCN_INVALID, "%s:%d: mode: unknown value '%.64s' (trinary or scale)", y->path, ln, v);
    default:
        if (!parse_number(v, &d)) {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: %s: must be a finite number (got '%.64s')", y->path, ln, name,
                         v);
        }
        if (key == K_RESOLUTION) {
            if (!(d > 0.0)) {
                return gfail(y->err, VP_SCN_INVALID, "%s:%d: resolution: must be > 0 (got %.9g)", y->path, ln, d);
            }
            y->resolution = d;
        } else {
            if (!(d >= 0.0 && d <= 1.0)) {
                return gfail(y->err, VP_SCN_INVALID, "%s:%d: %s: must be in [0, 1] (got %.9g)", y->path, ln, name, d);
            }
            if (key == K_OCC) {
                y->occ = d;
            } else {
                y->free_t = d;
            }
        }
        return VP_SCN_OK;
    }
}

static vp_scn_status_t yaml_parse(yaml_t *y, char *text)
{
    char *line = text;
    int ln = 0;
    bool content = false;
    while (line != NULL) {
        char *next = strchr(line, '\n'), *p, *k, *v;
        size_t klen;
        int key = -1;
        ln++;
        if (next != NULL) {
            *next++ = '\0';
        }
        if (strlen(line) > LINE_MAX_LEN - 1) {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: line longer than %d characters", y->path, ln, LINE_MAX_LEN - 1);
        }
        p = line;
        if (p[0] != '\0' && p[strlen(p) - 1] == '\r') {
            p[strlen(p) - 1] = '\0';
        }
        strip_comment(p);
        if (p[0] == ' ' || p[0] == '\t') {
            char *t = p;
            trim(&t);
            if (t[0] != '\0') {
                return gfail(y->err, VP_SCN_INVALID,
                             "%s:%d: indented line: nested structure is not supported (map_server keys are top-level "
                             "'key: value' lines)",
                             y->path, ln);
            }
        }
        trim(&p);
        if (p[0] == '\0') {
            line = next;
            continue;
        }
        if (strcmp(p, "---") == 0 && !content) {
            content = true;
            line = next;
            continue;
        }
        content = true;
        k = p;
        while (isalnum((unsigned char)*p) || *p == '_') {
            p++;
        }
        klen = (size_t)(p - k);
        while (*p == ' ' || *p == '\t') {
            p++;
        }
        if (klen == 0 || *p != ':' || (p[1] != '\0' && p[1] != ' ' && p[1] != '\t')) {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: expected 'key: value' (got '%.64s')", y->path, ln, k);
        }
        v = p + 1;
        k[klen] = '\0';
        for (int i = 0; i < K_COUNT; i++) {
            if (strcmp(k, key_names[i]) == 0) {
                key = i;
            }
        }
        if (key < 0) {
            return gfail(y->err, VP_SCN_INVALID,
                         "%s:%d: %.64s: unknown key (map_server keys: image, resolution, origin, negate, "
                         "occupied_thresh, free_thresh, mode)",
                         y->path, ln, k);
        }
        if (y->line[key] != 0) {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: %s: given twice (first on line %d)", y->path, ln,
                         key_names[key], y->line[key]);
        }
        y->line[key] = ln;
        trim(&v);
        if (v[0] == '\0') {
            return gfail(y->err, VP_SCN_INVALID, "%s:%d: %s: missing value", y->path, ln, key_names[key]);
        }
        if (yaml_value(y, key, ln, v) != VP_SCN_OK) {
            return y->err->status;
        }
        line = next;
    }
    for (int i = 0; i < K_COUNT; i++) {
        if (y->line[i] == 0 && i != K_NEGATE && i != K_MODE) {
            return gfail(y->err, VP_SCN_INVALID, "%s: %s: missing (required)", y->path, key_names[i]);
        }
    }
    if (!(y->free_t < y->occ)) {
        return gfail(y->err, VP_SCN_INVALID, "%s:%d: free_thresh: must be < occupied_thresh (got %.9g >= %.9g)",
                     y->path, y->line[K_FREE], y->free_t, y->occ);
    }
    return VP_SCN_OK;
}

/* ---- PGM ------------------------------------------------------------------------------------- */

typedef struct {
    FILE *f;
    const char *path;
    vp_scn_error_t *err;
} pgm_t;

/* Skip whitespace and '#' comments (to the end of the line). Returns the next character (not consumed). */
static int pgm_skip(pgm_t *g)
{
    int c = getc(g->f);
    for (;;) {
        if (c == '#') {
            while (c != '\n' && c != '\r' && c != EOF) {
                c = getc(g->f);
            }
        } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
            c = getc(g->f);
        } else {
            break;
        }
    }
    if (c != EOF) {
        ungetc(c, g->f);
    }
    return c;
}

/* An unsigned decimal integer of at most 9 digits. Returns 1 read, 0 EOF, -1 not a number. */
static int pgm_uint(pgm_t *g, uint32_t *out)
{
    int c = pgm_skip(g), n = 0;
    uint32_t v = 0;
    if (c == EOF) {
        return 0;
    }
    while ((c = getc(g->f)) != EOF && isdigit(c)) {
        if (++n > 9) {
            return -1;
        }
        v = v * 10u + (uint32_t)(c - '0');
    }
    if (n == 0) {
        return -1;
    }
    if (c != EOF) {
        if (!isspace(c) && c != '#') {
            return -1;
        }
        ungetc(c, g->f);
    }
    *out = v;
    return 1;
}

static vp_scn_status_t pgm_header_field(pgm_t *g, const char *name, uint32_t *out)
{
    int r = pgm_uint(g, out);
    if (r == 0) {
        return gfail(g->err, VP_SCN_INVALID, "%s: truncated header: missing %s", g->path, name);
    }
    if (r < 0) {
        return gfail(g->err, VP_SCN_INVALID, "%s: header: %s: not a number (or more than 9 digits)", g->path, name);
    }
    return VP_SCN_OK;
}

static uint8_t classify(const vp_gridmap_t *m, uint32_t v)
{
    double p = m->negate ? (double)v / (double)m->maxval : (double)(m->maxval - v) / (double)m->maxval;
    if (p > m->occupied_thresh) {
        return VP_CELL_OCCUPIED;
    }
    if (p < m->free_thresh) {
        return VP_CELL_FREE;
    }
    return VP_CELL_UNKNOWN;
}

static vp_scn_status_t pgm_read(pgm_t *g, vp_gridmap_t *m)
{
    int c1 = getc(g->f), c2 = getc(g->f), c;
    uint32_t w, h, maxval;
    bool binary;
    size_t n, bps;
    if (c1 != 'P' || (c2 != '5' && c2 != '2')) {
        return gfail(g->err, VP_SCN_INVALID, "%s: bad magic (not a PGM image: expected P5 or P2)", g->path);
    }
    binary = c2 == '5';
    c = getc(g->f);
    if (c == EOF || !(isspace(c) || c == '#')) {
        return gfail(g->err, VP_SCN_INVALID, "%s: bad magic (not a PGM image: expected P5 or P2)", g->path);
    }
    ungetc(c, g->f);
    if (pgm_header_field(g, "width", &w) != VP_SCN_OK || pgm_header_field(g, "height", &h) != VP_SCN_OK ||
        pgm_header_field(g, "maxval", &maxval) != VP_SCN_OK) {
        return g->err->status;
    }
    if (w == 0 || h == 0 || w > VP_GRID_MAX_SIDE || h > VP_GRID_MAX_SIDE) {
        return gfail(g->err, VP_SCN_INVALID, "%s: header: image is %lu x %lu cells (each side must be 1..%u)",
                     g->path, (unsigned long)w, (unsigned long)h, VP_GRID_MAX_SIDE);
    }
    if (maxval == 0 || maxval > 65535u) {
        return gfail(g->err, VP_SCN_INVALID, "%s: header: maxval %lu (must be 1..65535)", g->path,
                     (unsigned long)maxval);
    }
    m->width = w;
    m->height = h;
    m->maxval = maxval;
    n = (size_t)w * (size_t)h;
    m->cell = malloc(n);
    if (m->cell == NULL) {
        return gfail(g->err, VP_SCN_NOMEM, "%s: out of memory for %lu x %lu cells", g->path, (unsigned long)w,
                     (unsigned long)h);
    }
    bps = maxval < 256u ? 1u : 2u;
    if (binary) {
        unsigned char buf[2 * VP_GRID_MAX_SIDE];
        c = getc(g->f); /* exactly one whitespace character after maxval */
        if (c == EOF || !isspace(c)) {
            return gfail(g->err, VP_SCN_INVALID, "%s: truncated image data: no data after the header", g->path);
        }
        for (uint32_t r = 0; r < h; r++) {
            size_t got = fread(buf, bps, w, g->f);
            if (got != w) {
                return gfail(g->err, VP_SCN_INVALID,
                             "%s: truncated image data: %lu x %lu samples of %lu byte(s) need %lu bytes, got %lu",
                             g->path, (unsigned long)w, (unsigned long)h, (unsigned long)bps,
                             (unsigned long)(n * bps), (unsigned long)(((size_t)r * w + got) * bps));
            }
            for (uint32_t x = 0; x < w; x++) {
                uint32_t v = bps == 1 ? buf[x] : ((uint32_t)buf[2 * x] << 8) | buf[2 * x + 1];
                if (v > maxval) {
                    return gfail(g->err, VP_SCN_INVALID, "%s: sample %lu at column %lu, row %lu is more than maxval %lu",
                                 g->path, (unsigned long)v, (unsigned long)x, (unsigned long)r, (unsigned long)maxval);
                }
                m->cell[(size_t)r * w + x] = classify(m, v);
            }
        }
        if (getc(g->f) != EOF) {
            return gfail(g->err, VP_SCN_INVALID,
                         "%s: wrong size: more data after the %lu x %lu image the header announces", g->path,
                         (unsigned long)w, (unsigned long)h);
        }
    } else {
        for (size_t i = 0; i < n; i++) {
            uint32_t v;
            int r = pgm_uint(g, &v);
            if (r == 0) {
                return gfail(g->err, VP_SCN_INVALID,
                             "%s: truncated image data: %lu x %lu = %lu samples expected, got %lu", g->path,
                             (unsigned long)w, (unsigned long)h, (unsigned long)n, (unsigned long)i);
            }
            if (r < 0 || v > maxval) {
                return gfail(g->err, VP_SCN_INVALID,
                             "%s: sample %lu (column %lu, row %lu): not a number in 0..maxval %lu", g->path,
                             (unsigned long)i, (unsigned long)(i % w), (unsigned long)(i / w), (unsigned long)maxval);
            }
            m->cell[i] = classify(m, v);
        }
        if (pgm_skip(g) != EOF) {
            return gfail(g->err, VP_SCN_INVALID,
                         "%s: wrong size: more data after the %lu x %lu image the header announces", g->path,
                         (unsigned long)w, (unsigned long)h);
        }
    }
    if (ferror(g->f)) {
        return gfail(g->err, VP_SCN_IO, "%s: read error", g->path);
    }
    return VP_SCN_OK;
}

void vp_gridmap_free(vp_gridmap_t *m)
{
    free(m->image);
    free(m->cell);
    memset(m, 0, sizeof *m);
}

vp_scn_status_t vp_gridmap_load(const char *yaml_path, vp_gridmap_t *m, vp_scn_error_t *err)
{
    FILE *f;
    char *text;
    size_t len, dir;
    int image_line;
    yaml_t *y;
    pgm_t g;
    vp_scn_status_t st;
    memset(m, 0, sizeof *m);
    err->status = VP_SCN_OK;
    err->msg[0] = '\0';
    f = fopen(yaml_path, "rb");
    if (f == NULL) {
        return gfail(err, VP_SCN_IO, "%s: cannot open: %s", yaml_path, strerror(errno));
    }
    text = malloc(VP_GRID_YAML_MAX + 1);
    y = calloc(1, sizeof *y);
    if (text == NULL || y == NULL) {
        fclose(f);
        free(text);
        free(y);
        return gfail(err, VP_SCN_NOMEM, "%s: out of memory", yaml_path);
    }
    len = fread(text, 1, VP_GRID_YAML_MAX + 1, f);
    if (ferror(f)) {
        st = gfail(err, VP_SCN_IO, "%s: cannot read: %s", yaml_path, strerror(errno));
    } else if (len > VP_GRID_YAML_MAX) {
        st = gfail(err, VP_SCN_INVALID, "%s: larger than %u bytes (not a map_server YAML file)", yaml_path,
                   VP_GRID_YAML_MAX);
    } else if (memchr(text, '\0', len) != NULL) {
        st = gfail(err, VP_SCN_INVALID, "%s: contains a NUL byte (not a YAML text file)", yaml_path);
    } else {
        text[len] = '\0';
        y->path = yaml_path;
        y->err = err;
        st = yaml_parse(y, text);
    }
    fclose(f);
    free(text);
    if (st != VP_SCN_OK) {
        free(y);
        return st;
    }
    m->resolution = y->resolution;
    m->origin_x = y->origin[0];
    m->origin_y = y->origin[1];
    m->negate = y->negate;
    m->occupied_thresh = y->occ;
    m->free_thresh = y->free_t;
    /* the image, relative to the YAML file's directory unless absolute */
    dir = 0;
    if (y->image[0] != '/') {
        const char *slash = strrchr(yaml_path, '/');
        dir = slash != NULL ? (size_t)(slash - yaml_path) + 1 : 0;
    }
    m->image = malloc(dir + strlen(y->image) + 1);
    if (m->image == NULL) {
        free(y);
        return gfail(err, VP_SCN_NOMEM, "%s: out of memory", yaml_path);
    }
    memcpy(m->image, yaml_path, dir);
    memcpy(m->image + dir, y->image, strlen(y->image) + 1);
    image_line = y->line[K_IMAGE];
    free(y);
    g.path = m->image;
    g.err = err;
    g.f = fopen(m->image, "rb");
    if (g.f == NULL) {
        st = gfail(err, VP_SCN_INVALID, "%s:%d: image: cannot open '%.300s': %s", yaml_path, image_line, m->image, strerror(errno));
        vp_gridmap_free(m);
        return st;
    }
    st = pgm_read(&g, m);
    fclose(g.f);
    if (st == VP_SCN_OK) {
        double ex = m->origin_x + m->width * m->resolution, ey = m->origin_y + m->height * m->resolution;
        if (!isfinite(ex) || !isfinite(ey) || !(ex > m->origin_x) || !(ey > m->origin_y)) {
            st = gfail(err, VP_SCN_INVALID, "%s: origin, resolution: the map's extent is not representable",
                       yaml_path);
        }
    }
    if (st != VP_SCN_OK) {
        vp_gridmap_free(m);
    }
    return st;
}

/* ---- command-line options -------------------------------------------------------------------- */

void vp_gridmap_args_init(vp_gridmap_args_t *g)
{
    memset(g, 0, sizeof *g);
    g->safety = VP_SCENARIO_DEFAULT_SAFETY;
    g->tolerance = VP_GRID_DEFAULT_TOLERANCE;
}

static bool opt_is(const char *arg, const char *name)
{
    size_t n = strlen(name);
    return strncmp(arg, name, n) == 0 && (arg[n] == '\0' || arg[n] == '=');
}

static bool parse_double_arg(const char *v, double *out)
{
    char *end = NULL;
    if (v[0] == '\0') {
        return false;
    }
    *out = strtod(v, &end);
    return end != NULL && *end == '\0' && isfinite(*out);
}

int vp_gridmap_option(int argc, char **argv, int *i, bool with_map, vp_gridmap_args_t *g, char *msg, size_t msg_max)
{
    static const char *const names[] = {"--map", "--start", "--goal", "--robot-radius", "--safety", "--tolerance"};
    const char *arg = argv[*i], *name = NULL, *v;
    size_t which = 0;
    if (strcmp(arg, "--unknown-free") == 0) {
        g->unknown_free = true;
        return 1;
    }
    for (size_t k = with_map ? 0 : 1; k < sizeof names / sizeof names[0]; k++) {
        if (opt_is(arg, names[k])) {
            name = names[k];
            which = k;
        }
    }
    if (name == NULL) {
        return 0;
    }
    if (arg[strlen(name)] == '=') {
        v = arg + strlen(name) + 1;
    } else if (*i + 1 >= argc) {
        snprintf(msg, msg_max, "vp_plan: %s: needs a value (see vp_plan --help)", name);
        return -1;
    } else {
        v = argv[++*i];
    }
    if (which == 0) {
        if (v[0] == '\0') {
            snprintf(msg, msg_max, "vp_plan: --map: needs a file name");
            return -1;
        }
        g->yaml = v;
    } else if (which <= 2) {
        char buf[128];
        char *comma;
        double x, y;
        if (strlen(v) >= sizeof buf || (comma = strchr(strcpy(buf, v), ',')) == NULL) {
            snprintf(msg, msg_max, "vp_plan: %s: must be X,Y in metres (got '%.64s')", name, v);
            return -1;
        }
        *comma = '\0';
        if (!parse_double_arg(buf, &x) || !parse_double_arg(comma + 1, &y)) {
            snprintf(msg, msg_max, "vp_plan: %s: must be X,Y in metres, finite numbers (got '%.64s')", name, v);
            return -1;
        }
        if (which == 1) {
            g->start = (vp_vec2_t){(vp_real)x, (vp_real)y};
            g->has_start = true;
        } else {
            g->goal = (vp_vec2_t){(vp_real)x, (vp_real)y};
            g->has_goal = true;
        }
    } else {
        double d;
        /* a radius or tolerance must stay a positive normal number of vp_real, as in a scenario file
         * (vp_scenario.c held_positive): map2scenario would write 1e-310 into a file the parser refuses */
        const double least = sizeof(vp_real) == sizeof(float) ? (double)FLT_MIN : DBL_MIN;
        if (!parse_double_arg(v, &d) || (which == 4 ? !(d >= 0.0) : !(d > 0.0))) {
            snprintf(msg, msg_max, "vp_plan: %s: must be a number of metres %s (got '%.64s')", name,
                     which == 4 ? ">= 0" : "> 0", v);
            return -1;
        }
        if (which != 4 && d < least) {
            snprintf(msg, msg_max, "vp_plan: %s: %.64s is below the least positive normal number of the planner's %s (%g)",
                     name, v, sizeof(vp_real) == sizeof(float) ? "float" : "double", least);
            return -1;
        }
        if (which == 3) {
            g->robot_radius = d;
            g->has_radius = true;
        } else if (which == 4) {
            g->safety = d;
        } else {
            g->tolerance = d;
        }
    }
    return 1;
}

/* ---- boundary pieces ------------------------------------------------------------------------- */

enum { F_BLOCKED = 1, F_BOUNDARY = 2, F_COVERED = 4 };

typedef struct {
    uint16_t w, h;
} shape_t;

/* Distance from point (px, py) to the square [x0, x1] x [y0, y1]. */
static double dist_box(double px, double py, double x0, double y0, double x1, double y1)
{
    double dx = px < x0 ? x0 - px : (px > x1 ? px - x1 : 0.0);
    double dy = py < y0 ? y0 - py : (py > y1 ? py - y1 : 0.0);
    return sqrt(dx * dx + dy * dy);
}

static vp_scn_status_t check_point(const vp_gridmap_t *m, const uint8_t *fl, const char *path, const char *field,
                                   vp_vec2_t q, double r, vp_scn_error_t *err)
{
    double res = m->resolution, qx = (double)q.x, qy = (double)q.y;
    double c0 = floor((qx - r - m->origin_x) / res), c1 = floor((qx + r - m->origin_x) / res);
    /* rows count down from the top: world y of row k is origin_y + (height - 1 - k) * res */
    double top = m->origin_y + m->height * res;
    double r0 = floor((top - (qy + r)) / res), r1 = floor((top - (qy - r)) / res);
    if (c0 < 0) {
        c0 = 0;
    }
    if (r0 < 0) {
        r0 = 0;
    }
    if (c1 > m->width - 1.0) {
        c1 = m->width - 1.0;
    }
    if (r1 > m->height - 1.0) {
        r1 = m->height - 1.0;
    }
    for (double rr = r0; rr <= r1; rr++) {
        for (double cc = c0; cc <= c1; cc++) {
            size_t idx = (size_t)rr * m->width + (size_t)cc;
            double x0 = m->origin_x + cc * res, y0 = m->origin_y + (m->height - 1 - rr) * res;
            if ((fl[idx] & F_BLOCKED) && dist_box(qx, qy, x0, y0, x0 + res, y0 + res) < r) {
                return gfail(err, VP_SCN_INVALID,
                             "%s: %s: [%.9g, %.9g] is closer than robot.radius %.9g to the %s cell at column %lu, row "
                             "%lu ([%.9g, %.9g]-[%.9g, %.9g])",
                             path, field, qx, qy, r,
                             m->cell[idx] == VP_CELL_OCCUPIED ? "occupied" : "unknown (treated as occupied)",
                             (unsigned long)cc, (unsigned long)rr, x0, y0, x0 + res, y0 + res);
            }
        }
    }
    return VP_SCN_OK;
}

/* Is the w x h rectangle with top-left cell (x, y) all blocked? right[] = run of blocked cells to the
 * right of each cell (capped). */
static bool rect_blocked(const uint16_t *right, uint32_t width, uint32_t x, uint32_t y, uint32_t w, uint32_t h)
{
    for (uint32_t k = 0; k < h; k++) {
        if (right[(size_t)(y + k) * width + x] < w) {
            return false;
        }
    }
    return true;
}

static uint32_t rect_boundary(const uint8_t *fl, uint32_t width, uint32_t x, uint32_t y, uint32_t w, uint32_t h)
{
    uint32_t n = 0;
    for (uint32_t k = 0; k < h; k++) {
        const uint8_t *row = fl + (size_t)(y + k) * width + x;
        for (uint32_t j = 0; j < w; j++) {
            n += (row[j] & (F_BOUNDARY | F_COVERED)) == F_BOUNDARY;
        }
    }
    return n;
}

static void piece_polygon(const vp_gridmap_t *m, uint32_t x, uint32_t y, uint32_t w, uint32_t h, vp_obstacle_t *ob)
{
    double res = m->resolution;
    double x0 = m->origin_x + x * res, x1 = m->origin_x + (x + w) * res;
    double y1 = m->origin_y + (double)(m->height - y) * res, y0 = m->origin_y + (double)(m->height - y - h) * res;
    memset(ob, 0, sizeof *ob);
    ob->shape = VP_SHAPE_POLYGON;
    ob->n_verts = 4;
    ob->verts[0] = (vp_vec2_t){(vp_real)x0, (vp_real)y0};
    ob->verts[1] = (vp_vec2_t){(vp_real)x1, (vp_real)y0};
    ob->verts[2] = (vp_vec2_t){(vp_real)x1, (vp_real)y1};
    ob->verts[3] = (vp_vec2_t){(vp_real)x0, (vp_real)y1};
}

vp_scn_status_t vp_gridmap_scenario(const vp_gridmap_args_t *g, vp_scenario_t *scn, vp_gridmap_stats_t *stats,
                                    vp_scn_error_t *err)
{
    vp_gridmap_t m;
    vp_gridmap_stats_t s;
    vp_scn_status_t st;
    uint8_t *fl = NULL;
    uint16_t *right = NULL;
    shape_t shapes[VP_GRID_PIECE_MAX_SIDE * VP_GRID_PIECE_MAX_SIDE];
    size_t n_shapes = 0, n, cap = 0;
    const char *path = g->yaml;
    uint32_t W, H;
    memset(scn, 0, sizeof *scn);
    memset(&s, 0, sizeof s);
    if ((st = vp_gridmap_load(path, &m, err)) != VP_SCN_OK) {
        return st;
    }
    if (!g->has_start || !g->has_goal || !g->has_radius) {
        st = gfail(err, VP_SCN_INVALID, "%s: %s: missing (required with a map)", path,
                   !g->has_start ? "--start" : (!g->has_goal ? "--goal" : "--robot-radius"));
        goto done;
    }
    W = m.width;
    H = m.height;
    n = (size_t)W * H;
    fl = malloc(n);
    right = malloc(n * sizeof *right);
    if (fl == NULL || right == NULL) {
        st = gfail(err, VP_SCN_NOMEM, "%s: out of memory for %lu cells", path, (unsigned long)n);
        goto done;
    }
    s.cells = n;
    for (size_t i = 0; i < n; i++) {
        bool blocked = m.cell[i] == VP_CELL_OCCUPIED || (m.cell[i] == VP_CELL_UNKNOWN && !g->unknown_free);
        s.occupied += m.cell[i] == VP_CELL_OCCUPIED;
        s.unknown += m.cell[i] == VP_CELL_UNKNOWN;
        fl[i] = blocked ? F_BLOCKED : 0;
    }
    for (uint32_t y = 0; y < H; y++) {
        uint16_t run = 0;
        for (uint32_t x = W; x-- > 0;) {
            size_t i = (size_t)y * W + x;
            run = (fl[i] & F_BLOCKED) ? (uint16_t)(run < VP_GRID_PIECE_MAX_SIDE ? run + 1 : run) : 0;
            right[i] = run;
            if (fl[i] & F_BLOCKED) {
                bool b = (x > 0 && !(fl[i - 1] & F_BLOCKED)) || (x + 1 < W && !(fl[i + 1] & F_BLOCKED)) ||
                         (y > 0 && !(fl[i - W] & F_BLOCKED)) || (y + 1 < H && !(fl[i + W] & F_BLOCKED));
                s.blocked++;
                if (b) {
                    fl[i] |= F_BOUNDARY;
                    s.boundary++;
                }
            }
        }
    }
    /* start and goal against every blocked cell, the planner's own checks come later */
    if ((st = check_point(&m, fl, path, "start", g->start, g->robot_radius, err)) != VP_SCN_OK ||
        (st = check_point(&m, fl, path, "goal", g->goal, g->robot_radius, err)) != VP_SCN_OK) {
        goto done;
    }
    /* the rectangles whose circumscribed circle stays within the tolerance */
    for (uint32_t w = 1; w <= VP_GRID_PIECE_MAX_SIDE; w++) {
        for (uint32_t h = 1; h <= VP_GRID_PIECE_MAX_SIDE; h++) {
            double a = w * m.resolution, b = h * m.resolution;
            double dev = 0.5 * sqrt(a * a + b * b) - 0.5 * (a < b ? a : b);
            if (dev <= g->tolerance * (1.0 + 1e-9)) {
                shapes[n_shapes].w = (uint16_t)w;
                shapes[n_shapes].h = (uint16_t)h;
                n_shapes++;
            }
        }
    }
    if (n_shapes == 0) {
        double a = m.resolution;
        st = gfail(err, VP_SCN_INVALID,
                   "%s: --tolerance %.9g m: smaller than what one cell's circumscribed circle exceeds the cell by "
                   "(%.9g m at resolution %.9g m)",
                   path, g->tolerance, 0.5 * sqrt(2.0 * a * a) - 0.5 * a, a);
        goto done;
    }
    scn->obst = malloc(VP_MAX_OBSTACLES * sizeof *scn->obst);
    if (scn->obst == NULL) {
        st = gfail(err, VP_SCN_NOMEM, "%s: out of memory for the obstacles", path);
        goto done;
    }
    cap = VP_MAX_OBSTACLES;
    /* greedy cover of the boundary cells in scan order: of the pieces (only blocked cells, any allowed
     * shape) that contain the first uncovered boundary cell, the one covering the most uncovered boundary
     * cells wins, the larger on a tie. Cells may be covered twice (pieces may overlap). */
    for (uint32_t y = 0; y < H; y++) {
        for (uint32_t x = 0; x < W; x++) {
            uint32_t bx = x, by = y, bw = 1, bh = 1, bscore = 0, barea = 0;
            if ((fl[(size_t)y * W + x] & (F_BOUNDARY | F_COVERED)) != F_BOUNDARY) {
                continue;
            }
            for (size_t k = 0; k < n_shapes; k++) {
                uint32_t w = shapes[k].w, h = shapes[k].h;
                for (uint32_t offy = 0; offy < h && offy <= y; offy++) {
                    uint32_t y0 = y - offy;
                    if (y0 + h > H) {
                        continue;
                    }
                    for (uint32_t off = 0; off < w && off <= x; off++) {
                        uint32_t x0 = x - off, sc;
                        if (x0 + w > W || !rect_blocked(right, W, x0, y0, w, h)) {
                            continue;
                        }
                        sc = rect_boundary(fl, W, x0, y0, w, h);
                        if (sc > bscore || (sc == bscore && w * h > barea)) {
                            bscore = sc;
                            barea = w * h;
                            bx = x0;
                            by = y0;
                            bw = w;
                            bh = h;
                        }
                    }
                }
            }
            for (uint32_t k = 0; k < bh; k++) {
                for (uint32_t j = 0; j < bw; j++) {
                    fl[(size_t)(by + k) * W + bx + j] |= F_COVERED;
                }
            }
            if (s.pieces < cap) {
                vp_obstacle_t *ob = &scn->obst[s.pieces];
                piece_polygon(&m, bx, by, bw, bh, ob);
                ob->id = (int32_t)(s.pieces + 1);
                if (vp_obstacle_check(ob) != VP_OK) {
                    st = gfail(err, VP_SCN_INVALID,
                               "%s: origin, resolution: the cell at column %lu, row %lu is not a valid polygon for "
                               "the planner (coordinates out of range?)",
                               path, (unsigned long)bx, (unsigned long)by);
                    goto done;
                }
            }
            s.pieces++;
        }
    }
    if (s.pieces > cap) {
        st = gfail(err, VP_SCN_CAPACITY,
                   "%s: the boundary of the %lu blocked cells needs %lu obstacles at tolerance %.9g m, more than the "
                   "planner's capacity VP_MAX_OBSTACLES = %d (a larger --tolerance gives fewer, larger pieces)",
                   path, (unsigned long)s.blocked, (unsigned long)s.pieces, g->tolerance, VP_MAX_OBSTACLES);
        goto done;
    }
    scn->n_obst = s.pieces;
    {
        const char *base = strrchr(path, '/');
        size_t bl;
        base = base != NULL ? base + 1 : path;
        bl = strlen(base);
        if (bl > 5 && strcmp(base + bl - 5, ".yaml") == 0) {
            bl -= 5;
        } else if (bl > 4 && strcmp(base + bl - 4, ".yml") == 0) {
            bl -= 4;
        }
        scn->name = malloc(bl + 1);
        if (scn->name == NULL) {
            st = gfail(err, VP_SCN_NOMEM, "%s: out of memory", path);
            goto done;
        }
        memcpy(scn->name, base, bl);
        scn->name[bl] = '\0';
    }
    scn->ws_min = (vp_vec2_t){(vp_real)m.origin_x, (vp_real)m.origin_y};
    scn->ws_max = (vp_vec2_t){(vp_real)(m.origin_x + W * m.resolution), (vp_real)(m.origin_y + H * m.resolution)};
    scn->robot_radius = (vp_real)g->robot_radius;
    scn->safety = (vp_real)g->safety;
    scn->speed = (vp_real)VP_SCENARIO_DEFAULT_SPEED;
    scn->sensor_range = (vp_real)VP_SCENARIO_DEFAULT_RANGE;
    scn->sensor_fov_deg = (vp_real)VP_SCENARIO_DEFAULT_FOV_DEG;
    scn->start = g->start;
    scn->goal = g->goal;
    /* the cover model at the import's tolerance: each piece already lies within it of its cells, so the
     * planner keeps it as one circle (a planner at another tolerance would cut the pieces again) */
    scn->model = VP_SCN_MODEL_COVER;
    scn->tolerance = (vp_real)g->tolerance;
    st = VP_SCN_OK;

done:
    if (stats != NULL) {
        *stats = s;
    }
    free(fl);
    free(right);
    vp_gridmap_free(&m);
    if (st != VP_SCN_OK) {
        vp_scenario_free(scn);
    }
    return st;
}

/* ---- scenario output ------------------------------------------------------------------------- */

int vp_gridmap_write_scenario(FILE *f, const vp_scenario_t *scn)
{
    fprintf(f, "{\n  \"format\": \"%s\",\n  \"name\": ", VP_SCENARIO_FORMAT);
    vp_json_string(f, scn->name);
    fputs(",\n  \"workspace\": {\"min\": ", f);
    vp_json_point(f, scn->ws_min);
    fputs(", \"max\": ", f);
    vp_json_point(f, scn->ws_max);
    fputs("},\n  \"robot\": {\"radius\": ", f);
    vp_json_number(f, (double)scn->robot_radius);
    fputs(", \"safety\": ", f);
    vp_json_number(f, (double)scn->safety);
    fputs("},\n  \"model\": {\"obstacles\": \"", f);
    fputs(scn->model == VP_SCN_MODEL_CIRCUMSCRIBED ? "circumscribed" : "cover", f);
    fputs("\", \"tolerance\": ", f);
    vp_json_number(f, scn->tolerance > (vp_real)0.0 ? (double)scn->tolerance : VP_SCENARIO_DEFAULT_TOLERANCE);
    fputs("},\n  \"start\": ", f);
    vp_json_point(f, scn->start);
    fputs(",\n  \"goal\": ", f);
    vp_json_point(f, scn->goal);
    fputs(",\n  \"obstacles\": [", f);
    for (size_t i = 0; i < scn->n_obst; i++) {
        const vp_obstacle_t *ob = &scn->obst[i];
        fprintf(f, "%s\n    {\"id\": %ld, \"polygon\": [", i > 0 ? "," : "", (long)ob->id);
        for (unsigned k = 0; k < ob->n_verts; k++) {
            if (k > 0) {
                fputs(", ", f);
            }
            vp_json_point(f, ob->verts[k]);
        }
        fputs("]}", f);
    }
    fputs(scn->n_obst > 0 ? "\n  ]\n}\n" : "]\n}\n", f);
    return ferror(f) ? -1 : 0;
}
