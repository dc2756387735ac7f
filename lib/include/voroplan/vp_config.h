/*
 * vp_config.h — compile-time configuration of voroplan: number type and capacities.
 *
 * Every capacity is an #ifndef-guarded macro: define it on the command line, or put your values in a
 * header and build with -DVP_CONFIG_FILE='"my_config.h"' (it is included first, so it wins).
 * The RAM figure beside each capacity is what it costs inside vp_planner_t; the exact total is
 * sizeof(vp_planner_t) (tools/budget prints both). R = sizeof(vp_real), I = sizeof(vp_idx_t); the formulas
 * are exact for vp_real = float (double pads some structures a little more). The workspace that a plan's
 * searches and a map change's scratch share (vp_planner_t.ws, a union: they never run at once) costs its
 * largest member: VP_RAM_WS, in the line of VP_MAX_PATH_NODES; the other lines count what lies outside it.
 *
 * The defaults are the firmware capacities (64 obstacles). Host programs use apps/common/vp_host_config.h.
 */
#ifndef VP_CONFIG_H
#define VP_CONFIG_H

#ifdef VP_CONFIG_FILE
#include VP_CONFIG_FILE
#endif

#include <stdint.h>
#include <stddef.h>
#include <math.h>

/* ---- number type ----------------------------------------------------------------------------- */
/* Define VP_REAL_FLOAT for float (single-precision FPUs such as Cortex-M4F); double otherwise. */
#ifdef VP_REAL_FLOAT
typedef float vp_real;
#define VP_REAL(x) (x##f)
#define VP_SQRT(x) sqrtf(x)
#define VP_FABS(x) fabsf(x)
#define VP_FLOOR(x) floorf(x)
#define VP_ATAN2(y, x) atan2f((y), (x))
#define VP_COS(x) cosf(x)
#define VP_SIN(x) sinf(x)
#else
typedef double vp_real;
#define VP_REAL(x) (x)
#define VP_SQRT(x) sqrt(x)
#define VP_FABS(x) fabs(x)
#define VP_FLOOR(x) floor(x)
#define VP_ATAN2(y, x) atan2((y), (x))
#define VP_COS(x) cos(x)
#define VP_SIN(x) sin(x)
#endif
#define VP_ISFINITE(x) isfinite(x)
#define VP_REAL_INF ((vp_real)INFINITY)

/* ---- exact-predicate grid -------------------------------------------------------------------- */
/* Generator centres and weights are snapped to a grid of 2^-VP_GRID_BITS metres; every topological
 * decision (orientation, in-circle, power test) is then made exactly in integer arithmetic, so float and
 * double builds, host and target, build the same triangulation. 16 bits = 15.3 um resolution. */
#ifndef VP_GRID_BITS
#define VP_GRID_BITS 16
#endif
/* Largest |coordinate| and radius accepted, in metres; grid values must fit int32. */
#ifndef VP_COORD_MAX
#define VP_COORD_MAX 30000
#endif

/* Floating-point filter in front of the exact in-circle / power tests (docs/performance.md has the
 * proof of its error bound): 0 = exact integer path only, 1 = double filter, 2 = float filter. The
 * filter decides the sign only when |det| exceeds a proven bound on its rounding error, otherwise the
 * exact path runs, so every setting gives the same results. Default: double where the FPU has double
 * precision (64-bit hosts), float on a single-precision FPU (Cortex-M4F), none without an FPU
 * (Cortex-M0+: soft-float would cost more than the exact path). Off under -ffast-math or when
 * FLT_EVAL_METHOD is not 0 (x87), where the rounding model of the proof does not hold. No RAM. */
#ifndef VP_PRED_FILTER
#if defined(__FAST_MATH__) || !defined(__FLT_EVAL_METHOD__) || (__FLT_EVAL_METHOD__ != 0)
#define VP_PRED_FILTER 0
#elif defined(__ARM_ARCH) && !defined(__aarch64__)
#if defined(__ARM_FP) && ((__ARM_FP) & 8)
#define VP_PRED_FILTER 1
#elif defined(__ARM_FP) && ((__ARM_FP) & 4)
#define VP_PRED_FILTER 2
#else
#define VP_PRED_FILTER 0
#endif
#else
#define VP_PRED_FILTER 1
#endif
#endif

