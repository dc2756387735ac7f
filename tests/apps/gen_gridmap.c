/*
 * gen_gridmap — write the occupancy-grid maps of the app tests (ROS map_server YAML + PGM).
 *
 *   gen_gridmap office DIR [--closed]   DIR/office.yaml + office.pgm (DIR/office_closed.* with --closed):
 *       2000 x 2000 cells at 0.05 m, origin [-5, 2.5]: an office of 15 rooms in three bands, two
 *       horizontal corridors (3 m) joined by a vertical one on the left, 0.2 m walls, one 0.9 m door per
 *       room, a solid desk (2 m x 1 m) in each room, an unknown patch in one room. Start [8, 86.4] in the
 *       top-left room, goal [85, 18.65] in the bottom-right room; --closed closes the goal room's door.
 *   gen_gridmap cases DIR               the small maps of the format tests (see write_cases).
 *
 * Pixel values follow map_server's convention: 0 occupied, 254 free, 205 unknown.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { OCC = 0, FREE = 254, UNK = 205 };

static unsigned char *img;
static int W, H;

static void fill(int r0, int r1, int c0, int c1, unsigned char v)
{
    for (int r = r0; r <= r1; r++) {
        for (int c = c0; c <= c1; c++) {
            if (r >= 0 && r < H && c >= 0 && c < W) {
                img[(size_t)r * W + c] = v;
            }
        }
    }
}

static void die(const char *what)
{
    perror(what);
    exit(1);
}

/* Write img as P5 (maxval 255, or 65535 scaled), or P2; negate inverts the values. */
static void write_pgm(const char *path, int ascii, int maxval, int negate)
{
    FILE *f = fopen(path, "wb");
    if (f == NULL) {
        die(path);
    }
    fprintf(f, "%s\n# gen_gridmap\n%d %d\n# maxval next\n%d\n", ascii ? "P2" : "P5", W, H, maxval);
    for (int r = 0; r < H; r++) {
        for (int c = 0; c < W; c++) {
            long v = img[(size_t)r * W + c];
            if (negate) {
                v = 255 - v;
            }
            v = v * maxval / 255;
            if (ascii) {
                fprintf(f, "%ld%c", v, c + 1 == W ? '\n' : ' ');
            } else if (maxval > 255) {
                fputc((int)(v >> 8), f);
                fputc((int)(v & 255), f);
            } else {
                fputc((int)v, f);
            }
        }
    }
    if (fclose(f) != 0) {
        die(path);
    }
}

static void write_yaml(const char *path, const char *image, const char *res, const char *origin, int negate,
                       const char *occ, const char *free_t)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        die(path);
    }
    fprintf(f, "# gen_gridmap\nimage: %s\nresolution: %s\norigin: %s\nnegate: %d\noccupied_thresh: %s\n"
               "free_thresh: %s\nmode: trinary\n",
            image, res, origin, negate, occ, free_t);
    if (fclose(f) != 0) {
        die(path);
    }
}

static char *join(const char *dir, const char *name)
{
    static char buf[8][1024];
    static int k;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static void office(const char *dir, int closed)
{
    /* bands of rooms (rows), the walls between them and the corridors */
    const int band0[3] = {4, 708, 1360}, band1[3] = {639, 1291, 1995};
    const int door_row0[3] = {640, 704, 1356}; /* the wall with each band's doors */
    W = H = 2000;
    img = malloc((size_t)W * H);
    if (img == NULL) {
        die("malloc");
    }
    memset(img, FREE, (size_t)W * H);
    fill(0, 3, 0, W - 1, OCC);
    fill(H - 4, H - 1, 0, W - 1, OCC);
    fill(0, H - 1, 0, 3, OCC);
    fill(0, H - 1, W - 4, W - 1, OCC);
    /* corridor walls, from the vertical corridor (cols 4..63) to the right */
    fill(640, 643, 64, W - 1, OCC);
    fill(704, 707, 64, W - 1, OCC);
    fill(1292, 1295, 64, W - 1, OCC);
    fill(1356, 1359, 64, W - 1, OCC);
    for (int b = 0; b < 3; b++) {
        fill(band0[b] - 4, band1[b] + 4, 64, 67, OCC); /* the vertical corridor's wall */
        for (int k = 1; k <= 4; k++) {
            fill(band0[b], band1[b], 68 + 385 * k, 71 + 385 * k, OCC);
        }
        for (int k = 0; k < 5; k++) {
            int centre = 68 + 385 * k + 192, left = 68 + 385 * k + 4;
            if (!(closed && b == 2 && k == 4)) {
                fill(door_row0[b], door_row0[b] + 3, centre - 9, centre + 8, FREE); /* 18 cells = 0.9 m */
            }
            fill(band0[b] + 100, band0[b] + 119, left + 100, left + 139, OCC); /* desk 2 m x 1 m */
        }
    }
    fill(900, 929, 900, 929, UNK); /* an unknown patch in the middle room of the middle band */
    write_pgm(join(dir, closed ? "office_closed.pgm" : "office.pgm"), 0, 255, 0);
    write_yaml(join(dir, closed ? "office_closed.yaml" : "office.yaml"), closed ? "office_closed.pgm" : "office.pgm",
               "0.05", "[-5.0, 2.5, 0.0]", 0, "0.65", "0.196");
    free(img);
}

/* A small room 60 x 40 cells at 0.1 m, origin [1, 2]: a wall across the middle (cols 28..31) with a
 * gap of 8 cells (rows 16..23); start [2, 4], goal [6.5, 5.8] on either side. gap_value fills the gap. */
static void small(unsigned char gap_value)
{
    W = 60;
    H = 40;
    img = malloc((size_t)W * H);
    if (img == NULL) {
        die("malloc");
    }
    memset(img, FREE, (size_t)W * H);
    fill(0, H - 1, 28, 31, OCC);
    fill(16, 23, 28, 31, gap_value);
    fill(30, 35, 5, 9, OCC);   /* a block near the start */
    fill(5, 9, 45, 50, UNK);   /* an unknown block */
}

static void write_raw(const char *path, const char *bytes, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(bytes, 1, n, f) != n || fclose(f) != 0) {
        die(path);
    }
}

