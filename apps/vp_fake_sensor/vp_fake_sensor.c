/*
 * vp_fake_sensor — the robot and its sensor as a separate LCM process, driven by a scenario file.
 * It publishes the known map and a plan request, follows each path it receives at robot.speed with a
 * fixed time step (the same motion as `vp_plan sim`: vp_sim_robot_*), publishes its pose, detects the
 * scenario's unknown obstacles with libccd (the sensor's sector against each true shape, piece by
 * piece as vp_plan sim), stops, publishes the detection and waits for the new path. The detection is
 * what vp_plan sim gives its planner: in the cover model (power mode, the default) the true shape, a
 * wall whole as a wall (obstacle_t SHAPE_SEGMENT / SHAPE_CAPSULE, the file's id; a later piece of
 * the same wall sends it again, answered as a repeat with a replan), a non-convex polygon as its
 * convex pieces; in the circumscribed model and in voronoi mode the circumscribed circle, as the
 * paper's robot reports it. The known map is sent the same way. It ends at the goal or when the daemon reports no path, writes the
 * trajectory JSON (the fields of `vp_plan sim`, through vp_sim_write_json) and checks its own
 * trajectory against the true obstacles with libccd (the robot disc swept along each segment).
 * Each run numbers its map and its request with a run nonce and takes only a path that names both
 * (a path planned for another client's request or map is never followed). --resume: a restarted
 * sensor asks the daemon for the current path from the robot's last known pose and goes on.
 * --drop P: drops that share of its own LCM traffic (a packet-loss test where netem is missing).
 * See --help.
 */
#define _POSIX_C_SOURCE 200809L /* nanosleep, sigaction with -std=c99 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include "voroplan/voroplan.h"
#include "vp_ccd_geom.h"
#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"
#include "vp_scenario.h"
#include "vp_sim.h"

/* ---- declarations ---------------------------------------------------------------------------- */

#define PROG "vp_fake_sensor"
#define CLEAR_TOL 1e-6 /* metres forgiven by the collision check (as vp_sim's safety net) */

enum { EXIT_REACHED = 0, EXIT_ERROR = 1, EXIT_USAGE = 2, EXIT_NO_PATH = 3, EXIT_TIMEOUT = 4, EXIT_COLLISION = 5 };

typedef struct {
    lcm_t *lcm;
    vp_lcm_channels_t ch;
    const char *file;
    vp_scenario_t scn;
    vp_sim_opts_t o;
    double timeout_s;    /* waiting for a path / the daemon */
    double speedup;      /* simulated seconds per wall second; 0: as fast as possible */
    int pose_every;      /* publish a pose every N steps */
    bool progress;

    bool resume;         /* do not publish the map: ask for the path from the daemon's last pose */
    double drop;         /* share of published and received messages dropped (tests) */
    uint32_t drop_seed;
    int64_t dropped;
    int32_t nonce;       /* this run's request id and map seq */
    int32_t map_seq;     /* the map this run's request names */

    /* what the daemon said */
    bool have_status;
    voroplan_status_t status;  /* the last one (strings not kept) */
    bool path_ready;           /* a path matching (want_request, want_detection) arrived */
    int32_t want_request, want_detection;
    int8_t path_status;
    char path_reason[VP_LCM_REASON_MAX];
    vp_vec2_t *path_pts;
    size_t path_n;
    double path_length, path_plan_us;
    int64_t bad_messages;

    /* the run */
    vp_sim_result_t r;
    vp_sim_robot_t robot;
    int32_t det_seq;
    double t_wall0;
    double lat_sum, lat_max;
    size_t ccd_disagree;

    /* --fleet K: robot K of a fleet (docs/lcm-protocol.md "The fleet") */
    int fleet_id;
    const char *fleet_base;
    int32_t *fleet_known;      /* obstacle ids the other robots reported (and did not forget) */
    size_t n_fleet_known, cap_fleet_known;
    int32_t req_n;             /* replan requests of this run: request_id nonce + req_n */
    int32_t cur_request;       /* the request the daemon holds: nonce, then the last replan's */
    bool holding;              /* no path now (another robot in the way): the robot waits */
    double hold_since_us;
    int64_t shared_skipped;    /* obstacles seen that another robot had reported: not detected again */
    int64_t fleet_replans, fleet_holds;
    double fleet_lat_sum, fleet_lat_max;  /* replan request -> its path, wall clock */
    double linger_s;
    int64_t poses_published;
    FILE *track;               /* --track FILE */
} fs_t;

static volatile sig_atomic_t g_stop;

static void on_signal(int sig);
static void usage(FILE *f);
static double distance(vp_vec2_t a, vp_vec2_t b);
static bool push_point(vp_sim_result_t *r, vp_vec2_t q);
static bool push_path(fs_t *s, vp_vec2_t from);
static void on_path(const lcm_recv_buf_t *rb, const char *channel, void *user);
static void on_status(const lcm_recv_buf_t *rb, const char *channel, void *user);
static bool wait_daemon(fs_t *s);
static int wait_path(fs_t *s, int32_t request, int32_t detection, bool republish, const voroplan_detection_t *det);
static void publish_map(fs_t *s);
static void publish_request(fs_t *s);
static void publish_pose(fs_t *s);
static int detect(fs_t *s, size_t i);
static int drive(fs_t *s);
static size_t check_collisions(const fs_t *s);
static int fail(fs_t *s, vp_sim_status_t st, int code, const char *fmt, ...);
static bool drop_now(fs_t *s);
static void track(fs_t *s, const char *what, double a, double b);
static void on_fleet_change(const lcm_recv_buf_t *rb, const char *channel, void *user);
static bool fleet_knows(const fs_t *s, int32_t id);
static int fleet_replan(fs_t *s);
static void detection_obstacle(const fs_t *s, size_t i, vp_obstacle_t *ob);
static bool true_shape(const vp_scenario_t *scn, size_t j, vp_obstacle_t *ob);

