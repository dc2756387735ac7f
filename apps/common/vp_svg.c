/* vp_svg.c: see vp_svg.h */
#include "vp_svg.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vp_json_out.h"

/* ---- styles ---------------------------------------------------------------------------------- */

const vp_svg_style_t VP_SVG_WORKSPACE = {"#333333", "#fbfbf7", 1.5, NULL, 1.0};
const vp_svg_style_t VP_SVG_OBSTACLE = {"#3b3b3b", "#7d8590", 1.0, NULL, 1.0};
const vp_svg_style_t VP_SVG_UNKNOWN = {"#b15928", "#fdbf6f", 1.2, "4 3", 0.45};
const vp_svg_style_t VP_SVG_INFLATED = {"#6a8caf", "none", 1.0, "6 4", 0.0};
const vp_svg_style_t VP_SVG_ROADMAP = {"#2c7fb8", "none", 1.0, NULL, 0.0};
const vp_svg_style_t VP_SVG_PATH_POINT = {"none", "#08519c", 0.0, NULL, 1.0};
const vp_svg_style_t VP_SVG_PATH = {"#d7301f", "none", 3.5, NULL, 0.0};
const vp_svg_style_t VP_SVG_RAW_PATH = {"#ff9f1c", "none", 2.5, "8 5", 0.0};
const vp_svg_style_t VP_SVG_OLD_PATH = {"#969696", "none", 2.5, "3 3", 0.0};
const vp_svg_style_t VP_SVG_MARKER = {"#000000", "#ffffff", 1.5, NULL, 1.0};
const vp_svg_style_t VP_SVG_DETECTED = {"#7f2704", "#e6550d", 1.2, NULL, 0.85};
const vp_svg_style_t VP_SVG_DETECTED_CIRCLE = {"#e6550d", "none", 1.5, "2 3", 0.0};
const vp_svg_style_t VP_SVG_TRAJECTORY = {"#a1d99b", "none", 9.0, NULL, 0.0};
const vp_svg_style_t VP_SVG_SENSOR = {"#3182bd", "#9ecae1", 0.8, NULL, 0.3};
const vp_svg_style_t VP_SVG_COVER = {"#6a3d9a", "none", 0.8, NULL, 0.0};

/* ---- helpers --------------------------------------------------------------------------------- */

#define LEGEND_ROW_PX 20.0 /* height of a legend row */

/* A pixel value: two decimals, '.' whatever the locale. */
static void num(FILE *f, double v)
{
    char buf[VP_JSON_NUM_MAX];
    fputs(vp_json_format_number(buf, floor(v * 100.0 + 0.5) / 100.0), f);
}

static void escape(FILE *f, const char *t)
{
    for (; *t != '\0'; t++) {
        switch (*t) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default:
            /* XML 1.0 forbids most control characters */
            fputc(((unsigned char)*t < 0x20 && *t != '\t') ? ' ' : *t, f);
            break;
        }
    }
}

static void style(FILE *f, const vp_svg_style_t *st)
{
    fprintf(f, " stroke=\"%s\" fill=\"%s\"", st->stroke, st->fill);
    if (st->stroke_px > 0.0) {
        fputs(" stroke-width=\"", f);
        num(f, st->stroke_px);
        fputc('"', f);
    }
    if (st->dash != NULL) {
        fprintf(f, " stroke-dasharray=\"%s\"", st->dash);
    }
    if (strcmp(st->fill, "none") != 0 && st->opacity < 1.0) {
        fputs(" fill-opacity=\"", f);
        num(f, st->opacity);
        fputc('"', f);
    }
}

static void point(const vp_svg_t *s, vp_vec2_t p)
{
    num(s->f, vp_svg_x(s, (double)p.x));
    fputc(',', s->f);
    num(s->f, vp_svg_y(s, (double)p.y));
}

/* 1, 2 or 5 times a power of ten, near `target` metres */
static double nice_length(double target)
{
    double p = pow(10.0, floor(log10(target)));
    double m = target / p;
    return (m < 1.5 ? 1.0 : (m < 3.5 ? 2.0 : (m < 7.5 ? 5.0 : 10.0))) * p;
}

/* ---- document -------------------------------------------------------------------------------- */

double vp_svg_x(const vp_svg_t *s, double x)
{
    return s->margin + (x - (double)s->lo.x) * s->scale;
}

