/*
 * vp_predicates.c — exact geometric predicates on grid points, and the snapping of reals to the grid.
 * Contract: include/voroplan/vp_predicates.h.
 *
 * Every predicate is the sign of a polynomial in the integer inputs, evaluated exactly in fixed-width
 * two's complement integers of 32-bit limbs: factors (lifted terms, 2x2 minors, parameter differences)
 * in 96 bits (vp_factor_t), the determinant in a 192-bit accumulator (vp_wide_t) to which each product
 * of two factor magnitudes is added or subtracted limb product by limb product. Portable C99 (a
 * 128-bit integer only as an option for the orientation, VP_HAVE_INT128), no floating point, no heap, no recursion, no division; every loop is bounded by a limb
 * count. Orientation and dot products need no wide type: they compare two products of 32-bit
 * magnitudes, each held as a sign and a uint64_t (or, where the compiler has one, a difference in a
 * 128-bit integer: VP_HAVE_INT128 below; the only non-C99 construct, and optional).
 *
 * Why nothing overflows, for ANY int32 coordinates and ANY int64 weights (more than the contract's
 * 0 <= w < 2^62):
 *   - a coordinate difference lies in [-(2^32 - 1), 2^32 - 1]: its magnitude fits a uint32_t, the
 *     product of two magnitudes fits a uint64_t ((2^32 - 1)^2 < 2^64);
 *   - a 2x2 minor (p-d) x (q-d) is a difference of two such products: |minor| < 2^65;
 *   - a lifted term |p-d|^2 - wp + wd: |.| < 2 * 2^64 + 2 * 2^63 = 2^66 (< 2^65 + 2^62 in contract);
 *   - a 1-D parameter difference: |t_b - t_d| < 2^32;
 *     so every factor is below 2^66 in magnitude and exact in 96 bits (which hold up to 2^95);
 *   - the power determinant is a sum of three products minor * lifted term: |det| < 3 * 2^131 < 2^133
 *     (inputs in range do reach |det| >= 2^127, beyond a signed 128-bit integer: see the tests);
 *   - the 1-D test: two products lifted term * parameter difference: < 2 * 2^98 = 2^99.
 * The accumulator computes modulo 2^192, so whatever its partial sums, it ends holding the exact
 * determinant as long as |det| < 2^191: true with a margin of 2^58.
 */
#include "voroplan/voroplan.h"
#include "vp_filter.h"


/* ---- declarations ---------------------------------------------------------------------------- */


#define VP_WIDE_LIMBS 6 /* the accumulator: 6 x 32 = 192 bits */
#define VP_FACTOR_LIMBS 3 /* a factor (lifted term, minor, parameter difference): 96 bits */

/* A signed integer of 192 bits, two's complement, least significant limb first. */
typedef struct {
    uint32_t w[VP_WIDE_LIMBS];
} vp_wide_t;

/* A signed factor of 96 bits, two's complement; every factor here is below 2^66 in magnitude. */
typedef struct {
    uint32_t w[VP_FACTOR_LIMBS];
} vp_factor_t;

/* Limb arrays of n limbs, two's complement (the helpers serve both sizes). */
static void vp_limbs_zero(uint32_t *r, int n);
static void vp_limbs_addsub(uint32_t *r, int n, uint64_t v, uint32_t ext, int subtract);
static void vp_limbs_add_i64(uint32_t *r, int n, int64_t v, int subtract);
static void vp_limbs_neg(uint32_t *r, int n);
static int vp_limbs_sign(const uint32_t *a, int n);
static int vp_factor_abs(vp_factor_t *f);
static void vp_wide_mac(vp_wide_t *acc, const vp_factor_t *a, const vp_factor_t *b, int negative);
static void vp_wide_mac_signed(vp_wide_t *acc, vp_factor_t a, vp_factor_t b, int negative);
static void vp_factor_set(vp_factor_t *f, int64_t v);
static vp_real vp_limbs_real(uint32_t *w, int n);
static int vp_quot_rem(const vp_wide_t *n, const vp_factor_t *d, uint64_t m, int e, vp_real dr, vp_real p2,
                       vp_real *t);
static vp_real vp_quot_round(vp_wide_t *n, const vp_factor_t *d, vp_real dr);
static bool vp_centre_terms(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb, const vp_ipoint_t *c,
                            int64_t wc, vp_wide_t *nx, vp_wide_t *ny, vp_factor_t *m);

static uint32_t vp_mag(int64_t d);
static int vp_sgn(int64_t d);
static int vp_cmp_products(int32_t a0, int32_t a1, int32_t b0, int32_t b1, int32_t c0, int32_t c1,
                           int32_t d0, int32_t d1);
