/* lcm_it.c — see lcm_it.h */
#include "lcm_it.h"

#include <stdlib.h>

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
