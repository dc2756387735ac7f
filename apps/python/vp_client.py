#!/usr/bin/env python3
"""vp_client.py — an example Python client of vp_daemon over LCM.

Reads a voroplan-scenario/1 file (docs/scenario.md), sends its known obstacles as a map_t on
<prefix>MAP and a plan_request_t (start, goal) on <prefix>PLAN_REQUEST, waits for the path_t that
answers the request on <prefix>PATH and prints it. The map holds what vp_plan plans on for the same
file (a non-convex polygon as its convex pieces, a wall whole or as its rectangle and end discs,
depending on the file's model.obstacles and --diagram), so the daemon's path is vp_plan's; map_t
carries no model: run vp_daemon with the file's --model (and --tolerance), as for vp_fake_sensor.

The message classes are the ones lcm-gen -p makes from lcmtypes/ (the Python package `voroplan`,
installed into /usr/lib/python3/dist-packages by the Debian package; in a build tree it is
build/<preset>/lcmtypes/python: PYTHONPATH=build/host/lcmtypes/python). They need only the standard
library. Debian 12 has no Python binding of LCM (python3-lcm), so the transport is here too: LCM's
UDP multicast protocol (udpm://GROUP:PORT?ttl=N), small and fragmented messages, in the standard
library's socket module.

usage: vp_client.py SCENARIO.json [--lcm-url URL] [--prefix P] [--diagram power|voronoi]
                    [--timeout SECONDS] [--request-id N] [--json]
Exit: 0 a path, 3 no path, 2 invalid input (file, command line, or the daemon says invalid or
      rejects the map), 4 capacity, 1 error or timeout (no daemon answered).
"""

import argparse
import json
import math
import os
import select
import socket
import random
import struct
import sys
import time

try:
    import voroplan
except ImportError:
    sys.stderr.write("vp_client.py: the Python message classes (package voroplan) are not on the path: "
                     "install the voroplan package, or set PYTHONPATH=<build>/lcmtypes/python\n")
    sys.exit(1)

DEFAULT_URL = "udpm://239.255.76.67:7667?ttl=0"
MAGIC_SHORT = 0x4C433032  # "LC02"
MAGIC_FRAG = 0x4C433033   # "LC03"
SHORT_MAX = 65499         # largest datagram LCM sends unfragmented
FRAG_PAYLOAD = 65423      # payload bytes per fragment (datagram = 20-byte header + channel + data)
MAX_MESSAGE = 1 << 26     # refuse to reassemble anything larger (64 MiB)


class InputError(Exception):
    """A bad scenario file or command line: the message names what is wrong."""


# ---- LCM UDP multicast transport -----------------------------------------------------------------

def parse_url(url):
    """udpm://GROUP:PORT?ttl=N -> (group, port, ttl)."""
    if not url.startswith("udpm://"):
        raise InputError("--lcm-url %r: only udpm:// URLs are supported" % url)
    rest = url[len("udpm://"):]
    query = ""
    if "?" in rest:
        rest, query = rest.split("?", 1)
    group, port = rest, 7667
    if ":" in rest:
        group, p = rest.rsplit(":", 1)
        try:
            port = int(p)
        except ValueError:
            raise InputError("--lcm-url %r: port %r is not a number" % (url, p))
    if not 1 <= port <= 65535:
        raise InputError("--lcm-url %r: port %d outside 1..65535" % (url, port))
    try:
        first = int(socket.inet_aton(group)[0])
    except OSError:
        raise InputError("--lcm-url %r: %r is not an IPv4 address" % (url, group))
    if not 224 <= first <= 239:
        raise InputError("--lcm-url %r: %s is not a multicast group" % (url, group))
    ttl = 0
    for kv in filter(None, query.split("&")):
        k, _, v = kv.partition("=")
        if k == "ttl":
            try:
                ttl = int(v)
            except ValueError:
                raise InputError("--lcm-url %r: ttl %r is not a number" % (url, v))
            if not 0 <= ttl <= 255:
                raise InputError("--lcm-url %r: ttl %d outside 0..255" % (url, ttl))
        # other options (recv_buf_size ...) do not change the wire format: ignored
    return group, port, ttl


