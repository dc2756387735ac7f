/*
 * check_path — an independent checker of vp_plan's output, for the app tests. It uses only cJSON and
 * its own geometry (check_util.c; nothing from lib/ or apps/common/), so that a bug there cannot hide
 * itself.
 *
 *   check_path path SCENARIO.json OUT.json [--raw] [--diagram D]
 *       status ok; the path starts at start and ends at goal; every point stays in the workspace
 *       shrunk by robot.radius; every segment keeps at least robot.radius from every known obstacle's
 *       true shape (exact segment-circle and segment-polygon distances); length equals the polyline's
 *       length; length <= length_raw (--raw: equal); counters present, improved <= classical.
 *   check_path status OUT.json STATUS
 *       one JSON object, valid UTF-8, with that status; unless ok (plan) or reached (sim), an "error"
 *       string.
 *   check_path same-length A.json B.json
 *       both ok with the same length.
 *   check_path svg FILE.svg
 *       a well-formed-looking SVG: XML declaration, one <svg> root, balanced tags, closed at the end.
 *   check_path traj SCENARIO.json OUT.json [--status S] [--diagram D] [--replans K] [--detected IDS]
 *                   [--undetected IDS] [--inside ID] [--events no]
 *       vp_plan sim output against the true shapes of all obstacles, and the sensor replayed: see
 *       check_traj.c.
 * Exit 0 when the check holds; otherwise 1 with the reason on stderr.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_util.h"

int check_traj(int argc, char **argv); /* check_traj.c */

/* ---- modes ----------------------------------------------------------------------------------- */

static int check_status(const char *out_path, const char *status)
{
    cJSON *j;
    const cJSON *st, *err;
    int rc = 0;
    size_t len = 0, bad = 0;
    char *text = slurp(out_path, &len);
    /* JSON is UTF-8 (RFC 8259), and cJSON does not check it: whatever vp_plan read, it must write UTF-8 */
    if (text != NULL && !utf8_ok(text, len, &bad)) {
        failf("%s: not valid UTF-8 at byte %zu (0x%02x)", out_path, bad, (unsigned)(unsigned char)text[bad]);
        free(text);
        return 1;
    }
    free(text);
    j = load_json(out_path);
    if (j == NULL) {
        return 1;
    }
    st = cJSON_GetObjectItemCaseSensitive(j, "status");
    err = cJSON_GetObjectItemCaseSensitive(j, "error");
    if (!cJSON_IsObject(j) || !cJSON_IsString(st)) {
        rc = failf("%s: no status string", out_path);
    } else if (strcmp(st->valuestring, status) != 0) {
        rc = failf("%s: status \"%s\", expected \"%s\"", out_path, st->valuestring, status);
    } else if (strcmp(status, "ok") != 0 && strcmp(status, "reached") != 0 &&
               (!cJSON_IsString(err) || err->valuestring[0] == '\0')) {
        rc = failf("%s: status %s without an error message", out_path, status);
    }
    cJSON_Delete(j);
    return rc;
}

