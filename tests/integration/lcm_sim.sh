#!/bin/sh
# lcm_sim.sh: vp_daemon and vp_fake_sensor as two processes over udpm://, on one scenario, against
# `vp_plan sim` on the same scenario.
# Usage: lcm_sim.sh DAEMON FAKE_SENSOR VP_PLAN COMPARE WORK NAME SCENARIO DIAGRAM URL EXIT [REPLANS]
#   EXIT: the fake sensor's expected exit code (0 goal, 3 no path, 5 collision);
#   REPLANS: the expected number of replans (compared with vp_plan sim's run too, unless EXIT is 5).
# VP_PLAN_OPTS (environment, optional): planner options given to vp_daemon and to vp_plan sim alike,
# e.g. "--path shortest". VP_DAEMON_OPTS (optional): options of vp_daemon alone (e.g. "--model
# circumscribed", which vp_plan sim takes from the scenario's model field).
# Every process runs under `timeout` and is killed on every exit path (trap); without a multicast
# route LCM cannot start and the test fails within seconds.
set -u
daemon=$1 fake=$2 vpplan=$3 compare=$4 work=$5 name=$6 scn=$7 diagram=$8 url=$9
shift 9
want_exit=$1 replans=${2:-}
dir=$work/$name
rm -rf "$dir" && mkdir -p "$dir" || exit 1
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

opts=${VP_PLAN_OPTS:-} dopts=${VP_DAEMON_OPTS:-}
# shellcheck disable=SC2086 # opts, dopts are lists of options
timeout -k 2 60 "$daemon" --lcm-url "$url" --exit-after 55 --status-hz 20 $opts $dopts 2>"$dir/daemon.log" &
dpid=$!
rc=0
timeout -k 2 50 "$fake" "$scn" --lcm-url "$url" --diagram "$diagram" --timeout 5 --progress \
    --json "$dir/lcm.json" 2>"$dir/fake.log" || rc=$?
cat "$dir/fake.log"
if ! kill -0 "$dpid" 2>/dev/null; then
    echo "FAIL: vp_daemon is not running any more"; tail -n 5 "$dir/daemon.log"; exit 1
fi
if [ "$rc" != "$want_exit" ]; then
    echo "FAIL: vp_fake_sensor exited $rc, expected $want_exit"; tail -n 5 "$dir/daemon.log"; exit 1
fi
if [ "$want_exit" = 5 ]; then
    grep -q "COLLISION" "$dir/fake.log" || { echo "FAIL: no COLLISION line"; exit 1; }
    echo "PASS: the collision was reported"; exit 0
fi
grep -q "COLLISION" "$dir/fake.log" && { echo "FAIL: collision"; exit 1; }
# shellcheck disable=SC2086
timeout 30 "$vpplan" sim "$scn" --diagram "$diagram" $opts >"$dir/sim.json" 2>"$dir/sim.log"
"$compare" "$dir/lcm.json" "$dir/sim.json" 1e-6 $replans || { echo "FAIL: not the trajectory of vp_plan sim"; exit 1; }
echo "PASS"