double vp_svg_y(const vp_svg_t *s, double y)
{
    return s->top + ((double)s->hi.y - y) * s->scale;
}

void vp_svg_begin(vp_svg_t *s, FILE *f, vp_vec2_t lo, vp_vec2_t hi, double width_px, const char *title)
{
    vp_svg_begin_rows(s, f, lo, hi, width_px, title, 1);
}

void vp_svg_begin_rows(vp_svg_t *s, FILE *f, vp_vec2_t lo, vp_vec2_t hi, double width_px, const char *title,
                       int legend_rows)
{
    double w = (double)hi.x - (double)lo.x, h = (double)hi.y - (double)lo.y;
    memset(s, 0, sizeof *s);
    s->f = f;
    s->lo = lo;
    s->hi = hi;
    s->margin = 24.0;
    s->top = 40.0;
    if (!(width_px > 4.0 * s->margin)) {
        width_px = 800.0;
    }
    s->scale = (width_px - 2.0 * s->margin) / (w > 0.0 ? w : 1.0);
    /* a very tall world must not make a canvas kilometres high: fit it in 2 widths */
    if (h * s->scale > 2.0 * width_px) {
        s->scale = 2.0 * width_px / h;
    }
    s->width = width_px;
    s->legend_rows = legend_rows > 1 ? legend_rows : 1;
    /* room for the legend rows and the scale bar */
    s->height = s->top + h * s->scale + 62.0 + LEGEND_ROW_PX * (double)(s->legend_rows - 1);
    s->legend_x = s->margin;
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f);
    fputs("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"", f);
    num(f, s->width);
    fputs("\" height=\"", f);
    num(f, s->height);
    fputs("\" viewBox=\"0 0 ", f);
    num(f, s->width);
    fputc(' ', f);
    num(f, s->height);
    fputs("\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n", f);
    fputs("<defs><clipPath id=\"world\"><rect x=\"", f);
    num(f, vp_svg_x(s, (double)lo.x));
    fputs("\" y=\"", f);
    num(f, vp_svg_y(s, (double)hi.y));
    fputs("\" width=\"", f);
    num(f, w * s->scale);
    fputs("\" height=\"", f);
    num(f, h * s->scale);
    fputs("\"/></clipPath></defs>\n", f);
    fputs("<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n", f);
    if (title != NULL) {
        fputs("<text x=\"", f);
        num(f, s->margin);
        fputs("\" y=\"26\" font-size=\"16\" fill=\"#222222\">", f);
        escape(f, title);
        fputs("</text>\n", f);
    }
}

void vp_svg_legend(vp_svg_t *s, const char *label, const vp_svg_style_t *st, bool line)
{
    /* an estimate of the entry's width (13 px font: ~7.2 px per character) */
    double w = 27.0 + 7.2 * (double)strlen(label);
    double x, y;
    if (s->legend_x > s->margin && s->legend_x + w > s->width - s->margin && s->legend_row + 1 < s->legend_rows) {
        s->legend_row++;
        s->legend_x = s->margin;
    }
    x = s->legend_x;
    y = s->top + ((double)s->hi.y - (double)s->lo.y) * s->scale + 22.0 + LEGEND_ROW_PX * (double)s->legend_row;
    if (line) {
        fputs("<line x1=\"", s->f);
        num(s->f, x);
        fputs("\" y1=\"", s->f);
        num(s->f, y - 4.0);
        fputs("\" x2=\"", s->f);
        num(s->f, x + 22.0);
        fputs("\" y2=\"", s->f);
        num(s->f, y - 4.0);
        fputc('"', s->f);
    } else {
        fputs("<rect x=\"", s->f);
        num(s->f, x);
        fputs("\" y=\"", s->f);
        num(s->f, y - 11.0);
        fputs("\" width=\"22\" height=\"14\"", s->f);
    }
    style(s->f, st);
    fputs("/>\n<text x=\"", s->f);
    num(s->f, x + 27.0);
    fputs("\" y=\"", s->f);
    num(s->f, y);
    fputs("\" font-size=\"13\" fill=\"#222222\">", s->f);
    escape(s->f, label);
    fputs("</text>\n", s->f);
    s->legend_x = x + w + 16.0;
}

