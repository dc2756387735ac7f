#include "vp_test_support.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static uint64_t g_state;
static int g_seeded;

uint64_t vp_test_seed(void)
{
    static uint64_t seed;
    static int have;
    if (!have) {
        const char *env = getenv("VP_TEST_SEED");
        if (env != NULL && *env != '\0') {
            /* the whole value, decimal (as printed below) or 0x hex, in 64 bits: a typo must not run
             * some other seed (strtoull alone reads "12x" as 12 and "abc" as 0) */
            char *end = NULL;
            errno = 0;
            seed = strtoull(env, &end, 0);
            if (errno != 0 || end == env || *end != '\0' || env[0] == '-') {
                fprintf(stderr, "VP_TEST_SEED='%s' is not a seed (an unsigned 64-bit number, e.g. as printed "
                                "by a run: VP_TEST_SEED=1234)\n", env);
                exit(2);
            }
        } else {
            seed = (uint64_t)time(NULL) ^ ((uint64_t)clock() << 32);
        }
        have = 1;
        printf("# seed: VP_TEST_SEED=%llu\n", (unsigned long long)seed);
        fflush(stdout);
    }
    return seed;
}

void vp_test_reseed(uint64_t seed)
{
    g_state = seed;
    g_seeded = 1;
}

uint64_t vp_test_rand(void)
{
    if (!g_seeded) {
        vp_test_reseed(vp_test_seed());
    }
    g_state += 0x9E3779B97F4A7C15ull;
    uint64_t z = g_state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double vp_test_uniform(double lo, double hi)
{
    return lo + (hi - lo) * ((double)(vp_test_rand() >> 11) * (1.0 / 9007199254740992.0));
}

int64_t vp_test_randint(int64_t lo, int64_t hi)
{
    uint64_t span = (uint64_t)(hi - lo) + 1u;
    return lo + (int64_t)(span == 0 ? vp_test_rand() : vp_test_rand() % span);
}

/* VP_TEST_ITERS from the environment, else def. A build for a slow target may define
 * VP_TEST_ITERS_DIVISOR (tests/target: the tests on an emulated microcontroller, where semihosting
 * passes no environment): then def / VP_TEST_ITERS_DIVISOR, at least 1, and at least 4 for a loop of
 * 10 or more cases (cheap cases, and often a statistical assertion at the end that needs a few). */
int vp_test_iters(int def)
{
    const char *env = getenv("VP_TEST_ITERS");
    if (env != NULL && *env != '\0') {
        int v = atoi(env);
        if (v > 0) {
            return v;
        }
    }
#ifdef VP_TEST_ITERS_DIVISOR
    {
        int floor_iters = def >= 10 ? 4 : 1;
        def /= VP_TEST_ITERS_DIVISOR;
        if (def < floor_iters) {
            def = floor_iters;
        }
    }
#endif
    return def;
}

void vp_test_check_fail(const char *file, int line)
{
    fprintf(stderr, "%s:%d: the library's self-check failed (VP_PATH_CHECK_SCAN)\n", file, line);
    abort();
}
