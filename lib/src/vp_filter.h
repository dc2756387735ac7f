/*
 * vp_filter.h — the floating-point filter of the in-circle and power tests, and the 128-bit orientation
 * (internal to lib/src: the predicates' public tests and the triangulation's conflict test and walk
 * evaluate them, the latter inline). The exact integer evaluation (vp_predicates.c) decides whenever
 * the filter returns 0.
 */
#ifndef VP_FILTER_H
#define VP_FILTER_H

#include "voroplan/voroplan.h"

/* Where the compiler has a 128-bit integer (64-bit hosts: gcc, clang), the orientation is one
 * difference of two exact products in it instead of the portable comparison of two sign-magnitude
 * products (the same exact sign, about a fifth of the instructions). VP_NO_INT128 keeps the portable
 * code everywhere; the Cortex-M targets have no 128-bit type and run it (their unit tests under QEMU
 * check it as the host's check the 128-bit one). */
#if defined(__SIZEOF_INT128__) && !defined(VP_NO_INT128)
#define VP_HAVE_INT128 1
__extension__ typedef __int128 vp_i128;
__extension__ typedef unsigned __int128 vp_u128;
#else
#define VP_HAVE_INT128 0
#endif

/* The orientation, inline where a 128-bit integer exists (each difference below 2^32, each product
 * below 2^64, their difference below 2^65: exact); vp_orient elsewhere. */
static inline int vp_orient_inline(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c)
{
#if VP_HAVE_INT128
    vp_i128 d = (vp_i128)((int64_t)b.x - a.x) * ((int64_t)c.y - a.y) -
                (vp_i128)((int64_t)b.y - a.y) * ((int64_t)c.x - a.x);
    return (d > 0) - (d < 0);
#else
    return vp_orient(a, b, c);
#endif
}

/* The filter's number type, its scale factors and its error-bound factor 32 u (u = 2^-53 for double,
 * 2^-24 for float): see the proof below and in docs/performance.md. */
#if VP_PRED_FILTER == 1
typedef double vp_ft;
#define VP_FT_S1 0x1p-16
#define VP_FT_S2 0x1p-32
#define VP_FT_BOUND 0x1p-48
#define VP_FT_FABS(x) fabs(x) /* one AND of the sign bit, no branch (a compare-and-negate is a branch on a
                               * random sign: mispredicted half the time) */
#elif VP_PRED_FILTER == 2
typedef float vp_ft;
#define VP_FT_S1 0x1p-16f
#define VP_FT_S2 0x1p-32f
#define VP_FT_BOUND 0x1p-19f
#define VP_FT_FABS(x) fabsf(x) /* vabs.f32 on the M4F */
#elif VP_PRED_FILTER != 0
#error "VP_PRED_FILTER must be 0, 1 or 2"
#endif

#define VP_FT_W62 ((uint64_t)1 << 62) /* the contract's weights are below this */

/* Semi-static filter in the style of Shewchuk's and CGAL's: the power determinant
 *     det = L_a m(b, c) + L_b m(c, a) + L_c m(a, b),  L_p = |p - d|^2 - (w_p - w_d),  m = 2x2 minor,
 * is evaluated in vp_ft from the coordinate differences (scaled by 2^-16) and the weight differences
 * (scaled by 2^-32), together with its permanent P (the same expression over the absolute values of
 * every product), and its sign is returned only when |det~| > 32 u P~ (~: computed). Why that is safe:
 *   - model: every +, -, * returns the exact result of its operands times (1 + d), |d| <= u (IEEE
 *     round to nearest; a fused multiply-add only removes a rounding). Integer-to-vp_ft conversions
 *     may round either way (C99 6.3.1.4): |d| < 2u. Scaling by a power of two is exact: every value is
 *     a multiple of 2^-64 (so never subnormal) and below 2^74 (never overflows; float holds 2^127);
 *   - det~ expands into the monomials of det (in the exact differences) each times a product of at most
 *     4 conversion factors (one per leaf of the monomial) and 8 operation factors (3 in L, 2 in m, the
 *     product, 2 in the sum), so |det~ - det| <= ((1 + 2u)^4 (1 + u)^8 - 1) P <= 16.1 u P, where P is
 *     the exact sum of the monomials' magnitudes;
 *   - P~ is computed by the same tree over magnitudes: P~ >= (1 - 2u)^4 (1 - u)^8 P, so
 *     P <= (1 + 16.1 u) P~ and |det~ - det| < 16.2 u P~ < 32 u P~ = bound (a product by a power of
 *     two: exact). If |det~| > bound, det has the sign of det~. Otherwise the exact path decides.
 * A difference beyond int32 (only near |coordinates| = VP_COORD_MAX) is converted from int64 (a call
 * on Cortex-M, rare); a weight outside [0, 2^62) sends the test to the exact path. */
