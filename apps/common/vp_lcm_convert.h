/*
 * vp_lcm_convert.h — LCM messages (lcmtypes/, package voroplan) <-> library types, with the
 * validation at the edge. Host code; nothing here enters lib/.
 *
 * Every message from outside goes through one vp_lcm_decode_*() and then one *_from_msg():
 *   1. the raw buffer is walked before LCM decodes it: fingerprint, every count against the static
 *      maximum (LCM's decoder accepts negative counts and mallocs what a count says), every string
 *      length, and the walk must end exactly at the end of the buffer (truncated or trailing bytes);
 *   2. LCM decodes it, and the decoded length must equal the buffer's;
 *   3. the values are checked: finite numbers, radius > 0, polygons and walls (n_vertices 2, distinct
 *      ends, half-thickness radius > 0) through vp_obstacle_check, enum
 *      values, workspace min < max, obstacle ids unique in a map.
 * A rejection fills a vp_lcm_error_t: its kind (for the daemon's counters) and one line naming the
 * field, e.g. `map: obstacles[3].radius: must be > 0 (got -1)`.
 *
 *     voroplan_map_t m;
 *     vp_lcm_error_t err;
 *     if (vp_lcm_decode_map(buf, len, &m, &err) == VP_LCM_OK) {
 *         ... vp_lcm_map_from_msg(&m, &cfg, obst, cap, &n, &err) ...
 *         voroplan_map_t_decode_cleanup(&m);
 *     }
 */
#ifndef VP_LCM_CONVERT_H
#define VP_LCM_CONVERT_H

#include <stddef.h>
#include <stdint.h>

#include "voroplan/voroplan.h"
#include "voroplan_detection_t.h"
#include "voroplan_forget_t.h"
#include "voroplan_map_t.h"
#include "voroplan_move_t.h"
#include "voroplan_obstacle_t.h"
#include "voroplan_path_t.h"
#include "voroplan_plan_request_t.h"
#include "voroplan_pose_t.h"
#include "voroplan_roadmap_t.h"
#include "voroplan_status_t.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Why a message was rejected: the daemon's status counters (status_t.rejected_*). */
typedef enum {
    VP_LCM_OK = 0,
    VP_LCM_REJ_DECODE = 1,    /* not decodable: garbage, truncated, fingerprint, trailing bytes */
    VP_LCM_REJ_COUNT = 2,     /* a count < 0 or above the static maximum */
    VP_LCM_REJ_VALUE = 3,     /* NaN/Inf, radius <= 0, invalid polygon/workspace, unknown enum value */
    VP_LCM_REJ_DUPLICATE = 4, /* an obstacle id used twice */
    VP_LCM_REJ_STATE = 5      /* valid, but not applicable now (no map, capacity, start in collision) */
} vp_lcm_reject_t;

#define VP_LCM_REASON_MAX 256
#define VP_LCM_STRING_MAX 1024 /* longest string field accepted (bytes with the NUL) */

typedef struct {
    vp_lcm_reject_t kind;
    char msg[VP_LCM_REASON_MAX]; /* one line, no newline */
} vp_lcm_error_t;

/* "decode", "count", "value", "duplicate", "state" ("ok" for VP_LCM_OK). */
const char *vp_lcm_reject_name(vp_lcm_reject_t kind);

/* Set err (kind and a printf-style line); returns kind. */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((format(printf, 3, 4)))
#endif
vp_lcm_reject_t vp_lcm_fail(vp_lcm_error_t *err, vp_lcm_reject_t kind, const char *fmt, ...);

/* ---- decoding (steps 1 and 2) ------------------------------------------------------------------
 * On VP_LCM_OK *out holds the decoded message: release it with voroplan_<type>_decode_cleanup.
 * On a rejection nothing is allocated and *out is zeroed. */