static void write_cases(const char *dir)
{
    const char *res = "0.1", *org = "[1.0, 2.0, 0.0]";
    small(FREE);
    write_pgm(join(dir, "small_p5.pgm"), 0, 255, 0);
    write_yaml(join(dir, "small_p5.yaml"), "small_p5.pgm", res, org, 0, "0.65", "0.196");
    write_pgm(join(dir, "small_p2.pgm"), 1, 255, 0);
    write_yaml(join(dir, "small_p2.yaml"), "small_p2.pgm", res, org, 0, "0.65", "0.196");
    write_pgm(join(dir, "small_16.pgm"), 0, 65535, 0);
    write_yaml(join(dir, "small_16.yaml"), "small_16.pgm", res, org, 0, "0.65", "0.196");
    write_pgm(join(dir, "small_p2_16.pgm"), 1, 1000, 0);
    write_yaml(join(dir, "small_p2_16.yaml"), "small_p2_16.pgm", res, org, 0, "0.65", "0.196");
    write_pgm(join(dir, "small_neg.pgm"), 0, 255, 1);
    write_yaml(join(dir, "small_neg.yaml"), "small_neg.pgm", res, org, 1, "0.65", "0.196");
    /* the negated image read without negate: free is black, so everything is occupied: start rejected */
    write_yaml(join(dir, "small_neg_wrong.yaml"), "small_neg.pgm", res, org, 0, "0.65", "0.196");
    free(img);
    /* the gap gray 128: p = 127/255 = 0.498, unknown at the default thresholds */
    small(128);
    write_pgm(join(dir, "gray.pgm"), 0, 255, 0);
    write_yaml(join(dir, "gray_default.yaml"), "gray.pgm", res, org, 0, "0.65", "0.196");
    write_yaml(join(dir, "gray_occ.yaml"), "gray.pgm", res, org, 0, "0.4", "0.196");
    write_yaml(join(dir, "gray_free.yaml"), "gray.pgm", res, org, 0, "0.9", "0.6");
    free(img);
    /* the gap closed: no path */
    small(OCC);
    write_pgm(join(dir, "closed.pgm"), 0, 255, 0);
    write_yaml(join(dir, "closed.yaml"), "closed.pgm", res, org, 0, "0.65", "0.196");
    /* bad images, each behind a valid YAML */
    {
        static const char *const bad[] = {"truncated", "extra", "magic", "absurd", "maxval0", "maxval_big",
                                          "p2_over",   "p2_short", "p2_word", "header_eof"};
        char pgm[64], yaml[64];
        for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            snprintf(pgm, sizeof pgm, "bad_%s.pgm", bad[i]);
            snprintf(yaml, sizeof yaml, "bad_%s.yaml", bad[i]);
            write_yaml(join(dir, yaml), pgm, res, org, 0, "0.65", "0.196");
        }
    }
    write_pgm(join(dir, "bad_truncated.pgm"), 0, 255, 0);
    {
        /* cut the last 100 bytes */
        FILE *f = fopen(join(dir, "bad_truncated.pgm"), "rb");
        char *data = malloc(1 << 16);
        size_t n;
        if (f == NULL || data == NULL) {
            die("bad_truncated.pgm");
        }
        n = fread(data, 1, 1 << 16, f);
        fclose(f);
        write_raw(join(dir, "bad_truncated.pgm"), data, n - 100);
        /* extra data after the image */
        memcpy(data + n, "\0\0\0\0", 4);
        write_raw(join(dir, "bad_extra.pgm"), data, n + 4);
        data[1] = '6';
        write_raw(join(dir, "bad_magic.pgm"), data, n);
        free(data);
    }
    free(img);
    write_raw(join(dir, "bad_absurd.pgm"), "P5\n100000 100000\n255\n", 21);
    write_raw(join(dir, "bad_maxval0.pgm"), "P5\n2 2\n0\n\0\0\0\0", 13);
    write_raw(join(dir, "bad_maxval_big.pgm"), "P5\n2 2\n70000\n\0\0\0\0\0\0\0\0", 21);
    write_raw(join(dir, "bad_p2_over.pgm"), "P2\n2 2\n255\n0 254\n256 0\n", 23);
    write_raw(join(dir, "bad_p2_short.pgm"), "P2\n2 2\n255\n0 254\n0\n", 19);
    write_raw(join(dir, "bad_p2_word.pgm"), "P2\n2 2\n255\n0 x 0 0\n", 19);
    write_raw(join(dir, "bad_header_eof.pgm"), "P5\n2 ", 5);
}

int main(int argc, char **argv)
{
    if (argc >= 3 && strcmp(argv[1], "office") == 0) {
        office(argv[2], argc >= 4 && strcmp(argv[3], "--closed") == 0);
        return 0;
    }
    if (argc == 3 && strcmp(argv[1], "cases") == 0) {
        write_cases(argv[2]);
        return 0;
    }
    fprintf(stderr, "usage: gen_gridmap office DIR [--closed] | gen_gridmap cases DIR\n");
    return 2;
}
