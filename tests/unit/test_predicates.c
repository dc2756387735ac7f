/* Unit tests of vp_predicates: the exact predicates against independent oracles, their symmetries,
 * hand-made degenerate and extreme cases, and the grid conversions. Built in double and in float.
 *
 * The oracles are written differently from the library on purpose:
 *   - orientation and dot sign: __int128, orientation by the absolute 3x3 expansion;
 *   - in-circle / power test: the 4x4 determinant | x  y  x^2+y^2-w  1 | on ABSOLUTE coordinates,
 *     expanded along the column of ones, evaluated in a sign-magnitude base-2^16 big integer (full
 *     range), and the translated 3x3 by the rule of Sarrus in __int128 (|coordinates| < 2^20);
 *   - 1-D power test: parameter t = (p - a).(b - a) (no axis choice), absolute lifted values, big
 *     integer.
 * Every random test draws from vp_test_rand (seed printed, VP_TEST_SEED replays it). */
#include <voroplan/voroplan.h>
#include "vp_test_support.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

typedef __int128 i128;

#define W62 ((int64_t)1 << 62) /* weights are below this */

static vp_ipoint_t P(int64_t x, int64_t y)
{
    vp_ipoint_t p;
    assert_true(x >= INT32_MIN && x <= INT32_MAX && y >= INT32_MIN && y <= INT32_MAX);
    p.x = (int32_t)x;
    p.y = (int32_t)y;
    return p;
}

static int sgn128(i128 v) { return (v > 0) - (v < 0); }

static int32_t rand_i32(void) { return (int32_t)vp_test_randint(INT32_MIN, INT32_MAX); }
static int32_t rand_small(void) { return (int32_t)vp_test_randint(-(1 << 20) + 1, (1 << 20) - 1); }
static int64_t rand_weight(void) { return vp_test_randint(0, W62 - 1); }

/* ---- big integer oracle: sign and magnitude, 16-bit digits, schoolbook -------------------------- */

#define BN_DIGITS 16 /* 256 bits: the oracle's 4x4 determinant needs < 2^130 */

typedef struct {
    int neg;                /* 1 if negative; zero is never negative */
    uint32_t d[BN_DIGITS];  /* magnitude, d[i] < 2^16, least significant first */
} bn_t;

static bn_t bn_from_i64(int64_t v)
{
    bn_t r;
    uint64_t m = v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
    memset(&r, 0, sizeof r);
    r.neg = v < 0;
    for (int i = 0; i < BN_DIGITS && m != 0; i++) {
        r.d[i] = (uint32_t)(m & 0xFFFFu);
        m >>= 16;
    }
    return r;
}

static int bn_is_zero(const bn_t *a)
{
    for (int i = 0; i < BN_DIGITS; i++) {
        if (a->d[i] != 0) {
            return 0;
        }
    }
    return 1;
}

static int bn_cmp_mag(const bn_t *a, const bn_t *b)
{
    for (int i = BN_DIGITS - 1; i >= 0; i--) {
        if (a->d[i] != b->d[i]) {
            return a->d[i] > b->d[i] ? 1 : -1;
        }
    }
    return 0;
}

static bn_t bn_add(bn_t a, bn_t b)
{
    bn_t r;
    memset(&r, 0, sizeof r);
    if (a.neg == b.neg) {
        uint32_t carry = 0;
        for (int i = 0; i < BN_DIGITS; i++) {
            uint32_t s = a.d[i] + b.d[i] + carry;
            r.d[i] = s & 0xFFFFu;
            carry = s >> 16;
        }
        assert_int_equal(carry, 0); /* oracle overflow */
        r.neg = a.neg;
    } else {
        const bn_t *big = &a, *small = &b;
        if (bn_cmp_mag(&a, &b) < 0) {
            big = &b;
            small = &a;
        }
        int32_t borrow = 0;
        for (int i = 0; i < BN_DIGITS; i++) {
            int32_t s = (int32_t)big->d[i] - (int32_t)small->d[i] - borrow;
            borrow = s < 0;
            r.d[i] = (uint32_t)(s + (borrow ? 0x10000 : 0));
        }
        r.neg = big->neg;
    }
    if (bn_is_zero(&r)) {
        r.neg = 0;
    }
    return r;
}

static bn_t bn_neg(bn_t a)
{
    if (!bn_is_zero(&a)) {
        a.neg = !a.neg;
    }
    return a;
}

static bn_t bn_sub(bn_t a, bn_t b) { return bn_add(a, bn_neg(b)); }

static bn_t bn_mul(bn_t a, bn_t b)
{
    uint64_t acc[2 * BN_DIGITS] = {0};
    bn_t r;
    for (int i = 0; i < BN_DIGITS; i++) {
        for (int j = 0; j < BN_DIGITS; j++) {
            acc[i + j] += (uint64_t)a.d[i] * b.d[j];
        }
    }
    for (int k = 0; k + 1 < 2 * BN_DIGITS; k++) {
        acc[k + 1] += acc[k] >> 16;
        acc[k] &= 0xFFFFu;
    }
    memset(&r, 0, sizeof r);
    for (int k = 0; k < 2 * BN_DIGITS; k++) {
        if (k < BN_DIGITS) {
            r.d[k] = (uint32_t)acc[k];
        } else {
            assert_true(acc[k] == 0); /* oracle overflow */
        }
    }
    r.neg = (a.neg != b.neg) && !bn_is_zero(&r);
    return r;
}

static int bn_sign(const bn_t *a) { return bn_is_zero(a) ? 0 : (a->neg ? -1 : 1); }

/* ---- oracles ---------------------------------------------------------------------------------- */

static int oracle_orient(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c)
{
    /* | ax ay 1 ; bx by 1 ; cx cy 1 | on absolute coordinates */
    i128 det = (i128)a.x * ((i128)b.y - c.y) - (i128)a.y * ((i128)b.x - c.x) +
               ((i128)b.x * c.y - (i128)b.y * c.x);
    return sgn128(det);
}

static int oracle_dot(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c)
{
    i128 v = ((i128)b.x - a.x) * ((i128)c.x - a.x) + ((i128)b.y - a.y) * ((i128)c.y - a.y);
    return sgn128(v);
}

/* det3 of a 3x3 big-integer matrix, Leibniz with its six permutations */
static bn_t bn_det3(bn_t m[3][3])
{
    static const int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    bn_t s = bn_from_i64(0);
    for (int k = 0; k < 6; k++) {
        bn_t t = bn_mul(bn_mul(m[0][perm[k][0]], m[1][perm[k][1]]), m[2][perm[k][2]]);
        s = (k < 3) ? bn_add(s, t) : bn_sub(s, t);
    }
    return s;
}

/* | px py px^2+py^2-w 1 | over the rows a, b, c, d (= the library's translated 3x3) */
static bn_t oracle_power_det(const vp_ipoint_t p[4], const int64_t w[4])
{
    bn_t col[4][3];
    bn_t det = bn_from_i64(0);
    for (int i = 0; i < 4; i++) {
        bn_t x = bn_from_i64(p[i].x), y = bn_from_i64(p[i].y);
        col[i][0] = x;
        col[i][1] = y;
        col[i][2] = bn_sub(bn_add(bn_mul(x, x), bn_mul(y, y)), bn_from_i64(w[i]));
    }
    /* along the column of ones (column 4): det = sum_i (-1)^(i+4) * minor_i, i = 1..4 */
    for (int i = 0; i < 4; i++) {
        bn_t m[3][3];
        int r = 0;
        for (int k = 0; k < 4; k++) {
            if (k != i) {
                memcpy(m[r], col[k], sizeof m[r]);
                r++;
            }
        }
        bn_t minor = bn_det3(m);
        det = ((i + 4 + 1) % 2 == 0) ? bn_add(det, minor) : bn_sub(det, minor); /* 1-based i+1 */
    }
    return det;
}

static int oracle_power_big(const vp_ipoint_t p[4], const int64_t w[4])
{
    bn_t det = oracle_power_det(p, w);
    return bn_sign(&det);
}

/* |v| >= 2^bits */
static int bn_at_least_pow2(const bn_t *v, int bits)
{
    for (int i = BN_DIGITS - 1; i >= 0; i--) {
        if (v->d[i] != 0) {
            int top = 16 * i;
            for (uint32_t x = v->d[i]; x > 1; x >>= 1) {
                top++;
            }
            return top >= bits;
        }
    }
    return 0;
}

