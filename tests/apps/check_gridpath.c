/*
 * check_gridpath — independent check of a vp_plan path on an occupancy-grid map, against the CELLS.
 *
 *   check_gridpath status OUT.json STATUS
 *   check_gridpath path MAP.yaml OUT.json --clearance C [--radius R] --start X,Y --goal X,Y [--unknown-free]
 *   check_gridpath pieces MAP.yaml SCENARIO.json TOLERANCE [--unknown-free]
 *
 * Reads the map by itself (its own reading of the map_server YAML keys and of PGM P5/P2, 8 or 16 bit;
 * nothing from lib/ or apps/common/), classifies the cells with the trinary rule, and checks that the
 * path starts at start, ends at goal, stays R (the robot radius; default C) inside the map's extent,
 * and that every segment keeps at
 * least C (minus 1e-6 m for the 9-digit output) from every blocked cell square, by the exact distance
 * between a segment and an axis-aligned square.
 * `pieces` checks a map2scenario output: every obstacle is an axis-aligned rectangle on the cell grid,
 * made only of blocked cells, whose circumscribed circle exceeds it by at most TOLERANCE; and every
 * blocked cell with a free 4-neighbour is in one of them.
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EPS 1e-6

/* Every block the checker allocates lives until the process ends; they are released at exit (so that
 * LeakSanitizer, in the asan preset, sees no leak whichever early return a check takes). */
static void *g_blocks[16];
static cJSON *g_docs[4];
static int g_nblocks, g_ndocs;

static void release_all(void)
{
    while (g_nblocks > 0) {
        free(g_blocks[--g_nblocks]);
    }
    while (g_ndocs > 0) {
        cJSON_Delete(g_docs[--g_ndocs]);
    }
}

static void *keep(void *b)
{
    if (b != NULL && g_nblocks < (int)(sizeof g_blocks / sizeof g_blocks[0])) {
        g_blocks[g_nblocks++] = b;
    }
    return b;
}

static cJSON *keep_doc(cJSON *d)
{
    if (d != NULL && g_ndocs < (int)(sizeof g_docs / sizeof g_docs[0])) {
        g_docs[g_ndocs++] = d;
    }
    return d;
}

static int fail(const char *fmt, const char *a)
{
    fprintf(stderr, "check_gridpath: ");
    fprintf(stderr, fmt, a);
    fputc('\n', stderr);
    return 1;
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (f == NULL || fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        if (f) {
            fclose(f);
        }
        return NULL;
    }
    buf = keep(malloc((size_t)n + 1));
    if (buf == NULL || fread(buf, 1, (size_t)n, f) != (size_t)n) {
        fclose(f);
        return NULL; /* buf (if any) is released at exit */
    }
    fclose(f);
    buf[n] = '\0';
    *len = (size_t)n;
    return buf;
}

typedef struct {
    int w, h;
    double res, ox, oy;
    unsigned char *blocked;
} grid_t;

/* skip blanks and comments in a PGM header/body */
static size_t skip(const char *s, size_t i, size_t n)
{
    while (i < n) {
        if (s[i] == '#') {
            while (i < n && s[i] != '\n') {
                i++;
            }
        } else if (s[i] == ' ' || s[i] == '\n' || s[i] == '\r' || s[i] == '\t') {
            i++;
        } else {
            break;
        }
    }
    return i;
}

static size_t number(const char *s, size_t i, size_t n, long *v)
{
    *v = 0;
    i = skip(s, i, n);
    while (i < n && s[i] >= '0' && s[i] <= '9') {
        *v = *v * 10 + (s[i++] - '0');
    }
    return i;
}

