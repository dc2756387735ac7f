#!/bin/sh
# lcm_two_runs.sh: regress_stale_request_new_map (issue 8, reproducer 5). Two robot runs against ONE
# daemon: FIRST (e.g. corridor.json), then SECOND (e.g. default.json). The daemon must never answer
# the first run's request on the second run's map, and the second run must take only the path that
# answers its own request on its own map: it reaches the goal without collision, along exactly the
# trajectory of `vp_plan sim` on its scenario, and its first path names its own request and map.
# Usage: lcm_two_runs.sh DAEMON FAKE_SENSOR VP_PLAN COMPARE WORK URL FIRST SECOND
set -u
daemon=$1 fake=$2 vpplan=$3 compare=$4 work=$5 url=$6 first=$7 second=$8
dir=$work/two_runs
rm -rf "$dir" && mkdir -p "$dir" || exit 1
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
timeout -k 2 60 "$daemon" --lcm-url "$url" --exit-after 55 --status-hz 20 2>"$dir/daemon.log" &
dpid=$!
rc=0
timeout -k 2 25 "$fake" "$first" --lcm-url "$url" --timeout 5 --progress --json "$dir/first.json" \
    2>"$dir/first.log" || rc=$?
[ "$rc" = 0 ] || { cat "$dir/first.log"; echo "FAIL: the first run exited $rc"; exit 1; }
rc=0
timeout -k 2 25 "$fake" "$second" --lcm-url "$url" --timeout 5 --progress --json "$dir/second.json" \
    2>"$dir/second.log" || rc=$?
cat "$dir/second.log"
[ "$rc" = 0 ] || { echo "FAIL: the second run exited $rc"; tail -n 20 "$dir/daemon.log"; exit 1; }
grep -q COLLISION "$dir/second.log" && { echo "FAIL: collision in the second run"; exit 1; }
# the second run's first path names its own request and map; the daemon published such a path
line=$(grep "first path:" "$dir/second.log")
req=$(echo "$line" | sed -n 's/.*(request \([0-9]*\), map \([0-9]*\).*/\1/p')
map=$(echo "$line" | sed -n 's/.*(request \([0-9]*\), map \([0-9]*\).*/\2/p')
[ -n "$req" ] && [ -n "$map" ] || { echo "FAIL: no request/map in: $line"; exit 1; }
grep -q "(request $req, map $map, detection -1)" "$dir/daemon.log" ||
    { echo "FAIL: the daemon published no path for request $req on map $map"; exit 1; }
first_req=$(sed -n 's/.*first path:.*(request \([0-9]*\), map.*/\1/p' "$dir/first.log")
[ "$first_req" != "$req" ] || { echo "FAIL: both runs used request id $req"; exit 1; }
# the first run's request is never answered on the second run's map
if grep -q "(request $first_req, map $map," "$dir/daemon.log"; then
    echo "FAIL: the daemon answered the first run's request $first_req on the second run's map $map"; exit 1
fi
grep -q "request $first_req (map [0-9]*) ended by map $map" "$dir/daemon.log" ||
    { echo "FAIL: the daemon did not end the first run's request at the new map"; exit 1; }
timeout 30 "$vpplan" sim "$second" >"$dir/sim.json" 2>"$dir/sim.log"
"$compare" "$dir/second.json" "$dir/sim.json" 1e-6 || { echo "FAIL: not the trajectory of vp_plan sim"; exit 1; }
echo "PASS: second run: request $req on map $map, first run's request $first_req ended, trajectory of vp_plan sim"