/* the translated 3x3 by Sarrus in __int128: valid for |coordinates| < 2^20, weights in [0, 2^62) */
static int oracle_power_i128(const vp_ipoint_t p[4], const int64_t w[4])
{
    i128 m[3][3];
    for (int i = 0; i < 3; i++) {
        assert_true(p[i].x > -(1 << 20) && p[i].x < (1 << 20) && p[i].y > -(1 << 20) && p[i].y < (1 << 20));
        i128 dx = (i128)p[i].x - p[3].x, dy = (i128)p[i].y - p[3].y;
        m[i][0] = dx;
        m[i][1] = dy;
        m[i][2] = dx * dx + dy * dy - ((i128)w[i] - w[3]);
    }
    i128 det = m[0][0] * m[1][1] * m[2][2] + m[0][1] * m[1][2] * m[2][0] + m[0][2] * m[1][0] * m[2][1] -
               m[0][2] * m[1][1] * m[2][0] - m[0][0] * m[1][2] * m[2][1] - m[0][1] * m[1][0] * m[2][2];
    return sgn128(det);
}

static int lib_power(const vp_ipoint_t p[4], const int64_t w[4])
{
    return vp_power_test(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3]);
}

/* 1-D: with t_p = (p - a).(b - a) (> 0 at b), sign of L_a (t_b - t_d) + L_b (t_d - t_a) - L_d (t_b - t_a)
 * with absolute lifted values L_p = |p|^2 - w_p: positive when L_d is below the interpolating line */
static int oracle_power1d(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t d, int64_t wd)
{
    const vp_ipoint_t p[3] = {a, b, d};
    const int64_t w[3] = {wa, wb, wd};
    bn_t t[3], L[3];
    bn_t ux = bn_sub(bn_from_i64(b.x), bn_from_i64(a.x)), uy = bn_sub(bn_from_i64(b.y), bn_from_i64(a.y));
    for (int i = 0; i < 3; i++) {
        bn_t x = bn_from_i64(p[i].x), y = bn_from_i64(p[i].y);
        t[i] = bn_add(bn_mul(bn_sub(x, bn_from_i64(a.x)), ux), bn_mul(bn_sub(y, bn_from_i64(a.y)), uy));
        L[i] = bn_sub(bn_add(bn_mul(x, x), bn_mul(y, y)), bn_from_i64(w[i]));
    }
    bn_t s = bn_add(bn_mul(L[0], bn_sub(t[1], t[2])), bn_mul(L[1], bn_sub(t[2], t[0])));
    s = bn_sub(s, bn_mul(L[2], bn_sub(t[1], t[0])));
    return bn_sign(&s);
}

/* d strictly between a and b, for collinear points (oracle of the zero-weight 1-D test) */
static int strictly_between(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t d)
{
    return oracle_dot(a, b, d) > 0 && oracle_dot(b, a, d) > 0 && !(d.x == a.x && d.y == a.y) &&
           !(d.x == b.x && d.y == b.y);
}

/* ---- random inputs ---------------------------------------------------------------------------- */

/* Four points that are often degenerate: a small lattice {-3..3}^2, scaled by s and moved by o, so that
 * orientation and in-circle signs are those of the lattice points and zeros are frequent. Weights are
 * s^2 times small integers plus a common offset (the power test depends on weight differences). */
static void rand_degenerate(vp_ipoint_t p[4], int64_t w[4], int weighted)
{
    int64_t s = vp_test_randint(1, (int64_t)1 << vp_test_randint(0, 28));
    int64_t lim = INT32_MAX - 3 * s;
    int64_t ox = vp_test_randint(-lim, lim), oy = vp_test_randint(-lim, lim);
    int64_t base = vp_test_randint(0, W62 / 2);
    for (int i = 0; i < 4; i++) {
        p[i] = P(ox + s * vp_test_randint(-3, 3), oy + s * vp_test_randint(-3, 3));
        w[i] = weighted ? base + s * s * vp_test_randint(0, 8) : 0;
        if (w[i] >= W62) {
            w[i] = base;
        }
    }
}

/* Coordinates at, or next to, the ends and the middle of the int32 range (or anywhere); weights 0, near
 * 2^62 or anywhere. The largest determinants (|det| >= 2^127, beyond a signed 128-bit value) are among
 * these. */
static int32_t rand_extreme_coord(void)
{
    switch (vp_test_randint(0, 7)) {
    case 0: return INT32_MIN;
    case 1: return INT32_MIN + (int32_t)vp_test_randint(1, 3);
    case 2: return INT32_MAX;
    case 3: return INT32_MAX - (int32_t)vp_test_randint(0, 3);
    case 4: return (int32_t)vp_test_randint(-3, 3);
    case 5: return INT32_MIN / 2 + (int32_t)vp_test_randint(-3, 3);
    case 6: return INT32_MAX / 2 + (int32_t)vp_test_randint(-3, 3);
    default: return rand_i32();
    }
}

static void rand_extreme(vp_ipoint_t p[4], int64_t w[4])
{
    for (int i = 0; i < 4; i++) {
        p[i] = P(rand_extreme_coord(), rand_extreme_coord());
        switch (vp_test_randint(0, 2)) {
        case 0: w[i] = vp_test_randint(0, 3); break;
        case 1: w[i] = W62 - vp_test_randint(1, 4); break;
        default: w[i] = rand_weight(); break;
        }
    }
}

static void rand_full(vp_ipoint_t p[4], int64_t w[4], int weighted)
{
    for (int i = 0; i < 4; i++) {
        p[i] = P(rand_i32(), rand_i32());
        w[i] = weighted ? rand_weight() : 0;
    }
}

/* ---- orientation and dot ---------------------------------------------------------------------- */

static void test_orient_random(void **state)
{
    (void)state;
    int n = vp_test_iters(100000);
    int zeros = 0;
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        if (it % 2) {
            rand_full(p, w, 0);
        } else {
            rand_degenerate(p, w, 0);
        }
        int s = vp_orient(p[0], p[1], p[2]);
        assert_int_equal(s, oracle_orient(p[0], p[1], p[2]));
        zeros += s == 0;
        /* antisymmetry and cyclic invariance */
        assert_int_equal(vp_orient(p[1], p[0], p[2]), -s);
        assert_int_equal(vp_orient(p[0], p[2], p[1]), -s);
        assert_int_equal(vp_orient(p[1], p[2], p[0]), s);
        assert_int_equal(vp_orient(p[2], p[0], p[1]), s);
    }
    assert_true(zeros > 0 || n < 100); /* the degenerate generator does produce collinear triples */
}

static void test_dot_random(void **state)
{
    (void)state;
    int n = vp_test_iters(100000);
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        if (it % 2) {
            rand_full(p, w, 0);
        } else {
            rand_degenerate(p, w, 0);
        }
        int s = vp_dot_sign(p[0], p[1], p[2]);
        assert_int_equal(s, oracle_dot(p[0], p[1], p[2]));
        assert_int_equal(vp_dot_sign(p[0], p[2], p[1]), s); /* symmetric in b, c */
    }
}

/* vp_power_cmp against __int128: |q - a|^2 - wa - (|q - b|^2 - wb) < 2^66 in magnitude */
static int oracle_power_cmp(vp_ipoint_t q, vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb)
{
    i128 ax = (i128)q.x - a.x, ay = (i128)q.y - a.y, bx = (i128)q.x - b.x, by = (i128)q.y - b.y;
    return sgn128(ax * ax + ay * ay - wa - (bx * bx + by * by - wb));
}

/* vp_power_diff against __int128: the same difference, rounded within 4 ulps of vp_real, its sign exact
 * (0 only for 0) */
/* v as a long double without the compiler's 128-bit conversion (__floattidf: the Cortex-M targets'
 * libgcc has none): |v| < 2^67 here, so the high half is exact and the low half rounds once. */
static long double i128_ld(i128 v)
{
    int neg = v < 0;
    unsigned __int128 m = neg ? (unsigned __int128)0 - (unsigned __int128)v : (unsigned __int128)v;
    long double r = (long double)(uint64_t)(m >> 64) * 18446744073709551616.0L + (long double)(uint64_t)m;
    return neg ? -r : r;
}

