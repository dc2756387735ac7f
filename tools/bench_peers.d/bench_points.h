/* The benchmark's input, the same for voroplan and CGAL: n points uniform in a square of side
 * 2 sqrt(n) m (one per 4 m^2), radii uniform in [0.1, 0.5] m, from a fixed-seed xorshift. */
#ifndef VP_BENCH_POINTS_H
#define VP_BENCH_POINTS_H
#include <stdint.h>
#include <math.h>

static uint64_t bench_rng_state;

static void bench_seed(uint64_t s) { bench_rng_state = s * 0x9E3779B97F4A7C15ull + 1u; }

static double bench_uniform(void) /* [0, 1) */
{
    uint64_t x = bench_rng_state;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    bench_rng_state = x;
    return (double)(x >> 11) * (1.0 / 9007199254740992.0);
}

static double bench_side(unsigned n) { return 2.0 * sqrt((double)n); }
#endif
