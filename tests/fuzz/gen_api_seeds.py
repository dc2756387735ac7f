#!/usr/bin/env python3
"""Writes the seed corpus of the API harness (tests/fuzz/corpus/api/): small operation sequences in the
byte format fuzz_api.c decodes. Usage: gen_api_seeds.py CORPUS_DIR (tools/fuzz --regen-seeds)."""
import os
import sys


def frac(f):
    v = max(0, min(65535, round(f * 65535)))
    return bytes([v & 255, v >> 8])


# path kinds (fuzz_api.c, decode_opts): k = (h1 >> 5) & 7; alt = bit 2 (no_shortcut below)
K_SHORTCUT, K_SHORTEST, K_SHORTEST_CLEAR, K_ROADMAP, K_SHORTEST_DEV, K_SHORTEST_REL = 0, 1, 2, 3, 4, 6


# h2: bit 0 the cover model (else circumscribed), bits 1-3 its tolerance (fuzz_api.c, k_cover_tol: 0.05,
# 0.1, 0.2, 0.5, 0.01 x, 0.02 x, 0.05 x the workspace size, 0.01), bit 4 the extended shapes (walls,
# non-convex polygons in the polygon operation)
def header(ws=0, rad=0, saf=0, voronoi=False, classical=False, no_shortcut=False, kind=K_SHORTCUT, count_both=False,
           cover=False, tol=0, ext=False):
    h0 = ws | (rad << 3) | ((saf & 3) << 6)
    h1 = (saf >> 2) | (2 if voronoi else 0) | (4 if no_shortcut else 0) | (8 if classical else 0)
    h1 |= (16 if count_both else 0) | (kind << 5)
    h2 = (1 if cover else 0) | (tol << 1) | (16 if ext else 0)
    return bytes([h0, h1, h2])


def p_uniform(x, y):
    return bytes([0]) + frac(x) + frac(y)


def p_cocircular(k, flip=0):
    return bytes([5, (k & 7) | (flip << 3)])


def p_collinear(t, eps_code):
    return bytes([4]) + frac(t) + bytes([eps_code])


def p_dup(eps_code=0):
    return bytes([3, eps_code, eps_code])


def p_edge(edge, t):
    return bytes([2, edge]) + frac(t) + bytes([1])


def r_frac(f):  # radius mode 8: 0.05 + f * 1.5
    return bytes([8]) + frac(f)


def r_touch():
    return bytes([3, 0])


def r_nested(f):
    return bytes([4]) + frac(f)


def circle(pt, rad):
    return bytes([0]) + pt + rad


OP_POLYGON = bytes([3])


def polygon_box(pt, w, h, slant=False):
    return OP_POLYGON + bytes([2 | (8 if slant else 0) | (1 << 4)]) + pt + w + h + (frac(0.5) if slant else b"")


def polygon_round(n, pt, rad):
    return OP_POLYGON + bytes([0 | ((n - 3) << 4)]) + pt + rad + frac(0.1) + b"".join(frac(0.3) for _ in range(n))


# extended shapes (header ext=True): walls and the non-convex dart (fuzz_api.c, gen_extended)
HW = {0.005: 0, 0.05: 1, 0.1: 2, 0.15: 3, 0.3: 7}


def wall_at(pt, half_len, angle, hw=0.1, round_ends=False):  # angle: a fraction of a turn
    return OP_POLYGON + bytes([(1 if round_ends else 0) | 4]) + pt + half_len + frac(angle) + bytes([HW[hw]])


def wall_axis(pt, half_len, quarter, hw=0.1, round_ends=False):
    return OP_POLYGON + bytes([(1 if round_ends else 0) | 4 | 8 | (quarter << 4)]) + pt + half_len + bytes([HW[hw]])


def wall_between(a, b, hw=0.1, round_ends=False):
    return OP_POLYGON + bytes([2 | 4 | (8 if round_ends else 0)]) + a + b + bytes([HW[hw]])


def dart(pt, rad, angle, depth):
    return OP_POLYGON + bytes([3 | 4]) + pt + rad + frac(angle) + frac(depth)


BUILD = bytes([5])


def query(a, b):
    return bytes([6 | 0x40]) + a + b