/* ---- helpers --------------------------------------------------------------------------------- */

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void usage(FILE *f)
{
    fputs("usage: vp_fake_sensor SCENARIO.json [--lcm-url URL] [--prefix P] [--channel KIND=NAME]...\n"
          "                      [--diagram power|voronoi] [--dt SECONDS] [--timeout SECONDS]\n"
          "                      [--speedup F] [--pose-every N] [--json OUT.json] [--svg OUT.svg] [--progress]\n"
          "                      [--resume] [--drop P] [--drop-seed N] [--recv-buf BYTES]\n"
          "                      [--fleet K [--fleet-base B]] [--track FILE] [--linger S]\n"
          "\n"
          "The robot and its sensor for vp_daemon, from a scenario file (voroplan-scenario/1). It waits\n"
          "for the daemon's STATUS, publishes MAP (the known obstacles) and PLAN_REQUEST (start, goal),\n"
          "follows each PATH at robot.speed in steps of --dt simulated seconds, publishes POSE every\n"
          "--pose-every steps, detects the unknown obstacles with libccd (the sensor's sector, range\n"
          "sensor.range and opening sensor.fov_deg centred on the heading, against each true shape),\n"
          "stops, publishes DETECTION (in the cover model the true shape, a wall as a segment; else the\n"
          "circumscribed circle) and waits for the new PATH.\n"
          "At the end it writes the trajectory JSON (the fields of `vp_plan sim`) to stdout or --json and\n"
          "checks the trajectory against every true obstacle with libccd (the robot disc swept along\n"
          "each segment); a collision is reported on stderr.\n"
          "The scenario format: docs/scenario.md; the channels and messages: docs/lcm-protocol.md (installed:\n"
          "share/doc/voroplan/docs/).\n"
          "\n",
          f);
    vp_lcm_channels_usage(f);
    fputs("  --diagram D          diagram asked for in the plan request (default power)\n"
          "  --dt S               simulated seconds per step, > 0 (default 0.05, as vp_plan sim)\n"
          "  --timeout S          seconds to wait for the daemon and for each path (default 10)\n"
          "  --speedup F          simulated seconds per wall-clock second; 0: as fast as possible (default 0)\n"
          "  --pose-every N       publish a pose every N steps (default 10)\n"
          "  --json FILE          write the trajectory JSON there instead of stdout\n"
          "  --svg FILE           draw the run (paper Figures 3-5) from the map and the detections\n"
          "  --progress           one line per detection, new path and every 10 simulated seconds\n"
          "  --resume             a restarted robot: publish no map, ask for the path from the daemon's last\n"
          "                       pose on the map it holds (plan_request_t.FLAG_FROM_POSE), go on from there\n"
          "  --fleet K            robot K (1..99) of a fleet: own channels <base>K_<KIND> (unless --prefix); an\n"
          "                       obstacle another robot reported is not detected again (the daemon holds it);\n"
          "                       the robot replans from where it stands at every pose (the other robots'\n"
          "                       discs move) and holds its position while there is no path\n"
          "  --fleet-base B       the fleet's channel base (default VOROPLAN_R)\n"
          "  --track FILE         one line per step and event: 'P|D|S|W|G monotonic_us a b' (P position x y,\n"
          "                       D detected id, S seen but reported by another robot id, W holding x y, G goal)\n"
          "  --linger S           after the goal, go on publishing the pose (10 Hz) for S seconds (a parked robot)\n"
          "  --drop P             drop a share P (0..1) of the map, request and detection messages it sends\n"
          "                       and of the paths it receives (a packet-loss test); --drop-seed N (default 1)\n"
          "\n"
          "Exit: 0 goal reached without collision, 3 no path, 4 timeout (no daemon, no path), 5 collision,\n"
          "2 usage or invalid scenario, 1 other errors.\n",
          f);
}

static double distance(vp_vec2_t a, vp_vec2_t b)
{
    return hypot((double)a.x - (double)b.x, (double)a.y - (double)b.y);
}

static bool push_point(vp_sim_result_t *r, vp_vec2_t q)
{
    if (r->n_traj > 0 && r->traj[r->n_traj - 1u].x == q.x && r->traj[r->n_traj - 1u].y == q.y) {
        return true;
    }
    if (r->n_traj == r->cap_traj) {
        size_t cap = r->cap_traj == 0 ? 64 : 2 * r->cap_traj;
        vp_vec2_t *t = realloc(r->traj, cap * sizeof *t);
        if (t == NULL) {
            return false;
        }
        r->traj = t;
        r->cap_traj = cap;
    }
    r->traj[r->n_traj++] = q;
    return true;
}

/* the received path becomes r.paths[n_paths], starting exactly at `from` */
static bool push_path(fs_t *s, vp_vec2_t from)
{
    vp_sim_result_t *r = &s->r;
    if (r->n_paths == r->cap_paths) {
        size_t cap = r->cap_paths == 0 ? 4 : 2 * r->cap_paths;
        vp_sim_path_t *t = realloc(r->paths, cap * sizeof *t);
        if (t == NULL) {
            return false;
        }
        r->paths = t;
        r->cap_paths = cap;
    }
    r->paths[r->n_paths].pts = s->path_pts;
    r->paths[r->n_paths].n = s->path_n;
    r->paths[r->n_paths].length = s->path_length;
    r->paths[r->n_paths].from = from;
    s->path_pts[0] = from;
    s->path_pts = NULL;
    r->n_paths++;
    return true;
}

/* --drop: true for that share of the messages (a fixed-seed generator of its own: repeatable) */
static bool drop_now(fs_t *s)
{
    if (!(s->drop > 0.0)) {
        return false;
    }
    uint32_t x = s->drop_seed; /* xorshift32 (the state is never 0: seeded through a mix in main) */
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    s->drop_seed = x;
    if ((double)(x >> 8) / 16777216.0 < s->drop) {
        s->dropped++;
        return true;
    }
    return false;
}

static int fail(fs_t *s, vp_sim_status_t st, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->r.msg, sizeof s->r.msg, fmt, ap);
    va_end(ap);
    s->r.status = st;
    return code;
}

/* ---- LCM ------------------------------------------------------------------------------------- */

