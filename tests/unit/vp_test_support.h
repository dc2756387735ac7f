/* Shared helpers of the unit tests: CMocka includes, a seeded random generator whose seed is printed
 * (set VP_TEST_SEED to replay a run) and real-valued tolerances for both number types. */
#ifndef VP_TEST_SUPPORT_H
#define VP_TEST_SUPPORT_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
/* test files include <voroplan/voroplan.h> themselves (its configuration is theirs) */

/* The seed of this run: VP_TEST_SEED from the environment (decimal or 0x hex; anything else stops the
 * test with exit 2), else from the clock; printed once ("# seed: VP_TEST_SEED=N"). tools/test runs
 * each host preset with a fixed seed and the unit tests once more with a fresh one. */
uint64_t vp_test_seed(void);
/* A small PRNG (splitmix64) seeded from vp_test_seed() on first use; vp_test_reseed to restart. */
void vp_test_reseed(uint64_t seed);
uint64_t vp_test_rand(void);
/* Uniform in [lo, hi). */
double vp_test_uniform(double lo, double hi);
/* Uniform integer in [lo, hi]. */
int64_t vp_test_randint(int64_t lo, int64_t hi);
/* Iterations of property loops: VP_TEST_ITERS from the environment, else def. */
int vp_test_iters(int def);
/* The handler of the library's VP_PATH_CHECK_SCAN self-check (vp_test_config.h): prints and aborts. */
void vp_test_check_fail(const char *file, int line);

#ifdef VP_REAL_FLOAT
#define VP_TEST_REL_TOL 1e-4
#else
#define VP_TEST_REL_TOL 1e-9
#endif

#endif
