/*
 * test_scenario_numbers — regress_float_positive_underflow (fuzz G57, scenario_small_f): a positive field of
 * a scenario file must still be a positive, finite number once rounded to the planner's vp_real. Built
 * twice, against the float and the double host library (apps/common/vp_scenario.c compiled with each).
 * A float build accepted "robot": {"radius": 1e-95}, held it as 0 and planned for a robot of no size;
 * it would have held a speed of 1e300 as infinity. Each case changes one field of a valid file: in the
 * float build the parse must fail with VP_SCN_INVALID and a message naming that field; in the double
 * build the same file is accepted (1e-95 and 1e300 are doubles) and holds the value. A case whose value
 * is beyond double too (1e-400 reads as 0) must fail in both. Exit 0 when every check holds.
 */
#include <stdio.h>
#include <string.h>

#include "vp_scenario.h"

#define IS_FLOAT (sizeof(vp_real) == sizeof(float))

static const char *const base =
    "{\"format\": \"voroplan-scenario/1\", \"name\": \"numbers\","
    " \"workspace\": {\"min\": [0, 0], \"max\": [10, 10]},"
    " \"robot\": {\"radius\": %s, \"safety\": 0.1, \"speed\": %s},"
    " \"sensor\": {\"range\": %s, \"fov_deg\": %s},"
    " \"model\": {\"obstacles\": \"cover\", \"tolerance\": %s},"
    " \"start\": [1, 5], \"goal\": [9, 5],"
    " \"obstacles\": [{\"id\": 1, \"circle\": {\"center\": [5, 8], \"radius\": %s}},"
    " {\"id\": 2, \"segment\": {\"from\": [3, 2], \"to\": [7, 2], \"thickness\": %s}}]}";

enum { F_RADIUS, F_SPEED, F_RANGE, F_FOV, F_TOL, F_CIRCLE, F_THICK, F_N };
static const char *const field_name[F_N] = {"robot.radius", "robot.speed", "sensor.range", "sensor.fov_deg",
                                            "model.tolerance", "obstacles[0].circle.radius",
                                            "obstacles[1].segment"};
static const char *const normal[F_N] = {"0.25", "1", "5", "120", "0.05", "0.5", "0.2"};

static int failures;

static void check(int field, const char *value, int float_only)
{
    const char *v[F_N];
    char text[2048];
    vp_scenario_t scn;
    vp_scn_error_t err;
    vp_scn_status_t st;
    int expect_fail = !float_only || IS_FLOAT;
    for (int i = 0; i < F_N; i++) {
        v[i] = i == field ? value : normal[i];
    }
    snprintf(text, sizeof text, base, v[F_RADIUS], v[F_SPEED], v[F_RANGE], v[F_FOV], v[F_TOL], v[F_CIRCLE],
             v[F_THICK]);
    memset(&scn, 0, sizeof scn);
    st = vp_scenario_parse("numbers.json", text, strlen(text), &scn, &err, NULL);
    if (expect_fail) {
        if (st != VP_SCN_INVALID || strstr(err.msg, field_name[field]) == NULL) {
            printf("FAIL: %s = %s (%s build): status %d, expected %d naming the field: %s\n", field_name[field],
                   value, IS_FLOAT ? "float" : "double", (int)st, (int)VP_SCN_INVALID,
                   st == VP_SCN_OK ? "(accepted)" : err.msg);
            failures++;
        } else {
            printf("ok: %s = %s refused: %s\n", field_name[field], value, err.msg);
        }
    } else if (st != VP_SCN_OK) {
        printf("FAIL: %s = %s (double build): refused: %s\n", field_name[field], value, err.msg);
        failures++;
    } else {
        /* the double build holds the value itself: positive and finite */
        double held = field == F_RADIUS ? (double)scn.robot_radius
                      : field == F_SPEED ? (double)scn.speed
                      : field == F_RANGE ? (double)scn.sensor_range
                      : field == F_FOV   ? (double)scn.sensor_fov_deg
                      : field == F_TOL   ? (double)scn.tolerance
                                         : 1.0;
        if (!(held > 0.0) || held > 1e301) {
            printf("FAIL: %s = %s (double build): held as %g\n", field_name[field], value, held);
            failures++;
        } else {
            printf("ok: %s = %s accepted in double (held %g)\n", field_name[field], value, held);
        }
    }
    vp_scenario_free(&scn);
}

int main(void)
{
    vp_scenario_t scn;
    vp_scn_error_t err;
    char text[2048];
    /* the base file itself is valid in both builds */
    snprintf(text, sizeof text, base, normal[F_RADIUS], normal[F_SPEED], normal[F_RANGE], normal[F_FOV], normal[F_TOL],
             normal[F_CIRCLE], normal[F_THICK]);
    memset(&scn, 0, sizeof scn);
    if (vp_scenario_parse("numbers.json", text, strlen(text), &scn, &err, NULL) != VP_SCN_OK) {
        printf("FAIL: the base file is refused: %s\n", err.msg);
        return 1;
    }
    vp_scenario_free(&scn);
    /* below float's least normal number (1.18e-38): 0 or a subnormal in float */
    check(F_RADIUS, "1e-95", 1);
    check(F_RADIUS, "1e-40", 1);
    check(F_FOV, "1e-95", 1);
    check(F_TOL, "1e-95", 1);
    check(F_CIRCLE, "1e-95", 1);
    /* a segment that thin is refused in double too, as a rectangle too thin for the planner */
    check(F_THICK, "1e-95", 0);
    /* beyond float's largest (3.4e38): infinity in float */
    check(F_SPEED, "1e300", 1);
    check(F_RANGE, "1e300", 1);
    /* 0 in double too (strtod underflows): refused by both */
    check(F_RADIUS, "1e-400", 0);
    check(F_SPEED, "1e-400", 0);
    printf("%s build: %d failure(s)\n", IS_FLOAT ? "float" : "double", failures);
    return failures == 0 ? 0 : 1;
}