class Udpm:
    """Publish and receive LCM messages on one multicast group and port."""

    def __init__(self, url):
        self.group, self.port, ttl = parse_url(url)
        self.seq = 0
        self.partial = {}  # (sender, seqno) -> [channel, size, bytearray, fragments left]
        self.rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
        self.rx.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        if hasattr(socket, "SO_REUSEPORT"):
            self.rx.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
        self.rx.bind(("", self.port))
        mreq = struct.pack("4s4s", socket.inet_aton(self.group), socket.inet_aton("0.0.0.0"))
        self.rx.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, mreq)
        self.tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
        self.tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, ttl)
        self.tx.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)

    def publish(self, channel, payload):
        ch = channel.encode("ascii") + b"\0"
        dest = (self.group, self.port)
        seq = self.seq
        self.seq = (self.seq + 1) & 0xFFFFFFFF
        if 8 + len(ch) + len(payload) <= SHORT_MAX:
            self.tx.sendto(struct.pack(">II", MAGIC_SHORT, seq) + ch + payload, dest)
            return
        first = FRAG_PAYLOAD - len(ch)
        n = 1 + (len(payload) - first + FRAG_PAYLOAD - 1) // FRAG_PAYLOAD
        if n > 65535:
            raise InputError("message on %s too large for LCM (%d bytes)" % (channel, len(payload)))
        off = 0
        for i in range(n):
            size = first if i == 0 else FRAG_PAYLOAD
            hdr = struct.pack(">IIIIHH", MAGIC_FRAG, seq, len(payload), off, i, n)
            self.tx.sendto(hdr + (ch if i == 0 else b"") + payload[off:off + size], dest)
            off += size

    def receive(self, timeout):
        """One whole message (channel, payload) within `timeout` seconds, or None."""
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            r, _, _ = select.select([self.rx], [], [], left)
            if not r:
                return None
            data, sender = self.rx.recvfrom(65536)
            msg = self._datagram(data, sender)
            if msg is not None:
                return msg

    def _datagram(self, data, sender):
        if len(data) < 8:
            return None
        magic, seq = struct.unpack_from(">II", data)
        if magic == MAGIC_SHORT:
            end = data.find(b"\0", 8)
            if end < 0:
                return None
            return data[8:end].decode("ascii", "replace"), data[end + 1:]
        if magic != MAGIC_FRAG or len(data) < 20:
            return None
        _, _, size, off, i, n = struct.unpack_from(">IIIIHH", data)
        body = data[20:]
        key = (sender, seq)
        if i == 0:
            end = body.find(b"\0")
            if end < 0 or size > MAX_MESSAGE or n == 0:
                return None
            self.partial[key] = [body[:end].decode("ascii", "replace"), size, bytearray(size), n]
            body = body[end + 1:]
            if len(self.partial) > 16:  # lost fragments: forget the oldest
                self.partial.pop(next(iter(self.partial)))
        part = self.partial.get(key)
        if part is None or off + len(body) > part[1]:
            return None
        part[2][off:off + len(body)] = body
        part[3] -= 1
        if part[3] > 0:
            return None
        del self.partial[key]
        return part[0], bytes(part[2])


# ---- the scenario file ---------------------------------------------------------------------------
# The map is what vp_plan gives its planner for the same file (apps/common/vp_scenario.c, the
# pieces; vp_scenario_planner_obstacle, the walls), so that the daemon plans vp_plan's path:
#   - a convex polygon (the library's strict-convexity test, in doubles) is sent whole; a simple
#     non-convex one is cut into the same convex pieces (ear clipping, then Hertel-Mehlhorn merges,
#     every decision the exact orientation test on the planner's grid), in the same order;
#   - a wall is sent whole (SHAPE_SEGMENT / SHAPE_CAPSULE) in the cover model of power mode; in the
#     circumscribed model and in voronoi mode it is its rectangle (and, round ends, the two end discs);
#   - the pieces after the first of an obstacle get the ids vp_plan gives them: counting up from the
#     largest id of the file (known and unknown obstacles), or down from the smallest.
# The model is the file's model.obstacles (cover when absent), as vp_plan and vp_fake_sensor take it;
# map_t carries none, so the daemon must run with the same --model and --tolerance.
# These constants are the host build's (apps/common/vp_host_config.h, lib/include/voroplan/vp_config.h).

