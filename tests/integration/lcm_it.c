/* lcm_it.c — see lcm_it.h */
#include "lcm_it.h"

#include <stdlib.h>
#include <string.h>

#include "vp_lcm_convert.h"
#include "vp_lcm_util.h"

bool lcm_it_status(const lcm_recv_buf_t *rb, voroplan_status_t *out)
{
    vp_lcm_error_t e;
    voroplan_status_t m;
    if (vp_lcm_decode_status(rb->data, rb->data_size, &m, &e) != VP_LCM_OK) {
        return false;
    }
    *out = m;
    out->last_error = NULL;
    voroplan_status_t_decode_cleanup(&m);
    return true;
}

bool lcm_it_path(const lcm_recv_buf_t *rb, lcm_it_path_t *out)
{
    vp_lcm_error_t e;
    voroplan_path_t m;
    double(*pts)[2];
    if (vp_lcm_decode_path(rb->data, rb->data_size, &m, &e) != VP_LCM_OK) {
        return false;
    }
    pts = malloc((size_t)(m.n_points > 0 ? m.n_points : 1) * sizeof *pts);
    if (pts == NULL) {
        voroplan_path_t_decode_cleanup(&m);
        return false;
    }
    for (int32_t i = 0; i < m.n_points; i++) {
        pts[i][0] = m.points[i][0];
        pts[i][1] = m.points[i][1];
    }
    free(out->pts);
    out->pts = pts;
    out->seq = m.seq;
    out->request_id = m.request_id;
    out->map_seq = m.map_seq;
    out->detection_seq = m.detection_seq;
    out->n = m.n_points;
    out->status = m.status;
    out->length = m.length;
    voroplan_path_t_decode_cleanup(&m);
    return true;
}

void lcm_it_path_free(lcm_it_path_t *p)
{
    free(p->pts);
    p->pts = NULL;
    p->n = 0;
}

void lcm_it_pump_ms(lcm_t *lcm, int ms)
{
    double end = vp_lcm_mono_us() + ms * 1e3;
    while (vp_lcm_mono_us() < end) {
        lcm_handle_timeout(lcm, 5);
    }
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    lcm_it_daemon_t *d = u;
    (void)ch;
    if (lcm_it_status(rb, &d->st)) {
        d->have_st = true;
    }
}

static void on_path(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    lcm_it_daemon_t *d = u;
    (void)ch;
    if (lcm_it_path(rb, &d->path)) {
        d->paths++;
    }
}

void lcm_it_watch(lcm_t *lcm, const vp_lcm_channels_t *ch, lcm_it_daemon_t *d)
{
    memset(d, 0, sizeof *d);
    d->path.request_id = -1;
    d->path.map_seq = -1;
    d->path.detection_seq = -1;
    lcm_subscribe(lcm, ch->status, on_status, d);
    lcm_subscribe(lcm, ch->path, on_path, d);
}

bool lcm_it_wait_status(lcm_t *lcm, lcm_it_daemon_t *d, int timeout_ms)
{
    double end = vp_lcm_mono_us() + timeout_ms * 1e3;
    while (!d->have_st && vp_lcm_mono_us() < end) {
        lcm_handle_timeout(lcm, 10);
    }
    return d->have_st;
}