/* ---- capacities ------------------------------------------------------------------------------ */
/* Obstacles known to the planner (shape, circle, id table, merge scratch).
 * (shape, circumscribed circle, generator and list links, id table; the plan workspace: VP_RAM_WS)
 * RAM: VP_MAX_OBSTACLES * (8 + R*(6 + 2*VP_MAX_POLY_VERTS) + 4*I) */
#ifndef VP_MAX_OBSTACLES
#define VP_MAX_OBSTACLES 64
#endif
/* Vertices of one convex polygon obstacle. RAM: counted in the line above. */
#ifndef VP_MAX_POLY_VERTS
#define VP_MAX_POLY_VERTS 6
#endif
/* Voronoi generators (inflated circles): in power mode k per obstacle (the cover model: k = 1 for a circle
 * or a compact shape, more for walls), fewer than obstacles after voronoi mode's merging. The default
 * (= VP_MAX_OBSTACLES, 64) is the budgeted firmware build (tools/budget); it fits 64 circles, or a few
 * walls. A room-sized map with walls — 4 walls of 5-6 m x 0.15 m and 8 pieces of furniture of
 * 0.8 x 0.5 m at tolerance 0.05 m — takes 4 x 27-32 + 8 x 8 = about 180 circles (vp_cover's k, counted
 * on 2026-12-24; 145 at tolerance 0.1): build it with -DVP_MAX_OBSTACLES=16 -DVP_MAX_GENERATORS=192,
 * sizeof(vp_planner_t) = 83,088 B on Cortex-M4F and M0+, float (tools/budget, "room configuration",
 * 2026-12-24; 102,496 B on a 32-bit host build before the shared workspace and the smaller tables).
 * (generator, its lists, voronoi-mode marks and merged circle; triangulation vertex, line, hidden list, insertion and
 * removal scratch; the roadmap's voronoi-mode cut heads and update scratch; the Voronoi-edge table of
 * 3.75 slots each; the plan workspace: VP_RAM_WS)
 * RAM: VP_MAX_GENERATORS * (49 + 6*R + 15*I + 15*(5*I + 2)/4) */
#ifndef VP_MAX_GENERATORS
#define VP_MAX_GENERATORS VP_MAX_OBSTACLES
#endif
/* Triangles, the ghost triangles of the hull included: at most 2*generators - 2.
 * (vertices, neighbours, hidden-vertex lists, insertion scratch, change log, Voronoi vertex)
 * RAM: VP_MAX_TRIANGLES * (16*I + 2) */
#ifndef VP_MAX_TRIANGLES
#define VP_MAX_TRIANGLES (2 * VP_MAX_GENERATORS + 2)
#endif
/* Roadmap path points (Voronoi vertices, cut and boundary points, start, goal, midpoints).
 * (point and its free-list link, kind, matrix row head; the search state and the route: VP_RAM_WS)
 * RAM: VP_MAX_POINTS * (2*R + 1 + I) */
#ifndef VP_MAX_POINTS
#define VP_MAX_POINTS (7 * VP_MAX_GENERATORS / 2 + 24)
#endif
/* Roadmap edges (pieces of Voronoi edges and of the workspace boundary). RAM: VP_MAX_EDGES * 5*I */
#ifndef VP_MAX_EDGES
#define VP_MAX_EDGES (4 * VP_MAX_GENERATORS + 32)
#endif
/* Finite entries of the adjacency matrix (vp_search.h): each is a pair of half-entries in the incidence
 * lists of its two points. The roadmap sets one entry per live edge slot at most, so VP_MAX_EDGES is
 * enough. RAM: VP_MAX_ADJ * 4*I */