vp_lcm_reject_t vp_lcm_decode_map(const void *buf, size_t len, voroplan_map_t *out, vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_detection(const void *buf, size_t len, voroplan_detection_t *out,
                                        vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_forget(const void *buf, size_t len, voroplan_forget_t *out, vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_move(const void *buf, size_t len, voroplan_move_t *out, vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_plan_request(const void *buf, size_t len, voroplan_plan_request_t *out,
                                           vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_pose(const void *buf, size_t len, voroplan_pose_t *out, vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_path(const void *buf, size_t len, voroplan_path_t *out, vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_roadmap(const void *buf, size_t len, voroplan_roadmap_t *out, vp_lcm_error_t *err);
vp_lcm_reject_t vp_lcm_decode_status(const void *buf, size_t len, voroplan_status_t *out, vp_lcm_error_t *err);

/* ---- messages -> library types (step 3) --------------------------------------------------------- */

/* One obstacle; `field` names it in messages ("obstacle", "obstacles[3]"). */
vp_lcm_reject_t vp_lcm_obstacle_from_msg(const voroplan_obstacle_t *m, const char *field, vp_obstacle_t *ob,
                                         vp_lcm_error_t *err);

/* A map: cfg gets workspace, robot radius and safety (its diagram is left as it was), obst[0..*n)
 * the obstacles; cap is the size of obst. Ids are checked for duplicates (O(n log n), scratch from
 * the heap). */
vp_lcm_reject_t vp_lcm_map_from_msg(const voroplan_map_t *m, vp_planner_cfg_t *cfg, vp_obstacle_t *obst,
                                    size_t cap, size_t *n, vp_lcm_error_t *err);

/* A pose: finite x, y, heading. */
vp_lcm_reject_t vp_lcm_pose_from_msg(const voroplan_pose_t *m, const char *field, vp_vec2_t *pos, double *heading,
                                     vp_lcm_error_t *err);

/* A detection: its pose and its obstacle. */
vp_lcm_reject_t vp_lcm_detection_from_msg(const voroplan_detection_t *m, vp_vec2_t *pos, double *heading,
                                          vp_obstacle_t *ob, vp_lcm_error_t *err);

/* A removal: its pose (finite) and the obstacle id (whether it is in the map is the daemon's check). */
vp_lcm_reject_t vp_lcm_forget_from_msg(const voroplan_forget_t *m, vp_vec2_t *pos, double *heading, int32_t *id,
                                       vp_lcm_error_t *err);

/* A move: its pose, the id removed and the obstacle added. */
vp_lcm_reject_t vp_lcm_move_from_msg(const voroplan_move_t *m, vp_vec2_t *pos, double *heading, int32_t *old_id,
                                     vp_obstacle_t *ob, vp_lcm_error_t *err);

/* A plan request: finite start and goal, a known diagram, map_seq >= 0 or MAP_ANY, known flags. */
vp_lcm_reject_t vp_lcm_plan_request_from_msg(const voroplan_plan_request_t *m, vp_vec2_t *start, vp_vec2_t *goal,
                                             vp_diagram_t *diagram, vp_lcm_error_t *err);

/* A path (the fake sensor's edge): a known status, finite points and length; STATUS_OK has >= 1 point. */
vp_lcm_reject_t vp_lcm_path_check(const voroplan_path_t *m, vp_lcm_error_t *err);

/* ---- library types -> messages ----------------------------------------------------------------
 * LCM's C structs hold [n][2] arrays as double **: these holders own the rows, so a message can be
 * filled without allocating. */
typedef struct {
    voroplan_obstacle_t msg;
    double xy[VP_MAX_POLY_VERTS][2];
    double *rows[VP_MAX_POLY_VERTS];
} vp_lcm_obstacle_buf_t;

/* Fill b->msg from ob (the message points into b: keep b alive while it is used). */
void vp_lcm_obstacle_to_msg(const vp_obstacle_t *ob, vp_lcm_obstacle_buf_t *b);

/* Point rows for a [n][2] message array: rows[i] = xy[i]. */
void vp_lcm_rows(double (*xy)[2], double **rows, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* VP_LCM_CONVERT_H */