static int check_path(const char *scn_path, const char *out_path, int raw, const char *diagram)
{
    scenario_t sc;
    cJSON *j;
    const cJSON *st, *path, *p, *dj, *name, *dg;
    double length, length_raw, poly = 0.0, evc, evi, dummy, worst = INFINITY;
    pt_t prev = {0, 0}, first = {0, 0}, cur = {0, 0};
    int n = 0, rc = 0;
    long worst_id = 0;

    if (!load_scenario(scn_path, &sc)) {
        free_scenario(&sc);
        return 1;
    }
    j = load_json(out_path);
    if (j == NULL) {
        free_scenario(&sc);
        return 1;
    }
    st = cJSON_GetObjectItemCaseSensitive(j, "status");
    path = cJSON_GetObjectItemCaseSensitive(j, "path");
    dj = cJSON_GetObjectItemCaseSensitive(j, "dijkstra");
    name = cJSON_GetObjectItemCaseSensitive(j, "scenario");
    dg = cJSON_GetObjectItemCaseSensitive(j, "diagram");
    if (!cJSON_IsString(st) || strcmp(st->valuestring, "ok") != 0) {
        rc = failf("%s: status is not \"ok\"", out_path);
        goto done;
    }
    if (!cJSON_IsString(name) || !cJSON_IsString(dg) ||
        (strcmp(dg->valuestring, "power") != 0 && strcmp(dg->valuestring, "voronoi") != 0)) {
        rc = failf("%s: scenario or diagram missing", out_path);
        goto done;
    }
    if (diagram != NULL && strcmp(dg->valuestring, diagram) != 0) {
        rc = failf("%s: diagram \"%s\", expected \"%s\"", out_path, dg->valuestring, diagram);
        goto done;
    }
    if (!num(j, "length", &length) || !num(j, "length_raw", &length_raw) || !num(j, "path_points", &dummy) ||
        !num(j, "generators", &dummy) || !num(dj, "classical", &evc) || !num(dj, "improved", &evi) ||
        !cJSON_IsArray(path)) {
        rc = failf("%s: a field of the ok output is missing", out_path);
        goto done;
    }
    if (cJSON_GetArraySize(path) < 2) {
        rc = failf("%s: path has %d points", out_path, cJSON_GetArraySize(path));
        goto done;
    }
    cJSON_ArrayForEach(p, path)
    {
        if (!pt(p, &cur)) {
            rc = failf("%s: path[%d] is not [x, y]", out_path, n);
            goto done;
        }
        if (cur.x < sc.lo.x + sc.radius - TOL_POS || cur.x > sc.hi.x - sc.radius + TOL_POS ||
            cur.y < sc.lo.y + sc.radius - TOL_POS || cur.y > sc.hi.y - sc.radius + TOL_POS) {
            rc = failf("%s: path[%d] = [%.9g, %.9g] leaves the workspace shrunk by the robot radius", out_path, n,
                       cur.x, cur.y);
            goto done;
        }
        if (n == 0) {
            first = cur;
        } else {
            poly += dist(prev, cur);
            for (int k = 0; k < sc.n_obst; k++) {
                double d = seg_shape(prev, cur, &sc.obst[k]);
                if (d < worst) {
                    worst = d;
                    worst_id = sc.obst[k].id;
                }
                if (d < sc.radius - TOL_POS) {
                    rc = failf("%s: segment %d [%.9g, %.9g]-[%.9g, %.9g] is %.9g from obstacle %ld, less than "
                               "the robot radius %.9g",
                               out_path, n - 1, prev.x, prev.y, cur.x, cur.y, d, sc.obst[k].id, sc.radius);
                    goto done;
                }
            }
        }
        prev = cur;
        n++;
    }
    if (dist(first, sc.start) > TOL_POS) {
        rc = failf("%s: path starts at [%.9g, %.9g], not at start [%.9g, %.9g]", out_path, first.x, first.y,
                   sc.start.x, sc.start.y);
    } else if (dist(cur, sc.goal) > TOL_POS) {
        rc = failf("%s: path ends at [%.9g, %.9g], not at goal [%.9g, %.9g]", out_path, cur.x, cur.y, sc.goal.x,
                   sc.goal.y);
    } else if (fabs(poly - length) > 1e-6 * fmax(1.0, length) + n * TOL_POS) {
        rc = failf("%s: length %.9g but the polyline is %.9g long", out_path, length, poly);
    } else if (length > length_raw + 1e-7 * fmax(1.0, length)) {
        rc = failf("%s: length %.9g > length_raw %.9g", out_path, length, length_raw);
    } else if (raw && fabs(length - length_raw) > 1e-7 * fmax(1.0, length)) {
        rc = failf("%s: --no-shortcut but length %.9g != length_raw %.9g", out_path, length, length_raw);
    } else if (length + 1e-7 < dist(sc.start, sc.goal)) {
        rc = failf("%s: length %.9g shorter than the straight line", out_path, length);
    } else if (evi > evc || evc <= 0) {
        rc = failf("%s: dijkstra counters improved %.0f, classical %.0f", out_path, evi, evc);
    } else {
        printf("check_path: ok: %d points, length %.6g (raw %.6g), least clearance to a shape %.6g m "
               "(obstacle %ld), robot radius %.6g\n",
               n, length, length_raw, worst, worst_id, sc.radius);
    }
done:
    cJSON_Delete(j);
    free_scenario(&sc);
    return rc;
}