void vp_svg_layer_begin(vp_svg_t *s, const char *id, bool clip)
{
    fputs("<g id=\"", s->f);
    escape(s->f, id);
    fputc('"', s->f);
    if (clip) {
        fputs(" clip-path=\"url(#world)\"", s->f);
    }
    fputs(">\n", s->f);
    s->depth++;
}

void vp_svg_layer_end(vp_svg_t *s)
{
    if (s->depth > 0) {
        fputs("</g>\n", s->f);
        s->depth--;
    }
}

int vp_svg_end(vp_svg_t *s)
{
    double bar, x0, y0;
    while (s->depth > 0) {
        vp_svg_layer_end(s);
    }
    /* scale bar: a round length near a fifth of the width */
    bar = nice_length((s->width - 2.0 * s->margin) / s->scale / 5.0);
    x0 = s->margin;
    y0 = s->height - 14.0;
    fputs("<g id=\"scale\" stroke=\"#222222\" stroke-width=\"2\">\n<line x1=\"", s->f);
    num(s->f, x0);
    fputs("\" y1=\"", s->f);
    num(s->f, y0);
    fputs("\" x2=\"", s->f);
    num(s->f, x0 + bar * s->scale);
    fputs("\" y2=\"", s->f);
    num(s->f, y0);
    fputs("\"/>\n<text x=\"", s->f);
    num(s->f, x0 + bar * s->scale + 8.0);
    fputs("\" y=\"", s->f);
    num(s->f, y0 + 5.0);
    fputs("\" font-size=\"14\" stroke=\"none\" fill=\"#222222\">", s->f);
    vp_json_number(s->f, bar);
    fputs(" m</text>\n</g>\n</svg>\n", s->f);
    fflush(s->f);
    return ferror(s->f) ? -1 : 0;
}

/* ---- primitives ------------------------------------------------------------------------------ */

void vp_svg_line(vp_svg_t *s, vp_vec2_t a, vp_vec2_t b, const vp_svg_style_t *st)
{
    fputs("<line x1=\"", s->f);
    num(s->f, vp_svg_x(s, (double)a.x));
    fputs("\" y1=\"", s->f);
    num(s->f, vp_svg_y(s, (double)a.y));
    fputs("\" x2=\"", s->f);
    num(s->f, vp_svg_x(s, (double)b.x));
    fputs("\" y2=\"", s->f);
    num(s->f, vp_svg_y(s, (double)b.y));
    fputc('"', s->f);
    style(s->f, st);
    fputs("/>\n", s->f);
}

static void poly(vp_svg_t *s, const char *tag, const vp_vec2_t *pts, size_t n, const vp_svg_style_t *st)
{
    if (n == 0) {
        return;
    }
    fprintf(s->f, "<%s points=\"", tag);
    for (size_t i = 0; i < n; i++) {
        if (i > 0) {
            fputc(' ', s->f);
        }
        point(s, pts[i]);
    }
    fputc('"', s->f);
    style(s->f, st);
    fputs(" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n", s->f);
}

void vp_svg_polyline(vp_svg_t *s, const vp_vec2_t *pts, size_t n, const vp_svg_style_t *st)
{
    poly(s, "polyline", pts, n, st);
}

void vp_svg_polygon(vp_svg_t *s, const vp_vec2_t *pts, size_t n, const vp_svg_style_t *st)
{
    poly(s, "polygon", pts, n, st);
}

void vp_svg_rect(vp_svg_t *s, vp_vec2_t lo, vp_vec2_t hi, const vp_svg_style_t *st)
{
    fputs("<rect x=\"", s->f);
    num(s->f, vp_svg_x(s, (double)lo.x));
    fputs("\" y=\"", s->f);
    num(s->f, vp_svg_y(s, (double)hi.y));
    fputs("\" width=\"", s->f);
    num(s->f, ((double)hi.x - (double)lo.x) * s->scale);
    fputs("\" height=\"", s->f);
    num(s->f, ((double)hi.y - (double)lo.y) * s->scale);
    fputc('"', s->f);
    style(s->f, st);
    fputs("/>\n", s->f);
}

static void circle_px(vp_svg_t *s, vp_vec2_t c, double r_px, const vp_svg_style_t *st)
{
    fputs("<circle cx=\"", s->f);
    num(s->f, vp_svg_x(s, (double)c.x));
    fputs("\" cy=\"", s->f);
    num(s->f, vp_svg_y(s, (double)c.y));
    fputs("\" r=\"", s->f);
    num(s->f, r_px);
    fputc('"', s->f);
    style(s->f, st);
    fputs("/>\n", s->f);
}

