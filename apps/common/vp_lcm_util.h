/*
 * vp_lcm_util.h — what vp_daemon and vp_fake_sensor share around LCM: channel names (defaults and
 * the command-line options that change them) and clocks. Host code.
 */
#ifndef VP_LCM_UTIL_H
#define VP_LCM_UTIL_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define VP_LCM_DEFAULT_PREFIX "VOROPLAN_"
#define VP_LCM_CHANNEL_MAX 128

/* The channels, default <prefix>MAP, <prefix>DETECTION, ... with prefix VOROPLAN_. */
typedef struct {
    char map[VP_LCM_CHANNEL_MAX];          /* map_t           robot / map server -> daemon */
    char detection[VP_LCM_CHANNEL_MAX];    /* detection_t     sensor -> daemon */
    char forget[VP_LCM_CHANNEL_MAX];       /* forget_t        sensor -> daemon */
    char move[VP_LCM_CHANNEL_MAX];         /* move_t          sensor -> daemon */
    char plan_request[VP_LCM_CHANNEL_MAX]; /* plan_request_t  robot -> daemon */
    char pose[VP_LCM_CHANNEL_MAX];         /* pose_t          robot -> daemon (and watchers) */
    char path[VP_LCM_CHANNEL_MAX];         /* path_t          daemon -> robot */
    char roadmap[VP_LCM_CHANNEL_MAX];      /* roadmap_t       daemon -> watchers */
    char status[VP_LCM_CHANNEL_MAX];       /* status_t        daemon -> everyone */
} vp_lcm_channels_t;

/* Fill every channel with prefix + MAP, DETECTION, FORGET, MOVE, PLAN_REQUEST, POSE, PATH, ROADMAP,
 * STATUS.
 * Returns false when a name would be too long. */
bool vp_lcm_channels_default(vp_lcm_channels_t *c, const char *prefix);

/* Apply "--channel KIND=NAME" (KIND: map, detection, forget, move, plan_request, pose, path,
 * roadmap, status).
 * Returns false (with a one-line message on err) for an unknown kind or a bad name. */
bool vp_lcm_channels_set(vp_lcm_channels_t *c, const char *kind_eq_name, FILE *err);

/* The usage lines that document the channel options and their defaults. */
void vp_lcm_channels_usage(FILE *f);

/* The receive buffer the programs ask the kernel for on a udpm:// URL (LCM's recv_buf_size): a map
 * of 12000 obstacles is about 400 KB, the kernel's default buffer (rmem_default, often 208 KB) loses
 * such a message. The kernel caps the value at net.core.rmem_max. */
#define VP_LCM_RECV_BUF_DEFAULT 4194304

/* The URL to give lcm_create: url (or $LCM_DEFAULT_URL, or LCM's default udpm URL) with
 * recv_buf_size=bytes added when it is a udpm:// URL without one. Returns false if it does not fit. */
bool vp_lcm_url_with_recv_buf(const char *url, long bytes, char *out, size_t cap);

/* Wall clock in microseconds since the epoch (LCM's utime), and a monotonic clock in microseconds. */
int64_t vp_lcm_utime_now(void);
double vp_lcm_mono_us(void);

/* Datagrams the kernel dropped at this process's UDP sockets since they opened (a full receive
 * buffer: a lost LCM message or fragment), IPv4 and IPv6: the drops column of /proc/self/net/udp and
 * udp6 for the socket inodes among /proc/self/fd. -1 when /proc cannot tell (not Linux, no procfs). */
int64_t vp_lcm_udp_drops(void);

#ifdef __cplusplus
}
#endif

#endif /* VP_LCM_UTIL_H */