static void vp_minor(vp_factor_t *r, const vp_ipoint_t *p, const vp_ipoint_t *q, const vp_ipoint_t *d);
static void vp_lift(vp_factor_t *r, const vp_ipoint_t *p, int64_t wp, const vp_ipoint_t *d, int64_t wd);
static void vp_power_term(vp_wide_t *acc, const vp_ipoint_t *const pts[4], const int64_t w[4], int i);
static int vp_power_sign(const vp_ipoint_t *const pts[4], const int64_t w[4]);
static int vp_power1d_sign(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb,
                           const vp_ipoint_t *d, int64_t wd);
static vp_err_t vp_grid_round(vp_real v, int32_t *out);
#if VP_PRED_FILTER
static int vp_ft_filter(const vp_ipoint_t *const pts[4], const int64_t w[4]);
static int vp_ft_filter0(const vp_ipoint_t *const pts[4]);
#endif

/* The grid must hold every accepted coordinate: VP_COORD_MAX * 2^VP_GRID_BITS <= INT32_MAX. */
VP_STATIC_ASSERT(VP_GRID_BITS >= 0 && VP_GRID_BITS <= 30, grid_bits_in_range);
VP_STATIC_ASSERT((int64_t)VP_COORD_MAX * ((int64_t)1 << VP_GRID_BITS) <= (int64_t)INT32_MAX,
                 grid_fits_int32);

#define VP_GRID_SCALE ((vp_real)((int32_t)1 << VP_GRID_BITS))
#define VP_LIMB_SCALE VP_REAL(4294967296.0) /* 2^32 */

/* ---- wide integers ----------------------------------------------------------------------------- */
/* Only 32-bit additions with carries by comparison: cheap on a Cortex-M0 without 64-bit registers. */

static void vp_limbs_zero(uint32_t *r, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        r[i] = 0u;
    }
}

/* r += v or r -= v (mod 2^(32 n)), v the n-limb value with limbs lo32(v), hi32(v), ext, ext, ...
 * (ext = 0 for an unsigned v, 0 or 0xFFFFFFFF for a sign-extended one); n >= 2. */
static void vp_limbs_addsub(uint32_t *r, int n, uint64_t v, uint32_t ext, int subtract)
{
    uint32_t carry = 0u; /* the borrow when subtracting; 0 or 1 */
    int i;
    for (i = 0; i < n; i++) {
        uint32_t x = r[i];
        uint32_t a = (i == 0) ? (uint32_t)v : (i == 1) ? (uint32_t)(v >> 32) : ext;
        uint32_t t, c;
        if (subtract) {
            t = x - a;
            c = (x < a) ? 1u : 0u;
            c |= (t < carry) ? 1u : 0u; /* both cannot borrow: x < a leaves t >= 1 */
            r[i] = t - carry;
        } else {
            t = x + a;
            c = (t < a) ? 1u : 0u;
            r[i] = t + carry;
            c |= (r[i] < carry) ? 1u : 0u; /* both cannot carry: a wrapped sum is <= 2^32 - 2 */
        }
        carry = c;
    }
}

/* r += v or r -= v for a signed v */
static void vp_limbs_add_i64(uint32_t *r, int n, int64_t v, int subtract)
{
    /* the conversion to uint64_t is defined (mod 2^64): the two's complement bit pattern */
    vp_limbs_addsub(r, n, (uint64_t)v, (v < 0) ? 0xFFFFFFFFu : 0u, subtract);
}

/* r = -r (mod 2^(32 n)) */
static void vp_limbs_neg(uint32_t *r, int n)
{
    uint32_t carry = 1u;
    int i;
    for (i = 0; i < n; i++) {
        r[i] = ~r[i] + carry;
        carry = (carry != 0u && r[i] == 0u) ? 1u : 0u;
    }
}

static int vp_limbs_sign(const uint32_t *a, int n)
{
    uint32_t any = 0u;
    int i;
    if ((a[n - 1] & 0x80000000u) != 0u) {
        return -1;
    }
    for (i = 0; i < n; i++) {
        any |= a[i];
    }
    return (any != 0u) ? 1 : 0;
}

/* Replace f by |f|; returns 1 if f was negative. */
static int vp_factor_abs(vp_factor_t *f)
{
    if (vp_limbs_sign(f->w, VP_FACTOR_LIMBS) < 0) {
        vp_limbs_neg(f->w, VP_FACTOR_LIMBS);
        return 1;
    }
    return 0;
}

/* acc += a * b, or acc -= a * b if negative; a and b magnitudes. Schoolbook: each 64-bit limb product
 * is added at its limb (i + j <= 4, so two limbs at least remain) with the carry run to the top. */
static void vp_wide_mac(vp_wide_t *acc, const vp_factor_t *a, const vp_factor_t *b, int negative)
{
    int i, j;
    for (i = 0; i < VP_FACTOR_LIMBS; i++) {
        for (j = 0; j < VP_FACTOR_LIMBS; j++) {
            if (a->w[i] != 0u && b->w[j] != 0u) {
                vp_limbs_addsub(&acc->w[i + j], VP_WIDE_LIMBS - (i + j), (uint64_t)a->w[i] * b->w[j], 0u,
                                negative);
            }
        }
    }
}