static void test_power_diff_random(void **state)
{
    (void)state;
    int n = vp_test_iters(100000);
    const long double eps = (long double)(sizeof(vp_real) == sizeof(float) ? FLT_EPSILON : DBL_EPSILON);
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        i128 ax, ay, bx, by, d;
        long double got, want;
        switch (it % 3) {
        case 0: rand_full(p, w, 1); break;
        case 1: rand_extreme(p, w); break;
        default: rand_degenerate(p, w, 1); break;
        }
        ax = (i128)p[0].x - p[1].x;
        ay = (i128)p[0].y - p[1].y;
        bx = (i128)p[0].x - p[2].x;
        by = (i128)p[0].y - p[2].y;
        d = ax * ax + ay * ay - w[1] - (bx * bx + by * by - w[2]);
        got = (long double)vp_power_diff(&p[0], &p[1], &p[2], &w[1]);
        want = i128_ld(d);
        assert_int_equal(got > 0 ? 1 : (got < 0 ? -1 : 0), sgn128(d));
        if (!(fabsl(got - want) <= 4.0L * eps * fabsl(want))) {
            fail_msg("vp_power_diff %.21Lg, exact %.21Lg", got, want);
        }
    }
}

static void test_power_cmp_random(void **state)
{
    (void)state;
    int n = vp_test_iters(100000), zeros = 0;
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        switch (it % 3) {
        case 0: rand_full(p, w, 1); break;
        case 1: rand_extreme(p, w); break;
        default: { /* near ties: small lattices, b often a mirror of a about q */
            int64_t mx, my;
            rand_degenerate(p, w, 1);
            mx = 2 * (int64_t)p[0].x - p[1].x;
            my = 2 * (int64_t)p[0].y - p[1].y;
            if (it % 2 && mx >= INT32_MIN && mx <= INT32_MAX && my >= INT32_MIN && my <= INT32_MAX) {
                p[2] = P(mx, my);
            }
            break;
        }
        }
        int s = vp_power_cmp(p[0], p[1], w[1], p[2], w[2]);
        assert_int_equal(s, oracle_power_cmp(p[0], p[1], w[1], p[2], w[2]));
        assert_int_equal(vp_power_cmp(p[0], p[2], w[2], p[1], w[1]), -s); /* antisymmetric */
        zeros += s == 0;
    }
    vp_ipoint_t q = P(INT32_MIN, INT32_MIN), a = P(INT32_MAX, INT32_MAX), b = P(INT32_MAX, INT32_MIN);
    assert_int_equal(vp_power_cmp(q, a, 0, b, 0), 1); /* the largest squares, far from 2^64 */
    assert_int_equal(vp_power_cmp(q, a, 0, a, 0), 0);
    assert_int_equal(vp_power_cmp(q, a, 1, a, 0), -1);
    assert_int_equal(vp_power_cmp(q, b, 0, b, W62 - 1), 1);
    assert_true(zeros > 0 || n < 100); /* the lattices do tie */
}

static void test_orient_cases(void **state)
{
    (void)state;
    const int32_t MN = INT32_MIN + 1, MX = INT32_MAX;
    /* collinear */
    assert_int_equal(vp_orient(P(0, 0), P(1, 1), P(2, 2)), 0);
    assert_int_equal(vp_orient(P(0, 0), P(2, 2), P(1, 1)), 0);
    assert_int_equal(vp_orient(P(MN, MN), P(MX, MX), P(0, 0)), 0);
    assert_int_equal(vp_orient(P(INT32_MIN, INT32_MIN), P(MX, MX), P(-1, -1)), 0);
    assert_int_equal(vp_orient(P(MN, MX), P(MX, MN), P(0, 0)), 0);
    /* ccw, cw */
    assert_int_equal(vp_orient(P(0, 0), P(1, 0), P(0, 1)), 1);
    assert_int_equal(vp_orient(P(0, 0), P(0, 1), P(1, 0)), -1);
    /* one grid unit off the longest diagonal */
    assert_int_equal(vp_orient(P(MN, MN), P(MX, MX), P(0, 1)), 1);
    assert_int_equal(vp_orient(P(MN, MN), P(MX, MX), P(1, 0)), -1);
    assert_int_equal(vp_orient(P(MN, MN), P(MX, MX), P(MX - 1, MX)), 1);
    assert_int_equal(vp_orient(P(INT32_MIN, INT32_MIN), P(MX, MX), P(MX, MX - 1)), -1);
    /* the largest area */
    assert_int_equal(vp_orient(P(INT32_MIN, INT32_MIN), P(MX, INT32_MIN), P(MX, MX)), 1);
    assert_int_equal(vp_orient(P(INT32_MIN, INT32_MIN), P(MX, MX), P(MX, INT32_MIN)), -1);
    /* duplicates */
    assert_int_equal(vp_orient(P(5, 7), P(5, 7), P(-3, 2)), 0);
    assert_int_equal(vp_orient(P(5, 7), P(-3, 2), P(5, 7)), 0);
    assert_int_equal(vp_orient(P(MN, MX), P(MN, MX), P(MN, MX)), 0);
    /* dot */
    assert_int_equal(vp_dot_sign(P(0, 0), P(1, 0), P(0, 1)), 0);
    assert_int_equal(vp_dot_sign(P(0, 0), P(1, 0), P(1, 5)), 1);
    assert_int_equal(vp_dot_sign(P(0, 0), P(1, 0), P(-1, 5)), -1);
    assert_int_equal(vp_dot_sign(P(3, 3), P(3, 3), P(9, 1)), 0);
    assert_int_equal(vp_dot_sign(P(0, 0), P(MX, MX), P(MX, INT32_MIN)), -1); /* -1 * MX: negative */
    assert_int_equal(vp_dot_sign(P(0, 0), P(MX, MN), P(MX, MN + 1)), 1);
    assert_int_equal(vp_dot_sign(P(INT32_MIN, INT32_MIN), P(MX, INT32_MIN), P(INT32_MIN, MX)), 0);
    assert_int_equal(vp_dot_sign(P(INT32_MIN, INT32_MIN), P(MX, INT32_MIN + 1), P(INT32_MIN + 1, MX)), 1);
}

/* ---- in-circle and power test ----------------------------------------------------------------- */

static void check_power_symmetries(const vp_ipoint_t p[4], const int64_t w[4], int s)
{
    const vp_ipoint_t *a = &p[0], *b = &p[1], *c = &p[2], *d = &p[3];
    /* cyclic rotation of a, b, c keeps the sign; a swap flips it; exchanging d and a flips it */
    assert_int_equal(vp_power_test(*b, w[1], *c, w[2], *a, w[0], *d, w[3]), s);
    assert_int_equal(vp_power_test(*c, w[2], *a, w[0], *b, w[1], *d, w[3]), s);
    assert_int_equal(vp_power_test(*b, w[1], *a, w[0], *c, w[2], *d, w[3]), -s);
    assert_int_equal(vp_power_test(*a, w[0], *c, w[2], *b, w[1], *d, w[3]), -s);
    assert_int_equal(vp_power_test(*d, w[3], *b, w[1], *c, w[2], *a, w[0]), -s);
}

static void test_power_random_full(void **state)
{
    (void)state;
    int n = vp_test_iters(20000);
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        int weighted = it % 2;
        if (it % 4 < 2) {
            rand_full(p, w, weighted);
        } else {
            rand_degenerate(p, w, weighted);
        }
        int s = lib_power(p, w);
        assert_int_equal(s, oracle_power_big(p, w));
        check_power_symmetries(p, w, s);
        if (!weighted) {
            assert_int_equal(vp_incircle(p[0], p[1], p[2], p[3]), s);
        }
    }
}

static void test_power_random_extreme(void **state)
{
    (void)state;
    int n = vp_test_iters(20000), big = 0, zeros = 0;
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        rand_extreme(p, w);
        if (it % 2) {
            w[0] = w[1] = w[2] = w[3] = 0;
        }
        bn_t det = oracle_power_det(p, w);
        int s = lib_power(p, w);
        assert_int_equal(s, bn_sign(&det));
        check_power_symmetries(p, w, s);
        big += bn_at_least_pow2(&det, 127);
        zeros += s == 0;
        assert_int_equal(vp_orient(p[0], p[1], p[2]), oracle_orient(p[0], p[1], p[2]));
        assert_int_equal(vp_dot_sign(p[0], p[1], p[2]), oracle_dot(p[0], p[1], p[2]));
    }
    printf("# extreme inputs: %d of %d determinants >= 2^127, %d zero\n", big, n, zeros);
    assert_true(big > 0 || n < 10000); /* the test does reach beyond signed 128 bits */
}