#ifndef VP_MAX_ADJ
#define VP_MAX_ADJ VP_MAX_EDGES
#endif
/* Points of one returned path. RAM: VP_MAX_PATH * 2*R (inside vp_path_t, owned by the caller) */
#ifndef VP_MAX_PATH
#define VP_MAX_PATH VP_MAX_POINTS
#endif
/* Circle/cell cut records of voronoi mode (a big circle cutting edges of cells beyond its own).
 * RAM: VP_MAX_CUTS * 4*I */
#ifndef VP_MAX_CUTS
#define VP_MAX_CUTS (2 * VP_MAX_GENERATORS + 16)
#endif

/* Points where the Voronoi diagram crosses the shrunk workspace boundary, corners included.
 * (position along its side and side, path point, generators, gap, order; its point and perimeter position
 * follow from those) RAM: VP_MAX_BORDER * (R + 7*I + 4) */
#ifndef VP_MAX_BORDER
#define VP_MAX_BORDER (VP_MAX_GENERATORS + 8)
#endif

/* Nodes of one shortest-path search (vp_path.h: tangent points reached or refuted; the search stops
 * with VP_ERR_CAPACITY when they run out): node, heap entry, two hash slots each; the discs of the
 * same workspace (one per generator and, in voronoi mode, per obstacle: circle and tag) are counted
 * here too. The default is sized for the firmware's memory: a search that runs out of nodes gives the
 * shortcut path instead (vp_path_t.kind says so). A dense map of G circles may need about 2 * G + 32
 * nodes; the host and unit-test configurations use that.
 * The shortest-path workspace is one member of the plan workspace vp_planner_t.ws, which costs its
 * largest member (VP_RAM_WS below: the shortest-path search's, the roadmap search's with its route, or a
 * map change's scratch). RAM: VP_RAM_WS */
#ifndef VP_MAX_PATH_NODES
#define VP_MAX_PATH_NODES (VP_MAX_GENERATORS / 2 + 16)
#endif

/* Cells of the shortest-path search's grid (vp_path.c: the discs sorted by the cell of their centre,
 * so that a node's candidates, a segment check and a node's free arcs look at the discs near them, not
 * at every disc). A search uses at most one cell per disc; 1 makes every check scan all discs (the
 * same paths, the cost of a scan). Memory: in the shortest-path workspace (VP_RAM_PATH_WS). */
#ifndef VP_MAX_PATH_GRID
#define VP_MAX_PATH_GRID ((VP_MAX_GENERATORS + VP_MAX_OBSTACLES) / 4 + 1)
#endif
/* The work one shortest-path search may do: at most VP_PATH_WORK * (discs + 1024) candidate tangents
 * (discs: those the search keeps, not those clear of its rectangle: vp_path.h vp_path_add_disc)
 * evaluated by its scans (vp_path.c next_cand), then VP_ERR_CAPACITY, and the planner gives the
 * shortcut path instead (vp_path_t.kind says so). A count, not a time, so a plan is deterministic.
 * The PythonRobotics demo map (322 overlapping circles) takes 0.81 M; regular lattices of thousands of
 * circles take far more (many tangents of almost equal length along long free lanes, so every node's
 * scan reaches far: tests/install's 3,000-circle lattice did not finish in minutes). No RAM. */
#ifndef VP_PATH_WORK
#define VP_PATH_WORK 1000
#endif
/* Candidates one scan of a node's tangents keeps in order (vp_path.c next_cand: the least ones, walked
 * with their segments checked until a free one, so that blocked tangents cost no scan of their own).
 * Memory: in the shortest-path workspace (VP_RAM_PATH_WS). */
#ifndef VP_MAX_PATH_SCAN
#define VP_MAX_PATH_SCAN 8
#endif