/* acc += a * b, or acc -= a * b if negative; a and b signed. */
static void vp_wide_mac_signed(vp_wide_t *acc, vp_factor_t a, vp_factor_t b, int negative)
{
    int flip = vp_factor_abs(&a) != vp_factor_abs(&b);
    vp_wide_mac(acc, &a, &b, flip != negative);
}

/* f = v */
static void vp_factor_set(vp_factor_t *f, int64_t v)
{
    vp_limbs_zero(f->w, VP_FACTOR_LIMBS);
    vp_limbs_add_i64(f->w, VP_FACTOR_LIMBS, v, 0);
}

/* The n-limb integer w rounded to vp_real (w becomes its magnitude): one rounding per limb, the sign
 * kept, 0 only for 0. */
static vp_real vp_limbs_real(uint32_t *w, int n)
{
    int neg = vp_limbs_sign(w, n) < 0, i;
    vp_real v = VP_REAL(0.0);
    if (neg) {
        vp_limbs_neg(w, n);
    }
    for (i = n - 1; i >= 0; i--) {
        v = v * VP_LIMB_SCALE + (vp_real)w[i];
    }
    return neg ? -v : v;
}

/* Mantissa bits of vp_real, and its exponent functions. */
#ifdef VP_REAL_FLOAT
#define VP_REAL_BITS 24
#define VP_FREXP(x, e) frexpf((x), (e))
#define VP_LDEXP(x, e) ldexpf((x), (e))
#else
#define VP_REAL_BITS 53
#define VP_FREXP(x, e) frexp((x), (e))
#define VP_LDEXP(x, e) ldexp((x), (e))
#endif
#define VP_MANT_LO ((uint64_t)1 << (VP_REAL_BITS - 1)) /* the least mantissa of a binade */
/* Conversions between vp_real and the mantissa m (< 2^(VP_REAL_BITS + 1)) or the rounding step j (a few
 * units): through 32 bits where they fit (float), so that a float build needs no 64-bit conversion
 * (on Cortex-M, libgcc's __aeabi_f2ulz and __aeabi_f2lz go through double and pull in the soft-double
 * library, 1.5 KB of flash); 64-bit casts in double. */
#if VP_REAL_BITS < 31
typedef int32_t vp_step_t;
#define VP_REAL_TO_MANT(x) ((uint64_t)(uint32_t)(x))
#define VP_MANT_TO_REAL(m) ((vp_real)(uint32_t)(m))
#else
typedef int64_t vp_step_t;
#define VP_REAL_TO_MANT(x) ((uint64_t)(x))
#define VP_MANT_TO_REAL(m) ((vp_real)(m))
#endif
#define VP_REAL_TO_STEP(x) ((vp_step_t)(x))
#define VP_STEP_TO_REAL(j) ((vp_real)(j))

/* a <<= k (mod 2^192), 0 <= k */
static void vp_wide_shl(vp_wide_t *a, int k)
{
    int limbs = k >> 5, bits = k & 31, i;
    for (i = VP_WIDE_LIMBS - 1; i >= 0; i--) {
        uint32_t hi = (i - limbs >= 0) ? a->w[i - limbs] : 0u, lo = (i - limbs >= 1) ? a->w[i - limbs - 1] : 0u;
        a->w[i] = (bits != 0) ? (hi << bits) | (lo >> (32 - bits)) : hi;
    }
}

/* sign(n - d m 2^e) for n >= 0, d > 0 (a magnitude, dr its rounded value), m < 2^56, p2 = 2^e; exact
 * (formed times 2^-min(e, 0), every term an integer, below 2^191 where m 2^e is within a few ulps of
 * n / d, as the callers make it). *t = (n / d - m 2^e) / 2^e, rounded (within 12 u of itself). */
static int vp_quot_rem(const vp_wide_t *n, const vp_factor_t *d, uint64_t m, int e, vp_real dr, vp_real p2,
                       vp_real *t)
{
    vp_wide_t acc;
    vp_factor_t f;
    uint32_t carry = 0u;
    int i, s;
    vp_factor_set(&f, (int64_t)m);
    if (e < 0) { /* n 2^-e - d m */
        acc = *n;
        vp_wide_shl(&acc, -e);
        vp_wide_mac(&acc, d, &f, 1);
    } else { /* n - (d m) 2^e */
        vp_limbs_zero(acc.w, VP_WIDE_LIMBS);
        vp_wide_mac(&acc, d, &f, 1);
        vp_wide_shl(&acc, e);
        for (i = 0; i < VP_WIDE_LIMBS; i++) {
            uint32_t x = acc.w[i] + n->w[i], c2 = (x < n->w[i]) ? 1u : 0u;
            acc.w[i] = x + carry;
            carry = c2 | ((acc.w[i] < carry) ? 1u : 0u);
        }
    }
    s = vp_limbs_sign(acc.w, VP_WIDE_LIMBS);
    *t = vp_limbs_real(acc.w, VP_WIDE_LIMBS) / dr;
    if (e > 0) {
        *t /= p2; /* a power of two: exact */
    }
    return s;
}

