/*
 * fuzz_lcm.c — libFuzzer harness: LCM bytes -> vp_lcm_decode_* (the raw walk, then LCM's decoder) ->
 * the *_from_msg validation and conversion (apps/common/vp_lcm_convert.c), as vp_daemon and
 * vp_fake_sensor run them on every message they receive.
 *
 * Input: the first byte picks the message type (value % 9: map, detection, plan_request, pose, path,
 * roadmap, status, forget, move), the rest is the message as it arrives on the wire (gen_lcm_seeds.c writes seeds).
 * Checks: no crash, leak or sanitizer report (ASan's leak check runs at exit); a rejection has a kind
 * and a one-line message; an accepted message re-encodes to exactly the bytes received (nothing was
 * skipped or invented); what the conversion accepts obeys its promises (finite values, radius > 0,
 * min < max, safety >= 0, every obstacle passing vp_obstacle_check, a known diagram) and converts
 * back to the same message values (vp_lcm_obstacle_to_msg then from_msg: the same obstacle).
 */
#include "vp_lcm_convert.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FZ_CAP 12000 /* the daemon's capacity (host build) */

static vp_obstacle_t g_obst[FZ_CAP];
static uint8_t g_buf[1 << 21];

static void finding(const char *kind, const char *fmt, const char *arg)
{
    fprintf(stderr, "FINDING %s: ", kind);
    fprintf(stderr, fmt, arg);
    fputc('\n', stderr);
    abort();
}

static void check_err(vp_lcm_reject_t k, const vp_lcm_error_t *err)
{
    if (k == VP_LCM_OK || err->kind != k) {
        finding("lcm-reject-kind", "%s", "rejection kind not recorded");
    }
    if (memchr(err->msg, '\0', sizeof err->msg) == NULL || err->msg[0] == '\0' || strchr(err->msg, '\n') != NULL) {
        finding("lcm-reject-message", "%s", "the rejection message is not one terminated line");
    }
}

static void same_bytes(int n, const uint8_t *in, size_t len, const char *type)
{
    if (n < 0 || (size_t)n != len || memcmp(g_buf, in, len) != 0) {
        finding("lcm-reencode", "an accepted %s does not re-encode to the bytes received", type);
    }
}

