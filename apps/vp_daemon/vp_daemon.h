/*
 * vp_daemon.h — what the daemon's two files share: its state (daemon_t), the planner, the message
 * handlers (vp_daemon.c) and the journal glue (vp_daemon_journal.c: journaling, snapshot, replay).
 * Internal to apps/vp_daemon.
 */
#ifndef VP_DAEMON_H
#define VP_DAEMON_H

#include <stdbool.h>
#include <stdint.h>

#include <lcm/lcm.h>

#include "voroplan/voroplan.h"
#include "vp_journal.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"

#define DAEMON_NAME "vp_daemon"

/* the fleet (vp_daemon_fleet.c, docs/lcm-protocol.md "The fleet") */
#define FLEET_MAX_ROBOTS 99            /* robot ids 1..99 */
#define FLEET_DISC_ID_BASE 2000000000  /* robot k's disc is obstacle FLEET_DISC_ID_BASE + k; ids from
                                          FLEET_DISC_ID_BASE on are reserved (rejected) in fleet mode */
#define FLEET_MAX_SHARED 4096          /* obstacles learned from other robots, kept across new maps */
#define FLEET_BASE_MAX 48

typedef struct {
    bool live;           /* its disc is in the map (or waits for one) */
    double last_us;      /* monotonic time of its last pose */
    vp_vec2_t pos;
    vp_real r;           /* the disc's radius in the planner now (shrunk off our own position if need be) */
    bool moving;         /* its last pose differed from the one before (a holding or parked robot: false) */
} fleet_robot_t;

typedef struct {
    int id;                          /* this robot, 1..99; 0: not in a fleet */
    char base[FLEET_BASE_MAX];       /* channels of robot k: <base><k>_<KIND> */
    double margin;                   /* disc radius = robot radius + margin */
    double timeout_us;               /* a disc is dropped after this long without a pose */
    fleet_robot_t robots[FLEET_MAX_ROBOTS + 1];
    vp_obstacle_t shared[FLEET_MAX_SHARED]; /* learned from other robots (re-added after a new map) */
    size_t n_shared;
    int64_t n_applied, n_known, n_clashes, n_poses, n_timeouts, n_snapshots, n_pose_msgs;
    int64_t n_yields;                /* plans not made: this robot inside a moving lower-id robot's disc */
    double pose_us_sum, pose_us_max;
} fleet_t;

typedef struct {
    lcm_t *lcm;
    vp_lcm_channels_t ch;
    double status_period_us;
    double exit_after_us;  /* 0: never */
    bool quiet;
    vp_plan_opts_t opts;

    bool have_map;
    int32_t map_seq;
    vp_diagram_t diagram;  /* of the map held (or of the next one) */
    vp_model_t model;      /* --model: how the maps' obstacles become circles (power mode) */
    vp_real tolerance;     /* --tolerance: the cover model's */
    bool have_request;
    int32_t request_id;
    int32_t req_map_seq;   /* the map the request names, or MAP_ANY */
    bool req_answered;     /* the request has been answered on its map (a new map then ends it) */
    vp_vec2_t goal;
    vp_vec2_t cur;         /* where the robot is: the request's start, then poses and detections */
    bool have_pose;

    int32_t last_det_seq;  /* the last change (detection, forget, move) applied, -1: none */
    int32_t last_det_id;   /* its obstacle id (the new one for a move) */
    uint8_t last_det_kind; /* its VP_JREC_* type */
    int32_t last_answer;   /* detection_seq of the last path planned (-1: a map or request) */
    int64_t handled, rejected_kind[6];
    int64_t duplicates, maps_missed, changes_missed, requests_dropped;

    /* the journal */
    const char *journal_path;
    vp_journal_t jn;
    bool journal_on, replaying;
    unsigned journal_batch;
    uint64_t journal_max;
    int64_t journal_replayed, journal_dropped;
    int64_t paths_published;
    int32_t path_seq, roadmap_seq, status_seq;
    double last_latency_us;
    char last_error[VP_LCM_REASON_MAX + 64];
    fleet_t fleet;
} daemon_t;

/* the planner (host capacities: large, static) */
extern vp_planner_t g_planner;

/* vp_daemon.c */
int64_t rejected_total(const daemon_t *d);
void reject(daemon_t *d, const char *channel, const vp_lcm_error_t *err);
void on_map(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_detection(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_plan_request(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_forget(const lcm_recv_buf_t *rb, const char *channel, void *user);
void on_move(const lcm_recv_buf_t *rb, const char *channel, void *user);

vp_err_t add_built(const vp_obstacle_t *ob);
vp_err_t remove_built(int32_t id);
bool same_obstacle(const vp_obstacle_t *a, const vp_obstacle_t *b);
void plan_and_publish(daemon_t *d, int32_t detection_seq, double t0);
void publish_roadmap(daemon_t *d);

/* vp_daemon_fleet.c */
/* --fleet K: subscribe to the other robots' DETECTION, FORGET, MOVE and POSE. 0, or 1 (LCM). */
int fleet_subscribe(daemon_t *d);
/* an obstacle id of a robot disc (not accepted from any message in fleet mode) */
bool fleet_id_reserved(const daemon_t *d, int32_t id);
/* after a new map was built: the shared obstacles and the live discs go back in */
void fleet_after_map(daemon_t *d);
/* before a plan: a disc that covers our own position is shrunk off it (never below the robot), except
 * the disc of a moving robot with a lower id: then this robot yields (no plan). The robot to yield to,
 * or 0. */
int fleet_fit_discs(daemon_t *d);
/* drop the discs of robots whose poses stopped (the main loop, every turn) */
void fleet_tick(daemon_t *d, double now_us);

/* vp_daemon_journal.c */
/* Append the message before it is acted on; false (the message rejected, counted) if it cannot be
 * written. True without a journal and during the replay. */
bool journal_log(daemon_t *d, uint8_t type, const void *buf, size_t len, const char *channel);
/* After a record was acted on: past --journal-max-bytes, a snapshot into a new journal. */
void journal_after(daemon_t *d);
/* Replay --journal FILE, then open it for appending (check_only: print and leave it). 0, or 1. */
int journal_start(daemon_t *d, bool check_only);

#endif /* VP_DAEMON_H */