/* y = m 2^e with m a vp_real mantissa (VP_MANT_LO <= m < 2 VP_MANT_LO); y > 0 */
static uint64_t vp_split(vp_real y, int *e)
{
    vp_real f = VP_FREXP(y, e);
    *e -= VP_REAL_BITS;
    return VP_REAL_TO_MANT(VP_LDEXP(f, VP_REAL_BITS));
}

/* The exact quotient n / d (n >= 0 on return, its sign given back; d > 0 a magnitude, dr its rounded
 * value) rounded once to nearest, ties to even, so that it depends only on the value n / d. In floating
 * point first: y0 = m 2^e, the quotient of the rounded integers (within 8 u: a few ulps); the exact
 * remainder n - d m 2^e, divided by d in ulps of y0 (within 2^-12 ulp), rounds m to the nearest integer,
 * and only within 2^-6 ulp of a tie is the midpoint compared exactly. A result out of y0's binade is
 * rounded again at the ulp of its own (at most twice more). */
static vp_real vp_quot_round(vp_wide_t *n, const vp_factor_t *d, vp_real dr)
{
    vp_real y, p2, t, fr;
    uint64_t m;
    vp_step_t j;
    int neg = vp_limbs_sign(n->w, VP_WIDE_LIMBS) < 0, e, s, step;
    if (neg) {
        vp_limbs_neg(n->w, VP_WIDE_LIMBS);
    }
    if (vp_limbs_sign(n->w, VP_WIDE_LIMBS) == 0) {
        return VP_REAL(0.0);
    }
    y = vp_limbs_real(n->w, VP_WIDE_LIMBS) / dr; /* n >= 0: left as it is */
    m = vp_split(y, &e);
    p2 = y / VP_MANT_TO_REAL(m); /* 2^e, exactly */
    for (step = 0; step < 3; ++step) {
        (void)vp_quot_rem(n, d, m, e, dr, p2, &t);
        j = VP_REAL_TO_STEP(VP_FLOOR(t));
        fr = t - VP_STEP_TO_REAL(j);
        if (VP_FABS(fr - VP_REAL(0.5)) < VP_REAL(0.015625)) { /* near a tie: the midpoint, exactly */
            s = vp_quot_rem(n, d, 2u * m + (uint64_t)(2 * j + 1), e - 1, dr, VP_REAL(0.5) * p2, &t);
            j += (s > 0 || (s == 0 && ((m + (uint64_t)j) & 1u) != 0u)) ? 1 : 0;
        } else {
            j += fr > VP_REAL(0.5) ? 1 : 0;
        }
        m += (uint64_t)j;
        if (m >= 2u * VP_MANT_LO) { /* at or above the next power of two: round at its ulp */
            m >>= 1;
            e++;
            p2 *= VP_REAL(2.0);
        } else if (m < VP_MANT_LO) { /* below y0's binade: at the finer ulp */
            m <<= 1;
            e--;
            p2 *= VP_REAL(0.5);
        } else {
            break;
        }
    }
    y = VP_MANT_TO_REAL(m) * p2;
    return neg ? -y : y;
}

/* ---- predicate terms --------------------------------------------------------------------------- */

/* |d| of a coordinate difference d (at most 2^32 - 1: fits 32 bits) */
static uint32_t vp_mag(int64_t d)
{
    return (uint32_t)((d < 0) ? -d : d);
}

static int vp_sgn(int64_t d)
{
    return (d > 0) - (d < 0);
}

/* sign((a0 - a1) * (b0 - b1) - (c0 - c1) * (d0 - d1)); each product is a sign and a 64-bit magnitude,
 * so the difference (up to 2^65) is never formed. */
static int vp_cmp_products(int32_t a0, int32_t a1, int32_t b0, int32_t b1, int32_t c0, int32_t c1,
                           int32_t d0, int32_t d1)
{
    int64_t da = (int64_t)a0 - a1, db = (int64_t)b0 - b1, dc = (int64_t)c0 - c1, dd = (int64_t)d0 - d1;
    uint64_t mp = (uint64_t)vp_mag(da) * vp_mag(db), mq = (uint64_t)vp_mag(dc) * vp_mag(dd);
    int sp = vp_sgn(da) * vp_sgn(db), sq = vp_sgn(dc) * vp_sgn(dd);

    if (sp != sq) {
        return (sp > sq) ? 1 : -1; /* different sign classes order the products */
    }
    if (sp == 0 || mp == mq) {
        return 0;
    }
    return ((mp > mq) ? 1 : -1) * sp;
}