static int load_grid(const char *yaml, bool unknown_free, grid_t *g)
{
    size_t len, plen;
    char *y = slurp(yaml, &len), *line, *image = NULL, *pgm, pgm_path[2048];
    double occ = -1, fr = -1;
    int negate = 0;
    long w, h, maxval;
    size_t i;
    if (y == NULL) {
        return fail("cannot read %s", yaml);
    }
    g->res = -1;
    for (line = strtok(y, "\n"); line != NULL; line = strtok(NULL, "\n")) {
        char *colon = strchr(line, ':');
        if (line[0] == '#' || colon == NULL) {
            continue;
        }
        *colon = '\0';
        colon++;
        while (*colon == ' ') {
            colon++;
        }
        if (strcmp(line, "image") == 0) {
            image = colon;
        } else if (strcmp(line, "resolution") == 0) {
            g->res = atof(colon);
        } else if (strcmp(line, "origin") == 0) {
            if (sscanf(colon, "[%lf , %lf", &g->ox, &g->oy) != 2) {
                return fail("bad origin in %s", yaml);
            }
        } else if (strcmp(line, "negate") == 0) {
            negate = atoi(colon);
        } else if (strcmp(line, "occupied_thresh") == 0) {
            occ = atof(colon);
        } else if (strcmp(line, "free_thresh") == 0) {
            fr = atof(colon);
        }
    }
    if (image == NULL || g->res <= 0 || occ < 0 || fr < 0) {
        return fail("incomplete map %s", yaml);
    }
    {
        const char *slash = strrchr(yaml, '/');
        int d = slash ? (int)(slash - yaml) + 1 : 0;
        snprintf(pgm_path, sizeof pgm_path, "%.*s%s", d, yaml, image);
    }
    pgm = slurp(pgm_path, &plen);
    if (pgm == NULL || plen < 3 || pgm[0] != 'P' || (pgm[1] != '5' && pgm[1] != '2')) {
        return fail("cannot read the PGM %s", pgm_path);
    }
    i = number(pgm, 2, plen, &w);
    i = number(pgm, i, plen, &h);
    i = number(pgm, i, plen, &maxval);
    if (w <= 0 || h <= 0 || maxval <= 0) {
        return fail("bad PGM header in %s", pgm_path);
    }
    i++; /* one blank after maxval */
    g->w = (int)w;
    g->h = (int)h;
    g->blocked = keep(malloc((size_t)(w * h)));
    for (long k = 0; k < w * h; k++) {
        long v;
        double p;
        if (pgm[1] == '2') {
            i = number(pgm, i, plen, &v);
        } else if (maxval > 255) {
            v = ((unsigned char)pgm[i] << 8) | (unsigned char)pgm[i + 1];
            i += 2;
        } else {
            v = (unsigned char)pgm[i++];
        }
        if (i > plen) {
            return fail("PGM %s too short", pgm_path);
        }
        p = negate ? (double)v / maxval : (double)(maxval - v) / maxval;
        g->blocked[k] = p > occ || (!(p < fr) && !unknown_free);
    }
    /* pgm is released at exit with the other blocks */
    /* y is not freed: image points into it (a test program) */
    return 0;
}

/* distance from p to the square [x0, x1] x [y0, y1] */
static double pt_box(double px, double py, double x0, double y0, double x1, double y1)
{
    double dx = fmax(fmax(x0 - px, 0.0), px - x1), dy = fmax(fmax(y0 - py, 0.0), py - y1);
    return sqrt(dx * dx + dy * dy);
}

