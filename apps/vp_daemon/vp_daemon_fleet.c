/*
 * vp_daemon_fleet.c — vp_daemon --fleet K: robot K of a fleet (docs/lcm-protocol.md "The fleet").
 *
 * Robot k's channels are <base><k>_<KIND> (base VOROPLAN_R by default). Every daemon also takes the
 * DETECTION, FORGET and MOVE of every other robot into its own map (obstacle ids are global across
 * the fleet: the same id with the same shape is the same obstacle, already known; the same id with
 * another shape is a clash, rejected and counted), and the POSE of every other robot as a moving
 * disc (obstacle FLEET_DISC_ID_BASE + k, radius: the map's robot radius + --fleet-margin), moved
 * with the library's local remove + add at each pose and dropped --fleet-timeout after the last
 * one. The messages are validated exactly as the robot's own (vp_lcm_convert.h); a rejected one is
 * counted and changes nothing. Changes learned from others are not journaled.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vp_daemon.h"

/* The robot id in "<base><k>_<KIND>", or 0 if the channel is not of that form. */
static int robot_of(const daemon_t *d, const char *channel, const char *kind)
{
    size_t nb = strlen(d->fleet.base);
    const char *p = channel + nb;
    int k = 0, digits = 0;
    if (strncmp(channel, d->fleet.base, nb) != 0) {
        return 0;
    }
    while (*p >= '0' && *p <= '9' && digits < 3) {
        k = k * 10 + (*p - '0');
        p++;
        digits++;
    }
    if (digits == 0 || (digits > 1 && channel[nb] == '0') || *p != '_' || strcmp(p + 1, kind) != 0 || k < 1 ||
        k > FLEET_MAX_ROBOTS) {
        return 0;
    }
    return k;
}

bool fleet_id_reserved(const daemon_t *d, int32_t id)
{
    return d->fleet.id > 0 && id >= FLEET_DISC_ID_BASE;
}

static size_t shared_find(const daemon_t *d, int32_t id)
{
    for (size_t i = 0; i < d->fleet.n_shared; i++) {
        if (d->fleet.shared[i].id == id) {
            return i;
        }
    }
    return SIZE_MAX;
}

static void shared_drop(daemon_t *d, int32_t id)
{
    size_t i = shared_find(d, id);
    if (i != SIZE_MAX) {
        d->fleet.shared[i] = d->fleet.shared[--d->fleet.n_shared];
    }
}

static vp_real disc_radius(const daemon_t *d)
{
    return (vp_real)((double)g_planner.cfg.robot_radius + d->fleet.margin);
}

static vp_err_t disc_put(daemon_t *d, int k, vp_real r)
{
    vp_obstacle_t ob;
    int32_t id = FLEET_DISC_ID_BASE + k;
    vp_err_t e = VP_OK;
    memset(&ob, 0, sizeof ob);
    ob.id = id;
    ob.shape = VP_SHAPE_CIRCLE;
    ob.circle.c = d->fleet.robots[k].pos;
    ob.circle.r = r;
    if (vp_planner_find_obstacle(&g_planner, id) != VP_NONE) {
        e = remove_built(id);
    }
    if (e == VP_OK) {
        e = add_built(&ob);
    }
    if (e == VP_OK) {
        d->fleet.robots[k].r = r;
    }
    return e;
}

/* ---- shared obstacles -------------------------------------------------------------------------- */

