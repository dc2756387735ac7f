/*
 * vp_bench — measure the planner on seeded random maps and print one JSON object.
 *
 *   vp_bench [--sizes N,N,...] [--seed S] [--queries Q] [--diagram power|voronoi|both]
 *            [--updates R] [--write-scenario N FILE]
 *
 * For every size N (default 100,1000,10000): one random map of N obstacles (circles and convex
 * polygons, radius 0.1-0.5 m, workspace sized for constant density), the same map for every diagram
 * mode. Figures: build time, roadmap size, and over Q random free start/goal pairs the plan time with
 * each Dijkstra, both evaluation counters, the path length before and after the shortcut pass (the
 * shortcut path, asked for by name), and of the exact shortest path (--path shortest, the default) its
 * median and largest plan time, its length over the shortcut path's and its fallbacks, and its median
 * CPU time (plan_cpu_ms_shortest_median: the thread's CPU time, which leaves out waiting for a core on a
 * loaded machine). The other times are wall-clock medians of this run on this machine
 * (CLOCK_MONOTONIC); the counters are exact.
 * local_updates (each diagram mode): on the same maps, the median time of a full build (5 runs) and of one
 * local add and one local remove (R random circles, each added then removed), their ratio to the
 * build, and whether the updated map is identical to a full build from its obstacles (checked after
 * the first adds and after removing 20 of the map's own obstacles).
 * --write-scenario writes the map of size N as a voroplan-scenario/1 file instead (used by the
 * 10,000-obstacle CLI test) and exits.
 * cold_warm (first): on the first size and mode, before anything else in the process touches the
 * planner, the cold build and plan (the first in the process: page faults of the static planner
 * included) against warm ones (median of 5 builds / of the plans after the first), and the resident
 * memory (VmRSS, VmHWM of /proc/self/status) after them. Every run also reports VmRSS/VmHWM after it.
 * For a cold figure at another size, run --sizes N alone (one process per size).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "voroplan/voroplan.h"

static vp_planner_t g_planner;
static vp_path_t g_path;

/* ---- random maps ------------------------------------------------------------------------------- */

static uint64_t g_rng;