static void on_path(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    fs_t *s = user;
    voroplan_path_t m;
    vp_lcm_error_t err;
    if (vp_lcm_decode_path(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        s->bad_messages++;
        fprintf(stderr, PROG ": rejected %s (%s): %s\n", channel, vp_lcm_reject_name(err.kind), err.msg);
        return;
    }
    if (vp_lcm_path_check(&m, &err) != VP_LCM_OK) {
        s->bad_messages++;
        fprintf(stderr, PROG ": rejected %s (%s): %s\n", channel, vp_lcm_reject_name(err.kind), err.msg);
    } else if (!s->path_ready && m.request_id == s->want_request && m.map_seq == s->map_seq &&
               m.detection_seq == s->want_detection && !drop_now(s)) {
        /* only the path that answers this run's request, on this run's map, for this change */
        free(s->path_pts);
        s->path_pts = malloc((m.n_points > 0 ? (size_t)m.n_points : 1u) * sizeof *s->path_pts);
        if (s->path_pts != NULL) {
            for (int32_t i = 0; i < m.n_points; i++) {
                s->path_pts[i].x = (vp_real)m.points[i][0];
                s->path_pts[i].y = (vp_real)m.points[i][1];
            }
            s->path_n = (size_t)m.n_points;
            s->path_length = m.length;
            s->path_plan_us = m.plan_us;
            s->path_status = m.status;
            snprintf(s->path_reason, sizeof s->path_reason, "%s", m.reason);
            s->path_ready = true;
        }
    }
    voroplan_path_t_decode_cleanup(&m);
}

static void on_status(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    fs_t *s = user;
    voroplan_status_t m;
    vp_lcm_error_t err;
    if (vp_lcm_decode_status(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        s->bad_messages++;
        fprintf(stderr, PROG ": rejected %s (%s): %s\n", channel, vp_lcm_reject_name(err.kind), err.msg);
        return;
    }
    s->status = m;
    s->status.last_error = NULL;
    s->have_status = true;
    voroplan_status_t_decode_cleanup(&m);
}

static bool wait_daemon(fs_t *s)
{
    double t_end = vp_lcm_mono_us() + s->timeout_s * 1e6;
    while (!s->have_status && !g_stop && vp_lcm_mono_us() < t_end) {
        lcm_handle_timeout(s->lcm, 50);
    }
    return s->have_status;
}

/* Wait for the path answering (request, detection). republish: send map and request again every
 * second (a daemon that started after the first ones); det: send this detection again every 0.5 s
 * (UDP may drop it; the daemon answers a repeated detection seq with a replan). Returns 0, or
 * EXIT_TIMEOUT. */
static int wait_path(fs_t *s, int32_t request, int32_t detection, bool republish, const voroplan_detection_t *det)
{
    double t0 = vp_lcm_mono_us(), t_end = t0 + s->timeout_s * 1e6, next = t0 + (det != NULL ? 5e5 : 1e6);
    s->want_request = request;
    s->want_detection = detection;
    while (!s->path_ready && !g_stop) {
        double now = vp_lcm_mono_us();
        if (now >= t_end) {
            return EXIT_TIMEOUT;
        }
        if (republish && now >= next) {
            if (!s->resume) {
                publish_map(s);
            }
            publish_request(s);
            next = now + 1e6;
        }
        if (det != NULL && now >= next) {
            fprintf(stderr, PROG ": no path yet for detection %ld: sending it again\n", (long)det->seq);
            if (!drop_now(s)) {
                voroplan_detection_t_publish(s->lcm, s->ch.detection, det);
            }
            next = now + 5e5;
        }
        lcm_handle_timeout(s->lcm, 20);
    }
    return g_stop ? EXIT_ERROR : 0;
}

static void publish_map(fs_t *s)
{
    const vp_scenario_t *scn = &s->scn;
    voroplan_map_t m;
    vp_lcm_obstacle_buf_t *bufs = calloc(scn->n_obst > 0 ? scn->n_obst : 1u, sizeof *bufs);
    voroplan_obstacle_t *obs = calloc(scn->n_obst > 0 ? scn->n_obst : 1u, sizeof *obs);
    if (bufs == NULL || obs == NULL) {
        free(bufs);
        free(obs);
        fprintf(stderr, PROG ": out of memory\n");
        return;
    }
    size_t n = 0;
    vp_planner_cfg_t cfg;
    vp_scenario_planner_cfg(scn, s->o.diagram, &cfg);
    for (size_t i = 0; i < scn->n_obst; i++) {
        vp_obstacle_t ob; /* what vp_plan gives its planner: a wall whole in the cover model */
        if (vp_scenario_planner_obstacle(&scn->obst[i], scn->obst_piece != NULL ? &scn->obst_piece[i] : NULL, &cfg,
                                         &ob)) {
            vp_lcm_obstacle_to_msg(&ob, &bufs[n]);
            obs[n] = bufs[n].msg;
            n++;
        }
    }
    memset(&m, 0, sizeof m);
    m.utime = vp_lcm_utime_now();
    m.seq = s->map_seq;
    m.ws_min[0] = (double)scn->ws_min.x;
    m.ws_min[1] = (double)scn->ws_min.y;
    m.ws_max[0] = (double)scn->ws_max.x;
    m.ws_max[1] = (double)scn->ws_max.y;
    m.robot_radius = (double)scn->robot_radius;
    m.safety = (double)scn->safety;
    m.n_obstacles = (int32_t)n;
    m.obstacles = obs;
    if (!drop_now(s) && voroplan_map_t_publish(s->lcm, s->ch.map, &m) != 0) {
        fprintf(stderr, PROG ": publishing %s failed\n", s->ch.map);
    }
    free(obs);
    free(bufs);
}

static void publish_request_at(fs_t *s, int32_t id, vp_vec2_t start, int8_t flags)
{
    voroplan_plan_request_t m;
    memset(&m, 0, sizeof m);
    m.utime = vp_lcm_utime_now();
    m.request_id = id;
    m.map_seq = s->map_seq;
    m.flags = flags;
    m.start[0] = (double)start.x;
    m.start[1] = (double)start.y;
    m.goal[0] = (double)s->scn.goal.x;
    m.goal[1] = (double)s->scn.goal.y;
    m.diagram = s->o.diagram == VP_DIAGRAM_VORONOI ? VOROPLAN_PLAN_REQUEST_T_DIAGRAM_VORONOI
                                                   : VOROPLAN_PLAN_REQUEST_T_DIAGRAM_POWER;
    if (!drop_now(s) && voroplan_plan_request_t_publish(s->lcm, s->ch.plan_request, &m) != 0) {
        fprintf(stderr, PROG ": publishing %s failed\n", s->ch.plan_request);
    }
}

static void publish_request(fs_t *s)
{
    publish_request_at(s, s->nonce, s->scn.start, s->resume ? VOROPLAN_PLAN_REQUEST_T_FLAG_FROM_POSE : 0);
}

/* ---- the fleet ------------------------------------------------------------------------------- */

/* --track FILE: one line per event, monotonic microseconds first (tests/integration/fleet_check.c) */
static void track(fs_t *s, const char *what, double a, double b)
{
    if (s->track != NULL) {
        fprintf(s->track, "%s %.0f %.9g %.9g\n", what, vp_lcm_mono_us(), a, b);
    }
}

static bool fleet_knows(const fs_t *s, int32_t id)
{
    for (size_t i = 0; i < s->n_fleet_known; i++) {
        if (s->fleet_known[i] == id) {
            return true;
        }
    }
    return false;
}

static void fleet_know(fs_t *s, int32_t id, bool known)
{
    for (size_t i = 0; i < s->n_fleet_known; i++) {
        if (s->fleet_known[i] == id) {
            if (!known) {
                s->fleet_known[i] = s->fleet_known[--s->n_fleet_known];
            }
            return;
        }
    }
    if (known) {
        if (s->n_fleet_known == s->cap_fleet_known) {
            size_t cap = s->cap_fleet_known == 0 ? 64 : 2 * s->cap_fleet_known;
            int32_t *t = cap <= 65536 ? realloc(s->fleet_known, cap * sizeof *t) : NULL;
            if (t == NULL) {
                return; /* not known: at worst detected again (counted by fleet_check) */
            }
            s->fleet_known = t;
            s->cap_fleet_known = cap;
        }
        s->fleet_known[s->n_fleet_known++] = id;
    }
}

/* Another robot's DETECTION, FORGET or MOVE (validated as the daemon does): the ids known to the fleet. */
static void on_fleet_change(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    fs_t *s = user;
    size_t nb = strlen(s->fleet_base);
    const char *p = channel + nb, *kind;
    vp_lcm_error_t err;
    vp_vec2_t pos;
    double heading;
    long k = 0;
    if (strncmp(channel, s->fleet_base, nb) != 0) {
        return;
    }
    while (*p >= '0' && *p <= '9' && k < 1000) {
        k = k * 10 + (*p++ - '0');
    }
    if (*p != '_' || k < 1 || k > 99 || k == s->fleet_id) {
        return; /* our own (the daemon holds it), or not a robot's channel */
    }
    kind = p + 1;
    if (strcmp(kind, "DETECTION") == 0) {
        voroplan_detection_t m;
        vp_obstacle_t ob;
        if (vp_lcm_decode_detection(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
            s->bad_messages++;
            return;
        }
        if (vp_lcm_detection_from_msg(&m, &pos, &heading, &ob, &err) == VP_LCM_OK) {
            fleet_know(s, ob.id, true);
        } else {
            s->bad_messages++;
        }
        voroplan_detection_t_decode_cleanup(&m);
    } else if (strcmp(kind, "FORGET") == 0) {
        voroplan_forget_t m;
        int32_t id;
        if (vp_lcm_decode_forget(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
            s->bad_messages++;
            return;
        }
        if (vp_lcm_forget_from_msg(&m, &pos, &heading, &id, &err) == VP_LCM_OK) {
            fleet_know(s, id, false);
        } else {
            s->bad_messages++;
        }
        voroplan_forget_t_decode_cleanup(&m);
    } else if (strcmp(kind, "SHARED") == 0) {
        /* another daemon's snapshot (published when this robot appeared): all it holds is known */
        voroplan_map_t m;
        if (vp_lcm_decode_map(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
            s->bad_messages++;
            return;
        }
        for (int32_t i = 0; i < m.n_obstacles; i++) {
            vp_obstacle_t ob;
            if (vp_lcm_obstacle_from_msg(&m.obstacles[i], "obstacle", &ob, &err) == VP_LCM_OK) {
                fleet_know(s, ob.id, true);
            }
        }
        voroplan_map_t_decode_cleanup(&m);
    } else if (strcmp(kind, "MOVE") == 0) {
        voroplan_move_t m;
        vp_obstacle_t ob;
        int32_t old_id;
        if (vp_lcm_decode_move(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
            s->bad_messages++;
            return;
        }
        if (vp_lcm_move_from_msg(&m, &pos, &heading, &old_id, &ob, &err) == VP_LCM_OK) {
            fleet_know(s, old_id, false);
            fleet_know(s, ob.id, true);
        } else {
            s->bad_messages++;
        }
        voroplan_move_t_decode_cleanup(&m);
    }
}

/* In a fleet the robot replans from where it stands at every pose (the daemon holds the other
 * robots' discs as they were at their last poses): a new request, its path followed. No path (a
 * robot in the way): the robot holds its position and asks again at the next pose; --timeout seconds
 * of holding end the run (no path). */
static int fleet_replan(fs_t *s)
{
    vp_sim_result_t *r = &s->r;
    vp_vec2_t at = s->robot.pos;
    int32_t id;
    double t0 = vp_lcm_mono_us(), next = t0 + 5e5, t_end = t0 + s->timeout_s * 1e6;
    s->req_n++;
    if (s->req_n >= 0x3FFFFFFF) {
        return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: too many replans", s->file);
    }
    id = (int32_t)(((uint32_t)s->nonce + (uint32_t)s->req_n) & 0x7FFFFFFFu);
    s->path_ready = false;
    s->want_request = id;
    s->want_detection = -1;
    s->cur_request = id;
    publish_request_at(s, id, at, 0);
    while (!s->path_ready && !g_stop) {
        double now = vp_lcm_mono_us();
        if (now >= t_end) {
            return fail(s, VP_SIM_ERROR, EXIT_TIMEOUT, "%s: no path for replan request %ld within %.1f s on %s",
                        s->file, (long)id, s->timeout_s, s->ch.path);
        }
        if (now >= next) {
            publish_request_at(s, id, at, 0); /* lost: again */
            next = now + 5e5;
        }
        lcm_handle_timeout(s->lcm, 20);
    }
    if (g_stop) {
        return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: interrupted", s->file);
    }
    s->fleet_replans++;
    {
        double lat = vp_lcm_mono_us() - t0;
        s->fleet_lat_sum += lat;
        s->fleet_lat_max = lat > s->fleet_lat_max ? lat : s->fleet_lat_max;
    }
    if (s->path_status != VOROPLAN_PATH_T_STATUS_OK) {
        if (!s->holding) {
            s->holding = true;
            s->hold_since_us = t0;
            s->fleet_holds++;
            track(s, "W", (double)at.x, (double)at.y);
            if (s->progress) {
                fprintf(stderr, PROG ": t=%6.2f s  no path from [%.2f, %.2f] now (%s): holding\n", r->t,
                        (double)at.x, (double)at.y, s->path_reason);
            }
        } else if (t0 - s->hold_since_us > s->timeout_s * 1e6) {
            return fail(s, VP_SIM_NO_PATH, EXIT_NO_PATH, "%s: no path for %.1f s from [%.3f, %.3f]: %s", s->file,
                        s->timeout_s, (double)at.x, (double)at.y, s->path_reason);
        }
        return 0;
    }
    s->holding = false;
    if (!push_point(r, at) || !push_path(s, at)) { /* the trajectory turns here onto the new path */
        return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s->file);
    }
    vp_sim_robot_follow(&s->robot, r->paths[r->n_paths - 1u].pts, r->paths[r->n_paths - 1u].n, s->robot.heading);
    return 0;
}

static void publish_pose(fs_t *s)
{
    voroplan_pose_t m;
    m.utime = vp_lcm_utime_now();
    m.x = (double)s->robot.pos.x;
    m.y = (double)s->robot.pos.y;
    m.heading = s->robot.heading;
    s->poses_published++;
    if (voroplan_pose_t_publish(s->lcm, s->ch.pose, &m) != 0) {
        fprintf(stderr, PROG ": publishing %s failed\n", s->ch.pose);
    }
}

/* ---- the robot ------------------------------------------------------------------------------- */

/* What the detection of unknown piece i carries, as vp_plan sim gives it to its planner (vp_sim.c
 * detect): in the cover model of power mode the true shape — a wall whole (the piece's wall, the
 * file's id), else the piece —, otherwise the piece's circumscribed circle with its id. */
static void detection_obstacle(const fs_t *s, size_t i, vp_obstacle_t *ob)
{
    const vp_scenario_t *scn = &s->scn;
    const vp_scn_piece_t *pm = scn->unknown_piece != NULL ? &scn->unknown_piece[i] : NULL;
    memset(ob, 0, sizeof *ob);
    ob->id = scn->unknown[i].id;
    ob->shape = VP_SHAPE_CIRCLE;
    ob->circle = vp_obstacle_circle(&scn->unknown[i]);
    if (s->o.diagram == VP_DIAGRAM_POWER && scn->model != VP_SCN_MODEL_CIRCUMSCRIBED) {
        if (pm != NULL && (pm->file_shape == VP_SCN_SHAPE_SEGMENT || pm->file_shape == VP_SCN_SHAPE_CAPSULE)) {
            *ob = pm->seg; /* pm->seg.id: the file's id */
        } else {
            *ob = scn->unknown[i];
        }
    }
}

/* The id the detection of unknown piece i carries (a wall's later pieces: the wall's, the file's id). */
static int32_t detected_id(const fs_t *s, size_t i)
{
    vp_obstacle_t ob;
    detection_obstacle(s, i, &ob);
    return ob.id;
}

/* The true shape of the file obstacle that piece j of obstacles (j < n_obst) or unknown (j - n_obst)
 * belongs to, for the collision check: a wall whole; false for a wall's later pieces (the wall is checked
 * with its first), else the piece itself (the pieces of a non-convex polygon tile it). */
static bool true_shape(const vp_scenario_t *scn, size_t j, vp_obstacle_t *ob)
{
    bool known = j < scn->n_obst;
    size_t k = known ? j : j - scn->n_obst;
    const vp_scn_piece_t *pm = known ? (scn->obst_piece != NULL ? &scn->obst_piece[k] : NULL)
                                     : (scn->unknown_piece != NULL ? &scn->unknown_piece[k] : NULL);
    if (pm != NULL && (pm->file_shape == VP_SCN_SHAPE_SEGMENT || pm->file_shape == VP_SCN_SHAPE_CAPSULE)) {
        if (pm->piece != 0) {
            return false;
        }
        *ob = pm->seg;
        return true;
    }
    *ob = known ? scn->obst[k] : scn->unknown[k];
    return true;
}

/* Unknown obstacle i is seen: stop, publish the detection, wait for the new path, follow it. */
static int detect(fs_t *s, size_t i)
{
    vp_sim_result_t *r = &s->r;
    const vp_scenario_t *scn = &s->scn;
    vp_vec2_t at = s->robot.pos;
    voroplan_detection_t m;
    vp_lcm_obstacle_buf_t ob;
    vp_obstacle_t circ;
    vp_sim_event_t *ev;
    double t0, lat;
    int rc;

    r->detected[i] = true;
    if (!push_point(r, at)) {
        return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s->file);
    }
    if (r->n_events == r->cap_events) {
        size_t cap = r->cap_events == 0 ? 4 : 2 * r->cap_events;
        vp_sim_event_t *t = realloc(r->events, cap * sizeof *t);
        if (t == NULL) {
            return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s->file);
        }
        r->events = t;
        r->cap_events = cap;
    }
    ev = &r->events[r->n_events++];
    memset(ev, 0, sizeof *ev);
    ev->t = r->t;
    ev->id = scn->unknown[i].id;
    ev->unknown_index = i;
    ev->at = at;
    ev->heading = s->robot.heading;
    ev->circle = vp_obstacle_circle(&scn->unknown[i]);
    ev->clearance = distance(at, ev->circle.c) - (double)ev->circle.r - (double)scn->robot_radius;

    detection_obstacle(s, i, &circ);
    vp_lcm_obstacle_to_msg(&circ, &ob);
    memset(&m, 0, sizeof m);
    m.utime = vp_lcm_utime_now();
    m.seq = ++s->det_seq;
    m.pose.utime = m.utime;
    m.pose.x = (double)at.x;
    m.pose.y = (double)at.y;
    m.pose.heading = s->robot.heading;
    m.obstacle = ob.msg;
    s->path_ready = false;
    s->want_request = s->cur_request;
    s->want_detection = m.seq;
    t0 = vp_lcm_mono_us();
    if (!drop_now(s) && voroplan_detection_t_publish(s->lcm, s->ch.detection, &m) != 0) {
        return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: publishing %s failed", s->file, s->ch.detection);
    }
    if (s->progress) {
        fprintf(stderr, PROG ": t=%6.2f s  detected obstacle %ld at [%.2f, %.2f], heading %.1f deg: stop, detection %ld\n",
                r->t, (long)ev->id, (double)at.x, (double)at.y, ev->heading * 180.0 / 3.14159265358979323846,
                (long)m.seq);
    }
    rc = wait_path(s, s->cur_request, m.seq, false, &m);
    lat = vp_lcm_mono_us() - t0;
    r->replans++;
    if (rc != 0) {
        ev->replan = VP_ERR_INTERNAL;
        return fail(s, VP_SIM_ERROR, rc, "%s: no path message for detection %ld within %.1f s on %s", s->file,
                    (long)m.seq, s->timeout_s, s->ch.path);
    }
    s->lat_sum += lat;
    if (lat > s->lat_max) {
        s->lat_max = lat;
    }
    ev->update_us = s->path_plan_us; /* the daemon's own time: update + replan */
    ev->replan_us = lat;             /* detection published -> path received, wall clock */
    if (s->path_status != VOROPLAN_PATH_T_STATUS_OK) {
        ev->replan = VP_ERR_NO_PATH;
        return fail(s, VP_SIM_NO_PATH, EXIT_NO_PATH, "%s: no path after detecting obstacle %ld (t = %.3f s): %s",
                    s->file, (long)ev->id, r->t, s->path_reason);
    }
    ev->replan = VP_OK;
    ev->path = r->n_paths;
    if (!push_path(s, at)) {
        return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s->file);
    }
    vp_sim_robot_follow(&s->robot, r->paths[r->n_paths - 1u].pts, r->paths[r->n_paths - 1u].n, s->robot.heading);
    if (s->progress) {
        fprintf(stderr, PROG ": t=%6.2f s  new path: %zu points, %.2f m to go (detection -> path %.0f us)\n", r->t,
                r->paths[r->n_paths - 1u].n, r->paths[r->n_paths - 1u].length, lat);
    }
    return 0;
}

/* The steps of vp_sim (vp_sim.c step()): sense until nothing new is seen, then move speed * dt. */
static int drive(fs_t *s)
{
    vp_sim_result_t *r = &s->r;
    const vp_scenario_t *scn = &s->scn;
    double next_progress = 10.0;
    for (;;) {
        double d = (double)scn->speed * s->o.dt;
        bool seen = true;
        int rc;
        if (g_stop) {
            return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: interrupted", s->file);
        }
        while (seen && !vp_sim_robot_at_end(&s->robot)) {
            seen = false;
            for (size_t i = 0; i < scn->n_unknown; i++) {
                bool ccd, exact;
                if (r->detected[i]) {
                    continue;
                }
                ccd = vp_ccd_sector_sees(&scn->unknown[i], s->robot.pos, s->robot.heading,
                                         (double)scn->sensor_range, (double)scn->sensor_fov_deg);
                exact = vp_sim_sector_sees(&scn->unknown[i], s->robot.pos, s->robot.heading,
                                           (double)scn->sensor_range, (double)scn->sensor_fov_deg);
                if (ccd != exact) {
                    s->ccd_disagree++;
                }
                if (ccd && s->fleet_id > 0 && fleet_knows(s, detected_id(s, i))) {
                    /* another robot reported it: the daemon holds it, no detection; replan now */
                    r->detected[i] = true;
                    s->shared_skipped++;
                    track(s, "S", (double)scn->unknown[i].id, 0.0);
                    if (s->progress) {
                        fprintf(stderr, PROG ": t=%6.2f s  obstacle %ld seen: reported by another robot already\n",
                                r->t, (long)scn->unknown[i].id);
                    }
                    if ((rc = fleet_replan(s)) != 0) {
                        return rc;
                    }
                    seen = !s->holding;
                    break;
                }
                if (ccd) {
                    track(s, "D", (double)scn->unknown[i].id, 0.0);
                    if ((rc = detect(s, i)) != 0) {
                        return rc;
                    }
                    seen = true;
                    break;
                }
            }
        }
        if (vp_sim_robot_at_end(&s->robot)) {
            vp_vec2_t q = s->robot.pos;
            if (distance(q, scn->goal) > VP_SIM_GOAL_TOL) {
                return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: the path ends at [%.9g, %.9g], not at the goal", s->file,
                            (double)q.x, (double)q.y);
            }
            if (r->n_traj > 1 && r->traj[r->n_traj - 1u].x == q.x && r->traj[r->n_traj - 1u].y == q.y) {
                r->n_traj--;
            }
            if (!push_point(r, scn->goal)) {
                return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s->file);
            }
            r->end = scn->goal;
            publish_pose(s);
            return 0;
        }
        if (r->steps >= VP_SIM_MAX_STEPS) {
            return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: more than %ld steps", s->file, VP_SIM_MAX_STEPS);
        }
        while (d > 0.0 && !s->holding && !vp_sim_robot_at_end(&s->robot)) {
            bool corner;
            d -= vp_sim_robot_move(&s->robot, d, &corner);
            if (corner && !push_point(r, s->robot.pos)) {
                return fail(s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s->file);
            }
        }
        r->steps++;
        r->t = (double)r->steps * s->o.dt;
        track(s, "P", (double)s->robot.pos.x, (double)s->robot.pos.y);
        if (r->steps % s->pose_every == 0) {
            publish_pose(s);
            if (s->fleet_id > 0 && (rc = fleet_replan(s)) != 0) {
                return rc;
            }
        }
        lcm_handle_timeout(s->lcm, 0); /* take the daemon's status while driving */
        if (s->speedup > 0.0) {
            double ahead_us = r->t / s->speedup * 1e6 - (vp_lcm_mono_us() - s->t_wall0);
            if (ahead_us > 0.0) {
                struct timespec ts;
                ts.tv_sec = (time_t)(ahead_us / 1e6);
                ts.tv_nsec = (long)((ahead_us - (double)ts.tv_sec * 1e6) * 1e3);
                nanosleep(&ts, NULL);
            }
        }
        if (s->progress && r->t >= next_progress) {
            fprintf(stderr, PROG ": t=%6.2f s  at [%.2f, %.2f], %.2f m to the goal\n", r->t, (double)s->robot.pos.x,
                    (double)s->robot.pos.y, distance(s->robot.pos, scn->goal));
            next_progress += 10.0;
        }
    }
}

