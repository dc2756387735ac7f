/* vp_lcm_util.c: see vp_lcm_util.h */
#define _POSIX_C_SOURCE 200809L /* clock_gettime with -std=c99 */
#include "vp_lcm_util.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static bool set_name(char *dst, const char *prefix, const char *name)
{
    size_t a = strlen(prefix), b = strlen(name);
    if (a + b + 1 > VP_LCM_CHANNEL_MAX) {
        return false;
    }
    memcpy(dst, prefix, a);
    memcpy(dst + a, name, b + 1);
    return true;
}

bool vp_lcm_channels_default(vp_lcm_channels_t *c, const char *prefix)
{
    return set_name(c->map, prefix, "MAP") && set_name(c->detection, prefix, "DETECTION") &&
           set_name(c->forget, prefix, "FORGET") && set_name(c->move, prefix, "MOVE") &&
           set_name(c->plan_request, prefix, "PLAN_REQUEST") && set_name(c->pose, prefix, "POSE") &&
           set_name(c->path, prefix, "PATH") && set_name(c->roadmap, prefix, "ROADMAP") &&
           set_name(c->status, prefix, "STATUS");
}

bool vp_lcm_channels_set(vp_lcm_channels_t *c, const char *arg, FILE *err)
{
    static const char *const kinds[] = {"map",  "detection", "plan_request", "pose", "path",
                                        "roadmap", "status", "forget", "move"};
    char *slots[9];
    const char *eq = strchr(arg, '=');
    slots[0] = c->map;
    slots[1] = c->detection;
    slots[2] = c->plan_request;
    slots[3] = c->pose;
    slots[4] = c->path;
    slots[5] = c->roadmap;
    slots[6] = c->status;
    slots[7] = c->forget;
    slots[8] = c->move;
    if (eq == NULL || eq[1] == '\0') {
        fprintf(err, "--channel %s: expected KIND=NAME\n", arg);
        return false;
    }
    for (int i = 0; i < 9; i++) {
        size_t k = strlen(kinds[i]);
        if ((size_t)(eq - arg) == k && strncmp(arg, kinds[i], k) == 0) {
            if (!set_name(slots[i], "", eq + 1)) {
                fprintf(err, "--channel %s: name longer than %d bytes\n", arg, VP_LCM_CHANNEL_MAX - 1);
                return false;
            }
            return true;
        }
    }
    fprintf(err, "--channel %s: unknown kind (map, detection, forget, move, plan_request, pose, path, roadmap, status)\n", arg);
    return false;
}

void vp_lcm_channels_usage(FILE *f)
{
    fputs("  --lcm-url URL        LCM provider (default: $LCM_DEFAULT_URL, else LCM's default\n"
          "                       udpm://239.255.76.67:7667?ttl=0)\n"
          "  --prefix P           channel prefix (default " VP_LCM_DEFAULT_PREFIX "): channels are\n"
          "                       P" "MAP (map_t), P" "DETECTION (detection_t), P" "FORGET (forget_t),\n"
          "                       P" "MOVE (move_t), P" "PLAN_REQUEST (plan_request_t),\n"
          "                       P" "POSE (pose_t), P" "PATH (path_t), P" "ROADMAP (roadmap_t), P" "STATUS (status_t)\n"
          "  --channel KIND=NAME  one channel's name; KIND is map, detection, forget, move,\n"
          "                       plan_request, pose, path, roadmap or status (applied after --prefix)\n"
          "  --recv-buf BYTES     UDP receive buffer asked for on a udpm:// URL without recv_buf_size\n"
          "                       (default 4194304; the kernel caps it at net.core.rmem_max)\n",
          f);
}

bool vp_lcm_url_with_recv_buf(const char *url, long bytes, char *out, size_t cap)
{
    const char *u = url;
    int n;
    if (u == NULL) {
        u = getenv("LCM_DEFAULT_URL");
    }
    if (u == NULL || u[0] == '\0') {
        u = "udpm://239.255.76.67:7667?ttl=0";
    }
    if (strncmp(u, "udpm://", 7) != 0 || strstr(u, "recv_buf_size=") != NULL || bytes <= 0) {
        n = snprintf(out, cap, "%s", u);
    } else {
        n = snprintf(out, cap, "%s%crecv_buf_size=%ld", u, strchr(u, '?') != NULL ? '&' : '?', bytes);
    }
    return n >= 0 && (size_t)n < cap;
}

int64_t vp_lcm_utime_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)(ts.tv_nsec / 1000);
}

double vp_lcm_mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e6 + (double)ts.tv_nsec / 1e3;
}

/* The socket inodes among this process's open files, at most cap of them. */
static size_t socket_inodes(unsigned long *ino, size_t cap)
{
    size_t n = 0;
    DIR *dir = opendir("/proc/self/fd");
    struct dirent *de;
    if (dir == NULL) {
        return 0;
    }
    while (n < cap && (de = readdir(dir)) != NULL) {
        char path[300], link[64];
        ssize_t k;
        unsigned long v;
        if (de->d_name[0] == '.') {
            continue;
        }
        snprintf(path, sizeof path, "/proc/self/fd/%s", de->d_name);
        k = readlink(path, link, sizeof link - 1);
        if (k <= 0) {
            continue;
        }
        link[k] = '\0';
        if (sscanf(link, "socket:[%lu]", &v) == 1) {
            ino[n++] = v;
        }
    }
    closedir(dir);
    return n;
}

int64_t vp_lcm_udp_drops(void)
{
    static const char *const tables[2] = {"/proc/self/net/udp", "/proc/self/net/udp6"};
    unsigned long ino[64];
    size_t n = socket_inodes(ino, sizeof ino / sizeof ino[0]);
    int64_t total = 0;
    bool any = false;
    for (int t = 0; t < 2; t++) {
        FILE *f = fopen(tables[t], "r");
        char line[512];
        if (f == NULL) {
            continue;
        }
        any = true;
        /* sl local_address rem_address st tx_queue:rx_queue tr:tm->when retrnsmt uid timeout inode ref
         * pointer drops (the first line names them) */
        while (fgets(line, sizeof line, f) != NULL) {
            unsigned long inode;
            unsigned long long drops;
            if (sscanf(line, "%*s %*s %*s %*s %*s %*s %*s %*s %*s %lu %*s %*s %llu", &inode, &drops) != 2) {
                continue;
            }
            for (size_t i = 0; i < n; i++) {
                if (ino[i] == inode) {
                    total += (int64_t)drops;
                    break;
                }
            }
        }
        fclose(f);
    }
    return any ? total : -1;
}