void vp_svg_circle(vp_svg_t *s, vp_vec2_t c, double r, const vp_svg_style_t *st)
{
    circle_px(s, c, r * s->scale, st);
}

void vp_svg_dot(vp_svg_t *s, vp_vec2_t c, double r_px, const vp_svg_style_t *st)
{
    circle_px(s, c, r_px, st);
}

void vp_svg_sector(vp_svg_t *s, vp_vec2_t c, double r, double heading, double fov_deg, const vp_svg_style_t *st)
{
    const double half = 0.5 * fov_deg * 3.14159265358979323846 / 180.0;
    vp_vec2_t e1, e2;
    if (fov_deg >= 360.0) {
        vp_svg_circle(s, c, r, st);
        return;
    }
    e1.x = (vp_real)((double)c.x + r * cos(heading - half));
    e1.y = (vp_real)((double)c.y + r * sin(heading - half));
    e2.x = (vp_real)((double)c.x + r * cos(heading + half));
    e2.y = (vp_real)((double)c.y + r * sin(heading + half));
    fputs("<path d=\"M ", s->f);
    point(s, c);
    fputs(" L ", s->f);
    point(s, e1);
    fputs(" A ", s->f);
    num(s->f, r * s->scale);
    fputc(' ', s->f);
    num(s->f, r * s->scale);
    /* counter-clockwise in the world (y up) is counter-clockwise on the canvas too: sweep flag 0 */
    fprintf(s->f, " 0 %d 0 ", fov_deg > 180.0 ? 1 : 0);
    point(s, e2);
    fputs(" Z\"", s->f);
    style(s->f, st);
    fputs(" stroke-linejoin=\"round\"/>\n", s->f);
}

void vp_svg_text(vp_svg_t *s, vp_vec2_t p, double dx_px, double dy_px, double size_px, const char *color,
                 const char *text)
{
    fputs("<text x=\"", s->f);
    num(s->f, vp_svg_x(s, (double)p.x) + dx_px);
    fputs("\" y=\"", s->f);
    num(s->f, vp_svg_y(s, (double)p.y) + dy_px);
    fputs("\" font-size=\"", s->f);
    num(s->f, size_px);
    fprintf(s->f, "\" font-weight=\"bold\" fill=\"%s\" stroke=\"#ffffff\" stroke-width=\"3\" "
                  "paint-order=\"stroke\">", color);
    escape(s->f, text);
    fputs("</text>\n", s->f);
}

/* ---- map layers ------------------------------------------------------------------------------ */

/* a wall with round ends as one outline: the two long sides and the two half circles round the ends */
static void capsule(vp_svg_t *s, const vp_obstacle_t *ob, const vp_svg_style_t *st)
{
    double ax = (double)ob->verts[0].x, ay = (double)ob->verts[0].y, bx = (double)ob->verts[1].x,
           by = (double)ob->verts[1].y, r = (double)ob->circle.r, l = hypot(bx - ax, by - ay);
    double ux = l > 0.0 ? (bx - ax) / l : 1.0, uy = l > 0.0 ? (by - ay) / l : 0.0, wx = -uy * r, wy = ux * r;
    /* corners a + w, b + w, b - w, a - w; the arcs b + w -> b - w round b (through b + u r) and
     * a - w -> a + w round a (through a - u r) */
    vp_vec2_t c[4];
    c[0] = (vp_vec2_t){(vp_real)(ax + wx), (vp_real)(ay + wy)};
    c[1] = (vp_vec2_t){(vp_real)(bx + wx), (vp_real)(by + wy)};
    c[2] = (vp_vec2_t){(vp_real)(bx - wx), (vp_real)(by - wy)};
    c[3] = (vp_vec2_t){(vp_real)(ax - wx), (vp_real)(ay - wy)};
    fputs("<path d=\"M ", s->f);
    point(s, c[0]);
    for (int k = 1; k <= 3; k += 2) {
        /* the end k rounds: its centre e, the arc's middle m = e + u r (b) or e - u r (a) */
        double ex = k == 1 ? bx : ax, ey = k == 1 ? by : ay, sg = k == 1 ? 1.0 : -1.0;
        double px = vp_svg_x(s, (double)c[k].x) - vp_svg_x(s, ex), py = vp_svg_y(s, (double)c[k].y) - vp_svg_y(s, ey);
        double mx = vp_svg_x(s, ex + sg * ux * r) - vp_svg_x(s, ex), my = vp_svg_y(s, ey + sg * uy * r) - vp_svg_y(s, ey);
        /* SVG's sweep flag 1 turns the positive way of the canvas (x to y): the way from p to m */
        int sweep = px * my - py * mx > 0.0 ? 1 : 0;
        fputs(" L ", s->f);
        point(s, c[k]);
        fputs(" A ", s->f);
        num(s->f, r * s->scale);
        fputc(' ', s->f);
        num(s->f, r * s->scale);
        fprintf(s->f, " 0 0 %d ", sweep);
        point(s, c[(k + 1) % 4]);
    }
    fputs(" Z\"", s->f);
    style(s->f, st);
    fputs(" stroke-linejoin=\"round\"/>\n", s->f);
}