def remove(k):
    return bytes([4, k])


seeds = {
    "one_circle": header() + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5) + circle(p_uniform(0.5, 0.5), r_frac(0.5)) + BUILD,
    "two_circles_update": header(ws=1) + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5)
    + circle(p_uniform(0.3, 0.5), r_frac(0.6)) + BUILD + circle(p_uniform(0.7, 0.45), r_frac(0.6)) + remove(0)
    + polygon_box(p_uniform(0.5, 0.5), r_frac(0.2), r_frac(0.3), slant=True),
    "voronoi_merge": header(ws=1, voronoi=True) + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5)
    + circle(p_uniform(0.4, 0.5), r_frac(0.6)) + circle(p_uniform(0.45, 0.55), r_frac(0.6)) + BUILD
    + circle(p_uniform(0.5, 0.4), r_touch()) + query(p_uniform(0.1, 0.1), p_uniform(0.9, 0.9)),
    "cocircular": header(ws=5) + p_uniform(0.02, 0.02) + p_uniform(0.98, 0.98)
    + b"".join(circle(p_cocircular(k, k & 1), r_frac(0.05)) for k in range(8)) + BUILD,
    "collinear": header(ws=1, saf=2) + p_uniform(0.5, 0.02) + p_uniform(0.5, 0.98)
    + circle(p_uniform(0.2, 0.5), r_frac(0.1)) + circle(p_uniform(0.4, 0.5), r_frac(0.1))
    + circle(p_collinear(0.75, 3), r_frac(0.1)) + circle(p_collinear(0.9, 4), r_frac(0.1)) + BUILD,
    "nested_dup": header(ws=0, rad=1) + p_uniform(0.05, 0.05) + p_uniform(0.95, 0.95)
    + circle(p_uniform(0.5, 0.5), r_frac(0.8)) + circle(p_dup(0), r_nested(0.5)) + circle(p_dup(1), r_nested(0.9))
    + BUILD + remove(0) + remove(0),
    "polygon_margin": header(ws=5, saf=3) + p_uniform(0.36, 0.5) + p_uniform(0.78, 0.5)
    + polygon_box(p_uniform(0.5, 0.5), r_frac(0.2), r_frac(0.05), slant=True) + BUILD
    + bytes([0xc6 | 0x40]) + p_uniform(0.5, 0.5) + frac(0.25) + frac(0.5) + bytes([0, 0]) + p_uniform(0.9, 0.5),
    "edge_queries": header(ws=1) + p_edge(1, 0.3) + p_edge(1, 0.6) + circle(p_edge(1, 0.5), r_frac(0.1)) + BUILD
    + query(p_edge(0, 0.1), p_edge(3, 0.9)),
    "coord_max": header(ws=3, rad=2) + p_uniform(0.1, 0.1) + p_uniform(0.9, 0.9)
    + circle(p_uniform(0.5, 0.5), r_frac(0.01)) + circle(bytes([7, 3]) + frac(0.01) + frac(0.01), r_frac(0.02))
    + BUILD,
    "polygons": header(ws=1, classical=True) + p_uniform(0.02, 0.5) + p_uniform(0.98, 0.5)
    + polygon_round(6, p_uniform(0.3, 0.5), r_frac(0.5)) + polygon_round(3, p_uniform(0.6, 0.4), r_frac(0.3))
    + BUILD + polygon_round(5, p_uniform(0.8, 0.6), r_frac(0.2)) + remove(1),
    "extreme_ids": header() + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5) + circle(p_uniform(0.5, 0.5), r_frac(0.2))
    + bytes([7, 0]) + p_uniform(0.2, 0.2) + r_frac(0.1) + bytes([7, 1]) + p_uniform(0.8, 0.2) + r_frac(0.1)
    + bytes([7, 4]) + p_uniform(0.5, 0.8) + r_frac(0.1) + BUILD + remove(1),
}

# the same maps with the other path kinds (the shortest path, its options, the roadmap path by opts.path)
def remodel(data, cover=True, tol=0, ext=False):
    return data[:2] + bytes([(1 if cover else 0) | (tol << 1) | (16 if ext else 0)]) + data[3:]


