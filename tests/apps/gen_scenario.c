/*
 * gen_scenario — write a large voroplan-scenario/1 file for the app tests: N obstacles (alternating
 * circles and squares, 0.6 m across) on a square grid of 2 m cells, start and goal in opposite corners.
 *   gen_scenario N OUT.json
 * The file asks for the circumscribed model: the test measures scale in obstacles, and in the cover
 * model (tolerance 0.05) each 0.6 m square is 14 circles: 10,000 obstacles would be 75,000 generators,
 * over the classical Dijkstra's 92,682-point matrix that vp_plan runs too.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    long n, k;
    double size;
    FILE *f;
    if (argc != 3 || (n = strtol(argv[1], NULL, 10)) < 0) {
        fprintf(stderr, "usage: gen_scenario N OUT.json\n");
        return 2;
    }
    k = (long)ceil(sqrt((double)n));
    size = 2.0 * (double)k + 2.0;
    f = fopen(argv[2], "w");
    if (f == NULL) {
        perror(argv[2]);
        return 1;
    }
    fprintf(f, "{\"format\": \"voroplan-scenario/1\", \"name\": \"grid_%ld\",\n", n);
    fprintf(f, " \"workspace\": {\"min\": [0, 0], \"max\": [%.1f, %.1f]},\n", size, size);
    fprintf(f, " \"robot\": {\"radius\": 0.2, \"safety\": 0.1},\n");
    fprintf(f, " \"model\": {\"obstacles\": \"circumscribed\"},\n");
    fprintf(f, " \"start\": [0.8, 0.8], \"goal\": [%.1f, %.1f],\n", size - 0.8, size - 0.8);
    fprintf(f, " \"obstacles\": [\n");
    for (long i = 0; i < n; i++) {
        double x = 2.0 + 2.0 * (double)(i % k), y = 2.0 + 2.0 * (double)(i / k);
        if (i % 2 == 0) {
            fprintf(f, "  {\"id\": %ld, \"circle\": {\"center\": [%.1f, %.1f], \"radius\": 0.3}}", i + 1, x, y);
        } else {
            fprintf(f, "  {\"id\": %ld, \"polygon\": [[%.1f, %.1f], [%.1f, %.1f], [%.1f, %.1f], [%.1f, %.1f]]}",
                    i + 1, x - 0.3, y - 0.3, x + 0.3, y - 0.3, x + 0.3, y + 0.3, x - 0.3, y + 0.3);
        }
        fputs(i + 1 < n ? ",\n" : "\n", f);
    }
    fprintf(f, " ]}\n");
    return fclose(f) == 0 ? 0 : 1;
}
