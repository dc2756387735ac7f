#!/usr/bin/env python3
"""vp_client.py — an example Python client of vp_daemon over LCM.

Reads a voroplan-scenario/1 file (docs/scenario.md), sends its known obstacles as a map_t on
<prefix>MAP and a plan_request_t (start, goal) on <prefix>PLAN_REQUEST, waits for the path_t that
answers the request on <prefix>PATH and prints it.

The message classes are the ones lcm-gen -p makes from lcmtypes/ (the Python package `voroplan`,
installed into /usr/lib/python3/dist-packages by the Debian package; in a build tree it is
build/<preset>/lcmtypes/python: PYTHONPATH=build/host/lcmtypes/python). They need only the standard
library. Debian 12 has no Python binding of LCM (python3-lcm), so the transport is here too: LCM's
UDP multicast protocol (udpm://GROUP:PORT?ttl=N), small and fragmented messages, in the standard
library's socket module.

usage: vp_client.py SCENARIO.json [--lcm-url URL] [--prefix P] [--diagram power|voronoi]
                    [--timeout SECONDS] [--request-id N] [--json]
Exit: 0 a path, 3 no path, 2 invalid input (file, command line, or the daemon says invalid),
      4 capacity, 1 error or timeout (no daemon answered).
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


def load_scenario(path):
    """The parts a map_t and a plan_request_t need. The daemon validates the rest (radius, polygon
    convexity, duplicate ids ...) and answers with a path_t of STATUS_INVALID and a reason."""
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
    sc = {
        "ws_min": point(field(ws, "min", path + ": workspace"), path + ": workspace.min"),
        "ws_max": point(field(ws, "max", path + ": workspace"), path + ": workspace.max"),
        "robot_radius": number(field(robot, "radius", path + ": robot"), path + ": robot.radius"),
        "safety": number(robot.get("safety", 0.0), path + ": robot.safety"),
        "start": point(field(doc, "start", path), path + ": start"),
        "goal": point(field(doc, "goal", path), path + ": goal"),
        "obstacles": [],
    }
    obs = field(doc, "obstacles", path)
    if not isinstance(obs, list):
        raise InputError("%s: obstacles is not an array" % path)
    for k, o in enumerate(obs):
        where = "%s: obstacles[%d]" % (path, k)
        oid = field(o, "id", where)
        if isinstance(oid, bool) or not isinstance(oid, int) or not -2**31 <= oid < 2**31:
            raise InputError("%s.id: expected a 32-bit integer" % where)
        m = voroplan.obstacle_t()
        m.id = oid
        if "circle" in o:
            c = o["circle"]
            m.shape = voroplan.obstacle_t.SHAPE_CIRCLE
            m.center = point(field(c, "center", where + ".circle"), where + ".circle.center")
            m.radius = number(field(c, "radius", where + ".circle"), where + ".circle.radius")
            m.n_vertices = 0
            m.vertices = []
        elif "polygon" in o:
            vs = o["polygon"]
            if not isinstance(vs, list):
                raise InputError("%s.polygon: expected an array of [x, y]" % where)
            m.shape = voroplan.obstacle_t.SHAPE_POLYGON
            m.center = [0.0, 0.0]
            m.radius = 0.0
            m.vertices = [point(v, "%s.polygon[%d]" % (where, j)) for j, v in enumerate(vs)]
            m.n_vertices = len(m.vertices)
        elif "segment" in o:
            g = o["segment"]
            ends = g.get("ends", "flat") if isinstance(g, dict) else None
            if ends not in ("flat", "round"):
                raise InputError("%s.segment: expected an object, ends \"flat\" or \"round\"" % where)
            m.shape = (voroplan.obstacle_t.SHAPE_CAPSULE if ends == "round"
                       else voroplan.obstacle_t.SHAPE_SEGMENT)
            m.center = [0.0, 0.0]
            m.radius = number(field(g, "thickness", where + ".segment"), where + ".segment.thickness") / 2.0
            m.vertices = [point(field(g, k, where + ".segment"), "%s.segment.%s" % (where, k)) for k in ("from", "to")]
            m.n_vertices = 2
        else:
            raise InputError("%s: neither \"circle\", \"polygon\" nor \"segment\"" % where)
        sc["obstacles"].append(m)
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
    sc = load_scenario(a.scenario)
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
                voroplan.status_t.decode(msg[1])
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