/* libccd: the robot disc swept along each trajectory segment against every true shape. */
static size_t check_collisions(const fs_t *s)
{
    const vp_scenario_t *scn = &s->scn;
    const vp_sim_result_t *r = &s->r;
    double rad = (double)scn->robot_radius - CLEAR_TOL;
    size_t hits = 0;
    for (size_t k = 0; k + 1u < r->n_traj || (k == 0 && r->n_traj == 1); k++) {
        vp_vec2_t a = r->traj[k], b = r->n_traj > 1 ? r->traj[k + 1u] : a;
        for (size_t j = 0; j < scn->n_obst + scn->n_unknown; j++) {
            vp_obstacle_t ob; /* the true shape: a wall whole (libccd: its rectangle or capsule) */
            if (true_shape(scn, j, &ob) && vp_ccd_capsule_hits(&ob, a, b, rad)) {
                fprintf(stderr, PROG ": COLLISION: trajectory segment %zu [%.6f, %.6f]-[%.6f, %.6f] touches %s obstacle %ld\n",
                        k, (double)a.x, (double)a.y, (double)b.x, (double)b.y, j < scn->n_obst ? "known" : "unknown",
                        (long)ob.id);
                hits++;
            }
        }
        if (r->n_traj == 1) {
            break;
        }
    }
    return hits;
}

