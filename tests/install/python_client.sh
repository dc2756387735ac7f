#!/bin/sh
# python_client.sh DAEMON VP_PLAN PYDIR SRC WORK URL — integration.python_client: vp_daemon as a real
# process, apps/python/vp_client.py (with the lcm-gen -p classes from PYDIR) sends it maps and plan
# requests; every answer must be vp_plan's for the same scenario (status, exit code, points, length).
# Cases: default.json, narrow_polygons.json (both diagrams: a path, and no path in voronoi),
# far_origin.json, a generated map of 3000 circles (its map_t is ~100 kB: sent in LCM fragments), a
# file without "obstacles", and a start outside the workspace (the daemon's STATUS_INVALID
# relayed, exit 2). Needs the private namespace's multicast route (tools/test); processes are killed
# on every exit path.
#
# python_client.sh ... URL pieces-cover | pieces-circumscribed — regress_client_pieces: maps whose
# obstacles vp_plan does not plan whole, the daemon run with the file's model (default cover, or
# --model circumscribed): a simple non-convex polygon (its convex pieces, ids counted from the file's
# largest), flat and round walls (whole in the cover model of power mode, else the rectangle and end
# discs), in both diagrams; every answer vp_plan's. Before vp_client.py cut them as vp_plan does, it
# sent the polygon whole: the daemon rejected the map and the client timed out (exit 1, vp_plan 0).
set -u
daemon=$1 vpplan=$2 pydir=$3 src=$4 work=$5 url=$6 mode=${7:-main}
dir=$work/python_client.$mode
rm -rf "$dir" && mkdir -p "$dir" || exit 1
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
fail() { echo "FAIL: $*"; tail -n 5 "$dir/daemon.log"; exit 1; }

case "$mode" in
main) dopts="" cases="$src/tests/data/default.json:power $src/tests/data/narrow_polygons.json:power \
    $src/tests/data/narrow_polygons.json:voronoi $src/tests/data/far_origin.json:voronoi $dir/big.json:power \
    $dir/no_obstacles.json:power" ;;
pieces-cover) dopts="" cases="$src/tests/data/poly_nonconvex.json:power $src/tests/data/poly_nonconvex.json:voronoi \
    $src/tests/data/lcm_walls.json:power $src/tests/data/lcm_walls.json:voronoi" ;;
pieces-circumscribed) dopts="--model circumscribed" cases="$src/tests/data/lcm_walls_circumscribed.json:power \
    $src/tests/data/lcm_walls_circumscribed.json:voronoi" ;;
*) echo "python_client.sh: unknown mode $mode"; exit 2 ;;
esac
# shellcheck disable=SC2086
timeout -k 2 170 "$daemon" --lcm-url "$url" --exit-after 165 --quiet $dopts 2>"$dir/daemon.log" &
dpid=$!
export PYTHONPATH="$pydir"
client="$src/apps/python/vp_client.py"

# regress_client_no_obstacles: "obstacles" is optional (docs/scenario.md); the client required it (exit 2)
[ "$mode" != main ] || printf '%s\n' '{"format": "voroplan-scenario/1", "workspace": {"min": [0, 0], "max": [5, 5]},' \
    '"robot": {"radius": 0.2}, "start": [1, 1], "goal": [4, 4]}' > "$dir/no_obstacles.json" || fail "cannot write"
[ "$mode" != main ] || python3 - "$dir/big.json" <<'PY' || fail "cannot write the generated scenario"
import json, sys
obs = [{"id": 1 + i * 50 + j, "circle": {"center": [5 + i * 3.0 + (j % 2) * 1.5, 5 + j * 3.0], "radius": 0.5}}
       for i in range(60) for j in range(50)]
json.dump({"format": "voroplan-scenario/1", "name": "big", "workspace": {"min": [0, 0], "max": [190, 160]},
           "robot": {"radius": 0.25, "safety": 0.15}, "start": [1, 1], "goal": [188, 158],
           "obstacles": obs}, open(sys.argv[1], "w"))
PY

n=0
for c in $cases; do
    set -- "${c%:*}" "${c##*:}"
    n=$((n + 1))
    crc=0 prc=0
    timeout -k 2 30 python3 "$client" "$1" --lcm-url "$url" --diagram "$2" --request-id "$n" --timeout 10 \
        --json >"$dir/client$n.json" 2>"$dir/client$n.log" || crc=$?
    "$vpplan" plan "$1" --diagram "$2" >"$dir/plan$n.json" 2>/dev/null || prc=$?
    [ "$crc" = "$prc" ] || { cat "$dir/client$n.log"; fail "$1 ($2): vp_client.py exited $crc, vp_plan $prc"; }
    python3 - "$dir/client$n.json" "$dir/plan$n.json" <<'PY' || fail "$1 ($2): the client's answer is not vp_plan's"
import json, sys
c = json.load(open(sys.argv[1])); p = json.load(open(sys.argv[2]))
assert c["status"] == p["status"], (c["status"], p["status"])
if c["status"] == "ok":
    assert len(c["path"]) == len(p["path"]), ("points", len(c["path"]), len(p["path"]))
    for a, b in zip(c["path"], p["path"]):
        # vp_plan prints 9 significant digits
        assert abs(a[0] - b[0]) <= 1e-6 * max(1, abs(b[0])) and abs(a[1] - b[1]) <= 1e-6 * max(1, abs(b[1])), (a, b)
    assert abs(c["length"] - p["length"]) <= 1e-6 * max(1, p["length"]), (c["length"], p["length"])
    print("ok: %d points, %.6f m (vp_plan %.6f m)" % (len(c["path"]), c["length"], p["length"]))
else:
    print("%s, as vp_plan: %s" % (c["status"], c.get("reason")))
PY
done

if [ "$mode" != main ]; then
    [ "$n" -gt 0 ] || fail "no cases"
    kill -0 "$dpid" 2>/dev/null || fail "vp_daemon is not running any more"
    echo "PASS"
    exit 0
fi

# the daemon's rejection is relayed: exit 2 and its reason
rc=0
timeout -k 2 30 python3 "$client" "$src/tests/data/bad_start_outside.json" --lcm-url "$url" --request-id 99 \
    --timeout 10 >"$dir/bad.out" 2>&1 || rc=$?
cat "$dir/bad.out"
[ "$rc" = 2 ] || fail "start outside the workspace: exit $rc, expected 2"
grep -q "path: invalid: ." "$dir/bad.out" || fail "no reason printed for the invalid request"

# a bad command line is refused before any network use
rc=0
python3 "$client" "$src/tests/data/default.json" --lcm-url "tcp://x" >"$dir/url.out" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "only udpm://" "$dir/url.out" || { cat "$dir/url.out"; fail "bad --lcm-url: exit $rc"; }

kill -0 "$dpid" 2>/dev/null || fail "vp_daemon is not running any more"
echo "PASS"
