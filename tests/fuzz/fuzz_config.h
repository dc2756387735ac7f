/* Capacities of the API fuzz harness (tests/fuzz/fuzz_api.c) and of the "small" scenario harness:
 * small enough that a planner per input costs little (a fresh reference build after every operation),
 * large enough to reach capacity errors and dense maps. Test-only. */
#ifndef VP_FUZZ_CONFIG_H
#define VP_FUZZ_CONFIG_H
#define VP_MAX_OBSTACLES 24
#define VP_MAX_POLY_VERTS 6
/* the cover model holds an obstacle as k circles (a 2 m square at 0.05 m: 63); the default, one per
 * obstacle, would refuse most covers as VP_ERR_CAPACITY */
#define VP_MAX_GENERATORS 64
#endif