static void test_power_random_small(void **state)
{
    (void)state;
    int n = vp_test_iters(100000);
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        for (int i = 0; i < 4; i++) {
            p[i] = P(rand_small(), rand_small());
            w[i] = (it % 3 == 0) ? 0 : (it % 3 == 1) ? vp_test_randint(0, (int64_t)1 << 42) : rand_weight();
        }
        int s = lib_power(p, w);
        assert_int_equal(s, oracle_power_i128(p, w));
        if (it % 16 == 0) {
            assert_int_equal(s, oracle_power_big(p, w)); /* and the two oracles agree */
        }
        if (w[0] == 0 && w[1] == 0 && w[2] == 0 && w[3] == 0) {
            assert_int_equal(vp_incircle(p[0], p[1], p[2], p[3]), s);
        }
    }
}

static void test_power_invariances(void **state)
{
    (void)state;
    int n = vp_test_iters(20000);
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4], q[4];
        int64_t w[4], v[4];
        rand_degenerate(p, w, 1);
        int s = lib_power(p, w);
        /* a common weight offset and a translation (kept in range) do not change the sign */
        int64_t dw = vp_test_randint(-w[0], W62 - 1 - w[0]);
        int64_t tx = vp_test_randint(-1000, 1000), ty = vp_test_randint(-1000, 1000);
        int ok = 1;
        for (int i = 0; i < 4; i++) {
            ok = ok && w[i] + dw >= 0 && w[i] + dw < W62 && (int64_t)p[i].x + tx >= INT32_MIN &&
                 (int64_t)p[i].x + tx <= INT32_MAX && (int64_t)p[i].y + ty >= INT32_MIN &&
                 (int64_t)p[i].y + ty <= INT32_MAX;
        }
        if (!ok) {
            continue;
        }
        for (int i = 0; i < 4; i++) {
            q[i] = P((int64_t)p[i].x + tx, (int64_t)p[i].y + ty);
            v[i] = w[i] + dw;
        }
        assert_int_equal(lib_power(q, v), s);
    }
}

/* The integer points of x^2 + y^2 = 25^2, in counter-clockwise order. */
static const int circle25[20][2] = {{25, 0},   {24, 7},   {20, 15},  {15, 20},  {7, 24},
                                    {0, 25},   {-7, 24},  {-15, 20}, {-20, 15}, {-24, 7},
                                    {-25, 0},  {-24, -7}, {-20, -15}, {-15, -20}, {-7, -24},
                                    {0, -25},  {7, -24},  {15, -20}, {20, -15}, {24, -7}};

static void check_cocircular(int64_t s, int64_t ox, int64_t oy)
{
    vp_ipoint_t c[20];
    for (int i = 0; i < 20; i++) {
        c[i] = P(ox + s * circle25[i][0], oy + s * circle25[i][1]);
    }
    for (int i = 0; i < 20; i++) {
        for (int j = i + 1; j < 20; j++) {
            for (int k = j + 1; k < 20; k++) {
                assert_int_equal(vp_orient(c[i], c[j], c[k]), 1);
                for (int l = 0; l < 20; l++) {
                    assert_int_equal(vp_incircle(c[i], c[j], c[k], c[l]), 0);
                }
            }
        }
    }
    /* strictly inside / outside, also by one grid unit */
    assert_int_equal(vp_incircle(c[0], c[5], c[10], P(ox, oy)), 1);
    assert_int_equal(vp_incircle(c[0], c[5], c[10], P(ox + 24 * s - 1, oy + 7 * s)), 1);
    assert_int_equal(vp_incircle(c[0], c[5], c[10], P(ox + 24 * s + 1, oy + 7 * s)), -1);
    assert_int_equal(vp_incircle(c[0], c[5], c[10], P(ox + 24 * s, oy + 7 * s - 1)), 1);
    assert_int_equal(vp_incircle(c[0], c[5], c[10], P(ox + 24 * s, oy + 7 * s + 1)), -1);
    /* clockwise triangle: the sign flips */
    assert_int_equal(vp_incircle(c[10], c[5], c[0], P(ox, oy)), -1);
}

static void test_incircle_cocircular(void **state)
{
    (void)state;
    check_cocircular(1, 0, 0);
    check_cocircular(65536, 1000 * 65536, 1000 * 65536);           /* 25 m circle near 1000 m */
    check_cocircular(1 << 26, 0, 0);                               /* radius 1.68e9 grid units */
    check_cocircular(3, INT32_MAX - 80, INT32_MIN + 80);           /* in a corner of the range */
    /* four corners of squares and rectangles of a grid */
    for (int64_t k = 2; k <= 6; k++) {
        int64_t o = 1000 * 65536;
        assert_int_equal(vp_incircle(P(o, o), P(o + k, o), P(o + k, o + k), P(o, o + k)), 0);
        assert_int_equal(vp_incircle(P(o, o), P(o + 3 * k, o), P(o + 3 * k, o + k), P(o, o + k)), 0);
        assert_int_equal(vp_incircle(P(o, o), P(o + k, o), P(o + k, o + k), P(o + 1, o + 1)), 1);
        assert_int_equal(vp_incircle(P(o, o), P(o + k, o), P(o + k, o + k), P(o - 1, o)), -1);
    }
}

static void test_power_cases(void **state)
{
    (void)state;
    const int32_t MN = INT32_MIN + 1, MX = INT32_MAX;
    const int64_t W = W62 - 1;
    /* the extreme square: cocircular, and decided by one weight unit */
    vp_ipoint_t a = P(MN, MN), b = P(MX, MN), c = P(MX, MX), d = P(MN, MX);
    assert_int_equal(vp_incircle(a, b, c, d), 0);
    assert_int_equal(vp_incircle(P(INT32_MIN, INT32_MIN), P(MX, INT32_MIN), P(MX, MX), P(INT32_MIN, MX)), 0);
    assert_int_equal(vp_power_test(a, W, b, W, c, W, d, W), 0);
    assert_int_equal(vp_power_test(a, W - 1, b, W - 1, c, W - 1, d, W), 1);
    assert_int_equal(vp_power_test(a, W, b, W, c, W, d, W - 1), -1);
    assert_int_equal(vp_power_test(a, 0, b, 0, c, 0, d, W), 1);
    assert_int_equal(vp_power_test(a, W, b, W, c, W, d, 0), -1);
    assert_int_equal(vp_incircle(a, b, c, P(MN + 1, MX)), 1);
    assert_int_equal(vp_incircle(a, b, c, P(MN, MX - 1)), 1);
    assert_int_equal(vp_incircle(a, b, c, P(INT32_MIN, MX)), -1);
    /* the same against the oracle, with every weight near 2^62 */
    for (int64_t dw = -2; dw <= 0; dw++) {
        const vp_ipoint_t p[4] = {a, b, c, d};
        const int64_t w[4] = {W + dw, W - 1, W, W - 2 - dw};
        assert_int_equal(lib_power(p, w), oracle_power_big(p, w));
    }
    /* one of the largest determinants in range: |det| >= 2^127, does not fit a signed 128-bit integer */
    {
        const vp_ipoint_t p[4] = {P(INT32_MIN, MX), P(INT32_MAX / 2, INT32_MIN / 2), P(INT32_MIN, INT32_MIN),
                                  P(MX, MX)};
        const int64_t w[4] = {W, W, 0, 0};
        bn_t det = oracle_power_det(p, w);
        assert_true(bn_at_least_pow2(&det, 127));
        assert_int_equal(lib_power(p, w), bn_sign(&det));
        assert_int_equal(vp_power_test(p[1], w[1], p[0], w[0], p[2], w[2], p[3], w[3]), -bn_sign(&det));
    }
    /* duplicates: d = a; the weight decides (the heavier d is in conflict) */
    a = P(0, 0);
    b = P(10, 0);
    c = P(0, 10);
    assert_int_equal(vp_incircle(a, b, c, a), 0);
    assert_int_equal(vp_incircle(a, a, c, b), 0);
    assert_int_equal(vp_power_test(a, 5, b, 0, c, 0, a, 5), 0);
    assert_int_equal(vp_power_test(a, 5, b, 0, c, 0, a, 6), 1);
    assert_int_equal(vp_power_test(a, 5, b, 0, c, 0, a, 4), -1);
    /* the circumcentre (5, 5), radius^2 50: inside with any weight >= 0 */
    assert_int_equal(vp_power_test(a, 0, b, 0, c, 0, P(5, 5), 50), 1);
    assert_int_equal(vp_power_test(a, 0, b, 0, c, 0, P(5, 5), 0), 1);
    assert_int_equal(vp_power_test(a, 0, b, 0, c, 0, P(20, 20), 0), -1);
    /* power: (20,20) is in conflict if its weight exceeds its power w.r.t. the orthocircle,
     * |(20,20) - (5,5)|^2 - 50 = 400 */
    assert_int_equal(vp_power_test(a, 0, b, 0, c, 0, P(20, 20), 400), 0);
    assert_int_equal(vp_power_test(a, 0, b, 0, c, 0, P(20, 20), 401), 1);
    assert_int_equal(vp_power_test(a, 0, b, 0, c, 0, P(20, 20), 399), -1);
}