static double pt_seg(double px, double py, double ax, double ay, double bx, double by)
{
    double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy, t = 0.0;
    if (l2 > 0) {
        t = ((px - ax) * dx + (py - ay) * dy) / l2;
        t = t < 0 ? 0 : (t > 1 ? 1 : t);
    }
    return hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/* does segment a-b meet the square? (Liang-Barsky clipping) */
static bool seg_hits_box(double ax, double ay, double bx, double by, double x0, double y0, double x1, double y1)
{
    double t0 = 0, t1 = 1, d[2] = {bx - ax, by - ay}, lo[2] = {x0 - ax, y0 - ay}, hi[2] = {x1 - ax, y1 - ay};
    for (int k = 0; k < 2; k++) {
        if (d[k] == 0) {
            if (lo[k] > 0 || hi[k] < 0) {
                return false;
            }
        } else {
            double ta = lo[k] / d[k], tb = hi[k] / d[k];
            if (ta > tb) {
                double t = ta;
                ta = tb;
                tb = t;
            }
            t0 = fmax(t0, ta);
            t1 = fmin(t1, tb);
            if (t0 > t1) {
                return false;
            }
        }
    }
    return true;
}

static double seg_box(double ax, double ay, double bx, double by, double x0, double y0, double x1, double y1)
{
    double d;
    if (seg_hits_box(ax, ay, bx, by, x0, y0, x1, y1)) {
        return 0.0;
    }
    d = fmin(pt_box(ax, ay, x0, y0, x1, y1), pt_box(bx, by, x0, y0, x1, y1));
    d = fmin(d, pt_seg(x0, y0, ax, ay, bx, by));
    d = fmin(d, pt_seg(x1, y0, ax, ay, bx, by));
    d = fmin(d, pt_seg(x0, y1, ax, ay, bx, by));
    return fmin(d, pt_seg(x1, y1, ax, ay, bx, by));
}

/* least distance from segment a-b to a blocked cell, among the cells within reach + 1 cell of it */
static double seg_clearance(const grid_t *g, double ax, double ay, double bx, double by, double reach, int *cc, int *cr)
{
    double best = INFINITY, top = g->oy + g->h * g->res;
    int c0 = (int)floor((fmin(ax, bx) - reach - g->ox) / g->res) - 1;
    int c1 = (int)floor((fmax(ax, bx) + reach - g->ox) / g->res) + 1;
    c0 = c0 < 0 ? 0 : c0;
    c1 = c1 >= g->w ? g->w - 1 : c1;
    for (int c = c0; c <= c1; c++) {
        double x0 = g->ox + c * g->res, x1 = x0 + g->res, ylo, yhi;
        /* the part of the segment over this column, widened by reach */
        double ta = 0, tb = 1, dx = bx - ax;
        if (dx != 0) {
            ta = (x0 - reach - ax) / dx;
            tb = (x1 + reach - ax) / dx;
            if (ta > tb) {
                double t = ta;
                ta = tb;
                tb = t;
            }
            ta = fmax(ta, 0.0);
            tb = fmin(tb, 1.0);
            if (ta > tb) {
                continue;
            }
        }
        ylo = fmin(ay + ta * (by - ay), ay + tb * (by - ay)) - reach;
        yhi = fmax(ay + ta * (by - ay), ay + tb * (by - ay)) + reach;
        {
            int r0 = (int)floor((top - yhi) / g->res) - 1, r1 = (int)floor((top - ylo) / g->res) + 1;
            r0 = r0 < 0 ? 0 : r0;
            r1 = r1 >= g->h ? g->h - 1 : r1;
            for (int r = r0; r <= r1; r++) {
                if (g->blocked[(size_t)r * g->w + c]) {
                    double y0 = g->oy + (g->h - 1 - r) * g->res;
                    double d = seg_box(ax, ay, bx, by, x0, y0, x1, y0 + g->res);
                    if (d < best) {
                        best = d;
                        *cc = c;
                        *cr = r;
                    }
                }
            }
        }
    }
    return best;
}

static int check_pieces(const char *yaml, const char *scenario, double tol, bool unknown_free)
{
    grid_t g;
    size_t len;
    char *text;
    cJSON *root, *obst, *ob;
    unsigned char *cov;
    double top;
    long n = 0, boundary = 0;
    if (load_grid(yaml, unknown_free, &g) != 0) {
        return 1;
    }
    top = g.oy + g.h * g.res;
    cov = keep(calloc((size_t)g.w * g.h, 1));
    text = slurp(scenario, &len);
    root = text ? keep_doc(cJSON_Parse(text)) : NULL;
    obst = root ? cJSON_GetObjectItemCaseSensitive(root, "obstacles") : NULL;
    if (cov == NULL || !cJSON_IsArray(obst)) {
        return fail("no obstacles in %s", scenario);
    }
    cJSON_ArrayForEach(ob, obst)
    {
        cJSON *poly = cJSON_GetObjectItemCaseSensitive(ob, "polygon"), *v;
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, w, h, c[4];
        long k[4];
        if (!cJSON_IsArray(poly) || cJSON_GetArraySize(poly) != 4) {
            return fail("obstacle %s is not a 4-vertex polygon", cJSON_PrintUnformatted(ob));
        }
        cJSON_ArrayForEach(v, poly)
        {
            double x = cJSON_GetArrayItem(v, 0)->valuedouble, y = cJSON_GetArrayItem(v, 1)->valuedouble;
            x0 = fmin(x0, x);
            x1 = fmax(x1, x);
            y0 = fmin(y0, y);
            y1 = fmax(y1, y);
        }
        cJSON_ArrayForEach(v, poly)
        {
            double x = cJSON_GetArrayItem(v, 0)->valuedouble, y = cJSON_GetArrayItem(v, 1)->valuedouble;
            if ((x != x0 && x != x1) || (y != y0 && y != y1)) {
                return fail("obstacle %s is not an axis-aligned rectangle", cJSON_PrintUnformatted(ob));
            }
        }
        w = x1 - x0;
        h = y1 - y0;
        if (0.5 * hypot(w, h) - 0.5 * fmin(w, h) > tol * (1 + 1e-6)) {
            return fail("obstacle %s: its circumscribed circle exceeds it by more than the tolerance",
                        cJSON_PrintUnformatted(ob));
        }
        c[0] = (x0 - g.ox) / g.res;
        c[1] = (x1 - g.ox) / g.res;
        c[2] = (top - y1) / g.res;
        c[3] = (top - y0) / g.res;
        for (int i = 0; i < 4; i++) {
            k[i] = lround(c[i]);
            if (fabs(c[i] - (double)k[i]) > 1e-6) {
                return fail("obstacle %s is not on the cell grid", cJSON_PrintUnformatted(ob));
            }
        }
        if (k[0] < 0 || k[1] > g.w || k[2] < 0 || k[3] > g.h || k[0] >= k[1] || k[2] >= k[3]) {
            return fail("obstacle %s is outside the map", cJSON_PrintUnformatted(ob));
        }
        for (long r = k[2]; r < k[3]; r++) {
            for (long col = k[0]; col < k[1]; col++) {
                if (!g.blocked[r * g.w + col]) {
                    return fail("obstacle %s covers a free cell", cJSON_PrintUnformatted(ob));
                }
                cov[r * g.w + col] = 1;
            }
        }
        n++;
    }
    for (int r = 0; r < g.h; r++) {
        for (int col = 0; col < g.w; col++) {
            size_t i = (size_t)r * g.w + col;
            bool b = g.blocked[i] && ((col > 0 && !g.blocked[i - 1]) || (col + 1 < g.w && !g.blocked[i + 1]) ||
                                      (r > 0 && !g.blocked[i - g.w]) || (r + 1 < g.h && !g.blocked[i + g.w]));
            if (b) {
                boundary++;
                if (!cov[i]) {
                    fprintf(stderr, "check_gridpath: the boundary cell at column %d, row %d is in no obstacle\n", col,
                            r);
                    return 1;
                }
            }
        }
    }
    printf("check_gridpath: %ld rectangles cover all %ld boundary cells, only blocked cells, within tolerance %g\n",
           n, boundary, tol);
    return 0;
}

static bool parse_xy(const char *s, double *x, double *y)
{
    return sscanf(s, "%lf,%lf", x, y) == 2;
}

int main(int argc, char **argv)
{
    size_t len;
    char *text;
    cJSON *root, *path, *st;
    grid_t g;
    double clearance = -1, radius = -1, sx = NAN, sy = NAN, gx = NAN, gy = NAN, least = INFINITY;
    bool unknown_free = false;
    int n;
    atexit(release_all);
    if (argc == 4 && strcmp(argv[1], "status") == 0) {
        text = slurp(argv[2], &len);
        root = text ? keep_doc(cJSON_Parse(text)) : NULL;
        st = root ? cJSON_GetObjectItemCaseSensitive(root, "status") : NULL;
        if (!cJSON_IsString(st) || strcmp(st->valuestring, argv[3]) != 0 || strchr(text, '\n') != text + len - 1) {
            return fail("stdout is not one JSON line with status %s", argv[3]);
        }
        return 0;
    }
    if ((argc == 5 || argc == 6) && strcmp(argv[1], "pieces") == 0) {
        return check_pieces(argv[2], argv[3], atof(argv[4]), argc == 6 && strcmp(argv[5], "--unknown-free") == 0);
    }
    if (argc < 4 || strcmp(argv[1], "path") != 0) {
        fprintf(stderr, "usage: check_gridpath status OUT S | path MAP.yaml OUT.json --clearance C --start X,Y "
                        "--goal X,Y [--unknown-free]\n");
        return 2;
    }
    for (int i = 4; i < argc; i++) {
        if (strcmp(argv[i], "--radius") == 0 && i + 1 < argc) {
            radius = atof(argv[++i]);
        } else if (strcmp(argv[i], "--clearance") == 0 && i + 1 < argc) {
            clearance = atof(argv[++i]);
        } else if (strcmp(argv[i], "--start") == 0 && i + 1 < argc && parse_xy(argv[i + 1], &sx, &sy)) {
            i++;
        } else if (strcmp(argv[i], "--goal") == 0 && i + 1 < argc && parse_xy(argv[i + 1], &gx, &gy)) {
            i++;
        } else if (strcmp(argv[i], "--unknown-free") == 0) {
            unknown_free = true;
        } else {
            return fail("bad argument %s", argv[i]);
        }
    }
    if (!(clearance > 0) || isnan(sx) || isnan(gx)) {
        return fail("%s", "--clearance, --start and --goal are required");
    }
    if (radius < 0) {
        radius = clearance;
    }
    if (load_grid(argv[2], unknown_free, &g) != 0) {
        return 1;
    }
    text = slurp(argv[3], &len);
    root = text ? keep_doc(cJSON_Parse(text)) : NULL;
    path = root ? cJSON_GetObjectItemCaseSensitive(root, "path") : NULL;
    if (!cJSON_IsArray(path) || (n = cJSON_GetArraySize(path)) < 1) {
        return fail("no path in %s", argv[3]);
    }
    {
        double *px = keep(malloc(sizeof(double) * (size_t)n)), *py = keep(malloc(sizeof(double) * (size_t)n));
        double ex = g.ox + g.w * g.res, ey = g.oy + g.h * g.res;
        for (int k = 0; k < n; k++) {
            cJSON *p = cJSON_GetArrayItem(path, k);
            if (!cJSON_IsArray(p) || cJSON_GetArraySize(p) != 2 || !cJSON_IsNumber(cJSON_GetArrayItem(p, 0)) ||
                !cJSON_IsNumber(cJSON_GetArrayItem(p, 1))) {
                return fail("bad path point in %s", argv[3]);
            }
            px[k] = cJSON_GetArrayItem(p, 0)->valuedouble;
            py[k] = cJSON_GetArrayItem(p, 1)->valuedouble;
            if (px[k] < g.ox + radius - EPS || px[k] > ex - radius + EPS || py[k] < g.oy + radius - EPS ||
                py[k] > ey - radius + EPS) {
                fprintf(stderr, "check_gridpath: point %d [%.9g, %.9g] is closer than %g to the map's edge\n", k,
                        px[k], py[k], radius);
                return 1;
            }
        }
        if (hypot(px[0] - sx, py[0] - sy) > EPS || hypot(px[n - 1] - gx, py[n - 1] - gy) > EPS) {
            return fail("%s", "the path does not run from start to goal");
        }
        for (int k = 0; k < n; k++) {
            int b = k + 1 < n ? k + 1 : k, cc = -1, cr = -1;
            double d = seg_clearance(&g, px[k], py[k], px[b], py[b], clearance, &cc, &cr);
            least = fmin(least, d);
            if (d < clearance - EPS) {
                fprintf(stderr,
                        "check_gridpath: segment %d [%.9g, %.9g]-[%.9g, %.9g] is %.9g from the blocked cell at column "
                        "%d, row %d (needs %g)\n",
                        k, px[k], py[k], px[b], py[b], d, cc, cr, clearance);
                return 1;
            }
        }
        if (isinf(least)) {
            printf("check_gridpath: %d points, no blocked cell within %g of the path\n", n, clearance);
        } else {
            printf("check_gridpath: %d points, least distance to a blocked cell %.6g (needs %g)\n", n, least, clearance);
        }
    }
    return 0;
}