/* ob reported by robot k: add it (true: the map changed), or count it known, or reject a clash */
static bool shared_add(daemon_t *d, const char *channel, const char *what, const vp_obstacle_t *ob)
{
    vp_lcm_error_t err;
    size_t i = shared_find(d, ob->id);
    vp_idx_t k = d->have_map ? vp_planner_find_obstacle(&g_planner, ob->id) : VP_NONE;
    const vp_obstacle_t *held = k != VP_NONE ? &g_planner.obst[k] : i != SIZE_MAX ? &d->fleet.shared[i] : NULL;
    vp_err_t e;
    if (held != NULL) {
        if (same_obstacle(held, ob)) {
            d->fleet.n_known++;
            d->handled++;
            return false;
        }
        d->fleet.n_clashes++;
        vp_lcm_fail(&err, VP_LCM_REJ_DUPLICATE, "%s: obstacle %ld: another shape than the one held (a clash of fleet "
                    "ids); map unchanged", what, (long)ob->id);
        reject(d, channel, &err);
        return false;
    }
    if (d->fleet.n_shared == FLEET_MAX_SHARED) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "%s: obstacle %ld: %d shared obstacles held already", what, (long)ob->id,
                    FLEET_MAX_SHARED);
        reject(d, channel, &err);
        return false;
    }
    if (d->have_map && (e = add_built(ob)) != VP_OK) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "%s: obstacle %ld: %s; map unchanged", what, (long)ob->id, vp_strerror(e));
        reject(d, channel, &err);
        return false;
    }
    d->fleet.shared[d->fleet.n_shared++] = *ob;
    d->fleet.n_applied++;
    d->handled++;
    return d->have_map;
}

/* id forgotten by robot k: true if the map changed */
static bool shared_forget(daemon_t *d, const char *channel, const char *what, int32_t id)
{
    vp_lcm_error_t err;
    bool in_map = d->have_map && vp_planner_find_obstacle(&g_planner, id) != VP_NONE;
    vp_err_t e;
    if (!in_map && shared_find(d, id) == SIZE_MAX) {
        d->fleet.n_known++; /* gone already */
        d->handled++;
        return false;
    }
    if (in_map && (e = remove_built(id)) != VP_OK) {
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "%s: obstacle %ld: %s; map unchanged", what, (long)id, vp_strerror(e));
        reject(d, channel, &err);
        return false;
    }
    shared_drop(d, id);
    d->fleet.n_applied++;
    d->handled++;
    return in_map;
}

static void after_change(daemon_t *d, double t0)
{
    plan_and_publish(d, d->last_answer, t0); /* the robot's own request, from where it stands */
    publish_roadmap(d);
}