/* r = (p - d) x (q - d) = (px-dx)(qy-dy) - (py-dy)(qx-dx), exact (|r| < 2^65). */
static void vp_minor(vp_factor_t *r, const vp_ipoint_t *p, const vp_ipoint_t *q, const vp_ipoint_t *d)
{
    int64_t px = (int64_t)p->x - d->x, py = (int64_t)p->y - d->y;
    int64_t qx = (int64_t)q->x - d->x, qy = (int64_t)q->y - d->y;

    vp_limbs_zero(r->w, VP_FACTOR_LIMBS);
    /* a product with a zero factor is zero whichever way it is added */
    vp_limbs_addsub(r->w, VP_FACTOR_LIMBS, (uint64_t)vp_mag(px) * vp_mag(qy), 0u, (px < 0) != (qy < 0));
    vp_limbs_addsub(r->w, VP_FACTOR_LIMBS, (uint64_t)vp_mag(py) * vp_mag(qx), 0u, (py < 0) == (qx < 0));
}

/* r = |p - d|^2 - wp + wd, exact (|r| < 2^66 for any int64 weights). */
static void vp_lift(vp_factor_t *r, const vp_ipoint_t *p, int64_t wp, const vp_ipoint_t *d, int64_t wd)
{
    uint32_t mx = vp_mag((int64_t)p->x - d->x), my = vp_mag((int64_t)p->y - d->y);

    vp_limbs_zero(r->w, VP_FACTOR_LIMBS);
    vp_limbs_addsub(r->w, VP_FACTOR_LIMBS, (uint64_t)mx * mx, 0u, 0);
    vp_limbs_addsub(r->w, VP_FACTOR_LIMBS, (uint64_t)my * my, 0u, 0);
    vp_limbs_add_i64(r->w, VP_FACTOR_LIMBS, wp, 1);
    vp_limbs_add_i64(r->w, VP_FACTOR_LIMBS, wd, 0);
}

/* acc += L_i * m(j, k), (i, j, k) = (i, i + 1, i + 2) mod 3: one term of the power determinant
 * expanded along its lifted column, det = L_a * m(b, c) + L_b * m(c, a) + L_c * m(a, b), with
 * L_p = |p - d|^2 - (w_p - w_d) and m(p, q) = (p - d) x (q - d). */
static void vp_power_term(vp_wide_t *acc, const vp_ipoint_t *const pts[4], const int64_t w[4], int i)
{
    vp_factor_t m, l;
    int j = (i == 2) ? 0 : i + 1, k = (j == 2) ? 0 : j + 1; /* no division: none on a Cortex-M0 */
    vp_minor(&m, pts[j], pts[k], pts[3]);
    vp_lift(&l, pts[i], w[i], pts[3], w[3]);
    vp_wide_mac_signed(acc, l, m, 0);
}

/* The sign of the power determinant of pts[0..2] against pts[3]. */
static int vp_power_sign(const vp_ipoint_t *const pts[4], const int64_t w[4])
{
    vp_wide_t acc;
    int i;
    vp_limbs_zero(acc.w, VP_WIDE_LIMBS);
    for (i = 0; i < 3; i++) {
        vp_power_term(&acc, pts, w, i);
    }
    return vp_limbs_sign(acc.w, VP_WIDE_LIMBS);
}

/* sign(L_a * (t_b - t_d) + L_b * (t_d - t_a)) * sign(t_b - t_a), t along the dominant axis of b - a */
static int vp_power1d_sign(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb,
                           const vp_ipoint_t *d, int64_t wd)
{
    vp_wide_t acc;
    vp_factor_t l, t;
    int s;
    int32_t ta = a->x, tb = b->x, td = d->x;

    if (a->x == b->x) {
        ta = a->y;
        tb = b->y;
        td = d->y;
    }
    vp_limbs_zero(acc.w, VP_WIDE_LIMBS);
    vp_lift(&l, a, wa, d, wd);
    vp_factor_set(&t, (int64_t)tb - td);
    vp_wide_mac_signed(&acc, l, t, 0);
    vp_lift(&l, b, wb, d, wd);
    vp_factor_set(&t, (int64_t)td - ta);
    vp_wide_mac_signed(&acc, l, t, 0);
    s = vp_limbs_sign(acc.w, VP_WIDE_LIMBS);
    return (tb > ta) ? s : -s;
}

/* ---- floating-point filter --------------------------------------------------------------------- */
#if VP_PRED_FILTER
/* The filter for weights w[0..3]: never inlined into the public tests, so that its frame and the exact
 * path's are not on the stack together. */
static VP_NOINLINE int vp_ft_filter(const vp_ipoint_t *const pts[4], const int64_t w[4])
{
    return vp_ft_weighted(pts[0], w[0], pts[1], w[1], pts[2], w[2], pts[3], w[3]);
}