static uint64_t rnd(void)
{
    uint64_t z = (g_rng += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double uni(double lo, double hi)
{
    return lo + (hi - lo) * ((double)(rnd() >> 11) * (1.0 / 9007199254740992.0));
}

typedef struct {
    double side;
    size_t n;
    vp_obstacle_t *ob;
} map_t;

static void make_map(map_t *m, size_t n, uint64_t seed)
{
    size_t i;
    g_rng = seed ^ (uint64_t)n * 0x100000001B3ull;
    m->n = n;
    m->side = 3.0 * sqrt((double)n) + 4.0; /* about 9 m^2 per obstacle */
    m->ob = calloc(n ? n : 1, sizeof(vp_obstacle_t));
    if (m->ob == NULL) {
        fprintf(stderr, "vp_bench: out of memory\n");
        exit(1);
    }
    for (i = 0; i < n; ++i) {
        vp_obstacle_t *ob = &m->ob[i];
        double x = uni(1.0, m->side - 1.0), y = uni(1.0, m->side - 1.0), r = uni(0.1, 0.5);
        ob->id = (int32_t)(i + 1);
        if (rnd() % 3 == 0) {
            int k, nv = 3 + (int)(rnd() % 4);
            double a0 = uni(0.0, 6.283185307179586);
            ob->shape = VP_SHAPE_POLYGON;
            ob->n_verts = (uint8_t)nv;
            for (k = 0; k < nv; ++k) {
                double a = a0 + 6.283185307179586 * k / nv;
                ob->verts[k].x = (vp_real)(x + r * cos(a));
                ob->verts[k].y = (vp_real)(y + r * sin(a));
            }
        } else {
            ob->shape = VP_SHAPE_CIRCLE;
            ob->circle.c.x = (vp_real)x;
            ob->circle.c.y = (vp_real)y;
            ob->circle.r = (vp_real)r;
        }
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* This thread's CPU time (CLOCK_THREAD_CPUTIME_ID): on a loaded machine it leaves out the time the
 * thread waited for a core, which the wall clock counts. */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

static double median(double *v, int n)
{
    if (n <= 0) {
        return 0.0;
    }
    qsort(v, (size_t)n, sizeof(double), cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void cfg_for(const map_t *m, vp_diagram_t d, vp_planner_cfg_t *cfg)
{
    vp_planner_cfg_default(cfg);
    cfg->ws_min.x = 0;
    cfg->ws_min.y = 0;
    cfg->ws_max.x = (vp_real)m->side;
    cfg->ws_max.y = (vp_real)m->side;
    cfg->robot_radius = (vp_real)0.2;
    cfg->safety = (vp_real)0.05;
    cfg->diagram = d;
}

static int load(const map_t *m, vp_diagram_t d)
{
    vp_planner_cfg_t cfg;
    size_t i;
    cfg_for(m, d, &cfg);
    if (vp_planner_init(&g_planner, &cfg) != VP_OK) {
        return -1;
    }
    for (i = 0; i < m->n; ++i) {
        vp_err_t e = vp_planner_add_obstacle(&g_planner, &m->ob[i]);
        if (e != VP_OK) {
            fprintf(stderr, "vp_bench: obstacle %zu: %s\n", i, vp_strerror(e));
            return -1;
        }
    }
    return 0;
}

static vp_vec2_t free_point(const map_t *m)
{
    int tries;
    vp_vec2_t q;
    q.x = q.y = 0;
    for (tries = 0; tries < 100000; ++tries) {
        q.x = (vp_real)uni(0.3, m->side - 0.3);
        q.y = (vp_real)uni(0.3, m->side - 0.3);
        if (vp_planner_check_position(&g_planner, q, NULL) == VP_OK) {
            vp_idx_t g;
            int inside = 0;
            for (g = 0; g < g_planner.n_gen && !inside; ++g) {
                double dx = (double)q.x - (double)g_planner.gen[g].c.c.x, dy = (double)q.y - (double)g_planner.gen[g].c.c.y;
                inside = dx * dx + dy * dy < (double)g_planner.gen[g].c.r * (double)g_planner.gen[g].c.r;
            }
            if (!inside) {
                return q;
            }
        }
    }
    return q;
}

/* ---- memory and cold/warm ---------------------------------------------------------------------- */

/* VmRSS and VmHWM of this process in KiB (-1 where /proc/self/status does not say). */
static void rss_kib(long *rss, long *hwm)
{
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    *rss = *hwm = -1;
    if (f == NULL) {
        return;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "VmRSS:", 6) == 0) {
            *rss = strtol(line + 6, NULL, 10);
        } else if (strncmp(line, "VmHWM:", 6) == 0) {
            *hwm = strtol(line + 6, NULL, 10);
        }
    }
    fclose(f);
}

static void print_rss(const char *prefix)
{
    long rss, hwm;
    rss_kib(&rss, &hwm);
    printf("\"%srss_kib\":%ld,\"%shwm_kib\":%ld", prefix, rss, prefix, hwm);
}

/* The first build and plan of the process (cold) against warm ones, on map m in mode d. Must run before
 * anything else uses g_planner. */
static void bench_cold_warm(const map_t *m, vp_diagram_t d, int queries)
{
    double t0, cold_build, cold_plan = 0.0, tb[5], *tp;
    int r, n_p = 0, q;
    vp_err_t e;
    long rss0, hwm0;
    rss_kib(&rss0, &hwm0);
    if (load(m, d) != 0) {
        exit(1);
    }
    t0 = now_s();
    e = vp_planner_build(&g_planner);
    cold_build = now_s() - t0;
    for (r = 0; r < 5 && e == VP_OK; ++r) {
        t0 = now_s();
        e = vp_planner_build(&g_planner);
        tb[r] = now_s() - t0;
    }
    printf("\n    {\"obstacles\":%zu,\"diagram\":\"%s\",\"build_status\":\"%s\",\"rss_kib_before\":%ld,", m->n,
           d == VP_DIAGRAM_POWER ? "power" : "voronoi", vp_strerror(e), rss0);
    if (e != VP_OK) {
        printf("\"cold_build_ms\":%.3f}", 1e3 * cold_build);
        return;
    }
    tp = calloc((size_t)queries + 1, sizeof(double));
    if (tp == NULL) {
        exit(1);
    }
    g_rng = 4242 + (uint64_t)m->n;
    for (q = 0; q <= queries; ++q) {
        vp_vec2_t s = free_point(m), g = free_point(m);
        vp_plan_opts_t o;
        double t;
        vp_plan_opts_default(&o);
        o.path = VP_PATH_SHORTCUT; /* the roadmap path, as before shortest became the default */
        t0 = now_s();
        e = vp_planner_plan(&g_planner, s, g, &o, &g_path);
        t = now_s() - t0;
        if (q == 0) {
            cold_plan = t; /* the first plan of the process, whatever it returned */
        } else if (e == VP_OK || e == VP_ERR_NO_PATH) {
            tp[n_p++] = t;
        }
    }
    printf("\"cold_build_ms\":%.3f,\"warm_build_ms_median\":%.3f,\"cold_over_warm_build\":%.2f,"
           "\"cold_plan_ms\":%.4f,\"warm_plan_ms_median\":%.4f,\"warm_plans\":%d,",
           1e3 * cold_build, 1e3 * median(tb, 5), cold_build / median(tb, 5), 1e3 * cold_plan, 1e3 * median(tp, n_p),
           n_p);
    print_rss("");
    printf("}");
    free(tp);
}

/* ---- one size, one mode ------------------------------------------------------------------------- */

static void bench(const map_t *m, vp_diagram_t d, int queries, int first)
{
    double t0, c0, t_build, *t_imp, *t_cls, *t_sp, *c_sp;
    double sum_raw = 0, sum_len = 0, sum_sp = 0, worst_sp = 0, max_sp = 0;
    uint64_t ev_c = 0, ev_i = 0, pts = 0;
    int q, ok = 0, no_path = 0, n_t = 0, sp_other = 0;
    vp_err_t e;
    if (load(m, d) != 0) {
        exit(1);
    }
    t0 = now_s();
    e = vp_planner_build(&g_planner);
    t_build = now_s() - t0;
    printf("%s\n    {\"obstacles\":%zu,\"diagram\":\"%s\",\"side_m\":%.1f,\"build_status\":\"%s\",\"build_ms\":%.3f,", first ? "" : ",",
           m->n, d == VP_DIAGRAM_POWER ? "power" : "voronoi", m->side, vp_strerror(e), 1e3 * t_build);
    if (e != VP_OK) {
        printf("\"queries\":0}");
        return;
    }
    printf("\"generators\":%u,\"active_generators\":%u,\"roadmap_points\":%u,\"roadmap_edges\":%u,",
           (unsigned)g_planner.n_gen, (unsigned)g_planner.tri.n_active, (unsigned)g_planner.rm.n_pts,
           (unsigned)g_planner.rm.n_edges);
    t_imp = calloc((size_t)queries + 1, sizeof(double));
    t_cls = calloc((size_t)queries + 1, sizeof(double));
    t_sp = calloc((size_t)queries + 1, sizeof(double));
    c_sp = calloc((size_t)queries + 1, sizeof(double));
    if (t_imp == NULL || t_cls == NULL || t_sp == NULL || c_sp == NULL) {
        exit(1);
    }
    for (q = 0; q < queries; ++q) {
        vp_vec2_t s = free_point(m), g = free_point(m);
        vp_plan_opts_t o;
        vp_real len_imp;
        vp_plan_opts_default(&o);
        o.path = VP_PATH_SHORTCUT; /* the roadmap path (improved, then classical), then the shortest */
        o.count_both = false;
        t0 = now_s();
        e = vp_planner_plan(&g_planner, s, g, &o, &g_path);
        t_imp[n_t] = now_s() - t0;
        if (e == VP_ERR_NO_PATH) {
            no_path++;
            continue;
        }
        if (e != VP_OK) {
            fprintf(stderr, "vp_bench: plan: %s\n", vp_strerror(e));
            continue;
        }
        len_imp = g_path.length;
        ev_i += g_path.evals_improved;
        sum_raw += (double)g_path.length_raw;
        sum_len += (double)g_path.length;
        pts += g_path.path_points;
        o.search = VP_SEARCH_CLASSICAL;
        t0 = now_s();
        e = vp_planner_plan(&g_planner, s, g, &o, &g_path);
        t_cls[n_t] = now_s() - t0;
        if (e != VP_OK || g_path.length != len_imp) {
            fprintf(stderr, "vp_bench: classical and improved disagree\n");
            exit(1);
        }
        ev_c += g_path.evals_classical;
        /* the same query as the exact shortest path (issue 10): its time and its length over the
         * shortcut path's */
        o.search = VP_SEARCH_IMPROVED;
        o.path = VP_PATH_SHORTEST;
        c0 = cpu_s();
        t0 = now_s();
        e = vp_planner_plan(&g_planner, s, g, &o, &g_path);
        t_sp[n_t] = now_s() - t0;
        c_sp[n_t] = cpu_s() - c0;
        max_sp = t_sp[n_t] > max_sp ? t_sp[n_t] : max_sp;
        if (e != VP_OK) {
            fprintf(stderr, "vp_bench: shortest: %s where the shortcut path exists\n", vp_strerror(e));
            exit(1);
        }
        if (g_path.kind != VP_PATH_SHORTEST) {
            sp_other++; /* fell back to the shortcut path */
        }
        sum_sp += (double)g_path.length / (double)len_imp;
        if ((double)g_path.length / (double)len_imp > worst_sp) {
            worst_sp = (double)g_path.length / (double)len_imp;
        }
        n_t++;
        ok++;
    }
    printf("\"queries\":%d,\"paths\":%d,\"no_path\":%d,", queries, ok, no_path);
    if (ok > 0) {
        printf("\"mean_path_points\":%.1f,\"mean_evals_classical\":%.1f,\"mean_evals_improved\":%.1f,"
               "\"plan_ms_improved_median\":%.3f,\"plan_ms_classical_median\":%.3f,"
               "\"mean_length_raw_m\":%.3f,\"mean_length_m\":%.3f",
               (double)pts / ok, (double)ev_c / ok, (double)ev_i / ok, 1e3 * median(t_imp, n_t),
               1e3 * median(t_cls, n_t), sum_raw / ok, sum_len / ok);
        printf(",\"plan_ms_shortest_median\":%.3f,\"plan_ms_shortest_max\":%.3f,\"shortest_over_shortcut_mean\":%.4f,"
               "\"shortest_over_shortcut_worst\":%.4f,\"shortest_fallbacks\":%d",
               1e3 * median(t_sp, n_t), 1e3 * max_sp, sum_sp / ok, worst_sp, sp_other);
        printf(",\"plan_cpu_ms_shortest_median\":%.3f", 1e3 * median(c_sp, n_t));
    } else {
        printf("\"mean_path_points\":0");
    }
    printf(",");
    print_rss("");
    printf("}");
    free(t_imp);
    free(t_cls);
    free(t_sp);
    free(c_sp);
}

/* ---- local updates against a full build -------------------------------------------------------- */

static vp_planner_t g_check;

static int cmp_seg(const void *a, const void *b)
{
    const double *x = a, *y = b;
    int k;
    for (k = 0; k < 4; ++k) {
        if (x[k] != y[k]) {
            return x[k] < y[k] ? -1 : 1;
        }
    }
    return 0;
}

static double *segments(const vp_planner_t *p, size_t *n)
{
    double *out = malloc(sizeof(double) * 4u * ((size_t)p->rm.n_edges + 1u));
    vp_idx_t e;
    *n = 0;
    if (out == NULL) {
        exit(1);
    }
    for (e = 0; e < p->rm.n_edges; ++e) {
        const vp_redge_t *ed = &p->rm.edge[e];
        double ax, ay, bx, by;
        if (ed->a == VP_NONE) {
            continue;
        }
        ax = (double)p->rm.pt[ed->a].x;
        ay = (double)p->rm.pt[ed->a].y;
        bx = (double)p->rm.pt[ed->b].x;
        by = (double)p->rm.pt[ed->b].y;
        if (bx < ax || (bx == ax && by < ay)) {
            double tx = ax, ty = ay;
            ax = bx; ay = by; bx = tx; by = ty;
        }
        out[4 * *n] = ax;
        out[4 * *n + 1] = ay;
        out[4 * *n + 2] = bx;
        out[4 * *n + 3] = by;
        (*n)++;
    }
    qsort(out, *n, 4 * sizeof(double), cmp_seg);
    return out;
}

/* The updated planner equals a full build from its obstacles, segment for segment, bit for bit. */
static int same_as_rebuild(const vp_planner_t *p)
{
    size_t na, nb, i;
    double *a, *b;
    int same;
    if (vp_planner_init(&g_check, &p->cfg) != VP_OK) {
        return 0;
    }
    for (i = 0; i < p->n_obst; ++i) {
        if (vp_planner_add_obstacle(&g_check, &p->obst[i]) != VP_OK) {
            return 0;
        }
    }
    if (vp_planner_build(&g_check) != VP_OK) {
        return 0;
    }
    a = segments(p, &na);
    b = segments(&g_check, &nb);
    same = na == nb && memcmp(a, b, na * 4 * sizeof(double)) == 0;
    free(a);
    free(b);
    return same;
}

/* Time a full build, then one local add and one local remove (median over `reps` random circles that
 * are added and removed again, so the map is the same map each time). */
static void bench_updates(const map_t *m, vp_diagram_t d, int reps, int first)
{
    double t0, tb[5], *ta, *tr;
    int r, ok = 1, same = 1, n_t = 0;
    vp_idx_t k;
    if (load(m, d) != 0) {
        exit(1);
    }
    for (r = 0; r < 5; ++r) {
        t0 = now_s();
        if (vp_planner_build(&g_planner) != VP_OK) {
            ok = 0;
        }
        tb[r] = now_s() - t0;
    }
    ta = calloc((size_t)reps + 1, sizeof(double));
    tr = calloc((size_t)reps + 1, sizeof(double));
    if (ta == NULL || tr == NULL) {
        exit(1);
    }
    g_rng = 777 + (uint64_t)m->n;
    for (r = 0; r < reps && ok; ++r) {
        vp_obstacle_t ob;
        vp_err_t e;
        memset(&ob, 0, sizeof ob);
        ob.id = (int32_t)(1000000 + r);
        ob.shape = VP_SHAPE_CIRCLE;
        ob.circle.c.x = (vp_real)uni(1.0, m->side - 1.0);
        ob.circle.c.y = (vp_real)uni(1.0, m->side - 1.0);
        ob.circle.r = (vp_real)uni(0.1, 0.5);
        t0 = now_s();
        e = vp_planner_add_obstacle(&g_planner, &ob);
        ta[n_t] = now_s() - t0;
        if (e != VP_OK) {
            fprintf(stderr, "vp_bench: local add: %s\n", vp_strerror(e));
            ok = 0;
            break;
        }
        if (r < 3 && !same_as_rebuild(&g_planner)) {
            same = 0;
        }
        t0 = now_s();
        e = vp_planner_remove_obstacle(&g_planner, ob.id);
        tr[n_t] = now_s() - t0;
        if (e != VP_OK) {
            fprintf(stderr, "vp_bench: local remove: %s\n", vp_strerror(e));
            ok = 0;
            break;
        }
        n_t++;
    }
    /* a mixed sequence: remove some of the map's own obstacles, then compare once more */
    for (k = 0; k < 20 && ok && g_planner.n_obst > 0; ++k) {
        if (vp_planner_remove_obstacle(&g_planner, g_planner.obst[(k * 7919u) % g_planner.n_obst].id) != VP_OK) {
            ok = 0;
        }
    }
    if (ok && !same_as_rebuild(&g_planner)) {
        same = 0;
    }
    {
        double build = median(tb, 5), add = median(ta, n_t), rem = median(tr, n_t);
        printf("%s\n    {\"obstacles\":%zu,\"diagram\":\"%s\",\"active_generators_after\":%u,\"status\":\"%s\",\"build_ms_median\":%.3f,"
               "\"updates\":%d,\"add_us_median\":%.2f,\"remove_us_median\":%.2f,\"add_over_build\":%.6f,"
               "\"remove_over_build\":%.6f,\"identical_to_rebuild\":%s,\"local_updates\":%u,\"rebuilt_updates\":%u}",
               first ? "" : ",", m->n, d == VP_DIAGRAM_POWER ? "power" : "voronoi", (unsigned)g_planner.tri.n_active,
               ok ? "ok" : "failed", 1e3 * build, n_t, 1e6 * add, 1e6 * rem,
               build > 0 ? add / build : 0.0, build > 0 ? rem / build : 0.0, same ? "true" : "false",
               (unsigned)g_planner.updates_local, (unsigned)g_planner.updates_rebuilt);
    }
    free(ta);
    free(tr);
}

/* ---- scenario output ---------------------------------------------------------------------------- */

static int write_scenario(const map_t *m, const char *path)
{
    FILE *f = fopen(path, "w");
    size_t i;
    vp_vec2_t s, g;
    if (f == NULL) {
        perror(path);
        return 1;
    }
    if (load(m, VP_DIAGRAM_POWER) != 0 || vp_planner_build(&g_planner) != VP_OK) {
        fclose(f);
        return 1;
    }
    g_rng = 12345;
    s = free_point(m);
    g = free_point(m);
    fprintf(f, "{\"format\":\"voroplan-scenario/1\",\"name\":\"random-%zu\",\n", m->n);
    fprintf(f, " \"workspace\":{\"min\":[0,0],\"max\":[%.9g,%.9g]},\n", m->side, m->side);
    fprintf(f, " \"robot\":{\"radius\":0.2,\"safety\":0.05},\n");
    fprintf(f, " \"start\":[%.9g,%.9g],\"goal\":[%.9g,%.9g],\n \"obstacles\":[\n", (double)s.x, (double)s.y,
            (double)g.x, (double)g.y);
    for (i = 0; i < m->n; ++i) {
        const vp_obstacle_t *ob = &m->ob[i];
        if (ob->shape == VP_SHAPE_CIRCLE) {
            fprintf(f, "  {\"id\":%d,\"circle\":{\"center\":[%.9g,%.9g],\"radius\":%.9g}}", (int)ob->id,
                    (double)ob->circle.c.x, (double)ob->circle.c.y, (double)ob->circle.r);
        } else {
            int k;
            fprintf(f, "  {\"id\":%d,\"polygon\":[", (int)ob->id);
            for (k = 0; k < ob->n_verts; ++k) {
                fprintf(f, "%s[%.9g,%.9g]", k ? "," : "", (double)ob->verts[k].x, (double)ob->verts[k].y);
            }
            fprintf(f, "]}");
        }
        fprintf(f, "%s\n", i + 1 < m->n ? "," : "");
    }
    fprintf(f, " ]}\n");
    return fclose(f) == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    size_t sizes[16] = {100, 1000, 10000};
    int n_sizes = 3, queries = 20, i, modes = 3, first = 1, reps = 200;
    uint64_t seed = 20261214;
    const char *scn_out = NULL;
    size_t scn_n = 0;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--sizes") == 0 && i + 1 < argc) {
            char *p = argv[++i];
            n_sizes = 0;
            while (*p && n_sizes < 16) {
                char *end;
                unsigned long v = strtoul(p, &end, 10);
                if (end == p || v == 0 || v > VP_MAX_OBSTACLES) {
                    fprintf(stderr, "vp_bench: --sizes: bad size in '%s' (1..%u)\n", argv[i], (unsigned)VP_MAX_OBSTACLES);
                    return 2;
                }
                sizes[n_sizes++] = (size_t)v;
                p = *end == ',' ? end + 1 : end;
            }
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            seed = strtoull(argv[++i], NULL, 0);
        } else if (strcmp(argv[i], "--queries") == 0 && i + 1 < argc) {
            queries = atoi(argv[++i]);
            if (queries < 0 || queries > 100000) {
                fprintf(stderr, "vp_bench: --queries: 0..100000\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--updates") == 0 && i + 1 < argc) {
            reps = atoi(argv[++i]);
            if (reps < 0 || reps > 100000) {
                fprintf(stderr, "vp_bench: --updates: 0..100000\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--diagram") == 0 && i + 1 < argc) {
            const char *d = argv[++i];
            modes = strcmp(d, "power") == 0 ? 1 : strcmp(d, "voronoi") == 0 ? 2 : strcmp(d, "both") == 0 ? 3 : 0;
            if (modes == 0) {
                fprintf(stderr, "vp_bench: --diagram: power, voronoi or both\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--write-scenario") == 0 && i + 2 < argc) {
            scn_n = (size_t)strtoul(argv[++i], NULL, 10);
            scn_out = argv[++i];
            if (scn_n == 0 || scn_n > VP_MAX_OBSTACLES) {
                fprintf(stderr, "vp_bench: --write-scenario: N in 1..%u\n", (unsigned)VP_MAX_OBSTACLES);
                return 2;
            }
        } else {
            fprintf(stderr, "usage: vp_bench [--sizes N,N,...] [--seed S] [--queries Q] [--diagram power|voronoi|both]\n"
                            "                [--updates R] [--write-scenario N FILE]\n");
            return strcmp(argv[i], "--help") == 0 ? 0 : 2;
        }
    }
    if (scn_out != NULL) {
        map_t m;
        int rc;
        make_map(&m, scn_n, seed);
        rc = write_scenario(&m, scn_out);
        free(m.ob);
        return rc;
    }
    printf("{\"benchmark\":\"vp_bench\",\"seed\":%llu,\"real\":\"%s\",\"sizeof_planner\":%zu,\"max_obstacles\":%u,"
           "\"max_points\":%u,",
           (unsigned long long)seed, sizeof(vp_real) == 4 ? "float" : "double", sizeof(vp_planner_t),
           (unsigned)VP_MAX_OBSTACLES, (unsigned)VP_MAX_POINTS);
    printf("\"cold_warm\":[");
    if (n_sizes > 0) {
        map_t m;
        make_map(&m, sizes[0], seed);
        bench_cold_warm(&m, (modes & 1) ? VP_DIAGRAM_POWER : VP_DIAGRAM_VORONOI, queries);
        free(m.ob);
    }
    printf("\n],\"runs\":[");
    for (i = 0; i < n_sizes; ++i) {
        map_t m;
        make_map(&m, sizes[i], seed);
        if (modes & 1) {
            g_rng = seed + 1;
            bench(&m, VP_DIAGRAM_POWER, queries, first);
            first = 0;
        }
        if (modes & 2) {
            g_rng = seed + 1;
            bench(&m, VP_DIAGRAM_VORONOI, queries, first);
            first = 0;
        }
        fflush(stdout);
        free(m.ob);
    }
    printf("\n],\"local_updates\":[");
    first = 1;
    for (i = 0; i < n_sizes && reps > 0; ++i) {
        map_t m;
        make_map(&m, sizes[i], seed);
        if (modes & 1) {
            bench_updates(&m, VP_DIAGRAM_POWER, reps, first);
            first = 0;
        }
        if (modes & 2) {
            bench_updates(&m, VP_DIAGRAM_VORONOI, reps, first);
            first = 0;
        }
        fflush(stdout);
        free(m.ob);
    }
    printf("\n]}\n");
    return 0;
}