/* ---- main ------------------------------------------------------------------------------------ */

int main(int argc, char **argv)
{
    static fs_t s;
    const char *url = NULL, *prefix = VP_LCM_DEFAULT_PREFIX, *json = NULL, *svg = NULL;
    const char *chan_args[16];
    int n_chan = 0, rc = 0;
    vp_scn_error_t serr;
    struct sigaction sa;
    lcm_subscription_t *sub_path, *sub_status;
    size_t hits;
    FILE *out;
    long recv_buf = VP_LCM_RECV_BUF_DEFAULT;
    char url_buf[1024], fleet_prefix[64];
    const char *track_file = NULL;
    bool prefix_given = false, fleet_sub_failed = false;

    memset(&s, 0, sizeof s);
    s.fleet_base = "VOROPLAN_R";
    vp_sim_opts_default(&s.o);
    s.timeout_s = 10.0;
    s.pose_every = 10;
    s.drop_seed = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        bool takes = strcmp(a, "--lcm-url") == 0 || strcmp(a, "--prefix") == 0 || strcmp(a, "--channel") == 0 ||
                     strcmp(a, "--diagram") == 0 || strcmp(a, "--dt") == 0 || strcmp(a, "--timeout") == 0 ||
                     strcmp(a, "--speedup") == 0 || strcmp(a, "--pose-every") == 0 || strcmp(a, "--json") == 0 ||
                     strcmp(a, "--svg") == 0 || strcmp(a, "--drop") == 0 || strcmp(a, "--drop-seed") == 0 ||
                     strcmp(a, "--recv-buf") == 0 || strcmp(a, "--fleet") == 0 || strcmp(a, "--fleet-base") == 0 ||
                     strcmp(a, "--track") == 0 || strcmp(a, "--linger") == 0;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "--progress") == 0) {
            s.progress = true;
            continue;
        }
        if (strcmp(a, "--resume") == 0) {
            s.resume = true;
            continue;
        }
        if (!takes) {
            if (a[0] == '-' || s.file != NULL) {
                fprintf(stderr, PROG ": unexpected argument '%s' (see --help)\n", a);
                return EXIT_USAGE;
            }
            s.file = a;
            continue;
        }
        if (i + 1 >= argc) {
            fprintf(stderr, PROG ": %s needs a value (see --help)\n", a);
            return EXIT_USAGE;
        }
        {
            const char *v = argv[++i];
            char *end;
            double x = strtod(v, &end);
            bool num_ok = *end != '\0' ? false : isfinite(x);
            if (strcmp(a, "--lcm-url") == 0) {
                url = v;
            } else if (strcmp(a, "--fleet") == 0) {
                if (!num_ok || x < 1.0 || x > 99.0 || x != floor(x)) {
                    fprintf(stderr, PROG ": --fleet: a robot id 1..99 (got '%s')\n", v);
                    return EXIT_USAGE;
                }
                s.fleet_id = (int)x;
            } else if (strcmp(a, "--fleet-base") == 0) {
                size_t len = strlen(v);
                bool ok = len > 0 && len < 48;
                for (size_t j = 0; ok && j < len; j++) {
                    ok = (v[j] >= 'A' && v[j] <= 'Z') || (v[j] >= 'a' && v[j] <= 'z') || (v[j] >= '0' && v[j] <= '9') ||
                         v[j] == '_';
                }
                if (!ok) {
                    fprintf(stderr, PROG ": --fleet-base: 1..47 of A-Z a-z 0-9 _ (got '%s')\n", v);
                    return EXIT_USAGE;
                }
                s.fleet_base = v;
            } else if (strcmp(a, "--track") == 0) {
                track_file = v;
            } else if (strcmp(a, "--linger") == 0) {
                if (!num_ok || x < 0.0 || x > 3600.0) {
                    fprintf(stderr, PROG ": --linger: seconds in 0..3600 (got '%s')\n", v);
                    return EXIT_USAGE;
                }
                s.linger_s = x;
            } else if (strcmp(a, "--prefix") == 0) {
                prefix = v;
                prefix_given = true;
            } else if (strcmp(a, "--channel") == 0) {
                if (n_chan == 16) {
                    fprintf(stderr, PROG ": too many --channel options\n");
                    return EXIT_USAGE;
                }
                chan_args[n_chan++] = v;
            } else if (strcmp(a, "--json") == 0) {
                json = v;
            } else if (strcmp(a, "--svg") == 0) {
                svg = v;
            } else if (strcmp(a, "--diagram") == 0) {
                if (strcmp(v, "power") == 0) {
                    s.o.diagram = VP_DIAGRAM_POWER;
                } else if (strcmp(v, "voronoi") == 0) {
                    s.o.diagram = VP_DIAGRAM_VORONOI;
                } else {
                    fprintf(stderr, PROG ": --diagram: power or voronoi (got '%s')\n", v);
                    return EXIT_USAGE;
                }
            } else if (strcmp(a, "--drop") == 0) {
                if (!num_ok || x < 0.0 || x >= 1.0) {
                    fprintf(stderr, PROG ": --drop: must be a number in [0, 1) (got '%s')\n", v);
                    return EXIT_USAGE;
                }
                s.drop = x;
            } else if (strcmp(a, "--drop-seed") == 0 || strcmp(a, "--recv-buf") == 0) {
                if (!num_ok || x < 0.0 || x != floor(x) || x > 1e9) {
                    fprintf(stderr, PROG ": %s: must be a whole number >= 0 (got '%s')\n", a, v);
                    return EXIT_USAGE;
                }
                if (a[2] == 'd') {
                    s.drop_seed = (uint32_t)x;
                } else {
                    recv_buf = (long)x;
                }
            } else if (strcmp(a, "--speedup") == 0) {
                if (!num_ok || x < 0.0) {
                    fprintf(stderr, PROG ": --speedup: must be a number >= 0 (got '%s')\n", v);
                    return EXIT_USAGE;
                }
                s.speedup = x;
            } else if (!num_ok || !(x > 0.0)) {
                fprintf(stderr, PROG ": %s: must be a number > 0 (got '%s')\n", a, v);
                return EXIT_USAGE;
            } else if (strcmp(a, "--dt") == 0) {
                s.o.dt = x;
            } else if (strcmp(a, "--timeout") == 0) {
                s.timeout_s = x;
            } else {
                if (x != floor(x) || x > 1e6) {
                    fprintf(stderr, PROG ": --pose-every: must be a whole number of steps (got '%s')\n", v);
                    return EXIT_USAGE;
                }
                s.pose_every = (int)x;
            }
        }
    }
    if (s.file == NULL) {
        usage(stderr);
        return EXIT_USAGE;
    }
    s.drop_seed = (s.drop_seed + 1u) * 2654435761u ^ 0x9E3779B9u; /* spread small seeds; never 0 */
    if (s.drop_seed == 0) {
        s.drop_seed = 1;
    }
    if (s.fleet_id > 0 && !prefix_given) {
        snprintf(fleet_prefix, sizeof fleet_prefix, "%s%d_", s.fleet_base, s.fleet_id);
        prefix = fleet_prefix;
    }
    if (!vp_lcm_channels_default(&s.ch, prefix)) {
        fprintf(stderr, PROG ": --prefix: too long\n");
        return EXIT_USAGE;
    }
    for (int i = 0; i < n_chan; i++) {
        if (!vp_lcm_channels_set(&s.ch, chan_args[i], stderr)) {
            return EXIT_USAGE;
        }
    }
    if (vp_scenario_load(s.file, &s.scn, &serr, stderr) != VP_SCN_OK) {
        fprintf(stderr, "%s\n", serr.msg);
        return EXIT_USAGE;
    }

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    {
        /* the run nonce: request ids and the map seq unique per run (positive, below 2^30) */
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        s.nonce = (int32_t)((((uint32_t)ts.tv_nsec ^ ((uint32_t)ts.tv_sec << 20)) * 2654435761u ^ (uint32_t)getpid()) &
                            0x3FFFFFFFu);
        if (s.nonce == 0) {
            s.nonce = 1;
        }
        s.map_seq = s.nonce;
        s.cur_request = s.nonce;
    }
    if (!vp_lcm_url_with_recv_buf(url, recv_buf, url_buf, sizeof url_buf)) {
        fprintf(stderr, PROG ": --lcm-url: too long\n");
        vp_scenario_free(&s.scn);
        return EXIT_USAGE;
    }
    s.lcm = lcm_create(url_buf);
    if (s.lcm == NULL) {
        fprintf(stderr, PROG ": cannot start LCM on %s (is there a multicast route? see README.md)\n", url_buf);
        vp_scenario_free(&s.scn);
        return EXIT_ERROR;
    }
    sub_path = lcm_subscribe(s.lcm, s.ch.path, on_path, &s);
    sub_status = lcm_subscribe(s.lcm, s.ch.status, on_status, &s);
    s.r.status = VP_SIM_ERROR;
    s.r.n_unknown = s.scn.n_unknown;
    s.r.detected = calloc(s.scn.n_unknown > 0 ? s.scn.n_unknown : 1u, sizeof *s.r.detected);
    if (s.fleet_id > 0) {
        static const char *kinds[4] = {"DETECTION", "FORGET", "MOVE", "SHARED"};
        for (int k = 0; k < 4; k++) {
            char re[128];
            snprintf(re, sizeof re, "%s[0-9]+_%s", s.fleet_base, kinds[k]);
            if (lcm_subscribe(s.lcm, re, on_fleet_change, &s) == NULL) {
                fleet_sub_failed = true;
            }
        }
    }
    if (fleet_sub_failed || sub_path == NULL || sub_status == NULL || s.r.detected == NULL) {
        fprintf(stderr, PROG ": LCM subscription or memory failed\n");
        rc = EXIT_ERROR;
        goto done;
    }

    if (track_file != NULL && (s.track = fopen(track_file, "w")) == NULL) {
        fprintf(stderr, PROG ": --track %s: cannot write\n", track_file);
        rc = EXIT_USAGE;
        goto done;
    }
    if (s.track != NULL) {
        setvbuf(s.track, NULL, _IOLBF, 0); /* line by line: a watcher sees the goal when it is reached */
    }

    /* Steps 1-2 through the daemon: the known map, the first path. */
    s.t_wall0 = vp_lcm_mono_us();
    if (!wait_daemon(&s)) {
        rc = fail(&s, VP_SIM_ERROR, EXIT_TIMEOUT,
                  "%s: no status from vp_daemon on %s within %.1f s (is it running on the same LCM URL? is there "
                  "a multicast route?)", s.file, s.ch.status, s.timeout_s);
        goto done;
    }
    if (s.resume) {
        if (s.status.state != VOROPLAN_STATUS_T_STATE_BUILT) {
            rc = fail(&s, VP_SIM_ERROR, EXIT_ERROR, "%s: --resume: the daemon holds no map", s.file);
            goto done;
        }
        s.map_seq = s.status.map_seq; /* go on on the map the daemon holds (this robot's, learned so far) */
    } else {
        publish_map(&s);
    }
    publish_request(&s);
    if ((rc = wait_path(&s, s.nonce, -1, true, NULL)) != 0) {
        rc = fail(&s, VP_SIM_ERROR, rc, "%s: no path for the plan request within %.1f s on %s", s.file, s.timeout_s,
                  s.ch.path);
        goto done;
    }
    s.r.plan_us = s.path_plan_us;
    if (s.resume && s.path_status == VOROPLAN_PATH_T_STATUS_OK && s.path_n > 0) {
        s.scn.start = s.path_pts[0]; /* where the daemon last knew the robot to be: it goes on from there */
    }
    if (!push_point(&s.r, s.scn.start)) {
        rc = fail(&s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s.file);
        goto done;
    }
    if (s.path_status != VOROPLAN_PATH_T_STATUS_OK) {
        rc = s.path_status == VOROPLAN_PATH_T_STATUS_NO_PATH
                 ? fail(&s, VP_SIM_NO_PATH, EXIT_NO_PATH, "%s: no path from start to goal: %s", s.file, s.path_reason)
                 : fail(&s, VP_SIM_INVALID, EXIT_USAGE, "%s: the daemon refused the request: %s", s.file, s.path_reason);
        goto done;
    }
    if (!push_path(&s, s.scn.start)) {
        rc = fail(&s, VP_SIM_ERROR, EXIT_ERROR, "%s: out of memory", s.file);
        goto done;
    }
    if (s.progress) {
        fprintf(stderr, PROG ": t=%6.2f s  first path: %zu points, %.2f m (request %ld, map %ld%s)\n", 0.0,
                s.r.paths[0].n, s.r.paths[0].length, (long)s.nonce, (long)s.map_seq,
                s.resume ? ", resumed from the daemon's last pose" : "");
    }
    vp_sim_robot_follow(&s.robot, s.r.paths[0].pts, s.r.paths[0].n, 0.0);
    track(&s, "P", (double)s.robot.pos.x, (double)s.robot.pos.y);
    publish_pose(&s);
    rc = drive(&s);
    if (rc == 0) {
        s.r.status = VP_SIM_REACHED;
        track(&s, "G", (double)s.robot.pos.x, (double)s.robot.pos.y);
        if (s.linger_s > 0.0) {
            /* parked at the goal, still a robot: its pose goes on (10 Hz) so that the others keep its disc */
            double now = vp_lcm_mono_us(), t_end = now + s.linger_s * 1e6, next = now;
            while (!g_stop && (now = vp_lcm_mono_us()) < t_end) {
                if (now >= next) {
                    publish_pose(&s);
                    track(&s, "P", (double)s.robot.pos.x, (double)s.robot.pos.y);
                    next += 1e5;
                }
                lcm_handle_timeout(s.lcm, (int)((next - now) / 1000.0) + 1); /* drains what comes meanwhile */
            }
        }
    }