/* The filter for weights all 0 (the Delaunay in-circle test). */
static VP_NOINLINE int vp_ft_filter0(const vp_ipoint_t *const pts[4])
{
    return vp_ft_unweighted(pts[0], pts[1], pts[2], pts[3]);
}
#endif

/* ---- grid ------------------------------------------------------------------------------------ */

/* round-half-up(v * 2^VP_GRID_BITS) of a finite |v| <= VP_COORD_MAX, exactly. floor(x + 0.5) is not
 * exact: for x just below 0.5 the sum rounds up to 1.0. x - floor(x) is exact (Sterbenz for |x| >= 1;
 * x itself for 0 <= x < 1; for -1 <= x < 0 it may round, but never across 0.5, since 0.5 is
 * representable and rounding is monotonic), so comparing it with 0.5 decides exactly. */
static vp_err_t vp_grid_round(vp_real v, int32_t *out)
{
    vp_real x, f;
    if (!VP_ISFINITE(v)) {
        return VP_ERR_INVALID;
    }
    if (VP_FABS(v) > (vp_real)VP_COORD_MAX) {
        return VP_ERR_RANGE;
    }
    x = v * VP_GRID_SCALE; /* a power of two: exact */
    f = VP_FLOOR(x);
    if (x - f >= VP_REAL(0.5)) {
        f += VP_REAL(1.0); /* exact: x has a fraction only where |x| < 2^(mantissa bits - 1) */
    }
    *out = (int32_t)f;
    return VP_OK;
}

/* ---- public functions ------------------------------------------------------------------------ */

vp_err_t vp_grid_from_real(vp_real v, int32_t *out)
{
    VP_ASSERT(out != NULL);
    return vp_grid_round(v, out);
}

vp_real vp_grid_to_real(int32_t g)
{
    return (vp_real)g / VP_GRID_SCALE; /* one rounding (int32 to float); the division is exact */
}

vp_err_t vp_grid_weight(vp_real r, int64_t *out)
{
    int32_t g = 0;
    vp_err_t err;
    VP_ASSERT(out != NULL);
    if (VP_ISFINITE(r) && r < VP_REAL(0.0)) {
        return VP_ERR_INVALID;
    }
    err = vp_grid_round(r, &g);
    if (err != VP_OK) {
        return err;
    }
    *out = (int64_t)g * (int64_t)g; /* g <= INT32_MAX: g^2 < 2^62 */
    return VP_OK;
}

int vp_power_cmp(vp_ipoint_t q, vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb)
{
    /* |a - q|^2 - wa + wb - |b - q|^2: below 2^66 + 2^65 in magnitude, exact in a 96-bit factor */
    vp_factor_t l;
    uint32_t mx = vp_mag((int64_t)b.x - q.x), my = vp_mag((int64_t)b.y - q.y);
    vp_lift(&l, &a, wa, &q, wb);
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)mx * mx, 0u, 1);
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)my * my, 0u, 1);
    return vp_limbs_sign(l.w, VP_FACTOR_LIMBS);
}

vp_real vp_power_diff(const vp_ipoint_t *q, const vp_ipoint_t *a, const vp_ipoint_t *b, const int64_t w[2])
{
    /* the exact difference of vp_power_cmp (below 2^67 in magnitude), then rounded limb by limb; the
     * terms added here, not through vp_lift, one call level less (Cortex-M0+'s worst stack runs through
     * here: vp_roadmap.c's cuts beside huge circles) */
    vp_factor_t l;
    uint32_t ax = vp_mag((int64_t)a->x - q->x), ay = vp_mag((int64_t)a->y - q->y);
    uint32_t bx = vp_mag((int64_t)b->x - q->x), by = vp_mag((int64_t)b->y - q->y);
    vp_limbs_zero(l.w, VP_FACTOR_LIMBS);
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)ax * ax, 0u, 0);
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)ay * ay, 0u, 0);
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)w[0], w[0] < 0 ? 0xFFFFFFFFu : 0u, 1); /* vp_limbs_add_i64 */
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)w[1], w[1] < 0 ? 0xFFFFFFFFu : 0u, 0);
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)bx * bx, 0u, 1);
    vp_limbs_addsub(l.w, VP_FACTOR_LIMBS, (uint64_t)by * by, 0u, 1);
    return vp_limbs_real(l.w, VP_FACTOR_LIMBS);
}

int vp_orient(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c)
{
    /* (b - a) x (c - a) = (bx-ax)(cy-ay) - (by-ay)(cx-ax) */
#if VP_HAVE_INT128
    return vp_orient_inline(a, b, c);
#else
    return vp_cmp_products(b.x, a.x, c.y, a.y, b.y, a.y, c.x, a.x);
#endif
}

