/*
 * check_util.h — what the independent checkers of the app tests share: reading JSON with cJSON, the
 * scenario fields they need, and their own geometry (nothing from lib/ or apps/common/, so that a bug
 * there cannot hide itself).
 */
#ifndef CHECK_UTIL_H
#define CHECK_UTIL_H

#include <cjson/cJSON.h>
#include <stddef.h>

#define TOL_POS 1e-5 /* metres: 9 printed digits at |x| ~ 1000 are 1e-6 */
#define MAX_VERTS 64

typedef struct {
    double x, y;
} pt_t;

typedef struct {
    int is_circle;
    int is_capsule; /* a wall with round ends: the points within r of the segment [c, d] */
    pt_t c, d;
    double r;
    int n;
    pt_t v[MAX_VERTS];
    long id;
} shape_t;

typedef struct {
    pt_t lo, hi, start, goal;
    double radius, safety, speed;  /* robot; safety 0 and speed 0.5 when absent */
    double range, fov_deg;         /* sensor; 2 and 360 when absent */
    int circumscribed;             /* model.obstacles is "circumscribed" (else the cover model) */
    shape_t *obst;                 /* `obstacles` */
    int n_obst;
    shape_t *unknown;              /* `unknown` */
    int n_unknown;
} scenario_t;

/* "check_path: " + the message + newline on stderr; returns 1 */
int failf(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

char *slurp(const char *path, size_t *len);
/* 1 when the n bytes at s are well-formed UTF-8 (RFC 3629); else 0 and *bad = offset of the first
 * byte of the first ill-formed sequence. */
int utf8_ok(const char *s, size_t n, size_t *bad);
cJSON *load_json(const char *path); /* one JSON value, nothing after it; NULL (and a message) if not */
int num(const cJSON *obj, const char *key, double *out);
int pt(const cJSON *arr, pt_t *out);

double dist(pt_t a, pt_t b);
double cross(pt_t o, pt_t a, pt_t b);
double point_seg(pt_t p, pt_t a, pt_t b);
int in_convex(const shape_t *s, pt_t p);
/* distance from segment [a, b] to the shape (0 when they touch or overlap) */
double seg_shape(pt_t a, pt_t b, const shape_t *s);
/* distance from point p to the shape (0 inside) */
double point_shape(pt_t p, const shape_t *s);

/* Read the fields above; 0 (and a message) if one is missing. free_scenario releases it. */
int load_scenario(const char *path, scenario_t *sc);
void free_scenario(scenario_t *sc);

#endif /* CHECK_UTIL_H */
