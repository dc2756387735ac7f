/* Capacities of the peer benchmark's triangulation: 100,000 generators and the local operations on
 * top (tools/bench_peers). Only vp_triangulation_t is used at this size. */
#ifndef VP_BENCH_CONFIG_H
#define VP_BENCH_CONFIG_H
#define VP_MAX_OBSTACLES 8
#define VP_MAX_GENERATORS 102400
#define VP_MAX_POINTS 64
#define VP_MAX_EDGES 64
#define VP_MAX_CUTS 64
#endif
