/*
 * lcm_it.h — what the LCM integration tests share when they talk to a vp_daemon: the last status
 * and the last path as a test keeps them, and pumping LCM for a while. Test code (it allocates).
 */
#ifndef LCM_IT_H
#define LCM_IT_H

#include <lcm/lcm.h>
#include <stdbool.h>
#include <stdint.h>

#include "voroplan_path_t.h"
#include "voroplan_status_t.h"
#include "vp_lcm_util.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Decode a status_t into *out (every counter; last_error is not kept: NULL). false, and *out as it
 * was, when the bytes do not decode. */
bool lcm_it_status(const lcm_recv_buf_t *rb, voroplan_status_t *out);

/* A received path_t, its points copied (pts owned: lcm_it_path frees the previous ones). */
typedef struct {
    int32_t seq, request_id, map_seq, detection_seq, n;
    int8_t status;
    double length;
    double (*pts)[2];
} lcm_it_path_t;

/* Decode a path_t into *out. false, and *out as it was, when the bytes do not decode. */
bool lcm_it_path(const lcm_recv_buf_t *rb, lcm_it_path_t *out);
void lcm_it_path_free(lcm_it_path_t *p);

/* Handle LCM messages for ms milliseconds. */
void lcm_it_pump_ms(lcm_t *lcm, int ms);

/* What a test keeps of the daemon it talks to: its last status (have_st once one arrived) and its
 * last path, with the number of paths received. */
typedef struct {
    voroplan_status_t st;
    bool have_st;
    lcm_it_path_t path;
    long paths;
} lcm_it_daemon_t;

/* Clear *d (no status; a path with request_id, map_seq and detection_seq -1) and subscribe it to the
 * status and path channels of ch. */
void lcm_it_watch(lcm_t *lcm, const vp_lcm_channels_t *ch, lcm_it_daemon_t *d);

/* Handle messages until a status has arrived (true) or timeout_ms have passed (false). */
bool lcm_it_wait_status(lcm_t *lcm, lcm_it_daemon_t *d, int timeout_ms);

#ifdef __cplusplus
}
#endif

#endif /* LCM_IT_H */