/* X = (2 m a.x + Nx) / (2 m), Nx = Cy Lb - By Lc, and Y = (2 m a.y + Ny) / (2 m), Ny = Bx Lc - Cx Lb in
 * grid units (B = b - a, C = c - a, L their lifted terms, m = B x C): the numerators exact in 192 bits
 * (|.| < 2^102) with m's sign, the divisor *m = 2 |m| (< 2^67). False when m = 0. Apart from
 * vp_power_centre, so that its factors leave the stack before the quotients are rounded. */
static VP_NOINLINE bool vp_centre_terms(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb,
                                        const vp_ipoint_t *c, int64_t wc, vp_wide_t *nx, vp_wide_t *ny,
                                        vp_factor_t *m)
{
    vp_factor_t lb, lc, f; /* one factor slot for the others in turn: the stack is tight */
    int k;
    vp_minor(m, b, c, a);
    if (vp_limbs_sign(m->w, VP_FACTOR_LIMBS) == 0) {
        return false;
    }
    vp_lift(&lb, b, wb, a, wa);
    vp_lift(&lc, c, wc, a, wa);
    vp_limbs_zero(nx->w, VP_WIDE_LIMBS);
    vp_limbs_zero(ny->w, VP_WIDE_LIMBS);
    vp_factor_set(&f, (int64_t)c->y - a->y);
    vp_wide_mac_signed(nx, f, lb, 0);
    vp_factor_set(&f, (int64_t)b->y - a->y);
    vp_wide_mac_signed(nx, f, lc, 1);
    vp_factor_set(&f, 2 * (int64_t)a->x);
    vp_wide_mac_signed(nx, *m, f, 0);
    vp_factor_set(&f, (int64_t)b->x - a->x);
    vp_wide_mac_signed(ny, f, lc, 0);
    vp_factor_set(&f, (int64_t)c->x - a->x);
    vp_wide_mac_signed(ny, f, lb, 1);
    vp_factor_set(&f, 2 * (int64_t)a->y);
    vp_wide_mac_signed(ny, *m, f, 0);
    if (vp_factor_abs(m)) {
        vp_limbs_neg(nx->w, VP_WIDE_LIMBS);
        vp_limbs_neg(ny->w, VP_WIDE_LIMBS);
    }
    for (k = VP_FACTOR_LIMBS - 1; k >= 0; k--) {
        m->w[k] = (m->w[k] << 1) | (k > 0 ? m->w[k - 1] >> 31 : 0u);
    }
    return true;
}

#if VP_HAVE_INT128
/* Bit length of v > 0. */
static int vp_u128_bits(vp_u128 v)
{
    uint64_t hi = (uint64_t)(v >> 64);
    return (hi != 0u) ? 128 - __builtin_clzll(hi) : 64 - __builtin_clzll((uint64_t)v);
}

/* n / d for d > 0, rounded once to nearest vp_real, ties to even (0 for n = 0), in 128-bit integers:
 * |n| is shifted left by s so that it has VP_REAL_BITS + 3 bits more than d (|n| < 2^101, d < 2^68:
 * at most 124 bits), so the integer quotient q has at least VP_REAL_BITS + 3 bits; its top
 * VP_REAL_BITS bits are the mantissa, the bits below and the remainder decide the rounding exactly
 * (above half, or exactly half and the mantissa odd: up). The result mantissa * 2^(k - s) is exact in
 * vp_real (a mantissa of VP_REAL_BITS bits, or the next power of two). */
static vp_real vp_quot128(vp_i128 n, vp_u128 d)
{
    vp_u128 a, q, r, low, half;
    uint64_t mnt;
    int neg = n < 0, s, k;
    vp_real y;
    if (n == 0) {
        return VP_REAL(0.0);
    }
    a = neg ? (vp_u128)0 - (vp_u128)n : (vp_u128)n;
    s = vp_u128_bits(d) + VP_REAL_BITS + 3 - vp_u128_bits(a);
    if (s > 0) {
        a <<= s;
    } else {
        s = 0;
    }
    q = a / d;
    r = a % d;
    k = vp_u128_bits(q) - VP_REAL_BITS; /* >= 3 */
    mnt = (uint64_t)(q >> k);
    low = q & ((((vp_u128)1) << k) - 1u);
    half = ((vp_u128)1) << (k - 1);
    if (low > half || (low == half && (r != 0u || (mnt & 1u) != 0u))) {
        ++mnt;
    }
    y = VP_LDEXP((vp_real)mnt, k - s);
    return neg ? -y : y;
}

/* vp_power_centre in 128-bit integers: the numerators and the divisor of vp_centre_terms (the same
 * values: |N| < 2^101, 2|m| < 2^67), each coordinate rounded once by vp_quot128. */