size_t vp_svg_cover(vp_svg_t *s, const vp_planner_t *p, const vp_svg_style_t *st)
{
    size_t cap = VP_MAX_GENERATORS, drawn = 0;
    vp_circle_t *buf = malloc(cap * sizeof *buf);
    bool cover = p->cfg.diagram == VP_DIAGRAM_POWER && p->cfg.model == VP_MODEL_COVER;
    for (vp_idx_t i = 0; i < p->n_obst; i++) {
        size_t n = 0;
        vp_err_t e = VP_ERR_RANGE;
        if (cover && buf != NULL) {
            e = vp_cover(&p->obst[i], p->cfg.tolerance, buf, cap, &n);
        }
        if (e == VP_ERR_RANGE || n == 0) {
            /* the circumscribed model, or a shape vp_cover refuses for the tolerance: the planner's
             * circumscribed circle (vp_planner.c obst_circles) */
            vp_svg_circle(s, p->ocirc[i].c, (double)p->ocirc[i].r, st);
            drawn++;
            continue;
        }
        for (size_t k = 0; k < n && k < cap; k++) {
            vp_svg_circle(s, buf[k].c, (double)buf[k].r, st);
            drawn++;
        }
    }
    free(buf);
    return drawn;
}

void vp_svg_obstacles(vp_svg_t *s, const vp_obstacle_t *obst, size_t n, const vp_svg_style_t *st)
{
    for (size_t i = 0; i < n; i++) {
        if (obst[i].shape == VP_SHAPE_CIRCLE) {
            vp_svg_circle(s, obst[i].circle.c, (double)obst[i].circle.r, st);
        } else if (obst[i].shape == VP_SHAPE_SEGMENT) {
            /* a wall with flat ends: its rectangle, as the library computes it */
            vp_obstacle_t rect;
            if (vp_segment_polygon(&obst[i], &rect) == VP_OK) {
                vp_svg_polygon(s, rect.verts, rect.n_verts, st);
            }
        } else if (obst[i].shape == VP_SHAPE_CAPSULE) {
            capsule(s, &obst[i], st);
        } else {
            vp_svg_polygon(s, obst[i].verts, obst[i].n_verts, st);
        }
    }
}

void vp_svg_inflated(vp_svg_t *s, const vp_planner_t *p, const vp_svg_style_t *st)
{
    for (vp_idx_t i = 0; i < p->n_gen; i++) {
        if (vp_tri_vstate(&p->tri, i) == VP_TV_UNUSED) {
            continue; /* a generator slot freed by a removal */
        }
        vp_svg_circle(s, p->gen[i].c.c, (double)p->gen[i].c.r, st);
    }
}

void vp_svg_roadmap(vp_svg_t *s, const vp_planner_t *p, const vp_svg_style_t *edge_st,
                    const vp_svg_style_t *point_st)
{
    const vp_roadmap_t *rm = &p->rm;
    if (edge_st != NULL) {
        for (vp_idx_t i = 0; i < rm->n_edges; i++) {
            if (rm->edge[i].a < rm->n_pts && rm->edge[i].b < rm->n_pts) {
                vp_svg_line(s, rm->pt[rm->edge[i].a], rm->pt[rm->edge[i].b], edge_st);
            }
        }
    }
    if (point_st != NULL) {
        for (vp_idx_t i = 0; i < rm->n_pts; i++) {
            if (rm->kind[i] == VP_PT_FREE) {
                continue; /* a slot freed by a local update */
            }
            vp_svg_dot(s, rm->pt[i], 2.2, point_st);
        }
    }
}