/* Naive double evaluation of the textbook in-circle determinant | x y x^2+y^2 1 | on absolute
 * coordinates near 1000 m: the lifted values are near 2^53 and the products near 2^106. */
static double naive_det3(const double m[3][3])
{
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

static double naive_incircle(const vp_ipoint_t p[4])
{
    double det = 0.0;
    for (int i = 0; i < 4; i++) {
        double m[3][3];
        int r = 0;
        for (int k = 0; k < 4; k++) {
            if (k != i) {
                double x = (double)p[k].x, y = (double)p[k].y;
                m[r][0] = x;
                m[r][1] = y;
                m[r][2] = x * x + y * y;
                r++;
            }
        }
        det += (i % 2 == 1 ? 1.0 : -1.0) * naive_det3(m);
    }
    return det;
}

static void test_incircle_beats_naive_double(void **state)
{
    (void)state;
    const int64_t o = 1000 * 65536;
    /* a, b, c: circle of centre o + (0.5, 0), radius^2 1.25; d = o is inside */
    const vp_ipoint_t p[4] = {P(o + 1, o - 1), P(o + 1, o + 1), P(o, o + 1), P(o, o)};
    const int64_t w[4] = {0, 0, 0, 0};
    double naive = naive_incircle(p);
    int exact = oracle_power_big(p, w);
    printf("# near 1000 m: naive double determinant %g, exact sign %d\n", naive, exact);
    assert_int_equal(exact, 1);
    assert_int_equal(oracle_power_i128((const vp_ipoint_t[4]){P(1, -1), P(1, 1), P(0, 1), P(0, 0)}, w), 1);
    assert_true(naive < 0.0); /* naive double gets it wrong */
    assert_int_equal(vp_incircle(p[0], p[1], p[2], p[3]), exact);
    /* and a random sweep of such one-grid-unit configurations */
    int n = vp_test_iters(20000), wrong = 0;
    for (int it = 0; it < n; it++) {
        vp_ipoint_t q[4];
        for (int i = 0; i < 4; i++) {
            q[i] = P(o + vp_test_randint(-2, 2), o + vp_test_randint(-2, 2));
        }
        int s = vp_incircle(q[0], q[1], q[2], q[3]);
        assert_int_equal(s, oracle_power_big(q, w));
        double nv = naive_incircle(q);
        wrong += (nv > 0.0) - (nv < 0.0) != s;
    }
    printf("# naive double wrong in %d of %d one-unit configurations near 1000 m\n", wrong, n);
}

/* ---- power centre ------------------------------------------------------------------------------ */
/* vp_power_centre is the exact centre rounded once to nearest, ties to even. Where the library has a
 * 128-bit integer it evaluates it that way; vp_power_centre_portable is its 192-bit limb evaluation (the
 * only one on Cortex-M): both must agree bit for bit, and with the test's own rounding on centres it
 * knows exactly. */
static void check_centre_pair(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc)
{
    vp_vec2_t f = {0, 0}, q = {0, 0};
    bool okf = vp_power_centre(&a, wa, &b, wb, &c, wc, &f);
    bool okq = vp_power_centre_portable(&a, wa, &b, wb, &c, wc, &q);
    assert_int_equal(okf, okq);
    assert_int_equal(okf, vp_orient(a, b, c) != 0);
    if (okf) {
        if (memcmp(&f, &q, sizeof f) != 0) {
            printf("# centre of (%ld,%ld,%ld) (%ld,%ld,%ld) (%ld,%ld,%ld): %.17g %.17g against %.17g %.17g\n",
                   (long)a.x, (long)a.y, (long)wa, (long)b.x, (long)b.y, (long)wb, (long)c.x, (long)c.y,
                   (long)wc, (double)f.x, (double)f.y, (double)q.x, (double)q.y);
        }
        assert_memory_equal(&f, &q, sizeof f);
    }
}

static void test_power_centre_evaluations_agree(void **state)
{
    (void)state;
    int n = vp_test_iters(20000);
    for (int it = 0; it < n; it++) {
        vp_ipoint_t a, b, c;
        int64_t wa, wb, wc;
        switch (it % 5) {
        case 0: /* anywhere, any weights */
            a = P(rand_i32(), rand_i32()); b = P(rand_i32(), rand_i32()); c = P(rand_i32(), rand_i32());
            wa = rand_weight(); wb = rand_weight(); wc = rand_weight();
            break;
        case 1: /* a small map, radii up to 1 m */
            a = P(rand_small(), rand_small()); b = P(rand_small(), rand_small()); c = P(rand_small(), rand_small());
            wa = vp_test_randint(0, 1 << 16); wa *= wa;
            wb = vp_test_randint(0, 1 << 16); wb *= wb;
            wc = vp_test_randint(0, 1 << 16); wc *= wc;
            break;
        case 2: { /* near-collinear: c a grid unit or two off the line ab (centres far away) */
            int64_t ax = rand_small(), ay = rand_small(), dx = vp_test_randint(1, 1 << 12), dy = vp_test_randint(-4, 4);
            int64_t k = vp_test_randint(2, 200);
            a = P(ax, ay); b = P(ax + dx, ay + dy);
            c = P(ax + k * dx + vp_test_randint(-2, 2), ay + k * dy + vp_test_randint(-2, 2));
            wa = vp_test_randint(0, 1000); wb = vp_test_randint(0, 1000); wc = vp_test_randint(0, 1000);
            break;
        }
        case 3: { /* a tiny triangle far out (coordinates near the range's ends): many exact centres */
            int64_t ax = vp_test_randint(INT32_MAX / 2, INT32_MAX - 64), ay = -vp_test_randint(INT32_MAX / 2, INT32_MAX - 64);
            a = P(ax, ay); b = P(ax + 2 * vp_test_randint(1, 8), ay); c = P(ax, ay + 2 * vp_test_randint(1, 8));
            wa = wb = wc = 0;
            break;
        }
        default: /* huge weights: numerators near their bound */
            a = P(rand_i32(), rand_i32()); b = P(rand_i32(), rand_i32()); c = P(rand_i32(), rand_i32());
            wa = W62 - 1 - vp_test_randint(0, 1000); wb = vp_test_randint(0, 1000); wc = W62 - 1;
            break;
        }
        check_centre_pair(a, wa, b, wb, c, wc);
    }
}

/* Centres the test knows exactly: a = (0, 0), b = (1, 0), c = (0, 1) with wb = wc = 1 and wa = 2X put
 * the centre at (X, X) grid units. X at, beside and between the midpoints of two vp_real neighbours
 * checks the rounding: nearest, ties to even. */
static void test_power_centre_rounding_ties(void **state)
{
    (void)state;
    const int bits = (int)(sizeof(vp_real) == sizeof(float) ? 24 : 53);
    int n = vp_test_iters(4000);
    for (int it = 0; it < n; it++) {
        int t = (int)vp_test_randint(bits + 1, 60); /* X below 2^60: wa = 2X below 2^61 */
        int sh = t - bits;                          /* the ulp of X is 2^sh */
        int64_t mnt = vp_test_randint((int64_t)1 << (bits - 1), ((int64_t)1 << bits) - 1);
        int64_t half = (int64_t)1 << (sh - 1), off;
        int kind = it % 4;
        off = (kind == 0) ? half : (kind == 1) ? half - 1 : (kind == 2) ? half + 1 : vp_test_randint(0, 2 * half - 1);
        int64_t x = (mnt << sh) + off;
        vp_ipoint_t a = P(0, 0), b = P(1, 0), c = P(0, 1);
        vp_vec2_t got;
        assert_true(vp_power_centre(&a, 2 * x, &b, 1, &c, 1, &got));
        /* the expected: mnt or mnt + 1 at 2^sh, by the offset; a tie to the even one */
        int64_t up = (off > half || (off == half && (mnt & 1) != 0)) ? 1 : 0;
        vp_real want = (vp_real)ldexp((double)(mnt + up), sh - VP_GRID_BITS);
        assert_true(got.x == want);
        assert_true(got.y == want);
        check_centre_pair(a, 2 * x, b, 1, c, 1);
    }
}

/* ---- 1-D power test --------------------------------------------------------------------------- */

/* ---- the floating-point filter (VP_PRED_FILTER) ----------------------------------------------- */
/* The filter alone must never give a wrong sign (0 = uncertain is always allowed), must be uncertain on
 * every exactly degenerate input, and the filtered predicate must equal the exact one (the oracle kept
 * callable as vp_power_test_exact) and the independent big-integer / __int128 oracles. */
/* Without a filter (VP_PRED_FILTER 0, e.g. the Cortex-M0+ build) the same inputs check that the public
 * predicates are the exact ones and that every test goes to the exact path. */
typedef struct {
    int n, fell_back;
} filt_count_t;

/* checks one input; counts the fallbacks (filter uncertain) */
static void check_filter(const vp_ipoint_t p[4], const int64_t w[4], filt_count_t *c)
{
    int exact = vp_power_test_exact(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3]);
#if VP_PRED_FILTER
    int f = vp_power_test_filter(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3]);
    int fi = vp_incircle_filter(p[0], p[1], p[2], p[3]);