/* ---- the plan workspace's RAM ------------------------------------------------------------------- */
/* vp_planner_t.ws (voroplan.h vp_plan_ws_t) is a union; in bytes, exact for vp_real = float:
 * the shortest-path search's (vp_path_ws_t: nodes with heap entry and two hash slots, discs with tags,
 * the grid's cell offsets and frame, the scan buffer, its fixed fields), the roadmap search's with its
 * route (vp_plan_road_t: distance, predecessor, heap entry and position, mark, route per point), a map
 * change's scratch (vp_plan_upd_t: the cover / merged circles; voronoi mode: obstacles to merge, their
 * circles and groups, generators gone and born, merge scratch). */
#define VP_RAM_PATH_WS                                                                                      \
    (VP_MAX_PATH_NODES * (7 * sizeof(vp_real) + 16 + 7 * sizeof(vp_idx_t)) +                                \
     (VP_MAX_GENERATORS + VP_MAX_OBSTACLES) * (3 * sizeof(vp_real) + sizeof(vp_idx_t)) +                   \
     (VP_MAX_PATH_GRID + 1) * sizeof(vp_idx_t) + VP_MAX_PATH_SCAN * (3 * sizeof(vp_real) + 4) +            \
     33 * sizeof(vp_real) + 416)
#define VP_RAM_ROAD_WS (VP_MAX_POINTS * (sizeof(vp_real) + 4 * sizeof(vp_idx_t) + 2) + 20)
#define VP_RAM_UPD_WS                                                                                       \
    (VP_MAX_GENERATORS * (3 * sizeof(vp_real) + 2 * sizeof(vp_idx_t)) +                                     \
     VP_MAX_OBSTACLES * (3 * sizeof(vp_real) + 4 * sizeof(vp_idx_t)))
#define VP_RAM_MAX(a, b) ((a) > (b) ? (a) : (b))
#define VP_RAM_WS VP_RAM_MAX(VP_RAM_PATH_WS, VP_RAM_MAX(VP_RAM_ROAD_WS, VP_RAM_UPD_WS))

/* ---- index type ------------------------------------------------------------------------------ */
/* vp_idx_t follows the largest capacity; VP_NONE is its largest value and never a valid index. */
#if (VP_MAX_POINTS < 65534) && (VP_MAX_TRIANGLES < 65535) && (VP_MAX_EDGES < 65535) && \
    (VP_MAX_OBSTACLES < 65535) && (VP_MAX_CUTS < 65535) && (2 * VP_MAX_ADJ < 65535)
typedef uint16_t vp_idx_t;
#define VP_NONE ((vp_idx_t)0xFFFFu)
#else
typedef uint32_t vp_idx_t;
#define VP_NONE ((vp_idx_t)0xFFFFFFFFu)
#endif

/* ---- modes ----------------------------------------------------------------------------------- */
/* -DVP_NO_VORONOI_MODE compiles the paper's voronoi mode (merged circles, VP_DIAGRAM_VORONOI) out:
 * vp_planner_init then refuses it with VP_ERR_INVALID, and vp_planner_t loses the merge state and
 * scratch (vp_planner_t's size, flash: tools/budget, "power-only"). The power mode is unchanged. */

/* ---- asserts --------------------------------------------------------------------------------- */
/* Programmer errors (NULL planner, index out of range) are asserts; data errors are return codes.
 * Override VP_ASSERT to route to your firmware's handler; -DVP_NO_ASSERT compiles them out. */
#ifndef VP_ASSERT
#ifdef VP_NO_ASSERT
#define VP_ASSERT(x) ((void)0)
#else
#include <assert.h>
#define VP_ASSERT(x) assert(x)
#endif
#endif

#define VP_STATIC_ASSERT(cond, name) typedef char vp_static_assert_##name[(cond) ? 1 : -1]

#if defined(__GNUC__) || defined(__clang__)
#define VP_CHECK_RESULT __attribute__((warn_unused_result))
/* A function kept out of its caller's frame (stack: its locals are not live across the caller's other
 * calls; the 1 KiB budget of tools/budget), or out of a hot caller (vp_predicates.c's filter). */
#define VP_NOINLINE __attribute__((noinline))
#else
#define VP_CHECK_RESULT
#define VP_NOINLINE
#endif

#endif /* VP_CONFIG_H */
