/* Capacities of the unit tests: small enough to fill (capacity MAX and MAX+1 cases), large enough for
 * random property tests of a few hundred generators. */
#ifndef VP_TEST_CONFIG_H
#define VP_TEST_CONFIG_H
#define VP_MAX_OBSTACLES 300
#define VP_MAX_POLY_VERTS 8
/* pinned (not derived) so that a dense map of VP_MAX_OBSTACLES circles runs out of points first */
#define VP_MAX_POINTS 800
/* shortest-path search (vp_path.h): room for dense maps (vp_config.h's default is sized for firmware) */
#define VP_MAX_PATH_NODES (2 * VP_MAX_OBSTACLES + 32)
/* vp_path.c checks every scan of the grid against a scan of all discs (the same candidates) */
#define VP_PATH_CHECK_SCAN 1
/* a mismatch: vp_test_support.c's handler names the place and aborts the test program (the library
 * stops nothing itself; the unit tests build with NDEBUG, so VP_ASSERT would not) */
void vp_test_check_fail(const char *file, int line);
#define VP_PATH_CHECK_FAIL() vp_test_check_fail(__FILE__, __LINE__)
#endif