#else
    int f = 0, fi = 0; /* no filter in this build: always the exact path */
#endif
    int ei = vp_incircle_exact(p[0], p[1], p[2], p[3]);
    static const int64_t zero[4] = {0, 0, 0, 0};
    assert_int_equal(exact, oracle_power_big(p, w));
    assert_int_equal(ei, oracle_power_big(p, zero));
    if (f != 0) {
        assert_int_equal(f, exact); /* never wrong */
    }
    if (fi != 0) {
        assert_int_equal(fi, ei);
    }
    if (exact == 0) {
        assert_int_equal(f, 0); /* a zero determinant cannot be certified nonzero */
    }
    if (ei == 0) {
        assert_int_equal(fi, 0);
    }
    assert_int_equal(lib_power(p, w), exact);
    assert_int_equal(vp_incircle(p[0], p[1], p[2], p[3]), ei);
    c->n += 2;
    c->fell_back += (f == 0) + (fi == 0);
}

/* Random points of a 10 m map (grid units of 2^-16 m), radii up to 1 m: almost never uncertain. */
static void test_filter_random_rarely_falls_back(void **state)
{
    (void)state;
    int n = vp_test_iters(20000);
    filt_count_t c = {0, 0};
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        for (int k = 0; k < 4; k++) {
            p[k] = P(vp_test_randint(0, 10 << 16), vp_test_randint(0, 10 << 16));
            int64_t r = vp_test_randint(0, 1 << 16);
            w[k] = r * r;
        }
        if (vp_orient(p[0], p[1], p[2]) < 0) {
            vp_ipoint_t t = p[1];
            p[1] = p[2];
            p[2] = t;
        }
        check_filter(p, w, &c);
    }
    printf("# filter on random 10 m inputs: %d of %d tests fell back to the exact path\n", c.fell_back, c.n);
#if VP_PRED_FILTER
    assert_true(c.fell_back * 100 <= c.n); /* at most 1 %: the filter does decide */
#else
    assert_int_equal(c.fell_back, c.n);
#endif
    /* the same at full range */
    c.n = c.fell_back = 0;
    for (int it = 0; it < n; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        rand_full(p, w, it % 2);
        check_filter(p, w, &c);
    }
    printf("# filter on random full-range inputs: %d of %d fell back\n", c.fell_back, c.n);
#if VP_PRED_FILTER
    assert_true(c.fell_back * 100 <= c.n);
#else
    assert_int_equal(c.fell_back, c.n);
#endif
}

/* Adversarial: cocircular lattice points (exact zeros, and one grid step off the circle), near-collinear
 * triples, a map near 1000 m and points near +-VP_COORD_MAX: the filter must fall back where the sign
 * is too close to call, and every answer must still be exact. */
static void test_filter_adversarial(void **state)
{
    (void)state;
    filt_count_t c = {0, 0};
    int zeros = 0;
    const int64_t gmax = (int64_t)VP_COORD_MAX << VP_GRID_BITS;
    const int64_t origins[4][2] = {{0, 0}, {1000LL << 16, 1000LL << 16}, {gmax - 200, gmax - 200},
                                   {-gmax + 200, gmax - 200}};
    /* integer points on x^2 + y^2 = 5^2 * 13^2 = 4225 (many lattice points) */
    static const int64_t circ[][2] = {{65, 0}, {63, 16}, {60, 25}, {56, 33}, {52, 39}, {39, 52}, {33, 56},
                                      {25, 60}, {16, 63}, {0, 65}, {-16, 63}, {-25, 60}, {-33, 56}, {-39, 52},
                                      {-52, 39}, {-56, 33}, {-60, 25}, {-63, 16}, {-65, 0}, {-63, -16},
                                      {-60, -25}, {-56, -33}, {-52, -39}, {-39, -52}, {-33, -56}, {-25, -60},
                                      {-16, -63}, {0, -65}, {16, -63}, {25, -60}, {33, -56}, {39, -52},
                                      {52, -39}, {56, -33}, {60, -25}, {63, -16}};
    const int nc = (int)(sizeof circ / sizeof circ[0]);
    for (int o = 0; o < 4; o++) {
        int64_t ox = origins[o][0], oy = origins[o][1];
        {
            for (int it = 0; it < 400; it++) {
                int i0 = (int)vp_test_randint(0, nc - 1), i1 = (int)vp_test_randint(0, nc - 1),
                    i2 = (int)vp_test_randint(0, nc - 1), i3 = (int)vp_test_randint(0, nc - 1);
                vp_ipoint_t p[4] = {P(ox + circ[i0][0], oy + circ[i0][1]), P(ox + circ[i1][0], oy + circ[i1][1]),
                                    P(ox + circ[i2][0], oy + circ[i2][1]), P(ox + circ[i3][0], oy + circ[i3][1])};
                int64_t w[4] = {0, 0, 0, 0};
                if (it % 3 == 1) {
                    p[3].x += (int32_t)vp_test_randint(-1, 1); /* one grid step off the circle */
                    p[3].y += (int32_t)vp_test_randint(-1, 1);
                }
                if (it % 3 == 2) { /* equal weights: the same circle, radical centre unchanged */
                    w[0] = w[1] = w[2] = w[3] = vp_test_randint(0, W62 - 1);
                }
                if (vp_orient(p[0], p[1], p[2]) < 0) {
                    vp_ipoint_t t = p[1];
                    p[1] = p[2];
                    p[2] = t;
                }
                check_filter(p, w, &c);
                zeros += vp_power_test_exact(p[0], w[0], p[1], w[1], p[2], w[2], p[3], w[3]) == 0;
            }
        }
        /* near-collinear: a, b far apart, c and d within a grid step of the line ab */
        for (int it = 0; it < 400; it++) {
            int64_t dx = vp_test_randint(1, 4000), dy = vp_test_randint(-4000, 4000), k = vp_test_randint(2, 50);
            int64_t span = (o >= 2) ? 1 : 1000;
            vp_ipoint_t p[4] = {P(ox, oy), P(ox + dx * span, oy + dy * span),
                                P(ox + dx * k, oy + dy * k + vp_test_randint(-1, 1)),
                                P(ox + dx * (k + 1), oy + dy * (k + 1) + vp_test_randint(-1, 1))};
            int64_t w[4] = {vp_test_randint(0, 1 << 20), vp_test_randint(0, 1 << 20), vp_test_randint(0, 1 << 20),
                            vp_test_randint(0, 1 << 20)};
            if (o >= 2 && (p[1].x > gmax || p[2].x > gmax || p[3].x > gmax)) {
                continue;
            }
            if (vp_orient(p[0], p[1], p[2]) < 0) {
                vp_ipoint_t t = p[1];
                p[1] = p[2];
                p[2] = t;
            }
            check_filter(p, w, &c);
        }
    }
    /* whole-range extremes (differences beyond int32, the int64 conversion of the filter) */
    for (int it = 0; it < 2000; it++) {
        vp_ipoint_t p[4];
        int64_t w[4];
        rand_extreme(p, w);
        check_filter(p, w, &c);
    }
    printf("# filter on adversarial inputs: %d of %d fell back, %d exact zeros\n", c.fell_back, c.n, zeros);
    assert_true(zeros > 100);             /* the cocircular cases are there */
    assert_true(c.fell_back >= 2 * zeros); /* and each of them went to the exact path */
}