void vp_svg_endpoints(vp_svg_t *s, vp_vec2_t start, vp_vec2_t goal)
{
    static const vp_svg_style_t b = {"#000000", "#31a354", 1.5, NULL, 1.0};
    static const vp_svg_style_t e = {"#000000", "#d7301f", 1.5, NULL, 1.0};
    vp_svg_dot(s, start, 6.0, &b);
    vp_svg_dot(s, goal, 6.0, &e);
    vp_svg_text(s, start, 9.0, -9.0, 18.0, "#1b6e35", "B");
    vp_svg_text(s, goal, 9.0, -9.0, 18.0, "#a31b10", "E");
}

void vp_svg_draw_plan(vp_svg_t *s, const vp_planner_t *p, const vp_obstacle_t *unknown, size_t n_unknown,
                      const vp_vec2_t *path, size_t n, const vp_vec2_t *raw, size_t n_raw, vp_vec2_t start,
                      vp_vec2_t goal)
{
    vp_svg_layer_begin(s, "workspace", false);
    vp_svg_rect(s, p->cfg.ws_min, p->cfg.ws_max, &VP_SVG_WORKSPACE);
    vp_svg_layer_end(s);

    vp_svg_layer_begin(s, "obstacles", true);
    vp_svg_obstacles(s, p->obst, p->n_obst, &VP_SVG_OBSTACLE);
    vp_svg_layer_end(s);

    vp_svg_layer_begin(s, "unknown", true);
    vp_svg_obstacles(s, unknown, n_unknown, &VP_SVG_UNKNOWN);
    vp_svg_layer_end(s);

    vp_svg_layer_begin(s, "cover", true);
    vp_svg_cover(s, p, &VP_SVG_COVER);
    vp_svg_layer_end(s);

    vp_svg_layer_begin(s, "inflated", true);
    vp_svg_inflated(s, p, &VP_SVG_INFLATED);
    vp_svg_layer_end(s);

    vp_svg_layer_begin(s, "roadmap", true);
    vp_svg_roadmap(s, p, &VP_SVG_ROADMAP, NULL);
    vp_svg_layer_end(s);

    vp_svg_layer_begin(s, "path-points", true);
    vp_svg_roadmap(s, p, NULL, &VP_SVG_PATH_POINT);
    vp_svg_layer_end(s);

    if (raw != NULL && n_raw > 1) {
        vp_svg_layer_begin(s, "raw-path", true);
        vp_svg_polyline(s, raw, n_raw, &VP_SVG_RAW_PATH);
        vp_svg_layer_end(s);
    }
    if (path != NULL && n > 1) {
        static const vp_svg_style_t vertex = {"#ffffff", "#d7301f", 1.0, NULL, 1.0};
        vp_svg_layer_begin(s, "path", true);
        vp_svg_polyline(s, path, n, &VP_SVG_PATH);
        for (size_t i = 1; i + 1 < n; i++) {
            vp_svg_dot(s, path[i], 3.5, &vertex);
        }
        vp_svg_layer_end(s);
    }

    vp_svg_layer_begin(s, "labels", false);
    vp_svg_endpoints(s, start, goal);
    vp_svg_layer_end(s);

    vp_svg_layer_begin(s, "legend", false);
    vp_svg_legend(s, "obstacle", &VP_SVG_OBSTACLE, false);
    if (n_unknown > 0) {
        vp_svg_legend(s, "unknown", &VP_SVG_UNKNOWN, false);
    }
    vp_svg_legend(s, "cover circle", &VP_SVG_COVER, true);
    vp_svg_legend(s, "inflated circle", &VP_SVG_INFLATED, true);
    vp_svg_legend(s, "roadmap", &VP_SVG_ROADMAP, true);
    if (raw != NULL && n_raw > 1) {
        vp_svg_legend(s, "roadmap path", &VP_SVG_RAW_PATH, true);
    }
    if (path != NULL && n > 1) {
        vp_svg_legend(s, "path", &VP_SVG_PATH, true);
    }
    vp_svg_layer_end(s);
}