#if VP_PRED_FILTER
/* (a - b) * 2^-16, one rounding at most (none in double: |a - b| < 2^33) */
static inline vp_ft vp_ft_diff(int32_t a, int32_t b)
{
#if VP_PRED_FILTER == 1
    /* double holds every int32 and every difference of two (< 2^33) exactly: no rounding, no branch */
    return ((double)a - (double)b) * VP_FT_S1;
#else
    int64_t d = (int64_t)a - b;
    if (d >= INT32_MIN && d <= INT32_MAX) {
        return (vp_ft)(int32_t)d * VP_FT_S1; /* int32 -> float: one instruction on an FPU */
    }
    return (vp_ft)d * VP_FT_S1;
#endif
}

/* (wp - wd) * 2^-32 for weights in [0, 2^62) (the difference is exact in int64) */
static inline vp_ft vp_ft_weight(int64_t wp, int64_t wd)
{
    int64_t d = wp - wd;
#if VP_PRED_FILTER == 1
    return (vp_ft)d * VP_FT_S2; /* int64 -> double: one instruction on a 64-bit host, one rounding */
#else
    if (d >= INT32_MIN && d <= INT32_MAX) {
        return (vp_ft)(int32_t)d * VP_FT_S2; /* a call on Cortex-M only beyond int32 */
    }
    return (vp_ft)d * VP_FT_S2;
#endif
}

/* The filtered sign of the power determinant of a, b, c against d, lw_i the scaled w_i - w_d; 0 when
 * uncertain. */
static inline int vp_ft_power(const vp_ipoint_t *a, const vp_ipoint_t *b, const vp_ipoint_t *c,
                              const vp_ipoint_t *d, vp_ft lw0, vp_ft lw1, vp_ft lw2)
{
    vp_ft ax = vp_ft_diff(a->x, d->x), ay = vp_ft_diff(a->y, d->y);
    vp_ft bx = vp_ft_diff(b->x, d->x), by = vp_ft_diff(b->y, d->y);
    vp_ft cx = vp_ft_diff(c->x, d->x), cy = vp_ft_diff(c->y, d->y);
    vp_ft p1 = bx * cy, p2 = by * cx, p3 = cx * ay, p4 = cy * ax, p5 = ax * by, p6 = ay * bx;
    vp_ft sa = ax * ax + ay * ay, sb = bx * bx + by * by, sc = cx * cx + cy * cy;
    vp_ft det = (sa - lw0) * (p1 - p2) + (sb - lw1) * (p3 - p4) + (sc - lw2) * (p5 - p6);
    vp_ft perm;
#define VP_FT_ABS(x) VP_FT_FABS(x)
    perm = (sa + VP_FT_ABS(lw0)) * (VP_FT_ABS(p1) + VP_FT_ABS(p2)) +
           (sb + VP_FT_ABS(lw1)) * (VP_FT_ABS(p3) + VP_FT_ABS(p4)) +
           (sc + VP_FT_ABS(lw2)) * (VP_FT_ABS(p5) + VP_FT_ABS(p6));
#undef VP_FT_ABS
    perm *= VP_FT_BOUND;
    if (det > perm) {
        return 1;
    }
    if (det < -perm) {
        return -1;
    }
    return 0;
}

/* The filtered power test (vp_power_test's contract): +1 / -1 when certain, 0 when uncertain or a
 * weight lies outside [0, 2^62) (the exact path takes any int64). */
static inline int vp_ft_weighted(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb,
                                 const vp_ipoint_t *c, int64_t wc, const vp_ipoint_t *d, int64_t wd)
{
    if (((uint64_t)wa | (uint64_t)wb | (uint64_t)wc | (uint64_t)wd) >= VP_FT_W62) {
        return 0; /* VP_FT_W62 is a power of two: one OR tests all four */
    }
    return vp_ft_power(a, b, c, d, (wa == wd) ? (vp_ft)0 : vp_ft_weight(wa, wd),
                       (wb == wd) ? (vp_ft)0 : vp_ft_weight(wb, wd), (wc == wd) ? (vp_ft)0 : vp_ft_weight(wc, wd));
}

/* The filtered in-circle test: the same evaluation with the weight terms 0 (so the same bound). */
static inline int vp_ft_unweighted(const vp_ipoint_t *a, const vp_ipoint_t *b, const vp_ipoint_t *c,
                                   const vp_ipoint_t *d)
{
    return vp_ft_power(a, b, c, d, (vp_ft)0, (vp_ft)0, (vp_ft)0);
}
#endif /* VP_PRED_FILTER */

#endif /* VP_FILTER_H */