/* Every d of a lattice window around the circle through three lattice points near 1000 m (where the
 * naive double determinant is often wrong, test_incircle_beats_naive_double): exact zeros, near misses. */
static void test_filter_lattice_scan(void **state)
{
    (void)state;
    filt_count_t c = {0, 0};
    /* every d of a 9x9 lattice window around the circle through three lattice points, at 1000 m */
    int64_t o = 1000LL << 16;
    vp_ipoint_t a = P(o, o), b = P(o + 7, o + 1), cc = P(o + 2, o + 9);
    for (int64_t x = -2; x <= 11; x++) {
        for (int64_t y = -3; y <= 12; y++) {
            vp_ipoint_t p[4] = {a, b, cc, P(o + x, o + y)};
            int64_t w[4] = {0, 0, 0, 0};
            check_filter(p, w, &c);
        }
    }
    assert_true(c.n > 0);
}

static void test_power1d_random(void **state)
{
    (void)state;
    int n = vp_test_iters(50000);
    int between = 0;
    for (int it = 0; it < n; it++) {
        /* a line through a with a primitive-ish direction u; b and d at integer multiples */
        int64_t ux, uy;
        switch (it % 4) {
        case 0: ux = vp_test_randint(-3, 3); uy = 0; break;
        case 1: ux = 0; uy = vp_test_randint(-3, 3); break;
        case 2: ux = vp_test_randint(-5, 5); uy = vp_test_randint(-5, 5); break;
        default: ux = vp_test_randint(-40000, 40000); uy = vp_test_randint(-40000, 40000); break;
        }
        if (ux == 0 && uy == 0) {
            ux = 1;
        }
        int64_t mu = (ux < 0 ? -ux : ux) > (uy < 0 ? -uy : uy) ? (ux < 0 ? -ux : ux) : (uy < 0 ? -uy : uy);
        int64_t kmax = ((int64_t)INT32_MAX / 2) / mu;
        int64_t range = vp_test_randint(0, 3) == 0 ? 4 : kmax;
        if (range > kmax) {
            range = kmax;
        }
        int64_t ax = vp_test_randint(-(INT32_MAX / 2), INT32_MAX / 2);
        int64_t ay = vp_test_randint(-(INT32_MAX / 2), INT32_MAX / 2);
        int64_t kb = vp_test_randint(-range, range), kd = vp_test_randint(-range, range);
        if (kb == 0) {
            kb = 1;
        }
        vp_ipoint_t a = P(ax, ay), b = P(ax + kb * ux, ay + kb * uy), d = P(ax + kd * ux, ay + kd * uy);
        int64_t wa = 0, wb = 0, wd = 0;
        int s0 = vp_power_test1d(a, 0, b, 0, d, 0);
        assert_int_equal(s0, strictly_between(a, b, d) ? 1 : (kd == 0 || kd == kb) ? 0 : -1);
        assert_int_equal(s0, oracle_power1d(a, 0, b, 0, d, 0));
        between += s0 > 0;
        if (it % 2) {
            wa = rand_weight();
            wb = rand_weight();
            wd = rand_weight();
        } else {
            int64_t base = vp_test_randint(0, W62 / 2), uu = ux * ux + uy * uy;
            wa = base + uu * vp_test_randint(0, 4);
            wb = base + uu * vp_test_randint(0, 4);
            wd = base + uu * vp_test_randint(0, 4);
            if (wa >= W62 || wb >= W62 || wd >= W62) {
                wa = wb = wd = base;
            }
        }
        int s = vp_power_test1d(a, wa, b, wb, d, wd);
        assert_int_equal(s, oracle_power1d(a, wa, b, wb, d, wd));
        assert_int_equal(vp_power_test1d(b, wb, a, wa, d, wd), s); /* symmetric in a, b */
    }
    assert_true(between > 0);
}

static void test_power1d_cases(void **state)
{
    (void)state;
    const int32_t MX = INT32_MAX, MN = INT32_MIN;
    const int64_t W = W62 - 1;
    /* strictly between, endpoints, outside; horizontal, vertical, diagonal */
    assert_int_equal(vp_power_test1d(P(0, 0), 0, P(4, 0), 0, P(2, 0), 0), 1);
    assert_int_equal(vp_power_test1d(P(0, 0), 0, P(4, 0), 0, P(4, 0), 0), 0);
    assert_int_equal(vp_power_test1d(P(0, 0), 0, P(4, 0), 0, P(0, 0), 0), 0);
    assert_int_equal(vp_power_test1d(P(0, 0), 0, P(4, 0), 0, P(5, 0), 0), -1);
    assert_int_equal(vp_power_test1d(P(4, 0), 0, P(0, 0), 0, P(-1, 0), 0), -1);
    assert_int_equal(vp_power_test1d(P(3, 9), 0, P(3, -9), 0, P(3, 1), 0), 1);
    assert_int_equal(vp_power_test1d(P(3, 9), 0, P(3, -9), 0, P(3, 10), 0), -1);
    assert_int_equal(vp_power_test1d(P(1, 1), 0, P(7, -5), 0, P(4, -2), 0), 1);
    /* the full range */
    assert_int_equal(vp_power_test1d(P(MN, MN), 0, P(MX, MX), 0, P(0, 0), 0), 1);
    assert_int_equal(vp_power_test1d(P(MN, MN), 0, P(MX - 1, MX - 1), 0, P(MX, MX), 0), -1);
    assert_int_equal(vp_power_test1d(P(MN, 0), 0, P(MX, 0), 0, P(MX - 1, 0), 0), 1);
    /* weights: the midpoint of ab (|a-b| = 2) with equal end weights is in conflict iff wd > w - 1 */
    assert_int_equal(vp_power_test1d(P(0, 0), 10, P(2, 0), 10, P(1, 0), 9), 0);
    assert_int_equal(vp_power_test1d(P(0, 0), 10, P(2, 0), 10, P(1, 0), 8), -1);
    assert_int_equal(vp_power_test1d(P(0, 0), 10, P(2, 0), 10, P(1, 0), 10), 1);
    /* outside the segment but heavy enough: in conflict */
    assert_int_equal(vp_power_test1d(P(0, 0), 0, P(2, 0), 0, P(3, 0), 4), 1);
    assert_int_equal(vp_power_test1d(P(0, 0), 0, P(2, 0), 0, P(3, 0), 3), 0);
    /* weights near 2^62 and the extreme coordinates */
    assert_int_equal(vp_power_test1d(P(MN, MN), W, P(MX, MX), W, P(0, 0), W), 1);
    assert_int_equal(vp_power_test1d(P(MN, MN), 0, P(MX, MX), 0, P(MX, MX), W), 1);
    assert_int_equal(vp_power_test1d(P(MN, MN), W, P(MX, MX), W, P(MX, MX), 0), -1);
    assert_int_equal(vp_power_test1d(P(MN, MN), W, P(MX, MX), W - 1, P(0, 0), 0),
                     oracle_power1d(P(MN, MN), W, P(MX, MX), W - 1, P(0, 0), 0));
    /* not collinear or a == b: unspecified but defined (must not trap under UBSan) */
    (void)vp_power_test1d(P(0, 0), 0, P(1, 0), 0, P(5, 7), 0);
    (void)vp_power_test1d(P(MN, MX), W, P(MN, MX), 0, P(MX, MN), W);
}

/* ---- grid conversion -------------------------------------------------------------------------- */

/* the oracle: nearest integer of x = v * 2^VP_GRID_BITS, ties toward +infinity, via llround (ties away
 * from zero) and a correction of the negative ties */
static int32_t oracle_grid(double x)
{
    long long k = llround(x);
    if (x < 0.0 && (double)k - x == -0.5) {
        k += 1;
    }
    return (int32_t)k;
}