GRID_BITS = 16            # VP_GRID_BITS: the planner's grid is 2^-16 m
COORD_MAX = 30000.0       # VP_COORD_MAX: coordinates within +-30000 m
MAX_POLY_VERTS = 16       # VP_MAX_POLY_VERTS
PIECES_MAX = MAX_POLY_VERTS + 2


def number(v, where):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InputError("%s: expected a finite number, got %s" % (where, json.dumps(v)))
    return float(v)


def point(v, where):
    if not isinstance(v, list) or len(v) != 2:
        raise InputError("%s: expected [x, y]" % where)
    return [number(v[0], where + "[0]"), number(v[1], where + "[1]")]


def field(obj, key, where):
    if not isinstance(obj, dict) or key not in obj:
        raise InputError("%s: missing \"%s\"" % (where, key))
    return obj[key]


def grid(v, where):
    """vp_grid_from_real: round(v * 2^GRID_BITS), ties toward +infinity, exactly."""
    if abs(v) > COORD_MAX:
        raise InputError("%s: beyond the planner's coordinate range" % where)
    x = v * float(1 << GRID_BITS)  # a power of two: exact
    f = float(math.floor(x))
    if x - f >= 0.5:
        f += 1.0
    return int(f)


def orient(a, b, c):
    """vp_orient: the sign of (b - a) x (c - a) on grid points (Python integers: exact)."""
    s = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (s > 0) - (s < 0)


def polygon_ok(v):
    """The library's check_polygon (lib/src/vp_circles.c) in the same double arithmetic: 'ok',
    'range' or 'invalid' (not strictly convex, or a star)."""
    n = len(v)
    if n < 3 or n > MAX_POLY_VERTS:
        return "invalid"
    if any(abs(q[0]) > COORD_MAX or abs(q[1]) > COORD_MAX for q in v):
        return "range"
    sign = 0
    for i in range(n):
        a, b, c = v[i], v[(i + 1) % n], v[(i + 2) % n]
        t = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        s = (t > 0.0) - (t < 0.0)
        if s == 0 or (sign != 0 and s != sign):
            return "invalid"
        sign = s
    for i in range(n):
        a, b = v[i], v[(i + 1) % n]
        for j in range(n):
            if j == i or j == (i + 1) % n:
                continue
            side = (b[0] - a[0]) * (v[j][1] - a[1]) - (b[1] - a[1]) * (v[j][0] - a[0])
            if not (side > 0.0 if sign > 0 else side < 0.0):
                return "invalid"
    return "ok"


