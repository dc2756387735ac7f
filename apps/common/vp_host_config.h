/* Capacities of the host programs (vp_plan, vp_daemon, vp_fake_sensor, vp_bench), scaled from one
 * number: VP_HOST_MAX_OBSTACLES, 12,000 by default (-DVP_HOST_MAX_OBSTACLES=1000000 for 10^6).
 *
 * Memory: sizeof(vp_planner_t) grows linearly with the capacity (about 1.37 KB per obstacle in
 * double: 16.4 MB at 12,000, 1.37 GB at 10^6; the adjacency matrix is sparse, O(points + entries),
 * vp_search.h). The pages of a static planner that are never written are never resident, so the
 * memory in use can follow the map, not the capacity -- except where the library clears or hashes
 * over a whole capacity-sized array. Measured at 10^6 (12-obstacle map, tests of issue 9):
 * before issue 9's use-sized init, vp_planner_init took 2.5 s / 178 MB resident and the first build
 * 1.8 s / 303 MB (whole-capacity clears in vp_tri_init, vp_roadmap_build, the id table and the path
 * hash). Now every one of them touches only what the map uses (v_init / n_slots, the Voronoi-edge
 * table sized per build, tables that grow by rehashing): with -DVP_HOST_MAX_OBSTACLES=1000000,
 * `vp_plan plan tests/data/default.json` takes 2.3 MB RSS and a 10,000-obstacle map 24 MB (measured
 * with /usr/bin/time -v on 2026-12-18). The default stays 12,000: the 10^6 struct reserves 1.37 GB.
 * (2026-12-24: the generator-sized parts are now 8x, for the cover model: see VP_MAX_GENERATORS.)
 */
#ifndef VP_HOST_CONFIG_H
#define VP_HOST_CONFIG_H
#ifndef VP_HOST_MAX_OBSTACLES
#define VP_HOST_MAX_OBSTACLES 12000
#endif
#define VP_MAX_OBSTACLES VP_HOST_MAX_OBSTACLES
/* the cover model (power mode's default) makes k circles of each obstacle: room for 8 per obstacle on average
 * (a 0.6 m box at tolerance 0.05 m takes 14, a 2 m box 63, a 6 m wall 26, a circle 1); points and edges follow the
 * generators */
#define VP_MAX_GENERATORS (8 * VP_HOST_MAX_OBSTACLES)
#define VP_MAX_POLY_VERTS 16
#define VP_MAX_POINTS (10 * VP_MAX_GENERATORS / 3)
#define VP_MAX_EDGES (20 * VP_MAX_GENERATORS / 3)
#define VP_MAX_CUTS (8 * VP_HOST_MAX_OBSTACLES)
/* shortest-path search (vp_path.h): room for dense maps (vp_config.h's default is sized for firmware);
 * kept per obstacle, not per generator: each node scans every circle, so 2 x generators nodes let a
 * search on a covered map run for seconds before the roadmap decides */
#define VP_MAX_PATH_NODES (2 * VP_MAX_OBSTACLES + 32)
#endif