static void check_obstacle(const vp_obstacle_t *ob, const voroplan_obstacle_t *m)
{
    vp_lcm_obstacle_buf_t b;
    vp_obstacle_t back;
    vp_lcm_error_t err;
    if (vp_obstacle_check(ob) != VP_OK) {
        finding("lcm-obstacle-invalid", "%s", "an accepted obstacle fails vp_obstacle_check");
    }
    if (ob->id != m->id || (ob->shape == VP_SHAPE_CIRCLE) != (m->shape == VOROPLAN_OBSTACLE_T_SHAPE_CIRCLE)) {
        finding("lcm-obstacle-convert", "%s", "id or shape changed in the conversion");
    }
    if (ob->shape == VP_SHAPE_CIRCLE && !(ob->circle.r > 0 && isfinite(ob->circle.r))) {
        finding("lcm-obstacle-invalid", "%s", "an accepted circle has a radius that is not > 0 and finite");
    }
    vp_lcm_obstacle_to_msg(ob, &b);
    memset(&back, 0, sizeof back);
    if (vp_lcm_obstacle_from_msg(&b.msg, "roundtrip", &back, &err) != VP_LCM_OK) {
        finding("lcm-obstacle-roundtrip", "the converted obstacle is refused on the way back: %s", err.msg);
    }
    if (back.id != ob->id || back.shape != ob->shape || back.n_verts != ob->n_verts ||
        (ob->shape == VP_SHAPE_CIRCLE ? memcmp(&back.circle, &ob->circle, sizeof back.circle) != 0
                                      : memcmp(back.verts, ob->verts, ob->n_verts * sizeof ob->verts[0]) != 0)) {
        finding("lcm-obstacle-roundtrip", "%s", "the obstacle changes on the way to a message and back");
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    vp_lcm_error_t err;
    vp_lcm_reject_t k;
    const uint8_t *b;
    size_t len;
    if (size < 1) {
        return 0;
    }
    b = data + 1;
    len = size - 1;
    memset(&err, 0, sizeof err);
    switch (data[0] % 9) {
    case 0: {
        voroplan_map_t m;
        vp_planner_cfg_t cfg;
        size_t n = 0;
        k = vp_lcm_decode_map(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_map_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "map_t");
        vp_planner_cfg_default(&cfg);
        k = vp_lcm_map_from_msg(&m, &cfg, g_obst, FZ_CAP, &n, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
        } else {
            if (!(cfg.ws_min.x < cfg.ws_max.x) || !(cfg.ws_min.y < cfg.ws_max.y) || !(cfg.robot_radius > 0) ||
                !isfinite(cfg.robot_radius) || !(cfg.safety >= 0) || !isfinite(cfg.safety) ||
                n != (size_t)m.n_obstacles) {
                finding("lcm-map-invalid", "%s", "an accepted map breaks its promises");
            }
            for (size_t i = 0; i < n; i++) {
                check_obstacle(&g_obst[i], &m.obstacles[i]);
                for (size_t j = 0; j < i && n <= 64; j++) {
                    if (g_obst[j].id == g_obst[i].id) {
                        finding("lcm-map-duplicate", "%s", "an accepted map has an id twice");
                    }
                }
            }
        }
        voroplan_map_t_decode_cleanup(&m);
        break;
    }
    case 1: {
        voroplan_detection_t m;
        vp_vec2_t pos;
        double heading;
        vp_obstacle_t ob;
        k = vp_lcm_decode_detection(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_detection_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "detection_t");
        k = vp_lcm_detection_from_msg(&m, &pos, &heading, &ob, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
        } else {
            if (!isfinite(pos.x) || !isfinite(pos.y) || !isfinite(heading)) {
                finding("lcm-detection-invalid", "%s", "an accepted detection has a non-finite pose");
            }
            check_obstacle(&ob, &m.obstacle);
        }
        voroplan_detection_t_decode_cleanup(&m);
        break;
    }
    case 2: {
        voroplan_plan_request_t m;
        vp_vec2_t s, g;
        vp_diagram_t d = (vp_diagram_t)7;
        k = vp_lcm_decode_plan_request(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_plan_request_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "plan_request_t");
        k = vp_lcm_plan_request_from_msg(&m, &s, &g, &d, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
        } else if (!isfinite(s.x) || !isfinite(s.y) || !isfinite(g.x) || !isfinite(g.y) ||
                   (d != VP_DIAGRAM_POWER && d != VP_DIAGRAM_VORONOI)) {
            finding("lcm-request-invalid", "%s", "an accepted plan request breaks its promises");
        }
        voroplan_plan_request_t_decode_cleanup(&m);
        break;
    }
    case 3: {
        voroplan_pose_t m;
        vp_vec2_t pos;
        double heading;
        k = vp_lcm_decode_pose(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_pose_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "pose_t");
        k = vp_lcm_pose_from_msg(&m, "pose", &pos, &heading, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
        } else if (!isfinite(pos.x) || !isfinite(pos.y) || !isfinite(heading)) {
            finding("lcm-pose-invalid", "%s", "an accepted pose is not finite");
        }
        voroplan_pose_t_decode_cleanup(&m);
        break;
    }
    case 4: {
        voroplan_path_t m;
        k = vp_lcm_decode_path(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_path_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "path_t");
        k = vp_lcm_path_check(&m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
        } else {
            if (m.status == VOROPLAN_PATH_T_STATUS_OK && m.n_points < 1) {
                finding("lcm-path-invalid", "%s", "an accepted ok path has no points");
            }
            for (int32_t i = 0; i < m.n_points; i++) {
                if (!isfinite(m.points[i][0]) || !isfinite(m.points[i][1])) {
                    finding("lcm-path-invalid", "%s", "an accepted path has a non-finite point");
                }
            }
        }
        voroplan_path_t_decode_cleanup(&m);
        break;
    }
    case 5: {
        voroplan_roadmap_t m;
        k = vp_lcm_decode_roadmap(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_roadmap_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "roadmap_t");
        voroplan_roadmap_t_decode_cleanup(&m);
        break;
    }
    case 6: {
        voroplan_status_t m;
        k = vp_lcm_decode_status(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_status_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "status_t");
        voroplan_status_t_decode_cleanup(&m);
        break;
    }
    case 7: {
        voroplan_forget_t m;
        vp_vec2_t pos;
        double heading;
        int32_t id = -7;
        k = vp_lcm_decode_forget(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_forget_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "forget_t");
        k = vp_lcm_forget_from_msg(&m, &pos, &heading, &id, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
        } else if (!isfinite(pos.x) || !isfinite(pos.y) || !isfinite(heading) || id != m.obstacle_id) {
            finding("lcm-forget-invalid", "%s", "an accepted forget has a non-finite pose or another id");
        }
        voroplan_forget_t_decode_cleanup(&m);
        break;
    }
    default: {
        voroplan_move_t m;
        vp_vec2_t pos;
        double heading;
        int32_t old_id = -7;
        vp_obstacle_t ob;
        k = vp_lcm_decode_move(b, len, &m, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
            break;
        }
        same_bytes(voroplan_move_t_encode(g_buf, 0, (int)sizeof g_buf, &m), b, len, "move_t");
        k = vp_lcm_move_from_msg(&m, &pos, &heading, &old_id, &ob, &err);
        if (k != VP_LCM_OK) {
            check_err(k, &err);
        } else {
            if (!isfinite(pos.x) || !isfinite(pos.y) || !isfinite(heading) || old_id != m.old_id) {
                finding("lcm-move-invalid", "%s", "an accepted move has a non-finite pose or another old id");
            }
            check_obstacle(&ob, &m.obstacle);
        }
        voroplan_move_t_decode_cleanup(&m);
        break;
    }
    }
    return 0;
}