def segments_meet(a, b, p, q):
    def on(a, b, p):
        return min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])
    o1, o2, o3, o4 = orient(a, b, p), orient(a, b, q), orient(p, q, a), orient(p, q, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return ((o1 == 0 and on(a, b, p)) or (o2 == 0 and on(a, b, q)) or
            (o3 == 0 and on(p, q, a)) or (o4 == 0 and on(p, q, b)))


def convex_pieces(v, where):
    """A simple non-convex polygon cut into convex pieces as vp_scenario.c's decompose_polygon does
    (same pieces, same vertex order, same piece order): lists of vertices."""
    n = len(v)
    g = [(grid(q[0], where), grid(q[1], where)) for q in v]
    for i in range(n):
        for j in range(i + 1, n):
            if g[i] == g[j]:
                raise InputError("%s: vertices %d and %d are the same point (on the planner's grid)" % (where, i, j))
    for i in range(n):
        if orient(g[(i + n - 1) % n], g[i], g[(i + 1) % n]) == 0:
            raise InputError("%s: vertices %d, %d, %d lie on one line (a non-convex polygon may not have three "
                             "consecutive vertices on a line)" % (where, (i + n - 1) % n, i, (i + 1) % n))
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue
            if segments_meet(g[i], g[(i + 1) % n], g[j], g[(j + 1) % n]):
                raise InputError("%s: not a simple polygon: edges %d-%d and %d-%d cross or touch"
                                 % (where, i, (i + 1) % n, j, (j + 1) % n))
    low = 0
    for i in range(1, n):
        if g[i][1] < g[low][1] or (g[i][1] == g[low][1] and g[i][0] < g[low][0]):
            low = i
    ccw = orient(g[(low + n - 1) % n], g[low], g[(low + 1) % n]) > 0
    ring = list(range(n)) if ccw else list(range(n - 1, -1, -1))
    pieces = []
    for _ in range(n):  # ear clipping: one ear per pass
        nl = len(ring)
        if nl <= 3:
            break
        ear = -1
        for k in range(nl):
            p, w0, q = ring[(k + nl - 1) % nl], ring[k], ring[(k + 1) % nl]
            if orient(g[p], g[w0], g[q]) <= 0:
                continue
            empty = True
            for w in ring:
                if w in (p, w0, q):
                    continue
                if orient(g[p], g[w0], g[w]) >= 0 and orient(g[w0], g[q], g[w]) >= 0 and orient(g[q], g[p], g[w]) >= 0:
                    empty = False
                    break
            if empty:
                ear = k
                break
        if ear < 0:
            raise InputError("%s: could not be cut into convex pieces (no ear found)" % where)
        pieces.append([ring[(ear + nl - 1) % nl], ring[ear], ring[(ear + 1) % nl]])
        del ring[ear]
    if len(ring) != 3 or orient(g[ring[0]], g[ring[1]], g[ring[2]]) <= 0:
        raise InputError("%s: could not be cut into convex pieces (a degenerate triangle is left)" % where)
    pieces.append(list(ring))
    for _ in range(PIECES_MAX):  # Hertel-Mehlhorn: merge across a common edge while strictly convex
        merged = False
        for a in range(len(pieces)):
            for bb in range(a + 1, len(pieces)):
                pa, pb = pieces[a], pieces[bb]
                for i in range(len(pa)):
                    u, w = pa[i], pa[(i + 1) % len(pa)]
                    for j in range(len(pb)):
                        if pb[j] != w or pb[(j + 1) % len(pb)] != u or len(pa) + len(pb) - 2 > MAX_POLY_VERTS:
                            continue
                        m = [pa[(i + 1 + k) % len(pa)] for k in range(len(pa))]
                        m += [pb[(j + k) % len(pb)] for k in range(2, len(pb))]
                        if all(orient(g[m[(k + len(m) - 1) % len(m)]], g[m[k]], g[m[(k + 1) % len(m)]]) > 0
                               for k in range(len(m))):
                            pieces[a] = m
                            del pieces[bb]
                            merged = True
                            break
                    if merged:
                        break
                if merged:
                    break
            if merged:
                break
        if not merged:
            break
    out = []
    for k, pc in enumerate(pieces):
        verts = [v[i] for i in pc]
        if polygon_ok(verts) != "ok":
            raise InputError("%s: its convex piece %d (of %d) is rejected by the planner (vertices too close to a "
                             "line for its numbers)" % (where, k, len(pieces)))
        out.append(verts)
    return out


def obstacle_id(o, where):
    oid = field(o, "id", where)
    if (isinstance(oid, bool) or not isinstance(oid, (int, float)) or
            (isinstance(oid, float) and not oid.is_integer()) or not -2**31 <= oid < 2**31):
        raise InputError("%s.id: expected an integer in the 32-bit range" % where)
    return int(oid)


def msg_circle(oid, c, r):
    m = voroplan.obstacle_t()
    m.id, m.shape = oid, voroplan.obstacle_t.SHAPE_CIRCLE
    m.center, m.radius, m.n_vertices, m.vertices = list(c), r, 0, []
    return m


def msg_polygon(oid, verts):
    m = voroplan.obstacle_t()
    m.id, m.shape = oid, voroplan.obstacle_t.SHAPE_POLYGON
    m.center, m.radius = [0.0, 0.0], 0.0
    m.vertices = [list(q) for q in verts]
    m.n_vertices = len(m.vertices)
    return m


def obstacle_pieces(o, where):
    """One obstacle of the file -> (its kind, its pieces as obstacle_t with the file's id, and for a
    wall the whole wall as obstacle_t)."""
    if not isinstance(o, dict):
        raise InputError("%s: expected an object" % where)
    oid = obstacle_id(o, where)
    shapes = [k for k in ("circle", "polygon", "segment") if k in o]
    if len(shapes) != 1:
        raise InputError("%s: needs exactly one of \"circle\", \"polygon\", \"segment\"" % where)
    if "circle" in o:
        c = o["circle"]
        center = point(field(c, "center", where + ".circle"), where + ".circle.center")
        r = number(field(c, "radius", where + ".circle"), where + ".circle.radius")
        if not 0.0 < r <= COORD_MAX or abs(center[0]) > COORD_MAX or abs(center[1]) > COORD_MAX:
            raise InputError("%s.circle: radius must be > 0, and the circle within the planner's range" % where)
        return "circle", [msg_circle(oid, center, r)], None
    if "polygon" in o:
        vs = o["polygon"]
        w = where + ".polygon"
        if not isinstance(vs, list):
            raise InputError("%s: expected an array of [x, y]" % w)
        if len(vs) < 3 or len(vs) > MAX_POLY_VERTS:
            raise InputError("%s: needs 3..%d vertices (got %d)" % (w, MAX_POLY_VERTS, len(vs)))
        verts = [point(q, "%s[%d]" % (w, j)) for j, q in enumerate(vs)]
        st = polygon_ok(verts)
        if st == "ok":
            return "polygon", [msg_polygon(oid, verts)], None
        if st == "range":
            raise InputError("%s: beyond the planner's coordinate range" % w)
        g = [(grid(q[0], w), grid(q[1], w)) for q in verts]
        k = 1
        while k < len(g) and g[k] == g[0]:
            k += 1
        if all(orient(g[0], g[k], q) == 0 for q in g[1:]) if k < len(g) else True:
            raise InputError("%s: zero area: all %d vertices lie on one line" % (w, len(g)))
        return "nonconvex", [msg_polygon(oid, p) for p in convex_pieces(verts, w)], None
    g = o["segment"]
    w = where + ".segment"
    ends = g.get("ends", "flat") if isinstance(g, dict) else None
    if ends not in ("flat", "round"):
        raise InputError("%s: expected an object, ends \"flat\" or \"round\"" % w)
    a = point(field(g, "from", w), w + ".from")
    b = point(field(g, "to", w), w + ".to")
    t = number(field(g, "thickness", w), w + ".thickness")
    if not 0.0 < t <= COORD_MAX:
        raise InputError("%s.thickness: must be > 0 and at most %g" % (w, COORD_MAX))
    if a == b:
        raise InputError("%s: \"from\" and \"to\" are the same point" % w)
    if max(abs(a[0]), abs(a[1]), abs(b[0]), abs(b[1])) > COORD_MAX:
        raise InputError("%s: beyond the planner's coordinate range" % w)
    r = t * 0.5
    whole = voroplan.obstacle_t()
    whole.id = oid
    whole.shape = voroplan.obstacle_t.SHAPE_CAPSULE if ends == "round" else voroplan.obstacle_t.SHAPE_SEGMENT
    whole.center, whole.radius = [0.0, 0.0], r
    whole.vertices, whole.n_vertices = [a, b], 2
    # its rectangle, as vp_segment_polygon computes it (the same double operations, in order)
    ex, ey = b[0] - a[0], b[1] - a[1]
    ln = math.sqrt(ex * ex + ey * ey)
    wx, wy = -ey / ln * r, ex / ln * r
    rect = [[a[0] + wx, a[1] + wy], [b[0] + wx, b[1] + wy], [b[0] - wx, b[1] - wy], [a[0] - wx, a[1] - wy]]
    st = polygon_ok(rect)
    if st != "ok":
        raise InputError("%s: %s" % (w, "beyond the planner's coordinate range" if st == "range" else
                                     "too thin for the planner's numbers: its rectangle is not a valid polygon"))
    pieces = [msg_polygon(oid, rect)]
    if ends == "round":
        pieces += [msg_circle(oid, a, r), msg_circle(oid, b, r)]
    return ("capsule" if ends == "round" else "segment"), pieces, whole


def load_scenario(path, diagram):
    """The map_t's obstacles and the plan_request_t's start and goal from a scenario file, as vp_plan
    gives them to its planner (above). The daemon validates the rest (start and goal, capacity ...)
    and answers with a path_t of STATUS_INVALID and a reason."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise InputError("%s: cannot read: %s" % (path, e.strerror))
    except ValueError as e:
        raise InputError("%s: not JSON: %s" % (path, e))
    if not isinstance(doc, dict):
        raise InputError("%s: the root is not an object" % path)
    if field(doc, "format", path) != "voroplan-scenario/1":
        raise InputError("%s: format is not \"voroplan-scenario/1\"" % path)
    ws = field(doc, "workspace", path)
    robot = field(doc, "robot", path)
    model = doc.get("model", {})
    if not isinstance(model, dict) or model.get("obstacles", "cover") not in ("cover", "circumscribed"):
        raise InputError("%s: model.obstacles: must be \"cover\" or \"circumscribed\"" % path)
    tol = number(model.get("tolerance", 0.05), path + ": model.tolerance")
    if not 0.0 < tol <= COORD_MAX:
        raise InputError("%s: model.tolerance: must be > 0 and at most %g (got %g)" % (path, COORD_MAX, tol))
    sc = {
        "ws_min": point(field(ws, "min", path + ": workspace"), path + ": workspace.min"),
        "ws_max": point(field(ws, "max", path + ": workspace"), path + ": workspace.max"),
        "robot_radius": number(field(robot, "radius", path + ": robot"), path + ": robot.radius"),
        "safety": number(robot.get("safety", 0.0), path + ": robot.safety"),
        "start": point(field(doc, "start", path), path + ": start"),
        "goal": point(field(doc, "goal", path), path + ": goal"),
        "model": model.get("obstacles", "cover"),
        "obstacles": [],
    }
    whole_walls = diagram == "power" and sc["model"] == "cover"
    pieces = []  # (known?, file id, piece index, obstacle_t or None when not sent)
    file_ids = {}
    for key in ("obstacles", "unknown"):
        obs = doc.get(key, [])  # both optional, as in vp_plan
        if not isinstance(obs, list):
            raise InputError("%s: %s is not an array" % (path, key))
        for k, o in enumerate(obs):
            where = "%s: %s[%d]" % (path, key, k)
            kind, ps, whole = obstacle_pieces(o, where)
            oid = ps[0].id
            if oid in file_ids:
                raise InputError("%s.id: duplicate id %d (already used by %s)" % (where, oid, file_ids[oid]))
            file_ids[oid] = "%s[%d]" % (key, k)
            for i, m in enumerate(ps):
                if key == "unknown":
                    m = None  # not in the map: only its pieces' ids count
                elif whole is not None and whole_walls:
                    m = whole if i == 0 else None
                pieces.append((i, m))
    # the ids of the pieces after the first (vp_scenario.c assign_piece_ids)
    extra = sum(1 for i, _ in pieces if i != 0)
    if extra:
        lo, hi = min(file_ids), max(file_ids)
        if hi + extra < 2**31:
            nxt, step = hi + 1, 1
        elif lo - extra >= -2**31:
            nxt, step = lo - 1, -1
        else:
            raise InputError("%s: obstacles: no free ids left for the %d extra convex pieces" % (path, extra))
        for i, m in pieces:
            if i != 0:
                if m is not None:
                    m.id = nxt
                nxt += step
    sc["obstacles"] = [m for _, m in pieces if m is not None]
    return sc


# ---- the exchange --------------------------------------------------------------------------------

def main(argv):
    ap = argparse.ArgumentParser(prog="vp_client.py", description=__doc__.split("\n\n")[1])
    ap.add_argument("scenario")
    ap.add_argument("--lcm-url", default=os.environ.get("LCM_DEFAULT_URL") or DEFAULT_URL)
    ap.add_argument("--prefix", default="VOROPLAN_")
    ap.add_argument("--diagram", choices=["power", "voronoi"], default="power")
    ap.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for the daemon (default 10)")
    ap.add_argument("--request-id", type=int, default=1)
    ap.add_argument("--json", action="store_true", help="print the path as one JSON object")
    a = ap.parse_args(argv)
    if not 0 < a.timeout <= 3600:
        raise InputError("--timeout %g: outside (0, 3600]" % a.timeout)
    if not -2**31 <= a.request_id < 2**31:
        raise InputError("--request-id: not a 32-bit integer")
    sc = load_scenario(a.scenario, a.diagram)
    lcm = Udpm(a.lcm_url)
    ch_map, ch_req = a.prefix + "MAP", a.prefix + "PLAN_REQUEST"
    ch_path, ch_status = a.prefix + "PATH", a.prefix + "STATUS"

    # wait for the daemon's heartbeat: then it is subscribed and the map is not sent into the void
    deadline = time.monotonic() + a.timeout
    while True:
        left = deadline - time.monotonic()
        msg = lcm.receive(left) if left > 0 else None
        if msg is None:
            sys.stderr.write("vp_client.py: no status_t on %s within %g s: is vp_daemon running on %s?\n"
                             % (ch_status, a.timeout, a.lcm_url))
            return 1
        if msg[0] == ch_status:
            try:
                rejected = voroplan.status_t.decode(msg[1]).rejected
                break
            except ValueError:
                continue

    m = voroplan.map_t()
    m.utime = int(time.time() * 1e6)
    # a fresh map number per run: the daemon answers a request only on the map it names
    m.seq = random.SystemRandom().randrange(1, 2**31)
    m.ws_min, m.ws_max = sc["ws_min"], sc["ws_max"]
    m.robot_radius, m.safety = sc["robot_radius"], sc["safety"]
    m.obstacles = sc["obstacles"]
    m.n_obstacles = len(m.obstacles)
    lcm.publish(ch_map, m.encode())

    r = voroplan.plan_request_t()
    r.utime = int(time.time() * 1e6)
    r.request_id = a.request_id
    r.map_seq = m.seq
    r.flags = 0
    r.start, r.goal = sc["start"], sc["goal"]
    r.diagram = (voroplan.plan_request_t.DIAGRAM_VORONOI if a.diagram == "voronoi"
                 else voroplan.plan_request_t.DIAGRAM_POWER)
    lcm.publish(ch_req, r.encode())

    deadline = time.monotonic() + a.timeout
    while True:
        left = deadline - time.monotonic()
        msg = lcm.receive(left) if left > 0 else None
        if msg is None:
            sys.stderr.write("vp_client.py: no path_t for request %d on %s within %g s\n"
                             % (a.request_id, ch_path, a.timeout))
            return 1
        if msg[0] == ch_status:
            # a rejected map is never answered: the daemon's next status_t counts it and says why
            try:
                st = voroplan.status_t.decode(msg[1])
            except ValueError:
                continue
            if st.rejected > rejected and st.last_error.startswith(ch_map + ":"):
                sys.stderr.write("vp_client.py: vp_daemon rejected the map: %s\n" % st.last_error)
                return 2
            rejected = st.rejected
            continue
        if msg[0] != ch_path:
            continue
        try:
            p = voroplan.path_t.decode(msg[1])
        except ValueError:
            continue
        if p.request_id == a.request_id and p.map_seq == m.seq:
            break

    names = {voroplan.path_t.STATUS_OK: "ok", voroplan.path_t.STATUS_NO_PATH: "no_path",
             voroplan.path_t.STATUS_INVALID: "invalid", voroplan.path_t.STATUS_CAPACITY: "capacity",
             voroplan.path_t.STATUS_ERROR: "error"}
    status = names.get(p.status, "error")
    if a.json:
        out = {"status": status, "request_id": p.request_id, "map_seq": p.map_seq,
               "length": p.length, "plan_us": p.plan_us, "path": [list(q) for q in p.points]}
        if p.reason:
            out["reason"] = p.reason
        print(json.dumps(out))
    elif status == "ok":
        print("path: %d points, %.6f m, planned in %.0f us" % (p.n_points, p.length, p.plan_us))
        for q in p.points:
            print("  %.6f %.6f" % (q[0], q[1]))
    else:
        print("path: %s: %s" % (status, p.reason))
    return {"ok": 0, "no_path": 3, "invalid": 2, "capacity": 4}.get(status, 1)


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        sys.stderr.write("vp_client.py: %s\n" % e)
        sys.exit(2)
    except OSError as e:
        sys.stderr.write("vp_client.py: network: %s (a multicast route is needed: see docs/lcm-protocol.md)\n" % e)
        sys.exit(1)