static bool vp_power_centre128(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb,
                               const vp_ipoint_t *c, int64_t wc, vp_vec2_t *out)
{
    int64_t bx = (int64_t)b->x - a->x, by = (int64_t)b->y - a->y;
    int64_t cx = (int64_t)c->x - a->x, cy = (int64_t)c->y - a->y;
    vp_i128 lb = (vp_i128)bx * bx + (vp_i128)by * by - (vp_i128)wb + (vp_i128)wa;
    vp_i128 lc = (vp_i128)cx * cx + (vp_i128)cy * cy - (vp_i128)wc + (vp_i128)wa;
    vp_i128 m = (vp_i128)bx * cy - (vp_i128)by * cx, nx, ny;
    if (m == 0) {
        return false;
    }
    nx = (vp_i128)cy * lb - (vp_i128)by * lc + m * (2 * (int64_t)a->x);
    ny = (vp_i128)bx * lc - (vp_i128)cx * lb + m * (2 * (int64_t)a->y);
    if (m < 0) {
        m = -m;
        nx = -nx;
        ny = -ny;
    }
    out->x = vp_quot128(nx, 2u * (vp_u128)m) / VP_GRID_SCALE;
    out->y = vp_quot128(ny, 2u * (vp_u128)m) / VP_GRID_SCALE;
    return true;
}
#endif

bool vp_power_centre(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb, const vp_ipoint_t *c,
                     int64_t wc, vp_vec2_t *out)
{
#if VP_HAVE_INT128
    return vp_power_centre128(a, wa, b, wb, c, wc, out);
#else
    return vp_power_centre_portable(a, wa, b, wb, c, wc, out);
#endif
}

/* Each coordinate, in grid units, rounded once (vp_quot_round), then in metres: 2^-VP_GRID_BITS (exact:
 * no centre is near the range's ends); m >= 0 is not changed by its conversion. */
bool vp_power_centre_portable(const vp_ipoint_t *a, int64_t wa, const vp_ipoint_t *b, int64_t wb,
                              const vp_ipoint_t *c, int64_t wc, vp_vec2_t *out)
{
    vp_wide_t nx, ny;
    vp_factor_t m;
    vp_real dr;
    if (!vp_centre_terms(a, wa, b, wb, c, wc, &nx, &ny, &m)) {
        return false;
    }
    dr = vp_limbs_real(m.w, VP_FACTOR_LIMBS);
    out->x = vp_quot_round(&nx, &m, dr) / VP_GRID_SCALE;
    out->y = vp_quot_round(&ny, &m, dr) / VP_GRID_SCALE;
    return true;
}

int vp_dot_sign(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c)
{
    /* (bx-ax)(cx-ax) + (by-ay)(cy-ay) = (bx-ax)(cx-ax) - (ay-by)(cy-ay) */
    return vp_cmp_products(b.x, a.x, c.x, a.x, a.y, b.y, c.y, a.y);
}

int vp_incircle_exact(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c, vp_ipoint_t d)
{
    static const int64_t zero[4] = {0, 0, 0, 0};
    const vp_ipoint_t *const pts[4] = {&a, &b, &c, &d};
    return vp_power_sign(pts, zero);
}

int vp_power_test_exact(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc,
                        vp_ipoint_t d, int64_t wd)
{
    const vp_ipoint_t *const pts[4] = {&a, &b, &c, &d};
    const int64_t w[4] = {wa, wb, wc, wd};
    return vp_power_sign(pts, w);
}

#if VP_PRED_FILTER
int vp_incircle_filter(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c, vp_ipoint_t d)
{
    const vp_ipoint_t *const pts[4] = {&a, &b, &c, &d};
    return vp_ft_filter0(pts);
}

int vp_power_test_filter(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc,
                         vp_ipoint_t d, int64_t wd)
{
    const vp_ipoint_t *const pts[4] = {&a, &b, &c, &d};
    const int64_t w[4] = {wa, wb, wc, wd};
    return vp_ft_filter(pts, w);
}
#endif

int vp_incircle(vp_ipoint_t a, vp_ipoint_t b, vp_ipoint_t c, vp_ipoint_t d)
{
    static const int64_t zero[4] = {0, 0, 0, 0};
    const vp_ipoint_t *const pts[4] = {&a, &b, &c, &d};
#if VP_PRED_FILTER
    int s = vp_ft_filter0(pts);
    if (s != 0) {
        return s;
    }
#endif
    return vp_power_sign(pts, zero);
}

int vp_power_test(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t c, int64_t wc,
                  vp_ipoint_t d, int64_t wd)
{
    const vp_ipoint_t *const pts[4] = {&a, &b, &c, &d};
    const int64_t w[4] = {wa, wb, wc, wd};
#if VP_PRED_FILTER
    int s = vp_ft_filter(pts, w);
    if (s != 0) {
        return s;
    }
#endif
    return vp_power_sign(pts, w);
}

int vp_power_test1d(vp_ipoint_t a, int64_t wa, vp_ipoint_t b, int64_t wb, vp_ipoint_t d, int64_t wd)
{
    return vp_power1d_sign(&a, wa, &b, wb, &d, wd);
}