def rekind(data, kind, alt=False, count_both=False):
    h1 = (data[1] & ~(4 | 16 | 0xe0)) | (4 if alt else 0) | (16 if count_both else 0) | (kind << 5)
    return data[:1] + bytes([h1]) + data[2:]


seeds.update({
    "shortest_one_circle": rekind(seeds["one_circle"], K_SHORTEST),
    "shortest_two_circles_update": rekind(seeds["two_circles_update"], K_SHORTEST, count_both=True),
    "shortest_voronoi_merge": rekind(seeds["voronoi_merge"], K_SHORTEST),
    "shortest_cocircular": rekind(seeds["cocircular"], K_SHORTEST_DEV),
    "shortest_collinear": rekind(seeds["collinear"], K_SHORTEST_CLEAR),
    "shortest_polygon_margin": rekind(seeds["polygon_margin"], K_SHORTEST),
    "shortest_coord_max": rekind(seeds["coord_max"], K_SHORTEST_REL),
    "shortest_polygons": rekind(seeds["polygons"], K_SHORTEST_CLEAR, alt=True),
    "shortest_no_shortcut": rekind(seeds["nested_dup"], K_SHORTEST, alt=True),
    "roadmap_by_path": rekind(seeds["edge_queries"], K_ROADMAP),
})

# the cover model (power mode's default) and the extended shapes
seeds.update({
    "cover_two_circles_update": remodel(seeds["two_circles_update"]),
    "cover_polygon_margin": remodel(seeds["polygon_margin"], tol=2),
    "cover_polygons": remodel(seeds["polygons"], tol=5),
    "cover_walls": header(ws=1, cover=True, ext=True) + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5)
    + wall_axis(p_uniform(0.5, 0.2), r_frac(0.05), 1, hw=0.15) + wall_between(p_uniform(0.2, 0.8), p_uniform(0.8, 0.7))
    + BUILD + wall_at(p_uniform(0.3, 0.5), r_frac(0.03), 0.1, hw=0.05, round_ends=True) + remove(0)
    + query(p_uniform(0.1, 0.1), p_uniform(0.9, 0.9)),
    "cover_corridor": header(ws=1, rad=0, cover=True, tol=1, ext=True) + p_uniform(0.1, 0.5) + p_uniform(0.9, 0.5)
    + wall_between(p_uniform(0.5, 0.05), p_uniform(0.5, 0.45), hw=0.15)
    + wall_between(p_uniform(0.5, 0.55), p_uniform(0.5, 0.95), hw=0.15, round_ends=True) + BUILD
    + circle(p_uniform(0.5, 0.5), r_frac(0.02)) + remove(2),
    "cover_shortest_walls": rekind(header(ws=5, cover=True, tol=4, ext=True) + p_uniform(0.1, 0.1) + p_uniform(0.9, 0.9)
                                   + wall_at(p_uniform(0.5, 0.5), r_frac(0.1), 0.125, hw=0.05)
                                   + polygon_box(p_uniform(0.3, 0.7), r_frac(0.2), r_frac(0.05)) + BUILD
                                   + wall_axis(p_uniform(0.7, 0.3), r_frac(0.05), 0, hw=0.005, round_ends=True),
                                   K_SHORTEST),
    "circumscribed_walls": header(ws=1, ext=True) + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5)
    + wall_axis(p_uniform(0.5, 0.5), r_frac(0.08), 1, hw=0.1) + BUILD
    + wall_at(p_uniform(0.2, 0.3), r_frac(0.05), 0.3, hw=0.3, round_ends=True),
    "voronoi_walls": header(ws=1, voronoi=True, cover=True, ext=True) + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5)
    + wall_axis(p_uniform(0.5, 0.5), r_frac(0.08), 1, hw=0.1) + BUILD
    + wall_between(p_uniform(0.2, 0.2), p_uniform(0.3, 0.8), hw=0.05),
    "nonconvex": header(ws=0, cover=True, ext=True) + p_uniform(0.05, 0.5) + p_uniform(0.95, 0.5)
    + dart(p_uniform(0.5, 0.5), r_frac(0.5), 0.2, 0.5) + circle(p_uniform(0.5, 0.8), r_frac(0.1)) + BUILD,
})

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
