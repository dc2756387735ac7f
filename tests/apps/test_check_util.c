/* test_check_util.c — regression tests of the independent checker's own geometry (check_util.c),
 * which the app tests and the fuzz harnesses judge the library by. Exit 0 when all pass. */
#include <math.h>
#include <stdio.h>

#include "check_util.h"

static int failures;

static void expect(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

/* regress_flat_polygon_line_point: a polygon whose vertices lie on one line up to rounding (the
 * fuzzer's slivers: orientations of about -9e-16) counted every point on that line as inside it, so
 * a path point 0.05 m beyond the polygon's end was reported as a collision. */
static void regress_flat_polygon_line_point(void)
{
    shape_t s = {0};
    pt_t beyond = {3.3, 3.3}, on = {0.5, 0.5}, above = {0.5, 0.7};
    s.n = 3;
    s.v[0] = (pt_t){0.0, 0.0};
    s.v[1] = (pt_t){1.0, 1.0};
    s.v[2] = (pt_t){3.0, 3.0}; /* on one line (every orientation 0); beyond: 0.42 m past the end */
    expect(!in_convex(&s, beyond), "a point on the line beyond a flat polygon is outside");
    expect(point_shape(beyond, &s) > 0.42, "its distance is the distance to the end vertex");
    expect(in_convex(&s, on) || point_shape(on, &s) < 1e-12, "a point on a flat polygon touches it");
    expect(!in_convex(&s, above) && point_shape(above, &s) > 0.14, "a point off the line is outside");
}

/* a proper convex polygon: inside, on an edge, outside */
static void convex_square(void)
{
    shape_t s = {0};
    s.n = 4;
    s.v[0] = (pt_t){0, 0};
    s.v[1] = (pt_t){1, 0};
    s.v[2] = (pt_t){1, 1};
    s.v[3] = (pt_t){0, 1};
    expect(in_convex(&s, (pt_t){0.5, 0.5}), "centre inside");
    expect(in_convex(&s, (pt_t){1.0, 0.5}), "edge point inside");
    expect(!in_convex(&s, (pt_t){1.5, 0.5}), "outside");
    expect(fabs(point_shape((pt_t){1.5, 0.5}, &s) - 0.5) < 1e-12, "distance 0.5");
}

int main(void)
{
    regress_flat_polygon_line_point();
    convex_square();
    if (failures == 0) {
        printf("test_check_util: all passed\n");
    }
    return failures == 0 ? 0 : 1;
}