static void test_grid_from_real_cases(void **state)
{
    (void)state;
    int32_t g = 12345;
    const vp_real S = (vp_real)(1 << VP_GRID_BITS);
    assert_int_equal(vp_grid_from_real((vp_real)NAN, &g), VP_ERR_INVALID);
    assert_int_equal(vp_grid_from_real(VP_REAL_INF, &g), VP_ERR_INVALID);
    assert_int_equal(vp_grid_from_real(-VP_REAL_INF, &g), VP_ERR_INVALID);
    assert_int_equal(g, 12345); /* untouched on error */
    /* the VP_COORD_MAX boundary */
    const vp_real cmax = (vp_real)VP_COORD_MAX;
    assert_int_equal(vp_grid_from_real(cmax, &g), VP_OK);
    assert_int_equal(g, (int32_t)((int64_t)VP_COORD_MAX << VP_GRID_BITS));
    assert_int_equal(vp_grid_from_real(-cmax, &g), VP_OK);
    assert_int_equal(g, -(int32_t)((int64_t)VP_COORD_MAX << VP_GRID_BITS));
#ifdef VP_REAL_FLOAT
    vp_real above = nextafterf(cmax, INFINITY), below = nextafterf(cmax, 0.0f);
#else
    vp_real above = nextafter(cmax, INFINITY), below = nextafter(cmax, 0.0);
#endif
    assert_int_equal(vp_grid_from_real(above, &g), VP_ERR_RANGE);
    assert_int_equal(vp_grid_from_real(-above, &g), VP_ERR_RANGE);
    assert_int_equal(vp_grid_from_real((vp_real)1e30f, &g), VP_ERR_RANGE);
    assert_int_equal(vp_grid_from_real(below, &g), VP_OK);
    assert_int_equal(g, oracle_grid((double)below * (double)(1 << VP_GRID_BITS)));
    /* rounding: ties go up (floor(x + 1/2)), everything else to the nearest */
    const struct {
        vp_real x;
        int32_t want;
    } r[] = {{0.5f, 1},   {-0.5f, 0},   {1.5f, 2},       {-1.5f, -1},      {2.5f, 3},   {-2.5f, -2},
             {0.49f, 0},  {-0.49f, 0},  {0.51f, 1},      {-0.51f, -1},     {0.0f, 0},   {-0.0f, 0},
             {1.0f, 1},   {-1.0f, -1},  {1000.25f, 1000}, {-1000.75f, -1001}, {65535.5f, 65536}};
    for (size_t i = 0; i < sizeof r / sizeof r[0]; i++) {
        assert_int_equal(vp_grid_from_real(r[i].x / S, &g), VP_OK);
        assert_int_equal(g, r[i].want);
    }
    /* the largest value below 1/2 grid unit: floor(x + 0.5) would give 1 (x + 0.5 rounds up to 1.0) */
#ifdef VP_REAL_FLOAT
    vp_real just_below_half = nextafterf(0.5f, 0.0f);
#else
    vp_real just_below_half = nextafter(0.5, 0.0);
#endif
    assert_true(just_below_half + (vp_real)0.5 == (vp_real)1.0); /* the naive formula's trap */
    assert_int_equal(vp_grid_from_real(just_below_half / S, &g), VP_OK);
    assert_int_equal(g, 0);
    assert_int_equal(vp_grid_from_real(-just_below_half / S, &g), VP_OK);
    assert_int_equal(g, 0);
#ifdef VP_REAL_FLOAT
    vp_real below_1_5 = nextafterf(1.5f, 0.0f);
#else
    vp_real below_1_5 = nextafter(1.5, 0.0);
#endif
    assert_int_equal(vp_grid_from_real(below_1_5 / S, &g), VP_OK);
    assert_int_equal(g, 1);
    assert_int_equal(vp_grid_from_real(-below_1_5 / S, &g), VP_OK);
    assert_int_equal(g, -1);
    /* to_real */
    assert_true(vp_grid_to_real(65536 * 7) == (vp_real)7.0);
    assert_true(vp_grid_to_real(-32768) == (vp_real)-0.5);
    assert_true(vp_grid_to_real(1) == (vp_real)1.0 / S);
    assert_true(vp_grid_to_real(INT32_MAX) == (vp_real)INT32_MAX / S);
}

static void test_grid_from_real_random(void **state)
{
    (void)state;
    int n = vp_test_iters(200000);
    for (int it = 0; it < n; it++) {
        vp_real v;
        switch (it % 3) {
        case 0: v = (vp_real)vp_test_uniform(-VP_COORD_MAX, VP_COORD_MAX); break;
        case 1: v = (vp_real)vp_test_uniform(-2.0, 2.0); break;
        default: v = (vp_real)((double)vp_test_randint(-200000, 200000) / 131072.0); break; /* ties */
        }
        int32_t g;
        assert_int_equal(vp_grid_from_real(v, &g), VP_OK);
        assert_int_equal(g, oracle_grid((double)v * (double)(1 << VP_GRID_BITS)));
        /* back and forth: exact in double, and in float while |g| < 2^24 */
        int32_t h = (int32_t)vp_test_randint(-((int64_t)VP_COORD_MAX << VP_GRID_BITS),
                                             (int64_t)VP_COORD_MAX << VP_GRID_BITS);
#ifdef VP_REAL_FLOAT
        h /= 128; /* below 2^24 */
#endif
        int32_t back;
        assert_int_equal(vp_grid_from_real(vp_grid_to_real(h), &back), VP_OK);
        assert_int_equal(back, h);
    }
}

static void test_grid_weight(void **state)
{
    (void)state;
    int64_t w = 77;
    const vp_real S = (vp_real)(1 << VP_GRID_BITS);
    assert_int_equal(vp_grid_weight((vp_real)NAN, &w), VP_ERR_INVALID);
    assert_int_equal(vp_grid_weight(VP_REAL_INF, &w), VP_ERR_INVALID);
    assert_int_equal(vp_grid_weight(-VP_REAL_INF, &w), VP_ERR_INVALID);
    assert_int_equal(vp_grid_weight((vp_real)-1.0, &w), VP_ERR_INVALID);
    assert_int_equal(vp_grid_weight((vp_real)-1e-30f, &w), VP_ERR_INVALID);
    assert_int_equal(vp_grid_weight((vp_real)(VP_COORD_MAX + 1), &w), VP_ERR_RANGE);
    assert_int_equal(w, 77);
    assert_int_equal(vp_grid_weight((vp_real)0.0, &w), VP_OK);
    assert_true(w == 0);
    assert_int_equal(vp_grid_weight((vp_real)-0.0, &w), VP_OK);
    assert_true(w == 0);
    assert_int_equal(vp_grid_weight((vp_real)1.0, &w), VP_OK);
    assert_true(w == (int64_t)1 << (2 * VP_GRID_BITS));
    assert_int_equal(vp_grid_weight((vp_real)2.5f / S, &w), VP_OK); /* r_grid = 3 */
    assert_true(w == 9);
    assert_int_equal(vp_grid_weight((vp_real)VP_COORD_MAX, &w), VP_OK);
    int64_t gmax = (int64_t)VP_COORD_MAX << VP_GRID_BITS;
    assert_true(w == gmax * gmax);
    assert_true(w < W62);
    for (int it = 0; it < vp_test_iters(20000); it++) {
        vp_real r = (vp_real)vp_test_uniform(0.0, VP_COORD_MAX);
        int32_t g;
        assert_int_equal(vp_grid_weight(r, &w), VP_OK);
        assert_int_equal(vp_grid_from_real(r, &g), VP_OK);
        assert_true(w == (int64_t)g * g);
        assert_int_equal(g, oracle_grid((double)r * (double)(1 << VP_GRID_BITS)));
    }
}

int main(void)
{
    (void)vp_test_seed(); /* printed once, before the tests */
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_orient_random),
        cmocka_unit_test(test_dot_random),
        cmocka_unit_test(test_orient_cases),
        cmocka_unit_test(test_power_cmp_random),
        cmocka_unit_test(test_power_diff_random),
        cmocka_unit_test(test_power_random_full),
        cmocka_unit_test(test_power_random_extreme),
        cmocka_unit_test(test_power_random_small),
        cmocka_unit_test(test_power_invariances),
        cmocka_unit_test(test_incircle_cocircular),
        cmocka_unit_test(test_power_cases),
        cmocka_unit_test(test_incircle_beats_naive_double),
        cmocka_unit_test(test_filter_random_rarely_falls_back),
        cmocka_unit_test(test_filter_adversarial),
        cmocka_unit_test(test_filter_lattice_scan),
        cmocka_unit_test(test_power_centre_evaluations_agree),
        cmocka_unit_test(test_power_centre_rounding_ties),
        cmocka_unit_test(test_power1d_random),
        cmocka_unit_test(test_power1d_cases),
        cmocka_unit_test(test_grid_from_real_cases),
        cmocka_unit_test(test_grid_from_real_random),
        cmocka_unit_test(test_grid_weight),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