static int check_same_length(const char *a_path, const char *b_path)
{
    cJSON *a = load_json(a_path), *b = load_json(b_path);
    double la = 0, lb = 0;
    int rc = 0;
    if (a == NULL || b == NULL) {
        rc = 1;
    } else if (check_status(a_path, "ok") != 0 || check_status(b_path, "ok") != 0) {
        rc = 1;
    } else if (!num(a, "length", &la) || !num(b, "length", &lb)) {
        rc = failf("no length");
    } else if (la != lb) {
        rc = failf("lengths differ: %s %.9g, %s %.9g", a_path, la, b_path, lb);
    }
    cJSON_Delete(a);
    cJSON_Delete(b);
    return rc;
}

/* A small well-formedness check for when xmllint is not installed: tags balance and nest. */
static int check_svg(const char *path)
{
    size_t len = 0, depth = 0, roots = 0;
    char *t = slurp(path, &len);
    char stack[64][32];
    int rc = 0;
    if (t == NULL) {
        return failf("%s: cannot read", path);
    }
    if (strncmp(t, "<?xml", 5) != 0) {
        rc = failf("%s: no XML declaration", path);
    }
    for (size_t i = 0; rc == 0 && i < len; i++) {
        if (t[i] == '&') {
            if (strncmp(t + i, "&amp;", 5) && strncmp(t + i, "&lt;", 4) && strncmp(t + i, "&gt;", 4) &&
                strncmp(t + i, "&quot;", 6) && strncmp(t + i, "&apos;", 6)) {
                rc = failf("%s: bad entity at byte %zu", path, i);
            }
            continue;
        }
        if (t[i] != '<') {
            continue;
        }
        {
            char *end = strchr(t + i, '>');
            char name[32];
            size_t k = 0, j = i + 1;
            int closing = 0, selfc;
            if (end == NULL) {
                rc = failf("%s: unterminated tag at byte %zu", path, i);
                break;
            }
            selfc = end[-1] == '/';
            if (t[j] == '?' || t[j] == '!') {
                i = (size_t)(end - t);
                continue;
            }
            if (t[j] == '/') {
                closing = 1;
                j++;
            }
            while (j < len && k + 1 < sizeof name && t[j] != ' ' && t[j] != '>' && t[j] != '/' && t[j] != '\n') {
                name[k++] = t[j++];
            }
            name[k] = '\0';
            if (closing) {
                if (depth == 0 || strcmp(stack[depth - 1], name) != 0) {
                    rc = failf("%s: </%s> does not close the open element", path, name);
                    break;
                }
                depth--;
            } else if (!selfc) {
                if (depth == 0) {
                    roots++;
                }
                if (depth >= 64) {
                    rc = failf("%s: nested too deep", path);
                    break;
                }
                strcpy(stack[depth++], name);
                if (depth == 1 && strcmp(name, "svg") != 0) {
                    rc = failf("%s: root element <%s>, not <svg>", path, name);
                }
            }
            i = (size_t)(end - t);
        }
    }
    if (rc == 0 && (depth != 0 || roots != 1)) {
        rc = failf("%s: %zu elements left open, %zu roots", path, depth, roots);
    }
    free(t);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc >= 4 && strcmp(argv[1], "path") == 0) {
        int raw = 0;
        const char *diagram = NULL;
        for (int i = 4; i < argc; i++) {
            if (strcmp(argv[i], "--raw") == 0) {
                raw = 1;
            } else if (strcmp(argv[i], "--diagram") == 0 && i + 1 < argc) {
                diagram = argv[++i];
            } else {
                return failf("unknown argument %s", argv[i]);
            }
        }
        return check_path(argv[2], argv[3], raw, diagram);
    }
    if (argc == 4 && strcmp(argv[1], "status") == 0) {
        return check_status(argv[2], argv[3]);
    }
    if (argc == 4 && strcmp(argv[1], "same-length") == 0) {
        return check_same_length(argv[2], argv[3]);
    }
    if (argc == 3 && strcmp(argv[1], "svg") == 0) {
        return check_svg(argv[2]);
    }
    if (argc >= 4 && strcmp(argv[1], "traj") == 0) {
        return check_traj(argc, argv);
    }
    fprintf(stderr, "usage: check_path path SCENARIO OUT [--raw] [--diagram D] | status OUT STATUS |\n"
                    "       same-length A B | svg FILE |\n"
                    "       traj SCENARIO OUT [--status S] [--diagram D] [--replans K] [--detected IDS]\n"
                    "            [--undetected IDS] [--inside ID] [--events no]\n");
    return 2;
}