static void on_fleet_detection(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    int k = robot_of(d, channel, "DETECTION");
    voroplan_detection_t m;
    vp_lcm_error_t err;
    vp_obstacle_t ob;
    vp_vec2_t pos;
    double heading;
    char what[64];
    if (k == 0 || k == d->fleet.id) {
        return; /* our own (its own subscription), or not a robot channel */
    }
    if (vp_lcm_decode_detection(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    if (vp_lcm_detection_from_msg(&m, &pos, &heading, &ob, &err) != VP_LCM_OK) {
        voroplan_detection_t_decode_cleanup(&m);
        reject(d, channel, &err);
        return;
    }
    voroplan_detection_t_decode_cleanup(&m);
    snprintf(what, sizeof what, "robot %d detection %ld", k, (long)m.seq);
    if (fleet_id_reserved(d, ob.id)) {
        vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "%s: obstacle %ld: ids from %ld on are the fleet's robot discs", what,
                    (long)ob.id, (long)FLEET_DISC_ID_BASE);
        reject(d, channel, &err);
        return;
    }
    if (shared_add(d, channel, what, &ob)) {
        if (!d->quiet) {
            fprintf(stderr, DAEMON_NAME ": %s: obstacle %ld added (%u obstacles)\n", what, (long)ob.id,
                    (unsigned)g_planner.n_obst);
        }
        after_change(d, t0);
    }
}

static void on_fleet_forget(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    int k = robot_of(d, channel, "FORGET");
    voroplan_forget_t m;
    vp_lcm_error_t err;
    vp_vec2_t pos;
    double heading;
    int32_t id;
    char what[64];
    if (k == 0 || k == d->fleet.id) {
        return;
    }
    if (vp_lcm_decode_forget(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    voroplan_forget_t_decode_cleanup(&m);
    if (vp_lcm_forget_from_msg(&m, &pos, &heading, &id, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    snprintf(what, sizeof what, "robot %d forget %ld", k, (long)m.seq);
    if (fleet_id_reserved(d, id)) {
        vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "%s: obstacle %ld: ids from %ld on are the fleet's robot discs", what,
                    (long)id, (long)FLEET_DISC_ID_BASE);
        reject(d, channel, &err);
        return;
    }
    if (shared_forget(d, channel, what, id)) {
        after_change(d, t0);
    }
}

static void on_fleet_move(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    int k = robot_of(d, channel, "MOVE");
    voroplan_move_t m;
    vp_lcm_error_t err;
    vp_obstacle_t ob;
    vp_vec2_t pos;
    double heading;
    int32_t old_id;
    char what[64];
    bool changed;
    if (k == 0 || k == d->fleet.id) {
        return;
    }
    if (vp_lcm_decode_move(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    if (vp_lcm_move_from_msg(&m, &pos, &heading, &old_id, &ob, &err) != VP_LCM_OK) {
        voroplan_move_t_decode_cleanup(&m);
        reject(d, channel, &err);
        return;
    }
    voroplan_move_t_decode_cleanup(&m);
    snprintf(what, sizeof what, "robot %d move %ld", k, (long)m.seq);
    if (fleet_id_reserved(d, ob.id) || fleet_id_reserved(d, old_id)) {
        vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "%s: obstacle %ld -> %ld: ids from %ld on are the fleet's robot discs",
                    what, (long)old_id, (long)ob.id, (long)FLEET_DISC_ID_BASE);
        reject(d, channel, &err);
        return;
    }
    {
        /* the move already held (the new obstacle in the map exactly so, the old one gone): known */
        size_t i = shared_find(d, ob.id);
        vp_idx_t kn = d->have_map ? vp_planner_find_obstacle(&g_planner, ob.id) : VP_NONE;
        const vp_obstacle_t *held = kn != VP_NONE ? &g_planner.obst[kn] : i != SIZE_MAX ? &d->fleet.shared[i] : NULL;
        bool old_gone = old_id == ob.id || ((!d->have_map || vp_planner_find_obstacle(&g_planner, old_id) == VP_NONE) &&
                                            shared_find(d, old_id) == SIZE_MAX);
        if (held != NULL && same_obstacle(held, &ob) && old_gone) {
            d->fleet.n_known++;
            d->handled++;
            return;
        }
    }
    /* as one change: the old one out, the new one in; if the new one is refused the old one goes back */
    {
        vp_idx_t ko = d->have_map ? vp_planner_find_obstacle(&g_planner, old_id) : VP_NONE;
        size_t so = shared_find(d, old_id);
        vp_obstacle_t old;
        bool had = ko != VP_NONE || so != SIZE_MAX;
        int64_t n_applied = d->fleet.n_applied, handled = d->handled, rejected = rejected_total(d);
        memset(&old, 0, sizeof old);
        if (had) {
            old = ko != VP_NONE ? g_planner.obst[ko] : d->fleet.shared[so];
            changed = shared_forget(d, channel, what, old_id);
            if (rejected_total(d) != rejected) {
                return;
            }
        }
        changed = shared_add(d, channel, what, &ob);
        if (rejected_total(d) != rejected && had) {
            (void)shared_add(d, channel, what, &old); /* put the old one back */
        }
        d->fleet.n_applied = n_applied + (rejected_total(d) == rejected ? 1 : 0);
        d->handled = handled + (rejected_total(d) == rejected ? 1 : 0);
        if (d->have_map && (changed || had)) {
            after_change(d, t0);
        }
    }
}

/* ---- the snapshot for a robot that joins (late) -------------------------------------------------- */

static vp_lcm_obstacle_buf_t g_snap_bufs[VP_MAX_OBSTACLES];
static voroplan_obstacle_t g_snap_obs[VP_MAX_OBSTACLES];
static vp_obstacle_t g_snap_in[VP_MAX_OBSTACLES];

/* Every obstacle this daemon holds (the robot discs excepted) as a map_t on <base><own>_SHARED:
 * published when another robot appears (its first pose, or the first after a timeout). */
static void publish_snapshot(daemon_t *d)
{
    static int32_t seq;
    voroplan_map_t m;
    char ch[FLEET_BASE_MAX + 16];
    int32_t n = 0;
    if (!d->have_map || d->lcm == NULL) {
        return;
    }
    for (vp_idx_t i = 0; i < g_planner.n_obst; i++) {
        if (g_planner.obst[i].id >= FLEET_DISC_ID_BASE) {
            continue;
        }
        vp_lcm_obstacle_to_msg(&g_planner.obst[i], &g_snap_bufs[n]);
        g_snap_obs[n] = g_snap_bufs[n].msg;
        n++;
    }
    memset(&m, 0, sizeof m);
    m.utime = vp_lcm_utime_now();
    m.seq = ++seq;
    m.ws_min[0] = (double)g_planner.cfg.ws_min.x;
    m.ws_min[1] = (double)g_planner.cfg.ws_min.y;
    m.ws_max[0] = (double)g_planner.cfg.ws_max.x;
    m.ws_max[1] = (double)g_planner.cfg.ws_max.y;
    m.robot_radius = (double)g_planner.cfg.robot_radius;
    m.safety = (double)g_planner.cfg.safety;
    m.n_obstacles = n;
    m.obstacles = g_snap_obs;
    snprintf(ch, sizeof ch, "%s%d_SHARED", d->fleet.base, d->fleet.id);
    if (voroplan_map_t_publish(d->lcm, ch, &m) != 0) {
        fprintf(stderr, DAEMON_NAME ": publishing %s failed\n", ch);
    }
    d->fleet.n_snapshots++;
}

/* Another robot's snapshot: each obstacle not held yet is added (as its detection would be), one
 * held with the same shape is known, one with another shape is a clash (rejected, counted); an id
 * of a robot disc rejects the whole snapshot. */
static void on_fleet_snapshot(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    int k = robot_of(d, channel, "SHARED");
    voroplan_map_t m;
    vp_lcm_error_t err;
    vp_planner_cfg_t cfg;
    size_t n = 0;
    bool changed = false;
    char what[64];
    if (k == 0 || k == d->fleet.id) {
        return;
    }
    if (vp_lcm_decode_map(rb->data, rb->data_size, &m, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    vp_planner_cfg_default(&cfg);
    if (vp_lcm_map_from_msg(&m, &cfg, g_snap_in, VP_MAX_OBSTACLES, &n, &err) != VP_LCM_OK) {
        voroplan_map_t_decode_cleanup(&m);
        reject(d, channel, &err);
        return;
    }
    voroplan_map_t_decode_cleanup(&m);
    snprintf(what, sizeof what, "robot %d snapshot %ld", k, (long)m.seq);
    for (size_t i = 0; i < n; i++) {
        if (fleet_id_reserved(d, g_snap_in[i].id)) {
            vp_lcm_fail(&err, VP_LCM_REJ_VALUE, "%s: obstacle %ld: ids from %ld on are the fleet's robot discs", what,
                        (long)g_snap_in[i].id, (long)FLEET_DISC_ID_BASE);
            reject(d, channel, &err);
            return;
        }
    }
    for (size_t i = 0; i < n; i++) {
        int64_t handled = d->handled;
        changed = shared_add(d, channel, what, &g_snap_in[i]) || changed;
        d->handled = handled; /* one message */
    }
    d->handled++;
    if (changed) {
        after_change(d, t0);
    }
}

/* ---- other robots as discs --------------------------------------------------------------------- */

static void on_fleet_pose(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    daemon_t *d = user;
    double t0 = vp_lcm_mono_us();
    int k = robot_of(d, channel, "POSE");
    voroplan_pose_t m;
    vp_lcm_error_t err;
    vp_vec2_t pos;
    double heading, us;
    vp_err_t e;
    fleet_robot_t *r;
    if (k == 0 || k == d->fleet.id) {
        return; /* a robot's own pose never blocks itself */
    }
    if (vp_lcm_decode_pose(rb->data, rb->data_size, &m, &err) != VP_LCM_OK ||
        vp_lcm_pose_from_msg(&m, "pose", &pos, &heading, &err) != VP_LCM_OK) {
        reject(d, channel, &err);
        return;
    }
    voroplan_pose_t_decode_cleanup(&m);
    d->fleet.n_pose_msgs++;
    r = &d->fleet.robots[k];
    r->moving = r->live && (pos.x != r->pos.x || pos.y != r->pos.y);
    r->pos = pos;
    r->last_us = t0;
    if (!r->live) {
        publish_snapshot(d); /* a robot appears: what this one knows, for it to start from */
    }
    r->live = true;
    d->handled++;
    if (!d->have_map) {
        return; /* it goes in with the map */
    }
    e = disc_put(d, k, disc_radius(d));
    if (e != VP_OK) {
        /* outside the workspace, or the library refused it: no disc for it now (counted, logged) */
        if (vp_planner_find_obstacle(&g_planner, FLEET_DISC_ID_BASE + k) != VP_NONE) {
            (void)remove_built(FLEET_DISC_ID_BASE + k);
        }
        r->live = false;
        vp_lcm_fail(&err, VP_LCM_REJ_STATE, "robot %d pose [%.3f, %.3f]: its disc: %s", k, (double)pos.x,
                    (double)pos.y, vp_strerror(e));
        d->handled--;
        reject(d, channel, &err);
        return;
    }
    plan_and_publish(d, d->last_answer, t0);
    us = vp_lcm_mono_us() - t0;
    d->fleet.n_poses++;
    d->fleet.pose_us_sum += us;
    if (us > d->fleet.pose_us_max) {
        d->fleet.pose_us_max = us;
    }
}

void fleet_tick(daemon_t *d, double now_us)
{
    bool changed = false;
    if (d->fleet.id == 0) {
        return;
    }
    for (int k = 1; k <= FLEET_MAX_ROBOTS; k++) {
        fleet_robot_t *r = &d->fleet.robots[k];
        if (r->live && now_us - r->last_us > d->fleet.timeout_us) {
            r->live = false;
            d->fleet.n_timeouts++;
            if (d->have_map && vp_planner_find_obstacle(&g_planner, FLEET_DISC_ID_BASE + k) != VP_NONE &&
                remove_built(FLEET_DISC_ID_BASE + k) == VP_OK) {
                changed = true;
            }
            if (!d->quiet) {
                fprintf(stderr, DAEMON_NAME ": robot %d: no pose for %.1f s, its disc dropped\n", k,
                        d->fleet.timeout_us / 1e6);
            }
        }
    }
    if (changed) {
        plan_and_publish(d, d->last_answer, now_us);
    }
}

void fleet_after_map(daemon_t *d)
{
    if (d->fleet.id == 0) {
        return;
    }
    for (size_t i = 0; i < d->fleet.n_shared;) {
        const vp_obstacle_t *ob = &d->fleet.shared[i];
        vp_idx_t k = vp_planner_find_obstacle(&g_planner, ob->id);
        if (k != VP_NONE) {
            if (!same_obstacle(&g_planner.obst[k], ob)) {
                d->fleet.n_clashes++;
                fprintf(stderr, DAEMON_NAME ": map %ld: obstacle %ld: another shape than the one robot reported (a "
                        "clash of fleet ids): the map's is kept\n", (long)d->map_seq, (long)ob->id);
            }
            d->fleet.shared[i] = d->fleet.shared[--d->fleet.n_shared]; /* the map holds it now */
            continue;
        }
        if (add_built(ob) != VP_OK) {
            fprintf(stderr, DAEMON_NAME ": map %ld: shared obstacle %ld does not fit this map: dropped\n",
                    (long)d->map_seq, (long)ob->id);
            d->fleet.shared[i] = d->fleet.shared[--d->fleet.n_shared];
            continue;
        }
        i++;
    }
    for (int k = 1; k <= FLEET_MAX_ROBOTS; k++) {
        if (d->fleet.robots[k].live && disc_put(d, k, disc_radius(d)) != VP_OK) {
            d->fleet.robots[k].live = false;
        }
    }
}

int fleet_fit_discs(daemon_t *d)
{
    /* A disc that covers the robot's own position would leave it no start: shrink it just off the
     * robot (radius: distance - own robot radius - safety), never below the other robot's body
     * (the robot radius: below that the two discs would overlap; then it waits, no path).
     * Shrinking alone ratchets when both robots move: each one's path keeps its distance from the
     * other's last pose, but two robots that go round each other the same way (exact shortest
     * paths hug the shrunk disc) close in by about step^2 / distance per pose, each plan accepting
     * the smaller distance as the new radius, until both are inside each other's bodies and neither
     * has a path (regress_fleet_orbit_ratchet). So of two robots inside each other's discs only one
     * moves: this robot yields (no plan, it waits) while it is inside the disc of a lower-id robot
     * that is moving; it goes on when that robot has left, stopped or parked (a robot that does not
     * move cannot close in, and the shrunk disc keeps the moving one off it). */
    double own = (double)g_planner.cfg.robot_radius + (double)g_planner.cfg.safety;
    int yield = 0;
    if (d->fleet.id == 0) {
        return 0;
    }
    for (int k = 1; k <= FLEET_MAX_ROBOTS; k++) {
        fleet_robot_t *r = &d->fleet.robots[k];
        double dist, want;
        if (!r->live) {
            continue;
        }
        dist = hypot((double)r->pos.x - (double)d->cur.x, (double)r->pos.y - (double)d->cur.y);
        want = (double)disc_radius(d);
        if (dist - own - 1e-3 < want) {
            if (k < d->fleet.id && r->moving && yield == 0) {
                yield = k;
            }
            want = dist - own - 1e-3;
        }
        if (want < (double)g_planner.cfg.robot_radius) {
            want = (double)g_planner.cfg.robot_radius;
        }
        if ((vp_real)want != r->r) {
            if (disc_put(d, k, (vp_real)want) != VP_OK) {
                r->live = false;
                (void)remove_built(FLEET_DISC_ID_BASE + k);
            }
        }
    }
    return yield;
}

int fleet_subscribe(daemon_t *d)
{
    static const char *kinds[5] = {"DETECTION", "FORGET", "MOVE", "POSE", "SHARED"};
    lcm_msg_handler_t fns[5] = {on_fleet_detection, on_fleet_forget, on_fleet_move, on_fleet_pose, on_fleet_snapshot};
    for (int i = 0; i < 5; i++) {
        char re[FLEET_BASE_MAX + 32];
        lcm_subscription_t *s;
        snprintf(re, sizeof re, "%s[0-9]+_%s", d->fleet.base, kinds[i]); /* base: A-Z a-z 0-9 _ only */
        s = lcm_subscribe(d->lcm, re, fns[i], d);
        if (s == NULL) {
            fprintf(stderr, DAEMON_NAME ": subscribing to %s failed\n", re);
            return 1;
        }
        lcm_subscription_set_queue_capacity(s, 4096);
    }
    if (!d->quiet) {
        fprintf(stderr, DAEMON_NAME ": fleet robot %d: also listening on %s<k>_{DETECTION,FORGET,MOVE,POSE,SHARED}\n",
                d->fleet.id, d->fleet.base);
    }
    return 0;
}
