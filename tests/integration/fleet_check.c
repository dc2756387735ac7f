/*
 * fleet_check — the independent checker of a fleet run (integration.fleet_*): it reads the --track
 * files of every vp_fake_sensor (lines "P|D|S|W|G monotonic_us a b") and checks, with its own
 * arithmetic (nothing of lib/ or apps/):
 *   - every robot reached its goal (a G line);
 *   - no two robot discs ever overlap: all positions of all robots merged in time order, each robot
 *     at its last position from its first line to its last, every pair at every instant at a centre
 *     distance >= 2 * radius;
 *   - no rediscovery: no robot detected (D) an obstacle that another robot had detected before;
 *   - at least --min-shared obstacles were seen by a robot after another had reported them (S): the
 *     sharing was exercised; and each such S follows a detection (D) of that obstacle by another
 *     robot (a robot that skips an obstacle nobody has reported is an error, "unreported").
 * usage: fleet_check --radius R [--min-shared N] TRACK...   Exit 0 when all hold, 1 otherwise.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ROBOTS 16
#define MAX_DET 1024

typedef struct {
    double t, a, b;
    char kind;
    int robot;
} ev_t;

static int cmp_ev(const void *pa, const void *pb)
{
    const ev_t *x = pa, *y = pb;
    if (x->t != y->t) {
        return x->t < y->t ? -1 : 1;
    }
    return x->robot - y->robot;
}

int main(int argc, char **argv)
{
    double radius = -1.0, min_dist = INFINITY, t_min_dist = 0.0;
    long min_shared = 0, shared = 0, rediscoveries = 0, overlaps = 0, unreported = 0;
    const char *files[MAX_ROBOTS];
    int n = 0, fails = 0, pair_a = -1, pair_b = -1;
    ev_t *ev = NULL;
    size_t n_ev = 0, cap = 0;
    double first_t[MAX_ROBOTS], last_t[MAX_ROBOTS], x[MAX_ROBOTS], y[MAX_ROBOTS];
    int have[MAX_ROBOTS], goal[MAX_ROBOTS];
    long det_id[MAX_DET];
    int det_robot[MAX_DET], n_det = 0;

    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--radius") == 0 && i + 1 < argc) {
            radius = strtod(argv[++i], NULL);
        } else if (strcmp(argv[i], "--min-shared") == 0 && i + 1 < argc) {
            min_shared = strtol(argv[++i], NULL, 10);
        } else if (n < MAX_ROBOTS && argv[i][0] != '-') {
            files[n++] = argv[i];
        } else {
            fprintf(stderr, "usage: fleet_check --radius R [--min-shared N] TRACK... (at most %d)\n", MAX_ROBOTS);
            return 2;
        }
    }
    if (!(radius > 0.0) || n < 1) {
        fprintf(stderr, "usage: fleet_check --radius R [--min-shared N] TRACK...\n");
        return 2;
    }
    for (int r = 0; r < n; r++) {
        FILE *f = fopen(files[r], "r");
        char line[256];
        first_t[r] = INFINITY;
        last_t[r] = -INFINITY;
        have[r] = 0;
        goal[r] = 0;
        if (f == NULL) {
            fprintf(stderr, "fleet_check: %s: cannot read\n", files[r]);
            return 1;
        }
        while (fgets(line, sizeof line, f) != NULL) {
            ev_t e;
            char k;
            if (sscanf(line, "%c %lf %lf %lf", &k, &e.t, &e.a, &e.b) != 4 || strchr("PDSWG", k) == NULL) {
                fprintf(stderr, "fleet_check: %s: bad line: %s", files[r], line);
                fclose(f);
                return 1;
            }
            e.kind = k;
            e.robot = r;
            if (n_ev == cap) {
                cap = cap == 0 ? 4096 : 2 * cap;
                ev = realloc(ev, cap * sizeof *ev);
                if (ev == NULL) {
                    fclose(f);
                    return 1;
                }
            }
            ev[n_ev++] = e;
            if (k == 'P' || k == 'G' || k == 'W') {
                first_t[r] = e.t < first_t[r] ? e.t : first_t[r];
                last_t[r] = e.t > last_t[r] ? e.t : last_t[r];
            }
            goal[r] |= k == 'G';
        }
        fclose(f);
        if (!goal[r]) {
            fprintf(stderr, "fleet_check: %s: the robot did not reach its goal\n", files[r]);
            fails++;
        }
    }
    qsort(ev, n_ev, sizeof *ev, cmp_ev);
    for (size_t i = 0; i < n_ev; i++) {
        const ev_t *e = &ev[i];
        int r = e->robot;
        if (e->kind == 'D') {
            for (int j = 0; j < n_det; j++) {
                if (det_id[j] == (long)e->a && det_robot[j] != r) {
                    fprintf(stderr, "fleet_check: REDISCOVERY: %s detected obstacle %ld, which %s had detected before\n",
                            files[r], (long)e->a, files[det_robot[j]]);
                    rediscoveries++;
                    break;
                }
            }
            if (n_det < MAX_DET) {
                det_id[n_det] = (long)e->a;
                det_robot[n_det++] = r;
            }
            continue;
        }
        if (e->kind == 'S') {
            int reported = 0;
            for (int j = 0; j < n_det && !reported; j++) {
                reported = det_id[j] == (long)e->a && det_robot[j] != r;
            }
            if (!reported) {
                fprintf(stderr, "fleet_check: UNREPORTED: %s took obstacle %ld as reported by another robot, which none "
                        "had detected before\n", files[r], (long)e->a);
                unreported++;
            }
            shared++;
            continue;
        }
        x[r] = e->a;
        y[r] = e->b;
        have[r] = 1;
        for (int o = 0; o < n; o++) {
            double dx, dy, dist;
            if (o == r || !have[o] || e->t < first_t[o] || e->t > last_t[o]) {
                continue;
            }
            dx = x[r] - x[o];
            dy = y[r] - y[o];
            dist = sqrt(dx * dx + dy * dy);
            if (dist < min_dist) {
                min_dist = dist;
                t_min_dist = e->t;
                pair_a = r;
                pair_b = o;
            }
            if (dist < 2.0 * radius) {
                if (overlaps < 5) {
                    fprintf(stderr, "fleet_check: OVERLAP: %s at [%.4f, %.4f] and %s at [%.4f, %.4f]: %.4f m apart < %.4f\n",
                            files[r], x[r], y[r], files[o], x[o], y[o], dist, 2.0 * radius);
                }
                overlaps++;
            }
        }
    }
    printf("fleet_check: %d robots, %zu events; %d reached; closest approach %.4f m (robots %d and %d, t=%.0f us; "
           "discs touch at %.4f); %ld overlaps; %ld rediscoveries; %ld obstacles seen after another robot reported them "
           "(%ld of them unreported)\n",
           n, n_ev, n - fails, min_dist, pair_a + 1, pair_b + 1, t_min_dist, 2.0 * radius, overlaps, rediscoveries,
           shared, unreported);
    if (shared < min_shared) {
        fprintf(stderr, "fleet_check: only %ld shared obstacles seen, %ld expected: the sharing was not exercised\n",
                shared, min_shared);
        fails++;
    }
    free(ev);
    return fails == 0 && overlaps == 0 && rediscoveries == 0 && unreported == 0 ? 0 : 1;
}