done:
    if (s.r.n_traj > 0 && s.r.status != VP_SIM_REACHED) {
        s.r.end = s.robot.pts != NULL ? s.robot.pos : s.scn.start;
        push_point(&s.r, s.r.end);
    }
    s.r.length = 0.0;
    for (size_t i = 1; i < s.r.n_traj; i++) {
        s.r.length += distance(s.r.traj[i], s.r.traj[i - 1u]);
    }
    hits = check_collisions(&s);
    if (hits > 0 && (rc == 0 || rc == EXIT_NO_PATH)) {
        s.r.status = VP_SIM_COLLISION;
        snprintf(s.r.msg, sizeof s.r.msg, "%s: the trajectory touches true obstacles on %zu segment(s)", s.file, hits);
        rc = EXIT_COLLISION;
    }
    if (s.ccd_disagree > 0) {
        fprintf(stderr, PROG ": note: libccd and the exact sector test (vp_sim) disagreed %zu time(s)\n",
                s.ccd_disagree);
    }
    out = json != NULL ? fopen(json, "w") : stdout;
    if (out == NULL) {
        fprintf(stderr, PROG ": %s: cannot write\n", json);
        rc = rc == 0 ? EXIT_ERROR : rc;
    } else {
        vp_sim_write_json(out, &s.scn, &s.o, &s.r);
        if (out != stdout && fclose(out) != 0) {
            fprintf(stderr, PROG ": %s: write error\n", json);
            rc = rc == 0 ? EXIT_ERROR : rc;
        }
    }
    if (svg != NULL && s.r.n_traj > 0) {
        /* the map the daemon holds at the end: the known map and what the detections carried (drawing only) */
        vp_planner_t *p = calloc(1, sizeof *p);
        FILE *f = fopen(svg, "w");
        vp_scn_error_t e2;
        bool ok = p != NULL && f != NULL && vp_scenario_setup_planner(s.file, &s.scn, s.o.diagram, p, &e2) == VP_SCN_OK;
        for (size_t i = 0; ok && i < s.r.n_events; i++) {
            vp_obstacle_t c; /* what the detection carried (a wall again for its later pieces: added once) */
            detection_obstacle(&s, s.r.events[i].unknown_index, &c);
            ok = vp_planner_find_obstacle(p, c.id) != VP_NONE || vp_planner_add_obstacle(p, &c) == VP_OK;
        }
        ok = ok && vp_planner_build(p) == VP_OK && vp_sim_write_svg(f, &s.scn, p, &s.o, &s.r) == 0;
        if (f != NULL && fclose(f) != 0) {
            ok = false;
        }
        if (!ok) {
            fprintf(stderr, PROG ": %s: the SVG could not be drawn\n", svg);
        }
        free(p);
    }
    fprintf(stderr, PROG ": %s: %s, %zu replans, trajectory %.3f m, %.2f s simulated, %.2f s wall",
            s.file, vp_sim_status_name(s.r.status), s.r.replans, s.r.length, s.r.t, (vp_lcm_mono_us() - s.t_wall0) / 1e6);
    if (s.r.replans > 0 && s.lat_max > 0.0) {
        fprintf(stderr, ", detection -> path mean %.0f us, max %.0f us", s.lat_sum / (double)s.r.replans, s.lat_max);
    }
    fprintf(stderr, ", %zu collision(s)", hits);
    if (s.fleet_id > 0) {
        fprintf(stderr, ", fleet robot %d: %lld replans (request -> path mean %.0f us, max %.0f us), %lld holds, %lld "
                "obstacle(s) seen that another robot had reported, %lld poses published",
                s.fleet_id, (long long)s.fleet_replans,
                s.fleet_replans > 0 ? s.fleet_lat_sum / (double)s.fleet_replans : 0.0, s.fleet_lat_max,
                (long long)s.fleet_holds, (long long)s.shared_skipped, (long long)s.poses_published);
    }
    if (s.drop > 0.0) {
        fprintf(stderr, ", %lld message(s) dropped (--drop %.2f)", (long long)s.dropped, s.drop);
    }
    fputc('\n', stderr);
    if (s.r.status != VP_SIM_REACHED && s.r.msg[0] != '\0') {
        fprintf(stderr, PROG ": %s\n", s.r.msg);
    }
    if (sub_path != NULL) {
        lcm_unsubscribe(s.lcm, sub_path);
    }
    if (sub_status != NULL) {
        lcm_unsubscribe(s.lcm, sub_status);
    }
    lcm_destroy(s.lcm);
    if (s.track != NULL && fclose(s.track) != 0) {
        fprintf(stderr, PROG ": %s: write error\n", track_file);
        rc = rc == 0 ? EXIT_ERROR : rc;
    }
    free(s.fleet_known);
    free(s.path_pts);
    vp_sim_result_free(&s.r);
    vp_scenario_free(&s.scn);
    return rc;
}
